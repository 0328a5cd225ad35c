#include "fem/geometry/surface_queries.h"

#include <deal.II/base/quadrature_lib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fem {

using namespace dealii;

namespace {
constexpr double pi = 3.14159265358979323846;

/// Gauss-Newton stops when the next step would move xi by less than this (in the unit cell).
/// The step not taken is the error left: < 1e-7 h (h the cell size), ~1 nm for 10 mm cells,
/// where the distance, stationary at the minimum, is off by ~|dx|^2 / (2d) < 1e-15 m for
/// d >= 0.5 mm (a sphere's centre).  One more digit costs one more evaluation per call.
constexpr double xi_tolerance = 1e-7;

std::array<double, 3> to_array(const Point<3> &p) { return {p[0], p[1], p[2]}; }

} // namespace

SurfaceQueries::SurfaceQueries(const Membrane &membrane)
    : membrane_(membrane), geometry_(membrane.geometry()), basis_(membrane.basis()), degree_(basis_.degree()),
      quadrature_(degree_ + 2) {
  nodal_.resize(membrane_.n_cells() * membrane_.nodes_per_cell());
  boxes_.resize(membrane_.n_cells());
  reference_boxes_.resize(membrane_.n_cells());
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c)
    geometry_.reference_box(c, reference_boxes_[c].lo, reference_boxes_[c].hi);
  update();
  tree_.build(boxes_);
}

void SurfaceQueries::update() { update(membrane_.displacement(), membrane_.displacement(), 0.0); }

void SurfaceQueries::update(const dealii::Vector<double> &u_start, const dealii::Vector<double> &u_end,
                            double duration) {
  if (!(duration >= 0.0))
    throw std::invalid_argument("SurfaceQueries::update: duration " + std::to_string(duration) + " s (>= 0 expected)");
  const bool moving = duration > 0.0;
  const dealii::Vector<double> &start = moving ? u_start : u_end;
  const unsigned int nb = membrane_.nodes_per_cell();
  max_node_motion_ = 0.0;
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c)
    for (unsigned int l = 0; l < nb; ++l) {
      NodalMotion &m = nodal_[c * nb + l];
      for (unsigned int i = 0; i < 3; ++i) {
        const global_dof_index k = membrane_.dof(c, basis_.fe_node(l), i);
        m.start[i] = start[k];
        m.delta[i] = u_end[k] - start[k];
      }
      max_node_motion_ = std::max(max_node_motion_, m.delta.norm());
    }
  duration_ = duration;
  inverse_duration_ = moving ? 1.0 / duration : 0.0;
  ++motion_index_;
  set_time(0.0);
  if (degree_ == 1)
    bilinear_boxes();
  else
    sampled_boxes(start, u_end, moving);
  tree_.refit(boxes_);
}

void SurfaceQueries::bilinear_boxes() {
  // Q1: u(xi, t) is a convex combination of the nodal displacements (the bilinear shape
  // functions are >= 0 and sum to 1), each start + f delta with f in [0, 1]: it lies in the box
  // of the nodes' start and end values.  With the reference surface's box, the cell's box over
  // the whole motion holds x = X + u exactly, with no sampling (the sampled box took 32
  // evaluations a cell at every exchange).  The margin covers round-off (~1e-17 m).
  constexpr double margin = 1e-12; // m
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c) {
    Box &box = boxes_[c];
    box = reference_boxes_[c];
    for (unsigned int d = 0; d < 3; ++d) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (unsigned int l = 0; l < 4; ++l) {
        const NodalMotion &m = nodal_[c * 4 + l];
        const double a = m.start[d], b = m.start[d] + m.delta[d];
        lo = std::min(lo, std::min(a, b));
        hi = std::max(hi, std::max(a, b));
      }
      box.lo[d] += lo - margin;
      box.hi[d] += hi + margin;
    }
  }
}

void SurfaceQueries::sampled_boxes(const dealii::Vector<double> &start, const dealii::Vector<double> &u_end,
                                   bool moving) {
  // The coupling's motions follow on each other (this start is the last end): the start's boxes
  // are then the last end's (sampled at start + 1 (end - start), within round-off of the end;
  // the boxes are widened by far more), half of the sampling (~16 evaluations a cell) saved.
  const bool continues = end_boxes_.size() == boxes_.size() && end_state_.size() == start.size() && end_state_ == start;
  end_boxes_.resize(boxes_.size());
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c) {
    const Box a = continues ? end_boxes_[c] : cell_box(c, 0.0), b = moving ? cell_box(c, 1.0) : a;
    for (unsigned int d = 0; d < 3; ++d) {
      boxes_[c].lo[d] = std::min(a.lo[d], b.lo[d]);
      boxes_[c].hi[d] = std::max(a.hi[d], b.hi[d]);
    }
    end_boxes_[c] = b;
  }
  end_state_ = u_end;
}

void SurfaceQueries::set_time(double t) {
  time_ = std::clamp(t, 0.0, duration_);
  fraction_ = time_ * inverse_duration_;
}

template <unsigned int degree>
void SurfaceQueries::interpolate(unsigned int cell, const Point<2> &xi, double f, SurfacePoint &s) const {
  // x = X + sum_ij L_i(xi_0) L_j(xi_1) (u_start + f delta)_ij, and its xi derivatives.
  constexpr unsigned int n = degree + 1;
  double v0[n], d0[n], v1[n], d1[n];
  lagrange_1d<degree>(xi[0], v0, d0);
  lagrange_1d<degree>(xi[1], v1, d1);
  const ReferencePoint r = geometry_.evaluate_inline(cell, xi);
  Tensor<1, 3> u, du0, du1;
  const NodalMotion *node = &nodal_[cell * n * n];
  for (unsigned int j = 0; j < n; ++j)
    for (unsigned int i = 0; i < n; ++i) {
      const Tensor<1, 3> ub = node[j * n + i].start + f * node[j * n + i].delta;
      u += (v0[i] * v1[j]) * ub;
      du0 += (d0[i] * v1[j]) * ub;
      du1 += (v0[i] * d1[j]) * ub;
    }
  s.position = r.X + u;
  s.tangent[0] = r.dX[0] + du0;
  s.tangent[1] = r.dX[1] + du1;
}

void SurfaceQueries::interpolate(unsigned int cell, const Point<2> &xi, double f, SurfacePoint &s) const {
  if (degree_ == 1)
    interpolate<1>(cell, xi, f, s);
  else
    interpolate<2>(cell, xi, f, s);
}

double SurfaceQueries::inner_radius() const {
  // The distance from the axis to a box is that of its (x, y) rectangle from the origin.
  double inner = std::numeric_limits<double>::infinity();
  for (const Box &b : boxes_) {
    double d2 = 0.0;
    for (unsigned int k = 0; k < 2; ++k) {
      const double d = b.lo[k] > 0.0 ? b.lo[k] : (b.hi[k] < 0.0 ? -b.hi[k] : 0.0);
      d2 += d * d;
    }
    inner = std::min(inner, std::sqrt(d2));
  }
  return inner;
}

SurfacePoint SurfaceQueries::evaluate(unsigned int cell, const Point<2> &xi) const {
  SurfacePoint s;
  interpolate(cell, xi, fraction_, s);
  const Tensor<1, 3> n = cross_product_3d(s.tangent[0], s.tangent[1]);
  s.normal = n / n.norm();
  return s;
}

Tensor<1, 3> SurfaceQueries::velocity(unsigned int cell, const Point<2> &xi) const {
  const unsigned int n = degree_ + 1;
  double v[2][3], d[2][3];
  for (unsigned int a = 0; a < 2; ++a)
    lagrange_1d(degree_, xi[a], v[a], d[a]);
  Tensor<1, 3> w;
  for (unsigned int j = 0; j < n; ++j)
    for (unsigned int i = 0; i < n; ++i)
      w += (v[0][i] * v[1][j]) * nodal_[cell * n * n + j * n + i].delta;
  return inverse_duration_ * w;
}

ClosestPoint SurfaceQueries::closest_point_in_cell(unsigned int cell, const Point<3> &p) const {
  // Start from the best of 3 x 3 samples (guards against the wrong local minimum).
  Point<2> xi(0.5, 0.5);
  SurfacePoint s, trial_s;
  double best = std::numeric_limits<double>::infinity();
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j) {
      const Point<2> trial(0.5 * i, 0.5 * j);
      interpolate(cell, trial, fraction_, trial_s);
      const double d2 = (trial_s.position - p).norm_square();
      if (d2 < best) {
        best = d2;
        xi = trial;
        s = trial_s;
      }
    }
  return descend(cell, p, xi, s);
}

ClosestPoint SurfaceQueries::closest_point_in_cell(unsigned int cell, const Point<3> &p, const Point<2> &start) const {
  const Point<2> xi(std::clamp(start[0], 0.0, 1.0), std::clamp(start[1], 0.0, 1.0));
  SurfacePoint s;
  interpolate(cell, xi, fraction_, s);
  return descend(cell, p, xi, s);
}

ClosestPoint SurfaceQueries::follow(unsigned int cell, const Point<3> &p, const Point<2> &xi) const {
  return degree_ == 1 ? follow<1>(cell, p, xi) : follow<2>(cell, p, xi);
}

template <unsigned int degree>
ClosestPoint SurfaceQueries::follow(unsigned int cell, const Point<3> &p, const Point<2> &xi) const {
  SurfacePoint s;
  interpolate<degree>(cell, xi, fraction_, s);
  return step<degree>(cell, p, xi, s, false);
}

ClosestPoint SurfaceQueries::follow(const TangentPlane &plane, const Point<3> &p, const Point<2> &xi) const {
  const double f = fraction_;
  SurfacePoint s;
  for (unsigned int a = 0; a < 2; ++a)
    s.tangent[a] = plane.tangent[a] + f * plane.tangent_motion[a];
  s.position = Point<3>(plane.position + f * plane.motion + (xi[0] - plane.xi[0]) * s.tangent[0] +
                        (xi[1] - plane.xi[1]) * s.tangent[1]);
  return degree_ == 1 ? step<1>(plane.cell, p, xi, s, true) : step<2>(plane.cell, p, xi, s, true);
}

TangentPlane SurfaceQueries::tangent_plane(unsigned int cell, const Point<2> &xi) const {
  return degree_ == 1 ? tangent_plane<1>(cell, xi) : tangent_plane<2>(cell, xi);
}

template <unsigned int degree>
TangentPlane SurfaceQueries::tangent_plane(unsigned int cell, const Point<2> &xi) const {
  // interpolate()'s sums with the nodes' start and change apart.  (interpolate() is not written
  // through a plane: it would then sum twice the terms on the paths that need one time only,
  // the full search's descents and the measures.)
  constexpr unsigned int n = degree + 1;
  double v0[n], d0[n], v1[n], d1[n];
  lagrange_1d<degree>(xi[0], v0, d0);
  lagrange_1d<degree>(xi[1], v1, d1);
  const ReferencePoint r = geometry_.evaluate_inline(cell, xi);
  TangentPlane plane;
  plane.cell = cell;
  plane.xi = xi;
  plane.motion_index = motion_index_;
  Tensor<1, 3> u, du0, du1;
  const NodalMotion *node = &nodal_[cell * n * n];
  for (unsigned int j = 0; j < n; ++j)
    for (unsigned int i = 0; i < n; ++i) {
      const NodalMotion &m = node[j * n + i];
      const double N = v0[i] * v1[j], N0 = d0[i] * v1[j], N1 = v0[i] * d1[j];
      u += N * m.start, du0 += N0 * m.start, du1 += N1 * m.start;
      plane.motion += N * m.delta, plane.tangent_motion[0] += N0 * m.delta, plane.tangent_motion[1] += N1 * m.delta;
    }
  plane.position = r.X + u;
  plane.tangent[0] = r.dX[0] + du0;
  plane.tangent[1] = r.dX[1] + du1;
  plane.length[0] = plane.tangent[0].norm();
  plane.length[1] = plane.tangent[1].norm();
  return plane;
}

Tensor<1, 3> SurfaceQueries::velocity(const TangentPlane &plane, const Point<2> &xi) const {
  return inverse_duration_ * (plane.motion + (xi[0] - plane.xi[0]) * plane.tangent_motion[0] +
                              (xi[1] - plane.xi[1]) * plane.tangent_motion[1]);
}

template <unsigned int degree>
ClosestPoint SurfaceQueries::step(unsigned int cell, const Point<3> &p, const Point<2> &xi, const SurfacePoint &s,
                                  bool approximate) const {
  // One Gauss-Newton step from xi, the closest point of a point near p (the last DEM step's):
  // delta = -H^-1 g, H_ab = t_a . t_b, g_a = (x - p) . t_a, and the point taken to first order,
  // x(xi) + t_a delta_a, without a second evaluation.  Its error is the surface's curvature
  // term, |x(xi + delta) - x(xi) - t delta| <= kappa |t delta|^2 / 2: a particle moves ~0.1 um
  // a step, so ~1e-13 m on the membrane (kappa ~ 20 1/m), against overlaps of ~1e-5 m; the
  // distance, stationary at the minimum, is off by less.  What Gauss-Newton leaves of xi's
  // error (a contraction ~ d kappa ~ 0.05, d the distance) the next step's iteration takes up,
  // so the error stays at that level instead of adding up.  The normal is the one at xi (its
  // direction off by kappa |t delta| ~ 1e-6: it only orients the contact's spring); on a
  // TangentPlane (`approximate`), s and the normal are the plane's, at plane.xi, and their
  // error that of the plane at xi (see TangentPlane).
  //
  // A step that leaves the cell from a coordinate of xi on a bound whose gradient still points
  // out of the cell holds that coordinate there, as the bounded descent holds it: the minimum
  // stays on that edge (or corner), and the step runs along the edge (the step -g_b / H_bb of
  // the other coordinate; nothing at a corner, where the point is exact).  A full search visits
  // the cells next to the contact's, whose nearest points mostly lie on the shared edge: so
  // they too cost one evaluation a step.  Any other step that leaves the cell, or a long one
  // (> 0.05 of the cell: a sphere that jumped), goes to the bounded descent from xi instead.
  const auto fall_back = [&]() {
    if (!approximate)
      return descend<degree>(cell, p, xi, s);
    SurfacePoint exact;
    interpolate<degree>(cell, xi, fraction_, exact);
    return descend<degree>(cell, p, xi, exact);
  };
  const Tensor<1, 3> d = s.position - p;
  const double g[2] = {d * s.tangent[0], d * s.tangent[1]};
  const double H00 = s.tangent[0] * s.tangent[0], H01 = s.tangent[0] * s.tangent[1],
               H11 = s.tangent[1] * s.tangent[1];
  const auto inside = [](const Point<2> &x) { return x[0] > 0.0 && x[0] < 1.0 && x[1] > 0.0 && x[1] < 1.0; };
  const auto small = [](const double *step) { return std::max(std::abs(step[0]), std::abs(step[1])) <= 0.05; };
  const double det = H00 * H11 - H01 * H01;
  double step[2] = {-(H11 * g[0] - H01 * g[1]) / det, -(H00 * g[1] - H01 * g[0]) / det};
  bool held[2] = {false, false};
  if (!inside(Point<2>(xi[0] + step[0], xi[1] + step[1])) || !small(step)) {
    // The free step leaves the cell: along the edge (or at the corner) that holds the minimum.
    for (unsigned int a = 0; a < 2; ++a)
      held[a] = (xi[a] <= 0.0 && g[a] > 0.0) || (xi[a] >= 1.0 && g[a] < 0.0);
    if (!held[0] && !held[1])
      return fall_back();
    step[0] = held[0] ? 0.0 : -g[0] / H00;
    step[1] = held[1] ? 0.0 : -g[1] / H11;
    for (unsigned int a = 0; a < 2; ++a)
      if (!held[a] && !(xi[a] + step[a] > 0.0 && xi[a] + step[a] < 1.0))
        return fall_back();
    if (!small(step))
      return fall_back();
  }
  const Point<2> next(xi[0] + step[0], xi[1] + step[1]);
  ClosestPoint r;
  r.cell = cell;
  r.xi = next;
  r.point = s.position + step[0] * s.tangent[0] + step[1] * s.tangent[1];
  const Tensor<1, 3> n = cross_product_3d(s.tangent[0], s.tangent[1]);
  r.normal = n / n.norm();
  r.distance = (p - r.point).norm();
  r.signed_distance = (p - r.point) * r.normal;
  r.on_edge = held[0] || held[1];
  return r;
}

ClosestPoint SurfaceQueries::descend(unsigned int cell, const Point<3> &p, const Point<2> &xi,
                                     const SurfacePoint &s) const {
  return degree_ == 1 ? descend<1>(cell, p, xi, s) : descend<2>(cell, p, xi, s);
}

template <unsigned int degree>
ClosestPoint SurfaceQueries::descend(unsigned int cell, const Point<3> &p, Point<2> xi, SurfacePoint s) const {
  // Projected Gauss-Newton on g(xi) = |x(xi) - p|^2 / 2 with the bounds 0 <= xi <= 1, from xi
  // (s = x there): a coordinate at a bound whose gradient points outward is held, and a step
  // that does not reduce the distance is halved.  Converged when the (clamped, possibly halved)
  // step is below xi_tolerance; it is then not taken, so the last evaluation is the result.
  // The descent test allows the round-off of d^2 = |x - p|^2: x - p carries ~eps (|x| + |p|),
  // so d^2 carries ~2 eps (|x| + |p|) d; without this allowance steps near the minimum are
  // rejected at random and halved for nothing.
  double best = (s.position - p).norm_square();
  const double noise = 8 * std::numeric_limits<double>::epsilon() * (s.position.norm() + p.norm());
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
    bool accepted = false;
    double lambda = 1.0;
    for (unsigned int halving = 0; halving < 20; ++halving, lambda *= 0.5) {
      Point<2> trial;
      for (unsigned int a = 0; a < 2; ++a)
        trial[a] = std::clamp(xi[a] + lambda * step[a], 0.0, 1.0);
      if (std::max(std::abs(trial[0] - xi[0]), std::abs(trial[1] - xi[1])) < xi_tolerance)
        break; // converged, or (halved) at the round-off floor of the distance
      SurfacePoint t;
      interpolate<degree>(cell, trial, fraction_, t);
      const double d2 = (t.position - p).norm_square();
      if (d2 <= best + noise * std::sqrt(best)) {
        xi = trial;
        s = t;
        best = d2;
        accepted = true;
        break;
      }
    }
    if (!accepted)
      break;
  }
  ClosestPoint r;
  r.cell = cell;
  r.xi = xi;
  r.point = s.position;
  const Tensor<1, 3> n = cross_product_3d(s.tangent[0], s.tangent[1]);
  r.normal = n / n.norm();
  r.distance = std::sqrt(best);
  r.signed_distance = (p - s.position) * r.normal;
  r.on_edge = xi[0] <= 0.0 || xi[0] >= 1.0 || xi[1] <= 0.0 || xi[1] >= 1.0;
  return r;
}

Point<2> SurfaceQueries::guess_in_chart(unsigned int cell, const Point<3> &c) const {
  // The cells of make_wedge_surface are rectangles of the chart: phi = phi_0 + xi_0 (phi_1 -
  // phi_0), z = z_0 + xi_1 (z_2 - z_0), vertex v at (v % 2, v / 2).  p's phi is taken within
  // half a turn of the cell's centre.
  const std::array<Point<3>, 4> &v = geometry_.chart(cell);
  const double centre = 0.5 * (v[0][1] + v[3][1]);
  const double phi = c[1] - 2.0 * pi * std::round((c[1] - centre) / (2.0 * pi));
  return Point<2>(std::clamp((phi - v[0][1]) / (v[1][1] - v[0][1]), 0.0, 1.0),
                  std::clamp((c[2] - v[0][2]) / (v[2][2] - v[0][2]), 0.0, 1.0));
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

Box SurfaceQueries::cell_box(unsigned int cell, double f) const {
  // Box of a k x k grid of surface points at the fraction f of the motion, widened by 1/8 of
  // the largest sample spacing s: an arc of curvature kappa <= 1/s deviates from its chord by
  // at most s^2 kappa / 8 <= s/8.
  const unsigned int k = degree_ + 3;
  Box box;
  box.lo.fill(std::numeric_limits<double>::infinity());
  box.hi.fill(-std::numeric_limits<double>::infinity());
  std::vector<Point<3>> x(k * k);
  SurfacePoint s;
  for (unsigned int j = 0; j < k; ++j)
    for (unsigned int i = 0; i < k; ++i) {
      interpolate(cell, Point<2>(double(i) / (k - 1), double(j) / (k - 1)), f, s);
      x[j * k + i] = s.position;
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

double SurfaceQueries::area() const {
  double a = 0.0;
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c)
    a += cell_area(c);
  return a;
}

double SurfaceQueries::cell_area(unsigned int cell) const {
  // int_unit |dx/dxi_0 x dx/dxi_1| dxi.
  const Quadrature<2> &quadrature = quadrature_;
  double a = 0.0;
  SurfacePoint s;
  for (unsigned int q = 0; q < quadrature.size(); ++q) {
    interpolate(cell, quadrature.point(q), fraction_, s);
    a += quadrature.weight(q) * cross_product_3d(s.tangent[0], s.tangent[1]).norm();
  }
  return a;
}

void SurfaceQueries::cell_measures(unsigned int cell, double &volume, double &radial_area) const {
  // With n_a = dx/dxi_0 x dx/dxi_1 (outward): volume 1/2 int_unit (x, y, 0) . n_a dxi (see the
  // header), radial area int_unit (x, y, 0)/rho . n_a dxi; one interpolation per point for both.
  volume = radial_area = 0.0;
  SurfacePoint s;
  for (unsigned int q = 0; q < quadrature_.size(); ++q) {
    interpolate(cell, quadrature_.point(q), fraction_, s);
    const Tensor<1, 3> n_area = cross_product_3d(s.tangent[0], s.tangent[1]);
    const double w = quadrature_.weight(q) * (s.position[0] * n_area[0] + s.position[1] * n_area[1]);
    volume += 0.5 * w;
    radial_area += w / std::hypot(s.position[0], s.position[1]);
  }
}

double SurfaceQueries::cell_radial_area(unsigned int cell) const {
  double volume, radial_area;
  cell_measures(cell, volume, radial_area);
  return radial_area;
}

double SurfaceQueries::enclosed_volume() const {
  double total = 0.0, volume, radial_area;
  for (unsigned int c = 0; c < membrane_.n_cells(); ++c) {
    cell_measures(c, volume, radial_area);
    total += volume;
  }
  return total;
}

} // namespace fem
