/// @file
/// @brief The block-tilt task of Hou & Mason (ICRA 2019, section VI) for hfvc_controller: a point
/// finger tilts a cube about its pivot edge, re-solving the hybrid force-velocity problem of the
/// modeling layer every control cycle, or running one of two baselines (pure velocity control of
/// the planned arc, pure force control with the planned force).
///
/// Frames: W is the robot's work object (z up); the pivot edge lies along W's y axis and the tilt
/// is a rotation about +y. T is the tool frame (the finger centre). Units are SI.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>

#include "hfvc/control/task.hpp"
#include "hfvc/model/block_tilting.hpp"
#include "hfvc/solver.hpp"

namespace hfvc::examples {

/// How the task drives the tilt.
enum class TiltStrategy {
  kHybrid,    ///< the paper: the Action of every re-solve (force and velocity axes)
  kVelocity,  ///< baseline: every axis velocity-controlled along the planned arc
  kForce,     ///< baseline: every linear axis force-controlled at the planned hand force
};
const char* to_string(TiltStrategy s) noexcept;

/// The task's parameters: the block as MODELED (the real one may differ) and the plan.
struct BlockTiltSettings {
  TiltStrategy strategy = TiltStrategy::kHybrid;
  double edge_m = 0.075;                          ///< modeled edge length L [m]
  double mass_kg = 0.5;                           ///< modeled block mass [kg]
  double mu_table = 0.8;                          ///< assumed friction block-table [-]
  double mu_finger = 0.8;                         ///< assumed friction block-finger [-]
  Eigen::Vector3d W_p_pivot{0.3875, 0.0, 0.002};  ///< modeled pivot-edge midpoint [m]
  double finger_radius_m = 0.005;     ///< finger sphere radius: tool centre to contact point [m]
  double min_normal_force_n = 8.0;    ///< least finger normal force the plan keeps [N], ...
  double final_normal_force_n = 1.5;  ///< ... falling linearly to this at 45 deg [N]
  double rate_rad_s = 0.4;            ///< planned tilting speed [rad/s]
  double target_tilt_deg = 88.0;      ///< the task finishes at this estimated tilt [deg]
  double approach_speed_m_s = 0.01;   ///< downward speed until the finger touches [m/s]
  double contact_force_n = 2.0;       ///< measured force that counts as touching [N]
  double press_m = 0.002;  ///< velocity baseline: arc radius this much inside the face [m]

  /// @throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Reads @p p (the configuration's `task:` section, every key but `name`) over the defaults.
/// Keys: strategy (hybrid | velocity | force), edge_m, mass_kg, mu_table, mu_finger, pivot_x_m,
/// pivot_y_m, pivot_z_m, finger_radius_m, min_normal_force_n, final_normal_force_n, rate_rad_s,
/// target_tilt_deg, approach_speed_m_s, contact_force_n, press_m.
/// @throws std::invalid_argument naming an unknown key or a value that is not usable.
BlockTiltSettings block_tilt_settings(const control::TaskParameters& p);

/// Tilt estimate from the finger position, assuming it sticks to the top face: the angle of the
/// finger about the pivot edge (in the x-z plane) since the finger touched. [rad]
double estimate_tilt(const Eigen::Vector3d& W_p_pivot, const Eigen::Vector3d& W_p_touch,
                     const Eigen::Vector3d& W_p_finger) noexcept;

/// The task. Phases: approach (straight down until the measured force exceeds
/// contact_force_n), then tilt until the estimate reaches target_tilt_deg (kFinished).
class BlockTiltTask final : public control::Task {
 public:
  /// @throws std::invalid_argument for bad settings.
  explicit BlockTiltTask(const BlockTiltSettings& settings);
  const char* name() const noexcept override { return "block-tilt"; }
  bool needs_sensor() const noexcept override { return true; }
  control::TaskOutcome plan(const control::TaskInput& input, Problem& problem,
                            control::ActuationMap& map, control::HybridSetpoint& setpoint) override;

 private:
  /// The modeling layer's Problem at @p tilt [rad], the hand point where the finger touched.
  Problem problem_at(double tilt);
  control::TaskOutcome plan_force(const control::TaskInput& input, const Problem& problem,
                                  control::HybridSetpoint& setpoint);

  BlockTiltSettings settings_;
  model::BlockTiltingSetup setup_;  ///< the model, with the hand point where the finger touched
  bool touched_ = false;
  bool approach_published_ = false;
  Eigen::Vector3d W_p_touch_ = Eigen::Vector3d::Zero();  ///< finger centre at first touch
  double t_touch_s_ = 0;                                 ///< robot time of the touch [s]
  std::unique_ptr<Solver> solver_;                       ///< force baseline only
  Action action_, previous_;
  bool have_previous_ = false;
};

/// The task for hfvc_controller's `task: {name: block-tilt, ...}`.
std::unique_ptr<control::Task> make_block_tilt_task(const control::TaskParameters& p);

}  // namespace hfvc::examples
