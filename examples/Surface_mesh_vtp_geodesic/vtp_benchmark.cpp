// Benchmark: this package against CGAL's exact Surface_mesh_shortest_path and
// CGAL's approximate Heat_method_3 (direct mode), same mesh, same source,
// one process, one thread.  Each time includes the method's own
// preprocessing; the best of --repeat runs is reported.
//
//   vtp_benchmark MESH [--source V] [--repeat N] [--no-smsp] [--sources K]
//
// --sources K adds a second table for K sources (V and K-1 vertices spread
// over the index range), this package against Surface_mesh_shortest_path.

#include "read_triangle_mesh.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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
};

Run run_vtp(const Mesh& mesh, const std::vector<vertex_descriptor>& sources, int repeat,
            CGAL::Surface_mesh_vtp_geodesics_3::Statistics& stats)
{
  Run r;
  for(int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(mesh);
    geodesic.add_sources(sources);
    geodesic.propagate();
    r.time_s = (std::min)(r.time_s, seconds(start));
    stats = geodesic.statistics();
    r.distance.clear();
    for(vertex_descriptor v : vertices(mesh)) r.distance.push_back(geodesic.distance(v));
  }
  return r;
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

} // namespace

int main(int argc, char** argv)
{
  std::string path;
  long long source = 0;
  int repeat = 1;
  bool smsp = true;
  int source_count = 0;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--source" && i + 1 < argc) source = std::atoll(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = (std::max)(1, std::atoi(argv[++i]));
    else if(a == "--no-smsp") smsp = false;
    else if(a == "--sources" && i + 1 < argc) source_count = (std::max)(1, std::atoi(argv[++i]));
    else if(!a.empty() && a[0] != '-' && path.empty()) path = a;
    else { std::cerr << "usage: vtp_benchmark MESH [--source V] [--repeat N] [--no-smsp] [--sources K]\n"; return 1; }
  }
  if(path.empty()) { std::cerr << "usage: vtp_benchmark MESH [--source V] [--repeat N] [--no-smsp]\n"; return 1; }

  Mesh mesh;
  std::string error;
  if(!Smvg_example::read_triangle_mesh(path, mesh, error)) { std::cerr << "vtp_benchmark: " << error << "\n"; return 1; }
  if(source < 0 || source >= static_cast<long long>(num_vertices(mesh))) { std::cerr << "vtp_benchmark: source out of range\n"; return 1; }
  const vertex_descriptor s(static_cast<Mesh::size_type>(source));
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                    CGAL::square(bb.zmax() - bb.zmin()));

  CGAL::Surface_mesh_vtp_geodesics_3::Statistics stats;
  const Run vtp = run_vtp(mesh, std::vector<vertex_descriptor>(1, s), repeat, stats);
  const Run heat = run_heat(mesh, s, repeat);
  Run reference;
  if(smsp) reference = run_smsp(mesh, std::vector<vertex_descriptor>(1, s), repeat);

  std::printf("mesh %s: %zu vertices, %zu faces, source %lld, best of %d, bbox diagonal %.6g\n",
              path.c_str(), static_cast<std::size_t>(num_vertices(mesh)), static_cast<std::size_t>(num_faces(mesh)),
              source, repeat, diagonal);
  std::printf("%-28s %10s %12s %12s %14s %16s\n", "method", "time_s", "smsp/method", "peak_windows",
              "propagations", "max|d-smsp|/diag");
  const double base = smsp ? reference.time_s : vtp.time_s;
  std::size_t mismatched = 0;
  const double vtp_err = smsp ? max_difference(vtp.distance, reference.distance, mismatched) / diagonal : 0;
  std::printf("%-28s %10.4f %12.2f %12zu %14zu %16.3g%s\n", "Surface_mesh_vtp_geodesic", vtp.time_s,
              base / vtp.time_s, stats.peak_live_windows, stats.windows_propagated, vtp_err,
              mismatched ? " (reachability differs!)" : "");
  if(smsp)
    std::printf("%-28s %10.4f %12.2f %12s %14s %16s\n", "Surface_mesh_shortest_path", reference.time_s, 1.0, "-", "-", "0");
  const double heat_err = max_difference(heat.distance, smsp ? reference.distance : vtp.distance, mismatched) / diagonal;
  std::printf("%-28s %10.4f %12.2f %12s %14s %16.3g%s\n", "Heat_method_3 (direct)", heat.time_s, base / heat.time_s,
              "-", "-", heat_err, smsp ? "" : " (vs VTP)");

  if(source_count > 1) {
    std::vector<vertex_descriptor> sources(1, s);
    for(int k = 1; k < source_count; ++k)
      sources.push_back(vertex_descriptor(static_cast<Mesh::size_type>((std::size_t(s) + k * num_vertices(mesh) / source_count) % num_vertices(mesh))));
    CGAL::Surface_mesh_vtp_geodesics_3::Statistics multi_stats;
    const Run vtp_multi = run_vtp(mesh, sources, repeat, multi_stats);
    const Run smsp_multi = run_smsp(mesh, sources, repeat);
    std::size_t mismatched_multi = 0;
    const double err = max_difference(vtp_multi.distance, smsp_multi.distance, mismatched_multi) / diagonal;
    std::printf("\n%d sources:\n", source_count);
    std::printf("%-28s %10.4f %12.2f %12zu %14zu %16.3g%s\n", "Surface_mesh_vtp_geodesic", vtp_multi.time_s,
                smsp_multi.time_s / vtp_multi.time_s, multi_stats.peak_live_windows, multi_stats.windows_propagated, err,
                mismatched_multi ? " (reachability differs!)" : "");
    std::printf("%-28s %10.4f %12.2f %12s %14s %16s\n", "Surface_mesh_shortest_path", smsp_multi.time_s, 1.0, "-", "-", "0");
  }
  return 0;
}
