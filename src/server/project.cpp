#include "server/project.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/text.h"

namespace optio::server {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t MAX_NAME_LENGTH = MAX_PROJECT_NAME_LENGTH;
const char* USE_CASE_DIR = "usecases";
const char* ROBOT_DIR = "robots";
const char* USE_CASE_EXTENSION = ".yaml";

[[noreturn]] void bad_name(const std::string& what, const std::string& name) {
    throw ProjectError(400, "studio.bad-name",
                       what + " '" + name.substr(0, MAX_NAME_LENGTH) +
                           "' is not a valid name: use 1 to 64 letters, digits, '_' or '-'");
}

[[noreturn]] void not_found(const std::string& what, const std::string& name) {
    throw ProjectError(404, "studio.not-found", what + " '" + name + "' does not exist in this project");
}

bool is_inside(const fs::path& path, const fs::path& root) {
    auto p = path.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++p) {
        if (p == path.end() || *p != *r) return false;
    }
    return true;
}

// flock() that retries when a signal interrupts it.
bool lock_file(int fd, int operation) {
    int rc = 0;
    do {
        rc = ::flock(fd, operation);
    } while (rc != 0 && errno == EINTR);
    return rc == 0;
}

// ".NAME.tmp-PID-N", as write_file_atomic names its temporary files.
bool is_temporary_name(const std::string& name) {
    return name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos;
}

// A temporary file left by a killed save: older than a minute and not locked
// by a save still under way (write_file_atomic holds a lock on it).
void remove_if_stale(const fs::path& path, std::chrono::seconds min_age) {
    std::error_code error;
    const auto modified = fs::last_write_time(path, error);
    if (error || fs::file_time_type::clock::now() - modified < min_age) return;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) return;
    if (lock_file(fd, LOCK_EX | LOCK_NB)) fs::remove(path, error);
    ::close(fd);
}

}  // namespace

ProjectLock::ProjectLock(const fs::path& root) {
    const fs::path path = root / LOCK_FILE_NAME;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0 || !lock_file(fd_, LOCK_EX)) {
        if (fd_ >= 0) ::close(fd_);
        throw ProjectError(500, "studio.lock-failed",
                           "cannot lock the project folder (" + path.filename().string() + ") for a save");
    }
}

ProjectLock::~ProjectLock() {
    ::close(fd_);  // closing the last descriptor releases the lock
}

std::size_t remove_stale_temporaries(const fs::path& root, std::chrono::seconds min_age) {
    std::size_t removed = 0;
    std::error_code error;
    std::vector<fs::path> folders{root / USE_CASE_DIR};
    for (const auto& entry : fs::directory_iterator(root / ROBOT_DIR, error)) {
        if (entry.is_directory(error) && !entry.is_symlink(error)) folders.push_back(entry.path());
    }
    for (const auto& folder : folders) {
        for (const auto& entry : fs::directory_iterator(folder, error)) {
            if (!is_temporary_name(entry.path().filename().string()) || !entry.is_regular_file(error))
                continue;
            remove_if_stale(entry.path(), min_age);
            if (!fs::exists(entry.path(), error)) ++removed;
        }
    }
    return removed;
}

std::string revision_of(const std::string& content) {
    // FNV-1a 64: detects concurrent edits; not a security measure.
    std::uint64_t hash = 14695981039346656037ULL;
    for (unsigned char c : content) {
        hash ^= c;
        hash *= 1099511628211ULL;
    }
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
    return buffer;
}

bool is_valid_name(const std::string& name) {
    return is_project_name(name);
}

bool is_valid_file_name(const std::string& name) {
    const auto dot = name.rfind('.');
    if (dot == std::string::npos) return false;
    const std::string stem = name.substr(0, dot);
    const std::string extension = name.substr(dot + 1);
    static const std::vector<std::string> allowed = {"csv", "yaml", "yml", "txt", "md", "json"};
    return is_valid_name(stem) && std::find(allowed.begin(), allowed.end(), extension) != allowed.end();
}

std::string read_file_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ProjectError(404, "studio.not-found", "cannot read '" + path.filename().string() + "'");
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

void write_file_atomic(const fs::path& path, const std::string& content) {
    static std::atomic<unsigned> counter{0};
    const fs::path temp = path.parent_path() / ("." + path.filename().string() + ".tmp-" +
                                                std::to_string(::getpid()) + "-" + std::to_string(counter++));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw ProjectError(500, "studio.write-failed",
                           "cannot create a temporary file for '" + path.filename().string() + "'");
    // Locked until closed, so the start-up clean-up never takes a save under way for a stale one.
    (void)lock_file(fd, LOCK_EX | LOCK_NB);
    std::size_t written = 0;
    while (written < content.size()) {
        const auto n = ::write(fd, content.data() + written, content.size() - written);
        if (n <= 0) {
            ::close(fd);
            ::unlink(temp.c_str());
            throw ProjectError(500, "studio.write-failed", "cannot write '" + path.filename().string() + "'");
        }
        written += static_cast<std::size_t>(n);
    }
    ::fsync(fd);
    ::close(fd);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        ::unlink(temp.c_str());
        throw ProjectError(500, "studio.write-failed", "cannot replace '" + path.filename().string() + "'");
    }
}

Project::Project(const fs::path& root) {
    std::error_code error;
    fs::create_directories(root, error);
    root_ = fs::canonical(root, error);
    if (error)
        throw ProjectError(500, "studio.bad-project", "cannot open project folder '" + root.string() + "'");
    fs::create_directories(root_ / USE_CASE_DIR, error);
    fs::create_directories(root_ / ROBOT_DIR, error);
    // Best effort: a read-only project opens for reading, it only cannot be saved to.
    if (::access(root_.c_str(), W_OK) == 0) {
        ProjectLock lock(root_);
        (void)remove_stale_temporaries(root_, STALE_TEMPORARY_AGE);
    }
}

fs::path Project::inside(const fs::path& path) const {
    std::error_code error;
    const fs::path resolved = fs::weakly_canonical(path, error);
    if (error || !is_inside(resolved, root_)) {
        throw ProjectError(403, "studio.outside-project",
                           "'" + path.filename().string() + "' resolves outside the project folder");
    }
    return resolved;
}

fs::path Project::use_case_path(const std::string& id) const {
    if (!is_valid_name(id)) bad_name("use case", id);
    return inside(root_ / USE_CASE_DIR / (id + USE_CASE_EXTENSION));
}

fs::path Project::robot_dir(const std::string& name) const {
    if (!is_valid_name(name)) bad_name("robot", name);
    return inside(root_ / ROBOT_DIR / name);
}

fs::path Project::robot_file_path(const std::string& robot, const std::string& file) const {
    if (!is_valid_file_name(file)) {
        throw ProjectError(400, "studio.bad-name",
                           "catalogue file '" + file.substr(0, MAX_NAME_LENGTH) +
                               "' is not a valid name: use letters, digits, '_' or '-' and one of the "
                               "extensions .csv, .yaml, .yml, .txt, .md, .json");
    }
    return inside(robot_dir(robot) / file);
}

std::vector<FileEntry> Project::list_use_cases() const {
    std::vector<FileEntry> entries;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(root_ / USE_CASE_DIR, error)) {
        const auto& path = entry.path();
        if (path.extension() != USE_CASE_EXTENSION) continue;
        const std::string id = path.stem().string();
        if (!is_valid_name(id)) continue;
        try {
            const auto resolved = inside(path);
            const std::string content = read_file_text(resolved);
            entries.push_back({id, revision_of(content), content.size()});
        } catch (const ProjectError&) {
            continue;  // a symlink out of the project is not listed
        }
    }
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    return entries;
}

bool Project::has_use_case(const std::string& id) const {
    std::error_code error;
    return fs::is_regular_file(use_case_path(id), error);
}

StoredFile Project::read_use_case(const std::string& id) const {
    const auto path = use_case_path(id);
    std::error_code error;
    if (!fs::is_regular_file(path, error)) not_found("use case", id);
    std::string content = read_file_text(path);
    std::string revision = revision_of(content);
    return {id, std::move(content), std::move(revision)};
}

StoredFile Project::create_use_case(const std::string& id, const std::string& content) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto path = use_case_path(id);
    std::error_code error;
    if (fs::exists(fs::symlink_status(path, error))) {
        throw ProjectError(409, "studio.exists", "a use case named '" + id + "' already exists",
                           revision_of(read_file_text(path)));
    }
    write_file_atomic(path, content);
    return {id, content, revision_of(content)};
}

StoredFile Project::save_use_case(const std::string& id, const std::string& content,
                                  const std::string& base_revision) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto path = use_case_path(id);
    std::error_code error;
    if (!fs::is_regular_file(path, error)) not_found("use case", id);
    const std::string current = revision_of(read_file_text(path));
    if (current != base_revision) {
        throw ProjectError(409, "studio.conflict",
                           "use case '" + id + "' was saved elsewhere since revision " + base_revision +
                               " (now " + current + "); reload it or save under another name",
                           current);
    }
    write_file_atomic(path, content);
    return {id, content, revision_of(content)};
}

StoredFile Project::rename_use_case(const std::string& id, const std::string& new_id) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto from = use_case_path(id);
    const auto to = use_case_path(new_id);
    std::error_code error;
    if (!fs::is_regular_file(from, error)) not_found("use case", id);
    if (fs::exists(fs::symlink_status(to, error))) {
        throw ProjectError(409, "studio.exists", "a use case named '" + new_id + "' already exists");
    }
    fs::rename(from, to, error);
    if (error)
        throw ProjectError(500, "studio.write-failed", "cannot rename '" + id + "': " + error.message());
    std::string content = read_file_text(to);
    std::string revision = revision_of(content);
    return {new_id, std::move(content), std::move(revision)};
}

void Project::delete_use_case(const std::string& id, const std::string& base_revision) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto path = use_case_path(id);
    std::error_code error;
    if (!fs::is_regular_file(path, error)) not_found("use case", id);
    if (!base_revision.empty()) {
        const std::string current = revision_of(read_file_text(path));
        if (current != base_revision) {
            throw ProjectError(409, "studio.conflict",
                               "use case '" + id + "' changed since revision " + base_revision + " (now " +
                                   current + "); reload it before deleting",
                               current);
        }
    }
    fs::remove(path, error);
    if (error)
        throw ProjectError(500, "studio.write-failed", "cannot delete '" + id + "': " + error.message());
}

std::vector<RobotEntry> Project::list_robots() const {
    std::vector<RobotEntry> robots;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(root_ / ROBOT_DIR, error)) {
        const std::string name = entry.path().filename().string();
        if (!is_valid_name(name) || !entry.is_directory(error)) continue;
        try {
            const auto dir = inside(entry.path());
            RobotEntry robot{name, {}};
            for (const auto& file : fs::directory_iterator(dir, error)) {
                const std::string file_name = file.path().filename().string();
                if (!is_valid_file_name(file_name) || !file.is_regular_file(error)) continue;
                const std::string content = read_file_text(inside(file.path()));
                robot.files.push_back({file_name, revision_of(content), content.size()});
            }
            std::sort(robot.files.begin(), robot.files.end(),
                      [](const auto& a, const auto& b) { return a.name < b.name; });
            robots.push_back(std::move(robot));
        } catch (const ProjectError&) {
            continue;
        }
    }
    std::sort(robots.begin(), robots.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    return robots;
}

bool Project::has_robot(const std::string& name) const {
    std::error_code error;
    return fs::is_directory(robot_dir(name), error);
}

std::vector<StoredFile> Project::read_robot(const std::string& name) const {
    const auto dir = robot_dir(name);
    std::error_code error;
    if (!fs::is_directory(dir, error)) not_found("robot", name);
    std::vector<StoredFile> files;
    for (const auto& file : fs::directory_iterator(dir, error)) {
        const std::string file_name = file.path().filename().string();
        if (!is_valid_file_name(file_name) || !file.is_regular_file(error)) continue;
        try {
            std::string content = read_file_text(inside(file.path()));
            std::string revision = revision_of(content);
            files.push_back({file_name, std::move(content), std::move(revision)});
        } catch (const ProjectError&) {
            continue;
        }
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    return files;
}

void Project::create_robot(const std::string& name, const std::map<std::string, std::string>& files) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto dir = robot_dir(name);
    std::error_code error;
    if (fs::exists(fs::symlink_status(dir, error))) {
        throw ProjectError(409, "studio.exists", "a robot named '" + name + "' already exists");
    }
    for (const auto& [file, content] : files) (void)robot_file_path(name, file);  // validate all first
    fs::create_directories(dir, error);
    if (error) throw ProjectError(500, "studio.write-failed", "cannot create robot '" + name + "'");
    for (const auto& [file, content] : files) write_file_atomic(dir / file, content);
}

void Project::rename_robot(const std::string& name, const std::string& new_name) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto from = robot_dir(name);
    const auto to = robot_dir(new_name);
    std::error_code error;
    if (!fs::is_directory(from, error)) not_found("robot", name);
    if (fs::exists(fs::symlink_status(to, error))) {
        throw ProjectError(409, "studio.exists", "a robot named '" + new_name + "' already exists");
    }
    fs::rename(from, to, error);
    if (error) throw ProjectError(500, "studio.write-failed", "cannot rename robot '" + name + "'");
}

void Project::delete_robot(const std::string& name) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto dir = robot_dir(name);
    std::error_code error;
    if (!fs::is_directory(dir, error)) not_found("robot", name);
    fs::remove_all(dir, error);
    if (error) throw ProjectError(500, "studio.write-failed", "cannot delete robot '" + name + "'");
}

StoredFile Project::write_robot_file(const std::string& robot, const std::string& file,
                                     const std::string& content, const std::string& base_revision) {
    return write_robot_file_checked(robot, file, content, base_revision, base_revision.empty());
}

StoredFile Project::replace_robot_file(const std::string& robot, const std::string& file,
                                       const std::string& content, const std::string& base_revision) {
    return write_robot_file_checked(robot, file, content, base_revision, false);
}

StoredFile Project::write_robot_file_checked(const std::string& robot, const std::string& file,
                                             const std::string& content, const std::string& base_revision,
                                             bool any_revision) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto dir = robot_dir(robot);
    std::error_code error;
    if (!fs::is_directory(dir, error)) not_found("robot", robot);
    const auto path = robot_file_path(robot, file);
    if (!any_revision) {
        const std::string current = fs::is_regular_file(path, error) ? revision_of(read_file_text(path)) : "";
        if (current != base_revision) {
            const std::string what = "catalogue '" + file + "' of robot '" + robot + "'";
            throw ProjectError(409, "studio.conflict",
                               base_revision.empty()
                                   ? what + " was created elsewhere (revision " + current + "); reload it"
                                   : what + " changed since revision " + base_revision + " (now " +
                                         (current.empty() ? "deleted" : current) + "); reload it",
                               current);
        }
    }
    write_file_atomic(path, content);
    return {file, content, revision_of(content)};
}

void Project::delete_robot_file(const std::string& robot, const std::string& file) {
    std::lock_guard lock(mutex_);
    ProjectLock across_processes(root_);
    const auto path = robot_file_path(robot, file);
    std::error_code error;
    if (!fs::is_regular_file(path, error)) not_found("catalogue", robot + "/" + file);
    fs::remove(path, error);
}

}  // namespace optio::server
