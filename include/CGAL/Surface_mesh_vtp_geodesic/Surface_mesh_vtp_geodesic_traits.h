// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_TRAITS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_TRAITS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/pruning_rules.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Distance_margin.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/// The planar layout of a triangle ABC in the frame of its edge AB:
/// A = (0,0), B = (length,0), C = (apex_x, apex_y) with apex_y >= 0.
template <class FT>
struct Triangle_layout_2
{
  FT length;
  FT apex_x;
  FT apex_y;
};

/// Lays out a 3D triangle in the frame of its first edge, scaled by `scale`
/// (a power of two, so exactly: the propagation works on a copy of the mesh
/// normalized to unit size, whose squares neither overflow nor underflow
/// whatever the scale of the input).  Uses the dot and cross products of the
/// edge vectors, which stay accurate for needle triangles (the law of
/// cosines does not).
template <class K>
class Compute_triangle_layout_2
{
public:
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef Triangle_layout_2<FT> result_type;

  explicit Compute_triangle_layout_2(const K& k = K()) : m_kernel(k) {}

  result_type operator()(const Point_3& a, const Point_3& b, const Point_3& c, const FT& scale = FT(1)) const
  {
    typename K::Construct_vector_3 vector = m_kernel.construct_vector_3_object();
    typename K::Construct_scaled_vector_3 scaled = m_kernel.construct_scaled_vector_3_object();
    typename K::Construct_difference_of_vectors_3 difference = m_kernel.construct_difference_of_vectors_3_object();
    typename K::Compute_scalar_product_3 dot = m_kernel.compute_scalar_product_3_object();
    typename K::Construct_cross_product_vector_3 cross = m_kernel.construct_cross_product_vector_3_object();
    typename K::Compute_squared_length_3 squared_length = m_kernel.compute_squared_length_3_object();

    // The points are scaled before they are subtracted: the difference of
    // two huge coordinates may overflow, their scaled copies do not.
    const typename K::Vector_3 pa = scaled(vector(ORIGIN, a), scale), pb = scaled(vector(ORIGIN, b), scale),
                               pc = scaled(vector(ORIGIN, c), scale);
    // The triangle's own size, as a power of two, scales its edge vectors to
    // unit size, exactly: the squares and cross products of a triangle far
    // smaller than the mesh would otherwise lose digits to underflow.
    const FT size = largest_power_of_two_below(extent(difference(pb, pa), difference(pc, pa)));
    const typename K::Vector_3 ab = scaled(difference(pb, pa), FT(1) / size), ac = scaled(difference(pc, pa), FT(1) / size),
                               bc = scaled(difference(pc, pb), FT(1) / size);
    result_type l;
    l.length = CGAL::sqrt(squared_length(ab));
    if(l.length > FT(0)) {
      l.apex_x = dot(ab, ac) / l.length;
      // Twice the area, from the corner opposite the longest edge: the error
      // of a cross product is that of the product of its edges' lengths, the
      // smallest there.  From the tip of a needle, the area is lost.
      const FT sab = squared_length(ab), sbc = squared_length(bc), sca = squared_length(ac);
      const typename K::Vector_3 n = sab >= sbc && sab >= sca ? cross(ac, bc) : sbc >= sca ? cross(ab, ac) : cross(ab, bc);
      l.apex_y = CGAL::sqrt(squared_length(n)) / l.length;
    } else {
      // A zero-length edge: nothing crosses it; keep C at its distance from A.
      l.apex_x = FT(0);
      l.apex_y = CGAL::sqrt(squared_length(ac));
    }
    l.length *= size;
    l.apex_x *= size;
    l.apex_y *= size;
    return l;
  }

private:
  static double extent(const typename K::Vector_3& ab, const typename K::Vector_3& ac)
  {
    double m = 0;
    for(int i = 0; i < 3; ++i)
      m = (std::max)(m, (std::max)(std::abs(CGAL::to_double(ab[i])), std::abs(CGAL::to_double(ac[i]))));
    return m;
  }

  // 2^e <= m < 2^(e+1), e clamped so that 2^e and 2^-e are normal doubles;
  // 1 for 0 (three corners at one point).
  static FT largest_power_of_two_below(double m)
  {
    if(!(m > 0) || !std::isfinite(m)) return FT(1);
    int e;
    std::frexp(m, &e);   // m in [2^(e-1), 2^e)
    return FT(std::ldexp(1., (std::min)((std::max)(e - 1, -1000), 1000)));
  }

  K m_kernel;
};

} // namespace Surface_mesh_vtp_geodesics_3

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  \cgalModels `SurfaceMeshVtpGeodesicTraits_3`

  The default traits class of `CGAL::Surface_mesh_vtp_geodesic`.  It derives
  from the kernel `K` and adds the package's functors and tolerances.
  `K::FT` must be a floating-point number type with `CGAL::sqrt`: `double`
  (`Exact_predicates_inexact_constructions_kernel`, `Simple_cartesian<double>`),
  `long double` or `CGAL::Gmpfr`.  The length and distance tolerances are set
  for `double` and scale with the precision of `FT`.

  \tparam K a model of `Kernel`
  \tparam PruningRules the rule set tag; `Surface_mesh_vtp_geodesics_3::Vtp_pruning` by default
  \tparam SecondaryMerge the secondary merger tag; `Surface_mesh_vtp_geodesics_3::Order_free_merge` by default
  \tparam WavefrontManagement the wavefront management tag;
          `Surface_mesh_vtp_geodesics_3::Vertex_sorted_management` by default
*/
template <class K, class PruningRules = Surface_mesh_vtp_geodesics_3::Vtp_pruning,
          class SecondaryMerge = Surface_mesh_vtp_geodesics_3::Order_free_merge,
          class WavefrontManagement = Surface_mesh_vtp_geodesics_3::Vertex_sorted_management>
class Surface_mesh_vtp_geodesic_traits : public K
{
public:
  typedef K Kernel;
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef PruningRules Pruning_rules;
  typedef SecondaryMerge Secondary_merge;
  typedef WavefrontManagement Wavefront_management;
  typedef Surface_mesh_vtp_geodesics_3::Triangle_layout_2<FT> Triangle_layout_2;
  typedef Surface_mesh_vtp_geodesics_3::Compute_triangle_layout_2<K> Compute_triangle_layout_2;

  Surface_mesh_vtp_geodesic_traits() {}
  explicit Surface_mesh_vtp_geodesic_traits(const K& k) : K(k) {}

  Compute_triangle_layout_2 compute_triangle_layout_2_object() const
  { return Compute_triangle_layout_2(static_cast<const K&>(*this)); }

  /// The predicate every pruning decision goes through: `shorter(a, b)` is
  /// `a < b * (1 - relative_distance_tolerance())`, and `shorter_via(a, s, b)`
  /// the same for `a + sqrt(s)` and `b`.
  typedef Surface_mesh_vtp_geodesics_3::internal::Distance_margin<FT> Path_length_comparison;
  Path_length_comparison path_length_comparison_object() const
  { return Path_length_comparison(FT(relative_distance_tolerance())); }

  /// \name Tolerances
  /// All tolerances of the package, each relative to a length of the mesh.
  /// The window length and distance tolerances are given for `double` and
  /// multiplied by the machine epsilon of `FT` over that of `double`.
  /// @{

  /// A window shorter than this fraction of its edge carries a pencil of
  /// rays too thin to matter (the distance error of dropping it is of the
  /// order of the square of its width) and is not propagated.
  static double relative_window_length_tolerance() { return 1e-12 * precision(); }

  /// Two path lengths are ordered only if they differ by more than this
  /// fraction: every pruning needs a strict win, and a rounding-level win
  /// at a tie could discard a window whose replacement no window carries.
  /// Computed lengths are accurate to about 1e-15 relative.
  static double relative_distance_tolerance() { return 1e-11 * precision(); }

  /// A vertex closer than this fraction of the longest edge of a face to a
  /// source or pseudo-source of that face also emits windows: the
  /// direction of a ray from a point that close to a vertex through that
  /// vertex is known only to rounding divided by their distance, and the
  /// vertex itself carries the paths through it (a path bent there is longer
  /// than the straight one by at most the square of that error).  Set to
  /// ten times the square root of the precision.  A vertex of an edge that a
  /// window reaches, up to 1000 times as close to the window's source (1e-4
  /// of the edge), emits as well: the shadow of such a vertex, seen from the
  /// source, is placed to rounding over that distance, a gap beyond it.
  static double relative_vertex_proximity_tolerance() { return 1e-7 * std::sqrt(precision()); }

  /// An edge more than this many times longer than the shortest edge at
  /// one of its ends is measured, on both sides, from that end: a point near
  /// a vertex is then known to rounding relative to the geometry there, not
  /// to the edge's length.  Below it, each side measures from its own origin.
  static double frame_anchor_ratio() { return 64; }

  /// A source or query location whose barycentric coordinate is below this
  /// is taken to lie on the opposite edge (or at a vertex, for two): a vertex
  /// given as a face location is that vertex (CGAL issue 9646).
  static double barycentric_snapping_tolerance() { return 1e-12; }

  /// A vertex is a saddle, hence a pseudo-source, if its angle sum exceeds
  /// 2 pi by more than this (relative) amount.  Treating a saddle of excess
  /// eps as flat changes distances by O(eps^2); rounding puts the angle sum
  /// of flat vertices within 1e-15 of 2 pi.  The angle sum is computed in
  /// `double` whatever `FT` is, so this tolerance does not scale.
  static double relative_saddle_angle_tolerance() { return 1e-10; }

  bool is_saddle_angle_sum(double angle_sum) const
  {
    const double two_pi = 6.283185307179586476925286766559;
    return angle_sum > two_pi * (1 + relative_saddle_angle_tolerance());
  }
  /// @}

private:
  static double precision() { return Surface_mesh_vtp_geodesics_3::internal::relative_precision<FT>(); }
};

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_TRAITS_H
