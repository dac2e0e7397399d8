// Scenes (io/scene_io.hpp) to documents and back: what a scene file holds of
// the editor's state.
#pragma once

#include <optional>
#include <string>

#include "state/document.hpp"
#include "io/scene_io.hpp"

namespace sketchmimic::ui {

/// The document a scene describes (its robot and limits as resolved paths).
Document DocumentFromScene(const SceneFile& scene);

/// A scene of the document, with paths relative to the folder of `scene_path`
/// (absolute where no relative path exists).
SceneFile SceneFromDocument(const Document& doc, std::shared_ptr<const RobotModel> model,
                            const std::string& scene_path);

}  // namespace sketchmimic::ui
