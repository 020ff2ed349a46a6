// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_TRIANGLE_SOUP_TO_SURFACE_MESH_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_TRIANGLE_SOUP_TO_SURFACE_MESH_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  What `triangle_soup_to_surface_mesh()` did to make a triangle soup a `Surface_mesh`.
*/
struct Triangle_soup_conversion
{
  /// the soup vertex of every vertex of the mesh, by the mesh's vertex index: vertex `i < points.size()`
  /// is soup vertex `i`, the copies made by splitting come after. Passed to `Surface_mesh_vtp_geodesic`
  /// as its `vertex_index_map` (see `soup_vertex_map()`), it glues every copy back to its original.
  std::vector<std::size_t> soup_vertex;
  /// the faces whose orientation was reversed, in increasing order
  std::vector<std::size_t> flipped_faces;
  /// the soup vertices where several fans of faces meet (non-manifold vertices), each split into one
  /// vertex per fan, in increasing order
  std::vector<std::size_t> split_vertices;
};

namespace internal {

// The message for a polygon that is not a triangle, shared with readers that
// refuse such a face before it reaches triangle_soup_to_surface_mesh();
// `where` may locate it in a file (" (line 7)").
inline std::string non_triangle_face_message(std::size_t face, std::size_t size, const std::string& where = std::string())
{
  return "face " + std::to_string(face) + where + " has " + std::to_string(size) +
         " vertices, not 3 (only triangle meshes are supported)";
}

// Union-find over the corners of the faces (3 f + k), to group the faces
// around a vertex into fans.
class Corner_sets
{
public:
  explicit Corner_sets(std::size_t n) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), std::uint32_t(0)); }
  std::uint32_t find(std::uint32_t c)
  {
    while(m_parent[c] != c) c = m_parent[c] = m_parent[m_parent[c]];
    return c;
  }
  void unite(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if(a != b) m_parent[(std::max)(a, b)] = (std::min)(a, b);   // the root is the set's first corner
  }

private:
  std::vector<std::uint32_t> m_parent;
};

} // namespace internal

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef

  Builds `mesh` from a triangle soup -- points and triangles given by point
  indices, as read from a file -- without welding points, so that the file's
  numbering survives: vertex `i` of `mesh` is `points[i]` (isolated points
  included, duplicate points stay distinct vertices) and face `f` of `mesh`
  is `triangles[f]`, with `halfedge(f, mesh)` ending at its first corner: the
  targets of the face's halfedges from there on are its corners in the
  soup's order (going backwards, with `prev`, for a face that was reversed).

  A soup that a halfedge data structure cannot hold as it is, but that is a
  surface, is repaired:
  - faces are oriented consistently, by a breadth-first walk over the edges
    shared by two faces; in each connected component, the orientation that
    reverses the fewest faces is chosen (ties: the component's first face
    keeps its own), and face `f` `(a, b, c)` becomes `(a, c, b)`;
  - a vertex where several fans of faces meet (two boundary loops touching,
    two closed surfaces sharing one vertex) is split into one vertex per fan:
    the fan of the vertex's first face keeps the vertex, the others get
    copies at the same point, numbered from `points.size()` on in the order
    of their first face.

  Passing `conversion.soup_vertex` as the `vertex_index_map` of
  `Surface_mesh_vtp_geodesic` glues the copies back: geodesics pass through
  the split vertices as through the soup's single vertex.

  \tparam PointRange a random access range of points convertible to `Point`
  \tparam TriangleRange a random access range of random access ranges of integers (the faces)
  \tparam Point the point type of the `Surface_mesh`

  \param points the points of the soup
  \param triangles the faces of the soup, each as three indices into `points`
  \param mesh the output; its previous content is discarded
  \returns what was done: the soup vertex of every mesh vertex, the reversed faces, the split vertices

  \throws std::invalid_argument with a one-line message, on a soup that is no
  orientable triangle surface:
  - a face that is not a triangle, or has an index that is negative or not in [0, `points.size()`);
  - a face with a repeated vertex index (for example `(0, 0, 1)`);
  - a point with a coordinate that is not a finite number;
  - an edge shared by three faces or more (the message names the edge's
    vertices and the number of faces);
  - a non-orientable surface (a Möbius strip, for example);
  - more vertices or faces than the propagation's 32-bit indices can number.
*/
template <class PointRange, class TriangleRange, class Point>
Triangle_soup_conversion triangle_soup_to_surface_mesh(const PointRange& points, const TriangleRange& triangles,
                                                       Surface_mesh<Point>& mesh)
{
  typedef std::uint32_t Id;
  const std::size_t nv = std::size(points), nf = std::size(triangles);
  // The propagation numbers halfedges 3 f + k and vertices (copies included) with 32-bit signed integers.
  const std::size_t limit = static_cast<std::size_t>((std::numeric_limits<std::int32_t>::max)());
  if(nf > limit / 3)
    throw std::invalid_argument("the mesh has " + std::to_string(nf) + " faces, more than the " +
                                std::to_string(limit / 3) + " this implementation can number");
  if(nv > limit)
    throw std::invalid_argument("the mesh has " + std::to_string(nv) + " vertices, more than the " +
                                std::to_string(limit) + " this implementation can number");

  for(std::size_t v = 0; v < nv; ++v) {
    const Point p(points[v]);
    for(int i = 0; i < 3; ++i)
      if(!std::isfinite(CGAL::to_double(p[i])))
        throw std::invalid_argument("vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
  }

  // The soup's triangles, checked.
  std::vector<std::array<Id, 3> > corner(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& t = triangles[f];
    const std::size_t size = std::size(t);
    if(size != 3) throw std::invalid_argument(internal::non_triangle_face_message(f, size));
    for(int k = 0; k < 3; ++k) {
      const auto i = t[k];
      bool negative = false;
      if constexpr(std::is_signed<std::decay_t<decltype(i)> >::value) negative = i < 0;
      if(negative || static_cast<std::size_t>(i) >= nv)
        throw std::invalid_argument("face " + std::to_string(f) + ": vertex index " + std::to_string(i) +
                                    " is out of range (the mesh has " + std::to_string(nv) + " vertices)");
      corner[f][k] = static_cast<Id>(i);
    }
    for(int k = 0; k < 3; ++k)
      if(corner[f][k] == corner[f][(k + 1) % 3])
        throw std::invalid_argument("face " + std::to_string(f) + " has the vertex " + std::to_string(corner[f][k]) +
                                    " twice (a degenerate face)");
  }

  // Edges: the sides 3 f + k (from corner k to corner k+1) sorted by their
  // unordered pair of vertices; two equal neighbours are one edge of two faces.
  const std::size_t ns = 3 * nf;
  auto edge_key = [&](std::size_t s) {
    const Id a = corner[s / 3][s % 3], b = corner[s / 3][(s % 3 + 1) % 3];
    return (std::uint64_t((std::min)(a, b)) << 32) | (std::max)(a, b);
  };
  std::vector<std::pair<std::uint64_t, Id> > sides(ns);
  for(std::size_t s = 0; s < ns; ++s) sides[s] = std::make_pair(edge_key(s), static_cast<Id>(s));
  std::sort(sides.begin(), sides.end());
  const Id none = (std::numeric_limits<Id>::max)();
  std::vector<Id> twin(ns, none);   // the other side of an edge of two faces
  for(std::size_t i = 0; i < ns;) {
    std::size_t j = i + 1;
    while(j < ns && sides[j].first == sides[i].first) ++j;
    if(j - i > 2)
      throw std::invalid_argument("the edge between vertices " + std::to_string(sides[i].first >> 32) + " and " +
                                  std::to_string(sides[i].first & 0xffffffffu) + " is shared by " +
                                  std::to_string(j - i) + " faces (at most 2 can share an edge)");
    if(j - i == 2) {
      twin[sides[i].second] = sides[i + 1].second;
      twin[sides[i + 1].second] = sides[i].second;
    }
    i = j;
  }
  std::vector<std::pair<std::uint64_t, Id> >().swap(sides);
  auto runs_forward = [&](Id s) { return corner[s / 3][s % 3] < corner[s / 3][(s % 3 + 1) % 3]; };

  // Orientation: two faces sharing an edge must run along it in opposite
  // directions; a breadth-first walk per component fixes each face's flip.
  Triangle_soup_conversion conversion;
  std::vector<signed char> flip(nf, -1);
  std::vector<Id> component;
  for(std::size_t first = 0; first < nf; ++first) {
    if(flip[first] >= 0) continue;
    component.assign(1, static_cast<Id>(first));
    flip[first] = 0;
    std::size_t flipped = 0;
    for(std::size_t next = 0; next < component.size(); ++next) {
      const Id f = component[next];
      for(int k = 0; k < 3; ++k) {
        const Id s = 3 * f + k, t = twin[s];
        if(t == none) continue;
        const Id g = t / 3;
        const signed char wanted = flip[f] ^ (runs_forward(s) == runs_forward(t) ? 1 : 0);
        if(flip[g] < 0) {
          flip[g] = wanted;
          flipped += static_cast<std::size_t>(wanted);
          component.push_back(g);
        } else if(flip[g] != wanted) {
          throw std::invalid_argument("the mesh is not orientable (like a Möbius strip): its faces cannot be "
                                      "oriented consistently across their shared edges");
        }
      }
    }
    if(2 * flipped > component.size())
      for(Id f : component) flip[f] ^= 1;
  }
  for(std::size_t f = 0; f < nf; ++f)
    if(flip[f]) conversion.flipped_faces.push_back(f);

  // Fans: the corners around a vertex joined across the edges of two faces.
  internal::Corner_sets fans(ns);
  auto corner_at = [&](Id f, Id v) {
    const Id k = corner[f][0] == v ? 0 : corner[f][1] == v ? 1 : 2;
    return 3 * f + k;
  };
  for(Id s = 0; s < static_cast<Id>(ns); ++s) {
    const Id t = twin[s];
    if(t == none || t < s) continue;
    for(const Id v : { corner[s / 3][s % 3], corner[s / 3][(s % 3 + 1) % 3] })
      fans.unite(corner_at(s / 3, v), corner_at(t / 3, v));
  }
  std::vector<Id>().swap(twin);

  // One vertex per fan: the first fan of a vertex keeps it, the others get copies.
  conversion.soup_vertex.resize(nv);
  std::iota(conversion.soup_vertex.begin(), conversion.soup_vertex.end(), std::size_t(0));
  std::vector<Id> first_fan(nv, none), vertex_of_fan(ns, none);
  std::vector<std::array<std::size_t, 3> > mesh_triangles(nf);
  for(Id c = 0; c < static_cast<Id>(ns); ++c) {
    const Id v = corner[c / 3][c % 3], fan = fans.find(c);
    if(first_fan[v] == none) first_fan[v] = fan;
    if(fan == first_fan[v]) vertex_of_fan[fan] = v;
    else if(vertex_of_fan[fan] == none) {
      if(conversion.soup_vertex.size() > limit)
        throw std::invalid_argument("splitting the non-manifold vertices makes more vertices than the " +
                                    std::to_string(limit) + " this implementation can number");
      vertex_of_fan[fan] = static_cast<Id>(conversion.soup_vertex.size());
      conversion.soup_vertex.push_back(v);
      conversion.split_vertices.push_back(v);
    }
    mesh_triangles[c / 3][c % 3] = vertex_of_fan[fan];
  }
  std::sort(conversion.split_vertices.begin(), conversion.split_vertices.end());
  conversion.split_vertices.erase(std::unique(conversion.split_vertices.begin(), conversion.split_vertices.end()),
                                  conversion.split_vertices.end());
  for(std::size_t f = 0; f < nf; ++f)
    if(flip[f]) std::swap(mesh_triangles[f][1], mesh_triangles[f][2]);

  std::vector<Point> mesh_points;
  mesh_points.reserve(conversion.soup_vertex.size());
  for(std::size_t v : conversion.soup_vertex) mesh_points.push_back(Point(points[v]));
  mesh.clear();
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(mesh_points, mesh_triangles, mesh);
  // Euler::add_face drops a face it cannot add: that would be a bug above.
  if(num_faces(mesh) != nf || num_vertices(mesh) != mesh_points.size())
    throw std::logic_error("triangle_soup_to_surface_mesh: the oriented, split soup is not a polygon mesh");
  // Each face's halfedge ends at the soup's first corner, which the flip
  // above keeps first (polygon_soup_to_polygon_mesh's own choice: keeping it
  // keeps the propagation's layout, hence its windows, as they were).
  typedef typename Surface_mesh<Point>::Face_index Face_index;
  typedef typename Surface_mesh<Point>::Vertex_index Vertex_index;
  for(std::size_t f = 0; f < nf; ++f) {
    const Face_index fd(static_cast<typename Surface_mesh<Point>::size_type>(f));
    auto h = mesh.halfedge(fd);
    while(mesh.target(h) != Vertex_index(mesh_triangles[f][0])) h = mesh.next(h);
    mesh.set_halfedge(fd, h);
  }
  return conversion;
}

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef
  `conversion.soup_vertex` as a readable property map from the vertices of the
  converted mesh, for the `vertex_index_map` named parameter of
  `Surface_mesh_vtp_geodesic`; it refers to `conversion`, which must outlive it.
*/
inline auto soup_vertex_map(const Triangle_soup_conversion& conversion)
{
  return CGAL::make_property_map(conversion.soup_vertex);
}

} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_TRIANGLE_SOUP_TO_SURFACE_MESH_H
