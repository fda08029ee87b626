#include "mc/runs_table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace mast {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// a field without the CSV's separators
std::string clean(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == ',' ? ';' : ' ';
  return out;
}

}  // namespace

const char* mc_status_name(McStatus s) {
  switch (s) {
    case McStatus::kOk:
      return "ok";
    case McStatus::kCollision:
      return "collision";
    case McStatus::kNumericalFailure:
      return "numerical_failure";
  }
  return "?";
}

RunsLayout runs_layout(const Scenario& sc) {
  RunsLayout l;
  l.draw_names = dispersion_value_names(sc);
  auto nominal = std::make_shared<Scenario>(sc);
  const Simulation sim(nominal);
  for (int b = 0; b < sim.body_count(); ++b) l.body_names.push_back(sim.body_name(b));
  for (const PairState& p : sim.clearance().pairs()) l.pairs.emplace_back(p.a, p.b);
  for (size_t i = 0; i < sc.payloads.size(); ++i)
    if (sc.payloads[i].attachment) l.separating.push_back(static_cast<int>(i) + 1);
  return l;
}

std::string runs_csv_header(const RunsLayout& l) {
  std::string h = "run,seed,status,message,t_end_s,inertia_rejections,other_rejections";
  for (const std::string& n : l.draw_names) h += "," + clean(n);
  h += ",any_geometry,any_constant_spheres,any_growing_spheres,any_flyby";
  for (const auto& [a, b] : l.pairs) {
    const std::string p = clean(l.body_names[static_cast<size_t>(a)] + "/" +
                                l.body_names[static_cast<size_t>(b)]);
    h += "," + p + ".min_surface_m," + p + ".t_min_surface_s," + p + ".flags";
  }
  for (int b : l.separating) {
    const std::string n = clean(l.body_names[static_cast<size_t>(b)]);
    h += "," + n + ".sep_vel_mps," + n + ".tip_off_dps";
  }
  return h;
}

RunRow runs_csv_row(const RunsLayout& l, std::int64_t run, const DrawRecord& draws,
                    const Simulation* sim, McStatus status, const std::string& message) {
  RunRow r;
  r.run = run;
  r.status = status;
  std::string& s = r.line;
  s.reserve(64 + 24 * (l.draw_names.size() + 3 * l.pairs.size() + 2 * l.separating.size()));
  s += std::to_string(run) + "," + std::to_string(draws.seed) + "," + mc_status_name(status) +
       "," + clean(message) + "," + (sim ? num(sim->time_s()) : std::string()) + "," +
       std::to_string(draws.inertia_rejections) + "," + std::to_string(draws.other_rejections);
  // the draws, by name (a run whose draws failed has fewer values)
  for (size_t i = 0; i < l.draw_names.size(); ++i) {
    s += ",";
    if (i < draws.values.size() && draws.values[i].first == l.draw_names[i])
      s += num(draws.values[i].second);
  }
  std::vector<const PairState*> pairs(l.pairs.size(), nullptr);
  if (sim) {
    const auto& ps = sim->clearance().pairs();
    for (size_t i = 0; i < ps.size() && i < pairs.size(); ++i) pairs[i] = &ps[i];
    for (const PairState& p : ps) r.flags |= p.flags;
  }
  for (unsigned bit : {kFlagGeometry, kFlagConstantSpheres, kFlagGrowingSpheres, kFlagFlyby})
    s += sim ? ((r.flags & bit) ? ",1" : ",0") : ",";
  for (const PairState* p : pairs) {
    if (p == nullptr || !p->active) {
      s += ",,,";
      continue;
    }
    s += "," + num(p->min_surface_m) + "," + num(p->t_min_surface_s) + "," +
         std::to_string(p->flags);
  }
  for (int b : l.separating) {
    const SeparationResult* sep = nullptr;
    if (sim)
      for (const SeparationResult& x : sim->separations())
        if (x.body == b) sep = &x;
    if (sep == nullptr) {
      s += ",,";
      continue;
    }
    s += "," + num(sep->rel_vel_eci_mps.norm()) + "," +
         num(sep->rate_rel_body_radps.norm() / kDegToRad);
  }
  return r;
}

RunRow RunSimulator::run(const Scenario& nominal, std::uint64_t campaign_seed, std::int64_t run) {
  const RunsLayout& l = layout_;
  DrawRecord draws;
  std::shared_ptr<Scenario> sc;
  try {
    sc = apply_dispersions(nominal, campaign_seed, run, draws);
  } catch (const std::exception& e) {
    return runs_csv_row(l, run, draws, nullptr, McStatus::kNumericalFailure, e.what());
  }
  // assemble: a new Simulation for the first run, then the same one re-targeted (its ODE world
  // emptied and reused); an assembly that throws leaves no Simulation behind
  try {
    if (sim_) {
      sim_->reset(sc);
    } else {
      SimulationOptions o;
      o.record_joint_loads = false;
      o.record_pair_samples = false;
      sim_ = std::make_unique<Simulation>(sc, o);
    }
  } catch (const std::exception& e) {
    sim_.reset();
    return runs_csv_row(l, run, draws, nullptr, McStatus::kNumericalFailure, e.what());
  }
  try {
    sim_->run_to_end();
  } catch (const std::exception& e) {
    return runs_csv_row(l, run, draws, sim_.get(), McStatus::kNumericalFailure, e.what());
  }
  return runs_csv_row(l, run, draws, sim_.get(),
                      sim_->stopped_by_collision() ? McStatus::kCollision : McStatus::kOk, "");
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  size_t start = 0;
  for (;;) {
    const size_t c = line.find(',', start);
    f.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return f;
}

RunsTable read_runs_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  RunsTable t;
  size_t pos = 0;
  bool header = true;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // a truncated last line
    const std::string line = text.substr(pos, nl - pos);
    auto fields = split_csv_line(line);
    if (header) {
      t.header = std::move(fields);
      header = false;
    } else {
      if (fields.size() != t.header.size()) break;  // a damaged row: keep what is before
      t.rows.push_back(std::move(fields));
      t.lines.push_back(text.substr(pos, nl + 1 - pos));
    }
    pos = nl + 1;
    t.complete_bytes = pos;
  }
  if (header) throw std::runtime_error(path + " has no header line");
  return t;
}

RunsTable read_runs_csv_columns(const std::string& path,
                                const std::function<bool(const std::string&)>& keep) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  RunsTable t;
  std::vector<size_t> cols;
  size_t n_fields = 0;
  std::string line;
  bool header = true;
  std::uint64_t pos = 0;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a truncated last line
    pos += line.size() + 1;
    std::vector<std::string> fields = split_csv_line(line);
    if (header) {
      n_fields = fields.size();
      for (size_t c = 0; c < fields.size(); ++c)
        if (c < 3 || keep(fields[c])) {
          cols.push_back(c);
          t.header.push_back(fields[c]);
        }
      header = false;
    } else {
      if (fields.size() != n_fields) break;  // a damaged row: keep what is before
      std::vector<std::string> row;
      row.reserve(cols.size());
      for (size_t c : cols) row.push_back(std::move(fields[c]));
      t.rows.push_back(std::move(row));
    }
    t.complete_bytes = pos;
  }
  if (header) throw std::runtime_error(path + " has no header line");
  return t;
}

}  // namespace mast
