// Meshes of the propagation engine's known issues, which the fuzz targets
// skip so that they keep finding new ones (each has a reproducer in the
// report of the fuzzing session, fuzz/README.md).  Remove a filter once its
// issue is fixed.

#ifndef SMVG_FUZZ_KNOWN_ENGINE_ISSUES_H
#define SMVG_FUZZ_KNOWN_ENGINE_ISSUES_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace smvg_fuzz {

// Zero area up to rounding: twice the area below 1e-9 times the squared longest
// edge, or the smallest altitude below 1e-12 times the mesh's diagonal (the
// engine's tolerances are relative to the mesh).
template <class Point>
bool is_nearly_zero_area(const Point& a, const Point& b, const Point& c, double diagonal)
{
  if(CGAL::collinear(a, b, c)) return true;
  const double area2 = std::sqrt(CGAL::to_double(CGAL::cross_product(b - a, c - a).squared_length()));
  const double longest = std::sqrt((std::max)({ CGAL::to_double(CGAL::squared_distance(a, b)),
                                                CGAL::to_double(CGAL::squared_distance(b, c)),
                                                CGAL::to_double(CGAL::squared_distance(c, a)) }));
  return area2 <= 1e-9 * longest * longest || area2 <= 1e-12 * diagonal * longest;
}

// The reason `mesh` is skipped, or null.
template <class Point>
const char* known_engine_issue(const CGAL::Surface_mesh<Point>& mesh)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  // Coordinates so large or a mesh so small that the layouts overflow or lose
  // every digit (8.5e37 next to 1 fails a path trace; the lead is on it).
  CGAL::Bbox_3 box;
  for(typename Mesh::Vertex_index v : vertices(mesh)) {
    box += mesh.point(v).bbox();
    for(int i = 0; i < 3; ++i)
      if(std::abs(CGAL::to_double(mesh.point(v)[i])) > 1e15) return "coordinates beyond 1e15";
  }
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  if(diagonal != 0 && diagonal < 1e-15) return "a mesh smaller than 1e-15";

  std::vector<char> degenerate(num_faces(mesh), 0);
  for(typename Mesh::Face_index f : faces(mesh)) {
    const typename Mesh::Halfedge_index h = halfedge(f, mesh);
    degenerate[f.idx()] = is_nearly_zero_area(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                                              mesh.point(target(next(h, mesh), mesh)), diagonal);
    // A zero-area face with a border edge (a "flap"): wrong distances, path
    // traces that fail, hangs (repros flap_path_trace_fails, hang_collinear_faces,
    // path_trace_tiny_face).
    if(degenerate[f.idx()])
      for(typename Mesh::Halfedge_index g : halfedges_around_face(h, mesh))
        if(is_border(opposite(g, mesh), mesh)) return "a zero-area face on a border edge";
  }
  // An edge of length 0 between two faces (distinct vertices at one point):
  // path traces fail through it (repro path_trace_zero_length_edge).
  for(typename Mesh::Edge_index e : edges(mesh))
    if(!is_border(e, mesh) && mesh.point(source(halfedge(e, mesh), mesh)) == mesh.point(target(halfedge(e, mesh), mesh)))
      return "an edge of length 0 between two faces";
  // A component made of zero-area faces only: the propagation never ends
  // (repro hang_closed_zero_area).  Components through edges, as the halfedge
  // structure holds them.
  std::vector<char> seen(num_faces(mesh), 0);
  for(typename Mesh::Face_index f : faces(mesh)) {
    if(seen[f.idx()]) continue;
    bool all_degenerate = true;
    std::vector<typename Mesh::Face_index> stack(1, f);
    seen[f.idx()] = 1;
    while(!stack.empty()) {
      const typename Mesh::Face_index g = stack.back();
      stack.pop_back();
      all_degenerate = all_degenerate && degenerate[g.idx()];
      for(typename Mesh::Halfedge_index h : halfedges_around_face(halfedge(g, mesh), mesh)) {
        const typename Mesh::Halfedge_index o = opposite(h, mesh);
        if(is_border(o, mesh) || seen[face(o, mesh).idx()]) continue;
        seen[face(o, mesh).idx()] = 1;
        stack.push_back(face(o, mesh));
      }
    }
    if(all_degenerate) return "a component of zero-area faces only";
  }
  // An interior vertex whose angle sum is tiny (a needle cone): the windows
  // wind around it about 36 / angle times (6e6 windows and 1.4 s for 6 faces
  // at 6e-6 rad; repro needle_cone_window_count).
  for(typename Mesh::Vertex_index v : vertices(mesh)) {
    if(halfedge(v, mesh) == Mesh::null_halfedge()) continue;
    double angle = 0;
    bool interior = true;
    for(typename Mesh::Halfedge_index h : halfedges_around_target(halfedge(v, mesh), mesh)) {
      if(is_border(h, mesh)) { interior = false; break; }
      const auto a = mesh.point(source(h, mesh)) - mesh.point(v);
      const auto b = mesh.point(target(next(h, mesh), mesh)) - mesh.point(v);
      angle += std::atan2(std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length())), CGAL::to_double(a * b));
    }
    if(interior && angle < 1e-2) return "an interior vertex of angle sum below 0.01";
  }
  return nullptr;
}

// With SMVG_FUZZ_VERBOSE set, says why an input is skipped (to sort findings).
inline void report_skip(const char* issue)
{
  static const bool verbose = std::getenv("SMVG_FUZZ_VERBOSE") != nullptr;
  if(verbose) std::fprintf(stderr, "skipped: %s\n", issue);
}

} // namespace smvg_fuzz

#endif // SMVG_FUZZ_KNOWN_ENGINE_ISSUES_H
