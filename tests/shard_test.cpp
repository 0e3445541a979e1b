// suite/shard.h: the K/N syntax, the greedy longest-first partition (hand-worked cases, ties,
// balance on the lecture suite), and the cost estimate's ordering.
#include "suite/manifest.h"
#include "suite/shard.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace glint {
namespace {

TEST(Shard, ParsesKOverNAndRejectsEverythingElse) {
    Result<ShardSpec> s = parse_shard("3/8");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->index, 3u);
    EXPECT_EQ(s->count, 8u);
    for (const char* bad : {"0/1", "2/1", "1/0", "/2", "1/", "a/b", "1/2/3", "-1/2", "1 /2", "1/5000", ""})
        EXPECT_FALSE(parse_shard(bad).ok()) << bad;
}

TEST(Shard, LongestFirstGoesToTheLeastLoadedShard) {
    // By hand: 5 -> s0 (5), 4 -> s1 (4), 3 -> s1 (7), 3 -> s0 (8), 2 -> s1 (9), 2 -> s0 (10),
    // 1 -> s1 (10).
    EXPECT_EQ(assign_shards({5, 4, 3, 3, 2, 2, 1}, 2), (std::vector<size_t>{0, 1, 1, 0, 1, 0, 1}));
    // Equal costs keep manifest order and fill the lower shards first.
    EXPECT_EQ(assign_shards({1, 1, 1, 1, 1}, 3), (std::vector<size_t>{0, 1, 2, 0, 1}));
    // More shards than cases: the extra shards stay empty; one shard takes everything.
    EXPECT_EQ(assign_shards({2, 7}, 4), (std::vector<size_t>{1, 0}));
    EXPECT_EQ(assign_shards({2, 7, 1}, 1), (std::vector<size_t>{0, 0, 0}));
    EXPECT_TRUE(assign_shards({}, 3).empty());
}

TEST(Shard, LectureSuitePartitionsAreBalancedWithinOneCase) {
    Result<Suite> suite = load_suite(test::source_path("tests/lecture_suite.json"));
    ASSERT_TRUE(suite.ok()) << suite.error().message;
    Result<std::vector<Scene>> scenes = load_case_scenes(*suite);
    ASSERT_TRUE(scenes.ok()) << scenes.error().message;
    std::vector<double> costs;
    for (const Scene& s : *scenes) costs.push_back(estimate_cost(s));
    const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
    const double largest = *std::max_element(costs.begin(), costs.end());
    for (size_t n = 1; n <= 8; ++n) {
        const std::vector<size_t> owner = assign_shards(costs, n);
        std::vector<double> load(n, 0.0);
        for (size_t i = 0; i < costs.size(); ++i) load[owner[i]] += costs[i];
        // Greedy list scheduling never puts more than the average plus one case on a shard.
        for (size_t k = 0; k < n; ++k) EXPECT_LE(load[k], total / double(n) + largest) << "N=" << n << " K=" << k + 1;
        EXPECT_EQ(owner, assign_shards(costs, n)) << "deterministic";
    }
}

TEST(Shard, CostGrowsWithPixelsLightsAndTriangles) {
    Scene s;
    s.objects.push_back({"sphere", SphereShape{}, dmat4(1.0), 0, NormalMode::automatic, 0});
    s.materials.push_back({});
    s.lights.push_back({});
    const double base = estimate_cost(s);
    Scene bigger = s;
    bigger.render.width *= 2;
    EXPECT_GT(estimate_cost(bigger), base);
    Scene lit = s;
    lit.lights.push_back({});
    EXPECT_GT(estimate_cost(lit), base);
    Scene finer = s;
    std::get<SphereShape>(finer.objects[0].shape).segments = 128;
    EXPECT_GT(estimate_cost(finer), base);
}

} // namespace
} // namespace glint
