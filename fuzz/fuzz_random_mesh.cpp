// libFuzzer target: small random meshes whose points lie on a small integer
// grid, so that collinear corners, zero-length edges, duplicate points and
// zero-area faces are frequent.  Random triangles are kept while the soup
// stays a surface that triangle_soup_to_surface_mesh() accepts (the tool's
// path: oriented, non-manifold vertices split and glued back).  The
// distances from a vertex or a face point are checked:
//   - 0 at a vertex source, +infinity exactly off the source's component;
//   - |d(u) - d(v)| <= |uv| along every edge, d(v) >= |v - s| and d(v) <=
//     the edge-graph distance (up to 1e-9 relative and a tiny absolute term);
//   - CGAL's Surface_mesh_shortest_path where it can be trusted: no split
//     vertex (it cannot glue), a source on a face (CGAL 5.5 misplaces edge
//     sources, and an isolated source vertex makes it read out of bounds)
//     and no zero-area face (there it answers distances longer than an edge
//     joining the two vertices, see fuzz/README.md).

#include <CGAL/Surface_mesh_vtp_geodesic.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef std::array<std::size_t, 3> Triangle;
namespace smvg = CGAL::Surface_mesh_vtp_geodesics_3;

const double inf = std::numeric_limits<double>::infinity();

struct Case
{
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
  bool source_is_vertex = true;
  std::size_t source_vertex = 0;
  std::size_t source_face = 0;
  std::array<double, 3> barycentric{{1, 0, 0}};   // on the soup face's corners
};

void dump(const Case& c)
{
  std::fprintf(stderr, "OFF\n%zu %zu 0\n", c.points.size(), c.triangles.size());
  for(const Point_3& p : c.points) std::fprintf(stderr, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  for(const Triangle& t : c.triangles) std::fprintf(stderr, "3 %zu %zu %zu\n", t[0], t[1], t[2]);
  if(c.source_is_vertex) std::fprintf(stderr, "source: vertex %zu\n", c.source_vertex);
  else std::fprintf(stderr, "source: --source f:%zu:%.17g,%.17g,%.17g\n", c.source_face, c.barycentric[0], c.barycentric[1], c.barycentric[2]);
}

[[noreturn]] void failure(const Case& c, const char* what, std::size_t vertex, double value, double bound)
{
  std::fprintf(stderr, "fuzz_random_mesh: %s at vertex %zu: %.17g against %.17g\n", what, vertex, value, bound);
  dump(c);
  std::abort();
}

bool accepted(const Case& c)
{
  Mesh m;
  try {
    smvg::triangle_soup_to_surface_mesh(c.points, c.triangles, m);
    return true;
  } catch(const std::invalid_argument&) {
    return false;
  }
}

Case make_case(FuzzedDataProvider& in)
{
  Case c;
  const int grid = in.ConsumeIntegralInRange<int>(1, 7);
  const bool flat = in.ConsumeBool();
  const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(3, 20);
  for(std::size_t i = 0; i < n; ++i) {
    const int x = in.ConsumeIntegralInRange<int>(0, grid), y = in.ConsumeIntegralInRange<int>(0, grid);
    const int z = flat ? 0 : in.ConsumeIntegralInRange<int>(0, grid);
    c.points.push_back(Point_3(x, y, z));
  }
  const std::size_t attempts = in.ConsumeIntegralInRange<std::size_t>(1, 48);
  for(std::size_t a = 0; a < attempts && in.remaining_bytes() > 0; ++a) {
    Triangle t;
    for(std::size_t& i : t) i = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
    c.triangles.push_back(t);
    if(!accepted(c)) c.triangles.pop_back();
  }
  c.source_is_vertex = c.triangles.empty() || in.ConsumeBool();
  if(c.source_is_vertex) {
    c.source_vertex = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
  } else {
    c.source_face = in.ConsumeIntegralInRange<std::size_t>(0, c.triangles.size() - 1);
    // Weights on a small lattice: corners, edge points and inner points.
    const int a = in.ConsumeIntegralInRange<int>(0, 4), b = in.ConsumeIntegralInRange<int>(0, 4 - a);
    c.barycentric = {{a / 4., b / 4., (4 - a - b) / 4.}};
  }
  return c;
}

double length(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

bool is_zero_area(const Case& c, const Triangle& t) { return CGAL::collinear(c.points[t[0]], c.points[t[1]], c.points[t[2]]); }

std::vector<double> smsp_distances(const Mesh& m, const Case& c,
                                   const CGAL::Polygon_mesh_processing::Face_location<Mesh, double>& source)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  CGAL::Surface_mesh_shortest_path<Traits> sp(m);
  if(c.source_is_vertex) sp.add_source_point(vertex_descriptor(static_cast<Mesh::size_type>(c.source_vertex)));
  else sp.add_source_point(source.first, source.second);
  sp.build_sequence_tree();
  std::vector<double> d(c.points.size(), inf);
  for(std::size_t v = 0; v < c.points.size(); ++v) {
    const vertex_descriptor vd(static_cast<Mesh::size_type>(v));
    if(halfedge(vd, m) == Mesh::null_halfedge()) continue;   // isolated
    const double x = sp.shortest_distance_to_source_points(vd).first;
    d[v] = x < 0 ? inf : x;
  }
  return d;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const Case c = make_case(in);
  static const bool dump_cases = std::getenv("SMVG_FUZZ_DUMP") != nullptr;   // prints each case as OFF and a source
  if(dump_cases) dump(c);
  Mesh m;
  const smvg::Triangle_soup_conversion conversion = smvg::triangle_soup_to_surface_mesh(c.points, c.triangles, m);
  const std::size_t n = c.points.size();

  // The source, as the tool builds it: soup weights reordered to the mesh face's corners.
  CGAL::Polygon_mesh_processing::Face_location<Mesh, double> location;
  Point_3 source_point = c.points[c.source_vertex];
  if(!c.source_is_vertex) {
    const Mesh::Face_index f(static_cast<Mesh::size_type>(c.source_face));
    int k = 0;
    for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, m), m)) {
      const std::size_t soup = conversion.soup_vertex[std::size_t(source(h, m))];
      const Triangle& t = c.triangles[c.source_face];
      location.second[k++] = c.barycentric[std::find(t.begin(), t.end(), soup) - t.begin()];
    }
    location.first = f;
    const Triangle& t = c.triangles[c.source_face];
    source_point = CGAL::barycenter(c.points[t[0]], c.barycentric[0], c.points[t[1]], c.barycentric[1],
                                    c.points[t[2]], c.barycentric[2]);
  }

  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(m, CGAL::parameters::vertex_index_map(smvg::soup_vertex_map(conversion)));
  if(c.source_is_vertex) geodesic.add_source(vertex_descriptor(static_cast<Mesh::size_type>(c.source_vertex)));
  else geodesic.add_source(location);
  geodesic.propagate();
  std::vector<double> d(n);
  for(std::size_t v = 0; v < n; ++v) d[v] = geodesic.distance(vertex_descriptor(static_cast<Mesh::size_type>(v)));

  // Components of the soup (vertices glued by their soup number), and the edge graph.
  std::vector<std::size_t> parent(n);
  for(std::size_t i = 0; i < n; ++i) parent[i] = i;
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::vector<std::vector<std::pair<std::size_t, double> > > edges(n);
  std::vector<char> has_face(n, 0);
  for(const Triangle& t : c.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::size_t u = t[k], v = t[(k + 1) % 3];
      parent[find(u)] = find(v);
      edges[u].push_back({v, length(c.points[u], c.points[v])});
      edges[v].push_back({u, length(c.points[u], c.points[v])});
      has_face[u] = 1;
    }
  double extent = 0;
  for(const Point_3& p : c.points) extent = (std::max)(extent, length(p, source_point));
  const double tiny = 1e-12 * (extent + 1);
  // Edge-graph distances from the source's corners (an upper bound of the geodesic distance).
  std::vector<double> graph(n, inf);
  std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t> >, std::greater<> > queue;
  if(c.source_is_vertex) queue.push({0., c.source_vertex});
  else
    for(std::size_t v : c.triangles[c.source_face]) queue.push({length(source_point, c.points[v]), v});
  while(!queue.empty()) {
    const auto [g, v] = queue.top();
    queue.pop();
    if(g >= graph[v]) continue;
    graph[v] = g;
    for(const auto& [w, l] : edges[v]) queue.push({g + l, w});
  }
  const std::size_t source_component = find(c.source_is_vertex ? c.source_vertex : c.triangles[c.source_face][0]);

  if(c.source_is_vertex && d[c.source_vertex] != 0) failure(c, "the source is not at 0", c.source_vertex, d[c.source_vertex], 0);
  for(std::size_t v = 0; v < n; ++v) {
    const bool reachable = (c.source_is_vertex && v == c.source_vertex) || (has_face[v] && find(v) == source_component);
    if(reachable != !std::isinf(d[v])) failure(c, "reachability is wrong", v, d[v], reachable ? 0 : inf);
    if(!reachable) continue;
    if(d[v] < length(c.points[v], source_point) * (1 - 1e-9) - tiny) failure(c, "shorter than the straight line", v, d[v], length(c.points[v], source_point));
    if(d[v] > graph[v] * (1 + 1e-9) + tiny) failure(c, "longer than the edge-graph path", v, d[v], graph[v]);
    for(const auto& [w, l] : edges[v])
      if(std::abs(d[v] - d[w]) > l * (1 + 1e-9) + tiny) failure(c, "triangle inequality broken along an edge", v, d[v], d[w]);
  }

  bool zero_area = false;
  for(const Triangle& t : c.triangles) zero_area = zero_area || is_zero_area(c, t);
  // SMVG_FUZZ_SMSP_ON_ZERO_AREA=1 compares with SMSP on zero-area faces too (to watch its failures there).
  static const bool smsp_on_zero_area = std::getenv("SMVG_FUZZ_SMSP_ON_ZERO_AREA") != nullptr;
  // CGAL 5.5's SMSP misplaces sources on edges (see the README): face points only.
  const bool source_on_edge = !c.source_is_vertex && std::count(c.barycentric.begin(), c.barycentric.end(), 0.) > 0;
  const bool isolated_source = c.source_is_vertex && !has_face[c.source_vertex];   // SMSP needs a face
  if(!conversion.split_vertices.empty() || (zero_area && !smsp_on_zero_area) || source_on_edge || isolated_source)
    return 0;
  const std::vector<double> reference = smsp_distances(m, c, location);
  for(std::size_t v = 0; v < n; ++v) {
    if(std::isinf(d[v]) != std::isinf(reference[v])) failure(c, "reachability differs from SMSP", v, d[v], reference[v]);
    if(!std::isinf(d[v]) && std::abs(d[v] - reference[v]) > 1e-9 * (extent + 1)) failure(c, "differs from SMSP", v, d[v], reference[v]);
  }
  return 0;
}
