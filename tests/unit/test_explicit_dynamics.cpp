// Explicit dynamics of the finite-strain solid with a lumped mass: the stable step against the
// highest frequency of M⁻¹K from a dense eigen-solve, and a column struck by a ram at constant
// speed (plane strain, rollers on both sides: one-dimensional waves with the modulus
// M = λ + 2μ). Each arrival of the front at an end adds 2ρcv0A there (c = √(M/ρ); ρc is the
// acoustic impedance), and the ram starts it with ρcv0A: the ram pushes with 1, then (after the
// front's return at 2L/c) 3 times ρcv0A; the fixed end feels 0 until L/c, then 2. Checked for FE (leapfrog and an
// ARKODE table) and EFG, with the energy balance of the run.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/explicit_dynamics.hpp"
#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/materials/finite_strain_j2.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "meshfree/efg/mls.hpp"

namespace xefg {
namespace {

constexpr double E = 200e3, nu = 0.3, rho = 7.85e-9;  // MPa, t/mm³
const auto elastic_steel = std::make_shared<const FiniteStrainJ2Material>(
    FiniteStrainJ2Law{FiniteStrainJ2::from_young_poisson(E, nu, 1e9, 0.0)});

double p_wave_speed() {
  const double M = E * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
  return std::sqrt(M / rho);
}

struct Body {
  Mesh<2> mesh;
  std::unique_ptr<Approximation<2>> approximation;
  std::unique_ptr<MeshGauss<2>> gauss;
  std::unique_ptr<DofMap> dofs;
  Body(const BoxSpec<2>& box, bool meshfree) : mesh(structured_mesh(box)) {
    if (meshfree)
      approximation = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
    else
      approximation = std::make_unique<LagrangeFE<2>>(mesh);
    gauss = std::make_unique<MeshGauss<2>>(mesh, meshfree ? 4 : 2);
    dofs = std::make_unique<DofMap>(approximation->n_basis(), 2);
  }
};

TEST(ExplicitDynamics, StableStepBoundsTheHighestFrequencyOfTheLumpedSystem) {
  for (const bool meshfree : {false, true}) {
    BoxSpec<2> box;
    box.size = Vec<2>(2.0, 3.0);
    box.divisions = {4, 5};
    box.perturbation = 0.2;
    box.seed = 3;
    const Body body(box, meshfree);
    const FiniteStrainSolid<2> solid(ElasticModel::PlaneStrain, elastic_steel, VolumetricTreatment::None);
    ExplicitDynamicsOptions options;
    options.density = rho;
    options.safety = 1.0;
    ExplicitSolidSolver<2> solver(*body.approximation, body.mesh, *body.gauss, *body.dofs, ElasticModel::PlaneStrain,
                                  {{body.gauss.get(), &solid, "solid"}}, {}, options);
    const double dt = solver.stable_step();
    // The oracle: ω_max² of M^-1/2 K M^-1/2 by a dense eigen-solve of the assembled tangent.
    Assembler<2> assembler(*body.approximation, *body.dofs, 1);
    assembler.build_pattern({body.gauss.get()});
    SparseMatrix K = assembler.make_matrix();
    Vector r = Vector::Zero(body.dofs->n_field_dofs());
    QuadratureState state(*body.gauss, solid);
    assembler.add(*body.gauss, solid, &K, &r, Vector::Zero(r.size()), &state);
    const Vector s = solver.lumped_mass().cwiseSqrt().cwiseInverse();
    const Matrix A = s.asDiagonal() * Matrix(K) * s.asDiagonal();
    const double omega_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Matrix>(A).eigenvalues().maxCoeff());
    EXPECT_LE(dt, 2.0 / omega_max * (1.0 + 1e-12)) << (meshfree ? "EFG" : "FE");
    EXPECT_GE(dt, 0.4 * 2.0 / omega_max) << (meshfree ? "EFG" : "FE");  // not needlessly small
    // The lumped mass holds the body's mass (partition of unity): ρ · area per component.
    EXPECT_NEAR(solver.lumped_mass().sum(), 2.0 * rho * 6.0, 1e-12 * rho * 12.0);
  }
}

// A free body moving as a rigid translation with mass-proportional damping α: no strain, so
// M v' = −αMv and v(t) = v0 e^{−αt}; the kinetic energy decays as e^{−2αt} and the damping
// takes what the body loses (no work is done on it).
TEST(ExplicitDynamics, DampingSlowsARigidTranslationExponentially) {
  BoxSpec<2> box;
  box.divisions = {3, 3};
  box.perturbation = 0.2;
  const Body body(box, false);
  const FiniteStrainSolid<2> solid(ElasticModel::PlaneStrain, elastic_steel, VolumetricTreatment::None);
  ExplicitDynamicsOptions options;
  options.density = rho;
  options.damping = 2e5;  // 1/s: e^{−αt} = e^{−1} at 5 µs
  ExplicitSolidSolver<2> solver(*body.approximation, body.mesh, *body.gauss, *body.dofs, ElasticModel::PlaneStrain,
                                {{body.gauss.get(), &solid, "solid"}}, {}, options);
  Vector v(body.dofs->n_field_dofs());
  for (Index i = 0; i < v.size(); ++i) v[i] = i % 2 == 0 ? 300.0 : -400.0;  // mm/s
  solver.set_velocity(v);
  const double mass = solver.lumped_mass().sum() / 2.0, e0 = 0.5 * mass * 500.0 * 500.0;
  EXPECT_NEAR(solver.energies().kinetic, e0, 1e-12 * e0);
  const long steps = solver.advance(5e-6).steps;
  EXPECT_GT(steps, 10);
  EXPECT_NEAR(solver.energies().kinetic / e0, std::exp(-2.0), 1e-3 * std::exp(-2.0));
  EXPECT_NEAR(solver.velocity()[0] / 300.0, std::exp(-1.0), 1e-3);
  EXPECT_NEAR(solver.energies().damping, e0 * (1.0 - std::exp(-2.0)), 2e-3 * e0);
  EXPECT_LT(std::abs(solver.energies().internal), 1e-9 * e0);
}

struct StrikeResult {
  double ram_before = 0.0, ram_after = 0.0, base_before = 0.0, base_after = 0.0, balance = 0.0;
  long steps = 0;
};

/// The column 1 × 10 mm (plane strain), bottom fixed, rollers on both sides, the top moved
/// down at v0 from t = 0: mean forces over windows of the wave's travel, per ρ c v0 A.
StrikeResult strike(bool meshfree, ExplicitMethod method) {
  BoxSpec<2> box;
  box.size = Vec<2>(1.0, 10.0);
  box.divisions = {meshfree ? 2 : 1, 40};
  const Body body(box, meshfree);
  const FiniteStrainSolid<2> solid(ElasticModel::PlaneStrain, elastic_steel, VolumetricTreatment::None);
  const double v0 = 1000.0, c = p_wave_speed(), L = 10.0, transit = L / c;  // mm/s, mm/s, mm, s
  ComponentMask<2> x_only, y_only;
  x_only.on = {true, false}, y_only.on = {false, true};
  std::vector<PrescribedMotion<2>> motions{
      {"ymax", y_only, [v0](const Vec<2>&, double t) { return Vec<2>(0.0, -v0 * t); }},
      {"ymin", ComponentMask<2>::all(), [](const Vec<2>&, double) { return Vec<2>::Zero(); }},
      {"xmin", x_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }},
      {"xmax", x_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }}};
  ExplicitDynamicsOptions options;
  options.density = rho;
  options.integrator.method = method;
  options.integrator.rtol = 1e-4;
  options.integrator.atol = {1e-9};
  ExplicitSolidSolver<2> solver(*body.approximation, body.mesh, *body.gauss, *body.dofs, ElasticModel::PlaneStrain,
                                {{body.gauss.get(), &solid, "solid"}}, motions, options);
  const double impedance = rho * c * v0 * 1.0;  // N per mm of thickness
  StrikeResult out;
  int n_ram_before = 0, n_ram_after = 0, n_base_before = 0, n_base_after = 0;
  const int samples = 80;  // several steps per sample: the stable step sets them
  for (int i = 1; i <= samples; ++i) {
    const double t = 4.0 * transit * i / samples;
    out.steps += solver.advance(t).steps;
    const double ram = -solver.reactions()[0][1] / impedance, base = solver.reactions()[1][1] / impedance;
    const double s = t / transit;  // transits of the wave
    if (s > 0.5 && s < 1.9) out.ram_before += ram, ++n_ram_before;
    if (s > 2.5 && s < 3.9) out.ram_after += ram, ++n_ram_after;
    if (s > 0.1 && s < 0.9) out.base_before += base, ++n_base_before;
    if (s > 1.5 && s < 2.9) out.base_after += base, ++n_base_after;
  }
  out.ram_before /= n_ram_before, out.ram_after /= n_ram_after;
  out.base_before /= n_base_before, out.base_after /= n_base_after;
  out.balance = solver.energies().balance_error();
  return out;
}

void expect_one_dimensional_waves(const StrikeResult& r, double tolerance, const std::string& label) {
  EXPECT_NEAR(r.ram_before, 1.0, tolerance) << label;
  EXPECT_NEAR(r.ram_after, 3.0, 3.0 * tolerance) << label;
  EXPECT_NEAR(r.base_before, 0.0, tolerance) << label;
  EXPECT_NEAR(r.base_after, 2.0, 2.0 * tolerance) << label;
  EXPECT_LT(r.balance, 5e-3) << label;
}

TEST(ExplicitDynamics, StruckColumnCarriesPlaneWavesWithTheAcousticImpedance) {
  const auto fe = strike(false, ExplicitMethod::Leapfrog);
  std::cout << "FE leapfrog: ram " << fe.ram_before << " / " << fe.ram_after << ", base " << fe.base_before << " / "
            << fe.base_after << ", balance " << fe.balance << ", steps " << fe.steps << "\n";
  expect_one_dimensional_waves(fe, 0.02, "FE leapfrog");
  const auto erk = strike(false, ExplicitMethod::BogackiShampine);
  std::cout << "FE ARKODE: ram " << erk.ram_before << " / " << erk.ram_after << ", base " << erk.base_before << " / "
            << erk.base_after << ", balance " << erk.balance << ", steps " << erk.steps << "\n";
  expect_one_dimensional_waves(erk, 0.02, "FE ARKODE Bogacki-Shampine");
  const auto efg = strike(true, ExplicitMethod::Leapfrog);
  std::cout << "EFG leapfrog: ram " << efg.ram_before << " / " << efg.ram_after << ", base " << efg.base_before << " / "
            << efg.base_after << ", balance " << efg.balance << ", steps " << efg.steps << "\n";
  expect_one_dimensional_waves(efg, 0.03, "EFG leapfrog");
}

}  // namespace
}  // namespace xefg
