// The entry points of the AC3D reader: ac3d_cursor (tokens as checked values with their
// places), ac3d_grammar (the file as a Model) and ac3d_scene (the Scene tachyon-nox makes of it).
#include "common/scene/ac3d/ac3d_loader.h"

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/ac3d/ac3d_grammar.h"
#include "common/scene/ac3d/ac3d_scene.h"

namespace fastrt {

Scene parse_scene_ac3d(std::string_view text, const std::string& source_name,
                       const SceneLoadOptions& options) {
    return ac3d::scene_from_model(ac3d::read_model(text, source_name, options));
}

Scene load_scene_ac3d_file(const std::string& path, const SceneLoadOptions& options) {
    // The same bound as a Tachyon file: both are text of about the same density.
    const std::string text = read_scene_text(path, printable(path, kMaxQuotedPathChars) + ": ",
                                             kMaxTachyonFileBytes, "an AC3D file");
    if (options.files_read) options.files_read->push_back(path);
    return parse_scene_ac3d(text, path, options);
}

}  // namespace fastrt
