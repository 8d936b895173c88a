// Unit tests for the stress update of one particle (sph_exlo_stress_update.h)

#include "sph_exlo_material.h"
#include "sph_exlo_state.h"
#include "sph_exlo_stress_update.h"
#include "sph_exlo_tensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace SPHExlo_NS;

namespace {

constexpr double RHO0 = 7850.0, C0 = 4000.0, G = 80.0e9, Y0 = 0.6e9, PMIN = -1.0e9;

Material solid(bool plastic = true, bool failure = false)
{
  std::string text = "material M\n units si\n density 7850.0\n eos linear c0 4000.0\n";
  text += plastic ? " strength elastic-perfectly-plastic shear 80e9 yield 0.6e9\n"
                  : " strength none\n";
  if (failure) text += " failure pmin pmin -1.0e9\n";
  text += "end\n";
  auto mats = parse_material_text(text, "test");
  return std::move(mats[0]);
}

std::vector<double> row(double rho)
{
  std::vector<double> s(State::NCOLUMNS, 0.0);
  s[State::RHO] = rho;
  return s;
}

}    // namespace

// p = rho0 c0^2 (rho/rho0 - 1) and c = c0 for the linear EOS
TEST(StressUpdate, EquationOfStateStoresPressureAndSoundSpeed)
{
  const Material mat = solid();
  auto s = row(1.01 * RHO0);
  StressUpdate::equation_of_state(mat, s.data());
  EXPECT_NEAR(s[State::PRESSURE], RHO0 * C0 * C0 * 0.01, 1e-9 * RHO0 * C0 * C0);
  EXPECT_DOUBLE_EQ(s[State::SOUND_SPEED], C0);
}

// failed material carries no tension, but keeps its compression
TEST(StressUpdate, DamagedMaterialHasNoTension)
{
  const Material mat = solid();
  auto s = row(0.99 * RHO0);
  s[State::DAMAGE] = 1.0;
  StressUpdate::equation_of_state(mat, s.data());
  EXPECT_EQ(s[State::PRESSURE], 0.0);
  s[State::RHO] = 1.01 * RHO0;
  StressUpdate::equation_of_state(mat, s.data());
  EXPECT_GT(s[State::PRESSURE], 0.0);
}

// pure shear L = [[0, g, 0], [0, 0, 0], [0, 0, 0]] at zero deviator: dS_xy = 2 G g/2 = G g
TEST(StressUpdate, DeviatorRateIsHookeForShear)
{
  const Material mat = solid();
  auto s = row(RHO0);
  const double g = 1.0e3;
  const double L[9] = {0, g, 0, 0, 0, 0, 0, 0, 0};
  double dS[6];
  StressUpdate::deviator_rate(mat, s.data(), L, dS);
  EXPECT_DOUBLE_EQ(dS[XY], G * g);
  for (int k : {XX, YY, ZZ, XZ, YZ}) EXPECT_EQ(dS[k], 0.0);
  const Material fluid = solid(false);
  StressUpdate::deviator_rate(fluid, s.data(), L, dS);
  for (int k = 0; k < 6; k++) EXPECT_EQ(dS[k], 0.0);
}

// predictor then corrector with a constant rate: S = S0 + dt dS, mapped to the yield
// surface with the plastic strain increment (sqrt(3 J2_trial) - Y0) / (3 G)
TEST(StressUpdate, CorrectorReturnsToYieldAndCountsPlasticStrain)
{
  const Material mat = solid();
  auto s = row(RHO0);
  const double dt = 1.0e-7, rate = 1.0e16;    // trial shear 1e9: sqrt(3) GPa von Mises
  s[State::DS + XY] = rate;
  StressUpdate::predict(mat, s.data(), dt);
  EXPECT_NEAR(von_mises(&s[State::S]), Y0, 1e-6 * Y0);
  EXPECT_EQ(s[State::EPSP], 0.0);    // counted at the corrector only
  const double dS_new[6] = {0, 0, 0, rate, 0, 0};
  StressUpdate::correct(mat, s.data(), dS_new, 0.5 * dt);
  const double trial = std::sqrt(3.0) * rate * dt;
  EXPECT_NEAR(von_mises(&s[State::S]), Y0, 1e-6 * Y0);
  EXPECT_NEAR(s[State::EPSP], (trial - Y0) / (3.0 * G), 1e-9);
}

// failure below pmin: the particle keeps no deviator, no rate and no tension
TEST(StressUpdate, FailureClearsDeviatorAndTension)
{
  const Material mat = solid(true, true);
  const double rho = RHO0 * (1.0 + 1.5 * PMIN / (RHO0 * C0 * C0));    // p = 1.5 pmin
  auto s = row(rho);
  s[State::S_START + XY] = 1.0e8;
  const double dS_new[6] = {0, 0, 0, 0, 0, 0};
  StressUpdate::correct(mat, s.data(), dS_new, 1.0e-8);
  EXPECT_EQ(s[State::DAMAGE], 1.0);
  for (int k = 0; k < 6; k++) EXPECT_EQ(s[State::S + k], 0.0);
  EXPECT_EQ(s[State::PRESSURE], 0.0);
}

// sqrt(2/3 d':d') of a uniaxial strain rate e: d' = e (2/3, -1/3, -1/3) gives 2/3 e
TEST(StressUpdate, EquivalentStrainRateOfUniaxialStrain)
{
  const double e = 3.0e3;
  const double L[9] = {e, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_NEAR(StressUpdate::equivalent_strain_rate(L), 2.0 / 3.0 * e, 1e-12 * e);
}
