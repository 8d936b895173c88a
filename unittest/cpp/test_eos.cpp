// Unit tests for the equations of state (sph_exlo_eos.h)

#include "sph_exlo_eos.h"
#include "sph_exlo_material.h"
#include "sph_exlo_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace SPHExlo_NS;

#ifndef SPHEXLO_SOURCE_DIR
#define SPHEXLO_SOURCE_DIR "/work/main"
#endif

namespace {

// Armco iron, SI units
constexpr double RHO0 = 7850.0;
constexpr double C0 = 3630.0;
constexpr double S = 1.8;
constexpr double GAMMA0 = 1.81;
constexpr double K = RHO0 * C0 * C0;    // rho0 c0^2 = 1.03438665e11 Pa

std::unique_ptr<MieGruneisenEOS> armco(std::vector<std::string> extra = {})
{
  std::vector<std::string> tokens = {"c0", "3630", "s", "1.8", "gamma", "1.81"};
  tokens.insert(tokens.end(), extra.begin(), extra.end());
  ParamList params("eos mie-gruneisen", tokens);
  return std::make_unique<MieGruneisenEOS>(RHO0, params);
}

// the message of the MaterialError thrown by f, or "" when none is thrown
template <class F> std::string material_error(F f)
{
  try {
    f();
  } catch (const MaterialError &e) {
    return e.what();
  }
  return "";
}

// EXPECT that f throws MaterialError whose message contains every fragment
template <class F> void expect_error(F f, const std::vector<std::string> &fragments)
{
  const std::string msg = material_error(f);
  ASSERT_FALSE(msg.empty()) << "no MaterialError thrown";
  for (const auto &frag : fragments)
    EXPECT_NE(msg.find(frag), std::string::npos) << "'" << frag << "' not in: " << msg;
}

}    // namespace

TEST(MieGruneisen, Construction)
{
  const auto eos = armco();
  EXPECT_STREQ(eos->style(), "mie-gruneisen");
  EXPECT_DOUBLE_EQ(eos->reference_density(), RHO0);
  EXPECT_DOUBLE_EQ(eos->reference_sound_speed(), C0);
  EXPECT_TRUE(eos->uses_energy());
  // mu_max = compression_limit / (s - 1) = 0.8 / 0.8
  EXPECT_DOUBLE_EQ(eos->mu_max(), 1.0);
  EXPECT_DOUBLE_EQ(armco({"compression_limit", "0.5"})->mu_max(), 0.5 / 0.8);

  ParamList no_gamma("eos mie-gruneisen", {"c0", "3630", "s", "1.8", "gamma", "0"});
  EXPECT_FALSE(MieGruneisenEOS(RHO0, no_gamma).uses_energy());
  // s <= 1: no Hugoniot singularity, no limit
  ParamList soft("eos mie-gruneisen", {"c0", "3630", "s", "1.0", "gamma", "1.81"});
  EXPECT_TRUE(std::isinf(MieGruneisenEOS(RHO0, soft).mu_max()));
}

TEST(MieGruneisen, PressureCompressionBranch)
{
  const auto eos = armco();
  const double rho = 1.1 * RHO0, e = 1.0e5;
  // mu = rho/rho0 - 1 = 0.1
  // p = rho0 c0^2 mu (1 + (1 - Gamma0/2) mu) / (1 - (s - 1) mu)^2 + Gamma0 rho0 e
  const double mu = 0.1;
  const double expected =
      K * mu * (1.0 + (1.0 - 0.5 * GAMMA0) * mu) / std::pow(1.0 - (S - 1.0) * mu, 2) +
      GAMMA0 * RHO0 * e;
  EXPECT_NEAR(eos->pressure(rho, e), expected, 1.0e-12 * std::fabs(expected));
  // the same number written out: 1.03438665e11 * 0.10095 / 0.8464 + 1.42085e9
  EXPECT_NEAR(eos->pressure(rho, e), 13757963931.651705, 1.0e-9 * 1.376e10);
}

TEST(MieGruneisen, PressureExpansionBranch)
{
  const auto eos = armco();
  const double rho = 0.95 * RHO0, e = 1.0e5;
  // mu = -0.05:  p = rho0 c0^2 mu + Gamma0 rho0 e = -5.17193325e9 + 1.42085e9
  const double expected = K * (-0.05) + GAMMA0 * RHO0 * e;
  EXPECT_NEAR(eos->pressure(rho, e), expected, 1.0e-12 * std::fabs(expected));
  EXPECT_NEAR(eos->pressure(rho, e), -3751083250.0, 1.0e-9 * 3.75e9);
}

TEST(MieGruneisen, ZeroAtReferenceState)
{
  const auto eos = armco();
  EXPECT_EQ(eos->pressure(RHO0, 0.0), 0.0);
  // energy term alone: Gamma0 rho0 e
  EXPECT_DOUBLE_EQ(eos->pressure(RHO0, 2.0e5), GAMMA0 * RHO0 * 2.0e5);
}

TEST(MieGruneisen, ContinuousAtZeroCompression)
{
  const auto eos = armco();
  for (double e : {0.0, 1.0e5}) {
    const double p0 = eos->pressure(RHO0, e);
    const double eps = 1.0e-7;
    const double drho = eps * RHO0;
    const double p_minus = eos->pressure(RHO0 - drho, e);
    const double p_plus = eos->pressure(RHO0 + drho, e);
    // value: both sides tend to p0 with slope c0^2, a jump would show here
    EXPECT_NEAR(p_plus - p0, C0 * C0 * drho, 1.0e-5 * C0 * C0 * drho) << "e " << e;
    EXPECT_NEAR(p0 - p_minus, C0 * C0 * drho, 1.0e-5 * C0 * C0 * drho) << "e " << e;
    // slope: one-sided differences on each side agree (dp/drho = c0^2 at mu = 0)
    const double left = (p_minus - eos->pressure(RHO0 - 2.0 * drho, e)) / drho;
    const double right = (eos->pressure(RHO0 + 2.0 * drho, e) - p_plus) / drho;
    EXPECT_NEAR(left, right, 1.0e-5 * C0 * C0) << "e " << e;
    EXPECT_NEAR(right, C0 * C0, 1.0e-5 * C0 * C0) << "e " << e;
  }
  // the adiabatic sound speed is also continuous there
  const double e = 1.0e5;
  EXPECT_NEAR(eos->sound_speed_sq(RHO0 * (1.0 - 1.0e-12), e),
              eos->sound_speed_sq(RHO0 * (1.0 + 1.0e-12), e), 1.0e-9 * C0 * C0);
}

TEST(MieGruneisen, SoundSpeedAtReferenceState)
{
  const auto eos = armco();
  EXPECT_DOUBLE_EQ(eos->sound_speed_sq(RHO0, 0.0), C0 * C0);
}

TEST(MieGruneisen, SoundSpeedMatchesFiniteDifference)
{
  const auto eos = armco();
  // points in expansion, compression and in the linear continuation beyond mu_max = 1;
  // none on a branch join
  const double states[][2] = {{0.95 * RHO0, 1.0e5}, {0.99 * RHO0, 0.0},  {1.1 * RHO0, 1.0e5},
                              {1.5 * RHO0, 5.0e5},  {2.5 * RHO0, 1.0e6}, {1.02 * RHO0, 3.0e6}};
  for (const auto &st : states) {
    const double rho = st[0], e = st[1];
    const double drho = 1.0e-5 * rho, de = 1.0e-4 * (e + 1.0e5);
    // (dp/drho)_e and (dp/de)_rho by central differences
    const double dpdrho =
        (eos->pressure(rho + drho, e) - eos->pressure(rho - drho, e)) / (2 * drho);
    const double dpde = (eos->pressure(rho, e + de) - eos->pressure(rho, e - de)) / (2 * de);
    const double p = eos->pressure(rho, e);
    // (dp/drho)_s = (dp/drho)_e + p / rho^2 (dp/de)_rho
    const double c2_fd = dpdrho + p / (rho * rho) * dpde;
    ASSERT_GT(c2_fd, 0.0);
    EXPECT_NEAR(eos->sound_speed_sq(rho, e), c2_fd, 1.0e-6 * c2_fd) << "rho " << rho << " e " << e;
    // the same derivative along the isentrope de = p/rho^2 drho
    const double de_s = p / (rho * rho) * drho;
    const double c2_s =
        (eos->pressure(rho + drho, e + de_s) - eos->pressure(rho - drho, e - de_s)) / (2 * drho);
    EXPECT_NEAR(eos->sound_speed_sq(rho, e), c2_s, 1.0e-6 * c2_s) << "rho " << rho << " e " << e;
  }
}

TEST(MieGruneisen, SoundSpeedFlooredInDeepTension)
{
  const auto eos = armco();
  // rho = rho0/2, e = 0:  c^2 = c0^2 + p Gamma0 rho0 / rho^2 = c0^2 (1 - 0.5 * 1.81 * 4) < 0
  const double c2 = eos->sound_speed_sq(0.5 * RHO0, 0.0);
  EXPECT_TRUE(std::isfinite(c2));
  EXPECT_GT(c2, 0.0);
  EXPECT_LT(c2, 0.01 * C0 * C0);
}

TEST(MieGruneisen, FiniteAndMonotoneBeyondCompressionLimit)
{
  const auto eos = armco();
  const double e = 1.0e5;
  double previous = eos->pressure(RHO0, e);
  // through mu_max = 1 (rho = 2 rho0) and the Hugoniot pole mu = 1/(s-1) (rho = 2.25 rho0)
  for (int i = 1; i <= 4000; i++) {
    const double rho = RHO0 * (1.0 + 2.0 * i / 4000.0);
    const double p = eos->pressure(rho, e);
    ASSERT_TRUE(std::isfinite(p)) << "rho/rho0 " << rho / RHO0;
    ASSERT_GT(p, previous) << "rho/rho0 " << rho / RHO0;
    const double c2 = eos->sound_speed_sq(rho, e);
    ASSERT_TRUE(std::isfinite(c2) && c2 > 0.0) << "rho/rho0 " << rho / RHO0;
    previous = p;
  }
  EXPECT_TRUE(std::isfinite(eos->pressure(2.25 * RHO0, e)));

  // beyond mu_max the cold term is the tangent line at mu_max:
  //   p_c(mu) = p_H(mu_max) + p_H'(mu_max) (mu - mu_max),   p_H(mu) = K mu (1 + a mu)/den^2,
  //   p_H'(mu) = K ((1 + 2 a mu) den + 2 b mu (1 + a mu)) / den^3,
  //   a = 1 - Gamma0/2, b = s - 1, den = 1 - b mu
  const double a = 1.0 - 0.5 * GAMMA0, b = S - 1.0, mm = 1.0;
  const double den = 1.0 - b * mm;    // 0.2
  const double pmax = K * mm * (1.0 + a * mm) / (den * den);
  const double slope =
      K * ((1.0 + 2.0 * a * mm) * den + 2.0 * b * mm * (1.0 + a * mm)) / (den * den * den);
  const double mu = 2.0;    // rho = 3 rho0
  const double expected = pmax + slope * (mu - mm) + GAMMA0 * RHO0 * e;
  EXPECT_NEAR(eos->pressure(3.0 * RHO0, e), expected, 1.0e-12 * expected);
  // continuous across mu_max
  const double pl = eos->pressure(RHO0 * (2.0 - 1.0e-10), e);
  const double pr = eos->pressure(RHO0 * (2.0 + 1.0e-10), e);
  EXPECT_NEAR(pl, pr, 1.0e-8 * pr);
}

TEST(MieGruneisen, RigidWallHugoniot)
{
  // Hugoniot state behind a shock with particle velocity up (Rankine-Hugoniot, p0 = e0 = 0):
  //   Us = c0 + s up,  rho = rho0 Us / (Us - up),  e = up^2 / 2,  p = rho0 Us up
  // The Mie-Grueneisen form with the Hugoniot as reference curve must reproduce it.
  const auto eos = armco();
  for (double up : {221.0, 10.0, 500.0, 1000.0}) {
    const double us = C0 + S * up;
    const double rho = RHO0 * us / (us - up);
    const double e = 0.5 * up * up;
    const double p_h = RHO0 * us * up;
    ASSERT_LT(rho / RHO0 - 1.0, eos->mu_max());
    EXPECT_NEAR(eos->pressure(rho, e), p_h, 1.0e-9 * p_h) << "up " << up;
  }
  // up = 221 m/s: Us = 4027.8 m/s, p = 7850 * 4027.8 * 221 = 6.98762883e9 Pa
  const double up = 221.0, us = 4027.8;
  EXPECT_NEAR(eos->pressure(RHO0 * us / (us - up), 0.5 * up * up), 6.98762883e9, 1.0e-9 * 6.99e9);
}

TEST(LinearEOS, PressureAndSoundSpeed)
{
  ParamList params("eos linear", {"c0", "3630"});
  const LinearEOS eos(RHO0, params);
  EXPECT_STREQ(eos.style(), "linear");
  EXPECT_FALSE(eos.uses_energy());
  EXPECT_DOUBLE_EQ(eos.reference_sound_speed(), C0);
  // p = rho0 c0^2 (rho/rho0 - 1)
  for (double ratio : {0.9, 1.0, 1.05, 1.5}) {
    const double expected = K * (ratio - 1.0);
    for (double e : {0.0, 1.0e6}) {
      EXPECT_NEAR(eos.pressure(ratio * RHO0, e), expected, 1.0e-12 * K) << ratio;
      EXPECT_DOUBLE_EQ(eos.sound_speed_sq(ratio * RHO0, e), C0 * C0);
    }
  }
  EXPECT_NEAR(eos.pressure(1.05 * RHO0, 0.0), 5.17193325e9, 1.0e-12 * K);
}

namespace {

// water: rho0 = 1000 kg/m^3, c0 = 1480 m/s, gamma = 7
constexpr double RHO_W = 1000.0;
constexpr double C_W = 1480.0;
constexpr double B_W = RHO_W * C_W * C_W / 7.0;    // 312914285.714... Pa

TaitEOS water(std::vector<std::string> tokens = {"c0", "1480"})
{
  ParamList params("eos tait", tokens);
  return TaitEOS(RHO_W, params);
}

// a number as a token that reads back exactly (std::to_string keeps 6 decimals only)
std::string token(double value)
{
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

IdealGasEOS gas(double gamma, double c0, double rho0 = 1.0)
{
  ParamList params("eos ideal-gas", {"gamma", token(gamma), "c0", token(c0)});
  return IdealGasEOS(rho0, params);
}

// (dp/drho)_s by a central difference along the isentrope de = p/rho^2 drho
template <class EOS> double isentropic_slope(const EOS &eos, double rho, double e)
{
  const double drho = 1.0e-5 * rho;
  const double de = eos.pressure(rho, e) / (rho * rho) * drho;
  return (eos.pressure(rho + drho, e + de) - eos.pressure(rho - drho, e - de)) / (2.0 * drho);
}

}    // namespace

TEST(TaitEOS, Construction)
{
  const TaitEOS eos = water();
  EXPECT_STREQ(eos.style(), "tait");
  EXPECT_FALSE(eos.uses_energy());
  EXPECT_DOUBLE_EQ(eos.reference_density(), RHO_W);
  EXPECT_DOUBLE_EQ(eos.reference_sound_speed(), C_W);
  EXPECT_DOUBLE_EQ(eos.exponent(), 7.0);    // the default
  EXPECT_NEAR(eos.bulk_constant(), 312914285.71428571, 1.0e-12 * B_W);
  EXPECT_DOUBLE_EQ(water({"c0", "1480", "gamma", "7.15"}).exponent(), 7.15);
}

TEST(TaitEOS, PressureHandValues)
{
  const TaitEOS eos = water();
  // p = B ((rho/rho0)^7 - 1), B = rho0 c0^2 / 7 = 2.1904e9 / 7 Pa
  //   rho = 1010: 1.01^7 - 1 = 0.07213535210701   -> p = 22572182.179313529 Pa
  //   rho =  990: 0.99^7 - 1 = -0.06793465209301  -> p = -21257723.134932729 Pa
  //   rho = 1100: 1.1^7 - 1 = 0.9487171           -> p = 296867133.69142857 Pa
  EXPECT_NEAR(eos.pressure(1010.0, 0.0), 22572182.179313529, 1.0e-12 * 2.26e7);
  EXPECT_NEAR(eos.pressure(990.0, 0.0), -21257723.134932729, 1.0e-12 * 2.13e7);
  EXPECT_NEAR(eos.pressure(1100.0, 0.0), 296867133.69142857, 1.0e-12 * 2.97e8);
  EXPECT_EQ(eos.pressure(RHO_W, 0.0), 0.0);
  // no energy dependence
  EXPECT_EQ(eos.pressure(1010.0, 1.0e6), eos.pressure(1010.0, 0.0));
  // non-integer exponent (Cole's 7.15 for water): B = 2.1904e12 / 7.15,
  //   rho = 1050: p = B (1.05^7.15 - 1) = 127881402.22437918 Pa
  EXPECT_NEAR(water({"c0", "1480", "gamma", "7.15"}).pressure(1050.0, 0.0), 127881402.22437918,
              1.0e-12 * 1.28e8);
  // the pressure is bounded below by -B, reached in the limit of vanishing density
  EXPECT_GE(eos.pressure(1.0e-3, 0.0), -B_W);
  EXPECT_NEAR(eos.pressure(1.0e-3, 0.0), -B_W, 1.0e-12 * B_W);
}

TEST(TaitEOS, GammaOneIsTheLinearEOS)
{
  const TaitEOS tait = water({"c0", "1480", "gamma", "1"});
  ParamList params("eos linear", {"c0", "1480"});
  const LinearEOS linear(RHO_W, params);
  for (double rho : {900.0, 1000.0, 1010.0, 1300.0}) {
    EXPECT_NEAR(tait.pressure(rho, 0.0), linear.pressure(rho, 0.0), 1.0e-12 * RHO_W * C_W * C_W);
    EXPECT_DOUBLE_EQ(tait.sound_speed_sq(rho, 0.0), C_W * C_W);
  }
}

TEST(TaitEOS, SoundSpeed)
{
  const TaitEOS eos = water();
  EXPECT_DOUBLE_EQ(eos.sound_speed_sq(RHO_W, 0.0), C_W * C_W);
  // c^2 = c0^2 (rho/rho0)^6: 1480^2 * 1.01^6 = 2325153.7378764304 m^2/s^2
  EXPECT_NEAR(eos.sound_speed_sq(1010.0, 0.0), 2325153.7378764304, 1.0e-12 * 2.33e6);
  for (double rho : {950.0, 990.0, 1010.0, 1100.0, 1500.0}) {
    const double fd = isentropic_slope(eos, rho, 0.0);
    EXPECT_NEAR(eos.sound_speed_sq(rho, 0.0), fd, 1.0e-8 * fd) << "rho " << rho;
  }
  const TaitEOS cole = water({"c0", "1480", "gamma", "7.15"});
  for (double rho : {990.0, 1050.0}) {
    const double fd = isentropic_slope(cole, rho, 0.0);
    EXPECT_NEAR(cole.sound_speed_sq(rho, 0.0), fd, 1.0e-8 * fd) << "rho " << rho;
  }
}

TEST(TaitEOS, SoundSpeedFlooredInDeepTension)
{
  const TaitEOS eos = water();
  // (rho/rho0)^6 = 1e-4 at rho/rho0 = 0.2154: below, c^2 stays at 1e-4 c0^2
  EXPECT_DOUBLE_EQ(eos.sound_speed_sq(0.1 * RHO_W, 0.0), 1.0e-4 * C_W * C_W);
  EXPECT_DOUBLE_EQ(eos.sound_speed_sq(1.0e-6, 0.0), 1.0e-4 * C_W * C_W);
  // just above the floor the unfloored value is used
  EXPECT_NEAR(eos.sound_speed_sq(0.3 * RHO_W, 0.0), C_W * C_W * std::pow(0.3, 6),
              1.0e-12 * C_W * C_W);
}

TEST(IdealGasEOS, Construction)
{
  const IdealGasEOS air = gas(1.4, 340.29, 1.225);
  EXPECT_STREQ(air.style(), "ideal-gas");
  EXPECT_TRUE(air.uses_energy());
  EXPECT_DOUBLE_EQ(air.reference_density(), 1.225);
  EXPECT_DOUBLE_EQ(air.reference_sound_speed(), 340.29);
  EXPECT_DOUBLE_EQ(air.exponent(), 1.4);
  // e0 = c0^2 / (gamma (gamma - 1)) = 340.29^2 / 0.56 = 206781.4 J/kg, and
  // p0 = (gamma - 1) rho0 e0 = rho0 c0^2 / gamma = 101320 Pa
  EXPECT_NEAR(air.reference_energy(), 340.29 * 340.29 / 0.56, 1.0e-12 * 2.07e5);
  EXPECT_NEAR(air.pressure(1.225, air.reference_energy()), 1.225 * 340.29 * 340.29 / 1.4,
              1.0e-12 * 1.0e5);
  EXPECT_NEAR(air.sound_speed_sq(1.225, air.reference_energy()), 340.29 * 340.29,
              1.0e-12 * 340.29 * 340.29);
}

TEST(IdealGasEOS, PressureHandValues)
{
  const IdealGasEOS eos = gas(1.4, 1.0);
  // the two states of Sod's shock tube: p = (gamma - 1) rho e
  EXPECT_NEAR(eos.pressure(1.0, 2.5), 1.0, 1.0e-12);
  EXPECT_NEAR(eos.pressure(0.125, 2.0), 0.1, 1.0e-12 * 0.1);
  // air at sea level (U.S. Standard Atmosphere 1976): 0.4 * 1.225 * 206786.5 = 101325.385 Pa
  EXPECT_NEAR(eos.pressure(1.225, 206786.5), 101325.385, 1.0e-12 * 1.0e5);
  // monatomic gas: (5/3 - 1) * 1.6895 * 90000 = 101370 Pa
  const IdealGasEOS argon = gas(5.0 / 3.0, 1.0);
  EXPECT_NEAR(argon.pressure(1.6895, 90000.0), 101370.0, 1.0e-12 * 1.0e5);
  EXPECT_EQ(eos.pressure(1.0, 0.0), 0.0);
  // no limit on negative energies
  EXPECT_NEAR(eos.pressure(2.0, -1.0), -0.8, 1.0e-12);
}

TEST(IdealGasEOS, SoundSpeed)
{
  const IdealGasEOS eos = gas(1.4, 1.0);
  // c^2 = gamma p / rho: left state of Sod's tube 1.4, right state 1.4 * 0.1 / 0.125 = 1.12
  EXPECT_NEAR(eos.sound_speed_sq(1.0, 2.5), 1.4, 1.0e-12 * 1.4);
  EXPECT_NEAR(eos.sound_speed_sq(0.125, 2.0), 1.12, 1.0e-12 * 1.12);
  for (double gamma : {1.4, 5.0 / 3.0, 1.1, 3.0}) {
    const IdealGasEOS g = gas(gamma, 1.0);
    for (const auto &st : {std::pair<double, double>{1.0, 2.5}, {0.125, 2.0}, {7.0, 0.3}}) {
      const double rho = st.first, e = st.second;
      const double fd = isentropic_slope(g, rho, e);
      EXPECT_NEAR(g.sound_speed_sq(rho, e), fd, 1.0e-8 * fd) << "gamma " << gamma << " rho " << rho;
      EXPECT_NEAR(g.sound_speed_sq(rho, e), gamma * g.pressure(rho, e) / rho, 1.0e-12 * fd);
    }
  }
}

TEST(IdealGasEOS, SoundSpeedFlooredWhenCold)
{
  // no energy, no pressure: c^2 falls to the floor 1e-4 c0^2 instead of zero
  const IdealGasEOS air = gas(1.4, 340.29, 1.225);
  EXPECT_DOUBLE_EQ(air.sound_speed_sq(1.225, 0.0), 1.0e-4 * 340.29 * 340.29);
  EXPECT_DOUBLE_EQ(air.sound_speed_sq(1.225, -10.0), 1.0e-4 * 340.29 * 340.29);
  // just above the floor (c = 0.02 c0) the unfloored value is used
  const double e = 4.0e-4 * air.reference_energy();
  EXPECT_NEAR(air.sound_speed_sq(1.225, e), 4.0e-4 * 340.29 * 340.29, 1.0e-12 * 340.29 * 340.29);
}

namespace {

// aluminium, Tillotson parameters of Melosh (1989) (potentials/aluminium.sphexlo), SI
constexpr double RHO_AL = 2700.0;
constexpr double T_A = 75.2e9, T_B = 65.0e9, T_a = 0.5, T_b = 1.63, T_alpha = 5.0, T_beta = 5.0,
                 T_E0 = 5.0e6, T_EIV = 3.0e6, T_ECV = 13.9e6;

const std::vector<std::string> AL_TOKENS = {"A",  "75.2e9", "B",     "65.0e9", "a",    "0.5",
                                            "b",  "1.63",   "alpha", "5",      "beta", "5",
                                            "E0", "5.0e6",  "Eiv",   "3.0e6",  "Ecv",  "13.9e6"};

TillotsonEOS tillotson_al(std::vector<std::string> tokens = AL_TOKENS)
{
  ParamList params("eos tillotson", tokens);
  return TillotsonEOS(RHO_AL, params);
}

// the two Tillotson branches written out independently of the class (Melosh 1989):
// eta = rho/rho0, mu = eta - 1, nu = 1/eta - 1, omega = 1 + e/(E0 eta^2)
double p_condensed(double rho, double e)
{
  const double eta = rho / RHO_AL, mu = eta - 1.0, omega = 1.0 + e / (T_E0 * eta * eta);
  return (T_a + T_b / omega) * rho * e + T_A * mu + T_B * mu * mu;
}

double p_expanded(double rho, double e)
{
  const double eta = rho / RHO_AL, mu = eta - 1.0, nu = 1.0 / eta - 1.0;
  const double omega = 1.0 + e / (T_E0 * eta * eta);
  return T_a * rho * e +
      (T_b * rho * e / omega + T_A * mu * std::exp(-T_beta * nu)) * std::exp(-T_alpha * nu * nu);
}

// c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho by central differences
template <class EOS> double partial_fd_c2(const EOS &eos, double rho, double e)
{
  const double drho = 1.0e-5 * rho, de = 1.0e-5 * e;
  const double dpdrho = (eos.pressure(rho + drho, e) - eos.pressure(rho - drho, e)) / (2 * drho);
  const double dpde = (eos.pressure(rho, e + de) - eos.pressure(rho, e - de)) / (2 * de);
  return dpdrho + eos.pressure(rho, e) / (rho * rho) * dpde;
}

}    // namespace

TEST(Tillotson, Construction)
{
  const TillotsonEOS eos = tillotson_al();
  EXPECT_STREQ(eos.style(), "tillotson");
  EXPECT_TRUE(eos.uses_energy());
  EXPECT_DOUBLE_EQ(eos.reference_density(), RHO_AL);
  // sqrt(A / rho0) = sqrt(75.2e9 / 2700) = 5277.48537...
  EXPECT_NEAR(eos.reference_sound_speed(), 5277.48537, 1.0e-5);
  EXPECT_DOUBLE_EQ(eos.reference_sound_speed(), std::sqrt(T_A / RHO_AL));
  // at the reference state p = 0 and c^2 = A / rho0
  EXPECT_EQ(eos.pressure(RHO_AL, 0.0), 0.0);
  EXPECT_NEAR(eos.sound_speed_sq(RHO_AL, 0.0), T_A / RHO_AL, 1.0e-12 * T_A / RHO_AL);
}

TEST(Tillotson, Regions)
{
  using R = TillotsonEOS::Region;
  const TillotsonEOS eos = tillotson_al();
  EXPECT_EQ(eos.region(1.2 * RHO_AL, 1.0e6), R::COMPRESSED);
  EXPECT_EQ(eos.region(1.2 * RHO_AL, 5.0e7), R::COMPRESSED);    // any e when compressed
  EXPECT_EQ(eos.region(RHO_AL, 8.0e6), R::COMPRESSED);
  EXPECT_EQ(eos.region(0.9 * RHO_AL, 1.0e6), R::COLD_EXPANDED);
  EXPECT_EQ(eos.region(0.9 * RHO_AL, T_EIV), R::COLD_EXPANDED);
  EXPECT_EQ(eos.region(0.8 * RHO_AL, 8.0e6), R::HYBRID);
  EXPECT_EQ(eos.region(0.5 * RHO_AL, T_ECV), R::HOT_EXPANDED);
  EXPECT_EQ(eos.region(0.5 * RHO_AL, 2.0e7), R::HOT_EXPANDED);
}

TEST(Tillotson, PressureHandValues)
{
  const TillotsonEOS eos = tillotson_al();
  // compressed: rho = 3240 (eta 1.2, mu 0.2), e = 1 MJ/kg; omega = 1 + 1e6/(5e6 1.44)
  //   = 1.1388889; p = (0.5 + 1.63/omega) 3240 1e6 + 75.2e9 0.2 + 65e9 0.04
  //   = 6.2571512195e9 + 15.04e9 + 2.6e9
  EXPECT_NEAR(eos.pressure(3240.0, 1.0e6), 23897151219.512195, 1.0e-12 * 2.39e10);
  // cold expanded: rho = 2430 (eta 0.9, mu -0.1), e = 1 MJ/kg < Eiv; omega = 1 + 1e6/(5e6
  //   0.81) = 1.2469136; p = (0.5 + 1.63/omega) 2430 1e6 - 7.52e9 + 0.65e9
  EXPECT_NEAR(eos.pressure(2430.0, 1.0e6), -2478436633.6633663, 1.0e-12 * 2.48e9);
  // hot expanded: rho = 1350 (eta 0.5, mu -0.5, nu 1), e = 20 MJ/kg > Ecv; omega = 17;
  //   p = 0.5 1350 2e7 + (1.63 1350 2e7/17 - 0.5 75.2e9 exp(-5)) exp(-5)
  EXPECT_NEAR(eos.pressure(1350.0, 2.0e7), 13515736318.372092, 1.0e-12 * 1.35e10);
  // hybrid: rho = 2160 (eta 0.8, nu 0.25), e = 8 MJ/kg, weight (8 - 3)/(13.9 - 3) = 5/10.9
  //   p_c = 4247542857.1428571, p_e = 11375152866.151115
  //   p = (5 p_e + 5.9 p_c) / 10.9
  EXPECT_NEAR(eos.pressure(2160.0, 8.0e6), 7517088732.8347185, 1.0e-12 * 7.52e9);
  // the written-out branches reproduce these numbers
  EXPECT_NEAR(p_condensed(2160.0, 8.0e6), 4247542857.1428571, 1.0e-12 * 4.25e9);
  EXPECT_NEAR(p_expanded(2160.0, 8.0e6), 11375152866.151115, 1.0e-12 * 1.14e10);
}

TEST(Tillotson, ContinuousAcrossReferenceDensity)
{
  const TillotsonEOS eos = tillotson_al();
  // e < Eiv: the condensed formula on both sides
  for (double e : {0.0, 1.0e6, 2.9e6}) {
    const double pl = eos.pressure(RHO_AL * (1.0 - 1.0e-10), e);
    const double pr = eos.pressure(RHO_AL * (1.0 + 1.0e-10), e);
    // the jump is below the change of p over 2e-10 rho0 (slope <= ~1e8 Pa per rho0 1e-10)
    EXPECT_NEAR(pl, pr, 1.0e-9 * T_A) << "e " << e;
    EXPECT_NEAR(eos.pressure(RHO_AL, e), p_condensed(RHO_AL, e), 1.0e-12 * T_A) << "e " << e;
  }
  // also for e > Eiv: p_e = p_c at eta = 1 (mu = nu = 0), so hybrid and hot states join
  // the compressed branch without a jump
  for (double e : {5.0e6, 2.0e7}) {
    const double pl = eos.pressure(RHO_AL * (1.0 - 1.0e-10), e);
    const double pr = eos.pressure(RHO_AL * (1.0 + 1.0e-10), e);
    EXPECT_NEAR(pl, pr, 1.0e-9 * T_A) << "e " << e;
  }
}

TEST(Tillotson, HybridIsLinearInterpolation)
{
  const TillotsonEOS eos = tillotson_al();
  for (double eta : {0.3, 0.6, 0.8, 0.95}) {
    const double rho = eta * RHO_AL;
    for (double e : {3.5e6, 6.0e6, 8.0e6, 12.0e6, 13.5e6}) {
      const double w = (e - T_EIV) / (T_ECV - T_EIV);
      const double expected = w * p_expanded(rho, e) + (1.0 - w) * p_condensed(rho, e);
      EXPECT_NEAR(eos.pressure(rho, e), expected, 1.0e-12 * T_A) << "eta " << eta << " e " << e;
    }
    // and it joins the cold branch at Eiv and the hot branch at Ecv
    EXPECT_NEAR(eos.pressure(rho, T_EIV * (1.0 + 1.0e-12)), p_condensed(rho, T_EIV), 1.0e-9 * T_A);
    EXPECT_NEAR(eos.pressure(rho, T_ECV * (1.0 - 1.0e-12)), p_expanded(rho, T_ECV), 1.0e-9 * T_A);
    // the other regions use one branch
    EXPECT_NEAR(eos.pressure(rho, 1.0e6), p_condensed(rho, 1.0e6), 1.0e-12 * T_A);
    EXPECT_NEAR(eos.pressure(rho, 2.0e7), p_expanded(rho, 2.0e7), 1.0e-12 * T_A);
  }
  for (double e : {1.0e6, 8.0e6, 2.0e7})
    EXPECT_NEAR(eos.pressure(1.3 * RHO_AL, e), p_condensed(1.3 * RHO_AL, e), 1.0e-12 * T_A);
}

TEST(Tillotson, SoundSpeedMatchesFiniteDifference)
{
  using R = TillotsonEOS::Region;
  const TillotsonEOS eos = tillotson_al();
  const double floor = 1.0e-4 * T_A / RHO_AL;
  // states inside each region, none on a region boundary
  const struct {
    double rho, e;
    R region;
  } states[] = {{3240.0, 1.0e6, R::COMPRESSED},    {4000.0, 2.0e7, R::COMPRESSED},
                {2800.0, 5.0e5, R::COMPRESSED},    {2430.0, 1.0e6, R::COLD_EXPANDED},
                {2600.0, 2.5e6, R::COLD_EXPANDED}, {2160.0, 8.0e6, R::HYBRID},
                {1000.0, 12.0e6, R::HYBRID},       {1800.0, 5.0e6, R::HYBRID},
                {2500.0, 12.0e6, R::HYBRID},       {1350.0, 2.0e7, R::HOT_EXPANDED},
                {500.0, 1.5e7, R::HOT_EXPANDED},   {2400.0, 5.0e7, R::HOT_EXPANDED}};
  for (const auto &st : states) {
    ASSERT_EQ(eos.region(st.rho, st.e), st.region) << "rho " << st.rho << " e " << st.e;
    const double c2 = eos.sound_speed_sq(st.rho, st.e);
    const double fd = partial_fd_c2(eos, st.rho, st.e);
    ASSERT_GT(fd, floor) << "rho " << st.rho << " e " << st.e;    // not on the floor
    EXPECT_NEAR(c2, fd, 1.0e-6 * fd) << "rho " << st.rho << " e " << st.e;
    const double s = isentropic_slope(eos, st.rho, st.e);
    EXPECT_NEAR(c2, s, 1.0e-6 * s) << "rho " << st.rho << " e " << st.e;
  }
}

TEST(Tillotson, SoundSpeedFloorAndLowDensityLimits)
{
  const TillotsonEOS eos = tillotson_al();
  const double floor = 1.0e-4 * T_A / RHO_AL;
  // cold deep tension: rho = 0.3 rho0, e = 0: p = -0.7 A + 0.49 B = -20.79 GPa and
  // (dp/drho)_e + p/rho^2 (dp/de) = (A - 1.4 B)/rho0 + p (a + b)/rho < 0 -> the floor
  EXPECT_DOUBLE_EQ(eos.sound_speed_sq(0.3 * RHO_AL, 0.0), floor);
  // rho <= 0: the rho -> 0+ limits, p_c -> B - A, p_e -> 0, hybrid blended linearly
  for (double rho : {0.0, -1.0}) {
    EXPECT_DOUBLE_EQ(eos.pressure(rho, 1.0e6), T_B - T_A);
    EXPECT_DOUBLE_EQ(eos.pressure(rho, 2.0e7), 0.0);
    EXPECT_NEAR(eos.pressure(rho, 8.0e6), (T_ECV - 8.0e6) / (T_ECV - T_EIV) * (T_B - T_A),
                1.0e-12 * T_A);
    // hot: ideal gas a (1 + a) e; otherwise the (unbounded) limit is replaced by the floor
    EXPECT_DOUBLE_EQ(eos.sound_speed_sq(rho, 2.0e7), 0.75 * 2.0e7);
    EXPECT_DOUBLE_EQ(eos.sound_speed_sq(rho, 1.0e6), floor);
    EXPECT_DOUBLE_EQ(eos.sound_speed_sq(rho, 8.0e6), floor);
  }
  // finite (no NaN, no inf) all the way down to rho -> 0+, and tending to the limits
  for (double e : {-1.0e5, 0.0, 1.0e6, 8.0e6, 2.0e7, 1.0e9}) {
    for (double ratio = 1.0; ratio > 1.0e-300; ratio *= 0.5) {
      const double rho = ratio * RHO_AL;
      const double p = eos.pressure(rho, e), c2 = eos.sound_speed_sq(rho, e);
      ASSERT_TRUE(std::isfinite(p)) << "rho " << rho << " e " << e;
      ASSERT_TRUE(std::isfinite(c2) && c2 >= floor) << "rho " << rho << " e " << e;
    }
    const double tiny = 1.0e-200 * RHO_AL;
    EXPECT_NEAR(eos.pressure(tiny, e), eos.pressure(0.0, e), 1.0e-9 * T_A) << "e " << e;
  }
  // hot branch at a low density: the ideal gas p = a rho e, c^2 = a (1 + a) e
  EXPECT_NEAR(eos.pressure(1.0e-3 * RHO_AL, 2.0e7), 0.5 * 2.7 * 2.0e7, 1.0e-12 * 2.7e7);
  EXPECT_NEAR(eos.sound_speed_sq(1.0e-3 * RHO_AL, 2.0e7), 0.75 * 2.0e7, 1.0e-12 * 1.5e7);
  // e < 0 (numerical undershoot): omega is taken at e = 0, (a + b) rho e
  EXPECT_NEAR(eos.pressure(RHO_AL, -1.0e5), (T_a + T_b) * RHO_AL * -1.0e5, 1.0e-12 * T_A);
}

TEST(Tillotson, ParameterErrorsNameTheKey)
{
  auto til = [](std::vector<std::string> tokens) {
    return [tokens] {
      ParamList p("eos tillotson", tokens);
      make_eos("tillotson", RHO_AL, p);
    };
  };
  // with one key replaced (or removed when value is empty)
  auto with = [](const std::string &key, const std::string &value) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < AL_TOKENS.size(); i += 2) {
      if (AL_TOKENS[i] == key) {
        if (!value.empty()) out.insert(out.end(), {key, value});
      } else {
        out.insert(out.end(), {AL_TOKENS[i], AL_TOKENS[i + 1]});
      }
    }
    return out;
  };
  for (const char *key : {"A", "B", "a", "b", "alpha", "beta", "E0", "Eiv", "Ecv"})
    expect_error(til(with(key, "")), {"eos tillotson", "missing", std::string("'") + key + "'"});
  for (const char *key : {"A", "a", "alpha", "beta", "E0"}) {
    expect_error(til(with(key, "0")), {std::string("eos tillotson ") + key + " ", "positive"});
    expect_error(til(with(key, "-1")), {std::string("eos tillotson ") + key + " ", "positive"});
  }
  for (const char *key : {"B", "b", "Eiv"})
    expect_error(til(with(key, "-1")), {std::string("eos tillotson ") + key + " ", "non-negative"});
  expect_error(til(with("Ecv", "3.0e6")), {"eos tillotson Ecv", "greater than Eiv"});
  expect_error(til(with("Ecv", "1.0e6")), {"eos tillotson Ecv", "greater than Eiv"});
  auto extra = AL_TOKENS;
  extra.insert(extra.end(), {"c0", "5000"});
  expect_error(til(extra), {"unknown", "'c0'"});
  // keys are case-sensitive: e0 is not E0
  auto lower = with("E0", "");
  lower.insert(lower.end(), {"e0", "5.0e6"});
  expect_error(til(lower), {"missing", "'E0'"});
  // B = 0, b = 0 and Eiv = 0 are allowed
  for (const char *key : {"B", "b", "Eiv"})
    EXPECT_EQ(material_error(til(with(key, "0"))), "") << key;
}

TEST(EOSFactory, StylesAndCreation)
{
  const auto styles = eos_styles();
  ASSERT_EQ(styles.size(), 5u);
  EXPECT_EQ(styles[0], "linear");
  EXPECT_EQ(styles[1], "mie-gruneisen");
  EXPECT_EQ(styles[2], "tait");
  EXPECT_EQ(styles[3], "ideal-gas");
  EXPECT_EQ(styles[4], "tillotson");

  ParamList mg("eos mie-gruneisen", {"c0", "3630", "s", "1.8", "gamma", "1.81"});
  const auto eos = make_eos("mie-gruneisen", RHO0, mg);
  ASSERT_NE(eos, nullptr);
  EXPECT_STREQ(eos->style(), "mie-gruneisen");
  EXPECT_DOUBLE_EQ(eos->reference_density(), RHO0);

  ParamList lin("eos linear", {"c0", "1500"});
  const auto leos = make_eos("linear", 1000.0, lin);
  EXPECT_STREQ(leos->style(), "linear");
  // p = rho0 c0^2 (rho/rho0 - 1) = 1000 * 1500^2 * 0.01 (rho/rho0 - 1 rounds: not exact)
  EXPECT_NEAR(leos->pressure(1010.0, 0.0), 2.25e7, 1.0e-12 * 2.25e7);

  ParamList tait("eos tait", {"c0", "1480"});
  const auto teos = make_eos("tait", 1000.0, tait);
  EXPECT_STREQ(teos->style(), "tait");
  EXPECT_FALSE(teos->uses_energy());
  EXPECT_DOUBLE_EQ(teos->reference_density(), 1000.0);

  ParamList gas("eos ideal-gas", {"gamma", "1.4", "c0", "340.29"});
  const auto geos = make_eos("ideal-gas", 1.225, gas);
  EXPECT_STREQ(geos->style(), "ideal-gas");
  EXPECT_TRUE(geos->uses_energy());
  EXPECT_DOUBLE_EQ(geos->reference_sound_speed(), 340.29);

  ParamList til("eos tillotson", AL_TOKENS);
  const auto tieos = make_eos("tillotson", RHO_AL, til);
  EXPECT_STREQ(tieos->style(), "tillotson");
  EXPECT_TRUE(tieos->uses_energy());
  EXPECT_DOUBLE_EQ(tieos->reference_sound_speed(), std::sqrt(75.2e9 / 2700.0));
}

TEST(EOSFactory, UnknownStyle)
{
  expect_error(
      [] {
        ParamList p("eos jwl", {"c0", "3630"});
        make_eos("jwl", RHO0, p);
      },
      {"'jwl'", "linear", "mie-gruneisen", "tait", "ideal-gas", "tillotson"});
  expect_error(
      [] {
        ParamList p("eos Linear", {"c0", "3630"});
        make_eos("Linear", RHO0, p);
      },
      {"Linear"});
}

TEST(EOSFactory, ParameterErrorsNameTheKey)
{
  // missing required key
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "3630", "gamma", "1.81"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {"'s'", "missing"});
  expect_error(
      [] {
        ParamList p("eos linear", {});
        make_eos("linear", RHO0, p);
      },
      {"'c0'", "missing"});
  // a misspelt key: the required one is reported missing
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "3630", "s", "1.8", "gama", "1.81"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {"missing", "'gamma'"});
  // unknown key
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen",
                    {"c0", "3630", "s", "1.8", "gamma", "1.81", "colour", "1"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {"unknown", "'colour'"});
  expect_error(
      [] {
        ParamList p("eos linear", {"c0", "3630", "s", "1.8"});
        make_eos("linear", RHO0, p);
      },
      {"unknown", "'s'"});
  // non-numeric value (ParamList itself rejects it)
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "fast", "s", "1.8"});
      },
      {"c0", "'fast'"});
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "3630x"});
      },
      {"c0", "3630x"});
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "nan"});
      },
      {"c0"});
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "1e999"});
      },
      {"c0"});
  // negative / out of range values
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "-3630", "s", "1.8", "gamma", "1.81"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {"c0", "positive"});
  expect_error(
      [] {
        ParamList p("eos linear", {"c0", "0"});
        make_eos("linear", RHO0, p);
      },
      {"c0", "positive"});
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "3630", "s", "-1", "gamma", "1.81"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {" s ", "non-negative"});
  expect_error(
      [] {
        ParamList p("eos mie-gruneisen", {"c0", "3630", "s", "1.8", "gamma", "-0.1"});
        make_eos("mie-gruneisen", RHO0, p);
      },
      {"gamma", "non-negative"});
  for (const char *limit : {"0", "1", "1.5", "-0.2"})
    expect_error(
        [limit] {
          armco({"compression_limit", limit});
        },
        {"compression_limit"});
}

TEST(EOSFactory, TaitParameterErrorsNameTheKey)
{
  auto tait = [](std::vector<std::string> tokens) {
    return [tokens] {
      ParamList p("eos tait", tokens);
      make_eos("tait", RHO_W, p);
    };
  };
  expect_error(tait({}), {"eos tait", "missing", "'c0'"});
  expect_error(tait({"gamma", "7"}), {"missing", "'c0'"});
  expect_error(tait({"c0", "0"}), {"eos tait c0", "positive"});
  expect_error(tait({"c0", "-1480"}), {"eos tait c0", "positive"});
  expect_error(tait({"c0", "1480", "gamma", "0.5"}), {"eos tait gamma", ">= 1"});
  expect_error(tait({"c0", "1480", "gamma", "-7"}), {"eos tait gamma", ">= 1"});
  expect_error(tait({"c0", "1480", "B", "3e8"}), {"unknown", "'B'"});
  expect_error(tait({"c0", "1480", "gamma", "7", "gamma", "7"}), {"'gamma'", "twice"});
  expect_error(tait({"c0", "fast"}), {"c0", "'fast'"});
}

TEST(EOSFactory, IdealGasParameterErrorsNameTheKey)
{
  auto ideal = [](std::vector<std::string> tokens) {
    return [tokens] {
      ParamList p("eos ideal-gas", tokens);
      make_eos("ideal-gas", 1.0, p);
    };
  };
  expect_error(ideal({}), {"eos ideal-gas", "missing", "'gamma'"});
  expect_error(ideal({"gamma", "1.4"}), {"missing", "'c0'"});
  expect_error(ideal({"c0", "1.0"}), {"missing", "'gamma'"});
  expect_error(ideal({"gamma", "1", "c0", "1"}), {"eos ideal-gas gamma", "> 1"});
  expect_error(ideal({"gamma", "0.9", "c0", "1"}), {"eos ideal-gas gamma", "> 1"});
  expect_error(ideal({"gamma", "1.4", "c0", "0"}), {"eos ideal-gas c0", "positive"});
  expect_error(ideal({"gamma", "1.4", "c0", "-340"}), {"eos ideal-gas c0", "positive"});
  expect_error(ideal({"gamma", "1.4", "c0", "1", "e0", "2.5"}), {"unknown", "'e0'"});
}

TEST(ShippedFiles, WaterAndGas)
{
  const auto water = read_material_file(SPHEXLO_SOURCE_DIR "/potentials/water.sphexlo");
  ASSERT_EQ(water.size(), 2u);
  for (const auto &m : water) {
    EXPECT_EQ(m.units, "si");
    EXPECT_DOUBLE_EQ(m.rho0, 1000.0);
    EXPECT_STREQ(m.eos->style(), "tait");
    EXPECT_STREQ(m.strength->style(), "none");
    EXPECT_DOUBLE_EQ(dynamic_cast<const TaitEOS &>(*m.eos).exponent(), 7.0);
  }
  EXPECT_EQ(water[0].name, "Water");
  EXPECT_DOUBLE_EQ(water[0].eos->reference_sound_speed(), 1480.0);
  // B = rho0 c0^2 / 7 = 3.129e8 Pa
  EXPECT_NEAR(dynamic_cast<const TaitEOS &>(*water[0].eos).bulk_constant(), 3.1291428571e8, 1.0e3);
  EXPECT_EQ(water[1].name, "WaterWC");
  EXPECT_DOUBLE_EQ(water[1].eos->reference_sound_speed(), 50.0);
  EXPECT_DOUBLE_EQ(water[1].reference_longitudinal_speed(), 50.0);

  const auto gases = read_material_file(SPHEXLO_SOURCE_DIR "/potentials/gas.sphexlo");
  ASSERT_EQ(gases.size(), 2u);
  EXPECT_EQ(gases[0].name, "Air14");
  EXPECT_EQ(gases[1].name, "Monatomic");
  const auto &air = dynamic_cast<const IdealGasEOS &>(*gases[0].eos);
  const auto &argon = dynamic_cast<const IdealGasEOS &>(*gases[1].eos);
  EXPECT_DOUBLE_EQ(air.exponent(), 1.4);
  EXPECT_DOUBLE_EQ(argon.exponent(), 5.0 / 3.0);
  // the reference state is the sea-level atmosphere: p0 = rho0 c0^2 / gamma = 101325 Pa
  EXPECT_NEAR(air.pressure(gases[0].rho0, air.reference_energy()), 101325.0, 1.0);
  EXPECT_NEAR(argon.pressure(gases[1].rho0, argon.reference_energy()), 101325.0, 10.0);
  for (const auto &m : gases) {
    EXPECT_EQ(m.units, "si");
    EXPECT_TRUE(m.eos->uses_energy());
    EXPECT_STREQ(m.strength->style(), "none");
  }
}

TEST(ShippedFiles, AluminiumAndTillotsonIron)
{
  const auto al = read_material_file(SPHEXLO_SOURCE_DIR "/potentials/aluminium.sphexlo");
  ASSERT_EQ(al.size(), 3u);
  EXPECT_EQ(al[0].name, "AluminiumTillotson");
  EXPECT_DOUBLE_EQ(al[0].rho0, 2700.0);
  EXPECT_STREQ(al[0].eos->style(), "tillotson");
  // the file's set gives the hand values of the Tillotson tests (same parameters)
  const TillotsonEOS ref = tillotson_al();
  for (const auto &st : {std::pair<double, double>{3240.0, 1.0e6},
                         {2430.0, 1.0e6},
                         {2160.0, 8.0e6},
                         {1350.0, 2.0e7}})
    EXPECT_DOUBLE_EQ(al[0].eos->pressure(st.first, st.second), ref.pressure(st.first, st.second));
  EXPECT_NEAR(al[0].eos->reference_sound_speed(), 5277.49, 0.01);
  EXPECT_EQ(al[1].name, "Al6061T6");
  EXPECT_DOUBLE_EQ(al[1].rho0, 2703.0);
  EXPECT_STREQ(al[1].eos->style(), "mie-gruneisen");
  EXPECT_DOUBLE_EQ(al[1].eos->reference_sound_speed(), 5240.0);
  // AluminiumTillotsonSpall: the same EOS and strength with the pmin spall criterion
  EXPECT_EQ(al[2].name, "AluminiumTillotsonSpall");
  EXPECT_STREQ(al[2].eos->style(), "tillotson");
  EXPECT_DOUBLE_EQ(al[2].eos->pressure(2430.0, 1.0e6), ref.pressure(2430.0, 1.0e6));
  EXPECT_STREQ(al[2].failure->style(), "pmin");
  const double zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_FALSE(al[2].failure->fails(-275.0e6, zero, 0.0));
  EXPECT_TRUE(al[2].failure->fails(-277.0e6, zero, 0.0));
  for (const auto &m : al) {
    EXPECT_EQ(m.units, "si");
    EXPECT_STREQ(m.strength->style(), "elastic-perfectly-plastic");
    EXPECT_DOUBLE_EQ(m.strength->shear_modulus(), 26.9e9);
    const auto *epp = dynamic_cast<const ElasticPerfectlyPlastic *>(m.strength.get());
    ASSERT_NE(epp, nullptr);
    EXPECT_DOUBLE_EQ(epp->yield_stress(), 276.0e6);
  }

  const auto iron = read_material_file(SPHEXLO_SOURCE_DIR "/potentials/iron.sphexlo");
  const Material *fe = nullptr;
  for (const auto &m : iron)
    if (m.name == "ArmcoIronTillotson") fe = &m;
  ASSERT_NE(fe, nullptr);
  EXPECT_EQ(fe->units, "si");
  EXPECT_DOUBLE_EQ(fe->rho0, 7800.0);
  EXPECT_STREQ(fe->eos->style(), "tillotson");
  // sqrt(128e9 / 7800) = 4050.9574 m/s
  EXPECT_NEAR(fe->eos->reference_sound_speed(), 4050.96, 0.01);
  EXPECT_EQ(fe->eos->pressure(7800.0, 0.0), 0.0);
  // compressed, eta = 1.1, e = 0: p = 128e9 0.1 + 105e9 0.01 = 13.85 GPa
  EXPECT_NEAR(fe->eos->pressure(8580.0, 0.0), 13.85e9, 1.0e-12 * 1.4e10);
  EXPECT_STREQ(fe->strength->style(), "elastic-perfectly-plastic");
  EXPECT_DOUBLE_EQ(fe->strength->shear_modulus(), 80.0e9);
  const auto *epp = dynamic_cast<const ElasticPerfectlyPlastic *>(fe->strength.get());
  ASSERT_NE(epp, nullptr);
  EXPECT_DOUBLE_EQ(epp->yield_stress(), 0.6e9);
}
