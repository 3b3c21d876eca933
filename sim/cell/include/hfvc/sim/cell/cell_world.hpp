/// @file
/// @brief The cell's physics: a MuJoCo world with the block on the cloth and a kinematic finger.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "hfvc/sim/cell/cell_settings.hpp"

struct mjModel_;
struct mjData_;

namespace hfvc::sim::cell {

/// Outcome of one physics step. Values are stable; 0 is success.
enum class WorldStatus : int {
  kOk = 0,
  kUnstable = 1,         ///< MuJoCo found a bad number (NaN, divergence) and reset the state
  kContactOverflow = 2,  ///< more contacts or constraints than the model has room for
};

/// Lower-case name of a world status ("ok", "unstable", ...).
const char* to_string(WorldStatus s) noexcept;

/// What touches the finger, summed over its contacts.
struct FingerContact {
  bool touching_block = false;        ///< a finger-block contact carries a positive normal force
  bool touching_cloth = false;        ///< a finger-cloth contact carries a positive normal force
  double block_normal_force_n = 0.0;  ///< finger-block normal force [N]
  Eigen::Vector3d W_f = Eigen::Vector3d::Zero();         ///< force on the finger, in W [N]
  Eigen::Vector3d W_tau = Eigen::Vector3d::Zero();       ///< torque about W_p_center, in W [Nm]
  Eigen::Vector3d W_p_center = Eigen::Vector3d::Zero();  ///< the finger centre [m]
};

/// Ground truth for the demo's summary, relative to the block's settled pose at time zero.
struct GroundTruth {
  double time_s = 0.0;        ///< cell time since the block settled [s]
  double tilt_rad = 0.0;      ///< block rotation about +y (towards +x is positive) [rad]
  double pivot_slip_m = 0.0;  ///< horizontal displacement of the pivot edge's midpoint [m]
  double pivot_lift_m = 0.0;  ///< vertical displacement of the pivot edge's midpoint [m]
  Eigen::Isometry3d W_T_block = Eigen::Isometry3d::Identity();  ///< block centre in W [m]
  Eigen::Isometry3d W_T_tool = Eigen::Isometry3d::Identity();   ///< the robot's tool pose (T) [m]
  Eigen::Vector3d W_p_finger = Eigen::Vector3d::Zero();  ///< finger centre, T plus deflection [m]
  FingerContact finger;
};

/// The tool pose the cell starts from: the finger centre 0.1 m above the middle of the block's
/// top face, the finger pointing down (tool0's z along -z of W, so T is W turned +90 deg about z).
Eigen::Isometry3d home_tool_pose(const CellSettings& settings);

/// The MuJoCo world of the cell. Set-up (the constructor) validates, generates the model, loads it
/// (mj_loadXML through a virtual file system) and lets the block settle; after that step(),
/// set_tool_pose() and the queries do not allocate and do not throw. MuJoCo's warning text is
/// silenced process-wide (mju_user_warning) and reported through WorldStatus instead.
class CellWorld {
 public:
  /// The finger waits at W_T_tool while the block settles.
  /// \throws std::invalid_argument for bad settings, std::runtime_error if MuJoCo refuses the
  /// model.
  CellWorld(const CellSettings& settings, const Eigen::Isometry3d& W_T_tool);
  /// As above, the finger at home_tool_pose(settings).
  explicit CellWorld(const CellSettings& settings);
  ~CellWorld();
  CellWorld(const CellWorld&) = delete;
  CellWorld& operator=(const CellWorld&) = delete;

  /// Moves the anchor of the finger's spring-damper: the tool pose (frame T) the robot's position
  /// loop has reached. The finger centre follows it, deflected by the contact forces.
  void set_tool_pose(const Eigen::Isometry3d& W_T_tool) noexcept;

  /// Advances the physics by one time step (settings().timestep_s).
  WorldStatus step() noexcept;

  /// Cell time since the block settled [s].
  double time_s() const noexcept;

  /// Contact forces on the finger at the current state.
  FingerContact finger_contact() const noexcept;

  /// Tilt, pivot slip, block and finger poses, finger contact.
  GroundTruth ground_truth() const noexcept;

  /// Gravity in W [m/s^2].
  Eigen::Vector3d gravity() const noexcept;

  /// The tool pose last set.
  const Eigen::Isometry3d& tool_pose() const noexcept { return W_T_tool_; }

  const CellSettings& settings() const noexcept { return settings_; }
  const mjModel_* mj_model() const noexcept { return model_.get(); }
  const mjData_* mj_data() const noexcept { return data_.get(); }

 private:
  struct ModelDeleter {
    void operator()(mjModel_* m) const noexcept;
  };
  struct DataDeleter {
    void operator()(mjData_* d) const noexcept;
  };

  CellSettings settings_;
  std::unique_ptr<mjModel_, ModelDeleter> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
  int block_body_ = -1;
  int block_qpos_ = -1;
  int finger_body_ = -1;
  int finger_qpos_[3] = {-1, -1, -1};
  int finger_actuator_[3] = {-1, -1, -1};
  int finger_geom_ = -1;
  int block_geom_ = -1;
  int cloth_geom_ = -1;
  int warnings_seen_ = 0;
  Eigen::Isometry3d W_T_tool_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d W_R_block0_ = Eigen::Matrix3d::Identity();  ///< settled orientation
  Eigen::Vector3d W_p_pivot0_ = Eigen::Vector3d::Zero();      ///< settled pivot midpoint [m]
};

}  // namespace hfvc::sim::cell
