#include "surface_queries.h"


#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fem {

using namespace dealii;

namespace {
std::array<double, 3> to_array(const Point<3> &p) { return {p[0], p[1], p[2]}; }
} // namespace

SurfaceQueries::SurfaceQueries(const Membrane &membrane)
    : membrane_(membrane), base_fe_(membrane.fe().base_element(0)) {
  nodal_u_.resize(membrane_.n_cells() * membrane_.nodes_per_cell());
  boxes_.resize(membrane_.n_cells());
  update();
  tree_.build(boxes_);
}

void SurfaceQueries::update() {
  const dealii::Vector<double> &u = membrane_.displacement();
  const unsigned int nb = membrane_.nodes_per_cell();
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c) {
    for (unsigned int b = 0; b < nb; ++b)
      for (unsigned int i = 0; i < 3; ++i)
        nodal_u_[c * nb + b][i] = u[membrane_.dof(c, b, i)];
    boxes_[c] = cell_box(c);
  }
  tree_.refit(boxes_);
}

SurfacePoint SurfaceQueries::evaluate(unsigned int cell, const Point<2> &xi) const {
  const ReferencePoint r = membrane_.geometry().evaluate(cell, xi);
  SurfacePoint s;
  s.position = r.X;
  s.tangent[0] = r.dX[0];
  s.tangent[1] = r.dX[1];
  const unsigned int nb = membrane_.nodes_per_cell();
  for (unsigned int b = 0; b < nb; ++b) {
    const Tensor<1, 3> &ub = nodal_u_[cell * nb + b];
    const Tensor<1, 2> g = base_fe_.shape_grad(b, xi);
    s.position += base_fe_.shape_value(b, xi) * ub;
    s.tangent[0] += g[0] * ub;
    s.tangent[1] += g[1] * ub;
  }
  const Tensor<1, 3> n = cross_product_3d(s.tangent[0], s.tangent[1]);
  s.normal = n / n.norm();
  return s;
}

ClosestPoint SurfaceQueries::closest_point_in_cell(unsigned int cell, const Point<3> &p) const {
  // Start from the best of 3 x 3 samples (guards against the wrong local minimum), then
  // projected Gauss-Newton on g(xi) = |x(xi) - p|^2 / 2 with the bounds 0 <= xi <= 1: a
  // coordinate at a bound whose gradient points outward is held, and a step that does not
  // reduce the distance is halved.
  Point<2> xi(0.5, 0.5);
  double best = std::numeric_limits<double>::infinity();
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j) {
      const Point<2> trial(0.5 * i, 0.5 * j);
      const double d2 = (position(cell, trial) - p).norm_square();
      if (d2 < best) {
        best = d2;
        xi = trial;
      }
    }
  SurfacePoint s = evaluate(cell, xi);
  for (unsigned int it = 0; it < 50; ++it) {
    const Tensor<1, 3> d = s.position - p;
    const double g[2] = {d * s.tangent[0], d * s.tangent[1]};
    const double H[2][2] = {{s.tangent[0] * s.tangent[0], s.tangent[0] * s.tangent[1]},
                            {s.tangent[0] * s.tangent[1], s.tangent[1] * s.tangent[1]}};
    bool free[2];
    for (unsigned int a = 0; a < 2; ++a)
      free[a] = !((xi[a] <= 0.0 && g[a] > 0.0) || (xi[a] >= 1.0 && g[a] < 0.0));
    double step[2] = {0.0, 0.0};
    if (free[0] && free[1]) {
      const double det = H[0][0] * H[1][1] - H[0][1] * H[0][1];
      step[0] = -(H[1][1] * g[0] - H[0][1] * g[1]) / det;
      step[1] = -(H[0][0] * g[1] - H[0][1] * g[0]) / det;
    } else if (free[0] || free[1]) {
      const unsigned int a = free[0] ? 0 : 1;
      step[a] = -g[a] / H[a][a];
    } else
      break;
    double lambda = 1.0;
    bool moved = false;
    for (unsigned int halving = 0; halving < 20; ++halving, lambda *= 0.5) {
      Point<2> trial;
      for (unsigned int a = 0; a < 2; ++a)
        trial[a] = std::clamp(xi[a] + lambda * step[a], 0.0, 1.0);
      const SurfacePoint t = evaluate(cell, trial);
      const double d2 = (t.position - p).norm_square();
      if (d2 <= best) {
        moved = (trial - xi).norm() > 1e-15;
        xi = trial;
        s = t;
        best = d2;
        break;
      }
    }
    if (!moved)
      break;
  }
  ClosestPoint r;
  r.cell = cell;
  r.xi = xi;
  r.point = s.position;
  r.normal = s.normal;
  r.distance = std::sqrt(best);
  r.signed_distance = (p - s.position) * s.normal;
  return r;
}

ClosestPoint SurfaceQueries::closest_point(const Point<3> &p) const {
  ClosestPoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  double tree_d2 = 0.0;
  tree_.nearest(
      to_array(p),
      [&](unsigned int c) {
        const ClosestPoint candidate = closest_point_in_cell(c, p);
        const double d2 = candidate.distance * candidate.distance;
        if (d2 < best_d2) {
          best_d2 = d2;
          best = candidate;
        }
        return d2;
      },
      tree_d2);
  return best;
}

std::vector<unsigned int> SurfaceQueries::cells_near(const Point<3> &p, double radius) const {
  return tree_.cells_near(to_array(p), radius);
}

Box SurfaceQueries::cell_box(unsigned int cell) const {
  // Box of a k x k grid of surface points, widened by 1/8 of the largest sample spacing s:
  // an arc of curvature kappa <= 1/s deviates from its chord by at most s^2 kappa / 8 <= s/8.
  const unsigned int k = membrane_.fe().degree + 3;
  Box box;
  box.lo.fill(std::numeric_limits<double>::infinity());
  box.hi.fill(-std::numeric_limits<double>::infinity());
  std::vector<Point<3>> x(k * k);
  for (unsigned int j = 0; j < k; ++j)
    for (unsigned int i = 0; i < k; ++i) {
      x[j * k + i] = position(cell, Point<2>(double(i) / (k - 1), double(j) / (k - 1)));
      for (unsigned int d = 0; d < 3; ++d) {
        box.lo[d] = std::min(box.lo[d], x[j * k + i][d]);
        box.hi[d] = std::max(box.hi[d], x[j * k + i][d]);
      }
    }
  double spacing = 0.0;
  for (unsigned int j = 0; j < k; ++j)
    for (unsigned int i = 0; i + 1 < k; ++i) {
      spacing = std::max(spacing, x[j * k + i].distance(x[j * k + i + 1]));
      spacing = std::max(spacing, x[i * k + j].distance(x[(i + 1) * k + j]));
    }
  for (unsigned int d = 0; d < 3; ++d) {
    box.lo[d] -= spacing / 8.0;
    box.hi[d] += spacing / 8.0;
  }
  return box;
}

double SurfaceQueries::enclosed_volume() const {
  // V = 1/2 sum_cells int_unit (x, y, 0) . (dx/dxi_0 x dx/dxi_1) dxi (oriented outward).
  const QGauss<2> quadrature(membrane_.fe().degree + 2);
  double volume = 0.0;
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c)
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const SurfacePoint s = evaluate(c, quadrature.point(q));
      const Tensor<1, 3> n_area = cross_product_3d(s.tangent[0], s.tangent[1]);
      volume += 0.5 * quadrature.weight(q) * (s.position[0] * n_area[0] + s.position[1] * n_area[1]);
    }
  return volume;
}

} // namespace fem
