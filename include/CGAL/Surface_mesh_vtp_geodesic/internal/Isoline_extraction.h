// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Level sets of the exact distance field (Surface_distance_field.h), not of
// a linear interpolation of vertex values.  Each face is split into n x n
// sub-triangles; the field is evaluated at their corners, marching
// triangles finds the sub-edges the level crosses, and the crossing point
// on each is found by bisection of the exact field, so every point of an
// isoline lies on the level set up to rounding.  Between two points the
// polyline is a chord of the level curve.  Values on mesh edges and
// crossings on mesh edges are shared by the two faces of the edge, so the
// polylines run on across faces.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ISOLINE_EXTRACTION_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ISOLINE_EXTRACTION_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Surface_distance_field.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// A point of face `face` given by barycentric coordinates.
template <class FT>
struct Surface_point
{
  Index face;
  std::array<FT, 3> barycentric;
};

template <class FT>
class Isoline_extraction
{
  typedef std::array<FT, 3> Barycentric;
  typedef Surface_point<FT> Point;
  typedef std::array<std::array<int, 2>, 3> Sub_triangle;   // three grid points (i, j)

public:
  // Bisection steps for each crossing: enough to reach the last bit.
  static const int bisection_steps = 60;

  Isoline_extraction(const Surface_distance_field<FT>& field, int subdivisions)
    : m_field(field), m_mesh(field.mesh()), m_n((std::max)(1, subdivisions))
  {}

  // Polylines of every level, in the order of `levels`; a closed polyline
  // repeats its first point at the end.
  std::vector<std::vector<std::vector<Point> > > run(const std::vector<FT>& levels)
  {
    const std::size_t nl = levels.size();
    m_points.assign(nl, std::vector<Point>());
    m_segments.assign(nl, std::vector<std::pair<Index, Index> >());
    m_edge_crossings.assign(nl, std::unordered_map<std::uint64_t, Index>());
    m_edge_values.assign(m_mesh.origin.size() * (m_n - 1), quiet_nan<FT>());

    const int g = grid_size();
    std::vector<FT> value(g);
    std::vector<Index> local(g * g);   // crossing ids of the sub-edges inside the face, by grid pair
    for(Index f = 0; f < static_cast<Index>(m_mesh.number_of_faces); ++f) {
      if(is_zero_area_face(m_mesh, f)) continue;   // no area to cross
      for(int i = 0; i <= m_n; ++i)
        for(int j = 0; i + j <= m_n; ++j) value[grid(i, j)] = grid_value(f, i, j);
      for(std::size_t l = 0; l < nl; ++l) {
        std::fill(local.begin(), local.end(), null_index);
        march_face(f, value, levels[l], l, local);
      }
    }

    std::vector<std::vector<std::vector<Point> > > polylines(nl);
    for(std::size_t l = 0; l < nl; ++l) chain(l, polylines[l]);
    return polylines;
  }

private:
  int grid_size() const { return (m_n + 1) * (m_n + 2) / 2; }
  // Grid point (i, j): weight i/n on corner 1, j/n on corner 2.
  int grid(int i, int j) const { return i * (m_n + 1) - i * (i - 1) / 2 + j; }

  Barycentric barycentric(int i, int j) const
  {
    const FT n = FT(m_n);
    return Barycentric{FT(m_n - i - j) / n, FT(i) / n, FT(j) / n};
  }

  // Grid point (i, j) on edge k of face f (corner k to corner k+1), at step
  // s from corner k, is step s' of the edge's canonical halfedge (the
  // smaller of the two), which both faces of the edge agree on.
  int canonical_step(Index f, int k, int s, Index& key_halfedge) const
  {
    const Index h = 3 * f + k, o = m_mesh.opposite_halfedge[h];
    key_halfedge = h;
    if(o != null_index && o < h) { key_halfedge = o; return m_n - s; }
    return s;
  }

  // The edge of the face (if any) holding every given grid point.
  template <std::size_t N>
  int common_edge(const std::array<std::array<int, 2>, N>& points) const
  {
    for(int k = 0; k < 3; ++k) {
      bool on = true;
      for(const std::array<int, 2>& p : points) on = on && weight(p, (k + 2) % 3, m_n) == 0;
      if(on) return k;
    }
    return -1;
  }

  // The weight (in steps of 1/n) of grid point p on a corner of the face.
  static int weight(const std::array<int, 2>& p, int corner, int n)
  {
    return corner == 0 ? n - p[0] - p[1] : p[corner - 1];
  }

  FT grid_value(Index f, int i, int j)
  {
    const int w[3] = { m_n - i - j, i, j };
    for(int k = 0; k < 3; ++k) if(w[k] == m_n) return m_field.vertex_distance(m_mesh.origin[3 * f + k]);
    const std::array<std::array<int, 2>, 1> p = {{{{i, j}}}};
    const int k = common_edge(p);
    if(k >= 0) {
      Index h;
      const int s = canonical_step(f, k, w[(k + 1) % 3], h);
      FT& cached = m_edge_values[std::size_t(h) * (m_n - 1) + (s - 1)];
      if(cached != cached) cached = m_field.distance(f, barycentric(i, j));
      return cached;
    }
    return m_field.distance(f, barycentric(i, j));
  }

  void march_face(Index f, const std::vector<FT>& value, const FT& level, std::size_t l, std::vector<Index>& local)
  {
    for(int i = 0; i < m_n; ++i)
      for(int j = 0; i + j < m_n; ++j) {
        march_triangle(f, Sub_triangle{{{{i, j}}, {{i + 1, j}}, {{i, j + 1}}}}, value, level, l, local);
        if(i + j + 2 <= m_n)
          march_triangle(f, Sub_triangle{{{{i + 1, j}}, {{i + 1, j + 1}}, {{i, j + 1}}}}, value, level, l, local);
      }
  }

  void march_triangle(Index f, const Sub_triangle& t, const std::vector<FT>& value,
                      const FT& level, std::size_t l, std::vector<Index>& local)
  {
    bool below[3];
    for(int k = 0; k < 3; ++k) below[k] = value[grid(t[k][0], t[k][1])] < level;
    if(below[0] == below[1] && below[1] == below[2]) return;
    Index ends[2];
    int found = 0;
    for(int k = 0; k < 3; ++k) {
      const std::array<int, 2>& p = t[k];
      const std::array<int, 2>& q = t[(k + 1) % 3];
      if(below[k] != below[(k + 1) % 3]) ends[found++] = crossing(f, p, q, value, level, l, local);
    }
    m_segments[l].push_back(std::make_pair(ends[0], ends[1]));
  }

  // The crossing point on the sub-edge from grid point p to grid point q.
  Index crossing(Index f, const std::array<int, 2>& p, const std::array<int, 2>& q, const std::vector<FT>& value,
                 const FT& level, std::size_t l, std::vector<Index>& local)
  {
    const int gp = grid(p[0], p[1]), gq = grid(q[0], q[1]);
    Index* id = nullptr;
    std::uint64_t key = 0;
    const std::array<std::array<int, 2>, 2> ends = {{p, q}};
    const int k = common_edge(ends);
    const bool on_mesh_edge = k >= 0;
    if(on_mesh_edge) {
      Index h;
      const int sp = canonical_step(f, k, weight(p, (k + 1) % 3, m_n), h);
      const int sq = canonical_step(f, k, weight(q, (k + 1) % 3, m_n), h);
      key = std::uint64_t(h) * std::uint64_t(m_n) + std::uint64_t((std::min)(sp, sq));
      auto it = m_edge_crossings[l].find(key);
      if(it != m_edge_crossings[l].end()) return it->second;
    } else {
      id = &local[(std::min)(gp, gq) * grid_size() + (std::max)(gp, gq)];
      if(*id != null_index) return *id;
    }

    // Bisection on the exact field along the sub-edge, from its lower end.
    Barycentric lo = barycentric(p[0], p[1]), hi = barycentric(q[0], q[1]);
    if(!(value[gp] < level)) std::swap(lo, hi);
    for(int step = 0; step < bisection_steps; ++step) {
      Barycentric mid;
      for(int k = 0; k < 3; ++k) mid[k] = (lo[k] + hi[k]) / FT(2);
      if(mid == lo || mid == hi) break;
      (m_field.distance(f, mid) < level ? lo : hi) = mid;
    }
    Barycentric at;
    for(int k = 0; k < 3; ++k) at[k] = (lo[k] + hi[k]) / FT(2);
    const Index n = static_cast<Index>(m_points[l].size());
    m_points[l].push_back(Point{f, at});
    if(on_mesh_edge) m_edge_crossings[l].emplace(key, n);
    else *id = n;
    return n;
  }

  // Joins segments that share points into polylines.
  void chain(std::size_t l, std::vector<std::vector<Point> >& out) const
  {
    const std::vector<std::pair<Index, Index> >& segments = m_segments[l];
    std::vector<std::vector<Index> > incident(m_points[l].size());
    for(std::size_t s = 0; s < segments.size(); ++s) {
      incident[segments[s].first].push_back(static_cast<Index>(s));
      incident[segments[s].second].push_back(static_cast<Index>(s));
    }
    std::vector<unsigned char> used(segments.size(), 0);
    auto walk = [&](Index start) {
      std::vector<Point> line(1, m_points[l][start]);
      for(Index p = start;;) {
        Index next_segment = null_index;
        for(Index s : incident[p]) if(!used[s]) { next_segment = s; break; }
        if(next_segment == null_index) break;
        used[next_segment] = 1;
        p = segments[next_segment].first == p ? segments[next_segment].second : segments[next_segment].first;
        line.push_back(m_points[l][p]);
      }
      if(line.size() > 1) out.push_back(line);
    };
    // Open polylines first (from their ends), then the closed ones.
    for(Index p = 0; p < static_cast<Index>(incident.size()); ++p) if(incident[p].size() == 1) walk(p);
    for(Index p = 0; p < static_cast<Index>(incident.size()); ++p) walk(p);
  }

  const Surface_distance_field<FT>& m_field;
  const Compact_triangle_mesh<FT>& m_mesh;
  const int m_n;
  std::vector<FT> m_edge_values;   // field values at grid points inside mesh edges (NaN: not yet)
  std::vector<std::vector<Point> > m_points;                         // per level
  std::vector<std::vector<std::pair<Index, Index> > > m_segments;    // per level
  std::vector<std::unordered_map<std::uint64_t, Index> > m_edge_crossings;   // per level
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_ISOLINE_EXTRACTION_H
