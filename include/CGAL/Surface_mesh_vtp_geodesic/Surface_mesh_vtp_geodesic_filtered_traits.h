// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_FILTERED_TRAITS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_FILTERED_TRAITS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Interval_path_length_comparison.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_traits.h>

#include <atomic>
#include <cstddef>

namespace CGAL {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicTraitsClasses
  \cgalModels `SurfaceMeshVtpGeodesicTraits_3`

  The filtered traits class: `Surface_mesh_vtp_geodesic_traits` with every
  pruning decision taken by `Surface_mesh_vtp_geodesics_3::Interval_path_length_comparison`,
  the lengths compared being known to `relative_construction_error()`.
  Uncertain decisions keep both windows.

  \tparam K a model of `Kernel` with `K::FT` = `double`
*/
template <class K, class PruningRules = Surface_mesh_vtp_geodesics_3::Vtp_pruning,
          class SecondaryMerge = Surface_mesh_vtp_geodesics_3::Order_free_merge,
          class WavefrontManagement = Surface_mesh_vtp_geodesics_3::Vertex_sorted_management>
class Surface_mesh_vtp_geodesic_filtered_traits
  : public Surface_mesh_vtp_geodesic_traits<K, PruningRules, SecondaryMerge, WavefrontManagement>
{
  typedef Surface_mesh_vtp_geodesic_traits<K, PruningRules, SecondaryMerge, WavefrontManagement> Base;

public:
  typedef typename Base::FT FT;
  typedef Surface_mesh_vtp_geodesics_3::Interval_path_length_comparison<FT> Path_length_comparison;

  /// \param uncertain if not null, counts the uncertain decisions of every propagation (atomic:
  ///        the propagations of `Surface_mesh_vtp_geodesic::distance_matrix()` run on several threads)
  /// \param construction_error the relative error bound of a computed path length (see
  ///        `Surface_mesh_vtp_geodesics_3::Interval_path_length_comparison`); a wider one prunes
  ///        less, never wrongly
  explicit Surface_mesh_vtp_geodesic_filtered_traits(std::atomic<std::size_t>* uncertain = nullptr,
                                                     double construction_error = relative_construction_error())
    : m_uncertain(uncertain), m_construction_error(construction_error)
  {}

  Path_length_comparison path_length_comparison_object() const
  { return Path_length_comparison(m_construction_error, m_uncertain); }

  /// The default relative error bound of a computed path length: half the
  /// default margin, so that certain wins are the default model's wins.
  static double relative_construction_error() { return Base::relative_distance_tolerance() / 2; }

private:
  std::atomic<std::size_t>* m_uncertain;
  double m_construction_error;
};

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_FILTERED_TRAITS_H
