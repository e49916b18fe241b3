// The studio over real sockets under abuse: requests httplib::Client will not
// send (no Host, no Content-Length), many event streams and half-sent requests
// at once, and the per-client limits that keep one client from starving others.
#include <chrono>
#include <iostream>
#include <vector>

#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class Connections : public StudioServerTest {
protected:
    std::string status_line(const std::string& response) { return response.substr(0, response.find("\r\n")); }
    std::string body(const std::string& response) {
        const auto end = response.find("\r\n\r\n");
        return end == std::string::npos ? std::string() : response.substr(end + 4);
    }
};

TEST_F(Connections, ARequestWithoutHostIsRefused) {
    RawConnection c(port_);
    ASSERT_TRUE(c.send("GET /api/info HTTP/1.1\r\n\r\n"));
    const std::string response = c.receive("}}");
    EXPECT_EQ(status_line(response), "HTTP/1.1 400 Bad Request");
    EXPECT_NE(response.find("studio.missing-host"), std::string::npos) << response;
}

TEST_F(Connections, AWriteWithoutContentLengthIsAnsweredAtOnce) {
    RawConnection c(port_);
    // No length and the connection left open: the server must not wait for the end of the body.
    ASSERT_TRUE(
        c.send("POST /api/usecases HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n\r\n"
               "{\"id\": \"sneaky\"}"));
    const std::string response = c.receive("}}", 3000);
    EXPECT_EQ(status_line(response), "HTTP/1.1 411 Length Required") << response;
    EXPECT_EQ(json::parse(body(response))["error"]["code"], "studio.length-required");
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "sneaky.yaml"));
}

TEST_F(Connections, ADeleteWithoutBodyOrLengthIsAnsweredAtOnce) {
    RawConnection c(port_);
    ASSERT_TRUE(c.send("DELETE /api/usecases/announcer HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    const std::string response = c.receive("}", 3000);
    EXPECT_EQ(status_line(response), "HTTP/1.1 200 OK") << response;
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "announcer.yaml"));
}

TEST_F(Connections, MultipartIs415WithAMessage) {
    httplib::MultipartFormDataItems items = {{"id", "sneaky", "", ""}};
    auto result = client().Post("/api/usecases", items);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 415);
    EXPECT_NE(body_of(result)["error"]["message"].get<std::string>().find("multipart"), std::string::npos)
        << result->body;
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "sneaky.yaml"));
    // The unread body did not turn into a next request: the connection was closed, the next one works.
    auto after = client().Get("/api/info");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->status, 200);
}

TEST_F(Connections, DeleteOnInfoIs405WithAllow) {
    auto result = client().Delete("/api/info");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 405);
    EXPECT_EQ(result->get_header_value("Allow"), "GET, HEAD, OPTIONS");
    auto options = client().Options("/api/usecases");
    ASSERT_TRUE(options);
    EXPECT_EQ(options->status, 204);
    EXPECT_EQ(options->get_header_value("Allow"), "GET, HEAD, POST, OPTIONS");
}

TEST_F(Connections, AClientBeyondItsStreamsGets429) {
    std::vector<std::unique_ptr<RawConnection>> streams;
    for (int i = 0; i < 16; ++i) {
        streams.push_back(std::make_unique<RawConnection>(port_, "127.0.0.5"));
        ASSERT_TRUE(streams.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
        ASSERT_NE(streams.back()->receive("event: hello").find("event: hello"), std::string::npos) << i;
    }
    RawConnection extra(port_, "127.0.0.5");
    ASSERT_TRUE(extra.send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    const std::string response = extra.receive("}}");
    EXPECT_EQ(status_line(response), "HTTP/1.1 429 Too Many Requests") << response;
    EXPECT_EQ(json::parse(body(response))["error"]["code"], "studio.too-many-streams");
    EXPECT_EQ(server_->open_streams(), 16u);
}

// 100 event streams (from ten addresses) and 100 half-sent requests (from four
// more) are open; a request from another client is still answered.
TEST_F(Connections, StreamsAndSlowClientsDoNotStarveOthers) {
    std::vector<std::unique_ptr<RawConnection>> streams;
    std::vector<std::unique_ptr<RawConnection>> slow;
    int opened = 0;
    int refused = 0;
    for (int i = 0; i < 100; ++i) {
        streams.push_back(std::make_unique<RawConnection>(port_, "127.0.1." + std::to_string(1 + i % 10)));
        ASSERT_TRUE(streams.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    }
    for (auto& stream : streams) {
        const std::string got = stream->receive("\r\n\r\n");
        if (got.find("200 OK") != std::string::npos) ++opened;
        if (got.find("503 Service Unavailable") != std::string::npos) ++refused;
    }
    EXPECT_EQ(opened, 64);  // the global cap on streams
    EXPECT_EQ(refused, 36);
    for (int i = 0; i < 100; ++i) {
        slow.push_back(std::make_unique<RawConnection>(port_, "127.0.2." + std::to_string(1 + i % 4)));
        ASSERT_TRUE(slow.back()->send("POST /api/usecases HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Le"));
    }
    // The slow clients' requests must have reached the server before timing another one.
    for (auto& s : slow) ASSERT_TRUE(s->connected());
    auto c = client();
    c.set_connection_timeout(2, 0);
    c.set_read_timeout(2, 0);  // a safety bound, not a measurement
    const auto start = std::chrono::steady_clock::now();
    auto info = c.Get("/api/info");
    const auto took = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->status, 200);
    std::cout << "[ latency  ] /api/info beside 64 open streams and 100 half-sent requests: " << took.count()
              << " ms\n";
}

class TightLimits : public Connections {
protected:
    ServerOptions options() override {
        auto o = StudioServerTest::options();
        o.max_connections_per_client = 4;
        o.header_timeout_seconds = 1;
        o.body_timeout_seconds = 1;
        return o;
    }
};

TEST_F(TightLimits, AClientBeyondItsConnectionsGets429AndOthersAreServed) {
    std::vector<std::unique_ptr<RawConnection>> held;
    for (int i = 0; i < 4; ++i) {
        held.push_back(std::make_unique<RawConnection>(port_, "127.0.0.6"));
        ASSERT_TRUE(held.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
        ASSERT_NE(held.back()->receive("event: hello").find("event: hello"), std::string::npos);
    }
    RawConnection extra(port_, "127.0.0.6");
    ASSERT_TRUE(extra.send("GET /api/info HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    const std::string response = extra.receive("}}");
    EXPECT_EQ(status_line(response), "HTTP/1.1 429 Too Many Requests") << response;
    EXPECT_EQ(json::parse(body(response))["error"]["code"], "studio.too-many-connections");
    auto info = client().Get("/api/info");
    ASSERT_TRUE(info);
    EXPECT_EQ(info->status, 200);
}

TEST_F(TightLimits, HalfSentHeadersAreCutOffAtTheirDeadline) {
    RawConnection slow(port_, "127.0.0.7");
    ASSERT_TRUE(slow.send("GET /api/info HTTP/1.1\r\nHost: 127.0.0.1\r\n"));
    // Trickle a header line now and then: each read is quick, the whole is not.
    std::string got;
    for (int i = 0; i < 3 && got.empty(); ++i) {
        ASSERT_TRUE(slow.send("X-Slow: " + std::to_string(i) + "\r\n"));
        got += slow.receive("never", 400);
    }
    // Answered 408 at the 1 s deadline and closed, long before this 10 s safety bound.
    const auto start = std::chrono::steady_clock::now();
    got += slow.receive("never", 10000);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(9));
    EXPECT_EQ(status_line(got), "HTTP/1.1 408 Request Timeout") << got;
    EXPECT_EQ(json::parse(body(got))["error"]["code"], "studio.request-timeout");
}

TEST_F(TightLimits, AHalfSentBodyIsCutOffAtItsDeadline) {
    RawConnection slow(port_, "127.0.0.8");
    ASSERT_TRUE(
        slow.send("PUT /api/usecases/announcer HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                  "Content-Type: application/json\r\nContent-Length: 100\r\n\r\n{\"revision\": "));
    const std::string got = slow.receive("never", 10000);  // the body deadline is 1 s here
    EXPECT_EQ(status_line(got), "HTTP/1.1 408 Request Timeout") << got;
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), "name: announcer\nrobot: clarc\n");
}

}  // namespace
}  // namespace optio::server::testing
