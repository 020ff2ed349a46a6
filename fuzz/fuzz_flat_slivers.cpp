// libFuzzer target: flat unit squares full of the degenerate faces that broke
// exact geodesic codes (the hostile sweep of fuzz/README.md, 2026-12-22, as a
// fuzzer): T-junctions closed by slivers, needles, flaps on the border,
// zero-length edges.  A k x k grid (k = 1 to 4) is refined by a sequence of
// operations chosen by the input:
//   - split an edge at t of its length (t as small as 1e-16), both faces
//     split: a vertex inside an edge, needles, coincident points (t = 0);
//   - split a face at a point near one of its edges (or on it: a T-junction
//     closed by a sliver);
//   - flip an edge (degenerate flips too);
//   - glue a flap (a zero-area face) on a border edge.
// Optionally the square is then moved rigidly out of z = 0.
//
// Oracle: on a flat convex domain the geodesic distance is the straight line.
// That needs the surface to be the square itself, without folds or spikes,
// and every operation keeps it so, checked in exact predicates on the double
// coordinates (not on the intended points: a split point rounded off its
// edge is the point the library gets):
//   - every face keeps orientation >= 0 and every new point stays in the hull
//     of the face(s) it subdivides, so that the positive faces tile the
//     square and a zero-area face lies along the segment it closes;
//   - a flip needs one of its two faces of positive area: flipping between
//     two collinear faces can join them along a shorter segment than the one
//     they shared and lengthen distances (a = 0, b = 1, c = 2, d = 3 on a
//     line: b no longer meets the points between 0 and 1);
//   - no face is split through its interior when it has zero area (a point
//     beyond the segment would be a spike reached only along the line);
//   - a flap's new point lies on its border edge, which lies on a side of
//     the square (x or y exactly 0 or 1, kept exactly by interpolation).
// Every vertex's distance from a source vertex (every vertex, on a bit, for
// up to 40 vertices; with the default rules or, on a byte left over, those
// of Chen and Han, MMP or VTP-Trimming) must be the straight line to 1e-12 of the bounding
// box's diagonal, about 1.4e-12: the documented limit of double, a few ulps
// of an edge's length across needles (README, "the limit of double"), is
// well inside.  With the default rules, the shortest path from every vertex
// to the first source is traced too: it must run from the vertex to the
// source and be the straight line long, to that tolerance and the 1e-10 of
// its length the library allows a path.  The library may refuse a mesh only
// as documented: an edge too short to square (std::invalid_argument) or a
// distance below the straight line (std::runtime_error, "more precision");
// the input is then skipped; and a path only with "could not be traced
// back", the vertex then skipped (SMVG_FUZZ_REFUSALS=1 prints each refusal).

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
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef std::array<std::size_t, 3> Triangle;
namespace smvg = CGAL::Surface_mesh_vtp_geodesics_3;

const std::size_t none = std::size_t(-1);
const std::size_t max_faces = 200;   // each input in milliseconds

struct Flat_mesh
{
  std::vector<Point_2> points;
  std::vector<Triangle> faces;   // counterclockwise (or zero area)
  std::vector<Point_3> placed;   // the points given to the library
  bool moved = false;            // out of z = 0

  std::size_t face_with_edge(std::size_t u, std::size_t v) const
  {
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int k = 0; k < 3; ++k)
        if(faces[f][k] == u && faces[f][(k + 1) % 3] == v) return f;
    return none;
  }
  bool has_edge(std::size_t u, std::size_t v) const { return face_with_edge(u, v) != none || face_with_edge(v, u) != none; }
  bool nonnegative(std::size_t a, std::size_t b, std::size_t c) const
  {
    return CGAL::orientation(points[a], points[b], points[c]) != CGAL::NEGATIVE;
  }
  bool positive(const Triangle& t) const { return CGAL::orientation(points[t[0]], points[t[1]], points[t[2]]) == CGAL::POSITIVE; }
};

// Relative positions along an edge: the ones that broke codes, and any.
double parameter(FuzzedDataProvider& in)
{
  static const double fixed[] = { 0, 1e-16, 1e-12, 1e-9, 1e-3, 0.5 };
  const int i = in.ConsumeIntegralInRange<int>(0, 6);
  return i < 6 ? fixed[i] : in.ConsumeProbability<double>();
}

bool in_box(const Point_2& p, const std::vector<Point_2>& corners)
{
  for(int i = 0; i < 2; ++i) {
    double lo = corners[0][i], hi = lo;
    for(const Point_2& c : corners) lo = (std::min)(lo, c[i]), hi = (std::max)(hi, c[i]);
    if(p[i] < lo || p[i] > hi) return false;
  }
  return true;
}

// The rounded point and its neighbours one ulp away: the first that keeps
// every new face nonnegative (a rounded point off a sliver's line often
// folds it; one ulp to the other side does not, or lands on the line).
template <class Accepts>
bool place(Flat_mesh& m, const Point_2& p, const std::vector<Point_2>& hull, const Accepts& accepts)
{
  const double x = p.x(), y = p.y();
  const double xs[] = { x, std::nextafter(x, -1.), std::nextafter(x, 2.) }, ys[] = { y, std::nextafter(y, -1.), std::nextafter(y, 2.) };
  for(double px : xs)
    for(double py : ys) {
      const Point_2 q(px, py);
      if(!in_box(q, hull)) continue;
      m.points.push_back(q);
      if(accepts(m.points.size() - 1)) return true;
      m.points.pop_back();
    }
  return false;
}

Point_2 along(const Point_2& a, const Point_2& b, double t) { return Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())); }

void split_edge(Flat_mesh& m, std::size_t f, int k, double t)
{
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const std::size_t g = m.face_with_edge(b, a);
  const std::size_t d = g == none ? none : m.faces[g][0] + m.faces[g][1] + m.faces[g][2] - a - b;
  place(m, along(m.points[a], m.points[b], t), { m.points[a], m.points[b] }, [&](std::size_t p) {
    if(!m.nonnegative(a, p, c) || !m.nonnegative(p, b, c)) return false;
    if(g != none && (!m.nonnegative(b, p, d) || !m.nonnegative(p, a, d))) return false;
    m.faces[f] = { a, p, c };
    m.faces.push_back({ p, b, c });
    if(g != none) {
      m.faces[g] = { b, p, d };
      m.faces.push_back({ p, a, d });
    }
    return true;
  });
}

void split_face(Flat_mesh& m, std::size_t f, int k, double t, double u)
{
  if(!m.positive(m.faces[f])) return;
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const Point_2 e = along(m.points[a], m.points[b], t);
  place(m, along(e, m.points[c], u), { m.points[a], m.points[b], m.points[c] }, [&](std::size_t q) {
    if(!m.nonnegative(a, b, q) || !m.nonnegative(b, c, q) || !m.nonnegative(c, a, q)) return false;
    m.faces[f] = { a, b, q };
    m.faces.push_back({ b, c, q });
    m.faces.push_back({ c, a, q });
    return true;
  });
}

void flip(Flat_mesh& m, std::size_t f, int k)
{
  const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3], c = m.faces[f][(k + 2) % 3];
  const std::size_t g = m.face_with_edge(b, a);
  if(g == none) return;
  const std::size_t d = m.faces[g][0] + m.faces[g][1] + m.faces[g][2] - a - b;
  if(c == d || m.has_edge(c, d)) return;   // a manifold mesh
  if(!m.positive(m.faces[f]) && !m.positive(m.faces[g])) return;
  if(!m.nonnegative(a, d, c) || !m.nonnegative(b, c, d)) return;
  m.faces[f] = { a, d, c };
  m.faces[g] = { b, c, d };
}

void glue_flap(Flat_mesh& m, std::size_t e, double t)
{
  std::vector<std::pair<std::size_t, std::size_t> > border;
  for(const Triangle& tr : m.faces)
    for(int k = 0; k < 3; ++k)
      if(m.face_with_edge(tr[(k + 1) % 3], tr[k]) == none) border.push_back({ tr[k], tr[(k + 1) % 3] });
  const auto [a, b] = border[e % border.size()];
  const Point_2 pa = m.points[a], pb = m.points[b];
  if(!(pa.x() == pb.x() && (pa.x() == 0 || pa.x() == 1)) && !(pa.y() == pb.y() && (pa.y() == 0 || pa.y() == 1)))
    std::abort();   // the border is on the square's sides: a bug of this target
  m.points.push_back(along(pa, pb, t));
  if(!in_box(m.points.back(), { pa, pb })) {
    m.points.pop_back();
    return;
  }
  m.faces.push_back({ b, a, m.points.size() - 1 });
}

Flat_mesh make_mesh(FuzzedDataProvider& in)
{
  Flat_mesh m;
  const int k = in.ConsumeIntegralInRange<int>(1, 4);
  for(int j = 0; j <= k; ++j)
    for(int i = 0; i <= k; ++i) m.points.push_back(Point_2(double(i) / k, double(j) / k));
  for(int j = 0; j < k; ++j)
    for(int i = 0; i < k; ++i) {
      const std::size_t v00 = j * (k + 1) + i, v10 = v00 + 1, v01 = v00 + k + 1, v11 = v01 + 1;
      if(in.ConsumeBool()) {
        m.faces.push_back({ v00, v10, v11 });
        m.faces.push_back({ v00, v11, v01 });
      } else {
        m.faces.push_back({ v00, v10, v01 });
        m.faces.push_back({ v10, v11, v01 });
      }
    }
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
    else glue_flap(m, in.ConsumeIntegral<std::uint16_t>(), parameter(in));
  }
  for(const Point_2& p : m.points) m.placed.push_back(Point_3(p.x(), p.y(), 0));
  m.moved = in.ConsumeBool();
  if(m.moved) {
    // A rotation (a unit quaternion) and a translation within [-1, 1]^3:
    // flat to rounding, out of every coordinate plane.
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
      const double p[3] = { m.points[v].x(), m.points[v].y(), 0 };
      double out[3];
      for(int i = 0; i < 3; ++i) out[i] = r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + shift[i];
      m.placed[v] = Point_3(out[0], out[1], out[2]);
    }
  }
  return m;
}

void dump_off(const Flat_mesh& m, bool placed)
{
  std::fprintf(stderr, "OFF\n%zu %zu 0\n", m.placed.size(), m.faces.size());
  for(std::size_t v = 0; v < m.points.size(); ++v) {
    const Point_3 p = placed ? m.placed[v] : Point_3(m.points[v].x(), m.points[v].y(), 0);
    std::fprintf(stderr, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  }
  for(const Triangle& t : m.faces) std::fprintf(stderr, "3 %zu %zu %zu\n", t[0], t[1], t[2]);
}

// The mesh as the library got it; after a rigid motion, also the square
// before it (whether the failure needs the motion's rounding).
void dump(const Flat_mesh& m)
{
  dump_off(m, true);
  if(!m.moved) return;
  std::fprintf(stderr, "in z = 0, before the rigid motion:\n");
  dump_off(m, false);
}

// A documented refusal skips the input (or the path); anything else is a finding.
void take_refusal(const std::exception& e, const Flat_mesh& m)
{
  const char* what = e.what();
  const bool documented = (dynamic_cast<const std::invalid_argument*>(&e) && std::strstr(what, "whose square the number type holds")) ||
                          (dynamic_cast<const std::runtime_error*>(&e) && (std::strstr(what, "shorter than the straight line") ||
                                                                           std::strstr(what, "could not be traced back")));
  if(documented) {
    static const bool print = std::getenv("SMVG_FUZZ_REFUSALS") != nullptr;
    if(print) std::fprintf(stderr, "fuzz_flat_slivers: refused (%zu vertices): %s\n", m.points.size(), what);
    return;
  }
  std::fprintf(stderr, "fuzz_flat_slivers: undocumented exception: %s\n", what);
  dump(m);
  std::abort();
}

// Every vertex's distance from the source (from each source) is the straight line.
template <class Rules>
void expect_straight_lines(const Mesh& m, const Flat_mesh& fm, std::size_t first_source, bool every_source, double tolerance)
{
  const std::size_t n = fm.placed.size();
  CGAL::Surface_mesh_vtp_geodesic<Mesh, CGAL::Surface_mesh_vtp_geodesic_traits<K, Rules> > geodesic(m);
  for(std::size_t s = every_source ? 0 : first_source; s < (every_source ? n : first_source + 1); ++s) {
    geodesic.clear_sources();
    geodesic.add_source(vertex_descriptor(Mesh::size_type(s)));
    geodesic.propagate(smvg::parameters::record_windows(false));
    for(std::size_t v = 0; v < n; ++v) {
      const double d = geodesic.distance(vertex_descriptor(Mesh::size_type(v)));
      const double e = std::sqrt(CGAL::squared_distance(fm.placed[s], fm.placed[v]));
      if(!(std::abs(d - e) <= tolerance)) {   // NaN and +infinity fail too
        dump(fm);
        std::fprintf(stderr, "source: vertex %zu, rules: %s\nfuzz_flat_slivers: vertex %zu at %.17g, the straight line %.17g "
                             "(relative error %.3g, tolerance %.3g)\n", s, Rules::name(), v, d, e, std::abs(d - e) / e, tolerance);
        std::abort();
      }
    }
  }
}

// The shortest path from every vertex to the source: from the vertex to the
// source, and the straight line long.
void expect_straight_paths(const Mesh& m, const Flat_mesh& fm, std::size_t source, double tolerance)
{
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(m);
  geodesic.add_source(vertex_descriptor(Mesh::size_type(source)));
  geodesic.propagate();
  for(std::size_t v = 0; v < fm.placed.size(); ++v) {
    std::vector<Point_3> path;
    try {
      geodesic.shortest_path_points_to_source_points(vertex_descriptor(Mesh::size_type(v)), std::back_inserter(path));
    } catch(const std::runtime_error& e) {
      take_refusal(e, fm);
      continue;
    }
    double length = 0;
    for(std::size_t i = 1; i < path.size(); ++i) length += std::sqrt(CGAL::squared_distance(path[i - 1], path[i]));
    const double e = std::sqrt(CGAL::squared_distance(fm.placed[source], fm.placed[v]));
    if(path.empty() || path.front() != fm.placed[v] || path.back() != fm.placed[source] ||
       !(std::abs(length - e) <= tolerance + 1e-10 * e)) {
      dump(fm);
      std::fprintf(stderr, "source: vertex %zu, rules: %s\nfuzz_flat_slivers: the path from vertex %zu (%zu points) is %.17g "
                           "long, the straight line %.17g\n", source, smvg::Vtp_pruning::name(), v, path.size(), length, e);
      std::abort();
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const Flat_mesh fm = make_mesh(in);
  const std::size_t n = fm.placed.size();
  const std::size_t first_source = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
  const bool every_source = n <= 40 && in.ConsumeBool();
  static const bool dump_cases = std::getenv("SMVG_FUZZ_DUMP") != nullptr;   // prints each mesh as OFF
  if(dump_cases) dump(fm);

  Mesh m;
  for(const Point_3& p : fm.placed) m.add_vertex(p);
  for(const Triangle& t : fm.faces)
    if(m.add_face(vertex_descriptor(Mesh::size_type(t[0])), vertex_descriptor(Mesh::size_type(t[1])),
                  vertex_descriptor(Mesh::size_type(t[2]))) == Mesh::null_face())
      std::abort();   // the operations keep a manifold mesh: a bug of this target
  double diagonal = 0;
  {
    const CGAL::Bbox_3 box = CGAL::bbox_3(fm.placed.begin(), fm.placed.end());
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
      case 1: expect_straight_lines<smvg::Chen_han_pruning>(m, fm, first_source, every_source, tolerance); break;
      case 2: expect_straight_lines<smvg::Mmp_trimming>(m, fm, first_source, every_source, tolerance); break;
      case 3: expect_straight_lines<smvg::Vtp_trimming>(m, fm, first_source, every_source, tolerance); break;
      default:
        expect_straight_lines<smvg::Vtp_pruning>(m, fm, first_source, every_source, tolerance);
        expect_straight_paths(m, fm, first_source, tolerance);
        break;
    }
  } catch(const std::exception& e) {
    take_refusal(e, fm);
  }
  return 0;
}
