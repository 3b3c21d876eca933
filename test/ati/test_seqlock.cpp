// Also built as test_ati_tsan (ThreadSanitizer): keep every cross-thread access in here atomic
// or inside the structures under test.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "hfvc/ati/seqlock.hpp"
#include "hfvc/ati/spsc_ring.hpp"

namespace hfvc::ati {
namespace {

struct Payload {
  std::uint64_t words[9];  // as large as ForceSensor's packed sample
};

TEST(SeqLock, NothingBeforeTheFirstStoreThenTheLatestValue) {
  SeqLock<Payload> lock;
  Payload p{};
  EXPECT_FALSE(lock.load(p));
  EXPECT_EQ(lock.version(), 0u);
  for (std::uint64_t i = 1; i <= 3; ++i) {
    Payload in{};
    for (auto& w : in.words) w = i;
    lock.store(in);
  }
  ASSERT_TRUE(lock.load(p));
  EXPECT_EQ(p.words[0], 3u);
  EXPECT_EQ(p.words[8], 3u);
  EXPECT_EQ(lock.version(), 3u);
}

TEST(SeqLock, ReadersNeverSeeATornOrOlderValue) {
  SeqLock<Payload> lock;
  constexpr std::uint64_t kWrites = 200'000;
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> torn{0};
  std::atomic<std::uint64_t> backwards{0};
  std::atomic<std::uint64_t> reads{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r) {
    readers.emplace_back([&] {
      std::uint64_t last = 0;
      while (!done.load()) {
        Payload p{};
        if (!lock.load(p)) continue;
        reads.fetch_add(1);
        for (const auto w : p.words) {
          if (w != p.words[0]) torn.fetch_add(1);
        }
        if (p.words[0] < last) backwards.fetch_add(1);
        last = p.words[0];
      }
    });
  }
  // Keep writing until the readers have overlapped many writes (they may start late).
  std::uint64_t written = 0;
  while (written < kWrites || reads.load() < 10'000) {
    ++written;
    Payload p{};
    for (auto& w : p.words) w = written;
    lock.store(p);
  }
  done.store(true);
  for (auto& t : readers) t.join();
  EXPECT_EQ(torn.load(), 0u);
  EXPECT_EQ(backwards.load(), 0u);
  Payload final_value{};
  ASSERT_TRUE(lock.load(final_value));
  EXPECT_EQ(final_value.words[0], written);
}

TEST(SpscRing, KeepsOrderAndCountsDropsWhenFull) {
  SpscRing<int> ring(4);  // holds 3
  EXPECT_TRUE(ring.push(1));
  EXPECT_TRUE(ring.push(2));
  EXPECT_TRUE(ring.push(3));
  EXPECT_FALSE(ring.push(4));
  EXPECT_EQ(ring.dropped(), 1u);
  int v = 0;
  ASSERT_TRUE(ring.pop(v));
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(ring.push(5));
  for (int expected : {2, 3, 5}) {
    ASSERT_TRUE(ring.pop(v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(ring.pop(v));
  EXPECT_THROW(SpscRing<int>(1), std::invalid_argument);
}

TEST(SpscRing, ProducerAndConsumerThreadsLoseNothingButDrops) {
  SpscRing<std::uint64_t> ring(64);
  constexpr std::uint64_t kItems = 100'000;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kItems; ++i) ring.push(i);
  });
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  bool ordered = true;
  while (received + ring.dropped() < kItems || received == 0) {
    std::uint64_t v = 0;
    if (!ring.pop(v)) continue;
    ordered = ordered && v > last;
    last = v;
    ++received;
  }
  producer.join();
  std::uint64_t v = 0;
  while (ring.pop(v)) ++received;
  EXPECT_TRUE(ordered);
  EXPECT_EQ(received + ring.dropped(), kItems);
}

}  // namespace
}  // namespace hfvc::ati
