// Must not compile: the propagation refuses exact number types at compile
// time, with a message saying what to use instead (test exact_kernel_is_refused).
// (A mesh with exact points is fine: its default traits are Epick's, see
// test_graph_models.cpp; only traits with an exact FT are refused.)

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

typedef CGAL::Exact_predicates_exact_constructions_kernel Exact_kernel;
typedef CGAL::Surface_mesh<Exact_kernel::Point_3> Exact_mesh;

int main()
{
  Exact_mesh mesh;
  CGAL::Surface_mesh_vtp_geodesic<Exact_mesh, CGAL::Surface_mesh_vtp_geodesic_traits<Exact_kernel> > geodesic(mesh);
  return 0;
}
