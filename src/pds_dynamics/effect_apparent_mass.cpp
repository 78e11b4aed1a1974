// apparent_mass: the air an inflating canopy sets in motion, as a multiple k of Lissaman and Brown's
// apparent-mass tensor (AIAA-93-1236: added masses along the canopy's tangential, spanwise and
// normal axes and added inertias about them, growing with the opened span; apparent_mass.hpp),
// applied with Kirchhoff's equations and the momentum change of the growing terms (pds_model.cpp).
// k = 1 is the tensor as Lissaman and Brown give it; 0 is none.
#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class ApparentMass final : public Effect {
 public:
  ApparentMass() {
    declare({"k", 0.5, 0.0, 3.0, "x Lissaman-Brown"});
    parametersChanged();
  }
  std::string id() const override { return "apparent_mass"; }
  std::string description() const override {
    return "apparent mass and inertia: k x Lissaman-Brown's tensor (normal, tangential, spanwise, rotational), growing "
           "with S'";
  }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<ApparentMass>(*this); }
  double apparentMassTensorScale() const override { return k_; }

 private:
  void parametersChanged() override { k_ = value(0); }
  double k_ = 0.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_apparent_mass() { return std::make_unique<ApparentMass>(); }
}  // namespace pds::dynamics
