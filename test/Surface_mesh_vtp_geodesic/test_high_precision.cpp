// Floating-point number types more precise than double, long double and
// CGAL::Gmpfr (the "kernel-exactness" axis of the package), against the
// double models, SMSP and analytic distances.  Numerics only: the
// sanitizer build (scripts/ci/sanitizers.sh) leaves this unit out.

#include "vtp_test_meshes.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpfr.h>
#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/function_property_map.hpp>

#include <atomic>
#include <fstream>
#include <random>

namespace {

using namespace vtp_test;

template <class Geodesic>
void add_source(Geodesic& g, vertex_descriptor v) { g.add_source(v); }
template <class Geodesic>
void add_source(Geodesic& g, const Location& l)
{
  typedef typename Geodesic::FT FT;
  g.add_source(l.first, {{FT(l.second[0]), FT(l.second[1]), FT(l.second[2])}});
}

// Distances from s (a vertex or a Location) with the traits of kernel K2, the points of m converted.
template <class K2, class Source>
std::vector<typename K2::FT> distances_with_kernel(const Mesh& m, const Source& s)
{
  const CGAL::Cartesian_converter<K, K2> convert;
  auto points = boost::make_function_property_map<vertex_descriptor>([&](vertex_descriptor v) { return convert(m.point(v)); });
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<K2> Traits;
  CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits, decltype(points)> g(m, points, Traits());
  add_source(g, s);
  g.propagate();
  std::vector<typename K2::FT> d;
  for(vertex_descriptor v : vertices(m)) d.push_back(g.distance(v));
  return d;
}

template <class FT>
std::vector<double> to_double(const std::vector<FT>& d)
{
  std::vector<double> r;
  for(const FT& x : d) r.push_back(CGAL::to_double(x));
  return r;
}

// Sets Gmpfr's default precision for one scope.
struct Gmpfr_precision
{
  CGAL::Gmpfr::Precision_type old;
  explicit Gmpfr_precision(CGAL::Gmpfr::Precision_type p) : old(CGAL::Gmpfr::set_default_precision(p)) {}
  ~Gmpfr_precision() { CGAL::Gmpfr::set_default_precision(old); }
};

// long double and 512-bit Gmpfr (a Gmpfr made from a double has 512 bits,
// so less would not be used throughout) run the same algorithm with tolerances
// scaled to their precision: the double models' distances to 1e-12 relative
// (the double result is accurate to about 1e-15), SMSP's likewise, and the
// long double result closer to the Gmpfr one than the double result is.
TEST(High_precision, agrees_with_the_double_models_and_smsp)
{
  const Gmpfr_precision precision(512);
  for(const char* name : { "geosphere.off", "mushroom.off", "degtri_sliding.off", "elephant.off" }) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const vertex_descriptor s = first_non_isolated_vertex(*m);
    const std::vector<double> epick = distances_with_kernel<K>(*m, s);
    const std::vector<double> cartesian = distances_with_kernel<CGAL::Simple_cartesian<double> >(*m, s);
    const std::vector<double> extended = to_double(distances_with_kernel<CGAL::Simple_cartesian<long double> >(*m, s));
    const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(*m, s));
    double largest = 0;
    for(double x : mpfr) if(std::isfinite(x)) largest = (std::max)(largest, x);
    EXPECT_EQ(epick, cartesian) << name;   // one algorithm on the same doubles
    EXPECT_TRUE(distances_match(epick, mpfr, 1e-12 * largest)) << name;
    EXPECT_TRUE(distances_match(extended, mpfr, 1e-14 * largest)) << name;
    EXPECT_TRUE(distances_match(mpfr, smsp_distances(*m, s), 1e-12 * largest)) << name;
    double double_error = 0, extended_error = 0;
    for(std::size_t i = 0; i < mpfr.size(); ++i)
      if(std::isfinite(mpfr[i])) {
        double_error = (std::max)(double_error, std::abs(epick[i] - mpfr[i]));
        extended_error = (std::max)(extended_error, std::abs(extended[i] - mpfr[i]));
      }
    EXPECT_LE(extended_error, double_error) << name;
  }
}

// Found by fuzzing: a fan of faces 3.6e17 long round a cluster 60 across.  Measured
// from the fan's far vertex, its edges placed the cluster's points to within about 64,
// and the distances came out 20 % short, below the straight line (propagate() threw).
// Measured from their ends in the cluster (Compact_triangle_mesh::frame), they keep
// every digit: double agrees with 512-bit Gmpfr to rounding, relative to each distance.
TEST(High_precision, a_fan_of_faces_1e16_times_longer_than_the_cluster_it_surrounds)
{
  Mesh m;
  ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/long_fan_round_a_cluster.off", m), Load_status::ok);
  const vertex_descriptor s(0), far(2);
  std::vector<double> epick;
  ASSERT_NO_THROW(epick = distances_with_kernel<K>(m, s));
  const Gmpfr_precision precision(512);
  const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, s));
  EXPECT_NEAR(mpfr[std::size_t(far)], 96.350655140197304, 1e-12 * 96.35);
  for(vertex_descriptor v : vertices(m)) {
    EXPECT_NEAR(epick[std::size_t(v)], mpfr[std::size_t(v)], 1e-14 * mpfr[std::size_t(v)]) << v;
    EXPECT_GE(mpfr[std::size_t(v)], std::sqrt(CGAL::squared_distance(m.point(v), m.point(s))) * (1 - 1e-15)) << v;
  }
}

// The limit of double: two needles 2e17 long glued along their long edge, their
// apexes 24 apart across its middle.  No frame from a vertex of the edge places
// them to better than 16, and the distance between them comes out 20 for 24.4,
// below the straight line: propagate() reports that rather than return it.
// 512-bit Gmpfr answers the mesh.
// Points of faces and edges beside slivers of real meshes (a hostile sweep:
// CGAL's elephant, cube-meshed and sphere with 40 random T-junctions closed
// by slivers, needles and flaps each): double agrees with 512-bit Gmpfr to
// 1e-12 of the diagonal.  Pencils whose source lay within 1e-7 of an edge's
// length from its line used to take in the source's foot: on the elephant
// 4 vertices silently 3.1e-11 of the diagonal too short, the two others
// refused as shorter than the straight line.  Sources given as in the
// tool's `f:F:b` (barycentric on the face's vertices in file order).
TEST(High_precision, sources_beside_slivers_of_real_meshes)
{
  const Gmpfr_precision precision(512);
  struct Case { const char* mesh; std::size_t face; std::array<double, 3> file_order; };
  const Case cases[] = {
    { "elephant_with_slivers_swept.off", 5655, {{1e-9, 0.5, 0.49999999900000003}} },
    { "cube_meshed_with_slivers_swept.off", 1854, {{0.5, 0.5, 0}} },
    { "sphere_with_slivers_swept.off", 378, {{1e-9, 0.5, 0.49999999900000003}} } };
  for(const Case& c : cases) {
    SCOPED_TRACE(c.mesh);
    Mesh m;
    ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + c.mesh, m), Load_status::ok);
    const Mesh::Face_index f(static_cast<Mesh::size_type>(c.face));
    // The face's line in the file (these have no comments), then its corners
    // in the order of a Location: the sources of the halfedges from halfedge(f).
    std::ifstream in(std::string(SMVG_TEST_DATA_DIR) + "/inputs/" + c.mesh);
    std::string header, line;
    std::size_t nv = 0, nf = 0, ne = 0, n = 0;
    in >> header >> nv >> nf >> ne;
    std::getline(in, line);
    for(std::size_t i = 0; i < nv + c.face; ++i) std::getline(in, line);
    std::array<std::size_t, 3> in_file;
    ASSERT_TRUE(in >> n >> in_file[0] >> in_file[1] >> in_file[2]);
    ASSERT_EQ(n, 3u);
    std::array<double, 3> b{{-1, -1, -1}};
    int k = 0;
    for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, m), m)) {
      for(int j = 0; j < 3; ++j)
        if(std::size_t(source(h, m)) == in_file[j]) b[k] = c.file_order[j];
      ++k;
    }
    ASSERT_TRUE(b[0] >= 0 && b[1] >= 0 && b[2] >= 0) << "face " << c.face << " is not the file's";
    const Location source(f, b);
    const std::vector<double> epick = distances_with_kernel<K>(m, source);
    const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, source));
    EXPECT_TRUE(distances_match(epick, mpfr, 1e-12 * bbox_diagonal(m), "512-bit Gmpfr"));
  }
}

TEST(High_precision, distances_below_the_straight_line_are_reported)
{
  Mesh m;
  ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/needles_across_their_long_edge.off", m), Load_status::ok);
  const vertex_descriptor s(0), across(3);
  CGAL::Surface_mesh_vtp_geodesic<Mesh> g(m);
  g.add_source(s);
  EXPECT_THROW(g.propagate(), std::runtime_error);
  EXPECT_FALSE(g.is_up_to_date());
  EXPECT_THROW(g.distance(across), std::logic_error);
  const vertex_descriptor one[] = { s };
  EXPECT_THROW(g.distance_matrix(one), std::runtime_error);

  const Gmpfr_precision precision(512);
  const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, s));
  EXPECT_NEAR(mpfr[std::size_t(across)], std::sqrt(14. * 14. + 20. * 20.), 1e-14 * 24.4);   // flat: the straight line
}

// The shadow of a vertex flat to the saddle tolerance holds whole corners of
// a fan of needles along a line (test_degenerate_input): the vertex only in
// those needles was unreachable whatever the number type, for the saddle test
// is in double.  512-bit Gmpfr reaches it by the straight line.
TEST(High_precision, a_vertex_only_in_needles_along_a_line_is_reached)
{
  Mesh m;
  ASSERT_EQ(load_triangle_mesh(std::string(SMVG_TEST_DATA_DIR) + "/inputs/flat_square_with_a_needle_fan_35.off", m),
            Load_status::ok);
  const vertex_descriptor s(36), in_needles_only(45);
  const Gmpfr_precision precision(512);
  const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, s));
  EXPECT_NEAR(mpfr[std::size_t(in_needles_only)], std::sqrt(CGAL::squared_distance(m.point(in_needles_only), m.point(s))), 1e-14);
}

// Below that, what double allows: two needles sharing their long edge AB (about 1
// long, in a random direction), their apexes 1e-3 to 1e-15 from it and as close to
// each other, across it anywhere along it (some folded out of the plane).  A window
// on AB is placed to the rounding of AB's frame, about 1e-16 of its length, as are
// the apexes by the input's own rounding: the distance between the apexes is that
// of apexes moved by a unit in the last place of their coordinates, to within 4
// ulps of |AB| absolute (relative, up to 1e-3 at the thinnest needles).
TEST(High_precision, distances_across_needles_are_exact_to_the_rounding_of_their_long_edge)
{
  const Gmpfr_precision precision(512);
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for(int trial = 0; trial < 100; ++trial) {
    Vector_3 e(u(generator), u(generator), u(generator)), n(u(generator), u(generator), u(generator));
    e = e / std::sqrt(e.squared_length());
    n = n - (n * e) * e;
    n = n / std::sqrt(n.squared_length());
    const Vector_3 z = CGAL::cross_product(e, n);
    const double h = std::pow(10., -3 - 12 * (u(generator) + 1) / 2), x = 0.5 + 0.45 * u(generator);
    const Point_3 a(u(generator), u(generator), u(generator)), b = a + e;
    Mesh m;
    const vertex_descriptor va = m.add_vertex(a), vb = m.add_vertex(b);
    const vertex_descriptor c1 = m.add_vertex(a + x * e + h * n);
    const vertex_descriptor c2 = m.add_vertex(a + (x + h * u(generator)) * e - h * (1.5 + u(generator)) * n + (trial % 2 ? h * u(generator) * z : Vector_3(0, 0, 0)));
    m.add_face(va, vb, c1);
    m.add_face(vb, va, c2);
    std::vector<double> epick;
    ASSERT_NO_THROW(epick = distances_with_kernel<K>(m, c1)) << "trial " << trial;
    const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, c1));
    const double ulp_of_edge = std::sqrt(CGAL::squared_distance(m.point(va), m.point(vb))) * std::numeric_limits<double>::epsilon();
    for(vertex_descriptor v : vertices(m))
      EXPECT_NEAR(epick[std::size_t(v)], mpfr[std::size_t(v)], 4 * ulp_of_edge) << "trial " << trial << " (needles " << h << " thin), vertex " << v;
  }
}

// The class of the mesh above: a jittered n x n grid about 10 apart, its border
// fanned out to one, two or three vertices 1e4 to 1e18 away in random directions,
// from a random grid vertex.  Before the frames were measured from the fine end of
// such edges, 61 of 200 of these were wrong in double by 4e-9 (at 1e9) to 7 % (at
// 1e16) and 9 were refused; each distance now agrees with Gmpfr to rounding.
Mesh grid_with_long_fans(std::mt19937& generator, vertex_descriptor& source, double& far)
{
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 3 + int(generator() % 3);
  far = std::pow(10., 4 + int(generator() % 15));
  Mesh m;
  std::vector<vertex_descriptor> grid;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      grid.push_back(m.add_vertex(Point_3(10 * i + 3 * u(generator), 10 * j + 3 * u(generator), 5 * u(generator))));
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const vertex_descriptor a = grid[j * n + i], b = grid[j * n + i + 1], c = grid[(j + 1) * n + i + 1], d = grid[(j + 1) * n + i];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  std::vector<vertex_descriptor> border;   // counterclockwise
  for(int i = 0; i < n - 1; ++i) border.push_back(grid[i]);
  for(int j = 0; j < n - 1; ++j) border.push_back(grid[j * n + n - 1]);
  for(int i = n - 1; i > 0; --i) border.push_back(grid[(n - 1) * n + i]);
  for(int j = n - 1; j > 0; --j) border.push_back(grid[j * n]);
  const std::size_t fans = 1 + generator() % 3, nb = border.size();
  for(std::size_t k = 0; k < fans; ++k) {
    const Vector_3 direction(u(generator), u(generator), u(generator));
    const vertex_descriptor apex = m.add_vertex(Point_3(20, 20, 0) + direction * (far / std::sqrt(direction.squared_length())));
    for(std::size_t i = k * nb / fans; i < (k + 1) * nb / fans; ++i) m.add_face(border[(i + 1) % nb], border[i], apex);
  }
  source = grid[generator() % grid.size()];
  return m;
}

TEST(High_precision, grids_with_fans_of_long_faces_keep_every_digit)
{
  const Gmpfr_precision precision(512);
  std::mt19937 generator(11);
  for(int trial = 0; trial < 30; ++trial) {
    vertex_descriptor s;
    double far;
    const Mesh m = grid_with_long_fans(generator, s, far);
    std::vector<double> epick;
    ASSERT_NO_THROW(epick = distances_with_kernel<K>(m, s)) << "trial " << trial;
    const std::vector<double> mpfr = to_double(distances_with_kernel<CGAL::Simple_cartesian<CGAL::Gmpfr> >(m, s));
    for(vertex_descriptor v : vertices(m))
      EXPECT_NEAR(epick[std::size_t(v)], mpfr[std::size_t(v)], 1e-14 * mpfr[std::size_t(v)])
        << "trial " << trial << " (fans " << far << " long), vertex " << v;
  }
}

// The tolerances are set for double and scale with the precision of FT (the
// flat test below does not depend on them: no pruning near-tie there).
TEST(High_precision, tolerances_scale_with_the_precision)
{
  const Gmpfr_precision precision(512);
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<K> Double_traits;
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<long double> > Extended_traits;
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<CGAL::Gmpfr> > Mpfr_traits;
  EXPECT_EQ(Double_traits::relative_distance_tolerance(), 1e-11);
  EXPECT_EQ(Double_traits::relative_window_length_tolerance(), 1e-12);
  EXPECT_DOUBLE_EQ(Extended_traits::relative_distance_tolerance(), 1e-11 * std::ldexp(1., -11));
  EXPECT_DOUBLE_EQ(Mpfr_traits::relative_distance_tolerance(), 1e-11 * std::ldexp(1., -459));
  EXPECT_DOUBLE_EQ(Mpfr_traits::relative_window_length_tolerance(), 1e-12 * std::ldexp(1., -459));
  EXPECT_EQ(Mpfr_traits::relative_saddle_angle_tolerance(), 1e-10);   // angle sums are computed in double
}

// On a flat convex mesh geodesics are straight: the distances are Euclidean,
// which 512-bit arithmetic evaluates from the input doubles to 1e-150 or so.
// Each model is accurate to its own precision.
TEST(High_precision, flat_distances_are_euclidean_to_the_precision_of_the_number_type)
{
  const Gmpfr_precision precision(512);
  typedef CGAL::Gmpfr NT;
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int n = 12;
  Mesh m;
  std::vector<vertex_descriptor> grid;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      grid.push_back(m.add_vertex(K::Point_3((i + (border ? 0 : jitter(generator))) / n,
                                             (j + (border ? 0 : jitter(generator))) / n, 0)));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const vertex_descriptor a = grid[j * (n + 1) + i], b = grid[j * (n + 1) + i + 1];
      const vertex_descriptor c = grid[(j + 1) * (n + 1) + i + 1], d = grid[(j + 1) * (n + 1) + i];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  const vertex_descriptor s = grid[(n / 2) * (n + 1) + n / 3];
  const std::vector<NT> mpfr = distances_with_kernel<CGAL::Simple_cartesian<NT> >(m, s);
  const std::vector<double> epick = distances_with_kernel<K>(m, s);
  double mpfr_error = 0, double_error = 0;
  for(vertex_descriptor v : vertices(m)) {
    const NT dx = NT(m.point(v).x()) - NT(m.point(s).x()), dy = NT(m.point(v).y()) - NT(m.point(s).y());
    const NT euclidean = CGAL::sqrt(dx * dx + dy * dy);
    mpfr_error = (std::max)(mpfr_error, CGAL::to_double(CGAL::abs(mpfr[std::size_t(v)] - euclidean)));
    double_error = (std::max)(double_error, CGAL::to_double(CGAL::abs(NT(epick[std::size_t(v)]) - euclidean)));
  }
  EXPECT_LT(mpfr_error, 1e-140);
  EXPECT_LT(double_error, 1e-14);
  EXPECT_GT(double_error, 0.);   // the double model does round
}

// The queries run in the number type too: from a point source, the lengths
// of the paths to vertices are their distances to the 512-bit precision, and
// the distances at surface points are the double model's to rounding.
TEST(High_precision, paths_and_point_queries_work_in_the_number_type)
{
  const Gmpfr_precision precision(512);
  typedef CGAL::Gmpfr NT;
  typedef CGAL::Simple_cartesian<NT> Mpfr_kernel;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("mushroom.off");
  ASSERT_TRUE(m);
  const CGAL::Cartesian_converter<K, Mpfr_kernel> convert;
  auto points = boost::make_function_property_map<vertex_descriptor>([&](vertex_descriptor v) { return convert(m->point(v)); });
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<Mpfr_kernel> Traits;
  CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits, decltype(points)> g(*m, points, Traits());
  CGAL::Surface_mesh_vtp_geodesic<Mesh> reference(*m);
  const Mesh::Face_index f(100);
  g.add_source(CGAL::Polygon_mesh_processing::Face_location<Mesh, NT>(f, {{NT(0.2), NT(0.3), NT(0.5)}}));
  reference.add_source(Location(f, {{0.2, 0.3, 0.5}}));
  g.propagate();
  reference.propagate();
  double largest = 0;
  for(vertex_descriptor v : vertices(*m)) largest = (std::max)(largest, CGAL::to_double(g.distance(v)));
  int checked = 0;
  for(vertex_descriptor v : vertices(*m)) {
    if(std::size_t(v) % 97) continue;
    std::vector<Mpfr_kernel::Point_3> path;
    g.shortest_path_points_to_source_points(v, std::back_inserter(path));
    ASSERT_GE(path.size(), 2u);
    NT length(0);
    for(std::size_t i = 0; i + 1 < path.size(); ++i) length += CGAL::sqrt(CGAL::squared_distance(path[i], path[i + 1]));
    EXPECT_LT(CGAL::to_double(CGAL::abs(length - g.distance(v))), 1e-140) << "vertex " << std::size_t(v);
    ++checked;
  }
  EXPECT_GT(checked, 20);
  for(Mesh::Face_index q : faces(*m)) {
    if(std::size_t(q) % 53) continue;
    const double x = CGAL::to_double(g.distance(CGAL::Polygon_mesh_processing::Face_location<Mesh, NT>(q, {{NT(0.3), NT(0.3), NT(0.4)}})));
    EXPECT_NEAR(x, reference.distance(Location(q, {{0.3, 0.3, 0.4}})), 1e-12 * largest) << "face " << std::size_t(q);
  }
}

} // namespace
