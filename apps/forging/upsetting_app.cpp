//                          xefg app: upsetting
// Sample run:   xefg run apps/forging/upsetting-tied.toml --out out/upsetting
// Description:  Upsetting of a cylindrical billet between rigid, perfectly sticking platens
//               (the reference case of ../shared/references/forging.md): the axisymmetric upper
//               half r ∈ [0, R], z ∈ [0, H/2] with u_z = 0 on the mid-plane and u_r = 0 on the
//               axis; the top face is tied to the platen (u_r = 0, u_z = −d). platen = "fold"
//               adds frictionless penalty contact of the side wall with the platen plane, so
//               the wall folds onto the die as in the physical test. Finite-strain J2 with
//               linear hardening; the force is that of the full 360° billet.
#include "adaptivity/remesh/forming_remesh.hpp"
#include "apps/forging/forming_scene.hpp"
#include "apps/register_apps.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/forming_run.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_upsetting(Registries& r) {
  Schema s("cylindrical billet upsetting between sticking platens (axisymmetric half section)");
  Schema g("billet and stroke");
  g.add_double("radius", 10.0, "billet radius R", "mm").positive();
  g.add_double("half_height", 15.0, "half of the billet height (the modelled upper half)", "mm").positive();
  g.add_double("reduction", 0.5, "height reduction at the end of the stroke").range_exclusive(0.0, 0.95);
  g.add_string("platen", "tied", "tied: top face tied to the platen only; fold: plus side-wall contact")
      .choices({"tied", "fold"});
  g.add_double("penalty_factor", 100.0, "contact penalty eps = factor * E / h (h: radial cell size)").positive();
  s.add_section("geometry", g, "geometry and process");
  add_forming_sections(s, r, 20, 30);
  r.apps.add(
      "upsetting", "cylindrical billet upsetting, finite-strain J2 (axisymmetric)", std::move(s),
      [&r](const Parameters& p, const RunContext& c) {
        const Parameters& g = p.section("geometry");
        const double R = g.get_double("radius"), H = g.get_double("half_height");
        const double stroke = g.get_double("reduction") * H;
        FormingSpec spec;
        read_forming_sections(r, p, c, spec);
        const Mesh<2> mesh = forming_mesh(p, spec, Vec<2>::Zero(), Vec<2>(R, H));
        ComponentMask<2> r_only, z_only;
        r_only.on = {true, false}, z_only.on = {false, true};
        spec.motions = {
            {"ymax", ComponentMask<2>::all(), [stroke](const Vec<2>&, double t) { return Vec<2>(0.0, -stroke * t); }},
            {"xmin", r_only, {}},
            {"ymin", z_only, {}}};
        spec.motions[1].value = spec.motions[2].value = [](const Vec<2>&, double) { return Vec<2>::Zero(); };
        spec.motion_names = {"top", "axis", "mid_plane"};
        spec.press_parts = {"top", "platen"};
        if (g.get_string("platen") == "fold") {
          const double h = R / static_cast<double>(p.section("mesh").get_int("nr"));
          auto platen = std::make_shared<PlaneTool<2>>("platen", Vec<2>(0.0, H), Vec<2>(0.0, -1.0),
                                                       [stroke](double t) { return Vec<2>(0.0, -stroke * t); });
          spec.tools.push_back({platen, {"xmax"}, g.get_double("penalty_factor") * spec.elastic.youngs_modulus / h});
        }
        spec.stroke = [stroke](double t) { return stroke * t; };
        for (const double fraction : {0.025, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7})
          if (fraction * H <= stroke * (1 + 1e-12)) spec.report_strokes.push_back(fraction * H);
        spec.probes = {{"centre", Vec<2>(0.0, 0.0)}, {"outer_equator", Vec<2>(R, 0.0)}};
        nlohmann::json summary = run_forming(mesh, spec, c.out_dir, rediscretise_deformed_body);
        summary["reduction_reached"] = summary["stroke_reached"].get<double>() / H;
        return summary;
      });
}

}  // namespace xefg::apps
