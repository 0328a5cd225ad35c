#include "sleeve_geometry.h"

#include "wedge_surface_mesh.h"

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
    f.series = std::max(hi - f.phi, f.phi - lo) <= 0.8;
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
