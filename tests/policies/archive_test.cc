// Policy archives checked at load: the zip members' CRC-32, truncation, the metadata's ranges, the
// network's contract (output shape, recurrent or not, the run's control rate) and the SHA-256
// that the run header records.
#include "dodge/policies/archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/script.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../evaluation/test_files.h"
#include "dodge/evaluation/run.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/errors.h"
#include "dodge/policies/load.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const VehicleParams& Drone() {
  static const VehicleParams v = VehicleParams::Preset("dodgedrone");
  return v;
}

std::string LoadError(const std::string& spec) {
  try {
    LoadPolicy(spec, Drone());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string MetadataError(const std::string& text) {
  try {
    ParsePolicyMetadata(text, "m.pt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string ReadBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// Where a member's data starts in a zip archive: after its local header (signature, 26 bytes,
// name, extra field).
size_t MemberData(const std::string& zip, const std::string& name) {
  const std::string local = std::string("PK\x03\x04", 4);
  for (size_t at = zip.find(local); at != std::string::npos; at = zip.find(local, at + 1)) {
    auto u16 = [&](size_t i) {
      return static_cast<size_t>(static_cast<uint8_t>(zip[i])) |
             (static_cast<size_t>(static_cast<uint8_t>(zip[i + 1])) << 8);
    };
    const size_t n = u16(at + 26), extra = u16(at + 28);
    if (zip.compare(at + 30, n, name) == 0) return at + 30 + n + extra;
  }
  ADD_FAILURE() << "no member " << name;
  return 0;
}

std::string Meta(bool recurrent, const std::string& extra = "") {
  return std::string(
             "{\"format\": \"dodgebench-policy/1\", \"name\": \"m\", \"action\": \"ctbr\", "
             "\"control_hz\": 50, \"recurrent\": ") +
         (recurrent ? "true" : "false") + ", " + extra +
         " \"observation\": [{\"component\": \"position\"}, {\"component\": \"velocity\", "
         "\"frame\": \"world\"}], \"obs_dim\": 6}";
}

std::string SaveModule(const testing::TempDir& dir, const std::string& file,
                       const std::string& code, const std::string& meta) {
  torch::jit::Module m("Policy");
  m.register_buffer("w", torch::ones({5, 4}));
  m.define(code);
  torch::jit::ExtraFilesMap extra{{"dodgebench.json", meta}};
  m.save(dir.File(file), extra);
  return dir.File(file);
}

const std::string kHover = R"(
def forward(self, obs):
    return torch.cat([obs[:, 0:1] * 0.0 + 9.8066, obs[:, 0:3] * 0.0], 1)
)";

TEST(Archive, Sha256OfKnownVectors) {
  // FIPS 180-4's examples (one block, two blocks, a million bytes) and the empty message.
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Lengths around the padding's edge (55, 56 and 64 bytes), from sha256sum.
  EXPECT_EQ(Sha256Hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(Sha256Hex(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(Sha256Hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(Crc32("123456789"), 0xcbf43926u);
}

TEST(Archive, ShippedArchivesPassAndGiveTheirSha256) {
  const std::string file = std::string(DODGE_SOURCE_DIR) + "/assets/policies/teacher.pt";
  EXPECT_EQ(CheckZipArchive(file), Sha256Hex(ReadBytes(file)));
  EXPECT_EQ(LoadPolicy(file, Drone())->spec().sha256, Sha256Hex(ReadBytes(file)));
}

TEST(Archive, ADamagedMemberIsRefusedByName) {
  testing::TempDir dir;
  const std::string teacher =
      ReadBytes(std::string(DODGE_SOURCE_DIR) + "/assets/policies/teacher.pt");
  // A stored member (a tensor's bytes) and a deflated one (the module's code).
  std::string stored = teacher;
  stored[MemberData(stored, "teacher-lookahead-env.pt/data/3") + 1] ^= 0x40;
  WriteBytes(dir.File("stored.pt"), stored);
  EXPECT_THAT(LoadError(dir.File("stored.pt")),
              HasSubstr(dir.File("stored.pt") +
                        ": member teacher-lookahead-env.pt/data/3 is damaged (CRC 0x"));
  std::string deflated = teacher;
  deflated[MemberData(deflated, "teacher-lookahead-env.pt/code/__torch__.py") + 200] ^= 0x01;
  WriteBytes(dir.File("deflated.pt"), deflated);
  EXPECT_THAT(LoadError(dir.File("deflated.pt")),
              HasSubstr(dir.File("deflated.pt") +
                        ": member teacher-lookahead-env.pt/code/__torch__.py is damaged ("));
}

TEST(Archive, ATruncatedArchiveIsRefusedWithoutABacktrace) {
  testing::TempDir dir;
  const std::string teacher =
      ReadBytes(std::string(DODGE_SOURCE_DIR) + "/assets/policies/teacher.pt");
  for (size_t keep : {teacher.size() / 2, teacher.size() - 10, size_t{10}}) {
    WriteBytes(dir.File("cut.pt"), teacher.substr(0, keep));
    const std::string e = LoadError(dir.File("cut.pt"));
    EXPECT_THAT(e, HasSubstr(dir.File("cut.pt") + ": ")) << keep;
    EXPECT_THAT(e, HasSubstr("truncated")) << keep;
  }
  // A zip whose members check out but which LibTorch cannot read: LibTorch's message, its first
  // line only (no C++ backtrace), naming the file.
  const std::string name = "x/version", data = "3\n";
  const uint32_t crc = Crc32(data);
  auto u16 = [](uint32_t v) { return std::string{char(v & 0xff), char((v >> 8) & 0xff)}; };
  auto u32 = [&](uint32_t v) { return u16(v & 0xffff) + u16(v >> 16); };
  const std::string local = std::string("PK\x03\x04", 4) + u16(20) + u16(0) + u16(0) + u32(0) +
                            u32(crc) + u32(2) + u32(2) + u16(uint32_t(name.size())) + u16(0) +
                            name + data;
  const std::string central = std::string("PK\x01\x02", 4) + u16(20) + u16(20) + u16(0) + u16(0) +
                              u32(0) + u32(crc) + u32(2) + u32(2) + u16(uint32_t(name.size())) +
                              u16(0) + u16(0) + u16(0) + u16(0) + u32(0) + u32(0) + name;
  const std::string end = std::string("PK\x05\x06", 4) + u16(0) + u16(0) + u16(1) + u16(1) +
                          u32(uint32_t(central.size())) + u32(uint32_t(local.size())) + u16(0);
  WriteBytes(dir.File("odd.pt"), local + central + end);
  EXPECT_NO_THROW(CheckZipArchive(dir.File("odd.pt")));
  const std::string e = LoadError(dir.File("odd.pt"));
  EXPECT_THAT(e, HasSubstr(dir.File("odd.pt") + ": not a TorchScript archive LibTorch can load: "));
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_THAT(e, Not(HasSubstr("Exception raised from")));
}

TEST(Archive, MetadataNumbersHaveRanges) {
  EXPECT_EQ(MetadataError(Meta(false)), "(no error)");
  EXPECT_THAT(MetadataError(Meta(false, "\"action_delay_steps\": 1e9,")),
              HasSubstr("m.pt: metadata: action_delay_steps is '1e9'; allowed: 0..50"));
  EXPECT_THAT(MetadataError(Meta(false, "\"action_delay_steps\": 1.5,")),
              HasSubstr("action_delay_steps is '1.5'; allowed: 0..50, a whole number"));
  EXPECT_THAT(MetadataError(Meta(false, "\"action_delay_steps\": -1,")),
              HasSubstr("action_delay_steps is '-1'"));
  EXPECT_THAT(MetadataError(Meta(false, "\"vehicle_assumed\": {\"mass_kg\": \"heavy\"},")),
              HasSubstr("vehicle_assumed.mass_kg is 'heavy'; allowed: (0, 1000]"));
  EXPECT_THAT(MetadataError(Meta(false, "\"vehicle_assumed\": {\"mass_kg\": 0},")),
              HasSubstr("vehicle_assumed.mass_kg is '0'"));
  EXPECT_THAT(MetadataError(Meta(false, "\"vehicle_assumed\": {\"mass_kg\": [1]},")),
              HasSubstr("vehicle_assumed.mass_kg is '[1]'"));
  std::string recurrent = Meta(false);
  recurrent.replace(recurrent.find("\"recurrent\": false"), 18, "\"recurrent\": 3");
  EXPECT_THAT(MetadataError(recurrent), HasSubstr("recurrent must be true or false, found '3'"));
  std::string hz = Meta(false);
  hz.replace(hz.find("\"control_hz\": 50"), 16, "\"control_hz\": 1e6");
  EXPECT_THAT(MetadataError(hz), HasSubstr("control_hz is '1e6'; allowed: (0, 1000]"));
  hz.replace(hz.find("1e6"), 3, "nan");
  EXPECT_THAT(MetadataError(hz), HasSubstr("control_hz is 'nan'"));
  std::string dim = Meta(false);
  dim.replace(dim.find("\"obs_dim\": 6"), 12, "\"obs_dim\": 1e300");
  EXPECT_THAT(MetadataError(dim), HasSubstr("obs_dim is '1e300'; allowed: 1..1048576"));
  // Through the loader: the archive's name leads.
  testing::TempDir dir;
  const std::string file =
      SaveModule(dir, "delay.pt", kHover, Meta(false, "\"action_delay_steps\": 1e9,"));
  EXPECT_THAT(LoadError(file), HasSubstr(file + ": metadata: action_delay_steps is '1e9'"));
  const std::string shapes =
      SaveModule(dir, "shapes.pt",
                 "\ndef forward(self, obs, state: List[Tensor]):\n"
                 "    return torch.cat([obs[:, 0:1] * 0.0 + 9.8, obs[:, 0:3] * 0.0], 1), state\n",
                 Meta(true, "\"state_shapes\": [[1, 1, 1e9]],"));
  EXPECT_THAT(LoadError(shapes), HasSubstr("state_shapes: size '1e9' out of range"));
}

TEST(Archive, AnUnknownObservationPresetNamesTheArchive) {
  std::string meta = Meta(false);
  const size_t from = meta.find("\"observation\": [");
  meta.replace(from, meta.find("], \"obs_dim\"") + 1 - from, "\"observation\": \"no-such-preset\"");
  meta.replace(meta.find(", \"obs_dim\": 6"), 14, "");
  EXPECT_THAT(MetadataError(meta),
              HasSubstr("m.pt: metadata: observation: observation preset 'no-such-preset': "
                        "expected one of dodgedrone-v1"));
  testing::TempDir dir;
  const std::string file = SaveModule(dir, "preset.pt", kHover, meta);
  EXPECT_THAT(LoadError(file),
              HasSubstr(file + ": metadata: observation: observation preset 'no-such-preset'"));
}

TEST(Archive, TheOutputMustBeABatchOfCommands) {
  testing::TempDir dir;
  EXPECT_THAT(
      LoadError(SaveModule(dir, "flat.pt", "\ndef forward(self, obs):\n    return obs[0, 0:4]\n",
                           Meta(false))),
      HasSubstr("forward returned shape [4]; expected [1, 4]"));
  EXPECT_THAT(LoadError(SaveModule(dir, "wide.pt",
                                   "\ndef forward(self, obs):\n    return obs[:, 0:4].reshape(1, "
                                   "1, 4)\n",
                                   Meta(false))),
              HasSubstr("forward returned shape [1, 1, 4]; expected [1, 4]"));
  EXPECT_EQ(LoadError(SaveModule(dir, "good.pt", kHover, Meta(false))), "(no error)");
}

TEST(Archive, RecurrentMustMatchForward) {
  testing::TempDir dir;
  const std::string lstm =
      "\ndef forward(self, obs, state: List[Tensor]):\n"
      "    return torch.cat([obs[:, 0:1] * 0.0 + 9.8, obs[:, 0:3] * 0.0], 1), state\n";
  const std::string e = LoadError(SaveModule(dir, "lstm.pt", lstm, Meta(false)));
  EXPECT_THAT(e, HasSubstr("lstm.pt: metadata says recurrent: false but forward() takes a state "
                           "(forward(obs, state))"));
  EXPECT_THAT(e, Not(HasSubstr("Exception raised from")));
  EXPECT_THAT(
      LoadError(SaveModule(dir, "mlp.pt", kHover, Meta(true, "\"state_shapes\": [[1, 1, 4]],"))),
      HasSubstr("mlp.pt: metadata says recurrent: true but forward() takes no state"));
  const auto p = LoadPolicy(
      SaveModule(dir, "ok.pt", lstm, Meta(true, "\"state_shapes\": [[1, 1, 4]],")), Drone());
  ASSERT_EQ(p->spec().state_shapes.size(), 1u);
  EXPECT_EQ(p->spec().state_shapes[0], (std::vector<int64_t>{1, 1, 4}));
}

TEST(Archive, AShapeErrorKeepsTheWholeMismatch) {
  // A long expression on the failing line makes TorchScript's traceback long: the mismatch
  // itself comes after it.
  testing::TempDir dir;
  const std::string code =
      "\ndef forward(self, obs):\n    return torch.mm(obs * 1.0 + obs * 0.0 + obs * 0.0 + obs * "
      "0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + "
      "obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * "
      "0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0 + obs * 0.0, self.w)\n";
  const std::string e = LoadError(SaveModule(dir, "mm.pt", code, Meta(false)));
  EXPECT_THAT(e, HasSubstr("does not accept the observation its metadata declares (6 values"));
  EXPECT_THAT(e, HasSubstr("mat1 and mat2 shapes cannot be multiplied (1x6 and 5x4)")) << e;
  EXPECT_THAT(e, Not(HasSubstr("Exception raised from")));
}

TEST(Archive, ThePoliciesRateMustBeTheRuns) {
  PolicySpec spec;
  spec.control_hz = 100;
  EXPECT_THAT(
      [&] {
        try {
          CheckControlRate(spec, "fast.pt", 50);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string("(no error)");
      }(),
      HasSubstr("fast.pt: the policy runs at 100 Hz (its control_hz); this run flies at 50 Hz: "
                "run it with --control-hz 100"));
  EXPECT_NO_THROW(CheckControlRate(spec, "fast.pt", 100));
  EXPECT_THROW(CheckControlRate(spec, "fast.pt", 0), InputError);
}

TEST(Archive, TheRunHeaderRecordsTheArchivesSha256) {
  testing::TempDir dir;
  const std::string file = SaveModule(dir, "hover.pt", kHover, Meta(false));
  RunConfig config;
  Suite suite = LoadSuiteByName("dodgedrone-medium");
  suite.entries.front().count = 1;
  suite.entries.resize(1);
  config.suites.push_back(suite);
  config.threads = 1;
  config.progress = false;
  config.out_dir = dir.File("run");
  NamedPolicy p{"hover.pt", LoadPolicy(file, Drone()), 1};
  ASSERT_EQ(p.policy->spec().sha256, Sha256Hex(ReadBytes(file)));
  RunBenchmark(config, {p}, Drone());
  const std::string episodes = ReadBytes(dir.File("run/episodes.csv"));
  EXPECT_THAT(episodes, HasSubstr("\n# policy hover.pt: m, observation custom (6 values), 50 Hz, "
                                  "action delay 1 steps, sha256 " +
                                  Sha256Hex(ReadBytes(file)) + ", privilege state\n"));
  // And resuming checks it: the same run resumes.
  config.resume = true;
  EXPECT_NO_THROW(RunBenchmark(config, {p}, Drone()));
}

}  // namespace
}  // namespace dodge
