// libFuzzer target: arbitrary bytes through the tool's mesh reading, in each
// of its formats.  A refusal (by the reader or the library) must be a
// std::invalid_argument with a one-line message; a mesh that is read must be
// a valid Surface_mesh holding the file's faces, and a propagation from
// vertex 0 with recorded windows must give 0 there and a shortest path whose
// length is the distance; the search between vertex 0 and that vertex must
// give the same distance and a path as long.  A propagation may also report
// the precision the mesh needs, which double lacks (a std::runtime_error).

#include "read_triangle_mesh.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace {

typedef Smvg_example::Mesh Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Smvg_example::Kernel::Point_3 Point_3;

[[noreturn]] void failure(const char* what)
{
  std::fprintf(stderr, "fuzz_read_mesh: %s\n", what);
  std::abort();
}

void check_refusal(const std::invalid_argument& e)
{
  const std::string_view message(e.what());
  if(message.empty() || message.find('\n') != std::string_view::npos) failure("a refusal is not one line");
}

void check_mesh(const Smvg_example::Triangle_mesh_file& file, const Smvg_example::Triangle_soup& soup_read)
{
  const Mesh& mesh = file.mesh;
  if(!mesh.is_valid(false)) failure("the mesh is not valid");
  if(num_faces(mesh) != soup_read.triangles.size()) failure("faces were lost");
  if(file.conversion.soup_vertex.size() != num_vertices(mesh)) failure("soup_vertex does not number every vertex");
  // The mesh's faces, as a soup, are a polygon mesh, and its faces the file's up to orientation.
  std::vector<std::vector<std::size_t> > faces;
  std::size_t f = 0;
  for(Mesh::Face_index fd : CGAL::faces(mesh)) {
    faces.emplace_back();
    std::vector<std::size_t> soup;
    for(vertex_descriptor v : vertices_around_face(halfedge(fd, mesh), mesh)) {
      faces.back().push_back(std::size_t(v));
      soup.push_back(file.conversion.soup_vertex[std::size_t(v)]);
    }
    if(file.file_face(fd) != soup_read.triangles[f]) failure("a face's halfedge does not end at the file's first corner");
    std::vector<std::size_t> expected(soup_read.triangles[f].begin(), soup_read.triangles[f].end());
    std::sort(soup.begin(), soup.end());
    std::sort(expected.begin(), expected.end());
    if(soup != expected) failure("a face differs from the file's");
    ++f;
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces)) failure("the mesh's faces are no polygon mesh");
}

void propagate(const Smvg_example::Triangle_mesh_file& file)
{
  const Mesh& mesh = file.mesh;
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(
    mesh, CGAL::parameters::vertex_index_map(CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(file.conversion)));
  geodesic.add_source(vertex_descriptor(0));
  geodesic.propagate();
  if(geodesic.distance(vertex_descriptor(0)) != 0) failure("the source is not at distance 0");
  const vertex_descriptor last(static_cast<Mesh::size_type>(file.file_vertices - 1));
  const double d = geodesic.distance(last);
  std::vector<Point_3> path;
  geodesic.shortest_path_points_to_source_points(last, std::back_inserter(path));
  if(std::isinf(d)) {
    if(!path.empty()) failure("a path to an unreachable vertex");
    return;
  }
  if(path.empty()) failure("no path to a reachable vertex");
  double length = 0, extent = 0;
  for(std::size_t i = 1; i < path.size(); ++i) length += std::sqrt(CGAL::squared_distance(path[i - 1], path[i]));
  for(vertex_descriptor v : vertices(mesh)) extent = (std::max)(extent, std::sqrt(CGAL::squared_distance(mesh.point(v), path.back())));
  if(!(std::abs(length - d) <= 1e-9 * (d + extent))) {
    std::fprintf(stderr, "fuzz_read_mesh: path length %.17g, distance %.17g\n", length, d);
    failure("the path's length is not the distance");
  }
  // The search between the two points gives that distance, and a path as long from 0 to `last`.
  std::vector<Point_3> between;
  const auto r = geodesic.shortest_path_between(vertex_descriptor(0), last, std::back_inserter(between));
  double between_length = 0;
  for(std::size_t i = 1; i < between.size(); ++i) between_length += std::sqrt(CGAL::squared_distance(between[i - 1], between[i]));
  if(!(std::abs(r.distance - d) <= 1e-9 * (d + extent)) || !(std::abs(between_length - d) <= 1e-9 * (d + extent)) ||
     between.empty() || !(between.front() == mesh.point(vertex_descriptor(0))) || !(between.back() == mesh.point(last))) {
    std::fprintf(stderr, "fuzz_read_mesh: between the points %.17g (path %.17g, %zu points), field %.17g\n", r.distance,
                 between_length, between.size(), d);
    failure("the search between two points differs from the field");
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for(Smvg_example::Mesh_format format : { Smvg_example::Mesh_format::off, Smvg_example::Mesh_format::obj,
                                           Smvg_example::Mesh_format::ply, Smvg_example::Mesh_format::stl }) {
    Smvg_example::Triangle_mesh_file file;
    Smvg_example::Triangle_soup soup;
    try {
      Smvg_example::read_triangle_mesh(bytes, format, file);
      Smvg_example::read_triangle_soup(bytes, format, soup);   // the faces as the file gives them
    } catch(const std::invalid_argument& e) {
      check_refusal(e);
      continue;
    }
    check_mesh(file, soup);
    try {
      propagate(file);
    } catch(const std::invalid_argument& e) {   // a mesh the library refuses (edges too short to square)
      check_refusal(e);
    } catch(const std::runtime_error& e) {      // or the precision it needs, which double lacks, or a path
      const std::string_view what(e.what());    // the walk cannot trace on slivers (README: open), never a longer one
      if(what.find("shorter than the straight line") == std::string_view::npos &&
         what.find("a shortest path could not be traced back") == std::string_view::npos)
        throw;
    }
  }
  return 0;
}
