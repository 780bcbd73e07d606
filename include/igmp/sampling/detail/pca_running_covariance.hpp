/// @file pca_running_covariance.hpp
/// Internal: running mean and covariance of fixed-size vectors (Welford's update), the O(1)
/// replacement of the thesis' "covariance of the growing data matrix PCAmat" (section 4.1.1).
#pragma once

#include <Eigen/Core>

#include <cstddef>

namespace igmp::detail {

/// Running mean and sample covariance of vectors of size N. add() is O(N^2) and allocation free;
/// Welford's form (delta times the updated deviation) avoids the cancellation of the naive
/// sum-of-squares formula, so the result matches a two-pass batch computation to round-off.
template <int N>
class PcaRunningCovariance {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  /// Adds one sample.
  void add(const Vector& x) {
    ++count_;
    const Vector delta = x - mean_;
    mean_ += delta / static_cast<double>(count_);
    scatter_.noalias() += delta * (x - mean_).transpose();
  }

  /// Number of samples added.
  [[nodiscard]] std::size_t count() const { return count_; }
  /// Mean of the samples (zero when empty).
  [[nodiscard]] const Vector& mean() const { return mean_; }
  /// Sample covariance, denominator n - 1, symmetrised; zero with fewer than two samples.
  [[nodiscard]] Matrix covariance() const {
    if (count_ < 2) return Matrix::Zero();
    const Matrix c = scatter_ / static_cast<double>(count_ - 1);
    return 0.5 * (c + c.transpose());
  }

 private:
  std::size_t count_ = 0;
  Vector mean_ = Vector::Zero();
  Matrix scatter_ = Matrix::Zero();
};

}  // namespace igmp::detail
