// campaign.json written and read back; the scenario digest.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mc/campaign.hpp"
#include "mc/campaign_files.hpp"

namespace mast {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

std::string join_fields(const std::vector<std::string>& f) {
  std::string s;
  for (size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}


std::string campaign_json(const CampaignInfo& c) {
  ojson j;
  j["format"] = "mast-mc-1";
  j["scenario"] = c.scenario_path;
  j["scenario_digest"] = c.scenario_digest;
  j["seed"] = c.seed;
  j["run_begin"] = c.run_begin;
  j["run_end"] = c.run_end;
  return j.dump(2) + "\n";
}

CampaignInfo read_campaign_info(const std::string& dir) {
  const fs::path p = fs::path(dir) / "campaign.json";
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string() + " (not a campaign directory?)");
  CampaignInfo c;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    c.scenario_path = j.at("scenario").get<std::string>();
    c.scenario_digest = j.at("scenario_digest").get<std::string>();
    c.seed = j.at("seed").get<std::uint64_t>();
    c.run_begin = j.at("run_begin").get<std::int64_t>();
    c.run_end = j.at("run_end").get<std::int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": " + e.what());
  }
  return c;
}

}  // namespace mast
