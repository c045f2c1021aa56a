// The small dense solvers behind the Jacobian methods, against hand-computed values.
#include "anim/ik/linear.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace glskin::anim::ik::detail;

TEST(Linear, CholeskySolvesAHandSystem) {
  // A = [[4, 2, 0], [2, 5, 3], [0, 3, 6]], x = (1, -1, 2) → b = A x = (2, 3, 9).
  const double a[9] = {4, 2, 0, 2, 5, 3, 0, 3, 6};
  const double b[3] = {2, 3, 9};
  double x[3] = {};
  ASSERT_TRUE(cholesky_solve(a, 3, b, x));
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], -1.0, 1e-12);
  EXPECT_NEAR(x[2], 2.0, 1e-12);
}

TEST(Linear, CholeskyRejectsSingularAndIndefiniteMatrices) {
  const double singular[4] = {1, 1, 1, 1};
  const double indefinite[4] = {1, 2, 2, 1};
  const double b[2] = {1, 1};
  double x[2] = {7, 7};
  EXPECT_FALSE(cholesky_solve(singular, 2, b, x));
  EXPECT_FALSE(cholesky_solve(indefinite, 2, b, x));
  EXPECT_EQ(x[0], 7.0);
}

TEST(Linear, CholeskySixBySix) {
  // A = I + u uᵀ with u = (1..6): Sherman-Morrison gives A⁻¹ b = b - u (u·b) / (1 + u·u).
  double a[36], b[6], x[6], u[6];
  for (int i = 0; i < 6; ++i) u[i] = i + 1, b[i] = 1.0;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) a[r * 6 + c] = (r == c ? 1.0 : 0.0) + u[r] * u[c];
  }
  ASSERT_TRUE(cholesky_solve(a, 6, b, x));
  const double ub = 21.0, uu = 91.0;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x[i], 1.0 - u[i] * ub / (1.0 + uu), 1e-12);
}

TEST(Linear, PseudoInverseOfAFullRankMatrixIsTheInverse) {
  const double a[9] = {4, 2, 0, 2, 5, 3, 0, 3, 6};
  const double b[3] = {2, 3, 9};
  double x[3];
  pseudo_inverse_solve(a, 3, b, x, 1e-9);
  EXPECT_NEAR(x[0], 1.0, 1e-10);
  EXPECT_NEAR(x[1], -1.0, 1e-10);
  EXPECT_NEAR(x[2], 2.0, 1e-10);
}

TEST(Linear, PseudoInverseOfARankOneMatrixIsTheMinimumNormSolution) {
  // A = v vᵀ with v = (1, 2, 2) (|v|² = 9): A⁺ = v vᵀ / 81. For b = (1, 0, 0): A⁺ b = v / 81; for b ⟂ v: 0.
  const double a[9] = {1, 2, 2, 2, 4, 4, 2, 4, 4};
  const double b[3] = {1, 0, 0};
  double x[3];
  pseudo_inverse_solve(a, 3, b, x, 1e-9);
  EXPECT_NEAR(x[0], 1.0 / 81.0, 1e-12);
  EXPECT_NEAR(x[1], 2.0 / 81.0, 1e-12);
  EXPECT_NEAR(x[2], 2.0 / 81.0, 1e-12);
  const double perp[3] = {2, -1, 0};
  pseudo_inverse_solve(a, 3, perp, x, 1e-9);
  for (double v : x) EXPECT_NEAR(v, 0.0, 1e-12);
  const double zero[9] = {};
  pseudo_inverse_solve(zero, 3, b, x, 1e-9);  // the zero matrix: A⁺ = 0, no division by zero
  for (double v : x) EXPECT_EQ(v, 0.0);
}

}  // namespace
