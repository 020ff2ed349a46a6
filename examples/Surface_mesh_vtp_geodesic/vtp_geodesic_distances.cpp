// Command-line tool: exact geodesic distances on a triangle mesh from sources
// anywhere on the surface, with shortest paths, isolines and a coloured PLY.
//
//   vtp_geodesic_distances [MESH] [--source S]... [--max-distance D] [--target V]...
//                          [--path-to V --path-output FILE] [--isolines N --isolines-output FILE]
//                          [--output FILE] [--output-ply FILE] [--stats]
//
// MESH: OFF, OBJ, PLY or STL; without it, a default mesh of CGAL's data set.
// Faces and vertices are numbered as in the file, from 0.
// --source S (repeatable; default: vertex 0):
//     V               vertex V
//     f:F:b0,b1,b2    the point of face F with barycentric coordinates b0, b1,
//                     b2 on the face's vertices in file order
//     e:H:t           the point (1-t) P + t Q of edge H = 3F+k, which runs from
//                     the k-th vertex P of face F to the next one, Q
// --max-distance D    stop the wavefront at radius D (farther vertices: "inf")
// --target V          (repeatable) print V's distance, nearest source and shortest
//                     path; without a full-field output the propagation stops as
//                     soon as the targets' distances are final
// --path-to V --path-output FILE   the shortest path from V to its nearest
//                     source, as a polyline in CGAL's polylines format
// --isolines N --isolines-output FILE   N isolines at evenly spaced distances
//                     between 0 and the largest distance, in the same format
// --output FILE       one distance per vertex, one per line (%.17g, "inf" where
//                     unreachable); on standard output if no other output is asked
// --output-ply FILE   the mesh with properties "distance" (-1 where unreachable),
//                     "source" (nearest source, -1 where unreachable) and a colour ramp
// --rules R           the pruning rule set: vtp (default), chen-han, mmp, trimming, exhaustive,
//                     no-rule-1, no-rules-2-3
// --merge M           the secondary merger: order-free (default, VTP) or order-preserving (OPVTP)
// --management W      the wavefront: vertex (default, VTP) or face (FTP)
// --kernel N          the number type and traits: epick (default), simple-cartesian,
//                     filtered (interval comparisons), long-double, mpfr (512-bit
//                     CGAL::Gmpfr, slow: a reference for the others); all but epick
//                     run the default rule set, merger and wavefront
// --stats             one JSON object of counters on standard output
// Bad input: a one-line message on standard error, a non-zero exit status,
// and no output file.

#include "read_triangle_mesh.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpfr.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#ifndef SMVG_DEFAULT_MESH
#define SMVG_DEFAULT_MESH "data/elephant.off"
#endif

namespace {

typedef Smvg_example::Mesh Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Smvg_example::Kernel::Point_3 Point_3;
typedef CGAL::Polygon_mesh_processing::Face_location<Mesh, double> Face_location;

const char* const usage =
  "usage: vtp_geodesic_distances [MESH] [--source V|f:F:b0,b1,b2|e:H:t]... [--max-distance D]\n"
  "         [--target V]... [--path-to V --path-output FILE] [--isolines N --isolines-output FILE]\n"
  "         [--output FILE] [--output-ply FILE] [--rules vtp|chen-han|mmp|trimming|exhaustive|no-rule-1|no-rules-2-3]\n"
  "         [--merge order-free|order-preserving] [--management vertex|face]\n"
  "         [--kernel epick|simple-cartesian|filtered|long-double|mpfr] [--stats]\n";

// A source as written on the command line, checked against the mesh later.
struct Source_argument
{
  char kind = 'v';            // 'v' vertex, 'f' face point, 'e' edge point
  long long index = 0;        // vertex, face or halfedge
  std::vector<double> coordinates;
  std::string text;
};

struct Options
{
  std::string mesh = SMVG_DEFAULT_MESH;
  std::vector<Source_argument> sources;
  double max_distance = std::numeric_limits<double>::infinity();
  std::vector<long long> targets;
  long long path_to = -1;
  std::string path_output;
  long long isolines = 0;
  std::string isolines_output;
  std::string output;
  std::string output_ply;
  std::string rules = "vtp";
  std::string merge = "order-free";
  std::string management = "vertex";
  std::string kernel = "epick";
  bool stats = false;
};

[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "vtp_geodesic_distances: " << message << std::endl;
  std::exit(1);
}

long long parse_integer(const std::string& value, const std::string& what)
{
  char* end = nullptr;
  const long long x = std::strtoll(value.c_str(), &end, 10);
  if(value.empty() || *end != '\0') fail(what + " takes an integer, not '" + value + "'");
  return x;
}

double parse_number(const std::string& value, const std::string& what)
{
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if(value.empty() || *end != '\0' || !std::isfinite(x)) fail(what + " takes a number, not '" + value + "'");
  return x;
}

Source_argument parse_source(const std::string& value)
{
  Source_argument s;
  s.text = value;
  if(value.size() < 2 || value[1] != ':') {
    s.index = parse_integer(value, "--source");
    return s;
  }
  s.kind = value[0];
  if(s.kind != 'f' && s.kind != 'e') fail("--source '" + value + "': expected V, f:F:b0,b1,b2 or e:H:t");
  const std::size_t colon = value.find(':', 2);
  if(colon == std::string::npos) fail("--source '" + value + "': expected V, f:F:b0,b1,b2 or e:H:t");
  s.index = parse_integer(value.substr(2, colon - 2), "--source " + value.substr(0, 2));
  std::stringstream list(value.substr(colon + 1));
  for(std::string item; std::getline(list, item, ',');) s.coordinates.push_back(parse_number(item, "--source " + value));
  const std::size_t expected = s.kind == 'f' ? 3 : 1;
  if(s.coordinates.size() != expected)
    fail("--source '" + value + "': expected " + std::to_string(expected) + " coordinate(s)");
  return s;
}

Options parse(int argc, char** argv)
{
  Options o;
  bool mesh_given = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool takes_value = a == "--source" || a == "--output" || a == "--max-distance" || a == "--target" ||
                             a == "--path-to" || a == "--path-output" || a == "--isolines" ||
                             a == "--isolines-output" || a == "--output-ply" || a == "--rules" || a == "--merge" || a == "--management" ||
                             a == "--kernel";
    if(takes_value) {
      if(i + 1 >= argc) fail("option " + a + " needs a value");
      const std::string value = argv[++i];
      if(a == "--source") o.sources.push_back(parse_source(value));
      else if(a == "--output") o.output = value;
      else if(a == "--output-ply") o.output_ply = value;
      else if(a == "--rules") {
        if(value != "vtp" && value != "chen-han" && value != "mmp" && value != "trimming" && value != "exhaustive" &&
           value != "no-rule-1" && value != "no-rules-2-3")
          fail("--rules takes vtp, chen-han, mmp, trimming, exhaustive, no-rule-1 or no-rules-2-3, not '" + value + "'");
        o.rules = value;
      } else if(a == "--merge") {
        if(value != "order-free" && value != "order-preserving")
          fail("--merge takes order-free or order-preserving, not '" + value + "'");
        o.merge = value;
      } else if(a == "--management") {
        if(value != "vertex" && value != "face") fail("--management takes vertex or face, not '" + value + "'");
        o.management = value;
      } else if(a == "--kernel") {
        if(value == "exact")
          fail("--kernel exact: exact number types cannot run this algorithm (it compares lengths that tie "
               "exactly, which CORE cannot decide beyond a few faces); --kernel mpfr is a 512-bit reference");
        if(value != "epick" && value != "simple-cartesian" && value != "filtered" && value != "long-double" &&
           value != "mpfr")
          fail("--kernel takes epick, simple-cartesian, filtered, long-double or mpfr, not '" + value + "'");
        o.kernel = value;
      }
      else if(a == "--path-output") o.path_output = value;
      else if(a == "--isolines-output") o.isolines_output = value;
      else if(a == "--target") o.targets.push_back(parse_integer(value, a));
      else if(a == "--path-to") o.path_to = parse_integer(value, a);
      else if(a == "--isolines") {
        o.isolines = parse_integer(value, a);
        if(o.isolines < 1) fail("--isolines takes a positive number of levels");
      } else {
        o.max_distance = parse_number(value, a);
        if(o.max_distance < 0) fail("--max-distance takes a non-negative number, not '" + value + "'");
      }
    } else if(a == "--stats") {
      o.stats = true;
    } else if(a == "--help" || a == "-h") {
      std::cout << usage;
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
  if(o.sources.empty()) o.sources.push_back(Source_argument());
  if((o.path_to >= 0) != !o.path_output.empty()) fail("--path-to and --path-output go together");
  if((o.isolines > 0) != !o.isolines_output.empty()) fail("--isolines and --isolines-output go together");
  if(o.kernel != "epick" && (o.rules != "vtp" || o.merge != "order-free" || o.management != "vertex"))
    fail("--kernel " + o.kernel + " runs the default rule set, merger and wavefront only");
  return o;
}

// ---------------------------------------------------------------------------
// From command-line indices to the mesh

class Mesh_indices
{
public:
  Mesh_indices(const Mesh& mesh, const std::vector<std::vector<std::size_t> >& file_faces)
    : m_mesh(mesh), m_file_faces(file_faces)
  {}

  vertex_descriptor vertex(long long v, const std::string& what) const
  {
    if(v < 0 || v >= static_cast<long long>(num_vertices(m_mesh)))
      fail(what + " " + std::to_string(v) + " is not a vertex index (the mesh has " +
           std::to_string(num_vertices(m_mesh)) + " vertices)");
    return vertex_descriptor(static_cast<Mesh::size_type>(v));
  }

  // The location of a source argument, its coordinates checked.
  Face_location location(const Source_argument& s) const
  {
    const long long nf = static_cast<long long>(num_faces(m_mesh));
    const double tolerance = 1e-9;
    std::vector<double> weights;   // on the file vertices of the face
    long long f = s.index;
    if(s.kind == 'f') {
      if(f < 0 || f >= nf) fail("--source " + s.text + ": face " + std::to_string(f) + " is not a face index (the mesh has " + std::to_string(nf) + " faces)");
      double sum = 0;
      for(double b : s.coordinates) {
        if(b < -tolerance) fail("--source " + s.text + ": barycentric coordinates must not be negative");
        sum += b;
      }
      if(std::abs(sum - 1) > tolerance) fail("--source " + s.text + ": barycentric coordinates must sum to 1");
      weights = s.coordinates;
    } else {
      if(s.index < 0 || s.index >= 3 * nf) fail("--source " + s.text + ": edge " + std::to_string(s.index) + " is not an edge index (3 per face, " + std::to_string(3 * nf) + " in all)");
      const double t = s.coordinates[0];
      if(t < -tolerance || t > 1 + tolerance) fail("--source " + s.text + ": the edge parameter must lie in [0, 1]");
      f = s.index / 3;
      weights.assign(3, 0.);
      weights[s.index % 3] = 1 - t;
      weights[(s.index % 3 + 1) % 3] = t;
    }
    // Reorder the weights from the file's vertex order to the face's halfedge order.
    const face_descriptor fd(static_cast<Mesh::size_type>(f));
    std::array<double, 3> b{{0, 0, 0}};
    int k = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(fd, m_mesh), m_mesh)) {
      const vertex_descriptor v = source(h, m_mesh);   // corner k of a Face_location
      const auto& file = m_file_faces[static_cast<std::size_t>(f)];
      const std::size_t at = std::find(file.begin(), file.end(), std::size_t(v)) - file.begin();
      if(at == file.size()) fail("internal error: face " + std::to_string(f) + " differs from the file");
      b[k++] = weights[at];
    }
    return Face_location(fd, b);
  }

private:
  const Mesh& m_mesh;
  const std::vector<std::vector<std::size_t> >& m_file_faces;
};

// ---------------------------------------------------------------------------
// Output

// Writes through a temporary file renamed at the end: no partial output.
void write_file(const std::string& path, const std::function<void(std::FILE*)>& write)
{
  const std::string tmp = path + ".partial";
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  if(!out) fail("cannot write " + path);
  write(out);
  const bool ok = std::ferror(out) == 0;
  if(std::fclose(out) != 0 || !ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    fail("cannot write " + path);
  }
}

void write_distance(std::FILE* out, double d)
{
  if(std::isinf(d)) std::fputs("inf\n", out);
  else std::fprintf(out, "%.17g\n", d);
}

// One polyline per line: the number of points, then their coordinates.
void write_polyline(std::FILE* out, const std::vector<Point_3>& polyline)
{
  std::fprintf(out, "%zu", polyline.size());
  for(const Point_3& p : polyline) std::fprintf(out, " %.17g %.17g %.17g", p.x(), p.y(), p.z());
  std::fputc('\n', out);
}

// A blue (near) to red (far) ramp through green; grey where unreachable.
void ramp(double d, double max_distance, int rgb[3])
{
  if(!std::isfinite(d)) { rgb[0] = rgb[1] = rgb[2] = 128; return; }
  const double x = max_distance > 0 ? (std::min)(1., d / max_distance) : 0.;
  rgb[0] = static_cast<int>(std::lround(255 * (std::min)(1., (std::max)(0., 2 * x - 1))));
  rgb[1] = static_cast<int>(std::lround(255 * (1 - std::abs(2 * x - 1))));
  rgb[2] = static_cast<int>(std::lround(255 * (std::min)(1., (std::max)(0., 1 - 2 * x))));
}

template <class Geodesic>
void write_ply(std::FILE* out, const Mesh& mesh, const Geodesic& geodesic, double max_distance)
{
  std::fprintf(out, "ply\nformat ascii 1.0\ncomment exact geodesic distances (Surface_mesh_vtp_geodesic); "
                    "distance and source are -1 where unreachable\n");
  std::fprintf(out, "element vertex %zu\nproperty double x\nproperty double y\nproperty double z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                    "property double distance\nproperty int source\n", static_cast<std::size_t>(num_vertices(mesh)));
  std::fprintf(out, "element face %zu\nproperty list uchar int vertex_indices\nend_header\n", static_cast<std::size_t>(num_faces(mesh)));
  for(vertex_descriptor v : vertices(mesh)) {
    const double d = CGAL::to_double(geodesic.distance(v));
    const std::size_t s = geodesic.nearest_source(v);
    int rgb[3];
    ramp(d, max_distance, rgb);
    const Point_3& p = mesh.point(v);
    std::fprintf(out, "%.17g %.17g %.17g %d %d %d %.17g %lld\n", p.x(), p.y(), p.z(), rgb[0], rgb[1], rgb[2],
                 std::isfinite(d) ? d : -1., s == std::size_t(-1) ? -1LL : static_cast<long long>(s));
  }
  for(face_descriptor f : faces(mesh)) {
    std::fputs("3", out);
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh)) std::fprintf(out, " %zu", std::size_t(v));
    std::fputc('\n', out);
  }
}

// Points of another kernel, back in the mesh's kernel for output.
template <class Point>
std::vector<Point_3> to_mesh_kernel(const std::vector<Point>& points)
{
  const CGAL::Cartesian_converter<typename CGAL::Kernel_traits<Point>::Kernel, Smvg_example::Kernel> convert;
  std::vector<Point_3> r;
  for(const Point& p : points) r.push_back(convert(p));
  return r;
}

template <class Geodesic>
std::vector<Point_3> path_from(const Geodesic& geodesic, vertex_descriptor v)
{
  std::vector<typename Geodesic::Point_3> path;
  geodesic.shortest_path_points_to_source_points(v, std::back_inserter(path));
  return to_mesh_kernel(path);
}

// Everything but reading the mesh, for one traits class; its kernel sees the
// mesh's points through a conversion.
template <class Traits>
int run(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  typedef typename Traits::Kernel Model_kernel;
  typedef typename Traits::FT FT;
  const CGAL::Cartesian_converter<Smvg_example::Kernel, Model_kernel> convert;
  const auto points = boost::make_function_property_map<vertex_descriptor>(
    [&](vertex_descriptor v) { return convert(mesh.point(v)); });
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits, std::decay_t<decltype(points)> > Geodesic;
  typedef typename Traits::Pruning_rules PruningRules;
  typedef typename Traits::Secondary_merge SecondaryMerge;
  typedef typename Traits::Wavefront_management Management;
  auto distance = [&](const Geodesic& g, vertex_descriptor v) { return CGAL::to_double(g.distance(v)); };

  // Everything is checked before any work or output.
  Geodesic geodesic(mesh, points, Traits());
  for(const Source_argument& s : options.sources) {
    try {
      if(s.kind == 'v') geodesic.add_source(indices.vertex(s.index, "source"));
      else {
        const Face_location l = indices.location(s);
        geodesic.add_source(l.first, {{FT(l.second[0]), FT(l.second[1]), FT(l.second[2])}});
      }
    } catch(const std::invalid_argument& e) {
      fail("--source " + s.text + ": " + e.what());
    }
  }
  std::vector<vertex_descriptor> targets;
  for(long long t : options.targets) targets.push_back(indices.vertex(t, "target"));
  const vertex_descriptor path_to = options.path_to >= 0 ? indices.vertex(options.path_to, "--path-to") : Mesh::null_vertex();

  // Targets alone need only their own distances: stop there.  (Without
  // targets, stop_vertices is empty and the run complete anyway.)
  const bool full_field = !options.output.empty() || !options.output_ply.empty() || options.isolines > 0 ||
                          path_to != Mesh::null_vertex();
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  const bool need_windows = !targets.empty() || path_to != Mesh::null_vertex() || options.isolines > 0;
  const std::vector<vertex_descriptor> no_targets;
  geodesic.propagate(vtp::maximum_distance(FT(options.max_distance))
                       .stop_vertices(full_field ? no_targets : targets)
                       .record_windows(need_windows));
  const CGAL::Surface_mesh_vtp_geodesics_3::Statistics& s = geodesic.statistics();

  double max_distance = 0;
  std::size_t unreachable = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    const double d = distance(geodesic, v);
    if(std::isinf(d)) ++unreachable; else max_distance = (std::max)(max_distance, d);
  }

  // Compute everything, then write.
  std::vector<std::vector<Point_3> > target_paths, isolines;
  std::vector<Point_3> path;
  try {
    for(vertex_descriptor t : targets) target_paths.push_back(path_from(geodesic, t));
    if(path_to != Mesh::null_vertex()) path = path_from(geodesic, path_to);
    if(options.isolines > 0) {
      std::vector<FT> levels;
      for(long long i = 1; i <= options.isolines; ++i) levels.push_back(FT(max_distance * double(i) / double(options.isolines + 1)));
      std::vector<std::pair<FT, std::vector<typename Geodesic::Point_3> > > lines;
      geodesic.isolines(levels, std::back_inserter(lines));
      for(auto& l : lines) isolines.push_back(to_mesh_kernel(l.second));
    }
  } catch(const std::exception& e) {
    fail(e.what());
  }

  if(!options.output.empty()) write_file(options.output, [&](std::FILE* out) {
    for(vertex_descriptor v : vertices(mesh)) write_distance(out, distance(geodesic, v));
  });
  if(!options.output_ply.empty()) write_file(options.output_ply, [&](std::FILE* out) { write_ply(out, mesh, geodesic, max_distance); });
  if(path_to != Mesh::null_vertex()) write_file(options.path_output, [&](std::FILE* out) { if(!path.empty()) write_polyline(out, path); });
  if(options.isolines > 0) write_file(options.isolines_output, [&](std::FILE* out) {
    for(const std::vector<Point_3>& l : isolines) write_polyline(out, l);
  });

  const bool anything_else = options.stats || !targets.empty() || !options.output_ply.empty() ||
                             path_to != Mesh::null_vertex() || options.isolines > 0;
  if(options.output.empty() && !anything_else)
    for(vertex_descriptor v : vertices(mesh)) write_distance(stdout, distance(geodesic, v));

  for(std::size_t i = 0; i < targets.size(); ++i) {
    const double d = distance(geodesic, targets[i]);
    const std::size_t src = geodesic.nearest_source(targets[i]);
    std::printf("target %lld distance %.17g source %lld path ", options.targets[i], d,
                src == std::size_t(-1) ? -1LL : static_cast<long long>(src));
    write_polyline(stdout, target_paths[i]);
  }

  if(options.stats) {
    std::printf("{\"mesh\": \"%s\", \"kernel\": \"%s\", \"rules\": \"%s\", \"merge\": \"%s\", \"management\": \"%s\", \"vertices\": %zu, \"faces\": %zu, \"sources\": %zu, \"targets\": %zu, "
                "\"stopped_at_targets\": %s, "
                "\"time_s\": %.6f, \"preprocessing_s\": %.6f, \"propagation_s\": %.6f, "
                "\"windows_propagated\": %zu, \"peak_windows\": %zu, \"recorded_windows\": %zu, \"vertices_popped\": %zu, "
                "\"pruned_rule_1\": %zu, \"pruned_rule_2\": %zu, \"pruned_rule_3\": %zu, "
                "\"pruned_one_angle_one_split\": %zu, \"pruned_edge_trimming\": %zu, "
                "\"pruned_vertex_check\": %zu, \"pseudo_source_emissions\": %zu, "
                "\"unreachable\": %zu, \"max_distance\": %.17g, \"memory_bytes\": %zu}\n",
                options.mesh.c_str(), options.kernel.c_str(), PruningRules::name(), SecondaryMerge::name(), Management::name(), static_cast<std::size_t>(num_vertices(mesh)),
                static_cast<std::size_t>(num_faces(mesh)), geodesic.sources().size(), targets.size(),
                full_field || targets.empty() ? "false" : "true",
                s.preprocessing_time_s + s.propagation_time_s, s.preprocessing_time_s, s.propagation_time_s,
                s.windows_propagated, s.peak_live_windows, s.recorded_windows, s.vertices_popped,
                s.pruned_rule_1, s.pruned_rule_2, s.pruned_rule_3, s.pruned_one_angle_one_split,
                s.pruned_edge_trimming, s.pruned_vertex_check,
                s.pseudo_source_emissions, unreachable, max_distance, geodesic.memory_bytes());
  }
  return 0;
}

namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3;

template <class PruningRules, class SecondaryMerge, class Management>
int run_epick(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  return run<CGAL::Surface_mesh_vtp_geodesic_traits<Smvg_example::Kernel, PruningRules, SecondaryMerge, Management> >(
    options, mesh, indices);
}

template <class PruningRules, class SecondaryMerge>
int run_with_management(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  if(options.management == "face") return run_epick<PruningRules, SecondaryMerge, vtp::Face_sorted_management>(options, mesh, indices);
  return run_epick<PruningRules, SecondaryMerge, vtp::Vertex_sorted_management>(options, mesh, indices);
}

template <class PruningRules>
int run_with_merge(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  if(options.merge == "order-preserving") return run_with_management<PruningRules, vtp::Order_preserving_merge>(options, mesh, indices);
  return run_with_management<PruningRules, vtp::Order_free_merge>(options, mesh, indices);
}

int run_with_rules(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  if(options.rules == "chen-han") return run_with_merge<vtp::Chen_han_pruning>(options, mesh, indices);
  if(options.rules == "mmp") return run_with_merge<vtp::Mmp_trimming>(options, mesh, indices);
  if(options.rules == "trimming") return run_with_merge<vtp::Vtp_trimming>(options, mesh, indices);
  if(options.rules == "exhaustive") return run_with_merge<vtp::Exhaustive_pruning>(options, mesh, indices);
  if(options.rules == "no-rule-1") return run_with_merge<vtp::Without_rule_1_pruning>(options, mesh, indices);
  if(options.rules == "no-rules-2-3") return run_with_merge<vtp::Without_rules_2_3_pruning>(options, mesh, indices);
  return run_with_merge<vtp::Vtp_pruning>(options, mesh, indices);
}

int run_with_kernel(const Options& options, const Mesh& mesh, const Mesh_indices& indices)
{
  if(options.kernel == "simple-cartesian")
    return run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<double> > >(options, mesh, indices);
  if(options.kernel == "filtered")
    return run<CGAL::Surface_mesh_vtp_geodesic_filtered_traits<Smvg_example::Kernel> >(options, mesh, indices);
  if(options.kernel == "long-double")
    return run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<long double> > >(options, mesh, indices);
  if(options.kernel == "mpfr") {
    CGAL::Gmpfr::set_default_precision(512);   // what a Gmpfr made from a double holds anyway
    return run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<CGAL::Gmpfr> > >(options, mesh, indices);
  }
  return run_with_rules(options, mesh, indices);
}

} // namespace

int main(int argc, char** argv)
{
  const Options options = parse(argc, argv);

  Mesh mesh;
  std::vector<std::vector<std::size_t> > file_faces;
  std::string error;
  if(!Smvg_example::read_triangle_mesh(options.mesh, mesh, error, &file_faces)) fail(error);
  const Mesh_indices indices(mesh, file_faces);

  return run_with_kernel(options, mesh, indices);
}
