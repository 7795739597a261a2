// An out-of-tree app plugin: a bar under uniform axial tension, modelled as a plane-stress
// strip with symmetry (roller) conditions. Exact solution u_x = σ x / E, u_y = −ν σ y / E,
// which bilinear elements reproduce to round-off. It uses what the installed package offers an
// app: the shared scene sections ([method], [bc], [solver], [output]) and the shared run path
// (ElasticRun), so it runs with every registered 2D method and BC method.
#include <cmath>
#include <memory>
#include <string>

#include "framework/mesh/structured_mesh.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/plugin/registries.hpp"
#include "framework/run/elastic_run.hpp"
#include "framework/run/scene_sections.hpp"

namespace {

nlohmann::json run_bar(const xefg::Registries& r, const xefg::Parameters& p, const xefg::RunContext& context) {
  using namespace xefg;
  const double length = p.get_double("length"), stress = p.get_double("stress");
  ElasticRunSpec<2> spec;
  spec.method = read_method(r, p.section("method"));
  BoxSpec<2> box;
  box.size = Vec<2>(length, 1.0);
  box.divisions = {static_cast<int>(p.get_int("nx")), 2};
  box.cell_type = spec.method.mesh_free ? CellType::Q4 : spec.method.cell_type;
  const Mesh<2> mesh = structured_mesh(box);
  spec.problem.material = IsotropicElastic{p.get_double("E"), 0.3};
  ComponentMask<2> x_only, y_only;
  x_only.on = {true, false};
  y_only.on = {false, true};
  spec.problem.dirichlet.push_back({"xmin", x_only});
  spec.problem.dirichlet.push_back({"ymin", y_only});
  spec.problem.tractions.emplace_back("xmax", [stress](const Vec<2>&, const Vec<2>&) { return Vec<2>(stress, 0.0); });
  spec.bc = read_bc(r, p.section("bc"));
  spec.solver = read_solver(r, p.section("solver"));
  spec.probes = {{"tip", Vec<2>(length, 0.5)}};
  if (p.section("output").get_bool("vtk")) spec.vtu = context.out_dir / "bar.vtu";
  const ElasticRun<2> run(mesh, std::move(spec));
  nlohmann::json summary = run.summary();
  const double tip = run.field().value(Vec<2>(length, 0.5))[0];
  const double exact = stress * length / p.get_double("E");
  summary["tip_displacement"] = tip;
  summary["tip_exact"] = exact;
  summary["errors"] = {{"tip_rel", std::abs(tip - exact) / exact}};
  return summary;
}

// A plugin's own linear solver: UMFPACK under another name, enough to show that a solver a
// plugin registers is chosen by name in any app's [solver] section and runs end to end.
class RenamedSolver final : public xefg::LinearSolver {
 public:
  explicit RenamedSolver(std::unique_ptr<xefg::LinearSolver> inner) : inner_(std::move(inner)) {}
  xefg::Vector solve(const xefg::SparseMatrix& K, const xefg::Vector& f, xefg::SolveReport& report) override {
    return inner_->solve(K, f, report);
  }
  [[nodiscard]] std::string name() const override { return "plugin-umfpack"; }

 private:
  std::unique_ptr<xefg::LinearSolver> inner_;
};

// A plugin's own essential-BC method: the built-in Nitsche under another name, enough to show
// that a BC method a plugin registers is chosen by name in any app's [bc] section.
template <int dim>
class RenamedBc final : public xefg::EssentialBcMethod<dim> {
 public:
  explicit RenamedBc(const xefg::BcOptions& options) {
    xefg::BcOptions nitsche = options;
    nitsche.method = "nitsche";
    nitsche.factory = {};
    inner_ = xefg::make_bc_method<dim>(nitsche);
  }
  [[nodiscard]] std::string name() const override { return "plugin-nitsche"; }
  [[nodiscard]] std::vector<std::unique_ptr<xefg::QuadratureScheme<dim>>> pattern_schemes(
      const std::vector<xefg::DirichletCondition<dim>>& conditions,
      const xefg::BcContext<dim>& context) const override {
    return inner_->pattern_schemes(conditions, context);
  }
  void impose(const std::vector<xefg::DirichletCondition<dim>>& conditions, const xefg::BcContext<dim>& context,
              xefg::LinearSystem& system) const override {
    inner_->impose(conditions, context, system);
  }
  [[nodiscard]] std::vector<xefg::Vec<dim>> reactions(const std::vector<xefg::DirichletCondition<dim>>& conditions,
                                                      const xefg::BcContext<dim>& context,
                                                      const xefg::LinearSystem& system, const xefg::Vector& solution,
                                                      const xefg::Vector& u) const override {
    return inner_->reactions(conditions, context, system, solution, u);
  }

 private:
  std::unique_ptr<xefg::EssentialBcMethod<dim>> inner_;
};

}  // namespace

extern "C" int xefg_plugin_abi_version() {
  return xefg::plugin_abi_version;
}

extern "C" void xefg_plugin_register(xefg::Registries* registries) {
  registries->solvers.add("plugin-umfpack", "UMFPACK under a plugin's name (example of a plugin solver)",
                          xefg::Schema{}, [](const xefg::MatrixTraits& traits, const xefg::Parameters&) {
                            return std::make_unique<RenamedSolver>(xefg::make_linear_solver("umfpack", traits));
                          });
  registries->bc_methods.add(
      "plugin-nitsche", "Nitsche under a plugin's name (example of a plugin BC method)", xefg::Schema{},
      xefg::BcMethodFactory{[](const xefg::BcOptions& o) { return std::make_unique<RenamedBc<2>>(o); },
                            [](const xefg::BcOptions& o) { return std::make_unique<RenamedBc<3>>(o); }});
  // A domain integration for EFG ([method] integration = "plugin-gauss-plus-one"): Gauss on the
  // node cells with one point per direction more than gauss_points asks for.
  registries->domain_integrations.add(
      "plugin-gauss-plus-one", "Gauss with gauss_points + 1 per direction (example of a plugin integration)",
      xefg::Schema{}, [](const xefg::DomainIntegrationInput& in) -> xefg::DomainSchemeMakers {
        const int g = in.gauss_points + 1;
        return {[g](const xefg::Mesh<2>& mesh) -> std::unique_ptr<xefg::QuadratureScheme<2>> {
                  return std::make_unique<xefg::MeshGauss<2>>(xefg::MeshGauss<2>::with_points_per_direction(mesh, g));
                },
                nullptr};
      });
  xefg::Schema s("bar under axial tension (plugin example)");
  s.add_double("length", 10.0, "bar length", "m").positive();
  s.add_double("E", 200e9, "Young's modulus", "Pa").positive();
  s.add_double("stress", 1e6, "applied axial stress", "Pa");
  s.add_int("nx", 8, "cells along the bar").range(1, 10000);
  xefg::add_method_section(s, *registries, "fem-q4", 2);
  xefg::add_run_sections(s, *registries);
  const xefg::Registries& r = *registries;
  registries->apps.add("plugin-bar", "bar under axial tension (out-of-tree plugin)", std::move(s),
                       [&r](const xefg::Parameters& p, const xefg::RunContext& c) { return run_bar(r, p, c); });
}
