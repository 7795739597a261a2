//                          xefg app: wheel-forging
// Sample run:   xefg run apps/forging/wheel-forging.toml --out out/wheel
// Description:  An axisymmetric version of the seed's wheel forging (LS-DYNA, Figs. 10–11; the
//               seed gives the blank, the punch speed and the stroke but not the tools, so they
//               are stated here). A steel blank, 52.5 mm thick and 255 mm across, has its rim held
//               in the lower die's lock ring (outer face tied). A round-nosed punch, a flat nose
//               with a fillet, presses the hub 85 mm down through the die opening. The lower die
//               has an entry fillet that the disc bends over. The web between punch and rim is
//               stretched: its nodes thin out, and adaptive R restores the nodal density. Both
//               tools are frictionless polylines in penalty contact. The material is
//               rate-independent, so the punch speed only maps load time to physical time. The
//               summary gives the inertia ratio ½ρv² / σ_y0 that makes the quasi-static model
//               valid. The section is r ∈ [0, R], z ∈ [0, T], with u_r = 0 on the axis.
#include <algorithm>
#include <numbers>

#include "adaptivity/remesh/forming_remesh.hpp"
#include "apps/forging/forming_scene.hpp"
#include "apps/register_apps.hpp"
#include "framework/run/forming_run.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_wheel_forging(Registries& r) {
  Schema s("axisymmetric wheel forging: a round-nosed punch dishes a thick steel blank held at its rim");
  Schema g("blank, tools and process");
  g.add_double("blank_radius", 127.5, "blank radius R (the seed's blank is about 255 mm across)", "mm").positive();
  g.add_double("thickness", 52.5, "blank thickness T", "mm").positive();
  g.add_double("stroke", 85.0, "punch stroke", "mm").positive();
  g.add_double("punch_speed", 340.0, "punch speed (maps load time to physical time)", "mm/s").positive();
  g.add_double("punch_radius", 60.0, "punch radius (flat nose plus fillet)", "mm").positive();
  g.add_double("punch_fillet", 20.0, "punch nose fillet radius (< punch_radius)", "mm").positive();
  g.add_double("die_radius", 95.0, "lower die opening radius (< blank_radius - die_fillet)", "mm").positive();
  g.add_double("die_fillet", 15.0, "lower die entry fillet radius", "mm").positive();
  g.add_double("penalty_factor", 10.0, "contact penalty eps = factor * E / h (h: radial cell size)").positive();
  s.add_section("geometry", g, "geometry and process");
  add_forming_sections(s, r, 36, 15);
  r.apps.add(
      "wheel-forging", "axisymmetric wheel forging with rigid punch and die, finite-strain J2, adaptive R",
      std::move(s), [&r](const Parameters& p, const RunContext& c) {
        const Parameters& g = p.section("geometry");
        const double R = g.get_double("blank_radius"), T = g.get_double("thickness");
        const double stroke = g.get_double("stroke");
        const double Rp = g.get_double("punch_radius"), rp = g.get_double("punch_fillet");
        const double Rd = g.get_double("die_radius"), rd = g.get_double("die_fillet");
        if (!(rp < Rp)) g.fail("punch_fillet", "must be smaller than punch_radius");
        if (!(Rd + rd < R)) g.fail("die_radius", "die_radius + die_fillet must be smaller than blank_radius");
        if (!(Rp < Rd))
          g.fail("punch_radius", "the punch must pass through the die opening (punch_radius < die_radius)");
        constexpr double pi = std::numbers::pi;
        FormingSpec spec;
        read_forming_sections(r, p, c, spec);
        const Mesh<2> mesh = forming_mesh(p, spec, Vec<2>::Zero(), Vec<2>(R, T));
        // Punch: the tool is on the left walking from the axis outwards, so above its profile:
        // the flat nose, the fillet (a quarter circle, counter-clockwise) and the side.
        const std::vector<Vec<2>> punch{{-0.1 * R, T}, {Rp - rp, T}, {Rp, T + rp}, {Rp, T + 4.0 * (stroke + T)}};
        // Die: walking from outside inwards the tool is on the left, so below its profile: the
        // flat top, the entry fillet (counter-clockwise) and the opening's wall.
        const std::vector<Vec<2>> die{{2.0 * R, 0.0}, {Rd + rd, 0.0}, {Rd, -rd}, {Rd, -4.0 * (stroke + T)}};
        const std::vector<double> fillet{0.0, 0.5 * pi, 0.0};
        const double h = R / static_cast<double>(p.section("mesh").get_int("nr"));
        const double penalty = g.get_double("penalty_factor") * spec.elastic.youngs_modulus / h;
        spec.tools.push_back({std::make_shared<PolylineTool>(
                                  "punch", punch, [stroke](double t) { return Vec<2>(0.0, -stroke * t); }, fillet),
                              {"ymax"},
                              penalty});
        spec.tools.push_back({std::make_shared<PolylineTool>("die", die, ToolMotion<2>{}, fillet), {"ymin"}, penalty});
        ComponentMask<2> r_only;
        r_only.on = {true, false};
        spec.motions = {{"xmin", r_only, {}}, {"xmax", ComponentMask<2>::all(), {}}};
        spec.motions[0].value = spec.motions[1].value = [](const Vec<2>&, double) { return Vec<2>::Zero(); };
        spec.motion_names = {"axis", "rim"};
        spec.press_parts = {"punch"};
        spec.stroke = [stroke](double t) { return stroke * t; };
        spec.time_of_stroke = [stroke](double d) { return d / stroke; };
        for (const double d : {30.6, 47.6, 64.6, 81.6})  // the seed's Figs. 10–11
          if (d < stroke) spec.snapshot_strokes.push_back(d), spec.report_strokes.push_back(d);
        spec.report_strokes.push_back(stroke);
        spec.probes = {{"hub_centre", Vec<2>(0.0, 0.5 * T)}, {"web_mid", Vec<2>(0.5 * (Rp + Rd), 0.5 * T)}};
        const double v = g.get_double("punch_speed");
        if (!(spec.driving.options.seconds_per_load_time > 0.0))
          spec.driving.options.seconds_per_load_time = stroke / v;
        nlohmann::json summary = run_forming(mesh, spec, c.out_dir, rediscretise_deformed_body);
        summary["press_time_s"] = summary["stroke_reached"].get<double>() / v;
        const Parameters& m = p.section("material");  // ρv²/2 over σ_y0 (over E without a yield stress)
        const std::vector<std::string> keys = m.names();
        const double strength = std::ranges::find(keys, "yield_stress") != keys.end() ? m.get_double("yield_stress")
                                                                                      : spec.elastic.youngs_modulus;
        summary["inertia_ratio"] = 0.5 * spec.driving.options.density * v * v / strength;
        summary["initial_spacing"] = {{"radial", h},
                                      {"axial", T / static_cast<double>(p.section("mesh").get_int("nz"))}};
        return summary;
      });
}

}  // namespace xefg::apps
