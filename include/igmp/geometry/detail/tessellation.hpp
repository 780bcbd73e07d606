/// @file tessellation.hpp
/// Internals of igmp::tessellate (geometry/shapes.hpp): a subdivided box and a surface of
/// revolution built from an (r, z) profile. Not part of the public API; included only by
/// shapes.hpp, after TriangleMesh is defined.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace igmp::detail {

/// Profile point of a surface of revolution about z: radius r >= 0 at height z.
using ProfilePoint = std::pair<double, double>;

/// Cylinder profile from the bottom pole to the top pole (caps are fans around the poles).
inline std::vector<ProfilePoint> cylinder_profile(double radius, double half_length,
                                                  int axial_segments) {
  std::vector<ProfilePoint> profile;
  profile.reserve(static_cast<std::size_t>(axial_segments) + 3);
  profile.emplace_back(0.0, -half_length);
  for (int k = 0; k <= axial_segments; ++k)
    profile.emplace_back(radius, -half_length + 2.0 * half_length * k / axial_segments);
  profile.emplace_back(0.0, half_length);
  return profile;
}

/// Capsule profile (half_length 0: a sphere): bottom hemisphere, side, top hemisphere; the equator
/// ring is not repeated when the side has zero length.
inline std::vector<ProfilePoint> capsule_profile(double radius, double half_length, int rings,
                                                 int axial_segments) {
  constexpr double kHalfPi = 1.57079632679489661923;
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= rings; ++k) {
    const double theta = -kHalfPi + kHalfPi * k / rings;
    profile.emplace_back(k == 0 ? 0.0 : radius * std::cos(theta),
                         -half_length + radius * std::sin(theta));
  }
  const bool has_side = half_length > 0.0;
  if (has_side)
    for (int m = 1; m < axial_segments; ++m)
      profile.emplace_back(radius, -half_length + 2.0 * half_length * m / axial_segments);
  for (int k = has_side ? 0 : 1; k <= rings; ++k) {
    const double theta = kHalfPi * k / rings;
    profile.emplace_back(k == rings ? 0.0 : radius * std::cos(theta),
                         half_length + radius * std::sin(theta));
  }
  return profile;
}

/// Box surface as a lattice of (n+1)^3 points of which only the surface ones are used; vertices are
/// shared between faces so the mesh is closed (every edge in exactly two triangles).
inline TriangleMesh tessellate_box(const Eigen::Vector3d& half, int n) {
  TriangleMesh mesh;
  const int side = n + 1;
  std::vector<std::int64_t> index(static_cast<std::size_t>(side) * side * side, -1);
  auto vertex = [&](int i, int j, int k) -> std::uint32_t {
    auto& slot = index[(static_cast<std::size_t>(i) * side + j) * side + k];
    if (slot < 0) {
      slot = static_cast<std::int64_t>(mesh.vertices.size());
      mesh.vertices.emplace_back(half.x() * (2.0 * i / n - 1.0), half.y() * (2.0 * j / n - 1.0),
                                 half.z() * (2.0 * k / n - 1.0));
    }
    return static_cast<std::uint32_t>(slot);
  };
  // For the face normal to axis a, (u, v) are chosen so that e_u x e_v = +e_a; on the negative
  // face they are swapped so that the cells stay counter-clockwise seen from outside.
  constexpr std::array<std::array<int, 2>, 3> kUv{{{1, 2}, {2, 0}, {0, 1}}};
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = 0; sign < 2; ++sign) {
      int u = kUv[axis][0], v = kUv[axis][1];
      if (sign == 0) std::swap(u, v);
      const int fixed = sign == 0 ? 0 : n;
      auto lattice = [&](int a, int b) {
        std::array<int, 3> c{};
        c[axis] = fixed;
        c[u] = a;
        c[v] = b;
        return vertex(c[0], c[1], c[2]);
      };
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const std::uint32_t p00 = lattice(a, b), p10 = lattice(a + 1, b),
                              p11 = lattice(a + 1, b + 1), p01 = lattice(a, b + 1);
          mesh.triangles.push_back({p00, p10, p11});
          mesh.triangles.push_back({p00, p11, p01});
        }
    }
  }
  return mesh;
}

/// Revolves `profile` (first and last point on the axis, the others off it) with `segments` steps
/// around z. Outward orientation: with phi increasing counter-clockwise about +z and the profile
/// running upward, (v(i,j), v(i,j+1), v(i+1,j+1)) has its normal pointing away from the axis.
inline TriangleMesh tessellate_revolved(const std::vector<ProfilePoint>& profile, int segments) {
  constexpr double kTwoPi = 6.28318530717958647692;
  TriangleMesh mesh;
  const std::size_t rings = profile.size() - 2;  // off-axis profile points
  const auto s = static_cast<std::uint32_t>(segments);
  mesh.vertices.reserve(rings * s + 2);
  mesh.vertices.emplace_back(0.0, 0.0, profile.front().second);
  for (std::size_t i = 1; i + 1 < profile.size(); ++i)
    for (int j = 0; j < segments; ++j) {
      const double phi = kTwoPi * j / segments;
      mesh.vertices.emplace_back(profile[i].first * std::cos(phi), profile[i].first * std::sin(phi),
                                 profile[i].second);
    }
  const auto top = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, profile.back().second);
  auto ring_vertex = [&](std::size_t ring, std::uint32_t j) {
    return static_cast<std::uint32_t>(1 + ring * s + j % s);
  };
  mesh.triangles.reserve(2 * s * rings);
  for (std::uint32_t j = 0; j < s; ++j)
    mesh.triangles.push_back({0u, ring_vertex(0, j + 1), ring_vertex(0, j)});
  for (std::size_t ring = 0; ring + 1 < rings; ++ring)
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::uint32_t a = ring_vertex(ring, j), b = ring_vertex(ring, j + 1),
                          c = ring_vertex(ring + 1, j + 1), d = ring_vertex(ring + 1, j);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  for (std::uint32_t j = 0; j < s; ++j)
    mesh.triangles.push_back({top, ring_vertex(rings - 1, j), ring_vertex(rings - 1, j + 1)});
  return mesh;
}

}  // namespace igmp::detail
