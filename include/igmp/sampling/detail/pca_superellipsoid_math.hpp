/// @file pca_superellipsoid_math.hpp
/// Internal stop-gap: the signed powers and the surface of eq. (4.3) until
/// `igmp/geometry/superellipsoid.hpp` lands; the region switches to that header then and this file
/// goes away. Nobody outside sampling/ should include it.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace igmp::detail {

/// c(w, m) = sgn(cos w) |cos w|^m (FACTS.md §3): the signed power keeps the quadrant of eq. (4.1)
/// that a plain cos^m would lose for negative cosines.
inline double pca_signed_cos(double w, double m) {
  const double c = std::cos(w);
  return std::copysign(std::pow(std::abs(c), m), c);
}

/// s(w, m) = sgn(sin w) |sin w|^m.
inline double pca_signed_sin(double w, double m) {
  const double s = std::sin(w);
  return std::copysign(std::pow(std::abs(s), m), s);
}

/// Point r(eta, omega) of eq. (4.3) on the superellipsoid with semi-axes a and exponents e1, e2.
inline Eigen::Vector3d pca_superellipsoid_point(const Eigen::Vector3d& a, double eta, double omega,
                                                double e1, double e2) {
  const double ce = pca_signed_cos(eta, e1);
  return {a.x() * ce * pca_signed_cos(omega, e2), a.y() * ce * pca_signed_sin(omega, e2),
          a.z() * pca_signed_sin(eta, e1)};
}

}  // namespace igmp::detail
