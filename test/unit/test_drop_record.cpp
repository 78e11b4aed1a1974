// Drop record reader and writer (format pds-drop-record/1, doc/drop-record.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "pds_common/input_error.hpp"
#include "temp_dir_support.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds::replay {
using pds::test::TempDir;

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- A small valid record; the malformed ones below each break one thing in it. ----

const std::string kGoodYaml = R"(format: pds-drop-record/1
name: tiny
release_time_s: 0.0
vehicle:
  mass_kg: 7000.0
  inertia_kgm2: [9000.0, 60000.0, 62000.0]
  drag_area_m2: 4.0
  confluence_to_cg_m: 3.0
parafoil:
  mass_kg: 300.0
  final_area_m2: 508.0
  span_m: 43.0
  chord_m: 12.0
  line_length_m: 30.0
  rigging_angle_deg: 9.6
  hanging_angle_deg: 5.0
stages:
  - {start_s: 0.0, area_m2: 60.0, inflate_s: 2.0}
  - {start_s: 6.0, area_m2: 140.0, inflate_s: 1.5}
  - {start_s: 12.0, area_m2: 508.0, inflate_s: 3.0}
)";

const std::string kHeader = "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg\n";
const std::string kGoodCsv = "# synthetic test record\n" + kHeader +
                             "0.00,3000.0,10.0,0.0,40.0,0.0,5.0,0.0\n"
                             "0.02,2999.2,10.1,0.0,40.0,0.1,5.1,0.5\n"
                             "0.04,2998.4,10.2,0.1,40.1,0.2,5.2,1.0\n"
                             "0.06,2997.6,10.3,0.1,40.1,0.1,5.1,1.5\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test fixture: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

struct BadCase {
  std::string name;
  bool has_csv;
  std::string csv;
  bool has_yaml;
  std::string yaml;
  std::string bad_file;                // "csv" or "yaml": the file the message must name
  std::vector<std::string> fragments;  // each must appear in the message
  std::string what;                    // one line for the README
};

std::vector<BadCase> badCases() {
  const std::string row3 = "0.00,3000.0,10.0,0.0,40.0,0.0,5.0,0.0\n";
  const std::string row4 = "0.02,2999.2,10.1,0.0,40.0,0.1,5.1,0.5\n";
  const std::string row5 = "0.04,2998.4,10.2,0.1,40.1,0.2,5.2,1.0\n";
  const auto csvCase = [&](std::string name, std::string csv, std::vector<std::string> fragments, std::string what) {
    return BadCase{std::move(name), true,  std::move(csv),       true,
                   kGoodYaml,       "csv", std::move(fragments), std::move(what)};
  };
  const auto yamlCase = [&](std::string name, std::string yaml, std::vector<std::string> fragments, std::string what) {
    return BadCase{std::move(name),      true,           kGoodCsv, true, std::move(yaml), "yaml",
                   std::move(fragments), std::move(what)};
  };
  return {
      csvCase("csv_time_not_increasing",
              kHeader + "12.46,3000,10,0,40,0,5,0\n12.48,3000,10,0,40,0,5,0\n12.5,3000,10,0,40,0,5,0\n"
                        "12.4,3000,10,0,40,0,5,0\n",
              {"line 5", "time_s must strictly increase, got 12.4 after 12.5"}, "time_s goes back from 12.5 to 12.4"),
      csvCase("csv_not_a_number", replaced(kGoodCsv, row4, "0.02,2999.2,fast,0.0,40.0,0.1,5.1,0.5\n"),
              {"line 4", "vel_n_mps", "expected a finite number", "'fast'"}, "text where a number belongs"),
      csvCase("csv_non_finite_number", replaced(kGoodCsv, row5, "0.04,2998.4,10.2,0.1,40.1,0.2,nan,1.0\n"),
              {"line 5", "pitch_deg", "'nan'"}, "'nan' written out (an empty field is the way to say missing)"),
      csvCase("csv_missing_required_column",
              replaced(kGoodCsv, kHeader, "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_rate\n"),
              {"line 2", "missing required column", "yaw_deg"}, "yaw_deg absent from the header"),
      csvCase("csv_wrong_field_count", replaced(kGoodCsv, row4, "0.02,2999.2,10.1,0.0,40.0,0.1,5.1\n"),
              {"line 4", "expected 8", "found 7"}, "a row one field short"),
      csvCase("csv_duplicate_column",
              replaced(kGoodCsv, kHeader, "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,vel_d_mps\n"),
              {"line 2", "duplicate column 'vel_d_mps'"}, "vel_d_mps named twice"),
      csvCase("csv_empty_time", replaced(kGoodCsv, row4, ",2999.2,10.1,0.0,40.0,0.1,5.1,0.5\n"),
              {"line 4", "time_s", "empty field"}, "a row without time_s"),
      csvCase("csv_no_data_rows", "# header only\n" + kHeader, {"no data rows"}, "a header and no samples"),
      csvCase("csv_no_header", "# only a comment\n\n", {"no header line"}, "nothing but comments"),
      csvCase("csv_blank_line_inside", replaced(kGoodCsv, row4, "\n" + row4), {"line 4", "empty line inside the data"},
              "a blank line between samples"),
      BadCase{"csv_missing_partner",
              false,
              "",
              true,
              kGoodYaml,
              "csv",
              {"file not found"},
              "NAME.yaml without its NAME.csv"},
      BadCase{"yaml_missing_partner",
              true,
              kGoodCsv,
              false,
              "",
              "yaml",
              {"file not found"},
              "NAME.csv without its NAME.yaml"},
      yamlCase("yaml_wrong_format", replaced(kGoodYaml, "pds-drop-record/1", "pds-drop-record/2"),
               {"key format", "expected 'pds-drop-record/1'", "'pds-drop-record/2'", "line 1"}, "format version 2"),
      yamlCase("yaml_missing_key", replaced(kGoodYaml, "  mass_kg: 7000.0\n", ""),
               {"key vehicle.mass_kg", "required key is missing"}, "vehicle.mass_kg absent"),
      yamlCase("yaml_negative_area", replaced(kGoodYaml, "area_m2: 140.0", "area_m2: -140.0"),
               {"key stages[1].area_m2", "expected a number > 0", "'-140.0'", "line 19"}, "a negative stage area"),
      yamlCase("yaml_stage_starts_not_increasing", replaced(kGoodYaml, "start_s: 12.0", "start_s: 5.0"),
               {"key stages[2].start_s", "strictly increase", "'5.0'"}, "stage 3 starts before stage 2"),
      yamlCase("yaml_negative_inflate", replaced(kGoodYaml, "inflate_s: 2.0", "inflate_s: -1"),
               {"key stages[0].inflate_s", ">= 0", "'-1'"}, "a negative inflation time"),
      yamlCase("yaml_syntax_error", replaced(kGoodYaml, "  drag_area_m2: 4.0\n", "\tdrag_area_m2: 4.0\n"),
               {"line 7", "not valid YAML"}, "a tab in the indentation (YAML syntax error)"),
      yamlCase("yaml_inertia_not_three", replaced(kGoodYaml, "[9000.0, 60000.0, 62000.0]", "[9000.0, 60000.0]"),
               {"key vehicle.inertia_kgm2", "3 numbers", "a list of 2 item(s)"}, "two inertia components"),
      yamlCase("yaml_empty_stages",
               replaced(replaced(replaced(kGoodYaml, "  - {start_s: 0.0, area_m2: 60.0, inflate_s: 2.0}\n", ""),
                                 "  - {start_s: 6.0, area_m2: 140.0, inflate_s: 1.5}\n", ""),
                        "stages:\n  - {start_s: 12.0, area_m2: 508.0, inflate_s: 3.0}\n", "stages: []\n"),
               {"key stages", "non-empty list"}, "no stage at all"),
      yamlCase("yaml_text_for_number", replaced(kGoodYaml, "span_m: 43.0", "span_m: wide"),
               {"key parafoil.span_m", "expected a finite number", "'wide'"}, "a word where a number belongs"),
      yamlCase("yaml_unknown_atmosphere_model", kGoodYaml + "atmosphere:\n  model: isa\n",
               {"key atmosphere.model", "'us1976' or 'table'", "'isa'"}, "an atmosphere model that does not exist"),
      yamlCase("yaml_table_length_mismatch",
               kGoodYaml + "atmosphere:\n  model: table\n  table: {alt_m: [0, 1000, 2000], rho_kgpm3: [1.2, 1.1]}\n",
               {"key atmosphere.table.rho_kgpm3", "as many densities as altitudes (3)", "found 2"},
               "density table shorter than its altitudes"),
      yamlCase("yaml_duplicate_key", replaced(kGoodYaml, "  chord_m: 12.0\n", "  chord_m: 12.0\n  chord_m: 13.0\n"),
               {"key parafoil.chord_m", "duplicate key"}, "parafoil.chord_m given twice"),
  };
}

void writeCase(const BadCase& c, const fs::path& dir) {
  if (c.has_csv) writeText(dir / (c.name + ".csv"), c.csv);
  if (c.has_yaml) writeText(dir / (c.name + ".yaml"), c.yaml);
}

void expectRefused(const BadCase& c, const fs::path& dir) {
  const fs::path stem = dir / c.name;
  const std::string bad_file = c.name + "." + c.bad_file;
  try {
    readDropRecord(stem);
    ADD_FAILURE() << c.name << ": accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(bad_file), std::string::npos)
        << c.name << ": message does not name " << bad_file << ": " << message;
    EXPECT_NE(e.file().find(bad_file), std::string::npos) << c.name;
    for (const std::string& fragment : c.fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << c.name << ": no '" << fragment << "' in: " << message;
  }
}

TEST(DropRecordErrors, EachMalformedRecordIsRefusedNamingFileAndPlace) {
  TempDir dir;
  const auto cases = badCases();
  ASSERT_GE(cases.size(), 10u);
  for (const BadCase& c : cases) {
    writeCase(c, dir.path());
    expectRefused(c, dir.path());
  }
}

// test/bad_records/ holds the same cases as files (regenerate with PDS_WRITE_BAD_RECORDS=<dir>).
TEST(DropRecordErrors, CommittedBadRecordsMatchAndAreRefused) {
  const fs::path dir = fs::path(PDS_SOURCE_DIR) / "test" / "bad_records";
  if (const char* out = std::getenv("PDS_WRITE_BAD_RECORDS")) {
    fs::create_directories(out);
    std::ostringstream readme;
    readme << "# Malformed drop records\n\n"
              "Each case breaks one rule of `doc/drop-record.md` in an otherwise valid record.\n"
              "`test/unit/test_drop_record.cpp` writes the same files to a temporary directory and\n"
              "checks that `pds::replay::readDropRecord` refuses each with a `pds::InputError` whose\n"
              "message names the file and contains every fragment below; it also checks that the files\n"
              "here still equal its own (regenerate with\n"
              "`PDS_WRITE_BAD_RECORDS=test/bad_records test_drop_record`). Stage indices in keys are\n"
              "0-based (`stages[1]` is the second stage); CSV line numbers count every line from 1.\n\n"
              "| case | what is wrong | refused by | message contains |\n|---|---|---|---|\n";
    for (const BadCase& c : badCases()) {
      writeCase(c, out);
      readme << "| `" << c.name << "` | " << c.what << " | `" << c.name << "." << c.bad_file << "` | ";
      for (std::size_t i = 0; i < c.fragments.size(); ++i) readme << (i ? ", " : "") << "`" << c.fragments[i] << "`";
      readme << " |\n";
    }
    writeText(fs::path(out) / "README.md", readme.str());
  }
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  for (const BadCase& c : badCases()) {
    EXPECT_EQ(fs::exists(dir / (c.name + ".csv")), c.has_csv) << c.name;
    EXPECT_EQ(fs::exists(dir / (c.name + ".yaml")), c.has_yaml) << c.name;
    if (c.has_csv) {
      EXPECT_EQ(readText(dir / (c.name + ".csv")), c.csv) << c.name;
    }
    if (c.has_yaml) {
      EXPECT_EQ(readText(dir / (c.name + ".yaml")), c.yaml) << c.name;
    }
    EXPECT_NE(readText(dir / "README.md").find("`" + c.name + "`"), std::string::npos) << c.name;
    expectRefused(c, dir);
  }
}

// ---- Shared sample records ----

void expectSharedRecord(const std::string& stem, const std::string& name) {
  const fs::path base = fs::path(PDS_SHARED_RECORDS_DIR);
  const DropRecord r = readDropRecord(base / stem);
  EXPECT_EQ(r.meta.name, name);
  EXPECT_EQ(r.size(), 6001u);
  EXPECT_DOUBLE_EQ(r.time_s.front(), 104.0);
  EXPECT_DOUBLE_EQ(r.time_s.back(), 224.0);
  EXPECT_TRUE(r.missingOptionalColumns().empty());
  for (const Column* c :
       {&r.alt_m, &r.vel_n_mps, &r.vel_e_mps, &r.vel_d_mps, &r.roll_deg, &r.pitch_deg, &r.yaw_deg, &r.wind_n_mps,
        &r.wind_e_mps, &r.ax_mps2, &r.ay_mps2, &r.az_mps2, &r.p_dps, &r.q_dps, &r.r_dps, &r.rho_kgpm3})
    EXPECT_EQ(c->size(), r.size());
  EXPECT_DOUBLE_EQ(r.meta.release_time_s, 104.0);
  EXPECT_DOUBLE_EQ(r.meta.gravity_mps2, 9.80665);
  EXPECT_DOUBLE_EQ(r.meta.vehicle_mass_kg, 7250.0);
  EXPECT_DOUBLE_EQ(r.meta.vehicle_inertia_kgm2[1], 42000.0);
  EXPECT_DOUBLE_EQ(r.meta.vehicle_drag_area_m2, 14.0);
  EXPECT_DOUBLE_EQ(r.meta.final_area_m2, 508.0);
  EXPECT_DOUBLE_EQ(r.meta.rigging_angle_deg, 9.6);
  EXPECT_DOUBLE_EQ(r.meta.hanging_angle_deg, 5.0);
  ASSERT_EQ(r.meta.stages.size(), 5u);
  EXPECT_DOUBLE_EQ(r.meta.stages.front().start_s, 104.0);
  EXPECT_DOUBLE_EQ(r.meta.stages.back().area_m2, 508.0);
  EXPECT_EQ(r.meta.atmosphere_model, "us1976");
}

TEST(DropRecordShared, P3d5LikeLoads) {
  expectSharedRecord("p3d5_like", "p3d5_like");
  if (HasFatalFailure() || IsSkipped()) return;
  const DropRecord r = readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like.csv");
  EXPECT_DOUBLE_EQ(r.vel_d_mps[0], 46.386);
  EXPECT_DOUBLE_EQ(r.rho_kgpm3[0], 0.692522);
}

TEST(DropRecordShared, P3d3LikeLoads) { expectSharedRecord("p3d3_like", "p3d3_like"); }

TEST(DropRecordShared, SharedRecordRoundTripsThroughTheWriter) {
  const fs::path base = fs::path(PDS_SHARED_RECORDS_DIR);
  const DropRecord original = readDropRecord(base / "p3d3_like.yaml");
  TempDir dir;
  writeDropRecord(original, dir.path(), "copy");
  const DropRecord copy = readDropRecord(dir.path() / "copy");
  ASSERT_EQ(copy.size(), original.size());
  EXPECT_EQ(copy.time_s, original.time_s);
  EXPECT_EQ(copy.r_dps, original.r_dps);
  EXPECT_EQ(copy.rho_kgpm3, original.rho_kgpm3);
}

// ---- Reading rules ----

TEST(DropRecordReader, AcceptsStemCsvOrYamlPath) {
  TempDir dir;
  writeText(dir.path() / "tiny.csv", kGoodCsv);
  writeText(dir.path() / "tiny.yaml", kGoodYaml);
  for (const fs::path& p : {dir.path() / "tiny", dir.path() / "tiny.csv", dir.path() / "tiny.yaml"}) {
    const DropRecord r = readDropRecord(p);
    EXPECT_EQ(r.csv_path, dir.path() / "tiny.csv");
    EXPECT_EQ(r.yaml_path, dir.path() / "tiny.yaml");
    EXPECT_EQ(r.size(), 4u);
  }
  const DropRecordMeta meta = readDropRecordMeta(dir.path() / "tiny.yaml");
  EXPECT_EQ(meta.name, "tiny");
  EXPECT_TRUE(meta.description.empty());
  EXPECT_DOUBLE_EQ(meta.gravity_mps2, 9.80665);  // default when absent
  EXPECT_TRUE(meta.atmosphere_model.empty());
  ASSERT_EQ(meta.stages.size(), 3u);
  EXPECT_DOUBLE_EQ(meta.stages[1].inflate_s, 1.5);
}

TEST(DropRecordReader, ColumnsByNameUnknownIgnoredEmptyIsNaN) {
  TempDir dir;
  writeText(dir.path() / "r.yaml", kGoodYaml);
  writeText(dir.path() / "r.csv",
            "yaw_deg,notes,time_s,pitch_deg,roll_deg,vel_d_mps,vel_e_mps,vel_n_mps,alt_m,rho_kgpm3\n"
            "1.5,first,0.0,5.0,0.25,40.0,0.5,10.0,3000.0,0.9\n"
            "# a comment between samples\n"
            "1.6, n/a ,0.02,,0.26,40.1,0.5,+10.1,2999.2,\n");
  const DropRecord r = readDropRecord(dir.path() / "r");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.yaw_deg[1], 1.6);
  EXPECT_DOUBLE_EQ(r.vel_n_mps[1], 10.1);
  EXPECT_DOUBLE_EQ(r.roll_deg[0], 0.25);
  EXPECT_TRUE(std::isnan(r.pitch_deg[1]));
  EXPECT_DOUBLE_EQ(r.rho_kgpm3[0], 0.9);
  EXPECT_TRUE(std::isnan(r.rho_kgpm3[1]));
  EXPECT_TRUE(r.has(r.rho_kgpm3));
}

TEST(DropRecordReader, MissingOptionalColumnsAreListedInSpecOrder) {
  TempDir dir;
  writeText(dir.path() / "r.yaml", kGoodYaml);
  writeText(dir.path() / "r.csv",
            "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,wind_n_mps,rho_kgpm3,q_dps\n"
            "0.0,3000,10,0,40,0,5,0,1.0,0.9,0.1\n0.02,3000,10,0,40,0,5,0,,0.9,0.2\n");
  const DropRecord r = readDropRecord(dir.path() / "r");
  EXPECT_EQ(r.missingOptionalColumns(),
            (std::vector<std::string>{"wind_e_mps", "ax_mps2", "ay_mps2", "az_mps2", "p_dps", "r_dps"}));
  EXPECT_TRUE(r.wind_e_mps.empty());
  EXPECT_TRUE(std::isnan(r.wind_n_mps[1]));

  writeText(dir.path() / "bare.yaml", kGoodYaml);
  writeText(dir.path() / "bare.csv", kGoodCsv);
  EXPECT_EQ(readDropRecord(dir.path() / "bare").missingOptionalColumns().size(), 9u);
}

TEST(DropRecordReader, CrlfLineEndingsCommentsFirstAndTrailingBlankLine) {
  TempDir dir;
  std::string crlf;
  for (const char ch : "# exported on Windows\n#\n" + kGoodCsv + "\n") {
    if (ch == '\n') crlf += '\r';
    if (ch != '\0') crlf += ch;
  }
  std::string yaml_crlf;
  for (const char ch : kGoodYaml) {
    if (ch == '\n') yaml_crlf += '\r';
    yaml_crlf += ch;
  }
  writeText(dir.path() / "win.csv", "\xEF\xBB\xBF" + crlf);
  writeText(dir.path() / "win.yaml", yaml_crlf);
  const DropRecord r = readDropRecord(dir.path() / "win.csv");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r.yaw_deg[3], 1.5);
  EXPECT_DOUBLE_EQ(r.time_s[3], 0.06);
  EXPECT_EQ(r.meta.name, "tiny");
}

TEST(DropRecordReader, AtmosphereTableAndOptionalKeys) {
  TempDir dir;
  writeText(dir.path() / "t.csv", kGoodCsv);
  writeText(dir.path() / "t.yaml", kGoodYaml +
                                       "gravity_mps2: 9.81\ndescription: a \"quoted\" word\n"
                                       "atmosphere:\n  model: table\n"
                                       "  table: {alt_m: [0, 1000, 4000], rho_kgpm3: [1.225, 1.112, 0.819]}\n");
  const DropRecordMeta m = readDropRecordMeta(dir.path() / "t.yaml");
  EXPECT_DOUBLE_EQ(m.gravity_mps2, 9.81);
  EXPECT_EQ(m.description, "a \"quoted\" word");
  EXPECT_EQ(m.atmosphere_model, "table");
  EXPECT_EQ(m.atmosphere_table.alt_m, (std::vector<double>{0, 1000, 4000}));
  EXPECT_EQ(m.atmosphere_table.rho_kgpm3, (std::vector<double>{1.225, 1.112, 0.819}));
}

// ---- Writer ----

DropRecord syntheticRecord() {
  DropRecord r;
  r.meta.name = "round: trip # \"quoted\"";
  r.meta.description = "two\nlines, and 'quotes'";
  r.meta.release_time_s = 1.0 / 3.0;
  r.meta.gravity_mps2 = 9.7803253359;
  r.meta.vehicle_mass_kg = 7250.123456789012;
  r.meta.vehicle_inertia_kgm2 = {9500.5, 42000.25, 45000.125};
  r.meta.vehicle_drag_area_m2 = 14.0;
  r.meta.confluence_to_cg_m = 3.2;
  r.meta.parafoil_mass_kg = 300.0;
  r.meta.final_area_m2 = 508.0;
  r.meta.span_m = 43.05;
  r.meta.chord_m = 11.8;
  r.meta.line_length_m = 28.0;
  r.meta.rigging_angle_deg = 9.6;
  r.meta.hanging_angle_deg = -5.0;
  r.meta.stages = {{0.1, 91.4, 3.09}, {4.11, 177.8, 0.0}, {1e3, 508.0, 3.12}};
  r.meta.atmosphere_model = "table";
  r.meta.atmosphere_table = {{-100.0, 0.0, 1e4}, {1.237, 1.225, 0.41351}};
  constexpr std::size_t kSamples = 50;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double x = static_cast<double>(i);
    r.time_s.push_back(1e-7 + x / 49.999);
    for (Column* c : {&r.alt_m, &r.vel_n_mps, &r.vel_e_mps, &r.vel_d_mps, &r.roll_deg, &r.pitch_deg, &r.yaw_deg,
                      &r.wind_n_mps, &r.ax_mps2, &r.p_dps})
      c->push_back(std::sin(x * 1.234567 + static_cast<double>(c - &r.alt_m)) * 1e3 / (x + 1.0) + 1e-12 * x);
    r.rho_kgpm3.push_back(1.0 + 0.5 * std::sin(x * 1.234567) / (x + 1.0) + 1e-12 * x);  // a density within its range
  }
  r.vel_e_mps[3] = kNaN;
  r.wind_n_mps[0] = kNaN;
  r.rho_kgpm3[kSamples - 1] = kNaN;
  r.alt_m[7] = 1e-300;
  r.alt_m[8] = -0.0;
  return r;
}

void expectColumnsEqual(const Column& a, const Column& b, const char* name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i])) {
      EXPECT_TRUE(std::isnan(b[i])) << name << "[" << i << "]";
    } else {
      EXPECT_NEAR(b[i], a[i], 1e-9 * std::abs(a[i])) << name << "[" << i << "]";
    }
  }
}

TEST(DropRecordWriter, RoundTripReproducesTheRecord) {
  const DropRecord r = syntheticRecord();
  TempDir dir;
  writeDropRecord(r, dir.path() / "out", "rt", {"written by test_drop_record", "# already a comment\nsecond line"});
  const std::string csv = readText(dir.path() / "out" / "rt.csv");
  // Comments first, then only the non-empty optional columns, in spec order.
  EXPECT_EQ(csv.rfind("# written by test_drop_record\n# already a comment\n# second line\n"
                      "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,wind_n_mps,ax_mps2,"
                      "p_dps,rho_kgpm3\n",
                      0),
            0u)
      << csv.substr(0, 300);
  const DropRecord back = readDropRecord(dir.path() / "out" / "rt.csv");

  const DropRecordMeta& a = r.meta;
  const DropRecordMeta& b = back.meta;
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.description, a.description);
  EXPECT_EQ(b.release_time_s, a.release_time_s);
  EXPECT_EQ(b.gravity_mps2, a.gravity_mps2);
  EXPECT_EQ(b.vehicle_mass_kg, a.vehicle_mass_kg);
  EXPECT_EQ(b.vehicle_inertia_kgm2, a.vehicle_inertia_kgm2);
  EXPECT_EQ(b.vehicle_drag_area_m2, a.vehicle_drag_area_m2);
  EXPECT_EQ(b.confluence_to_cg_m, a.confluence_to_cg_m);
  EXPECT_EQ(b.parafoil_mass_kg, a.parafoil_mass_kg);
  EXPECT_EQ(b.final_area_m2, a.final_area_m2);
  EXPECT_EQ(b.span_m, a.span_m);
  EXPECT_EQ(b.chord_m, a.chord_m);
  EXPECT_EQ(b.line_length_m, a.line_length_m);
  EXPECT_EQ(b.rigging_angle_deg, a.rigging_angle_deg);
  EXPECT_EQ(b.hanging_angle_deg, a.hanging_angle_deg);
  ASSERT_EQ(b.stages.size(), a.stages.size());
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    EXPECT_EQ(b.stages[i].start_s, a.stages[i].start_s);
    EXPECT_EQ(b.stages[i].area_m2, a.stages[i].area_m2);
    EXPECT_EQ(b.stages[i].inflate_s, a.stages[i].inflate_s);
  }
  EXPECT_EQ(b.atmosphere_model, a.atmosphere_model);
  EXPECT_EQ(b.atmosphere_table.alt_m, a.atmosphere_table.alt_m);
  EXPECT_EQ(b.atmosphere_table.rho_kgpm3, a.atmosphere_table.rho_kgpm3);

  EXPECT_EQ(back.missingOptionalColumns(), r.missingOptionalColumns());
  expectColumnsEqual(r.time_s, back.time_s, "time_s");
  expectColumnsEqual(r.alt_m, back.alt_m, "alt_m");
  expectColumnsEqual(r.vel_n_mps, back.vel_n_mps, "vel_n_mps");
  expectColumnsEqual(r.vel_e_mps, back.vel_e_mps, "vel_e_mps");
  expectColumnsEqual(r.vel_d_mps, back.vel_d_mps, "vel_d_mps");
  expectColumnsEqual(r.roll_deg, back.roll_deg, "roll_deg");
  expectColumnsEqual(r.pitch_deg, back.pitch_deg, "pitch_deg");
  expectColumnsEqual(r.yaw_deg, back.yaw_deg, "yaw_deg");
  expectColumnsEqual(r.wind_n_mps, back.wind_n_mps, "wind_n_mps");
  expectColumnsEqual(r.ax_mps2, back.ax_mps2, "ax_mps2");
  expectColumnsEqual(r.p_dps, back.p_dps, "p_dps");
  expectColumnsEqual(r.rho_kgpm3, back.rho_kgpm3, "rho_kgpm3");
  EXPECT_EQ(back.alt_m[7], 1e-300);
  EXPECT_TRUE(std::signbit(back.alt_m[8]));
}

TEST(DropRecordWriter, MetadataWithoutAtmosphereRoundTripsAsAbsent) {
  DropRecord r = syntheticRecord();
  r.meta.atmosphere_model.clear();
  r.meta.atmosphere_table = {};
  TempDir dir;
  writeDropRecord(r, dir.path(), "plain");
  const DropRecordMeta m = readDropRecordMeta(dir.path() / "plain.yaml");
  EXPECT_TRUE(m.atmosphere_model.empty());
  EXPECT_TRUE(m.atmosphere_table.alt_m.empty());
}

TEST(DropRecordWriter, RefusesWhatTheReaderWouldRefuse) {
  TempDir dir;
  DropRecord short_column = syntheticRecord();
  short_column.ax_mps2.pop_back();
  EXPECT_THROW(writeDropRecord(short_column, dir.path(), "x"), std::invalid_argument);
  DropRecord backwards = syntheticRecord();
  backwards.time_s[5] = backwards.time_s[4];
  EXPECT_THROW(writeDropRecord(backwards, dir.path(), "x"), std::invalid_argument);
  DropRecord infinite = syntheticRecord();
  infinite.q_dps.assign(infinite.size(), 0.0);
  infinite.q_dps[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(writeDropRecord(infinite, dir.path(), "x"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.path() / "x.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "x.yaml"));
}

}  // namespace
}  // namespace pds::replay

// catkin_add_gtest links GTest::gtest without gtest_main, so the test provides main itself.
