//                          xefg app: plate
// Sample runs:  xefg run apps/plate/square-simply-supported.toml --out out/plate-ss
//               xefg run apps/plate/circle-clamped.toml --out out/plate-circle
// Description:  A thin (Kirchhoff) plate from the scene: the geometry of any 2D scene (box,
//               polygon with arcs, Gmsh), EFG with a quadratic basis (C¹: the plate's second
//               derivatives need no special element; Krysl & Belytschko 1995), clamped and simply
//               supported edges by Lagrange multipliers (framework/run/plate_run.hpp), free edges
//               by default; a distributed load q(x, y), rectangular patch loads and point loads.
//               Reports the deflection and moments at probes, the largest nodal deflection, the
//               edge reactions against the load, the strain energy and, with an exact w, the
//               L2 error. Writes plate.vtu (deflection and moments at the nodes).
#include <array>
#include <cmath>
#include <filesystem>

#include "apps/register_apps.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/field/field_output.hpp"
#include "framework/geometry/scene_geometry.hpp"
#include "framework/io/scene_expressions.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/mesh/reference_element.hpp"
#include "framework/run/plate_run.hpp"
#include "framework/run/scene_sections.hpp"
#include "framework/run/solid_scene.hpp"

namespace xefg::apps {
namespace {

Schema plate_schema(const Registries& r) {
  Schema s("a thin (Kirchhoff) plate: the deflection w under transverse loads, on a C1 approximation (EFG, quadratic)");
  add_thin_structure_sections(s, r, "plate", "plate thickness t (D = E t^3 / (12 (1 - nu^2)))");
  Schema support("an edge with essential conditions (edges not listed are free)");
  support.required_string("boundary", "boundary name");
  support.required_string("type", "clamped: w and dw/dn given; simply_supported: w given")
      .choices({"clamped", "simply_supported"});
  support.add_string("w", "0", "prescribed deflection (number or expression of x, y) [m]").expression();
  support.add_string("slope", "0", "prescribed normal slope dw/dn, outward normal (clamped only) [1]").expression();
  s.add_table_array("support", support, "supported edges (w by Lagrange multipliers on the edge facets)");
  s.add_selector_section("bc", "slope", r.slope_conditions.alternatives(),
                         "how the clamped edges' slope is imposed (w always by multipliers): a slope condition "
                         "(xefg list) by name, its keys follow")
      .default_selection("nitsche");
  Schema load("distributed transverse load");
  load.add_string("q", "0", "load per unit area along w (number or expression of x, y) [Pa]").expression();
  s.add_section("load", load, "distributed load");
  Schema patch(
      "a uniform load on the rectangle [min, max] (integrated by the domain rule: exact when the "
      "rectangle's sides follow cell edges)");
  patch.required_list("min", "lower corner", "m").length(2);
  patch.required_list("max", "upper corner", "m").length(2);
  patch.required_double("q", "load per unit area along w", "Pa");
  s.add_table_array("patch_load", patch, "patch loads");
  Schema point("a concentrated transverse force");
  point.required_list("at", "the point", "m").length(2);
  point.required_double("force", "force along w", "N");
  s.add_table_array("point_load", point, "point loads");
  add_probe_array(s, "w and the moments are");
  Schema exact("the exact deflection, for the L2 error (and its second derivatives, for the energy error)");
  exact.required_string("w", "exact w (expression of x, y) [m]").expression();
  exact.optional_string_list("hessian", "exact [w_xx, w_yy, w_xy] (expressions of x, y) [1/m]")
      .length_range(3, 3)
      .expression();
  s.add_section("exact", exact, "exact solution").optional();
  Schema output("what the run writes besides summary.json");
  output.add_bool("vtk", true, "write plate.vtu (deflection and moments at the nodes)");
  output.add_int("boundary_degree", 6, "Gauss degree of the multiplier integrals on the supported edges").range(1, 20);
  s.add_section("output", output, "output");
  return s;
}

// An edge's length from its facets; a support on a boundary of zero length is refused at its key.
double boundary_length(const Mesh<2>& mesh, const std::string& name) {
  double length = 0.0;
  for (const BoundaryFacet& f : mesh.boundary(name)) {
    const auto cell = mesh.cell_nodes(f.cell);
    const auto local = face_nodes(mesh.cell_type, f.face);
    const Vec<2> a = mesh.nodes[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[0])])];
    const Vec<2> b = mesh.nodes[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[1])])];
    length += (b - a).norm();
  }
  return length;
}

PlateSpec read_plate_spec(const Registries& r, const Parameters& p, const Mesh<2>& mesh) {
  PlateSpec spec;
  const IsotropicElastic material = read_material(p.section("material"));
  spec.section = {material.youngs_modulus, material.poisson_ratio, p.section("plate").get_double("thickness")};
  for (const Parameters& t : p.table_array("support")) {
    const std::string& boundary = known_boundary<2>(t, mesh);
    if (!(boundary_length(mesh, boundary) > 0.0))
      t.fail("boundary", "boundary '" + boundary + "' has zero length: a support needs an edge of positive length");
    PlateEdge edge;
    edge.boundary = boundary;
    edge.clamped = t.get_string("type") == "clamped";
    if (!edge.clamped && t.get_string("slope") != "0")
      t.fail("slope", "a slope is prescribed on clamped edges only; this edge is simply_supported");
    const Expression w = expression_of(t, "w"), slope = expression_of(t, "slope");
    edge.deflection = [w](const Vec<2>& x) { return w.at<2>(x); };
    edge.slope = [slope](const Vec<2>& x) { return slope.at<2>(x); };
    spec.edges.push_back(std::move(edge));
  }
  const Expression q = expression_of(p.section("load"), "q");
  struct Patch {
    Vec<2> lo, hi;
    double q;
  };
  std::vector<Patch> patches;
  for (const Parameters& t : p.table_array("patch_load")) {
    const Vec<2> lo = scene_vector<2>(t, "min"), hi = scene_vector<2>(t, "max");
    if (!(hi.array() > lo.array()).all()) t.fail("max", "the patch's max must exceed its min in x and y");
    patches.push_back({lo, hi, t.get_double("q")});
  }
  spec.pressure = [q, patches](const Vec<2>& x) {
    double v = q.at<2>(x);
    for (const Patch& s : patches)
      if ((x.array() >= s.lo.array()).all() && (x.array() <= s.hi.array()).all()) v += s.q;
    return v;
  };
  for (const Parameters& t : p.table_array("point_load"))
    spec.point_loads.push_back({scene_vector<2>(t, "at"), t.get_double("force")});
  spec.boundary_degree = p.section("output").get_int_as<int>("boundary_degree");
  spec.solver = read_solver_maker(r, p.section("solver"));
  const Parameters& bc = p.section("bc");
  spec.slope = r.slope_conditions.get(bc.selected()).factory;
  if (spec.slope == SlopeCondition::Nitsche) spec.nitsche_factor = bc.get_double("nitsche_factor");
  return spec;
}

// plate.vtu: the mesh with w and (M_x, M_y, M_xy) at its nodes.
void write_plate_vtu(const std::filesystem::path& file, const Mesh<2>& mesh, const PlateRun& run) {
  VtkGrid grid = mesh_grid(mesh);
  VtkDataArray w{"deflection", 1, {}}, m{"moments", 3, {}};
  w.values.reserve(mesh.nodes.size());
  m.values.reserve(3 * mesh.nodes.size());
  for (const Vec<2>& x : mesh.nodes) {
    w.values.push_back(run.deflection(x));
    const Eigen::Vector3d mx = run.moments(x);
    m.values.insert(m.values.end(), {mx[0], mx[1], mx[2]});
  }
  grid.point_data.push_back(std::move(w));
  grid.point_data.push_back(std::move(m));
  write_vtu(file, grid);
}

nlohmann::json run_plate(const Registries& r, const Parameters& p, const RunContext& context) {
  const Stopwatch clock;  // the run's whole time (the studies' cost axis)
  const SolidMesh<2> meshed = read_solid_mesh<2>(r, p, context);
  if (meshed.method.order < 2)
    p.section("method").fail(meshed.method.name == "efg" ? "basis_order" : "type",
                             "a Kirchhoff plate needs C1 shape functions reproducing quadratics (second "
                             "derivatives): efg with basis_order = 2");
  const Mesh<2>& mesh = meshed.mesh;
  if (!meshed.method.make_2d || !meshed.method.make_scheme_2d)
    p.section("method").fail("type", "the method has no 2D form");
  const auto approximation = meshed.method.make_2d(mesh);
  if (!approximation->provides_hessians())
    p.section("method").fail("type", "the method '" + meshed.method.name +
                                         "' has no second derivatives; a Kirchhoff plate needs efg, basis_order = 2");
  const auto scheme = meshed.method.make_scheme_2d(mesh);
  if (p.table_array("support").empty())
    p.fail("support", "no [[support]]: the plate would float (a rigid w = a + b x + c y costs no energy)");
  PlateSpec spec = read_plate_spec(r, p, mesh);
  const PlateRun run(mesh, *approximation, *scheme, std::move(spec));
  nlohmann::json summary = run.summary();
  summary["method"] = meshed.method.name;
  summary["method_options"] = meshed.method.options;
  summary["geometry"] = p.section("geometry").selected();
  summary["nodes"] = mesh.nodes.size();
  summary["timings"]["mesh_s"] = meshed.seconds;
  double largest = 0.0;
  for (const Vec<2>& x : mesh.nodes) largest = std::max(largest, std::abs(run.deflection(x)));
  summary["max_abs_deflection"] = largest;
  for (const Parameters& t : p.table_array("probe")) {
    const Vec<2> x = scene_vector<2>(t, "at");
    const Eigen::Vector3d m = run.moments(x);
    summary["probes"][t.get_string("name")] = {{"w", run.deflection(x)}, {"moments", {m[0], m[1], m[2]}}};
  }
  if (p.has("exact")) {
    const Parameters& exact = p.section("exact");
    const Expression w = expression_of(exact, "w");
    const bool second = exact.has("hessian");
    // [w_xx, w_yy] and [w_xy] as two entries of the three-entry list.
    const VectorExpression<2> diagonal = second ? vector_expression<2>(exact, "hessian", 0, 3) : VectorExpression<2>{};
    const VectorExpression<2> off = second ? vector_expression<2>(exact, "hessian", 1, 3) : VectorExpression<2>{};
    const PlateErrors e = run.errors({[w](const Vec<2>& x) { return w.at<2>(x); },
                                      [&diagonal, &off, second](const Vec<2>& x) {
                                        Mat<2> out = Mat<2>::Zero();
                                        if (second) {
                                          const Vec<2> d = diagonal.at(x), o = off.at(x);
                                          out << d[0], o[1], o[1], d[1];
                                        }
                                        return out;
                                      }});
    summary["l2_error"] = e.l2;
    summary["l2_relative_error"] = e.l2_relative;
    if (second) {
      summary["energy_error"] = e.energy;
      summary["energy_relative_error"] = e.energy_relative;
    }
  }
  if (p.section("output").get_bool("vtk")) write_plate_vtu(context.out_dir / "plate.vtu", mesh, run);
  summary["timings"]["total_s"] = clock.elapsed();
  add_mesh_names(mesh, summary);
  return summary;
}

}  // namespace

void register_plate(Registries& r) {
  r.apps.add("plate",
             "a thin (Kirchhoff) plate: EFG deflection under transverse loads, clamped / simply "
             "supported / free edges",
             plate_schema(r), [&r](const Parameters& p, const RunContext& c) { return run_plate(r, p, c); });
}

}  // namespace xefg::apps
