#include <cstdio>
#include <optional>

#include "framework/plugin/expression_exact.hpp"
#include "framework/plugin/registries.hpp"

#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/core/memory_guard.hpp"
#include "framework/core/parallel.hpp"
#include "framework/io/scene.hpp"
#include "framework/materials/builtin_equations_of_state.hpp"
#include "framework/plugin/register_concrete.hpp"
#include "framework/solvers/partitioned_solver.hpp"

namespace xefg {
namespace {

Schema fe_method_schema(const char* description, int default_points) {
  Schema s(description);
  s.add_int("gauss_points", 0,
            "Gauss points per direction (quads, hexahedra) or rule degree 2n-1 (triangles, tetrahedra); 0 = "
            "element default (" +
                std::to_string(default_points) + ")")
      .range(0, 10);
  return s;
}

struct FeKind {
  const char* name;
  const char* description;
  CellType type;
  int default_points;
  int order;
};

constexpr FeKind fe_kinds[] = {
    {"fem-t3", "linear triangles (T3), 1-point rule", CellType::T3, 1, 1},
    {"fem-t6", "quadratic triangles (T6), 3-point rule", CellType::T6, 2, 2},
    {"fem-q4", "bilinear quadrilaterals (Q4), 2x2 Gauss", CellType::Q4, 2, 1},
    {"fem-q9", "biquadratic quadrilaterals (Q9), 3x3 Gauss", CellType::Q9, 3, 2},
    {"fem-h8", "trilinear hexahedra (H8), 2x2x2 Gauss", CellType::H8, 2, 1},
    {"fem-t4", "linear tetrahedra (T4), 1-point rule", CellType::T4, 1, 1},
    {"fem-t10", "quadratic tetrahedra (T10), 8-point degree-3 rule", CellType::T10, 2, 2},
};

/// The built-in equations of state (framework/materials/builtin_equations_of_state.hpp), each
/// with the keys it reads beside the [[material]] table's reference state rho0, c0.
void register_equations_of_state(Registries& r) {
  Schema tait("Tait: p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1) (Monaghan 1994)");
  tait.add_double("gamma", 7.0, "Tait exponent").positive();
  r.equations_of_state.add(
      "tait", "Tait, weakly compressible liquids (Monaghan 1994)", std::move(tait), [](const Parameters& m) {
        return std::make_shared<const TaitEos>(m.get_double("rho0"), m.get_double("c0"), m.get_double("gamma"));
      });
  r.equations_of_state.add(
      "linear", "linear: p = c0^2 (rho - rho0)", Schema("linear: p = c0^2 (rho - rho0)"),
      [](const Parameters& m) { return std::make_shared<const LinearEos>(m.get_double("rho0"), m.get_double("c0")); });
  Schema mie("Mie-Gruneisen on the shock Hugoniot Us = c0 + s up (LS-DYNA *EOS_GRUNEISEN, S2 = S3 = a = 0)");
  mie.add_double("s", 1.5, "Mie-Gruneisen Hugoniot slope").non_negative();
  mie.add_double("gruneisen", 2.0, "Mie-Gruneisen Gamma0").non_negative();
  r.equations_of_state.add("mie_gruneisen", "Mie-Gruneisen, metals under impact (LS-DYNA *EOS_GRUNEISEN)",
                           std::move(mie), [](const Parameters& m) {
                             return std::make_shared<const MieGruneisenEos>(m.get_double("rho0"), m.get_double("c0"),
                                                                            m.get_double("s"),
                                                                            m.get_double("gruneisen"));
                           });
}

/// The strength parts (the J2 record): none, elastic, j2. Each reads only the keys of its
/// Schema and refuses a table whose keys ask for another model: at the table's `strength` key
/// when it names the model, else at the contradicting key.
void register_strength_models(Registries& r) {
  const auto refuse = [](const Parameters& m, const std::string& key, const std::string& why) {
    if (m.has("strength")) m.fail("strength", "is '" + m.get_string("strength") + "', but " + key + " " + why);
    m.fail(key, why);
  };
  const auto positive_shear = [refuse](const Parameters& m, const std::string& model) {
    refuse_concrete_keys(m, model);  // a concrete table that forgot its strength = "hjc"
    const double shear = m.get_double("shear_modulus");
    if (!(shear > 0.0)) refuse(m, "shear_modulus", "must be > 0 for the strength model '" + model + "'");
    return shear;
  };
  r.strength_models.add("none", "no strength: a fluid (shear_modulus and yield_stress 0)", Schema{},
                        [refuse](const Parameters& m) {
                          if (m.get_double("shear_modulus") != 0.0)
                            refuse(m, "shear_modulus", "makes a solid: use strength = \"elastic\" or \"j2\"");
                          if (m.get_double("yield_stress") != 0.0)
                            refuse(m, "yield_stress", "needs a solid: strength = \"j2\" with a shear_modulus");
                          refuse_concrete_keys(m, "none");
                          return StrengthPart{};
                        });
  Schema elastic(
      "elastic solid: hypo-elastic (Jaumann rate) updated Lagrangian, Saint Venant-Kirchhoff with "
      "K = rho0 c0^2 total Lagrangian");
  elastic.add_double("shear_modulus", 0.0, "G of a solid; 0: a fluid", "Pa").non_negative();
  Schema j2 = elastic;
  j2.set_description("J2 plasticity with linear isotropic hardening (radial return, Simo & Hughes 1998)");
  j2.add_double("yield_stress", 0.0, "J2 initial yield stress sigma_y0; 0: elastic", "Pa").non_negative();
  j2.add_double("hardening", 0.0, "J2 linear hardening modulus H", "Pa").non_negative();
  r.strength_models.add("elastic", "elastic solid (shear_modulus)", std::move(elastic),
                        [refuse, positive_shear](const Parameters& m) {
                          if (m.get_double("yield_stress") != 0.0)
                            refuse(m, "yield_stress", "is not read by strength = \"elastic\": use \"j2\"");
                          return StrengthPart{J2Material{positive_shear(m, "elastic"), 0.0, 0.0, {}}, nullptr};
                        });
  r.strength_models.add(
      "j2", "J2 plasticity, linear hardening (shear_modulus, yield_stress, hardening)", std::move(j2),
      [refuse, positive_shear](const Parameters& m) {
        const double shear = positive_shear(m, "j2");
        if (!(m.get_double("yield_stress") > 0.0)) refuse(m, "yield_stress", "must be > 0 for the strength model 'j2'");
        return j2_strength_part(J2Material{shear, m.get_double("yield_stress"), m.get_double("hardening"), {}});
      });
}

/// type = "auto" as the solver it chose: the choice and its reason go into the report.
class ChosenSolver final : public LinearSolver {
 public:
  ChosenSolver(std::unique_ptr<LinearSolver> chosen, std::string why)
      : chosen_(std::move(chosen)), why_(std::move(why)) {}
  Vector solve(const SparseMatrix& K, const Vector& f, SolveReport& report) override {
    report.selection = why_;
    chosen_->set_estimate_condition(estimate_condition_);
    return chosen_->solve(K, f, report);
  }
  [[nodiscard]] std::string name() const override { return chosen_->name(); }
  void set_rigid_body_modes(const Matrix& modes, int block_size) override {
    chosen_->set_rigid_body_modes(modes, block_size);
  }
  [[nodiscard]] bool wants_rigid_body_modes() const override { return chosen_->wants_rigid_body_modes(); }
  [[nodiscard]] bool factorises_indefinite() const override { return chosen_->factorises_indefinite(); }
  [[nodiscard]] std::unique_ptr<FixedSpdSolve> prepare_fixed_spd(const SparseMatrix& S) const override {
    return chosen_->prepare_fixed_spd(S);
  }

 private:
  std::unique_ptr<LinearSolver> chosen_;
  std::string why_;
};

/// The direct solver while the memory guard's estimate of its factor fits the limit
/// (framework/core/memory_guard.hpp), else the registered CG + GAMG with its defaults (SPD
/// systems; when this build has it). Unsymmetric and indefinite systems stay with UMFPACK.
std::unique_ptr<LinearSolver> choose_solver(const Registry<SolverFactory>::Entry* iterative,
                                            const MatrixTraits& traits) {
  if (!traits.symmetric || !traits.positive_definite)
    return std::make_unique<ChosenSolver>(make_linear_solver("umfpack", traits),
                                          "umfpack: the system is not symmetric positive definite");
  if (iterative != nullptr && parallel::size() > 1) {
    // A distributed run: the partitioned CG + GAMG (petsc_distributed.hpp), whatever the size.
    const Parameters defaults = validate(iterative->schema, parse_scene_string("", "auto solver choice"));
    auto solver = iterative->factory(traits, defaults);
    if (auto* partitioned = dynamic_cast<PartitionedSolver*>(solver.get()))
      partitioned->set_selection("petsc-cg-gamg: a distributed run (" + std::to_string(parallel::size()) +
                                 " ranks) solves iteratively");
    return solver;
  }
  if (traits.n_rows <= 0 || traits.dim <= 0)
    return std::make_unique<ChosenSolver>(make_linear_solver("cholmod", traits),
                                          "cholmod: SPD, and the caller gave no size to estimate its factor from");
  const double direct = direct_solve_bytes(traits.n_rows, traits.dim), limit = memory_limit_bytes();
  const std::string estimate = "the CHOLMOD factor of " + std::to_string(traits.n_rows) + " " +
                               std::to_string(traits.dim) + "D dofs needs an estimated " + megabytes(direct);
  if (direct <= limit)
    return std::make_unique<ChosenSolver>(make_linear_solver("cholmod", traits),
                                          "cholmod: " + estimate + ", within the memory limit of " + megabytes(limit));
  const std::string over =
      estimate + ", above the memory limit of " + megabytes(limit) + " (XEFG_MAX_MEMORY_MB, default 80 % of RAM)";
  if (iterative == nullptr)
    return std::make_unique<ChosenSolver>(make_linear_solver("cholmod", traits),
                                          "cholmod: " + over + ", but this build has no iterative solver (XEFG_PETSC)");
  const Parameters defaults = validate(iterative->schema, parse_scene_string("", "auto solver choice"));
  return std::make_unique<ChosenSolver>(iterative->factory(traits, defaults),
                                        "petsc-cg-gamg: " + over + "; CG + GAMG needs an estimated " +
                                            megabytes(iterative_solve_bytes(traits.n_rows, traits.dim)));
}

}  // namespace

MethodInfo fem_method(const std::string& name, int gauss_points) {
  for (const FeKind& k : fe_kinds) {
    if (name != k.name) continue;
    MethodInfo m;
    m.name = name;
    m.cell_type = k.type;
    m.gauss_points = gauss_points > 0 ? gauss_points : k.default_points;
    m.order = k.order;
    // One dimension each: the cell type decides (H8, T4 and T10 are 3D, the others 2D).
    const int points = m.gauss_points;
    if (cell_info(k.type).ref_dim == 2) {
      m.make_2d = [](const Mesh<2>& mesh) { return std::make_unique<LagrangeFE<2>>(mesh); };
      m.make_scheme_2d = [points](const Mesh<2>& mesh) {
        return std::make_unique<MeshGauss<2>>(MeshGauss<2>::with_points_per_direction(mesh, points));
      };
    } else {
      m.make_3d = [](const Mesh<3>& mesh) { return std::make_unique<LagrangeFE<3>>(mesh); };
      m.make_scheme_3d = [points](const Mesh<3>& mesh) {
        return std::make_unique<MeshGauss<3>>(MeshGauss<3>::with_points_per_direction(mesh, points));
      };
    }
    m.options = {{"gauss_points", m.gauss_points}};
    return m;
  }
  std::string known;
  for (const FeKind& k : fe_kinds) known += (known.empty() ? "" : ", ") + std::string(k.name);
  throw InputError("unknown FE method '" + name + "'; known: " + known);
}

void register_framework(Registries& r) {
  for (const FeKind& k : fe_kinds) {
    const std::string name = k.name;
    r.methods.add(
        name, k.description, fe_method_schema(k.description, k.default_points),
        [name](const Registries&, const Parameters& p) { return fem_method(name, p.get_int_as<int>("gauss_points")); });
  }
  auto solver = [](std::string n) {
    return [n](const MatrixTraits& traits, const Parameters&) { return make_linear_solver(n, traits); };
  };
  r.solvers.add("cholmod", "SuiteSparse CHOLMOD supernodal Cholesky (SPD only)", Schema{}, solver("cholmod"));
  r.solvers.add("umfpack", "SuiteSparse UMFPACK multifrontal LU (general, indefinite)", Schema{}, solver("umfpack"));
  r.solvers.add("klu", "SuiteSparse KLU sparse LU (general, indefinite)", Schema{}, solver("klu"));
  // Multipliers are the one method a distributed run refuses (their rows belong to no node).
  for (const BuiltinBcMethod& m : builtin_bc_methods())
    r.bc_methods.add(m.name, m.description, Schema{}, m.factory).distributed = m.name != "lagrange";
  register_expression_exact(r);
  register_equations_of_state(r);
  register_strength_models(r);
  register_concrete_materials(r);  // hjc_compaction, hjc, pseudo_tensor (issue 29)
  for (const ExplicitMethod& m : builtin_explicit_methods()) {
    const std::string what = m.arkode_table >= 0
                                 ? "ARKODE ERKStep table id " + std::to_string(m.arkode_table)
                                 : std::string("kick-drift-kick leapfrog (velocity Verlet), no error control");
    r.explicit_integrators.add(m.name, what + ", order " + std::to_string(m.order), Schema{}, m);
  }
  register_finite_strain_materials(r);
  register_surfaces(r);
  r.partitioners.add("bisection",
                     "recursive coordinate bisection of the cells' centroids: straight cuts at weighted medians, no "
                     "graph, the same on every rank without communication",
                     Schema{}, [](const Parameters&) { return make_bisection_partitioner(); });
#if XEFG_HAVE_PETSC
  register_petsc_solvers(r);
#endif
  // "auto" after the PETSc entries: it keeps a copy of CG + GAMG's entry, not a reference to r
  // (the Registries may move after registration).
  std::optional<Registry<SolverFactory>::Entry> iterative;
  if (r.solvers.contains("petsc-cg-gamg")) iterative = r.solvers.get("petsc-cg-gamg");
  r.solvers
      .add("auto",
           "CHOLMOD for SPD systems while its factor's estimated fill fits the memory limit, else PETSc CG + "
           "GAMG (when built); UMFPACK otherwise",
           Schema{},
           [iterative](const MatrixTraits& traits, const Parameters&) {
             return choose_solver(iterative ? &*iterative : nullptr, traits);
           })
      .distributed = iterative.has_value();
}

}  // namespace xefg
