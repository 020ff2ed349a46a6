// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The propagation works on a flat copy of the mesh: halfedge h = 3*f + i runs
// from corner i to corner i+1 of face f, and carries the planar layout of its
// face in its own frame.  Building it once makes the hot loop independent of
// the FaceGraph model (Surface_mesh, Polyhedron_3, ...).

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_COMPACT_TRIANGLE_MESH_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_COMPACT_TRIANGLE_MESH_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Descriptor_indices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

inline Index next_halfedge(Index h) { return h - h % 3 + (h % 3 + 1) % 3; }
inline Index prev_halfedge(Index h) { return h - h % 3 + (h % 3 + 2) % 3; }
inline Index face_of(Index h) { return h / 3; }

template <class FT>
struct Compact_triangle_mesh
{
  std::size_t number_of_vertices = 0;
  std::size_t number_of_faces = 0;

  // Per halfedge.
  std::vector<Index> origin;     // vertex at the start of the halfedge
  std::vector<Index> opposite_halfedge;   // null_index on the border
  std::vector<FT> length;        // |AB|, identical on both sides of an edge
  std::vector<FT> apex_x;        // opposite vertex C in the frame of AB:
  std::vector<FT> apex_y;        // A = (0,0), B = (length,0), apex_y >= 0

  // Per vertex: the halfedges leaving it (one per incident face corner).
  std::vector<Index> corner_begin;
  std::vector<Index> corners;
  std::vector<unsigned char> is_pseudo_source;   // border, saddle, non-manifold, zero-area face

  // Vertex `v` of `tm` becomes vertex `vertex_index(v)`, in [0, nv): the
  // vertices given one index are one point of the surface (see
  // Surface_mesh_vtp_geodesic's `vertex_index_map`).  Faces are numbered in
  // the order of faces(tm), their halfedges from halfedge(f) on.
  template <class TriangleMesh, class VertexIndex, class VertexPointMap, class Traits>
  void build(const TriangleMesh& tm, VertexIndex vertex_index, std::size_t nv, VertexPointMap vpm, const Traits& traits)
  {
    typedef boost::graph_traits<TriangleMesh> GT;
    typedef typename GT::halfedge_descriptor halfedge_descriptor;
    typedef typename GT::face_descriptor face_descriptor;

    number_of_vertices = nv;
    number_of_faces = 0;
    for(face_descriptor fd : faces(tm)) { (void)fd; ++number_of_faces; }
    const std::size_t nh = 3 * number_of_faces;
    origin.assign(nh, null_index);
    opposite_halfedge.assign(nh, null_index);
    length.assign(nh, FT(0));
    apex_x.assign(nh, FT(0));
    apex_y.assign(nh, FT(0));

    Descriptor_indices<TriangleMesh, halfedge_descriptor> hid(tm, halfedges(tm));
    std::vector<halfedge_descriptor> first_halfedge;
    first_halfedge.reserve(number_of_faces);

    Index f = 0;
    for(face_descriptor fd : faces(tm)) {
      halfedge_descriptor h0 = halfedge(fd, tm);
      int k = 0;
      for(halfedge_descriptor h : halfedges_around_face(h0, tm)) {
        if(k == 3)
          throw std::invalid_argument("Surface_mesh_vtp_geodesic: the mesh has a face that is not a triangle");
        hid.set(h, 3 * f + k);
        origin[3 * f + k] = vertex_index(source(h, tm));
        ++k;
      }
      if(k != 3)
        throw std::invalid_argument("Surface_mesh_vtp_geodesic: the mesh has a face that is not a triangle");
      first_halfedge.push_back(h0);
      ++f;
    }

    typename Traits::Compute_triangle_layout_2 layout = traits.compute_triangle_layout_2_object();
    for(Index fi = 0; fi < static_cast<Index>(number_of_faces); ++fi) {
      halfedge_descriptor h = first_halfedge[fi];
      for(int k = 0; k < 3; ++k, h = next(h, tm)) {
        const Index ih = 3 * fi + k;
        halfedge_descriptor o = opposite(h, tm);
        if(!is_border(o, tm)) opposite_halfedge[ih] = hid.find(o);
        typename Traits::Triangle_layout_2 l =
          layout(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
        length[ih] = l.length;
        apex_x[ih] = l.apex_x;
        apex_y[ih] = l.apex_y;
      }
    }

    build_vertex_corners();
    classify_vertices(traits);
  }

  std::size_t memory_bytes() const
  {
    return (origin.capacity() + opposite_halfedge.capacity() + corner_begin.capacity() + corners.capacity()) * sizeof(Index) +
           (length.capacity() + apex_x.capacity() + apex_y.capacity()) * sizeof(FT) + is_pseudo_source.capacity();
  }

private:
  void build_vertex_corners()
  {
    corner_begin.assign(number_of_vertices + 1, 0);
    for(Index v : origin) ++corner_begin[v + 1];
    for(std::size_t v = 0; v < number_of_vertices; ++v) corner_begin[v + 1] += corner_begin[v];
    corners.assign(origin.size(), null_index);
    std::vector<Index> fill(corner_begin.begin(), corner_begin.end() - 1);
    for(Index h = 0; h < static_cast<Index>(origin.size()); ++h) corners[fill[origin[h]]++] = h;
  }

  // Shortest paths can bend only at border, saddle (angle sum above 2 pi)
  // and non-manifold vertices: those become pseudo-sources.  So do the
  // vertices of zero-area faces: no window crosses such a face, and a path
  // along it is a polyline through its vertices.
  template <class Traits>
  void classify_vertices(const Traits& traits)
  {
    is_pseudo_source.assign(number_of_vertices, 0);
    std::vector<unsigned char> seen(origin.size(), 0);
    for(std::size_t v = 0; v < number_of_vertices; ++v) {
      const Index b = corner_begin[v], e = corner_begin[v + 1];
      if(b == e) continue;
      double angle_sum = 0;
      bool border = false, degenerate = false;
      for(Index c = b; c < e; ++c) {
        const Index h = corners[c];
        const Index f0 = 3 * face_of(h);
        if(!(apex_y[f0] > FT(0)) || !(apex_y[f0 + 1] > FT(0)) || !(apex_y[f0 + 2] > FT(0))) degenerate = true;
        angle_sum += std::atan2(CGAL::to_double(apex_y[h]), CGAL::to_double(apex_x[h]));
        if(opposite_halfedge[h] == null_index || opposite_halfedge[prev_halfedge(h)] == null_index) border = true;
      }
      // A manifold interior vertex has a single fan: walking across the
      // incoming halfedges from one corner visits every corner.
      Index visited = 0;
      if(!border) {
        Index h = corners[b];
        do {
          seen[h] = 1;
          ++visited;
          h = opposite_halfedge[prev_halfedge(h)];
        } while(h != null_index && !seen[h]);
        for(Index c = b; c < e; ++c) seen[corners[c]] = 0;
      }
      const bool non_manifold = !border && visited != e - b;
      is_pseudo_source[v] = border || non_manifold || degenerate || traits.is_saddle_angle_sum(angle_sum);
    }
  }
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_COMPACT_TRIANGLE_MESH_H
