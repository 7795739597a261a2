#include "meshfree/sph/sph_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/materials/j2_plasticity.hpp"
#include "framework/materials/saint_venant_kirchhoff.hpp"
#include "meshfree/kernels/sph_kernel.hpp"
#include "meshfree/sph/pair_terms/continuity.hpp"
#include "meshfree/sph/pair_terms/momentum.hpp"
#include "meshfree/sph/pair_terms/pair_term_list.hpp"
#include "meshfree/sph/pair_terms/smoothing_length_rate.hpp"
#include "meshfree/sph/pair_terms/stable_step.hpp"
#include "meshfree/sph/pair_terms/stress_rate.hpp"
#include "meshfree/sph/pair_terms/total_lagrangian.hpp"

namespace xefg {

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
void with_form(MomentumForm form, F&& f) {
  switch (form) {
    case MomentumForm::Standard:
      return f(std::integral_constant<MomentumForm, MomentumForm::Standard>{});
    case MomentumForm::Symmetric:
      return f(std::integral_constant<MomentumForm, MomentumForm::Symmetric>{});
    case MomentumForm::Normalised:
      return f(std::integral_constant<MomentumForm, MomentumForm::Normalised>{});
    case MomentumForm::Fluid:
      return f(std::integral_constant<MomentumForm, MomentumForm::Fluid>{});
  }
}

}  // namespace

template <int dim>
SphSystem<dim>::SphSystem(ParticleSet<dim>& particles, SphOptions options, int threads)
    : particles_(particles), options_(std::move(options)), pool_(std::max(1, threads)) {
  if (!(options_.spacing > 0.0)) throw InputError("SPH: the particle spacing d0 must be > 0");
  if (options_.materials.empty()) throw InputError("SPH: no material");
  const auto n = static_cast<std::size_t>(particles_.n());
  for (std::size_t i = 0; i < n; ++i)
    if (particles_.material(static_cast<Index>(i)) < 0 ||
        particles_.material(static_cast<Index>(i)) >= static_cast<int>(options_.materials.size()))
      throw InputError("SPH: particle " + std::to_string(i) + " has material " +
                       std::to_string(particles_.material(static_cast<Index>(i))) + "; the scene defines " +
                       std::to_string(options_.materials.size()));
  pressure_.resize(n);
  sound_.resize(n);
  density_.resize(n);
  shepard_.assign(n, 1.0);
  strain_rate_.assign(n, 0.0);
  correction_.assign(n, Mat<dim>::Identity());
  if (options_.has_solids()) {
    if (particles_.layout().n_stress != n_stress_components<dim>)
      throw Error("SPH: solids need the particle set finalised with " + std::to_string(n_stress_components<dim>) +
                  " stress components");
    stress_.assign(n, Mat<dim>::Zero());
    if (options_.artificial_stress > 0.0) artificial_.assign(n, Mat<dim>::Zero());  // Monaghan's R: only when on
  }
  thread_dt_.resize(static_cast<std::size_t>(pool_.size()));
  thread_limiting_.resize(static_cast<std::size_t>(pool_.size()));
  for (int k = 0; k < dim; ++k) {
    box_.periodic[static_cast<std::size_t>(k)] = options_.periodic[static_cast<std::size_t>(k)];
    box_.lo[k] = options_.periodic_lo[k];
    box_.length[k] = options_.periodic_hi[k] - options_.periodic_lo[k];
  }
  graded_ = options_.graded_spacing;
  double largest_spacing = options_.spacing;
  for (Index i = 0; graded_ && i < particles_.n(); ++i) largest_spacing = std::max(largest_spacing, spacing(i));
  if (const auto why = graded_spacing_problem(options_)) throw InputError("SPH: " + *why);
  SphOptions coarsest = options_;  // the widest pair radius decides the periodic box
  coarsest.spacing = largest_spacing;
  if (const auto problem = periodic_box_problem(coarsest, dim)) throw InputError("SPH: " + problem->message);
  list_.set_periodic(box_);
  list_.set_graded(graded_);
  ghosts_.set_planes(options_.symmetry);
  if (ghosts_.active() && box_.any()) throw InputError("SPH: symmetry planes and periodic axes do not combine");
  if (options_.solid_formulation == SolidFormulation::TotalLagrangian && options_.has_solids()) {
    for (const SphMaterial& m : options_.materials)
      if (m.is_plastic())
        throw InputError("SPH: the total Lagrangian solid formulation is elastic; a material has yield_stress " +
                         std::to_string(m.strength.yield_stress) + " Pa (use updated_lagrangian for plasticity)");
    if (box_.any() || ghosts_.active())
      throw InputError("SPH: the total Lagrangian solid formulation takes no periodic axes or symmetry planes");
    total_lagrangian_ = true;
    const StateView<dim, const double> s = particles_.state();
    reference_x_.resize(n);
    reference_h_.resize(n);
    reference_volume_.resize(n);
    for (Index i = 0; i < particles_.n(); ++i) {
      const auto o = static_cast<std::size_t>(particles_.original_index(i));
      reference_x_[o] = s.x(i);
      reference_h_[o] = s.h(i);
      reference_volume_[o] = particles_.mass(i) / s.rho(i);
    }
    deformation_.assign(n, Mat<dim>::Identity());
    piola_.assign(n, Mat<dim>::Zero());
  }
}

template <int dim>
void SphSystem<dim>::ensure_bonds() {
  if (!total_lagrangian_) return;
  const Index n = particles_.n();
  bool same = static_cast<Index>(bond_order_.size()) == n;
  for (Index i = 0; same && i < n; ++i) same = bond_order_[static_cast<std::size_t>(i)] == particles_.original_index(i);
  if (same) return;
  const auto count = static_cast<std::size_t>(n);
  std::vector<double> x0(static_cast<std::size_t>(dim) * count), h0(count), v0(count);
  std::vector<int> group(count, -1);
  bond_order_.resize(count);
  for (Index i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const auto o = static_cast<std::size_t>(particles_.original_index(i));
    bond_order_[u] = particles_.original_index(i);
    for (int k = 0; k < dim; ++k)
      x0[static_cast<std::size_t>(dim) * u + static_cast<std::size_t>(k)] = reference_x_[o][k];
    h0[u] = reference_h_[o];
    v0[u] = reference_volume_[o];
    const int material = particles_.material(i);
    if (options_.materials[static_cast<std::size_t>(material)].is_solid()) group[u] = material;
  }
  bonds_.build(x0, h0, v0, group, options_.kernel, pool_);
}

template <int dim>
SphSystem<dim>::~SphSystem() = default;

template <int dim>
const double* SphSystem<dim>::prepare(const double* y, bool exact) {
  const auto start = Clock::now();
  const double kappa = support_per_h(options_.kernel), skin = exact ? 0.0 : options_.skin;
  const StateLayout<dim>& real = particles_.layout();
  const auto positions = [](const double* state, const StateLayout<dim>& l) {
    return std::span<const double>{state + l.x(), static_cast<std::size_t>(dim) * static_cast<std::size_t>(l.n)};
  };
  const auto lengths = [](const double* state, const StateLayout<dim>& l) {
    return std::span<const double>{state + l.h(), static_cast<std::size_t>(l.n)};
  };
  const double* state = y;
  if (!ghosts_.active()) {
    input_layout_ = real;
    if (exact || !list_.valid(positions(y, real), lengths(y, real)))
      list_.build(positions(y, real), lengths(y, real), kappa, pool_, skin);
  } else {
    // Ghosts are chosen when the list is built (within the list's reach of a plane) and only
    // refilled from their sources in between, like the list itself.
    const auto choose = [&] {
      const auto h = lengths(y, real);
      ghosts_.select(y, particles_, (1.0 + skin) * kappa * *std::max_element(h.begin(), h.end()));
      ghosts_.fill(y, real);
    };
    bool fresh = exact || ghosts_.n_real() != real.n;
    if (fresh)
      choose();
    else
      ghosts_.fill(y, real);
    state = ghosts_.work();
    if (!fresh && !list_.valid(positions(state, ghosts_.layout()), lengths(state, ghosts_.layout()))) {
      choose();  // reallocates the work state
      state = ghosts_.work();
      fresh = true;
    }
    input_layout_ = ghosts_.layout();
    if (fresh)  // the ghosts are neighbours only: no list of their own
      list_.build(positions(state, input_layout_), lengths(state, input_layout_), kappa, pool_, skin, real.n);
  }
  const auto total = static_cast<std::size_t>(input_layout_.n);
  if (pressure_.size() < total) {
    pressure_.resize(total), sound_.resize(total), density_.resize(total), shepard_.resize(total, 1.0);
    correction_.resize(total, Mat<dim>::Identity());
    if (!stress_.empty()) stress_.resize(total, Mat<dim>::Zero());
    if (!artificial_.empty()) artificial_.resize(total, Mat<dim>::Zero());
  }
  masses_ = ghosts_.active() ? ghosts_.masses() : particles_.masses();
  kinds_ = ghosts_.active() ? ghosts_.kinds() : particles_.kinds();
  materials_ = ghosts_.active() ? ghosts_.materials() : particles_.materials();
  timings_.neighbour_search += seconds_since(start);
  return state;
}

// Per particle: the density (state or summation), Shepard sum, correction matrix, pressure and
// sound speed.
template <int dim>
template <KernelType kernel>
void SphSystem<dim>::derive(const double* y) {
  const auto start = Clock::now();
  const StateView<dim, const double> s{y, input_layout_};
  const Index n_real = particles_.n();
  const SphKernel<dim, kernel> W;
  const bool summation = options_.density == DensityUpdate::Summation;
  const bool shepard = options_.form == MomentumForm::Normalised;
  const bool correct = options_.kernel_correction || (options_.velocity_gradient_correction && !stress_.empty());
  ensure_bonds();
  pool_.run([&](int t) {
    for (Index i = list_.block_first(t); i < std::min(list_.block_first(t + 1), n_real); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (total_lagrangian_ && bonds_.member(i)) {
        // P = F S(F) (Saint Venant–Kirchhoff), ρ = ρ0 / J, σ = P Fᵀ / J for pairs with other bodies.
        const SphMaterial& material = options_.materials[static_cast<std::size_t>(particles_.material(i))];
        const double bulk = material.eos->bulk_modulus();
        const LameParameters lame = LameParameters::from_bulk_shear(bulk, material.strength.shear_modulus);
        const Mat<dim> F = bonds_.deformation_gradient(i, y + particles_.layout().x());
        const Mat<dim> P = F * svk_second_piola<dim>(F, lame);
        const double J = F.determinant(), rho0 = particles_.mass(i) / bonds_.volume(i);
        deformation_[ui] = F;
        piola_[ui] = P * bonds_.correction(i);
        density_[ui] = rho0 / J;
        const Mat<dim> sigma = P * F.transpose() / J;
        double trace = sigma.trace();
        if constexpr (dim == 2) trace += svk_plane_strain_szz(F, lame) / J;
        pressure_[ui] = -trace / 3.0;
        sound_[ui] = std::sqrt((bulk + 4.0 * material.strength.shear_modulus / 3.0) / rho0);
        stress_[ui] = sigma;
        if (!artificial_.empty()) artificial_[ui].setZero();
        continue;
      }
      double rho = s.rho(i);
      if (summation || shepard || correct) {
        const Vec<dim> xi = s.x(i);
        const double hi = s.h(i);
        double sum_rho = particles_.mass(i) * W(0.0, hi).w, sum_shepard = particles_.mass(i) / rho * W(0.0, hi).w;
        Mat<dim> moment = Mat<dim>::Zero();
        const bool every_body = !options_.body_contact;
        const int body = particles_.material(i);
        for (const Index j : list_.of(i)) {
          const Vec<dim> rij = box_.separation(xi, s.x(j));
          const auto kv = W(rij.norm(), 0.5 * (hi + s.h(j)));
          sum_rho += masses_[static_cast<std::size_t>(j)] * kv.w;
          const double vj = masses_[static_cast<std::size_t>(j)] / s.rho(j);
          sum_shepard += vj * kv.w;
          // Σ V_j ∇W_ij ⊗ (x_j − x_i), over the particle's own body when bodies meet by contact
          // (its velocity gradient is summed over its own body: pair_terms/body_contact.hpp).
          if (every_body || materials_[static_cast<std::size_t>(j)] == body)
            moment -= vj * (kv.f * rij) * rij.transpose();
        }
        if (summation) rho = sum_rho;
        shepard_[ui] = sum_shepard;
        if (correct) {
          // Near a free surface the moment matrix loses rank: keep the uncorrected gradient.
          const double det = moment.determinant();
          correction_[ui] = std::abs(det) > 1e-3 ? Mat<dim>(moment.inverse()) : Mat<dim>(Mat<dim>::Identity());
        }
      }
      density_[ui] = rho;
      const SphMaterial& material = options_.materials[static_cast<std::size_t>(particles_.material(i))];
      // Virtual calls per particle, not per pair; the history branch of a compaction EOS and the
      // strength model's tension cut-off (framework/materials/material.hpp).
      const auto history = s.history(i);
      double p = material.pressure(rho, s.e(i), history);
      if (particles_.kind(i) == ParticleKind::Boundary && !material.is_solid()) p = std::max(p, 0.0);
      pressure_[ui] = p;
      // A solid's wave speed: √((K + 4G/3)/ρ) with K = ρ c², so the CFL bound covers shear waves.
      const double c = material.sound_speed(rho, s.e(i), history);
      sound_[ui] = material.is_solid() ? std::sqrt(c * c + 4.0 * material.strength.shear_modulus / (3.0 * rho)) : c;
      if (!stress_.empty()) {
        const Mat<dim> sigma = material.is_solid()
                                   ? Mat<dim>(deviatoric_stress<dim>(s.stress(i)) - p * Mat<dim>::Identity())
                                   : Mat<dim>(-p * Mat<dim>::Identity());
        stress_[ui] = sigma;
        if (options_.artificial_stress > 0.0 && material.is_solid()) {
          // R = −ε σ^a / ρ² on the tensile principal stresses (Gray et al. 2001, eq. 4.8)
          const Eigen::SelfAdjointEigenSolver<Mat<dim>> eig(sigma);
          Vec<dim> r = Vec<dim>::Zero();
          for (int a = 0; a < dim; ++a)
            if (eig.eigenvalues()[a] > 0.0) r[a] = -options_.artificial_stress * eig.eigenvalues()[a] / (rho * rho);
          artificial_[ui] = eig.eigenvectors() * r.asDiagonal() * eig.eigenvectors().transpose();
        }
      }
    }
  });
  if (ghosts_.active()) {  // the ghosts' derived quantities are their sources', mirrored
    for (auto* a : {&density_, &pressure_, &sound_, &shepard_}) ghosts_.copy_to_ghosts(*a);
    ghosts_.mirror_to_ghosts(correction_);
    if (!stress_.empty()) ghosts_.mirror_to_ghosts(stress_);
    if (!artificial_.empty()) ghosts_.mirror_to_ghosts(artificial_);
  }
  if (options_.shifting > 0.0) {
    shifting_speed_ = 0.0;
    for (Index i = 0; i < particles_.n(); ++i)
      if (particles_.kind(i) == ParticleKind::Fluid) shifting_speed_ = std::max(shifting_speed_, s.v(i).norm());
  }
  timings_.particle_pass += seconds_since(start);
}

template <int dim>
template <KernelType kernel, MomentumForm form>
void SphSystem<dim>::evaluate(const double* y, double* ydot) {
  const auto start = Clock::now();
  const StateLayout<dim>& l = particles_.layout();
  const StateView<dim, const double> s{y, input_layout_};
  const StateView<dim, double> d{ydot, l};
  const Index n_real = particles_.n();
  const SphKernel<dim, kernel> W;
  const bool correct = options_.kernel_correction;
  const bool with_stress = !stress_.empty();
  bool any_viscosity = false;
  double nu_max = 0.0;
  for (const auto& m : options_.materials)
    any_viscosity = any_viscosity || m.viscosity > 0.0, nu_max = std::max(nu_max, m.viscosity);
  Vec<dim> g;
  for (int k = 0; k < dim; ++k) g[k] = options_.gravity[k];
  const std::span<const double> mass = masses_;
  const std::span<const ParticleKind> kinds = kinds_;
  const double spacing = options_.spacing;
  // The optional pair terms (the sph_pair_terms registry) and the equations' own terms, set up
  // once per evaluation; every call below is inlined (no virtual call per pair).
  const SphPairTerms<dim, kernel> terms{
      ArtificialViscosity{.alpha = options_.alpha, .beta = options_.beta},
      LaminarViscosity<dim>{.on = any_viscosity, .materials = options_.materials, .material_of = materials_},
      DensityDiffusion<dim>{.delta = options_.delta,
                            .hydrostatic = options_.delta_form == DeltaForm::Fourtakas ? 1.0 : 0.0,
                            .gravity = g,
                            .kinds = kinds},
      ArtificialStress<dim, kernel>{.epsilon = options_.artificial_stress,
                                    .exponent = options_.artificial_stress_exponent,
                                    .spacing = spacing,
                                    .R = artificial_},
      Shifting<dim, kernel>{.coefficient = options_.shifting, .speed = shifting_speed_, .spacing = spacing},
      Hourglass<dim>{.alpha = options_.hourglass, .F = deformation_},
      BodyContact<dim>{.on = options_.body_contact, .material_of = materials_}};
  const auto& viscosity = std::get<ArtificialViscosity>(terms);
  const auto& laminar = std::get<LaminarViscosity<dim>>(terms);
  const auto& diffusion = std::get<DensityDiffusion<dim>>(terms);
  const auto& artificial_stress = std::get<ArtificialStress<dim, kernel>>(terms);
  const auto& shifting = std::get<Shifting<dim, kernel>>(terms);
  const auto& hourglass = std::get<Hourglass<dim>>(terms);
  const auto& contact = std::get<BodyContact<dim>>(terms);
  const Momentum<dim, kernel, form> momentum{
      .tensor = with_stress, .correct = correct, .correction = correction_, .stress = stress_};
  const JaumannStressRate<dim> stress_rate{
      .on = with_stress,
      .correct_after = with_stress && options_.velocity_gradient_correction && !correct,
      .correction = correction_};
  const TotalLagrangianBond<dim> bond_term{.piola = piola_};
  const SmoothingLengthRate<dim> smoothing_length{
      .on = options_.variable_h, .h_lo = options_.h_min * options_.h0(), .h_hi = options_.h_max * options_.h0()};
  const StableStep<dim> stable{.nu_max = nu_max, .cfl = options_.cfl};

  // Particle i's context: its state and derived quantities, its material's constants.
  const auto particle_context = [&](Index i, const SphMaterial& material) {
    SphParticleContext<dim> a;
    a.i = i, a.u = static_cast<std::size_t>(i);
    a.x = s.x(i), a.v = s.v(i), a.h = s.h(i);
    a.rho = density_[a.u], a.p = pressure_[a.u], a.c = sound_[a.u];
    a.p_over_rho2 = a.p / (a.rho * a.rho);
    a.fluid = kinds[a.u] == ParticleKind::Fluid;
    a.c0 = material.eos->c0(), a.rho0 = material.eos->rho0();  // one virtual call per particle
    if (with_stress) a.sigma_over_rho2 = stress_[a.u] / (a.rho * a.rho);
    if (!artificial_.empty()) a.artificial_stress = artificial_[a.u];
    a.dynamic_viscosity = material.viscosity * a.rho;
    return a;
  };
  // Pair ij's context: distance, kernel, gradient, relative velocity, j's derived quantities.
  const auto pair_context = [&](const SphParticleContext<dim>& a, Index j, const Vec<dim>& rij, double r2) {
    const auto u = static_cast<std::size_t>(j);
    const double r = std::sqrt(r2), hij = 0.5 * (a.h + s.h(j));
    const auto kv = W(r, hij);
    Vec<dim> grad = kv.f * rij;
    if (correct) grad = 0.5 * (correction_[a.u] + correction_[u]) * grad;
    const Vec<dim> vij = a.v - s.v(j);
    return SphPairContext<dim>{.j = j,
                               .u = u,
                               .rij = rij,
                               .r = r,
                               .r2 = r2,
                               .h_j = s.h(j),
                               .hij = hij,
                               .eta2 = 0.01 * hij * hij,
                               .w = kv.w,
                               .f = kv.f,
                               .grad = grad,
                               .vij = vij,
                               .vr = vij.dot(rij),
                               .rho_j = density_[u],
                               .p_j = pressure_[u],
                               .c_j = sound_[u],
                               .m_j = mass[u]};
  };
  pool_.run([&](int t) {
    double dt_min = std::numeric_limits<double>::infinity();
    Index limiting = -1;
    for (Index i = list_.block_first(t); i < std::min(list_.block_first(t + 1), n_real); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const SphMaterial& material_i = options_.materials[static_cast<std::size_t>(particles_.material(i))];
      const SphParticleContext<dim> a = particle_context(i, material_i);
      SphPairSums<dim> sums;
      const bool member_i = total_lagrangian_ && bonds_.member(i);
      const int body_i = member_i ? bonds_.body(i) : -2;
      for (const Index j : list_.of(i)) {
        if (member_i && bonds_.body(j) == body_i) continue;  // one body: its bonds below
        const Vec<dim> rij = box_.separation(a.x, s.x(j));
        const double r2 = rij.squaredNorm(), cutoff = W.kappa * std::max(a.h, s.h(j));
        if (r2 >= cutoff * cutoff) continue;  // listed through the skin only
        const SphPairContext<dim> b = pair_context(a, j, rij, r2);
        // The order of the sums is the floating-point order of the results (bit for bit).
        shifting.pair(a, b, sums);
        const double viscous = viscosity.pair(a, b, sums);  // Π_ij
        if (contact.across(a, b)) {                         // another body: push only
          sums.add_force(b.m_j, b.vij, BodyContact<dim>::term(a, b, viscous));
          Continuity<dim>::pair(b, sums);
          continue;
        }
        const Vec<dim> term = momentum.pair(a, b, viscous, artificial_stress);  // a_i = Σ m_j T
        stress_rate.pair(b, sums);                                              // ∇v_i
        laminar.pair(a, b, sums);                                               // a_i, de_i
        sums.add_force(b.m_j, b.vij, term);                                     // a_i, de_i (7c)
        Continuity<dim>::pair(b, sums);                                         // dρ_i/dt (7a)
        diffusion.pair(a, b, sums);                                             // δ-SPH
      }
      if (member_i) {  // total Lagrangian: the bonds of i's body, with Π_ij and the hourglass penalty
        SphBodyContext<dim> body;
        body.m = mass[ui], body.volume = bonds_.volume(i), body.rho0 = body.m / body.volume;
        const double bulk = material_i.eos->bulk_modulus();
        body.young = LameParameters::from_bulk_shear(bulk, material_i.strength.shear_modulus).young();
        body.F = deformation_[ui];
        for (const auto& bond : bonds_.of(i)) {
          SphBondContext<dim> b;
          b.j = bond.j, b.u = static_cast<std::size_t>(bond.j);
          b.X = bond.X, b.w0 = bond.w, b.grad0 = bond.f * bond.X;
          b.xij = a.x - s.x(bond.j), b.vij = a.v - s.v(bond.j);
          b.r2 = b.xij.squaredNorm(), b.hij = 0.5 * (a.h + s.h(bond.j)), b.vr = b.vij.dot(b.xij);
          b.m_j = mass[b.u], b.volume_j = bonds_.volume(bond.j);
          Vec<dim> term = bond_term.pair(a, body, b);
          const double mu = ArtificialViscosity::mu(b.hij, b.vr, b.r2, 0.01 * b.hij * b.hij, sums.mu_max);
          if (b.vr < 0.0) term -= viscosity.pi(mu, a.c, sound_[b.u], a.rho, density_[b.u]) * b.grad0;
          hourglass.add_to(body, b, term);
          sums.add_force(b.m_j, b.vij, term);
        }
      }
      // The per-particle updates: the sums become the rates.
      if constexpr (form == MomentumForm::Normalised) {
        sums.acc /= shepard_[ui];
        sums.de /= shepard_[ui];
      }
      double drho = Continuity<dim>::rate(a, sums);
      diffusion.finish(a, sums, drho);
      if (options_.density == DensityUpdate::Summation || member_i) drho = 0.0;  // TL: ρ = ρ0 / J
      d.rho(i) = drho;
      d.e(i) = sums.de;
      const bool boundary = kinds[ui] == ParticleKind::Boundary;
      // h inside [HMIN h0_i, HMAX h0_i], h0_i = cslh d_i (the scale d_i/d0 is exactly 1 ungraded).
      const double h_scale = graded_ ? particle_spacing<dim>(options_, mass[ui], a.rho0) / spacing : 1.0;
      d.h(i) = smoothing_length.on && !boundary && !member_i ? smoothing_length.rate(a, sums, h_scale) : 0.0;
      if (with_stress && material_i.is_solid() && !member_i) {
        const Mat<dim> dev = deviatoric_stress<dim>(s.stress(i));
        const Mat<dim> grad_v = stress_rate.velocity_gradient(ui, sums.grad_v);
        store_stress<dim>(stress_rate.rate(grad_v, dev, material_i.strength.shear_modulus), d.stress(i));
        strain_rate_[ui] = stress_rate.equivalent_strain_rate(grad_v);
      } else {
        for (int k = 0; k < l.n_stress; ++k) d.stress(i)[k] = 0.0;
      }
      if (l.n_stress > 0) d.plastic_strain(i) = 0.0;
      for (double& rate : d.history(i)) rate = 0.0;
      if (boundary) {
        d.x(i).setZero();
        d.v(i).setZero();
        if (StableStep<dim>::boundary(a, sums) < dt_min) dt_min = StableStep<dim>::boundary(a, sums), limiting = i;
      } else {
        sums.acc += g;
        d.x(i) = a.v;
        shifting.finish(a, sums, mass[ui], d.x(i));
        d.v(i) = sums.acc;
        const double dt_i = stable.moving(a, sums, dt_min);
        if (dt_i < dt_min) dt_min = dt_i, limiting = i;
      }
    }
    thread_dt_[static_cast<std::size_t>(t)] = dt_min;
    thread_limiting_[static_cast<std::size_t>(t)] = limiting;
  });
  const auto lowest = std::min_element(thread_dt_.begin(), thread_dt_.end());
  last_stable_step_ = options_.cfl * *lowest;
  limiting_particle_ = thread_limiting_[static_cast<std::size_t>(lowest - thread_dt_.begin())];
  timings_.pair_loop += seconds_since(start);
  timings_.pair_interactions += static_cast<double>(list_.n_pairs());
  ++timings_.evaluations;
}

template <int dim>
void SphSystem<dim>::rhs(double /*t*/, const double* y, double* ydot) {
  const double* state = prepare(y, false);
  with_kernel(options_.kernel, [&](auto k) {
    constexpr KernelType kernel = decltype(k)::value;
    derive<kernel>(state);
    with_form(options_.form, [&](auto f) { evaluate<kernel, decltype(f)::value>(state, ydot); });
  });
}

template <int dim>
double SphSystem<dim>::stable_step(double /*t*/, const double* /*y*/) {
  if (!(last_stable_step_ > 0.0)) throw NumericalError("SPH: the stable time step is not positive");
  return last_stable_step_;
}

template <int dim>
const SphDiagnostics& SphSystem<dim>::update_derived() {
  // An exact list (no skin), so the neighbour counts are the particles inside the support.
  const double* y = prepare(particles_.state_array().data(), true);
  with_kernel(options_.kernel, [&](auto k) { derive<decltype(k)::value>(y); });
  const StateView<dim, const double> s{y, input_layout_};
  SphDiagnostics out;
  out.min_pair_distance = std::numeric_limits<double>::infinity();
  const double clump = options_.clump_fraction * options_.spacing;
  const double h_lo = options_.h_min * options_.h0(), h_hi = options_.h_max * options_.h0();
  long moving = 0, neighbours = 0;
  out.min_neighbours = std::numeric_limits<Index>::max();
  const std::vector<double> d = graded_ ? spacings() : std::vector<double>{};
  for (Index i = 0; i < particles_.n(); ++i) {
    const bool boundary = particles_.kind(i) == ParticleKind::Boundary;
    // Graded: a pair is clumped below clump_fraction · min(d_i, d_j), h limits at h_min,max · cslh d_i.
    const double scale_i = graded_ ? d[static_cast<std::size_t>(i)] / options_.spacing : 1.0;
    for (const Index j : list_.of(i)) {
      if (j < i || j >= particles_.n()) continue;  // each pair once; not a mirror image
      const double r = box_.separation(s.x(i), s.x(j)).norm();
      if (r < (graded_ ? std::min(scale_i, d[static_cast<std::size_t>(j)] / options_.spacing) * clump : clump))
        ++out.clumped_pairs;
      if (r < out.min_pair_distance) out.min_pair_distance = r, out.closest_pair_i = i, out.closest_pair_j = j;
    }
    if (boundary) continue;
    ++moving;
    const auto count = static_cast<Index>(list_.of(i).size());
    neighbours += count;
    out.min_neighbours = std::min(out.min_neighbours, count);
    if (options_.variable_h && (s.h(i) <= scale_i * h_lo * (1.0 + 1e-9) || s.h(i) >= scale_i * h_hi * (1.0 - 1e-9))) {
      if (out.first_at_h_limit < 0) out.first_at_h_limit = i;
      ++out.at_h_limit;
    }
  }
  out.mean_neighbours = moving > 0 ? static_cast<double>(neighbours) / static_cast<double>(moving) : 0.0;
  if (moving == 0) out.min_neighbours = 0;
  diagnostics_ = out;
  return diagnostics_;
}

template <int dim>
bool SphSystem<dim>::has_material_updates() const {
  for (const auto& m : options_.materials)
    if (m.is_plastic() || m.history_size() > 0) return true;
  return false;
}

template <int dim>
Index SphSystem<dim>::update_materials(double dt) {
  const StateView<dim, double> s = particles_.state();
  const bool summation = options_.density == DensityUpdate::Summation;
  Index changed = 0;
  for (Index i = 0; i < particles_.n(); ++i) {
    const SphMaterial& m = options_.materials[static_cast<std::size_t>(particles_.material(i))];
    if (particles_.kind(i) == ParticleKind::Boundary || !(m.is_plastic() || m.history_size() > 0)) continue;
    const auto ui = static_cast<std::size_t>(i);
    const double rho = summation ? density_[ui] : s.rho(i);
    if (!m.is_solid()) {  // a fluid with a history EOS: its history only
      double none = 0.0;
      Mat<3> zero = Mat<3>::Zero();
      (void)m.update_point(rho, s.e(i), zero, none, 0.0, dt, s.history(i));
      ++changed;
      continue;
    }
    Mat<3> dev = Mat<3>::Zero();
    dev.template topLeftCorner<dim, dim>() = deviatoric_stress<dim>(s.stress(i));
    if constexpr (dim == 2) dev(2, 2) = -(dev(0, 0) + dev(1, 1));  // plane strain
    const double increment = m.update_point(rho, s.e(i), dev, s.plastic_strain(i), strain_rate_[ui], dt, s.history(i));
    if (increment > 0.0) plastic_work_ += particles_.mass(i) / rho * von_mises(dev) * increment;
    if (increment > 0.0 || m.history_size() > 0) {
      store_stress<dim>(dev.template topLeftCorner<dim, dim>(), s.stress(i));
      ++changed;
    }
  }
  return changed;
}

template <int dim>
Index SphSystem<dim>::enforce_walls(Vec<dim>& impulse) {
  if (options_.walls.empty()) return 0;
  const StateView<dim, double> s = particles_.state();
  const double gap = 0.5 * options_.spacing;
  Index contacts = 0;
  for (const WallPlane& wall : options_.walls) {
    const Vec<dim> p = wall.point.template head<dim>(), n = wall.normal.template head<dim>().normalized();
    for (Index i = 0; i < particles_.n(); ++i) {
      if (particles_.kind(i) == ParticleKind::Boundary) continue;
      const double d = (s.x(i) - p).dot(n) - (graded_ ? 0.5 * spacing(i) : gap);  // d_i / 2 from the plane
      if (d >= 0.0) continue;
      s.x(i) -= d * n;
      const double vn = s.v(i).dot(n);
      if (vn < 0.0) {
        s.v(i) -= vn * n;
        impulse -= particles_.mass(i) * vn * n;
      }
      ++contacts;
    }
  }
  return contacts;
}

template <int dim>
Index SphSystem<dim>::count_fragments(double link) const {
  const StateView<dim, const double> s = particles_.state();
  const Index n = particles_.n();
  std::vector<Index> parent(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  const auto root = [&](Index i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  const double reach = link * options_.spacing;
  const std::vector<double> d = graded_ ? spacings() : std::vector<double>{};
  for (Index i = 0; i < n; ++i) {
    if (particles_.kind(i) == ParticleKind::Boundary) continue;
    for (const Index j : list_.of(i))
      if (j < n && particles_.kind(j) != ParticleKind::Boundary &&
          box_.separation(s.x(i), s.x(j)).norm() <
              (graded_ ? link * std::max(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)]) : reach))
        parent[static_cast<std::size_t>(root(i))] = root(j);
  }
  Index fragments = 0;
  for (Index i = 0; i < n; ++i)
    if (particles_.kind(i) != ParticleKind::Boundary && root(i) == i) ++fragments;
  return fragments;
}

template <int dim>
double SphSystem<dim>::min_distance_between(int material_a, int material_b) const {
  const StateView<dim, const double> s = particles_.state();
  const Index n = particles_.n();
  double closest = std::numeric_limits<double>::infinity();
  if (list_.builds() == 0) return closest;  // no evaluation yet
  for (Index i = 0; i < n; ++i) {
    if (particles_.material(i) != material_a || particles_.kind(i) == ParticleKind::Boundary) continue;
    for (const Index j : list_.of(i))
      if (j < n && particles_.material(j) == material_b && particles_.kind(j) != ParticleKind::Boundary)
        closest = std::min(closest, box_.separation(s.x(i), s.x(j)).norm());
  }
  return closest;
}

template <int dim>
std::vector<double> SphSystem<dim>::spacings() const {
  std::vector<double> d(static_cast<std::size_t>(particles_.n()));
  for (Index i = 0; i < particles_.n(); ++i) d[static_cast<std::size_t>(i)] = spacing(i);
  return d;
}

template <int dim>
void SphSystem<dim>::reorder_by_cell() {
  const StateView<dim, const double> s = particles_.state();
  const StateLayout<dim>& l = particles_.layout();
  const auto n = static_cast<std::size_t>(l.n);
  const std::span<const double> h(particles_.state_array().data() + l.h(), n);
  CellList<dim> cells;
  cells.rebuild(s.positions(), support_per_h(options_.kernel) * *std::max_element(h.begin(), h.end()));
  particles_.reorder(cells.points_by_bin());
  list_.invalidate();
}

template <int dim>
double SphSystem<dim>::bytes_per_particle() const {
  const auto n = static_cast<double>(particles_.n());
  const double state = static_cast<double>(particles_.state_array().size() * sizeof(double));
  const double fixed = n * (sizeof(double) + sizeof(ParticleKind) + 2 * sizeof(int));
  const double derived = n * (4 * sizeof(double) + sizeof(Mat<dim>));
  const double reference = total_lagrangian_ ? static_cast<double>(bonds_.memory_bytes()) +
                                                   n * (2 * sizeof(Mat<dim>) + sizeof(Vec<dim>) + 3 * sizeof(double))
                                             : 0.0;
  return (state + fixed + derived + reference + static_cast<double>(list_.memory_bytes())) / n;
}

template class SphSystem<2>;
template class SphSystem<3>;

}  // namespace xefg
