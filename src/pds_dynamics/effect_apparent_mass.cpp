// apparent_mass: an inflating canopy accelerates the air around it. Added mass
// m_a = k rho c S' (a flat plate moving normal to itself carries about (pi/4) rho c^2 b,
// Lissaman & Brown AIAA-93-1236), and while S' grows the entrained air's momentum change
// -(dm_a/dt) v_air acts on the canopy (the momentum-change force of a growing mass).
#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class ApparentMass final : public Effect {
 public:
  ApparentMass() {
    declare({"k", 0.8, 0.0, 3.0, "x rho c S'"});
    parametersChanged();
  }
  std::string id() const override { return "apparent_mass"; }
  std::string description() const override {
    return "added air mass k rho c S' moving with the canopy, with the momentum-change force while S' grows";
  }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<ApparentMass>(*this); }
  void addedMass(const EffectContext& ctx, double area_rate_m2ps, double& mass_kg, double& mass_rate_kgps) const override {
    mass_kg += k_ * ctx.rho_kgpm3 * ctx.chord_m * ctx.area_m2;
    mass_rate_kgps += k_ * ctx.rho_kgpm3 * ctx.chord_m * area_rate_m2ps;
  }

 private:
  void parametersChanged() override { k_ = value(0); }
  double k_ = 0.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_apparent_mass() { return std::make_unique<ApparentMass>(); }
}  // namespace pds::dynamics
