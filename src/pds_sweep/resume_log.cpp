#include "pds_sweep/resume_log.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pds_common/staged_output.hpp"

namespace pds::sweep {

namespace fs = std::filesystem;

namespace {
constexpr const char* kLogFormat = "pds-sweep-log/1";

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    h = (h ^ 0xff) * 0x100000001b3ULL;  // separator
  }
  void add(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%a", v);
    add(std::string(b));
  }
};

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  return s.str();
}
}  // namespace

std::string sweepFingerprint(const Study& study, const dynamics::Scenario& sc) {
  Fnv1a f;
  f.add(kLogFormat);
  f.add(study.text);
  f.add(fileText(sc.source));
  for (const auto& e : sc.aero.entries()) f.add(sc.aero.value(e));
  f.add(sc.schedule.initial_area_m2);
  for (const auto& st : sc.schedule.stages) {
    f.add(st.start_s);
    f.add(st.area_m2);
    f.add(st.inflate_s);
  }
  for (double v : {sc.release_time_s, sc.duration_s, sc.output_rate_hz, sc.initial.alt_m, sc.initial.pitch_rad,
                   sc.initial.roll_rad, sc.initial.yaw_rad, sc.initial.vel_ned_mps.x(), sc.initial.vel_ned_mps.y(),
                   sc.initial.vel_ned_mps.z(), sc.vehicle.mass_kg, sc.vehicle.drag_area_m2, sc.parafoil.final_area_m2,
                   sc.wind.steady_n_mps, sc.wind.steady_e_mps})
    f.add(v);
  for (const auto& e : sc.effects) {
    f.add(e.id);
    for (const auto& [name, value] : e.params) {
      f.add(name);
      f.add(value);
    }
  }
  f.add(std::to_string(study.runCount()));
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

fs::path partialDir(const fs::path& out_dir) {
  fs::path p = out_dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.string() + ".partial";
}

ResumeLog::ResumeLog(const fs::path& out_dir, const std::string& fingerprint, long run_count, bool fresh)
    : dir_(partialDir(out_dir)), file_(dir_ / "runs.jsonl") {
  checkOutputFolder(dir_, "--out (its resume folder)");
  fs::create_directories(dir_);
  const fs::path stamp = dir_ / kOutputStamp;
  lock_fd_ = ::open(stamp.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw std::runtime_error("cannot open " + stamp.string() + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err == EWOULDBLOCK)
      throw std::runtime_error("another pds_sweep is running on --out " + out_dir.string() + " (it holds the lock on " +
                               stamp.string() + "): wait for it to finish, or give another --out");
    throw std::runtime_error("cannot lock " + stamp.string() + ": " + std::strerror(err));
  }
  if (fs::file_size(stamp) == 0) {  // written in place: a rename would take the lock's file away
    const std::string text = outputStampText();
    if (::write(lock_fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
      throw std::runtime_error("cannot write " + stamp.string() + ": " + std::strerror(errno));
  }
  if (fresh) fs::remove(file_);
  const nlohmann::json header = {{"format", kLogFormat}, {"fingerprint", fingerprint}, {"runs", run_count}};
  std::uintmax_t good_bytes = 0;
  if (fs::exists(file_)) {
    const std::string text = fileText(file_.string());
    std::size_t pos = 0, line_no = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // cut short by the interruption: dropped
      const std::string line = text.substr(pos, nl - pos);
      ++line_no;
      const std::string where = file_.string() + " line " + std::to_string(line_no);
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
      } catch (const nlohmann::json::exception&) {
        throw std::runtime_error(where + " is damaged: remove " + dir_.string() + " to start the sweep afresh");
      }
      if (line_no == 1) {
        if (j.value("format", "") != kLogFormat || j.value("fingerprint", "") != fingerprint)
          throw std::runtime_error(file_.string() + " belongs to another study or scenario (fingerprint " +
                                   j.value("fingerprint", "?") + ", this sweep's " + fingerprint +
                                   "): remove " + dir_.string() + " or pass --fresh");
      } else {
        RunResult r;
        try {
          r = resultFromJson(j);
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(where + ": " + e.what());
        }
        if (r.index < 0 || r.index >= run_count)
          throw std::runtime_error(where + ": run " + std::to_string(r.index) + " is not a run of this study");
        finished_.emplace(r.index, std::move(r));
      }
      pos = nl + 1;
      good_bytes = pos;
    }
    fs::resize_file(file_, good_bytes);
  }
  out_ = std::fopen(file_.c_str(), "ab");
  if (!out_) throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
  if (good_bytes == 0) {
    const std::string line = header.dump() + "\n";
    if (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0)
      throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
  }
}

ResumeLog::~ResumeLog() {
  if (out_) std::fclose(out_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void ResumeLog::append(const RunResult& r) {
  const std::string line = toJson(r).dump() + "\n";
  if (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0)
    throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
  finished_.emplace(r.index, r);
}

void ResumeLog::discard() {
  if (out_) std::fclose(out_);
  out_ = nullptr;
  std::error_code ec;
  fs::remove_all(dir_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace pds::sweep
