// Replays the kept cases of one fuzz target (test/fuzz_regressions/<target>/): each file's name
// says what the reader must do with it, `accepted_*` (reads it) or `refused_*` (a clean
// pds::InputError naming one of the files the entry wrote). Any other exception fails the test.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz/fuzz_inputs.hpp"

namespace pds::fuzz {

inline std::vector<std::filesystem::path> regressionCases(const std::string& target) {
  const std::filesystem::path dir = std::filesystem::path(PDS_SOURCE_DIR) / "test/fuzz_regressions" / target;
  std::vector<std::filesystem::path> cases;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file()) cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// How many kept cases the entry read and refused, as their names said it must.
struct ReplayTally {
  std::size_t accepted = 0, refused = 0;
};

template <typename Entry>
ReplayTally replayRegressionCases(const std::string& target, Entry entry, std::size_t min_cases) {
  ReplayTally tally;
  const auto cases = regressionCases(target);
  EXPECT_GE(cases.size(), min_cases) << "test/fuzz_regressions/" << target << " lost cases";
  for (const auto& path : cases) {
    const std::string name = path.filename().string();
    SCOPED_TRACE(name);
    const bool want_refused = name.rfind("refused_", 0) == 0;
    if (!want_refused && name.rfind("accepted_", 0) != 0) {
      ADD_FAILURE() << "name must start with accepted_ or refused_";
      continue;
    }
    const std::string bytes = readBytes(path);
    Result r;
    try {
      r = entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped as " << typeid(e).name() << ": " << e.what();
      continue;
    }
    std::cout << target << "/" << name << ": "
              << (r.outcome == Outcome::kRefused ? "refused: " + r.message : std::string("accepted")) << "\n";
    if (want_refused) {
      EXPECT_EQ(r.outcome, Outcome::kRefused);
      if (r.outcome == Outcome::kRefused) ++tally.refused;
      // The message names a file the entry wrote (not "<input>"), as every InputError must.
      EXPECT_EQ(std::filesystem::path(r.file).parent_path(), scratchDirectory()) << r.message;
      EXPECT_EQ(r.message.rfind(r.file, 0), 0u) << r.message;
    } else {
      EXPECT_EQ(r.outcome, Outcome::kAccepted) << r.message;
      if (r.outcome == Outcome::kAccepted) ++tally.accepted;
    }
  }
  return tally;
}

}  // namespace pds::fuzz
