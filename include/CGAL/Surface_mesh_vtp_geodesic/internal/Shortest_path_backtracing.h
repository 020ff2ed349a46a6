// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Backtracing a shortest path (Surazhsky et al. 2005, Section 3.5) from the
// exact distance field: at the current point, the witness of its distance
// (Surface_distance_field.h) says where the path comes from -- straight
// back through an edge, from a corner, or from a source in the face -- and
// the walk moves there.  Each step follows a term equal to the distance, so
// the concatenated path has exactly that length.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SHORTEST_PATH_BACKTRACING_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SHORTEST_PATH_BACKTRACING_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Surface_distance_field.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// One place the path passes, walking from the query point to the source.
template <class FT>
struct Path_event
{
  enum class Kind { edge_crossing, vertex, source_in_face };
  Kind kind;
  Index halfedge = null_index;   // edge_crossing: at (1 - t) origin + t end of this halfedge,
  FT t = FT(0);                  //   which belongs to the face the path leaves
  Index vertex = null_index;     // vertex
  Index face = null_index;       // source_in_face: the source at these
  std::array<FT, 3> barycentric{{FT(0), FT(0), FT(0)}};   //   barycentric coordinates of the face
};

enum class Walk_outcome { reached, unreachable, dead_end };

// The last event of a path that reaches vertex v at distance 0, v not being
// a vertex source: v lies on its nearest source (a copy of the vertex, or of
// the point), which the path steps to.
template <class FT>
Path_event<FT> source_event(const Surface_distance_field<FT>& field, Index v)
{
  const Point_source<FT>& s = field.nearest_source(v);
  Path_event<FT> e{s.is_vertex() ? Path_event<FT>::Kind::vertex : Path_event<FT>::Kind::source_in_face};
  e.vertex = s.vertex;
  e.face = s.face;
  e.barycentric = s.barycentric;
  return e;
}

// The walk from b in f to a source, each step to the smallest term; the
// events go to `events`.  A dead end: no term left, more steps than a
// shortest path needs, or a step to a point whose smallest term is longer
// than what the step left (the window that led there is not where rounding
// put its parent: on needles and slivers; the path would be longer than
// the distance).  Merged windows give terms to within their error bounds:
// an approximate walk is not held to that.
template <class FT>
Walk_outcome walk_to_a_source(const Surface_distance_field<FT>& field, Index f, std::array<FT, 3> b,
                              std::vector<Path_event<FT> >& events)
{
  auto emit = [&](const Path_event<FT>& e) { events.push_back(e); };
  typedef Distance_witness<FT> Witness;
  typedef Path_event<FT> Event;
  const Compact_triangle_mesh<FT>& mesh = field.mesh();

  Index v = null_index;   // the walk is at vertex v, or at b in f
  for(int k = 0; k < 3; ++k) if(b[k] == FT(1)) v = mesh.origin[3 * f + k];
  // Start in the face the witness lies in (another one for a point of a zero-area face).
  const FT start = v != null_index ? field.vertex_distance(v) : field.best_at_point(f, b).value;
  if(!field.is_exact(start)) return Walk_outcome::unreachable;
  if(start == FT(0)) return Walk_outcome::reached;   // at a source: the path is the point itself

  Index excluded = null_index;   // the halfedge the walk just crossed, seen from the new face
  std::vector<Index> walked;     // the vertices passed
  if(v != null_index) walked.push_back(v);
  const std::size_t max_steps = 4 * (mesh.number_of_faces + mesh.number_of_vertices) + 16;
  const FT slack = FT(1000) * field.tie() * start;
  FT left = start;               // the distance the steps so far leave to walk
  auto step_to_vertex = [&](Index to) {
    v = to;
    left = field.vertex_distance(v);
    walked.push_back(v);
    Event e{Event::Kind::vertex};
    e.vertex = v;
    emit(e);
  };
  for(std::size_t step = 0; step < max_steps; ++step) {
    Witness w;
    if(v != null_index) {
      if(field.vertex_distance(v) == FT(0)) {   // at a source, or on one: a zero step to it
        if(!field.is_vertex_source(v)) emit(source_event(field, v));
        return Walk_outcome::reached;
      }
      w = field.best_at_vertex(v, f, walked);
    } else {
      w = field.best_in_face(f, b, excluded, null_index, walked);
    }
    if(w.kind != Witness::Kind::none && w.value > left + slack && !field.is_approximate()) return Walk_outcome::dead_end;
    switch(w.kind) {
    case Witness::Kind::none:
      return Walk_outcome::dead_end;
    case Witness::Kind::source: {
      Event e{Event::Kind::source_in_face};
      e.face = f;
      e.barycentric = w.source_barycentric;
      emit(e);
      return Walk_outcome::reached;
    }
    case Witness::Kind::vertex:
      step_to_vertex(w.vertex);
      break;
    case Witness::Kind::window: {
      const Index h = w.halfedge;
      const FT L = mesh.length[h];
      const FT tolerance = FT(relative_vertex_snapping_tolerance()) * L;
      const FT from_origin = w.crossing - mesh.origin_x(h), to_end = mesh.end_x(h) - w.crossing;
      // A crossing this close to a vertex is at it, if the vertex is as far
      // as the window says (its end may be placed to the rounding of a short
      // edge's frame, far nearer than the vertex); else it is crossed where
      // it is, or, right at the vertex, the walk ends.
      if(!(from_origin > tolerance) || !(to_end > tolerance)) {
        const Index near = mesh.origin[from_origin > tolerance ? next_halfedge(h) : h];
        if(field.vertex_distance(near) <= w.value_at_crossing + slack) {
          step_to_vertex(near);
          break;
        }
        if(!(from_origin > FT(0)) || !(to_end > FT(0))) return Walk_outcome::dead_end;
      }
      const FT t = from_origin / L;
      left = w.value_at_crossing;
      Event e{Event::Kind::edge_crossing};
      e.halfedge = h;
      e.t = t;
      emit(e);
      // Continue in the face the window came from, at the same point.
      const Index o = mesh.opposite_halfedge[h];
      if(o == null_index)
        throw std::runtime_error("Surface_mesh_vtp_geodesic: a window entered a face through a border edge");
      f = face_of(o);
      const int j = o % 3;   // o runs from the end of h to its origin
      b[j] = t;
      b[(j + 1) % 3] = FT(1) - t;
      b[(j + 2) % 3] = FT(0);
      excluded = o;
      v = null_index;
      break;
    }
    }
  }
  return Walk_outcome::dead_end;
}

// A path along edges from vertex `start` to a vertex at distance 0 (a source
// or on one) whose every step u -> w is tight, D(w) + |uw| = D(u) to
// rounding: its length is D(start) to rounding.  Breadth-first; false if
// there is none.
template <class FT>
bool tight_edge_path(const Surface_distance_field<FT>& field, Index start, std::vector<Index>& path)
{
  const Compact_triangle_mesh<FT>& mesh = field.mesh();
  const FT one_plus_tie = FT(1) + field.tie();
  std::vector<Index> parent(mesh.number_of_vertices, null_index);
  std::vector<Index> queue(1, start);
  parent[start] = start;
  for(std::size_t i = 0; i < queue.size(); ++i) {
    const Index u = queue[i];
    if(field.vertex_distance(u) == FT(0)) {
      path.clear();
      for(Index x = u; x != start; x = parent[x]) path.push_back(x);
      path.push_back(start);
      std::reverse(path.begin(), path.end());
      return true;
    }
    const FT bound = field.vertex_distance(u) * one_plus_tie;
    for(Index c = mesh.corner_begin[u]; c < mesh.corner_begin[u + 1]; ++c) {
      const Index h = mesh.corners[c], hp = prev_halfedge(h);
      const std::pair<Index, FT> steps[] = { {mesh.origin[next_halfedge(h)], mesh.length[h]}, {mesh.origin[hp], mesh.length[hp]} };
      for(const std::pair<Index, FT>& w : steps)
        if(parent[w.first] == null_index && field.vertex_distance(w.first) + w.second <= bound) {
          parent[w.first] = u;
          queue.push_back(w.first);
        }
    }
  }
  return false;
}

// Calls emit(event) for each event of the shortest path from b in f to the
// nearest source, the last being the source; returns false (no event) if
// no source is reachable within the exact bound.  Where distances tie to
// rounding (a cluster of vertices far smaller than its distance to the
// source), the walk from term to term can go round in circles and end where
// no term is left; then a path along tight edges (see tight_edge_path) is a
// shortest path to rounding.  `accepts(events)` may refuse what the walk
// found (the caller measures it on the input's points): then the same.
// Throws if there is neither.
template <class FT, class Emit, class Accepts>
bool backtrace_shortest_path(const Surface_distance_field<FT>& field, Index f, const std::array<FT, 3>& b, Emit emit,
                             Accepts accepts)
{
  typedef Path_event<FT> Event;
  std::vector<Event> events;
  Walk_outcome o = walk_to_a_source(field, f, b, events);
  if(o == Walk_outcome::unreachable) return false;
  if(o == Walk_outcome::reached && !accepts(events)) o = Walk_outcome::dead_end;
  if(o == Walk_outcome::dead_end) {
    const Compact_triangle_mesh<FT>& mesh = field.mesh();
    const FT one_plus_tie = FT(1) + field.tie();
    Index start = null_index;   // the query's vertex, or a corner of f a tight step away
    bool at_vertex = false;
    for(int k = 0; k < 3; ++k) if(b[k] == FT(1)) { start = mesh.origin[3 * f + k]; at_vertex = true; }
    if(!at_vertex) {
      std::array<FT, 3> p = b;
      const FT d = field.best_at_point(f, p).value;
      for(int k = 0; k < 3 && start == null_index; ++k) {
        const Index u = mesh.origin[3 * f + k];
        if(field.vertex_distance(u) + distance_to_origin(mesh, 3 * f + k, b) <= d * one_plus_tie) start = u;
      }
    }
    std::vector<Index> path;
    if(start == null_index || !tight_edge_path(field, start, path))
      throw std::runtime_error("Surface_mesh_vtp_geodesic: a shortest path could not be traced back");
    events.clear();
    for(std::size_t i = at_vertex ? 1 : 0; i < path.size(); ++i) {
      Event e{Event::Kind::vertex};
      e.vertex = path[i];
      events.push_back(e);
    }
    if(!field.is_vertex_source(path.back())) events.push_back(source_event(field, path.back()));
    if(!accepts(events)) throw std::runtime_error("Surface_mesh_vtp_geodesic: a shortest path could not be traced back");
  }
  for(const Event& e : events) emit(e);
  return true;
}

template <class FT, class Emit>
bool backtrace_shortest_path(const Surface_distance_field<FT>& field, Index f, const std::array<FT, 3>& b, Emit emit)
{
  return backtrace_shortest_path(field, f, b, emit, [](const std::vector<Path_event<FT> >&) { return true; });
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_SHORTEST_PATH_BACKTRACING_H
