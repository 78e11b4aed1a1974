#include "pds_sweep/parameter_path.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "pds_common/angles.hpp"
#include "pds_common/physical_bounds.hpp"
#include "pds_dynamics/effect_registry.hpp"

namespace pds::sweep {

namespace {
using dynamics::Scenario;

// A plain number of the scenario: where it lives, its YAML unit's factor to SI, whether it must be > 0,
// and its physical range in the YAML unit (as the scenario loader checks it; none: any number).
struct ScalarField {
  const char* path;
  double& (*ref)(Scenario&);
  double to_si;
  bool positive;
  const PhysicalRange* range;
};

#define PDS_FIELD(path, expr, to_si, positive, range) \
  {path, [](Scenario& s) -> double& { return expr; }, to_si, positive, range}
const ScalarField kScalars[] = {
    PDS_FIELD("initial.pitch_deg", s.initial.pitch_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.roll_deg", s.initial.roll_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.yaw_deg", s.initial.yaw_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.rel_pitch_deg", s.initial.rel_pitch_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.rel_yaw_deg", s.initial.rel_yaw_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.rel_roll_deg", s.initial.rel_roll_rad, kDegToRad, false, &bounds::kEulerAngle_deg),
    PDS_FIELD("initial.rel_yaw_rate_dps", s.initial.rel_yaw_rate_radps, kDegToRad, false, &bounds::kBodyRate_dps),
    PDS_FIELD("initial.alt_m", s.initial.alt_m, 1.0, true, &bounds::kAltitude_m),
    PDS_FIELD("initial.vertical_speed_mps", s.initial.vel_ned_mps.z(), 1.0, false, &bounds::kSpeed_mps),
    PDS_FIELD("vehicle.mass_kg", s.vehicle.mass_kg, 1.0, true, &bounds::kVehicleMass_kg),
    PDS_FIELD("vehicle.drag_area_m2", s.vehicle.drag_area_m2, 1.0, false, &bounds::kDragArea_m2),
    PDS_FIELD("vehicle.yaw_moment_m3_per_rad", s.vehicle.yaw_moment_m3_per_rad, 1.0, false, nullptr),
    PDS_FIELD("vehicle.yaw_damping_m4", s.vehicle.yaw_damping_m4, 1.0, false, nullptr),
    PDS_FIELD("vehicle.confluence_to_cg_m", s.vehicle.confluence_to_cg_m, 1.0, true, &bounds::kLength_m),
    PDS_FIELD("vehicle.hanging_angle_deg", s.vehicle.hanging_angle_rad, kDegToRad, false, &bounds::kMountingAngle_deg),
    PDS_FIELD("parafoil.mass_kg", s.parafoil.structural_mass_kg, 1.0, true, &bounds::kParafoilMass_kg),
    PDS_FIELD("parafoil.final_area_m2", s.parafoil.final_area_m2, 1.0, true, &bounds::kArea_m2),
    PDS_FIELD("parafoil.span_m", s.parafoil.span_m, 1.0, true, &bounds::kLength_m),
    PDS_FIELD("parafoil.chord_m", s.parafoil.chord_m, 1.0, true, &bounds::kLength_m),
    PDS_FIELD("parafoil.line_length_m", s.parafoil.line_length_m, 1.0, true, &bounds::kLength_m),
    PDS_FIELD("parafoil.rigging_angle_deg", s.parafoil.rigging_angle_rad, kDegToRad, false, &bounds::kMountingAngle_deg),
    PDS_FIELD("parafoil.enclosed_volume_per_area_m", s.parafoil.enclosed_volume_per_area_m, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.CY_beta", s.derivatives.CY_beta, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.Cl_beta", s.derivatives.Cl_beta, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.Cl_p", s.derivatives.Cl_p, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.Cn_beta", s.derivatives.Cn_beta, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.Cn_r", s.derivatives.Cn_r, 1.0, false, nullptr),
    PDS_FIELD("canopy_derivatives.Cm_q", s.derivatives.Cm_q, 1.0, false, nullptr),
    PDS_FIELD("joint.pitch_stiffness_nm_per_rad", s.joint.pitch_stiffness_nm_per_rad, 1.0, false, nullptr),
    PDS_FIELD("joint.pitch_damping_nms_per_rad", s.joint.pitch_damping_nms_per_rad, 1.0, false, nullptr),
    PDS_FIELD("joint.yaw_stiffness_nm_per_rad", s.joint.yaw_stiffness_nm_per_rad, 1.0, false, nullptr),
    PDS_FIELD("joint.yaw_torsion_m", s.joint.yaw_torsion_m, 1.0, false, nullptr),
    PDS_FIELD("joint.yaw_damping_nms_per_rad", s.joint.yaw_damping_nms_per_rad, 1.0, false, nullptr),
    PDS_FIELD("joint.roll_stiffness_nm_per_rad", s.joint.roll_stiffness_nm_per_rad, 1.0, false, nullptr),
    PDS_FIELD("joint.roll_damping_nms_per_rad", s.joint.roll_damping_nms_per_rad, 1.0, false, nullptr),
    PDS_FIELD("lines.stiffness_n_per_m", s.lines.stiffness_n_per_m, 1.0, false, nullptr),
    PDS_FIELD("lines.damping_ns_per_m", s.lines.damping_ns_per_m, 1.0, false, nullptr),
    PDS_FIELD("wind.steady_n_mps", s.wind.steady_n_mps, 1.0, false, &bounds::kSpeed_mps),
    PDS_FIELD("wind.steady_e_mps", s.wind.steady_e_mps, 1.0, false, &bounds::kSpeed_mps),
    PDS_FIELD("staging.initial_area_m2", s.schedule.initial_area_m2, 1.0, false, &bounds::kArea_m2),
};
#undef PDS_FIELD

std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument(what); }
}  // namespace

std::string ParameterPath::knownPaths() {
  std::string out;
  for (const ScalarField& f : kScalars) out += std::string(out.empty() ? "" : ", ") + f.path;
  out += ", initial.horizontal_speed_mps, staging.stages[i].start_s, staging.stages[i].inflate_s, "
         "staging.stages[i].area_m2 (i 0-based), staging.combine, aero.<entry> (e.g. aero.CL@10deg), "
         "effects.<id>.<parameter>";
  return out;
}

ParameterPath ParameterPath::parse(const std::string& text, const Scenario& scenario) {
  ParameterPath p;
  p.text_ = text;
  for (std::size_t i = 0; i < std::size(kScalars); ++i)
    if (text == kScalars[i].path) {
      p.kind_ = Kind::kScalar;
      p.index_ = i;
      p.positive_ = kScalars[i].positive;
      if (const PhysicalRange* r = kScalars[i].range) p.lower_ = r->lo, p.upper_ = r->hi;
      return p;
    }
  if (text == "initial.horizontal_speed_mps") {
    p.kind_ = Kind::kHorizontalSpeed;
    p.lower_ = 0.0;
    p.upper_ = bounds::kSpeed_mps.hi;
    return p;
  }
  p.stage_count_ = scenario.schedule.stages.size();
  if (text == "staging.combine") {
    p.kind_ = Kind::kCombine;
    p.whole_ = true;
    p.lower_ = 0.0;
    p.upper_ = static_cast<double>(p.stage_count_) - 1.0;
    return p;
  }
  static const std::regex stage_re(R"(staging\.stages\[(\d+)\]\.(start_s|inflate_s|area_m2))");
  std::smatch m;
  if (std::regex_match(text, m, stage_re)) {
    p.index_ = std::stoul(m[1].str());
    if (p.index_ >= p.stage_count_)
      refuse("stage index " + m[1].str() + " is out of range: the scenario has " + std::to_string(p.stage_count_) +
             " stages, staging.stages[0] to staging.stages[" + std::to_string(p.stage_count_ - 1) + "]");
    const std::string field = m[2].str();
    p.kind_ = field == "start_s" ? Kind::kStageStart : field == "inflate_s" ? Kind::kStageInflate : Kind::kStageArea;
    const PhysicalRange& r = p.kind_ == Kind::kStageStart    ? bounds::kTime_s
                             : p.kind_ == Kind::kStageInflate ? bounds::kInflation_s
                                                              : bounds::kArea_m2;
    p.lower_ = r.lo;
    p.upper_ = r.hi;
    if (p.kind_ == Kind::kStageArea) p.positive_ = true;
    return p;
  }
  if (text.rfind("aero.", 0) == 0) {
    const std::string name = text.substr(5);
    const auto entries = scenario.aero.entries();
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (entries[i].name == name) {
        p.kind_ = Kind::kAero;
        p.index_ = i;
        return p;
      }
    std::string known;
    for (const auto& e : entries) known += (known.empty() ? "" : ", ") + e.name;
    refuse("the aero table has no entry '" + name + "' (it has: " + known + ")");
  }
  if (text.rfind("effects.", 0) == 0) {
    const std::string rest = text.substr(8);
    const auto dot = rest.find('.');
    if (dot == std::string::npos) refuse("expected effects.<id>.<parameter>, got '" + text + "'");
    p.kind_ = Kind::kEffect;
    p.effect_id_ = rest.substr(0, dot);
    p.effect_param_ = rest.substr(dot + 1);
    const auto& registry = dynamics::EffectRegistry::instance();
    if (!registry.has(p.effect_id_)) registry.create(p.effect_id_);  // throws, listing the known effects
    const auto effect = registry.create(p.effect_id_);
    for (const auto& param : effect->parameters())
      if (param.name == p.effect_param_) {
        p.lower_ = param.lower;
        p.upper_ = param.upper;
        p.whole_ = param.discrete;
        return p;
      }
    effect->parameter(p.effect_param_);  // throws naming the effect
  }
  refuse("unknown parameter '" + text + "' (known: " + knownPaths() + ")");
}

void ParameterPath::checkValue(double v) const {
  if (!std::isfinite(v)) refuse(text_ + " must be a finite number");
  if (positive_ && !(v > 0.0)) refuse(text_ + " must be positive, got " + num(v));
  if (v < lower_ || v > upper_) refuse(text_ + " must lie in [" + num(lower_) + ", " + num(upper_) + "], got " + num(v));
  if (whole_ && v != std::round(v)) refuse(text_ + " must be a whole number, got " + num(v));
}

void ParameterPath::apply(Scenario& s, double v) const {
  checkValue(v);
  switch (kind_) {
    case Kind::kScalar:
      kScalars[index_].ref(s) = v * kScalars[index_].to_si;
      return;
    case Kind::kHorizontalSpeed: {
      Eigen::Vector3d& vel = s.initial.vel_ned_mps;
      const double h = std::hypot(vel.x(), vel.y());
      // Keep the direction of travel; with none, travel along the vehicle's heading.
      const double track = h > 1e-9 ? std::atan2(vel.y(), vel.x()) : s.initial.yaw_rad;
      vel.x() = v * std::cos(track);
      vel.y() = v * std::sin(track);
      return;
    }
    case Kind::kStageStart:
    case Kind::kStageInflate:
    case Kind::kStageArea: {
      if (s.schedule.stages.size() != stage_count_)
        refuse(text_ + ": the schedule has " + std::to_string(s.schedule.stages.size()) + " stages (combined before?)");
      staging::Stage& st = s.schedule.stages[index_];
      (kind_ == Kind::kStageStart ? st.start_s : kind_ == Kind::kStageInflate ? st.inflate_s : st.area_m2) = v;
      return;
    }
    case Kind::kAero:
      s.aero.setValue(s.aero.entries()[index_], v);
      return;
    case Kind::kEffect: {
      auto e = std::find_if(s.effects.begin(), s.effects.end(), [&](const auto& x) { return x.id == effect_id_; });
      if (e == s.effects.end()) e = s.effects.insert(s.effects.end(), dynamics::EffectSpec{effect_id_, {}});
      e->set(effect_param_, v);
      return;
    }
    case Kind::kCombine:
      throw std::logic_error("staging.combine is applied by combineStagesNumbered, after the other parameters");
  }
}

std::optional<double> ParameterPath::valueIn(const Scenario& s) const {
  switch (kind_) {
    case Kind::kScalar:  // the field table's references are for writing; this only reads one
      return kScalars[index_].ref(const_cast<Scenario&>(s)) / kScalars[index_].to_si;
    case Kind::kHorizontalSpeed:
      return std::hypot(s.initial.vel_ned_mps.x(), s.initial.vel_ned_mps.y());
    case Kind::kStageStart:
    case Kind::kStageInflate:
    case Kind::kStageArea: {
      if (index_ >= s.schedule.stages.size()) return std::nullopt;
      const staging::Stage& st = s.schedule.stages[index_];
      return kind_ == Kind::kStageStart ? st.start_s : kind_ == Kind::kStageInflate ? st.inflate_s : st.area_m2;
    }
    case Kind::kAero:
      return s.aero.value(s.aero.entries()[index_]);
    case Kind::kEffect: {
      const auto e = std::find_if(s.effects.begin(), s.effects.end(), [&](const auto& x) { return x.id == effect_id_; });
      if (e == s.effects.end()) return std::nullopt;
      return e->given(effect_param_);
    }
    case Kind::kCombine:
      return std::nullopt;
  }
  return std::nullopt;
}

void combineStagesNumbered(staging::StageSchedule& schedule, std::vector<int> numbers) {
  numbers.erase(std::remove(numbers.begin(), numbers.end(), 0), numbers.end());
  std::sort(numbers.begin(), numbers.end());
  if (std::adjacent_find(numbers.begin(), numbers.end()) != numbers.end())
    refuse("stage " + std::to_string(*std::adjacent_find(numbers.begin(), numbers.end())) + " is combined twice");
  for (auto it = numbers.rbegin(); it != numbers.rend(); ++it) {
    if (*it < 1 || static_cast<std::size_t>(*it) >= schedule.stages.size())
      refuse("cannot combine stage " + std::to_string(*it) + " with the next: stage numbers run from 1 to " +
             std::to_string(schedule.stages.size() - 1));
    schedule = staging::combineStages(schedule, static_cast<std::size_t>(*it) - 1);
  }
}

std::string parameterLabel(const std::string& path) {
  static const std::pair<const char*, const char*> kUnits[] = {
      {"_deg", "deg"}, {"_rad", "rad"}, {"_kgm2", "kg m\u00b2"}, {"_kg", "kg"}, {"_m2", "m\u00b2"}, {"_mps", "m/s"},
      {"_pa", "Pa"}, {"_hz", "Hz"}, {"_n", "N"}, {"_m", "m"}, {"_s", "s"}};
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  std::string unit;
  if (!parts.empty())
    for (const auto& [suffix, name] : kUnits) {
      const std::string& last = parts.back();
      const std::size_t n = std::char_traits<char>::length(suffix);
      if (last.size() > n && last.compare(last.size() - n, n, suffix) == 0) {
        parts.back() = last.substr(0, last.size() - n);
        unit = name;
        break;
      }
    }
  static const std::regex kIndexed(R"(([A-Za-z_]+)s\[(\d+)\])");  // stages[1] -> stage 2
  std::string label;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string part = parts[k];
    std::smatch m;
    if (std::regex_match(part, m, kIndexed)) part = m[1].str() + " " + std::to_string(std::stoul(m[2].str()) + 1);
    else if (k + 1 < parts.size() && std::regex_match(parts[k + 1], kIndexed)) continue;  // staging.stages[1]: "stage 2"
    std::replace(part.begin(), part.end(), '_', ' ');
    label += (label.empty() ? "" : " ") + part;
  }
  return unit.empty() ? label : label + " [" + unit + "]";
}

}  // namespace pds::sweep
