#include "fem/output/membrane_fields.h"

#include <deal.II/base/quadrature_lib.h>

#include <cmath>

namespace fem {

using namespace dealii;

MembraneFields membrane_fields(Membrane &membrane, const Vector<double> &contact_forces) {
  Vector<double> scratch;
  membrane.assemble_residual(membrane.displacement(), scratch); // the stress cache at u

  MembraneFields out;
  const unsigned int n_cells = membrane.n_cells(), n_b = membrane.nodes_per_cell();
  const unsigned int degree = membrane.basis().degree(), n_q = membrane.quadrature_points_per_cell();
  const Vector<double> &u = membrane.displacement();
  out.node_of_dof.assign(membrane.n_dofs(), ~0u);
  std::vector<std::array<global_dof_index, 3>> dofs; // per node: its x, y, z dofs
  for (unsigned int c = 0; c < n_cells; ++c)
    for (unsigned int b = 0; b < n_b; ++b) {
      const global_dof_index x = membrane.dof(c, b, 0);
      if (out.node_of_dof[x] != ~0u)
        continue;
      out.node_of_dof[x] = static_cast<unsigned int>(out.position.size());
      dofs.push_back({x, membrane.dof(c, b, 1), membrane.dof(c, b, 2)});
      Tensor<1, 3> d;
      for (unsigned int i = 0; i < 3; ++i)
        d[i] = u[dofs.back()[i]];
      out.displacement.push_back(d);
      out.position.push_back(membrane.support_points()[x] + d);
    }
  const std::size_t n_nodes = out.position.size();

  // a_I = int N_I dA and n_I = int N_I N dA (N the reference outward normal), at the
  // assembly's quadrature.
  const QGauss<2> quadrature(degree + 1);
  std::vector<Tensor<1, 3>> normal(n_nodes);
  out.area.assign(n_nodes, 0.0);
  std::vector<double> stretch[2] = {std::vector<double>(n_cells, 0.0), std::vector<double>(n_cells, 0.0)};
  double N[9];
  for (unsigned int c = 0; c < n_cells; ++c)
    for (unsigned int q = 0; q < n_q; ++q) {
      const QuadraturePointData &d = membrane.quadrature_data(c, q);
      membrane.basis().values(quadrature.point(q), N);
      const Tensor<1, 3> n = cross_product_3d(d.A[0], d.A[1]);
      for (unsigned int b = 0; b < n_b; ++b) {
        const unsigned int I = out.node_of_dof[membrane.dof(c, b, 0)];
        out.area[I] += N[b] * d.JxW;
        normal[I] += N[b] * d.JxW * n;
      }
      const auto eig = eigenvectors(d.C);
      for (unsigned int i = 0; i < 2; ++i)
        stretch[i][c] += std::sqrt(eig[i].first) / n_q;
    }
  out.contact_pressure.assign(n_nodes, 0.0);
  if (contact_forces.size() == membrane.n_dofs())
    for (std::size_t I = 0; I < n_nodes; ++I) {
      const Tensor<1, 3> f{
          {contact_forces[dofs[I][0]], contact_forces[dofs[I][1]], contact_forces[dofs[I][2]]}};
      out.contact_pressure[I] = (f * normal[I]) / (normal[I] * normal[I]);
    }

  // Quads of the lexicographic node grid (i, j), i along the cell's first axis.
  const unsigned int side = degree + 1;
  const auto node = [&](unsigned int c, unsigned int i, unsigned int j) {
    return out.node_of_dof[membrane.dof(c, membrane.basis().fe_node(j * side + i), 0)];
  };
  for (unsigned int c = 0; c < n_cells; ++c)
    for (unsigned int j = 0; j < degree; ++j)
      for (unsigned int i = 0; i < degree; ++i) {
        out.quads.push_back({node(c, i, j), node(c, i + 1, j), node(c, i + 1, j + 1), node(c, i, j + 1)});
        out.quad_cell.push_back(c);
        out.stretch_1.push_back(stretch[0][c]);
        out.stretch_2.push_back(stretch[1][c]);
      }
  return out;
}

} // namespace fem
