#include "apps/forging/forming_scene.hpp"

#include <cmath>
#include <sstream>

#include "framework/mesh/polygon_mesher.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/finite_strain_material_section.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

Schema load_stepping_schema(double max_step) {
  Schema s("load stepping (fractions of the total stroke) and Newton's method");
  s.add_double("initial_step", max_step, "first step").range_exclusive_min(0.0, 1.0).continuable();
  s.add_double("max_step", max_step, "largest step (steps grow by 1.5 after an easy step)")
      .range_exclusive_min(0.0, 1.0)
      .continuable();
  s.add_double("min_step", 1e-4, "smallest step before the run stops (after halving on failure)")
      .range_exclusive_min(0.0, 1.0)
      .continuable();
  s.add_int("max_iterations", 20, "Newton iterations per attempt").range(2, 200).continuable();
  s.add_double("tolerance", 1e-9, "relative residual ||r|| / ||f_int|| of a converged step")
      .range_exclusive(0.0, 1.0)
      .continuable();
  s.add_int("max_steps", 0, "stop after this many converged steps in all, leaving a checkpoint (0: to the end)")
      .non_negative()
      .continuable();
  s.add_string("volumetric", "f_bar", "locking remedy: f_bar (cell-mean dilatation) or none")
      .choices({"f_bar", "none"});
  return s;
}

void read_load_stepping(const Parameters& p, FormingSpec& spec) {
  spec.steps.initial_step = p.get_double("initial_step");
  spec.steps.max_step = p.get_double("max_step");
  spec.steps.min_step = p.get_double("min_step");
  if (spec.steps.min_step > spec.steps.initial_step) p.fail("min_step", "must not exceed initial_step");
  spec.newton.max_iterations = p.get_int_as<int>("max_iterations");
  spec.newton.tolerance = p.get_double("tolerance");
  spec.volumetric = parse_volumetric_treatment(p.get_string("volumetric"));
  spec.max_steps = p.get_int_as<int>("max_steps");
}

void read_forming_material(const Registries& r, const Parameters& m, FormingSpec& spec) {
  spec.material = read_finite_strain_material(r, m);
  spec.elastic = spec.material->small_strain_elastic();
}

void add_forming_run_sections(Schema& s, const Registries& r) {
  s.add_section("bc", bc_schema(r), "essential boundary conditions (direct for FE, transformation for EFG)");
  add_solver_section(s, r, "linear solver of each Newton correction");
  Schema o("what the run writes besides summary.json and force.csv");
  o.add_bool("vtk", true, "write the .pvd series of the deformed body");
  o.add_int("vtk_every", 10, "write a .vtu every n converged steps (and the first and last)").range(1, 1000000);
  o.add_int("checkpoint_every", 0,
            "write checkpoint.bin every n converged steps and at the end, for xefg run --restart DIR "
            "(0: only when a step fails or max_steps stops the run)")
      .non_negative();
  s.add_section("output", o, "output").continuable();
  Schema d("time integration: Newton load steps, or explicit dynamics with a lumped mass");
  d.add_string("driver", "implicit",
               "implicit: quasi-static Newton load steps; explicit: dynamics over the press's duration (one "
               "force.csv row every steps.max_step of the stroke)")
      .choices({"implicit", "explicit"});
  d.add_string("integrator", "leapfrog",
               "explicit integrator (explicit_integrators): the leapfrog (central differences), an ARKODE table or "
               "a plugin's")
      .choices_from(r.explicit_integrators.names_function());
  d.add_double("density", 7.85e-9, "mass density", "t/mm^3").positive();
  d.add_double("duration", 0.0,
               "physical time of the whole stroke (0: the app's own, stroke / punch speed, where it has one)", "s")
      .non_negative();
  d.add_double("mass_scaling", 1.0, "factor on the density (larger steps for slow processes)").positive();
  d.add_double("damping", 0.0, "mass-proportional damping alpha (force alpha M v)", "1/s").non_negative();
  d.add_double("safety", 0.9, "fraction of the stable step (Gershgorin bound of the highest frequency)")
      .range_exclusive_min(0.0, 1.0);
  d.add_int("stable_step_every", 50, "recompute the stable step every n steps").range(1, 1000000);
  d.add_double("rtol", 1e-4, "relative tolerance of the ARKODE tables (not the leapfrog)").range_exclusive(0.0, 1.0);
  s.add_section("dynamics", d, "time integration");
}

Schema remap_schema(double spacing) {
  Schema s("R-adaptivity: re-discretisation of the deformed body with the history carried over by MLS");
  s.add_int("every_steps", 0, "re-discretise every n converged steps (0: not by count)").range(0, 1000000);
  s.add_double("max_stretch", 0.0,
               "re-discretise when a point's principal stretch ratio since the last one exceeds this (0: off)")
      .non_negative();
  s.add_double("spacing", spacing, "target nodal spacing of the new node set", "mm").positive();
  s.add_int("max_remaps", 1000, "at most this many re-discretisations").range(0, 1000000);
  return s;
}

void read_remap(const Parameters& p, FormingSpec& spec) {
  spec.remap.every_steps = p.get_int_as<int>("every_steps");
  spec.remap.max_stretch = p.get_double("max_stretch");
  if (spec.remap.max_stretch > 0.0 && spec.remap.max_stretch <= 1.0)
    p.fail("max_stretch", "must exceed 1 (or be 0: off)");
  spec.remap.spacing = p.get_double("spacing");
  spec.remap.max_remaps = p.get_int_as<int>("max_remaps");
}

void add_forming_sections(Schema& s, const Registries& r, std::int64_t nr, std::int64_t nz) {
  add_finite_strain_material_section(s, r);
  add_method_section(s, r, "fem-q4", 2);
  Schema mesh("structured (r, z) mesh or node grid");
  mesh.add_int("nr", nr, "cells across the radius").range(1, 100000);
  mesh.add_int("nz", nz, "cells along the height of the modelled section").range(1, 100000);
  s.add_section("mesh", mesh, "discretisation");
  s.add_section("steps", load_stepping_schema(0.02), "load stepping");
  s.add_section("remap", remap_schema(0.5), "R-adaptivity (off by default)");
  add_forming_run_sections(s, r);
}

void read_forming_sections(const Registries& r, const Parameters& p, const RunContext& c, FormingSpec& spec) {
  read_forming_material(r, p.section("material"), spec);
  spec.method = read_method(r, p.section("method"));
  read_load_stepping(p.section("steps"), spec);
  read_remap(p.section("remap"), spec);
  spec.bc = read_bc(r, p.section("bc"));
  spec.solver = read_solver(r, p.section("solver"));
  const Parameters& out = p.section("output");
  spec.vtk_every = out.get_bool("vtk") ? out.get_int_as<int>("vtk_every") : 0;
  spec.show_progress = c.show_progress;
  spec.checkpoint_every = out.get_int_as<int>("checkpoint_every");
  spec.restart = c.restart;
  read_driving(r, p.section("dynamics"), spec);
  spec.driving.options.constraint_solver = spec.solver.make;  // explicit dynamics' constraint system
}

void read_driving(const Registries& r, const Parameters& d, FormingSpec& spec) {
  spec.driving.explicit_dynamics = d.get_string("driver") == "explicit";
  ExplicitDynamicsOptions& o = spec.driving.options;
  o.integrator.method = r.explicit_integrators.get(d.get_string("integrator")).factory;
  o.integrator.rtol = d.get_double("rtol");
  o.density = d.get_double("density");
  o.seconds_per_load_time = d.get_double("duration");  // 0: the app's own (checked by run_forming)
  o.mass_scaling = d.get_double("mass_scaling");
  o.damping = d.get_double("damping");
  o.safety = d.get_double("safety");
  o.stable_step_every = d.get_int_as<int>("stable_step_every");
  o.n_threads = spec.solver.n_threads;
}

void check_remap_spacing(const Parameters& remap, const FormingSpec& spec, const Vec<2>& size) {
  if (!spec.remap.active()) return;
  const double h = spec.remap.spacing;
  const double coarsest = remap_spacing_fraction * size.minCoeff();
  const std::size_t max_vertices = PolygonMeshOptions{}.max_vertices;
  const double vertices = polygon_mesh_min_vertices(size.prod(), h, 0);
  // The bound falls as 1/h^2: the finest spacing within the mesher's limit.
  const double finest = h * std::sqrt(vertices / static_cast<double>(max_vertices));
  if (h <= coarsest && vertices <= static_cast<double>(max_vertices)) return;
  std::ostringstream why;
  why.precision(6);
  why << "= " << h << " mm is outside [" << finest << ", " << coarsest << "] mm for this body (" << size[0] << " x "
      << size[1] << " mm): "
      << (h > coarsest
              ? "a re-discretisation needs at least " + std::to_string(static_cast<int>(1.0 / remap_spacing_fraction)) +
                    " spacings across the body's smallest side"
              : "the new mesh would need at least " + std::to_string(static_cast<long long>(vertices)) +
                    " vertices, more than the mesher's limit of " + std::to_string(max_vertices));
  remap.fail("spacing", why.str());
}

Mesh<2> forming_mesh(const Parameters& p, const FormingSpec& spec, const Vec<2>& origin, const Vec<2>& size) {
  check_remap_spacing(p.section("remap"), spec, size);
  BoxSpec<2> box;
  box.origin = origin;
  box.size = size;
  box.divisions = {p.section("mesh").get_int_as<int>("nr"), p.section("mesh").get_int_as<int>("nz")};
  box.cell_type = spec.method.cell_type;
  return structured_mesh(box);
}

}  // namespace xefg::apps
