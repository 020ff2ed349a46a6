// Every rule set and secondary merger (pruning_rules.h) is a complete algorithm: the same exact
// distances as CGAL's Surface_mesh_shortest_path and as each other, on real
// meshes (symmetric, with borders, with zero-area faces, several components),
// from vertex and face sources; and each switch really switches its rules.

#include "vtp_test_meshes.h"

namespace {

using namespace vtp_test;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3;

// A rule set, a secondary merger and a wavefront management.
template <class PruningRules, class SecondaryMerge = vtp::Order_free_merge,
          class WavefrontManagement = vtp::Vertex_sorted_management>
struct Variant
{
  typedef PruningRules Rules;
  typedef SecondaryMerge Merge;
  typedef WavefrontManagement Management;
  static std::string name() { return std::string(Rules::name()) + "_" + Merge::name() + "_" + Management::name(); }
};

template <class V>
using Geodesic = CGAL::Surface_mesh_vtp_geodesic<
  Mesh, CGAL::Surface_mesh_vtp_geodesic_traits<K, typename V::Rules, typename V::Merge, typename V::Management> >;

typedef Variant<vtp::Vtp_pruning> Vtp;

template <class V>
class Rule_set : public ::testing::Test {};

typedef ::testing::Types<Vtp, Variant<vtp::Exhaustive_pruning>, Variant<vtp::Without_rule_1_pruning>,
                         Variant<vtp::Without_rules_2_3_pruning>, Variant<vtp::Chen_han_pruning>,
                         Variant<vtp::Mmp_trimming>, Variant<vtp::Vtp_trimming>,
                         Variant<vtp::Vtp_pruning, vtp::Order_preserving_merge>,
                         Variant<vtp::Vtp_pruning, vtp::Order_free_merge, vtp::Face_sorted_management>,
                         Variant<vtp::Vtp_pruning, vtp::Order_preserving_merge, vtp::Face_sorted_management> >
  Rule_sets;

struct Rule_set_names
{
  template <class V>
  static std::string GetName(int) { return sanitize_test_name(V::name()); }
};

TYPED_TEST_SUITE(Rule_set, Rule_sets, Rule_set_names);

// geosphere and cube-meshed are symmetric (many exact ties), mushroom and
// elephant-with-holes have borders, degtri_sliding zero-area faces, b9_mesh
// several components.
const char* const meshes[] = { "elephant.off", "geosphere.off", "cube-meshed.off", "mushroom.off",
                               "elephant-with-holes.off", "degtri_sliding.off", "b9_mesh.off" };

TYPED_TEST(Rule_set, distances_match_smsp_from_vertices)
{
  for(const char* name : meshes) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const vertex_descriptor s = first_non_isolated_vertex(*m);
    Geodesic<TypeParam> g(*m);
    g.add_source(s);
    g.propagate();
    std::vector<double> d;
    for(vertex_descriptor v : vertices(*m)) d.push_back(g.distance(v));
    EXPECT_TRUE(distances_match(d, smsp_distances(*m, s), 1e-12 * bbox_diagonal(*m))) << name;
  }
}

// Against the default rule set, from a point of a face, at vertices and at points.
TYPED_TEST(Rule_set, distances_match_vtp_from_a_face_point)
{
  for(const char* name : meshes) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const Location source(Mesh::Face_index(static_cast<Mesh::size_type>(num_faces(*m) / 2)), {{0.2, 0.5, 0.3}});
    Geodesic<TypeParam> g(*m);
    Geodesic<Vtp> reference(*m);
    g.add_source(source);
    reference.add_source(source);
    g.propagate();
    reference.propagate();
    std::vector<double> d, r;
    for(vertex_descriptor v : vertices(*m)) { d.push_back(g.distance(v)); r.push_back(reference.distance(v)); }
    const double tolerance = 1e-12 * bbox_diagonal(*m);
    EXPECT_TRUE(distances_match(d, r, tolerance)) << name;
    for(Mesh::Face_index f : faces(*m)) {
      if(std::size_t(f) % 7) continue;
      const Location q(f, {{0.3, 0.3, 0.4}});
      const double x = g.distance(q), y = reference.distance(q);
      if(std::isinf(y)) EXPECT_EQ(x, y) << name;
      else EXPECT_NEAR(x, y, tolerance) << name << " face " << std::size_t(f);
    }
  }
}

// The switches do what they say: a disabled rule prunes nothing, an enabled
// one prunes something, and the exhaustive checks prune at least as many
// windows as the neighbour checks at merges.
TYPED_TEST(Rule_set, the_rule_switches_are_real)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Geodesic<TypeParam> g(*m);
  g.add_source(vertex_descriptor(0));
  g.propagate();
  const vtp::Statistics& s = g.statistics();
  typedef typename TypeParam::Rules Rules;
  EXPECT_EQ(s.pruned_rule_1 > 0, Rules::rule_1);
  EXPECT_EQ(s.pruned_rule_2 > 0, Rules::rules_2_3);
  EXPECT_EQ(s.pruned_rule_3 > 0, Rules::rules_2_3);
  EXPECT_EQ(s.pruned_vertex_check > 0, Rules::checking_with_vertices);
  EXPECT_EQ(s.pruned_one_angle_one_split > 0, Rules::one_angle_one_split);
  EXPECT_EQ(s.pruned_edge_trimming > 0, Rules::edge_trimming || Rules::pairwise_trimming);

  Geodesic<Vtp> reference(*m);
  reference.add_source(vertex_descriptor(0));
  reference.propagate();
  const vtp::Statistics& r = reference.statistics();
  // Without VTP's rules more windows go on, except with MMP's edge trimming, which cuts the windows
  // still waiting where a later one is shorter (without that, 2.5 times VTP's windows on bunny00.off).
  if((!Rules::rule_1 || !Rules::rules_2_3) && !Rules::edge_trimming) EXPECT_GT(s.windows_propagated, r.windows_propagated);
  if(Rules::edge_trimming) EXPECT_LT(s.windows_propagated, 1.4 * r.windows_propagated);
  // Trimming on the overlaps adds to the pairwise checks.
  if(Rules::pairwise_trimming) EXPECT_LE(s.windows_propagated, r.windows_propagated);
  if(Rules::exhaustive) EXPECT_LE(s.windows_propagated, r.windows_propagated);
  // The merger and the management change the order of windows, hence what is pruned.
  if(TypeParam::Merge::order_preserving || TypeParam::Management::face_sorted)
    EXPECT_NE(s.windows_propagated, r.windows_propagated);
}

// Stopping at a target works with every variant: exact where finite, and early.
TYPED_TEST(Rule_set, stop_vertices_is_exact_and_early)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("mushroom.off");
  ASSERT_TRUE(m);
  Geodesic<TypeParam> stopped(*m), reference(*m);
  stopped.add_source(Location(Mesh::Face_index(40), {{0.2, 0.3, 0.5}}));
  reference.add_source(Location(Mesh::Face_index(40), {{0.2, 0.3, 0.5}}));
  reference.propagate();
  std::vector<double> d;
  for(vertex_descriptor v : vertices(*m)) d.push_back(reference.distance(v));
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const vertex_descriptor target(static_cast<Mesh::size_type>(std::find(d.begin(), d.end(), sorted[sorted.size() / 2]) - d.begin()));
  const vertex_descriptor targets[] = { target };
  stopped.propagate(vtp::parameters::stop_vertices(targets));
  const double tolerance = 1e-12 * bbox_diagonal(*m);
  EXPECT_NEAR(stopped.distance(target), d[std::size_t(target)], tolerance);
  EXPECT_LT(stopped.statistics().vertices_popped, reference.statistics().vertices_popped);
  EXPECT_LT(stopped.statistics().windows_propagated, reference.statistics().windows_propagated);
  for(vertex_descriptor v : vertices(*m))
    if(std::isfinite(stopped.distance(v))) EXPECT_NEAR(stopped.distance(v), d[std::size_t(v)], tolerance);
}

// The traits' Path_length_comparison is the one predicate all pruning goes
// through.  One undecided about every comparison within 1e-4 relative (the
// safe branch a filtered predicate takes where its interval straddles 0,
// with a very wide interval) prunes less: still exact, with more windows.
struct Undecided_traits : CGAL::Surface_mesh_vtp_geodesic_traits<K>
{
  Path_length_comparison path_length_comparison_object() const { return Path_length_comparison(1e-4); }
};

TEST(Path_length_comparison, undecided_comparisons_keep_the_distances_exact)
{
  std::size_t safe_windows = 0, pruned_windows = 0;
  for(const char* name : { "geosphere.off", "cube-meshed.off", "mushroom.off", "degtri_sliding.off", "elephant.off" }) {
    std::shared_ptr<const Mesh> m = cached_cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Undecided_traits> safe(*m);
    Geodesic<Vtp> pruned(*m);
    safe.add_source(vertex_descriptor(0));
    pruned.add_source(vertex_descriptor(0));
    safe.propagate();
    pruned.propagate();
    std::vector<double> d;
    for(vertex_descriptor v : vertices(*m)) d.push_back(safe.distance(v));
    EXPECT_TRUE(distances_match(d, smsp_distances(*m, vertex_descriptor(0)), 1e-12 * bbox_diagonal(*m))) << name;
    // Where every win is clear (planar cube-meshed, tiny degtri_sliding) nothing changes.
    EXPECT_GE(safe.statistics().windows_propagated, pruned.statistics().windows_propagated) << name;
    safe_windows += safe.statistics().windows_propagated;
    pruned_windows += pruned.statistics().windows_propagated;
  }
  EXPECT_GT(safe_windows, pruned_windows);
}

} // namespace
