// Shares of a limited resource (connections, event streams) counted per
// client (remote address) and in all: acquire() gives a share, or says which
// limit refused it; the share goes back when its last copy is released.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace optio::server {

class ClientQuota {
public:
    ClientQuota(std::size_t per_client, std::size_t total) : per_client_(per_client), total_(total) {}
    ClientQuota(const ClientQuota&) = delete;
    ClientQuota& operator=(const ClientQuota&) = delete;

    enum class Refusal { none, client_full, server_full };
    // A share, or nullptr and why not. The quota must outlive its shares.
    [[nodiscard]] std::shared_ptr<void> acquire(const std::string& client, Refusal& refusal);
    [[nodiscard]] std::size_t taken() const;
    [[nodiscard]] std::size_t per_client() const { return per_client_; }
    [[nodiscard]] std::size_t total() const { return total_; }

private:
    void release(const std::string& client);

    std::size_t per_client_;
    std::size_t total_;
    mutable std::mutex mutex_;
    std::map<std::string, std::size_t> by_client_;
    std::size_t taken_ = 0;
};

}  // namespace optio::server
