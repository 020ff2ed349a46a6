// The traits models on double: the filtered model (interval comparisons,
// the safe branch where uncertain) and frames measured from the finer end
// of every edge, against the default model and SMSP.  The number types more
// precise than double are in test_high_precision.cpp.

#include "vtp_test_meshes.h"

#include <atomic>
#include <random>

namespace {

using namespace vtp_test;

// The filtered model: interval comparisons, the safe branch where uncertain.
// With its default error bound it prunes what the default margin prunes,
// give or take the decisions near the margin; with a very wide one (the test
// switch) it takes the safe branch on every near-tie: still exact, more windows.
TEST(Filtered_traits, distances_are_exact_and_uncertain_decisions_prune_nothing)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_filtered_traits<K> Filtered;
  std::size_t filtered_windows = 0, safe_windows = 0, default_windows = 0, all_uncertain = 0, all_forced = 0;
  for(const char* name : { "elephant.off", "geosphere.off", "mushroom.off", "degtri_sliding.off", "b9_mesh.off" }) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const vertex_descriptor s = first_non_isolated_vertex(*m);
    std::atomic<std::size_t> uncertain{0}, forced{0};
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Filtered> filtered(*m, Filtered(&uncertain));
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Filtered> safe(*m, Filtered(&forced, 1e-5));
    CGAL::Surface_mesh_vtp_geodesic<Mesh> reference(*m);
    for(auto* g : { &filtered, &safe }) { g->add_source(s); g->propagate(); }
    reference.add_source(s);
    reference.propagate();
    const std::vector<double> exact = smsp_distances(*m, s);
    std::vector<double> d, e;
    for(vertex_descriptor v : vertices(*m)) { d.push_back(filtered.distance(v)); e.push_back(safe.distance(v)); }
    const double tolerance = 1e-12 * bbox_diagonal(*m);
    EXPECT_TRUE(distances_match(d, exact, tolerance)) << name;
    EXPECT_TRUE(distances_match(e, exact, tolerance)) << name;
    EXPECT_GE(forced.load(), uncertain.load()) << name;   // the tiny degtri_sliding has exact ties only
    all_uncertain += uncertain;
    all_forced += forced;
    filtered_windows += filtered.statistics().windows_propagated;
    safe_windows += safe.statistics().windows_propagated;
    default_windows += reference.statistics().windows_propagated;
  }
  EXPECT_GT(all_forced, all_uncertain);
  EXPECT_GT(safe_windows, filtered_windows);
  // Certain wins are (almost) the default margin's wins.
  EXPECT_NEAR(double(filtered_windows), double(default_windows), 0.01 * double(default_windows));
}


// Every edge measured from its end with the shorter edges, whatever its length
// (a frame anchor ratio of 1, where the default switches at 64): the frames from
// the end, the mirrors between them and the keys from the shared vertex run on
// ordinary meshes.  Distances, point queries and paths agree with the default
// frames' to rounding, and with SMSP.
struct Anchored_everywhere_traits : CGAL::Surface_mesh_vtp_geodesic_traits<K>
{
  static double frame_anchor_ratio() { return 1; }
};

TEST(Frame_anchors, measuring_every_edge_from_its_finer_end_changes_no_distance)
{
  for(const char* name : { "elephant.off", "mushroom.off", "degtri_sliding.off", "b9_mesh.off", "cheese.off" }) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const vertex_descriptor s = first_non_isolated_vertex(*m);
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Anchored_everywhere_traits> anchored(*m);
    CGAL::Surface_mesh_vtp_geodesic<Mesh> reference(*m);
    anchored.add_source(s);
    anchored.propagate();
    reference.add_source(s);
    reference.propagate();
    const double diagonal = bbox_diagonal(*m);
    EXPECT_TRUE(distances_match(vertex_distances(anchored, *m), vertex_distances(reference, *m), 1e-13 * diagonal)) << name;
    EXPECT_TRUE(distances_match(vertex_distances(anchored, *m), smsp_distances(*m, s), 1e-12 * diagonal)) << name;
    std::mt19937 generator(5);
    std::uniform_real_distribution<double> u(0, 1);
    for(int k = 0; k < 20; ++k) {
      const Mesh::Face_index f(unsigned(generator() % num_faces(*m)));
      const double a = u(generator), b = (1 - a) * u(generator);
      const CGAL::Surface_mesh_vtp_geodesic<Mesh>::Face_location location(f, {{a, b, 1 - a - b}});
      const double d = anchored.distance(location), e = reference.distance(location);
      if(std::isfinite(e)) EXPECT_NEAR(d, e, 1e-13 * diagonal) << name << " face " << f;
      else EXPECT_EQ(d, e) << name << " face " << f;   // another component
      const vertex_descriptor v(unsigned(generator() % num_vertices(*m)));
      std::vector<Point_3> path;
      anchored.shortest_path_points_to_source_points(v, std::back_inserter(path));
      if(std::isfinite(anchored.distance(v))) EXPECT_NEAR(polyline_length(path), anchored.distance(v), 1e-9 * diagonal) << name << " vertex " << v;
    }
  }
}

} // namespace
