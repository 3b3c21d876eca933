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
  double min_normal_force_n = 12.0;   ///< least finger normal force the plan keeps [N], ...
  double final_normal_force_n = 1.5;  ///< ... falling linearly to this at 45 deg [N]
  double rate_rad_s = 0.4;            ///< planned tilting speed [rad/s]
  /// Hybrid and force: the planned speed ramps up from 0 over this long after the touch [s], so
  /// that the finger's push settles before the block has to turn
  double start_ramp_s = 0.5;
  double target_tilt_deg = 88.0;     ///< the task finishes at this estimated tilt [deg]
  double approach_speed_m_s = 0.01;  ///< downward speed until the finger touches [m/s]
  double contact_force_n = 2.0;      ///< measured force that counts as touching [N]
  double press_m = 0.002;  ///< velocity baseline: arc radius this much inside the face [m]
  /// Hybrid: past this estimated tilt [deg] the finger slides over the top face toward its far
  /// edge while the block turns on, so that its push and friction hold the falling block back
  /// with a long lever (a value at or above target_tilt_deg keeps the finger sticking).
  double slide_start_deg = 55.0;
  double slide_speed_m_s = 0.05;  ///< sliding speed over the face [m/s] ...
  /// ... until the finger centre is this far from the pivot edge, in units of edge_m (then it
  /// creeps at 4 % of that speed)
  double slide_to_edge = 0.75;
  double slide_normal_force_n = 0.3;  ///< least finger normal force the sliding plan keeps [N]

  /// @throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Reads @p p (the configuration's `task:` section, every key but `name`) over the defaults.
/// Keys: strategy (hybrid | velocity | force), edge_m, mass_kg, mu_table, mu_finger, pivot_x_m,
/// pivot_y_m, pivot_z_m, finger_radius_m, min_normal_force_n, final_normal_force_n, rate_rad_s,
/// start_ramp_s, target_tilt_deg, approach_speed_m_s, contact_force_n, press_m, slide_start_deg,
/// slide_speed_m_s, slide_to_edge, slide_normal_force_n.
/// @throws std::invalid_argument naming an unknown key or a value that is not usable.
BlockTiltSettings block_tilt_settings(const control::TaskParameters& p);

/// Tilt estimate from the finger position, assuming it sticks to the top face: the angle of the
/// finger about the pivot edge (in the x-z plane) since the finger touched. [rad]
double estimate_tilt(const Eigen::Vector3d& W_p_pivot, const Eigen::Vector3d& W_p_touch,
                     const Eigen::Vector3d& W_p_finger) noexcept;

/// Tilt estimate from the finger centre on the top face's plane, for a finger that slides: the
/// tilt theta at which the centre lies @p O_h [m] above the pivot edge along the face normal
/// (sin theta, 0, cos theta) while behind the edge (the far-edge side of the face). [rad]
double estimate_tilt_on_face(const Eigen::Vector3d& W_p_pivot, double O_h,
                             const Eigen::Vector3d& W_p_finger) noexcept;

/// The task. Phases: approach (straight down until the measured force exceeds
/// contact_force_n), then tilt with the finger sticking, from slide_start_deg (hybrid only) with
/// the finger sliding toward the face's far edge, until the estimate reaches target_tilt_deg
/// (kFinished).
class BlockTiltTask final : public control::Task {
 public:
  /// @throws std::invalid_argument for bad settings.
  explicit BlockTiltTask(const BlockTiltSettings& settings);
  const char* name() const noexcept override { return "block-tilt"; }
  bool needs_sensor() const noexcept override { return true; }
  control::TaskOutcome plan(const control::TaskInput& input, Problem& problem,
                            control::ActuationMap& map, control::HybridSetpoint& setpoint) override;

 private:
  /// The tilt estimate [rad] with the finger centre at @p W_p [m] at robot time @p time_s [s];
  /// the hybrid plan switches to sliding here when the estimate passes slide_start_deg.
  double tilt_at(const Eigen::Vector3d& W_p, double time_s);
  /// The modeling layer's Problem at @p tilt [rad]: the hand point where the finger touched, or
  /// while sliding the finger centre @p W_p [m] on the face, and the sliding speed there at robot
  /// time @p time_s [s].
  Problem problem_at(double tilt, const Eigen::Vector3d& W_p, double time_s);
  control::TaskOutcome plan_force(const control::TaskInput& input, const Problem& problem,
                                  control::HybridSetpoint& setpoint);

  BlockTiltSettings settings_;
  model::BlockTiltingSetup setup_;  ///< the model, with the hand point where the finger touched
  bool touched_ = false;
  bool approach_published_ = false;
  Eigen::Vector3d W_p_touch_ = Eigen::Vector3d::Zero();  ///< finger centre at first touch
  double t_touch_s_ = 0;                                 ///< robot time of the touch [s]
  bool sliding_ = false;
  double t_slide_s_ = 0;  ///< robot time the slide began [s]
  double O_h_ = 0;        ///< sliding: the finger centre's height over the pivot edge, along n [m]
  std::unique_ptr<Solver> solver_;  ///< force baseline only
  Action action_, previous_;
  bool have_previous_ = false;
};

/// The task for hfvc_controller's `task: {name: block-tilt, ...}`.
std::unique_ptr<control::Task> make_block_tilt_task(const control::TaskParameters& p);

}  // namespace hfvc::examples
