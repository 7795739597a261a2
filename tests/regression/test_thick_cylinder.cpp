// Axisymmetric Lamé cylinder: the radial displacement matches the exact solution (within
// 1e-3 relative on a 16×4 Q4 mesh; Q9 much closer), and the error falls under refinement.
#include <gtest/gtest.h>

#include "apps/thick_cylinder/thick_cylinder.hpp"

namespace xefg::apps {
namespace {

TEST(ThickCylinder, AxisymmetricRadialDisplacementMatchesLame) {
  ThickCylinderOptions o;
  const auto q4 = run_thick_cylinder(o);
  EXPECT_LT(q4["errors"]["max_ur_rel"].get<double>(), 1e-3);
  o.method = "fem-q9";
  o.nr = 8, o.nz = 2;
  const auto q9 = run_thick_cylinder(o);
  EXPECT_LT(q9["errors"]["max_ur_rel"].get<double>(), 1e-4);
}

TEST(ThickCylinder, EnergyErrorConvergesUnderRefinement) {
  ThickCylinderOptions o;
  o.nr = 8, o.nz = 2;
  const double coarse = run_thick_cylinder(o)["errors"]["energy_rel"].get<double>();
  o.nr = 16, o.nz = 4;
  const double fine = run_thick_cylinder(o)["errors"]["energy_rel"].get<double>();
  EXPECT_NEAR(std::log2(coarse / fine), 1.0, 0.15);
}

TEST(ThickCylinder, WeakBcMethodsGiveTheSameCylinder) {
  ThickCylinderOptions o;
  for (const std::string m : {"lagrange", "nitsche"}) {
    o.bc.method = m;
    EXPECT_LT(run_thick_cylinder(o)["errors"]["max_ur_rel"].get<double>(), 1e-3) << m;
  }
}

}  // namespace
}  // namespace xefg::apps
