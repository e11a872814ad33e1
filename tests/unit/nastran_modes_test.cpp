// The Nastran SOL 103 reader: a mode set written here in the three GRID forms and in units of
// mm and t reads back exactly (to the conversion's rounding); rigid-body modes are left out and
// named; every malformed input gets one error with its file and line.
#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gustwb/error.hpp"
#include "nastran_modes.hpp"

namespace gustwb::modal {
namespace {

using ::testing::HasSubstr;

// Three grids, one in each of the bulk data's forms; x in mm.
const char* kBulk =
    "$ three grids\n"
    "BEGIN BULK\n"
    "GRID    1               5000.0  0.0     0.0\n"
    "GRID*   2                               6000.0          250.0\n"
    "*       -1.5+1\n"
    "GRID,3,,5000.,4.-3,0.\n"
    "CQUAD4  1       1       1       2       3       3\n"
    "ENDDATA\n";

std::string punchLine(const std::string& s, int record) {
  std::string l = s;
  l.resize(72, ' ');
  char r[16];
  std::snprintf(r, sizeof r, "%8d", record);
  return l + r + "\n";
}

// Mode 1 rigid (lambda ~ 0), modes 2 and 3 elastic (10 and 30 Hz, lambda to 17 digits so that
// they read back exactly); shapes in mm.
std::string punch() {
  std::string p;
  int r = 1;
  const double lambda[3] = {-1.2e-7, 400.0 * std::numbers::pi * std::numbers::pi,
                            3600.0 * std::numbers::pi * std::numbers::pi};
  for (int m = 0; m < 3; ++m) {
    p += punchLine("$EIGENVECTOR", r++);
    p += punchLine("$REAL OUTPUT", r++);
    char h[80];
    std::snprintf(h, sizeof h, "$EIGENVALUE = %24.16E  MODE = %5d", lambda[m], m + 1);
    p += punchLine(h, r++);
    for (int g = 1; g <= 3; ++g) {
      char l[80];
      std::snprintf(l, sizeof l, "%10d       G%18.6E%18.6E%18.6E", g, 0.0, 0.5 * m, 1.0 * g * m);
      p += punchLine(l, r++);
      p += punchLine("-CONT-                  1.0E+00           0.0E+00           0.0E+00", r++);
    }
    p += punchLine("       101       S      7.000000E+00", r++);  // a scalar point
    p += punchLine("-CONT-", r++);
  }
  return p;
}

const char* kF06 =
    "1    TEST                                           PAGE 4\n"
    "                          R E A L   E I G E N V A L U E S\n"
    "   MODE    EXTRACTION      EIGENVALUE    RADIANS    CYCLES    GENERALIZED   GENERALIZED\n"
    "    NO.       ORDER                                             MASS         STIFFNESS\n"
    "       1         1        -1.200000E-07  0.0  0.0  1.000000E+00  0.0\n"
    "       2         2         3.947842E+03  6.283185E+01  1.000000E+01  1.000000E+00  3.9E+03\n"
    "       3         3         3.553058E+04  1.884956E+02  3.000000E+01  2.500000E+00  8.9E+04\n"
    "1    TEST                                           PAGE 5\n";

const NastranUnits kMmTonnes{1e-3, 1e3, Eigen::Vector3d(-5.0, 0.0, 0.1)};

TEST(NastranModes, ReadsBackWhatWasWritten) {
  const NastranModes r = parseNastranModes({punch(), "m.pch"}, {kBulk, "m.bdf"},
                                           NastranText{kF06, "m.f06"}, kMmTonnes, 0.03);
  const ModeFile& f = r.modes;
  ASSERT_EQ(f.points.size(), 3u);
  EXPECT_EQ(f.points[0], Eigen::Vector3d(0.0, 0.0, 0.1));
  EXPECT_NEAR((f.points[1] - Eigen::Vector3d(1.0, 0.25, 0.1 - 0.015)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.points[2] - Eigen::Vector3d(0.0, 4e-6, 0.1)).norm(), 0.0, 1e-15);
  ASSERT_EQ(f.modes.size(), 2u);  // mode 1 is rigid
  EXPECT_EQ(f.modes[0].name, "nastran_2");
  EXPECT_NEAR(f.modes[0].frequency_hz, 10.0, 1e-12);
  EXPECT_NEAR(f.modes[1].frequency_hz, 30.0, 1e-12);
  EXPECT_EQ(f.modes[1].damping_ratio, 0.03);
  // Generalized mass: the f06's, times m_u L^2 = 1e-3 kg m^2.
  EXPECT_NEAR(f.modes[0].generalized_mass, 1e-3, 1e-18);
  EXPECT_NEAR(f.modes[1].generalized_mass, 2.5e-3, 1e-18);
  EXPECT_NEAR((f.modes[1].shape[2] - Eigen::Vector3d(0.0, 1e-3, 6e-3)).norm(), 0.0, 1e-18);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_THAT(r.notes[0], HasSubstr("m.pch:3: mode 1"));
  EXPECT_THAT(r.notes[0], HasSubstr("rigid-body mode and is left out"));
  EXPECT_THAT(r.notes[1], HasSubstr("mode 3 is not mass-normalised (generalized mass 2.5"));
}

TEST(NastranModes, WithoutTheF06TheShapesAreTakenAsMassNormalised) {
  const NastranModes r =
      parseNastranModes({punch(), "m.pch"}, {kBulk, "m.bdf"}, std::nullopt, kMmTonnes, 0.0);
  EXPECT_NEAR(r.modes.modes[1].generalized_mass, 1e-3, 1e-18);
  EXPECT_THAT(r.notes[0], HasSubstr("no f06 given"));
}

std::string errorOf(const std::string& pch, const std::string& bdf, const char* f06 = nullptr) {
  try {
    std::optional<NastranText> t;
    if (f06) t = NastranText{f06, "m.f06"};
    parseNastranModes({pch, "m.pch"}, {bdf, "m.bdf"}, t, {}, 0.0);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(NastranModes, EachMistakeIsNamedWithItsLine) {
  const std::string p = punch();
  EXPECT_THAT(errorOf(p, "GRID    1       2       5000.0  0.0     0.0\n"),
              HasSubstr("m.bdf:1: error: GRID 1: CP = 2: only the basic coordinate system"));
  EXPECT_THAT(errorOf(p, "GRID    1               5000.0  0.0     0.0     1\n"),
              HasSubstr("m.bdf:1: error: GRID 1: CD = 1"));
  EXPECT_THAT(errorOf(p, "GRID    1               5x00.0  0.0     0.0\n"),
              HasSubstr("m.bdf:1: error: GRID 1: expected X1 as a real number, found '5x00.0'"));
  EXPECT_THAT(errorOf(p, "INCLUDE 'grids.bdf'\n"), HasSubstr("m.bdf:1: error: INCLUDE"));
  EXPECT_THAT(errorOf(p, "GRID    1               1.0\nGRID    1               2.0\n"),
              HasSubstr("m.bdf:2: error: GRID 1 is given twice"));
  EXPECT_THAT(errorOf(p, "GRID*   1                               6000.0          250.0\n"),
              HasSubstr("m.bdf:1: error: a large-field GRID* needs its continuation"));
  EXPECT_THAT(errorOf(p, "GRID    1               5000.0  0.0     0.0\n"),
              HasSubstr("m.pch:3: error: grid 2 of mode 1 has no GRID card in m.bdf"));
  std::string no_cont = p;
  no_cont.erase(no_cont.find("-CONT-"), 81);
  EXPECT_THAT(errorOf(no_cont, kBulk), HasSubstr("m.pch:5: error: expected the -CONT- line"));
  std::string bad_t2 = p;
  bad_t2.replace(bad_t2.find("0.000000E+00"), 12, "0.0000?0E+00");
  EXPECT_THAT(errorOf(bad_t2, kBulk), HasSubstr("m.pch:4: error: expected T1 as a real number"));
  EXPECT_THAT(errorOf("$COMPLEX OUTPUT\n", kBulk), HasSubstr("m.pch:1: error: complex modes"));
  EXPECT_THAT(errorOf("         1       G  1.0  2.0  3.0\n", kBulk),
              HasSubstr("m.pch:1: error: a grid line before any '$EIGENVALUE"));
  EXPECT_THAT(errorOf("$EIGENVALUE = x MODE = 1\n", kBulk),
              HasSubstr("m.pch:1: error: expected '$EIGENVALUE = <lambda> MODE = <k>'"));
  EXPECT_THAT(errorOf("$TITLE = nothing\n", kBulk), HasSubstr("m.pch: error: no mode"));
  std::string other = kF06;
  other.replace(other.find("3.947842E+03"), 12, "3.947000E+03");
  EXPECT_THAT(errorOf(p, kBulk, other.c_str()),
              HasSubstr("m.f06:6: error: mode 2: eigenvalue 3947"));
  EXPECT_THAT(errorOf(p, kBulk, "no table here\n"), HasSubstr("m.f06: error: no REAL EIGENVALUES"));
}

}  // namespace
}  // namespace gustwb::modal
