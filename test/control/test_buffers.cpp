// TripleBuffer and SpscRing: semantics, then a producer/consumer stress (also built with
// -fsanitize=thread as test_control_tsan).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>

#include "hfvc/control/spsc_ring.hpp"
#include "hfvc/control/triple_buffer.hpp"

namespace hc = hfvc::control;

namespace {

/// Every word equal: a torn read shows up as a mix of two values.
struct Block {
  std::array<std::uint64_t, 16> words{};
  void fill(std::uint64_t v) { words.fill(v); }
  bool consistent() const {
    for (auto w : words)
      if (w != words[0]) return false;
    return true;
  }
};

}  // namespace

TEST(TripleBuffer, NewestValueOnce) {
  hc::TripleBuffer<int> buf(0);
  EXPECT_FALSE(buf.fetch());
  buf.write(1);
  buf.write(2);  // overwrites 1: the consumer only wants the newest
  ASSERT_TRUE(buf.fetch());
  EXPECT_EQ(buf.front(), 2);
  EXPECT_FALSE(buf.fetch());  // nothing new
  EXPECT_EQ(buf.front(), 2);
  buf.write(3);
  ASSERT_TRUE(buf.fetch());
  EXPECT_EQ(buf.front(), 3);
}

TEST(TripleBuffer, ConcurrentReadsAreNeverTornAndNeverGoBack) {
  hc::TripleBuffer<Block> buf;
  constexpr std::uint64_t kCount = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      buf.back().fill(i);
      buf.publish();
    }
  });
  std::uint64_t last = 0, torn = 0, backwards = 0;
  while (last < kCount) {
    if (!buf.fetch()) {
      std::this_thread::yield();
      continue;
    }
    const Block& b = buf.front();
    if (!b.consistent()) ++torn;
    if (b.words[0] < last) ++backwards;
    last = b.words[0];
  }
  producer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
}

TEST(SpscRing, FifoAndFullKeepsWhatWasQueued) {
  hc::SpscRing<int> ring(4);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));  // full: refused, counted, nothing queued is lost
  EXPECT_EQ(ring.dropped(), 1u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.pop(v));
  EXPECT_THROW(hc::SpscRing<int>(6), std::invalid_argument);
}

TEST(SpscRing, ConcurrentEveryRecordInOrder) {
  hc::SpscRing<Block> ring(256);
  constexpr std::uint64_t kCount = 50000;
  std::thread producer([&] {
    Block b;
    for (std::uint64_t i = 0; i < kCount;) {
      b.fill(i);
      if (ring.push(b))
        ++i;
      else
        std::this_thread::yield();  // two shared cores: let the consumer run
    }
  });
  std::uint64_t expected = 0, bad = 0;
  Block b;
  while (expected < kCount) {
    if (!ring.pop(b)) {
      std::this_thread::yield();
      continue;
    }
    if (!b.consistent() || b.words[0] != expected) ++bad;
    ++expected;
  }
  producer.join();
  EXPECT_EQ(bad, 0u);
}
