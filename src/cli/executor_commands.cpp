#include "cli/commands.h"

namespace optio::cli {

void register_executor_commands(CLI::App& /*app*/, Context& /*context*/) {}

}  // namespace optio::cli
