// NameTable: the reader's index from a declared name to its id (type,
// predicate, function, object), case-insensitive like PDDL itself.
//
// Flat open addressing with linear probing: one 32-byte slot per name holding
// the full 64-bit hash, the length, the id and the folded key itself when it
// has at most 16 bytes (longer keys live in one character arena). A lookup of
// a typical name touches one slot: no node per name, no std::string per key,
// no modulo by a prime. Hashing and comparing fold ASCII upper case 8 bytes
// at a time, so a lookup needs no lower-cased copy of the token.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace optio::pddl::reading {

class NameTable {
public:
    // The id stored for `name` (compared case-insensitively), if any.
    [[nodiscard]] std::optional<std::uint32_t> find(std::string_view name) const;
    [[nodiscard]] bool contains(std::string_view name) const { return find(name).has_value(); }
    // Starts loading the slot of `name` into the cache, so a find() shortly after does not wait
    // for memory (the reader calls it for the next token while it resolves the current one).
    void prefetch(std::string_view name) const;
    // Stores `name` -> `id` unless the name is present; returns the id stored for the name and
    // whether it was inserted.
    std::pair<std::uint32_t, bool> emplace(std::string_view name, std::uint32_t id);
    // Room for `count` names without growing.
    void reserve(std::size_t count);
    void clear();
    [[nodiscard]] std::size_t size() const { return size_; }

private:
    static constexpr std::size_t INLINE = 16;
    struct Slot {
        std::uint64_t hash = 0;
        std::uint32_t length = 0;
        std::uint32_t id = EMPTY;
        // Folded key, zero-padded, when length <= INLINE; else words[0] is its offset in keys_.
        std::uint64_t words[2] = {0, 0};
    };
    static constexpr std::uint32_t EMPTY = 0xffffffffu;

    [[nodiscard]] bool same_key(const Slot& slot, std::string_view name) const;
    void grow(std::size_t capacity);

    std::vector<Slot> slots_;  // power-of-two size, or empty
    std::string keys_;         // folded long keys, each zero-padded to whole 8-byte words
    std::size_t size_ = 0;
};

}  // namespace optio::pddl::reading
