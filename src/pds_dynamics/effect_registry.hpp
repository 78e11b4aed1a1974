// The effects the tools know by identifier. Built-ins are registered in effect_registry.cpp
// (one line each); a test or a plug-in can add more at run time with add().
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pds_dynamics/effect.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

class EffectRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Effect>()>;
  static EffectRegistry& instance();

  void add(const std::string& id, Factory factory);
  bool has(const std::string& id) const { return factories_.count(id) > 0; }
  std::unique_ptr<Effect> create(const std::string& id) const;  // default parameters
  std::vector<std::string> ids() const;                         // sorted

 private:
  EffectRegistry();
  std::map<std::string, Factory> factories_;
};

// The scenario's `effects:` as effect objects. Throws pds::InputError naming the scenario file and
// key effects[i].id / effects[i].params.NAME for an unknown effect or parameter, or a value out of
// its bounds.
EffectList createEffects(const std::vector<EffectSpec>& specs, const std::string& source);

}  // namespace pds::dynamics
