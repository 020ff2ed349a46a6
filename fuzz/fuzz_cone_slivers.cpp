// libFuzzer target: a cone or saddle point full of slivers.  Unit squares in
// coordinate planes, each spanned by two consecutive half-axes of a chain
// (+x, +y, +z, ...), meet round the origin: closed chains of 3 to 6 squares
// make a vertex of angle sum 3 pi / 2 (a cube's corner), 2 pi (a bent flat
// sheet), 5 pi / 2 or 3 pi (saddles, the monkey saddle of six octant
// faces); open chains of 1 to 5 squares a border corner of angle pi / 2 to
// 5 pi / 2.  Each square is a k x k grid (k = 1 to 3) refined by the
// operations of sliver_meshes.h (edge and face splits down to t = 1e-16,
// flips within a square, flaps on the border), then optionally moved
// rigidly.  Only the origin is curved: the geodesics through it, the
// pseudo-source at a saddle and windows crossing the folds between squares
// are what the flat squares of fuzz_flat_slivers do not have.
//
// The source is a vertex or a point of a face (on its edges, at its corners).
//
// Oracle: unfolded round the origin, the squares of a chain are the
// quadrants of the plane in turn, each cut to [-1, 1]^2, so a point's
// unfolded position is its chart coordinates turned by a quarter turn per
// square: exact.  Between two points whose unfolded directions are less than
// pi apart the geodesic is the straight line in the unfolding (the quadrants
// between them, cut to [-1, 1]^2, hold the segment); otherwise, and as a
// bound always, it runs through the origin, |p| + |q|.  Around a closed
// chain both ways are tried.  Away from the origin the borders are convex
// (corners of pi / 2 and pi), so no geodesic bends at another border vertex.

#include "sliver_meshes.h"

namespace {

using namespace sliver_meshes;

const Axis px{ 0, 1 }, py{ 1, 1 }, pz{ 2, 1 }, mx{ 0, -1 }, my{ 1, -1 }, mz{ 2, -1 };

struct Chain
{
  std::vector<Axis> axes;
  bool closed;
};

// Consecutive half-axes orthogonal, the squares meeting only where they share a ray.
const Chain chains[] = {
  { { px, py, pz }, true },                  // a cube's corner: 3 pi / 2
  { { px, py, pz, my }, true },              // bent along the y axis: 2 pi, flat
  { { px, py, pz, my, mz }, true },          // a saddle: 5 pi / 2
  { { px, py, pz, mx, my, mz }, true },      // the monkey saddle: 3 pi
  { { px, py }, false },                     // open chains: a border corner of pi / 2 ...
  { { px, py, pz }, false },
  { { px, py, pz, mx }, false },
  { { px, py, pz, mx, my }, false },
  { { px, py, pz, mx, my, mz }, false },     // ... to 5 pi / 2
};

int number_of_squares(const Sliver_mesh& m) { return int(m.charts.size()); }
bool is_closed(const Sliver_mesh& m)
{
  const Chart& first = m.charts.front();
  const Chart& last = m.charts.back();
  return last.v.coordinate == first.u.coordinate && last.v.sign == first.u.sign;
}

// A point of square `chart` unfolded into the plane of square 0: turned by
// `chart` quarter turns (square i + 1 follows square i counterclockwise).
Point_2 unfolded(const Point_2& q, int quarter_turns)
{
  double x = q.x(), y = q.y();
  for(int i = 0; i < (quarter_turns % 4 + 4) % 4; ++i) {
    const double t = x;
    x = -y;
    y = t;
  }
  return Point_2(x, y);
}

const double pi = 3.14159265358979323846;

double geodesic_distance(const Sliver_mesh& m, const Place& p, const Place& q)
{
  const Point_2 a = p.at, b = q.at;
  const double ra = std::hypot(a.x(), a.y()), rb = std::hypot(b.x(), b.y());
  double best = ra + rb;   // through the origin
  const int n = number_of_squares(m);
  const int turns[] = { 0, n, -n };
  for(int k = 0; k < (is_closed(m) ? 3 : 1); ++k) {
    // The directions of the two points in the unfolding, from square 0's first axis.
    const int j = q.chart + turns[k];
    const double angle_a = pi / 2 * p.chart + std::atan2(a.y(), a.x());
    const double angle_b = pi / 2 * j + std::atan2(b.y(), b.x());
    if(!(std::abs(angle_b - angle_a) < pi)) continue;
    const Point_2 ua = unfolded(a, p.chart), ub = unfolded(b, j);
    best = (std::min)(best, std::hypot(ua.x() - ub.x(), ua.y() - ub.y()));
  }
  return best;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  // The source first, while there are bytes (an input cut short would
  // otherwise always take vertex 0, the origin, where nothing bends): a
  // vertex, or a point of a face, on its edges and at its corners too.
  const std::uint16_t pick = in.ConsumeIntegral<std::uint16_t>();
  const bool every_source = in.ConsumeBool();
  Source source;
  source.is_vertex = in.ConsumeBool();
  if(!source.is_vertex) {
    source.t = parameter(in);
    source.u = parameter(in);
  }
  const Chain& chain = chains[in.ConsumeIntegralInRange<std::size_t>(0, std::size(chains) - 1)];
  Sliver_mesh m;
  const std::size_t squares = chain.closed ? chain.axes.size() : chain.axes.size() - 1;
  for(std::size_t i = 0; i < squares; ++i)
    m.charts.push_back(Chart{ chain.axes[i], chain.axes[(i + 1) % chain.axes.size()] });
  const int k = in.ConsumeIntegralInRange<int>(1, 3);
  for(int c = 0; c < int(squares); ++c) add_grid(m, c, k, in);
  refine_and_place(m, in);
  if(source.is_vertex) source.vertex = pick % m.placed.size();
  else source.face = pick % m.faces.size();
  check(m, Target{ "fuzz_cone_slivers", geodesic_distance }, source, every_source, in);
  return 0;
}
