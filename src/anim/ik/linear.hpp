// Internal: the small dense linear algebra the Jacobian solvers need (m ≤ 6 rows), in double.
// Matrices are row-major: a[r * m + c].
#pragma once

namespace glskin::anim::ik::detail {

inline constexpr int kMaxRows = 6;

// Solves A x = b for a symmetric positive definite m×m A by Cholesky, A = L Lᵀ (Golub & Van Loan,
// Algorithm 4.2.1), then forward and back substitution. Returns false (x untouched) when A is not
// positive definite to working precision.
bool cholesky_solve(const double* a, int m, const double* b, double* x);

// x = A⁺ b for a symmetric positive semi-definite m×m A: the Moore-Penrose pseudo-inverse from the
// eigen-decomposition A = V diag(σ) Vᵀ (cyclic Jacobi rotations, Golub & Van Loan 8.5), inverting
// only eigenvalues above `relative_cutoff` × the largest, so rank-deficient A (a straight chain) gives
// the minimum-norm solution instead of infinities. With A = J Jᵀ, Jᵀ A⁺ = J⁺.
void pseudo_inverse_solve(const double* a, int m, const double* b, double* x, double relative_cutoff);

}  // namespace glskin::anim::ik::detail
