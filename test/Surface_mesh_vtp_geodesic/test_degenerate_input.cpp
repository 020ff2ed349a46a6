// Degenerate and extreme input: zero-area faces (flaps glued on boundary
// edges, T-junctions closed by slivers, several in a row, zero-length
// edges), needles, the whole range of double (scale), non-manifold vertices,
// meshes with removed elements.  On flat convex domains the oracle is the
// straight-line distance, so every digit can be checked; on real meshes a
// zero-area face must not change the distances at the old vertices.

#include "vtp_test_meshes.h"

#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

using namespace vtp_test;

namespace {

typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Geodesic::Face_location Face_location;

double euclid(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// A soup as the tool reads it (oriented, pinch vertices split and glued back
// by the index map), propagated from its vertex 0.
struct Soup_field
{
  Mesh mesh;
  CGAL::Surface_mesh_vtp_geodesics_3::Triangle_soup_conversion conversion;
  std::unique_ptr<Geodesic> geodesic;

  Soup_field(const std::vector<Point_3>& points, const std::vector<std::array<std::size_t, 3> >& triangles)
    : conversion(CGAL::Surface_mesh_vtp_geodesics_3::triangle_soup_to_surface_mesh(points, triangles, mesh)),
      geodesic(new Geodesic(mesh, CGAL::parameters::vertex_index_map(
                                    CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(conversion))))
  {
    geodesic->add_source(vertex_descriptor(0));
    geodesic->propagate();
  }
};

// A triangle soup that is edited, then turned into a Surface_mesh whose
// vertex i is point i and whose face k is triangle k.
struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3> > triangles;

  Mesh mesh() const
  {
    Mesh m;
    for(const Point_3& p : points) m.add_vertex(p);
    for(const auto& t : triangles) {
      const auto f = m.add_face(vd(t[0]), vd(t[1]), vd(t[2]));
      EXPECT_NE(f, Mesh::null_face()) << "triangle " << t[0] << " " << t[1] << " " << t[2];
    }
    return m;
  }

  static vertex_descriptor vd(std::size_t i) { return vertex_descriptor(static_cast<Mesh::size_type>(i)); }

  std::size_t add_point(const Point_3& p)
  {
    points.push_back(p);
    return points.size() - 1;
  }

  // Splits triangle k = (u, v, y) at C = (1 - t) u + t v, lifted by `height`
  // times |uv| towards y (0: C on uv), into (u, v, C) -- zero-area for
  // height 0 (up to the rounding of C), a needle otherwise -- (u, C, y) and
  // (C, v, y).  In the plane z = 0, a split that would fold a face over
  // (rounding puts C on the wrong side) is not made: returns false.
  bool split_edge_of(std::size_t k, int edge, double t, double height = 0)
  {
    const std::array<std::size_t, 3> tri = triangles[k];
    const std::size_t u = tri[edge], v = tri[(edge + 1) % 3], y = tri[(edge + 2) % 3];
    const Vector_3 uv = points[v] - points[u];
    Vector_3 up = CGAL::NULL_VECTOR;
    if(height != 0) {
      const Vector_3 uy = points[y] - points[u];
      const Vector_3 n = CGAL::cross_product(CGAL::cross_product(uv, uy), uv);
      if(n.squared_length() == 0) return false;   // a zero-area face has no side to lift C towards
      up = n * (height * std::sqrt(uv.squared_length()) / std::sqrt(n.squared_length()));
    }
    const Point_3 c = points[u] + t * uv + up;
    if(is_planar()) {
      auto xy = [](const Point_3& p) { return K::Point_2(p.x(), p.y()); };
      for(const auto& abc : {std::array<Point_3, 3>{{points[u], points[v], c}}, std::array<Point_3, 3>{{points[u], c, points[y]}},
                             std::array<Point_3, 3>{{c, points[v], points[y]}}})
        if(CGAL::orientation(xy(abc[0]), xy(abc[1]), xy(abc[2])) == CGAL::NEGATIVE) return false;
    }
    const std::size_t ci = add_point(c);
    triangles[k] = {{u, v, ci}};
    triangles.push_back({{u, ci, y}});
    triangles.push_back({{ci, v, y}});
    return true;
  }

  bool is_planar() const
  {
    for(const Point_3& p : points) if(p.z() != 0) return false;
    return true;
  }

  // Glues the zero-area flap (v, u, C), C = (1 - t) u + t v, on the border
  // edge u -> v of triangle k.
  std::size_t add_flap(std::size_t k, int edge, double t)
  {
    const std::size_t u = triangles[k][edge], v = triangles[k][(edge + 1) % 3];
    const std::size_t c = add_point(points[u] + t * (points[v] - points[u]));
    triangles.push_back({{v, u, c}});
    return c;
  }
};

// The square [0, 1]^2 cut into n x n cells of two triangles each.
Soup flat_square(int n)
{
  Soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) s.add_point(Point_3(double(i) / n, double(j) / n, 0));
  auto at = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      s.triangles.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
      s.triangles.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
    }
  return s;
}

// Makes `count` splits of random faces at random points of their edges,
// `height` as in Soup::split_edge_of.
void split_at_random(Soup& s, int count, unsigned seed, double height)
{
  std::mt19937 rng(seed);
  int made = 0;
  for(int attempt = 0; made < count && attempt < 100 * count; ++attempt) {
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, s.triangles.size() - 1)(rng);
    if(s.split_edge_of(k, attempt % 3, std::uniform_real_distribution<double>(0.05, 0.95)(rng), height)) ++made;
  }
  EXPECT_EQ(made, count);
}

// Which edges of triangle k lie on the border of the soup.
std::vector<int> border_edges(const Soup& s, std::size_t k)
{
  std::map<std::pair<std::size_t, std::size_t>, int> count;
  for(const auto& t : s.triangles)
    for(int e = 0; e < 3; ++e) ++count[std::minmax(t[e], t[(e + 1) % 3])];
  std::vector<int> out;
  for(int e = 0; e < 3; ++e)
    if(count[std::minmax(s.triangles[k][e], s.triangles[k][(e + 1) % 3])] == 1) out.push_back(e);
  return out;
}

// Distances from `source` (a vertex or a face location) to every vertex and
// to `queries`, against the straight-line distance from `at`.
::testing::AssertionResult is_euclidean(const Mesh& m, const Point_3& at, double tol,
                                        const std::function<void(Geodesic&)>& add_source,
                                        const std::vector<Face_location>& queries = {})
{
  Geodesic g(m);
  add_source(g);
  g.propagate();
  std::vector<double> d, ref;
  for(vertex_descriptor v : vertices(m)) {
    d.push_back(g.distance(v));
    ref.push_back(euclid(m.point(v), at));
  }
  ::testing::AssertionResult r = distances_match(d, ref, tol, "straight line");
  if(!r) return r;
  for(const Face_location& q : queries) {
    const double dq = g.distance(q);
    const double eq = euclid(CGAL::Polygon_mesh_processing::construct_point(q, m), at);
    if(!(std::abs(dq - eq) <= tol))
      return ::testing::AssertionFailure() << "query in face " << std::size_t(q.first) << ": got "
                                           << std::setprecision(17) << dq << ", straight line " << eq;
    std::vector<Point_3> path;
    g.shortest_path_points_to_source_points(q, std::back_inserter(path));
    const double length = polyline_length(path);
    if(!(std::abs(length - dq) <= tol))
      return ::testing::AssertionFailure() << "path from face " << std::size_t(q.first) << ": length "
                                           << std::setprecision(17) << length << ", distance " << dq;
  }
  return ::testing::AssertionSuccess();
}

std::vector<Face_location> locations_in_every_face(const Mesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Face_location> out;
  for(auto f : faces(m)) {
    double a = u(rng), b = u(rng);
    if(a + b > 1) { a = 1 - a; b = 1 - b; }
    out.push_back(Face_location(f, {{a, b, 1 - a - b}}));
  }
  return out;
}

// Every kind of source on every degenerate configuration of `s`: its new
// vertices, face points of its zero-area faces and a few other vertices.
void expect_flat_distances(const Soup& s, std::size_t first_new_vertex, const std::string& what)
{
  const Mesh m = s.mesh();
  const double tol = 1e-12 * bbox_diagonal(m);
  const std::vector<Face_location> queries = locations_in_every_face(m, 7);
  std::vector<std::size_t> vertex_sources;
  for(std::size_t v = first_new_vertex; v < s.points.size(); ++v) vertex_sources.push_back(v);
  vertex_sources.push_back(0);
  vertex_sources.push_back(first_new_vertex / 2);
  for(std::size_t v : vertex_sources)
    EXPECT_TRUE(is_euclidean(m, s.points[v], tol, [&](Geodesic& g) { g.add_source(Soup::vd(v)); }, queries))
      << what << ", source vertex " << v;
  // Face and edge points of the zero-area and needle faces (the first faces split or added).
  int checked = 0;
  for(std::size_t k = 0; k < s.triangles.size() && checked < 12; ++k) {
    const auto& t = s.triangles[k];
    const double area = std::sqrt(CGAL::squared_area(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
    if(area > 1e-6) continue;
    ++checked;
    const Mesh::Face_index f(static_cast<Mesh::size_type>(k));
    for(const std::array<double, 3>& b : {std::array<double, 3>{{0.2, 0.3, 0.5}}, std::array<double, 3>{{0.5, 0.5, 0}},
                                          std::array<double, 3>{{0, 0.25, 0.75}}}) {
      const Face_location l(f, b);
      const Point_3 p = CGAL::Polygon_mesh_processing::construct_point(l, m);
      EXPECT_TRUE(is_euclidean(m, p, tol, [&](Geodesic& g) { g.add_source(l); }, queries))
        << what << ", source in face " << k << " at " << b[0] << "," << b[1] << "," << b[2];
    }
  }
}

TEST(Zero_area_faces, flap_on_a_border_edge_from_its_middle_vertex)
{
  // The reproduction of the issue: vertex 2 in the middle of the border edge 0-1.
  Soup s;
  for(const Point_3& p : {Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(1, 0, 0), Point_3(2, 2, 0), Point_3(0, 2, 0)})
    s.add_point(p);
  s.triangles = {{{1, 0, 2}}, {{0, 1, 3}}, {{0, 3, 4}}};
  const Mesh m = s.mesh();
  Geodesic g(m);
  g.add_source(Soup::vd(2));
  g.propagate();
  EXPECT_DOUBLE_EQ(g.distance(Soup::vd(4)), std::sqrt(5.));
  expect_flat_distances(s, 2, "one flap");
}

TEST(Zero_area_faces, flaps_on_many_border_edges_of_a_flat_square)
{
  Soup s = flat_square(6);
  const std::size_t first_new = s.points.size();
  std::mt19937 rng(3);
  const std::size_t n = s.triangles.size();
  for(std::size_t k = 0; k < n; ++k)
    for(int e : border_edges(s, k)) s.add_flap(k, e, std::uniform_real_distribution<double>(0.1, 0.9)(rng));
  expect_flat_distances(s, first_new, "flaps on the border");
}

TEST(Zero_area_faces, t_junctions_closed_by_slivers_inside_a_flat_square)
{
  Soup s = flat_square(5);
  const std::size_t first_new = s.points.size();
  split_at_random(s, 12, 5, 0);
  expect_flat_distances(s, first_new, "slivers inside");
}

TEST(Zero_area_faces, several_slivers_in_a_row_and_zero_length_edges)
{
  Soup s = flat_square(4);
  const std::size_t first_new = s.points.size();
  // Split the same edge again and again: slivers glued to slivers.
  // Faces 8, 10, ... have a horizontal first edge: C lies on it exactly.
  std::size_t k = 8;
  for(int i = 0; i < 4; ++i) {
    ASSERT_TRUE(s.split_edge_of(k, 0, 0.375));
    k = s.triangles.size() - 2;   // (u, C, y): split its edge u-C in turn
  }
  // A sliver split along its own edge (zero-area next to zero-area) and a zero-length edge.
  ASSERT_TRUE(s.split_edge_of(8, 1, 0.5));
  ASSERT_TRUE(s.split_edge_of(2, 0, 0.0));
  expect_flat_distances(s, first_new, "slivers in a row");
}

TEST(Needle_faces, needles_inside_a_flat_square)
{
  Soup s = flat_square(5);
  const std::size_t first_new = s.points.size();
  split_at_random(s, 6, 11, 1e-9);
  split_at_random(s, 6, 13, 1e-15);
  expect_flat_distances(s, first_new, "needles");
}

// Flaps on the border, slivers and needles inside, on top of each other.
Soup mixed_degenerate_square(unsigned seed)
{
  Soup s = flat_square(4);
  std::mt19937 rng(seed);
  const std::size_t n = s.triangles.size();
  for(std::size_t k = 0; k < n; ++k)
    for(int e : border_edges(s, k))
      if(rng() % 2) s.add_flap(k, e, std::uniform_real_distribution<double>(0.1, 0.9)(rng));
  split_at_random(s, 6, seed + 1, 0);
  split_at_random(s, 4, seed + 2, 1e-13);
  split_at_random(s, 4, seed + 3, 0);
  return s;
}

TEST(Zero_area_faces, mixed_degenerate_squares)
{
  for(unsigned seed = 1; seed <= 8; ++seed) {
    const Soup s = mixed_degenerate_square(seed);
    expect_flat_distances(s, 25, "mixed, seed " + std::to_string(seed));
  }
}

// A flat (or rigidly moved flat) convex mesh of the test inputs: every vertex
// distance from the given vertices (all of them if none are given) is the
// straight line, to 1e-12 of the diagonal.
template <class Rules>
void expect_straight_line_from(const char* name, std::vector<int> sources)
{
  Mesh m;
  ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + name, m), Load_status::ok) << name;
  if(sources.empty())
    for(vertex_descriptor v : vertices(m)) sources.push_back(int(v));
  const double tol = 1e-12 * bbox_diagonal(m);
  for(int s : sources) {
    const vertex_descriptor v(static_cast<Mesh::size_type>(s));
    CGAL::Surface_mesh_vtp_geodesic<Mesh, CGAL::Surface_mesh_vtp_geodesic_traits<K, Rules> > g(m);
    g.add_source(v);
    g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
    for(vertex_descriptor w : vertices(m))
      EXPECT_NEAR(g.distance(w), euclid(m.point(w), m.point(v)), tol)
          << name << ", " << Rules::name() << ", from vertex " << v << " to " << w;
  }
}

template <class Rules = CGAL::Surface_mesh_vtp_geodesics_3::Vtp_pruning>
void expect_straight_line_from_every_vertex(const char* name)
{
  expect_straight_line_from<Rules>(name, {});
}

// Found by a sweep of random flat unit squares with T-junctions closed by
// slivers and needles, flaps and zero-length edges (3 of about 900 wrong; one
// of them tilted out of its plane): sources inside an edge of the faces beyond
// their slivers, to rounding.  Seen through those faces a source lies within
// an ulp of the edge, where an ulp along the edge is a wide angle: two windows
// of the source an ulp apart left a fan of directions out (a vertex 8 % and
// 63 % too far), and their boundary rays, crossing at rounding-level lengths,
// trimmed each other by their keys.  Every vertex and a point of every face,
// from every vertex, are the straight line.
TEST(Zero_area_faces, sources_inside_edges_of_the_faces_beyond_slivers)
{
  for(const char* name : {"flat_square_with_slivers_37.off", "flat_square_with_slivers_229.off",
                          "flat_square_with_slivers_181_tilted.off"}) {
    Mesh m;
    ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + name, m), Load_status::ok) << name;
    const double tol = 1e-12 * bbox_diagonal(m);
    const std::vector<Face_location> queries = locations_in_every_face(m, 3);
    for(vertex_descriptor v : vertices(m)) {
      Geodesic g(m);
      g.add_source(v);
      g.propagate();
      for(vertex_descriptor w : vertices(m))
        EXPECT_NEAR(g.distance(w), euclid(m.point(w), m.point(v)), tol) << name << ", from vertex " << v << " to " << w;
      for(const Face_location& q : queries)
        EXPECT_NEAR(g.distance(q), euclid(CGAL::Polygon_mesh_processing::construct_point(q, m), m.point(v)), tol)
          << name << ", from vertex " << v << " to a point of face " << std::size_t(q.first);
    }
  }
}

// Found by fuzz_flat_slivers: a square with slivers, tilted out of its plane,
// where vertex 10 came out 2.3e-11 farther from vertex 6 than the straight
// line (3.0e-11 relative; right with MPFR, and in z = 0).  The source lies
// 4.6e-17 from the line of an edge 0.71 long whose apex C is 5.6e-10 away:
// Rule 1 found another window 2.2e-17 shorter to C, "shorter" for distances
// of 5.6e-10, and cut the source's window at that one's separating point, an
// ulp from its own, which from 4.6e-17 is a fan of 20 degrees.  Distances to
// C there are known to ulps of the edge, not of themselves: Rule 1 takes
// differences below 8 ulps of the edge's length for ties.  Every vertex from
// every vertex is the straight line.
TEST(Zero_area_faces, rule_1_leaves_the_fan_of_a_source_an_ulp_from_an_edge_found_by_fuzzing)
{
  expect_straight_line_from_every_vertex("flat_square_with_slivers_tilted_fuzzed.off");
}

// Found by fuzz_flat_slivers, with the Rule 1 case fixed: a flat square whose
// source (vertex 5) lies 1e-18 from vertex 12 and 1.4e-9 from a corner;
// vertex 14, 0.001 away, came out 4.1e-10 too far (4.1e-7 relative).  On an
// edge 0.5 long, the source's window ended 1e-9 from the corner, with a
// length there 5.6e-17 shorter than that of the window from vertex 12, whose
// interval ran on along the edge: "shorter" by the relative margin for
// lengths of 7e-10, so the source's boundary ray trimmed the other's rays
// beyond, which, from the same point, never cross it.  Pairwise checks take
// differences below 8 ulps of the edge's length for ties.
TEST(Zero_area_faces, pairwise_checks_between_copies_of_a_source_found_by_fuzzing)
{
  expect_straight_line_from_every_vertex("flat_square_with_a_source_beside_a_copy_fuzzed.off");
}

// Found by fuzz_flat_slivers, with both fixes above: a tilted square whose
// source (vertex 12) lies 5.6e-17 from vertex 4, each in the middle of the
// segment 1-7, joined only through the zero-area faces (12, 1, 7) and
// (4, 7, 1); vertex 11 came out 0.70822 (via the corner 2) for the straight
// line, 0.70605, with every rule set (MPFR right).  The window the source
// sends across them onto edge 7-4 has its source an ulp from 4: the rays
// that pass 4 on the far side, into the faces round 4, were a fan through an
// interval rounding left empty.  A vertex within rounding of a window's
// source now carries the source's rays on, as a pseudo-source.
TEST(Zero_area_faces, a_vertex_an_ulp_from_the_source_carries_its_rays_found_by_fuzzing)
{
  expect_straight_line_from_every_vertex("tilted_square_with_a_source_beside_a_copy_fuzzed.off");
}

// The fuzzed squares with the rule sets whose pruning differs most
// (fuzz_flat_slivers tries them too).  Chen and Han's one angle one split
// cut the first square's fan as Rule 1 had (vertex 10 from vertex 6,
// 3.0e-11 too far): its barrier compared the lengths at C by the relative
// margin alone.  So did MMP's edge trimming: on the last square (found with
// the mmp rules) vertex 28 from vertex 34 came out 1e-9 relative too far.
// Both now take ties in the edge's frame, as the pairwise checks do.  On
// the last square (found with the trimming rules, mmp failed too; MPFR
// right) vertex 22 from vertex 13 came out 1.1e-10 too far: its only path
// ran through the pseudo-source window of vertex 20, whose source lies 4e-11
// from an edge of the slivers along the diagonal, in the tie band beside its
// foot.  The trimming's quadratic lost the root at that end of the overlap to
// rounding, and the whole overlap, band included, was cut.  A piece at an end
// of the overlap is now cut only if the window loses at that end too.  The
// next two (found by .ci/run's fuzz step, trimming rules; 7.9e-11 and
// 1.6e-10 off) had the root placed by rounding on the window's own foot,
// its source 4e-11 below the edge: every direction near the perpendicular
// crosses within an ulp of the foot, and the cut took those beyond it.  A
// cut beside a window's foot now stops the tie width short of it.  On the
// last square (trimming and mmp rules; 4.0e-9 too far at vertices 7 and 11
// from vertex 24) two sources lay on an edge's line, one reached from the
// other along it: their windows tie all along beyond both, rounding put the
// root 2e-10 past the second one's foot, and the cut took that window's
// fan.  A cut past a window's foot where it does not lose at the foot now
// stops the tie width short of it too.  On the last square (both trimming
// rule sets; vertex 22 from vertex 28 2.4e-9 relative too far) the source
// lies 1.8e-13 from vertex 11, on a diagonal of slivers 1e-17 from 11: the
// source's windows, unfolded on either side of 11, disagree by 9 ulps there,
// a fan of 2.8e-3 rad lost between them, which 11, emitting beside the
// source, carries on.  Trimming cut 11's windows where the source's were
// shorter, by 2e-13.  Windows whose sources are one point to the engine
// (as close as a vertex beside a source that emits, one reached from the
// other) no longer trim each other.
TEST(Zero_area_faces, the_fuzzed_squares_with_other_rule_sets)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  for(const char* name : { "flat_square_with_slivers_tilted_fuzzed.off", "flat_square_with_a_source_beside_a_copy_fuzzed.off",
                           "tilted_square_with_a_source_beside_a_copy_fuzzed.off", "tilted_square_trimmed_by_mmp_fuzzed.off",
                           "tilted_square_with_a_tie_band_lost_by_trimming_fuzzed.off",
                           "tilted_square_with_two_copies_of_a_pseudo_source_fuzzed.off",
                           "tilted_square_cut_at_a_pseudo_source_foot_fuzzed.off",
                           "tilted_square_with_sources_tied_along_a_line_fuzzed.off",
                           "tilted_square_with_a_vertex_beside_the_source_trimmed_fuzzed.off" }) {
    expect_straight_line_from_every_vertex<R::Chen_han_pruning>(name);
    expect_straight_line_from_every_vertex<R::Mmp_trimming>(name);
    expect_straight_line_from_every_vertex<R::Vtp_trimming>(name);
  }
}

// Found by fuzz_flat_slivers (default, exhaustive and trimming rules, and
// the code of every earlier day): a square whose right side carries a flap
// (vertex 20, 1e-12 up the side, in one zero-area face) and, 1e-16 below
// 20, a cluster of copies of one point in zero-area faces, all on the line
// x = 1.  From any of the copies vertex 20 came out 2e-12, by vertex 5,
// for the straight line 1e-16.  Pencils along the line, their sources on
// it, have rays along the edge, and keys that order nothing: the pairwise
// check took the keys of two of them for ordered and cut the longer one
// (its source a copy 1e-24 away) beyond the other's end, though no window
// went on there.  A source exactly on its edge's line is now on it, as one
// within rounding of it was: the full range of keys, only pointwise tests.
// (The copies lie 1e-24 apart on a unit square, the sources among them
// other than those below are refused: "faces about 1e16 times longer".)
TEST(Zero_area_faces, pencils_along_a_line_of_boundary_flaps_found_by_fuzzing)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  const char* name = "square_with_a_source_on_a_line_of_boundary_flaps_fuzzed.off";
  const std::vector<int> copies = {12, 14, 17, 21, 22, 25, 28, 30, 31, 32, 33};
  expect_straight_line_from<R::Vtp_pruning>(name, copies);
  expect_straight_line_from<R::Exhaustive_pruning>(name, copies);
  expect_straight_line_from<R::Vtp_trimming>(name, copies);
  expect_straight_line_from<R::Without_rule_1_pruning>(name, copies);
}

// Found by fuzz_flat_slivers (default, chen-han, trimming rules; the code of
// every earlier day): a tilted square whose source, vertex 23, lies 5.9e-8
// from vertex 32, 1.05e-7 of the edges beyond (the vertex proximity
// tolerance is 1e-7).  The directions from 23 through 32 are known to an ulp
// over that distance, 2e-9 rad: the windows that meet at 32's shadow left a
// gap 5e-10 wide on a flap 0.56 away, and vertex 24 on it came out 2.5e-11
// too far, by a path bent at the gap's end.  A vertex up to 1000 times the
// proximity tolerance from a window's source now carries its rays on.
TEST(Zero_area_faces, a_vertex_just_beyond_the_proximity_tolerance_of_the_source_found_by_fuzzing)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  const char* name = "tilted_square_with_a_vertex_just_beyond_the_proximity_tolerance_fuzzed.off";
  expect_straight_line_from_every_vertex(name);
  expect_straight_line_from_every_vertex<R::Chen_han_pruning>(name);
  expect_straight_line_from_every_vertex<R::Vtp_trimming>(name);
}

// Found by fuzz_flat_slivers (default, exhaustive, chen-han and no-rules-2-3
// rules, and the code of every earlier day): a tilted square whose vertex 32,
// a copy of vertex 24, is the apex of a boundary flap of near-zero area.
// From 32, its windows reached a face 3e-10 away unfolded along two ways that
// disagree by 1.1e-16 (ulps of the flap's edges, 0.38 long), both 1.6e-17
// from the line of the face's edge.  Rule 1 cut one image at the separating
// point of the other, 1e-16 from where its own line to the apex crosses the
// edge: a fan of 45 degrees, and vertex 12, 0.55 away, came out 1.8e-11 too
// far.  Windows whose sources are one point no longer cut each other.
TEST(Zero_area_faces, a_rule_1_cut_between_two_images_of_the_source_found_by_fuzzing)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  const char* name = "tilted_square_cut_by_rule_1_between_images_of_the_source_fuzzed.off";
  expect_straight_line_from_every_vertex(name);
  expect_straight_line_from_every_vertex<R::Exhaustive_pruning>(name);
  expect_straight_line_from_every_vertex<R::Chen_han_pruning>(name);
  expect_straight_line_from_every_vertex<R::Without_rules_2_3_pruning>(name);
}

// Found by fuzz_flat_slivers (every rule set but mmp, and the code of every
// earlier day): a tilted square whose vertex 11 lies 3.5e-10 from the edge
// from 30 to 4 (a sliver between them), 3.5e-7 from the source, vertex 33, and
// on the straight line from 33 to vertex 7.  The source's windows over the
// edges opposite to it, 11 -> 4 and 30 -> 11, meet at 11's shadow with a gap
// of an ulp seen from 3.5e-7, 3.1e-10 wide at vertex 7, which came out
// 4.2e-12 too far.  11 did not emit beside the source: the ends of the edges
// a window reaches were checked for the windows a face crossing sends on,
// not for the first windows of a source.
TEST(Zero_area_faces, a_vertex_beside_the_source_on_its_opposite_edge_found_by_fuzzing)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  const char* name = "tilted_square_with_a_vertex_beside_the_source_on_its_opposite_edge_fuzzed.off";
  expect_straight_line_from_every_vertex(name);
  expect_straight_line_from_every_vertex<R::Chen_han_pruning>(name);
  expect_straight_line_from_every_vertex<R::Vtp_trimming>(name);
}

// The paths on the first of those meshes and on the needle fan below, from
// every vertex to every vertex.  The walk back from term to term reached
// points where the windows that led there had no parent, and went on by
// other terms, longer than the distance (114 of 414 paths from six
// sources): a step to a point whose best term is longer than what the step
// left is a dead end.  Then (721 + 204 of 14,000 paths refused, 10 longer by
// up to 1.3e-8): a walk through copies of a point crossed windows at the
// copies and went round; a vertex at distance 0 (a copy of the source) was
// no end; and a crossing snapped to a vertex farther than the window said
// (its end placed to the rounding of a 3e-9 edge's frame) made the path
// longer.  Crossing at the point is now a zero step, a vertex at distance 0
// ends the path with a step to the source, and a crossing snaps only to a
// vertex as far as the window says.  On a third mesh, 11 paths were still up
// to 2.5e-8 longer (the walk took a point to lie on the edge of a face beyond
// a sliver, 6e-9 off it): a path whose points make a longer polyline is now
// refused.  Then 136, 7 and 373 of the paths below were still refused: at
// copies of one point, and across clusters of slivers far smaller than the
// distance, terms tie all round and the walk from term to term went round
// in circles there (back through the vertex it started from, through the
// same vertex reached in several faces, past the few ties a fork kept).
// Now a walk passes a vertex once, and where it still fails it follows the
// rays of the windows straight through, as Surazhsky et al. 2005 (Section
// 3.5) trace paths: every path of these meshes is traced, the distance long.
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;

// The points a path passes, each with the faces it is a point of by the
// mesh's connectivity (an edge crossing: both faces of the edge).
struct Path_points
{
  const Geodesic& g;
  const Mesh& m;
  std::vector<Point_3> points;
  std::vector<std::vector<face_descriptor> > faces;
  void operator()(halfedge_descriptor h, double t)
  {
    points.push_back(g.point(h, t));
    faces.push_back({face(h, m)});
    if(!is_border(opposite(h, m), m)) faces.back().push_back(face(opposite(h, m), m));
  }
  void operator()(vertex_descriptor v)
  {
    points.push_back(m.point(v));
    faces.emplace_back();
    for(face_descriptor f : faces_around_target(halfedge(v, m), m)) if(f != Mesh::null_face()) faces.back().push_back(f);
  }
  void operator()(face_descriptor f, const std::array<double, 3>& b)
  {
    points.push_back(g.point(Face_location(f, b)));
    faces.push_back({f});
  }
};

// Whether the segment from p to q lies in a face of m: a face both are
// points of, or (at a vertex inside an edge, which slivers make) a face of
// positive area both lie on to `tol`.
bool on_a_common_face(const Mesh& m, const Point_3& p, const std::vector<face_descriptor>& pf, const Point_3& q,
                      const std::vector<face_descriptor>& qf, double tol)
{
  for(face_descriptor f : pf) if(std::find(qf.begin(), qf.end(), f) != qf.end()) return true;
  for(face_descriptor f : faces(m)) {
    const halfedge_descriptor h = halfedge(f, m);
    const K::Triangle_3 t(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    if(!t.is_degenerate() && CGAL::squared_distance(p, t) <= tol * tol && CGAL::squared_distance(q, t) <= tol * tol)
      return true;
  }
  return false;
}

// The path from v traced back to the vertex source s: it starts at v, ends
// at s, runs from point to point on a common face (to tol), and is the
// distance long to within `length_tol`.
void expect_traced_path(Geodesic& g, const Mesh& m, vertex_descriptor s, vertex_descriptor v, double tol,
                        double length_tol, const std::string& name)
{
  const std::string what = name + ", from vertex " + std::to_string(std::size_t(s)) + " to " + std::to_string(std::size_t(v));
  Path_points path{g, m, {}, {}};
  try {
    g.shortest_path_sequence_to_source_points(v, path);
  } catch(const std::runtime_error& e) {
    ADD_FAILURE() << what << ": " << e.what();
    return;
  }
  ASSERT_FALSE(path.points.empty()) << what;
  EXPECT_EQ(path.points.front(), m.point(v)) << what;
  EXPECT_EQ(path.points.back(), m.point(s)) << what;
  for(std::size_t i = 1; i < path.points.size(); ++i)
    EXPECT_TRUE(on_a_common_face(m, path.points[i - 1], path.faces[i - 1], path.points[i], path.faces[i], tol))
      << what << ": points " << i - 1 << " and " << i;
  EXPECT_NEAR(polyline_length(path.points), g.distance(v), length_tol) << what;
}

TEST(Zero_area_faces, paths_beyond_slivers_are_traced_the_distance_long)
{
  for(const char* name : { "flat_square_with_slivers_37.off", "flat_square_with_a_needle_fan_35.off",
                           "flat_square_with_slivers_43.off", "flat_square_with_slivers_229.off",
                           "flat_square_with_a_source_beside_a_copy_fuzzed.off" }) {
    Mesh m;
    ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + name, m), Load_status::ok);
    const double tol = 1e-12 * bbox_diagonal(m);
    for(vertex_descriptor s : vertices(m)) {
      Geodesic g(m);
      g.add_source(s);
      g.propagate();
      // The library refuses a path longer than its distance by 1e-10 of it.
      for(vertex_descriptor v : vertices(m)) expect_traced_path(g, m, s, v, tol, 1e-10, name);
    }
  }
}

// Found by fuzz_cone_slivers: a cone where vertices 6 and 17-45 are 30
// copies of one point, a chain of zero-length edges in needles to vertices 0
// and 4, 0.035 from the source 8; only copy 17 has faces of positive area.
// The copies' windows cross each edge of the needles ulps apart, one
// crossing per copy: the search took each for a way of its own, spent its
// budget on their orders and refused the paths from every copy but 17, and
// from 4 and 46 beyond them (31 of 49).  Crossings of an edge that close are
// now one way.  The copies at both ends of the chain and amid it, and the
// vertices beyond them:
TEST(Zero_area_faces, paths_along_a_chain_of_copies_found_by_fuzzing)
{
  Mesh m;
  const std::string name = "cone_with_a_chain_of_copies_fuzzed.off";
  ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + name, m), Load_status::ok);
  const double tol = 1e-12 * bbox_diagonal(m);
  const vertex_descriptor s(8);
  Geodesic g(m);
  g.add_source(s);
  g.propagate();
  for(int i : {18, 31, 45, 6, 4, 46, 0}) {
    const vertex_descriptor v(i);
    expect_traced_path(g, m, s, v, tol, 1e-12 * g.distance(v), name);
  }
}

// Seven vertices along one line, joined by needles whose heights are folds
// of rounding size: vertex 45 lies only in three of them, and its corners
// at its neighbours on the line are about 1e-15 wide.  Those neighbours,
// flat to the saddle tolerance, sent no window into such a corner (it lies
// in the shadow a saddle by that much casts), so vertex 45 was unreachable
// (inf, with Gmpfr too: see test_kernels) though 0.044 from vertex 36.  The tips of corners
// narrower than the saddle tolerance are now pseudo-sources.
TEST(Zero_area_faces, a_vertex_only_in_needles_along_a_line_is_reached)
{
  expect_straight_line_from_every_vertex("flat_square_with_a_needle_fan_35.off");
}

// Not every flat-looking mesh is flat: vertex 6 of this corner of a square
// (reduced from a hostile sweep) lies 8e-12 from vertex 5, in three faces
// whose angles at 6 sum to about 1e-12, a spike, so the surface is not the
// plane there and the straight line from 2 is no path.  A path reaches a
// spike along one of its edges: from 5, joined to 2 by an edge, so the
// distance is |2 5| + |5 6|, 1.6e-11 longer than the straight line (512-bit
// MPFR agreed on the mesh before the reduction).
TEST(Zero_area_faces, a_spike_is_reached_along_one_of_its_edges)
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(std::string(SMVG_TEST_DATA_DIR) + "/inputs/flat_square_with_a_spike_swept.off",
                                          points, triangles));
  Mesh m;   // as the tool reads it: the reduction left vertex 4 a pinch of two fans, split and glued back
  const CGAL::Surface_mesh_vtp_geodesics_3::Triangle_soup_conversion c =
    CGAL::Surface_mesh_vtp_geodesics_3::triangle_soup_to_surface_mesh(points, triangles, m);
  const vertex_descriptor s(2), beside(5), spike(6);
  const double via = std::sqrt(CGAL::squared_distance(m.point(s), m.point(beside))) +
                     std::sqrt(CGAL::squared_distance(m.point(beside), m.point(spike)));
  const double straight = std::sqrt(CGAL::squared_distance(m.point(s), m.point(spike)));
  ASSERT_GT(via - straight, 1e-11);
  Geodesic g(m, CGAL::parameters::vertex_index_map(CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(c)));
  g.add_source(s);
  g.propagate();
  EXPECT_NEAR(g.distance(spike), via, 1e-15 * via);
  EXPECT_NEAR(g.distance(beside), std::sqrt(CGAL::squared_distance(m.point(s), m.point(beside))), 1e-15);
}

// Every rule set handles them alike (they share the emission, not the pruning).
template <class Rules>
void expect_rule_set_is_euclidean(const Soup& s, std::size_t first_new_vertex)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<K, Rules> Traits;
  const Mesh m = s.mesh();
  const double tol = 1e-12 * bbox_diagonal(m);
  for(std::size_t v = first_new_vertex; v < s.points.size(); ++v) {
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits> g(m);
    g.add_source(Soup::vd(v));
    g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
    std::vector<double> d, ref;
    for(vertex_descriptor w : vertices(m)) { d.push_back(g.distance(w)); ref.push_back(euclid(m.point(w), s.points[v])); }
    EXPECT_TRUE(distances_match(d, ref, tol, "straight line")) << Rules::name() << ", source vertex " << v;
  }
}

TEST(Zero_area_faces, every_rule_set_on_a_mixed_square)
{
  namespace R = CGAL::Surface_mesh_vtp_geodesics_3;
  const Soup s = mixed_degenerate_square(9);
  expect_rule_set_is_euclidean<R::Exhaustive_pruning>(s, 25);
  expect_rule_set_is_euclidean<R::Chen_han_pruning>(s, 25);
  expect_rule_set_is_euclidean<R::Mmp_trimming>(s, 25);
  expect_rule_set_is_euclidean<R::Vtp_trimming>(s, 25);
  expect_rule_set_is_euclidean<R::Without_rules_2_3_pruning>(s, 25);
}

TEST(Zero_area_faces, slivers_do_not_change_the_distances_of_a_real_mesh)
{
  const std::shared_ptr<const Mesh> original = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(original);
  Soup s;
  for(vertex_descriptor v : vertices(*original)) s.add_point(original->point(v));
  for(auto f : faces(*original)) {
    std::array<std::size_t, 3> t;
    int i = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, *original), *original)) t[i++] = std::size_t(v);
    s.triangles.push_back(t);
  }
  const std::size_t n = s.points.size(), first_face = 100;
  const std::array<std::size_t, 3> split = s.triangles[first_face];
  s.split_edge_of(first_face, 0, 0.3);   // vertex n, at 0.3 from corner 0 to corner 1
  split_at_random(s, 200, 17, 0);
  const Mesh m = s.mesh();
  const double tol = 1e-12 * bbox_diagonal(m);
  for(std::size_t source : {std::size_t(0), std::size_t(1000)}) {
    const std::vector<double> before = vtp_distances(*original, Soup::vd(source));
    const std::vector<double> after = vtp_distances(m, Soup::vd(source));
    EXPECT_TRUE(distances_match(std::vector<double>(after.begin(), after.begin() + n), before, tol, "without slivers"))
      << "source " << source;
  }
  // The new vertex is the point of the original edge it was put on.
  const Mesh::Face_index f(static_cast<Mesh::size_type>(first_face));
  std::array<double, 3> b{{0, 0, 0}};
  int corner = 0;
  for(auto h : halfedges_around_face(halfedge(f, *original), *original)) {
    if(std::size_t(source(h, *original)) == split[0]) b[corner] = 0.7;
    if(std::size_t(source(h, *original)) == split[1]) b[corner] = 0.3;
    ++corner;
  }
  Geodesic from_edge_point(*original);
  from_edge_point.add_source(Face_location(f, b));
  from_edge_point.propagate();
  std::vector<double> before;
  for(vertex_descriptor v : vertices(*original)) before.push_back(from_edge_point.distance(v));
  const std::vector<double> after = vtp_distances(m, Soup::vd(n));
  EXPECT_TRUE(distances_match(std::vector<double>(after.begin(), after.begin() + n), before, tol, "from the edge point"));
}

// Needles of every height down to rounding, sources at their apexes and at
// points within a hair of a vertex or an edge: the directions of rays that
// graze vertices there are known only to rounding over tiny distances, and
// windows a hair wide carry the only straight paths past such a vertex.
// (These failed with a window-length-only drop rule, without the vertex
// proximity rule, and with the ray through the shared vertex of the input
// and output edges computed: errors up to 6 % of the diagonal.)
TEST(Needle_faces, sources_a_hair_from_lines_and_vertices)
{
  std::size_t runs = 0;
  for(unsigned seed = 1; seed <= 300; ++seed) {
    const int n = 3 + seed % 6;
    Soup s = flat_square(n);
    for(double h : {1e-15, 1e-13, 3e-13, 1e-12, 3e-12, 1e-11, 1e-9}) split_at_random(s, 1 + seed % 3, seed * 7 + unsigned(h * 1e14), h);
    if(seed % 4 == 0) split_at_random(s, 3, seed, 0);
    const Mesh m = s.mesh();
    const double tol = 1e-12 * bbox_diagonal(m);
    auto expect_straight = [&](Geodesic& g, const Point_3& at, const std::string& what) {
      g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
      std::vector<double> d, ref;
      for(vertex_descriptor w : vertices(m)) { d.push_back(g.distance(w)); ref.push_back(euclid(m.point(w), at)); }
      EXPECT_TRUE(distances_match(d, ref, tol, "straight line")) << "seed " << seed << ", " << what;
      ++runs;
    };
    for(std::size_t v = std::size_t((n + 1) * (n + 1)); v < s.points.size(); ++v) {
      Geodesic g(m);
      g.add_source(Soup::vd(v));
      expect_straight(g, s.points[v], "source vertex " + std::to_string(v));
    }
    std::mt19937 rng(seed);
    for(int k = 0; k < 20; ++k) {
      const Mesh::Face_index f(static_cast<Mesh::size_type>(rng() % num_faces(m)));
      const double a = std::ldexp(1.0, -int(rng() % 22) - 18), b = (rng() % 2) ? a : 0.5;
      const Face_location l(f, {{1 - a - b, a, b}});
      Geodesic g(m);
      g.add_source(l);
      expect_straight(g, CGAL::Polygon_mesh_processing::construct_point(l, m),
                      "source in face " + std::to_string(std::size_t(f)) + " at " + std::to_string(a));
    }
  }
  EXPECT_GT(runs, std::size_t(8000));
}

// ---------------------------------------------------------------------------
// Scale: the whole range of double

Mesh scaled_copy(const Mesh& m, double factor)
{
  Mesh s = m;
  for(vertex_descriptor v : vertices(s)) s.point(v) = Point_3(factor * m.point(v).x(), factor * m.point(v).y(), factor * m.point(v).z());
  return s;
}

struct Field_sample
{
  std::vector<double> vertex;   // distances at every vertex
  std::vector<double> point;    // at points of a few faces
  double path_length = 0;       // of the path from one of those points
  double bounded_max = 0;       // largest finite distance within maximum_distance
};

// `factor`: the scale of m, divided out of the path's points before they
// are measured (squares of tiny or huge coordinates under- or overflow).
Field_sample sample(const Mesh& m, double factor)
{
  Geodesic g(m);
  g.add_source(vertex_descriptor(0));
  g.add_source(Face_location(Mesh::Face_index(100), {{0.2, 0.3, 0.5}}));
  g.propagate();
  Field_sample r;
  for(vertex_descriptor v : vertices(m)) r.vertex.push_back(g.distance(v));
  for(int f = 0; f < 5000; f += 997) r.point.push_back(g.distance(Face_location(Mesh::Face_index(f), {{0.6, 0.3, 0.1}})));
  std::vector<Point_3> path;
  g.shortest_path_points_to_source_points(Face_location(Mesh::Face_index(2000), {{0.6, 0.3, 0.1}}), std::back_inserter(path));
  for(Point_3& p : path) p = Point_3(p.x() / factor, p.y() / factor, p.z() / factor);
  r.path_length = polyline_length(path);
  g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(0.3 * factor));
  for(vertex_descriptor v : vertices(m))
    if(std::isfinite(g.distance(v))) r.bounded_max = std::max(r.bounded_max, g.distance(v));
  return r;
}

// Closed surfaces made only of zero-area faces: every distance runs along
// their line (a pencil along the line went round them for ever).
TEST(Zero_area_faces, closed_surfaces_of_collinear_faces)
{
  Soup pillow;   // two faces glued along their three collinear edges
  for(double x : {0., 1., 2.}) pillow.add_point(Point_3(x, 0, 0));
  pillow.triangles = {{{0, 1, 2}}, {{0, 2, 1}}};
  Soup tetrahedron;   // four collinear points
  for(double x : {0., 1., 2., 3.}) tetrahedron.add_point(Point_3(x, 0, 0));
  tetrahedron.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 1}}, {{1, 3, 2}}};
  for(const Soup* s : {&pillow, &tetrahedron}) {
    const Mesh m = s->mesh();
    for(std::size_t source = 0; source < s->points.size(); ++source) {
      Geodesic g(m);
      g.add_source(Soup::vd(source));
      g.propagate();
      for(std::size_t v = 0; v < s->points.size(); ++v)
        EXPECT_EQ(g.distance(Soup::vd(v)), euclid(s->points[v], s->points[source]))
          << s->points.size() << " points, source " << source << ", vertex " << v;
    }
  }
}

// The same tetrahedron flattened to a sliver thinner than rounding: a turn
// round it ties with the shorter paths, so windows went round it for ever
// (1e-17) or 200,000 times (1e-10); a ray that crossed more edges than the
// mesh has crossed one twice and carries no shortest path.
TEST(Zero_area_faces, closed_slivers_thinner_than_rounding)
{
  for(double thickness : {1e-300, 1e-17, 1e-10, 1e-3}) {
    Soup s;
    for(const Point_3& p : {Point_3(0, 0, 0), Point_3(1, thickness, 0), Point_3(2, 0, thickness), Point_3(3, 0, 0)})
      s.add_point(p);
    s.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 1}}, {{1, 3, 2}}};
    const Mesh m = s.mesh();
    for(std::size_t source = 0; source < 4; ++source) {
      Geodesic g(m);
      g.add_source(Soup::vd(source));
      g.propagate();
      EXPECT_LT(g.statistics().windows_propagated, 100u) << "thickness " << thickness;
      const std::vector<double> ref = smsp_distances(m, Soup::vd(source));
      for(std::size_t v = 0; v < 4; ++v)
        EXPECT_NEAR(g.distance(Soup::vd(v)), ref[v], 1e-15) << "thickness " << thickness << ", source " << source << ", vertex " << v;
    }
  }
}

// A closed component of eight nearly collinear faces round points 7.7e-10
// apart (in flat_square_with_slivers_37.off as CGAL's read_polygon_mesh
// reads it: it drops the faces joining it to the square) and, not connected
// to it, a 4 x 4 grid.  The windows that tie round the component stopped
// only at the edges of the whole mesh, and grew about tenfold per row of
// the grid: 46,590 here, 4.3 million with the square's other components, no
// end in sight with a 10 x 10 grid.  A ray stops at the edges of its own
// component now, so the grid changes nothing.
TEST(Zero_area_faces, a_closed_sliver_component_beside_a_larger_mesh)
{
  Soup s;
  for(const Point_3& p : {Point_3(0.51450348814172608, 0.70183083312950767, 0), Point_3(0.51706292722555924, 0.64921274485826042, 0),
                          Point_3(0.51706292722555824, 0.64921274485828151, 0), Point_3(0.51706292722214564, 0.64921274492843895, 0),
                          Point_3(0.52730068356089321, 0.43874039177325025, 0), Point_3(0.51365034178044655, 0.71937019588662521, 0)})
    s.add_point(p);
  s.triangles = {{{5, 0, 4}}, {{5, 2, 1}}, {{2, 4, 1}}, {{2, 3, 4}}, {{0, 1, 4}}, {{5, 1, 0}}, {{3, 5, 4}}, {{2, 5, 3}}};
  Soup with_grid = s;
  const std::size_t k = 4, first = with_grid.points.size();
  for(std::size_t j = 0; j <= k; ++j)
    for(std::size_t i = 0; i <= k; ++i) with_grid.add_point(Point_3(double(i) / k, double(j) / k, 5));
  for(std::size_t j = 0; j < k; ++j)
    for(std::size_t i = 0; i < k; ++i) {
      const std::size_t a = first + j * (k + 1) + i, c = a + k + 1;
      with_grid.triangles.push_back({{a, a + 1, c + 1}});
      with_grid.triangles.push_back({{a, c + 1, c}});
    }
  std::size_t windows[2];
  for(int grid = 0; grid < 2; ++grid) {
    const Mesh m = (grid ? with_grid : s).mesh();
    Geodesic g(m);
    g.add_source(Soup::vd(4));
    g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
    windows[grid] = g.statistics().windows_propagated;
    for(std::size_t v = 0; v < s.points.size(); ++v)
      EXPECT_NEAR(g.distance(Soup::vd(v)), euclid(s.points[v], s.points[4]), 1e-15) << "grid " << grid << ", vertex " << v;
    for(std::size_t v = s.points.size(); v < (grid ? with_grid.points.size() : 0); ++v)
      EXPECT_EQ(g.distance(Soup::vd(v)), std::numeric_limits<double>::infinity()) << "vertex " << v;
  }
  EXPECT_EQ(windows[1], windows[0]);
  EXPECT_LT(windows[0], 1000u);
}

// Glued copies of a pinch vertex and distinct vertices at one point (a
// zero-length edge of a zero-area face): the path walks from one to the
// other and on, and never into the dead end beyond (it threw before).
TEST(Non_manifold_vertices, paths_through_pinches_and_zero_length_edges)
{
  const std::vector<Point_3> points = {Point_3(1, 1, 1), Point_3(1, -1, -1), Point_3(-1, 0, -1), Point_3(-1, -1, 0),
                                       Point_3(-1, 0, 0), Point_3(0, 0, 0), Point_3(0, 0, 0), Point_3(0, 0, -1)};
  // Vertices 0 and 5 are pinches; 5 and 6 are at one point, joined by an edge of face 3 (zero area).
  const std::vector<std::array<std::size_t, 3> > triangles = {{{0, 1, 2}}, {{0, 3, 1}}, {{0, 4, 5}}, {{5, 6, 7}}};
  const Soup_field field(points, triangles);
  ASSERT_FALSE(field.conversion.split_vertices.empty());
  const Mesh& m = field.mesh;
  const Geodesic& g = *field.geodesic;
  const double sqrt3 = std::sqrt(3.);
  EXPECT_DOUBLE_EQ(g.distance(Soup::vd(5)), sqrt3);
  EXPECT_DOUBLE_EQ(g.distance(Soup::vd(6)), sqrt3);
  EXPECT_DOUBLE_EQ(g.distance(Soup::vd(7)), sqrt3 + 1);
  for(vertex_descriptor v : vertices(m)) {
    std::vector<Point_3> path;
    ASSERT_NO_THROW(g.shortest_path_points_to_source_points(v, std::back_inserter(path))) << "vertex " << std::size_t(v);
    ASSERT_FALSE(path.empty());
    const double length = polyline_length(path);
    EXPECT_NEAR(length, g.distance(v), 1e-14) << "vertex " << std::size_t(v);
    EXPECT_EQ(path.front(), m.point(v));
    EXPECT_EQ(path.back(), points[0]);
  }
}

// Found by fuzz_read_mesh: vertices 6 and 10 at one point, joined by two
// zero-area faces; vertex 6 also lies inside an edge of face 4, a corner of
// which is vertex 10.  The step from 10 to 6 there is a rounding error long
// and tied with the true one, to the source: taken, it led the path away
// (35.1147 long for a distance of 35.0754).
TEST(Zero_area_faces, paths_through_coincident_vertices_found_by_fuzzing)
{
  Soup s;
  s.points = {Point_3(42.955100000020003, 34.579099994907004, 10.841098785),
              Point_3(43.258897859809998, 34.808495441829997, 10.833141261530001),
              Point_3(43.011157279560003, 68.692079874719994, 10.836392459340001),
              Point_3(43.0896664833, 54.624109919710001, 10.817997400019999),
              Point_3(43.048813420400002, 34.48220500395, 10.816795812960001),
              Point_3(42.755100000002003, 34.691039937355001, 10.83639245),
              Point_3(43.258897859809998, 3.4808945441829997, 10.833141263530001),
              Point_3(46.011157206750902, 0.39462079874709999, 10.836392459240001),
              Point_3(43.0896664833, 3420461.9919710001, 10001),
              Point_3(42.955100000002005, 5.5790999997400021, 10.841098785),
              Point_3(43.258897859809998, 3.4808945441829997, 10.833141263530001),
              Point_3(43.011157206750902, 7, 9)};
  s.triangles = {{{4, 1, 6}}, {{6, 2, 3}}, {{5, 8, 6}}, {{10, 4, 6}}, {{11, 10, 7}},
                 {{10, 0, 4}}, {{6, 8, 7}}, {{10, 6, 7}}, {{10, 11, 9}}, {{3, 5, 6}}};
  const Mesh m = s.mesh();
  Geodesic g(m);
  g.add_source(Soup::vd(0));
  g.propagate();
  EXPECT_DOUBLE_EQ(g.distance(Soup::vd(10)), euclid(s.points[0], s.points[10]));
  for(vertex_descriptor v : vertices(m)) {
    std::vector<Point_3> path;
    ASSERT_NO_THROW(g.shortest_path_points_to_source_points(v, std::back_inserter(path))) << "vertex " << std::size_t(v);
    const double length = polyline_length(path);
    EXPECT_NEAR(length, g.distance(v), 1e-12 * g.distance(v)) << "vertex " << std::size_t(v);
  }
}

// Found by fuzz_read_mesh: flat meshes where a few real triangles hang on
// lines of zero-area faces, glued at pinch vertices.  A shortest path runs
// along such a line from a vertex inside an edge to one that is no corner
// of its face.  The walk back from a vertex searched only the faces it is a
// corner or a registered edge point of, skipped every window of a
// zero-area face, and so took a step longer than the distance: a path of 5
// for a distance of 3, of 2 + 2 sqrt(5) for 2 + sqrt(5).
TEST(Zero_area_faces, paths_along_lines_of_zero_area_faces_found_by_fuzzing)
{
  struct Case
  {
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3> > triangles;
    std::vector<std::pair<Point_3, double> > distances;   // where the path went wrong
  };
  const double sqrt5 = std::sqrt(5.0);
  const std::vector<Case> cases = {
    {{Point_3(4, -2, 0), Point_3(6, 0, 0), Point_3(4, 0, 1.401298464324817e-45), Point_3(4, 0, 0), Point_3(2, 0, 0),
      Point_3(2.0000076293945312, 0, 0), Point_3(4, 3.587324068671532e-43, 0), Point_3(1.0000005960464478, 0, 0),
      Point_3(5, 0, 0), Point_3(1, 0, 0), Point_3(3, 0, 0), Point_3(3, 4.595362131968232e-40, 0), Point_3(3, 2, 0)},
     {{{0, 1, 2}}, {{0, 3, 4}}, {{5, 6, 7}}, {{6, 1, 8}}, {{3, 8, 9}}, {{9, 8, 10}}, {{11, 8, 12}}, {{9, 10, 12}}},
     {{Point_3(3, 0, 0), 3}, {Point_3(3, 2, 0), 5}, {Point_3(5, 0, 0), 3}}},
    {{Point_3(4, -2, 0), Point_3(6, 0, 0), Point_3(4, 0, 0), Point_3(2, 0, 4), Point_3(1, 0, 0), Point_3(4, 0, 0),
      Point_3(5, 0, 0), Point_3(3, 2, 0)},
     {{{0, 1, 2}}, {{0, 2, 3}}, {{3, 2, 4}}, {{2, 1, 6}}, {{2, 6, 4}}, {{4, 6, 5}}, {{5, 6, 7}}, {{4, 5, 7}}},
     {{Point_3(3, 2, 0), 2 + sqrt5}, {Point_3(5, 0, 0), sqrt5}}}};
  for(const Case& c : cases) {
    const Soup_field field(c.points, c.triangles);
    const Mesh& m = field.mesh;
    const Geodesic& g = *field.geodesic;
    for(const auto& expected : c.distances) {
      bool found = false;
      for(vertex_descriptor v : vertices(m))
        if(m.point(v) == expected.first) { found = true; EXPECT_DOUBLE_EQ(g.distance(v), expected.second) << m.point(v); }
      EXPECT_TRUE(found) << expected.first;
    }
    for(vertex_descriptor v : vertices(m)) {
      std::vector<Point_3> path;
      ASSERT_NO_THROW(g.shortest_path_points_to_source_points(v, std::back_inserter(path))) << m.point(v);
      ASSERT_FALSE(path.empty()) << m.point(v);
      EXPECT_NEAR(polyline_length(path), g.distance(v), 1e-14 * g.distance(v)) << m.point(v);
      EXPECT_EQ(path.back(), c.points[0]);
    }
  }
}

// Found by fuzz_read_mesh (a binary STL): a cluster of faces 1e-31 across,
// 1.9e31 from the source, glued to it at pinch vertices.  Every distance in
// the cluster is the same double, the walk from term to term went round in
// circles there and threw; a path along edges whose every step is tight to
// rounding is a shortest path to rounding.
TEST(Non_manifold_vertices, paths_through_a_cluster_whose_distances_tie_to_rounding)
{
  const std::vector<Point_3> points = {
    Point_3(-1, -1, -1.9280020297837463e+31),
    Point_3(3.0824362319753001e-41, 1, -1.0000003576278687),
    Point_3(1, -1, -1),
    Point_3(-1, 1, -1),
    Point_3(1, 1, -1),
    Point_3(-1, -1, -1),
    Point_3(-1, -1, 1),
    Point_3(-1, 1, 1),
    Point_3(1.1754943508222875e-38, 5.8315540060324419e-39, 1.7586497514255317e-38),
    Point_3(3.2441361879839703e-19, 4.4841550858394146e-44, 0),
    Point_3(1.7586497514255317e-38, 1.7586497514255317e-38, 5.8315540060324419e-39),
    Point_3(1.7586497514255317e-38, 5.8315540060324419e-39, 5.8315540060324419e-39),
    Point_3(3.2441361879839703e-19, -4.4841550858394146e-44, 2.6764800668604006e-43),
    Point_3(1.7586497514255317e-38, 1.7586497514255317e-38, 1.7586497514255317e-38),
    Point_3(5.8315540060324419e-39, 1.7586497514255317e-38, 5.8315540060324419e-39),
    Point_3(1.7586497514255317e-38, 1.1479437019748901e-41, 0),
    Point_3(0, 2.2779507836064226e-41, 2.2779507836064226e-41),
    Point_3(2.2779507836064226e-41, 2.2779507836064226e-41, 6.8697255915059832e-41),
    Point_3(1, 1, 1),
    Point_3(1, -1, 1)};
  const std::vector<std::array<std::size_t, 3> > triangles = {{{0, 1, 2}}, {{2, 3, 4}}, {{5, 6, 3}}, {{3, 6, 7}}, {{2, 8, 9}}, {{10, 11, 12}}, {{13, 14, 12}}, {{15, 16, 17}}, {{18, 6, 19}}, {{18, 7, 6}}};
  const Soup_field field(points, triangles);
  const Mesh& m = field.mesh;
  const Geodesic& g = *field.geodesic;
  std::size_t reached = 0;
  for(vertex_descriptor v : vertices(m)) {
    std::vector<Point_3> path;
    ASSERT_NO_THROW(g.shortest_path_points_to_source_points(v, std::back_inserter(path))) << "vertex " << std::size_t(v);
    if(std::isinf(g.distance(v))) { EXPECT_TRUE(path.empty()); continue; }
    ++reached;
    const double length = polyline_length(path);
    EXPECT_NEAR(length, g.distance(v), 1e-14 * g.distance(v)) << "vertex " << std::size_t(v);
    EXPECT_EQ(path.back(), points[0]);
  }
  EXPECT_GT(reached, 10u);
}

// Found by fuzz_read_mesh (a binary PLY, its tip edges here 1e-100 long
// instead of 1e-153, which is now refused: see Scale.*): needles 56 long,
// from a cluster of vertices near the origin to an ordinary patch.  In the
// frame of a needle's long edge, the tip edge's direction was (L - cx) /
// |CB|, every digit lost: windows crossed into the cluster with their source
// at the origin of the frame, and the cluster came out at 21.76, less than
// its straight-line distance 56.51.  The direction is now read off the angle
// at the tip's vertex, and a face's area comes from its best-conditioned
// corner.  The reference values are those of the same propagation with MPFR
// (and long double).
TEST(Needle_faces, needle_tips_far_smaller_than_the_mesh_found_by_fuzzing)
{
  const std::vector<Point_3> points = {
    Point_3(43.157371847310003, 34.840242382939998, 10.838595243509999),
    Point_3(42.985400000010003, 34.827499999659999, 10.832000731999999),
    Point_3(42.929000000000002, 34.758399999700003, 10.847301483000001),
    Point_3(42.885499999970001, 34.704300000330001, 10.852298737),
    Point_3(43.041291028259998, 34.785024470890001, 10.83723942966),
    Point_3(42.862000000019997, 34.640700000339997, 10.860298157000001),
    Point_3(42.97115235895, 34.715108818639997, 2.3831541615488492e-38),
    Point_3(1.355648345205779e-100, 1.3110016769084072e-206, 1.3454695155754685e-100),
    Point_3(1.2027132527684333e-100, 1.3110016768516208e-206, 1.420052922887471e-100),
    Point_3(1.2027155288733934e-100, 1.2027155289081236e-100, 1.4264657508614955e-100),
    Point_3(1.3518823435668588e-100, 1.351882343601589e-100, 1.5010491581908637e-100),
    Point_3(1.5756325655202312e-100, 1.5010491582429598e-100, 10.817924803952431)};
  const std::vector<std::array<std::size_t, 3> > triangles = {
    {{4, 1, 6}}, {{6, 2, 3}}, {{5, 8, 6}}, {{10, 4, 6}}, {{11, 10, 7}}, {{10, 0, 4}},
    {{6, 8, 7}}, {{10, 6, 7}}, {{10, 11, 9}}, {{3, 5, 6}}, {{2, 6, 1}}, {{9, 0, 10}}};
  const Soup_field field(points, triangles);
  const Mesh& m = field.mesh;
  const Geodesic& g = *field.geodesic;
  std::size_t cluster = 0;
  for(vertex_descriptor v : vertices(m)) {
    const double d = g.distance(v);
    EXPECT_GE(d, euclid(points[0], m.point(v)) * (1 - 1e-15)) << m.point(v);
    if(m.point(v).z() < 1 && m.point(v).x() < 1) { ++cluster; EXPECT_NEAR(d, 56.514390918788393, 1e-13 * d) << m.point(v); }
    if(m.point(v) == points[11]) EXPECT_NEAR(d, 67.33231572274083, 1e-13 * d);
    std::vector<Point_3> path;
    ASSERT_NO_THROW(g.shortest_path_points_to_source_points(v, std::back_inserter(path))) << m.point(v);
    EXPECT_NEAR(polyline_length(path), d, 1e-13 * d) << m.point(v);
  }
  EXPECT_EQ(cluster, 4u);
}

// A needle cone: six faces round an apex far above a small rim, an angle
// sum of 3.2e-5 rad.  Rays that went once round the apex crossed one of its
// edges twice and carry no shortest path; before that rule, about 36 /
// (angle sum) windows (a million) went round it.
TEST(Needle_faces, windows_do_not_wind_round_a_needle_cone)
{
  Soup s;
  const double pi = std::acos(-1.);
  for(int i = 0; i < 6; ++i) s.add_point(Point_3(0.5 * std::cos(i * pi / 3), 0.5 * std::sin(i * pi / 3), 0));
  const std::size_t apex = s.add_point(Point_3(0, 0, 92500));
  for(std::size_t i = 0; i < 6; ++i) s.triangles.push_back({{i, (i + 1) % 6, apex}});
  const Mesh m = s.mesh();
  Geodesic g(m);
  g.add_source(Soup::vd(0));
  g.propagate();
  EXPECT_LT(g.statistics().windows_propagated, 100u);
  EXPECT_GT(g.statistics().pruned_repeated_crossing, 0u);
  const std::vector<double> ref = smsp_distances(m, Soup::vd(0));
  for(vertex_descriptor v : vertices(m))
    EXPECT_NEAR(g.distance(v), ref[std::size_t(v)], 1e-15 * bbox_diagonal(m)) << "vertex " << std::size_t(v);
  // On the rim, the distances are those of the flat hexagon, round the rim or across.
  EXPECT_NEAR(g.distance(Soup::vd(1)), 0.5, 1e-15);
}

TEST(Scale, power_of_two_scales_give_bit_identical_distances)
{
  const std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const Field_sample unit = sample(*m, 1);
  // From the smallest scale whose coordinates are still normal numbers to the largest whose
  // distances are still finite.
  for(int e : {-1000, -600, -40, 7, 300, 1020}) {
    const double f = std::ldexp(1., e);
    const Field_sample s = sample(scaled_copy(*m, f), f);
    for(std::size_t i = 0; i < unit.vertex.size(); ++i)
      ASSERT_EQ(s.vertex[i], unit.vertex[i] * f) << "2^" << e << ", vertex " << i;
    for(std::size_t i = 0; i < unit.point.size(); ++i) EXPECT_EQ(s.point[i], unit.point[i] * f) << "2^" << e;
    EXPECT_EQ(s.path_length, unit.path_length) << "2^" << e;
    EXPECT_EQ(s.bounded_max, unit.bounded_max * f) << "2^" << e;
  }
}

TEST(Scale, any_scale_gives_the_scaled_distances)
{
  const std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const Field_sample unit = sample(*m, 1);
  // The scaled coordinates are rounded: the distances agree to rounding.
  for(double f : {1e-300, 1e-150, 1e-20, 3.0, 1e80, 1e150, 1e300}) {
    const Field_sample s = sample(scaled_copy(*m, f), f);
    double worst = 0;
    for(std::size_t i = 0; i < unit.vertex.size(); ++i) {
      ASSERT_TRUE(std::isfinite(s.vertex[i])) << f << ", vertex " << i;
      worst = std::max(worst, std::abs(s.vertex[i] / f - unit.vertex[i]));
    }
    EXPECT_LT(worst, 1e-14) << "scale " << f;
    for(std::size_t i = 0; i < unit.point.size(); ++i) EXPECT_NEAR(s.point[i] / f, unit.point[i], 1e-14) << f;
    EXPECT_NEAR(s.path_length, unit.path_length, 1e-14) << f;
    EXPECT_NEAR(s.bounded_max / f, unit.bounded_max, 1e-14) << f;
  }
}

// Lengths and distances are squared: after the scaling to unit size, an
// edge shorter than 2^-511 of the mesh has no normal square.  Found by
// fuzz_read_mesh: one vertex at 1.3e241 beside faces 2 across gave them
// distance 0 (for 2.8); needles with tips 1e-153 of their length.
TEST(Scale, edges_too_short_to_square_are_refused)
{
  Soup s = flat_square(2);
  const std::size_t far = s.add_point(Point_3(0, -1.3e241, 0));
  s.triangles.push_back({{0, far, 1}});
  EXPECT_THROW(Geodesic g(s.mesh()), std::invalid_argument);
  s.points[far] = Point_3(0, -std::ldexp(1., 500), 0);   // 2^-500: accepted, and every distance is Euclidean
  const Mesh m = s.mesh();
  Geodesic g(m);
  g.add_source(Soup::vd(4));
  g.propagate();
  for(std::size_t i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(g.distance(Soup::vd(i)), euclid(s.points[4], s.points[i])) << i;
  Soup needles;
  needles.points = {Point_3(0, 0, 0), Point_3(1e-154, 0, 0), Point_3(0, 1e-154, 0), Point_3(56, 56, 0)};
  needles.triangles = {{{0, 1, 2}}, {{1, 3, 2}}};
  EXPECT_THROW(Geodesic g(needles.mesh()), std::invalid_argument);
  // An edge whose square underflows to 0 beside the other edges of its face
  // is no zero-length edge (found by a hostile-input sweep: 1e-170 was
  // refused as a loss of precision, 4.9e-324 was answered with distance 0
  // for a vertex 4.9e-324 from the source).
  for(const double tiny : {1e-170, 1e-200, 1e-300, 4.9e-324}) {
    Soup sliver;
    sliver.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(tiny, 0, 0)};
    sliver.triangles = {{{0, 3, 2}}, {{3, 1, 2}}};
    EXPECT_THROW(Geodesic g(sliver.mesh()), std::invalid_argument) << tiny;
  }
}

TEST(Scale, non_finite_coordinates_are_refused)
{
  Soup s = flat_square(2);
  s.points[4] = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(Geodesic g(s.mesh()), std::invalid_argument);
  s.points[4] = Point_3(0, inf, 0);
  EXPECT_THROW(Geodesic g(s.mesh()), std::invalid_argument);
}

// A Surface_mesh with removed elements not yet collected: its index ranges
// have holes, beyond num_vertices() and num_faces().  The fields are those
// of its collected copy, at every vertex and at points of the faces beside
// the holes, paths included; removed descriptors are refused, with
// std::invalid_argument, as sources and as queries (ASan builds check that
// nothing is read or written out of bounds).
TEST(Removed_elements, a_mesh_gives_the_distances_of_its_collected_copy)
{
  const std::shared_ptr<const Mesh> elephant = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(elephant);
  Mesh m = *elephant;
  Mesh::Property_map<vertex_descriptor, int> given = m.add_property_map<vertex_descriptor, int>("v:given", -1).first;
  for(vertex_descriptor v : vertices(m)) given[v] = int(v);
  // A hole round vertex 100 (its faces and the vertex itself go) and two faces elsewhere.
  const vertex_descriptor hole(100);
  std::vector<Mesh::Face_index> gone;
  for(Mesh::Face_index f : CGAL::faces_around_target(m.halfedge(hole), m))
    if(f != Mesh::null_face()) gone.push_back(f);
  for(Mesh::Face_index f : {Mesh::Face_index(500), Mesh::Face_index(1000)})
    if(std::find(gone.begin(), gone.end(), f) == gone.end()) gone.push_back(f);
  std::vector<Mesh::Face_index> beside;   // faces next to the removed ones
  for(Mesh::Face_index f : gone)
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Mesh::Face_index g = m.face(m.opposite(h));
      if(g != Mesh::null_face() && std::find(gone.begin(), gone.end(), g) == gone.end()) beside.push_back(g);
    }
  ASSERT_GE(beside.size(), 3u);
  for(Mesh::Face_index f : gone) CGAL::Euler::remove_face(m.halfedge(f), m);
  ASSERT_TRUE(m.is_removed(hole));
  ASSERT_TRUE(m.has_garbage());

  Mesh collected = m;
  collected.collect_garbage();
  const Mesh::Property_map<vertex_descriptor, int> given_c = collected.property_map<vertex_descriptor, int>("v:given").first;
  std::map<int, vertex_descriptor> in_collected;
  for(vertex_descriptor v : vertices(collected)) in_collected[given_c[v]] = v;

  const double tol = 1e-13 * bbox_diagonal(m);
  const vertex_descriptor source(7);
  Geodesic g(m), c(collected);
  g.add_source(source);
  c.add_source(in_collected.at(int(source)));
  g.propagate();
  c.propagate();
  std::size_t reached = 0;
  for(vertex_descriptor v : vertices(m)) {
    const double d = g.distance(v), dc = c.distance(in_collected.at(given[v]));
    if(std::isinf(dc)) EXPECT_TRUE(std::isinf(d)) << v;
    else { EXPECT_NEAR(d, dc, tol) << v; ++reached; }
  }
  EXPECT_GT(reached, num_vertices(m) / 2);

  // Points of the faces beside the holes, found in the collected copy by their corners.
  for(Mesh::Face_index f : beside) {
    std::vector<int> corners;
    for(vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(given[v]);
    Mesh::Face_index fc = Mesh::null_face();
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_target(in_collected.at(corners[0]), collected)) {
      const Mesh::Face_index candidate = collected.face(h);
      if(candidate == Mesh::null_face()) continue;
      std::vector<int> other;
      for(vertex_descriptor v : CGAL::vertices_around_face(collected.halfedge(candidate), collected)) other.push_back(given_c[v]);
      if(std::is_permutation(corners.begin(), corners.end(), other.begin())) fc = candidate;
    }
    ASSERT_NE(fc, Mesh::null_face());
    const Point_3 p = CGAL::centroid(m.point(vertex_descriptor(corners[0])), m.point(vertex_descriptor(corners[1])),
                                     m.point(vertex_descriptor(corners[2])));
    const double d = g.distance(Face_location(f, {{1. / 3, 1. / 3, 1. / 3}}));
    // The same point in the collected face, whose corners may come in another order: 1/3 each all the same.
    const double dc = c.distance(Face_location(fc, {{1. / 3, 1. / 3, 1. / 3}}));
    EXPECT_NEAR(d, dc, tol) << f;
    std::vector<Point_3> path, path_c;
    g.shortest_path_points_to_source_points(Face_location(f, {{1. / 3, 1. / 3, 1. / 3}}), std::back_inserter(path));
    c.shortest_path_points_to_source_points(Face_location(fc, {{1. / 3, 1. / 3, 1. / 3}}), std::back_inserter(path_c));
    ASSERT_FALSE(path.empty());
    EXPECT_LT(CGAL::squared_distance(path.front(), p), tol * tol);
    EXPECT_NEAR(polyline_length(path), polyline_length(path_c), 1e3 * tol) << f;
    EXPECT_NEAR(polyline_length(path), d, 1e3 * tol) << f;
  }

  // Removed descriptors are refused.
  EXPECT_THROW(g.add_source(hole), std::invalid_argument);
  EXPECT_THROW(g.add_source(Face_location(gone.front(), {{1, 0, 0}})), std::invalid_argument);
  EXPECT_THROW(g.distance(hole), std::invalid_argument);
  EXPECT_THROW(g.distance(Face_location(gone.back(), {{1, 0, 0}})), std::invalid_argument);
}

} // namespace
