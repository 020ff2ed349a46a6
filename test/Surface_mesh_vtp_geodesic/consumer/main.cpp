// Exact geodesic distances on the unit cube, checked against the unfolding:
// from a corner, an adjacent corner is at 1, the opposite corner of a side at
// sqrt(2) and the opposite corner of the cube at sqrt(5) (a shortest path
// crosses the middle of an edge: unfold two sides into a 1 x 2 rectangle).
// Exits with 1 if a distance is off by more than 1e-14.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <cmath>
#include <cstdio>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;

int main()
{
  Mesh mesh;
  Vertex v[8];
  for(int i = 0; i < 8; ++i) v[i] = mesh.add_vertex(K::Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // Two triangles per side, outward oriented (corner i is at (i&1, i>>1&1, i>>2&1)).
  const int quads[6][4] = { {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5} };
  for(const auto& q : quads) {
    mesh.add_face(v[q[0]], v[q[1]], v[q[2]]);
    mesh.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }

  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(mesh);
  geodesic.add_source(v[0]);
  geodesic.propagate();

  // The free function, into a property map.
  auto distance = mesh.add_property_map<Vertex, double>("v:distance", 0).first;
  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(mesh, distance, v[0]);

  struct Check { int vertex; double expected; };
  const Check checks[] = { {0, 0}, {1, 1}, {3, std::sqrt(2.)}, {7, std::sqrt(5.)} };
  int failures = 0;
  for(const Check& c : checks) {
    const double a = geodesic.distance(v[c.vertex]), b = get(distance, v[c.vertex]);
    const bool ok = std::abs(a - c.expected) <= 1e-14 && std::abs(b - c.expected) <= 1e-14;
    std::printf("d(corner 0, corner %d) = %.17g and %.17g, expected %.17g: %s\n",
                c.vertex, a, b, c.expected, ok ? "ok" : "WRONG");
    failures += ok ? 0 : 1;
  }
  if(mesh.number_of_faces() != 12 || failures) return 1;
  std::printf("consumer: all distances as expected\n");
  return 0;
}
