// Hand-built window configurations in one triangle, in the frame of its
// output edge (x along the edge from 0 to 1, the next face on y > 0, the
// windows' sources below): for each pruning case the engine implements, one
// configuration where it must prune and one where it must not.

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Edge_windows.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Huge_page_memory.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Recorded_windows.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_checking_with_vertices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_one_split.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_two_sides.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_pairwise_window_check.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_window_trimming.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <iostream>
#include <random>
#include <vector>

namespace {

using namespace CGAL::Surface_mesh_vtp_geodesics_3::internal;
typedef Window<double> W;

const Distance_margin<double> margin(1e-11);
const double inf = std::numeric_limits<double>::infinity();
const double one_point = 1e-7;   // sources closer are one point (on a unit edge; the engine takes 1e-4)

// A window over [b0, b1] from the source (px, py) at distance sigma, its rays
// entering the last face between boundary keys k0 and k1 (exact: the end rays' keys are k0 and k1).
W window(double b0, double b1, double px, double py, double sigma, double k0, double k1, bool exact = true)
{
  W w;
  w.b0 = b0; w.b1 = b1; w.px = px; w.py = py; w.sigma = sigma;
  w.d0 = distance_to_source(w, b0);
  w.d1 = distance_to_source(w, b1);
  w.k0 = k0; w.k1 = k1;
  w.exact0 = w.exact1 = exact;
  w.lineage = 0; w.prev = w.next = null_index;
  return w;
}

// The hot loop moves windows around: at 96 bytes (a source and an error
// field each) it was measurably slower on large meshes than at 88.
TEST(Window, stays_within_88_bytes)
{
  EXPECT_LE(sizeof(W), 88u);
}

// The arrays of a large mesh and the recorded windows are mapped on their
// own, in whole huge pages where that leaves at most an eighth unused.
TEST(Huge_page_memory, an_array_takes_whole_huge_pages_only_where_few_are_unused)
{
  const std::size_t mib = std::size_t(1) << 20;
  EXPECT_EQ(mapped_bytes(19 * mib / 10), 2 * mib);                // 1.9 MiB: under an eighth unused
  EXPECT_EQ(mapped_bytes(7 * mib / 4), 7 * mib / 4);              // 1.75 MiB: a seventh would be: small pages
  EXPECT_EQ(mapped_bytes(2 * mib + 8), 2 * mib + 4096);           // just past a huge page: the tail in small pages
  EXPECT_EQ(mapped_bytes(15 * mib / 4), 4 * mib);
  EXPECT_EQ(mapped_bytes(7 * mib / 2), 7 * mib / 2);
  EXPECT_EQ(mapped_bytes(6 * mib), 6 * mib);
  EXPECT_EQ(huge_page_size, 2 * mib);
}

TEST(Huge_page_memory, vectors_keep_their_values_across_the_threshold_and_copies)
{
  Huge_page_vector<double> v;
  for(int i = 0; i < 1000000; ++i) v.push_back(0.5 * i);   // grows from the heap to mappings of 8 MB
  Huge_page_vector<double> copy = v, other(3, 1.0);
  other.swap(copy);
  ASSERT_EQ(other.size(), v.size());
  ASSERT_EQ(copy.size(), 3u);
  for(int i = 0; i < 1000000; ++i) ASSERT_EQ(other[i], 0.5 * i);
#if defined(CGAL_SURFACE_MESH_VTP_GEODESIC_MAPS_HUGE_PAGES)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % (std::uintptr_t(1) << 21), 0u);
#endif
  v.assign(10, 2.0);   // back under the threshold, same capacity
  EXPECT_EQ(v[9], 2.0);
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(v.capacity(), 0u);
}

// An element that counts its lives, to check that a mapping constructs and
// destroys exactly the elements it places.
struct Counted
{
  static int alive;
  int value = 7;
  Counted() { ++alive; }
  ~Counted() { --alive; }
};
int Counted::alive = 0;

TEST(Huge_page_memory, a_mapping_lays_out_its_arrays_apart_aligned_and_value_initialized)
{
  Array_mapping mapping;
  Mapped_array<unsigned char> bytes;
  Mapped_array<double> doubles;
  Mapped_array<Index> indices;
  Mapped_array<Counted> counted;
  const std::size_t n = 300000;   // 5.1 MB in all: two whole huge pages, then small ones
  auto lay_out = [&](auto& place) {
    place(bytes, n + 3); place(doubles, n); place(indices, 2 * n); place(counted, 5);
  };
  mapping.map(lay_out);
  ASSERT_EQ(bytes.size(), n + 3);
  ASSERT_EQ(doubles.size(), n);
  ASSERT_EQ(indices.size(), 2 * n);
  ASSERT_EQ(counted.size(), 5u);
  EXPECT_EQ(Counted::alive, 5);
  for(const Counted& c : counted) EXPECT_EQ(c.value, 7);
  for(std::size_t i = 0; i < n; ++i) ASSERT_EQ(doubles[i], 0.);
  for(const Index& i : indices) ASSERT_EQ(i, 0);
  // Apart, in the order placed, each on a cache line.
  EXPECT_GE(reinterpret_cast<const char*>(doubles.begin()), reinterpret_cast<const char*>(bytes.end()));
  EXPECT_GE(reinterpret_cast<const char*>(indices.begin()), reinterpret_cast<const char*>(doubles.end()));
  EXPECT_GE(reinterpret_cast<const char*>(counted.begin()), reinterpret_cast<const char*>(indices.end()));
  const char* start = reinterpret_cast<const char*>(bytes.begin());
  EXPECT_EQ((reinterpret_cast<const char*>(doubles.begin()) - start) % 64, 0);
  EXPECT_EQ((reinterpret_cast<const char*>(counted.begin()) - start) % 64, 0);
  bytes.fill(1); doubles.fill(2.5); indices.fill(-1);
  EXPECT_EQ(bytes[n + 2], 1);
  EXPECT_EQ(doubles[n - 1], 2.5);
  EXPECT_EQ(indices[0], -1);
#if defined(CGAL_SURFACE_MESH_VTP_GEODESIC_MAPS_HUGE_PAGES)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(bytes.begin()) % huge_page_size, 0u);
  const std::size_t placed = (n + 3) + n * sizeof(double) + 2 * n * sizeof(Index) + 5 * sizeof(Counted);
  EXPECT_GE(mapping.memory_bytes(), placed);
  EXPECT_LT(mapping.memory_bytes(), placed + 3 * 64 + 4096);   // nothing unused but alignment and the last small page
#endif
  // Mapped again (a mesh rebuilt): the new arrays, the old elements destroyed.
  mapping.map([&](auto& place) { place(bytes, 1); place(doubles, 0); place(indices, 2); place(counted, 2); });
  EXPECT_EQ(Counted::alive, 2);
  EXPECT_EQ(bytes.size(), 1u);
  EXPECT_EQ(doubles.size(), 0u);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(indices[1], 0);
  {
    Array_mapping empty;
    empty.map([&](auto& place) { place(doubles, 0); });
    EXPECT_EQ(empty.memory_bytes(), 0u);
  }
  mapping.map([&](auto&) {});
  EXPECT_EQ(Counted::alive, 0);
}

TEST(Huge_page_memory, recorded_windows_span_blocks)
{
  Recorded_windows<double> recorded;
  recorded.reset(4, 2);
  const int n = 400000;   // three blocks, in lists of 3 and 4 windows on the halfedges in turn
  for(int i = 0; i < n; ++i) {
    if(i % 7 == 0 || i % 7 == 3) recorded.begin_list((i / 7 + (i % 7 < 3 ? 0 : 1)) % 4);
    const W w = window(0.25 * i, 0.25 * i + 0.125, 0.5, -1.0, 0.0, 0.0, 1.0);
    recorded.add(w, i);
  }
  EXPECT_EQ(recorded.size(), std::size_t(n));
  std::size_t seen = 0;
  for(int h = 0; h < 4; ++h) {
    int last = n;
    recorded.for_each(h, [&](const Recorded_window<double>& r, Index source) {
      ASSERT_EQ((source / 7 + (source % 7 < 3 ? 0 : 1)) % 4, h);
      ASSERT_LT(source, last);   // the newest first, as each was added
      last = source;
      ASSERT_EQ(r.b0, 0.25 * source);
      ASSERT_EQ(r.b1, 0.25 * source + 0.125);
      ++seen;
    });
  }
  EXPECT_EQ(seen, std::size_t(n));
  EXPECT_GE(recorded.memory_bytes(), std::size_t(n) * (sizeof(Recorded_window<double>) + sizeof(Index)));
}

TEST(Huge_page_memory, recorded_windows_of_one_source_keep_no_sources)
{
  Recorded_windows<double> recorded;
  recorded.reset(2, 1);
  for(int i = 0; i < 10; ++i) {
    recorded.begin_list(i % 2);
    recorded.add(window(i, i + 0.5, 0.5, -1.0, 0.0, 0.0, 1.0), 0);
  }
  std::vector<double> order;
  recorded.for_each(1, [&](const Recorded_window<double>& r, Index source) {
    EXPECT_EQ(source, 0);
    order.push_back(r.b0);
  });
  EXPECT_EQ(order, (std::vector<double>{9, 7, 5, 3, 1}));
  EXPECT_EQ(sizeof(Recorded_window<double>), 5 * sizeof(double));
}

TEST(Lineage_table, exact_lineages_are_sources_and_approximate_ones_are_entries)
{
  Lineage_table<double> t;
  t.reset(false);
  EXPECT_EQ(t.make(7, 0.0), 7);
  EXPECT_EQ(t.source(7), 7);
  EXPECT_EQ(t.error(7), 0.0);
  EXPECT_EQ(t.memory_bytes(), 0u);

  t.reset(true);
  const Index a = t.make(3, 0.0), b = t.make(3, 0.25), c = t.make(5, 0.5);
  EXPECT_NE(a, b);
  EXPECT_EQ(t.source(a), 3);
  EXPECT_EQ(t.error(a), 0.0);
  EXPECT_EQ(t.source(b), 3);
  EXPECT_EQ(t.error(b), 0.25);
  EXPECT_EQ(t.source(c), 5);
  EXPECT_EQ(t.error(c), 0.5);

  t.reset(true);   // a new propagation starts with no entries
  EXPECT_EQ(t.make(9, 0.125), 0);
  EXPECT_EQ(t.error(0), 0.125);
}

// Rule 2 / Prop. A.1 with ordered keys: every ray of f ending after K = 0.5
// crosses g's boundary ray ending at K, where g is shorter: f keeps [0, 0.5].
TEST(Pairwise_check, key_ordered_windows_trim_the_rays_that_cross_a_shorter_boundary_ray)
{
  W f = window(0, 1, 0.2, -1, 0.5, 0, 1);
  W g = window(0.5, 1.5, 0.8, -1, 0, 2, 3);
  EXPECT_EQ(check_window_pair(f, g, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(f.b1, 0.5);
  EXPECT_FALSE(f.exact1);
  EXPECT_EQ(g.b0, 0.5);
  EXPECT_EQ(g.b1, 1.5);
}

TEST(Pairwise_check, key_ordered_windows_tied_at_the_crossing_are_kept)
{
  W f = window(0, 1, 0.2, -1, 0, 0, 1);   // both at distance sqrt(1.09) at x = 0.5
  W g = window(0.5, 1.5, 0.8, -1, 0, 2, 3);
  EXPECT_EQ(check_window_pair(f, g, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(f.b1, 1.);
  EXPECT_EQ(g.b0, 0.5);
}

// Overlapping keys: only the pointwise dominance applies.  A window shorter
// over the whole overlap removes the other one; a near tie removes nothing.
TEST(Pairwise_check, a_window_dominated_over_the_overlap_is_removed)
{
  W a = window(0, 1, 0.5, -1, 0, 0, 1, false);
  W b = window(0, 1, 0.5, -1, 1, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin, one_point), Pair_outcome::second_removed);
  W c = window(0, 1, 0.5, -1, 1, 0, 1, false);
  W d = window(0, 1, 0.5, -1, 0, 0, 1, false);
  EXPECT_EQ(check_window_pair(c, d, margin, one_point), Pair_outcome::first_removed);
}

TEST(Pairwise_check, near_ties_within_the_margin_are_kept)
{
  W a = window(0, 1, 0.5, -1, 1, 0, 1, false);
  W b = window(0, 1, 0.5, -1, 1 + 1e-13, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(b.b0, 0.);
  EXPECT_EQ(b.b1, 1.);
}

// Windows whose sources are one point (a vertex 5e-8 beside the source,
// reached from it) do not prune each other: with ordered keys, the source,
// shorter at the end of its interval, would cut the rays of the vertex's
// window that cross its boundary ray there.  One a little farther, or
// reached by a longer path, is cut.
TEST(Pairwise_check, windows_of_one_point_are_both_kept)
{
  const double d = 5e-8;
  W source = window(0, 0.5, 0.5, -1, 0, 0, 1);
  W vertex = window(0.25, 1, 0.5 + d, -1, d, 2, 3);
  EXPECT_EQ(check_window_pair(source, vertex, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(vertex.b0, 0.25);
  W farther = window(0.25, 1, 0.5 + 4 * d, -1, 4 * d, 2, 3);
  EXPECT_EQ(check_window_pair(source, farther, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(farther.b0, 0.5);
  W later = window(0.25, 1, 0.5 + d, -1, 3 * d, 2, 3);   // the same point, by a path longer than from the source
  EXPECT_EQ(check_window_pair(source, later, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(later.b0, 0.5);
  EXPECT_EQ(source.b0, 0.);
  EXPECT_EQ(source.b1, 0.5);
}

// Two sources on either side, each shorter on its own half: a partial
// dominance trims nothing pointwise (neither wins at both ends).
TEST(Pairwise_check, windows_each_shorter_on_one_side_are_both_kept)
{
  W a = window(0, 1, 0, -1, 0, 0, 1, false);
  W b = window(0, 1, 1, -1, 0, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(a.b1, 1.);
  EXPECT_EQ(b.b0, 0.);
}

// Checking with vertices (Case 12): the start vertex S (x = 0) at distance
// d_start reaches the window's end b1 in d_start + b1.  In a frame measured
// from the edge's end (S at x = -1), the same.
TEST(Vertex_check, a_window_longer_than_the_path_through_a_vertex_is_removed)
{
  const W w = window(0.2, 0.8, 0.5, -1, 2, 0, 1);
  EXPECT_TRUE(is_dominated_by_vertices(w, 0., 1., 0., inf, inf, 0.5, -1., true, margin));   // through S
  EXPECT_TRUE(is_dominated_by_vertices(w, 0., 1., inf, 0., inf, 0.5, -1., true, margin));   // through E
  EXPECT_TRUE(is_dominated_by_vertices(w, 0., 1., inf, inf, 0., 0.2, -0.1, true, margin));  // through the far vertex
  const W from_end = window(-0.8, -0.2, -0.5, -1, 2, 0, 1);
  EXPECT_TRUE(is_dominated_by_vertices(from_end, -1., 0., 0., inf, inf, -0.5, -1., true, margin));
  EXPECT_TRUE(is_dominated_by_vertices(from_end, -1., 0., inf, 0., inf, -0.5, -1., true, margin));
  // The path through S is measured from S, not from x = 0: 2.5 + 0.8 is longer than w(b1).
  EXPECT_FALSE(is_dominated_by_vertices(from_end, -1., 0., 2.5, inf, inf, -0.5, -1., true, margin));
}

TEST(Vertex_check, a_window_shorter_than_every_path_through_a_vertex_is_kept)
{
  const W w = window(0.2, 0.8, 0.5, -1, 0, 0, 1);
  EXPECT_FALSE(is_dominated_by_vertices(w, 0., 1., 1., 1., 1., 0.5, -1., true, margin));
  // Exactly tied with the path through S: kept.
  EXPECT_FALSE(is_dominated_by_vertices(w, 0., 1., w.distance_at_b1() - 0.8, inf, inf, 0.5, -1., true, margin));
}

// Rule 1: a window sees the apex C through the point of its interval
// nearest to the line from its source to C.
TEST(Rule_1, apex_visibility_is_straight_inside_the_interval_and_bent_outside)
{
  const W w = window(0, 1, 0.5, -1, 0.25, 0, 1);
  const Apex_visibility<double> straight = apex_visibility(w, 0.5, 1.);
  EXPECT_DOUBLE_EQ(straight.t, 0.5);
  EXPECT_DOUBLE_EQ(straight.sp, 0.5);
  EXPECT_DOUBLE_EQ(straight.distance, 0.25 + 2);
  const Apex_visibility<double> bent = apex_visibility(w, 3., 1.);   // the line crosses the edge at 1.75
  EXPECT_DOUBLE_EQ(bent.t, 1.75);
  EXPECT_DOUBLE_EQ(bent.sp, 1.);
  EXPECT_DOUBLE_EQ(bent.distance, 0.25 + std::sqrt(1.25) + std::sqrt(5.));
}

// One angle one split: the first window to reach C = (0.5, 1) through the
// edge occupies the angle; a later, longer one is cut at the occupant's S
// (its rays crossing [S, C] removed), a tied one is not, a shorter one
// takes the angle over, and then cuts the windows that came before it in
// its list (they cross the face together).
TEST(One_angle_one_split, later_longer_windows_are_cut_at_the_occupants_path)
{
  Apex_occupant<double> occupant;
  const W first = window(0, 1, 0.4, -1, 0, 0, 1);
  occupant.occupy(apex_visibility(first, 0.5, 1.), first);
  EXPECT_FALSE(occupant.barrier(apex_visibility(first, 0.5, 1.), margin).first);
  EXPECT_DOUBLE_EQ(occupant.point, 0.45);   // where the line from (0.4, -1) to C crosses the edge
  EXPECT_DOUBLE_EQ(occupant.distance, std::sqrt(0.01 + 4));

  const W longer = window(0.2, 0.9, 0.8, -1, 0.1, 0, 1);
  occupant.occupy(apex_visibility(longer, 0.5, 1.), longer);
  const std::pair<bool, double> b = occupant.barrier(apex_visibility(longer, 0.5, 1.), margin);
  EXPECT_TRUE(b.first);
  EXPECT_DOUBLE_EQ(b.second, 0.45);
  EXPECT_DOUBLE_EQ(occupant.point, 0.45);   // still the first one's

  const W tied = window(0, 1, 0.6, -1, 0, 0, 1);   // mirror image: the same distance to C
  occupant.occupy(apex_visibility(tied, 0.5, 1.), tied);
  EXPECT_FALSE(occupant.barrier(apex_visibility(tied, 0.5, 1.), margin).first);

  const W shorter = window(0, 1, 0.5, -0.5, 0, 0, 1);
  occupant.occupy(apex_visibility(shorter, 0.5, 1.), shorter);
  EXPECT_FALSE(occupant.barrier(apex_visibility(shorter, 0.5, 1.), margin).first);
  EXPECT_DOUBLE_EQ(occupant.distance, 1.5);
  EXPECT_DOUBLE_EQ(occupant.point, 0.5);
  const std::pair<bool, double> f = occupant.barrier(apex_visibility(first, 0.5, 1.), margin);
  EXPECT_TRUE(f.first);
  EXPECT_DOUBLE_EQ(f.second, 0.5);
}

// One angle one split, and Rule 1 alike: a window whose source is one point
// with the occupant's (as close as a vertex beside a source that emits) is
// not cut by it, however much longer at C (propagate_list asks
// are_one_point with the occupant's image); one a little farther is.
TEST(One_angle_one_split, a_window_of_one_point_with_the_occupant_is_not_cut)
{
  const double d = 5e-8;
  Apex_occupant<double> occupant;
  const W source = window(0, 1, 0.5, -1, 0, 0, 1);
  occupant.occupy(apex_visibility(source, 0.5, 1.), source);
  const W vertex = window(0, 1, 0.5 + d, -1, d, 0, 1);   // longer at C by d
  occupant.occupy(apex_visibility(vertex, 0.5, 1.), vertex);
  EXPECT_EQ(occupant.image.px, source.px);   // the occupant is still the source
  EXPECT_TRUE(occupant.barrier(apex_visibility(vertex, 0.5, 1.), margin).first);
  EXPECT_TRUE(are_one_point(vertex, occupant.image, one_point, margin));
  const W farther = window(0, 1, 0.5 + 4 * d, -1, 4 * d, 0, 1);
  EXPECT_TRUE(occupant.barrier(apex_visibility(farther, 0.5, 1.), margin).first);
  EXPECT_FALSE(are_one_point(farther, occupant.image, one_point, margin));
  const W later = window(0, 1, 0.5 + d, -1, 3 * d, 0, 1);   // the same point, by a path longer than from the source
  EXPECT_TRUE(occupant.barrier(apex_visibility(later, 0.5, 1.), margin).first);
  EXPECT_FALSE(are_one_point(later, occupant.image, one_point, margin));
}

// MMP's window trimming: two windows crossing once split the overlap at their tie.
TEST(Window_trimming, crossing_windows_are_cut_at_their_tie)
{
  W a = window(0, 1, 0, -1, 0, 0, 1);   // from below 0 and below 1, tied at x = 0.5
  W b = window(0, 1, 1, -1, 0, 0, 1);
  EXPECT_EQ(trim_window_pair(a, b, margin, one_point), Pair_outcome::keep_both);
  EXPECT_NEAR(a.b1, 0.5, 1e-9);
  EXPECT_NEAR(b.b0, 0.5, 1e-9);
  EXPECT_GE(a.b1, b.b0);   // the band where rounding could decide stays covered twice
  EXPECT_FALSE(a.exact1);
  EXPECT_FALSE(b.exact0);
  EXPECT_EQ(a.b0, 0.);
  EXPECT_EQ(b.b1, 1.);
}

// Equal sigmas: the tie is a double root of MMP's quadratic, whose
// discriminant, expanded, loses its sign to rounding (couplingdown.off, the
// trimming variants 1.4e-4 x diagonal too long before the factored form).
TEST(Window_trimming, equal_sigmas_are_cut_at_the_bisector)
{
  W k = window(0.051921180136048933, 0.11163490070179664, 0.12716526004192585, -0.020690011564292607, 0, 0, 1);
  W c = window(0, 0.083619852418748725, 0.12553052755596467, -0.024564666007673906, 0, 0, 1);
  const W k0 = k, c0 = c;
  EXPECT_EQ(trim_window_pair(k, c, margin, one_point), Pair_outcome::keep_both);
  // The windows meet where the bisector of their sources crosses the edge.
  const double tie = c.b1;
  EXPECT_NEAR(k.b0, tie, 1e-9);
  EXPECT_NEAR(distance_to_source(k0, tie), distance_to_source(c0, tie), 1e-9);
  EXPECT_GT(tie, 0.07);
  EXPECT_LT(tie, 0.075);
}

TEST(Window_trimming, a_window_longer_over_its_whole_interval_is_removed)
{
  W a = window(0, 1, 0.5, -1, 0, 0, 1);
  W b = window(0.2, 0.8, 0.5, -1, 0.1, 0, 1);   // the same source, 0.1 farther
  EXPECT_EQ(trim_window_pair(a, b, margin, one_point), Pair_outcome::second_removed);
  W c = window(0.2, 0.8, 0.5, -1, 0.1, 0, 1);
  EXPECT_EQ(trim_window_pair(c, a, margin, one_point), Pair_outcome::first_removed);
}

// A vertex beside the source, within the proximity tolerance, emits to
// carry on the rays that rounding splits between the two: their windows
// are one point, and neither cuts the other, though the source's window is
// shorter everywhere.  Farther apart, or with a sigma higher than the
// distance from the source, the longer window is cut as any other.
TEST(Window_trimming, a_vertex_beside_the_source_is_not_cut_by_it)
{
  const double d = 5e-8;   // the vertex is 5e-8 beside the source, reached from it
  W source = window(0, 1, 0.5, -1, 0, 0, 1);
  W vertex = window(0, 1, 0.5 + d, -1, d, 0, 1);   // longer everywhere, by 2.7e-8 at least
  EXPECT_EQ(trim_window_pair(source, vertex, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(vertex.b0, 0.);
  EXPECT_EQ(vertex.b1, 1.);
  EXPECT_EQ(source.b0, 0.);
  EXPECT_EQ(source.b1, 1.);

  W farther = window(0, 1, 0.5 + 4 * d, -1, 4 * d, 0, 1);
  EXPECT_EQ(trim_window_pair(source, farther, margin, one_point), Pair_outcome::second_removed);
  W later = window(0, 1, 0.5 + d, -1, 3 * d, 0, 1);   // the same point, by a path longer than from the source
  EXPECT_EQ(trim_window_pair(source, later, margin, one_point), Pair_outcome::second_removed);
}

// The tie equation has two roots here: the near window wins in the middle.
// The far one, outside it on both sides, cannot lose its middle and stays
// whole; the near one, inside, keeps only the middle.
TEST(Window_trimming, two_ties_cut_only_the_inner_window)
{
  W outer = window(0, 1, 0.5, -1, 0, 0, 1);
  W inner = window(0.2, 0.8, 0.5, -0.2, 0.75, 0, 1);
  EXPECT_EQ(trim_window_pair(outer, inner, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(outer.b0, 0.);
  EXPECT_EQ(outer.b1, 1.);
  // Ties where sqrt(u^2 + 1) = 0.75 + sqrt(u^2 + 0.04), u = x - 0.5: sqrt(u^2 + 0.04) = 0.265.
  const double u = std::sqrt(0.265 * 0.265 - 0.04);
  EXPECT_NEAR(inner.b0, 0.5 - u, 1e-9);
  EXPECT_NEAR(inner.b1, 0.5 + u, 1e-9);
}

// MMP's edge-resident windows (VTP-MMP): a window waiting on an edge is cut
// where a later, shorter one arrives, before it propagates, from either
// side of the edge; one beaten everywhere is removed, and freed once its
// list comes up.  Halfedges 0 and 1 are the two sides of an edge of length 1.
TEST(Edge_windows, a_waiting_window_shrinks_where_a_new_one_is_shorter)
{
  Window_arena<double> arena;
  Edge_windows<double> edges;
  edges.reset(2);
  std::size_t trimmed = 0;
  Window_list list;
  W waiting = window(0, 1, 0, -1, 0, 0, 1);   // from below 0, on halfedge 0
  ASSERT_TRUE(edges.trim(waiting, 0, 1, 1., arena, margin, one_point, trimmed));
  arena.push_back(list, waiting);
  const Index w = list.tail;
  edges.add(w, arena[w], 0, 1, 1.);

  // From below 1, on the same side: the two tie at x = 0.5.
  W right = window(0, 1, 1, -1, 0, 0, 1);
  EXPECT_TRUE(edges.trim(right, 0, 1, 1., arena, margin, one_point, trimmed));
  EXPECT_NEAR(arena[w].b1, 0.5, 1e-9);
  EXPECT_NEAR(arena[w].d1, std::sqrt(1.25), 1e-9);
  EXPECT_FALSE(arena[w].exact1);
  EXPECT_EQ(arena[w].b0, 0.);
  EXPECT_NEAR(right.b0, 0.5, 1e-9);
  EXPECT_FALSE(edges.is_removed(w));

  // From the other side (halfedge 1, where x' = 1 - x): a source 0.1 from the
  // edge at x = 0.2, nearer than the waiting window on all of [0, 0.5].
  W other = window(0, 1, 0.8, -0.1, 0, 0, 1);
  EXPECT_TRUE(edges.trim(other, 1, 0, 1., arena, margin, one_point, trimmed));
  EXPECT_TRUE(edges.is_removed(w));
  EXPECT_EQ(edges.after_propagation(w), Edge_windows<double>::Fate::release);
  EXPECT_GT(trimmed, 2u);
}

// A propagated window stays on its edge to trim later arrivals, and is
// cut in place; one beaten everywhere is freed at once.
TEST(Edge_windows, a_propagated_window_still_trims_and_is_trimmed)
{
  Window_arena<double> arena;
  Edge_windows<double> edges;
  edges.reset(2);
  std::size_t trimmed = 0;
  Window_list list;
  W first = window(0, 1, 0.5, -0.1, 0, 0, 1);
  ASSERT_TRUE(edges.trim(first, 0, 1, 1., arena, margin, one_point, trimmed));
  arena.push_back(list, first);
  const Index w = list.tail;
  edges.add(w, arena[w], 0, 1, 1.);
  EXPECT_EQ(edges.after_propagation(w), Edge_windows<double>::Fate::keep);

  // Farther everywhere: removed by the propagated window.
  W late = window(0.2, 0.8, 0.5, -0.1, 0.1, 0, 1);
  EXPECT_FALSE(edges.trim(late, 0, 1, 1., arena, margin, one_point, trimmed));

  // Nearer on the right end, from the other side: the propagated one is cut.
  W near = window(0, 0.5, 0.1, -0.01, 0, 0, 1);   // above x = 0.9 in the first one's frame
  EXPECT_TRUE(edges.trim(near, 1, 0, 1., arena, margin, one_point, trimmed));
  // The tie of sqrt((x - 0.5)^2 + 0.01) and sqrt((x - 0.9)^2 + 0.0001).
  EXPECT_NEAR(arena[w].b1, (0.56 - 0.0099) / 0.8, 1e-6);
  EXPECT_EQ(arena[w].b0, 0.);
  EXPECT_FALSE(edges.is_removed(w));
}

// Settling: a propagated window shorter everywhere than every distance to
// come is reduced to its interval, which still cuts later arrivals there;
// a waiting window, or one not below the bound, stays a window.
TEST(Edge_windows, settled_windows_become_intervals_that_still_cut)
{
  Window_arena<double> arena;
  Edge_windows<double> edges;
  edges.reset(2);
  std::size_t trimmed = 0;
  Window_list list;
  auto hold = [&](W w, Index h) {
    EXPECT_TRUE(edges.trim(w, h, 1 - h, 1., arena, margin, one_point, trimmed));
    arena.push_back(list, w);
    edges.add(list.tail, w, h, 1 - h, 1.);
    return list.tail;
  };
  const Index near = hold(window(0, 0.4, 0.2, -0.1, 0, 0, 1), 0);   // at most sqrt(0.05) = 0.224
  const Index far = hold(window(0.6, 1, 0.8, -0.1, 0, 0, 1), 1);    // the mirror image, from the other side
  const Index waiting = hold(window(0.5, 0.9, 0.7, -0.1, 0, 0, 1), 0);
  edges.after_propagation(near);
  edges.after_propagation(far);
  edges.settle(0.3, arena, margin);
  EXPECT_EQ(arena[waiting].b0, 0.5);   // untouched, still a window
  EXPECT_FALSE(edges.is_removed(waiting));

  // Any later window is at least 0.3 away: the settled [0, 0.4] cuts it there.
  W late = window(0.1, 0.7, 0.4, -0.3, 0, 0, 1);
  EXPECT_TRUE(edges.trim(late, 0, 1, 1., arena, margin, one_point, trimmed));
  EXPECT_EQ(late.b0, 0.4);
  EXPECT_FALSE(late.exact0);
  W inside = window(0.6, 0.9, 0.5, -0.3, 0, 0, 1);   // from the other side: [0.1, 0.4] in halfedge 0's frame
  EXPECT_FALSE(edges.trim(inside, 1, 0, 1., arena, margin, one_point, trimmed));
}

TEST(Window_trimming, identical_windows_keep_both)
{
  W a = window(0, 1, 0.3, -1, 0.2, 0, 1);
  W b = window(0.1, 0.9, 0.3 + 1e-15, -1, 0.2, 0, 1);
  EXPECT_EQ(trim_window_pair(a, b, margin, one_point), Pair_outcome::keep_both);
  EXPECT_EQ(b.b0, 0.1);
  EXPECT_EQ(b.b1, 0.9);
}

// On random pairs (and near-identical ones) the kept parts still give the
// pointwise minimum of the two windows everywhere.
TEST(Window_trimming, the_minimum_distance_is_kept_everywhere)
{
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  auto random_window = [&]() {
    double x0 = uniform(generator), x1 = uniform(generator);
    if(x1 < x0) std::swap(x0, x1);
    return window(x0, x1, 3 * uniform(generator) - 1, -2 * uniform(generator), 0.5 * uniform(generator), 0, 1);
  };
  auto value = [](const W& w, double x) { return w.sigma + distance_to_source(w, x); };
  int trimmed = 0;
  for(int i = 0; i < 20000; ++i) {
    const W a0 = random_window();
    W b0 = random_window();
    if(i % 3 == 0) {
      const double e = std::pow(10., -1 - 15 * uniform(generator));
      b0 = window(b0.b0, b0.b1, a0.px + e * (uniform(generator) - 0.5), a0.py - e * uniform(generator),
                  a0.sigma + e * (uniform(generator) - 0.5), 0, 1);
    }
    W a = a0, b = b0;
    const Pair_outcome o = trim_window_pair(a, b, margin, one_point);
    const bool a_kept = o != Pair_outcome::first_removed, b_kept = o != Pair_outcome::second_removed;
    if(!a_kept || !b_kept || a.b0 != a0.b0 || a.b1 != a0.b1 || b.b0 != b0.b0 || b.b1 != b0.b1) ++trimmed;
    ASSERT_TRUE(!a_kept || (a.b0 >= a0.b0 && a.b1 <= a0.b1 && a.b0 < a.b1));
    ASSERT_TRUE(!b_kept || (b.b0 >= b0.b0 && b.b1 <= b0.b1 && b.b0 < b.b1));
    const double lo = std::min(a0.b0, b0.b0), hi = std::max(a0.b1, b0.b1);
    for(int k = 0; k <= 100; ++k) {
      const double x = lo + (hi - lo) * k / 100;
      double before = inf, after = inf;
      if(x >= a0.b0 && x <= a0.b1) before = std::min(before, value(a0, x));
      if(x >= b0.b0 && x <= b0.b1) before = std::min(before, value(b0, x));
      if(a_kept && x >= a.b0 && x <= a.b1) after = std::min(after, value(a0, x));
      if(b_kept && x >= b.b0 && x <= b.b1) after = std::min(after, value(b0, x));
      ASSERT_LE(after, before + 1e-10 * before) << "pair " << i << " at x = " << x;
    }
  }
  EXPECT_GT(trimmed, 5000);
}

// ---------------------------------------------------------------------------
// Soundness of Rules 2 and 3 by brute force: windows built from real
// geometry (a triangle below the output edge [0, len], sources beyond its
// other two edges, keys measured along the boundary path origin -> apex ->
// end), checked pairwise; every ray a check removes must cross, inside the
// triangle, a point where the other window's kept part is shorter (Prop.
// A.1): past that point it is not a shortest path.

struct Triangle_below
{
  double len, tx, ty;   // the output edge from (0, 0) to (len, 0), the apex (tx, ty), ty < 0
  double first() const { return std::hypot(tx, ty); }          // path length origin -> apex
  double second() const { return std::hypot(len - tx, ty); }   // apex -> end
  // The point of the boundary path at key k.
  void at_key(double k, double& x, double& y) const
  {
    if(k <= first()) { x = tx * k / first(); y = ty * k / first(); return; }
    const double t = (k - first()) / second();
    x = tx + (len - tx) * t; y = ty * (1 - t);
  }
};

// Where the line from (px, py) through (qx, qy) meets y = 0.
double on_output_line(double px, double py, double qx, double qy) { return px + (qx - px) * (-py) / (qy - py); }

// The key where the segment from (px, py) to (x, 0) enters the triangle, or NaN.
double entry_key(const Triangle_below& t, double px, double py, double x)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double best = nan, best_s = -1;
  for(int e = 0; e < 2; ++e) {
    const double ax = e == 0 ? 0 : t.tx, ay = e == 0 ? 0 : t.ty, bx = e == 0 ? t.tx : t.len, by = e == 0 ? t.ty : 0;
    // p + s (X - p) = a + u (b - a)
    const double dx = x - px, dy = -py, ex = bx - ax, ey = by - ay;
    const double den = dx * ey - dy * ex;
    if(den == 0) continue;
    const double s = ((ax - px) * ey - (ay - py) * ex) / den, u = ((ax - px) * dy - (ay - py) * dx) / den;
    if(u < 0 || u > 1 || s < 0 || s > 1) continue;
    if(s > best_s) { best_s = s; best = e == 0 ? u * t.first() : t.first() + u * t.second(); }
  }
  return best;
}

// A window entering through a piece of one of the two input edges from a
// source beyond it, or nothing (false) if its rays do not all reach the output edge.
bool random_window_in(const Triangle_below& t, std::mt19937& g, W& w, bool keys_known)
{
  std::uniform_real_distribution<double> u(0, 1);
  const int edge = int(g() % 2);
  double k0 = u(g), k1 = u(g);
  if(k1 < k0) std::swap(k0, k1);
  if(edge == 0) { k0 *= t.first(); k1 *= t.first(); } else { k0 = t.first() + k0 * t.second(); k1 = t.first() + k1 * t.second(); }
  // The source: beyond the edge's line, at a random distance.
  double ax, ay, bx, by;
  t.at_key(edge == 0 ? 0 : t.first(), ax, ay);
  t.at_key(edge == 0 ? t.first() : t.first() + t.second(), bx, by);
  const double nx = by - ay, ny = ax - bx;   // the normal away from the triangle
  const double nl = std::hypot(nx, ny), along = 2 * u(g) - 0.5, away = std::pow(10., -3 + 4 * u(g));
  const double px = ax + along * (bx - ax) + away * nx / nl, py = ay + along * (by - ay) + away * ny / nl;
  if(py >= 0) return false;
  double x0, y0, x1, y1;
  t.at_key(k0, x0, y0);
  t.at_key(k1, x1, y1);
  const double s0 = on_output_line(px, py, x0, y0), s1 = on_output_line(px, py, x1, y1);
  if(!(s0 >= 0 && s0 <= t.len && s1 >= 0 && s1 <= t.len) || s0 == s1) return false;
  // Rays from one source do not cross: the keys grow with the output parameter.
  EXPECT_LT(s0, s1);
  w = window(s0, s1, px, py, 2 * u(g), k0, k1);
  if(!keys_known) { w.k0 = -inf; w.k1 = inf; w.exact0 = w.exact1 = false; }
  return true;
}

TEST(Pairwise_check, every_removed_ray_is_dominated_where_it_crosses_the_kept_window)
{
  std::mt19937 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, pruned = 0;
  while(checked < 30000) {
    Triangle_below t;
    t.len = 0.5 + u(g);
    t.tx = t.len * (1.6 * u(g) - 0.3);
    t.ty = -(0.05 + u(g));
    W a0, b0;
    const bool known = g() % 4 != 0;
    if(!random_window_in(t, g, a0, known) || !random_window_in(t, g, b0, known || g() % 2)) continue;
    if(g() % 5 == 0) {   // the same source, a near-tie in sigma: two unfoldings
      b0 = a0;
      b0.sigma += std::pow(10., -14 * u(g)) * (u(g) - 0.5);
      double c0 = u(g) * t.len, c1 = u(g) * t.len;
      if(c1 < c0) std::swap(c0, c1);
      b0.b0 = std::max(a0.b0, c0); b0.b1 = std::min(a0.b1, c1);
      if(!(b0.b0 < b0.b1)) continue;
      b0.d0 = distance_to_source(b0, b0.b0); b0.d1 = distance_to_source(b0, b0.b1);
      b0.k0 = -inf; b0.k1 = inf; b0.exact0 = b0.exact1 = false;
    }
    ++checked;
    W a = a0, b = b0;
    // near = 0: the checks themselves, also between the two unfoldings above.
    const Pair_outcome o = check_window_pair(a, b, margin, 0.);
    const bool a_kept = o != Pair_outcome::first_removed, b_kept = o != Pair_outcome::second_removed;
    ASSERT_TRUE(a_kept || b_kept);
    // A removed ray of w0 (original) must cross a point where `other` (kept) is shorter.
    auto dominated = [&](const W& w0, double x, const W& other, bool other_kept) {
      if(!other_kept) return false;
      const double key = entry_key(t, w0.px, w0.py, x);
      double ex, ey;
      if(std::isnan(key)) { ex = x; ey = 0; } else t.at_key(key, ex, ey);
      std::vector<double> fractions;   // along the ray from its entry (0) to (x, 0) (1)
      for(int i = 0; i <= 64; ++i) fractions.push_back(i / 64.);
      for(double end : {other.b0, other.b1}) {   // where it crosses the other's boundary rays
        const W r = window(end, end, other.px, other.py, 0, 0, 0);
        const double f = crossing_fraction(r, end, w0, x);   // along w0's ray from its source
        const double total = std::hypot(x - w0.px, w0.py), entry = std::hypot(ex - w0.px, ey - w0.py);
        if(f * total >= entry) fractions.push_back((f * total - entry) / (total - entry));
      }
      for(double f : fractions) {
        if(f < 0 || f > 1) continue;
        const double yx = ex + f * (x - ex), yy = ey + f * (0 - ey);
        const double via = w0.sigma + std::hypot(yx - w0.px, yy - w0.py);
        if(!(other.py < yy)) continue;
        const double out = on_output_line(other.px, other.py, yx, yy);   // the other's ray through Y ends there
        if(!(out >= other.b0 - 1e-12 && out <= other.b1 + 1e-12)) continue;
        if(other.sigma + std::hypot(yx - other.px, yy - other.py) < via) return true;
      }
      return false;
    };
    auto check_removed = [&](const W& w0, const W& w, bool kept, const W& other, bool other_kept, const char* name) {
      const double hair = 1e-9 * t.len;   // rays at a cut tie there: look at those clearly inside the removed part
      for(int i = 0; i <= 40; ++i) {
        const double x = std::min(w0.b1, w0.b0 + (w0.b1 - w0.b0) * i / 40);
        if(kept && x > w.b0 - hair && x < w.b1 + hair) continue;
        ++pruned;
        ASSERT_TRUE(dominated(w0, x, other, other_kept))
          << "pair " << checked << ": a ray of " << name << " ending at " << x << " was removed, undominated;"
          << " a=[" << a0.b0 << "," << a0.b1 << "] p=(" << a0.px << "," << a0.py << ") s=" << a0.sigma << " k=[" << a0.k0 << "," << a0.k1 << "]"
          << " b=[" << b0.b0 << "," << b0.b1 << "] p=(" << b0.px << "," << b0.py << ") s=" << b0.sigma << " k=[" << b0.k0 << "," << b0.k1 << "]"
          << " outcome " << int(o) << " kept a=[" << a.b0 << "," << a.b1 << "] b=[" << b.b0 << "," << b.b1 << "]";
      }
    };
    check_removed(a0, a, a_kept, b, b_kept, "a");
    check_removed(b0, b, b_kept, a, a_kept, "b");
  }
  std::cout << "checked " << checked << " pruned rays " << pruned << "\n";
  EXPECT_GT(pruned, 10000);
}

} // namespace
