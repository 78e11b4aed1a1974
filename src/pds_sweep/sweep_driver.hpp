// pds_sweep's work on one rank: load, share out the runs still to do, run them on local threads,
// gather the results on rank 0 (which logs each for resuming), and write the outputs once all are
// done. Ranks take the runs still to do round by round, position k of a round going to rank
// k % size; the results, and so the table, do not depend on the split.
#pragma once

#include <string>

#include "pds_sweep/cluster.hpp"

namespace pds::sweep {

struct SweepOptions {
  std::string model, study, out;
  int threads = 0;          // per rank; 0: the machine's cores shared by the ranks on it
  bool fresh = false;       // discard OUT.partial instead of resuming from it
  long stop_after = 0;      // stop (as if interrupted) after this many runs on a rank; 0: never
  long round_size = 0;      // runs per gather round with MPI; 0: automatic
  bool report = true;
  bool quiet = false;
  std::string python = "/usr/bin/python3";
  std::string plot_script;  // default: plot_sweep.py found by pds::helperScript
  std::string command_line;
};

// Returns the process exit status: 0 done, 2 bad input, 1 other failure, 130 interrupted (resumable).
int runSweep(Cluster& cluster, const SweepOptions& options);

}  // namespace pds::sweep
