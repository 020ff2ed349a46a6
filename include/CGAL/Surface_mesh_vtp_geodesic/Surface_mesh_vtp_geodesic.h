// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/Distance_matrix.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Point_to_point_result.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Statistics.h>
#include <CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic_traits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/parameters.h>
#include <CGAL/Surface_mesh_vtp_geodesic/pruning_rules.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Compact_triangle_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Descriptor_indices.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Isoline_extraction.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Parallel_fields.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_to_point_search.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Point_source.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Shortest_path_backtracing.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Surface_distance_field.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window_propagation.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Default.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/transform_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cfloat>
#include <array>
#include <chrono>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// The kernel of the default traits for points of kernel K: K itself, or Epick
// if K's number type is exact (Epeck): the propagation cannot run on exact
// numbers (see the static_assert in the class), so it runs on the points
// rounded to double.
template <class K, bool exact = std::is_same<typename Algebraic_structure_traits<typename K::FT>::Is_exact,
                                             Tag_true>::value>
struct Default_traits_kernel { typedef K type; };
template <class K>
struct Default_traits_kernel<K, true> { typedef Epick type; };

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef

  Exact geodesic distances on a triangle mesh from a set of sources -- vertices,
  points on edges, points inside faces -- computed by vertex-oriented triangle
  propagation (VTP, Qin, Han, Yu, Yu and Zhang, SIGGRAPH 2016 \cgalCite{qhyyz-fedgc-16}).

  Usage: add sources, call `propagate()`, then query: distances at vertices
  and at any surface point, the nearest source, shortest paths and isolines.
  Queries are `const` and may be called concurrently from several threads.
  A vertex or point that no source reaches (another connected component, an
  isolated vertex) has distance `+infinity`.

  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
          whose faces are triangles
  \tparam Traits a model of `SurfaceMeshVtpGeodesicTraits_3`; defaults to
          `Surface_mesh_vtp_geodesic_traits<K>` where `K` is the kernel of
          the points of the vertex point map, or `Exact_predicates_inexact_constructions_kernel`
          if that kernel's number type is exact (`Exact_predicates_exact_constructions_kernel`):
          `FT` is then `double`
  \tparam VertexPointMap a readable property map from vertices to points of a \cgal kernel;
          defaults to the internal vertex point map of `TriangleMesh`. If its points are not
          `Traits::Point_3`, they are converted with `Cartesian_converter` for the propagation,
          and the points the class returns are converted back: they are always `Point_3`,
          the value type of this map.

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
  typedef typename Default::Get<Traits, Surface_mesh_vtp_geodesic_traits<
    typename Surface_mesh_vtp_geodesics_3::internal::Default_traits_kernel<
      typename Kernel_traits<Point_3>::Kernel>::type> >::type Geom_traits;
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
  /// What `distance_matrix()` returns.
  typedef Surface_mesh_vtp_geodesics_3::Distance_matrix<FT> Distance_matrix;
  /// What `shortest_distance_between()` and `shortest_path_between()` return.
  typedef Surface_mesh_vtp_geodesics_3::Point_to_point_result<FT> Point_to_point_result;

  /// A source as it is used: a location given on a vertex or an edge up to
  /// rounding is that vertex or a point of that edge.
  struct Source_point
  {
    /// the source vertex, or `null_vertex()` for a point of a face or an edge
    vertex_descriptor vertex;
    /// the point; for a vertex, its location in one of its faces
    /// (`null_face()` for an isolated vertex)
    Face_location location;
    /// `true` if the source is a vertex
    bool is_vertex() const { return vertex != Graph_traits::null_vertex(); }
  };

private:
  struct Location_of_source
  {
    const Surface_mesh_vtp_geodesic* owner = nullptr;
    typedef const Face_location& result_type;
    result_type operator()(std::size_t position) const { return owner->sources()[position].location; }
  };

public:
  /// An iterator over the sources in the order of `sources()`, as `Surface_mesh_shortest_path`'s:
  /// it dereferences to the `Face_location` of each source. It is random access, and
  /// `it - source_points_begin()` is the position of the source in `sources()`.
  /// Adding sources keeps it valid; removing one makes the iterators to the sources after it
  /// point to the next source.
  typedef boost::transform_iterator<Location_of_source, boost::counting_iterator<std::size_t> >
    Source_point_iterator;
  /// What the queries named as in `Surface_mesh_shortest_path` return: the distance to the
  /// nearest source and that source, or `+infinity` and `source_points_end()` if no source is
  /// reachable (`Surface_mesh_shortest_path` returns `FT(-1)` there).
  typedef std::pair<FT, Source_point_iterator> Shortest_path_result;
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
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamType{`Vertex_point_map`: a model of `ReadablePropertyMap` with
  ///                    `vertex_descriptor` as key type and `Point_3` as value type}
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
  ///     \cgalParamDescription{an instance of the traits class, held by value}
  ///     \cgalParamType{`Geom_traits`, a model of `SurfaceMeshVtpGeodesicTraits_3`}
  ///     \cgalParamDefault{a default-constructed `Geom_traits`}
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

  /// Prepares the propagation on `tm` with the vertex point map `vpm` and the traits `traits`.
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

  /// Removes every source.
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
  /// The named parameters are the package's own, from
  /// `Surface_mesh_vtp_geodesics_3::parameters`; they chain in any order, e.g.
  /// `Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(r).record_windows(false)`.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{maximum_distance}
  ///     \cgalParamDescription{stops the wavefront at geodesic radius `d` from the sources: vertices
  ///                           and points farther than `d` get `+infinity`, the others the distance
  ///                           a full propagation gives; windows beyond `d` are dropped, so the
  ///                           propagation ends early}
  ///     \cgalParamType{`FT` (or a type convertible to it)}
  ///     \cgalParamDefault{`+infinity`: no bound}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{stop_vertices}
  ///     \cgalParamDescription{stops as soon as the distances of the vertices of the range are final;
  ///                           distances that are not final yet get `+infinity`, so every finite
  ///                           distance is the one a full propagation gives}
  ///     \cgalParamType{a range of `vertex_descriptor` (an array is held by reference)}
  ///     \cgalParamDefault{empty: propagate over the whole mesh}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{record_windows}
  ///     \cgalParamDescription{whether the windows that cross faces are kept for the queries at surface
  ///                           points, the shortest paths and the isolines; `false` keeps only the vertex
  ///                           distances, which saves memory and some time, and those queries then throw
  ///                           `std::logic_error`}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{approximation}
  ///     \cgalParamDescription{the relative error bound `epsilon_rel` of the approximation algorithm
  ///                           (Surazhsky et al. 2005, Section 4): adjacent windows are merged while the
  ///                           accumulated error stays within `epsilon_rel` times the distance; every
  ///                           vertex distance is then a lower bound `D~ <= D` with
  ///                           `D - D~ <= epsilon_rel * D~` (see `error_bound()`); `0` is exact}
  ///     \cgalParamType{`double`, finite and `>= 0`}
  ///     \cgalParamDefault{`Geom_traits::Pruning_rules::default_approximation`: `0` but for `Mmp_approximation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{approximation_local_share}
  ///     \cgalParamDescription{the share of `epsilon_rel` one merge may use}
  ///     \cgalParamType{`double` in `(0, 1]`}
  ///     \cgalParamDefault{`0.1`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws std::invalid_argument for a bad parameter value
  /// \throws std::runtime_error if a distance comes out shorter than the straight line to its source,
  ///         which no path on the surface is: the mesh needs more precision than `FT` has where the
  ///         paths run (faces about 1e16 times longer than the distances across them, which paths cross
  ///         far from the ends of their long edges); the object then answers
  ///         no query until the next `propagate()` succeeds (`is_up_to_date()` is `false`)
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  void propagate(const CGAL_NP_CLASS& np = parameters::default_values())
  {
    namespace vtp_np = Surface_mesh_vtp_geodesics_3::internal_np;
    const auto approximation = merging_tolerance(np, Geom_traits::Pruning_rules::default_approximation);
    m_request.maximum_distance = internal_length(parameters::choose_parameter(
      parameters::get_parameter(np, vtp_np::maximum_distance), Surface_mesh_vtp_geodesics_3::internal::infinity<FT>()));
    m_request.record_windows = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::record_windows), true);
    m_request.stop_vertices.clear();
    add_stop_vertices(parameters::get_parameter(np, vtp_np::stop_vertices));
    m_request.approximation = approximation;

    const auto start = std::chrono::steady_clock::now();
    m_statistics = Statistics();
    m_statistics.preprocessing_time_s = m_preprocessing_time_s;
    m_up_to_date = false;   // until it succeeds
    m_field.reset();
    m_propagation.run(m_request, m_result, m_statistics);
    check_straight_line_bound(m_result, m_request.sources, m_request.approximation.epsilon);
    m_statistics.unreachable_vertices = unreachable_vertices(m_result);
    if(m_request.record_windows)
      m_field.reset(new Field(m_mesh, m_result, m_request.sources));
    m_statistics.propagation_time_s = seconds_since(start);
    m_up_to_date = true;
  }

  /// `true` if `propagate()` ran since the sources last changed.
  bool is_up_to_date() const { return m_up_to_date; }
  /// @}

  /// \name Many Fields at Once
  /// @{

  /// Computes one independent distance field per element of `fields`, on every core,
  /// over the mesh prepared once by the constructor and shared read-only: each thread
  /// runs its own propagation with its own buffers, reused from field to field, so the
  /// memory grows with the threads, not with the fields.  Row `k` of the result is the
  /// field of `fields[k]`, equal bit for bit to the vertex distances `propagate()` gives
  /// with those sources and the same `maximum_distance`, `stop_vertices` and `approximation`.
  ///
  /// The object's own sources and distances are neither used nor changed: the call is
  /// `const`, and may run while other threads query the object.
  ///
  /// \tparam FieldRange a range whose elements are each one field's sources: a
  ///         `vertex_descriptor`, a `Face_location` or a `Source_point` (a field of one
  ///         source), or a range of them (a field of several sources; a source given
  ///         twice counts once, labelled by its first position)
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{maximum_distance}
  ///     \cgalParamDescription{as for `propagate()`, for every field}
  ///     \cgalParamType{`FT`}
  ///     \cgalParamDefault{`+infinity`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{stop_vertices}
  ///     \cgalParamDescription{the columns: the distances of these vertices only, in this order
  ///                           (a `K x T` matrix), each field stopping as soon as they are final}
  ///     \cgalParamType{a range of `vertex_descriptor` (an array is held by reference)}
  ///     \cgalParamDefault{empty: every vertex, in the order of `vertices(tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{approximation}
  ///     \cgalParamDescription{as for `propagate()`, for every field (also `approximation_local_share`)}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{`Geom_traits::Pruning_rules::default_approximation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{the threads that run fields; 0 is every core.  Without TBB
  ///                           (`CGAL_LINKED_WITH_TBB` undefined: link `CGAL::TBB_support`) the
  ///                           fields run one after the other on the calling thread.}
  ///     \cgalParamType{`std::size_t`}
  ///     \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{nearest_sources}
  ///     \cgalParamDescription{whether to give the nearest-source labels too (`Distance_matrix::nearest_sources`)}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress}
  ///     \cgalParamDescription{called as `f(done, total)` after each field, one call at a time}
  ///     \cgalParamType{a callable taking two `std::size_t`}
  ///     \cgalParamDefault{none}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws std::invalid_argument for a source or vertex `add_source()` or `propagate()`
  ///         would refuse, before any field runs
  /// \throws std::runtime_error where `propagate()` would throw it
  template <class FieldRange, class CGAL_NP_TEMPLATE_PARAMETERS>
  Distance_matrix distance_matrix(const FieldRange& fields, const CGAL_NP_CLASS& np = parameters::default_values()) const
  {
    namespace vtp_np = Surface_mesh_vtp_geodesics_3::internal_np;
    typedef Surface_mesh_vtp_geodesics_3::internal::Propagation_result<FT> Result;

    // Everything is checked before any field runs.
    std::vector<Field_sources> field_sources;
    for(const auto& f : fields) {
      field_sources.emplace_back();
      collect_sources(f, field_sources.back());
    }
    Propagation_request request;
    request.record_windows = false;
    request.approximation = merging_tolerance(np, Geom_traits::Pruning_rules::default_approximation);
    request.maximum_distance = internal_length(parameters::choose_parameter(
      parameters::get_parameter(np, vtp_np::maximum_distance), Surface_mesh_vtp_geodesics_3::internal::infinity<FT>()));
    std::vector<internal_index> columns;
    collect_vertices(parameters::get_parameter(np, vtp_np::stop_vertices), columns);
    if(columns.empty() && !has_parameter(parameters::get_parameter(np, vtp_np::stop_vertices)))
      for(vertex_descriptor v : vertices(m_tm)) columns.push_back(index(v));
    else
      request.stop_vertices = columns;
    const std::size_t threads = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::number_of_threads), std::size_t(0));
    const bool labels = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::nearest_sources), false);
    const auto progress = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::progress),
                                                       [](std::size_t, std::size_t) {});

    const auto start = std::chrono::steady_clock::now();
    Distance_matrix m;
    m.rows = field_sources.size();
    m.columns = columns.size();
    m.distances.resize(m.rows * m.columns);
    if(labels) m.nearest_sources.resize(m.rows * m.columns);
    struct Worker
    {
      Propagation propagation;
      Propagation_request request;
      Result result;
      Statistics statistics;   // summed over the worker's fields
      Worker(const Mesh& mesh, const Geom_traits& traits, const Propagation_request& r)
        : propagation(mesh, traits), request(r) {}
    };
    m.threads = Surface_mesh_vtp_geodesics_3::internal::run_fields(
      m.rows, threads,
      [&]() { return std::unique_ptr<Worker>(new Worker(m_mesh, m_traits, request)); },
      [&](Worker& w, std::size_t k) {
        const Field_sources& field = field_sources[k];
        w.request.sources = field.sources;
        Statistics s;
        w.propagation.run(w.request, w.result, s);
        check_straight_line_bound(w.result, w.request.sources, w.request.approximation.epsilon);
        s.unreachable_vertices = unreachable_vertices(w.result);
        Surface_mesh_vtp_geodesics_3::internal::add_statistics(w.statistics, s);
        FT* row = m.distances.data() + k * m.columns;
        for(std::size_t j = 0; j < m.columns; ++j) row[j] = user_length(w.result.distance[columns[j]]);
        if(!labels) return;
        std::size_t* label_row = m.nearest_sources.data() + k * m.columns;
        for(std::size_t j = 0; j < m.columns; ++j) {
          const internal_index nearest = w.result.nearest_source[columns[j]];
          label_row[j] = nearest == Surface_mesh_vtp_geodesics_3::internal::null_index ? std::size_t(-1) : field.positions[nearest];
        }
      },
      progress,
      [&](const Worker& w) { Surface_mesh_vtp_geodesics_3::internal::add_statistics(m.statistics, w.statistics); });
    m.statistics.preprocessing_time_s = m_preprocessing_time_s;
    m.statistics.propagation_time_s = seconds_since(start);
    return m;
  }
  /// @}

  /// \name Between Two Points
  /// @{

  /// The exact geodesic distance between `p` and `q`, each a `vertex_descriptor` or a
  /// `Face_location`, by the point-to-point search of Surazhsky et al. 2005, Section 5
  /// (see the manual, "Between Two Points"): a shortest path along edges bounds the
  /// distance from above; an approximate search from `q`, pruned by the straight-line
  /// distance to `p`, bounds the distance from every point to `q` from below and, by the
  /// path traced back in it, the distance from above again; then the exact search from `p`
  /// propagates only the windows with a point `x` where the distance from `p` plus the lower
  /// bound to `q` is within the upper bound, the "thin" region around the shortest path.
  /// The distance is the one `propagate()` from `p` gives at `q`, to rounding (tested at 1e-12
  /// relative; bit for bit in the tool's tests); far fewer windows are propagated than by
  /// `propagate()` with `stop_vertices`.
  ///
  /// The object's own sources and distances are neither used nor changed: the call is
  /// `const`, and may run while other threads query the object.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{approximation}
  ///     \cgalParamDescription{the `epsilon_rel` of the approximate search from `q`: larger makes it
  ///                           cheaper and the exact search wider; `0` makes it an exact search}
  ///     \cgalParamType{`double`, finite and `>= 0`}
  ///     \cgalParamDefault{`1e-2` (the fastest of 1e-1 to 1e-4 on bunny00.off and a Loop-subdivided armadillo.off)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \returns the distance (`+infinity` if no path joins `p` and `q`), the bounds and the
  ///          counters of both searches
  /// \throws std::invalid_argument for a vertex or location `add_source()` would refuse, or a
  ///         negative or infinite `epsilon_rel`
  /// \throws std::runtime_error where `propagate()` would throw it (a distance shorter than the
  ///         straight line between the points)
  template <class PointP, class PointQ, class CGAL_NP_TEMPLATE_PARAMETERS>
  Point_to_point_result shortest_distance_between(const PointP& p, const PointQ& q,
                                                  const CGAL_NP_CLASS& np = parameters::default_values()) const
  {
    return point_to_point(surface_point(p), surface_point(q), np, nullptr);
  }

  /// As `shortest_distance_between()`, and writes the points of the shortest path from `p`
  /// to `q` to `out`: the point of `p` first, then one point per edge it crosses or vertex it
  /// passes, the point of `q` last (nothing if no path joins them).  Its length is the distance.
  template <class PointP, class PointQ, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
  Point_to_point_result shortest_path_between(const PointP& p, const PointQ& q, OutputIterator out,
                                              const CGAL_NP_CLASS& np = parameters::default_values()) const
  {
    const Point_source s = surface_point(p), t = surface_point(q);
    std::vector<Path_event> path;   // from q back to p, which is its last event
    const Point_to_point_result r = point_to_point(s, t, np, &path);
    if(!(r.distance < Surface_mesh_vtp_geodesics_3::internal::infinity<FT>())) return r;
    *out++ = point_of(p);
    Point_visitor<OutputIterator&> visitor{*this, out};
    for(std::size_t i = path.size(); i-- > 1;) report(path[i - 1], visitor);
    if(!(s == t)) *out++ = point_of(q);
    return r;
  }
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
    return user_length(m_result.distance[index(v)]);
  }

  /// The geodesic distance from the point `location` to the nearest source.
  FT distance(const Face_location& location) const
  {
    const Point_source p = query_point(location);
    if(p.is_vertex()) return user_length(m_result.distance[p.vertex]);
    return user_length(field().distance(p.face, p.barycentric));
  }

  /// How far below the exact distance `distance(v)` may be: `0` for the exact
  /// algorithm; with `approximation(epsilon_rel)`, at most `epsilon_rel * distance(v)`
  /// (the error the merges that led to `v` accumulated, up to rounding).
  FT error_bound(vertex_descriptor v) const
  {
    check_up_to_date();
    return user_length(m_result.error_bound[index(v)]);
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
    for(vertex_descriptor v : vertices(m_tm)) put(vdm, v, Value(user_length(m_result.distance[index(v)])));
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
  /// `Surface_mesh_shortest_path` does (the visitor is a model of its
  /// `SurfaceMeshShortestPathVisitor`, and the events are the same):
  /// - `visitor(f, b)` first: the query, `location` as given;
  /// - `visitor(h, t)`: the path crosses the edge of `h` at
  ///   `(1-t) * source(h) + t * target(h)`, leaving the face of `h`;
  /// - `visitor(v)`: the path passes through the vertex `v`, or ends at the source `v`;
  /// - `visitor(f, b)` last: the path ends at the source at `b` in face `f` (a source
  ///   inside a face or on an edge).
  ///
  /// Nothing is reported if no source is reachable.
  /// \returns the distance and the nearest source, as `shortest_distance_to_source_points()`
  template <class Visitor>
  Shortest_path_result shortest_path_sequence_to_source_points(const Face_location& location, Visitor& visitor) const
  {
    field();   // throws before any event if the windows were not kept
    const Shortest_path_result r = result(distance(location), nearest_source(location));
    if(r.second == source_points_end()) return r;
    visitor(location.first, location.second);
    const Point_source p = query_point(location);
    if(p.is_vertex()) trace_from_vertex(p.vertex, r.first, visitor);
    else trace(p.face, p.barycentric, r.first, visitor);
    if(r.first == FT(0)) report_source(source_point(r.second), visitor);   // at a source the walk is empty
    return r;
  }

  /// Reports the shortest path from the vertex `v` to its nearest source to
  /// `visitor`, as the overload taking a location does, beginning with `visitor(v)`.
  /// A source vertex is reported once, as `Surface_mesh_shortest_path` does.
  template <class Visitor>
  Shortest_path_result shortest_path_sequence_to_source_points(vertex_descriptor v, Visitor& visitor) const
  {
    field();
    const Shortest_path_result r = result(distance(v), nearest_source(v));
    if(r.second == source_points_end()) return r;
    visitor(v);
    trace_from_vertex(index(v), r.first, visitor);
    if(r.first == FT(0) && source_point(r.second).vertex != v) report_source(source_point(r.second), visitor);
    return r;
  }

  /// Writes the points of the shortest path from `location` to its nearest
  /// source to `out`, one per event of `shortest_path_sequence_to_source_points()`:
  /// `location` itself first, the source last.  Its length is `distance(location)`.
  /// Writes nothing if no source is reachable.
  /// \returns the distance and the nearest source, as `shortest_distance_to_source_points()`
  template <class OutputIterator>
  Shortest_path_result shortest_path_points_to_source_points(const Face_location& location, OutputIterator out) const
  {
    Point_visitor<OutputIterator> visitor{*this, out};
    return shortest_path_sequence_to_source_points(location, visitor);
  }

  /// Writes the points of the shortest path from the vertex `v` to its
  /// nearest source to `out`: the point of `v` first, the source last.
  template <class OutputIterator>
  Shortest_path_result shortest_path_points_to_source_points(vertex_descriptor v, OutputIterator out) const
  {
    Point_visitor<OutputIterator> visitor{*this, out};
    return shortest_path_sequence_to_source_points(v, visitor);
  }

  /// Writes the isolines of the distance field at `level` to `out` as
  /// `std::vector<Point_3>` polylines (a closed one repeats its first point).
  /// Every point lies on the exact level set; each face is split into
  /// `subdivisions` x `subdivisions` parts to follow the curves.  Levels at
  /// or beyond the bound of a bounded or targeted propagation give nothing.
  /// \tparam OutputIterator an output iterator accepting `std::vector<Point_3>`;
  ///         for a back, front or plain insert iterator or a pointer, a value type
  ///         that does not accept it is refused at compile time (`static_assert`).
  template <class OutputIterator>
  OutputIterator isolines(const FT& level, OutputIterator out, std::size_t subdivisions = 4) const
  {
    static_assert(Output_accepts<OutputIterator, std::vector<Point_3> >::value,
                  "Surface_mesh_vtp_geodesic::isolines(level, out) writes each polyline as std::vector<Point_3>: "
                  "out must accept it (isolines(levels, out), with a range of levels, writes "
                  "std::pair<FT, std::vector<Point_3> >)");
    const FT one[] = { level };
    std::vector<std::pair<FT, std::vector<Point_3> > > lines;
    isolines(one, std::back_inserter(lines), subdivisions);
    for(auto& l : lines) *out++ = std::move(l.second);
    return out;
  }

  /// The isolines of every level of `levels`, written to `out` as
  /// `std::pair<FT, std::vector<Point_3> >` (level, polyline), in the order
  /// of `levels`; faster than one call per level.
  /// \tparam OutputIterator an output iterator accepting `std::pair<FT, std::vector<Point_3> >`;
  ///         for a back, front or plain insert iterator or a pointer, a value type
  ///         that does not accept it (such as `std::vector<Point_3>`, what the
  ///         one-level overload writes) is refused at compile time (`static_assert`).
  template <class LevelRange, class OutputIterator>
  OutputIterator isolines(const LevelRange& levels, OutputIterator out, std::size_t subdivisions = 4,
                          typename std::enable_if<boost::has_range_const_iterator<LevelRange>::value>::type* = nullptr) const
  {
    static_assert(Output_accepts<OutputIterator, std::pair<FT, std::vector<Point_3> > >::value,
                  "Surface_mesh_vtp_geodesic::isolines(levels, out) writes std::pair<FT, std::vector<Point_3> > "
                  "(level, polyline): out must accept it (isolines(level, out), with one level, writes "
                  "std::vector<Point_3>)");
    const Field& f = field();
    std::vector<FT> kept, internal_levels;
    for(const FT& l : levels)
      if(l >= FT(0) && internal_length(l) < m_result.exact_bound) { kept.push_back(l); internal_levels.push_back(internal_length(l)); }
    Surface_mesh_vtp_geodesics_3::internal::Isoline_extraction<FT> extraction(f, static_cast<int>(subdivisions));
    const auto polylines = extraction.run(internal_levels);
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

  /// \name Surface_mesh_shortest_path Vocabulary
  /// The names of CGAL's `Surface_mesh_shortest_path`, over the members above, so that code
  /// written for it compiles here (see the manual, "Migrating from Surface_mesh_shortest_path").
  /// The differences that remain: the distances are computed by `propagate()` or
  /// `build_sequence_tree()`, called explicitly, not by the first query, because the queries are
  /// `const` and may run concurrently (a query before it throws `std::logic_error`); an
  /// unreachable point has distance `+infinity`, not `-1`; a source already added is not added
  /// again; barycentric coordinates are `FT` (`double` for an exact kernel, see `Geom_traits`).
  /// The order of barycentric coordinates, of path points and of visitor events is
  /// `Surface_mesh_shortest_path`'s.
  /// @{

  /// `TriangleMesh`
  typedef TriangleMesh Triangle_mesh;
  /// The ray type of `locate()`: that of the kernel of `Point_3`.
  typedef typename Kernel_traits<Point_3>::Kernel::Ray_3 Ray_3;
  /// The `AABB_tree` traits of `locate()` when none is given.
  typedef AABB_traits<typename Kernel_traits<Point_3>::Kernel,
                      AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> > AABB_face_graph_traits;

  /// Adds `v` as a source; returns an iterator to it (to the existing source if it already is one).
  Source_point_iterator add_source_point(vertex_descriptor v)
  {
    Point_source s;
    s.vertex = index(v);
    return add_and_find(s);
  }

  /// Adds the point of face `f` at barycentric coordinates `b`, as `add_source()`; returns an iterator to it.
  Source_point_iterator add_source_point(face_descriptor f, const Barycentric_coordinates& b)
  {
    return add_and_find(point_source(Face_location(f, b)));
  }

  /// Adds the point `location`; returns an iterator to it.
  Source_point_iterator add_source_point(const Face_location& location) { return add_and_find(point_source(location)); }

  /// Adds every vertex or `Face_location` of [`begin`, `end`); returns an iterator to the source
  /// `*begin` is (`source_points_end()` if the range is empty).
  template <class InputIterator>
  Source_point_iterator add_source_points(InputIterator begin, InputIterator end)
  {
    if(begin == end) return source_points_end();
    const Source_point_iterator first = add_source_point(*begin);
    while(++begin != end) add_source_point(*begin);
    return first;
  }

  /// Removes the source `it` points to.
  void remove_source_point(Source_point_iterator it) { remove(m_request.sources[*it.base()]); }
  /// Removes every source.
  void remove_all_source_points() { clear_sources(); }
  /// Removes every source: the object answers as if it had just been constructed.
  void clear() { clear_sources(); }

  /// `propagate()`, unless the distances are up to date.
  void build_sequence_tree()
  {
    if(!is_up_to_date()) propagate();
  }
  /// `!is_up_to_date()`.
  bool changed_since_last_build() const { return !is_up_to_date(); }

  /// The first source, in the order of `sources()`.
  Source_point_iterator source_points_begin() const
  {
    return Source_point_iterator(boost::counting_iterator<std::size_t>(0), Location_of_source{this});
  }
  /// Past the last source.
  Source_point_iterator source_points_end() const
  {
    return Source_point_iterator(boost::counting_iterator<std::size_t>(sources().size()), Location_of_source{this});
  }
  /// `sources().size()`.
  std::size_t number_of_source_points() const { return sources().size(); }

  /// `distance(v)` and the nearest source (`+infinity` and `source_points_end()` if none is reachable).
  Shortest_path_result shortest_distance_to_source_points(vertex_descriptor v) const
  {
    return result(distance(v), nearest_source(v));
  }

  /// The distance at the point of `f` at `b` and the nearest source.
  Shortest_path_result shortest_distance_to_source_points(face_descriptor f, const Barycentric_coordinates& b) const
  {
    const Face_location location(f, b);
    return result(distance(location), nearest_source(location));
  }

  /// `shortest_path_sequence_to_source_points(Face_location(f, b), visitor)`.
  template <class Visitor>
  Shortest_path_result shortest_path_sequence_to_source_points(face_descriptor f, const Barycentric_coordinates& b,
                                                               Visitor& visitor) const
  {
    return shortest_path_sequence_to_source_points(Face_location(f, b), visitor);
  }

  /// `shortest_path_points_to_source_points(Face_location(f, b), out)`.
  template <class OutputIterator>
  Shortest_path_result shortest_path_points_to_source_points(face_descriptor f, const Barycentric_coordinates& b,
                                                             OutputIterator out) const
  {
    return shortest_path_points_to_source_points(Face_location(f, b), out);
  }

  /// The point of face `f` at barycentric coordinates `b`.
  Point_3 point(face_descriptor f, const Barycentric_coordinates& b) const { return point(face_index(f), b); }

  /// The point `(1-t) * source(h) + t * target(h)`.
  Point_3 point(halfedge_descriptor h, const FT& t) const
  {
    typename Geom_traits::Construct_barycenter_3 barycenter = m_traits.construct_barycenter_3_object();
    return to_point_3(barycenter(traits_point(source(h, m_tm)), FT(1) - t, traits_point(target(h, m_tm)), t));
  }

  /// The point of `v`.
  Point_3 point(vertex_descriptor v) const { return get(m_vpm, v); }

  /// The location of `v` in one of its faces (`null_face()` for an isolated vertex).
  Face_location face_location(vertex_descriptor v) const { return vertex_location(index(v)); }

  /// The location of `(1-t) * source(h) + t * target(h)` in the face of `h` (of its opposite on the border).
  Face_location face_location(halfedge_descriptor h, FT t) const
  {
    if(is_border(h, m_tm)) {
      h = opposite(h, m_tm);
      t = FT(1) - t;
    }
    Barycentric_coordinates b{{FT(0), FT(0), FT(0)}};
    int k = 0;
    for(halfedge_descriptor g : halfedges_around_face(halfedge(face(h, m_tm), m_tm), m_tm)) {
      if(g == h) break;
      ++k;
    }
    b[k] = FT(1) - t;
    b[(k + 1) % 3] = t;
    return Face_location(face(h, m_tm), b);
  }

  /// Fills `tree` with the faces of the mesh, for `locate(p, tree)` and `locate(ray, tree)`
  /// (`Polygon_mesh_processing::build_AABB_tree()`).
  template <class AABBTraits>
  void build_aabb_tree(AABB_tree<AABBTraits>& tree) const
  {
    Polygon_mesh_processing::build_AABB_tree(m_tm, tree, parameters::vertex_point_map(m_vpm));
  }

  /// The location of the point of the mesh nearest to `p` (`Polygon_mesh_processing::locate_with_AABB_tree()`).
  /// Builds an AABB tree: to locate several points, build one with `build_aabb_tree()` and pass it.
  template <class AABBTraits = AABB_face_graph_traits>
  Face_location locate(const Point_3& p) const
  {
    AABB_tree<AABBTraits> tree;
    build_aabb_tree(tree);
    return locate(p, tree);
  }

  /// As `locate(p)`, in `tree`, filled by `build_aabb_tree()`.
  template <class AABBTraits>
  Face_location locate(const Point_3& p, const AABB_tree<AABBTraits>& tree) const
  {
    return to_face_location(Polygon_mesh_processing::locate_with_AABB_tree(
      p, tree, m_tm, parameters::vertex_point_map(m_vpm)));
  }

  /// The location of the first intersection of `ray` with the mesh, or `null_face()` if none.
  template <class AABBTraits = AABB_face_graph_traits>
  Face_location locate(const Ray_3& ray) const
  {
    AABB_tree<AABBTraits> tree;
    build_aabb_tree(tree);
    return locate(ray, tree);
  }

  /// As `locate(ray)`, in `tree`, filled by `build_aabb_tree()`.
  template <class AABBTraits>
  Face_location locate(const Ray_3& ray, const AABB_tree<AABBTraits>& tree) const
  {
    return to_face_location(Polygon_mesh_processing::locate_with_AABB_tree(
      ray, tree, m_tm, parameters::vertex_point_map(m_vpm)));
  }

  /// As `Surface_mesh_shortest_path`'s static functions: the point at `b` in the face `f` of `tm`,
  /// through its internal vertex point map.
  static Point_3 point(face_descriptor f, const Barycentric_coordinates& b, const TriangleMesh& tm)
  {
    return Polygon_mesh_processing::construct_point(Face_location(f, b), tm);
  }
  /// The point `(1-t) * source(h) + t * target(h)` of `tm`.
  static Point_3 point(halfedge_descriptor h, const FT& t, const TriangleMesh& tm)
  {
    typename Kernel_traits<Point_3>::Kernel::Construct_barycenter_3 barycenter;
    return barycenter(get(vertex_point, tm, source(h, tm)), FT(1) - t, get(vertex_point, tm, target(h, tm)), t);
  }
  /// The point of the vertex `v` of `tm`.
  static Point_3 point(vertex_descriptor v, const TriangleMesh& tm) { return get(vertex_point, tm, v); }
  /// @}

  /// The traits object, held by value.
  const Geom_traits& geom_traits() const { return m_traits; }

private:
  typedef typename Geom_traits::Point_3 Traits_point_3;
  typedef typename Kernel_traits<Point_3>::Kernel Point_kernel;
  typedef typename Kernel_traits<Traits_point_3>::Kernel Traits_kernel;
  typedef Surface_mesh_vtp_geodesics_3::internal::Index internal_index;
  typedef Surface_mesh_vtp_geodesics_3::internal::Point_source<FT> Point_source;
  typedef Surface_mesh_vtp_geodesics_3::internal::Compact_triangle_mesh<FT> Mesh;
  typedef Surface_mesh_vtp_geodesics_3::internal::Window_propagation<FT, Geom_traits> Propagation;
  typedef Surface_mesh_vtp_geodesics_3::internal::Propagation_request<FT> Propagation_request;
  typedef Surface_mesh_vtp_geodesics_3::internal::Surface_distance_field<FT> Field;
  typedef Surface_mesh_vtp_geodesics_3::internal::Path_event<FT> Path_event;
  typedef Surface_mesh_vtp_geodesics_3::internal::Descriptor_indices<TriangleMesh, vertex_descriptor> Vertex_indices;
  typedef Surface_mesh_vtp_geodesics_3::internal::Descriptor_indices<TriangleMesh, face_descriptor> Face_indices;
  // In huge pages for a large mesh, as the internal mesh's arrays.
  template <class T>
  using Huge_page_vector = Surface_mesh_vtp_geodesics_3::internal::Huge_page_vector<T>;

  // Whether an output iterator accepts a `Written`, where its type tells:
  // the container's value type for insert iterators, the pointee for a
  // pointer.  Other iterators (streams, function output iterators) are let
  // through: the assignment itself will say.
  template <class OutputIterator, class Written>
  struct Output_accepts : std::true_type {};
  template <class Container, class Written>
  struct Output_accepts<std::back_insert_iterator<Container>, Written>
    : std::is_convertible<Written, typename Container::value_type> {};
  template <class Container, class Written>
  struct Output_accepts<std::front_insert_iterator<Container>, Written>
    : std::is_convertible<Written, typename Container::value_type> {};
  template <class Container, class Written>
  struct Output_accepts<std::insert_iterator<Container>, Written>
    : std::is_convertible<Written, typename Container::value_type> {};
  template <class T, class Written>
  struct Output_accepts<T*, Written> : std::is_assignable<T&, Written> {};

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
    const auto numbering =
      m_mesh.build(m_tm, [this](vertex_descriptor v) { return m_vertex_index.find(v); }, m_vertices.size(),
                   boost::make_function_property_map<vertex_descriptor>([this](vertex_descriptor v) -> decltype(auto) {
                     return traits_point(v);
                   }),
                   m_traits);
    // The internal mesh is renumbered for locality: the descriptors follow.
    Huge_page_vector<vertex_descriptor> given_vertices(m_vertices.size(), Graph_traits::null_vertex());
    given_vertices.swap(m_vertices);
    for(std::size_t i = 0; i < given_vertices.size(); ++i) m_vertices[numbering.vertex[i]] = given_vertices[i];
    for(vertex_descriptor v : vertices(m_tm)) m_vertex_index.set(v, numbering.vertex[m_vertex_index.find(v)]);
    std::vector<face_descriptor> given_faces;
    given_faces.reserve(m_mesh.number_of_faces);
    for(face_descriptor f : faces(m_tm)) given_faces.push_back(f);
    m_faces.resize(m_mesh.number_of_faces);
    m_halfedges.resize(3 * m_mesh.number_of_faces);
    for(std::size_t i = 0; i < m_faces.size(); ++i) {
      const face_descriptor f = given_faces[numbering.input_face[i]];
      m_faces[i] = f;
      m_face_index.set(f, static_cast<internal_index>(i));
      std::size_t k = 3 * i;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm)) m_halfedges[k++] = h;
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
  // The propagation works on the mesh normalized by a power of two (see Compact_triangle_mesh).
  FT internal_length(const FT& d) const { return d * m_mesh.length_scale; }
  FT user_length(const FT& d) const { return d * m_mesh.length_unit; }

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

  // The sources of one field of distance_matrix(), each once, with its first position as given.
  struct Field_sources
  {
    std::vector<Point_source> sources;
    std::vector<std::size_t> positions;   // in the field as given, per source
    std::size_t given = 0;
  };

  void collect_source(const Point_source& s, Field_sources& field) const
  {
    if(std::find(field.sources.begin(), field.sources.end(), s) == field.sources.end()) {
      field.sources.push_back(s);
      field.positions.push_back(field.given);
    }
    ++field.given;
  }
  void collect_sources(vertex_descriptor v, Field_sources& field) const
  {
    Point_source s;
    s.vertex = index(v);
    collect_source(s, field);
  }
  void collect_sources(const Face_location& location, Field_sources& field) const
  {
    collect_source(point_source(location), field);
  }
  void collect_sources(const Source_point& p, Field_sources& field) const
  {
    if(p.is_vertex()) collect_sources(p.vertex, field);
    else collect_sources(p.location, field);
  }
  template <class SourceRange>
  void collect_sources(const SourceRange& range, Field_sources& field,
                       typename std::enable_if<boost::has_range_const_iterator<SourceRange>::value>::type* = nullptr) const
  {
    for(const auto& s : range) collect_sources(s, field);
  }

  Point_source surface_point(vertex_descriptor v) const
  {
    Point_source s;
    s.vertex = index(v);
    return s;
  }
  Point_source surface_point(const Face_location& location) const { return point_source(location); }
  Point_3 point_of(vertex_descriptor v) const { return point(v); }
  Point_3 point_of(const Face_location& location) const { return point(location); }

  // The point of internal vertex v, in the internal mesh's units.
  std::array<FT, 3> internal_point(internal_index v) const
  {
    if(m_vertices[v] == Graph_traits::null_vertex()) return {{FT(0), FT(0), FT(0)}};   // an unused number
    const Traits_point_3 p = traits_point(m_vertices[v]);
    return {{FT(p.x()) * m_mesh.length_scale, FT(p.y()) * m_mesh.length_scale, FT(p.z()) * m_mesh.length_scale}};
  }

  std::array<FT, 3> internal_point(const Point_source& p) const
  {
    return Surface_mesh_vtp_geodesics_3::internal::point_of(m_mesh, [this](internal_index v) { return internal_point(v); }, p);
  }

  // Every distance is the length of a path on the surface, so no shorter than the straight line
  // to its source (less the approximation's error, and rounding: 1e-12 of the length, and a
  // thousand ulps of the two points' coordinates, for points a hair apart).  A shorter one betrays
  // precision FT does not have where the paths run: a window crossing an edge far from both of its
  // ends is placed to the edge's rounding, and faces some 1e16 times longer than the distances
  // across them put their points below that resolution.  It is reported, not returned.
  static bool is_below_straight_line(const FT& d, const std::array<FT, 3>& p, const std::array<FT, 3>& q, const FT& epsilon)
  {
    FT magnitude = FT(0);
    for(int i = 0; i < 3; ++i) magnitude = (std::max)(magnitude, (std::max)(CGAL::abs(p[i]), CGAL::abs(q[i])));
    const FT ulps = FT(1024 * DBL_EPSILON * Surface_mesh_vtp_geodesics_3::internal::relative_precision<FT>());
    return d < Surface_mesh_vtp_geodesics_3::internal::straight_distance(p, q) * (FT(1) - epsilon) * (FT(1) - FT(1e-12)) -
                 ulps * magnitude;
  }
  [[noreturn]] static void throw_lost_precision()
  {
    throw std::runtime_error("Surface_mesh_vtp_geodesic: a distance came out shorter than the straight line to its "
                             "source: the mesh needs more precision than the number type has (faces about 1e16 times "
                             "longer than the distances across them); use a longer one, such as "
                             "Simple_cartesian<CGAL::Gmpfr>");
  }
  void check_straight_line_bound(const Surface_mesh_vtp_geodesics_3::internal::Propagation_result<FT>& result,
                                 const std::vector<Point_source>& sources, const FT& epsilon) const
  {
    std::vector<std::array<FT, 3> > at;
    for(const Point_source& s : sources) at.push_back(internal_point(s));
    for(std::size_t v = 0; v < result.distance.size(); ++v) {
      const internal_index s = result.nearest_source[v];
      if(s == Surface_mesh_vtp_geodesics_3::internal::null_index || !(result.distance[v] < Surface_mesh_vtp_geodesics_3::internal::infinity<FT>()))
        continue;
      if(is_below_straight_line(result.distance[v], internal_point(internal_index(v)), at[s], epsilon)) throw_lost_precision();
    }
  }

  // The point-to-point search from s to t; the path from t back to s goes to `path` if given.
  template <class NamedParameters>
  Point_to_point_result point_to_point(const Point_source& s, const Point_source& t, const NamedParameters& np,
                                       std::vector<Path_event>* path) const
  {
    const auto approximation = merging_tolerance(np, 1e-2);
    auto point = [this](internal_index v) { return internal_point(v); };
    Surface_mesh_vtp_geodesics_3::internal::Point_to_point_search<FT, Geom_traits, decltype(point)> search(m_mesh, m_traits, point);
    Surface_mesh_vtp_geodesics_3::internal::Point_to_point_outcome<FT> o;
    search.run(s, t, approximation, path != nullptr, o);
    if(o.distance < Surface_mesh_vtp_geodesics_3::internal::infinity<FT>() &&
       is_below_straight_line(o.distance, internal_point(s), internal_point(t), FT(0)))
      throw_lost_precision();
    Point_to_point_result r;
    r.distance = user_length(o.distance);
    r.edge_path_bound = user_length(o.edge_path_bound);
    r.traced_bound = user_length(o.traced_bound);
    r.approximate_search = o.approximate_search;
    r.exact_search = o.exact_search;
    r.exact_search_runs = o.exact_search_runs;
    r.approximate_search.preprocessing_time_s = r.exact_search.preprocessing_time_s = m_preprocessing_time_s;
    if(path) path->swap(o.path);
    return r;
  }

  // The approximation's tolerance of the named parameters, checked.
  template <class NamedParameters>
  static Surface_mesh_vtp_geodesics_3::internal::Merging_tolerance<FT> merging_tolerance(const NamedParameters& np,
                                                                                          double default_epsilon)
  {
    namespace vtp_np = Surface_mesh_vtp_geodesics_3::internal_np;
    const double epsilon = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::approximation), default_epsilon);
    const double share = parameters::choose_parameter(parameters::get_parameter(np, vtp_np::approximation_local_share), 0.1);
    if(!(epsilon >= 0.) || !(epsilon < std::numeric_limits<double>::infinity()))
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: approximation(epsilon_rel) needs a finite epsilon_rel >= 0");
    if(!(share > 0.) || !(share <= 1.))
      throw std::invalid_argument("Surface_mesh_vtp_geodesic: approximation_local_share(s) needs 0 < s <= 1");
    Surface_mesh_vtp_geodesics_3::internal::Merging_tolerance<FT> t;
    t.epsilon = FT(epsilon);
    t.local_share = FT(share);
    return t;
  }

  static bool has_parameter(CGAL::internal_np::Param_not_found) { return false; }
  template <class T>
  static bool has_parameter(const T&) { return true; }

  void collect_vertices(CGAL::internal_np::Param_not_found, std::vector<internal_index>&) const {}
  template <class VertexRange>
  void collect_vertices(const std::reference_wrapper<VertexRange>& range, std::vector<internal_index>& out) const
  { collect_vertices(range.get(), out); }
  template <class VertexRange>
  void collect_vertices(const VertexRange& range, std::vector<internal_index>& out) const
  {
    for(vertex_descriptor v : range) out.push_back(index(v));
  }

  std::size_t unreachable_vertices(const Surface_mesh_vtp_geodesics_3::internal::Propagation_result<FT>& result) const
  {
    std::size_t n = 0;
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      if(m_vertices[i] != Graph_traits::null_vertex() &&
         !(result.distance[i] < Surface_mesh_vtp_geodesics_3::internal::infinity<FT>()))
        ++n;
    return n;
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
    const Traits_point_3 p[3] = { traits_point(target(prev(m_halfedges[3 * f], m_tm), m_tm)),
                                  traits_point(target(m_halfedges[3 * f], m_tm)),
                                  traits_point(target(next(m_halfedges[3 * f], m_tm), m_tm)) };
    typename Geom_traits::Construct_barycenter_3 barycenter = m_traits.construct_barycenter_3_object();
    return to_point_3(barycenter(p[0], b[0], p[1], b[1], p[2], b[2]));
  }

  // The point of vertex v for the traits: points of another kernel (an exact
  // one) are converted for the propagation, and its results converted back.
  decltype(auto) traits_point(vertex_descriptor v) const
  {
    if constexpr(std::is_same<Point_3, Traits_point_3>::value) return get(m_vpm, v);
    else return Cartesian_converter<Point_kernel, Traits_kernel>()(get(m_vpm, v));
  }

  Point_3 to_point_3(const Traits_point_3& p) const
  {
    if constexpr(std::is_same<Point_3, Traits_point_3>::value) return p;
    else return Cartesian_converter<Traits_kernel, Point_kernel>()(p);
  }

  // The path from b in f, which is `distance` from its source, to `visitor`.
  // The walk follows the windows' unfoldings; where rounding put those
  // unfoldings away from the mesh (a point taken to lie on the edge of a
  // face beyond a sliver, 1e-9 off it), the points it passes could make a
  // longer polyline: such a path is not taken (see backtrace_shortest_path).
  template <class Visitor>
  void trace(internal_index f, const Barycentric_coordinates& b, const FT& distance, Visitor& visitor) const
  {
    auto is_the_distance_long = [&](const std::vector<Path_event>& events) {
      return field().is_approximate() || !is_longer_than(events, f, b, distance);
    };
    Surface_mesh_vtp_geodesics_3::internal::backtrace_shortest_path(
      field(), f, b, [&](const Path_event& e) { report(e, visitor); }, is_the_distance_long);
  }

  // Whether the path from b in f through the events, on the input's points,
  // is longer than `distance` by more than 1e-10 of it and the rounding of
  // its points (the converse of is_below_straight_line).
  bool is_longer_than(const std::vector<Path_event>& events, internal_index f, const Barycentric_coordinates& b,
                      const FT& distance) const
  {
    auto point = [this](internal_index v) { return internal_point(v); };
    FT magnitude;
    const FT length = Surface_mesh_vtp_geodesics_3::internal::polyline_length(
      m_mesh, point, Surface_mesh_vtp_geodesics_3::internal::point_in_face(m_mesh, point, f, b), events, magnitude);
    const FT ulps = FT(8 * DBL_EPSILON * Surface_mesh_vtp_geodesics_3::internal::relative_precision<FT>()) *
                    FT(double(events.size()));
    return length > internal_length(distance) * (FT(1) + FT(1e-10)) + ulps * magnitude;
  }

  // From v as a corner of one of its faces (an isolated vertex has no path).
  template <class Visitor>
  void trace_from_vertex(internal_index v, const FT& distance, Visitor& visitor) const
  {
    field();
    if(m_mesh.corner_begin[v] == m_mesh.corner_begin[v + 1]) return;
    const internal_index h = m_mesh.corners[m_mesh.corner_begin[v]];
    trace(h / 3, Surface_mesh_vtp_geodesics_3::internal::corner_barycentric<FT>(h), distance, visitor);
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
    void operator()(halfedge_descriptor h, const FT& t) { *out++ = owner.point(h, t); }
    void operator()(vertex_descriptor v) { *out++ = owner.point(v); }
    void operator()(face_descriptor f, const Barycentric_coordinates& b) { *out++ = owner.point(f, b); }
  };

  Source_point_iterator add_and_find(const Point_source& s)
  {
    add(s);
    const auto it = std::find(m_request.sources.begin(), m_request.sources.end(), s);
    return source_points_begin() + (it - m_request.sources.begin());
  }

  // A location of another number type (PMP::locate with an exact kernel) in FT.
  template <class Location>
  static Face_location to_face_location(const Location& l)
  {
    typedef typename std::decay<decltype(l.second[0])>::type Coordinate;
    Barycentric_coordinates b;
    for(int k = 0; k < 3; ++k) {
      if constexpr(std::is_same<Coordinate, FT>::value) b[k] = l.second[k];
      else b[k] = FT(CGAL::to_double(l.second[k]));
    }
    return Face_location(l.first, b);
  }

  Shortest_path_result result(const FT& d, std::size_t nearest) const
  {
    if(nearest == std::size_t(-1))
      return Shortest_path_result(Surface_mesh_vtp_geodesics_3::internal::infinity<FT>(), source_points_end());
    return Shortest_path_result(d, source_points_begin() + static_cast<std::ptrdiff_t>(nearest));
  }

  const Source_point& source_point(Source_point_iterator it) const { return sources()[*it.base()]; }

  template <class Visitor>
  static void report_source(const Source_point& s, Visitor& visitor)
  {
    if(s.is_vertex()) visitor(s.vertex);
    else visitor(s.location.first, s.location.second);
  }

  const TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  Geom_traits m_traits;            // held by value (see CGAL PR #6346)
  Vertex_indices m_vertex_index;
  Face_indices m_face_index;
  Huge_page_vector<vertex_descriptor> m_vertices;       // by internal index
  Huge_page_vector<face_descriptor> m_faces;            // by internal index
  Huge_page_vector<halfedge_descriptor> m_halfedges;    // internal halfedge 3f + k
  Mesh m_mesh;                     // read-only once built: distance_matrix() shares it between threads
  Propagation m_propagation{m_mesh, m_traits};
  Propagation_request m_request;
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
