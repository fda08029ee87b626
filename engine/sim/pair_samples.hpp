#pragma once
// The clearance monitor's own samples of a pair, kept around its events (every local minimum
// of the surface distance below the report distance, every flag rise, the refined minima):
// pairs.csv has the pairs at the output rate; these are every check the monitor made in
// +-kPairSampleWindowS of each event, so a close approach is seen at the rate it was judged.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mast {

/// What produced a sample.
enum class PairSampleKind : std::uint8_t {
  /// A check of the pair at a step's end.
  kCheck = 0,
  /// A local minimum located between the checks (the parabola of sim/reapproach.hpp).
  kLocated = 1,
  /// A fly-by refinement's minimum (the two bodies re-simulated at collision/refine_dt_s).
  kRefined = 2,
  /// The swept test's contact between two checks.
  kSwept = 3,
};
/// "check", "located", "refined", "swept".
const char* pair_sample_kind_name(PairSampleKind k);

/// One sample of a pair.
struct PairSample {
  double t_s = 0.0;
  /// Surface distance, m: exact (GJK) when exact, else the bounding spheres' gap.
  double surface_m = 0.0;
  /// CoG distance, m, relative speed of the CoGs and range rate, m/s (NaN for a located
  /// minimum, which has only its distance).
  double cog_m = 0.0;
  double rel_speed_mps = 0.0;
  double range_rate_mps = 0.0;
  /// The pair's CollisionFlag bits raised up to this sample.
  unsigned flags = 0;
  bool exact = false;
  PairSampleKind kind = PairSampleKind::kCheck;
};

/// Half-width of the window kept around each event, s.
constexpr double kPairSampleWindowS = 60.0;
/// Samples held per pair for a window that opens later (the last kPairSampleWindowS): a pair
/// checked more often than this in a window loses the oldest of its history.
constexpr std::size_t kMaxPairSamplesRecent = 2048;
/// Samples kept per window: a window that would hold more keeps every second one (never the
/// samples nearest its events, its minimum or a change of flags) and goes on at half the rate.
constexpr std::size_t kMaxPairSamplesPerWindow = 1024;
/// Windows kept per pair: beyond it, the window with the largest minimum is dropped (never the
/// one in progress).
constexpr std::size_t kMaxPairSampleWindows = 16;

/// The samples of one pair, kept in windows of +-kPairSampleWindowS about its events, and the
/// smallest surface distance fed with the checks just before and after it (wherever it lies:
/// a pair receding from its first check has its minimum there, and no local minimum). Memory
/// per pair is bounded by kMaxPairSamplesRecent + kMaxPairSampleWindows *
/// kMaxPairSamplesPerWindow + 3 samples (48 bytes each).
class PairSampleLog {
 public:
  /// Feeds a sample: in time order, but for a located, refined or swept sample, which may lie
  /// between the last checks.
  void add(const PairSample& s);
  /// An event at t_s: the samples within +-kPairSampleWindowS of it are kept.
  void mark(double t_s);
  /// The kept samples, in time order.
  std::vector<PairSample> kept() const;
  /// Some window was thinned or dropped, or lost history to kMaxPairSamplesRecent.
  bool thinned() const { return thinned_; }
  bool empty() const { return !have_min_; }

 private:
  struct Window {
    double from_s = 0.0, to_s = 0.0;
    std::vector<PairSample> samples;
    /// Event times (never thinned around), the smallest surface distance kept.
    std::vector<double> events_s;
    double min_m = 1e300;
    /// Keep one sample in `stride` of the checks added (doubled at each thinning).
    std::size_t stride = 1, skipped = 0;
  };
  void commit(const PairSample& s);
  void thin(Window& w);
  // the recent samples in time order: a vector read from head (popped at the front by moving
  // head on, the popped part dropped once it is half the vector), which costs nothing until the
  // first sample (a run holds one log per monitored pair: a deque allocated ~600 bytes each)
  struct Recent {
    std::vector<PairSample> v;
    std::size_t head = 0;
    bool empty() const { return head == v.size(); }
    std::size_t size() const { return v.size() - head; }
    const PairSample& front() const { return v[head]; }
    const PairSample& back() const { return v.back(); }
    std::vector<PairSample>::const_iterator begin() const {
      return v.begin() + static_cast<std::ptrdiff_t>(head);
    }
    std::vector<PairSample>::const_iterator end() const { return v.end(); }
    void pop_front();
    void insert_sorted(const PairSample& s);
  };
  Recent recent_;
  std::vector<Window> windows_;
  bool thinned_ = false;
  // the newest sample dropped from the history by kMaxPairSamplesRecent, s
  double cut_until_s_ = -1e300;
  // the smallest surface distance fed, the checks before and after it
  PairSample min_, min_prev_, min_next_;
  bool have_min_ = false, have_prev_ = false, have_next_ = false;
};

}  // namespace mast
