// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The windows that entered each face during a propagation.  Together with
// the vertex distances and the sources they define the exact distance field
// inside every face, from which point queries, shortest paths and isolines
// are answered after the propagation.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RECORDED_WINDOWS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RECORDED_WINDOWS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// A window as it entered the face of its halfedge (frame of that halfedge):
// five numbers, all a query needs (the cached end distances and the keys
// matter only while propagating).
template <class FT>
struct Recorded_window
{
  FT b0, b1, px, py, sigma;
};

// An array that grows by blocks of `huge_pages` huge pages each
// (Huge_page_memory.h: mapped as huge pages where the system has them),
// never moving what it holds: no copying while it grows (fresh memory is what
// costs, measured: a doubling vector took twice the time of blocks), and a
// clear keeps the blocks for the next use.  A block holds as many elements
// as fit, so no page is left half used (blocks of 2^17 records of five
// doubles, 5 MiB, took small pages, and 19 % more time).
template <class T, std::size_t huge_pages>
class Block_array
{
public:
  void clear() { m_size = 0; }
  std::size_t size() const { return m_size; }

  T& push_back(const T& t)
  {
    if(m_size == m_blocks.size() * block_size) m_blocks.emplace_back(block_size);
    return (*this)[m_size++] = t;
  }

  T& operator[](std::size_t i) { return m_blocks[i / block_size][i % block_size]; }
  const T& operator[](std::size_t i) const { return m_blocks[i / block_size][i % block_size]; }

  std::size_t memory_bytes() const
  {
    std::size_t bytes = m_blocks.capacity() * sizeof(Large_block<T>);
    for(const Large_block<T>& b : m_blocks) bytes += b.memory_bytes();
    return bytes;
  }

private:
  static constexpr std::size_t block_size = huge_pages * huge_page_size / sizeof(T);

  std::vector<Large_block<T> > m_blocks;
  std::size_t m_size = 0;
};

/*
  The records of a halfedge are runs of consecutive records, one per time
  its window list crossed the face (about once: 1.9M records in 118K runs
  on bunny00.off), chained from the newest.  A record is then its five
  numbers, not a link to the next and its source as well (40 bytes, not
  48), and the source is kept apart only when there are several.
*/
template <class FT>
class Recorded_windows
{
public:
  typedef Recorded_window<FT> Record;

  void reset(std::size_t number_of_halfedges, std::size_t number_of_sources)
  {
    m_records.clear();
    m_sources.clear();
    m_runs.clear();
    m_head.assign(number_of_halfedges, null_index);
    m_several_sources = number_of_sources > 1;
  }

  // The windows of h's list, about to cross the face of h, are added next.
  void begin_list(Index h)
  {
    m_open = &m_runs.push_back(Run{static_cast<Index>(m_records.size()), 0, m_head[h]});
    m_head[h] = static_cast<Index>(m_runs.size() - 1);
  }

  // w, whose paths come from the source at position `source` of the request.
  void add(const Window<FT>& w, Index source)
  {
    m_records.push_back(Record{w.b0, w.b1, w.px, w.py, w.sigma});
    if(m_several_sources) m_sources.push_back(source);
    ++m_open->size;
  }

  std::size_t size() const { return m_records.size(); }
  std::size_t memory_bytes() const
  {
    return m_records.memory_bytes() + m_sources.memory_bytes() + m_runs.memory_bytes() +
           m_head.capacity() * sizeof(Index);
  }

  // Calls fn(record, source) for every window that entered the face of h
  // through h, the newest first.
  template <class Function>
  void for_each(Index h, Function fn) const
  {
    for(Index run = m_head[h]; run != null_index; run = m_runs[run].older) {
      const Run& records = m_runs[run];
      for(Index r = records.first + records.size; r-- > records.first;)
        fn(m_records[r], m_several_sources ? m_sources[r] : Index(0));
    }
  }

private:
  struct Run
  {
    Index first, size;   // records first, ..., first + size - 1
    Index older;         // the run recorded before on the same halfedge
  };

  Block_array<Record, 3> m_records;
  Block_array<Index, 1> m_sources;   // of each record, when there are several sources
  Block_array<Run, 1> m_runs;
  Run* m_open = nullptr;             // the run of the list being added (blocks do not move)
  std::vector<Index> m_head;         // the newest run of each halfedge
  bool m_several_sources = false;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RECORDED_WINDOWS_H
