#include "framework/run/scene_sections.hpp"

#include <map>
#include <memory>

#include "framework/core/parallel.hpp"
#include "framework/geometry/scene_geometry.hpp"
#include "framework/io/scene.hpp"
#include "framework/run/material_section.hpp"

namespace xefg {

Schema material_schema(double default_E, double default_nu) {
  Schema s("isotropic linear elastic material");
  add_elastic_part(s, default_E, default_nu);
  return s;
}

Schema bc_schema(const Registries& r) {
  Schema s("how essential (displacement) boundary conditions are imposed");
  // Choices read at validation time, so methods a plugin registers later are offered.
  s.add_string("method", "direct", "essential-BC method").choices_from(r.bc_methods.names_function());
  s.add_double("penalty_factor", 1e7, "penalty: beta * h / E", "1").greater_than(0.0);
  s.add_double("nitsche_factor", 100.0, "Nitsche: beta * h / E (stable above ~10 for Q4)", "1").greater_than(0.0);
  s.add_int("quadrature_degree", 4, "Gauss degree on the constrained boundary").range(1, 20);
  return s;
}

namespace {

/// The [solver] keys every solver shares (they configure the run around the solve).
Schema shared_solver_keys() {
  Schema s;
  s.add_int("threads", 2, "assembly threads").range(1, 64);
  s.add_bool("enriched_preconditioner", true,
             "enriched approximations (cracks): dof-wise orthonormalisation of each node's enriched block "
             "(Bechet et al. 2005)");
  s.add_bool("condition_estimate", false,
             "estimate kappa_1 of the system (a few extra solves; crack runs always do, with and without the "
             "preconditioner)");
  return s;
}

}  // namespace

void add_solver_section(Schema& s, const Registries& r, std::string description, SolverKeys keys) {
  const SchemaAlternatives entries = r.solvers.alternatives();
  s.add_selector_section("solver", "type",
                         keys == SolverKeys::with_shared ? with_shared_keys(entries, shared_solver_keys()) : entries,
                         std::move(description))
      .default_selection("auto");
}

Schema output_schema() {
  Schema s("what the run writes besides summary.json");
  s.add_bool("vtk", true, "write the ParaView .vtu of the solution");
  s.add_int("error_gauss_points", 5, "Gauss points per direction (degree 2n-1 on triangles) for errors and energy")
      .range(1, 12);
  return s;
}

void add_run_sections(Schema& s, const Registries& r) {
  s.add_section("bc", bc_schema(r), "essential boundary conditions");
  add_solver_section(s, r, "linear solver (xefg list): SuiteSparse direct, PETSc Krylov + multigrid, or auto");
  s.add_section("output", output_schema(), "output");
}

bool method_has_dimension(const Registries& r, const Registry<MethodFactory>::Entry& method, int dim) {
  const MethodInfo info = method.factory(r, validate(method.schema, parse_scene_string("", "defaults")));
  return dim == 2 ? info.make_2d && info.make_scheme_2d : info.make_3d && info.make_scheme_3d;
}

void add_thin_structure_sections(Schema& s, const Registries& r, const std::string& section,
                                 const std::string& thickness_description) {
  add_geometry_section(s);
  s.add_section("material", material_schema(2.1e11, 0.3), "isotropic material");
  Schema cross_section("the " + section + "'s cross-section");
  cross_section.required_double("thickness", thickness_description, "m").positive();
  s.add_section(section, cross_section, "cross-section").required();
  add_method_section(s, r, "efg", 2);
  add_solver_section(
      s, r,
      "the solve of the stiffness with its multiplier rows (xefg list; "
      "framework/assembly/multiplier_system.hpp): an LU (umfpack, klu) factorises the bordered "
      "indefinite system (singular when rows are redundant); the others solve with K + gamma G^T G (cholmod "
      "and auto factorise it, a PETSc Krylov solver iterates on it) and take the multipliers by "
      "conjugate gradients on their Schur complement (redundant rows give the minimum-norm "
      "multipliers)",
      SolverKeys::entry_only);
}

void add_probe_array(Schema& s, const std::string& reports) {
  Schema probe("a point of the domain where " + reports + " reported");
  probe.required_string("name", "probe name");
  probe.required_list("at", "the point (of the parameter domain for a shell)", "m").length(2);
  s.add_table_array("probe", probe, "probes");
}

void add_method_section(Schema& s, const Registries& r, const std::string& default_method, int dim) {
  auto alternatives =
      dim == 0 ? r.methods.alternatives()
               : r.methods.alternatives([&r, dim](const auto& entry) { return method_has_dimension(r, entry, dim); });
  s.add_selector_section("method", "type", std::move(alternatives), "discretisation method")
      .default_selection(default_method);
}

IsotropicElastic read_material(const Parameters& p) {
  return read_elastic_part(p);
}

MethodInfo read_method(const Registries& r, const Parameters& method_section) {
  return r.methods.get(method_section.selected()).factory(r, method_section);
}

SolverMaker read_solver_maker(const Registries& r, const Parameters& p) {
  const std::string& name = p.get_string("type");
  if (parallel::size() > 1 && !r.solvers.get(name).distributed)
    p.fail("type", "solver '" + name + "' solves on one process; a distributed run (mpirun -n " +
                       std::to_string(parallel::size()) + ") needs petsc-cg-gamg, petsc-gmres-hypre, petsc or auto");
  // The entry's factory with the section's own keys (ksp, rtol, ...), called per solve.
  return [factory = r.solvers.get(name).factory, p](const MatrixTraits& traits) { return factory(traits, p); };
}

SolverOptions read_solver(const Registries& r, const Parameters& p) {
  SolverOptions s;
  s.solver = p.get_string("type");
  s.make = read_solver_maker(r, p);
  s.n_threads = p.get_int_as<int>("threads");
  s.enriched_preconditioner = p.get_bool("enriched_preconditioner");
  s.condition_estimate = p.get_bool("condition_estimate");
  return s;
}

BcOptions read_bc(const Registries& r, const Parameters& p) {
  BcOptions bc;
  bc.method = p.get_string("method");
  if (parallel::size() > 1 && !r.bc_methods.get(bc.method).distributed)
    p.fail("method", "essential-BC method '" + bc.method + "' runs on one process only (mpirun -n " +
                         std::to_string(parallel::size()) + "); use direct, transformation, penalty or nitsche");
  bc.factory = r.bc_methods.get(bc.method).factory;
  bc.penalty_factor = p.get_double("penalty_factor");
  bc.nitsche_factor = p.get_double("nitsche_factor");
  bc.quadrature_degree = p.get_int_as<int>("quadrature_degree");
  return bc;
}

}  // namespace xefg
