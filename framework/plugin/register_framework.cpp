#include "framework/plugin/registries.hpp"

namespace xefg {
namespace {

Schema fe_method_schema(const char* description, int default_points) {
  Schema s(description);
  s.add_int("gauss_points", 0,
            "Gauss points per direction (quads) or rule degree 2n-1 (triangles); 0 = element default (" +
                std::to_string(default_points) + ")")
      .range(0, 10);
  return s;
}

void add_fe_method(Registries& r, const char* name, const char* description, CellType type, int default_points) {
  r.methods.add(name, description, fe_method_schema(description, default_points),
                [type, default_points](const Parameters& p) {
                  const auto n = static_cast<int>(p.get_int("gauss_points"));
                  return MethodInfo{type, n > 0 ? n : default_points};
                });
}

}  // namespace

void register_framework(Registries& r) {
  add_fe_method(r, "fem-t3", "linear triangles (T3), 1-point rule", CellType::T3, 1);
  add_fe_method(r, "fem-t6", "quadratic triangles (T6), 3-point rule", CellType::T6, 2);
  add_fe_method(r, "fem-q4", "bilinear quadrilaterals (Q4), 2x2 Gauss", CellType::Q4, 2);
  add_fe_method(r, "fem-q9", "biquadratic quadrilaterals (Q9), 3x3 Gauss", CellType::Q9, 3);
  auto name_only = [](std::string n) { return [n] { return n; }; };
  r.solvers.add("auto", "CHOLMOD for SPD systems, UMFPACK otherwise", Schema{}, name_only("auto"));
  r.solvers.add("cholmod", "SuiteSparse CHOLMOD supernodal Cholesky (SPD only)", Schema{}, name_only("cholmod"));
  r.solvers.add("umfpack", "SuiteSparse UMFPACK multifrontal LU (general, indefinite)", Schema{}, name_only("umfpack"));
  r.solvers.add("klu", "SuiteSparse KLU sparse LU (general, indefinite)", Schema{}, name_only("klu"));
  r.bc_methods.add("direct", "nodal values fixed by elimination (interpolating bases only)", Schema{}, name_only("direct"));
  r.bc_methods.add("penalty", "penalty term beta * int v.(u-g), beta = penalty_factor * E / h", Schema{}, name_only("penalty"));
  r.bc_methods.add("nitsche", "symmetric Nitsche, beta = nitsche_factor * E / h", Schema{}, name_only("nitsche"));
  r.bc_methods.add("lagrange", "Lagrange multipliers on the boundary facets' trace basis (indefinite)", Schema{},
                   name_only("lagrange"));
}

}  // namespace xefg
