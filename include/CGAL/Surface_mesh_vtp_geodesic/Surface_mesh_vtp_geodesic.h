// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_traits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/parameters.h>
#include <CGAL/Surface_mesh_vtp_geodesic/pruning_rules.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Descriptor_indices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Isoline_extraction.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Shortest_path_backtracing.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Surface_distance_field.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Vertex_sorted_propagation.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Default.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef

  Exact geodesic distances on a triangle mesh from a set of sources -- vertices,
  points on edges, points inside faces -- computed by vertex-oriented triangle
  propagation (VTP, Qin, Han, Yu, Yu and Zhang, SIGGRAPH 2016).

  Usage: add sources, call `propagate()`, then query: distances at vertices
  and at any surface point, the nearest source, shortest paths and isolines.
  Queries are `const` and may be called concurrently from several threads.
  A vertex or point that no source reaches (another connected component, an
  isolated vertex) has distance `+infinity`.

  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
          whose faces are triangles
  \tparam Traits a model of `SurfaceMeshVtpGeodesicTraits_3`; defaults to
          `Surface_mesh_vtp_geodesic_traits<K>` where `K` is the kernel of
          the points of the vertex point map
  \tparam VertexPointMap a readable property map from vertices to `Traits::Point_3`;
          defaults to the internal vertex point map of `TriangleMesh`

  \pre `tm` is a triangle mesh (checked: a non-triangle face throws `std::invalid_argument`).
*/
template <class TriangleMesh, class Traits = Default, class VertexPointMap = Default>
class Surface_mesh_vtp_geodesic
{
public:
  /// \name Types
  /// @{
  typedef typename Default::Get<VertexPointMap,
    typename boost::property_map<TriangleMesh, vertex_point_t>::const_type>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  typedef typename Default::Get<Traits,
    Surface_mesh_vtp_geodesic_traits<typename Kernel_traits<Point_3>::Kernel> >::type Geom_traits;
  typedef typename Geom_traits::FT FT;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// Barycentric coordinates with respect to `source(halfedge(f))`,
  /// `target(halfedge(f))` and `target(next(halfedge(f)))`, as in `Polygon_mesh_processing`.
  typedef Polygon_mesh_processing::Barycentric_coordinates<FT> Barycentric_coordinates;
  typedef Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  typedef Surface_mesh_vtp_geodesics_3::Statistics Statistics;

  /// A source as it is used: a location given on a vertex or an edge up to
  /// rounding is that vertex or a point of that edge.
  struct Source_point
  {
    /// the source vertex, or `null_vertex()` for a point of a face or an edge
    vertex_descriptor vertex;
    /// the point; for a vertex, its location in one of its faces
    /// (`null_face()` for an isolated vertex)
    Face_location location;
    bool is_vertex() const { return vertex != Graph_traits::null_vertex(); }
  };
  /// @}

  // Exact number types cannot run the propagation: it compares lengths that tie
  // exactly at every vertex a ray passes through, and proving a tie between
  // square-root expressions of unfolding depth k takes 2^k-degree root bounds
  // (see the manual, "Choosing a Rule Set and a Kernel").
  static_assert(!std::is_same<typename Algebraic_structure_traits<FT>::Is_exact, Tag_true>::value,
                "Surface_mesh_vtp_geodesic: the traits' FT must be a floating-point type with a square root "
                "(double, long double or CGAL::Gmpfr: use Epick, Simple_cartesian<double>, "
                "Simple_cartesian<long double> or Simple_cartesian<Gmpfr>)");
  static_assert(!std::is_same<typename Algebraic_structure_traits<FT>::Sqrt, Null_functor>::value,
                "Surface_mesh_vtp_geodesic: the traits' FT must have a square root");
  static_assert(std::is_same<decltype(Geom_traits::Pruning_rules::rule_1), const bool>::value,
                "Surface_mesh_vtp_geodesic: the traits' Pruning_rules must be a rule set tag of pruning_rules.h");

  /// \name Constructors
  /// @{

  /// Prepares the propagation on `tm` with its internal vertex point map.
  explicit Surface_mesh_vtp_geodesic(const TriangleMesh& tm, const Geom_traits& traits = Geom_traits())
    : Surface_mesh_vtp_geodesic(tm, get(vertex_point, tm), traits)
  {}

  /// Prepares the propagation on `tm`, with the named parameters of `np`:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the points of the vertices}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with key type `vertex_descriptor` and value type `Point_3`}
  ///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{numbers the vertices from 0; vertices given the same number are one point of
  ///       the surface. A halfedge data structure cannot hold a vertex where several closed fans of faces
  ///       meet (a pinch vertex): split it into one vertex per fan and give the copies one number, and
  ///       geodesics pass through it as through any other non-manifold vertex.}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with key type `vertex_descriptor` and an integer value type}
  ///     \cgalParamDefault{every vertex its own number}
  ///     \cgalParamExtra{the numbers must lie in [0, `num_vertices(tm)`), and vertices with the same number
  ///       must have equal points: otherwise the constructor throws `std::invalid_argument`.}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{the traits}
  ///     \cgalParamType{`Geom_traits`}
  ///     \cgalParamDefault{`Geom_traits()`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  Surface_mesh_vtp_geodesic(const TriangleMesh& tm, const CGAL_NP_CLASS& np)
    : m_tm(tm),
      m_vpm(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                         get_const_property_map(vertex_point, tm))),
      m_traits(parameters::choose_parameter<Geom_traits>(parameters::get_parameter(np, internal_np::geom_traits))),
      m_vertex_index(tm, vertices(tm)),
      m_face_index(tm, faces(tm))
  {
    build(parameters::get_parameter(np, internal_np::vertex_index));
  }

  Surface_mesh_vtp_geodesic(const TriangleMesh& tm, Vertex_point_map vpm, const Geom_traits& traits)
    : m_tm(tm), m_vpm(vpm), m_traits(traits),
      m_vertex_index(tm, vertices(tm)),
      m_face_index(tm, faces(tm))
  {
    build(internal_np::Param_not_found());
  }

  // Queries refer to the internal mesh: not copyable.
  Surface_mesh_vtp_geodesic(const Surface_mesh_vtp_geodesic&) = delete;
  Surface_mesh_vtp_geodesic& operator=(const Surface_mesh_vtp_geodesic&) = delete;
  /// @}

  /// \name Sources
  /// @{

  /// Adds `v` as a source; returns `false` if it already is one.
  bool add_source(vertex_descriptor v)
  {
    Point_source s;
    s.vertex = index(v);
    return add(s);
  }

  /// Adds the point `location` as a source; returns `false` if it already is one.
  /// A coordinate below the traits' `barycentric_snapping_tolerance()` is
  /// taken as 0: the point is then on an edge, or is a vertex.
  /// \throws std::invalid_argument if a coordinate is outside [0, 1] or
  ///         the coordinates do not sum to 1, beyond 1e-9.
  bool add_source(const Face_location& location) { return add(point_source(location)); }

  /// Adds the point of face `f` at barycentric coordinates `b`.
  bool add_source(face_descriptor f, const Barycentric_coordinates& b) { return add_source(Face_location(f, b)); }

  /// Adds every element of `range` (vertices or `Face_location`s) as a source.
  template <class SourceRange>
  void add_sources(const SourceRange& range)
  {
    for(const auto& s : range) add_source(s);
  }

  /// Removes the source `v`; returns `false` if it was not a source.
  bool remove_source(vertex_descriptor v)
  {
    Point_source s;
    s.vertex = index(v);
    return remove(s);
  }

  /// Removes the source at `location`; returns `false` if there is none.
  bool remove_source(const Face_location& location) { return remove(point_source(location)); }

  void clear_sources()
  {
    m_request.sources.clear();
    m_source_points.clear();
    m_up_to_date = false;
  }

  /// The sources, in the order `nearest_source()` refers to.
  const std::vector<Source_point>& sources() const { return m_source_points; }
  /// @}

  /// \name Propagation
  /// @{

  /// Computes the distances from the current sources.  The storage of an
  /// earlier call is reused, so repeated calls do not grow memory.
  ///
  /// Named parameters, from `Surface_mesh_vtp_geodesics_3::parameters`:
  /// - `maximum_distance(d)` stops the wavefront at radius `d`: vertices and
  ///   points farther than `d` get `+infinity`, the others their exact distance;
  /// - `stop_vertices(range)` stops as soon as the distances of the vertices of
  ///   `range` are final; distances that are not final yet get `+infinity`, so
  ///   every finite distance is exact;
  /// - `record_windows(false)` keeps only vertex distances (no surface-point
  ///   queries, paths or isolines afterwards), which saves memory.
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  void propagate(const CGAL_NP_CLASS& np = parameters::default_values())
  {
    namespace vtp_np = Surface_mesh_vtp_geodesics_3::internal_np;
    m_request.maximum_distance = parameters::choose_parameter(
      parameters::get_parameter(np, vtp_np::maximum_distance), Surface_mesh_vtp_geodesics_3::internal::infinity<FT>());
    m_request.record_windows = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::record_windows), true);
    m_request.stop_vertices.clear();
    add_stop_vertices(parameters::get_parameter(np, vtp_np::stop_vertices));

    const auto start = std::chrono::steady_clock::now();
    m_statistics = Statistics();
    m_statistics.preprocessing_time_s = m_preprocessing_time_s;
    m_field.reset();
    m_propagation.run(m_request, m_result, m_statistics);
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      if(m_vertices[i] != Graph_traits::null_vertex() &&
         !(m_result.distance[i] < Surface_mesh_vtp_geodesics_3::internal::infinity<FT>()))
        ++m_statistics.unreachable_vertices;
    if(m_request.record_windows)
      m_field.reset(new Field(m_mesh, m_result, m_request.sources));
    m_statistics.propagation_time_s = seconds_since(start);
    m_up_to_date = true;
  }

  /// `true` if `propagate()` ran since the sources last changed.
  bool is_up_to_date() const { return m_up_to_date; }
  /// @}

  /// \name Queries
  /// \pre `is_up_to_date()`; the queries at surface points, paths and
  ///      isolines also need the windows (`record_windows`, the default).
  ///      Both are checked: \throws std::logic_error
  /// @{

  /// The geodesic distance from `v` to the nearest source; `+infinity` if unreachable.
  FT distance(vertex_descriptor v) const
  {
    check_up_to_date();
    return m_result.distance[index(v)];
  }

  /// The geodesic distance from the point `location` to the nearest source.
  FT distance(const Face_location& location) const
  {
    const Point_source p = query_point(location);
    if(p.is_vertex()) return m_result.distance[p.vertex];
    return field().distance(p.face, p.barycentric);
  }

  /// The position in `sources()` of the source nearest to `v` (a geodesic
  /// Voronoi label), or `std::size_t(-1)` if no source reaches `v`.  Where two
  /// sources are equally near, either may be reported.
  std::size_t nearest_source(vertex_descriptor v) const
  {
    check_up_to_date();
    return label(m_result.nearest_source[index(v)]);
  }

  /// The position in `sources()` of the source nearest to `location`.
  std::size_t nearest_source(const Face_location& location) const
  {
    const Point_source p = query_point(location);
    if(p.is_vertex()) return label(m_result.nearest_source[p.vertex]);
    internal_index f = p.face;
    Barycentric_coordinates b = p.barycentric;
    const auto w = field().best_at_point(f, b);
    return field().is_exact(w.value) ? label(w.source) : std::size_t(-1);
  }

  /// Writes the distance of every vertex into `vdm`, a writable property map
  /// with key type `vertex_descriptor` and a value type constructible from `FT`.
  template <class VertexDistanceMap>
  void fill_vertex_distances(VertexDistanceMap vdm) const
  {
    check_up_to_date();
    typedef typename boost::property_traits<VertexDistanceMap>::value_type Value;
    for(vertex_descriptor v : vertices(m_tm)) put(vdm, v, Value(m_result.distance[index(v)]));
  }

  /// Writes the nearest-source label of every vertex (see `nearest_source()`)
  /// into `vsm`, a writable property map with value type `std::size_t`.
  template <class VertexSourceMap>
  void fill_nearest_sources(VertexSourceMap vsm) const
  {
    check_up_to_date();
    for(vertex_descriptor v : vertices(m_tm)) put(vsm, v, label(m_result.nearest_source[index(v)]));
  }

  /// Reports the shortest path from `location` to its nearest source to
  /// `visitor`, walking from `location` to the source, as CGAL's
  /// `Surface_mesh_shortest_path` does:
  /// - `visitor(h, t)`: the path crosses the edge of `h` at
  ///   `(1-t) * source(h) + t * target(h)`, leaving the face of `h`;
  /// - `visitor(v)`: the path passes through the vertex `v` (or ends there,
  ///   if `v` is the source);
  /// - `visitor(f, b)`: the path ends at the source at `b` in face `f`.
  /// Nothing is reported if no source is reachable, or if `location` is a source.
  template <class Visitor>
  void shortest_path_sequence_to_source_points(const Face_location& location, Visitor& visitor) const
  {
    const Point_source p = query_point(location);
    if(p.is_vertex()) { trace_from_vertex(p.vertex, visitor); return; }
    trace(p.face, p.barycentric, visitor);
  }

  template <class Visitor>
  void shortest_path_sequence_to_source_points(vertex_descriptor v, Visitor& visitor) const
  {
    check_up_to_date();
    trace_from_vertex(index(v), visitor);
  }

  /// Writes the points of the shortest path from `location` to its nearest
  /// source to `out`: `location` itself first, the source last.  Its length
  /// is `distance(location)`.  Writes nothing if no source is reachable.
  template <class OutputIterator>
  OutputIterator shortest_path_points_to_source_points(const Face_location& location, OutputIterator out) const
  {
    const Point_source p = query_point(location);
    return points_of_path(p, out, [&](Point_visitor<OutputIterator>& visitor) {
      if(p.is_vertex()) trace_from_vertex(p.vertex, visitor);
      else trace(p.face, p.barycentric, visitor);
    });
  }

  template <class OutputIterator>
  OutputIterator shortest_path_points_to_source_points(vertex_descriptor v, OutputIterator out) const
  {
    check_up_to_date();
    Point_source p;
    p.vertex = index(v);
    return points_of_path(p, out, [&](Point_visitor<OutputIterator>& visitor) { trace_from_vertex(p.vertex, visitor); });
  }

  /// Writes the isolines of the distance field at `level` to `out` as
  /// `std::vector<Point_3>` polylines (a closed one repeats its first point).
  /// Every point lies on the exact level set; each face is split into
  /// `subdivisions` x `subdivisions` parts to follow the curves.  Levels at
  /// or beyond the bound of a bounded or targeted propagation give nothing.
  template <class OutputIterator>
  OutputIterator isolines(const FT& level, OutputIterator out, std::size_t subdivisions = 4) const
  {
    const FT one[] = { level };
    std::vector<std::pair<FT, std::vector<Point_3> > > lines;
    isolines(one, std::back_inserter(lines), subdivisions);
    for(auto& l : lines) *out++ = std::move(l.second);
    return out;
  }

  /// The isolines of every level of `levels`, written to `out` as
  /// `std::pair<FT, std::vector<Point_3> >` (level, polyline), in the order
  /// of `levels`; faster than one call per level.
  template <class LevelRange, class OutputIterator>
  OutputIterator isolines(const LevelRange& levels, OutputIterator out, std::size_t subdivisions = 4,
                          typename std::enable_if<boost::has_range_const_iterator<LevelRange>::value>::type* = nullptr) const
  {
    const Field& f = field();
    std::vector<FT> kept;
    for(const FT& l : levels) if(l >= FT(0) && l < m_result.exact_bound) kept.push_back(l);
    Surface_mesh_vtp_geodesics_3::internal::Isoline_extraction<FT> extraction(f, static_cast<int>(subdivisions));
    const auto polylines = extraction.run(kept);
    for(std::size_t l = 0; l < kept.size(); ++l)
      for(const auto& line : polylines[l]) {
        std::vector<Point_3> points;
        points.reserve(line.size());
        for(const auto& p : line) points.push_back(point(p.face, p.barycentric));
        *out++ = std::make_pair(kept[l], std::move(points));
      }
    return out;
  }

  /// The point at `location`.
  Point_3 point(const Face_location& location) const
  {
    return point(face_index(location.first), location.second);
  }

  /// Counters and timings of the last `propagate()`.
  const Statistics& statistics() const { return m_statistics; }

  /// Bytes held by the object for the mesh, the propagation and the queries
  /// (capacities, so what the process really holds).
  std::size_t memory_bytes() const
  {
    return m_propagation.memory_bytes() + m_result.windows.memory_bytes() +
           m_result.distance.capacity() * sizeof(FT) + m_result.nearest_source.capacity() * sizeof(internal_index) +
           m_mesh.memory_bytes() + (m_field ? m_field->memory_bytes() : 0) +
           m_vertices.capacity() * sizeof(vertex_descriptor) + m_faces.capacity() * sizeof(face_descriptor) +
           m_halfedges.capacity() * sizeof(halfedge_descriptor);
  }
  /// @}

  const Geom_traits& geom_traits() const { return m_traits; }

private:
  typedef Surface_mesh_vtp_geodesics_3::internal::Index internal_index;
  typedef Surface_mesh_vtp_geodesics_3::internal::Point_source<FT> Point_source;
  typedef Surface_mesh_vtp_geodesics_3::internal::Surface_distance_field<FT> Field;
  typedef Surface_mesh_vtp_geodesics_3::internal::Path_event<FT> Path_event;
  typedef Surface_mesh_vtp_geodesics_3::internal::Descriptor_indices<TriangleMesh, vertex_descriptor> Vertex_indices;
  typedef Surface_mesh_vtp_geodesics_3::internal::Descriptor_indices<TriangleMesh, face_descriptor> Face_indices;

  static double seconds_since(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Builds the internal mesh, each vertex numbered by `vim` or on its own.
  template <class VertexIndexMap>
  void build(const VertexIndexMap& vim)
  {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = num_vertices(m_tm);
    std::size_t internal_vertices = 0;
    for(vertex_descriptor v : vertices(m_tm)) {
      const std::size_t i = vertex_number(vim, v, internal_vertices);
      if(i >= n)
        throw std::invalid_argument("Surface_mesh_vtp_geodesic: a vertex_index_map value is not in [0, num_vertices(tm))");
      if(i >= m_vertices.size()) m_vertices.resize(i + 1, Graph_traits::null_vertex());
      if(m_vertices[i] == Graph_traits::null_vertex()) m_vertices[i] = v;
      else if(!(get(m_vpm, m_vertices[i]) == get(m_vpm, v)))
        throw std::invalid_argument("Surface_mesh_vtp_geodesic: vertices with the same vertex_index_map value have different points");
      m_vertex_index.set(v, static_cast<internal_index>(i));
      ++internal_vertices;
    }
    m_mesh.build(m_tm, [this](vertex_descriptor v) { return m_vertex_index.find(v); }, m_vertices.size(), m_vpm, m_traits);
    m_faces.reserve(m_mesh.number_of_faces);
    m_halfedges.reserve(3 * m_mesh.number_of_faces);
    for(face_descriptor f : faces(m_tm)) {
      m_face_index.set(f, static_cast<internal_index>(m_faces.size()));
      m_faces.push_back(f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm)) m_halfedges.push_back(h);
    }
    m_preprocessing_time_s = seconds_since(start);
  }

  static std::size_t vertex_number(internal_np::Param_not_found, vertex_descriptor, std::size_t position) { return position; }
  template <class VertexIndexMap>
  static std::size_t vertex_number(const VertexIndexMap& vim, vertex_descriptor v, std::size_t)
  {
    const auto i = get(vim, v);
    if constexpr(std::is_signed<decltype(i)>::value)
      if(i < 0) throw std::invalid_argument("Surface_mesh_vtp_geodesic: a vertex_index_map value is negative");
    return static_cast<std::size_t>(i);
  }

  // A descriptor of another mesh (or removed) is refused where it can be told.
  internal_index index(vertex_descriptor v) const
  {
    const internal_index i = m_vertex_index.find(v);
    if(i == Surface_mesh_vtp_geodesics_3::internal::null_index)
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: the vertex is not a vertex of the mesh");
    return i;
  }

  internal_index face_index(face_descriptor f) const
  {
    if(f == Graph_traits::null_face())
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: a location's face is null_face()");
    const internal_index i = m_face_index.find(f);
    if(i == Surface_mesh_vtp_geodesics_3::internal::null_index)
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: the face is not a face of the mesh");
    return i;
  }

  static std::size_t label(internal_index s)
  {
    return s == Surface_mesh_vtp_geodesics_3::internal::null_index ? std::size_t(-1) : std::size_t(s);
  }

  Point_source point_source(const Face_location& location) const
  {
    return Surface_mesh_vtp_geodesics_3::internal::make_point_source(
      m_mesh, face_index(location.first), location.second, m_traits.barycentric_snapping_tolerance());
  }

  bool add(const Point_source& s)
  {
    if(std::find(m_request.sources.begin(), m_request.sources.end(), s) != m_request.sources.end()) return false;
    m_request.sources.push_back(s);
    Source_point p;
    p.vertex = s.is_vertex() ? m_vertices[s.vertex] : Graph_traits::null_vertex();
    p.location = s.is_vertex() ? vertex_location(s.vertex) : Face_location(m_faces[s.face], s.barycentric);
    m_source_points.push_back(p);
    m_up_to_date = false;
    return true;
  }

  bool remove(const Point_source& s)
  {
    const auto it = std::find(m_request.sources.begin(), m_request.sources.end(), s);
    if(it == m_request.sources.end()) return false;
    m_source_points.erase(m_source_points.begin() + (it - m_request.sources.begin()));
    m_request.sources.erase(it);
    m_up_to_date = false;
    return true;
  }

  Face_location vertex_location(internal_index v) const
  {
    if(m_mesh.corner_begin[v] == m_mesh.corner_begin[v + 1])
      return Face_location(Graph_traits::null_face(), Barycentric_coordinates{{FT(1), FT(0), FT(0)}});
    const internal_index h = m_mesh.corners[m_mesh.corner_begin[v]];
    return Face_location(m_faces[h / 3], Surface_mesh_vtp_geodesics_3::internal::corner_barycentric<FT>(h));
  }

  void add_stop_vertices(CGAL::internal_np::Param_not_found) {}
  template <class VertexRange>   // arrays are held by reference
  void add_stop_vertices(const std::reference_wrapper<VertexRange>& range) { add_stop_vertices(range.get()); }
  template <class VertexRange>
  void add_stop_vertices(const VertexRange& range)
  {
    for(vertex_descriptor v : range) m_request.stop_vertices.push_back(index(v));
  }

  void check_up_to_date() const
  {
    if(!m_up_to_date)
      throw std::logic_error("Surface_mesh_vtp_geodesic: call propagate() after changing the sources");
  }

  const Field& field() const
  {
    check_up_to_date();
    if(!m_field)
      throw std::logic_error("Surface_mesh_vtp_geodesic: surface queries need propagate() with record_windows(true)");
    return *m_field;
  }

  // A query location, checked and snapped like a source.
  Point_source query_point(const Face_location& location) const
  {
    check_up_to_date();
    return point_source(location);
  }

  Point_3 point(internal_index f, const Barycentric_coordinates& b) const
  {
    const Point_3 p[3] = { get(m_vpm, target(prev(m_halfedges[3 * f], m_tm), m_tm)),
                           get(m_vpm, target(m_halfedges[3 * f], m_tm)),
                           get(m_vpm, target(next(m_halfedges[3 * f], m_tm), m_tm)) };
    typename Geom_traits::Construct_barycenter_3 barycenter = m_traits.construct_barycenter_3_object();
    return barycenter(p[0], b[0], p[1], b[1], p[2], b[2]);
  }

  template <class Visitor>
  void trace(internal_index f, const Barycentric_coordinates& b, Visitor& visitor) const
  {
    Surface_mesh_vtp_geodesics_3::internal::backtrace_shortest_path(field(), f, b, [&](const Path_event& e) { report(e, visitor); });
  }

  // From v as a corner of one of its faces (an isolated vertex has no path).
  template <class Visitor>
  void trace_from_vertex(internal_index v, Visitor& visitor) const
  {
    field();
    if(m_mesh.corner_begin[v] == m_mesh.corner_begin[v + 1]) return;
    const internal_index h = m_mesh.corners[m_mesh.corner_begin[v]];
    trace(h / 3, Surface_mesh_vtp_geodesics_3::internal::corner_barycentric<FT>(h), visitor);
  }

  template <class Visitor>
  void report(const Path_event& e, Visitor& visitor) const
  {
    switch(e.kind) {
    case Path_event::Kind::edge_crossing: visitor(m_halfedges[e.halfedge], e.t); break;
    case Path_event::Kind::vertex: visitor(m_vertices[e.vertex]); break;
    case Path_event::Kind::source_in_face: visitor(m_faces[e.face], e.barycentric); break;
    }
  }

  template <class OutputIterator>
  struct Point_visitor
  {
    const Surface_mesh_vtp_geodesic& owner;
    OutputIterator out;
    void operator()(halfedge_descriptor h, const FT& t)
    {
      typename Geom_traits::Construct_barycenter_3 barycenter = owner.m_traits.construct_barycenter_3_object();
      *out++ = barycenter(get(owner.m_vpm, source(h, owner.m_tm)), FT(1) - t, get(owner.m_vpm, target(h, owner.m_tm)), t);
    }
    void operator()(vertex_descriptor v) { *out++ = get(owner.m_vpm, v); }
    void operator()(face_descriptor f, const Barycentric_coordinates& b)
    {
      *out++ = owner.point(owner.face_index(f), b);
    }
  };

  template <class OutputIterator, class Trace>
  OutputIterator points_of_path(const Point_source& p, OutputIterator out, Trace trace_path) const
  {
    const Field& fd = field();   // a path from a vertex needs the windows too
    const FT d = p.is_vertex() ? m_result.distance[p.vertex] : fd.distance(p.face, p.barycentric);
    if(!fd.is_exact(d)) return out;
    *out++ = p.is_vertex() ? get(m_vpm, m_vertices[p.vertex]) : point(p.face, p.barycentric);
    Point_visitor<OutputIterator> visitor{*this, out};
    trace_path(visitor);
    return visitor.out;
  }

  const TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  Geom_traits m_traits;            // held by value (see CGAL PR #6346)
  Vertex_indices m_vertex_index;
  Face_indices m_face_index;
  std::vector<vertex_descriptor> m_vertices;       // by internal index
  std::vector<face_descriptor> m_faces;            // by internal index
  std::vector<halfedge_descriptor> m_halfedges;    // internal halfedge 3f + k
  Surface_mesh_vtp_geodesics_3::internal::Compact_triangle_mesh<FT> m_mesh;
  Surface_mesh_vtp_geodesics_3::internal::Vertex_sorted_propagation<FT, Geom_traits> m_propagation{m_mesh, m_traits};
  Surface_mesh_vtp_geodesics_3::internal::Propagation_request<FT> m_request;
  Surface_mesh_vtp_geodesics_3::internal::Propagation_result<FT> m_result;
  std::unique_ptr<Field> m_field;
  std::vector<Source_point> m_source_points;
  Statistics m_statistics;
  double m_preprocessing_time_s = 0;
  bool m_up_to_date = false;
};

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H
