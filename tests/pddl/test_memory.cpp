// pddl/reading/memory.h: preparing memory is advice only; it must never change what is there
// (the range is rounded out to whole pages, which may hold live data of the same allocation).
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "pddl/reading/memory.h"

using optio::pddl::reading::prepare_for_writing;

TEST(Memory, PreparingKeepsTheContentAroundAndInsideTheRange) {
    for (const std::size_t megabytes : {1u, 12u}) {  // populated only / populated and huge pages
        std::vector<std::uint32_t> data(megabytes * 1024 * 1024 / 4);
        for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint32_t>(i * 2654435761u);
        // An unaligned range in the middle: the pages around it hold live values.
        const std::size_t from = 1001, count = data.size() - 3003;
        prepare_for_writing(data.data() + from, count * sizeof(std::uint32_t));
        for (std::size_t i = 0; i < data.size(); ++i)
            ASSERT_EQ(data[i], static_cast<std::uint32_t>(i * 2654435761u))
                << megabytes << " MB, index " << i;
    }
}

TEST(Memory, ReservedButUntouchedRangeBecomesUsable) {
    std::vector<std::uint64_t> facts;
    facts.reserve(3 * 1024 * 1024);  // 24 MB, untouched
    prepare_for_writing(facts.data(), facts.capacity() * sizeof(std::uint64_t));
    for (std::size_t i = 0; i < facts.capacity(); ++i) facts.push_back(i);
    EXPECT_EQ(facts.size(), 3u * 1024 * 1024);
    EXPECT_EQ(facts.back(), 3u * 1024 * 1024 - 1);
    prepare_for_writing(nullptr, 1 << 20);  // nothing to prepare: no effect, no crash
    prepare_for_writing(facts.data(), 0);
}
