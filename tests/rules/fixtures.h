// Shared helpers for the rules tests: fixture paths and file contents.
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/diagnostic.h"

namespace optio::rules::testing {

inline std::string fixture(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/rules/fixtures/" + name;
}

inline std::string clarc_folder() {
    return std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";
}

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("missing fixture " + path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// One case of a bad-input corpus: the fixture and the diagnostic it must give.
struct BadCase {
    const char* file;
    const char* code;
    std::uint32_t line;
    std::uint32_t column;
    const char* message_part;
    const char* note = "";  // expected first note, or ""
};

// The test name of a case: the fixture name without "rules_error_" and ".rules".
inline std::string case_name(const BadCase& c) {
    std::string name = c.file;
    return name.substr(12, name.size() - 12 - 6);
}

inline void expect_located(const Diagnostic& d, const BadCase& c) {
    EXPECT_EQ(d.code, c.code) << format_diagnostic(d);
    EXPECT_EQ(d.span.to_string(),
              fixture(c.file) + ":" + std::to_string(c.line) + ":" + std::to_string(c.column))
        << format_diagnostic(d);
    EXPECT_NE(d.message.find(c.message_part), std::string::npos) << d.message;
    if (*c.note) {
        ASSERT_FALSE(d.notes.empty()) << format_diagnostic(d);
        EXPECT_EQ(d.notes[0], c.note);
    }
}

}  // namespace optio::rules::testing
