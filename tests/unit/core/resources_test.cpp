#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/core/resources.hpp>

using namespace sylva;

TEST(Resources, ParsesSizes) {
  EXPECT_EQ(parse_bytes("4G"), 4ull << 30);
  EXPECT_EQ(parse_bytes("512M"), 512ull << 20);
  EXPECT_EQ(parse_bytes("1.5G"), 3ull << 29);
  EXPECT_EQ(parse_bytes("100k"), 102400u);
  EXPECT_EQ(parse_bytes("2000"), 2000u);
  for (const char* bad : {"", "G", "4X", "-1G", "1e300G", "nanG", "4 G"}) EXPECT_THROW(parse_bytes(bad), InputError) << bad;
}

TEST(Resources, FormatsSizes) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(3ull << 29), "1.5 GB");
  EXPECT_EQ(format_bytes(10ull << 20), "10.0 MB");
}

TEST(Resources, KnowsTheAvailableMemory) {
  // Linux always reports MemAvailable; a machine running the tests has at least some.
  EXPECT_GT(available_memory_bytes(), 16ull << 20);
}

TEST(Resources, TheCapRefusesWithTheEstimate) {
  set_memory_cap(1 << 20);
  EXPECT_NO_THROW(check_memory(1000, "a small thing"));
  try {
    check_memory(3ull << 30, "a big thing");
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_STREQ(e.what(), "a big thing needs about 3.0 GB of memory, more than the cap of 1.0 MB (--max-memory)");
  }
  set_memory_cap(0);
  // Without a cap the available memory is the limit.
  EXPECT_THROW(check_memory(std::uint64_t(1) << 62, "everything"), LimitError);
}

TEST(Resources, ATwoGigabyteFileIsRefusedBeforeItIsRead) {
  // A sparse file: 2 GB long, no disk blocks.
  const auto path = std::filesystem::temp_directory_path() / ("sylva_big_" + std::to_string(::getpid()) + ".obj");
  { std::ofstream(path) << "v 0 0 0\n"; }
  std::filesystem::resize_file(path, 2ull << 30);
  set_memory_cap(256u << 20);
  try {
    (void)read_text_file(path);
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("(2.0 GB) needs about 2.0 GB of memory, more than the cap of 256.0 MB"), std::string::npos)
        << e.what();
  }
  set_memory_cap(0);
  std::filesystem::remove(path);
}

TEST(Resources, OnlyRegularFilesAreRead) {
  EXPECT_THROW(read_text_file("/dev/zero"), IoError);
  EXPECT_THROW(read_text_file("/nonexistent/file"), IoError);
  EXPECT_THROW(read_text_file(std::filesystem::temp_directory_path()), IoError);
}
