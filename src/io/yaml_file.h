// SPDX-License-Identifier: MIT
/// @file Reading YAML data files (models, profiles, calibrations, scenarios) with errors
/// that name the file, the line and what was expected.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/transform.h"

namespace hx::io {

/// What the nodes of one document share: its file, and every key a reader asked for.
struct YamlDocument;

/// One node of a YAML document, which remembers its file and its key path so that every
/// error reads "<file>:<line>: <key path>: expected ..., got ...". The document remembers
/// the keys its reader asks for (found or not), so that a key it never asked for, a typo,
/// can be named: rejectUnknownKeys().
class YamlNode {
 public:
  YamlNode(const YAML::Node& node, std::shared_ptr<YamlDocument> document, std::string key_path);

  /// The child under `key`.
  /// @throws hx::FileError when this is not a map or the key is missing.
  YamlNode operator[](const std::string& key) const;
  /// The child under `key`, if there is one.
  std::optional<YamlNode> find(const std::string& key) const;
  /// The i-th element of a sequence.
  YamlNode at(std::size_t index) const;

  bool isSequence() const { return node_.IsSequence(); }
  bool isMap() const { return node_.IsMap(); }
  bool isNull() const { return !node_.IsDefined() || node_.IsNull(); }
  std::size_t size() const { return node_.size(); }

  /// A finite number. @throws hx::FileError otherwise.
  double asDouble() const;
  /// A finite number within [lower, upper].
  double asDouble(double lower, double upper) const;
  /// A whole number within [lower, upper].
  long long asInteger(long long lower, long long upper) const;
  bool asBool() const;
  std::string asString() const;
  /// A sequence of finite numbers; of exactly `count` when count is given.
  std::vector<double> asDoubles(std::optional<std::size_t> count = std::nullopt) const;
  Vector3 asVector3() const { return vector3(asDoubles(3)); }
  /// The entries of a map, in file order.
  std::vector<std::pair<std::string, YamlNode>> entries() const;
  /// The elements of a sequence.
  std::vector<YamlNode> elements() const;

  /// The 1-based line of this node in its file.
  int line() const;
  const std::filesystem::path& file() const;
  /// @throws hx::FileError "<file>:<line>: <key path>: <message>".
  [[noreturn]] void fail(const std::string& message) const;
  /// Call when the reader is done: every key below this node must be one it asked for.
  /// @throws hx::FileError naming the file, the line and the key, with the nearest key the
  ///   reader knows there ("unknown key 'pace_mm_sec' (did you mean 'pace_mm_s'?)").
  void rejectUnknownKeys() const;

 private:
  static Vector3 vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
  std::string describeValue() const;

  std::string childPath(const std::string& key) const;
  void rejectUnknownKeys(const YAML::Node& node, const std::string& path) const;

  YAML::Node node_;
  std::shared_ptr<YamlDocument> document_;
  std::string key_path_;
};

/// Reads and parses a YAML file. @throws hx::FileError when it cannot be read or parsed.
YamlNode loadYamlFile(const std::filesystem::path& file);
/// Parses YAML text; `name` stands for the file in error messages.
YamlNode parseYaml(const std::string& text, const std::filesystem::path& name);

}  // namespace hx::io
