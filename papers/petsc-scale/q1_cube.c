/* PETSc's own solve of the H8 (Q1) elasticity cube, the equivalent of PETSc's
 * src/ksp/tutorials/ex56.c (Debian's petsc-dev ships no tutorials): a unit cube of n^3 equal
 * trilinear hexahedra, E = 1000, nu = 0.3, clamped on x = 0, a uniform traction (0.5, -1, 0.2) on
 * x = 1 (tests/scenes/petsc/cube-h8.toml), assembled from one element matrix (2 x 2 x 2 Gauss,
 * as ex56 does), the clamped dofs eliminated symmetrically (MatZeroRowsColumns), the rigid-body
 * near-null space from the coordinates (MatNullSpaceCreateRigidBody), then KSPSolve with the
 * command line's options (-ksp_type cg -pc_type gamg -ksp_rtol ...). Prints dofs, the assembly,
 * set-up and solve times, iterations, the true relative residual and the reaction balance.
 * Build: mpicc q1_cube.c $(pkg-config --cflags --libs PETSc) -o q1_cube    Run: ./q1_cube -n 70 */
#include <petscksp.h>

/* The 24 x 24 stiffness of an h-cube trilinear hexahedron (nodes in lexicographic order of
 * (i, j, k) in {0,1}^3) by 2 x 2 x 2 Gauss; isotropic D (Voigt: xx yy zz yz xz xy). */
static void element_matrix(double h, double E, double nu, double ke[24][24]) {
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double g = 0.5 / sqrt(3.0), w = h * h * h / 8.0;
  double D[6][6] = {{0}};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) D[a][b] = lambda;
    D[a][a] = lambda + 2 * mu;
    D[a + 3][a + 3] = mu;
  }
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) ke[i][j] = 0.0;
  for (int q = 0; q < 8; ++q) {
    const double xi[3] = {0.5 + ((q & 1) ? g : -g), 0.5 + ((q & 2) ? g : -g), 0.5 + ((q & 4) ? g : -g)};
    double B[6][24] = {{0}};
    for (int a = 0; a < 8; ++a) {
      const int c[3] = {a & 1, (a >> 1) & 1, (a >> 2) & 1};
      double N[3], dN[3];
      for (int d = 0; d < 3; ++d) N[d] = c[d] ? xi[d] : 1 - xi[d], dN[d] = (c[d] ? 1.0 : -1.0) / h;
      const double grad[3] = {dN[0] * N[1] * N[2], N[0] * dN[1] * N[2], N[0] * N[1] * dN[2]};
      B[0][3 * a] = grad[0], B[1][3 * a + 1] = grad[1], B[2][3 * a + 2] = grad[2];
      B[3][3 * a + 1] = grad[2], B[3][3 * a + 2] = grad[1];
      B[4][3 * a] = grad[2], B[4][3 * a + 2] = grad[0];
      B[5][3 * a] = grad[1], B[5][3 * a + 1] = grad[0];
    }
    for (int i = 0; i < 24; ++i)
      for (int j = 0; j < 24; ++j) {
        double s = 0.0;
        for (int r = 0; r < 6; ++r)
          for (int t = 0; t < 6; ++t) s += B[r][i] * D[r][t] * B[t][j];
        ke[i][j] += w * s;
      }
  }
}

int main(int argc, char** argv) {
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscInt n = 10;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  const PetscInt m = n + 1, n_nodes = m * m * m, n_dofs = 3 * n_nodes;
  const double h = 1.0 / (double)n, traction[3] = {0.5, -1.0, 0.2};
  double t0 = MPI_Wtime();
  static double ke[24][24];
  element_matrix(h, 1000.0, 0.3, ke);
  Mat A;
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, n_dofs, n_dofs, 81, NULL, &A));
  PetscCall(MatSetBlockSize(A, 3));
  PetscCall(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
  for (PetscInt k = 0; k < n; ++k)
    for (PetscInt j = 0; j < n; ++j)
      for (PetscInt i = 0; i < n; ++i) {
        PetscInt nodes[8];
        for (int a = 0; a < 8; ++a)
          nodes[a] = (i + (a & 1)) + m * ((j + ((a >> 1) & 1)) + m * (k + ((a >> 2) & 1)));
        PetscCall(MatSetValuesBlocked(A, 8, nodes, 8, nodes, &ke[0][0], ADD_VALUES));
      }
  PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  Vec b, x, coordinates;
  PetscCall(MatCreateVecs(A, &x, &b));
  PetscCall(VecDuplicate(b, &coordinates));
  PetscScalar *f, *X;
  PetscCall(VecGetArray(b, &f));
  PetscCall(VecGetArray(coordinates, &X));
  PetscInt* clamped;
  PetscCall(PetscMalloc1(3 * m * m, &clamped));
  PetscInt n_clamped = 0;
  for (PetscInt k = 0; k < m; ++k)
    for (PetscInt j = 0; j < m; ++j)
      for (PetscInt i = 0; i < m; ++i) {
        const PetscInt p = i + m * (j + m * k);
        X[3 * p] = i * h, X[3 * p + 1] = j * h, X[3 * p + 2] = k * h;
        if (i == 0)
          for (int c = 0; c < 3; ++c) clamped[n_clamped++] = 3 * p + c;
        if (i == n) { /* the x = 1 face: each of its quads gives a quarter of t h^2 to its corners */
          const double share = ((j == 0 || j == n) ? 0.5 : 1.0) * ((k == 0 || k == n) ? 0.5 : 1.0) * h * h;
          for (int c = 0; c < 3; ++c) f[3 * p + c] = traction[c] * share;
        }
      }
  PetscCall(VecRestoreArray(coordinates, &X));
  PetscCall(VecRestoreArray(b, &f));
  Mat K; /* the unconstrained matrix, for the reactions */
  PetscCall(MatDuplicate(A, MAT_COPY_VALUES, &K));
  PetscCall(VecSet(x, 0.0));
  PetscCall(MatZeroRowsColumns(A, n_clamped, clamped, 1.0, x, b));
  MatNullSpace near_null;
  PetscCall(MatNullSpaceCreateRigidBody(coordinates, &near_null));
  PetscCall(MatSetNearNullSpace(A, near_null));
  const double assembly = MPI_Wtime() - t0;

  KSP ksp;
  PetscCall(KSPCreate(PETSC_COMM_SELF, &ksp));
  PetscCall(KSPSetOperators(ksp, A, A));
  PetscCall(KSPSetFromOptions(ksp));
  t0 = MPI_Wtime();
  PetscCall(KSPSetUp(ksp));
  const double setup = MPI_Wtime() - t0;
  t0 = MPI_Wtime();
  PetscCall(KSPSolve(ksp, b, x));
  const double solve = MPI_Wtime() - t0;
  PetscInt iterations;
  KSPConvergedReason reason;
  PetscCall(KSPGetIterationNumber(ksp, &iterations));
  PetscCall(KSPGetConvergedReason(ksp, &reason));

  Vec r;
  PetscReal r_norm, b_norm, sums[3] = {0, 0, 0};
  PetscCall(VecDuplicate(b, &r));
  PetscCall(MatMult(A, x, r));
  PetscCall(VecAYPX(r, -1.0, b));
  PetscCall(VecNorm(r, NORM_2, &r_norm));
  PetscCall(VecNorm(b, NORM_2, &b_norm));
  /* The reaction on the clamped face: (K u)_i at its dofs; with the load it sums to zero. */
  PetscCall(MatMult(K, x, r));
  const PetscScalar* ku;
  PetscCall(VecGetArrayRead(r, &ku));
  for (PetscInt c = 0; c < n_clamped; ++c) sums[clamped[c] % 3] += ku[clamped[c]];
  PetscCall(VecRestoreArrayRead(r, &ku));
  PetscCall(PetscPrintf(PETSC_COMM_SELF,
                        "{\"dofs\": %" PetscInt_FMT ", \"assembly_s\": %.3f, \"setup_s\": %.3f, \"solve_s\": %.3f, "
                        "\"iterations\": %" PetscInt_FMT ", \"reason\": \"%s\", \"relative_residual\": %.3e, "
                        "\"reaction\": [%.9g, %.9g, %.9g], \"load\": [%.9g, %.9g, %.9g]}\n",
                        n_dofs, assembly, setup, solve, iterations, KSPConvergedReasons[reason], r_norm / b_norm,
                        sums[0], sums[1], sums[2], traction[0], traction[1], traction[2]));
  PetscCall(PetscFree(clamped));
  PetscCall(VecDestroy(&r));
  PetscCall(VecDestroy(&coordinates));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscCall(MatNullSpaceDestroy(&near_null));
  PetscCall(MatDestroy(&K));
  PetscCall(MatDestroy(&A));
  PetscCall(KSPDestroy(&ksp));
  PetscCall(PetscFinalize());
  return reason > 0 ? 0 : 1;
}
