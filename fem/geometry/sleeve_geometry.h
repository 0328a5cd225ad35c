#pragma once
// The exact reference geometry of the sleeve: X(xi) and dX/dxi at any point xi of the unit
// cell, from the CylindricalManifold attached to the mesh.  As in MappingManifold, a cell's
// vertices are pulled back to the chart (r, phi, z), interpolated bilinearly in the chart and
// pushed forward, so X lies exactly on the cylinder.  The derivative is formed here, not taken
// from MappingManifold: deal.II 9.4's CylindricalManifold::push_forward_gradient lacks the
// factor r in its phi column (MappingManifold's Jacobians, and hence its JxW, are then wrong
// by 1/R; checked against differences of push_forward), so only the direction of that column
// is used, with the exact length |dX/dphi| = r.  The test SurfaceQueries.PositionsMatch...
// checks tangents against differences of positions and the total area against theta R H.
//
// Two paths give the same X and dX/dxi.  evaluate() goes through the manifold's virtual
// push_forward / push_forward_gradient (the assembly's set-up uses it, once per quadrature
// point).  evaluate_inline() is the closed form of the same chart, for the coupling's queries
// (every DEM step, many times per particle): with the manifold's frame e_0, e_1 (its phi = 0
// and phi = pi/2 directions; deal.II 9.4 takes e_0 = (-1, -1, 0)/sqrt 2 for the z axis, so the
// chart's phi is NOT the azimuth atan2(y, x)) and its axis e_z through the origin,
//   X = r (cos phi e_0 + sin phi e_1) + z e_z,
//   dX/dr = cos phi e_0 + sin phi e_1,  dX/dphi = r (-sin phi e_0 + cos phi e_1),  dX/dz = e_z,
// the angle's cos and sin by angle addition from the cell's centre (see evaluate_inline).
// The constructor checks the two paths against each other at every cell's vertices and centre
// and throws std::logic_error if they differ by more than 1e-13 R (round-off is ~1e-16 R).
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <cmath>
#include <vector>

namespace fem {

struct ReferencePoint {
  dealii::Point<3> X;        ///< position on the cylinder (m)
  dealii::Tensor<1, 3> dX[2]; ///< dX/dxi_a (m); dX_0 x dX_1 points away from the axis
};

class SleeveGeometry {
public:
  /// The triangulation must carry the sleeve's CylindricalManifold (make_wedge_surface).
  explicit SleeveGeometry(const dealii::Triangulation<2, 3> &tria);
  /// Through the manifold (virtual calls).
  ReferencePoint evaluate(unsigned int cell, const dealii::Point<2> &xi) const;
  /// The closed form: equal to evaluate() to round-off, no virtual calls and no sincos: with
  /// phi = phi_c + delta (phi_c the cell's centre, cos and sin of it kept per cell),
  ///   e_r(phi) = cos delta e_r(phi_c) + sin delta e_phi(phi_c),
  /// cos delta and sin delta by their Taylor series (Horner in delta^2) where the cell spans
  /// |delta| <= 0.8 rad (to delta^18 and delta^17: truncation < 2e-19, below round-off), to
  /// delta^10 and delta^11 where it spans |delta| <= 0.2 rad (the next terms delta^12 / 12! and
  /// delta^13 / 13! < 9e-18, a tenth of half an ulp of cos ~ 1; the default physical mesh's
  /// cells span 0.098 rad: a Horner chain 4 terms shorter, the contact search's ~750
  /// evaluations a step ~5 ns each faster), std::sin / std::cos on coarser cells.  (perf put
  /// the sincos at ~40% of a closest point; without it the physical specimen's contact search
  /// fell by ~7%, the search's other work being most of it.)
  ReferencePoint evaluate_inline(unsigned int cell, const dealii::Point<2> &xi) const {
    dealii::Point<3> chart;
    dealii::Tensor<1, 3> dchart[2];
    interpolate_chart(cell, xi, chart, dchart);
    const CellFrame &f = cell_frame_[cell];
    const double delta = chart[1] - f.phi;
    double c, s;
    if (f.series == Series::short_range) {
      const double d2 = delta * delta;
      c = 1.0 + d2 * (-1.0 / 2 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800)))));
      s = delta * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800))))));
    } else if (f.series == Series::long_range) {
      const double d2 = delta * delta;
      c = 1.0 + d2 * (-1.0 / 2 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 +
          d2 * (1.0 / 479001600 + d2 * (-1.0 / 87178291200 + d2 * (1.0 / 20922789888000.0 + d2 * (-1.0 / 6402373705728000.0)))))))));
      s = delta * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800 +
          d2 * (1.0 / 6227020800 + d2 * (-1.0 / 1307674368000.0 + d2 * (1.0 / 355687428096000.0)))))))));
    } else
      c = std::cos(delta), s = std::sin(delta);
    const dealii::Tensor<1, 3> e_r = c * f.e_r + s * f.e_phi;
    const dealii::Tensor<1, 3> r_e_phi = chart[0] * (c * f.e_phi - s * f.e_r);
    ReferencePoint p;
    p.X = dealii::Point<3>(chart[0] * e_r + chart[2] * frame_[2]);
    for (unsigned int a = 0; a < 2; ++a)
      p.dX[a] = dchart[a][0] * e_r + dchart[a][1] * r_e_phi + dchart[a][2] * frame_[2];
    return p;
  }
  /// A box (m, per axis of space) that holds the cell's reference surface: of
  ///   d . X = r (cos phi d.e_0 + sin phi d.e_1) + z d.e_z = r A_d cos(phi - beta_d) + z d.e_z
  /// over the ranges of r, phi and z (bilinear in xi: their extremes at the vertices), the
  /// cosine's over its argument's interval (1 or -1 where it holds a multiple of 2 pi or an
  /// odd one of pi), times the range of r, plus that of z.  Tight for the sleeve's cells
  /// (r constant, phi along one side, z along the other): the box of the arc times the height.
  void reference_box(unsigned int cell, std::array<double, 3> &lo, std::array<double, 3> &hi) const;
  /// The chart (r, phi, z) of a cell's vertices (m, rad, m), deal.II vertex order, phi
  /// unwrapped relative to vertex 0.
  const std::array<dealii::Point<3>, 4> &chart(unsigned int cell) const { return chart_[cell]; }
  /// The manifold's chart coordinates (r, phi, z) of a point in space, phi in (-pi, pi]:
  /// the inverse of the closed form, r = |(p.e_0, p.e_1)|, phi = atan2(p.e_1, p.e_0), z = p.e_z.
  dealii::Point<3> chart_of(const dealii::Point<3> &p) const {
    const double a = p * frame_[0], b = p * frame_[1];
    return dealii::Point<3>(std::hypot(a, b), std::atan2(b, a), p * frame_[2]);
  }

private:
  /// The bilinear interpolation of the vertex charts (vertex v at (v % 2, v / 2)) and its
  /// derivatives d chart / d xi_a: the one chart both paths push forward.
  void interpolate_chart(unsigned int cell, const dealii::Point<2> &xi, dealii::Point<3> &chart,
                         dealii::Tensor<1, 3> dchart[2]) const {
    const double w[4] = {(1 - xi[0]) * (1 - xi[1]), xi[0] * (1 - xi[1]), (1 - xi[0]) * xi[1], xi[0] * xi[1]};
    const double dw[2][4] = {{-(1 - xi[1]), 1 - xi[1], -xi[1], xi[1]}, {-(1 - xi[0]), -xi[0], 1 - xi[0], xi[0]}};
    chart = dealii::Point<3>();
    dchart[0] = dchart[1] = dealii::Tensor<1, 3>();
    for (unsigned int v = 0; v < 4; ++v) {
      chart += w[v] * chart_[cell][v];
      dchart[0] += dw[0][v] * chart_[cell][v];
      dchart[1] += dw[1][v] * chart_[cell][v];
    }
  }

  /// Which series for cos and sin of phi - phi_c holds over the whole cell: its vertices within
  /// 0.2 rad (short_range) or 0.8 rad (long_range) of phi_c, else none (phi is bilinear in xi,
  /// so its extremes are at the vertices).
  enum class Series { none, short_range, long_range };
  /// Per cell: the chart's phi at its centre, e_r and e_phi there, and its series.
  struct CellFrame {
    double phi = 0.0;
    dealii::Tensor<1, 3> e_r, e_phi;
    Series series = Series::none;
  };

  const dealii::ChartManifold<2, 3, 3> &manifold_;
  std::vector<CellFrame> cell_frame_;
  std::vector<std::array<dealii::Point<3>, 4>> chart_; ///< (r, phi, z) of the vertices, phi unwrapped
  std::array<dealii::Tensor<1, 3>, 3> frame_;          ///< e_0, e_1, e_z of the manifold's chart
};

} // namespace fem
