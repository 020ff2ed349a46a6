// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The exact distance at any point of the surface, after a propagation.
//
// A shortest path to a point X of face f arrives either through an edge of
// f, carried by a window that entered f there, or from a corner of f, or
// from a source inside f.  So the distance at X is the minimum of
//   - over the windows recorded on the halfedges of f: the shortest path
//     through the window's interval, sigma + |q c| + |c X| with c the point
//     of [b0, b1] nearest to the line from the source q to X (c is where
//     that line crosses the edge when it crosses the interval, and then the
//     value is the window's own sigma + |q X|);
//   - over the corners v: D(v) + |v X|, and likewise over the vertices that
//     lie inside an edge of f, next to zero-area faces;
//   - over the sources in f: |s X|.
// Every term is the length of a path on the surface, so the minimum is never
// too short; pruning removed only rays that are not shortest beyond the
// edge, so it is not too long either.  Taking c on the interval rather than
// testing visibility closes the rounding-level gaps between adjacent windows.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SURFACE_DISTANCE_FIELD_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SURFACE_DISTANCE_FIELD_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Propagation_request.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Recorded_windows.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <limits>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// A crossing of an edge this close to a vertex on it (relative to the edge's
// length) passes through the vertex.
inline double relative_vertex_snapping_tolerance() { return 1e-12; }

// The term of the minimum that gives the distance at a point, i.e. where a
// shortest path to that point comes from.
template <class FT>
struct Distance_witness
{
  enum class Kind { none, window, vertex, source };
  Kind kind = Kind::none;
  FT value = internal::infinity<FT>();
  Index halfedge = null_index;   // window: the halfedge it entered through
  Index vertex = null_index;     // vertex: the corner of the face, or a vertex inside one of its edges
  bool zero_step = false;        // vertex: at the same point (a zero-length edge, a pinch's copy, up to rounding)
  FT crossing = FT(0);           // window: where the path crosses that halfedge, from its origin
  FT value_at_crossing = FT(0);  // window: the distance it gives there
  FT source_x = FT(0), source_y = FT(0), sigma = FT(0);   // window: its pseudo-source in the halfedge's frame, and its distance
  Index source = null_index;     // the source the path comes from
  std::array<FT, 3> source_barycentric{};   // kind == source: the source point in the face
};

template <class FT>
class Surface_distance_field
{
  typedef Compact_triangle_mesh<FT> Mesh;
  typedef Distance_witness<FT> Witness;
  typedef std::array<FT, 3> Barycentric;

public:
  Surface_distance_field(const Mesh& mesh, const Propagation_result<FT>& result,
                         const std::vector<Point_source<FT> >& sources)
    : m_mesh(mesh), m_result(result), m_sources(sources), m_is_vertex_source(mesh.number_of_vertices, 0),
      m_tie(FT(64 * DBL_EPSILON * relative_precision<FT>()))
  {
    for(std::size_t i = 0; i < sources.size(); ++i) {
      if(sources[i].is_vertex()) { m_is_vertex_source[sources[i].vertex] = 1; continue; }
      for_each_face_of(mesh, sources[i], [&](Index f, const Barycentric& b) {
        m_face_sources.push_back(std::make_tuple(f, static_cast<Index>(i), b));
      });
    }
    std::sort(m_face_sources.begin(), m_face_sources.end(),
              [](const Face_source& a, const Face_source& b) { return std::get<0>(a) < std::get<0>(b); });
    for(const FT& e : result.error_bound) if(e > FT(0)) m_approximate = true;
  }

  const Mesh& mesh() const { return m_mesh; }
  std::size_t memory_bytes() const
  {
    return m_sources.capacity() * sizeof(Point_source<FT>) + m_is_vertex_source.capacity() +
           m_face_sources.capacity() * sizeof(Face_source);
  }
  const FT& vertex_distance(Index v) const { return m_result.distance[v]; }
  bool is_vertex_source(Index v) const { return m_is_vertex_source[v] != 0; }
  // The source nearest to vertex v (at distance 0: v lies on it, a copy of
  // a vertex source or of the vertex a point source is at).
  const Point_source<FT>& nearest_source(Index v) const { return m_sources[m_result.nearest_source[v]]; }
  const FT& exact_bound() const { return m_result.exact_bound; }
  // Relative: terms this close are tied (64 ulps of FT).
  const FT& tie() const { return m_tie; }
  // Whether windows were merged (Surazhsky et al. 2005, Section 4): terms
  // are then distances to within the error bounds, not exact ones.
  bool is_approximate() const { return m_approximate; }

  // A finite distance within the bound of a bounded or targeted propagation.
  bool is_exact(const FT& d) const { return d < internal::infinity<FT>() && d <= exact_bound(); }

  // The distance at b in f, or +infinity where it is not known to be exact.
  FT distance(Index f, Barycentric b) const
  {
    const FT d = best_at_point(f, b).value;
    return is_exact(d) ? d : internal::infinity<FT>();
  }

  // The smallest term over the faces the point lies in: a point of a
  // zero-area face lies on edges of the faces around, which windows cross.
  Witness best_at_point(Index& f, Barycentric& b) const
  {
    if(!is_zero_area_face(m_mesh, f)) return best_in_face(f, b);
    Witness best;
    Index best_face = f;
    Barycentric best_b = b;
    for_each_face_holding(m_mesh, f, b, [&](Index g, const Barycentric& bg) {
      const Witness w = best_in_face(g, bg);
      if(replaces(w.value, w.zero_step, best)) { best = w; best_face = g; best_b = bg; }
    });
    f = best_face;
    b = best_b;
    return best;
  }

  // The smallest term at b in f, skipping the windows recorded on
  // `excluded_halfedge`.  With `at_vertex`, b is that vertex, a corner of f
  // or a point inside one of its edges: its own term is skipped, and so are
  // the paths through a window on a halfedge through it that cross the
  // halfedge at the vertex itself (they reach it from the face beyond, which
  // is searched in its turn).  A path that runs along such a halfedge from a
  // pseudo-source on its line (next to zero-area faces) crosses it between
  // the two, and is a term: the face beyond may be a zero-area face the
  // vertex is no corner of.  The terms of the vertices in `skipped` (those a
  // path walked through: a shortest path passes a vertex once, and two
  // vertices at one point would send the walk back and forth) are skipped
  // too.
  Witness best_in_face(Index f, const Barycentric& b, Index excluded_halfedge = null_index,
                       Index at_vertex = null_index, const std::vector<Index>& skipped = std::vector<Index>()) const
  {
    Witness best;
    for_each_term_in_face(f, b, excluded_halfedge, at_vertex, skipped, [&] { return cutoff_for(best); },
                          [&](const Witness& w) { if(replaces(w.value, w.zero_step, best)) best = w; });
    return best;
  }

  // Calls visit(w) for each term of best_in_face(f, b, ...) whose value is at
  // most cutoff() (asked again before each window term: the windows are
  // most of the terms, and a term beyond the cutoff costs one square root).
  template <class Cutoff, class Visit>
  void for_each_term_in_face(Index f, const Barycentric& b, Index excluded_halfedge, Index at_vertex,
                             const std::vector<Index>& skipped, const Cutoff& cutoff, const Visit& visit) const
  {
    auto is_skipped = [&](Index v) { return v == at_vertex || std::find(skipped.begin(), skipped.end(), v) != skipped.end(); };
    FT x[3], y[3];
    for(int i = 0; i < 3; ++i) point_in_halfedge_frame(m_mesh, 3 * f + i, b, x[i], y[i]);
    const bool flat = at_vertex != null_index && is_zero_area_face(m_mesh, f);   // every edge on the vertex's line
    for(int i = 0; i < 3; ++i) {
      const Index h = 3 * f + i, v = m_mesh.origin[h];
      if(!is_skipped(v)) {
        const FT step = distance_to_origin(m_mesh, h, b), d = m_result.distance[v] + step;
        if(d <= cutoff()) visit(vertex_term(d, v, is_zero_step(step, d)));
      }
      if(h == excluded_halfedge) continue;
      const bool through_vertex = at_vertex != null_index &&
        (flat || v == at_vertex || m_mesh.origin[next_halfedge(h)] == at_vertex || b[(i + 2) % 3] == FT(0));
      const FT at_the_vertex = FT(relative_vertex_snapping_tolerance()) * m_mesh.length[h];
      m_result.windows.for_each(h, [&](const Recorded_window<FT>& r, Index source) {
        FT c;
        const FT d = through_window(r, x[i], y[i], c);
        if(through_vertex && !(CGAL::abs(c - x[i]) > at_the_vertex)) return;
        if(d > cutoff()) return;
        // Crossing where the point is (at a copy of the vertex, at its
        // point): a zero step, as to that copy.
        const FT dx = c - x[i];
        Witness w;
        w.kind = Witness::Kind::window; w.value = d; w.halfedge = h; w.crossing = c; w.source = source;
        w.value_at_crossing = at_edge_point(r, c);
        w.source_x = r.px; w.source_y = r.py; w.sigma = r.sigma;
        w.zero_step = is_zero_step(CGAL::sqrt(dx * dx + y[i] * y[i]), d);
        visit(w);
      });
    }
    m_mesh.for_each_vertex_on_an_edge_of(f, [&](const typename Mesh::Vertex_on_edge& e) {
      if(is_skipped(e.vertex)) return;
      FT vx, vy;
      point_in_halfedge_frame(m_mesh, 3 * f, e.barycentric, vx, vy);
      const FT dx = vx - x[0], dy = vy - y[0];
      const FT step = CGAL::sqrt(dx * dx + dy * dy), d = m_result.distance[e.vertex] + step;
      if(d <= cutoff()) visit(vertex_term(d, e.vertex, is_zero_step(step, d)));
    });
    const auto range = std::equal_range(m_face_sources.begin(), m_face_sources.end(),
                                        Face_source(f, null_index, Barycentric()), face_order);
    for(auto it = range.first; it != range.second; ++it) {
      FT sx, sy;
      point_in_halfedge_frame(m_mesh, 3 * f, std::get<2>(*it), sx, sy);
      const FT dx = sx - x[0], dy = sy - y[0];
      const FT d = CGAL::sqrt(dx * dx + dy * dy);
      if(!(d <= cutoff())) continue;
      Witness w;
      w.kind = Witness::Kind::source; w.value = d; w.source = std::get<1>(*it); w.source_barycentric = std::get<2>(*it);
      visit(w);
    }
  }

  // Where the distance of vertex v comes from: the smallest term at v over
  // its faces and over the faces it lies inside an edge of (across its
  // zero-area faces too), v itself and the vertices of `skipped` excluded.
  Witness best_at_vertex(Index v, Index& face, const std::vector<Index>& skipped = std::vector<Index>()) const
  {
    Witness best;
    for_each_term_at_vertex(v, skipped, [&] { return cutoff_for(best); }, [&](const Witness& w, Index g) {
      if(replaces(w.value, w.zero_step, best)) { best = w; face = g; }
    });
    return best;
  }

  // Calls visit(w, face) for each term of best_at_vertex(v, ...) whose value
  // is at most cutoff(), with the face it lies in.
  template <class Cutoff, class Visit>
  void for_each_term_at_vertex(Index v, const std::vector<Index>& skipped, const Cutoff& cutoff,
                               const Visit& visit) const
  {
    // A face is searched once: around a point with copies, the faces holding
    // it are reached from each zero-area face at it (half the searches were
    // repeats on a chain of 30 copies).
    std::vector<Index> searched;
    auto search = [&](Index g, const Barycentric& b) {
      if(std::find(searched.begin(), searched.end(), g) != searched.end()) return;
      searched.push_back(g);
      for_each_term_in_face(g, b, null_index, v, skipped, cutoff, [&](const Witness& w) { visit(w, g); });
    };
    for(Index c = m_mesh.corner_begin[v]; c < m_mesh.corner_begin[v + 1]; ++c) {
      const Index h = m_mesh.corners[c], f = face_of(h);
      if(is_zero_area_face(m_mesh, f)) for_each_face_holding(m_mesh, f, corner_barycentric<FT>(h), search);
      else search(f, corner_barycentric<FT>(h));
    }
    m_mesh.for_each_edge_holding_vertex(v, [&](const typename Mesh::Vertex_on_edge& e) { search(e.face, e.barycentric); });
  }

  // Whether a term of value d replaces best.  At a tie, a term that moves
  // the walk wins over a step to another vertex at the same point: two
  // vertices at one point tie, and the walk could go from one to the other
  // and on into a dead end beyond (a zero-length edge of a zero-area face).
  bool replaces(const FT& d, bool zero_step, const Witness& best) const
  {
    if(best.kind == Witness::Kind::none || zero_step == best.zero_step) return d < best.value;
    const FT tie = m_tie * best.value;
    return zero_step ? d < best.value - tie : d <= best.value + tie;
  }

  // The shortest path from the source of r through its interval to (x, y),
  // y >= 0 in the frame of r's halfedge; c is where it crosses the halfedge.
  static FT through_window(const Recorded_window<FT>& r, const FT& x, const FT& y, FT& c)
  {
    if(r.py < FT(0)) {
      const FT t = r.px + (x - r.px) * (-r.py) / (y - r.py);
      if(t > r.b0 && t < r.b1) {
        c = t;
        const FT dx = x - r.px, dy = y - r.py;
        return r.sigma + CGAL::sqrt(dx * dx + dy * dy);
      }
      c = t <= r.b0 ? r.b0 : r.b1;
      return via(r, c, x, y);
    }
    // A pencil along the edge's line (next to zero-area faces): the path
    // length is convex in c, the minimum is at one of these.
    const FT candidates[] = { r.b0, r.b1, (std::min)((std::max)(r.px, r.b0), r.b1),
                              (std::min)((std::max)(x, r.b0), r.b1) };
    FT best = internal::infinity<FT>();
    for(const FT& k : candidates) {
      const FT d = via(r, k, x, y);
      if(d < best) { best = d; c = k; }
    }
    return best;
  }

private:
  typedef std::tuple<Index, Index, Barycentric> Face_source;   // face, source, point in the face

  // No term above this can replace best (see replaces).
  FT cutoff_for(const Witness& best) const
  {
    return best.kind == Witness::Kind::none ? internal::infinity<FT>() : best.value + m_tie * best.value;
  }

  // A step to a vertex at the same point, up to the rounding of the frames
  // (a vertex inside an edge, at a corner of the face).
  bool is_zero_step(const FT& step, const FT& d) const { return !(step > m_tie * d); }

  Witness vertex_term(const FT& d, Index v, bool zero_step) const
  {
    Witness w;
    w.kind = Witness::Kind::vertex;
    w.value = d;
    w.vertex = v;
    w.zero_step = zero_step;
    w.source = m_result.nearest_source[v];
    return w;
  }

  static bool face_order(const Face_source& a, const Face_source& b) { return std::get<0>(a) < std::get<0>(b); }

  static FT via(const Recorded_window<FT>& r, const FT& c, const FT& x, const FT& y)
  {
    const FT dx = x - c;
    return at_edge_point(r, c) + CGAL::sqrt(dx * dx + y * y);
  }
  // The distance r gives at x = c of its halfedge.
  static FT at_edge_point(const Recorded_window<FT>& r, const FT& c)
  {
    const FT qx = c - r.px;
    return r.sigma + CGAL::sqrt(qx * qx + r.py * r.py);
  }

  const Mesh& m_mesh;
  const Propagation_result<FT>& m_result;
  std::vector<Point_source<FT> > m_sources;
  std::vector<unsigned char> m_is_vertex_source;
  std::vector<Face_source> m_face_sources;
  FT m_tie;   // relative: terms this close are tied
  bool m_approximate = false;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SURFACE_DISTANCE_FIELD_H
