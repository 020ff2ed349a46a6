// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Convenience header: the class, its default and filtered traits and the free function.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_H

#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_traits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_filtered_traits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic.h>
#include <CGAL/Surface_mesh_vtp_geodesic/compute_exact_geodesic_distances.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_H
