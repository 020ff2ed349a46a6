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
#include <tuple>
#include <type_traits>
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

// A vertex, or a crossing of an edge, reached through several faces is one
// way on, not several forks: of the terms that lead there, the smallest
// (the first of equal ones) stays, at the place of the first.  Crossings of
// one edge within `near(halfedge)` of the first of them are one point: the
// copies of a point send windows that cross an edge ulps apart, as many as
// there are copies, and a search that took each for a way of its own spent
// its budget on their orders.  By sorting (`order` is scratch): a cluster of
// copies holds thousands of terms, which erasing pair by pair moved about
// quadratically.
template <class Term, class Near>
void keep_one_term_per_way(std::vector<Term>& terms, std::vector<std::size_t>& order, const Near& near)
{
  typedef typename std::remove_reference<decltype(terms[0].witness)>::type Witness;
  typedef decltype(terms[0].witness.crossing) FT;
  const auto way = [&terms](std::size_t i) {
    const Witness& w = terms[i].witness;
    // Only vertices and crossings are ways shared: any other term (and a
    // crossing that is not a number, which must not reach the sort) is its own.
    if(w.kind == Witness::Kind::vertex) return std::make_tuple(0, std::size_t(w.vertex), FT(0));
    if(w.kind == Witness::Kind::window && w.crossing == w.crossing) return std::make_tuple(1, std::size_t(w.halfedge), w.crossing);
    return std::make_tuple(2, i, FT(0));
  };
  // Whether the term at i, sorted after `first`, is the same way.
  const auto same_way = [&](std::size_t first, std::size_t i) {
    const auto a = way(first), b = way(i);
    if(std::get<0>(a) != std::get<0>(b) || std::get<1>(a) != std::get<1>(b)) return false;
    return std::get<0>(a) != 1 || !(std::get<2>(b) - std::get<2>(a) > near(terms[i].witness.halfedge));
  };
  order.resize(terms.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return way(i) < way(j); });
  std::vector<bool> kept(terms.size(), false);
  for(std::size_t a = 0; a < order.size();) {
    std::size_t b = a + 1, best = order[a];
    for(; b < order.size() && same_way(order[a], order[b]); ++b)
      if(terms[order[b]].witness.value < terms[best].witness.value) best = order[b];
    if(best != order[a]) terms[order[a]] = terms[best];   // order[a] is the group's first place
    kept[order[a]] = true;
    a = b;
  }
  std::size_t n = 0;
  for(std::size_t i = 0; i < terms.size(); ++i)
    if(kept[i]) { if(n != i) terms[n] = terms[i]; ++n; }
  terms.resize(n);
}

// The walk from b in f to a source; the events go to `events`.  A step
// follows a term no longer than what the steps so far leave to walk (else
// the path would be longer than the distance: the window that led there is
// not where rounding put its parent, on needles and slivers).  Each step
// takes the smallest term; the walk ends where no term is left within that
// bound or `accepts(events)` refuses the path it found.  With `search`, it
// then goes back to the last place where other terms were within the bound
// and follows the next smallest: a depth-first search of tied terms (on
// slivers and needles a term that ties the smallest may be the one that
// leads to a source), a few per place and within budgets of places, ways
// back and steps.  Merged windows give terms to within their error bounds:
// an approximate walk is not held to that bound, and takes the smallest
// term only.  With `follow_rays`, the last resort where terms tie all round
// (copies of one point, clusters of slivers far smaller than their
// distance), a step through a window goes on as Surazhsky et al. 2005
// (Section 3.5) describe: along the window's ray, its pseudo-source
// unfolded face after face, to that vertex (see along_the_ray); the copies
// of a point are one place; forks keep more terms; and terms tie to the
// rounding of the frames too (see slack).
template <class FT, class Accepts>
Walk_outcome walk_to_a_source(const Surface_distance_field<FT>& field, Index f, std::array<FT, 3> b,
                              std::vector<Path_event<FT> >& events, const Accepts& accepts, bool search,
                              bool follow_rays)
{
  typedef Distance_witness<FT> Witness;
  typedef Path_event<FT> Event;
  // A term, the face it lies in and, where it is a term of a copy of the
  // vertex the walk is at (see choose), that copy.
  struct Term
  {
    Witness witness;
    Index face = null_index, copy = null_index;
  };
  const Compact_triangle_mesh<FT>& mesh = field.mesh();

  // Where the walk is: at vertex v, or at b in f.
  struct Place
  {
    Index v, f;
    std::array<FT, 3> b;
    Index excluded;   // the halfedge the walk just crossed, seen from the new face
    FT left;          // the distance the steps so far leave to walk
    // On the ray of a window (follow_rays): the point at x on `excluded`,
    // the window's pseudo-source at (qx, qy > 0) in its frame, sigma there.
    bool on_ray;
    FT x, qx, qy, sigma;
  };
  Place at{null_index, f, b, null_index, FT(0), false, FT(0), FT(0), FT(0), FT(0)};
  for(int k = 0; k < 3; ++k) if(b[k] == FT(1)) at.v = mesh.origin[3 * f + k];
  // Start in the face the witness lies in (another one for a point of a zero-area face).
  at.left = at.v != null_index ? field.vertex_distance(at.v) : field.best_at_point(at.f, at.b).value;
  if(!field.is_exact(at.left)) return Walk_outcome::unreachable;
  events.clear();
  if(at.left == FT(0)) return accepts(events) ? Walk_outcome::reached : Walk_outcome::dead_end;   // at a source

  std::vector<Index> walked;   // the vertices passed
  if(at.v != null_index) walked.push_back(at.v);
  // A place where more than one term was within the bound, with the terms
  // not yet followed (the next one last) and what a step back restores.
  struct Fork
  {
    Place place;
    std::size_t events, walked;
    std::vector<Term> others;
  };
  std::vector<Fork> forks;
  const std::size_t max_forks = 64;    // held at once: beyond, a walk through ties takes the smallest term
  // Terms kept at a fork: following rays, more (the copies of one point, a
  // cluster of slivers, are many ways on that tie).
  const std::size_t max_others = follow_rays ? 16 : 4;
  std::size_t ways_back = 64;          // the other terms followed, at most
  const std::size_t max_steps = 4 * (mesh.number_of_faces + mesh.number_of_vertices) + 16;   // in all
  // Terms this far beyond what is left to walk still tie.  Following rays,
  // also beyond the rounding of the frames they are computed in, whose edges
  // reach the internal mesh's unit (Compact_triangle_mesh::length_scale): a
  // distance far below it, across a cluster of slivers, is known to that.
  const FT slack = FT(1000) * field.tie() * (at.left + (follow_rays ? FT(1) : FT(0)));
  std::vector<Term> terms;
  std::vector<Index> copies;
  std::vector<std::size_t> by_way;

  // The term to follow from here, the smallest as best_in_face and
  // best_at_vertex choose it; the others within the bound make a fork.
  auto choose = [&](Term& chosen) {
    const FT bound = at.left + slack;
    chosen = Term();
    if(!search || field.is_approximate()) {
      chosen.face = at.f;
      chosen.witness = at.v != null_index ? field.best_at_vertex(at.v, chosen.face, walked)
                                          : field.best_in_face(at.f, at.b, at.excluded, null_index, walked);
      return chosen.witness.kind != Witness::Kind::none && (field.is_approximate() || chosen.witness.value <= bound);
    }
    const auto cutoff = [&] { return bound; };
    terms.clear();
    if(at.v == null_index)
      field.for_each_term_in_face(at.f, at.b, at.excluded, null_index, walked, cutoff,
                                  [&](const Witness& w) { terms.push_back(Term{w, at.f, null_index}); });
    else if(!follow_rays)
      field.for_each_term_at_vertex(at.v, walked, cutoff,
                                    [&](const Witness& w, Index g) { terms.push_back(Term{w, g, null_index}); });
    else {
      // The copies of the vertex (vertices a zero step away, and theirs) are
      // one point: their terms are the point's, not ways to other forks (a
      // cluster of copies made a search of their orders).
      copies.assign(1, at.v);
      for(std::size_t k = 0; k < copies.size(); ++k)
        field.for_each_term_at_vertex(copies[k], walked, cutoff, [&](const Witness& w, Index g) {
          if(w.kind != Witness::Kind::vertex || !w.zero_step) terms.push_back(Term{w, g, copies[k]});
          else if(std::find(copies.begin(), copies.end(), w.vertex) == copies.end()) copies.push_back(w.vertex);
        });
      terms.erase(std::remove_if(terms.begin(), terms.end(), [&](const Term& t) {
                    return t.witness.kind == Witness::Kind::vertex &&
                           std::find(copies.begin(), copies.end(), t.witness.vertex) != copies.end();
                  }), terms.end());
    }
    if(terms.empty()) return false;
    keep_one_term_per_way(terms, by_way, [&](Index h) { return FT(relative_vertex_snapping_tolerance()) * mesh.length[h]; });
    std::size_t best = 0;
    for(std::size_t i = 1; i < terms.size(); ++i)
      if(field.replaces(terms[i].witness.value, terms[i].witness.zero_step, terms[best].witness)) best = i;
    chosen = terms[best];
    terms.erase(terms.begin() + best);
    if(!terms.empty() && forks.size() < max_forks) {
      // The smallest few, the smallest last.
      const auto larger = [](const Term& p, const Term& q) { return q.witness.value < p.witness.value; };
      if(terms.size() > max_others) {
        std::nth_element(terms.begin(), terms.end() - max_others, terms.end(), larger);
        terms.erase(terms.begin(), terms.end() - max_others);
      }
      std::sort(terms.begin(), terms.end(), larger);
      forks.push_back(Fork{at, events.size(), walked.size(), terms});
    }
    return true;
  };
  // Back to the last fork with a term left, as the walk was there; false if there is none.
  auto back_to_a_fork = [&](Term& next) {
    while(!forks.empty() && forks.back().others.empty()) forks.pop_back();
    if(forks.empty() || ways_back == 0) return false;
    --ways_back;
    Fork& k = forks.back();
    at = k.place;
    events.resize(k.events);
    walked.resize(k.walked);
    next = k.others.back();
    k.others.pop_back();
    return true;
  };
  auto step_to_vertex = [&](Index to) {
    at.v = to;
    at.left = field.vertex_distance(to);
    at.on_ray = false;
    walked.push_back(to);
    Event e{Event::Kind::vertex};
    e.vertex = to;
    events.push_back(e);
  };
  enum class Step { moved, reached, stuck };
  // Takes the step the term says, from where the walk is.
  auto follow = [&](const Term& term) {
    if(term.copy != null_index && term.copy != at.v) step_to_vertex(term.copy);   // a zero step
    const Witness& w = term.witness;
    at.f = term.face;
    switch(w.kind) {
    case Witness::Kind::none:
      return Step::stuck;
    case Witness::Kind::source: {
      Event e{Event::Kind::source_in_face};
      e.face = at.f;
      e.barycentric = w.source_barycentric;
      events.push_back(e);
      return accepts(events) ? Step::reached : Step::stuck;
    }
    case Witness::Kind::vertex:
      step_to_vertex(w.vertex);
      return Step::moved;
    case Witness::Kind::window:
      break;
    }
    const Index h = w.halfedge;
    const FT L = mesh.length[h];
    const FT tolerance = FT(relative_vertex_snapping_tolerance()) * L;
    const FT from_origin = w.crossing - mesh.origin_x(h), to_end = mesh.end_x(h) - w.crossing;
    // A crossing this close to a vertex is at it, if the vertex is as far
    // as the window says (its end may be placed to the rounding of a short
    // edge's frame, far nearer than the vertex); else it is crossed where
    // it is, or, right at the vertex, this way ends.
    if(!(from_origin > tolerance) || !(to_end > tolerance)) {
      const Index near = mesh.origin[from_origin > tolerance ? next_halfedge(h) : h];
      if(field.vertex_distance(near) <= w.value_at_crossing + slack &&
         std::find(walked.begin(), walked.end(), near) == walked.end()) {
        step_to_vertex(near);
        return Step::moved;
      }
      if(!(from_origin > FT(0)) || !(to_end > FT(0))) return Step::stuck;
    }
    const FT t = from_origin / L;
    Event e{Event::Kind::edge_crossing};
    e.halfedge = h;
    e.t = t;
    events.push_back(e);
    // Continue in the face the window came from, at the same point.
    const Index o = mesh.opposite_halfedge[h];
    if(o == null_index)
      throw std::runtime_error("Surface_mesh_vtp_geodesic: a window entered a face through a border edge");
    at.f = face_of(o);
    const int j = o % 3;   // o runs from the end of h to its origin
    at.b[j] = t;
    at.b[(j + 1) % 3] = FT(1) - t;
    at.b[(j + 2) % 3] = FT(0);
    at.excluded = o;
    at.v = null_index;
    at.left = w.value_at_crossing;
    // The same points in the frame of o: x becomes twin_offset - x, y becomes -y.
    const FT twin = mesh.twin_offset(h);
    at.on_ray = follow_rays && w.source_y < FT(0);
    at.x = twin - w.crossing;
    at.qx = twin - w.source_x;
    at.qy = -w.source_y;
    at.sigma = w.sigma;
    return Step::moved;
  };

  // One step along the ray the walk is on, in the face it is in: to the
  // pseudo-source, a vertex of the face (or one inside an edge of it) as far
  // as the window says, if the ray ends here; else across the side it
  // leaves through, into the face beyond (or to the vertex it passes there).
  // False, with nothing changed, where the ray cannot go on (a border, a
  // pseudo-source that is no such vertex, rounding): a term is chosen there.
  auto along_the_ray = [&]() {
    const Index g = at.excluded, fg = face_of(g);
    const typename Compact_triangle_mesh<FT>::Frame fr = mesh.frame(g);
    const FT &x = at.x, &qx = at.qx, &qy = at.qy;
    // cross(A - C, Q - C) and cross(C - B, Q - B): Q inside the face where
    // neither is negative.  A pseudo-source within rounding of the point
    // gives the ray no direction: the ray ends there too.
    const FT near = FT(relative_vertex_snapping_tolerance()) * mesh.length[g];
    const bool inside = (!((fr.a - fr.cx) * (qy - fr.cy) + fr.cy * (qx - fr.cx) < FT(0)) &&
                         !((fr.cx - fr.b) * qy - fr.cy * (qx - fr.b) < FT(0))) ||
                        (x - qx) * (x - qx) + qy * qy <= near * near;
    if(inside) {
      Index nearest = null_index;
      FT nearest_d2 = internal::infinity<FT>(), step = FT(0);
      auto consider = [&](Index v, const std::array<FT, 3>& bv) {
        FT vx, vy;
        point_in_halfedge_frame(mesh, g, bv, vx, vy);
        const FT d2 = (vx - qx) * (vx - qx) + (vy - qy) * (vy - qy);
        if(d2 < nearest_d2) { nearest_d2 = d2; nearest = v; step = CGAL::sqrt((vx - x) * (vx - x) + vy * vy); }
      };
      for(int k = 0; k < 3; ++k) consider(mesh.origin[3 * fg + k], corner_barycentric<FT>(3 * fg + k));
      mesh.for_each_vertex_on_an_edge_of(fg, [&](const typename Compact_triangle_mesh<FT>::Vertex_on_edge& e) {
        consider(e.vertex, e.barycentric);
      });
      if(std::find(walked.begin(), walked.end(), nearest) != walked.end() ||
         !(field.vertex_distance(nearest) + step <= at.left + slack))
        return false;
      step_to_vertex(nearest);
      return true;
    }
    // Q lies left of the ray from X to C: the ray leaves through CA.
    const bool left = (fr.cx - x) * qy - fr.cy * (qx - x) > FT(0);
    const Index side = left ? prev_halfedge(g) : next_halfedge(g), twin = mesh.opposite_halfedge[side];
    if(twin == null_index || !(mesh.length[side] > FT(0)) || !(mesh.length[g] > FT(0))) return false;
    const typename Compact_triangle_mesh<FT>::Frame_motion motion = mesh.motion_to_side(g, fr, left, twin);
    FT ex, ey, tqx, tqy;
    motion.apply(x, FT(0), ex, ey);
    motion.apply(qx, qy, tqx, tqy);
    if(!(tqy > FT(0)) || !(tqy > ey)) return false;
    const FT lo = mesh.origin_x(twin), hi = mesh.end_x(twin), L = mesh.length[twin];
    const FT c = (std::min)((std::max)(ex + (tqx - ex) * (-ey) / (tqy - ey), lo), hi);
    const FT left_after = at.sigma + CGAL::sqrt((tqx - c) * (tqx - c) + tqy * tqy);
    if(!(left_after <= at.left + slack)) return false;
    // Through a vertex: the ray goes on from there as its distance says
    // (a ray passing close by goes on past it: a cluster of slivers holds
    // vertices close to the ray and tied with it, whose distances come from
    // elsewhere).
    const FT from_origin = c - lo, to_end = hi - c;
    if(!(from_origin > FT(0)) || !(to_end > FT(0))) {
      const Index through = mesh.origin[from_origin > FT(0) ? next_halfedge(twin) : twin];
      if(std::find(walked.begin(), walked.end(), through) != walked.end() ||
         !(field.vertex_distance(through) <= left_after + slack))
        return false;
      step_to_vertex(through);
      return true;
    }
    Event e{Event::Kind::edge_crossing};
    e.halfedge = side;      // from its origin, the end of twin
    e.t = to_end / L;
    events.push_back(e);
    at.f = face_of(twin);
    const int j = twin % 3;
    at.b[j] = e.t;
    at.b[(j + 1) % 3] = FT(1) - e.t;
    at.b[(j + 2) % 3] = FT(0);
    at.excluded = twin;
    at.left = left_after;
    at.x = c;
    at.qx = tqx;
    at.qy = tqy;
    return true;
  };

  for(std::size_t step = 0; step < max_steps; ++step) {
    Step s = Step::stuck;
    Term term;
    if(at.v != null_index && field.vertex_distance(at.v) == FT(0)) {   // at a source, or on one: a zero step to it
      if(!field.is_vertex_source(at.v)) events.push_back(source_event(field, at.v));
      if(accepts(events)) return Walk_outcome::reached;
    } else if(at.on_ray && along_the_ray()) {
      s = Step::moved;
    } else if(choose(term)) {
      s = follow(term);
    }
    for(; s == Step::stuck && step < max_steps; ++step) {
      if(!back_to_a_fork(term)) return Walk_outcome::dead_end;
      s = follow(term);
    }
    if(s == Step::reached) return Walk_outcome::reached;
  }
  return Walk_outcome::dead_end;
}

// A path along edges from vertex `start` to a vertex at distance 0 (a source
// or on one) whose every step u -> w is tight, D(w) + |uw| = D(u) to
// rounding (of D(u), or of the internal unit the distances are computed in
// for a D(u) far below it): its length is D(start) to rounding.
// Breadth-first; false if there is none.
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
    const FT bound = field.vertex_distance(u) * one_plus_tie + field.tie();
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
  // The search gathers every tied term at each step: only where the walk
  // to the smallest ones failed.
  Walk_outcome o = walk_to_a_source(field, f, b, events, accepts, false, false);
  if(o == Walk_outcome::dead_end) o = walk_to_a_source(field, f, b, events, accepts, true, false);
  // Where terms tie all round (a cluster of slivers, copies of one point),
  // a walk from term to term can go round in circles there: the rays of
  // the windows go straight through.
  if(o == Walk_outcome::dead_end) o = walk_to_a_source(field, f, b, events, accepts, true, true);
  if(o == Walk_outcome::unreachable) return false;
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
