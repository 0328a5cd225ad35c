#pragma once
// The loading programs, each registered once (program_types.cpp): its keyword in
// Loading/Program, the subsection of Loading that holds its entries (none for the monotonic
// program, whose entries are Loading's own), and how to declare and read them.
#include "loading_program.h"
#include "program_entries.h"

#include <memory>
#include <vector>

namespace triaxial {

struct ProgramType {
  const char *keyword;    ///< in Loading/Program
  const char *subsection; ///< of Loading, or nullptr
  void (*declare)(ProgramEntries &entries);
  /// Reads and checks the entries (common::InputError naming the entry).
  std::unique_ptr<LoadingProgram> (*make)(const ProgramEntries &entries, const LoadingContext &context);
};

const std::vector<ProgramType> &program_types();
/// "monotonic|reversals|..." (Loading/Program's selection).
std::string program_keywords();

} // namespace triaxial
