#pragma once
// The pair series of a run page (docs/report.md, "Pairs of interest"): pairs.csv at the output
// rate merged with pair_samples.csv, the clearance monitor's own samples around every minimum
// and flag, so a curve passes through the minimum the monitor reported.

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "report/trajectory_reader.hpp"

namespace mast::report {

/// One pair's samples, in time order.
struct PairSeries {
  std::vector<double> t, cog, surf, rdot, dv, grow;
  std::vector<int> exact;
  std::vector<unsigned> flags;
  /// 0 pairs.csv (and a check of pair_samples.csv), 1 located, 2 refined, 3 swept.
  std::vector<int> kind;
};

/// Reads dir/pairs.csv and dir/pair_samples.csv (either may be missing) into one series per
/// pair (body indices from index, first body first), merged in time order; a time in both
/// files is taken once, from pair_samples.csv. dv is the sample's relative speed (pairs.csv
/// rows: |v_a - v_b| from the trajectory at the same time, else NaN); grow is left empty.
std::map<std::pair<std::size_t, std::size_t>, PairSeries> read_pair_series(
    const std::string& dir, const std::map<std::string, std::size_t>& index, const Trajectory& tr);

/// Indices of the samples the page keeps: every minimum (the smallest surface and CoG
/// distances, every located, refined or swept sample and its neighbours), every change of
/// flags or exactness, and otherwise within 2 mm (distances) and 0.5 mm/s (speeds) of the
/// linear interpolation.
std::vector<std::size_t> pair_series_kept(const PairSeries& s);

}  // namespace mast::report
