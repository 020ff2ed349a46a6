// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_CHECK_INPUT_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_CHECK_INPUT_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Descriptor_indices.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  What `check_input()` found in a triangle mesh: the features that the
  propagation answers but that a user may not expect in the input.
*/
struct Input_report
{
  /// vertices, counting the vertices glued by the `vertex_index_map` once
  std::size_t vertices = 0;
  std::size_t faces = 0;
  /// connected components of the faces, two faces being connected when they share a vertex
  /// (isolated vertices are not counted here); a source reaches only its own component
  std::size_t connected_components = 0;
  /// vertices without a face: at distance `+infinity` unless they are sources
  std::size_t isolated_vertices = 0;
  /// faces of zero area: three collinear corners, a zero-length edge among them
  std::size_t zero_area_faces = 0;
  /// cycles of border halfedges
  std::size_t boundary_loops = 0;
  /// vertices where several fans of faces meet: a vertex of the halfedge structure that is not
  /// manifold, or several vertices with faces that the `vertex_index_map` glues into one point
  std::size_t non_manifold_vertices = 0;
};

namespace internal {

inline std::size_t find_set(std::vector<std::size_t>& parent, std::size_t i)
{
  while(parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

template <class Vertex>
std::size_t input_vertex_number(CGAL::internal_np::Param_not_found, const Vertex&, std::size_t position)
{
  return position;
}

template <class VertexIndexMap, class Vertex>
std::size_t input_vertex_number(const VertexIndexMap& vim, const Vertex& v, std::size_t)
{
  const auto i = get(vim, v);
  if constexpr(std::is_signed<decltype(i)>::value)
    if(i < 0) throw std::invalid_argument("check_input: a vertex_index_map value is negative");
  return static_cast<std::size_t>(i);
}

} // namespace internal

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef

  Reports the connected components, isolated vertices, zero-area faces,
  boundary loops and non-manifold vertices of the triangle mesh `tm`.

  \tparam TriangleMesh a model of `FaceListGraph`, `VertexListGraph` and `HalfedgeListGraph`
  \param tm the mesh
  \param np optional named parameters:
    - `vertex_point_map`: the points of the vertices (default: the internal one);
    - `vertex_index_map`: numbers of the vertices, in [0, `num_vertices(tm)`); vertices with the same
      number are one point, as for `Surface_mesh_vtp_geodesic` (default: every vertex its own number);
    - `geom_traits`: a kernel, whose `Collinear_3` decides zero area (exactly with an exact-predicates kernel).

  \throws std::invalid_argument if a `vertex_index_map` value is not in [0, `num_vertices(tm)`)
*/
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Input_report check_input(const TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(vertex_point, tm));
  typedef typename GetGeomTraits<TriangleMesh, CGAL_NP_CLASS>::type Kernel;
  const Kernel kernel = CGAL::parameters::choose_parameter<Kernel>(CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vim = CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_index);

  // The number of every vertex: glued vertices share one.
  const std::size_t nv = num_vertices(tm);
  internal::Descriptor_indices<TriangleMesh, vertex_descriptor> number(tm, vertices(tm));
  std::vector<char> used(nv, 0);
  std::size_t position = 0;
  for(vertex_descriptor v : vertices(tm)) {
    const std::size_t i = internal::input_vertex_number(vim, v, position++);
    if(i >= nv) throw std::invalid_argument("check_input: a vertex_index_map value is not in [0, num_vertices(tm))");
    number.set(v, static_cast<internal::Index>(i));
    used[i] = 1;
  }
  // Every descriptor met below was numbered above: find() cannot miss.
  auto known = [](internal::Index i) {
    if(i < 0) throw std::logic_error("check_input: a descriptor of the mesh has no index");
    return static_cast<std::size_t>(i);
  };
  auto number_of = [&](vertex_descriptor v) { return known(number.find(v)); };

  Input_report report;
  report.vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), char(1)));

  // Faces: zero area, and the union of their corners' numbers into components.
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::vector<char> has_face(nv, 0);
  typename Kernel::Collinear_3 collinear = kernel.collinear_3_object();
  for(face_descriptor f : faces(tm)) {
    ++report.faces;
    const halfedge_descriptor h = halfedge(f, tm);
    const vertex_descriptor a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    if(collinear(get(vpm, a), get(vpm, b), get(vpm, c))) ++report.zero_area_faces;
    for(vertex_descriptor v : vertices_around_face(h, tm)) {
      has_face[number_of(v)] = 1;
      const std::size_t r = internal::find_set(parent, number_of(v)), s = internal::find_set(parent, number_of(a));
      if(r != s) parent[(std::max)(r, s)] = (std::min)(r, s);
    }
  }
  for(std::size_t i = 0; i < nv; ++i) {
    if(!used[i]) continue;
    if(!has_face[i]) ++report.isolated_vertices;
    else if(internal::find_set(parent, i) == i) ++report.connected_components;
  }

  // Halfedge cycles: border cycles (next), and the fans around each vertex
  // (opposite(next(h)) walks the halfedges pointing to target(h)).
  internal::Descriptor_indices<TriangleMesh, halfedge_descriptor> hid(tm, halfedges(tm));
  std::size_t nh = 0;
  for(halfedge_descriptor h : halfedges(tm)) hid.set(h, static_cast<internal::Index>(nh++));
  std::vector<char> on_border_cycle(nh, 0), in_fan(nh, 0);
  std::vector<std::size_t> fans(nv, 0);
  for(halfedge_descriptor h : halfedges(tm)) {
    if(is_border(h, tm) && !on_border_cycle[known(hid.find(h))]) {
      ++report.boundary_loops;
      halfedge_descriptor g = h;
      do { on_border_cycle[known(hid.find(g))] = 1; g = next(g, tm); } while(g != h);
    }
    if(!in_fan[known(hid.find(h))]) {
      ++fans[number_of(target(h, tm))];
      halfedge_descriptor g = h;
      do { in_fan[known(hid.find(g))] = 1; g = opposite(next(g, tm), tm); } while(g != h);
    }
  }
  for(std::size_t i = 0; i < nv; ++i)
    if(fans[i] > 1) ++report.non_manifold_vertices;
  return report;
}

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_CHECK_INPUT_H
