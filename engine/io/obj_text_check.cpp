#include "io/obj_text_check.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace glint {

namespace {

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool finite_number(std::string_view t) {
    if (!t.empty() && t[0] == '+') t.remove_prefix(1); // from_chars takes no '+'
    double v = 0;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && std::isfinite(v);
}

// An OBJ index: a non-zero integer in int32 range. Empty means "absent" (the middle of i//k).
bool index_ok(std::string_view t) {
    if (t.empty()) return true;
    int64_t v = 0;
    if (t.size() > 11) return false;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && v != 0 && v >= INT32_MIN + 1 && v <= INT32_MAX;
}

bool corner_ok(std::string_view t) {
    // i, i/j, i//k or i/j/k; the vertex index is required.
    size_t parts = 0;
    size_t start = 0;
    for (size_t i = 0; i <= t.size(); ++i) {
        if (i == t.size() || t[i] == '/') {
            std::string_view part = t.substr(start, i - start);
            if ((parts == 0 && part.empty()) || !index_ok(part)) return false;
            ++parts;
            start = i + 1;
        }
    }
    return parts <= 3;
}

// Calls check(tokens, line number) for every line with a statement; stops at the first problem.
template <class F>
std::string each_line(const std::string& text, F&& check) {
    size_t line_no = 0;
    for (size_t pos = 0; pos < text.size();) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        std::vector<std::string_view> t = tokens(line);
        if (t.empty()) continue;
        std::string problem = check(t, line_no);
        if (!problem.empty()) return "line " + std::to_string(line_no) + ": " + problem;
    }
    return {};
}

std::string shorten(std::string_view t) { return std::string(t.substr(0, 24)) + (t.size() > 24 ? "..." : ""); }

} // namespace

std::string check_obj_text(const std::string& text, ShortFaces* short_faces) {
    return each_line(text, [&](const std::vector<std::string_view>& t, size_t line) -> std::string {
        const std::string_view key = t[0];
        if (key == "f" && t.size() < 4 && short_faces && short_faces->count++ == 0) short_faces->first_line = line;
        if (key == "v" || key == "vn" || key == "vt") {
            for (size_t i = 1; i < t.size(); ++i)
                if (!finite_number(t[i]))
                    return std::string(key) + " value '" + shorten(t[i]) + "' is not a finite number";
        } else if (key == "f" || key == "l" || key == "p") {
            if (key == "f" && t.size() - 1 > max_obj_face_corners)
                return "a face of " + std::to_string(t.size() - 1) + " corners; at most " +
                       std::to_string(max_obj_face_corners) + " (tinyobjloader's limit; split the face)";
            for (size_t i = 1; i < t.size(); ++i)
                if (!corner_ok(t[i]))
                    return std::string(key) + " index '" + shorten(t[i]) +
                           "' is not a valid index (a non-zero integer that fits in 32 bits)";
        }
        return {};
    });
}

std::string check_mtl_text(const std::string& text) {
    return each_line(text, [](const std::vector<std::string_view>& t, size_t) -> std::string {
        const std::string_view key = t[0];
        for (const char* k : {"Ka", "Kd", "Ks", "Ke", "Tf", "Ns", "Ni", "d", "Tr"}) {
            if (key != k) continue;
            if (t.size() < 2) return std::string(key) + " has no value";
            for (size_t i = 1; i < t.size(); ++i)
                if (!finite_number(t[i]))
                    return std::string(key) + " value '" + shorten(t[i]) + "' is not a finite number";
        }
        return {};
    });
}

} // namespace glint
