// Exact geodesic distances from one source vertex to every vertex of a
// triangle mesh, with the counters of the propagation.
//
//   vtp_single_source [MESH]
//
// With no argument it runs on CGAL's elephant.off, shipped in data/ beside
// this file, or on an embedded cube if no copy is found (default_mesh.h).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include "default_mesh.h"

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3>                 Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor        vertex_descriptor;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh>               Vtp_geodesic;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : Smvg_example::find_default_mesh();

  Mesh mesh;
  if(filename.empty()) {
    Smvg_example::make_embedded_mesh(mesh);
    std::cout << "Mesh: the embedded unit cube (no data/elephant.off found)\n";
  } else if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "Invalid input: " << filename << " is not a readable triangle mesh." << std::endl;
    return EXIT_FAILURE;
  } else {
    std::cout << "Mesh: " << filename << "\n";
  }

  // The distance map: one double per vertex.
  Mesh::Property_map<vertex_descriptor, double> distance =
    mesh.add_property_map<vertex_descriptor, double>("v:distance", 0).first;

  Vtp_geodesic vtp(mesh);                 // lays out the faces once
  const vertex_descriptor source = *(vertices(mesh).first);
  vtp.add_source(source);
  vtp.propagate();                        // exact distances to every vertex
  vtp.fill_vertex_distances(distance);    // +infinity where unreachable

  std::cout << "Distances from vertex " << source << ":\n";
  int printed = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    if(printed++ == 10) break;
    std::cout << "  " << v << "  " << get(distance, v) << "\n";
  }

  const Vtp_geodesic::Statistics& s = vtp.statistics();
  std::cout << "Statistics:\n"
            << "  windows propagated        " << s.windows_propagated << "\n"
            << "  of which secondary        " << s.secondary_propagations << "\n"
            << "  windows from sources      " << s.windows_from_pseudo_sources << "\n"
            << "  pruned by Rule 1          " << s.pruned_rule_1 << "\n"
            << "  pruned by Rule 2          " << s.pruned_rule_2 << "\n"
            << "  pruned by Rule 3          " << s.pruned_rule_3 << "\n"
            << "  pruned by vertex checks   " << s.pruned_vertex_check << "\n"
            << "  dropped (too thin)        " << s.dropped_degenerate << "\n"
            << "  peak live windows         " << s.peak_live_windows << "\n"
            << "  vertices popped           " << s.vertices_popped << "\n"
            << "  pseudo-source emissions   " << s.pseudo_source_emissions << "\n"
            << "  preprocessing time (s)    " << s.preprocessing_time_s << "\n"
            << "  propagation time (s)      " << s.propagation_time_s << std::endl;
  return EXIT_SUCCESS;
}
