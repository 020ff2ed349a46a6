// Sources and queries anywhere on the surface: a source inside a face and one
// on a vertex, the distance at a point of a face, the shortest path from it
// (as points and as surface events), and isolines written as polylines.
//
//   vtp_surface_queries [MESH]
//
// With no argument it runs on CGAL's elephant.off, shipped in data/ beside
// this file, or on an embedded cube if no copy is found (default_mesh.h).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include "default_mesh.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Geodesic::Face_location Face_location;

// Prints the events of a shortest path, from the query to the source.
struct Print_events
{
  void operator()(Mesh::Halfedge_index h, double t) { std::cout << "  crosses edge " << h << " at t = " << t << "\n"; }
  void operator()(Mesh::Vertex_index v) { std::cout << "  passes through vertex " << v << "\n"; }
  void operator()(Mesh::Face_index f, const Geodesic::Barycentric_coordinates& b)
  {
    std::cout << "  ends at the source in face " << f << " (" << b[0] << ", " << b[1] << ", " << b[2] << ")\n";
  }
};

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : Smvg_example::find_default_mesh();
  Mesh mesh;
  if(filename.empty()) {
    Smvg_example::make_embedded_mesh(mesh);
    std::cout << "mesh: the embedded unit cube (no data/elephant.off found)\n";
  } else if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << filename << "\n";
    return 1;
  } else {
    std::cout << "mesh: " << filename << "\n";
  }

  Geodesic geodesic(mesh);
  geodesic.add_source(Face_location(*faces(mesh).begin(), {{0.2, 0.3, 0.5}}));   // inside a face
  geodesic.add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(num_vertices(mesh) / 2)));
  geodesic.propagate();

  const Face_location query(Mesh::Face_index(static_cast<Mesh::size_type>(num_faces(mesh) / 3)), {{0.6, 0.3, 0.1}});
  std::cout << "distance at " << geodesic.point(query) << ": " << geodesic.distance(query)
            << " (from source " << geodesic.nearest_source(query) << ")\n";

  std::vector<K::Point_3> path;
  geodesic.shortest_path_points_to_source_points(query, std::back_inserter(path));
  std::cout << "shortest path of " << path.size() << " points:\n";
  Print_events events;
  geodesic.shortest_path_sequence_to_source_points(query, events);

  // Isolines at a quarter, half and three quarters of the distance there.
  const double d = geodesic.distance(query);
  const std::vector<double> levels = { d / 4, d / 2, 3 * d / 4 };
  std::vector<std::pair<double, std::vector<K::Point_3> > > isolines;
  geodesic.isolines(levels, std::back_inserter(isolines));
  std::ofstream out("isolines.polylines.txt");
  out.precision(17);
  for(const auto& line : isolines) {
    out << line.second.size();
    for(const K::Point_3& p : line.second) out << " " << p;
    out << "\n";
  }
  std::cout << isolines.size() << " isoline polylines written to isolines.polylines.txt\n";
  return 0;
}
