#include "apps/plate_hole/plate_hole.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "apps/plate_hole/kirsch_exact.hpp"
#include "apps/plate_hole/quarter_plate_mesh.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/geometry/curved_polygon.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/run/elastic_run.hpp"

namespace xefg::apps {

namespace {

// Triangles (T3, T6, and the nodes and background cells of meshfree methods) by CGAL, with the
// size graded linearly in r from h_hole at the hole to h at r = w: the same geometry calls as
// apps/solid/kirsch.toml (a polygon with a quarter-circle arc, refined towards the centre).
Mesh<2> triangle_mesh(const PlateHoleOptions& o, double h, double h_hole) {
  const double a = o.radius, w = o.half_width;
  // Quarter domain, counter-clockwise: (a,0) → (w,0) → (w,w) → (0,w) → (0,a) → arc → (a,0).
  CurvedPolygon d;
  d.outer.start = Vec<2>(a, 0);
  d.outer.edges = {{Vec<2>(w, 0), "ymin", {}, false, 0},
                   {Vec<2>(w, w), "xmax", {}, false, 0},
                   {Vec<2>(0, w), "ymax", {}, false, 0},
                   {Vec<2>(0, a), "xmin", {}, false, 0},
                   {Vec<2>(a, 0), "hole", Vec<2>(0, 0), true, 4}};
  // h(r) = h_hole + (h − h_hole)(r − a)/(w − a), capped at h: a refinement towards the centre.
  const double growth = (h - h_hole) / (w - a);
  const std::vector<SizeRefinement> refine{{"", Vec<2>(0, 0), h_hole - growth * a, growth}};
  const PolygonDomain polygon = discretise(d, h, refine);
  PolygonMeshOptions mo;
  mo.max_edge_length = h;
  mo.quadratic = !o.method.mesh_free && o.method.cell_type == CellType::T6;
  mo.size_field = refinement_size_field(polygon, refine);
  Mesh<2> mesh = mesh_polygon(polygon, mo);
  snap_to_arcs(mesh, arc_projection(d));
  return mesh;
}

}  // namespace

nlohmann::json run_plate_hole(const PlateHoleOptions& o, const std::filesystem::path& out_dir) {
  Stopwatch clock;
  const double a = o.radius, w = o.half_width;
  if (!(w > a)) throw InputError("plate_hole: half_width must exceed the hole radius");
  const double h = o.mesh_size, h_hole = o.mesh_size * o.hole_size_ratio;
  // Quadrilateral FE methods get the structured quad mesh; everything else the CGAL triangles.
  const CellType cell = o.method.cell_type;
  const bool quads = !o.method.mesh_free && (cell == CellType::Q4 || cell == CellType::Q9);
  const bool triangles = o.method.mesh_free || cell == CellType::T3 || cell == CellType::T6;
  if (!quads && !triangles)
    throw InputError("plate_hole: method '" + o.method.name + "' needs " + std::string(cell_info(cell).name) +
                     " cells; use fem-t3, fem-t6, fem-q4, fem-q9 or a meshfree method");
  const Mesh<2> mesh = triangles ? triangle_mesh(o, h, h_hole)
                                 : quarter_plate_mesh(quarter_plate_spec(a, w, h, h_hole, o.method.cell_type));
  const KirschExact exact(a, o.remote_stress, o.material, o.model);
  ElasticRunSpec<2> spec;
  spec.mesh_seconds = clock.lap();
  spec.method = o.method;
  ElasticityProblem<2>& p = spec.problem;
  p.model = o.model;
  p.material = o.material;
  // Symmetry on x = 0 and y = 0; the exact Kirsch tractions on x = w and y = w.
  ComponentMask<2> ux, uy;
  ux.on = {true, false};
  uy.on = {false, true};
  p.dirichlet.push_back({"xmin", ux});
  p.dirichlet.push_back({"ymin", uy});
  for (const char* b : {"xmax", "ymax"})
    p.tractions.emplace_back(b, [&exact](const Vec<2>& x, const Vec<2>& n) { return exact.traction(x, n); });
  spec.bc = o.bc;
  spec.solver = o.solver;
  spec.exact = exact.as_exact_solution();
  spec.error_degree = o.error_degree;
  spec.probes = {{"hole_top", Vec<2>(0.0, a)}};
  if (!out_dir.empty()) spec.vtu = out_dir / "plate_hole.vtu";
  const ElasticRun<2> run(mesh, std::move(spec));
  const double sigma_top = run.stress(Vec<2>(0.0, a))[0];
  nlohmann::json summary = run.summary();
  summary["app"] = "plate-hole";
  summary["mesh"] = triangles ? "cgal-triangles" : "coons-quadrilaterals";
  summary["h"] = h;
  summary["sigma_xx_hole_top"] = sigma_top;
  summary["stress_concentration_ratio"] = sigma_top / (3.0 * o.remote_stress);
  return summary;
}

}  // namespace xefg::apps
