// The README's main job (apps/cantilever/study.toml) run as a study, its rates.json checked
// against theory: energy-norm rates h^1 for T3 and Q4, h^2 for Q9 (smooth solution), at least
// h^1 for linear EFG (first-order consistent; it measures 1.48-1.50 here, superconvergent),
// and a time to the 1 % target for the methods whose levels bracket it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "apps/register_apps.hpp"
#include "framework/study/study.hpp"
#include "tests/support/source_dir.hpp"

namespace xefg {
namespace {

const std::filesystem::path source_dir = xefg::test::source_dir();

TEST(MainJob, CantileverStudyRatesMatchTheTheory) {
  Registries r;
  apps::register_builtin(r);
  const auto out = std::filesystem::temp_directory_path() / "xefg-main-job-test";
  const StudyResult s = run_study(r, source_dir / "apps/cantilever/study.toml", out, {}, false, true);
  EXPECT_EQ(s.n_failed, 0);
  std::ifstream in(out / "rates.json");
  const auto rates = nlohmann::json::parse(in);
  auto last = [&](const char* variant, std::size_t n) {  // the last n rates (asymptotic range)
    std::vector<double> v = rates[variant]["errors.energy_rel"].get<std::vector<double>>();
    EXPECT_GE(v.size(), n) << variant;
    return std::vector<double>(v.end() - static_cast<std::ptrdiff_t>(std::min(n, v.size())), v.end());
  };
  for (const double p : last("fem-q4", 4)) EXPECT_NEAR(p, 1.0, 0.02);
  for (const double p : last("fem-t3", 3)) EXPECT_NEAR(p, 1.0, 0.02);
  for (const double p : last("fem-q9", 3)) EXPECT_NEAR(p, 2.0, 0.02);
  for (const double p : last("efg", 3)) {
    EXPECT_GE(p, 0.98);
    EXPECT_LE(p, 2.0);
  }
  for (const char* variant : {"fem-q4", "fem-q9", "efg"}) {
    ASSERT_TRUE(rates[variant]["time_to_target_s"].is_number()) << variant;
    EXPECT_GT(rates[variant]["time_to_target_s"].get<double>(), 0.0) << variant;
  }
}

}  // namespace
}  // namespace xefg
