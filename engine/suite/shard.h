// Splitting a suite over machines without a scheduler of glint's own: shard K of N takes a
// deterministic share of the cases, balanced by each case's estimated cost, so N processes
// started by a CI matrix, a Kubernetes Indexed Job or a Slurm array cover every case once.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace glint {

struct ShardSpec {
    size_t index = 1; // K, 1-based (as `--shard 1/4`; Kubernetes' 0-based index is converted)
    size_t count = 1; // N
};

// "K/N" with 1 <= K <= N <= 4096.
Result<ShardSpec> parse_shard(const std::string& text);

// K and N from the engine that started the process:
//   Kubernetes Indexed Job: K = JOB_COMPLETION_INDEX + 1; N = `count` (the --shard-count flag,
//     0 when not given) or else GLINT_SHARD_COUNT (a Job does not tell a pod its completions).
//   Slurm job array: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 (MIN 0 when unset),
//     N = SLURM_ARRAY_TASK_COUNT.
// An error names what is missing or out of range.
Result<ShardSpec> shard_from_environment(size_t count);

// The relative cost of rendering and comparing a scene, for balancing only:
//   pixels x samples x (1 + lights) + 3 x triangles x (1 + lights)
// (per-pixel work for the fragment stage, per-vertex work for the vertex stage; lights after
// area-light expansion). It builds the scene's world geometry once to count triangles.
double estimate_cost(const Scene& scene);

// Greedy longest-processing-time assignment: cases in decreasing cost (ties: lower index first)
// each go to the shard with the least total so far (ties: the lower shard). Returns the 0-based
// shard of every case. Deterministic: depends only on the costs and the count.
std::vector<size_t> assign_shards(const std::vector<double>& costs, size_t count);

} // namespace glint
