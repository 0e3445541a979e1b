// One comparison as JSON, shared by `glint diff --json` and the suite report (engine-internal:
// nlohmann is a private dependency of the glint target). Infinite and NaN numbers are null, as
// JSON has neither: psnr null means identical, hard null means no hard limit.
#pragma once

#include <glint/compare.h>

#include <nlohmann/json.hpp>

namespace glint {

nlohmann::json tier_json(const DiffTier& tier);
nlohmann::json policy_json(const DiffPolicy& policy); // {"fail": {...}, "warn": {...} | null}
nlohmann::json metrics_json(const Metrics& metrics, const DiffVerdict& verdict);
nlohmann::json comparison_json(const Comparison& comparison); // name, paths, verdict, reason, seconds, metrics

} // namespace glint
