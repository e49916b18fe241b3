// The bad-input corpus: every file usecases/usecase_error_*.yaml starts with
//   # expect: <code> <line>:<column> <element or ->
// and reading plus validation must report exactly that located diagnostic
// (and never crash or throw).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "usecase/reader.h"
#include "usecase/validation.h"

namespace optio::usecase {
namespace {

struct Expectation {
    std::string file;
    std::string code;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::string element;
};

std::vector<Expectation> corpus() {
    std::vector<Expectation> out;
    const std::filesystem::path dir = std::filesystem::path(OPTIO_SOURCE_DIR) / "tests/usecase/usecases";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("usecase_error_", 0) != 0) continue;
        std::ifstream in(entry.path());
        std::string header;
        std::getline(in, header);
        Expectation e;
        e.file = entry.path().string();
        std::istringstream fields(header);
        std::string hash, expect, position;
        fields >> hash >> expect >> e.code >> position >> e.element;
        e.line = static_cast<std::uint32_t>(std::stoul(position.substr(0, position.find(':'))));
        e.column = static_cast<std::uint32_t>(std::stoul(position.substr(position.find(':') + 1)));
        if (e.element == "-") e.element.clear();
        out.push_back(e);
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
    return out;
}

TEST(UseCaseCorpus, HasAtLeastThirtyCases) {
    EXPECT_GE(corpus().size(), 30u);
}

TEST(UseCaseCorpus, EachCaseGivesItsLocatedDiagnostic) {
    for (const auto& expected : corpus()) {
        SCOPED_TRACE(expected.file);
        auto result = read_use_case_file(expected.file);
        DiagnosticList all = result.diagnostics();
        if (result.ok()) all.append(validate(result.value()));
        ASSERT_TRUE(all.has_errors()) << "no error reported";
        bool found = false;
        for (const auto& d : all) {
            EXPECT_EQ(d.span.file, expected.file) << format_diagnostic(d);
            if (d.code == expected.code && d.span.line == expected.line && d.span.column == expected.column &&
                (expected.element.empty() || d.element == expected.element)) {
                found = true;
            }
        }
        EXPECT_TRUE(found) << "expected " << expected.code << " at " << expected.line << ":"
                           << expected.column << " (" << expected.element << "), got:\n"
                           << format_diagnostics(all);
    }
}

}  // namespace
}  // namespace optio::usecase
