// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H

#include <CGAL/disable_warnings.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Rule set tag of the VTP algorithm (Qin et al. 2016): Rule 1 (one angle two
  sides), Rule 2 (window-list propagation with pairwise pruning), Rule 3
  (prime merge) and checking with vertices.  The default.
*/
struct Vtp_pruning {};

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H
