// Server-sent events: another tab hears about a save as it happens.
#include <condition_variable>
#include <mutex>

#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class Events : public StudioServerTest {};

TEST_F(Events, ASaveIsAnnouncedToListeningTabs) {
    std::mutex mutex;
    std::condition_variable changed;
    std::string received;
    std::atomic<bool> done{false};
    std::thread listener([&] {
        httplib::Client c("127.0.0.1", port_);
        c.set_read_timeout(20, 0);
        c.Get("/api/events", [&](const char* data, std::size_t length) {
            std::lock_guard lock(mutex);
            received.append(data, length);
            changed.notify_all();
            return !done.load();
        });
    });
    auto wait_for = [&](const std::string& text) {
        std::unique_lock lock(mutex);
        return changed.wait_for(lock, std::chrono::seconds(10),
                                [&] { return received.find(text) != std::string::npos; });
    };
    ASSERT_TRUE(wait_for("event: hello"));

    const std::string revision = body_of(client().Get("/api/usecases/announcer"))["revision"];
    auto saved = client().Put("/api/usecases/announcer", {{"X-Optio-Client", "tab-7"}},
                              json({{"revision", revision}, {"text", "a: 1\n"}}).dump(), "application/json");
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->status, 200);
    EXPECT_TRUE(wait_for("event: saved"));
    EXPECT_TRUE(wait_for("\"client\":\"tab-7\""));
    EXPECT_TRUE(wait_for("\"revision\":\"" + revision_of("a: 1\n") + "\""));

    done = true;
    // Wake the stream one last time so the listener sees `done` and closes.
    post_json("/api/usecases", {{"id", "wake"}, {"text", "a: 2\n"}});
    listener.join();
}

TEST(EventHub, ClosingWakesEverySubscriber) {
    EventHub hub;
    auto subscription = hub.subscribe();
    std::thread closer([&] { hub.close(); });
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(subscription->next(std::chrono::seconds(10)).has_value());
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    closer.join();
    EXPECT_TRUE(subscription->closed());
}

TEST(EventHub, EventsArriveInOrderWithIncreasingIds) {
    EventHub hub;
    auto subscription = hub.subscribe();
    hub.publish("saved", "{\"id\":\"a\"}");
    hub.publish("deleted", "{\"id\":\"b\"}");
    auto first = subscription->next(std::chrono::milliseconds(100));
    auto second = subscription->next(std::chrono::milliseconds(100));
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->type, "saved");
    EXPECT_EQ(second->type, "deleted");
    EXPECT_LT(first->id, second->id);
    EXPECT_EQ(format_sse(*first), "event: saved\nid: 1\ndata: {\"id\":\"a\"}\n\n");
    hub.unsubscribe(subscription);
    EXPECT_EQ(hub.subscriber_count(), 0u);
}

}  // namespace
}  // namespace optio::server::testing
