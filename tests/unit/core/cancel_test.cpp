#include <gtest/gtest.h>

#include <atomic>
#include <csignal>

#include <sylva/core/cancel.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/progress.hpp>

using namespace sylva;

namespace {
// Every test leaves the flag as it found it: clear.
struct CancelTest : ::testing::Test {
  void TearDown() override {
    reset_cancel();
    set_thread_count(0);
  }
};
}  // namespace

TEST_F(CancelTest, ARequestStopsAParallelLoopWithinAChunk) {
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    std::atomic<std::size_t> done{0};
    try {
      parallel_for_chunks(1000, 10, [&](std::size_t, std::size_t, std::size_t chunk) {
        if (chunk == 3) request_cancel(SIGINT);
        ++done;
      });
      FAIL() << "the loop ran to its end";
    } catch (const Cancelled& e) {
      EXPECT_EQ(e.signal(), SIGINT);
      EXPECT_STREQ(e.what(), "interrupted by SIGINT");
    }
    EXPECT_LT(done.load(), 100u);  // chunks already started may finish; no new ones start
    reset_cancel();
  }
}

TEST_F(CancelTest, ProgressNamesTheWorkThatStopped) {
  Progress p("form factors", 100, "rays", ProgressMode::Quiet);
  p.add(10);
  request_cancel(SIGTERM);
  try {
    p.add(10);
    FAIL();
  } catch (const Cancelled& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM during form factors");
  }
}

TEST_F(CancelTest, TheFirstRequestWins) {
  EXPECT_FALSE(cancel_requested());
  request_cancel(SIGTERM);
  request_cancel(SIGINT);
  EXPECT_TRUE(cancel_requested());
  EXPECT_EQ(cancel_signal(), SIGTERM);
  reset_cancel();
  EXPECT_FALSE(cancel_requested());
  EXPECT_NO_THROW(throw_if_cancelled());
}

TEST_F(CancelTest, TheHandlerOnlySetsTheFlag) {
  install_cancel_handlers();
  std::raise(SIGINT);  // the process survives: the handler only records the request
  EXPECT_TRUE(cancel_requested());
  EXPECT_EQ(cancel_signal(), SIGINT);
  EXPECT_THROW(throw_if_cancelled("test"), Cancelled);
  reset_cancel();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
