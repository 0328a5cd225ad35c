#pragma once
// Errors raised by the membrane module.  Bad input raises the project's one InputError (from
// common/error.h, header-only, no Eigen), so that a program catches one type for every module;
// every input message names the parameter, its value and the allowed range.
#include "common/error.h"

#include <stdexcept>

namespace fem {

using common::InputError;
using common::require;

/// The Newton iteration (or its line search) failed: never reported as "converged".
class ConvergenceError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A state that the material cannot represent (det C <= 0: an inverted or collapsed element).
class MaterialBreakdown : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace fem
