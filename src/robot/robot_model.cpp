#include "hfvc/robot/robot_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hfvc::robot {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

JointSpec to_joint_spec(const urdf::Joint& joint) {
  if (!joint.limits) {
    throw std::invalid_argument("URDF joint '" + joint.name + "' has no <limit>");
  }
  JointSpec spec;
  spec.name = joint.name;
  spec.parent_T_joint = to_isometry(joint.parent_to_joint_origin_transform);
  spec.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  spec.lower = joint.limits->lower;
  spec.upper = joint.limits->upper;
  spec.max_velocity = joint.limits->velocity;
  if (spec.axis.norm() < 1e-12) {
    throw std::invalid_argument("URDF joint '" + joint.name + "' has a zero axis");
  }
  spec.axis.normalize();
  if (!std::isfinite(spec.lower) || !std::isfinite(spec.upper) || !(spec.lower < spec.upper)) {
    throw std::invalid_argument("URDF joint '" + joint.name +
                                "' needs finite position limits with lower < upper");
  }
  if (!(spec.max_velocity > 0.0) || !std::isfinite(spec.max_velocity)) {
    throw std::invalid_argument("URDF joint '" + joint.name + "' needs a positive velocity limit");
  }
  return spec;
}

RobotModel extract_chain(const urdf::ModelInterface& urdf, const std::string& tip_link) {
  const urdf::LinkConstSharedPtr tip = urdf.getLink(tip_link);
  if (!tip) {
    throw std::invalid_argument("URDF robot '" + urdf.getName() + "' has no link '" + tip_link +
                                "'");
  }
  // Joints from the tip up to the root, tip first.
  std::vector<urdf::JointConstSharedPtr> chain;
  std::string base_link = tip->name;
  for (urdf::LinkConstSharedPtr link = tip; link->parent_joint; link = link->getParent()) {
    chain.push_back(link->parent_joint);
    base_link = link->getParent()->name;
  }
  RobotModel model;
  model.base_link = base_link;
  model.tip_link = tip_link;
  Eigen::Isometry3d fixed_below = Eigen::Isometry3d::Identity();  // product since the last joint
  int revolute = 0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const urdf::Joint& joint = **it;
    if (joint.type == urdf::Joint::FIXED) {
      fixed_below = fixed_below * to_isometry(joint.parent_to_joint_origin_transform);
      continue;
    }
    if (joint.type != urdf::Joint::REVOLUTE) {
      throw std::invalid_argument("URDF joint '" + joint.name +
                                  "' is neither revolute nor fixed (the IRB120 has only these)");
    }
    if (revolute == kNumJoints) {
      throw std::invalid_argument("URDF chain to '" + tip_link +
                                  "' has more than 6 revolute joints");
    }
    JointSpec spec = to_joint_spec(joint);
    spec.parent_T_joint = fixed_below * spec.parent_T_joint;
    fixed_below.setIdentity();
    model.joints[static_cast<std::size_t>(revolute)] = spec;
    model.flange_link = joint.child_link_name;
    ++revolute;
  }
  if (revolute != kNumJoints) {
    throw std::invalid_argument("URDF chain from '" + base_link + "' to '" + tip_link + "' has " +
                                std::to_string(revolute) + " revolute joints, expected 6");
  }
  model.flange_T_tip = fixed_below;
  return model;
}

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) {
    throw std::runtime_error("not a valid URDF document (urdfdom refused it)");
  }
  return extract_chain(*urdf, tip_link);
}

RobotModel load_urdf_file(const std::string& path, const std::string& tip_link) {
  std::ifstream file(path);
  if (!file) {
    throw std::runtime_error("cannot read URDF file '" + path + "'");
  }
  std::ostringstream xml;
  xml << file.rdbuf();
  try {
    return parse_urdf(xml.str(), tip_link);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("URDF file '" + path + "': " + e.what());
  }
}

}  // namespace hfvc::robot
