// Reading a triangle mesh for the command-line programs: the file's vertices
// become the mesh's vertices in file order, never welded by coordinates
// (duplicate points are distinct vertices), isolated vertices included, and
// face i of the mesh is the i-th face of the file.  Faces are oriented and
// non-manifold vertices split by triangle_soup_to_surface_mesh(): the
// copies come after the file's vertices, and `conversion.soup_vertex` glues
// them back (the `vertex_index_map` of Surface_mesh_vtp_geodesic).

#ifndef SMVG_EXAMPLE_READ_TRIANGLE_MESH_H
#define SMVG_EXAMPLE_READ_TRIANGLE_MESH_H

#include "read_triangle_soup.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

#include <algorithm>
#include <array>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Smvg_example {

typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

struct Triangle_mesh_file
{
  Mesh mesh;
  std::size_t file_vertices = 0;
  CGAL::Surface_mesh_vtp_geodesics_3::Triangle_soup_conversion conversion;

  // Face f as the file gives it, its file vertices in the file's order (the
  // mesh face's halfedge ends at the file's first corner, and the face runs
  // the other way if it was reversed; see triangle_soup_to_surface_mesh()).
  std::array<std::size_t, 3> file_face(Mesh::Face_index f) const
  {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const bool reversed = std::binary_search(conversion.flipped_faces.begin(), conversion.flipped_faces.end(), std::size_t(f));
    const Mesh::Halfedge_index second = reversed ? mesh.prev(h) : mesh.next(h);
    const Mesh::Halfedge_index third = reversed ? mesh.next(h) : mesh.prev(h);
    return {{ file_vertex(mesh.target(h)), file_vertex(mesh.target(second)), file_vertex(mesh.target(third)) }};
  }
  std::size_t file_vertex(Mesh::Vertex_index v) const { return conversion.soup_vertex[std::size_t(v)]; }
};

// Reads `bytes` in `format`; throws std::invalid_argument with a one-line message.
inline void read_triangle_mesh(std::string_view bytes, Mesh_format format, Triangle_mesh_file& file)
{
  Triangle_soup soup;
  read_triangle_soup(bytes, format, soup);
  file.conversion = CGAL::Surface_mesh_vtp_geodesics_3::triangle_soup_to_surface_mesh(soup.points, soup.triangles, file.mesh);
  file.file_vertices = soup.points.size();
}

// Reads the file at `path`, in the format of its extension; on failure,
// returns false with a one-line message in `error`.
inline bool read_triangle_mesh(const std::string& path, Triangle_mesh_file& file, std::string& error)
{
  Mesh_format format;
  if(!mesh_format_of(path, format)) {
    error = path + ": unknown mesh format (the file name must end in .off, .obj, .ply or .stl)";
    return false;
  }
  try {
    read_triangle_mesh(read_file_bytes(path), format, file);
    return true;
  } catch(const std::invalid_argument& e) {
    error = path + ": " + e.what();
  } catch(const std::bad_alloc&) {
    error = path + ": not enough memory to read it";
  }
  return false;
}

// For the programs that compare with other methods on the mesh itself:
// a mesh whose non-manifold vertices had to be split is refused (without
// the gluing, its geodesics would not pass through them).
inline bool read_triangle_mesh(const std::string& path, Mesh& mesh, std::string& error)
{
  Triangle_mesh_file file;
  if(!read_triangle_mesh(path, file, error)) return false;
  if(!file.conversion.split_vertices.empty()) {
    error = path + ": has " + std::to_string(file.conversion.split_vertices.size()) +
            " non-manifold vertices, which only vtp_geodesic_distances glues";
    return false;
  }
  mesh = std::move(file.mesh);
  return true;
}

} // namespace Smvg_example

#endif // SMVG_EXAMPLE_READ_TRIANGLE_MESH_H
