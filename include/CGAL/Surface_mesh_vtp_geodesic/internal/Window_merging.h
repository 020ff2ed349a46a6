// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Window merging of the approximation algorithm (Surazhsky et al. 2005,
// Section 4 and Appendix A): two adjacent windows on one edge are replaced
// by one window over their union whose pseudo-source keeps the distances
// at the two ends, covers both visibility regions and has the smallest
// sigma (Section 4.2).  Its distance function is then nowhere above the two
// it replaces (Appendix A), by at most Delta D below them, and the error it
// carries, xi' = max(xi0, xi1) + Delta D, is accepted only within the
// tolerance relative to the smallest distance over the merged window.
//
// Why that bounds the result: for x in a window w, D(x) <= D_w(x) + xi_w
// (true for exact windows, kept by propagation since a ray adds the same
// length to both sides, and by a merge since D_w' >= D_wi - Delta D on the
// interval of w_i).  Distances only grow along rays, so every descendant of
// w, and every vertex distance it gives, is at least the smallest distance
// of w, against which xi_w <= epsilon was checked: D - D~ <= epsilon D~.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_MERGING_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_MERGING_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_vtp_geodesic/internal/Number_type_limits.h>
#include <CGAL/Surface_mesh_vtp_geodesic/internal/Window.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <algorithm>

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// The tolerances of the approximation: epsilon relative to the distance
// (0: no merging, the exact algorithm), and the share of it one merge may use.
template <class FT>
struct Merging_tolerance
{
  FT epsilon = FT(0);
  FT local_share = FT(0.1);
  FT rounding = FT(0);   // relative slack for the constraints that are tight by construction
  bool active() const { return epsilon > FT(0); }
};

template <class FT>
class Window_merging
{
  typedef internal::Window<FT> Window;

public:
  explicit Window_merging(const Merging_tolerance<FT>& tolerance) : m_tolerance(tolerance) {}

  // Replaces w0 by the merge of w0 and w1, its right neighbour on the same
  // halfedge, if every constraint holds (the merged window's error bound a
  // new entry of `lineages`); w0 is unchanged otherwise.
  bool merge(Window& w0, const Window& w1, Lineage_table<FT>& lineages) const
  {
    const Index source = lineages.source(w0.lineage);
    if(source != lineages.source(w1.lineage)) return false;   // the nearest source of the merged paths must be one
    if(!(w0.py < FT(0)) || !(w1.py < FT(0))) return false;   // pencils along their edge's line
    const FT q0 = w0.b0, q1 = w1.b1, l = q1 - q0;
    // Adjacent or overlapping, left to right: the union has no gap.
    const FT slack = m_tolerance.rounding * (CGAL::abs(q0) + CGAL::abs(q1));
    if(!(w0.b0 <= w1.b0) || !(w1.b0 <= w0.b1 + slack) || !(w0.b1 <= w1.b1) || !(l > FT(0))) return false;
    // VTP keeps overlapping windows, and the ends of the union are those of
    // w0 and w1; Appendix A's premise (each window the smaller at its own
    // end, often false where they overlap) is replaced by checking its
    // conclusion, the merged distances nowhere above those replaced.
    const FT D0 = w0.distance_at_b0(), D1 = w1.distance_at_b1();
    const FT delta = D1 - D0;
    if(!(CGAL::abs(delta) < l)) return false;

    Candidate best;
    consider(point_with_zero_sigma(q0, l, D0, D1), w0, w1, best);
    consider(point_on_line(q0, w0, l, delta, D0, true), w0, w1, best);
    consider(point_on_line(q1, w1, l, delta, D1, false), w0, w1, best);
    if(!best.found) return false;

    Window m = w0;
    m.b0 = q0; m.b1 = q1;
    m.px = best.x; m.py = best.y; m.sigma = best.sigma;
    m.d0 = CGAL::sqrt(square(q0 - m.px) + m.py * m.py);
    m.d1 = CGAL::sqrt(square(q1 - m.px) + m.py * m.py);
    // The rays are new: their boundary keys are unknown (the pairwise rules
    // then use only their pointwise tests).
    m.k0 = -infinity<FT>(); m.k1 = infinity<FT>();
    m.exact0 = m.exact1 = false;

    FT below0, above0, below1, above1;
    difference_range(w0, m, below0, above0);
    difference_range(w1, m, below1, above1);
    const FT nearest = nearest_distance(m);
    const FT round = m_tolerance.rounding * (std::max)(D0, D1);
    // Appendix A: the merged distances are nowhere above those replaced
    // (with visibility, nowhere beyond the edge either: D' <= D'(x) + |x - p|).
    if(above0 > round || above1 > round) return false;
    const FT local = (std::max)((std::max)(below0, below1), FT(0));
    const FT accumulated = (std::max)(lineages.error(w0.lineage), lineages.error(w1.lineage)) + local;
    if(!(local <= m_tolerance.local_share * m_tolerance.epsilon * nearest)) return false;
    if(!(accumulated <= m_tolerance.epsilon * nearest)) return false;
    m.lineage = lineages.make(source, accumulated);
    w0 = m;
    return true;
  }

private:
  struct Point { bool valid; FT x, y, sigma; };
  struct Candidate { bool found = false; FT x, y, sigma; };

  static FT square(const FT& a) { return a * a; }

  static FT distance_at_x(const Window& w, const FT& x)
  { return w.sigma + CGAL::sqrt(square(x - w.px) + w.py * w.py); }

  // sigma' = 0: the pseudo-source at distance D0 from q0 and D1 from q1.
  static Point point_with_zero_sigma(const FT& q0, const FT& l, const FT& D0, const FT& D1)
  {
    const FT x = (D0 * D0 - D1 * D1 + l * l) / (FT(2) * l);
    const FT y2 = D0 * D0 - x * x;
    if(!(y2 > FT(0))) return Point{false, FT(0), FT(0), FT(0)};
    return Point{true, q0 + x, -CGAL::sqrt(y2), FT(0)};
  }

  // The point of the line through the end q (of window w) and w's
  // pseudo-source that keeps both end distances: on that line, at distance
  // t from q, sigma' = D_q - t, and the other end's condition is linear in t.
  static Point point_on_line(const FT& q, const Window& w, const FT& l, const FT& delta, const FT& Dq, bool left)
  {
    const FT ux0 = w.px - q, uy0 = w.py;
    const FT n = CGAL::sqrt(ux0 * ux0 + uy0 * uy0);
    if(!(n > FT(0))) return Point{false, FT(0), FT(0), FT(0)};
    const FT ux = ux0 / n, uy = uy0 / n;
    // left: |q + t u - q1| = D1 - D0 + t; right: |q + t u - q0| = D0 - D1 + t.
    const FT den = left ? FT(2) * (delta + l * ux) : FT(2) * (l * ux + delta);
    const FT num = left ? l * l - delta * delta : delta * delta - l * l;
    if(!(den != FT(0))) return Point{false, FT(0), FT(0), FT(0)};
    const FT t = num / den;
    const FT other = left ? delta + t : t - delta;   // distance to the other end
    if(!(t > FT(0)) || !(other >= FT(0)) || !(Dq - t >= FT(0))) return Point{false, FT(0), FT(0), FT(0)};
    return Point{true, q + t * ux, t * uy, Dq - t};
  }

  // Directionality (below the edge), sigma >= 0, and visibility: the ray
  // from the candidate through q0 (q1) leaves no farther right (left) than
  // w0's (w1's), so the merged pencil covers both.
  void consider(const Point& p, const Window& w0, const Window& w1, Candidate& best) const
  {
    if(!p.valid || !(p.y < FT(0)) || !(p.sigma >= FT(0))) return;
    const FT q0 = w0.b0, q1 = w1.b1;
    const FT m = (q0 - p.x) / -p.y, m0 = (q0 - w0.px) / -w0.py;
    const FT n = (q1 - p.x) / -p.y, n1 = (q1 - w1.px) / -w1.py;
    const FT tol = m_tolerance.rounding * FT(16);
    if(m > m0 + tol * (FT(1) + CGAL::abs(m0))) return;
    if(n < n1 - tol * (FT(1) + CGAL::abs(n1))) return;
    if(best.found && !(p.sigma < best.sigma)) return;
    best.found = true; best.x = p.x; best.y = p.y; best.sigma = p.sigma;
  }

  // The range of D_w - D_m over the interval of w: below is the largest
  // amount m is below w, above the largest amount it is above.  The
  // difference is extremal at the ends or where the rays are parallel,
  // (x - a) c' = +-(x - a') c (the paper's quadratic, factored).
  static void difference_range(const Window& w, const Window& m, FT& below, FT& above)
  {
    const FT a = w.px, c = -w.py, am = m.px, cm = -m.py;
    FT xs[4] = { w.b0, w.b1, w.b0, w.b0 };
    int k = 2;
    if(cm != c) xs[k++] = (a * cm - am * c) / (cm - c);
    xs[k++] = (a * cm + am * c) / (cm + c);
    below = -infinity<FT>();
    above = -infinity<FT>();
    for(int i = 0; i < k; ++i) {
      const FT x = (std::min)((std::max)(xs[i], w.b0), w.b1);
      const FT d = distance_at_x(w, x) - distance_at_x(m, x);
      below = (std::max)(below, d);
      above = (std::max)(above, -d);
    }
  }

  Merging_tolerance<FT> m_tolerance;
};

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_WINDOW_MERGING_H
