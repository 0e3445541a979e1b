// The pass/warn/fail flags shared by `glint diff` and `glint render --reference`.
#pragma once

#include "cli/args.h"
#include "metrics/diff_policy.h"

#include <vector>

namespace glint::cli {

// --fail, --fail-percent, --hard-fail, --allow-failures, --warn, --warn-percent, --hard-warn
const std::vector<OptionSpec>& diff_policy_specs();
Result<DiffPolicy> parse_diff_policy(const Args& args);

} // namespace glint::cli
