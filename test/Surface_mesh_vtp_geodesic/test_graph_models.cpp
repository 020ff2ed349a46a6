// Reach: what users of CGAL's Surface_mesh_shortest_path and of other graph
// models and kernels can hand the class.
//  - SMSP's own example, moved to this package (vtp_migrating_from_smsp), and
//    the SMSP-named members against Surface_mesh_shortest_path itself;
//  - a mesh with exact points (Epeck) against the same mesh in doubles;
//  - Seam_mesh against the mesh cut open along the seam, Face_filtered_graph
//    against the patch copied out, and a vertex_point_map other than the
//    mesh's own (scaled points, scaled distances).

#include "vtp_test_meshes.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace {

using namespace vtp_test;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;

typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef std::array<double, 3> Barycentric;

double euclid(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

double length(const std::vector<Point_3>& polyline)
{
  double l = 0;
  for(std::size_t i = 1; i < polyline.size(); ++i) l += euclid(polyline[i - 1], polyline[i]);
  return l;
}

std::shared_ptr<const Mesh> elephant()
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  EXPECT_TRUE(m) << "CGAL's elephant.off";
  return m;
}

// --------------------------------------------------------------------------
// Migrating from Surface_mesh_shortest_path

std::vector<double> read_distances(const std::string& path)
{
  std::ifstream in(path);
  std::vector<double> d;
  for(std::string line; std::getline(in, line);) d.push_back(line == "inf" ? inf : std::stod(line));
  return d;
}

std::vector<std::vector<Point_3> > read_polylines(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::vector<Point_3> > lines;
  for(std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::size_t n = 0;
    s >> n;
    lines.emplace_back();
    for(std::size_t i = 0; i < n; ++i) {
      double x, y, z;
      s >> x >> y >> z;
      lines.back().push_back(Point_3(x, y, z));
    }
    EXPECT_TRUE(bool(s)) << "a short polyline line in " << path;
  }
  return lines;
}

// The example prints what CGAL's shortest_paths.cpp prints with
// Surface_mesh_shortest_path (same mesh, same random face, same point), and
// the distances too.
TEST(Migrating_from_smsp, the_rewritten_example_writes_what_smsp_computes)
{
#if !defined(SMVG_MIGRATING_EXAMPLE) || !defined(SMVG_EXAMPLE_MESH) || !defined(SMVG_TEST_WORK_DIR)
  GTEST_SKIP() << "the example vtp_migrating_from_smsp is not built (SMVG_BUILD_EXAMPLES=OFF)";
#else
  const std::string command = std::string("cd '") + SMVG_TEST_WORK_DIR + "' && '" + SMVG_MIGRATING_EXAMPLE + "' '" +
                              SMVG_EXAMPLE_MESH + "' > example.out";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string dir = std::string(SMVG_TEST_WORK_DIR) + "/";
  const std::vector<double> distances = read_distances(dir + "vtp_migrating_from_smsp.distances.txt");
  const std::vector<std::vector<Point_3> > paths = read_polylines(dir + "vtp_migrating_from_smsp.polylines.txt");

  Mesh mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(SMVG_EXAMPLE_MESH, mesh));
  CGAL::Random rand(7915421);   // the example's face, as shortest_paths.cpp picks it
  const face_descriptor f(static_cast<Mesh::size_type>(rand.get_int(0, static_cast<int>(num_faces(mesh)))));
  const Location source(f, {{0.25, 0.5, 0.25}});
  const Smsp_paths smsp = smsp_paths_to_every_vertex(mesh, source);

  const double tolerance = 1e-12 * bbox_diagonal(mesh);
  ASSERT_EQ(distances.size(), num_vertices(mesh));
  ASSERT_EQ(paths.size(), num_vertices(mesh));
  EXPECT_TRUE(distances_match(distances, smsp.distance, tolerance, "SMSP"));
  const Point_3 source_point = CGAL::Polygon_mesh_processing::construct_point(source, mesh);
  std::size_t i = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    ASSERT_GE(paths[i].size(), 2u) << "vertex " << i;
    EXPECT_EQ(paths[i].front(), mesh.point(v)) << "vertex " << i;
    EXPECT_LE(euclid(paths[i].back(), source_point), tolerance) << "vertex " << i;
    EXPECT_NEAR(length(paths[i]), length(smsp.path[i]), tolerance) << "vertex " << i;
    EXPECT_NEAR(length(paths[i]), distances[i], tolerance) << "vertex " << i;
    ++i;
  }
#endif
}

// add_source_point() and friends: SMSP's iterators, results and aliases.
TEST(Smsp_vocabulary, sources_iterators_and_results)
{
  std::shared_ptr<const Mesh> e = elephant();
  ASSERT_TRUE(e);
  Mesh mesh = *e;
  // A triangle far away: a component no source reaches.
  const vertex_descriptor a = mesh.add_vertex(Point_3(10, 10, 10)), b = mesh.add_vertex(Point_3(11, 10, 10)),
                          c = mesh.add_vertex(Point_3(10, 11, 10));
  const face_descriptor far_face = mesh.add_face(a, b, c);
  ASSERT_NE(far_face, Mesh::null_face());

  Geodesic g(mesh);
  const vertex_descriptor v0(0);
  const Location l1(face_descriptor(100), {{0.2, 0.3, 0.5}});
  const Geodesic::Source_point_iterator s0 = g.add_source_point(v0);
  const Geodesic::Source_point_iterator s1 = g.add_source_point(l1.first, l1.second);
  EXPECT_EQ(s0 - g.source_points_begin(), 0);
  EXPECT_EQ(s1 - g.source_points_begin(), 1);
  EXPECT_EQ(*s0, g.face_location(v0));
  EXPECT_EQ(*s1, l1);
  EXPECT_EQ(s1->first, l1.first);
  EXPECT_EQ(g.add_source_point(v0), s0) << "a source already added is that source";
  EXPECT_EQ(g.number_of_source_points(), 2u);
  EXPECT_EQ(g.source_points_end() - g.source_points_begin(), 2);

  EXPECT_TRUE(g.changed_since_last_build());
  EXPECT_THROW(g.shortest_distance_to_source_points(v0), std::logic_error) << "queries do not propagate";
  g.build_sequence_tree();
  EXPECT_FALSE(g.changed_since_last_build());
  const std::size_t windows = g.statistics().windows_propagated;
  g.build_sequence_tree();   // up to date: nothing to do
  EXPECT_EQ(g.statistics().windows_propagated, windows);

  std::size_t reached = 0, unreached = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    const Geodesic::Shortest_path_result r = g.shortest_distance_to_source_points(v);
    EXPECT_EQ(r.first, g.distance(v));
    if(std::isinf(r.first)) {
      ++unreached;
      EXPECT_EQ(r.second, g.source_points_end());
    } else {
      ++reached;
      EXPECT_EQ(std::size_t(r.second - g.source_points_begin()), g.nearest_source(v));
    }
  }
  EXPECT_EQ(unreached, 3u);
  EXPECT_EQ(reached, num_vertices(mesh) - 3);
  const Geodesic::Shortest_path_result far = g.shortest_distance_to_source_points(far_face, {{0.3, 0.3, 0.4}});
  EXPECT_TRUE(std::isinf(far.first) && far.first > 0);
  EXPECT_EQ(far.second, g.source_points_end());
  std::vector<Point_3> none;
  EXPECT_EQ(g.shortest_path_points_to_source_points(a, std::back_inserter(none)).second, g.source_points_end());
  EXPECT_TRUE(none.empty());

  // Paths return what the distance queries return.
  for(const Location& q : random_locations(*e, 10, 3)) {
    std::vector<Point_3> path;
    const Geodesic::Shortest_path_result r = g.shortest_path_points_to_source_points(q.first, q.second, std::back_inserter(path));
    EXPECT_EQ(r, g.shortest_distance_to_source_points(q.first, q.second));
    EXPECT_NEAR(length(path), r.first, 1e-12 * r.first);
  }

  // Iterators survive additions; removal by iterator; ranges; clear().
  const Geodesic::Source_point_iterator s2 = g.add_source_point(vertex_descriptor(500));
  EXPECT_EQ(*s0, g.face_location(v0));
  EXPECT_EQ(*s1, l1);
  EXPECT_EQ(*s2, g.face_location(vertex_descriptor(500)));
  g.remove_source_point(s1);
  EXPECT_EQ(g.number_of_source_points(), 2u);
  EXPECT_EQ(*g.source_points_begin(), g.face_location(v0));
  EXPECT_EQ(g.sources()[1].vertex, vertex_descriptor(500));
  EXPECT_EQ(*s1, g.face_location(vertex_descriptor(500))) << "after a removal, an iterator points to the next source";
  EXPECT_TRUE(g.changed_since_last_build());
  const std::vector<Location> range = random_locations(*e, 3, 5);
  const Geodesic::Source_point_iterator first = g.add_source_points(range.begin(), range.end());
  EXPECT_EQ(first - g.source_points_begin(), 2);
  EXPECT_EQ(*first, range[0]);
  EXPECT_EQ(g.number_of_source_points(), 5u);
  g.remove_all_source_points();
  EXPECT_EQ(g.number_of_source_points(), 0u);
  g.add_source_point(v0);
  g.clear();
  EXPECT_EQ(g.number_of_source_points(), 0u);
  EXPECT_THROW(g.distance(v0), std::logic_error);
}

// point(), face_location(): SMSP's conventions, on the border too.
TEST(Smsp_vocabulary, points_and_face_locations)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant-with-holes.off");
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const double tolerance = 1e-15 * bbox_diagonal(*m);
  std::size_t border = 0;
  for(halfedge_descriptor h : halfedges(*m)) {
    if(std::size_t(h) % 7 != 0 && !is_border(h, *m)) continue;
    border += is_border(h, *m);
    const double t = 0.3;
    const Point_3 expected = CGAL::barycenter(m->point(source(h, *m)), 1 - t, m->point(target(h, *m)), t);
    EXPECT_LE(euclid(g.point(h, t), expected), tolerance);
    EXPECT_LE(euclid(Geodesic::point(h, t, *m), expected), tolerance);
    const Geodesic::Face_location l = g.face_location(h, t);
    ASSERT_NE(l.first, Mesh::null_face());
    EXPECT_LE(euclid(g.point(l.first, l.second), expected), tolerance);
  }
  EXPECT_GT(border, 0u);
  for(vertex_descriptor v : vertices(*m)) {
    const Geodesic::Face_location l = g.face_location(v);
    EXPECT_EQ(g.point(l.first, l.second), m->point(v));
    EXPECT_EQ(g.point(v), m->point(v));
    EXPECT_EQ(Geodesic::point(v, *m), m->point(v));
  }
  for(const Location& l : random_locations(*m, 20, 9))
    EXPECT_LE(euclid(Geodesic::point(l.first, l.second, *m), g.point(l.first, l.second)), tolerance);
}

// locate() as SMSP's, with and without a tree, from points and rays.
TEST(Smsp_vocabulary, locate_agrees_with_smsp)
{
  std::shared_ptr<const Mesh> m = elephant();
  ASSERT_TRUE(m);
  Geodesic g(*m);
  const double diagonal = bbox_diagonal(*m);
  std::vector<Point_3> points;
  std::vector<K::Ray_3> rays;
  std::mt19937 rng(21);
  std::normal_distribution<double> offset(0, 0.01 * diagonal);
  for(const Location& l : random_locations(*m, 20, 13)) {
    const Point_3 p = g.point(l.first, l.second);
    points.push_back(p + Vector_3(offset(rng), offset(rng), offset(rng)));
    rays.push_back(K::Ray_3(p + Vector_3(0, 0, diagonal), p));   // from above, down through p
  }
  rays.push_back(K::Ray_3(Point_3(10, 10, 10), Point_3(20, 10, 10)));   // misses
  const std::vector<Location> smsp = smsp_locate(*m, points, rays);

  CGAL::AABB_tree<Geodesic::AABB_face_graph_traits> tree;
  g.build_aabb_tree(tree);
  std::vector<Geodesic::Face_location> ours;
  for(const Point_3& p : points) {
    ours.push_back(g.locate(p, tree));
    EXPECT_EQ(g.locate(p), ours.back()) << "with or without a tree";
  }
  for(const K::Ray_3& r : rays) {
    ours.push_back(g.locate(r, tree));
    EXPECT_EQ(g.locate(r), ours.back()) << "with or without a tree";
  }
  ASSERT_EQ(ours.size(), smsp.size());
  for(std::size_t i = 0; i + 1 < ours.size(); ++i) {
    ASSERT_NE(ours[i].first, Mesh::null_face()) << i;
    EXPECT_LE(euclid(g.point(ours[i].first, ours[i].second), g.point(smsp[i].first, smsp[i].second)), 1e-12 * diagonal) << i;
  }
  EXPECT_EQ(ours.back().first, Mesh::null_face());
  EXPECT_EQ(smsp.back().first, Mesh::null_face());
}

// The visitor sees SMSP's first and last events, and the path is as long.
TEST(Smsp_vocabulary, path_sequences_begin_and_end_as_smsp_s)
{
  std::shared_ptr<const Mesh> m = elephant();
  ASSERT_TRUE(m);
  const Location source(face_descriptor(10), {{0.2, 0.3, 0.5}});
  Geodesic g(*m);
  g.add_source_point(source);
  g.build_sequence_tree();
  struct Recorder
  {
    std::vector<Path_event> events;
    void operator()(halfedge_descriptor h, double t) { events.push_back({Path_event::edge, std::size_t(h), {{t, 0, 0}}}); }
    void operator()(vertex_descriptor v) { events.push_back({Path_event::vertex, std::size_t(v), {{0, 0, 0}}}); }
    void operator()(face_descriptor f, const Barycentric& b) { events.push_back({Path_event::face, std::size_t(f), b}); }
  };
  // The polyline of a sequence, whoever reported it.
  auto points = [&](const std::vector<Path_event>& events) {
    std::vector<Point_3> p;
    for(const Path_event& e : events) {
      if(e.kind == Path_event::edge) p.push_back(g.point(halfedge_descriptor(Mesh::size_type(e.index)), e.value[0]));
      else if(e.kind == Path_event::vertex) p.push_back(g.point(vertex_descriptor(Mesh::size_type(e.index))));
      else p.push_back(g.point(face_descriptor(Mesh::size_type(e.index)), e.value));
    }
    return p;
  };
  const double tolerance = 1e-12 * bbox_diagonal(*m);
  for(const Location& q : random_locations(*m, 20, 31)) {
    Recorder r;
    g.shortest_path_sequence_to_source_points(q.first, q.second, r);
    std::vector<Path_event> smsp = smsp_sequence(*m, source, q);
    ASSERT_GE(r.events.size(), 2u);
    ASSERT_GE(smsp.size(), 2u);
    for(const Path_event* e : {&r.events.front(), &smsp.front()}) {
      EXPECT_EQ(e->kind, Path_event::face);
      EXPECT_EQ(e->index, std::size_t(q.first));
      EXPECT_EQ(e->value, q.second);
    }
    for(const Path_event* e : {&r.events.back(), &smsp.back()}) {
      EXPECT_EQ(e->kind, Path_event::face);
      EXPECT_EQ(e->index, std::size_t(source.first));
      EXPECT_EQ(e->value, source.second);
    }
    EXPECT_NEAR(length(points(r.events)), length(points(smsp)), tolerance);
    EXPECT_NEAR(length(points(r.events)), g.distance(q), tolerance);
  }
  // Without the windows a path cannot be traced: refused before any event.
  g.propagate(vtp::record_windows(false));
  Recorder r;
  EXPECT_THROW(g.shortest_path_sequence_to_source_points(vertex_descriptor(7), r), std::logic_error);
  EXPECT_TRUE(r.events.empty());
}

// --------------------------------------------------------------------------
// A mesh with exact points

typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
typedef CGAL::Surface_mesh_vtp_geodesic<Exact_mesh> Exact_geodesic;

static_assert(std::is_same<Exact_geodesic::FT, double>::value, "an exact mesh propagates in double");
static_assert(std::is_same<Exact_geodesic::Point_3, EK::Point_3>::value, "and answers in its own points");

Point_3 to_double(const EK::Point_3& p) { return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

// The same mesh with exact points; vertex and face indices are kept.
Exact_mesh exact_copy(const Mesh& m)
{
  Exact_mesh em;
  for(vertex_descriptor v : vertices(m)) em.add_vertex(EK::Point_3(m.point(v).x(), m.point(v).y(), m.point(v).z()));
  for(face_descriptor f : faces(m)) {
    std::vector<Exact_mesh::Vertex_index> corners;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m)) corners.push_back(Exact_mesh::Vertex_index(std::size_t(v)));
    em.add_face(corners);
  }
  return em;
}

// The exact points are doubles, so the propagation sees the double mesh:
// every answer is the double mesh's, bit for bit, as exact points.
TEST(Exact_kernel, a_mesh_with_exact_points_answers_as_the_double_mesh_in_its_own_points)
{
  std::shared_ptr<const Mesh> m = elephant();
  ASSERT_TRUE(m);
  const Exact_mesh em = exact_copy(*m);
  const Location l(face_descriptor(100), {{0.2, 0.3, 0.5}});
  const Exact_geodesic::Face_location el(Exact_mesh::Face_index(100), l.second);

  Geodesic g(*m);
  g.add_source(vertex_descriptor(0));
  g.add_source(l);
  g.propagate();
  Exact_geodesic eg(em);
  eg.add_source(Exact_mesh::Vertex_index(0));
  eg.add_source(el);
  eg.propagate();

  for(vertex_descriptor v : vertices(*m)) EXPECT_EQ(eg.distance(Exact_mesh::Vertex_index(std::size_t(v))), g.distance(v));
  std::vector<double> free_function(num_vertices(em));
  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(
    em, CGAL::make_property_map(free_function), Exact_mesh::Vertex_index(0));
  EXPECT_EQ(free_function, vtp_distances(*m, vertex_descriptor(0)));

  for(const Location& q : random_locations(*m, 10, 41)) {
    const Exact_geodesic::Face_location eq(Exact_mesh::Face_index(std::size_t(q.first)), q.second);
    EXPECT_EQ(eg.distance(eq), g.distance(q));
    EXPECT_EQ(to_double(eg.point(eq)), g.point(q));
    std::vector<EK::Point_3> exact_path;   // the mesh's own point type, as with SMSP
    std::vector<Point_3> path;
    eg.shortest_path_points_to_source_points(eq, std::back_inserter(exact_path));
    g.shortest_path_points_to_source_points(q, std::back_inserter(path));
    ASSERT_EQ(exact_path.size(), path.size());
    for(std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(to_double(exact_path[i]), path[i]);
  }
  std::vector<std::vector<EK::Point_3> > exact_lines;
  std::vector<std::vector<Point_3> > lines;
  eg.isolines(0.1, std::back_inserter(exact_lines));
  g.isolines(0.1, std::back_inserter(lines));
  ASSERT_EQ(exact_lines.size(), lines.size());
  ASSERT_FALSE(lines.empty());
  for(std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_EQ(exact_lines[i].size(), lines[i].size());
    for(std::size_t k = 0; k < lines[i].size(); ++k) EXPECT_EQ(to_double(exact_lines[i][k]), lines[i][k]);
  }
  // locate() takes and answers in exact points too.
  const EK::Point_3 p = eg.point(el);
  const Exact_geodesic::Face_location located = eg.locate(p);
  EXPECT_LE(euclid(to_double(eg.point(located)), to_double(p)), 1e-15 * bbox_diagonal(*m));
}

// --------------------------------------------------------------------------
// Seam_mesh: the mesh cut open along a path of edges

typedef Mesh::Property_map<Mesh::Edge_index, bool> Seam_edge_map;
typedef Mesh::Property_map<vertex_descriptor, bool> Seam_vertex_map;
typedef CGAL::Seam_mesh<Mesh, Seam_edge_map, Seam_vertex_map> Seam_mesh;

// A path of edges from `from` to `to` (fewest edges, breadth first).
std::vector<vertex_descriptor> edge_path(const Mesh& m, vertex_descriptor from, vertex_descriptor to)
{
  std::map<vertex_descriptor, vertex_descriptor> parent{{from, from}};
  std::queue<vertex_descriptor> q;
  q.push(from);
  while(!q.empty() && !parent.count(to)) {
    const vertex_descriptor v = q.front();
    q.pop();
    for(vertex_descriptor w : CGAL::vertices_around_target(v, m))
      if(parent.emplace(w, v).second) q.push(w);
  }
  std::vector<vertex_descriptor> path{to};
  while(path.back() != from) path.push_back(parent.at(path.back()));
  return path;
}

// The distance at each corner of each face: the comparison of two meshes with
// the same faces in the same order, whose corners are matched by their points.
template <class Graph, class Distance>
std::vector<std::map<std::array<double, 3>, double> > corner_distances(const Graph& g, Distance distance)
{
  std::vector<std::map<std::array<double, 3>, double> > r;
  for(auto f : faces(g)) {
    r.emplace_back();
    for(auto h : CGAL::halfedges_around_face(halfedge(f, g), g)) {
      const Point_3 p = get(get(CGAL::vertex_point, g), target(h, g));
      r.back()[{{p.x(), p.y(), p.z()}}] = distance(target(h, g));
    }
  }
  return r;
}

TEST(Graph_models, seam_mesh_distances_are_those_of_the_mesh_cut_open_along_the_seam)
{
  std::shared_ptr<const Mesh> e = elephant();
  ASSERT_TRUE(e);
  ASSERT_TRUE(CGAL::is_closed(*e));
  Mesh mesh = *e;
  const std::vector<vertex_descriptor> seam = edge_path(mesh, vertex_descriptor(0), vertex_descriptor(1500));
  ASSERT_GE(seam.size(), 10u);
  Seam_edge_map seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertex_map seam_vertices = mesh.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  Seam_mesh sm(mesh, seam_edges, seam_vertices);
  for(std::size_t i = 1; i < seam.size(); ++i) ASSERT_TRUE(sm.add_seam(seam[i - 1], seam[i]));
  ASSERT_EQ(num_vertices(sm), num_vertices(mesh) + seam.size() - 2) << "each inner seam vertex is split in two";

  // The cut by hand: each inner seam vertex gets a copy in the faces on the
  // left of the seam, from the face of the incoming seam edge round to the
  // face of the outgoing one.
  std::vector<Point_3> points;
  for(vertex_descriptor v : vertices(mesh)) points.push_back(mesh.point(v));
  std::map<std::pair<face_descriptor, vertex_descriptor>, std::size_t> copy;
  for(std::size_t i = 1; i + 1 < seam.size(); ++i) {
    const halfedge_descriptor in = halfedge(seam[i - 1], seam[i], mesh).first, out = halfedge(seam[i], seam[i + 1], mesh).first;
    points.push_back(mesh.point(seam[i]));
    for(halfedge_descriptor h = in;; h = opposite(next(h, mesh), mesh)) {
      copy[{face(h, mesh), seam[i]}] = points.size() - 1;
      if(next(h, mesh) == out) break;
    }
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  for(face_descriptor f : faces(mesh)) {
    triangles.emplace_back();
    int k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      const auto c = copy.find({f, v});
      triangles.back()[k++] = c == copy.end() ? std::size_t(v) : c->second;
    }
  }
  ASSERT_TRUE(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles));
  Mesh cut;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cut);
  ASSERT_EQ(num_vertices(cut), num_vertices(sm));

  // A vertex next to the middle of the seam, off it, and a point of a face there.
  const vertex_descriptor middle = seam[seam.size() / 2];
  vertex_descriptor near_seam = Mesh::null_vertex();
  for(vertex_descriptor w : CGAL::vertices_around_target(middle, mesh))
    if(!get(seam_vertices, w)) near_seam = w;
  ASSERT_NE(near_seam, Mesh::null_vertex());
  const face_descriptor f = face(halfedge(near_seam, mesh), mesh);

  CGAL::Surface_mesh_vtp_geodesic<Seam_mesh> gs(sm);
  Seam_mesh::vertex_descriptor source_in_sm;
  for(Seam_mesh::vertex_descriptor v : vertices(sm))
    if(target(v.hd.tmhd, mesh) == near_seam) source_in_sm = v;
  gs.add_source(source_in_sm);
  const Barycentric b{{0.2, 0.5, 0.3}};
  gs.add_source(f, b);
  gs.propagate();

  Geodesic gc(cut);
  gc.add_source(vertex_descriptor(std::size_t(near_seam)));   // not on the seam: the same index
  // The same face point in the cut mesh: its corners matched by their points.
  const Point_3 fp = gs.point(f, b);
  gc.add_source(gc.locate(fp));
  EXPECT_LE(euclid(gc.point(gc.sources()[1].location), fp), 1e-15 * bbox_diagonal(mesh));
  gc.propagate();

  Geodesic uncut(mesh);
  uncut.add_source(near_seam);
  uncut.add_source(f, b);
  uncut.propagate();

  const double tolerance = 1e-12 * bbox_diagonal(mesh);
  const auto on_seam = corner_distances(sm, [&](Seam_mesh::vertex_descriptor v) { return gs.distance(v); });
  const auto on_cut = corner_distances(cut, [&](vertex_descriptor v) { return gc.distance(v); });
  const auto on_uncut = corner_distances(mesh, [&](vertex_descriptor v) { return uncut.distance(v); });
  ASSERT_EQ(on_seam.size(), on_cut.size());
  std::size_t longer = 0;
  for(std::size_t i = 0; i < on_seam.size(); ++i) {
    ASSERT_EQ(on_seam[i].size(), 3u);
    for(const auto& corner : on_seam[i]) {
      ASSERT_EQ(on_cut[i].count(corner.first), 1u) << "face " << i;
      EXPECT_NEAR(corner.second, on_cut[i].at(corner.first), tolerance) << "face " << i;
      EXPECT_GE(corner.second, on_uncut[i].at(corner.first) - tolerance) << "face " << i;
      longer += corner.second > on_uncut[i].at(corner.first) + 1e-6;
    }
  }
  EXPECT_GT(longer, 100u) << "the seam must stop paths that cross it on the uncut mesh";

  // A path on the seam mesh is as long as its distance.
  std::vector<Point_3> path;
  const Seam_mesh::vertex_descriptor far_vertex = *std::next(vertices(sm).begin(), 2000);
  gs.shortest_path_points_to_source_points(far_vertex, std::back_inserter(path));
  EXPECT_NEAR(length(path), gs.distance(far_vertex), 1e-12 * gs.distance(far_vertex));
}

// --------------------------------------------------------------------------
// Face_filtered_graph: a patch, against the patch copied out

TEST(Graph_models, face_filtered_graph_distances_are_those_of_the_patch_copied_out)
{
  std::shared_ptr<const Mesh> m = elephant();
  ASSERT_TRUE(m);
  // The patch: the faces within a geodesic radius of vertex 0.
  const std::vector<double> from_center = vtp_distances(*m, vertex_descriptor(0));
  const double radius = 0.25 * *std::max_element(from_center.begin(), from_center.end());
  std::vector<face_descriptor> patch_faces;
  for(face_descriptor f : faces(*m)) {
    bool inside = true;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, *m), *m)) inside = inside && from_center[std::size_t(v)] < radius;
    if(inside) patch_faces.push_back(f);
  }
  typedef CGAL::Face_filtered_graph<Mesh> Filtered;
  const Filtered ffg(*m, patch_faces);
  ASSERT_TRUE(ffg.is_selection_valid());
  ASSERT_GT(patch_faces.size(), 200u);
  ASSERT_LT(patch_faces.size(), num_faces(*m) / 2);

  Mesh patch;
  std::map<vertex_descriptor, vertex_descriptor> to_patch;
  CGAL::copy_face_graph(ffg, patch, CGAL::parameters::vertex_to_vertex_output_iterator(std::inserter(to_patch, to_patch.end())));
  ASSERT_EQ(num_vertices(patch), num_vertices(ffg));

  // The source: a vertex of the patch near its border, so that shortest
  // paths on the whole mesh leave the patch; and a point of a face.
  vertex_descriptor source = Mesh::null_vertex();
  for(vertex_descriptor v : vertices(ffg))
    if(source == Mesh::null_vertex() || from_center[std::size_t(v)] > from_center[std::size_t(source)]) source = v;
  const face_descriptor f = patch_faces[patch_faces.size() / 2];
  const Barycentric b{{0.6, 0.1, 0.3}};

  CGAL::Surface_mesh_vtp_geodesic<Filtered> gf(ffg);
  gf.add_source(source);
  gf.add_source(f, b);
  gf.propagate();
  Geodesic gp(patch);
  gp.add_source(to_patch.at(source));
  gp.add_source(gp.locate(gf.point(f, b)));
  gp.propagate();
  Geodesic whole(*m);
  whole.add_source(source);
  whole.add_source(f, b);
  whole.propagate();

  const double tolerance = 1e-12 * bbox_diagonal(*m);
  std::size_t longer = 0;
  for(vertex_descriptor v : vertices(ffg)) {
    EXPECT_NEAR(gf.distance(v), gp.distance(to_patch.at(v)), tolerance) << "vertex " << v;
    EXPECT_GE(gf.distance(v), whole.distance(v) - tolerance) << "vertex " << v;
    longer += gf.distance(v) > whole.distance(v) + 1e-6;
  }
  EXPECT_GT(longer, 10u) << "paths must be kept inside the patch";
  const vertex_descriptor outside(static_cast<Mesh::size_type>(
    std::max_element(from_center.begin(), from_center.end()) - from_center.begin()));
  EXPECT_THROW(gf.distance(outside), std::invalid_argument) << "a vertex outside the patch is not a vertex of the graph";
}

// --------------------------------------------------------------------------
// A vertex point map of the caller's

TEST(Graph_models, a_vertex_point_map_of_scaled_points_scales_every_answer)
{
  std::shared_ptr<const Mesh> e = elephant();
  ASSERT_TRUE(e);
  Mesh mesh = *e;
  typedef Mesh::Property_map<vertex_descriptor, Point_3> Point_map;
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, CGAL::Default, Point_map> Scaled_geodesic;
  const Location l(face_descriptor(100), {{0.2, 0.3, 0.5}});
  Geodesic g(mesh);
  g.add_source(vertex_descriptor(0));
  g.add_source(l);
  g.propagate();

  for(const double factor : {4., 3.}) {   // a power of two scales exactly
    Point_map scaled = mesh.add_property_map<vertex_descriptor, Point_3>("v:scaled").first;
    for(vertex_descriptor v : vertices(mesh)) put(scaled, v, CGAL::ORIGIN + factor * (mesh.point(v) - CGAL::ORIGIN));
    Scaled_geodesic s(mesh, CGAL::parameters::vertex_point_map(scaled));
    s.add_source(vertex_descriptor(0));
    s.add_source(l);
    s.propagate();
    const double tolerance = factor == 4 ? 0 : 1e-12 * factor * bbox_diagonal(mesh);
    for(vertex_descriptor v : vertices(mesh)) ASSERT_NEAR(s.distance(v), factor * g.distance(v), tolerance) << v;
    for(const Location& q : random_locations(mesh, 10, 51)) {
      EXPECT_NEAR(s.distance(q), factor * g.distance(q), tolerance);
      EXPECT_LE(euclid(s.point(q), CGAL::ORIGIN + factor * (g.point(q) - CGAL::ORIGIN)), 1e-15 * factor * bbox_diagonal(mesh));
      std::vector<Point_3> path;
      s.shortest_path_points_to_source_points(q, std::back_inserter(path));
      EXPECT_NEAR(length(path), s.distance(q), 1e-12 * s.distance(q));
    }
    mesh.remove_property_map(scaled);
  }
}

} // namespace
