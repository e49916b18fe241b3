// Reading a whole file into memory, for every reader of the project (PDDL,
// rules, CSV, robot profiles, use cases), with each way it can fail reported
// as a Diagnostic rather than an exception or, worse, an empty text:
//   - no such file (or a path through something that is not a folder);
//   - a directory given where a file is expected (on Linux an ifstream on a
//     directory opens fine and reads as empty, which once made a folder pass
//     as a valid, empty rules file);
//   - a file that cannot be opened (permissions) or read (I/O error).
// The caller chooses the stable code (e.g. "rules.missing-file"), so each
// area keeps its own code; the message names the path and the reason.
// A regular file is read with one allocation of its known size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/result.h"

namespace optio {

enum class FileFailure : std::uint8_t { missing, directory, unreadable };

[[nodiscard]] const char* to_string(FileFailure failure);

// The bytes of the file at `path`. On failure: one error with code `code`, span.file = path,
// element = the failure (to_string(FileFailure)), and the message
// "cannot read <what> '<path>': <reason>".
[[nodiscard]] Result<std::string> read_text_file(const std::filesystem::path& path, std::string code,
                                                 std::string_view what = "file");

}  // namespace optio
