// Internal: an iterative radix-2 complex FFT and the real-data autocorrelation built on
// it, for autocovariances in O(n log n).
#pragma once

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace suspension::analysis::detail {

// In-place discrete Fourier transform, X_k = sum_j x_j exp(-+ 2 pi i j k / n) (minus
// sign forward), unnormalised in both directions.  data.size() must be a power of two.
void fft_in_place(std::vector<std::complex<double>>& data, bool inverse);

// Smallest power of two >= n (n >= 1).
std::size_t next_power_of_two(std::size_t n);

// Lagged products S_t = sum_i x_i x_{i+t} for t = 0..max_lag of a real sequence, by
// zero padding to a power of two >= 2 n and one half-length complex FFT each way (the
// real-input packing of two real samples into one complex one).  max_lag < x.size().
std::vector<double> lagged_products(std::span<const double> x, std::size_t max_lag);

}  // namespace suspension::analysis::detail
