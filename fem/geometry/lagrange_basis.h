#pragma once
// The tensor-product Lagrange basis of FE_Q(degree), degree 1 or 2, on the equidistant nodes
// 0, 1/degree, .., 1, as plain arithmetic, with FE_Q's own node numbering (hierarchic:
// vertices, lines, interior).  For the evaluations at arbitrary points that run per DEM step or
// per contact (SurfaceQueries; the membrane's point loads and springs, ~500 a solve in the
// physical specimen), where FE_Q::shape_value is a virtual call through its polynomial space.
// The constructor checks the basis against FE_Q::shape_value and shape_grad and throws
// std::logic_error on a difference above 1e-13.
#include <deal.II/base/point.h>

#include <vector>

namespace fem {

/// The 1D Lagrange basis on the nodes 0, 1/degree, .., 1 and its derivative at x.
template <unsigned int degree> inline void lagrange_1d(double x, double *v, double *d);
template <> inline void lagrange_1d<1>(double x, double *v, double *d) {
  v[0] = 1 - x, v[1] = x;
  d[0] = -1, d[1] = 1;
}
template <> inline void lagrange_1d<2>(double x, double *v, double *d) {
  // Nodes 0, 1/2, 1: L_0 = (2x - 1)(x - 1), L_1 = 4x(1 - x), L_2 = x(2x - 1).
  v[0] = (2 * x - 1) * (x - 1), v[1] = 4 * x * (1 - x), v[2] = x * (2 * x - 1);
  d[0] = 4 * x - 3, d[1] = 4 - 8 * x, d[2] = 4 * x - 1;
}
inline void lagrange_1d(unsigned int degree, double x, double *v, double *d) {
  if (degree == 1)
    lagrange_1d<1>(x, v, d);
  else
    lagrange_1d<2>(x, v, d);
}

class LagrangeBasis {
public:
  /// Throws std::logic_error for a degree other than 1 or 2, or a basis that differs from FE_Q.
  explicit LagrangeBasis(unsigned int degree);
  unsigned int degree() const { return degree_; }
  /// Nodes per cell, (degree + 1)^2.
  unsigned int size() const { return static_cast<unsigned int>(fe_node_.size()); }
  /// FE_Q's number of the node (i, j) of the lexicographic order, l = j (degree + 1) + i.
  unsigned int fe_node(unsigned int l) const { return fe_node_[l]; }
  /// N_b(xi) of every node b, in FE_Q's numbering, into N (size() values); returns size().
  unsigned int values(const dealii::Point<2> &xi, double *N) const {
    const unsigned int n = degree_ + 1;
    double v0[3], d0[3], v1[3], d1[3];
    lagrange_1d(degree_, xi[0], v0, d0);
    lagrange_1d(degree_, xi[1], v1, d1);
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        N[fe_node_[j * n + i]] = v0[i] * v1[j];
    return n * n;
  }

private:
  unsigned int degree_;
  std::vector<unsigned int> fe_node_; ///< lexicographic node -> FE_Q node
};

} // namespace fem
