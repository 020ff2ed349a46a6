// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Step 1 of the point-to-point search (Surazhsky et al. 2005, Section 5):
// the length of a shortest path along edges between two points of the
// surface, an upper bound of their geodesic distance.  A point inside a face
// reaches the corners of the faces it lies in straight; two points of one
// face also reach each other straight.  The search is bidirectional: one
// Dijkstra from each end, the side with the smaller key first, until the
// two smallest keys sum to no less than the best meeting found.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_PATH_BOUND_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_PATH_BOUND_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// Calls fn(vertex, straight distance) for the vertex p is, or for the corners
// of every face p lies in.
template <class FT, class Function>
void for_each_corner_reached(const Compact_triangle_mesh<FT>& mesh, const Point_source<FT>& p, Function fn)
{
  if(p.is_vertex()) { fn(p.vertex, FT(0)); return; }
  for_each_face_of(mesh, p, [&](Index f, const std::array<FT, 3>& b) {
    for(Index h = 3 * f; h < 3 * f + 3; ++h) fn(mesh.origin[h], distance_to_origin(mesh, h, b));
  });
}

// +infinity if no path joins the two points.
template <class FT>
FT edge_path_length(const Compact_triangle_mesh<FT>& mesh, const Point_source<FT>& s, const Point_source<FT>& t)
{
  typedef std::pair<FT, Index> Entry;
  typedef std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > Queue;
  const FT inf = internal::infinity<FT>();
  FT best = inf;

  // Straight across a face holding both points.
  if(!s.is_vertex() && !t.is_vertex())
    for_each_face_of(mesh, s, [&](Index f, const std::array<FT, 3>& bs) {
      for_each_face_of(mesh, t, [&](Index g, const std::array<FT, 3>& bt) {
        if(f != g) return;
        FT xs, ys, xt, yt;
        point_in_halfedge_frame(mesh, 3 * f, bs, xs, ys);
        point_in_halfedge_frame(mesh, 3 * f, bt, xt, yt);
        best = (std::min)(best, CGAL::sqrt((xs - xt) * (xs - xt) + (ys - yt) * (ys - yt)));
      });
    });

  std::array<std::vector<FT>, 2> distance;
  std::array<std::vector<unsigned char>, 2> settled;
  std::array<Queue, 2> queue;
  for(int side = 0; side < 2; ++side) {
    distance[side].assign(mesh.number_of_vertices, inf);
    settled[side].assign(mesh.number_of_vertices, 0);
  }
  auto reach = [&](int side, Index v, const FT& d) {
    if(!(d < distance[side][v])) return;
    distance[side][v] = d;
    queue[side].push(Entry(d, v));
    best = (std::min)(best, d + distance[1 - side][v]);
  };
  for_each_corner_reached(mesh, s, [&](Index v, const FT& d) { reach(0, v, d); });
  for_each_corner_reached(mesh, t, [&](Index v, const FT& d) { reach(1, v, d); });

  auto smallest_key = [&](int side) {
    Queue& q = queue[side];
    while(!q.empty() && (settled[side][q.top().second] || q.top().first > distance[side][q.top().second])) q.pop();
    return q.empty() ? inf : q.top().first;
  };
  for(;;) {
    const FT k0 = smallest_key(0), k1 = smallest_key(1);
    if(!(k0 + k1 < best)) break;   // also when both sides are exhausted
    const int side = k0 <= k1 ? 0 : 1;
    const Index v = queue[side].top().second;
    queue[side].pop();
    settled[side][v] = 1;
    const FT dv = distance[side][v];
    for(Index c = mesh.corner_begin[v]; c < mesh.corner_begin[v + 1]; ++c) {
      const Index hv = mesh.corners[c];          // v -> a
      const Index hb = next_halfedge(next_halfedge(hv));   // b -> v
      reach(side, mesh.origin[next_halfedge(hv)], dv + mesh.length[hv]);
      reach(side, mesh.origin[hb], dv + mesh.length[hb]);
    }
  }
  return best;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_PATH_BOUND_H
