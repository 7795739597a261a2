#include "meshfree/sph/sph_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/core/memory_guard.hpp"
#include "framework/io/expression.hpp"
#include "framework/io/scene_expressions.hpp"
#include "meshfree/sph/block_placement_checks.hpp"
#include "meshfree/sph/mirror_ghosts.hpp"

namespace xefg {

namespace {

template <int dim>
Vec<dim> first(const std::vector<double>& v) {
  Vec<dim> out;
  for (int k = 0; k < dim; ++k) out[k] = v[static_cast<std::size_t>(k)];
  return out;
}

/// Memory per particle for the size guard: the state, the derived fields and the neighbour
/// list (summary.json bytes_per_particle: 300 B for dam-break.toml, 1.3 kB for the 3D
/// taylor-bar-quarter.toml), about three times that with the integrator's stages and output.
constexpr double sph_bytes_per_particle(int dim) {
  return dim == 2 ? 1.0e3 : 4.0e3;
}

template <int dim>
void add_block(SphScene<dim>& b, const Parameters& block, std::vector<Vec<dim>>& positions,
               std::vector<double>& spacings) {
  const bool cylinder = block.get_string("shape") == "cylinder";
  const bool annulus = cylinder || block.get_string("shape") == "annulus";
  Vec<dim> lo, hi, centre = Vec<dim>::Zero();
  double r_in = 0.0, r_out = 0.0;
  if (annulus) {
    if (!block.has("centre") || block.get_list("centre").size() != dim)
      block.fail("centre", "an annulus needs its centre (" + std::to_string(dim) + " numbers)");
    if (!block.has("radii") || block.get_list("radii").size() != 2)
      block.fail("radii", "an annulus needs [inner, outer] radii");
    centre = first<dim>(block.get_list("centre"));
    r_in = block.get_list("radii")[0], r_out = block.get_list("radii")[1];
    if (!(r_in >= 0.0 && r_out > r_in)) block.fail("radii", "needs 0 <= inner < outer");
    lo = centre.array() - r_out, hi = centre.array() + r_out;
    if (cylinder) {
      if (!(block.get_double("height") > 0.0)) block.fail("height", "a cylinder needs its height > 0");
      lo[dim - 1] = centre[dim - 1], hi[dim - 1] = centre[dim - 1] + block.get_double("height");
    }
  } else {
    if (!block.has("box")) block.fail("box", "a box block needs its box");
    const auto& box = block.get_list("box");
    if (box.size() != 2 * dim)
      block.fail("box", "needs " + std::to_string(2 * dim) + " numbers (lower then upper corner)");
    for (int k = 0; k < dim; ++k)
      lo[k] = box[static_cast<std::size_t>(k)], hi[k] = box[static_cast<std::size_t>(dim + k)];
  }
  if (!((hi - lo).minCoeff() > 0.0))
    block.fail("box", "the upper corner must exceed the lower corner in every direction");
  const auto material = static_cast<std::size_t>(block.get_int("material"));
  if (material >= b.options.materials.size())
    block.fail("material", "is " + std::to_string(material) + "; the scene has " +
                               std::to_string(b.options.materials.size()) + " [[material]] tables");
  const EquationOfState& eos = *b.options.materials[material].eos;
  const std::string kind = block.get_string("kind");
  // The block's own lattice (default the [sph] spacing): m = ρ0 d_b^dim, h0 = cslh d_b.
  const bool own_spacing = block.has("spacing");
  const double d0 = own_spacing ? block.get_double("spacing") : b.options.spacing;
  const double h0 = own_spacing ? b.options.cslh * d0 : b.options.h0();
  const double mass = eos.rho0() * std::pow(d0, dim);
  const char* spacing_key = own_spacing ? "spacing" : "box";
  const std::string spacing_name = own_spacing ? "the block's spacing" : "sph.spacing";
  if (own_spacing && !std::isnormal(mass)) {
    char why[160];
    std::snprintf(why, sizeof why, "gives a particle mass rho0 d^%d = %.3g kg: no usable spacing", dim, mass);
    block.fail("spacing", why);
  }
  const bool container = kind == "container";
  const double pad = container ? static_cast<double>(block.get_int("layers")) * d0 : 0.0;
  Vec<dim> outer_lo = lo.array() - pad, outer_hi = hi.array() + pad;
  if (container) outer_hi[dim - 1] = hi[dim - 1];  // open top
  // The lattice size in floating point (no integer overflow), refused before anything is allocated.
  double estimate = 1.0;
  for (int k = 0; k < dim; ++k) estimate *= std::max(1.0, std::round((outer_hi[k] - outer_lo[k]) / d0));
  char size[96];
  std::snprintf(size, sizeof size, "holds about %.3g particles at %s = %.3g m", estimate, spacing_name.c_str(), d0);
  if (!(estimate <= 50'000'000)) block.fail(spacing_key, std::string(size) + "; too many (at most 5e7 per block)");
  if (const auto why = memory_refusal((static_cast<double>(positions.size()) + estimate) * sph_bytes_per_particle(dim),
                                      "the particles so far");
      !why.empty())
    block.fail(spacing_key, std::string(size) + ": " + why + "; raise " + spacing_name);
  std::array<long, dim> count{};
  long total = 1;
  for (int k = 0; k < dim; ++k) {
    count[static_cast<std::size_t>(k)] = std::lround((outer_hi[k] - outer_lo[k]) / d0);
    total *= std::max(1L, count[static_cast<std::size_t>(k)]);
  }
  const double g = std::abs(b.options.gravity[dim - 1]);
  const double surface = block.has("surface") ? block.get_double("surface") : hi[dim - 1];
  const Vec<dim> velocity = first<dim>(block.get_list("velocity"));
  const ParticleKind particle_kind = kind == "fluid"   ? ParticleKind::Fluid
                                     : kind == "solid" ? ParticleKind::Solid
                                                       : ParticleKind::Boundary;
  if (particle_kind == ParticleKind::Solid && !b.options.materials[material].is_solid())
    block.fail("material", "a solid block needs a material with shear_modulus > 0");
  std::optional<VectorExpression<dim>> velocity_field;
  if (block.has("velocity_expression")) velocity_field = vector_expression<dim>(block, "velocity_expression");
  std::optional<Expression> keep;
  if (block.has("keep")) keep = expression_of(block, "keep");
  for (long flat = 0; flat < total; ++flat) {
    Vec<dim> x;
    long rest = flat;
    for (int k = 0; k < dim; ++k) {
      const long c = std::max(1L, count[static_cast<std::size_t>(k)]);
      x[k] = outer_lo[k] + (static_cast<double>(rest % c) + 0.5) * d0;
      rest /= c;
    }
    if (container && ((x.array() > lo.array()).all() && (x.array() < hi.array()).all())) continue;
    if (annulus) {
      Vec<dim> d = x - centre;
      if (cylinder) d[dim - 1] = 0.0;  // radial distance about the axis
      if (d.norm() < r_in || d.norm() > r_out) continue;
    }
    if (keep && keep->at<dim>(x) == 0.0) continue;
    double rho = eos.rho0();
    if (block.get_bool("hydrostatic") && x[dim - 1] < surface)
      rho = eos.density_at_pressure(eos.rho0() * g * (surface - x[dim - 1]));
    Vec<dim> v = velocity + block.get_double("expansion_rate") * (x - 0.5 * (lo + hi));
    if (velocity_field) v = velocity_field->at(x);
    positions.push_back(x);
    spacings.push_back(d0);
    b.particles.add(x, particle_kind != ParticleKind::Boundary ? v : Vec<dim>::Zero(), rho, mass, h0, particle_kind,
                    static_cast<int>(material));
  }
}

/// [sph] and the planes ([[symmetry]], [[wall]]) into the options.
template <int dim>
void read_model(const Registries& registries, const Parameters& p, SphOptions& o) {
  const Parameters& s = p.section("sph");
  o.kernel = parse_kernel(s.get_string("kernel"));
  o.form = registries.sph_momentum_forms.get(s.get_string("form")).factory;
  o.density = registries.sph_density_updates.get(s.get_string("density")).factory;
  o.spacing = s.get_double("spacing");
  o.cslh = s.get_double("cslh");
  o.variable_h = s.get_bool("variable_h");
  o.h_min = s.get_double("h_min");
  o.h_max = s.get_double("h_max");
  o.alpha = s.get_double("alpha");
  o.beta = s.get_double("beta");
  o.delta = s.get_double("delta");
  o.delta_form = registries.sph_delta_forms.get(s.get_string("delta_form")).factory;
  o.kernel_correction = s.get_bool("kernel_correction");
  o.velocity_gradient_correction = s.get_bool("velocity_gradient_correction");
  const auto& g = s.get_list("gravity");
  o.gravity = Vec<3>(g[0], g[1], g[2]);
  o.cfl = s.get_double("cfl");
  o.clump_fraction = s.get_double("clump_fraction");
  o.skin = s.get_double("skin");
  // A [[wall]] or [[symmetry]] entry: a point and a non-zero normal of dim components each.
  const auto plane_of = [](const Parameters& t) {
    const auto& point = t.get_list("point");
    const auto& normal = t.get_list("normal");
    if (point.size() != dim) t.fail("point", "needs " + std::to_string(dim) + " coordinates");
    if (normal.size() != dim) t.fail("normal", "needs " + std::to_string(dim) + " components");
    WallPlane plane;
    for (int k = 0; k < dim; ++k)
      plane.point[k] = point[static_cast<std::size_t>(k)], plane.normal[k] = normal[static_cast<std::size_t>(k)];
    if (!(plane.normal.norm() > 0.0)) t.fail("normal", "must not be zero");
    return plane;
  };
  for (const Parameters& plane : p.table_array("symmetry")) o.symmetry.push_back(plane_of(plane));
  if (const auto problem = symmetry_planes_problem<dim>(o.symmetry))
    p.table_array("symmetry")[problem->index].fail("normal", problem->message);
  for (const Parameters& wall : p.table_array("wall")) o.walls.push_back(plane_of(wall));
  for (std::size_t k = 0; k < 3; ++k) {
    o.periodic[k] = s.get_list("periodic")[k] != 0.0;
    o.periodic_lo[static_cast<Eigen::Index>(k)] = s.get_list("periodic_lo")[k];
    o.periodic_hi[static_cast<Eigen::Index>(k)] = s.get_list("periodic_hi")[k];
  }
  o.artificial_stress = s.get_double("artificial_stress");
  o.artificial_stress_exponent = s.get_double("artificial_stress_exponent");
  o.solid_formulation = registries.sph_solid_formulations.get(s.get_string("solid_formulation")).factory;
  o.hourglass = s.get_double("hourglass");
  o.shifting = s.get_double("shifting");
  o.body_contact = s.get_bool("body_contact");
}

/// The materials, and a particle mass ρ0 d0^dim each can hold (InputError at sph.spacing).
template <int dim>
void set_materials(const Parameters& s, std::vector<SphMaterial> materials, SphOptions& o) {
  o.materials = std::move(materials);
  if (o.materials.empty()) o.materials.push_back(default_sph_material());
  for (std::size_t k = 0; k < o.materials.size(); ++k)
    if (const double mass = o.materials[k].eos->rho0() * std::pow(o.spacing, dim); !std::isnormal(mass)) {
      char why[160];
      std::snprintf(why, sizeof why, "gives a particle mass rho0 d0^%d = %.3g kg (material %zu): no usable spacing",
                    dim, mass, k);
      s.fail("spacing", why);
    }
}

/// The [[block]]s as particles, checked for overlaps, symmetry sides and the periodic box.
template <int dim>
void read_blocks(const Parameters& p, SphScene<dim>& b) {
  const Parameters& s = p.section("sph");
  const SphOptions& o = b.options;
  const auto& blocks = p.table_array("block");
  if (blocks.empty()) throw InputError(p.where() + ": the scene needs at least one [[block]] of particles");
  // Which block made each particle, to name overlapping blocks.
  std::vector<Vec<dim>> positions;
  std::vector<double> spacings;
  std::vector<std::size_t> made_by;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Index before = b.particles.n();
    add_block(b, blocks[k], positions, spacings);
    made_by.resize(positions.size(), k);
    if (b.particles.n() == before)
      blocks[k].fail("box", "holds no lattice point at spacing d0 = " +
                                std::to_string(blocks[k].has("spacing") ? blocks[k].get_double("spacing") : o.spacing) +
                                " m");
  }
  check_no_overlap<dim>(positions, made_by, blocks, spacings);
  b.options.graded_spacing =
      std::any_of(spacings.begin(), spacings.end(), [&](double d) { return d != b.options.spacing; });
  if (const auto why = graded_spacing_problem(o))  // named at the first block off the d0 lattice
    for (std::size_t k = 0; k < blocks.size(); ++k)
      if (blocks[k].has("spacing") && blocks[k].get_double("spacing") != o.spacing)
        blocks[k].fail("spacing", "differs from sph.spacing; " + *why);
  check_symmetry_sides<dim>(positions, made_by, blocks, p.table_array("symmetry"), o.symmetry);
  check_inside_periodic_box<dim>(positions, made_by, s, o);
  if (const auto problem = periodic_box_problem(o, dim)) s.fail("periodic_hi", problem->message);
  if (b.particles.count(ParticleKind::Fluid) + b.particles.count(ParticleKind::Solid) == 0)
    throw InputError(p.where() + ": no [[block]] holds moving (fluid or solid) particles");
  int n_history = 0;
  for (const SphMaterial& m : o.materials) n_history = std::max(n_history, m.history_size());
  b.particles.finalise(o.has_solids() ? n_stress_components<dim> : 0, n_history);
  for (Index i = 0; i < b.particles.n(); ++i)
    o.materials[static_cast<std::size_t>(b.particles.material(i))].initialise_history(b.particles.state().history(i));
}

/// [[track]] and [[probe]].
template <int dim>
void read_tracks_and_probes(const Parameters& p, SphScene<dim>& b) {
  for (const Parameters& track : p.table_array("track")) {
    if (track.has("at") == track.has("material"))
      track.fail("name", "needs either `at` (a particle) or `material` (a body), not both or neither");
    if (track.has("material")) {
      const int material = track.get_int("material");
      if (material < 0 || material >= static_cast<int>(b.options.materials.size()))
        track.fail("material",
                   "is not a [[material]] index (0.." + std::to_string(b.options.materials.size() - 1) + ")");
      b.run.tracks.push_back({track.get_string("name"), Vec<dim>::Zero(), material});
      continue;
    }
    const auto& at = track.get_list("at");
    if (at.size() != dim) track.fail("at", "needs " + std::to_string(dim) + " coordinates");
    b.run.tracks.push_back({track.get_string("name"), first<dim>(at)});
  }
  b.run.track_interval = p.section("time").get_double("track_interval");
  for (const Parameters& probe : p.table_array("probe")) {
    const auto& at = probe.get_list("at");
    if (at.size() != dim) probe.fail("at", "needs " + std::to_string(dim) + " coordinates");
    b.probes.push_back({probe.get_string("name"), first<dim>(at)});
  }
}

/// [time], [output] vtk, [front] and [domain] (every block must start inside the domain).
template <int dim>
void read_run_options(const Registries& registries, const Parameters& p, SphScene<dim>& b) {
  const Parameters& s = p.section("sph");
  const Parameters& t = p.section("time");
  SphRunOptions<dim>& r = b.run;
  r.end_time = t.get_double("end");
  r.output_interval = t.get_double("output_interval");
  r.reorder_every = t.get_int_as<int>("reorder_every");
  r.checkpoint_every = t.get_int_as<long>("checkpoint_every");
  r.max_steps = t.get_int_as<long>("max_steps");
  r.threads = t.get_int_as<int>("threads");
  r.integrator.method = registries.explicit_integrators.get(t.get_string("method")).factory;
  r.integrator.rtol = t.get_double("rtol");
  r.integrator.fixed_step = t.get_double("step");
  r.stop_at_h_limit = s.get_bool("stop_at_h_limit");
  r.vtk = p.section("output").get_bool("vtk");
  const Parameters& f = p.section("front");
  r.front.enabled = f.get_bool("enabled");
  r.front.y_max = f.get_double("y_max");
  r.front.min_neighbours = f.get_int_as<int>("min_neighbours");
  const Parameters& d = p.section("domain");
  const auto& lo = d.get_list("lo");
  const auto& hi = d.get_list("hi");
  if (!lo.empty() || !hi.empty()) {
    if (lo.size() != dim) d.fail("lo", "needs " + std::to_string(dim) + " coordinates");
    if (hi.size() != dim) d.fail("hi", "needs " + std::to_string(dim) + " coordinates");
    for (int k = 0; k < dim; ++k) {
      r.domain_lo[k] = lo[static_cast<std::size_t>(k)], r.domain_hi[k] = hi[static_cast<std::size_t>(k)];
      if (!(r.domain_hi[k] > r.domain_lo[k])) d.fail("hi", "must exceed lo in every coordinate");
    }
    r.bounded = true;
    for (Index i = 0; i < b.particles.n(); ++i) {
      const Vec<dim> x = b.particles.state().x(i);
      if ((x.array() < r.domain_lo.array()).any() || (x.array() > r.domain_hi.array()).any()) {
        std::ostringstream where;
        where << x.transpose();
        d.fail("lo", "with hi leaves out particle " + std::to_string(i) + " at (" + where.str() +
                         ") m: every block must start inside the domain");
      }
    }
  }
}

/// The most nodes a resample grid may have (each frame evaluates the field at every node).
constexpr double max_resample_nodes = 1e7;

/// output.resample: lo and hi (dim coordinates, hi > lo), cells (dim whole counts ≥ 1), and
/// the material whose moving particles are sampled (default: every fluid particle).
template <int dim>
ResampleGrid<dim> read_resample_grid(const Parameters& g, const SphOptions& o) {
  ResampleGrid<dim> grid;
  const auto& lo = g.get_list("lo");
  const auto& hi = g.get_list("hi");
  const auto& cells = g.get_list("cells");
  if (lo.size() != dim) g.fail("lo", "needs " + std::to_string(dim) + " coordinates");
  if (hi.size() != dim) g.fail("hi", "needs " + std::to_string(dim) + " coordinates");
  if (cells.size() != dim) g.fail("cells", "needs " + std::to_string(dim) + " cell counts");
  double nodes = 1.0;
  for (int k = 0; k < dim; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    grid.lo[k] = lo[uk], grid.hi[k] = hi[uk];
    if (!(grid.hi[k] > grid.lo[k])) g.fail("hi", "must exceed lo in every coordinate");
    if (!(cells[uk] >= 1.0 && cells[uk] <= 1e6 && cells[uk] == std::floor(cells[uk])))
      g.fail("cells", "needs whole numbers from 1 to 1e6");
    grid.cells[uk] = static_cast<int>(cells[uk]);
    nodes *= cells[uk] + 1.0;
  }
  if (nodes > max_resample_nodes) g.fail("cells", "gives more than 1e7 grid nodes");
  if (g.has("material")) {
    const std::int64_t m = g.get_int("material");
    if (m < 0 || static_cast<std::size_t>(m) >= o.materials.size())
      g.fail("material", "is " + std::to_string(m) + "; the scene has " + std::to_string(o.materials.size()) +
                             " [[material]] tables");
    grid.particles.material = static_cast<int>(m);
  }
  return grid;
}

/// [output] resample and [exact] pressure.
template <int dim>
void read_resample(const Parameters& p, SphScene<dim>& b) {
  const Parameters& out = p.section("output");
  if (out.has("resample")) b.run.resample = read_resample_grid<dim>(out.section("resample"), b.options);
  if (!p.has("exact") || !p.section("exact").has("pressure")) return;
  const Parameters& exact = p.section("exact");
  if (!b.run.resample) exact.fail("pressure", "needs the grid it is compared on: set output.resample");
  b.run.exact_pressure = expression_of(exact, "pressure");
}

/// [impact]: the target's damage variable and the faces; InputError at the key otherwise.
template <int dim>
void read_impact(const Parameters& p, SphScene<dim>& b) {
  if (!p.has("impact")) return;
  const Parameters& i = p.section("impact");
  const auto& materials = b.options.materials;
  ImpactOptions<dim> o;
  for (const auto& [key, slot] : {std::pair{"target", &o.target}, std::pair{"projectile", &o.projectile}}) {
    *slot = i.get_int(key);
    if (*slot >= static_cast<int>(materials.size()))
      i.fail(key, "is not a [[material]] index (0.." + std::to_string(materials.size() - 1) + ")");
  }
  if (o.target == o.projectile) i.fail("projectile", "is the target's material");
  const std::vector<std::string> names = materials[static_cast<std::size_t>(o.target)].history_names();
  const auto damage = std::find(names.begin(), names.end(), "damage");
  if (damage == names.end())
    i.fail("target", "names a material without a damage variable (a concrete strength model: hjc, pseudo_tensor)");
  o.damage_slot = static_cast<int>(damage - names.begin());
  const auto& axis = i.get_list("axis_point");
  if (axis.size() != dim) i.fail("axis_point", "needs " + std::to_string(dim) + " coordinates");
  o.axis_point = first<dim>(axis);
  o.front = i.get_double("front"), o.back = i.get_double("back");
  if (o.front == o.back) i.fail("back", "equals front: the plate has no thickness");
  o.damage_threshold = i.get_double("damage_threshold");
  o.constant_tolerance = i.get_double("constant_tolerance");
  b.run.impact = o;
}

/// The integrator's absolute tolerances per state block.
template <int dim>
void set_tolerances(SphScene<dim>& b) {
  const SphOptions& o = b.options;
  SphRunOptions<dim>& r = b.run;
  // A stepper of its own (the leapfrog, a plugin's) reads no tolerances: no state-sized table.
  if (r.integrator.method.stepper) return;
  // Absolute tolerances: rtol times each block's scale (d0, 0.1 c0, 0.01 rho0, 0.01 c0^2, h0).
  double c0 = 0.0, rho0 = 0.0;
  double shear = 0.0;
  for (const auto& m : o.materials)
    c0 = std::max(c0, m.eos->c0()), rho0 = std::max(rho0, m.eos->rho0()),
    shear = std::max(shear, m.strength.shear_modulus);
  const StateLayout<dim>& l = b.particles.layout();
  r.integrator.atol.assign(l.size(), 0.0);
  auto fill = [&](std::size_t from, std::size_t count, double scale) {
    std::fill_n(r.integrator.atol.begin() + static_cast<std::ptrdiff_t>(from), count, r.integrator.rtol * scale);
  };
  const auto n = static_cast<std::size_t>(l.n);
  // The finest block's spacing scales positions and h (d0 when no block has its own).
  double finest = o.spacing;
  for (Index i = 0; o.graded_spacing && i < b.particles.n(); ++i)
    finest = std::min(
        finest, particle_spacing<dim>(o, b.particles.mass(i),
                                      o.materials[static_cast<std::size_t>(b.particles.material(i))].eos->rho0()));
  fill(l.x(), dim * n, finest);
  fill(l.v(), dim * n, 0.1 * c0);
  fill(l.rho(), n, 0.01 * rho0);
  fill(l.e(), n, 0.01 * c0 * c0);
  fill(l.h(), n, o.cslh * finest);
  fill(l.stress(), static_cast<std::size_t>(l.n_stress) * n, 0.01 * shear);
  fill(l.plastic(), l.n_stress > 0 ? n : 0, 1e-3);
  fill(l.history(), static_cast<std::size_t>(l.n_history) * n, 1e-3);
}

}  // namespace

template <int dim>
SphScene<dim> read_sph_scene(const Registries& registries, const Parameters& scene,
                             std::vector<SphMaterial> materials) {
  SphScene<dim> b;
  read_model<dim>(registries, scene, b.options);
  set_materials<dim>(scene.section("sph"), std::move(materials), b.options);
  read_blocks(scene, b);
  read_tracks_and_probes(scene, b);
  read_run_options(registries, scene, b);
  read_resample(scene, b);
  read_impact(scene, b);
  set_tolerances(b);
  return b;
}

template SphScene<2> read_sph_scene<2>(const Registries&, const Parameters&, std::vector<SphMaterial>);
template SphScene<3> read_sph_scene<3>(const Registries&, const Parameters&, std::vector<SphMaterial>);

}  // namespace xefg
