// Read+check throughput and peak memory of the PDDL reader.
//   optio_pddl_bench DOMAIN PROBLEM        read DOMAIN, then time reading PROBLEM
//   optio_pddl_bench --generate N FILE     write a visitall-style N x N grid problem to FILE
// Prints one line: file, size, seconds, MB/s, peak RSS (getrusage) and its ratio to the file
// size. Run one file per process so the peak belongs to that file (bench/pddl/run.sh does).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <sys/resource.h>

#include "pddl/reader.h"

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) / 1e9;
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
    const std::string text = slurp(argv[2]);  // read from disk outside the timed part
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    auto problem = optio::pddl::read_problem(text, *domain, argv[2]);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpu_seconds() - cpu_start;
    if (!problem) {
        std::cerr << optio::format_diagnostics(problem.diagnostics());
        return 2;
    }
    // A second read in the same process reuses the freed memory: no page faults, the parser alone.
    double warm_cpu = 0.0;
    {
        auto released = std::move(problem);
        (void)released;
    }
    {
        const double warm_start = cpu_seconds();
        auto again = optio::pddl::read_problem(text, *domain, argv[2]);
        warm_cpu = cpu_seconds() - warm_start;
        if (!again) return 2;
        problem = std::move(again);
    }
    const double size_mb = static_cast<double>(text.size()) / 1e6;
    const double peak_mb = peak_rss_mb();
    // Peak memory of reading = peak RSS minus the baseline before the text was loaded, text excluded.
    const double reading_mb = peak_mb - before_mb - static_cast<double>(text.size()) / (1024.0 * 1024.0);
    std::printf(
        "%-44s %8.2f MB  wall %7.3f s %7.1f MB/s  cpu %7.3f s %7.1f MB/s  warm cpu %7.1f MB/s  "
        "peak RSS %7.1f MB  reading %7.1f MB (%.1fx file)  %zu objects %zu init\n",
        argv[2], size_mb, seconds, size_mb / seconds, cpu, size_mb / cpu, size_mb / warm_cpu, peak_mb,
        reading_mb, reading_mb / size_mb, problem->objects.size(), problem->init.size());
    return 0;
}
