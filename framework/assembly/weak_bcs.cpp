// Penalty and Nitsche imposition: a boundary integrand (boundary_terms.hpp) added to K and f
// on the domain scheme's boundary rule of each condition, each facet with the material of the
// cell it bounds. Their reaction re-integrates the term: −Σ_I (K_c u − f_c)_I over the
// condition's own term, which by the partition of unity is its boundary integral.
#include "framework/assembly/bc_methods.hpp"

namespace xefg {

namespace {

// Σ_I (f_c − K_c u)_I per component of one weak term over its boundary scheme: the force the
// term exerts on the body (the integrand itself is the oracle of its own reaction).
template <int dim>
Vec<dim> term_resultant(const QuadratureScheme<dim>& scheme, const Integrand<dim>& term,
                        const Approximation<dim>& approx, const DofMap& dofs, const Vector& u) {
  Vec<dim> r = Vec<dim>::Zero();
  PointValues<dim> pv;
  Matrix ke;
  Vector fe, ue;
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.reinit(c, approx, pv);
    const int n = pv.n_shapes() * dim;
    ke.setZero(n, n);
    fe.setZero(n);
    ue.resize(n);
    for (int a = 0; a < pv.n_shapes(); ++a)
      for (int k = 0; k < dim; ++k) ue[a * dim + k] = u[dofs.dof(pv.basis_ids()[static_cast<std::size_t>(a)], k)];
    term.add_cell_matrix(pv, ke);
    term.add_cell_vector(pv, fe);
    const Vector re = fe - ke * ue;
    for (int a = 0; a < pv.n_shapes(); ++a) r += re.template segment<dim>(a * dim);
  }
  return r;
}

/// The integrand of one condition for one material.
template <int dim>
using WeakTermMaker = std::function<std::unique_ptr<Integrand<dim>>(ElasticModel, const IsotropicElastic&,
                                                                    const DirichletCondition<dim>&)>;

template <int dim>
class WeakBc final : public EssentialBcMethod<dim> {
 public:
  WeakBc(std::string name, WeakTermMaker<dim> make_term) : name_(std::move(name)), make_term_(std::move(make_term)) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::vector<std::unique_ptr<QuadratureScheme<dim>>> pattern_schemes(
      const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx) const override {
    std::vector<std::unique_ptr<QuadratureScheme<dim>>> out;
    for (const auto& c : conditions) out.push_back(ctx.boundary_rule(c.boundary));
    return out;
  }
  void impose(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx,
              LinearSystem& system) const override {
    for_each_part(conditions, ctx, [&](std::size_t, const QuadratureScheme<dim>& part, const Integrand<dim>& term) {
      ctx.assembler.add(part, term, &system.K, &system.f);
    });
  }
  [[nodiscard]] std::vector<Vec<dim>> reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                                const BcContext<dim>& ctx, const LinearSystem&, const Vector&,
                                                const Vector& u) const override {
    std::vector<Vec<dim>> out(conditions.size(), Vec<dim>::Zero());
    for_each_part(conditions, ctx, [&](std::size_t c, const QuadratureScheme<dim>& part, const Integrand<dim>& term) {
      out[c] += term_resultant(part, term, ctx.assembler.approximation(), ctx.assembler.dofs(), u);
    });
    return out;
  }

 private:
  // f(condition index, material part of its boundary rule, the term for that material).
  template <class F>
  void for_each_part(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx, F&& f) const {
    for (std::size_t c = 0; c < conditions.size(); ++c) {
      const auto scheme = ctx.boundary_rule(conditions[c].boundary);
      for_each_material_part<dim>(*scheme, ctx.material,
                                  [&](const QuadratureScheme<dim>& part, const IsotropicElastic& m) {
                                    f(c, part, *make_term_(ctx.model, m, conditions[c]));
                                  });
    }
  }
  std::string name_;
  WeakTermMaker<dim> make_term_;
};

}  // namespace

template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_penalty_bc(const BcOptions& options) {
  const double factor = options.penalty_factor;
  return std::make_unique<WeakBc<dim>>(
      "penalty", [factor](ElasticModel model, const IsotropicElastic& m, const DirichletCondition<dim>& c) {
        return std::make_unique<PenaltyTerm<dim>>(model, factor * m.youngs_modulus, c.mask, c.value);
      });
}

template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_nitsche_bc(const BcOptions& options) {
  const double factor = options.nitsche_factor;
  return std::make_unique<WeakBc<dim>>(
      "nitsche", [factor](ElasticModel model, const IsotropicElastic& m, const DirichletCondition<dim>& c) {
        return std::make_unique<NitscheTerm<dim>>(model, m, factor, c.mask, c.value);
      });
}

template std::unique_ptr<EssentialBcMethod<2>> make_penalty_bc<2>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<3>> make_penalty_bc<3>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<2>> make_nitsche_bc<2>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<3>> make_nitsche_bc<3>(const BcOptions&);

}  // namespace xefg
