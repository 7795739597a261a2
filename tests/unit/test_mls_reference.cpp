// The fast MLS (point by point and per cell group, both SIMD widths) against the plain
// reference of mls_reference.hpp, and its gradients against central differences of its own
// values, for every support × kernel × basis order in 2D and 3D on irregular nodes.
#include <gtest/gtest.h>

#include <random>

#include "meshfree/efg/mls.hpp"
#include "meshfree/efg/mls_basis.hpp"
#include "tests/unit/mls_reference.hpp"
#include "tests/unit/simd_widths.hpp"

namespace xefg {
namespace {

template <int dim>
struct Cloud {
  std::vector<Vec<dim>> nodes, radii;
};

// A perturbed grid of n^dim nodes on [0, 1]^dim with radii dilation × spacing.
template <int dim>
Cloud<dim> cloud(int n, double dilation, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-0.25, 0.25);
  Cloud<dim> c;
  const double h = 1.0 / (n - 1);
  std::array<int, dim> i{};
  for (;;) {
    Vec<dim> x;
    for (int k = 0; k < dim; ++k) {
      const bool inner = i[static_cast<std::size_t>(k)] > 0 && i[static_cast<std::size_t>(k)] < n - 1;
      x[k] = h * (i[static_cast<std::size_t>(k)] + (inner ? shift(rng) : 0.0));
    }
    c.nodes.push_back(x);
    c.radii.push_back(Vec<dim>::Constant(dilation * h));
    int k = 0;
    while (k < dim && ++i[static_cast<std::size_t>(k)] == n) i[static_cast<std::size_t>(k++)] = 0;
    if (k == dim) break;
  }
  return c;
}

template <int dim>
void check_all_options() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> inside(0.05, 0.95);
  for (const int order : mls_basis_orders())
    for (const KernelType kernel : kernel_types())
      for (const bool rectangular : {true, false}) {
        const double dilation = order == 1 ? 2.0 : 2.8;
        const Cloud<dim> c = cloud<dim>(dim == 2 ? 7 : 5, dilation, 3);
        MlsOptions o;
        o.basis_order = order;
        o.kernel = kernel;
        o.rectangular = rectangular;
        o.dilation = dilation;
        const Mls<dim> fast(c.nodes, c.radii, o);
        reference::Mls<dim> ref{c.nodes, c.radii, order, kernel, rectangular};
        const std::string what = std::to_string(dim) + "D order " + std::to_string(order) + " " + to_string(kernel) +
                                 (rectangular ? " rectangular" : " circular");
        std::vector<Vec<dim>> points;
        for (int q = 0; q < 7; ++q) {
          Vec<dim> x;
          for (int k = 0; k < dim; ++k) x[k] = inside(rng);
          points.push_back(x);
        }
        for_each_simd_width([&] {
          ShapeSet<dim> s;
          ShapeTable<dim> table;
          std::vector<PointHint<dim>> hints(points.size());
          fast.evaluate_group(points, hints, table);
          for (std::size_t q = 0; q < points.size(); ++q) {
            const Vec<dim>& x = points[q];
            std::vector<Index> ids;
            std::vector<double> phi;
            std::vector<Vec<dim>> grad;
            ref.evaluate(x, ids, phi, grad);
            fast.evaluate(x, {}, s);
            ASSERT_EQ(s.ids, ids) << what;
            for (std::size_t a = 0; a < ids.size(); ++a) {
              EXPECT_NEAR(s.values[a], phi[a], 1e-11) << what;
              EXPECT_LT((s.grads[a] - grad[a]).norm(), 1e-9 * (1.0 + grad[a].norm())) << what;
              // The group evaluation: the same functions at the same point.
              const auto it = std::find(table.ids.begin(), table.ids.end(), ids[a]);
              ASSERT_NE(it, table.ids.end()) << what;
              const std::size_t col = q * table.ids.size() + static_cast<std::size_t>(it - table.ids.begin());
              EXPECT_NEAR(table.values[col], phi[a], 1e-11) << what;
              EXPECT_LT((table.grads[col] - grad[a]).norm(), 1e-9 * (1.0 + grad[a].norm())) << what;
            }
            // Gradients against central differences of the fast values (an oracle that does
            // not use any derivative formula).
            const double h = 1e-6;
            for (int k = 0; k < dim; ++k) {
              ShapeSet<dim> plus, minus;
              fast.evaluate(x + h * Vec<dim>::Unit(k), {}, plus);
              fast.evaluate(x - h * Vec<dim>::Unit(k), {}, minus);
              for (std::size_t a = 0; a < ids.size(); ++a) {
                auto value_at = [&](const ShapeSet<dim>& set) {
                  const auto it = std::find(set.ids.begin(), set.ids.end(), ids[a]);
                  return it == set.ids.end() ? 0.0 : set.values[static_cast<std::size_t>(it - set.ids.begin())];
                };
                const double fd = (value_at(plus) - value_at(minus)) / (2.0 * h);
                EXPECT_NEAR(s.grads[a][k], fd, 2e-6 * (1.0 + std::abs(fd))) << what << " d/dx" << k;
              }
            }
          }
        });
      }
}

TEST(MlsReference, FastKernelsMatchThePlainMlsForEveryOption2D) {
  check_all_options<2>();
}

TEST(MlsReference, FastKernelsMatchThePlainMlsForEveryOption3D) {
  check_all_options<3>();
}

}  // namespace
}  // namespace xefg
