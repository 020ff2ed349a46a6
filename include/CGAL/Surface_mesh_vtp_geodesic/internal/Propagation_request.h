// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// What one propagation is asked for and what it gives: the interface of the
// engine (Window_propagation.h), shared by the class, the batch of fields
// and the point-to-point search.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_REQUEST_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_REQUEST_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Goal_bound.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Recorded_windows.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window_merging.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Propagation_request
{
  std::vector<Point_source<FT> > sources;
  FT maximum_distance = internal::infinity<FT>();
  std::vector<Index> stop_vertices;   // stop once these are final; empty: run to the end
  bool record_windows = true;         // keep what surface queries need
  Merging_tolerance<FT> approximation;   // epsilon 0: exact
  const Goal_bound<FT>* goal = nullptr;   // a search towards one point: drop what cannot reach it in time
};

// Every finite distance is exact, and no distance above `exact_bound` is
// finite (the radius of a bounded propagation, or the wavefront where a
// targeted one stopped; +infinity for a complete one).
template <class FT>
struct Propagation_result
{
  Huge_page_vector<FT> distance;
  Huge_page_vector<Index> nearest_source;   // position in the request's sources
  Huge_page_vector<FT> error_bound;         // how far below the true distance each may be (0 when exact)
  FT exact_bound = internal::infinity<FT>();
  Recorded_windows<FT> windows;        // empty unless requested
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_REQUEST_H
