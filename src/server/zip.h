// A minimal ZIP writer (entries stored, not compressed) for bundle downloads.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace optio::server {

struct ZipEntry {
    std::string name;  // path inside the archive, '/'-separated
    std::string content;
};

[[nodiscard]] std::string write_zip(const std::vector<ZipEntry>& entries);
[[nodiscard]] std::uint32_t crc32(const std::string& data);

}  // namespace optio::server
