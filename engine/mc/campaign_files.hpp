#pragma once
// What the campaign functions share about a campaign directory's files: campaign.json's text
// and the columns of runs.csv that mc_summary.json reads.

#include <string>
#include <vector>

#include "mc/campaign.hpp"

namespace mast {

/// campaign.json for a campaign (format mast-mc-1).
std::string campaign_json(const CampaignInfo& c);

/// The fields joined with commas (a runs.csv header).
std::string join_fields(const std::vector<std::string>& f);

/// The columns campaign_summary_json reads besides run, seed and status: the summary of a large
/// campaign reads only these (read_runs_csv_numbers: into a scratch file, one column at a time).
bool summary_column(const std::string& name);

}  // namespace mast
