// Cluster without MPI (not found when pds was configured): always one rank.
#include <cstdlib>

#include "pds_sweep/cluster.hpp"

namespace pds::sweep {

Cluster::Cluster(int&, char**&) {
  why_off_ = "MPI off (pds was built without MPI: install libopenmpi-dev and reconfigure)";
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK"))
    why_off_ += "; started by mpirun, every rank would run the whole sweep";
}
Cluster::~Cluster() = default;
std::string Cluster::describe() const { return why_off_; }
std::vector<std::string> Cluster::gatherToRoot(const std::string& mine) const { return {mine}; }
void Cluster::broadcastFromRoot(std::vector<long>&) const {}
bool Cluster::anyTrue(bool mine) const { return mine; }
void Cluster::finalize() {}
void Cluster::abort(int code) const { std::exit(code); }

}  // namespace pds::sweep
