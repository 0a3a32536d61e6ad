#include "fuzz_entry.h"

#include <sstream>
#include <string>
#include <string_view>

#include "common/scene/ac3d/ac3d_loader.h"
#include "common/scene/obj_mesh.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"

namespace fastrt::fuzz {

int scene_json(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        parse_scene_json(text, "fuzz.json", FASTRT_FUZZ_MESH_DIR);
    } catch (const SceneError&) {
    }
    return 0;
}

int scene_tachyon(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (const bool lenient : {false, true}) {
        SceneLoadOptions options;
        options.lenient = lenient;
        try {
            parse_scene_tachyon(text, "fuzz.dat", FASTRT_FUZZ_MESH_DIR, options);
        } catch (const SceneError&) {
        }
    }
    return 0;
}

int scene_ac3d(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        parse_scene_ac3d(text, "fuzz.ac");
    } catch (const SceneError&) {
    }
    return 0;
}

int obj(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        read_obj_mesh(in);
    } catch (const ObjError&) {
    }
    return 0;
}

}  // namespace fastrt::fuzz
