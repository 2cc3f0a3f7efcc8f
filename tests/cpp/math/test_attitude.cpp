// Attitude math: round trips and identities over awkward cases, each branch on both sides of its
// threshold, the paper's PRP addition/subtraction against quaternion composition.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "math/attitude.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolClosedForm = 1e-12;
constexpr double kTolRoundTrip = 1e-13;
constexpr double kTolPrp = 1e-14;

double maxAbs(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff(); }

// Same attitude up to the EP sign.
double epDistance(const Vec4& a, const Vec4& b) {
  return std::min((a - b).cwiseAbs().maxCoeff(), (a + b).cwiseAbs().maxCoeff());
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(rng), n(rng), n(rng));
  return v / v.norm();
}

// Awkward principal angles: identity, tiny, moderate, pi/2, near pi, exactly pi.
std::vector<double> awkwardAngles() {
  return {0.0, 1e-12, 1e-8, 1e-8 * 0.999, 1e-8 * 1.001, 0.3, kPi / 2, 2.5, kPi - 1e-9, kPi};
}

std::vector<Vec3> awkwardAxes() {
  return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1, 1, 1).normalized(),
          Vec3(-0.3, 0.2, -0.9).normalized()};
}

// Independent DCM of a principal rotation via Rodrigues with the frame (passive) convention.
Mat3 referenceDcm(const Vec3& e, double phi) {
  Mat3 ex;
  ex << 0, -e(2), e(1), e(2), 0, -e(0), -e(1), e(0), 0;
  return std::cos(phi) * Mat3::Identity() - std::sin(phi) * ex +
         (1 - std::cos(phi)) * e * e.transpose();
}

struct AwkwardCase {
  Vec3 axis;
  double angle;
};

std::vector<AwkwardCase> awkwardCases() {
  std::vector<AwkwardCase> out;
  for (const Vec3& e : awkwardAxes()) {
    for (double a : awkwardAngles()) out.push_back({e, a});
  }
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0.0, kPi);
  for (int i = 0; i < 200; ++i) out.push_back({randomUnit(rng), u(rng)});
  return out;
}

TEST(Tilde, CrossProductAndVee) {
  const Vec3 v(0.3, -1.2, 2.0), w(-0.7, 0.1, 0.4);
  EXPECT_LT((tilde(v) * w - v.cross(w)).norm(), kTolClosedForm);
  EXPECT_LT((vee(tilde(v)) - v).norm(), kTolClosedForm);
  EXPECT_EQ(tilde(v)(2, 2), 0.0);  // Eq. 13 corrected: lower-right entry is 0
}

TEST(SingleAxis, MatchesSchaubJunkinsForm) {
  const double a = 0.4;
  EXPECT_DOUBLE_EQ(c1(a)(1, 2), std::sin(a));
  EXPECT_DOUBLE_EQ(c2(a)(0, 2), -std::sin(a));
  EXPECT_DOUBLE_EQ(c3(a)(0, 1), std::sin(a));
  for (int axis = 1; axis <= 3; ++axis) {
    const Mat3 c = singleAxisDcm(axis, a);
    EXPECT_LT(maxAbs(c, referenceDcm(Vec3::Unit(axis - 1), a)), kTolClosedForm);
  }
  EXPECT_THROW(singleAxisDcm(0, a), std::invalid_argument);
  EXPECT_THROW(singleAxisDcm(4, a), std::invalid_argument);
  EXPECT_THROW(singleAxisDcm(1, std::nan("")), std::invalid_argument);
}

TEST(Euler2, PaperEq11For12Sequence) {
  const double psi = 0.35, phi = -0.6;
  const Mat3 c = euler2ToDcm(1, 2, psi, phi);
  Mat3 eq11;
  eq11 << std::cos(phi), std::sin(phi) * std::sin(psi), -std::sin(phi) * std::cos(psi), 0,
      std::cos(psi), std::sin(psi), std::sin(phi), -std::cos(phi) * std::sin(psi),
      std::cos(phi) * std::cos(psi);
  EXPECT_LT(maxAbs(c, eq11), kTolClosedForm);
  // Corrected Eq. 24.
  EXPECT_NEAR(std::atan2(c(1, 2), c(1, 1)), psi, kTolClosedForm);
  EXPECT_NEAR(std::atan2(c(2, 0), c(0, 0)), phi, kTolClosedForm);
  EXPECT_EQ(c(1, 0), 0.0);  // [FM]_21 is identically zero
}

TEST(Euler2, RoundTripEverySequenceAndQuadrant) {
  const std::vector<double> angles = {-3.0, -kPi / 2, -0.5, 0.0, 1e-9, 0.7, kPi / 2, 2.9, kPi};
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) {
      if (i == j) continue;
      for (double a : angles) {
        for (double b : angles) {
          const Mat3 c = euler2ToDcm(i, j, a, b);
          const Vec2 ab = dcmToEuler2(i, j, c);
          // Angles come back in (-pi, pi]; compare the DCMs they build and the wrapped angles.
          EXPECT_LT(maxAbs(euler2ToDcm(i, j, ab(0), ab(1)), c), kTolClosedForm)
              << i << "-" << j << " a=" << a << " b=" << b;
          EXPECT_NEAR(std::remainder(ab(0) - a, 2 * kPi), 0.0, kTolClosedForm);
          EXPECT_NEAR(std::remainder(ab(1) - b, 2 * kPi), 0.0, kTolClosedForm);
        }
      }
    }
  }
}

TEST(Euler2, SingularityIsRejectedAndNeighbourhoodWorks) {
  // For (1-2) the singular DCMs have |C_21| = 1: the gimbal's axis 2 along the mount's axis 1.
  const Mat3 singular = c3(kPi / 2);  // C_21 = -1
  EXPECT_THROW(dcmToEuler2(1, 2, singular), std::invalid_argument);
  try {
    dcmToEuler2(1, 2, singular);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("singularity"), std::string::npos);
  }
  // Just off the singularity (row norm ~1e-6 >> kEuler2Singular) the angles are defined.
  EXPECT_NO_THROW(dcmToEuler2(1, 2, c3(kPi / 2 - 1e-6)));
  EXPECT_THROW(dcmToEuler2(1, 1, Mat3::Identity()), std::invalid_argument);
  EXPECT_THROW(euler2ToDcm(2, 2, 0.1, 0.2), std::invalid_argument);
}

TEST(Euler3, TwelveSequences) {
  const Vec3 ang(0.3, -0.8, 1.9);
  int count = 0;
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j)
      for (int k = 1; k <= 3; ++k) {
        if (i == j || j == k) continue;
        ++count;
        const Mat3 c = euler3ToDcm(i, j, k, ang);
        const Mat3 expect = referenceDcm(Vec3::Unit(k - 1), ang(2)) *
                            referenceDcm(Vec3::Unit(j - 1), ang(1)) *
                            referenceDcm(Vec3::Unit(i - 1), ang(0));
        EXPECT_LT(maxAbs(c, expect), kTolClosedForm);
      }
  EXPECT_EQ(count, 12);
  EXPECT_THROW(euler3ToDcm(1, 1, 2, ang), std::invalid_argument);
  EXPECT_THROW(euler3ToDcm(1, 2, 2, ang), std::invalid_argument);
}

TEST(PrincipalRotation, DcmMatchesReference) {
  for (const auto& c : awkwardCases()) {
    EXPECT_LT(maxAbs(principalRotationToDcm(c.axis, c.angle), referenceDcm(c.axis, c.angle)),
              kTolClosedForm);
    EXPECT_LT(maxAbs(prvToDcm(c.axis * c.angle), referenceDcm(c.axis, c.angle)), kTolClosedForm);
  }
  EXPECT_THROW(principalRotationToDcm(Vec3::Zero(), 0.1), std::invalid_argument);
  EXPECT_THROW(principalRotationToDcm(Vec3(1e-13, 0, 0), 0.1), std::invalid_argument);
  EXPECT_THROW(principalRotationToDcm(Vec3(std::nan(""), 0, 1), 0.1), std::invalid_argument);
}

TEST(Ep, SheppardRoundTripOverAwkwardCases) {
  for (const auto& c : awkwardCases()) {
    const Mat3 dcm = referenceDcm(c.axis, c.angle);
    const Vec4 b = dcmToEp(dcm);
    EXPECT_GE(b(0), 0.0);
    EXPECT_NEAR(b.norm(), 1.0, kTolRoundTrip);
    Vec4 expect;
    expect << std::cos(c.angle / 2), c.axis * std::sin(c.angle / 2);
    EXPECT_LT(epDistance(b, expect), kTolRoundTrip) << "angle " << c.angle;
    EXPECT_LT(maxAbs(epToDcm(b), dcm), kTolRoundTrip);
  }
}

TEST(Ep, SheppardEachPivot) {
  // Each of the four pivots is the largest for one of these attitudes.
  const std::vector<Mat3> dcms = {Mat3::Identity(), c1(kPi), c2(kPi), c3(kPi),
                                  c1(3.0),          c2(3.0), c3(3.0)};
  for (const Mat3& d : dcms) {
    EXPECT_LT(maxAbs(epToDcm(dcmToEp(d)), d), kTolRoundTrip);
  }
}

TEST(Ep, RejectsNonOrthonormalAndNonFinite) {
  Mat3 bad = Mat3::Identity();
  bad(0, 1) = 1e-6;
  EXPECT_THROW(dcmToEp(bad), std::invalid_argument);
  EXPECT_THROW(dcmToEp(-Mat3::Identity()), std::invalid_argument);  // det = -1
  Mat3 nan = Mat3::Identity();
  nan(2, 2) = std::nan("");
  EXPECT_THROW(dcmToEp(nan), std::invalid_argument);
  // Within the stated tolerance it is accepted.
  Mat3 ok = Mat3::Identity();
  ok(0, 1) = 0.5e-9;
  EXPECT_NO_THROW(dcmToEp(ok));
  EXPECT_THROW(epToDcm(Vec4::Zero()), std::invalid_argument);
  try {
    dcmToEp(bad);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dcm"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("1e-06"), std::string::npos);
  }
}

TEST(Prv, RoundTripBothSidesOfSmallAngleThreshold) {
  for (double phi : {0.0, 1e-12, kPrvSmallAngle * 0.5, kPrvSmallAngle * 0.999,
                     kPrvSmallAngle * 1.001, kPrvSmallAngle * 2.0, 1e-3}) {
    const Vec3 gamma = Vec3(0.6, -0.8, 0.0) * phi;
    const Vec4 b = prvToEp(gamma);
    EXPECT_NEAR(b(0), std::cos(phi / 2), 1e-16);
    EXPECT_LT((b.tail<3>() - Vec3(0.6, -0.8, 0.0) * std::sin(phi / 2)).norm(), 1e-16 + 1e-15 * phi);
    const Vec3 back = epToPrv(b);
    EXPECT_LT((back - gamma).norm(), 1e-15 * std::max(phi, 1e-300) + 1e-300) << phi;
  }
}

TEST(Prv, RoundTripAwkward) {
  for (const auto& c : awkwardCases()) {
    const Vec3 gamma = c.axis * c.angle;
    const Vec3 back = dcmToPrv(prvToDcm(gamma));
    if (c.angle < kPi - 1e-6) {
      EXPECT_LT((back - gamma).norm(), 1e-9 + kTolRoundTrip) << c.angle;
    } else {  // near pi: +e and -e are the same rotation
      EXPECT_LT(maxAbs(prvToDcm(back), prvToDcm(gamma)), kTolRoundTrip);
      EXPECT_NEAR(back.norm(), c.angle, 1e-7);
    }
    EXPECT_LE(back.norm(), kPi + 1e-15);
  }
}

TEST(Mrp, RoundTripShortSetAndShadow) {
  for (const auto& c : awkwardCases()) {
    const Mat3 dcm = referenceDcm(c.axis, c.angle);
    const Vec3 s = dcmToMrp(dcm);
    EXPECT_LE(s.norm(), 1.0 + 1e-15);
    EXPECT_LT(maxAbs(mrpToDcm(s), dcm), kTolRoundTrip);
    if (c.angle < kPi - 1e-6) {
      EXPECT_LT((s - c.axis * std::tan(c.angle / 4)).norm(), kTolRoundTrip);
    }
    if (s.norm() > 1e-6) {
      const Vec3 sh = mrpShadow(s);
      EXPECT_LT(maxAbs(mrpToDcm(sh), dcm), 1e-12);
      EXPECT_NEAR(sh.norm() * s.norm(), 1.0, kTolRoundTrip);
    }
    EXPECT_LT(maxAbs(prvToDcm(mrpToPrv(s)), dcm), kTolRoundTrip);
    // PRV -> MRP gives the same attitude (near pi possibly the other set of the pair).
    EXPECT_LT(maxAbs(mrpToDcm(prvToMrp(dcmToPrv(dcm))), dcm), kTolRoundTrip);
  }
  EXPECT_THROW(mrpShadow(Vec3::Zero()), std::invalid_argument);
}

TEST(Mrp, UncheckedMatchesChecked) {
  for (const auto& c : awkwardCases()) {
    const Mat3 dcm = referenceDcm(c.axis, c.angle);
    EXPECT_EQ(dcmToMrpUnchecked(dcm), dcmToMrp(dcm));
  }
}

TEST(Mrp, SwitchAtJustBelowAndAboveThreshold) {
  const Vec3 e = Vec3(1, 2, 2) / 3.0;
  const Vec3 below = e * (1.0 - 1e-12), at = e, above = e * (1.0 + 1e-12);
  EXPECT_EQ(mrpSwitch(below), below);
  EXPECT_EQ(mrpSwitch(at), at);
  EXPECT_LT((mrpSwitch(above) - mrpShadow(above)).norm(), 1e-15);
  EXPECT_LT(mrpSwitch(above).norm(), 1.0);
  EXPECT_EQ(mrpSwitch(e * 1.5, 2.0), e * 1.5);
  EXPECT_THROW(mrpSwitch(e, 0.5), std::invalid_argument);
}

TEST(Mrp, BmatKinematicsMatchesDcmDerivative) {
  // d/dt [BN] = -[omega~][BN]; sigmaDot = B(sigma) omega / 4 must describe the same motion.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 50; ++i) {
    const Vec3 s = randomUnit(rng) * 0.9 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Vec3 w = randomUnit(rng) * 0.3;
    const double h = 1e-6;
    const Vec3 sdot = mrpRate(s, w);
    const Mat3 dcmDotNum = (mrpToDcm(s + h * sdot) - mrpToDcm(s - h * sdot)) / (2 * h);
    EXPECT_LT(maxAbs(dcmDotNum, -tilde(w) * mrpToDcm(s)), 1e-8);
  }
  // B(sigma)^T B(sigma) = (1 + sigma^2)^2 I
  const Vec3 s(0.1, -0.4, 0.3);
  EXPECT_LT(maxAbs(bmatMrp(s).transpose() * bmatMrp(s),
                   std::pow(1 + s.squaredNorm(), 2) * Mat3::Identity()),
            kTolClosedForm);
}

TEST(Composition, EpAndMrpMatchDcmProducts) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, kPi);
  for (int i = 0; i < 100; ++i) {
    const Mat3 bn = referenceDcm(randomUnit(rng), u(rng));
    const Mat3 fb = referenceDcm(randomUnit(rng), u(rng));
    const Mat3 fn = fb * bn;
    EXPECT_LT(maxAbs(epToDcm(epCompose(dcmToEp(fb), dcmToEp(bn))), fn), kTolRoundTrip);
    EXPECT_LT(maxAbs(epToDcm(epRelative(dcmToEp(fn), dcmToEp(bn))), fb), kTolRoundTrip);
    EXPECT_LT(maxAbs(mrpToDcm(mrpCompose(dcmToMrp(fb), dcmToMrp(bn))), fn), kTolRoundTrip);
    EXPECT_LT(maxAbs(mrpToDcm(mrpRelative(dcmToMrp(fn), dcmToMrp(bn))), fb), kTolRoundTrip);
  }
}

TEST(PaperPrp, AdditionAndSubtractionMatchQuaternions) {
  for (const auto& c1case : awkwardCases()) {
    for (const auto& c2case : {awkwardCases()[7], awkwardCases()[23], awkwardCases()[240]}) {
      const PrincipalRotation p1{c1case.axis, c1case.angle};
      const PrincipalRotation p2{c2case.axis, c2case.angle};
      // Eq. 19: "p1 first, then p2".
      const PrincipalRotation sum = prvAdd(p1, p2);
      const Vec4 qSum = epCompose(prvToEp(p2.axis * p2.angle), prvToEp(p1.axis * p1.angle));
      EXPECT_LT(epDistance(prvToEp(sum.axis * sum.angle), qSum), kTolPrp);
      // Eq. 16: R(p2) = R(rel) R(p1).
      const PrincipalRotation rel = prvSubtract(p2, p1);
      const Vec4 qRel = epRelative(prvToEp(p2.axis * p2.angle), prvToEp(p1.axis * p1.angle));
      EXPECT_LT(epDistance(prvToEp(rel.axis * rel.angle), qRel), kTolPrp);
      EXPECT_GE(rel.angle, 0.0);
      EXPECT_LE(rel.angle, kPi);
      EXPECT_NEAR(rel.axis.norm(), 1.0, 1e-15);
    }
  }
  EXPECT_THROW(prvAdd({Vec3::Zero(), 0.1}, {Vec3::UnitX(), 0.1}), std::invalid_argument);
  EXPECT_THROW(prvSubtract({Vec3::UnitX(), std::nan("")}, {Vec3::UnitX(), 0.1}),
               std::invalid_argument);
}

TEST(Slerp, EndsExactAndConstantRate) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, kPi);
  for (int i = 0; i < 50; ++i) {
    const Mat3 a = referenceDcm(randomUnit(rng), u(rng));
    const Mat3 b = referenceDcm(randomUnit(rng), u(rng));
    EXPECT_EQ(slerp(a, b, 0.0), a);
    EXPECT_EQ(slerp(a, b, 1.0), b);
    const double total = dcmToPrv(b * a.transpose()).norm();
    // Equal steps in u cover equal angles about one fixed axis.
    const int n = 8;
    Mat3 prev = a;
    Vec3 axis0 = Vec3::Zero();
    for (int k = 1; k <= n; ++k) {
      const Mat3 cur = slerp(a, b, double(k) / n);
      const Vec3 stepPrv = dcmToPrv(cur * prev.transpose());
      EXPECT_NEAR(stepPrv.norm(), total / n, 1e-12);
      if (k == 1) axis0 = stepPrv.normalized();
      if (total > 1e-6) {
        EXPECT_LT((stepPrv.normalized() - axis0).norm(), 1e-9);
      }
      prev = cur;
    }
  }
}

TEST(Slerp, SmallAngleBranchBothSides) {
  const Mat3 a = c1(0.2) * c3(-0.4);
  for (double d : {kSlerpSmallAngle * 0.5, kSlerpSmallAngle * 2.0, 1e-6}) {
    const Mat3 b = c2(d) * a;
    const Mat3 mid = slerp(a, b, 0.5);
    EXPECT_LT(maxAbs(mid, c2(d / 2) * a), 1e-15);
  }
  EXPECT_LT(maxAbs(slerp(a, a, 0.3), a), 1e-15);
}

TEST(Slerp, NearPiTakesShortPathAndExtrapolates) {
  const Mat3 a = Mat3::Identity();
  const Mat3 b = c3(kPi - 1e-9);
  const Mat3 mid = slerp(a, b, 0.5);
  EXPECT_NEAR(dcmToPrv(mid).norm(), (kPi - 1e-9) / 2, 1e-9);
  EXPECT_LT(maxAbs(slerp(a, c3(0.2), 2.0), c3(0.4)), 1e-14);
  EXPECT_THROW(slerp(a, b, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
