// SPDX-License-Identifier: MIT
#include "io/yaml_file.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace hx::io {

struct YamlDocument {
  std::filesystem::path file;
  std::set<std::string> asked;  // key paths, "a.b[2].c"
};

namespace {

// Levenshtein distance, for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

YamlNode::YamlNode(const YAML::Node& node, std::shared_ptr<YamlDocument> document, std::string key_path)
    : node_(node), document_(std::move(document)), key_path_(std::move(key_path)) {}

const std::filesystem::path& YamlNode::file() const { return document_->file; }

std::string YamlNode::childPath(const std::string& key) const {
  std::string path = key_path_.empty() ? key : key_path_ + "." + key;
  document_->asked.insert(path);
  return path;
}

void YamlNode::rejectUnknownKeys() const { rejectUnknownKeys(node_, key_path_); }

void YamlNode::rejectUnknownKeys(const YAML::Node& node, const std::string& path) const {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      rejectUnknownKeys(node[i], path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string child = prefix + key;
    if (document_->asked.count(child)) {
      rejectUnknownKeys(entry.second, child);
      continue;
    }
    // The keys the reader asked for beside this one; the nearest, if it is near.
    std::string nearest, known;
    std::size_t best = std::string::npos;
    for (auto it = document_->asked.lower_bound(prefix);
         it != document_->asked.end() && it->starts_with(prefix); ++it) {
      const std::string sibling = it->substr(prefix.size());
      if (sibling.find_first_of(".[") != std::string::npos) continue;
      known += (known.empty() ? "" : ", ") + sibling;
      const std::size_t distance = editDistance(key, sibling);
      if (distance < best) {
        best = distance;
        nearest = sibling;
      }
    }
    std::string message = path.empty() ? std::string() : path + ": ";
    message.append("unknown key '").append(key).append("'");
    if (!nearest.empty() && best <= std::max<std::size_t>(2, key.size() / 3)) {
      message += " (did you mean '" + nearest + "'?)";
    } else if (!known.empty()) {
      message += "; expected one of " + known;
    }
    const YAML::Mark mark = entry.first.Mark();
    throw FileError({document_->file, mark.line >= 0 ? mark.line + 1 : 1, {}}, message);
  }
}

int YamlNode::line() const {
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 1;
}

void YamlNode::fail(const std::string& message) const {
  throw FileError({document_->file, line(), {}},
                  (key_path_.empty() ? std::string() : key_path_ + ": ") + message);
}

std::string YamlNode::describeValue() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  return "a map";
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with the key '" + key + "', got " + describeValue());
  const std::string path = childPath(key);
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) fail("missing the key '" + key + "'");
  return {child, document_, path};
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  const std::string path = childPath(key);  // asked for, even when absent: a key it knows
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) return std::nullopt;
  return YamlNode(child, document_, path);
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size())
    fail("expected a list with an element " + std::to_string(index));
  return {node_[index], document_, key_path_ + "[" + std::to_string(index) + "]"};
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
    result.emplace_back(key, YamlNode(entry.second, document_, childPath(key)));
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
  auto document = std::make_shared<YamlDocument>(YamlDocument{name, {}});
  try {
    return {YAML::Load(text), document, ""};
  } catch (const YAML::Exception& e) {
    throw FileError(
        {name, e.mark.line >= 0 ? std::optional<std::int64_t>(e.mark.line + 1) : std::nullopt, {}},
        "not valid YAML: " + e.msg);
  }
}

YamlNode loadYamlFile(const std::filesystem::path& file) { return parseYaml(readFile(file), file); }

}  // namespace hx::io
