// Result<T>: a value or a user-facing reason why there is none.
//
// Setup and input failures (bad scene file, no suitable device, unreadable image) are values, not
// exceptions, at the public API: the CLI prints Error::message and exits 2 (ErrorKind::input) or 1,
// or, in the commands that compare images, 65 or 70 (docs/diff.md#exit-codes; flag errors: 2 / 64).
// A failing Vulkan call that should never fail is a bug and goes through VK_CHECK instead.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace glint {

enum class ErrorKind {
    input,   // the user's input is wrong: bad file, field, flag (CLI exit 2; 65 or 64 when comparing)
    runtime, // the environment failed: no device, I/O error (CLI exit code 70; 73 for an output)
};

// Where a failure comes from, for a program that reacts to it (retry on another device, report a
// bad asset, ...) rather than only printing the message; vk-bootstrap's error codes in spirit.
enum class ErrorDomain {
    input_file, // a scene, model, image or gallery file is missing, unreadable or malformed
    scene,      // a Scene (loaded or built in code) breaks a rule: validate_scene() (<glint/scene_validation.h>)
    device,     // no usable Vulkan device, or the device cannot do what the scene asks
    vulkan,     // the Vulkan loader, instance or an allocation failed
    io,         // writing an output file failed
};

struct Error {
    ErrorKind kind = ErrorKind::input;
    // Complete sentence for a person: names the file, the JSON path or flag, what was expected.
    std::string message;
    ErrorDomain domain = ErrorDomain::input_file;
};

// Input errors default to the input-file domain and runtime errors to I/O; the device, Vulkan and
// scene-validation paths name theirs.
inline Error input_error(std::string message, ErrorDomain domain = ErrorDomain::input_file) {
    return {ErrorKind::input, std::move(message), domain};
}
inline Error runtime_error(std::string message, ErrorDomain domain = ErrorDomain::io) {
    return {ErrorKind::runtime, std::move(message), domain};
}
// The domain's name, e.g. "scene" (for logs and JSON).
inline const char* to_string(ErrorDomain domain) {
    switch (domain) {
    case ErrorDomain::input_file:
        return "input-file";
    case ErrorDomain::scene:
        return "scene";
    case ErrorDomain::device:
        return "device";
    case ErrorDomain::vulkan:
        return "vulkan";
    case ErrorDomain::io:
        return "io";
    }
    return "?";
}

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : v_(std::move(value)) {}
    Result(Error error) : v_(std::move(error)) {}

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & {
        assert(ok());
        return std::get<0>(v_);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(v_);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(v_));
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const {
        assert(!ok());
        return std::get<1>(v_);
    }

private:
    std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;

} // namespace glint
