/// @file reach_min_norm.hpp
/// Internal: distance from the origin to the convex hull of a few points in R^6 by Wolfe's
/// minimum-norm-point algorithm (P. Wolfe, "Finding the nearest point in a polytope", Math.
/// Programming 11, 1976). Used by the grasp evaluator as a hull-free force-closure test: the
/// origin is in the hull of the primitive wrenches iff the distance is 0. Allocation-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace igmp::detail {

/// Result of reach_min_norm_distance.
struct ReachMinNorm {
  /// Distance from the origin to the hull (0 when the origin is inside, up to the tolerance).
  double distance = 0.0;
  /// True when the iteration converged (false: the iteration cap was hit; distance is an upper
  /// bound then).
  bool converged = true;
};

/// Distance from the origin to conv(points) in R^6, points non-empty. The tolerance is relative
/// to the largest squared point norm (1e-12), the origin counts as inside when the distance is
/// below 1e-9 times the largest point norm.
[[nodiscard]] inline ReachMinNorm reach_min_norm_distance(
    std::span<const Eigen::Matrix<double, 6, 1>> points) noexcept {
  using Vec = Eigen::Matrix<double, 6, 1>;
  constexpr int kMaxCorral = 7;  // affinely independent points in R^6
  ReachMinNorm result;
  if (points.empty()) {
    result.distance = 0.0;
    result.converged = false;
    return result;
  }
  double scale2 = 0.0;
  std::size_t first = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double n2 = points[i].squaredNorm();
    scale2 = std::max(scale2, n2);
    if (n2 < best) {
      best = n2;
      first = i;
    }
  }
  const double eps = 1e-12 * scale2;
  const double inside2 = 1e-18 * scale2;
  std::array<std::size_t, kMaxCorral + 1> corral{};
  std::array<double, kMaxCorral + 1> weight{};
  int size = 1;
  corral[0] = first;
  weight[0] = 1.0;
  Vec x = points[first];
  for (int major = 0; major < 200; ++major) {
    if (x.squaredNorm() <= inside2) {
      result.distance = 0.0;
      return result;
    }
    // Step 1: the point most opposite to x.
    std::size_t j = 0;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = x.dot(points[i]);
      if (d < lowest) {
        lowest = d;
        j = i;
      }
    }
    if (lowest >= x.squaredNorm() - eps) {
      result.distance = x.norm();
      return result;
    }
    if (std::find(corral.begin(), corral.begin() + size, j) != corral.begin() + size) {
      // Rounding: the most opposite point is already in the corral; x is optimal to precision.
      result.distance = x.norm();
      return result;
    }
    if (size == kMaxCorral + 1) break;  // cannot happen with exact arithmetic
    corral[size] = j;
    weight[size] = 0.0;
    ++size;
    // Step 2: minor cycles.
    for (int minor = 0; minor < 2 * kMaxCorral + 2; ++minor) {
      // Affine minimum-norm point of the corral: [G 1; 1' 0] [a; mu] = [0; 1].
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCorral + 2, kMaxCorral + 2>
          system(size + 1, size + 1);
      for (int a = 0; a < size; ++a) {
        for (int b = a; b < size; ++b)
          system(a, b) = system(b, a) = points[corral[a]].dot(points[corral[b]]);
        system(a, size) = system(size, a) = 1.0;
      }
      system(size, size) = 0.0;
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCorral + 2, 1> rhs(size + 1);
      rhs.setZero();
      rhs(size) = 1.0;
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCorral + 2, 1> solution =
          system.fullPivLu().solve(rhs);
      bool all_positive = solution.head(size).allFinite();
      for (int a = 0; a < size && all_positive; ++a) all_positive = solution(a) > 1e-14;
      if (all_positive) {
        for (int a = 0; a < size; ++a) weight[a] = solution(a);
        break;
      }
      if (!solution.head(size).allFinite()) {
        // Affinely dependent corral (rounding): drop the newest point and stop the cycle.
        --size;
        break;
      }
      // Move from the current weights toward the affine solution until a weight hits zero.
      double theta = 1.0;
      for (int a = 0; a < size; ++a)
        if (solution(a) <= 1e-14) {
          const double denominator = weight[a] - solution(a);
          if (denominator > 0.0) theta = std::min(theta, weight[a] / denominator);
        }
      for (int a = 0; a < size; ++a) weight[a] = (1.0 - theta) * weight[a] + theta * solution(a);
      int kept = 0;
      for (int a = 0; a < size; ++a)
        if (weight[a] > 1e-14) {
          corral[kept] = corral[a];
          weight[kept] = weight[a];
          ++kept;
        }
      size = std::max(kept, 1);
      if (kept == 0) weight[0] = 1.0;
    }
    double total = 0.0;
    for (int a = 0; a < size; ++a) total += weight[a];
    x.setZero();
    for (int a = 0; a < size; ++a) x += (weight[a] / total) * points[corral[a]];
  }
  result.distance = x.norm();
  result.converged = false;
  return result;
}

}  // namespace igmp::detail
