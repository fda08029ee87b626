// mast merge: shards of one campaign (same scenario and seed, disjoint run ranges) into one.

#include <filesystem>
#include <map>

#include "mc/campaign.hpp"
#include "mc/campaign_files.hpp"
#include "mc/dir_lock.hpp"
#include "output/run_outputs.hpp"
#include "scenario/input_digest.hpp"
#include "scenario/load_scenario.hpp"

namespace mast {

namespace fs = std::filesystem;

std::int64_t merge_campaigns(const std::vector<std::string>& dirs, const std::string& out_dir,
                             bool caller_holds_lock) {
  if (dirs.empty()) throw std::runtime_error("merge: no campaign directories");
  DirLock lock;
  if (!caller_holds_lock) lock = DirLock::acquire(out_dir);
  CampaignInfo merged;
  std::string header;
  std::map<std::int64_t, std::string> lines;
  std::map<std::int64_t, std::string> from;
  for (size_t d = 0; d < dirs.size(); ++d) {
    check_dir_unlocked(dirs[d]);  // a shard still being written is not merged
    const CampaignInfo c = read_campaign_info(dirs[d]);
    const RunsTable t = read_runs_csv((fs::path(dirs[d]) / "runs.csv").string());
    const std::string h = join_fields(t.header);
    if (d == 0) {
      merged = c;
      header = h;
    } else {
      if (c.seed != merged.seed)
        throw std::runtime_error("merge: " + dirs[d] + " has seed " + std::to_string(c.seed) +
                                 ", " + dirs[0] + " has " + std::to_string(merged.seed));
      if (c.scenario_digest != merged.scenario_digest || h != header)
        throw std::runtime_error("merge: " + dirs[d] + " is a campaign of a different scenario than " +
                                 dirs[0]);
      merged.run_begin = std::min(merged.run_begin, c.run_begin);
      merged.run_end = std::max(merged.run_end, c.run_end);
    }
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const std::int64_t run = std::stoll(t.rows[r][0]);
      auto [it, inserted] = lines.emplace(run, t.lines[r]);
      if (!inserted)
        throw std::runtime_error("merge: run " + std::to_string(run) + " is in both " + from[run] +
                                 " and " + dirs[d] + " (shards must have disjoint run ranges)");
      from[run] = dirs[d];
    }
  }
  fs::create_directories(out_dir);
  std::string text = header + "\n";
  for (const auto& [run, line] : lines) text += line;
  const fs::path dir(out_dir);
  write_file_atomically((dir / "campaign.json").string(), campaign_json(merged));
  write_file_atomically((dir / "runs.csv").string(), text);
  const RunsNumbers t = read_runs_csv_numbers((dir / "runs.csv").string(), summary_column);
  // the requirements come from the scenario, when it and every file it reads (the AOCS file)
  // are there unchanged
  const LoadResult sc = load_scenario_file(merged.scenario_path);
  const bool same = sc.ok() && inputs_digest(sc.text, sc.referenced_files) == merged.scenario_digest;
  write_file_atomically((dir / "mc_summary.json").string(),
                        campaign_summary_json(t, merged, out_dir,
                                              same ? &sc.scenario->requirements : nullptr));
  return static_cast<std::int64_t>(lines.size());
}

}  // namespace mast
