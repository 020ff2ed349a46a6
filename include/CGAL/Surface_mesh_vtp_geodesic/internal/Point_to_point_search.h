// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The exact geodesic between two points by a sequence of pruned searches
// (Surazhsky et al. 2005, Section 5), each bounding the next:
//   1. U = a shortest path along edges (Edge_path_bound.h);
//   2. an approximate search from the goal t, keeping only windows with a
//      point p where L_t(p) + |p s| <= U (|p s| is the straight-line distance
//      to the source s, a lower bound of the geodesic one);
//   3. a path from s traced back in that field: its length, if shorter, is U;
//   4. the exact search from s, keeping only windows with a point where
//      D_s(p) + L_t(p) <= U, L_t from step 2 (Goal_bound.h), stopped once
//      the distance of t is final;
//   5. the shortest path traced back from t in that field.
//
// L_t at a vertex v: the approximate distance is a lower bound where the
// whole geodesic from t lies in the region step 2 kept, which holds wherever
// D_t(v) + |v s| <= U (every point of that geodesic is then in the region
// too); elsewhere D_t(v) > U - |v s|.  So min(approximate distance,
// U - |v s|) bounds D_t(v) from below at every vertex.
//
// A bound U below the distance (a traced path that left the surface) would
// prune the shortest path; but then step 4 finds no path of length <= U, as
// every distance it finds is the length of a path.  That is checked: step 4
// runs again with the edge-path bound, and, failing that, unpruned.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_TO_POINT_SEARCH_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_TO_POINT_SEARCH_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Edge_path_bound.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Goal_bound.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Shortest_path_backtracing.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Surface_distance_field.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window_propagation.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Point_to_point_outcome
{
  FT distance = internal::infinity<FT>();         // +infinity if no path joins the points
  FT edge_path_bound = internal::infinity<FT>();  // step 1
  FT traced_bound = internal::infinity<FT>();     // step 3 (+infinity if no path was traced)
  Statistics approximate_search, exact_search;    // steps 2 and 4 (summed over reruns)
  int exact_search_runs = 0;                      // 1 unless a bound failed
  std::vector<Path_event<FT> > path;              // step 5: from t back to s, if asked for
};

// A point of the mesh in internal units, as (x, y, z).
template <class FT>
using Internal_point = std::array<FT, 3>;

// |p q|, without overflow or underflow of the squares.
template <class FT>
FT straight_distance(const Internal_point<FT>& p, const Internal_point<FT>& q)
{
  const FT d[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
  const FT m = (std::max)((std::max)(CGAL::abs(d[0]), CGAL::abs(d[1])), CGAL::abs(d[2]));
  if(!(m > FT(0))) return FT(0);
  const FT x = d[0] / m, y = d[1] / m, z = d[2] / m;
  return m * CGAL::sqrt(x * x + y * y + z * z);
}

// The point at barycentric coordinates b in face f, `point(v)` giving the vertices' (internal units).
template <class FT, class VertexPoint>
Internal_point<FT> point_in_face(const Compact_triangle_mesh<FT>& mesh, const VertexPoint& point, Index f,
                                 const std::array<FT, 3>& b)
{
  Internal_point<FT> r{{FT(0), FT(0), FT(0)}};
  for(int k = 0; k < 3; ++k) {
    const Internal_point<FT> c = point(mesh.origin[3 * f + k]);
    for(int i = 0; i < 3; ++i) r[i] += b[k] * c[i];
  }
  return r;
}

// The point of p, a vertex or a point of a face.
template <class FT, class VertexPoint>
Internal_point<FT> point_of(const Compact_triangle_mesh<FT>& mesh, const VertexPoint& point, const Point_source<FT>& p)
{
  return p.is_vertex() ? point(p.vertex) : point_in_face(mesh, point, p.face, p.barycentric);
}

// The point a path passes at event e.
template <class FT, class VertexPoint>
Internal_point<FT> point_of(const Compact_triangle_mesh<FT>& mesh, const VertexPoint& point, const Path_event<FT>& e)
{
  switch(e.kind) {
  case Path_event<FT>::Kind::vertex: return point(e.vertex);
  case Path_event<FT>::Kind::source_in_face: return point_in_face(mesh, point, e.face, e.barycentric);
  default: break;
  }
  const Internal_point<FT> a = point(mesh.origin[e.halfedge]), b = point(mesh.origin[next_halfedge(e.halfedge)]);
  return Internal_point<FT>{{(FT(1) - e.t) * a[0] + e.t * b[0], (FT(1) - e.t) * a[1] + e.t * b[1], (FT(1) - e.t) * a[2] + e.t * b[2]}};
}

// The length of the polyline from `from` through the points of `events`;
// `magnitude` is set to its largest coordinate (the scale of their rounding).
template <class FT, class VertexPoint>
FT polyline_length(const Compact_triangle_mesh<FT>& mesh, const VertexPoint& point, const Internal_point<FT>& from,
                   const std::vector<Path_event<FT> >& events, FT& magnitude)
{
  FT length = FT(0);
  magnitude = FT(0);
  Internal_point<FT> previous = from;
  for(const Path_event<FT>& e : events) {
    const Internal_point<FT> q = point_of(mesh, point, e);
    length += straight_distance(previous, q);
    for(int i = 0; i < 3; ++i) magnitude = (std::max)(magnitude, (std::max)(CGAL::abs(previous[i]), CGAL::abs(q[i])));
    previous = q;
  }
  return length;
}

// `point(v)` gives the point of internal vertex v in internal units.
template <class FT, class Traits, class VertexPoint>
class Point_to_point_search
{
  typedef Compact_triangle_mesh<FT> Mesh;
  typedef Window_propagation<FT, Traits> Propagation;
  typedef Surface_distance_field<FT> Field;
  typedef Path_event<FT> Event;
  typedef Internal_point<FT> Point;

public:
  Point_to_point_search(const Mesh& mesh, const Traits& traits, VertexPoint point)
    : m_mesh(mesh), m_propagation(mesh, traits), m_point(point) {}

  // Room for rounding in every bound: far above the error of the distances
  // (a few ulps per face crossed), far below anything that widens the search.
  static FT slack() { return FT(1) + FT(1e-9); }

  void run(const Point_source<FT>& s, const Point_source<FT>& t, const Merging_tolerance<FT>& approximation,
           bool with_path, Point_to_point_outcome<FT>& out)
  {
    out = Point_to_point_outcome<FT>();
    const FT inf = internal::infinity<FT>();
    out.edge_path_bound = edge_path_length(m_mesh, s, t);
    if(!(out.edge_path_bound < inf)) return;
    if(s == t) { out.distance = FT(0); return; }
    const FT edge_bound = out.edge_path_bound * slack();
    const Point ps = point_of(s);

    // Step 2, towards s.
    Goal_bound<FT> towards_s;
    towards_s.upper_bound = edge_bound;
    towards_s.lower_bound.resize(m_mesh.number_of_vertices);
    for(std::size_t v = 0; v < m_mesh.number_of_vertices; ++v)
      towards_s.lower_bound[v] = straight_distance(m_point(Index(v)), ps);
    Propagation_request<FT> request;
    request.sources.assign(1, t);
    request.maximum_distance = edge_bound;
    request.approximation = approximation;
    request.goal = &towards_s;
    request.record_windows = true;
    run_timed(request, m_from_t, out.approximate_search);

    // Step 3.
    {
      const Field field(m_mesh, m_from_t, request.sources);
      out.traced_bound = traced_length(field, s, t);
    }

    // Step 4, towards t.
    Goal_bound<FT> towards_t;
    towards_t.lower_bound.resize(m_mesh.number_of_vertices);
    for(std::size_t v = 0; v < m_mesh.number_of_vertices; ++v) {
      const FT outside = edge_bound - towards_s.lower_bound[v];   // U - |v s|
      towards_t.lower_bound[v] = (std::max)(FT(0), (std::min)(m_from_t.distance[v], outside));
    }
    towards_s = Goal_bound<FT>();   // its memory is not needed any more
    m_from_t = Propagation_result<FT>();
    request.sources.assign(1, s);
    request.approximation = Merging_tolerance<FT>();
    request.record_windows = with_path || !t.is_vertex();
    request.goal = &towards_t;
    if(t.is_vertex()) request.stop_vertices.assign(1, t.vertex);   // stopped once final (a point: by U)
    const FT bounds[] = { (std::min)(out.traced_bound * slack(), edge_bound), edge_bound, inf };
    for(const FT& bound : bounds) {
      if(bound == inf) request.goal = nullptr;   // the last resort: unpruned
      towards_t.upper_bound = bound;
      request.maximum_distance = bound;
      run_timed(request, m_from_s, out.exact_search);
      ++out.exact_search_runs;
      out.distance = distance_at(m_from_s, request.sources, t);
      if(out.distance <= bound) break;
    }
    if(with_path && out.distance < inf) {   // finite: the edge path joins them
      const Field field(m_mesh, m_from_s, request.sources);
      trace(field, t, out.path);
    }
  }

private:
  void run_timed(const Propagation_request<FT>& request, Propagation_result<FT>& result, Statistics& total)
  {
    const auto start = std::chrono::steady_clock::now();
    Statistics s;
    m_propagation.run(request, result, s);
    add_statistics(total, s);
    total.propagation_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  FT distance_at(const Propagation_result<FT>& result, const std::vector<Point_source<FT> >& sources,
                 const Point_source<FT>& p) const
  {
    if(p.is_vertex()) return result.distance[p.vertex];
    return Field(m_mesh, result, sources).distance(p.face, p.barycentric);
  }

  Point point_of(const Point_source<FT>& p) const { return internal::point_of(m_mesh, m_point, p); }

  // The walk from p back to the source of `field`.
  static void trace(const Field& field, const Point_source<FT>& p, std::vector<Event>& events)
  {
    const Mesh& mesh = field.mesh();
    Index f = p.face;
    std::array<FT, 3> b = p.barycentric;
    if(p.is_vertex()) {
      const Index h = mesh.corners[mesh.corner_begin[p.vertex]];
      f = face_of(h);
      b = corner_barycentric<FT>(h);
    }
    events.clear();
    backtrace_shortest_path(field, f, b, [&](const Event& e) { events.push_back(e); });
  }

  // The length of the path from s traced back to t in the field from t, or
  // +infinity if there is none that ends at t.
  FT traced_length(const Field& field, const Point_source<FT>& s, const Point_source<FT>& t) const
  {
    const FT inf = internal::infinity<FT>();
    std::vector<Event> events;
    try { trace(field, s, events); }
    catch(const std::runtime_error&) { return inf; }
    if(events.empty()) return inf;
    const Event& last = events.back();
    const bool ends_at_t = t.is_vertex() ? last.kind == Event::Kind::vertex && last.vertex == t.vertex
                                         : last.kind == Event::Kind::source_in_face;
    if(!ends_at_t) return inf;
    FT magnitude;
    return polyline_length(m_mesh, m_point, point_of(s), events, magnitude);
  }

  const Mesh& m_mesh;
  Propagation m_propagation;
  VertexPoint m_point;
  Propagation_result<FT> m_from_t, m_from_s;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_TO_POINT_SEARCH_H
