#include "suite/shard.h"

#include "model/punctual.h"
#include "scene/world.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <numeric>

namespace glint {

namespace {

constexpr size_t max_shards = 4096;

bool parse_count(const std::string& text, size_t& out) {
    if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return false;
    out = size_t(std::strtoul(text.c_str(), nullptr, 10));
    return true;
}

const char* env(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? v : nullptr;
}

} // namespace

Result<ShardSpec> parse_shard(const std::string& text) {
    const size_t slash = text.find('/');
    ShardSpec s;
    if (slash == std::string::npos || !parse_count(text.substr(0, slash), s.index) ||
        !parse_count(text.substr(slash + 1), s.count) || s.count < 1 || s.count > max_shards || s.index < 1 ||
        s.index > s.count)
        return input_error("--shard: expected K/N with 1 <= K <= N <= " + std::to_string(max_shards) + ", got '" +
                           text + "'");
    return s;
}

Result<ShardSpec> shard_from_environment(size_t count) {
    ShardSpec s;
    if (const char* index = env("JOB_COMPLETION_INDEX")) {
        size_t k = 0;
        if (!parse_count(index, k))
            return input_error(std::string("JOB_COMPLETION_INDEX: expected a whole number, got '") + index + "'");
        if (count == 0) {
            const char* n = env("GLINT_SHARD_COUNT");
            if (!n)
                return input_error("JOB_COMPLETION_INDEX is set but the shard count is not: pass --shard-count N "
                                   "(the Job's completions) or set GLINT_SHARD_COUNT");
            if (!parse_count(n, count))
                return input_error(std::string("GLINT_SHARD_COUNT: expected a whole number, got '") + n + "'");
        }
        s.index = k + 1;
        s.count = count;
    } else if (const char* id = env("SLURM_ARRAY_TASK_ID")) {
        size_t task = 0, min = 0;
        if (!parse_count(id, task))
            return input_error(std::string("SLURM_ARRAY_TASK_ID: expected a whole number, got '") + id + "'");
        if (const char* m = env("SLURM_ARRAY_TASK_MIN"); m && !parse_count(m, min))
            return input_error(std::string("SLURM_ARRAY_TASK_MIN: expected a whole number, got '") + m + "'");
        const char* n = env("SLURM_ARRAY_TASK_COUNT");
        if (count == 0 && !n) return input_error("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
        if (count == 0 && !parse_count(n, count))
            return input_error(std::string("SLURM_ARRAY_TASK_COUNT: expected a whole number, got '") + n + "'");
        if (task < min) return input_error("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
        s.index = task - min + 1;
        s.count = count;
    } else {
        return input_error("--shard env: neither JOB_COMPLETION_INDEX (Kubernetes Indexed Job) nor SLURM_ARRAY_TASK_ID "
                           "(Slurm job array) is set");
    }
    if (s.count < 1 || s.count > max_shards || s.index > s.count)
        return input_error("--shard env: shard " + std::to_string(s.index) + " of " + std::to_string(s.count) +
                           " is out of range (1 <= K <= N <= " + std::to_string(max_shards) + ")");
    return s;
}

double estimate_cost(const Scene& scene) {
    const double pixels = double(scene.render.width) * double(scene.render.height) * double(scene.render.msaa);
    const double lights = double(punctual_lights(scene.lights, scene.render.area_samples).size());
    const double triangles = double(build_world(scene).triangle_count());
    return pixels * (1.0 + lights) + 3.0 * triangles * (1.0 + lights);
}

std::vector<size_t> assign_shards(const std::vector<double>& costs, size_t count) {
    std::vector<size_t> order(costs.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return costs[a] > costs[b]; });
    std::vector<double> load(std::max<size_t>(count, 1), 0.0);
    std::vector<size_t> shard(costs.size(), 0);
    for (size_t i : order) {
        const size_t k = size_t(std::min_element(load.begin(), load.end()) - load.begin()); // first of the least
        shard[i] = k;
        load[k] += costs[i];
    }
    return shard;
}

} // namespace glint
