#include "pds_analysis/comparison/comparison.hpp"

#include <cmath>
#include <limits>

#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_common/angles.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/linear_interpolation.hpp"
#include "pds_common/yaml_fields.hpp"

namespace pds::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A flight sample this close past the model's last sample still takes the last sample (float
// rounding of release + k / rate against times read from a CSV).
constexpr double kEndTolerance_s = 1e-6;

double wrapPi(double a) { return wrapAngle(a, 2.0 * M_PI); }

bool isCoefficient(Channel c) { return c == Channel::kCL || c == Channel::kCD || c == Channel::kCDSystem; }

void readMap(CompareOptions& o, const YamlFields& f, const YAML::Node& n, const std::string& path, bool scales) {
  if (!n.IsMap()) f.fail(path, "expected a map of channel name: number");
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    const double v = f.number(kv.second, YamlFields::join(path, name));
    if (scales) {
      const auto c = channelByName(name);
      if (!c) f.fail(YamlFields::join(path, name), "unknown channel '" + name + "'");
      if (!(v > 0.0) || !std::isfinite(v)) f.fail(YamlFields::join(path, name), "expected a scale > 0");
      o.scale[index(*c)] = v;
    } else {
      setWeight(o, name, v, f.file() + ": key " + YamlFields::join(path, name));
    }
  }
}
}  // namespace

CompareOptions::CompareOptions() {
  for (const ChannelInfo& c : channelInfos()) {
    weight[index(c.id)] = c.default_weight;
    scale[index(c.id)] = c.default_scale;
  }
}

void setWeight(CompareOptions& o, const std::string& name, double value, const std::string& source) {
  const auto c = channelByName(name);
  if (!c) {
    std::string known;
    for (const ChannelInfo& i : channelInfos()) known += std::string(known.empty() ? "" : ", ") + i.name;
    throw InputError(source, "", "unknown channel '" + name + "' (known: " + known + ")");
  }
  if (!(value >= 0.0) || !std::isfinite(value))
    throw InputError(source, "", "weight of '" + name + "' must be a finite number >= 0");
  o.weight[index(*c)] = value;
}

void loadWeights(CompareOptions& o, const std::string& yaml_path) {
  const YamlFields f(yaml_path);
  const YAML::Node root = f.loadFile(yaml_path);
  if (!root.IsMap()) f.fail("", "expected a map (weights: {...}, scales: {...})");
  if (!root["weights"] && !root["scales"]) {
    readMap(o, f, root, "", false);
    return;
  }
  f.onlyKeys(root, {"weights", "scales"}, "");
  if (root["weights"]) readMap(o, f, root["weights"], "weights", false);
  if (root["scales"]) readMap(o, f, root["scales"], "scales", true);
}

replay::FlightReductionOptions reductionOptions(const replay::DropRecordMeta& meta, const CompareOptions& o) {
  replay::FlightReductionOptions r;
  r.total_mass_kg = replay::vehicleAndParafoilMass_kg(meta);
  r.smoothing_window_s = o.smoothing_window_s;
  r.smoothing_order = o.smoothing_order;
  r.parafoil_pitch = o.parafoil_pitch;
  r.wind_gaps = o.wind_gaps;
  return r;
}

dynamics::TrimOutcome flightTrim(const FlightTarget& t, double split_alpha_rad) {
  return dynamics::settledTrim(t.record.time_s, t.reduction.alpha_parafoil_rad, dynamics::kSettlingWindow_s,
                               split_alpha_rad);
}

namespace {
// The flight's vehicle alpha against the steady wind the model flies (steadyWindForScenario), not
// against the recorded wind: an effect switched by it may be an error of that very wind
// (wind_estimate_error), which would otherwise move its own switch.
std::vector<double> vehicleAlphaInSteadyWind(const replay::DropRecord& record, const replay::FlightReduction& reduction,
                                             const CompareOptions& o) {
  const std::optional<SteadyWind> w = steadyWindForScenario(record, reduction);
  if (!w) return reduction.alpha_vehicle_rad;  // no wind sample at all: the reduction's own alpha
  replay::DropRecord steady = record;
  steady.wind_n_mps.assign(record.size(), w->n_mps);
  steady.wind_e_mps.assign(record.size(), w->e_mps);
  return replay::reduceFlight(steady, reductionOptions(record.meta, o)).alpha_vehicle_rad;
}
}  // namespace

FlightTarget prepareFlight(replay::DropRecord record, const CompareOptions& o) {
  FlightTarget t;
  t.name = record.meta.name;
  t.release_time_s = record.meta.release_time_s;
  t.reduction = replay::reduceFlight(record, reductionOptions(record.meta, o));
  t.values = channelsFromReduction(record, t.reduction);
  t.compared = t.values;
  t.stage = t.reduction.stage_index;
  t.stage_count = record.meta.stages.size();
  t.t_rel_s.resize(record.size());
  for (std::size_t i = 0; i < record.size(); ++i) t.t_rel_s[i] = record.time_s[i] - t.release_time_s;
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    for (std::size_t i = 0; i < record.size(); ++i) {
      double& v = t.compared[c][i];
      if (!std::isfinite(v)) {
        ++t.excluded[c].flight_missing;
      } else if (info.id == Channel::kVh && o.exclude_unreliable_wind && t.reduction.wind_unreliable[i]) {
        v = kNaN;
        ++t.excluded[c].wind_unreliable;
      } else if (isCoefficient(info.id) && !(t.reduction.area_m2[i] >= o.coefficient_min_area_m2)) {
        v = kNaN;
        ++t.excluded[c].low_area;
      }
    }
  }
  auto inputs = std::make_shared<dynamics::FlightInputs>();
  auto keepFinite = [&](const std::vector<double>& reduced, dynamics::FlightInputs::Series& series) {
    for (std::size_t i = 0; i < record.size(); ++i)
      if (std::isfinite(reduced[i])) {
        series.t_s.push_back(record.time_s[i]);
        series.value.push_back(reduced[i]);
      }
  };
  keepFinite(t.reduction.relative_yaw_rad, inputs->relative_yaw_rad);
  keepFinite(vehicleAlphaInSteadyWind(record, t.reduction, o), inputs->vehicle_alpha_rad);
  t.inputs = std::move(inputs);
  t.record = std::move(record);
  return t;
}

namespace {
// m's reduction and values (not its record) for a model record; own and t_rel are scratch.
void fillTrack(const replay::DropRecord& model_record, const FlightTarget& target, const CompareOptions& o,
               ModelTrack& m, ChannelSeries& own, std::vector<double>& t_rel) {
  replay::reduceFlight(model_record, reductionOptions(model_record.meta, o), m.reduction);
  channelsFromReduction(model_record, m.reduction, own);
  t_rel.resize(model_record.size());
  for (std::size_t i = 0; i < t_rel.size(); ++i) t_rel[i] = model_record.time_s[i] - model_record.meta.release_time_s;
  for (const ChannelInfo& info : channelInfos())
    interpolateAscending(t_rel, own[index(info.id)], target.t_rel_s, kEndTolerance_s, info.angle ? 2.0 * M_PI : 0.0,
                         m.values[index(info.id)]);
}
}  // namespace

ModelTrack modelTrackFromRecord(const replay::DropRecord& model_record, const FlightTarget& target,
                                const CompareOptions& o, std::string label) {
  ModelTrack m;
  m.label = std::move(label);
  m.record = model_record;
  ChannelSeries own;
  std::vector<double> t_rel;
  fillTrack(model_record, target, o, m, own, t_rel);
  return m;
}

void modelResiduals(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result,
                    const FlightTarget& target, const CompareOptions& o, ResidualWorkspace& ws, WeightedResiduals& out) {
  recordFromSimulation(scenario, result, ws.record);
  fillTrack(ws.record, target, o, ws.track, ws.own, ws.t_rel_s);
  weightedResiduals(target, ws.track, o, out);
}

ModelTrack modelTrackFromSimulation(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result,
                                    const FlightTarget& target, const CompareOptions& o, std::string label) {
  ModelTrack track = modelTrackFromRecord(recordFromSimulation(scenario, result), target, o, std::move(label));
  track.trim = result.summary.trim;
  return track;
}

ModelTrack simulateTrack(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                         const FlightTarget& target, const CompareOptions& o, std::string label) {
  dynamics::Simulator sim(scenario, effects, nullptr, target.inputs);
  return modelTrackFromSimulation(scenario, sim.run(), target, o, std::move(label));
}

std::size_t residualCount(const FlightTarget& target, const CompareOptions& o) {
  std::size_t n = 0;
  for (std::size_t c = 0; c < kChannelCount; ++c)
    if (o.weight[c] > 0.0)
      for (double y : target.compared[c]) n += std::isfinite(y) ? 1 : 0;
  return n;
}

double residual(Channel c, double model, double flight) {
  const double r = model - flight;
  return channelInfo(c).angle ? wrapPi(r) : r;
}

void weightedResiduals(const FlightTarget& target, const ModelTrack& model, const CompareOptions& o,
                       WeightedResiduals& out) {
  out.r.clear();
  out.cost = 0.0;
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    const std::vector<double>& y = target.compared[c];
    const std::vector<double>& m = model.values[c];
    const double scale = o.scale[c];
    double sum = 0.0;
    std::size_t n = 0, missing = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (!std::isfinite(y[i])) continue;
      const double r = residual(info.id, m[i], y[i]);
      if (!std::isfinite(r)) {
        ++missing;
        continue;
      }
      sum += (r / scale) * (r / scale);
      ++n;
    }
    out.n_used[c] = n;
    out.n_model_missing[c] = missing;
    out.channel_nmse[c] = n > 0 ? sum / static_cast<double>(n) : 0.0;
    out.channel_cost[c] = o.weight[c] * out.channel_nmse[c];
    out.cost += out.channel_cost[c];
    if (!(o.weight[c] > 0.0)) continue;
    const double k = n > 0 ? std::sqrt(o.weight[c] / static_cast<double>(n)) / scale : 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (!std::isfinite(y[i])) continue;
      const double r = residual(info.id, m[i], y[i]);
      out.r.push_back(std::isfinite(r) ? k * r : 0.0);
    }
  }
}

WeightedResiduals weightedResiduals(const FlightTarget& target, const ModelTrack& model, const CompareOptions& o) {
  WeightedResiduals w;
  weightedResiduals(target, model, o, w);
  return w;
}

WeightedResiduals evaluateModel(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                                const FlightTarget& target, const CompareOptions& o) {
  return weightedResiduals(target, simulateTrack(scenario, effects, target, o), o);
}

}  // namespace pds::analysis
