// The Predicate Lab's Explain words carry the numbers that decided each step (issue 16's
// review: the segment test's three steps said "no numbers recorded"): on random seeded
// point-point cases, each step's numbers, read back from the text, agree with the same
// quantities computed here another way (cross products for the line's distance, the
// quadratic's roots written out for the crossings).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <string>

#include "vtp/geometry/predicate_case.h"
#include "vtp/widgets/explain.h"

namespace vtp {
namespace {

double near4(double expected) {
  return 6e-4 * std::max(1.0, std::abs(expected));  // the texts give 4 significant digits
}

TEST(ExplainNumbers, TheSegmentTestsStepsGiveTheirNumbers) {
  const unsigned seed = 1223;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int byStep[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    PredicateCase c;
    c.kind = CaseKind::PointPoint;
    c.pointA = {u(rng), u(rng), u(rng)};
    c.pointB = {u(rng), u(rng), u(rng)};
    c.ball = {{0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)}, 0.2 + 0.3 * (u(rng) + 1.0)};
    ThesisTrace trace;
    const PredicateResult r = evaluate(c, &trace);
    const std::string where = "seed " + std::to_string(seed) + ", trial " + std::to_string(trial);
    const Vec3 a = c.pointA, b = c.pointB, m = c.ball.center;
    const Vec3 d = b - a;
    for (int step = 1; step <= static_cast<int>(trace.size()); ++step) {
      const std::string text = explainPredicateStep(c, r, trace, step).text;
      ++byStep[step];
      std::smatch g;
      if (step == 1) {
        ASSERT_TRUE(std::regex_search(
            text, g,
            std::regex(
                "center: ([-0-9.e+]+) and ([-0-9.e+]+) against its radius r = ([-0-9.e+]+)")))
            << where << ": " << text;
        EXPECT_NEAR(std::stod(g[1]), length(a - m), near4(length(a - m))) << where;
        EXPECT_NEAR(std::stod(g[2]), length(b - m), near4(length(b - m))) << where;
        EXPECT_NEAR(std::stod(g[3]), c.ball.radius, near4(c.ball.radius)) << where;
      } else if (step == 2) {
        const double line = length(cross(m - a, d)) / length(d);
        ASSERT_TRUE(std::regex_search(text, g, std::regex("infinite line: ([-0-9.e+]+) (<=|>) r")))
            << where << ": " << text;
        EXPECT_NEAR(std::stod(g[1]), line, near4(line)) << where;
        EXPECT_EQ(g[2] == "<=", line <= c.ball.radius) << where;
        EXPECT_EQ(text.find("misses it, miss") != std::string::npos, line > c.ball.radius)
            << where << ": " << text;
      } else {
        // |a + t d - m|^2 = r^2: t = (-B -+ sqrt(B^2 - 4AC)) / 2A.
        const double A = dot(d, d), B = 2.0 * dot(d, a - m),
                     C = dot(a - m, a - m) - c.ball.radius * c.ball.radius;
        const double root = std::sqrt(B * B - 4.0 * A * C);
        const double t1 = (-B - root) / (2.0 * A), t2 = (-B + root) / (2.0 * A);
        ASSERT_TRUE(std::regex_search(
            text, g, std::regex("at t1 = ([-0-9.e+]+) and leaves it at t2 = ([-0-9.e+]+)")))
            << where << ": " << text;
        EXPECT_NEAR(std::stod(g[1]), t1, near4(t1)) << where;
        EXPECT_NEAR(std::stod(g[2]), t2, near4(t2)) << where;
        const bool hit = t1 >= 0.0 && t2 <= 1.0;
        EXPECT_EQ(text.find("passes through it: hit") != std::string::npos, hit) << where;
      }
    }
  }
  // Every step was reached often enough to mean something.
  EXPECT_GT(byStep[1], 300);
  EXPECT_GT(byStep[2], 50);
  EXPECT_GT(byStep[3], 20);
}

}  // namespace
}  // namespace vtp
