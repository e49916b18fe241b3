// The benchmark corpus in tests/corpus is a verbatim subset of the full IPC
// set it came from (tests/corpus/README.md): each domain keeps its upstream
// attribution, and with the full set present (OPTIO_BENCHMARKS_DIR) every file
// of the corpus has the same bytes there.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support.h"

namespace fs = std::filesystem;
using namespace optio::pddl::testing;

namespace {

// The domain folders of the corpus (its README.md sits beside them).
std::vector<fs::path> corpus_domains() {
    std::vector<fs::path> domains;
    for (const auto& entry : fs::directory_iterator(optio::test_corpus::corpus_dir()))
        if (entry.is_directory()) domains.push_back(entry.path());
    std::sort(domains.begin(), domains.end());
    return domains;
}

}  // namespace

TEST(BenchmarkCorpus, EveryDomainHasItsDomainFileAndItsUpstreamAttribution) {
    const auto domains = corpus_domains();
    EXPECT_EQ(domains.size(), 19u);
    for (const auto& domain : domains) {
        EXPECT_TRUE(fs::is_regular_file(domain / "domain.pddl")) << domain;
        EXPECT_TRUE(fs::is_regular_file(domain / "upstream-README.md")) << domain;
    }
    EXPECT_TRUE(fs::is_regular_file(optio::test_corpus::corpus_dir() / "README.md"));
}

TEST(BenchmarkCorpus, EveryFileIsAVerbatimCopyOfTheFullSet) {
    const auto full = optio::test_corpus::full_set_dir();
    if (!full) GTEST_SKIP() << optio::test_corpus::full_set_missing();
    ASSERT_TRUE(optio::test_corpus::is_full_set(*full));
    std::size_t files = 0;
    for (const auto& domain : corpus_domains()) {
        for (const auto& entry : fs::recursive_directory_iterator(domain)) {
            if (!entry.is_regular_file()) continue;
            const fs::path relative = fs::relative(entry.path(), optio::test_corpus::corpus_dir());
            const fs::path original = *full / relative;
            ASSERT_TRUE(fs::is_regular_file(original)) << relative << " is not in the full set " << *full;
            EXPECT_EQ(slurp(entry.path().string()), slurp(original.string())) << relative << " differs";
            ++files;
        }
    }
    EXPECT_GE(files, 100u);
}
