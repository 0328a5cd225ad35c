#pragma once
// The project's errors, raised by every module (dem, fem, coupling, app), so that a program
// catches one type for each kind of failure.  Every input message names the quantity, its value
// and the allowed range, so that a user can fix the input without reading the code.
#include <sstream>
#include <stdexcept>
#include <string>

namespace common {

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

} // namespace common
