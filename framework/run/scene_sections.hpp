// Scene sections shared by the elasticity apps, built-in and plugins alike (installed with the
// framework), so every app reads material, method, bc, solver and output keys the same way and
// documents them once.
#pragma once

#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

Schema material_schema(double default_E, double default_nu);
Schema bc_schema(const Registries& r);
/// The [solver] selector section: `type` names a registered solver (default "auto"), whose own
/// keys (its Schema: rtol, ksp, ... for PETSc) join the keys every solver shares (threads,
/// enriched_preconditioner, condition_estimate).
/// Whether a [solver] section also takes the keys every elasticity solve reads (threads,
/// enriched_preconditioner, condition_estimate), or only the registry entry's own.
enum class SolverKeys { with_shared, entry_only };
void add_solver_section(Schema& s, const Registries& r, std::string description,
                        SolverKeys keys = SolverKeys::with_shared);
Schema output_schema();
/// Adds the [bc], [solver] and [output] sections every elasticity app shares.
void add_run_sections(Schema& s, const Registries& r);
/// Adds the method selector section ([method] type = "fem-q4", ...); dim 2 or 3 offers only
/// the methods with a form in that dimension, 0 every method.
void add_method_section(Schema& s, const Registries& r, const std::string& default_method, int dim = 0);
/// The sections a thin structure's scene opens with (the plate and shell apps): [geometry] (the
/// 2D domain: the plate or the shell's parameter domain), [material] (isotropic), the required
/// cross-section [<section>] with its thickness t > 0 [m], [method] (2D, EFG quadratic
/// by default: C1 shape functions with second derivatives) and [solver] type (the direct solve
/// of the saddle point: cholmod, umfpack or klu).
void add_thin_structure_sections(Schema& s, const Registries& r, const std::string& section,
                                 const std::string& thickness_description);
/// [[probe]]: named points of the 2D domain where the app reports `reports`.
void add_probe_array(Schema& s, const std::string& reports);
/// Whether the method (built with its default options) has a form in dimension dim.
bool method_has_dimension(const Registry<MethodFactory>::Entry& method, int dim);

IsotropicElastic read_material(const Parameters& p);
BcOptions read_bc(const Registries& r, const Parameters& p);
/// The selected method of a [method] section, built by its registered factory.
MethodInfo read_method(const Registries& r, const Parameters& method_section);
/// The [solver] section (type, threads), with the registered solver's factory bound to the
/// section's keys.
SolverOptions read_solver(const Registries& r, const Parameters& solver_section);
/// The selected solver registry entry's factory with its section's own keys (a distributed run
/// refuses an entry that is not `distributed`).
SolverMaker read_solver_maker(const Registries& r, const Parameters& solver_section);

}  // namespace xefg
