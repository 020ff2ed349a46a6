// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Everything one propagation changes, besides its result: per vertex and per
// face, the windows alive, the wavefront and the work queued.  The engine
// (Window_propagation.h) reads the mesh (Compact_triangle_mesh.h), shared
// read-only between threads, and owns one state, reset at the start of each
// propagation and reused by the next: the memory stays per thread, not per
// field.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_STATE_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_STATE_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Edge_windows.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_one_split.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Wavefront.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT>
struct Propagation_state
{
  // The per-vertex and per-face arrays below and the wavefront's per-halfedge
  // ones, in one mapping of huge pages (see Huge_page_memory.h), kept for the
  // next propagation on a mesh of the same size.
  Array_mapping arrays;
  std::size_t mapped_vertices = 0, mapped_halfedges = 0;

  // Per vertex.
  Mapped_array<unsigned char> popped;
  // Vertices that emit windows besides the mesh's pseudo-sources: the
  // vertex sources, and the corners a point source is too close to for the
  // directions of its rays through them to be accurate.
  Mapped_array<unsigned char> emits;
  Mapped_array<FT> emitted_sigma;         // the distance a vertex last emitted windows at
  Mapped_array<unsigned char> is_target;
  std::size_t targets_left = 0;          // stop vertices not popped yet

  // Per face: the pop that added the face to the traversed area, 0 while it
  // is not in it (pops count from 1).
  Mapped_array<std::uint32_t> visit_epoch;
  std::uint32_t epoch = 1;
  bool is_visited(Index f) const { return visit_epoch[f] != 0; }
  bool secondary = false;                // propagating inside the area rather than across the new faces

  Window_arena<FT> arena;
  Lineage_table<FT> lineages;
  Wavefront<FT> wavefront;
  std::deque<std::pair<Index, Window_list> > geodesic_update;   // lists to propagate across visited faces
  std::vector<Index> emissions;                                 // vertices about to emit

  // Per rule set.
  std::vector<Apex_occupant<FT> > occupants;   // one angle one split, per halfedge
  Edge_windows<FT> edge_windows;               // edge trimming (VTP-MMP)
  std::unordered_map<Index, std::vector<Window<FT> > > along_line;   // pencils along zero-area faces, per halfedge entered

  void reset(std::size_t number_of_vertices, std::size_t number_of_halfedges, bool one_angle_one_split,
             bool edge_trimming, bool with_errors)
  {
    if(mapped_vertices != number_of_vertices || mapped_halfedges != number_of_halfedges) {
      arrays.map([&](auto& place) {
        place(popped, number_of_vertices); place(emits, number_of_vertices);
        place(emitted_sigma, number_of_vertices); place(is_target, number_of_vertices);
        place(visit_epoch, number_of_halfedges / 3);
        wavefront.place_arrays(place, number_of_halfedges);
      });
      mapped_vertices = number_of_vertices;
      mapped_halfedges = number_of_halfedges;
    }
    popped.fill(0);
    emits.fill(0);
    emitted_sigma.fill(internal::infinity<FT>());
    is_target.fill(0);
    visit_epoch.fill(0);
    epoch = 1;
    secondary = false;
    wavefront.reset();
    arena.clear();
    lineages.reset(with_errors);
    geodesic_update.clear();
    emissions.clear();
    if(one_angle_one_split) occupants.assign(number_of_halfedges, Apex_occupant<FT>());
    along_line.clear();
    if(edge_trimming) edge_windows.reset(number_of_halfedges);
    targets_left = 0;
  }

  // Bytes held between propagations (the vectors keep their capacity).
  std::size_t memory_bytes() const
  {
    std::size_t per_edge = occupants.capacity() * sizeof(Apex_occupant<FT>) + edge_windows.memory_bytes();
    for(const auto& e : along_line) per_edge += sizeof(e) + e.second.capacity() * sizeof(Window<FT>);
    return arrays.memory_bytes() + wavefront.memory_bytes() + per_edge + arena.memory_bytes() + lineages.memory_bytes();
  }
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PROPAGATION_STATE_H
