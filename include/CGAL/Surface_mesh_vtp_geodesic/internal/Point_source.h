// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// A source anywhere on the surface: a vertex, or a point of a face given by
// barycentric coordinates, snapped to an edge or a vertex when it lies there
// up to rounding (CGAL issue 9646: a vertex given as a face location must be
// that vertex).

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_SOURCE_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_SOURCE_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// Barycentric coordinate k of a face refers to its corner k, the origin of
// halfedge 3f + k (as in Polygon_mesh_processing::Face_location: source and
// target of halfedge(f), then the target of the next halfedge).
template <class FT>
struct Point_source
{
  Index vertex = null_index;          // a vertex source, or null_index
  Index face = null_index;            // otherwise: the face, and the point's
  std::array<FT, 3> barycentric{};    // coordinates (one is 0 on an edge)

  bool is_vertex() const { return vertex != null_index; }
  bool operator==(const Point_source& o) const
  {
    return is_vertex() ? vertex == o.vertex : (face == o.face && barycentric == o.barycentric);
  }
};

// Coordinates farther than this from [0, 1], or summing to farther than this
// from 1, are an error, not a point of the face.
inline double barycentric_validation_tolerance() { return 1e-9; }

// Checks, normalizes and snaps the coordinates of a point of face f: a
// coordinate below `snapping_tolerance` becomes 0, so a point on an edge or
// at a vertex up to rounding is exactly there.
template <class FT>
Point_source<FT> make_point_source(const Compact_triangle_mesh<FT>& mesh, Index f,
                                   std::array<FT, 3> b, double snapping_tolerance)
{
  if(f < 0 || f >= static_cast<Index>(mesh.number_of_faces))
    throw std::invalid_argument("Surface_mesh_vtp_geodesic: the face of a location is not a face of the mesh");
  const double tolerance = barycentric_validation_tolerance();
  FT sum = FT(0);
  for(FT& c : b) {
    if(!(c >= FT(-tolerance)) || !(c <= FT(1 + tolerance)))   // also rejects NaN
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: a barycentric coordinate lies outside [0, 1]");
    sum += c;
  }
  if(!(std::abs(CGAL::to_double(sum) - 1.) <= tolerance))
    throw std::invalid_argument("Surface_mesh_vtp_geodesic: barycentric coordinates must sum to 1");
  for(int pass = 0; pass < 2; ++pass) {   // snapping changes the sum: normalize again
    sum = FT(0);
    for(FT& c : b) {
      if(!(c > FT(snapping_tolerance))) c = FT(0);
      sum += c;
    }
    for(FT& c : b) c /= sum;
  }
  Point_source<FT> s;
  for(int k = 0; k < 3; ++k)
    if(b[k] == FT(1)) { s.vertex = mesh.origin[3 * f + k]; return s; }
  s.face = f;
  s.barycentric = b;
  return s;
}

template <class FT, class Function>
void for_each_face_of(const Compact_triangle_mesh<FT>& mesh, const Point_source<FT>& s, Function fn)
{
  if(!s.is_vertex()) for_each_face_holding(mesh, s.face, s.barycentric, fn);
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_POINT_SOURCE_H
