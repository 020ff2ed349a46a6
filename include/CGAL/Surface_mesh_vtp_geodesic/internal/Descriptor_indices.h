// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Dense indices of the vertices, faces or halfedges of a const graph.
//
// CGAL's dynamic property maps of a const Surface_mesh are sized by
// num_vertices() but indexed by the descriptor's position in the mesh's
// arrays, which goes beyond num_vertices() while removed elements are not
// collected: writing the indices of such a mesh there runs out of bounds.
// Descriptors that know their position (`idx()`) get a vector sized by the
// largest position instead; the others (Polyhedron_3 handles, ...) a dynamic
// property map, which hashes them.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DESCRIPTOR_INDICES_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DESCRIPTOR_INDICES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class T, class = void>
struct Has_position : std::false_type {};
template <class T>
struct Has_position<T, decltype(void(std::declval<const T&>().idx()))> : std::true_type {};

template <class Graph, class Descriptor> struct Dynamic_index_tag;
template <class Graph>
struct Dynamic_index_tag<Graph, typename boost::graph_traits<Graph>::vertex_descriptor>
{ typedef CGAL::dynamic_vertex_property_t<Index> type; };
template <class Graph>
struct Dynamic_index_tag<Graph, typename boost::graph_traits<Graph>::face_descriptor>
{ typedef CGAL::dynamic_face_property_t<Index> type; };
template <class Graph>
struct Dynamic_index_tag<Graph, typename boost::graph_traits<Graph>::halfedge_descriptor>
{ typedef CGAL::dynamic_halfedge_property_t<Index> type; };

// Maps each descriptor of a range to an Index; `find` gives null_index for
// a descriptor that was never given one (where that can be told cheaply).
template <class Graph, class Descriptor, bool by_position = Has_position<Descriptor>::value>
class Descriptor_indices
{
public:
  template <class Range>
  Descriptor_indices(const Graph& g, const Range& range)
  {
    std::size_t size = 0;
    for(const Descriptor& d : range) size = (std::max)(size, std::size_t(d.idx()) + 1);
    m_index.assign(size, null_index);
  }
  void set(const Descriptor& d, Index i) { m_index[d.idx()] = i; }
  Index find(const Descriptor& d) const
  {
    return std::size_t(d.idx()) < m_index.size() ? m_index[d.idx()] : null_index;
  }
  std::size_t memory_bytes() const { return m_index.capacity() * sizeof(Index); }

private:
  Huge_page_vector<Index> m_index;
};

template <class Graph, class Descriptor>
class Descriptor_indices<Graph, Descriptor, false>
{
  typedef typename Dynamic_index_tag<Graph, Descriptor>::type Tag;
  typedef typename boost::property_map<Graph, Tag>::const_type Map;

public:
  template <class Range>
  Descriptor_indices(const Graph& g, const Range&) : m_map(get(Tag(), g)) {}
  void set(const Descriptor& d, Index i) { put(m_map, d, i); }
  Index find(const Descriptor& d) const { return get(m_map, d); }
  std::size_t memory_bytes() const { return 0; }   // not known: a hash table inside the map

private:
  Map m_map;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_DESCRIPTOR_INDICES_H
