// Total-Lagrangian SPH solids: the reference bonds' deformation gradient is exact for every
// homogeneous deformation (free surfaces included), a rigid rotation of 90° stresses nothing,
// a homogeneous stretch gives the Saint Venant–Kirchhoff pressure written out here, the pair
// forces conserve momentum and energy with the hourglass penalty on, and the stress power equals
// the rate of the strain energy Σ V0 Ψ(F) (the forces are variationally consistent).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "meshfree/sph/reference_bonds.hpp"
#include "meshfree/sph/sph_system.hpp"
#include "tests/unit/sph_balance.hpp"

namespace xefg {
namespace {

constexpr double d0 = 0.01, rho0 = 1000.0, c0 = 50.0, shear = 1e6;

/// A solid block of nx × ny particles at rest on the d0 lattice.
ParticleSet<2> block(int nx, int ny) {
  ParticleSet<2> particles;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      particles.add(Vec<2>(i * d0, j * d0), Vec<2>::Zero(), rho0, rho0 * d0 * d0, 1.3 * d0, ParticleKind::Solid);
  particles.finalise(n_stress_components<2>);
  return particles;
}

SphOptions total_lagrangian_options() {
  SphOptions o;
  o.kernel = KernelType::CubicSpline;
  o.spacing = d0;
  o.alpha = 0.0;
  o.solid_formulation = SolidFormulation::TotalLagrangian;
  o.materials[0].eos = std::make_shared<const LinearEos>(rho0, c0);
  o.materials[0].strength.shear_modulus = shear;
  return o;
}

/// Applies x ← A x + b to every particle.
void deform(ParticleSet<2>& particles, const Mat<2>& a, const Vec<2>& b) {
  for (Index i = 0; i < particles.n(); ++i) particles.state().x(i) = a * particles.state().x(i) + b;
}

std::vector<double> rates(SphSystem<2>& system, ParticleSet<2>& particles) {
  std::vector<double> ydot(particles.state_array().size());
  system.rhs(0.0, particles.state_array().data(), ydot.data());
  return ydot;
}

/// Moves each particle by up to `amplitude` and gives it a random velocity (|v_k| ≤ 1 m/s).
void shake(ParticleSet<2>& p, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Index i = 0; i < p.n(); ++i) {
    p.state().x(i) += amplitude * Vec<2>(u(rng), u(rng));
    p.state().v(i) = Vec<2>(u(rng), u(rng));
  }
}

TEST(ReferenceBonds, DeformationGradientIsExactForHomogeneousDeformations2D3D) {
  ThreadPool pool(2);
  {
    ParticleSet<2> p = block(10, 6);
    const auto n = static_cast<std::size_t>(p.n());
    std::vector<double> x0(p.state().positions().begin(), p.state().positions().end()), h(n, 1.3 * d0), v(n, d0 * d0);
    std::vector<int> group(n, 0);
    ReferenceBonds<2> bonds;
    bonds.build(x0, h, v, group, KernelType::WendlandC2, pool);
    EXPECT_EQ(bonds.n_bodies(), 1);
    Mat<2> a;
    a << 1.3, -0.4, 0.25, 0.8;
    deform(p, a, Vec<2>(0.3, -0.1));
    for (Index i = 0; i < p.n(); ++i)
      EXPECT_LT((bonds.deformation_gradient(i, p.state_array().data()) - a).norm(), 1e-12) << i;
  }
  std::vector<double> x, h, v;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) x.insert(x.end(), {i * d0, j * d0, k * d0}), h.push_back(1.3 * d0), v.push_back(1e-6);
  ReferenceBonds<3> bonds;
  bonds.build(x, h, v, std::vector<int>(h.size(), 0), KernelType::CubicSpline, pool);
  Mat<3> a;
  a << 1.1, 0.2, -0.1, 0.0, 0.9, 0.3, 0.05, -0.2, 1.2;
  std::vector<double> moved(x.size());
  for (std::size_t i = 0; i < h.size(); ++i)
    Eigen::Map<Vec<3>>(moved.data() + 3 * i) = a * Eigen::Map<const Vec<3>>(x.data() + 3 * i);
  for (Index i = 0; i < static_cast<Index>(h.size()); ++i)
    EXPECT_LT((bonds.deformation_gradient(i, moved.data()) - a).norm(), 1e-12) << i;
}

TEST(TotalLagrangianSph, RigidRotationStressesNothingAndAStretchGivesTheSvkPressure) {
  const SphOptions o = total_lagrangian_options();
  // A 1 % stretch along x: accelerations at the surface set the scale.
  ParticleSet<2> stretched = block(12, 12);
  SphSystem<2> stretch_system(stretched, o, 2);
  Mat<2> f = Mat<2>::Identity();
  f(0, 0) = 1.01;
  deform(stretched, f, Vec<2>::Zero());
  const std::vector<double> stretch_rates = rates(stretch_system, stretched);
  const StateView<2, const double> ds{stretch_rates.data(), stretched.layout()};
  double scale = 0.0;
  for (Index i = 0; i < stretched.n(); ++i) scale = std::max(scale, ds.v(i).norm());
  ASSERT_GT(scale, 0.0);
  // SVK by hand: E_xx = (1.01² − 1)/2, S = λ tr E I + 2μ E, σ = F S Fᵀ / J, σ_zz = λ tr E (J = 1.01).
  const double lambda = rho0 * c0 * c0 - 2.0 * shear / 3.0, exx = 0.5 * (1.01 * 1.01 - 1.0);
  const double sxx = (lambda + 2.0 * shear) * exx, syy = lambda * exx;
  const double pressure = -(1.01 * 1.01 * sxx / 1.01 + syy / 1.01 + syy / 1.01) / 3.0;
  for (Index i = 0; i < stretched.n(); ++i) {
    EXPECT_NEAR(stretch_system.pressure()[static_cast<std::size_t>(i)], pressure, 1e-9 * std::abs(pressure)) << i;
    const Vec<2> x = stretched.state().x(i);
    if (x[0] > 3.5 * d0 * 1.01 && x[0] < 7.5 * d0 * 1.01 && x[1] > 3.5 * d0 && x[1] < 7.5 * d0) {
      EXPECT_LT(ds.v(i).norm(), 1e-9 * scale) << "interior particle " << i;  // uniform P: no force inside
    }
  }

  ParticleSet<2> rotated = block(12, 12);
  SphSystem<2> rotation_system(rotated, o, 2);
  const double angle = std::numbers::pi / 2.0;
  Mat<2> r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  deform(rotated, r, Vec<2>(0.05, 0.02));
  const std::vector<double> rotation_rates = rates(rotation_system, rotated);
  const StateView<2, const double> dr{rotation_rates.data(), rotated.layout()};
  for (Index i = 0; i < rotated.n(); ++i) {
    EXPECT_LT(dr.v(i).norm(), 1e-9 * scale) << i;
    EXPECT_NEAR(rotation_system.density()[static_cast<std::size_t>(i)], rho0, 1e-9 * rho0) << i;
  }
}

TEST(TotalLagrangianSph, ConservesMomentumAndEnergyWithHourglassControl) {
  SphOptions o = total_lagrangian_options();
  o.hourglass = 1.0;
  o.alpha = 0.1, o.beta = 0.1;
  ParticleSet<2> p = block(10, 8);
  SphSystem<2> system(p, o, 2);
  shake(p, 0.1 * d0, 5);
  const std::vector<double> ydot = rates(system, p);
  const SphBalance b = sph_balance(p, ydot);
  EXPECT_LT(b.momentum, 1e-12 * b.momentum_scale);
  EXPECT_LT(std::abs(b.power), 1e-12 * b.power_scale);
}

/// Σ V0 Ψ(F_i), Ψ = λ/2 (tr E)² + μ E : E (plane strain), with F from the bonds.
double strain_energy(const ReferenceBonds<2>& bonds, const std::vector<double>& x, Index n) {
  const double lambda = rho0 * c0 * c0 - 2.0 * shear / 3.0;
  double total = 0.0;
  for (Index i = 0; i < n; ++i) {
    const Mat<2> F = bonds.deformation_gradient(i, x.data());
    const Mat<2> E = 0.5 * (F.transpose() * F - Mat<2>::Identity());
    total += d0 * d0 * (0.5 * lambda * E.trace() * E.trace() + shear * (E.array() * E.array()).sum());
  }
  return total;
}

TEST(TotalLagrangianSph, StressPowerIsTheRateOfTheStrainEnergy) {
  const SphOptions o = total_lagrangian_options();  // no viscosity, no hourglass penalty
  ParticleSet<2> p = block(10, 8);
  const auto n = static_cast<std::size_t>(p.n());
  ThreadPool pool(1);
  ReferenceBonds<2> bonds;
  {
    const std::vector<double> x0(p.state().positions().begin(), p.state().positions().end());
    bonds.build(x0, std::vector<double>(n, 1.3 * d0), std::vector<double>(n, d0 * d0), std::vector<int>(n, 0), o.kernel,
                pool);
  }
  SphSystem<2> system(p, o, 2);
  shake(p, 0.05 * d0, 7);
  const std::vector<double> ydot = rates(system, p);
  const StateView<2, const double> d{ydot.data(), p.layout()};
  double power = 0.0;  // Σ m v · a: the work rate of the internal forces
  for (Index i = 0; i < p.n(); ++i) power += p.mass(i) * p.state().v(i).dot(d.v(i));
  const double eps = 1e-7;
  std::vector<double> plus(p.state().positions().begin(), p.state().positions().end()), minus = plus;
  for (Index i = 0; i < p.n(); ++i)
    for (int k = 0; k < 2; ++k) {
      plus[static_cast<std::size_t>(2 * i + k)] += eps * p.state().v(i)[k];
      minus[static_cast<std::size_t>(2 * i + k)] -= eps * p.state().v(i)[k];
    }
  const double rate = (strain_energy(bonds, plus, p.n()) - strain_energy(bonds, minus, p.n())) / (2.0 * eps);
  EXPECT_NEAR(-power / rate, 1.0, 1e-6) << "power " << power << " dPsi/dt " << rate;
}

}  // namespace
}  // namespace xefg
