#include "io/batch_progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace rtplan::host {
namespace {

std::string written(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) s.append(buf, n);
  return s;
}

TEST(BatchProgress, StatusSaysDoneReachedElapsedAndTimeLeftAtThePaceSoFar) {
  EXPECT_EQ(batch_status(0, 254, 0, 3.0), "0/254 done, 0 goals reached, 3s elapsed");
  EXPECT_EQ(batch_status(12, 254, 9, 65.0), "12/254 done, 9 goals reached (75 %), 1m05s elapsed, about 21m51s left");
  EXPECT_EQ(batch_status(254, 254, 200, 7500.0), "254/254 done, 200 goals reached (79 %), 2h05m elapsed");
  EXPECT_EQ(short_duration(59.4), "59s");
  EXPECT_EQ(short_duration(3599.6), "1h00m");
}

TEST(BatchProgress, LinesForALogAStatusLineOnATerminalNothingWhenQuiet) {
  std::FILE* lines = std::tmpfile();
  BatchProgress a(2, ProgressStyle::Lines, lines);
  a.finished("x.xml", "goal_reached", true);
  a.finished("y.xml", "collision", false);
  a.close();
  EXPECT_EQ(written(lines), "[1/2] x.xml: goal_reached\n[2/2] y.xml: collision\n");
  std::fclose(lines);

  std::FILE* term = std::tmpfile();
  BatchProgress b(2, ProgressStyle::Terminal, term);
  b.finished("x.xml", "goal_reached", true);
  b.finished("y.xml", "collision", false);
  b.close();
  const std::string t = written(term);
  EXPECT_EQ(t.rfind("[1/2] x.xml: goal_reached\n1/2 done, 1 goals reached (100 %), ", 0), 0u) << t;
  EXPECT_NE(t.find("\r\033[K[2/2] y.xml: collision\n2/2 done, 1 goals reached (50 %), "), std::string::npos) << t;
  EXPECT_EQ(t.substr(t.size() - 4), "\r\033[K");  // the status line is cleared at the end
  std::fclose(term);

  std::FILE* quiet = std::tmpfile();
  BatchProgress c(2, ProgressStyle::Quiet, quiet);
  c.finished("x.xml", "goal_reached", true);
  c.close();
  EXPECT_EQ(written(quiet), "");
  std::fclose(quiet);
}

}  // namespace
}  // namespace rtplan::host
