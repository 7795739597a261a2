//                          xefg app: impact-fe
// Sample runs:  xefg run apps/impact_fe/slab-perforation-quarter.toml --out out/fe-slab
//               xefg run apps/impact_fe/slab-perforation-quarter.toml --out out/fe-slab-5mm
//                    --set plate.element_size=0.005 --set erosion.threshold=0.5
// Description:  A rigid flat-ended cylinder (framework/contact/rigid_tool.hpp CylinderTool)
//               moving under the contact force alone strikes a plate meshed in H8
//               (structured, 2×2×2 Gauss, F-bar by default) of a rate-form material (the SPH
//               [[material]] table: an EOS and a strength model such as HJC concrete, through
//               framework/materials/rate_form_material.hpp), by the explicit solid solver
//               (framework/assembly/explicit_dynamics.hpp: lumped mass, leapfrog, Gershgorin
//               stable step) with optional element erosion ([erosion]: LS-DYNA's
//               *MAT_ADD_EROSION shape). Contact: a penalty at every node of the plate
//               (framework/contact/node_points.hpp), so nodes exposed by erosion are seen.
//               Symmetry planes x = x0 and y = y0 (a quarter model) by rollers. Writes
//               track.csv (the projectile's displacement and velocity, the energy account, the
//               eroded count), plate.pvd (.vtu frames with displacement, eroded, damage and
//               plastic strain per cell) and summary.json impact: residual velocity, the time
//               from which it is constant, perforation, crater and scab diameters (2 × the
//               largest distance from the axis of an eroded or damaged cell of the front / back
//               layer), the damaged volume and the energy balance.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "apps/register_apps.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/explicit_dynamics.hpp"
#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/contact/node_points.hpp"
#include "framework/contact/tool_contact.hpp"
#include "framework/core/error.hpp"
#include "framework/field/field_output.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/materials/rate_form_material.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/material_section.hpp"

namespace xefg::apps {

namespace {

Schema plate_schema() {
  Schema s("the struck plate: a box meshed in H8, its struck face at the box top (largest z)");
  s.required_list("box", "lower corner then upper corner (6 numbers)", "m").length(6);
  s.required_double("element_size", "target edge length of the H8 cells (the cell counts round box / this)", "m")
      .positive();
  s.add_bool("symmetry_x", true, "a symmetry plane at the box's x minimum (rollers: u_x = 0)");
  s.add_bool("symmetry_y", true, "a symmetry plane at the box's y minimum (rollers: u_y = 0)");
  s.add_string("volumetric", "f_bar", "volumetric treatment: none or f_bar (the cell-mean dilatation)")
      .choices({"none", "f_bar"});
  return s;
}

Schema projectile_schema() {
  Schema s("the rigid projectile: a flat-ended cylinder along z, free under the contact force");
  s.required_double("radius", "cylinder radius", "m").positive();
  s.required_double("height", "cylinder height", "m").positive();
  s.required_double("mass", "its mass (of the modelled part: a quarter model's quarter)", "kg").positive();
  s.required_double("velocity", "initial velocity along -z (towards the plate)", "m/s").positive();
  s.optional_list("axis", "the axis's (x, y) (default: the box's x and y minimum, the quarter's corner)", "m");
  s.add_double("gap", 0.0, "distance from the plate's top to the cylinder's bottom face at t = 0", "m").non_negative();
  s.add_double("penalty_scale", 1.0,
               "contact penalty eps = penalty_scale * (K + 4G/3) / element_size [N/m^3] (per node of tributary "
               "area h^2: the cells' own stiffness scale)")
      .positive();
  return s;
}

Schema erosion_schema() {
  Schema s("element erosion (LS-DYNA *MAT_ADD_EROSION shape): a cell is deleted when the field reaches the threshold");
  s.add_string("field", "",
               "a history field of the material (damage, plastic_strain, max_volumetric_strain, ...) or "
               "principal_strain; empty: no erosion");
  s.add_double("threshold", 1.0, "the field's value that deletes the cell").positive();
  s.add_bool("all_points", false, "delete when every Gauss point reaches it (false: any point)");
  return s;
}

Schema impact_fe_schema() {
  Schema s("the measures of the strike (summary.json impact)");
  s.add_double("damage_threshold", 0.5, "a cell whose mean damage reaches this counts as damaged (crater, scab)")
      .range_exclusive(0.0, 1.0);
  s.add_double("constant_tolerance", 0.02,
               "the velocity counts as constant from the earliest sample after which it stays within this fraction "
               "of the striking velocity of its final value")
      .range_exclusive(0.0, 1.0);
  return s;
}

Schema fe_time_schema() {
  Schema t("explicit time integration (leapfrog at the stable step)");
  t.required_double("end", "end time", "s").positive();
  t.add_double("output_interval", 2.5e-4, "time between .vtu frames", "s").positive();
  t.add_double("track_interval", 5e-6, "time between track.csv rows", "s").positive();
  t.add_double("safety", 0.9, "fraction of the stable step taken").range_exclusive_min(0.0, 1.0);
  t.add_int("stable_step_every", 20, "steps between stable-step bounds").range(1, 100000);
  t.add_int("threads", 2, "assembly threads").range(1, 256);
  return t;
}

/// The plate's mesh, approximation and rules.
struct Plate {
  Mesh<3> mesh;
  LagrangeFE<3> fe;
  MeshGauss<3> gauss;
  NodePoints<3> nodes;
  DofMap dofs;
  double h;            ///< the target element size
  double cell_volume;  ///< of every (equal) cell
  explicit Plate(const BoxSpec<3>& box, double element_size)
      : mesh(structured_mesh(box)),
        fe(mesh),
        gauss(mesh, 2),
        nodes(mesh),
        dofs(fe.n_basis(), 3),
        h(element_size),
        cell_volume(box.size.prod() / static_cast<double>(mesh.n_cells())) {}
};

BoxSpec<3> plate_box(const Parameters& plate) {
  const std::vector<double>& b = plate.get_list("box");
  BoxSpec<3> box;
  box.origin = Vec<3>(b[0], b[1], b[2]);
  box.size = Vec<3>(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
  const double h = plate.get_double("element_size");
  for (int k = 0; k < 3; ++k) {
    if (!(box.size[k] > 0.0)) plate.fail("box", "the upper corner must lie above the lower one in every axis");
    box.divisions[static_cast<std::size_t>(k)] = std::max(1, static_cast<int>(std::lround(box.size[k] / h)));
  }
  return box;
}

/// Per cell of the plate: eroded (0/1), the mean damage and plastic strain of its points.
struct CellFields {
  std::vector<double> eroded, damage, plastic_strain;
};

CellFields cell_fields(const FiniteStrainSolid<3>& solid, const QuadratureState& state) {
  const std::optional<int> damage = solid.material().find_history("damage");
  const std::optional<int> plastic = solid.material().find_history("plastic_strain");
  CellFields f;
  const auto n = static_cast<std::size_t>(state.n_cells());
  f.eroded.assign(n, 0.0), f.damage.assign(n, 0.0), f.plastic_strain.assign(n, 0.0);
  for (Index c = 0; c < state.n_cells(); ++c) {
    const Index first = state.first_point(c), np = state.n_points(c);
    const auto i = static_cast<std::size_t>(c);
    f.eroded[i] = solid.eroded(state.committed_point(first)) ? 1.0 : 0.0;
    for (Index q = first; q < first + np; ++q) {
      const std::span<const double> point = state.committed_point(q);
      if (damage) f.damage[i] += point[static_cast<std::size_t>(*damage)] / static_cast<double>(np);
      if (plastic) f.plastic_strain[i] += point[static_cast<std::size_t>(*plastic)] / static_cast<double>(np);
    }
  }
  return f;
}

/// The impact measures of the header from the cells' reference centroids.
nlohmann::json impact_measures(const Plate& plate, const CellFields& f, const Vec<2>& axis, double threshold) {
  double z_min = 1e300, z_max = -1e300;
  for (const Vec<3>& x : plate.mesh.nodes) z_min = std::min(z_min, x[2]), z_max = std::max(z_max, x[2]);
  double crater = 0.0, scab = 0.0, damaged_volume = 0.0, volume = 0.0;
  long damaged = 0;
  for (Index c = 0; c < plate.mesh.n_cells(); ++c) {
    Vec<3> centre = Vec<3>::Zero();
    double zlo = 1e300, zhi = -1e300;
    for (const Index a : plate.mesh.cell_nodes(c)) {
      const Vec<3>& x = plate.mesh.nodes[static_cast<std::size_t>(a)];
      centre += x / 8.0;
      zlo = std::min(zlo, x[2]), zhi = std::max(zhi, x[2]);
    }
    const auto i = static_cast<std::size_t>(c);
    const double cell_volume = plate.cell_volume;
    volume += cell_volume;
    if (!(f.eroded[i] > 0.5 || f.damage[i] >= threshold)) continue;
    ++damaged;
    damaged_volume += cell_volume;
    const double r = (centre.head<2>() - axis).norm();
    if (zhi >= z_max - 1e-9 * plate.h) crater = std::max(crater, 2.0 * r);
    if (zlo <= z_min + 1e-9 * plate.h) scab = std::max(scab, 2.0 * r);
  }
  return {{"crater_diameter_m", crater},
          {"scab_diameter_m", scab},
          {"damaged_cells", damaged},
          {"damaged_volume_m3", damaged_volume},
          {"damaged_fraction", damaged_volume / volume}};
}

/// The earliest sampled time from which every later speed lies within tolerance·v0 of the last.
double constant_from(const std::vector<double>& t, const std::vector<double>& v, double v0, double tolerance) {
  double from = t.empty() ? 0.0 : t.back();
  for (std::size_t k = t.size(); k-- > 0;) {
    if (std::abs(v[k] - v.back()) > tolerance * v0) break;
    from = t[k];
  }
  return from;
}

nlohmann::json run_impact_fe(const Registries& registries, const Parameters& p, const RunContext& context) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<Parameters>& tables = p.table_array("material");
  if (tables.size() != 1) p.fail("material", "impact-fe takes exactly one [[material]]: the plate's");
  const Material material = read_sph_material(registries, tables[0]);
  const auto law = std::make_shared<const RateFormMaterial>(RateFormLaw(material));

  const Parameters& plate_p = p.section("plate");
  const BoxSpec<3> box = plate_box(plate_p);
  const Plate plate(box, plate_p.get_double("element_size"));
  FiniteStrainSolid<3> solid(ElasticModel::Solid3D, law, parse_volumetric_treatment(plate_p.get_string("volumetric")));
  solid.track_erosion();

  const Parameters& pp = p.section("projectile");
  const double radius = pp.get_double("radius"), height = pp.get_double("height"), v0 = pp.get_double("velocity");
  Vec<2> axis = box.origin.head<2>();
  if (pp.given("axis")) {
    const std::vector<double>& a = pp.get_list("axis");
    if (a.size() != 2) pp.fail("axis", "give the axis's x and y (2 numbers)");
    axis = Vec<2>(a[0], a[1]);
  }
  const double top = box.origin[2] + box.size[2], bottom = box.origin[2];
  auto tool_state = std::make_shared<FreeToolMotion<3>>();
  tool_state->mass = pp.get_double("mass");
  tool_state->velocity = Vec<3>(0.0, 0.0, -v0);
  const Vec<3> centre(axis[0], axis[1], top + pp.get_double("gap") + 0.5 * height);
  const auto tool =
      std::make_shared<const CylinderTool>("projectile", centre, Vec<3>::UnitZ(), radius, height, tool_state->motion());
  const double K = material.eos->bulk_modulus(), G = material.strength.shear_modulus;
  const double penalty = pp.get_double("penalty_scale") * (K + 4.0 * G / 3.0) / plate.h;
  const ToolContact<3> contact(ElasticModel::Solid3D, tool, penalty);

  std::vector<PrescribedMotion<3>> motions;
  auto roller = [](int k) {
    ComponentMask<3> m;
    m.on = {k == 0, k == 1, k == 2};
    return m;
  };
  const auto zero = [](const Vec<3>&, double) { return Vec<3>::Zero(); };
  if (plate_p.get_bool("symmetry_x")) motions.push_back({"xmin", roller(0), zero});
  if (plate_p.get_bool("symmetry_y")) motions.push_back({"ymin", roller(1), zero});

  const Parameters& tp = p.section("time");
  ExplicitDynamicsOptions options;
  options.density = material.density;
  options.safety = tp.get_double("safety");
  options.stable_step_every = tp.get_int_as<int>("stable_step_every");
  options.n_threads = tp.get_int_as<int>("threads");
  const Parameters& ep = p.section("erosion");
  options.erosion = {ep.get_string("field"), ep.get_double("threshold"), ep.get_bool("all_points")};
  std::unique_ptr<ExplicitSolidSolver<3>> solver;
  try {
    solver = std::make_unique<ExplicitSolidSolver<3>>(
        plate.fe, plate.mesh, plate.gauss, plate.dofs, ElasticModel::Solid3D,
        std::vector<NonlinearTerm<3>>{{&plate.gauss, &solid, "solid"}, {&plate.nodes, &contact, "contact"}}, motions,
        options);
  } catch (const InputError& e) {
    if (std::string(e.what()).find("erosion field") != std::string::npos) ep.fail("field", e.what());
    throw;
  }
  solver->set_free_tool(1, tool_state);
  const double end = tp.get_double("end");
  check_explicit_step_count(end, solver->stable_step(), p.key_path("time") + ".end", "shorten the run");

  const Parameters& ip = p.section("impact");
  const double output_interval = tp.get_double("output_interval"), track_interval = tp.get_double("track_interval");
  CsvTable track({"t_s", "displacement_m", "velocity_m_s", "kinetic_J", "internal_J", "external_J", "balance_error",
                  "eroded_elements", "erosion_J", "stable_step_s", "steps"});
  PvdSeries pvd(context.out_dir / "plate.pvd");
  int frame = 0;
  auto write_frame = [&](double t) {
    VtkGrid grid = mesh_grid(plate.mesh);
    VtkDataArray u{"displacement", 3, {}};
    u.values.assign(solver->u().data(), solver->u().data() + solver->u().size());
    grid.point_data.push_back(std::move(u));
    const CellFields f = cell_fields(solid, solver->state(0));
    grid.cell_data.push_back({"eroded", 1, f.eroded});
    grid.cell_data.push_back({"damage", 1, f.damage});
    grid.cell_data.push_back({"plastic_strain", 1, f.plastic_strain});
    const std::filesystem::path file = context.out_dir / ("plate_" + std::to_string(frame++) + ".vtu");
    write_vtu(file, grid);
    pvd.add(t, file);
    pvd.write();
  };
  long steps = 0;
  auto track_row = [&](double t) {
    const ExplicitEnergies& e = solver->energies();
    track.add_row_values({t, tool_state->displacement[2], -tool_state->velocity[2], e.kinetic, e.internal, e.external,
                          e.balance_error(), static_cast<double>(e.eroded_elements), e.erosion,
                          solver->current_stable_step(), static_cast<double>(steps)});
  };
  write_frame(0.0);
  track_row(0.0);
  std::vector<double> times{0.0}, speeds{v0};
  std::string failure;
  double t = 0.0, next_frame = output_interval;
  const double eps = 1e-12 * end;
  while (t < end - eps) {
    const double target = std::min({end, t + track_interval, next_frame});
    try {
      steps += solver->advance(target).steps;
    } catch (const NumericalError& e) {
      failure = e.what();
      break;
    }
    t = target;
    track_row(t);
    times.push_back(t), speeds.push_back(-tool_state->velocity[2]);
    if (t >= next_frame - eps) write_frame(t), next_frame += output_interval;
    if (context.show_progress) std::fprintf(stderr, "\rimpact-fe: t = %.4g s, %ld steps", t, steps);
  }
  if (context.show_progress) std::fprintf(stderr, "\n");
  track.write(context.out_dir / "track.csv");
  pvd.write();

  const ExplicitEnergies& e = solver->energies();
  const double tool_bottom = centre[2] - 0.5 * height + tool_state->displacement[2];
  nlohmann::json impact =
      impact_measures(plate, cell_fields(solid, solver->state(0)), axis, ip.get_double("damage_threshold"));
  impact["residual_velocity_m_s"] = speeds.back();
  impact["constant_from_s"] = constant_from(times, speeds, v0, ip.get_double("constant_tolerance"));
  impact["projectile_bottom_m"] = tool_bottom;
  impact["perforated"] = tool_bottom < bottom && speeds.back() > 0.0;
  impact["eroded_elements"] = e.eroded_elements;
  nlohmann::json summary;
  summary["app"] = "impact-fe";
  summary["impact"] = impact;
  summary["energies"] = {{"kinetic_J", e.kinetic},
                         {"internal_J", e.internal},
                         {"external_J", e.external},
                         {"erosion_J", e.erosion},
                         {"eroded_elements", e.eroded_elements},
                         {"balance_error", e.balance_error()},
                         {"striking_kinetic_J", 0.5 * tool_state->mass * v0 * v0}};
  summary["n_cells"] = plate.mesh.n_cells();
  summary["n_nodes"] = plate.mesh.n_nodes();
  summary["element_size_m"] = plate.h;
  summary["penalty_N_m3"] = penalty;
  summary["steps"] = steps;
  summary["time_reached_s"] = t;
  summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!failure.empty()) {
    summary["status"] = "failed";
    summary["error"] = "t = " + std::to_string(t) + " s: " + failure + " (track.csv and plate.pvd hold the run so far)";
  }
  return summary;
}

}  // namespace

void register_impact_fe(Registries& r) {
  Schema s("explicit FE (H8) impact: a free rigid cylinder strikes a plate of a rate-form material, with erosion");
  s.add_int("dimension", 3, "spatial dimension (3 only)").range(3, 3);
  s.add_selector_table_array("material", "eos", sph_material_alternatives(r),
                             "the plate's material ([[material]], as SPH reads it: eos, strength and their keys)")
      .default_selection("linear");
  s.add_section("plate", plate_schema(), "the struck plate");
  s.add_section("projectile", projectile_schema(), "the rigid projectile");
  s.add_section("erosion", erosion_schema(), "element erosion");
  s.add_section("impact", impact_fe_schema(), "impact measures");
  s.add_section("time", fe_time_schema(), "time integration");
  r.apps.add("impact-fe", "explicit FE (H8) with element erosion: a rigid projectile strikes a plate (the seed's slab)",
             std::move(s), [&r](const Parameters& p, const RunContext& c) { return run_impact_fe(r, p, c); });
}

}  // namespace xefg::apps
