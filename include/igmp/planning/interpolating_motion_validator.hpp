/// @file interpolating_motion_validator.hpp
/// The default local planner (thesis section 5.1, OMPL's MotionValidator): a straight segment in
/// C-space is valid when states along it, no farther apart than a resolution, are valid.
#pragma once

#include <cstddef>
#include <cstdint>

#include "igmp/core/concepts.hpp"
#include "igmp/core/interpolation.hpp"
#include "igmp/core/types.hpp"

namespace igmp {

/// Checks the straight motion a -> b with a StateValidityChecker at a resolution (largest joint
/// step, rad). Like OMPL's DiscreteMotionValidator it assumes `a` is valid (it is already in a
/// tree) and checks `b` first, then the interior states in bisection order (midpoint, quarter
/// points, ...), which finds an obstacle in the middle of a long segment after few checks.
/// Counts the state checks and motions it ran. Models igmp::MotionValidator.
template <class Checker, EigenVector Q>
requires StateValidityChecker<Checker, Q>
class InterpolatingMotionValidator {
 public:
  /// Uses `checker` (which must outlive the validator). Throws InvalidArgumentError unless
  /// resolution > 0.
  InterpolatingMotionValidator(Checker& checker, double resolution)
      : checker_(&checker), resolution_(resolution) {
    require_positive(resolution, "resolution");
  }

  /// True when `b` and every interpolated state strictly between `a` and `b` are valid.
  [[nodiscard]] bool is_valid_motion(const Q& a, const Q& b) {
    ++motion_checks_;
    if (!check(b)) return false;
    const std::size_t steps = segment_steps(a, b, resolution_);
    if (steps < 2) return true;
    const Q delta = b - a;
    Q state = a;
    return visit_coarse_to_fine(steps, [&](std::size_t i) {
      state = a + (static_cast<double>(i) / static_cast<double>(steps)) * delta;
      return check(state);
    });
  }

  /// True when `q` is valid (counts as one state check).
  [[nodiscard]] bool is_valid(const Q& q) { return check(q); }

  [[nodiscard]] double resolution() const { return resolution_; }
  /// Throws InvalidArgumentError unless resolution > 0.
  void set_resolution(double resolution) {
    require_positive(resolution, "resolution");
    resolution_ = resolution;
  }
  /// State checks run since construction or the last reset_counters().
  [[nodiscard]] std::uint64_t state_checks() const { return state_checks_; }
  /// Motions checked since construction or the last reset_counters().
  [[nodiscard]] std::uint64_t motion_checks() const { return motion_checks_; }
  void reset_counters() {
    state_checks_ = 0;
    motion_checks_ = 0;
  }
  [[nodiscard]] Checker& checker() const { return *checker_; }

 private:
  bool check(const Q& q) {
    ++state_checks_;
    return static_cast<bool>(checker_->is_valid(q));
  }

  Checker* checker_;
  double resolution_;
  std::uint64_t state_checks_ = 0;
  std::uint64_t motion_checks_ = 0;
};

}  // namespace igmp
