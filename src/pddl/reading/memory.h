// Memory preparation for the reader's big arrays (initial facts, objects, the
// slots of the object index), sized from a cheap count of the text before
// they are filled. A cold read used to spend most of its time in the kernel:
// one page fault per 4 KiB first touched (about 15 us each in a VM, against
// 1 us per page when the range is populated in one call). So the arrays are
// populated up front (MADV_POPULATE_WRITE), with transparent huge pages asked
// for when they are big (fewer faults and far fewer TLB misses on random
// lookups). Advice only: no effect on correctness; nothing happens where the
// system does not support it.
#pragma once

#include <cstddef>

namespace optio::pddl::reading {

// Backs the pages of [data, data + bytes) now (huge pages for big ranges, where allowed).
// The range must lie inside one live allocation the caller is about to fill.
void prepare_for_writing(const void* data, std::size_t bytes);

}  // namespace optio::pddl::reading
