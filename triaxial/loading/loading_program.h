#pragma once
// A loading program: what the platens and the confinement do after the consolidation
// (Stages::begin_loading), as a sequence of segments, each ending at a turning point
// (Stages::end_segment).  One program per file in this folder, registered once in
// program_types.cpp with its parameter entries (program_entries.h), so that a new program is a
// new file here and a line there, not an edit of the app.
//
// A program is its settings, read and checked when the parameter file is read (before any
// work); run() keeps its state on the stack, so one program object can run several specimens.
#include "triaxial/stages.h"

#include <memory>
#include <string>

namespace triaxial {

/// The entries of the Loading section every program shares.
struct LoadingContext {
  double strain_rate = 1.0;       ///< axial strain rate (1/s) of the strain-controlled segments
  double ramp_strain = 0.002;     ///< strain over which a segment's speed rises from rest (and falls to it)
  double confining_stress = 80e3; ///< sigma_3 (Pa) of the consolidation
  double final_axial_strain = 0.05;
  std::uint64_t max_hold_steps = 400000; ///< a hold (isotropic) not at rest by then is an error
};

class LoadingProgram {
public:
  virtual ~LoadingProgram() = default;
  /// Its keyword in Loading/Program.
  virtual const char *name() const = 0;
  /// The stage its rows belong to (the history's stage column).
  virtual Stage stage() const { return Stage::shear; }
  /// The axial strain (absolute values summed over the segments) the program travels, or an
  /// estimate where a segment ends at a stress: the progress lines' spacing.
  virtual double path_strain(const LoadingContext &c) const = 0;
  /// Runs it on the consolidated specimen (after Stages::begin_loading).  Throws
  /// std::runtime_error where a hold does not come to rest.
  virtual void run(Stages &stages, const LoadingContext &c) const = 0;
};

} // namespace triaxial
