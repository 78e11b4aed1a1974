// A scenario's `effects:` through overlays: an entry naming an effect the scenario already has (same
// id, same choice of stage) changes it, one in another stage is a second effect, and `add: true`
// is a further instance beside it. The overlays pds_diagnose and pds_fit write load back as the
// model they evaluated: the scenario's own effects with the found ones added (study model:
// config/v132_study.yaml, which has a stage-1 lift loss, a stage-2 drag spike and an apparent-mass
// scale of its own).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare_test_support.hpp"
#include "pds_analysis/identification/diagnosis_rounds.hpp"
#include "pds_analysis/report/diagnosis_output.hpp"
#include "pds_dynamics/apparent_mass.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_dynamics/scenario.hpp"

using namespace pds;
using namespace pds::dynamics;
namespace fs = std::filesystem;

namespace {
Scenario studyModel() { return loadScenario(pds::test::configPath("v132_study.yaml")); }

fs::path writeOverlay(const pds::test::TempDir& dir, const std::string& name, const std::string& effects_yaml) {
  const fs::path p = dir.path() / name;
  std::ofstream(p) << "format: pds-scenario/1\neffects:\n" << effects_yaml;
  return p;
}

double param(const EffectSpec& e, const std::string& name) {
  const std::optional<double> v = e.given(name);
  if (!v) ADD_FAILURE() << e.id << " has no " << name;
  return v.value_or(NAN);
}

const EffectSpec* find(const Scenario& s, const std::string& id, double stage) {
  for (const EffectSpec& e : s.effects)
    if (e.id == id && param(e, "stage") == stage) return &e;
  return nullptr;
}

double tensorScale(const Scenario& s) { return apparentMassTensorScale(s.parafoil, createEffects(s.effects, s.source)); }
}  // namespace

TEST(ScenarioEffects, AnEntryForTheSameEffectChangesIt) {
  const pds::test::TempDir dir("scenario_effects_same");
  Scenario s = studyModel();
  ASSERT_EQ(s.effects.size(), 3u);
  applyScenarioOverlay(s, writeOverlay(dir, "spike.yaml", "  - {id: stage_drag_spike, params: {delta_CD: 0.1}}\n"));
  ASSERT_EQ(s.effects.size(), 3u);
  const EffectSpec* spike = find(s, "stage_drag_spike", 2);
  ASSERT_NE(spike, nullptr);
  EXPECT_EQ(param(*spike, "delta_CD"), 0.1);
  EXPECT_EQ(param(*spike, "duration_s"), 1.12);  // the study model's, kept
}

TEST(ScenarioEffects, AnEntryInAnotherStageIsASecondEffect) {
  const pds::test::TempDir dir("scenario_effects_stage");
  Scenario s = studyModel();
  applyScenarioOverlay(s, writeOverlay(dir, "loss3.yaml", "  - {id: stage_lift_loss, params: {stage: 3, factor: 0.9}}\n"));
  ASSERT_EQ(s.effects.size(), 4u);
  const EffectSpec* stage1 = find(s, "stage_lift_loss", 1);
  const EffectSpec* stage3 = find(s, "stage_lift_loss", 3);
  ASSERT_NE(stage1, nullptr);
  ASSERT_NE(stage3, nullptr);
  EXPECT_EQ(param(*stage1, "factor"), 0.992);
  EXPECT_EQ(param(*stage3, "factor"), 0.9);
}

TEST(ScenarioEffects, AddTrueActsBesideTheScenariosOwn) {
  const pds::test::TempDir dir("scenario_effects_add");
  Scenario merged = studyModel(), added = studyModel();
  const double own = tensorScale(merged);
  EXPECT_EQ(own, 0.35);
  applyScenarioOverlay(merged, writeOverlay(dir, "merged.yaml", "  - {id: apparent_mass, params: {k: 0.2}}\n"));
  applyScenarioOverlay(added, writeOverlay(dir, "added.yaml", "  - {id: apparent_mass, params: {k: 0.2}, add: true}\n"));
  EXPECT_EQ(tensorScale(merged), 0.2);
  EXPECT_DOUBLE_EQ(tensorScale(added), own + 0.2);
}

TEST(ScenarioEffects, TheOverlayOfFoundEffectsLoadsAsTheModelTheDiagnosisEvaluated) {
  // Found in three rounds: the study model's own kinds (apparent mass, a stage-1 lift loss) and a
  // lift loss in another stage. DiagnosisRounds::withFound adds them to the scenario's effects.
  analysis::DiagnosisRounds rounds;
  const auto verdict = [](const std::string& id, std::vector<std::pair<std::string, double>> settings,
                          const std::string& name, double value) {
    analysis::CandidateVerdict v{};
    v.candidate.effect = id;
    v.candidate.label = id;
    v.candidate.settings = std::move(settings);
    analysis::FittedParameter f{};
    f.name = name;
    f.start = value;
    v.candidate.fitted.push_back(f);
    analysis::ParameterEstimate p{};
    p.name = name;
    p.value = value;
    v.params.push_back(p);
    return v;
  };
  rounds.found = {verdict("apparent_mass", {}, "k", 0.2), verdict("stage_lift_loss", {{"stage", 1}}, "factor", 0.95),
                  verdict("stage_lift_loss", {{"stage", 3}}, "factor", 0.9)};
  const Scenario base = studyModel();
  const Scenario evaluated = rounds.withFound(base);
  const pds::test::TempDir dir("scenario_effects_found");
  const fs::path overlay = dir.path() / "overlay.yaml";
  std::ofstream(overlay) << analysis::foundOverlayYaml(rounds, "test");
  Scenario loaded = base;
  applyScenarioOverlay(loaded, overlay);
  ASSERT_EQ(loaded.effects.size(), evaluated.effects.size());
  for (std::size_t i = 0; i < loaded.effects.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(loaded.effects[i].id, evaluated.effects[i].id);
    EXPECT_EQ(loaded.effects[i].params, evaluated.effects[i].params);
  }
  EXPECT_DOUBLE_EQ(tensorScale(loaded), 0.35 + 0.2);
}
