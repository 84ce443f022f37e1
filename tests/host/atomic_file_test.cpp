#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace rtplan::host {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("rtplan_atomic_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(AtomicFile, WritesContentAndCreatesDirectories) {
  const fs::path d = temp_dir();
  write_file_atomic((d / "a/b/out.txt").string(), "hello\n");
  std::ifstream in(d / "a/b/out.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "hello\n");
  // Replacing keeps no temporary file behind.
  write_file_atomic((d / "a/b/out.txt").string(), "second");
  int files = 0;
  for (const auto& e : fs::directory_iterator(d / "a/b")) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  fs::remove_all(d);
}

TEST(AtomicFile, UnwritableTargetGivesClearErrorAndKeepsOldFile) {
  if (::geteuid() == 0) {
    // root ignores permissions: use a path whose parent is a regular file instead.
    const fs::path d = temp_dir();
    fs::create_directories(d);
    std::ofstream(d / "plain") << "x";
    try {
      write_file_atomic((d / "plain/out.txt").string(), "data");
      FAIL() << "expected an OutputError";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("plain/out.txt"), std::string::npos) << e.what();
    }
    fs::remove_all(d);
    return;
  }
  EXPECT_THROW(write_file_atomic("/proc/rtplan_cannot_write/x", "data"), OutputError);
}

TEST(AtomicFile, FullDiskIsAnErrorAndLeavesNoFile) {
  // A file-size limit makes write() fail with EFBIG as a full disk fails with ENOSPC.
  const fs::path d = temp_dir();
  fs::create_directories(d);
  write_file_atomic((d / "out.txt").string(), "old content");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_file_atomic((d / "out.txt").string(), std::string(1 << 20, 'x'));
  } catch (const OutputError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("out.txt: write failed"), std::string::npos) << e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  // The old file is intact and no temporary file is left behind.
  std::ifstream in(d / "out.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "old content");
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  fs::remove_all(d);
}

// Issue 19 item 2: the rename must not replace what the path names.
TEST(AtomicFile, ASymlinkIsFollowedAndStaysALink) {
  const fs::path d = temp_dir();
  fs::create_directories(d / "real");
  fs::create_symlink("real/target.txt", d / "link.txt");  // dangling: the target is created
  write_file_atomic((d / "link.txt").string(), "through the link");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.txt")));
  std::ifstream in(d / "real/target.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "through the link");
  write_file_atomic((d / "link.txt").string(), "again");  // an existing target, replaced atomically
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.txt")));
  EXPECT_EQ(fs::file_size(d / "real/target.txt"), 5u);
  fs::remove_all(d);
}

TEST(AtomicFile, ADeviceIsWrittenThroughNotReplaced) {
  write_file_atomic("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // /dev/full answers every write with ENOSPC: an error, and still a device afterwards.
  try {
    write_file_atomic("/dev/full", "lost");
    ADD_FAILURE() << "a write to /dev/full succeeded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFile, AFifoStaysAFifo) {
  const fs::path d = temp_dir();
  fs::create_directories(d);
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // so the writer does not block
  ASSERT_GE(reader, 0);
  write_file_atomic(fifo.string(), "through");
  char buf[16] = {};
  EXPECT_EQ(::read(reader, buf, sizeof buf), 7);
  EXPECT_STREQ(buf, "through");
  ::close(reader);
  EXPECT_TRUE(fs::is_fifo(fifo));
  fs::remove_all(d);
}

TEST(AtomicFile, ADirectoryAtThePathIsAnError) {
  const fs::path d = temp_dir();
  fs::create_directories(d / "dir");
  EXPECT_THROW(write_file_atomic((d / "dir").string(), "x"), OutputError);
  EXPECT_TRUE(fs::is_directory(d / "dir"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace rtplan::host
