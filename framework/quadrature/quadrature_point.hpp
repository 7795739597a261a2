// A weighted integration point in physical space. JxW already contains the reference weight
// times the Jacobian of the map (volume, or surface measure for boundary points); model
// factors such as 2πr for axisymmetry are applied by integrands, not here.
#pragma once

#include "framework/approx/approximation.hpp"

namespace xefg {

template <int dim>
struct QuadraturePoint {
  Vec<dim> x = Vec<dim>::Zero();
  double JxW = 0.0;
  PointHint<dim> hint;                 ///< cell of the generating mesh and reference coordinates
  Vec<dim> normal = Vec<dim>::Zero();  ///< unit outward normal (boundary points only)
  Vec<dim> face_s = Vec<dim>::Zero();  ///< facet reference coordinates (boundary points only)
  Index facet = -1;                    ///< index within the boundary group (boundary points only)
};

}  // namespace xefg
