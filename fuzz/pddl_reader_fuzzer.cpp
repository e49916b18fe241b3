// libFuzzer target for the PDDL reader with the round-trip property.
// Input: a domain, optionally followed by a problem (split at the first
// "(define (problem"). Whatever the reader accepts must be written, read back
// and written again with identical text; anything else is a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "pddl/writer.h"

namespace {

[[noreturn]] void violated(const char* what, const std::string& first, const std::string& second) {
    std::fprintf(stderr, "round-trip property violated: %s\n--- first\n%s\n--- second\n%s\n", what,
                 first.c_str(), second.c_str());
    __builtin_trap();
}

std::size_t find_problem(std::string_view text) {
    // Case-insensitive search for "(define (problem" is overkill for a fuzzer; both cases suffice.
    std::size_t at = text.find("(define (problem");
    if (at == std::string_view::npos) at = text.find("(DEFINE (PROBLEM");
    return at;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::size_t split = find_problem(text);
    const std::string_view domain_text = split == std::string_view::npos ? text : text.substr(0, split);
    auto domain = optio::pddl::read_domain(domain_text, "fuzz-domain");
    if (!domain.ok()) return 0;
    const std::string written = optio::pddl::write_domain(*domain);
    auto again = optio::pddl::read_domain(written, "fuzz-domain-written");
    if (!again.ok())
        violated("written domain does not read back", written,
                 optio::format_diagnostics(again.diagnostics()));
    const std::string rewritten = optio::pddl::write_domain(*again);
    if (rewritten != written) violated("domain written twice differs", written, rewritten);
    if (split == std::string_view::npos) return 0;

    auto problem = optio::pddl::read_problem(text.substr(split), *domain, "fuzz-problem");
    if (!problem.ok()) return 0;
    const std::string p_written = optio::pddl::write_problem(*problem, *domain);
    auto p_again = optio::pddl::read_problem(p_written, *again, "fuzz-problem-written");
    if (!p_again.ok())
        violated("written problem does not read back", p_written,
                 optio::format_diagnostics(p_again.diagnostics()));
    const std::string p_rewritten = optio::pddl::write_problem(*p_again, *again);
    if (p_rewritten != p_written) violated("problem written twice differs", p_written, p_rewritten);
    // The validator must cope with whatever the reader accepts (empty plan: goal check only).
    (void)optio::pddl::validate_plan(*domain, *problem, optio::pddl::Plan{});
    return 0;
}
