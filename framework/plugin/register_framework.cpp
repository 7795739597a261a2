#include "framework/plugin/registries.hpp"
#include "framework/run/expression_exact.hpp"

#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"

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

struct FeKind {
  const char* name;
  const char* description;
  CellType type;
  int default_points;
  int order;
};

constexpr FeKind fe_kinds[] = {
    {"fem-t3", "linear triangles (T3), 1-point rule", CellType::T3, 1, 1},
    {"fem-t6", "quadratic triangles (T6), 3-point rule", CellType::T6, 2, 2},
    {"fem-q4", "bilinear quadrilaterals (Q4), 2x2 Gauss", CellType::Q4, 2, 1},
    {"fem-q9", "biquadratic quadrilaterals (Q9), 3x3 Gauss", CellType::Q9, 3, 2},
    {"fem-h8", "trilinear hexahedra (H8), 2x2x2 Gauss", CellType::H8, 2, 1},
};

}  // namespace

MethodInfo fem_method(const std::string& name, int gauss_points) {
  for (const FeKind& k : fe_kinds) {
    if (name != k.name) continue;
    MethodInfo m;
    m.name = name;
    m.cell_type = k.type;
    m.gauss_points = gauss_points > 0 ? gauss_points : k.default_points;
    m.order = k.order;
    // One dimension each: the cell type decides (H8 is 3D, the others 2D).
    const int points = m.gauss_points;
    if (cell_info(k.type).ref_dim == 2) {
      m.make_2d = [](const Mesh<2>& mesh) { return std::make_unique<LagrangeFE<2>>(mesh); };
      m.make_scheme_2d = [points](const Mesh<2>& mesh) {
        return std::make_unique<MeshGauss<2>>(MeshGauss<2>::with_points_per_direction(mesh, points));
      };
    } else {
      m.make_3d = [](const Mesh<3>& mesh) { return std::make_unique<LagrangeFE<3>>(mesh); };
      m.make_scheme_3d = [points](const Mesh<3>& mesh) {
        return std::make_unique<MeshGauss<3>>(MeshGauss<3>::with_points_per_direction(mesh, points));
      };
    }
    m.options = {{"gauss_points", m.gauss_points}};
    return m;
  }
  throw InputError("unknown FE method '" + name + "'; known: fem-h8, fem-q4, fem-q9, fem-t3, fem-t6");
}

void register_framework(Registries& r) {
  for (const FeKind& k : fe_kinds) {
    const std::string name = k.name;
    r.methods.add(
        name, k.description, fe_method_schema(k.description, k.default_points),
        [name](const Registries&, const Parameters& p) { return fem_method(name, p.get_int_as<int>("gauss_points")); });
  }
  auto solver = [](std::string n) { return [n](const MatrixTraits& traits) { return make_linear_solver(n, traits); }; };
  r.solvers.add("auto", "CHOLMOD for SPD systems, UMFPACK otherwise", Schema{}, solver("auto"));
  r.solvers.add("cholmod", "SuiteSparse CHOLMOD supernodal Cholesky (SPD only)", Schema{}, solver("cholmod"));
  r.solvers.add("umfpack", "SuiteSparse UMFPACK multifrontal LU (general, indefinite)", Schema{}, solver("umfpack"));
  r.solvers.add("klu", "SuiteSparse KLU sparse LU (general, indefinite)", Schema{}, solver("klu"));
  for (const BuiltinBcMethod& m : builtin_bc_methods()) r.bc_methods.add(m.name, m.description, Schema{}, m.factory);
  register_expression_exact(r);
  register_finite_strain_materials(r);
}

}  // namespace xefg
