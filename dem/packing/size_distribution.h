#pragma once
// The particle size distribution of a sample: diameter classes with number or mass fractions
// (a sieve curve), or diameters uniformly distributed by number over [d_min, d_max].
// Mass fractions assume one density for all classes, so the number fraction of class k is
// n_k = (w_k / d_k^3) / sum_j (w_j / d_j^3).
#include <random>
#include <vector>

namespace dem {

class SizeDistribution {
public:
  /// An empty distribution; it must be replaced by one of the named constructors before use.
  SizeDistribution() = default;

  /// Diameters (m, > 0) with number fractions (>= 0, summing to 1 within 1e-9).
  static SizeDistribution by_number(std::vector<double> diameters, std::vector<double> number_fractions);
  /// Diameters (m, > 0) with mass fractions (>= 0, summing to 1 within 1e-9), equal densities.
  static SizeDistribution by_mass(std::vector<double> diameters, const std::vector<double> &mass_fractions);
  /// Diameters uniformly distributed by number over [d_min, d_max] (m), 0 < d_min <= d_max.
  static SizeDistribution uniform(double d_min, double d_max);

  bool empty() const { return kind_ == Kind::empty; }

  /// The diameter below which a number fraction u of the particles lies (m):
  /// the inverse of the cumulative number distribution, u in [0, 1].
  double diameter_quantile(double u) const;
  /// One radius (m) drawn independently.
  double sample_radius(std::mt19937_64 &rng) const;
  /// n radii (m) by stratified sampling: one draw from each of the n equal-probability strata
  /// [k/n, (k+1)/n) of the cumulative distribution, in random order.  Every radius still follows
  /// the distribution, but the realised class counts differ from n * fraction by less than 1,
  /// so the solid volume of a sample (and so its porosity) is not subject to the sampling noise
  /// of independent draws, ~ CV(volume) / sqrt(n).
  std::vector<double> sample_radii(std::size_t n, std::mt19937_64 &rng) const;

  /// Expected sphere volume E[pi d^3 / 6] (m^3); for the uniform range
  /// E[d^3] = (d_max^4 - d_min^4) / (4 (d_max - d_min)).
  double mean_volume() const;
  /// Largest and smallest diameter that can be drawn (m): classes with a zero fraction excluded.
  double max_diameter() const;
  double min_diameter() const;

  /// The classes and their number fractions (empty for a uniform range).
  const std::vector<double> &diameters() const { return diameters_; }
  const std::vector<double> &number_fractions() const { return fractions_; }

private:
  enum class Kind { empty, classes, uniform };
  Kind kind_ = Kind::empty;
  std::vector<double> diameters_, fractions_;
  std::vector<double> cumulative_; // cumulative number fraction up to and including class k
  std::size_t last_ = 0;           // the last class with a nonzero fraction
  double d_min_ = 0.0, d_max_ = 0.0;
};

} // namespace dem
