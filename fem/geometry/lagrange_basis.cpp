#include "fem/geometry/lagrange_basis.h"

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_tools.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fem {

using namespace dealii;

LagrangeBasis::LagrangeBasis(unsigned int degree) : degree_(degree) {
  if (degree != 1 && degree != 2)
    throw std::logic_error("LagrangeBasis: FE_Q degree " + std::to_string(degree) + " (1 or 2 expected)");
  fe_node_ = FETools::lexicographic_to_hierarchic_numbering<2>(degree);
  const FE_Q<2, 3> fe(degree);
  const unsigned int n = degree + 1;
  for (const Point<2> &xi : {Point<2>(0.2, 0.7), Point<2>(0.9, 0.35), Point<2>(0.5, 0.5), Point<2>(1, 0)}) {
    double v[2][3], d[2][3];
    for (unsigned int a = 0; a < 2; ++a)
      lagrange_1d(degree, xi[a], v[a], d[a]);
    double error = 0.0;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i) {
        const unsigned int b = fe_node_[j * n + i];
        const Tensor<1, 2> g = fe.shape_grad(b, xi);
        error = std::max({error, std::abs(v[0][i] * v[1][j] - fe.shape_value(b, xi)),
                          std::abs(d[0][i] * v[1][j] - g[0]), std::abs(v[0][i] * d[1][j] - g[1])});
      }
    if (!(error <= 1e-13))
      throw std::logic_error("LagrangeBasis: the inline Lagrange basis differs from FE_Q by " + std::to_string(error));
  }
}

} // namespace fem
