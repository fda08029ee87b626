#include "output/pair_samples_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace mast {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// the shortest text that reads back to v exactly
void put_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// a field; empty for NaN (a located minimum's CoG distance)
void put(std::string& out, double v) {
  out += ',';
  if (!std::isnan(v)) put_number(out, v);
}

}  // namespace

const char* const kPairSamplesCsvHeader =
    "t_s,body_a,body_b,kind,surface_distance_m,surface_exact,cog_distance_m,relative_speed_mps,"
    "range_rate_mps,flags\n";

std::string pair_samples_csv(const Simulation& sim) {
  std::string out = kPairSamplesCsvHeader;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active || p.samples.empty()) continue;
    const std::string names =
        csv_field(sim.body_name(p.a)) + ',' + csv_field(sim.body_name(p.b)) + ',';
    for (const PairSample& s : p.samples.kept()) {
      put_number(out, s.t_s);
      out += ',' + names + pair_sample_kind_name(s.kind);
      put(out, s.surface_m);
      out += s.exact ? ",1" : ",0";
      put(out, s.cog_m);
      put(out, s.rel_speed_mps);
      put(out, s.range_rate_mps);
      out += ',' + std::to_string(s.flags) + '\n';
    }
  }
  return out;
}

}  // namespace mast
