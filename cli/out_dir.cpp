#include "out_dir.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/printable.hpp"

namespace mast::cli {

namespace fs = std::filesystem;

const std::vector<std::string>& run_output_names() {
  static const std::vector<std::string> n = {
      "summary.json",       "trajectory.csv",  "events.csv",
      "separations.csv",    "joint_loads.csv", "pairs.csv",
      "geometry.json",      "report.html",     "run.csv",
      "trajectory.oem",     "attitude.aem",    "pair_samples.csv",
      "actuator_forces.csv"};
  return n;
}

const std::vector<std::string>& campaign_output_names() {
  static const std::vector<std::string> n = {"campaign.json", "runs.csv", "mc_summary.json"};
  return n;
}

std::string unfinished_outputs(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    for (const std::string& n : run_output_names())
      if (f == n + ".part" || f.rfind(n + ".tmp.", 0) == 0) found.push_back(f);
  }
  std::sort(found.begin(), found.end());
  std::string list;
  for (const std::string& f : found) list += (list.empty() ? "" : ", ") + f;
  return list;
}

bool prepare_out_dir(const std::string& command, const std::string& dir,
                     const std::vector<std::string>& names, bool force) {
  std::error_code ec;
  std::vector<fs::path> found;
  if (fs::is_directory(dir, ec)) {
    // NAME, NAME.part (a streamed file not finished) and NAME.tmp.PID (an atomic write that
    // did not reach its rename)
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string f = e.path().filename().string();
      for (const std::string& n : names)
        if (f == n || f == n + ".part" || f.rfind(n + ".tmp.", 0) == 0) {
          found.push_back(e.path());
          break;
        }
    }
    std::sort(found.begin(), found.end());
  } else if (fs::exists(dir, ec)) {
    std::fprintf(stderr, "mast %s: --out %s exists and is not a directory\n", command.c_str(),
                 printable(dir).c_str());
    return false;
  }
  if (!found.empty() && !force) {
    std::string list;
    for (const fs::path& p : found) list += (list.empty() ? "" : ", ") + p.filename().string();
    std::fprintf(stderr,
                 "mast %s: %s holds the outputs of a previous run (%s); use --force to replace "
                 "them, or choose another --out\n",
                 command.c_str(), printable(dir).c_str(), list.c_str());
    return false;
  }
  for (const fs::path& p : found) {
    fs::remove(p, ec);
    if (ec) {
      std::fprintf(stderr, "mast %s: cannot remove %s: %s\n", command.c_str(),
                   printable(p.string()).c_str(),
                   ec.message().c_str());
      return false;
    }
  }
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "mast %s: cannot create %s: %s\n", command.c_str(),
                 printable(dir).c_str(),
                 ec.message().c_str());
    return false;
  }
  return true;
}

std::optional<DirLock> lock_out_dir(const std::string& command, const std::string& dir) {
  try {
    return DirLock::acquire(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mast %s: %s\n", command.c_str(), e.what());
    return std::nullopt;
  }
}

}  // namespace mast::cli
