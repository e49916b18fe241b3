// libFuzzer target for the reader of PROJECT/schedule.yaml and its writer: never
// a crash, a refusal is a located error, what reads writes and reads again, and
// the calendar copes with it (service_yaml_properties.h, schedule_problem).
#include <cstddef>
#include <cstdint>

#include "service_yaml_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace optio::service::fuzzing;
    return trap_on_problem("schedule_reader", schedule_problem({reinterpret_cast<const char*>(data), size}));
}
