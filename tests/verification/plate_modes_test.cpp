// The plate's finite elements against closed-form and published results: the DKT triangle
// passes the constant-curvature patch test exactly; a square cantilever plate gives Leissa's
// frequency parameters; a long narrow cantilever strip gives the Euler-Bernoulli beam's first
// frequencies.
#include <cmath>
#include <vector>

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dkt_element.hpp"
#include "gustwb/error.hpp"
#include "gustwb/structural_model.hpp"
#include "planform.hpp"
#include "plate_modes.hpp"
#include "support/test_support.hpp"

namespace gustwb::plate {
namespace {

// Any quadratic w = a x^2 + b x y + c y^2 + d x + e y + f has the curvatures (2a, 2c, 2b)
// everywhere; the DKT reproduces them exactly on any triangle (its rotation field contains every
// linear beta). Tolerance: rounding, 1e-11 of the curvature.
TEST(DktElement, ReproducesConstantCurvatureExactly) {
  const Triangle t{
      {Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(1.7, 0.4), Eigen::Vector2d(0.6, 1.9)}};
  const double a = 0.7, b = -1.3, c = 2.1, d = 0.4, e = -0.9;
  Eigen::Matrix<double, 9, 1> q;
  for (int k = 0; k < 3; ++k) {
    const double x = t.xy[k].x(), y = t.xy[k].y();
    q.segment<3>(3 * k) << a * x * x + b * x * y + c * y * y + d * x + e * y + 0.2,
        2 * a * x + b * y + d, b * x + 2 * c * y + e;
  }
  for (const Eigen::Vector3d& L :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.2, 0.5, 0.3), Eigen::Vector3d(0.5, 0, 0.5)}) {
    const Eigen::Vector3d kappa = curvatureMatrix(t, L) * q;
    EXPECT_NEAR(kappa[0], 2 * a, 1e-11);
    EXPECT_NEAR(kappa[1], 2 * c, 1e-11);
    EXPECT_NEAR(kappa[2], 2 * b, 1e-11);
    // The rotations are the exact slopes at any point.
    const Eigen::Vector2d p = L[0] * t.xy[0] + L[1] * t.xy[1] + L[2] * t.xy[2];
    const Eigen::Vector2d beta = rotationMatrix(t, L) * q;
    EXPECT_NEAR(beta.x(), 2 * a * p.x() + b * p.y() + d, 1e-11);
    EXPECT_NEAR(beta.y(), b * p.x() + 2 * c * p.y() + e, 1e-11);
  }
}

// Rigid motions (w = f + d x + e y) store no energy: K q = 0 to rounding.
TEST(DktElement, RigidMotionsAreFreeOfStrain) {
  const Triangle t{{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0.3), Eigen::Vector2d(0.4, 1.1)}};
  const ElementMatrix K =
      stiffness(t, [](const Eigen::Vector2d&) { return bendingRigidity(1.0, 0.3); });
  Eigen::Matrix<double, 9, 1> q;
  for (int k = 0; k < 3; ++k)
    q.segment<3>(3 * k) << 0.5 + 0.3 * t.xy[k].x() - 0.7 * t.xy[k].y(), 0.3, -0.7;
  EXPECT_LT((K * q).norm(), 1e-13 * K.norm());
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
}

Planform rectangle(double chord, double span) {
  return Planform({{0.0, 0.0, chord, 0.0}, {span, 0.0, chord, 0.0}});
}

// A plate of D = 1 N m, m = 1 kg/m^2, and the rotary inertia of a solid plate of h / a = 1e-3
// (m h^2 / 12): Kirchhoff's plate to 1e-6 in frequency.
PlateSection thinPlate(const Eigen::Vector2d&) {
  return {bendingRigidity(1.0, 0.3), 1.0, 1e-6 / 12.0};
}

// Leissa, Vibration of Plates, NASA SP-160 (1969), table 4.33 (Barton's Ritz solution, J. Appl.
// Mech. 18, 1951): the square cantilever plate, nu = 0.3, lambda = omega a^2 sqrt(rho h / D) =
// 3.492, 8.525, 21.43, 27.33, 31.11. Ritz values are upper bounds. The test asks of the 32 x 32
// mesh 1 %; of the three meshes monotone convergence from below (the lumped mass lowers the
// frequencies more than the element stiffens them) of second order (the DKT's energy error is
// O(h^2)); and of the Richardson extrapolation (order 2) of the two finest that it stays below
// the upper bound and within 1 % of it (it gives 3.471, 8.507, 21.28, 27.20, 30.95).
TEST(PlateModes, SquareCantileverMatchesLeissa) {
  const double leissa[5] = {3.492, 8.525, 21.43, 27.33, 31.11};
  std::vector<std::vector<double>> lambda;
  for (const int n : {8, 16, 32}) {
    const PlateMesh mesh = meshPlanform(rectangle(1.0, 1.0), n, n);
    const PlateModes modes = plateModes(mesh, thinPlate, {}, 5);
    lambda.push_back(modes.omega);
  }
  for (int m = 0; m < 5; ++m) {
    const double l8 = lambda[0][m], l16 = lambda[1][m], l32 = lambda[2][m];
    const double order = std::log2((l16 - l8) / (l32 - l16));
    std::printf("mode %d: %.4f %.4f %.4f  Leissa %.3f  error %.2f %%  order %.2f\n", m + 1, l8, l16,
                l32, leissa[m], 100 * (l32 / leissa[m] - 1), order);
    const double richardson = l32 + (l32 - l16) / 3.0;
    EXPECT_NEAR(l32 / leissa[m], 1.0, 0.01) << "mode " << m + 1;
    EXPECT_LT(l8, l16) << "mode " << m + 1;
    EXPECT_LT(l16, l32) << "mode " << m + 1;
    EXPECT_LT(richardson, leissa[m]) << "mode " << m + 1;
    EXPECT_GT(richardson / leissa[m], 0.99) << "mode " << m + 1;
    EXPECT_GT(order, 1.6) << "mode " << m + 1;
    EXPECT_LT(order, 2.6) << "mode " << m + 1;
  }
}

// A cantilever strip of length L = 1 m and width b = L / 20: a beam of EI = E h^3 b / 12 =
// D (1 - nu^2) b (the narrow strip bends freely across: anticlastically), m' = m b, so
// omega_1 = 1.8751^2 sqrt(EI / (m' L^4)), omega_2 = 4.6941^2 sqrt(...) (Euler-Bernoulli). The
// plate is a little stiffer than the beam (the strip's width restrains the anticlastic bending
// near the root): within 1 %.
TEST(PlateModes, NarrowStripApproachesEulerBernoulli) {
  const double nu = 0.3, b = 0.05;
  const PlateMesh mesh = meshPlanform(rectangle(b, 1.0), 4, 80);
  const PlateModes modes = plateModes(mesh, thinPlate, {}, 2);
  const double beam = std::sqrt((1.0 - nu * nu) * b / b);
  const double omega_1 = 1.8751 * 1.8751 * beam, omega_2 = 4.6941 * 4.6941 * beam;
  std::printf("strip: %.5f %.5f against %.5f %.5f\n", modes.omega[0], modes.omega[1], omega_1,
              omega_2);
  EXPECT_NEAR(modes.omega[0] / omega_1, 1.0, 0.01);
  EXPECT_NEAR(modes.omega[1] / omega_2, 1.0, 0.01);
  EXPECT_NEAR(modes.mass, b, 1e-12);
}

// A line mass along the strip's centreline, root to tip, of the strip's own mass per length: a
// uniform beam of twice the mass, so every frequency falls by 1 / sqrt(2): within 0.2 % (0.03 and
// 0.06 % when written: the line's pieces are lumped at the centreline's nodes, the plate's mass at
// every node of each row, so the two differ only in how the rows' mass sits across the chord).
// The mass it adds is its own, to rounding.
TEST(PlateModes, ALineMassAlongAStripIsTheBeamsMassDoubled) {
  const double b = 0.05;
  const PlateMesh mesh = meshPlanform(rectangle(b, 1.0), 4, 80);
  const PlateModes bare = plateModes(mesh, thinPlate, {}, 2);
  const std::vector<PointMass> line =
      lineMassPoints({{0.5 * b, 0.0}, {0.5 * b, 1.0}, b * 1.0}, 4 * 84);
  const PlateModes loaded = plateModes(mesh, thinPlate, line, 2);
  EXPECT_NEAR(loaded.mass, 2.0 * b, 1e-12);
  for (int m = 0; m < 2; ++m) {
    const double ratio = loaded.omega[std::size_t(m)] / bare.omega[std::size_t(m)];
    RecordProperty("ratio_" + std::to_string(m + 1), std::to_string(ratio * std::sqrt(2.0)));
    EXPECT_NEAR(ratio, 1.0 / std::sqrt(2.0), 0.002 / std::sqrt(2.0)) << m;
  }
}

// The completely free square plate, nu = 0.3: lambda = omega a^2 sqrt(rho h / D) = 13.49, 19.79,
// 24.43, 35.02, 35.02 after its three rigid motions (Leissa, Vibration of Plates, NASA SP-160,
// 1969, the Ritz solution: upper bounds; as code_aster's benchmark SDLS01 quotes them,
// V2.03.001). Of the three meshes the test asks what it asks of the cantilever: monotone
// convergence from below of second order, the 32 x 32 mesh and the Richardson extrapolation
// of the two finest below the upper bounds and within 1.5 % of them (when written: -0.30 to
// -1.32 % and -0.16 to -0.99 %, the extrapolation 13.468, 19.595, 24.270, 34.800).
TEST(PlateModes, FreeSquarePlateMatchesLeissa) {
  const double leissa[5] = {13.49, 19.79, 24.43, 35.02, 35.02};
  std::vector<std::vector<double>> lambda;
  for (const int n : {8, 16, 32}) {
    const PlateMesh mesh = meshPlanform(rectangle(1.0, 1.0), n, n);
    lambda.push_back(plateModes(mesh, thinPlate, {}, 5, RootEdge::Free).omega);
  }
  for (int m = 0; m < 5; ++m) {
    const double l8 = lambda[0][m], l16 = lambda[1][m], l32 = lambda[2][m];
    const double order = std::log2((l16 - l8) / (l32 - l16));
    const double richardson = l32 + (l32 - l16) / 3.0;
    std::printf(
        "free mode %d: %.4f %.4f %.4f  Leissa %.2f  error %.2f %%  order %.2f  "
        "extrapolated %.4f\n",
        m + 1, l8, l16, l32, leissa[m], 100 * (l32 / leissa[m] - 1), order, richardson);
    EXPECT_LT(l8, l16) << "mode " << m + 1;
    EXPECT_LT(l16, l32) << "mode " << m + 1;
    EXPECT_LT(l32, leissa[m]) << "mode " << m + 1;
    EXPECT_GT(l32 / leissa[m], 0.985) << "mode " << m + 1;
    EXPECT_LT(richardson, leissa[m]) << "mode " << m + 1;
    EXPECT_GT(richardson / leissa[m], 0.985) << "mode " << m + 1;
    EXPECT_GT(order, 1.6) << "mode " << m + 1;
    EXPECT_LT(order, 2.6) << "mode " << m + 1;
  }
}

// The lumped mass of each node of a plate of m = 1 kg/m^2 (a third of each triangle's).
std::vector<double> nodeMasses(const PlateMesh& mesh) {
  std::vector<double> mass(mesh.nodes.size(), 0.0);
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e)
    for (const int a : mesh.triangles[e]) mass[std::size_t(a)] += area(mesh.triangle(e)) / 3.0;
  return mass;
}

// Half the free square plate, its root on the plane of symmetry (the mesh is the full one's
// half: the chessboard of diagonals is mirror-symmetric): the full plate's modes symmetric about
// that line, its 2nd, 3rd and one of its 4th and 5th (the 1st twists: odd about both centre
// lines), to the eigensolver's tolerance; after the rigid plunge and pitch, which its modes are
// M-orthogonal to (sum m w and sum m w x against sum m |w| and sum m |w x|: to 1e-6, the rotary
// inertia's share of the products, 1e-7 of the plate's, and rounding).
TEST(PlateModes, HalfAFreePlateOnItsPlaneOfSymmetryHasTheSymmetricModes) {
  const PlateModes full =
      plateModes(meshPlanform(rectangle(1.0, 1.0), 32, 32), thinPlate, {}, 5, RootEdge::Free);
  const PlateMesh mesh = meshPlanform(rectangle(1.0, 0.5), 32, 16);
  const PlateModes half = plateModes(mesh, thinPlate, {}, 3, RootEdge::Symmetry);
  ASSERT_EQ(half.omega.size(), 3u);
  for (int m = 0; m < 3; ++m)
    EXPECT_NEAR(half.omega[std::size_t(m)] / full.omega[std::size_t(m + 1)], 1.0, 1e-8)
        << "mode " << m + 1;
  const std::vector<double> mass = nodeMasses(mesh);
  for (int m = 0; m < 3; ++m) {
    double plunge = 0.0, pitch = 0.0, plunge_scale = 0.0, pitch_scale = 0.0;
    for (std::size_t a = 0; a < mesh.nodes.size(); ++a) {
      const double w = half.shapes(Eigen::Index(3 * a), m), x = mesh.nodes[a].x() - 0.5;
      plunge += mass[a] * w;
      pitch += mass[a] * w * x;
      plunge_scale += mass[a] * std::abs(w);
      pitch_scale += mass[a] * std::abs(w * x);
    }
    EXPECT_LT(std::abs(plunge), 1e-6 * plunge_scale) << "mode " << m + 1;
    EXPECT_LT(std::abs(pitch), 1e-6 * pitch_scale) << "mode " << m + 1;
    // The plane of symmetry holds dw/dy = 0, nothing else: the root moves.
    double root_w = 0.0, root_slope = 0.0;
    for (int i = 0; i <= mesh.chordwise; ++i) {
      root_w = std::max(root_w, std::abs(half.shapes(Eigen::Index(3 * mesh.node(i, 0)), m)));
      root_slope =
          std::max(root_slope, std::abs(half.shapes(Eigen::Index(3 * mesh.node(i, 0) + 2), m)));
    }
    EXPECT_GT(root_w, 0.1 * half.shapes.col(m)
                                .segment(0, 3 * Eigen::Index(mesh.nodes.size()))
                                .cwiseAbs()
                                .maxCoeff())
        << "mode " << m + 1;
    EXPECT_EQ(root_slope, 0.0) << "mode " << m + 1;
  }
}

// The orthotropic stiffness: with E1 = E2, G12 = E / (2 (1 + nu)) it is the isotropic one at any
// fibre angle (to rounding); turned by 90 deg, D11 and D22 trade places; and the energy of a
// curvature is the same computed in the fibre axes or, turned, in the body axes.
TEST(OrthotropicPlate, ReducesToIsotropicAndTurnsLikeATensor) {
  const double E = 71e9, nu = 0.33, h3 = 1e-6;
  for (const double theta : {0.0, 0.3, 1.1}) {
    const Eigen::Matrix3d D = orthotropicRigidity(E, E, nu, E / (2 * (1 + nu)), theta, h3 / 12);
    EXPECT_LT((D - bendingRigidity(E * h3 / (12 * (1 - nu * nu)), nu)).norm(), 1e-12 * D.norm());
  }
  const double E1 = 3.2e9, E2 = 0.4e9, nu12 = 0.3, G12 = 0.45e9;
  const Eigen::Matrix3d D0 = orthotropicRigidity(E1, E2, nu12, G12, 0.0, 1.0);
  const Eigen::Matrix3d D90 = orthotropicRigidity(E1, E2, nu12, G12, M_PI / 2, 1.0);
  EXPECT_NEAR(D90(0, 0), D0(1, 1), 1e-6);
  EXPECT_NEAR(D90(1, 1), D0(0, 0), 1e-6);
  EXPECT_NEAR(D90(0, 2), 0.0, 1e-6);
  // A curvature in the body axes and the same in the fibre axes (theta = 0.7) store one energy.
  const double th = 0.7, c = std::cos(th), s = std::sin(th);
  const Eigen::Matrix2d K_body{{0.3, -0.2}, {-0.2, 1.1}};  // w_xx, w_xy; w_xy, w_yy
  Eigen::Matrix2d R;
  R << c, -s, s, c;  // fibre axis 1 = R e_x
  const Eigen::Matrix2d K_fibre = R.transpose() * K_body * R;
  const Eigen::Vector3d k_body(K_body(0, 0), K_body(1, 1), 2 * K_body(0, 1));
  const Eigen::Vector3d k_fibre(K_fibre(0, 0), K_fibre(1, 1), 2 * K_fibre(0, 1));
  const Eigen::Matrix3d D = orthotropicRigidity(E1, E2, nu12, G12, th, 1.0);
  EXPECT_NEAR(k_body.dot(D * k_body), k_fibre.dot(D0 * k_fibre), 1e-6 * k_fibre.dot(D0 * k_fibre));
}

// A narrow cantilever strip along y of an orthotropic plate bends as a beam of the modulus along
// it, free to bend across (anticlastically): 1 / S_yy of the compliance, E1 with the fibres
// along the span, E2 across; Euler-Bernoulli's first frequency within 1 % (as the isotropic
// strip above).
TEST(OrthotropicPlate, NarrowStripsBendWithTheModulusAlongThem) {
  const double E1 = 3.2e9, E2 = 0.4e9, nu12 = 0.3, G12 = 0.45e9, rho = 400.0, h = 0.01;
  const double b = 0.05, L = 1.0;
  const PlateMesh mesh = meshPlanform(rectangle(b, L), 4, 80);
  for (const auto& [theta, E] : {std::pair{M_PI / 2, E1}, std::pair{0.0, E2}}) {
    const Eigen::Matrix3d D = orthotropicRigidity(E1, E2, nu12, G12, theta, h * h * h / 12);
    const PlateModes modes = plateModes(
        mesh,
        [&](const Eigen::Vector2d&) {
          return PlateSection{D, rho * h, rho * h * h * h / 12};
        },
        {}, 1);
    const double EI = E * b * h * h * h / 12, m = rho * h * b;
    const double omega_1 = 1.8751 * 1.8751 * std::sqrt(EI / (m * L * L * L * L));
    std::printf("orthotropic strip theta %.2f: %.5f against %.5f\n", theta, modes.omega[0],
                omega_1);
    EXPECT_NEAR(modes.omega[0] / omega_1, 1.0, 0.01) << "theta " << theta;
  }
}

// The plugin end to end: a solid aluminium square plate and a two-skin one, each clamped at
// y = 0, give Leissa's first two frequencies through their section laws (D = E h^3 /
// (12 (1 - nu^2)), m = rho h; D = E t_s h^2 / (2 (1 - nu^2)), m = 2 f rho t_s), within the 1 % of
// the element test on its 32 x 32 mesh.
constexpr const char* kSquare = R"(
rigid: none
planform: rectangle
rectangle_m: [1.0, 0.5, 2.0, 2.0]
youngs_modulus_pa: 71e9
poisson_ratio: 0.3
density_kg_m3: 2800
modes: 2
damping_ratio: 0.01
chordwise_elements: 32
spanwise_elements: 32
)";

TEST(PlatePlugin, SectionLawsGiveLeissasFrequencies) {
  const double a = 2.0, E = 71e9, nu = 0.3, rho = 2800;
  struct Case {
    const char* keys;
    double D, m;
  };
  const double h = 0.01, ts = 0.002, hs = 0.05, f = 1.63;
  const Case cases[] = {
      {"law: solid\ndepth: uniform\ndepth_m: 0.01\n", E * h * h * h / (12 * (1 - nu * nu)),
       rho * h},
      {"law: two_skin\ndepth: uniform\ndepth_m: 0.05\nskin_thickness_m: 0.002\nmass_factor: 1.63\n",
       E * ts * hs * hs / (2 * (1 - nu * nu)), 2 * f * rho * ts}};
  for (const Case& c : cases) {
    const auto plate = test::makePlugin<StructuralModel>("plate", std::string(kSquare) + c.keys);
    const auto modes = plate->modes();
    ASSERT_EQ(modes.size(), 2u);
    const double scale = std::sqrt(c.D / c.m) / (a * a);
    EXPECT_NEAR(modes[0].omega / (3.492 * scale), 1.0, 0.01) << c.keys;
    EXPECT_NEAR(modes[1].omega / (8.525 * scale), 1.0, 0.01) << c.keys;
    // Mass-normalised over the plate; the mode moves the plate and its mirror image, two wings.
    EXPECT_EQ(modes[0].generalized_mass, 2.0);
    EXPECT_EQ(modes[0].zeta, 0.01);
  }
}

// Shapes where the aerodynamic surface asks for them: zero inboard of the clamped root (the
// body), the mirror image at y < 0 (w even in y, dw/dy odd), slopes that are the derivatives of
// the deflection (central differences over 2 mm against the rotation, within 1 % of the tip's
// slope: the element's w is linear over a triangle, its slopes quadratic), and off the plate
// the nearest point's shape continued smoothly and boundedly.
TEST(PlatePlugin, ShapesAreClampedMirroredAndConsistent) {
  const auto plate = test::makePlugin<StructuralModel>(
      "plate", std::string(kSquare) + "law: solid\ndepth: uniform\ndepth_m: 0.01\n");
  const std::vector<Eigen::Vector3d> p = {
      {2.0, 0.3, 0.0},    // inboard of the root (y = 0.5)
      {2.3, 2.1, 0.05},   // on the plate
      {2.3, -2.1, 0.05},  // its mirror image
      {2.3, 2.501, 0.0}, {2.3, 2.499, 0.0}, {2.301, 2.5, 0.0},
      {2.299, 2.5, 0.0}, {2.3, 2.5, 0.0},  // mid-span, for the slopes
      {3.0, 2.5, 0.0},                     // the trailing edge (x = 3) ...
      {3.2, 2.5, 0.0}};                    // ... and 0.2 m behind it
  std::vector<ModeSample> s(2 * p.size());
  plate->shapes(p, s);
  for (int m = 0; m < 2; ++m) {
    const ModeSample* q = &s[std::size_t(m) * p.size()];
    EXPECT_EQ(q[0].displacement.norm() + q[0].rotation.norm(), 0.0);
    EXPECT_EQ(q[1].displacement.z(), q[2].displacement.z());
    EXPECT_EQ(q[1].rotation.x(), -q[2].rotation.x());
    EXPECT_EQ(q[1].rotation.y(), q[2].rotation.y());
    const double dw_dy = (q[3].displacement.z() - q[4].displacement.z()) / 0.002;
    const double dw_dx = (q[5].displacement.z() - q[6].displacement.z()) / 0.002;
    const double slope = q[7].rotation.norm();
    ASSERT_GT(slope, 0.0);
    EXPECT_NEAR(dw_dy, q[7].rotation.x(), 0.01 * slope) << "mode " << m + 1;
    EXPECT_NEAR(-dw_dx, q[7].rotation.y(), 0.01 * slope) << "mode " << m + 1;
    // Off the plate, 0.2 m behind the trailing edge (chord 2 m): w(3) - rotation_y 0.2 l/(l + 0.2)
    // (rotation_y = -dw/dx), the same rotation.
    EXPECT_NEAR(q[9].displacement.z(),
                q[8].displacement.z() - 0.2 * (2.0 / 2.2) * q[8].rotation.y(), 1e-12);
    EXPECT_EQ(q[9].rotation, q[8].rotation);
    EXPECT_NE(q[8].rotation.y(), 0.0);
  }
}

// Inputs the plate cannot use are refused by key.
TEST(PlatePlugin, InconsistentKeysAreNamed) {
  const auto message = [](const std::string& keys) {
    try {
      test::makePlugin<StructuralModel>("plate", std::string(kSquare) + keys);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(message("law: solid\ndepth: uniform\n"),
              ::testing::HasSubstr("depth_m: missing required key with depth: uniform"));
  EXPECT_THAT(message("law: solid\ndepth: parabolic\n"),
              ::testing::HasSubstr("thickness_ratio: missing required key"));
  EXPECT_THAT(message("law: two_skin\ndepth: uniform\ndepth_m: 0.05\n"),
              ::testing::HasSubstr("skin_thickness_m: missing required key with law: two_skin"));
  EXPECT_THAT(message("law: solid\ndepth: uniform\ndepth_m: 0.01\ne1_pa: 3e9\n"),
              ::testing::HasSubstr("e1_pa: is not read with material: isotropic"));
  EXPECT_THAT(message("material: orthotropic\nlaw: solid\ndepth: uniform\ndepth_m: 0.01\n"),
              ::testing::HasSubstr("youngs_modulus_pa: is not read with material: orthotropic"));
  EXPECT_THAT(message("law: solid\ndepth: uniform\ndepth_m: 0.01\npoint_masses: [1, 2]\n"),
              ::testing::HasSubstr("point_masses: expected triples x, y, mass; found 2 numbers"));
  EXPECT_THAT(message("law: solid\ndepth: uniform\ndepth_m: 0.01\nline_masses: [0, 0, 1, 1]\n"),
              ::testing::HasSubstr("line_masses: expected quintuples x1, y1, x2, y2, mass per "
                                   "length; found 4 numbers"));
  EXPECT_THAT(message("law: solid\ndepth: uniform\ndepth_m: 0.01\nline_masses: [1, 1, 1, 1, 3]\n"),
              ::testing::HasSubstr("line_masses: line 1: its ends are the same point"));
  EXPECT_THAT(message("law: solid\ndepth: uniform\ndepth_m: 0.01\nroot: symmetry\n"),
              ::testing::HasSubstr("root: symmetry needs the plate's root on the plane of "
                                   "symmetry y = 0; found it at y = 0.5"));
  std::string wing = std::string(kSquare) + "law: solid\ndepth: uniform\ndepth_m: 0.01\n";
  wing.replace(wing.find("planform: rectangle"), 19, "planform: wing");
  std::string text;
  try {
    test::makePlugin<StructuralModel>("plate", wing);
  } catch (const Error& e) {
    text = e.what();
  }
  EXPECT_THAT(text, ::testing::HasSubstr(
                        "planform: wing needs the workflow's geometry section with a wing"));
}

}  // namespace
}  // namespace gustwb::plate
