// Unit tests of the one checkpoint format (framework/io/checkpoint.hpp): the bytes on disk
// against the documented layout (read back here by hand, the FNV-1a 64 checked on the
// published test vectors), exact round trips, bounded sections, and each refusal — missing,
// no checkpoint, an earlier format, another version, a flipped byte, another kind, app or
// scene, a missing or an unknown section — naming the file and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "framework/core/binary_io.hpp"
#include "framework/core/error.hpp"
#include "framework/io/checkpoint.hpp"

namespace xefg {
namespace {

namespace fs = std::filesystem;

constexpr checkpoint::Kind test_kind{"test", "a test run", "set test.checkpoint"};
constexpr checkpoint::Kind other_kind{"other", "another run", "set other.checkpoint"};

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
template <class T>
T value_at(const std::string& bytes, std::size_t at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof(T));
  return v;
}

/// The message of the InputError that f throws ("" when it throws none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("xefg-checkpoint-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "checkpoint.bin";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Sections "numbers" (an int32 and a double vector) and "name" (a string).
  void write_sample(const checkpoint::Kind& kind = test_kind) const {
    checkpoint::Writer w(kind);
    w.section("numbers", [&](std::ostream& out) {
      binary::put(out, std::int32_t{-7});
      binary::put_vector(out, values_);
    });
    w.section("name", [](std::ostream& out) { binary::put_string(out, "billet"); });
    w.write(file_);
  }

  fs::path dir_, file_;
  std::vector<double> values_{0.1, std::nextafter(1.0, 2.0), -0.0, std::numeric_limits<double>::denorm_min()};
};

TEST(Fnv1a64, MatchesThePublishedTestVectors) {
  // Fowler–Noll–Vo test vectors (FNV-1a, 64 bits): the empty string is the offset basis.
  EXPECT_EQ(binary::fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(binary::fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(binary::fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST_F(CheckpointTest, BytesFollowTheDocumentedLayout) {
  {
    const checkpoint::RunScope run({"upsetting", "0123456789abcdef"});
    write_sample();
  }
  const std::string b = bytes_of(file_);
  ASSERT_GT(b.size(), 28u);
  EXPECT_EQ(b.substr(0, 8), "XEFGCKPT");
  EXPECT_EQ(value_at<std::uint32_t>(b, 8), checkpoint::format_version);
  EXPECT_EQ(value_at<std::uint64_t>(b, 12), b.size() - 28);
  EXPECT_EQ(value_at<std::uint64_t>(b, 20), binary::fnv1a_64(std::string_view(b).substr(28)));
  // The header's strings, a uint64 length before each.
  std::size_t at = 28;
  auto next_string = [&] {
    const auto n = value_at<std::uint64_t>(b, at);
    std::string s = b.substr(at + 8, n);
    at += 8 + n;
    return s;
  };
  EXPECT_EQ(next_string(), "test");
  EXPECT_EQ(next_string(), "a test run");
  EXPECT_EQ(next_string(), "upsetting");
  EXPECT_EQ(next_string(), "0123456789abcdef");
  EXPECT_EQ(next_string(), checkpoint::build_id());
  EXPECT_EQ(value_at<std::uint64_t>(b, at), 2u);
  at += 8;
  EXPECT_EQ(next_string(), "numbers");
  const std::string numbers = next_string();
  ASSERT_EQ(numbers.size(), 4 + 8 + 4 * 8u);
  EXPECT_EQ(value_at<std::int32_t>(numbers, 0), -7);
  EXPECT_EQ(value_at<std::uint64_t>(numbers, 4), 4u);
  EXPECT_EQ(next_string(), "name");
  EXPECT_EQ(next_string(), std::string("\x06\0\0\0\0\0\0\0billet", 14));
  EXPECT_EQ(at, b.size());
}

TEST_F(CheckpointTest, RoundTripIsExactAndSectionsAreReadByName) {
  {
    const checkpoint::RunScope run({"sph", "feedfacecafebeef"});
    write_sample();
  }
  const checkpoint::RunScope run({"sph", "feedfacecafebeef"});
  checkpoint::Reader r(file_, test_kind);
  EXPECT_EQ(r.header().app, "sph");
  EXPECT_EQ(r.header().scene_hash, "feedfacecafebeef");
  EXPECT_EQ(r.header().build_id, checkpoint::build_id());
  binary::CheckpointReader name = r.section("name");  // in any order
  EXPECT_EQ(name.get_string("the name"), "billet");
  name.expect_end();
  binary::CheckpointReader numbers = r.section("numbers");
  EXPECT_EQ(numbers.get<std::int32_t>("an int"), -7);
  const std::vector<double> values = numbers.get_vector<double>("the values");
  ASSERT_EQ(values.size(), values_.size());
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(std::memcmp(&values[k], &values_[k], sizeof(double)), 0) << k;  // bit for bit, -0.0 too
  numbers.expect_end();
  r.finish();
}

TEST_F(CheckpointTest, ASectionIsBoundedByItsOwnBytes) {
  write_sample();
  checkpoint::Reader r(file_, test_kind);
  binary::CheckpointReader name = r.section("name");
  name.get_string("the name");
  // The next section's bytes follow in the file, but not in this section.
  const std::string m = refusal([&] { name.get<double>("one more value"); });
  EXPECT_NE(m.find(file_.string() + ": corrupt checkpoint (one more value lies past the end"), std::string::npos) << m;
}

TEST_F(CheckpointTest, IdentityOutsideARunIsNotCompared) {
  write_sample();  // no RunScope: app and scene hash empty
  const checkpoint::RunScope run({"sph", "feedfacecafebeef"});
  EXPECT_NO_THROW(checkpoint::Reader(file_, test_kind));
}

TEST_F(CheckpointTest, RefusesAMissingFileWithTheHint) {
  EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
            "restart: no checkpoint " + file_.string() + " (set test.checkpoint)");
}

TEST_F(CheckpointTest, RefusesAFileThatIsNoCheckpoint) {
  write_bytes(file_, "a text file, not a checkpoint");
  EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
            "restart: " + file_.string() + " is not the checkpoint of a test run (no xefg checkpoint)");
}

TEST_F(CheckpointTest, RefusesTheEarlierPerRunFormats) {
  for (const char* magic : {"XEFGSPH1", "XEFGFRM2"}) {
    write_bytes(file_, std::string(magic) + std::string(40, '\0'));
    const std::string m = refusal([&] { checkpoint::Reader(file_, test_kind); });
    EXPECT_EQ(m, "restart: " + file_.string() + " is a checkpoint of an earlier xefg (format " + magic +
                     "); this xefg reads format version " + std::to_string(checkpoint::format_version) +
                     " (run it again)");
  }
}

TEST_F(CheckpointTest, RefusesAnotherFormatVersion) {
  write_sample();
  std::string b = bytes_of(file_);
  const std::uint32_t version = checkpoint::format_version + 1;
  std::memcpy(b.data() + 8, &version, sizeof version);
  write_bytes(file_, b);
  EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
            "restart: " + file_.string() + " is a checkpoint of format version " + std::to_string(version) +
                "; this xefg reads version " + std::to_string(checkpoint::format_version) + " (run it again)");
}

TEST_F(CheckpointTest, RefusesEveryFlippedPayloadByte) {
  write_sample();
  const std::string good = bytes_of(file_);
  for (std::size_t at = 28; at < good.size(); ++at) {
    std::string b = good;
    b[at] = static_cast<char>(b[at] ^ 0x10);
    write_bytes(file_, b);
    EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
              "restart: " + file_.string() + ": corrupt checkpoint (the checksum does not match the contents)")
        << "byte " << at;
  }
}

TEST_F(CheckpointTest, RefusesATruncatedFile) {
  write_sample();
  const std::string b = bytes_of(file_);
  write_bytes(file_, b.substr(0, b.size() - 1));
  const std::string m = refusal([&] { checkpoint::Reader(file_, test_kind); });
  EXPECT_NE(m.find(": corrupt checkpoint (the payload is " + std::to_string(b.size() - 29) +
                   " bytes, the header says " + std::to_string(b.size() - 28) + ": truncated or extended)"),
            std::string::npos)
      << m;
}

TEST_F(CheckpointTest, RefusesAnotherKindAppOrScene) {
  write_sample(other_kind);
  EXPECT_EQ(
      refusal([&] { checkpoint::Reader(file_, test_kind); }),
      "restart: " + file_.string() + " is not the checkpoint of a test run (it is the checkpoint of another run)");
  {
    const checkpoint::RunScope run({"ring-compression", "1111111111111111"});
    write_sample();
  }
  {
    const checkpoint::RunScope run({"upsetting", "1111111111111111"});
    EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
              "restart: " + file_.string() +
                  " is the checkpoint of the app 'ring-compression', not of this scene's app 'upsetting'");
  }
  const checkpoint::RunScope run({"ring-compression", "2222222222222222"});
  EXPECT_EQ(refusal([&] { checkpoint::Reader(file_, test_kind); }),
            "restart: " + file_.string() +
                " is the checkpoint of another scene (its scene hash 1111111111111111, this scene's "
                "2222222222222222): a restart continues the run that wrote it");
}

TEST_F(CheckpointTest, RefusesAMissingAndAnUnknownSection) {
  write_sample();
  checkpoint::Reader r(file_, test_kind);
  EXPECT_EQ(refusal([&] { r.section("particles"); }),
            "restart: " + file_.string() + ": corrupt checkpoint (no section 'particles')");
  r.section("numbers");
  EXPECT_EQ(refusal([&] { r.finish(); }), "restart: " + file_.string() +
                                              ": corrupt checkpoint (section 'name' is not one that a test run of "
                                              "this xefg reads: a checkpoint of another layout)");
}

TEST_F(CheckpointTest, RunScopeRestoresTheEnclosingRun) {
  EXPECT_TRUE(checkpoint::current_run().app.empty());
  {
    const checkpoint::RunScope outer({"study", "aaaa"});
    {
      const checkpoint::RunScope inner({"sph", "bbbb"});
      EXPECT_EQ(checkpoint::current_run().app, "sph");
    }
    EXPECT_EQ(checkpoint::current_run().scene_hash, "aaaa");
  }
  EXPECT_TRUE(checkpoint::current_run().app.empty());
}

}  // namespace
}  // namespace xefg
