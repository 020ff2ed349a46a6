// The Surface_mesh_shortest_path oracle of the tests, in a translation unit
// of its own because SMSP is slow to compile.

#include "vtp_test_meshes.h"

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

} // namespace vtp_test
