// CGAL's Surface_mesh_shortest_path example shortest_paths.cpp, moved to this
// package. The lines that differ are marked "SMSP:", with what they were; the
// lines marked "added:" write the distances too, at full precision. A source
// inside a random face; for every vertex, its distance and the points of its
// shortest path, to vtp_migrating_from_smsp.distances.txt (one per line, "inf"
// where unreachable) and vtp_migrating_from_smsp.polylines.txt (CGAL's
// polylines format: the number of points, then their coordinates).
//
//   vtp_migrating_from_smsp [MESH [SEED]]
//
// With no argument it runs on CGAL's elephant.off, shipped in data/ beside
// this file, or on an embedded cube if no copy is found (default_mesh.h).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_mesh_vtp_geodesic.h>   // SMSP: <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/Random.h>

#include "default_mesh.h"                     // added: the default mesh without CGAL_DATA_DIR

#include <boost/lexical_cast.hpp>

#include <cstdlib>
#include <iostream>
#include <fstream>
#include <iterator>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Triangle_mesh;
// SMSP: typedef CGAL::Surface_mesh_shortest_path_traits<Kernel, Triangle_mesh> Traits;
//       typedef CGAL::Surface_mesh_shortest_path<Traits> Surface_mesh_shortest_path;
typedef CGAL::Surface_mesh_vtp_geodesic<Triangle_mesh> Surface_mesh_shortest_path;
typedef Surface_mesh_shortest_path::Barycentric_coordinates Barycentric_coordinates;   // SMSP: Traits::
typedef Surface_mesh_shortest_path::Point_3 Point_3;                                   // SMSP: Traits::
typedef boost::graph_traits<Triangle_mesh> Graph_traits;
typedef Graph_traits::vertex_iterator vertex_iterator;
typedef Graph_traits::face_iterator face_iterator;

int main(int argc, char** argv)
{
  // SMSP: CGAL::data_file_path("meshes/elephant.off")
  const std::string filename = (argc>1) ? argv[1] : Smvg_example::find_default_mesh();

  Triangle_mesh tmesh;
  if(filename.empty())   // added: the fallback of default_mesh.h
  {
    Smvg_example::make_embedded_mesh(tmesh);
    std::cout << "Mesh: the embedded unit cube (no data/elephant.off found)" << std::endl;
  }
  else if(!CGAL::IO::read_polygon_mesh(filename, tmesh) ||
          !CGAL::is_triangle_mesh(tmesh))
  {
    std::cerr << "Invalid input file." << std::endl;
    return EXIT_FAILURE;
  }

  // added: what the package cannot answer it throws (documented), and a
  // program says so rather than abort
  try {
  // pick up a random face
  const unsigned int randSeed = argc > 2 ? boost::lexical_cast<unsigned int>(argv[2]) : 7915421;
  CGAL::Random rand(randSeed);
  const int target_face_index = rand.get_int(0, static_cast<int>(num_faces(tmesh)));
  face_iterator face_it = faces(tmesh).first;
  std::advance(face_it,target_face_index);
  // ... and define a barycentric coordinates inside the face
  Barycentric_coordinates face_location = {{0.25, 0.5, 0.25}};

  // construct a shortest path query object and add a source point
  Surface_mesh_shortest_path shortest_paths(tmesh);
  shortest_paths.add_source_point(*face_it, face_location);
  // added: the queries are const (thread-safe), so they do not build anything
  shortest_paths.build_sequence_tree();

  // For all vertices in the tmesh, compute the points of
  // the shortest path to the source point and write them
  // into a file readable using the CGAL Polyhedron demo
  std::ofstream output("vtp_migrating_from_smsp.polylines.txt");
  std::ofstream distances("vtp_migrating_from_smsp.distances.txt");   // added
  output.precision(17);                                                // added
  distances.precision(17);                                             // added
  vertex_iterator vit, vit_end;
  for ( boost::tie(vit, vit_end) = vertices(tmesh);
        vit != vit_end; ++vit)
  {
    // added: +infinity where no source is reachable (SMSP: -1)
    distances << shortest_paths.shortest_distance_to_source_points(*vit).first << "\n";

    std::vector<Point_3> points;
    shortest_paths.shortest_path_points_to_source_points(*vit, std::back_inserter(points));

    // print the points
    output << points.size() << " ";
    for (std::size_t i = 0; i < points.size(); ++i)
      output << " " << points[i];
    output << std::endl;
  }
  } catch(const std::exception& e) {   // added
    std::cerr << filename << ": " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return 0;
}
