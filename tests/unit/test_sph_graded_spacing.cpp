// Graded particle spacing in SPH ([[block]] spacing, meshfree/sph/sph_scene): one elastic solid of
// three abutting blocks at spacings d, d/2 and d/4, read from a scene. The oracles are typed here:
// each block's lattice (count, mass ρ d³, h0 = cslh d, the particles across a face (d1 + d2)/2
// apart), the total mass ρ V of the blocks, the closed-form velocity gradient of a linear
// velocity field v = A (x − c) — with velocity_gradient_correction the Jaumann stress rate is
// dS/dt = 2G dev(sym A) at every particle, the interfaces included (without it the interface
// particles are off, which the test also shows) — the momentum balance of the pair terms across
// the interfaces (h_ij = ½(h_i + h_j) is symmetric), and a graded body under a uniform pressure in
// a periodic box, where the interface force is spurious: bounded against the free surface's.
// The input errors: a block spacing ≤ 0, one too fine for the memory guard, overlapping cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/io/scene.hpp"
#include "framework/run/material_section.hpp"
#include "meshfree/sph/sph_scene.hpp"
#include "meshfree/sph/sph_system.hpp"
#include "tests/support/builtin_registries.hpp"
#include "tests/unit/sph_balance.hpp"

namespace xefg {
namespace {

const Registries& registries() {
  return test::builtin_registries();
}

constexpr double d = 0.005, cslh = 1.2, rho0 = 2000.0, c0 = 1000.0, shear = 1e9;

/// Elastic material (linear EOS) with an optional background pressure.
std::string material(double background = 0.0) {
  return "[[material]]\neos = \"linear\"\nrho0 = " + std::to_string(rho0) + "\nc0 = " + std::to_string(c0) +
         "\nstrength = \"elastic\"\nshear_modulus = " + std::to_string(shear) +
         "\nbackground_pressure = " + std::to_string(background) + "\n";
}

/// A solid block [lo, hi] (metres), with its own spacing unless spacing = 0.
std::string block(const std::string& box, double spacing, const std::string& extra = "") {
  return "[[block]]\nkind = \"solid\"\nbox = " + box + "\n" +
         (spacing != 0.0 ? "spacing = " + std::to_string(spacing) + "\n" : "") + extra;
}

/// Three abutting blocks along x: [0, 8d] at d (sph.spacing), [8d, 12d] at d/2, [12d, 14d] at d/4,
/// each 6d × 6d across.
std::string graded_body(const std::string& sph_extra, const std::string& block_extra) {
  return "[sph]\nkernel = \"cubic_spline\"\nspacing = " + std::to_string(d) + "\ncslh = " + std::to_string(cslh) +
         "\n" + sph_extra + material() + block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", 0.0, block_extra) +
         block("[0.04, 0.0, 0.0, 0.06, 0.03, 0.03]", d / 2, block_extra) +
         block("[0.06, 0.0, 0.0, 0.07, 0.03, 0.03]", d / 4, block_extra) + "[time]\nend = 1e-5\n";
}

Parameters validated(const std::string& text) {
  return validate(registries().apps.get("sph").schema, parse_scene_string(text, "scene.toml"));
}

SphScene<3> scene_of(const std::string& text) {
  const Parameters p = validated("dimension = 3\n" + text);
  return read_sph_scene<3>(registries(), p, read_sph_materials(registries(), p.table_array("material")));
}

/// The rates of one right-hand side evaluation at the particle set's state.
std::vector<double> rates(SphSystem<3>& system, const ParticleSet<3>& particles) {
  std::vector<double> ydot(particles.state_array().size());
  system.rhs(0.0, particles.state_array().data(), ydot.data());
  return ydot;
}

TEST(GradedSpacing, EachBlockHasItsOwnLatticeMassAndSmoothingLength) {
  SphScene<3> scene = scene_of(graded_body("", ""));
  const ParticleSet<3>& p = scene.particles;
  ASSERT_EQ(p.n(), 8 * 6 * 6 + 8 * 12 * 12 + 8 * 24 * 24);
  const auto s = p.state();
  double mass = 0.0;
  // The layers either side of each interface (x = 8d: d | d/2; x = 12d: d/2 | d/4).
  double coarse_top = 0.0, half_bottom = 1.0, half_top = 0.0, quarter_bottom = 1.0;
  for (Index i = 0; i < p.n(); ++i) {
    const double x = s.x(i)[0];
    const double expected = x < 0.04 ? d : x < 0.06 ? d / 2 : d / 4;
    EXPECT_DOUBLE_EQ(p.mass(i), rho0 * expected * expected * expected) << "particle at x = " << x;
    EXPECT_DOUBLE_EQ(s.h(i), cslh * expected);
    mass += p.mass(i);
    if (x < 0.04) coarse_top = std::max(coarse_top, x);
    if (x > 0.04 && x < 0.06) half_bottom = std::min(half_bottom, x), half_top = std::max(half_top, x);
    if (x > 0.06) quarter_bottom = std::min(quarter_bottom, x);
  }
  // ρ V of the blocks, to the round-off of summing 5 040 masses.
  EXPECT_NEAR(mass, rho0 * 0.07 * 0.03 * 0.03, 1e-12 * mass);
  // No overlap, no gap: the layers across a face are the half spacings apart.
  EXPECT_NEAR(half_bottom - coarse_top, 0.5 * (d + d / 2), 1e-12);
  EXPECT_NEAR(quarter_bottom - half_top, 0.5 * (d / 2 + d / 4), 1e-12);
  SphSystem<3> system(scene.particles, scene.options, 1);
  EXPECT_TRUE(system.graded());
  EXPECT_DOUBLE_EQ(system.spacing(0), d);
}

/// The largest error of dS/dt against 2G dev(sym A) over the particles, relative to 2G |A|, and
/// that over the particles within 2h of an interface.
struct GradientError {
  double all = 0.0, interface = 0.0;
};

GradientError stress_rate_error(bool corrected) {
  // A = expansion 300/s plus a shear 200/s and a rotation: v = A (x − c).
  const Mat<3> A = (Mat<3>() << 300.0, 200.0, 0.0, -50.0, 300.0, 0.0, 0.0, 100.0, 300.0).finished();
  const std::string v =
      "velocity_expression = [\"300*(x-0.035) + 200*(y-0.015)\", \"-50*(x-0.035) + 300*(y-0.015)\", "
      "\"100*(y-0.015) + 300*(z-0.015)\"]\n";
  SphScene<3> scene = scene_of(graded_body(
      corrected ? "velocity_gradient_correction = true\nalpha = 0.0\nbeta = 0.0\n" : "alpha = 0.0\nbeta = 0.0\n", v));
  SphSystem<3> system(scene.particles, scene.options, 2);
  const std::vector<double> ydot = rates(system, scene.particles);
  const StateView<3, const double> s = scene.particles.state();
  const StateView<3, const double> rate{ydot.data(), scene.particles.layout()};
  const Mat<3> D = 0.5 * (A + A.transpose());
  const Mat<3> expected = 2.0 * shear * (D - D.trace() / 3.0 * Mat<3>::Identity());
  GradientError error;
  for (Index i = 0; i < scene.particles.n(); ++i) {
    const double e = (deviatoric_stress<3>(rate.stress(i)) - expected).norm() / (2.0 * shear * A.norm());
    error.all = std::max(error.all, e);
    const double x = s.x(i)[0], reach = 2.0 * s.h(i);
    if (std::abs(x - 0.04) < reach || std::abs(x - 0.06) < reach) error.interface = std::max(error.interface, e);
  }
  return error;
}

TEST(GradedSpacing, TheCorrectedVelocityGradientIsExactAtEveryParticleAcrossTheInterfaces) {
  const GradientError corrected = stress_rate_error(true);
  EXPECT_LT(corrected.all, 1e-10);  // linear completeness: round-off at every particle
  // The test can tell: the uncorrected gradient is off at the interfaces (and free surfaces).
  const GradientError plain = stress_rate_error(false);
  EXPECT_GT(plain.interface, 1e-2);
}

TEST(GradedSpacing, PairTermsConserveMomentumAcrossTheInterfaces) {
  const std::string v = "velocity_expression = [\"sin(300*x) * cos(200*y)\", \"x*y*1000\", \"cos(500*z)\"]\n";
  SphScene<3> scene = scene_of(graded_body("velocity_gradient_correction = true\nalpha = 1.0\nbeta = 1.0\n", v));
  // A non-uniform density, so pressures differ across each interface.
  const StateView<3, double> s = scene.particles.state();
  for (Index i = 0; i < scene.particles.n(); ++i) s.rho(i) = rho0 * (1.0 + 0.01 * std::sin(200.0 * s.x(i)[0]));
  SphSystem<3> system(scene.particles, scene.options, 2);
  const std::vector<double> ydot = rates(system, scene.particles);
  const SphBalance b = sph_balance(scene.particles, ydot);
  ASSERT_GT(b.momentum_scale, 0.0);
  EXPECT_LT(b.momentum, 1e-13 * b.momentum_scale);
  EXPECT_LT(std::abs(b.power), 1e-12 * b.power_scale);  // 7c pairs with the symmetric form
}

TEST(GradedSpacing, VariableSmoothingLengthsStopAtTheirOwnBlocksLimits) {
  // A uniform expansion (dh/dt = −h/dim ∇·v > 0) with variable h: a particle whose h sits at
  // HMAX h0_i (h_max = 2, h0_i = cslh d_i) stops growing, one below it grows; the limit is its
  // own block's, so a d/4 particle stops at 2 cslh d/4, far below the d block's 2 cslh d.
  SphScene<3> scene =
      scene_of(graded_body("variable_h = true\nh_max = 2.0\nalpha = 0.0\nbeta = 0.0\n",
                           "velocity_expression = [\"300*(x-0.035)\", \"300*(y-0.015)\", \"300*(z-0.015)\"]\n"));
  const StateView<3, double> s = scene.particles.state();
  // Particles in the middle of the d/4 block and of the d block.
  Index fine_at_limit = -1, fine_free = -1, coarse_at_limit = -1;
  for (Index i = 0; i < scene.particles.n(); ++i) {
    const Vec<3> x = s.x(i);
    const bool middle = std::abs(x[1] - 0.015) < d && std::abs(x[2] - 0.015) < d;
    if (!middle) continue;
    if (x[0] > 0.064 && x[0] < 0.066) (fine_at_limit < 0 ? fine_at_limit : fine_free) = i;
    if (x[0] > 0.015 && x[0] < 0.02) coarse_at_limit = i;
  }
  ASSERT_GE(fine_free, 0);
  ASSERT_GE(coarse_at_limit, 0);
  s.h(fine_at_limit) = 2.0 * cslh * d / 4;
  s.h(coarse_at_limit) = 2.0 * cslh * d;
  SphSystem<3> system(scene.particles, scene.options, 2);
  const std::vector<double> ydot = rates(system, scene.particles);
  const StateView<3, const double> rate{ydot.data(), scene.particles.layout()};
  EXPECT_EQ(rate.h(fine_at_limit), 0.0);
  EXPECT_EQ(rate.h(coarse_at_limit), 0.0);
  EXPECT_GT(rate.h(fine_free), 0.0);
}

/// A body under the uniform pressure p0 (the background pressure; ρ = ρ0, S = 0, v = 0), periodic in
/// y and z, with the momentum form `form`: the largest acceleration of its particles with
/// lo < x < hi.
double largest_acceleration(const std::string& blocks, const std::string& form, double p0, double lo, double hi) {
  const std::string text = "[sph]\nkernel = \"cubic_spline\"\nform = \"" + form + "\"\nspacing = " + std::to_string(d) +
                           "\ncslh = 1.2\nperiodic = [0, 1, 1]\nperiodic_lo = [0.0, 0.0, 0.0]\n"
                           "periodic_hi = [1.0, 0.03, 0.03]\n" +
                           material(p0) + blocks + "[time]\nend = 1e-5\n";
  SphScene<3> scene = scene_of(text);
  SphSystem<3> system(scene.particles, scene.options, 2);
  const std::vector<double> ydot = rates(system, scene.particles);
  const StateView<3, const double> rate{ydot.data(), scene.particles.layout()};
  const StateView<3, const double> s = scene.particles.state();
  double largest = 0.0;
  for (Index i = 0; i < scene.particles.n(); ++i)
    if (s.x(i)[0] > lo && s.x(i)[0] < hi) largest = std::max(largest, rate.v(i).norm());
  return largest;
}

/// The graded slab [0, 0.1] (d to 0.04, d/2 to 0.06, d/4 beyond), its interfaces' largest
/// acceleration against that at the free surface x = 0 of a uniform slab at the finer spacing.
struct InterfaceForce {
  double coarse, fine;  ///< at x = 0.04 (d | d/2) and x = 0.06 (d/2 | d/4), over the free surface's
};

InterfaceForce interface_force(const std::string& form, double p0) {
  const std::string graded = block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", 0.0) +
                             block("[0.04, 0.0, 0.0, 0.06, 0.03, 0.03]", d / 2) +
                             block("[0.06, 0.0, 0.0, 0.1, 0.03, 0.03]", d / 4);
  // Within 2 h_max (12 mm) of each interface, away from the graded slab's own free ends.
  const double coarse = largest_acceleration(graded, form, p0, 0.028, 0.05);
  const double fine = largest_acceleration(graded, form, p0, 0.05, 0.072);
  const double surface_half =
      largest_acceleration(block("[0.0, 0.0, 0.0, 0.03, 0.03, 0.03]", d / 2), form, p0, 0.0, 0.03);
  const double surface_quarter =
      largest_acceleration(block("[0.0, 0.0, 0.0, 0.02, 0.03, 0.03]", d / 4), form, p0, 0.0, 0.02);
  return {coarse / surface_half, fine / surface_quarter};
}

TEST(GradedSpacing, AGradedBodyAtRestFeelsNoLoadAndUnderPressureLessThanAThirdOfAFreeSurfaceAtItsInterfaces) {
  // No load: p = 0, S = 0, v = 0, so every rate vanishes (the continuity density stays ρ0).
  const std::string graded = block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", 0.0) +
                             block("[0.04, 0.0, 0.0, 0.06, 0.03, 0.03]", d / 2) +
                             block("[0.06, 0.0, 0.0, 0.1, 0.03, 0.03]", d / 4);
  EXPECT_EQ(largest_acceleration(graded, "symmetric", 0.0, -1.0, 1.0), 0.0);
  // Uniform pressure p0: a_i = −Σ_j m_j (2 p0/ρ0²) ∇W(r_ij, h_ij) vanishes on a uniform lattice by
  // symmetry, not where h jumps. In the continuum a particle next to a plane sees the plane
  // integral ∫W dA = 0.7/h of the cubic spline on each side (∫0^2 f(q) q dq = 0.35, σ = 1/π), so
  // on the fine side of a jump h → 2h the pair kernel h_ij = 1.5 h leaves 0.7 (1/h − 1/(1.5 h)),
  // a third of the free surface's 0.7/h, unbalanced. The bound: a third of the force a free
  // surface of the same pressure and the finer spacing feels (measured: 0.164 with the symmetric
  // form the slab scenes use, 0.327 with the standard gather-scatter form, at both jumps).
  const double p0 = 1e6;
  const InterfaceForce symmetric = interface_force("symmetric", p0);
  EXPECT_LT(symmetric.coarse, 1.0 / 3.0);
  EXPECT_LT(symmetric.fine, 1.0 / 3.0);
  EXPECT_GT(symmetric.coarse, 0.05);  // and it is there: the test measures the defect
  const InterfaceForce standard = interface_force("standard", p0);
  EXPECT_LT(standard.coarse, 1.0 / 3.0);
  EXPECT_LT(standard.fine, 1.0 / 3.0);
}

TEST(GradedSpacing, ABadBlockSpacingIsAnInputErrorAtTheKey) {
  const auto message = [](const std::string& text) {
    try {
      (void)scene_of(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = "[sph]\nspacing = 0.005\n" + material();
  const std::string tail = "[time]\nend = 1e-5\n";
  EXPECT_NE(message(head + block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", -0.001) + tail).find("spacing"),
            std::string::npos);
  const std::string fine = message(head + block("[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]", 1e-5) + tail);
  EXPECT_NE(fine.find("key 'block[0].spacing'"), std::string::npos) << fine;
  EXPECT_NE(fine.find("at most 5e7 per block"), std::string::npos) << fine;
  // 3.7e7 particles, about 150 GB by the guard's 4 kB per 3D particle: the memory guard.
  const std::string guarded = message(head + block("[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]", 0.003) + tail);
  EXPECT_NE(guarded.find("key 'block[0].spacing'"), std::string::npos) << guarded;
  EXPECT_NE(guarded.find("raise the block's spacing"), std::string::npos) << guarded;
  // A fine block inside a coarse one: cells sharing volume.
  const std::string overlap = message(head + block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", 0.0) +
                                      block("[0.02, 0.0, 0.0, 0.06, 0.03, 0.03]", 0.0025) + tail);
  EXPECT_NE(overlap.find("key 'block[1].spacing'"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("share volume"), std::string::npos) << overlap;
  // A naive curved cut of both lattices at r = 20 mm overlaps too; one by the coarse cells does not.
  const std::string naive =
      message(head + block("[0.0, 0.0, 0.0, 0.04, 0.04, 0.02]", 0.0, "keep = \"x*x + y*y > 0.02^2\"\n") +
              block("[0.0, 0.0, 0.0, 0.02, 0.02, 0.02]", 0.0025, "keep = \"x*x + y*y <= 0.02^2\"\n") + tail);
  EXPECT_NE(naive.find("share volume"), std::string::npos) << naive;
  const std::string by_cells =
      message(head + block("[0.0, 0.0, 0.0, 0.04, 0.04, 0.02]", 0.0, "keep = \"(x/0.005)^2 + (y/0.005)^2 > 16\"\n") +
              block("[0.0, 0.0, 0.0, 0.02, 0.02, 0.02]", 0.0025,
                    "keep = \"(rint(x/0.005 - 0.5) + 0.5)^2 + (rint(y/0.005 - 0.5) + 0.5)^2 <= 16\"\n") +
              tail);
  EXPECT_EQ(by_cells, "accepted");
  // artificial_stress and shifting scale by one W(d0): refused with graded blocks, at the block's
  // key from a scene and by the system itself for options built in code.
  const std::string two =
      block("[0.0, 0.0, 0.0, 0.04, 0.03, 0.03]", 0.0) + block("[0.04, 0.0, 0.0, 0.06, 0.03, 0.03]", d / 2) + tail;
  const std::string stressed = message("[sph]\nspacing = 0.005\nartificial_stress = 0.3\n" + material() + two);
  EXPECT_NE(stressed.find("key 'block[1].spacing'"), std::string::npos) << stressed;
  EXPECT_NE(stressed.find("artificial_stress"), std::string::npos) << stressed;
  SphScene<3> scene = scene_of(head + two);
  ASSERT_TRUE(scene.options.graded_spacing);
  scene.options.shifting = 4.0;
  EXPECT_THROW(SphSystem<3>(scene.particles, scene.options, 1), InputError);
  scene.options.shifting = 0.0;
  const SphSystem<3> graded(scene.particles, scene.options, 1);
  const std::vector<double> spacings = graded.spacings();
  ASSERT_EQ(spacings.size(), static_cast<std::size_t>(scene.particles.n()));
  for (Index i = 0; i < scene.particles.n(); ++i)
    EXPECT_DOUBLE_EQ(spacings[static_cast<std::size_t>(i)], scene.particles.state().x(i)[0] < 0.04 ? d : d / 2);
}

}  // namespace
}  // namespace xefg
