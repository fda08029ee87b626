#pragma once
// The space of the worst-case search (mast worst): one axis per value the scenario's
// dispersions draw (the runs.csv draw columns), in units of its sigma, bounded by its
// truncation (truncate_sigma, or 3 sigma without one). A point of the space is written as an
// ordinary scenario file: the nominal file's JSON with the values set at their keys (the AOCS
// file inlined, the dispersions dropped), so the search evaluates exactly the text it writes and
// `mast run` of that file reproduces the evaluation.

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/dispersion_spec.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// One axis: value = nominal + sigma z (entries on the same value add up), |z| <= bound.
struct SearchAxis {
  /// The runs.csv name ("body.parameter[.component]", "#entry" for a second entry).
  std::string name;
  int body = 0;
  DispersedParameter parameter = DispersedParameter::kMassKg;
  /// Vector component (0..2) or actuator index; 0 for scalars.
  int component = 0;
  /// The loaded value (deg/s for rates, 0 for the attitude rotation), and 1 sigma, absolute.
  double nominal = 0.0, sigma = 0.0;
  /// The truncation, in sigma: z in [lower, bound], lower = -bound unless the parameter's rule
  /// (a time >= 0, a mass, moment, force, stroke or gain > 0) cuts it.
  double bound = 3.0;
  double lower = -3.0;
  /// The dispersion entry (index in /dispersions).
  size_t entry = 0;
};

class SearchSpace {
 public:
  /// sc: the loaded nominal scenario; text: its file's text; base_dir: the file's directory
  /// (for the AOCS file). Axes of zero sigma are left out. Throws std::runtime_error when a
  /// value cannot be written into the file.
  SearchSpace(std::shared_ptr<const Scenario> sc, const std::string& text, const std::string& base_dir);

  const std::vector<SearchAxis>& axes() const { return axes_; }
  const Scenario& nominal() const { return *sc_; }

  /// The scenario file's text at z (one value per axis, in sigma), with the description given.
  std::string scenario_text(const std::vector<double>& z, const std::string& description) const;
  /// The drawn value of each axis at z (nominal + sigma z, before summing entries).
  std::vector<double> axis_values(const std::vector<double>& z) const;
  /// The axes of the named bodies (indices, in order); empty when none matches.
  std::vector<size_t> axes_of(const std::vector<std::string>& bodies) const;
  /// The point of a campaign run: z of each axis from its drawn value (by runs.csv name; a
  /// missing name gives 0, a value drawn by two entries is given to the first), within bounds.
  std::vector<double> z_of(const std::map<std::string, double>& drawn) const;

 private:
  std::shared_ptr<const Scenario> sc_;
  nlohmann::ordered_json doc_;
  std::vector<SearchAxis> axes_;
};

}  // namespace mast
