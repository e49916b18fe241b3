// Compiler benchmark (docs/benchmarks-compiler.md): generates a use case with
// 1,000 states, 2,000 edges and 500 objects (250 points, 250 items; 200 action
// names, each shared by 10 edges), then times reading the YAML, and compiling
// it against the CLARC robot including every diagnostic (validation, schema
// grouping, rule checks, relaxed reachability). Target: under 1 s.
//
//   bench_compiler [--states N] [--repeat R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "usecase/reader.h"

namespace {

std::string generate(int states) {
    const int points = 250;
    const int names = 100;
    std::string y = "name: generated\nrobot: clarc\ntypes:\n  - name: point\n  - name: item\nobjects:\n";
    for (int i = 0; i < points; ++i) y += "  - name: p" + std::to_string(i) + "\n    type: point\n";
    for (int i = 0; i < points; ++i) y += "  - name: o" + std::to_string(i) + "\n    type: item\n";
    y +=
        "predicates:\n  - name: at\n    parameters: [point]\n  - name: link\n    parameters: [point, point]\n"
        "  - name: item_at\n    parameters: [item, point]\n  - name: done\n    parameters: [item]\n";
    auto p = [&](int i) { return "p" + std::to_string(((i % points) + points) % points); };
    auto o = [&](int i) { return "o" + std::to_string(i % points); };
    y += "states:\n";
    for (int i = 0; i < states; ++i) {
        y += "  - id: s" + std::to_string(i) + "\n    label: State " + std::to_string(i) +
             "\n    position: {x: " + std::to_string(i % 40 * 200) + ", y: " + std::to_string(i / 40 * 120) +
             "}\n    facts:\n";
        y += "      - (at " + p(i) + ")\n      - (link " + p(i) + " " + p(i + 1) + ")\n      - (link " +
             p(i) + " " + p(i + 7) + ")\n      - (item_at " + o(i) + " " + p(i) + ")\n";
    }
    y += "actions:\n";
    for (int i = 0; i < states; ++i) {
        const std::string k = std::to_string(i % names);
        y += "  - id: deliver" + std::to_string(i) + "\n    name: deliver_" + k + "\n    source: s" +
             std::to_string(i) + "\n    target: s" + std::to_string((i + 1) % states) +
             "\n    add:\n      - (done " + o(i) + ")\n      - (at " + p(i + 1) +
             ")\n    delete:\n      - (at " + p(i) + ")\n";
        y += "  - id: hop" + std::to_string(i) + "\n    name: hop_" + k + "\n    source: s" +
             std::to_string(i) + "\n    target: s" + std::to_string((i + 7) % states) +
             "\n    add:\n      - (at " + p(i + 7) + ")\n    delete:\n      - (at " + p(i) + ")\n";
    }
    y += "problems:\n  - name: deliver_all\n    initial:\n      - (at p0)\n";
    for (int j = 0; j < points; ++j) {
        y += "      - (link " + p(j) + " " + p(j + 1) + ")\n      - (link " + p(j) + " " + p(j + 7) +
             ")\n      - (item_at " + o(j) + " " + p(j) + ")\n";
    }
    y += "    goals:\n";
    for (int j = 0; j < points; j += 10) y += "      - (done " + o(j) + ")\n";
    y += "rules:\n  high_to_low: |\n";
    for (int k = 0; k < names; ++k) {
        y += "    High: deliver_" + std::to_string(k) +
             "(point1, point2, point3, item1)\n    Lows: print(\"DELIVER \" + $item1)\n            "
             "move($point2)\n";
        y += "    High: hop_" + std::to_string(k) +
             "(point1, point2, point3, item1)\n    Lows: move($point3)\n";
    }
    return y;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    int states = 1000;
    int repeat = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--states") states = std::atoi(argv[i + 1]);
        if (flag == "--repeat") repeat = std::atoi(argv[i + 1]);
    }
    const std::string text = generate(states);
    auto profile =
        optio::usecase::read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
    if (!profile.ok()) {
        std::fprintf(stderr, "%s", optio::format_diagnostics(profile.diagnostics()).c_str());
        return 2;
    }
    std::vector<double> read_times, compile_times, total_times, no_reach_times;
    std::size_t actions = 0, edges = 0, objects = 0, diagnostics = 0;
    for (int r = 0; r < repeat; ++r) {
        const auto start = std::chrono::steady_clock::now();
        auto use_case = optio::usecase::read_use_case(text, "generated.yaml");
        const double read = seconds_since(start);
        if (!use_case.ok()) {
            std::fprintf(stderr, "%s", optio::format_diagnostics(use_case.diagnostics()).c_str());
            return 2;
        }
        const auto compile_start = std::chrono::steady_clock::now();
        auto bundle = optio::compiler::compile(use_case.value(), &profile.value());
        const double compile = seconds_since(compile_start);
        if (!bundle.ok()) {
            std::fprintf(stderr, "%s", optio::format_diagnostics(bundle.diagnostics()).c_str());
            return 2;
        }
        optio::compiler::Options no_reach;
        no_reach.reachability = false;
        const auto plain_start = std::chrono::steady_clock::now();
        auto plain = optio::compiler::compile(use_case.value(), &profile.value(), no_reach);
        no_reach_times.push_back(seconds_since(plain_start));
        read_times.push_back(read);
        compile_times.push_back(compile);
        total_times.push_back(read + compile);
        actions = bundle->domain.actions.size();
        edges = use_case->edges.size();
        objects = use_case->objects.size();
        diagnostics = bundle.diagnostics().size();
    }
    std::printf("use case: %d states, %zu edges, %zu objects, %zu bytes of YAML\n", states, edges, objects,
                text.size());
    std::printf("compiled: %zu PDDL actions, %zu diagnostics (infos/warnings)\n", actions, diagnostics);
    std::printf("median of %d runs:\n", repeat);
    std::printf("  read YAML                          %8.3f s\n", median(read_times));
    std::printf("  compile with all diagnostics       %8.3f s\n", median(compile_times));
    std::printf("  compile without reachability       %8.3f s\n", median(no_reach_times));
    std::printf("  read + compile (target < 1 s)      %8.3f s  %s\n", median(total_times),
                median(total_times) < 1.0 ? "OK" : "ABOVE TARGET");
    return 0;
}
