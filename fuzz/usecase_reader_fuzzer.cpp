// libFuzzer target for the use case reader (YAML -> usecase::UseCase) and its
// writer. Property: the reader never crashes and refuses with a located
// diagnostic; what reads is written, and the written text reads again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usecase/reader.h"
#include "usecase/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto use_case = optio::usecase::read_use_case(text, "fuzz.yaml");
    if (!use_case.ok()) {
        if (!use_case.diagnostics().has_errors()) std::abort();
        return 0;
    }
    const std::string written = optio::usecase::write_use_case(use_case.value());
    if (!optio::usecase::read_use_case(written, "written.yaml").ok()) std::abort();
    return 0;
}
