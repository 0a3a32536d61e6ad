// The entry points of Tachyon's reader. The reader itself is three units: token_cursor (tokens
// as checked values, errors with their place), grammar*.cpp (one function per block, dispatched
// from a keyword table) and scene_builder (the Scene those values make).
#include "common/scene/tachyon/tachyon_loader.h"

#include <filesystem>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt {

namespace {

// Reads `text`; where the caller owns it (`owned`, the same text), it is freed once the last
// block is read and before the spheres become one array (SceneBuilder::finish).
Scene read_tachyon(std::string_view text, const std::string& source_name,
                   const std::string& base_dir, const SceneLoadOptions& options,
                   std::string* owned) {
    Scene scene;
    tachyon::Reader reader(scene, options);
    reader.base_dir = base_dir;
    reader.files_read = options.files_read;
    tachyon::read_scene(reader, text, source_name);
    if (owned) std::string().swap(*owned);
    reader.builder.finish();
    return scene;
}

}  // namespace

Scene parse_scene_tachyon(std::string_view text, const std::string& source_name,
                          const std::string& base_dir, const SceneLoadOptions& options) {
    return read_tachyon(text, source_name, base_dir, options, nullptr);
}

Scene load_scene_tachyon_file(const std::string& path, const SceneLoadOptions& options) {
    std::string text = read_scene_text(path, printable(path, kMaxQuotedPathChars) + ": ",
                                       kMaxTachyonFileBytes, "a Tachyon file");
    if (options.files_read) options.files_read->push_back(path);
    return read_tachyon(text, path, std::filesystem::path(path).parent_path().string(), options,
                        &text);
}

}  // namespace fastrt
