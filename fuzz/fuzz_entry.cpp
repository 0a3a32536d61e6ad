#include "fuzz_entry.h"

#include <sstream>
#include <string>
#include <string_view>

#include "common/obj_mesh.h"
#include "common/scene_loader.h"

namespace fastrt::fuzz {

int scene_json(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        parse_scene_json(text, "fuzz.json", FASTRT_FUZZ_MESH_DIR);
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
