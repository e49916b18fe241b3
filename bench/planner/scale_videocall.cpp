// Writes the use-case-scale videocall (scale_videocall.h) as PDDL files:
//   bench_planner_scale_videocall HALLS PATIENTS OUT_DIR [HALLS_PER_PATIENT [SOUGHT]]
// gives OUT_DIR/domain.pddl and OUT_DIR/problem.pddl and prints the length of a
// shortest plan. bench/planner/scale.py runs the planners on them.
#include "scale_videocall.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

bool write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    return static_cast<bool>(out);
}

int positive(const char* text) {
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    return (end != text && *end == '\0' && value > 0 && value < 1000000) ? static_cast<int>(value) : 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4 || argc > 6) {
        std::cerr << "usage: " << argv[0] << " HALLS PATIENTS OUT_DIR [HALLS_PER_PATIENT [SOUGHT]]\n";
        return 2;
    }
    const int halls = positive(argv[1]);
    const int patients = positive(argv[2]);
    const int per_patient = argc > 4 ? positive(argv[4]) : 3;
    const int sought = argc > 5 ? positive(argv[5]) : 3;
    if (halls == 0 || patients == 0 || per_patient == 0 || sought == 0 ||
        halls < per_patient * std::min(sought, patients)) {
        std::cerr << "error: HALLS, PATIENTS, HALLS_PER_PATIENT and SOUGHT are positive integers and "
                     "HALLS >= HALLS_PER_PATIENT * min(SOUGHT, PATIENTS)\n";
        return 2;
    }
    const auto task = optio::bench::scale_videocall(halls, patients, per_patient, sought);
    const std::filesystem::path dir = argv[3];
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error || !write_file(dir / "domain.pddl", task.domain) ||
        !write_file(dir / "problem.pddl", task.problem)) {
        std::cerr << "error: cannot write the PDDL files into " << dir.string() << "\n";
        return 1;
    }
    std::cout << task.optimal_length << "\n";
    return 0;
}
