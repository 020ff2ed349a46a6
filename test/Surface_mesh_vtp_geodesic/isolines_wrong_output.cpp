// Must not compile: each isolines() overload refuses, with a message naming
// what it writes, an output iterator whose container holds the other
// overload's value type (test isolines_wrong_output_is_refused).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

#include <iterator>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Surface_mesh_vtp_geodesic<Mesh> Geodesic;

int main()
{
  Mesh mesh;
  Geodesic geodesic(mesh);
  const std::vector<double> levels = { 0.5, 1.0 };
  // Several levels write (level, polyline) pairs, not bare polylines.
  std::vector<std::vector<K::Point_3> > polylines;
  geodesic.isolines(levels, std::back_inserter(polylines));
  // One level writes bare polylines, not pairs.
  std::vector<std::pair<double, std::vector<K::Point_3> > > pairs;
  geodesic.isolines(0.5, std::back_inserter(pairs));
  return 0;
}
