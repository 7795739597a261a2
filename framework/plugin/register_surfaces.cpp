// The shells' built-in surfaces and the plates' slope conditions as registry entries: a scene's
// [surface] type and [bc] slope select them by name, and a plugin adds its own beside them.
#include "framework/assembly/kirchhoff_plate.hpp"
#include "framework/io/scene_expressions.hpp"
#include "framework/plugin/registries.hpp"
#include "framework/surface/parametric_surface.hpp"

namespace xefg {

namespace {

Schema radius_schema(const std::string& what) {
  Schema s(what);
  s.required_double("radius", "radius R", "m").positive();
  return s;
}

}  // namespace

void register_surfaces(Registries& r) {
  r.surfaces.add("cylinder", "a cylinder about the x axis: X = (xi1, R sin(xi2/R), R cos(xi2/R)), xi2 = R theta",
                 radius_schema("a cylinder of radius R about the x axis"),
                 [](const Parameters& p) { return cylinder_surface(p.get_double("radius")); });
  r.surfaces.add("sphere",
                 "a sphere about the origin: X = R (cos psi cos theta, cos psi sin theta, sin psi), xi = (R theta, "
                 "R psi); regular for |psi| < 90 degrees",
                 radius_schema("a sphere of radius R about the origin"),
                 [](const Parameters& p) { return sphere_surface(p.get_double("radius")); });
  r.surfaces.add("plane", "the plane X = (xi1, xi2, 0)", Schema("the plane z = 0"),
                 [](const Parameters&) { return plane_surface(); });
  Schema expression("X(xi) from three expressions of the parameters x, y, derivatives by central differences");
  for (const char* c : {"x", "y", "z"})
    expression.add_string(c, "0", std::string("X's ") + c + " as an expression of the parameters x, y [m]")
        .expression();
  expression.add_double("step", 1e-3, "the central-difference step of the derivatives", "m").positive();
  r.surfaces.add("expression", "a general map X(x, y) given by three expressions", std::move(expression),
                 [](const Parameters& p) {
                   return expression_surface({expression_of(p, "x"), expression_of(p, "y"), expression_of(p, "z")},
                                             p.get_double("step"));
                 });

  Schema nitsche("symmetric Nitsche terms for the slope (no extra rows)");
  nitsche.add_double("nitsche_factor", 100.0, "beta of the slope's Nitsche penalty beta D / h", "1").greater_than(0.0);
  r.slope_conditions.add("nitsche", "symmetric Nitsche terms on the clamped edges: no rows beside w's",
                         std::move(nitsche), SlopeCondition::Nitsche);
  r.slope_conditions.add("lagrange",
                         "Lagrange multipliers for the slope beside the w ones (can outnumber the MLS trace near "
                         "the edge at small supports)",
                         Schema("slope multipliers on the clamped edges' facets"), SlopeCondition::Lagrange);
}

}  // namespace xefg
