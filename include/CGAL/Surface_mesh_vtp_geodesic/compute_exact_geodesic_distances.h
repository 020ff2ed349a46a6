// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_COMPUTE_EXACT_GEODESIC_DISTANCES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_COMPUTE_EXACT_GEODESIC_DISTANCES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic.h>
#include <CGAL/Surface_mesh_vtp_geodesic/parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/range/has_range_iterator.hpp>

#include <type_traits>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  Writes into `vdm` the exact geodesic distance from every vertex of `tm` to
  the nearest vertex of `sources` (`+infinity` where none is reachable).

  \param tm a triangle mesh: a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles
  \param vdm a writable vertex property map with a floating-point value type
  \param sources a vertex, or a range of vertices
  \param np an optional sequence of named parameters among the ones listed below; the
            package's own (`maximum_distance`, `stop_vertices`) come first in a chain with
            \cgal's (`vertex_point_map`, `geom_traits`)

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and `%Point_3` as value type}
      \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a kernel, which the function wraps in
                            `Surface_mesh_vtp_geodesic_traits` (not a traits class)}
      \cgalParamType{a model of `Kernel` whose `FT` is a floating-point type (an exact kernel is
                     replaced by `Exact_predicates_inexact_constructions_kernel`, as in the class)}
      \cgalParamDefault{the kernel of the points of the vertex point map}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_distance}
      \cgalParamDescription{vertices farther than this from every source get `+infinity`
                            (see `Surface_mesh_vtp_geodesic::propagate()`)}
      \cgalParamType{the kernel's `FT`}
      \cgalParamDefault{`+infinity`: no bound}
    \cgalParamNEnd
    \cgalParamNBegin{stop_vertices}
      \cgalParamDescription{stop once the distances of these vertices are final; vertices whose
                            distance is not final then get `+infinity`}
      \cgalParamType{a range of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
      \cgalParamDefault{empty: every vertex}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  Only vertex distances are computed (the windows are not recorded).
*/
template <class TriangleMesh, class VertexDistanceMap, class SourceRange,
          class CGAL_NP_TEMPLATE_PARAMETERS>
void compute_exact_geodesic_distances(const TriangleMesh& tm, VertexDistanceMap vdm,
                                      const SourceRange& sources,
                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values()
#ifndef DOXYGEN_RUNNING
                                      , typename std::enable_if<boost::has_range_const_iterator<SourceRange>::value>::type* = nullptr
#endif
                                      )
{
  typedef typename GetVertexPointMap<TriangleMesh, CGAL_NP_CLASS>::const_type VPM;
  typedef typename GetGeomTraits<TriangleMesh, CGAL_NP_CLASS>::type Given_kernel;
  // An exact kernel runs on Epick, as in the class.
  typedef typename internal::Default_traits_kernel<Given_kernel>::type Kernel;
  typedef Surface_mesh_vtp_geodesic_traits<Kernel> Traits;
  Kernel kernel;
  if constexpr(std::is_same<Kernel, Given_kernel>::value)
    kernel = CGAL::parameters::choose_parameter<Kernel>(CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
  Surface_mesh_vtp_geodesic<TriangleMesh, Traits, VPM> geodesic(
    tm,
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                 get_const_property_map(vertex_point, tm)),
    Traits(kernel));
  geodesic.add_sources(sources);
  // Only vertex distances are asked for: the windows need not be kept.
  geodesic.propagate(Named_function_parameters<bool, internal_np::record_windows_t, CGAL_NP_CLASS>(false, np));
  geodesic.fill_vertex_distances(vdm);
}

#ifndef DOXYGEN_RUNNING
template <class TriangleMesh, class VertexDistanceMap, class CGAL_NP_TEMPLATE_PARAMETERS>
void compute_exact_geodesic_distances(const TriangleMesh& tm, VertexDistanceMap vdm,
                                      typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor one[] = { source };
  compute_exact_geodesic_distances(tm, vdm, one, np);
}
#endif

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_COMPUTE_EXACT_GEODESIC_DISTANCES_H
