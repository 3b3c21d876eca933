#include "hfvc/sim/cell/world_xml.hpp"

#include <cmath>
#include <sstream>

namespace hfvc::sim::cell {
namespace {

std::string solref(const SoftContact& c) {
  std::ostringstream os;
  os.precision(17);
  os << c.timeconst_s << ' ' << c.dampratio;
  return os.str();
}

std::string solimp(const SoftContact& c) {
  std::ostringstream os;
  os.precision(17);
  os << c.dmin << ' ' << c.dmax << ' ' << c.width_m << " 0.5 2";
  return os.str();
}

}  // namespace

std::string make_world_xml(const CellSettings& s) {
  const double h = 0.5 * s.block.size_m;
  const double cloth_top = s.table_top_z_m + s.cloth.thickness_m;
  const double kp = s.finger.stiffness_n_per_m;
  const double kv = 2.0 * s.finger.damping_ratio * std::sqrt(kp * s.finger.mass_kg);
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"hfvc_cell\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << s.timestep_s
    << "\" gravity=\"0 0 -9.81\" cone=\"elliptic\" impratio=\"10\"/>\n"
    << "  <size nconmax=\"64\" njmax=\"256\"/>\n"
    << "  <worldbody>\n"
    // Table: a slab below z = table_top; the cloth lies on it, centred under the block.
    << "    <geom name=\"" << mjcf::kTableGeom << "\" type=\"box\" pos=\"" << s.block.x_m << ' '
    << s.block.y_m << ' ' << s.table_top_z_m - 0.02 << "\" size=\"0.4 0.4 0.02\""
    << " contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.5 0.4 1\"/>\n"
    << "    <geom name=\"" << mjcf::kClothGeom << "\" type=\"box\" pos=\"" << s.block.x_m << ' '
    << s.block.y_m << ' ' << s.table_top_z_m + 0.5 * s.cloth.thickness_m << "\" size=\""
    << s.cloth.half_extent_m << ' ' << s.cloth.half_extent_m << ' ' << 0.5 * s.cloth.thickness_m
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.3 0.6 1\"/>\n"
    << "    <body name=\"" << mjcf::kBlockBody << "\" pos=\"" << s.block.x_m << ' ' << s.block.y_m
    << ' ' << cloth_top + h << "\">\n"
    << "      <freejoint name=\"block_free\"/>\n"
    << "      <geom name=\"" << mjcf::kBlockGeom << "\" type=\"box\" size=\"" << h << ' ' << h
    << ' ' << h << "\" mass=\"" << s.block.mass_kg
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.8 0.6 0.3 1\"/>\n"
    << "    </body>\n"
    << "    <body name=\"" << mjcf::kFingerBody << "\">\n";
  const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int i = 0; i < 3; ++i) {
    x << "      <joint name=\"" << mjcf::kFingerJoints[i] << "\" type=\"slide\" axis=\"" << axes[i]
      << "\" damping=\"" << kv << "\"/>\n";
  }
  x << "      <geom name=\"" << mjcf::kFingerGeom << "\" type=\"sphere\" size=\""
    << s.finger.radius_m << "\" mass=\"" << s.finger.mass_kg
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.8 0.1 0.1 1\"/>\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "  <contact>\n"
    << "    <pair geom1=\"" << mjcf::kClothGeom << "\" geom2=\"" << mjcf::kBlockGeom
    << "\" condim=\"3\" friction=\"" << s.block.friction_table << ' ' << s.block.friction_table
    << " 0.005 0.0001 0.0001\" solref=\"" << solref(s.cloth.contact) << "\" solimp=\""
    << solimp(s.cloth.contact) << "\"/>\n"
    << "    <pair geom1=\"" << mjcf::kFingerGeom << "\" geom2=\"" << mjcf::kBlockGeom
    << "\" condim=\"3\" friction=\"" << s.block.friction_finger << ' ' << s.block.friction_finger
    << " 0.005 0.0001 0.0001\" solref=\"" << solref(s.finger.contact) << "\" solimp=\""
    << solimp(s.finger.contact) << "\"/>\n"
    << "    <pair geom1=\"" << mjcf::kFingerGeom << "\" geom2=\"" << mjcf::kClothGeom
    << "\" condim=\"3\" friction=\"" << s.finger.friction_cloth << ' ' << s.finger.friction_cloth
    << " 0.005 0.0001 0.0001\" solref=\"" << solref(s.cloth.contact) << "\" solimp=\""
    << solimp(s.cloth.contact) << "\"/>\n"
    << "  </contact>\n"
    << "  <actuator>\n";
  for (const char* joint : mjcf::kFingerJoints) {
    x << "    <position name=\"" << joint << "\" joint=\"" << joint << "\" kp=\"" << kp << "\"/>\n";
  }
  x << "  </actuator>\n"
    << "</mujoco>\n";
  return x.str();
}

}  // namespace hfvc::sim::cell
