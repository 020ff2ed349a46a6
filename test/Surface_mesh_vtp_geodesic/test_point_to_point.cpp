// The exact distance and path between two points (Surazhsky et al. 2005,
// Section 5): against the full field of propagate() on real meshes, for
// vertices, face points and edge points; the paths against the surface; the
// corner cases (one point, one face, no path, degenerate faces); and the
// window counts the pruned search exists for.

#include "vtp_test_meshes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

namespace {

using namespace vtp_test;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;

typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Mesh::Face_index face_descriptor;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

vertex_descriptor vertex(std::size_t i) { return vertex_descriptor(static_cast<Mesh::size_type>(i)); }

// The vertices whose distance from `d`'s source is nearest to these shares of the largest.
std::vector<vertex_descriptor> vertices_at_shares(const std::vector<double>& d, std::initializer_list<double> shares)
{
  double largest = 0;
  for(double x : d) if(std::isfinite(x)) largest = (std::max)(largest, x);
  std::vector<vertex_descriptor> out;
  for(double share : shares) {
    std::size_t best = 0;
    for(std::size_t i = 0; i < d.size(); ++i)
      if(std::isfinite(d[i]) && std::abs(d[i] - share * largest) < std::abs(d[best] - share * largest)) best = i;
    out.push_back(vertex(best));
  }
  return out;
}

// A path of points on the surface from p to q whose length is `distance`: every
// point, and the middle of every segment, on the surface (a segment that
// leaves its face cuts through the inside of the surface, or above it).
template <class P, class Q>
::testing::AssertionResult is_a_surface_path(const Geodesic& g, const Tree& tree, const std::vector<Point_3>& path,
                                             const P& p, const Q& q, double distance, double tol)
{
  if(path.size() < 2) return ::testing::AssertionFailure() << "a path of " << path.size() << " points";
  if(!(path.front() == g.point(p))) return ::testing::AssertionFailure() << "the path does not begin at p";
  if(!(path.back() == g.point(q))) return ::testing::AssertionFailure() << "the path does not end at q";
  for(std::size_t i = 0; i < path.size(); ++i) {
    const double off = std::sqrt(tree.squared_distance(path[i]));
    const double mid = i == 0 ? 0. : std::sqrt(tree.squared_distance(CGAL::midpoint(path[i - 1], path[i])));
    if(off > tol || mid > tol)
      return ::testing::AssertionFailure() << "point " << i << " or the middle before it is " << (std::max)(off, mid)
                                           << " off the surface";
  }
  const double length = polyline_length(path);
  if(!(std::abs(length - distance) <= tol))
    return ::testing::AssertionFailure() << std::setprecision(17) << "path length " << length << ", distance " << distance;
  return ::testing::AssertionSuccess();
}

class Point_to_point : public ::testing::TestWithParam<std::string> {};

TEST_P(Point_to_point, vertex_pairs_give_the_distances_of_the_full_field)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(GetParam());
  ASSERT_TRUE(m);
  const Tree tree(faces(*m).first, faces(*m).second, *m);
  const double diagonal = bbox_diagonal(*m);
  Geodesic g(*m);
  for(vertex_descriptor s : pseudo_random_vertices(*m, 2, vertex(0), 5)) {
    g.clear_sources();
    g.add_source(s);
    g.propagate();
    const std::vector<double> d = vertex_distances(g, *m);
    std::vector<vertex_descriptor> targets = vertices_at_shares(d, {0.3, 0.6, 0.9, 1.0});
    for(vertex_descriptor t : pseudo_random_vertices(*m, 4, s, unsigned(std::size_t(s)))) targets.push_back(t);
    for(vertex_descriptor t : targets) {
      if(!std::isfinite(d[std::size_t(t)])) continue;
      const Geodesic::Point_to_point_result r = g.shortest_distance_between(s, t);
      EXPECT_NEAR(r.distance, d[std::size_t(t)], 1e-12 * d[std::size_t(t)]) << "from " << s << " to " << t;
      EXPECT_GE(r.edge_path_bound, r.distance);
      EXPECT_GE(r.traced_bound * (1 + 1e-12), r.distance);
      EXPECT_EQ(r.exact_search_runs, 1);   // every bound held
      std::vector<Point_3> path;
      const Geodesic::Point_to_point_result rp = g.shortest_path_between(s, t, std::back_inserter(path));
      EXPECT_EQ(rp.distance, r.distance);
      EXPECT_TRUE(is_a_surface_path(g, tree, path, s, t, r.distance, 1e-12 * diagonal)) << "from " << s << " to " << t;
    }
  }
}

TEST_P(Point_to_point, surface_points_give_the_distances_of_the_full_field)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(GetParam());
  ASSERT_TRUE(m);
  const Tree tree(faces(*m).first, faces(*m).second, *m);
  const double diagonal = bbox_diagonal(*m);
  const std::vector<Location> points = random_locations(*m, 6, 17);
  // An edge point: the middle of an edge seen from one of its faces.
  const Location on_edge(points[0].first, {{0.5, 0.5, 0.}});
  for(const Location& p : {points[0], points[1], on_edge}) {
    Geodesic g(*m);
    g.add_source(p);
    g.propagate();
    for(const Location& q : points) {
      const double d = g.distance(q);
      if(!std::isfinite(d)) continue;
      const Geodesic::Point_to_point_result r = g.shortest_distance_between(p, q);
      EXPECT_NEAR(r.distance, d, 1e-12 * d + 1e-15 * diagonal);
      EXPECT_EQ(r.exact_search_runs, d > 0 ? 1 : 0);
      std::vector<Point_3> path;
      g.shortest_path_between(p, q, std::back_inserter(path));
      if(d > 0) EXPECT_TRUE(is_a_surface_path(g, tree, path, p, q, d, 1e-12 * diagonal));
    }
    // A vertex target, and a point to a vertex.
    const vertex_descriptor v = pseudo_random_vertices(*m, 1, vertex(0), 3).front();
    EXPECT_NEAR(g.shortest_distance_between(p, v).distance, g.distance(v), 1e-12 * g.distance(v));
  }
}

INSTANTIATE_TEST_SUITE_P(Data_set, Point_to_point,
                         ::testing::Values("elephant.off", "mushroom.off", "cheese.off", "bunny00.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

// The exact search propagates a thin region around the path: for far pairs, at
// most half the windows of the search that stops at the target.
TEST(Point_to_point_cost, the_exact_search_propagates_at_most_half_of_a_targeted_one)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("bunny00.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const vertex_descriptor s = first_non_isolated_vertex(*m);
  g.add_source(s);
  g.propagate(vtp::record_windows(false));
  const std::vector<double> d = vertex_distances(g, *m);
  for(vertex_descriptor t : vertices_at_shares(d, {0.6, 0.9})) {
    const vertex_descriptor one[] = { t };
    g.propagate(vtp::stop_vertices(one).record_windows(false));
    const std::size_t targeted = g.statistics().windows_propagated;
    const Geodesic::Point_to_point_result r = g.shortest_distance_between(s, t);
    EXPECT_EQ(r.distance, d[std::size_t(t)]);
    EXPECT_EQ(r.exact_search_runs, 1);
    EXPECT_LE(2 * r.exact_search.windows_propagated, targeted) << "to " << t;
    EXPECT_GT(r.exact_search.pruned_off_goal, 0u);
    EXPECT_GT(r.approximate_search.merged_windows, 0u);
    EXPECT_LT(r.approximate_search.windows_propagated, targeted);
  }
}

// An exact first search (epsilon 0) bounds as well; the object's own field is untouched.
TEST(Point_to_point_corner_cases, an_exact_first_search_and_the_object_left_alone)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  g.add_source(vertex(7));
  g.propagate();
  const std::vector<double> before = vertex_distances(g, *m);
  const vertex_descriptor s = vertex(7), t = vertices_at_shares(before, {0.8}).front();
  const auto exact_first = g.shortest_distance_between(s, t, vtp::approximation(0));
  EXPECT_NEAR(exact_first.distance, before[std::size_t(t)], 1e-12 * before[std::size_t(t)]);
  EXPECT_EQ(exact_first.approximate_search.merged_windows, 0u);
  EXPECT_NEAR(g.shortest_distance_between(t, s).distance, before[std::size_t(t)], 1e-12 * before[std::size_t(t)]);
  EXPECT_EQ(vertex_distances(g, *m), before);
  EXPECT_TRUE(g.is_up_to_date());
  EXPECT_THROW(g.shortest_distance_between(s, t, vtp::approximation(-1)), std::invalid_argument);
  EXPECT_THROW(g.shortest_distance_between(s, vertex(num_vertices(*m) + 3)), std::invalid_argument);
}

// Every rule set and wavefront answers the same, exactly; the approximation tag too.
template <class Rules, class Management = CGAL::Surface_mesh_vtp_geodesics_3::Vertex_sorted_management>
double distance_with(const Mesh& m, vertex_descriptor s, vertex_descriptor t)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<K, Rules, CGAL::Surface_mesh_vtp_geodesics_3::Order_free_merge,
                                                 Management> Traits;
  const CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits> g(m);
  const auto r = g.shortest_distance_between(s, t);
  EXPECT_EQ(r.exact_search_runs, 1) << Rules::name() << " " << Management::name();
  return r.distance;
}

TEST(Point_to_point_corner_cases, every_rule_set_gives_the_distance)
{
  namespace vtp3 = CGAL::Surface_mesh_vtp_geodesics_3;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant-with-holes.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const vertex_descriptor s = vertex(5);
  g.add_source(s);
  g.propagate();
  for(vertex_descriptor t : vertices_at_shares(vertex_distances(g, *m), {0.5, 0.95})) {
    const double d = g.distance(t);
    EXPECT_NEAR(distance_with<vtp3::Chen_han_pruning>(*m, s, t), d, 1e-12 * d);
    EXPECT_NEAR(distance_with<vtp3::Mmp_trimming>(*m, s, t), d, 1e-12 * d);
    EXPECT_NEAR(distance_with<vtp3::Vtp_trimming>(*m, s, t), d, 1e-12 * d);
    EXPECT_NEAR((distance_with<vtp3::Vtp_pruning, vtp3::Face_sorted_management>(*m, s, t)), d, 1e-12 * d);
    EXPECT_NEAR(distance_with<vtp3::Mmp_approximation>(*m, s, t), d, 1e-12 * d);
  }
}

TEST(Point_to_point_corner_cases, one_point_one_face_and_no_path)
{
  // Two unit squares, each of two triangles, far apart: two components.
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(double x0 : {0., 10.})
    for(double y : {0., 1.})
      for(double x : {0., 1.}) v.push_back(m.add_vertex(Point_3(x0 + x, y, 0)));
  for(int c = 0; c < 2; ++c) {
    m.add_face(v[4 * c], v[4 * c + 1], v[4 * c + 3]);
    m.add_face(v[4 * c], v[4 * c + 3], v[4 * c + 2]);
  }
  Geodesic g(m);
  const Location a(face_descriptor(0), {{0.2, 0.3, 0.5}}), b(face_descriptor(0), {{0.6, 0.3, 0.1}});
  const double straight = std::sqrt(CGAL::squared_distance(g.point(a), g.point(b)));

  std::vector<Point_3> path;
  EXPECT_NEAR(g.shortest_path_between(a, b, std::back_inserter(path)).distance, straight, 1e-15);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path.front(), g.point(a));
  EXPECT_EQ(path.back(), g.point(b));

  path.clear();
  EXPECT_EQ(g.shortest_path_between(a, a, std::back_inserter(path)).distance, 0.);
  EXPECT_EQ(path, std::vector<Point_3>(1, g.point(a)));
  EXPECT_EQ(g.shortest_distance_between(v[0], v[0]).distance, 0.);

  // Across the diagonal of the first square, from corner to corner.
  EXPECT_NEAR(g.shortest_distance_between(v[1], v[2]).distance, std::sqrt(2.), 1e-15);

  path.clear();
  const auto none = g.shortest_path_between(a, v[5], std::back_inserter(path));
  EXPECT_EQ(none.distance, inf);
  EXPECT_EQ(none.edge_path_bound, inf);
  EXPECT_TRUE(path.empty());
}

// The flap of issue 9: a zero-area face glued on the border; and a pinch.
TEST(Point_to_point_corner_cases, zero_area_faces_and_pinches)
{
  Mesh flap;
  std::vector<vertex_descriptor> v;
  for(const Point_3& p : {Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(1, 0, 0), Point_3(2, 2, 0), Point_3(0, 2, 0)})
    v.push_back(flap.add_vertex(p));
  flap.add_face(v[1], v[0], v[2]);
  flap.add_face(v[0], v[1], v[3]);
  flap.add_face(v[0], v[3], v[4]);
  Geodesic g(flap);
  EXPECT_NEAR(g.shortest_distance_between(v[2], v[4]).distance, std::sqrt(5.), 1e-15);
  EXPECT_NEAR(g.shortest_distance_between(v[4], v[2]).distance, std::sqrt(5.), 1e-15);
  EXPECT_NEAR(g.shortest_distance_between(v[2], v[3]).distance, std::sqrt(5.), 1e-15);

  // Two squares touching at one corner (a pinch vertex, two fans glued by the index map).
  Mesh bow;
  std::vector<vertex_descriptor> w;
  for(const Point_3& p : {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(1, 1, 0),
                          Point_3(1, 1, 0), Point_3(2, 1, 0), Point_3(1, 2, 0), Point_3(2, 2, 0)})
    w.push_back(bow.add_vertex(p));
  bow.add_face(w[0], w[1], w[3]);
  bow.add_face(w[0], w[3], w[2]);
  bow.add_face(w[4], w[5], w[7]);
  bow.add_face(w[4], w[7], w[6]);
  std::map<vertex_descriptor, std::size_t> number;
  for(std::size_t i = 0; i < w.size(); ++i) number[w[i]] = i == 4 ? 3 : i;
  Geodesic pinched(bow, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(number)));
  const double through_pinch = 2 * std::sqrt(2.);
  EXPECT_NEAR(pinched.shortest_distance_between(w[0], w[7]).distance, through_pinch, 1e-15);
  std::vector<Point_3> path;
  pinched.shortest_path_between(w[0], w[7], std::back_inserter(path));
  EXPECT_NEAR(polyline_length(path), through_pinch, 1e-15);
  EXPECT_EQ(path.front(), bow.point(w[0]));
  EXPECT_EQ(path.back(), bow.point(w[7]));
}

} // namespace
