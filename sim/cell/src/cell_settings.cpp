#include "hfvc/sim/cell/cell_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hfvc::sim::cell {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    std::ostringstream os;
    os << "cell setting " << field << " = " << value << ": " << rule;
    throw std::invalid_argument(os.str());
  }
}

void require_positive(const char* field, double value) {
  require(std::isfinite(value) && value > 0.0, field, value, "must be finite and > 0");
}

void validate_contact(const char* prefix, const SoftContact& c) {
  const std::string p(prefix);
  require(std::isfinite(c.timeconst_s) && c.timeconst_s > 0, (p + ".timeconst_s").c_str(),
          c.timeconst_s, "must be > 0");
  require_positive((p + ".dampratio").c_str(), c.dampratio);
  require(c.dmin > 0 && c.dmin < 1, (p + ".dmin").c_str(), c.dmin, "must be in (0, 1)");
  require(c.dmax >= c.dmin && c.dmax < 1, (p + ".dmax").c_str(), c.dmax, "must be in [dmin, 1)");
  require_positive((p + ".width_m").c_str(), c.width_m);
}

}  // namespace

void validate(const CellSettings& s) {
  require_positive("timestep_s", s.timestep_s);
  require(s.timestep_s <= 0.004, "timestep_s", s.timestep_s,
          "must be at most one robot cycle (0.004 s)");
  require(std::isfinite(s.settle_time_s) && s.settle_time_s >= 0, "settle_time_s", s.settle_time_s,
          "must be >= 0");
  require(std::isfinite(s.table_top_z_m), "table_top_z_m", s.table_top_z_m, "must be finite");
  require_positive("block.size_m", s.block.size_m);
  require(s.block.size_m <= 0.3, "block.size_m", s.block.size_m, "must be at most 0.3 m");
  require_positive("block.mass_kg", s.block.mass_kg);
  require(std::isfinite(s.block.x_m), "block.x_m", s.block.x_m, "must be finite");
  require(std::isfinite(s.block.y_m), "block.y_m", s.block.y_m, "must be finite");
  require_positive("block.friction_table", s.block.friction_table);
  require_positive("block.friction_finger", s.block.friction_finger);
  require_positive("cloth.thickness_m", s.cloth.thickness_m);
  require(s.cloth.half_extent_m > 0.5 * s.block.size_m, "cloth.half_extent_m",
          s.cloth.half_extent_m, "must exceed half the block size");
  validate_contact("cloth.contact", s.cloth.contact);
  require_positive("finger.radius_m", s.finger.radius_m);
  require_positive("finger.mass_kg", s.finger.mass_kg);
  require_positive("finger.stiffness_n_per_m", s.finger.stiffness_n_per_m);
  // The explicit spring must stay well inside the integrator's stability limit (omega dt < 2).
  const double omega_dt = std::sqrt(s.finger.stiffness_n_per_m / s.finger.mass_kg) * s.timestep_s;
  require(omega_dt < 0.8, "finger.stiffness_n_per_m", s.finger.stiffness_n_per_m,
          "too stiff for finger.mass_kg and timestep_s (sqrt(k/m) dt must stay below 0.8)");
  require_positive("finger.damping_ratio", s.finger.damping_ratio);
  require_positive("finger.friction_cloth", s.finger.friction_cloth);
  validate_contact("finger.contact", s.finger.contact);
  require(std::isfinite(s.sensor.tool_mass_kg) && s.sensor.tool_mass_kg >= 0, "sensor.tool_mass_kg",
          s.sensor.tool_mass_kg, "must be >= 0");
  require(s.sensor.T_p_com.allFinite(), "sensor.T_p_com", s.sensor.T_p_com.norm(),
          "must be finite");
  require(s.sensor.S_w_bias.allFinite(), "sensor.S_w_bias", s.sensor.S_w_bias.norm(),
          "must be finite");
}

}  // namespace hfvc::sim::cell
