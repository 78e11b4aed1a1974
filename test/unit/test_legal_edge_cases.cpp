// Records that look odd but are legal (doc/drop-record.md): missing optional columns,
// uneven sampling, a gap, samples before release, a single-stage schedule, Windows line endings.
// Each is made as files from a simulated flight (the default model plus the bundled flights'
// hidden inflation lag, so that the plain model has something to miss), read by the reader and
// compared with the plain model; the comparison must agree with that of the plain record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "compare_test_support.hpp"
#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/report/comparison_report.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/report/run_summary.hpp"

namespace pds::analysis {
namespace {

namespace fs = std::filesystem;
constexpr double kDuration_s = 50.0;
constexpr double kPreRelease_s = 3.0;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << p;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string joined(const std::vector<std::string>& v, char sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, sep) : "") + v[i];
  return s;
}

// A record's CSV as comment lines, a header and rows of fields, edited as text.
struct CsvText {
  std::vector<std::string> comments, header;
  std::vector<std::vector<std::string>> rows;

  explicit CsvText(const std::string& text) {
    for (const std::string& l : lines(text)) {
      if (l.empty()) continue;
      if (l[0] == '#') comments.push_back(l);
      else if (header.empty()) header = fields(l);
      else rows.push_back(fields(l));
    }
  }
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::logic_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
  double time(std::size_t row) const { return std::stod(rows[row][column("time_s")]); }
  void dropColumn(const std::string& name) {
    const std::size_t c = column(name);
    header.erase(header.begin() + static_cast<std::ptrdiff_t>(c));
    for (auto& r : rows) r.erase(r.begin() + static_cast<std::ptrdiff_t>(c));
  }
  template <class Keep>
  void keepRows(Keep keep) {
    std::vector<std::vector<std::string>> kept;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (keep(i, time(i))) kept.push_back(rows[i]);
    rows = std::move(kept);
  }
  std::string text() const {
    std::string s;
    for (const auto& c : comments) s += c + "\n";
    s += joined(header, ',') + "\n";
    for (const auto& r : rows) s += joined(r, ',') + "\n";
    return s;
  }
};

std::string replacedAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

struct Compared {
  FlightTarget target;
  WeightedResiduals residuals;
  ComparisonReport report;
};

class LegalEdgeCases : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("legal_edge_cases");
    base_ = new dynamics::Scenario(dynamics::loadScenario(test::configPath("v132.yaml")));
    dynamics::Scenario truth = *base_;
    dynamics::applyScenarioOverlay(truth, fs::path(PDS_SOURCE_DIR) / "data" / "synthetic" / "truth_overlay.yaml");
    truth.duration_s = kDuration_s;
    truth.name = "even";
    test::simulatedRecord(truth, dir_->path(), "even");
    // The same drop with deployment 3 s after the record's time zero, and a single-stage drop.
    dynamics::Scenario later = truth;
    later.release_time_s += kPreRelease_s;
    for (auto& s : later.schedule.stages) s.start_s += kPreRelease_s;
    later.name = "later";
    test::simulatedRecord(later, dir_->path(), "later");
    dynamics::Scenario single = truth;
    single.schedule.stages = {{0.0, 508.0, 8.0}};
    single.schedule.triggers.clear();
    single.name = "single";
    test::simulatedRecord(single, dir_->path(), "single");
    even_ = new Compared(compare(dir_->path() / "even"));
  }
  static void TearDownTestSuite() {
    delete even_;
    delete base_;
    delete dir_;
  }

  static Compared compare(const fs::path& record, const dynamics::Scenario* model_base = nullptr) {
    const CompareOptions o;
    Compared c{prepareFlight(replay::readDropRecord(record), o), {}, {}};
    const dynamics::Scenario sc = scenarioForRecord(model_base ? *model_base : *base_, c.target.record, c.target.reduction);
    const ModelTrack model = simulateTrack(sc, {}, c.target, o);
    c.residuals = weightedResiduals(c.target, model, o);
    c.report = compareInDetail(c.target, model, &sc.aero, canopyGeometry(sc), o);
    return c;
  }
  // A variant of the even record: its YAML as is, its CSV edited.
  static fs::path variant(const std::string& name, const CsvText& csv, const std::string& from = "even") {
    const fs::path stem = dir_->path() / name;
    spit(stem.string() + ".csv", csv.text());
    spit(stem.string() + ".yaml", slurp(dir_->path() / (from + ".yaml")));
    return stem;
  }
  static CsvText evenCsv() { return CsvText(slurp(dir_->path() / "even.csv")); }

  static void expectCloseToEven(const Compared& c, double relative) {
    const double even = even_->residuals.cost;
    std::cout << "cost " << c.residuals.cost << " (even record " << even << ")\n";
    ASSERT_GT(even, 0.0);  // the plain model misses the inflation lag: there is an error to measure
    EXPECT_NEAR(c.residuals.cost, even, relative * even);
    for (Channel ch : {Channel::kTrueParafoilPitch, Channel::kVz, Channel::kVh, Channel::kAlphaParafoil}) {
      const double e = even_->report.channels[index(ch)].all.rmse, v = c.report.channels[index(ch)].all.rmse;
      EXPECT_NEAR(v, e, relative * e) << channelInfo(ch).name;
    }
  }

  static test::TempDir* dir_;
  static dynamics::Scenario* base_;
  static Compared* even_;
};
test::TempDir* LegalEdgeCases::dir_ = nullptr;
dynamics::Scenario* LegalEdgeCases::base_ = nullptr;
Compared* LegalEdgeCases::even_ = nullptr;

TEST_F(LegalEdgeCases, TheEvenRecordIsComplete) {
  const replay::DropRecord& r = even_->target.record;
  EXPECT_TRUE(r.missingOptionalColumns().empty());
  EXPECT_GT(r.size(), 2000u);
  EXPECT_GT(even_->residuals.cost, 0.0);
}

TEST_F(LegalEdgeCases, WindowsLineEndingsReadBitIdentical) {
  const fs::path crlf = dir_->path() / "crlf";
  const std::string csv = slurp(dir_->path() / "even.csv"), yaml = slurp(dir_->path() / "even.yaml");
  ASSERT_EQ(csv.find('\r'), std::string::npos);
  spit(crlf.string() + ".csv", replacedAll(csv, "\n", "\r\n"));
  spit(crlf.string() + ".yaml", replacedAll(yaml, "\n", "\r\n"));
  const replay::DropRecord a = replay::readDropRecord(dir_->path() / "even"), b = replay::readDropRecord(crlf);
  ASSERT_EQ(a.size(), b.size());
  for (auto column : {&replay::DropRecord::time_s, &replay::DropRecord::alt_m, &replay::DropRecord::vel_n_mps,
                      &replay::DropRecord::vel_e_mps, &replay::DropRecord::vel_d_mps, &replay::DropRecord::roll_deg,
                      &replay::DropRecord::pitch_deg, &replay::DropRecord::yaw_deg, &replay::DropRecord::wind_n_mps,
                      &replay::DropRecord::wind_e_mps, &replay::DropRecord::ax_mps2, &replay::DropRecord::q_dps,
                      &replay::DropRecord::rho_kgpm3}) {
    ASSERT_EQ((a.*column).size(), (b.*column).size());
    EXPECT_EQ(std::memcmp((a.*column).data(), (b.*column).data(), (a.*column).size() * sizeof(double)), 0);
  }
  EXPECT_EQ(a.meta.name, b.meta.name);
  EXPECT_EQ(a.meta.description, b.meta.description);
  EXPECT_EQ(a.meta.atmosphere_model, b.meta.atmosphere_model);
  EXPECT_EQ(a.meta.vehicle_mass_kg, b.meta.vehicle_mass_kg);
  ASSERT_EQ(a.meta.stages.size(), b.meta.stages.size());
  for (std::size_t i = 0; i < a.meta.stages.size(); ++i) {
    EXPECT_EQ(a.meta.stages[i].start_s, b.meta.stages[i].start_s);
    EXPECT_EQ(a.meta.stages[i].area_m2, b.meta.stages[i].area_m2);
    EXPECT_EQ(a.meta.stages[i].inflate_s, b.meta.stages[i].inflate_s);
  }
  EXPECT_EQ(compare(crlf).residuals.cost, even_->residuals.cost);
}

TEST_F(LegalEdgeCases, MissingOptionalColumnsAreAbsentChannelsNotZeros) {
  CsvText csv = evenCsv();
  const std::vector<std::string> optional{"wind_n_mps", "wind_e_mps", "ax_mps2", "ay_mps2", "az_mps2",
                                          "p_dps",      "q_dps",      "r_dps",   "rho_kgpm3"};
  for (const auto& c : optional) csv.dropColumn(c);
  const Compared c = compare(variant("required_only", csv));
  EXPECT_EQ(c.target.record.missingOptionalColumns(), optional);
  EXPECT_TRUE(c.target.record.wind_n_mps.empty());
  EXPECT_TRUE(c.target.record.q_dps.empty());
  const auto& missing = c.target.reduction.missing_columns;
  EXPECT_NE(std::find(missing.begin(), missing.end(), "wind_n_mps"), missing.end());
  // Vh (wind corrected) needs the wind: absent, every sample excluded as missing, none compared.
  const std::size_t vh = index(Channel::kVh);
  EXPECT_EQ(c.target.excluded[vh].flight_missing, c.target.record.size());
  EXPECT_EQ(c.residuals.n_used[vh], 0u);
  EXPECT_TRUE(std::none_of(c.target.values[vh].begin(), c.target.values[vh].end(), [](double v) { return std::isfinite(v); }));
  // The channels that need only the required columns compare as before (the simulated wind is
  // calm, so the ground velocity is the air velocity).
  for (Channel ch : {Channel::kTrueParafoilPitch, Channel::kVz, Channel::kVhNowind}) {
    const double e = even_->report.channels[index(ch)].all.rmse, v = c.report.channels[index(ch)].all.rmse;
    EXPECT_GT(c.residuals.n_used[index(ch)], 2000u) << channelInfo(ch).name;
    EXPECT_NEAR(v, e, 0.05 * e) << channelInfo(ch).name;
  }
}

TEST_F(LegalEdgeCases, UnevenSamplingComparesLikeEvenSampling) {
  CsvText csv = evenCsv();
  const std::size_t before = csv.rows.size();
  // Keeps 7 rows in 12 in an irregular pattern: steps of 20, 40 and 60 ms.
  csv.keepRows([](std::size_t i, double) {
    const std::size_t k = i % 12;
    return k == 0 || k == 1 || k == 2 || k == 5 || k == 7 || k == 8 || k == 11;
  });
  const Compared c = compare(variant("uneven", csv));
  EXPECT_LT(c.target.record.size(), before * 2 / 3);
  std::vector<double> dt;
  for (std::size_t i = 1; i < c.target.record.size(); ++i) dt.push_back(c.target.record.time_s[i] - c.target.record.time_s[i - 1]);
  EXPECT_GT(*std::max_element(dt.begin(), dt.end()), 2.5 * *std::min_element(dt.begin(), dt.end()));
  expectCloseToEven(c, 0.05);
}

TEST_F(LegalEdgeCases, AGapInTheDataComparesLikeTheWholeRecord) {
  CsvText csv = evenCsv();
  csv.keepRows([](std::size_t, double t) { return t < 35.0 || t >= 40.0; });
  const Compared c = compare(variant("gap", csv));
  const auto& t = c.target.record.time_s;
  double widest_s = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) widest_s = std::max(widest_s, t[i] - t[i - 1]);
  EXPECT_GT(widest_s, 5.0 - 1e-9);
  for (Channel ch : {Channel::kTrueParafoilPitch, Channel::kVz, Channel::kVh, Channel::kAlphaParafoil}) {
    const auto& v = c.target.values[index(ch)];
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) << channelInfo(ch).name;
  }
  // The gap lies in the last stage (from 20.77 s), after the parafoil has settled, where model and
  // flight agree: the stages before it score as in the whole record, and the cost, a mean over
  // samples, only loses the gap's samples from its denominator.
  ASSERT_EQ(c.report.bucket_cost.size(), even_->report.bucket_cost.size());
  for (std::size_t b = 0; b + 1 < c.report.bucket_cost.size(); ++b)
    EXPECT_NEAR(c.report.bucket_cost[b], even_->report.bucket_cost[b], 0.01 * even_->report.bucket_cost[b]) << b;
  const std::size_t pitch = index(Channel::kTrueParafoilPitch);
  std::cout << "cost " << c.residuals.cost << " over " << c.residuals.n_used[pitch] << " samples (even record "
            << even_->residuals.cost << " over " << even_->residuals.n_used[pitch] << ")\n";
  EXPECT_EQ(c.residuals.n_used[pitch] + 250, even_->residuals.n_used[pitch]);
  EXPECT_NEAR(c.residuals.cost * static_cast<double>(c.residuals.n_used[pitch]),
              even_->residuals.cost * static_cast<double>(even_->residuals.n_used[pitch]),
              0.02 * even_->residuals.cost * static_cast<double>(even_->residuals.n_used[pitch]));
}

TEST_F(LegalEdgeCases, SamplesBeforeReleaseAreKeptButNotCompared) {
  // The drop of "later" with 3 s of free fall before deployment: constant velocity and attitude,
  // optional fields empty ("not measured").
  CsvText csv(slurp(dir_->path() / "later.csv"));
  ASSERT_NEAR(csv.time(0), kPreRelease_s, 1e-9);
  const std::vector<std::string> first = csv.rows.front();
  std::vector<std::vector<std::string>> before;
  for (int k = 0; k < 150; ++k) {
    const double t = 0.02 * k;
    std::vector<std::string> row(csv.header.size());
    for (const char* name : {"vel_n_mps", "vel_e_mps", "vel_d_mps", "roll_deg", "pitch_deg", "yaw_deg"})
      row[csv.column(name)] = first[csv.column(name)];
    row[csv.column("time_s")] = number(t);
    row[csv.column("alt_m")] =
        number(std::stod(first[csv.column("alt_m")]) + std::stod(first[csv.column("vel_d_mps")]) * (kPreRelease_s - t));
    before.push_back(row);
  }
  const fs::path plain = variant("later_plain", csv, "later");
  csv.rows.insert(csv.rows.begin(), before.begin(), before.end());
  const fs::path early = variant("starts_before_release", csv, "later");
  const Compared c = compare(early), p = compare(plain);
  ASSERT_EQ(c.target.record.size(), p.target.record.size() + before.size());
  EXPECT_DOUBLE_EQ(c.target.record.meta.release_time_s, kPreRelease_s);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_LT(c.target.t_rel_s[i], 0.0);
    EXPECT_EQ(c.target.stage[i], -1);
  }
  EXPECT_TRUE(std::isnan(c.target.record.wind_n_mps.front()));
  std::cout << "cost " << c.residuals.cost << " with the samples before release, " << p.residuals.cost << " without, "
            << even_->residuals.cost << " deploying at 0 s\n";
  EXPECT_NEAR(c.residuals.cost, p.residuals.cost, 0.02 * p.residuals.cost);
  // And deploying 3 s later on the record's clock is the same drop as the even one.
  EXPECT_NEAR(p.residuals.cost, even_->residuals.cost, 0.02 * even_->residuals.cost);
}

TEST_F(LegalEdgeCases, ASingleStageScheduleSimulatesAndCompares) {
  const Compared c = compare(dir_->path() / "single");
  ASSERT_EQ(c.target.record.meta.stages.size(), 1u);
  EXPECT_EQ(c.target.stage_count, 1u);
  EXPECT_EQ(c.report.coefficients.size(), 1u);
  EXPECT_TRUE(std::isfinite(c.residuals.cost));
  EXPECT_GT(c.residuals.cost, 0.0);
  EXPECT_GT(c.residuals.n_used[index(Channel::kTrueParafoilPitch)], 2000u);
  // The plain model misses the inflation lag on the one long inflation; with the lag it matches.
  dynamics::Scenario lagged = *base_;
  dynamics::applyScenarioOverlay(lagged, fs::path(PDS_SOURCE_DIR) / "data" / "synthetic" / "truth_overlay.yaml");
  const Compared with_lag = compare(dir_->path() / "single", &lagged);
  std::cout << "single stage: cost " << c.residuals.cost << " without the lag, " << with_lag.residuals.cost
            << " with it\n";
  EXPECT_LT(with_lag.residuals.cost, 0.01 * c.residuals.cost);
}

}  // namespace
}  // namespace pds::analysis
