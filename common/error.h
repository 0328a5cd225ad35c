#pragma once
// Errors raised by the DEM engine.  Every message names the quantity, its value and the
// allowed range, so that a user can fix the input without reading the code.
#include <sstream>
#include <stdexcept>
#include <string>

namespace dem {

/// Invalid user input: a parameter out of range or an inconsistent packing.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A run that has become numerically unstable (non-finite state, excessive overlap).
class NumericalInstability : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Throws InputError("<quantity> = <value> is out of range: must be <range>") unless ok.
inline void require(bool ok, const std::string &quantity, double value, const std::string &range) {
  if (ok)
    return;
  std::ostringstream s;
  s.precision(10);
  s << quantity << " = " << value << " is out of range: must be " << range;
  throw InputError(s.str());
}

} // namespace dem
