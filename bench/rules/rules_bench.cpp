// Rule benchmark: read and write a generated rule file (N actions with a
// plain and a conditional variant each, N low-to-high rules), then the
// latency of expand() and observe() against the CLARC profile, p50/p99 over
// many calls. Usage: optio_rules_bench [N=5000] [CALLS=100000]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rules/reader.h"
#include "rules/runtime.h"
#include "rules/writer.h"
#include "usecase/robot_profile.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string generate(int n) {
    std::string text;
    for (int i = 0; i < n; ++i) {
        std::string a = "act" + std::to_string(i);
        text += "High: " + a + "(point1, point2)\nLows: print(\"" + a +
                " TO \" + $point2)\n        move($point2)\n";
        text += "High: " + a + "(point1, point2), $point2 is charging_base\nLows: print(\"" + a +
                "\")\n        say(\"rest\")\n        move($point2)\n";
    }
    for (int i = 0; i < n; ++i)
        text += "If: $battery_level < " + std::to_string(i % 100) + "\n        add(low_battery" +
                std::to_string(i) + " $patient, state_pddl)\n        set(battery, $battery_level)\n";
    return text;
}

struct Percentiles {
    double p50, p99, max;
};

Percentiles percentiles(std::vector<double> samples) {
    std::sort(samples.begin(), samples.end());
    auto at = [&](double q) {
        return samples[static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1))];
    };
    return {at(0.50), at(0.99), samples.back()};
}

}  // namespace

int main(int argc, char** argv) {
    int n = argc > 1 ? std::atoi(argv[1]) : 5000;
    int calls = argc > 2 ? std::atoi(argv[2]) : 100000;
    auto profile =
        optio::usecase::read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
    if (!profile.ok()) {
        std::fputs(optio::format_diagnostics(profile.diagnostics()).c_str(), stderr);
        return 1;
    }
    const auto& catalogue = profile->catalogue;

    std::string text = generate(n);
    auto start = Clock::now();
    auto rules = optio::rules::read_rules(text, "generated.rules");
    double read_ms = ms_since(start);
    if (!rules.ok()) {
        std::fputs(optio::format_diagnostics(rules.diagnostics()).c_str(), stderr);
        return 1;
    }
    start = Clock::now();
    std::string printed = optio::rules::write_rules(rules.value());
    double write_ms = ms_since(start);
    std::printf("rules: %d high-to-low, %d low-to-high, %.1f KB\n", 2 * n, n,
                static_cast<double>(text.size()) / 1024);
    std::printf("read %.2f ms (%.1f MB/s), write %.2f ms\n", read_ms,
                static_cast<double>(text.size()) / 1e6 / (read_ms / 1e3), write_ms);

    // Runtime latency on the paper's rules (Figure 11 + Figure 8), the executor's case.
    auto paper = optio::rules::read_rules(
        "High: move(point1, point2)\nLows: print(\"MOVE TO \" + $point2)\n        move($point2)\n"
        "High: move(point1, point2), $point2 is charging_base\nLows: print(\"MOVE TO \" + $point2)\n"
        "        say(\"rest\")\n        move($point2)\n"
        "High: say_menu(point)\nLows: print(\"SAY_MENU \" + $point)\n        say(\"menu\")\n"
        "High: play_sound(point1)\nLows: print(\"PLAY_SOUND\")\n        playSound()\n"
        "If: $call_cancelled is true\n add(call_cancelled $patient, state_pddl)\n",
        "paper.rules");
    optio::rules::SpeechRotation rotation;
    std::vector<double> expand_us, observe_us, big_expand_us;
    optio::rules::Environment environment;
    environment.bindings["patient"] = "patient01";
    environment.only_on_change = false;
    std::size_t sink = 0;
    for (int i = 0; i < calls; ++i) {
        optio::rules::GroundAction action{"move", {"hall_announce", i % 2 ? "charging_base" : "hall01"}};
        auto t = Clock::now();
        auto expansion = optio::rules::expand(paper.value(), action, catalogue, rotation);
        expand_us.push_back(ms_since(t) * 1e3);
        sink += expansion->commands.size();
        t = Clock::now();
        auto observation = optio::rules::observe(paper.value(), {"call_cancelled", i % 2 ? "true" : "false"},
                                                 catalogue, environment);
        observe_us.push_back(ms_since(t) * 1e3);
        sink += observation->facts.size();
    }
    // The generated file: selection scans every rule, the worst case for a large use case.
    int big_calls = std::max(1, calls / 100);
    for (int i = 0; i < big_calls; ++i) {
        optio::rules::GroundAction action{"act" + std::to_string(i % n), {"a", "charging_base"}};
        auto t = Clock::now();
        auto expansion = optio::rules::expand(rules.value(), action, catalogue, rotation);
        big_expand_us.push_back(ms_since(t) * 1e3);
        sink += expansion->commands.size();
    }
    auto e = percentiles(expand_us), o = percentiles(observe_us), b = percentiles(big_expand_us);
    std::printf("expand (paper rules): p50 %.2f us, p99 %.2f us, max %.1f us over %d calls\n", e.p50, e.p99,
                e.max, calls);
    std::printf("observe (paper rules): p50 %.2f us, p99 %.2f us, max %.1f us over %d calls\n", o.p50, o.p99,
                o.max, calls);
    std::printf("expand (%d rules): p50 %.1f us, p99 %.1f us over %d calls\n", 2 * n, b.p50, b.p99,
                big_calls);
    std::printf("(%zu)\n", sink);
    auto again = optio::rules::read_rules(printed, "printed.rules");
    if (!again.ok() || !(again.value() == rules.value())) {
        std::fputs("round trip failed\n", stderr);
        return 1;
    }
    return 0;
}
