// Symmetry planes by mirror ghosts: a quarter of a symmetric body with the planes x = 0 and
// y = 0 has, particle for particle, the right-hand side of the whole body (the oracle is the
// full model, which has no ghosts), for a fluid and for a solid with artificial stress and the
// corrected velocity gradient; planes that are not orthogonal are refused.
#include <gtest/gtest.h>

#include <random>

#include "framework/core/error.hpp"
#include "meshfree/sph/sph_system.hpp"

namespace xefg {
namespace {

struct Seed {
  Vec<2> x, v;
  double rho;
  Vec<3> stress;
};

/// Adds the four mirror images of each seed (the seeds first, in order).
ParticleSet<2> with_images(const std::vector<Seed>& seeds, double d0, bool solid, int copies) {
  ParticleSet<2> p;
  const Vec<2> signs[4] = {{1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  for (int c = 0; c < copies; ++c)
    for (const Seed& s : seeds)
      p.add(signs[c].cwiseProduct(s.x), signs[c].cwiseProduct(s.v), s.rho, 1000.0 * d0 * d0, 1.3 * d0,
            solid ? ParticleKind::Solid : ParticleKind::Fluid);
  p.finalise(solid ? n_stress_components<2> : 0);
  if (solid)
    for (int c = 0; c < copies; ++c)
      for (std::size_t k = 0; k < seeds.size(); ++k) {
        const Index i = static_cast<Index>(c * seeds.size() + k);
        const double sign = signs[c][0] * signs[c][1];  // S_xy flips under one reflection
        p.state().stress(i)[0] = seeds[k].stress[0];
        p.state().stress(i)[1] = seeds[k].stress[1];
        p.state().stress(i)[2] = sign * seeds[k].stress[2];
      }
  return p;
}

void check_quarter_equals_whole(bool solid) {
  const double d0 = 0.01;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Seed> seeds;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 6; ++j)
      seeds.push_back({Vec<2>((i + 0.5) * d0 + 0.1 * d0 * u(rng), (j + 0.5) * d0 + 0.1 * d0 * u(rng)),
                       Vec<2>(u(rng), u(rng)), 1000.0 * (1.0 + 0.01 * u(rng)), Vec<3>(u(rng), u(rng), u(rng)) * 1e5});
  SphOptions o;
  o.kernel = KernelType::CubicSpline;
  o.spacing = d0;
  o.cslh = 1.3;
  o.alpha = 0.1, o.beta = 0.1;
  // no gravity: it would break the mirror symmetry of the whole body
  if (solid) {
    o.materials[0].strength.shear_modulus = 1e6;
    o.artificial_stress = 0.3;
    o.velocity_gradient_correction = true;
  }
  ParticleSet<2> whole = with_images(seeds, d0, solid, 4);
  ParticleSet<2> quarter = with_images(seeds, d0, solid, 1);
  SphOptions quarter_options = o;
  quarter_options.symmetry = {WallPlane{Vec<3>::Zero(), Vec<3>::UnitX()}, WallPlane{Vec<3>::Zero(), Vec<3>::UnitY()}};
  SphSystem<2> whole_system(whole, o, 2), quarter_system(quarter, quarter_options, 2);
  std::vector<double> whole_rates(whole.state_array().size()), quarter_rates(quarter.state_array().size());
  whole_system.rhs(0.0, whole.state_array().data(), whole_rates.data());
  quarter_system.rhs(0.0, quarter.state_array().data(), quarter_rates.data());
  const StateView<2, const double> dw{whole_rates.data(), whole.layout()}, dq{quarter_rates.data(), quarter.layout()};
  double scale_a = 0.0, scale_s = 0.0;
  for (Index i = 0; i < quarter.n(); ++i) {
    scale_a = std::max(scale_a, dw.v(i).norm());
    if (solid) scale_s = std::max(scale_s, std::abs(dw.stress(i)[0]));
  }
  for (Index i = 0; i < quarter.n(); ++i) {
    EXPECT_LT((dq.v(i) - dw.v(i)).norm(), 1e-10 * scale_a) << i;
    EXPECT_NEAR(dq.rho(i), dw.rho(i), 1e-10 * std::abs(dw.rho(i)) + 1e-12) << i;
    EXPECT_NEAR(dq.e(i), dw.e(i), 1e-10 * scale_a * 0.1 + 1e-12) << i;
    for (int k = 0; solid && k < 3; ++k) EXPECT_NEAR(dq.stress(i)[k], dw.stress(i)[k], 1e-10 * scale_s) << i;
    EXPECT_EQ(quarter_system.neighbours(i), whole_system.neighbours(i)) << i;
  }
  EXPECT_NEAR(quarter_system.last_stable_step(), whole_system.last_stable_step(),
              1e-12 * whole_system.last_stable_step());
}

TEST(MirrorGhosts, AQuarterWithTwoPlanesHasTheWholeBodysRightHandSide) {
  check_quarter_equals_whole(false);
  check_quarter_equals_whole(true);
}

TEST(MirrorGhosts, PlanesThatAreNotOrthogonalAreRefused) {
  MirrorGhosts<2> ghosts;
  EXPECT_THROW(
      ghosts.set_planes({WallPlane{Vec<3>::Zero(), Vec<3>::UnitX()}, WallPlane{Vec<3>::Zero(), Vec<3>(1.0, 1.0, 0.0)}}),
      InputError);
}

}  // namespace
}  // namespace xefg
