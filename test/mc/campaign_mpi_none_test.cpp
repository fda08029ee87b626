// campaign_mpi.hpp in a build without MPI (mc/campaign_mpi_none.cpp): available() says no, a
// Session is refused with a message that says how to get MPI, the collectives are those of a
// single rank, the coordinator is empty (run_campaign then uses its own workers), serve and
// release_workers return at once, and abort_all exits with its status.
//
// mast_tests links neither MPI implementation (only the mast executable links mast_mpi), so
// the stub is compiled into this test whatever the build found.

#include "mc/campaign_mpi_none.cpp"  // NOLINT(bugprone-suspicious-include)

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "mc/mc_scenarios.hpp"
#include "mc/runs_table.hpp"
#include "scenario/load_scenario.hpp"

using namespace mast;

TEST_CASE("campaign without MPI: refused clearly, a single rank otherwise") {
  CHECK(!mpi::available());
  CHECK_THROWS_WITH_AS(mpi::Session(), doctest::Contains("this build of mast has no MPI"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(mpi::Session(), doctest::Contains("libopenmpi-dev"), std::runtime_error);
  // one rank: rank 0's string stays, the maximum over the ranks is its own value
  std::string s = "digest 1234";
  mpi::broadcast(s);
  CHECK(s == "digest 1234");
  CHECK(mpi::max_over_ranks(7) == 7);
  CHECK(mpi::max_over_ranks(-2) == -2);
  // no executor: run_campaign runs the job on its own workers
  CHECK(!mpi::coordinator());
  // serve has nothing to serve
  const LoadResult r = load_scenario_text(test::small_campaign_scenario_json("", 30.0));
  REQUIRE(r.ok());
  const RunsLayout layout = runs_layout(*r.scenario);
  volatile std::sig_atomic_t stop = 0;
  mpi::serve(*r.scenario, 1, layout, &stop);
  mpi::release_workers();
  // abort_all ends the process with the status
  std::fflush(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) mpi::abort_all(5);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 5);
}
