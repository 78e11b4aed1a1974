// The study's reduction, applied to a drop the model simulated, gives back the model's own
// parafoil C_L, C_D and alpha in settled flight (noise-free, then with sensor noise), where the
// study's steady-state reasoning holds.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_analysis/comparison/sensor_noise.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_replay/flight_reduction.hpp"

using namespace pds;

namespace {
constexpr double kDeg = M_PI / 180.0;
// Mean over the settled window (the last 20 s of the drop).
constexpr double kWindow_s = 20.0;

struct Means {
  double CL = 0, CD = 0, alpha_rad = 0;
};

Means reducedMeans(const replay::DropRecord& rec) {
  replay::FlightReductionOptions o;
  o.total_mass_kg = replay::vehicleAndParafoilMass_kg(rec.meta);
  const replay::FlightReduction f = replay::reduceFlight(rec, o);
  Means m;
  int n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.time_s[i] < f.time_s.back() - kWindow_s) continue;
    m.CL += f.CL[i];
    m.CD += f.CD[i];
    m.alpha_rad += f.alpha_parafoil_rad[i];
    ++n;
  }
  m.CL /= n;
  m.CD /= n;
  m.alpha_rad /= n;
  return m;
}

Means modelMeans(const dynamics::SimulationResult& r) {
  Means m;
  int n = 0;
  for (const auto& s : r.samples) {
    if (s.t_s < r.samples.back().t_s - kWindow_s) continue;
    m.CL += s.coeffs.CL;
    m.CD += s.coeffs.CD;
    m.alpha_rad += s.alpha_rad;
    ++n;
  }
  m.CL /= n;
  m.CD /= n;
  m.alpha_rad /= n;
  return m;
}

void expectRecovered(const char* config, double cl_tol, double cd_tol, double alpha_tol_deg, bool noise) {
  const dynamics::Scenario sc = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + config);
  const dynamics::SimulationResult r = dynamics::Simulator(sc).run();
  replay::DropRecord rec = analysis::recordFromSimulation(sc, r);
  if (noise) analysis::addSensorNoise(rec, analysis::SensorNoise{}, 42);
  const Means reduced = reducedMeans(rec), model = modelMeans(r);
  EXPECT_NEAR(reduced.CL, model.CL, cl_tol) << config;
  EXPECT_NEAR(reduced.CD, model.CD, cd_tol) << config;
  EXPECT_NEAR(reduced.alpha_rad / kDeg, model.alpha_rad / kDeg, alpha_tol_deg) << config;
}
}  // namespace

// Tolerances: the reduction's M leaves out the enclosed air (its weight is carried by buoyancy, as
// in the model) and takes the parafoil alpha from the vehicle's attitude through the rigging and
// hanging angles, which holds only while the vehicle hangs on the line axis; at the settled trims
// the hinge deflects by well under a degree.
TEST(ReductionOfSimulatedDrop, RecoversTheModelsCoefficientsNoiseFree) {
  expectRecovered("p3d5_like.yaml", 0.02, 0.02, 1.0, false);
  expectRecovered("p3d3_like_pitch.yaml", 0.02, 0.02, 1.0, false);
}

TEST(ReductionOfSimulatedDrop, RecoversTheModelsCoefficientsWithSensorNoise) {
  expectRecovered("p3d5_like.yaml", 0.03, 0.03, 1.5, true);
  expectRecovered("p3d3_like_pitch.yaml", 0.03, 0.03, 1.5, true);
}
