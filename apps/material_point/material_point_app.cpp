//                          xefg app: material-point
// Sample run:   xefg run apps/material_point/neo-hookean-compression.toml --out out/material-point
// Description:  One material point of any registered finite-strain material ([material] type =
//               "j2", "neo-hookean" or a plugin's) driven through a homogeneous deformation:
//               the axial stretch F_xx from 1 to loading.stretch in equal steps, in uniaxial
//               strain (F_yy = F_zz = 1) or uniaxial stress (P_yy = P_zz = 0 by Newton on the
//               material's tangent). The summary holds the stress path (Cauchy stress, stretches
//               and the named history after each step) and, in errors, the largest relative
//               deviation of the material's dual tangent ∂P/∂F from central differences of its
//               stress: a check of a new law, a plugin's included, without a line of the core.
#include "apps/material_point/material_point_path.hpp"
#include "apps/register_apps.hpp"
#include "framework/run/finite_strain_material_section.hpp"

namespace xefg::apps {

namespace {

nlohmann::json path_summary(const FiniteStrainMaterial& material, const MaterialPointPath& path) {
  nlohmann::json states = nlohmann::json::array();
  double deviation = 0.0;
  for (const MaterialPointState& s : path.states) {
    nlohmann::json history = nlohmann::json::object();
    for (int i = 0; i < material.history_size(); ++i)
      history[material.history_names()[static_cast<std::size_t>(i)]] = s.history[static_cast<std::size_t>(i)];
    states.push_back({{"stretch", s.stretch},
                      {"stretches", {s.principal_stretches[0], s.principal_stretches[1], s.principal_stretches[2]}},
                      {"cauchy_xx", s.cauchy(0, 0)},
                      {"cauchy_yy", s.cauchy(1, 1)},
                      {"cauchy_zz", s.cauchy(2, 2)},
                      {"tangent_fd_deviation", s.tangent_deviation},
                      {"lateral_iterations", s.iterations},
                      {"history", history}});
    deviation = std::max(deviation, s.tangent_deviation);
  }
  nlohmann::json summary{{"status", path.failure.empty() ? "ok" : "failed"},
                         {"material", material.name()},
                         {"history_names", material.history_names()},
                         {"path", states},
                         {"errors", {{"tangent_fd_deviation", deviation}}}};
  if (!path.failure.empty()) summary["error"] = path.failure;
  return summary;
}

}  // namespace

void register_material_point(Registries& r) {
  Schema s("one material point of a finite-strain material under homogeneous uniaxial loading");
  add_finite_strain_material_section(s, r);
  Schema l("the homogeneous deformation path");
  l.add_string("mode", "uniaxial_strain", "uniaxial_strain: F = diag(s, 1, 1); uniaxial_stress: P_yy = P_zz = 0")
      .choices({"uniaxial_strain", "uniaxial_stress"});
  l.add_double("stretch", 0.5, "final axial stretch F_xx (below 1: compression)").positive();
  l.add_int("steps", 10, "equal stretch increments").range(1, 100000);
  l.add_double("fd_step", 1e-6, "central-difference step on each component of F").range_exclusive(0.0, 0.1);
  s.add_section("loading", l, "loading");
  r.apps.add("material-point", "a finite-strain material through uniaxial stress or strain, tangent vs FD",
             std::move(s), [&r](const Parameters& p, const RunContext&) {
               const auto material = read_finite_strain_material(r, p.section("material"));
               const Parameters& l = p.section("loading");
               MaterialPointOptions o;
               o.loading = l.get_string("mode") == "uniaxial_stress" ? MaterialPointLoading::UniaxialStress
                                                                     : MaterialPointLoading::UniaxialStrain;
               o.final_stretch = l.get_double("stretch");
               o.steps = l.get_int_as<int>("steps");
               o.fd_step = l.get_double("fd_step");
               return path_summary(*material, run_material_point(*material, o));
             });
}

}  // namespace xefg::apps
