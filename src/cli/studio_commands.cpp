// `optio studio [PROJECT_DIR] [--port 8080] [--host 127.0.0.1] [--token T] [--web-dir DIR]
//               [--allow-origin URL]...`
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include <pthread.h>
#include <unistd.h>

#include "cli/beside_binary.h"
#include "cli/commands.h"
#include "server/server.h"

namespace optio::cli {

namespace fs = std::filesystem;

namespace {

struct StudioArguments {
    std::string project_dir;
    std::string host = "127.0.0.1";
    int port = 8080;
    std::string token;
    std::string web_dir;
    int threads = 32;
    std::vector<std::string> allowed_origins;
};

int run_studio(const StudioArguments& args) {
    server::ServerOptions options;
    options.host = args.host;
    options.port = args.port;
    options.token = args.token;
    options.threads = args.threads;
    options.allowed_origins = args.allowed_origins;
    options.project_dir =
        args.project_dir.empty() ? find_beside("examples", "usecases") : fs::path(args.project_dir);
    if (options.project_dir.empty()) {
        std::cerr << "optio studio: no project folder given and no examples/ folder found; "
                     "run `optio studio PROJECT_DIR`\n";
        return static_cast<int>(ExitCode::input_error);
    }
    std::error_code error;
    if (fs::exists(options.project_dir, error) && !fs::is_directory(options.project_dir, error)) {
        std::cerr << "optio studio: " << options.project_dir.string() << ": not a folder\n";
        return static_cast<int>(ExitCode::input_error);
    }
    options.web_dir =
        args.web_dir.empty() ? find_beside(fs::path("web") / "dist", "index.html") : fs::path(args.web_dir);

    // Block SIGINT/SIGTERM before any server thread starts, so only the waiter below receives them.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    server::StudioServer studio(options);
    auto bound = studio.bind();
    if (!bound) {
        for (const auto& d : bound.diagnostics()) {
            std::cerr << "optio studio: error: " << d.message << " [" << d.code << "]\n";
            for (const auto& note : d.notes) std::cerr << "  note: " << note << "\n";
        }
        return static_cast<int>(ExitCode::input_error);
    }
    std::cout << "Optio Studio: " << studio.url() << "\n"
              << "  project: " << fs::absolute(options.project_dir).string() << "\n";
    if (options.web_dir.empty()) {
        std::cout << "  web app: not built (run `npm ci && npm run build` in web/); the API works\n";
    } else {
        std::cout << "  web app: " << fs::absolute(options.web_dir).string() << "\n";
    }
    if (!studio.token().empty()) std::cout << "  access token: " << studio.token() << "\n";
    std::cout << "Press Ctrl+C to stop." << std::endl;

    studio.start();
    int received = 0;
    sigwait(&signals, &received);
    std::cout << "Stopping the studio." << std::endl;
    studio.stop();
    return static_cast<int>(ExitCode::ok);
}

}  // namespace

void register_studio_commands(CLI::App& app, Context& context) {
    auto args = std::make_shared<StudioArguments>();
    auto* studio = app.add_subcommand("studio", "Open the web studio: draw use cases in the browser");
    studio->add_option(
        "project", args->project_dir,
        "Project folder (use cases in usecases/, robot profiles in robots/); default: the examples");
    studio->add_option("--port", args->port, "Port to listen on (0: any free port)")
        ->check(CLI::Range(0, 65535))
        ->capture_default_str();
    studio->add_option("--host", args->host, "Address to bind; anything but loopback requires a token")
        ->capture_default_str();
    studio->add_option("--token", args->token,
                       "Access token for the API (generated when bound beyond loopback)");
    studio->add_option("--web-dir", args->web_dir, "The built web app (default: web/dist beside the binary)");
    studio->add_option("--allow-origin", args->allowed_origins,
                       "Let pages of this origin (scheme://host[:port]) change the project and read the API; "
                       "repeatable (default: only the studio's own pages)");
    studio
        ->add_option("--threads", args->threads,
                     "HTTP threads started up front (more start on demand, one per open connection)")
        ->check(CLI::Range(4, 512))
        ->capture_default_str();
    studio->callback([args, &context] { context.set(static_cast<ExitCode>(run_studio(*args))); });
}

}  // namespace optio::cli
