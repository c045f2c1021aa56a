#include "anim/ik/linear.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim::ik::detail {

bool cholesky_solve(const double* a, int m, const double* b, double* x) {
  double l[kMaxRows * kMaxRows] = {};
  for (int j = 0; j < m; ++j) {
    double d = a[j * m + j];
    for (int k = 0; k < j; ++k) d -= l[j * m + k] * l[j * m + k];
    if (!(d > 0.0)) return false;
    l[j * m + j] = std::sqrt(d);
    for (int i = j + 1; i < m; ++i) {
      double s = a[i * m + j];
      for (int k = 0; k < j; ++k) s -= l[i * m + k] * l[j * m + k];
      l[i * m + j] = s / l[j * m + j];
    }
  }
  double y[kMaxRows];
  for (int i = 0; i < m; ++i) {  // L y = b
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= l[i * m + k] * y[k];
    y[i] = s / l[i * m + i];
  }
  for (int i = m - 1; i >= 0; --i) {  // Lᵀ x = y
    double s = y[i];
    for (int k = i + 1; k < m; ++k) s -= l[k * m + i] * x[k];
    x[i] = s / l[i * m + i];
  }
  return true;
}

void pseudo_inverse_solve(const double* a_in, int m, const double* b, double* x, double relative_cutoff) {
  double a[kMaxRows * kMaxRows], v[kMaxRows * kMaxRows] = {};
  std::copy(a_in, a_in + m * m, a);
  for (int i = 0; i < m; ++i) v[i * m + i] = 1.0;
  // Cyclic Jacobi: each rotation zeroes one off-diagonal pair; a few sweeps suffice for 6×6.
  for (int sweep = 0; sweep < 32; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (int p = 0; p < m; ++p) {
      diag += a[p * m + p] * a[p * m + p];
      for (int q = p + 1; q < m; ++q) off += a[p * m + q] * a[p * m + q];
    }
    if (off <= 1e-30 * diag || off == 0.0) break;
    for (int p = 0; p < m; ++p) {
      for (int q = p + 1; q < m; ++q) {
        const double apq = a[p * m + q];
        if (apq == 0.0) continue;
        // Angle θ with tan 2θ = 2 a_pq / (a_qq - a_pp); t = tan θ, the smaller root.
        const double tau = (a[q * m + q] - a[p * m + p]) / (2.0 * apq);
        const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
        const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
        for (int k = 0; k < m; ++k) {  // A ← A J (columns p, q)
          const double akp = a[k * m + p], akq = a[k * m + q];
          a[k * m + p] = c * akp - s * akq;
          a[k * m + q] = s * akp + c * akq;
        }
        for (int k = 0; k < m; ++k) {  // A ← Jᵀ A (rows p, q)
          const double apk = a[p * m + k], aqk = a[q * m + k];
          a[p * m + k] = c * apk - s * aqk;
          a[q * m + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < m; ++k) {  // V ← V J
          const double vkp = v[k * m + p], vkq = v[k * m + q];
          v[k * m + p] = c * vkp - s * vkq;
          v[k * m + q] = s * vkp + c * vkq;
        }
      }
    }
  }
  double largest = 0.0;
  for (int i = 0; i < m; ++i) largest = std::max(largest, std::abs(a[i * m + i]));
  const double cutoff = relative_cutoff * largest;
  // x = V diag(1/σ) Vᵀ b over the eigenvalues above the cutoff.
  for (int i = 0; i < m; ++i) x[i] = 0.0;
  for (int k = 0; k < m; ++k) {
    const double sigma = a[k * m + k];
    if (!(sigma > cutoff) || sigma <= 0.0) continue;
    double proj = 0.0;
    for (int i = 0; i < m; ++i) proj += v[i * m + k] * b[i];
    proj /= sigma;
    for (int i = 0; i < m; ++i) x[i] += v[i * m + k] * proj;
  }
}

}  // namespace glskin::anim::ik::detail
