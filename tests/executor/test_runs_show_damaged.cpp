// `optio runs show --json` on a run history whose stored event is not JSON
// (a damaged or hand-edited file): the event is shown as its text with the
// reason, and the command succeeds; it used to end with an uncaught
// nlohmann parse_error (an internal error, exit 3).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include "executor/run_history.h"
#include "run_command.h"

namespace fs = std::filesystem;
using namespace optio::executor;

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";

}  // namespace

TEST(RunsShowDamaged, AnUnreadableStoredEventIsShownNotFatal) {
    const fs::path path =
        fs::temp_directory_path() / ("optio-damaged-" + std::to_string(::getpid()) + ".sqlite");
    fs::remove(path);
    {
        auto history = RunHistory::open(path.string());
        ASSERT_TRUE(history.ok());
        const auto id = (*history)->begin(RunRecord{});
        RunEvent event;
        event.sequence = 1;
        (*history)->record(id, event);
    }
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "UPDATE events SET data = '{\"seq\":1e999'", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);

    const auto child =
        optio::testing::run_command(OPTIO + " runs show 1 --json --history " + path.string() + " 2>&1");
    const std::string& output = child.output;
    EXPECT_EQ(child.exit_code, 0) << output;
    EXPECT_NE(output.find("\"unreadable\": \"not valid JSON in the run history\""), std::string::npos)
        << output;
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
}
