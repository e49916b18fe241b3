// core/file.h: whole-file reading and its located failures, on real files.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/file.h"

namespace optio {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary directory, removed afterwards.
class Scratch {
public:
    Scratch() {
        const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        path_ = fs::temp_directory_path() /
                ("optio_core_file_" + std::to_string(::getpid()) + "_" + std::to_string(stamp));
        fs::create_directories(path_);
    }
    ~Scratch() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    [[nodiscard]] fs::path write(const std::string& name, const std::string& content) const {
        const fs::path file = path_ / name;
        std::ofstream(file, std::ios::binary) << content;
        return file;
    }
    [[nodiscard]] const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

Diagnostic only_error(const Result<std::string>& result) {
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().size(), 1u);
    return result.diagnostics().items().at(0);
}

TEST(ReadTextFile, ReadsEveryByteOfARegularFile) {
    const Scratch scratch;
    std::string content = "(define (domain d))\r\n";
    content += std::string("\0\x01\xff", 3);  // binary bytes survive: the readers judge them
    content += std::string(100'000, 'x');     // bigger than one read chunk
    const auto text = read_text_file(scratch.write("a.pddl", content), "test.missing-file");
    ASSERT_TRUE(text.ok()) << format_diagnostics(text.diagnostics());
    EXPECT_EQ(*text, content);
    EXPECT_TRUE(text.diagnostics().empty());
}

TEST(ReadTextFile, EmptyFileIsAnEmptyText) {
    const Scratch scratch;
    const auto text = read_text_file(scratch.write("empty.yaml", ""), "test.missing-file");
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, "");
}

TEST(ReadTextFile, FileWithoutASizeIsReadToTheEnd) {
    // /proc files report size 0 but have content: the size is only a hint.
    const auto text = read_text_file("/proc/self/status", "test.missing-file");
    ASSERT_TRUE(text.ok()) << format_diagnostics(text.diagnostics());
    EXPECT_NE(text->find("Pid:"), std::string::npos);
}

TEST(ReadTextFile, MissingFileNamesThePathAndTheReason) {
    const Scratch scratch;
    const fs::path path = scratch.path() / "no_such.rules";
    const Diagnostic d = only_error(read_text_file(path, "rules.missing-file", "rules file"));
    EXPECT_EQ(d.code, "rules.missing-file");
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.span.file, path.string());
    EXPECT_EQ(d.element, "missing");
    EXPECT_EQ(d.message, "cannot read rules file '" + path.string() + "': no such file");
    // Through a regular file as if it were a folder: also missing (ENOTDIR).
    const fs::path through = scratch.write("plain.txt", "x") / "inner.csv";
    EXPECT_EQ(only_error(read_text_file(through, "csv.missing-file")).element, "missing");
    EXPECT_EQ(only_error(read_text_file("", "csv.missing-file")).message,
              "cannot read file '': no file name given");
}

TEST(ReadTextFile, DirectoryIsRefusedNotReadAsEmpty) {
    const Scratch scratch;
    const Diagnostic d = only_error(read_text_file(scratch.path(), "usecase.missing-file", "use case file"));
    EXPECT_EQ(d.code, "usecase.missing-file");
    EXPECT_EQ(d.element, "directory");
    EXPECT_EQ(d.span.file, scratch.path().string());
    EXPECT_NE(d.message.find("it is a directory, not a file"), std::string::npos) << d.message;
}

TEST(ReadTextFile, ReadErrorIsUnreadable) {
    // Reading one's own memory from address 0 fails with EIO on every Linux, even for root
    // (a permission test would pass silently when the tests run as root).
    const Diagnostic d = only_error(read_text_file("/proc/self/mem", "pddl.file-not-readable", "PDDL file"));
    EXPECT_EQ(d.code, "pddl.file-not-readable");
    EXPECT_EQ(d.element, "unreadable");
    EXPECT_EQ(d.message.rfind("cannot read PDDL file '/proc/self/mem': ", 0), 0u) << d.message;
}

TEST(ReadTextFile, PermissionDeniedIsUnreadable) {
    if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
    const Scratch scratch;
    const fs::path path = scratch.write("secret.csv", "a,b\n");
    fs::permissions(path, fs::perms::none);
    const Diagnostic d = only_error(read_text_file(path, "csv.missing-file", "CSV file"));
    EXPECT_EQ(d.element, "unreadable");
    EXPECT_NE(d.message.find("Permission denied"), std::string::npos) << d.message;
}

}  // namespace
}  // namespace optio
