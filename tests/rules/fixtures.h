// Shared helpers for the rules tests: fixture paths and file contents.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

}  // namespace optio::rules::testing
