// Unit tests of what issue 27 added to run folders and messages: escaped and cut user text
// (shown), the atomic writer's temporary pattern and manifest, continuable schema keys, and a
// RunFolder's clearing, setting aside, restoring and lock.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/schema.hpp"
#include "framework/study/run_scene.hpp"

namespace xefg {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("xefg-run-folder-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(Shown, EscapesControlCharactersAndKeepsUtf8Whole) {
  EXPECT_EQ(shown(std::string("a\x1b]0;x\x07") + std::string(1, '\0') + "b"), "a\\u001b]0;x\\u0007\\u0000b");
  EXPECT_EQ(shown("\xc2\x9b"
                  "2J"),
            "\\u009b2J");  // C1 CSI in UTF-8
  EXPECT_EQ(shown("ключ"), "ключ");
  // 119 ASCII letters and a two-byte letter: the cut at 120 bytes does not split it.
  // (Built through a stream: GCC 12's -Warray-bounds misfires on operator+ of a long
  // std::string under the sanitizer build.)
  std::ostringstream text, expected;
  text << std::string(119, 'x') << "ключ";
  expected << std::string(119, 'x') << "... (" << text.str().size() << " characters)";
  EXPECT_EQ(shown(text.str()), expected.str());
}

TEST(AtomicFile, TemporaryNamesAreTheWritersOwnPattern) {
  EXPECT_TRUE(is_temporary_name(temporary_sibling("out/summary.json").filename().string()));
  EXPECT_TRUE(is_temporary_name(".particles_3.vtp.tmp.1234.7"));
  EXPECT_TRUE(is_temporary_name(".cantilever.vtu.tmp.12345"));
  EXPECT_FALSE(is_temporary_name("notes.tmp.txt"));
  EXPECT_FALSE(is_temporary_name("my.tmp.d"));
  EXPECT_FALSE(is_temporary_name(".a.tmp.12x"));
  EXPECT_FALSE(is_temporary_name(".a.tmp."));
}

TEST(Schema, ContinuableKeysIncludeThoseOfContinuableSections) {
  Schema time("time");
  time.add_double("end", 1.0, "end").continuable();
  time.add_double("step", 0.0, "step");
  Schema output("output");
  output.add_bool("vtk", true, "vtk");
  Schema scene;
  scene.add_section("time", time, "time");
  scene.add_section("output", output, "output").continuable();
  scene.add_int("n", 1, "n");
  EXPECT_TRUE(scene.is_continuable("time.end"));
  EXPECT_FALSE(scene.is_continuable("time.step"));
  EXPECT_TRUE(scene.is_continuable("output.vtk"));
  EXPECT_FALSE(scene.is_continuable("n"));
  EXPECT_FALSE(scene.is_continuable("unknown.key"));
}

TEST_F(RunFolderTest, ClearsOnlyWhatItsManifestListsAndKeepsTheUsersFiles) {
  {
    RunFolder folder(dir_, false, false, {});
    write_file_atomically(dir_ / "sub" / "a.csv", [](std::ostream& os) { os << "1\n"; });
    EXPECT_EQ(folder.files_written(), 1u);
  }
  ASSERT_EQ(read_manifest(dir_).size(), 1u);
  EXPECT_EQ(read_manifest(dir_).front(), fs::path("sub") / "a.csv");
  write_text(dir_ / ".a.csv.tmp.99.1", "stale");
  { RunFolder again(dir_, false, false, {}); }
  EXPECT_FALSE(fs::exists(dir_ / "sub"));  // cleared, and its emptied folder with it
  EXPECT_FALSE(fs::exists(dir_ / ".a.csv.tmp.99.1"));
  write_text(dir_ / "notes.tmp.txt", "mine");
  EXPECT_THROW(RunFolder(dir_, false, false, {}), InputError);
  EXPECT_TRUE(fs::exists(dir_ / "notes.tmp.txt"));
}

TEST_F(RunFolderTest, ARunRecordOfAnXefgBeforeTheManifestIsRecognised) {
  write_text(dir_ / "run.json", R"({"scene": "a.toml", "overrides": []})");
  write_text(dir_ / "summary.json", R"({"not": "ours"})");
  EXPECT_THROW(RunFolder(dir_, false, false, {}), InputError);  // summary.json names no scene
  write_text(dir_ / "summary.json", R"({"status": "ok", "scene": "a.toml"})");
  { RunFolder folder(dir_, false, false, {}); }
  EXPECT_FALSE(fs::exists(dir_ / "run.json"));
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));
}

TEST_F(RunFolderTest, RestoreBringsTheEarlierRunBack) {
  {
    RunFolder folder(dir_, false, false, {});
    write_file_atomically(dir_ / "summary.json", [](std::ostream& os) { os << "old"; });
  }
  {
    RunFolder folder(dir_, false, false, {});
    EXPECT_FALSE(fs::exists(dir_ / "summary.json"));  // set aside
    write_file_atomically(dir_ / "run.json", [](std::ostream& os) { os << "new"; });
    folder.restore_earlier();
  }
  std::ifstream in(dir_ / "summary.json");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  EXPECT_FALSE(fs::exists(dir_ / "run.json"));
  EXPECT_FALSE(fs::exists(dir_ / ".xefg-previous"));
}

// The message of the InputError taking the folder throws ("" when it does not). Without
// force, so that a missing check can never clear a real folder here.
std::string refusal(const fs::path& out, const std::vector<fs::path>& inputs = {}) {
  try {
    const RunFolder folder(out, false, true, inputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST_F(RunFolderTest, ASecondHolderAndDangerousTargetsAreRefused) {
  const RunFolder first(dir_, false, false, {});
  EXPECT_NE(refusal(dir_).find("is in use by another xefg run"), std::string::npos) << refusal(dir_);
  EXPECT_NE(refusal("/").find("is the root folder"), std::string::npos);
  EXPECT_NE(refusal(".").find("is the current directory or one of its parents"), std::string::npos);
  EXPECT_NE(refusal(dir_.parent_path(), {dir_ / "scene.toml"}).find("holds the run's input"), std::string::npos);
}

}  // namespace
}  // namespace xefg
