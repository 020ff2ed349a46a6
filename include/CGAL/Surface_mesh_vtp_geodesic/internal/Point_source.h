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

// The barycentric coordinates of the corner of face h / 3 where h starts.
template <class FT>
std::array<FT, 3> corner_barycentric(Index h)
{
  std::array<FT, 3> b{{FT(0), FT(0), FT(0)}};   // FT() is NaN for Gmpfr
  b[h % 3] = FT(1);
  return b;
}

// A point of face f in the frame of its halfedge h = 3f + i: corner i at
// the origin, corner i+1 at (length, 0), corner i+2 at the apex.
template <class FT>
void point_in_halfedge_frame(const Compact_triangle_mesh<FT>& mesh, Index h,
                             const std::array<FT, 3>& b, FT& x, FT& y)
{
  const int i = h % 3;
  const FT& bb = b[(i + 1) % 3];
  const FT& bc = b[(i + 2) % 3];
  x = bb * mesh.length[h] + bc * mesh.apex_x[h];
  y = bc * mesh.apex_y[h];
}

// As in the pseudo-source classification: a face with a zero apex height
// (a zero-length edge has the other two along one line).
template <class FT>
bool is_zero_area_face(const Compact_triangle_mesh<FT>& mesh, Index f)
{
  return !(mesh.apex_y[3 * f] > FT(0)) || !(mesh.apex_y[3 * f + 1] > FT(0)) || !(mesh.apex_y[3 * f + 2] > FT(0));
}

// Calls fn(face, barycentric) for every face a point of face f lies in: f,
// the face across the edge it lies on, and, where a face has zero area (its
// points lie on its edges' common line), the faces across each edge whose
// segment holds the point, on through zero-area faces.  A path from or to
// the point may leave through any of them.
template <class FT, class Function>
void for_each_face_holding(const Compact_triangle_mesh<FT>& mesh, Index f, const std::array<FT, 3>& b, Function fn)
{
  std::vector<std::pair<Index, std::array<FT, 3> > > faces(1, std::make_pair(f, b));
  for(std::size_t k = 0; k < faces.size(); ++k) {
    const Index g = faces[k].first;
    const std::array<FT, 3> bg = faces[k].second;
    fn(g, bg);
    const bool flat = is_zero_area_face(mesh, g);
    if(!flat && k > 0) continue;   // entered through the edge holding the point
    for(int i = 0; i < 3; ++i) {
      const Index h = 3 * g + i, o = mesh.opposite_halfedge[h];
      if(o == null_index) continue;
      FT t;   // the point's parameter along h, if it lies on h
      if(!flat) {
        if(bg[(i + 2) % 3] != FT(0)) continue;
        t = bg[(i + 1) % 3];
      } else {
        if(!(mesh.length[h] > FT(0))) continue;
        FT x, y;
        point_in_halfedge_frame(mesh, h, bg, x, y);
        t = x / mesh.length[h];
        if(t < FT(0) || t > FT(1)) continue;
      }
      const Index n = face_of(o);
      bool seen = false;
      for(const auto& e : faces) seen = seen || e.first == n;
      if(seen) continue;
      const int j = o % 3;   // o runs from the end of h to its origin
      std::array<FT, 3> bn;
      bn[j] = t;
      bn[(j + 1) % 3] = FT(1) - t;
      bn[(j + 2) % 3] = FT(0);
      faces.push_back(std::make_pair(n, bn));
    }
  }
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
