#include "fuzz/fuzz_inputs.hpp"

#include <cstdlib>
#include <fstream>
#include <system_error>
#include <vector>

#include "pds_common/input_error.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds::fuzz {
namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> splitParts(std::string_view text, std::size_t max_parts) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = text.find(kPartSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(text.substr(0, at));
    text.remove_prefix(at + kPartSeparator.size());
  }
  parts.push_back(text);
  return parts;
}

void removeScratch() {
  std::error_code ec;
  fs::remove_all(scratchDirectory(), ec);
}

template <typename Body>
Result refusedOrAccepted(Body&& body) {
  Result r;
  try {
    body();
  } catch (const InputError& e) {
    r.outcome = Outcome::kRefused;
    r.message = e.what();
    r.file = e.file();
  }
  return r;
}

}  // namespace

const fs::path& scratchDirectory() {
  static const fs::path dir = [] {
    std::string pattern = (fs::temp_directory_path() / "pds_fuzz_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch directory in " + pattern);
    std::atexit(removeScratch);
    return fs::path(pattern);
  }();
  return dir;
}

void writeBytes(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

const std::string& validDropRecordYaml() {
  static const std::string text =
      "format: pds-drop-record/1\n"
      "name: tiny\n"
      "release_time_s: 0.0\n"
      "vehicle:\n"
      "  mass_kg: 7000.0\n"
      "  inertia_kgm2: [9000.0, 60000.0, 62000.0]\n"
      "  drag_area_m2: 4.0\n"
      "  confluence_to_cg_m: 3.0\n"
      "parafoil:\n"
      "  mass_kg: 300.0\n"
      "  final_area_m2: 508.0\n"
      "  span_m: 43.0\n"
      "  chord_m: 12.0\n"
      "  line_length_m: 30.0\n"
      "  rigging_angle_deg: 9.6\n"
      "  hanging_angle_deg: 5.0\n"
      "stages:\n"
      "  - {start_s: 0.0, area_m2: 60.0, inflate_s: 2.0}\n"
      "  - {start_s: 6.0, area_m2: 140.0, inflate_s: 1.5}\n"
      "  - {start_s: 12.0, area_m2: 508.0, inflate_s: 3.0}\n";
  return text;
}

const std::string& validDropRecordCsv() {
  static const std::string text =
      "# synthetic test record\n"
      "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,wind_n_mps,q_dps\n"
      "0.00,3000.0,10.0,0.0,40.0,0.0,5.0,0.0,1.0,\n"
      "0.02,2999.2,10.1,0.0,40.0,0.1,5.1,0.5,,0.2\n"
      "0.04,2998.4,10.2,0.1,40.1,0.2,5.2,1.0,1.1,0.3\n";
  return text;
}

Result runDropRecord(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string_view> parts = splitParts(input, 2);
  const fs::path stem = scratchDirectory() / "record";
  if (parts.size() == 1) {
    writeBytes(stem.string() + ".yaml", validDropRecordYaml());
    writeBytes(stem.string() + ".csv", parts[0]);
  } else {
    writeBytes(stem.string() + ".yaml", parts[0]);
    writeBytes(stem.string() + ".csv", parts[1]);
  }
  return refusedOrAccepted([&] { replay::readDropRecord(stem); });
}

Result runScenario(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string_view> parts = splitParts(input, 3);
  const fs::path dir = scratchDirectory();
  const char* names[] = {"scenario.yaml", "aero.yaml", "base.yaml"};
  for (std::size_t i = 0; i < 3; ++i) {
    std::error_code ec;
    if (i < parts.size())
      writeBytes(dir / names[i], parts[i]);
    else
      fs::remove(dir / names[i], ec);  // a file of an earlier input must not leak into this one
  }
  return refusedOrAccepted([&] { dynamics::loadScenario(dir / "scenario.yaml"); });
}

}  // namespace pds::fuzz
