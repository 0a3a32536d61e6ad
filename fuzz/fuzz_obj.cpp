// libFuzzer target: the Wavefront OBJ reader (see fuzz_entry.h).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fastrt::fuzz::obj(data, size);
}
