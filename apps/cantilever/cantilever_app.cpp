//                          xefg app: cantilever
// Sample runs:  xefg run apps/cantilever/fem-q4.toml --out out/cantilever-q4
//               xefg run apps/cantilever/fem-q9.toml --out out/q9 --set mesh.nx=32 --set mesh.ny=8
//               xefg study apps/cantilever/study.toml --out out/cantilever-study
// Description:  Timoshenko cantilever with parabolic end shear (Belytschko, Lu & Gu 1994;
//               reference values in shared/references/elasticity.md). Exact displacements at
//               x = 0, exact traction at x = L. Reports L2 and energy errors, the strain energy
//               and the seed paper's Fig. 5 quantity, tip deflection computed / exact.
#include <memory>

#include "apps/cantilever/cantilever.hpp"
#include "apps/cantilever/cantilever_exact.hpp"
#include "apps/register_apps.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {
namespace {

Schema cantilever_schema(const Registries& r) {
  Schema s("Timoshenko cantilever with end shear");
  s.add_string("model", "plane_stress", "2D elastic model").choices({"plane_stress", "plane_strain"});
  Schema geometry("beam geometry (unit thickness)");
  geometry.add_double("length", 48.0, "beam length L", "m").positive();
  geometry.add_double("depth", 12.0, "beam depth D", "m").positive();
  s.add_section("geometry", geometry, "beam geometry");
  s.add_section("material", material_schema(3.0e7, 0.3), "material");
  Schema load("end load");
  load.add_double("P", 1000.0, "resultant of the parabolic end shear", "N");
  s.add_section("load", load, "end load");
  add_method_section(s, r, "fem-q4", 2);
  Schema mesh("structured discretisation of the beam");
  mesh.add_int("nx", 16, "cells along the length").range(1, 100000);
  mesh.add_int("ny", 4, "cells across the depth").range(1, 100000);
  mesh.add_double("perturbation", 0.0, "random interior node shift / spacing (Fig. 6 distortion)", "1")
      .range_exclusive_max(0.0, 0.5);
  mesh.add_int("seed", 1, "random seed of the perturbation").at_least(0);
  mesh.add_int("error_gauss_points", 5, "Gauss points per direction for the error norms").range(1, 12);
  s.add_section("mesh", mesh, "discretisation");
  add_run_sections(s, r);
  return s;
}

nlohmann::json run_cantilever_scene(const Registries& r, const Parameters& p, const RunContext& context) {
  CantileverOptions o;
  o.model = parse_elastic_model(p.get_string("model"));
  o.geometry.length = p.section("geometry").get_double("length");
  o.geometry.depth = p.section("geometry").get_double("depth");
  o.geometry.load = p.section("load").get_double("P");
  o.material = read_material(p.section("material"));
  const Parameters& method = p.section("method");
  o.method = method.selected();
  o.method_info = read_method(r, method);
  const Parameters& mesh = p.section("mesh");
  o.nx = mesh.get_int_as<int>("nx");
  o.ny = mesh.get_int_as<int>("ny");
  o.perturbation = mesh.get_double("perturbation");
  o.seed = mesh.get_int_as<unsigned>("seed");
  o.error_gauss_points = mesh.get_int_as<int>("error_gauss_points");
  o.bc = read_bc(r, p.section("bc"));
  o.solver = read_solver(r, p.section("solver"));
  const bool vtk = p.section("output").get_bool("vtk");
  return run_cantilever(o, vtk ? context.out_dir : std::filesystem::path{}).summary;
}

}  // namespace

void register_cantilever(Registries& r) {
  // The same closed form for solid scenes: [exact] type = "timoshenko-cantilever".
  Schema e("Timoshenko cantilever with a parabolic end shear, x in [0, L], y in [-D/2, D/2] (cantilever_exact.hpp)");
  e.add_double("length", 48.0, "beam length L", "m").positive();
  e.add_double("depth", 12.0, "beam depth D", "m").positive();
  e.add_double("load", 1000.0, "end shear resultant P", "N");
  r.exact_solutions.add(
      "timoshenko-cantilever", "Timoshenko & Goodier's cantilever under end shear (compiled)", std::move(e),
      ExactSolutionFactory{
          [](const Parameters& p, const IsotropicElastic& m, ElasticModel model) {
            const CantileverGeometry g{p.get_double("length"), p.get_double("depth"), p.get_double("load")};
            const auto exact = std::make_shared<const CantileverExact>(g, m, model);
            return ExactSolution<2>{[exact](const Vec<2>& x) { return exact->displacement(x); },
                                    [exact](const Vec<2>& x) { return exact->gradient(x); }};
          },
          nullptr});
  // The schema's method selector reads r.methods lazily, so methods added later (plugins,
  // meshfree modules) are selectable too.
  r.apps.add("cantilever", "Timoshenko cantilever with end shear (exact solution)", cantilever_schema(r),
             [&r](const Parameters& p, const RunContext& c) { return run_cantilever_scene(r, p, c); });
}

}  // namespace xefg::apps
