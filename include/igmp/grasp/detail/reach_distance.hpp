/// @file reach_distance.hpp
/// Internal distance primitives of the hand self-collision model (hand_collision.hpp): point to
/// segment, segment to segment, segment to box. Eigen only.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace igmp::detail {

/// Squared distance from point p to the segment [a, b] (a == b allowed).
[[nodiscard]] inline double reach_point_segment_distance2(const Eigen::Vector3d& p,
                                                          const Eigen::Vector3d& a,
                                                          const Eigen::Vector3d& b) noexcept {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  double t = length2 > 0.0 ? (p - a).dot(ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

/// Squared distance between the segments [p1, q1] and [p2, q2] (either may be a point), by the
/// clamped closest-point parameters of the two infinite lines (Ericson, Real-Time Collision
/// Detection, 5.1.9), with the parallel case handled by fixing s = 0.
[[nodiscard]] inline double reach_segment_segment_distance2(const Eigen::Vector3d& p1,
                                                            const Eigen::Vector3d& q1,
                                                            const Eigen::Vector3d& p2,
                                                            const Eigen::Vector3d& q2) noexcept {
  constexpr double kEpsilon = 1e-18;
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kEpsilon && e <= kEpsilon) return r.squaredNorm();
  if (a <= kEpsilon) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEpsilon) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;  // >= 0
      s = denominator > kEpsilon * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0)
                                         : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
}

/// Distance from point p to the axis-aligned box [-h, h] (0 inside).
[[nodiscard]] inline double reach_point_box_distance(const Eigen::Vector3d& p,
                                                     const Eigen::Vector3d& h) noexcept {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

/// Distance from the segment [a, b] to the axis-aligned box [-h, h] (segment in the box frame).
/// The distance along the segment is a convex function of the parameter (distance to a convex set
/// composed with an affine map), so a golden-section search finds its minimum; 48 steps shrink the
/// bracket to 1e-10 of the segment length.
[[nodiscard]] inline double reach_segment_box_distance(const Eigen::Vector3d& a,
                                                       const Eigen::Vector3d& b,
                                                       const Eigen::Vector3d& h) noexcept {
  const auto f = [&](double t) { return reach_point_box_distance(a + t * (b - a), h); };
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 48 && f1 + f2 > 0.0; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(0.0), f(1.0)});
}

}  // namespace igmp::detail
