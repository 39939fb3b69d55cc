// The object's local stiffness from a press: the normal force against the tip's travel into
// the surface, fitted by least squares (F = k (s - s0)). The object yields under the tip (a
// thin-walled bottle, about 0.75 mm at 1.5 N), so recorded points are corrected to the
// undeformed surface by F / k along the normal.
#pragma once

#include <cmath>
#include <cstdint>

namespace tactus::explore {

class StiffnessFit {
 public:
  void Reset() {
    n_ = 0;
    s_ = ss_ = f_ = sf_ = 0.0;
  }
  void Add(double travel_m, double force_n) {
    ++n_;
    s_ += travel_m;
    ss_ += travel_m * travel_m;
    f_ += force_n;
    sf_ += travel_m * force_n;
  }
  std::uint32_t count() const { return n_; }
  // The slope in N/m, or `fallback` with fewer than `min_samples`, too little spread in
  // travel, or a slope outside [min, max].
  double Stiffness(double fallback, std::uint32_t min_samples = 8, double min_k = 100.0,
                   double max_k = 1e6) const {
    if (n_ < min_samples) return fallback;
    const double n = static_cast<double>(n_);
    const double var = ss_ - s_ * s_ / n;
    if (!(var > 1e-12 * n)) return fallback;  // less than ~1 um of spread
    const double k = (sf_ - s_ * f_ / n) / var;
    return std::isfinite(k) && k >= min_k && k <= max_k ? k : fallback;
  }

 private:
  std::uint32_t n_ = 0;
  double s_ = 0.0, ss_ = 0.0, f_ = 0.0, sf_ = 0.0;
};

}  // namespace tactus::explore
