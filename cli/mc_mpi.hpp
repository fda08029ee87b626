#pragma once
// `mast mc --mpi`: the steps every MPI rank takes with rank 0 (mc/campaign_mpi.hpp). Rank 0
// runs the campaign as `mast mc` does, with the MPI coordinator as its executor; the other
// ranks load the same scenario, run what rank 0 hands out, and exit with rank 0's status.

#include <csignal>
#include <cstdint>
#include <memory>
#include <string>

#include "mc/campaign_mpi.hpp"
#include "scenario/scenario.hpp"

namespace mast::cli {

class McMpi {
 public:
  /// Starts MPI; prints why and returns nullptr when this build has none.
  static std::unique_ptr<McMpi> start();
  bool root() const { return session_.rank() == 0; }
  int ranks() const { return session_.size(); }
  /// Collective: ranks other than 0 load `path` when rank 0 did (sc, digest: rank 0's), and
  /// check that they read the same text. True when every rank has the scenario.
  bool load_on_every_rank(const std::string& path, std::shared_ptr<const Scenario>& sc,
                          std::string& digest);
  /// Collective: true when any rank says true.
  bool any(bool v);
  /// Ranks other than 0: run what rank 0 hands out, then finish(). Returns the exit status.
  int serve(const Scenario& sc, std::uint64_t seed, const volatile std::sig_atomic_t* stop);
  /// Collective, at the end: rank 0's exit status on every rank (rank 0 first lets the others
  /// leave serve if its campaign never started).
  int finish(int status);

 private:
  mpi::Session session_;
};

}  // namespace mast::cli
