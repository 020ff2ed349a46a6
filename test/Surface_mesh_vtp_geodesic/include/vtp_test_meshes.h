// Shared helpers of the Surface_mesh_vtp_geodesic tests: mesh loading, the
// Surface_mesh_shortest_path oracle, an edge-graph Dijkstra upper bound, the
// bounding-box diagonal and a distance comparison that reports the worst
// vertices.

#ifndef SMVG_TEST_VTP_TEST_MESHES_H
#define SMVG_TEST_VTP_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef SMVG_CGAL_MESHES_DIR
#error "SMVG_CGAL_MESHES_DIR must be defined by the build"
#endif

namespace vtp_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

inline const double inf = std::numeric_limits<double>::infinity();

inline std::string cgal_mesh_path(const std::string& name)
{
  return std::string(SMVG_CGAL_MESHES_DIR) + "/" + name;
}

enum class Load_status { ok, unreadable, empty, not_triangle, not_polygon_mesh };

inline const char* to_string(Load_status s)
{
  switch(s) {
    case Load_status::ok: return "ok";
    case Load_status::unreadable: return "unreadable";
    case Load_status::empty: return "empty";
    case Load_status::not_triangle: return "has non-triangle faces";
    case Load_status::not_polygon_mesh: return "soup is not a polygon mesh";
  }
  return "?";
}

/// Reads `path` as a polygon soup and converts it with
/// `polygon_soup_to_polygon_mesh` (which never welds duplicate points).
/// Meshes with a non-triangle face are refused (`not_triangle`).  A soup that
/// is not a valid polygon mesh (non-manifold edge, inconsistent orientation)
/// is refused as well unless `allow_orient`, in which case it first goes
/// through `orient_polygon_soup` (which may duplicate points).
template <class PolygonMesh>
Load_status load_triangle_mesh(const std::string& path, PolygonMesh& pm, bool allow_orient = false)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons)) return Load_status::unreadable;
  if(points.empty() || polygons.empty()) return Load_status::empty;
  for(const auto& p : polygons)
    if(p.size() != 3) return Load_status::not_triangle;
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) {
    if(!allow_orient) return Load_status::not_polygon_mesh;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
      return Load_status::not_polygon_mesh;
  }
  clear(pm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, pm);
  return Load_status::ok;
}

/// Loads a mesh of CGAL's data set once per process (the meshes are shared
/// between the tests of a binary).  Returns nullptr if it cannot be used;
/// `status` tells why.
inline std::shared_ptr<const Mesh> cached_cgal_mesh(const std::string& name, Load_status* status = nullptr,
                                                    bool allow_orient = true)
{
  static std::map<std::string, std::pair<Load_status, std::shared_ptr<const Mesh> > > cache;
  auto it = cache.find(name);
  if(it == cache.end()) {
    auto m = std::make_shared<Mesh>();
    const Load_status s = load_triangle_mesh(cgal_mesh_path(name), *m, allow_orient);
    it = cache.emplace(name, std::make_pair(s, s == Load_status::ok ? std::shared_ptr<const Mesh>(m)
                                                                     : std::shared_ptr<const Mesh>())).first;
  }
  if(status) *status = it->second.first;
  return it->second.second;
}

/// Length of the diagonal of the bounding box of all vertex points.
template <class PolygonMesh>
double bbox_diagonal(const PolygonMesh& pm)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(pm)) b += get(CGAL::vertex_point, pm, v).bbox();
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// `true` if no face is incident to `v`.
template <class PolygonMesh>
bool is_isolated_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm)
{
  const auto h = halfedge(v, pm);
  if(h == boost::graph_traits<PolygonMesh>::null_halfedge()) return true;
  for(auto hh : CGAL::halfedges_around_target(h, pm))
    if(!is_border(hh, pm)) return false;
  return true;
}

/// The vertex with index 0 if it is not isolated, else the first non-isolated one.
inline vertex_descriptor first_non_isolated_vertex(const Mesh& m)
{
  for(vertex_descriptor v : vertices(m))
    if(!is_isolated_vertex(v, m)) return v;
  return Mesh::null_vertex();
}

/// `count` distinct pseudo-random non-isolated vertices (fixed seed), none equal to `exclude`.
inline std::vector<vertex_descriptor> pseudo_random_vertices(const Mesh& m, std::size_t count,
                                                             vertex_descriptor exclude, unsigned seed)
{
  std::vector<vertex_descriptor> candidates;
  for(vertex_descriptor v : vertices(m))
    if(v != exclude && !is_isolated_vertex(v, m)) candidates.push_back(v);
  std::mt19937 rng(seed);
  std::vector<vertex_descriptor> out;
  while(out.size() < count && !candidates.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
    const std::size_t i = pick(rng);
    out.push_back(candidates[i]);
    candidates.erase(candidates.begin() + i);
  }
  return out;
}

/// Distances of the package, indexed by vertex position in `vertices(pm)`.
template <class PolygonMesh, class VertexRange>
std::vector<double> vtp_distances(const PolygonMesh& pm, const VertexRange& sources)
{
  CGAL::Surface_mesh_vtp_geodesic<PolygonMesh> geodesic(pm);
  geodesic.add_sources(sources);
  geodesic.propagate();
  std::vector<double> d;
  d.reserve(num_vertices(pm));
  for(auto v : vertices(pm)) d.push_back(CGAL::to_double(geodesic.distance(v)));
  return d;
}

inline std::vector<double> vtp_distances(const Mesh& m, vertex_descriptor s)
{
  return vtp_distances(m, std::vector<vertex_descriptor>(1, s));
}

/// The oracle: CGAL's Surface_mesh_shortest_path from one source vertex of a
/// Surface_mesh.  Unreachable and isolated vertices get +infinity.  Defined in
/// smsp_oracle.cpp (a translation unit of its own: SMSP is slow to compile).
std::vector<double> smsp_distances(const Mesh& m, vertex_descriptor source);

/// The same with Exact_predicates_exact_constructions_kernel: slow, for the
/// small meshes where SMSP with Epick is known to be wrong (oblong.off).
std::vector<double> smsp_exact_kernel_distances(const Mesh& m, vertex_descriptor source);

/// A point of a face, as Polygon_mesh_processing and both packages take it.
typedef std::pair<Mesh::Face_index, std::array<double, 3> > Location;

/// Surface_mesh_shortest_path from vertex and surface-point sources: the
/// distances at every vertex, at `queries`, and the lengths of its own
/// shortest paths to `queries` (to check it against itself).
struct Smsp_answers
{
  std::vector<double> vertex_distance;
  std::vector<double> query_distance;
};
Smsp_answers smsp_answers(const Mesh& m, const std::vector<vertex_descriptor>& vertex_sources,
                          const std::vector<Location>& point_sources, const std::vector<Location>& queries);

/// What CGAL's example shortest_paths.cpp computes with Surface_mesh_shortest_path
/// from one source point: for every vertex, its distance (+infinity where SMSP
/// says -1) and the points of its shortest path.
struct Smsp_paths
{
  std::vector<double> distance;
  std::vector<std::vector<Point_3> > path;
};
Smsp_paths smsp_paths_to_every_vertex(const Mesh& m, const Location& source);

/// One call of a shortest path visitor: a crossing of halfedge h at t, a vertex, or a face location.
struct Path_event
{
  enum Kind { edge, vertex, face } kind;
  std::size_t index;            // halfedge, vertex or face
  std::array<double, 3> value;  // t (value[0]) or barycentric coordinates
};
/// SMSP's shortest_path_sequence_to_source_points() from `query` to `source`.
std::vector<Path_event> smsp_sequence(const Mesh& m, const Location& source, const Location& query);

/// Surface_mesh_shortest_path::locate() of points and rays, with an AABB tree.
std::vector<Location> smsp_locate(const Mesh& m, const std::vector<Point_3>& points, const std::vector<K::Ray_3>& rays);

/// Dijkstra along the edges: an upper bound of the geodesic distance.
template <class PolygonMesh>
std::vector<double> dijkstra_distances(const PolygonMesh& pm,
                                       const std::vector<std::size_t>& sources)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> vs(vertices(pm).begin(),
                                                                                vertices(pm).end());
  std::map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, std::size_t> index;
  for(std::size_t i = 0; i < vs.size(); ++i) index[vs[i]] = i;
  std::vector<std::vector<std::pair<std::size_t, double> > > adj(vs.size());
  for(auto e : edges(pm)) {
    const auto h = halfedge(e, pm);
    const std::size_t a = index[source(h, pm)], b = index[target(h, pm)];
    const double l = std::sqrt(CGAL::to_double(
      CGAL::squared_distance(get(CGAL::vertex_point, pm, vs[a]), get(CGAL::vertex_point, pm, vs[b]))));
    adj[a].emplace_back(b, l);
    adj[b].emplace_back(a, l);
  }
  std::vector<double> d(vs.size(), inf);
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > q;
  for(std::size_t s : sources) { d[s] = 0; q.emplace(0., s); }
  while(!q.empty()) {
    const Item it = q.top();
    q.pop();
    if(it.first > d[it.second]) continue;
    for(const auto& n : adj[it.second])
      if(it.first + n.second < d[n.first]) {
        d[n.first] = it.first + n.second;
        q.emplace(d[n.first], n.first);
      }
  }
  return d;
}

/// For an oracle known to be too long at some vertices (SMSP on oblong.off
/// and blade.off): `d` must never be longer than `ref` + tol, and reach the
/// same vertices.  Counts where `ref` is longer, and by how much (relative).
inline ::testing::AssertionResult not_longer_than(const std::vector<double>& d, const std::vector<double>& ref,
                                                  double tol, std::size_t& ref_longer, double& worst_relative)
{
  ref_longer = 0;
  worst_relative = 0;
  if(d.size() != ref.size()) return ::testing::AssertionFailure() << "size " << d.size() << " vs " << ref.size();
  for(std::size_t i = 0; i < d.size(); ++i) {
    if(std::isinf(d[i]) != std::isinf(ref[i]))
      return ::testing::AssertionFailure() << "vertex " << i << ": reachability differs (" << d[i] << " vs " << ref[i] << ")";
    if(std::isinf(d[i])) continue;
    if(d[i] > ref[i] + tol)
      return ::testing::AssertionFailure() << "vertex " << i << ": " << std::setprecision(17) << d[i]
                                           << " is longer than the oracle's " << ref[i];
    if(ref[i] - d[i] > tol) {
      ++ref_longer;
      worst_relative = std::max(worst_relative, (ref[i] - d[i]) / ref[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

/// Compares `d` to `ref` vertex by vertex: |d - ref| <= tol, infinity must
/// match infinity.  On failure reports how many vertices differ and the worst
/// ones with their values.
inline ::testing::AssertionResult distances_match(const std::vector<double>& d, const std::vector<double>& ref,
                                                  double tol, const char* ref_name = "reference")
{
  if(d.size() != ref.size())
    return ::testing::AssertionFailure() << "size " << d.size() << " vs " << ref.size();
  std::vector<std::pair<double, std::size_t> > bad;
  for(std::size_t i = 0; i < d.size(); ++i) {
    const bool ok = (std::isinf(ref[i]) || std::isinf(d[i])) ? (d[i] == ref[i])
                                                             : (std::abs(d[i] - ref[i]) <= tol);
    if(!ok || std::isnan(d[i]))
      bad.emplace_back(std::isinf(ref[i]) || std::isinf(d[i]) || std::isnan(d[i]) ? inf
                                                                                  : std::abs(d[i] - ref[i]), i);
  }
  if(bad.empty()) return ::testing::AssertionSuccess();
  std::sort(bad.begin(), bad.end(), std::greater<>());
  ::testing::AssertionResult r = ::testing::AssertionFailure();
  r << bad.size() << " of " << d.size() << " vertices differ from " << ref_name << " by more than " << tol
    << "; worst:";
  for(std::size_t k = 0; k < std::min<std::size_t>(8, bad.size()); ++k) {
    const std::size_t i = bad[k].second;
    r << "\n  vertex " << i << ": got " << std::setprecision(17) << d[i] << ", " << ref_name << " " << ref[i]
      << " (diff " << bad[k].first << ")";
  }
  return r;
}

/// Checks, for one source set, the invariants of a geodesic distance:
/// Euclidean distance - tol <= d <= Dijkstra + tol at every vertex, d = 0 at
/// the sources, and the 1-Lipschitz property along every edge.
template <class PolygonMesh>
::testing::AssertionResult check_geodesic_invariants(const PolygonMesh& pm, const std::vector<std::size_t>& sources,
                                                     const std::vector<double>& d, double tol)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> vs(vertices(pm).begin(),
                                                                                vertices(pm).end());
  const std::vector<double> dij = dijkstra_distances(pm, sources);
  std::ostringstream err;
  err << std::setprecision(17);
  std::size_t failures = 0;
  auto report = [&](const std::string& what) {
    if(++failures <= 8) err << "\n  " << what;
  };
  for(std::size_t s : sources)
    if(d[s] != 0) report("source " + std::to_string(s) + " has distance " + std::to_string(d[s]));
  for(std::size_t i = 0; i < vs.size(); ++i) {
    if(std::isnan(d[i])) { report("vertex " + std::to_string(i) + " is NaN"); continue; }
    if(std::isinf(dij[i]) != std::isinf(d[i])) {
      std::ostringstream o;
      o << "vertex " << i << ": reachability differs (got " << d[i] << ", Dijkstra " << dij[i] << ")";
      report(o.str());
      continue;
    }
    if(std::isinf(d[i])) continue;
    double euclid = inf;
    for(std::size_t s : sources)
      euclid = std::min(euclid, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                  get(CGAL::vertex_point, pm, vs[s]), get(CGAL::vertex_point, pm, vs[i])))));
    if(d[i] < euclid - tol) {
      std::ostringstream o;
      o << "vertex " << i << ": " << d[i] << " < Euclidean " << euclid;
      report(o.str());
    }
    if(d[i] > dij[i] + tol) {
      std::ostringstream o;
      o << "vertex " << i << ": " << d[i] << " > Dijkstra " << dij[i];
      report(o.str());
    }
  }
  std::map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, std::size_t> index;
  for(std::size_t i = 0; i < vs.size(); ++i) index[vs[i]] = i;
  for(auto e : edges(pm)) {
    const auto h = halfedge(e, pm);
    const std::size_t a = index[source(h, pm)], b = index[target(h, pm)];
    if(std::isinf(d[a]) || std::isinf(d[b])) {
      if(d[a] != d[b]) report("edge " + std::to_string(a) + "-" + std::to_string(b) + " joins finite and infinite");
      continue;
    }
    const double l = std::sqrt(CGAL::to_double(
      CGAL::squared_distance(get(CGAL::vertex_point, pm, vs[a]), get(CGAL::vertex_point, pm, vs[b]))));
    if(std::abs(d[a] - d[b]) > l + tol) {
      std::ostringstream o;
      o << "edge " << a << "-" << b << ": |" << d[a] << " - " << d[b] << "| > length " << l;
      report(o.str());
    }
  }
  if(failures == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failures << " invariant violations:" << err.str();
}

/// The length of a polyline (a traced shortest path).
inline double polyline_length(const std::vector<Point_3>& p)
{
  double l = 0;
  for(std::size_t i = 1; i < p.size(); ++i) l += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
  return l;
}

/// The distance of every vertex, in the order of `vertices(m)`.
template <class Geodesic>
std::vector<double> vertex_distances(const Geodesic& g, const Mesh& m)
{
  std::vector<double> d;
  for(vertex_descriptor v : vertices(m)) d.push_back(CGAL::to_double(g.distance(v)));
  return d;
}

/// `count` points of random faces at random barycentric coordinates (fixed seed).
inline std::vector<Location> random_locations(const Mesh& m, std::size_t count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> face(0, num_faces(m) - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Location> out;
  while(out.size() < count) {
    double u = unit(rng), v = unit(rng);
    if(u > v) std::swap(u, v);
    out.push_back(Location(Mesh::Face_index(static_cast<Mesh::size_type>(face(rng))), {{u, v - u, 1 - v}}));
  }
  return out;
}

/// Checks the shortest path from `query` (a vertex or a face location) as the
/// visitor reports it: every two consecutive events (the query, edge
/// crossings, vertices, the source) lie on a common face, so the path is a
/// polyline on the surface, and its length equals the distance at the
/// query.  Such a path proves the distance is not too short.
template <class Geodesic, class Query>
::testing::AssertionResult path_is_on_the_surface(const Geodesic& g, const Mesh& m, const Query& query, double tol)
{
  typedef Mesh::Face_index Face;
  typedef Mesh::Halfedge_index Halfedge;
  struct Event { Point_3 point; std::vector<Face> faces; double distance; };  // distance: NaN on edges
  struct Recorder
  {
    const Geodesic& g;
    const Mesh& m;
    std::vector<Event> events;
    void operator()(Halfedge h, double t)
    {
      Event e{g.point(h, t), {face(h, m)}, std::numeric_limits<double>::quiet_NaN()};
      if(!is_border(opposite(h, m), m)) e.faces.push_back(face(opposite(h, m), m));
      events.push_back(e);
    }
    void operator()(vertex_descriptor v)
    {
      Event e{m.point(v), {}, CGAL::to_double(g.distance(v))};
      for(Face f : faces_around_target(halfedge(v, m), m)) if(f != Mesh::null_face()) e.faces.push_back(f);
      events.push_back(e);
    }
    void operator()(Face f, const std::array<double, 3>& b)
    {
      Event e{g.point(f, b), {f}, CGAL::to_double(g.distance(typename Geodesic::Face_location(f, b)))};
      // On an edge or at a vertex, the point also lies on the faces around.
      Halfedge h = halfedge(f, m);
      for(int k = 0; k < 3; ++k, h = next(h, m)) {
        const double at_target = b[(k + 1) % 3], other = b[(k + 2) % 3];
        if(other == 0 && !is_border(opposite(h, m), m)) e.faces.push_back(face(opposite(h, m), m));
        if(at_target == 1)
          for(Face g2 : faces_around_target(h, m)) if(g2 != Mesh::null_face()) e.faces.push_back(g2);
      }
      events.push_back(e);
    }
  } r{g, m, {}};
  g.shortest_path_sequence_to_source_points(query, r);
  const double d = CGAL::to_double(g.distance(query));
  if(std::isinf(d)) {
    if(!r.events.empty()) return ::testing::AssertionFailure() << "a path to an unreachable point";
    return ::testing::AssertionSuccess();
  }
  if(r.events.empty()) return ::testing::AssertionFailure() << "no path, distance " << d;
  double length = 0;
  for(std::size_t i = 1; i < r.events.size(); ++i) {
    const Event& a = r.events[i - 1];
    const Event& b = r.events[i];
    bool common = false;
    for(Face f : a.faces) common = common || std::find(b.faces.begin(), b.faces.end(), f) != b.faces.end();
    if(!common) return ::testing::AssertionFailure() << "events " << i - 1 << " and " << i << " share no face";
    length += std::sqrt(CGAL::squared_distance(a.point, b.point));
  }
  if(!(std::abs(length - d) <= tol))
    return ::testing::AssertionFailure() << std::setprecision(17) << "path length " << length << ", distance " << d;
  if(!(r.events.back().distance == 0))
    return ::testing::AssertionFailure() << "the path ends at distance " << r.events.back().distance << ", not at a source";
  return ::testing::AssertionSuccess();
}

/// Replaces characters that gtest does not accept in parameter names.
inline std::string sanitize_test_name(const std::string& s)
{
  std::string out;
  for(char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out;
}

} // namespace vtp_test

#endif // SMVG_TEST_VTP_TEST_MESHES_H
