// The contract every flux plugin found is held to (DESIGN.md "Verification"): consistency
// F(Q, Q) = exact flux through the moving face, conservation F(L, R, n) = -F(R, L, -n), pure
// upwinding on supersonic faces, Galilean consistency with the face speed, finite output on
// strong shocks and near vacuum, a clear error for a negative density or pressure, batch and
// single-face evaluation equal. States are random but seeded, so every run tests the same.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "contract_checks.hpp"
#include "gustwb/euler_flux.hpp"
#include "gustwb/flux_scheme.hpp"

namespace gustwb {
namespace {

using euler::Conserved;
using euler::Face;
using euler::Primitive;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kGamma = 1.4;

class FluxContract : public ::testing::TestWithParam<std::string> {
 protected:
  const PluginEntry& entry() const { return test::registry().find(PluginKind::Flux, GetParam()); }
  std::unique_ptr<FluxScheme> make() const {
    return test::registry().create<FluxScheme>(entry(), test::exampleParams(entry()),
                                               test::quietContext());
  }
  // One face through the plugin's batched interface, per unit area.
  static Conserved flux(const FluxScheme& s, const Primitive& l, const Primitive& r,
                        const Face& f) {
    return test::faceFlux(s, l, r, f, GasModel{kGamma});
  }
  static Face randomFace(std::mt19937& g) {
    std::normal_distribution<double> n;
    double x = n(g), y = n(g), z = n(g);
    const double norm = std::sqrt(x * x + y * y + z * z);
    std::uniform_real_distribution<double> vg(-0.5, 0.5);
    return {x / norm, y / norm, z / norm, vg(g)};
  }
  static Primitive randomState(std::mt19937& g) {
    std::uniform_real_distribution<double> rho(0.3, 3.0), u(-1.5, 1.5), p(0.2, 3.0);
    return {rho(g), u(g), u(g), u(g), p(g)};
  }
  static void expectNear(const Conserved& a, const Conserved& b, double tolerance,
                         const std::string& what) {
    double scale = 1.0;
    for (int k = 0; k < 5; ++k) scale = std::max(scale, std::abs(b[k]));
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(a[k], b[k], tolerance * scale) << what << ", component " << k;
  }
};

TEST_P(FluxContract, DescriptorAndSchemaAreComplete) {
  test::expectCompleteDescriptor(entry());
}
TEST_P(FluxContract, UnknownKeyIsRejectedWithASuggestion) {
  test::expectUnknownKeyRejected(entry());
}
TEST_P(FluxContract, ValuesOutsideTheDeclaredRangesAreRejected) {
  test::expectRangesEnforced(entry());
}

TEST_P(FluxContract, ConsistentWithTheExactFlux) {
  auto s = make();
  std::mt19937 g(1);
  for (int i = 0; i < 200; ++i) {
    const Primitive q = randomState(g);
    const Face f = randomFace(g);
    expectNear(flux(*s, q, q, f), euler::exactFlux(q, f, kGamma), 1e-13, "F(Q, Q)");
  }
}

TEST_P(FluxContract, Conservative) {
  auto s = make();
  std::mt19937 g(2);
  for (int i = 0; i < 200; ++i) {
    const Primitive l = randomState(g), r = randomState(g);
    const Face f = randomFace(g);
    const Face back{-f.nx, -f.ny, -f.nz, -f.v_g};
    Conserved minus = flux(*s, r, l, back);
    for (double& x : minus) x = -x;
    expectNear(flux(*s, l, r, f), minus, 1e-13, "F(L, R, n) + F(R, L, -n)");
  }
}

TEST_P(FluxContract, PureUpwindOnSupersonicFaces) {
  auto s = make();
  std::mt19937 g(3);
  std::uniform_real_distribution<double> rho(0.5, 2.0), p(0.5, 1.5), mach(2.5, 4.0);
  for (int i = 0; i < 100; ++i) {
    const Face f = randomFace(g);
    auto along = [&](double speed, double density, double pressure) {
      const double v = speed + f.v_g;  // relative normal velocity = speed
      return Primitive{density, v * f.nx, v * f.ny, v * f.nz, pressure};
    };
    const double rl = rho(g), pl = p(g), rr = rho(g), pr = p(g);
    const Primitive l = along(mach(g) * std::sqrt(kGamma * pl / rl), rl, pl);
    const Primitive r = along(mach(g) * std::sqrt(kGamma * pr / rr), rr, pr);
    expectNear(flux(*s, l, r, f), euler::exactFlux(l, f, kGamma), 1e-12, "flow to +n");
    const Primitive lb = along(-mach(g) * std::sqrt(kGamma * pl / rl), rl, pl);
    const Primitive rb = along(-mach(g) * std::sqrt(kGamma * pr / rr), rr, pr);
    expectNear(flux(*s, lb, rb, f), euler::exactFlux(rb, f, kGamma), 1e-12, "flow to -n");
  }
}

TEST_P(FluxContract, GalileanConsistentWithTheFaceSpeed) {
  // Moving both states by W and the face by W . n changes the flux as it changes the exact
  // flux: mass alike, momentum + W F_rho, energy + W . F_m + |W|^2 F_rho / 2.
  auto s = make();
  std::mt19937 g(4);
  std::uniform_real_distribution<double> shift(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Primitive l = randomState(g), r = randomState(g);
    Face f = randomFace(g);
    const Conserved F = flux(*s, l, r, f);
    const double wx = shift(g), wy = shift(g), wz = shift(g);
    for (Primitive* q : {&l, &r}) {
      q->u += wx;
      q->v += wy;
      q->w += wz;
    }
    f.v_g += wx * f.nx + wy * f.ny + wz * f.nz;
    const Conserved moved = flux(*s, l, r, f);
    const Conserved want = {
        F[0], F[1] + wx * F[0], F[2] + wy * F[0], F[3] + wz * F[0],
        F[4] + wx * F[1] + wy * F[2] + wz * F[3] + 0.5 * (wx * wx + wy * wy + wz * wz) * F[0]};
    expectNear(moved, want, 1e-12, "shifted frame");
  }
}

TEST_P(FluxContract, FiniteOnStrongShocksAndNearVacuum) {
  auto s = make();
  const Face f{1.0, 0.0, 0.0, 0.0};
  const Primitive cases[][2] = {
      {{1.0, 0.0, 0.0, 0.0, 1e5}, {1e-3, 0.0, 0.0, 0.0, 1.0}},     // pressure ratio 1e5
      {{1.0, 8.0, 0.0, 0.0, 1.0}, {1.0, -8.0, 0.0, 0.0, 1.0}},     // colliding streams
      {{1.0, -5.0, 0.0, 0.0, 1.0}, {1.0, 5.0, 0.0, 0.0, 1.0}},     // strong expansion
      {{1e-10, 0.0, 0.0, 0.0, 1e-12}, {1.0, 0.0, 0.0, 0.0, 1.0}},  // near vacuum
      {{1.0, 0.0, 3.0, 0.0, 1.0}, {0.01, 0.0, -3.0, 0.0, 1.0}}};   // contact with shear
  for (const auto& c : cases) {
    const Conserved F = flux(*s, c[0], c[1], f);
    for (double x : F) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST_P(FluxContract, NegativeDensityOrPressureIsAClearError) {
  auto s = make();
  const Face f{1.0, 0.0, 0.0, 0.0};
  const Primitive ok{1.0, 0.5, 0.0, 0.0, 1.0};
  EXPECT_THAT(
      [&] {
        flux(*s, {-1.0, 0.5, 0.0, 0.0, 1.0}, ok, f);
      },
      ThrowsMessage<Error>(HasSubstr("negative (or zero, or NaN) density or pressure")));
  EXPECT_THAT(
      [&] {
        flux(*s, ok, {1.0, 0.5, 0.0, 0.0, -0.1}, f);
      },
      ThrowsMessage<Error>(HasSubstr("p_r = -0.1")));
}

// A batch of n faces from 15 columns: rho, u, v, w, p left, the same right, nx, ny, nz, area,
// vn_grid.
FaceStates faceStates(const std::vector<double>* b, std::size_t n) {
  return FaceStates{n,           b[0].data(),  b[1].data(),  b[2].data(),  b[3].data(),
                    b[4].data(), b[5].data(),  b[6].data(),  b[7].data(),  b[8].data(),
                    b[9].data(), b[10].data(), b[11].data(), b[12].data(), b[13].data(),
                    b[14].data()};
}

TEST_P(FluxContract, BatchEqualsFaceByFaceAndScalesWithArea) {
  auto s = make();
  std::mt19937 g(5);
  const std::size_t n = 64;
  std::vector<double> b[16];
  for (auto& v : b) v.resize(n);
  std::vector<Primitive> ls, rs;
  std::vector<Face> fs;
  for (std::size_t k = 0; k < n; ++k) {
    const Primitive l = randomState(g), r = randomState(g);
    const Face f = randomFace(g);
    ls.push_back(l);
    rs.push_back(r);
    fs.push_back(f);
    const double area = 0.5 + double(k) / n;
    const double values[] = {l.rho, l.u, l.v,  l.w,  l.p,  r.rho, r.u,  r.v,
                             r.w,   r.p, f.nx, f.ny, f.nz, area,  f.v_g};
    for (int c = 0; c < 15; ++c) b[c][k] = values[c];
  }
  std::vector<double> m(n), mx(n), my(n), mz(n), e(n);
  s->flux(GasModel{kGamma}, faceStates(b, n),
          FaceFluxes{m.data(), mx.data(), my.data(), mz.data(), e.data()});
  // To the bit where the compiler has no fused multiply-add. Where it has (-march=native on a
  // machine with FMA) GCC fuses a vectorised loop's body and its scalar remainder differently,
  // so a face alone and the same face inside a batch round differently, and the flux difference
  // (an average less a dissipation of the same size) keeps that rounding at the size of the
  // terms, which are of order one here: then within 16 ulps of one (measured: 4.3 for Roe; HLLE
  // and HLLEW agree to the bit even so).
#ifdef __FMA__
  const double tolerance = 16.0 * std::numeric_limits<double>::epsilon();
#else
  const double tolerance = 0.0;
#endif
  auto same = [&](double batch, double alone) {
    return std::abs(batch - alone) <= tolerance * std::max(std::abs(alone), 1.0);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Conserved one = flux(*s, ls[k], rs[k], fs[k]);
    const double area = b[13][k];
    EXPECT_TRUE(same(m[k], one[0] * area)) << m[k] << " against " << one[0] * area;
    EXPECT_TRUE(same(e[k], one[4] * area)) << e[k] << " against " << one[4] * area;
  }
}

// FaceStates::sheet: faces flagged as a vortex sheet's may be given more dissipation, but a
// batch whose flags are all 0 is the batch without flags, bit for bit (a block with sheet
// regions passes its flags with every batch), and a flagged face with the same state on both
// sides still has the exact flux (dissipation acts on jumps only).
TEST_P(FluxContract, SheetFlagsChangeOnlyTheFlaggedFacesDissipation) {
  auto s = make();
  std::mt19937 g(9);
  const std::size_t n = 64;
  std::vector<double> b[15];
  for (auto& v : b) v.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Primitive l = randomState(g), r = k % 2 == 0 ? l : randomState(g);
    const Face f = randomFace(g);
    const double values[] = {l.rho, l.u, l.v,  l.w,  l.p,  r.rho, r.u,  r.v,
                             r.w,   r.p, f.nx, f.ny, f.nz, 1.0,   f.v_g};
    for (int c = 0; c < 15; ++c) b[c][k] = values[c];
  }
  auto evaluate = [&](const std::uint8_t* sheet) {
    std::array<std::vector<double>, 5> out;
    for (auto& v : out) v.assign(n, 0.0);
    FaceStates in = faceStates(b, n);
    in.sheet = sheet;
    s->flux(GasModel{kGamma}, in,
            FaceFluxes{out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data()});
    return out;
  };
  const std::vector<std::uint8_t> none(n, 0), all(n, 1);
  const auto plain = evaluate(nullptr);
  const auto zeros = evaluate(none.data());
  const auto flagged = evaluate(all.data());
  for (std::size_t k = 0; k < n; ++k)
    for (int q = 0; q < 5; ++q) {
      EXPECT_EQ(zeros[std::size_t(q)][k], plain[std::size_t(q)][k]) << "face " << k << " q " << q;
      EXPECT_TRUE(std::isfinite(flagged[std::size_t(q)][k])) << "face " << k << " q " << q;
      if (k % 2 == 0) {  // the same state on both sides: the exact flux, flagged or not
        EXPECT_NEAR(flagged[std::size_t(q)][k], plain[std::size_t(q)][k],
                    1e-12 * std::max(1.0, std::abs(plain[std::size_t(q)][k])))
            << "face " << k << " q " << q;
      }
    }
}

// parallel.threads: one scheme object serves every thread's blocks at once (flux_scheme.hpp), so
// its flux may keep no state between calls. Four threads each evaluate their own batch many times
// over through the one object; every answer must be the bits that batch gives alone.
TEST_P(FluxContract, OneObjectServesManyThreadsAtOnce) {
  auto s = make();
  constexpr std::size_t n = 64, kThreads = 4;
  struct Batch {
    std::vector<double> in[15], out[5];
  };
  std::vector<Batch> batches(kThreads);
  auto evaluate = [&](Batch& b) {
    const FaceStates faces{n,
                           b.in[0].data(),
                           b.in[1].data(),
                           b.in[2].data(),
                           b.in[3].data(),
                           b.in[4].data(),
                           b.in[5].data(),
                           b.in[6].data(),
                           b.in[7].data(),
                           b.in[8].data(),
                           b.in[9].data(),
                           b.in[10].data(),
                           b.in[11].data(),
                           b.in[12].data(),
                           b.in[13].data(),
                           b.in[14].data()};
    s->flux(GasModel{kGamma}, faces,
            FaceFluxes{b.out[0].data(), b.out[1].data(), b.out[2].data(), b.out[3].data(),
                       b.out[4].data()});
  };
  std::vector<std::vector<double>> alone(kThreads);
  for (std::size_t t = 0; t < kThreads; ++t) {
    std::mt19937 g(unsigned(100 + t));
    Batch& b = batches[t];
    for (auto& v : b.in) v.resize(n);
    for (auto& v : b.out) v.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const Primitive l = randomState(g), r = randomState(g);
      const Face f = randomFace(g);
      const double values[] = {l.rho, l.u, l.v,  l.w,  l.p,  r.rho, r.u,  r.v,
                               r.w,   r.p, f.nx, f.ny, f.nz, 1.0,   f.v_g};
      for (int c = 0; c < 15; ++c) b.in[c][k] = values[c];
    }
    evaluate(b);
    for (const auto& v : b.out) alone[t].insert(alone[t].end(), v.begin(), v.end());
  }
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 500; ++repeat) {
        evaluate(batches[t]);
        std::vector<double> got;
        for (const auto& v : batches[t].out) got.insert(got.end(), v.begin(), v.end());
        if (got != alone[t]) ++wrong[t];
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(kThreads, 0));
}

INSTANTIATE_TEST_SUITE_P(Discovered, FluxContract,
                         ::testing::ValuesIn(test::discover(PluginKind::Flux)),
                         [](const auto& info) { return test::gtestName(info.param); });

}  // namespace
}  // namespace gustwb
