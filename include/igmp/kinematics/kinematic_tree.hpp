/// @file kinematic_tree.hpp
/// A kinematic tree of links connected by revolute, prismatic, fixed and coupled joints: forward
/// kinematics of every link in one pass and the geometric Jacobian of any link frame. This is the
/// general model; `serial_chain.hpp` is the fixed-size fast path for arms.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"
#include "igmp/kinematics/joint.hpp"

namespace igmp {

/// A tree of links. Link 0 is the root (its frame is the tree's base frame); joint j connects
/// `joint(j).parent_link` to link j + 1, so every parent has a smaller index than its child and one
/// forward pass computes all link poses.
///
/// The configuration holds one value per independent movable joint (revolute or prismatic, not
/// coupled), in the order the joints were added (`variable_of(joint)`). Coupled joints take
/// ratio * master + offset and add nothing to the configuration; their own limits are not enforced.
///
/// All `const` member functions are thread-safe; nothing allocates except the functions that
/// return or resize a `std::vector` / dynamic matrix.
class KinematicTree {
 public:
  /// An empty tree: only the root link, named `root_link_name`.
  explicit KinematicTree(std::string root_link_name = "base") {
    link_names_.push_back(std::move(root_link_name));
  }

  /// Adds `joint` with a new child link named `child_link_name` and returns the joint index (the
  /// child link index is that plus one). Validates: parent exists, origin is a finite rigid
  /// transform, axis finite and nonzero (it is normalised) for movable joints, limits not NaN,
  /// finite and lower <= upper for independent movable joints, master of a coupled joint an
  /// existing independent movable joint, link names unique. Throws InvalidArgumentError.
  std::size_t add_joint(Joint joint, std::string child_link_name) {
    const std::string where = "joint '" + joint.name + "'";
    if (joint.parent_link >= link_names_.size())
      throw InvalidArgumentError(where + ".parent_link",
                                 "no link with index " + std::to_string(joint.parent_link) +
                                     " (tree has " + std::to_string(link_names_.size()) + ")");
    require_valid_pose(joint.parent_T_joint, where + ".parent_T_joint");
    if (find_link(child_link_name))
      throw InvalidArgumentError(where + " child link", "name '" + child_link_name + "' is taken");
    if (joint.type != JointType::kFixed) {
      require_finite(joint.axis, where + ".axis");
      const double norm = joint.axis.norm();
      if (!(norm > 1e-12))
        throw InvalidArgumentError(where + ".axis",
                                   "must be nonzero, got " + detail::format_values(joint.axis));
      joint.axis /= norm;
    }
    if (std::isnan(joint.lower) || std::isnan(joint.upper))
      throw InvalidArgumentError(where + " limits", "NaN limit");
    std::optional<std::size_t> variable;
    if (joint.mimic) {
      if (joint.type == JointType::kFixed)
        throw InvalidArgumentError(where + ".mimic", "a fixed joint cannot be coupled");
      const std::size_t master = joint.mimic->master_joint;
      if (master >= joints_.size() || !variable_of_[master])
        throw InvalidArgumentError(
            where + ".mimic.master_joint",
            std::to_string(master) + " is not an existing independent movable joint");
      require_finite(joint.mimic->ratio, where + ".mimic.ratio");
      require_finite(joint.mimic->offset, where + ".mimic.offset");
    } else if (joint.type != JointType::kFixed) {
      require_finite(joint.lower, where + ".lower");
      require_finite(joint.upper, where + ".upper");
      if (joint.lower > joint.upper)
        throw InvalidArgumentError(
            where + " limits",
            "lower " + std::to_string(joint.lower) + " > upper " + std::to_string(joint.upper));
      variable = dof_;
      ++dof_;
      lower_.conservativeResize(static_cast<Eigen::Index>(dof_));
      upper_.conservativeResize(static_cast<Eigen::Index>(dof_));
      lower_(static_cast<Eigen::Index>(*variable)) = joint.lower;
      upper_(static_cast<Eigen::Index>(*variable)) = joint.upper;
    }
    joints_.push_back(std::move(joint));
    variable_of_.push_back(variable);
    link_names_.push_back(std::move(child_link_name));
    return joints_.size() - 1;
  }

  /// Number of links (joints + 1).
  [[nodiscard]] std::size_t link_count() const noexcept { return link_names_.size(); }
  /// Number of joints of any type.
  [[nodiscard]] std::size_t joint_count() const noexcept { return joints_.size(); }
  /// Number of configuration variables (independent movable joints).
  [[nodiscard]] std::size_t dof() const noexcept { return dof_; }
  /// Joint j (precondition j < joint_count()).
  [[nodiscard]] const Joint& joint(std::size_t j) const { return joints_.at(j); }
  /// Name of link `link`.
  [[nodiscard]] const std::string& link_name(std::size_t link) const {
    return link_names_.at(link);
  }
  /// Index of the link named `name`, if any.
  [[nodiscard]] std::optional<std::size_t> find_link(std::string_view name) const {
    for (std::size_t i = 0; i < link_names_.size(); ++i)
      if (link_names_[i] == name) return i;
    return std::nullopt;
  }
  /// Parent link of `link` (> 0); the root has none.
  [[nodiscard]] std::optional<std::size_t> parent_link(std::size_t link) const {
    if (link == 0 || link >= link_names_.size()) return std::nullopt;
    return joints_[link - 1].parent_link;
  }
  /// Configuration index of joint j when it is independent and movable.
  [[nodiscard]] std::optional<std::size_t> variable_of(std::size_t j) const {
    return variable_of_.at(j);
  }
  /// Lower limits of the configuration variables.
  [[nodiscard]] const Eigen::VectorXd& lower_limits() const noexcept { return lower_; }
  /// Upper limits of the configuration variables.
  [[nodiscard]] const Eigen::VectorXd& upper_limits() const noexcept { return upper_; }

  /// True when q has dof() finite entries within the limits (inclusive).
  [[nodiscard]] bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    if (q.size() != static_cast<Eigen::Index>(dof_) || !q.allFinite()) return false;
    return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
  }

  /// Value of joint j for configuration q (coupling applied; 0 for fixed joints).
  [[nodiscard]] double joint_value(std::size_t j,
                                   const Eigen::Ref<const Eigen::VectorXd>& q) const {
    const Joint& joint = joints_[j];
    if (joint.type == JointType::kFixed) return 0.0;
    if (joint.mimic) {
      const auto master = static_cast<Eigen::Index>(*variable_of_[joint.mimic->master_joint]);
      return joint.mimic->ratio * q(master) + joint.mimic->offset;
    }
    return q(static_cast<Eigen::Index>(*variable_of_[j]));
  }

  /// base_T_link of every link for configuration q, in one pass and without allocation.
  /// `out.size()` must equal link_count(); q must have dof() finite entries (InvalidArgumentError).
  void link_poses(const Eigen::Ref<const Eigen::VectorXd>& q,
                  std::span<Eigen::Isometry3d> out) const {
    check_configuration(q);
    if (out.size() != link_count())
      throw InvalidArgumentError("out", "has " + std::to_string(out.size()) +
                                            " entries, expected " + std::to_string(link_count()));
    out[0].setIdentity();
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const Joint& joint = joints_[j];
      out[j + 1] = out[joint.parent_link] * joint.parent_T_joint *
                   joint_motion(joint.type, joint.axis, joint_value(j, q));
    }
  }

  /// As above; `out` is resized to link_count() (no allocation once it has that size).
  void link_poses(const Eigen::Ref<const Eigen::VectorXd>& q,
                  std::vector<Eigen::Isometry3d>& out) const {
    out.resize(link_count());
    link_poses(q, std::span<Eigen::Isometry3d>(out));
  }

  /// base_T_link of one link (walks only that link's ancestors).
  [[nodiscard]] Eigen::Isometry3d link_pose(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            std::size_t link) const {
    check_configuration(q);
    check_link(link);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (std::size_t l = link; l != 0; l = joints_[l - 1].parent_link) {
      const Joint& joint = joints_[l - 1];
      pose =
          joint.parent_T_joint * joint_motion(joint.type, joint.axis, joint_value(l - 1, q)) * pose;
    }
    return pose;
  }

  /// Geometric Jacobian (6 x dof, rows: linear velocity; angular velocity, both in the base frame)
  /// of the point `link_p_point` fixed in link `link`, from precomputed `poses` (= link_poses(q)).
  /// Columns of joints that do not move the link are zero; a coupled joint adds ratio times its
  /// column to its master's. `out` must be 6 x dof(); no allocation.
  void jacobian(std::span<const Eigen::Isometry3d> poses, std::size_t link,
                const Eigen::Vector3d& link_p_point, Eigen::Ref<Matrix6X> out) const {
    check_link(link);
    if (poses.size() != link_count())
      throw InvalidArgumentError("poses", "has " + std::to_string(poses.size()) +
                                              " entries, expected " + std::to_string(link_count()));
    if (out.cols() != static_cast<Eigen::Index>(dof_))
      throw InvalidArgumentError("out", "has " + std::to_string(out.cols()) +
                                            " columns, expected " + std::to_string(dof_));
    out.setZero();
    const Eigen::Vector3d point = poses[link] * link_p_point;
    for (std::size_t l = link; l != 0; l = joints_[l - 1].parent_link) {
      const std::size_t j = l - 1;
      const Joint& joint = joints_[j];
      if (joint.type == JointType::kFixed) continue;
      double ratio = 1.0;
      std::size_t variable = 0;
      if (joint.mimic) {
        ratio = joint.mimic->ratio;
        variable = *variable_of_[joint.mimic->master_joint];
      } else {
        variable = *variable_of_[j];
      }
      // The child frame of a joint carries the joint axis unchanged and, for a revolute joint, its
      // origin lies on the axis, so the link poses alone give every column.
      const Eigen::Vector3d axis = poses[l].linear() * joint.axis;
      const auto column = static_cast<Eigen::Index>(variable);
      if (joint.type == JointType::kRevolute) {
        out.block<3, 1>(0, column) += ratio * axis.cross(point - poses[l].translation());
        out.block<3, 1>(3, column) += ratio * axis;
      } else {
        out.block<3, 1>(0, column) += ratio * axis;
      }
    }
  }

  /// Convenience: the Jacobian of the origin (shifted by `link_p_point`) of link `link` at q.
  [[nodiscard]] Matrix6X jacobian(
      const Eigen::Ref<const Eigen::VectorXd>& q, std::size_t link,
      const Eigen::Vector3d& link_p_point = Eigen::Vector3d::Zero()) const {
    std::vector<Eigen::Isometry3d> poses;
    link_poses(q, poses);
    Matrix6X out(6, static_cast<Eigen::Index>(dof_));
    jacobian(poses, link, link_p_point, out);
    return out;
  }

 private:
  void check_configuration(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    require_size(q, static_cast<Eigen::Index>(dof_), "q");
    require_finite(q, "q");
  }
  void check_link(std::size_t link) const {
    if (link >= link_count())
      throw InvalidArgumentError("link", "no link with index " + std::to_string(link) +
                                             " (tree has " + std::to_string(link_count()) + ")");
  }

  std::vector<Joint> joints_;
  std::vector<std::optional<std::size_t>> variable_of_;
  std::vector<std::string> link_names_;
  std::size_t dof_ = 0;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace igmp
