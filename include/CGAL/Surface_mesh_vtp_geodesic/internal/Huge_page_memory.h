// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Memory mapped straight from the system in 2 MiB pages, for the large
// arrays: the recorded windows (about 90 MB for a mesh of 75K faces, in
// Large_block) and the per-halfedge, per-face and per-vertex arrays of a
// large mesh (in vectors with Huge_page_allocator).  What such memory costs
// is its first touch, a page fault per 4 KiB page: on the project's 2-core
// virtual machines 9 microseconds each, 2.2 ms per MB, about as long as the
// propagation takes for the windows it records.  Memory advised as
// transparent huge pages (MADV_HUGEPAGE, effective where
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always")
// takes one fault per 2 MiB.
//
// It is mapped with mmap and given back with munmap, not taken from the
// heap: memory the heap recycles between objects is already mapped in 4 KiB
// pages (an earlier version, aligned operator new, made objects built one
// after another slower), and a mapping of its own is advised as a whole.
// Elsewhere than on Linux, under AddressSanitizer (whose checks need its own
// heap) or with CGAL_SURFACE_MESH_VTP_GEODESIC_NO_HUGE_PAGES defined, it is an
// ordinary allocation.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_HUGE_PAGE_MEMORY_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_HUGE_PAGE_MEMORY_H

#include <CGAL/disable_warnings.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CGAL_SURFACE_MESH_VTP_GEODESIC_ADDRESS_SANITIZER
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CGAL_SURFACE_MESH_VTP_GEODESIC_ADDRESS_SANITIZER
#endif

#if defined(__linux__) && !defined(CGAL_SURFACE_MESH_VTP_GEODESIC_ADDRESS_SANITIZER) && \
    !defined(CGAL_SURFACE_MESH_VTP_GEODESIC_NO_HUGE_PAGES)
#define CGAL_SURFACE_MESH_VTP_GEODESIC_MAPS_HUGE_PAGES
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

constexpr std::size_t huge_page_size = std::size_t(1) << 21;

// How much is mapped for `bytes`: whole huge pages if that leaves at most an
// eighth of `bytes` unused (the peak memory grows by no more), else whole
// small pages (the part after the last whole huge page then takes small
// pages, and nothing is wasted).
inline std::size_t mapped_bytes(std::size_t bytes)
{
  const std::size_t small_page_size = 4096;   // the kernel rounds up to its own in both calls
  const std::size_t huge = (bytes + huge_page_size - 1) / huge_page_size * huge_page_size;
  return huge - bytes <= bytes / 8 ? huge : (bytes + small_page_size - 1) / small_page_size * small_page_size;
}

// mapped_bytes(bytes) bytes, 2 MiB aligned, advised as huge pages (or just
// `bytes` from operator new).
inline void* map_huge_pages(std::size_t bytes)
{
#if defined(CGAL_SURFACE_MESH_VTP_GEODESIC_MAPS_HUGE_PAGES)
  bytes = mapped_bytes(bytes);
  // Mapped one huge page too long, so that a 2 MiB aligned part of the right size lies inside.
  const std::size_t mapped = bytes + huge_page_size;
  void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if(p == MAP_FAILED) throw std::bad_alloc();
  char* base = static_cast<char*>(p);
  char* aligned = base + (huge_page_size - reinterpret_cast<std::size_t>(base) % huge_page_size) % huge_page_size;
  if(aligned != base) munmap(base, std::size_t(aligned - base));
  const std::size_t tail = std::size_t(base + mapped - (aligned + bytes));
  if(tail != 0) munmap(aligned + bytes, tail);
#if defined(MADV_HUGEPAGE)
  madvise(aligned, bytes, MADV_HUGEPAGE);   // advice: nothing changes where it is declined
#endif
  return aligned;
#else
  return ::operator new(bytes);
#endif
}

inline void unmap_huge_pages(void* p, std::size_t bytes) noexcept
{
#if defined(CGAL_SURFACE_MESH_VTP_GEODESIC_MAPS_HUGE_PAGES)
  munmap(p, mapped_bytes(bytes));
#else
  (void)bytes;
  ::operator delete(p);
#endif
}

// An array of `size` default-constructed T (left uninitialized for plain
// records: each is written before it is read), mapped on its own.
template <class T>
class Large_block
{
public:
  Large_block() = default;   // no memory
  explicit Large_block(std::size_t size)
    : m_data(static_cast<T*>(map_huge_pages(size * sizeof(T)))), m_size(size), m_bytes(size * sizeof(T))
  {
    try {
      std::uninitialized_default_construct_n(m_data, m_size);   // nothing to do for plain records
    } catch(...) {
      release();
      throw;
    }
  }

  ~Large_block()
  {
    if(!m_data) return;
    std::destroy_n(m_data, m_size);
    release();
  }

  Large_block(Large_block&& other) noexcept
    : m_data(std::exchange(other.m_data, nullptr)), m_size(other.m_size), m_bytes(other.m_bytes) {}
  Large_block& operator=(Large_block&& other) noexcept
  {
    std::swap(m_data, other.m_data);
    std::swap(m_size, other.m_size);
    std::swap(m_bytes, other.m_bytes);
    return *this;
  }
  Large_block(const Large_block&) = delete;
  Large_block& operator=(const Large_block&) = delete;

  std::size_t size() const { return m_size; }
  std::size_t memory_bytes() const { return m_data ? mapped_bytes(m_bytes) : 0; }

  T* data() { return m_data; }
  T& operator[](std::size_t i) { return m_data[i]; }
  const T& operator[](std::size_t i) const { return m_data[i]; }

private:
  void release() { unmap_huge_pages(m_data, m_bytes); }

  T* m_data = nullptr;
  std::size_t m_size = 0;
  std::size_t m_bytes = 0;
};

// An allocator that maps arrays of at least 8/9 of a huge page on their
// own, as above (smaller ones, which would take no whole huge page, come
// from the heap).  Stateless: any two compare equal.
template <class T>
struct Huge_page_allocator
{
  typedef T value_type;

  Huge_page_allocator() = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept {}

  T* allocate(std::size_t n)
  {
    if(n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return is_large(n) ? static_cast<T*>(map_huge_pages(n * sizeof(T))) : std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept
  {
    if(is_large(n)) unmap_huge_pages(p, n * sizeof(T));
    else std::allocator<T>().deallocate(p, n);
  }

  template <class U>
  bool operator==(const Huge_page_allocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const Huge_page_allocator<U>&) const noexcept { return false; }

private:
  static bool is_large(std::size_t n) { return n * sizeof(T) / 8 * 9 >= huge_page_size; }
};

template <class T>
using Huge_page_vector = std::vector<T, Huge_page_allocator<T> >;

/*
  An array that lives in an Array_mapping, with the mapping's lifetime: a
  view, sized and placed by Array_mapping::map.
*/
template <class T>
class Mapped_array
{
public:
  std::size_t size() const { return m_size; }
  T& operator[](std::size_t i) { return m_data[i]; }
  const T& operator[](std::size_t i) const { return m_data[i]; }
  T* begin() { return m_data; }
  T* end() { return m_data + m_size; }
  const T* begin() const { return m_data; }
  const T* end() const { return m_data + m_size; }
  void fill(const T& value) { std::fill(begin(), end(), value); }

private:
  friend class Array_mapping;
  T* m_data = nullptr;
  std::size_t m_size = 0;
};

/*
  Arrays whose sizes are known together, one after another in one mapping
  (map_huge_pages): arrays too small for a huge page of their own share
  them, and the mapping's tail past its last whole huge page takes small
  pages unless a whole one wastes at most an eighth (mapped_bytes).  The
  arrays of a mesh of 75K faces (8 MB, none of them a huge page long) are
  so touched in about 100 page faults rather than 2,000, at 9 microseconds
  each on the project's virtual machines.

  map(lay_out) calls lay_out(place) twice, where place(array, n) makes
  `array` n value-initialized elements: once to measure, once to place.
  The arrays of the mapping mapped before are destroyed after the new ones
  are placed.
*/
class Array_mapping
{
public:
  Array_mapping() = default;
  Array_mapping(const Array_mapping&) = delete;
  Array_mapping& operator=(const Array_mapping&) = delete;
  ~Array_mapping() { destroy(); }

  template <class LayOut>
  void map(LayOut lay_out)
  {
    Measure measure;
    lay_out(measure);
    Array_mapping fresh;
    if(measure.bytes > 0) fresh.m_memory = Large_block<unsigned char>(measure.bytes);
    Place place{&fresh};
    lay_out(place);   // on an exception, `fresh` destroys what it placed (and the arrays are unusable)
    std::swap(m_memory, fresh.m_memory);
    std::swap(m_destroy, fresh.m_destroy);
  }

  std::size_t memory_bytes() const { return m_memory.memory_bytes(); }

private:
  static constexpr std::size_t alignment = 64;   // each array on a cache line of its own, from the mapping's start
  static std::size_t aligned(std::size_t bytes) { return (bytes + alignment - 1) / alignment * alignment; }

  struct Measure
  {
    std::size_t bytes = 0;
    template <class T>
    void operator()(Mapped_array<T>&, std::size_t n) { bytes = aligned(bytes) + n * sizeof(T); }
  };

  struct Place
  {
    Array_mapping* mapping;
    std::size_t bytes = 0;
    template <class T>
    void operator()(Mapped_array<T>& array, std::size_t n)
    {
      // (The mapping is 2 MiB aligned, operator new's fallback only to max_align_t.)
      static_assert(alignof(T) <= alignof(std::max_align_t), "Array_mapping: over-aligned element type");
      bytes = aligned(bytes);
      T* data = reinterpret_cast<T*>(mapping->m_memory.data() + bytes);
      std::uninitialized_value_construct_n(data, n);
      if(!std::is_trivially_destructible<T>::value)
        mapping->m_destroy.push_back(Destroy{data, n, [](void* p, std::size_t k) { std::destroy_n(static_cast<T*>(p), k); }});
      bytes += n * sizeof(T);
      array.m_data = data;
      array.m_size = n;
    }
  };

  struct Destroy
  {
    void* data;
    std::size_t size;
    void (*destroy)(void*, std::size_t);
  };

  void destroy() noexcept
  {
    for(const Destroy& d : m_destroy) d.destroy(d.data, d.size);
    m_destroy.clear();
  }

  Large_block<unsigned char> m_memory;
  std::vector<Destroy> m_destroy;   // the arrays of non-trivially destructible elements
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_HUGE_PAGE_MEMORY_H
