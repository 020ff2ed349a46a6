// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Whether the sources of two windows are one point to the engine: closer
// than `near`, their sigmas no further apart than they are (one reached from
// the other), as a vertex that emits beside a source (see
// Window_propagation::let_an_end_beside_the_source_emit), or one source
// unfolded along two ways that disagree by rounding.
//
// Near slivers the unfoldings of a source on either side of a vertex, or
// through a face of near-zero area, disagree by ulps of the longest edge
// crossed, not of the edge compared on; that turns the source's directions
// there by a wide angle.  Which of two such windows is shorter is then
// decided by rounding, and the rays one would take from the other (by
// trimming, Rule 1's cut at the separating point, Chen and Han's barrier or
// the pairwise checks) may carry the only path.  fuzz_flat_slivers found
// two: a vertex emitting beside the source, trimmed where the source's
// windows were shorter by 2e-13, and a Rule 1 cut at an image of the source
// 1e-16 from the window's own, which left a vertex 0.55 away 1.8e-11 too
// far.  So such windows do not prune each other; where they overlap they
// carry nearly the same paths, so little is kept twice.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ONE_POINT_SOURCES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ONE_POINT_SOURCES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/number_type_basic.h>   // CGAL::sqrt and CGAL::abs of the basic number types
#include <CGAL/number_utils.h>

#include <algorithm>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// Where the paths of a window come from, in its frame: what are_one_point compares.
template <class FT>
struct Source_image
{
  FT px = FT(0), py = FT(0), sigma = FT(0);
  Source_image() {}
  template <class Window>
  explicit Source_image(const Window& w) : px(w.px), py(w.py), sigma(w.sigma) {}
};

// A and B are windows or Source_image, in one frame.
template <class A, class B, class FT, class Comparison>
bool are_one_point(const A& a, const B& b, const FT& near, const Comparison& comparison)
{
  const FT dx = a.px - b.px, dy = a.py - b.py;
  const FT squared = dx * dx + dy * dy;
  if(!(squared <= near * near)) return false;
  const FT apart = CGAL::abs(a.sigma - b.sigma);
  return !(apart > CGAL::sqrt(squared) + comparison.tie_width((std::max)(a.sigma, b.sigma)));
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ONE_POINT_SOURCES_H
