// SparseLU's two back-ends, the band (Cuthill-McKee + dense band LU with row interchanges) and
// UMFPACK, on the membrane's tangent and on matrices that need the interchanges.
#include "fem/membrane/fem_error.h"
#include "fem/membrane/membrane.h"
#include "fem/solvers/sparse_lu.h"
#include "membrane_scenes.h"

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fem;
using dealii::SparseMatrix;
using dealii::Vector;

namespace {
double max_abs(const Vector<double> &v) { return v.linfty_norm(); }

/// |A x - b|_inf / (|A|_inf |x|_inf): the backward error, ~n eps for a stable LU.
double backward_error(const SparseMatrix<double> &A, const Vector<double> &x, const Vector<double> &b) {
  Vector<double> r(b.size());
  A.vmult(r, x);
  r -= b;
  return max_abs(r) / (A.linfty_norm() * max_abs(x));
}

/// The physical specimen's membrane (8 x 21 cells of 10 mm, degree 1, sealed) under the vacuum,
/// bulged and twisted, with a stiff contact spring on every cell: the Newton's tangent in shear.
struct SpecimenTangent {
  MembraneParameters p;
  std::unique_ptr<Membrane> m;
  dealii::SparsityPattern pattern_copy;
  SparseMatrix<double> K;
  Vector<double> r;
  SpecimenTangent() {
    p = scenes::tube(4, 8, 21, 1, EdgeCondition::sealed);
    p.mesh.radius = 0.0505;
    p.mesh.height = 0.2;
    m = std::make_unique<Membrane>(p);
    scenes::deform(*m, 0.02);
    MembraneLoads loads;
    loads.pressure = 80e3;
    for (unsigned int c = 0; c < m->n_cells(); c += 1) {
      PointSpring s;
      s.cell = c;
      s.xi = dealii::Point<2>(0.3, 0.6);
      for (unsigned int i = 0; i < 3; ++i)
        s.stiffness[i][i] = 1e5;
      loads.springs.push_back(s);
    }
    m->set_loads(loads);
    K.reinit(m->sparsity_pattern());
    m->assemble_system(m->displacement(), K, r);
  }
};
} // namespace

// Both back-ends solve the tangent to round-off: backward error below 1e-13 (LU with partial
// pivoting: ~n eps growth-free, n = 594, eps 2.2e-16, ~1.3e-13 at worst; measured ~1e-17), and
// agree with each other within the tangent's conditioning (1e-9 relative: cond ~1e5 here, the
// springs 1e5 N/m against the latex's E t = 420 N/m).
TEST(SparseLU, BandAndUmfpackSolveTheMembraneTangent) {
  SpecimenTangent t;
  Vector<double> x[2];
  const SparseLU::Method methods[2] = {SparseLU::Method::band, SparseLU::Method::umfpack};
  for (unsigned int k = 0; k < 2; ++k) {
    SparseLU lu(methods[k]);
    lu.factorize(t.K);
    EXPECT_EQ(lu.method(), methods[k]);
    x[k] = t.r;
    lu.solve(x[k]);
    const double e = backward_error(t.K, x[k], t.r);
    std::printf("%s: backward error %.2e (kl %u, ku %u, n %u)\n", k == 0 ? "band" : "umfpack", e,
                lu.lower_bandwidth(), lu.upper_bandwidth(), t.K.m());
    EXPECT_LT(e, 1e-13);
    // A second factorisation on the same pattern reuses the analysis and gives the same answer.
    lu.factorize(t.K);
    Vector<double> again = t.r;
    lu.solve(again);
    again -= x[k];
    EXPECT_EQ(max_abs(again), 0.0);
  }
  Vector<double> d = x[0];
  d -= x[1];
  std::printf("band vs umfpack: max |x_band - x_umfpack| / max |x| = %.2e\n", max_abs(d) / max_abs(x[1]));
  EXPECT_LT(max_abs(d), 1e-9 * max_abs(x[1]));
}

// The automatic choice takes the band for the physical specimen's membrane, whose bandwidth
// after Cuthill-McKee is about two rings of nodes (9 nodes x 3 dofs x 2 = 54, measured 56; 60
// allows two more nodes, where a poor start of the numbering gives ~3 rings, 81).
TEST(SparseLU, ChoosesTheBandForTheSpecimenMembrane) {
  SpecimenTangent t;
  SparseLU lu;
  lu.factorize(t.K);
  EXPECT_EQ(lu.method(), SparseLU::Method::band);
  EXPECT_LE(lu.lower_bandwidth(), 60u);
  EXPECT_LE(lu.upper_bandwidth(), 60u);
}

// A matrix with a zero diagonal needs the row interchanges: the path graph's adjacency matrix
// (n = 40, even: nonsingular, |det| = 1) plus a small random coupling, solved for a known x to
// round-off (1e-12 relative; its condition number is ~n).  Without the interchanges the first
// pivot is zero.  A singular matrix (a zero row) is refused with a ConvergenceError.
TEST(SparseLU, PivotsAndRefusesASingularMatrix) {
  const unsigned int n = 40;
  dealii::DynamicSparsityPattern dsp(n, n);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = (i > 2 ? i - 2 : 0); j < std::min(n, i + 3); ++j)
      dsp.add(i, j);
  dealii::SparsityPattern pattern;
  pattern.copy_from(dsp);
  SparseMatrix<double> A(pattern);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1e-3, 1e-3);
  for (unsigned int i = 0; i < n; ++i) {
    if (i + 1 < n) {
      A.set(i, i + 1, 1.0);
      A.set(i + 1, i, 1.0);
    }
    if (i + 2 < n)
      A.set(i, i + 2, U(rng));
  }
  Vector<double> x_true(n), b(n);
  for (unsigned int i = 0; i < n; ++i)
    x_true[i] = std::sin(0.3 * i) + 0.5;
  A.vmult(b, x_true);
  for (const SparseLU::Method method : {SparseLU::Method::band, SparseLU::Method::umfpack}) {
    SparseLU lu(method);
    lu.factorize(A);
    Vector<double> x = b;
    lu.solve(x);
    x -= x_true;
    EXPECT_LT(max_abs(x), 1e-12 * max_abs(x_true)) << (method == SparseLU::Method::band ? "band" : "umfpack");
  }
  for (unsigned int j = 0; j < n; ++j)
    if (pattern.exists(7, j))
      A.set(7, j, 0.0);
  for (const SparseLU::Method method : {SparseLU::Method::band, SparseLU::Method::umfpack}) {
    SparseLU lu(method);
    EXPECT_THROW(lu.factorize(A), ConvergenceError);
  }
}
