// The Surface_mesh_shortest_path oracle of the tests, in a translation unit
// of its own because SMSP is slow to compile.

#include "vtp_test_meshes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh_shortest_path.h>

namespace vtp_test {

std::vector<double> smsp_distances(const Mesh& m, vertex_descriptor source)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits> Shortest_path;
  Shortest_path sp(m);
  sp.add_source_point(source);
  sp.build_sequence_tree();
  std::vector<double> d;
  d.reserve(num_vertices(m));
  for(vertex_descriptor v : vertices(m)) {
    if(is_isolated_vertex(v, m)) { d.push_back(v == source ? 0. : inf); continue; }
    const double x = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
    d.push_back(x < 0 ? inf : x);
  }
  return d;
}

std::vector<double> smsp_exact_kernel_distances(const Mesh& m, vertex_descriptor source)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
  // Same vertex indices as m (copy_face_graph does not keep them).
  Exact_mesh em;
  for(vertex_descriptor v : vertices(m))
    em.add_vertex(EK::Point_3(m.point(v).x(), m.point(v).y(), m.point(v).z()));
  for(Mesh::Face_index f : faces(m)) {
    std::vector<Exact_mesh::Vertex_index> corners;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m))
      corners.push_back(Exact_mesh::Vertex_index(std::size_t(v)));
    em.add_face(corners);
  }
  typedef CGAL::Surface_mesh_shortest_path_traits<EK, Exact_mesh> Traits;
  CGAL::Surface_mesh_shortest_path<Traits> sp(em);
  sp.add_source_point(Exact_mesh::Vertex_index(std::size_t(source)));
  sp.build_sequence_tree();
  std::vector<double> d;
  d.reserve(num_vertices(em));
  for(Exact_mesh::Vertex_index v : vertices(em)) {
    if(is_isolated_vertex(v, em)) { d.push_back(std::size_t(v) == std::size_t(source) ? 0. : inf); continue; }
    const double x = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
    d.push_back(x < 0 ? inf : x);
  }
  return d;
}

Smsp_answers smsp_answers(const Mesh& m, const std::vector<vertex_descriptor>& vertex_sources,
                          const std::vector<Location>& point_sources, const std::vector<Location>& queries)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits> Shortest_path;
  Shortest_path sp(m);
  for(vertex_descriptor v : vertex_sources) sp.add_source_point(v);
  for(const Location& l : point_sources) sp.add_source_point(l.first, l.second);
  sp.build_sequence_tree();
  Smsp_answers a;
  for(vertex_descriptor v : vertices(m)) {
    const double x = is_isolated_vertex(v, m) ? -1 : CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
    a.vertex_distance.push_back(x < 0 ? inf : x);
  }
  for(const Location& l : queries) {
    const double x = CGAL::to_double(sp.shortest_distance_to_source_points(l.first, l.second).first);
    a.query_distance.push_back(x < 0 ? inf : x);
  }
  return a;
}

Smsp_paths smsp_paths_to_every_vertex(const Mesh& m, const Location& source)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  CGAL::Surface_mesh_shortest_path<Traits> sp(m);
  sp.add_source_point(source.first, source.second);
  Smsp_paths r;
  for(vertex_descriptor v : vertices(m)) {
    const double d = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
    r.distance.push_back(d < 0 ? inf : d);
    r.path.emplace_back();
    sp.shortest_path_points_to_source_points(v, std::back_inserter(r.path.back()));
  }
  return r;
}

namespace {

struct Event_recorder
{
  std::vector<Path_event> events;
  void operator()(Mesh::Halfedge_index h, double t) { events.push_back({Path_event::edge, std::size_t(h), {{t, 0, 0}}}); }
  void operator()(vertex_descriptor v) { events.push_back({Path_event::vertex, std::size_t(v), {{0, 0, 0}}}); }
  void operator()(Mesh::Face_index f, const std::array<double, 3>& b) { events.push_back({Path_event::face, std::size_t(f), b}); }
};

} // namespace

std::vector<Path_event> smsp_sequence(const Mesh& m, const Location& source, const Location& query)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  CGAL::Surface_mesh_shortest_path<Traits> sp(m);
  sp.add_source_point(source.first, source.second);
  Event_recorder r;
  sp.shortest_path_sequence_to_source_points(query.first, query.second, r);
  return r.events;
}

std::vector<Location> smsp_locate(const Mesh& m, const std::vector<Point_3>& points, const std::vector<K::Ray_3>& rays)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits> Shortest_path;
  typedef CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > AABB_traits;
  Shortest_path sp(m);
  CGAL::AABB_tree<AABB_traits> tree;
  sp.build_aabb_tree(tree);
  std::vector<Location> r;
  for(const Point_3& p : points) r.push_back(sp.locate(p, tree));
  for(const K::Ray_3& ray : rays) r.push_back(sp.locate(ray, tree));
  return r;
}

} // namespace vtp_test
