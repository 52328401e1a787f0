// SPDX-License-Identifier: MIT
#include "io/yaml_file.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace hx::io {

YamlNode::YamlNode(const YAML::Node& node, std::shared_ptr<const std::filesystem::path> file,
                   std::string key_path)
    : node_(node), file_(std::move(file)), key_path_(std::move(key_path)) {}

int YamlNode::line() const {
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 1;
}

void YamlNode::fail(const std::string& message) const {
  throw FileError({*file_, line(), {}}, (key_path_.empty() ? std::string() : key_path_ + ": ") + message);
}

std::string YamlNode::describeValue() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  return "a map";
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with the key '" + key + "', got " + describeValue());
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) fail("missing the key '" + key + "'");
  return {child, file_, key_path_.empty() ? key : key_path_ + "." + key};
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) return std::nullopt;
  return YamlNode(child, file_, key_path_.empty() ? key : key_path_ + "." + key);
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size())
    fail("expected a list with an element " + std::to_string(index));
  return {node_[index], file_, key_path_ + "[" + std::to_string(index) + "]"};
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describeValue());
  const std::string& text = node_.Scalar();
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0.0;
  in >> value;
  if (in.fail() || !in.eof() || !std::isfinite(value))
    fail("expected a finite number, got " + describeValue());
  return value;
}

double YamlNode::asDouble(double lower, double upper) const {
  const double value = asDouble();
  if (value < lower || value > upper) {
    std::ostringstream range;
    range << "expected a number from " << lower << " to " << upper << ", got " << describeValue();
    fail(range.str());
  }
  return value;
}

long long YamlNode::asInteger(long long lower, long long upper) const {
  if (!node_.IsScalar()) fail("expected a whole number, got " + describeValue());
  std::istringstream in(node_.Scalar());
  long long value = 0;
  in >> value;
  if (in.fail() || !in.eof()) fail("expected a whole number, got " + describeValue());
  if (value < lower || value > upper) {
    fail("expected a whole number from " + std::to_string(lower) + " to " + std::to_string(upper) + ", got " +
         describeValue());
  }
  return value;
}

bool YamlNode::asBool() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false, got " + describeValue());
  return value;
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a text, got " + describeValue());
  return node_.Scalar();
}

std::vector<double> YamlNode::asDoubles(std::optional<std::size_t> count) const {
  if (!node_.IsSequence() || (count && node_.size() != *count)) {
    fail("expected a list of " + (count ? std::to_string(*count) + " " : std::string()) + "numbers, got " +
         describeValue());
  }
  std::vector<double> values;
  values.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) values.push_back(at(i).asDouble());
  return values;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (isNull()) return {};
  if (!node_.IsMap()) fail("expected a map, got " + describeValue());
  std::vector<std::pair<std::string, YamlNode>> result;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    result.emplace_back(key, YamlNode(entry.second, file_, key_path_.empty() ? key : key_path_ + "." + key));
  }
  return result;
}

std::vector<YamlNode> YamlNode::elements() const {
  if (isNull()) return {};
  if (!node_.IsSequence()) fail("expected a list, got " + describeValue());
  std::vector<YamlNode> result;
  for (std::size_t i = 0; i < node_.size(); ++i) result.push_back(at(i));
  return result;
}

YamlNode parseYaml(const std::string& text, const std::filesystem::path& name) {
  auto file = std::make_shared<const std::filesystem::path>(name);
  try {
    return {YAML::Load(text), file, ""};
  } catch (const YAML::Exception& e) {
    throw FileError(
        {name, e.mark.line >= 0 ? std::optional<std::int64_t>(e.mark.line + 1) : std::nullopt, {}},
        "not valid YAML: " + e.msg);
  }
}

YamlNode loadYamlFile(const std::filesystem::path& file) { return parseYaml(readFile(file), file); }

}  // namespace hx::io
