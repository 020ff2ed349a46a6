// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Infinity and precision of the traits' FT: a floating-point number type
// with a square root, built in (double, long double) or not (CGAL::Gmpfr,
// for which std::numeric_limits says nothing).

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_NUMBER_TYPE_LIMITS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_NUMBER_TYPE_LIMITS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/number_utils.h>

#include <cfloat>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// +infinity: unreachable vertices, unbounded propagations.
template <class FT>
FT infinity()
{
  if(std::numeric_limits<FT>::has_infinity) return std::numeric_limits<FT>::infinity();
  return FT(std::numeric_limits<double>::infinity());   // a multiprecision float holds it too
}

template <class FT>
FT quiet_nan()
{
  if(std::numeric_limits<FT>::has_quiet_NaN) return std::numeric_limits<FT>::quiet_NaN();
  return FT(std::numeric_limits<double>::quiet_NaN());
}

// The machine epsilon of FT relative to double's: 1 for double, 2^-11 for
// the x87 long double, 2^-459 for Gmpfr at 512 bits.  The tolerances, set for
// double, scale with it, so that a more precise FT is also more accurate.
template <class FT>
double relative_precision()
{
  if(std::numeric_limits<FT>::is_specialized)
    return CGAL::to_double(std::numeric_limits<FT>::epsilon()) / DBL_EPSILON;
  const FT one(1);
  FT epsilon(1);
  while(one + epsilon / FT(2) != one && epsilon > FT(0)) epsilon /= FT(2);
  return CGAL::to_double(epsilon) / DBL_EPSILON;
}

// The shortest length whose square is a normal number of FT, as a double (0
// for a type whose exponent range is wider than double's: it squares any
// length of double coordinates).
template <class FT>
double shortest_length_with_a_normal_square()
{
  if(!std::numeric_limits<FT>::is_specialized) return 0;
  return std::ldexp(1., (std::numeric_limits<FT>::min_exponent - 1) / 2);   // min normal = 2^(min_exponent - 1)
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_NUMBER_TYPE_LIMITS_H
