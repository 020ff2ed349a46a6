// libFuzzer target: flat unit squares full of the degenerate faces that broke
// exact geodesic codes (the hostile sweep of fuzz/README.md, 2026-12-22, as a
// fuzzer): a k x k grid (k = 1 to 4) of one chart, refined by the operations
// of sliver_meshes.h (edge and face splits down to t = 1e-16, flips, flaps on
// the border) and optionally moved rigidly out of z = 0.
//
// Oracle: on a flat convex domain the geodesic distance is the straight line.
// That needs the surface to be the square itself, without folds or spikes,
// which every operation keeps (sliver_meshes.h).

#include "sliver_meshes.h"

namespace {

using namespace sliver_meshes;

double straight_line(const Sliver_mesh&, const Place& a, const Place& b)
{
  return std::sqrt(CGAL::squared_distance(a.placed, b.placed));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  Sliver_mesh m;
  m.charts.push_back(Chart{ Axis{ 0, 1 }, Axis{ 1, 1 } });   // z = 0
  add_grid(m, 0, in.ConsumeIntegralInRange<int>(1, 4), in);
  refine_and_place(m, in);
  Source source;
  source.vertex = in.ConsumeIntegralInRange<std::size_t>(0, m.placed.size() - 1);
  const bool every_source = m.placed.size() <= 40 && in.ConsumeBool();
  check(m, Target{ "fuzz_flat_slivers", straight_line }, source, every_source, in);
  return 0;
}
