#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "core/version.h"

int main(int argc, char** argv) {
    using optio::cli::ExitCode;
    CLI::App app{"Optio: draw what a social robot does; Optio plans and runs it.", "optio"};
    app.require_subcommand(0, 1);
    app.set_version_flag("--version",
                         std::string("optio ") + optio::version() + " (" + optio::git_revision() + ")");

    optio::cli::Context context;
    optio::cli::register_pddl_commands(app, context);
    optio::cli::register_planner_commands(app, context);
    optio::cli::register_usecase_commands(app, context);
    optio::cli::register_executor_commands(app, context);
    optio::cli::register_robot_commands(app, context);
    optio::cli::register_studio_commands(app, context);
    optio::cli::register_serve_commands(app, context);

    try {
        app.parse(argc, argv);
        if (app.get_subcommands().empty()) {
            std::cout << app.help();
            return 0;
        }
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : static_cast<int>(ExitCode::input_error);
    } catch (const std::exception& error) {
        std::cerr << "optio: internal error: " << error.what() << "\n"
                  << "This is a bug in Optio " << optio::version() << " (" << optio::git_revision()
                  << "); please report it with the command you ran.\n";
        return static_cast<int>(ExitCode::internal_error);
    }
    return static_cast<int>(context.exit_code);
}
