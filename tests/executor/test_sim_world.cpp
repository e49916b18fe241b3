// The simulated world `optio run --robot sim` builds when a scenario does not
// give one: the use case's objects by type, and the literals its rules send.
#include <gtest/gtest.h>

#include "executor/mission_loader.h"
#include "executor/sim_world.h"

using namespace optio;
using namespace optio::executor;

TEST(SimWorld, PlacesAndPatientsComeFromTheUseCase) {
    auto loaded = load_mission(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml");
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics());
    const auto world = default_sim_world(loaded->mission);
    ASSERT_EQ(world.count("point"), 1u);
    EXPECT_EQ(world.at("point"), (std::set<std::string>{"charging_base", "hall_announce", "hall_tv", "hall_call"}));
    ASSERT_EQ(world.count("patient"), 1u);
    EXPECT_EQ(world.at("patient"), std::set<std::string>{"patient01"});
    // Text and speech parameters are named after no type: anything goes.
    EXPECT_EQ(world.count("text"), 0u);
    EXPECT_EQ(world.count("speech"), 0u);
}
