// Interns packed states: each distinct state gets a dense id, stored once in
// one flat word array (facts, then the bit patterns of numeric values).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "planner/task.h"

namespace optio::planner::search {

class StateRegistry {
public:
    StateRegistry(std::size_t fact_words, std::size_t values)
        : fact_words_(fact_words), values_(values), width_(fact_words + values) {
        buckets_.assign(1024, EMPTY);
    }

    // Returns (id, inserted).
    std::pair<std::uint32_t, bool> insert(const State& state) {
        pack(state, scratch_);
        const std::uint64_t h = hash(scratch_.data());
        std::size_t mask = buckets_.size() - 1;
        std::size_t i = h & mask;
        while (buckets_[i] != EMPTY) {
            if (std::memcmp(&data_[buckets_[i] * width_], scratch_.data(), width_ * 8) == 0)
                return {buckets_[i], false};
            i = (i + 1) & mask;
        }
        const auto id = static_cast<std::uint32_t>(size_);
        data_.insert(data_.end(), scratch_.begin(), scratch_.end());
        buckets_[i] = id;
        ++size_;
        if (size_ * 2 > buckets_.size()) rehash();
        return {id, true};
    }

    [[nodiscard]] State get(std::uint32_t id) const {
        State s;
        const std::uint64_t* p = &data_[id * width_];
        s.words.assign(p, p + fact_words_);
        s.values.resize(values_);
        if (values_ > 0) std::memcpy(s.values.data(), p + fact_words_, values_ * 8);
        return s;
    }
    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] std::size_t bytes() const { return data_.capacity() * 8 + buckets_.capacity() * 4; }

private:
    static constexpr std::uint32_t EMPTY = 0xffffffffu;

    void pack(const State& s, std::vector<std::uint64_t>& out) const {
        out.resize(width_);
        std::copy(s.words.begin(), s.words.end(), out.begin());
        if (values_ > 0) std::memcpy(out.data() + fact_words_, s.values.data(), values_ * 8);
    }
    [[nodiscard]] std::uint64_t hash(const std::uint64_t* p) const {
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        for (std::size_t i = 0; i < width_; ++i) {
            h ^= p[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdull;
        }
        return h ^ (h >> 33);
    }
    void rehash() {
        std::vector<std::uint32_t> next(buckets_.size() * 2, EMPTY);
        const std::size_t mask = next.size() - 1;
        for (std::size_t id = 0; id < size_; ++id) {
            std::size_t i = hash(&data_[id * width_]) & mask;
            while (next[i] != EMPTY) i = (i + 1) & mask;
            next[i] = static_cast<std::uint32_t>(id);
        }
        buckets_.swap(next);
    }

    std::size_t fact_words_;
    std::size_t values_;
    std::size_t width_;
    std::size_t size_ = 0;
    std::vector<std::uint64_t> data_;
    std::vector<std::uint32_t> buckets_;
    std::vector<std::uint64_t> scratch_;
};

}  // namespace optio::planner::search
