//                          xefg app: ring-compression
// Sample run:   xefg run apps/forging/ring-compression.toml --out out/ring
// Description:  The ring-compression test of friction calibration (Male & Cockcroft 1964): a
//               6 : 3 : 2 ring (outer diameter : inner diameter : height) pressed between flat
//               platens with Coulomb friction μ; the inner diameter grows for low friction and
//               shrinks for high friction. Axisymmetric upper half r ∈ [R_i, R_o], z ∈ [0, H/2],
//               u_z = 0 on the mid-plane; the platen touches the top face and the walls (which
//               fold onto it) through penalty contact with friction. force.csv's min_radius is
//               the smallest inner radius (at the mid-plane once the inner wall bulges inwards).
#include "adaptivity/remesh/forming_remesh.hpp"
#include "apps/forging/forming_scene.hpp"
#include "apps/register_apps.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/forming_run.hpp"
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
  add_forming_sections(s, r, 16, 10);
  r.apps.add("ring-compression", "ring compression with friction (friction calibration), finite-strain J2",
             std::move(s), [&r](const Parameters& p, const RunContext& c) {
               const Parameters& g = p.section("geometry");
               const double Ro = 0.5 * g.get_double("outer_diameter"), Ri = 0.5 * g.get_double("inner_diameter");
               if (!(Ri < Ro)) g.fail("inner_diameter", "must be smaller than outer_diameter");
               const double H = 0.5 * g.get_double("height"), stroke = g.get_double("reduction") * H;
               FormingSpec spec;
               read_forming_sections(r, p, c, spec);
               const Mesh<2> mesh = forming_mesh(p, spec, Vec<2>(Ri, 0.0), Vec<2>(Ro - Ri, H));
               ComponentMask<2> z_only;
               z_only.on = {false, true};
               spec.motions = {{"ymin", z_only, [](const Vec<2>&, double) { return Vec<2>::Zero(); }}};
               spec.motion_names = {"mid_plane"};
               const double h = (Ro - Ri) / static_cast<double>(p.section("mesh").get_int("nr"));
               auto platen = std::make_shared<PlaneTool<2>>("platen", Vec<2>(0.0, H), Vec<2>(0.0, -1.0),
                                                            [stroke](double t) { return Vec<2>(0.0, -stroke * t); });
               spec.tools.push_back({platen,
                                     {"ymax", "xmin", "xmax"},
                                     g.get_double("penalty_factor") * spec.elastic.youngs_modulus / h,
                                     g.get_double("friction")});
               spec.press_parts = {"platen"};
               spec.stroke = [stroke](double t) { return stroke * t; };
               for (const double fraction : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
                 if (fraction * H <= stroke * (1 + 1e-12)) spec.report_strokes.push_back(fraction * H);
               spec.probes = {{"inner_mid_plane", Vec<2>(Ri, 0.0)}};
               nlohmann::json summary = run_forming(mesh, spec, c.out_dir, rediscretise_deformed_body);
               summary["inner_diameter_change"] = summary["min_radius"].get<double>() / Ri - 1.0;
               return summary;
             });
}

}  // namespace xefg::apps
