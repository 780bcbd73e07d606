/// @file reach_point_grid.hpp
/// Internal: a uniform grid over a fixed point set (the object's pointshell, object frame) that
/// answers "is any point within distance d of this segment?" by visiting only the cells the
/// segment's inflated bounding box covers. Used to keep parked and contact fingers off the object.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "igmp/grasp/detail/reach_distance.hpp"

namespace igmp::detail {

class ReachPointGrid {
 public:
  ReachPointGrid() = default;

  /// Buckets `points` into cubic cells of edge `cell` (> 0), CSR layout, deterministic.
  ReachPointGrid(std::span<const Eigen::Vector3d> points, double cell)
      : points_(points.begin(), points.end()), cell_(cell), inverse_cell_(1.0 / cell) {
    Eigen::AlignedBox3d box;
    for (const auto& p : points_) box.extend(p);
    origin_ = box.min();
    for (int a = 0; a < 3; ++a)
      dims_[a] = std::max<std::int64_t>(
          1,
          static_cast<std::int64_t>(std::floor((box.max()(a) - origin_(a)) * inverse_cell_)) + 1);
    const auto cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    offsets_.assign(cells + 1, 0);
    std::vector<std::size_t> cell_of(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      cell_of[i] = linear(clamped_cell(points_[i]));
      ++offsets_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
    indices_.resize(points_.size());
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t i = 0; i < points_.size(); ++i)
      indices_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  /// True when some point is closer than `distance` to the segment [a, b].
  [[nodiscard]] bool any_within(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double distance) const noexcept {
    if (points_.empty()) return false;
    const Eigen::Vector3d lo = a.cwiseMin(b) - Eigen::Vector3d::Constant(distance);
    const Eigen::Vector3d hi = a.cwiseMax(b) + Eigen::Vector3d::Constant(distance);
    std::array<std::int64_t, 3> c0{}, c1{};
    for (int k = 0; k < 3; ++k) {
      const double l = (lo(k) - origin_(k)) * inverse_cell_;
      const double h = (hi(k) - origin_(k)) * inverse_cell_;
      if (!(h >= 0.0) || !(l < static_cast<double>(dims_[k]))) return false;  // also NaN
      c0[k] = l <= 0.0 ? 0 : static_cast<std::int64_t>(l);
      c1[k] = std::min<std::int64_t>(dims_[k] - 1, static_cast<std::int64_t>(h));
    }
    const double d2 = distance * distance;
    for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t x = c0[0]; x <= c1[0]; ++x) {
          const std::size_t c = linear({x, y, z});
          for (std::uint32_t k = offsets_[c]; k < offsets_[c + 1]; ++k)
            if (reach_point_segment_distance2(points_[indices_[k]], a, b) < d2) return true;
        }
    return false;
  }

 private:
  [[nodiscard]] std::array<std::int64_t, 3> clamped_cell(const Eigen::Vector3d& p) const {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((p(k) - origin_(k)) * inverse_cell_)), 0,
          dims_[k] - 1);
    return c;
  }
  [[nodiscard]] std::size_t linear(const std::array<std::int64_t, 3>& c) const noexcept {
    return static_cast<std::size_t>(c[0] + dims_[0] * (c[1] + dims_[1] * c[2]));
  }

  std::vector<Eigen::Vector3d> points_;
  double cell_ = 1.0;
  double inverse_cell_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace igmp::detail
