#include "framework/run/shell_run.hpp"

#include <cmath>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/multiplier_system.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"

namespace xefg {

ShellRun::ShellRun(const Mesh<2>& mesh, const ParametricSurface& surface, const Approximation<2>& approximation,
                   const QuadratureScheme<2>& scheme, ShellSpec spec)
    : approximation_(approximation), spec_(std::move(spec)) {
  if (!approximation.provides_hessians())
    throw InputError("the shell needs second derivatives of the shape functions, which '" + approximation.name() +
                     "' does not provide: use efg with basis_order = 2");
  Stopwatch clock;
  const DofMap dofs(approximation.n_basis(), 3);
  Assembler<2> assembler(approximation, dofs);
  assembler.build_pattern({&scheme});
  LinearSystem sys;
  sys.K = assembler.make_matrix();
  sys.f = Vector::Zero(dofs.n_field_dofs());
  sys.n_field_dofs = dofs.n_field_dofs();
  assembler.add(scheme, KirchhoffLoveShell(surface, spec_.section), &sys.K, nullptr);
  if (spec_.surface_load) assembler.add(scheme, ShellSurfaceLoad(surface, spec_.surface_load), nullptr, &sys.f);
  ShapeSet<2> at_point;
  for (const ShellPointLoad& load : spec_.point_loads) {
    approximation.evaluate(load.at, {}, at_point);
    for (int i = 0; i < at_point.size(); ++i)
      for (int k = 0; k < 3; ++k)
        sys.f[dofs.dof(at_point.ids[static_cast<std::size_t>(i)], k)] +=
            load.force[k] * at_point.values[static_cast<std::size_t>(i)];
  }
  for (Index i = 0; i < dofs.n_basis(); ++i)
    for (int k = 0; k < 3; ++k) load_resultant_[k] += sys.f[dofs.dof(i, k)];
  const SparseMatrix K = sys.K;
  EdgeRows rows = edge_multiplier_rows(mesh, approximation, dofs, spec_.constraints, spec_.boundary_degree);
  add_point_rows(approximation, dofs, spec_.point_constraints, rows);
  n_multipliers_ = rows.n_rows();
  if (n_multipliers_ == 0) throw InputError("the shell has no supported edge: it can move as a rigid body");
  SparseMatrix G(n_multipliers_, sys.K.cols());
  G.setFromTriplets(rows.g.begin(), rows.g.end());
  assembly_s_ = clock.lap();
  const ConstrainedSolution solved =
      solve_with_multipliers(sys, G, Eigen::Map<const Vector>(rows.q.data(), n_multipliers_), spec_.solver, 3);
  solve_s_ = clock.lap();
  solver_name_ = solved.solver;
  constraint_iterations_ = solved.iterations;
  u_ = solved.u;
  strain_energy_ = 0.5 * u_.dot(K * u_);
  reactions_.assign(spec_.group_names.size(), Vec<3>::Zero());
  for (Index r = 0; r < n_multipliers_; ++r) {
    const auto k = static_cast<std::size_t>(r);
    reactions_[static_cast<std::size_t>(rows.group_of[k])] += solved.lambda[r] * rows.force_weight[k];
  }
}

Vec<3> ShellRun::displacement(const Vec<2>& xi) const {
  thread_local ShapeSet<2> s;  // reused: one evaluation per output node, no allocation after the first
  approximation_.evaluate(xi, {}, s);
  Vec<3> u = Vec<3>::Zero();
  for (int i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k)
      u[k] += s.values[static_cast<std::size_t>(i)] * u_[3 * s.ids[static_cast<std::size_t>(i)] + k];
  return u;
}

nlohmann::json ShellRun::summary() const {
  nlohmann::json s;
  s["dofs"] = u_.size();
  s["multipliers"] = n_multipliers_;
  s["strain_energy"] = strain_energy_;
  s["load_resultant"] = {load_resultant_[0], load_resultant_[1], load_resultant_[2]};
  Vec<3> total = Vec<3>::Zero();
  for (std::size_t g = 0; g < reactions_.size(); ++g) {
    s["reactions"][spec_.group_names[g]] = {reactions_[g][0], reactions_[g][1], reactions_[g][2]};
    total += reactions_[g];
  }
  s["reaction_sum"] = {total[0], total[1], total[2]};
  s["solver"] = solver_name_;
  s["multiplier_iterations"] = constraint_iterations_;
  s["timings"]["assembly_s"] = assembly_s_;
  s["timings"]["solve_s"] = solve_s_;
  return s;
}

}  // namespace xefg
