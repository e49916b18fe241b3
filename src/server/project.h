// A studio project: one folder holding use case files and robot profiles.
//
//   PROJECT/usecases/<id>.yaml        one use case per file
//   PROJECT/robots/<name>/<file>.csv  a robot profile: its catalogues
//
// Every path is built from a validated name (letters, digits, '_' and '-'),
// then canonicalised and checked to lie inside the project folder, so no
// request can reach outside it (no '..', no absolute paths, no symlink out).
// Saves are atomic (temporary file in the same folder, then rename) and carry
// a revision, the content hash of the file: a save based on a stale revision
// is refused with a conflict that names both revisions. The check and the
// rename run under an advisory lock on PROJECT/.optio.lock, so the revision
// check also holds between studios (processes) sharing the folder.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace optio::server {

// Thrown by Project; the API turns it into an HTTP error response.
class ProjectError : public std::runtime_error {
public:
    ProjectError(int status, std::string code, const std::string& message, std::string current_revision = "")
        : std::runtime_error(message),
          status_(status),
          code_(std::move(code)),
          current_revision_(std::move(current_revision)) {}
    [[nodiscard]] int status() const { return status_; }
    [[nodiscard]] const std::string& code() const { return code_; }
    [[nodiscard]] const std::string& current_revision() const { return current_revision_; }

private:
    int status_;
    std::string code_;
    std::string current_revision_;
};

// Content hash of a file's bytes, as a short hex string ("" for "no file").
[[nodiscard]] std::string revision_of(const std::string& content);

// Names usable as use case ids, robot names and catalogue file names.
[[nodiscard]] bool is_valid_name(const std::string& name);
[[nodiscard]] bool is_valid_file_name(const std::string& name);

struct StoredFile {
    std::string name;  // use case id, robot name or catalogue file name
    std::string content;
    std::string revision;
};

struct FileEntry {
    std::string name;
    std::string revision;
    std::uintmax_t size = 0;
};

struct RobotEntry {
    std::string name;
    std::vector<FileEntry> files;
};

class Project {
public:
    // Creates the folder (and its usecases/ and robots/ subfolders) if missing.
    explicit Project(const std::filesystem::path& root);

    [[nodiscard]] const std::filesystem::path& root() const { return root_; }

    // Use cases.
    [[nodiscard]] std::vector<FileEntry> list_use_cases() const;
    [[nodiscard]] StoredFile read_use_case(const std::string& id) const;
    [[nodiscard]] bool has_use_case(const std::string& id) const;
    // Creates a new file; 409 if it exists.
    StoredFile create_use_case(const std::string& id, const std::string& content);
    // Replaces the file if its current revision equals base_revision; 409 otherwise.
    StoredFile save_use_case(const std::string& id, const std::string& content,
                             const std::string& base_revision);
    StoredFile rename_use_case(const std::string& id, const std::string& new_id);
    // base_revision may be empty (delete whatever is there).
    void delete_use_case(const std::string& id, const std::string& base_revision);

    // Robot profiles.
    [[nodiscard]] std::vector<RobotEntry> list_robots() const;
    [[nodiscard]] bool has_robot(const std::string& name) const;
    [[nodiscard]] std::vector<StoredFile> read_robot(const std::string& name) const;
    void create_robot(const std::string& name, const std::map<std::string, std::string>& files);
    void rename_robot(const std::string& name, const std::string& new_name);
    void delete_robot(const std::string& name);
    // base_revision empty: create or overwrite; otherwise must match.
    StoredFile write_robot_file(const std::string& robot, const std::string& file, const std::string& content,
                                const std::string& base_revision);
    // Strict: replaces the file only while its revision is base_revision, "" meaning
    // the file must not exist yet (a catalogue saved from the studio); 409 otherwise.
    StoredFile replace_robot_file(const std::string& robot, const std::string& file,
                                  const std::string& content, const std::string& base_revision);
    void delete_robot_file(const std::string& robot, const std::string& file);
    [[nodiscard]] std::filesystem::path robot_dir(const std::string& name) const;

private:
    [[nodiscard]] std::filesystem::path use_case_path(const std::string& id) const;
    [[nodiscard]] std::filesystem::path robot_file_path(const std::string& robot,
                                                        const std::string& file) const;
    // Resolves symlinks and checks the result lies inside the project.
    [[nodiscard]] std::filesystem::path inside(const std::filesystem::path& path) const;
    // Writes a robot file under the locks; checks the revision unless `any_revision`.
    StoredFile write_robot_file_checked(const std::string& robot, const std::string& file,
                                        const std::string& content, const std::string& base_revision,
                                        bool any_revision);

    std::filesystem::path root_;
    mutable std::mutex mutex_;  // serialises check-then-write sequences
};

// The advisory lock file in a project's root (flock; released when closed).
inline constexpr const char* LOCK_FILE_NAME = ".optio.lock";

// Holds the project's cross-process lock for its lifetime; throws ProjectError.
class ProjectLock {
public:
    explicit ProjectLock(const std::filesystem::path& root);
    ~ProjectLock();
    ProjectLock(const ProjectLock&) = delete;
    ProjectLock& operator=(const ProjectLock&) = delete;

private:
    int fd_ = -1;
};

// A killed save leaves its temporary file (".NAME.tmp-*"); Project removes
// those older than this at start-up, unless a save still holds them.
inline constexpr std::chrono::seconds STALE_TEMPORARY_AGE{60};
// Removes stale temporary files under usecases/ and robots/*/; returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& root, std::chrono::seconds min_age);

// Reads a whole file; throws ProjectError 404 if missing.
[[nodiscard]] std::string read_file_text(const std::filesystem::path& path);
// Writes atomically: temporary file beside the target, fsync, rename.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace optio::server
