// libFuzzer target for the robot wire protocol (robot/wire/protocol.h): the
// one decoder every remote link (MQTT payloads, a process bridge's lines)
// uses. Properties: decode() never throws or crashes; a refusal has a stable
// robot.wire.* code and a located span; whatever decodes prints, the print
// decodes to the same kind of message, and printing that again gives the
// same text; a decoded variable value is never over the value limit.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "robot/wire/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto first = optio::robot::wire::decode(text, "fuzz");
    if (!first.ok()) {
        if (first.diagnostics().empty()) std::abort();
        const auto& diagnostic = first.diagnostics().items()[0];
        if (diagnostic.code.rfind("robot.wire.", 0) != 0 || !diagnostic.span.known()) std::abort();
        if (optio::robot::wire::clip_raw(text).size() > optio::robot::wire::MAX_RAW_IN_REPORT + 32)
            std::abort();
        return 0;
    }
    if (const auto* update = std::get_if<optio::robot::VariableUpdate>(&first.value())) {
        if (update->value.size() > optio::robot::MAX_VARIABLE_VALUE_BYTES) std::abort();
    }
    const std::string printed = optio::robot::wire::encode(first.value());
    auto second = optio::robot::wire::decode(printed, "printed");
    if (!second.ok()) std::abort();  // the encoder printed something the decoder refuses
    if (second.value().index() != first.value().index()) std::abort();
    if (optio::robot::wire::encode(second.value()) != printed) std::abort();
    return 0;
}
