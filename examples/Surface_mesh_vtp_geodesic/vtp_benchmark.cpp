// Benchmark: this package against CGAL's exact Surface_mesh_shortest_path and
// CGAL's approximate Heat_method_3 (direct mode), same mesh, same source,
// one process, one thread.  Each time includes the method's own
// preprocessing; the best of --repeat runs is reported.
//
//   vtp_benchmark MESH [--source V] [--repeat N] [--no-smsp] [--sources K] [--batch K] [--variants] [--approximation]
//                      [--point-to-point] [--loop L]
//
// --loop L first subdivides the mesh L times with CGAL's Loop subdivision
// (4^L times the faces), for measurements over a range of sizes
// (scripts/benchmark-scaling.py).
//
// Besides the default propagation (which keeps the windows for surface
// queries) it times one that keeps only vertex distances, and one stopped
// at a single target vertex at the median distance (`stop_vertices`).
// A second table compares K sources (default 10: V and K-1 vertices spread
// over the index range; 0 or 1 skips it) with Surface_mesh_shortest_path.
// A third table times distance_matrix() on K single-source fields (--batch,
// default 16: V and K-1 vertices spread over the index range; 0 skips it) on
// one thread and on every core, with the speed-up, and checks that every row
// of both equals the single run of its source bit for bit.
// --variants prints instead one row per rule set (pruning_rules.h), vertex
// distances only, in the layout of Tables 1 and 3 of Qin et al. 2016.
// --approximation prints instead the approximation algorithm at epsilon_rel
// 1e-2, 1e-3 and 1e-4 against the exact mode and Heat_method_3: windows
// propagated, time and memory, and the errors relative to the exact distances.
// --point-to-point prints instead, for targets at 30 %, 60 % and 90 % of the
// largest distance from V, shortest_distance_between() (epsilon_rel 1e-2,
// 1e-3, 1e-4) against propagate() stopped at the target, both without and
// with the path: time, windows of each search, and the distance against the
// full field.  One object, built once: the times leave its constructor out.

#include "read_triangle_mesh.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

typedef Smvg_example::Mesh Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

namespace {

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Run
{
  double time_s = 1e300;
  std::vector<double> distance;
  CGAL::Surface_mesh_vtp_geodesics_3::Statistics stats;
  std::size_t memory_bytes = 0;
};

double max_difference(const std::vector<double>& a, const std::vector<double>& b, std::size_t& mismatched);

// How the VTP runs of the benchmark propagate.
enum class Vtp_mode { full, vertex_distances_only, stop_at_target };

Run run_vtp(const Mesh& mesh, const std::vector<vertex_descriptor>& sources, int repeat,
            Vtp_mode mode = Vtp_mode::full, vertex_descriptor target = vertex_descriptor(), double epsilon = 0)
{
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  Run r;
  for(int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(mesh);
    geodesic.add_sources(sources);
    const vertex_descriptor targets[] = { target };
    if(mode == Vtp_mode::full) geodesic.propagate(vtp::approximation(epsilon));
    else if(mode == Vtp_mode::vertex_distances_only) geodesic.propagate(vtp::record_windows(false).approximation(epsilon));
    else geodesic.propagate(vtp::stop_vertices(targets).record_windows(false));
    r.time_s = (std::min)(r.time_s, seconds(start));
    r.stats = geodesic.statistics();
    r.memory_bytes = geodesic.memory_bytes();
    r.distance.clear();
    for(vertex_descriptor v : vertices(mesh)) r.distance.push_back(geodesic.distance(v));
  }
  return r;
}

// One variant: best time of `repeat` vertex-only runs, and its counters;
// returns the time.  Times are relative to `base_time` (0: this is the base).
template <class Traits>
double print_traits(const char* name, const Mesh& mesh, vertex_descriptor s, int repeat,
                    const std::vector<double>* reference, double diagonal, double base_time)
{
  double best = 1e300;
  CGAL::Surface_mesh_vtp_geodesics_3::Statistics stats;
  std::size_t memory = 0;
  std::vector<double> distance;
  for(int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits> geodesic(mesh);
    geodesic.add_source(s);
    geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
    best = (std::min)(best, seconds(start));
    stats = geodesic.statistics();
    memory = geodesic.memory_bytes();
    distance.clear();
    for(vertex_descriptor v : vertices(mesh)) distance.push_back(geodesic.distance(v));
  }
  std::size_t mismatched = 0;
  const double err = reference ? max_difference(distance, *reference, mismatched) / diagonal : 0;
  std::printf("%-16s %10.4f %10.2f %14zu %12zu %10.1f %10zu %10zu %10zu %10zu %10zu %10zu %16.3g%s\n", name, best,
              base_time > 0 ? best / base_time : 1.0, stats.windows_propagated, stats.peak_live_windows,
              memory / 1048576.0, stats.pruned_rule_1, stats.pruned_rule_2, stats.pruned_rule_3,
              stats.pruned_one_angle_one_split, stats.pruned_edge_trimming, stats.pruned_vertex_check, err,
              mismatched ? " (reachability differs!)" : "");
  return best;
}

template <class Rules, class Merge = CGAL::Surface_mesh_vtp_geodesics_3::Order_free_merge,
          class Management = CGAL::Surface_mesh_vtp_geodesics_3::Vertex_sorted_management>
double print_variant(const char* name, const Mesh& mesh, vertex_descriptor s, int repeat,
                     const std::vector<double>* reference, double diagonal, double base_time)
{
  typedef CGAL::Surface_mesh_vtp_geodesic_traits<Smvg_example::Kernel, Rules, Merge, Management> Traits;
  return print_traits<Traits>(name, mesh, s, repeat, reference, diagonal, base_time);
}

// The vertex whose distance is the median of the finite ones.
vertex_descriptor median_vertex(const std::vector<double>& distance)
{
  std::vector<std::pair<double, std::size_t> > finite;
  for(std::size_t i = 0; i < distance.size(); ++i)
    if(std::isfinite(distance[i])) finite.push_back(std::make_pair(distance[i], i));
  std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
  return vertex_descriptor(static_cast<Mesh::size_type>(finite[finite.size() / 2].second));
}

void print_vtp_row(const char* name, const Run& r, double base, const Run* reference, double diagonal)
{
  std::size_t mismatched = 0;
  const double err = reference ? max_difference(r.distance, reference->distance, mismatched) / diagonal : 0;
  std::printf("%-34s %10.4f %12.2f %12zu %14zu %10zu %10.1f %16.3g%s\n", name, r.time_s, base / r.time_s,
              r.stats.peak_live_windows, r.stats.windows_propagated, r.stats.vertices_popped,
              r.memory_bytes / 1048576.0, err, mismatched ? " (reachability differs!)" : "");
}

Run run_smsp(const Mesh& mesh, const std::vector<vertex_descriptor>& sources, int repeat)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<Smvg_example::Kernel, Mesh> Traits;
  Run r;
  for(int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh_shortest_path<Traits> shortest_paths(mesh);
    shortest_paths.add_source_points(sources.begin(), sources.end());
    shortest_paths.build_sequence_tree();
    r.time_s = (std::min)(r.time_s, seconds(start));
    r.distance.clear();
    for(vertex_descriptor v : vertices(mesh)) {
      const double d = shortest_paths.shortest_distance_to_source_points(v).first;
      r.distance.push_back(d < 0 ? std::numeric_limits<double>::infinity() : d);
    }
  }
  return r;
}

// The heat method writes into a property map of the mesh: not const.
Run run_heat(Mesh& mesh, vertex_descriptor source, int repeat)
{
  Run r;
  for(int i = 0; i < repeat; ++i) {
    Mesh::Property_map<vertex_descriptor, double> dist =
      mesh.add_property_map<vertex_descriptor, double>("v:heat_distance", 0).first;
    const auto start = std::chrono::steady_clock::now();
    CGAL::Heat_method_3::estimate_geodesic_distances(mesh, dist, source);
    r.time_s = (std::min)(r.time_s, seconds(start));
    r.distance.clear();
    for(vertex_descriptor v : vertices(mesh)) r.distance.push_back(dist[v]);
    mesh.remove_property_map(dist);
  }
  return r;
}

// Largest |a - b| over vertices where both are finite; also counts the
// vertices where exactly one of them is infinite.
// distance_matrix() on `threads` threads (0: every core), best of `repeat`.
struct Batch_run
{
  double time_s = 1e300;
  CGAL::Surface_mesh_vtp_geodesic<Mesh>::Distance_matrix matrix;
};

Batch_run run_batch(const CGAL::Surface_mesh_vtp_geodesic<Mesh>& geodesic, const std::vector<vertex_descriptor>& sources,
                    std::size_t threads, int repeat)
{
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  Batch_run r;
  for(int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    r.matrix = geodesic.distance_matrix(sources, vtp::number_of_threads(threads));
    r.time_s = (std::min)(r.time_s, seconds(start));
  }
  return r;
}

// The rows of `m` that differ in a bit from the single run of their source.
std::size_t rows_differing(const CGAL::Surface_mesh_vtp_geodesic<Mesh>::Distance_matrix& m, const Mesh& mesh,
                           const std::vector<vertex_descriptor>& sources)
{
  std::size_t differing = 0;
  for(std::size_t k = 0; k < sources.size(); ++k) {
    const Run alone = run_vtp(mesh, std::vector<vertex_descriptor>(1, sources[k]), 1, Vtp_mode::vertex_distances_only);
    if(std::memcmp(alone.distance.data(), m.distances.data() + k * m.columns, m.columns * sizeof(double)) != 0) ++differing;
  }
  return differing;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b, std::size_t& mismatched)
{
  double m = 0;
  mismatched = 0;
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(std::isinf(a[i]) || std::isinf(b[i])) { if(std::isinf(a[i]) != std::isinf(b[i])) ++mismatched; continue; }
    m = (std::max)(m, std::abs(a[i] - b[i]));
  }
  return m;
}

// One row of the approximation table: against the exact run, the windows
// propagated and the time, and the errors relative to the exact distances.
void print_approximation_row(const char* name, const Run& r, const Run& exact, double diagonal, bool windows)
{
  double max_relative = 0, sum_relative = 0, max_absolute = 0;
  std::size_t counted = 0, above = 0;
  for(std::size_t i = 0; i < r.distance.size(); ++i) {
    const double D = exact.distance[i], d = r.distance[i];
    if(!std::isfinite(D) || !std::isfinite(d) || D == 0) continue;
    const double e = std::abs(D - d);
    max_relative = (std::max)(max_relative, e / D);
    sum_relative += e / D;
    max_absolute = (std::max)(max_absolute, e);
    if(d > D * (1 + 1e-12)) ++above;
    ++counted;
  }
  if(windows)
    std::printf("%-24s %10.4f %10.2f %14zu %10.2f %12zu %10.1f %12.3g %12.3g %12.3g %8zu\n", name, r.time_s,
                exact.time_s / r.time_s, r.stats.windows_propagated,
                double(exact.stats.windows_propagated) / double(r.stats.windows_propagated), r.stats.peak_live_windows,
                r.memory_bytes / 1048576.0, max_relative, counted ? sum_relative / counted : 0., max_absolute / diagonal, above);
  else
    std::printf("%-24s %10.4f %10.2f %14s %10s %12s %10s %12.3g %12.3g %12.3g %8zu\n", name, r.time_s,
                exact.time_s / r.time_s, "-", "-", "-", "-", max_relative, counted ? sum_relative / counted : 0.,
                max_absolute / diagonal, above);
}

// The point-to-point table (see the header).
void print_point_to_point(const Mesh& mesh, vertex_descriptor s, int repeat)
{
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
  Geodesic g(mesh);
  g.add_source(s);
  g.propagate(vtp::record_windows(false));
  std::vector<double> full;
  for(vertex_descriptor v : vertices(mesh)) full.push_back(g.distance(v));
  double largest = 0;
  for(double d : full) if(std::isfinite(d)) largest = (std::max)(largest, d);
  std::printf("%-11s %-34s %10s %10s %10s %10s %14s %14s %12s %10s\n", "target", "method", "time_s", "targeted/t",
              "approx_s", "exact_s", "approx_windows", "exact_windows", "exact/target", "rel_error");
  for(double share : { 0.3, 0.6, 0.9 }) {
    std::size_t t = 0;
    for(std::size_t i = 0; i < full.size(); ++i)
      if(std::isfinite(full[i]) && std::abs(full[i] - share * largest) < std::abs(full[t] - share * largest)) t = i;
    const vertex_descriptor target(static_cast<Mesh::size_type>(t));
    const vertex_descriptor one[] = { target };
    char label[32];
    std::snprintf(label, sizeof label, "%.0f%% v%zu", 100 * share, t);
    for(bool with_path : { false, true }) {
      double targeted_s = 1e300;
      std::size_t targeted_windows = 0;
      for(int i = 0; i < repeat; ++i) {
        const auto start = std::chrono::steady_clock::now();
        g.propagate(vtp::stop_vertices(one).record_windows(with_path));
        std::vector<Mesh::Point> path;
        if(with_path) g.shortest_path_points_to_source_points(target, std::back_inserter(path));
        targeted_s = (std::min)(targeted_s, seconds(start));
        targeted_windows = g.statistics().windows_propagated;
      }
      std::printf("%-11s %-34s %10.4f %10.2f %10s %10s %14s %14zu %12.4f %10s\n", label,
                  with_path ? "stop_vertices + path" : "stop_vertices", targeted_s, 1.0, "-", "-", "-",
                  targeted_windows, 1.0, "-");
      for(double epsilon : { 1e-2, 1e-3, 1e-4 }) {
        double best = 1e300;
        Geodesic::Point_to_point_result r;
        for(int i = 0; i < repeat; ++i) {
          const auto start = std::chrono::steady_clock::now();
          std::vector<Mesh::Point> path;
          const Geodesic::Point_to_point_result run =
            with_path ? g.shortest_path_between(s, target, std::back_inserter(path), vtp::approximation(epsilon))
                      : g.shortest_distance_between(s, target, vtp::approximation(epsilon));
          const double time = seconds(start);
          if(time < best) { best = time; r = run; }   // the searches' own times from the best run
        }
        char name[64];
        std::snprintf(name, sizeof name, "%s(%g)", with_path ? "shortest_path_between" : "shortest_distance_between", epsilon);
        std::printf("%-11s %-34s %10.4f %10.2f %10.4f %10.4f %14zu %14zu %12.4f %10.3g\n", label, name, best,
                    targeted_s / best, r.approximate_search.propagation_time_s, r.exact_search.propagation_time_s,
                    r.approximate_search.windows_propagated, r.exact_search.windows_propagated,
                    double(r.exact_search.windows_propagated) / double(targeted_windows),
                    std::abs(r.distance - full[t]) / full[t]);
      }
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::string path;
  long long source = 0;
  int repeat = 1;
  bool smsp = true;
  int source_count = 10;
  bool variants = false;
  bool approximation = false;
  bool point_to_point = false;
  int batch_count = 16;
  int loop_levels = 0;
  const char* usage = "usage: vtp_benchmark MESH [--source V] [--repeat N] [--no-smsp] [--sources K] [--batch K] "
                      "[--variants] [--approximation] [--point-to-point] [--loop L]\n";
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--source" && i + 1 < argc) source = std::atoll(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = (std::max)(1, std::atoi(argv[++i]));
    else if(a == "--no-smsp") smsp = false;
    else if(a == "--variants") variants = true;
    else if(a == "--approximation") approximation = true;
    else if(a == "--point-to-point") point_to_point = true;
    else if(a == "--sources" && i + 1 < argc) source_count = (std::max)(0, std::atoi(argv[++i]));
    else if(a == "--batch" && i + 1 < argc) batch_count = (std::max)(0, std::atoi(argv[++i]));
    else if(a == "--loop" && i + 1 < argc) loop_levels = (std::max)(0, std::atoi(argv[++i]));
    else if(!a.empty() && a[0] != '-' && path.empty()) path = a;
    else { std::cerr << usage; return 1; }
  }
  if(path.empty()) { std::cerr << usage; return 1; }

  Mesh mesh;
  std::string error;
  if(!Smvg_example::read_triangle_mesh(path, mesh, error)) { std::cerr << "vtp_benchmark: " << error << "\n"; return 1; }
  if(loop_levels > 0) {
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(loop_levels));
    path += " (Loop-subdivided " + std::to_string(loop_levels) + (loop_levels == 1 ? " time)" : " times)");
  }
  if(source < 0 || source >= static_cast<long long>(num_vertices(mesh))) { std::cerr << "vtp_benchmark: source out of range\n"; return 1; }
  const vertex_descriptor s(static_cast<Mesh::size_type>(source));
  if(smsp) {
    // SMSP reads freed memory on zero-area faces (valgrind; a hostile-input sweep).
    for(Mesh::Face_index f : faces(mesh))
      if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, mesh)) {
        std::printf("(Surface_mesh_shortest_path left out: the mesh has zero-area faces, which it does not take)\n");
        smsp = false;
        break;
      }
  }
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                    CGAL::square(bb.zmax() - bb.zmin()));

  const std::vector<vertex_descriptor> single(1, s);
  if(point_to_point) {
    std::printf("mesh %s: %zu vertices, %zu faces, source %lld, best of %d\n", path.c_str(),
                static_cast<std::size_t>(num_vertices(mesh)), static_cast<std::size_t>(num_faces(mesh)), source, repeat);
    print_point_to_point(mesh, s, repeat);
    return 0;
  }
  if(approximation) {
    const Run exact = run_vtp(mesh, single, repeat);
    std::printf("mesh %s: %zu vertices, %zu faces, source %lld, best of %d, windows recorded (the default)\n", path.c_str(),
                static_cast<std::size_t>(num_vertices(mesh)), static_cast<std::size_t>(num_faces(mesh)), source, repeat);
    std::printf("%-24s %10s %10s %14s %10s %12s %10s %12s %12s %12s %8s\n", "method", "time_s", "exact/time",
                "propagations", "exact/prop", "peak_windows", "memory_MB", "max_rel_err", "mean_rel_err",
                "max_err/diag", "above");
    print_approximation_row("exact", exact, exact, diagonal, true);
    for(double epsilon : { 1e-2, 1e-3, 1e-4 }) {
      char name[64];
      std::snprintf(name, sizeof name, "approximation(%g)", epsilon);
      print_approximation_row(name, run_vtp(mesh, single, repeat, Vtp_mode::full, vertex_descriptor(), epsilon), exact,
                              diagonal, true);
    }
    print_approximation_row("Heat_method_3 (direct)", run_heat(mesh, s, repeat), exact, diagonal, false);
    return 0;
  }
  if(variants) {
    Run reference;
    if(smsp) reference = run_smsp(mesh, single, repeat);
    const Run lean = run_vtp(mesh, single, repeat, Vtp_mode::vertex_distances_only);   // also warms up
    namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3;
    std::printf("mesh %s: %zu vertices, %zu faces, source %lld, best of %d, vertex distances only\n", path.c_str(),
                static_cast<std::size_t>(num_vertices(mesh)), static_cast<std::size_t>(num_faces(mesh)), source, repeat);
    std::printf("%-16s %10s %10s %14s %12s %10s %10s %10s %10s %10s %10s %10s %16s\n", "rule set", "time_s", "time/vtp",
                "propagations", "peak_windows", "memory_MB", "rule_1", "rule_2", "rule_3", "1_angle", "trimming",
                "vertex",
                smsp ? "max|d-smsp|/diag" : "max|d-vtp|/diag");
    const std::vector<double>& ref = smsp ? reference.distance : lean.distance;
    const double base = print_variant<vtp::Vtp_pruning>("vtp", mesh, s, repeat, &ref, diagonal, 0);
    print_variant<vtp::Chen_han_pruning>("vtp-ch", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Mmp_trimming>("vtp-mmp", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Vtp_trimming>("vtp-trimming", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Exhaustive_pruning>("exhaustive", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Vtp_pruning, vtp::Order_preserving_merge>("opvtp", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Vtp_pruning, vtp::Order_free_merge, vtp::Face_sorted_management>("ftp", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Vtp_pruning, vtp::Order_preserving_merge, vtp::Face_sorted_management>("opftp", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Without_rule_1_pruning>("no-rule-1", mesh, s, repeat, &ref, diagonal, base);
    print_variant<vtp::Without_rules_2_3_pruning>("no-rules-2-3", mesh, s, repeat, &ref, diagonal, base);
    print_traits<CGAL::Surface_mesh_vtp_geodesic_filtered_traits<Smvg_example::Kernel> >("vtp-filtered", mesh, s, repeat,
                                                                                          &ref, diagonal, base);
    if(smsp) std::printf("%-16s %10.4f %10.2f\n", "(SMSP)", reference.time_s, reference.time_s / base);
    return 0;
  }
  const Run vtp = run_vtp(mesh, single, repeat);
  const Run lean = run_vtp(mesh, single, repeat, Vtp_mode::vertex_distances_only);
  const vertex_descriptor target = median_vertex(vtp.distance);
  Run targeted = run_vtp(mesh, single, repeat, Vtp_mode::stop_at_target, target);
  const Run heat = run_heat(mesh, s, repeat);
  Run reference;
  if(smsp) reference = run_smsp(mesh, single, repeat);

  std::printf("mesh %s: %zu vertices, %zu faces, source %lld, best of %d, bbox diagonal %.6g\n",
              path.c_str(), static_cast<std::size_t>(num_vertices(mesh)), static_cast<std::size_t>(num_faces(mesh)),
              source, repeat, diagonal);
  std::printf("%-34s %10s %12s %12s %14s %10s %10s %16s\n", "method", "time_s", "smsp/method", "peak_windows",
              "propagations", "popped", "memory_MB", "max|d-smsp|/diag");
  const double base = smsp ? reference.time_s : vtp.time_s;
  const Run* ref = smsp ? &reference : nullptr;
  print_vtp_row("Surface_mesh_vtp_geodesic", vtp, base, ref, diagonal);
  print_vtp_row("  record_windows(false)", lean, base, ref, diagonal);
  // Only the target's distance is asked for: compare that one.
  const double target_distance = targeted.distance[std::size_t(target)];
  targeted.distance.assign(targeted.distance.size(), std::numeric_limits<double>::infinity());
  targeted.distance[std::size_t(target)] = target_distance;
  Run reference_at_target;
  if(smsp) {
    reference_at_target.distance.assign(reference.distance.size(), std::numeric_limits<double>::infinity());
    reference_at_target.distance[std::size_t(target)] = reference.distance[std::size_t(target)];
  }
  char targeted_name[64];
  std::snprintf(targeted_name, sizeof targeted_name, "  stop_vertices(median v%zu)", std::size_t(target));
  print_vtp_row(targeted_name, targeted, base, smsp ? &reference_at_target : nullptr, diagonal);
  std::size_t mismatched = 0;
  if(smsp)
    std::printf("%-34s %10.4f %12.2f %12s %14s %10s %10s %16s\n", "Surface_mesh_shortest_path", reference.time_s, 1.0, "-", "-", "-", "-", "0");
  const double heat_err = max_difference(heat.distance, smsp ? reference.distance : vtp.distance, mismatched) / diagonal;
  std::printf("%-34s %10.4f %12.2f %12s %14s %10s %10s %16.3g%s\n", "Heat_method_3 (direct)", heat.time_s, base / heat.time_s,
              "-", "-", "-", "-", heat_err, smsp ? "" : " (vs VTP)");
  // Against the full run with the same settings (no recorded windows).
  // (0 of 0 windows, on a mesh of a face or two: 100 %)
  auto percent = [](double part, double whole) { return whole > 0 ? 100.0 * part / whole : 100.0; };
  std::printf("(stop_vertices against record_windows(false): %.1f %% of the vertices popped, %.1f %% of the windows "
              "propagated, %.1f %% of the time)\n",
              percent(double(targeted.stats.vertices_popped), double(lean.stats.vertices_popped)),
              percent(double(targeted.stats.windows_propagated), double(lean.stats.windows_propagated)),
              percent(targeted.time_s, lean.time_s));

  if(source_count > 1 && smsp) {
    std::vector<vertex_descriptor> sources(1, s);
    for(int k = 1; k < source_count; ++k)
      sources.push_back(vertex_descriptor(static_cast<Mesh::size_type>((std::size_t(s) + k * num_vertices(mesh) / source_count) % num_vertices(mesh))));
    const Run vtp_multi = run_vtp(mesh, sources, repeat);
    const Run smsp_multi = run_smsp(mesh, sources, repeat);
    std::printf("\n%d sources:\n", source_count);
    print_vtp_row("Surface_mesh_vtp_geodesic", vtp_multi, smsp_multi.time_s, &smsp_multi, diagonal);
    std::printf("%-34s %10.4f %12.2f %12s %14s %10s %10s %16s\n", "Surface_mesh_shortest_path", smsp_multi.time_s, 1.0, "-", "-", "-", "-", "0");
  }

  if(batch_count > 0) {
    std::vector<vertex_descriptor> sources(1, s);
    for(int k = 1; k < batch_count; ++k)
      sources.push_back(vertex_descriptor(static_cast<Mesh::size_type>((std::size_t(s) + k * num_vertices(mesh) / batch_count) % num_vertices(mesh))));
    const CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(mesh);
    const Batch_run serial = run_batch(geodesic, sources, 1, repeat);
    const Batch_run parallel = run_batch(geodesic, sources, 0, repeat);
    std::printf("\ndistance_matrix(), %d single-source fields (vertex distances), %zu hardware threads:\n", batch_count,
                CGAL::Surface_mesh_vtp_geodesics_3::internal::batch_threads(0));
    std::printf("%-34s %10s %12s %14s %12s %10s %14s\n", "threads", "time_s", "speed-up", "propagations",
                "s/field", "matrix_MB", "rows_differing");
    for(const Batch_run* b : { &serial, &parallel })
      std::printf("%-34zu %10.4f %12.2f %14zu %12.4f %10.1f %14zu\n", b->matrix.threads, b->time_s, serial.time_s / b->time_s,
                  b->matrix.statistics.windows_propagated, b->time_s / batch_count,
                  b->matrix.distances.capacity() * sizeof(double) / 1048576.0, rows_differing(b->matrix, mesh, sources));
    std::printf("(one field alone, record_windows(false): %.4f s)\n", lean.time_s);
  }
  return 0;
}
