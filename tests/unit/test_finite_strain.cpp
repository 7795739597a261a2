// Finite-strain J2 solids: the material is objective (a rigid rotation of 90° stresses nothing,
// a rotated plastic state rotates its stress), its dual-number tangent equals finite
// differences of the stress, the assembled tangent of the total-Lagrangian solid (with and
// without the F-bar cell mean, plane strain, axisymmetric, 3D, FE and EFG) equals finite
// differences of the residual, and a rigid rotation of 90° of a whole patch leaves no residual.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/assembly/quasi_static.hpp"
#include "framework/materials/finite_strain_j2.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "meshfree/efg/mls.hpp"

namespace xefg {
namespace {

const FiniteStrainJ2 steel_parameters = FiniteStrainJ2::from_young_poisson(200e3, 0.3, 700.0, 300.0);  // MPa
const auto steel = std::make_shared<const FiniteStrainJ2Material>(FiniteStrainJ2Law{steel_parameters});

Mat<3> rotation_z(double angle) {
  Mat<3> R = Mat<3>::Identity();
  R(0, 0) = R(1, 1) = std::cos(angle);
  R(0, 1) = -std::sin(angle), R(1, 0) = std::sin(angle);
  return R;
}

std::vector<double> initial_state() {
  std::vector<double> s(static_cast<std::size_t>(steel->history_size()));
  steel->initial_history(s);
  return s;
}

// The logarithm of b = R diag(λ) Rᵀ is R diag(ln λ) Rᵀ: for a rotation about z (the plane
// strain and axisymmetric block form, closed-form path) and a general one (iterative path),
// including a repeated eigenvalue; exp undoes it.
TEST(FiniteStrainJ2, SymmetricLogAndExpOfKnownEigenDecompositions) {
  Mat<3> general;
  general = Eigen::AngleAxisd(0.7, Vec<3>(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  for (const Mat<3>& R : {rotation_z(0.3), rotation_z(-2.0), general})
    for (const Vec<3>& lambda : {Vec<3>(0.5, 1.7, 1.1), Vec<3>(1.2, 1.2, 0.8), Vec<3>(1.0, 1.0, 1.0)}) {
      const Mat<3> b = R * lambda.asDiagonal() * R.transpose();
      const Mat<3> expected = R * lambda.array().log().matrix().asDiagonal() * R.transpose();
      EXPECT_LT((symmetric_log(b) - expected).norm(), 1e-14);
      EXPECT_LT((symmetric_exp(expected) - b).norm(), 1e-14);
    }
}

TEST(FiniteStrainJ2, RigidRotationOf90DegreesStressesNothingAndRotatesAPlasticState) {
  const auto s0 = initial_state();
  const Mat<3> R = rotation_z(std::numbers::pi / 2);
  const Mat<3> P = steel->first_piola(R, s0.data(), nullptr);
  EXPECT_LT(P.norm(), 1e-10 * 700.0) << P;
  // A plastic stretch, then the same stretch rotated: τ(R F) = R τ(F) Rᵀ, same plastic strain.
  Mat<3> F = Mat<3>::Identity();
  F(0, 0) = 1.08, F(1, 1) = 0.9, F(0, 1) = 0.05;
  std::vector<double> a(s0.size()), b(s0.size());
  const auto ep = static_cast<std::size_t>(steel->history_index("plastic_strain"));
  const Mat<3> tau = steel->first_piola(F, s0.data(), a.data()) * F.transpose();
  const Mat<3> RF = R * F;
  const Mat<3> tau_rotated = steel->first_piola(RF, s0.data(), b.data()) * RF.transpose();
  EXPECT_GT(a[ep], 0.01);  // plastic
  EXPECT_NEAR(a[ep], b[ep], 1e-12);
  EXPECT_LT((tau_rotated - R * tau * R.transpose()).norm(), 1e-9 * tau.norm());
  // Unloading back to the rotated plastic state's own elastic part: after the rotation alone
  // (F = R on top of the converged state) the Kirchhoff stress just rotates.
  const Mat<3> tau_after = steel->first_piola(RF, a.data(), nullptr) * RF.transpose();
  EXPECT_LT((tau_after - R * tau * R.transpose()).norm(), 1e-9 * tau.norm());
}

TEST(FiniteStrainJ2, DualTangentEqualsFiniteDifferencesInTheElasticAndPlasticRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const auto s0 = initial_state();
  for (const double amplitude : {1e-3, 0.2}) {  // elastic, then far into the plastic range
    Mat<3> F = Mat<3>::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += amplitude * d(rng);
    Eigen::Matrix<Dual<10>, 3, 3> Fd;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Fd(i, j) = Dual<10>::variable(F(i, j), 3 * i + j);
    const auto P = steel->first_piola(Fd, s0.data(), nullptr);
    double max_error = 0.0, scale = 0.0;
    for (int c = 0; c < 9; ++c) {
      const double h = 1e-6;
      Mat<3> Fp = F, Fm = F;
      Fp(c / 3, c % 3) += h, Fm(c / 3, c % 3) -= h;
      const Mat<3> fd =
          (steel->first_piola(Fp, s0.data(), nullptr) - steel->first_piola(Fm, s0.data(), nullptr)) / (2 * h);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          max_error = std::max(max_error, std::abs(P(i, j).d[c] - fd(i, j)));
          scale = std::max(scale, std::abs(fd(i, j)));
        }
    }
    EXPECT_LT(max_error, 1e-6 * scale) << "amplitude " << amplitude;
  }
  // Repeated eigenvalues (b_e = I): the Daleckii–Krein limit gives the elastic moduli exactly.
  Eigen::Matrix<Dual<10>, 3, 3> Fd;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Fd(i, j) = Dual<10>::variable(i == j ? 1.0 : 0.0, 3 * i + j);
  const auto P = steel->first_piola(Fd, s0.data(), nullptr);
  const double G = steel_parameters.j2.shear_modulus, K = steel_parameters.bulk_modulus;
  EXPECT_NEAR(P(0, 0).d[0], K + 4.0 * G / 3.0, 1e-9 * K);  // ∂P_xx/∂F_xx = λ + 2G
  EXPECT_NEAR(P(0, 1).d[1], G, 1e-9 * G);                  // ∂P_xy/∂F_xy = G
  EXPECT_NEAR(P(0, 1).d[3], G, 1e-9 * G);                  // ∂P_xy/∂F_yx = G
}

/// A perturbed 2 × 2 patch, its approximation (FE or EFG) and a Gauss rule.
struct Patch2 {
  Mesh<2> mesh;
  std::unique_ptr<Approximation<2>> approximation;
  std::unique_ptr<MeshGauss<2>> gauss;
  Patch2(CellType type, bool meshfree, Vec<2> origin = Vec<2>(0.5, 0.0)) {
    BoxSpec<2> box;
    box.origin = origin;
    box.divisions = {3, 3};
    box.cell_type = type;
    box.perturbation = 0.2;
    box.seed = 5;
    mesh = structured_mesh(box);
    if (meshfree)
      approximation = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
    else
      approximation = std::make_unique<LagrangeFE<2>>(mesh);
    gauss = std::make_unique<MeshGauss<2>>(mesh, meshfree ? 6 : 2 * cell_info(type).order + 1);
  }
};

/// max |K du − (r(u + h du) − r(u − h du)) / 2h| / max |K du| over a random u and du (the
/// residuals alone, without the tangent).
template <int dim>
double tangent_error(const Approximation<dim>& approximation, const QuadratureScheme<dim>& scheme,
                     const FiniteStrainSolid<dim>& solid, double amplitude) {
  const DofMap dofs(approximation.n_basis(), dim);
  Assembler<dim> assembler(approximation, dofs, 1);
  assembler.build_pattern({&scheme});
  QuadratureState state(scheme, solid);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vector u(dofs.n_field_dofs()), du(dofs.n_field_dofs());
  for (Index i = 0; i < u.size(); ++i) u[i] = amplitude * d(rng), du[i] = d(rng);
  SparseMatrix K = assembler.make_matrix();
  Vector r = Vector::Zero(u.size());
  assembler.add(scheme, solid, &K, &r, u, &state);
  const double h = 1e-7;
  Vector rp = Vector::Zero(u.size()), rm = Vector::Zero(u.size());
  assembler.add(scheme, solid, nullptr, &rp, Vector(u + h * du), &state);
  assembler.add(scheme, solid, nullptr, &rm, Vector(u - h * du), &state);
  // The residual alone (plain doubles: explicit dynamics, forces) equals the one assembled
  // with the tangent (dual numbers).
  Vector r_alone = Vector::Zero(u.size());
  assembler.add(scheme, solid, nullptr, &r_alone, u, &state);
  EXPECT_LT((r_alone - r).lpNorm<Eigen::Infinity>(), 1e-12 * r.lpNorm<Eigen::Infinity>());
  const Vector Kdu = K * du;
  return (Kdu - (rp - rm) / (2 * h)).lpNorm<Eigen::Infinity>() / Kdu.lpNorm<Eigen::Infinity>();
}

TEST(FiniteStrainSolid, TangentEqualsFiniteDifferencesOfTheResidual) {
  for (const bool meshfree : {false, true})
    for (const auto model : {ElasticModel::PlaneStrain, ElasticModel::Axisymmetric})
      for (const auto volumetric : {VolumetricTreatment::None, VolumetricTreatment::CellMean}) {
        const Patch2 patch(CellType::Q4, meshfree);
        const FiniteStrainSolid<2> solid(model, steel, volumetric);
        // 0.03: plastic at most points (ε_y = 0.0035), J > 0 everywhere.
        EXPECT_LT(tangent_error<2>(*patch.approximation, *patch.gauss, solid, 0.03), 1e-6)
            << (meshfree ? "efg " : "fe ") << to_string(model) << " f_bar "
            << (volumetric == VolumetricTreatment::CellMean);
      }
  BoxSpec<3> box;
  box.divisions = {2, 2, 2};
  box.perturbation = 0.2;
  const Mesh<3> mesh = structured_mesh(box);
  const LagrangeFE<3> fe(mesh);
  const MeshGauss<3> gauss(mesh, 3);
  for (const auto volumetric : {VolumetricTreatment::None, VolumetricTreatment::CellMean})
    EXPECT_LT(tangent_error<3>(fe, gauss, FiniteStrainSolid<3>(ElasticModel::Solid3D, steel, volumetric), 0.05), 1e-6);
}

TEST(FiniteStrainSolid, RigidRotationOf90DegreesOfAPatchLeavesNoResidual) {
  const Mat<3> R = rotation_z(std::numbers::pi / 2);
  for (const bool meshfree : {false, true}) {
    const Patch2 patch(CellType::Q4, meshfree);
    const FiniteStrainSolid<2> solid(ElasticModel::PlaneStrain, steel, VolumetricTreatment::CellMean);
    const DofMap dofs(patch.approximation->n_basis(), 2);
    Assembler<2> assembler(*patch.approximation, dofs, 1);
    assembler.build_pattern({patch.gauss.get()});
    QuadratureState state(*patch.gauss, solid);
    // Nodal coefficients of u = (R − I) X: FE interpolates, linear MLS reproduces it exactly.
    Vector u(dofs.n_field_dofs());
    for (Index I = 0; I < patch.approximation->n_basis(); ++I) {
      const Vec<2> X = patch.approximation->basis_node(I);
      const Vec<3> x = R * Vec<3>(X[0], X[1], 0.0);
      u[2 * I] = x[0] - X[0], u[2 * I + 1] = x[1] - X[1];
    }
    Vector r = Vector::Zero(u.size());
    assembler.add(*patch.gauss, solid, nullptr, &r, u, &state);
    EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-9 * 700.0) << (meshfree ? "efg" : "fe");
  }
}

}  // namespace
}  // namespace xefg

namespace xefg {
namespace {

// Homogeneous uniaxial compression of an axisymmetric cylinder (FE Q4, and EFG on a Gauss background) (R = 1, H = 1.5,
// frictionless ends) to 50 %: the true (Kirchhoff) stress follows τ = (σ_y0 + H|ε|) / (1 + H/E) with ε = ln(h/h0)
// (Hencky elasticity, isochoric plastic flow), the axial force is τ A0 h0/h, and the volume is V0 exp(−τ(1 − 2ν)/E)
// (the elastic dilatation only).
struct CompressionResult {
  double max_force_error = 0.0, max_volume_error = 0.0;
  int steps = 0;
  bool completed = false;
  double total_step = 0.0;
};

/// The uniaxial Kirchhoff stress at log strain ε for the yield curve σ_y(ε_p): the root of
/// τ = σ_y(ε − τ/E) by bisection (elastic while Eε ≤ σ_y(0)); the test's own oracle.
double uniaxial_kirchhoff(double E, const std::function<double(double)>& yield, double strain) {
  if (E * strain <= yield(0.0)) return E * strain;
  double lo = yield(0.0), hi = E * strain;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid - yield(strain - mid / E) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

CompressionResult compress(
    bool meshfree, VolumetricTreatment volumetric, std::shared_ptr<const FiniteStrainMaterial> material = steel,
    const std::function<double(double)>& yield = [](double ep) { return 700.0 + 300.0 * ep; }) {
  BoxSpec<2> box;
  box.size = Vec<2>(1.0, 1.5);
  box.divisions = {4, 6};
  box.perturbation = 0.2;
  box.seed = 2;
  const Mesh<2> mesh = structured_mesh(box);
  std::unique_ptr<Approximation<2>> approximation;
  if (meshfree)
    approximation = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  else
    approximation = std::make_unique<LagrangeFE<2>>(mesh);
  const MeshGauss<2> gauss(mesh, meshfree ? 6 : 3);
  const DofMap dofs(approximation->n_basis(), 2);
  const FiniteStrainSolid<2> solid(ElasticModel::Axisymmetric, material, volumetric);
  const double E = 200e3, nu = 0.3, h0 = 1.5, area = std::numbers::pi;
  ComponentMask<2> r_only, z_only;
  r_only.on = {true, false}, z_only.on = {false, true};
  std::vector<PrescribedMotion<2>> motions{
      {"ymax", z_only, [h0](const Vec<2>&, double t) { return Vec<2>(0.0, -0.5 * h0 * t); }},
      {"ymin", z_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }},
      {"xmin", r_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }}};
  BcOptions bc;
  bc.method = meshfree ? "transformation" : "direct";
  SolverOptions so;
  so.n_threads = 1;
  QuasiStaticSolver<2> solver(*approximation, mesh, gauss, dofs, ElasticModel::Axisymmetric, IsotropicElastic{E, nu},
                              {{&gauss, &solid, "solid"}}, motions, bc, so, NewtonOptions{});
  const double V0 = deformed_volume(solid, gauss, *approximation, dofs, Vector::Zero(dofs.n_field_dofs()));
  EXPECT_NEAR(V0, area * h0, 1e-9);
  CompressionResult out;
  StepControl control;
  control.initial_step = control.max_step = 0.05;
  const auto report = run_load_steps<2>(solver, control, [&](const StepRecord& record) {
    const double h = h0 * (1.0 - 0.5 * record.time), strain = std::log(h0 / h);
    const double tau = uniaxial_kirchhoff(E, yield, strain);
    const double force = -solver.reactions()[0][1];
    out.max_force_error = std::max(out.max_force_error, std::abs(force / (tau * area * h0 / h) - 1.0));
    const double volume = deformed_volume(solid, gauss, *approximation, dofs, solver.u());
    out.max_volume_error =
        std::max(out.max_volume_error, std::abs(volume / (V0 * std::exp(-tau * (1.0 - 2.0 * nu) / E)) - 1.0));
    ++out.steps;
    out.total_step += record.step_size;
    return true;
  });
  out.completed = report.completed;
  EXPECT_NEAR(out.total_step, 1.0, 1e-12);  // the steps' sizes add up to the load time reached
  return out;
}

TEST(FiniteStrainSolid, HomogeneousUniaxialCompressionTo50PercentFollowsTheTrueStressStrainCurve) {
  for (const auto volumetric : {VolumetricTreatment::None, VolumetricTreatment::CellMean}) {
    const auto fe = compress(false, volumetric);
    EXPECT_TRUE(fe.completed);
    EXPECT_GE(fe.steps, 20);
    EXPECT_LT(fe.max_force_error, 1e-7);
    EXPECT_LT(fe.max_volume_error, 1e-9);
  }
  const auto efg = compress(true, VolumetricTreatment::CellMean);
  EXPECT_TRUE(efg.completed);
  // EFG with Gauss cells is not exact: MLS functions are rational, so ∫∇φ_I ≠ ∮φ_I n to
  // quadrature precision (the integration constraint) and the φ/R hoop term is not integrated
  // exactly either. Measured: 9.9e-4 (force) and 1.6e-6 (volume); on the unperturbed grid
  // 1.3e-4 and 2.3e-7; a Gauss degree of 10 instead of 6 changes them by 3 %.
  EXPECT_LT(efg.max_force_error, 2e-3);
  EXPECT_LT(efg.max_volume_error, 1e-5);
}

// The same compression in 3D: a perturbed 3 × 3 × 4 H8 block (1 × 1 × 1.5) with symmetry planes
// x = 0, y = 0, z = 0 and the top pressed to 50 %, through the same Newton solver: the force
// follows τ A0 h0/h and the volume V0 exp(−τ(1 − 2ν)/E), with and without the F-bar cell mean.
TEST(FiniteStrainSolid, HomogeneousCompressionOfA3dBlockTo50PercentFollowsTheTrueStressStrainCurve) {
  for (const auto volumetric : {VolumetricTreatment::None, VolumetricTreatment::CellMean}) {
    BoxSpec<3> box;
    box.size = Vec<3>(1.0, 1.0, 1.5);
    box.divisions = {3, 3, 4};
    box.perturbation = 0.2;
    box.seed = 3;
    const Mesh<3> mesh = structured_mesh(box);
    const LagrangeFE<3> fe(mesh);
    const MeshGauss<3> gauss(mesh, 3);
    const DofMap dofs(fe.n_basis(), 3);
    const FiniteStrainSolid<3> solid(ElasticModel::Solid3D, steel, volumetric);
    const double E = 200e3, nu = 0.3, h0 = 1.5;
    auto only = [](int k) {
      ComponentMask<3> m;
      m.on = {k == 0, k == 1, k == 2};
      return m;
    };
    const auto zero = [](const Vec<3>&, double) { return Vec<3>::Zero(); };
    std::vector<PrescribedMotion<3>> motions{
        {"zmax", only(2), [h0](const Vec<3>&, double t) { return Vec<3>(0.0, 0.0, -0.5 * h0 * t); }},
        {"zmin", only(2), zero},
        {"xmin", only(0), zero},
        {"ymin", only(1), zero}};
    BcOptions bc;
    bc.method = "direct";
    SolverOptions so;
    so.n_threads = 1;
    QuasiStaticSolver<3> solver(fe, mesh, gauss, dofs, ElasticModel::Solid3D, IsotropicElastic{E, nu},
                                {{&gauss, &solid, "solid"}}, motions, bc, so, NewtonOptions{});
    const double V0 = deformed_volume(solid, gauss, fe, dofs, Vector::Zero(dofs.n_field_dofs()));
    EXPECT_NEAR(V0, h0, 1e-12);
    StepControl control;
    control.initial_step = control.max_step = 0.05;
    double force_error = 0.0, volume_error = 0.0;
    int steps = 0;
    const auto yield = [](double ep) { return 700.0 + 300.0 * ep; };
    const auto report = run_load_steps<3>(solver, control, [&](const StepRecord& record) {
      const double h = h0 * (1.0 - 0.5 * record.time), tau = uniaxial_kirchhoff(E, yield, std::log(h0 / h));
      force_error = std::max(force_error, std::abs(-solver.reactions()[0][2] / (tau * h0 / h) - 1.0));
      const double volume = deformed_volume(solid, gauss, fe, dofs, solver.u());
      volume_error = std::max(volume_error, std::abs(volume / (V0 * std::exp(-tau * (1.0 - 2.0 * nu) / E)) - 1.0));
      ++steps;
      return true;
    });
    EXPECT_TRUE(report.completed);
    EXPECT_GE(steps, 20);
    EXPECT_LT(force_error, 1e-7);
    EXPECT_LT(volume_error, 1e-9);
  }
}

TEST(FiniteStrainSolid, TabulatedHardeningFollowsItsPiecewiseLinearCurve) {
  FiniteStrainJ2 m = steel_parameters;
  m.j2.table = {{0.0, 700.0}, {0.1, 760.0}, {0.3, 800.0}};
  m.j2.hardening = 20.0;  // beyond the table's end
  const auto yield = [](double ep) {
    if (ep < 0.1) return 700.0 + 600.0 * ep;
    if (ep < 0.3) return 760.0 + 200.0 * (ep - 0.1);
    return 800.0 + 20.0 * (ep - 0.3);
  };
  const auto fe =
      compress(false, VolumetricTreatment::CellMean,
               std::make_shared<const FiniteStrainJ2Material>(FiniteStrainJ2Law{m}), yield);  // ε reaches ln 2 = 0.69
  EXPECT_TRUE(fe.completed);
  EXPECT_LT(fe.max_force_error, 1e-7);
  EXPECT_LT(fe.max_volume_error, 1e-9);
}

}  // namespace
}  // namespace xefg

#include "adaptivity/remesh/deformed_boundary.hpp"
#include "framework/contact/tool_contact.hpp"

namespace xefg {
namespace {

TEST(RigidTool, PlaneAndPolylineSignedDistancesAndNormals) {
  const PlaneTool<2> platen("platen", Vec<2>(0.0, 1.0), Vec<2>(0.0, -2.0), [](double t) { return Vec<2>(0.0, -t); });
  Vec<2> n;
  EXPECT_NEAR(platen.distance(Vec<2>(3.0, 0.25), 0.5, n), 0.25, 1e-15);  // the plane is at y = 0.5
  EXPECT_NEAR(n[1], -1.0, 1e-15);
  EXPECT_NEAR(platen.distance(Vec<2>(3.0, 0.75), 0.5, n), -0.25, 1e-15);
  // A die profile walked left to right, the tool on its left (above): a step up at x = 1, so
  // the tool fills y > -1 for x < 1 and y > 0 for x > 1.
  const PolylineTool die("die", {Vec<2>(0.0, -1.0), Vec<2>(1.0, -1.0), Vec<2>(1.0, 0.0), Vec<2>(2.0, 0.0)}, {});
  EXPECT_NEAR(die.distance(Vec<2>(1.5, 0.3), 0.0, n), -0.3, 1e-14);  // above the upper step: inside
  EXPECT_NEAR(n[1], -1.0, 1e-14);                                    // the outward normal, still
  EXPECT_NEAR(die.distance(Vec<2>(1.5, -0.3), 0.0, n), 0.3, 1e-14);  // below it: the body's side
  EXPECT_NEAR(n[1], -1.0, 1e-14);
  EXPECT_NEAR(die.distance(Vec<2>(0.5, -1.2), 0.0, n), 0.2, 1e-14);
  EXPECT_NEAR(die.distance(Vec<2>(1.3, -0.4), 0.0, n), 0.3, 1e-14);  // closest to the riser: outside
  EXPECT_NEAR(n[0], 1.0, 1e-14);
  // Inside, nearest to the convex vertex (1, 0): the distance to the vertex, negative.
  EXPECT_NEAR(die.distance(Vec<2>(0.7, 0.2), 0.0, n), -std::sqrt(0.13), 1e-14);
  EXPECT_GT(n.dot(Vec<2>(0.3, -0.2)), 0.0);  // pointing out of the tool, towards the vertex
}

// Fillets as true arcs: the distance to a quarter circle is |x − c| − ρ exactly, the normal is
// radial, and the normal's derivative agrees with finite differences of the normal, for a
// counter-clockwise (tool inside the circle) and a clockwise (tool outside) fillet.
TEST(RigidTool, PolylineArcsGiveExactDistancesAndTheNormalDerivative) {
  constexpr double pi = std::numbers::pi;
  // Tool below: flat top walked to −x, a convex entry fillet about (1, −1), the opening's wall.
  const PolylineTool die("die", {Vec<2>(2.0, 0.0), Vec<2>(1.0, 0.0), Vec<2>(0.0, -1.0), Vec<2>(0.0, -3.0)}, {},
                         {0.0, 0.5 * pi, 0.0});
  // Tool above: a flat walked to +x, then a concave fillet (clockwise) about (1, −1) down to (2, −1).
  const PolylineTool valley("valley", {Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0), Vec<2>(2.0, -1.0), Vec<2>(4.0, -1.0)}, {},
                            {0.0, -0.5 * pi, 0.0});
  struct Probe {
    const PolylineTool* tool;
    Vec<2> x;
    double distance;
    Vec<2> normal;
  };
  const Vec<2> c(1.0, -1.0);
  const std::vector<Probe> probes{
      {&die, Vec<2>(0.5, 0.2), (Vec<2>(0.5, 0.2) - c).norm() - 1.0, (Vec<2>(0.5, 0.2) - c).normalized()},
      {&die, Vec<2>(0.5, -0.4), (Vec<2>(0.5, -0.4) - c).norm() - 1.0, (Vec<2>(0.5, -0.4) - c).normalized()},
      {&valley, Vec<2>(1.5, -0.2), 1.0 - (Vec<2>(1.5, -0.2) - c).norm(), -(Vec<2>(1.5, -0.2) - c).normalized()},
      {&valley, Vec<2>(1.6, 0.1), 1.0 - (Vec<2>(1.6, 0.1) - c).norm(), -(Vec<2>(1.6, 0.1) - c).normalized()}};
  for (const Probe& p : probes) {
    Vec<2> n;
    Mat<2> dn;
    EXPECT_NEAR(p.tool->distance(p.x, 0.0, n, &dn), p.distance, 1e-14) << p.tool->name() << " " << p.x.transpose();
    EXPECT_NEAR((n - p.normal).norm(), 0.0, 1e-14);
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      Vec<2> np, nm;
      (void)p.tool->distance(p.x + h * Vec<2>::Unit(k), 0.0, np);
      (void)p.tool->distance(p.x - h * Vec<2>::Unit(k), 0.0, nm);
      EXPECT_NEAR((dn.col(k) - (np - nm) / (2 * h)).norm(), 0.0, 1e-8) << p.tool->name() << " column " << k;
    }
    EXPECT_GT(dn.norm(), 0.1);  // curved there
  }
  // On the flat and the straight wall the derivative vanishes; the distance is the plain one.
  Vec<2> n;
  Mat<2> dn;
  EXPECT_NEAR(die.distance(Vec<2>(1.6, 0.3), 0.0, n, &dn), 0.3, 1e-14);
  EXPECT_EQ(dn.norm(), 0.0);
  EXPECT_NEAR(die.distance(Vec<2>(-0.25, -2.0), 0.0, n, &dn), 0.25, 1e-14);  // in the opening, off its wall
  EXPECT_NEAR(n[0], -1.0, 1e-14);
  EXPECT_EQ(dn.norm(), 0.0);
}

/// A contact term on the top facets of a patch at random displacements u (amplitude a): the
/// residual r, the tangent's action K du along a random direction and the central difference
/// of the residual along it.
struct ContactProbe {
  Vector u, r, Kdu, fd;
};
ContactProbe probe_contact(const Patch2& patch, const ToolContact<2>& contact, unsigned seed, double a) {
  const FacetGauss<2> top(patch.mesh, "ymax", vertex_rule(CellType::L2));
  const DofMap dofs(patch.approximation->n_basis(), 2);
  Assembler<2> assembler(*patch.approximation, dofs, 1);
  assembler.build_pattern({&top});
  QuadratureState none(top, contact);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vector u = Vector::Zero(dofs.n_field_dofs()), du(dofs.n_field_dofs());
  for (Index i = 0; i < u.size(); ++i) u[i] = a * d(rng), du[i] = d(rng);
  SparseMatrix K = assembler.make_matrix();
  Vector r = Vector::Zero(u.size()), rp = r, rm = r;
  assembler.add(top, contact, &K, &r, u, &none);
  const double h = 1e-7;
  assembler.add(top, contact, nullptr, &rp, Vector(u + h * du), &none);
  assembler.add(top, contact, nullptr, &rm, Vector(u - h * du), &none);
  return {u, r, K * du, (rp - rm) / (2 * h)};
}

// A curved punch (a circular arc above a Q4 patch): the contact tangent with the curvature
// term equals finite differences of the residual.
TEST(ToolContact, TangentOnACurvedToolEqualsFiniteDifferences) {
  const Patch2 patch(CellType::Q4, false, Vec<2>(0.0, 0.0));
  std::vector<Vec<2>> arc;
  const Vec<2> centre(0.5, 2.0);
  const double rho = 1.03, a0 = -170.0 * std::numbers::pi / 180.0, a1 = -10.0 * std::numbers::pi / 180.0;
  arc.emplace_back(centre + rho * Vec<2>(std::cos(a0), std::sin(a0)));
  arc.emplace_back(centre + rho * Vec<2>(std::cos(a1), std::sin(a1)));
  const auto punch = std::make_shared<PolylineTool>("punch", arc, ToolMotion<2>{}, std::vector<double>{a1 - a0});
  const ToolContact<2> contact(ElasticModel::Axisymmetric, punch, 1e3);
  const auto [u, r, Kdu, fd] = probe_contact(patch, contact, 5, 0.005);
  ASSERT_GT(Kdu.norm(), 0.0);  // the nodes at x = 1/3 and 2/3 are inside the arc
  EXPECT_LT((Kdu - fd).lpNorm<Eigen::Infinity>(), 1e-6 * Kdu.lpNorm<Eigen::Infinity>());
}

TEST(ToolContact, TangentEqualsFiniteDifferencesAndTheForceBalancesThePenetration) {
  const Patch2 patch(CellType::Q4, false, Vec<2>(0.0, 0.0));
  const auto platen = std::make_shared<PlaneTool<2>>("platen", Vec<2>(0.0, 0.98), Vec<2>(0.0, -1.0), ToolMotion<2>{});
  const ToolContact<2> contact(ElasticModel::Axisymmetric, platen, 1e3);
  const auto [u, r, Kdu, fd] = probe_contact(patch, contact, 4, 0.01);
  ASSERT_GT(Kdu.norm(), 0.0);  // some top nodes penetrate the plane at y = 0.98
  EXPECT_LT((Kdu - fd).lpNorm<Eigen::Infinity>(), 1e-6 * Kdu.lpNorm<Eigen::Infinity>());
  // The force on the body: Σ over penetrating nodes of ε w (−d) n, with the trapezoidal weights
  // of the top facets times 2πr (each of the 3 facets is 1/3 wide).
  double expected = 0.0;
  const auto& top_nodes = patch.mesh.boundary_nodes("ymax");
  for (const Index I : top_nodes) {
    const Vec<2> X = patch.mesh.nodes[static_cast<std::size_t>(I)];
    const double y = X[1] + u[2 * I + 1], gap = 0.98 - y;
    const bool end = std::abs(X[0]) < 1e-12 || std::abs(X[0] - 1.0) < 1e-12;
    if (gap < 0.0) expected += 1e3 * (end ? 1.0 / 6 : 1.0 / 3) * 2.0 * std::numbers::pi * X[0] * gap;
  }
  double force_y = 0.0;
  for (Index i = 1; i < r.size(); i += 2) force_y -= r[i];
  EXPECT_NEAR(force_y, expected, 1e-12 * std::abs(expected) + 1e-14);
}

TEST(DeformedDomain, ChainsTheBoundaryIntoANamedLoopAndThinsCrowdedVertices) {
  BoxSpec<2> box;
  box.size = Vec<2>(2.0, 1.0);
  box.divisions = {8, 4};
  const Mesh<2> mesh = structured_mesh(box);
  std::vector<Vec<2>> x = mesh.nodes;
  for (auto& p : x) p[0] *= 1.0 + 0.5 * p[1];  // a shear-like stretch of the top
  const PolygonDomain d = deformed_domain(mesh, x, 0.0);
  EXPECT_EQ(d.outer.vertices.size(), 24u);  // every boundary vertex, once
  EXPECT_TRUE(d.holes.empty());
  EXPECT_NEAR(signed_area(d.outer.vertices), 2.0 * 1.0 * 1.25, 1e-12);  // counter-clockwise, exact
  std::map<std::string, int> edges;
  for (const auto& n : d.outer.edge_names) ++edges[n];
  EXPECT_EQ(edges["xmin"], 4);
  EXPECT_EQ(edges["ymax"], 8);
  // Thinning at 0.3 keeps every other vertex of the 0.25-spaced bottom and the corners.
  const PolygonDomain thin = deformed_domain(mesh, x, 0.3);
  std::map<std::string, int> kept;
  for (const auto& n : thin.outer.edge_names) ++kept[n];
  EXPECT_EQ(kept["ymin"], 4);
  EXPECT_EQ(kept["xmin"], 2);
  EXPECT_NEAR(signed_area(thin.outer.vertices), 2.5, 0.05);
}

}  // namespace
}  // namespace xefg

namespace xefg {
namespace {

// Coulomb friction on a sliding platen: with the history fixed (stick points recorded), the
// residual's derivative is the tangent in both branches, and the tangential force is the
// penalty's (stick) or μ times the normal force (slide).
TEST(ToolContact, FrictionTangentEqualsFiniteDifferencesWhenStickingAndSliding) {
  const Patch2 patch(CellType::Q4, false, Vec<2>(0.0, 0.0));
  const auto platen = std::make_shared<PlaneTool<2>>("platen", Vec<2>(0.0, 0.98), Vec<2>(0.0, -1.0), ToolMotion<2>{});
  const double mu = 0.3;
  const ToolContact<2> contact(ElasticModel::PlaneStrain, platen, 1e3, mu);
  ASSERT_FALSE(contact.symmetric_tangent());
  const FacetGauss<2> top(patch.mesh, "ymax", vertex_rule(CellType::L2));
  const DofMap dofs(patch.approximation->n_basis(), 2);
  Assembler<2> assembler(*patch.approximation, dofs, 1);
  assembler.build_pattern({&top});
  QuadratureState state(top, contact);
  Vector u = Vector::Zero(dofs.n_field_dofs());
  for (const Index I : patch.mesh.boundary_nodes("ymax")) u[2 * I + 1] = 0.03;  // 0.05 into the platen
  for (const double slip : {1e-6, 0.05}) {  // stick (|ε_T g_T| < μ F_N), then slide
    // Every top point was free at the last step, at its current position shifted back by `slip`.
    auto& h = state.committed_values();
    std::vector<QuadraturePoint<2>> points;
    for (Index c = 0; c < top.n_cells(); ++c) {
      top.cell_points(c, points);
      for (std::size_t q = 0; q < points.size(); ++q) {
        const std::size_t p = static_cast<std::size_t>(state.first_point(c)) + q;
        h[3 * p] = points[q].x[0] - slip, h[3 * p + 1] = points[q].x[1] + 0.03, h[3 * p + 2] = 2.0;
      }
    }
    state.revert();
    SparseMatrix K = assembler.make_matrix();
    Vector r = Vector::Zero(u.size()), rp = r, rm = r;
    assembler.add(top, contact, &K, &r, u, &state);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    Vector du(u.size());
    for (Index i = 0; i < du.size(); ++i) du[i] = d(rng);
    const double eps = 1e-9;
    assembler.add(top, contact, nullptr, &rp, Vector(u + eps * du), &state);
    assembler.add(top, contact, nullptr, &rm, Vector(u - eps * du), &state);
    const Vector Kdu = K * du;
    EXPECT_LT((Kdu - (rp - rm) / (2 * eps)).lpNorm<Eigen::Infinity>(), 1e-6 * Kdu.lpNorm<Eigen::Infinity>())
        << "slip " << slip;
    double fx = 0.0, fy = 0.0;
    for (Index i = 0; i < r.size(); i += 2) fx -= r[i], fy -= r[i + 1];
    ASSERT_LT(fy, 0.0);  // the platen pushes the body down
    if (slip > 0.01)
      EXPECT_NEAR(fx, -mu * std::abs(fy), 1e-10 * std::abs(fy));  // sliding: opposes the slip (+x)
    else
      EXPECT_NEAR(fx, -1e3 * slip * 1.0, 1e-9);  // sticking: ε_T g_T over the unit-length face
  }
}

}  // namespace
}  // namespace xefg
