// The meshes and checks of the sliver fuzz targets (fuzz_flat_slivers,
// fuzz_cone_slivers): surfaces made of planar pieces in coordinate planes,
// refined by the operations that broke exact geodesic codes, and every
// distance checked against a closed form.
//
// Each face lies in a chart: a plane spanned by two signed coordinate axes
// (u, v) through the origin, where a point's chart coordinates (p.u, p.v)
// are exact.  The operations work in the chart of the face they change:
//   - split an edge at t of its length (t as small as 1e-16), both faces
//     split: a vertex inside an edge, needles, coincident points (t = 0);
//   - split a face at a point near one of its edges (or on it: a T-junction
//     closed by a sliver);
//   - flip an edge between two faces of one chart (degenerate flips too);
//   - glue a flap (a zero-area face) on a border edge.
// They keep the surface what it was, checked in exact predicates on the
// double coordinates (not on the intended points: a split point rounded off
// its edge is the point the library gets):
//   - every face keeps orientation >= 0 in its chart and every new point
//     stays in the box of the face(s) it subdivides, so that the positive
//     faces tile each piece and a zero-area face lies along the segment it
//     closes (an edge along an axis of the chart, as where two charts meet,
//     keeps its points exactly on that axis, in both charts);
//   - a flip needs one of its two faces of positive area: flipping between
//     two collinear faces can join them along a shorter segment than the one
//     they shared and lengthen distances (a = 0, b = 1, c = 2, d = 3 on a
//     line: b no longer meets the points between 0 and 1);
//   - no face is split through its interior when it has zero area (a point
//     beyond the segment would be a spike reached only along the line);
//   - a flap's new point lies on its border edge, which lies on a line
//     u = 0, u = 1, v = 0 or v = 1 of its chart (kept exactly by interpolation).
// Optionally the surface is then moved rigidly out of the coordinate planes.
//
// The checks: every vertex's distance from the source, a vertex or a point
// of a face (from every vertex too, on a bit, for up to 40 vertices; with
// the default rules or, on a byte left over, those of Chen and Han, MMP or
// VTP-Trimming) must be the target's closed form to 1e-12 of the bounding
// box's diagonal: the documented limit of double, a few ulps of an edge's
// length across needles (README, "the limit of double"), is well inside.
// With the default rules, the shortest path from every vertex to the first
// source is traced too: it must run from the vertex to the source and be
// that long, to that tolerance and the 1e-10 of its length the library
// allows a path.  The library may refuse a mesh only as documented: an edge
// too short to square (std::invalid_argument) or a distance below the
// straight line (std::runtime_error, "more precision"); the input is then
// skipped; and a path only with "could not be traced back", the vertex then
// skipped (SMVG_FUZZ_REFUSALS=1 prints each refusal).

#ifndef SMVG_FUZZ_SLIVER_MESHES_H
#define SMVG_FUZZ_SLIVER_MESHES_H

#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sliver_meshes {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef std::array<std::size_t, 3> Triangle;
namespace smvg = CGAL::Surface_mesh_vtp_geodesics_3;

const std::size_t none = std::size_t(-1);
const std::size_t max_faces = 200;   // each input in milliseconds

// A signed coordinate axis: +x is {0, 1}, -z is {2, -1}.
struct Axis
{
  int coordinate;
  double sign;
};

// The plane spanned by u and v (orthogonal), a point p of it at p.u u + p.v v.
struct Chart
{
  Axis u, v;
  Point_2 coordinates(const Point_3& p) const { return Point_2(u.sign * p[u.coordinate], v.sign * p[v.coordinate]); }
  Point_3 point(const Point_2& q) const
  {
    double c[3] = { 0, 0, 0 };
    c[u.coordinate] = u.sign * q.x();
    c[v.coordinate] = v.sign * q.y();
    return Point_3(c[0], c[1], c[2]);
  }
};

struct Sliver_mesh
{
  std::vector<Chart> charts;
  std::vector<Point_3> points;    // exact: in the chart of each face they are corners of
  std::vector<int> home;          // the chart each point was made in
  std::vector<Triangle> faces;    // counterclockwise in their chart (or zero area)
  std::vector<int> face_chart;
  std::vector<Point_3> placed;    // the points given to the library
  bool moved = false;             // rigidly, out of the coordinate planes

  Point_2 at(std::size_t p, int chart) const { return charts[chart].coordinates(points[p]); }
  std::size_t add_point(const Point_2& q, int chart)
  {
    points.push_back(charts[chart].point(q));
    home.push_back(chart);
    return points.size() - 1;
  }
  void pop_point()
  {
    points.pop_back();
    home.pop_back();
  }
  void add_face(const Triangle& t, int chart)
  {
    faces.push_back(t);
    face_chart.push_back(chart);
  }
  std::size_t face_with_edge(std::size_t u, std::size_t v) const
  {
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int k = 0; k < 3; ++k)
        if(faces[f][k] == u && faces[f][(k + 1) % 3] == v) return f;
    return none;
  }
  bool has_edge(std::size_t u, std::size_t v) const { return face_with_edge(u, v) != none || face_with_edge(v, u) != none; }
  bool nonnegative(std::size_t a, std::size_t b, std::size_t c, int chart) const
  {
    return CGAL::orientation(at(a, chart), at(b, chart), at(c, chart)) != CGAL::NEGATIVE;
  }
  bool positive(std::size_t f) const
  {
    const Triangle& t = faces[f];
    const int c = face_chart[f];
    return CGAL::orientation(at(t[0], c), at(t[1], c), at(t[2], c)) == CGAL::POSITIVE;
  }
};

// Relative positions along an edge: the ones that broke codes, and any.
inline double parameter(FuzzedDataProvider& in)
{
  static const double fixed[] = { 0, 1e-16, 1e-12, 1e-9, 1e-3, 0.5 };
  const int i = in.ConsumeIntegralInRange<int>(0, 6);
  return i < 6 ? fixed[i] : in.ConsumeProbability<double>();
}

inline bool in_box(const Point_2& p, const std::vector<Point_2>& corners)
{
  for(int i = 0; i < 2; ++i) {
    double lo = corners[0][i], hi = lo;
    for(const Point_2& c : corners) lo = (std::min)(lo, c[i]), hi = (std::max)(hi, c[i]);
    if(p[i] < lo || p[i] > hi) return false;
  }
  return true;
}

// The rounded point and its neighbours one ulp away (in the chart): the
// first that keeps every new face nonnegative (a rounded point off a
// sliver's line often folds it; one ulp to the other side does not, or
// lands on the line).
template <class Accepts>
bool place(Sliver_mesh& m, const Point_2& p, int chart, const std::vector<Point_2>& hull, const Accepts& accepts)
{
  const double x = p.x(), y = p.y();
  const double xs[] = { x, std::nextafter(x, -1.), std::nextafter(x, 2.) }, ys[] = { y, std::nextafter(y, -1.), std::nextafter(y, 2.) };
  for(double px : xs)
    for(double py : ys) {
      const Point_2 q(px, py);
      if(!in_box(q, hull)) continue;
      const std::size_t i = m.add_point(q, chart);
      if(accepts(i)) return true;
      m.pop_point();
    }
  return false;
}

inline Point_2 along(const Point_2& a, const Point_2& b, double t) { return Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())); }

inline void split_edge(Sliver_mesh& m, std::size_t f, int k, double t)
{
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const std::size_t g = m.face_with_edge(b, a);
  const std::size_t d = g == none ? none : m.faces[g][0] + m.faces[g][1] + m.faces[g][2] - a - b;
  const int cf = m.face_chart[f], cg = g == none ? cf : m.face_chart[g];
  place(m, along(m.at(a, cf), m.at(b, cf), t), cf, { m.at(a, cf), m.at(b, cf) }, [&](std::size_t p) {
    if(!m.nonnegative(a, p, c, cf) || !m.nonnegative(p, b, c, cf)) return false;
    if(g != none && (!m.nonnegative(b, p, d, cg) || !m.nonnegative(p, a, d, cg))) return false;
    m.faces[f] = { a, p, c };
    m.add_face({ p, b, c }, cf);
    if(g != none) {
      m.faces[g] = { b, p, d };
      m.add_face({ p, a, d }, cg);
    }
    return true;
  });
}

inline void split_face(Sliver_mesh& m, std::size_t f, int k, double t, double u)
{
  if(!m.positive(f)) return;
  const int cf = m.face_chart[f];
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const Point_2 e = along(m.at(a, cf), m.at(b, cf), t);
  place(m, along(e, m.at(c, cf), u), cf, { m.at(a, cf), m.at(b, cf), m.at(c, cf) }, [&](std::size_t q) {
    if(!m.nonnegative(a, b, q, cf) || !m.nonnegative(b, c, q, cf) || !m.nonnegative(c, a, q, cf)) return false;
    m.faces[f] = { a, b, q };
    m.add_face({ b, c, q }, cf);
    m.add_face({ c, a, q }, cf);
    return true;
  });
}

inline void flip(Sliver_mesh& m, std::size_t f, int k)
{
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const std::size_t g = m.face_with_edge(b, a);
  if(g == none || m.face_chart[g] != m.face_chart[f]) return;   // across a fold
  const int cf = m.face_chart[f];
  const std::size_t d = m.faces[g][0] + m.faces[g][1] + m.faces[g][2] - a - b;
  if(c == d || m.has_edge(c, d)) return;   // a manifold mesh
  if(!m.positive(f) && !m.positive(g)) return;
  if(!m.nonnegative(a, d, c, cf) || !m.nonnegative(b, c, d, cf)) return;
  m.faces[f] = { a, d, c };
  m.faces[g] = { b, c, d };
}

inline void glue_flap(Sliver_mesh& m, std::size_t e, double t)
{
  struct Border_edge { std::size_t a, b; int chart; };
  std::vector<Border_edge> border;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const Triangle& tr = m.faces[f];
      if(m.face_with_edge(tr[(k + 1) % 3], tr[k]) == none) border.push_back({ tr[k], tr[(k + 1) % 3], m.face_chart[f] });
    }
  const Border_edge be = border[e % border.size()];
  const Point_2 pa = m.at(be.a, be.chart), pb = m.at(be.b, be.chart);
  if(!(pa.x() == pb.x() && (pa.x() == 0 || pa.x() == 1)) && !(pa.y() == pb.y() && (pa.y() == 0 || pa.y() == 1)))
    std::abort();   // the border is on the pieces' sides: a bug of the target
  const std::size_t p = m.add_point(along(pa, pb, t), be.chart);
  if(!in_box(m.at(p, be.chart), { pa, pb })) {
    m.pop_point();
    return;
  }
  m.add_face({ be.b, be.a, p }, be.chart);
}

// The unit square [0, 1]^2 of `chart` as a k x k grid, each cell cut along
// a diagonal the input chooses; points already there (where charts meet)
// are shared.
inline void add_grid(Sliver_mesh& m, int chart, int k, FuzzedDataProvider& in)
{
  std::vector<std::size_t> index((k + 1) * (k + 1));
  for(int j = 0; j <= k; ++j)
    for(int i = 0; i <= k; ++i) {
      const Point_2 q(double(i) / k, double(j) / k);
      const Point_3 p = m.charts[chart].point(q);
      const auto it = std::find(m.points.begin(), m.points.end(), p);
      index[j * (k + 1) + i] = it != m.points.end() ? std::size_t(it - m.points.begin()) : m.add_point(q, chart);
    }
  for(int j = 0; j < k; ++j)
    for(int i = 0; i < k; ++i) {
      const std::size_t v00 = index[j * (k + 1) + i], v10 = index[j * (k + 1) + i + 1];
      const std::size_t v01 = index[(j + 1) * (k + 1) + i], v11 = index[(j + 1) * (k + 1) + i + 1];
      if(in.ConsumeBool()) {
        m.add_face({ v00, v10, v11 }, chart);
        m.add_face({ v00, v11, v01 }, chart);
      } else {
        m.add_face({ v00, v10, v01 }, chart);
        m.add_face({ v10, v11, v01 }, chart);
      }
    }
}

// Up to 64 operations the input chooses, then, on a bit, a rigid motion.
inline void refine_and_place(Sliver_mesh& m, FuzzedDataProvider& in)
{
  const int operations = in.ConsumeIntegralInRange<int>(0, 64);
  for(int o = 0; o < operations && in.remaining_bytes() > 0 && m.faces.size() + 2 <= max_faces; ++o) {
    const int op = in.ConsumeIntegralInRange<int>(0, 3);
    const std::size_t f = in.ConsumeIntegralInRange<std::size_t>(0, m.faces.size() - 1);
    const int corner = in.ConsumeIntegralInRange<int>(0, 2);
    if(op == 0) split_edge(m, f, corner, parameter(in));
    else if(op == 1) {
      const double t = parameter(in);
      split_face(m, f, corner, t, parameter(in));
    } else if(op == 2) flip(m, f, corner);
    else {
      // Two reads, in this order (as arguments their order is unspecified:
      // g++ and clang decoded the same input into different meshes).
      const std::uint16_t edge = in.ConsumeIntegral<std::uint16_t>();
      glue_flap(m, edge, parameter(in));
    }
  }
  m.placed = m.points;
  m.moved = in.ConsumeBool();
  if(m.moved) {
    // A rotation (a unit quaternion) and a translation within [-1, 1]^3:
    // planar pieces to rounding, out of every coordinate plane.
    double q[4], norm = 0;
    for(double& x : q) {
      x = in.ConsumeFloatingPointInRange<double>(-1, 1);
      norm += x * x;
    }
    if(norm < 1e-3) q[0] = 1, q[1] = q[2] = q[3] = 0, norm = 1;
    for(double& x : q) x /= std::sqrt(norm);
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double r[3][3] = { { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
                             { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
                             { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) } };
    double shift[3];
    for(double& s : shift) s = in.ConsumeFloatingPointInRange<double>(-1, 1);
    for(std::size_t v = 0; v < m.points.size(); ++v) {
      const Point_3& p = m.points[v];
      double out[3];
      for(int i = 0; i < 3; ++i) out[i] = r[i][0] * p.x() + r[i][1] * p.y() + r[i][2] * p.z() + shift[i];
      m.placed[v] = Point_3(out[0], out[1], out[2]);
    }
  }
}

inline void dump_off(const Sliver_mesh& m, bool placed)
{
  std::fprintf(stderr, "OFF\n%zu %zu 0\n", m.placed.size(), m.faces.size());
  for(std::size_t v = 0; v < m.points.size(); ++v) {
    const Point_3& p = placed ? m.placed[v] : m.points[v];
    std::fprintf(stderr, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  }
  for(const Triangle& t : m.faces) std::fprintf(stderr, "3 %zu %zu %zu\n", t[0], t[1], t[2]);
}

// The mesh as the library got it; after a rigid motion, also the surface
// before it (whether the failure needs the motion's rounding).
inline void dump(const Sliver_mesh& m)
{
  dump_off(m, true);
  if(!m.moved) return;
  std::fprintf(stderr, "in the coordinate planes, before the rigid motion:\n");
  dump_off(m, false);
}

// Where a source or a vertex is: in a chart (exactly, for a vertex) and as
// the library got it.
struct Place
{
  Point_2 at;
  int chart;
  Point_3 placed;
};

inline Place place_of_vertex(const Sliver_mesh& m, std::size_t v) { return Place{ m.at(v, m.home[v]), m.home[v], m.placed[v] }; }

// A source: a vertex, or the point of face `face` at t along its edge from
// corner 0 to corner 1, then u of the way from there to corner 2 (u = 0: on
// that edge, t = u = 0: at corner 0).
struct Source
{
  bool is_vertex = true;
  std::size_t vertex = 0, face = 0;
  double t = 0, u = 0;

  std::array<double, 3> weights() const { return { { (1 - t) * (1 - u), t * (1 - u), u } }; }
  // Where the library puts the point, as documented: a coordinate up to the
  // traits' barycentric_snapping_tolerance() is 0 (on an edge, at a corner).
  std::array<double, 3> snapped_weights() const
  {
    const double tolerance = CGAL::Surface_mesh_vtp_geodesic_traits<K>::barycentric_snapping_tolerance();
    std::array<double, 3> w = weights();
    for(int pass = 0; pass < 2; ++pass) {
      double sum = 0;
      for(double& c : w) {
        if(!(c > tolerance)) c = 0;
        sum += c;
      }
      for(double& c : w) c /= sum;
    }
    return w;
  }
};

inline Place place_of(const Sliver_mesh& m, const Source& s)
{
  if(s.is_vertex) return place_of_vertex(m, s.vertex);
  const Triangle& f = m.faces[s.face];
  const int c = m.face_chart[s.face];
  const std::array<double, 3> w = s.snapped_weights();
  double x = 0, y = 0, p[3] = { 0, 0, 0 };
  for(int k = 0; k < 3; ++k) {
    const Point_2 q = m.at(f[k], c);
    x += w[k] * q.x();
    y += w[k] * q.y();
    for(int i = 0; i < 3; ++i) p[i] += w[k] * m.placed[f[k]][i];
  }
  return Place{ Point_2(x, y), c, Point_3(p[0], p[1], p[2]) };
}

inline void describe(const Source& s, const Sliver_mesh& m)
{
  if(s.is_vertex) std::fprintf(stderr, "source: vertex %zu", s.vertex);
  else
    std::fprintf(stderr, "source: face %zu (%zu %zu %zu) at t = %.17g, u = %.17g", s.face, m.faces[s.face][0],
                 m.faces[s.face][1], m.faces[s.face][2], s.t, s.u);
}

// What a target checks against: the distance between two places.
struct Target
{
  const char* name;
  double (*distance)(const Sliver_mesh& m, const Place& a, const Place& b);
};

// A documented refusal skips the input (or the path); anything else is a finding.
inline void take_refusal(const std::exception& e, const Sliver_mesh& m, const Target& target)
{
  const char* what = e.what();
  const bool documented = (dynamic_cast<const std::invalid_argument*>(&e) && std::strstr(what, "whose square the number type holds")) ||
                          (dynamic_cast<const std::runtime_error*>(&e) && (std::strstr(what, "shorter than the straight line") ||
                                                                           std::strstr(what, "could not be traced back")));
  if(documented) {
    static const bool print = std::getenv("SMVG_FUZZ_REFUSALS") != nullptr;
    if(print) std::fprintf(stderr, "%s: refused (%zu vertices): %s\n", target.name, m.points.size(), what);
    return;
  }
  std::fprintf(stderr, "%s: undocumented exception: %s\n", target.name, what);
  dump(m);
  std::abort();
}

template <class Geodesic>
void add_source(Geodesic& geodesic, const Mesh& mesh, const Sliver_mesh& m, const Source& s)
{
  if(s.is_vertex) {
    geodesic.add_source(vertex_descriptor(Mesh::size_type(s.vertex)));
    return;
  }
  // The weights in the order of barycentric coordinates: from the source of halfedge(f) on.
  const Mesh::Face_index f(Mesh::size_type(s.face));
  const std::array<double, 3> w = s.weights();
  std::array<double, 3> b{ { 0, 0, 0 } };
  int k = 0;
  for(const Mesh::Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    const std::size_t v = mesh.source(h);
    b[k++] = w[std::find(m.faces[s.face].begin(), m.faces[s.face].end(), v) - m.faces[s.face].begin()];
  }
  geodesic.add_source(f, b);
}

// Every vertex's distance from the source (from every vertex, with
// `every_source`) is the target's.
template <class Rules>
void expect_distances(const Mesh& mesh, const Sliver_mesh& m, const Target& target, const Source& first_source,
                      bool every_source, double tolerance)
{
  const std::size_t n = m.placed.size();
  std::vector<Source> sources(1, first_source);
  if(every_source) {
    sources.assign(n, Source());
    for(std::size_t v = 0; v < n; ++v) sources[v].vertex = v;
  }
  CGAL::Surface_mesh_vtp_geodesic<Mesh, CGAL::Surface_mesh_vtp_geodesic_traits<K, Rules> > geodesic(mesh);
  for(const Source& s : sources) {
    geodesic.clear_sources();
    add_source(geodesic, mesh, m, s);
    geodesic.propagate(smvg::parameters::record_windows(false));
    for(std::size_t v = 0; v < n; ++v) {
      const double d = geodesic.distance(vertex_descriptor(Mesh::size_type(v)));
      const double e = target.distance(m, place_of(m, s), place_of_vertex(m, v));
      if(!(std::abs(d - e) <= tolerance)) {   // NaN and +infinity fail too
        dump(m);
        describe(s, m);
        std::fprintf(stderr, ", rules: %s\n%s: vertex %zu at %.17g, the closed form %.17g "
                             "(relative error %.3g, tolerance %.3g)\n", Rules::name(), target.name, v, d, e,
                     std::abs(d - e) / e, tolerance);
        std::abort();
      }
    }
  }
}

// The shortest path from every vertex to the source: from the vertex to the
// source, and the target's distance long.
inline void expect_paths(const Mesh& mesh, const Sliver_mesh& m, const Target& target, const Source& source,
                         double tolerance)
{
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(mesh);
  add_source(geodesic, mesh, m, source);
  geodesic.propagate();
  const Place at_source = place_of(m, source);
  for(std::size_t v = 0; v < m.placed.size(); ++v) {
    std::vector<Point_3> path;
    try {
      geodesic.shortest_path_points_to_source_points(vertex_descriptor(Mesh::size_type(v)), std::back_inserter(path));
    } catch(const std::runtime_error& e) {
      take_refusal(e, m, target);
      continue;
    }
    double length = 0;
    for(std::size_t i = 1; i < path.size(); ++i) length += std::sqrt(CGAL::squared_distance(path[i - 1], path[i]));
    const double e = target.distance(m, at_source, place_of_vertex(m, v));
    // A vertex source is where the path ends; a point of a face, to rounding.
    const bool at_the_source = !path.empty() && (source.is_vertex ? path.back() == m.placed[source.vertex]
                                                                  : !(std::sqrt(CGAL::squared_distance(path.back(), at_source.placed)) > tolerance));
    if(path.empty() || path.front() != m.placed[v] || !at_the_source || !(std::abs(length - e) <= tolerance + 1e-10 * e)) {
      dump(m);
      describe(source, m);
      std::fprintf(stderr, ", rules: %s\n%s: the path from vertex %zu (%zu points) is %.17g "
                           "long, the closed form %.17g\n", smvg::Vtp_pruning::name(), target.name, v,
                   path.size(), length, e);
      std::abort();
    }
  }
}

// The checks of one input, on the mesh the input built, from `first_source`
// (from every vertex too, if `every_source` and there are at most 40).
inline void check(const Sliver_mesh& m, const Target& target, const Source& first_source, bool every_source,
                  FuzzedDataProvider& in)
{
  every_source = every_source && m.placed.size() <= 40;
  static const bool dump_cases = std::getenv("SMVG_FUZZ_DUMP") != nullptr;   // prints each mesh as OFF
  if(dump_cases) dump(m);

  Mesh mesh;
  for(const Point_3& p : m.placed) mesh.add_vertex(p);
  for(const Triangle& t : m.faces)
    if(mesh.add_face(vertex_descriptor(Mesh::size_type(t[0])), vertex_descriptor(Mesh::size_type(t[1])),
                     vertex_descriptor(Mesh::size_type(t[2]))) == Mesh::null_face())
      std::abort();   // the operations keep a manifold mesh: a bug of the target
  double diagonal = 0;
  {
    const CGAL::Bbox_3 box = CGAL::bbox_3(m.placed.begin(), m.placed.end());
    for(int i = 0; i < 3; ++i) diagonal += (box.max(i) - box.min(i)) * (box.max(i) - box.min(i));
    diagonal = std::sqrt(diagonal);
  }
  const double tolerance = 1e-12 * diagonal;

  // The default rules, or (on a byte left over) one of the rule sets whose
  // pruning differs most: Chen and Han's one angle one split, MMP's edge
  // trimming, VTP with trimming in its pairwise checks.
  const int rules = in.remaining_bytes() > 0 ? in.ConsumeIntegralInRange<int>(0, 7) : 0;
  try {
    switch(rules) {
      case 1: expect_distances<smvg::Chen_han_pruning>(mesh, m, target, first_source, every_source, tolerance); break;
      case 2: expect_distances<smvg::Mmp_trimming>(mesh, m, target, first_source, every_source, tolerance); break;
      case 3: expect_distances<smvg::Vtp_trimming>(mesh, m, target, first_source, every_source, tolerance); break;
      default:
        expect_distances<smvg::Vtp_pruning>(mesh, m, target, first_source, every_source, tolerance);
        expect_paths(mesh, m, target, first_source, tolerance);
        break;
    }
  } catch(const std::exception& e) {
    take_refusal(e, m, target);
  }
}

} // namespace sliver_meshes

#endif // SMVG_FUZZ_SLIVER_MESHES_H
