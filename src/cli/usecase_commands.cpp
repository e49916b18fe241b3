// `optio compile USECASE [-o DIR] [--robot-dir DIR]` writes a bundle
// (domain, problems, rules, robot catalogues, manifest.json);
// `optio check USECASE [--robot-dir DIR] [--json]` prints the diagnostics only.
// The robot named in the use case is read from `<use case dir>/../robots/<name>`
// unless --robot-dir names its folder. Exit codes follow commands.h.
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/diagnostics_output.h"
#include "compiler/bundle.h"
#include "compiler/compiler.h"
#include "core/json_text.h"

namespace optio::cli {

namespace {

using nlohmann::json;

struct UseCaseOptions {
    std::string use_case;
    std::string robot_dir;
    std::string out;
    bool json = false;
    bool infos = false;
};

// Errors and warnings; infos (unused catalogue entries) only on request, counted otherwise.
void print_human(const DiagnosticList& diagnostics, bool infos) {
    DiagnosticList shown;
    std::size_t hidden = 0;
    for (const auto& d : diagnostics) {
        if (d.severity == Severity::info && !infos) {
            ++hidden;
        } else {
            shown.add(d);
        }
    }
    std::cerr << format_diagnostics(shown);
    if (hidden > 0)
        std::cerr << hidden << " info(s) not shown (unused catalogue entries); --infos shows them\n";
}

ExitCode run_check(const UseCaseOptions& options) {
    auto result = compiler::compile_file(options.use_case, options.robot_dir);
    const DiagnosticList& diagnostics = result.diagnostics();
    if (options.json) {
        json out{{"use_case", options.use_case},
                 {"ok", !diagnostics.has_errors()},
                 {"diagnostics", diagnostics_to_json(diagnostics)}};
        std::cout << dump_json_text(out, 2) << "\n";
    } else {
        print_human(diagnostics, options.infos);
        if (!diagnostics.has_errors()) {
            std::cout << options.use_case << ": ok (" << result->domain.actions.size() << " actions, "
                      << result->problems.size() << " problem(s))\n";
        }
    }
    return exit_code_for(diagnostics);
}

ExitCode run_compile(const UseCaseOptions& options) {
    auto result = compiler::compile_file(options.use_case, options.robot_dir);
    print_human(result.diagnostics(), options.infos);
    if (!result.ok()) return ExitCode::input_error;
    std::string folder = options.out;
    if (folder.empty()) folder = std::filesystem::path(options.use_case).stem().string() + "-bundle";
    auto written = compiler::write_bundle(result.value(), folder);
    std::cerr << format_diagnostics(written.diagnostics());
    if (!written.ok()) return ExitCode::input_error;
    for (const auto& file : written.value()) std::cout << file << "\n";
    return exit_code_for(result.diagnostics());
}

}  // namespace

void register_usecase_commands(CLI::App& app, Context& context) {
    auto options = std::make_shared<UseCaseOptions>();

    CLI::App* compile =
        app.add_subcommand("compile", "Compile a use case into a bundle (PDDL, rules, manifest)");
    compile->add_option("usecase", options->use_case, "The use case YAML file")
        ->required()
        ->check(CLI::ExistingFile);
    compile->add_option("-o,--out", options->out, "Output folder (default: <use case>-bundle)");
    compile->add_option("--robot-dir", options->robot_dir,
                        "The robot profile folder (default: ../robots/<robot>)");
    compile->add_flag("--infos", options->infos, "Also show infos (unused catalogue entries)");
    compile->callback([options, &context] { context.set(run_compile(*options)); });

    CLI::App* check = app.add_subcommand("check", "Check a use case and print its diagnostics");
    check->add_option("usecase", options->use_case, "The use case YAML file")
        ->required()
        ->check(CLI::ExistingFile);
    check->add_option("--robot-dir", options->robot_dir,
                      "The robot profile folder (default: ../robots/<robot>)");
    check->add_flag("--json", options->json, "Print the diagnostics as one JSON document on stdout");
    check->add_flag("--infos", options->infos, "Also show infos (unused catalogue entries)");
    check->callback([options, &context] { context.set(run_check(*options)); });
}

}  // namespace optio::cli
