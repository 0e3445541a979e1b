// A small command-line parser: `--name value`, `--name=value`, boolean `--flag`, short aliases
// (`-o`), positional arguments. Unknown options and missing values are usage errors (exit 2).
#pragma once

#include <glint/result.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

struct OptionSpec {
    std::string name;       // "--shading"
    std::string alias;      // "-o" or ""
    std::string value_name; // "MODE"; empty for a boolean flag
    std::string help;
};

struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values; // by long name, for options with a value
    std::map<std::string, bool> flags;         // by long name, for boolean flags
    bool help = false;

    std::optional<std::string> get(const std::string& name) const;
    bool has(const std::string& name) const;
};

// `command` names the command in messages ("glint render").
Result<Args> parse_args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs,
                        const std::string& command);

std::string format_help(const std::string& usage, const std::string& description, const std::vector<OptionSpec>& specs);

// Parses a whole number / number in [lo, hi]; `what` names the flag in the message.
Result<long> parse_int(const std::string& text, const std::string& what, long lo, long hi);
Result<double> parse_double(const std::string& text, const std::string& what, double lo, double hi);
// A comma-separated list of integers in [lo, hi] (`--levels 4,8,16`); empty lists are refused.
Result<std::vector<int>> int_list(const std::string& flag, const std::string& text, long lo, long hi);

} // namespace glint::cli
