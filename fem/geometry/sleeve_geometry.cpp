#include "fem/geometry/sleeve_geometry.h"

#include "fem/geometry/wedge_surface_mesh.h"

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fem {

using namespace dealii;

SleeveGeometry::SleeveGeometry(const Triangulation<2, 3> &tria)
    : manifold_(dynamic_cast<const ChartManifold<2, 3, 3> &>(tria.get_manifold(sleeve_manifold_id))),
      cell_frame_(tria.n_active_cells()), chart_(tria.n_active_cells()) {
  constexpr double pi = 3.14159265358979323846;
  // The chart's frame, read off the manifold: the images of (r, phi, z) = (1, 0, 0), (1, pi/2, 0)
  // and (0, 0, 1) (the last minus the image of the origin, which the check below requires on
  // the axis).
  frame_[0] = manifold_.push_forward(Point<3>(1, 0, 0));
  frame_[1] = manifold_.push_forward(Point<3>(1, 0.5 * pi, 0));
  frame_[2] = manifold_.push_forward(Point<3>(0, 0, 1)) - manifold_.push_forward(Point<3>(0, 0, 0));
  for (const auto &cell : tria.active_cell_iterators()) {
    auto &chart = chart_[cell->active_cell_index()];
    for (unsigned int v = 0; v < 4; ++v) {
      chart[v] = manifold_.pull_back(cell->vertex(v));
      // Unwrap phi relative to vertex 0 (a cell spans at most a quarter turn).
      if (chart[v][1] - chart[0][1] > pi)
        chart[v][1] -= 2.0 * pi;
      else if (chart[v][1] - chart[0][1] < -pi)
        chart[v][1] += 2.0 * pi;
    }
  }
  for (unsigned int c = 0; c < chart_.size(); ++c) {
    CellFrame &f = cell_frame_[c];
    double lo = chart_[c][0][1], hi = lo;
    for (const Point<3> &v : chart_[c])
      lo = std::min(lo, v[1]), hi = std::max(hi, v[1]);
    f.phi = 0.25 * (chart_[c][0][1] + chart_[c][1][1] + chart_[c][2][1] + chart_[c][3][1]);
    f.e_r = std::cos(f.phi) * frame_[0] + std::sin(f.phi) * frame_[1];
    f.e_phi = std::cos(f.phi) * frame_[1] - std::sin(f.phi) * frame_[0];
    const double span = std::max(hi - f.phi, f.phi - lo);
    f.series = span <= 0.2 ? Series::short_range : (span <= 0.8 ? Series::long_range : Series::none);
  }
  // The closed form must reproduce the manifold (see the header).
  for (unsigned int c = 0; c < chart_.size(); ++c)
    for (const Point<2> &xi : {Point<2>(0, 0), Point<2>(1, 0), Point<2>(0, 1), Point<2>(1, 1), Point<2>(0.5, 0.5)}) {
      const ReferencePoint a = evaluate(c, xi), b = evaluate_inline(c, xi);
      const double scale = a.X.norm() + a.dX[0].norm() + a.dX[1].norm();
      const double error = (a.X - b.X).norm() + (a.dX[0] - b.dX[0]).norm() + (a.dX[1] - b.dX[1]).norm();
      if (!(error <= 1e-13 * scale))
        throw std::logic_error("SleeveGeometry: the closed-form cylinder differs from the manifold by " +
                               std::to_string(error) + " m at cell " + std::to_string(c));
    }
}

void SleeveGeometry::reference_box(unsigned int cell, std::array<double, 3> &lo, std::array<double, 3> &hi) const {
  constexpr double two_pi = 6.28318530717958647692;
  double range[3][2]; // r, phi, z: min, max over the vertices
  for (unsigned int k = 0; k < 3; ++k) {
    range[k][0] = range[k][1] = chart_[cell][0][k];
    for (const Point<3> &v : chart_[cell])
      range[k][0] = std::min(range[k][0], v[k]), range[k][1] = std::max(range[k][1], v[k]);
  }
  const auto holds = [](double a, double b, double at) { // a multiple of 2 pi plus `at` in [a, b]
    return std::floor((b - at) / two_pi) * two_pi + at >= a;
  };
  for (unsigned int d = 0; d < 3; ++d) {
    const double c0 = frame_[0][d], c1 = frame_[1][d], A = std::hypot(c0, c1), beta = std::atan2(c1, c0);
    const double a = range[1][0] - beta, b = range[1][1] - beta;
    const double c_max = holds(a, b, 0.0) ? 1.0 : std::max(std::cos(a), std::cos(b));
    const double c_min = holds(a, b, 0.5 * two_pi) ? -1.0 : std::min(std::cos(a), std::cos(b));
    // r > 0: r c is smallest at the largest r where c < 0, at the smallest where c >= 0.
    const double r_lo = range[0][0], r_hi = range[0][1];
    const double ez = frame_[2][d], z0 = range[2][0] * ez, z1 = range[2][1] * ez;
    lo[d] = A * (c_min < 0.0 ? r_hi * c_min : r_lo * c_min) + std::min(z0, z1);
    hi[d] = A * (c_max < 0.0 ? r_lo * c_max : r_hi * c_max) + std::max(z0, z1);
  }
}

ReferencePoint SleeveGeometry::evaluate(unsigned int cell, const Point<2> &xi) const {
  Point<3> chart;
  Tensor<1, 3> dchart[2];
  interpolate_chart(cell, xi, chart, dchart);
  ReferencePoint p;
  p.X = manifold_.push_forward(chart);
  const DerivativeForm<1, 3, 3> G = manifold_.push_forward_gradient(chart);
  Tensor<1, 3> dX_dchart[3];
  for (unsigned int k = 0; k < 3; ++k)
    for (unsigned int i = 0; i < 3; ++i)
      dX_dchart[k][i] = G[i][k];
  dX_dchart[1] *= chart[0] / dX_dchart[1].norm(); // |dX/dphi| = r (see the header)
  for (unsigned int a = 0; a < 2; ++a)
    for (unsigned int k = 0; k < 3; ++k)
      p.dX[a] += dchart[a][k] * dX_dchart[k];
  return p;
}

} // namespace fem
