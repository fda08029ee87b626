// campaign_mpi.hpp in a build without MPI (CMake did not find it): --mpi is refused clearly.

#include <cstdlib>
#include <stdexcept>

#include "mc/campaign_mpi.hpp"

namespace mast::mpi {

bool available() { return false; }

Session::Session() {
  throw std::runtime_error(
      "this build of mast has no MPI (CMake did not find Open MPI when it was configured: "
      "install libopenmpi-dev and openmpi-bin, e.g. with make deps, and build again)");
}
Session::~Session() = default;

void broadcast(std::string&) {}
int max_over_ranks(int v) { return v; }
CampaignExecutor coordinator() { return {}; }
void serve(const Scenario&, std::uint64_t, const RunsLayout&, const volatile std::sig_atomic_t*) {}
void release_workers() {}
void abort_all(int status) { std::exit(status); }

}  // namespace mast::mpi
