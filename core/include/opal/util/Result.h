#pragma once
// Errors are values in Opal: every fallible operation returns Result<T>, whose message names what
// failed ("molar.stl: truncated: the header announces 120000 triangles (6000084 bytes) but the
// file has 4096 bytes"). Nothing throws across a plugin boundary.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace opal {

struct Error {
    std::string message;
};

template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}
    // The value made in place from `args`: for a type whose moves copy (OpenMesh's meshes have
    // none), the one copy instead of two. (Returned by name from every return of a function, it
    // is then not copied again.)
    template <typename... Args>
    explicit Result(std::in_place_t, Args&&... args) : state_(std::in_place_index<0>, std::forward<Args>(args)...) {}

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<T>(state_); }
    const T& value() const& { assert(ok()); return std::get<T>(state_); }
    T&& value() && { assert(ok()); return std::get<T>(std::move(state_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }

    const std::string& error() const { assert(!ok()); return std::get<Error>(state_).message; }

private:
    std::variant<T, Error> state_;
};

// Result<void>: success or an error message.
class [[nodiscard]] Status {
public:
    Status() = default;
    Status(Error error) : error_(std::move(error.message)), failed_(true) {}
    static Status success() { return {}; }

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const std::string& error() const { return error_; }

private:
    std::string error_;
    bool failed_ = false;
};

inline Error makeError(std::string message) { return Error{std::move(message)}; }

}  // namespace opal
