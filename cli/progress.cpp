#include "progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

namespace mast::cli {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// a runs.csv line split at commas (its fields are written without commas or quotes)
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f(1);
  for (char c : line) {
    if (c == ',')
      f.emplace_back();
    else if (c != '\n' && c != '\r')
      f.back() += c;
  }
  return f;
}

int terminal_columns(std::FILE* out) {
  winsize ws{};
  if (ioctl(fileno(out), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20) return ws.ws_col;
  return 80;
}

}  // namespace

std::string format_duration(double s) {
  char buf[32];
  if (!(s >= 0.0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string format_progress_line(const ProgressState& s, int width) {
  const double rate = s.elapsed_s > 0.0 ? double(s.ran_now) / s.elapsed_s : 0.0;
  const double eta = rate > 0.0 ? double(s.total - s.done) / rate : -1.0;
  const double frac = s.total > 0 ? std::clamp(double(s.done) / double(s.total), 0.0, 1.0) : 0.0;
  char text[320];
  char worst[64] = "worst clearance -";
  if (s.worst_run >= 0 && std::isfinite(s.worst_clearance_m))
    std::snprintf(worst, sizeof worst, "worst clearance %.4g m (run %lld)", s.worst_clearance_m,
                  static_cast<long long>(s.worst_run));
  std::snprintf(text, sizeof text,
                " %lld/%lld %3.0f%% %.2f runs/s elapsed %s ETA %s collisions %lld "
                "req. failures %lld failed %lld %s",
                static_cast<long long>(s.done), static_cast<long long>(s.total), 100.0 * frac, rate,
                format_duration(s.elapsed_s).c_str(), format_duration(eta).c_str(),
                static_cast<long long>(s.collisions),
                static_cast<long long>(s.requirement_failures), static_cast<long long>(s.failures),
                worst);
  const bool compact = static_cast<int>(std::strlen(text)) + 12 > width;
  if (compact) {
    // a narrow terminal: the same figures, shorter words
    if (s.worst_run >= 0 && std::isfinite(s.worst_clearance_m))
      std::snprintf(worst, sizeof worst, "worst %.3g m@%lld", s.worst_clearance_m,
                    static_cast<long long>(s.worst_run));
    else
      std::snprintf(worst, sizeof worst, "worst -");
    std::snprintf(text, sizeof text, " %lld/%lld %.1f/s %s ETA %s coll %lld req %lld fail %lld %s",
                  static_cast<long long>(s.done), static_cast<long long>(s.total), rate,
                  format_duration(s.elapsed_s).c_str(), format_duration(eta).c_str(),
                  static_cast<long long>(s.collisions),
                  static_cast<long long>(s.requirement_failures),
                  static_cast<long long>(s.failures), worst);
  }
  const std::string t = text;
  const int bar = std::max(compact ? 4 : 10, width - static_cast<int>(t.size()) - 2);
  const int filled = static_cast<int>(std::floor(frac * bar + 1e-9));
  std::string line = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(bar - filled), '.') + "]" + t;
  if (static_cast<int>(line.size()) > width && width > 0)
    line.resize(static_cast<std::size_t>(width));
  return line;
}

RowVerdict check_row(const std::vector<std::string>& header, const std::vector<std::string>& row,
                     const RequirementsSpec& req) {
  RowVerdict v{std::numeric_limits<double>::infinity(), false};
  for (std::size_t c = 0; c < header.size() && c < row.size(); ++c) {
    if (row[c].empty()) continue;
    char* end = nullptr;
    const double x = std::strtod(row[c].c_str(), &end);
    if (end == row[c].c_str()) continue;
    const std::string& h = header[c];
    if (ends_with(h, ".min_surface_m")) {
      v.min_clearance_m = std::min(v.min_clearance_m, x);
      if (req.min_clearance_m && x < *req.min_clearance_m) v.requirement_failed = true;
    } else if (ends_with(h, ".sep_vel_mps")) {
      if (req.min_separation_velocity_mps && x < *req.min_separation_velocity_mps)
        v.requirement_failed = true;
    } else if (ends_with(h, ".tip_off_dps")) {
      if (req.max_tip_off_rate_dps && x > *req.max_tip_off_rate_dps) v.requirement_failed = true;
    }
  }
  return v;
}

ProgressBar::ProgressBar(const Scenario& sc, const std::string& runs_csv_path, std::FILE* out,
                         bool enabled, bool terminal)
    : req_(sc.requirements),
      runs_path_(runs_csv_path),
      out_(out),
      enabled_(enabled),
      active_(enabled && terminal),
      t0_s_(now_s()) {
  state_.worst_clearance_m = std::numeric_limits<double>::infinity();
}

void ProgressBar::update(const CampaignProgress& p) {
  if (!enabled_) return;
  if (!started_) {
    started_ = true;
    const std::string r = resume_line(p.done - p.ran_now, p.total);
    if (!r.empty()) std::fprintf(out_, "%s\n", r.c_str());
  }
  if (!active_) return;
  // the rows written since the last call (runs.csv is flushed before each progress call)
  std::ifstream in(runs_path_, std::ios::binary);
  in.seekg(offset_);
  std::string line;
  while (std::getline(in, line) && !in.eof()) {
    offset_ += static_cast<std::streamoff>(line.size() + 1);
    if (header_.empty()) {
      header_ = split(line);
      continue;
    }
    const std::vector<std::string> row = split(line);
    const RowVerdict v = check_row(header_, row, req_);
    if (v.requirement_failed) ++state_.requirement_failures;
    if (v.min_clearance_m < state_.worst_clearance_m) {
      state_.worst_clearance_m = v.min_clearance_m;
      state_.worst_run = row.empty() ? -1 : std::atoll(row[0].c_str());
    }
  }
  state_.done = p.done;
  state_.total = p.total;
  state_.ran_now = p.ran_now;
  state_.collisions = p.collisions;
  state_.failures = p.failures;
  const double t = now_s();
  state_.elapsed_s = t - t0_s_;
  if (p.done < p.total && last_draw_s_ >= 0.0 && t - last_draw_s_ < 0.1) return;
  last_draw_s_ = t;
  std::fprintf(out_, "\r%s\x1b[K",
               format_progress_line(state_, terminal_columns(out_) - 1).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (active_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

std::string resume_line(std::int64_t kept, std::int64_t total) {
  if (kept <= 0) return "";
  return "mast mc: resuming from " + std::to_string(kept) + " of " + std::to_string(total) +
         " runs";
}

}  // namespace mast::cli
