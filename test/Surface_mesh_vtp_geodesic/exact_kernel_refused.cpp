// Must not compile: the propagation refuses exact number types at compile
// time, with a message saying what to use instead (test exact_kernel_is_refused).

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_vtp_geodesic.h>

typedef CGAL::Exact_predicates_exact_constructions_kernel Exact_kernel;
typedef CGAL::Surface_mesh<Exact_kernel::Point_3> Exact_mesh;

int main()
{
  Exact_mesh mesh;
  CGAL::Surface_mesh_vtp_geodesic<Exact_mesh> geodesic(mesh);
  return 0;
}
