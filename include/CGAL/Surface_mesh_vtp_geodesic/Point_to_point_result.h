// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_POINT_TO_POINT_RESULT_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_POINT_TO_POINT_RESULT_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  What `Surface_mesh_vtp_geodesic::shortest_distance_between()` and
  `Surface_mesh_vtp_geodesic::shortest_path_between()` compute: the exact
  distance between two points, and what the searches that bounded it cost.

  \tparam FT the number type of the distances
*/
template <class FT>
struct Point_to_point_result
{
  /// the geodesic distance, exact as a full `propagate()` gives it; `+infinity` if no path
  /// joins the two points
  FT distance;
  /// the length of a shortest path along edges (step 1), the first upper bound
  FT edge_path_bound;
  /// the length of the path traced back in the approximate field (step 3), or `+infinity`
  /// if none was traced
  FT traced_bound;
  /// the counters and time of the approximate search from the second point (step 2)
  Statistics approximate_search;
  /// the counters and time of the exact search from the first point (step 4), summed over its runs
  Statistics exact_search;
  /// how many times the exact search ran: 1, unless the traced path was not a path on the surface
  /// (2: again with the edge-path bound) or a lower bound failed (3: unpruned); 0 if no search was needed
  int exact_search_runs;
};

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_POINT_TO_POINT_RESULT_H
