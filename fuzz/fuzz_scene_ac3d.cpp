// libFuzzer target: the AC3D scene parser (see fuzz_entry.h).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fastrt::fuzz::scene_ac3d(data, size);
}
