#include "stabilised_staggered.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>

namespace coupling {

namespace {
/// max_i |a_i - b_i| / max_i |b_i| of two nodal load vectors (either may be empty: zero).
double relative_change(const dealii::Vector<double> &a, const dealii::Vector<double> &b) {
  const std::size_t n = std::max(a.size(), b.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ai = i < a.size() ? a[i] : 0.0, bi = i < b.size() ? b[i] : 0.0;
    diff = std::max(diff, std::abs(ai - bi));
    scale = std::max(scale, std::abs(bi));
  }
  return scale > 0.0 ? diff / scale : (diff > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}
} // namespace

ExchangeReport StabilisedStaggered::advance(fem::Membrane &membrane, const fem::MembraneLoads &loads, double) {
  const auto start = std::chrono::steady_clock::now();
  ExchangeReport r;
  const bool same_state = has_solved_ && loads.pressure == solved_.pressure &&
                          loads.bottom_displacement == solved_.bottom_displacement &&
                          loads.top_displacement == solved_.top_displacement;
  if (same_state && relative_change(loads.nodal_forces, solved_.nodal_forces) < tolerance_) {
    ++skipped_;
    return r;
  }
  try {
    r.iterations = solver_.solve(loads).iterations;
  } catch (...) {
    if (std::getenv("WEDGE_DEBUG_COUPLING")) {
      fem::Membrane &m = const_cast<fem::Membrane &>(membrane);
      for (int variant = 0; variant < 4; ++variant) {
        fem::MembraneLoads l = loads;
        if (variant >= 1) l.springs.clear();
        if (variant >= 2) l.pressure = 0.0;
        if (variant >= 3) l.nodal_forces.reinit(0);
        m.set_loads(l);
        dealii::SparseMatrix<double> K(m.sparsity_pattern());
        dealii::Vector<double> res, rp, rm, v(m.n_dofs()), Kv(m.n_dofs());
        dealii::Vector<double> u = m.displacement();
        m.assemble_system(u, K, res);
        for (unsigned int i = 0; i < v.size(); ++i)
          v[i] = std::sin(1.7 * i + 0.3);
        m.homogeneous_constraints().distribute(v);
        K.vmult(Kv, v);
        const double h = 1e-9;
        dealii::Vector<double> up = u, um = u;
        up.add(h, v);
        um.add(-h, v);
        m.assemble_residual(up, rp);
        m.assemble_residual(um, rm);
        rp -= rm;
        rp /= 2 * h;
        rp -= Kv;
        for (unsigned int i = 0; i < v.size(); ++i)
          if (m.homogeneous_constraints().is_constrained(i))
            rp[i] = 0.0, Kv[i] = 0.0;
        std::fprintf(stderr, "variant %d tangent check: |Kv| %g, |FD - Kv| %g, |r| %g, |u| %g\n", variant, Kv.l2_norm(),
                     rp.l2_norm(), res.l2_norm(), u.linfty_norm());
      }
    }
    throw;
  }
  solved_ = loads;
  has_solved_ = true;
  ++solves_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

double StabilisedStaggered::stable_interval(const fem::Membrane &, double) const {
  return std::numeric_limits<double>::infinity();
}

} // namespace coupling
