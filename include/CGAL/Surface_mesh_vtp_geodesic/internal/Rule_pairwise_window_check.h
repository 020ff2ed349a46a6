// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Rule 2 and Rule 3 of Qin et al. 2016: pairwise pruning of two windows that
// crossed the same triangle onto the same edge (Fig. 3, Cases 1-6).
//
// Every test below is an instance of Proposition A.1 (a)/(e): let R be a
// boundary ray of window U, from its entry point on the triangle boundary to
// its end K on the output edge.  If U is strictly shorter than window V at K,
//     sigma_U + |p K| < sigma_V + |q K|,
// then U is strictly shorter than V at every point X of R (triangle
// inequality on |q X| + |X K|), so every ray of V that crosses R is not a
// shortest path beyond X.  Inside a triangle, two chords from the boundary
// path (the two edges other than the output edge) to the output edge cross
// iff their orders along the path and along the output edge disagree; a
// ray's position along that path is its "key".  So with k = key(R):
//   all keys of V >= k  =>  the rays of V ending before K are redundant,
//   all keys of V <= k  =>  the rays of V ending after K are redundant.
// This covers Cases 1-6 without solving the quadratic of MMP trimming, for
// any relative order of the two windows, and is what makes the order-free
// merges safe.  Where U dominates V over a whole overlap (convexity of the
// distance along a line bounds both functions), V is trimmed pointwise.
//
// Every comparison asks for a margin (Distance_margin): a rounding-level
// "win" at a tie would remove rays whose replacement, a path bent at the
// crossing point, is carried by no window.  Near-ties are kept: pruning less
// costs time, never correctness.  So are windows whose sources are one point
// to the engine (One_point_sources.h): their order is rounding's.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_PAIRWISE_WINDOW_CHECK_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_PAIRWISE_WINDOW_CHECK_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Distance_margin.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/One_point_sources.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <algorithm>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

enum class Pair_outcome { keep_both, first_removed, second_removed };

template <class FT>
inline FT distance_to_source(const Window<FT>& w, const FT& x)
{
  const FT dx = w.px - x;
  return CGAL::sqrt(dx * dx + w.py * w.py);
}

// The crossing-ray test above: U's boundary ray ends at K with distance fK and
// key k.  Trims V; returns true if nothing of V is left.
template <class FT, class Margin>
bool prune_by_boundary_ray(const FT& K, const FT& fK, const FT& k, Window<FT>& v,
                           const Margin& margin)
{
  if(v.k0 >= k) {
    if(!(K > v.b0)) return false;
    const FT dq = distance_to_source(v, K);
    if(!margin.shorter(fK, v.sigma + dq)) return false;
    if(!(K < v.b1)) return true;
    v.b0 = K; v.d0 = dq; v.exact0 = false;
  } else if(v.k1 <= k) {
    if(!(K < v.b1)) return false;
    const FT dq = distance_to_source(v, K);
    if(!margin.shorter(fK, v.sigma + dq)) return false;
    if(!(K > v.b0)) return true;
    v.b1 = K; v.d1 = dq; v.exact1 = false;
  }
  return false;
}

// Near-tied overlapping windows (two unfoldings of one source) need a fine
// bound.  Measured on bunny00.off: 2.03M propagations without halving,
// 1.99M with up to 4 levels, at fewer instructions in all.
const int overlap_bisection_depth = 4;

// `u` is shorter than `v` on all of [l, r], given their values at l and r.
// The distance of a window is convex along the edge, so `u` lies below its
// chord and `v` above its tangents at l and r: it suffices that the chord be
// below the tangents at the ends and where the tangents meet.  Where that
// bound is too coarse but both ends agree, the interval is halved (a few
// levels: pruning less is always safe).
template <class FT, class Margin>
bool dominates_on(const Window<FT>& u, const Window<FT>& v, const FT& l, const FT& r,
                  const FT& ul, const FT& ur, const FT& vl, const FT& vr,
                  const Margin& margin, int depth)
{
  if(!margin.shorter(ul, vl) || !margin.shorter(ur, vr)) return false;
  const FT dl = vl - v.sigma, dr = vr - v.sigma;
  if(!(dl > FT(0)) || !(dr > FT(0))) return false;
  const FT sl = (l - v.px) / dl, sr = (r - v.px) / dr;   // slopes of v at l and r
  if(!(sr > sl)) return true;                            // v is linear on [l, r]
  const FT x = (vl - vr - sl * l + sr * r) / (sr - sl);  // where the tangents meet
  if(!(x > l) || !(x < r)) return true;
  const FT chord = ul + (ur - ul) * ((x - l) / (r - l));
  if(margin.shorter(chord, vl + sl * (x - l))) return true;
  if(depth == 0) return false;
  const FT m = (l + r) / 2;
  const FT um = u.sigma + distance_to_source(u, m), vm = v.sigma + distance_to_source(v, m);
  return dominates_on(u, v, l, m, ul, um, vl, vm, margin, depth - 1) &&
         dominates_on(u, v, m, r, um, ur, vm, vr, margin, depth - 1);
}

// Trims `v` where `u` is shorter over the whole overlap [l, r] of the two.
template <class FT, class Margin>
bool prune_by_overlap(const FT& l, const FT& r, const FT& ul, const FT& ur,
                      const FT& vl, const FT& vr, const Window<FT>& u, Window<FT>& v,
                      const Margin& margin)
{
  if(!dominates_on(u, v, l, r, ul, ur, vl, vr, margin, overlap_bisection_depth)) return false;
  if(!(l > v.b0) && !(r < v.b1)) return true;
  if(!(l > v.b0)) { v.b0 = r; v.d0 = vr - v.sigma; v.exact0 = false; }
  else if(!(r < v.b1)) { v.b1 = l; v.d1 = vl - v.sigma; v.exact1 = false; }
  return false;
}

// The distance of w at x: its cached ends, or a square root.
template <class FT>
FT distance_at(const Window<FT>& w, const FT& x)
{
  if(x == w.b0) return w.distance_at_b0();
  if(x == w.b1) return w.distance_at_b1();
  return w.sigma + distance_to_source(w, x);
}

// Two windows whose key ranges do not overlap: every key of `f` is at most
// every key of `g` (check_key_ordered_pair below).  Then the ray of g ending at any K of g's interval is
// crossed by the rays of f ending after K, and the ray of f ending at any K
// of f's interval by the rays of g ending before K: the test points can be
// the other window's ends (Cases 1-6 of Fig. 3 compare there too).
// Trims f to the rays ending before K if g is shorter at K (g covers K).
template <class FT, class Margin>
bool cut_after(Window<FT>& f, const Window<FT>& g, const FT& K, const Margin& margin)
{
  if(!(K < f.b1)) return false;
  const FT dq = distance_to_source(f, K);
  if(!margin.shorter(distance_at(g, K), f.sigma + dq)) return false;
  if(!(K > f.b0)) return true;
  f.b1 = K; f.d1 = dq; f.exact1 = false;
  return false;
}

// Trims g to the rays ending after K if f is shorter at K (f covers K).
template <class FT, class Margin>
bool cut_before(Window<FT>& g, const Window<FT>& f, const FT& K, const Margin& margin)
{
  if(!(K > g.b0)) return false;
  const FT dq = distance_to_source(g, K);
  if(!margin.shorter(distance_at(f, K), g.sigma + dq)) return false;
  if(!(K < g.b1)) return true;
  g.b0 = K; g.d0 = dq; g.exact0 = false;
  return false;
}

// Where the ray of `a` ending at output point x crosses the ray of `b`
// ending at y, as the fraction of the way from b's source to y.
template <class FT>
FT crossing_fraction(const Window<FT>& a, const FT& x, const Window<FT>& b, const FT& y)
{
  const FT dx = y - b.px, dy = -b.py;          // b's ray direction
  const FT ex = x - a.px, ey = -a.py;          // a's ray direction
  const FT den = dx * ey - dy * ex;
  if(den == FT(0)) return FT(1);
  return ((a.px - b.px) * ey - (a.py - b.py) * ex) / den;
}

// Case 3/6 of Fig. 3: the two pencils have swapped sides (every ray of one
// crosses every ray of the other).  The rays of `v` cross the ray of `u`
// ending at x along a segment ending at the farther of the crossings of
// v's two boundary rays; if u is shorter there, it is shorter on the whole
// segment (Prop. A.1 (a)) and v is redundant.
template <class FT, class Margin>
bool dominates_swapped(const Window<FT>& u, const FT& x, const FT& ux_distance,
                       const Window<FT>& v, const Margin& margin)
{
  const FT s = (std::min)(FT(1), (std::max)(crossing_fraction(v, v.b0, u, x), crossing_fraction(v, v.b1, u, x)));
  if(!(s > FT(0))) return false;
  const FT kx = u.px + s * (x - u.px), ky = u.py - s * u.py;
  const FT dx = kx - v.px, dy = ky - v.py;
  return margin.shorter(u.sigma + s * (ux_distance - u.sigma), v.sigma + CGAL::sqrt(dx * dx + dy * dy));
}

template <class FT, class Margin>
Pair_outcome check_key_ordered_pair(Window<FT>& f, Window<FT>& g, const Margin& margin)
{
  if(!(g.b1 > f.b0)) {
    if(dominates_swapped(f, f.b0, f.distance_at_b0(), g, margin)) return Pair_outcome::second_removed;
    if(dominates_swapped(g, g.b1, g.distance_at_b1(), f, margin)) return Pair_outcome::first_removed;
    return Pair_outcome::keep_both;
  }
  const FT fb1 = f.b1;
  if(cut_after(f, g, (std::min)((std::max)(g.b0, f.b0), g.b1), margin)) return Pair_outcome::first_removed;
  if(f.b1 == fb1 && cut_after(f, g, g.b1, margin)) return Pair_outcome::first_removed;
  const FT gb0 = g.b0;
  if(cut_before(g, f, (std::max)((std::min)(f.b1, g.b1), f.b0), margin)) return Pair_outcome::second_removed;
  if(g.b0 == gb0 && cut_before(g, f, f.b0, margin)) return Pair_outcome::second_removed;
  return Pair_outcome::keep_both;
}

inline Pair_outcome swapped(Pair_outcome o)
{
  return o == Pair_outcome::first_removed ? Pair_outcome::second_removed
       : o == Pair_outcome::second_removed ? Pair_outcome::first_removed : o;
}

// Cross-checks two windows on the same halfedge that crossed the same face,
// unless their sources are one point (closer than `near`, see are_one_point).
template <class FT, class Margin>
Pair_outcome check_window_pair(Window<FT>& a, Window<FT>& b, const Margin& margin, const FT& near)
{
  // Side by side in the same order along the edge and along the boundary
  // path (the common case): no ray crosses the other window, nothing to
  // cut, no overlap.  For windows of positive width (all that propagate)
  // this is what the tests below find, without running them.
  if((a.b1 <= b.b0 && a.k1 <= b.k0) || (b.b1 <= a.b0 && b.k1 <= a.k0)) return Pair_outcome::keep_both;
  if(are_one_point(a, b, near, margin)) return Pair_outcome::keep_both;
  Pair_outcome o = Pair_outcome::keep_both;
  if(a.k1 <= b.k0) o = check_key_ordered_pair(a, b, margin);
  else if(b.k1 <= a.k0) o = swapped(check_key_ordered_pair(b, a, margin));
  else {
    // Overlapping key ranges: only the boundary rays have known keys.
    if(a.exact0 && prune_by_boundary_ray(a.b0, a.distance_at_b0(), a.k0, b, margin)) return Pair_outcome::second_removed;
    if(a.exact1 && prune_by_boundary_ray(a.b1, a.distance_at_b1(), a.k1, b, margin)) return Pair_outcome::second_removed;
    if(b.exact0 && prune_by_boundary_ray(b.b0, b.distance_at_b0(), b.k0, a, margin)) return Pair_outcome::first_removed;
    if(b.exact1 && prune_by_boundary_ray(b.b1, b.distance_at_b1(), b.k1, a, margin)) return Pair_outcome::first_removed;
  }
  if(o != Pair_outcome::keep_both) return o;

  const FT l = (std::max)(a.b0, b.b0), r = (std::min)(a.b1, b.b1);
  if(!(l < r)) return Pair_outcome::keep_both;
  // Only a window shorter at both ends of the overlap can dominate it.
  const FT al = distance_at(a, l), bl = distance_at(b, l);
  const bool a_shorter = margin.shorter(al, bl);
  if(!a_shorter && !margin.shorter(bl, al)) return Pair_outcome::keep_both;
  const FT ar = distance_at(a, r), br = distance_at(b, r);
  if(a_shorter) return prune_by_overlap(l, r, al, ar, bl, br, a, b, margin) ? Pair_outcome::second_removed
                                                                            : Pair_outcome::keep_both;
  return prune_by_overlap(l, r, bl, br, al, ar, b, a, margin) ? Pair_outcome::first_removed
                                                              : Pair_outcome::keep_both;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_PAIRWISE_WINDOW_CHECK_H
