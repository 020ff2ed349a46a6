// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// MMP's window trimming (Surazhsky et al. 2005, Section 3.3), the rule of the
// VTP-MMP and VTP-Trimming variants: two windows on one edge that overlap
// keep, each, only the part of the overlap where it is not the longer one.
//
// The distance of a window along its edge is sigma + |x - p|; two of them tie
// where |x - p0| + sigma0 = |x - p1| + sigma1, which squares twice into MMP's
// quadratic.  That quadratic can have two roots in the overlap (a line can
// cut one branch of a hyperbola twice), so the overlap is split at every root
// and the sign taken on each piece; a window loses the pieces at its own ends
// only, as a window stays one interval.
//
// Soundness is pointwise: where a window is cut, the other window, itself a
// real path, is shorter.  A shortest path is never strictly beaten, so never
// cut.  As for every rule of the package, "shorter" means by more than the
// comparison's tie width: the cut is at the root of the equation with sigma1
// raised by that width, not at the tie itself, and both windows keep the
// band around the tie where rounding could decide.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_WINDOW_TRIMMING_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_WINDOW_TRIMMING_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/One_point_sources.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_pairwise_window_check.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <algorithm>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// The roots in (l, r) of  |x - p0| + sigma0 = |x - p1| + sigma1  for the
// sources p0 = (v.px, v.py), p1 = (u.px, u.py), sigma0 = v.sigma and
// sigma1 = u.sigma + shift, in increasing order; returns how many.  Roots of
// the squared equation that do not solve this one are harmless: the caller
// takes the sign on every piece.
template <class FT>
int tie_points(const Window<FT>& v, const Window<FT>& u, const FT& shift, const FT& l, const FT& r, FT roots[2])
{
  // MMP's coefficients, with x measured from the middle of the overlap.
  const FT c = (l + r) / 2;
  const FT s0x = v.px - c, s1x = u.px - c;
  const FT n0 = s0x * s0x + v.py * v.py, n1 = s1x * s1x + u.py * u.py;
  const FT alpha = s1x - s0x, beta = u.sigma + shift - v.sigma;
  const FT gamma = n0 - n1 - beta * beta;
  const FT A = (alpha - beta) * (alpha + beta);
  const FT B = gamma * alpha + FT(2) * s1x * beta * beta;
  const FT C = gamma * gamma / FT(4) - n1 * beta * beta;
  // B^2 - 4AC factored: its expanded form cancels terms of size (gamma alpha)^2
  // and loses the sign when beta is small (two equal sigmas give a double root).
  const FT e = gamma + FT(2) * alpha * s1x;
  const FT disc = beta * beta * (e * e + FT(4) * A * u.py * u.py);

  FT x[2];
  int found = 0;
  const FT scale = (std::max)(CGAL::abs(B), CGAL::abs(A) * (r - l));
  if(!(CGAL::abs(A) * (r - l) > FT(1e-14) * scale)) {
    if(B != FT(0)) x[found++] = -C / B;   // linear: A vanishes
  } else {
    if(disc >= FT(0)) {
      const FT q = -(B + (B < FT(0) ? -CGAL::sqrt(disc) : CGAL::sqrt(disc))) / FT(2);
      x[found++] = q / A;
      if(q != FT(0)) x[found++] = C / q;
    }
  }
  int n = 0;
  for(int i = 0; i < found; ++i) {
    const FT xi = x[i] + c;
    if(xi > l && xi < r) roots[n++] = xi;
  }
  if(n == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
  if(n == 2 && !(roots[1] > roots[0])) n = 1;
  return n;
}

// Cuts from `v` the pieces of the overlap [l, r] at its ends where `u` is
// shorter by more than the tie width.  Returns true if nothing of v is left.
template <class FT, class Comparison>
bool trim_where_longer(Window<FT>& v, const Window<FT>& u, const FT& l, const FT& r, const Comparison& comparison)
{
  const bool at_start = !(l > v.b0), at_end = !(r < v.b1);
  if(!at_start && !at_end) return false;   // u inside v: v stays one interval
  const FT shift = comparison.tie_width((std::max)(distance_at(v, l), distance_at(v, r)));
  FT cuts[4];
  cuts[0] = l;
  const int n = tie_points(v, u, shift, l, r, cuts + 1);
  cuts[n + 1] = r;
  // Does v lose on piece i?  (Convexity puts v's distance on [l, r] below the
  // larger end, so `shift` is at least the tie width anywhere in between.)
  // A piece is judged at its middle, and a piece ending at an end of the
  // overlap at that end too: a root can be lost to rounding there, where v's
  // source lies an ulp from the edge's line and the tie band beside its foot,
  // an ulp wide, holds nearly all its directions (found by fuzz_flat_slivers:
  // the band carried the only path to a vertex).
  auto loses_at = [&](const FT& x) {
    return u.sigma + distance_to_source(u, x) + shift < v.sigma + distance_to_source(v, x);
  };
  auto loses = [&](int i) {
    return loses_at((cuts[i] + cuts[i + 1]) / 2) && (i != 0 || loses_at(l)) && (i != n || loses_at(r));
  };
  int first = 0, last = n;   // the pieces v keeps
  if(at_start) while(first <= n && loses(first)) ++first;
  if(first > n && at_end) return true;
  if(at_end) while(last >= first && loses(last)) --last;
  // A cut beside v's own foot stops the tie width short of it: with the
  // source near the edge's line, the directions around the perpendicular
  // all cross within an ulp of the foot, and a root placed on the foot by
  // rounding would take those on its far side (found by fuzz_flat_slivers).
  // So does a cut past the foot where v does not lose at the foot: two
  // sources on the edge's line, one reached from the other along it, tie
  // all along beyond both, and rounding places the root anywhere there.
  const bool keeps_its_foot = v.px >= v.b0 && v.px <= v.b1 && !loses_at(v.px);
  if(first > 0) {
    const bool beside = CGAL::abs(cuts[first] - v.px) <= shift || (keeps_its_foot && cuts[first] > v.px);
    const FT c = beside ? (std::max)(v.b0, v.px - shift) : cuts[first];
    if(c > v.b0) { v.b0 = c; v.d0 = distance_to_source(v, v.b0); v.exact0 = false; }
  }
  if(last < n) {
    const bool beside = CGAL::abs(cuts[last + 1] - v.px) <= shift || (keeps_its_foot && cuts[last + 1] < v.px);
    const FT c = beside ? (std::min)(v.b1, v.px + shift) : cuts[last + 1];
    if(c < v.b1) { v.b1 = c; v.d1 = distance_to_source(v, v.b1); v.exact1 = false; }
  }
  return false;
}

// Trims two windows on the same edge (in the same frame) against each
// other, unless their sources are one point (closer than `near`).
template <class FT, class Comparison>
Pair_outcome trim_window_pair(Window<FT>& a, Window<FT>& b, const Comparison& comparison, const FT& near)
{
  FT l = (std::max)(a.b0, b.b0), r = (std::min)(a.b1, b.b1);
  if(!(l < r) || are_one_point(a, b, near, comparison)) return Pair_outcome::keep_both;
  if(trim_where_longer(b, a, l, r, comparison)) return Pair_outcome::second_removed;
  l = (std::max)(a.b0, b.b0); r = (std::min)(a.b1, b.b1);
  if(!(l < r)) return Pair_outcome::keep_both;
  if(trim_where_longer(a, b, l, r, comparison)) return Pair_outcome::first_removed;
  return Pair_outcome::keep_both;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_WINDOW_TRIMMING_H
