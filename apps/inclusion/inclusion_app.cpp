//                          xefg app: inclusion
// Sample runs:  xefg run apps/inclusion/ridge.toml --out out/inclusion
//               xefg run apps/inclusion/ridge.toml --out out/inclusion-none --set enrichment=none
// Description:  A circular bimaterial inclusion under the exact radial field (Sukumar et al.
//               2001; Moës et al. 2003) on a T3 mesh that ignores the interface: the ridge
//               enrichment restores the optimal energy-norm rate (h), without it the rate is h^½.
#include "apps/inclusion/inclusion.hpp"
#include "apps/register_apps.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_inclusion(Registries& r) {
  Schema s("circular bimaterial inclusion, exact radial field imposed (X-FEM ridge enrichment)");
  s.add_string("enrichment", "ridge", "an enrichment family of the cut cells' nodes (registries.enrichments), or none")
      .choices_from([names = r.enrichments.names_function()] {
        std::vector<std::string> choices = names();
        choices.emplace_back("none");
        return choices;
      });
  Schema g("geometry");
  g.add_double("a", 0.4, "inclusion radius (< 1)", "m").range_exclusive(0.0, 1.0);
  g.add_double("b", 2.0, "radius of the disk whose exact field is imposed (> sqrt 2)", "m").greater_than(1.5);
  s.add_section("geometry", g, "inclusion and loading disk");
  s.add_section("inclusion", material_schema(1.0, 0.25), "inclusion material");
  s.add_section("matrix", material_schema(10.0, 0.3), "matrix material");
  Schema mesh("structured T3 mesh of ]-1, 1[^2");
  mesh.add_int("n", 21, "cells per side").range(2, 4000);
  mesh.add_int("error_gauss_points", 5, "Gauss points per direction for the error norms").range(1, 12);
  s.add_section("mesh", mesh, "discretisation");
  add_run_sections(s, r);
  r.apps.add("inclusion", "circular bimaterial inclusion, exact field: ridge enrichment vs none", std::move(s),
             [&r](const Parameters& p, const RunContext& c) {
               InclusionOptions o;
               o.enrichment = p.get_string("enrichment");
               if (o.enrichment != "none") o.kind = r.enrichments.get(o.enrichment).factory(p);
               o.a = p.section("geometry").get_double("a");
               o.b = p.section("geometry").get_double("b");
               o.inclusion = read_material(p.section("inclusion"));
               o.matrix = read_material(p.section("matrix"));
               o.n = p.section("mesh").get_int_as<int>("n");
               o.error_degree = 2 * p.section("mesh").get_int_as<int>("error_gauss_points") - 1;
               o.solver = read_solver(r, p.section("solver"));
               return run_inclusion(o, p.section("output").get_bool("vtk") ? c.out_dir : std::filesystem::path{});
             });
}

}  // namespace xefg::apps
