// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Rule 1 of Qin et al. 2016, "one angle two sides" (Section 4.1, Prop. 4.1).
//
// A window list on edge AB is about to cross triangle ABC.  Each window w sees
// the apex C through its separating point sp(w), the point of [b0, b1]
// nearest to the line from its pseudo-source to C; the list's distance to C
// is the minimum over w of sigma + |p sp| + |sp C|, reached by w_s, and the
// list's separating point is S = sp(w_s).
//
// A ray of any window that enters at x < S and leaves through BC crosses the
// segment [S, C], where w_s is at least as short (its path to C runs along
// that segment and is no longer than any path through w); symmetrically for
// x > S and AC.  So every window propagates to AC only the rays entering at
// x <= min(t, S) and to BC only those entering at x >= max(t, S), t being
// where the line from p to C crosses AB.  This is Prop. 4.1 with the cut made
// at S itself, which keeps it valid when windows of the list overlap.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_TWO_SIDES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_TWO_SIDES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Apex_visibility
{
  FT t;          // where the line from the pseudo-source to C crosses AB
  FT sp;         // separating point: t clamped to [b0, b1]
  FT distance;   // sigma + |p sp| + |sp C|
};

// \pre w.py < 0 <= cy
template <class FT>
Apex_visibility<FT> apex_visibility(const Window<FT>& w, const FT& cx, const FT& cy)
{
  Apex_visibility<FT> a;
  a.t = w.px + (cx - w.px) * (-w.py) / (cy - w.py);
  if(a.t <= w.b0) {
    const FT dx = cx - w.b0;
    a.sp = w.b0;
    a.distance = w.distance_at_b0() + CGAL::sqrt(dx * dx + cy * cy);
  } else if(a.t >= w.b1) {
    const FT dx = cx - w.b1;
    a.sp = w.b1;
    a.distance = w.distance_at_b1() + CGAL::sqrt(dx * dx + cy * cy);
  } else {
    const FT dx = cx - w.px, dy = cy - w.py;
    a.sp = a.t;
    a.distance = w.sigma + CGAL::sqrt(dx * dx + dy * dy);
  }
  return a;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_TWO_SIDES_H
