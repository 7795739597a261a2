// Assembly: the gradient-moment stiffness of large (meshfree) supports equals Σ_q Bᵀ D B w
// computed directly; MLS evaluated per cell equals MLS evaluated point by point; the tiled,
// coloured schedule gives the same matrix for every thread count ≥ 2 and the one-thread
// Z-order matrix up to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <vector>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/assembly/loads.hpp"
#include "framework/core/error.hpp"
#include "framework/materials/kinematics.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "meshfree/efg/mls.hpp"
#include "tests/unit/simd_widths.hpp"

namespace xefg {
namespace {

template <int dim>
Mesh<dim> perturbed_grid(int n, double perturbation = 0.2) {
  BoxSpec<dim> box;
  box.divisions.fill(n);
  box.cell_type = dim == 2 ? CellType::Q4 : CellType::H8;
  box.perturbation = perturbation;
  box.seed = 5;
  return structured_mesh(box);
}

template <int dim, ElasticModel model>
void check_gradient_moments() {
  const Mesh<dim> mesh = perturbed_grid<dim>(dim == 2 ? 6 : 3);
  const auto mls = Mls<dim>::on_mesh_nodes(mesh, MlsOptions{});
  const auto gauss = MeshGauss<dim>::with_points_per_direction(mesh, 3);
  const IsotropicElastic material{200e3, 0.3};
  const LinearElasticity<dim> elasticity(model, material);
  using K = Kinematics<model>;
  const Eigen::Matrix<double, K::ns, K::ns> D = material.stiffness(model).template topLeftCorner<K::ns, K::ns>();
  PointValues<dim> pv;
  for (Index c = 0; c < mesh.n_cells(); c += 3) {
    gauss.reinit(c, *mls, pv);
    const int n = pv.n_shapes();
    ASSERT_GT(n, 9) << "the moment path needs more than 9 shapes";
    // Written into the corner of a larger buffer, as the assembler does: nothing outside it
    // changes, and the blocks off the diagonal are exactly symmetric.
    const int nd = n * dim;
    Matrix buffer = Matrix::Zero(nd + 3, nd + 3);
    elasticity.add_cell_matrix(pv, buffer.topLeftCorner(nd, nd));
    const Matrix ke = buffer.topLeftCorner(nd, nd);
    EXPECT_EQ(buffer.bottomRows(3).cwiseAbs().maxCoeff(), 0.0) << "cell " << c;
    EXPECT_EQ(buffer.rightCols(3).cwiseAbs().maxCoeff(), 0.0) << "cell " << c;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < a; ++b)
        ASSERT_TRUE((ke.template block<dim, dim>(a * dim, b * dim) ==
                     ke.template block<dim, dim>(b * dim, a * dim).transpose()))
            << "cell " << c << " blocks " << a << ", " << b;
    Matrix reference = Matrix::Zero(nd, nd);
    for (int q = 0; q < pv.n_points(); ++q)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          reference.template block<dim, dim>(a * dim, b * dim) +=
              K::strain_operator(pv.shape(a, q), pv.grad(a, q), pv.x(q)).transpose() * D *
              K::strain_operator(pv.shape(b, q), pv.grad(b, q), pv.x(q)) * pv.JxW(q);
    EXPECT_LT((ke - reference).cwiseAbs().maxCoeff(), 1e-12 * reference.cwiseAbs().maxCoeff()) << "cell " << c;
  }
}

// Both SIMD widths (the wide one where the CPU has AVX2 + FMA).
TEST(Assembler, GradientMomentStiffnessEqualsDirectSum) {
  for_each_simd_width([] {
    check_gradient_moments<2, ElasticModel::PlaneStress>();
    check_gradient_moments<2, ElasticModel::PlaneStrain>();
    check_gradient_moments<3, ElasticModel::Solid3D>();
  });
}

// perturbation 0: axis-aligned cells, whose Gauss points share coordinates (the group path
// computes each 1D weight factor once per distinct coordinate); > 0: general points.
template <int dim>
void check_group_evaluation(const MlsOptions& o, double perturbation) {
  const Mesh<dim> mesh = perturbed_grid<dim>(dim == 2 ? 8 : 4, perturbation);
  const auto mls = Mls<dim>::on_mesh_nodes(mesh, o);
  const auto gauss = MeshGauss<dim>::with_points_per_direction(mesh, 3);
  std::vector<QuadraturePoint<dim>> points;
  std::vector<Vec<dim>> x;
  ShapeTable<dim> table;
  ShapeSet<dim> single;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    gauss.cell_points(c, points);
    x.clear();
    for (const auto& p : points) x.push_back(p.x);
    const std::vector<PointHint<dim>> hints(points.size());
    mls->evaluate_group(x, hints, table);
    const std::size_t ns = table.ids.size();
    ASSERT_EQ(table.values.size(), ns * x.size());
    for (std::size_t q = 0; q < x.size(); ++q) {
      mls->evaluate(x[q], {}, single);
      int nonzero = 0;
      for (std::size_t i = 0; i < ns; ++i) nonzero += table.values[q * ns + i] != 0.0;
      EXPECT_EQ(nonzero, single.size());
      for (int k = 0; k < single.size(); ++k) {
        const auto at = std::find(table.ids.begin(), table.ids.end(), single.ids[static_cast<std::size_t>(k)]);
        ASSERT_NE(at, table.ids.end());
        const std::size_t i = q * ns + static_cast<std::size_t>(at - table.ids.begin());
        EXPECT_NEAR(table.values[i], single.values[static_cast<std::size_t>(k)], 1e-14);
        EXPECT_LT((table.grads[i] - single.grads[static_cast<std::size_t>(k)]).norm(), 1e-12);
      }
    }
  }
}

TEST(Assembler, MlsPerCellEqualsMlsPerPoint) {
  for (const bool rectangular : {true, false})
    for (const KernelType kernel : kernel_types()) {
      MlsOptions o;
      o.rectangular = rectangular;
      o.kernel = kernel;
      for (const double perturbation : {0.2, 0.0}) {
        MlsOptions linear = o, quadratic = o;
        quadratic.basis_order = 2;
        quadratic.dilation = 3.0;
        check_group_evaluation<2>(linear, perturbation);
        check_group_evaluation<2>(quadratic, perturbation);
      }
    }
  check_group_evaluation<3>(MlsOptions{}, 0.2);
  check_group_evaluation<3>(MlsOptions{}, 0.0);
}

SparseMatrix assemble(const Approximation<2>& approximation, const QuadratureScheme<2>& scheme, int threads,
                      bool keep_offsets = true, bool dense_blocks = true) {
  const DofMap dofs(approximation.n_basis(), 2);
  Assembler<2> assembler(approximation, dofs, threads);
  assembler.set_keep_offsets(keep_offsets);
  assembler.set_dense_blocks(dense_blocks);
  assembler.build_pattern({&scheme});
  EXPECT_EQ(assembler.keeps_offsets(scheme), keep_offsets) << approximation.name();
  SparseMatrix K = assembler.make_matrix();
  const LinearElasticity<2> elasticity(ElasticModel::PlaneStress, IsotropicElastic{1.0, 0.3});
  assembler.add(scheme, elasticity, &K, nullptr);
  return K;
}

// A scheme whose cells couple basis functions the pattern does not hold (it was built from
// another scheme) is refused, for FEM and for MLS; the matching scheme assembles.
TEST(Assembler, CellsOutsideThePatternAreRefused) {
  const Mesh<2> mesh = perturbed_grid<2>(4);
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const LagrangeFE<2> fe(mesh);
  const auto gauss = MeshGauss<2>::with_points_per_direction(mesh, 2);
  const LinearElasticity<2> elasticity(ElasticModel::PlaneStress, IsotropicElastic{1.0, 0.3});
  for (const Approximation<2>* approximation :
       {static_cast<const Approximation<2>*>(mls.get()), static_cast<const Approximation<2>*>(&fe)}) {
    const DofMap dofs(approximation->n_basis(), 2);
    Assembler<2> diagonal_only(*approximation, dofs, 1);
    diagonal_only.build_pattern({});
    SparseMatrix K = diagonal_only.make_matrix();
    EXPECT_THROW(diagonal_only.add(gauss, elasticity, &K, nullptr), Error) << approximation->name();
    Assembler<2> matching(*approximation, dofs, 1);
    matching.build_pattern({&gauss});
    SparseMatrix K2 = matching.make_matrix();
    EXPECT_NO_THROW(matching.add(gauss, elasticity, &K2, nullptr)) << approximation->name();
  }
}

// Scatter offsets kept from build_pattern, the cells summed in dense blocks, and offsets found
// per cell during add (the plain reference) give the same matrix (FE, MLS on lexicographic
// nodes, MLS on nodes in reverse order, whose neighbour lists the cell list returns unsorted):
// bit for bit where each entry's sum keeps its order (kept against found), to round-off for
// the blocks (a block's entries are summed apart, then added; mutation 88 drops a flush).
TEST(Assembler, KeptScatterOffsetsGiveTheSameMatrixAsFoundOnes) {
  const Mesh<2> mesh = perturbed_grid<2>(20);  // 441 nodes: the dense blocks (192 bases) fill and flush
  const LagrangeFE<2> fe(mesh);
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  std::vector<Vec<2>> nodes(mesh.nodes.rbegin(), mesh.nodes.rend());
  std::vector<Vec<2>> radii;
  for (Index i = mls->n_basis() - 1; i >= 0; --i) radii.push_back(mls->support_radius(i));
  const Mls<2> reversed(nodes, radii, MlsOptions{});
  const auto gauss = MeshGauss<2>::with_points_per_direction(mesh, 3);
  for (const Approximation<2>* approximation :
       {static_cast<const Approximation<2>*>(&fe), static_cast<const Approximation<2>*>(mls.get()),
        static_cast<const Approximation<2>*>(&reversed)}) {
    // The kept offsets need the cell's ids in the order cell_support gives (ascending).
    PointValues<2> pv;
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      gauss.reinit(c, *approximation, pv);
      const auto ids = pv.basis_ids();
      if (approximation != &fe) {
        ASSERT_TRUE(std::is_sorted(ids.begin(), ids.end())) << "cell " << c;
      }
    }
    const SparseMatrix kept = assemble(*approximation, gauss, 1, true);
    const SparseMatrix found = assemble(*approximation, gauss, 1, false, false);
    const SparseMatrix blocks = assemble(*approximation, gauss, 1, false, true);
    ASSERT_EQ(kept.nonZeros(), found.nonZeros());
    ASSERT_EQ(blocks.nonZeros(), found.nonZeros());
    const Eigen::Map<const Vector> vk(kept.valuePtr(), kept.nonZeros()), vf(found.valuePtr(), found.nonZeros()),
        vb(blocks.valuePtr(), blocks.nonZeros());
    EXPECT_EQ((vk - vf).cwiseAbs().maxCoeff(), 0.0) << approximation->name();
    EXPECT_LT((vb - vf).cwiseAbs().maxCoeff(), 1e-14 * vf.cwiseAbs().maxCoeff()) << approximation->name();
    EXPECT_GT(vk.cwiseAbs().maxCoeff(), 0.0);
  }
}

// An integrand that fails part-way through an assembly on the dense-block path leaves the
// thread's block with pending cells; the next assembly on that thread starts clean (the block
// and its index map emptied), so it equals the per-cell reference to round-off.
TEST(Assembler, AFailedBlockAssemblyLeavesNothingForTheNext) {
  struct FailingElasticity final : Integrand<2> {
    LinearElasticity<2> elasticity{ElasticModel::PlaneStress, IsotropicElastic{1.0, 0.3}};
    mutable int cells = 0;
    [[nodiscard]] bool has_matrix() const override { return true; }
    [[nodiscard]] bool has_vector() const override { return false; }
    void add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const override {
      if (++cells == 150) throw NumericalError("the 150th cell fails");
      elasticity.add_cell_matrix(pv, ke);
    }
    [[nodiscard]] std::string name() const override { return "failing elasticity"; }
  };
  const Mesh<2> mesh = perturbed_grid<2>(20);
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const auto gauss = MeshGauss<2>::with_points_per_direction(mesh, 3);
  const DofMap dofs(mls->n_basis(), 2);
  Assembler<2> assembler(*mls, dofs, 1);
  assembler.set_keep_offsets(false);
  assembler.build_pattern({&gauss});
  SparseMatrix failed = assembler.make_matrix();
  const FailingElasticity failing;
  EXPECT_THROW(assembler.add(gauss, failing, &failed, nullptr), NumericalError);
  const SparseMatrix after = assemble(*mls, gauss, 1, false, true);
  const SparseMatrix reference = assemble(*mls, gauss, 1, false, false);
  ASSERT_EQ(after.nonZeros(), reference.nonZeros());
  const Eigen::Map<const Vector> va(after.valuePtr(), after.nonZeros()), vr(reference.valuePtr(), reference.nonZeros());
  EXPECT_LT((va - vr).cwiseAbs().maxCoeff(), 1e-14 * vr.cwiseAbs().maxCoeff());
}

// After release_pattern() the assembler holds no pattern: adding into a matrix, or making one,
// is refused (an Error, not a write through freed offsets), loads still assemble, and a new
// build_pattern() assembles the same matrix as before, bit for bit.
TEST(Assembler, AReleasedPatternRefusesMatricesUntilItIsBuiltAgain) {
  const Mesh<2> mesh = perturbed_grid<2>(6);
  const LagrangeFE<2> fe(mesh);
  const auto gauss = MeshGauss<2>::with_points_per_direction(mesh, 2);
  const DofMap dofs(fe.n_basis(), 2);
  Assembler<2> assembler(fe, dofs, 1);
  assembler.build_pattern({&gauss});
  const LinearElasticity<2> elasticity(ElasticModel::PlaneStress, IsotropicElastic{1.0, 0.3});
  SparseMatrix before = assembler.make_matrix();
  assembler.add(gauss, elasticity, &before, nullptr);
  assembler.release_pattern();
  EXPECT_FALSE(assembler.keeps_offsets(gauss));
  EXPECT_EQ(assembler.n_graph_edges(), 0);
  SparseMatrix K = before;
  EXPECT_THROW(assembler.add(gauss, elasticity, &K, nullptr), Error);
  EXPECT_THROW((void)assembler.make_matrix(), Error);
  Vector f = Vector::Zero(dofs.n_field_dofs());
  const auto gravity =
      VectorSource<2>::body_force(ElasticModel::PlaneStress, [](const Vec<2>&) { return Vec<2>(0.0, -1.0); });
  assembler.add(gauss, gravity, nullptr, &f);
  // Σ_I f_I = ∫ b dΩ (the basis is a partition of unity): (0, −1) times the unit square's area.
  double fy = 0.0;
  for (Index i = 0; i < fe.n_basis(); ++i) fy += f[dofs.dof(i, 1)];
  EXPECT_NEAR(fy, -1.0, 1e-12);
  assembler.build_pattern({&gauss});
  SparseMatrix after = assembler.make_matrix();
  assembler.add(gauss, elasticity, &after, nullptr);
  ASSERT_EQ(after.nonZeros(), before.nonZeros());
  EXPECT_TRUE(Eigen::Map<const Vector>(after.valuePtr(), after.nonZeros()) ==
              Eigen::Map<const Vector>(before.valuePtr(), before.nonZeros()));
}

// 4096 cells: above the 4000-cell threshold for threads.
TEST(Assembler, ThreadCountsGiveTheSameMatrix) {
  const Mesh<2> mesh = perturbed_grid<2>(64);
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const LagrangeFE<2> fe(mesh);
  const auto gauss = MeshGauss<2>::with_points_per_direction(mesh, 2);
  for (const Approximation<2>* approximation :
       {static_cast<const Approximation<2>*>(mls.get()), static_cast<const Approximation<2>*>(&fe)}) {
    for (const bool keep_offsets : {true, false}) {  // false: the dense blocks, tile by tile
      const SparseMatrix one = assemble(*approximation, gauss, 1, keep_offsets);
      const SparseMatrix two = assemble(*approximation, gauss, 2, keep_offsets);
      const SparseMatrix three = assemble(*approximation, gauss, 3, keep_offsets);
      ASSERT_EQ(one.nonZeros(), two.nonZeros());
      ASSERT_EQ(two.nonZeros(), three.nonZeros());
      const Eigen::Map<const Vector> v1(one.valuePtr(), one.nonZeros()), v2(two.valuePtr(), two.nonZeros()),
          v3(three.valuePtr(), three.nonZeros());
      EXPECT_EQ((v2 - v3).cwiseAbs().maxCoeff(), 0.0) << approximation->name();
      EXPECT_LT((v1 - v2).cwiseAbs().maxCoeff(), 1e-13 * v1.cwiseAbs().maxCoeff()) << approximation->name();
      EXPECT_GT(v1.cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

}  // namespace
}  // namespace xefg

namespace xefg {
namespace {

// The assembly pool: every index once per run, many runs on the same threads, exceptions
// carried to the caller and the pool still usable after one.
TEST(ThreadPool, RunsEveryIndexOncePerRunAndRethrows) {
  ThreadPool pool(3);
  ASSERT_EQ(pool.size(), 3);
  std::vector<std::atomic<int>> hits(3);
  for (int run = 0; run < 2000; ++run) pool.run([&](int t) { hits[static_cast<std::size_t>(t)].fetch_add(1); });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 2000);
  EXPECT_THROW(pool.run([](int t) {
    if (t == 2) throw NumericalError("worker 2 failed");
  }),
               NumericalError);
  int sum = 0;
  std::mutex m;
  pool.run([&](int t) {
    const std::lock_guard lock(m);
    sum += t;
  });
  EXPECT_EQ(sum, 0 + 1 + 2);
  ThreadPool single(1);
  int calls = 0;
  single.run([&](int t) { calls += 1 + t; });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace xefg
