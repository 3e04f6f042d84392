// A strict reader for one YAML mapping: every field is read through it, so that a missing
// field, a wrong type, a NaN or a key nobody reads becomes an InputError naming the file, the
// line and the dotted field path. Shared by every YAML format of the project.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace dodge {

class YamlFields {
 public:
  // `source` names the file (or "preset 'x'"); `path` is the dotted path of this mapping
  // ("" for the document root). Throws if `node` is not a mapping.
  YamlFields(const YAML::Node& node, std::string source, std::string path = "");

  // Parses a whole document; YAML syntax errors become InputErrors with the line.
  static YAML::Node ParseDocument(const std::string& text, const std::string& source);
  static YAML::Node LoadFile(const std::string& file);

  bool Has(const std::string& key) const;
  double Number(const std::string& key);
  double Number(const std::string& key, double default_value);
  std::vector<double> Numbers(const std::string& key, std::optional<size_t> size = {});
  // A list of exactly N numbers as a vector; the second form returns `default_value` when the
  // key is absent.
  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const std::string& key) {
    const std::vector<double> v = Numbers(key, static_cast<size_t>(N));
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
  }
  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const std::string& key,
                                     const Eigen::Matrix<double, N, 1>& default_value) {
    read_.insert(key);
    return Has(key) ? Vector<N>(key) : default_value;
  }
  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& default_value);
  // `true` or `false` (anything else fails, naming the field); `default_value` when absent.
  bool Bool(const std::string& key, bool default_value);
  YamlFields Map(const std::string& key);
  std::vector<YamlFields> MapList(const std::string& key);
  // The raw node, marked as read (for fields with several accepted forms).
  YAML::Node Raw(const std::string& key);

  // Reads the `format` key and throws unless it equals `expected` ("dodgebench-vehicle/1").
  void RequireFormat(const std::string& expected);

  // Throws if the mapping has a key that was never read, listing the keys that were.
  void Finish() const;

  // "file.yaml:12: field 'rotors[1].position'" for messages about a field's value.
  std::string Where(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& expected,
                         const std::string& found) const;
  const std::string& source() const { return source_; }

 private:
  YAML::Node Get(const std::string& key);
  double ToNumber(const YAML::Node& node, const std::string& key) const;
  std::string FieldPath(const std::string& key) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> read_;
};

// Short rendering of a node for "found ..." in messages.
std::string DescribeYaml(const YAML::Node& node);

}  // namespace dodge
