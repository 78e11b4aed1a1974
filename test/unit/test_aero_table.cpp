// Aero tables: the study's step functions with linear interpolation, validated at load.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pds_aero/aero_table.hpp"
#include "pds_common/input_error.hpp"

using namespace pds::aero;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string tableText(const std::string& cl_alpha, const std::string& cl_values, const std::string& oor = "hold") {
  return "format: pds-aero-table/1\nname: t\nout_of_range: " + oor + "\nCL: {alpha_deg: " + cl_alpha +
         ", values: " + cl_values + "}\nCD: {alpha_deg: [0, 10], values: [0.1, 0.2]}\nCM: {alpha_deg: [0, 10], values: [0, -0.1]}\n";
}

std::string errorOf(const std::string& text) {
  try {
    parseAeroTable(text, "bad.yaml");
  } catch (const pds::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PiecewiseLinearTable, InterpolatesLinearlyBetweenBreakpoints) {
  PiecewiseLinearTable t("CL", {0.0, 10 * kDeg, 20 * kDeg}, {0.0, 1.0, 0.5});
  bool oor = false;
  EXPECT_DOUBLE_EQ(t.at(5 * kDeg, oor), 0.5);
  EXPECT_DOUBLE_EQ(t.at(15 * kDeg, oor), 0.75);
  EXPECT_DOUBLE_EQ(t.at(10 * kDeg, oor), 1.0);
  EXPECT_FALSE(oor);
  EXPECT_NEAR(t.slopeAt(15 * kDeg), -0.5 / (10 * kDeg), 1e-12);
}

TEST(PiecewiseLinearTable, WeightsAreTheDerivativeOfTheLookup) {
  PiecewiseLinearTable t("CL", {0.0, 10 * kDeg, 20 * kDeg}, {0.3, 1.0, 0.5});
  const double a = 13 * kDeg;
  for (std::size_t k = 0; k < 3; ++k) {
    PiecewiseLinearTable bumped = t;
    bumped.mutableValues()[k] += 1e-3;
    bool oor = false;
    EXPECT_NEAR((bumped.at(a, oor) - t.at(a, oor)) / 1e-3, t.weightOf(k, a), 1e-9);
  }
}

TEST(PiecewiseLinearTable, HoldPolicyFlagsOutOfRange) {
  PiecewiseLinearTable t("CL", {0.0, 10 * kDeg}, {0.2, 0.4});
  bool oor = false;
  EXPECT_DOUBLE_EQ(t.at(-5 * kDeg, oor), 0.2);
  EXPECT_TRUE(oor);
}

TEST(AeroTable, ErrorPolicyThrowsOutsideTheTable) {
  const AeroTable t = parseAeroTable(tableText("[0, 10]", "[0.1, 0.5]", "error"), "t.yaml");
  EXPECT_NO_THROW(t.at(5 * kDeg));
  EXPECT_THROW(t.at(12 * kDeg), OutOfRangeError);
}

TEST(AeroTable, RefusesUnorderedBreakpointsNamingFileAndKey) {
  const std::string msg = errorOf(tableText("[0, 10, 5]", "[0.1, 0.5, 0.6]"));
  EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("CL.alpha_deg[2]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("strictly increase"), std::string::npos) << msg;
}

TEST(AeroTable, RefusesUnequalLengths) {
  const std::string msg = errorOf(tableText("[0, 10, 20]", "[0.1, 0.5]"));
  EXPECT_NE(msg.find("key CL"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lengths must be equal"), std::string::npos) << msg;
}

TEST(AeroTable, RefusesNonFiniteValues) {
  const std::string msg = errorOf(tableText("[0, 10]", "[0.1, .nan]"));
  EXPECT_NE(msg.find("CL.values[1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
}

TEST(AeroTable, RefusesUnknownPolicyAndMissingCoefficient) {
  EXPECT_NE(errorOf(tableText("[0, 10]", "[0.1, 0.2]", "clamp")).find("out_of_range"), std::string::npos);
  const std::string msg = errorOf("format: pds-aero-table/1\nout_of_range: hold\nCL: {alpha_deg: [0, 1], values: [0, 1]}\n");
  EXPECT_NE(msg.find("key CD"), std::string::npos) << msg;
}

TEST(AeroTable, DefaultTableHas35CoefficientsAndRoundTrips) {
  const AeroTable t = loadAeroTable(std::string(PDS_SOURCE_DIR) + "/config/v132_aero.yaml");
  EXPECT_EQ(t.entries().size(), 35u);
  const AeroTable back = parseAeroTable(aeroTableToYaml(t), "round-trip");
  for (double a_deg = -20; a_deg <= 100; a_deg += 0.7) {
    const AeroCoefficients x = t.at(a_deg * kDeg), y = back.at(a_deg * kDeg);
    EXPECT_NEAR(x.CL, y.CL, 1e-12);
    EXPECT_NEAR(x.CD, y.CD, 1e-12);
    EXPECT_NEAR(x.CM, y.CM, 1e-12);
  }
}
