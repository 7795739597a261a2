#include "framework/materials/neo_hookean.hpp"

namespace xefg {

template <class Scalar>
Mat3Of<Scalar> NeoHookeanLaw::kirchhoff_stress(const Mat3Of<Scalar>& F, const double*, double*) const {
  using std::log;
  const double E = elastic.youngs_modulus, nu = elastic.poisson_ratio;
  const double mu = E / (2.0 * (1.0 + nu)), lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  Mat3Of<Scalar> tau = (F * F.transpose()) * Scalar(mu);
  const Scalar volumetric = lambda * log(det3(F));
  for (int i = 0; i < 3; ++i) tau(i, i) += volumetric - mu;
  return tau;
}

template Mat<3> NeoHookeanLaw::kirchhoff_stress<double>(const Mat<3>&, const double*, double*) const;
template Mat3Of<Dual<6>> NeoHookeanLaw::kirchhoff_stress<Dual<6>>(const Mat3Of<Dual<6>>&, const double*, double*) const;
template Mat3Of<Dual<10>> NeoHookeanLaw::kirchhoff_stress<Dual<10>>(const Mat3Of<Dual<10>>&, const double*,
                                                                    double*) const;

}  // namespace xefg
