// Pass / warn / fail for an image comparison, in the manner of OpenImageIO's idiff.
//
// A tier (fail, and optionally warn) trips when
//   - more pixels exceed `threshold` than are allowed, the allowance being the larger of
//     `allowed_pixels` (--allow-failures N) and floor(percent / 100 x compared pixels), or
//   - any pixel exceeds `hard` (infinite: off). The hard limit ignores the allowances.
// A pixel counts once however many channels exceed; "exceeds" is metrics.h's rule (d > T with a
// tiny relative slack; T = 0 is exact). Any non-finite mismatch (a NaN or Inf that is not bitwise
// equal in both images) fails whatever the thresholds: idiff can let one through, we do not.
//
// Defaults: fail threshold 1e-6 (as idiff: exact for 8- and 16-bit PNG, whose smallest difference
// is 1/65535, and float noise below a millionth passes in PFM), 0 percent, no allowance, no hard
// limit. The warn tier is off unless a --warn* flag turns it on; its unset values then default to
// the fail tier's threshold, 0 percent and no hard limit. (idiff's warn tier is always on at 1e-6,
// so any difference below --fail still exits 1; a CI job that treats every non-zero code as
// failure would fail on it, which is why ours is opt-in.)
#pragma once

#include <glint/metrics.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace glint {

// The process exit codes of every glint command (docs/diff.md, "Exit codes"): one table, so that
// a CI script reads the same number the same way whichever command it ran. 0-4 are the outcome of
// a comparison (idiff's codes); everything that is not an image outcome sits far above them, at
// the BSD sysexits.h values, so that a typo, a bad scene or a missing device never reads as
// "the images differ" (2) or "warning" (1). Commands that compare nothing use 0 and 64 and up.
enum class DiffCode : int {
    pass = 0, // also: a command without a comparison finished
    warn = 1,
    fail = 2,
    mismatch = 3,   // sizes or channel layouts differ
    unreadable = 4, // an image (golden, actual, mask) cannot be read or decoded, or does not exist
    usage = 64,     // EX_USAGE: unknown flag, bad flag value, wrong number of arguments
    bad_input = 65, // EX_DATAERR: a scene, model, gallery or suite file is invalid (the message names
                    // the file and the JSON path)
    runtime = 70,   // EX_SOFTWARE: the environment failed (no device, a render failed, validation)
    output = 73,    // EX_CANTCREAT: an output file (image, report) could not be written
};

const char* diff_code_name(DiffCode code); // "PASS", "WARN", "FAIL", "MISMATCH", ...

struct DiffTier {
    double threshold = 1e-6;
    double percent = 0.0; // share of compared pixels (0-100) allowed over threshold
    uint64_t allowed_pixels = 0;
    double hard = std::numeric_limits<double>::infinity();
};

struct DiffPolicy {
    DiffTier fail;
    bool warn_enabled = false;
    DiffTier warn;

    // The thresholds compute_metrics must count (MetricOptions::count_thresholds), in the order
    // evaluate() reads Metrics::over_counts.
    std::vector<double> count_thresholds() const;
};

struct DiffVerdict {
    DiffCode code = DiffCode::pass;
    std::string reason;     // one sentence for a person: what tripped, with counts; "" on a clean pass
    uint64_t over_fail = 0; // pixels over the fail threshold
    uint64_t over_warn = 0; // pixels over the warn threshold (0 when the tier is off)
};

// Requires metrics computed with policy.count_thresholds().
DiffVerdict evaluate(const DiffPolicy& policy, const Metrics& metrics);

} // namespace glint
