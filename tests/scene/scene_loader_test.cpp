// Scene files: every shipped scene loads; every kind of bad file gets its own clear message
// naming the file, the key path and the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"
#include "sim_core/dem/cargo_model.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"
#include "sim_core/liquefaction/friction_laws.hpp"

namespace holdwatch::scene {
namespace {

const std::string kSourceDir = HOLDWATCH_SOURCE_DIR;

// A small valid scene; tests break one thing at a time.
const char* kGood = R"(
name: good
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5}
cargo:
  particles: {count: 100, radius_m: 0.01}
  layers:
    - {mass_fraction: 1.0, moisture_content: 0.3}
motion:
  type: prescribed
  sway: {amplitude_m: 0.1, frequency_hz: 0.5}
time: {duration_s: 1.0, dt_s: 1.0e-4}
)";

// Expects a SceneError at `key_path` whose reason contains `reason_part`.
void expect_error(const std::string& yaml, const std::string& key_path,
                  const std::string& reason_part, const std::vector<Override>& overrides = {}) {
  try {
    load_scene_text(yaml, "bad.yaml", overrides);
    FAIL() << "expected an error at " << key_path;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml: " + key_path), std::string::npos);
  }
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SceneLoader, GoodSceneLoads) {
  const Scene s = load_scene_text(kGood, "good.yaml");
  ASSERT_TRUE(s.cargo);
  EXPECT_EQ(s.cargo->particles.count, 100);
  EXPECT_DOUBLE_EQ(*s.cargo->time.dt, 1e-4);
  EXPECT_DOUBLE_EQ(s.cargo->motion.sway.amplitude, 0.1);
}

TEST(SceneLoader, UnknownKey) {
  expect_error(with("count: 100", "count: 100, colour: red"), "cargo.particles.colour",
               "unknown key");
}
// A typo that makes a map of a key (found by fuzz_scene; yaml-cpp accepts it): the key's text and
// the reason, not yaml-cpp's conversion error escaping.
TEST(SceneLoader, AMapAsAKeyIsAClearError) {
  expect_error(with("count: 100", "count: 100, {colour: red}: 1"), "cargo.particles.{colour: red}",
               "is not a key name");
}
TEST(SceneLoader, UnknownTopLevelKey) {
  expect_error(std::string(kGood) + "waves_please: 1\n", "waves_please", "unknown key");
}
TEST(SceneLoader, WrongType) {
  expect_error(with("count: 100", "count: many"), "cargo.particles.count", "integer");
}
TEST(SceneLoader, WrongTypeMap) {
  expect_error(with("time: {duration_s: 1.0, dt_s: 1.0e-4}", "time: 5"), "time", "mapping");
}
TEST(SceneLoader, NotANumber) {
  expect_error(with("radius_m: 0.01", "radius_m: .nan"), "cargo.particles.radius_m", "finite");
}
TEST(SceneLoader, Infinite) {
  expect_error(with("amplitude_m: 0.1", "amplitude_m: .inf"), "motion.sway.amplitude_m", "finite");
}
TEST(SceneLoader, OutOfRange) {
  expect_error(with("radius_m: 0.01", "radius_m: -0.01"), "cargo.particles.radius_m",
               "must be > 0");
}
TEST(SceneLoader, OutOfRangeMoisture) {
  expect_error(with("moisture_content: 0.3", "moisture_content: 1.5"),
               "cargo.layers[0].moisture_content", "<= 0.99");
}
TEST(SceneLoader, BadChoice) {
  expect_error(with("shape: rectangle", "shape: circle"), "hold.shape",
               "one of rectangle, bulk_carrier_section, polygon");
}
TEST(SceneLoader, MissingRequired) {
  expect_error(with("width_m: 0.5, ", ""), "hold.width_m", "is required");
}
TEST(SceneLoader, ParticlesDoNotFit) {
  expect_error(with("count: 100", "count: 2000"), "cargo.particles.count", "the hold has");
}
TEST(SceneLoader, UnstableTimeStep) {
  expect_error(with("dt_s: 1.0e-4", "dt_s: 5.0e-3"), "time.dt_s", "exceeds the stability limit");
}
TEST(SceneLoader, LayersMustAddUp) {
  expect_error(with("- {mass_fraction: 1.0, moisture_content: 0.3}",
                    "- {mass_fraction: 0.5, moisture_content: 0.3}"),
               "cargo.layers", "add up to 1");
}
TEST(SceneLoader, CrossingPolygon) {
  expect_error(with("{shape: rectangle, width_m: 0.5, height_m: 0.5}",
                    "{shape: polygon, points_m: [[0, 0], [1, 1], [1, 0], [0, 1]]}"),
               "hold.points_m", "cross");
}
TEST(SceneLoader, InconsistentBulkCarrierSection) {
  expect_error(with("{shape: rectangle, width_m: 0.5, height_m: 0.5}",
                    "{shape: bulk_carrier_section, breadth_m: 20, hopper_width_m: 12}"),
               "hold.hopper_width_m", "breadth_m / 2");
}
TEST(SceneLoader, MotionPartsNeedPrescribed) {
  expect_error(with("type: prescribed", "type: none"), "motion.sway", "type: prescribed");
}
TEST(SceneLoader, AmplitudeWithoutFrequency) {
  expect_error(with("frequency_hz: 0.5", "frequency_hz: 0"), "motion.sway.frequency_hz", "> 0");
}
TEST(SceneLoader, InvalidYaml) {
  expect_error("cargo: [unclosed", "", "not valid YAML");
}
TEST(SceneLoader, NotAMapping) {
  expect_error("- just\n- a list\n", "", "YAML mapping");
}
TEST(SceneLoader, MissingFileNamesIt) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

TEST(SceneLoader, TimeSeriesFileProblemsNameTheFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "holdwatch_scene_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "backwards.csv")
        << "t_s,sway_m,heave_m,roll_rad\n0,0,0,0\n1,0,0,0.1\n0.5,0,0,0\n";
    std::ofstream(dir / "garbage.csv") << "t_s,sway_m,heave_m,roll_rad\n0,0,0,0\n1,x,0,0\n";
  }
  const std::string base =
      with("sway: {amplitude_m: 0.1, frequency_hz: 0.5}", "time_series: {file: FILE}");
  const auto scene_for = [&](const std::string& f) {
    std::string s = base;
    return s.replace(s.find("FILE"), 4, f);
  };
  const std::string file = (dir / "scene.yaml").string();
  const auto message = [&](const std::string& f) {
    try {
      load_scene_text(scene_for(f), file);
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key_path(), "motion.time_series.file");
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("backwards.csv").find("increase strictly"), std::string::npos);
  EXPECT_NE(message("garbage.csv").find("line 3 column sway_m"), std::string::npos);
  EXPECT_NE(message("missing.csv").find("cannot open"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SceneLoader, OverridesReplaceAndAddKeys) {
  const Scene s = load_scene_text(
      kGood, "good.yaml",
      {parse_override("cargo.particles.count=50"), parse_override("cargo.fill.seed=3")});
  EXPECT_EQ(s.cargo->particles.count, 50);
  EXPECT_EQ(s.cargo->fill.seed, 3u);
  expect_error(kGood, "cargo.particles.count", "integer",
               {parse_override("cargo.particles.count=lots")});
  EXPECT_THROW(parse_override("no_equals_sign"), std::invalid_argument);
}

TEST(SceneLoader, EveryShippedSceneLoads) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(kSourceDir + "/launch_configs/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scene(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(SceneLoader, TemplateDocumentsEveryKeyTheLoaderReads) {
  std::ifstream in(kSourceDir + "/launch_configs/scene_template.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string tmpl = ss.str();
  std::set<std::string> keys =
      load_scene(kSourceDir + "/launch_configs/scene_template.yaml").keys_read;
  for (const auto& entry :
       std::filesystem::directory_iterator(kSourceDir + "/launch_configs/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scene s = load_scene(entry.path().string());
    keys.insert(s.keys_read.begin(), s.keys_read.end());
  }
  // Alternatives the shipped scenes do not use but the template documents as comments.
  for (const char* k : {"hold.breadth_m", "hold.points_m", "cargo.particles.radius_min_m"})
    keys.insert(k);
  for (std::string key : keys) {
    key = std::regex_replace(key, std::regex("\\[[0-9]+\\]"), "");
    const std::string leaf = key.substr(key.rfind('.') + 1);
    EXPECT_NE(tmpl.find(leaf + ":"), std::string::npos) << "template lacks " << key;
  }
}

}  // namespace
}  // namespace holdwatch::scene

namespace holdwatch::scene {
namespace {

TEST(LiquefactionSchema, ReadsTheComponentAndRefusesBadValues) {
  const std::string wet =
      std::string(kGood) +
      "liquefaction: {initial_saturation: 0.6, update_interval_steps: 5, ubcsand: {k_g_p: 2.0}}\n";
  const Scene s = load_scene_text(wet, "wet.yaml");
  ASSERT_TRUE(s.liquefaction);
  EXPECT_EQ(*s.liquefaction->initial_saturation, 0.6);
  EXPECT_EQ(s.liquefaction->update_interval_steps, 5);
  EXPECT_EQ(s.liquefaction->ubcsand.k_g_p, 2.0);
  EXPECT_FALSE(load_scene_text(kGood, "dry.yaml").liquefaction);
  expect_error(std::string(kGood) + "liquefaction: {colour: blue}\n", "liquefaction.colour",
               "unknown key");
  expect_error(std::string(kGood) + "liquefaction: {ubcsand: {phi_cv_deg: 40}}\n",
               "liquefaction.ubcsand.phi_cv_deg", "phi_peak_deg");
  expect_error(std::string(kGood) + "liquefaction: {initial_saturation: 1.5}\n",
               "liquefaction.initial_saturation", "<= 1");
  expect_error(std::string(kGood) + "liquefaction: {update_interval_steps: 0}\n",
               "liquefaction.update_interval_steps", "between 1 and");
  // MC 0.3 at porosity 0.5 with G_s 2.65: S = 1.14, the water does not fit in the pores.
  expect_error(std::string(kGood) + "liquefaction: {}\n", "liquefaction.initial_porosity",
               "does not fit");
  expect_error("liquefaction: {initial_saturation: 0.5}\n", "liquefaction",
               "needs a cargo component");
}

}  // namespace
}  // namespace holdwatch::scene

namespace holdwatch::scene {
namespace {

TEST(PredictorSchema, HeelAlarmEscalatesTheHeelForecastWarningSoItsProbabilityIsNotBelowIt) {
  const std::string s1 = kSourceDir + "/launch_configs/scenes/s1_supramax_heel.yaml";
  const Scene s = load_scene(s1, {parse_override("predictor.alerts.heel_alarm_within_s=45")});
  ASSERT_TRUE(s.predictor);
  EXPECT_EQ(s.predictor->alerts.heel_alarm_within, 45.0);
  EXPECT_EQ(s.predictor->alerts.heel_alarm_probability, 0.5);
  try {
    load_scene(s1, {parse_override("predictor.alerts.heel_alarm_probability=0.2")});
    FAIL() << "expected an error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key_path(), "predictor.alerts.heel_alarm_probability") << e.what();
    EXPECT_NE(e.reason().find("heel_forecast_probability"), std::string::npos) << e.what();
  }
}

TEST(PredictorSchema, SensorCheckKeysAreReadAndANonPositiveLimitIsRefused) {
  const std::string s1 = kSourceDir + "/launch_configs/scenes/s1_supramax_heel.yaml";
  const Scene s =
      load_scene(s1, {parse_override("predictor.sensor_check.suspect_innovation_pa=600"),
                      parse_override("predictor.sensor_check.window_s=10")});
  ASSERT_TRUE(s.predictor);
  EXPECT_EQ(s.predictor->sensor_check.suspect_innovation, 600.0);
  EXPECT_EQ(s.predictor->sensor_check.window, 10.0);
  EXPECT_EQ(load_scene(s1).predictor->sensor_check.suspect_innovation, 400.0);
  try {
    load_scene(s1, {parse_override("predictor.sensor_check.suspect_innovation_pa=0")});
    FAIL() << "expected an error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key_path(), "predictor.sensor_check.suspect_innovation_pa") << e.what();
  }
}

TEST(PredictorSchema, MeasuredListKeysAreReadAndAFallbackBeyondTheLongestWindowIsRefused) {
  const std::string s1 = kSourceDir + "/launch_configs/scenes/s1_supramax_heel.yaml";
  const Scene s = load_scene(s1, {parse_override("predictor.measured_list.window_periods=3"),
                                  parse_override("predictor.measured_list.enabled=false")});
  ASSERT_TRUE(s.predictor);
  EXPECT_EQ(s.predictor->measured_list.window_periods, 3.0);
  EXPECT_FALSE(s.predictor->measured_list.enabled);
  EXPECT_EQ(load_scene(s1).predictor->measured_list.fallback_window, 30.0);
  try {
    load_scene(s1, {parse_override("predictor.measured_list.fallback_window_s=200")});
    FAIL() << "expected an error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key_path(), "predictor.measured_list.fallback_window_s") << e.what();
    EXPECT_NE(e.reason().find("max_window_s"), std::string::npos) << e.what();
  }
}

TEST(PredictorSchema, EnsembleKeysAreReadAndAnEmptyEnsembleIsRefused) {
  const std::string s1 = kSourceDir + "/launch_configs/scenes/s1_supramax_heel.yaml";
  EXPECT_EQ(load_scene(s1).predictor->ensemble.members, 1) << "one nudged model by default";
  const Scene s = load_scene(s1, {parse_override("predictor.ensemble.members=8"),
                                  parse_override("predictor.ensemble.moisture_sd=0.02"),
                                  parse_override("predictor.ensemble.observation_error_pa=500"),
                                  parse_override("predictor.ensemble.analysis_interval_s=5")});
  ASSERT_TRUE(s.predictor);
  EXPECT_EQ(s.predictor->ensemble.members, 8);
  EXPECT_EQ(s.predictor->ensemble.moisture_sd, 0.02);
  EXPECT_EQ(s.predictor->ensemble.observation_error, 500.0);
  EXPECT_EQ(s.predictor->ensemble.analysis_interval, 5.0);
  for (const char* bad : {"predictor.ensemble.members=0", "predictor.ensemble.moisture_sd=-0.01",
                          "predictor.ensemble.prior_spread_relaxation=1.5"}) {
    try {
      load_scene(s1, {parse_override(bad)});
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const SceneError& e) {
      const std::string key(bad);
      EXPECT_EQ(e.key_path(), key.substr(0, key.find('='))) << e.what();
    }
  }
}

// The coarse-graining rule a scene names gives its reduced beds the scales at their radius ratio:
// a fitted ratio exactly, one between two fitted ones linear in ln(scale) against ln(ratio), a
// name relative to the scene's folder. A ratio outside the fitted ones, a rule beside explicit
// scales, a missing rule and a bad level are errors naming the file and the key.
TEST(PredictorSchema, ACoarseGrainingRuleGivesTheScalesAtTheHoldsRadiusRatio) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("holdwatch_rule_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string rule = (dir / "rule.yaml").string();
  std::ofstream(rule) << "reference: {scene: s1_supramax_liquefaction.yaml, hold: 3}\n"
                         "levels:\n"
                         "  - {radius_ratio: 2.0, particle_count: 64, hardening_scale: 1.5,\n"
                         "     friction_scale: 4.0}\n"
                         "  - {radius_ratio: 2.8284271247461903, particle_count: 32,\n"
                         "     hardening_scale: 0.75, friction_scale: 2.0}\n";
  const std::string s1 = kSourceDir + "/launch_configs/scenes/s1_supramax_heel.yaml";
  const Scene plain = load_scene(s1, {parse_override("predictor.model.coarse_graining=~")});
  const double k_g_p = plain.liquefaction->ubcsand.k_g_p;
  ASSERT_EQ(plain.predictor->holds.front().liquefaction.contact_friction_scale, 1.0);
  // 64 of 256 disks: the fitted ratio 2, named relative to the scene's folder.
  const std::string text =
      scene_text(s1, {parse_override("predictor.model.coarse_graining=rule.yaml")});
  const Scene at64 = load_scene_text(text, (dir / "scene.yaml").string());
  for (const predictor::MonitoredHoldDef& h : at64.predictor->holds) {
    EXPECT_DOUBLE_EQ(h.liquefaction.ubcsand.k_g_p, 1.5 * k_g_p);
    EXPECT_DOUBLE_EQ(h.liquefaction.contact_friction_scale, 4.0);
  }
  // 45 disks: ratio sqrt(256/45), between the two levels.
  const Scene at45 = load_scene(s1, {parse_override("predictor.model.coarse_graining=" + rule),
                                     parse_override("predictor.model.particle_count=45")});
  const double w = std::log(std::sqrt(256.0 / 45) / 2) / std::log(std::sqrt(2.0));
  EXPECT_NEAR(at45.predictor->holds.front().liquefaction.ubcsand.k_g_p,
              k_g_p * std::exp((1 - w) * std::log(1.5) + w * std::log(0.75)), 1e-9 * k_g_p);
  EXPECT_NEAR(at45.predictor->holds.front().liquefaction.contact_friction_scale,
              std::exp((1 - w) * std::log(4.0) + w * std::log(2.0)), 1e-9);
  const auto expect_error = [&](const std::vector<Override>& set, const std::string& file,
                                const std::string& key, const std::string& words) {
    try {
      load_scene(s1, set);
      ADD_FAILURE() << "expected an error about " << key;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), file) << e.what();
      EXPECT_EQ(e.key_path(), key) << e.what();
      EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
    }
  };
  expect_error({parse_override("predictor.model.coarse_graining=" + rule),
                parse_override("predictor.model.particle_count=128")},
               s1, "predictor.model.coarse_graining", "outside the ratios");
  expect_error({parse_override("predictor.model.coarse_graining=" + rule),
                parse_override("predictor.model.hardening_scale=2")},
               s1, "predictor.model.coarse_graining", "give the rule or the scales");
  const std::string missing = (dir / "missing.yaml").string();
  expect_error({parse_override("predictor.model.coarse_graining=" + missing)}, missing, "",
               "cannot open");
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "levels:\n  - {radius_ratio: 2.0, hardening_scale: -1}\n";
  expect_error({parse_override("predictor.model.coarse_graining=" + bad)}, bad,
               "levels[0].hardening_scale", "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace holdwatch::scene

namespace holdwatch::scene {
namespace {

// Two layers: one with an explicit friction, one following the law (cargo_liquefaction.hpp,
// item 7).
constexpr const char* kTwoFrictionLayers = R"(
name: scaled_friction
hold: {shape: rectangle, width_m: 0.5, height_m: 0.5}
cargo:
  particles: {count: 60, radius_m: 0.01}
  fill: {settle_time_s: 0.0}
  layers:
    - {mass_fraction: 0.5, moisture_content: 0.2, friction: 0.2, rolling_friction: 0.15}
    - {mass_fraction: 0.5, moisture_content: 0.2}
motion:
  type: prescribed
  roll: {amplitude_rad: 0.3, frequency_hz: 1.0}
time: {duration_s: 0.1}
liquefaction: {initial_saturation: 0.75, update_interval_steps: 2}
)";

// A layer's explicit friction with liquefaction running is the friction at the layer's initial
// saturation, and the saturation law is scaled to it; the contact friction scale (a coarse bed's
// calibration) multiplies both kinds. Checked after the first updates.
void expect_layer_frictions(double contact_friction_scale) {
  const Scene s = load_scene_text(kTwoFrictionLayers, "scaled.yaml");
  ASSERT_TRUE(s.cargo && s.liquefaction);
  dem::CargoModel model(*s.cargo);
  liquefaction::CargoLiquefactionDef def = *s.liquefaction;
  def.contact_friction_scale = contact_friction_scale;
  liquefaction::attach_liquefaction(model, def);
  model.advance(20);
  const auto* l = liquefaction::liquefaction_of(model);
  ASSERT_NE(l, nullptr);
  const double s0 = 0.75;  // on the law's exponential part: f(0.75) = 0.40, g(0.75) = 0.45
  const double f0 = liquefaction::friction_from_saturation(s0);
  const double g0 = liquefaction::rolling_friction_from_saturation(s0);
  ASSERT_LT(f0, 0.8);
  ASSERT_LT(g0, 0.6);
  const double c = contact_friction_scale;
  const dem::ParticleArrays& p = model.particles();
  const std::vector<std::size_t>& layer = model.particle_layer();
  ASSERT_EQ(layer.size(), p.size());
  int given = 0, law = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sat = l->saturation()[i];
    const double f = liquefaction::friction_from_saturation(sat);
    const double g = liquefaction::rolling_friction_from_saturation(sat);
    if (layer[i] == 0) {
      ++given;
      EXPECT_NEAR(p.friction[i], c * 0.2 * f / f0, 1e-4 * c * 0.2) << i;
      EXPECT_NEAR(p.rolling_friction[i], c * 0.15 * g / g0, 1e-4 * c * 0.15) << i;
    } else {
      ++law;
      EXPECT_NEAR(p.friction[i], c * f, 1e-4 * c * f) << i;
      EXPECT_NEAR(p.rolling_friction[i], c * g, 1e-4 * c * g) << i;
    }
  }
  EXPECT_GT(given, 0);
  EXPECT_GT(law, 0);
}

TEST(LiquefactionSchema, ExplicitLayerFrictionScalesTheSaturationLaw) {
  expect_layer_frictions(1.0);
}

TEST(LiquefactionSchema, TheContactFrictionScaleMultipliesBothLaws) {
  expect_layer_frictions(3.0);
  liquefaction::CargoLiquefactionDef def;
  for (double bad : {0.0, -1.0, std::nan("")}) {
    def.contact_friction_scale = bad;
    EXPECT_THROW(liquefaction::validate(def), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace holdwatch::scene
