#pragma once
// Small membrane set-ups shared by the fem tests.
#include "fem/membrane/membrane.h"
#include "fem/membrane/membrane_parameters.h"

#include <cmath>

namespace scenes {

constexpr double pi = 3.14159265358979323846;

/// A latex tube R = 50 mm, H = 40 mm, t0 = 0.3 mm, E = 1.4 MPa (mu = E/3), n wedges.
inline fem::MembraneParameters tube(unsigned int n_wedges, unsigned int cells_around, unsigned int cells_along,
                                    unsigned int degree, fem::EdgeCondition edges) {
  fem::MembraneParameters p;
  p.mesh.radius = 0.05;
  p.mesh.height = 0.04;
  p.mesh.n_wedges = n_wedges;
  p.mesh.cells_around = cells_around;
  p.mesh.cells_along_height = cells_along;
  p.mesh.degree = degree;
  p.edges.bottom = edges;
  p.edges.top = edges;
  return p;
}

/// Internal pressure (Pa) that inflates a long tube with fixed length to hoop stretch lambda:
/// p = (mu t0 / R0)(1 - lambda^-4).
inline double inflation_pressure(const fem::MembraneParameters &p, double lambda) {
  return p.material.shear_modulus() * p.material.thickness / p.mesh.radius * (1.0 - std::pow(lambda, -4.0));
}

/// The same relation solved for lambda.
inline double hoop_stretch(const fem::MembraneParameters &p, double internal_pressure) {
  return std::pow(1.0 - internal_pressure * p.mesh.radius / (p.material.shear_modulus() * p.material.thickness), -0.25);
}

/// A smooth, non-trivial displacement field (m) at every node: bulge, twist and stretch.
inline void deform(fem::Membrane &m, double amplitude) {
  const auto &X = m.support_points();
  dealii::Vector<double> &u = m.displacement();
  const double H = m.parameters().mesh.height;
  for (unsigned int c = 0; c < m.n_cells(); ++c)
    for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
      const dealii::Point<3> &x = X[m.dof(c, b, 0)];
      const double s = std::sin(pi * x[2] / H), phi = std::atan2(x[1], x[0]);
      u[m.dof(c, b, 0)] = amplitude * (s * x[0] - 0.3 * x[1] * x[2] / H);
      u[m.dof(c, b, 1)] = amplitude * (s * x[1] + 0.3 * x[0] * x[2] / H);
      u[m.dof(c, b, 2)] = amplitude * (0.2 * x[2] + 0.01 * H * std::cos(3 * phi));
    }
  m.constraints().distribute(u);
}

/// Mean of |x_node| / R over all nodes: the hoop stretch of a uniformly inflated tube.
inline double mean_nodal_stretch(const fem::Membrane &m) {
  const auto &X = m.support_points();
  const auto &u = m.displacement();
  double sum = 0.0;
  unsigned int count = 0;
  for (unsigned int c = 0; c < m.n_cells(); ++c)
    for (unsigned int b = 0; b < m.nodes_per_cell(); ++b) {
      const auto i = m.dof(c, b, 0), j = m.dof(c, b, 1);
      sum += std::hypot(X[i][0] + u[i], X[i][1] + u[j]) / m.parameters().mesh.radius;
      ++count;
    }
  return sum / count;
}

} // namespace scenes
