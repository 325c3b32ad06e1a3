// Strict, schema-driven reading of a YAML mapping: every read names its key path, type and
// allowed range, and finish() refuses any key that no read asked for. The paths of all keys
// read (with defaults or not) are recorded so a test can check them against the template.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/scene_error.hpp"

namespace holdwatch::scene {

struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_inclusive = true;
  bool max_inclusive = true;
  static Range positive() { return {0, 1e300, false, true}; }
  static Range non_negative() { return {0, 1e300, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, false, true}; }
};

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string path, std::set<std::string>* keys_seen);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, Range range = {});
  double required_number(const std::string& key, Range range = {});
  std::optional<double> optional_number(const std::string& key, Range range = {});
  long integer(const std::string& key, long fallback, long min, long max);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  /// One of `choices`; the error lists them.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  std::vector<double> number_list(const std::string& key, Range range = {});
  YamlReader map(const std::string& key);
  std::vector<YamlReader> map_list(const std::string& key);
  /// A list of [y, z] pairs.
  std::vector<std::pair<double, double>> point_list(const std::string& key);
  /// The value as YAML, unchecked (for a file whose values are themselves scene values).
  YAML::Node raw(const std::string& key);
  /// The keys of this mapping in file order (a list or map used as a key is an error).
  std::vector<std::string> keys() const;

  /// Refuses keys that no read asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  /// A key's name; a list or map as the key fails with the reason.
  std::string key_name(const YAML::Node& key) const;
  std::string path_of(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node child(const std::string& key);
  double to_number(const YAML::Node& n, const std::string& path) const;
  void check_range(double v, const Range& r, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string>* keys_seen_;
  std::set<std::string> read_;
};

/// The YAML mapping in the file `path`. Throws SceneError naming the file when it cannot be
/// opened, is not valid YAML or is not a mapping; `what` names the kind of file ("matrix file").
YAML::Node load_yaml_mapping(const std::string& path, const std::string& what);

}  // namespace holdwatch::scene
