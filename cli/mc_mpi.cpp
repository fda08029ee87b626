#include "mc_mpi.hpp"

#include <unistd.h>

#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "mc/campaign.hpp"
#include "scenario/input_digest.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::cli {

std::unique_ptr<McMpi> McMpi::start() {
  try {
    return std::make_unique<McMpi>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast mc: --mpi: %s\n", e.what());
    return nullptr;
  }
}

bool McMpi::load_on_every_rank(const std::string& path, std::shared_ptr<const Scenario>& sc,
                               std::string& digest) {
  std::string root_digest = root() && sc ? digest : "";
  mpi::broadcast(root_digest);
  if (!root() && !root_digest.empty()) {
    // each rank reads the file itself (on other hosts: the same path on a shared file system)
    LoadResult r = load_scenario_file(path);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    if (!r.ok()) {
      std::fprintf(stderr, "mast mc: rank %d on %s cannot load %s:\n", session_.rank(), host,
                   path.c_str());
      print_load_errors(path, r.errors);
    } else if ((digest = inputs_digest(r.text, r.referenced_files)) != root_digest) {
      std::fprintf(stderr,
                   "mast mc: rank %d on %s reads another %s than rank 0 (digest %s, rank 0 %s): "
                   "every rank must read the same scenario file\n",
                   session_.rank(), host, path.c_str(), digest.c_str(), root_digest.c_str());
    } else {
      sc = r.scenario;
    }
  }
  return !any(!sc);
}

bool McMpi::any(bool v) { return mpi::max_over_ranks(v ? 1 : 0) != 0; }

int McMpi::serve(const Scenario& sc, std::uint64_t seed, const volatile std::sig_atomic_t* stop) {
  try {
    const RunsLayout layout = runs_layout(sc);
    mpi::serve(sc, seed, layout, stop);
  } catch (const std::exception& e) {
    // rank 0 waits for this rank's rows: end the whole job
    std::fprintf(stderr, "mast mc: rank %d: %s\n", session_.rank(), e.what());
    std::fflush(stderr);
    mpi::abort_all(kInvalidInput);
  }
  return finish(kOk);
}

int McMpi::finish(int status) {
  if (root()) mpi::release_workers();
  // every rank exits with the largest status (rank 0's: the others' is 0 unless they failed)
  return mpi::max_over_ranks(status);
}

}  // namespace mast::cli
