#pragma once
// The project's common vocabulary (common/: errors, Eigen's 3-vectors) under the DEM's own
// names, so that the engine reads Vec3, InputError, require as its own.
#include "common/error.h"
#include "common/vec3.h"

namespace dem {
using common::InputError;
using common::Mat3;
using common::NumericalInstability;
using common::require;
using common::Vec3;
} // namespace dem
