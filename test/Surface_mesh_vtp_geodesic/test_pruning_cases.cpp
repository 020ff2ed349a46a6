// Hand-built window configurations in one triangle, in the frame of its
// output edge (x along the edge from 0 to 1, the next face on y > 0, the
// windows' sources below): for each pruning case the engine implements, one
// configuration where it must prune and one where it must not.

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_checking_with_vertices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_one_angle_two_sides.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Rule_pairwise_window_check.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace CGAL::Surface_mesh_vtp_geodesics_3::internal;
typedef Window<double> W;

const Distance_margin<double> margin(1e-11);
const double inf = std::numeric_limits<double>::infinity();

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
  w.source = 0; w.prev = w.next = null_index;
  return w;
}

// Rule 2 / Prop. A.1 with ordered keys: every ray of f ending after K = 0.5
// crosses g's boundary ray ending at K, where g is shorter: f keeps [0, 0.5].
TEST(Pairwise_check, key_ordered_windows_trim_the_rays_that_cross_a_shorter_boundary_ray)
{
  W f = window(0, 1, 0.2, -1, 0.5, 0, 1);
  W g = window(0.5, 1.5, 0.8, -1, 0, 2, 3);
  EXPECT_EQ(check_window_pair(f, g, margin), Pair_outcome::keep_both);
  EXPECT_EQ(f.b1, 0.5);
  EXPECT_FALSE(f.exact1);
  EXPECT_EQ(g.b0, 0.5);
  EXPECT_EQ(g.b1, 1.5);
}

TEST(Pairwise_check, key_ordered_windows_tied_at_the_crossing_are_kept)
{
  W f = window(0, 1, 0.2, -1, 0, 0, 1);   // both at distance sqrt(1.09) at x = 0.5
  W g = window(0.5, 1.5, 0.8, -1, 0, 2, 3);
  EXPECT_EQ(check_window_pair(f, g, margin), Pair_outcome::keep_both);
  EXPECT_EQ(f.b1, 1.);
  EXPECT_EQ(g.b0, 0.5);
}

// Overlapping keys: only the pointwise dominance applies.  A window shorter
// over the whole overlap removes the other one; a near tie removes nothing.
TEST(Pairwise_check, a_window_dominated_over_the_overlap_is_removed)
{
  W a = window(0, 1, 0.5, -1, 0, 0, 1, false);
  W b = window(0, 1, 0.5, -1, 1, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin), Pair_outcome::second_removed);
  W c = window(0, 1, 0.5, -1, 1, 0, 1, false);
  W d = window(0, 1, 0.5, -1, 0, 0, 1, false);
  EXPECT_EQ(check_window_pair(c, d, margin), Pair_outcome::first_removed);
}

TEST(Pairwise_check, near_ties_within_the_margin_are_kept)
{
  W a = window(0, 1, 0.5, -1, 1, 0, 1, false);
  W b = window(0, 1, 0.5, -1, 1 + 1e-13, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin), Pair_outcome::keep_both);
  EXPECT_EQ(b.b0, 0.);
  EXPECT_EQ(b.b1, 1.);
}

// Two sources on either side, each shorter on its own half: a partial
// dominance trims nothing pointwise (neither wins at both ends).
TEST(Pairwise_check, windows_each_shorter_on_one_side_are_both_kept)
{
  W a = window(0, 1, 0, -1, 0, 0, 1, false);
  W b = window(0, 1, 1, -1, 0, 0, 1, false);
  EXPECT_EQ(check_window_pair(a, b, margin), Pair_outcome::keep_both);
  EXPECT_EQ(a.b1, 1.);
  EXPECT_EQ(b.b0, 0.);
}

// Checking with vertices (Case 12): the start vertex S (x = 0) at distance
// d_start reaches the window's end b1 in d_start + b1.
TEST(Vertex_check, a_window_longer_than_the_path_through_a_vertex_is_removed)
{
  const W w = window(0.2, 0.8, 0.5, -1, 2, 0, 1);
  EXPECT_TRUE(is_dominated_by_vertices(w, 1., 0., inf, inf, 0.5, -1., true, margin));   // through S
  EXPECT_TRUE(is_dominated_by_vertices(w, 1., inf, 0., inf, 0.5, -1., true, margin));   // through E
  EXPECT_TRUE(is_dominated_by_vertices(w, 1., inf, inf, 0., 0.2, -0.1, true, margin));  // through the far vertex
}

TEST(Vertex_check, a_window_shorter_than_every_path_through_a_vertex_is_kept)
{
  const W w = window(0.2, 0.8, 0.5, -1, 0, 0, 1);
  EXPECT_FALSE(is_dominated_by_vertices(w, 1., 1., 1., 1., 0.5, -1., true, margin));
  // Exactly tied with the path through S: kept.
  EXPECT_FALSE(is_dominated_by_vertices(w, 1., w.distance_at_b1() - 0.8, inf, inf, 0.5, -1., true, margin));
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

} // namespace
