// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Checking with vertices (Qin et al. 2016, Case 12 of Fig. 3; the filter of
// the ICH algorithm of Xin and Wang 2009).

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_CHECKING_WITH_VERTICES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_CHECKING_WITH_VERTICES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Distance_margin.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

/*
  Checking with vertices (Case 12, the ICH filter of Xin and Wang 2009), for a
  window on an output edge from S (x = s) to E (x = e).  A vertex whose
  current distance is a real path length dominates the window if
    D(S) + b1 - s < w(b1)     (then D(S) + x - s < w(x) on [b0, b1]),
    D(E) + e - b0 < w(b0),
  or, for the far vertex T of the input edge (every ray of the window crosses
  the segment from T to the window's end next to the vertex the input and
  output edges share), D(T) + |T b| < w(b) at that end b.
*/
template <class FT, class Margin>
bool is_dominated_by_vertices(const Window<FT>& w, const FT& start_x, const FT& end_x,
                              const FT& d_start, const FT& d_end,
                              const FT& d_far, const FT& far_x, const FT& far_y,
                              bool far_checks_b0, const Margin& margin)
{
  if(margin.shorter(d_start + (w.b1 - start_x), w.distance_at_b1())) return true;
  if(margin.shorter(d_end + (end_x - w.b0), w.distance_at_b0())) return true;
  const FT b = far_checks_b0 ? w.b0 : w.b1;
  const FT dx = far_x - b;
  const FT fb = far_checks_b0 ? w.distance_at_b0() : w.distance_at_b1();
  return margin.shorter_via(d_far, dx * dx + far_y * far_y, fb);   // d_far + |T b| < fb
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_CHECKING_WITH_VERTICES_H
