/// @file ompl_bridge.hpp
/// OMPL's RRTConnect (libompl-dev 1.5; the planner the thesis derived its own from, section 5.1)
/// driven with igmp's collision checker, for the baselines of thesis chapter 6: the sequential
/// pipeline of section 2.3 and the motion-core comparison. Benchmark code, not part of the library.
///
/// The bridge makes OMPL see exactly what igmp's planners see:
/// - the state space is R^n with the arm's joint limits as bounds (RealVectorStateSpace);
/// - states are checked by the same igmp StateValidityChecker object (through an
///   ompl::base::StateValidityChecker adapter);
/// - motions are checked by the same interpolation policy as igmp's core
///   (InterpolatingMotionValidator: largest joint step <= resolution, end state first, then
///   bisection order) through an ompl::base::MotionValidator adapter, unless
///   `Settings::motion_checking` asks for OMPL's own DiscreteMotionValidator (then the longest
///   valid segment is `resolution` in OMPL's Euclidean metric, which checks at least as densely);
/// - the goal is an ompl::base::GoalStates holding every goal configuration; RRTConnect roots its
///   goal tree at them as it samples them.
///
/// OMPL draws its random numbers from a process-wide seed (ompl::RNG::setSeed, which must be called
/// before the first OMPL planner exists): call `seed_ompl_once` at program start for repeatable
/// runs. Single-threaded: the adapters call the igmp checker, which is not thread-safe.
#pragma once

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "igmp/core/concepts.hpp"
#include "igmp/core/status.hpp"
#include "igmp/core/types.hpp"
#include "igmp/planning/interpolating_motion_validator.hpp"

namespace igmp::baselines {

/// Seeds OMPL's process-wide random numbers and silences its informational logging. Only the first
/// call has an effect (OMPL forbids re-seeding once an RNG exists).
inline void seed_ompl_once(std::uint32_t seed) {
  static const bool done = [seed] {
    ompl::RNG::setSeed(seed == 0 ? 1u : seed);  // OMPL rejects seed 0
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)done;
}

namespace detail {

/// Copies an OMPL real-vector state into an igmp configuration (size n).
template <EigenVector Q>
void to_configuration(const ompl::base::State* state, Q& q) {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = s->values[i];
}

/// Copies an igmp configuration into an OMPL real-vector state.
template <EigenVector Q>
void to_state(const Q& q, ompl::base::State* state) {
  auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  for (Eigen::Index i = 0; i < q.size(); ++i) s->values[i] = q(i);
}

/// OMPL sees the igmp checker through this adapter. OMPL's interface is const; the igmp checker is
/// not (it keeps counters and buffers), hence the pointer.
template <EigenVector Q, class Checker>
class StateCheckerAdapter : public ompl::base::StateValidityChecker {
 public:
  StateCheckerAdapter(const ompl::base::SpaceInformationPtr& si, Checker& checker, Q prototype)
      : ompl::base::StateValidityChecker(si), checker_(&checker), q_(std::move(prototype)) {}
  bool isValid(const ompl::base::State* state) const override {
    to_configuration(state, q_);
    ++checks_;
    // Bounds first, as igmp's core does (OMPL samples inside them, but interpolation could round).
    return si_->satisfiesBounds(state) && static_cast<bool>(checker_->is_valid(q_));
  }
  [[nodiscard]] std::uint64_t checks() const { return checks_; }

 private:
  Checker* checker_;
  mutable Q q_;
  mutable std::uint64_t checks_ = 0;
};

/// igmp's interpolation policy as an OMPL MotionValidator (same resolution, same check order).
template <EigenVector Q, class Checker>
class MotionValidatorAdapter : public ompl::base::MotionValidator {
 public:
  MotionValidatorAdapter(const ompl::base::SpaceInformationPtr& si, Checker& checker,
                         double resolution, Q prototype)
      : ompl::base::MotionValidator(si),
        validator_(checker, resolution),
        a_(prototype),
        b_(prototype),
        q_(std::move(prototype)) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    to_configuration(s1, a_);
    to_configuration(s2, b_);
    const bool ok = validator_.is_valid_motion(a_, b_);
    if (ok)
      ++valid_;
    else
      ++invalid_;
    return ok;
  }

  /// Walks from s1 toward s2 at the resolution and reports the last valid state (OMPL's contract;
  /// RRTConnect does not call it, other OMPL planners do).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override {
    to_configuration(s1, a_);
    to_configuration(s2, b_);
    const std::size_t steps = segment_steps(a_, b_, validator_.resolution());
    for (std::size_t i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(steps);
      q_ = a_ + t * (b_ - a_);
      if (!validator_.is_valid(q_)) {
        const double t_ok = static_cast<double>(i - 1) / static_cast<double>(steps);
        if (last_valid.first != nullptr) {
          q_ = a_ + t_ok * (b_ - a_);
          to_state(q_, last_valid.first);
        }
        last_valid.second = t_ok;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  mutable InterpolatingMotionValidator<Checker, Q> validator_;
  mutable Q a_, b_, q_;
};

}  // namespace detail

/// How OMPL checks motions.
enum class OmplMotionChecking {
  kIgmpInterpolation,  ///< igmp's InterpolatingMotionValidator (the same as igmp's planners)
  kOmplDiscrete,       ///< OMPL's DiscreteMotionValidator, longest valid segment = resolution
};

/// Settings of OmplRrtConnect.
struct OmplRrtConnectSettings {
  /// RRTConnect range (largest extension step, Euclidean in C-space, rad); 0: OMPL's default
  /// (0.2 x the space's maximum extent), the same default as igmp::RrtConnect.
  double range = 0.0;
  /// Largest joint step between checked states (rad), igmp's motion resolution.
  double resolution = 0.01;
  OmplMotionChecking motion_checking = OmplMotionChecking::kIgmpInterpolation;
};

/// The answer of OmplRrtConnect::solve.
template <EigenVector Q>
struct OmplResult {
  /// kSolved (exact solution), kTimeout, kInvalidStart, kInvalidInput (no valid goal).
  Status status = Status::kTimeout;
  /// start, ..., goal; empty unless solved.
  std::vector<Q> path;
  /// Index into the goals of the configuration the path ends at.
  std::size_t goal_index = 0;
  /// Wall time of the whole call (set-up included), s.
  double seconds = 0.0;
  /// State validity checks OMPL asked for (single states; motion checks count their states
  /// through the checker itself).
  std::uint64_t state_checks = 0;
};

/// OMPL RRTConnect over the joint box [lower, upper] with an igmp checker. Holds a reference to the
/// checker (it must outlive this object). Each solve() builds a fresh OMPL problem.
template <EigenVector Q, class Checker>
requires StateValidityChecker<Checker, Q>
class OmplRrtConnect {
 public:
  /// Throws InvalidArgumentError for non-finite or mismatched bounds or bad settings.
  OmplRrtConnect(const Q& lower, const Q& upper, Checker& checker,
                 OmplRrtConnectSettings settings = {})
      : lower_(lower), upper_(upper), checker_(&checker), settings_(settings) {
    require_finite(lower, "lower");
    require_finite(upper, "upper");
    require_size(upper, lower.size(), "upper");
    require_positive(settings.resolution, "settings.resolution");
    require_finite(settings.range, "settings.range");
    if (settings.range < 0.0)
      throw InvalidArgumentError("settings.range",
                                 "must be >= 0, got " + std::to_string(settings.range));
  }

  /// Plans from `start` to any of `goals` within `time_limit` seconds. Throws InvalidArgumentError
  /// for an empty goal list, a wrong size or a non-positive time limit.
  [[nodiscard]] OmplResult<Q> solve(const Q& start, const std::vector<Q>& goals,
                                    double time_limit) {
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    const auto t0 = std::chrono::steady_clock::now();
    require_positive(time_limit, "time_limit");
    require_size(start, lower_.size(), "start");
    if (goals.empty()) throw InvalidArgumentError("goals", "is empty");
    for (std::size_t g = 0; g < goals.size(); ++g)
      require_size(goals[g], lower_.size(), "goals[" + std::to_string(g) + "]");

    OmplResult<Q> result;
    const auto n = static_cast<unsigned int>(lower_.size());
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (unsigned int i = 0; i < n; ++i) {
      bounds.setLow(i, lower_(i));
      bounds.setHigh(i, upper_(i));
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto validity = std::make_shared<detail::StateCheckerAdapter<Q, Checker>>(si, *checker_, start);
    si->setStateValidityChecker(validity);
    if (settings_.motion_checking == OmplMotionChecking::kIgmpInterpolation) {
      si->setMotionValidator(std::make_shared<detail::MotionValidatorAdapter<Q, Checker>>(
          si, *checker_, settings_.resolution, start));
    } else {
      si->setStateValidityCheckingResolution(settings_.resolution / space->getMaximumExtent());
    }
    si->setup();

    auto finish = [&](Status status) {
      result.status = status;
      result.state_checks = validity->checks();
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return result;
    };

    ob::ScopedState<> start_state(space);
    detail::to_state(start, start_state.get());
    if (!si->isValid(start_state.get())) return finish(Status::kInvalidStart);
    auto goal = std::make_shared<ob::GoalStates>(si);
    std::vector<std::size_t> goal_ids;  // GoalStates index -> index into goals
    for (std::size_t g = 0; g < goals.size(); ++g) {
      ob::ScopedState<> state(space);
      detail::to_state(goals[g], state.get());
      if (!si->isValid(state.get())) continue;
      goal->addState(state);
      goal_ids.push_back(g);
    }
    if (goal_ids.empty()) return finish(Status::kInvalidInput);

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start_state);
    pdef->setGoal(goal);
    auto planner = std::make_shared<og::RRTConnect>(si);
    if (settings_.range > 0.0) planner->setRange(settings_.range);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const double remaining =
        time_limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (remaining <= 0.0) return finish(Status::kTimeout);
    const ob::PlannerStatus status = planner->ob::Planner::solve(remaining);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return finish(Status::kTimeout);

    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    Q q = start;
    for (std::size_t i = 0; i < path->getStateCount(); ++i) {
      detail::to_configuration(path->getState(i), q);
      result.path.push_back(q);
    }
    // The path ends exactly at one of the goal states: find which.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < goal_ids.size(); ++k) {
      const double d = (goals[goal_ids[k]] - result.path.back()).norm();
      if (d < best) {
        best = d;
        result.goal_index = goal_ids[k];
      }
    }
    return finish(Status::kSolved);
  }

  [[nodiscard]] const OmplRrtConnectSettings& settings() const noexcept { return settings_; }

 private:
  Q lower_, upper_;
  Checker* checker_;
  OmplRrtConnectSettings settings_;
};

}  // namespace igmp::baselines
