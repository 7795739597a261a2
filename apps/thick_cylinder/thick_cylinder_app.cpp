//                          xefg app: thick-cylinder
// Sample run:   xefg run apps/thick_cylinder/fem-q4.toml --out out/cylinder
// Description:  Lamé thick-walled cylinder under internal pressure as an axisymmetric (r, z)
//               section with u_z = 0 on both ends; radial displacement against the exact one.
#include "apps/register_apps.hpp"
#include "apps/thick_cylinder/thick_cylinder.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_thick_cylinder(Registries& r) {
  Schema s("Lame thick cylinder, axisymmetric");
  Schema g("cylinder section");
  g.add_double("inner_radius", 1.0, "inner radius a", "m").positive();
  g.add_double("outer_radius", 2.0, "outer radius b (> a)", "m").positive();
  g.add_double("height", 0.5, "modelled axial length", "m").positive();
  g.add_double("pressure", 100.0, "internal pressure p", "Pa");
  s.add_section("geometry", g, "geometry and load");
  s.add_section("material", material_schema(1000.0, 0.3), "material");
  add_method_section(s, r, "fem-q4", 2);
  Schema mesh("structured (r, z) mesh");
  mesh.add_int("nr", 16, "cells across the wall").range(1, 100000);
  mesh.add_int("nz", 4, "cells along the axis").range(1, 100000);
  s.add_section("mesh", mesh, "discretisation");
  add_run_sections(s, r);
  r.apps.add("thick-cylinder", "Lame thick cylinder under internal pressure (axisymmetric)", std::move(s),
             [&r](const Parameters& p, const RunContext& c) {
               ThickCylinderOptions o;
               const Parameters& g = p.section("geometry");
               o.inner_radius = g.get_double("inner_radius");
               o.outer_radius = g.get_double("outer_radius");
               if (!(o.outer_radius > o.inner_radius)) g.fail("outer_radius", "must be greater than inner_radius");
               o.height = g.get_double("height");
               o.pressure = g.get_double("pressure");
               o.material = read_material(p.section("material"));
               o.method = p.section("method").selected();
               o.method_info = read_method(r, p.section("method"));
               o.nr = p.section("mesh").get_int_as<int>("nr");
               o.nz = p.section("mesh").get_int_as<int>("nz");
               o.bc = read_bc(r, p.section("bc"));
               o.solver = read_solver(r, p.section("solver"));
               return run_thick_cylinder(o, p.section("output").get_bool("vtk") ? c.out_dir : std::filesystem::path{});
             });
}

}  // namespace xefg::apps
