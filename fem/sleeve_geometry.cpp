#include "sleeve_geometry.h"

#include "wedge_surface_mesh.h"

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

namespace fem {

using namespace dealii;

SleeveGeometry::SleeveGeometry(const Triangulation<2, 3> &tria)
    : manifold_(dynamic_cast<const ChartManifold<2, 3, 3> &>(tria.get_manifold(sleeve_manifold_id))),
      chart_(tria.n_active_cells()) {
  constexpr double pi = 3.14159265358979323846;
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
}

ReferencePoint SleeveGeometry::evaluate(unsigned int cell, const Point<2> &xi) const {
  // Bilinear weights of vertex v at (v % 2, v / 2) and their derivatives.
  const double w[4] = {(1 - xi[0]) * (1 - xi[1]), xi[0] * (1 - xi[1]), (1 - xi[0]) * xi[1], xi[0] * xi[1]};
  const double dw[2][4] = {{-(1 - xi[1]), 1 - xi[1], -xi[1], xi[1]}, {-(1 - xi[0]), -xi[0], 1 - xi[0], xi[0]}};
  Point<3> chart;
  Tensor<1, 3> dchart[2];
  for (unsigned int v = 0; v < 4; ++v) {
    chart += w[v] * chart_[cell][v];
    dchart[0] += dw[0][v] * chart_[cell][v];
    dchart[1] += dw[1][v] * chart_[cell][v];
  }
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
