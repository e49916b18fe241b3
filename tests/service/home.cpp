#include "home.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

#include "robot/sim/scenario.h"

namespace optio::service::testing {

namespace fs = std::filesystem;

std::string source_dir() {
    return OPTIO_SOURCE_DIR;
}

void add_talker_profile(const fs::path& home) {
    fs::copy(home / "robots" / "clarc", home / "robots" / "talker", fs::copy_options::recursive);
    std::ofstream(home / "robots" / "talker" / "LowActions.csv")
        << "name,parameters,description\nsay,speech,Say a text\nprint,text,Console\nplaySound,,Sound\n";
    std::ofstream(home / "robots" / "talker" / "robot.yaml")
        << "name: talker\nlink:\n  default_timeout: 30s\n";
}

fs::path make_home(const std::string& name, const std::string& service_yaml) {
    const auto root =
        fs::temp_directory_path() / ("optio-service-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "usecases");
    fs::create_directories(root / "robots");
    const fs::path examples = fs::path(source_dir()) / "examples";
    for (const auto* id : {"announcer", "videocall", "reminder", "charge"})
        fs::copy_file(examples / "usecases" / (std::string(id) + ".yaml"),
                      root / "usecases" / (std::string(id) + ".yaml"));
    fs::copy(examples / "robots" / "clarc", root / "robots" / "clarc", fs::copy_options::recursive);
    std::ofstream(root / "service.yaml") << service_yaml;
    return root;
}

SimRobot::SimRobot(robot::Clock& clock, const std::string& scenario_yaml) {
    auto scenario = robot::sim::read_scenario(scenario_yaml, "test scenario");
    if (!scenario.ok()) throw std::runtime_error(scenario.diagnostics().items().front().message);
    sim = std::make_unique<robot::sim::SimulatedRobot>(clock, std::move(scenario).value());
    link = std::make_unique<robot::SimLink>(*sim);
}

void EventLog::attach(Service& service) {
    service.subscribe([this](const ServiceEvent& event) { events.push_back(event); });
}

std::vector<std::string> EventLog::of(const std::string& kind) const {
    std::vector<std::string> out;
    for (const auto& event : events)
        if (event.kind == kind) out.push_back(event.message);
    return out;
}

std::string EventLog::text() const {
    std::string out;
    for (const auto& event : events) out += "[" + event.kind + "] " + event.message + "\n";
    return out;
}

int EventLog::find(const std::string& kind, const std::string& part) const {
    for (std::size_t i = 0; i < events.size(); ++i)
        if (events[i].kind == kind && events[i].message.find(part) != std::string::npos)
            return static_cast<int>(i);
    return -1;
}

std::unique_ptr<Service> open_service(const fs::path& home, robot::Clock& clock, EventLog* log) {
    ServiceOptions options;
    options.project = home;
    options.epoch = DAY;
    auto opened = Service::open(options, clock);
    if (!opened.ok()) {
        std::cerr << format_diagnostics(opened.diagnostics());
        return nullptr;
    }
    auto service = std::move(opened).value();
    if (log) log->attach(*service);
    return service;
}

bool add_robot(Service& service, const std::string& name, robot::RobotLink& link, const fs::path& home,
               const std::string& profile) {
    const auto added = service.add_robot({name, &link, (home / "robots" / profile).string()});
    if (!added.ok()) std::cerr << format_diagnostics(added.diagnostics());
    return added.ok();
}

}  // namespace optio::service::testing
