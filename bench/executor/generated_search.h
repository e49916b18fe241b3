// The search over halls of examples/usecases/search.yaml generated at any
// size, for the executor benchmarks: a use case (YAML text, compiled by the
// benchmark with the library's compiler) with `halls` halls and `patients`
// persons, each of whom may be in 3 to 5 distinct halls (static maybe_in,
// chosen by a seeded pseudo-random generator, so every build and machine
// gets the same task). One problem per sought person (the first `sought`
// persons): call that person, then go back to the charging base.
#pragma once

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace optio::bench {

struct SearchCase {
    std::vector<std::string> halls;                    // hall_001 ...
    std::vector<std::string> persons;                  // person_001 ...
    std::vector<std::vector<std::size_t>> candidates;  // per person: indices into halls
    std::vector<std::string> problems;                 // problem name per sought person (find_person_001 ...)
    std::string yaml;                                  // the use case
};

namespace search_detail {

// splitmix64: a small, well-mixed generator whose sequence is fixed by its seed.
inline std::uint64_t next(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

inline std::string numbered(const std::string& stem, std::size_t n, std::size_t count) {
    std::string digits = std::to_string(n);
    const std::size_t width = std::max<std::size_t>(3, std::to_string(count).size());
    return stem + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

}  // namespace search_detail

// halls >= 5, patients >= 1, 1 <= sought <= patients.
inline SearchCase generated_search(int halls, int patients, int sought, std::uint64_t seed = 13) {
    using search_detail::numbered;
    SearchCase out;
    for (int h = 1; h <= halls; ++h)
        out.halls.push_back(numbered("hall_", static_cast<std::size_t>(h), halls));
    for (int p = 1; p <= patients; ++p)
        out.persons.push_back(numbered("person_", static_cast<std::size_t>(p), patients));
    std::uint64_t state = seed;
    for (int p = 0; p < patients; ++p) {
        const std::size_t count = 3 + search_detail::next(state) % 3;  // 3, 4 or 5 candidate halls
        std::vector<std::size_t> chosen;
        while (chosen.size() < count) {
            const std::size_t hall = search_detail::next(state) % static_cast<std::uint64_t>(halls);
            if (std::find(chosen.begin(), chosen.end(), hall) == chosen.end()) chosen.push_back(hall);
        }
        out.candidates.push_back(chosen);
    }

    // The drawing: the same states and edges as examples/usecases/search.yaml,
    // drawn with the first hall and person (the compiler lifts them).
    const std::string& hall = out.halls.front();
    const std::string& person = out.persons.front();
    std::ostringstream y;
    y << "name: search-generated\nrobot: clarc\n"
      << "description: search over " << halls << " halls for " << patients << " persons (generated)\n"
      << "types:\n  - name: point\n  - name: person\n"
      << "objects:\n  - name: charging_base\n    type: point\n";
    for (const auto& h : out.halls) y << "  - name: " << h << "\n    type: point\n";
    for (const auto& p : out.persons) y << "  - name: " << p << "\n    type: person\n";
    y << "predicates:\n"
      << "  - name: robot_at\n    parameters: [point]\n"
      << "  - name: maybe_in\n    parameters: [person, point]\n"
      << "  - name: person_found\n    parameters: [person]\n"
      << "  - name: person_called\n    parameters: [person]\n";
    y << "states:\n"
      << "  - id: at_base\n    label: At the charging base\n    position: {x: 0, y: 0}\n"
      << "    facts:\n      - (robot_at charging_base)\n"
      << "  - id: in_hall\n    label: In a hall where the person may be\n    position: {x: 220, y: 0}\n"
      << "    facts:\n      - (robot_at " << hall << ")\n      - (maybe_in " << person << " " << hall << ")\n"
      << "  - id: found\n    label: Person found\n    position: {x: 440, y: 0}\n"
      << "    facts:\n      - (robot_at " << hall << ")\n      - (maybe_in " << person << " " << hall
      << ")\n      - (person_found " << person << ")\n"
      << "  - id: called\n    label: Person called\n    position: {x: 440, y: 160}\n"
      << "    facts:\n      - (person_called " << person << ")\n"
      << "  - id: ready_to_leave\n    label: Ready to go back\n    position: {x: 220, y: 160}\n"
      << "    facts:\n      - (robot_at " << hall << ")\n";
    y << "actions:\n"
      << "  - id: go_to_hall\n    name: move\n    source: at_base\n    target: in_hall\n"
      << "    add:\n      - (robot_at " << hall << ")\n    delete:\n      - (robot_at charging_base)\n"
      << "  - id: look\n    name: look_for\n    source: in_hall\n    target: found\n"
      << "    add:\n      - (person_found " << person << ")\n"
      << "  - id: call\n    name: call_person\n    source: found\n    target: called\n"
      << "    add:\n      - (person_called " << person << ")\n"
      << "  - id: go_back\n    name: move\n    source: ready_to_leave\n    target: at_base\n"
      << "    add:\n      - (robot_at charging_base)\n    delete:\n      - (robot_at " << hall << ")\n";
    y << "options:\n  - name: search\n    colour: \"#1f77b4\"\n    description: Look, call, go back\n"
      << "    states: [at_base, in_hall, found, called, ready_to_leave]\n"
      << "    actions: [go_to_hall, look, call, go_back]\n";
    y << "problems:\n";
    for (int s = 0; s < sought; ++s) {
        const std::string name = "find_" + out.persons[static_cast<std::size_t>(s)];
        out.problems.push_back(name);
        y << "  - name: " << name << "\n    initial:\n      - (robot_at charging_base)\n";
        for (std::size_t p = 0; p < out.persons.size(); ++p) {
            for (const auto h : out.candidates[p])
                y << "      - (maybe_in " << out.persons[p] << " " << out.halls[h] << ")\n";
        }
        y << "    goals:\n      - (person_called " << out.persons[static_cast<std::size_t>(s)]
          << ")\n      - (robot_at charging_base)\n";
    }
    y << R"Y(rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: print("MOVE TO " + $point2)
            move($point2)
    High: move(point1, point2), $point2 is charging_base
    Lows: print("MOVE TO " + $point2)
            say("rest")
            move($point2)
    High: look_for(point1, person1)
    Lows: print("LOOK_FOR " + $person1 + " IN " + $point1)
            detect_person()
    High: call_person(point1, person1)
    Lows: print("CALL " + $person1 + " IN " + $point1)
            say("call_patient")
  low_to_high: |
    If: $person_detected is false
        del(maybe_in $person $point, state_pddl)
        del(person_found $person, state_pddl)
fallback:
  goals:
    - (robot_at charging_base)
)Y";
    out.yaml = y.str();
    return out;
}

}  // namespace optio::bench
