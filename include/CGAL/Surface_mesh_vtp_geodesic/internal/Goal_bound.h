// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The pruning of a search between two points (Surazhsky et al. 2005,
// Section 5, inequality 5.1).  A point p lies on a shortest path from the
// source to the goal only if D(p) + L(p) <= U, where D is the distance from
// the source, L a lower bound of the distance from p to the goal and U an
// upper bound of the distance between the two.  A window none of whose
// points can meet it carries no such path and is dropped; so is a vertex
// distance that does not meet it.  Both are lengths of real paths, so
// nothing on a shortest path to the goal is ever dropped.
//
// L is given at the vertices.  Along an edge AB it extends by the triangle
// inequality (the edge is a path on the surface): at distance x from A,
//   L(x) = max(L(A) - x, L(B) - (|AB| - x)).
// Along a window D(x) - x never increases and D(x) + x never decreases, so
// the smallest D(x) + L(x) over [b0, b1] is at the point where the two lines
// of L cross, clamped to the interval: one square root per window.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_GOAL_BOUND_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_GOAL_BOUND_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Goal_bound
{
  std::vector<FT> lower_bound;                  // L at each vertex, finite and >= 0
  FT upper_bound = internal::infinity<FT>();    // U, with room for rounding

  // Whether a path of length d to the vertex v may go on to the goal in time.
  bool admits(Index v, const FT& d) const { return !(d + lower_bound[v] > upper_bound); }

  // Whether some point of w, on a halfedge from vertex a (at x = xa in its
  // frame) to vertex b (at x = xb), may lie on a shortest path to the goal.
  bool admits(const Window<FT>& w, Index a, Index b, const FT& xa, const FT& xb) const
  {
    const FT la = lower_bound[a], lb = lower_bound[b];
    const FT c = (std::min)((std::max)((la - lb + xa + xb) / FT(2), w.b0), w.b1);
    const FT dx = c - w.px;
    const FT d = w.sigma + CGAL::sqrt(dx * dx + w.py * w.py);
    return !(d + (std::max)(la - (c - xa), lb - (xb - c)) > upper_bound);
  }
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_GOAL_BOUND_H
