// libFuzzer target for the rule reader. Property (as nlohmann's round-trip
// fuzzers): whatever reads also prints, the print reads back to the same value,
// and printing that again gives the same text. Errors must be located.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rules/reader.h"
#include "rules/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    auto first = optio::rules::read_rules(text, "fuzz.rules");
    if (!first.ok()) {
        if (first.diagnostics().empty() || !first.diagnostics().items()[0].span.known()) std::abort();
        return 0;
    }
    std::string printed = optio::rules::write_rules(first.value());
    auto second = optio::rules::read_rules(printed, "printed.rules");
    if (!second.ok()) std::abort();                        // the writer printed something unreadable
    if (!(second.value() == first.value())) std::abort();  // read(write(x)) != x
    if (optio::rules::write_rules(second.value()) != printed) std::abort();
    return 0;
}
