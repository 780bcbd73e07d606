/// @file neighbor_search.hpp
/// Internals shared by the nearest-neighbour structures: the query "visitors" (1-nearest,
/// k-nearest, radius) and the SoA block scan. Not part of the public API.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "igmp/core/concepts.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"

namespace igmp {

/// One query answer: the caller's id of a stored point and its squared Euclidean distance to the
/// query point.
struct Neighbor {
  std::size_t id = 0;
  double squared_distance = 0.0;
  friend bool operator==(const Neighbor&, const Neighbor&) = default;
};

namespace detail {

/// Largest dimension supported for dynamic-size configurations (the per-query offset array lives on
/// the stack so that queries allocate nothing).
inline constexpr std::size_t kMaxDynamicDimension = 64;

/// Compile-time dimension of Q, or 0 when Q is dynamic.
template <EigenVector Q>
inline constexpr std::size_t kStaticDimension =
    Q::RowsAtCompileTime == Eigen::Dynamic ? 0 : static_cast<std::size_t>(Q::RowsAtCompileTime);

/// Capacity of the per-query offset array.
template <EigenVector Q>
inline constexpr std::size_t kOffsetCapacity =
    kStaticDimension<Q> == 0 ? kMaxDynamicDimension : kStaticDimension<Q>;

/// Validates a point given to `add` and fixes the dimension of a dynamic structure on first use.
template <EigenVector Q>
void check_point(const Q& q, std::size_t& dimension, const char* argument) {
  if constexpr (kStaticDimension<Q> == 0) {
    if (dimension == 0) {
      if (q.size() == 0 || static_cast<std::size_t>(q.size()) > kMaxDynamicDimension)
        throw InvalidArgumentError(argument, "dimension " + std::to_string(q.size()) +
                                                 " is not in [1, " +
                                                 std::to_string(kMaxDynamicDimension) + "]");
      dimension = static_cast<std::size_t>(q.size());
    }
  }
  require_size(q, static_cast<Eigen::Index>(dimension), argument);
  require_finite(q, argument);
}

/// Validates a query point (size only; a NaN query simply matches nothing closer than +inf).
template <EigenVector Q>
void check_query(const Q& q, std::size_t dimension, std::size_t size) {
  if (size == 0) throw InvalidArgumentError("nearest neighbours", "query on an empty structure");
  require_size(q, static_cast<Eigen::Index>(dimension), "query");
  require_finite(q, "query");
}

/// Keeps the single closest point. Ties keep the first point offered.
struct NearestVisitor {
  Neighbor best{0, std::numeric_limits<double>::infinity()};
  [[nodiscard]] bool accepts(double squared_distance) const {
    return squared_distance < best.squared_distance;
  }
  void offer(std::size_t id, double squared_distance) {
    if (squared_distance < best.squared_distance) best = {id, squared_distance};
  }
};

/// Keeps the k closest points in a max-heap held in the caller's vector.
struct KNearestVisitor {
  std::vector<Neighbor>* heap;
  std::size_t k;
  static bool closer(const Neighbor& a, const Neighbor& b) {
    return a.squared_distance < b.squared_distance;
  }
  [[nodiscard]] bool accepts(double squared_distance) const {
    return heap->size() < k || squared_distance < heap->front().squared_distance;
  }
  void offer(std::size_t id, double squared_distance) {
    if (heap->size() < k) {
      heap->push_back({id, squared_distance});
      std::push_heap(heap->begin(), heap->end(), closer);
    } else if (squared_distance < heap->front().squared_distance) {
      std::pop_heap(heap->begin(), heap->end(), closer);
      heap->back() = {id, squared_distance};
      std::push_heap(heap->begin(), heap->end(), closer);
    }
  }
  void finish() const { std::sort_heap(heap->begin(), heap->end(), closer); }
};

/// Keeps every point within a closed ball.
struct RadiusVisitor {
  std::vector<Neighbor>* out;
  double squared_radius;
  [[nodiscard]] bool accepts(double squared_distance) const {
    return squared_distance <= squared_radius;
  }
  void offer(std::size_t id, double squared_distance) {
    if (squared_distance <= squared_radius) out->push_back({id, squared_distance});
  }
  void finish() const {
    std::sort(out->begin(), out->end(), [](const Neighbor& a, const Neighbor& b) {
      return a.squared_distance < b.squared_distance ||
             (a.squared_distance == b.squared_distance && a.id < b.id);
    });
  }
};

/// Points are stored structure-of-arrays in lanes of kLane: coordinate d of point j of a block
/// lives at `coords[d * stride + j]`. The inner loop over the lane has no dependency between
/// iterations, so the compiler vectorises it.
inline constexpr std::size_t kLane = 8;

/// Offers the `count` points of one SoA block (coordinates `coords`, row stride `stride`, a
/// multiple of kLane; entries past `count` are initialised but ignored) to the visitor.
template <std::size_t kStaticDim, class Q, class Visitor>
void scan_block(const double* coords, std::size_t stride, const std::size_t* ids, std::size_t count,
                std::size_t dimension, const Q& q, Visitor& visitor) {
  const std::size_t dims = kStaticDim == 0 ? dimension : kStaticDim;
  for (std::size_t base = 0; base < count; base += kLane) {
    std::array<double, kLane> acc{};
    for (std::size_t d = 0; d < dims; ++d) {
      const double qd = q.coeff(static_cast<Eigen::Index>(d));
      const double* row = coords + d * stride + base;
      for (std::size_t l = 0; l < kLane; ++l) {
        const double diff = row[l] - qd;
        acc[l] += diff * diff;
      }
    }
    const std::size_t lanes = std::min(kLane, count - base);
    for (std::size_t l = 0; l < lanes; ++l)
      if (visitor.accepts(acc[l])) visitor.offer(ids[base + l], acc[l]);
  }
}

}  // namespace detail
}  // namespace igmp
