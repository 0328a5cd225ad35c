#pragma once
// An input error about one entry "Section/Entry" of the parameters.  The checks after parsing
// (validate(), a loading program's own checks) know the entry but not where it was set; the app
// catches this error and prefixes the origin of the entry: "FILE:LINE", "--set '...'" or
// "(default)".
#include "common/error.h"

#include <string>

namespace common {

class EntryError : public InputError {
public:
  EntryError(std::string entry, const std::string &message)
      : InputError(message), entry_(std::move(entry)) {}
  /// "Section/Entry", as ParameterFile::origin() takes it.
  const std::string &entry() const { return entry_; }

private:
  std::string entry_;
};

/// Throws EntryError(entry, "<quantity> = <value> is out of range: must be <range>") unless ok;
/// the quantity is the entry itself unless given (e.g. "Particles/Fractions: sum").
inline void require_entry(bool ok, const std::string &entry, double value, const std::string &range,
                          const std::string &quantity = "") {
  try {
    require(ok, quantity.empty() ? entry : quantity, value, range);
  } catch (const InputError &e) {
    throw EntryError(entry, e.what());
  }
}

} // namespace common
