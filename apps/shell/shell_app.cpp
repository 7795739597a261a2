//                          xefg app: shell
// Sample runs:  xefg run apps/shell/scordelis-lo.toml --out out/scordelis-lo
//               xefg run apps/shell/pinched-cylinder.toml --out out/pinched-cylinder
// Description:  A thin (Kirchhoff–Love) shell on a parametric surface (a cylinder, a sphere, a
//               plane) over a box or polygon of its parameters: EFG with a quadratic basis in the
//               parameter domain (C¹, no rotation dofs; Krysl & Belytschko 1996), three
//               displacement components, a load per unit area (self-weight) and point loads;
//               rigid diaphragms (fixed components) and symmetry planes on the parameter edges by
//               Lagrange multipliers (framework/run/shell_run.hpp). Reports the displacement
//               and its normal part at probes, the reactions and the strain energy; writes
//               shell.vtu (the surface with the displacement).
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "adaptivity/estimate/shell_recovery_estimator.hpp"
#include "adaptivity/mark/marker.hpp"
#include "adaptivity/refine/longest_edge_bisection.hpp"
#include "apps/register_apps.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/field/field_output.hpp"
#include "framework/geometry/scene_geometry.hpp"
#include "framework/io/scene_expressions.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/run/scene_sections.hpp"
#include "framework/run/shell_run.hpp"
#include "framework/run/solid_scene.hpp"

namespace xefg::apps {
namespace {

constexpr std::array<const char*, 3> axis_names{"x", "y", "z"};

Schema shell_schema(const Registries& r) {
  Schema s("a thin (Kirchhoff-Love) shell on a parametric surface, EFG (quadratic) in its parameter domain");
  s.add_selector_section("surface", "type", r.surfaces.alternatives(),
                         "the mid-surface X(xi) over the parameter domain [geometry]: a surface (xefg list) by "
                         "name (cylinder, sphere, plane, expression or a plugin's), its keys follow")
      .required();
  add_thin_structure_sections(s, r, "shell", "shell thickness t");
  Schema load("load per unit area of the surface (self-weight: [0, 0, -w])");
  load.add_string_list("surface", {"0", "0", "0"}, "force per unit area (expressions of the point x, y, z) [Pa]")
      .length_range(3, 3)
      .expression();
  s.add_section("load", load, "distributed load");
  Schema point("a concentrated force at a parameter point");
  point.required_list("at", "the parameter point xi", "m").length(2);
  point.required_list("force", "force components (x, y, z)", "N").length(3);
  s.add_table_array("point_load", point, "point loads");
  Schema support("fixed displacement components on a parameter edge (a rigid diaphragm: the two in its plane)");
  support.required_string("boundary", "boundary name of the parameter domain");
  support.required_string_list("fix", "components held at zero: x, y, z").length_range(1, 3);
  s.add_table_array("support", support, "supports");
  Schema point_support("fixed displacement components at one parameter point (a rigid motion no edge holds)");
  point_support.required_list("at", "the parameter point xi", "m").length(2);
  point_support.required_string_list("fix", "components held at zero: x, y, z").length_range(1, 3);
  s.add_table_array("point_support", point_support, "point supports");
  Schema symmetry("a symmetry plane through a parameter edge: the normal component and the rotation about the edge");
  symmetry.required_string("boundary", "boundary name of the parameter domain");
  symmetry.required_string("normal", "the plane's normal axis").choices({"x", "y", "z"});
  s.add_table_array("symmetry", symmetry, "symmetry edges");
  add_probe_array(s, "u is");
  Schema reference("a published displacement at a probe, for reference_error = |u - value| / |value| (studies)");
  reference.required_string("probe", "the probe's name");
  reference.required_string("component", "x, y, z, or normal (along the surface normal a3)")
      .choices({"x", "y", "z", "normal"});
  reference.required_double("value", "the reference value", "m");
  s.add_section("reference", reference, "reference value").optional();
  // [adaptivity] is selected by its marker (the markers registry: dorfler, maximum, a plugin's),
  // whose own keys (theta for both built-in ones) follow the loop's.
  Schema loop;
  loop.add_int("cycles", 0, "refinement cycles after the first solve (0: none)").range(0, 40);
  loop.add_double("target", 0.0, "stop when reference_error falls to this (0: run every cycle)", "1").non_negative();
  loop.add_int("gauss_points", 3, "Gauss points (degree 2n-1 on triangles) of the indicator's integrals").range(1, 8);
  s.add_selector_section("adaptivity", "marking", with_shared_keys(r.markers.alternatives(), std::move(loop)),
                         "adaptive H: node insertion where the recovery indicator is large (a polygon geometry); "
                         "marking names a marker (xefg list), whose keys the section also takes")
      .default_selection("dorfler");
  Schema output("what the run writes besides summary.json");
  output.add_bool("vtk", true, "write shell.vtu (the surface and its displacement)");
  output.add_int("boundary_degree", 6, "Gauss degree of the multiplier integrals on the edges").range(1, 20);
  s.add_section("output", output, "output");
  return s;
}

std::shared_ptr<const ParametricSurface> read_surface(const Registries& r, const Parameters& p) {
  auto surface = r.surfaces.get(p.selected()).factory(p);
  if (!surface) throw Error("the surface '" + p.selected() + "' (registry entry) built no surface");
  return surface;
}

int axis_of(const Parameters& t, const std::string& key, const std::string& name) {
  for (int k = 0; k < 3; ++k)
    if (name == axis_names[static_cast<std::size_t>(k)]) return k;
  t.fail(key, "'" + name + "' is not a component; use x, y or z");
}

ShellSpec read_shell_spec(const Registries& r, const Parameters& p, const Mesh<2>& mesh,
                          const std::shared_ptr<const ParametricSurface>& surface) {
  ShellSpec spec;
  const IsotropicElastic m = read_material(p.section("material"));
  spec.section = {m.youngs_modulus, m.poisson_ratio, p.section("shell").get_double("thickness")};
  const Parameters& load = p.section("load");
  const auto& components = load.get_string_list("surface");
  std::array<Expression, 3> f{Expression(0.0), Expression(0.0), Expression(0.0)};
  bool any = false;
  for (std::size_t k = 0; k < 3; ++k) {
    f[k] = Expression(components[k], load.where("surface") + "[" + std::to_string(k) + "]");
    any = any || components[k] != "0";
  }
  if (any)
    spec.surface_load = [f](const SurfacePoint& s) {
      const std::array<double, 3> x{s.x[0], s.x[1], s.x[2]};
      return Vec<3>(f[0](x), f[1](x), f[2](x));
    };
  for (const Parameters& t : p.table_array("point_load")) {
    const auto& force = t.get_list("force");
    spec.point_loads.push_back({scene_vector<2>(t, "at"), Vec<3>(force[0], force[1], force[2])});
  }
  const auto group = [&](const std::string& name) {
    spec.group_names.push_back(name);
    return static_cast<int>(spec.group_names.size()) - 1;
  };
  for (const Parameters& t : p.table_array("support")) {
    const std::string& boundary = known_boundary<2>(t, mesh);
    const int g = group(boundary);
    for (const std::string& c : t.get_string_list("fix")) {
      const int k = axis_of(t, "fix", c);
      spec.constraints.push_back({boundary, false, [k](const Vec<2>&) { return Vec<3>(Vec<3>::Unit(k)); }, {}, g});
    }
  }
  for (std::size_t i = 0; i < p.table_array("point_support").size(); ++i) {
    const Parameters& t = p.table_array("point_support")[i];
    const int g = group("point_support[" + std::to_string(i) + "]");
    for (const std::string& c : t.get_string_list("fix"))
      spec.point_constraints.push_back({scene_vector<2>(t, "at"), Vec<3>::Unit(axis_of(t, "fix", c)), 0.0, g});
  }
  for (const Parameters& t : p.table_array("symmetry")) {
    const std::string& boundary = known_boundary<2>(t, mesh);
    const int g = group(boundary + " (symmetry)");
    const int k = axis_of(t, "normal", t.get_string("normal"));
    spec.constraints.push_back({boundary, false, [k](const Vec<2>&) { return Vec<3>(Vec<3>::Unit(k)); }, {}, g});
    // The rotation about the edge: u,n · a₃ = 0.
    spec.constraints.push_back({boundary, true, [surface](const Vec<2>& xi) { return surface->at(xi).normal; }, {}, g});
  }
  spec.boundary_degree = p.section("output").get_int_as<int>("boundary_degree");
  spec.solver = read_solver_maker(r, p.section("solver"));
  return spec;
}

// shell.vtu: the parameter mesh mapped onto the surface, with u at its nodes.
void write_shell_vtu(const std::filesystem::path& file, const Mesh<2>& mesh, const ParametricSurface& surface,
                     const ShellRun& run) {
  VtkGrid grid = mesh_grid(mesh);
  VtkDataArray u{"displacement", 3, {}}, normal{"normal_displacement", 1, {}};
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const SurfacePoint s = surface.at(mesh.nodes[i]);
    grid.points[i] = {s.x[0], s.x[1], s.x[2]};
    const Vec<3> ui = run.displacement(mesh.nodes[i]);
    u.values.insert(u.values.end(), {ui[0], ui[1], ui[2]});
    normal.values.push_back(ui.dot(s.normal));
  }
  grid.point_data.push_back(std::move(u));
  grid.point_data.push_back(std::move(normal));
  write_vtu(file, grid);
}

// One solve on `mesh`: the run's summary (probes, reference), and the indicators η_K² when asked.
nlohmann::json solve_shell(const Registries& r, const Parameters& p, const MethodInfo& method, const Mesh<2>& mesh,
                           const std::shared_ptr<const ParametricSurface>& shared_surface, const RunContext& context,
                           bool write_vtk, std::vector<double>* eta2) {
  const ParametricSurface& surface = *shared_surface;
  try {  // the nodes of the parameter domain (its corners among them)
    for (const Vec<2>& xi : mesh.nodes) check_regular(surface, xi);
  } catch (const InputError& e) {
    p.section("surface").fail("type", e.what());
  }
  const auto approximation = method.make_2d(mesh);
  if (!approximation->provides_hessians())
    p.section("method").fail(
        "type", "the method '" + method.name + "' has no second derivatives; a shell needs efg, basis_order = 2");
  const auto scheme = method.make_scheme_2d(mesh);
  ShellSpec spec = read_shell_spec(r, p, mesh, shared_surface);
  const ShellSection section = spec.section;
  const ShellRun run(mesh, surface, *approximation, *scheme, std::move(spec));
  nlohmann::json summary = run.summary();
  summary["nodes"] = mesh.nodes.size();
  for (const Parameters& t : p.table_array("probe")) {
    const Vec<2> xi = scene_vector<2>(t, "at");
    const Vec<3> u = run.displacement(xi);
    const SurfacePoint s = surface.at(xi);
    summary["probes"][t.get_string("name")] = {
        {"u", {u[0], u[1], u[2]}}, {"normal", u.dot(s.normal)}, {"x", {s.x[0], s.x[1], s.x[2]}}};
  }
  if (p.has("reference")) {
    const Parameters& ref = p.section("reference");
    const std::string& name = ref.get_string("probe");
    if (!summary.contains("probes") || !summary["probes"].contains(name))
      ref.fail("probe", "no [[probe]] is named '" + name + "'");
    const auto& probe = summary["probes"][name];
    const std::string& c = ref.get_string("component");
    const double u = c == "normal" ? probe["normal"].get<double>()
                                   : probe["u"][static_cast<std::size_t>(axis_of(ref, "component", c))].get<double>();
    const double value = ref.get_double("value");
    if (value == 0.0) ref.fail("value", "the reference value must not be zero (the error is relative)");
    summary["reference_ratio"] = u / value;
    summary["reference_error"] = std::abs(u - value) / std::abs(value);
  }
  if (eta2) {
    *eta2 = shell_recovery_indicators(mesh, surface, section, *approximation, run.coefficients(),
                                      2 * p.section("adaptivity").get_int_as<int>("gauss_points") - 1);
    double total = 0.0;
    for (const double e : *eta2) total += e;
    summary["estimated_error"] = std::sqrt(total);
    summary["estimated_relative_error"] = std::sqrt(total / (2.0 * run.strain_energy()));
  }
  if (write_vtk) write_shell_vtu(context.out_dir / "shell.vtu", mesh, surface, run);
  return summary;
}

// [adaptivity] cycles > 0: solve, estimate (the recovery indicator), mark, bisect the marked
// triangles of the parameter mesh (adaptivity/refine), and solve again; the supports follow the
// local spacing (method.spacing = "mean" grades them). The summary is the last cycle's, with
// every cycle's nodes, dofs, estimate and reference error.
nlohmann::json run_shell(const Registries& r, const Parameters& p, const RunContext& context) {
  const Stopwatch clock;  // the run's whole time (the studies' cost axis)
  const SolidMesh<2> meshed = read_solid_mesh<2>(r, p, context);
  if (meshed.method.order < 2)
    p.section("method").fail(meshed.method.name == "efg" ? "basis_order" : "type",
                             "a Kirchhoff-Love shell needs C1 shape functions reproducing quadratics (second "
                             "derivatives): efg with basis_order = 2");
  if (p.table_array("support").empty() && p.table_array("symmetry").empty() && p.table_array("point_support").empty())
    p.fail("support", "no [[support]], [[symmetry]] or [[point_support]]: the shell would move as a rigid body");
  const auto surface = read_surface(r, p.section("surface"));
  const Parameters& adaptivity = p.section("adaptivity");
  const int cycles = adaptivity.get_int_as<int>("cycles");
  const bool vtk = p.section("output").get_bool("vtk");
  nlohmann::json summary;
  if (cycles == 0) {
    summary = solve_shell(r, p, meshed.method, meshed.mesh, surface, context, vtk, nullptr);
  } else {
    if (meshed.mesh.cell_type != CellType::T3)
      adaptivity.fail("cycles",
                      "adaptive H bisects triangles: give the parameter domain as a polygon geometry "
                      "(a box keeps quadrilaterals for EFG)");
    const std::unique_ptr<Marker> marker = r.markers.get(adaptivity.selected()).factory(adaptivity);
    const double target = adaptivity.get_double("target");
    Mesh<2> mesh = meshed.mesh;
    nlohmann::json history = nlohmann::json::array();
    for (int k = 0;; ++k) {
      std::vector<double> eta2;
      const bool last = k == cycles;
      try {
        summary = solve_shell(r, p, meshed.method, mesh, surface, context, vtk && last, &eta2);
      } catch (const NumericalError& e) {
        if (k == 0) throw;
        // Nothing lost: the last good cycle's summary and every cycle so far, with the reason.
        summary = history.back()["summary"];
        summary["adaptivity_stopped"] =
            "cycle " + std::to_string(k) + " (" + std::to_string(mesh.nodes.size()) + " nodes) failed: " + e.what();
        break;
      }
      history.push_back({{"cycle", k},
                         {"nodes", summary["nodes"]},
                         {"dofs", summary["dofs"]},
                         {"estimated_relative_error", summary["estimated_relative_error"]},
                         {"reference_error", summary.value("reference_error", nlohmann::json())},
                         {"elapsed_s", clock.elapsed()},
                         {"summary", summary}});
      if (context.show_progress)
        std::cerr << "shell adaptive cycle " << k << ": " << summary["nodes"] << " nodes, estimate "
                  << summary["estimated_relative_error"] << "\n";
      const bool reached =
          target > 0.0 && summary.contains("reference_error") && summary["reference_error"].get<double>() <= target;
      if (last || reached) break;
      mesh = refine_longest_edge(mesh, marker->mark(eta2));
    }
    for (auto& h : history) h.erase("summary");
    summary["cycles"] = history;
    summary["adaptivity"] = adaptivity.to_json();  // the loop's keys and the marker's own
    summary["adaptivity"]["marking"] = marker->name();
  }
  summary["method"] = meshed.method.name;
  summary["method_options"] = meshed.method.options;
  summary["surface"] = surface->name();
  summary["timings"]["mesh_s"] = meshed.seconds;
  summary["timings"]["total_s"] = clock.elapsed();
  add_mesh_names(meshed.mesh, summary);
  return summary;
}

}  // namespace

void register_shell(Registries& r) {
  r.apps.add("shell", "a thin (Kirchhoff-Love) shell on a cylinder, sphere or plane: EFG in the parameter domain",
             shell_schema(r), [&r](const Parameters& p, const RunContext& c) { return run_shell(r, p, c); });
}

}  // namespace xefg::apps
