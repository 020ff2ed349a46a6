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
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_type_basic.h>   // CGAL::sqrt and to_double of the basic number types
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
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

  // The mesh is stored scaled by a power of two that brings its largest edge
  // vector component into [1/2, 1): exact, so distances scale exactly with
  // the input over the whole range of the number type (and are bit-identical
  // across power-of-two scales), and no square of a length overflows or
  // underflows.  Lengths given by the user are multiplied by `length_scale`,
  // lengths returned to the user by `length_unit`.
  FT length_scale = FT(1);
  FT length_unit = FT(1);

  // The per-halfedge and per-vertex arrays below, in one mapping of huge pages (see Huge_page_memory.h).
  Array_mapping arrays;

  // Per halfedge.
  Mapped_array<Index> origin;     // vertex at the start of the halfedge
  Mapped_array<Index> opposite_halfedge;   // null_index on the border
  Mapped_array<FT> length;        // |AB|, identical on both sides of an edge
  Mapped_array<FT> apex_x;        // opposite vertex C in the frame of AB:
  Mapped_array<FT> apex_y;        // A = (0,0), B = (length,0), apex_y >= 0
  // Where windows on the halfedge measure from (see frame()): 0 at its
  // origin, 1 at its end.
  Mapped_array<unsigned char> anchored_at_end;

  /*
    The frame windows on halfedge h (from A to B, apex C) are given in: x
    along AB, the face on the side y > 0, and its origin at A, or at B where
    the edge is far longer than the geometry at B (anchored_at_end[h]).
    Coordinates are known to rounding relative to their distance from the
    origin: a window near B of an edge 1e16 times longer than the edges at B
    would lose every digit in a frame from A.  The two sides of such an edge
    measure from the same end, so that the twin of a point is exactly
    twin_offset(h) - x (0 - x there, L - x on an edge measured from each
    side's own origin).
  */
  struct Frame
  {
    FT a, b;     // x of A and of B: 0 and L, or -L and 0
    FT cx, cy;   // C
  };
  Frame frame(Index h) const
  {
    const FT& L = length[h];
    if(!anchored_at_end[h]) return Frame{FT(0), L, apex_x[h], apex_y[h]};
    // C from B, read off the layout of the halfedge from B (A is its apex):
    // L - apex_x would be as coarse as the frame from A.
    const Index hn = next_halfedge(h);
    return Frame{-L, FT(0), -(length[hn] * apex_x[hn]) / L, apex_y[h]};
  }
  FT origin_x(Index h) const { return anchored_at_end[h] ? -length[h] : FT(0); }
  FT end_x(Index h) const { return anchored_at_end[h] ? FT(0) : length[h]; }
  // Whether both sides of h's edge measure from one of its ends, the fine
  // end of a long edge: positions there are known relative to their own
  // size, elsewhere to the edge's length.
  bool is_measured_from_its_fine_end(Index h) const
  {
    const Index o = opposite_halfedge[h];
    return anchored_at_end[h] || (o != null_index && anchored_at_end[o]);
  }
  FT twin_offset(Index h) const { return is_measured_from_its_fine_end(h) ? FT(0) : length[h]; }

  /*
    The frame of `twin`, the twin of the side AC (left) or CB (right) of the
    face of h, as a rigid motion of the frame of h (which is `fr`): a point
    (x, y) there is ((x - ox) ux + (y - oy) uy, (y - oy) ux - (x - ox) uy)
    in the twin's frame, the face beyond that side at y > 0.  The directions
    are read off the layouts of the halfedges from A and from B, never from
    the difference of two coordinates: (L - cx) / |CB| would lose every
    digit when CB is far shorter than L (a needle's tip).  Undefined for a
    side of length 0 (left) or an input edge of length 0 (right: the motion
    is then the identity).
  */
  struct Frame_motion
  {
    FT ox, oy, ux, uy;
    void apply(const FT& x, const FT& y, FT& tx, FT& ty) const
    {
      const FT dx = x - ox, dy = y - oy;
      tx = dx * ux + dy * uy;
      ty = dy * ux - dx * uy;
    }
  };
  Frame_motion motion_to_side(Index h, const Frame& fr, bool left, Index twin) const
  {
    const Index side = left ? prev_halfedge(h) : next_halfedge(h);
    const bool from_end = anchored_at_end[twin];
    Frame_motion m;
    if(left) {
      // From A (or C) along AC.
      if(from_end) { m.ox = fr.cx; m.oy = fr.cy; } else { m.ox = fr.a; m.oy = FT(0); }
      m.ux = apex_x[h] / length[side]; m.uy = apex_y[h] / length[side];
    } else {
      // From C (or B) along CB.
      const FT& L = length[h];
      if(from_end) { m.ox = fr.b; m.oy = FT(0); } else { m.ox = fr.cx; m.oy = fr.cy; }
      m.ux = L > FT(0) ? apex_x[side] / L : FT(1); m.uy = L > FT(0) ? -apex_y[side] / L : FT(0);
    }
    return m;
  }

  // Per vertex: the halfedges leaving it (one per incident face corner).
  Mapped_array<Index> corner_begin;
  Mapped_array<Index> corners;
  Mapped_array<unsigned char> is_pseudo_source;   // border, saddle, non-manifold, zero-area face

  // A vertex of a zero-area face can lie inside an edge of a face across
  // it (a flap glued on an edge, a T-junction closed by a sliver): paths
  // leave it straight into that face.  Sorted by face; empty on most meshes.
  struct Vertex_on_edge
  {
    Index vertex, face;
    std::array<FT, 3> barycentric;   // the vertex as a point of the face
  };
  std::vector<Vertex_on_edge> vertices_on_edges;
  std::vector<Index> vertices_on_edges_by_vertex;   // positions in vertices_on_edges, by vertex

  // The faces of an edge-connected component are consecutive (see
  // renumber_for_locality()): component k starts at face component_begin[k]
  // and has component_interior_edges[k] edges of two faces.  A ray crosses
  // only those, each at most once on a shortest path.
  std::vector<Index> component_begin;
  std::vector<std::size_t> component_interior_edges;
  std::size_t interior_edges_of_component_of(Index f) const
  {
    const auto next = std::upper_bound(component_begin.begin(), component_begin.end(), f);
    return component_interior_edges[static_cast<std::size_t>(next - component_begin.begin()) - 1];
  }

  template <class Function>
  void for_each_vertex_on_an_edge_of(Index f, Function fn) const
  {
    const auto first = std::lower_bound(vertices_on_edges.begin(), vertices_on_edges.end(), f,
                                        [](const Vertex_on_edge& e, Index g) { return e.face < g; });
    for(auto it = first; it != vertices_on_edges.end() && it->face == f; ++it) fn(*it);
  }

  template <class Function>
  void for_each_edge_holding_vertex(Index v, Function fn) const
  {
    const auto first = std::lower_bound(vertices_on_edges_by_vertex.begin(), vertices_on_edges_by_vertex.end(), v,
                                        [this](Index i, Index w) { return vertices_on_edges[i].vertex < w; });
    for(auto it = first; it != vertices_on_edges_by_vertex.end() && vertices_on_edges[*it].vertex == v; ++it)
      fn(vertices_on_edges[*it]);
  }

  // How build() renumbered the input for locality.
  struct Numbering
  {
    Huge_page_vector<Index> vertex;       // by given vertex index: the internal one
    Huge_page_vector<Index> input_face;   // by internal face: its position in faces(tm)
  };

  // Vertex `v` of `tm` is given the index `vertex_index(v)`, in [0, nv): the
  // vertices given one index are one point of the surface (see
  // Surface_mesh_vtp_geodesic's `vertex_index_map`).  Faces and vertices are
  // then renumbered for locality (see renumber_for_locality()); halfedge
  // 3f + k of internal face f is the k-th from halfedge(f) on.
  template <class TriangleMesh, class VertexIndex, class VertexPointMap, class Traits>
  Numbering build(const TriangleMesh& tm, VertexIndex vertex_index, std::size_t nv, VertexPointMap vpm, const Traits& traits)
  {
    typedef boost::graph_traits<TriangleMesh> GT;
    typedef typename GT::halfedge_descriptor halfedge_descriptor;
    typedef typename GT::face_descriptor face_descriptor;

    number_of_vertices = nv;
    number_of_faces = 0;
    for(face_descriptor fd : faces(tm)) { (void)fd; ++number_of_faces; }
    const std::size_t nh = 3 * number_of_faces;
    arrays.map([&](auto& place) {
      place(origin, nh); place(opposite_halfedge, nh);
      place(length, nh); place(apex_x, nh); place(apex_y, nh); place(anchored_at_end, nh);
      place(corner_begin, nv + 1); place(corners, nh); place(is_pseudo_source, nv);
    });
    // In the order of faces(tm) until renumbered, in a mapping of their own
    // (given back at the end: freed to the heap, they would stay resident).
    Array_mapping scratch;
    Mapped_array<Index> given_origin, given_opposite;
    Mapped_array<halfedge_descriptor> first_halfedge;
    scratch.map([&](auto& place) { place(given_origin, nh); place(given_opposite, nh); place(first_halfedge, number_of_faces); });
    given_opposite.fill(null_index);

    Descriptor_indices<TriangleMesh, halfedge_descriptor> hid(tm, halfedges(tm));

    Index f = 0;
    for(face_descriptor fd : faces(tm)) {
      halfedge_descriptor h0 = halfedge(fd, tm);
      int k = 0;
      for(halfedge_descriptor h : halfedges_around_face(h0, tm)) {
        if(k == 3)
          throw std::invalid_argument("Surface_mesh_vtp_geodesic: the mesh has a face that is not a triangle");
        hid.set(h, 3 * f + k);
        given_origin[3 * f + k] = vertex_index(source(h, tm));
        ++k;
      }
      if(k != 3)
        throw std::invalid_argument("Surface_mesh_vtp_geodesic: the mesh has a face that is not a triangle");
      first_halfedge[f] = h0;
      ++f;
    }

    for(Index fi = 0; fi < static_cast<Index>(number_of_faces); ++fi) {
      halfedge_descriptor h = first_halfedge[fi];
      for(int k = 0; k < 3; ++k, h = next(h, tm)) {
        halfedge_descriptor o = opposite(h, tm);
        if(!is_border(o, tm)) given_opposite[3 * fi + k] = hid.find(o);
      }
    }
    Numbering numbering = renumber_for_locality(given_origin, given_opposite);

    choose_scale(tm, first_halfedge, vpm);
    typename Traits::Compute_triangle_layout_2 layout = traits.compute_triangle_layout_2_object();
    for(Index fi = 0; fi < static_cast<Index>(number_of_faces); ++fi) {
      halfedge_descriptor h = first_halfedge[numbering.input_face[fi]];
      for(int k = 0; k < 3; ++k, h = next(h, tm)) {
        const Index ih = 3 * fi + k;
        const auto& p = get(vpm, source(h, tm));
        const auto& q = get(vpm, target(h, tm));
        typename Traits::Triangle_layout_2 l = layout(p, q, get(vpm, target(next(h, tm), tm)), length_scale);
        // Length 0 between distinct points: its square underflowed beside
        // the face's other edges.
        if(!(l.length > FT(0)) && p != q) {
          double d = 0;
          for(int i = 0; i < 3; ++i) d = (std::max)(d, std::abs(CGAL::to_double(p[i]) - CGAL::to_double(q[i])));
          throw_edge_too_short_to_square(d * CGAL::to_double(length_scale));
        }
        length[ih] = l.length;
        apex_x[ih] = l.apex_x;
        apex_y[ih] = l.apex_y;
      }
    }

    refuse_edges_too_short_to_square();
    build_vertex_corners();
    choose_frame_anchors(traits.frame_anchor_ratio());
    classify_vertices(traits);
    find_vertices_on_edges();
    return numbering;
  }

  std::size_t memory_bytes() const
  {
    return arrays.memory_bytes() + component_begin.capacity() * sizeof(Index) +
           component_interior_edges.capacity() * sizeof(std::size_t);
  }

private:
  void find_vertices_on_edges();

  // Faces in breadth-first order across edges, vertices in the order those
  // faces reach them.  The propagation moves from a face to its neighbours:
  // in file order they can lie far apart in the per-face and per-halfedge
  // arrays (the faces around a vertex of bunny00.off span a median of 45K
  // face indices), in this order they are close.  Only the numbering
  // changes: every face keeps its halfedges.  It fills `origin` and
  // `opposite_halfedge` from those `given` in the order of the input faces.
  template <class Array>
  Numbering renumber_for_locality(const Array& given_origin, const Array& given_opposite)
  {
    const Index nf = static_cast<Index>(number_of_faces);
    Numbering numbering;
    Huge_page_vector<Index>& order = numbering.input_face;
    order.reserve(nf);
    Huge_page_vector<Index> new_face(nf, null_index);
    component_begin.clear();
    for(Index seed = 0; seed < nf; ++seed) {
      if(new_face[seed] != null_index) continue;
      component_begin.push_back(static_cast<Index>(order.size()));
      new_face[seed] = static_cast<Index>(order.size());
      order.push_back(seed);
      for(std::size_t q = order.size() - 1; q < order.size(); ++q)
        for(Index h = 3 * order[q]; h < 3 * order[q] + 3; ++h) {
          const Index o = given_opposite[h];
          if(o == null_index || new_face[face_of(o)] != null_index) continue;
          new_face[face_of(o)] = static_cast<Index>(order.size());
          order.push_back(face_of(o));
        }
    }
    Huge_page_vector<Index>& new_vertex = numbering.vertex;
    new_vertex.assign(number_of_vertices, null_index);
    Index next_vertex = 0;
    for(Index f : order)
      for(Index h = 3 * f; h < 3 * f + 3; ++h)
        if(new_vertex[given_origin[h]] == null_index) new_vertex[given_origin[h]] = next_vertex++;
    for(Index& v : new_vertex)
      if(v == null_index) v = next_vertex++;   // on no face

    auto new_halfedge = [&](Index h) { return 3 * new_face[face_of(h)] + h % 3; };
    for(Index h = 0; h < static_cast<Index>(given_origin.size()); ++h) {
      origin[new_halfedge(h)] = new_vertex[given_origin[h]];
      opposite_halfedge[new_halfedge(h)] = given_opposite[h] == null_index ? null_index : new_halfedge(given_opposite[h]);
    }
    component_interior_edges.assign(component_begin.size(), 0);
    for(std::size_t k = 0; k < component_begin.size(); ++k) {
      const Index end = k + 1 < component_begin.size() ? component_begin[k + 1] : nf;
      for(Index h = 3 * component_begin[k]; h < 3 * end; ++h)
        if(opposite_halfedge[h] != null_index) ++component_interior_edges[k];
      component_interior_edges[k] /= 2;
    }
    return numbering;
  }

  // The propagation squares lengths and distances.  The mesh being scaled to
  // about 1 across, an edge shorter than the shortest length with a normal
  // square (2^-511 of the mesh for double) would have its square, and the
  // distances near it, lost to underflow: refused (length 0 is fine between
  // coincident points; between distinct ones, the layout refuses it).
  void refuse_edges_too_short_to_square() const
  {
    const double shortest = shortest_length_with_a_normal_square<FT>();
    for(const FT& l : length)
      if(l > FT(0) && CGAL::to_double(l) < shortest) throw_edge_too_short_to_square(CGAL::to_double(l));
  }

  [[noreturn]] static void throw_edge_too_short_to_square(double l)
  {
    char message[200];
    std::snprintf(message, sizeof message,
                  "Surface_mesh_vtp_geodesic: an edge is about %.3g of the mesh's size, less than the %.3g "
                  "whose square the number type holds (zero-length edges are accepted)", l, shortest_length_with_a_normal_square<FT>());
    throw std::invalid_argument(message);
  }

  // The power of two of `length_scale`, from the coordinates of the faces'
  // corners (in double: only their magnitude matters).
  template <class TriangleMesh, class Halfedges, class VertexPointMap>
  void choose_scale(const TriangleMesh& tm, const Halfedges& first_halfedge, VertexPointMap vpm)
  {
    double largest = 0;
    for(const auto& h0 : first_halfedge) {
      auto h = h0;
      for(int k = 0; k < 3; ++k, h = next(h, tm)) {
        const auto& p = get(vpm, source(h, tm));
        const auto& q = get(vpm, target(h, tm));
        for(int i = 0; i < 3; ++i) {
          const double c = CGAL::to_double(p[i]);
          if(!std::isfinite(c))
            throw std::invalid_argument("Surface_mesh_vtp_geodesic: a vertex point has a coordinate that is not finite");
          largest = (std::max)(largest, std::abs(CGAL::to_double(q[i]) / 2 - c / 2));   // halves: no overflow
        }
      }
    }
    int exponent = 0;
    if(largest > 0) { std::frexp(largest, &exponent); ++exponent; }   // 2 largest in [2^(e-1), 2^e)
    exponent = (std::min)((std::max)(exponent, -1020), 1023);            // both factors finite
    length_scale = FT(std::ldexp(1., -exponent));
    length_unit = FT(std::ldexp(1., exponent));
  }

  void build_vertex_corners()
  {
    corner_begin.fill(0);
    for(Index v : origin) ++corner_begin[v + 1];
    for(std::size_t v = 0; v < number_of_vertices; ++v) corner_begin[v + 1] += corner_begin[v];
    std::vector<Index> fill(corner_begin.begin(), corner_begin.end() - 1);
    for(Index h = 0; h < static_cast<Index>(origin.size()); ++h) corners[fill[origin[h]]++] = h;
  }

  // A halfedge is measured from its end B if its edge is more than `ratio`
  // times longer than the shortest edge at B, and that is shorter than the
  // shortest at its origin (see frame()): the frames of both sides then
  // have their origin at B.
  // (Per face, the corner k fixed: no division by 3 per halfedge.  The two
  // edges of a face at a corner are all its edges at that vertex.)
  void choose_frame_anchors(double ratio)
  {
    const Index nf = static_cast<Index>(number_of_faces);
    Huge_page_vector<FT> shortest(number_of_vertices, internal::infinity<FT>());
    for(Index f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
        for(const FT& l : { length[3 * f + k], length[3 * f + (k + 2) % 3] })
          if(l > FT(0) && l < shortest[origin[3 * f + k]]) shortest[origin[3 * f + k]] = l;
    for(Index f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k) {
        const Index h = 3 * f + k;
        const FT& at_end = shortest[origin[3 * f + (k + 1) % 3]];
        anchored_at_end[h] = at_end < shortest[origin[h]] && length[h] > FT(ratio) * at_end;
      }
  }

  // Whether an edge of the face of h through its origin is shorter than
  // `tolerance` times the face's longest edge (a zero-length edge, or one
  // so short that rays through its other end have no accurate direction).
  bool has_a_short_edge_at(Index h, double tolerance) const
  {
    const Index f0 = 3 * face_of(h);
    const FT longest = (std::max)((std::max)(length[f0], length[f0 + 1]), length[f0 + 2]);
    return length[h] < FT(tolerance) * longest || length[prev_halfedge(h)] < FT(tolerance) * longest;
  }

  // Shortest paths can bend only at border, saddle (angle sum above 2 pi)
  // and non-manifold vertices: those become pseudo-sources.  So do the
  // vertices of zero-area faces (no window crosses such a face, and a path
  // along it is a polyline through its vertices), the ends of edges too
  // short for the directions through them to be accurate, and the tips of
  // corners narrower than the saddle tolerance: a vertex taken for flat may
  // be a saddle by that much, and its shadow, which no window covers, may
  // then hold the whole corner (a fan of needles along a line, whose far
  // vertices only paths through the tip reach).
  template <class Traits>
  void classify_vertices(const Traits& traits)
  {
    const double proximity = traits.relative_vertex_proximity_tolerance();
    const double narrowest_corner = 6.283185307179586476925286766559 * traits.relative_saddle_angle_tolerance();
    Huge_page_vector<unsigned char> seen(origin.size(), 0);
    for(std::size_t v = 0; v < number_of_vertices; ++v) {
      const Index b = corner_begin[v], e = corner_begin[v + 1];
      if(b == e) continue;
      double angle_sum = 0;
      bool border = false, degenerate = false;
      for(Index c = b; c < e; ++c) {
        const Index h = corners[c];
        if(is_zero_area_face(*this, face_of(h))) degenerate = true;
        if(has_a_short_edge_at(h, proximity)) degenerate = true;
        const double angle = std::atan2(CGAL::to_double(apex_y[h]), CGAL::to_double(apex_x[h]));
        if(angle < narrowest_corner) degenerate = true;
        angle_sum += angle;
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

// The barycentric coordinates of the corner of face h / 3 where h starts.
template <class FT>
std::array<FT, 3> corner_barycentric(Index h)
{
  std::array<FT, 3> b{{FT(0), FT(0), FT(0)}};   // FT() is NaN for Gmpfr
  b[h % 3] = FT(1);
  return b;
}

// A point of face f from corner i, in the axes of its halfedge h = 3f + i:
// corner i at the origin, corner i+1 at (length, 0), corner i+2 at the apex.
template <class FT>
void point_from_origin(const Compact_triangle_mesh<FT>& mesh, Index h, const std::array<FT, 3>& b, FT& x, FT& y)
{
  const int i = h % 3;
  x = b[(i + 1) % 3] * mesh.length[h] + b[(i + 2) % 3] * mesh.apex_x[h];
  y = b[(i + 2) % 3] * mesh.apex_y[h];
}

// The distance from a point of face f to the corner halfedge h = 3f + i starts at.
template <class FT>
FT distance_to_origin(const Compact_triangle_mesh<FT>& mesh, Index h, const std::array<FT, 3>& b)
{
  FT x, y;
  point_from_origin(mesh, h, b, x, y);
  return CGAL::sqrt(x * x + y * y);
}

// The same point in the frame of the windows on h (see
// Compact_triangle_mesh::frame): corner i at (frame.a, 0), corner i+1 at
// (frame.b, 0), corner i+2 at the apex.
template <class FT>
void point_in_halfedge_frame(const Compact_triangle_mesh<FT>& mesh, Index h,
                             const std::array<FT, 3>& b, FT& x, FT& y)
{
  if(!mesh.anchored_at_end[h]) { point_from_origin(mesh, h, b, x, y); return; }
  const int i = h % 3;
  const typename Compact_triangle_mesh<FT>::Frame fr = mesh.frame(h);
  x = b[(i + 2) % 3] * fr.cx - b[i] * mesh.length[h];
  y = b[(i + 2) % 3] * fr.cy;
}

// As in the pseudo-source classification: a face with a zero apex height
// (a zero-length edge has the other two along one line).
template <class FT>
bool is_zero_area_face(const Compact_triangle_mesh<FT>& mesh, Index f)
{
  return !(mesh.apex_y[3 * f] > FT(0)) || !(mesh.apex_y[3 * f + 1] > FT(0)) || !(mesh.apex_y[3 * f + 2] > FT(0));
}

// Calls fn(face, barycentric) for every face a point of face f lies in: f,
// the face across the edge it lies on, and, where a face has zero area (its
// points lie on its edges' common line), the faces across each edge whose
// segment holds the point, on through zero-area faces.  A path from or to
// the point may leave through any of them.
template <class FT, class Function>
void for_each_face_holding(const Compact_triangle_mesh<FT>& mesh, Index f, const std::array<FT, 3>& b, Function fn)
{
  std::vector<std::pair<Index, std::array<FT, 3> > > faces(1, std::make_pair(f, b));
  for(std::size_t k = 0; k < faces.size(); ++k) {
    const Index g = faces[k].first;
    const std::array<FT, 3> bg = faces[k].second;
    fn(g, bg);
    const bool flat = is_zero_area_face(mesh, g);
    if(!flat && k > 0) continue;   // entered through the edge holding the point
    for(int i = 0; i < 3; ++i) {
      const Index h = 3 * g + i, o = mesh.opposite_halfedge[h];
      if(o == null_index) continue;
      FT t;   // the point's parameter along h, if it lies on h
      if(!flat) {
        if(bg[(i + 2) % 3] != FT(0)) continue;
        t = bg[(i + 1) % 3];
      } else {
        if(!(mesh.length[h] > FT(0))) continue;
        FT x, y;
        point_from_origin(mesh, h, bg, x, y);
        t = x / mesh.length[h];
        if(t < FT(0) || t > FT(1)) continue;
      }
      const Index n = face_of(o);
      bool seen = false;
      for(const auto& e : faces) seen = seen || e.first == n;
      if(seen) continue;
      const int j = o % 3;   // o runs from the end of h to its origin
      std::array<FT, 3> bn;
      bn[j] = t;
      bn[(j + 1) % 3] = FT(1) - t;
      bn[(j + 2) % 3] = FT(0);
      faces.push_back(std::make_pair(n, bn));
    }
  }
}

template <class FT>
void Compact_triangle_mesh<FT>::find_vertices_on_edges()
{
  vertices_on_edges.clear();
  for(std::size_t v = 0; v < number_of_vertices; ++v)
    for(Index c = corner_begin[v]; c < corner_begin[v + 1]; ++c) {
      const Index h = corners[c];
      if(!is_zero_area_face(*this, face_of(h))) continue;
      for_each_face_holding(*this, face_of(h), corner_barycentric<FT>(h), [&](Index g, const std::array<FT, 3>& b) {
        if(is_zero_area_face(*this, g) || b[0] == FT(1) || b[1] == FT(1) || b[2] == FT(1)) return;
        for(const Vertex_on_edge& e : vertices_on_edges)
          if(e.vertex == Index(v) && e.face == g) return;
        vertices_on_edges.push_back(Vertex_on_edge{Index(v), g, b});
      });
    }
  std::sort(vertices_on_edges.begin(), vertices_on_edges.end(),
            [](const Vertex_on_edge& a, const Vertex_on_edge& b) { return a.face < b.face; });
  vertices_on_edges_by_vertex.resize(vertices_on_edges.size());
  for(std::size_t i = 0; i < vertices_on_edges.size(); ++i) vertices_on_edges_by_vertex[i] = Index(i);
  std::stable_sort(vertices_on_edges_by_vertex.begin(), vertices_on_edges_by_vertex.end(),
                   [this](Index a, Index b) { return vertices_on_edges[a].vertex < vertices_on_edges[b].vertex; });
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_COMPACT_TRIANGLE_MESH_H
