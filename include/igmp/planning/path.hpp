/// @file path.hpp
/// Path utilities: a path is a sequence of configurations joined by straight C-space segments
/// (the output of the RRTs of thesis section 2.1, before and after the post-processing of 4.2).
#pragma once

#include <cstddef>
#include <vector>

#include "igmp/core/concepts.hpp"
#include "igmp/core/interpolation.hpp"
#include "igmp/core/types.hpp"

namespace igmp {

/// Waypoints joined by straight segments.
template <EigenVector Q>
using Path = std::vector<Q>;

/// Sum of the Euclidean lengths of the segments (0 for fewer than two waypoints).
template <EigenVector Q>
[[nodiscard]] double path_length(const std::vector<Q>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

/// The same path with states inserted evenly on every segment so that no joint moves more than
/// `resolution` between consecutive waypoints; the original waypoints are kept exactly. Throws
/// InvalidArgumentError unless resolution > 0.
template <EigenVector Q>
[[nodiscard]] std::vector<Q> interpolate_path(const std::vector<Q>& path, double resolution) {
  require_positive(resolution, "resolution");
  std::vector<Q> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const std::size_t steps = segment_steps(path[i - 1], path[i], resolution);
    for (std::size_t s = 1; s < steps; ++s)
      out.push_back(path[i - 1] + (static_cast<double>(s) / static_cast<double>(steps)) *
                                      (path[i] - path[i - 1]));
    out.push_back(path[i]);
  }
  return out;
}

/// True when the first waypoint is valid and every segment passes the motion validator (which,
/// like InterpolatingMotionValidator, checks each segment's end state).
template <EigenVector Q, class Checker, class Motion>
requires StateValidityChecker<Checker, Q> && MotionValidator<Motion, Q>
[[nodiscard]] bool is_path_valid(const std::vector<Q>& path, Checker& checker, Motion& motion) {
  if (path.empty()) return false;
  if (!checker.is_valid(path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!motion.is_valid_motion(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace igmp
