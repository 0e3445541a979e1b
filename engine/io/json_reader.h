// Checked access to parsed JSON that knows where it is: every accessor takes or carries the JSON
// path (`lights[2].cutoff_deg`) so a failure can say where, what was expected and what was found.
//
// Failures throw FieldError, which never leaves engine/io: the loader's public entry points catch
// it and return an input Error. (Threading a Result through every field read would triple the
// loader's length for no gain; the throw/catch boundary is one function.)
#pragma once

#include <glint/scene.h>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glint::json_io {

// ordered_json keeps the file's key order: "the first material" is the first one written, and the
// first error reported is the first one in the file.
using Json = nlohmann::ordered_json;

struct FieldError {
    std::string path; // JSON path; empty for the document as a whole
    std::string what; // "must be in [0, 90] or 180, got 95"
    size_t line = 0;  // > 0 for a syntax error: 1-based line and column of the offending byte
    size_t column = 0;
};

[[noreturn]] void fail(std::string path, std::string what);

// A value as a person would write it: numbers shortest round-trip, strings quoted, containers
// cut to about 60 characters.
std::string describe(const Json& value);
// 5, 0.25, 1e+300: integers without a fraction, others shortest round-trip.
std::string format_number(double value);

std::string key_path(const std::string& parent, std::string_view key); // "a" + "b" -> "a.b"
std::string index_path(const std::string& parent, size_t index);       // "a" + 2 -> "a[2]"

// The candidate closest to `word` by edit distance if it is close enough to be a likely typo,
// else empty.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// An inclusive or exclusive interval for numeric checks; its text goes into the message.
struct Range {
    double lo, hi;
    bool lo_open = false;
    bool hi_open = false;
    bool contains(double v) const;
    std::string text() const; // "must be in (0, 180)"
};

// Typed reads of one value. `path` names the value in messages.
double read_number(const Json& j, const std::string& path, const Range& range);
int read_int(const Json& j, const std::string& path, int lo, int hi);
bool read_bool(const Json& j, const std::string& path);
std::string read_string(const Json& j, const std::string& path);
// [x, y, z] of finite numbers with |component| <= limit.
dvec3 read_vec3(const Json& j, const std::string& path, double limit);
// A colour: [r, g, b] or one number for grey; components in [0, limit].
dvec3 read_color(const Json& j, const std::string& path, double limit);

template <class E>
using EnumTable = std::initializer_list<std::pair<const char*, E>>;

// One of the table's names; otherwise the message lists the allowed ones.
template <class E>
E read_enum(const Json& j, const std::string& path, EnumTable<E> table) {
    std::string s = read_string(j, path);
    std::string allowed;
    for (const auto& [name, value] : table) {
        if (s == name) return value;
        allowed += (allowed.empty() ? "" : "|") + std::string(name);
    }
    fail(path, "expected one of " + allowed + ", got " + describe(j));
}

// Reads the fields of one JSON object by name and remembers which names it was asked about, so
// that finish() can reject every other key as unknown (a typo must not be silently ignored).
// Keys starting with '_' are comments and always allowed.
class ObjectReader {
public:
    // Fails unless `j` is an object. `what` names it in that message ("a light").
    ObjectReader(const Json& j, std::string path, std::string_view what = "an object");

    const std::string& path() const { return path_; }
    std::string path_of(std::string_view key) const { return key_path(path_, key); }

    // Marks `key` as known; the value, or nullptr when absent.
    const Json* get(std::string_view key);
    bool has(std::string_view key) { return get(key) != nullptr; }
    // Marks `key` as known; fails with "missing; <why>" when absent.
    const Json& require(std::string_view key, std::string_view why);
    // Fails if `key` is present: "<why>, got <value>" (a field that belongs to another variant).
    void forbid(std::string_view key, std::string_view why) const;

    // Typed optional fields: nullopt when absent, a failure when present but wrong.
    std::optional<double> number(std::string_view key, const Range& range);
    std::optional<int> integer(std::string_view key, int lo, int hi);
    std::optional<bool> boolean(std::string_view key);
    std::optional<std::string> string(std::string_view key);
    std::optional<dvec3> vec3(std::string_view key, double limit);
    std::optional<dvec3> color(std::string_view key, double limit);
    template <class E>
    std::optional<E> enumeration(std::string_view key, EnumTable<E> table) {
        const Json* v = get(key);
        if (!v) return std::nullopt;
        return read_enum(*v, path_of(key), table);
    }

    // Fails on the first key (in file order) that no accessor asked about, suggesting the
    // closest known one.
    void finish() const;

private:
    const Json& j_;
    std::string path_;
    std::vector<std::string> known_;
};

// Parses `text` as JSON, rejecting duplicate keys (nlohmann would keep the last silently) and
// nesting deeper than `max_depth` (describe() and the destructors recurse). A syntax error fails
// with its line and column computed from nlohmann's byte offset.
Json parse_json(const std::string& text, int max_depth);

} // namespace glint::json_io
