#include "pddl/reading/memory.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace optio::pddl::reading {

void prepare_for_writing(const void* data, std::size_t bytes) {
#if defined(__linux__)
    constexpr std::uintptr_t HUGE_PAGE = std::uintptr_t{2} << 20;
    constexpr std::size_t SMALL = 64 * 1024;  // below this, a few faults cost less than the calls
    if (data == nullptr || bytes < SMALL) return;
    const auto start = reinterpret_cast<std::uintptr_t>(data);
#if defined(MADV_HUGEPAGE)
    if (bytes >= 4 * HUGE_PAGE) {
        const std::uintptr_t begin = (start + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
        const std::uintptr_t end = (start + bytes) & ~(HUGE_PAGE - 1);
        if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
#endif
#if !defined(MADV_POPULATE_WRITE)
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older kernels reject it with EINVAL, which is harmless
#endif
    // Whole pages around the range: they belong to the same live mapping, and populating
    // only maps them (it writes nothing).
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const std::uintptr_t begin = start & ~(page - 1);
    const std::uintptr_t end = (start + bytes + page - 1) & ~(page - 1);
    (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace optio::pddl::reading
