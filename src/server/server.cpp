#include "server/server.h"

#include <atomic>
#include <chrono>
#include <limits>
#include <optional>
#include <random>
#include <thread>

#include <httplib.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include "server/connections.h"
#include "server/studio_api.h"

namespace optio::server {

namespace {

std::string lower(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

HttpRequest to_request(const httplib::Request& in) {
    HttpRequest out;
    out.method = in.method;
    out.path = in.path;
    out.body = in.body;
    out.remote_address = in.remote_addr;
    for (const auto& [key, value] : in.params) out.query.emplace(key, value);
    for (const auto& [key, value] : in.headers) out.headers.emplace(lower(key), value);
    return out;
}

// cpp-httplib sets SO_REUSEPORT, so a second studio could silently share a port
// with the first. Probe with a plain socket first: it fails if anyone listens.
bool port_is_free(const std::string& host, int port) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE;
    addrinfo* found = nullptr;
    if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return false;
    bool available = false;
    for (addrinfo* a = found; a != nullptr && !available; a = a->ai_next) {
        const int fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
        if (fd < 0) continue;
        const int yes = 1;
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);  // TIME_WAIT is fine
        available = ::bind(fd, a->ai_addr, a->ai_addrlen) == 0;
        ::close(fd);
    }
    ::freeaddrinfo(found);
    return available;
}

}  // namespace

bool is_loopback_host(const std::string& host) {
    return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

std::string generate_token() {
    std::random_device device;
    std::string token;
    const char* digits = "0123456789abcdef";
    for (int i = 0; i < 32; ++i) token += digits[device() % 16];
    return token;
}

namespace {

// The length a request's headers announce: 0 for none, nullopt when unreadable.
std::optional<std::size_t> announced_length(const httplib::Request& request) {
    if (request.has_header("Transfer-Encoding")) return std::numeric_limits<std::size_t>::max();
    const std::string length = request.get_header_value("Content-Length");
    if (length.empty()) return 0;
    if (length.size() > 18 || length.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    return static_cast<std::size_t>(std::stoull(length));
}

bool reads_body(const std::string& method) {
    return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

}  // namespace

struct StudioServer::Impl {
    ServerOptions options;
    std::unique_ptr<StudioApi> api;
    std::unique_ptr<GuardedServer> http;
    std::thread thread;
    int port = 0;
    std::atomic<bool> stopping{false};

    // Runs once the request line and headers are read, before cpp-httplib reads
    // any body: requests without one are answered here, and so is every
    // request refused on its headers alone (its body is dropped, see
    // drop_body, and never parsed). The rest go to the handlers below.
    httplib::Server::HandlerResponse screen(const httplib::Request& request, httplib::Response& response) {
        GuardedServer::headers_read();
        const auto length = announced_length(request);
        if (!length) {
            GuardedServer::close_after_answer();
            send(error_json(400, "studio.bad-length", "Content-Length is not a number of bytes"), response);
            return httplib::Server::HandlerResponse::Handled;
        }
        const HttpRequest head = to_request(request);
        if (*length == 0 || !reads_body(request.method)) {
            drop_body(*length);
            send(api->handle(head), response);
            return httplib::Server::HandlerResponse::Handled;
        }
        if (auto refused = api->screen(head)) {
            drop_body(*length);
            send(std::move(*refused), response);
            return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
    }

    // A body that will not be used: read and dropped up to twice the largest
    // accepted, so the client hears the answer; larger, it is left unread and
    // the connection closed after the answer.
    static void drop_body(std::size_t length) {
        constexpr std::size_t DROPPED_AT_MOST = 16 * 1024 * 1024;
        if (length == 0) return;
        if (length > DROPPED_AT_MOST || !GuardedServer::skip_body(length))
            GuardedServer::close_after_answer();
    }

    static HttpResponse error_json(int status, const std::string& code, const std::string& message) {
        HttpResponse out;
        out.status = status;
        out.body = R"({"error":{"code":")" + code + R"(","message":")" + message + R"("}})";
        return out;
    }

    void send(HttpResponse out, httplib::Response& response) {
        response.status = out.status;
        for (const auto& [key, value] : out.headers) response.set_header(key, value);
        if (out.chunks) {
            stream_chunks(response, std::move(out.chunks), std::move(out.stream_slot), out.content_type);
            return;
        }
        if (out.event_stream) {
            stream_events(response, std::move(out.stream_slot));
            return;
        }
        if (out.body.empty()) {
            if (!out.content_type.empty()) response.set_content("", out.content_type);
            return;
        }
        // A content provider with a known length is never compressed by
        // cpp-httplib, so static files are not brotli-compressed on each request.
        auto body = std::make_shared<std::string>(std::move(out.body));
        response.set_content_provider(
            body->size(), out.content_type,
            [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                sink.write(body->data() + offset, length);
                return true;
            });
    }

    // A run's events: each chunk as soon as the source has it; a keep-alive
    // comment after 15 s of silence; the server's shutdown ends it within 250 ms.
    void stream_chunks(httplib::Response& response, std::shared_ptr<ChunkSource> source,
                       std::shared_ptr<void> slot, const std::string& content_type) {
        response.set_header("Cache-Control", "no-cache");
        response.set_header("X-Accel-Buffering", "no");
        response.set_chunked_content_provider(
            content_type.empty() ? std::string("text/event-stream") : content_type,
            [this, source, silent = std::chrono::milliseconds(0)](std::size_t,
                                                                  httplib::DataSink& sink) mutable {
                constexpr std::chrono::milliseconds TICK{250};
                constexpr std::chrono::milliseconds KEEP_ALIVE{15'000};
                while (!stopping) {
                    auto chunk = source->next(TICK);
                    if (!chunk) {
                        sink.done();
                        return true;
                    }
                    if (chunk->empty()) {
                        silent += TICK;
                        if (silent < KEEP_ALIVE) continue;
                        *chunk = ": keep-alive\n\n";
                    }
                    silent = std::chrono::milliseconds(0);
                    return sink.write(chunk->data(), chunk->size());
                }
                return false;
            },
            // The slot (the client's share of the stream limits) goes with the stream.
            [source, slot = std::move(slot)](bool) {});
    }

    void stream_events(httplib::Response& response, std::shared_ptr<void> slot) {
        auto subscription = api->events().subscribe();
        response.set_header("Cache-Control", "no-cache");
        response.set_header("X-Accel-Buffering", "no");
        response.set_chunked_content_provider(
            "text/event-stream",
            [this, subscription, first = true](std::size_t, httplib::DataSink& sink) mutable {
                if (first) {
                    first = false;
                    const std::string hello = "retry: 2000\nevent: hello\ndata: {}\n\n";
                    return sink.write(hello.data(), hello.size());
                }
                if (stopping || subscription->closed()) return false;
                auto event = subscription->next(std::chrono::seconds(15));
                if (stopping || subscription->closed()) return false;
                const std::string chunk = event ? format_sse(*event) : std::string(": keep-alive\n\n");
                return sink.write(chunk.data(), chunk.size());
            },
            // The slot (the client's share of the stream limits) goes with the stream.
            [this, subscription, slot = std::move(slot)](bool) { api->events().unsubscribe(subscription); });
    }
};

StudioServer::StudioServer(ServerOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->options = std::move(options);
    if (!is_loopback_host(impl_->options.host) && impl_->options.token.empty()) {
        impl_->options.token = generate_token();
    }
}

StudioServer::~StudioServer() {
    stop();
}

Result<int> StudioServer::bind() {
    auto& o = impl_->options;
    ApiOptions api_options;
    api_options.project_dir = o.project_dir;
    api_options.web_dir = o.web_dir;
    api_options.token = o.token;
    for (const auto& origin : o.allowed_origins) {
        const auto normal = normalise_origin(origin);
        if (!normal) {
            Diagnostic d;
            d.code = "studio.bad-origin";
            d.message = "--allow-origin '" + origin +
                        "': expected scheme://host[:port], such as http://localhost:5173";
            return d;
        }
        api_options.allowed_origins.push_back(*normal);
    }
    api_options.max_streams_per_client = static_cast<std::size_t>(std::max(1, o.max_streams_per_client));
    api_options.max_streams = static_cast<std::size_t>(std::max(1, o.max_streams));
    api_options.mounted = o.mounted;
    try {
        impl_->api = std::make_unique<StudioApi>(api_options);
    } catch (const std::exception& error) {
        Diagnostic d;
        d.code = "studio.bad-project";
        d.span.file = o.project_dir.string();
        d.message = error.what();
        return d;
    }
    ConnectionLimits limits;
    limits.per_client = static_cast<std::size_t>(std::max(1, o.max_connections_per_client));
    limits.total = static_cast<std::size_t>(std::max(1, o.max_connections));
    limits.header_timeout = std::chrono::seconds(std::max(1, o.header_timeout_seconds));
    limits.body_timeout = std::chrono::seconds(std::max(1, o.body_timeout_seconds));
    limits.keep_alive_timeout = std::chrono::seconds(std::max(1, o.keep_alive_timeout_seconds));
    impl_->http = std::make_unique<GuardedServer>(limits);
    auto& http = *impl_->http;
    const auto ready = static_cast<std::size_t>(std::max(4, o.threads));
    // Refusals beyond the connection cap need a thread too, briefly: a few more than the cap.
    const std::size_t most = limits.total + 16;
    http.new_task_queue = [ready, most] { return new ConnectionThreads(ready, most); };
    http.set_payload_max_length(8 * 1024 * 1024);
    // Headers and body go out in separate writes: without this, Nagle plus delayed ACK adds ~40 ms.
    http.set_tcp_nodelay(true);
    http.set_keep_alive_max_count(1000);
    http.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
        return impl_->screen(request, response);
    });
    // Requests with a body, read by cpp-httplib after screen() let them through.
    auto handler = [this](const httplib::Request& request, httplib::Response& response) {
        impl_->send(impl_->api->handle(to_request(request)), response);
    };
    const std::string any = R"(/.*)";
    http.Post(any, handler);
    http.Put(any, handler);
    http.Delete(any, handler);
    http.Patch(any, handler);
    http.set_exception_handler([](const httplib::Request&, httplib::Response& response, std::exception_ptr) {
        response.status = 500;
        response.set_content(R"({"error":{"code":"studio.internal-error","message":"internal error"}})",
                             "application/json; charset=utf-8");
    });
    http.set_error_handler([](const httplib::Request&, httplib::Response& response) {
        if (!response.body.empty() || response.content_length_ > 0 || response.content_provider_) return;
        std::string code = "studio.bad-request";
        std::string message = "malformed HTTP request";
        if (GuardedServer::request_timed_out()) {
            response.status = 408;
            code = "studio.request-timeout";
            message = "the request's headers or body did not arrive in time";
        } else if (response.status == 413) {
            code = "studio.too-large";
            message = "request body larger than 8 MiB";
        } else if (response.status == 414) {
            code = "studio.uri-too-long";
            message = "request target too long";
        }
        response.set_content(R"({"error":{"code":")" + code + R"(","message":")" + message + R"("}})",
                             "application/json; charset=utf-8");
    });
    int port = 0;
    if (o.port < 0 || o.port > 65535) {
        Diagnostic d;
        d.code = "studio.bad-port";
        d.message = "port " + std::to_string(o.port) + " is not between 0 and 65535";
        return d;
    }
    if (o.port == 0) {
        port = http.bind_to_any_port(o.host);
    } else {
        port = port_is_free(o.host, o.port) && http.bind_to_port(o.host, o.port) ? o.port : -1;
    }
    if (port <= 0) {
        Diagnostic d;
        d.code = "studio.cannot-bind";
        d.message = "cannot listen on " + o.host + ":" + std::to_string(o.port) +
                    " (port in use or address not available)";
        d.notes.push_back("choose another port with --port, or --port 0 for any free port");
        return d;
    }
    http.raise_backlog(SOMAXCONN);
    impl_->port = port;
    return port;
}

void StudioServer::run() {
    impl_->http->listen_after_bind();
}

void StudioServer::start() {
    impl_->thread = std::thread([this] { impl_->http->listen_after_bind(); });
    // listen_after_bind() sets is_running() before it accepts; wait for it with a deadline.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!impl_->http->is_running() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::yield();
}

void StudioServer::stop() {
    if (!impl_) return;
    impl_->stopping = true;
    if (impl_->api) impl_->api->events().close();
    if (impl_->http && impl_->http->is_running()) impl_->http->stop();
    if (impl_->thread.joinable()) impl_->thread.join();
}

void StudioServer::publish(const std::string& type, const std::string& data) {
    if (impl_->api) impl_->api->events().publish(type, data);
}

std::size_t StudioServer::open_streams() const {
    return impl_->api ? impl_->api->streams().taken() : 0;
}

int StudioServer::port() const {
    return impl_->port;
}

const std::string& StudioServer::token() const {
    return impl_->options.token;
}

std::string StudioServer::url() const {
    const auto& host = impl_->options.host;
    const std::string shown = host == "0.0.0.0"                     ? "127.0.0.1"
                              : host.find(':') != std::string::npos ? "[" + host + "]"
                                                                    : host;
    std::string url = "http://" + shown + ":" + std::to_string(impl_->port) + "/";
    if (!impl_->options.token.empty()) url += "?token=" + impl_->options.token;
    return url;
}

}  // namespace optio::server
