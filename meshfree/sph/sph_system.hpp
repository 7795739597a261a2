// The SPH equations of a particle set as an explicit ODE system (ArkodeExplicit drives it):
// per evaluation the neighbour list is rebuilt, a per-particle pass forms the derived
// quantities (density by summation, Shepard sums, gradient-correction matrices, pressure and
// sound speed from the equation of state), and one gather loop over each particle's pairs runs
// the pair-interaction functors of meshfree/sph/pair_terms/ (inlined): dx/dt = v, dv/dt (the
// momentum form of SphOptions, artificial viscosity, gravity), dρ/dt (continuity 7a with
// δ-SPH), de/dt (7c, the energy form that pairs with the momentum form so total energy is
// conserved when the form is symmetric) and dh/dt = −h/(dim ρ) dρ/dt inside [HMIN h₀, HMAX h₀]
// (h₀ = cslh d_i per particle: blocks may have their own spacing d_i, particle_spacing);
// solids add σ = −p I + S with the hypo-elastic Jaumann rate of S from the SPH velocity
// gradient, and optionally Monaghan's artificial stress. Boundary particles do not move; their
// density follows continuity, a fluid wall's pressure is p(ρ) ≥ 0, and a solid clamp's stress
// evolves like the body's. Threads own contiguous particle blocks (no races; the result does
// not depend on the thread count). The stable step is
// cfl · min_i(h_i / (c_i + max_j μ_ij), √(h_i / |a_i|)) (Monaghan 1992; DualSPHysics' form).
// Particles of different h (variable h, graded blocks) meet through W(r, h_ij), h_ij = ½(h_i +
// h_j), the same for ij and ji, so pair forces stay equal and opposite; the list holds every pair
// within κ max(h_i, h_j) ≥ κ h_ij, its cells κ h_max wide.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "framework/core/thread_pool.hpp"
#include "framework/time/explicit_integrator.hpp"
#include "meshfree/sph/mirror_ghosts.hpp"
#include "meshfree/sph/neighbour_list.hpp"
#include "meshfree/sph/particle_set.hpp"
#include "meshfree/sph/reference_bonds.hpp"
#include "meshfree/sph/sph_options.hpp"

namespace xefg {

/// What the last derived-quantity evaluation found (for summary.json and diagnostics).
struct SphDiagnostics {
  double min_pair_distance = 0.0;  ///< over all pairs, m
  Index closest_pair_i = -1, closest_pair_j = -1;
  long clumped_pairs = 0;  ///< pairs closer than clump_fraction · d₀
  Index at_h_limit = 0;    ///< particles whose h sits at HMIN·h₀ or HMAX·h₀
  Index first_at_h_limit = -1;
  double mean_neighbours = 0.0;  ///< over moving particles
  Index min_neighbours = 0;
};

/// Accumulated cost of the evaluations, seconds, and the work done.
struct SphTimings {
  double neighbour_search = 0.0;
  double particle_pass = 0.0;
  double pair_loop = 0.0;
  long evaluations = 0;
  double pair_interactions = 0.0;  ///< ordered pairs visited by the pair loop
};

template <int dim>
class SphSystem final : public ExplicitSystem {
 public:
  SphSystem(ParticleSet<dim>& particles, SphOptions options, int threads);
  ~SphSystem() override;

  void rhs(double t, const double* y, double* ydot) override;
  double stable_step(double t, const double* y) override;
  /// The state opens with dim·n positions, then dim·n velocities (StateLayout).
  [[nodiscard]] std::size_t n_positions() const override {
    return static_cast<std::size_t>(dim) * static_cast<std::size_t>(particles_.n());
  }

  /// Derived quantities and diagnostics at the particle set's own state (for output).
  const SphDiagnostics& update_derived();
  [[nodiscard]] std::span<const double> pressure() const { return pressure_; }
  /// The density used by the equations: the state's (continuity) or the summed one.
  [[nodiscard]] std::span<const double> density() const { return density_; }
  /// The Cauchy stress σ = −p I + S of every particle (scenes with solids; empty otherwise).
  [[nodiscard]] std::span<const Mat<dim>> cauchy_stress() const { return stress_; }
  [[nodiscard]] Index neighbours(Index i) const { return static_cast<Index>(list_.of(i).size()); }
  [[nodiscard]] const SphTimings& timings() const { return timings_; }
  [[nodiscard]] const SphOptions& options() const { return options_; }
  /// The stable step of the last evaluation and the particle that set it.
  [[nodiscard]] double last_stable_step() const { return last_stable_step_; }
  [[nodiscard]] Index limiting_particle() const { return limiting_particle_; }
  [[nodiscard]] int threads() const { return pool_.size(); }
  /// Bytes held per particle by the state, fixed data, derived arrays and neighbour list.
  [[nodiscard]] double bytes_per_particle() const;

  /// Particle i's lattice spacing d_i: d₀, or with graded_spacing particle_spacing (its block's).
  [[nodiscard]] double spacing(Index i) const {
    if (!graded_) return options_.spacing;
    return particle_spacing<dim>(options_, particles_.mass(i),
                                 options_.materials[static_cast<std::size_t>(particles_.material(i))].eos->rho0());
  }
  /// spacing(i) of every particle in the set's current order (one pow or cbrt per particle: for
  /// the loops over pairs, which read it twice per pair).
  [[nodiscard]] std::vector<double> spacings() const;
  /// Whether the particles sit on lattices of different spacings (graded [[block]]s).
  [[nodiscard]] bool graded() const { return graded_; }

  /// Connected groups of moving particles, two particles joined when closer than
  /// `link` · max(d_i, d_j) (at the particle set's own state): 1 per intact body, more when it
  /// breaks up.
  [[nodiscard]] Index count_fragments(double link) const;
  /// The smallest distance between a moving particle of material a and one of material b over
  /// the pairs of the last neighbour list (the interpenetration of two bodies); +inf when none.
  [[nodiscard]] double min_distance_between(int material_a, int material_b) const;

  /// The material update after an accepted step of length dt, on the particle set's state: each
  /// moving particle of a material with a strength model or history (Material::update_point:
  /// the EOS history, then the return map of S at the bounded pressure, ε_p and the model's
  /// history); returns how many particles it changed.
  Index update_materials(double dt);
  /// The work dissipated by the strength models' returns so far, Σ (m/ρ) σ_eq Δε_p (J): the
  /// plastic and damage part of the internal energy.
  [[nodiscard]] double plastic_work() const { return plastic_work_; }
  /// Sets it (a restart continues the checkpoint's sum).
  void set_plastic_work(double work) { plastic_work_ = work; }
  [[nodiscard]] bool has_material_updates() const;
  /// The equivalent deviatoric strain rate of each particle at the last evaluation, 1/s.
  [[nodiscard]] std::span<const double> strain_rate() const { return strain_rate_; }
  /// Puts moving particles behind a wall plane back on it and removes their velocity into it
  /// (the particle set's state); returns the contacts and adds the momentum taken to `impulse`.
  Index enforce_walls(Vec<dim>& impulse);

  /// The next evaluation rebuilds the neighbour list (a checkpoint: the same list as a restart).
  void invalidate_neighbours() { list_.invalidate(); }

  /// Reorders the particles by cell of the current positions (memory locality).
  void reorder_by_cell();

 private:
  template <KernelType kernel, MomentumForm form>
  void evaluate(const double* y, double* ydot);
  template <KernelType kernel>
  void derive(const double* y);
  /// Brings the neighbour list (and the mirror ghosts) up to date for state y and returns the
  /// state the loops read: y itself, or y followed by the ghosts. exact: no skin.
  const double* prepare(const double* y, bool exact);
  /// Total Lagrangian: (re)builds the bonds when the particle order differs from theirs.
  void ensure_bonds();

  ParticleSet<dim>& particles_;
  SphOptions options_;
  ThreadPool pool_;
  NeighbourList<dim> list_;
  PeriodicBox<dim> box_;
  MirrorGhosts<dim> ghosts_;
  StateLayout<dim> input_layout_;   ///< the layout of the state prepare() returned
  std::span<const double> masses_;  ///< of the real particles and their ghosts
  std::span<const ParticleKind> kinds_;
  std::span<const int> materials_;
  std::vector<double> pressure_, sound_, density_, shepard_, strain_rate_;
  std::vector<Mat<dim>> correction_;
  std::vector<Mat<dim>> stress_, artificial_;  ///< σ = −p I + S (solids) and Monaghan's R (when on)
  // Total-Lagrangian solids: the reference configuration by original particle index (so a
  // reorder or a restart finds it), the bonds in the current order, F_i and P_i L0_i.
  bool total_lagrangian_ = false;
  std::vector<Vec<dim>> reference_x_;
  std::vector<double> reference_h_, reference_volume_;
  ReferenceBonds<dim> bonds_;
  std::vector<Index> bond_order_;
  std::vector<Mat<dim>> deformation_, piola_;
  double shifting_speed_ = 0.0;  ///< the largest fluid speed at the last derive (shifting)
  /// options.graded_spacing: the h limits, wall gap, clump and fragment distances and the list's
  /// skin criterion and search go per particle (else d₀ itself, bit for bit).
  bool graded_ = false;
  std::vector<double> thread_dt_;
  std::vector<Index> thread_limiting_;
  Index limiting_particle_ = -1;
  double plastic_work_ = 0.0;
  double last_stable_step_ = 0.0;
  SphDiagnostics diagnostics_;
  SphTimings timings_;
};

extern template class SphSystem<2>;
extern template class SphSystem<3>;

}  // namespace xefg
