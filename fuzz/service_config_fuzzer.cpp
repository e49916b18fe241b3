// libFuzzer target for the reader of PROJECT/service.yaml (it has no writer):
// never a crash, a refusal is a located service.* error, what reads is whole
// (service_yaml_properties.h, service_config_problem).
#include <cstddef>
#include <cstdint>

#include "service_yaml_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace optio::service::fuzzing;
    return trap_on_problem("service_config",
                           service_config_problem({reinterpret_cast<const char*>(data), size}));
}
