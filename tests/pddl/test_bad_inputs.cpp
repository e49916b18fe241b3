// The bad-input corpus: every file in tests/pddl/bad/ is rejected (or warned
// about) with the diagnostic recorded in its sidecar NAME.expected:
//   line 1: "<code> <line>:<column>" of the first diagnostic
//   further lines: text that must appear in its message or notes
// domain_*.pddl files are read as domains; problem_*.pddl files as problems of
// good/domain_ok_base.pddl. OPTIO_BLESS=1 writes missing .expected files.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "pddl/reader.h"
#include "support.h"

namespace fs = std::filesystem;
using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

DiagnosticList read_bad(const fs::path& path) {
    const std::string name = path.filename().string();
    if (name.rfind("problem_", 0) == 0) {
        auto domain = read_domain_file(fixture("good/domain_ok_base.pddl"));
        EXPECT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
        return read_problem_file(path.string(), *domain).diagnostics();
    }
    return read_domain_file(path.string()).diagnostics();
}

std::string position(const Diagnostic& d) {
    return std::to_string(d.span.line) + ":" + std::to_string(d.span.column);
}

}  // namespace

TEST(BadInputs, CorpusHasAtLeastFortyCases) {
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator(fixture("bad")))
        if (entry.path().extension() == ".pddl") ++count;
    EXPECT_GE(count, 40u);
}

TEST(BadInputs, EachFileGivesItsExpectedDiagnostic) {
    const bool bless = std::getenv("OPTIO_BLESS") != nullptr;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fixture("bad")))
        if (entry.path().extension() == ".pddl") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const DiagnosticList diagnostics = read_bad(path);
        ASSERT_FALSE(diagnostics.empty()) << "no diagnostic at all";
        const bool warning_case = path.filename().string().find("_warning_") != std::string::npos;
        if (warning_case)
            EXPECT_FALSE(diagnostics.has_errors()) << format_diagnostics(diagnostics);
        else
            EXPECT_TRUE(diagnostics.has_errors()) << format_diagnostics(diagnostics);
        const Diagnostic& first = diagnostics.items().front();
        // Every diagnostic names the file and a position, and has a message.
        EXPECT_EQ(first.span.file, path.string());
        EXPECT_GT(first.span.line, 0u);
        EXPECT_GT(first.span.column, 0u);
        EXPECT_FALSE(first.message.empty());
        fs::path expected_path = path;
        expected_path.replace_extension(".expected");
        if (!fs::exists(expected_path)) {
            if (bless) {
                std::ofstream out(expected_path);
                out << first.code << " " << position(first) << "\n";
                for (const auto& note : first.notes)
                    if (note.rfind("did you mean", 0) == 0) out << note << "\n";
            }
            ADD_FAILURE() << "missing " << expected_path << "; first diagnostic:\n"
                          << format_diagnostic(first);
            continue;
        }
        std::ifstream in(expected_path);
        std::string code, where, line;
        in >> code >> where;
        std::getline(in, line);
        EXPECT_EQ(first.code, code) << format_diagnostic(first);
        EXPECT_EQ(position(first), where) << format_diagnostic(first);
        std::string all_text = first.message;
        for (const auto& note : first.notes) all_text += "\n" + note;
        while (std::getline(in, line)) {
            if (!line.empty()) {
                EXPECT_NE(all_text.find(line), std::string::npos) << "missing '" << line << "' in\n"
                                                                  << format_diagnostic(first);
            }
        }
    }
}
