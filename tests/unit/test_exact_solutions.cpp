// The exact solutions (Timoshenko cantilever, Kirsch plate, Lamé cylinder) and the material
// matrices, checked directly: strain of the displacement by central differences against Hooke's
// law written here from E and ν, equilibrium, boundary conditions and the published reference
// values. Oracles are independent of the code under test (never its stiffness() or compliance).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "apps/cantilever/cantilever_exact.hpp"
#include "apps/l_shape/l_shape_exact.hpp"
#include "apps/plate_hole/kirsch_exact.hpp"
#include "apps/thick_cylinder/thick_cylinder.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg {
namespace {

using apps::CantileverExact;
using apps::CantileverGeometry;
using apps::KirschExact;
using apps::LShapeExact;

constexpr double pi = std::numbers::pi;
const std::vector<ElasticModel> planar_models{ElasticModel::PlaneStress, ElasticModel::PlaneStrain};

// Central differences with step h = 1e-5 ℓ (ℓ the problem's length scale): truncation
// h² |f'''| / 6 ≈ 1e-10 ℓ² |f'''| relative (the largest factor, from the (a/r)⁴ cos 4θ terms next
// to the hole, is O(10²)), round-off ε ℓ / h ≈ 2e-11. A tolerance of 1e-6 of the problem's scale
// keeps two orders of margin over the worst of these and is far below any formula error (a wrong
// ν-dependence changes a strain by O(ν) ≈ 0.1 of its scale).
constexpr double fd_step = 1e-5;
constexpr double fd_tol = 1e-6;
// Closed forms evaluated two ways agree to a few ulps; 1e-12 of the scale allows cancellation.
constexpr double round_off = 1e-12;

/// ∂f_i/∂x_j by central differences with step h.
template <int n, class F>
Eigen::Matrix<double, n, 2> central_difference(const F& f, const Vec<2>& x, double h) {
  Eigen::Matrix<double, n, 2> d;
  for (int j = 0; j < 2; ++j) {
    Vec<2> e = Vec<2>::Zero();
    e[j] = h;
    d.col(j) = (f(Vec<2>(x + e)) - f(Vec<2>(x - e))) / (2.0 * h);
  }
  return d;
}

/// (ε_xx, ε_yy, γ_xy) of a displacement gradient ∂u_i/∂x_j.
Vec<3> engineering_strain(const Mat<2>& g) {
  return {g(0, 0), g(1, 1), g(0, 1) + g(1, 0)};
}

/// (ε_xx, ε_yy, γ_xy) of the in-plane stress (σ_xx, σ_yy, σ_xy) by the three-dimensional Hooke
/// law with σ_zz = 0 (plane stress) or σ_zz = ν (σ_xx + σ_yy) (plane strain, ε_zz = 0).
Vec<3> hooke_strain(const Vec<3>& s, double E, double nu, ElasticModel model) {
  const double szz = model == ElasticModel::PlaneStrain ? nu * (s[0] + s[1]) : 0.0;
  return {(s[0] - nu * (s[1] + szz)) / E, (s[1] - nu * (s[0] + szz)) / E, 2.0 * (1.0 + nu) * s[2] / E};
}

/// div σ of a stress field (σ_xx, σ_yy, σ_xy) by central differences.
template <class F>
Vec<2> stress_divergence(const F& stress, const Vec<2>& x, double h) {
  const Eigen::Matrix<double, 3, 2> d = central_difference<3>(stress, x, h);
  return {d(0, 0) + d(2, 1), d(2, 0) + d(1, 1)};
}

/// Three-point Gauss–Legendre rule on [lo, hi] (exact to degree 5).
template <class F>
auto gauss3(const F& f, double lo, double hi) -> std::decay_t<decltype(f(lo))> {
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo), q = std::sqrt(0.6);
  return half * (5.0 / 9.0 * f(mid - half * q) + 8.0 / 9.0 * f(mid) + 5.0 / 9.0 * f(mid + half * q));
}

// ---------------------------------------------------------------------------------------------
// Timoshenko cantilever

struct CantileverCase {
  CantileverGeometry geometry;
  IsotropicElastic material;
};

// The reference beam of elasticity.md and a second one with other proportions and a high ν.
const std::vector<CantileverCase> cantilever_cases{{{48.0, 12.0, 1000.0}, {3.0e7, 0.3}},
                                                   {{5.0, 0.8, -250.0}, {2.1e5, 0.45}}};

std::vector<Vec<2>> beam_points(const CantileverGeometry& g) {
  std::vector<Vec<2>> points;
  for (double fx : {0.0, 0.1, 0.37, 0.5, 0.83, 1.0}) {
    for (double fy : {-0.5, -0.3, 0.0, 0.11, 0.5}) points.emplace_back(fx * g.length, fy * g.depth);
  }
  return points;
}

/// |σ_xx| at the root fibres, the largest stress of the beam.
double beam_stress_scale(const CantileverGeometry& g) {
  return std::abs(g.load) * g.length * (g.depth / 2.0) / (g.depth * g.depth * g.depth / 12.0);
}

TEST(ExactSolutions, CantileverStrainOfDisplacementIsHookeOfStress) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const double E = c.material.youngs_modulus, nu = c.material.poisson_ratio;
      const double h = fd_step * c.geometry.length, tol = fd_tol * beam_stress_scale(c.geometry) / E;
      const auto u = [&exact](const Vec<2>& x) { return exact.displacement(x); };
      for (const Vec<2>& x : beam_points(c.geometry)) {
        const Vec<3> from_u = engineering_strain(central_difference<2>(u, x, h));
        const Vec<3> from_sigma = hooke_strain(exact.stress(x), E, nu, model);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(from_u[i], from_sigma[i], tol) << to_string(model) << " i=" << i;
      }
    }
  }
}

TEST(ExactSolutions, CantileverGradientIsTheDerivativeOfItsDisplacement) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const ExactSolution<2> as_exact = exact.as_exact_solution();
      const double h = fd_step * c.geometry.length;
      const double tol = fd_tol * beam_stress_scale(c.geometry) / c.material.youngs_modulus;
      const auto u = [&exact](const Vec<2>& x) { return exact.displacement(x); };
      for (const Vec<2>& x : beam_points(c.geometry)) {
        const Mat<2> fd = central_difference<2>(u, x, h);
        const Mat<2> g = exact.gradient(x);
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) EXPECT_NEAR(g(i, j), fd(i, j), tol) << to_string(model) << " " << i << j;
        }
        EXPECT_TRUE(as_exact.gradient(x) == g);
        EXPECT_TRUE(as_exact.displacement(x) == exact.displacement(x));
      }
    }
  }
}

TEST(ExactSolutions, CantileverStressIsInEquilibrium) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const double h = fd_step * c.geometry.length, tol = fd_tol * beam_stress_scale(c.geometry) / c.geometry.depth;
      const auto sigma = [&exact](const Vec<2>& x) { return exact.stress(x); };
      for (const Vec<2>& x : beam_points(c.geometry)) {
        const Vec<2> div = stress_divergence(sigma, x, h);
        EXPECT_NEAR(div[0], 0.0, tol);
        EXPECT_NEAR(div[1], 0.0, tol);
      }
    }
  }
}

TEST(ExactSolutions, CantileverTopAndBottomAreTractionFree) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const double tol = round_off * beam_stress_scale(c.geometry);
      for (double fx : {0.0, 0.25, 0.6, 1.0}) {
        for (double side : {-1.0, 1.0}) {
          const Vec<2> x(fx * c.geometry.length, side * c.geometry.depth / 2.0);
          const Vec<3> s = exact.stress(x);
          EXPECT_NEAR(s[1], 0.0, tol);
          EXPECT_NEAR(s[2], 0.0, tol);
          const Vec<2> t = exact.traction(x, Vec<2>(0.0, side));
          EXPECT_NEAR(t[0], 0.0, tol);
          EXPECT_NEAR(t[1], 0.0, tol);
        }
      }
    }
  }
}

// Free body [x, L]: the end traction σ n (n = +x) has resultant P along +y and no axial force
// or moment; every cross-section carries the shear P, no axial force and the moment
// ∫ σ_xx y dy = −P (L − x) (positive P bends the beam upwards: u_y(L, 0) > 0).
TEST(ExactSolutions, CantileverSectionsCarryTheEndLoad) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const double L = c.geometry.length, D = c.geometry.depth, P = c.geometry.load;
      const double tol = round_off * std::abs(P) * L;
      const Vec<2> end_normal(1.0, 0.0);
      const Vec<2> end_force =
          gauss3([&](double y) { return exact.traction(Vec<2>(L, y), end_normal); }, -D / 2, D / 2);
      EXPECT_NEAR(end_force[0], 0.0, tol);
      EXPECT_NEAR(end_force[1], P, tol);
      const double end_moment =
          gauss3([&](double y) { return y * exact.traction(Vec<2>(L, y), end_normal)[0]; }, -D / 2, D / 2);
      EXPECT_NEAR(end_moment, 0.0, tol);
      for (double fx : {0.0, 0.3, 0.75, 1.0}) {
        const double x = fx * L;
        const auto integral = [&](auto f) { return gauss3(f, -D / 2, D / 2); };
        EXPECT_NEAR(integral([&](double y) { return exact.stress(Vec<2>(x, y))[2]; }), P, tol);
        EXPECT_NEAR(integral([&](double y) { return exact.stress(Vec<2>(x, y))[0]; }), 0.0, tol);
        EXPECT_NEAR(integral([&](double y) { return y * exact.stress(Vec<2>(x, y))[0]; }), -P * (L - x), tol);
      }
      EXPECT_GT(P * exact.tip_deflection(), 0.0);
    }
  }
}

// The class imposes its displacements at x = 0; they are those of Timoshenko's solution with the
// rigid motion fixed by u(0, 0) = 0 and u_x(0, ±D/2) = 0:
//   u_x(0, y) = −P y (2 + ν') (y² − D²/4) / (6 E' I),   u_y(0, y) = P ν' L y² / (2 E' I).
TEST(ExactSolutions, CantileverClampedEndDisplacement) {
  for (const CantileverCase& c : cantilever_cases) {
    for (ElasticModel model : planar_models) {
      const CantileverExact exact(c.geometry, c.material, model);
      const double L = c.geometry.length, D = c.geometry.depth, P = c.geometry.load;
      const double E = c.material.youngs_modulus, nu = c.material.poisson_ratio, I = D * D * D / 12.0;
      const bool strain = model == ElasticModel::PlaneStrain;
      const double Ep = strain ? E / (1.0 - nu * nu) : E, nup = strain ? nu / (1.0 - nu) : nu;
      const double scale = std::abs(exact.tip_deflection()), tol = round_off * scale;
      EXPECT_NEAR(exact.displacement(Vec<2>(0.0, 0.0)).norm(), 0.0, tol);
      EXPECT_NEAR(exact.displacement(Vec<2>(0.0, D / 2))[0], 0.0, tol);
      EXPECT_NEAR(exact.displacement(Vec<2>(0.0, -D / 2))[0], 0.0, tol);
      for (double fy : {-0.5, -0.2, 0.0, 0.35, 0.5}) {
        const double y = fy * D;
        const Vec<2> u = exact.displacement(Vec<2>(0.0, y));
        EXPECT_NEAR(u[0], -P * y * (2.0 + nup) * (y * y - D * D / 4.0) / (6.0 * Ep * I), tol);
        EXPECT_NEAR(u[1], P * nup * L * y * y / (2.0 * Ep * I), tol);
      }
    }
  }
}

// elasticity.md's table for L = 48, D = 12, E = 3e7, ν = 0.3, P = 1000 (tolerance: half a unit
// of the last printed digit). The strain energy is computed twice, as ½ ∫ σ·ε over the beam and
// as ½ ∮ t·u over its boundary (the support at x = 0 moves, so it works too); both integrands
// are polynomials of degree ≤ 4 per direction, which three Gauss points integrate exactly.
TEST(ExactSolutions, CantileverMatchesTheReferenceTable) {
  const CantileverCase& c = cantilever_cases[0];
  const double L = c.geometry.length, D = c.geometry.depth;
  const double E = c.material.youngs_modulus, nu = c.material.poisson_ratio;
  struct Row {
    ElasticModel model;
    double tip, ux_top, energy;
    double tip_tol;
  };
  for (const Row& row : {Row{ElasticModel::PlaneStress, 8.9000e-3, -1.600e-3, 4.47467, 5e-8},
                         Row{ElasticModel::PlaneStrain, 8.138e-3, -1.456e-3, 4.09067, 5e-7}}) {
    const CantileverExact exact(c.geometry, c.material, row.model);
    const std::string name = to_string(row.model);
    EXPECT_NEAR(exact.tip_deflection(), row.tip, row.tip_tol) << name;
    EXPECT_NEAR(exact.displacement(Vec<2>(L, 0.0))[1], row.tip, row.tip_tol) << name;
    EXPECT_NEAR(exact.displacement(Vec<2>(L, D / 2))[0], row.ux_top, 5e-7) << name;
    EXPECT_NEAR(exact.stress(Vec<2>(0.0, D / 2))[0], -2000.0, round_off * 2000.0) << name;
    EXPECT_NEAR(exact.stress(Vec<2>(0.0, -D / 2))[0], 2000.0, round_off * 2000.0) << name;
    EXPECT_NEAR(exact.stress(Vec<2>(0.3 * L, 0.0))[2], 125.0, round_off * 125.0) << name;

    const double domain_energy = gauss3(
        [&](double x) {
          return gauss3(
              [&](double y) {
                const Vec<3> s = exact.stress(Vec<2>(x, y));
                return 0.5 * s.dot(hooke_strain(s, E, nu, row.model));
              },
              -D / 2, D / 2);
        },
        0.0, L);
    const double boundary_work = gauss3(
        [&](double y) {
          const Vec<2> end(L, y), root(0.0, y);
          return 0.5 * (exact.traction(end, Vec<2>(1.0, 0.0)).dot(exact.displacement(end)) +
                        exact.traction(root, Vec<2>(-1.0, 0.0)).dot(exact.displacement(root)));
        },
        -D / 2, D / 2);
    EXPECT_NEAR(domain_energy, row.energy, 5e-6) << name;
    EXPECT_NEAR(boundary_work, row.energy, 5e-6) << name;
    EXPECT_NEAR(boundary_work, domain_energy, round_off * row.energy) << name;
  }
}

// ---------------------------------------------------------------------------------------------
// Kirsch plate with a hole

struct KirschCase {
  double radius, remote_stress;
  IsotropicElastic material;
};

const std::vector<KirschCase> kirsch_cases{{1.0, 1.0, {1000.0, 0.3}}, {0.25, 7.5e6, {2.1e11, 0.45}}};

/// Interior points: r from just outside the hole to far away, θ in all four quadrants
/// (including the branch cut of atan2 at θ = ±π).
std::vector<Vec<2>> plate_points(double a) {
  std::vector<Vec<2>> points;
  for (double fr : {1.02, 1.3, 2.0, 3.7, 5.0, 40.0}) {
    for (double t : {0.0, 0.3, pi / 4, 1.2, pi / 2, 2.0, 2.9, pi, -0.7, -2.5}) {
      points.emplace_back(fr * a * std::cos(t), fr * a * std::sin(t));
    }
  }
  return points;
}

TEST(ExactSolutions, KirschStrainOfDisplacementIsHookeOfStress) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const double E = c.material.youngs_modulus, nu = c.material.poisson_ratio;
      const double h = fd_step * c.radius, tol = fd_tol * 3.0 * c.remote_stress / E;
      const auto u = [&exact](const Vec<2>& x) { return exact.displacement(x); };
      for (const Vec<2>& x : plate_points(c.radius)) {
        const Vec<3> from_u = engineering_strain(central_difference<2>(u, x, h));
        const Vec<3> from_sigma = hooke_strain(exact.stress(x), E, nu, model);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(from_u[i], from_sigma[i], tol) << to_string(model) << " i=" << i << " x=" << x.transpose();
        }
      }
    }
  }
}

// The energy norm uses as_exact_solution's gradient, built from the code's own D⁻¹σ: its
// symmetric part must be the strain of the displacement (differentiated here).
TEST(ExactSolutions, KirschEnergyNormGradientIsTheStrainOfItsDisplacement) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const ExactSolution<2> as_exact = exact.as_exact_solution();
      const double h = fd_step * c.radius, tol = fd_tol * 3.0 * c.remote_stress / c.material.youngs_modulus;
      const auto u = [&exact](const Vec<2>& x) { return exact.displacement(x); };
      for (const Vec<2>& x : plate_points(c.radius)) {
        const Mat<2> fd = central_difference<2>(u, x, h);
        const Mat<2> g = as_exact.gradient(x);
        const Mat<2> sym_fd = 0.5 * (fd + fd.transpose()), sym_g = 0.5 * (g + g.transpose());
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) EXPECT_NEAR(sym_g(i, j), sym_fd(i, j), tol) << to_string(model) << " " << i << j;
        }
        EXPECT_TRUE(as_exact.displacement(x) == exact.displacement(x));
      }
    }
  }
}

TEST(ExactSolutions, KirschStressIsInEquilibrium) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const double h = fd_step * c.radius, tol = fd_tol * 3.0 * c.remote_stress / c.radius;
      const auto sigma = [&exact](const Vec<2>& x) { return exact.stress(x); };
      for (const Vec<2>& x : plate_points(c.radius)) {
        const Vec<2> div = stress_divergence(sigma, x, h);
        EXPECT_NEAR(div[0], 0.0, tol) << x.transpose();
        EXPECT_NEAR(div[1], 0.0, tol) << x.transpose();
      }
    }
  }
}

// On r = a: σ n = 0 for the normal n = (cos θ, sin θ), and the hoop stress is the textbook
// σ_θθ(a, θ) = σ₀ (1 − 2 cos 2θ) (Timoshenko & Goodier §35).
TEST(ExactSolutions, KirschHoleIsTractionFree) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const double s0 = c.remote_stress, tol = round_off * 3.0 * s0;
      for (int k = 0; k < 24; ++k) {
        const double t = -pi + 2.0 * pi * (k + 0.5) / 24.0, ct = std::cos(t), st = std::sin(t);
        const Vec<2> x(c.radius * ct, c.radius * st), n(ct, st);
        const Vec<3> s = exact.stress(x);
        EXPECT_NEAR(s[0] * ct + s[2] * st, 0.0, tol) << t;
        EXPECT_NEAR(s[2] * ct + s[1] * st, 0.0, tol) << t;
        EXPECT_NEAR(exact.traction(x, n).norm(), 0.0, tol) << t;
        EXPECT_NEAR(exact.traction(x, Vec<2>(-n)).norm(), 0.0, tol) << t;
        const double hoop = s[0] * st * st + s[1] * ct * ct - 2.0 * s[2] * st * ct;
        EXPECT_NEAR(hoop, s0 * (1.0 - 2.0 * std::cos(2.0 * t)), tol) << t;
      }
    }
  }
}

// σ_xx(0, a) = 3σ₀, σ_yy(a, 0) = −σ₀; elasticity.md's σ_xx(0, 5a) = 1.0224σ₀ and
// σ_xx(5a, 0) = 0.9024σ₀ (exact decimals); far away σ → (σ₀, 0, 0) with the (a/r)² decay of
// the formulas (|σ − σ∞| ≤ σ₀ (2.5 (a/r)² + 1.5 (a/r)⁴) per component).
TEST(ExactSolutions, KirschStressConcentrationAndFarField) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const double a = c.radius, s0 = c.remote_stress, tol = round_off * 3.0 * s0;
      EXPECT_NEAR(exact.stress(Vec<2>(0.0, a))[0], 3.0 * s0, tol);
      EXPECT_NEAR(exact.stress(Vec<2>(0.0, -a))[0], 3.0 * s0, tol);
      EXPECT_NEAR(exact.stress(Vec<2>(a, 0.0))[1], -s0, tol);
      EXPECT_NEAR(exact.stress(Vec<2>(-a, 0.0))[1], -s0, tol);
      EXPECT_NEAR(exact.stress(Vec<2>(0.0, 5.0 * a))[0], 1.0224 * s0, tol);
      EXPECT_NEAR(exact.stress(Vec<2>(5.0 * a, 0.0))[0], 0.9024 * s0, tol);
      for (double fr : {1e2, 1e4}) {
        const double q = 1.0 / (fr * fr), bound = s0 * (2.5 * q + 1.5 * q * q) + tol;
        for (double t : {0.0, 0.4, pi / 2, 2.2, -1.0}) {
          const Vec<3> s = exact.stress(Vec<2>(fr * a * std::cos(t), fr * a * std::sin(t)));
          EXPECT_NEAR(s[0], s0, bound);
          EXPECT_NEAR(s[1], 0.0, bound);
          EXPECT_NEAR(s[2], 0.0, bound);
        }
      }
    }
  }
}

// The quarter model's symmetry conditions u_y(x, 0) = 0 and u_x(0, y) = 0 hold; together with
// the strain test they fix the displacement completely (they exclude every rigid motion).
TEST(ExactSolutions, KirschDisplacementIsSymmetric) {
  for (const KirschCase& c : kirsch_cases) {
    for (ElasticModel model : planar_models) {
      const KirschExact exact(c.radius, c.remote_stress, c.material, model);
      const double a = c.radius;
      for (double fr : {1.0, 1.7, 5.0, 30.0}) {
        const double scale = c.remote_stress * fr * a / c.material.youngs_modulus, tol = round_off * scale;
        EXPECT_NEAR(exact.displacement(Vec<2>(fr * a, 0.0))[1], 0.0, tol);
        EXPECT_NEAR(exact.displacement(Vec<2>(0.0, fr * a))[0], 0.0, tol);
        // Mirror symmetry about both axes: u_x odd in x and even in y, u_y the other way round.
        const Vec<2> x(0.6 * fr * a, 0.8 * fr * a);
        const Vec<2> u = exact.displacement(x), ux = exact.displacement(Vec<2>(-x[0], x[1]));
        const Vec<2> uy = exact.displacement(Vec<2>(x[0], -x[1]));
        EXPECT_NEAR(ux[0], -u[0], tol);
        EXPECT_NEAR(ux[1], u[1], tol);
        EXPECT_NEAR(uy[0], u[0], tol);
        EXPECT_NEAR(uy[1], -u[1], tol);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Lamé thick cylinder (axisymmetric, ε_zz = 0). The oracle is Lamé's stress field
//   σ_rr = A − B / r²,  σ_θθ = A + B / r²,  σ_zz = 2νA,  A = p a² / (b² − a²),  B = A b²,
// which is in equilibrium (d(r σ_rr)/dr = σ_θθ) with σ_rr(a) = −p, σ_rr(b) = 0.

std::vector<apps::ThickCylinderOptions> cylinder_cases() {
  apps::ThickCylinderOptions reference;  // a = 1, b = 2, p = 100, E = 1000, ν = 0.3
  apps::ThickCylinderOptions other;
  other.inner_radius = 0.3;
  other.outer_radius = 1.1;
  other.pressure = 2.5e6;
  other.material = {2.1e11, 0.45};
  return {reference, other};
}

std::vector<double> wall_radii(const apps::ThickCylinderOptions& o) {
  std::vector<double> radii;
  for (double f : {0.0, 0.1, 0.33, 0.5, 0.8, 1.0})
    radii.push_back(o.inner_radius + f * (o.outer_radius - o.inner_radius));
  return radii;
}

struct LameStress {
  double rr, tt, zz;
};

LameStress lame_stress(const apps::ThickCylinderOptions& o, double r) {
  const double a = o.inner_radius, b = o.outer_radius;
  const double A = o.pressure * a * a / (b * b - a * a), B = A * b * b;
  return {A - B / (r * r), A + B / (r * r), 2.0 * o.material.poisson_ratio * A};
}

TEST(ExactSolutions, LameDisplacementHasTheStrainOfLameStresses) {
  for (const apps::ThickCylinderOptions& o : cylinder_cases()) {
    const double E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
    const double h = fd_step * o.inner_radius, scale = lame_stress(o, o.inner_radius).tt / E;
    EXPECT_NEAR(lame_stress(o, o.inner_radius).rr, -o.pressure, round_off * o.pressure);
    EXPECT_NEAR(lame_stress(o, o.outer_radius).rr, 0.0, round_off * o.pressure);
    for (double r : wall_radii(o)) {
      const LameStress s = lame_stress(o, r);
      // Oracle self-check: radial equilibrium d(r σ_rr)/dr = σ_θθ.
      const double d_r_srr = ((r + h) * lame_stress(o, r + h).rr - (r - h) * lame_stress(o, r - h).rr) / (2.0 * h);
      EXPECT_NEAR(d_r_srr, s.tt, fd_tol * E * scale) << r;
      const double u = apps::lame_radial_displacement(o, r);
      const double du =
          (apps::lame_radial_displacement(o, r + h) - apps::lame_radial_displacement(o, r - h)) / (2.0 * h);
      EXPECT_NEAR(du, (s.rr - nu * (s.tt + s.zz)) / E, fd_tol * scale) << r;
      EXPECT_NEAR(u / r, (s.tt - nu * (s.rr + s.zz)) / E, round_off * scale) << r;
    }
  }
}

TEST(ExactSolutions, LameDisplacementMeetsThePressureConditions) {
  for (const apps::ThickCylinderOptions& o : cylinder_cases()) {
    const double E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
    const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), mu = E / (2.0 * (1.0 + nu));
    const double h = fd_step * o.inner_radius;
    const auto radial_stress = [&](double r) {
      const double du =
          (apps::lame_radial_displacement(o, r + h) - apps::lame_radial_displacement(o, r - h)) / (2.0 * h);
      return (lambda + 2.0 * mu) * du + lambda * apps::lame_radial_displacement(o, r) / r;
    };
    EXPECT_NEAR(radial_stress(o.inner_radius), -o.pressure, fd_tol * o.pressure);
    EXPECT_NEAR(radial_stress(o.outer_radius), 0.0, fd_tol * o.pressure);
    EXPECT_GT(apps::lame_radial_displacement(o, o.inner_radius), 0.0);  // pressure pushes outwards
  }
}

// Navier's equation of the axisymmetric plane-strain problem, u'' + u'/r − u/r² = 0, by second
// differences with h = 1e-4 a: truncation h² u''''/12 ≈ 1e-8 and round-off 4ε u/h² ≈ 1e-7
// relative to u(a)/a², so the tolerance is 1e-5 of that scale.
TEST(ExactSolutions, LameDisplacementSatisfiesRadialEquilibrium) {
  for (const apps::ThickCylinderOptions& o : cylinder_cases()) {
    const double h = 1e-4 * o.inner_radius;
    const auto u = [&o](double r) { return apps::lame_radial_displacement(o, r); };
    const double scale = u(o.inner_radius) / (o.inner_radius * o.inner_radius);
    for (double r : wall_radii(o)) {
      const double d1 = (u(r + h) - u(r - h)) / (2.0 * h), d2 = (u(r + h) - 2.0 * u(r) + u(r - h)) / (h * h);
      EXPECT_NEAR(d2 + d1 / r - u(r) / (r * r), 0.0, 1e-5 * scale) << r;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Material matrices against the closed forms in Lamé's constants λ = Eν / ((1 + ν)(1 − 2ν)),
// μ = E / (2(1 + ν)); engineering shear strains, so the shear entries are μ.

const std::vector<IsotropicElastic> materials{{1.0, 0.3}, {2.1e11, 0.3}, {7.0e4, 0.0}, {1.0e3, 0.49}, {5.0, 0.25}};

double lame_lambda(const IsotropicElastic& m) {
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
}
double lame_mu(const IsotropicElastic& m) {
  return m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
}

/// n × n isotropic matrix with n_normal normal components first and the shears after them.
Matrix lame_form(double lambda, double mu, int n_normal, int n) {
  Matrix D = Matrix::Zero(n, n);
  for (int i = 0; i < n_normal; ++i) {
    for (int j = 0; j < n_normal; ++j) D(i, j) = i == j ? lambda + 2.0 * mu : lambda;
  }
  for (int i = n_normal; i < n; ++i) D(i, i) = mu;
  return D;
}

void expect_matrix_near(const VoigtMatrix& D, const Matrix& expected, double tol, const std::string& what) {
  ASSERT_EQ(D.rows(), expected.rows()) << what;
  ASSERT_EQ(D.cols(), expected.cols()) << what;
  for (Index i = 0; i < D.rows(); ++i) {
    for (Index j = 0; j < D.cols(); ++j)
      EXPECT_NEAR(D(i, j), expected(i, j), tol) << what << " (" << i << ", " << j << ")";
  }
}

TEST(MaterialMatrices, PlaneStrainIsTheLameForm) {
  for (const IsotropicElastic& m : materials) {
    const double lambda = lame_lambda(m), mu = lame_mu(m);
    expect_matrix_near(m.stiffness(ElasticModel::PlaneStrain), lame_form(lambda, mu, 2, 3),
                       round_off * (lambda + 2.0 * mu), "plane strain nu=" + std::to_string(m.poisson_ratio));
  }
}

TEST(MaterialMatrices, PlaneStressIsTheLameFormWithReducedLambda) {
  for (const IsotropicElastic& m : materials) {
    const double lambda = lame_lambda(m), mu = lame_mu(m);
    const double reduced = 2.0 * lambda * mu / (lambda + 2.0 * mu);
    expect_matrix_near(m.stiffness(ElasticModel::PlaneStress), lame_form(reduced, mu, 2, 3),
                       round_off * (reduced + 2.0 * mu), "plane stress nu=" + std::to_string(m.poisson_ratio));
  }
}

// Voigt order (ε_rr, ε_zz, ε_θθ, γ_rz): three normal strains, then the shear.
TEST(MaterialMatrices, AxisymmetricIsTheLameForm) {
  for (const IsotropicElastic& m : materials) {
    const double lambda = lame_lambda(m), mu = lame_mu(m);
    expect_matrix_near(m.stiffness(ElasticModel::Axisymmetric), lame_form(lambda, mu, 3, 4),
                       round_off * (lambda + 2.0 * mu), "axisymmetric nu=" + std::to_string(m.poisson_ratio));
  }
}

// Voigt order (ε_xx, ε_yy, ε_zz, γ_yz, γ_xz, γ_xy).
TEST(MaterialMatrices, Solid3DIsTheLameForm) {
  for (const IsotropicElastic& m : materials) {
    const double lambda = lame_lambda(m), mu = lame_mu(m);
    expect_matrix_near(m.stiffness(ElasticModel::Solid3D), lame_form(lambda, mu, 3, 6), round_off * (lambda + 2.0 * mu),
                       "3d nu=" + std::to_string(m.poisson_ratio));
  }
}

// D times the textbook compliance (Hooke's law in E and ν, no Lamé constants) is the identity.
TEST(MaterialMatrices, StiffnessInvertsTheTextbookCompliance) {
  for (const IsotropicElastic& m : materials) {
    const double E = m.youngs_modulus, nu = m.poisson_ratio, g = 2.0 * (1.0 + nu) / E;
    Matrix stress_c(3, 3), strain_c(3, 3), axi_c = Matrix::Zero(4, 4), solid_c = Matrix::Zero(6, 6);
    stress_c << 1.0 / E, -nu / E, 0.0, -nu / E, 1.0 / E, 0.0, 0.0, 0.0, g;
    const double f = (1.0 + nu) / E;
    strain_c << f * (1.0 - nu), -f * nu, 0.0, -f * nu, f * (1.0 - nu), 0.0, 0.0, 0.0, g;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) axi_c(i, j) = solid_c(i, j) = i == j ? 1.0 / E : -nu / E;
    }
    axi_c(3, 3) = g;
    for (int i = 3; i < 6; ++i) solid_c(i, i) = g;
    const std::vector<std::pair<ElasticModel, Matrix>> cases{{ElasticModel::PlaneStress, stress_c},
                                                             {ElasticModel::PlaneStrain, strain_c},
                                                             {ElasticModel::Axisymmetric, axi_c},
                                                             {ElasticModel::Solid3D, solid_c}};
    for (const auto& [model, compliance] : cases) {
      const VoigtMatrix D = m.stiffness(model);
      ASSERT_EQ(D.rows(), n_strains(model));
      ASSERT_EQ(D.cols(), n_strains(model));
      const Matrix product = Matrix(D) * compliance;
      // Round-off grows with the condition number (≈ (λ + 2μ)/μ ≤ 50 here).
      expect_matrix_near(VoigtMatrix(product), Matrix::Identity(D.rows(), D.cols()), 100.0 * round_off,
                         to_string(model) + " nu=" + std::to_string(nu));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// L-shaped panel, mode-I corner field (shared/references/adaptivity.md)

/// Points of the L away from the corner (the field is smooth there; FD steps stay inside).
std::vector<Vec<2>> l_shape_points() {
  return {{-0.7, 0.6}, {0.5, 0.4}, {-0.3, -0.8}, {0.9, 0.9}, {-0.9, -0.2}, {0.2, 0.05}, {-0.05, -0.3}, {-0.5, 0.0}};
}

TEST(ExactSolutions, LShapeExponentIsTheModeIRootOfTheReference) {
  EXPECT_NEAR(LShapeExact::exponent(), 0.544483736782464, 1e-14);
  const double l = LShapeExact::exponent();
  EXPECT_NEAR(std::sin(1.5 * pi * l), l, 1e-15);  // sin(3πλ/2) = λ
}

TEST(ExactSolutions, LShapeStrainOfDisplacementIsHookeOfStressAndInEquilibrium) {
  const IsotropicElastic m{1.0, 0.3};
  for (ElasticModel model : planar_models) {
    const LShapeExact exact(1.0, m, model);
    const auto u = [&exact](const Vec<2>& x) { return exact.displacement(x); };
    const auto sigma = [&exact](const Vec<2>& x) { return exact.stress(x); };
    for (const Vec<2>& x : l_shape_points()) {
      const double scale = exact.stress(x).cwiseAbs().maxCoeff(), h = fd_step;
      const Vec<3> from_u = engineering_strain(central_difference<2>(u, x, h));
      const Vec<3> from_sigma = hooke_strain(exact.stress(x), 1.0, 0.3, model);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(from_u[i], from_sigma[i], fd_tol * scale) << to_string(model) << i;
      EXPECT_LT(stress_divergence(sigma, x, h).norm(), fd_tol * scale / x.norm()) << x.transpose();
    }
  }
}

TEST(ExactSolutions, LShapeNotchFacesAreTractionFree) {
  const LShapeExact exact(1.0, IsotropicElastic{1.0, 0.3}, ElasticModel::PlaneStrain);
  for (double t = 0.05; t <= 1.0; t += 0.05) {
    const double scale = exact.stress(Vec<2>(t, 0.0)).cwiseAbs().maxCoeff();
    EXPECT_LT(exact.traction(Vec<2>(t, 0.0), Vec<2>(0.0, -1.0)).norm(), round_off * scale) << "y = 0, x = " << t;
    EXPECT_LT(exact.traction(Vec<2>(0.0, -t), Vec<2>(1.0, 0.0)).norm(), round_off * scale) << "x = 0, y = " << -t;
  }
}

// U = ½ ∮ t · u ds over the four outer edges (the notch faces carry no traction), by 3-point
// Gauss on 400 panels per edge (the field is smooth at distance ≥ 1 from the corner): the
// reference's strain energies for E = 1, ν = 0.3, A = 1.
TEST(ExactSolutions, LShapeStrainEnergyIsTheReferences) {
  struct Edge {
    Vec<2> a, b, n;
  };
  const std::vector<Edge> outer{
      {{-1, -1}, {0, -1}, {0, -1}}, {{1, 0}, {1, 1}, {1, 0}}, {{1, 1}, {-1, 1}, {0, 1}}, {{-1, 1}, {-1, -1}, {-1, 0}}};
  for (const auto& [model, reference] :
       {std::pair{ElasticModel::PlaneStrain, 4.154544227396}, std::pair{ElasticModel::PlaneStress, 4.884754673127}}) {
    const LShapeExact exact(1.0, IsotropicElastic{1.0, 0.3}, model);
    double work = 0.0;
    for (const Edge& e : outer) {
      const double length = (e.b - e.a).norm();
      const int panels = 400;
      for (int k = 0; k < panels; ++k)
        work += gauss3(
            [&](double s) {
              const Vec<2> x = e.a + s / length * (e.b - e.a);
              return exact.traction(x, e.n).dot(exact.displacement(x));
            },
            k * length / panels, (k + 1) * length / panels);
    }
    EXPECT_NEAR(0.5 * work, reference, 1e-10) << to_string(model);
  }
}

}  // namespace
}  // namespace xefg
