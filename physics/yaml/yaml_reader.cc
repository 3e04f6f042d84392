#include "dodge/yaml/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  return std::to_string(mark.line + 1);
}

}  // namespace

std::string DescribeYaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a mapping";
}

YamlFields::YamlFields(const YAML::Node& node, std::string source, std::string path)
    : node_(node), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    const std::string line = LineOf(node_);
    throw InputError(source_ + (line.empty() ? "" : ":" + line) + ": " +
                     (path_.empty() ? std::string("document") : "field '" + path_ + "'") +
                     ": expected a mapping of keys to values, found " + DescribeYaml(node_));
  }
}

YAML::Node YamlFields::ParseDocument(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

YAML::Node YamlFields::LoadFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseDocument(buffer.str(), file);
}

std::string YamlFields::FieldPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlFields::Where(const std::string& key) const {
  const YAML::Node child = node_[key];
  std::string line = child.IsDefined() ? LineOf(child) : LineOf(node_);
  return source_ + (line.empty() ? "" : ":" + line) + ": field '" + FieldPath(key) + "'";
}

void YamlFields::Fail(const std::string& key, const std::string& expected,
                      const std::string& found) const {
  throw InputError(Where(key) + ": expected " + expected + ", found " + found);
}

bool YamlFields::Has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlFields::Get(const std::string& key) {
  read_.insert(key);
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) {
    throw InputError(Where(key) + ": required field is missing");
  }
  return child;
}

YAML::Node YamlFields::Raw(const std::string& key) { return Get(key); }

double YamlFields::ToNumber(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) Fail(key, "a number", DescribeYaml(node));
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "a number", DescribeYaml(node));
  }
  if (!std::isfinite(value)) Fail(key, "a finite number", DescribeYaml(node));
  return value;
}

double YamlFields::Number(const std::string& key) { return ToNumber(Get(key), key); }

double YamlFields::Number(const std::string& key, double default_value) {
  read_.insert(key);
  return Has(key) ? ToNumber(node_[key], key) : default_value;
}

std::vector<double> YamlFields::Numbers(const std::string& key, std::optional<size_t> size) {
  const YAML::Node list = Get(key);
  const std::string expected =
      size ? "a list of " + std::to_string(*size) + " numbers" : std::string("a list of numbers");
  if (!list.IsSequence() || (size && list.size() != *size)) {
    Fail(key, expected, DescribeYaml(list));
  }
  std::vector<double> out;
  out.reserve(list.size());
  for (size_t i = 0; i < list.size(); ++i) {
    out.push_back(ToNumber(list[i], key + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::string YamlFields::String(const std::string& key) {
  const YAML::Node child = Get(key);
  if (!child.IsScalar()) Fail(key, "a string", DescribeYaml(child));
  return child.Scalar();
}

std::string YamlFields::String(const std::string& key, const std::string& default_value) {
  return Has(key) ? String(key) : (read_.insert(key), default_value);
}

bool YamlFields::Bool(const std::string& key, bool default_value) {
  const std::string v = String(key, default_value ? "true" : "false");
  if (v != "true" && v != "false") Fail(key, "true or false", v);
  return v == "true";
}

YamlFields YamlFields::Map(const std::string& key) {
  return YamlFields(Get(key), source_, FieldPath(key));
}

std::vector<YamlFields> YamlFields::MapList(const std::string& key) {
  const YAML::Node list = Get(key);
  if (!list.IsSequence()) Fail(key, "a list", DescribeYaml(list));
  std::vector<YamlFields> out;
  for (size_t i = 0; i < list.size(); ++i) {
    out.emplace_back(list[i], source_, FieldPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void YamlFields::RequireFormat(const std::string& expected) {
  const std::string format = String("format");
  if (format != expected) Fail("format", "'" + expected + "'", "'" + format + "'");
}

void YamlFields::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_.count(key) == 0) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(source_ + ":" + LineOf(entry.first) + ": unknown field '" + FieldPath(key) +
                       "' (known fields here: " + known + ")");
    }
  }
}

}  // namespace dodge
