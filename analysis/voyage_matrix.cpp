#include "analysis/voyage_matrix.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "analysis/voyage_scores.hpp"
#include "scene/yaml_reader.hpp"
#include "sim_core/common/random.hpp"

namespace holdwatch::analysis {
namespace {

namespace fs = std::filesystem;
using scene::load_yaml_mapping;
using scene::Range;
using scene::SceneError;
using scene::YamlReader;

std::string number_text(double v, int decimals = -1) {
  char buf[40];
  if (decimals >= 0) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.10g", v);
  }
  return buf;
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// A scene value as override text; `{times_tml: r}` becomes r * TML.
std::string value_text(const YAML::Node& n, const MatrixDef& m, const std::string& path) {
  if (n.IsMap() && n.size() == 1 && n["times_tml"]) {
    if (!(m.tml > 0)) throw SceneError(m.file, path, "times_tml needs the matrix's cargo.tml");
    const YAML::Node r = n["times_tml"];
    double ratio = 0;
    try {
      ratio = r.as<double>();
    } catch (const YAML::Exception&) {
      throw SceneError(m.file, path + ".times_tml", "must be a number");
    }
    if (!(ratio > 0 && ratio < 5))
      throw SceneError(m.file, path + ".times_tml", "must be > 0 and < 5");
    return number_text(ratio * m.tml, 4);
  }
  if (!n) throw SceneError(m.file, path, "needs a value");
  return n.IsNull() ? "null" : yaml_text(n);  // null removes a component (e.g. sensors.imu)
}

std::vector<scene::Override> read_overrides(YamlReader r, const MatrixDef& m) {
  std::vector<scene::Override> out;
  for (const std::string& key : r.keys()) {
    out.push_back({key, value_text(r.raw(key), m, r.path_of(key))});
  }
  return out;
}

bool file_name_safe(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '+';
  });
}

// A label from a value text: letters, digits and '.' kept, the rest dropped.
std::string label_of(const std::string& value) {
  std::string out;
  for (char c : value) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.')
      out += c;
  }
  return out.empty() ? "x" : out;
}

// A name or label read from `key`: file-name safe and not used before in `seen`.
std::string unique_name(YamlReader& r, const std::string& key, std::set<std::string>& seen,
                        const char* what) {
  const std::string name = r.text(key, "");
  if (!file_name_safe(name))
    r.fail(key, std::string("is required: ") + what + " of letters, digits, '_', '.' or '+'");
  if (!seen.insert(name).second) r.fail(key, "'" + name + "' is used twice");
  return name;
}

std::vector<long> read_seeds(YamlReader& seeds, const std::string& key, const MatrixDef& m) {
  std::vector<long> out;
  if (!seeds.has(key))
    seeds.fail(key, "is required: a list of sea seeds or {draw: N, from: [lo, hi], seed: S}");
  const YAML::Node n = seeds.raw(key);
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = seeds.path_of(key) + "[" + std::to_string(i) + "]";
      long v = -1;
      try {
        v = n[i].as<long>();
      } catch (const YAML::Exception&) {
        throw SceneError(m.file, p, "must be an integer seed");
      }
      if (v < 0 || v > 2147483647L) throw SceneError(m.file, p, "must be >= 0 and <= 2147483647");
      out.push_back(v);
    }
  } else if (n.IsMap()) {
    YamlReader d(n, m.file, seeds.path_of(key), nullptr);
    const long count = d.integer("draw", 0, 1, 100000);
    const std::vector<double> range = d.number_list("from", Range::closed(0, 2147483647.0));
    if (range.size() != 2 || !(range[1] > range[0]))
      d.fail("from", "must be [lo, hi] with hi > lo");
    if (range[1] - range[0] < 100.0 * static_cast<double>(count)) {
      d.fail("from",
             "must span at least 100 seeds per seed drawn, so that the draw is a sample of a large "
             "range");
    }
    const long seed = d.integer("seed", 0, 0, 2147483647L);
    if (!d.has("seed")) d.fail("seed", "is required: the draw's own seed");
    d.finish();
    Random rng(static_cast<std::uint64_t>(seed));
    std::set<long> seen;
    while (static_cast<long>(out.size()) < count) {
      const long v = static_cast<long>(std::floor(rng.uniform(range[0], range[1] + 1)));
      if (seen.insert(v).second) out.push_back(v);
    }
  } else {
    seeds.fail(key, "must be a list of sea seeds or {draw: N, from: [lo, hi], seed: S}");
  }
  std::set<long> unique(out.begin(), out.end());
  if (unique.size() != out.size()) seeds.fail(key, "lists a seed twice");
  return out;
}

Axis read_axis(const std::string& name, YamlReader r, const MatrixDef& m) {
  Axis a;
  a.name = name;
  if (!file_name_safe(name)) r.fail("", "axis names must be letters, digits, '_' or '.'");
  const int forms = (r.has("levels") ? 1 : 0) + (r.has("values") ? 1 : 0) +
                    (r.has("uniform") ? 1 : 0) + (r.has("choice") ? 1 : 0);
  if (forms != 1) r.fail("", "an axis has exactly one of levels:, values:, uniform: or choice:");
  if (r.has("levels")) {
    std::set<std::string> labels;
    for (YamlReader lr : r.map_list("levels")) {
      AxisLevel l;
      l.label = unique_name(lr, "label", labels, "a label");
      if (!lr.has("set")) lr.fail("set", "is required: the scene keys this level sets");
      l.overrides = read_overrides(lr.map("set"), m);
      lr.finish();
      a.levels.push_back(l);
    }
  } else {
    const std::string key = r.text("key", "");
    if (key.empty())
      r.fail("key", "is required with values:, uniform: or choice: (the scene key the axis sets)");
    if (r.has("values")) {
      const YAML::Node v = r.raw("values");
      if (!v.IsSequence() || v.size() == 0) r.fail("values", "must be a non-empty list");
      std::set<std::string> labels;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string text =
            value_text(v[i], m, r.path_of("values") + "[" + std::to_string(i) + "]");
        AxisLevel l{label_of(text), {{key, text}}};
        if (!labels.insert(l.label).second)
          r.fail("values", "gives the label '" + l.label + "' twice");
        a.levels.push_back(l);
      }
    } else if (r.has("uniform")) {
      a.drawn = true;
      a.draw.key = key;
      const std::vector<double> range = r.number_list("uniform");
      if (range.size() != 2 || !(range[1] >= range[0]))
        r.fail("uniform", "must be [lo, hi] with hi >= lo");
      a.draw.lo = range[0];
      a.draw.hi = range[1];
      a.draw.decimals = static_cast<int>(r.integer("decimals", 3, 0, 9));
    } else {
      a.drawn = true;
      a.draw.key = key;
      a.draw.uniform = false;
      const YAML::Node v = r.raw("choice");
      if (!v.IsSequence() || v.size() == 0) r.fail("choice", "must be a non-empty list");
      for (std::size_t i = 0; i < v.size(); ++i) {
        a.draw.choices.push_back(
            value_text(v[i], m, r.path_of("choice") + "[" + std::to_string(i) + "]"));
      }
    }
  }
  if (!a.drawn && a.levels.empty()) r.fail("levels", "must not be empty");
  r.finish();
  return a;
}

}  // namespace

const char* to_string(SeedSet s) {
  return s == SeedSet::kCalibration ? "calibration" : "verification";
}

std::uint64_t text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

MatrixDef load_matrix(const std::string& path) {
  MatrixDef m;
  m.file = path;
  const YAML::Node root_node = load_yaml_mapping(path, "matrix file");
  YamlReader root(root_node, path, "", nullptr);
  m.name = root.text("name", "");
  if (!file_name_safe(m.name)) root.fail("name", "is required: letters, digits, '_' or '.'");
  m.description = root.text("description", "");
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  YamlReader scenes = root.map("scenes");
  for (const std::string& key : scenes.keys()) {
    const std::string rel = scenes.text(key, "");
    const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : dir / rel;
    if (!fs::exists(p)) scenes.fail(key, "no scene file at " + p.lexically_normal().string());
    m.scenes[key] = p.lexically_normal().string();
  }
  scenes.finish();
  if (m.scenes.empty()) root.fail("scenes", "is required: name: path of each base scene");
  YamlReader cargo = root.map("cargo");
  m.tml = cargo.number("tml", 0.0, Range::closed(0.0, 1.0));
  cargo.finish();

  YamlReader seeds = root.map("seeds");
  m.calibration = read_seeds(seeds, "calibration", m);
  m.verification = read_seeds(seeds, "verification", m);
  seeds.finish();
  for (long s : m.verification) {
    if (std::find(m.calibration.begin(), m.calibration.end(), s) != m.calibration.end()) {
      throw SceneError(path, "seeds.verification",
                       "seed " + std::to_string(s) +
                           " is also a calibration seed: the two sets must be disjoint");
    }
  }

  YamlReader latency = root.map("latency");
  m.latency_model =
      latency.choice("model", "half_forecast_period", {"half_forecast_period", "fixed"});
  m.latency_fixed_s = latency.number("fixed_s", 0.0, Range::closed(0.0, 3600.0));
  if (m.latency_model != "fixed" && latency.has("fixed_s"))
    latency.fail("fixed_s", "is only used with model: fixed");
  latency.finish();

  std::set<std::string> group_names;
  for (YamlReader g : root.map_list("groups")) {
    RunGroup grp;
    grp.name = unique_name(g, "name", group_names, "a group name");
    grp.scene = g.text("scene", "");
    if (!m.scenes.count(grp.scene)) g.fail("scene", "must name one of the matrix's scenes");
    grp.duration_s = g.required_number("duration_s", Range::closed(1.0, 7.0 * 86400.0));
    YamlReader gs = g.map("seeds");
    grp.calibration_seeds = static_cast<int>(gs.integer("calibration", 0, 0, 100000));
    grp.verification_seeds = static_cast<int>(gs.integer("verification", 0, 0, 100000));
    gs.finish();
    if (grp.calibration_seeds > static_cast<int>(m.calibration.size()))
      g.fail("seeds.calibration", "asks for more seeds than seeds.calibration has");
    if (grp.verification_seeds > static_cast<int>(m.verification.size()))
      g.fail("seeds.verification", "asks for more seeds than seeds.verification has");
    if (grp.calibration_seeds + grp.verification_seeds == 0)
      g.fail("seeds", "the group has no seeds: no runs");
    if (g.has("seed_keys")) {
      const YAML::Node k = g.raw("seed_keys");
      if (!k.IsSequence()) g.fail("seed_keys", "must be a list of scene keys");
      for (std::size_t i = 0; i < k.size(); ++i) {
        const std::string key = "seed_keys[" + std::to_string(i) + "]";
        if (!k[i].IsScalar() || k[i].Scalar().empty())
          g.fail(key, "must be a scene key such as waves.seed");
        grp.seed_keys.push_back(k[i].Scalar());
      }
    } else {
      grp.seed_keys = {"waves.seed"};
    }
    if (g.has("set")) grp.overrides = read_overrides(g.map("set"), m);
    YamlReader axes = g.map("axes");
    for (const std::string& name : axes.keys())
      grp.axes.push_back(read_axis(name, axes.map(name), m));
    axes.finish();
    g.finish();
    m.groups.push_back(grp);
  }
  if (m.groups.empty()) root.fail("groups", "is required: at least one group of runs");

  YamlReader gate = root.map("gate");
  m.gate_set = gate.choice("set", "verification", {"verification", "calibration"});
  const auto names = gate_score_names();
  for (const char* side : {"max", "min"}) {
    YamlReader lim = gate.map(side);
    for (const std::string& key : lim.keys()) {
      if (std::find(names.begin(), names.end(), key) == names.end()) {
        lim.fail(key, "is not a score (see analysis/voyage_scores.hpp for the names)");
      }
      m.gate.push_back({key, std::string(side) == "max", lim.required_number(key)});
    }
    lim.finish();
  }
  gate.finish();
  root.finish();
  return m;
}

std::vector<RunSpec> expand_matrix(const MatrixDef& m) {
  std::vector<RunSpec> out;
  std::set<std::string> ids;
  for (const RunGroup& g : m.groups) {
    // The product of the enumerated axes, the first axis varying slowest.
    std::vector<const Axis*> listed, drawn;
    for (const Axis& a : g.axes) (a.drawn ? drawn : listed).push_back(&a);
    std::vector<std::vector<std::size_t>> combos{{}};
    for (const Axis* a : listed) {
      std::vector<std::vector<std::size_t>> next;
      for (const auto& c : combos) {
        for (std::size_t i = 0; i < a->levels.size(); ++i) {
          next.push_back(c);
          next.back().push_back(i);
        }
      }
      combos = std::move(next);
    }
    for (const auto& combo : combos) {
      for (SeedSet set : {SeedSet::kCalibration, SeedSet::kVerification}) {
        const std::vector<long>& seeds =
            set == SeedSet::kCalibration ? m.calibration : m.verification;
        const int n = set == SeedSet::kCalibration ? g.calibration_seeds : g.verification_seeds;
        for (int s = 0; s < n; ++s) {
          RunSpec r;
          r.group = g.name;
          r.set = set;
          r.seed = seeds[static_cast<std::size_t>(s)];
          r.duration_s = g.duration_s;
          r.base_scene = m.scenes.at(g.scene);
          r.id = g.name + (set == SeedSet::kCalibration ? "-c" : "-v") + std::to_string(r.seed);
          r.overrides = g.overrides;
          for (std::size_t ai = 0; ai < listed.size(); ++ai) {
            const AxisLevel& l = listed[ai]->levels[combo[ai]];
            r.id += "-" + l.label;
            r.labels.emplace_back(listed[ai]->name, l.label);
            r.overrides.insert(r.overrides.end(), l.overrides.begin(), l.overrides.end());
          }
          // Drawn axes: each from its own stream of the run's id, so adding an axis does not
          // change the others' draws.
          for (const Axis* a : drawn) {
            Random rng(text_hash(r.id + "/" + a->name));
            std::string text;
            if (a->draw.uniform) {
              text = number_text(rng.uniform(a->draw.lo, a->draw.hi), a->draw.decimals);
            } else {
              const auto k = static_cast<std::size_t>(rng.uniform() *
                                                      static_cast<double>(a->draw.choices.size()));
              text = a->draw.choices[std::min(k, a->draw.choices.size() - 1)];
            }
            r.labels.emplace_back(a->name, text);
            r.overrides.push_back({a->draw.key, text});
          }
          for (const std::string& key : g.seed_keys)
            r.overrides.push_back({key, std::to_string(r.seed)});
          r.overrides.push_back({"time.duration_s", number_text(g.duration_s)});
          if (!ids.insert(r.id).second) {
            throw SceneError(m.file, "groups", "two runs would have the id " + r.id);
          }
          try {
            r.scene_text = scene::scene_text(r.base_scene, r.overrides);
            const scene::Scene sc = scene::load_scene_text(r.scene_text, r.base_scene);
            if (!sc.hull || !sc.predictor || !sc.waves || !sc.sensors) {
              throw SceneError(r.base_scene, "",
                               "a sweep run needs hull, waves, sensors and predictor components");
            }
          } catch (const SceneError& e) {
            throw SceneError(m.file, "groups." + g.name, "run " + r.id + ": " + e.what());
          }
          out.push_back(std::move(r));
        }
      }
    }
  }
  return out;
}

}  // namespace holdwatch::analysis
