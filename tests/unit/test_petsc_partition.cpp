// The partition of a distributed run (framework/assembly/rank_partition.hpp): every cell and
// every boundary facet on exactly one rank, balanced; the dof ownership's ranges contiguous,
// disjoint and covering, each node's components together; and the oracle of the whole scheme:
// the ranks' parts of the stiffness, the load and the eliminated system sum to the serial ones
// (assembled here on one process, rank by rank).
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/bc_methods.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/assembly/loads.hpp"
#include "framework/assembly/rank_partition.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/quadrature/gauss_rules.hpp"

namespace xefg {
namespace {

template <int dim>
Mesh<dim> perturbed_box(int n) {
  BoxSpec<dim> box;
  box.divisions.fill(n);
  if constexpr (dim == 2) box.divisions = {2 * n, n};
  box.perturbation = 0.2;
  return structured_mesh(box);
}

/// Q4 (2D) or H8 (3D) Lagrange FE on a perturbed box, 2 x 2 (x 2) Gauss points per cell.
template <int dim>
struct Discretised {
  explicit Discretised(int n)
      : mesh(perturbed_box<dim>(n)),
        fe(mesh),
        dofs(fe.n_basis(), dim),
        scheme(MeshGauss<dim>::with_points_per_direction(mesh, 2)) {}
  Mesh<dim> mesh;
  LagrangeFE<dim> fe;
  DofMap dofs;
  MeshGauss<dim> scheme;
};

/// Each index of [0, n) in exactly one of the lists.
void expect_each_once(const std::vector<std::vector<Index>>& lists, Index n) {
  std::vector<int> seen(static_cast<std::size_t>(n), 0);
  for (const auto& list : lists)
    for (const Index c : list) ++seen[static_cast<std::size_t>(c)];
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), n);
}

template <int dim>
void expect_cells_and_facets_once(int n_ranks) {
  const Discretised<dim> d(dim == 2 ? 12 : 6);
  const auto& [mesh, fe, dofs, scheme] = d;
  std::vector<std::vector<Index>> cells, facets;
  std::vector<Index> owned;
  for (int r = 0; r < n_ranks; ++r) {
    const RankPartition<dim> p = partition_for_rank<dim>(fe, scheme, dofs, n_ranks, r);
    cells.push_back(p.domain->cells());
    const auto rule = p.domain->boundary_rule(mesh, "xmax", 4);
    facets.push_back(dynamic_cast<const RankScheme<dim>&>(*rule).cells());
    owned.push_back(p.ownership.n_owned(r));
  }
  expect_each_once(cells, mesh.n_cells());
  expect_each_once(facets, scheme.boundary_rule(mesh, "xmax", 4)->n_cells());
  // Balanced: the cells carry equal weights (points), the cuts fall within a cell of the
  // weighted median at each of the ceil(log2 P) levels.
  const double share = static_cast<double>(mesh.n_cells()) / n_ranks;
  const int levels = static_cast<int>(std::ceil(std::log2(n_ranks)));
  for (const auto& c : cells) EXPECT_NEAR(static_cast<double>(c.size()), share, levels + 1.0);
  EXPECT_EQ(std::accumulate(owned.begin(), owned.end(), Index{0}), dofs.n_field_dofs());
  for (const Index o : owned) EXPECT_GT(o, 0);
}

TEST(RankPartition, EveryCellAndFacetOnExactlyOneRank2D) {
  for (const int p : {2, 3, 4}) expect_cells_and_facets_once<2>(p);
}
TEST(RankPartition, EveryCellAndFacetOnExactlyOneRank3D) {
  for (const int p : {2, 3, 5}) expect_cells_and_facets_once<3>(p);
}

TEST(DofOwnership, RangesAreContiguousDisjointAndCoverEveryDof) {
  const std::vector<int> rank_of_basis = {2, 0, 1, 1, 0, 2, 2, 0, 1, 0};
  const int n_components = 3, n_ranks = 3;
  const DofOwnership own = own_dofs(rank_of_basis, n_components, n_ranks);
  ASSERT_EQ(own.first.size(), 4u);
  EXPECT_EQ(own.first.front(), 0);
  EXPECT_EQ(own.first.back(), 30);
  std::vector<Index> sorted = own.global;
  std::sort(sorted.begin(), sorted.end());
  std::vector<Index> all(30);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all);  // a permutation: every dof one row
  for (std::size_t b = 0; b < rank_of_basis.size(); ++b)
    for (int k = 0; k < n_components; ++k) {
      const Index g = own.global[b * n_components + static_cast<std::size_t>(k)];
      const int r = rank_of_basis[b];
      EXPECT_GE(g, own.first[static_cast<std::size_t>(r)]);
      EXPECT_LT(g, own.first[static_cast<std::size_t>(r) + 1]);
      if (k > 0) {
        EXPECT_EQ(g, own.global[b * n_components + static_cast<std::size_t>(k) - 1] + 1);
      }
    }
  EXPECT_EQ(own.n_owned(0), 12);  // four bases of rank 0
  EXPECT_EQ(own.n_owned(1), 9);
  EXPECT_EQ(own.n_owned(2), 9);
  // Within a rank, xefg's order: basis 1 is rank 0's first.
  EXPECT_EQ(own.global[3], 0);
}

TEST(DofOwnership, ARankOutsideTheRangeIsAnError) {
  const std::vector<int> rank_of_basis = {0, 2};
  EXPECT_THROW(own_dofs(rank_of_basis, 2, 2), Error);
}

/// The stiffness, traction load and the direct elimination of each rank's part, summed over the
/// ranks, against the serial ones.
template <int dim>
void expect_parts_sum_to_serial(int n_ranks) {
  const Discretised<dim> d(dim == 2 ? 8 : 4);
  const auto& [mesh, fe, dofs, scheme] = d;
  const IsotropicElastic material{1000.0, 0.3};
  const ElasticModel model = dim == 2 ? ElasticModel::PlaneStress : ElasticModel::Solid3D;
  const SurfaceFunction<dim> traction = [](const Vec<dim>& x, const Vec<dim>&) {
    Vec<dim> t = Vec<dim>::Constant(0.5);
    t[1] = -1.0 - x[1];
    return t;
  };
  const std::vector<DirichletCondition<dim>> clamp{{"xmin"}};
  MaterialMap materials;
  materials.materials.front().elastic = material;
  const auto assemble = [&](const QuadratureScheme<dim>& domain) {
    Assembler<dim> assembler(fe, dofs, 1);
    const auto facets = domain.boundary_rule(mesh, "xmax", 4);
    assembler.build_pattern({&domain});
    LinearSystem sys;
    sys.K = assembler.make_matrix();
    sys.f = Vector::Zero(dofs.n_field_dofs());
    assembler.add(domain, LinearElasticity<dim>(model, material), &sys.K, nullptr);
    assembler.add(*facets, VectorSource<dim>::traction(model, traction), nullptr, &sys.f);
    LinearSystem eliminated = sys;
    const BcContext<dim> context{model, materials, mesh, domain, assembler, 4};
    make_bc_method<dim>(BcOptions{})->impose(clamp, context, eliminated);
    return std::pair{sys, eliminated};
  };
  const auto [serial, serial_eliminated] = assemble(scheme);
  SparseMatrix K_sum(serial.K.rows(), serial.K.cols()), K_eliminated(K_sum);
  Vector f_sum = Vector::Zero(serial.f.size()), f_eliminated = f_sum;
  for (int r = 0; r < n_ranks; ++r) {
    const RankPartition<dim> p = partition_for_rank<dim>(fe, scheme, dofs, n_ranks, r);
    const auto [part, part_eliminated] = assemble(*p.domain);
    K_sum += part.K, f_sum += part.f;
    K_eliminated += part_eliminated.K, f_eliminated += part_eliminated.f;
  }
  EXPECT_LE((SparseMatrix(K_sum - serial.K)).norm(), 1e-12 * serial.K.norm());
  EXPECT_LE((f_sum - serial.f).norm(), 1e-12 * serial.f.norm());
  // The eliminated parts' sum (diagonal Σ s_r over the ranks touching the dof, right side the
  // same times g) solves to the serial solution: the elimination is consistent across parts.
  const Eigen::SimplicialLDLT<SparseMatrix> serial_factor(serial_eliminated.K), sum_factor(K_eliminated);
  ASSERT_EQ(serial_factor.info(), Eigen::Success);
  ASSERT_EQ(sum_factor.info(), Eigen::Success);
  const Vector u = serial_factor.solve(serial_eliminated.f), u_sum = sum_factor.solve(f_eliminated);
  EXPECT_GT(u.norm(), 0.0);
  EXPECT_LE((u_sum - u).norm(), 1e-9 * u.norm());
}

TEST(RankPartition, PartsOfTheEliminatedSystemSumToTheSerialOne2D) {
  for (const int p : {2, 3}) expect_parts_sum_to_serial<2>(p);
}
TEST(RankPartition, PartsOfTheEliminatedSystemSumToTheSerialOne3D) {
  expect_parts_sum_to_serial<3>(2);
}

}  // namespace
}  // namespace xefg
