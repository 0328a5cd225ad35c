#include "fem/output/membrane_output.h"

#include "fem/membrane/fem_error.h"
#include "fem/output/membrane_fields.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/numerics/data_out.h>

#include <cmath>
#include <fstream>

namespace fem {

using namespace dealii;

void write_membrane_vtu(const Membrane &membrane, const MembraneFields &fields, const std::string &filename) {
  const unsigned int n_cells = membrane.n_cells(), n_q = membrane.quadrature_points_per_cell();
  const double t0 = membrane.parameters().material.thickness;
  const QGauss<2> quadrature(membrane.basis().degree() + 1);
  Vector<double> stretch[2] = {Vector<double>(n_cells), Vector<double>(n_cells)};
  Vector<double> stress[2] = {Vector<double>(n_cells), Vector<double>(n_cells)};
  Vector<double> thickness(n_cells), contact_pressure(n_cells), area(n_cells);
  double N[9];
  for (unsigned int c = 0; c < n_cells; ++c)
    for (unsigned int q = 0; q < n_q; ++q) {
      const QuadraturePointData &d = membrane.quadrature_data(c, q);
      const auto eig = eigenvectors(d.C);
      const double l3 = membrane.material().thickness_stretch(d.C);
      const double J = std::sqrt(eig[0].first * eig[1].first) * l3;
      for (unsigned int i = 0; i < 2; ++i) {
        const Tensor<1, 2> &e = eig[i].second;
        stretch[i][c] += std::sqrt(eig[i].first) / n_q;
        stress[i][c] += eig[i].first * (e * (d.S * e)) / J / n_q;
      }
      thickness[c] += t0 * l3 / n_q;
      area[c] += d.JxW;
      // The nodal contact pressure interpolated, averaged over the cell's reference area.
      membrane.basis().values(quadrature.point(q), N);
      for (unsigned int b = 0; b < membrane.nodes_per_cell(); ++b)
        contact_pressure[c] +=
            N[b] * fields.contact_pressure[fields.node_of_dof[membrane.dof(c, b, 0)]] * d.JxW;
    }
  for (unsigned int c = 0; c < n_cells; ++c)
    contact_pressure[c] /= area[c];

  DataOut<2, 3> data_out;
  data_out.attach_dof_handler(membrane.dof_handler());
  const std::vector<std::string> names(3, "displacement");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(membrane.displacement(), names, DataOut<2, 3>::type_dof_data, vector);
  data_out.add_data_vector(stretch[0], "stretch_1", DataOut<2, 3>::type_cell_data);
  data_out.add_data_vector(stretch[1], "stretch_2", DataOut<2, 3>::type_cell_data);
  data_out.add_data_vector(thickness, "thickness", DataOut<2, 3>::type_cell_data);
  data_out.add_data_vector(stress[0], "stress_1", DataOut<2, 3>::type_cell_data);
  data_out.add_data_vector(stress[1], "stress_2", DataOut<2, 3>::type_cell_data);
  data_out.add_data_vector(contact_pressure, "contact_pressure", DataOut<2, 3>::type_cell_data);
  data_out.build_patches(membrane.mapping(), membrane.fe().degree, DataOut<2, 3>::curved_inner_cells);
  std::ofstream out(filename);
  if (!out)
    throw InputError("membrane output: cannot open '" + filename + "' for writing");
  data_out.write_vtu(out);
}

} // namespace fem
