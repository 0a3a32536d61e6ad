// libFuzzer target: the Tachyon scene parser (see fuzz_entry.h).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fastrt::fuzz::scene_tachyon(data, size);
}
