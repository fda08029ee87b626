// The progress line of mast mc (cli/progress.cpp): bar proportional to the runs done, the
// figures it shows, the width it keeps; a runs.csv row checked against the requirements. The
// terminal behaviour (drawn on a pty, quiet on a pipe, the resume line) is
// test/cli/progress_pty.py.

#include "../../cli/progress.hpp"

#include <doctest/doctest.h>

#include <limits>

using namespace mast;
using namespace mast::cli;

TEST_CASE("progress line: bar, counts, rate, elapsed, ETA, failures, worst clearance") {
  ProgressState s;
  s.done = 50;
  s.total = 200;
  s.ran_now = 22;  // 28 kept from before a resume
  s.elapsed_s = 20.0;
  s.collisions = 1;
  s.requirement_failures = 3;
  s.failures = 0;
  s.worst_clearance_m = 0.41234;
  s.worst_run = 17;
  const std::string l = format_progress_line(s, 140);
  CHECK(l.size() <= 140);
  CHECK(l.find(" 50/200  25% 1.10 runs/s elapsed 20s ETA 2m16s collisions 1 req. failures 3 "
               "failed 0 worst clearance 0.4123 m (run 17)") != std::string::npos);
  const auto open = l.find('['), close = l.find(']');
  REQUIRE(close != std::string::npos);
  const std::string bar = l.substr(open + 1, close - open - 1);
  const auto filled = std::count(bar.begin(), bar.end(), '#');
  CHECK(static_cast<double>(filled) ==
        doctest::Approx(static_cast<double>(bar.size()) * 0.25).epsilon(0.1));
  CHECK(l.size() == 140);  // the bar takes the rest of the width
  // a narrow terminal: at least 10 columns of bar, then cut
  CHECK(format_progress_line(s, 40).size() == 40);
  s.worst_run = -1;
  s.worst_clearance_m = std::numeric_limits<double>::infinity();
  s.done = s.total;
  CHECK(format_progress_line(s, 200).find("100%") != std::string::npos);
  CHECK(format_progress_line(s, 200).find("worst clearance -") != std::string::npos);
}

TEST_CASE("durations") {
  CHECK(format_duration(4.4) == "4s");
  CHECK(format_duration(202.0) == "3m22s");
  CHECK(format_duration(3900.0) == "1h05m");
  CHECK(format_duration(-1.0) == "?");
}

TEST_CASE("a runs.csv row against the requirements") {
  const std::vector<std::string> h = {"run",           "seed",
                                      "status",        "a/b.min_surface_m",
                                      "a/b.flags",     "c/d.min_surface_m",
                                      "b.sep_vel_mps", "b.tip_off_dps"};
  RequirementsSpec req;
  auto v = check_row(h, {"3", "9", "ok", "0.8", "0", "0.35", "0.5", "2.0"}, req);
  CHECK(v.min_clearance_m == 0.35);
  CHECK_FALSE(v.requirement_failed);  // none set
  req.min_clearance_m = 0.3;
  req.min_separation_velocity_mps = 0.4;
  req.max_tip_off_rate_dps = 3.0;
  CHECK_FALSE(
      check_row(h, {"3", "9", "ok", "0.8", "0", "0.35", "0.5", "2.0"}, req).requirement_failed);
  CHECK(check_row(h, {"3", "9", "ok", "0.8", "0", "0.25", "0.5", "2.0"}, req).requirement_failed);
  CHECK(check_row(h, {"3", "9", "ok", "0.8", "0", "0.35", "0.3", "2.0"}, req).requirement_failed);
  CHECK(check_row(h, {"3", "9", "ok", "0.8", "0", "0.35", "0.5", "3.5"}, req).requirement_failed);
  // an empty field (a pair not monitored in that run) is skipped
  CHECK(check_row(h, {"3", "9", "ok", "", "", "0.35", "0.5", "2.0"}, req).min_clearance_m == 0.35);
  CHECK(resume_line(28, 200) == "mast mc: resuming from 28 of 200 runs");
  CHECK(resume_line(0, 200).empty());
}
