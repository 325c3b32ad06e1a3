#include "scene/yaml_reader.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim_core/common/format.hpp"

namespace holdwatch::scene {
namespace {

std::string describe(const Range& r) {
  std::string lo = r.min <= -1e300 ? "" : (r.min_inclusive ? ">= " : "> ") + fmt(r.min);
  std::string hi = r.max >= 1e300 ? "" : (r.max_inclusive ? "<= " : "< ") + fmt(r.max);
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path,
                       std::set<std::string>* keys_seen)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      keys_seen_(keys_seen) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw SceneError(file_, path_, "must be a mapping of keys to values");
  }
}

std::string YamlReader::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlReader::fail(const std::string& key, const std::string& reason) const {
  throw SceneError(file_, key.empty() ? path_ : path_of(key), reason);
}

bool YamlReader::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node YamlReader::child(const std::string& key) {
  read_.insert(key);
  if (keys_seen_) keys_seen_->insert(path_of(key));
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

double YamlReader::to_number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) throw SceneError(file_, path, "must be a number");
  const std::string s = n.Scalar();
  // yaml-cpp would accept .inf/.nan; the scene schema never does.
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw SceneError(file_, path, "must be a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) throw SceneError(file_, path, "must be finite, got '" + s + "'");
  return v;
}

void YamlReader::check_range(double v, const Range& r, const std::string& key) const {
  const bool low_ok = r.min_inclusive ? v >= r.min : v > r.min;
  const bool high_ok = r.max_inclusive ? v <= r.max : v < r.max;
  if (!low_ok || !high_ok) fail(key, "must be " + describe(r) + ", got " + fmt(v));
}

double YamlReader::number(const std::string& key, double fallback, Range range) {
  const auto v = optional_number(key, range);
  return v ? *v : fallback;
}

std::optional<double> YamlReader::optional_number(const std::string& key, Range range) {
  const YAML::Node n = child(key);
  if (!n || n.IsNull()) return std::nullopt;
  const double v = to_number(n, path_of(key));
  check_range(v, range, key);
  return v;
}

double YamlReader::required_number(const std::string& key, Range range) {
  const auto v = optional_number(key, range);
  if (!v) fail(key, "is required");
  return *v;
}

long YamlReader::integer(const std::string& key, long fallback, long min, long max) {
  const YAML::Node n = child(key);
  if (!n || n.IsNull()) return fallback;
  long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    fail(key, "must be an integer");
  }
  if (v < min || v > max) {
    fail(key, "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                  std::to_string(v));
  }
  return v;
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = child(key);
  if (!n || n.IsNull()) return fallback;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false");
  }
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) {
  const YAML::Node n = child(key);
  if (!n || n.IsNull()) return fallback;
  if (!n.IsScalar()) fail(key, "must be a string");
  return n.Scalar();
}

std::string YamlReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
  const std::string v = text(key, fallback);
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + ", got '" + v + "'");
}

std::vector<double> YamlReader::number_list(const std::string& key, Range range) {
  const YAML::Node n = child(key);
  std::vector<double> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "must be a list of numbers");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = path_of(key) + "[" + std::to_string(i) + "]";
    const double v = to_number(n[i], p);
    const bool low_ok = range.min_inclusive ? v >= range.min : v > range.min;
    const bool high_ok = range.max_inclusive ? v <= range.max : v < range.max;
    if (!low_ok || !high_ok)
      throw SceneError(file_, p, "must be " + describe(range) + ", got " + fmt(v));
    out.push_back(v);
  }
  return out;
}

YamlReader YamlReader::map(const std::string& key) {
  const YAML::Node n = child(key);
  if (n && !n.IsNull() && !n.IsMap()) fail(key, "must be a mapping of keys to values");
  return YamlReader(n, file_, path_of(key), keys_seen_);
}

std::vector<YamlReader> YamlReader::map_list(const std::string& key) {
  const YAML::Node n = child(key);
  std::vector<YamlReader> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "must be a list of mappings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = path_of(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw SceneError(file_, p, "must be a mapping of keys to values");
    // List items share the template path without an index.
    out.emplace_back(n[i], file_, p, keys_seen_);
  }
  return out;
}

YAML::Node YamlReader::raw(const std::string& key) {
  return child(key);
}

std::string YamlReader::key_name(const YAML::Node& key) const {
  if (key.IsScalar()) return key.Scalar();
  // A list or map as a key (`{a: 1}: 2`, or a typo that makes one): yaml-cpp allows it.
  std::string shown = YAML::Dump(key);
  if (shown.size() > 40) shown = shown.substr(0, 40) + "...";
  fail(shown, "is not a key name (a key is a word, not a list or a map)");
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(key_name(kv.first));
  return out;
}

std::vector<std::pair<double, double>> YamlReader::point_list(const std::string& key) {
  const YAML::Node n = child(key);
  std::vector<std::pair<double, double>> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "must be a list of [y, z] points");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = path_of(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) throw SceneError(file_, p, "must be a [y, z] pair");
    out.emplace_back(to_number(n[i][0], p + "[0]"), to_number(n[i][1], p + "[1]"));
  }
  return out;
}

void YamlReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = key_name(kv.first);
    // A key set to null (e.g. by --set key=null) counts as not given.
    if (!read_.count(key) && !kv.second.IsNull())
      fail(key, "unknown key (see launch_configs/scene_template.yaml)");
  }
}

YAML::Node load_yaml_mapping(const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw SceneError(path, "", "cannot open the " + what);
  } catch (const YAML::Exception& e) {
    throw SceneError(path, "",
                     "not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  if (!root.IsMap()) throw SceneError(path, "", "a " + what + " must be a YAML mapping");
  return root;
}

}  // namespace holdwatch::scene
