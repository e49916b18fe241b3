// Read+check throughput and peak memory of the PDDL reader.
//   optio_pddl_bench DOMAIN PROBLEM        read DOMAIN, then time reading PROBLEM
//   optio_pddl_bench --generate N FILE     write a visitall-style N x N grid problem to FILE
// Prints one line: file, size, wall and CPU seconds and MB/s of the first (cold) read, the
// best CPU MB/s of WARM_RUNS (default 3) later reads in the same process (warm: memory reused),
// peak RSS (getrusage) and the reading's share of it against the file size, and the page faults
// of the cold read. Run one file per process so the peak belongs to that file (run.sh does).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>

#include <sys/resource.h>

#include "core/file.h"
#include "pddl/reader.h"

namespace {

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) / 1e9;
}

long minor_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

int generate(int n, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << "(define (problem grid-" << n << ")\n(:domain grid-visit)\n(:objects\n";
    for (int x = 0; x < n; ++x) {
        for (int y = 0; y < n; ++y) out << " loc-x" << x << "-y" << y;
        out << "\n";
    }
    out << " - place)\n(:init\n(at-robot loc-x0-y0)\n(visited loc-x0-y0)\n";
    for (int x = 0; x < n; ++x)
        for (int y = 0; y < n; ++y) {
            if (x + 1 < n)
                out << "(connected loc-x" << x << "-y" << y << " loc-x" << x + 1 << "-y" << y
                    << ")\n(connected loc-x" << x + 1 << "-y" << y << " loc-x" << x << "-y" << y << ")\n";
            if (y + 1 < n)
                out << "(connected loc-x" << x << "-y" << y << " loc-x" << x << "-y" << y + 1
                    << ")\n(connected loc-x" << x << "-y" << y + 1 << " loc-x" << x << "-y" << y << ")\n";
        }
    out << ")\n(:goal (and";
    for (int x = 0; x < n; x += 7) out << " (visited loc-x" << x << "-y" << n - 1 << ")";
    out << ")))\n";
    return out ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--generate") return generate(std::stoi(argv[2]), argv[3]);
    if (argc != 3) {
        std::cerr << "usage: optio_pddl_bench DOMAIN PROBLEM | --generate N FILE\n";
        return 2;
    }
    auto domain = optio::pddl::read_domain_file(argv[1]);
    if (!domain) {
        std::cerr << optio::format_diagnostics(domain.diagnostics());
        return 2;
    }
    const double before_mb = peak_rss_mb();
    auto file = optio::read_text_file(argv[2], "bench.unreadable", "problem");  // outside the timed part
    if (!file) {
        std::cerr << optio::format_diagnostics(file.diagnostics());
        return 2;
    }
    const std::string text = std::move(*file);
    const auto start = std::chrono::steady_clock::now();
    const long faults_start = minor_faults();
    const double cpu_start = cpu_seconds();
    auto problem = optio::pddl::read_problem(text, *domain, argv[2]);
    const long faults = minor_faults() - faults_start;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpu_seconds() - cpu_start;
    if (!problem) {
        std::cerr << optio::format_diagnostics(problem.diagnostics());
        return 2;
    }
    // Later reads in the same process reuse the freed memory: no page faults, the parser alone.
    // The best of WARM_RUNS (default 3) reads: the machine is shared, the fastest is the least disturbed.
    double warm_cpu = 0.0;
    const char* runs_env = std::getenv("WARM_RUNS");
    const int warm_runs = runs_env != nullptr ? std::max(1, std::atoi(runs_env)) : 3;
    for (int run = 0; run < warm_runs; ++run) {
        {
            auto released = std::move(problem);
            (void)released;
        }
        const double warm_start = cpu_seconds();
        auto again = optio::pddl::read_problem(text, *domain, argv[2]);
        const double took = cpu_seconds() - warm_start;
        if (!again) return 2;
        warm_cpu = run == 0 ? took : std::min(warm_cpu, took);
        problem = std::move(again);
    }
    const double size_mb = static_cast<double>(text.size()) / 1e6;
    const double peak_mb = peak_rss_mb();
    // Peak memory of reading = peak RSS minus the baseline before the text was loaded, text excluded.
    const double reading_mb = peak_mb - before_mb - static_cast<double>(text.size()) / (1024.0 * 1024.0);
    std::printf(
        "%-44s %8.2f MB  wall %7.3f s %7.1f MB/s  cpu %7.3f s %7.1f MB/s  warm cpu %7.1f "
        "MB/s  "
        "peak RSS %7.1f MB  reading %7.1f MB (%.1fx file)  %ld page faults  %zu objects %zu init\n",
        argv[2], size_mb, seconds, size_mb / seconds, cpu, size_mb / cpu, size_mb / warm_cpu, peak_mb,
        reading_mb, reading_mb / size_mb, faults, problem->objects.size(), problem->init.size());
    return 0;
}
