#pragma once
// Monotonic loading with unload-reload loops: the specimen is loaded to each reversal point in
// turn (an axial strain or a stress ratio sigma_a / sigma_r), unloaded there to its unload
// target (a deviator q in Pa, a fraction of the q reached, or a strain decrement), reloaded
// and loaded on to the next point; after the last loop to Loading/Final axial strain.  Every
// segment is strain-controlled (strain_path.h): smooth reversals, turning points listed.
#include "loading_program.h"
#include "program_entries.h"
#include "strain_path.h"

#include <vector>

namespace triaxial {

class Reversals : public LoadingProgram {
public:
  /// `points`: increasing axial strains or stress ratios (Target::Kind::strain or stress_ratio);
  /// `unloads`: one target per point (or one for all).
  Reversals(std::vector<Target> points, std::vector<Target> unloads);
  const char *name() const override { return "reversals"; }
  double path_strain(const LoadingContext &c) const override;
  void run(Stages &stages, const LoadingContext &c) const override;

  static void declare(ProgramEntries &entries);
  static std::unique_ptr<LoadingProgram> make(const ProgramEntries &entries, const LoadingContext &c);

private:
  std::vector<Target> points_, unloads_;
};

} // namespace triaxial
