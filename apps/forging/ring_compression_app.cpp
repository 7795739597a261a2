//                          xefg app: ring-compression
// Sample run:   xefg run apps/forging/ring-compression.toml --out out/ring
// Description:  The ring-compression test of friction calibration (Male & Cockcroft 1964): a
//               6 : 3 : 2 ring (outer diameter : inner diameter : height) pressed between flat
//               platens with Coulomb friction μ; the inner diameter grows for low friction and
//               shrinks for high friction. Axisymmetric upper half r ∈ [R_i, R_o], z ∈ [0, H/2],
//               u_z = 0 on the mid-plane; the platen touches the top face and the walls (which
//               fold onto it) through penalty contact with friction. force.csv's min_radius is
//               the smallest inner radius (at the mid-plane once the inner wall bulges inwards).
#include "apps/forging/forming_run.hpp"
#include "apps/forging/forming_scene.hpp"
#include "apps/register_apps.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_ring_compression(Registries& r) {
  Schema s("ring compression between flat platens with Coulomb friction (axisymmetric half section)");
  Schema g("ring and stroke");
  g.add_double("outer_diameter", 60.0, "outer diameter", "mm").positive();
  g.add_double("inner_diameter", 30.0, "inner diameter (< outer)", "mm").positive();
  g.add_double("height", 20.0, "ring height (the modelled upper half is half of it)", "mm").positive();
  g.add_double("reduction", 0.4, "height reduction at the end of the stroke").range_exclusive(0.0, 0.9);
  g.add_double("friction", 0.0, "Coulomb friction coefficient mu between ring and platen").non_negative();
  g.add_double("penalty_factor", 100.0, "contact penalty eps = factor * E / h (h: radial cell size)").positive();
  s.add_section("geometry", g, "geometry and process");
  s.add_section("material", finite_strain_material_schema(200e3, 0.3, 700.0, 300.0), "material");
  add_method_section(s, r, "fem-q4", 2);
  Schema mesh("structured (r, z) mesh or node grid");
  mesh.add_int("nr", 16, "cells across the wall").range(1, 100000);
  mesh.add_int("nz", 10, "cells along the half height").range(1, 100000);
  s.add_section("mesh", mesh, "discretisation");
  s.add_section("steps", load_stepping_schema(0.02), "load stepping");
  s.add_section("remap", remap_schema(0.5), "R-adaptivity (off by default)");
  add_forming_run_sections(s, r);
  r.apps.add("ring-compression", "ring compression with friction (friction calibration), finite-strain J2",
             std::move(s), [&r](const Parameters& p, const RunContext& c) {
               const Parameters& g = p.section("geometry");
               const double Ro = 0.5 * g.get_double("outer_diameter"), Ri = 0.5 * g.get_double("inner_diameter");
               if (!(Ri < Ro)) g.fail("inner_diameter", "must be smaller than outer_diameter");
               const double H = 0.5 * g.get_double("height"), stroke = g.get_double("reduction") * H;
               FormingSpec spec;
               read_finite_strain_material(p.section("material"), spec);
               spec.method = read_method(r, p.section("method"));
               BoxSpec<2> box;
               box.origin = Vec<2>(Ri, 0.0);
               box.size = Vec<2>(Ro - Ri, H);
               box.divisions = {static_cast<int>(p.section("mesh").get_int("nr")),
                                static_cast<int>(p.section("mesh").get_int("nz"))};
               box.cell_type = spec.method.cell_type;
               const Mesh<2> mesh = structured_mesh(box);
               ComponentMask<2> z_only;
               z_only.on = {false, true};
               spec.motions = {{"ymin", z_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }}};
               spec.motion_names = {"mid_plane"};
               const double h = (Ro - Ri) / box.divisions[0];
               auto platen = std::make_shared<PlaneTool<2>>("platen", Vec<2>(0.0, H), Vec<2>(0.0, -1.0),
                                                            [stroke](double t) { return Vec<2>(0.0, -stroke * t); });
               spec.tools.push_back({platen,
                                     {"ymax", "xmin", "xmax"},
                                     g.get_double("penalty_factor") * spec.elastic.youngs_modulus / h,
                                     g.get_double("friction")});
               spec.press_parts = {"platen"};
               spec.stroke = [stroke](double t) { return stroke * t; };
               read_load_stepping(p.section("steps"), spec);
               read_remap(p.section("remap"), spec);
               spec.bc = read_bc(r, p.section("bc"));
               spec.solver = read_solver(r, p.section("solver"));
               for (const double fraction : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
                 if (fraction * H <= stroke * (1 + 1e-12)) spec.report_strokes.push_back(fraction * H);
               spec.probes = {{"inner_mid_plane", Vec<2>(Ri, 0.0)}};
               const Parameters& out = p.section("output");
               spec.vtk_every = out.get_bool("vtk") ? static_cast<int>(out.get_int("vtk_every")) : 0;
               spec.show_progress = c.show_progress;
               nlohmann::json summary = run_forming(mesh, spec, c.out_dir);
               summary["inner_diameter_change"] = summary["min_radius"].get<double>() / Ri - 1.0;
               return summary;
             });
}

}  // namespace xefg::apps
