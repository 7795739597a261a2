#include "framework/run/plate_run.hpp"

#include <cmath>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/edge_multipliers.hpp"
#include "framework/assembly/multiplier_system.hpp"
#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"
#include "framework/core/timer.hpp"

namespace xefg {

namespace {

// The supports as edge constraints (edge_multipliers.hpp): w on every supported edge, the slope
// ∂w/∂n on clamped edges when it is imposed by multipliers. Groups: the edges' indices.
std::vector<EdgeConstraint> plate_constraints(const std::vector<PlateEdge>& edges, bool slope_rows) {
  std::vector<EdgeConstraint> out;
  const auto one = [](const Vec<2>&) { return Vec<3>(Vec<3>::UnitX()); };
  for (std::size_t e = 0; e < edges.size(); ++e) {
    out.push_back({edges[e].boundary, false, one, edges[e].deflection, static_cast<int>(e)});
    if (slope_rows && edges[e].clamped)
      out.push_back({edges[e].boundary, true, one, edges[e].slope, static_cast<int>(e)});
  }
  return out;
}

}  // namespace

PlateRun::PlateRun(const Mesh<2>& mesh, const Approximation<2>& approximation, const QuadratureScheme<2>& scheme,
                   PlateSpec spec)
    : mesh_(mesh), approximation_(approximation), scheme_(scheme), spec_(std::move(spec)) {
  if (!approximation.provides_hessians())
    throw InputError("the plate needs second derivatives of the shape functions, which '" + approximation.name() +
                     "' does not provide: use efg with basis_order = 2");
  std::vector<std::string> known;
  for (const auto& [name, facets] : mesh.boundaries) known.push_back(name);
  for (const PlateEdge& e : spec_.edges)
    if (!mesh.boundaries.contains(e.boundary)) throw InputError(unknown_name_message("boundary", e.boundary, known));
  Stopwatch clock;
  const DofMap dofs(approximation.n_basis(), 1);
  Assembler<2> assembler(approximation, dofs);
  // The clamped edges' facet rules (Nitsche's slope terms couple what their points see).
  std::vector<std::unique_ptr<FacetGauss<2>>> clamped_rules;
  std::vector<const PlateEdge*> clamped_edges;
  std::vector<const QuadratureScheme<2>*> schemes{&scheme};
  if (spec_.slope == SlopeCondition::Nitsche)
    for (const PlateEdge& e : spec_.edges)
      if (e.clamped) {
        clamped_rules.push_back(std::make_unique<FacetGauss<2>>(mesh, e.boundary, spec_.boundary_degree));
        clamped_edges.push_back(&e);
        schemes.push_back(clamped_rules.back().get());
      }
  assembler.build_pattern(schemes);
  LinearSystem sys;
  sys.K = assembler.make_matrix();
  sys.f = Vector::Zero(dofs.n_field_dofs());
  sys.n_field_dofs = dofs.n_field_dofs();
  const KirchhoffPlate plate(spec_.section);
  assembler.add(scheme, plate, &sys.K, nullptr);
  if (spec_.pressure) assembler.add(scheme, PlateLoad(spec_.pressure), nullptr, &sys.f);
  // The load's resultant: ∫ q (Σ φ_I = 1, so Σ_I f_I) plus the point loads.
  load_resultant_ = sys.f.sum();
  ShapeSet<2> at_point;
  for (const PlatePointLoad& load : spec_.point_loads) {
    approximation.evaluate(load.at, {}, at_point);
    for (int k = 0; k < at_point.size(); ++k)
      sys.f[at_point.ids[static_cast<std::size_t>(k)]] += load.force * at_point.values[static_cast<std::size_t>(k)];
    load_resultant_ += load.force;
  }
  const SparseMatrix K = sys.K;  // for the energy ½ wᵀ K w (bending only)
  for (std::size_t e = 0; e < clamped_rules.size(); ++e)
    assembler.add(*clamped_rules[e], PlateSlopeNitsche(spec_.section, spec_.nitsche_factor, clamped_edges[e]->slope),
                  &sys.K, &sys.f);
  const EdgeRows rows = edge_multiplier_rows(mesh, approximation, dofs,
                                             plate_constraints(spec_.edges, spec_.slope == SlopeCondition::Lagrange),
                                             spec_.boundary_degree);
  n_multipliers_ = rows.n_rows();
  // Without an essential edge the plate floats (rigid w = a + b x + c y): K is singular.
  if (n_multipliers_ == 0)
    throw InputError("the plate has no clamped or simply supported edge ([[support]]): it can move as a rigid body");
  SparseMatrix G(n_multipliers_, sys.K.cols());
  G.setFromTriplets(rows.g.begin(), rows.g.end());
  assembly_s_ = clock.lap();
  const ConstrainedSolution solved =
      solve_with_multipliers(sys, G, Eigen::Map<const Vector>(rows.q.data(), n_multipliers_), spec_.solver, 2);
  solve_s_ = clock.lap();
  solver_name_ = solved.solver;
  constraint_iterations_ = solved.iterations;
  w_ = solved.u;
  strain_energy_ = 0.5 * w_.dot(K * w_);
  reactions_.assign(spec_.edges.size(), 0.0);
  for (Index r = 0; r < n_multipliers_; ++r) {
    const auto k = static_cast<std::size_t>(r);
    reactions_[static_cast<std::size_t>(rows.group_of[k])] += solved.lambda[r] * rows.force_weight[k][0];
  }
}

double PlateRun::deflection(const Vec<2>& x) const {
  thread_local ShapeSet<2> s;  // reused: one evaluation per output node, no allocation after the first
  approximation_.evaluate(x, {}, s);
  double w = 0.0;
  for (int k = 0; k < s.size(); ++k)
    w += s.values[static_cast<std::size_t>(k)] * w_[s.ids[static_cast<std::size_t>(k)]];
  return w;
}

Eigen::Vector3d PlateRun::moments(const Vec<2>& x) const {
  thread_local ShapeTable<2> t;  // reused, as in deflection
  const PointHint<2> hint;
  approximation_.evaluate_group_hessians(std::span<const Vec<2>>(&x, 1), std::span<const PointHint<2>>(&hint, 1), t);
  Mat<2> h = Mat<2>::Zero();
  for (std::size_t k = 0; k < t.ids.size(); ++k) h += w_[t.ids[k]] * t.hessians[k];
  return -(spec_.section.bending_matrix() * Eigen::Vector3d(h(0, 0), h(1, 1), 2.0 * h(0, 1)));
}

PlateErrors PlateRun::errors(const PlateExact& exact) const {
  // On the domain rule, with the second derivatives: Σ_q JxW (w − w_h)² and κ(e)ᵀ D_b κ(e).
  const Eigen::Matrix3d d = spec_.section.bending_matrix();
  PointValues<2> pv;
  pv.request_hessians(true);
  double e2 = 0.0, w2 = 0.0, ee = 0.0, we = 0.0;
  for (Index c = 0; c < scheme_.n_cells(); ++c) {
    scheme_.reinit(c, approximation_, pv);
    for (int q = 0; q < pv.n_points(); ++q) {
      double wh = 0.0;
      Mat<2> hh = Mat<2>::Zero();
      for (int i = 0; i < pv.n_shapes(); ++i) {
        const double wi = w_[pv.basis_ids()[static_cast<std::size_t>(i)]];
        wh += wi * pv.shape(i, q);
        hh += wi * pv.hessian(i, q);
      }
      const double w = exact.w(pv.x(q));
      const Mat<2> h = exact.hessian(pv.x(q));
      const Eigen::Vector3d k(h(0, 0), h(1, 1), 2.0 * h(0, 1));
      const Eigen::Vector3d ke = k - Eigen::Vector3d(hh(0, 0), hh(1, 1), 2.0 * hh(0, 1));
      e2 += pv.JxW(q) * (w - wh) * (w - wh);
      w2 += pv.JxW(q) * w * w;
      ee += pv.JxW(q) * ke.dot(d * ke);
      we += pv.JxW(q) * k.dot(d * k);
    }
  }
  PlateErrors out;
  out.l2 = std::sqrt(e2);
  out.l2_relative = w2 > 0.0 ? out.l2 / std::sqrt(w2) : out.l2;
  out.energy = std::sqrt(ee);
  out.energy_relative = we > 0.0 ? out.energy / std::sqrt(we) : out.energy;
  return out;
}

double PlateRun::reaction(const std::string& boundary) const {
  double r = 0.0;
  for (std::size_t e = 0; e < spec_.edges.size(); ++e)
    if (spec_.edges[e].boundary == boundary) r += reactions_[e];
  return r;
}

nlohmann::json PlateRun::summary() const {
  nlohmann::json s;
  s["dofs"] = n_dofs();
  s["multipliers"] = n_multipliers_;
  s["strain_energy"] = strain_energy_;
  s["load_resultant"] = load_resultant_;
  double total = 0.0;
  for (std::size_t e = 0; e < spec_.edges.size(); ++e) {
    s["reactions"][spec_.edges[e].boundary] = reactions_[e];
    total += reactions_[e];
  }
  s["reaction_imbalance"] = std::abs(total - load_resultant_) / std::max(std::abs(load_resultant_), 1e-300);
  s["bending_stiffness"] = spec_.section.bending_stiffness();
  s["solver"] = solver_name_;
  s["multiplier_iterations"] = constraint_iterations_;
  s["slope_method"] = to_string(spec_.slope);
  s["timings"]["assembly_s"] = assembly_s_;
  s["timings"]["solve_s"] = solve_s_;
  return s;
}

}  // namespace xefg
