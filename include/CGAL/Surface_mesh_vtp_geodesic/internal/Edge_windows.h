// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// MMP's edge-resident windows (Surazhsky et al. 2005, Sections 3.2-3.4), the
// bookkeeping of VTP-MMP: every edge holds the windows that reached it, from
// either side, and a window arriving on the edge is intersected with them
// (Rule_window_trimming.h).  Both sides of each overlap are trimmed: the new
// window, and the existing ones.  An existing window still waiting to cross
// its face ("live") is shortened, or removed, before it propagates; one that
// has propagated stays only to trim later arrivals (its children are out).
//
// The windows are the engine's own, in its arena: a live one is trimmed in
// place, and the engine skips and frees a removed one when its list comes
// up.  A window is in the frame of its halfedge; the overlap test mirrors
// one of two windows that reached the edge from opposite sides.
//
// Memory: a propagated window is kept only while a later one could be
// shorter somewhere on it.  Once it is shorter everywhere, by the margin,
// than a lower bound of every distance still to come (`settle`), it would
// cut any later arrival on its whole interval: it is replaced by that bare
// interval, "settled", merged with the settled ones it touches.  (MMP keeps
// every window; a settled edge costs two numbers.)

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_WINDOWS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_WINDOWS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_window_trimming.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// The same window in the frame of the opposite halfedge, where x is
// offset - x (Compact_triangle_mesh::twin_offset: 0 or the edge's length).
template <class FT>
void mirror(Window<FT>& w, const FT& offset)
{
  const FT b0 = offset - w.b1, b1 = offset - w.b0, d0 = w.d1;
  w.b0 = b0; w.b1 = b1;
  w.d1 = w.d0; w.d0 = d0;
  w.px = offset - w.px; w.py = -w.py;
  w.pivot_at_origin = !w.pivot_at_origin;
}

// Trims `a` and `b`, windows on the two opposite halfedges of an edge (x
// is offset - x on the other side), against each other; `a` is mirrored
// into the frame of `b` for the test, and only the ends the trimming moved
// are moved back (the others stay bit for bit).  Sources closer than
// `near` are one point (see are_one_point()).
template <class FT, class Comparison>
Pair_outcome trim_opposite_window_pair(Window<FT>& a, Window<FT>& b, const FT& offset, const Comparison& comparison,
                                       const FT& near)
{
  Window<FT> m = a;
  mirror(m, offset);
  const FT m0 = m.b0, m1 = m.b1;
  const Pair_outcome o = trim_window_pair(m, b, comparison, near);
  if(o != Pair_outcome::keep_both) return o;
  if(m.b1 != m1) { a.b0 = offset - m.b1; a.d0 = distance_to_source(a, a.b0); a.exact0 = false; }
  if(m.b0 != m0) { a.b1 = offset - m.b0; a.d1 = distance_to_source(a, a.b1); a.exact1 = false; }
  return o;
}

template <class FT>
class Edge_windows
{
public:
  typedef internal::Window<FT> Window;

  // What the engine does with a window of its arena.
  enum class Fate { propagate, release, keep };

  void reset(std::size_t number_of_halfedges)
  {
    m_edges.resize(number_of_halfedges);
    for(std::vector<Entry>& e : m_edges) e.clear();
    m_state.clear();
    m_listed.assign(number_of_halfedges, 0);
    m_in_use.clear();
    m_windows = 0;
    m_windows_after_settling = 0;
  }

  // Trims `n`, a window about to go on halfedge h (in the frame of h), and
  // the windows of h's edge against each other.  `opposite` is h's opposite
  // halfedge (or null_index), and x on it is offset - x on h.  Sources
  // closer than `near` are one point (see are_one_point()).  Returns false
  // if nothing of n is left; `trimmed` counts the windows cut or removed.
  template <class Comparison>
  bool trim(Window& n, Index h, Index opposite, const FT& offset, Window_arena<FT>& arena, const Comparison& comparison,
            const FT& near, std::size_t& trimmed)
  {
    const std::size_t edge = edge_of(h, opposite);
    std::vector<Entry>& kept = m_edges[edge];
    for(std::size_t i = 0; i < kept.size();) {
      if(kept[i].window == null_index) {
        // Settled: n is longer there, everywhere (its ends inside are cut).
        const FT l = static_cast<std::size_t>(h) == edge ? kept[i].l : offset - kept[i].r;
        const FT r = static_cast<std::size_t>(h) == edge ? kept[i].r : offset - kept[i].l;
        ++i;
        if(!(n.b0 < r) || !(n.b1 > l)) continue;
        const bool start_inside = !(n.b0 < l), end_inside = !(n.b1 > r);
        if(start_inside && end_inside) { ++trimmed; return false; }
        if(start_inside) { n.b0 = r; n.d0 = distance_to_source(n, r); n.exact0 = false; ++trimmed; }
        else if(end_inside) { n.b1 = l; n.d1 = distance_to_source(n, l); n.exact1 = false; ++trimmed; }
        continue;
      }
      // Most windows of an edge are elsewhere on it: their cached intervals
      // spare the look-up (a window missed by rounding is only trimmed less).
      const bool same_side = static_cast<std::size_t>(h) == edge;
      if(!(kept[i].l < (same_side ? n.b1 : offset - n.b0)) || !(kept[i].r > (same_side ? n.b0 : offset - n.b1))) { ++i; continue; }
      Window& w = arena[kept[i].window];
      const FT b0 = w.b0, b1 = w.b1, n0 = n.b0, n1 = n.b1;
      const Pair_outcome o = kept[i].halfedge == h ? trim_window_pair(w, n, comparison, near)
                                                   : trim_opposite_window_pair(w, n, offset, comparison, near);
      if(o == Pair_outcome::second_removed) { ++trimmed; return false; }
      if(n.b0 != n0 || n.b1 != n1) ++trimmed;
      if(o == Pair_outcome::first_removed) {
        ++trimmed;
        remove(kept[i].window, arena);
        kept[i] = kept.back();
        kept.pop_back();
        --m_windows;
        continue;
      }
      if(w.b0 != b0 || w.b1 != b1) { ++trimmed; cache(kept[i], w, edge, offset); }
      ++i;
    }
    return true;
  }

  // The window `i` of the arena, `w`, went on halfedge h (x on its opposite is offset - x) after `trim`.
  void add(Index i, const Window& w, Index h, Index opposite, const FT& offset)
  {
    if(static_cast<std::size_t>(i) >= m_state.size()) m_state.resize(2 * static_cast<std::size_t>(i) + 16, State::gone);
    m_state[i] = State::live;
    const std::size_t edge = edge_of(h, opposite);
    if(!m_listed[edge]) { m_listed[edge] = 1; m_in_use.push_back(static_cast<Index>(edge)); }
    m_edges[edge].push_back(Entry{ FT(0), FT(0), FT(0), i, h });
    cache(m_edges[edge].back(), w, edge, offset);
    ++m_windows;
  }

  // Whether enough windows came since the last `settle` to pay for another:
  // more than three times the number held then, so that each sweep (of the
  // windows held and of the wavefront, for its bound) is paid by more
  // additions than it visits.
  bool wants_settling() const { return m_windows > 3 * m_windows_after_settling + 16384; }

  // Settles the propagated windows shorter, by the margin, than `bound`
  // everywhere: no distance from now on is below `bound`.
  template <class Comparison>
  void settle(const FT& bound, Window_arena<FT>& arena, const Comparison& comparison)
  {
    std::size_t kept_edges = 0;
    for(Index edge : m_in_use) {
      std::vector<Entry>& entries = m_edges[edge];
      bool settled = false, holds_windows = false;
      for(Entry& e : entries) {
        if(e.window == null_index) continue;
        if(m_state[e.window] != State::propagated) { holds_windows = true; continue; }
        if(!comparison.shorter(e.longest, bound)) { holds_windows = true; continue; }
        m_state[e.window] = State::gone;   // [e.l, e.r] stays
        arena.release(e.window);
        e.window = null_index;
        --m_windows;
        settled = true;
      }
      if(settled) merge_settled(entries);
      if(holds_windows) m_in_use[kept_edges++] = edge;   // only settled intervals left: nothing to sweep
      else m_listed[edge] = 0;
    }
    m_in_use.resize(kept_edges);
    m_windows_after_settling = m_windows;
  }

  // The engine is about to propagate the window i: is it still wanted?
  bool is_removed(Index i) const { return m_state[i] == State::removed; }

  // The window i propagated (or was skipped): whether the engine frees it
  // or leaves it to the edge.
  Fate after_propagation(Index i)
  {
    if(m_state[i] == State::removed) { m_state[i] = State::gone; return Fate::release; }
    m_state[i] = State::propagated;
    return Fate::keep;
  }

  std::size_t memory_bytes() const
  {
    std::size_t bytes = m_edges.capacity() * sizeof(std::vector<Entry>) + m_state.capacity() + m_listed.capacity() +
                        m_in_use.capacity() * sizeof(Index);
    for(const std::vector<Entry>& e : m_edges) bytes += e.capacity() * sizeof(Entry);
    return bytes;
  }

private:
  enum class State : unsigned char { gone, live, propagated, removed };

  struct Entry
  {
    FT l, r;          // the interval, in the frame of the lower halfedge
    FT longest;       // the window's largest distance on it
    Index window;     // in the arena, or null_index: settled
    Index halfedge;   // whose frame the window is in
  };

  static void cache(Entry& e, const Window& w, std::size_t edge, const FT& offset)
  {
    const bool same_side = static_cast<std::size_t>(e.halfedge) == edge;
    e.l = same_side ? w.b0 : offset - w.b1;
    e.r = same_side ? w.b1 : offset - w.b0;
    e.longest = (std::max)(w.distance_at_b0(), w.distance_at_b1());
  }

  // Unites the settled intervals of an edge that overlap or touch.
  static void merge_settled(std::vector<Entry>& entries)
  {
    std::stable_partition(entries.begin(), entries.end(), [](const Entry& e) { return e.window != null_index; });
    typename std::vector<Entry>::iterator first =
      std::find_if(entries.begin(), entries.end(), [](const Entry& e) { return e.window == null_index; });
    std::sort(first, entries.end(), [](const Entry& a, const Entry& b) { return a.l < b.l; });
    typename std::vector<Entry>::iterator last = first;
    for(typename std::vector<Entry>::iterator i = first; i != entries.end(); ++i) {
      if(i != first && !(i->l > last->r)) last->r = (std::max)(last->r, i->r);
      else if(i != first) *++last = *i;
    }
    if(first != entries.end()) entries.erase(last + 1, entries.end());
    if(entries.capacity() > 2 * entries.size() + 2) entries.shrink_to_fit();
  }

  static std::size_t edge_of(Index h, Index opposite)
  {
    return static_cast<std::size_t>(opposite == null_index || h < opposite ? h : opposite);
  }

  // A live window is removed from its list when the engine comes to it; a
  // propagated one is freed now.
  void remove(Index i, Window_arena<FT>& arena)
  {
    if(m_state[i] == State::live) m_state[i] = State::removed;
    else { m_state[i] = State::gone; arena.release(i); }
  }

  std::vector<std::vector<Entry> > m_edges;   // per edge, at its lower halfedge
  std::vector<State> m_state;                 // per arena slot
  std::vector<unsigned char> m_listed;        // per edge: in m_in_use
  std::vector<Index> m_in_use;                // every edge holding windows, and maybe others
  std::size_t m_windows = 0;                  // held, not settled
  std::size_t m_windows_after_settling = 0;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_EDGE_WINDOWS_H
