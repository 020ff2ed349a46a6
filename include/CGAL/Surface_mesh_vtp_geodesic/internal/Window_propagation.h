// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// The propagation engine: vertex-oriented triangle propagation (Qin et al.
// 2016, Algorithm 1 and Section 5), with the rule sets and wavefront
// managements of pruning_rules.h.  It reads the preprocessed mesh
// (Compact_triangle_mesh.h), changes only its Propagation_state.h (the
// wavefront in Wavefront.h), and writes a Propagation_result
// (Propagation_request.h).
//
// The traversed area R is a set of visited faces.  Windows wait on halfedges
// of the wavefront ("pending", directed into a face not yet visited) until a
// vertex of that face is popped from the priority queue; popping a vertex
// adds its unvisited faces to R and runs the geodesic update: window lists
// directed into visited faces are propagated across them (FIFO queue W,
// Rules 1 and 2), until they are pruned or reach the wavefront again, where
// they merge with the lists waiting there (Rule 3 / order-free merge).
//
// Correctness does not depend on the order: every pruning is sound (see the
// rule headers), every window is propagated until pruned or stopped by the
// border, and a pseudo-source (border, saddle or non-manifold vertex) emits
// windows again whenever its distance improves after it emitted.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_PROPAGATION_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_PROPAGATION_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Distance_margin.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Goal_bound.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/One_point_sources.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Propagation_request.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Propagation_state.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Recorded_windows.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_checking_with_vertices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_one_split.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_two_sides.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_pairwise_window_check.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_window_trimming.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window_merging.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

template <class FT, class Traits>
class Window_propagation
{
  typedef typename Traits::Pruning_rules Rules;   // compile-time switches, see pruning_rules.h
  typedef typename Traits::Secondary_merge Secondary_merge;
  typedef typename Traits::Wavefront_management Management;
  typedef internal::Window<FT> Window;
  typedef Compact_triangle_mesh<FT> Mesh;
  // The traits' comparison, ties below 8 ulps of the length of the edge whose frame the lengths are in.
  typedef Comparison_with_absolute_tie<typename Traits::Path_length_comparison, FT> Margin_in_frame;
  // The edge-resident windows are freed by their edge, not by a merge.
  static_assert(!(Rules::edge_trimming && Rules::rules_2_3), "edge trimming replaces Rules 2 and 3");

  // Which side of its input edge a list leaves through; it fixes where the
  // list goes in the list already waiting on the output edge.
  enum class Side { left, right };

  // How the windows of a list enter the face being crossed.
  enum class Pencil { none, rays, along_line };

public:
  Window_propagation(const Mesh& mesh, const Traits& traits)
    : m_mesh(mesh),
      m_relative_length_tolerance(FT(traits.relative_window_length_tolerance())),
      m_relative_proximity_tolerance(FT(traits.relative_vertex_proximity_tolerance())),
      m_beside_the_source(FT(1000) * m_relative_proximity_tolerance),
      m_rounding(FT(8 * DBL_EPSILON * relative_precision<FT>())),
      m_margin(traits.path_length_comparison_object())
  {}

  static FT infinity() { return internal::infinity<FT>(); }

  // Rule 2 checks a new window against the last kept one (the paper) and
  // against this many before it.  Measured on bunny00.off: 0 gives 2.9M
  // propagations, 2 gives 2.0M; more saves little and costs time.
  static const std::size_t pairwise_reach = 2;

  // Distances from the nearest source to every vertex within the request's
  // limits, and the position in the request's sources of that nearest source.
  void run(const Propagation_request<FT>& request, Propagation_result<FT>& result, Statistics& stats)
  {
    const std::size_t nv = m_mesh.number_of_vertices, nh = m_mesh.origin.size();
    m_maximum_distance = request.maximum_distance;
    m_goal = request.goal;
    m_distance = &result.distance;
    m_nearest_source = &result.nearest_source;
    m_error = &result.error_bound;
    m_approximation = request.approximation;
    m_approximation.rounding = m_rounding;
    m_stats = &stats;
    result.distance.assign(nv, infinity());
    result.nearest_source.assign(nv, null_index);
    result.error_bound.assign(nv, FT(0));
    result.exact_bound = m_maximum_distance;
    m_record = request.record_windows ? &result.windows : nullptr;
    if(m_record) m_record->reset(nh, request.sources.size());
    else result.windows.reset(0, 0);
    m_state.reset(nv, nh, Rules::one_angle_one_split, Rules::edge_trimming, m_approximation.active());
    for(Index t : request.stop_vertices)
      if(!m_state.is_target[t]) { m_state.is_target[t] = 1; ++m_state.targets_left; }
    const bool targeted = m_state.targets_left > 0;

    for(std::size_t i = 0; i < request.sources.size(); ++i) {
      const Point_source<FT>& s = request.sources[i];
      const Index label = static_cast<Index>(i);
      if(s.is_vertex()) {
        m_state.emits[s.vertex] = 1;
        update_distance(s.vertex, FT(0), label, FT(0));
      } else {
        const Index lineage = m_state.lineages.make(label, FT(0));
        for_each_face_of(m_mesh, s, [&](Index f, const std::array<FT, 3>& b) { emit_point_source_windows(f, b, FT(0), lineage); });
      }
    }

    std::size_t pops_until_check = 0;
    // After each pop: stop if the targets are final (checked every so often).
    auto stop_now = [&]() {
      if(!targeted || m_state.targets_left != 0 || pops_until_check-- != 0) return false;
      std::size_t cost = 0;
      const FT bound = wavefront_lower_bound(cost);
      if(targets_are_final(request.stop_vertices, bound)) { stop_at(bound, result); return true; }
      pops_until_check = cost / 16;   // keeps the checks a small fraction of the work
      return false;
    };
    if(Management::face_sorted) {
      // FTP: the sources' 1-rings form the first traversed area, then one face at a time.
      for(std::size_t i = 0; i < request.sources.size(); ++i)
        if(request.sources[i].is_vertex() && !m_state.popped[request.sources[i].vertex]) pop_vertex(request.sources[i].vertex);
    }
    for(;;) {
      Index next;
      if(Management::face_sorted) {
        while(m_state.wavefront.pop_face(next, [&](const FT&, Index f) { return m_state.is_visited(f); })) {
          ++m_state.epoch;
          visit_face(next);
          geodesic_update();
          settle_edge_windows();
          if(stop_now()) return;
        }
      } else {
        while(m_state.wavefront.pop_vertex(next, outdated_vertex())) {
          pop_vertex(next);
          settle_edge_windows();
          if(stop_now()) return;
        }
      }
      if(m_state.wavefront.waiting_lists() == 0) break;
      visit_faces_with_pending_windows();
    }
    finish();
  }

  // Bytes held between propagations (the vectors keep their capacity).
  std::size_t memory_bytes() const
  {
    return m_state.memory_bytes() + m_output.capacity() * sizeof(Window) +
           m_apex.capacity() * sizeof(Apex_visibility<FT>) + m_barrier.capacity() * sizeof(std::pair<bool, FT>);
  }

private:
  // The edges a ray crossing `target` may cross after it: the others of two
  // faces in its component (a shortest path crosses each at most once), or
  // no limit (Window::max_hops) where the counter would saturate first.  Per
  // component: a closed sliver component whose windows tie round it for
  // ever stops at its own few edges, not at those of the whole mesh.
  std::uint32_t hops_left_after(Index target) const
  {
    const std::size_t edges = m_mesh.interior_edges_of_component_of(face_of(target));
    return edges < Window::max_hops ? std::uint32_t(edges - 1) : Window::max_hops;
  }

  // ------------------------------------------------------------------
  // Vertices, faces, queues

  void update_distance(Index v, const FT& d, Index source, const FT& error)
  {
    FT& dv = (*m_distance)[v];
    if(!(d < dv) || d > m_maximum_distance || (m_goal && !m_goal->admits(v, d))) return;
    dv = d;
    (*m_nearest_source)[v] = source;
    (*m_error)[v] = error;
    if(!m_state.popped[v]) m_state.wavefront.push_vertex(d, v);
    else if(m_mesh.is_pseudo_source[v] || m_state.emits[v]) m_state.emissions.push_back(v);
  }

  void pop_vertex(Index v)
  {
    mark_popped(v);
    ++m_state.epoch;
    for(Index c = m_mesh.corner_begin[v]; c < m_mesh.corner_begin[v + 1]; ++c)
      visit_face(face_of(m_mesh.corners[c]));
    if(m_mesh.is_pseudo_source[v] || m_state.emits[v]) m_state.emissions.push_back(v);
    geodesic_update();
  }

  // v emits windows from now on, like a pseudo-source, whenever its
  // distance improves (and now, if it was popped already).
  void emit_also_from(Index v)
  {
    if(m_state.emits[v] || m_mesh.is_pseudo_source[v]) return;
    m_state.emits[v] = 1;
    if(m_state.popped[v] && (*m_distance)[v] < infinity()) m_state.emissions.push_back(v);
  }

  void mark_popped(Index v)
  {
    m_state.popped[v] = 1;
    if(m_state.is_target[v]) --m_state.targets_left;
    ++m_stats->vertices_popped;
  }

  void finish()
  {
    m_stats->peak_live_windows = (std::max)(m_stats->peak_live_windows, m_state.arena.peak_live());
    if(m_record) m_stats->recorded_windows = m_record->size();
  }

  // ------------------------------------------------------------------
  // Stopping at targets

  // A queued vertex already popped, or queued at a distance improved since.
  auto outdated_vertex() const
  {
    return [this](const FT& d, Index v) { return m_state.popped[v] != 0 || d > (*m_distance)[v]; };
  }

  // No distance found from now on is below this (see Wavefront::lower_bound).
  FT wavefront_lower_bound(std::size_t& cost)
  {
    return m_state.wavefront.lower_bound(m_state.arena, outdated_vertex(), cost);
  }

  // Edge trimming: the propagated windows of the edges that no distance to
  // come can beat are reduced to their intervals (every so often, between pops).
  void settle_edge_windows()
  {
    if(!Rules::edge_trimming || !m_state.edge_windows.wants_settling()) return;
    std::size_t cost = 0;
    const FT bound = wavefront_lower_bound(cost);
    m_state.edge_windows.settle(bound, m_state.arena, m_margin);
  }

  bool targets_are_final(const std::vector<Index>& targets, const FT& bound) const
  {
    for(Index t : targets) if(!((*m_distance)[t] <= bound)) return false;
    return true;
  }

  // Distances above the bound may still shrink: they are not reported.
  void stop_at(const FT& bound, Propagation_result<FT>& result)
  {
    result.exact_bound = (std::min)(result.exact_bound, bound);
    for(std::size_t v = 0; v < result.distance.size(); ++v)
      if(result.distance[v] > bound) { result.distance[v] = infinity(); result.nearest_source[v] = null_index; result.error_bound[v] = FT(0); }
    finish();
  }

  void visit_face(Index f)
  {
    if(m_state.is_visited(f)) return;
    m_state.visit_epoch[f] = m_state.epoch;
    if(Management::face_sorted) {
      // FTP pops no vertex: a vertex counts as popped, and a pseudo-source
      // emits, once a face of its joins the traversed area.
      for(Index h = 3 * f; h < 3 * f + 3; ++h) {
        const Index v = m_mesh.origin[h];
        if(m_state.popped[v]) continue;
        mark_popped(v);
        if((m_mesh.is_pseudo_source[v] || m_state.emits[v]) && (*m_distance)[v] < infinity()) m_state.emissions.push_back(v);
      }
    }
    for(Index h = 3 * f; h < 3 * f + 3; ++h) {
      const Window_list waiting = m_state.wavefront.take(h);
      if(!waiting.empty()) m_state.geodesic_update.push_back(std::make_pair(h, waiting));
    }
  }

  // A safety net: windows waiting in front of a face none of whose vertices
  // was ever reached.  Visiting the face lets them go on (all of them: the
  // outer loop always progresses).
  void visit_faces_with_pending_windows()
  {
    m_state.wavefront.take_every_list([this](Index h) { visit_face(face_of(h)); });
    geodesic_update();
  }

  void geodesic_update()
  {
    for(;;) {
      if(!m_state.emissions.empty()) {
        const Index v = m_state.emissions.back();
        m_state.emissions.pop_back();
        emit_pseudo_source_windows(v);
      } else if(!m_state.geodesic_update.empty()) {
        const std::pair<Index, Window_list> e = m_state.geodesic_update.front();
        m_state.geodesic_update.pop_front();
        propagate_list(e.first, e.second);
      } else {
        break;
      }
    }
  }

  // ------------------------------------------------------------------
  // Pseudo-sources

  // The source or pseudo-source v sends one window over each edge opposite
  // to it, and its distance along each incident edge.  Over the edge
  // opposite to v in a zero-area face the window lies along its edge's line
  // (it goes on along that line through zero-area faces); and v may lie
  // inside an edge of a face beyond: it sends windows into that face as a
  // source at that point of the edge.
  void emit_pseudo_source_windows(Index v)
  {
    const FT sigma = (*m_distance)[v];
    const Index source = (*m_nearest_source)[v];
    const FT error = (*m_error)[v];
    // Again only if its distance improved by more than rounding: the windows
    // of a sub-rounding improvement would tie with those already sent (and
    // be kept beside them: pruning needs a strict win).
    if(!(sigma < m_state.emitted_sigma[v] * (FT(1) - m_rounding))) return;
    m_state.emitted_sigma[v] = sigma;
    m_state.secondary = false;   // new windows go first in a waiting list (Section 5.2)
    ++m_stats->pseudo_source_emissions;
    const Index lineage = m_state.lineages.make(source, error);
    for(Index c = m_mesh.corner_begin[v]; c < m_mesh.corner_begin[v + 1]; ++c) {
      const Index hv = m_mesh.corners[c];       // v -> a
      const Index h = next_halfedge(hv);        // a -> b, opposite to v
      const Index hb = next_halfedge(h);        // b -> v
      const Index a = m_mesh.origin[h], b = m_mesh.origin[hb];
      update_distance(a, sigma + m_mesh.length[hv], source, error);
      update_distance(b, sigma + m_mesh.length[hb], source, error);
      const Index target = m_mesh.opposite_halfedge[h];
      const FT L = m_mesh.length[h];
      if(target == null_index || !(L > FT(0))) continue;

      const typename Mesh::Frame fr = m_mesh.frame(h);
      Window w;
      w.b0 = m_mesh.origin_x(target); w.b1 = m_mesh.end_x(target);   // in the frame of target: b -> a
      w.px = m_mesh.twin_offset(h) - fr.cx; w.py = -fr.cy;
      w.d0 = m_mesh.length[hb]; w.d1 = m_mesh.length[hv];
      w.sigma = sigma;
      w.lineage = lineage;
      w.k0 = w.k1 = FT(0);                      // v, where the path b -> v -> a bends (see begin_output)
      w.exact0 = w.exact1 = true;
      let_an_end_beside_the_source_emit(w, w.b0, w.b1, b, a, L);
      mind_a_source_on_the_edge(w, m_rounding, m_mesh.is_measured_from_its_fine_end(target) ? FT(0) : L);
      w.hops_left = hops_left_after(target);   // about to cross its edge
      if(is_beyond_maximum_distance(w)) { ++m_stats->pruned_beyond_maximum_distance; continue; }
      if(misses_goal(w, target)) { ++m_stats->pruned_off_goal; continue; }
      const FT db = (*m_distance)[b], da = (*m_distance)[a];
      const Margin_in_frame margin = margin_in_frame(L);
      if(Rules::checking_with_vertices &&
         (margin.shorter(db + L, w.distance_at_b1()) || margin.shorter(da + L, w.distance_at_b0()))) {
        ++m_stats->pruned_vertex_check;
        continue;
      }
      if(Rules::edge_trimming && !survives_trimming(w, target)) continue;
      ++m_stats->windows_from_pseudo_sources;
      m_output.clear();
      m_output.push_back(w);
      deliver(target, Side::left);
    }
    m_mesh.for_each_edge_holding_vertex(v, [&](const typename Mesh::Vertex_on_edge& e) {
      emit_point_source_windows(e.face, e.barycentric, sigma, lineage);
    });
  }

  // A source at a point of face f, at distance sigma from the nearest
  // source, sends its distance to the corners and one window over each
  // edge that does not contain it.  The point is inside the face last
  // crossed, not on its boundary path, so the windows' keys are unknown:
  // the full range, which only the pointwise tests use.
  void emit_point_source_windows(Index f, const std::array<FT, 3>& b, const FT& sigma, Index lineage)
  {
    m_state.secondary = false;
    const Index source = m_state.lineages.source(lineage);
    const FT error = m_state.lineages.error(lineage);
    const FT longest = (std::max)((std::max)(m_mesh.length[3 * f], m_mesh.length[3 * f + 1]), m_mesh.length[3 * f + 2]);
    for(Index h = 3 * f; h < 3 * f + 3; ++h) {
      FT x, y;
      point_in_halfedge_frame(m_mesh, h, b, x, y);
      const FT L = m_mesh.length[h];
      const FT to_origin = distance_to_origin(m_mesh, h, b), to_end = distance_to_origin(m_mesh, next_halfedge(h), b);
      const Index corner = m_mesh.origin[h];
      if(to_origin < m_relative_proximity_tolerance * longest) emit_also_from(corner);
      update_distance(corner, sigma + to_origin, source, error);
      const Index target = m_mesh.opposite_halfedge[h];
      if(b[(h + 2) % 3] == FT(0) || target == null_index || !(L > FT(0))) continue;   // on this edge, or no face beyond

      Window w;
      w.b0 = m_mesh.origin_x(target); w.b1 = m_mesh.end_x(target);   // in the frame of target: B -> A
      w.px = m_mesh.twin_offset(h) - x; w.py = -y;
      w.d0 = to_end; w.d1 = to_origin;
      w.sigma = sigma;
      w.lineage = lineage;
      w.k0 = -infinity(); w.k1 = infinity();
      w.exact0 = w.exact1 = false;
      let_an_end_beside_the_source_emit(w, w.b0, w.b1, m_mesh.origin[target], m_mesh.origin[next_halfedge(target)], L);
      w.hops_left = hops_left_after(target);
      if(is_beyond_maximum_distance(w)) { ++m_stats->pruned_beyond_maximum_distance; continue; }
      if(misses_goal(w, target)) { ++m_stats->pruned_off_goal; continue; }
      if(Rules::edge_trimming && !survives_trimming(w, target)) continue;
      ++m_stats->windows_from_pseudo_sources;
      m_output.clear();
      m_output.push_back(w);
      deliver(target, Side::left);
    }
  }

  // How close to a window's source a point of the frame of an edge `length`
  // long is one with it (see let_an_end_beside_the_source_emit, are_one_point).
  FT beside_the_source(const FT& length) const { return m_beside_the_source * length; }
  // The comparison of lengths computed in the frame of an edge `length` long.
  Margin_in_frame margin_in_frame(const FT& length) const { return Margin_in_frame{m_margin, m_rounding * length}; }
  // The tolerances of the windows compared on the edge of target.
  void set_frame_tolerances(Index target)
  {
    m_frame_tie = m_rounding * m_mesh.length[target];
    m_frame_one_point = beside_the_source(m_mesh.length[target]);
  }

  // ------------------------------------------------------------------
  // Window list propagation across one face (Rules 1 and 2)

  void propagate_list(Index h, Window_list list)
  {
    const Index hn = next_halfedge(h), hp = prev_halfedge(h);
    const Index vc = m_mesh.origin[hp];
    const typename Mesh::Frame fr = m_mesh.frame(h);
    const FT L = m_mesh.length[h], cx = fr.cx, cy = fr.cy;
    m_state.secondary = m_state.visit_epoch[face_of(h)] != m_state.epoch;
    if(Rules::edge_trimming) drop_removed_windows(list);
    if(m_record) {
      m_record->begin_list(h);
      for(Index i = list.head; i != null_index; i = m_state.arena[i].next)
        m_record->add(m_state.arena[i], m_state.lineages.source(m_state.arena[i].lineage));
    }
    // Merged after recording: paths are traced through the windows as they
    // were before the merge (Surazhsky et al. 2005, Section 4.3).
    if(m_approximation.active()) merge_adjacent_windows(list);

    // Rule 1: the list's distance to C and its separating point.
    m_visibility.clear();
    FT best = infinity(), separating_point = FT(0);
    Index best_window = null_index;
    for(Index i = list.head; i != null_index; i = m_state.arena[i].next) {
      const Window& w = m_state.arena[i];
      if(!(w.py < FT(0)) || !(L > FT(0))) {
        // A pencil lying along its edge (a source on the edge's line, as
        // next to zero-area faces) sends no ray into the face, but still
        // reaches C through a point of its interval; across a zero-area
        // face, whose edges share one line, it moves on along that line.
        const bool along_zero_area_face = L > FT(0) && !(cy > FT(0)) && !(w.py < FT(0));
        if(!along_zero_area_face) ++m_stats->dropped_degenerate;
        m_visibility.push_back(std::make_pair(i, along_zero_area_face ? Pencil::along_line : Pencil::none));
        if(L > FT(0)) {
          const FT candidates[] = { w.b0, w.b1, (std::min)((std::max)(w.px, w.b0), w.b1),
                                    (std::min)((std::max)(cx, w.b0), w.b1) };
          for(const FT& x : candidates) {
            const FT dx = cx - x;
            const FT d = distance_at(w, x) + CGAL::sqrt(dx * dx + cy * cy);
            if(d < best) { best = d; separating_point = x; best_window = i; }
          }
        }
        continue;
      }
      const Apex_visibility<FT> a = apex_visibility(w, cx, cy);
      m_visibility.push_back(std::make_pair(i, Pencil::rays));
      m_apex.push_back(a);
      if(a.distance < best) { best = a.distance; separating_point = a.sp; best_window = i; }
      if(Rules::one_angle_one_split) m_state.occupants[h].occupy(a, w);
    }
    Source_image<FT> best_image;
    if(best_window != null_index) {
      const Window& w = m_state.arena[best_window];
      best_image = Source_image<FT>(w);
      update_distance(vc, best, m_state.lineages.source(w.lineage), m_state.lineages.error(w.lineage));
    }
    // Lengths to C, computed in the frame of AB, tie below 8 ulps of its length.
    const Margin_in_frame apex_margin = margin_in_frame(L);
    const FT one_point = beside_the_source(L);
    // One angle one split: the windows of a list cross the face together, so
    // the occupant is the shortest to C of those seen so far, this list's included.
    if(Rules::one_angle_one_split) {
      std::size_t k = 0;
      for(const std::pair<Index, Pencil>& e : m_visibility)
        if(e.second == Pencil::rays)
          m_barrier.push_back(m_state.occupants[h].barrier(m_apex[k++], apex_margin));
    }
    // Whose source cuts the rays of the windows (a window of one point with
    // it is not cut, see are_one_point): Rule 1's best window or the occupant.
    const Source_image<FT>& cutter = Rules::one_angle_one_split ? m_state.occupants[h].image : best_image;

    const Index left_target = m_mesh.opposite_halfedge[hp], right_target = m_mesh.opposite_halfedge[hn];
    for(int side = 0; side < 2; ++side) {
      const bool left = side == 0;
      const Index target = left ? left_target : right_target;
      if(target == null_index) continue;
      begin_output(h, fr, left, target);
      std::size_t k = 0;
      for(const std::pair<Index, Pencil>& e : m_visibility) {
        if(e.second == Pencil::none) continue;
        const Window& w = m_state.arena[e.first];
        if(e.second == Pencil::along_line) {
          // The output edge is the segment [a, cx] (left) or [cx, b] (right) of the line.
          const FT lo = left ? (std::min)(fr.a, cx) : (std::min)(cx, fr.b);
          const FT hi = left ? (std::max)(fr.a, cx) : (std::max)(cx, fr.b);
          const FT x0 = (std::max)(w.b0, lo), x1 = (std::min)(w.b1, hi);
          if(x1 > x0) emit_part(w, x0, x1, false, true);
          continue;
        }
        const Apex_visibility<FT>& a = m_apex[k];
        const FT& t = a.t;
        // The rays of w may not cross the segment from S to C: Rule 1 with
        // the list's separating point, or the occupant's path (one angle one
        // split).  Windows tied with the best one at C, or whose source and
        // its are one point, are not cut: a cut at an S an ulp from t takes
        // a wide fan of directions from a source an ulp from the edge's line.
        // (One point is asked only where the cut would take rays.)
        const bool longer_at_C = Rules::one_angle_one_split ? m_barrier[k].first
                                                            : Rules::rule_1 && apex_margin.shorter(best, a.distance);
        const auto cut_at_S = [&](bool takes_rays) {
          return longer_at_C && takes_rays && !are_one_point(w, cutter, one_point, apex_margin);
        };
        const FT& S = Rules::one_angle_one_split ? m_barrier[k].second : separating_point;
        std::size_t& pruned = Rules::one_angle_one_split ? m_stats->pruned_one_angle_one_split : m_stats->pruned_rule_1;
        ++k;
        if(left) {
          const FT end = (std::min)(w.b1, t);
          const FT l1 = cut_at_S(S < end) ? S : end;
          if(l1 < end && end > w.b0) ++pruned;
          if(l1 > w.b0) emit_part(w, w.b0, l1, l1 == t);
        } else {
          const FT begin = (std::max)(w.b0, t);
          const FT r0 = cut_at_S(S > begin) ? S : begin;
          if(r0 > begin && begin < w.b1) ++pruned;
          if(w.b1 > r0) emit_part(w, r0, w.b1, r0 == t);
        }
      }
      deliver(target, left ? Side::left : Side::right);
    }
    m_apex.clear();
    m_barrier.clear();
    if(Rules::edge_trimming) leave_to_edge(list);
    else m_state.arena.release_list(list);
  }

  // Edge trimming: windows removed by a later, shorter one while they waited.
  void drop_removed_windows(Window_list& list)
  {
    for(Index i = list.head; i != null_index;) {
      const Index next = m_state.arena[i].next;
      if(m_state.edge_windows.is_removed(i)) {
        m_state.arena.unlink(list, i);
        m_state.edge_windows.after_propagation(i);
        m_state.arena.release(i);
      }
      i = next;
    }
  }

  // Edge trimming: propagated windows stay on their edge to trim later ones.
  void leave_to_edge(Window_list& list)
  {
    for(Index i = list.head; i != null_index; i = m_state.arena[i].next) m_state.edge_windows.after_propagation(i);
    list = Window_list();
  }

  // The approximation: each window of the list absorbs its right
  // neighbours as long as the merging constraints hold.
  void merge_adjacent_windows(Window_list& list)
  {
    const Window_merging<FT> merging(m_approximation);
    for(Index i = list.head; i != null_index;) {
      const Index j = m_state.arena[i].next;
      if(j == null_index) break;
      const std::uint32_t hops_left = (std::max)(m_state.arena[i].hops_left, m_state.arena[j].hops_left);
      if(merging.merge(m_state.arena[i], m_state.arena[j], m_state.lineages)) {
        // The merged pencil's rays are new: what the old rays crossed does
        // not bound them (see emit_part), only the larger hop budget of the two.
        m_state.arena[i].turns = 0;
        m_state.arena[i].hops_left = hops_left;
        m_state.arena.unlink(list, j);
        m_state.arena.release(j);
        ++m_stats->merged_windows;
      } else {
        i = j;
      }
    }
  }

  // The output frame of the left (AC) or right (CB) edge of the face of h,
  // that of `target`, the halfedge opposite to that edge (its origin at
  // either end, see Compact_triangle_mesh::frame), expressed as a rigid
  // motion of the frame of h (Compact_triangle_mesh::motion_to_side).
  // Nothing crosses an input edge of length 0.
  //
  // A ray's key is where it entered the face along the path of the two
  // other edges, measured from the vertex they share (B for the left
  // output, A for the right one): exact there in a frame measured from it.
  void begin_output(Index h, const typename Mesh::Frame& fr, bool left, Index target)
  {
    set_frame_tolerances(target);
    const Index hn = next_halfedge(h), hp = prev_halfedge(h);
    const FT L = m_mesh.length[h];
    const Index va = m_mesh.origin[h], vb = m_mesh.origin[hn], vc = m_mesh.origin[hp];
    const bool from_end = m_mesh.anchored_at_end[target];
    const Huge_page_vector<FT>& D = *m_distance;
    Output_frame& o = m_frame;
    o.left = left;
    o.target = target;
    o.motion = m_mesh.motion_to_side(h, fr, left, target);
    if(left) {
      o.length = m_mesh.length[hp];
      o.key_origin = fr.b;
      o.start_vertex = va; o.end_vertex = vc;
      o.d_start = D[va]; o.d_end = D[vc]; o.d_far = D[vb];
    } else {
      o.length = m_mesh.length[hn];
      o.key_origin = fr.a;
      o.start_vertex = vc; o.end_vertex = vb;
      o.d_start = D[vc]; o.d_end = D[vb]; o.d_far = D[va];
    }
    to_output(o.key_origin, FT(0), o.far_x, o.far_y);   // the far input vertex
    o.start_x = from_end ? -o.length : FT(0);   // the target's origin_x() and end_x()
    o.end_x = from_end ? FT(0) : o.length;
    o.min_length = m_relative_length_tolerance * o.length;
    o.rounding_length = m_mesh.is_measured_from_its_fine_end(target) ? FT(0) : o.length;
    o.far_from_the_edge = FT(2) * beside_the_source(o.length);
    o.input_a = fr.a;
    o.input_b = fr.b;
    m_output.clear();
  }

  void to_output(const FT& x, const FT& y, FT& ox, FT& oy) const
  {
    m_frame.motion.apply(x, y, ox, oy);
  }

  // Where the ray from the pseudo-source (qx, qy) through the input edge
  // point x meets the output edge; `apex_end` is the output end at C.
  FT output_parameter(const FT& qx, const FT& qy, const FT& x) const
  {
    FT ex, ey;
    to_output(x, FT(0), ex, ey);
    const FT den = ey - qy;
    if(!(den > FT(0))) return m_frame.left ? m_frame.end_x : m_frame.start_x;
    const FT s = qx + (ex - qx) * (-qy) / den;
    return (std::min)((std::max)(s, m_frame.start_x), m_frame.end_x);
  }

  // A pencil whose source lies on its edge's line, beside or on its
  // interval, to within rounding (`relative` times the larger of the
  // source's position and `length`: the edge's, or 0 for a long edge
  // measured from its fine end, where positions are known relative to
  // themselves) sends rays every way from there: a source inside an edge,
  // as next to zero-area faces, seen through the faces beyond.  The
  // direction through a point of the edge turns by a wide angle over an ulp
  // of its position.  Two things follow.  Its rays cross at rounding-level
  // lengths, so their keys say nothing: the full range, which only the
  // pointwise tests use (so too for a source exactly on the line, a pencil
  // along it, whose rays run along the edge).  And a gap of a few ulps left
  // by rounding between two windows of that source would leave a wide fan
  // of directions out for good, so a window with the source's foot that
  // close beside it takes the foot in: the paths it adds are shorter than
  // ones through its interval by at most twice that distance.  Only to rounding (`relative` is the
  // engine's 8 ulps): those paths need not exist (past a convex vertex they
  // do not), and at the vertex proximity tolerance, 1e-7, a source picked
  // 1e-9 of an edge from a vertex came out up to 1.4e-9 too short.
  static void mind_a_source_on_the_edge(Window& w, const FT& relative, const FT& length)
  {
    const FT near = relative * (std::max)(CGAL::abs(w.px), length);
    if(!(w.py <= FT(0)) || -w.py > near || w.px < w.b0 - near || w.px > w.b1 + near) return;
    if(w.px < w.b0) { w.b0 = w.px; w.d0 = -w.py; }
    else if(w.px > w.b1) { w.b1 = w.px; w.d1 = -w.py; }
    w.k0 = -infinity(); w.k1 = infinity();
    w.exact0 = w.exact1 = false;
  }

  // A source close to an end of an edge one of its windows reaches (from
  // start_x to end_x, `length` long: an output edge, or one opposite to the
  // source as it emits), as a vertex an ulp from a source beside zero-area
  // faces, has its rays split between the faces round that vertex by
  // rounding: the direction through a point next to it turns by a wide
  // angle over an ulp, and a fan left out there, past a vertex of flat angle
  // sum, is lost for good.  The vertex carries them on as a pseudo-source
  // (paths longer by at most twice its distance to the source; the window's
  // own paths go on as well).  Close is up to 1e-4 of the edge (for double;
  // 1000 times the vertex proximity tolerance): the directions through a
  // vertex d from the source are known to an ulp over d, so two windows that
  // meet at its shadow leave a gap of about 1e-16 / d of the way beyond, and
  // a path bent round it that much longer.  Found by fuzz_flat_slivers: a
  // vertex 1.05e-7 of the edge from the source, just beyond the proximity
  // tolerance, left a vertex 0.56 away 2.5e-11 too far; one 3.5e-7 from the
  // source on an edge opposite to it (when only the windows a face crossing
  // sends on were checked) a vertex 0.35 away 4.2e-12 too far.
  void let_an_end_beside_the_source_emit(const Window& n, const FT& start_x, const FT& end_x, Index start_vertex,
                                         Index end_vertex, const FT& length)
  {
    const FT near = beside_the_source(length);
    if(-n.py > near) return;
    if(CGAL::abs(n.px - start_x) <= near) emit_also_from(start_vertex);
    if(CGAL::abs(n.px - end_x) <= near) emit_also_from(end_vertex);
  }

  // Propagates the rays of w entering at [x0, x1] onto the output edge, then
  // checks the new window with vertices and against the list (Rule 2).
  void emit_part(const Window& w, const FT& x0, const FT& x1, bool ends_at_apex, bool along_line = false)
  {
    const Output_frame& o = m_frame;
    ++m_stats->windows_propagated;
    if(m_state.secondary) ++m_stats->secondary_propagations;
    Window n;
    // A shortest path crosses an edge at most once (the segment of the edge
    // between two crossings is shorter), so rays that went once round the
    // vertex the input and output edges share, crossing each of its edges,
    // or that crossed more edges than their component has, carry none.  Without
    // this, windows go round the apex of a needle cone about pi / (angle
    // sum) times, and for ever round a closed sliver thinner than rounding
    // (every turn ties).
    // (Computed in registers and stored together: reading back a bit-field
    // just stored defeats store forwarding.)
    const bool round_the_same_vertex = w.turns != 0 && w.pivot_at_origin == (o.left ? 1u : 0u);
    const std::uint32_t turns = !round_the_same_vertex ? 2u : w.turns == Window::max_turns ? w.turns : w.turns + 1u;
    const Index pivot = o.left ? o.start_vertex : o.end_vertex;
    if(turns > std::uint32_t(m_mesh.corner_begin[pivot + 1] - m_mesh.corner_begin[pivot]) || w.hops_left == 0) {
      ++m_stats->pruned_repeated_crossing;
      return;
    }
    n.turns = turns;
    n.pivot_at_origin = o.left;   // the left output edge starts at the input's origin, the right one ends at its end
    n.hops_left = w.hops_left == Window::max_hops ? w.hops_left : w.hops_left - 1u;
    n.exact0 = n.exact1 = true;
    to_output(w.px, w.py, n.px, n.py);
    n.sigma = w.sigma;
    n.lineage = w.lineage;
    const FT apex_param = o.left ? o.end_x : o.start_x;
    FT s0, s1;
    if(along_line) {
      FT y;
      to_output(x0, FT(0), s0, y);
      to_output(x1, FT(0), s1, y);
      s0 = (std::min)((std::max)(s0, o.start_x), o.end_x);
      s1 = (std::min)((std::max)(s1, o.start_x), o.end_x);
    } else {
      // A ray through the apex C, or through the vertex the input and output
      // edges share, ends exactly at that end of the output edge: computing
      // it intersects two lines through that vertex, which is ill-conditioned
      // when the pseudo-source lies close to the output edge's line.
      const bool s0_at_end = o.left ? x0 == o.input_a : ends_at_apex;
      const bool s1_at_end = o.left ? ends_at_apex : x1 == o.input_b;
      s0 = s0_at_end ? (o.left ? o.start_x : apex_param) : output_parameter(n.px, n.py, x0);
      s1 = s1_at_end ? (o.left ? apex_param : o.end_x) : output_parameter(n.px, n.py, x1);
    }
    n.b0 = (std::min)(s0, s1);
    n.b1 = (std::max)(s0, s1);
    n.d0 = distance_to_source(n, n.b0);
    n.d1 = distance_to_source(n, n.b1);
    if(is_too_thin(n, o.min_length)) {
      ++m_stats->dropped_degenerate;
      // Its rays graze the vertex next to it, if there is one: that vertex
      // carries them on (a path bent there is longer by the square of the
      // window's width).
      const FT near = m_relative_proximity_tolerance * o.length;
      if(n.b0 - o.start_x < near) emit_also_from(o.start_vertex);
      if(o.end_x - n.b1 < near) emit_also_from(o.end_vertex);
      return;
    }
    n.k0 = x0 - o.key_origin;
    n.k1 = x1 - o.key_origin;
    // (Most sources are far from the edge: one comparison with a bound of the
    // tolerance settles them, as b0 and b1, and so px where it matters, are
    // within the edge's length of its origin.)
    if(!(-n.py > o.far_from_the_edge)) {
      let_an_end_beside_the_source_emit(n, o.start_x, o.end_x, o.start_vertex, o.end_vertex, o.length);
      mind_a_source_on_the_edge(n, m_rounding, o.rounding_length);
    }
    if(is_beyond_maximum_distance(n)) { ++m_stats->pruned_beyond_maximum_distance; return; }
    if(misses_goal(n, o.target)) { ++m_stats->pruned_off_goal; return; }
    if(Rules::checking_with_vertices &&
       is_dominated_by_vertices(n, o.start_x, o.end_x, o.d_start, o.d_end, o.d_far, o.far_x, o.far_y, o.left,
                                Margin_in_frame{m_margin, m_frame_tie})) {
      ++m_stats->pruned_vertex_check;
      return;
    }
    if(along_line && is_repeated_along_line(n, o.target)) { ++m_stats->dropped_degenerate; return; }
    if(Rules::edge_trimming && !survives_trimming(n, o.target)) return;
    push_checked(n);
  }

  // A pencil along a line of zero-area faces reaches the same points at the
  // same distances on each of their edges: nothing stops it going round
  // (two faces glued along all three collinear edges, no vertex ever
  // shorter).  It enters a face only where no pencil along the line that
  // entered it there before is shorter.  Such pencils are rare: they are
  // kept by halfedge only when there is one.
  bool is_repeated_along_line(const Window& c, Index target)
  {
    std::vector<Window>& before = m_state.along_line[target];
    for(const Window& b : before) {
      if(b.b0 > c.b0 || b.b1 < c.b1) continue;
      // Both distance functions are convex, with one minimum each (at px):
      // comparing at c's ends and at both minima inside c decides.
      const FT xs[] = { c.b0, c.b1, (std::min)((std::max)(b.px, c.b0), c.b1), (std::min)((std::max)(c.px, c.b0), c.b1) };
      bool not_longer = true;
      for(const FT& x : xs) not_longer = not_longer && !m_margin.shorter(distance_at(c, x), distance_at(b, x));
      if(not_longer) return true;
    }
    before.push_back(c);
    return false;
  }

  // MMP's window trimming: the new window `n` (in the frame of target),
  // the windows its edge holds and those of the list being built for target
  // (not yet in the edge's list) are trimmed against each other, with ties
  // below 8 ulps of the edge's length as in the pairwise checks.
  bool survives_trimming(Window& n, Index target)
  {
    std::size_t& trimmed = m_stats->pruned_edge_trimming;
    const FT L = m_mesh.length[target];
    const Margin_in_frame margin = margin_in_frame(L);
    const FT one_point = beside_the_source(L);
    if(!m_state.edge_windows.trim(n, target, m_mesh.opposite_halfedge[target], m_mesh.twin_offset(target), m_state.arena, margin,
                                  one_point, trimmed))
      return false;
    for(std::size_t k = 0; k < m_output.size();) {
      const FT b0 = m_output[k].b0, b1 = m_output[k].b1, n0 = n.b0, n1 = n.b1;
      const Pair_outcome o = trim_window_pair(m_output[k], n, margin, one_point);
      if(o == Pair_outcome::second_removed) { ++trimmed; return false; }
      if(n.b0 != n0 || n.b1 != n1) ++trimmed;
      if(o == Pair_outcome::first_removed) { ++trimmed; m_output.erase(m_output.begin() + k); continue; }
      if(m_output[k].b0 != b0 || m_output[k].b1 != b1) ++trimmed;
      ++k;
    }
    return true;
  }

  // A window is dropped if it is both short on its edge and thin as seen
  // from its pseudo-source: a pencil through a short interval from a source
  // close to the edge's line spans a wide angle and carries the only
  // shortest paths to a whole sector (next to needle faces).  The sine of
  // its angle is (b1 - b0) |py| / (d0 d1).
  bool is_too_thin(const Window& w, const FT& min_length) const
  {
    const FT width = w.b1 - w.b0;
    return !(width > min_length) && !(width * CGAL::abs(w.py) > m_relative_length_tolerance * w.d0 * w.d1);
  }

  // One whose nearest point is beyond the radius reaches nothing within it
  // (no radius, the usual case: nothing to compute).
  bool is_beyond_maximum_distance(const Window& w) const
  {
    return m_maximum_distance < infinity() && nearest_distance(w) > m_maximum_distance;
  }

  // A search towards one point: w, on halfedge h, carries no path that reaches it in time.
  bool misses_goal(const Window& w, Index h) const
  {
    return m_goal && !m_goal->admits(w, m_mesh.origin[h], m_mesh.origin[next_halfedge(h)], m_mesh.origin_x(h), m_mesh.end_x(h));
  }

  // The pairwise check of Rules 2 and 3, or, for two windows that overlap,
  // MMP's trimming in its place (VTP-Trimming); differences below 8 ulps of
  // the length of the edge the windows lie on are ties (see
  // Comparison_with_absolute_tie).
  Pair_outcome check_pair(Window& a, Window& b)
  {
    const Margin_in_frame margin{m_margin, m_frame_tie};
    const Pair_outcome c = check_window_pair(a, b, margin, m_frame_one_point);
    if(!Rules::pairwise_trimming || c != Pair_outcome::keep_both || !((std::max)(a.b0, b.b0) < (std::min)(a.b1, b.b1)))
      return c;
    const FT a0 = a.b0, a1 = a.b1, b0 = b.b0, b1 = b.b1;
    const Pair_outcome o = trim_window_pair(a, b, margin, m_frame_one_point);
    if(o != Pair_outcome::keep_both || a.b0 != a0 || a.b1 != a1 || b.b0 != b0 || b.b1 != b1) ++m_stats->pruned_edge_trimming;
    return o;
  }

  // Rule 2: compare the new window with the last one kept, and go back
  // while the last one is removed.
  void push_checked(Window& n)
  {
    if(!Rules::rules_2_3) { m_output.push_back(n); return; }
    while(!m_output.empty()) {
      const Pair_outcome r = check_pair(m_output.back(), n);
      if(r == Pair_outcome::second_removed) { ++m_stats->pruned_rule_2; return; }
      if(r == Pair_outcome::keep_both) break;
      m_output.pop_back();
      ++m_stats->pruned_rule_2;
    }
    // Nested windows from different unfoldings of one source leave lists
    // less coherent than Prop. 4.2 assumes: also check a few earlier ones
    // (all of them, for the exhaustive rule set).
    const std::size_t reach = Rules::exhaustive ? m_output.size() : pairwise_reach;
    const std::size_t first = m_output.size() > reach + 1 ? m_output.size() - reach - 1 : 0;
    for(std::size_t k = first; k + 1 < m_output.size(); ++k) {
      const Pair_outcome r = check_pair(m_output[k], n);
      if(r == Pair_outcome::second_removed) { ++m_stats->pruned_rule_2; return; }
      if(r == Pair_outcome::first_removed) { m_output.erase(m_output.begin() + k); --k; }
    }
    m_output.push_back(n);
  }

  // ------------------------------------------------------------------
  // Delivering a propagated list (Rule 3 and the order-free merge)

  void deliver(Index target, Side side)
  {
    set_frame_tolerances(target);
    if(m_output.empty()) return;
    Window_list incoming;
    for(const Window& w : m_output) {
      m_state.arena.push_back(incoming, w);
      if(Rules::edge_trimming)
        m_state.edge_windows.add(incoming.tail, w, target, m_mesh.opposite_halfedge[target], m_mesh.twin_offset(target));
    }
    m_output.clear();

    if(m_state.is_visited(face_of(target))) {
      // Inside the traversed area: move on independently.
      m_state.geodesic_update.push_back(std::make_pair(target, incoming));
      return;
    }
    if(Management::face_sorted) push_face(target, incoming);
    Window_list& waiting = m_state.wavefront.waiting(target);
    if(waiting.empty()) { m_state.wavefront.start_waiting(target, incoming); return; }
    if(Secondary_merge::order_preserving && m_state.secondary) insert_in_order(waiting, incoming);
    else if(side == Side::left) { merge(incoming, waiting); waiting = incoming; }
    else merge(waiting, incoming);
  }

  // Appends `r` to `l`, cross-checking the windows that meet at the junction
  // and going back while one of them is removed (Rule 3), or every pair of
  // the two lists (exhaustive).
  void merge(Window_list& l, Window_list& r)
  {
    if(!Rules::rules_2_3) { m_state.arena.splice_back(l, r); return; }
    if(Rules::exhaustive) { merge_checking_all_pairs(l, r); return; }
    Index i = l.tail, j = r.head;
    while(i != null_index && j != null_index) {
      const Pair_outcome o = check_pair(m_state.arena[i], m_state.arena[j]);
      if(o == Pair_outcome::keep_both) break;
      ++m_stats->pruned_rule_3;
      if(o == Pair_outcome::second_removed) {
        const Index n = m_state.arena[j].next;
        m_state.arena.unlink(r, j); m_state.arena.release(j); j = n;
      } else {
        const Index p = m_state.arena[i].prev;
        m_state.arena.unlink(l, i); m_state.arena.release(i); i = p;
      }
    }
    m_state.arena.splice_back(l, r);
  }

  // FTP's priority of the face of h: the distance from the source to its
  // apex through the windows arriving on h (an older, smaller key stays in
  // the queue: the order only matters for speed).
  void push_face(Index h, const Window_list& incoming)
  {
    const typename Mesh::Frame fr = m_mesh.frame(h);
    const FT cx = fr.cx, cy = fr.cy;
    FT key = infinity();
    for(Index i = incoming.head; i != null_index; i = m_state.arena[i].next) {
      const Window& w = m_state.arena[i];
      key = (std::min)(key, w.py < FT(0) && cy >= FT(0) ? apex_visibility(w, cx, cy).distance : nearest_distance(w));
    }
    m_state.wavefront.push_face(key, face_of(h));
  }

  // The order-preserving secondary merger: each window of `incoming` goes
  // before the first window of `l` whose first endpoint is not smaller (a
  // walk along the linked list in place of the paper's binary search).
  void insert_in_order(Window_list& l, Window_list& incoming)
  {
    for(Index j = incoming.head; j != null_index;) {
      const Index next_j = m_state.arena[j].next;
      Index i = l.head;
      while(i != null_index && m_state.arena[i].b0 < m_state.arena[j].b0) i = m_state.arena[i].next;
      if(i == null_index) { m_state.arena.link_back(l, j); }
      else {
        Window& w = m_state.arena[j];
        w.next = i;
        w.prev = m_state.arena[i].prev;
        if(w.prev == null_index) l.head = j; else m_state.arena[w.prev].next = j;
        m_state.arena[i].prev = j;
      }
      j = next_j;
    }
    incoming = Window_list();
  }

  void merge_checking_all_pairs(Window_list& l, Window_list& r)
  {
    for(Index j = r.head; j != null_index;) {
      const Index next_j = m_state.arena[j].next;
      bool j_removed = false;
      for(Index i = l.head; i != null_index && !j_removed;) {
        const Index next_i = m_state.arena[i].next;
        const Pair_outcome o = check_pair(m_state.arena[i], m_state.arena[j]);
        if(o == Pair_outcome::first_removed) { m_state.arena.unlink(l, i); m_state.arena.release(i); ++m_stats->pruned_rule_3; }
        else if(o == Pair_outcome::second_removed) { m_state.arena.unlink(r, j); m_state.arena.release(j); ++m_stats->pruned_rule_3; j_removed = true; }
        i = next_i;
      }
      j = next_j;
    }
    m_state.arena.splice_back(l, r);
  }

  struct Output_frame
  {
    bool left;
    Index target;               // the halfedge the output goes to
    FT length, min_length;
    FT rounding_length;         // what positions on the output edge are rounded to (see mind_a_source_on_the_edge)
    FT far_from_the_edge;       // a source farther than this from it is neither on it nor beside an end
    FT start_x, end_x;          // the output edge's ends in the output frame
    FT input_a, input_b;        // the input edge's ends in the input frame
    typename Mesh::Frame_motion motion;   // from the input frame to the output frame
    FT key_origin;              // where keys count from, in the input frame
    Index start_vertex, end_vertex;   // the output edge's ends
    FT d_start, d_end, d_far;   // distances at the output edge's ends and the far input vertex
    FT far_x, far_y;            // the far input vertex in the output frame
  };

  const Mesh& m_mesh;
  const FT m_relative_length_tolerance;
  const FT m_relative_proximity_tolerance;
  const FT m_beside_the_source;   // relative, see let_an_end_beside_the_source_emit
  const FT m_rounding;   // 8 ulps of FT, relative
  // Absolute, for the windows compared now, from the length of their edge:
  // ties (m_rounding times it) and sources that are one point (see
  // are_one_point(); as close as a vertex beside a source that emits).
  FT m_frame_tie = FT(0);
  FT m_frame_one_point = FT(0);
  const typename Traits::Path_length_comparison m_margin;   // every pruning decision

  // The request and result of the propagation under way.
  Huge_page_vector<FT>* m_distance = nullptr;
  Huge_page_vector<Index>* m_nearest_source = nullptr;
  Huge_page_vector<FT>* m_error = nullptr;
  Merging_tolerance<FT> m_approximation;
  FT m_maximum_distance = infinity();
  const Goal_bound<FT>* m_goal = nullptr;
  Statistics* m_stats = nullptr;
  Recorded_windows<FT>* m_record = nullptr;

  Propagation_state<FT> m_state;

  // Scratch buffers, kept to avoid allocations in the hot loop.
  std::vector<std::pair<Index, Pencil> > m_visibility;
  std::vector<Apex_visibility<FT> > m_apex;
  std::vector<std::pair<bool, FT> > m_barrier;   // one angle one split: cut, and where
  std::vector<Window> m_output;
  Output_frame m_frame;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_PROPAGATION_H
