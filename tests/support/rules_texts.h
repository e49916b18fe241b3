// Rules blocks as a person writes them (comments, blank lines, continuation
// lines at odd columns), for the tests that a use case's rules keep their
// bytes: through the use case reader and writer (tests/usecase) and through a
// save in the studio (tests/server).
#pragma once

#include <cstddef>
#include <string>

namespace optio::testing {

// Figure 11 with comments, and the menu rule after a blank line and a comment.
inline constexpr const char* COMMENTED_HIGH_TO_LOW = R"(# Figure 11, with comments the writers must keep
High: move(point1, point2)
Lows: print("MOVE TO " + $point2)   # the trace line
   move($point2)

# at the base the robot rests first
High: move(point1, point2), $point2 is charging_base
Lows: print("MOVE TO " + $point2)
          say("rest")
  move($point2)

# the menu
High: say_menu(point)
Lows: print("SAY_MENU " + $point)  # the menu
        say("menu")
)";

// Figure 8 with a comment.
inline constexpr const char* COMMENTED_LOW_TO_HIGH = R"(# Figure 8
If: $call_cancelled is true
    add(call_cancelled $patient, state_pddl)
)";

// The lines of `text`, each indented by `spaces` (empty lines stay empty).
inline std::string indented(const std::string& text, std::size_t spaces) {
    std::string out;
    std::size_t begin = 0;
    while (begin < text.size()) {
        const std::size_t end = text.find('\n', begin);
        const std::string line = text.substr(begin, end - begin);
        out += (line.empty() ? "" : std::string(spaces, ' ') + line) + "\n";
        begin = end + 1;
    }
    return out;
}

// The use case `announcer` of robot `clarc` with these rules blocks ("" for
// none), indented by six as a person might (the use case writer indents by four).
inline std::string use_case_with_rules(const std::string& high_to_low, const std::string& low_to_high = {}) {
    std::string text = "name: announcer\nrobot: clarc\nrules:\n";
    if (!high_to_low.empty()) text += "  high_to_low: |\n" + indented(high_to_low, 6);
    if (!low_to_high.empty()) text += "  low_to_high: |\n" + indented(low_to_high, 6);
    return text;
}

}  // namespace optio::testing
