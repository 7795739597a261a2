// Unit tests of framework/io: atomic writes, CSV, JSON, VTU and PVD output.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/json_file.hpp"
#include "framework/io/vtk_output.hpp"

namespace xefg {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> file_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Each test gets its own empty scratch directory, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("xefg_test_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
};

// Two triangles sharing the diagonal of the unit square.
VtkGrid two_triangles() {
  VtkGrid g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  g.add_cell(vtk_cell_type::triangle, {0, 1, 2});
  g.add_cell(vtk_cell_type::triangle, {0, 2, 3});
  g.point_data.push_back({"displacement", 3, {0, 0, 0, 0.1, 0, 0, 0.1, 0.2, 0, 0, 0.2, 0}});
  g.point_data.push_back({"temperature", 1, {1.5, 2.5, 3.5, 1e-300}});
  g.cell_data.push_back({"material_id", 1, {7, 8}});
  return g;
}

using AtomicFileTest = IoTest;

TEST_F(AtomicFileTest, TemporarySiblingIsHiddenInTheSameDirectoryAndUnique) {
  const fs::path target = dir_ / "result.csv";
  const fs::path a = temporary_sibling(target);
  const fs::path b = temporary_sibling(target);
  EXPECT_EQ(a.parent_path(), dir_);
  EXPECT_EQ(a.filename().string().rfind(".result.csv.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << a;
  EXPECT_NE(a, b);
  EXPECT_FALSE(fs::exists(a));
  EXPECT_THROW(temporary_sibling(dir_ / ".."), Error);
}

TEST_F(AtomicFileTest, ReplacesContentsAndLeavesNoTemporary) {
  const fs::path target = dir_ / "out.txt";
  write_file_atomically(target, [](std::ostream& out) { out << "first version\n"; });
  EXPECT_EQ(read_text(target), "first version\n");
  write_file_atomically(target, [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(read_text(target), "second");
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, CreatesMissingParentDirectories) {
  const fs::path target = dir_ / "a" / "b" / "out.txt";
  write_file_atomically(target, [](std::ostream& out) { out << 42; });
  EXPECT_EQ(read_text(target), "42");
}

TEST_F(AtomicFileTest, WriterThatThrowsLeavesOldFileAndNoTemporary) {
  const fs::path target = dir_ / "summary.json";
  write_file_atomically(target, [](std::ostream& out) { out << "old contents"; });
  EXPECT_THROW(write_file_atomically(target,
                                     [](std::ostream& out) {
                                       out << "half of the new cont";
                                       out.flush();
                                       throw std::runtime_error("solver diverged");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(target), "old contents");
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileTest, UnwritableLocationThrowsErrorNamingThePath) {
  const fs::path blocker = dir_ / "not_a_dir";
  write_file_atomically(blocker, [](std::ostream& out) { out << "x"; });
  const fs::path target = blocker / "out.txt";  // parent is a regular file
  try {
    write_file_atomically(target, [](std::ostream& out) { out << "x"; });
    FAIL() << "expected xefg::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"not_a_dir"});
}

TEST_F(AtomicFileTest, WriteViaTemporaryRenamesAndCleansUpOnFailure) {
  const fs::path target = dir_ / "lib_output.dat";
  write_via_temporary(target, [](const fs::path& tmp) {
    EXPECT_NE(tmp, fs::path());
    std::ofstream(tmp) << "from a library";
  });
  EXPECT_EQ(read_text(target), "from a library");
  EXPECT_THROW(write_via_temporary(target,
                                   [](const fs::path& tmp) {
                                     std::ofstream(tmp) << "partial";
                                     throw Error("library failed");
                                   }),
               Error);
  EXPECT_THROW(write_via_temporary(target, [](const fs::path&) {}), Error);  // no file made
  EXPECT_EQ(read_text(target), "from a library");
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"lib_output.dat"});
}

TEST_F(AtomicFileTest, RenameAtomicallyFromMovesAndReportsMissingSource) {
  const fs::path tmp = temporary_sibling(dir_ / "final.txt");
  std::ofstream(tmp) << "done";
  rename_atomically_from(tmp, dir_ / "final.txt");
  EXPECT_EQ(read_text(dir_ / "final.txt"), "done");
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_THROW(rename_atomically_from(dir_ / "missing", dir_ / "final.txt"), Error);
  EXPECT_EQ(read_text(dir_ / "final.txt"), "done");
}

TEST(FormatNumber, IsShortestAndRoundTrips) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(-2.5e-12), "-2.5e-12");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  for (const double x : {1.0 / 3.0, std::numbers::pi, 6.02214076e23, std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::max(), std::nextafter(1.0, 2.0)}) {
    EXPECT_EQ(std::stod(format_number(x)), x) << format_number(x);
  }
}

TEST(CsvEscape, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_escape("plain"), "plain");
  EXPECT_EQ(csv_escape(""), "");
  EXPECT_EQ(csv_escape("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_escape("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_escape("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_escape("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_escape(" padded"), "\" padded\"");
}

using CsvTableTest = IoTest;

TEST_F(CsvTableTest, FormatsHeaderRowsAndQuoting) {
  CsvTable table({"method", "h", "error, energy"});
  table.add_row({"efg", "0.5", "1e-3"});
  table.add_row({"fem \"q4\"", "0.25", "x\ny"});
  table.add_row_values({1.0, 0.1, 1.0 / 3.0});
  EXPECT_EQ(table.n_rows(), 3u);
  EXPECT_EQ(table.to_string(),
            "method,h,\"error, energy\"\n"
            "efg,0.5,1e-3\n"
            "\"fem \"\"q4\"\"\",0.25,\"x\ny\"\n"
            "1,0.1,0.3333333333333333\n");
  const fs::path path = dir_ / "rates.csv";
  table.write(path);
  EXPECT_EQ(read_text(path), table.to_string());
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"rates.csv"});
}

TEST(CsvTable, RejectsRowsOfTheWrongSizeAndEmptyHeaders) {
  CsvTable table({"a", "b"});
  EXPECT_THROW(table.add_row({"1"}), Error);
  EXPECT_THROW(table.add_row_values({1.0, 2.0, 3.0}), Error);
  EXPECT_EQ(table.n_rows(), 0u);
  EXPECT_THROW(CsvTable(std::vector<std::string>{}), Error);
}

using JsonFileTest = IoTest;

TEST_F(JsonFileTest, RoundTripsAndIsPrettyPrinted) {
  const nlohmann::json value = {{"method", "efg"},
                                {"n_dofs", 1234},
                                {"errors", {0.5, 0.125, 1.0 / 3.0}},
                                {"nested", {{"ok", true}, {"label", "ü, \"quoted\""}}}};
  const fs::path path = dir_ / "out" / "summary.json";
  write_json(path, value);
  EXPECT_EQ(read_json(path), value);
  const std::string text = read_text(path);
  EXPECT_NE(text.find("\n  \"method\": \"efg\""), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(file_names(dir_ / "out"), std::vector<std::string>{"summary.json"});
}

TEST_F(JsonFileTest, NonFiniteNumbersBecomeNull) {
  const nlohmann::json value = {{"nan", std::numeric_limits<double>::quiet_NaN()},
                                {"inf", std::numeric_limits<double>::infinity()},
                                {"finite", 2.5}};
  const fs::path path = dir_ / "nan.json";
  write_json(path, value);
  const nlohmann::json back = read_json(path);  // would throw if the file were invalid JSON
  EXPECT_TRUE(back.at("nan").is_null());
  EXPECT_TRUE(back.at("inf").is_null());
  EXPECT_EQ(back.at("finite").get<double>(), 2.5);
  EXPECT_EQ(read_text(path).find("NaN"), std::string::npos);
}

TEST_F(JsonFileTest, ReadErrorsNameTheFile) {
  const fs::path bad = dir_ / "bad.json";
  std::ofstream(bad) << "{\n  \"a\": 1,\n  oops\n}\n";
  try {
    read_json(bad);
    FAIL() << "expected xefg::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  try {
    read_json(dir_ / "missing.json");
    FAIL() << "expected xefg::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_json(dir_), Error);
}

using VtkOutputTest = IoTest;

TEST_F(VtkOutputTest, WritesTwoTriangleGridWithData) {
  const VtkGrid grid = two_triangles();
  const fs::path path = dir_ / "vtk" / "mesh.vtu";
  write_vtu(path, grid);
  const std::string text = read_text(path);
  EXPECT_TRUE(text.rfind("<?xml", 0) == 0 || text.rfind("<VTKFile", 0) == 0) << text.substr(0, 80);
  EXPECT_NE(text.find("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfPoints=\"4\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  for (const char* name : {"displacement", "temperature", "material_id"}) {
    EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  }
  EXPECT_EQ(file_names(dir_ / "vtk"), std::vector<std::string>{"mesh.vtu"});
}

TEST_F(VtkOutputTest, ReadBackGivesTheSameGrid) {
  const VtkGrid grid = two_triangles();
  const fs::path path = dir_ / "mesh.vtu";
  write_vtu(path, grid);
  const VtkGrid back = read_vtu(path);
  EXPECT_EQ(back.points, grid.points);
  EXPECT_EQ(back.cell_types, grid.cell_types);
  EXPECT_EQ(back.offsets, grid.offsets);
  EXPECT_EQ(back.connectivity, grid.connectivity);
  ASSERT_EQ(back.point_data.size(), 2u);
  EXPECT_EQ(back.point_data[0].name, "displacement");
  EXPECT_EQ(back.point_data[0].n_components, 3);
  EXPECT_EQ(back.point_data[0].values, grid.point_data[0].values);
  EXPECT_EQ(back.point_data[1].values, grid.point_data[1].values);  // bit-exact doubles
  ASSERT_EQ(back.cell_data.size(), 1u);
  EXPECT_EQ(back.cell_data[0].name, "material_id");
  EXPECT_EQ(back.cell_data[0].values, grid.cell_data[0].values);
}

TEST_F(VtkOutputTest, PointCloudAndQuadraticCellsAreWritten) {
  VtkGrid cloud;
  for (int i = 0; i < 5; ++i) {
    cloud.points.push_back({0.25 * i, 0, 0});
    cloud.add_cell(vtk_cell_type::vertex, {i});
  }
  cloud.point_data.push_back({"h", 1, {1, 2, 3, 4, 5}});
  write_vtu(dir_ / "cloud.vtu", cloud);
  EXPECT_EQ(read_vtu(dir_ / "cloud.vtu").n_cells(), 5u);

  VtkGrid q9;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) q9.points.push_back({0.5 * i, 0.5 * j, 0});
  }
  q9.add_cell(vtk_cell_type::biquadratic_quad, {0, 2, 8, 6, 1, 5, 7, 3, 4});
  write_vtu(dir_ / "q9.vtu", q9);
  EXPECT_EQ(read_vtu(dir_ / "q9.vtu").cell_types, std::vector<int>{28});
}

TEST_F(VtkOutputTest, InvalidGridsThrowAndWriteNothing) {
  const fs::path path = dir_ / "bad.vtu";
  VtkGrid out_of_range = two_triangles();
  out_of_range.connectivity[4] = 4;  // only points 0..3 exist
  try {
    write_vtu(path, out_of_range);
    FAIL() << "expected xefg::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.vtu"), std::string::npos) << what;
    EXPECT_NE(what.find("out of range"), std::string::npos) << what;
  }

  VtkGrid short_array = two_triangles();
  short_array.point_data[1].values.pop_back();
  EXPECT_THROW(write_vtu(path, short_array), Error);

  VtkGrid bad_offsets = two_triangles();
  bad_offsets.offsets = {0, 3};
  EXPECT_THROW(write_vtu(path, bad_offsets), Error);

  VtkGrid wrong_node_count = two_triangles();
  wrong_node_count.cell_types[0] = vtk_cell_type::quad;  // 3 nodes given, a quad needs 4
  EXPECT_THROW(write_vtu(path, wrong_node_count), Error);

  VtkGrid duplicate_name = two_triangles();
  duplicate_name.point_data[1].name = "displacement";
  EXPECT_THROW(write_vtu(path, duplicate_name), Error);

  EXPECT_NO_THROW(check_vtk_grid(two_triangles()));
  EXPECT_NO_THROW(check_vtk_grid(VtkGrid{}));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VtkOutputTest, ReadVtuRejectsFilesThatAreNotVtu) {
  std::ofstream(dir_ / "not.vtu") << "hello";
  EXPECT_THROW(read_vtu(dir_ / "not.vtu"), Error);
  EXPECT_THROW(read_vtu(dir_ / "missing.vtu"), Error);
}

TEST_F(VtkOutputTest, PvdSeriesListsFilesWithTimesRelativeToItsDirectory) {
  const fs::path out = dir_ / "run";
  PvdSeries series(out / "solution.pvd");
  const std::vector<double> times = {0.0, 0.5, 1e-3};
  for (std::size_t k = 0; k < times.size(); ++k) {
    const fs::path vtu = out / "steps" / ("u_" + std::to_string(k) + ".vtu");
    write_vtu(vtu, two_triangles());
    series.add(times[k], vtu);
  }
  EXPECT_EQ(series.size(), 3u);
  series.write();
  const std::string text = read_text(out / "solution.pvd");
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("timestep=\"0\" group=\"\" part=\"0\" file=\"steps/u_0.vtu\""), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"steps/u_1.vtu\""), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"0.001\" group=\"\" part=\"0\" file=\"steps/u_2.vtu\""), std::string::npos) << text;
  EXPECT_LT(text.find("u_0.vtu"), text.find("u_1.vtu"));
  EXPECT_NE(text.find("</Collection>\n</VTKFile>\n"), std::string::npos);
  // Every listed file exists relative to the .pvd directory.
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(out / "steps" / ("u_" + std::to_string(k) + ".vtu")));
  EXPECT_THROW(series.add(std::nan(""), out / "x.vtu"), Error);
  EXPECT_EQ(file_names(out), (std::vector<std::string>{"solution.pvd", "steps"}));
}

}  // namespace
}  // namespace xefg

namespace xefg {
namespace {

// A write that runs out of space names the file and the system's reason (here the file-size
// limit, EFBIG, standing in for a full disk), never "unknown I/O error"; nothing is left behind.
TEST(AtomicFile, AFailedWriteSaysWhyAndLeavesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / ("xefg-atomic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_file_atomically(dir / "summary.json", [](std::ostream& out) { out << std::string(100000, 'x'); });
  } catch (const Error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(message.find("summary.json"), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(message.find("unknown I/O error"), std::string::npos) << message;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace xefg
