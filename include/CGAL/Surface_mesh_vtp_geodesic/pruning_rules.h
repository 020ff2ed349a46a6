// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Rule set tags: the second template parameter of
// Surface_mesh_vtp_geodesic_traits selects, at compile time, which pruning
// rules of Qin et al. 2016 the propagation applies.  Every tag derives from
// Vtp_pruning and changes the switches it names.  Every rule is sound on its
// own, so every rule set gives the same distances; they differ in how many
// windows they propagate and in time (Table 3 and Fig. 12 of the paper).
// Mmp_approximation alone approximates, by default.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H

#include <CGAL/disable_warnings.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Rule set tag of the VTP algorithm (Qin et al. 2016): Rule 1 (one angle two
  sides), Rule 2 (window-list propagation with pairwise pruning against the
  neighbouring windows), Rule 3 (prime merge) and checking with vertices.  The default.
*/
struct Vtp_pruning
{
  /// Rule 1: window lists are cut at their separating point
  static constexpr bool rule_1 = true;
  /// Rules 2 and 3: pairwise checks inside propagated lists and where lists merge
  static constexpr bool rules_2_3 = true;
  /// the pairwise checks compare every pair, not only neighbouring windows
  static constexpr bool exhaustive = false;
  /// checking with vertices (Case 12, the ICH filter)
  static constexpr bool checking_with_vertices = true;
  /// Chen-Han's one angle one split: the shortest path to the apex of a face
  /// through an edge seen so far bars longer windows' rays from crossing it
  static constexpr bool one_angle_one_split = false;
  /// MMP's window trimming as the pairwise check of Rules 2 and 3: two
  /// windows of a list, or of two lists that merge, are cut where their
  /// distances tie (needs `rules_2_3`)
  static constexpr bool pairwise_trimming = false;
  /// MMP's window trimming on every edge: each edge keeps the windows that
  /// reached it, and a new window and the overlapping ones, waiting or
  /// propagated, are cut where their distances tie (excludes `rules_2_3`)
  static constexpr bool edge_trimming = false;
  /// the `epsilon_rel` of MMP's approximation (Surazhsky et al. 2005, Section 4) that `propagate()`
  /// and `distance_matrix()` run when no `approximation` parameter is given; `0`: exact
  static constexpr double default_approximation = 0;
  static const char* name() { return "vtp"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  VTP-Exhaustive (Qin et al. 2016, Section 6.2): the rules of `Vtp_pruning`, with
  the pairwise checks run on every pair of windows of a propagated list and on
  every pair of an incoming and a waiting list where they merge.  Fewer windows,
  more time.
*/
struct Exhaustive_pruning : Vtp_pruning
{
  static constexpr bool exhaustive = true;
  static const char* name() { return "exhaustive"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Ablation of Fig. 12 (Qin et al. 2016): `Vtp_pruning` without Rule 1.  Windows
  are still split at the apex, each at its own visibility point.
*/
struct Without_rule_1_pruning : Vtp_pruning
{
  static constexpr bool rule_1 = false;
  static const char* name() { return "no-rule-1"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Ablation of Fig. 12 (Qin et al. 2016): `Vtp_pruning` without Rules 2 and 3.
  Rule 1 and checking with vertices remain.
*/
struct Without_rules_2_3_pruning : Vtp_pruning
{
  static constexpr bool rules_2_3 = false;
  static const char* name() { return "no-rules-2-3"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  VTP-CH (Qin et al. 2016, Section 6.2): the vertex-sorted engine with the
  rules of the ICH algorithm (Xin and Wang 2009) instead of Rules 1-3:
  Chen and Han's one angle one split and checking with vertices.  The first
  window to reach the apex C of a face through an edge AB with the shortest
  distance so far "occupies" that angle; a later window through AB that
  reaches C no shorter is cut where its rays would cross the occupant's path
  to C, which leaves it one child unless it straddles that path.
*/
struct Chen_han_pruning : Vtp_pruning
{
  static constexpr bool rule_1 = false;
  static constexpr bool rules_2_3 = false;
  static constexpr bool one_angle_one_split = true;
  static const char* name() { return "chen-han"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  VTP-MMP (Qin et al. 2016, Section 6.2): the vertex-sorted engine with the
  rule of the MMP algorithm (Surazhsky et al. 2005, Section 3.3 \cgalCite{sskgh-feagm-05}) instead of
  Rules 1-3 and checking with vertices: every edge keeps the windows that
  reached it, and a new window and each overlapping one are trimmed where
  their distances tie, a root of MMP's quadratic.  A window still waiting to
  propagate is shortened, or removed, before it does.  More memory, as in MMP.
*/
struct Mmp_trimming : Vtp_pruning
{
  static constexpr bool rule_1 = false;
  static constexpr bool rules_2_3 = false;
  static constexpr bool checking_with_vertices = false;
  static constexpr bool edge_trimming = true;
  static const char* name() { return "mmp"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  VTP-Trimming (Qin et al. 2016, Section 6.2): `Vtp_pruning` with MMP's
  window trimming (see `Mmp_trimming`) in place of the pairwise checks of
  Rules 2 and 3: where two windows propagated onto one edge overlap, in one
  list or where two lists merge, each keeps the part where it is not the
  longer one.  No edge keeps windows: VTP's memory (the paper's Table 3).
*/
struct Vtp_trimming : Vtp_pruning
{
  static constexpr bool pairwise_trimming = true;
  static const char* name() { return "trimming"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  MMP's approximation with a bounded error (Surazhsky et al. 2005, Section 4) on VTP's rules:
  `propagate()` and `distance_matrix()` merge adjacent windows with `epsilon_rel` 1e-3 unless an
  `approximation` parameter says otherwise (`approximation(0)` is then the exact algorithm).  The
  one rule set whose distances differ from the others': each is a lower bound within
  `epsilon_rel` of them (see the manual, "Approximate Distances with a Guaranteed Bound").
*/
struct Mmp_approximation : Vtp_pruning
{
  static constexpr double default_approximation = 1e-3;
  static const char* name() { return "approximation"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Secondary merger tag of VTP (Qin et al. 2016, Section 5.1), the default: a
  list propagated inside the traversed area onto a wavefront edge is put
  before or after the list waiting there, by the side it comes from.
*/
struct Order_free_merge
{
  static constexpr bool order_preserving = false;
  static const char* name() { return "order-free"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Secondary merger tag of OPVTP (Qin et al. 2016, Section 5.1): each window of
  such a list is inserted into the waiting list at its place in the order of
  the windows' first endpoints; pruning is left to the next propagation.
*/
struct Order_preserving_merge
{
  static constexpr bool order_preserving = true;
  static const char* name() { return "order-preserving"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Wavefront management tag of VTP (Qin et al. 2016, Section 5.2), the default:
  the priority queue holds vertices; popping one adds all its faces to the
  traversed area.
*/
struct Vertex_sorted_management
{
  static constexpr bool face_sorted = false;
  static const char* name() { return "vertex"; }
};

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  Wavefront management tag of FTP (Qin et al. 2016, Section 5.1): the priority
  queue holds the faces in front of the wavefront, keyed by the distance from
  the source to their apex through the window lists waiting on their edges;
  popping one adds that single face to the traversed area.
*/
struct Face_sorted_management
{
  static constexpr bool face_sorted = true;
  static const char* name() { return "face"; }
};

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_PRUNING_RULES_H
