#include "program_types.h"

#include "cyclic.h"
#include "isotropic.h"
#include "monotonic.h"
#include "reversals.h"

namespace triaxial {

namespace {
void no_entries(ProgramEntries &) {}
std::unique_ptr<LoadingProgram> make_monotonic(const ProgramEntries &, const LoadingContext &) {
  return std::make_unique<Monotonic>();
}
} // namespace

const std::vector<ProgramType> &program_types() {
  static const std::vector<ProgramType> types{
      {"monotonic", nullptr, no_entries, make_monotonic},
      {"reversals", "Reversals", Reversals::declare, Reversals::make},
      {"cyclic", "Cyclic", Cyclic::declare, Cyclic::make},
      {"isotropic", "Isotropic", Isotropic::declare, Isotropic::make},
  };
  return types;
}

std::string program_keywords() {
  std::string keywords;
  for (const ProgramType &t : program_types())
    keywords += (keywords.empty() ? "" : "|") + std::string(t.keyword);
  return keywords;
}

} // namespace triaxial
