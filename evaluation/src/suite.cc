#include "dodge/evaluation/suite.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <utility>

#include "dodge/evaluation/csv.h"
#include "dodge/evaluation/generator.h"
#include "dodge/physics/errors.h"
#include "dodge/yaml/yaml_reader.h"

namespace dodge {

namespace fs = std::filesystem;

size_t Suite::size() const {
  size_t n = 0;
  for (const auto& e : entries) n += e.count;
  return n;
}

std::string SuiteDir() {
  const char* env = std::getenv("DODGEBENCH_SUITES");
  if (env != nullptr && *env != '\0') return env;
  return DODGE_SOURCE_SUITE_DIR;
}

std::vector<std::string> BuiltinSuites() {
  std::vector<std::string> names;
  if (!fs::is_directory(SuiteDir())) return names;
  for (const auto& f : fs::directory_iterator(SuiteDir())) {
    if (f.path().extension() == ".yaml") names.push_back(f.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Suite LoadSuite(const std::string& file) {
  YamlFields f(YamlFields::LoadFile(file), file);
  f.RequireFormat("dodgebench-suite/1");
  Suite s;
  s.source = file;
  s.name = f.String("name");
  const double version = f.Number("version");
  if (!(version >= 1 && version == std::floor(version) && version <= 1e6))
    f.Fail("version", "a whole number in [1, 1000000]", FormatDouble(version));
  s.version = static_cast<int>(version);
  s.description = f.String("description", "");
  const std::string split = f.String("split");
  if (split == "test")
    s.split = SuiteSplit::kTest;
  else if (split == "train")
    s.split = SuiteSplit::kTrain;
  else if (split != "any")
    f.Fail("split", "test, train or any", "'" + split + "'");
  const std::string dir = fs::path(file).parent_path().string();
  for (YamlFields& e : f.MapList("scenarios")) {
    SuiteEntry entry;
    if (e.Has("file") == e.Has("generate"))
      e.Fail("file", "either 'file' or 'generate'", e.Has("file") ? "both" : "neither");
    if (e.Has("file")) {
      const fs::path p(e.String("file"));
      entry.file = p.is_absolute() ? p.string() : (fs::path(dir.empty() ? "." : dir) / p).string();
      if (!fs::exists(entry.file))
        e.Fail("file", "an existing scenario file", "no file " + entry.file);
    } else {
      YamlFields g = e.Map("generate");
      entry.level = g.String("level");
      entry.environment = g.String("environment", "none");
      const double first = g.Number("first_seed");
      const double count = g.Number("count");
      if (!(first >= 0 && first == std::floor(first) && first < 9e15))
        g.Fail("first_seed", "a whole number >= 0", FormatDouble(first));
      if (!(count >= 1 && count == std::floor(count) && count < 1e7))
        g.Fail("count", "a whole number >= 1", FormatDouble(count));
      entry.first_seed = static_cast<uint64_t>(first);
      entry.count = static_cast<size_t>(count);
      const uint64_t end = entry.first_seed + entry.count;
      if (s.split == SuiteSplit::kTest &&
          !(entry.first_seed >= kFirstTestSeed && end <= kEndTestSeed))
        g.Fail("first_seed", "test seeds within [1000000, 2000000)",
               "seeds " + FormatDouble(first) + " .. " + std::to_string(end - 1));
      if (s.split == SuiteSplit::kTrain && !(end <= kFirstTestSeed))
        g.Fail("first_seed", "training seeds below 1000000 (the test range)",
               "seeds up to " + std::to_string(end - 1));
      g.Finish();
    }
    e.Finish();
    s.entries.push_back(entry);
  }
  f.Finish();
  if (s.entries.empty()) throw InputError(file + ": a suite needs at least one scenario");
  return s;
}

Suite LoadSuiteByName(const std::string& name_or_file) {
  const fs::path builtin = fs::path(SuiteDir()) / (name_or_file + ".yaml");
  if (name_or_file.find('/') == std::string::npos && fs::exists(builtin))
    return LoadSuite(builtin.string());
  if (fs::exists(name_or_file)) return LoadSuite(name_or_file);
  std::string names;
  for (const auto& n : BuiltinSuites()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("suite '" + name_or_file +
                   "': no such file or built-in suite (built-in: " + names + ")");
}

bool IsSuite(const std::string& arg) {
  if (arg.find('/') == std::string::npos && fs::exists(fs::path(SuiteDir()) / (arg + ".yaml")))
    return true;
  if (!fs::is_regular_file(arg)) return false;
  try {
    const YAML::Node doc = YamlFields::LoadFile(arg);
    return doc.IsMap() && doc["format"] && doc["format"].IsScalar() &&
           doc["format"].Scalar() == "dodgebench-suite/1";
  } catch (const InputError&) {
    return false;
  }
}

SuiteItem SuiteScenario(const Suite& suite, size_t index, bool summarize) {
  size_t base = 0;
  for (const SuiteEntry& e : suite.entries) {
    if (index < base + e.count) {
      SuiteItem item;
      item.label = suite.name + "/" + std::to_string(index);
      if (!e.file.empty()) {
        item.scenario = LoadScenario(e.file);
      } else {
        GenerateOptions options;
        options.seed = e.first_seed + (index - base);
        options.environment = e.environment;
        options.summarize = summarize;
        item.seed = options.seed;
        item.scenario = GenerateScenario(LoadLevelByName(e.level), options);
      }
      return item;
    }
    base += e.count;
  }
  throw InputError("suite '" + suite.name + "': no scenario " + std::to_string(index) +
                   " (it has " + std::to_string(suite.size()) + ")");
}

namespace {

class Fnv {
 public:
  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ull;
  }
  void Num(double x) {
    uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    Bytes(&bits, sizeof bits);
  }
  void Vec(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) Num(v(i));
  }
  void Quat(const Eigen::Quaterniond& q) {
    for (int i = 0; i < 4; ++i) Num(q.coeffs()(i));
  }
  void Str(const std::string& s) {
    Num(static_cast<double>(s.size()));
    Bytes(s.data(), s.size());
  }
  uint64_t value() const { return h_; }
  void set_value(uint64_t h) { h_ = h; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ull;
};

// h.Str(bytes) for an environment file's content: remembered per state and content, since every
// scenario of a suite hashes the same file (357 kB for the forest) from the same state.
void HashEnvironmentBytes(Fnv* h, std::string bytes) {
  static std::mutex mutex;
  static std::map<std::pair<uint64_t, std::string>, uint64_t> cache;
  std::pair<uint64_t, std::string> key(h->value(), std::move(bytes));
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto hit = cache.find(key);
    if (hit != cache.end()) {
      h->set_value(hit->second);
      return;
    }
  }
  h->Str(key.second);
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() > 64) cache.clear();  // a process hashes few distinct files
  cache.emplace(std::move(key), h->value());
}

}  // namespace

uint64_t Fingerprint(const Scenario& s) {
  Fnv h;
  h.Str(s.environment
            ? (s.environment->name.empty() ? fs::path(s.environment->file).filename().string()
                                           : s.environment->name)
            : "none");
  if (s.environment) {
    // The mesh itself, so that a changed environment file changes the fingerprint.
    std::ifstream in(s.environment->file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    HashEnvironmentBytes(&h, std::move(bytes));
    h.Num(s.environment->options.scale);
  }
  h.Vec(s.bounds.min);
  h.Vec(s.bounds.max);
  h.Vec(s.start.position_min);
  h.Vec(s.start.position_max);
  h.Num(s.start.yaw_min);
  h.Num(s.start.yaw_max);
  h.Num(s.start.motors == StartMotors::kHover ? 1 : 0);
  h.Num(s.goal_x);
  h.Num(s.time_limit);
  for (const ObstacleSpec& o : s.obstacles) {
    const MotionSpec& m = o.motion_spec;
    h.Str(o.id);
    h.Str(o.shape.type_name());
    h.Num(o.shape.radius());
    h.Vec(o.shape.size());
    h.Num(o.shape.length());
    h.Str(fs::path(o.mesh_file).filename().string());
    h.Str(MotionTypeName(m.type));
    h.Vec(m.position);
    h.Quat(m.orientation);
    h.Vec(m.velocity);
    h.Vec(m.angular_velocity);
    if (m.reflect_in) {
      h.Vec(m.reflect_in->min);
      h.Vec(m.reflect_in->max);
    }
    h.Vec(m.amplitude);
    h.Vec(m.angular_frequency);
    h.Vec(m.phase);
    h.Num(m.launch_time);
    h.Num(m.gravity);
    h.Num(m.absent_before_launch);
    if (m.bounce) {
      h.Num((*m.bounce)(0));
      h.Num((*m.bounce)(1));
    }
    h.Num(static_cast<double>(m.ends));
    h.Num(m.time_offset);
    for (const PoseSample& r : m.rows) {
      h.Num(r.t);
      h.Vec(r.p_WO);
      h.Quat(r.q_WO);
      h.Num(r.present);
    }
  }
  return h.value();
}

}  // namespace dodge
