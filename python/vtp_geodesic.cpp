// The Python module vtp_geodesic: exact geodesic distances on a triangle mesh
// given as NumPy arrays (V, F), in the style of potpourri3d and pygeodesic,
// over CGAL::Surface_mesh_vtp_geodesic.
//
// Every input is checked before any work: a bad array, index, source or
// coordinate raises ValueError with the command-line tool's wording where it
// has one (examples/Surface_mesh_vtp_geodesic/vtp_geodesic_distances.cpp).
// The mesh construction and the propagation run without the GIL; each Solver
// serializes its own calls with a mutex, so several Python threads may share
// one.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;
typedef std::array<std::size_t, 3> Triangle;
typedef std::array<double, 3> Barycentric;

const double infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// (V, F) to a mesh

// A triangle mesh made from the rows of V and F, and where each row went.
struct Soup_mesh
{
  Mesh mesh;
  CGAL::Surface_mesh_vtp_geodesics_3::Triangle_soup_conversion conversion;   // the row of V of every vertex
  std::vector<vertex_descriptor> vertex_of_row;   // row of V -> vertex
  std::vector<face_descriptor> face_of_row;       // row of F -> face
};

// The one conversion from (V, F) to a mesh, the tool's: faces oriented,
// vertices where several fans meet split into one vertex per fan (glued
// back by the geodesic's vertex_index_map); row i of V is vertex i, row j of
// F face j.  What is no orientable surface is refused with the tool's message.
Soup_mesh soup_to_mesh(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles)
{
  Soup_mesh r;
  r.conversion = CGAL::Surface_mesh_vtp_geodesics_3::triangle_soup_to_surface_mesh(points, triangles, r.mesh);
  for(std::size_t i = 0; i < points.size(); ++i) r.vertex_of_row.push_back(vertex_descriptor(static_cast<Mesh::size_type>(i)));
  for(std::size_t j = 0; j < triangles.size(); ++j) r.face_of_row.push_back(face_descriptor(static_cast<Mesh::size_type>(j)));
  return r;
}

// ---------------------------------------------------------------------------
// Reading arrays

std::string shape_of(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array as_n_by_3(py::handle h, const char* name, const char* rows)
{
  const py::array a = py::module_::import("numpy").attr("asarray")(h);
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must be an array of shape (" + rows + ", 3), not " + shape_of(a));
  return a;
}

std::vector<Point_3> read_points(py::handle v)
{
  const py::array a = as_n_by_3(v, "V", "n");
  const py::object numpy = py::module_::import("numpy");
  const char kind = a.dtype().kind();
  if((kind != 'f' && kind != 'i' && kind != 'u') ||
     !numpy.attr("can_cast")(a.dtype(), numpy.attr("float64"), "safe").cast<bool>())
    throw std::invalid_argument("V must hold numbers that convert to float64 without loss, not dtype " +
                                py::str(a.dtype()).cast<std::string>());
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto x = d.unchecked<2>();
  std::vector<Point_3> points;
  points.reserve(static_cast<std::size_t>(x.shape(0)));
  for(py::ssize_t i = 0; i < x.shape(0); ++i) {
    if(!std::isfinite(x(i, 0)) || !std::isfinite(x(i, 1)) || !std::isfinite(x(i, 2)))
      throw std::invalid_argument("V has a coordinate that is not a finite number (row " + std::to_string(i) + ")");
    points.emplace_back(x(i, 0), x(i, 1), x(i, 2));
  }
  return points;
}

template <class Integer>
std::vector<Triangle> read_triangles_as(const py::array& a, std::size_t number_of_points)
{
  const auto f = py::array_t<Integer, py::array::c_style | py::array::forcecast>::ensure(a).template unchecked<2>();
  std::vector<Triangle> triangles(static_cast<std::size_t>(f.shape(0)));
  for(py::ssize_t j = 0; j < f.shape(0); ++j)
    for(int k = 0; k < 3; ++k) {
      const Integer i = f(j, k);
      if constexpr(std::is_signed<Integer>::value)
        if(i < 0) throw std::invalid_argument("F has a negative vertex index (face " + std::to_string(j) + ")");
      if(static_cast<std::uint64_t>(i) >= number_of_points)
        throw std::invalid_argument("F has a face with a vertex index out of range (face " + std::to_string(j) + ": " +
                                    std::to_string(i) + ", V has " + std::to_string(number_of_points) + " rows)");
      triangles[static_cast<std::size_t>(j)][k] = static_cast<std::size_t>(i);
    }
  return triangles;
}

std::vector<Triangle> read_triangles(py::handle f, std::size_t number_of_points)
{
  const py::array a = as_n_by_3(f, "F", "m");
  const char kind = a.dtype().kind();
  if(kind == 'i') return read_triangles_as<std::int64_t>(a, number_of_points);
  if(kind == 'u') return read_triangles_as<std::uint64_t>(a, number_of_points);
  throw std::invalid_argument("F must hold integer vertex indices, not dtype " + py::str(a.dtype()).cast<std::string>());
}

// ---------------------------------------------------------------------------
// Reading sources and query points

// An int or a NumPy integer, not a bool (nor an array, which also has __index__).
bool is_integer(py::handle h)
{
  if(py::isinstance<py::array>(h) && py::reinterpret_borrow<py::array>(h).ndim() > 0) return false;
  return PyIndex_Check(h.ptr()) && !PyBool_Check(h.ptr());
}

bool is_sequence(py::handle h)
{
  return PySequence_Check(h.ptr()) && !PyUnicode_Check(h.ptr()) && !PyBytes_Check(h.ptr());
}

// (face, (b0, b1, b2)): two items, an integer and three of something.
bool is_face_point(py::handle h)
{
  if(!is_sequence(h) || py::len(h) != 2) return false;
  const py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  return is_integer(s[0]) && is_sequence(s[1]) && py::len(s[1]) == 3;
}

long long integer(py::handle h)
{
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(py::int_(py::reinterpret_borrow<py::object>(h)).ptr(), &overflow);
  if(overflow > 0) return std::numeric_limits<long long>::max();
  if(overflow < 0) return std::numeric_limits<long long>::min();
  return i;
}

std::string text_of(py::handle h) { return py::repr(h).cast<std::string>(); }

// A vertex or a point of a face, as given: checked against the mesh later.
struct Point_argument
{
  bool is_vertex = true;
  long long index = 0;        // vertex or face (row of F), saturated
  std::string index_text;     // the index as given
  Barycentric barycentric{{0, 0, 0}};
  std::string text;           // for messages
};

Point_argument read_point(py::handle h, const std::string& what)
{
  Point_argument p;
  p.text = text_of(h);
  if(is_integer(h)) {
    p.index = integer(h);
    p.index_text = py::str(py::int_(py::reinterpret_borrow<py::object>(h))).cast<std::string>();
    return p;
  }
  if(!is_face_point(h))
    throw std::invalid_argument(what + " must be a vertex index or a (face, (b0, b1, b2)) tuple, not " + p.text);
  const py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  p.is_vertex = false;
  p.index = integer(s[0]);
  p.index_text = py::str(py::int_(py::object(s[0]))).cast<std::string>();
  const py::sequence b = py::reinterpret_borrow<py::sequence>(s[1]);
  for(int k = 0; k < 3; ++k) {
    const double x = PyFloat_AsDouble(b[k].ptr());
    if(PyErr_Occurred()) {
      PyErr_Clear();
      throw std::invalid_argument(what + " " + p.text + ": barycentric coordinates must be numbers");
    }
    p.barycentric[k] = x;
  }
  return p;
}

std::vector<Point_argument> read_sources(py::handle h)
{
  std::vector<Point_argument> sources;
  if(is_integer(h) || is_face_point(h)) {
    sources.push_back(read_point(h, "source"));
    return sources;
  }
  if(!is_sequence(h) && !py::isinstance<py::array>(h))
    throw std::invalid_argument("sources must be a vertex index, a (face, (b0, b1, b2)) tuple or a list of them, not " +
                                text_of(h));
  for(py::handle s : py::reinterpret_borrow<py::iterable>(h)) sources.push_back(read_point(s, "source"));
  if(sources.empty()) throw std::invalid_argument("sources is empty: give at least one source");
  return sources;
}

// The tool's --approximate: 0 (exact) or a positive relative error bound.
double read_approximate(const py::object& h)
{
  const double e = PyFloat_AsDouble(h.ptr());
  if(PyErr_Occurred()) PyErr_Clear();
  else if(e >= 0 && e < infinity) return e;   // also refuses NaN
  throw std::invalid_argument("approximate must be a finite non-negative number (0: exact), not " + text_of(h));
}

double read_maximum_distance(const py::object& h)
{
  if(h.is_none()) return infinity;
  const double d = PyFloat_AsDouble(h.ptr());
  if(PyErr_Occurred()) PyErr_Clear();
  else if(d >= 0) return d;   // also refuses NaN
  throw std::invalid_argument("max_distance must be None or a non-negative number, not " + text_of(h));
}

std::vector<double> read_levels(py::handle h, bool& one)
{
  std::vector<double> levels;
  one = !is_sequence(h) && !py::isinstance<py::array>(h);
  py::list items;
  if(one) items.append(h);
  else for(py::handle l : py::reinterpret_borrow<py::iterable>(h)) items.append(l);
  for(py::handle l : items) {
    const double x = PyFloat_AsDouble(l.ptr());
    if(PyErr_Occurred() || std::isnan(x)) {
      PyErr_Clear();
      throw std::invalid_argument("isolines: levels must be numbers, not " + text_of(l));
    }
    levels.push_back(x);
  }
  return levels;
}

py::array_t<double> points_array(const std::vector<Point_3>& points)
{
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t(3)});
  auto x = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < points.size(); ++i)
    for(int k = 0; k < 3; ++k) x(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& v)
{
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// ---------------------------------------------------------------------------
// The solver

namespace vtp = CGAL::Surface_mesh_vtp_geodesics_3::parameters;

class Solver
{
public:
  // The arrays are read with the GIL, the mesh is built without.
  Solver(py::handle v, py::handle f)
  {
    std::vector<Point_3> points = read_points(v);
    std::vector<Triangle> triangles = read_triangles(f, points.size());
    m_triangles = triangles;
    py::gil_scoped_release nogil;
    m_soup.reset(new Soup_mesh(soup_to_mesh(points, triangles)));
    m_geodesic.reset(new Geodesic(m_soup->mesh, CGAL::parameters::vertex_index_map(
                                    CGAL::Surface_mesh_vtp_geodesics_3::soup_vertex_map(m_soup->conversion))));
  }

  // Sets the sources and propagates; the vertex distances, by row of V.
  std::vector<double> distances(const std::vector<Point_argument>& sources, double maximum_distance, bool record_windows,
                                double approximate)
  {
    std::vector<Geodesic::Face_location> locations;   // checked before any change
    for(const Point_argument& s : sources) locations.push_back(location(s, "source"));
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    m_geodesic->clear_sources();
    m_argument_of_source.clear();
    for(std::size_t i = 0; i < sources.size(); ++i) {
      const bool added = sources[i].is_vertex ? m_geodesic->add_source(vertex(sources[i], "source"))
                                              : m_geodesic->add_source(locations[i]);
      if(added) m_argument_of_source.push_back(static_cast<long long>(i));
    }
    m_geodesic->propagate(vtp::maximum_distance(maximum_distance).record_windows(record_windows).approximation(approximate));
    std::vector<double> d;
    d.reserve(m_soup->vertex_of_row.size());
    for(vertex_descriptor w : m_soup->vertex_of_row) d.push_back(m_geodesic->distance(w));
    return d;
  }

  // One independent field per element of `fields`, on `threads` threads (0:
  // every core): a fields x vertices matrix, by row of V.  The solver's own
  // sources and distances are left alone.
  std::vector<double> distance_matrix(const std::vector<std::vector<Point_argument> >& fields, double maximum_distance,
                                      std::size_t threads)
  {
    std::vector<std::vector<Geodesic::Source_point> > sources(fields.size());   // checked before any work
    for(std::size_t k = 0; k < fields.size(); ++k)
      for(const Point_argument& s : fields[k]) {
        Geodesic::Source_point p{Mesh::null_vertex(), Geodesic::Face_location()};
        if(s.is_vertex) p.vertex = vertex(s, "source");
        else p.location = location(s, "source");
        sources[k].push_back(p);
      }
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    const Geodesic::Distance_matrix m =
      m_geodesic->distance_matrix(sources, vtp::maximum_distance(maximum_distance).number_of_threads(threads));
    std::vector<double> d;
    d.reserve(fields.size() * m_soup->vertex_of_row.size());
    for(std::size_t k = 0; k < m.rows; ++k)
      for(vertex_descriptor w : m_soup->vertex_of_row) d.push_back(m.distance(k, std::size_t(w)));
    return d;
  }

  double distance_at(const Point_argument& p)
  {
    const Geodesic::Face_location l = location(p, "distance_at");
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    check_propagated("distance_at");
    return m_geodesic->distance(l);
  }

  std::vector<Point_3> path(const Point_argument& target)
  {
    const Geodesic::Face_location l = location(target, "target");
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    check_propagated("path");
    std::vector<Point_3> points;
    if(target.is_vertex) m_geodesic->shortest_path_points_to_source_points(vertex(target, "target"), std::back_inserter(points));
    else m_geodesic->shortest_path_points_to_source_points(l, std::back_inserter(points));
    return points;
  }

  // The exact distance between p and q by the search between two points, and
  // the path from p to q; the solver's sources and distances are left alone.
  std::pair<double, std::vector<Point_3> > shortest_path_between(const Point_argument& p, const Point_argument& q)
  {
    const Geodesic::Face_location lp = p.is_vertex ? Geodesic::Face_location() : location(p, "p");
    const Geodesic::Face_location lq = q.is_vertex ? Geodesic::Face_location() : location(q, "q");
    const vertex_descriptor vp = p.is_vertex ? vertex(p, "p") : Mesh::null_vertex();
    const vertex_descriptor vq = q.is_vertex ? vertex(q, "q") : Mesh::null_vertex();
    py::gil_scoped_release nogil;
    std::vector<Point_3> points;
    auto out = std::back_inserter(points);
    const Geodesic& g = *m_geodesic;   // const: runs beside the other queries
    const double d = p.is_vertex ? (q.is_vertex ? g.shortest_path_between(vp, vq, out) : g.shortest_path_between(vp, lq, out)).distance
                                 : (q.is_vertex ? g.shortest_path_between(lp, vq, out) : g.shortest_path_between(lp, lq, out)).distance;
    return std::make_pair(d, points);
  }

  // The polylines of each level, in the order of `levels`.
  std::vector<std::vector<std::vector<Point_3> > > isolines(const std::vector<double>& levels)
  {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    check_propagated("isolines");
    // Each distinct level once (one pass for all), then every line to every
    // position where its level was asked.
    std::vector<double> distinct;
    for(double l : levels)
      if(std::find(distinct.begin(), distinct.end(), l) == distinct.end()) distinct.push_back(l);
    std::vector<std::pair<double, std::vector<Point_3> > > lines;
    m_geodesic->isolines(distinct, std::back_inserter(lines));
    std::vector<std::vector<std::vector<Point_3> > > by_level(levels.size());
    for(const auto& line : lines)
      for(std::size_t l = 0; l < levels.size(); ++l)
        if(levels[l] == line.first) by_level[l].push_back(line.second);
    return by_level;
  }

  std::vector<long long> nearest_source()
  {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    check_propagated("nearest_source");
    std::vector<long long> r;
    for(vertex_descriptor w : m_soup->vertex_of_row) {
      const std::size_t s = m_geodesic->nearest_source(w);
      r.push_back(s == std::size_t(-1) ? -1 : m_argument_of_source[s]);
    }
    return r;
  }

  std::vector<double> error_bound()
  {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(m_mutex);
    check_propagated("error_bound");
    std::vector<double> r;
    for(vertex_descriptor w : m_soup->vertex_of_row) r.push_back(m_geodesic->error_bound(w));
    return r;
  }

  py::dict stats()
  {
    CGAL::Surface_mesh_vtp_geodesics_3::Statistics s;
    std::size_t memory = 0;
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(m_mutex);
      check_propagated("stats");
      s = m_geodesic->statistics();
      memory = m_geodesic->memory_bytes();
    }
    py::dict d;
    d["windows_propagated"] = s.windows_propagated;
    d["secondary_propagations"] = s.secondary_propagations;
    d["windows_from_pseudo_sources"] = s.windows_from_pseudo_sources;
    d["pruned_rule_1"] = s.pruned_rule_1;
    d["pruned_rule_2"] = s.pruned_rule_2;
    d["pruned_rule_3"] = s.pruned_rule_3;
    d["pruned_one_angle_one_split"] = s.pruned_one_angle_one_split;
    d["pruned_edge_trimming"] = s.pruned_edge_trimming;
    d["pruned_vertex_check"] = s.pruned_vertex_check;
    d["pruned_repeated_crossing"] = s.pruned_repeated_crossing;
    d["merged_windows"] = s.merged_windows;
    d["pruned_beyond_maximum_distance"] = s.pruned_beyond_maximum_distance;
    d["dropped_degenerate"] = s.dropped_degenerate;
    d["recorded_windows"] = s.recorded_windows;
    d["peak_live_windows"] = s.peak_live_windows;
    d["vertices_popped"] = s.vertices_popped;
    d["pseudo_source_emissions"] = s.pseudo_source_emissions;
    d["preprocessing_time_s"] = s.preprocessing_time_s;
    d["propagation_time_s"] = s.propagation_time_s;
    d["memory_bytes"] = memory;
    return d;
  }

  std::size_t number_of_vertices() const { return m_soup->vertex_of_row.size(); }
  std::size_t number_of_faces() const { return m_triangles.size(); }

private:
  void check_propagated(const char* what) const
  {
    if(!m_geodesic->is_up_to_date())
      throw std::runtime_error(std::string("Solver.") + what + ": call Solver.distances(sources) first");
  }

  vertex_descriptor vertex(const Point_argument& p, const std::string& what) const
  {
    const std::size_t n = m_soup->vertex_of_row.size();
    if(p.index < 0 || static_cast<unsigned long long>(p.index) >= n)
      throw std::invalid_argument(what + " " + p.index_text + " is not a vertex index (the mesh has " +
                                  std::to_string(n) + " vertices)");
    return m_soup->vertex_of_row[static_cast<std::size_t>(p.index)];
  }

  // The checked location of a point argument (of a vertex: in one of its
  // faces), with the tool's messages; the coordinates go from F's vertex
  // order to the face's halfedge order.
  Geodesic::Face_location location(const Point_argument& p, const std::string& what) const
  {
    if(p.is_vertex) return m_geodesic->face_location(vertex(p, what));
    const std::string prefix = what + " " + p.text + ": ";
    const long long nf = static_cast<long long>(m_triangles.size());
    if(p.index < 0 || p.index >= nf)
      throw std::invalid_argument(prefix + "face " + p.index_text + " is not a face index (the mesh has " +
                                  std::to_string(nf) + " faces)");
    const double tolerance = 1e-9;   // the tool's
    double sum = 0;
    for(double b : p.barycentric) {
      if(!std::isfinite(b)) throw std::invalid_argument(prefix + "barycentric coordinates must be finite numbers");
      if(b < -tolerance) throw std::invalid_argument(prefix + "barycentric coordinates must not be negative");
      if(b > 1 + tolerance) throw std::invalid_argument(prefix + "barycentric coordinates must not exceed 1");
      sum += b;
    }
    if(std::abs(sum - 1) > tolerance) throw std::invalid_argument(prefix + "barycentric coordinates must sum to 1");
    const std::size_t row = static_cast<std::size_t>(p.index);
    const face_descriptor f = m_soup->face_of_row[row];
    Barycentric b{{0, 0, 0}};
    int k = 0;
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(halfedge(f, m_soup->mesh), m_soup->mesh)) {
      int j = 0;
      while(j < 3 && m_triangles[row][j] != m_soup->conversion.soup_vertex[std::size_t(source(h, m_soup->mesh))]) ++j;
      if(j == 3) throw std::logic_error("vtp_geodesic: a face differs from its row of F");
      b[k++] = p.barycentric[j];
    }
    return Geodesic::Face_location(f, b);
  }

  std::vector<Triangle> m_triangles;             // F, for the order of barycentric coordinates
  std::unique_ptr<Soup_mesh> m_soup;             // the mesh the geodesic refers to: never moves
  std::unique_ptr<Geodesic> m_geodesic;
  std::vector<long long> m_argument_of_source;   // position in sources() -> position in the caller's sources
  std::mutex m_mutex;
};

} // namespace

PYBIND11_MODULE(vtp_geodesic, m)
{
  m.doc() = R"doc(Exact geodesic distances on triangle meshes (VTP, Qin et al. 2016).

A mesh is two arrays: V, float64 of shape (n, 3), the vertex coordinates, and F,
integer of shape (m, 3), the vertex indices of each triangle; it must be a
manifold, consistently oriented triangle mesh (borders, several components and
isolated vertices are fine). A source or a query point is a vertex index, or a
tuple (face, (b0, b1, b2)) of a row of F and barycentric coordinates on that
row's vertices in F's order (a pair of an integer and three numbers is always
such a point; `sources` may also be a list of them, mixed with vertex indices).
Distances are +inf where no source is reachable. Bad input raises ValueError.

    d = vtp_geodesic.distances(V, F, sources)       # float64 array of length n
    solver = vtp_geodesic.Solver(V, F)              # preprocess once
    d = solver.distances(sources, max_distance=None)
    solver.distance_at(face, (b0, b1, b2)), solver.path(target),
    solver.isolines(levels), solver.nearest_source(), solver.stats()
)doc";

  py::class_<Solver>(m, "Solver", R"doc(A mesh prepared once for several propagations.

Solver(V, F) lays out the faces; distances(sources) propagates from new sources,
and the other methods answer for the sources of the last distances() call.
Calls from several threads are serialized; the propagation releases the GIL.)doc")
    .def(py::init([](py::handle v, py::handle f) { return new Solver(v, f); }), py::arg("V"), py::arg("F"))
    .def("distances",
         [](Solver& s, py::handle sources, py::object max_distance, py::object approximate) {
           const std::vector<Point_argument> parsed = read_sources(sources);
           return vector_array(s.distances(parsed, read_maximum_distance(max_distance), true, read_approximate(approximate)));
         },
         py::arg("sources"), py::kw_only(), py::arg("max_distance") = py::none(), py::arg("approximate") = 0.0,
         R"doc(Propagates from `sources` (a vertex index, a (face, (b0, b1, b2)) tuple, or a list
of them) and returns the distance of every vertex, a float64 array of length n.
With max_distance, vertices farther than it get inf and the propagation stops
there. With approximate=eps > 0, MMP's approximation: every distance d satisfies
d <= D and D - d <= error_bound() <= eps * d, D the exact one. Every later query
refers to these sources.)doc")
    .def("error_bound", [](Solver& s) { return vector_array(s.error_bound()); },
         "For every vertex, the bound of the last distances(): D - d <= error_bound (0 when exact).")
    .def("distance_matrix",
         [](Solver& s, py::handle fields, py::object max_distance, py::handle threads) {
           if(!is_sequence(fields) && !py::isinstance<py::array>(fields))
             throw std::invalid_argument("distance_matrix: fields must be a list of sources, not " + text_of(fields));
           std::vector<std::vector<Point_argument> > parsed;
           for(py::handle f : py::reinterpret_borrow<py::iterable>(fields)) parsed.push_back(read_sources(f));
           if(!is_integer(threads) || integer(threads) < 0 || integer(threads) > 1024)
             throw std::invalid_argument("threads must be an integer from 0 (every core) to 1024, not " + text_of(threads));
           const std::size_t n = s.number_of_vertices();
           const std::vector<double> d =
             s.distance_matrix(parsed, read_maximum_distance(max_distance), static_cast<std::size_t>(integer(threads)));
           py::array_t<double> a({static_cast<py::ssize_t>(parsed.size()), static_cast<py::ssize_t>(n)});
           std::copy(d.begin(), d.end(), a.mutable_data());
           return a;
         },
         py::arg("fields"), py::kw_only(), py::arg("max_distance") = py::none(), py::arg("threads") = 0,
         R"doc(Many independent distance fields at once, on `threads` threads (0, the default: every
core): `fields` is a list whose element k gives the sources of field k (as for
distances(): a vertex index, a (face, (b0, b1, b2)) tuple, or a list of them).
Returns a float64 array of shape (len(fields), n): row k equals, bit for bit,
distances(fields[k]). The solver's own sources and distances are left alone.)doc")
    .def("distance_at",
         [](Solver& s, py::handle face, py::handle barycentric) {
           const py::tuple point = py::make_tuple(face, barycentric);
           if(!is_face_point(point))
             throw std::invalid_argument("distance_at takes a face index and three barycentric coordinates, not " +
                                         text_of(point));
           return s.distance_at(read_point(point, "distance_at"));
         },
         py::arg("face"), py::arg("barycentric"),
         "The distance at the point of row `face` of F with barycentric coordinates `barycentric`.")
    .def("path",
         [](Solver& s, py::handle target) { return points_array(s.path(read_point(target, "target"))); },
         py::arg("target"),
         R"doc(The shortest path from `target` (a vertex index or a (face, (b0, b1, b2)) tuple) to its
nearest source: a float64 array of shape (k, 3), target first, source last, as
long as the distance (empty if no source is reachable).)doc")
    .def("isolines",
         [](Solver& s, py::handle levels) {
           bool one = false;
           const std::vector<double> values = read_levels(levels, one);
           const auto lines = s.isolines(values);
           py::list r;
           for(const auto& level : lines) {
             py::list l;
             for(const auto& line : level) l.append(points_array(line));
             if(one) return l;
             r.append(l);
           }
           return r;
         },
         py::arg("levels"),
         R"doc(The isolines of the distance field: for one level, a list of polylines, each a float64
array of shape (k, 3) (a closed one repeats its first point); for a sequence of
levels, one such list per level, in order. Every point lies on the exact level set.)doc")
    .def("shortest_path_between",
         [](Solver& s, py::handle p, py::handle q) {
           const auto r = s.shortest_path_between(read_point(p, "p"), read_point(q, "q"));
           return py::make_tuple(r.first, points_array(r.second));
         },
         py::arg("p"), py::arg("q"),
         R"doc(The exact geodesic distance between p and q (each a vertex index or a (face, (b0, b1, b2))
tuple) and the shortest path from p to q, as (distance, float64 array of shape
(k, 3), p first, q last), by the search between two points of Surazhsky et al.
2005, Section 5: far cheaper than distances() for one pair. inf and an empty
path if no path joins them. The solver's sources and distances are left alone.)doc")
    .def("nearest_source", [](Solver& s) { return vector_array(s.nearest_source()); },
         R"doc(For every vertex, the position in the last `sources` of its nearest source (an int64
array of length n; -1 where no source is reachable). A source given twice counts
at its first position.)doc")
    .def("stats", &Solver::stats, "The counters and timings of the last propagation, and the memory held (a dict).")
    .def_property_readonly("number_of_vertices", &Solver::number_of_vertices)
    .def_property_readonly("number_of_faces", &Solver::number_of_faces);

  m.def("distances",
        [](py::handle v, py::handle f, py::handle sources, py::object max_distance, py::object approximate) {
          const std::vector<Point_argument> parsed = read_sources(sources);
          const double bound = read_maximum_distance(max_distance), eps = read_approximate(approximate);
          Solver s(v, f);
          return vector_array(s.distances(parsed, bound, false, eps));   // vertex distances only: no windows kept
        },
        py::arg("V"), py::arg("F"), py::arg("sources"), py::kw_only(), py::arg("max_distance") = py::none(),
        py::arg("approximate") = 0.0,
        R"doc(The exact geodesic distance from every vertex of the mesh (V, F) to the nearest of
`sources` (a vertex index, a (face, (b0, b1, b2)) tuple, or a list of them): a
float64 array of length n, inf where no source is reachable. With max_distance,
vertices farther than it get inf and the propagation stops there. With
approximate=eps > 0, MMP's approximation: d <= D and D - d <= eps * d.)doc");
}
