// Reading a triangle mesh for the command-line programs: the file's vertices
// become the mesh's vertices in file order, never welded by coordinates
// (duplicate points are distinct vertices), isolated vertices included.

#ifndef SMVG_EXAMPLE_READ_TRIANGLE_MESH_H
#define SMVG_EXAMPLE_READ_TRIANGLE_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <string>
#include <vector>

namespace Smvg_example {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

// Face i of `mesh` is the i-th face of the file, and `polygons` (if given)
// receives the file's faces: their vertex order is the file's.
inline bool read_triangle_mesh(const std::string& path, Mesh& mesh, std::string& error,
                               std::vector<std::vector<std::size_t> >* file_faces = nullptr)
{
  if(!std::ifstream(path)) { error = "cannot open " + path; return false; }
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons) || points.empty()) {
    error = "cannot read a mesh from " + path + " (OFF, OBJ, PLY or STL expected)";
    return false;
  }
  for(const std::vector<std::size_t>& p : polygons) {
    if(p.size() != 3) { error = path + " is not a triangle mesh (a face has " + std::to_string(p.size()) + " vertices)"; return false; }
    for(std::size_t i : p)
      if(i >= points.size()) { error = path + " has a face with a vertex index out of range"; return false; }
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) {
    error = path + " is not a manifold, consistently oriented triangle mesh";
    return false;
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(file_faces) file_faces->swap(polygons);
  return true;
}

} // namespace Smvg_example

#endif // SMVG_EXAMPLE_READ_TRIANGLE_MESH_H
