#pragma once
// Errors raised by the membrane module.  Every input message names the parameter, its value and
// the allowed range, so that a user can fix the input without reading the code.
#include <sstream>
#include <stdexcept>
#include <string>

namespace fem {

/// Invalid user input: a parameter out of range or an inconsistent request.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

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

/// Throws InputError("<parameter> = <value> is out of range: must be <range>") unless ok.
inline void require(bool ok, const std::string &parameter, double value, const std::string &range) {
  if (ok)
    return;
  std::ostringstream s;
  s.precision(10);
  s << parameter << " = " << value << " is out of range: must be " << range;
  throw InputError(s.str());
}

} // namespace fem
