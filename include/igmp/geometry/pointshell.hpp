/// @file pointshell.hpp
/// The object model of the grasp layer (thesis section 3.2): a discrete set of surface points with
/// unit outward normals and a neighbor graph over which the ICRs grow, plus the object's reference
/// point (for torques) and the torque length lambda (Roa and Suarez, Computation of independent
/// contact regions for grasping 3-D objects, IEEE T-RO 2009).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "igmp/core/types.hpp"
#include "igmp/geometry/detail/neighbor_graph.hpp"

namespace igmp {

/// How the neighbor graph of a pointshell is built.
struct NeighborSettings {
  /// Two points are neighbors when closer than this (m). Used when `k_nearest` == 0, and then
  /// > 0. Default 0.0065, the library's choice: about 1.6 times the 4 mm spacing of the generated
  /// shells (PointshellSettings), the 6-8 nearest points on a regular grid.
  double radius = 0.0065;
  /// If > 0: each point is linked to its k nearest points instead (the graph is symmetrised, so
  /// some points get more than k neighbors). Suits irregular (randomly sampled) shells. Default 0,
  /// the radius graph.
  std::size_t k_nearest = 0;
};

/// Points on an object's surface with unit outward normals and an undirected neighbor graph
/// (CSR, std::uint32_t indices), expressed in the object frame.
///
/// The reference point is the point torques are taken about (the centre of mass; the generators
/// use the object centre, the origin). The torque length lambda is the largest distance from the
/// reference point to a point of the shell: dividing torques by it makes wrench-space quality
/// independent of the object's scale (the convention of GraspIt and of the ICR codes of Roa and
/// Suarez, IEEE T-RO 2009).
class Pointshell {
 public:
  /// Builds a shell from explicit data. `neighbor_offsets` has size() + 1 entries starting at 0,
  /// non-decreasing, ending at neighbor_indices.size(); indices are < size(), no self loops, and
  /// the graph must be symmetric. Normals are normalised here. `reference_point` defaults to the
  /// centroid of the points. Throws InvalidArgumentError naming the argument on empty input, size
  /// mismatch, non-finite values, zero-length normals or a malformed graph.
  Pointshell(std::vector<Vector3> points, std::vector<Vector3> normals,
             std::vector<std::uint32_t> neighbor_offsets,
             std::vector<std::uint32_t> neighbor_indices,
             std::optional<Vector3> reference_point = std::nullopt)
      : points_(std::move(points)),
        normals_(std::move(normals)),
        offsets_(std::move(neighbor_offsets)),
        indices_(std::move(neighbor_indices)) {
    validate_points_and_normals();
    validate_graph();
    finish(reference_point);
  }

  /// Builds a shell and its neighbor graph from points and normals (see NeighborSettings).
  [[nodiscard]] static Pointshell from_points(std::vector<Vector3> points,
                                              std::vector<Vector3> normals,
                                              const NeighborSettings& neighbors = {},
                                              std::optional<Vector3> reference_point = {}) {
    if (points.empty()) throw InvalidArgumentError("points", "is empty");
    if (neighbors.k_nearest == 0) require_positive(neighbors.radius, "neighbors.radius");
    for (std::size_t i = 0; i < points.size(); ++i)
      require_finite(points[i], "points[" + std::to_string(i) + "]");
    detail::CsrGraph g;
    if (neighbors.k_nearest > 0) {
      g = detail::knn_graph(points, neighbors.k_nearest, typical_spacing(points));
    } else {
      g = detail::radius_graph(points, neighbors.radius);
    }
    return Pointshell(std::move(points), std::move(normals), std::move(g.offsets),
                      std::move(g.indices), reference_point);
  }

  /// Number of points.
  [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }
  /// Point i in the object frame (i < size(), unchecked).
  [[nodiscard]] const Vector3& point(std::size_t i) const noexcept { return points_[i]; }
  /// Unit outward normal at point i (unchecked).
  [[nodiscard]] const Vector3& normal(std::size_t i) const noexcept { return normals_[i]; }
  /// All points.
  [[nodiscard]] const std::vector<Vector3>& points() const noexcept { return points_; }
  /// All unit outward normals.
  [[nodiscard]] const std::vector<Vector3>& normals() const noexcept { return normals_; }
  /// Neighbors of point i in the graph (unchecked i).
  [[nodiscard]] std::span<const std::uint32_t> neighbors(std::size_t i) const noexcept {
    return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
  }
  /// CSR offsets (size() + 1 entries) and indices of the neighbor graph.
  [[nodiscard]] const std::vector<std::uint32_t>& neighbor_offsets() const noexcept {
    return offsets_;
  }
  [[nodiscard]] const std::vector<std::uint32_t>& neighbor_indices() const noexcept {
    return indices_;
  }
  /// The point torques are taken about (centre of mass / centroid), object frame.
  [[nodiscard]] const Vector3& reference_point() const noexcept { return reference_; }
  /// Torque length lambda (> 0): by default the largest distance from the reference point to a
  /// shell point; see with_reference().
  [[nodiscard]] double torque_length() const noexcept { return lambda_; }

  /// The same shell with torques about `reference_point` (object frame, e.g. a measured centre
  /// of mass or the frame origin) and torque length `torque_length` (unset: the largest distance
  /// from the new reference point to a shell point). Throws InvalidArgumentError for a
  /// non-finite point or a torque length that is not finite and > 0.
  [[nodiscard]] Pointshell with_reference(const Vector3& reference_point,
                                          std::optional<double> torque_length = {}) const {
    Pointshell out = *this;
    out.finish(reference_point, torque_length);
    return out;
  }

 private:
  static double typical_spacing(const std::vector<Vector3>& points) {
    Eigen::AlignedBox3d box;
    for (const auto& p : points) box.extend(p);
    const Vector3 d = box.diagonal();
    // Points on a surface of area ~ the box's: spacing ~ sqrt(area / n).
    const double area = 2.0 * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x());
    const double s = std::sqrt(std::max(area, 1e-300) / static_cast<double>(points.size()));
    return std::max(s, 1e-9);
  }

  void validate_points_and_normals() {
    if (points_.empty()) throw InvalidArgumentError("points", "is empty");
    if (normals_.size() != points_.size())
      throw InvalidArgumentError("normals",
                                 "has " + std::to_string(normals_.size()) + " entries, expected " +
                                     std::to_string(points_.size()) + " (one per point)");
    if (points_.size() > 0xffffffffu) throw InvalidArgumentError("points", "more than 2^32 - 1");
    for (std::size_t i = 0; i < points_.size(); ++i) {
      require_finite(points_[i], "points[" + std::to_string(i) + "]");
      require_finite(normals_[i], "normals[" + std::to_string(i) + "]");
      const double n = normals_[i].norm();
      if (!(n > 1e-12))
        throw InvalidArgumentError("normals[" + std::to_string(i) + "]",
                                   "has zero length: " + detail::format_values(normals_[i]));
      normals_[i] /= n;
    }
  }

  void validate_graph() const {
    const std::size_t n = points_.size();
    if (offsets_.size() != n + 1)
      throw InvalidArgumentError(
          "neighbor_offsets",
          "has " + std::to_string(offsets_.size()) + " entries, expected " + std::to_string(n + 1));
    if (offsets_.front() != 0 || offsets_.back() != indices_.size())
      throw InvalidArgumentError("neighbor_offsets",
                                 "must start at 0 and end at neighbor_indices.size() = " +
                                     std::to_string(indices_.size()));
    for (std::size_t i = 0; i < n; ++i) {
      if (offsets_[i + 1] < offsets_[i])
        throw InvalidArgumentError("neighbor_offsets",
                                   "decreases at entry " + std::to_string(i + 1));
      for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
        const std::uint32_t j = indices_[k];
        if (j >= n || j == i)
          throw InvalidArgumentError("neighbor_indices", "entry " + std::to_string(k) + " = " +
                                                             std::to_string(j) +
                                                             " is out of range or a self loop");
      }
    }
    // Symmetry: j in N(i) implies i in N(j). Sorting a copy of each list keeps this O(E log d).
    std::vector<std::uint32_t> sorted(indices_);
    for (std::size_t i = 0; i < n; ++i)
      std::sort(sorted.begin() + offsets_[i], sorted.begin() + offsets_[i + 1]);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
        const std::uint32_t j = sorted[k];
        if (!std::binary_search(sorted.begin() + offsets_[j], sorted.begin() + offsets_[j + 1],
                                static_cast<std::uint32_t>(i)))
          throw InvalidArgumentError("neighbor_indices",
                                     "graph is not symmetric: " + std::to_string(j) +
                                         " is a neighbor of " + std::to_string(i) +
                                         " but not the reverse");
      }
  }

  void finish(const std::optional<Vector3>& reference_point,
              std::optional<double> torque_length = {}) {
    if (reference_point) {
      require_finite(*reference_point, "reference_point");
      reference_ = *reference_point;
    } else {
      reference_ = Vector3::Zero();
      for (const auto& p : points_) reference_ += p;
      reference_ /= static_cast<double>(points_.size());
    }
    lambda_ = 0.0;
    for (const auto& p : points_) lambda_ = std::max(lambda_, (p - reference_).norm());
    if (!(lambda_ > 0.0))
      throw InvalidArgumentError("points", "all coincide with the reference point (lambda = 0)");
    // Finite coordinates beyond ~1e154 overflow the distance: lambda = inf would silently scale
    // every torque to 0 (a case fuzz/fuzz_mesh_pointshell covers).
    if (!std::isfinite(lambda_))
      throw InvalidArgumentError("points", "too far from the reference point (lambda overflows)");
    if (torque_length) {
      require_positive(*torque_length, "torque_length");
      lambda_ = *torque_length;
    }
  }

  std::vector<Vector3> points_;
  std::vector<Vector3> normals_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> indices_;
  Vector3 reference_ = Vector3::Zero();
  double lambda_ = 0.0;
};

}  // namespace igmp
