// SPH scenes against published data: the dam-break surge front against DualSPHysics' curve
// (../shared/references/sph.md, DualSPHysics 5.4 at dp = 0.01 m) and the hydrostatic tank's
// pressure against rho0 g (H - y).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

// dp = 0.02 m (6,368 particles), leapfrog, alpha = 0.01: the reference run's artificial viscosity
// alpha h c0 / 8 (DualSPHysics at dp = 0.01 with alpha = 0.02; the scene's header). Measured
// (2026-12-17): behind DualSPHysics' curve by 0.014, 0.029, 0.029, 0.031, 0.037, 0.035 m at
// t = 0.1 ... 0.6 s; with alpha = 0.02 by 0.018 ... 0.051 m (0.6 s outside the 0.05 m band).
TEST(SphScenes, DamBreakFrontFollowsDualSphysics) {
  // The leapfrog: the same front as ARKODE's Heun-Euler to 8e-6 m (papers/dam-break-2d), in half the time.
  const auto summary = run(source_dir / "apps/sph/dam-break.toml", {"output.vtk=false", "time.method=leapfrog"});
  const auto front = read_csv_columns(last_run_folder / "front.csv");
  const std::map<double, double> dualsphysics{{0.1, 1.130}, {0.2, 1.443}, {0.3, 1.859},
                                              {0.4, 2.360}, {0.5, 2.928}, {0.6, 3.550}};
  const auto& t = front.at("t_s");
  const auto& x = front.at("x_m");
  int compared = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    for (const auto& [time, reference] : dualsphysics)
      if (std::abs(t[k] - time) < 1e-9) {
        EXPECT_NEAR(x[k], reference, 0.05) << "t = " << time;
        ++compared;
      }
  EXPECT_EQ(compared, 6);
  for (std::size_t k = 1; k < x.size(); ++k) EXPECT_GE(x[k], x[k - 1] - 1e-12) << "the front moves forward";
  // Viscous work goes to internal energy (7c): the total is conserved up to δ-SPH's density
  // diffusion, which exchanges no energy.
  EXPECT_LT(summary["energy_drift_rel"].get<double>(), 1e-5);
}

// Probes at y = 0.1, 0.25, 0.4 m in 0.5 m of water, over 3 ... 6 s (leapfrog): each within 2 %
// of rho0 g (H - y) on average and settled, its spread below 2 % of it. Measured +1.8 %, +1.1 %,
// +1.1 %, spreads 0.1 ... 0.9 %. With Molteni & Colagrossi's delta-SPH the column drifts instead
// (-5.4 % at y = 0.1 by 6 s): the test runs both and needs the difference.
TEST(SphScenes, HydrostaticPressureMatchesRhoGDepthAfterSettling) {
  const auto check = [](const std::vector<std::string>& extra, double tolerance) {
    std::vector<std::string> sets{"time.end=6", "output.vtk=false", "time.method=leapfrog"};
    sets.insert(sets.end(), extra.begin(), extra.end());
    run(source_dir / "apps/sph/hydrostatic.toml", sets);
    const auto probes = read_csv_columns(last_run_folder / "probes.csv");
    const auto& t = probes.at("t_s");
    double worst = 0.0;
    for (const double y : {0.1, 0.25, 0.4}) {
      std::ostringstream name;
      name << "p_y" << y << "_Pa";
      const auto& p = probes.at(name.str());
      const double exact = 1000.0 * 9.81 * (0.5 - y);
      double sum = 0.0, lo = 1e300, hi = -1e300;
      int count = 0;
      for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= 3.0) sum += p[k], ++count, lo = std::min(lo, p[k]), hi = std::max(hi, p[k]);
      worst = std::max(worst, std::abs(sum / count / exact - 1.0));
      if (tolerance > 0.0) {
        EXPECT_NEAR(sum / count / exact, 1.0, tolerance) << "y = " << y;
        EXPECT_LT((hi - lo) / exact, tolerance) << "y = " << y << ": not settled";
      }
    }
    return worst;
  };
  check({}, 0.02);
  EXPECT_GT(check({"sph.delta_form=molteni"}, 0.0), 0.03);  // the drift the Fourtakas form removes
}

// Every kernel, momentum form, correction and time integrator holds the still column: the
// mid-depth probe (y = 0.25 m, exact 2452.5 Pa) averaged over 0.1 ... 0.6 s. Measured: 2425
// (normalised) ... 2448 Pa (quintic). Plain density summation is not for free surfaces (the
// surface particles' deficient sums compress the column: +14.6 % measured); the expansion test
// checks it. The normalised form divides by the Shepard sum and so does not conserve energy.
TEST(SphScenes, EveryOptionHoldsTheHydrostaticColumn) {
  const std::vector<std::vector<std::string>> options{
      {},
      {"sph.kernel=cubic_spline", "sph.cslh=1.3"},
      {"sph.kernel=quartic_spline", "sph.cslh=1.3"},
      {"sph.kernel=quintic_spline", "sph.cslh=1.0"},
      {"sph.form=standard"},
      {"sph.form=symmetric"},
      {"sph.form=normalised"},
      {"sph.kernel_correction=true"},
      {"sph.variable_h=true"},
      {"sph.beta=1.0"},
      {"time.method=bogacki_shampine"},
      {"time.method=zonneveld"},
      {"time.method=dormand_prince"},
      {"time.method=leapfrog"},
      {"material[0].eos=mie_gruneisen"},
      {"sph.delta_form=molteni"},
  };
  for (const auto& option : options) {
    // Half the tank's width (probe at its middle): the same column at 60 % of the cost.
    // and the dam break's h = sqrt(2) d0.
    std::vector<std::string> sets{"time.end=0.6",
                                  "output.vtk=false",
                                  "block[0].box=[0,0,0.5,0.5]",
                                  "block[1].box=[0,0,0.5,0.7]",
                                  "probe[1].at=[0.25,0.25]",
                                  "sph.cslh=1.4142135623731"};
    sets.insert(sets.end(), option.begin(), option.end());
    const auto summary = run(source_dir / "apps/sph/hydrostatic.toml", sets);
    const std::string what = option.empty() ? "defaults" : option.front();
    EXPECT_EQ(summary["status"], "ok") << what;
    if (summary["status"] != "ok") continue;
    const auto probes = read_csv_columns(last_run_folder / "probes.csv");
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < probes.at("t_s").size(); ++k)
      if (probes.at("t_s")[k] >= 0.1) sum += probes.at("p_y0.25_Pa")[k], ++count;
    std::cerr << what << ": mean p = " << sum / count << " Pa\n";
    EXPECT_NEAR(sum / count / 2452.5, 1.0, 0.03) << what;
    if (what != "sph.form=normalised") {
      // The still tank's kinetic energy is spurious (about 1e-4 J), so the drift is measured
      // against the potential energy (613 J): measured below 1e-8 of it.
      const auto energy = read_csv_columns(last_run_folder / "energy.csv");
      double drift = 0.0;
      for (const double total : energy.at("total_J"))
        drift = std::max(drift, std::abs(total - energy.at("total_J")[0]));
      EXPECT_LT(drift / std::abs(energy.at("potential_J")[0]), 1e-6) << what;
    }
  }
}

// Free expansion to 1.8 times the spacing (measured: 19.13 neighbours at the start; 18.94 with
// variable h, 3.92 with fixed h).
TEST(SphScenes, VariableHKeepsTheNeighboursThatFixedHLoses) {
  const auto variable = run(source_dir / "apps/sph/expansion.toml", {"output.vtk=false"});
  const auto fixed = run(source_dir / "apps/sph/expansion.toml", {"output.vtk=false", "sph.variable_h=false"});
  const auto ratio = [](const nlohmann::json& s) {
    return s["diagnostics"]["mean_neighbours"].get<double>() /
           s["diagnostics"]["mean_neighbours_initial"].get<double>();
  };
  EXPECT_GT(ratio(variable), 0.9);  // the band: within 10 % of the initial count
  EXPECT_LT(ratio(variable), 1.1);
  EXPECT_LT(ratio(fixed), 1.0 / (1.8 * 1.8) * 1.1);  // collapses as the spacing squared
  EXPECT_EQ(variable["diagnostics"]["particles_at_h_limit"], 0);
}

// Free expansion with variable h: at the centre ρ = ρ₀ / (1 + r t)² exactly (ballistic motion),
// seen through the linear EOS at the centre probe, p = c₀² (ρ − ρ₀) = −0.069136 Pa at t = 0.8 s,
// for the continuity equation and for density summation (measured −1.0 % and +0.006 %).
TEST(SphScenes, ExpansionDensityFollowsTheExactDilution) {
  const double exact = 0.01 * 0.01 * (1000.0 / (1.8 * 1.8) - 1000.0);
  for (const char* density : {"sph.density=continuity", "sph.density=summation"}) {
    run(source_dir / "apps/sph/expansion.toml", {"output.vtk=false", density});
    const auto probes = read_csv_columns(last_run_folder / "probes.csv");
    EXPECT_NEAR(probes.at("centre_Pa").back() / exact, 1.0, 0.02) << density;
  }
}

// A run stopped after a checkpoint and continued with --restart ends in the same state, bit for
// bit, as the uninterrupted run: ARKODE (hydrostatic) and the leapfrog (rubber rings).
TEST(SphScenes, RestartEqualsTheUninterruptedRunBitForBit) {
  struct Case {
    const char* scene;
    std::vector<std::string> sets;
    const char* stop;
  };
  const std::vector<Case> cases{
      {"apps/sph/hydrostatic.toml", {"time.end=0.3", "time.checkpoint_every=300", "output.vtk=false"}, "600"},
      {"apps/sph/rubber-rings.toml", {"time.end=2e-4", "time.checkpoint_every=500", "output.vtk=false"}, "1000"}};
  for (const Case& c : cases) {
    const auto whole = run(source_dir / c.scene, c.sets);
    const auto whole_folder = last_run_folder;
    auto first = c.sets;
    first.push_back(std::string("time.max_steps=") + c.stop);
    run(source_dir / c.scene, first);
    const auto folder = last_run_folder;
    auto rest = first;
    rest.emplace_back("time.max_steps=0");
    const auto continued = run_restart(source_dir / c.scene, rest, folder);
    EXPECT_EQ(continued["steps"], whole["steps"]) << c.scene;
    const std::string a = file_bytes(whole_folder / "checkpoint.bin"), b = file_bytes(folder / "checkpoint.bin");
    EXPECT_FALSE(a.empty()) << c.scene;
    EXPECT_TRUE(a == b) << c.scene << ": the final states differ";
    EXPECT_EQ(file_bytes(whole_folder / "energy.csv"), file_bytes(folder / "energy.csv")) << c.scene;
  }
}

// A fixed time step above the CFL limit stops at once, naming the limiting particle and the
// step, and leaves a checkpoint that a restart with the stable step continues from.
TEST(SphScenes, ATimeStepTheCflLimitForbidsStopsWithTheParticleNamed) {
  const auto failed = run(source_dir / "apps/sph/hydrostatic.toml",
                          {"time.step=1e-3", "time.method=leapfrog", "output.vtk=false"}, false);
  EXPECT_EQ(failed["status"], "failed");
  const std::string error = failed.value("error", "");
  for (const char* part : {"exceeds the stable step", "particle ", "at step 1", "checkpoint written"})
    EXPECT_NE(error.find(part), std::string::npos) << part << " in: " << error;
  const auto folder = last_run_folder;
  EXPECT_TRUE(std::filesystem::exists(folder / "checkpoint.bin"));
  EXPECT_TRUE(std::filesystem::exists(folder / "energy.csv"));
  const auto continued =
      run_restart(source_dir / "apps/sph/hydrostatic.toml",
                  {"time.step=0", "time.method=leapfrog", "output.vtk=false", "time.end=0.05"}, folder);
  EXPECT_GT(continued["steps"].get<int>(), 100);
}

// The free expansion in a domain just wider than the block: the first particle out stops the run
// with its index and step, its frame written and a checkpoint left; a block that starts outside
// the domain is refused before the run.
TEST(SphScenes, AParticleLeavingTheDomainStopsWithTheParticleNamed) {
  const auto failed = run(source_dir / "apps/sph/expansion.toml",
                          {"domain.lo=[-0.6,-0.6]", "domain.hi=[0.6,0.6]", "output.vtk=false"}, false);
  EXPECT_EQ(failed["status"], "failed");
  const std::string error = failed.value("error", "");
  for (const char* part : {"particle ", "left the domain at step", "checkpoint written"})
    EXPECT_NE(error.find(part), std::string::npos) << part << " in: " << error;
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "checkpoint.bin"));
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "energy.csv"));
  try {
    run(source_dir / "apps/sph/expansion.toml", {"domain.lo=[-0.4,-0.6]", "domain.hi=[0.6,0.6]"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("every block must start inside the domain"), std::string::npos) << e.what();
  }
}

// A fluid box that reaches into the tank wall is refused before the run, naming both blocks.
TEST(SphScenes, OverlappingBlocksAreABadScene) {
  try {
    run(source_dir / "apps/sph/dam-break.toml", {"block[0].box=[-0.05, 0, 1, 2]"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block[1].box"), std::string::npos) << what;
    EXPECT_NE(what.find("overlaps block[0]"), std::string::npos) << what;
  }
}

// Laminar viscosity on the periodic square: the shear wave's velocity decays at
// −4π²ν = −0.3948 1/s (measured −0.3910 at d0 = 0.025 m, 1.0 % slow), fitted to ln(kinetic energy)/2 over
// 0.1 ... 1 s.
TEST(SphScenes, ShearWaveDecaysAtTheViscousRate) {
  // Also with a background pressure: uniform, it adds no force on the sheared lattice.
  for (const char* background : {"material[0].background_pressure=0", "material[0].background_pressure=5"}) {
    run(source_dir / "apps/sph/shear-wave.toml", {"output.vtk=false", background});
    const auto energy = read_csv_columns(last_run_folder / "energy.csv");
    const auto& t = energy.at("t_s");
    const auto& k = energy.at("kinetic_J");
    double st = 0, sy = 0, stt = 0, sty = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 0.1 - 1e-9) {
        const double y = std::log(k[i]);
        st += t[i], sy += y, stt += t[i] * t[i], sty += t[i] * y, ++n;
      }
    const double slope = (n * sty - st * sy) / (n * stt - st * st);
    const double exact = -4.0 * M_PI * M_PI * 0.01;
    std::cerr << background << ": rate " << 0.5 * slope << " 1/s\n";
    EXPECT_NEAR(0.5 * slope / exact, 1.0, 0.03) << background;
  }
}

// Copper Taylor bar on a rigid frictionless wall (3D, J2 with linear hardening, Mie-Grüneisen):
// the bar shortens and spreads at the foot, and the wall takes the bar's momentum plus a small
// rebound. Measured: final length 22.96 mm (reported 21.4-21.7 mm), foot radius 5.67 mm
// (reported 6.9-7.1 mm), wall impulse 1.05 times the initial momentum. The bounds below are
// physical, not the reference: the run is 5 particles per radius.
TEST(SphScenes, TaylorBarShortensAndSpreadsOnTheWall) {
  // The quarter model (symmetry planes x = 0, y = 0: mirror ghosts) against the whole bar:
  // measured equal to 1e-13 m in length and 1e-11 m in the foot radius, in half the time.
  const auto quarter = run(source_dir / "apps/sph/taylor-bar-quarter.toml", {"output.vtk=false"});
  const auto quarter_track = read_csv_columns(last_run_folder / "track.csv");
  const auto summary = run(source_dir / "apps/sph/taylor-bar.toml", {"output.vtk=false"});
  const auto track = read_csv_columns(last_run_folder / "track.csv");
  const double d0 = 0.00064, length = track.at("top_z_m").back() + 0.5 * d0;
  const double foot = std::hypot(track.at("rim_x_m").back(), track.at("rim_y_m").back()) + 0.5 * d0;
  EXPECT_EQ(quarter["particles"].get<int>() * 4, summary["particles"].get<int>());
  EXPECT_NEAR(quarter_track.at("top_z_m").back() + 0.5 * d0, length, 1e-6 * length);
  EXPECT_NEAR(std::hypot(quarter_track.at("rim_x_m").back(), quarter_track.at("rim_y_m").back()) + 0.5 * d0, foot,
              1e-6 * foot);
  EXPECT_NEAR(4.0 * quarter["wall_impulse_Ns"][2].get<double>(), summary["wall_impulse_Ns"][2].get<double>(),
              1e-6 * summary["wall_impulse_Ns"][2].get<double>());
  EXPECT_LT(length, 0.75 * 0.0324);  // plastic shortening by more than a quarter
  EXPECT_GT(length, 0.55 * 0.0324);
  EXPECT_GT(foot, 1.5 * 0.0032);  // the mushroom
  const double momentum = 8930.0 * summary["particles"].get<double>() * d0 * d0 * d0 * 227.0;
  const double impulse = summary["wall_impulse_Ns"][2].get<double>();
  EXPECT_GT(impulse, momentum);  // it stopped, and rebounds a little
  EXPECT_LT(impulse, 1.3 * momentum);
  EXPECT_LT(std::abs(track.at("top_vz_m_s").back()), 20.0);  // nearly at rest at 80 µs
}

// Past 2 times the spacing h reaches HMAX = 2 h0: with stop_at_h_limit the run stops, names a
// particle and the step, and keeps the frames written so far.
TEST(SphScenes, ReachingHmaxStopsWithTheParticleNamed) {
  const auto summary = run(source_dir / "apps/sph/expansion.toml", {"time.end=1.3", "sph.stop_at_h_limit=true"}, false);
  EXPECT_EQ(summary["status"], "failed");
  const std::string error = summary.value("error", "");
  EXPECT_NE(error.find("HMIN or HMAX"), std::string::npos) << error;
  EXPECT_NE(error.find("particle "), std::string::npos) << error;
  EXPECT_NE(error.find("step "), std::string::npos) << error;
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "particles.pvd"));
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "energy.csv"));
}

// Taylor–Green vortex at Re = 100 on 50 × 50 periodic particles (taylor-green.toml, shifting
// D = 4): the velocity decays as exp(−8π² t / Re), so ln K falls at 16π²/Re; the least-squares
// rate over 0.2 … 1 s, halved, against 8π²/Re = 0.7896 1/s. Measured 0.7880 (−0.2 %) with
// shifting and 3.10 (3.9 times) without: the test checks both, so the remedy is what passes.
TEST(SphScenes, TaylorGreenDecaysAtTheViscousRateWithShifting) {
  const auto rate = [](const std::vector<std::string>& sets) {
    const auto summary = run(source_dir / "apps/sph/taylor-green.toml", sets);
    EXPECT_EQ(summary["status"], "ok");
    const auto energy = read_csv_columns(last_run_folder / "energy.csv");
    double st = 0.0, sl = 0.0, stt = 0.0, stl = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < energy.at("t_s").size(); ++k) {
      const double t = energy.at("t_s")[k];
      if (t < 0.2 - 1e-9) continue;
      const double l = std::log(energy.at("kinetic_J")[k]);
      st += t, sl += l, stt += t * t, stl += t * l, ++n;
    }
    EXPECT_GE(n, 8);  // frames every 0.05 s
    return -0.5 * (n * stl - st * sl) / (n * stt - st * st);
  };
  const double exact = 8.0 * M_PI * M_PI / 100.0;
  const double shifted = rate({"output.vtk=false"});
  std::cerr << "Taylor-Green velocity decay rate " << shifted << " 1/s (exact " << exact << ")\n";
  EXPECT_NEAR(shifted / exact, 1.0, 0.05);
  EXPECT_GT(rate({"output.vtk=false", "time.end=0.6", "sph.shifting=0"}) / exact, 1.5);  // the failure it cures
}

// Gray, Monaghan & Swift's (2001) cantilever plate, total Lagrangian at 16 particles through
// the thickness: the tip's vertical velocity changes sign at T/4 and 3T/4, so T = 2 (t2 − t1)
// (the initial transient does not enter). Measured 0.2627 s against the thin-plate 0.2541 s
// (+3.4 %; 8 layers +9.3 %, 4 layers +32 %: it converges). Run inviscid (alpha = 0; the scene's
// 0.02 moves the period by 0.01 %), it is the inviscid elastic case: total energy
// (kinetic + the stress work in e) drifts by 5.5e-4 of the largest kinetic energy, bound 1e-3.
TEST(SphScenes, OscillatingPlatePeriodWithinFivePercentOfThinPlateTheory) {
  const auto summary =
      run(source_dir / "apps/sph/oscillating-plate.toml", {"output.vtk=false", "time.end=0.21", "sph.alpha=0"});
  ASSERT_EQ(summary["status"], "ok");
  const auto track = read_csv_columns(last_run_folder / "track.csv");
  const auto& t = track.at("t_s");
  const auto& v = track.at("tip_vy_m_s");
  std::vector<double> crossings;
  for (std::size_t k = 1; k < t.size(); ++k)
    if ((v[k - 1] > 0.0) != (v[k] > 0.0))
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * v[k - 1] / (v[k - 1] - v[k]));
  ASSERT_GE(crossings.size(), 2U);
  const double period = 2.0 * (crossings[1] - crossings[0]);
  std::cerr << "plate period " << period << " s\n";
  EXPECT_NEAR(period / 0.2541, 1.0, 0.05);
  EXPECT_LT(summary["energy_drift_rel"].get<double>(), 1e-3);
  EXPECT_EQ(summary["diagnostics"]["clumped_pairs"], 0);
}

// Gray, Monaghan & Swift 2001: without artificial stress the rings clump and break up, with it
// they bounce back whole. Measured at d0 = 0.002 m: 2 pieces and no clumped pair with it (the
// far side of the left ring back at x = -0.0906 m moving left at 265 m/s); 5 pieces, 82 clumped
// pairs, the rings stuck together (far side at x = -0.021 m) without.
TEST(SphScenes, RubberRingsFragmentWithoutArtificialStressAndBounceWithIt) {
  const auto with = run(source_dir / "apps/sph/rubber-rings.toml", {"output.vtk=false"});
  const auto track = read_csv_columns(last_run_folder / "track.csv");
  EXPECT_EQ(with["fragments"], 2);
  EXPECT_EQ(with["diagnostics"]["clumped_pairs"], 0);
  EXPECT_LT(track.at("left_x_m").back(), -0.08);  // back beyond its start: it rebounded
  EXPECT_LT(track.at("left_vx_m_s").back(), 0.0);
  EXPECT_GT(track.at("right_vx_m_s").back(), 0.0);
  const auto without = run(source_dir / "apps/sph/rubber-rings.toml", {"output.vtk=false", "sph.artificial_stress=0"});
  EXPECT_GE(without["fragments"].get<int>(), 4);
  EXPECT_GT(without["diagnostics"]["clumped_pairs"].get<int>(), 20);
  EXPECT_GT(without["diagnostics"]["clumping_onset_s"].get<double>(), 0.0);
}

}  // namespace
}  // namespace xefg::apps
