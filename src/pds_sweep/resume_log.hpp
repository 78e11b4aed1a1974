// The record of finished runs that lets an interrupted sweep resume: OUT.partial/runs.jsonl, one
// JSON line per finished run, flushed as each finishes. Its first line names the study by a
// fingerprint, so that a log is never resumed by another study or scenario. A last line cut short
// by the interruption is dropped (that run is done again). OUT.partial carries the pds stamp, and
// the sweep holds a lock on it (flock) while it runs: a second sweep on the same --out is refused.
#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/run_result.hpp"
#include "pds_sweep/study.hpp"

namespace pds::sweep {

// FNV-1a over the study file, the scenario's file and its resolved numbers, and the run count.
std::string sweepFingerprint(const Study& study, const dynamics::Scenario& scenario);

std::filesystem::path partialDir(const std::filesystem::path& out_dir);

class ResumeLog {
 public:
  // Locks OUT.partial, then opens OUT.partial/runs.jsonl, creating it (afresh with `fresh`), or
  // reading the runs it has. Throws pds::InputError when OUT.partial is not pds's, and
  // std::runtime_error when another sweep holds it or the log belongs to another study or is
  // damaged before its last line.
  ResumeLog(const std::filesystem::path& out_dir, const std::string& fingerprint, long run_count, bool fresh = false);
  ~ResumeLog();
  ResumeLog(const ResumeLog&) = delete;
  ResumeLog& operator=(const ResumeLog&) = delete;

  const std::map<long, RunResult>& finished() const { return finished_; }
  // Writes the run's line and flushes it to the operating system.
  void append(const RunResult& r);
  // After the final outputs are published: the log is no longer needed.
  void discard();

 private:
  std::filesystem::path dir_, file_;
  std::FILE* out_ = nullptr;
  int lock_fd_ = -1;
  std::map<long, RunResult> finished_;
};

}  // namespace pds::sweep
