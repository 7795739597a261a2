// The options of an SPH model (the [sph] section of a scene), with the seed's names where it
// has them: kernel, momentum formulation (seed eqs. 7b, 9a–9c), density update, smoothing
// length h₀ = CSLH · d₀ fixed or varying with the density between HMIN · h₀ and HMAX · h₀,
// Monaghan's artificial viscosity, δ-SPH density diffusion, kernel-gradient correction, and the
// time-step safety factor. Units SI. The enum choices (momentum form, density update, δ form,
// solid formulation) pick template instantiations or branches of the pair loop: scenes name them
// through the registries sph_momentum_forms, sph_density_updates, sph_delta_forms and
// sph_solid_formulations, thin name → enum tables (register_sph_choices) that `xefg list` shows.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/materials/builtin_equations_of_state.hpp"
#include "framework/materials/material.hpp"
#include "meshfree/kernels/kernel.hpp"

namespace xefg {

/// The momentum equation, with σ = −p I (+ S for solids) and ∇W_ij = ∇_i W(x_i − x_j, ·):
///   standard   (7b): dv_i/dt = Σ_j m_j (σ_i/ρ_i² ∇W(h_i) + σ_j/ρ_j² ∇W(h_j))  (gather–scatter)
///   symmetric  (9a): dv_i/dt = Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²) ∇W(h_ij)
///   normalised (9b): the symmetric sum divided by the Shepard sum Σ_j (m_j/ρ_j) W_ij
///   fluid      (9c): dv_i/dt = Σ_j m_j (σ_i + σ_j)/(ρ_i ρ_j) ∇W(h_ij)
/// each minus Σ_j m_j Π_ij ∇W(h_ij) (artificial viscosity), plus gravity.
enum class MomentumForm : int { Standard, Symmetric, Normalised, Fluid };

/// The δ-SPH density diffusion term: molteni (Molteni & Colagrossi 2009: Σ (ρ_j − ρ_i) …),
/// or fourtakas (Fourtakas, Dominguez, Vacondio & Rogers 2019: the hydrostatic difference
/// ρ0 g·(x_j − x_i)/c0² removed, so a column at rest under gravity keeps its pressure).
enum class DeltaForm : int { Molteni, Fourtakas };

/// How a solid's stress follows its motion:
///   updated_lagrangian: hypo-elastic deviatoric stress (Jaumann rate) from the SPH velocity
///     gradient on the current neighbours, pressure from the equation of state; plasticity;
///   total_lagrangian: Saint Venant–Kirchhoff stress from the deformation gradient on bonds
///     fixed in the reference configuration (ReferenceBonds), with the corrected reference
///     gradient; a_i = Σ_j V0_j (P_i L0_i + P_j L0_j) ∇W0_ij / ρ0_i (Vignjevic et al. 2000). No
///     tensile instability, exact at free surfaces for linear fields; elastic only (a scene
///     with a yield stress is refused).
enum class SolidFormulation : int { UpdatedLagrangian, TotalLagrangian };

/// continuity (7a): dρ_i/dt = ρ_i Σ_j (m_j/ρ_j) (v_i − v_j)·∇W_ij; summation: ρ_i = Σ_j m_j W_ij
/// (including i itself).
enum class DensityUpdate : int { Continuity, Summation };

/// An SPH material is the library's record (framework/materials/material.hpp), composed as
/// LS-DYNA composes *MAT and *EOS: SPH reads its equation of state (required), background
/// pressure, strength part and viscosity. The strength part is the J2 record: shear modulus
/// G = 0 is a fluid; G > 0 with σ_y0 = 0 an elastic solid, hypo-elastic with the Jaumann rate
/// dS/dt = 2G (ε̇ − ⅓ tr ε̇ I) + W S − S W (W the spin) updated Lagrangian, Saint
/// Venant–Kirchhoff with K = ρ₀ c₀² total Lagrangian; σ_y0 > 0 adds J2 plasticity with
/// hardening (radial return after each step).
using SphMaterial = Material;

/// The material of a scene without [[material]] tables: Tait water (ρ₀ 1000 kg/m³, c₀ 10 m/s,
/// γ 7), no strength, no viscosity.
inline SphMaterial default_sph_material() {
  return eos_material(std::make_shared<const TaitEos>(1000.0, 10.0, 7.0));
}

/// A rigid, frictionless wall plane for impacts: moving particles stay at least d₀/2 on the side
/// the unit normal points to, and lose their velocity into the wall (inelastic contact).
struct WallPlane {
  Vec<3> point = Vec<3>::Zero();
  Vec<3> normal = Vec<3>::UnitY();
};

struct SphOptions {
  KernelType kernel = KernelType::WendlandC2;
  MomentumForm form = MomentumForm::Symmetric;
  DensityUpdate density = DensityUpdate::Continuity;
  double spacing = 0.0;  ///< d₀, m (the initial particle spacing)
  double cslh = 1.2;     ///< h₀ = cslh · d₀
  bool variable_h = false;
  double h_min = 0.2;   ///< HMIN: h ≥ h_min · h₀
  double h_max = 2.0;   ///< HMAX: h ≤ h_max · h₀
  double alpha = 0.02;  ///< artificial viscosity, linear term
  double beta = 0.0;    ///< artificial viscosity, quadratic term
  double delta = 0.0;   ///< δ-SPH density diffusion coefficient; 0.1 typical
  DeltaForm delta_form = DeltaForm::Fourtakas;
  bool kernel_correction = false;  ///< Bonet & Lok 1999 gradient correction, ½(L_i + L_j)∇W
  /// Solids: the velocity gradient (not the forces) through the corrected gradient L_i ∇W, exact
  /// for linear velocity fields, so particles at a free surface feel their full strain rate
  /// (Randles & Libersky 1996). Momentum stays conserved.
  bool velocity_gradient_correction = false;
  Vec<3> gravity = Vec<3>::Zero();  ///< m/s² (first dim components used)
  double cfl = 0.2;                 ///< dt ≤ cfl · min(dt_cv, dt_f)
  double skin = 0.1;                ///< neighbour-list skin, a fraction of the support radius
  double clump_fraction = 0.5;      ///< a pair closer than this · d₀ counts as clumped
  /// Monaghan's artificial stress (Gray, Monaghan & Swift 2001) against the tensile instability:
  /// R = −ε σ^a/ρ² on each tensile principal stress σ^a, added as f_ij^n (R_i + R_j) with
  /// f_ij = W(r_ij)/W(d₀). ε = 0: off.
  double artificial_stress = 0.0;
  double artificial_stress_exponent = 4.0;
  SolidFormulation solid_formulation = SolidFormulation::UpdatedLagrangian;
  /// Total Lagrangian: Ganzenmüller's (2015) hourglass penalty α, a pair force
  /// ½ α V0_i V0_j W0_ij E / |X_ij|² (δ_ij^i + δ_ji^j) x_ij/|x_ij| on the error of each bond
  /// against F's prediction, δ_ij^i = (F_i X_ij − x_ij)·x_ij/|x_ij|, E Young's modulus. 0: off.
  double hourglass = 0.0;
  /// Particle shifting against the disordering of the lattice (Sun, Colagrossi, Marrone & Zhang
  /// 2017, δ⁺-SPH, written as a velocity so it is step-independent): fluid particles move with
  /// v + u_s, u_s = −D U h Σ_j V_j (1 + 0.2 (W_ij/W(d₀))⁴) ∇W_ij, U the largest fluid speed;
  /// off at particles whose kernel sum Σ V_j W_ij is below 0.9 (free surfaces). The fields are
  /// not corrected for the shift (its ALE terms are second order at low Mach number). D = 4 is
  /// Sun et al.'s CFL · Ma · (2h)² per step; 0: off.
  double shifting = 0.0;
  /// Bodies (materials) meet through the compression-only contact (pair_terms/body_contact.hpp).
  bool body_contact = false;
  /// Some block has its own spacing (the scene sets it): each particle's d_i is
  /// particle_spacing(mass, ρ0), its h limits, wall gap, clump and fragment distances follow d_i.
  /// Off: every particle is on the d₀ lattice (hand-built sets of any mass included).
  bool graded_spacing = false;
  std::vector<SphMaterial> materials{default_sph_material()};  ///< by particle material id
  /// Periodic axes of the domain [periodic_lo, periodic_hi) (the first dim entries used).
  std::vector<WallPlane> walls;
  /// Symmetry planes (mutually orthogonal): mirror ghost particles model the rest of the body.
  std::vector<WallPlane> symmetry;
  std::array<bool, 3> periodic{false, false, false};
  Vec<3> periodic_lo = Vec<3>::Zero(), periodic_hi = Vec<3>::Ones();
  [[nodiscard]] bool has_solids() const {
    for (const auto& m : materials)
      if (m.is_solid()) return true;
    return false;
  }

  [[nodiscard]] double h0() const { return cslh * spacing; }
};

/// The lattice spacing d_i of a particle of mass m of a material of rest density ρ0: a
/// [[block]] with its own spacing d_b gives its particles m = ρ0 d_b^dim and h0 = cslh d_b
/// (meshfree/sph/sph_scene), so d_i = d0 (m / (ρ0 d0^dim))^(1/dim); exactly d0 (bit for bit)
/// when m = ρ0 d0^dim, computed as the scene computes it.
template <int dim>
[[nodiscard]] double particle_spacing(const SphOptions& options, double mass, double rho0) {
  const double uniform = rho0 * std::pow(options.spacing, dim);
  if (mass == uniform) return options.spacing;
  const double ratio = mass / uniform;
  return options.spacing * (dim == 2 ? std::sqrt(ratio) : std::cbrt(ratio));
}

/// A scene inconsistency the SPH checks found before a run: the index of the entry it concerns
/// (an axis, a symmetry plane) and why, so an app can name the scene key that gave it.
struct SphInputProblem {
  std::size_t index = 0;
  std::string message;
};

/// Why the periodic box of `options` cannot work in dim dimensions, or nothing: a periodic axis
/// of no extent, or one not longer than twice the widest pair search radius (1 + skin) κ h
/// (h up to h_max h0 with variable h), where a particle would meet its own image.
std::optional<SphInputProblem> periodic_box_problem(const SphOptions& options, int dim);

/// Why graded spacing (options.graded_spacing) cannot run with the options, or nothing:
/// artificial_stress and shifting scale by W(d0) of the one spacing d0
/// (pair_terms/artificial_stress.hpp, pair_terms/shifting.hpp).
std::optional<std::string> graded_spacing_problem(const SphOptions& options);

}  // namespace xefg
