#include "adaptivity/estimate/recovery_estimator.hpp"

#include <cmath>

#include "framework/core/error.hpp"
#include "framework/field/error_norms.hpp"

namespace xefg {

namespace {
/// The barycentric coordinates of x in cell c's corner triangle.
Vec<3> barycentric(const Mesh<2>& mesh, Index c, const Vec<2>& x) {
  const auto n = mesh.cell_nodes(c);
  const Vec<2> a = mesh.nodes[static_cast<std::size_t>(n[0])], b = mesh.nodes[static_cast<std::size_t>(n[1])],
               p = mesh.nodes[static_cast<std::size_t>(n[2])];
  Mat<2> m;
  m.col(0) = b - a, m.col(1) = p - a;
  const Vec<2> l = m.inverse() * (x - a);
  return {1.0 - l[0] - l[1], l[0], l[1]};
}
}  // namespace

double ErrorEstimate::relative() const {
  const double norm2 = energy2 + total2;
  return norm2 > 0.0 ? std::sqrt(total2 / norm2) : 0.0;
}

ErrorEstimate recovery_estimate(const Mesh<2>& mesh, const Field<2>& field, const QuadratureScheme<2>& scheme,
                                ElasticModel model, const MaterialMap& material) {
  if (mesh.cell_type != CellType::T3 && mesh.cell_type != CellType::T6)
    throw InputError("the recovery estimator needs a triangle mesh (T3 or T6), not " +
                     std::string(cell_info(mesh.cell_type).name));
  std::vector<VoigtMatrix> stiffness, compliance;
  for (const auto& m : material.materials) {
    stiffness.push_back(m.stiffness(model));
    compliance.push_back(stiffness.back().inverse());
  }
  const int n_sigma = n_strains(model);
  // σ_h at a point, and the cell's corner nodes.
  const auto stress = [&](Index c, const Vec<2>& x, const Vec<2>& u, const Mat<2>& g) {
    return VoigtVector(stiffness[static_cast<std::size_t>(material.id_at(c, x.data()))] *
                       voigt_strain<2>(model, u, g, x));
  };
  const auto corner = [&](Index c, int k) {
    return static_cast<std::size_t>(mesh.cell_nodes(c)[static_cast<std::size_t>(k)]);
  };
  // Lumped L2 projection onto the corner nodes.
  std::vector<VoigtVector> nodal(mesh.nodes.size(), VoigtVector::Zero(n_sigma));
  std::vector<double> weight(mesh.nodes.size(), 0.0);
  for_each_point<2>(field, scheme, [&](Index c, const Vec<2>& x, const Vec<2>& u, const Mat<2>& g, double JxW) {
    const Vec<3> l = barycentric(mesh, c, x);
    const VoigtVector s = stress(c, x, u, g);
    for (int k = 0; k < 3; ++k) {
      nodal[corner(c, k)] += JxW * l[k] * s;
      weight[corner(c, k)] += JxW * l[k];
    }
  });
  for (std::size_t v = 0; v < nodal.size(); ++v)
    if (weight[v] > 0.0) nodal[v] /= weight[v];
  ErrorEstimate out;
  out.cell_eta2.assign(static_cast<std::size_t>(mesh.n_cells()), 0.0);
  for_each_point<2>(field, scheme, [&](Index c, const Vec<2>& x, const Vec<2>& u, const Mat<2>& g, double JxW) {
    const Vec<3> l = barycentric(mesh, c, x);
    const VoigtVector s = stress(c, x, u, g);
    VoigtVector recovered = VoigtVector::Zero(n_sigma);
    for (int k = 0; k < 3; ++k) recovered += l[k] * nodal[corner(c, k)];
    const VoigtMatrix& C = compliance[static_cast<std::size_t>(material.id_at(c, x.data()))];
    const VoigtVector d = recovered - s;
    out.cell_eta2[static_cast<std::size_t>(c)] += JxW * d.dot(C * d);
    out.energy2 += JxW * s.dot(C * s);
  });
  for (const double e : out.cell_eta2) out.total2 += e;
  return out;
}

}  // namespace xefg
