#include "server/client_quota.h"

namespace optio::server {

std::shared_ptr<void> ClientQuota::acquire(const std::string& client, Refusal& refusal) {
    std::lock_guard lock(mutex_);
    auto it = by_client_.find(client);
    const std::size_t mine = it == by_client_.end() ? 0 : it->second;
    refusal = mine >= per_client_ ? Refusal::client_full
              : taken_ >= total_  ? Refusal::server_full
                                  : Refusal::none;
    if (refusal != Refusal::none) return nullptr;
    ++by_client_[client];
    ++taken_;
    // The share holds no data: its deleter gives it back.
    return std::shared_ptr<void>(static_cast<void*>(this), [this, client](void*) { release(client); });
}

void ClientQuota::release(const std::string& client) {
    std::lock_guard lock(mutex_);
    --taken_;
    auto it = by_client_.find(client);
    if (it != by_client_.end() && --it->second == 0) by_client_.erase(it);
}

std::size_t ClientQuota::taken() const {
    std::lock_guard lock(mutex_);
    return taken_;
}

}  // namespace optio::server
