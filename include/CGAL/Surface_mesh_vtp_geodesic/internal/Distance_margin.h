// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Every pruning decision compares two path lengths and needs a strict win:
// a rounding-level win at an exact tie could discard a window whose
// replacement (a path bent at a crossing point) no window carries.  This is
// the default model of the traits' Path_length_comparison, the one predicate
// all pruning goes through.  (A model may not answer "never shorter": the
// comparisons are also what stops windows going round a closed surface.)

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DISTANCE_MARGIN_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DISTANCE_MARGIN_H

#include <CGAL/disable_warnings.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// "a is shorter than b by more than rounding": a < (1 - eps) b, for b >= 0.
template <class FT>
struct Distance_margin
{
  FT eps, one_minus_eps;
  explicit Distance_margin(const FT& relative_tolerance)
    : eps(relative_tolerance), one_minus_eps(FT(1) - relative_tolerance) {}
  bool shorter(const FT& a, const FT& b) const { return a < b * one_minus_eps; }
  // The largest amount by which a may be below b >= 0 and still tie with it.
  FT tie_width(const FT& b) const { return b * eps; }
  // "a + sqrt(squared) is shorter than b", without the square root.
  bool shorter_via(const FT& a, const FT& squared, const FT& b) const
  {
    const FT slack = b * one_minus_eps - a;
    return slack > FT(0) && squared < slack * slack;
  }
};

// A comparison (a model of the traits' Path_length_comparison) that also
// takes differences below `slack` for ties.  Lengths computed in the frame of
// an edge are known to ulps of the edge's length, not of their own: near a
// source far closer to the edge than the edge is long, a relative margin
// alone lets rounding decide.
template <class Comparison, class FT>
struct Comparison_with_absolute_tie
{
  const Comparison& comparison;
  FT slack;
  bool shorter(const FT& a, const FT& b) const { return comparison.shorter(a + slack, b); }
  FT tie_width(const FT& b) const { return comparison.tie_width(b) + slack; }
  bool shorter_via(const FT& a, const FT& squared, const FT& b) const
  {
    return comparison.shorter_via(a + slack, squared, b);
  }
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DISTANCE_MARGIN_H
