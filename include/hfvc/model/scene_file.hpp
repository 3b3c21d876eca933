/// @file
/// @brief Scene files (format "hfvc-scene-1", JSON; docs/model.md): JSON text ->
/// hfvc::model::Scene. Compiled in hfvc::model_io (src/model/); set-up only: allocates and throws.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "hfvc/model/scene.hpp"

namespace hfvc::model {

/// The `format` string of a scene file.
inline constexpr std::string_view kSceneFormat = "hfvc-scene-1";

/// A scene file that cannot be used. The message is one line naming the key and what is wrong,
/// e.g. "contacts[1].mu: expected a number, got \"high\"" or "objects[0]: unknown key \"mas\"".
class SceneFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a scene from JSON text and checks it as SceneModel does (so that a parsed scene builds).
/// Unknown keys are errors (a misspelt optional key would otherwise be silently ignored).
/// @throws SceneFileError naming the key and what is wrong ("not JSON: ..." for bad syntax).
Scene parse_scene(std::string_view json_text);

/// Reads and parses the scene file at @p path.
/// @throws SceneFileError "cannot read PATH: reason", or as parse_scene().
Scene read_scene_file(const std::string& path);

}  // namespace hfvc::model
