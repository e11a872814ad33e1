// The contract every gust plugin found is held to (STYLE.md section 5): zero outside its
// extent, its declared peak reached and never exceeded, continuous when it says so, batch and
// point evaluation equal, deterministic and free of hidden state.
#include <cmath>
#include <thread>
#include <vector>

#include "contract_checks.hpp"
#include "gustwb/gust_profile.hpp"

namespace gustwb {
namespace {

class GustContract : public ::testing::TestWithParam<std::string> {
 protected:
  const PluginEntry& entry() const { return test::registry().find(PluginKind::Gust, GetParam()); }
  std::unique_ptr<GustProfile> make() const {
    return test::registry().create<GustProfile>(entry(), test::exampleParams(entry()),
                                                test::quietContext());
  }
  // Samples of s over the gust's extent and around it [c].
  static std::vector<double> samples(const GustExtent& x, double step) {
    const double end = std::isfinite(x.s_end) ? x.s_end : x.s_begin + 200.0;
    std::vector<double> s;
    for (double v = x.s_begin - 10.0; v <= end + 10.0; v += step) s.push_back(v);
    return s;
  }
  // w at the reference point as it passes s = t* (a frozen gust in one batch, at t* = 0: it
  // must not read t*; a field that is not frozen one point a time at its own t* = s).
  static std::vector<double> evaluate(const GustProfile& g, const std::vector<double>& s,
                                      double t = 0.0) {
    std::vector<double> y(s.size(), 0.0), u(s.size()), v(s.size()), w(s.size());
    if (g.extent().frozen) {
      g.velocity(GustQuery{s, y, t}, GustVelocity{u, v, w});
    } else {
      for (std::size_t k = 0; k < s.size(); ++k)
        g.velocity(GustQuery{{&s[k], 1}, {&y[k], 1}, s[k]},
                   GustVelocity{{&u[k], 1}, {&v[k], 1}, {&w[k], 1}});
    }
    return w;
  }
};

TEST_P(GustContract, DescriptorAndSchemaAreComplete) {
  test::expectCompleteDescriptor(entry());
}

TEST_P(GustContract, ExampleBuildsAnObjectOfTheGustInterface) {
  auto g = make();
  ASSERT_NE(g, nullptr);
  EXPECT_NE(dynamic_cast<GustProfile*>(g.get()), nullptr);
}

TEST_P(GustContract, UnknownKeyIsRejectedWithASuggestion) {
  test::expectUnknownKeyRejected(entry());
}

TEST_P(GustContract, MissingRequiredKeyIsNamed) {
  test::expectMissingRequiredNamed(entry());
}

TEST_P(GustContract, ValuesOutsideTheDeclaredRangesAreRejected) {
  test::expectRangesEnforced(entry());
}

TEST_P(GustContract, ZeroOutsideItsExtent) {
  auto g = make();
  const GustExtent x = g->extent();
  const auto s = samples(x, 0.01);
  const auto w = evaluate(*g, s);
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] < x.s_begin || s[k] > x.s_end) {
      ASSERT_EQ(w[k], 0.0) << "at s = " << s[k];
    }
}

TEST_P(GustContract, ReachesItsDeclaredPeakAndNeverExceedsIt) {
  auto g = make();
  const GustExtent x = g->extent();
  ASSERT_GT(x.peak, 0.0);
  const auto w = evaluate(*g, samples(x, 1e-3));
  double largest = 0.0;
  for (double wk : w) largest = std::max(largest, std::abs(wk));
  EXPECT_LE(largest, x.peak * (1.0 + 1e-12));
  // A smooth peak is missed by at most (pi/2H)^2 ds^2 / 2 of its value at this sampling.
  EXPECT_GE(largest, x.peak * (1.0 - 1e-5));
}

TEST_P(GustContract, ContinuousWhenItSaysSo) {
  auto g = make();
  const GustExtent x = g->extent();
  if (!x.continuous) GTEST_SKIP() << "declares itself discontinuous";
  const double ds = 1e-7;
  const auto s = samples(x, 0.013);
  std::vector<double> shifted = s;
  for (double& v : shifted) v += ds;
  const auto w0 = evaluate(*g, s), w1 = evaluate(*g, shifted);
  for (std::size_t k = 0; k < s.size(); ++k)
    ASSERT_LT(std::abs(w1[k] - w0[k]), 1e-4 * x.peak) << "jump at s = " << s[k];
}

TEST_P(GustContract, AFrozenGustDoesNotDependOnTheTimeOfTheQuery) {
  auto g = make();
  if (!g->extent().frozen) GTEST_SKIP() << "declares itself not frozen in the air";
  const auto s = samples(g->extent(), 0.29);
  EXPECT_EQ(evaluate(*g, s, 0.0), evaluate(*g, s, 123.456));
}

TEST_P(GustContract, BatchAndPointEvaluationAgreeBitwise) {
  auto g = make();
  const auto s = samples(g->extent(), 0.37);
  const auto w = evaluate(*g, s);
  for (std::size_t k = 0; k < s.size(); ++k) ASSERT_EQ(w[k], g->velocityAt(s[k]).z());
}

TEST_P(GustContract, DeterministicAndIndependentInstances) {
  auto a = make();
  const auto s = samples(a->extent(), 0.5);
  const auto before = evaluate(*a, s);
  auto b = make();
  evaluate(*b, s);
  EXPECT_EQ(evaluate(*a, s), before);
  EXPECT_EQ(evaluate(*b, s), before);
}

// parallel.threads: one gust object serves every thread's blocks at once (gust_profile.hpp), so it
// may keep no state between calls. Four threads, each its own stretch of s (and span) many times
// over through the one object: every answer the bits of that query alone.
TEST_P(GustContract, OneObjectServesManyThreadsAtOnce) {
  const auto g = make();
  const GustExtent x = g->extent();
  constexpr std::size_t kThreads = 4;
  std::vector<std::vector<double>> s(kThreads), y(kThreads), alone(kThreads);
  auto query = [&](std::size_t t) {
    const std::size_t n = s[t].size();
    std::vector<double> u(n), v(n), w(n);
    g->velocity(GustQuery{s[t], y[t], 0.5 * double(t)}, GustVelocity{u, v, w});
    u.insert(u.end(), v.begin(), v.end());
    u.insert(u.end(), w.begin(), w.end());
    return u;
  };
  for (std::size_t t = 0; t < kThreads; ++t) {
    for (double v : samples(x, 0.37 + 0.11 * double(t))) {
      s[t].push_back(v);
      y[t].push_back(0.1 * double(t));
    }
    alone[t] = query(t);
  }
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 200; ++repeat)
        if (query(t) != alone[t]) ++wrong[t];
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(kThreads, 0));
}

INSTANTIATE_TEST_SUITE_P(Discovered, GustContract,
                         ::testing::ValuesIn(test::discover(PluginKind::Gust)),
                         [](const auto& info) { return test::gtestName(info.param); });

}  // namespace
}  // namespace gustwb
