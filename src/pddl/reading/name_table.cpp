#include "pddl/reading/name_table.h"

#include <cstring>

#include "pddl/reading/memory.h"

namespace optio::pddl::reading {

namespace {

constexpr std::uint64_t HIGH_BITS = 0x8080808080808080ull;

// ASCII 'A'..'Z' -> 'a'..'z' in each byte of a word; other bytes (any value) unchanged.
std::uint64_t fold(std::uint64_t w) {
    const std::uint64_t low7 = w & ~HIGH_BITS;  // no carry between bytes in the sums below
    const std::uint64_t at_least_a = low7 + 0x3f3f3f3f3f3f3f3full;  // high bit: byte >= 'A'
    const std::uint64_t above_z = low7 + 0x2525252525252525ull;     // high bit: byte > 'Z'
    const std::uint64_t upper = at_least_a & ~above_z & ~w & HIGH_BITS;
    return w | (upper >> 2);
}

// Word `i` (8 bytes) of `s`, zero-padded past the end.
std::uint64_t word(std::string_view s, std::size_t i) {
    std::uint64_t w = 0;
    const std::size_t at = i * 8;
    if (s.size() - at >= 8) {
        std::memcpy(&w, s.data() + at, 8);  // a fixed size compiles to one load
        return w;
    }
    for (std::size_t b = 0; at + b < s.size(); ++b)
        w |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + b])) << (8 * b);
    return w;
}

std::size_t word_count(std::size_t length) {
    return (length + 7) / 8;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t w) {
    h = (h ^ w) * 0x9e3779b97f4a7c15ull;
    return h ^ (h >> 29);
}

std::uint64_t finish(std::uint64_t h) {
    h ^= h >> 32;
    h *= 0xd6e8feb86659fd93ull;
    return h ^ (h >> 32);
}

// The folded hash of `name`; `first` receives its first two folded words (zero-padded).
std::uint64_t hash_of(std::string_view name, std::uint64_t (&first)[2]) {
    std::uint64_t h = 0x243f6a8885a308d3ull ^ name.size();
    const std::size_t words = word_count(name.size());
    first[0] = first[1] = 0;
    for (std::size_t i = 0; i < words; ++i) {
        const std::uint64_t w = fold(word(name, i));
        if (i < 2) first[i] = w;
        h = mix(h, w);
    }
    return finish(h);
}

}  // namespace

bool NameTable::same_key(const Slot& slot, std::string_view name) const {
    const char* key = keys_.data() + slot.words[0];
    for (std::size_t i = 0, n = word_count(name.size()); i < n; ++i) {
        std::uint64_t stored = 0;
        std::memcpy(&stored, key + i * 8, 8);
        if (stored != fold(word(name, i))) return false;
    }
    return true;
}

std::optional<std::uint32_t> NameTable::find(std::string_view name) const {
    if (size_ == 0) return std::nullopt;
    std::uint64_t first[2];
    const std::uint64_t hash = hash_of(name, first);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
        const Slot& slot = slots_[i];
        if (slot.id == EMPTY) return std::nullopt;
        if (slot.hash != hash || slot.length != name.size()) continue;
        if (name.size() <= INLINE ? slot.words[0] == first[0] && slot.words[1] == first[1]
                                  : same_key(slot, name))
            return slot.id;
    }
}

void NameTable::prefetch(std::string_view name) const {
    if (slots_.empty()) return;
    std::uint64_t first[2];
    __builtin_prefetch(&slots_[hash_of(name, first) & (slots_.size() - 1)]);
}

std::pair<std::uint32_t, bool> NameTable::emplace(std::string_view name, std::uint32_t id) {
    if (slots_.empty() || (size_ + 1) * 4 > slots_.size() * 3) grow(slots_.empty() ? 16 : slots_.size() * 2);
    std::uint64_t first[2];
    const std::uint64_t hash = hash_of(name, first);
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = hash & mask;
    for (;; i = (i + 1) & mask) {
        const Slot& slot = slots_[i];
        if (slot.id == EMPTY) break;
        if (slot.hash != hash || slot.length != name.size()) continue;
        if (name.size() <= INLINE ? slot.words[0] == first[0] && slot.words[1] == first[1]
                                  : same_key(slot, name))
            return {slot.id, false};
    }
    Slot& slot = slots_[i];
    slot.hash = hash;
    slot.length = static_cast<std::uint32_t>(name.size());
    slot.id = id;
    if (name.size() <= INLINE) {
        slot.words[0] = first[0];
        slot.words[1] = first[1];
    } else {
        slot.words[0] = keys_.size();
        for (std::size_t w = 0, n = word_count(name.size()); w < n; ++w) {
            const std::uint64_t folded = fold(word(name, w));
            keys_.append(reinterpret_cast<const char*>(&folded), 8);
        }
    }
    ++size_;
    return {id, true};
}

void NameTable::reserve(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity * 3 < count * 4) capacity *= 2;
    if (capacity > slots_.size()) grow(capacity);
}

void NameTable::clear() {
    slots_.clear();
    keys_.clear();
    size_ = 0;
}

void NameTable::grow(std::size_t capacity) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.reserve(capacity);
    prepare_for_writing(slots_.data(), capacity * sizeof(Slot));
    slots_.resize(capacity);
    const std::size_t mask = capacity - 1;
    for (const Slot& slot : old) {
        if (slot.id == EMPTY) continue;
        std::size_t i = slot.hash & mask;
        while (slots_[i].id != EMPTY) i = (i + 1) & mask;
        slots_[i] = slot;
    }
}

}  // namespace optio::pddl::reading
