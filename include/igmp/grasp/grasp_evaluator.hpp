/// @file grasp_evaluator.hpp
/// Goal validity for one hand pose: thesis Alg. 3 `validGoal` with the reachable ICRs of section
/// 3.2. For object_T_hand it finds the points every finger reaches, a prototype force-closure
/// grasp among them, the ICRs inside the reachable points, Q_ICR (eq. 3.1) against the minimum,
/// and a collision-free finger configuration inside the regions; the result is a Grasp.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "igmp/core/concepts.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/core/types.hpp"
#include "igmp/geometry/pointshell.hpp"
#include "igmp/grasp/detail/reach_min_norm.hpp"
#include "igmp/grasp/detail/reach_point_grid.hpp"
#include "igmp/grasp/finger_workspace.hpp"
#include "igmp/grasp/grasp.hpp"
#include "igmp/grasp/hand_collision.hpp"
#include "igmp/grasp/icr.hpp"
#include "igmp/grasp/quality.hpp"
#include "igmp/grasp/reachable_points.hpp"
#include "igmp/grasp/wrench.hpp"

namespace igmp {

/// Settings of GraspEvaluator (thesis Alg. 3 and section 3.2; defaults as in the thesis and the
/// ICR codes of Roa and Suarez, IEEE T-RO 2009, where they exist, else the library's choice).
struct GraspEvaluatorSettings {
  /// Contact model (wrench.hpp): friction 0.5, 8 cone edges, plus the normal wrench by default,
  /// the values of the ICR codes.
  WrenchSettings wrench{};
  /// Fraction qs of the prototype quality every grasp inside the ICRs keeps (section 3.2). In
  /// (0, 1); default 0.5, the value of the ICR codes.
  double qs = 0.5;
  /// Absolute task-wrench radius instead of qs (IcrSettings::task_wrench_radius): > 0 uses it,
  /// and a prototype of lower quality ends the evaluation (kBelowTaskWrench). Default 0 (qs).
  double task_wrench_radius = 0.0;
  /// minICRquality of Alg. 3: the smallest accepted Q_ICR (eq. 3.1). >= 0; default 1, which
  /// accepts any regions (the thesis gives no value).
  double min_icr_quality = 1.0;
  /// Fewest fingers in contact. In [1, max_fingers]; default 3: two hard point contacts are never
  /// force closure in 3-D (nothing resists a spin about the line through them); Alg. 3 itself asks
  /// for >= 2 regions, which only soft contacts would make sufficient.
  std::size_t min_fingers = 3;
  /// Most fingers in contact; when more fingers reach, those with the most reachable points win.
  /// >= min_fingers; default 5, every finger of the DLR-HIT II.
  std::size_t max_fingers = 5;
  /// Proposals the prototype search may evaluate (the start included); each costs one
  /// minimum-norm-point run on the primitive wrenches, no hull. >= 1; default 24, the library's
  /// choice.
  std::size_t prototype_budget = 24;
  /// Once the start or a proposal is force closure, the search stops after this many proposals
  /// in a row that do not improve the objective. Default 8, the library's choice (0 stops at the
  /// first force-closure proposal).
  std::size_t prototype_patience = 8;
  /// Re-picks of contacts or parking postures the collision-free configuration search may spend.
  /// >= 1; default 32, the library's choice.
  std::size_t collision_budget = 32;
  /// Reachability test (45 deg between f and -n, thesis section 3.2; reachable_points.hpp).
  ReachabilitySettings reachability{};
  /// The hand's self-collision model (phalanx capsules, fingertip sphere, palm box;
  /// hand_collision.hpp).
  HandCollisionSettings collision{};
  /// Keep parked fingers (all their capsules) and the proximal and medial phalanges of contact
  /// fingers off the object's points. The distal phalanx and fingertip of a contact finger are
  /// exempt: they are what touches the object. Default true: the thesis asks for a
  /// collision-free hand configuration (Alg. 3 line 6).
  bool check_object_clearance = true;
  /// Gap kept between those capsules and the object's points [m]. >= 0; default 0.001, the
  /// library's choice.
  double object_clearance = 0.001;
  /// Fingertips that touch: after a contact finger takes the joints of its workspace voxel (the
  /// look-up table, a voxel's width off), damped Gauss-Newton steps on the finger's own
  /// kinematics (Jacobian by central differences, joint limits enforced) move its fingertip onto
  /// the contact point, and the grasp's contact point is the refined fingertip; a finger that
  /// does not come within fingertip_tolerance (see fingertip_slide) is treated like one in
  /// collision (another point of its region, within collision_budget). Default true; false
  /// keeps the look-up joints (the thesis' table alone).
  bool refine_fingertips = true;
  /// Largest accepted distance from fingertip to contact point after refinement [m]. > 0;
  /// default 2e-4.
  double fingertip_tolerance = 2e-4;
  /// Gauss-Newton steps per refinement. >= 1; default 12.
  std::size_t fingertip_iterations = 12;
  /// A finger of fewer than three joints cannot put its fingertip on an arbitrary point: it must
  /// touch the surface (within fingertip_tolerance of the contact's tangent plane) within this
  /// distance of the contact point, and the grasp's contact point is where it touches [m].
  /// >= fingertip_tolerance; default 0.003 (about the pointshell spacing).
  double fingertip_slide = 0.003;
};

/// Why an evaluation ended.
enum class GraspEvaluation {
  kValid,                         ///< A grasp is returned.
  kTooFewReachingFingers,         ///< Fewer than min_fingers fingers reach any point.
  kNoForceClosure,                ///< The prototype search found no force-closure grasp.
  kBelowTaskWrench,               ///< The prototype's quality is not above task_wrench_radius.
  kLowIcrQuality,                 ///< Q_ICR < min_icr_quality.
  kNoCollisionFreeConfiguration,  ///< No collision-free finger configuration within the budget.
};

/// Stable lower-case name, e.g. "valid", "no_force_closure".
constexpr std::string_view to_string(GraspEvaluation outcome) noexcept {
  switch (outcome) {
    case GraspEvaluation::kValid:
      return "valid";
    case GraspEvaluation::kTooFewReachingFingers:
      return "too_few_reaching_fingers";
    case GraspEvaluation::kNoForceClosure:
      return "no_force_closure";
    case GraspEvaluation::kBelowTaskWrench:
      return "below_task_wrench";
    case GraspEvaluation::kLowIcrQuality:
      return "low_icr_quality";
    case GraspEvaluation::kNoCollisionFreeConfiguration:
      return "no_collision_free_configuration";
  }
  return "unknown";
}

/// What the last evaluation did (statistics and the feedback the samplers need).
struct GraspEvaluationReport {
  /// Outcome of the evaluation.
  GraspEvaluation outcome = GraspEvaluation::kTooFewReachingFingers;
  /// Fingers with at least one reachable point (PCA feedback: ">= 2 fingers reach", 4.1.1).
  std::size_t reaching_fingers = 0;
  /// Fingers used for the prototype (min(reaching, max_fingers)).
  std::size_t active_fingers = 0;
  /// Proposals scored by the prototype search (minimum-norm-point runs).
  std::size_t search_evaluations = 0;
  /// 6-D hull computations (the ICR step's prototype hull, plus one for the final contacts when
  /// the collision search moved them).
  std::size_t hull_evaluations = 0;
  /// Shrink level the final prototype reached (-1: not force closure by the minimum-norm test;
  /// 0, 1, 2: the origin stays inside the wrench hull shrunk by 0.1 %, 25 %, 50 %).
  int prototype_level = -1;
  /// Tie-break score of the final prototype within its level (see GraspEvaluator).
  double prototype_objective = -std::numeric_limits<double>::infinity();
  /// Q_ICR of the regions (0 before the ICR step).
  double icr_quality = 0.0;
  /// Re-picks used by the collision-free configuration search.
  std::size_t collision_repicks = 0;
  /// Contact-finger refinements that ended farther than fingertip_tolerance from their point.
  std::size_t fingertip_misses = 0;
};

/// Thesis Alg. 3 `validGoal` with reachable ICRs (section 3.2), for any igmp::Hand.
///
/// Steps of evaluate(object_T_hand, rng):
/// 1. Reachable points per finger (ReachablePointQuery: workspace voxel + 45-degree test).
///    Fewer than min_fingers reaching fingers: nullopt (kTooFewReachingFingers).
/// 2. Prototype search, bounded and quality-seeking, without hulls. The active fingers are the
///    reaching ones (at most max_fingers, those with most reachable points first). Start: for each
///    active finger the reachable point closest to the centroid of its reachable set (central
///    points leave the most room for a region and sit away from the workspace rim). Score of a
///    candidate, computed with Wolfe's minimum-norm-point algorithm (the distance from the origin
///    to the hull of a point set, far cheaper than a 6-D hull of the same wrenches; see
///    BM_HullOurs in benchmarks/micro/bench_grasp_analysis.cpp): the primitive wrenches are shrunk
///    toward their centroid by 0.1 %, 25 % and 50 %; the level is the deepest shrink whose hull
///    still holds the origin.
///    Level 0 already means force closure (the origin is strictly inside the real hull; the
///    shrink rejects an origin on the boundary); deeper levels mean the origin sits deep inside
///    relative to the hull's size, a scale-free stand-in for the epsilon quality. Higher level
///    wins; ties go, outside, to the smaller origin distance from the 0.1 %-shrunk hull (so the
///    search is guided toward force closure) and, inside, to the smaller origin distance from
///    the hull of the contacts' pure normal wrenches (how nearly the grasp balances without
///    friction: opposing, well-spread contacts). Then randomised
///    first-improvement hill climbing with the caller's rng: pick an active finger uniformly,
///    propose a uniformly drawn reachable point of it, keep it when the score improves. Stops after
///    prototype_budget scored proposals, or after prototype_patience non-improving proposals in a
///    row once inside. Not inside at the end: nullopt (kNoForceClosure).
/// 3. ICRs grown from the prototype inside each finger's reachable points (IcrComputer, qs or
///    task_wrench_radius; a prototype not above that radius: nullopt (kBelowTaskWrench));
///    Q_ICR = product of region sizes (eq. 3.1); below min_icr_quality: nullopt (kLowIcrQuality).
/// 4. Collision-free finger configuration: contact fingers start at the prototype points with the
///    joints of their workspace voxels (the IK look-up table), refined until the fingertip is on
///    its point (refine_fingertips; a finger that misses counts as a violation below), fingers
///    without a region are parked
///    at the first collision-free posture out of {open_joints() if the hand has it, straight
///    (lower limits, first joint centred), curled (upper limits, first joint centred), lower
///    limits, upper limits, mid range}. While a finger hits the palm, another finger or (with
///    check_object_clearance) the object, the offending contact finger moves to a uniformly drawn
///    other point of its region (a parked one to its next posture), up to collision_budget times;
///    then nullopt (kNoCollisionFreeConfiguration). Any point choice inside the regions is force
///    closure with quality >= qs Q, so re-picking never loses force closure.
///
/// Keeps pointers to the hand, the workspaces and the pointshell (they must outlive it) and
/// reusable buffers, so evaluate() is not const: use one evaluator per thread.
template <Hand H>
class GraspEvaluator {
 public:
  /// The settings type.
  using Settings = GraspEvaluatorSettings;
  /// The finger joints type.
  using Joints = typename H::FingerJoints;

  /// Validates the settings: qs in (0, 1); task_wrench_radius finite and >= 0; min_icr_quality
  /// finite and >= 0; 1 <= min_fingers <= max_fingers; budgets >= 1; object_clearance finite and >=
  /// 0; the wrench, reachability and collision settings; and that the workspaces belong to a hand
  /// with as many fingers.
  GraspEvaluator(const H& hand, const FingerWorkspaces<H>& workspaces, const Pointshell& shell,
                 const Settings& settings = {})
      : hand_(&hand),
        workspaces_(&workspaces),
        shell_(&shell),
        settings_(validated(settings)),
        query_(workspaces, shell.points(), shell.normals(), settings.reachability),
        collision_(hand, settings.collision),
        analyzer_(settings.wrench),
        icr_(IcrSettings{settings.wrench, settings.qs, settings.task_wrench_radius}) {
    if (workspaces.finger_count() != static_cast<std::size_t>(hand.finger_count()))
      throw InvalidArgumentError("workspaces", "has " + std::to_string(workspaces.finger_count()) +
                                                   " fingers but the hand has " +
                                                   std::to_string(hand.finger_count()));
    const std::size_t n = workspaces.finger_count();
    // Cell size of the object-point grid: about two point spacings, at least 5 mm, and no more
    // than 64 cells along the object's longest side.
    Eigen::AlignedBox3d box;
    for (const auto& p : shell.points()) box.extend(p);
    const double cell = std::max({0.005, box.diagonal().maxCoeff() / 64.0, 1e-6});
    object_grid_ = detail::ReachPointGrid(shell.points(), cell);
    parking_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Joints lo = hand.finger_lower_limits(i), hi = hand.finger_upper_limits(i);
      const Joints mid = 0.5 * (lo + hi);
      if constexpr (HandWithOpenPosture<H>) parking_[i].push_back(Joints(hand.open_joints(i)));
      Joints straight = lo, curled = hi;  // first joint (abduction) centred
      straight(0) = curled(0) = mid(0);
      parking_[i].push_back(straight);
      parking_[i].push_back(curled);
      parking_[i].push_back(lo);
      parking_[i].push_back(hi);
      parking_[i].push_back(mid);
    }
    candidates_.resize(n);
    shapes_.resize(n);
  }

  /// The settings in use.
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }
  /// The reachable-point query (owns a copy of the pointshell's points and normals).
  [[nodiscard]] const ReachablePointQuery<H>& reachable_point_query() const noexcept {
    return query_;
  }
  /// The hand collision model.
  [[nodiscard]] const HandCollisionModel<H>& collision_model() const noexcept { return collision_; }
  /// The pointshell evaluated.
  [[nodiscard]] const Pointshell& pointshell() const noexcept { return *shell_; }
  /// Report of the last evaluate().
  [[nodiscard]] const GraspEvaluationReport& last_report() const noexcept { return report_; }
  /// Reachable points of the last evaluate().
  [[nodiscard]] const ReachablePoints& last_reachable_points() const noexcept { return reachable_; }

  /// Number of fingers that reach at least one point at `object_T_hand` (validated; throws
  /// InvalidArgumentError when not a proper pose), counted up to `enough` (cheap: each finger's
  /// scan stops at its first reachable point, the count at `enough`). The feedback of the PCA
  /// sampler (section 4.1.1) and the planner's test before IK
  /// (GraspMotionPlannerSettings::reach_precheck).
  [[nodiscard]] std::size_t reaching_fingers(
      const Eigen::Isometry3d& object_T_hand,
      std::size_t enough = std::numeric_limits<std::size_t>::max()) const {
    return query_.count_reaching_fingers(object_T_hand, enough);
  }

  /// Alg. 3 validGoal for `object_T_hand` (validated; throws InvalidArgumentError when not a
  /// proper pose). Returns the grasp, or nullopt with the reason in last_report().
  std::optional<Grasp> evaluate(const Eigen::Isometry3d& object_T_hand,
                                std::uniform_random_bit_generator auto& rng) {
    report_ = GraspEvaluationReport{};
    query_.compute(object_T_hand, reachable_);  // validates the pose
    const std::size_t n = workspaces_->finger_count();
    report_.reaching_fingers = reachable_.reaching_fingers();
    if (report_.reaching_fingers < settings_.min_fingers)
      return fail(GraspEvaluation::kTooFewReachingFingers);

    select_active_fingers();
    report_.active_fingers = active_.size();
    if (!prototype_search(rng)) return fail(GraspEvaluation::kNoForceClosure);

    // ICRs inside the reachable points (section 3.2, "reachable ICRs").
    const std::size_t m = active_.size();
    for (std::size_t a = 0; a < m; ++a) {
      std::vector<std::uint32_t>& list = candidates_[a];
      list.clear();
      for (const ReachablePoint& rp : reachable_.fingers[active_[a]]) list.push_back(rp.point);
    }
    ++report_.hull_evaluations;
    const IcrStatus status =
        icr_.compute(*shell_, std::span<const std::uint32_t>(current_.data(), m),
                     std::span<const std::vector<std::uint32_t>>(candidates_.data(), m));
    if (status == IcrStatus::kBelowTaskWrench) return fail(GraspEvaluation::kBelowTaskWrench);
    if (status != IcrStatus::kOk) return fail(GraspEvaluation::kNoForceClosure);
    report_.icr_quality = icr_.icr_quality();
    if (report_.icr_quality < settings_.min_icr_quality)
      return fail(GraspEvaluation::kLowIcrQuality);

    if (!find_collision_free_configuration(object_T_hand, rng))
      return fail(GraspEvaluation::kNoCollisionFreeConfiguration);

    Grasp grasp;
    grasp.object_T_hand = object_T_hand;
    grasp.fingers.resize(n);
    for (std::size_t i = 0; i < n; ++i) grasp.fingers[i].joints = joints_[i];
    for (std::size_t a = 0; a < m; ++a) {
      Grasp::Finger& finger = grasp.fingers[active_[a]];
      finger.in_contact = true;
      finger.point = chosen_[a];
      finger.contact_point =
          settings_.refine_fingertips ? touch_[active_[a]] : shell_->point(chosen_[a]);
      finger.contact_normal = shell_->normal(chosen_[a]);
      const auto region = icr_.region(a);
      finger.region.assign(region.begin(), region.end());
    }
    if (std::equal(chosen_.begin(), chosen_.end(), current_.begin())) {
      grasp.epsilon_quality = icr_.prototype_quality();
    } else {
      ++report_.hull_evaluations;
      grasp.epsilon_quality =
          analyzer_.evaluate(*shell_, std::span<const std::uint32_t>(chosen_.data(), m)).epsilon;
    }
    grasp.prototype_quality = icr_.prototype_quality();
    grasp.icr_quality = report_.icr_quality;
    report_.outcome = GraspEvaluation::kValid;
    return grasp;
  }

 private:
  static Settings validated(const Settings& s) {
    validate(s.wrench);
    require_positive(s.qs, "settings.qs");
    if (s.qs >= 1.0)
      throw InvalidArgumentError("settings.qs", "must be < 1, got " + std::to_string(s.qs));
    require_non_negative(s.task_wrench_radius, "settings.task_wrench_radius");
    require_non_negative(s.min_icr_quality, "settings.min_icr_quality");
    if (s.min_fingers < 1)
      throw InvalidArgumentError("settings.min_fingers", "must be >= 1, got 0");
    if (s.max_fingers < s.min_fingers)
      throw InvalidArgumentError("settings.max_fingers",
                                 "must be >= min_fingers (" + std::to_string(s.min_fingers) +
                                     "), got " + std::to_string(s.max_fingers));
    if (s.prototype_budget < 1)
      throw InvalidArgumentError("settings.prototype_budget", "must be >= 1, got 0");
    if (s.collision_budget < 1)
      throw InvalidArgumentError("settings.collision_budget", "must be >= 1, got 0");
    require_non_negative(s.object_clearance, "settings.object_clearance");
    require_positive(s.fingertip_tolerance, "settings.fingertip_tolerance");
    if (!(s.fingertip_slide >= s.fingertip_tolerance) || !std::isfinite(s.fingertip_slide))
      throw InvalidArgumentError(
          "settings.fingertip_slide",
          "must be finite and >= fingertip_tolerance, got " + std::to_string(s.fingertip_slide));
    if (s.fingertip_iterations < 1)
      throw InvalidArgumentError("settings.fingertip_iterations", "must be >= 1, got 0");
    return s;
  }

  std::nullopt_t fail(GraspEvaluation outcome) {
    report_.outcome = outcome;
    return std::nullopt;
  }

  void select_active_fingers() {
    active_.clear();
    for (std::size_t i = 0; i < reachable_.fingers.size(); ++i)
      if (!reachable_.fingers[i].empty()) active_.push_back(i);
    if (active_.size() > settings_.max_fingers) {
      std::stable_sort(active_.begin(), active_.end(), [&](std::size_t a, std::size_t b) {
        return reachable_.fingers[a].size() > reachable_.fingers[b].size();
      });
      active_.resize(settings_.max_fingers);
      std::sort(active_.begin(), active_.end());  // keep the hand's finger order
    }
  }

  /// Score of a candidate prototype (step 2 of the class comment).
  struct Score {
    /// Deepest shrink level (index into kShrinkLevels) whose hull still holds the origin; -1 none.
    int level = -1;
    /// Tie-break within a level: -(origin distance from the least-shrunk hull) when level is -1,
    /// else -(origin distance from the hull of the normal wrenches).
    double value = -std::numeric_limits<double>::infinity();
    [[nodiscard]] bool inside() const noexcept { return level >= 0; }
    [[nodiscard]] bool better_than(const Score& o) const noexcept {
      if (level != o.level) return level > o.level;
      return value > o.value;
    }
  };

  /// Shrink factors of the primitive wrenches toward their centroid. Level 0 (0.1 %) rejects an
  /// origin on the hull boundary; deeper levels measure how far inside the origin sits relative
  /// to the hull's size (a cheap, scale-free stand-in for the epsilon quality).
  static constexpr std::array<double, 3> kShrinkLevels = {1e-3, 0.25, 0.5};

  Score score(std::span<const std::uint32_t> contacts) {
    ++report_.search_evaluations;
    const FrictionCone& cone = analyzer_.cone();
    const auto per = static_cast<std::size_t>(cone.wrenches_per_contact());
    wrenches_.resize(contacts.size() * per);
    shrunk_.resize(wrenches_.size());
    normal_wrenches_.resize(contacts.size());
    Wrench centroid = Wrench::Zero();
    const Eigen::Vector3d& ref = shell_->reference_point();
    const double lambda = shell_->torque_length();
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const ContactWrenches w = cone.primitive_wrenches(*shell_, contacts[c]);
      for (std::size_t j = 0; j < per; ++j) {
        wrenches_[c * per + j] = w.col(static_cast<Eigen::Index>(j));
        centroid += wrenches_[c * per + j];
      }
      const Eigen::Vector3d f = -shell_->normal(contacts[c]);
      normal_wrenches_[c].template head<3>() = f;
      normal_wrenches_[c].template tail<3>() = (shell_->point(contacts[c]) - ref).cross(f) / lambda;
    }
    centroid /= static_cast<double>(wrenches_.size());
    Score result;
    for (std::size_t level = 0; level < kShrinkLevels.size(); ++level) {
      const double keep = 1.0 - kShrinkLevels[level];
      for (std::size_t k = 0; k < wrenches_.size(); ++k)
        shrunk_[k] = centroid + keep * (wrenches_[k] - centroid);
      const detail::ReachMinNorm distance = detail::reach_min_norm_distance(shrunk_);
      const bool inside = distance.converged && distance.distance == 0.0;
      if (!inside) {
        if (level == 0) result.value = -distance.distance;
        break;
      }
      result.level = static_cast<int>(level);
    }
    if (result.inside()) result.value = -detail::reach_min_norm_distance(normal_wrenches_).distance;
    return result;
  }

  /// Step 2 of the class comment. Leaves the prototype in current_; true when inside.
  bool prototype_search(std::uniform_random_bit_generator auto& rng) {
    const std::size_t m = active_.size();
    current_.resize(m);
    for (std::size_t a = 0; a < m; ++a) {
      const auto& points = reachable_.fingers[active_[a]];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const ReachablePoint& rp : points) centroid += shell_->point(rp.point);
      centroid /= static_cast<double>(points.size());
      double best = std::numeric_limits<double>::infinity();
      for (const ReachablePoint& rp : points) {
        const double d = (shell_->point(rp.point) - centroid).squaredNorm();
        if (d < best) {
          best = d;
          current_[a] = rp.point;
        }
      }
    }
    Score value = score(current_);
    std::size_t stale = 0;
    trial_ = current_;
    // Proposals that repeat the current point are not scored; the cap keeps the loop finite when
    // every active finger reaches a single point.
    const std::size_t max_proposals = 4 * settings_.prototype_budget;
    for (std::size_t proposals = 0;
         proposals < max_proposals && report_.search_evaluations < settings_.prototype_budget;
         ++proposals) {
      if (value.inside() && stale >= settings_.prototype_patience) break;
      const auto a = static_cast<std::size_t>(uniform_index(rng, m));
      const auto& points = reachable_.fingers[active_[a]];
      const std::uint32_t proposal = points[uniform_index(rng, points.size())].point;
      if (proposal == current_[a]) {
        ++stale;
        continue;
      }
      trial_[a] = proposal;
      const Score v = score(trial_);
      if (v.better_than(value)) {
        value = v;
        current_[a] = proposal;
        stale = 0;
      } else {
        trial_[a] = current_[a];
        ++stale;
      }
    }
    report_.prototype_level = value.level;
    report_.prototype_objective = value.value;
    return value.inside();
  }

  /// Voxel of `point` in the reachable list of `finger` (sorted by point), or kEmpty.
  [[nodiscard]] std::uint32_t voxel_of(std::size_t finger, std::uint32_t point) const {
    const auto& list = reachable_.fingers[finger];
    const auto it =
        std::lower_bound(list.begin(), list.end(), point,
                         [](const ReachablePoint& rp, std::uint32_t p) { return rp.point < p; });
    return it != list.end() && it->point == point ? it->voxel : FingerWorkspace<H>::kEmpty;
  }

  /// True when the capsules [first, count) of `shape` (hand frame) stay off the object.
  [[nodiscard]] bool clear_of_object(const FingerShape& shape, std::size_t first, std::size_t count,
                                     const Eigen::Isometry3d& object_T_hand) const {
    if (!settings_.check_object_clearance) return true;
    for (std::size_t c = first; c < count; ++c) {
      const HandCapsule& capsule = shape.capsules[c];
      if (object_grid_.any_within(object_T_hand * capsule.a, object_T_hand * capsule.b,
                                  capsule.radius + settings_.object_clearance))
        return false;
    }
    return true;
  }

  /// Step 4 of the class comment. Fills chosen_ (contacts of the active fingers) and joints_.
  bool find_collision_free_configuration(const Eigen::Isometry3d& object_T_hand,
                                         std::uniform_random_bit_generator auto& rng) {
    const std::size_t n = workspaces_->finger_count();
    const std::size_t m = active_.size();
    chosen_.assign(current_.begin(), current_.end());
    joints_.resize(n);
    base_T_object_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      base_T_object_[i] = (object_T_hand * hand_->finger_base(i)).inverse(Eigen::Isometry);
    off_target_.assign(n, false);
    missed_tip_.resize(n);
    touch_.resize(n);
    tried_.resize(m);
    for (auto& t : tried_) t.clear();
    slot_of_.assign(n, kParked);
    posture_.assign(n, 0);
    for (std::size_t a = 0; a < m; ++a) slot_of_[active_[a]] = a;
    for (std::size_t i = 0; i < n; ++i) update_finger(i);

    // Contact fingers: the capsules before the object-exempt ones (the distal phalanx and the
    // fingertip) must stay off the object.
    std::size_t repicks = 0;
    while (true) {
      // Find the first violation in a fixed order: per finger (palm, object), then pairs.
      std::size_t culprit = kParked, other = kParked;
      for (std::size_t i = 0; i < n && culprit == kParked; ++i) {
        const FingerShape& s = shapes_[i];
        const bool parked = slot_of_[i] == kParked;
        const std::size_t checked = parked ? s.count : s.count - s.object_exempt;
        if (off_target_[i] || collision_.hits_palm(s) ||
            !clear_of_object(s, 0, checked, object_T_hand))
          culprit = i;
      }
      for (std::size_t i = 0; i < n && culprit == kParked; ++i)
        for (std::size_t k = i + 1; k < n && culprit == kParked; ++k)
          if (collision_.collide(shapes_[i], shapes_[k])) {
            culprit = i;
            other = k;
          }
      if (culprit == kParked) break;  // collision-free
      if (repicks >= settings_.collision_budget) {
        report_.collision_repicks = repicks;
        return false;
      }
      ++repicks;
      // Prefer moving a parked finger (cheap, keeps the contacts), then a contact finger with a
      // region of more than one point; between two contact fingers pick one at random.
      std::size_t move = culprit;
      if (other != kParked) {
        const bool culprit_parked = slot_of_[culprit] == kParked;
        const bool other_parked = slot_of_[other] == kParked;
        if (other_parked && !culprit_parked) {
          move = other;
        } else if (!culprit_parked && !other_parked) {
          const bool culprit_movable = icr_.region(slot_of_[culprit]).size() > 1;
          const bool other_movable = icr_.region(slot_of_[other]).size() > 1;
          if (culprit_movable && other_movable)
            move = uniform_index(rng, 2) == 0 ? culprit : other;
          else if (other_movable)
            move = other;
        } else if (culprit_parked && other_parked &&
                   posture_[culprit] + 1 >= parking_[culprit].size()) {
          move = other;
        }
      }
      if (slot_of_[move] == kParked) {
        if (posture_[move] + 1 >= parking_[move].size()) {
          report_.collision_repicks = repicks;
          return false;  // every parking posture of this finger collides
        }
        ++posture_[move];
      } else {
        const std::size_t a = slot_of_[move];
        const auto region = icr_.region(a);
        if (region.size() <= 1) {
          report_.collision_repicks = repicks;
          return false;
        }
        std::uint32_t pick = chosen_[a];
        if (off_target_[move]) {
          // A fingertip that missed its point: the region point nearest to where it ended up
          // (on the finger's reach), not yet tried in this evaluation.
          tried_[a].push_back(chosen_[a]);
          double best = std::numeric_limits<double>::infinity();
          for (const std::uint32_t p : region) {
            if (std::find(tried_[a].begin(), tried_[a].end(), p) != tried_[a].end()) continue;
            const double d = (shell_->point(p) - missed_tip_[move]).squaredNorm();
            if (d < best) {
              best = d;
              pick = p;
            }
          }
          if (pick == chosen_[a]) {
            report_.collision_repicks = repicks;
            return false;  // every point of the region was tried
          }
        } else {
          while (pick == chosen_[a]) pick = region[uniform_index(rng, region.size())];
        }
        chosen_[a] = pick;
      }
      update_finger(move);
    }
    report_.collision_repicks = repicks;
    return true;
  }

  void update_finger(std::size_t i) {
    const std::size_t a = slot_of_[i];
    if (a == kParked) {
      joints_[i] = parking_[i][posture_[i]];
    } else {
      const std::uint32_t voxel = voxel_of(i, chosen_[a]);
      // Regions grow only inside the reachable points, so every region point has a voxel.
      joints_[i] = (*workspaces_)[i].voxel(voxel).joints;
      if (settings_.refine_fingertips) {
        off_target_[i] = !refine_fingertip(i, base_T_object_[i] * shell_->point(chosen_[a]),
                                           base_T_object_[i].linear() * shell_->normal(chosen_[a]));
        touch_[i] = base_T_object_[i].inverse(Eigen::Isometry) * contact_of(i, joints_[i]);
        if (off_target_[i]) {
          ++report_.fingertip_misses;
          missed_tip_[i] = touch_[i];
        }
      }
    }
    shapes_[i] = collision_.finger_shape(i, joints_[i]);
  }

  /// Finger i's contact point at `q` in its base frame: fingertip() plus the workspace's contact
  /// offset along the force direction (FingerWorkspace::contact_offset, e.g. a fingertip
  /// sphere's radius), the point the workspace voxels hold.
  [[nodiscard]] Eigen::Vector3d contact_of(std::size_t i, const Joints& q) const {
    const double offset = (*workspaces_)[i].contact_offset();
    const Eigen::Vector3d tip = hand_->fingertip(i, q);
    return offset > 0.0
               ? Eigen::Vector3d(tip + offset * Eigen::Vector3d(hand_->force_direction(i, q)))
               : tip;
  }

  /// Moves joints_[i] so that finger i's contact point (contact_of) reaches `target` (finger base
  /// frame, surface normal `normal` there): damped Gauss-Newton on the residual W (target - tip)
  /// with W = I + 29 n n^T (the surface distance weighs 30 times the slide along it), dq = J^T (J
  /// J^T + lambda^2 I)^-1 W e with lambda = 1e-3 (bounded steps for a stretched finger), J = W d
  /// tip/dq by central differences (h = 1e-6 rad), steps clamped to the joint limits and to 0.2 rad
  /// per joint. A finger of three or more joints must end within fingertip_tolerance of the target;
  /// one of fewer joints (its fingertip moves on a surface, e.g. a planar finger) must end within
  /// fingertip_tolerance of the target's tangent plane and within fingertip_slide of the target.
  bool refine_fingertip(std::size_t i, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& normal) {
    if (!refine_onto(i, target, normal)) return false;
    // The refined finger must still push into the surface within the reachability cone.
    return -normal.dot(Eigen::Vector3d(hand_->force_direction(i, joints_[i]))) >=
           std::cos(settings_.reachability.max_angle);
  }

  bool refine_onto(std::size_t i, const Eigen::Vector3d& target, const Eigen::Vector3d& normal) {
    Joints& q = joints_[i];
    const Joints lo = hand_->finger_lower_limits(i), hi = hand_->finger_upper_limits(i);
    const Eigen::Index dof = q.size();
    constexpr double kStep = 1e-6, kDamping = 1e-3, kMaxJointStep = 0.2, kNormalWeight = 30.0;
    const Eigen::Matrix3d weight =
        Eigen::Matrix3d::Identity() + (kNormalWeight - 1.0) * normal * normal.transpose();
    Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian = refine_jacobian_;
    jacobian.resize(3, dof);  // buffers reused across evaluations: no allocation per step
    refine_probe_ = q;
    for (std::size_t it = 0;; ++it) {
      const Eigen::Vector3d error = target - contact_of(i, q);
      const double off_surface = std::abs(normal.dot(error));
      if (error.norm() <= settings_.fingertip_tolerance) return true;
      if (dof < 3 && off_surface <= settings_.fingertip_tolerance &&
          error.norm() <= settings_.fingertip_slide)
        return true;
      if (it == settings_.fingertip_iterations) return false;
      for (Eigen::Index k = 0; k < dof; ++k) {
        refine_probe_(k) = q(k) + kStep;
        const Eigen::Vector3d plus = contact_of(i, refine_probe_);
        refine_probe_(k) = q(k) - kStep;
        const Eigen::Vector3d minus = contact_of(i, refine_probe_);
        refine_probe_(k) = q(k);
        jacobian.col(k) = weight * (plus - minus) / (2.0 * kStep);
      }
      const Eigen::Matrix3d jjt =
          jacobian * jacobian.transpose() + kDamping * kDamping * Eigen::Matrix3d::Identity();
      Eigen::VectorXd& step = refine_step_;
      step.noalias() = jacobian.transpose() * jjt.ldlt().solve(weight * error);
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > kMaxJointStep) step *= kMaxJointStep / largest;
      for (Eigen::Index k = 0; k < dof; ++k) q(k) = std::clamp(q(k) + step(k), lo(k), hi(k));
      refine_probe_ = q;
    }
  }

  static constexpr std::size_t kParked = std::numeric_limits<std::size_t>::max();

  const H* hand_;
  const FingerWorkspaces<H>* workspaces_;
  const Pointshell* shell_;
  Settings settings_;
  ReachablePointQuery<H> query_;
  HandCollisionModel<H> collision_;
  GraspAnalyzer analyzer_;
  IcrComputer icr_;
  detail::ReachPointGrid object_grid_;
  std::vector<std::vector<Joints>> parking_;

  // Per-evaluation buffers (capacity reused).
  GraspEvaluationReport report_;
  ReachablePoints reachable_;
  std::vector<std::size_t> active_;
  std::vector<std::uint32_t> current_, trial_, chosen_;
  std::vector<Wrench> wrenches_, shrunk_, normal_wrenches_;
  std::vector<std::vector<std::uint32_t>> candidates_;
  std::vector<Joints> joints_;
  std::vector<Eigen::Isometry3d> base_T_object_;  // per finger, at the evaluated hand pose
  std::vector<bool> off_target_;                  // contact finger whose refinement missed
  std::vector<Eigen::Vector3d> missed_tip_;       // where its fingertip ended (object frame)
  std::vector<Eigen::Vector3d> touch_;            // refined fingertip of a contact finger
  Joints refine_probe_;                           // refine_fingertip's buffers
  Eigen::Matrix<double, 3, Eigen::Dynamic> refine_jacobian_;
  Eigen::VectorXd refine_step_;
  std::vector<std::vector<std::uint32_t>> tried_;  // per active finger: points that missed
  std::vector<std::size_t> slot_of_, posture_;
  std::vector<FingerShape> shapes_;
};

}  // namespace igmp
