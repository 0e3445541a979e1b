#include "cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace glint::cli {

std::optional<std::string> Args::get(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

bool Args::has(const std::string& name) const { return values.count(name) || flags.count(name); }

Result<Args> parse_args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs,
                        const std::string& command) {
    Args args;
    auto find = [&](const std::string& s) -> const OptionSpec* {
        for (const OptionSpec& o : specs)
            if (o.name == s || (!o.alias.empty() && o.alias == s)) return &o;
        return nullptr;
    };
    bool only_positional = false;
    for (size_t i = 0; i < argv.size(); ++i) {
        std::string a = argv[i];
        if (only_positional || a.size() < 2 || a[0] != '-') {
            args.positional.push_back(a);
            continue;
        }
        if (a == "--") {
            only_positional = true;
            continue;
        }
        if (a == "--help" || a == "-h") {
            args.help = true;
            continue;
        }
        std::string name = a, value;
        bool inline_value = false;
        if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
            name = a.substr(0, eq);
            value = a.substr(eq + 1);
            inline_value = true;
        }
        const OptionSpec* spec = find(name);
        if (!spec) return input_error(command + ": unknown option " + name + " (see " + command + " --help)");
        if (spec->value_name.empty()) {
            if (inline_value) return input_error(command + ": " + spec->name + " takes no value");
            args.flags[spec->name] = true;
            continue;
        }
        if (!inline_value) {
            if (i + 1 >= argv.size())
                return input_error(command + ": " + spec->name + " needs a value (" + spec->value_name + ")");
            value = argv[++i];
        }
        if (args.values.count(spec->name)) return input_error(command + ": " + spec->name + " given twice");
        args.values[spec->name] = value;
    }
    return args;
}

std::string format_help(const std::string& usage, const std::string& description,
                        const std::vector<OptionSpec>& specs) {
    std::ostringstream s;
    s << "usage: " << usage << "\n\n" << description << "\n\noptions:\n";
    for (const OptionSpec& o : specs) {
        std::string left = "  " + (o.alias.empty() ? "" : o.alias + ", ") + o.name;
        if (!o.value_name.empty()) left += " " + o.value_name;
        s << left;
        if (left.size() < 30)
            s << std::string(30 - left.size(), ' ');
        else
            s << "\n" << std::string(30, ' ');
        s << o.help << "\n";
    }
    s << "  -h, --help                  this text\n";
    return s.str();
}

Result<long> parse_int(const std::string& text, const std::string& what, long lo, long hi) {
    errno = 0;
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        return input_error(what + ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], got '" + text + "'");
    return v;
}

Result<double> parse_double(const std::string& text, const std::string& what, double lo, double hi) {
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < lo || v > hi) {
        std::ostringstream s;
        s << what << ": expected a number in [" << lo << ", " << hi << "], got '" << text << "'";
        return input_error(s.str());
    }
    return v;
}

Result<std::vector<int>> int_list(const std::string& flag, const std::string& text, long lo, long hi) {
    std::vector<int> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        auto v = parse_int(item, flag, lo, hi);
        if (!v) return v.error();
        out.push_back(int(*v));
    }
    if (out.empty()) return input_error(flag + ": expected a comma-separated list");
    return out;
}

} // namespace glint::cli
