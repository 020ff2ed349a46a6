// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// A filtered model of the traits' Path_length_comparison: each comparison is
// evaluated in interval arithmetic, and an uncertain sign takes the safe
// branch (not shorter: keep both windows).
//
// What is uncertain is not only the rounding of the comparison itself: the
// lengths compared are computed from unfolded coordinates, several faces
// away from the input points.  A comparison exact for its (computed) inputs
// would still order two lengths that tie exactly by their rounding errors,
// and a rounding-level win at a tie can discard a window whose replacement
// no window carries (the package's first bug).  So every length enters as
// the interval of relative half-width `construction_error` around its value,
// and only a win certain over those intervals prunes.
//
// As CGAL's filtered predicates do, a static filter in double decides first
// where the gap is wide (its bounds absorb the few roundings of the test), so
// only comparisons near the uncertainty band pay for interval arithmetic.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERVAL_PATH_LENGTH_COMPARISON_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERVAL_PATH_LENGTH_COMPARISON_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <atomic>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  A model of the `Path_length_comparison` of `SurfaceMeshVtpGeodesicTraits_3`
  that decides with `CGAL::Interval_nt` and takes the safe branch where the
  sign is uncertain.

  Every length `a` compared is taken as the interval `a (1 +- construction_error)`;
  `shorter(a, b)` holds only if every value of the first interval is below every
  value of the second.  The propagation prunes only where it holds, so a wider
  `construction_error` prunes less and costs time, never correctness (the test
  switch of the filtered model: a very wide one forces the safe branch on
  almost every near-tie).  It counts the uncertain decisions if given a counter;
  the counter is atomic, so that propagations running at once on several threads
  (`Surface_mesh_vtp_geodesic::distance_matrix()`) may share it.

  \tparam FT `double`
*/
template <class FT>
class Interval_path_length_comparison
{
  typedef Interval_nt<false> Interval;   // under a Protect_FPU_rounding, one per decision

public:
  /// \param construction_error relative bound on the error of a computed length
  /// \param uncertain if not null, incremented at every uncertain decision
  explicit Interval_path_length_comparison(double construction_error, std::atomic<std::size_t>* uncertain = nullptr)
    : m_widening(1 - construction_error, 1 + construction_error),
      m_static_low((1 - construction_error) * (1 - static_filter_error)),
      m_static_high((1 + construction_error) * (1 + static_filter_error)),
      m_uncertain(uncertain)
  {}

  /// `a` is shorter than `b`, certainly.
  bool shorter(const FT& a, const FT& b) const
  {
    if(a * m_static_high < b * m_static_low) return true;
    if(!(a * m_static_low < b * m_static_high)) return false;
    Protect_FPU_rounding<true> upward;
    return certainly_less(widened(Interval(a)), widened(Interval(b)));
  }

  /// `a + sqrt(squared)` is shorter than `b`, certainly.
  bool shorter_via(const FT& a, const FT& squared, const FT& b) const
  {
    const FT length = a + std::sqrt(squared);
    if(length * m_static_high < b * m_static_low) return true;
    if(!(length * m_static_low < b * m_static_high)) return false;
    Protect_FPU_rounding<true> upward;
    return certainly_less(widened(Interval(a) + CGAL::sqrt(Interval(squared))), widened(Interval(b)));
  }

  /// The largest gap below `b` that can still be uncertain.
  FT tie_width(const FT& b) const { return b * 2 * (m_widening.sup() - 1) * (1 + 1e-15); }

private:
  Interval widened(const Interval& x) const { return x * m_widening; }

  bool certainly_less(const Interval& x, const Interval& y) const
  {
    const Uncertain<bool> less = x < y;
    if(is_certain(less)) return get_certain(less);
    if(m_uncertain) m_uncertain->fetch_add(1, std::memory_order_relaxed);
    return false;   // the safe branch: do not prune
  }

  // Relative error of the static filter's own arithmetic (a square root, a
  // sum and a product: a few units of 2^-53), generously bounded.
  static constexpr double static_filter_error = 1e-15;

  Interval m_widening;   // [1 - construction_error, 1 + construction_error]
  double m_static_low, m_static_high;
  std::atomic<std::size_t>* m_uncertain;   // shared by the threads of a batch
};

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERVAL_PATH_LENGTH_COMPARISON_H
