// Unit tests of fem::SurfaceQueries as the coupling's geometric engine: the inline evaluator
// against deal.II's manifold and FE_Q, the warm-started closest point against the robust one
// and a dense sampling, the linearly moving surface (positions, velocity, boxes) and the
// deformed area against exact results.
#include "fem/geometry/surface_queries.h"
#include "membrane_scenes.h"

#include <deal.II/fe/fe.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

using namespace fem;
using dealii::Point;
using dealii::Tensor;
using dealii::Vector;

namespace {
/// The deal.II path: SleeveGeometry through the manifold's virtual push_forward, plus the
/// displacement through FE_Q::shape_value / shape_grad.
SurfacePoint dealii_evaluate(const Membrane &m, unsigned int cell, const Point<2> &xi) {
  const ReferencePoint r = m.geometry().evaluate(cell, xi);
  const dealii::FiniteElement<2, 3> &fe = m.fe().base_element(0);
  SurfacePoint s;
  s.position = r.X;
  s.tangent[0] = r.dX[0];
  s.tangent[1] = r.dX[1];
  for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
    Tensor<1, 3> ub;
    for (unsigned int i = 0; i < 3; ++i)
      ub[i] = m.displacement()[m.dof(cell, b, i)];
    s.position += fe.shape_value(b, xi) * ub;
    s.tangent[0] += fe.shape_grad(b, xi)[0] * ub;
    s.tangent[1] += fe.shape_grad(b, xi)[1] * ub;
  }
  const Tensor<1, 3> n = cross_product_3d(s.tangent[0], s.tangent[1]);
  s.normal = n / n.norm();
  return s;
}

/// u = a e_r at every node (m): a uniform radial expansion by a.
void expand_radially(Membrane &m, double a) {
  const auto &X = m.support_points();
  for (unsigned int i = 0; i < m.n_dofs(); i += 3) {
    const double r = std::hypot(X[i][0], X[i][1]);
    m.displacement()[i] = a * X[i][0] / r;
    m.displacement()[i + 1] = a * X[i][1] / r;
    m.displacement()[i + 2] = 0.0;
  }
}
} // namespace

// The inline evaluator (closed-form cylinder, lexicographic Lagrange basis) equals the deal.II
// path to 1e-14 relative: both are a few dozen floating-point operations on values of order
// |x| ~ R, so round-off is ~1e-16 |x|; a wrong node ordering or chart frame is O(1).  Cells
// of 30 and 60 degrees take the long series for cos and sin, those of 11.25 degrees (the
// physical specimen's 8 around a 90 degree wedge) the short one (SleeveGeometry::Series).
TEST(SurfaceQueries, InlineEvaluateEqualsDealII) {
  const std::array<std::array<unsigned int, 2>, 3> meshes{{{4, 3}, {1, 6}, {4, 8}}}; // wedges, cells around
  for (const auto &[n, around] : meshes)
    for (unsigned int degree : {1u, 2u}) {
      Membrane m(scenes::tube(n, around, 3, degree, EdgeCondition::free));
      scenes::deform(m, 0.1);
      SurfaceQueries q(m);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> U(0, 1);
      for (unsigned int c = 0; c < m.n_cells(); ++c)
        for (int k = 0; k < 8; ++k) {
          const Point<2> xi = k < 4 ? Point<2>(k % 2, k / 2) : Point<2>(U(rng), U(rng));
          const SurfacePoint a = q.evaluate(c, xi), b = dealii_evaluate(m, c, xi);
          EXPECT_LE(a.position.distance(b.position), 1e-14 * b.position.norm()) << "n " << n << " deg " << degree;
          for (unsigned int t = 0; t < 2; ++t)
            EXPECT_LE((a.tangent[t] - b.tangent[t]).norm(), 1e-14 * b.tangent[t].norm());
          EXPECT_LE((a.normal - b.normal).norm(), 1e-14);
        }
    }
}

// The reference box of a cell holds its surface and is the arc's, not the chord's: the full tube
// of 6 cells around (60 degrees each, vertices at the azimuths 0, 60, ..., 300 degrees) has the
// extremes of x at vertices and those of y inside two cells.  201 x 3 samples of each cell reach every face of its box within R dphi^2 / 8 = 1.7e-7 m
// (dphi = (pi / 3) / 200; tolerance 5e-7 m) and lie inside it to round-off (1e-15 m); the
// chord's box would miss the arc by up to R (1 - cos 30 deg) = 6.7 mm.
TEST(SurfaceQueries, ReferenceBoxIsTheArcs) {
  Membrane m(scenes::tube(1, 6, 1, 1, EdgeCondition::free));
  const SleeveGeometry &g = m.geometry();
  unsigned int interior_extremes = 0;
  for (unsigned int c = 0; c < m.n_cells(); ++c) {
    std::array<double, 3> lo, hi, seen_lo, seen_hi;
    g.reference_box(c, lo, hi);
    seen_lo.fill(1e300);
    seen_hi.fill(-1e300);
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 2; ++j) {
        const Point<3> X = g.evaluate_inline(c, Point<2>(i / 200.0, j / 2.0)).X;
        for (unsigned int d = 0; d < 3; ++d) {
          EXPECT_GE(X[d], lo[d] - 1e-15);
          EXPECT_LE(X[d], hi[d] + 1e-15);
          seen_lo[d] = std::min(seen_lo[d], X[d]), seen_hi[d] = std::max(seen_hi[d], X[d]);
        }
      }
    for (unsigned int d = 0; d < 3; ++d) {
      EXPECT_LE(seen_lo[d] - lo[d], 5e-7) << "cell " << c << " axis " << d;
      EXPECT_LE(hi[d] - seen_hi[d], 5e-7) << "cell " << c << " axis " << d;
    }
    for (unsigned int d = 0; d < 2; ++d) { // an extreme of x or y strictly inside the cell's arc
      double vertex_lo = 1e300, vertex_hi = -1e300;
      for (unsigned int v = 0; v < 4; ++v) {
        const double x = g.evaluate_inline(c, Point<2>(v % 2, v / 2)).X[d];
        vertex_lo = std::min(vertex_lo, x), vertex_hi = std::max(vertex_hi, x);
      }
      interior_extremes += (hi[d] > vertex_hi + 1e-3) + (lo[d] < vertex_lo - 1e-3);
    }
  }
  EXPECT_EQ(interior_extremes, 2u);
}

// The warm-started Gauss-Newton finds what the robust (3 x 3 sampled) one finds, from the
// cheap reference guess and from the previous step's xi after a 1 um move, and nothing of a
// 41 x 41 sampling of the cell is closer.  Both stop when the untaken step, the error left,
// is < 1e-7 in xi, i.e. < 1e-7 |dx/dxi| < 1.5e-9 m here (cells <= 15 mm): the points agree to
// 3e-9 m and the normals to kappa 3e-9 m (kappa < 100 / m).  The distance is stationary at the
// minimum (or at a bound along a held coordinate), so it agrees to ~|dx|^2 / (2d): 1e-12 m.
// The same for one Gauss-Newton step from the last xi (follow), at its first-order tolerance.
TEST(SurfaceQueries, WarmStartClosestPointMatchesRobust) {
  for (unsigned int degree : {1u, 2u}) {
    Membrane m(scenes::tube(4, 6, 6, degree, EdgeCondition::free));
    scenes::deform(m, 0.1);
    SurfaceQueries q(m);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> U(0, 1);
    unsigned int edges = 0;
    for (int k = 0; k < 200; ++k) {
      // Foot points up to 0.2 outside the cell (the minimum is then on its edge), 3 mm off.
      const unsigned int c = static_cast<unsigned int>(U(rng) * m.n_cells());
      const Point<2> foot(1.4 * U(rng) - 0.2, 1.4 * U(rng) - 0.2);
      const SurfacePoint s = q.evaluate(c, foot);
      const Point<3> p = s.position + 3e-3 * (2 * U(rng) - 1) * s.normal;
      const ClosestPoint robust = q.closest_point_in_cell(c, p);
      const ClosestPoint guessed = q.closest_point_in_cell(c, p, q.reference_guess(c, p));
      const Tensor<1, 3> move({U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5});
      const Point<3> p1 = p + 1e-6 * move / move.norm();
      const ClosestPoint robust1 = q.closest_point_in_cell(c, p1);
      const ClosestPoint warm1 = q.closest_point_in_cell(c, p1, robust.xi);
      for (const auto &[w, r, x] : {std::tuple{guessed, robust, p}, std::tuple{warm1, robust1, p1}}) {
        EXPECT_NEAR(w.distance, r.distance, 1e-12);
        EXPECT_LE(w.point.distance(r.point), 3e-9);
        EXPECT_LE((w.normal - r.normal).norm(), 3e-7);
        EXPECT_EQ(w.on_edge, r.on_edge);
        // (p - x) . n: off an edge minimum p - x is not along n, so |dn| d + |dx| ~ 4e-9 m.
        EXPECT_NEAR(w.signed_distance, r.signed_distance, 4e-9);
        double sampled = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= 40; ++i)
          for (int j = 0; j <= 40; ++j)
            sampled = std::min(sampled, x.distance(q.position(c, Point<2>(i / 40.0, j / 40.0))));
        EXPECT_LE(w.distance, sampled + 1e-13);
      }
      // One Gauss-Newton step from the last xi (follow, the coupling's warm path), a
      // coordinate on the cell's boundary held while its gradient points out: the point to
      // first order, off the surface by kappa |dx|^2 / 2 < 5e-11 m for the 1 um move (kappa
      // < 100 / m), so its distance within 1e-10 m; along the surface Gauss-Newton leaves
      // d kappa of the move (its Hessian lacks the curvature term), < 3e-3 100 1e-6 = 3e-7 m
      // (measured 6e-8 m); its normal is the one at the last xi, turned by up to
      // kappa |dx| = 1e-4.
      const ClosestPoint followed = q.follow(c, p1, robust.xi);
      EXPECT_NEAR(followed.distance, robust1.distance, 1e-10);
      EXPECT_LE(followed.point.distance(robust1.point), 3e-7);
      EXPECT_LE((followed.normal - robust1.normal).norm(), 2e-4);
      EXPECT_EQ(followed.on_edge, robust1.on_edge);
      if (std::min(foot[0], foot[1]) < -0.05 || std::max(foot[0], foot[1]) > 1.05) {
        EXPECT_TRUE(guessed.on_edge);
        EXPECT_TRUE(followed.on_edge);
        ++edges;
      }
    }
    EXPECT_GT(edges, 50u); // the bounds logic was exercised
  }
}

// x(xi, t) = X + u_start + (t/T)(u_end - u_start): at t = 0, T/2, T the surface is the static
// surface at u_start, (u_start + u_end)/2, u_end to round-off (1e-15 m, ~100 ulp of |x|);
// the velocity is (u_end - u_start)/T (checked against the static end states, 1e-12 m/s
// against |v| ~ 10 m/s); the boxes contain the surface at 5 times; area and volume follow t.
TEST(SurfaceQueries, MovingSurface) {
  for (unsigned int degree : {1u, 2u}) {
    Membrane m(scenes::tube(4, 4, 3, degree, EdgeCondition::free));
    scenes::deform(m, 0.05);
    const Vector<double> u0 = m.displacement();
    scenes::deform(m, -0.08);
    const Vector<double> u1 = m.displacement();
    Vector<double> mid = u0;
    mid += u1;
    mid *= 0.5;
    auto static_at = [&](const Vector<double> &u) {
      m.displacement() = u;
      return SurfaceQueries(m);
    };
    const SurfaceQueries q0 = static_at(u0), qm = static_at(mid), q1 = static_at(u1);
    const double T = 2e-4;
    SurfaceQueries q(m);
    q.update(u0, u1, T);
    EXPECT_EQ(q.time(), 0.0);
    double motion = 0.0;
    for (unsigned int i = 0; i < m.n_dofs(); i += 3)
      motion = std::max(motion, std::sqrt(std::pow(u1[i] - u0[i], 2) + std::pow(u1[i + 1] - u0[i + 1], 2) +
                                          std::pow(u1[i + 2] - u0[i + 2], 2)));
    EXPECT_NEAR(q.max_node_motion(), motion, 1e-18);
    EXPECT_GT(motion, 1e-3);
    EXPECT_EQ(q0.max_node_motion(), 0.0);

    std::mt19937 rng(23);
    std::uniform_real_distribution<double> U(0, 1);
    for (const auto &[t, reference] : {std::pair{0.0, &q0}, std::pair{0.5 * T, &qm}, std::pair{T, &q1}}) {
      q.set_time(t);
      for (unsigned int c = 0; c < m.n_cells(); ++c)
        for (int k = 0; k < 5; ++k) {
          const Point<2> xi(U(rng), U(rng));
          const SurfacePoint a = q.evaluate(c, xi), b = reference->evaluate(c, xi);
          EXPECT_LE(a.position.distance(b.position), 1e-15);
          EXPECT_LE((a.tangent[0] - b.tangent[0]).norm() + (a.tangent[1] - b.tangent[1]).norm(), 1e-15);
          const Tensor<1, 3> v = (q1.position(c, xi) - q0.position(c, xi)) / T;
          EXPECT_LE((q.velocity(c, xi) - v).norm(), 1e-12);
          EXPECT_EQ(reference->velocity(c, xi).norm(), 0.0);
        }
      EXPECT_NEAR(q.area(), reference->area(), 1e-15 * reference->area());
      EXPECT_NEAR(q.enclosed_volume(), reference->enclosed_volume(), 1e-14 * reference->enclosed_volume());
    }
    q.set_time(3 * T);
    EXPECT_EQ(q.time(), T);
    q.set_time(-T);
    EXPECT_EQ(q.time(), 0.0);

    // Every sampled surface point at every sampled time is inside its cell's box.
    for (int k = 0; k <= 4; ++k) {
      q.set_time(0.25 * k * T);
      for (unsigned int c = 0; c < m.n_cells(); ++c)
        for (int i = 0; i <= 6; ++i)
          for (int j = 0; j <= 6; ++j) {
            const auto near = q.cells_near(q.position(c, Point<2>(i / 6.0, j / 6.0)), 0.0);
            EXPECT_NE(std::find(near.begin(), near.end(), c), near.end()) << "cell " << c << " t " << q.time();
          }
    }
    // Duration 0: static at u_end.
    q.update(u0, u1, 0.0);
    EXPECT_EQ(q.max_node_motion(), 0.0);
    EXPECT_LE(q.position(1, Point<2>(0.3, 0.6)).distance(q1.position(1, Point<2>(0.3, 0.6))), 1e-15);
  }
}

// Undeformed: |dX/dxi_0 x dX/dxi_1| = r (dphi/dxi_0)(dz/dxi_1) is constant on the exact
// cylinder, so A = theta R H to round-off (1e-12 relative).  A uniform radial expansion
// u = a e_r at the nodes is not exact: e_r is interpolated.  On a cell of angle h the
// deformed length along phi is int |R h e_phi(phi) + a d(I e_r)/dxi| dxi.  To first order in
// the interpolation error the component along e_phi adds a h int e_r . (I e_r - e_r) dxi,
// with e_r(phi) . e_r(phi_k) = cos(h (xi - xi_k)):
//   Q1: int sum_k L_k (1 - h^2 (xi - xi_k)^2 / 2) - 1 = -h^2/12,
//   Q2: the h^2 term vanishes (quadratics are interpolated exactly), int sum_k L_k (xi - xi_k)^4
//       = -1/40, so the h^4/24 term gives -h^4/960.
// The component across e_phi adds |b|^2 / (2 R h): for Q1 b = 2 a sin(h/2) sin(phi - phi_mid),
// mean b^2 = a^2 h^4 / 12; for Q2 it is O(a^2 h^8), negligible.  Hence
//   Q1: dA/A = -a h^2 (1 - a / (2R)) / (12 (R + a)),    Q2: dA/A = -a h^4 / (960 (R + a)).
// The terms left out are O(h^2) and O((a/R)^2) relative to these (h = pi/16, a/R = 0.1: below
// 0.5%, checked numerically), so the measured error must match within 2%.  Gauss quadrature
// with degree + 2 points adds < 1e-12 relative.
TEST(SurfaceQueries, AreaUndeformedAndRadialExpansion) {
  for (unsigned int n : {1u, 4u, 12u})
    for (unsigned int degree : {1u, 2u}) {
      Membrane m(scenes::tube(n, n == 1 ? 6 : 3, 3, degree, EdgeCondition::free));
      const double R = m.parameters().mesh.radius, H = m.parameters().mesh.height;
      const double A0 = m.parameters().mesh.wedge_angle() * R * H;
      EXPECT_NEAR(SurfaceQueries(m).area(), A0, 1e-12 * A0) << "n = " << n << ", degree " << degree;
    }
  for (unsigned int degree : {1u, 2u})
    for (unsigned int cells : {8u, 16u}) {
      Membrane m(scenes::tube(4, cells, 2, degree, EdgeCondition::free));
      const double R = m.parameters().mesh.radius, H = m.parameters().mesh.height, a = 0.1 * R;
      const double theta = m.parameters().mesh.wedge_angle(), h = theta / cells;
      expand_radially(m, a);
      const double exact = theta * (R + a) * H;
      const double error = (SurfaceQueries(m).area() - exact) / exact;
      const double predicted = degree == 1 ? -a * h * h * (1 - a / (2 * R)) / (12 * (R + a)) : -a * std::pow(h, 4) / (960 * (R + a));
      std::printf("radial expansion, Q%u, %2u cells: area error %.4e, predicted %.4e\n", degree, cells, error, predicted);
      EXPECT_NEAR(error, predicted, 0.02 * std::abs(predicted));
    }
}
