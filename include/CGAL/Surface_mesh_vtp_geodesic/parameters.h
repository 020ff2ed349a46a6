// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The package's own named parameters.  Out of CGAL's tree they cannot join
// CGAL's central list, so they must come first in a chain:
//   Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(d).geom_traits(gt)
// compiles, the other order does not.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

namespace internal_np {
enum maximum_distance_t { maximum_distance };
} // namespace internal_np

namespace parameters {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  Stops the wavefront at geodesic radius `d` from the sources: vertices
  farther than `d` get `+infinity`, vertices within `d` their exact distance.
*/
template <class FT>
CGAL::Named_function_parameters<FT, internal_np::maximum_distance_t>
maximum_distance(const FT& d)
{
  return CGAL::Named_function_parameters<FT, internal_np::maximum_distance_t>(d);
}

} // namespace parameters
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H
