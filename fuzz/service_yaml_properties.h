// The properties the service's YAML fuzz targets check (schedule_reader_fuzzer.cpp,
// service_config_fuzzer.cpp), apart from libFuzzer so that CTest replays their seeds
// and saved crash inputs too (tests/fuzz/). Each gives "" when every property holds,
// else what broke.
#pragma once

#include <string>
#include <string_view>

namespace optio::service::fuzzing {

// PROJECT/schedule.yaml as text (service::parse_schedule, the text behind read_schedule):
// a refusal is an error with a code, a message and a position in the file read; what
// reads is written (schedule_yaml), the written text reads again to the same entries
// and writes the same text; the calendar copes with it (occurrences in order and in
// their window, the next one after the start, a description of each entry).
[[nodiscard]] std::string schedule_problem(std::string_view input);

// PROJECT/service.yaml as text (service::parse_service_config; it has no writer): a
// refusal is an error with a service.* code, a message and a position in the file
// read; what reads is whole (every use case a positive estimate and a label, an idle
// use case named, its condition's text reads again to the same condition).
[[nodiscard]] std::string service_config_problem(std::string_view input);

// For LLVMFuzzerTestOneInput: 0 when `problem` is "", else prints it and traps (a crash for libFuzzer).
int trap_on_problem(const char* target, const std::string& problem);

}  // namespace optio::service::fuzzing
