// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_DISTANCE_MATRIX_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_DISTANCE_MATRIX_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  What `Surface_mesh_vtp_geodesic::distance_matrix()` computes: one row per
  field, one column per vertex, stored row after row.

  \tparam FT the number type of the distances
*/
template <class FT>
struct Distance_matrix
{
  /// the number of fields
  std::size_t rows = 0;
  /// the number of vertices: `num_vertices(tm)` in the order of `vertices(tm)`, or the `stop_vertices` given
  std::size_t columns = 0;
  /// `rows * columns` distances, row `k` first at `k * columns`; `+infinity` where the field's
  /// sources do not reach
  std::vector<FT> distances;
  /// empty unless `nearest_sources(true)` was given; otherwise as `distances`, the position in
  /// the field's sources of the nearest one, or `std::size_t(-1)` where none reaches
  std::vector<std::size_t> nearest_sources;
  /// the counters summed over the fields (`peak_live_windows`: the largest of one field);
  /// `propagation_time_s` is the wall-clock time of the whole batch
  Statistics statistics;
  /// the number of threads that ran fields
  std::size_t threads = 0;

  /// The distance in row `row` (field) and column `column` (vertex).
  const FT& distance(std::size_t row, std::size_t column) const { return distances[row * columns + column]; }
  /// The nearest source in row `row` and column `column`. \pre `nearest_sources(true)` was given.
  std::size_t nearest_source(std::size_t row, std::size_t column) const { return nearest_sources[row * columns + column]; }
};

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_DISTANCE_MATRIX_H
