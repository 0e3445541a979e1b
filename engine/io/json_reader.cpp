#include "io/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace glint::json_io {

void fail(std::string path, std::string what) { throw FieldError{std::move(path), std::move(what)}; }

std::string format_number(double value) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (value == std::floor(value) && std::fabs(value) < 1e15) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f", value);
        return buf;
    }
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string describe(const Json& value) {
    if (value.is_number_float()) return format_number(value.get<double>());
    constexpr size_t max_chars = 60;
    std::string s = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (s.size() > max_chars) s = s.substr(0, max_chars - 3) + "...";
    return s;
}

std::string key_path(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, size_t index) { return parent + "[" + std::to_string(index) + "]"; }

namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

// Edit distance with adjacent transpositions counted as one edit (optimal string alignment), so
// "bleu" is one edit from "blue"; case-insensitive. The words are field names: quadratic is fine.
size_t edit_distance(std::string_view a, std::string_view b) {
    const size_t w = b.size() + 1;
    std::vector<size_t> d((a.size() + 1) * w);
    for (size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            size_t best = std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
                best = std::min(best, d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = best;
        }
    }
    return d[a.size() * w + b.size()];
}

} // namespace

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
    // A third of the word's length, at least 1 and at most 3 edits: "positon" -> "position",
    // "colour" -> "color", but "foo" does not become "fov_y_deg".
    size_t threshold = std::clamp<size_t>(word.size() / 3, 1, 3);
    std::string best;
    size_t best_distance = threshold + 1;
    for (const std::string& c : candidates) {
        size_t d = edit_distance(word, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return best;
}

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    bool above = lo_open ? v > lo : v >= lo;
    bool below = hi_open ? v < hi : v <= hi;
    return above && below;
}

std::string Range::text() const {
    if (std::isinf(hi)) return std::string(lo_open ? "must be > " : "must be >= ") + format_number(lo);
    return std::string("must be in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
}

double read_number(const Json& j, const std::string& path, const Range& range) {
    if (!j.is_number()) fail(path, "expected a number, got " + describe(j));
    double v = j.get<double>();
    if (!range.contains(v)) fail(path, range.text() + ", got " + describe(j));
    return v;
}

int read_int(const Json& j, const std::string& path, int lo, int hi) {
    if (!j.is_number()) fail(path, "expected an integer, got " + describe(j));
    double v = j.get<double>();
    if (!std::isfinite(v) || v != std::floor(v)) fail(path, "expected an integer, got " + describe(j));
    if (v < lo || v > hi) {
        fail(path,
             "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + describe(j));
    }
    return int(v);
}

bool read_bool(const Json& j, const std::string& path) {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + describe(j));
    return j.get<bool>();
}

std::string read_string(const Json& j, const std::string& path) {
    if (!j.is_string()) fail(path, "expected a string, got " + describe(j));
    return j.get<std::string>();
}

dvec3 read_vec3(const Json& j, const std::string& path, double limit) {
    if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers, got " + describe(j));
    dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = read_number(j[size_t(i)], index_path(path, size_t(i)), {-limit, limit});
    return v;
}

dvec3 read_color(const Json& j, const std::string& path, double limit) {
    if (j.is_number()) return dvec3(read_number(j, path, {0, limit}));
    if (!j.is_array() || j.size() != 3) {
        fail(path, "expected a colour ([r, g, b] or one number for grey), got " + describe(j));
    }
    dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = read_number(j[size_t(i)], index_path(path, size_t(i)), {0, limit});
    return v;
}

ObjectReader::ObjectReader(const Json& j, std::string path, std::string_view what) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "expected " + std::string(what) + " (a JSON object), got " + describe(j_));
}

const Json* ObjectReader::get(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
    auto it = j_.find(std::string(key));
    return it == j_.end() ? nullptr : &*it;
}

const Json& ObjectReader::require(std::string_view key, std::string_view why) {
    if (const Json* v = get(key)) return *v;
    // A missing field is often a misspelt one; name the misspelling rather than the absence.
    for (const auto& item : j_.items()) {
        const std::string& k = item.key();
        bool unknown = std::find(known_.begin(), known_.end(), k) == known_.end();
        if (unknown && !closest_match(k, {std::string(key)}).empty()) {
            fail(path_of(k), "unknown field; did you mean " + std::string(key) + "?");
        }
    }
    fail(path_of(key), "missing; " + std::string(why));
}

void ObjectReader::forbid(std::string_view key, std::string_view why) const {
    if (j_.contains(std::string(key))) fail(path_of(key), std::string(why));
}

std::optional<double> ObjectReader::number(std::string_view key, const Range& range) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_number(*v, path_of(key), range);
}

std::optional<int> ObjectReader::integer(std::string_view key, int lo, int hi) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_int(*v, path_of(key), lo, hi);
}

std::optional<bool> ObjectReader::boolean(std::string_view key) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_bool(*v, path_of(key));
}

std::optional<std::string> ObjectReader::string(std::string_view key) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_string(*v, path_of(key));
}

std::optional<dvec3> ObjectReader::vec3(std::string_view key, double limit) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_vec3(*v, path_of(key), limit);
}

std::optional<dvec3> ObjectReader::color(std::string_view key, double limit) {
    const Json* v = get(key);
    if (!v) return std::nullopt;
    return read_color(*v, path_of(key), limit);
}

void ObjectReader::finish() const {
    for (const auto& item : j_.items()) {
        const std::string& k = item.key();
        if (!k.empty() && k[0] == '_') continue; // comment
        if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
        std::string suggestion = closest_match(k, known_);
        if (!suggestion.empty()) fail(path_of(k), "unknown field; did you mean " + suggestion + "?");
        std::string list;
        for (const std::string& known : known_) list += (list.empty() ? "" : ", ") + known;
        fail(path_of(k), "unknown field; expected one of " + list);
    }
}

namespace {

// Where the parser is, for messages from the parse callback: one frame per open container.
struct Frame {
    bool is_object;
    std::set<std::string> keys; // objects: keys seen so far
    std::string key;            // objects: the key whose value comes next
    size_t next_index = 0;      // arrays: index of the next element
};

std::string path_of_frames(const std::vector<Frame>& frames, size_t count) {
    std::string path;
    for (size_t k = 0; k + 1 < count; ++k) {
        const Frame& f = frames[k];
        path = f.is_object ? key_path(path, f.key) : index_path(path, f.next_index - 1);
    }
    return path;
}

} // namespace

Json parse_json(const std::string& text, int max_depth) {
    std::vector<Frame> frames;
    auto on_event = [&](int, nlohmann::detail::parse_event_t event, Json& parsed) -> bool {
        using E = nlohmann::detail::parse_event_t;
        auto enter_value = [&] {
            if (!frames.empty() && !frames.back().is_object) ++frames.back().next_index;
        };
        switch (event) {
        case E::object_start:
        case E::array_start:
            enter_value();
            frames.push_back({event == E::object_start, {}, {}, 0});
            if (frames.size() > size_t(max_depth)) {
                fail(path_of_frames(frames, frames.size()),
                     "nested deeper than " + std::to_string(max_depth) + " levels");
            }
            break;
        case E::key: {
            Frame& top = frames.back();
            top.key = parsed.get<std::string>();
            if (!top.keys.insert(top.key).second) {
                fail(key_path(path_of_frames(frames, frames.size()), top.key),
                     "duplicate key; each key may appear once per object");
            }
            break;
        }
        case E::value:
            enter_value();
            break;
        case E::object_end:
        case E::array_end:
            frames.pop_back();
            break;
        }
        return true;
    };
    try {
        return Json::parse(text, on_event, /*allow_exceptions=*/true, /*ignore_comments=*/false);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based and points at the offending character (one past the end for EOF).
        size_t pos = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
        size_t line = 1 + size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(pos), '\n'));
        size_t line_start = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
        size_t column = line_start == std::string::npos ? pos + 1 : pos - line_start;
        // Keep nlohmann's description, drop its "[json.exception...] parse error at ...: " prefix.
        std::string what = e.what();
        size_t at = what.find("column ");
        size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
        if (colon != std::string::npos) what = what.substr(colon + 2);
        throw FieldError{"", "invalid JSON: " + what, line, column};
    } catch (const nlohmann::json::out_of_range& e) {
        // Number overflow ("1e400"): nlohmann reports no position.
        std::string what = e.what();
        size_t bracket = what.find("] ");
        if (bracket != std::string::npos) what = what.substr(bracket + 2);
        fail("", "invalid JSON: " + what);
    }
}

} // namespace glint::json_io
