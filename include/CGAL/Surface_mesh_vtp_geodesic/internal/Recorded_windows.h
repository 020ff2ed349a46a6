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

#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// A window as it entered the face of its halfedge (frame of that halfedge).
// The cached end distances and the keys matter only while propagating.
template <class FT>
struct Recorded_window
{
  FT b0, b1, px, py, sigma;
  Index source;
  Index next;   // the next window recorded on the same halfedge
};

// One singly linked list per halfedge, in blocks of records: no sorting
// after the propagation, no copying while it grows (fresh memory is what
// costs, measured: a doubling vector took twice the time of blocks), and a
// reset keeps the blocks for the next propagation.  The blocks are large
// ones (Huge_page_memory.h: huge pages where the system has them).
template <class FT>
class Recorded_windows
{
public:
  typedef Recorded_window<FT> Record;

  void reset(std::size_t number_of_halfedges)
  {
    m_size = 0;
    m_head.assign(number_of_halfedges, null_index);
  }

  // w, whose paths come from the source at position `source` of the request.
  void add(Index h, const Window<FT>& w, Index source)
  {
    if((m_size >> block_bits) == m_blocks.size()) m_blocks.emplace_back(block_size);
    record(static_cast<Index>(m_size)) = Record{w.b0, w.b1, w.px, w.py, w.sigma, source, m_head[h]};
    m_head[h] = static_cast<Index>(m_size++);
  }

  std::size_t size() const { return m_size; }
  std::size_t memory_bytes() const
  {
    std::size_t bytes = m_head.capacity() * sizeof(Index);
    for(const Large_block<Record>& b : m_blocks) bytes += b.memory_bytes();
    return bytes;
  }

  // Calls fn(record) for every window that entered the face of h through h.
  template <class Function>
  void for_each(Index h, Function fn) const
  {
    for(Index r = m_head[h]; r != null_index; r = record(r).next) fn(record(r));
  }

private:
  // 6 MiB, three huge pages, of records of doubles.
  static constexpr std::size_t block_bits = 17, block_size = std::size_t(1) << block_bits;

  Record& record(Index r) { return m_blocks[std::size_t(r) >> block_bits][std::size_t(r) & (block_size - 1)]; }
  const Record& record(Index r) const { return m_blocks[std::size_t(r) >> block_bits][std::size_t(r) & (block_size - 1)]; }

  std::vector<Large_block<Record> > m_blocks;
  std::size_t m_size = 0;
  std::vector<Index> m_head;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_RECORDED_WINDOWS_H
