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
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Vertex_sorted_propagation.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Default.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {

/*!
  \ingroup PkgSurfaceMeshVtpGeodesicRef

  Exact geodesic distances from a set of source vertices to every vertex of a
  triangle mesh, computed by vertex-oriented triangle propagation (VTP, Qin,
  Han, Yu, Yu and Zhang, SIGGRAPH 2016).

  Usage: add sources, call `propagate()`, then query.  Queries are `const`
  and may be called concurrently from several threads.  A vertex that no
  source reaches (another connected component, an isolated vertex) has
  distance `+infinity`.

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
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef Surface_mesh_vtp_geodesics_3::Statistics Statistics;
  /// @}

  static_assert(std::is_floating_point<FT>::value,
                "Surface_mesh_vtp_geodesic: the traits' FT must be a floating-point type "
                "(use Epick or Simple_cartesian<double>)");
  static_assert(std::is_same<typename Geom_traits::Pruning_rules, Surface_mesh_vtp_geodesics_3::Vtp_pruning>::value,
                "Surface_mesh_vtp_geodesic: unknown pruning rule set");

  /// \name Constructors
  /// @{

  /// Prepares the propagation on `tm` with its internal vertex point map.
  explicit Surface_mesh_vtp_geodesic(const TriangleMesh& tm, const Geom_traits& traits = Geom_traits())
    : Surface_mesh_vtp_geodesic(tm, get(vertex_point, tm), traits)
  {}

  /// Prepares the propagation on `tm`; the named parameters `vertex_point_map`
  /// and `geom_traits` are taken from `np`.
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  Surface_mesh_vtp_geodesic(const TriangleMesh& tm, const CGAL_NP_CLASS& np)
    : Surface_mesh_vtp_geodesic(tm,
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                     get_const_property_map(vertex_point, tm)),
        parameters::choose_parameter<Geom_traits>(parameters::get_parameter(np, internal_np::geom_traits)))
  {}

  Surface_mesh_vtp_geodesic(const TriangleMesh& tm, Vertex_point_map vpm, const Geom_traits& traits)
    : m_tm(tm), m_traits(traits),
      m_vertex_index(get(Vertex_index_tag(), tm))
  {
    const auto start = std::chrono::steady_clock::now();
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(tm)) put(m_vertex_index, v, i++);
    m_mesh.build(tm, m_vertex_index, vpm, m_traits);
    m_preprocessing_time_s = seconds_since(start);
  }

  // The propagation refers to the internal mesh: not copyable.
  Surface_mesh_vtp_geodesic(const Surface_mesh_vtp_geodesic&) = delete;
  Surface_mesh_vtp_geodesic& operator=(const Surface_mesh_vtp_geodesic&) = delete;
  /// @}

  /// \name Sources
  /// @{

  /// Adds `v` as a source; returns `false` if it already is one.
  bool add_source(vertex_descriptor v)
  {
    const internal_index i = index(v);
    if(std::find(m_sources.begin(), m_sources.end(), i) != m_sources.end()) return false;
    m_sources.push_back(i);
    m_source_vertices.push_back(v);
    m_up_to_date = false;
    return true;
  }

  /// Adds every vertex of `range` as a source.
  template <class VertexRange>
  void add_sources(const VertexRange& range)
  {
    for(vertex_descriptor v : range) add_source(v);
  }

  /// Removes the source `v`; returns `false` if it was not a source.
  bool remove_source(vertex_descriptor v)
  {
    const auto it = std::find(m_source_vertices.begin(), m_source_vertices.end(), v);
    if(it == m_source_vertices.end()) return false;
    m_sources.erase(m_sources.begin() + (it - m_source_vertices.begin()));
    m_source_vertices.erase(it);
    m_up_to_date = false;
    return true;
  }

  void clear_sources()
  {
    m_sources.clear();
    m_source_vertices.clear();
    m_up_to_date = false;
  }

  const std::vector<vertex_descriptor>& sources() const { return m_source_vertices; }
  /// @}

  /// \name Propagation
  /// @{

  /// Computes the distances from the current sources.  The window storage of
  /// an earlier call is reused, so repeated calls do not grow memory.
  ///
  /// Named parameter: `Surface_mesh_vtp_geodesics_3::parameters::maximum_distance(d)`
  /// stops the wavefront at radius `d`: vertices farther than `d` get
  /// `+infinity`, the others their exact distance.
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  void propagate(const CGAL_NP_CLASS& np = parameters::default_values())
  {
    const FT maximum_distance = parameters::choose_parameter(
      parameters::get_parameter(np, Surface_mesh_vtp_geodesics_3::internal_np::maximum_distance),
      std::numeric_limits<FT>::infinity());
    const auto start = std::chrono::steady_clock::now();
    m_statistics = Statistics();
    m_statistics.preprocessing_time_s = m_preprocessing_time_s;
    m_propagation.run(m_sources, maximum_distance, m_distance, m_nearest_source, m_statistics);
    m_statistics.propagation_time_s = seconds_since(start);
    m_up_to_date = true;
  }

  /// `true` if `propagate()` ran since the sources last changed.
  bool is_up_to_date() const { return m_up_to_date; }
  /// @}

  /// \name Queries
  /// \pre `is_up_to_date()`
  /// @{

  /// The geodesic distance from `v` to the nearest source; `+infinity` if unreachable.
  FT distance(vertex_descriptor v) const
  {
    check_up_to_date();
    return m_distance[index(v)];
  }

  /// The position in `sources()` of the source nearest to `v` (a geodesic
  /// Voronoi label), or `std::size_t(-1)` if no source reaches `v`.  Where two
  /// sources are equally near, either may be reported.
  std::size_t nearest_source(vertex_descriptor v) const
  {
    check_up_to_date();
    const internal_index s = m_nearest_source[index(v)];
    return s == Surface_mesh_vtp_geodesics_3::internal::null_index ? std::size_t(-1) : std::size_t(s);
  }

  /// Writes the distance of every vertex into `vdm`, a writable property map
  /// with key type `vertex_descriptor` and a value type constructible from `FT`.
  template <class VertexDistanceMap>
  void fill_vertex_distances(VertexDistanceMap vdm) const
  {
    check_up_to_date();
    typedef typename boost::property_traits<VertexDistanceMap>::value_type Value;
    for(vertex_descriptor v : vertices(m_tm)) put(vdm, v, Value(m_distance[index(v)]));
  }

  /// Counters and timings of the last `propagate()`.
  const Statistics& statistics() const { return m_statistics; }
  /// @}

  const Geom_traits& geom_traits() const { return m_traits; }

private:
  typedef Surface_mesh_vtp_geodesics_3::internal::Index internal_index;
  typedef CGAL::dynamic_vertex_property_t<std::size_t> Vertex_index_tag;
  typedef typename boost::property_map<TriangleMesh, Vertex_index_tag>::const_type Vertex_index_map;

  static double seconds_since(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  internal_index index(vertex_descriptor v) const { return static_cast<internal_index>(get(m_vertex_index, v)); }

  void check_up_to_date() const
  {
    if(!m_up_to_date)
      throw std::logic_error("Surface_mesh_vtp_geodesic: call propagate() after changing the sources");
  }

  const TriangleMesh& m_tm;
  Geom_traits m_traits;            // held by value (see CGAL PR #6346)
  Vertex_index_map m_vertex_index;
  Surface_mesh_vtp_geodesics_3::internal::Compact_triangle_mesh<FT> m_mesh;
  Surface_mesh_vtp_geodesics_3::internal::Vertex_sorted_propagation<FT, Geom_traits> m_propagation{m_mesh, m_traits};
  std::vector<internal_index> m_sources;
  std::vector<vertex_descriptor> m_source_vertices;
  std::vector<FT> m_distance;
  std::vector<internal_index> m_nearest_source;
  Statistics m_statistics;
  double m_preprocessing_time_s = 0;
  bool m_up_to_date = false;
};

} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_SURFACE_MESH_VTP_GEODESIC_H
