// mast: the command line of the Multivehicle Analysis and Separation Tool.

#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cmd_mc.hpp"
#include "cmd_worst.hpp"
#include "commands.hpp"
#include "core/printable.hpp"
#include "mast/version.hpp"

namespace {

constexpr const char* kUsage =
    "usage: mast <command> [options]\n"
    "\n"
    "MAST simulates an upper stage releasing satellites and checks the separation.\n"
    "\n"
    "commands:\n"
    "  check SCENARIO            validate a scenario file; print every error (exit 2) or ok\n"
    "  run SCENARIO [--out DIR]  run a scenario; write summary.json, trajectory.csv, events.csv\n"
    "     [--report]             ... and report.html\n"
    "     [--ccsds]              ... and the CCSDS trajectory.oem and attitude.aem\n"
    "     [--force]              (--force: replace a previous run's outputs in DIR)\n"
    "  mc SCENARIO --runs N      Monte Carlo campaign of the scenario's dispersions\n"
    "     [--seed S] [--threads T] [--out DIR] [--runs-range A:B] [--resume | --force] [--quiet]\n"
    "  replay DIR --run K        re-run run K of a campaign alone with full outputs\n"
    "  merge DIR1 DIR2 ... --out DIR  merge campaign shards (disjoint run ranges)\n"
    "  worst SCENARIO --metric M --evaluations N  worst-case search over the dispersions\n"
    "     [--seed S] [--threads T] [--starts J] [--from DIR] [--out DIR]\n"
    "  report DIR                write DIR/report.html: 3D playback, plots, tables of a run\n"
    "                            or histograms of a Monte Carlo campaign\n"
    "  export DIR [--oem] [--aem]  CCSDS orbit (OEM) and attitude (AEM) ephemerides of a run\n"
    "\n"
    "  mast <command> --help     help for one command\n"
    "  mast --version            print the version\n"
    "\n"
    "exit status: 0 ok, 1 collision (run --fail-on-collision), 2 invalid input (or an output\n"
    "directory refused, or out of memory, disk space or file size), 3 numerical failure,\n"
    "4 a requirement failed (run/mc --fail-on-requirement), 64 usage error, 130 campaign\n"
    "interrupted\n";

int dispatch(const std::string& cmd, const std::vector<std::string>& args) {
  if (cmd == "check") return mast::cli::cmd_check(args);
  if (cmd == "run") return mast::cli::cmd_run(args);
  if (cmd == "mc") return mast::cli::cmd_mc(args);
  if (cmd == "replay") return mast::cli::cmd_replay(args);
  if (cmd == "merge") return mast::cli::cmd_merge(args);
  if (cmd == "report") return mast::cli::cmd_report(args);
  if (cmd == "worst") return mast::cli::cmd_worst(args);
  if (cmd == "export") return mast::cli::cmd_export(args);
  std::fprintf(stderr, "mast: unknown command '%s'\n\n%s", mast::printable(cmd).c_str(), kUsage);
  return mast::cli::kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  // a write beyond the file size limit (ulimit -f) fails with EFBIG and is reported like a
  // full disk, instead of SIGXFSZ ending the process with its outputs half written
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return mast::cli::kUsage;
  }
  const std::string cmd = args.front();
  args.erase(args.begin());
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (cmd == "--version") {
    std::printf("mast %s\n", MAST_VERSION_STRING);
    return 0;
  }
  // no exception ends a command by a signal (std::terminate): out of memory (ulimit -v) is
  // reported with the command and exit 2
  try {
    return dispatch(cmd, args);
  } catch (const std::bad_alloc& e) {
    std::fprintf(stderr, "mast %s: out of memory (%s); raise the memory limit or reduce the scenario\n",
                 mast::printable(cmd).c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast %s: %s\n", mast::printable(cmd).c_str(),
                 mast::printable(e.what()).c_str());
  }
  return mast::cli::kInvalidInput;
}
