#include "pds_aero/confluence_moment.hpp"

#include <cmath>

namespace pds::aero {

namespace {
constexpr double kGridStep_rad = 0.02 * M_PI / 180.0;
constexpr int kBisections = 60;
}  // namespace

double cmConfluence(const AeroCoefficients& c, double alpha_rad, const CanopyGeometry& g) {
  const double a = alpha_rad + g.rigging_angle_rad;
  return c.CM + (g.line_length_m / g.chord_m) * (c.CD * std::cos(a) - c.CL * std::sin(a));
}

double cmConfluence(const AeroTable& table, double alpha_rad, const CanopyGeometry& g) {
  return cmConfluence(table.at(alpha_rad), alpha_rad, g);
}

std::vector<Trim> findTrims(const AeroTable& table, const CanopyGeometry& g, double lo_rad, double hi_rad) {
  std::vector<Trim> trims;
  auto f = [&](double a) { return cmConfluence(table, a, g); };
  // A sign change is (f < 0) flipping; an exact zero counts as positive, so it is found once.
  double a0 = lo_rad, f0 = f(a0);
  const int n = static_cast<int>(std::ceil((hi_rad - lo_rad) / kGridStep_rad));
  for (int i = 1; i <= n; ++i) {
    const double a1 = std::min(hi_rad, lo_rad + i * kGridStep_rad);
    const double f1 = f(a1);
    if ((f0 < 0.0) != (f1 < 0.0)) {
      double lo = a0, hi = a1;
      for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        if ((f(mid) < 0.0) == (f0 < 0.0))
          lo = mid;
        else
          hi = mid;
      }
      trims.push_back({0.5 * (lo + hi), (f1 - f0) / (a1 - a0)});
    }
    a0 = a1;
    f0 = f1;
  }
  return trims;
}

}  // namespace pds::aero
