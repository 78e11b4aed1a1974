// The staged-output helper itself (src/pds_common/staged_output): which --out targets it refuses,
// that a dropped output leaves no staging, the file-stem check, and write errors that name the file
// and the system's reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pds_common/atomic_file.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/staged_output.hpp"
#include "temp_dir_support.hpp"

namespace fs = std::filesystem;

namespace {
std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const pds::InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> entries(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(StagedOutput, RefusesAFileAndAFolderOfSomeoneElsesAcceptsNewEmptyAndStamped) {
  pds::test::TempDir tmp("staged_check");
  const fs::path d = tmp.path();
  EXPECT_EQ(refusal([&] { pds::checkOutputFolder(d / "new"); }), "");
  fs::create_directories(d / "empty");
  EXPECT_EQ(refusal([&] { pds::checkOutputFolder(d / "empty"); }), "");
  std::ofstream(d / "file.txt") << "x";
  const std::string file = refusal([&] { pds::checkOutputFolder(d / "file.txt"); });
  EXPECT_NE(file.find("--out " + (d / "file.txt").string()), std::string::npos) << file;
  EXPECT_NE(file.find("is a file"), std::string::npos) << file;
  fs::create_directories(d / "theirs");
  std::ofstream(d / "theirs" / "data.csv") << "x";
  const std::string theirs = refusal([&] { pds::checkOutputFolder(d / "theirs", "--dir"); });
  EXPECT_NE(theirs.find("--dir " + (d / "theirs").string()), std::string::npos) << theirs;
  EXPECT_NE(theirs.find("data.csv"), std::string::npos) << theirs;
  std::ofstream(d / "theirs" / pds::kOutputStamp) << "";
  EXPECT_EQ(refusal([&] { pds::checkOutputFolder(d / "theirs"); }), "");
}

TEST(StagedOutput, ADroppedOutputLeavesNothingAPublishedOneIsStampedAndWhole) {
  pds::test::TempDir tmp("staged_publish");
  const fs::path out = tmp.path() / "out";
  {
    pds::StagedOutput staged(out);
    std::ofstream(staged.dir() / "half.csv") << "1,2";
  }  // dropped, as by an exception or pds::Interrupted
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{});
  {
    pds::StagedOutput staged(out);
    std::ofstream(staged.dir() / "a.csv") << "1";
    staged.publish();
  }
  EXPECT_EQ(entries(out), (std::vector<std::string>{pds::kOutputStamp, "a.csv"}));
  {
    pds::StagedOutput staged(out);  // its own earlier output: replaced whole
    std::ofstream(staged.dir() / "b.csv") << "2";
    staged.publish();
  }
  EXPECT_EQ(entries(out), (std::vector<std::string>{pds::kOutputStamp, "b.csv"}));
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
}

TEST(StagedOutput, FileStemsMustBePlainNames) {
  for (const std::string bad : {"", "../x", "a/b", "..", ".hidden", "x..y"}) {
    const std::string msg = refusal([&] { pds::checkFileStem(bad, "scenario.yaml", "key name"); });
    EXPECT_NE(msg.find("scenario.yaml: key name"), std::string::npos) << "'" << bad << "': " << msg;
  }
  EXPECT_NE(refusal([&] { pds::checkFileStem("a/b", "", "--name"); }).find("--name"), std::string::npos);
  for (const std::string good : {"drop", "p3d5_like_flight", "v132-run.2"})
    EXPECT_EQ(refusal([&] { pds::checkFileStem(good, "f", "k"); }), "") << good;
}

TEST(StagedOutput, AWriteErrorNamesTheFileAndTheSystemsReason) {
  pds::test::TempDir tmp("staged_errno");
  // A name one byte short of the limit: its temporary beside it is too long to create.
  const fs::path target = tmp.path() / std::string(254, 'n');
  try {
    pds::writeFileAtomically(target, [](std::ostream& o) { o << "x"; });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("File name too long"), std::string::npos) << msg;
  }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{});
}
