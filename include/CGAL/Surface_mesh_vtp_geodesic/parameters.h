// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The package's own named parameters.  Out of CGAL's tree they cannot join
// CGAL's central list, so they must come first in a chain; among themselves
// they chain in any order:
//   Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(d).stop_vertices(targets)

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

namespace internal_np {
enum maximum_distance_t { maximum_distance };
enum stop_vertices_t { stop_vertices };
enum record_windows_t { record_windows };
enum approximation_t { approximation };
enum approximation_local_share_t { approximation_local_share };
enum number_of_threads_t { number_of_threads };
enum nearest_sources_t { nearest_sources };
enum progress_t { progress };
} // namespace internal_np

// CGAL's parameter pack, plus member functions for the parameters above.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  typedef Named_function_parameters<T, Tag, Base> self;
  using Cgal_parameters::Cgal_parameters;

  template <class FT>
  Named_function_parameters<FT, internal_np::maximum_distance_t, self> maximum_distance(const FT& d) const
  { return Named_function_parameters<FT, internal_np::maximum_distance_t, self>(d, *this); }

  template <class VertexRange>
  Named_function_parameters<VertexRange, internal_np::stop_vertices_t, self> stop_vertices(const VertexRange& r) const
  { return Named_function_parameters<VertexRange, internal_np::stop_vertices_t, self>(r, *this); }

  Named_function_parameters<bool, internal_np::record_windows_t, self> record_windows(bool b) const
  { return Named_function_parameters<bool, internal_np::record_windows_t, self>(b, *this); }

  Named_function_parameters<double, internal_np::approximation_t, self> approximation(double epsilon_rel) const
  { return Named_function_parameters<double, internal_np::approximation_t, self>(epsilon_rel, *this); }

  Named_function_parameters<double, internal_np::approximation_local_share_t, self> approximation_local_share(double share) const
  { return Named_function_parameters<double, internal_np::approximation_local_share_t, self>(share, *this); }

  Named_function_parameters<std::size_t, internal_np::number_of_threads_t, self> number_of_threads(std::size_t n) const
  { return Named_function_parameters<std::size_t, internal_np::number_of_threads_t, self>(n, *this); }

  Named_function_parameters<bool, internal_np::nearest_sources_t, self> nearest_sources(bool b) const
  { return Named_function_parameters<bool, internal_np::nearest_sources_t, self>(b, *this); }

  template <class Callback>
  Named_function_parameters<Callback, internal_np::progress_t, self> progress(const Callback& f) const
  { return Named_function_parameters<Callback, internal_np::progress_t, self>(f, *this); }
};

namespace parameters {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  Stops the wavefront at geodesic radius `d` from the sources: vertices
  farther than `d` get `+infinity`, vertices within `d` their exact distance.
*/
template <class FT>
Named_function_parameters<FT, internal_np::maximum_distance_t>
maximum_distance(const FT& d)
{
  return Named_function_parameters<FT, internal_np::maximum_distance_t>(d);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  Stops the propagation as soon as the distance of every vertex of `range`
  is final.  Vertices whose distance is not final then get `+infinity`:
  every finite distance is exact.
*/
template <class VertexRange>
Named_function_parameters<VertexRange, internal_np::stop_vertices_t>
stop_vertices(const VertexRange& range)
{
  return Named_function_parameters<VertexRange, internal_np::stop_vertices_t>(range);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  `record_windows(false)` keeps only the vertex distances: less memory and a
  little less time, but no queries at surface points, no shortest paths and
  no isolines after that propagation.  Default: `true`.
*/
inline Named_function_parameters<bool, internal_np::record_windows_t>
record_windows(bool b)
{
  return Named_function_parameters<bool, internal_np::record_windows_t>(b);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  The approximation algorithm of Surazhsky et al. (2005, Section 4):
  adjacent windows on an edge are merged before they are propagated while
  the accumulated error stays within `epsilon_rel` times the distance.
  Every vertex distance `D~` then satisfies `D~ <= D` and
  `D - D~ <= epsilon_rel * D~` (up to rounding), where `D` is the exact
  distance.  `0` (the default) is the exact algorithm.
*/
inline Named_function_parameters<double, internal_np::approximation_t>
approximation(double epsilon_rel)
{
  return Named_function_parameters<double, internal_np::approximation_t>(epsilon_rel);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  The number of threads `Surface_mesh_vtp_geodesic::distance_matrix()` runs
  fields on; 0 (the default) is every core.  Without TBB (`CGAL_LINKED_WITH_TBB`
  undefined) the fields run one after the other on the calling thread.
*/
inline Named_function_parameters<std::size_t, internal_np::number_of_threads_t>
number_of_threads(std::size_t n)
{
  return Named_function_parameters<std::size_t, internal_np::number_of_threads_t>(n);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  The share of `approximation(epsilon_rel)` one merge may use (the paper's
  local error bound, which leaves room for merges far from the sources).
  Default: `0.1`.
*/
inline Named_function_parameters<double, internal_np::approximation_local_share_t>
approximation_local_share(double share)
{
  return Named_function_parameters<double, internal_np::approximation_local_share_t>(share);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  `nearest_sources(true)`: `Surface_mesh_vtp_geodesic::distance_matrix()` also
  gives, for each field and vertex, the position of the nearest source in the
  field.  Default: `false`.
*/
inline Named_function_parameters<bool, internal_np::nearest_sources_t>
nearest_sources(bool b)
{
  return Named_function_parameters<bool, internal_np::nearest_sources_t>(b);
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  `Surface_mesh_vtp_geodesic::distance_matrix()` calls `f(done, total)`
  (two `std::size_t`) after each field: one call at a time, from whichever
  thread finished it, with `done` increasing to `total`.
*/
template <class Callback>
Named_function_parameters<Callback, internal_np::progress_t>
progress(const Callback& f)
{
  return Named_function_parameters<Callback, internal_np::progress_t>(f);
}

} // namespace parameters
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_PARAMETERS_H
