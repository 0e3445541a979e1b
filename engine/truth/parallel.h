// Runs body(row) for every row in [0, rows) on `threads` threads (0: hardware concurrency).
// Rows are handed out one at a time, so uneven rows balance; the result does not depend on the
// thread count because every row is computed independently.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace glint {

template <class F>
void parallel_rows(int rows, int threads, F&& body) {
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, std::max(rows, 1));
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int y; (y = next.fetch_add(1)) < rows;) body(y);
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
}

} // namespace glint
