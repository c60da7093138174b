// The planner's open set (open_set.h, a radix heap) against a sorted reference: under
// A*-like workloads (every key pushed at least the last one taken out, many equal keys,
// infinities, keys below the last by an ulp) it must give the entries back in (f, node)
// order, with the documented raising of keys below the last one.

#include "vtp/planning/open_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>

namespace vtp {
namespace {

TEST(OpenSet, MatchesASortedReferenceOnMonotoneWorkloads) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    OpenSet open;
    std::multiset<std::pair<double, std::uint32_t>> reference;
    double last = 0.0;
    auto pushBoth = [&](double f, std::uint32_t node) {
      open.push({f, node});
      reference.insert({f, node});
    };
    for (int k = 0; k < 8; ++k)
      pushBoth(unit(rng) * 10.0, static_cast<std::uint32_t>(rng() % 50));
    for (int step = 0; step < 2000 && !reference.empty(); ++step) {
      const OpenEntry got = open.pop();
      const auto want = *reference.begin();
      reference.erase(reference.begin());
      ASSERT_EQ(got.f, want.first) << "seed " << seed << " step " << step;
      ASSERT_EQ(got.node, want.second) << "seed " << seed << " step " << step;
      ASSERT_GE(got.f, last) << "seed " << seed << " step " << step;
      last = got.f;
      ASSERT_EQ(open.size(), reference.size()) << "seed " << seed;
      // Successors: at least the key taken out; some equal to it, some tiny steps above, a
      // few infinite, a range of magnitudes.
      const int children = static_cast<int>(rng() % 4);
      for (int c = 0; c < children && last < kInf; ++c) {
        const double r = unit(rng);
        const double f = r < 0.15   ? last
                         : r < 0.25 ? std::nextafter(last, kInf)
                         : r < 0.28 ? kInf
                         : r < 0.6  ? last + unit(rng) * 1e-3
                                   : last + unit(rng) * std::pow(10.0, static_cast<int>(rng() % 6));
        pushBoth(f, static_cast<std::uint32_t>(rng() % 50));
      }
    }
  }
}

TEST(OpenSet, EqualKeysLeaveSmallestNodeFirst) {
  OpenSet open;
  for (const std::uint32_t node : {7u, 3u, 9u, 3u, 1u})
    open.push({2.5, node});
  open.push({2.0, 11});
  EXPECT_EQ(open.pop().node, 11u);
  for (const std::uint32_t node : {1u, 3u, 3u, 7u, 9u}) {
    const OpenEntry e = open.pop();
    EXPECT_EQ(e.f, 2.5);
    EXPECT_EQ(e.node, node);
  }
  EXPECT_TRUE(open.empty());
}

TEST(OpenSet, KeysBelowTheLastAreRaisedAndNegativeZeroIsZero) {
  OpenSet open;
  open.push({1.0, 4});
  open.push({-0.0, 5});  // -0 has the sign bit set: must still order as 0
  OpenEntry e = open.pop();
  EXPECT_EQ(e.node, 5u);
  EXPECT_EQ(e.f, 0.0);
  EXPECT_FALSE(std::signbit(e.f));
  EXPECT_EQ(open.pop().node, 4u);
  // An ulp below the last key taken out (rounding in g + h): raised to it, out next.
  open.push({3.0, 1});
  open.push({std::nextafter(1.0, 0.0), 2});
  e = open.pop();
  EXPECT_EQ(e.node, 2u);
  EXPECT_EQ(e.f, 1.0);
  EXPECT_EQ(open.pop().node, 1u);
  // Cleared, it starts again from 0.
  open.push({5.0, 8});
  open.clear();
  EXPECT_TRUE(open.empty());
  open.push({0.5, 6});
  EXPECT_EQ(open.pop().f, 0.5);
}

// rekey (the planner's refinement): every entry gets a new key that is not smaller, or
// leaves; the set then gives them back in the new (f, node) order, with the entries pushed
// afterwards. forEach visits exactly the entries held.
TEST(OpenSet, RekeyReordersAndDropsAndForEachSeesEveryEntry) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    OpenSet open;
    std::multiset<std::pair<double, std::uint32_t>> reference;
    for (std::uint32_t node = 0; node < 60; ++node) {
      const double f = unit(rng) * 10.0;
      open.push({f, node});
      reference.insert({f, node});
    }
    // Take a few out, so that the last key is not 0.
    double last = 0.0;
    for (int k = 0; k < 10; ++k) {
      last = open.pop().f;
      reference.erase(reference.begin());
    }
    std::multiset<std::pair<double, std::uint32_t>> seen;
    open.forEach([&](const OpenEntry& e) { seen.insert({e.f, e.node}); });
    ASSERT_EQ(seen, reference) << "seed " << seed;
    // New keys: raised by a node-dependent amount (some by nothing, some a lot), every
    // fifth node dropped.
    std::multiset<std::pair<double, std::uint32_t>> rekeyed;
    auto newKey = [&](const OpenEntry& e) {
      if (e.node % 5 == 0) return kInf;
      return e.f + static_cast<double>(e.node % 7) * 0.75;
    };
    for (const auto& [f, node] : reference) {
      const double g = newKey({f, node});
      if (g < kInf) rekeyed.insert({g, node});
    }
    open.rekey(newKey);
    ASSERT_EQ(open.size(), rekeyed.size()) << "seed " << seed;
    open.push({last + 0.5, 1000});
    rekeyed.insert({last + 0.5, 1000});
    for (const auto& [f, node] : rekeyed) {
      const OpenEntry e = open.pop();
      ASSERT_EQ(e.f, f) << "seed " << seed;
      ASSERT_EQ(e.node, node) << "seed " << seed;
    }
    EXPECT_TRUE(open.empty()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace vtp
