// Text for XML (JUnit reports) and HTML (the diff report): the five markup characters as entities
// (&apos; is XML's and HTML5's), and the control characters XML 1.0 forbids even escaped dropped
// (tab and newline kept). One escape for both writers.
#pragma once

#include <string>

namespace glint {

inline std::string markup_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\n' || ch == '\t') out += ch;
        }
    }
    return out;
}

} // namespace glint
