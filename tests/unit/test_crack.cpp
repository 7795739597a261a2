// The crack pieces of enrichment/ against independent oracles: level sets against hand
// geometry, branch-function and enriched gradients against central differences of their values,
// the near-tip field's stresses against the closed-form stresses of fracture.md (typed here, not
// taken from the code), the cut-cell and almost-polar rules against areas and a 1/√r integral
// computed by 1D adaptive Simpson, and the handling of bad cracks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

#include "enrichment/crack/crack_cells.hpp"
#include "enrichment/crack/crack_enrichment.hpp"
#include "enrichment/crack/crack_functions.hpp"
#include "enrichment/crack/crack_growth.hpp"
#include "enrichment/crack/crack_quadrature.hpp"
#include "enrichment/crack/near_tip_field.hpp"
#include "enrichment/interface/material_interface.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/enriched_block_scaling.hpp"
#include "framework/core/error.hpp"
#include "framework/materials/material_map.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {
namespace {

constexpr double pi = std::numbers::pi;

Mesh<2> square_mesh(int n, CellType type = CellType::T3) {
  BoxSpec<2> b;
  b.origin = Vec<2>(-0.5, -0.5);
  b.divisions = {n, n};
  b.cell_type = type;
  return structured_mesh(b);
}

TEST(Crack, LevelSetsOfAKinkedPolyline) {
  // (0,0) → (1,0) → (1,1): left of the direction is +.
  const Crack crack({Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1)}, true, true);
  EXPECT_NEAR(crack.phi(Vec<2>(0.5, 0.2)), 0.2, 1e-15);
  EXPECT_NEAR(crack.phi(Vec<2>(0.5, -0.3)), -0.3, 1e-15);
  EXPECT_NEAR(crack.phi(Vec<2>(0.7, 0.5)), 0.3, 1e-15);   // left of the vertical segment
  EXPECT_NEAR(crack.phi(Vec<2>(1.4, 0.5)), -0.4, 1e-15);  // right of it
  // Beyond the kink on the outside: distance to the vertex, outside = right side.
  EXPECT_NEAR(crack.phi(Vec<2>(1.3, -0.4)), -0.5, 1e-15);
  // Beyond an end: the distance to the extended end segment.
  EXPECT_NEAR(crack.phi(Vec<2>(1.2, 1.5)), -0.2, 1e-15);
  EXPECT_NEAR(crack.phi(Vec<2>(-0.5, 0.3)), 0.3, 1e-15);
  Vec<2> g;
  crack.phi(Vec<2>(0.9, 1.7), &g);
  EXPECT_NEAR((g - Vec<2>(-1, 0)).norm(), 0.0, 1e-15);  // φ grows to the left (−x) of the upward segment
  // Level-set polar coordinates equal the tip frame's near a straight end.
  const Vec<2> lp = crack.level_set_polar(1, Vec<2>(0.7, 1.4));
  const Vec<2> fp = crack.tips()[1].polar(Vec<2>(0.7, 1.4));
  EXPECT_NEAR((lp - fp).norm(), 0.0, 1e-14);
  ASSERT_EQ(crack.tips().size(), 2U);
  EXPECT_NEAR((crack.tips()[0].e1 - Vec<2>(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((crack.tips()[1].e1 - Vec<2>(0, 1)).norm(), 0.0, 1e-15);
  // Beyond an end the zero set continues along the extension: sign by the end segment's line.
  EXPECT_GT(crack.phi(Vec<2>(0.9, 1.5)), 0.0);
  EXPECT_LT(crack.phi(Vec<2>(1.1, 1.5)), 0.0);
  // θ = ±π on the two faces behind a tip.
  const TipFrame& t = crack.tips()[1];
  EXPECT_NEAR(t.polar(Vec<2>(0.5, 1.0))[1], pi / 2, 1e-15);  // e2 = (−1, 0) at this tip
  EXPECT_NEAR(std::abs(t.polar(Vec<2>(1.0 - 1e-12, 0.5))[1]), pi, 1e-9);
}

TEST(Crack, RejectsDegeneratePolylines) {
  EXPECT_THROW(Crack({Vec<2>(0, 0)}, false, true), InputError);
  EXPECT_THROW(Crack({Vec<2>(0, 0), Vec<2>(0, 0)}, false, true), InputError);
}

TEST(Crack, RejectsPolylinesThatMeetThemselves) {
  const auto message = [](std::vector<Vec<2>> points) -> std::string {
    try {
      Crack(std::move(points), false, true);
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  // Segments 0 and 2 cross (the hostile report's C03), an end touches segment 0, a segment folds back.
  EXPECT_NE(message({{-1, 0}, {3, 0}, {3, 2}, {2, -2}}).find("segments 0 ((-1, 0) to (3, 0)) and 2"),
            std::string::npos);
  EXPECT_NE(message({{0, 0}, {2, 0}, {2, 1}, {1, 0}}).find("segments 0"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {2, 0}, {1, 0}}).find("folds back"), std::string::npos);
  // A kinked crack, a zig-zag close to itself and a closed loop are fine.
  EXPECT_EQ(message({{0, 0}, {1, 0}, {2, 1}}), "accepted");
  EXPECT_EQ(message({{0, 0}, {2, 0}, {2, 0.1}, {0, 0.1}}), "accepted");
  EXPECT_NO_THROW(Crack::closed({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
}

// Central differences of the values at x (step h) against the reported gradients.
template <class Eval>
void expect_gradients_match(Eval eval, int n, const Vec<2>& x, double tol) {
  std::vector<double> v(static_cast<std::size_t>(n)), vp(v), vm(v);
  std::vector<Vec<2>> g(static_cast<std::size_t>(n)), scratch(g);
  eval(x, v.data(), g.data());
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Vec<2> e = Vec<2>::Zero();
    e[d] = h;
    eval(x + e, vp.data(), scratch.data());
    eval(x - e, vm.data(), scratch.data());
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(g[static_cast<std::size_t>(k)][d],
                  (vp[static_cast<std::size_t>(k)] - vm[static_cast<std::size_t>(k)]) / (2 * h), tol)
          << "function " << k << " direction " << d << " at " << x.transpose();
  }
}

TEST(CrackFunctions, BranchGradientsAreTheDerivativesOfTheValuesInAnyFrame) {
  const Crack crack({Vec<2>(-1.0, -0.4), Vec<2>(0.2, 0.3)}, false, true);  // inclined tip frame
  const TipBranchFunctions f(crack, 0);
  for (const Vec<2>& x : {Vec<2>(0.5, 0.1), Vec<2>(0.0, 0.6), Vec<2>(-0.3, -0.4), Vec<2>(0.25, 0.28)})
    expect_gradients_match([&](const Vec<2>& p, double* v, Vec<2>* g) { f.evaluate(p, {}, v, g); }, 4, x, 2e-6);
  // The values: √r sin(θ/2) is ±√r on the two faces.
  double v[4];
  Vec<2> g[4];
  const TipFrame& t = crack.tips()[0];
  const Vec<2> above = t.origin - 0.5 * t.e1 + 1e-13 * t.e2, below = t.origin - 0.5 * t.e1 - 1e-13 * t.e2;
  f.evaluate(above, {}, v, g);
  EXPECT_NEAR(v[0], std::sqrt(0.5), 1e-9);
  f.evaluate(below, {}, v, g);
  EXPECT_NEAR(v[0], -std::sqrt(0.5), 1e-9);
}

// The stresses of fracture.md, typed from the reference (K_I, K_II at r, θ).
Mat<2> reference_stress(double KI, double KII, double r, double t) {
  const double a = 1.0 / std::sqrt(2 * pi * r), c = std::cos(t / 2), s = std::sin(t / 2);
  const double c3 = std::cos(1.5 * t), s3 = std::sin(1.5 * t);
  const double sxx = KI * a * c * (1 - s * s3) - KII * a * s * (2 + c * c3);
  const double syy = KI * a * c * (1 + s * s3) + KII * a * s * c * c3;
  const double sxy = KI * a * s * c * c3 + KII * a * c * (1 - s * s3);
  Mat<2> m;
  m << sxx, sxy, sxy, syy;
  return m;
}

TEST(NearTipField, StressesOfTheGradientAreTheReferenceStresses) {
  for (const ElasticModel model : {ElasticModel::PlaneStrain, ElasticModel::PlaneStress}) {
    const IsotropicElastic m{210.0, 0.3};
    const VoigtMatrix D = m.stiffness(model);
    for (const auto& [KI, KII] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{0.7, -0.4}}) {
      const NearTipField f(m, model, KI, KII);
      for (const double r : {0.01, 0.3})
        for (const double t : {-2.9, -1.0, 0.0, 0.4, 2.0, 3.1}) {
          Vec<2> u;
          Mat<2> G;
          f.local(Vec<2>(r * std::cos(t), r * std::sin(t)), u, G);
          VoigtVector e(3);
          e << G(0, 0), G(1, 1), G(0, 1) + G(1, 0);
          const VoigtVector s = D * e;
          const Mat<2> ref = reference_stress(KI, KII, r, t);
          const double scale = 1.0 / std::sqrt(r);
          EXPECT_NEAR(s[0], ref(0, 0), 1e-12 * scale) << "r " << r << " θ " << t;
          EXPECT_NEAR(s[1], ref(1, 1), 1e-12 * scale);
          EXPECT_NEAR(s[2], ref(0, 1), 1e-12 * scale);
        }
    }
  }
}

TEST(NearTipField, GradientIsTheDerivativeOfTheDisplacementInAGlobalFrame) {
  const NearTipField f(IsotropicElastic{1.0, 0.25}, ElasticModel::PlaneStrain, 1.0, 0.6);
  const Crack crack({Vec<2>(-1, 1), Vec<2>(0.1, 0.2)}, false, true);
  const TipFrame& t = crack.tips()[0];
  for (const Vec<2>& x : {Vec<2>(0.4, 0.0), Vec<2>(-0.2, -0.3), Vec<2>(0.3, 0.9)})
    expect_gradients_match(
        [&](const Vec<2>& p, double* v, Vec<2>* g) {
          Vec<2> u;
          Mat<2> G;
          f.global(t, p, u, G);
          v[0] = u[0], v[1] = u[1];
          g[0] = G.row(0).transpose(), g[1] = G.row(1).transpose();
        },
        2, x, 1e-6);
}

TEST(Enriched, ShiftedFunctionsVanishAtNodesAndTheirGradientsAreDerivatives) {
  const Mesh<2> mesh = square_mesh(5);
  const Crack crack({Vec<2>(-0.8, 0.03), Vec<2>(0.05, 0.03)}, false, true);
  const CrackCells cells(mesh, crack);
  const MeshGauss<2> gauss(mesh, 1);
  CrackEnrichmentReport report;
  const auto enriched = enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, {}, report);
  EXPECT_GT(report.heaviside_nodes, 0);
  EXPECT_GT(report.tip_nodes, 0);
  EXPECT_EQ(enriched->n_basis(), mesh.n_nodes() + report.heaviside_nodes + 4 * report.tip_nodes);
  ShapeSet<2> s;
  for (const Vec<2>& node : mesh.nodes) {
    enriched->evaluate(node, {}, s);
    for (int i = 0; i < s.size(); ++i)
      if (s.ids[static_cast<std::size_t>(i)] >= mesh.n_nodes()) {
        EXPECT_NEAR(s.values[static_cast<std::size_t>(i)], 0.0, 1e-12);
      }
  }
  // Inside one cell (off the crack) the enriched values are smooth: compare with differences.
  // (Without hints: a hint's reference coordinates would pin the base functions to x.)
  const Vec<2> x(0.13, 0.17);
  enriched->evaluate(x, {}, s);
  const ShapeSet<2> at_x = s;
  for (int d = 0; d < 2; ++d) {
    Vec<2> e = Vec<2>::Zero();
    e[d] = 1e-7;
    ShapeSet<2> p, m;
    enriched->evaluate(x + e, {}, p);
    enriched->evaluate(x - e, {}, m);
    ASSERT_EQ(p.ids, at_x.ids);
    for (int i = 0; i < at_x.size(); ++i)
      EXPECT_NEAR(at_x.grads[static_cast<std::size_t>(i)][d],
                  (p.values[static_cast<std::size_t>(i)] - m.values[static_cast<std::size_t>(i)]) / 2e-7, 1e-6);
  }
}

// ∫ 1/r dA over a triangle with a vertex at the tip, in polar form ∫ R(θ) dθ (R: the distance
// from the tip to the opposite edge along θ), by adaptive Simpson: the singularity of the
// stiffness integrand |∇F|² of the branch functions, which the almost-polar rule makes smooth.
double simpson(const std::function<double(double)>& f, double a, double b, double tol) {
  const double m = 0.5 * (a + b), fa = f(a), fm = f(m), fb = f(b);
  const double whole = (b - a) / 6 * (fa + 4 * fm + fb);
  const double l = (m - a) / 6 * (fa + 4 * f(0.5 * (a + m)) + fm), r = (b - m) / 6 * (fm + 4 * f(0.5 * (m + b)) + fb);
  if (std::abs(l + r - whole) < 15 * tol) return l + r + (l + r - whole) / 15;
  return simpson(f, a, m, tol / 2) + simpson(f, m, b, tol / 2);
}

TEST(CrackQuadrature, WeightsTileEachCellAndThePolarRuleIntegratesTheSingularity) {
  for (const CellType type : {CellType::T3, CellType::Q4}) {
    const Mesh<2> mesh = square_mesh(4, type);
    // Tip inside the cell [0, 0.25]²; the crack leaves it through its left edge.
    const Crack crack({Vec<2>(-0.7, 0.1), Vec<2>(0.1, 0.1)}, false, true);
    const CrackCells cells(mesh, crack);
    const MeshGauss<2> gauss(mesh, 2);
    const CrackQuadrature q(cells, gauss, {4, 8}), q16(cells, gauss, {4, 16});
    ASSERT_EQ(q.n_cells(), mesh.n_cells());
    std::vector<QuadraturePoint<2>> pts;
    double total = 0.0, singular = 0.0;
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      q.cell_points(c, pts);
      double w = 0.0;
      for (const auto& p : pts) {
        w += p.JxW;
        EXPECT_EQ(p.hint.cell, c);
        if (cells.kind(c) == CrackCells::Kind::tip) singular += p.JxW / (p.x - crack.tips()[0].origin).norm();
      }
      EXPECT_NEAR(w, 1.0 / (type == CellType::T3 ? 32.0 : 16.0), 1e-14) << "cell " << c;
      total += w;
    }
    EXPECT_NEAR(total, 1.0, 1e-13);
    double singular16 = 0.0;
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      if (cells.kind(c) != CrackCells::Kind::tip) continue;
      q16.cell_points(c, pts);
      for (const auto& p : pts) singular16 += p.JxW / (p.x - crack.tips()[0].origin).norm();
    }
    EXPECT_GT(cells.n_cut(), 0);
    EXPECT_GE(cells.n_tip(), 1);
    // The tip cells' union is convex around the tip: the same integral over each fan triangle
    // by polar Simpson, tip at the origin of the triangle's local frame.
    double reference = 0.0;
    for (Index c = 0; c < mesh.n_cells(); ++c)
      if (cells.kind(c) == CrackCells::Kind::tip)
        for (const Triangle2& t : cells.triangles(c)) {
          const Vec<2> a = t[1] - t[0], b = t[2] - t[0];
          const double ta = std::atan2(a[1], a[0]);
          double tb = std::atan2(b[1], b[0]);
          if (tb < ta) tb += 2 * pi;
          const Vec<2> e = b - a;
          // Distance from the tip to edge a→b along direction θ: solve t0 + ρ(cos, sin) on it.
          auto R = [&](double th) {
            const Vec<2> d(std::cos(th), std::sin(th));
            return (a[0] * e[1] - a[1] * e[0]) / (d[0] * e[1] - d[1] * e[0]);
          };
          reference += simpson(R, ta, tb, 1e-13);
        }
    // Exact in the radial direction; Gauss on the smooth angular factor converges fast.
    EXPECT_NEAR(singular, reference, 1e-6 * reference);
    EXPECT_NEAR(singular16, reference, 1e-11 * reference);
    // Every tip-cell triangle has the tip as a vertex (the fan), so the reference covers them.
  }
}

TEST(CrackQuadrature, BoundaryRuleSplitsTheFacetAtTheCrackMouth) {
  const Mesh<2> mesh = square_mesh(3);
  const Crack crack({Vec<2>(-0.9, 0.05), Vec<2>(0.0, 0.05)}, false, true);
  const CrackCells cells(mesh, crack);
  const MeshGauss<2> gauss(mesh, 1);
  const CrackQuadrature q(cells, gauss, {});
  const auto rule = q.boundary_rule(mesh, "xmin", 1);
  std::vector<QuadraturePoint<2>> pts;
  // ∫ H dy over x = −0.5: (0.5 − 0.05) − (0.05 + 0.5) = −0.1, exact only with the split.
  double integral = 0.0;
  for (Index f = 0; f < rule->n_cells(); ++f) {
    rule->cell_points(f, pts);
    for (const auto& p : pts) integral += p.JxW * crack.side(p.x);
  }
  EXPECT_NEAR(integral, -0.1, 1e-14);
}

TEST(CrackEnrichment, ASliverSupportLosesItsHeaviside) {
  const int n = 8;
  const Mesh<2> mesh = square_mesh(n);
  const double h = 1.0 / n;
  // The crack passes 1e-6 h above the node row y = 0.
  const Crack crack({Vec<2>(-0.7, 1e-6 * h), Vec<2>(0.01, 1e-6 * h)}, false, true);
  const CrackCells cells(mesh, crack);
  const MeshGauss<2> gauss(mesh, 1);
  CrackEnrichmentReport report;
  const auto enriched = enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, {}, report);
  EXPECT_GT(report.dropped_slivers, 0);
  CrackEnrichmentOptions keep;
  keep.sliver = 0.0;
  CrackEnrichmentReport all;
  enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, keep, all);
  EXPECT_EQ(all.dropped_slivers, 0);
  EXPECT_EQ(all.heaviside_nodes, report.heaviside_nodes + report.dropped_slivers);
}

TEST(CrackEnrichment, ACrackOutsideTheMeshIsAnInputError) {
  const Mesh<2> mesh = square_mesh(4);
  const Crack outside({Vec<2>(2.0, 2.0), Vec<2>(3.0, 2.0)}, false, true);
  const CrackCells cells(mesh, outside);
  const MeshGauss<2> gauss(mesh, 1);
  CrackEnrichmentReport report;
  EXPECT_THROW(enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, {}, report), InputError);
  CrackEnrichmentOptions geometric;
  geometric.tip = "geometric";  // without a radius
  const Crack inside({Vec<2>(-0.9, 0.01), Vec<2>(0.0, 0.01)}, false, true);
  const CrackCells inside_cells(mesh, inside);
  EXPECT_THROW(enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, inside_cells, geometric, report), InputError);
}

TEST(CrackGrowth, MaximumHoopStressDirection) {
  // Pure mode II: θ_c = 2 arctan(−√8 / 4) = −70.53° (fracture.md); K_II < 0 mirrors it.
  EXPECT_NEAR(hoop_stress_angle(0.0, 1.0) * 180.0 / pi, -70.5288, 1e-4);
  EXPECT_NEAR(hoop_stress_angle(0.0, -1.0) * 180.0 / pi, 70.5288, 1e-4);
  EXPECT_EQ(hoop_stress_angle(1.0, 0.0), 0.0);
  EXPECT_NEAR(equivalent_sif(2.0, 0.0, 0.0), 2.0, 1e-15);
  // θ_c maximises the hoop stress σ_θθ ∝ cos(θ/2)[K_I cos²(θ/2) − 1.5 K_II sin θ] = K_eq(θ): a
  // scan of the typed formula finds the same angle.
  for (const double KII : {0.3, 1.0, -0.7}) {
    double best = -1e300, arg = 0.0;
    for (int i = -17999; i < 18000; ++i) {
      const double t = i * pi / 18000.0, c = std::cos(t / 2);
      const double hoop = c * (1.0 * c * c - 1.5 * KII * std::sin(t));
      if (hoop > best) best = hoop, arg = t;
    }
    EXPECT_NEAR(hoop_stress_angle(1.0, KII), arg, 2e-4) << KII;
    EXPECT_NEAR(equivalent_sif(1.0, KII, hoop_stress_angle(1.0, KII)), best, 1e-7);
  }
}

// Enriched functions over LagrangeFE evaluated without hints (output, probes) locate the point in
// the base: the locator is built once even when two threads ask first.
TEST(Enriched, HintlessEvaluationFromTwoThreadsAgreesWithSerial) {
  const Mesh<2> mesh = square_mesh(12);
  const Crack crack({Vec<2>(-0.8, 0.01), Vec<2>(0.02, 0.01)}, false, true);
  const CrackCells cells(mesh, crack);
  const MeshGauss<2> gauss(mesh, 1);
  CrackEnrichmentReport report;
  std::vector<Vec<2>> points;
  for (int i = 0; i < 400; ++i) points.emplace_back(-0.49 + 0.98 * ((i * 37) % 400) / 400.0, -0.49 + 0.98 * i / 400.0);
  std::vector<std::vector<double>> serial(points.size()), threaded(points.size());
  {
    const auto e = enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, {}, report);
    ShapeSet<2> s;
    for (std::size_t i = 0; i < points.size(); ++i) {
      e->evaluate(points[i], {}, s);
      serial[i] = s.values;
    }
  }
  const auto e = enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, {}, report);
  auto work = [&](std::size_t begin) {
    ShapeSet<2> s;
    for (std::size_t i = begin; i < points.size(); i += 2) {
      e->evaluate(points[i], {}, s);
      threaded[i] = s.values;
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(serial, threaded);
}

// The level-set interface of a circle on T3: a closed clockwise loop whose vertices lie on cell
// edges where the interpolated level set vanishes; materials per point split the cut-cell rule
// into the loop's inside (its shoelace area) and the rest; the ridge is zero off the cut cells,
// and its gradient is the derivative of its values inside a cut cell.
TEST(MaterialInterface, CircleLoopMaterialsPerPointAndRidge) {
  const Mesh<2> mesh = square_mesh(12);
  const auto phi = [](const Vec<2>& x) { return (x - Vec<2>(0.03, -0.02)).norm() - 0.27; };
  const LevelSetInterface interface = level_set_interface(mesh, phi);
  const auto& loop = interface.polyline.points();
  ASSERT_TRUE(interface.polyline.is_closed());
  double shoelace = 0.0;
  for (std::size_t i = 0; i + 1 < loop.size(); ++i)
    shoelace += loop[i][0] * loop[i + 1][1] - loop[i][1] * loop[i + 1][0];
  EXPECT_LT(shoelace, 0.0);  // clockwise
  const double inside_area = -0.5 * shoelace;
  EXPECT_NEAR(inside_area, pi * 0.27 * 0.27, 0.03 * inside_area);  // the polygon approximates the disk
  EXPECT_GT(interface.polyline.phi(Vec<2>(0.4, 0.4)), 0.0);        // outside is +
  EXPECT_LT(interface.polyline.phi(Vec<2>(0.03, -0.02)), 0.0);
  const CrackCells cells(mesh, interface.polyline);
  const MeshGauss<2> gauss(mesh, 1);
  const CrackQuadrature q(cells, gauss, {2, 1});
  MaterialMap materials;
  materials.materials = {IsotropicElastic{1.0, 0.3}, IsotropicElastic{2.0, 0.3}};
  const Crack& polyline = interface.polyline;
  materials.point_material = [&polyline](Index, const double* x) {
    return polyline.side(Vec<2>(x[0], x[1])) < 0 ? 0 : 1;
  };
  std::vector<double> area;
  for_each_material_part<2>(q, materials, [&](const QuadratureScheme<2>& part, const IsotropicElastic&) {
    std::vector<QuadraturePoint<2>> pts;
    double a = 0.0;
    for (Index c = 0; c < part.n_cells(); ++c) {
      part.cell_points(c, pts);
      for (const auto& p : pts) a += p.JxW;
    }
    area.push_back(a);
  });
  ASSERT_EQ(area.size(), 2U);
  EXPECT_NEAR(area[0], inside_area, 1e-12);
  EXPECT_NEAR(area[1], 1.0 - inside_area, 1e-12);
  // The ridge.
  const LagrangeFE<2> fe(mesh);
  const RidgeFunction ridge(fe, interface.nodal_phi);
  double v[1];
  Vec<2> g[1];
  ridge.evaluate(Vec<2>(0.45, 0.45), {}, v, g);
  EXPECT_EQ(v[0], 0.0);
  for (Index c = 0; c < mesh.n_cells(); ++c)
    if (cells.kind(c) == CrackCells::Kind::cut) {
      const Triangle2& t = cells.triangles(c)[0];
      const Vec<2> x = (t[0] + t[1] + t[2]) / 3.0;
      expect_gradients_match([&](const Vec<2>& p, double* val, Vec<2>* gr) { ridge.evaluate(p, {}, val, gr); }, 1, x,
                             1e-6);
      ridge.evaluate(x, {}, v, g);
      EXPECT_GT(v[0], 0.0);  // positive inside cut cells
      break;
    }
}

TEST(ConditionEstimate, HagerEstimateIsTheInverseOneNormOfSmallSpdMatrices) {
  for (const int n : {1, 5, 40}) {
    Matrix A = Matrix::Random(n, n);
    A = A * A.transpose() + 1e-3 * Matrix::Identity(n, n);
    const Matrix inv = A.inverse();
    double exact = 0.0;
    for (int j = 0; j < n; ++j) exact = std::max(exact, inv.col(j).cwiseAbs().sum());
    const auto lu = A.partialPivLu();
    const double estimate = inverse_one_norm_estimate(n, [&lu](const Vector& b) { return Vector(lu.solve(b)); });
    EXPECT_LE(estimate, exact * (1 + 1e-10));  // a lower bound
    EXPECT_GE(estimate, exact / 3.0);          // and a tight one on these
  }
}

TEST(EnrichedBlockScaling, OrthonormalisesEachNodesEnrichedBlockAndNothingElse) {
  const Mesh<2> mesh = square_mesh(6);
  const Crack crack({Vec<2>(-0.8, 0.02), Vec<2>(0.04, 0.02)}, false, true);
  const CrackCells cells(mesh, crack);
  const MeshGauss<2> gauss(mesh, 1);
  CrackEnrichmentOptions geometric;
  geometric.tip = "geometric";
  geometric.radius = 0.3;
  CrackEnrichmentReport report;
  const auto enriched = enrich_crack(std::make_unique<LagrangeFE<2>>(mesh), gauss, cells, geometric, report);
  // A K with the structure of a stiffness: the Gram matrix of the gradients on the crack rule.
  const CrackQuadrature q(cells, gauss, {4, 7}, report.tip_support_cells);
  const DofMap dofs(enriched->n_basis(), 2);
  std::vector<Eigen::Triplet<double, Index>> t;
  PointValues<2> pv;
  for (Index c = 0; c < q.n_cells(); ++c) {
    q.reinit(c, *enriched, pv);
    for (int p = 0; p < pv.n_points(); ++p)
      for (int a = 0; a < pv.n_shapes(); ++a)
        for (int b = 0; b < pv.n_shapes(); ++b)
          for (int k = 0; k < 2; ++k)
            t.emplace_back(dofs.dof(pv.basis_ids()[static_cast<std::size_t>(a)], k),
                           dofs.dof(pv.basis_ids()[static_cast<std::size_t>(b)], k),
                           pv.JxW(p) * pv.grad(a, p).dot(pv.grad(b, p)));
  }
  SparseMatrix K(dofs.n_field_dofs(), dofs.n_field_dofs());
  K.setFromTriplets(t.begin(), t.end());
  const SparseMatrix P = enriched_block_scaling<2>(*enriched, dofs, K);
  const Matrix Kp = Matrix(SparseMatrix(P.transpose()) * K * P);
  for (Index i = 0; i < dofs.n_field_dofs(); ++i) {
    const bool nodal = i < 2 * mesh.n_nodes();
    if (nodal) {
      EXPECT_EQ(P.coeff(i, i), 1.0);
      EXPECT_EQ(P.col(i).nonZeros(), 1);
    } else {
      EXPECT_NEAR(Kp(i, i), 1.0, 1e-10);  // the enriched blocks are identities
    }
  }
  // Off-diagonal entries within one node's enriched block vanish.
  for (Index i = enriched->n_base(); i < enriched->n_basis(); ++i)
    for (Index j = enriched->n_base(); j < enriched->n_basis(); ++j)
      if (i != j && enriched->owner(i) == enriched->owner(j)) {
        EXPECT_NEAR(Kp(dofs.dof(i, 0), dofs.dof(j, 0)), 0.0, 1e-10);
      }
}

}  // namespace
}  // namespace xefg
