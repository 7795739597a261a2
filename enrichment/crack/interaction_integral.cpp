#include "enrichment/crack/interaction_integral.hpp"

#include "enrichment/crack/near_tip_field.hpp"
#include "framework/core/error.hpp"
#include "framework/quadrature/point_values.hpp"

namespace xefg {

namespace {

// σ (tensor) of a 2D displacement gradient under the model's D.
Mat<2> stress_of(const VoigtMatrix& D, const Mat<2>& G) {
  VoigtVector e(3);
  e << G(0, 0), G(1, 1), G(0, 1) + G(1, 0);
  const VoigtVector s = D * e;
  Mat<2> sigma;
  sigma << s[0], s[2], s[2], s[1];
  return sigma;
}

}  // namespace

FractureParameters interaction_integral(const Field<2>& field, const QuadratureScheme<2>& scheme, ElasticModel model,
                                        const IsotropicElastic& material, const TipFrame& tip, double radius) {
  if (!(radius > 0.0)) throw InputError("interaction integral: the q-domain radius must be positive");
  const Approximation<2>& approx = field.approximation();
  const Index n_nodal = approx.n_nodal_basis();
  std::vector<double> q(static_cast<std::size_t>(n_nodal), 0.0);
  FractureParameters out;
  out.q_radius = radius;
  for (Index I = 0; I < n_nodal; ++I)
    if ((approx.basis_node(I) - tip.origin).norm() < radius) q[static_cast<std::size_t>(I)] = 1.0, ++out.q_nodes;
  if (out.q_nodes == 0)
    throw InputError("interaction integral: no node lies within the q-domain radius " + std::to_string(radius) +
                     " of the tip; give a radius of a few cell sizes");
  const VoigtMatrix D = material.stiffness(model);
  const NearTipField mode_one(material, model, 1.0, 0.0), mode_two(material, model, 0.0, 1.0);
  Mat<2> R;
  R.row(0) = tip.e1.transpose();
  R.row(1) = tip.e2.transpose();
  double I1 = 0.0, I2 = 0.0, J = 0.0;
  PointValues<2> pv;
  ShapeSet<2> shapes;
  Vector values;
  Matrix grads;
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.reinit(c, approx, pv);
    // Skip cells where q is constant (all q = 0 or all q = 1 among the cell's nodal functions).
    double q_min = 1.0, q_max = 0.0;
    for (const Index id : pv.basis_ids())
      if (id < n_nodal)
        q_min = std::min(q_min, q[static_cast<std::size_t>(id)]),
        q_max = std::max(q_max, q[static_cast<std::size_t>(id)]);
    if (q_min == q_max) continue;
    const auto ids = pv.basis_ids();
    for (int p = 0; p < pv.n_points(); ++p) {
      Vec<2> dq = Vec<2>::Zero();
      shapes.clear();
      for (int i = 0; i < pv.n_shapes(); ++i) {
        const Index id = ids[static_cast<std::size_t>(i)];
        if (id < n_nodal) dq += q[static_cast<std::size_t>(id)] * pv.grad(i, p);
        shapes.ids.push_back(id);
        shapes.values.push_back(pv.shape(i, p));
        shapes.grads.push_back(pv.grad(i, p));
      }
      field.evaluate_components(shapes, values, grads);
      const Mat<2> G = R * Mat<2>(grads) * R.transpose();  // local gradient
      const Mat<2> sigma = stress_of(D, G);                // D is isotropic: the same in any frame
      const Vec<2> dq_local = R * dq;
      const Vec<2> x_local = tip.local(pv.x(p));
      const double w = pv.JxW(p);
      // J: σ_ij u_i,1 q_,j − W q_,1
      const double W = 0.5 * (sigma.array() * (0.5 * (G + G.transpose())).array()).sum();
      J += w * ((sigma * dq_local).dot(G.col(0)) - W * dq_local[0]);
      for (int mode = 0; mode < 2; ++mode) {
        Vec<2> ua;
        Mat<2> Ga;
        (mode == 0 ? mode_one : mode_two).local(x_local, ua, Ga);
        const Mat<2> sa = stress_of(D, Ga);
        const double W12 = (sigma.array() * (0.5 * (Ga + Ga.transpose())).array()).sum();
        const double integrand = (sigma * dq_local).dot(Ga.col(0)) + (sa * dq_local).dot(G.col(0)) - W12 * dq_local[0];
        (mode == 0 ? I1 : I2) += w * integrand;
      }
    }
  }
  const double Ep = effective_modulus(material, model);
  out.K_I = 0.5 * Ep * I1;
  out.K_II = 0.5 * Ep * I2;
  out.J = J;
  out.J_from_K = (out.K_I * out.K_I + out.K_II * out.K_II) / Ep;
  return out;
}

FractureParameters symmetric_half_interaction_integral(const Field<2>& field, const QuadratureScheme<2>& scheme,
                                                       ElasticModel model, const IsotropicElastic& material,
                                                       const TipFrame& tip, double radius) {
  FractureParameters out = interaction_integral(field, scheme, model, material, tip, radius);
  out.K_I *= 2.0;
  out.K_II = 0.0;
  out.J *= 2.0;
  out.J_from_K = out.K_I * out.K_I / effective_modulus(material, model);
  return out;
}

}  // namespace xefg
