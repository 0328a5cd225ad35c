#pragma once
// Spheres in structure-of-arrays storage: each attribute lives in its own contiguous array so
// that the force and integration loops stream only the data they use.
//
// A periodic wedge appends image rows (rotated copies of owned particles, see WedgeImages)
// after the owned ones: rows [0, size()) are the owned particles, rows [size(), n_rows()) their
// images, which carry their owner's id.  Loops over particles use size(); only the force
// kernels, which write reactions into image rows, see n_rows().
#include "dem/common_names.h"

#include <cstdint>
#include <vector>

namespace dem {

class ParticleStore {
public:
  std::vector<Vec3> x;             ///< centre position (m)
  std::vector<Vec3> v;             ///< translational velocity (m/s)
  std::vector<Vec3> w;             ///< spin, angular velocity (rad/s)
  std::vector<Vec3> f;             ///< force (N)
  std::vector<Vec3> t;             ///< torque (N m)
  std::vector<double> r;           ///< radius (m)
  std::vector<double> m;           ///< mass (kg)
  std::vector<double> inv_m;       ///< 1/m (1/kg)
  std::vector<double> inv_inertia; ///< 1/I with I = 2/5 m r^2 (1/(kg m^2))
  std::vector<int> material;       ///< index into the MaterialTable
  std::vector<std::int64_t> id;    ///< stable particle id, unchanged by re-ordering
  /// The integrated spin int w dt (rad) of each owned particle (no image rows) since
  /// DemSystem::reset_rotations, when DemSettings::track_rotation: the rotation vector for a
  /// spin about a fixed axis, its length the turn about it; zero otherwise.
  std::vector<Vec3> rotation;

  /// Owned particles (image rows excluded).
  std::size_t size() const { return n_owned_; }
  /// Owned particles and images.
  std::size_t n_rows() const { return x.size(); }

  /// Appends a sphere; mass and inertia follow from radius and density (kg/m^3).  Not while
  /// image rows exist.
  std::size_t add(const Vec3 &position, double radius, double density, int material_id,
                  std::int64_t particle_id, const Vec3 &velocity = Vec3::Zero(),
                  const Vec3 &spin = Vec3::Zero());

  /// Re-orders every attribute so that new index k holds old particle perm[k] (no image rows).
  void reorder(const std::vector<std::uint32_t> &perm);

  /// Appends an image row of owned particle `owner`: position, velocity and spin rotated by
  /// `rotation`, force and torque zero, everything else copied.
  void append_image(std::size_t owner, const Mat3 &rotation);
  /// Removes every image row.
  void drop_images();

  /// Index of the particle with stable id `particle_id`, or -1 (linear search; not for loops).
  std::ptrdiff_t index_of(std::int64_t particle_id) const;

  /// The largest radius (m); 0 for an empty store.
  double max_radius() const;

  void reserve(std::size_t n);

private:
  std::size_t n_owned_ = 0;
};

} // namespace dem
