#include "cyclic.h"

#include "common/entry_error.h"

namespace triaxial {

Cyclic::Cyclic(Target::Kind control, double mean, double amplitude, unsigned int cycles)
    : control_(control), mean_(mean), amplitude_(amplitude), cycles_(cycles) {}

double Cyclic::path_strain(const LoadingContext &c) const {
  // Strain control: exact; deviator control: the ramp strain per half cycle (an estimate).
  const double half = control_ == Target::Kind::strain ? 2.0 * amplitude_ : c.ramp_strain;
  return (control_ == Target::Kind::strain ? mean_ + amplitude_ : c.ramp_strain) + 2.0 * cycles_ * half;
}

void Cyclic::run(Stages &stages, const LoadingContext &c) const {
  // The last turn of a strain-controlled program is the test's end (no fall); a deviator target
  // ends as every other, with the platen at rest.
  const Target upper{control_, mean_ + amplitude_}, lower{control_, mean_ - amplitude_};
  const bool by_strain = control_ == Target::Kind::strain;
  if (!run_segment(stages, c, upper, c.final_axial_strain, false))
    return;
  for (unsigned int k = 0; k < cycles_; ++k)
    if (!run_segment(stages, c, lower, c.final_axial_strain, false) ||
        !run_segment(stages, c, upper, c.final_axial_strain, by_strain && k + 1 == cycles_))
      return;
}

void Cyclic::declare(ProgramEntries &e) {
  e.declare_selection(
      "Control", "axial strain", "axial strain|deviator",
      "What cycles: the axial strain 1 - H / H_0 (from the consolidated height) or the deviator "
      "q = sigma_a - sigma_r (Pa); either way the platen is strain-controlled at Loading/Strain rate.");
  e.declare_double("Mean", 0.005, -1e12, 1e12, "The cycles' mean strain, or mean deviator (Pa).");
  e.declare_double("Amplitude", 0.001, 0, 1e12,
                   "Half the cycles' range, > 0: the turns are at Mean - Amplitude and Mean + Amplitude.");
  e.declare_integer("Cycles", 10, 1, 1000000,
                    "The number of cycles N, >= 1, after the first loading to the upper bound.");
  e.declare_selection(
      "Mode", "one-way", "one-way|two-way",
      "one-way: Amplitude <= Mean (compression throughout); two-way: Amplitude > Mean (each cycle "
      "enters extension: q < 0, or the specimen longer than consolidated).");
}

std::unique_ptr<LoadingProgram> Cyclic::make(const ProgramEntries &e, const LoadingContext &c) {
  const bool strain = e.get("Control") == "axial strain";
  const double mean = e.get_double("Mean"), amplitude = e.get_double("Amplitude");
  const long cycles = e.get_integer("Cycles");
  const std::string amp = e.entry_name("Amplitude");
  common::require_entry(amplitude > 0.0, amp, amplitude, "> 0");
  if (e.get("Mode") == "one-way")
    common::require_entry(
        amplitude <= mean, amp, amplitude,
        "<= " + e.entry_name("Mean") + " = " + std::to_string(mean) +
            " in a one-way program (Mode = one-way); larger amplitudes need Mode = two-way");
  else
    common::require_entry(amplitude > mean, amp, amplitude,
                          "> " + e.entry_name("Mean") + " = " + std::to_string(mean) +
                              " in a two-way program (Mode = two-way); smaller amplitudes are one-way");
  if (strain)
    common::require_entry(mean + amplitude < c.final_axial_strain, amp, amplitude,
                          "below Loading/Final axial strain - Mean = " +
                              std::to_string(c.final_axial_strain - mean) + " (the limit of every segment)");
  return std::make_unique<Cyclic>(strain ? Target::Kind::strain : Target::Kind::deviator, mean, amplitude,
                                  static_cast<unsigned int>(cycles));
}

} // namespace triaxial
