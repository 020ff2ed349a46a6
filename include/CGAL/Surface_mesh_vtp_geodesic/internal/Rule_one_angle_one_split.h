// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Chen and Han's one angle one split (1990), the rule of VTP-CH with the
// ICH vertex filter (Xin and Wang 2009).
//
// Windows cross the face ABC through the halfedge AB.  The shortest path to
// the apex C through AB seen so far "occupies" the angle at C; it enters the
// face at S on AB and runs straight from S to C.  A later window w through
// AB that reaches C no shorter may not cross the segment [S, C]: where one
// of its rays crosses it, at X, the occupant's path to X is shorter than
// sigma + |p X| (its distance at C is smaller, and the triangle inequality
// bounds w's from below).  So w sends to AC only rays entering left of S and
// to BC only rays entering right of it, Rule 1's cut with the occupant for
// the list's best window.  A window entirely on one side of S keeps one child.
// The windows of a list cross the face together (the vertex-sorted engine),
// so each is cut against the occupant once the whole list has been seen:
// the list's best window may take the angle over from the earlier ones.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_ONE_SPLIT_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_ONE_SPLIT_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/One_point_sources.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_two_sides.h>

#include <utility>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Apex_occupant
{
  FT distance = internal::infinity<FT>();   // of the occupant's path to C
  FT point = FT(0);                         // S, where it enters the face
  Source_image<FT> image;                   // its source (see are_one_point)

  // The window w, which sees C as `a` describes, occupies the angle if it is shorter there.
  template <class Window>
  void occupy(const Apex_visibility<FT>& a, const Window& w)
  {
    if(a.distance < distance) { distance = a.distance; point = a.sp; image = Source_image<FT>(w); }
  }

  // Whether the rays of a window that sees C as `a` describes are to be
  // cut, and where: at the occupant's entry point, if the occupant is
  // shorter at C (and, the caller asks, its source not one point with the
  // window's, see are_one_point: `image` is kept for that).
  template <class Comparison>
  std::pair<bool, FT> barrier(const Apex_visibility<FT>& a, const Comparison& comparison) const
  {
    return std::make_pair(comparison.shorter(distance, a.distance), point);
  }
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RULE_ONE_ANGLE_ONE_SPLIT_H
