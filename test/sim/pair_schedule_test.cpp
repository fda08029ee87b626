// The pairs' calendar: which pairs an update checks (due times, kicks, the pairs skipped in
// their zones at output times).

#include "sim/pair_schedule.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <vector>

using namespace mast;

TEST_CASE("pair indices follow the monitor's order (a < b, a major)") {
  PairSchedule s;
  s.reset(5);
  int k = 0;
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) CHECK(s.pair_index(a, b) == k++);
  CHECK(k == 10);
}

TEST_CASE("due pairs: every pair at the start, then only those due, kicked or near") {
  PairSchedule s;
  s.reset(4);  // 6 pairs
  std::vector<Vec3> pos(4, Vec3::Zero()), vel(4, Vec3::Zero());
  std::vector<char> free(4, 1);
  std::vector<int> due;
  s.collect_due(0.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0, 1, 2, 3, 4, 5});
  // pair 0 near (next update), pair 1 at 5 s, pair 2 at 10 s (in its zone), the rest at 100 s
  s.schedule(0, 0.0, 0.0, false);
  s.schedule(1, 0.0, 5.0, false);
  s.schedule(2, 0.0, 10.0, true);
  for (int p = 3; p < 6; ++p) s.schedule(p, 0.0, 100.0, false);
  s.collect_due(1.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0});
  s.schedule(0, 1.0, 1.0, false);
  // an output time brings the pair skipped in its zone
  s.collect_due(2.0, pos, vel, free, true, due);
  CHECK(due == std::vector<int>{0, 2});
  s.schedule(0, 2.0, 2.0, false);
  s.schedule(2, 2.0, 10.0, false);
  // pair 1's time has come
  s.collect_due(5.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0, 1});
  s.schedule(0, 5.0, 5.0, false);
  s.schedule(1, 5.0, 50.0, false);
  // rescheduled pair 2 (10 s again): one entry is stale, the pair is due once
  s.collect_due(10.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0, 2});
  s.schedule(0, 10.0, 10.0, false);
  s.schedule(2, 10.0, 100.0, false);
  // body 3's velocity leaves its slack (0.01 m/s without gravity): its pairs (0,3), (1,3),
  // (2,3) are pairs 2, 4, 5
  const long long kicks = s.kicks();
  vel[3] = Vec3(0.02, 0, 0);
  s.collect_due(11.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0, 2, 4, 5});
  CHECK(s.kicks() == kicks + 1);
  // within the slack of its new reference: no kick
  vel[3] = Vec3(0.025, 0, 0);
  s.schedule(0, 11.0, 11.0, false);
  s.collect_due(12.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{0});
  CHECK(s.kicks() == kicks + 1);
}

TEST_CASE("a body that becomes free brings its pairs; the slack grows with the distance") {
  PairSchedule s;
  s.reset(3);
  std::vector<Vec3> pos(3, Vec3::Zero()), vel(3, Vec3::Zero());
  std::vector<char> free = {1, 0, 0};
  std::vector<int> due;
  s.set_tidal_rate(3.0e-6);
  pos[2] = Vec3(1000.0, 0.0, 0.0);
  s.collect_due(0.0, pos, vel, free, false, due);
  CHECK(s.slack_mps(0) == doctest::Approx(PairSchedule::kSlackMin_mps));
  CHECK(s.slack_mps(2) ==
        doctest::Approx(PairSchedule::kSlackMin_mps + 3.0e-6 * 1000.0 * PairSchedule::kSlackHorizon_s));
  for (int p = 0; p < 3; ++p) s.schedule(p, 0.0, 1000.0, false);
  free[2] = 1;
  s.collect_due(1.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{1, 2});  // (0,2) and (1,2)
}

TEST_CASE("the far pairs' heap: rescheduled in place, due exactly when their latest time has come") {
  // random reschedules (earlier, later, near, far again) against a plain list of each pair's
  // latest due time: every update brings exactly the pairs whose latest far time has come
  // (and the near ones), however often a pair was moved before
  const int n = 12, pairs = n * (n - 1) / 2;
  PairSchedule s;
  s.reset(n);
  std::vector<Vec3> pos(n, Vec3::Zero()), vel(n, Vec3::Zero());
  std::vector<char> free(n, 1);
  std::vector<int> due;
  s.collect_due(0.0, pos, vel, free, false, due);
  REQUIRE(static_cast<int>(due.size()) == pairs);
  // model: each pair's due time (+inf: not scheduled; t: near, due at the next update)
  std::vector<double> next(static_cast<size_t>(pairs), 0.0);
  std::vector<bool> near(static_cast<size_t>(pairs), false);
  unsigned seed = 12345u;
  auto rnd = [&seed]() {
    seed = seed * 1103515245u + 12345u;
    return static_cast<double>((seed >> 8) & 0xffff) / 65536.0;
  };
  for (int p = 0; p < pairs; ++p) {
    next[static_cast<size_t>(p)] = 1.0 + 20.0 * rnd();
    s.schedule(p, 0.0, next[static_cast<size_t>(p)], false);
  }
  long long compared = 0;
  for (int u = 1; u <= 400; ++u) {
    const double t = 0.25 * u;
    s.collect_due(t, pos, vel, free, false, due);
    std::vector<int> expect;
    for (int p = 0; p < pairs; ++p)
      if (near[static_cast<size_t>(p)] || next[static_cast<size_t>(p)] <= t) expect.push_back(p);
    REQUIRE(due == expect);
    compared += static_cast<long long>(expect.size());
    // the due pairs are checked and rescheduled; a few others are moved before their time
    std::vector<int> moved = due;
    for (int k = 0; k < 6; ++k) moved.push_back(static_cast<int>(rnd() * pairs) % pairs);
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    for (int p : moved) {
      const double r = rnd();
      const size_t i = static_cast<size_t>(p);
      near[i] = r < 0.2;
      next[i] = near[i] ? t : t + 0.1 + 15.0 * rnd();
      s.schedule(p, t, next[i], false);
    }
  }
  CHECK(compared > 1000);
}

TEST_CASE("the earliest check due: before the first update, near pairs, far ones, none") {
  // (the run steps to the first grid time at or after it when every body is moved by gravity
  // alone: -infinity means the next update, +infinity that nothing is scheduled)
  PairSchedule s;
  s.reset(4);  // 6 pairs
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(s.next_due_s() == -inf);
  std::vector<Vec3> pos(4, Vec3::Zero()), vel(4, Vec3::Zero());
  std::vector<char> free(4, PairSchedule::kDriftFree);
  std::vector<int> due;
  s.collect_due(0.0, pos, vel, free, false, due);
  REQUIRE(due.size() == 6);
  // nothing scheduled yet (the pairs due were not rescheduled): none due
  CHECK(s.next_due_s() == inf);
  for (int p = 0; p < 6; ++p) s.schedule(p, 0.0, 30.0 + p, false);
  CHECK(s.next_due_s() == 30.0);
  // a near pair: the next update
  s.schedule(4, 0.0, 0.0, false);
  CHECK(s.next_due_s() == -inf);
  s.collect_due(1.0, pos, vel, free, false, due);
  CHECK(due == std::vector<int>{4});
  s.schedule(4, 1.0, 50.0, false);
  CHECK(s.next_due_s() == 30.0);
  // bodies moved by gravity alone are never kicked for their velocity: a large one changes
  // nothing
  for (Vec3& v : vel) v = Vec3(100.0, 0.0, 0.0);
  s.collect_due(2.0, pos, vel, free, false, due);
  CHECK(due.empty());
  CHECK(s.kicks() == 4);
  // a re-centred frame (restart) brings every pair at the next update
  s.restart();
  CHECK(s.next_due_s() == -inf);
  s.collect_due(3.0, pos, vel, free, false, due);
  CHECK(due.size() == 6);
}
