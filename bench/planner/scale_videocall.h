// The videocall at use-case scale (issue 16, item 4): the domain of
// bench/executor/generated_videocall.h (the robot moves between any two points)
// with `halls` halls and `patients` patients, each of whom may be in
// `halls_per_patient` distinct halls (static in_hall, chosen by a seeded
// generator, so every build and machine gets the same task). The first
// `sought` patients are to be attended, then the robot goes back to the
// charging base. Their candidate halls are disjoint, so a shortest plan calls
// each in one of its halls (one move per sought patient), moves to hall_call,
// detects, identifies, starts and finishes each call and moves back:
// 6 * sought + 2 actions (optimal_length).
#pragma once

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "../executor/generated_search.h"     // search_detail::next (splitmix64)
#include "../executor/generated_videocall.h"  // generated_domain()

namespace optio::bench {

struct ScaleVideocall {
    std::string domain;
    std::string problem;
    std::size_t optimal_length = 0;
    std::vector<std::vector<int>> candidates;  // per patient: its halls
};

// halls >= halls_per_patient * sought, 1 <= sought <= patients, halls_per_patient >= 1.
inline ScaleVideocall scale_videocall(int halls, int patients, int halls_per_patient = 3, int sought = 3,
                                      std::uint64_t seed = 16) {
    ScaleVideocall out;
    out.domain = generated_domain();
    sought = std::clamp(sought, 1, patients);
    std::uint64_t state = seed;
    std::vector<int> taken;  // halls of the sought patients (kept disjoint)
    for (int p = 0; p < patients; ++p) {
        std::vector<int> chosen;
        while (static_cast<int>(chosen.size()) < halls_per_patient) {
            const int hall = static_cast<int>(search_detail::next(state) % static_cast<std::uint64_t>(halls));
            if (std::find(chosen.begin(), chosen.end(), hall) != chosen.end()) continue;
            if (p < sought && std::find(taken.begin(), taken.end(), hall) != taken.end()) continue;
            chosen.push_back(hall);
        }
        if (p < sought) taken.insert(taken.end(), chosen.begin(), chosen.end());
        out.candidates.push_back(std::move(chosen));
    }
    std::ostringstream text;
    text << "(define (problem videocall-" << halls << "x" << patients << ") (:domain videocall-generated)\n"
         << "  (:objects";
    for (int h = 0; h < halls; ++h) text << (h % 16 == 0 ? "\n   " : " ") << "hall" << h;
    text << " - point";
    for (int p = 0; p < patients; ++p) text << (p % 16 == 0 ? "\n   " : " ") << "patient" << p;
    text << " - patient)\n  (:init (robot_at charging_base)";
    for (int p = 0; p < sought; ++p) text << " (current_patient patient" << p << ")";
    for (int p = 0; p < patients; ++p) {
        text << "\n   ";
        for (const int hall : out.candidates[static_cast<std::size_t>(p)])
            text << " (in_hall patient" << p << " hall" << hall << ")";
    }
    text << ")\n  (:goal (and";
    for (int p = 0; p < sought; ++p) text << " (attended patient" << p << ")";
    text << " (robot_at charging_base))))\n";
    out.problem = text.str();
    out.optimal_length = 6 * static_cast<std::size_t>(sought) + 2;
    return out;
}

}  // namespace optio::bench
