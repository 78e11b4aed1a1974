#include "pds_dynamics/effect_registry.hpp"

#include <stdexcept>

#include "pds_common/input_error.hpp"

// Built-in effects, one line each: X(id) registers the effect made by makeEffect_<id>(), which
// src/pds_dynamics/effect_<id>.cpp defines.
#define PDS_BUILTIN_EFFECTS(X) \
  X(stage_lift_loss)           \
  X(stage_drag_spike)          \
  X(yaw_vehicle_drag)          \
  X(apparent_mass)             \
  X(inflation_lag)             \
  X(wind_estimate_error)       \
  X(pitch_damping)

namespace pds::dynamics {

#define PDS_DECLARE_EFFECT(id) std::unique_ptr<Effect> makeEffect_##id();
PDS_BUILTIN_EFFECTS(PDS_DECLARE_EFFECT)
#undef PDS_DECLARE_EFFECT

EffectRegistry::EffectRegistry() {
#define PDS_ADD_EFFECT(id) add(#id, &makeEffect_##id);
  PDS_BUILTIN_EFFECTS(PDS_ADD_EFFECT)
#undef PDS_ADD_EFFECT
}

EffectRegistry& EffectRegistry::instance() {
  static EffectRegistry registry;
  return registry;
}

void EffectRegistry::add(const std::string& id, Factory factory) {
  if (factories_.count(id)) throw std::invalid_argument("effect '" + id + "' is already registered");
  factories_[id] = std::move(factory);
}

std::unique_ptr<Effect> EffectRegistry::create(const std::string& id) const {
  const auto it = factories_.find(id);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& kv : factories_) known += (known.empty() ? "" : ", ") + kv.first;
    throw std::invalid_argument("unknown effect '" + id + "' (known: " + known + ")");
  }
  return it->second();
}

std::vector<std::string> EffectRegistry::ids() const {
  std::vector<std::string> out;
  for (const auto& kv : factories_) out.push_back(kv.first);
  return out;
}

EffectList createEffects(const std::vector<EffectSpec>& specs, const std::string& source) {
  EffectList out;
  const EffectRegistry& reg = EffectRegistry::instance();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string key = "effects[" + std::to_string(i) + "]";
    std::unique_ptr<Effect> e;
    try {
      e = reg.create(specs[i].id);
    } catch (const std::invalid_argument& err) {
      throw InputError(source, "key " + key + ".id", err.what());
    }
    for (const auto& [name, value] : specs[i].params) {
      try {
        e->setParameter(name, value);
      } catch (const std::invalid_argument& err) {
        throw InputError(source, "key " + key + ".params." + name, err.what());
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace pds::dynamics
