#pragma once

namespace optio {
[[nodiscard]] const char* version();       // "0.1.0"
[[nodiscard]] const char* git_revision();  // git describe of the source tree at build time
}  // namespace optio
