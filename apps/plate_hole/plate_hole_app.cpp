//                          xefg app: plate-hole
// Sample runs:  xefg run apps/plate_hole/efg.toml --out out/kirsch-efg
//               xefg run apps/plate_hole/fem-t6.toml --out out/kirsch-t6
//               xefg run apps/plate_hole/fem-q9.toml --out out/kirsch-q9
//               xefg study apps/plate_hole/study.toml --out out/kirsch-study
// Description:  Kirsch plate with a circular hole, quarter model with symmetry conditions and
//               exact tractions (shared/references/elasticity.md); CGAL triangles or Coons
//               quadrilaterals (Q4/Q9) refined towards the hole; σ_xx(0, a) against 3σ₀ and
//               error norms against the exact field.
#include "apps/plate_hole/plate_hole.hpp"
#include "apps/register_apps.hpp"
#include "framework/run/scene_sections.hpp"

namespace xefg::apps {

void register_plate_hole(Registries& r) {
  Schema s("Kirsch plate with a hole, quarter model");
  s.add_string("model", "plane_stress", "2D elastic model").choices({"plane_stress", "plane_strain"});
  Schema g("geometry and load");
  g.add_double("radius", 1.0, "hole radius a", "m").positive();
  g.add_double("half_width", 5.0, "half width w of the plate (> a)", "m").positive();
  g.add_double("remote_stress", 1.0, "remote tension sigma_0 along x", "Pa");
  s.add_section("geometry", g, "geometry and load");
  s.add_section("material", material_schema(1.0e5, 0.3), "material");
  add_method_section(s, r, "efg", 2);
  Schema mesh("CGAL triangles (T3, T6, meshfree) or two Coons patches of quadrilaterals (Q4, Q9)");
  mesh.add_double("size", 0.5,
                  "max edge length far from the hole (quads: of the cells on x = w, y = w; radial size at r = w "
                  "about this)",
                  "m")
      .positive();
  mesh.add_double("hole_size_ratio", 0.25,
                  "edge length at the hole / size (quads: radial size at the hole, arc cells at most this; "
                  "radial grading 1 / ratio)",
                  "1")
      .range_exclusive_min(0.0, 1.0);
  mesh.add_int("error_degree", 8, "Gauss degree of the error norms").range(1, 20);
  s.add_section("mesh", mesh, "discretisation: CGAL triangles (T3, T6, meshfree) or Coons quadrilaterals (Q4, Q9)");
  add_run_sections(s, r);
  r.apps.add("plate-hole", "Kirsch plate with a circular hole (exact solution)", std::move(s),
             [&r](const Parameters& p, const RunContext& c) {
               PlateHoleOptions o;
               o.model = parse_elastic_model(p.get_string("model"));
               const Parameters& g = p.section("geometry");
               o.radius = g.get_double("radius");
               o.half_width = g.get_double("half_width");
               if (!(o.half_width > o.radius)) g.fail("half_width", "must exceed the radius");
               o.remote_stress = g.get_double("remote_stress");
               o.material = read_material(p.section("material"));
               const Parameters& m = p.section("method");
               o.method = read_method(r, m);
               o.mesh_size = p.section("mesh").get_double("size");
               o.hole_size_ratio = p.section("mesh").get_double("hole_size_ratio");
               o.error_degree = p.section("mesh").get_int_as<int>("error_degree");
               o.bc = read_bc(r, p.section("bc"));
               o.solver = read_solver(r, p.section("solver"));
               return run_plate_hole(o, p.section("output").get_bool("vtk") ? c.out_dir : std::filesystem::path{});
             });
}

}  // namespace xefg::apps
