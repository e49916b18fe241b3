// Bundle downloads: a ZIP that standard tools open.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "server/zip.h"
#include "studio_fixture.h"

namespace optio::server {
namespace {

TEST(Zip, Crc32MatchesTheStandardCheckValue) {
    EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
    EXPECT_EQ(crc32(""), 0u);
}

TEST(Zip, PythonsZipfileReadsItBack) {
    const auto dir = testing::make_temp_dir("optio-zip");
    const std::string archive = write_zip({{"announcer/domain.pddl", "(define (domain announcer))\n"},
                                           {"announcer/rules/high_to_low.txt", "High: move(a, b)\n"}});
    testing::write_text(dir / "bundle.zip", archive);
    const std::string command =
        "python3 -c \"import zipfile,sys; z=zipfile.ZipFile(sys.argv[1]); "
        "assert z.testzip() is None; print(','.join(z.namelist())); "
        "print(z.read('announcer/domain.pddl').decode(), end='')\" " +
        (dir / "bundle.zip").string() + " > " + (dir / "out.txt").string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(testing::read_text(dir / "out.txt"),
              "announcer/domain.pddl,announcer/rules/high_to_low.txt\n(define (domain announcer))\n");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace optio::server
