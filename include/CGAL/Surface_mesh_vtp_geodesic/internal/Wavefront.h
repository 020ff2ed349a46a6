// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The wavefront of a propagation (Qin et al. 2016, Section 5): the window
// lists waiting on the halfedges directed into faces not traversed yet,
// and the queue that chooses what joins the traversed area next.  VTP's
// vertex-sorted management pops the vertex of smallest distance, with all
// its faces; FTP's face-sorted one the face whose apex the waiting windows
// reach first.  Both queues break ties by index, so equal keys never
// collide and the order is deterministic.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WAVEFRONT_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WAVEFRONT_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
class Wavefront
{
public:
  // Its per-halfedge arrays, laid out by the owner's Array_mapping (see Huge_page_memory.h).
  template <class Place>
  void place_arrays(Place& place, std::size_t number_of_halfedges)
  {
    place(m_waiting, number_of_halfedges);
    place(m_is_listed, number_of_halfedges);
  }

  void reset()
  {
    m_waiting.fill(Window_list());
    m_waiting_lists = 0;
    m_is_listed.fill(0);
    m_listed.clear();
    m_vertices = Queue();
    m_faces = Queue();
  }

  // ------------------------------------------------------------------
  // The lists waiting on halfedges

  // The list waiting on h (empty if none), to merge a new one into.
  Window_list& waiting(Index h) { return m_waiting[h]; }

  // `list` starts waiting on h, where none waits.
  void start_waiting(Index h, const Window_list& list)
  {
    m_waiting[h] = list;
    ++m_waiting_lists;
    if(!m_is_listed[h]) { m_is_listed[h] = 1; m_listed.push_back(h); }
  }

  // The list waiting on h, which stops waiting (h's face joins the traversed area).
  Window_list take(Index h)
  {
    const Window_list list = m_waiting[h];
    if(!list.empty()) { m_waiting[h] = Window_list(); --m_waiting_lists; }
    return list;
  }

  std::size_t waiting_lists() const { return m_waiting_lists; }

  // Calls visit(h) for every halfedge where a list still waits, in halfedge
  // order (as a scan of all would give, but only over the listed ones: a
  // search towards a goal gets here often, with few windows left); every
  // list is taken by then.
  template <class Function>
  void take_every_list(Function visit)
  {
    std::sort(m_listed.begin(), m_listed.end());
    for(Index h : m_listed) {
      m_is_listed[h] = 0;
      if(!m_waiting[h].empty()) visit(h);
    }
    m_listed.clear();
    m_waiting_lists = 0;
  }

  // ------------------------------------------------------------------
  // The queues

  void push_vertex(const FT& distance, Index v) { m_vertices.push(std::make_pair(distance, v)); }
  void push_face(const FT& key, Index f) { m_faces.push(std::make_pair(key, f)); }

  // The next vertex (or face) of the queue, skipping the entries `outdated`
  // rejects; false when none is left.
  template <class Outdated>
  bool pop_vertex(Index& v, Outdated outdated) { return pop(m_vertices, v, outdated); }
  template <class Outdated>
  bool pop_face(Index& f, Outdated outdated) { return pop(m_faces, f, outdated); }

  // No distance found from now on is below this: every future window
  // descends from a waiting one (distances grow along rays), or comes from
  // a vertex still in the queue; between pops nothing else is alive.
  // `cost` grows by the work done.
  template <class Outdated>
  FT lower_bound(const Window_arena<FT>& arena, Outdated outdated, std::size_t& cost)
  {
    while(!m_vertices.empty() && outdated(m_vertices.top().first, m_vertices.top().second)) m_vertices.pop();
    FT bound = m_vertices.empty() ? internal::infinity<FT>() : m_vertices.top().first;
    std::size_t kept = 0;
    for(Index h : m_listed) {
      if(m_waiting[h].empty()) { m_is_listed[h] = 0; continue; }
      m_listed[kept++] = h;
      for(Index i = m_waiting[h].head; i != null_index; i = arena[i].next, ++cost)
        bound = (std::min)(bound, nearest_distance(arena[i]));
    }
    cost += m_listed.size();
    m_listed.resize(kept);
    return bound;
  }

  std::size_t memory_bytes() const
  {
    return m_listed.capacity() * sizeof(Index);   // and its arrays in the owner's mapping
  }

private:
  typedef std::pair<FT, Index> Entry;   // key, then vertex or face
  typedef std::priority_queue<Entry, Huge_page_vector<Entry>, std::greater<Entry> > Queue;

  template <class Outdated>
  static bool pop(Queue& queue, Index& i, Outdated outdated)
  {
    while(!queue.empty()) {
      const Entry top = queue.top();
      queue.pop();
      if(outdated(top.first, top.second)) continue;
      i = top.second;
      return true;
    }
    return false;
  }

  Mapped_array<Window_list> m_waiting;   // per halfedge
  std::size_t m_waiting_lists = 0;
  Mapped_array<unsigned char> m_is_listed;   // per halfedge: in m_listed
  std::vector<Index> m_listed;              // a superset of the halfedges where a list waits
  Queue m_vertices;   // vertex-sorted: tentative distances; face-sorted: only for lower_bound
  Queue m_faces;      // face-sorted: the distance to the apex through the windows that wait in front
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WAVEFRONT_H
