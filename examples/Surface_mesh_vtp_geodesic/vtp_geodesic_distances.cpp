// Command-line tool: exact geodesic distances on a triangle mesh from sources
// anywhere on the surface, with shortest paths, isolines and a coloured PLY.
//
//   vtp_geodesic_distances [MESH] [--source S]... [--max-distance D] [--target V]... [--approximate EPS]
//                          [--path-to V --path-output FILE] [--isolines N --isolines-output FILE]
//                          [--output FILE] [--output-ply FILE] [--stats]
//   vtp_geodesic_distances [MESH] [--source S] --target V... --point-to-point [--stats]
//   vtp_geodesic_distances [MESH] --batch-sources FILE --batch-output FILE.npy [--threads N]
//                          [--max-distance D] [--stats]
//   vtp_geodesic_distances [MESH] --check
//
// MESH: OFF, OBJ, PLY or STL (by its extension); without it, a default mesh
// of CGAL's data set.  Faces and vertices are numbered as in the file, from 0.
// Faces are oriented consistently and non-manifold vertices (where several
// fans of faces meet) are answered: geodesics pass through them.
// --source S (repeatable; default: vertex 0):
//     V               vertex V
//     f:F:b0,b1,b2    the point of face F with barycentric coordinates b0, b1,
//                     b2 on the face's vertices in file order
//     e:H:t           the point (1-t) P + t Q of edge H = 3F+k, which runs from
//                     the k-th vertex P of face F to the next one, Q
// --max-distance D    stop the wavefront at radius D (farther vertices: "inf");
//                     "inf" is no bound
// --target V          (repeatable) print V's distance, nearest source and shortest
//                     path; without a full-field output the propagation stops as
//                     soon as the targets' distances are final
// --point-to-point    each --target by the exact search between two points
//                     (Surazhsky et al. 2005, Section 5): the same lines, far
//                     fewer windows; one --source, and no other output
// --path-to V --path-output FILE   the shortest path from V to its nearest
//                     source, as a polyline in CGAL's polylines format
// --isolines N --isolines-output FILE   N isolines at evenly spaced distances
//                     between 0 and the largest distance, in the same format
// --output FILE       one distance per vertex, one per line (%.17g, "inf" where
//                     unreachable); on standard output if no other output is asked
// --output-ply FILE   the mesh with properties "distance" (-1 where unreachable),
//                     "source" (nearest source, -1 where unreachable) and a colour ramp
// --approximate EPS   the approximation algorithm (Surazhsky et al. 2005, Section 4):
//                     every distance D~ is at most the exact D and D - D~ <= EPS D~;
//                     0 is the exact algorithm
// --rules R           the pruning rule set: vtp (default), chen-han, mmp, trimming, exhaustive,
//                     no-rule-1, no-rules-2-3, or approximation (VTP's with --approximate 1e-3
//                     unless --approximate says otherwise)
// --merge M           the secondary merger: order-free (default, VTP) or order-preserving (OPVTP)
// --management W      the wavefront: vertex (default, VTP) or face (FTP)
//                     (a tool built with CMake's SMVG_TOOL_VARIANTS=OFF runs vtp and
//                     approximation with the default merger and wavefront only)
// --kernel N          the number type and traits: epick (default), simple-cartesian,
//                     filtered (interval comparisons), long-double, mpfr (512-bit
//                     CGAL::Gmpfr, slow: a reference for the others); all but epick
//                     run the default rule set, merger and wavefront
// --batch-sources FILE   many independent fields: one per line of FILE, its
//                     sources in the syntax of --source (one, or several separated
//                     by spaces); computed in parallel, written by --batch-output
// --batch-output FILE float64 NumPy .npy array of K rows (line k of --batch-sources)
//                     and one column per vertex, inf where unreachable
// --threads N         the threads of the batch (default: every core)
// --stats             one JSON object of counters on standard output
// --check             only report on the mesh, as one JSON object: components,
//                     isolated vertices, zero-area faces, boundary loops,
//                     non-manifold vertices, faces flipped to orient it
// Bad input: a one-line message on standard error, a non-zero exit status,
// and no output at all (outputs are written to temporary files and renamed
// only when every one was written).

#include "output_files.h"
#include "read_triangle_mesh.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpfr.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>
#include <CGAL/Surface_mesh_vtp_geodesic/check_input.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <set>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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
typedef Smvg_example::Checked_writer Writer;

const char* const usage =
  "usage: vtp_geodesic_distances [MESH] [--source V|f:F:b0,b1,b2|e:H:t]... [--max-distance D]\n"
  "         [--target V]... [--path-to V --path-output FILE] [--isolines N --isolines-output FILE]\n"
  "         [--output FILE] [--output-ply FILE] [--rules vtp|chen-han|mmp|trimming|exhaustive|no-rule-1|no-rules-2-3|approximation]\n"
  "         [--merge order-free|order-preserving] [--management vertex|face]\n"
  "         [--kernel epick|simple-cartesian|filtered|long-double|mpfr] [--approximate EPS] [--stats]\n"
  "       vtp_geodesic_distances [MESH] [--source S] --target V... --point-to-point [--stats] [--rules ...] [--kernel ...]\n"
  "       vtp_geodesic_distances [MESH] --batch-sources FILE --batch-output FILE.npy [--threads N]\n"
  "         [--max-distance D] [--rules ...] [--merge ...] [--management ...] [--kernel ...] [--stats]\n"
  "       vtp_geodesic_distances [MESH] --check\n";

const long long max_isolines = 10000;
const long long max_threads = 1024;

// A message on one line: control characters are shown escaped.
std::string one_line(const std::string& text)
{
  std::string r;
  for(unsigned char c : text) {
    if(c == '\n') r += "\\n";
    else if(c == '\r') r += "\\r";
    else if(c == '\t') r += "\\t";
    else if(c < 0x20 || c == 0x7f) { char b[8]; std::snprintf(b, sizeof b, "\\x%02x", c); r += b; }
    else r += static_cast<char>(c);
  }
  return r;
}

[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "vtp_geodesic_distances: " << one_line(message) << std::endl;
  std::exit(1);
}

// A JSON string: quotes, backslashes and control characters escaped, bytes
// that are not UTF-8 replaced by U+FFFD (a file name need not be UTF-8).
std::string json_string(const std::string& text)
{
  std::string r = "\"";
  for(std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if(c == '"' || c == '\\') { r += '\\'; r += static_cast<char>(c); ++i; continue; }
    if(c < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); r += b; ++i; continue; }
    if(c < 0x80) { r += static_cast<char>(c); ++i; continue; }
    // A well-formed UTF-8 sequence of 2 to 4 bytes (no overlong forms, surrogates or code points beyond U+10FFFF).
    const std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && i + n <= text.size();
    for(std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if(ok && n >= 3) {
      const unsigned char d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xe0 && d < 0xa0) && !(c == 0xed && d >= 0xa0) && !(c == 0xf0 && d < 0x90) && !(c == 0xf4 && d >= 0x90);
    }
    if(ok) { r.append(text, i, n); i += n; }
    else { r += "\\ufffd"; ++i; }
  }
  return r + "\"";
}

// A source as written on the command line, checked against the mesh later.
struct Source_argument
{
  char kind = 'v';            // 'v' vertex, 'f' face point, 'e' edge point
  long long index = 0;        // vertex, face or halfedge
  std::vector<double> coordinates;
  std::string text = "0";
  std::string what = "--source 0";   // names it in messages
};

struct Options
{
  std::string mesh = SMVG_DEFAULT_MESH;
  std::vector<Source_argument> sources;
  std::string batch_sources;                          // the file
  std::vector<std::vector<Source_argument> > batch;   // its lines
  std::string batch_output;
  long long threads = 0;                              // 0: every core
  double max_distance = std::numeric_limits<double>::infinity();
  double approximate = 0;
  std::vector<long long> targets;
  bool has_path_to = false;
  long long path_to = 0;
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
  bool check = false;
  bool point_to_point = false;
  std::set<std::string> given;   // the options on the command line
};

// An integer as the command line spells it: an optional '-' and decimal
// digits, nothing else (no space, no '+', no fraction); beyond the range of
// long long it saturates (it is out of range anyway).
bool parse_integer(const std::string& value, long long& x)
{
  const bool negative = !value.empty() && value[0] == '-';
  const std::size_t first = negative ? 1 : 0;
  if(value.size() == first) return false;
  unsigned long long u = 0;
  for(std::size_t i = first; i < value.size(); ++i) {
    if(value[i] < '0' || value[i] > '9') return false;
    const unsigned long long digit = static_cast<unsigned long long>(value[i] - '0');
    u = u > (ULLONG_MAX - digit) / 10 ? ULLONG_MAX : 10 * u + digit;
  }
  const unsigned long long limit = static_cast<unsigned long long>(LLONG_MAX);
  x = negative ? -static_cast<long long>((std::min)(u, limit)) : static_cast<long long>((std::min)(u, limit));
  return true;
}

// A vertex, face or edge index: a non-negative integer (its range is checked with the mesh).
long long parse_index(const std::string& value, const std::string& what, const char* noun)
{
  long long x;
  if(!parse_integer(value, x)) fail(what + " takes " + noun + ", not '" + value + "'");
  if(x < 0 || value[0] == '-') fail(what + ": " + value + " is not " + noun + " (indices are numbered from 0)");
  if(x == LLONG_MAX) fail(what + ": " + value + " is not " + noun + " (far out of range)");
  return x;
}

// A number as the command line spells it: what strtod reads, the whole text,
// decimal (no hexadecimal, as in the mesh files), no leading space, finite
// unless `infinity_allowed` ("inf", not an overflow).
double parse_number(const std::string& value, const std::string& what, bool infinity_allowed = false)
{
  char* end = nullptr;
  errno = 0;
  const bool readable = !value.empty() && !std::isspace(static_cast<unsigned char>(value[0])) &&
                        value.find_first_of("xX") == std::string::npos;
  const double x = readable ? std::strtod(value.c_str(), &end) : 0;
  const bool whole = end && end != value.c_str() && *end == '\0';
  if(!whole || std::isnan(x) || (std::isinf(x) && (!infinity_allowed || errno == ERANGE)))
    fail(what + " takes a " + (infinity_allowed ? "number or inf" : "finite number") + ", not '" + value + "'");
  return x;
}

// Items separated by commas, empty ones kept ("0.5,0.5,0," has four).
std::vector<std::string> split_commas(const std::string& list)
{
  std::vector<std::string> items(1);
  for(char c : list) {
    if(c == ',') items.emplace_back();
    else items.back() += c;
  }
  return items;
}

// A source in the syntax of --source; `option` names where it was given.
Source_argument parse_source(const std::string& value, const std::string& option = "--source")
{
  const std::string syntax = option + " '" + value + "': expected V, f:F:b0,b1,b2 or e:H:t";
  Source_argument s;
  s.text = value;
  s.what = option + " " + value;
  if(value.size() < 2 || value[1] != ':') {
    long long x;
    if(!parse_integer(value, x)) fail(syntax);
    s.index = parse_index(value, option, "a vertex index");
    return s;
  }
  s.kind = value[0];
  if(s.kind != 'f' && s.kind != 'e') fail(syntax);
  const std::size_t colon = value.find(':', 2);
  if(colon == std::string::npos) fail(syntax);
  s.index = parse_index(value.substr(2, colon - 2), s.what, s.kind == 'f' ? "a face index" : "an edge index");
  for(const std::string& item : split_commas(value.substr(colon + 1)))
    s.coordinates.push_back(parse_number(item, s.what));
  const std::size_t expected = s.kind == 'f' ? 3 : 1;
  if(s.coordinates.size() != expected)
    fail(option + " '" + value + "': expected " + std::to_string(expected) + " coordinate(s), got " +
         std::to_string(s.coordinates.size()));
  return s;
}

// The fields of --batch-sources: one per line, its sources separated by
// spaces or tabs (a carriage return before the newline is allowed).  An empty
// line, a missing or unreadable file, or a NUL byte is refused.
std::vector<std::vector<Source_argument> > read_batch_sources(const std::string& path)
{
  const std::string option = "--batch-sources " + path;
  struct stat st;
  if(::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail(option + " is a directory");
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if(!in) fail(option + ": cannot read it: " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  for(std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) text.append(buffer, n);
  const bool error = std::ferror(in) != 0;
  std::fclose(in);
  if(error) fail(option + ": cannot read it");
  if(text.find('\0') != std::string::npos) fail(option + ": not a text file (it holds a NUL byte)");
  std::vector<std::vector<Source_argument> > fields;
  std::size_t line_start = 0;
  for(std::size_t line = 1; line_start < text.size(); ++line) {
    std::size_t end = text.find('\n', line_start);
    if(end == std::string::npos) end = text.size();
    const std::string where = option + " line " + std::to_string(line);
    std::vector<Source_argument> field;
    std::string token;
    for(std::size_t i = line_start; i <= end; ++i) {
      const char c = i < end ? text[i] : ' ';
      if(c == ' ' || c == '\t' || (c == '\r' && i + 1 == end)) {
        if(!token.empty()) field.push_back(parse_source(token, where));
        token.clear();
      } else {
        token += c;
      }
    }
    if(field.empty()) fail(where + " is empty: each line is one field, its sources in the syntax of --source");
    fields.push_back(std::move(field));
    line_start = end + 1;
  }
  if(fields.empty()) fail(option + " is empty: each line is one field, its sources in the syntax of --source");
  return fields;
}

void require_one_of(const std::string& option, const std::string& value, const std::vector<std::string>& choices)
{
  if(std::find(choices.begin(), choices.end(), value) != choices.end()) return;
  std::string list;
  for(std::size_t i = 0; i < choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  fail(option + " takes " + list + ", not '" + value + "'");
}

Options parse(int argc, char** argv)
{
  Options o;
  bool mesh_given = false;
  const std::set<std::string> valued = { "--source", "--output", "--max-distance", "--target", "--path-to",
                                         "--path-output", "--isolines", "--isolines-output", "--output-ply",
                                         "--rules", "--merge", "--management", "--kernel", "--approximate", "--batch-sources",
                                         "--batch-output", "--threads" };
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool known = valued.count(a) || a == "--stats" || a == "--check" || a == "--point-to-point";
    if(known && !o.given.insert(a).second && a != "--source" && a != "--target") fail("option " + a + " is given twice");
    if(valued.count(a)) {
      if(i + 1 >= argc) fail("option " + a + " needs a value");
      const std::string value = argv[++i];
      if(a == "--source") o.sources.push_back(parse_source(value));
      else if(a == "--output") o.output = value;
      else if(a == "--batch-sources") o.batch_sources = value;
      else if(a == "--batch-output") o.batch_output = value;
      else if(a == "--threads") {
        long long n;
        if(!parse_integer(value, n) || n < 1 || n > max_threads)
          fail("--threads takes a number of threads from 1 to " + std::to_string(max_threads) + ", not '" + value + "'");
        o.threads = n;
      }
      else if(a == "--output-ply") o.output_ply = value;
      else if(a == "--path-output") o.path_output = value;
      else if(a == "--isolines-output") o.isolines_output = value;
      else if(a == "--rules") {
        require_one_of(a, value, { "vtp", "chen-han", "mmp", "trimming", "exhaustive", "no-rule-1", "no-rules-2-3",
                                          "approximation" });
        o.rules = value;
      } else if(a == "--merge") {
        require_one_of(a, value, { "order-free", "order-preserving" });
        o.merge = value;
      } else if(a == "--management") {
        require_one_of(a, value, { "vertex", "face" });
        o.management = value;
      } else if(a == "--kernel") {
        if(value == "exact")
          fail("--kernel exact: exact number types cannot run this algorithm (it compares lengths that tie "
               "exactly, which CORE cannot decide beyond a few faces); --kernel mpfr is a 512-bit reference");
        require_one_of(a, value, { "epick", "simple-cartesian", "filtered", "long-double", "mpfr" });
        o.kernel = value;
      } else if(a == "--target") {
        o.targets.push_back(parse_index(value, a, "a vertex index"));
      } else if(a == "--path-to") {
        o.path_to = parse_index(value, a, "a vertex index");
        o.has_path_to = true;
      } else if(a == "--approximate") {
        o.approximate = parse_number(value, a);
        if(!(o.approximate >= 0)) fail("--approximate takes a non-negative number, not '" + value + "'");
      } else if(a == "--isolines") {
        long long n;
        if(!parse_integer(value, n) || n < 1 || n > max_isolines)
          fail("--isolines takes a number of levels from 1 to " + std::to_string(max_isolines) + ", not '" + value + "'");
        o.isolines = n;
      } else {
        o.max_distance = parse_number(value, a, true);
        if(!(o.max_distance >= 0)) fail("--max-distance takes a non-negative number, not '" + value + "'");
      }
    } else if(a == "--stats") {
      o.stats = true;
    } else if(a == "--check") {
      o.check = true;
    } else if(a == "--point-to-point") {
      o.point_to_point = true;
    } else if(a == "--help" || a == "-h") {
      std::cout << usage << std::flush;
      if(!std::cout) fail("cannot write to standard output");
      std::exit(0);
    } else if(!a.empty() && a[0] == '-') {
      fail("unknown option " + a);
    } else if(mesh_given) {
      fail("more than one mesh given ('" + o.mesh + "' and '" + a + "')");
    } else {
      if(a.empty()) fail("the mesh file name is empty");
      o.mesh = a;
      mesh_given = true;
    }
  }
  if(o.check && o.given.size() > 1) fail("--check takes no other option, only the mesh");
  const bool batch = o.given.count("--batch-sources") > 0;
  if(batch != (o.given.count("--batch-output") > 0)) fail("--batch-sources and --batch-output go together");
  if(o.given.count("--threads") && !batch) fail("--threads goes with --batch-sources");
  if(batch)
    for(const char* single : { "--source", "--target", "--path-to", "--isolines", "--output", "--output-ply" })
      if(o.given.count(single))
        fail(std::string(single) + " is for one field: --batch-sources writes its fields to --batch-output only");
  if(batch && o.batch_sources.empty()) fail("--batch-sources takes a file name, not an empty string");
  if(o.point_to_point) {
    if(o.targets.empty()) fail("--point-to-point needs a --target");
    if(o.sources.size() > 1) fail("--point-to-point searches from one --source, not " + std::to_string(o.sources.size()));
    for(const char* other : { "--output-ply", "--path-to", "--isolines", "--max-distance", "--approximate",
                              "--batch-sources", "--output" })
      if(o.given.count(other))
        fail(std::string("--point-to-point answers the targets only, exactly: it takes no ") + other);
  }
  if(o.sources.empty()) o.sources.push_back(Source_argument());
  if(o.has_path_to != (o.given.count("--path-output") > 0)) fail("--path-to and --path-output go together");
  if((o.isolines > 0) != (o.given.count("--isolines-output") > 0)) fail("--isolines and --isolines-output go together");
  if(o.kernel != "epick" && (o.rules != "vtp" || o.merge != "order-free" || o.management != "vertex"))
    fail("--kernel " + o.kernel + " runs the default rule set, merger and wavefront only");
#ifdef SMVG_TOOL_WITHOUT_VARIANTS
  if((o.rules != "vtp" && o.rules != "approximation") || o.merge != "order-free" || o.management != "vertex")
    fail("this build of the tool (SMVG_TOOL_VARIANTS=OFF) runs the rule sets vtp and approximation, "
         "with the default merger and wavefront, only");
#endif
  return o;
}

// ---------------------------------------------------------------------------
// From command-line indices, in the file's numbering, to the mesh

class Mesh_indices
{
public:
  explicit Mesh_indices(const Smvg_example::Triangle_mesh_file& file) : m_file(file) {}

  std::size_t number_of_vertices() const { return m_file.file_vertices; }

  // The vertices of the file, in file order (the split copies come after them in the mesh).
  std::vector<vertex_descriptor> file_vertices() const
  {
    std::vector<vertex_descriptor> r;
    r.reserve(m_file.file_vertices);
    for(std::size_t i = 0; i < m_file.file_vertices; ++i) r.push_back(vertex_descriptor(static_cast<Mesh::size_type>(i)));
    return r;
  }

  std::size_t file_vertex(vertex_descriptor v) const { return m_file.file_vertex(v); }

  vertex_descriptor vertex(long long v, const std::string& what) const
  {
    if(v < 0 || v >= static_cast<long long>(m_file.file_vertices))
      fail(what + ": " + std::to_string(v) + " is not a vertex index (the mesh has " +
           std::to_string(m_file.file_vertices) + " vertices, numbered from 0)");
    return vertex_descriptor(static_cast<Mesh::size_type>(v));
  }

  // The location of a source argument, its coordinates checked.
  Face_location location(const Source_argument& s) const
  {
    const long long nf = static_cast<long long>(num_faces(m_file.mesh));
    // Written coordinates are checked as written, but their sum only to the
    // library's tolerance: 0.1,0.2,0.7 does not sum to 1 in double.
    const double tolerance = 1e-9;
    std::vector<double> weights;   // on the file vertices of the face
    long long f = s.index;
    if(s.kind == 'f') {
      if(f >= nf) fail(s.what + ": face " + std::to_string(f) + " is not a face index (the mesh has " + std::to_string(nf) + " faces)");
      double sum = 0;
      for(double b : s.coordinates) {
        if(b < 0) fail(s.what + ": barycentric coordinates must not be negative");
        sum += b;
      }
      if(std::abs(sum - 1) > tolerance) fail(s.what + ": barycentric coordinates must sum to 1");
      weights = s.coordinates;
    } else {
      if(s.index >= 3 * nf) fail(s.what + ": edge " + std::to_string(s.index) + " is not an edge index (3 per face, " + std::to_string(3 * nf) + " in all)");
      const double t = s.coordinates[0];
      if(t < 0 || t > 1) fail(s.what + ": the edge parameter must lie in [0, 1]");
      f = s.index / 3;
      weights.assign(3, 0.);
      weights[s.index % 3] = 1 - t;
      weights[(s.index % 3 + 1) % 3] = t;
    }
    // From the file's vertex order to the mesh face's halfedge order, which
    // orientation may have reversed; a corner may be a copy of a split vertex.
    const face_descriptor fd(static_cast<Mesh::size_type>(f));
    const std::array<std::size_t, 3> file = m_file.file_face(fd);
    std::array<double, 3> b{{0, 0, 0}};
    int k = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(fd, m_file.mesh), m_file.mesh)) {
      const std::size_t at = std::find(file.begin(), file.end(), file_vertex(source(h, m_file.mesh))) - file.begin();
      if(at == file.size()) fail("internal error: face " + std::to_string(f) + " differs from the file");
      b[k++] = weights[at];
    }
    return Face_location(fd, b);
  }

private:
  const Smvg_example::Triangle_mesh_file& m_file;
};

// ---------------------------------------------------------------------------
// Output

void write_distance(Writer& out, double d)
{
  if(std::isinf(d)) out.put("inf\n");
  else out.print("%.17g\n", d);
}

// One polyline per line: the number of points, then their coordinates.
void write_polyline(Writer& out, const std::vector<Point_3>& polyline)
{
  out.print("%zu", polyline.size());
  for(const Point_3& p : polyline) out.print(" %.17g %.17g %.17g", p.x(), p.y(), p.z());
  out.put("\n");
}

// The K x N matrix of a batch as a NumPy .npy file (format 1.0): float64,
// little-endian, C order, the header padded to a multiple of 64 bytes.
void write_npy(Writer& out, const std::vector<double>& matrix, std::size_t rows, std::size_t columns)
{
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                       std::to_string(columns) + "), }";
  const std::size_t preamble = 10;   // magic, version, header length
  header.append(64 - (preamble + header.size() + 1) % 64, ' ');
  header += '\n';
  const unsigned char start[10] = { 0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(header.size() & 0xff),
                                     static_cast<unsigned char>(header.size() >> 8) };
  out.write(start, sizeof start);
  out.write(header.data(), header.size());
  std::vector<unsigned char> bytes(8 * matrix.size());
  for(std::size_t i = 0; i < matrix.size(); ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &matrix[i], 8);
    for(int b = 0; b < 8; ++b) bytes[8 * i + b] = static_cast<unsigned char>(bits >> (8 * b));
  }
  out.write(bytes.data(), bytes.size());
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

// What a run computed, in the file's numbering, for the writers.
struct Results
{
  std::vector<double> distance;            // per file vertex
  std::vector<long long> nearest_source;   // -1 where unreachable
  double max_distance = 0;
  std::vector<double> target_distance;
  std::vector<long long> target_source;
  std::vector<std::vector<Point_3> > target_paths, isolines;
  std::vector<Point_3> path;
  std::size_t batch_rows = 0;
  std::vector<double> batch;               // batch_rows x file vertices
  std::string stats;                       // one JSON object
};

// A progress bar on standard error, drawn only if it is a terminal and the
// batch has run for a second, redrawn at most ten times a second, erased at
// the end.
class Progress_bar
{
public:
  Progress_bar() : m_terminal(::isatty(2) == 1), m_start(std::chrono::steady_clock::now()) {}

  void operator()(std::size_t done, std::size_t total)
  {
    if(!m_terminal) return;
    if(done == total) {
      if(m_drawn > 0) std::fprintf(stderr, "\r%*s\r", m_drawn, "");
      std::fflush(stderr);
      return;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    if(elapsed < 1 || elapsed < m_last_drawn + 0.1) return;
    m_last_drawn = elapsed;
    const int filled = static_cast<int>(width * done / total);
    m_drawn = std::fprintf(stderr, "\rvtp_geodesic_distances: [%.*s%*s] %zu/%zu fields, %.0f s", filled,
                           "########################################", width - filled, "", done, total, elapsed) - 1;
    std::fflush(stderr);
  }

private:
  static const int width = 40;
  bool m_terminal;
  int m_drawn = 0;            // characters on the line
  double m_last_drawn = 0;    // seconds since the start
  std::chrono::steady_clock::time_point m_start;
};

// The epsilon_rel of --approximate, or else the rule set's own (0 but for --rules approximation).
template <class Geodesic>
double approximation_of(const Options& options)
{
  if(options.given.count("--approximate")) return options.approximate;
  return Geodesic::Geom_traits::Pruning_rules::default_approximation;
}

// Many independent fields, one per line of --batch-sources.
template <class Geodesic>
void run_batch(const Options& options, const Smvg_example::Triangle_mesh_file& file, const Mesh_indices& indices,
               const Geodesic& geodesic, Results& r)
{
  typedef typename Geodesic::FT FT;
  typedef typename Geodesic::Source_point Source_point;
  typedef typename Geodesic::Face_location Model_location;
  std::vector<std::vector<Source_point> > fields;
  std::size_t sources = 0;
  for(const std::vector<Source_argument>& line : options.batch) {
    fields.emplace_back();
    for(const Source_argument& s : line) {
      Source_point p{Mesh::null_vertex(), Model_location()};
      if(s.kind == 'v') p.vertex = indices.vertex(s.index, s.what.substr(0, s.what.rfind(' ')));
      else {
        const Face_location l = indices.location(s);
        p.location = Model_location(l.first, {{FT(l.second[0]), FT(l.second[1]), FT(l.second[2])}});
      }
      fields.back().push_back(p);
    }
    sources += line.size();
  }
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  Progress_bar bar;
  const auto matrix = geodesic.distance_matrix(fields, vtp::maximum_distance(FT(options.max_distance))
                                                         .approximation(approximation_of<Geodesic>(options))
                                                         .number_of_threads(static_cast<std::size_t>(options.threads))
                                                         .progress(std::ref(bar)));
  const std::size_t n = indices.number_of_vertices();   // the file's vertices come first in the mesh
  r.batch_rows = matrix.rows;
  r.batch.reserve(matrix.rows * n);
  for(std::size_t k = 0; k < matrix.rows; ++k)
    for(std::size_t j = 0; j < n; ++j) {
      const double d = CGAL::to_double(matrix.distance(k, j));
      r.batch.push_back(d);
      if(!std::isinf(d)) r.max_distance = (std::max)(r.max_distance, d);
    }
  if(options.stats) {
    typedef typename Geodesic::Geom_traits Traits;
    const CGAL::Surface_mesh_vtp_geodesics_3::Statistics& s = matrix.statistics;
    char buffer[2048];
    std::snprintf(buffer, sizeof buffer,
                  ", \"kernel\": \"%s\", \"rules\": \"%s\", \"merge\": \"%s\", \"management\": \"%s\", \"vertices\": %zu, \"faces\": %zu, "
                  "\"fields\": %zu, \"sources\": %zu, \"threads\": %zu, "
                  "\"time_s\": %.6f, \"preprocessing_s\": %.6f, \"batch_s\": %.6f, "
                  "\"windows_propagated\": %zu, \"peak_windows\": %zu, \"vertices_popped\": %zu, "
                  "\"pseudo_source_emissions\": %zu, \"unreachable\": %zu, \"max_distance\": %.17g, "
                  "\"memory_bytes\": %zu}\n",
                  options.kernel.c_str(), Traits::Pruning_rules::name(), Traits::Secondary_merge::name(),
                  Traits::Wavefront_management::name(), n, num_faces(file.mesh), matrix.rows, sources, matrix.threads,
                  s.preprocessing_time_s + s.propagation_time_s, s.preprocessing_time_s, s.propagation_time_s,
                  s.windows_propagated, s.peak_live_windows, s.vertices_popped, s.pseudo_source_emissions,
                  s.unreachable_vertices, r.max_distance,
                  geodesic.memory_bytes() + matrix.distances.capacity() * sizeof(FT));
    r.stats = "{\"mesh\": " + json_string(options.mesh) + buffer;
  }
}

// Each target by the exact search between two points, from the one source
// (already added to `geodesic`): the lines of --target, the path reversed to
// run from the target to the source.
template <class Geodesic>
void run_point_to_point(const Options& options, const Smvg_example::Triangle_mesh_file& file,
                        const Mesh_indices& indices, const Geodesic& geodesic,
                        const std::vector<vertex_descriptor>& targets, Results& r)
{
  typedef typename Geodesic::Point_3 Point;
  const typename Geodesic::Source_point& source = geodesic.sources().front();
  CGAL::Surface_mesh_vtp_geodesics_3::Statistics exact, approximate;
  double preprocessing_s = 0;
  const auto start = std::chrono::steady_clock::now();
  for(vertex_descriptor t : targets) {
    std::vector<Point> path;
    const auto found = source.is_vertex() ? geodesic.shortest_path_between(source.vertex, t, std::back_inserter(path))
                                          : geodesic.shortest_path_between(source.location, t, std::back_inserter(path));
    const double d = CGAL::to_double(found.distance);
    std::reverse(path.begin(), path.end());
    r.target_distance.push_back(d);
    r.target_source.push_back(std::isinf(d) ? -1 : 0);
    r.target_paths.push_back(to_mesh_kernel(path));
    if(!std::isinf(d)) r.max_distance = (std::max)(r.max_distance, d);
    preprocessing_s = found.exact_search.preprocessing_time_s;
    CGAL::Surface_mesh_vtp_geodesics_3::internal::add_statistics(exact, found.exact_search);
    CGAL::Surface_mesh_vtp_geodesics_3::internal::add_statistics(approximate, found.approximate_search);
    exact.propagation_time_s += found.exact_search.propagation_time_s;
    approximate.propagation_time_s += found.approximate_search.propagation_time_s;
  }
  const double searches_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(options.stats) {
    typedef typename Geodesic::Geom_traits Traits;
    char buffer[2048];
    std::snprintf(buffer, sizeof buffer,
                  ", \"kernel\": \"%s\", \"rules\": \"%s\", \"merge\": \"%s\", \"management\": \"%s\", \"vertices\": %zu, \"faces\": %zu, "
                  "\"sources\": 1, \"targets\": %zu, \"point_to_point\": true, "
                  "\"time_s\": %.6f, \"preprocessing_s\": %.6f, \"searches_s\": %.6f, "
                  "\"exact_search_s\": %.6f, \"approximate_search_s\": %.6f, "
                  "\"windows_propagated\": %zu, \"approximate_windows_propagated\": %zu, "
                  "\"pruned_off_goal\": %zu, \"approximate_pruned_off_goal\": %zu, \"peak_windows\": %zu, "
                  "\"vertices_popped\": %zu, \"max_distance\": %.17g, \"memory_bytes\": %zu}\n",
                  options.kernel.c_str(), Traits::Pruning_rules::name(), Traits::Secondary_merge::name(),
                  Traits::Wavefront_management::name(), indices.number_of_vertices(), num_faces(file.mesh),
                  targets.size(), preprocessing_s + searches_s, preprocessing_s, searches_s, exact.propagation_time_s,
                  approximate.propagation_time_s, exact.windows_propagated, approximate.windows_propagated,
                  exact.pruned_off_goal, approximate.pruned_off_goal,
                  (std::max)(exact.peak_live_windows, approximate.peak_live_windows), exact.vertices_popped,
                  r.max_distance, geodesic.memory_bytes());
    r.stats = "{\"mesh\": " + json_string(options.mesh) + buffer;
  }
}

// Everything but reading the mesh and writing, for one traits class; its
// kernel sees the mesh's points through a conversion.
template <class Traits>
void run(const Options& options, const Smvg_example::Triangle_mesh_file& file, const Mesh_indices& indices, Results& r)
{
  typedef typename Traits::Kernel Model_kernel;
  typedef typename Traits::FT FT;
  const Mesh& mesh = file.mesh;
  const CGAL::Cartesian_converter<Smvg_example::Kernel, Model_kernel> convert;
  const auto points = boost::make_function_property_map<vertex_descriptor>(
    [&](vertex_descriptor v) { return convert(mesh.point(v)); });
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh, Traits, std::decay_t<decltype(points)> > Geodesic;
  typedef typename Traits::Pruning_rules PruningRules;
  typedef typename Traits::Secondary_merge SecondaryMerge;
  typedef typename Traits::Wavefront_management Management;
  auto distance = [&](const Geodesic& g, vertex_descriptor v) { return CGAL::to_double(g.distance(v)); };
  auto label = [](std::size_t s) { return s == std::size_t(-1) ? -1LL : static_cast<long long>(s); };

  // Everything is checked before any work or output.  The copies of split
  // vertices are glued to their originals.
  Geodesic geodesic(mesh, CGAL::parameters::vertex_point_map(points).geom_traits(Traits())
                            .vertex_index_map(CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(file.conversion)));
  if(!options.batch.empty()) {
    run_batch(options, file, indices, geodesic, r);
    return;
  }
  for(const Source_argument& s : options.sources) {
    try {
      if(s.kind == 'v') geodesic.add_source(indices.vertex(s.index, "--source"));
      else {
        const Face_location l = indices.location(s);
        geodesic.add_source(l.first, {{FT(l.second[0]), FT(l.second[1]), FT(l.second[2])}});
      }
    } catch(const std::invalid_argument& e) {
      fail(s.what + ": " + e.what());
    }
  }
  std::vector<vertex_descriptor> targets;
  for(long long t : options.targets) targets.push_back(indices.vertex(t, "--target"));
  if(options.point_to_point) {
    run_point_to_point(options, file, indices, geodesic, targets, r);
    return;
  }
  const vertex_descriptor path_to = options.has_path_to ? indices.vertex(options.path_to, "--path-to") : Mesh::null_vertex();

  // Targets alone need only their own distances: stop there.  (Without
  // targets, stop_vertices is empty and the run complete anyway.)
  const bool full_field = options.given.count("--output") || options.given.count("--output-ply") || options.isolines > 0 ||
                          path_to != Mesh::null_vertex();
  namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;
  const bool need_windows = !targets.empty() || path_to != Mesh::null_vertex() || options.isolines > 0;
  const std::vector<vertex_descriptor> no_targets;
  geodesic.propagate(vtp::maximum_distance(FT(options.max_distance))
                       .stop_vertices(full_field ? no_targets : targets)
                       .record_windows(need_windows)
                       .approximation(approximation_of<Geodesic>(options)));
  const CGAL::Surface_mesh_vtp_geodesics_3::Statistics& s = geodesic.statistics();

  double max_error_bound = 0;
  for(vertex_descriptor v : indices.file_vertices()) {
    const double d = distance(geodesic, v);
    max_error_bound = (std::max)(max_error_bound, CGAL::to_double(geodesic.error_bound(v)));
    r.distance.push_back(d);
    r.nearest_source.push_back(label(geodesic.nearest_source(v)));
    if(!std::isinf(d)) r.max_distance = (std::max)(r.max_distance, d);
  }

  for(vertex_descriptor t : targets) {
    r.target_distance.push_back(distance(geodesic, t));
    r.target_source.push_back(label(geodesic.nearest_source(t)));
    r.target_paths.push_back(path_from(geodesic, t));
  }
  if(path_to != Mesh::null_vertex()) r.path = path_from(geodesic, path_to);
  if(options.isolines > 0) {
    std::vector<FT> levels;
    for(long long i = 1; i <= options.isolines; ++i) levels.push_back(FT(r.max_distance * double(i) / double(options.isolines + 1)));
    std::vector<std::pair<FT, std::vector<typename Geodesic::Point_3> > > lines;
    geodesic.isolines(levels, std::back_inserter(lines));
    for(auto& l : lines) r.isolines.push_back(to_mesh_kernel(l.second));
  }

  if(options.stats) {
    char buffer[2048];
    std::snprintf(buffer, sizeof buffer,
                  ", \"kernel\": \"%s\", \"rules\": \"%s\", \"merge\": \"%s\", \"management\": \"%s\", \"vertices\": %zu, \"faces\": %zu, \"sources\": %zu, \"targets\": %zu, "
                  "\"stopped_at_targets\": %s, "
                  "\"time_s\": %.6f, \"preprocessing_s\": %.6f, \"propagation_s\": %.6f, "
                  "\"windows_propagated\": %zu, \"peak_windows\": %zu, \"recorded_windows\": %zu, \"vertices_popped\": %zu, "
                  "\"pruned_rule_1\": %zu, \"pruned_rule_2\": %zu, \"pruned_rule_3\": %zu, "
                  "\"pruned_one_angle_one_split\": %zu, \"pruned_edge_trimming\": %zu, "
                  "\"pruned_vertex_check\": %zu, \"pruned_repeated_crossing\": %zu, \"pseudo_source_emissions\": %zu, "
                  "\"unreachable\": %zu, \"max_distance\": %.17g, \"memory_bytes\": %zu, "
                  "\"approximation\": %.17g, \"merged_windows\": %zu, \"max_error_bound\": %.17g}\n",
                  options.kernel.c_str(), PruningRules::name(), SecondaryMerge::name(), Management::name(),
                  indices.number_of_vertices(), num_faces(file.mesh), geodesic.sources().size(), targets.size(),
                  full_field || targets.empty() ? "false" : "true",
                  s.preprocessing_time_s + s.propagation_time_s, s.preprocessing_time_s, s.propagation_time_s,
                  s.windows_propagated, s.peak_live_windows, s.recorded_windows, s.vertices_popped,
                  s.pruned_rule_1, s.pruned_rule_2, s.pruned_rule_3, s.pruned_one_angle_one_split,
                  s.pruned_edge_trimming, s.pruned_vertex_check, s.pruned_repeated_crossing,
                  s.pseudo_source_emissions, s.unreachable_vertices, r.max_distance, geodesic.memory_bytes(),
                  approximation_of<Geodesic>(options), s.merged_windows, max_error_bound);
    r.stats = "{\"mesh\": " + json_string(options.mesh) + buffer;
  }
}

// The file's vertices, and its faces in the mesh's (consistent) orientation.
void write_ply(Writer& out, const Mesh& mesh, const Mesh_indices& indices, const Results& r)
{
  out.put("ply\nformat ascii 1.0\ncomment exact geodesic distances (Surface_mesh_vtp_geodesic); "
          "distance and source are -1 where unreachable\n");
  out.print("element vertex %zu\nproperty double x\nproperty double y\nproperty double z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "property double distance\nproperty int source\n", indices.number_of_vertices());
  out.print("element face %zu\nproperty list uchar int vertex_indices\nend_header\n", static_cast<std::size_t>(num_faces(mesh)));
  for(vertex_descriptor v : indices.file_vertices()) {
    const double d = r.distance[std::size_t(v)];
    int rgb[3];
    ramp(d, r.max_distance, rgb);
    const Point_3& p = mesh.point(v);
    out.print("%.17g %.17g %.17g %d %d %d %.17g %lld\n", p.x(), p.y(), p.z(), rgb[0], rgb[1], rgb[2],
              std::isfinite(d) ? d : -1., r.nearest_source[std::size_t(v)]);
  }
  for(face_descriptor f : faces(mesh)) {
    out.put("3");
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh)) out.print(" %zu", indices.file_vertex(v));
    out.put("\n");
  }
}

namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3;
typedef void (*Run)(const Options&, const Smvg_example::Triangle_mesh_file&, const Mesh_indices&, Results&);

template <class PruningRules, class SecondaryMerge, class Management>
Run epick_run()
{
  return &run<CGAL::Surface_mesh_vtp_geodesic_traits<Smvg_example::Kernel, PruningRules, SecondaryMerge, Management> >;
}

template <class PruningRules, class SecondaryMerge>
Run run_with_management(const Options& options)
{
  if(options.management == "face") return epick_run<PruningRules, SecondaryMerge, vtp::Face_sorted_management>();
  return epick_run<PruningRules, SecondaryMerge, vtp::Vertex_sorted_management>();
}

template <class PruningRules>
Run run_with_merge(const Options& options)
{
  if(options.merge == "order-preserving") return run_with_management<PruningRules, vtp::Order_preserving_merge>(options);
  return run_with_management<PruningRules, vtp::Order_free_merge>(options);
}

Run run_with_rules(const Options& options)
{
#ifdef SMVG_TOOL_WITHOUT_VARIANTS
  // CMake's SMVG_TOOL_VARIANTS=OFF (the sanitizer job): 6 instantiations of
  // run() instead of 36, a quarter of the compile time; parse() refused
  // the rest.  The other rule sets, mergers and wavefronts run under the
  // sanitizers in test_rule_sets.
  if(options.rules == "approximation")
    return epick_run<vtp::Mmp_approximation, vtp::Order_free_merge, vtp::Vertex_sorted_management>();
  return epick_run<vtp::Vtp_pruning, vtp::Order_free_merge, vtp::Vertex_sorted_management>();
#else
  if(options.rules == "chen-han") return run_with_merge<vtp::Chen_han_pruning>(options);
  if(options.rules == "mmp") return run_with_merge<vtp::Mmp_trimming>(options);
  if(options.rules == "trimming") return run_with_merge<vtp::Vtp_trimming>(options);
  if(options.rules == "exhaustive") return run_with_merge<vtp::Exhaustive_pruning>(options);
  if(options.rules == "no-rule-1") return run_with_merge<vtp::Without_rule_1_pruning>(options);
  if(options.rules == "no-rules-2-3") return run_with_merge<vtp::Without_rules_2_3_pruning>(options);
  if(options.rules == "approximation") return run_with_merge<vtp::Mmp_approximation>(options);
  return run_with_merge<vtp::Vtp_pruning>(options);
#endif
}

// The run of the chosen traits.
Run run_of(const Options& options)
{
  if(options.kernel == "simple-cartesian") return &run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<double> > >;
  if(options.kernel == "filtered") return &run<CGAL::Surface_mesh_vtp_geodesic_filtered_traits<Smvg_example::Kernel> >;
  if(options.kernel == "long-double")
    return &run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<long double> > >;
  if(options.kernel == "mpfr") {
    CGAL::Gmpfr::set_default_precision(512);   // what a Gmpfr made from a double holds anyway
    return &run<CGAL::Surface_mesh_vtp_geodesic_traits<CGAL::Simple_cartesian<CGAL::Gmpfr> > >;
  }
  return run_with_rules(options);
}

// The --check report: the library's, and what reading did to the soup.
std::string check_report(const Options& options, const Smvg_example::Triangle_mesh_file& file)
{
  const vtp::Input_report report = vtp::check_input(
    file.mesh, CGAL::parameters::vertex_index_map(vtp::soup_vertex_map(file.conversion)));
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer,
                ", \"vertices\": %zu, \"faces\": %zu, \"connected_components\": %zu, \"isolated_vertices\": %zu, "
                "\"zero_area_faces\": %zu, \"boundary_loops\": %zu, \"non_manifold_vertices\": %zu, "
                "\"flipped_faces\": %zu, \"split_vertices\": %zu}\n",
                report.vertices, report.faces, report.connected_components, report.isolated_vertices,
                report.zero_area_faces, report.boundary_loops, report.non_manifold_vertices,
                file.conversion.flipped_faces.size(), file.conversion.split_vertices.size());
  return "{\"mesh\": " + json_string(options.mesh) + buffer;
}

// A closed standard stream would hand its descriptor to the next file opened
// (an output's temporary file would then receive what is printed): keep it
// taken by /dev/null, and report whether standard output was closed.
bool standard_output_was_closed()
{
  bool closed = false;
  for(int fd = 0; fd <= 2; ++fd)
    if(::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      const int null = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
      if(null != fd) std::abort();   // the lowest free descriptor is fd
      closed = closed || fd == 1;
    }
  return closed;
}

} // namespace

int main(int argc, char** argv)
{
  const bool stdout_closed = standard_output_was_closed();
  Options options = parse(argc, argv);

  // Every output is declared, and checked, before any work.
  Smvg_example::Triangle_mesh_file file;
  const Mesh_indices indices(file);
  Results r;
  Smvg_example::Output_files outputs;
  try {
    outputs.protect(options.mesh);
    if(options.given.count("--output"))
      outputs.add("--output", options.output, [&](Writer& out) { for(double d : r.distance) write_distance(out, d); });
    if(options.given.count("--output-ply"))
      outputs.add("--output-ply", options.output_ply, [&](Writer& out) { write_ply(out, file.mesh, indices, r); });
    if(options.has_path_to)
      outputs.add("--path-output", options.path_output, [&](Writer& out) { if(!r.path.empty()) write_polyline(out, r.path); });
    if(options.given.count("--batch-sources")) outputs.protect(options.batch_sources, "the --batch-sources file");
    if(options.given.count("--batch-output"))
      outputs.add("--batch-output", options.batch_output,
                  [&](Writer& out) { write_npy(out, r.batch, r.batch_rows, indices.number_of_vertices()); });
    if(options.isolines > 0)
      outputs.add("--isolines-output", options.isolines_output,
                  [&](Writer& out) { for(const std::vector<Point_3>& l : r.isolines) write_polyline(out, l); });
  } catch(const std::invalid_argument& e) {
    fail(e.what());
  }
  const bool distances_on_stdout = !options.given.count("--output") && !options.given.count("--output-ply") &&
                                   !options.check && !options.stats && options.targets.empty() && !options.has_path_to &&
                                   options.isolines == 0 && !options.given.count("--batch-sources");
  if(distances_on_stdout) outputs.add_standard_output([&](Writer& out) { for(double d : r.distance) write_distance(out, d); });
  if(!options.targets.empty())
    outputs.add_standard_output([&](Writer& out) {
      for(std::size_t i = 0; i < options.targets.size(); ++i) {
        out.print("target %lld distance %.17g source %lld path ", options.targets[i], r.target_distance[i], r.target_source[i]);
        write_polyline(out, r.target_paths[i]);
      }
    });
  if(options.stats || options.check) outputs.add_standard_output([&](Writer& out) { out.put(r.stats.c_str()); });
  if(stdout_closed && (distances_on_stdout || !options.targets.empty() || options.stats || options.check))
    fail("standard output is closed");

  if(options.given.count("--batch-sources")) options.batch = read_batch_sources(options.batch_sources);

  std::string error;
  if(!Smvg_example::read_triangle_mesh(options.mesh, file, error)) fail(error);
  try {
    if(options.check) r.stats = check_report(options, file);
    else run_of(options)(options, file, indices, r);
  } catch(const std::bad_alloc&) {
    fail("not enough memory");
  } catch(const std::exception& e) {   // the library refuses the mesh, or fails on it
    fail(options.mesh + ": " + e.what());
  }
  try {
    outputs.commit();
  } catch(const Smvg_example::Write_error& e) {
    fail(e.what());
  } catch(const std::bad_alloc&) {
    fail("not enough memory");
  } catch(const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
