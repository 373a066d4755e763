// Iterative radix-2 Cooley-Tukey FFT: bit-reversal permutation, then log2(n) stages of
// butterflies.  The twiddle factors are cos/sin evaluated directly per index (no
// recurrence, rounding error O(eps log n)); the table of the last size used is kept per
// thread, since the estimators call the transform many times at one size.
#include "fft.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace suspension::analysis::detail {
namespace {

// Twiddle factors of every stage, stage by stage: for a butterfly span len = 2, 4, ..., n
// the entries [len/2 - 1, len - 1) hold exp(-2 pi i k / len), k < len/2 (forward sign;
// the inverse conjugates).  Contiguous per stage, so the inner loop streams both arrays.
// One table per size is kept per thread: the estimators transform many series of a few
// sizes, and cos/sin would otherwise cost as much as the transform.
const std::vector<std::complex<double>>& twiddle_table(std::size_t n) {
  thread_local std::vector<std::vector<std::complex<double>>> tables(64);
  std::size_t log2n = 0;
  while ((std::size_t{1} << log2n) < n) ++log2n;
  std::vector<std::complex<double>>& table = tables[log2n];
  if (table.size() != n - 1) {
    table.resize(n - 1);
    for (std::size_t len = 2; len <= n; len <<= 1)
      for (std::size_t k = 0; k < len / 2; ++k) {
        const double angle =
            -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(len);
        table[len / 2 - 1 + k] = {std::cos(angle), std::sin(angle)};
      }
  }
  return table;
}

}  // namespace

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

void fft_in_place(std::vector<std::complex<double>>& data, bool inverse) {
  const std::size_t n = data.size();
  assert(n > 0 && (n & (n - 1)) == 0 && "fft size must be a power of two");
  if (n < 2) return;
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  const std::vector<std::complex<double>>& twiddle = twiddle_table(n);
  const double sign = inverse ? -1.0 : 1.0;  // conjugate the table for the inverse
  // Plain doubles: std::complex's operator* checks for inf/nan (__muldc3), slow here.
  auto* z = reinterpret_cast<double*>(data.data());
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2;
    const std::complex<double>* w = twiddle.data() + (half - 1);
    for (std::size_t start = 0; start < n; start += len) {
      double* u = z + 2 * start;
      double* v = z + 2 * (start + half);
      for (std::size_t k = 0; k < half; ++k) {
        const double wr = w[k].real();
        const double wi = sign * w[k].imag();
        const double tr = wr * v[2 * k] - wi * v[2 * k + 1];
        const double ti = wr * v[2 * k + 1] + wi * v[2 * k];
        v[2 * k] = u[2 * k] - tr;
        v[2 * k + 1] = u[2 * k + 1] - ti;
        u[2 * k] += tr;
        u[2 * k + 1] += ti;
      }
    }
  }
}

std::vector<double> lagged_products(std::span<const double> x, std::size_t max_lag) {
  const std::size_t n = x.size();
  assert(max_lag < n);
  const std::size_t size = std::max<std::size_t>(4, next_power_of_two(2 * n));
  const std::size_t half = size / 2;
  // Pack z_k = x_2k + i x_2k+1 (zero padded) and transform at half length.
  std::vector<std::complex<double>> z(half, {0.0, 0.0});
  for (std::size_t j = 0; j < n; ++j) {
    if (j % 2 == 0)
      z[j / 2].real(x[j]);
    else
      z[j / 2].imag(x[j]);
  }
  fft_in_place(z, false);
  // Unpack X_k = E_k + w^k O_k (w = exp(-2 pi i / size)) for k = 0..half and form the
  // power spectrum P_k = |X_k|^2 (P_{size-k} = P_k for real x).
  const std::vector<std::complex<double>>& full = twiddle_table(size);
  const std::complex<double>* w = full.data() + (half - 1);  // exp(-2 pi i k / size), k < half
  std::vector<double> power(half + 1);
  for (std::size_t k = 0; k <= half; ++k) {
    const std::complex<double> zk = z[k % half];
    const std::complex<double> zc = std::conj(z[(half - k) % half]);
    const std::complex<double> even = 0.5 * (zk + zc);
    const std::complex<double> odd_times_i = 0.5 * (zk - zc);  // i O_k
    // w^k for k = half is -1.
    const std::complex<double> wk = k < half ? w[k] : std::complex<double>{-1.0, 0.0};
    // X = E + w^k O = E - i w^k (i O).
    const std::complex<double> xk = even + std::complex<double>{0.0, -1.0} * wk * odd_times_i;
    power[k] = std::norm(xk);
  }
  // Inverse, also at half length: Y_k = (P_k + P_{k+half}) + i conj(w^k) (P_k - P_{k+half})
  // gives y_m = size (r_2m + i r_2m+1) with r the inverse transform of P.
  for (std::size_t k = 0; k < half; ++k) {
    const double p = power[k];
    const double q = power[half - k];  // P_{k+half} = P_{half-k} by symmetry
    const std::complex<double> wk_conj = std::conj(w[k]);
    z[k] = std::complex<double>{p + q, 0.0} + std::complex<double>{0.0, 1.0} * wk_conj * (p - q);
  }
  fft_in_place(z, true);
  std::vector<double> products(max_lag + 1);
  const double scale = 1.0 / static_cast<double>(size);
  for (std::size_t t = 0; t <= max_lag; ++t)
    products[t] = (t % 2 == 0 ? z[t / 2].real() : z[t / 2].imag()) * scale;
  return products;
}

}  // namespace suspension::analysis::detail
