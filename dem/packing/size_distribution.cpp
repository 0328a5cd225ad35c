#include "dem/packing/size_distribution.h"

#include "dem/common_names.h"
#include "dem/packing/uniform01.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace dem {

namespace {
void validate_classes(const std::vector<double> &diameters, const std::vector<double> &fractions,
                      const std::string &fraction_name) {
  require(!diameters.empty(), "number of diameter classes", 0.0, ">= 1");
  require(fractions.size() == diameters.size(), "number of " + fraction_name + "s",
          static_cast<double>(fractions.size()),
          "equal to the number of diameters (" + std::to_string(diameters.size()) + ")");
  double sum = 0.0;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const std::string index = "[" + std::to_string(k) + "]";
    require(diameters[k] > 0.0 && std::isfinite(diameters[k]), "diameter" + index + " (m)", diameters[k],
            "> 0 and finite");
    require(fractions[k] >= 0.0 && std::isfinite(fractions[k]), fraction_name + index, fractions[k],
            ">= 0 and finite");
    sum += fractions[k];
  }
  require(std::abs(sum - 1.0) <= 1e-9, "sum of the " + fraction_name + "s", sum, "1 within 1e-9");
}

double sphere_volume(double d) { return M_PI / 6.0 * d * d * d; }
} // namespace

SizeDistribution SizeDistribution::by_number(std::vector<double> diameters,
                                             std::vector<double> number_fractions) {
  validate_classes(diameters, number_fractions, "number fraction");
  SizeDistribution s;
  s.kind_ = Kind::classes;
  s.diameters_ = std::move(diameters);
  s.fractions_ = std::move(number_fractions);
  const std::size_t n = s.diameters_.size();
  for (std::size_t k = 0; k < n; ++k)
    if (s.fractions_[k] > 0.0)
      s.last_ = k;
  // The fractions sum to 1 only within 1e-9: the cumulative sum is pinned to exactly 1 from the
  // last drawable class on, so that every u in [0, 1] maps to a class with a nonzero fraction.
  s.cumulative_.resize(n);
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sum += s.fractions_[k];
    s.cumulative_[k] = k >= s.last_ ? 1.0 : sum;
  }
  s.d_min_ = s.d_max_ = s.diameters_[s.last_];
  for (std::size_t k = 0; k < n; ++k)
    if (s.fractions_[k] > 0.0) {
      s.d_min_ = std::min(s.d_min_, s.diameters_[k]);
      s.d_max_ = std::max(s.d_max_, s.diameters_[k]);
    }
  return s;
}

SizeDistribution SizeDistribution::by_mass(std::vector<double> diameters,
                                           const std::vector<double> &mass_fractions) {
  validate_classes(diameters, mass_fractions, "mass fraction");
  // Equal densities: the mass of class k is proportional to n_k d_k^3, so n_k ~ w_k / d_k^3.
  std::vector<double> number(diameters.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    number[k] = mass_fractions[k] / (diameters[k] * diameters[k] * diameters[k]);
    sum += number[k];
  }
  for (double &n : number)
    n /= sum;
  return by_number(std::move(diameters), std::move(number));
}

SizeDistribution SizeDistribution::uniform(double d_min, double d_max) {
  require(d_min > 0.0 && std::isfinite(d_min), "minimum diameter (m)", d_min, "> 0 and finite");
  require(d_max >= d_min && std::isfinite(d_max), "maximum diameter (m)", d_max,
          ">= the minimum diameter " + std::to_string(d_min) + " m and finite");
  SizeDistribution s;
  s.kind_ = Kind::uniform;
  s.d_min_ = d_min;
  s.d_max_ = d_max;
  return s;
}

namespace {
void require_not_empty(bool empty) {
  if (empty)
    throw InputError(
        "size distribution is empty: build it with SizeDistribution::by_number, by_mass or uniform");
}
} // namespace

double SizeDistribution::diameter_quantile(double u) const {
  require_not_empty(empty());
  require(u >= 0.0 && u <= 1.0, "cumulative number fraction", u, "in [0, 1]");
  if (kind_ == Kind::uniform)
    return d_min_ + u * (d_max_ - d_min_);
  // The first class whose cumulative fraction exceeds u; u = 1 falls on the last drawable class.
  const auto k = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) -
                                          cumulative_.begin());
  return diameters_[std::min(k, last_)];
}

double SizeDistribution::sample_radius(std::mt19937_64 &rng) const {
  return 0.5 * diameter_quantile(uniform01(rng));
}

std::vector<double> SizeDistribution::sample_radii(std::size_t n, std::mt19937_64 &rng) const {
  std::vector<double> r(n);
  for (std::size_t k = 0; k < n; ++k)
    r[k] = 0.5 * diameter_quantile(
                     std::min(1.0, (static_cast<double>(k) + uniform01(rng)) / static_cast<double>(n)));
  // Fisher-Yates shuffle written out because std::shuffle is implementation-defined; the modulo
  // bias of a 64-bit draw is below n / 2^64, negligible.
  for (std::size_t i = n; i > 1; --i)
    std::swap(r[i - 1], r[rng() % i]);
  return r;
}

double SizeDistribution::mean_volume() const {
  require_not_empty(empty());
  if (kind_ == Kind::uniform) {
    if (d_max_ == d_min_)
      return sphere_volume(d_min_);
    const double d3 = (std::pow(d_max_, 4) - std::pow(d_min_, 4)) / (4.0 * (d_max_ - d_min_));
    return M_PI / 6.0 * d3;
  }
  double v = 0.0;
  for (std::size_t k = 0; k < diameters_.size(); ++k)
    v += fractions_[k] * sphere_volume(diameters_[k]);
  return v;
}

double SizeDistribution::max_diameter() const {
  require_not_empty(empty());
  return d_max_;
}

double SizeDistribution::min_diameter() const {
  require_not_empty(empty());
  return d_min_;
}

} // namespace dem
