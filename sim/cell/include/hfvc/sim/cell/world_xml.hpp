/// @file
/// @brief The MuJoCo (2.2, MJCF) description of the cell, generated from its parameters.
#pragma once

#include <string>

#include "hfvc/sim/cell/cell_settings.hpp"

namespace hfvc::sim::cell {

/// Names of the MJCF elements the cell refers to.
namespace mjcf {
inline constexpr const char* kBlockBody = "block";
inline constexpr const char* kBlockGeom = "block";
inline constexpr const char* kClothGeom = "cloth";
inline constexpr const char* kTableGeom = "table";
inline constexpr const char* kFingerBody = "finger";
inline constexpr const char* kFingerGeom = "finger";
inline constexpr const char* kFingerJoints[3] = {"finger_x", "finger_y", "finger_z"};
}  // namespace mjcf

/// MJCF text of the world: the table, the cloth, the block (free body) resting on the cloth, and
/// the finger (a sphere on three slide joints x, y, z in W, held by position actuators of the
/// finger's stiffness and by joint damping, so its joint positions are its centre in W). Only the
/// explicit contact pairs
/// block-cloth, finger-block and finger-cloth exist, each with its own friction and softness.
/// Expects validated settings.
std::string make_world_xml(const CellSettings& settings);

}  // namespace hfvc::sim::cell
