// Strong integer identifiers: a PredicateId cannot be passed where an ObjectId is expected.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace optio {

template <class Tag>
class StrongId {
public:
    using ValueType = std::uint32_t;
    static constexpr ValueType INVALID = std::numeric_limits<ValueType>::max();

    constexpr StrongId() = default;
    constexpr explicit StrongId(ValueType value) : value_(value) {}
    constexpr explicit StrongId(std::size_t value) : value_(static_cast<ValueType>(value)) {}
    constexpr explicit StrongId(int value) : value_(static_cast<ValueType>(value)) {}

    [[nodiscard]] constexpr ValueType value() const { return value_; }
    [[nodiscard]] constexpr std::size_t index() const { return value_; }
    [[nodiscard]] constexpr bool valid() const { return value_ != INVALID; }

    constexpr auto operator<=>(const StrongId&) const = default;

private:
    ValueType value_ = INVALID;
};

}  // namespace optio

template <class Tag>
struct std::hash<optio::StrongId<Tag>> {
    std::size_t operator()(const optio::StrongId<Tag>& id) const noexcept {
        return std::hash<std::uint32_t>{}(id.value());
    }
};
