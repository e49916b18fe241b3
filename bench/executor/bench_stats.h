// Statistics for the benchmarks: percentiles, and this thread's CPU time (on
// a shared machine wall time also counts waiting for a core).
#pragma once

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

namespace optio::bench {

// Nearest-rank percentile, p in [0, 1]; 0 for no values.
inline double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const auto index = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
    return values[std::min(index, values.size() - 1)];
}

inline double max_of(const std::vector<double>& values) {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

inline double micros(std::chrono::nanoseconds span) {
    return std::chrono::duration<double, std::micro>(span).count();
}

// This thread's CPU time in milliseconds.
inline double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

}  // namespace optio::bench
