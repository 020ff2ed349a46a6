// Extended sweep (ctest label "extended"): every pure-triangle .off mesh of
// CGAL's data set against Surface_mesh_shortest_path, from vertex 0 (or the
// first non-isolated vertex), tolerance 1e-10 x bounding-box diagonal.
//
// SMSP itself is wrong on oblong.off (3 vertices too long, 2.6e-4 relative)
// and blade.off (15 vertices, 5e-8 relative) from vertex 0: there we only
// require our distances to be <= SMSP's + tol, and print where SMSP is longer.

#include "vtp_test_meshes.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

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

// polygon_mesh.off: boundary loops touch at vertices.  Read as a soup and
// split there, then glued back by vertex_index_map, geodesics pass through
// those vertices.  The reference: SMSP on the split mesh, from the source and
// from every copy, and the shortest way through the pinches (a Dijkstra over
// them: the distance to a pinch is the shortest to any of its copies).
// Eight SMSP runs: a minute, hence here rather than with the unit tests.
TEST(Pinch_vertices, polygon_mesh_off_glued_matches_smsp_through_the_pinches)
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(cgal_mesh_path("polygon_mesh.off"), points, triangles));
  Mesh m;
  const CGAL::Surface_mesh_vtp_geodesics_3::Triangle_soup_conversion conversion =
    CGAL::Surface_mesh_vtp_geodesics_3::triangle_soup_to_surface_mesh(points, triangles, m);
  ASSERT_FALSE(conversion.split_vertices.empty());
  const std::size_t np = conversion.split_vertices.size();
  std::vector<std::vector<vertex_descriptor> > copies(np);   // by pinch
  for(vertex_descriptor v : vertices(m)) {
    const auto it = std::find(conversion.split_vertices.begin(), conversion.split_vertices.end(),
                              conversion.soup_vertex[std::size_t(v)]);
    if(it != conversion.split_vertices.end()) copies[std::size_t(it - conversion.split_vertices.begin())].push_back(v);
  }
  std::vector<std::vector<std::vector<double> > > from_copy(np);   // SMSP from each copy of each pinch
  for(std::size_t p = 0; p < np; ++p)
    for(vertex_descriptor c : copies[p]) from_copy[p].push_back(smsp_distances(m, c));
  auto nearest_copy = [&](const std::vector<double>& d, std::size_t p) {
    double best = inf;
    for(vertex_descriptor c : copies[p]) best = std::min(best, d[std::size_t(c)]);
    return best;
  };
  const double tol = 1e-12 * bbox_diagonal(m);
  std::size_t through_pinches = 0;
  for(vertex_descriptor source : {vertex_descriptor(0), copies[0][0], pseudo_random_vertices(m, 1, vertex_descriptor(0), 3)[0]}) {
    SCOPED_TRACE("source vertex " + std::to_string(std::size_t(source)));
    const std::vector<double> direct = smsp_distances(m, source);
    // Dijkstra over the pinches (few: a quadratic scan).
    std::vector<double> to_pinch(np);
    for(std::size_t p = 0; p < np; ++p) to_pinch[p] = nearest_copy(direct, p);
    std::vector<char> done(np, 0);
    for(std::size_t k = 0; k < np; ++k) {
      std::size_t p = np;
      for(std::size_t q = 0; q < np; ++q) if(!done[q] && (p == np || to_pinch[q] < to_pinch[p])) p = q;
      done[p] = 1;
      for(std::size_t q = 0; q < np; ++q)
        for(const std::vector<double>& d : from_copy[p]) to_pinch[q] = std::min(to_pinch[q], to_pinch[p] + nearest_copy(d, q));
    }
    CGAL::Surface_mesh_vtp_geodesic<Mesh> g(
      m, CGAL::parameters::vertex_index_map(CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(conversion)));
    g.add_source(source);
    g.propagate();
    for(vertex_descriptor v : vertices(m)) {
      const std::size_t i = std::size_t(v);
      double ref = direct[i];
      for(std::size_t p = 0; p < np; ++p)
        for(const std::vector<double>& d : from_copy[p]) ref = std::min(ref, to_pinch[p] + d[i]);
      if(ref < direct[i] - tol) ++through_pinches;
      EXPECT_NEAR(g.distance(v), ref, tol) << "vertex " << i;
    }
  }
  EXPECT_GT(through_pinches, 0u);   // the glue matters
  std::cout << "[ info     ] polygon_mesh.off: " << np << " pinch vertices, " << through_pinches
            << " vertex distances through them" << std::endl;
}

} // namespace
