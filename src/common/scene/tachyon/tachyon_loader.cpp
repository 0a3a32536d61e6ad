// The entry points of Tachyon's reader. The reader itself is three units: token_cursor (tokens
// as checked values, errors with their place), grammar*.cpp (one function per block, dispatched
// from a keyword table) and scene_builder (the Scene those values make).
#include "common/scene/tachyon/tachyon_loader.h"

#include <filesystem>
#include <functional>
#include <memory>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/tachyon/grammar.h"
#include "common/scene/tachyon/streamed_text.h"

namespace fastrt {

namespace {

Scene read_tachyon(const std::string& base_dir, const SceneLoadOptions& options,
                   std::size_t text_bytes, const std::function<void(tachyon::Reader&)>& read) {
    Scene scene;
    tachyon::Reader reader(scene, options);
    reader.base_dir = base_dir;
    reader.files_read = options.files_read;
    reader.builder.reserve_for_text(text_bytes);
    read(reader);
    return scene;
}

}  // namespace

Scene parse_scene_tachyon(std::string_view text, const std::string& source_name,
                          const std::string& base_dir, const SceneLoadOptions& options) {
    return read_tachyon(base_dir, options, text.size(), [&](tachyon::Reader& reader) {
        tachyon::read_scene(reader, text, source_name);
    });
}

Scene load_scene_tachyon_file(const std::string& path, const SceneLoadOptions& options) {
    // Read as the reader goes and given back behind it: the text is never resident whole.
    auto text = std::make_unique<tachyon::StreamedText>(
        path, printable(path, kMaxQuotedPathChars) + ": ", kMaxTachyonFileBytes, "a Tachyon file");
    if (options.files_read) options.files_read->push_back(path);
    return read_tachyon(std::filesystem::path(path).parent_path().string(), options, text->size(),
                        [&](tachyon::Reader& reader) {
                            tachyon::read_scene(reader, *text, path);
                            text.reset();
                        });
}

}  // namespace fastrt
