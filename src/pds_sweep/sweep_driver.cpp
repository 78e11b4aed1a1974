#include "pds_sweep/sweep_driver.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/script_path.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_sweep/progress.hpp"
#include "pds_sweep/resume_log.hpp"
#include "pds_sweep/sweep_output.hpp"
#include "pds_sweep/sweep_runner.hpp"
#ifdef PDS_SWEEP_HAVE_HDF5
#include "pds_sweep/hdf5_table.hpp"
#endif

namespace pds::sweep {

namespace fs = std::filesystem;

namespace {
constexpr long kRunsPerThreadPerRound = 8;
constexpr int kExitInterrupted = 130;

std::string serialise(const std::vector<RunResult>& results) {
  std::string out;
  for (const RunResult& r : results) out += toJson(r).dump() + "\n";
  return out;
}

std::vector<RunResult> parseResults(const std::string& text) {
  std::vector<RunResult> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(resultFromJson(nlohmann::json::parse(line)));
  return out;
}

double processCpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int defaultThreads(const Cluster& c) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, c.localSize()));
}

std::string describeStudy(const Study& s) {
  std::ostringstream o;
  if (s.isGrid()) {
    o << "grid";
    for (std::size_t k = 0; k < s.grid.size(); ++k) o << (k ? " x " : " ") << s.grid[k].values.size();
  } else {
    o << "Monte Carlo, " << s.monte_carlo->samples << " samples, seed " << s.monte_carlo->seed;
  }
  if (s.variantCount() == 2) o << ", each also with combined stages";
  return o.str();
}

struct Loaded {
  dynamics::Scenario scenario;
  Study study;
};

class Sweep {
 public:
  Sweep(Cluster& c, const SweepOptions& o) : cluster_(c), o_(o) {}
  int run();

 private:
  bool root() const { return cluster_.rank() == 0; }
  void say(const std::string& s) const {
    if (root() && !o_.quiet) std::fprintf(stderr, "pds_sweep: %s\n", s.c_str());
  }
  bool localStop() const {
    return interruptRequested() || (o_.stop_after > 0 && done_here_ >= o_.stop_after);
  }
  std::vector<long> todoOnRoot();
  void runRound(const std::vector<long>& mine, Progress& progress);
  int finish();

  Cluster& cluster_;
  const SweepOptions& o_;
  std::unique_ptr<Loaded> in_;
  std::unique_ptr<ResumeLog> log_;  // rank 0 only
  long total_ = 0, already_ = 0, done_here_ = 0;
  double elapsed_s_ = 0.0, cpu_s_ = 0.0;  // running the runs on this invocation: wall, and this rank's CPU
  int threads_ = 1;
};

std::vector<long> Sweep::todoOnRoot() {
  checkOutputFolder(o_.out);  // before any run: a folder that is not pds's is refused now, not at the end
  const bool resuming = !o_.fresh && fs::exists(partialDir(o_.out) / "runs.jsonl");
  log_ = std::make_unique<ResumeLog>(o_.out, sweepFingerprint(in_->study, in_->scenario), total_, o_.fresh);
  std::vector<long> todo;
  for (long i = 0; i < total_; ++i)
    if (!log_->finished().count(i)) todo.push_back(i);
  if (resuming)
    say("resumed " + std::to_string(log_->finished().size()) + " finished runs from " + partialDir(o_.out).string() +
        "; " + std::to_string(todo.size()) + " to go");
  return todo;
}

void Sweep::runRound(const std::vector<long>& mine, Progress& progress) {
  std::vector<RunResult> here;
  runParallel(in_->scenario, in_->study, mine, threads_, [&] { return localStop(); },
              [&](const RunResult& r) {
                ++done_here_;
                if (root()) {
                  log_->append(r);
                  progress.update(static_cast<long>(log_->finished().size()));
                } else {
                  here.push_back(r);
                }
              });
  const std::vector<std::string> parts = cluster_.gatherToRoot(root() ? std::string() : serialise(here));
  if (!root()) return;
  for (std::size_t r = 1; r < parts.size(); ++r)
    for (const RunResult& res : parseResults(parts[r])) log_->append(res);
  progress.update(static_cast<long>(log_->finished().size()));
}

int Sweep::run() {
  try {
    in_ = std::make_unique<Loaded>();
    in_->scenario = dynamics::loadScenario(o_.model);
    in_->study = loadStudy(o_.study, in_->scenario);
  } catch (const InputError& e) {
    if (root()) std::fprintf(stderr, "pds_sweep: error: %s\n", e.what());
    return 2;
  }
  const Study& study = in_->study;
  total_ = study.runCount();
  threads_ = o_.threads > 0 ? o_.threads : defaultThreads(cluster_);

  // Rank 0 decides what is left; a failure there (a foreign or damaged log) is everyone's.
  std::vector<long> todo;
  std::string root_error;
  if (root()) {
    try {
      todo = todoOnRoot();
    } catch (const std::exception& e) {  // a refused --out (InputError), a foreign or locked log
      root_error = errorText(e);
    }
  }
  std::vector<long> failed{root_error.empty() ? 0L : 1L};
  cluster_.broadcastFromRoot(failed);
  if (failed[0]) {
    if (root()) std::fprintf(stderr, "pds_sweep: error: %s\n", root_error.c_str());
    return 2;
  }
  cluster_.broadcastFromRoot(todo);
  already_ = total_ - static_cast<long>(todo.size());
  say("study " + study.name + " (" + describeStudy(study) + "): " + std::to_string(total_) + " runs of " +
      in_->scenario.name + " on " + std::to_string(cluster_.size()) + " rank(s) x " + std::to_string(threads_) +
      " thread(s); " + cluster_.describe());

  Progress progress(total_, already_, stderr, root() && !o_.quiet);
  const long per_round = cluster_.size() == 1 ? static_cast<long>(todo.size())
                         : o_.round_size > 0  ? o_.round_size
                                              : cluster_.size() * threads_ * kRunsPerThreadPerRound;
  bool stopped = false;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  for (std::size_t start = 0; start < todo.size() && !stopped; start += static_cast<std::size_t>(per_round)) {
    const std::size_t end = std::min(todo.size(), start + static_cast<std::size_t>(per_round));
    std::vector<long> mine;
    for (std::size_t k = start; k < end; ++k)
      if (static_cast<int>((k - start) % static_cast<std::size_t>(cluster_.size())) == cluster_.rank()) mine.push_back(todo[k]);
    runRound(mine, progress);
    stopped = cluster_.anyTrue(localStop());
  }
  elapsed_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cpu_s_ = processCpuSeconds() - cpu0;
  if (root()) progress.finish(static_cast<long>(log_->finished().size()));
  return finish();
}

int Sweep::finish() {
  const long finished = root() ? static_cast<long>(log_->finished().size()) : 0;
  std::vector<long> complete{root() && finished == total_ ? 1L : 0L};
  cluster_.broadcastFromRoot(complete);
  cluster_.finalize();  // the report forks a python; MPI is done by then
  if (!root()) return complete[0] ? 0 : kExitInterrupted;
  if (!complete[0]) {
    std::fprintf(stderr,
                 "pds_sweep: stopped with %ld of %ld runs done (kept in %s); run the same command again to resume\n",
                 finished, total_, partialDir(o_.out).c_str());
    return kExitInterrupted;
  }
  std::vector<RunResult> results;
  results.reserve(static_cast<std::size_t>(total_));
  for (const auto& kv : log_->finished()) results.push_back(kv.second);
  OutputOptions out;
  out.report = o_.report;
  out.python = o_.python;
  out.plot_script = o_.plot_script.empty() ? pds::helperScript("plot_sweep.py") : fs::path(o_.plot_script);
  out.command_line = o_.command_line;
#ifdef PDS_SWEEP_HAVE_HDF5
  out.extra_table_writer = [](const ResultTable& t, const fs::path& dir) { writeHdf5Table(t, dir / "results.h5"); };
#endif
  try {
    writeSweepOutputs(o_.out, in_->study, in_->scenario, results, out);
  } catch (const Interrupted&) {  // while plotting: the staging is gone, the finished runs are kept
    reportInterrupted("pds_sweep", o_.out);
    std::fprintf(stderr, "pds_sweep: the %ld finished runs are kept in %s; run the same command again to write the "
                         "report\n", total_, partialDir(o_.out).c_str());
    return kExitInterrupted;
  }
  log_->discard();
  std::map<std::string, long> counts;
  for (const RunResult& r : results) ++counts[outcome(r)];
  const long ran = total_ - already_;
  std::printf("pds_sweep: %ld runs (%ld run now): %ld low trim, %ld high trim, %ld diverged, %ld invalid\n", total_, ran,
              counts["low"], counts["high"], counts["diverged"], counts["invalid"]);
  if (ran > 0)
    std::printf("ran %ld runs in %.3f s: %.1f runs/s on %d rank(s) x %d thread(s); rank 0 used %.3f s of CPU\n", ran,
                elapsed_s_, static_cast<double>(ran) / elapsed_s_, cluster_.size(), threads_, cpu_s_);
  std::printf("wrote %s (results.csv%s, summary.json%s)\n", o_.out.c_str(),
#ifdef PDS_SWEEP_HAVE_HDF5
              ", results.h5",
#else
              "",
#endif
              o_.report ? ", report.html" : "");
  return 0;
}
}  // namespace

int runSweep(Cluster& cluster, const SweepOptions& options) {
  try {
    return Sweep(cluster, options).run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pds_sweep: error (rank %d): %s\n", cluster.rank(), errorText(e).c_str());
    if (cluster.size() > 1) cluster.abort(1);
    return 1;
  }
}

}  // namespace pds::sweep
