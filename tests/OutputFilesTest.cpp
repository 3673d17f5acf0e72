// CPU test of the output rules (output_files.h): what a path names is never destroyed, a set of outputs is
// all or nothing until its first rename, and a temporary fits any file name the folder accepts.
#include "io/output_files.h"

#include <gtest/gtest.h>

#include <climits>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A scratch folder per test: every file, link, FIFO and device node is made here, never in /dev.
class OutputFilesTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("slc_output_files_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    // Everything in the folder but `expected`: a temporary left behind shows here.
    void expectOnly(std::initializer_list<const char*> expected) {
        std::set<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
        EXPECT_EQ(names, std::set<std::string>(expected.begin(), expected.end()));
    }
    fs::path dir;
};

TEST_F(OutputFilesTest, ASymlinkStaysALinkAndItsTargetIsWritten) {
    writeText(dir / "target", "old");
    fs::create_symlink("target", dir / "link");
    engine::writeOutputFile((dir / "link").string(), "new");
    EXPECT_TRUE(fs::is_symlink(dir / "link"));
    EXPECT_EQ(readAll(dir / "target"), "new");
    // A dangling link: its target is created, the link kept.
    fs::create_symlink("later", dir / "dangling");
    engine::writeOutputFile((dir / "dangling").string(), "made");
    EXPECT_TRUE(fs::is_symlink(dir / "dangling"));
    EXPECT_EQ(readAll(dir / "later"), "made");
    expectOnly({"target", "link", "dangling", "later"});
}

TEST_F(OutputFilesTest, AFifoStaysAFifoAndItsReaderGetsTheBytes) {
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::string received;
    std::thread reader([&] { received = readAll(fifo); });
    engine::writeOutputFile(fifo.string(), "through the pipe");
    reader.join();
    EXPECT_EQ(received, "through the pipe");
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(engine::planOutput(fifo.string()).write, engine::OutputWrite::InPlace);
    expectOnly({"fifo"});
}

TEST_F(OutputFilesTest, ACharacterDeviceStaysADevice) {
    if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
    const fs::path null = dir / "null";
    ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);  // the null device's numbers
    engine::OutputSet set;
    set.set(set.plan(null.string()), "stats");
    set.set(set.plan(null.string()), "image");  // two outputs may share a device
    set.commit();
    EXPECT_TRUE(fs::is_character_file(null));
    expectOnly({"null"});
}

TEST_F(OutputFilesTest, AnExistingFileKeepsItsModeAndHardLinksStayLinked) {
    const fs::path privateFile = dir / "private";
    writeText(privateFile, "old");
    ASSERT_EQ(::chmod(privateFile.c_str(), 0600), 0);
    engine::writeOutputFile(privateFile.string(), "new");
    struct stat st;
    ASSERT_EQ(::stat(privateFile.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0600u);
    EXPECT_EQ(readAll(privateFile), "new");

    writeText(dir / "a", "old");
    fs::create_hard_link(dir / "a", dir / "b");
    EXPECT_EQ(engine::planOutput((dir / "a").string()).write, engine::OutputWrite::InPlace);
    engine::writeOutputFile((dir / "a").string(), "shared");
    EXPECT_EQ(readAll(dir / "b"), "shared");
    EXPECT_EQ(fs::hard_link_count(dir / "a"), 2u);
    expectOnly({"private", "a", "b"});
}

TEST_F(OutputFilesTest, ALongNameGetsATemporaryThatFits) {
    const long nameMax = ::pathconf(dir.c_str(), _PC_NAME_MAX);
    const std::string name(std::size_t(nameMax > 0 ? nameMax : NAME_MAX), 'n');  // the longest name allowed
    engine::writeOutputFile((dir / name).string(), "long");
    EXPECT_EQ(readAll(dir / name), "long");
    const std::string temporary = engine::temporaryPath((dir / name).string(), 12345, nameMax);
    EXPECT_LE(fs::path(temporary).filename().string().size(), name.size());
    EXPECT_EQ(fs::path(temporary).parent_path(), dir);
    expectOnly({name.c_str()});
}

TEST_F(OutputFilesTest, WhatCannotBeAnOutputIsRefusedWhenPlanned) {
    fs::create_directories(dir / "folder");
    for (const std::string& path :
         {(dir / "folder").string(), (dir / "missing" / "x").string(), std::string(), dir.string() + "/"}) {
        try {
            engine::planOutput(path);
            ADD_FAILURE() << "'" << path << "' accepted";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
        }
    }
    fs::create_symlink("loop", dir / "loop");
    EXPECT_THROW(engine::planOutput((dir / "loop").string()), std::runtime_error);
    engine::OutputSet set;
    set.plan((dir / "same").string());
    EXPECT_THROW(set.plan((dir / "." / "same").string()), std::runtime_error);
}

// A failure while the temporaries are written (here the file-size limit, SIGXFSZ ignored so the write fails
// with EFBIG) leaves every old output as it was, the one that fitted too, and no temporary behind.
TEST_F(OutputFilesTest, ASetThatFailsBeforeItsFirstRenameReplacesNothing) {
    writeText(dir / "small", "old small");
    writeText(dir / "large", "old large");
    engine::OutputSet set;
    set.set(set.plan((dir / "small").string()), "new");
    set.set(set.plan((dir / "large").string()), std::string(1 << 16, 'x'));
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old;
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit limited = old;
    limited.rlim_cur = 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
    std::string message;
    try {
        set.commit();
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    EXPECT_NE(message.find((dir / "large").string()), std::string::npos) << message;
    EXPECT_NE(message.find("nothing was replaced"), std::string::npos) << message;
    EXPECT_EQ(readAll(dir / "small"), "old small");
    EXPECT_EQ(readAll(dir / "large"), "old large");
    expectOnly({"small", "large"});
}

}  // namespace
