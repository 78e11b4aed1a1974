#include "pds_dynamics/apparent_mass.hpp"

#include <algorithm>
#include <cmath>

namespace pds::dynamics {

double apparentMassTensorScale(const ParafoilParams& p, const EffectList& effects) {
  double k = p.apparent_mass_tensor ? 1.0 : 0.0;
  for (const auto& e : effects) k += e->apparentMassTensorScale();
  return k;
}

ApparentMass scaled(ApparentMass am, double factor) {
  am.mass_kg *= factor;
  am.inertia_kgm2 *= factor;
  am.mass_rate_kgps *= factor;
  am.inertia_rate_kgm2ps *= factor;
  return am;
}

ApparentMass lissamanBrownTensor(const ParafoilParams& p, double rho, double area_m2, double area_rate_m2ps) {
  ApparentMass am;
  if (area_m2 <= 0.0) return am;
  const double b = p.span_m * area_m2 / p.final_area_m2;  // the opened span
  const double b_rate = p.span_m * area_rate_m2ps / p.final_area_m2;
  const double c = p.chord_m, ts = p.thickness_ratio, as = p.arc_ratio;
  const double t = ts * c, as2 = as * as, ts2 = ts * ts;
  const double k = b / (b + c);  // AR / (1 + AR), AR = b / c
  // Lissaman & Brown (AIAA-93-1236), translational terms.
  const double A = 0.666 * rho * (1.0 + 8.0 / 3.0 * as2) * t * t * b;
  // B holds no span: for the whole canopy it is the spanwise flow round its tips. A staged canopy
  // takes the opened fraction of it (our choice), so it too grows from zero with S'.
  const double B = 0.267 * rho * (1.0 + 2.0 * as2 / ts2 * (1.0 - ts2)) * t * t * c * (b / p.span_m);
  const double C = 0.785 * rho * std::sqrt(1.0 + 2.0 * as2 * (1.0 - ts2)) * k * b * c * c;
  // Lissaman & Brown, rotational terms: I_B's (1 + pi/6 (1 + AR) AR a*^2 t*^2) written out in b.
  const double IA = 0.055 * rho * k * b * b * b * c * c;
  const double IB = 0.0308 * rho * std::pow(c, 4) * (b * b / (b + c) + M_PI / 6.0 * as2 * ts2 * b * b * b / (c * c));
  const double IC = 0.0555 * rho * (1.0 + 8.0 * as2) * t * t * b * b * b;
  am.mass_kg = Eigen::Vector3d(A, B, C);
  am.inertia_kgm2 = Eigen::Vector3d(IA, IB, IC);
  // d/db of each term (rho held: its change with altitude is under 0.1 %/s), times db/dt.
  const double dA = A / b, dB = B / b, dC = C * (2.0 / b - 1.0 / (b + c));
  const double dIA = IA * (4.0 / b - 1.0 / (b + c));
  const double dIB = 0.0308 * rho * std::pow(c, 4) *
                     (b * (b + 2.0 * c) / ((b + c) * (b + c)) + M_PI / 2.0 * as2 * ts2 * b * b / (c * c));
  const double dIC = 3.0 * IC / b;
  am.mass_rate_kgps = Eigen::Vector3d(dA, dB, dC) * b_rate;
  am.inertia_rate_kgm2ps = Eigen::Vector3d(dIA, dIB, dIC) * b_rate;
  return am;
}

}  // namespace pds::dynamics
