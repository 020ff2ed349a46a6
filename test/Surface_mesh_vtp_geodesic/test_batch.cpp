// Many fields at once: Surface_mesh_vtp_geodesic::distance_matrix() on one
// and two threads gives, row for row, bit for bit, what propagate() gives
// for the same sources, and leaves the object's own state alone.

#include "vtp_test_meshes.h"

#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_filtered_traits.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using namespace vtp_test;
namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef Geodesic::Face_location Face_location;
typedef Geodesic::Source_point Source_point;

// Equal as bits: the same double, +infinity included.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Fields of one, several and mixed sources: vertices, a point inside a face
// and a point on an edge.
std::vector<std::vector<Source_point> > test_fields(const Mesh& m)
{
  const std::vector<vertex_descriptor> v = pseudo_random_vertices(m, 7, Mesh::null_vertex(), 11);
  auto vertex = [](vertex_descriptor x) { return Source_point{x, Face_location()}; };
  auto location = [](const Face_location& l) { return Source_point{Mesh::null_vertex(), l}; };
  const Mesh::Face_index f = face(halfedge(v[0], m), m), g = face(halfedge(v[1], m), m);
  std::vector<std::vector<Source_point> > fields;
  for(std::size_t i = 0; i < 4; ++i) fields.push_back({ vertex(v[i]) });
  fields.push_back({ vertex(v[4]), vertex(v[5]), vertex(v[6]) });
  fields.push_back({ location(Face_location(f, {{0.2, 0.3, 0.5}})), vertex(v[2]) });
  fields.push_back({ location(Face_location(g, {{0.25, 0.75, 0.}})) });
  return fields;
}

// The single-source run of one field, as a fresh object computes it.
struct Single_run
{
  std::vector<double> distance;
  std::vector<std::size_t> nearest;
};

template <class NamedParameters>
Single_run single_run(const Mesh& m, const std::vector<Source_point>& field, const NamedParameters& np)
{
  Geodesic g(m);
  for(const Source_point& s : field) {
    if(s.is_vertex()) g.add_source(s.vertex);
    else g.add_source(s.location);
  }
  g.propagate(np);
  Single_run r;
  for(vertex_descriptor x : vertices(m)) {
    r.distance.push_back(g.distance(x));
    r.nearest.push_back(g.nearest_source(x));
  }
  return r;
}

::testing::AssertionResult row_equals(const Geodesic::Distance_matrix& matrix, std::size_t row, const Single_run& run,
                                      bool labels = true)
{
  if(matrix.columns != run.distance.size()) return ::testing::AssertionFailure() << "columns " << matrix.columns;
  for(std::size_t j = 0; j < matrix.columns; ++j) {
    if(!same_bits(matrix.distance(row, j), run.distance[j]))
      return ::testing::AssertionFailure() << "row " << row << " vertex " << j << ": " << matrix.distance(row, j)
                                           << " in the batch, " << run.distance[j] << " alone";
    if(labels && matrix.nearest_source(row, j) != run.nearest[j])
      return ::testing::AssertionFailure() << "row " << row << " vertex " << j << ": nearest source "
                                           << matrix.nearest_source(row, j) << " in the batch, " << run.nearest[j] << " alone";
  }
  return ::testing::AssertionSuccess();
}

class Batch : public ::testing::TestWithParam<const char*> {};

TEST_P(Batch, rows_equal_single_runs_bit_for_bit_on_one_and_two_threads)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(GetParam());
  ASSERT_TRUE(m);
  const auto fields = test_fields(*m);
  std::vector<Single_run> alone, alone_with_windows;
  for(const auto& f : fields) {
    alone.push_back(single_run(*m, f, vtp::record_windows(false)));
    alone_with_windows.push_back(single_run(*m, f, vtp::record_windows(true)));
  }
  Geodesic g(*m);
  for(std::size_t threads : { 1, 2 }) {
    const Geodesic::Distance_matrix matrix = g.distance_matrix(fields, vtp::number_of_threads(threads).nearest_sources(true));
    ASSERT_EQ(matrix.rows, fields.size());
    ASSERT_EQ(matrix.distances.size(), matrix.rows * matrix.columns);
    EXPECT_GE(matrix.threads, std::size_t(1));
    EXPECT_LE(matrix.threads, threads);
    for(std::size_t k = 0; k < fields.size(); ++k) {
      EXPECT_TRUE(row_equals(matrix, k, alone[k])) << GetParam() << " threads " << threads;
      EXPECT_TRUE(row_equals(matrix, k, alone_with_windows[k])) << GetParam() << " threads " << threads;
    }
  }
  // And the first row against the oracle.
  const std::vector<double> exact = smsp_distances(*m, fields[0][0].vertex);
  const Geodesic::Distance_matrix one = g.distance_matrix(std::vector<vertex_descriptor>{ fields[0][0].vertex });
  EXPECT_TRUE(distances_match(one.distances, exact, 1e-12 * bbox_diagonal(*m))) << GetParam();
  EXPECT_TRUE(one.nearest_sources.empty());
}

// elephant: closed; mushroom: with a border; blobby_3cc: three components
// (rows unreachable beyond the sources' component).
INSTANTIATE_TEST_SUITE_P(Meshes, Batch, ::testing::Values("elephant.off", "mushroom.off", "blobby_3cc.off"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return sanitize_test_name(info.param); });

TEST(Batch_options, maximum_distance_and_target_columns_as_propagate)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<vertex_descriptor> sources = pseudo_random_vertices(*m, 5, Mesh::null_vertex(), 3);
  const std::vector<vertex_descriptor> targets = pseudo_random_vertices(*m, 4, Mesh::null_vertex(), 5);
  Geodesic g(*m);
  const double radius = 0.3 * bbox_diagonal(*m);
  const Geodesic::Distance_matrix bounded = g.distance_matrix(sources, vtp::maximum_distance(radius).number_of_threads(2));
  const Geodesic::Distance_matrix columns = g.distance_matrix(sources, vtp::stop_vertices(targets).number_of_threads(2).nearest_sources(true));
  ASSERT_EQ(columns.columns, targets.size());
  std::size_t beyond = 0;
  for(std::size_t k = 0; k < sources.size(); ++k) {
    const std::vector<Source_point> field{ Source_point{sources[k], Face_location()} };
    EXPECT_TRUE(row_equals(bounded, k, single_run(*m, field, vtp::maximum_distance(radius)), false));
    Geodesic alone(*m);
    alone.add_source(sources[k]);
    alone.propagate(vtp::stop_vertices(targets));
    for(std::size_t j = 0; j < targets.size(); ++j) {
      EXPECT_TRUE(same_bits(columns.distance(k, j), alone.distance(targets[j])));
      EXPECT_EQ(columns.nearest_source(k, j), alone.nearest_source(targets[j]));
    }
    for(std::size_t j = 0; j < bounded.columns; ++j) beyond += bounded.distance(k, j) == inf;
  }
  EXPECT_GT(beyond, std::size_t(0));   // the bound stopped something
}

// A source given twice counts once and keeps its first position; a field
// without sources is unreachable everywhere.
TEST(Batch_options, duplicate_sources_and_empty_fields)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<vertex_descriptor> v = pseudo_random_vertices(*m, 2, Mesh::null_vertex(), 7);
  const std::vector<std::vector<vertex_descriptor> > fields{ { v[0], v[0], v[1] }, {} };
  Geodesic g(*m);
  const Geodesic::Distance_matrix matrix = g.distance_matrix(fields, vtp::nearest_sources(true));
  std::size_t labelled[3] = { 0, 0, 0 };
  for(std::size_t j = 0; j < matrix.columns; ++j) {
    ASSERT_LT(matrix.nearest_source(0, j), std::size_t(3));
    ++labelled[matrix.nearest_source(0, j)];
    EXPECT_EQ(matrix.distance(1, j), inf);
    EXPECT_EQ(matrix.nearest_source(1, j), std::size_t(-1));
  }
  EXPECT_GT(labelled[0], std::size_t(0));
  EXPECT_EQ(labelled[1], std::size_t(0));
  EXPECT_GT(labelled[2], std::size_t(0));
  EXPECT_EQ(matrix.statistics.unreachable_vertices, matrix.columns);
}

// The object's own sources and distances stay as they were; a bad source is
// refused before any field runs.
TEST(Batch_options, leaves_the_object_alone_and_refuses_bad_sources_first)
{
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<vertex_descriptor> v = pseudo_random_vertices(*m, 3, Mesh::null_vertex(), 9);
  Geodesic g(*m);
  g.add_source(v[0]);
  g.propagate();
  std::vector<double> before;
  for(vertex_descriptor x : vertices(*m)) before.push_back(g.distance(x));
  std::vector<std::pair<std::size_t, std::size_t> > calls;
  const Geodesic::Distance_matrix matrix = g.distance_matrix(
    std::vector<vertex_descriptor>{ v[1], v[2] },
    vtp::number_of_threads(2).progress([&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); }));
  ASSERT_EQ(calls.size(), std::size_t(2));
  EXPECT_EQ(calls[0], std::make_pair(std::size_t(1), std::size_t(2)));
  EXPECT_EQ(calls[1], std::make_pair(std::size_t(2), std::size_t(2)));
  EXPECT_TRUE(g.is_up_to_date());
  ASSERT_EQ(g.sources().size(), std::size_t(1));
  std::size_t i = 0;
  for(vertex_descriptor x : vertices(*m)) EXPECT_TRUE(same_bits(g.distance(x), before[i++]));
  EXPECT_EQ(matrix.distance(0, std::size_t(v[1])), 0.);

  calls.clear();
  const Mesh::Face_index f = face(halfedge(v[0], *m), *m);
  const std::vector<Face_location> bad{ Face_location(f, {{0.5, 0.5, 0.}}), Face_location(f, {{0.7, 0.7, 0.}}) };
  auto count = [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
  EXPECT_THROW(g.distance_matrix(bad, vtp::progress(count)), std::invalid_argument);
  EXPECT_TRUE(calls.empty());
  EXPECT_THROW(g.distance_matrix(std::vector<vertex_descriptor>{ Mesh::Vertex_index(static_cast<Mesh::size_type>(num_vertices(*m) + 5)) },
                                 vtp::progress(count)),
               std::invalid_argument);
  EXPECT_TRUE(calls.empty());
}

// The filtered traits' counter of uncertain decisions is shared by the
// threads of a batch: it is atomic, and counts what the single runs count.
TEST(Batch_options, filtered_traits_count_uncertain_decisions_across_threads)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_filtered_traits<K> Filtered;
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, Filtered> Filtered_geodesic;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<vertex_descriptor> sources = pseudo_random_vertices(*m, 6, Mesh::null_vertex(), 13);
  std::atomic<std::size_t> alone{0}, batch{0};
  std::vector<std::vector<double> > rows;
  for(vertex_descriptor s : sources) {
    Filtered_geodesic g(*m, Filtered(&alone, 1e-7));   // wide: many uncertain decisions
    g.add_source(s);
    g.propagate();
    rows.emplace_back();
    for(vertex_descriptor x : vertices(*m)) rows.back().push_back(g.distance(x));
  }
  Filtered_geodesic g(*m, Filtered(&batch, 1e-7));
  const Filtered_geodesic::Distance_matrix matrix = g.distance_matrix(sources, vtp::number_of_threads(2));
  EXPECT_GT(alone.load(), std::size_t(0));
  EXPECT_EQ(batch.load(), alone.load());
  for(std::size_t k = 0; k < sources.size(); ++k)
    for(std::size_t j = 0; j < matrix.columns; ++j) ASSERT_TRUE(same_bits(matrix.distance(k, j), rows[k][j]));
}

// Calls from several threads at once on one object, while another thread
// queries it: they share the internal mesh, the traits and the filtered
// traits' counter, and each gives what it gives alone.  (The ThreadSanitizer
// job, scripts/ci/thread-sanitizer.sh, runs this test without TBB, where
// every thread it sees is one of these std::threads.)
TEST(Batch_options, concurrent_calls_and_queries_on_one_object)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_filtered_traits<K> Filtered;
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, Filtered> Filtered_geodesic;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<vertex_descriptor> sources = pseudo_random_vertices(*m, 4, Mesh::null_vertex(), 17);
  std::atomic<std::size_t> alone{0}, shared{0};
  Filtered_geodesic reference(*m, Filtered(&alone, 1e-7));
  const Filtered_geodesic::Distance_matrix expected = reference.distance_matrix(sources, vtp::number_of_threads(1));
  Filtered_geodesic g(*m, Filtered(&shared, 1e-7));
  g.add_source(sources[0]);
  g.propagate();
  shared = 0;
  std::vector<Filtered_geodesic::Distance_matrix> results(2);
  std::vector<std::thread> threads;
  for(std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t]() { results[t] = g.distance_matrix(sources, vtp::number_of_threads(1)); });
  double sum = 0;
  for(int repeat = 0; repeat < 20; ++repeat)
    for(vertex_descriptor x : vertices(*m)) sum += g.distance(x);
  for(std::thread& t : threads) t.join();
  EXPECT_GT(sum, 0.);
  EXPECT_EQ(shared.load(), 2 * alone.load());
  for(const auto& r : results) {
    ASSERT_EQ(r.distances.size(), expected.distances.size());
    for(std::size_t i = 0; i < r.distances.size(); ++i) ASSERT_TRUE(same_bits(r.distances[i], expected.distances[i]));
  }
}

} // namespace
