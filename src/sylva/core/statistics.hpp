#pragma once
// Batch statistics: a Monte Carlo estimate made of independent batches (each a complete estimate with its
// own random stream) is the mean of the batch values, and its standard error is their spread,
// sqrt(sum (x_i - mean)^2 / ((n - 1) n)).

#include <cmath>
#include <cstddef>

namespace sylva {

struct MeanError {
  double mean = 0, standard_error = 0;
};

// The standard error of a mean of value(i) over batches i = 0 .. n - 1 (0 when n < 2).
template <typename Value>
double batch_standard_error(std::size_t n, double mean, Value&& value) {
  if (n < 2) return 0.0;
  double q = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = value(i) - mean;
    q += x * x;
  }
  return std::sqrt(q / double(n - 1) / double(n));
}

// The mean and standard error of value(i) over batches i = 0 .. n - 1. The sums run in batch order, so
// the result does not depend on threads.
template <typename Value>
MeanError batch_mean(std::size_t n, Value&& value) {
  MeanError out;
  if (n == 0) return out;
  for (std::size_t i = 0; i < n; ++i) out.mean += value(i);
  out.mean /= double(n);
  out.standard_error = batch_standard_error(n, out.mean, value);
  return out;
}

}  // namespace sylva
