// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_STATISTICS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_STATISTICS_H

#include <CGAL/disable_warnings.h>

#include <algorithm>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  Counters of one call to `Surface_mesh_vtp_geodesic::propagate()`.
*/
struct Statistics
{
  /// windows propagated: one window across one triangle onto one opposite edge counts once
  std::size_t windows_propagated = 0;
  /// of these, propagations inside the area traversed before the current vertex was popped
  /// (the paper's "secondary propagations"; about 4 % there)
  std::size_t secondary_propagations = 0;
  /// windows created at sources and pseudo-sources
  std::size_t windows_from_pseudo_sources = 0;
  /// window parts removed by Rule 1 (one angle two sides) before propagation
  std::size_t pruned_rule_1 = 0;
  /// windows removed by Rule 2 (pairwise checks inside a propagated list)
  std::size_t pruned_rule_2 = 0;
  /// windows removed by Rule 3 (pairwise checks where two lists merge)
  std::size_t pruned_rule_3 = 0;
  /// window parts removed by one angle one split (`Chen_han_pruning`) before propagation
  std::size_t pruned_one_angle_one_split = 0;
  /// windows cut or removed by window trimming (`Mmp_trimming`, `Vtp_trimming`)
  std::size_t pruned_edge_trimming = 0;
  /// windows removed by checking with vertices (Case 12)
  std::size_t pruned_vertex_check = 0;
  /// windows whose rays crossed an edge twice, which a shortest path never does: once round a vertex
  /// (round the apex of a needle cone they would go about pi / (angle sum) times), or more edges than
  /// the mesh has (round a closed component of faces thinner than rounding)
  std::size_t pruned_repeated_crossing = 0;
  /// windows entirely beyond `maximum_distance`
  std::size_t pruned_beyond_maximum_distance = 0;
  /// windows that no shortest path between the two points of `shortest_distance_between()` can
  /// cross (Surazhsky et al. 2005, inequality 5.1); 0 in every other call
  std::size_t pruned_off_goal = 0;
  /// windows too thin to carry a path (see the traits' tolerances)
  std::size_t dropped_degenerate = 0;
  /// merges of two adjacent windows into one (approximation mode only)
  std::size_t merged_windows = 0;
  /// windows kept for queries at surface points (see `record_windows`)
  std::size_t recorded_windows = 0;
  /// largest number of windows alive at once
  std::size_t peak_live_windows = 0;
  /// vertices taken from the priority queue (face-sorted management: vertices
  /// one of whose faces joined the traversed area)
  std::size_t vertices_popped = 0;
  /// times a source or pseudo-source emitted windows (a pseudo-source again when its distance improves)
  std::size_t pseudo_source_emissions = 0;
  /// vertices left at `+infinity`: on no source's connected component, isolated, or not final when
  /// `maximum_distance` or `stop_vertices` ended the propagation (vertices glued by the
  /// `vertex_index_map` count once)
  std::size_t unreachable_vertices = 0;
  /// seconds spent building the internal mesh (layouts, pseudo-source classification)
  double preprocessing_time_s = 0;
  /// seconds spent propagating
  double propagation_time_s = 0;
};

namespace internal {

// Adds the counters of s to total (the clocks are the caller's).
inline void add_statistics(Statistics& total, const Statistics& s)
{
  total.windows_propagated += s.windows_propagated;
  total.secondary_propagations += s.secondary_propagations;
  total.windows_from_pseudo_sources += s.windows_from_pseudo_sources;
  total.pruned_rule_1 += s.pruned_rule_1;
  total.pruned_rule_2 += s.pruned_rule_2;
  total.pruned_rule_3 += s.pruned_rule_3;
  total.pruned_one_angle_one_split += s.pruned_one_angle_one_split;
  total.pruned_edge_trimming += s.pruned_edge_trimming;
  total.pruned_vertex_check += s.pruned_vertex_check;
  total.pruned_repeated_crossing += s.pruned_repeated_crossing;
  total.merged_windows += s.merged_windows;
  total.pruned_beyond_maximum_distance += s.pruned_beyond_maximum_distance;
  total.pruned_off_goal += s.pruned_off_goal;
  total.dropped_degenerate += s.dropped_degenerate;
  total.recorded_windows += s.recorded_windows;
  total.peak_live_windows = (std::max)(total.peak_live_windows, s.peak_live_windows);
  total.vertices_popped += s.vertices_popped;
  total.pseudo_source_emissions += s.pseudo_source_emissions;
  total.unreachable_vertices += s.unreachable_vertices;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_STATISTICS_H
