#pragma once
// Geometry of the deformed membrane for the coupling: positions and tangents at any
// (cell, reference point), the closest point of the surface to a point in space with the
// outward normal, a bounding-box hierarchy over cells (refitted, not rebuilt, when the
// membrane moves), the deformed area and the volume enclosed by the membrane, the two radial
// planes and the platens.
//
// A moving surface.  Between two membrane states the surface moves linearly in time:
//   x(xi, t) = X(xi) + u_start(xi) + (t / T) (u_end(xi) - u_start(xi)),   0 <= t <= T,
// X the exact cylinder (SleeveGeometry, the same reference geometry as the assembly's), u the
// FE interpolant of the nodal displacements.  set_time(t) selects the t every query uses; the
// velocity dx/dt = (u_end - u_start)(xi) / T is the same at every t.  T = 0 is a static surface
// at u_end.  The boxes enclose the whole motion: x(xi, t) is a convex combination of x(xi, 0)
// and x(xi, T), so the union of the boxes of the two end states contains it at every t.  For
// Q1 a box is the reference surface's plus that of the nodal displacements (exact: the
// bilinear interpolant is a convex combination of its nodes); for Q2, whose shape functions
// change sign, the box of a grid of samples widened by the chord's deviation.
//
// Speed.  The coupling asks for ~600 closest points every DEM step, so evaluate() is plain
// arithmetic: the cylinder in closed form (SleeveGeometry::evaluate_inline) and the
// tensor-product Lagrange basis of FE_Q(degree) (LagrangeBasis, the membrane's, checked there
// against FE_Q) with the nodal displacements stored in lexicographic order (FE_Q's own
// numbering is hierarchic: vertices, lines, interior).
//
// Enclosed volume by the divergence theorem with the field w = (x, y, 0)/2, div w = 1:
//   V = closed-surface integral of w . n da.  On the platens n = +-e_z, so w . n = 0; on a
// radial plane (it contains the z axis and (x, y)), (x, y, 0) . n = 0.  Hence only the
// membrane contributes: V = 1/2 int (x n_x + y n_y) da, whatever the membrane's shape, as long
// as its edges stay on the (horizontal) platens.  For the undeformed wedge V = theta/2 R^2 H.
#include "fem/geometry/cell_box_tree.h"
#include "fem/geometry/lagrange_basis.h"
#include "fem/membrane/membrane.h"

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>
#include <vector>

namespace fem {

struct SurfacePoint {
  Point<3> position;        ///< x (m)
  Tensor<1, 3> tangent[2];  ///< dx/dxi_a (m)
  Tensor<1, 3> normal;      ///< unit outward normal of the deformed surface
};

struct ClosestPoint {
  unsigned int cell = 0;
  Point<2> xi;                  ///< reference point in the cell
  Point<3> point;               ///< closest point of the deformed surface (m)
  Tensor<1, 3> normal;          ///< unit outward normal there
  double distance = 0.0;        ///< |p - point| (m)
  double signed_distance = 0.0; ///< (p - point) . normal (m): > 0 outside the membrane
  bool on_edge = false;         ///< xi ended clamped on the cell's boundary (a coordinate 0 or 1)
};

/// The surface near one point of a cell over the whole of the current motion (update()): at
/// the point xi and the fraction f of the motion the surface's point is position + f motion and
/// its tangents tangent_a + f tangent_motion_a, exactly (the nodes move linearly in time); near
/// it the surface is the plane through them, off it by kappa |dx|^2 / 2 at a distance |dx| from
/// the point (kappa the surface's curvature).  SurfaceQueries::tangent_plane makes one,
/// follow(plane, ...) steps on it without reading the cell's nodes.
struct TangentPlane {
  static constexpr unsigned int no_cell = ~0u;
  unsigned int cell = no_cell;
  Point<2> xi;
  Tensor<1, 3> position, motion;              ///< x and its change over the motion (m)
  Tensor<1, 3> tangent[2], tangent_motion[2]; ///< dx/dxi_a and its change (m)
  double length[2] = {0.0, 0.0};              ///< |dx/dxi_a| at the motion's start (m)
  unsigned long motion_index = 0;             ///< the motion it belongs to (SurfaceQueries::motion_index)
  /// Farthest from xi (m, sum_a |dx/dxi_a| |xi'_a - xi_a|) that the plane is used: there its
  /// error kappa |dx|^2 / 2 is ~1e-13 m for kappa ~ 1/R = 20 1/m, the error of follow()'s own
  /// first-order point for a DEM step's motion (~0.1 um), against overlaps of ~1e-5 m.
  static constexpr double reach = 1e-7;
};

class SurfaceQueries {
public:
  /// Builds the per-cell data and the box hierarchy, static at the membrane's displacement.
  explicit SurfaceQueries(const Membrane &membrane);

  /// Static at the membrane's current displacement: update(u, u, 0) with u = displacement().
  void update();
  /// The surface moving linearly from u_start (t = 0) to u_end (t = duration, s); duration 0:
  /// static at u_end.  Refits the boxes over the whole motion (O(n_cells), no rebuild) and
  /// selects t = 0.
  void update(const dealii::Vector<double> &u_start, const dealii::Vector<double> &u_end, double duration);
  /// Selects the time (s) of every later query, clamped to [0, duration].
  void set_time(double t);
  double time() const { return time_; }
  double duration() const { return duration_; }
  /// max over nodes of |u_end - u_start| (m); 0 for a static surface.
  double max_node_motion() const { return max_node_motion_; }
  /// A bound (m) on how far any point of the surface moves over the motion: the nodes' motion
  /// times the basis's Lebesgue constant max_xi sum_b |N_b(xi)| (1 for FE_Q1, whose shape
  /// functions are positive; (5/4)^2 for the tensor-product FE_Q2 on the nodes 0, 1/2, 1).
  double max_point_motion() const { return (degree_ == 1 ? 1.0 : 1.5625) * max_node_motion_; }

  SurfacePoint evaluate(unsigned int cell, const Point<2> &xi) const;
  Point<3> position(unsigned int cell, const Point<2> &xi) const { return evaluate(cell, xi).position; }
  /// dx/dt (m/s): the interpolated (u_end - u_start) / duration; zero when static.
  Tensor<1, 3> velocity(unsigned int cell, const Point<2> &xi) const;

  /// The closest point of one cell to p (projected Gauss-Newton from the best of 3x3 samples).
  ClosestPoint closest_point_in_cell(unsigned int cell, const Point<3> &p) const;
  /// The same Gauss-Newton warm-started at `start` (the previous step's xi, or
  /// reference_guess): no sampling, so it finds the local minimum nearest to `start`.
  ClosestPoint closest_point_in_cell(unsigned int cell, const Point<3> &p, const Point<2> &start) const;
  /// The closest point of the cell to p by one Gauss-Newton step from `xi`, the closest point of
  /// the last query of a point that has since moved a little (the DEM step's case): one
  /// evaluation, the point to first order in the step (see the definition for its error).  A
  /// step that leaves the cell from a coordinate of xi on its boundary whose gradient points
  /// outward runs along that edge instead (on_edge is then set).  Other steps that leave the
  /// cell, or exceed 0.05 of it, fall back to closest_point_in_cell from xi.
  ClosestPoint follow(unsigned int cell, const Point<3> &p, const Point<2> &xi) const;
  /// follow() with the surface's point and tangents at xi taken from the plane (of xi's cell,
  /// made in this motion) at its first order: no nodal data read, the point off by the plane's
  /// error at xi (see TangentPlane).  The fall-backs to closest_point_in_cell evaluate the
  /// surface itself.
  ClosestPoint follow(const TangentPlane &plane, const Point<3> &p, const Point<2> &xi) const;
  /// The plane of cell's surface at xi over the current motion.
  TangentPlane tangent_plane(unsigned int cell, const Point<2> &xi) const;
  /// Counts the update() calls: a plane holds for the motion of its index only.
  unsigned long motion_index() const { return motion_index_; }
  /// The plane is of this cell and motion, and xi within its reach.
  bool plane_holds(const TangentPlane &plane, unsigned int cell, const Point<2> &xi) const {
    return plane.cell == cell && plane.motion_index == motion_index_ &&
           plane.length[0] * std::abs(xi[0] - plane.xi[0]) + plane.length[1] * std::abs(xi[1] - plane.xi[1]) <=
               TangentPlane::reach;
  }
  /// velocity() at xi to first order from the plane (m/s).
  Tensor<1, 3> velocity(const TangentPlane &plane, const Point<2> &xi) const;
  /// The (phi, z) of p mapped into the cell's chart, clamped to [0, 1]^2: a start for the above.
  Point<2> reference_guess(unsigned int cell, const Point<3> &p) const { return guess_in_chart(cell, chart_of(p)); }
  /// The reference cylinder's chart (r, phi, z) of p (SleeveGeometry::chart_of: a hypot and an
  /// atan2), and the guess from it: for many cells near one point, the chart once.
  Point<3> chart_of(const Point<3> &p) const { return geometry_.chart_of(p); }
  Point<2> guess_in_chart(unsigned int cell, const Point<3> &chart) const;
  /// The closest point of the whole surface (branch and bound over the box hierarchy).
  ClosestPoint closest_point(const Point<3> &p) const;
  /// Cells whose bounding box lies within `radius` of p (the coupling's broad phase).
  std::vector<unsigned int> cells_near(const Point<3> &p, double radius) const;
  /// The squared distance (m^2) from p to the cell's box, which holds the cell over the whole
  /// motion: a lower bound of the squared distance to any of the cell's points at any time.
  double box_squared_distance(unsigned int cell, const Point<3> &p) const {
    return boxes_[cell].squared_distance({p[0], p[1], p[2]});
  }

  /// The shape function values N_b(xi) of a cell's nodes b in the membrane's numbering
  /// (Membrane::dof(cell, b, i)) into N; returns the number of nodes.  For spreading a point
  /// force f_b = N_b F without deal.II's virtual shape functions.
  unsigned int shape_values(const Point<2> &xi, double *N) const { return basis_.values(xi, N); }
  /// A lower bound of the distance (m) from the z axis to any point of the surface over the
  /// whole motion (from the boxes): spheres farther inside cannot touch it.
  double inner_radius() const;

  /// Deformed area (m^2) at the selected time: Gauss quadrature of |dx/dxi_0 x dx/dxi_1|.
  double area() const;
  /// The deformed area of one cell (m^2) at the selected time.
  double cell_area(unsigned int cell) const;
  /// The area of one cell projected on the radial direction, int n . e_r da (m^2), e_r the
  /// horizontal unit vector away from the axis: a pressure p on the cell has the radial
  /// resultant p times this, however the surface is draped.
  double cell_radial_area(unsigned int cell) const;
  /// Volume enclosed by the membrane, the radial planes and the platens (m^3).
  double enclosed_volume() const;
  /// One cell's share of enclosed_volume() (m^3) and its cell_radial_area() (m^2), in one pass.
  void cell_measures(unsigned int cell, double &volume, double &radial_area) const;

private:
  /// Nodal displacement at t = 0 and its change over the motion (m).
  struct NodalMotion {
    Tensor<1, 3> start, delta;
  };
  /// Position and tangents (no normal) at the fraction f = t / duration of the motion.
  template <unsigned int degree> void interpolate(unsigned int cell, const Point<2> &xi, double f, SurfacePoint &s) const;
  void interpolate(unsigned int cell, const Point<2> &xi, double f, SurfacePoint &s) const;
  template <unsigned int degree>
  ClosestPoint descend(unsigned int cell, const Point<3> &p, Point<2> xi, SurfacePoint s) const;
  template <unsigned int degree> ClosestPoint follow(unsigned int cell, const Point<3> &p, const Point<2> &xi) const;
  /// follow's Gauss-Newton step from xi with s the surface at xi, exact or (`approximate`) the
  /// plane's; its fall-backs evaluate the surface.
  template <unsigned int degree>
  ClosestPoint step(unsigned int cell, const Point<3> &p, const Point<2> &xi, const SurfacePoint &s,
                    bool approximate) const;
  template <unsigned int degree> TangentPlane tangent_plane(unsigned int cell, const Point<2> &xi) const;
  ClosestPoint descend(unsigned int cell, const Point<3> &p, const Point<2> &xi, const SurfacePoint &s) const;
  Box cell_box(unsigned int cell, double f) const;
  /// The cells' boxes over the motion: exact for Q1, sampled (cell_box) for Q2.
  void bilinear_boxes();
  void sampled_boxes(const dealii::Vector<double> &start, const dealii::Vector<double> &u_end, bool moving);

  const Membrane &membrane_;
  const SleeveGeometry &geometry_;
  const LagrangeBasis &basis_;
  unsigned int degree_;
  std::vector<NodalMotion> nodal_;        ///< per (cell, lexicographic node)
  double duration_ = 0.0, time_ = 0.0;
  double fraction_ = 0.0;                 ///< time_ / duration_ (0 when static)
  double inverse_duration_ = 0.0;         ///< 1 / duration_ (0 when static)
  double max_node_motion_ = 0.0;
  unsigned long motion_index_ = 0;
  std::vector<Box> boxes_;
  std::vector<Box> reference_boxes_; ///< of the cells' reference surface (SleeveGeometry::reference_box)
  dealii::Vector<double> end_state_; ///< the last update's u_end
  std::vector<Box> end_boxes_;       ///< its cells' boxes at u_end (Q2's sampled boxes)
  CellBoxTree tree_;
  dealii::QGauss<2> quadrature_; ///< degree + 2 points per direction, for areas and the volume
};

} // namespace fem
