// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// A window (Mitchell-Mount-Papadimitriou, Surazhsky et al. 2005), the
// lineages windows pass on, and the arena that stores them.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

typedef std::int32_t Index;
const Index null_index = -1;

/*
  A pencil of straight (unfolded) shortest paths from a pseudo-source crossing
  the interval [b0, b1] of a halfedge, about to enter the halfedge's face.

  Coordinates are those of the halfedge frame: origin at the source vertex of
  the halfedge, x along the halfedge, the face on the side y > 0.  The
  pseudo-source (px, py) is unfolded into that frame and lies in y <= 0.
  The distance at a point x of the interval is sigma + |(px,py) - (x,0)|;
  d0 and d1 cache |p - b0| and |p - b1|.

  [k0, k1] bounds the "boundary keys" of the rays, their entry points on the
  boundary of the face last crossed (see Rule_pairwise_window_check.h); the
  key of the ray ending at b0 (resp. b1) is exactly k0 (resp. k1) while
  exact0 (resp. exact1) holds.

  `lineage` is what the window's paths share with every window they came
  from or lead to: the source they come from and, in an approximation, how
  far their distances may be below the true ones (see Lineage_table).
*/
template <class FT>
struct Window
{
  FT b0, b1;
  FT d0, d1;
  FT px, py;
  FT sigma;
  FT k0, k1;
  // exact0 and exact1, then what the rays crossed (a shortest path crosses
  // an edge at most once, see Window_propagation::emit_part): one word.
  std::uint32_t exact0 : 1, exact1 : 1;
  std::uint32_t pivot_at_origin : 1;   // the end of the window's halfedge that `turns` goes round
  std::uint32_t turns : 8;             // edges crossed in a row round one vertex (0: none yet), saturating
  std::uint32_t hops_left : 21;        // edges it may still cross (max_hops: no limit), see Window_propagation::emit_part
  Index lineage;      // its source and error bound, see Lineage_table
  Index prev, next;   // intrusive doubly linked window list

  Window() : exact0(0), exact1(0), pivot_at_origin(0), turns(0), hops_left(0) {}

  static const std::uint32_t max_turns = 255, max_hops = (1u << 21) - 1;

  FT distance_at_b0() const { return sigma + d0; }
  FT distance_at_b1() const { return sigma + d1; }
};

/*
  Where the paths of a window come from, passed on unchanged to the windows
  they propagate into: the position of their source in the request, and the
  approximation's accumulated error bound (the xi of Window_merging.h),
  which only a merge changes.  An exact propagation (no error) keeps the
  source's position itself in Window::lineage; an approximate one keeps the
  index of an entry here, one per emission and per merge.  A window is then
  88 bytes rather than 96: less memory traffic in the hot loop, measurably
  faster on large meshes.
*/
template <class FT>
class Lineage_table
{
public:
  // `with_errors`: an approximation, whose windows carry error bounds.
  void reset(bool with_errors)
  {
    m_with_errors = with_errors;
    m_entries.clear();
  }

  Index make(Index source, const FT& error)
  {
    CGAL_assertion(m_with_errors || error == FT(0));
    if(!m_with_errors) return source;
    m_entries.push_back(Entry{source, error});
    return static_cast<Index>(m_entries.size() - 1);
  }

  Index source(Index lineage) const { return m_with_errors ? m_entries[lineage].source : lineage; }
  FT error(Index lineage) const { return m_with_errors ? m_entries[lineage].error : FT(0); }

  std::size_t memory_bytes() const { return m_entries.capacity() * sizeof(Entry); }

private:
  struct Entry
  {
    Index source;
    FT error;
  };
  bool m_with_errors = false;
  std::vector<Entry> m_entries;
};

// The smallest distance on the interval of w (at the foot of its
// pseudo-source, or at an end): distances only grow along its rays, so
// nothing it reaches is nearer.
template <class FT>
FT nearest_distance(const Window<FT>& w)
{
  return (w.px >= w.b0 && w.px <= w.b1) ? w.sigma - w.py : (std::min)(w.distance_at_b0(), w.distance_at_b1());
}

// A window list: the head and tail of an intrusive list in the arena.
struct Window_list
{
  Index head = null_index;
  Index tail = null_index;
  bool empty() const { return head == null_index; }
};

/*
  Windows live in one vector, recycled through a free list: propagating a
  window frees it, so memory follows the number of live windows, not the
  number ever created.
*/
template <class FT>
class Window_arena
{
public:
  typedef internal::Window<FT> Window;

  Index allocate(const Window& w)
  {
    Index i;
    if(m_free.empty()) {
      i = static_cast<Index>(m_windows.size());
      m_windows.push_back(w);
    } else {
      i = m_free.back();
      m_free.pop_back();
      m_windows[i] = w;
    }
    if(++m_live > m_peak_live) m_peak_live = m_live;
    return i;
  }

  void release(Index i) { m_free.push_back(i); --m_live; }

  Window& operator[](Index i) { return m_windows[i]; }
  const Window& operator[](Index i) const { return m_windows[i]; }

  // List operations.
  void push_back(Window_list& l, const Window& w)
  {
    Index i = allocate(w);
    link_back(l, i);
  }
  void link_back(Window_list& l, Index i)
  {
    m_windows[i].next = null_index;
    m_windows[i].prev = l.tail;
    if(l.tail == null_index) l.head = i; else m_windows[l.tail].next = i;
    l.tail = i;
  }
  void unlink(Window_list& l, Index i)
  {
    Window& w = m_windows[i];
    if(w.prev == null_index) l.head = w.next; else m_windows[w.prev].next = w.next;
    if(w.next == null_index) l.tail = w.prev; else m_windows[w.next].prev = w.prev;
  }
  // Appends `r` to `l`; `r` is left empty.
  void splice_back(Window_list& l, Window_list& r)
  {
    if(r.empty()) return;
    if(l.empty()) { l = r; }
    else {
      m_windows[l.tail].next = r.head;
      m_windows[r.head].prev = l.tail;
      l.tail = r.tail;
    }
    r = Window_list();
  }
  void release_list(Window_list& l)
  {
    for(Index i = l.head; i != null_index; ) { Index n = m_windows[i].next; release(i); i = n; }
    l = Window_list();
  }

  std::size_t peak_live() const { return m_peak_live; }
  std::size_t memory_bytes() const
  {
    return m_windows.capacity() * sizeof(Window) + m_free.capacity() * sizeof(Index);
  }

  // Forgets every window but keeps the storage for the next propagation.
  void clear()
  {
    m_windows.clear();
    m_free.clear();
    m_live = 0;
    m_peak_live = 0;
  }

private:
  Huge_page_vector<Window> m_windows;
  std::vector<Index> m_free;
  std::size_t m_live = 0;
  std::size_t m_peak_live = 0;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_H
