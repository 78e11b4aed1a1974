// The verdict's null calibration (null_calibration.hpp): the Student-t distribution against known
// values, the stated false-alarm rate of the prediction bound on normal null draws, and the reader's
// errors, and the refusal of a calibration for a run that views the flights otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/identification/null_calibration.hpp"
#include "pds_common/input_error.hpp"
#include "temp_dir_support.hpp"

namespace pds {
namespace {

TEST(StudentT, KnownValues) {
  EXPECT_NEAR(analysis::studentTCdf(0.0, 5.0), 0.5, 1e-12);
  EXPECT_NEAR(analysis::studentTCdf(1.0, 1.0), 0.75, 1e-10);        // Cauchy: 1/2 + atan(1)/pi
  EXPECT_NEAR(analysis::studentTCdf(2.0, 2.0), 0.5 + 2.0 / (2.0 * std::sqrt(2.0 + 4.0)), 1e-10);  // 1/2 + t / (2 sqrt(2 + t^2))
  EXPECT_NEAR(analysis::studentTCdf(2.228138851964, 10.0), 0.975, 1e-9);  // the tabulated 97.5 % point, 10 dof
  EXPECT_NEAR(analysis::studentTCdf(1.959963984540, 1e7), 0.975, 1e-6);    // the normal limit
  EXPECT_NEAR(analysis::studentTCdf(-1.5, 4.0), 1.0 - analysis::studentTCdf(1.5, 4.0), 1e-12);
}

// The bound's promise: a new null draw exceeds it with probability alpha, whatever the null's mean
// and spread, when the null set is a normal sample of that size.
TEST(NullCalibration, PredictionBoundHasTheStatedFalseAlarmRate) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> draw(8.0, 5.0);
  const double alpha = 0.05;
  const int trials = 40000;
  int alarms = 0;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> null(12);
    for (double& x : null) x = draw(rng);
    if (draw(rng) > analysis::predictiveBound(null, alpha)) ++alarms;
  }
  const double rate = static_cast<double>(alarms) / trials;
  // 4 binomial standard errors of the rate at 40000 trials: 0.0044.
  EXPECT_NEAR(rate, alpha, 4.0 * std::sqrt(alpha * (1.0 - alpha) / trials));
}

TEST(NullCalibration, ExceedanceAndBoundAreInverse) {
  const std::vector<double> null{3.0, 9.5, 12.0, 4.2, 7.7, 10.1};
  for (double a : {0.01, 0.05, 0.2}) EXPECT_NEAR(analysis::predictiveExceedance(null, analysis::predictiveBound(null, a)), a, 1e-9);
  EXPECT_TRUE(std::isnan(analysis::predictiveExceedance({1.0, 2.0}, 3.0))) << "two values are not a null distribution";
}

TEST(NullCalibration, ReaderNamesTheKey) {
  const test::TempDir dir("null_calibration");
  const std::string path = (dir.path() / "cal.yaml").string();
  auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  write("format: pds-null-calibration/1\ndomain: segmented\nsegment_window_s: 8\nparafoil_pitch: true_parafoil_pitch\nlargest_held_out_pct: [1, 2, 3]\n"
        "held_out_pct: {inflation_lag: [1, -500, 3]}\n");
  const analysis::NullCalibration c = analysis::loadNullCalibration(path);
  EXPECT_EQ(c.held_out_pct.at("inflation_lag")[1], -analysis::kHeldOutClip_pct) << "a gain below -100 % is clipped";
  write("format: pds-null-calibration/1\ndomain: segmented\nparafoil_pitch: vehicle_pitch\nlargest_held_out_pct: [1, 2, 3]\nheld_out_pct: {x: [1, 2]}\n");
  try {
    analysis::loadNullCalibration(path);
    FAIL() << "a label with the wrong number of values was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("held_out_pct.x"), std::string::npos) << e.what();
  }
  write("format: pds-null-calibration/1\ndomain: segmented\nparafoil_pitch: vehicle_pitch\nlargest_held_out_pct: [1, 2]\nheld_out_pct: {}\n");
  EXPECT_THROW(analysis::loadNullCalibration(path), InputError);
  EXPECT_EQ(c.domain, analysis::DiagnosisDomain::kSegmented);
  EXPECT_EQ(c.parafoil_pitch, replay::ParafoilPitchSource::kTrueParafoilPitch);
  EXPECT_FALSE(c.refit_aero) << "a calibration without the key was measured without the table refit";
  const std::string minimal = "format: pds-null-calibration/1\ndomain: segmented\nparafoil_pitch: vehicle_pitch\nlargest_held_out_pct: [1, 2, 3]\nheld_out_pct: {}\n";
  write(minimal + "refit_aero: true\n");
  EXPECT_TRUE(analysis::loadNullCalibration(path).refit_aero);
  write(minimal + "refit_aero: sometimes\n");
  try {
    analysis::loadNullCalibration(path);
    FAIL() << "refit_aero: sometimes was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refit_aero"), std::string::npos) << e.what();
  }
  for (const char* key : {"domain: sideways", "parafoil_pitch: roll"}) {
    const std::string k(key);
    std::string text = "format: pds-null-calibration/1\ndomain: segmented\nparafoil_pitch: vehicle_pitch\nlargest_held_out_pct: [1, 2, 3]\nheld_out_pct: {}\n";
    const std::string name = k.substr(0, k.find(':'));
    const std::size_t at = text.find(name + ":");
    text.replace(at, text.find('\n', at) - at, k);
    write(text);
    try {
      analysis::loadNullCalibration(path);
      FAIL() << "an unknown " << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    }
  }
}

// A calibration is a null for one view of the flights: its domain, window, reduction and whether the
// judge refits the table. A run that views the flights another way would judge its gains against the
// wrong null.
TEST(NullCalibration, IsRefusedForAnotherReduction) {
  analysis::DiagnosisOptions o;
  o.domain = analysis::DiagnosisDomain::kSegmented;
  analysis::NullCalibration c;
  c.source = "cal.yaml";
  c.domain = analysis::DiagnosisDomain::kSegmented;
  c.segment_window_s = o.segment_window_s;
  c.parafoil_pitch = o.compare.parafoil_pitch;
  c.largest_held_out_pct = {1.0, 2.0, 3.0};
  o.calibration = c;
  EXPECT_NO_THROW(analysis::requireCalibrationFits(o));
  o.compare.parafoil_pitch = replay::ParafoilPitchSource::kLineAxisPitch;
  try {
    analysis::requireCalibrationFits(o);
    FAIL() << "a calibration of another reduction was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parafoil_pitch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line_axis_pitch"), std::string::npos) << e.what();
  }
  o.compare.parafoil_pitch = replay::FlightReductionOptions{}.parafoil_pitch;
  o.calibration->segment_window_s = 2.0 * o.segment_window_s;
  EXPECT_THROW(analysis::requireCalibrationFits(o), InputError);
  o.calibration->segment_window_s = o.segment_window_s;
  o.refit_aero = true;
  try {
    analysis::requireCalibrationFits(o);
    FAIL() << "a calibration measured without the table refit was accepted for a run that refits it";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refit_aero"), std::string::npos) << e.what();
  }
  o.calibration->refit_aero = true;
  EXPECT_NO_THROW(analysis::requireCalibrationFits(o));
}

// What model-form error alone does to an estimate (its offsets on the null pairs) is added to the
// standard error of that candidate's presence parameter, and to nothing else.
TEST(NullCalibration, ModelFormOffsetsWidenOnlyTheirPresenceParameter) {
  analysis::DiagnosisOptions o;
  analysis::NullCalibration c;
  c.largest_held_out_pct = {1.0, 2.0, 3.0};
  c.presence_offsets["inflation_lag"]["tau_s"] = {0.3, -0.4, 0.5};
  o.calibration = c;
  const double model_form = std::sqrt((0.09 + 0.16 + 0.25) / 3.0);
  EXPECT_NEAR(analysis::modelFormVariance(c, "inflation_lag", "tau_s"), model_form * model_form, 1e-15);
  EXPECT_TRUE(std::isnan(analysis::modelFormVariance(c, "inflation_lag", "other")));
  auto verdict = [](const std::string& label) {
    analysis::CandidateVerdict v;
    v.candidate.label = label;
    v.candidate.fitted = {{"tau_s", 0.5, 0.0, 3.0, 0.0, true, "s"}};
    v.params = {{"tau_s", "s", 1.0, 0.1, 0.0, false, 10.0}};
    return v;
  };
  analysis::CandidateVerdict lag = verdict("inflation_lag"), other = verdict("pitch_damping");
  analysis::scoreCandidate(lag, o);
  analysis::scoreCandidate(other, o);
  EXPECT_NEAR(lag.params[0].model_form_std_error, model_form, 1e-12);
  EXPECT_NEAR(lag.params[0].std_error, std::hypot(0.1, model_form), 1e-12);
  EXPECT_NEAR(lag.params[0].z, 1.0 / std::hypot(0.1, model_form), 1e-9);
  EXPECT_DOUBLE_EQ(other.params[0].std_error, 0.1) << "no offsets for this candidate: nothing added";
  EXPECT_TRUE(std::isnan(other.params[0].model_form_std_error));
}

TEST(NullCalibration, ReadsPresenceOffsetsOnePerNullPair) {
  const test::TempDir dir("null_calibration_offsets");
  const std::string path = (dir.path() / "cal.yaml").string();
  const std::string head = "format: pds-null-calibration/1\ndomain: segmented\nparafoil_pitch: true_parafoil_pitch\n"
                           "largest_held_out_pct: [1, 2, 3]\nheld_out_pct: {}\n";
  std::ofstream(path) << head << "presence_offsets: {\"inflation_lag\": {tau_s: [0.1, 0.2, 0.3]}}\n";
  const analysis::NullCalibration c = analysis::loadNullCalibration(path);
  EXPECT_EQ(c.presence_offsets.at("inflation_lag").at("tau_s").size(), 3u);
  std::ofstream(path) << head << "presence_offsets: {\"inflation_lag\": {tau_s: [0.1, 0.2]}}\n";
  try {
    analysis::loadNullCalibration(path);
    FAIL() << "offsets of the wrong length were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("presence_offsets.inflation_lag.tau_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pds
