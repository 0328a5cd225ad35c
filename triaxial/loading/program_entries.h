#pragma once
// A loading program's parameter entries, declared and read without the parameter-file library:
// the app implements this on deal.II's ParameterHandler (each program's entries in its own
// subsection of Loading), so that the protocol library stays free of deal.II.  Ranges are
// declared with the entry (print-parameters shows them); what a range cannot say (a list's
// order, an amplitude against a mean) a program checks itself, throwing common::InputError
// with the entry's full name (entry_name()).
#include <string>
#include <vector>

namespace triaxial {

class ProgramEntries {
public:
  virtual ~ProgramEntries() = default;
  /// "Loading/<Subsection>/<entry>", as an error message names it.
  virtual std::string entry_name(const std::string &entry) const = 0;

  virtual void declare_double(const std::string &entry, double default_value, double low, double high,
                              const std::string &documentation) = 0;
  /// A comma-separated list of at least one number, each in [low, high].
  virtual void declare_doubles(const std::string &entry, const std::string &default_value, double low,
                               double high, const std::string &documentation) = 0;
  virtual void declare_integer(const std::string &entry, long default_value, long low, long high,
                               const std::string &documentation) = 0;
  /// One of `options`, separated by '|'.
  virtual void declare_selection(const std::string &entry, const std::string &default_value,
                                 const std::string &options, const std::string &documentation) = 0;

  virtual double get_double(const std::string &entry) const = 0;
  virtual std::vector<double> get_doubles(const std::string &entry) const = 0;
  virtual long get_integer(const std::string &entry) const = 0;
  virtual std::string get(const std::string &entry) const = 0;
};

} // namespace triaxial
