// An effect defined only in this test, registered at run time, is considered and found.
#include <gtest/gtest.h>

#include "diagnosis_test_support.hpp"

using namespace pds;

namespace {
// The vehicle's drag area is off by a factor (e.g. a wrong wind-tunnel value).
class VehicleDragScale final : public dynamics::Effect {
 public:
  VehicleDragScale() { declare({"scale", 1.0, 0.3, 3.0, "x CD*S", false, 1.0}); }
  std::string id() const override { return "test_vehicle_drag_scale"; }
  std::string description() const override { return "vehicle drag area times a constant"; }
  std::unique_ptr<dynamics::Effect> clone() const override { return std::make_unique<VehicleDragScale>(*this); }
  void modifyVehicleDragArea(const dynamics::EffectContext&, double& cda) const override { cda *= value(0); }
};
}  // namespace

TEST(Diagnosis, AnEffectRegisteredInTheTestIsFound) {
  dynamics::EffectRegistry::instance().add("test_vehicle_drag_scale", [] { return std::make_unique<VehicleDragScale>(); });
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  analysis::DiagnosisOptions opt;
  const auto flights = test::hiddenEffectFlights({test::effect("test_vehicle_drag_scale", {{"scale", 1.6}})}, base, opt.compare);
  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  ASSERT_EQ(r.verdict, analysis::Verdict::kEffectFound) << r.explanation;
  EXPECT_EQ(r.ranking.front().candidate.effect, "test_vehicle_drag_scale");
  EXPECT_NEAR(test::estimateOf(r.ranking.front(), "scale"), 1.6, 0.05);
}
