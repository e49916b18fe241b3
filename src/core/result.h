// Result<T>: what a module boundary returns. Holds a value unless an error was
// diagnosed; warnings and infos travel alongside a value.
#pragma once

#include <optional>
#include <stdexcept>
#include <utility>

#include "core/diagnostic.h"

namespace optio {

template <class T>
class Result {
public:
    Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor): ergonomic returns
    Result(T value, DiagnosticList diagnostics)
        : value_(std::move(value)), diagnostics_(std::move(diagnostics)) {}
    Result(DiagnosticList diagnostics) : diagnostics_(std::move(diagnostics)) {}  // NOLINT
    Result(Diagnostic diagnostic) { diagnostics_.add(std::move(diagnostic)); }    // NOLINT

    [[nodiscard]] bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }

    [[nodiscard]] T& value() & {
        if (!value_) throw std::logic_error("Result has no value: " + first_message());
        return *value_;
    }
    [[nodiscard]] const T& value() const& {
        if (!value_) throw std::logic_error("Result has no value: " + first_message());
        return *value_;
    }
    [[nodiscard]] T&& value() && {
        if (!value_) throw std::logic_error("Result has no value: " + first_message());
        return std::move(*value_);
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    [[nodiscard]] const DiagnosticList& diagnostics() const { return diagnostics_; }
    [[nodiscard]] DiagnosticList& diagnostics() { return diagnostics_; }

private:
    [[nodiscard]] std::string first_message() const {
        return diagnostics_.empty() ? std::string("(no diagnostic)") : diagnostics_.items().front().message;
    }
    std::optional<T> value_;
    DiagnosticList diagnostics_;
};

}  // namespace optio
