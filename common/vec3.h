#pragma once
// The DEM engine's only dependency is Eigen: 3-vectors are Eigen::Vector3d (24 bytes, no
// alignment requirement, so std::vector<Vec3> is a plain packed array).
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

namespace common {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
} // namespace common
