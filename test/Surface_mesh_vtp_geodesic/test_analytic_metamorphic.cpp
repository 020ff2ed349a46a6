// Analytic cases (flat grids, regular tetrahedron, cube) and metamorphic
// relations (scaling, rigid motion, subdivision, other mesh types and
// kernels, several sources, reuse of the object), plus the API contract:
// infinity for unreachable vertices, exceptions.

// The package's headers come first on purpose: its graph functions must be
// found for Polyhedron_3 whatever the include order (a regression once).
#include "vtp_test_meshes.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <chrono>
#include <iostream>
#include <stdexcept>

using namespace vtp_test;

namespace {

const double rel_tol = 1e-12;

double euclid(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

std::shared_ptr<const Mesh> cgal_mesh(const std::string& name)
{
  Load_status status;
  std::shared_ptr<const Mesh> m = cached_cgal_mesh(name, &status);
  EXPECT_TRUE(m) << name << ": " << to_string(status);
  return m;
}

vertex_descriptor vd(std::size_t i) { return vertex_descriptor(static_cast<Mesh::size_type>(i)); }

// ---------------------------------------------------------------------------
// Flat jittered grid

struct Grid
{
  Mesh mesh;
  std::vector<std::vector<vertex_descriptor> > v;   // v[i][j]
  double h = 0;
};

// n x n vertices on [0,1]^2 (z = 0), interior vertices jittered by up to 0.15 h per coordinate
// (deterministic), each cell cut along a diagonal that alternates.  If
// `hole_lo < hole_hi`, the faces whose centroid lies in the square
// [hole_lo, hole_hi]^2 are left out.
Grid make_grid(int n, double hole_lo = 0, double hole_hi = 0)
{
  Grid g;
  g.h = 1.0 / (n - 1);
  std::mt19937 rng(12345u);
  std::uniform_real_distribution<double> jitter(-0.15 * g.h, 0.15 * g.h);
  std::vector<std::vector<Point_3> > p(n, std::vector<Point_3>(n));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      double x = i * g.h, y = j * g.h;
      const double jx = jitter(rng), jy = jitter(rng);
      if(i > 0 && i < n - 1 && j > 0 && j < n - 1) { x += jx; y += jy; }
      p[i][j] = Point_3(x, y, 0);
    }
  std::vector<std::vector<bool> > used(n, std::vector<bool>(n, false));
  std::vector<std::array<std::pair<int, int>, 3> > tris;
  for(int i = 0; i + 1 < n; ++i)
    for(int j = 0; j + 1 < n; ++j) {
      std::array<std::pair<int, int>, 3> t1, t2;
      if((i + j) % 2 == 0) {
        t1 = {{{i, j}, {i + 1, j}, {i + 1, j + 1}}};
        t2 = {{{i, j}, {i + 1, j + 1}, {i, j + 1}}};
      } else {
        t1 = {{{i, j}, {i + 1, j}, {i, j + 1}}};
        t2 = {{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      }
      for(const auto& t : {t1, t2}) {
        double cx = 0, cy = 0;
        for(const auto& c : t) { cx += p[c.first][c.second].x() / 3; cy += p[c.first][c.second].y() / 3; }
        if(hole_lo < hole_hi && cx > hole_lo && cx < hole_hi && cy > hole_lo && cy < hole_hi) continue;
        tris.push_back(t);
        for(const auto& c : t) used[c.first][c.second] = true;
      }
    }
  g.v.assign(n, std::vector<vertex_descriptor>(n, Mesh::null_vertex()));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      if(used[i][j]) g.v[i][j] = g.mesh.add_vertex(p[i][j]);
  for(const auto& t : tris) {
    const auto f = g.mesh.add_face(g.v[t[0].first][t[0].second], g.v[t[1].first][t[1].second],
                                   g.v[t[2].first][t[2].second]);
    EXPECT_NE(f, Mesh::null_face());
  }
  return g;
}

// Every face of the planar grid is counterclockwise (no fold-over from the jitter).
void expect_all_faces_counterclockwise(const Grid& g)
{
  for(auto f : faces(g.mesh)) {
    std::vector<Point_3> p;
    for(auto v : vertices_around_face(halfedge(f, g.mesh), g.mesh)) p.push_back(g.mesh.point(v));
    const double area2 = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) - (p[1].y() - p[0].y()) * (p[2].x() - p[0].x());
    EXPECT_GT(area2, 0.1 * g.h * g.h) << "face " << std::size_t(f);
  }
}

TEST(Flat_grid, distance_is_euclidean_distance)
{
  const Grid g = make_grid(30);
  ASSERT_EQ(num_vertices(g.mesh), 900u);
  ASSERT_EQ(num_faces(g.mesh), 2u * 29 * 29);
  expect_all_faces_counterclockwise(g);
  const double tol = rel_tol * bbox_diagonal(g.mesh);
  for(vertex_descriptor s : {g.v[0][0], g.v[15][14], g.v[29][3], g.v[7][22]}) {
    SCOPED_TRACE("source " + std::to_string(std::size_t(s)));
    const std::vector<double> d = vtp_distances(g.mesh, s);
    std::vector<double> ref;
    for(vertex_descriptor v : vertices(g.mesh)) ref.push_back(euclid(g.mesh.point(s), g.mesh.point(v)));
    // Sanity check of the test itself: the oracle agrees with the Euclidean distance.
    EXPECT_TRUE(distances_match(smsp_distances(g.mesh, s), ref, tol, "Euclidean (checking SMSP)"));
    EXPECT_TRUE(distances_match(d, ref, tol, "Euclidean"));
  }
}

TEST(Flat_grid, tilted_in_space_distance_is_euclidean_distance)
{
  // The same grid on a plane in general position (rotation + translation).
  Grid g = make_grid(30);
  expect_all_faces_counterclockwise(g);
  const Vector_3 u = Vector_3(1, 2, 2) / 3.0, w = Vector_3(2, 1, -2) / 3.0;   // orthonormal
  const Vector_3 t(3.5, -1.25, 7.0);
  for(vertex_descriptor v : vertices(g.mesh)) {
    const Point_3 p = g.mesh.point(v);
    g.mesh.point(v) = CGAL::ORIGIN + t + p.x() * u + p.y() * w;
  }
  const double tol = rel_tol * bbox_diagonal(g.mesh);
  const vertex_descriptor s = g.v[11][17];
  const std::vector<double> d = vtp_distances(g.mesh, s);
  std::vector<double> ref;
  for(vertex_descriptor v : vertices(g.mesh)) ref.push_back(euclid(g.mesh.point(s), g.mesh.point(v)));
  EXPECT_TRUE(distances_match(d, ref, tol, "Euclidean"));
}

// Does the segment ab (in the xy plane) meet the box [lo, hi]?  (slab test)
bool segment_meets_box(double ax, double ay, double bx, double by, double lox, double loy, double hix, double hiy)
{
  double t0 = 0, t1 = 1;
  const double a[2] = {ax, ay}, dir[2] = {bx - ax, by - ay}, lo[2] = {lox, loy}, hi[2] = {hix, hiy};
  for(int k = 0; k < 2; ++k) {
    if(dir[k] == 0) {
      if(a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / dir[k], tb = (hi[k] - a[k]) / dir[k];
    if(ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if(t0 > t1) return false;
  }
  return true;
}

TEST(Flat_grid, with_a_hole)
{
  const Grid g = make_grid(30, 0.35, 0.65);
  ASSERT_LT(num_faces(g.mesh), 2u * 29 * 29);
  expect_all_faces_counterclockwise(g);
  const double tol = rel_tol * bbox_diagonal(g.mesh);
  // Bounding box of the removed region: every vertex of a removed face.
  const Grid full = make_grid(30);
  double lox = 1, loy = 1, hix = 0, hiy = 0;
  {
    // A face is missing iff its centroid is in the square: recompute from the full grid.
    for(auto f : faces(full.mesh)) {
      double cx = 0, cy = 0;
      for(auto v : vertices_around_face(halfedge(f, full.mesh), full.mesh)) {
        cx += full.mesh.point(v).x() / 3;
        cy += full.mesh.point(v).y() / 3;
      }
      if(cx > 0.35 && cx < 0.65 && cy > 0.35 && cy < 0.65)
        for(auto v : vertices_around_face(halfedge(f, full.mesh), full.mesh)) {
          lox = std::min(lox, full.mesh.point(v).x());
          loy = std::min(loy, full.mesh.point(v).y());
          hix = std::max(hix, full.mesh.point(v).x());
          hiy = std::max(hiy, full.mesh.point(v).y());
        }
    }
  }
  ASSERT_LT(lox, hix);
  const double margin = 1e-9;
  for(vertex_descriptor s : {g.v[0][0], g.v[29][10], g.v[5][15]}) {
    SCOPED_TRACE("source " + std::to_string(std::size_t(s)));
    const std::vector<double> d = vtp_distances(g.mesh, s);
    const Point_3 ps = g.mesh.point(s);
    std::size_t visible = 0, shadowed_longer = 0;
    for(vertex_descriptor v : vertices(g.mesh)) {
      const Point_3 pv = g.mesh.point(v);
      const double e = euclid(ps, pv), dv = d[std::size_t(v)];
      ASSERT_FALSE(std::isinf(dv)) << "vertex " << std::size_t(v);
      EXPECT_GE(dv, e - tol) << "vertex " << std::size_t(v);
      if(!segment_meets_box(ps.x(), ps.y(), pv.x(), pv.y(), lox - margin, loy - margin, hix + margin, hiy + margin)) {
        ++visible;
        EXPECT_NEAR(dv, e, tol) << "vertex " << std::size_t(v) << " sees the source";
      } else if(dv > e + 1e-3) {
        ++shadowed_longer;
      }
    }
    EXPECT_GT(visible, 300u);
    EXPECT_GT(shadowed_longer, 0u) << "the hole should lengthen some paths";
    EXPECT_TRUE(check_geodesic_invariants(g.mesh, std::vector<std::size_t>(1, std::size_t(s)), d, tol));
  }
}

// ---------------------------------------------------------------------------
// Closed-form polyhedra

TEST(Analytic, regular_tetrahedron_vertex_distances_are_edge_length)
{
  Mesh m;
  const vertex_descriptor a = m.add_vertex(Point_3(1, 1, 1)), b = m.add_vertex(Point_3(1, -1, -1)),
                          c = m.add_vertex(Point_3(-1, 1, -1)), d = m.add_vertex(Point_3(-1, -1, 1));
  m.add_face(a, b, c);
  m.add_face(a, d, b);
  m.add_face(a, c, d);
  m.add_face(b, d, c);
  ASSERT_TRUE(CGAL::is_closed(m));
  const double edge = std::sqrt(8.0), tol = rel_tol * bbox_diagonal(m);
  for(vertex_descriptor s : vertices(m)) {
    const std::vector<double> dist = vtp_distances(m, s);
    for(vertex_descriptor v : vertices(m))
      EXPECT_NEAR(dist[std::size_t(v)], v == s ? 0. : edge, tol) << "from " << std::size_t(s) << " to " << std::size_t(v);
  }
}

TEST(Analytic, unit_cube_of_12_triangles)
{
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(int i = 0; i < 8; ++i) v.push_back(m.add_vertex(Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
  // Outward-oriented quads split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads) {
    ASSERT_NE(m.add_face(v[q[0]], v[q[1]], v[q[2]]), Mesh::null_face());
    ASSERT_NE(m.add_face(v[q[0]], v[q[2]], v[q[3]]), Mesh::null_face());
  }
  ASSERT_TRUE(CGAL::is_closed(m));
  ASSERT_EQ(num_faces(m), 12u);
  const double tol = rel_tol * bbox_diagonal(m);
  for(int s = 0; s < 8; ++s) {
    const std::vector<double> d = vtp_distances(m, v[s]);
    for(int t = 0; t < 8; ++t) {
      const int differing = __builtin_popcount(unsigned(s ^ t));
      const double expected = differing == 0 ? 0. : differing == 1 ? 1. : differing == 2 ? std::sqrt(2.) : std::sqrt(5.);
      EXPECT_NEAR(d[std::size_t(v[t])], expected, tol) << "corner " << s << " to corner " << t;
    }
  }
}

// ---------------------------------------------------------------------------
// Metamorphic relations on real meshes

TEST(Metamorphic, uniform_scale_by_1000)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Mesh scaled = *m;
  for(vertex_descriptor v : vertices(scaled))
    scaled.point(v) = CGAL::ORIGIN + 1000.0 * (scaled.point(v) - CGAL::ORIGIN);
  for(std::size_t s : {std::size_t(0), std::size_t(1234)}) {
    const std::vector<double> d = vtp_distances(*m, vd(s)), ds = vtp_distances(scaled, vd(s));
    for(std::size_t i = 0; i < d.size(); ++i)
      EXPECT_NEAR(ds[i], 1000 * d[i], rel_tol * 1000 * d[i]) << "source " << s << ", vertex " << i;
  }
}

TEST(Metamorphic, rigid_motion)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant-with-holes.off");
  ASSERT_TRUE(m);
  const double tol = rel_tol * bbox_diagonal(*m);
  // Rotation by a unit quaternion, then a translation.
  const double qw = 0.8, qx = 0.2, qy = -0.4, qz = 0.4;   // 0.64 + 0.04 + 0.16 + 0.16 = 1
  const double r[3][3] = {{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)},
                          {2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)},
                          {2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)}};
  Mesh moved = *m;
  for(vertex_descriptor v : vertices(moved)) {
    const Point_3 p = moved.point(v);
    moved.point(v) = Point_3(r[0][0] * p.x() + r[0][1] * p.y() + r[0][2] * p.z() + 12.5,
                             r[1][0] * p.x() + r[1][1] * p.y() + r[1][2] * p.z() - 3.25,
                             r[2][0] * p.x() + r[2][1] * p.y() + r[2][2] * p.z() + 0.75);
  }
  for(std::size_t s : {std::size_t(0), std::size_t(2000)}) {
    SCOPED_TRACE("source " + std::to_string(s));
    EXPECT_TRUE(distances_match(vtp_distances(moved, vd(s)), vtp_distances(*m, vd(s)), tol, "original"));
  }
}

// 1-to-4 midpoint subdivision: same surface, the old vertices keep their
// indices (they are added first, in order).
Mesh midpoint_subdivision(const Mesh& m)
{
  Mesh out;
  for(vertex_descriptor v : vertices(m)) out.add_vertex(m.point(v));
  std::map<Mesh::Edge_index, vertex_descriptor> mid;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    mid[e] = out.add_vertex(CGAL::midpoint(m.point(source(h, m)), m.point(target(h, m))));
  }
  for(auto f : faces(m)) {
    const auto h0 = halfedge(f, m), h1 = next(h0, m), h2 = next(h1, m);
    const vertex_descriptor a = source(h0, m), b = source(h1, m), c = source(h2, m);
    const vertex_descriptor ab = mid[edge(h0, m)], bc = mid[edge(h1, m)], ca = mid[edge(h2, m)];
    EXPECT_NE(out.add_face(a, ab, ca), Mesh::null_face());
    EXPECT_NE(out.add_face(ab, b, bc), Mesh::null_face());
    EXPECT_NE(out.add_face(ca, bc, c), Mesh::null_face());
    EXPECT_NE(out.add_face(ab, bc, ca), Mesh::null_face());
  }
  return out;
}

TEST(Metamorphic, midpoint_subdivision_keeps_old_vertex_distances)
{
  for(const std::string name : {"elephant.off", "elephant-with-holes.off"}) {
    SCOPED_TRACE(name);
    std::shared_ptr<const Mesh> m = cgal_mesh(name);
    ASSERT_TRUE(m);
    const Mesh fine = midpoint_subdivision(*m);
    ASSERT_EQ(num_faces(fine), 4 * num_faces(*m));
    ASSERT_EQ(num_vertices(fine), num_vertices(*m) + num_edges(*m));
    const double tol = rel_tol * bbox_diagonal(*m);
    for(std::size_t s : {std::size_t(0), std::size_t(777)}) {
      SCOPED_TRACE("source " + std::to_string(s));
      const std::vector<double> d = vtp_distances(*m, vd(s));
      std::vector<double> df = vtp_distances(fine, vd(s));
      df.resize(d.size());   // the old vertices come first
      EXPECT_TRUE(distances_match(df, d, tol, "coarse mesh"));
    }
  }
}

// d(a, b) = d(b, a): the two propagations reach the same shortest path from
// opposite ends, through different windows, unfoldings and pruning
// decisions, so a wrong pruning on either side shows as an asymmetry (of the
// order of an edge's length or of the error it causes, far above 1e-14).
// Each run computes the path's length to a few units of rounding (the
// comparison with SMSP measures about 1e-15 of the diagonal): 1e-14 of the
// distance leaves room for that on both sides and for unfoldings many faces
// deep, and no more.
TEST(Metamorphic, distances_are_symmetric)
{
  const double symmetry_tol = 1e-14;   // relative to d(a, b)
  // A closed mesh with saddles, one with boundaries, a symmetric one (exact ties).
  for(const std::string name : {"elephant.off", "elephant-with-holes.off", "geosphere.off"}) {
    SCOPED_TRACE(name);
    std::shared_ptr<const Mesh> m = cgal_mesh(name);
    ASSERT_TRUE(m);
    const std::vector<vertex_descriptor> picked = pseudo_random_vertices(*m, 5, Mesh::null_vertex(), 2016);
    ASSERT_EQ(picked.size(), 5u);
    std::vector<std::vector<double> > from;   // from[i][v]: distance from picked[i] to v
    for(vertex_descriptor s : picked) from.push_back(vtp_distances(*m, s));
    double largest_asymmetry = 0;
    for(std::size_t i = 0; i < picked.size(); ++i)
      for(std::size_t j = i + 1; j < picked.size(); ++j) {
        const double ab = from[i][std::size_t(picked[j])], ba = from[j][std::size_t(picked[i])];
        ASSERT_TRUE(std::isfinite(ab) && ab > 0) << "vertices " << picked[i] << " and " << picked[j];
        EXPECT_NEAR(ab, ba, symmetry_tol * ab) << "d(" << picked[i] << ", " << picked[j] << ") = " << ab
                                               << ", d(" << picked[j] << ", " << picked[i] << ") = " << ba;
        largest_asymmetry = (std::max)(largest_asymmetry, std::abs(ab - ba) / ab);
      }
    std::cout << name << ": largest |d(a, b) - d(b, a)| / d(a, b) over 10 pairs: " << largest_asymmetry << "\n";
  }
}

// Copies `m` into another FaceGraph type / kernel through a polygon soup,
// keeping the vertex order.
template <class OutMesh>
void copy_through_soup(const Mesh& m, OutMesh& out)
{
  typedef typename boost::property_traits<typename boost::property_map<OutMesh, CGAL::vertex_point_t>::type>::value_type P;
  std::vector<P> points;
  for(vertex_descriptor v : vertices(m)) points.emplace_back(m.point(v).x(), m.point(v).y(), m.point(v).z());
  std::vector<std::vector<std::size_t> > polygons;
  for(auto f : faces(m)) {
    polygons.emplace_back();
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m)) polygons.back().push_back(std::size_t(v));
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out);
}

template <class OutMesh>
void expect_same_distances_on_copy(const std::string& name, const std::vector<std::size_t>& sources)
{
  std::shared_ptr<const Mesh> m = cgal_mesh(name);
  ASSERT_TRUE(m);
  OutMesh other;
  copy_through_soup(*m, other);
  ASSERT_EQ(num_vertices(other), num_vertices(*m));
  std::vector<typename boost::graph_traits<OutMesh>::vertex_descriptor> ov(vertices(other).begin(), vertices(other).end());
  for(std::size_t i = 0; i < ov.size(); ++i) {
    const auto p = get(CGAL::vertex_point, other, ov[i]);
    ASSERT_TRUE(p.x() == m->point(vd(i)).x() && p.y() == m->point(vd(i)).y() && p.z() == m->point(vd(i)).z())
      << "vertex order differs at " << i;
  }
  const double tol = rel_tol * bbox_diagonal(*m);
  for(std::size_t s : sources) {
    SCOPED_TRACE(name + ", source " + std::to_string(s));
    const std::vector<double> d = vtp_distances(*m, vd(s));
    const std::vector<double> d_other = vtp_distances(other, std::vector<typename boost::graph_traits<OutMesh>::vertex_descriptor>(1, ov[s]));
    EXPECT_TRUE(distances_match(d_other, d, tol, "Surface_mesh<Epick>"));
  }
}

TEST(Mesh_types, polyhedron_with_ids_matches_surface_mesh)
{
  typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron_with_id;
  expect_same_distances_on_copy<Polyhedron_with_id>("elephant-with-holes.off", {0, 1500});
  expect_same_distances_on_copy<Polyhedron_with_id>("b9_mesh.off", {0});
}

TEST(Mesh_types, plain_polyhedron_matches_surface_mesh)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  expect_same_distances_on_copy<Polyhedron>("elephant-with-holes.off", {0, 1500});
  expect_same_distances_on_copy<Polyhedron>("cow.off", {17});
}

TEST(Kernels, simple_cartesian_double_matches_epick)
{
  typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> SC_mesh;
  expect_same_distances_on_copy<SC_mesh>("elephant-with-holes.off", {0, 1500});
  expect_same_distances_on_copy<SC_mesh>("knot2.off", {3});
}

// ---------------------------------------------------------------------------
// API

TEST(Api, free_function_matches_class)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant-with-holes.off");
  ASSERT_TRUE(m);
  Mesh copy = *m;   // the free function writes into a property map of the mesh
  auto vdm = copy.add_property_map<vertex_descriptor, double>("v:smvg_distance", -1.).first;

  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(copy, vdm, vd(42));
  const std::vector<double> d = vtp_distances(*m, vd(42));
  for(vertex_descriptor v : vertices(copy)) EXPECT_EQ(vdm[v], d[std::size_t(v)]) << "vertex " << std::size_t(v);

  const std::vector<vertex_descriptor> sources = {vd(42), vd(1000), vd(2500)};
  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(copy, vdm, sources);
  const std::vector<double> dm = vtp_distances(*m, sources);
  for(vertex_descriptor v : vertices(copy)) EXPECT_EQ(vdm[v], dm[std::size_t(v)]) << "vertex " << std::size_t(v);

  // fill_vertex_distances agrees with distance().
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
  geodesic.add_sources(sources);
  geodesic.propagate();
  std::vector<float> as_float(num_vertices(*m), -1.f);
  geodesic.fill_vertex_distances(CGAL::make_property_map(as_float));
  for(vertex_descriptor v : vertices(*m)) {
    EXPECT_EQ(geodesic.distance(v), dm[std::size_t(v)]);
    EXPECT_EQ(as_float[std::size_t(v)], float(dm[std::size_t(v)]));
  }
}

TEST(Api, several_sources_give_the_minimum_of_single_sources)
{
  for(const std::string name : {"elephant.off", "b9_mesh.off", "elephant-with-holes.off"}) {
    SCOPED_TRACE(name);
    std::shared_ptr<const Mesh> m = cgal_mesh(name);
    ASSERT_TRUE(m);
    const double tol = rel_tol * bbox_diagonal(*m);
    const vertex_descriptor v0 = first_non_isolated_vertex(*m);
    std::vector<vertex_descriptor> sources = pseudo_random_vertices(*m, 3, v0, 99u);
    sources.push_back(v0);
    std::vector<double> expected(num_vertices(*m), inf);
    for(vertex_descriptor s : sources) {
      const std::vector<double> d = vtp_distances(*m, s);
      for(std::size_t i = 0; i < d.size(); ++i) expected[i] = std::min(expected[i], d[i]);
    }
    EXPECT_TRUE(distances_match(vtp_distances(*m, sources), expected, tol, "min of single sources"));
  }
}

TEST(Api, nearest_source_labels_agree_with_single_source_runs)
{
  for(const std::string name : {"elephant.off", "b9_mesh.off", "mushroom.off"}) {
    SCOPED_TRACE(name);
    std::shared_ptr<const Mesh> m = cgal_mesh(name);
    ASSERT_TRUE(m);
    const double diagonal = bbox_diagonal(*m);
    const vertex_descriptor v0 = first_non_isolated_vertex(*m);
    std::vector<vertex_descriptor> sources = pseudo_random_vertices(*m, 4, v0, 7u);
    sources.push_back(v0);
    std::vector<std::vector<double> > single;
    for(vertex_descriptor s : sources) single.push_back(vtp_distances(*m, s));

    CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
    geodesic.add_sources(sources);
    geodesic.propagate();
    std::size_t unique = 0;
    for(vertex_descriptor v : vertices(*m)) {
      const std::size_t i = std::size_t(v);
      std::vector<double> d;
      for(const std::vector<double>& s : single) d.push_back(s[i]);
      const std::size_t best = std::size_t(std::min_element(d.begin(), d.end()) - d.begin());
      const std::size_t label = geodesic.nearest_source(v);
      if(std::isinf(d[best])) { EXPECT_EQ(label, std::size_t(-1)) << "vertex " << i; continue; }
      ASSERT_LT(label, sources.size()) << "vertex " << i;
      // The reported source realises the reported distance.
      EXPECT_NEAR(d[label], geodesic.distance(v), rel_tol * diagonal) << "vertex " << i;
      std::vector<double> others(d);
      others.erase(others.begin() + best);
      if(*std::min_element(others.begin(), others.end()) - d[best] > 1e-9 * diagonal) {
        ++unique;
        EXPECT_EQ(label, best) << "vertex " << i;
      }
    }
    EXPECT_GT(unique, num_vertices(*m) / 2);
    for(std::size_t k = 0; k < sources.size(); ++k) EXPECT_EQ(geodesic.nearest_source(sources[k]), k);
  }
}

TEST(Api, reusing_the_object_gives_the_results_of_a_fresh_object)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant-with-holes.off");
  ASSERT_TRUE(m);
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
  const std::vector<std::vector<std::size_t> > runs = {{0}, {1500}, {0, 1500, 2200}, {0}, {2200}, {1500}};
  for(const auto& run : runs) {
    geodesic.clear_sources();
    EXPECT_FALSE(geodesic.is_up_to_date());
    std::vector<vertex_descriptor> sources;
    for(std::size_t s : run) {
      EXPECT_TRUE(geodesic.add_source(vd(s)));
      sources.push_back(vd(s));
    }
    EXPECT_FALSE(geodesic.add_source(vd(run.front()))) << "a source added twice";
    geodesic.propagate();
    EXPECT_TRUE(geodesic.is_up_to_date());
    const std::vector<double> fresh = vtp_distances(*m, sources);
    for(vertex_descriptor v : vertices(*m))
      ASSERT_EQ(geodesic.distance(v), fresh[std::size_t(v)]) << "run starting with " << run.front() << ", vertex " << std::size_t(v);
  }
  // remove_source: {0, 1500} minus 1500 is {0}.
  geodesic.clear_sources();
  geodesic.add_source(vd(0));
  geodesic.add_source(vd(1500));
  EXPECT_TRUE(geodesic.remove_source(vd(1500)));
  EXPECT_FALSE(geodesic.remove_source(vd(1500)));
  ASSERT_EQ(geodesic.sources().size(), 1u);
  geodesic.propagate();
  const std::vector<double> fresh = vtp_distances(*m, vd(0));
  for(vertex_descriptor v : vertices(*m)) ASSERT_EQ(geodesic.distance(v), fresh[std::size_t(v)]);
}

// Two disjoint tetrahedra and an isolated vertex.
Mesh two_tetrahedra_and_an_isolated_vertex()
{
  Mesh m;
  for(double shift : {0.0, 10.0}) {
    const vertex_descriptor a = m.add_vertex(Point_3(shift + 1, 1, 1)), b = m.add_vertex(Point_3(shift + 1, -1, -1)),
                            c = m.add_vertex(Point_3(shift - 1, 1, -1)), d = m.add_vertex(Point_3(shift - 1, -1, 1));
    m.add_face(a, b, c);
    m.add_face(a, d, b);
    m.add_face(a, c, d);
    m.add_face(b, d, c);
  }
  m.add_vertex(Point_3(5, 5, 5));   // vertex 8, isolated
  return m;
}

TEST(Api, unreachable_vertices_are_at_infinity)
{
  const Mesh m = two_tetrahedra_and_an_isolated_vertex();
  ASSERT_EQ(num_vertices(m), 9u);
  const double edge = std::sqrt(8.0), tol = rel_tol * bbox_diagonal(m);
  const std::vector<double> d = vtp_distances(m, vd(1));
  for(std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(d[i], i == 1 ? 0. : edge, tol) << "vertex " << i;
  for(std::size_t i = 4; i < 9; ++i) {
    EXPECT_TRUE(std::isinf(d[i]) && d[i] > 0) << "vertex " << i << ": " << d[i];
  }
  // Sources in both components: everything but the isolated vertex is reached.
  const std::vector<double> d2 = vtp_distances(m, std::vector<vertex_descriptor>{vd(0), vd(6)});
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_NEAR(d2[i], (i == 0 || i == 6) ? 0. : edge, tol) << "vertex " << i;
  EXPECT_TRUE(std::isinf(d2[8]) && d2[8] > 0);
}

TEST(Api, isolated_source_reaches_only_itself)
{
  const Mesh m = two_tetrahedra_and_an_isolated_vertex();
  const std::vector<double> d = vtp_distances(m, vd(8));
  EXPECT_EQ(d[8], 0.);
  for(std::size_t i = 0; i < 8; ++i) EXPECT_TRUE(std::isinf(d[i]) && d[i] > 0) << "vertex " << i << ": " << d[i];
}

TEST(Api, several_components_of_a_real_mesh_against_dijkstra_reachability)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("blobby_3cc.off");
  ASSERT_TRUE(m);
  const std::vector<double> d = vtp_distances(*m, vd(0));
  const std::vector<double> dij = dijkstra_distances(*m, std::vector<std::size_t>(1, 0));
  std::size_t unreachable = 0;
  for(std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(std::isinf(d[i]), std::isinf(dij[i])) << "vertex " << i;
    unreachable += std::isinf(dij[i]);
  }
  EXPECT_GT(unreachable, 0u) << "blobby_3cc.off should have several components";
}

TEST(Api, distance_before_propagate_throws_logic_error)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("cow.off");
  ASSERT_TRUE(m);
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
  EXPECT_THROW(geodesic.distance(vd(3)), std::logic_error);
  geodesic.add_source(vd(0));
  EXPECT_THROW(geodesic.distance(vd(3)), std::logic_error);
  std::vector<double> out(num_vertices(*m));
  EXPECT_THROW(geodesic.fill_vertex_distances(CGAL::make_property_map(out)), std::logic_error);
  geodesic.propagate();
  EXPECT_NO_THROW(geodesic.distance(vd(3)));
  EXPECT_GT(geodesic.distance(vd(3)), 0.);
  geodesic.add_source(vd(5));   // the sources changed
  EXPECT_THROW(geodesic.distance(vd(3)), std::logic_error);
  geodesic.propagate();
  geodesic.remove_source(vd(5));
  EXPECT_THROW(geodesic.distance(vd(3)), std::logic_error);
  geodesic.propagate();
  geodesic.clear_sources();
  EXPECT_THROW(geodesic.distance(vd(3)), std::logic_error);
}

TEST(Api, quad_mesh_is_refused_with_invalid_argument)
{
  Mesh m;
  const vertex_descriptor a = m.add_vertex(Point_3(0, 0, 0)), b = m.add_vertex(Point_3(1, 0, 0)),
                          c = m.add_vertex(Point_3(1, 1, 0)), d = m.add_vertex(Point_3(0, 1, 0)),
                          e = m.add_vertex(Point_3(2, 0, 0));
  m.add_face(a, b, c, d);
  m.add_face(b, e, c);
  typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
  EXPECT_THROW(Geodesic{m}, std::invalid_argument);

  Mesh quads;
  ASSERT_EQ(load_triangle_mesh(cgal_mesh_path("cube_quad.off"), quads), Load_status::not_triangle);
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(cgal_mesh_path("cube_quad.off"), quads));
  ASSERT_EQ(num_faces(quads), 6u);
  EXPECT_THROW(Geodesic{quads}, std::invalid_argument);
}

TEST(Api, statistics_are_filled)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  typedef std::chrono::steady_clock Clock;
  const Clock::time_point t0 = Clock::now();
  CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
  const Clock::time_point t1 = Clock::now();
  geodesic.add_source(vd(0));
  geodesic.propagate();
  const Clock::time_point t2 = Clock::now();
  const CGAL::Surface_mesh_vtp_geodesics_3::Statistics s = geodesic.statistics();   // a copy: propagate() resets it
  EXPECT_GE(s.vertices_popped, num_vertices(*m));
  EXPECT_GT(s.windows_propagated, num_faces(*m));
  EXPECT_GT(s.peak_live_windows, 0u);
  EXPECT_LT(s.peak_live_windows, s.windows_propagated);
  EXPECT_GT(s.windows_from_pseudo_sources, 0u);
  EXPECT_GT(s.pruned_rule_1 + s.pruned_rule_2 + s.pruned_vertex_check, 0u);
  // The default records windows for surface queries: every window that entered a face.
  EXPECT_GT(s.recorded_windows, num_faces(*m));
  EXPECT_EQ(s.unreachable_vertices, 0u);
  // The clocks time what they say: within the calls around them.
  EXPECT_GT(s.preprocessing_time_s, 0.);
  EXPECT_LE(s.preprocessing_time_s, std::chrono::duration<double>(t1 - t0).count());
  EXPECT_GT(s.propagation_time_s, 0.);
  EXPECT_LE(s.propagation_time_s, std::chrono::duration<double>(t2 - t1).count());

  // Vertex distances only: nothing recorded, the same propagation.
  geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
  EXPECT_EQ(geodesic.statistics().recorded_windows, 0u);
  EXPECT_EQ(geodesic.statistics().windows_propagated, s.windows_propagated);

  // Unreachable vertices are counted: beyond a radius, and on another component.
  geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(0.1));
  std::size_t beyond = 0;
  for(vertex_descriptor v : vertices(*m)) beyond += std::isinf(geodesic.distance(v)) ? 1 : 0;
  EXPECT_GT(beyond, 0u);
  EXPECT_EQ(geodesic.statistics().unreachable_vertices, beyond);
}

// A guard on the pruning: the windows propagated by the default rules from
// vertex 0 of three meshes, as counted when this test was written (VTP with
// the order-free merge, faces and vertices renumbered for locality).  More
// windows is a pruning regression (optimize without giving pruning away);
// fewer is welcome, once the oracle tests agree: update the numbers then.
// (A change of the order in which equal-priority work is done moves the
// counts by a few parts per million: the renumbering moved bunny00's by +5;
// laying a face out with its area from its best-conditioned corner, and the
// far output edge from the angle at its vertex, moved cheese's by +5; frames
// from the far end of edges 64 times longer than the shortest edge there, by
// +2, with the distances' sum unchanged to the last digit.)
TEST(Window_counts, the_default_rules_prune_as_much_as_they_did)
{
  const std::pair<const char*, std::size_t> counts[] = {
    {"elephant.off", 47337}, {"cheese.off", 283932}, {"bunny00.off", 1987382}};
  for(const auto& c : counts) {
    std::shared_ptr<const Mesh> m = cgal_mesh(c.first);
    ASSERT_TRUE(m) << c.first;
    CGAL::Surface_mesh_vtp_geodesic<Mesh> geodesic(*m);
    geodesic.add_source(vd(0));
    geodesic.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::record_windows(false));
    const std::size_t n = geodesic.statistics().windows_propagated;
    EXPECT_LE(n, c.second) << c.first << ": more windows than the " << c.second << " counted";
    std::cout << "[ info     ] " << c.first << ": " << n << " windows (guard " << c.second << ")" << std::endl;
  }
}

} // namespace

// ---------------------------------------------------------------------------
// Bounded propagation: exact within the radius, +infinity beyond, and it
// really stops early.

TEST(Bounded_propagation, maximum_distance_is_exact_within_and_stops_early)
{
  for(const char* name : {"elephant.off", "mushroom.off", "cheese.off"}) {
    std::shared_ptr<const Mesh> m = cgal_mesh(name);
    ASSERT_TRUE(m) << name;
    const double tol = 1e-12 * bbox_diagonal(*m);
    CGAL::Surface_mesh_vtp_geodesic<Mesh> full(*m);
    full.add_source(vd(0));
    full.propagate();
    std::vector<double> d;
    for(vertex_descriptor v : vertices(*m)) d.push_back(full.distance(v));
    std::vector<double> sorted(d);
    std::sort(sorted.begin(), sorted.end());
    const double radius = sorted[sorted.size() / 2];

    CGAL::Surface_mesh_vtp_geodesic<Mesh> bounded(*m);
    bounded.add_source(vd(0));
    bounded.propagate(CGAL::Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(radius));
    std::size_t inside = 0;
    for(vertex_descriptor v : vertices(*m)) {
      const double db = bounded.distance(v), df = d[std::size_t(v)];
      if(df <= radius) { ++inside; EXPECT_NEAR(db, df, tol) << name << ", vertex " << std::size_t(v); }
      else EXPECT_TRUE(std::isinf(db)) << name << ", vertex " << std::size_t(v) << " at " << df << " beyond " << radius;
    }
    EXPECT_GE(inside, d.size() / 2) << name;
    EXPECT_LT(bounded.statistics().vertices_popped, full.statistics().vertices_popped) << name;
    EXPECT_LT(bounded.statistics().windows_propagated, full.statistics().windows_propagated) << name;
    EXPECT_GT(bounded.statistics().pruned_beyond_maximum_distance, 0u) << name;
  }
}

TEST(Bounded_propagation, free_function_forwards_maximum_distance)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  Mesh copy(*m);
  Mesh::Property_map<vertex_descriptor, double> vdm =
    copy.add_property_map<vertex_descriptor, double>("v:test_bounded", -1).first;
  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(
    copy, vdm, vd(0), CGAL::Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(0.1));
  const std::vector<double> d = vtp_distances(*m, vd(0));
  for(vertex_descriptor v : vertices(copy)) {
    if(d[std::size_t(v)] <= 0.1) EXPECT_EQ(vdm[v], d[std::size_t(v)]) << "vertex " << std::size_t(v);
    else EXPECT_TRUE(std::isinf(vdm[v])) << "vertex " << std::size_t(v);
  }
}

TEST(Bounded_propagation, free_function_forwards_stop_vertices)
{
  std::shared_ptr<const Mesh> m = cgal_mesh("elephant.off");
  ASSERT_TRUE(m);
  const std::vector<double> d = vtp_distances(*m, vd(0));
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::size_t target = 0;
  while(d[target] != median) ++target;
  Mesh copy(*m);
  Mesh::Property_map<vertex_descriptor, double> vdm =
    copy.add_property_map<vertex_descriptor, double>("v:test_targeted", -1).first;
  const std::vector<vertex_descriptor> targets(1, vd(target));
  CGAL::Surface_mesh_vtp_geodesics_3::compute_exact_geodesic_distances(
    copy, vdm, vd(0), CGAL::Surface_mesh_vtp_geodesics_3::parameters::stop_vertices(targets));
  EXPECT_EQ(vdm[vd(target)], d[target]);
  std::size_t unknown = 0;
  for(vertex_descriptor v : vertices(copy)) {
    if(std::isinf(vdm[v])) ++unknown;
    else EXPECT_EQ(vdm[v], d[std::size_t(v)]) << "vertex " << std::size_t(v);
  }
  EXPECT_GT(unknown, 0u) << "the propagation did not stop at the target";
}
