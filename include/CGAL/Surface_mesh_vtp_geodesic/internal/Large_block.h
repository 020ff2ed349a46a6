// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Large blocks of memory written once, soon after they are allocated (the
// recorded windows: about 100 MB for a mesh of 75K faces).  Their cost is
// the first touch, a page fault per 4 KiB page: measured on the 2-core
// virtual machines of this project, filling 93 MB takes 0.21 s that way,
// 0.08 s with 2 MiB pages.  So on Linux a block is aligned to 2 MiB and
// advised as transparent huge pages (MADV_HUGEPAGE, effective where
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always");
// elsewhere, or where the kernel declines, it is an ordinary allocation.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_LARGE_BLOCK_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_LARGE_BLOCK_H

#include <CGAL/disable_warnings.h>

#include <cstddef>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// An array of `size` default-constructed T, in a block of its own.
template <class T>
class Large_block
{
public:
  static constexpr std::size_t huge_page_size = std::size_t(1) << 21;

  explicit Large_block(std::size_t size) : m_size(size)
  {
    const std::size_t bytes = size * sizeof(T);
    void* p = ::operator new(bytes, std::align_val_t(huge_page_size));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);   // advice: nothing changes where it is declined
#endif
    m_data = static_cast<T*>(p);
    try {
      std::uninitialized_default_construct_n(m_data, size);
    } catch(...) {
      ::operator delete(p, std::align_val_t(huge_page_size));
      throw;
    }
  }
  ~Large_block()
  {
    std::destroy_n(m_data, m_size);
    ::operator delete(m_data, std::align_val_t(huge_page_size));
  }
  Large_block(const Large_block&) = delete;
  Large_block& operator=(const Large_block&) = delete;

  T& operator[](std::size_t i) { return m_data[i]; }
  const T& operator[](std::size_t i) const { return m_data[i]; }

private:
  T* m_data;
  std::size_t m_size;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_LARGE_BLOCK_H
