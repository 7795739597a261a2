#include "meshfree/register_meshfree.hpp"

#include "framework/core/error.hpp"
#include "meshfree/efg/mls_basis.hpp"

namespace xefg {

MethodInfo efg_method(const MlsOptions& o, const std::string& integration, const DomainSchemeMakers& schemes,
                      const DomainIntegrationInput& input) {
  MethodInfo m;
  m.name = "efg";
  m.cell_type = CellType::Q4;
  m.gauss_points = input.gauss_points;
  m.order = o.basis_order;
  m.mesh_free = true;
  m.make_2d = [o](const Mesh<2>& mesh) -> std::unique_ptr<Approximation<2>> { return Mls<2>::on_mesh_nodes(mesh, o); };
  m.make_3d = [o](const Mesh<3>& mesh) -> std::unique_ptr<Approximation<3>> { return Mls<3>::on_mesh_nodes(mesh, o); };
  m.make_scheme_2d = schemes.make_2d;
  m.make_scheme_3d = schemes.make_3d;
  if (!m.make_scheme_2d) m.make_2d = nullptr;  // a rule for one dimension only
  if (!m.make_scheme_3d) m.make_3d = nullptr;
  m.options = {{"basis_order", o.basis_order},
               {"dilation", o.dilation},
               {"kernel", to_string(o.kernel)},
               {"support", o.rectangular ? "rectangular" : "circular"},
               {"gauss_points", input.gauss_points},
               {"integration", integration},
               {"spacing", o.mean_spacing ? "mean" : "largest"}};
  if (integration == "background") m.options["background_size"] = input.background_size;
  return m;
}

MethodInfo efg_method(const MlsOptions& o, int gauss_points, const std::string& integration, double background_size) {
  Registry<DomainIntegrationFactory> built_in("domain integration");
  register_domain_integrations(built_in);
  const DomainIntegrationInput input{gauss_points, background_size};
  return efg_method(o, integration, built_in.get(integration).factory(input), input);
}

void register_meshfree(Registries& r) {
  register_sph_choices(r);
  register_domain_integrations(r.domain_integrations);
  Schema s("element-free Galerkin: MLS shape functions on the nodes, Gauss on background cells");
  std::string orders;
  for_each_basis(MlsBases{}, [&](auto b) {
    orders += (orders.empty() ? "" : ", ") + std::to_string(decltype(b)::order) + " " + std::string(decltype(b)::name);
  });
  s.add_int("basis_order", 1, "MLS basis order: " + orders).range(1, max_mls_basis_order);
  s.add_double("dilation", 2.0, "support radius / nodal spacing (LS-DYNA DX, DY)", "1").range(1.0, 6.0);
  s.add_string("kernel", "cubic_spline", "weight function").choices(kernel_names());
  s.add_string("support", "rectangular", "support shape").choices({"rectangular", "circular"});
  s.add_string("spacing", "largest",
               "nodal spacing per direction for the supports: the largest or the mean extent of the node's cells "
               "(mean: graded meshes, e.g. adaptive refinement)")
      .choices({"largest", "mean"});
  s.add_int("gauss_points", 4, "Gauss points per direction per background cell").range(1, 12);
  s.add_string("integration", "gauss",
               "domain integration (xefg list: domain integrations): Gauss on the node cells, Gauss on a background "
               "grid (outside cells culled, cut cells clipped), stabilised conforming nodal integration (Chen et al. "
               "2001), quadratically consistent 3-point integration on the node triangles (qc3, Duan et al. 2012: "
               "smoothed gradients, the quadratic patch test to round-off; T3 meshes, 2D), direct nodal (unstable; "
               "kept to show the failure), or a plugin's rule")
      .choices_from(r.domain_integrations.names_function());
  s.add_double("background_size", 0.0, "background-grid cell size (integration = background); 0: mean node-cell size",
               "m")
      .non_negative();
  r.methods.add(
      "efg", "element-free Galerkin (MLS), linear or quadratic basis", std::move(s),
      [](const Registries& registries, const Parameters& p) {
        MlsOptions o;
        o.basis_order = p.get_int_as<int>("basis_order");
        o.dilation = p.get_double("dilation");
        o.kernel = parse_kernel(p.get_string("kernel"));
        o.rectangular = p.get_string("support") == "rectangular";
        o.mean_spacing = p.get_string("spacing") == "mean";
        const DomainIntegrationInput input{p.get_int_as<int>("gauss_points"), p.get_double("background_size")};
        const std::string& integration = p.get_string("integration");
        return efg_method(o, integration, registries.domain_integrations.get(integration).factory(input), input);
      });
}

}  // namespace xefg
