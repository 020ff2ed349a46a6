// Extended sweep (ctest label "extended"): every pure-triangle .off mesh of
// CGAL's data set against Surface_mesh_shortest_path, from vertex 0 (or the
// first non-isolated vertex), tolerance 1e-10 x bounding-box diagonal.
//
// SMSP itself is wrong on oblong.off (3 vertices too long, 2.6e-4 relative)
// and blade.off (15 vertices, 5e-8 relative) from vertex 0: there we only
// require our distances to be <= SMSP's + tol, and print where SMSP is longer.

#include "vtp_test_meshes.h"

#include <filesystem>
#include <iostream>
#include <set>

using namespace vtp_test;

namespace {

const double relative_tolerance = 1e-10;
const std::size_t max_vertices = 60000;
const std::size_t variants_max_vertices = 30000;   // VTP-MMP keeps every edge's windows
const std::set<std::string> smsp_defects = {"oblong.off", "blade.off"};

std::vector<std::string> data_set_meshes()
{
  std::vector<std::string> names;
  std::error_code ec;
  for(const auto& e : std::filesystem::directory_iterator(SMVG_CGAL_MESHES_DIR, ec))
    if(e.is_regular_file() && e.path().extension() == ".off") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class Sweep : public ::testing::TestWithParam<std::string> {};

TEST_P(Sweep, from_first_vertex_against_smsp)
{
  const std::string name = GetParam();
  Load_status status;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(name, &status);
  if(status == Load_status::not_triangle) GTEST_SKIP() << name << " has non-triangle faces";
  if(status == Load_status::empty) GTEST_SKIP() << name << " is empty";
  ASSERT_TRUE(m) << name << ": " << to_string(status);
  if(num_vertices(*m) > max_vertices) GTEST_SKIP() << name << " has more than " << max_vertices << " vertices";

  const vertex_descriptor s = first_non_isolated_vertex(*m);
  ASSERT_NE(s, Mesh::null_vertex());
  SCOPED_TRACE(name + ", source vertex " + std::to_string(std::size_t(s)));
  const double tol = relative_tolerance * bbox_diagonal(*m);
  const std::vector<double> ref = smsp_distances(*m, s);
  const std::vector<double> d = vtp_distances(*m, s);
  EXPECT_EQ(d[std::size_t(s)], 0.);

  if(smsp_defects.count(name)) {
    std::size_t smsp_longer = 0;
    double worst = 0;
    EXPECT_TRUE(not_longer_than(d, ref, tol, smsp_longer, worst));
    std::cout << "[ info     ] known SMSP defect on " << name << ": SMSP longer at " << smsp_longer
              << " vertices (worst " << worst << " relative)" << std::endl;
    EXPECT_TRUE(check_geodesic_invariants(*m, std::vector<std::size_t>(1, std::size_t(s)), d, tol));
  } else {
    EXPECT_TRUE(distances_match(d, ref, tol, "SMSP"));
  }
}

// The paper's other rule sets and the filtered model agree with VTP (itself
// checked against SMSP above) on every mesh, from a vertex and from a point
// of a face.  (The sweep that found the trimming's discriminant bug.)
template <class Traits, class Source>
std::vector<double> distances_with(const Mesh& m, const Source& source)
{
  CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits> g(m);
  g.add_source(source);
  g.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
  std::vector<double> d;
  for(vertex_descriptor v : vertices(m)) d.push_back(g.distance(v));
  return d;
}

template <class Source>
void expect_rule_sets_agree_with_vtp(const Mesh& m, const Source& source, double tol)
{
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3;
  const std::vector<double> reference = distances_with<CGAL::Surface_mesh_vtp_geodesic_traits<K> >(m, source);
  EXPECT_TRUE(distances_match(distances_with<CGAL::Surface_mesh_vtp_geodesic_traits<K, vtp::Chen_han_pruning> >(m, source), reference, tol, "VTP"));
  EXPECT_TRUE(distances_match(distances_with<CGAL::Surface_mesh_vtp_geodesic_traits<K, vtp::Mmp_trimming> >(m, source), reference, tol, "VTP"));
  EXPECT_TRUE(distances_match(distances_with<CGAL::Surface_mesh_vtp_geodesic_traits<K, vtp::Vtp_trimming> >(m, source), reference, tol, "VTP"));
  EXPECT_TRUE(distances_match(distances_with<CGAL::Surface_mesh_vtp_geodesic_filtered_traits<K> >(m, source), reference, tol, "VTP"));
}

TEST_P(Sweep, rule_sets_and_the_filtered_model_agree_with_vtp)
{
  const std::string name = GetParam();
  Load_status status;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(name, &status);
  if(status != Load_status::ok) GTEST_SKIP() << name << ": " << to_string(status);
  if(num_vertices(*m) > variants_max_vertices) GTEST_SKIP() << name << " has more than " << variants_max_vertices << " vertices";
  const double tol = 1e-12 * bbox_diagonal(*m);
  {
    SCOPED_TRACE(name + ", from the first vertex");
    expect_rule_sets_agree_with_vtp(*m, first_non_isolated_vertex(*m), tol);
  }
  {
    SCOPED_TRACE(name + ", from a face point");
    const Location point(Mesh::Face_index(static_cast<Mesh::size_type>(num_faces(*m) / 2)), {{0.2, 0.5, 0.3}});
    expect_rule_sets_agree_with_vtp(*m, point, tol);
  }
}

INSTANTIATE_TEST_SUITE_P(Cgal_data_set, Sweep, ::testing::ValuesIn(data_set_meshes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return sanitize_test_name(info.param);
                         });

} // namespace
