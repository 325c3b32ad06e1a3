// A scene file as loaded: the components it names and their definitions. A component that the
// file does not name stays empty and is never built (mission: "leave out what a scene does not
// need").
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim_core/coupled/ship_cargo.hpp"
#include "sim_core/dem/cargo_scene.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"
#include "sim_core/predictor/predictor.hpp"
#include "sim_core/sensors/sensor_models.hpp"

namespace holdwatch::scene {

class YamlReader;

struct OutputsDef {
  bool plot = true;       ///< write plot.png next to the CSV
  bool snapshots = true;  ///< write particle snapshots when time.snapshot_interval_s > 0
};

/// The `hull:` component (scene/ship_schema.cpp). prescribed: the hold follows `motion:`;
/// dynamic: the hull rolls, two-way coupled with one cargo model per entry of `holds`.
struct HullComponent {
  enum class Type { kPrescribed, kDynamic };
  Type type = Type::kPrescribed;
  std::string ship_name;                ///< "custom" or the data set (e.g. "supramax_s1")
  coupled::ShipDef ship;                ///< the loaded ship (dynamic)
  std::vector<coupled::HoldDef> holds;  ///< one cargo model each, from `cargo:` and the hold's keys
  double roll_period = 0.0;             ///< natural roll period of the loaded ship [s]
};

/// The `sensors:` component (scene/sensor_schema.cpp): what the simulator measures. Needs a dynamic
/// hull; pore-pressure sensors refer to its holds by number (1 = the first entry of hull.holds).
struct SensorsComponent {
  std::optional<sensors::ImuDef> imu;                     ///< the hull IMU; empty = none
  std::vector<sensors::PressureSensorDef> pore_pressure;  ///< transducers, any hold
};

struct Scene {
  std::string file;  ///< path it was loaded from
  std::string name;
  std::string description;
  std::optional<dem::CargoSceneDef> cargo;  ///< the cargo DEM component
  /// The liquefaction model of the cargo (top-level `liquefaction:`); absent = dry cargo.
  std::optional<liquefaction::CargoLiquefactionDef> liquefaction;
  std::optional<HullComponent> hull;        ///< the hull component
  std::optional<coupled::WavesDef> waves;   ///< the waves component (needs a dynamic hull)
  std::optional<SensorsComponent> sensors;  ///< the sensors component (needs a dynamic hull)
  /// The predictor component (scene/predictor_schema.cpp): monitored holds, reduced model,
  /// assimilation, forecast and alert thresholds. Needs a dynamic hull (the ship's stability).
  std::optional<predictor::PredictorDef> predictor;
  OutputsDef outputs;
  std::set<std::string> keys_read;  ///< every key path the loader looked at
};

/// Reads the top-level `liquefaction:` component of a scene (scene/liquefaction_schema.cpp):
/// empty when the file does not name it; refused (SceneError) without a cargo component, with an
/// initial saturation above S_sat, or with any out-of-range value.
std::optional<liquefaction::CargoLiquefactionDef> read_liquefaction(
    YamlReader& root, const std::optional<dem::CargoSceneDef>& cargo);
/// Reads the `hull:` and `waves:` components into `scene` (after its cargo); a component the file
/// does not name stays empty. Throws SceneError with the key path (scene/ship_schema.cpp).
void read_ship_components(YamlReader& root, Scene& scene);
/// Reads the `predictor:` component into `scene` (after the ship components).
void read_predictor(YamlReader& root, Scene& scene);

/// Reads the `sensors:` component (after the hull): empty when the file does not name it; refused
/// (SceneError) without a dynamic hull, for a hold the hull does not have, a position outside the
/// hold section, a duplicate (hold, index) or any out-of-range value.
std::optional<SensorsComponent> read_sensors(YamlReader& root, const Scene& scene);

/// One "--set a.b.c=value" override.
struct Override {
  std::string key_path;
  std::string value;
};
/// Parses "a.b.c=value"; throws std::invalid_argument when there is no '='.
Override parse_override(const std::string& text);

/// Loads and validates a scene. Throws SceneError (file, key path, reason) on any problem:
/// unknown keys, wrong types, non-finite or out-of-range values, inconsistent geometry,
/// particles that do not fit, a time step above the stability limit.
Scene load_scene(const std::string& path, const std::vector<Override>& overrides = {});

/// The scene file's YAML with the overrides applied, as one self-contained text (what a sweep
/// stores beside each run; load it with load_scene_text under the same path). Throws SceneError
/// for an unreadable file or a bad override; the scene itself is validated by loading the text.
std::string scene_text(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from YAML text (tests); `file` names it in errors and resolves relative paths.
Scene load_scene_text(const std::string& yaml, const std::string& file,
                      const std::vector<Override>& overrides = {});

/// The two calibrated scales of a coarse-grained bed (analysis/coarse_graining.hpp): 1 is the
/// simulator's own value.
struct CoarseGrainingScales {
  double hardening = 1;  ///< multiplies K_G^p [-]
  double friction = 1;   ///< multiplies the contact friction laws [-]
};

/// The scales a bed of disks `radius_ratio` times the full bed's takes from a coarse-graining rule
/// file: a fitted level's, or between two fitted ones linear in ln(scale) against ln(ratio).
/// Empty when the ratio lies outside the fitted levels (a rule is not extrapolated). Throws
/// SceneError naming the file and the key for an unreadable or invalid rule.
std::optional<CoarseGrainingScales> coarse_graining_scales(const std::string& rule_file,
                                                           double radius_ratio);

}  // namespace holdwatch::scene
