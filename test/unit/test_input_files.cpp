// Inputs the bad-input corpus cannot hold as committed files: a directory, a FIFO or a device
// given as a drop record, a 10 MB field and a 2-million-row record (generated here). Each tool
// runs as a real process; each must say what is wrong, briefly, naming the file.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace {
namespace fs = std::filesystem;
using pds::test::runTool;
using pds::test::TempDir;

const fs::path kSource = PDS_SOURCE_DIR;
const std::string kModel = (kSource / "config" / "v132.yaml").string();
const fs::path kGoodRecord = kSource / "data" / "synthetic" / "p3d5_like_flight";

pds::test::ToolRun compare(const std::string& flight, const fs::path& dir) {
  return runTool("pds_compare", {"--model", kModel, "--flight", flight, "--out", (dir / "out").string()}, dir / "log");
}

void expectRefused(const pds::test::ToolRun& r, const std::string& names, const std::string& says) {
  SCOPED_TRACE(r.output);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(names), std::string::npos) << "does not name " << names;
  EXPECT_NE(r.output.find(says), std::string::npos) << "does not say " << says;
  EXPECT_EQ(r.output.find("file not found"), std::string::npos);
}

// A record whose YAML is good and whose CSV is `csv`.
fs::path writeRecord(const fs::path& dir, const std::string& csv) {
  const fs::path stem = dir / "rec";
  fs::copy_file(kGoodRecord.string() + ".yaml", stem.string() + ".yaml");
  std::ofstream(stem.string() + ".csv", std::ios::binary) << csv;
  return stem;
}

TEST(InputFiles, ADirectoryAsARecordIsSaidToBeADirectory) {
  TempDir tmp("dir_record");
  fs::create_directories(tmp.path() / "flight");
  expectRefused(compare((tmp.path() / "flight").string(), tmp.path()), (tmp.path() / "flight").string(), "is a directory");
  // A directory where the CSV half should be.
  fs::create_directories(tmp.path() / "other.csv");
  fs::copy_file(kGoodRecord.string() + ".yaml", tmp.path() / "other.yaml");
  expectRefused(compare((tmp.path() / "other").string(), tmp.path()), (tmp.path() / "other.csv").string(), "is a directory");
}

TEST(InputFiles, AFifoOrADeviceAsARecordIsNotARegularFile) {
  TempDir tmp("fifo_record");
  const fs::path fifo = tmp.path() / "flight.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::copy_file(kGoodRecord.string() + ".yaml", tmp.path() / "flight.yaml");
  expectRefused(compare((tmp.path() / "flight").string(), tmp.path()), fifo.string(), "is not a regular file (a FIFO)");
  expectRefused(compare("/dev/zero", tmp.path()), "/dev/zero", "is not a regular file (a device)");
}

TEST(InputFiles, ATenMegabyteFieldIsQuotedShort) {
  TempDir tmp("long_field");
  const std::string field(10'000'000, 'x');
  const fs::path rec = writeRecord(tmp.path(), "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg\n"
                                               "0.0,3000," + field + ",0,40,0,5,0\n");
  const auto r = compare(rec.string(), tmp.path());
  expectRefused(r, rec.string() + ".csv", "line 2");
  EXPECT_NE(r.output.find("(10000000 bytes)"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_LT(r.output.size(), 4000u) << "the field was echoed";
}

// Two million rows, 1 kHz; the time goes back on the last row, so the record is refused once read.
std::string twoMillionRows() {
  std::string csv = "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg\n";
  constexpr int kRows = 2'000'000;
  csv.reserve(kRows * 40);
  for (int i = 0; i < kRows; ++i) csv += std::to_string(i * 0.001) + ",3000,10,0,40,0,5,0\n";
  return csv + "1.0,3000,10,0,40,0,5,0\n";
}

TEST(InputFiles, ATwoMillionRowRecordShowsProgressWhileRead) {
  TempDir tmp("long_record");
  const fs::path rec = writeRecord(tmp.path(), twoMillionRows());
  const auto r = compare(rec.string(), tmp.path());
  expectRefused(r, rec.string() + ".csv", "time_s must strictly increase");
  EXPECT_NE(r.output.find("rows read"), std::string::npos) << r.output.substr(0, 2000);
}

}  // namespace

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)  // they reserve more address space than the limit
TEST(InputFiles, ARecordTooLargeForTheMemoryIsRefusedNamingIt) {
  TempDir tmp("no_memory");
  const fs::path rec = writeRecord(tmp.path(), twoMillionRows());
  const fs::path log = tmp.path() / "log";
  // Room for the program and the file's text, not for its 8 columns of 2 million doubles (128 MB).
  const rlim_t bytes = static_cast<rlim_t>(fs::file_size(rec.string() + ".csv")) + (64u << 20);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit limit{bytes, bytes};
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(126);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    const std::string exe = pds::test::toolPath("pds_compare").string(), out = (tmp.path() / "out").string();
    const std::string flight = rec.string();
    ::execl(exe.c_str(), exe.c_str(), "--model", kModel.c_str(), "--flight", flight.c_str(), "--out", out.c_str(),
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  const pds::test::ToolRun r = pds::test::waitTool(pid, log);
  SCOPED_TRACE(r.output);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(rec.string() + ".csv"), std::string::npos);
  EXPECT_NE(r.output.find("out of memory reading the record"), std::string::npos);
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos);
}
#endif
