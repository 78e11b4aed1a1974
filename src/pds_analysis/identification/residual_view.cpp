#include "pds_analysis/identification/residual_view.hpp"

#include <cmath>
#include <stdexcept>

#include "pds_common/interruption.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::analysis {

ResidualLayout outputErrorLayout(const FlightTarget& t, const CompareOptions& o) {
  ResidualLayout l;
  for (const ChannelInfo& info : channelInfos()) l.channel_names.push_back(info.name);
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    if (!(o.weight[c] > 0.0)) continue;
    for (std::size_t i = 0; i < t.compared[c].size(); ++i) {
      if (!std::isfinite(t.compared[c][i])) continue;
      l.t_rel_s.push_back(t.t_rel_s[i]);
      l.time_s.push_back(t.record.time_s[i]);
      l.stage.push_back(t.stage[i]);
      l.channel.push_back(static_cast<int>(c));
      l.alpha_rad.push_back(t.values[index(Channel::kAlphaParafoil)][i]);
      l.sample.push_back(i);
    }
  }
  return l;
}

SegmentWindows segmentWindowsOf(const OutputErrorFlight& f) {
  return {f.segment_window_s, f.segment_rel_pitch_rad ? *f.segment_rel_pitch_rad : std::vector<double>{}};
}

bool outputErrorResiduals(const OutputErrorFlight& f, const std::vector<dynamics::EffectSpec>& extra, const CompareOptions& o,
                          std::vector<double>& r, const aero::AeroTable* table, const StartStateOffset* offset,
                          const ModelTrack* segmented_base, const std::vector<char>* windows_needed) {
  throwIfInterrupted();
  dynamics::Scenario s = *f.scenario;
  s.effects.insert(s.effects.end(), extra.begin(), extra.end());
  if (table) s.aero = *table;
  try {
    WeightedResiduals w;
    if (f.segment_window_s > 0.0) {
      SegmentReuse reuse;
      reuse.base = segmented_base;
      if (segmented_base && !table && !offset && !extra.empty()) reuse.changed = dynamics::createEffects(extra, "candidate");
      reuse.needed = windows_needed;
      w = weightedResiduals(*f.target,
                            segmentedTrack(s, {}, *f.target, o, segmentWindowsOf(f), "model (segmented)",
                                           offset ? *offset : StartStateOffset{}, &reuse),
                            o);
    } else {
      if (offset) offset->applyTo(s.initial);
      w = evaluateModel(s, {}, *f.target, o);
    }
    r = std::move(w.r);
    return true;
  } catch (const dynamics::SimulationError&) {
    return false;
  }
}

TrajectoryView::TrajectoryView(std::vector<OutputErrorFlight> flights, const CompareOptions& o)
    : flights_(std::move(flights)), o_(o) {
  if (flights_.empty()) throw std::invalid_argument("TrajectoryView: no flight");
  for (const OutputErrorFlight& f : flights_) {
    std::shared_ptr<const ModelTrack> base;
    if (f.segment_window_s > 0.0) {
      try {
        base = std::make_shared<const ModelTrack>(segmentedTrack(*f.scenario, {}, *f.target, o_, segmentWindowsOf(f)));
      } catch (const dynamics::SimulationError&) {
        // Every evaluation then runs every window (and reports the divergence itself).
      }
    }
    segmented_base_.push_back(std::move(base));
  }
}

bool TrajectoryView::residuals(std::size_t k, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                               std::vector<double>& r) const {
  return outputErrorResiduals(flights_[k], extra, o_, r, table, nullptr, segmented_base_[k].get());
}

EquationErrorView::EquationErrorView(const std::vector<EquationErrorFlight>& flights, const aero::AeroTable& table)
    : flights_(&flights), table_(table) {
  if (flights.empty()) throw std::invalid_argument("EquationErrorView: no flight");
  for (const EquationErrorFlight& f : flights) {
    base_effects_.push_back(dynamics::createEffects(f.scenario.effects, "the scenario"));
    ResidualLayout l;
    l.channel_names = {"CL", "CD"};
    for (std::size_t i : f.used)
      for (int c = 0; c < 2; ++c) {  // entries 2k (lift) and 2k+1 (drag), as equationErrorResiduals writes them
        l.t_rel_s.push_back(f.t_rel_s[i]);
        l.time_s.push_back(f.record.time_s[i]);
        l.stage.push_back(staging::stageIndexAt(f.scenario.schedule, f.record.time_s[i]));
        l.channel.push_back(c);
        l.alpha_rad.push_back(f.reduction.alpha_parafoil_rad[i]);
        l.sample.push_back(i);
      }
    layouts_.push_back(std::move(l));
  }
}

bool EquationErrorView::residuals(std::size_t k, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                                  std::vector<double>& r) const {
  throwIfInterrupted();
  dynamics::EffectList effects = base_effects_[k];
  if (!extra.empty()) {
    const dynamics::EffectList more = dynamics::createEffects(extra, "candidate");
    effects.insert(effects.end(), more.begin(), more.end());
  }
  return equationErrorResiduals((*flights_)[k], table ? *table : table_, effects, r);
}

}  // namespace pds::analysis
