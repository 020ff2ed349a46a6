// The approximation algorithm (Surazhsky et al. 2005, Section 4): against
// the exact mode (itself checked against Surface_mesh_shortest_path in the
// other tests) on CGAL data meshes and a Loop-subdivided one, every vertex
// distance is a lower bound within epsilon_rel of the exact one, the
// per-vertex bound covers the actual error, paths traced through the
// pre-merge windows reach the source and are no longer than the bound
// allows, epsilon 0 is the exact algorithm bit for bit, and merges happen.

#include "vtp_test_meshes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/subdivision_method_3.h>

namespace {

using namespace vtp_test;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;

typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Geodesic::Face_location Location;
typedef Mesh::Face_index face_descriptor;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

// Rounding of the distances themselves (relative), as the exact tests allow.
const double rounding = 1e-12;

std::vector<double> distances_of(const Geodesic& g, const Mesh& m)
{
  std::vector<double> d;
  for(vertex_descriptor v : vertices(m)) d.push_back(g.distance(v));
  return d;
}

// D~ <= D, D - D~ <= error_bound(v) <= epsilon D~ at every vertex, up to rounding.
::testing::AssertionResult bounds_hold(const Geodesic& g, const Mesh& m, const std::vector<double>& exact, double epsilon)
{
  std::size_t i = 0, failures = 0;
  std::ostringstream err;
  err << std::setprecision(17);
  for(vertex_descriptor v : vertices(m)) {
    const double D = exact[i], a = g.distance(v), bound = g.error_bound(v);
    const double tol = rounding * D + 1e-15;
    std::string what;
    if(std::isinf(D) != std::isinf(a)) what = "reachability differs";
    else if(!std::isinf(D)) {
      if(a > D + tol) what = "above the exact distance";
      else if(D - a > bound + tol) what = "the error exceeds error_bound()";
      else if(bound > epsilon * a + tol) what = "error_bound() exceeds epsilon * distance";
      else if(bound < 0) what = "negative error_bound()";
    }
    if(!what.empty() && ++failures <= 8)
      err << "\n  vertex " << i << ": " << what << " (approximate " << a << ", exact " << D << ", bound " << bound << ")";
    ++i;
  }
  if(failures == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failures << " vertices violate the bounds:" << err.str();
}

std::shared_ptr<const Mesh> loop_subdivided(const std::string& name)
{
  std::shared_ptr<Mesh> m(new Mesh(*cached_cgal_mesh(name)));
  CGAL::Subdivision_method_3::Loop_subdivision(*m, CGAL::parameters::number_of_iterations(1));
  return m;
}

struct Approximation : ::testing::TestWithParam<std::string>
{
  void SetUp() override
  {
    const std::string name = GetParam();
    if(name.rfind("loop:", 0) == 0) mesh = loop_subdivided(name.substr(5));
    else {
      Load_status status;
      mesh = cached_cgal_mesh(name, &status);
      if(!mesh) GTEST_SKIP() << name << ": " << to_string(status);
    }
    sources = pseudo_random_vertices(*mesh, 2, Mesh::null_vertex(), 7);
  }
  std::shared_ptr<const Mesh> mesh;
  std::vector<vertex_descriptor> sources;
};

TEST_P(Approximation, vertex_distances_are_lower_bounds_within_epsilon)
{
  for(vertex_descriptor s : sources) {
    Geodesic g(*mesh);
    g.add_source(s);
    g.propagate();
    const std::vector<double> exact = distances_of(g, *mesh);
    const std::size_t exact_windows = g.statistics().windows_propagated;
    for(double epsilon : {1e-2, 1e-3, 1e-4}) {
      g.propagate(vtp::approximation(epsilon));
      EXPECT_TRUE(bounds_hold(g, *mesh, exact, epsilon)) << "epsilon " << epsilon << ", source " << s;
      EXPECT_GT(g.statistics().merged_windows, 0u) << "epsilon " << epsilon;
      EXPECT_LT(g.statistics().windows_propagated, exact_windows) << "epsilon " << epsilon;
    }
  }
}

TEST_P(Approximation, epsilon_zero_is_the_exact_algorithm)
{
  Geodesic g(*mesh);
  g.add_source(sources[0]);
  g.propagate();
  const std::vector<double> exact = distances_of(g, *mesh);
  const std::size_t windows = g.statistics().windows_propagated;
  g.propagate(vtp::approximation(0.));
  EXPECT_EQ(distances_of(g, *mesh), exact);
  EXPECT_EQ(g.statistics().windows_propagated, windows);
  EXPECT_EQ(g.statistics().merged_windows, 0u);
  for(vertex_descriptor v : vertices(*mesh)) ASSERT_EQ(g.error_bound(v), 0.);
}

// Paths from the approximate field lie on the surface, end at the source,
// are no shorter than the exact distance and no longer than D~ (1 + epsilon).
TEST_P(Approximation, paths_reach_the_source_within_the_bound)
{
  const double epsilon = 1e-3;
  Geodesic g(*mesh);
  g.add_source(sources[0]);
  g.propagate();
  const std::vector<double> exact = distances_of(g, *mesh);
  g.propagate(vtp::approximation(epsilon));
  Tree tree(faces(*mesh).first, faces(*mesh).second, *mesh);
  const double diagonal = bbox_diagonal(*mesh);
  const Point_3 source = mesh->point(sources[0]);
  std::vector<vertex_descriptor> all(vertices(*mesh).begin(), vertices(*mesh).end());
  std::size_t checked = 0;
  for(vertex_descriptor v : pseudo_random_vertices(*mesh, 100, sources[0], 3)) {
    const double D = exact[std::size_t(std::find(all.begin(), all.end(), v) - all.begin())];
    if(std::isinf(D) || D == 0) continue;
    std::vector<Point_3> path;
    g.shortest_path_points_to_source_points(v, std::back_inserter(path));
    ASSERT_GE(path.size(), 2u) << "vertex " << v;
    EXPECT_EQ(path.front(), mesh->point(v));
    EXPECT_LE(std::sqrt(CGAL::squared_distance(path.back(), source)), 1e-12 * diagonal) << "vertex " << v;
    for(const Point_3& p : path) EXPECT_LE(std::sqrt(tree.squared_distance(p)), 1e-12 * diagonal) << "vertex " << v;
    const double l = polyline_length(path), a = g.distance(v);
    EXPECT_GE(l, D * (1 - rounding)) << "vertex " << v << ": a path shorter than the geodesic";
    EXPECT_LE(l, a * (1 + epsilon) + rounding * D) << "vertex " << v << ": approximate " << a << ", exact " << D;
    ++checked;
  }
  EXPECT_GT(checked, 50u);
}

// Distances at surface points keep the relative bound.
TEST_P(Approximation, point_distances_are_within_epsilon)
{
  const double epsilon = 1e-3;
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> face(0, num_faces(*mesh) - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Location> queries;
  while(queries.size() < 100) {
    double u = unit(rng), v = unit(rng);
    if(u > v) std::swap(u, v);
    queries.push_back(Location(face_descriptor(static_cast<Mesh::size_type>(face(rng))), {{u, v - u, 1 - v}}));
  }
  Geodesic g(*mesh);
  g.add_source(sources[0]);
  g.propagate();
  std::vector<double> exact;
  for(const Location& q : queries) exact.push_back(g.distance(q));
  g.propagate(vtp::approximation(epsilon));
  for(std::size_t i = 0; i < queries.size(); ++i) {
    const double a = g.distance(queries[i]), D = exact[i];
    if(std::isinf(D)) { EXPECT_TRUE(std::isinf(a)); continue; }
    EXPECT_LE(std::abs(D - a), epsilon * D + rounding * D + 1e-15) << "query " << i << ": approximate " << a << ", exact " << D;
  }
}

// Several sources, a radius and stop vertices keep the bounds.
TEST_P(Approximation, multiple_sources_radius_and_stop_vertices)
{
  const double epsilon = 1e-3;
  Geodesic g(*mesh);
  g.add_sources(sources);
  g.propagate();
  const std::vector<double> exact = distances_of(g, *mesh);
  double largest = 0;
  for(double d : exact) if(!std::isinf(d)) largest = std::max(largest, d);

  g.propagate(vtp::approximation(epsilon));
  EXPECT_TRUE(bounds_hold(g, *mesh, exact, epsilon));
  std::vector<double> full = distances_of(g, *mesh);
  for(std::size_t s = 0; s < sources.size(); ++s) EXPECT_EQ(g.distance(sources[s]), 0.);

  const double r = 0.5 * largest;
  g.propagate(vtp::maximum_distance(r).approximation(epsilon));
  std::size_t i = 0;
  for(vertex_descriptor v : vertices(*mesh)) {
    const double a = g.distance(v);
    if(std::isinf(a)) EXPECT_GT(full[i], r * (1 - rounding)) << "vertex " << i << " lost within the radius";
    else { EXPECT_LE(a, r); EXPECT_LE(a, exact[i] * (1 + rounding)); EXPECT_LE(exact[i] - a, epsilon * a + rounding * exact[i]); }
    ++i;
  }

  const std::vector<vertex_descriptor> targets = pseudo_random_vertices(*mesh, 3, Mesh::null_vertex(), 5);
  g.propagate(vtp::stop_vertices(targets).approximation(epsilon));
  std::vector<vertex_descriptor> all(vertices(*mesh).begin(), vertices(*mesh).end());
  for(vertex_descriptor t : targets) {
    const double D = exact[std::size_t(std::find(all.begin(), all.end(), t) - all.begin())];
    const double a = g.distance(t);
    if(std::isinf(D)) continue;
    EXPECT_LE(a, D * (1 + rounding)) << "target " << t;
    EXPECT_LE(D - a, epsilon * a + rounding * D) << "target " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Approximation,
                         ::testing::Values("elephant.off", "bunny00.off", "mushroom.off", "cheese.off", "blade.off",
                                           "elephant-with-holes.off", "loop:elephant.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

// The rule set tag selects the mode: by default its propagate() and distance_matrix() are
// approximation(1e-3) of the default rules, bit for bit, and approximation(0) is exact again.
TEST(Approximation_tag, selects_the_mode_like_the_other_rule_sets)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<K, CGAL::Surface_mesh_vtp_geodesics_3::Mmp_approximation> Traits;
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits> Approximate;
  std::shared_ptr<const Mesh> mesh = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(mesh);
  const vertex_descriptor s = first_non_isolated_vertex(*mesh);
  Geodesic g(*mesh);
  g.add_source(s);
  g.propagate(vtp::approximation(1e-3));
  const std::vector<double> expected = distances_of(g, *mesh);
  const std::size_t expected_windows = g.statistics().windows_propagated;
  g.propagate();
  const std::vector<double> exact = distances_of(g, *mesh);

  Approximate a(*mesh);
  a.add_source(s);
  a.propagate();
  std::vector<double> d;
  for(vertex_descriptor v : vertices(*mesh)) d.push_back(a.distance(v));
  EXPECT_EQ(d, expected);
  EXPECT_EQ(a.statistics().windows_propagated, expected_windows);
  EXPECT_GT(a.statistics().merged_windows, 0u);
  EXPECT_NE(d, exact);

  const vertex_descriptor one[] = { s };
  const auto m = a.distance_matrix(one);
  EXPECT_EQ(std::vector<double>(m.distances.begin(), m.distances.end()), expected);
  EXPECT_EQ(m.statistics.merged_windows, a.statistics().merged_windows);
  EXPECT_EQ(g.distance_matrix(one, vtp::approximation(1e-3)).distances, m.distances);

  a.propagate(vtp::approximation(0));
  d.clear();
  for(vertex_descriptor v : vertices(*mesh)) d.push_back(a.distance(v));
  EXPECT_EQ(d, exact);
  EXPECT_EQ(a.statistics().merged_windows, 0u);
}

TEST(Approximation_parameters, bad_values_are_refused)
{
  std::shared_ptr<const Mesh> mesh = cached_cgal_mesh("elephant.off");
  Geodesic g(*mesh);
  g.add_source(first_non_isolated_vertex(*mesh));
  EXPECT_THROW(g.propagate(vtp::approximation(-1e-3)), std::invalid_argument);
  EXPECT_THROW(g.propagate(vtp::approximation(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(g.propagate(vtp::approximation(inf)), std::invalid_argument);
  EXPECT_THROW(g.propagate(vtp::approximation(1e-3).approximation_local_share(0)), std::invalid_argument);
  EXPECT_THROW(g.propagate(vtp::approximation(1e-3).approximation_local_share(1.5)), std::invalid_argument);
  EXPECT_NO_THROW(g.propagate(vtp::approximation(1e-3).approximation_local_share(1)));
}

} // namespace
