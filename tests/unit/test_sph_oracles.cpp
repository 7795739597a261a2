// SPH physics against oracles that share no code with the particle equations (the equations
// of state: test_equations_of_state.cpp): one right-hand side evaluation of a random fluid
// cloud (variable h, approaching particles, gravity, δ-SPH) against an all-pairs direct sum of the momentum (7b, 9a,
// 9c), energy (7c) and continuity (7a + Fourtakas' δ-term) equations written from the papers' formulas, not from the
// gather loop's pair term; and the Jaumann rate of a pre-stressed solid in rigid rotation, dS/dt = Ω S − S Ω. The
// kernel itself is tested against quadrature in test_sph.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meshfree/kernels/sph_kernel.hpp"
#include "meshfree/sph/sph_system.hpp"

namespace xefg {
namespace {

// The cloud's fluid: Tait (Monaghan 1994), p = ρ₀c₀²/γ ((ρ/ρ₀)^γ − 1), c = c₀ (ρ/ρ₀)^((γ−1)/2).
// (Each equation of state against its closed form: test_equations_of_state.cpp.)
struct TypedTait {
  double rho0 = 1000.0, c0 = 20.0, gamma = 7.0;
  [[nodiscard]] double pressure(double rho) const {
    return rho0 * c0 * c0 / gamma * (std::pow(rho / rho0, gamma) - 1.0);
  }
};

/// What the equations give for particle i of the cloud, summed over all other particles.
struct DirectSum {
  Vec<2> acceleration = Vec<2>::Zero();
  double energy_rate = 0.0, density_rate = 0.0;
};

struct Cloud {
  std::vector<Vec<2>> x, v;
  std::vector<double> rho, m, h;
};

// The momentum, energy and continuity equations by all pairs, for fluid particles (Tait,
// no kernel correction, continuity density):
//   symmetric (9a): dv_i/dt = −Σ_j m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij) ∇_iW(h_ij) + g
//   standard  (7b): dv_i/dt = −Σ_j m_j (p_i/ρ_i² ∇_iW(h_i) + p_j/ρ_j² ∇_iW(h_j) + Π_ij ∇_iW(h_ij)) + g
//   fluid     (9c): dv_i/dt = −Σ_j m_j ((p_i + p_j)/(ρ_i ρ_j) + Π_ij) ∇_iW(h_ij) + g
//   energy    (7c): de_i/dt = ½ Σ_j m_j v_ij · (the pressure and viscous terms above)
//   Monaghan (1992): Π_ij = (−α c̄_ij μ_ij + β μ_ij²)/ρ̄_ij for v_ij·x_ij < 0, else 0,
//     μ_ij = h_ij v_ij·x_ij / (|x_ij|² + 0.01 h_ij²), c̄, ρ̄ and h_ij the pair's means
//   continuity (7a) with δ-SPH (Fourtakas et al. 2019 in DualSPHysics' notation):
//     dρ_i/dt = ρ_i Σ_j V_j v_ij·∇_iW + δ c₀ Σ_j h_ij ψ_ij·∇_iW V_j,
//     ψ_ij = 2 (ρ_j − ρ_i − ρ₀ g·x_ji / c₀²) x_ji / (|x_ij|² + 0.01 h_ij²),  V_j = m_j/ρ_j.
DirectSum direct_sum(const Cloud& c, std::size_t i, MomentumForm form, const SphOptions& o) {
  const SphKernel<2, KernelType::WendlandC2> W;
  const TypedTait eos;
  const Vec<2> g(o.gravity[0], o.gravity[1]);
  const auto pressure = [&](std::size_t k) { return eos.pressure(c.rho[k]); };
  const auto sound = [&](std::size_t k) {
    return std::max(eos.c0 * std::pow(c.rho[k] / eos.rho0, 0.5 * (eos.gamma - 1.0)), 0.1 * eos.c0);
  };
  const auto grad = [&](const Vec<2>& xij, double h) { return Vec<2>(W(xij.norm(), h).f * xij); };
  DirectSum out;
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    if (j == i) continue;
    const Vec<2> xij = c.x[i] - c.x[j], vij = c.v[i] - c.v[j];
    const double r2 = xij.squaredNorm(), hij = 0.5 * (c.h[i] + c.h[j]), eta2 = 0.01 * hij * hij;
    const Vec<2> gij = grad(xij, hij);
    double viscous = 0.0;
    if (vij.dot(xij) < 0.0) {
      const double mu = hij * vij.dot(xij) / (r2 + eta2);
      viscous = (-o.alpha * 0.5 * (sound(i) + sound(j)) * mu + o.beta * mu * mu) / (0.5 * (c.rho[i] + c.rho[j]));
    }
    const double pi = pressure(i) / (c.rho[i] * c.rho[i]), pj = pressure(j) / (c.rho[j] * c.rho[j]);
    Vec<2> forces = Vec<2>::Zero();  // the pressure and viscous terms, as they enter −dv_i/dt / m_j
    switch (form) {
      case MomentumForm::Symmetric:
        forces = (pi + pj + viscous) * gij;
        break;
      case MomentumForm::Standard:
        forces = pi * grad(xij, c.h[i]) + pj * grad(xij, c.h[j]) + viscous * gij;
        break;
      case MomentumForm::Fluid:
        forces = ((pressure(i) + pressure(j)) / (c.rho[i] * c.rho[j]) + viscous) * gij;
        break;
      case MomentumForm::Normalised:
        ADD_FAILURE() << "no direct sum for the normalised form";
    }
    out.acceleration -= c.m[j] * forces;
    out.energy_rate += 0.5 * c.m[j] * vij.dot(forces);
    const double volume = c.m[j] / c.rho[j];
    const Vec<2> xji = -xij;
    const Vec<2> psi = 2.0 * (c.rho[j] - c.rho[i] - eos.rho0 * g.dot(xji) / (eos.c0 * eos.c0)) * xji / (r2 + eta2);
    out.density_rate += c.rho[i] * volume * vij.dot(gij) + o.delta * eos.c0 * hij * psi.dot(gij) * volume;
  }
  out.acceleration += g;
  return out;
}

TEST(SphOracles, FluidRightHandSideEqualsTheDirectSumOfTheEquations) {
  const double d0 = 0.05;
  Cloud c;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      c.x.emplace_back(i * d0 + 0.25 * d0 * u(rng), j * d0 + 0.25 * d0 * u(rng));
      c.v.emplace_back(0.5 * u(rng), 0.5 * u(rng));  // many pairs approach: Π_ij ≠ 0
      c.rho.push_back(1000.0 * (1.0 + 0.02 * u(rng)));
      c.m.push_back(2.5 * (1.0 + 0.05 * u(rng)));
      c.h.push_back(1.3 * d0 * (1.0 + 0.15 * u(rng)));
    }
  SphOptions o;
  o.spacing = d0;
  o.alpha = 0.1, o.beta = 0.2, o.delta = 0.1;
  o.delta_form = DeltaForm::Fourtakas;
  o.gravity = Vec<3>(0.3, -9.81, 0.0);
  o.materials[0].eos = std::make_shared<const TaitEos>(1000.0, 20.0, 7.0);  // TypedTait's
  for (const MomentumForm form : {MomentumForm::Symmetric, MomentumForm::Standard, MomentumForm::Fluid}) {
    ParticleSet<2> particles;
    for (std::size_t i = 0; i < c.x.size(); ++i)
      particles.add(c.x[i], c.v[i], c.rho[i], c.m[i], c.h[i], ParticleKind::Fluid);
    particles.finalise(0);
    o.form = form;
    SphSystem<2> system(particles, o, 2);
    std::vector<double> ydot(particles.state_array().size());
    system.rhs(0.0, particles.state_array().data(), ydot.data());
    const StateView<2, const double> s = particles.state();
    const StateView<2, const double> d{ydot.data(), particles.layout()};
    // The particle set may hold them in its own order: compare by position.
    double a_scale = 0.0, e_scale = 0.0, rho_scale = 0.0;
    std::vector<DirectSum> expected(c.x.size());
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      expected[i] = direct_sum(c, i, form, o);
      a_scale = std::max(a_scale, expected[i].acceleration.norm());
      e_scale = std::max(e_scale, std::abs(expected[i].energy_rate));
      rho_scale = std::max(rho_scale, std::abs(expected[i].density_rate));
    }
    ASSERT_GT(e_scale, 0.0);
    for (Index k = 0; k < particles.n(); ++k) {
      std::size_t i = 0;
      while (i < c.x.size() && (c.x[i] - s.x(k)).norm() > 1e-14) ++i;
      ASSERT_LT(i, c.x.size());
      // Sums of a few dozen terms of either sign: round-off well below 1e-11 of the largest.
      EXPECT_LT((d.v(k) - expected[i].acceleration).norm(), 1e-11 * a_scale)
          << "form " << static_cast<int>(form) << " particle " << i;
      EXPECT_NEAR(d.e(k), expected[i].energy_rate, 1e-11 * e_scale)
          << "form " << static_cast<int>(form) << " particle " << i;
      EXPECT_NEAR(d.rho(k), expected[i].density_rate, 1e-11 * rho_scale)
          << "form " << static_cast<int>(form) << " particle " << i;
    }
  }
}

// A pre-stressed solid block in rigid rotation v = Ω x (ω = 2/s): the corrected velocity
// gradient is exactly Ω, the rate of deformation zero, so the Jaumann rate is the rotation of
// the stress alone: dS/dt = Ω S − S Ω (S rotates with the body).
TEST(SphOracles, JaumannRateOfAPrestressedSolidInRigidRotationRotatesTheStress) {
  const double d0 = 0.05, omega = 2.0;
  Mat<2> spin;
  spin << 0.0, -omega, omega, 0.0;
  Mat<2> S;
  S << 3e5, 1e5, 1e5, -3e5;
  ParticleSet<2> particles;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const Vec<2> x(i * d0, j * d0);
      particles.add(x, spin * x, 1000.0, 2.5, 1.3 * d0, ParticleKind::Solid);
    }
  particles.finalise(n_stress_components<2>);
  for (Index i = 0; i < particles.n(); ++i) store_stress<2>(S, particles.state().stress(i));
  SphOptions o;
  o.spacing = d0;
  o.materials[0].strength.shear_modulus = 1e7;
  o.velocity_gradient_correction = true;
  SphSystem<2> system(particles, o, 1);
  std::vector<double> ydot(particles.state_array().size());
  system.rhs(0.0, particles.state_array().data(), ydot.data());
  const StateView<2, const double> d{ydot.data(), particles.layout()};
  const Mat<2> expected = spin * S - S * spin;  // [[−2ωS_xy, 2ωS_xx], [2ωS_xx, 2ωS_xy]]
  for (Index i = 0; i < particles.n(); ++i) {
    const Mat<2> rate = deviatoric_stress<2>(d.stress(i));
    // The corrected gradient is exact for linear v to round-off of the moment matrix inverse:
    // its error times 2G (1e7) must stay far below ω |S| (6e5).
    EXPECT_LT((rate - expected).norm(), 1e-6 * omega * S.norm()) << i;
  }
}

}  // namespace
}  // namespace xefg
