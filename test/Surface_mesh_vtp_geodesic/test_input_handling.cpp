// Inputs that are no plain manifold mesh: triangle_soup_to_surface_mesh()
// (orientation, split non-manifold vertices, the refusals and their
// messages), geodesics through glued vertices (vertex_index_map) against an
// SMSP-based oracle, check_input() and Statistics::unreachable_vertices.

#include "vtp_test_meshes.h"

#include <CGAL/Surface_mesh_vtp_geodesic/check_input.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

namespace {

using namespace vtp_test;
namespace smvg = CGAL::Surface_mesh_vtp_geodesics_3;
typedef std::array<std::size_t, 3> Triangle;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;

struct Soup
{
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
};

Soup read_soup(const std::string& path)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(path, points, polygons)) << path;
  Soup s;
  s.points = points;
  for(const auto& p : polygons) s.triangles.push_back(Triangle{{p.at(0), p.at(1), p.at(2)}});
  return s;
}

// The regular tetrahedron of edge 2 sqrt(2), and its point reflection
// through its vertex 0: two closed surfaces that share one vertex.
Soup pinched_tetrahedra()
{
  Soup s;
  s.points = { Point_3(1, 1, 1), Point_3(1, -1, -1), Point_3(-1, 1, -1), Point_3(-1, -1, 1),
               Point_3(1, 3, 3), Point_3(3, 1, 3), Point_3(3, 3, 1) };
  s.triangles = { {{0, 1, 2}}, {{0, 3, 1}}, {{0, 2, 3}}, {{1, 3, 2}},
                  {{0, 5, 4}}, {{0, 4, 6}}, {{0, 6, 5}}, {{4, 5, 6}} };
  return s;
}

std::string refusal(const Soup& s)
{
  Mesh m;
  try {
    smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  } catch(const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

std::vector<vertex_descriptor> face_vertices(const Mesh& m, std::size_t f)
{
  std::vector<vertex_descriptor> r;
  for(vertex_descriptor v : vertices_around_face(halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f)), m), m)) r.push_back(v);
  return r;
}

// The cyclic order of a face, from its smallest vertex on.
std::vector<std::size_t> cyclic(std::vector<std::size_t> f)
{
  std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  return f;
}

std::vector<std::size_t> soup_face(const Mesh& m, const smvg::Triangle_soup_conversion& c, std::size_t f)
{
  std::vector<std::size_t> r;
  for(vertex_descriptor v : face_vertices(m, f)) r.push_back(c.soup_vertex[std::size_t(v)]);
  return cyclic(r);
}

TEST(Triangle_soup, a_consistent_soup_keeps_its_numbering_and_orientation)
{
  Soup s = read_soup(cgal_mesh_path("elephant.off"));
  s.points.push_back(s.points[0]);         // a duplicate point, isolated
  s.points.push_back(Point_3(9, 9, 9));    // an isolated point
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  EXPECT_TRUE(c.flipped_faces.empty());
  EXPECT_TRUE(c.split_vertices.empty());
  ASSERT_EQ(num_vertices(m), s.points.size());
  ASSERT_EQ(num_faces(m), s.triangles.size());
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    EXPECT_EQ(m.point(vertex_descriptor(static_cast<Mesh::size_type>(v))), s.points[v]);
    EXPECT_EQ(c.soup_vertex[v], v);
  }
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
    ASSERT_EQ(soup_face(m, c, f), cyclic({s.triangles[f][0], s.triangles[f][1], s.triangles[f][2]})) << f;
  EXPECT_TRUE(m.is_valid(false));
}

TEST(Triangle_soup, a_flipped_face_is_flipped_back_and_the_distances_are_unchanged)
{
  const Soup good = read_soup(cgal_mesh_path("elephant.off"));
  for(std::size_t flipped : { std::size_t(0), std::size_t(1234) }) {
    Soup bad = good;
    std::swap(bad.triangles[flipped][1], bad.triangles[flipped][2]);
    Mesh m, reference;
    const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(bad.points, bad.triangles, m);
    smvg::triangle_soup_to_surface_mesh(good.points, good.triangles, reference);
    EXPECT_EQ(c.flipped_faces, std::vector<std::size_t>{flipped});
    EXPECT_TRUE(c.split_vertices.empty());
    for(std::size_t f = 0; f < good.triangles.size(); ++f)
      ASSERT_EQ(soup_face(m, c, f), cyclic({good.triangles[f][0], good.triangles[f][1], good.triangles[f][2]})) << f;
    EXPECT_EQ(vtp_distances(m, vertex_descriptor(7)), vtp_distances(reference, vertex_descriptor(7)));
  }
}

// The halfedges of a mesh face from halfedge(f) on end at the soup face's
// corners in the soup's order (backwards for a reversed face): what the
// tool's edge sources `e:3f+k:t` and face coordinates in the file's order
// rely on.
TEST(Triangle_soup, each_face_starts_at_the_soups_first_corner)
{
  Soup elephant = read_soup(cgal_mesh_path("elephant.off"));
  for(std::size_t f = 0; f < elephant.triangles.size(); f += 3)   // faces that start at another corner
    std::rotate(elephant.triangles[f].begin(), elephant.triangles[f].begin() + 1 + f % 2, elephant.triangles[f].end());
  std::swap(elephant.triangles[1234][1], elephant.triangles[1234][2]);   // reversed back
  for(const Soup& s : { elephant, pinched_tetrahedra() }) {
    Mesh m;
    const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
    for(std::size_t f = 0; f < s.triangles.size(); ++f) {
      const bool reversed = std::binary_search(c.flipped_faces.begin(), c.flipped_faces.end(), f);
      const halfedge_descriptor h = halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f)), m);
      const halfedge_descriptor second = reversed ? prev(h, m) : next(h, m);
      const halfedge_descriptor third = reversed ? next(h, m) : prev(h, m);
      ASSERT_EQ((Triangle{{c.soup_vertex[std::size_t(target(h, m))], c.soup_vertex[std::size_t(target(second, m))],
                           c.soup_vertex[std::size_t(target(third, m))]}}), s.triangles[f])
        << "face " << f << (reversed ? " (reversed)" : "");
    }
  }
}

TEST(Triangle_soup, the_orientation_reversing_fewest_faces_is_chosen)
{
  // All faces but face 0 reversed: reversing face 0 alone makes it consistent.
  Soup s = read_soup(cgal_mesh_path("elephant.off"));
  for(std::size_t f = 1; f < s.triangles.size(); ++f) std::swap(s.triangles[f][1], s.triangles[f][2]);
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  EXPECT_EQ(c.flipped_faces, std::vector<std::size_t>{0});
}

TEST(Triangle_soup, refusals_say_what_is_wrong)
{
  Soup s = pinched_tetrahedra();
  s.triangles[2] = {{0, 0, 1}};
  EXPECT_EQ(refusal(s), "face 2 has the vertex 0 twice (a degenerate face)");

  s = pinched_tetrahedra();
  s.triangles[3] = {{1, 3, 7}};
  EXPECT_EQ(refusal(s), "face 3: vertex index 7 is out of range (the mesh has 7 vertices)");

  s = pinched_tetrahedra();
  s.points[5] = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_EQ(refusal(s), "vertex 5 has a coordinate that is not a finite number");
  s.points[5] = Point_3(0, inf, 0);
  EXPECT_EQ(refusal(s), "vertex 5 has a coordinate that is not a finite number");

  // A third face on the edge 0-1 of the tetrahedron.
  s = pinched_tetrahedra();
  s.triangles.push_back({{1, 0, 5}});
  EXPECT_EQ(refusal(s), "the edge between vertices 0 and 1 is shared by 3 faces (at most 2 can share an edge)");

  // The five-vertex Moebius strip.
  Soup moebius;
  for(int i = 0; i < 5; ++i) moebius.points.push_back(Point_3(std::cos(i * 1.2566), std::sin(i * 1.2566), 0.1 * i));
  moebius.triangles = { {{0, 1, 2}}, {{1, 2, 3}}, {{2, 3, 4}}, {{3, 4, 0}}, {{4, 0, 1}} };
  EXPECT_EQ(refusal(moebius), "the mesh is not orientable (like a Möbius strip): its faces cannot be oriented "
                              "consistently across their shared edges");

  std::vector<std::vector<std::size_t> > quads = { { 0, 1, 2, 3 } };
  Mesh m;
  try {
    smvg::triangle_soup_to_surface_mesh(pinched_tetrahedra().points, quads, m);
    ADD_FAILURE() << "a quad was accepted";
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "face 0 has 4 vertices, not 3 (only triangle meshes are supported)");
  }
  std::vector<std::array<int, 3> > negative = { {{0, -1, 2}} };
  try {
    smvg::triangle_soup_to_surface_mesh(pinched_tetrahedra().points, negative, m);
    ADD_FAILURE() << "a negative index was accepted";
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "face 0: vertex index -1 is out of range (the mesh has 7 vertices)");
  }
}

TEST(Triangle_soup, a_pinch_vertex_is_split_and_geodesics_pass_through_it_when_glued)
{
  const Soup s = pinched_tetrahedra();
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  EXPECT_EQ(c.split_vertices, std::vector<std::size_t>{0});
  ASSERT_EQ(num_vertices(m), 8u);   // the copy comes after the soup's vertices
  EXPECT_EQ(c.soup_vertex.back(), 0u);
  EXPECT_EQ(m.point(vertex_descriptor(7)), s.points[0]);
  EXPECT_TRUE(m.is_valid(false));

  const double edge = 2 * std::sqrt(2.);
  Geodesic glued(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(c)));
  glued.add_source(vertex_descriptor(1));
  glued.propagate();
  for(std::size_t v = 4; v < 7; ++v)
    EXPECT_NEAR(glued.distance(vertex_descriptor(static_cast<Mesh::size_type>(v))), 2 * edge, 1e-14 * edge) << v;
  EXPECT_EQ(glued.distance(vertex_descriptor(7)), glued.distance(vertex_descriptor(0)));
  EXPECT_NEAR(glued.distance(vertex_descriptor(0)), edge, 1e-14 * edge);
  EXPECT_EQ(glued.statistics().unreachable_vertices, 0u);

  // Without the gluing the second tetrahedron is another component.
  Geodesic split(m);
  split.add_source(vertex_descriptor(1));
  split.propagate();
  EXPECT_EQ(split.distance(vertex_descriptor(5)), inf);
  EXPECT_EQ(split.statistics().unreachable_vertices, 4u);   // the copy and the three others
}

// CGAL's polygon_mesh.off: two vertices where boundary loops touch.  The
// oracle: SMSP on the split mesh from the source and from every copy, then
// Dijkstra over the glued vertices (a shortest path passes each at most once).
TEST(Triangle_soup, boundary_loops_touching_at_a_vertex_against_an_smsp_oracle)
{
  const Soup s = read_soup(cgal_mesh_path("polygon_mesh.off"));
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  ASSERT_EQ(c.split_vertices.size(), 2u);
  ASSERT_EQ(num_vertices(m), c.soup_vertex.size());
  ASSERT_GE(num_vertices(m), s.points.size() + 2);   // one vertex at least per extra fan
  EXPECT_TRUE(m.is_valid(false));

  const vertex_descriptor source(100);
  std::vector<std::size_t> keys = { std::size_t(source) };   // glued points: the source and the split vertices
  std::vector<std::vector<vertex_descriptor> > copies = { { source } };
  for(std::size_t v : c.split_vertices) {
    keys.push_back(v);
    copies.emplace_back();
    for(std::size_t i = 0; i < c.soup_vertex.size(); ++i)
      if(c.soup_vertex[i] == v) copies.back().push_back(vertex_descriptor(static_cast<Mesh::size_type>(i)));
  }
  std::vector<std::vector<std::vector<double> > > from(keys.size());   // SMSP from every copy of every key
  for(std::size_t k = 0; k < keys.size(); ++k)
    for(vertex_descriptor v : copies[k]) from[k].push_back(smsp_distances(m, v));
  auto between = [&](std::size_t k, std::size_t vertex) {   // from glued point k to a mesh vertex
    double d = inf;
    for(const std::vector<double>& f : from[k]) d = (std::min)(d, f[vertex]);
    return d;
  };
  std::vector<double> g(keys.size(), inf);   // Dijkstra over the glued points (a handful: quadratic)
  std::vector<char> done(keys.size(), 0);
  g[0] = 0;
  for(std::size_t round = 0; round < keys.size(); ++round) {
    std::size_t k = keys.size();
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(!done[i] && (k == keys.size() || g[i] < g[k])) k = i;
    done[k] = 1;
    for(std::size_t j = 0; j < keys.size(); ++j)
      for(vertex_descriptor v : copies[j]) g[j] = (std::min)(g[j], g[k] + between(k, std::size_t(v)));
  }
  std::vector<double> expected;
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    double d = inf;
    for(std::size_t k = 0; k < keys.size(); ++k) d = (std::min)(d, g[k] + between(k, v));
    expected.push_back(d);
  }

  Geodesic glued(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(c)));
  glued.add_source(source);
  glued.propagate();
  std::vector<double> d;
  for(std::size_t v = 0; v < s.points.size(); ++v) d.push_back(glued.distance(vertex_descriptor(static_cast<Mesh::size_type>(v))));
  EXPECT_TRUE(distances_match(d, expected, 1e-12 * bbox_diagonal(m)));
  // The gluing matters here: some vertex is nearer through a split vertex.
  const std::vector<double> unglued = vtp_distances(m, source);
  std::size_t shorter = 0;
  for(std::size_t v = 0; v < s.points.size(); ++v) shorter += d[v] < unglued[v] - 1e-9 * bbox_diagonal(m);
  EXPECT_GT(shorter, 0u);
}

TEST(Check_input, counts_components_isolated_vertices_zero_area_faces_loops_and_non_manifold_vertices)
{
  // A tetrahedron, a triangle, a triangle with collinear corners, a triangle
  // with two equal corners, and an isolated vertex.
  Soup s = pinched_tetrahedra();
  s.points.resize(4);
  s.triangles.resize(4);
  const std::vector<Point_3> more = { Point_3(5, 0, 0), Point_3(6, 0, 0), Point_3(5, 1, 0),
                                      Point_3(7, 0, 0), Point_3(8, 0, 0), Point_3(9, 0, 0),
                                      Point_3(7, 5, 0), Point_3(7, 5, 0), Point_3(8, 6, 0), Point_3(0, 9, 9) };
  s.points.insert(s.points.end(), more.begin(), more.end());
  s.triangles.insert(s.triangles.end(), { {{4, 5, 6}}, {{7, 8, 9}}, {{10, 11, 12}} });
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  const smvg::Input_report r = smvg::check_input(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(c)));
  EXPECT_EQ(r.vertices, 14u);
  EXPECT_EQ(r.faces, 7u);
  EXPECT_EQ(r.connected_components, 4u);
  EXPECT_EQ(r.isolated_vertices, 1u);
  EXPECT_EQ(r.zero_area_faces, 2u);
  EXPECT_EQ(r.boundary_loops, 3u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);

  Geodesic g(m);
  g.add_source(vertex_descriptor(0));
  g.propagate();
  EXPECT_EQ(g.statistics().unreachable_vertices, 10u);
  g.propagate(smvg::parameters::maximum_distance(0.5));
  EXPECT_EQ(g.statistics().unreachable_vertices, 13u);
}

TEST(Check_input, glued_vertices_are_one_point_and_non_manifold)
{
  const Soup s = pinched_tetrahedra();
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  const smvg::Input_report glued = smvg::check_input(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(c)));
  EXPECT_EQ(glued.vertices, 7u);
  EXPECT_EQ(glued.connected_components, 1u);
  EXPECT_EQ(glued.non_manifold_vertices, 1u);
  EXPECT_EQ(glued.boundary_loops, 0u);
  const smvg::Input_report split = smvg::check_input(m);
  EXPECT_EQ(split.vertices, 8u);
  EXPECT_EQ(split.connected_components, 2u);
  EXPECT_EQ(split.non_manifold_vertices, 0u);
}

TEST(Check_input, agrees_with_cgal_on_a_mesh_of_the_data_set)
{
  const Soup s = read_soup(cgal_mesh_path("polygon_mesh.off"));
  Mesh m;
  const smvg::Triangle_soup_conversion c = smvg::triangle_soup_to_surface_mesh(s.points, s.triangles, m);
  const smvg::Input_report r = smvg::check_input(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(c)));
  std::vector<Mesh::Halfedge_index> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(cycles));
  EXPECT_EQ(r.boundary_loops, cycles.size());
  EXPECT_EQ(r.non_manifold_vertices, c.split_vertices.size());
  EXPECT_EQ(r.vertices, s.points.size());
  EXPECT_EQ(r.faces, s.triangles.size());
  // Without the gluing, CGAL's components of the split mesh are at least as many.
  auto component = m.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
  EXPECT_GE(CGAL::Polygon_mesh_processing::connected_components(m, component), r.connected_components);
  EXPECT_EQ(r.connected_components, 1u);
  EXPECT_EQ(r.isolated_vertices, 0u);
}

} // namespace
