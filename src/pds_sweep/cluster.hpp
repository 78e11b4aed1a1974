// The MPI ranks a sweep runs on, behind a plain interface so that only one translation unit sees
// MPI: mpi_gather.cpp when MPI was found at configure time, mpi_none.cpp (one rank) otherwise. A
// process not started by mpirun is one rank and never initialises MPI.
#pragma once

#include <string>
#include <vector>

namespace pds::sweep {

class Cluster {
 public:
  Cluster(int& argc, char**& argv);
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int localSize() const { return local_size_; }  // ranks on this machine
  std::string describe() const;                  // "MPI: 2 ranks" / "MPI off (...)"

  // Collective: rank 0 receives every rank's text, in rank order; the others get nothing.
  std::vector<std::string> gatherToRoot(const std::string& mine) const;
  // Collective: every rank receives rank 0's `v`.
  void broadcastFromRoot(std::vector<long>& v) const;
  // Collective: whether any rank passed true.
  bool anyTrue(bool mine) const;
  // Ends MPI (idempotent); after it only local work is possible.
  void finalize();
  // Ends every rank at once (an error on one rank that the others cannot learn of).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
  [[maybe_unused]] bool active_ = false;  // only the MPI implementation (mpi_gather.cpp) uses it
  std::string why_off_;
};

}  // namespace pds::sweep
