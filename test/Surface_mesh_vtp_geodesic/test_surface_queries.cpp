// Sources and queries anywhere on the surface: face and edge sources, point
// distances, nearest sources, shortest paths, isolines, targeted propagation
// and reuse, against CGAL's Surface_mesh_shortest_path (exact, slow) on real
// meshes, and against closed forms on flat meshes.

#include "vtp_test_meshes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <thread>

namespace {

using namespace vtp_test;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;

typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

// The location of the point at parameter t on halfedge h (with a face).
Location on_halfedge(const Mesh& m, halfedge_descriptor h, double t)
{
  const face_descriptor f = face(h, m);
  std::array<double, 3> b{{0, 0, 0}};
  int k = 0;
  for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, m), m)) {
    if(g == h) { b[k] = 1 - t; b[(k + 1) % 3] = t; }
    ++k;
  }
  return Location(f, b);
}

// A halfedge with a face on both sides, and one on the border (if any).
halfedge_descriptor interior_halfedge(const Mesh& m, std::size_t skip)
{
  for(halfedge_descriptor h : halfedges(m))
    if(!is_border_edge(h, m) && skip-- == 0) return h;
  return Mesh::null_halfedge();
}

halfedge_descriptor border_halfedge_with_face(const Mesh& m)
{
  for(halfedge_descriptor h : halfedges(m))
    if(!is_border(h, m) && is_border(opposite(h, m), m)) return h;
  return Mesh::null_halfedge();
}

double length(const std::vector<Point_3>& polyline)
{
  double l = 0;
  for(std::size_t i = 1; i < polyline.size(); ++i) l += std::sqrt(CGAL::squared_distance(polyline[i - 1], polyline[i]));
  return l;
}

::testing::AssertionResult values_match(const std::vector<double>& d, const std::vector<double>& ref, double tolerance)
{
  if(d.size() != ref.size()) return ::testing::AssertionFailure() << "sizes differ";
  for(std::size_t i = 0; i < d.size(); ++i)
    if(!(std::isinf(d[i]) && std::isinf(ref[i])) && !(std::abs(d[i] - ref[i]) <= tolerance))
      return ::testing::AssertionFailure() << "query " << i << ": " << d[i] << " vs " << ref[i]
                                           << " (difference " << std::abs(d[i] - ref[i]) << ", tolerance " << tolerance << ")";
  return ::testing::AssertionSuccess();
}

// --------------------------------------------------------------------------
// Against Surface_mesh_shortest_path on real meshes

class Surface_queries : public ::testing::TestWithParam<std::string>
{
protected:
  void SetUp() override
  {
    mesh = cached_cgal_mesh(GetParam());
    ASSERT_TRUE(mesh) << GetParam();
    tolerance = 1e-12 * bbox_diagonal(*mesh);
    queries = random_locations(*mesh, 60, 7);
  }

  // Checks a propagation from these sources against SMSP at every vertex
  // and at the random query locations, and the shortest paths to those.
  void check(const std::vector<vertex_descriptor>& vertex_sources, const std::vector<Location>& point_sources)
  {
    Geodesic g(*mesh);
    g.add_sources(vertex_sources);
    for(const Location& l : point_sources) EXPECT_TRUE(g.add_source(l));
    g.propagate();
    const Smsp_answers smsp = smsp_answers(*mesh, vertex_sources, point_sources, queries);
    EXPECT_TRUE(distances_match(vertex_distances(g, *mesh), smsp.vertex_distance, tolerance));
    std::vector<double> at_queries;
    for(const Location& q : queries) at_queries.push_back(g.distance(q));
    EXPECT_TRUE(values_match(at_queries, smsp.query_distance, tolerance));
    check_paths(g);
  }

  // Every path starts at the query point, ends at its nearest source, lies
  // on the surface and is as long as the distance.
  void check_paths(const Geodesic& g)
  {
    Tree tree(faces(*mesh).first, faces(*mesh).second, *mesh);
    for(std::size_t i = 0; i < queries.size(); ++i) {
      const Location& q = queries[i];
      std::vector<Point_3> path;
      g.shortest_path_points_to_source_points(q, std::back_inserter(path));
      const double d = g.distance(q);
      if(std::isinf(d)) {   // another connected component
        EXPECT_TRUE(path.empty()) << "query " << i;
        EXPECT_EQ(g.nearest_source(q), std::size_t(-1)) << "query " << i;
        continue;
      }
      ASSERT_FALSE(path.empty()) << "query " << i;
      EXPECT_LE(std::sqrt(CGAL::squared_distance(path.front(), g.point(q))), tolerance) << "query " << i;
      EXPECT_NEAR(length(path), d, 1e-12 * d + 1e-15 * bbox_diagonal(*mesh)) << "query " << i;
      for(const Point_3& p : path) EXPECT_LE(std::sqrt(tree.squared_distance(p)), tolerance) << "query " << i;
      EXPECT_TRUE(path_is_on_the_surface(g, *mesh, q, 1e-12 * d + 1e-15 * bbox_diagonal(*mesh))) << "query " << i;
      const std::size_t s = g.nearest_source(q);
      ASSERT_LT(s, g.sources().size());
      EXPECT_LE(std::sqrt(CGAL::squared_distance(path.back(), g.point(g.sources()[s].location))), tolerance)
        << "query " << i << " does not end at its nearest source";
    }
  }

  std::shared_ptr<const Mesh> mesh;
  double tolerance = 0;
  std::vector<Location> queries;
};

TEST_P(Surface_queries, face_sources_match_smsp)
{
  check({}, random_locations(*mesh, 1, 11));
  check({vertex_descriptor(0)}, random_locations(*mesh, 2, 12));
}

// CGAL 5.5's Surface_mesh_shortest_path misplaces a source given on an
// edge (measured: 6e-3 off on elephant.off, while the same point moved 1e-9
// into the face agrees with this package to 2e-11).  The oracle for an edge
// source is therefore SMSP from a vertex: the edge is split at the point,
// which changes neither the surface nor the distances at the old vertices.
void check_edge_source(const Mesh& mesh, halfedge_descriptor h, double t, double tolerance)
{
  Geodesic g(mesh);
  const Location source = on_halfedge(mesh, h, t);
  g.add_source(source);
  g.propagate();
  ASSERT_FALSE(g.sources()[0].is_vertex());

  Mesh split = mesh;
  const Point_3 p = g.point(source);
  const halfedge_descriptor to_new = CGAL::Euler::split_edge(h, split);
  split.point(target(to_new, split)) = p;
  PMP::triangulate_faces(split);
  std::vector<double> reference = smsp_distances(split, target(to_new, split));
  reference.resize(num_vertices(mesh));   // the new vertex comes last
  EXPECT_TRUE(distances_match(vertex_distances(g, mesh), reference, tolerance));
}

TEST_P(Surface_queries, interior_edge_sources_match_smsp)
{
  const halfedge_descriptor h = interior_halfedge(*mesh, num_edges(*mesh) / 3);
  ASSERT_NE(h, Mesh::null_halfedge());
  check_edge_source(*mesh, h, 0.37, tolerance);
  // Queries and paths from an edge source (SMSP's edge sources are off: self-checks only).
  Geodesic g(*mesh);
  g.add_source(on_halfedge(*mesh, h, 0.37));
  g.propagate();
  check_paths(g);
}



TEST_P(Surface_queries, vertex_sources_match_smsp_at_surface_points)
{
  check(pseudo_random_vertices(*mesh, 3, Mesh::null_vertex(), 5), {});
}

// Several sources of every kind: at vertices and at surface points the
// distance is the minimum over single-source runs, and the nearest-source
// label names that minimum wherever it is unique.
TEST_P(Surface_queries, mixed_sources_are_the_minimum_of_single_sources)
{
  Geodesic all(*mesh);
  all.add_source(vertex_descriptor(0));
  const std::vector<Location> points = random_locations(*mesh, 2, 21);
  for(const Location& l : points) all.add_source(l);
  all.add_source(on_halfedge(*mesh, interior_halfedge(*mesh, 5), 0.5));
  all.propagate();
  ASSERT_EQ(all.sources().size(), 4u);

  std::vector<std::vector<double> > at_vertices, at_queries;
  for(const Geodesic::Source_point& s : all.sources()) {
    Geodesic one(*mesh);
    if(s.is_vertex()) one.add_source(s.vertex); else one.add_source(s.location);
    one.propagate();
    at_vertices.push_back(vertex_distances(one, *mesh));
    std::vector<double> q;
    for(const Location& l : queries) q.push_back(one.distance(l));
    at_queries.push_back(q);
  }
  std::size_t unique = 0;
  auto check_minimum = [&](double d, std::size_t label, const std::vector<double>& singles, const std::string& where) {
    const std::size_t best = std::min_element(singles.begin(), singles.end()) - singles.begin();
    if(std::isinf(singles[best])) {   // no source reaches this component
      EXPECT_EQ(d, inf) << where;
      EXPECT_EQ(label, std::size_t(-1)) << where;
      return;
    }
    EXPECT_NEAR(d, singles[best], tolerance) << where;
    ASSERT_LT(label, singles.size()) << where;
    EXPECT_NEAR(singles[label], d, tolerance) << where << ": the label's own distance";
    std::vector<double> others = singles;
    others.erase(others.begin() + best);
    if(*std::min_element(others.begin(), others.end()) - singles[best] > 1e3 * tolerance) {
      ++unique;
      EXPECT_EQ(label, best) << where;
    }
  };
  Mesh labelled = *mesh;
  auto labels = labelled.add_property_map<vertex_descriptor, std::size_t>("v:nearest_source", 0).first;
  all.fill_nearest_sources(labels);
  for(vertex_descriptor v : vertices(*mesh)) ASSERT_EQ(labels[v], all.nearest_source(v));
  std::size_t reached = 0;
  for(vertex_descriptor v : vertices(*mesh)) {
    std::vector<double> singles;
    for(const auto& d : at_vertices) singles.push_back(d[std::size_t(v)]);
    reached += std::isfinite(all.distance(v));
    check_minimum(all.distance(v), all.nearest_source(v), singles, "vertex " + std::to_string(std::size_t(v)));
  }
  for(std::size_t i = 0; i < queries.size(); ++i) {
    std::vector<double> singles;
    for(const auto& d : at_queries) singles.push_back(d[i]);
    check_minimum(all.distance(queries[i]), all.nearest_source(queries[i]), singles, "query " + std::to_string(i));
  }
  EXPECT_GT(unique, reached / 2);
}

TEST_P(Surface_queries, isoline_points_lie_on_their_level)
{
  Geodesic g(*mesh);
  g.add_source(random_locations(*mesh, 1, 31).front());
  g.propagate();
  double max_d = 0;
  for(vertex_descriptor v : vertices(*mesh)) if(std::isfinite(g.distance(v))) max_d = (std::max)(max_d, g.distance(v));
  const std::vector<double> levels = {0.1 * max_d, 0.35 * max_d, 0.6 * max_d, 0.85 * max_d};
  std::vector<std::pair<double, std::vector<Point_3> > > lines;
  g.isolines(levels, std::back_inserter(lines));
  Tree tree(faces(*mesh).first, faces(*mesh).second, *mesh);
  std::map<double, std::size_t> points_per_level;
  for(const auto& line : lines) {
    ASSERT_GE(line.second.size(), 2u);
    for(const Point_3& p : line.second) {
      const Location l = PMP::locate_with_AABB_tree(p, tree, *mesh);
      EXPECT_NEAR(g.distance(l), line.first, 1e-9 * bbox_diagonal(*mesh));
      ++points_per_level[line.first];
    }
  }
  for(double level : levels) EXPECT_GT(points_per_level[level], 10u) << "level " << level;
  // One level at a time gives the same polylines.
  std::vector<std::vector<Point_3> > single;
  g.isolines(levels[1], std::back_inserter(single));
  std::size_t expected = 0;
  for(const auto& line : lines) expected += line.first == levels[1];
  EXPECT_EQ(single.size(), expected);
}

// CGAL issue 6681: a source on a border edge (meshes with borders).
class Border_edge_sources : public Surface_queries {};

TEST_P(Border_edge_sources, match_smsp)
{
  const halfedge_descriptor h = border_halfedge_with_face(*mesh);
  ASSERT_NE(h, Mesh::null_halfedge()) << "a mesh with a border";
  check_edge_source(*mesh, h, 0.61, tolerance);
  Geodesic g(*mesh);
  g.add_source(on_halfedge(*mesh, h, 0.61));
  g.propagate();
  check_paths(g);
}

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Border_edge_sources,
                         ::testing::Values("mushroom.off", "b9_mesh.off", "elephant-with-holes.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

// Sources a billionth of an edge from a vertex (a point picked next to it),
// inside a face and on an edge: rays from there through the vertex turn by a
// wide angle over an ulp, but the distances are as well defined as anywhere.
// (Pencils whose source lay within 1e-7 of an edge's length from the edge's
// line took in the source's foot: paths that do not exist past a convex
// vertex, up to 1.4e-9 too short on these meshes, some shorter than the
// straight line and refused.)
class Sources_beside_a_vertex : public Surface_queries {};

TEST_P(Sources_beside_a_vertex, match_smsp)
{
  const std::size_t nf = num_faces(*mesh);
  for(std::size_t k = 0; k < 6; ++k) {
    const face_descriptor f(static_cast<Mesh::size_type>((k * 2654435761u + 17) % nf));
    const int i = static_cast<int>(k % 3);
    std::array<double, 3> b{{1e-9, 1e-9, 1e-9}};
    b[i] = 1 - 2e-9;
    SCOPED_TRACE("face " + std::to_string(std::size_t(f)) + ", corner " + std::to_string(i));
    check({}, {Location(f, b)});
    halfedge_descriptor h = halfedge(f, *mesh);
    for(int j = 0; j < i; ++j) h = next(h, *mesh);
    check_edge_source(*mesh, h, 1e-9, tolerance);                 // from corner i, beside it
    check_edge_source(*mesh, prev(h, *mesh), 1 - 1e-9, tolerance);   // to corner i, beside it
  }
}

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Sources_beside_a_vertex, ::testing::Values("eight.off", "elephant.off", "cow.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Surface_queries,
                         ::testing::Values("elephant.off", "mushroom.off", "cow.off", "b9_mesh.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

// degtri_sliding.off is flat, with three zero-area faces in a row.  A point
// of a zero-area face lies on edges of the faces around: paths from and to
// it leave through those (found by the data set sweep: up to 0.3 too long).
TEST(Zero_area_faces, sources_and_queries_in_zero_area_faces)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("degtri_sliding.off");
  ASSERT_TRUE(m);
  const double tolerance = 1e-12 * bbox_diagonal(*m);
  const std::vector<Location> queries = random_locations(*m, 100, 42);
  for(const Location& source : {Location(face_descriptor(5), {{0.3, 0.2, 0.5}}),    // a zero-area face
                                Location(face_descriptor(6), {{0.2, 0.3, 0.5}})}) {  // a regular one
    Geodesic g(*m);
    g.add_source(source);
    g.propagate();
    const Smsp_answers smsp = smsp_answers(*m, {}, {source}, queries);
    EXPECT_TRUE(distances_match(vertex_distances(g, *m), smsp.vertex_distance, tolerance));
    std::vector<double> at_queries;
    for(const Location& q : queries) {
      at_queries.push_back(g.distance(q));
      // The mesh is flat and the paths straight.
      EXPECT_NEAR(g.distance(q), std::sqrt(CGAL::squared_distance(g.point(q), g.point(source))), tolerance);
      std::vector<Point_3> path;
      g.shortest_path_points_to_source_points(q, std::back_inserter(path));
      EXPECT_NEAR(length(path), g.distance(q), tolerance);
    }
    EXPECT_TRUE(values_match(at_queries, smsp.query_distance, tolerance));
  }
}

// --------------------------------------------------------------------------
// Snapping and bad locations

// CGAL issue 9646: a vertex given as a face location is that vertex.
TEST(Source_locations, a_vertex_given_as_a_face_location_is_that_vertex)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const face_descriptor f(100);
  const vertex_descriptor corner = target(halfedge(f, *m), *m);   // barycentric coordinate 1
  const std::vector<double> reference = vtp_distances(*m, corner);
  for(const std::array<double, 3>& b : {std::array<double, 3>{{0, 1, 0}},
                                        std::array<double, 3>{{1e-17, 1 - 3e-16, 2e-16}},
                                        std::array<double, 3>{{0, 1 + 1e-13, -1e-13}}}) {
    Geodesic g(*m);
    EXPECT_TRUE(g.add_source(Location(f, b)));
    EXPECT_FALSE(g.add_source(corner)) << "the same source twice";
    ASSERT_EQ(g.sources().size(), 1u);
    EXPECT_TRUE(g.sources()[0].is_vertex());
    EXPECT_EQ(g.sources()[0].vertex, corner);
    g.propagate();
    EXPECT_EQ(g.distance(corner), 0.);
    EXPECT_EQ(vertex_distances(g, *m), reference);
  }
}

TEST(Source_locations, a_point_on_an_edge_up_to_rounding_is_on_the_edge)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const face_descriptor f(200);
  Geodesic exact(*m), rounded(*m);
  exact.add_source(Location(f, {{0.25, 0.75, 0}}));
  rounded.add_source(Location(f, {{0.25, 0.75 - 1e-14, 1e-14}}));
  EXPECT_FALSE(rounded.sources()[0].is_vertex());
  EXPECT_EQ(rounded.sources()[0].location.second[2], 0.);
  exact.propagate();
  rounded.propagate();
  // The same edge point up to the 1e-14 moved along the edge.
  EXPECT_TRUE(distances_match(vertex_distances(rounded, *m), vertex_distances(exact, *m), 1e-12 * bbox_diagonal(*m)));
}

TEST(Source_locations, bad_locations_are_rejected)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const face_descriptor f(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(const std::array<double, 3>& b : {std::array<double, 3>{{-0.1, 0.6, 0.5}}, std::array<double, 3>{{0.5, 0.5, 0.1}},
                                        std::array<double, 3>{{nan, 0.5, 0.5}}, std::array<double, 3>{{2, -0.5, -0.5}}})
    EXPECT_THROW(g.add_source(Location(f, b)), std::invalid_argument) << b[0] << " " << b[1] << " " << b[2];
  EXPECT_THROW(g.add_source(Location(Mesh::null_face(), {{1, 0, 0}})), std::invalid_argument);
  EXPECT_TRUE(g.sources().empty());
  g.add_source(vertex_descriptor(0));
  g.propagate();
  EXPECT_THROW(g.distance(Location(f, {{0.5, 0.6, 0}})), std::invalid_argument);
  EXPECT_THROW(g.remove_source(Location(f, {{0, 0, 0}})), std::invalid_argument);
}

TEST(Source_locations, remove_source_by_location)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const Location a(face_descriptor(10), {{0.2, 0.3, 0.5}}), b(face_descriptor(900), {{0.1, 0.1, 0.8}});
  EXPECT_TRUE(g.add_source(a));
  EXPECT_TRUE(g.add_source(b));
  EXPECT_FALSE(g.add_source(a));
  EXPECT_TRUE(g.remove_source(a));
  EXPECT_FALSE(g.remove_source(a));
  ASSERT_EQ(g.sources().size(), 1u);
  g.propagate();
  Geodesic only_b(*m);
  only_b.add_source(b);
  only_b.propagate();
  EXPECT_EQ(vertex_distances(g, *m), vertex_distances(only_b, *m));
}

// --------------------------------------------------------------------------
// Flat meshes: the geodesic distance is the Euclidean one

// A disc of radius 1 in the plane z = 0: a centre vertex, `rings` jittered
// rings of `points` vertices, a fan around the centre and split quads.
Mesh flat_disc(int rings, int points)
{
  Mesh m;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const vertex_descriptor centre = m.add_vertex(Point_3(0, 0, 0));
  std::vector<std::vector<vertex_descriptor> > ring;
  for(int r = 1; r <= rings; ++r) {
    ring.emplace_back();
    for(int k = 0; k < points; ++k) {
      const bool rim = r == rings;   // the rim stays on the unit circle
      const double a = 2 * CGAL_PI * (k + (rim ? 0. : jitter(rng))) / points;
      const double radius = (r + (rim ? 0. : jitter(rng))) / rings;
      ring.back().push_back(m.add_vertex(Point_3(radius * std::cos(a), radius * std::sin(a), 0)));
    }
  }
  for(int k = 0; k < points; ++k) m.add_face(centre, ring[0][k], ring[0][(k + 1) % points]);
  for(int r = 0; r + 1 < rings; ++r)
    for(int k = 0; k < points; ++k) {
      const int n = (k + 1) % points;
      m.add_face(ring[r][k], ring[r + 1][k], ring[r + 1][n]);
      m.add_face(ring[r][k], ring[r + 1][n], ring[r][n]);
    }
  return m;
}

TEST(Flat, point_distances_and_paths_are_euclidean)
{
  const Mesh m = flat_disc(8, 40);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  Geodesic g(m);
  const Location s(face_descriptor(57), {{0.2, 0.5, 0.3}});
  g.add_source(s);
  g.propagate();
  const Point_3 sp = g.point(s);
  for(const Location& q : random_locations(m, 200, 4)) {
    const double d = std::sqrt(CGAL::squared_distance(g.point(q), sp));
    EXPECT_NEAR(g.distance(q), d, 1e-14);
    std::vector<Point_3> path;
    g.shortest_path_points_to_source_points(q, std::back_inserter(path));
    ASSERT_GE(path.size(), 2u);
    EXPECT_NEAR(length(path), d, 1e-14);
    for(const Point_3& p : path)   // a straight segment
      EXPECT_NEAR(std::sqrt(CGAL::squared_distance(p, sp)) + std::sqrt(CGAL::squared_distance(p, g.point(q))), d, 1e-14);
  }
}

TEST(Flat, isolines_around_a_central_source_are_circles)
{
  const Mesh m = flat_disc(10, 48);
  Geodesic g(m);
  g.add_source(vertex_descriptor(0));
  g.propagate();
  for(double r : {0.25, 0.5, 0.8}) {
    std::vector<std::vector<Point_3> > lines;
    g.isolines(r, std::back_inserter(lines));
    ASSERT_EQ(lines.size(), 1u) << "radius " << r;
    const std::vector<Point_3>& c = lines.front();
    EXPECT_EQ(c.front(), c.back()) << "closed";
    std::vector<double> angles;
    for(const Point_3& p : c) {
      EXPECT_NEAR(std::sqrt(p.x() * p.x() + p.y() * p.y()), r, 1e-12);
      EXPECT_EQ(p.z(), 0.);
      angles.push_back(std::atan2(p.y(), p.x()));
    }
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2 * CGAL_PI - angles.back();
    for(std::size_t i = 1; i < angles.size(); ++i) gap = (std::max)(gap, angles[i] - angles[i - 1]);
    EXPECT_LT(gap, 0.2) << "radius " << r << ": the polyline goes all around";
  }
}

// --------------------------------------------------------------------------
// Another FaceGraph: Polyhedron_3 (no internal indices) answers the same

TEST(Mesh_types, polyhedron_answers_surface_queries_like_surface_mesh)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  typedef boost::graph_traits<Polyhedron> PGT;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("mushroom.off");
  ASSERT_TRUE(m);
  // The same vertices and faces, in the same order.
  std::vector<Point_3> points;
  for(vertex_descriptor v : vertices(*m)) points.push_back(m->point(v));
  std::vector<std::vector<std::size_t> > polygons;
  for(face_descriptor f : faces(*m)) {
    polygons.emplace_back();
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, *m), *m)) polygons.back().push_back(std::size_t(source(h, *m)));
  }
  Polyhedron p;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, p);
  std::vector<PGT::vertex_descriptor> pv(vertices(p).begin(), vertices(p).end());
  std::vector<PGT::face_descriptor> pf(faces(p).begin(), faces(p).end());
  ASSERT_EQ(pf.size(), num_faces(*m));
  std::map<PGT::vertex_descriptor, std::size_t> index;
  for(std::size_t i = 0; i < pv.size(); ++i) index[pv[i]] = i;
  // A Surface_mesh location as a Polyhedron location: the same weights on the same corners.
  auto to_polyhedron = [&](const Location& l) {
    std::array<double, 3> b{{0, 0, 0}};
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(pf[std::size_t(l.first)], p), p)) {
      const std::size_t v = index[source(h, p)];
      for(int j = 0; j < 3; ++j) if(polygons[std::size_t(l.first)][j] == v) b[k] = l.second[j];
      ++k;
    }
    return std::make_pair(pf[std::size_t(l.first)], b);
  };

  const Location s(face_descriptor(50), {{0.2, 0.3, 0.5}});
  Geodesic g(*m);
  CGAL::Surface_mesh_vtp_geodesic<Polyhedron> gp(p);
  g.add_source(s);
  gp.add_source(to_polyhedron(s));
  g.propagate();
  gp.propagate();
  const double tolerance = 1e-12 * bbox_diagonal(*m);
  for(std::size_t i = 0; i < pv.size(); ++i) EXPECT_NEAR(gp.distance(pv[i]), g.distance(vertex_descriptor(static_cast<Mesh::size_type>(i))), tolerance);
  for(const Location& q : random_locations(*m, 50, 23)) {
    EXPECT_NEAR(gp.distance(to_polyhedron(q)), g.distance(q), tolerance);
    std::vector<Point_3> a, b;
    g.shortest_path_points_to_source_points(q, std::back_inserter(a));
    gp.shortest_path_points_to_source_points(to_polyhedron(q), std::back_inserter(b));
    EXPECT_NEAR(length(b), length(a), tolerance);
  }
  std::vector<std::vector<Point_3> > lines;
  gp.isolines(0.5 * gp.distance(pv[100]), std::back_inserter(lines));
  EXPECT_FALSE(lines.empty());
}

// --------------------------------------------------------------------------
// Propagation control, reuse, threads

class Targeted : public ::testing::TestWithParam<std::string> {};

TEST_P(Targeted, stop_vertices_stops_early_with_exact_distances)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(GetParam());
  ASSERT_TRUE(m);
  const double tolerance = 1e-12 * bbox_diagonal(*m);
  Geodesic full(*m);
  full.add_source(vertex_descriptor(0));
  full.propagate();
  const std::vector<double> d = vertex_distances(full, *m);
  std::vector<std::pair<double, std::size_t> > order;
  for(std::size_t i = 0; i < d.size(); ++i) if(std::isfinite(d[i])) order.push_back(std::make_pair(d[i], i));
  std::sort(order.begin(), order.end());
  const vertex_descriptor median(static_cast<Mesh::size_type>(order[order.size() / 2].second));
  const vertex_descriptor quarter(static_cast<Mesh::size_type>(order[order.size() / 4].second));

  for(const std::vector<vertex_descriptor>& targets : {std::vector<vertex_descriptor>{median},
                                                       std::vector<vertex_descriptor>{quarter, median}}) {
    Geodesic g(*m);
    g.add_source(vertex_descriptor(0));
    g.propagate(vtp::stop_vertices(targets));
    for(vertex_descriptor t : targets) EXPECT_NEAR(g.distance(t), d[std::size_t(t)], tolerance);
    EXPECT_LT(g.statistics().vertices_popped, full.statistics().vertices_popped);
    EXPECT_LT(g.statistics().windows_propagated, full.statistics().windows_propagated);
    std::size_t finite = 0;
    for(vertex_descriptor v : vertices(*m)) {
      if(!std::isfinite(g.distance(v))) continue;
      ++finite;
      EXPECT_NEAR(g.distance(v), d[std::size_t(v)], tolerance) << "vertex " << std::size_t(v);
    }
    EXPECT_GE(finite, order.size() / 2);
    EXPECT_LT(finite, order.size());
    // Points known to be exact are reported, the others are +infinity.
    for(const Location& q : random_locations(*m, 50, 9)) {
      const double x = g.distance(q);
      if(std::isfinite(x)) EXPECT_NEAR(x, full.distance(q), tolerance);
    }
  }
  // Both package parameters chain, in either order.
  const vertex_descriptor one[] = { median };
  Geodesic a(*m), b(*m);
  a.add_source(vertex_descriptor(0));
  b.add_source(vertex_descriptor(0));
  a.propagate(vtp::stop_vertices(one).maximum_distance(2 * d[std::size_t(median)]));
  b.propagate(vtp::maximum_distance(2 * d[std::size_t(median)]).stop_vertices(one));
  EXPECT_EQ(vertex_distances(a, *m), vertex_distances(b, *m));
  EXPECT_NEAR(a.distance(median), d[std::size_t(median)], tolerance);
}

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Targeted, ::testing::Values("elephant.off", "mushroom.off", "cheese.off"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return sanitize_test_name(i.param); });

TEST(Targeted_propagation, an_unreachable_target_runs_to_the_end)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("cube-ouvert.off");   // vertex 8 is isolated
  ASSERT_TRUE(m);
  const vertex_descriptor isolated(8);
  ASSERT_TRUE(is_isolated_vertex(isolated, *m));
  const vertex_descriptor targets[] = { isolated };
  Geodesic g(*m);
  g.add_source(vertex_descriptor(0));
  g.propagate(vtp::stop_vertices(targets));
  EXPECT_EQ(g.distance(isolated), inf);
  EXPECT_EQ(vertex_distances(g, *m), vtp_distances(*m, vertex_descriptor(0)));
}

TEST(Reuse, new_sources_on_the_same_object_do_not_grow_memory)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const Location a(face_descriptor(10), {{0.2, 0.3, 0.5}});
  const vertex_descriptor b(1500);
  std::vector<std::size_t> memory;
  for(int run = 0; run < 6; ++run) {
    g.clear_sources();
    if(run % 2) g.add_source(b); else g.add_source(a);
    g.propagate();
    memory.push_back(g.memory_bytes());
  }
  // The propagation's storage reaches its size in the first two runs; only
  // the per-propagation query index (the sources by face) follows the
  // sources.  So from then on a run holds exactly what the run with the
  // same sources two runs before held.
  for(int run = 3; run < 6; ++run) EXPECT_EQ(memory[run], memory[run - 2]) << "run " << run;
  EXPECT_GT(memory[0], 0u);
}

TEST(Record_windows, without_windows_vertex_distances_stay_and_surface_queries_throw)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("mushroom.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  g.add_source(Location(face_descriptor(5), {{0.3, 0.3, 0.4}}));
  g.propagate();
  const std::vector<double> with = vertex_distances(g, *m);
  g.propagate(vtp::record_windows(false));
  EXPECT_EQ(vertex_distances(g, *m), with);
  EXPECT_EQ(g.statistics().recorded_windows, 0u);
  const Location q(face_descriptor(9), {{0.3, 0.3, 0.4}});
  EXPECT_THROW(g.distance(q), std::logic_error);
  std::vector<Point_3> path;
  EXPECT_THROW(g.shortest_path_points_to_source_points(q, std::back_inserter(path)), std::logic_error);
  // A location at a vertex is the vertex: no windows needed.
  EXPECT_EQ(g.distance(Location(face_descriptor(9), {{1, 0, 0}})), g.distance(source(halfedge(face_descriptor(9), *m), *m)));
}

// Queries are const and share nothing mutable: two threads get what one gets.
TEST(Threads, concurrent_queries_agree_with_serial_ones)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  g.add_source(vertex_descriptor(3));
  g.add_source(Location(face_descriptor(4000), {{0.1, 0.8, 0.1}}));
  g.propagate();
  const std::vector<Location> q = random_locations(*m, 400, 13);
  auto answer = [&](std::size_t begin, std::size_t end, std::vector<double>& out) {
    for(std::size_t i = begin; i < end; ++i) {
      std::vector<Point_3> path;
      g.shortest_path_points_to_source_points(q[i], std::back_inserter(path));
      out.push_back(g.distance(q[i]) + double(g.nearest_source(q[i])) + length(path));
    }
  };
  std::vector<double> serial, first, second;
  answer(0, q.size(), serial);
  std::thread t1(answer, 0, q.size() / 2, std::ref(first));
  std::thread t2(answer, q.size() / 2, q.size(), std::ref(second));
  t1.join();
  t2.join();
  first.insert(first.end(), second.begin(), second.end());
  EXPECT_EQ(first, serial);
}

// The visitor sees the query first, as Surface_mesh_shortest_path's does, then
// edge crossings inside edges and vertices, and the source last.
TEST(Path_sequence, events_run_from_the_query_to_the_source)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("cow.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const Location s(face_descriptor(77), {{0.3, 0.3, 0.4}});
  g.add_source(s);
  g.add_source(vertex_descriptor(1000));
  g.propagate();
  struct Recorder
  {
    const Mesh& mesh;
    int events = 0, crossings = 0, vertices_passed = 0, faces_reached = 0;
    bool ended = false;
    vertex_descriptor first_vertex, last_vertex;
    Location first_location, last_location;
    void operator()(halfedge_descriptor h, double t)
    {
      EXPECT_FALSE(ended);
      EXPECT_GT(events, 0) << "the query comes first";
      EXPECT_FALSE(is_border(h, mesh)) << "the path leaves a face";
      EXPECT_GT(t, 0.);
      EXPECT_LT(t, 1.);
      ++crossings;
      ++events;
    }
    void operator()(vertex_descriptor v)
    {
      EXPECT_FALSE(ended);
      if(events++ == 0) first_vertex = v;
      ++vertices_passed;
      last_vertex = v;
    }
    void operator()(face_descriptor f, const std::array<double, 3>& b)
    {
      EXPECT_FALSE(ended);
      if(events++ == 0) { first_location = Location(f, b); return; }
      ended = true;
      ++faces_reached;
      last_location = Location(f, b);
    }
  };
  std::size_t to_face_source = 0, to_vertex_source = 0;
  for(const Location& q : random_locations(*m, 100, 17)) {
    Recorder r{*m};
    const Geodesic::Shortest_path_result result = g.shortest_path_sequence_to_source_points(q, r);
    EXPECT_EQ(result.first, g.distance(q));
    EXPECT_EQ(std::size_t(result.second - g.source_points_begin()), g.nearest_source(q));
    EXPECT_EQ(r.first_location, q) << "the query, as given, comes first";
    if(g.nearest_source(q) == 0) {
      ++to_face_source;
      EXPECT_EQ(r.faces_reached, 1);
      EXPECT_LE(std::sqrt(CGAL::squared_distance(g.point(r.last_location), g.point(s))), 1e-12);
    } else {
      ++to_vertex_source;
      EXPECT_EQ(r.faces_reached, 0);
      EXPECT_GE(r.vertices_passed, 1);
      EXPECT_EQ(r.last_vertex, vertex_descriptor(1000));
    }
  }
  EXPECT_GT(to_face_source, 0u);
  EXPECT_GT(to_vertex_source, 0u);
  // A query at a source vertex is that one event; at a face source, the query and the source.
  Recorder r{*m};
  g.shortest_path_sequence_to_source_points(vertex_descriptor(1000), r);
  EXPECT_EQ(r.events, 1);
  EXPECT_EQ(r.first_vertex, vertex_descriptor(1000));
  Recorder at_face_source{*m};
  g.shortest_path_sequence_to_source_points(s, at_face_source);
  EXPECT_EQ(at_face_source.events, 2);
  EXPECT_EQ(at_face_source.first_location, s);
  EXPECT_EQ(at_face_source.last_location, s);
}

} // namespace

#ifdef SMVG_CLI_TOOL
#include <CGAL/IO/PLY.h>
#include <fstream>

namespace {

std::vector<std::vector<Point_3> > read_polylines(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::vector<Point_3> > lines;
  for(std::size_t n; in >> n;) {
    std::vector<Point_3> line(n);
    for(Point_3& p : line) in >> p;
    lines.push_back(line);
  }
  return lines;
}

// The tool's files read back with CGAL's readers agree with the library.
TEST(Cli, ply_path_and_isoline_files_read_back)
{
  const std::string mesh_path = cgal_mesh_path("elephant.off");
  const std::string dir = ::testing::TempDir();
  const std::string ply = dir + "/smvg_cli.ply", path = dir + "/smvg_cli_path.txt", iso = dir + "/smvg_cli_iso.txt";
  const std::string command = std::string(SMVG_CLI_TOOL) + " " + mesh_path + " --source 7 --source 2000" +
                              " --output-ply " + ply + " --path-to 10 --path-output " + path +
                              " --isolines 3 --isolines-output " + iso;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  g.add_source(vertex_descriptor(7));
  g.add_source(vertex_descriptor(2000));
  g.propagate();

  Mesh read;
  std::ifstream in(ply);
  ASSERT_TRUE(CGAL::IO::read_PLY(in, read)) << ply;
  ASSERT_EQ(num_vertices(read), num_vertices(*m));
  const auto distance = read.property_map<vertex_descriptor, double>("v:distance");
  const auto label = read.property_map<vertex_descriptor, int>("v:source");
  const auto color = read.property_map<vertex_descriptor, CGAL::IO::Color>("v:color");
  ASSERT_TRUE(distance.second && label.second && color.second);
  for(vertex_descriptor v : vertices(*m)) {
    EXPECT_EQ(distance.first[v], g.distance(v));
    EXPECT_EQ(label.first[v], int(g.nearest_source(v)));
  }

  const std::vector<std::vector<Point_3> > path_lines = read_polylines(path);
  ASSERT_EQ(path_lines.size(), 1u);
  EXPECT_EQ(path_lines[0].front(), m->point(vertex_descriptor(10)));
  EXPECT_NEAR(length(path_lines[0]), g.distance(vertex_descriptor(10)), 1e-12 * g.distance(vertex_descriptor(10)));

  double max_d = 0;
  for(vertex_descriptor v : vertices(*m)) max_d = (std::max)(max_d, g.distance(v));
  const std::vector<std::vector<Point_3> > iso_lines = read_polylines(iso);
  ASSERT_FALSE(iso_lines.empty());
  Tree tree(faces(*m).first, faces(*m).second, *m);
  for(const auto& line : iso_lines)
    for(const Point_3& p : line) {
      const double d = g.distance(PMP::locate_with_AABB_tree(p, tree, *m));
      double nearest_level = inf;
      for(int i = 1; i <= 3; ++i) nearest_level = (std::min)(nearest_level, std::abs(d - max_d * i / 4));
      EXPECT_LE(nearest_level, 1e-9 * bbox_diagonal(*m));
    }
}

} // namespace
#endif
