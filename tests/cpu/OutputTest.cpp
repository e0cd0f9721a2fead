// Output files: written whole or not at all, and an unwritable path found before any work.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <iterator>

#include "cpu/Image.h"
#include "support/GltfWriter.h"

using namespace svogi;

namespace {
std::vector<unsigned char> readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST(Output, ANewFileReplacesTheOldOneWhole) {
    const auto file = test::testOutputDir("output") / "replace.bin";
    cpu::writeFileAtomically(file, std::vector<unsigned char>(100, 1));
    cpu::writeFileAtomically(file, std::vector<unsigned char>(10, 2));
    EXPECT_EQ(readAll(file), std::vector<unsigned char>(10, 2));
}

// A write that fails part-way (here: past the process's file-size limit, as a full disk would) is an error
// naming the file, and the earlier image stays as it was; no temporary file is left behind.
TEST(Output, AFailedWriteLeavesTheEarlierFileWhole) {
    const auto dir = test::testOutputDir("output/failed");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto file = dir / "image.png";
    cpu::Image8 small;
    small.width = small.height = 2;
    small.rgba.assign(16, 200);
    cpu::writePng(file, small);
    const auto before = readAll(file);
    ASSERT_FALSE(before.empty());

    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = old;
    limited.rlim_cur = 256;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
    std::string error;
    try {
        cpu::writeFileAtomically(file, std::vector<unsigned char>(64 * 1024, 7));
    } catch (const std::runtime_error& e) {
        error = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);

    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
    EXPECT_EQ(readAll(file), before);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u) << "a temporary file was left behind";
}

TEST(Output, AnUnwritablePathIsFoundBeforeAnyWork) {
    EXPECT_THROW(cpu::checkWritable("/proc/svogi-cannot-be-here/x.png"), std::runtime_error);
    const auto dir = test::testOutputDir("output");
    EXPECT_THROW(cpu::checkWritable(dir), std::runtime_error);  // a folder, not a file
    EXPECT_NO_THROW(cpu::checkWritable(dir / "new" / "x.png"));
}
