// CSV series on a full disk (issue 18: a full disk left a truncated series.csv row): rows are
// written whole or not at all, the file keeps its complete rows, and the error says why.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "froude/core/error.hpp"
#include "froude/io/csv.hpp"

namespace fs = std::filesystem;
using namespace froude::io;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

// A full disk mid-row (here a file size limit, which makes write() stop short, then fail, as a
// full disk does): the row is cut back, the file keeps its complete rows and reads back.
TEST(CsvFullDisk, ShortWriteKeepsWholeRowsOnly) {
  const fs::path file = fs::temp_directory_path() / ("froude_csv_full_" + std::to_string(::getpid()) + ".csv");
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  std::string message;
  std::size_t rows = 0;
  {
    CsvSeries csv(file, {"time", "value"});  // header "time,value\n": 11 bytes; rows "0.5,1.25\n": 9
    struct rlimit lim = old;
    lim.rlim_cur = 11 + 2 * 9 + 4;  // room for two rows and a half
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
    try {
      for (int k = 0; k < 5; ++k) csv.row({0.5, 1.25});
    } catch (const froude::Error& e) {
      message = e.what();
    }
    rows = csv.rows();
    ::setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_THROW(csv.row({0.5, 1.25}), froude::Error);  // no row after a failed one
  }
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(rows, 2u);
  EXPECT_NE(message.find("cannot write row 3"), std::string::npos) << message;
  EXPECT_NE(message.find("last complete row (2 rows)"), std::string::npos) << message;
  EXPECT_EQ(fs::file_size(file), 11u + 2u * 9u);
  EXPECT_EQ(read_text(file), "time,value\n0.5,1.25\n0.5,1.25\n");
  EXPECT_EQ(read_csv(file).rows(), 2u);
  fs::remove(file);
}

// /dev/full: every write fails with ENOSPC; the error names the file and the reason.
TEST(CsvFullDisk, FullDiskGivesAClearError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    CsvSeries csv("/dev/full", {"time"});
    ADD_FAILURE() << "no error";
  } catch (const froude::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/dev/full"), std::string::npos) << m;
    EXPECT_NE(m.find(std::strerror(ENOSPC)), std::string::npos) << m;
  }
}
