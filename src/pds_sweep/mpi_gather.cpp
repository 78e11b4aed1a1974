// Cluster over MPI: ranks, the gather of results to rank 0 and the few collectives the sweep needs.
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "pds_sweep/cluster.hpp"

namespace pds::sweep {

namespace {
bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}
}  // namespace

Cluster::Cluster(int& argc, char**& argv) {
  if (!launchedByMpirun()) {
    why_off_ = "MPI off (not started by mpirun): one rank";
    return;
  }
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  active_ = true;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  MPI_Comm local;
  check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local), "MPI_Comm_split_type");
  check(MPI_Comm_size(local, &local_size_), "MPI_Comm_size");
  MPI_Comm_free(&local);
}

Cluster::~Cluster() { finalize(); }

std::string Cluster::describe() const {
  if (!active_) return why_off_;
  return "MPI: " + std::to_string(size_) + " rank" + (size_ == 1 ? "" : "s") + " (" + std::to_string(local_size_) +
         " on this machine)";
}

std::vector<std::string> Cluster::gatherToRoot(const std::string& mine) const {
  if (!active_ || size_ == 1) return {mine};
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
  check(MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<int> offsets;
  std::string all;
  if (rank_ == 0) {
    long total = 0;
    for (int s : sizes) {
      offsets.push_back(static_cast<int>(total));
      total += s;
    }
    all.resize(static_cast<std::size_t>(total));
  }
  check(MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  std::vector<std::string> out;
  for (std::size_t r = 0; r < sizes.size(); ++r)
    out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(sizes[r])));
  return out;
}

void Cluster::broadcastFromRoot(std::vector<long>& v) const {
  if (!active_ || size_ == 1) return;
  long n = static_cast<long>(v.size());
  check(MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  v.resize(static_cast<std::size_t>(n));
  check(MPI_Bcast(v.data(), static_cast<int>(n), MPI_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

bool Cluster::anyTrue(bool mine) const {
  if (!active_ || size_ == 1) return mine;
  int in = mine ? 1 : 0, out = 0;
  check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "MPI_Allreduce");
  return out != 0;
}

void Cluster::finalize() {
  if (!active_) return;
  active_ = false;
  MPI_Finalize();
}

void Cluster::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace pds::sweep
