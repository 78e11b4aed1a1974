#include "pds_sweep/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "pds_common/angles.hpp"
#include "pds_aero/confluence_moment.hpp"
#include "pds_sweep/result_table.hpp"
#include "pds_sweep/sweep_runner.hpp"

namespace pds::sweep {

namespace {
using nlohmann::json;
constexpr std::size_t kMaxSlices = 200;
constexpr std::size_t kMaxReasons = 10;
// A run whose parafoil alpha still varies by more than this over the settling window has not settled:
// its trim is the window's mean, reported but counted apart.
constexpr double kUnsettledSpread_deg = 2.0;


struct Run {
  const RunResult* result;
  RunSpec spec;
  std::string outcome;
};

json stats(std::vector<double> v, const std::vector<long>& runs) {
  if (v.empty()) return nullptr;
  double sum = 0.0;
  std::size_t arg = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (v[i] > v[arg]) arg = i;
  }
  return {{"n", v.size()},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", v[arg]},
          {"max_run", runs[arg]},
          {"mean", sum / static_cast<double>(v.size())},
          {"p05", percentile(v, 5)},
          {"p50", percentile(v, 50)},
          {"p95", percentile(v, 95)}};
}

json counts(const std::vector<const Run*>& runs) {
  std::map<std::string, long> c{{"low", 0}, {"high", 0}, {"diverged", 0}, {"invalid", 0}};
  long unsettled = 0;
  for (const Run* r : runs) {
    ++c[r->outcome];
    unsettled += r->result->status == RunStatus::kOk && r->result->alpha_spread_deg > kUnsettledSpread_deg;
  }
  json j = c;
  j["total"] = runs.size();
  j["unsettled"] = unsettled;  // ok runs whose alpha still swings more than kUnsettledSpread_deg at the end
  return j;
}

// The quantities whose envelopes are reported, by column name.
const std::vector<std::pair<const char*, double RunResult::*>>& loadQuantities() {
  static const std::vector<std::pair<const char*, double RunResult::*>> q{
      {"peak_line_load_n", &RunResult::peak_line_load_n},
      {"peak_line_load_stage1_n", &RunResult::peak_line_load_stage1_n},
      {"line_slack_s", &RunResult::line_slack_s},
      {"peak_q_area_n", &RunResult::peak_q_area_n},
      {"peak_vehicle_accel_mps2", &RunResult::peak_vehicle_accel_mps2},
      {"peak_load_factor_g", &RunResult::peak_load_factor_g}};
  return q;
}

json envelope(const std::vector<const Run*>& runs) {
  json j = json::object();
  for (const auto& [name, member] : loadQuantities()) {
    std::vector<double> v;
    std::vector<long> idx;
    for (const Run* r : runs)
      if (r->result->status == RunStatus::kOk && std::isfinite(r->result->*member)) {
        v.push_back(r->result->*member);
        idx.push_back(r->result->index);
      }
    j[name] = stats(v, idx);
  }
  return j;
}

json neighbour(const std::vector<std::pair<double, std::string>>& line, std::ptrdiff_t i) {
  if (i < 0 || i >= static_cast<std::ptrdiff_t>(line.size())) return nullptr;
  const auto& p = line[static_cast<std::size_t>(i)];
  return {{"value", p.first}, {"outcome", p.second}};
}

// Along one line of the grid (values ascending, with the outcome at each): the maximal runs of
// low-trim values, each with the grid values just outside it.
json lowIntervals(const std::vector<std::pair<double, std::string>>& line, const std::string& low = "low") {
  json out = json::array();
  for (std::size_t i = 0; i < line.size();) {
    if (line[i].second != low) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < line.size() && line[j + 1].second == low) ++j;
    out.push_back({{"from", line[i].first},
                   {"to", line[j].first},
                   {"points", j - i + 1},
                   {"below", neighbour(line, static_cast<std::ptrdiff_t>(i) - 1)},
                   {"above", neighbour(line, static_cast<std::ptrdiff_t>(j) + 1)}});
    i = j + 1;
  }
  return out;
}

json widest(const json& intervals) {
  json best = nullptr;
  for (const json& iv : intervals)
    if (best.is_null() || iv["to"].get<double>() - iv["from"].get<double>() > best["to"].get<double>() - best["from"].get<double>())
      best = iv;
  return best;
}

json transitions(const std::vector<std::pair<double, std::string>>& line) {
  json out = json::array();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    if (line[i].second != line[i + 1].second)
      out.push_back({{"between", {line[i].first, line[i + 1].first}}, {"outcomes", {line[i].second, line[i + 1].second}}});
  return out;
}

json gridAxes(const Study& study, const std::vector<const Run*>& runs) {
  json axes = json::array();
  const std::size_t n_axes = study.grid.size();
  for (std::size_t a = 0; a < n_axes; ++a) {
    // Slice by the values of the other axes.
    std::map<std::vector<double>, std::vector<std::pair<double, std::string>>> slices;
    for (const Run* r : runs) {
      std::vector<double> key;
      for (std::size_t b = 0; b < n_axes; ++b)
        if (b != a) key.push_back(r->spec.values[b]);
      slices[key].emplace_back(r->spec.values[a], r->outcome);
    }
    // A value is acceptable when every slice that flew trims low there.
    std::map<double, std::set<std::string>> seen;
    for (auto& [key, line] : slices) {
      std::stable_sort(line.begin(), line.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [v, o] : line)
        if (o != "invalid") seen[v].insert(o);  // no flight: says nothing about this value
    }
    std::map<double, std::string> everywhere;
    for (const auto& [v, outcomes] : seen)
      everywhere[v] = outcomes.size() == 1 ? *outcomes.begin() : outcomes.count("low") ? "low in part" : "not low";
    const std::vector<std::pair<double, std::string>> marginal(everywhere.begin(), everywhere.end());
    const json intervals = lowIntervals(marginal);
    json axis = {{"parameter", study.grid[a].path.text()},
                 {"values", study.grid[a].values},
                 {"low_everywhere", intervals},
                 {"acceptable_range", widest(intervals)},
                 {"transitions", n_axes == 1 ? transitions(marginal) : json::array()}};
    if (n_axes > 1 && slices.size() <= kMaxSlices) {
      json js = json::array();
      for (const auto& [key, line] : slices) {
        json fixed = json::object();
        std::size_t k = 0;
        for (std::size_t b = 0; b < n_axes; ++b)
          if (b != a) fixed[study.grid[b].path.text()] = key[k++];
        const json iv = lowIntervals(line);
        js.push_back({{"fixed", fixed}, {"low_intervals", iv}, {"acceptable_range", widest(iv)}, {"transitions", transitions(line)}});
      }
      axis["slices"] = js;
    }
    axes.push_back(axis);
  }
  return axes;
}

// Where the scenario itself sits on the grid (for a drop's own model file: where the drop sits):
// its own value of every axis, the outcome at the grid point nearest it, and along each axis
// through that point the nearest change of outcome each way (invalid runs skipped), its
// boundary taken halfway between the two grid values. Null when an axis has no scenario value.
json scenarioPoint(const Study& study, const dynamics::Scenario& sc, const std::vector<const Run*>& runs) {
  const std::size_t n = study.grid.size();
  std::vector<double> own(n), nearest(n);
  json values = json::object(), nearest_values = json::object();
  bool inside = true;
  for (std::size_t a = 0; a < n; ++a) {
    const std::optional<double> v = study.grid[a].path.valueIn(sc);
    if (!v) return nullptr;
    const std::vector<double>& g = study.grid[a].values;
    own[a] = *v;
    nearest[a] = *std::min_element(g.begin(), g.end(), [&](double x, double y) { return std::abs(x - *v) < std::abs(y - *v); });
    inside = inside && *v >= *std::min_element(g.begin(), g.end()) && *v <= *std::max_element(g.begin(), g.end());
    values[study.grid[a].path.text()] = *v;
    nearest_values[study.grid[a].path.text()] = nearest[a];
  }
  std::map<std::vector<double>, std::string> outcome_at;
  for (const Run* r : runs) outcome_at[r->spec.values] = r->outcome;
  const auto here = outcome_at.find(nearest);
  if (here == outcome_at.end()) return nullptr;
  json boundaries = json::object();
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<double> line = study.grid[a].values;
    std::sort(line.begin(), line.end());
    const auto start = static_cast<std::ptrdiff_t>(std::find(line.begin(), line.end(), nearest[a]) - line.begin());
    json each_way = json::object();
    for (const int step : {-1, +1}) {
      json found = nullptr;
      std::vector<double> point = nearest;
      double last_same = nearest[a];
      for (std::ptrdiff_t i = start + step; i >= 0 && i < static_cast<std::ptrdiff_t>(line.size()); i += step) {
        point[a] = line[static_cast<std::size_t>(i)];
        const auto o = outcome_at.find(point);
        if (o == outcome_at.end() || o->second == "invalid") continue;
        if (o->second == here->second) {
          last_same = point[a];
          continue;
        }
        const double boundary = 0.5 * (last_same + point[a]);
        found = {{"between", {last_same, point[a]}}, {"boundary", boundary}, {"outcome", o->second},
                 {"distance", std::abs(boundary - own[a])}};
        break;
      }
      each_way[step < 0 ? "below" : "above"] = found;
    }
    boundaries[study.grid[a].path.text()] = each_way;
  }
  return {{"values", values},
          {"inside_grid", inside},
          {"nearest_point", nearest_values},
          {"outcome", here->second},
          {"boundaries", boundaries}};
}

json monteCarlo(const Study& study, const std::vector<const Run*>& runs) {
  long ok = 0, low = 0;
  for (const Run* r : runs) {
    ok += r->result->status == RunStatus::kOk;
    low += r->outcome == "low";
  }
  json j = {{"samples", runs.size()}, {"ok", ok}, {"low", low}};
  if (ok > 0) {
    // Wilson score interval, 95 % (Wilson 1927).
    const double n = static_cast<double>(ok), p = static_cast<double>(low) / n, z = 1.959963984540054;
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
    j["p_low"] = p;
    j["p_low_wilson95"] = {centre - half, centre + half};
  }
  json params = json::object();
  const auto& disp = study.monte_carlo->parameters;
  for (std::size_t k = 0; k < disp.size(); ++k) {
    json by = json::object();
    for (const std::string o : {"low", "high"}) {
      std::vector<double> v;
      std::vector<long> idx;
      for (const Run* r : runs)
        if (r->outcome == o) {
          v.push_back(r->spec.values[k]);
          idx.push_back(r->result->index);
        }
      by[o] = stats(v, idx);
    }
    by["distribution"] = disp[k].distribution.describe();
    params[disp[k].path.text()] = by;
  }
  j["parameters"] = params;
  return j;
}

// Separate against combined, point by point, for one peak quantity.
json pairedPeaks(const std::vector<Run>& all, double RunResult::*member) {
  std::vector<double> ratio, increase;
  std::vector<long> idx;
  long higher = 0;
  for (std::size_t i = 0; i + 1 < all.size(); i += 2) {
    const RunResult& a = *all[i].result;
    const RunResult& b = *all[i + 1].result;
    if (a.status != RunStatus::kOk || b.status != RunStatus::kOk) continue;
    ratio.push_back(b.*member / a.*member);
    increase.push_back(b.*member - a.*member);
    idx.push_back(b.index);
    higher += b.*member > a.*member;
  }
  return {{"points", ratio.size()},
          {"points_combined_higher", higher},
          {"ratio_combined_over_base", stats(ratio, idx)},
          {"increase", stats(increase, idx)}};
}

json combinedComparison(const Study& study, const std::vector<Run>& all) {
  std::map<std::string, long> crosstab;
  for (std::size_t i = 0; i + 1 < all.size(); i += 2) ++crosstab[all[i].outcome + " -> " + all[i + 1].outcome];
  std::string stages;
  for (int k : study.compare_combined) stages += (stages.empty() ? "" : ", ") + std::to_string(k);
  json peaks = json::object();
  for (const auto& [name, member] : loadQuantities()) peaks[name] = pairedPeaks(all, member);
  return {{"combined_stages", study.compare_combined},
          {"description", "each point run as the scenario has it (base) and with stage(s) " + stages +
                              " combined with the next (combined)"},
          {"outcomes_base_to_combined", crosstab},
          {"peaks", peaks}};
}

json reasons(const std::vector<Run>& all, RunStatus status) {
  json out = json::array();
  for (const Run& r : all)
    if (r.result->status == status && out.size() < kMaxReasons) out.push_back({{"run", r.result->index}, {"reason", r.result->reason}});
  return out;
}
}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p / 100.0;  // Hyndman & Fan (1996) type 7
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

json sweepSummary(const Study& study, const dynamics::Scenario& sc, const std::vector<RunResult>& results) {
  std::vector<Run> all;
  all.reserve(results.size());
  for (const RunResult& r : results) all.push_back({&r, runSpec(study, r.index), outcome(r)});
  json j;
  j["format"] = "pds-sweep-summary/1";
  j["study"] = study.name;
  j["study_file"] = study.source;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.source;
  j["kind"] = study.isGrid() ? "grid" : "monte_carlo";
  j["runs"] = results.size();
  j["points"] = study.pointCount();
  j["parameters"] = study.parameterNames();
  json labels = json::object();
  for (const std::string& p : study.parameterNames()) labels[p] = parameterLabel(p);
  j["parameter_labels"] = labels;
  j["duration_s"] = study.duration_s.value_or(sc.duration_s);
  j["trim_split_alpha_deg"] = sc.trim_split_alpha_rad * kRadToDeg;
  json trims = json::array();
  const aero::CanopyGeometry geometry{sc.parafoil.line_length_m, sc.parafoil.chord_m, sc.parafoil.rigging_angle_rad};
  for (const aero::Trim& t : aero::findTrims(sc.aero, geometry, sc.trim_search_lo_rad, sc.trim_search_hi_rad))
    trims.push_back({{"alpha_deg", t.alpha_rad * kRadToDeg}, {"stable", t.stable()}});
  j["table_trims"] = trims;
  j["variants"] = study.compare_combined.empty() ? json{"base"} : json{"base", "combined"};
  for (int v = 0; v < study.variantCount(); ++v) {
    std::vector<const Run*> runs;
    for (const Run& r : all)
      if (r.spec.combined == (v == 1)) runs.push_back(&r);
    const std::string name = variantName(v == 1);
    j["counts"][name] = counts(runs);
    j["load_envelope"][name] = envelope(runs);
    if (study.isGrid()) {
      j["axes"][name] = gridAxes(study, runs);
      j["scenario_point"][name] = scenarioPoint(study, sc, runs);
    } else {
      j["monte_carlo"][name] = monteCarlo(study, runs);
    }
  }
  if (!study.compare_combined.empty()) j["combined_comparison"] = combinedComparison(study, all);
  j["diverged_examples"] = reasons(all, RunStatus::kDiverged);
  j["invalid_examples"] = reasons(all, RunStatus::kInvalid);
  return j;
}

}  // namespace pds::sweep
