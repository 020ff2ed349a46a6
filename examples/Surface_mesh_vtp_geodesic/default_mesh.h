// The input of the examples when no mesh is given on the command line.
//
// Each example needs no compile definition and no environment: it takes the
// first of
//  1. data/elephant.off next to this header (CGAL's elephant, shipped in
//     examples/Surface_mesh_vtp_geodesic/data/), found through __FILE__: the
//     compiler sees the path it was given, absolute under CMake, so a build of
//     the repository finds it from any working directory;
//  2. data/elephant.off in the working directory (CGAL's convention: an example
//     run from its own directory);
//  3. meshes/elephant.off of CGAL's data set, if the environment variable
//     CGAL_DATA_DIR names it (CGAL::data_file_path; Debian: libcgal-demo);
//  4. a unit cube embedded below, so that a lone copy of an example (its .cpp
//     and this header) still runs and shows what it does.
// scripts/ci/check-install.sh builds the examples that way, outside the
// repository, and checks that they fall back to the cube.

#ifndef SMVG_EXAMPLE_DEFAULT_MESH_H
#define SMVG_EXAMPLE_DEFAULT_MESH_H

#include <CGAL/config.h>   // CGAL::data_file_path
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace Smvg_example {

// The path of the default mesh (1 to 3 above), or "" if none is readable.
inline std::string find_default_mesh()
{
  const std::string here(__FILE__);
  const std::string::size_type slash = here.find_last_of("/\\");
  std::vector<std::string> candidates;
  if(slash != std::string::npos) candidates.push_back(here.substr(0, slash + 1) + "data/elephant.off");
  candidates.push_back("data/elephant.off");
  if(std::getenv("CGAL_DATA_DIR") != nullptr)   // otherwise data_file_path warns
    candidates.push_back(CGAL::data_file_path("meshes/elephant.off"));
  for(const std::string& path : candidates)
    if(std::ifstream(path)) return path;
  return std::string();
}

// The unit cube [0,1]^3, two triangles per side, outward oriented: the
// geodesic distance between opposite corners is sqrt(5) (unfold two sides).
template <class Mesh>
void make_embedded_mesh(Mesh& mesh)
{
  typedef typename Mesh::Point Point;
  const std::vector<Point> points = { Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                                      Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), Point(0, 1, 1) };
  const std::vector<std::array<std::size_t, 3> > triangles = {
    {{0, 2, 1}}, {{0, 3, 2}},   // z = 0
    {{4, 5, 6}}, {{4, 6, 7}},   // z = 1
    {{0, 1, 5}}, {{0, 5, 4}},   // y = 0
    {{3, 7, 6}}, {{3, 6, 2}},   // y = 1
    {{0, 4, 7}}, {{0, 7, 3}},   // x = 0
    {{1, 2, 6}}, {{1, 6, 5}} }; // x = 1
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

} // namespace Smvg_example

#endif // SMVG_EXAMPLE_DEFAULT_MESH_H
