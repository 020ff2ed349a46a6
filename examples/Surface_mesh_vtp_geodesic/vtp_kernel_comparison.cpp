// The same mesh and source with every number type and traits model the
// package accepts, each compared with a 512-bit CGAL::Gmpfr run (and that
// one with a 1024-bit run, to show it has converged).
//
//   vtp_kernel_comparison [MESH] [--source V] [--bits B]
//
// With no MESH it runs on CGAL's elephant.off, shipped in data/ beside this
// file, or on an embedded cube if no copy is found (default_mesh.h).
//
// Prints, per model, the time of one propagation (vertex distances only),
// the windows propagated, and the largest and mean difference from the
// reference, relative to the largest distance.
//
// Exact number types are refused at compile time (the traits' FT must not be
// exact): the propagation compares lengths that tie exactly at every vertex a
// ray passes through, and CORE, the number type of
// Exact_predicates_exact_constructions_kernel_with_sqrt, cannot decide such
// ties between square-root expressions of depth more than a few faces.
// The high-precision reference plays its part in kernel-exactness studies.
// (A Gmpfr made from a double holds 512 bits whatever the default precision,
// so the propagation runs at 512 bits at least: --bits starts there.)

#include "default_mesh.h"
#include "read_triangle_mesh.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpfr.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

typedef Smvg_example::Kernel Kernel;
typedef Smvg_example::Mesh Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef CGAL::Gmpfr Reference_number;

// One model's distances, as reference numbers (every double and long double is one).
struct Result
{
  std::vector<Reference_number> distance;
  double time_s = 0;
  std::size_t windows = 0;
};

// Runs the traits `Traits` on the points of `mesh` converted to its kernel.
template <class Traits>
Result run(const Mesh& mesh, vertex_descriptor source, const Traits& traits = Traits())
{
  typedef typename Traits::Kernel Model_kernel;
  const CGAL::Cartesian_converter<Kernel, Model_kernel> convert;
  auto points = boost::make_function_property_map<vertex_descriptor>(
    [&](vertex_descriptor v) { return convert(mesh.point(v)); });

  Result r;
  const auto start = std::chrono::steady_clock::now();
  CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits, decltype(points)> geodesic(mesh, points, traits);
  geodesic.add_source(source);
  geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.windows = geodesic.statistics().windows_propagated;
  for(vertex_descriptor v : vertices(mesh)) r.distance.push_back(Reference_number(geodesic.distance(v)));
  return r;
}

void print(const char* name, const Result& r, const Result& reference)
{
  Reference_number largest(0);
  for(const Reference_number& d : reference.distance)
    if(CGAL::is_finite(d)) largest = (std::max)(largest, d);
  double max_difference = 0, sum = 0;
  std::size_t finite = 0, mismatched = 0;
  for(std::size_t i = 0; i < r.distance.size(); ++i) {
    const Reference_number& a = r.distance[i];
    const Reference_number& b = reference.distance[i];
    if(CGAL::is_finite(a) != CGAL::is_finite(b)) { ++mismatched; continue; }
    if(!CGAL::is_finite(b)) continue;
    const double difference = CGAL::to_double(CGAL::abs(a - b) / largest);
    max_difference = (std::max)(max_difference, difference);
    sum += difference;
    ++finite;
  }
  std::printf("%-36s %10.4f %12zu %14.3g %14.3g%s\n", name, r.time_s, r.windows, max_difference,
              finite ? sum / double(finite) : 0., mismatched ? "  (reachability differs!)" : "");
}

int main(int argc, char** argv)
{
  std::string path = Smvg_example::find_default_mesh();
  long long source = 0;
  int bits = 512;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if((a == "--source" || a == "--bits") && i + 1 < argc) {
      char* end = nullptr;
      const long long value = std::strtoll(argv[++i], &end, 10);
      if(*end != '\0') { std::fprintf(stderr, "vtp_kernel_comparison: %s takes an integer\n", a.c_str()); return 1; }
      if(a == "--source") source = value; else bits = static_cast<int>(value);
    } else if(!a.empty() && a[0] != '-') {
      path = a;
    } else {
      std::fprintf(stderr, "usage: vtp_kernel_comparison [MESH] [--source V] [--bits B]\n");
      return 1;
    }
  }
  Mesh mesh;
  std::string error;
  if(path.empty()) {
    Smvg_example::make_embedded_mesh(mesh);
    path = "(the embedded unit cube: no data/elephant.off found)";
  } else if(!Smvg_example::read_triangle_mesh(path, mesh, error)) {
    std::fprintf(stderr, "vtp_kernel_comparison: %s\n", error.c_str());
    return 1;
  }
  if(source < 0 || source >= static_cast<long long>(num_vertices(mesh))) { std::fprintf(stderr, "vtp_kernel_comparison: source out of range\n"); return 1; }
  if(bits < 512 || bits > 8192) { std::fprintf(stderr, "vtp_kernel_comparison: --bits takes 512 to 8192\n"); return 1; }
  const vertex_descriptor s(static_cast<Mesh::size_type>(source));

  typedef CGAL::Simple_cartesian<Reference_number> Mpfr_kernel;
  CGAL::Gmpfr::set_default_precision(2 * bits);
  const Result converged = run<CGAL::Surface_mesh_vtp_geodesic_traits<Mpfr_kernel> >(mesh, s);
  CGAL::Gmpfr::set_default_precision(bits);
  const Result reference = run<CGAL::Surface_mesh_vtp_geodesic_traits<Mpfr_kernel> >(mesh, s);

  std::printf("mesh %s: %zu vertices, %zu faces, source %lld; differences from the %d-bit Gmpfr run, "
              "relative to the largest distance\n", path.c_str(), static_cast<std::size_t>(num_vertices(mesh)),
              static_cast<std::size_t>(num_faces(mesh)), source, bits);
  std::printf("%-36s %10s %12s %14s %14s\n", "number type / traits", "time_s", "windows", "max_diff", "mean_diff");
  print("Simple_cartesian<double>", run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<double> > >(mesh, s), reference);
  print("Epick", run<CGAL::Surface_mesh_vtp_geodesic_traits<Kernel> >(mesh, s), reference);
  std::atomic<std::size_t> uncertain{0};
  typedef CGAL::Surface_mesh_vtp_geodesic_filtered_traits<Kernel> Filtered;
  print("Epick, filtered comparisons", run<Filtered>(mesh, s, Filtered(&uncertain)), reference);
  print("Simple_cartesian<long double>", run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<long double> > >(mesh, s), reference);
  print((std::string("Simple_cartesian<Gmpfr> ") + std::to_string(bits) + " bits").c_str(), reference, reference);
  print((std::string("Simple_cartesian<Gmpfr> ") + std::to_string(2 * bits) + " bits").c_str(), converged, reference);
  std::printf("(the filtered comparisons were uncertain %zu times and kept both windows there)\n", uncertain.load());
  return 0;
}
