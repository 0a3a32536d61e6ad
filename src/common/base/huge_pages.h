// Transparent huge pages for a large array about to be filled. On a virtual machine a page
// fault costs microseconds: a 1M-sphere scene's 32 MB are 8192 small pages but 16 huge ones.
// Only the pages touched become resident, so a generous reservation costs no memory.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

namespace fastrt {

// A hint (madvise MADV_HUGEPAGE) for the whole pages within [data, data + bytes); nothing
// when there are none or the kernel declines.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + page - 1) / page * page;
    const std::uintptr_t last = (begin + bytes) / page * page;
    if (last > first) {
        ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
}

}  // namespace fastrt
