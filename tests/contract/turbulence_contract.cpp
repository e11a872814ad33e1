// The contract every turbulence plugin found is held to: eddy viscosity that is non-negative
// and finite (on attached and on separated boundary layers and on wakes), zero in a uniform
// flow, vanishing towards the wall, independent of where in the block's arrays a line lies
// (a grid shifted or renumbered gives the same values), deterministic.
#include <cmath>
#include <thread>
#include <vector>

#include "contract_checks.hpp"
#include "gustwb/turbulence_model.hpp"

namespace gustwb {
namespace {

// One wall-normal line of n cells, geometric from y_1 = 1e-6 c to 0.05 c, and a profile u(y)
// with its vorticity du/dy; rho = mu = 1, Re = 1e7.
struct Profile {
  std::vector<double> rho, mu, omega, speed, y;
  explicit Profile(std::size_t n) : rho(n, 1.0), mu(n, 1.0), omega(n), speed(n), y(n) {
    for (std::size_t k = 0; k < n; ++k)
      y[k] = 1e-6 * std::pow(0.05 / 1e-6, double(k) / double(n - 1));
  }
  template <class U, class DU>
  void set(U u, DU du) {
    for (std::size_t k = 0; k < y.size(); ++k) {
      speed[k] = std::abs(u(y[k]));
      omega[k] = std::abs(du(y[k]));
    }
  }
};

constexpr double kDelta = 0.01;  // boundary-layer thickness [c]

class TurbulenceContract : public ::testing::TestWithParam<std::string> {
 protected:
  const PluginEntry& entry() const {
    return test::registry().find(PluginKind::Turbulence, GetParam());
  }
  std::unique_ptr<TurbulenceModel> make() const {
    return test::registry().create<TurbulenceModel>(entry(), test::exampleParams(entry()),
                                                    test::quietContext());
  }
  // mu_t along the profile, the line stored from `offset` on with `stride` in an array of
  // `size` cells (the other cells hold a uniform flow).
  std::vector<double> eddy(const Profile& p, bool wake = false, std::size_t offset = 0,
                           std::ptrdiff_t stride = 1, std::size_t size = 0,
                           const TurbulenceModel* model = nullptr) const {
    const std::size_t n = p.y.size();
    if (size == 0) size = n;
    std::vector<double> rho(size, 1.0), mu(size, 1.0), omega(size, 0.0), speed(size, 1.0),
        y(size, 1.0), mu_t(size, -1.0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t m = std::size_t(std::ptrdiff_t(offset) + std::ptrdiff_t(k) * stride);
      rho[m] = p.rho[k];
      mu[m] = p.mu[k];
      omega[m] = p.omega[k];
      speed[m] = p.speed[k];
      y[m] = p.y[k];
    }
    const WallNormalLine line{offset, stride, n, wake};
    TurbulenceInput in;
    in.cells = size;
    in.density = rho.data();
    in.mu_laminar = mu.data();
    in.vorticity = omega.data();
    in.speed = speed.data();
    in.wall_distance = y.data();
    in.lines = std::span<const WallNormalLine>(&line, 1);
    in.reynolds = 1e7;
    if (model)
      model->eddyViscosity(in, mu_t);
    else
      make()->eddyViscosity(in, mu_t);
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k)
      out[k] = mu_t[std::size_t(std::ptrdiff_t(offset) + std::ptrdiff_t(k) * stride)];
    return out;
  }
  static Profile attached() {
    Profile p(60);
    p.set([](double y) { return std::tanh(y / kDelta); },
          [](double y) { return 1.0 / (kDelta * std::cosh(y / kDelta) * std::cosh(y / kDelta)); });
    return p;
  }
  static Profile separated() {  // reversed flow next to the wall
    Profile p(60);
    p.set([](double y) { return std::tanh(y / kDelta) - 0.4 * std::exp(-y / (0.3 * kDelta)); },
          [](double y) {
            return 1.0 / (kDelta * std::cosh(y / kDelta) * std::cosh(y / kDelta)) +
                   0.4 / (0.3 * kDelta) * std::exp(-y / (0.3 * kDelta));
          });
    return p;
  }
};

TEST_P(TurbulenceContract, DescriptorAndSchemaAreComplete) {
  test::expectCompleteDescriptor(entry());
}

TEST_P(TurbulenceContract, ExampleBuildsAnObjectOfTheTurbulenceInterface) {
  auto t = make();
  ASSERT_NE(t, nullptr);
  EXPECT_NE(dynamic_cast<TurbulenceModel*>(t.get()), nullptr);
}

TEST_P(TurbulenceContract, NonNegativeAndFiniteOnAttachedSeparatedAndWakeProfiles) {
  for (const auto& [what, profile, wake] :
       {std::tuple{"attached", attached(), false}, std::tuple{"separated", separated(), false},
        std::tuple{"wake", attached(), true}})
    for (double mu : eddy(profile, wake)) {
      EXPECT_TRUE(std::isfinite(mu)) << what;
      EXPECT_GE(mu, 0.0) << what;
    }
}

TEST_P(TurbulenceContract, ZeroInAUniformFlow) {
  Profile p(40);
  p.set([](double) { return 1.0; }, [](double) { return 0.0; });
  for (double mu : eddy(p)) EXPECT_EQ(mu, 0.0);
}

TEST_P(TurbulenceContract, VanishesTowardsTheWall) {
  const auto mu = eddy(attached());
  const double largest = *std::max_element(mu.begin(), mu.end());
  // y_1 = 1e-6 c is y+ of about 0.3 here: the eddy viscosity there is a vanishing part of the
  // layer's (an algebraic model's is of order (y+)^4 times it).
  EXPECT_LE(mu.front(), 1e-6 * std::max(largest, 1e-300));
}

TEST_P(TurbulenceContract, IndependentOfWhereTheLineLiesInTheBlock) {
  const Profile p = attached();
  const auto here = eddy(p);
  const auto there = eddy(p, false, 200, -3, 201);  // stored backwards with gaps
  ASSERT_EQ(here.size(), there.size());
  for (std::size_t k = 0; k < here.size(); ++k) EXPECT_EQ(here[k], there[k]) << k;
  EXPECT_EQ(eddy(p), here);  // and the same again: no hidden state
}

// parallel.threads: one model object serves every thread's blocks at once
// (turbulence_model.hpp), so it may keep no state between calls. Three threads, each its own
// profile many times over through the one object: every answer the bits of that profile alone.
TEST_P(TurbulenceContract, OneObjectServesManyThreadsAtOnce) {
  const auto model = make();
  const std::vector<Profile> profiles{attached(), separated(), attached()};
  const std::vector<bool> wake{false, false, true};
  std::vector<std::vector<double>> alone;
  for (std::size_t t = 0; t < profiles.size(); ++t)
    alone.push_back(eddy(profiles[t], wake[t], 0, 1, 0, model.get()));
  std::vector<int> wrong(profiles.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < profiles.size(); ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 300; ++repeat)
        if (eddy(profiles[t], wake[t], 0, 1, 0, model.get()) != alone[t]) ++wrong[t];
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(profiles.size(), 0));
}

INSTANTIATE_TEST_SUITE_P(Discovered, TurbulenceContract,
                         ::testing::ValuesIn(test::discover(PluginKind::Turbulence)),
                         [](const auto& info) { return test::gtestName(info.param); });

}  // namespace
}  // namespace gustwb
