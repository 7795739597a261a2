// The finite-strain material registry and its laws: the neo-Hookean stress against its closed
// form (uniaxial and volumetric stretch), the dual tangent of both built-in laws against
// finite differences (in the 3D and the plane dual widths), named history fields, the
// linearisation at F = I, unknown names with did-you-mean, and a plane-strain neo-Hookean block
// compressed by Newton's method against the closed form of homogeneous uniaxial stress.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/assembly/quasi_static.hpp"
#include "framework/materials/finite_strain_j2.hpp"
#include "framework/materials/neo_hookean.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {
namespace {

constexpr double E = 200e3, nu = 0.3;  // MPa
constexpr double mu = E / (2.0 * (1.0 + nu)), lame = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));

const NeoHookeanMaterial neo_hookean(NeoHookeanLaw{IsotropicElastic{E, nu}});
const FiniteStrainJ2Material j2(FiniteStrainJ2Law{FiniteStrainJ2::from_young_poisson(E, nu, 700.0, 300.0)});

std::vector<double> virgin(const FiniteStrainMaterial& m) {
  std::vector<double> h(static_cast<std::size_t>(m.history_size()));
  m.initial_history(h);
  return h;
}

Mat<3> kirchhoff(const FiniteStrainMaterial& m, const Mat<3>& F) {
  const auto h = virgin(m);
  return m.first_piola(F, h.data(), nullptr) * F.transpose();
}

// τ = μ(b − I) + λ ln J I typed here: F = diag(l, 1, 1) gives τ_xx = μ(l² − 1) + λ ln l,
// τ_yy = τ_zz = λ ln l; F = a I gives τ = (μ(a² − 1) + 3λ ln a) I.
TEST(NeoHookean, KirchhoffStressUnderUniaxialAndVolumetricStretchIsTheClosedForm) {
  for (const double l : {0.5, 0.9, 1.3}) {
    const Mat<3> tau = kirchhoff(neo_hookean, Vec<3>(l, 1.0, 1.0).asDiagonal());
    EXPECT_NEAR(tau(0, 0), mu * (l * l - 1.0) + lame * std::log(l), 1e-10 * E);
    EXPECT_NEAR(tau(1, 1), lame * std::log(l), 1e-10 * E);
    EXPECT_NEAR(tau(2, 2), lame * std::log(l), 1e-10 * E);
    EXPECT_NEAR(tau(0, 1), 0.0, 1e-12 * E);
  }
  for (const double a : {0.8, 1.1}) {
    const Mat<3> tau = kirchhoff(neo_hookean, a * Mat<3>::Identity());
    const Mat<3> expected = (mu * (a * a - 1.0) + 3.0 * lame * std::log(a)) * Mat<3>::Identity();
    EXPECT_LT((tau - expected).norm(), 1e-10 * E);
  }
  // Simple shear F = I + γ e_x ⊗ e_y: b_xy = γ, J = 1, so τ_xy = μγ and τ_yy = 0.
  Mat<3> F = Mat<3>::Identity();
  F(0, 1) = 0.4;
  const Mat<3> tau = kirchhoff(neo_hookean, F);
  EXPECT_NEAR(tau(0, 1), mu * 0.4, 1e-10 * E);
  EXPECT_NEAR(tau(1, 1), 0.0, 1e-10 * E);
  EXPECT_NEAR(tau(0, 0), mu * 0.16, 1e-10 * E);
}

/// max |∂P/∂F (dual, all nine inputs) − central differences| / max |∂P/∂F| at F from the virgin
/// history, and the same for the plane components (xx, xy, yx, yy, zz) in the narrower dual.
double tangent_deviation(const FiniteStrainMaterial& m, const Mat<3>& F) {
  const auto h = virgin(m);
  Mat3Of<Dual<10>> F10;
  Mat3Of<Dual<6>> F6;
  constexpr int plane[5][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 2}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F10(i, j) = Dual<10>::variable(F(i, j), 3 * i + j), F6(i, j) = Dual<6>(F(i, j));
  for (int c = 0; c < 5; ++c) F6(plane[c][0], plane[c][1]).d[c] = 1.0;
  const Mat3Of<Dual<10>> P10 = m.first_piola(F10, h.data(), nullptr);
  const Mat3Of<Dual<6>> P6 = m.first_piola(F6, h.data(), nullptr);
  double worst = 0.0, scale = 0.0;
  const double step = 1e-6;
  for (int k = 0; k < 9; ++k) {
    Mat<3> Fp = F, Fm = F;
    Fp(k / 3, k % 3) += step, Fm(k / 3, k % 3) -= step;
    const Mat<3> fd = (m.first_piola(Fp, h.data(), nullptr) - m.first_piola(Fm, h.data(), nullptr)) / (2.0 * step);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        worst = std::max(worst, std::abs(P10(i, j).d[k] - fd(i, j)));
        scale = std::max(scale, std::abs(fd(i, j)));
        for (int c = 0; c < 5; ++c)
          if (3 * plane[c][0] + plane[c][1] == k) worst = std::max(worst, std::abs(P6(i, j).d[c] - fd(i, j)));
      }
  }
  return worst / scale;
}

TEST(FiniteStrainMaterial, DualTangentOfEachBuiltInLawEqualsFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (const double amplitude : {1e-3, 0.2}) {  // J2: elastic, then far into the plastic range
    Mat<3> F = Mat<3>::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += amplitude * d(rng);
    EXPECT_LT(tangent_deviation(neo_hookean, F), 1e-7) << "neo-hookean, amplitude " << amplitude;
    EXPECT_LT(tangent_deviation(j2, F), 1e-6) << "j2, amplitude " << amplitude;
  }
}

TEST(FiniteStrainMaterial, HistoryFieldsAreFoundByName) {
  EXPECT_EQ(j2.history_size(), 7);
  EXPECT_EQ(j2.history_index("plastic_strain"), 6);
  EXPECT_EQ(j2.find_history("cp_inv_xx"), 0);
  EXPECT_FALSE(j2.find_history("damage").has_value());
  try {
    (void)j2.history_index("damage");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'j2' has no history field 'damage' (it has: cp_inv_xx"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(neo_hookean.history_size(), 0);
  EXPECT_FALSE(neo_hookean.find_history("plastic_strain").has_value());
  // The plastic strain a plastic step writes is the field of that name.
  std::vector<double> in = virgin(j2), out(in.size());
  (void)j2.first_piola(Mat<3>(Vec<3>(0.9, 1.0 / 0.9, 1.0).asDiagonal()), in.data(), out.data());
  EXPECT_GT(out[static_cast<std::size_t>(j2.history_index("plastic_strain"))], 0.09);
}

// A law without small_strain_elastic gets E and ν from its tangent at F = I.
struct NeoHookeanWithoutConstants {
  static constexpr const char* name = "neo-hookean-bare";
  NeoHookeanLaw law;
  [[nodiscard]] std::vector<std::string> history_names() const { return {}; }
  template <class Scalar>
  Mat3Of<Scalar> kirchhoff_stress(const Mat3Of<Scalar>& F, const double* in, double* out) const {
    return law.kirchhoff_stress<Scalar>(F, in, out);
  }
};

TEST(FiniteStrainMaterial, LinearisationAtTheIdentityGivesYoungsModulusAndPoissonsRatio) {
  const FiniteStrainMaterialOf<NeoHookeanWithoutConstants> bare(
      NeoHookeanWithoutConstants{NeoHookeanLaw{IsotropicElastic{E, nu}}});
  const IsotropicElastic e = bare.small_strain_elastic();
  EXPECT_NEAR(e.youngs_modulus, E, 1e-9 * E);
  EXPECT_NEAR(e.poisson_ratio, nu, 1e-12);
  const IsotropicElastic from_j2 = linearised_elastic(j2);  // Hencky on ln b_e at F = I
  EXPECT_NEAR(from_j2.youngs_modulus, E, 1e-9 * E);
  EXPECT_NEAR(from_j2.poisson_ratio, nu, 1e-12);
}

TEST(FiniteStrainMaterial, RegistryOffersTheBuiltInLawsAndSuggestsTheNearestName) {
  Registries r;
  register_framework(r);
  EXPECT_TRUE(r.finite_strain_materials.contains("j2"));
  EXPECT_TRUE(r.finite_strain_materials.contains("neo-hookean"));
  try {
    (void)r.finite_strain_materials.get("neo-hooken");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown finite-strain material 'neo-hooken'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'neo-hookean'"), std::string::npos) << m;
  }
  EXPECT_TRUE(r.finite_strain_materials.get("j2").schema.find("yield_stress") != nullptr);
}

/// The lateral stretch s of a neo-Hookean body in plane strain under the axial stretch l with
/// τ_xx = μ(s² − 1) + λ ln(s l) = 0 (increasing in s), by bisection.
double lateral_stretch_in_plane_strain(double l) {
  double lo = 0.5, hi = 3.0;
  for (int i = 0; i < 200; ++i) {
    const double s = 0.5 * (lo + hi);
    (mu * (s * s - 1.0) + lame * std::log(s * l) > 0.0 ? hi : lo) = s;
  }
  return 0.5 * (lo + hi);
}

// A perturbed 4 × 6 Q4 block W0 × H0 in plane strain on rollers (x = 0, y = 0), its top pressed
// to the stretch l = 0.6 and its right side free: homogeneous, F = diag(s, l, 1) with s from
// τ_xx = μ(s² − 1) + λ ln(s l) = 0 (bisection here). The top force per unit thickness is
// τ_yy W0 / l and the deformed area s l W0 H0.
TEST(NeoHookean, PlaneStrainBlockCompressedByNewtonFollowsTheHomogeneousClosedForm) {
  const double W0 = 1.0, H0 = 1.5, final_stretch = 0.6;
  const auto material = std::make_shared<const NeoHookeanMaterial>(NeoHookeanLaw{IsotropicElastic{E, nu}});
  const FiniteStrainSolid<2> solid(ElasticModel::PlaneStrain, material, VolumetricTreatment::None);
  BoxSpec<2> box;
  box.size = Vec<2>(W0, H0), box.divisions = {4, 6}, box.perturbation = 0.2, box.seed = 4;
  const Mesh<2> mesh = structured_mesh(box);
  const LagrangeFE<2> fe(mesh);
  const MeshGauss<2> gauss(mesh, 3);
  const DofMap dofs(fe.n_basis(), 2);
  ComponentMask<2> x_only, y_only;
  x_only.on = {true, false}, y_only.on = {false, true};
  const auto fixed = [](const Vec<2>&, double) { return Vec<2>::Zero(); };
  const auto pressed = [&](const Vec<2>&, double t) { return Vec<2>(0.0, (final_stretch - 1.0) * H0 * t); };
  const std::vector<PrescribedMotion<2>> motions{
      {"ymax", y_only, pressed}, {"ymin", y_only, fixed}, {"xmin", x_only, fixed}};
  BcOptions bc;
  bc.method = "direct";
  SolverOptions so;
  so.n_threads = 1;
  QuasiStaticSolver<2> solver(fe, mesh, gauss, dofs, ElasticModel::PlaneStrain, material->small_strain_elastic(),
                              {{&gauss, &solid, "solid"}}, motions, bc, so, NewtonOptions{});
  StepControl control;
  control.initial_step = control.max_step = 0.1;
  struct Sample {
    double stretch, force, area;
  };
  std::vector<Sample> samples;
  const auto report = run_load_steps<2>(solver, control, [&](const StepRecord& record) {
    samples.push_back({1.0 + (final_stretch - 1.0) * record.time, solver.reactions()[0][1],
                       deformed_volume(solid, gauss, fe, dofs, solver.u())});
    return true;
  });
  EXPECT_TRUE(report.completed);
  EXPECT_GE(samples.size(), 10U);
  for (const Sample& sample : samples) {
    const double l = sample.stretch, s = lateral_stretch_in_plane_strain(l);
    const double tau_yy = mu * (l * l - 1.0) + lame * std::log(s * l);
    EXPECT_NEAR(sample.force / (tau_yy * W0 / l), 1.0, 1e-8) << "stretch " << l;
    EXPECT_NEAR(sample.area / (s * l * W0 * H0), 1.0, 1e-10) << "stretch " << l;
  }
}

}  // namespace
}  // namespace xefg
