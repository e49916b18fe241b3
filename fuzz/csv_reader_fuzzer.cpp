// libFuzzer target for the CSV reader and the robot-profile catalogues built
// on it. Property: what reads also writes, the written text reads back to the
// same cells, and writing again gives the same text. The same input is then
// fed to the robot-profile reader as each catalogue: it may refuse it, with a
// located diagnostic, but never crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usecase/csv.h"
#include "usecase/robot_profile.h"

namespace {

void check_profile(optio::usecase::ProfileTexts texts) {
    auto profile = optio::usecase::read_robot_profile(texts);
    if (!profile.ok() && !profile.diagnostics().has_errors()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    auto table = optio::usecase::read_csv(text, "fuzz.csv");
    if (table.ok()) {
        std::string written = optio::usecase::write_csv(table.value());
        auto again = optio::usecase::read_csv(written, "written.csv");
        if (!again.ok()) std::abort();
        if (again->header.cells != table->header.cells) std::abort();
        if (again->rows.size() != table->rows.size()) std::abort();
        for (std::size_t i = 0; i < again->rows.size(); ++i)
            if (again->rows[i].cells != table->rows[i].cells) std::abort();
        if (optio::usecase::write_csv(again.value()) != written) std::abort();
    } else if (table.diagnostics().empty() || !table.diagnostics().items()[0].span.known()) {
        std::abort();
    }

    optio::usecase::ProfileTexts base;
    base.robot_yaml = "name: fuzz\n";
    base.low_actions = "name,parameters\nmove,point\n";
    base.variables = "name,type\nx,bool\n";
    optio::usecase::ProfileTexts low = base, variables = base, speech = base, animations = base, yaml = base;
    low.low_actions = text;
    variables.variables = text;
    speech.speech = text;
    animations.animations = text;
    yaml.robot_yaml = text;
    check_profile(low);
    check_profile(variables);
    check_profile(speech);
    check_profile(animations);
    check_profile(yaml);
    return 0;
}
