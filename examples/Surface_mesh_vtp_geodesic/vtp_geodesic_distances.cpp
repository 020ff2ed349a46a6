// Command-line tool: exact geodesic distances from one source vertex to every
// vertex of a triangle mesh.
//
//   vtp_geodesic_distances [MESH] [--source V] [--max-distance D] [--output FILE] [--stats]
//
// --max-distance stops the wavefront at radius D (farther vertices: "inf").
// Reads OFF, OBJ, PLY or STL; with no MESH it runs on a default mesh of
// CGAL's data set.  Writes one distance per line in input vertex order
// (%.17g, "inf" for unreachable vertices) to FILE or standard output.
// --stats prints one JSON object of counters on standard output (then the
// distances go only to --output, if given).
// Bad input: a one-line message on standard error, a non-zero exit status,
// and no output file.

#include "read_triangle_mesh.h"

#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

#ifndef SMVG_DEFAULT_MESH
#define SMVG_DEFAULT_MESH "data/elephant.off"
#endif

namespace {

struct Options
{
  std::string mesh = SMVG_DEFAULT_MESH;
  std::string output;
  long long source = 0;
  double max_distance = std::numeric_limits<double>::infinity();
  bool stats = false;
};

[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "vtp_geodesic_distances: " << message << std::endl;
  std::exit(1);
}

Options parse(int argc, char** argv)
{
  Options o;
  bool mesh_given = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--source" || a == "--output" || a == "--max-distance") {
      if(i + 1 >= argc) fail("option " + a + " needs a value");
      const std::string value = argv[++i];
      if(a == "--output") { o.output = value; continue; }
      char* end = nullptr;
      if(a == "--max-distance") {
        o.max_distance = std::strtod(value.c_str(), &end);
        if(value.empty() || *end != '\0' || !(o.max_distance >= 0))
          fail("--max-distance takes a non-negative number, not '" + value + "'");
        continue;
      }
      o.source = std::strtoll(value.c_str(), &end, 10);
      if(value.empty() || *end != '\0') fail("--source takes a vertex index, not '" + value + "'");
    } else if(a == "--stats") {
      o.stats = true;
    } else if(a == "--help" || a == "-h") {
      std::cout << "usage: vtp_geodesic_distances [MESH] [--source V] [--max-distance D] [--output FILE] [--stats]\n";
      std::exit(0);
    } else if(!a.empty() && a[0] == '-') {
      fail("unknown option " + a);
    } else if(mesh_given) {
      fail("more than one mesh given");
    } else {
      o.mesh = a;
      mesh_given = true;
    }
  }
  return o;
}

void write_distance(std::FILE* out, double d)
{
  if(std::isinf(d)) std::fputs("inf\n", out);
  else std::fprintf(out, "%.17g\n", d);
}

} // namespace

int main(int argc, char** argv)
{
  const Options options = parse(argc, argv);

  Smvg_example::Mesh mesh;
  std::string error;
  if(!Smvg_example::read_triangle_mesh(options.mesh, mesh, error)) fail(error);
  if(options.source < 0 || options.source >= static_cast<long long>(num_vertices(mesh)))
    fail("source " + std::to_string(options.source) + " is not a vertex index (the mesh has " +
         std::to_string(num_vertices(mesh)) + " vertices)");

  typedef Smvg_example::Mesh::Vertex_index vertex_descriptor;
  CGAL::Surface_mesh_vtp_geodesic<Smvg_example::Mesh> geodesic(mesh);
  geodesic.add_source(vertex_descriptor(static_cast<Smvg_example::Mesh::size_type>(options.source)));
  geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(options.max_distance));
  const CGAL::Surface_mesh_vtp_geodesics_3::Statistics& s = geodesic.statistics();

  double max_distance = 0;
  std::size_t unreachable = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    const double d = geodesic.distance(v);
    if(std::isinf(d)) ++unreachable; else max_distance = (std::max)(max_distance, d);
  }

  // Write to a temporary file renamed at the end: no partial output.
  if(!options.output.empty() || !options.stats) {
    const std::string tmp = options.output.empty() ? std::string() : options.output + ".partial";
    std::FILE* out = options.output.empty() ? stdout : std::fopen(tmp.c_str(), "w");
    if(!out) fail("cannot write " + options.output);
    for(vertex_descriptor v : vertices(mesh)) write_distance(out, geodesic.distance(v));
    if(out != stdout) {
      const bool ok = std::fclose(out) == 0;
      if(!ok || std::rename(tmp.c_str(), options.output.c_str()) != 0) {
        std::remove(tmp.c_str());
        fail("cannot write " + options.output);
      }
    }
  }

  if(options.stats) {
    std::printf("{\"mesh\": \"%s\", \"vertices\": %zu, \"faces\": %zu, \"source\": %lld, "
                "\"time_s\": %.6f, \"preprocessing_s\": %.6f, \"propagation_s\": %.6f, "
                "\"windows_propagated\": %zu, \"peak_windows\": %zu, \"vertices_popped\": %zu, "
                "\"pruned_rule_1\": %zu, \"pruned_rule_2\": %zu, \"pruned_rule_3\": %zu, "
                "\"pruned_vertex_check\": %zu, \"pseudo_source_emissions\": %zu, "
                "\"unreachable\": %zu, \"max_distance\": %.17g}\n",
                options.mesh.c_str(), static_cast<std::size_t>(num_vertices(mesh)),
                static_cast<std::size_t>(num_faces(mesh)), options.source,
                s.preprocessing_time_s + s.propagation_time_s, s.preprocessing_time_s, s.propagation_time_s,
                s.windows_propagated, s.peak_live_windows, s.vertices_popped,
                s.pruned_rule_1, s.pruned_rule_2, s.pruned_rule_3, s.pruned_vertex_check,
                s.pseudo_source_emissions, unreachable, max_distance);
  }
  return 0;
}
