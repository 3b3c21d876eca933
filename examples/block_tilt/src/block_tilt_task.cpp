#include "hfvc/examples/block_tilt_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hfvc/model/scene_model.hpp"

namespace hfvc::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kSlideRampS = 0.25;  ///< the sliding speed's ramp up [s]

double number(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw std::invalid_argument("task block-tilt: " + key + ": '" + text + "' is not a number");
  return value;
}

TiltStrategy strategy_of(const std::string& text) {
  if (text == "hybrid") return TiltStrategy::kHybrid;
  if (text == "velocity") return TiltStrategy::kVelocity;
  if (text == "force") return TiltStrategy::kForce;
  throw std::invalid_argument("task block-tilt: strategy: '" + text +
                              "' is not one of hybrid, velocity, force");
}

void require(bool ok, const char* field, double value, const char* what) {
  if (!ok)
    throw std::invalid_argument(std::string("task block-tilt: ") + field + " = " +
                                std::to_string(value) + ": " + what);
}

/// The set-point with every axis velocity-controlled at the world linear velocity @p W_v.
control::HybridSetpoint velocity_setpoint(const Eigen::Matrix3d& W_R_T,
                                          const Eigen::Vector3d& W_v) {
  control::HybridSetpoint sp;
  sp.T_v_set.head<3>() = W_R_T.transpose() * W_v;
  return sp;
}

}  // namespace

const char* to_string(TiltStrategy s) noexcept {
  switch (s) {
    case TiltStrategy::kHybrid:
      return "hybrid";
    case TiltStrategy::kVelocity:
      return "velocity";
    case TiltStrategy::kForce:
      return "force";
  }
  return "unknown";
}

void BlockTiltSettings::validate() const {
  require(edge_m > 0.005 && edge_m < 1.0, "edge_m", edge_m, "must be in (0.005, 1) m");
  require(mass_kg > 0 && mass_kg < 100, "mass_kg", mass_kg, "must be in (0, 100) kg");
  require(mu_table > 0 && mu_table <= 5, "mu_table", mu_table, "must be in (0, 5]");
  require(mu_finger > 0 && mu_finger <= 5, "mu_finger", mu_finger, "must be in (0, 5]");
  require(W_p_pivot.allFinite(), "pivot", W_p_pivot.norm(), "must be finite");
  require(finger_radius_m >= 0 && finger_radius_m < edge_m, "finger_radius_m", finger_radius_m,
          "must be in [0, edge_m)");
  require(min_normal_force_n > 0 && min_normal_force_n < 50, "min_normal_force_n",
          min_normal_force_n, "must be in (0, 50) N");
  require(final_normal_force_n > 0 && final_normal_force_n <= min_normal_force_n,
          "final_normal_force_n", final_normal_force_n, "must be in (0, min_normal_force_n] N");
  require(rate_rad_s > 0 && rate_rad_s <= 2, "rate_rad_s", rate_rad_s, "must be in (0, 2] rad/s");
  require(start_ramp_s >= 0 && start_ramp_s <= 5, "start_ramp_s", start_ramp_s,
          "must be in [0, 5] s");
  require(target_tilt_deg > 0 && target_tilt_deg <= 90, "target_tilt_deg", target_tilt_deg,
          "must be in (0, 90] deg");
  require(approach_speed_m_s > 0 && approach_speed_m_s <= 0.05, "approach_speed_m_s",
          approach_speed_m_s, "must be in (0, 0.05] m/s");
  require(contact_force_n > 0 && contact_force_n < 20, "contact_force_n", contact_force_n,
          "must be in (0, 20) N");
  require(press_m >= 0 && press_m < 0.01, "press_m", press_m, "must be in [0, 0.01) m");
  require(slide_start_deg > 0 && slide_start_deg <= 90, "slide_start_deg", slide_start_deg,
          "must be in (0, 90] deg");
  require(slide_speed_m_s > 0 && slide_speed_m_s <= 0.2, "slide_speed_m_s", slide_speed_m_s,
          "must be in (0, 0.2] m/s");
  require(slide_to_edge > 0 && slide_to_edge < 1, "slide_to_edge", slide_to_edge,
          "must be in (0, 1) edge lengths");
  require(slide_normal_force_n > 0 && slide_normal_force_n <= min_normal_force_n,
          "slide_normal_force_n", slide_normal_force_n, "must be in (0, min_normal_force_n] N");
}

BlockTiltSettings block_tilt_settings(const control::TaskParameters& p) {
  BlockTiltSettings s;
  for (const auto& [key, text] : p) {
    if (key == "strategy") {
      s.strategy = strategy_of(text);
      continue;
    }
    const double v = number(key, text);
    if (key == "edge_m")
      s.edge_m = v;
    else if (key == "mass_kg")
      s.mass_kg = v;
    else if (key == "mu_table")
      s.mu_table = v;
    else if (key == "mu_finger")
      s.mu_finger = v;
    else if (key == "pivot_x_m")
      s.W_p_pivot.x() = v;
    else if (key == "pivot_y_m")
      s.W_p_pivot.y() = v;
    else if (key == "pivot_z_m")
      s.W_p_pivot.z() = v;
    else if (key == "finger_radius_m")
      s.finger_radius_m = v;
    else if (key == "min_normal_force_n")
      s.min_normal_force_n = v;
    else if (key == "final_normal_force_n")
      s.final_normal_force_n = v;
    else if (key == "rate_rad_s")
      s.rate_rad_s = v;
    else if (key == "start_ramp_s")
      s.start_ramp_s = v;
    else if (key == "target_tilt_deg")
      s.target_tilt_deg = v;
    else if (key == "approach_speed_m_s")
      s.approach_speed_m_s = v;
    else if (key == "contact_force_n")
      s.contact_force_n = v;
    else if (key == "press_m")
      s.press_m = v;
    else if (key == "slide_start_deg")
      s.slide_start_deg = v;
    else if (key == "slide_speed_m_s")
      s.slide_speed_m_s = v;
    else if (key == "slide_to_edge")
      s.slide_to_edge = v;
    else if (key == "slide_normal_force_n")
      s.slide_normal_force_n = v;
    else
      throw std::invalid_argument("task block-tilt: unknown key '" + key + "'");
  }
  s.validate();
  return s;
}

double estimate_tilt(const Eigen::Vector3d& W_p_pivot, const Eigen::Vector3d& W_p_touch,
                     const Eigen::Vector3d& W_p_finger) noexcept {
  const Eigen::Vector3d a = W_p_touch - W_p_pivot, b = W_p_finger - W_p_pivot;
  // A rotation by theta about +y turns the x-z direction angle atan2(x, z) up by theta.
  double d = std::atan2(b.x(), b.z()) - std::atan2(a.x(), a.z());
  if (d > kPi) d -= 2 * kPi;
  if (d < -kPi) d += 2 * kPi;
  return d;
}

double estimate_tilt_on_face(const Eigen::Vector3d& W_p_pivot, double O_h,
                             const Eigen::Vector3d& W_p_finger) noexcept {
  // The centre is r = -d t + h n with t = (cos, 0, -sin), n = (sin, 0, cos) and d >= 0, so its
  // x-z direction angle is theta - atan2(d, h), with d^2 = |r|^2 - h^2.
  const Eigen::Vector3d r = W_p_finger - W_p_pivot;
  const double d = std::sqrt(std::max(r.x() * r.x() + r.z() * r.z() - O_h * O_h, 0.0));
  return std::atan2(r.x(), r.z()) + std::atan2(d, O_h);
}

BlockTiltTask::BlockTiltTask(const BlockTiltSettings& settings) : settings_(settings) {
  settings_.validate();
  setup_.edge = settings_.edge_m;
  setup_.object_mass = settings_.mass_kg;
  setup_.hand_mass = 0;  // the sensor's tool compensation removes the hand's weight
  setup_.mu_hand = settings_.mu_finger;
  setup_.mu_table = settings_.mu_table;
  setup_.min_hand_normal_force = settings_.min_normal_force_n;
  setup_.rate = settings_.rate_rad_s;
  setup_.gravity_at_com = true;
}

double BlockTiltTask::tilt_at(const Eigen::Vector3d& W_p, double time_s) {
  if (sliding_) return estimate_tilt_on_face(settings_.W_p_pivot, O_h_, W_p);
  const double tilt = estimate_tilt(settings_.W_p_pivot, W_p_touch_, W_p);
  if (settings_.strategy == TiltStrategy::kHybrid && tilt >= settings_.slide_start_deg * kDeg &&
      tilt < settings_.target_tilt_deg * kDeg) {
    // From here the finger slides: its height over the pivot edge along the face normal is what
    // it was while sticking, and the tilt comes from the face's plane.
    sliding_ = true;
    t_slide_s_ = time_s;
    const Eigen::Vector3d r = W_p - settings_.W_p_pivot;
    O_h_ = std::sin(tilt) * r.x() + std::cos(tilt) * r.z();
  }
  return tilt;
}

Problem BlockTiltTask::problem_at(double tilt, const Eigen::Vector3d& W_p, double time_s) {
  if (sliding_) {
    // The finger centre on the face (d behind the pivot edge, O_h_ above it). The sliding speed
    // ramps up over kSlideRampS after the slide began (the finger's motion along the face
    // reverses there) and down over the last tenth of an edge before slide_to_edge; it never
    // drops below a creep of 4 %.
    const Eigen::Vector3d r = W_p - settings_.W_p_pivot;
    const double L = settings_.edge_m;
    const double d = -(std::cos(tilt) * r.x() - std::sin(tilt) * r.z());
    setup_.hand_point_over_edge = Eigen::Vector3d(-std::max(d, 0.0) / L, 0, O_h_ / L);
    const double ramp_up = (time_s - t_slide_s_) / kSlideRampS;
    const double ramp_down = (settings_.slide_to_edge * L - d) / (0.1 * L);
    setup_.hand_sliding_speed =
        settings_.slide_speed_m_s * std::clamp(std::min(ramp_up, ramp_down), 0.04, 1.0);
    setup_.min_hand_normal_force = settings_.slide_normal_force_n;
    return model::SceneModel(model::block_tilting_scene(setup_, tilt)).problem();
  }
  // The push that lifts the centre of mass needs the finger's friction, and so a normal force,
  // only until the centre of mass is over the pivot (45 deg); after that the push along the top
  // face's normal turns horizontal and loads the table's friction. So the least normal force
  // the plan keeps falls linearly from min_normal_force_n at 0 to final_normal_force_n at 45 deg.
  const double s = std::clamp(tilt / (0.25 * kPi), 0.0, 1.0);
  setup_.min_hand_normal_force =
      (1 - s) * settings_.min_normal_force_n + s * settings_.final_normal_force_n;
  return model::SceneModel(model::block_tilting_scene(setup_, tilt)).problem();
}

control::TaskOutcome BlockTiltTask::plan(const control::TaskInput& input, Problem& problem,
                                         control::ActuationMap& map,
                                         control::HybridSetpoint& setpoint) {
  const Eigen::Matrix3d W_R_T = input.W_T_tool.linear();
  const Eigen::Vector3d W_p = input.W_T_tool.translation();
  if (!touched_) {
    const Eigen::Vector3d W_f_ext = W_R_T * input.T_w_ext.head<3>();
    if (W_f_ext.norm() < settings_.contact_force_n) {
      if (approach_published_) return control::TaskOutcome::kUnchanged;
      approach_published_ = true;
      setpoint = velocity_setpoint(W_R_T, Eigen::Vector3d(0, 0, -settings_.approach_speed_m_s));
      return control::TaskOutcome::kSetpoint;
    }
    touched_ = true;
    W_p_touch_ = W_p;
    t_touch_s_ = input.time_s;
    // The hand point of the model: the finger centre where it touched, above the modeled top
    // face. The finger does not turn with the block, so the point whose motion sticks to the
    // block is its centre (the tool point), not the contact point on the sphere.
    const double x = (W_p.x() - settings_.W_p_pivot.x()) / settings_.edge_m;
    setup_.hand_point_over_edge = Eigen::Vector3d(std::clamp(x, -0.9, -0.02), 0,
                                                  1 + settings_.finger_radius_m / settings_.edge_m);
  }
  const double tilt = tilt_at(W_p, input.time_s);
  if (tilt >= settings_.target_tilt_deg * kDeg) return control::TaskOutcome::kFinished;

  if (settings_.strategy == TiltStrategy::kVelocity) {
    // The planned arc: the touch point, pressed in along the face normal, turned about the
    // modeled pivot edge at the planned rate; the position error is closed in 0.1 s.
    const double planned = std::min(settings_.rate_rad_s * (input.time_s - t_touch_s_), 0.5 * kPi);
    const Eigen::Vector3d O_r =
        W_p_touch_ - settings_.W_p_pivot - Eigen::Vector3d(0, 0, settings_.press_m);
    const Eigen::Matrix3d W_R_O = Eigen::AngleAxisd(planned, Eigen::Vector3d::UnitY()).matrix();
    const Eigen::Vector3d W_r = W_R_O * O_r;
    const Eigen::Vector3d W_v = settings_.rate_rad_s * Eigen::Vector3d::UnitY().cross(W_r) +
                                (settings_.W_p_pivot + W_r - W_p) / 0.1;
    setpoint = velocity_setpoint(W_R_T, W_v);
    return control::TaskOutcome::kSetpoint;
  }
  const double since_touch = input.time_s - t_touch_s_;
  setup_.rate = settings_.start_ramp_s > 0 && since_touch < settings_.start_ramp_s
                    ? settings_.rate_rad_s * std::max(since_touch, 0.0) / settings_.start_ramp_s
                    : settings_.rate_rad_s;
  problem = problem_at(std::max(tilt, 0.0), W_p, input.time_s);
  if (settings_.strategy == TiltStrategy::kForce) return plan_force(input, problem, setpoint);
  map = control::ActuationMap::world_linear(W_R_T);
  return control::TaskOutcome::kSolve;
}

control::TaskOutcome BlockTiltTask::plan_force(const control::TaskInput& input,
                                               const Problem& problem,
                                               control::HybridSetpoint& setpoint) {
  if (!solver_) {
    solver_ = std::make_unique<Solver>(problem);
    action_ = solver_->make_action();
  }
  if (solver_->solve(problem, action_, have_previous_ ? &previous_ : nullptr) != Status::kSolved)
    return control::TaskOutcome::kUnchanged;  // the last force set-point goes on
  previous_ = action_;
  have_previous_ = true;
  // The planned hand force on the block (world), on all three linear axes.
  const Eigen::Vector3d W_f = action_.f.tail<3>();
  setpoint = control::HybridSetpoint{};
  setpoint.n_af = 3;
  setpoint.T_R_a.topLeftCorner<3, 3>() = input.W_T_tool.linear();  // rows: W's axes in T
  setpoint.a_f_set.head<3>() = W_f;
  return control::TaskOutcome::kSetpoint;
}

std::unique_ptr<control::Task> make_block_tilt_task(const control::TaskParameters& p) {
  return std::make_unique<BlockTiltTask>(block_tilt_settings(p));
}

}  // namespace hfvc::examples
