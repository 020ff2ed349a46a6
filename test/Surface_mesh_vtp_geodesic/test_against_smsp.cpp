// Exact geodesic distances of Surface_mesh_vtp_geodesic against CGAL's
// Surface_mesh_shortest_path on meshes of CGAL's data set, and the geodesic
// invariants (Euclidean lower bound, Dijkstra upper bound, 1-Lipschitz along
// edges) on the meshes where SMSP itself is known to be wrong.
//
// Known oracle defects (not compared against SMSP here): from vertex 0,
// SMSP returns distances that are too long on oblong.off (3 vertices, about
// 2.6e-4 relative) and on blade.off (15 vertices, about 5e-8 relative).
// Those two meshes are checked with the invariants and with d <= SMSP + tol;
// oblong.off also against SMSP with the exact-constructions kernel, which
// agrees with us there (1e-12 x diagonal, three sources).  blade.off is too
// large for that kernel within the test budget.

#include "vtp_test_meshes.h"

#include <iostream>

using namespace vtp_test;

namespace {

const double relative_tolerance = 1e-12;   // times the bounding-box diagonal
const unsigned source_seed = 20160724u;    // fixed: the sources are reproducible

// Source slot 0 is vertex 0 (or the first non-isolated vertex), slots 1 and 2
// are pseudo-random non-isolated vertices.
vertex_descriptor source_of_slot(const Mesh& m, int slot)
{
  const vertex_descriptor v0 = first_non_isolated_vertex(m);
  if(slot == 0) return v0;
  const std::vector<vertex_descriptor> r = pseudo_random_vertices(m, 2, v0, source_seed);
  return r.at(slot - 1);
}

struct Case
{
  std::string mesh;
  int slot;
};

// Readable parameter in gtest's messages (instead of a byte dump).
void PrintTo(const Case& c, std::ostream* os)
{
  *os << c.mesh << (c.slot == 0 ? " from vertex 0" : " from pseudo-random source #" + std::to_string(c.slot));
}

std::string case_name(const ::testing::TestParamInfo<Case>& info)
{
  return sanitize_test_name(info.param.mesh) + (info.param.slot == 0 ? "_v0" : "_rand" + std::to_string(info.param.slot));
}

std::vector<Case> cases_of(const std::vector<std::string>& meshes)
{
  std::vector<Case> cases;
  for(const std::string& m : meshes)
    for(int slot = 0; slot < 3; ++slot) cases.push_back(Case{m, slot});
  return cases;
}

std::shared_ptr<const Mesh> load_or_fail(const std::string& name)
{
  Load_status status;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(name, &status);
  EXPECT_TRUE(m) << name << ": " << to_string(status);
  return m;
}

// A case's mesh, source vertex and tolerance, loaded before each test.
class Case_test : public ::testing::TestWithParam<Case>
{
protected:
  void SetUp() override
  {
    const Case& c = GetParam();
    mesh = load_or_fail(c.mesh);
    ASSERT_TRUE(mesh);
    source = source_of_slot(*mesh, c.slot);
    ASSERT_NE(source, Mesh::null_vertex());
    tol = relative_tolerance * bbox_diagonal(*mesh);
  }
  std::string label() const { return GetParam().mesh + ", source vertex " + std::to_string(std::size_t(source)); }

  std::shared_ptr<const Mesh> mesh;
  vertex_descriptor source;
  double tol = 0;
};

// ---------------------------------------------------------------------------
// Comparison with SMSP

class Against_smsp : public Case_test {};

TEST_P(Against_smsp, distances_match_to_1e12_of_the_diagonal)
{
  SCOPED_TRACE(label());
  RecordProperty("source_vertex", std::to_string(std::size_t(source)));
  const std::vector<double> ref = smsp_distances(*mesh, source);
  const std::vector<double> d = vtp_distances(*mesh, source);
  EXPECT_EQ(d[std::size_t(source)], 0.);
  EXPECT_TRUE(distances_match(d, ref, tol, "SMSP"));
}

// Boundaries, several components, the three symmetric meshes, degenerate
// faces, touching boundary loops (polygon_mesh.off, whose soup goes through
// orient_polygon_soup, which splits the 3 pinched vertices), duplicate points
// (boeing.off), an isolated vertex (cube-ouvert.off) and a 44K-vertex mesh.
INSTANTIATE_TEST_SUITE_P(Cgal_data, Against_smsp,
  ::testing::ValuesIn(cases_of({
    "geosphere.off", "larger_sphere.off", "cube-meshed.off", "sphere.off",
    "cow.off", "degtri_sliding.off", "polygon_mesh.off", "plane.off",
    "knot2.off", "bones.off", "b9_mesh.off", "blobby_3cc.off",
    "elephant.off", "elephant-with-holes.off", "boeing.off", "mech-holes-shark.off",
    "cheese.off", "handle.off", "mushroom.off", "cube-ouvert.off",
    "tetrahedron.off", "open_cube.off", "cylinder.off", "refined_elephant.off"})),
  case_name);

// ---------------------------------------------------------------------------
// Invariants, including the two meshes where SMSP is wrong

class Invariants : public Case_test {};

TEST_P(Invariants, euclidean_dijkstra_and_lipschitz_bounds)
{
  SCOPED_TRACE(label());
  const std::vector<double> d = vtp_distances(*mesh, source);
  EXPECT_TRUE(check_geodesic_invariants(*mesh, std::vector<std::size_t>(1, std::size_t(source)), d, tol));
}

INSTANTIATE_TEST_SUITE_P(Cgal_data, Invariants,
  ::testing::ValuesIn(cases_of({"oblong.off", "blade.off", "cow.off", "knot2.off",
                                "elephant-with-holes.off", "b9_mesh.off", "cube-meshed.off",
                                "degtri_sliding.off"})),
  case_name);

// On oblong.off and blade.off SMSP's distances are too long at a few vertices
// (a known defect of SMSP); ours must never be longer than SMSP's.
class Not_longer_than_smsp : public Case_test {};

TEST_P(Not_longer_than_smsp, distances_at_most_smsp)
{
  SCOPED_TRACE(label());
  const std::vector<double> ref = smsp_distances(*mesh, source);
  const std::vector<double> d = vtp_distances(*mesh, source);
  std::size_t smsp_longer = 0;
  double worst = 0;
  EXPECT_TRUE(not_longer_than(d, ref, tol, smsp_longer, worst));
  std::cout << "[ info     ] " << label() << ": SMSP longer than VTP by more than "
            << tol << " at " << smsp_longer << " vertices (worst " << worst << " relative)" << std::endl;
  RecordProperty("smsp_longer_vertices", std::to_string(smsp_longer));
}

INSTANTIATE_TEST_SUITE_P(Smsp_defects, Not_longer_than_smsp,
  ::testing::ValuesIn(cases_of({"oblong.off", "blade.off"})), case_name);

// From below: where SMSP is longer than us, and at random vertices, our
// distance is the length of a path on the surface (so the true distance is
// not longer than ours).
class Paths_prove_the_distances : public Case_test {};

TEST_P(Paths_prove_the_distances, where_smsp_is_longer_and_at_random_vertices)
{
  SCOPED_TRACE(label());
  CGAL::Surface_mesh_vtp_geodesic<Mesh> g(*mesh);
  g.add_source(source);
  g.propagate();
  const std::vector<double> ref = smsp_distances(*mesh, source);
  std::vector<vertex_descriptor> checked = pseudo_random_vertices(*mesh, 200, source, 5);
  std::size_t smsp_longer = 0;
  for(vertex_descriptor v : vertices(*mesh))
    if(ref[std::size_t(v)] - g.distance(v) > tol) { checked.push_back(v); ++smsp_longer; }
  for(vertex_descriptor v : checked)
    EXPECT_TRUE(path_is_on_the_surface(g, *mesh, v, 1e-13 * bbox_diagonal(*mesh))) << "vertex " << std::size_t(v);
  std::cout << "[ info     ] " << label() << ": " << checked.size() << " paths checked, " << smsp_longer
            << " where SMSP is longer" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Cgal_meshes, Paths_prove_the_distances,
  ::testing::ValuesIn(cases_of({"oblong.off", "blade.off"})), case_name);

// On oblong.off SMSP with Epick is too long at 3 vertices from vertex 0
// (2.6e-4 relative); with Epeck it agrees with three other exact codes.  So
// the exact-kernel SMSP is the oracle here, at the usual tolerance.
class Against_exact_kernel_smsp : public Case_test {};

TEST_P(Against_exact_kernel_smsp, distances_match_to_1e12_of_the_diagonal)
{
  SCOPED_TRACE(label());
  EXPECT_TRUE(distances_match(vtp_distances(*mesh, source), smsp_exact_kernel_distances(*mesh, source), tol,
                              "SMSP with Epeck"));
}

INSTANTIATE_TEST_SUITE_P(Smsp_defects, Against_exact_kernel_smsp,
  ::testing::ValuesIn(cases_of({"oblong.off"})), case_name);

} // namespace
