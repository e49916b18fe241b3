#include "cli/commands.h"

namespace optio::cli {

void register_usecase_commands(CLI::App& /*app*/, Context& /*context*/) {}

}  // namespace optio::cli
