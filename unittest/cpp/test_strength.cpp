// Unit tests for the strength models (sph_exlo_strength.h)

#include "sph_exlo_params.h"
#include "sph_exlo_strength.h"
#include "sph_exlo_tensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace SPHExlo_NS;

namespace {

constexpr double G = 80.0e9;
constexpr double Y0 = 0.6e9;

std::unique_ptr<StrengthModel> armco_epp()
{
  ParamList params("strength elastic-perfectly-plastic", {"shear", "80e9", "yield", "0.6e9"});
  return make_strength("elastic-perfectly-plastic", params);
}

// 3 J2 = 3/2 (sxx^2 + syy^2 + szz^2) + 3 (sxy^2 + sxz^2 + syz^2), written out by hand
double three_j2(const double *s)
{
  return 1.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) +
      3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

template <class F> std::string material_error(F f)
{
  try {
    f();
  } catch (const MaterialError &e) {
    return e.what();
  }
  return "";
}

}    // namespace

TEST(ElasticPerfectlyPlastic, Construction)
{
  ParamList params("strength elastic-perfectly-plastic", {"shear", "80e9", "yield", "0.6e9"});
  const ElasticPerfectlyPlastic epp(params);
  EXPECT_STREQ(epp.style(), "elastic-perfectly-plastic");
  EXPECT_TRUE(epp.has_deviator());
  EXPECT_DOUBLE_EQ(epp.shear_modulus(), G);
  EXPECT_DOUBLE_EQ(epp.yield_stress(), Y0);
}

TEST(ElasticPerfectlyPlastic, RadialReturnOntoYieldSurface)
{
  const auto m = armco_epp();
  // trial deviator (traceless), Pa:
  //   J2 = 1/2 (1 + 0.16 + 0.36) e18 + (0.09 + 0.01 + 0.04) e18 = 0.9e18,
  //   sqrt(3 J2) = sqrt(2.7e18) = 1.6431676725e9 > Y0
  const double trial[6] = {1.0e9, -0.4e9, -0.6e9, 0.3e9, 0.1e9, -0.2e9};
  ASSERT_NEAR(three_j2(trial), 2.7e18, 1.0e-12 * 2.7e18);
  const double seq = std::sqrt(2.7e18);
  double s[6];
  for (int k = 0; k < 6; k++) s[k] = trial[k];

  const double dep = m->return_map(s);

  // on the yield surface: 3 J2 = Y0^2
  EXPECT_NEAR(three_j2(s), Y0 * Y0, 1.0e-12 * Y0 * Y0);
  EXPECT_NEAR(von_mises(s), Y0, 1.0e-12 * Y0);
  // radial: every component scaled by the same factor Y0 / sqrt(3 J2_trial)
  for (int k = 0; k < 6; k++) EXPECT_NEAR(s[k], trial[k] * Y0 / seq, 1.0e-12 * Y0) << k;
  // still a deviator
  EXPECT_NEAR(s[0] + s[1] + s[2], 0.0, 1.0e-12 * Y0);
  // plastic strain increment (sqrt(3 J2_trial) - Y0) / (3 G) = 1.0431676725e9 / 2.4e11
  const double expected = (seq - Y0) / (3.0 * G);
  EXPECT_NEAR(dep, expected, 1.0e-12 * expected);
  EXPECT_NEAR(dep, 4.3465319688e-3, 1.0e-9);

  // a second return map of the returned state changes nothing
  double again[6];
  for (int k = 0; k < 6; k++) again[k] = s[k];
  EXPECT_NEAR(m->return_map(again), 0.0, 1.0e-15);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(again[k], s[k], 1.0e-12 * Y0) << k;
}

TEST(ElasticPerfectlyPlastic, ElasticTrialUnchanged)
{
  const auto m = armco_epp();
  // J2 = 1/2 (0.04 + 0.01 + 0.01) e18 + 0.01e18 = 0.04e18, sqrt(3 J2) = 0.3464e9 < Y0
  const double trial[6] = {0.2e9, -0.1e9, -0.1e9, 0.1e9, 0.0, 0.0};
  double s[6];
  for (int k = 0; k < 6; k++) s[k] = trial[k];
  EXPECT_EQ(m->return_map(s), 0.0);
  for (int k = 0; k < 6; k++) EXPECT_EQ(s[k], trial[k]) << k;

  // zero deviator: no division by zero
  double zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(m->return_map(zero), 0.0);
  for (double v : zero) EXPECT_EQ(v, 0.0);

  // pure shear exactly at yield: sqrt(3) sxy = Y0 stays (within rounding) elastic
  double shear[6] = {0.0, 0.0, 0.0, Y0 / std::sqrt(3.0), 0.0, 0.0};
  EXPECT_NEAR(m->return_map(shear), 0.0, 1.0e-15);
  EXPECT_NEAR(shear[XY], Y0 / std::sqrt(3.0), 1.0e-12 * Y0);
}

TEST(ElasticPerfectlyPlastic, PlaneStrainCountsSzz)
{
  const auto m = armco_epp();
  // plane-strain deviator: in-plane part alone would give
  //   3 J2_in = 3/2 (0.09 + 0.09) e18 = 0.27e18, sqrt = 0.52e9 < Y0 (elastic),
  // with szz = -(sxx + syy): 3 J2 = 3/2 (0.09 + 0.09 + 0.36) e18 = 0.81e18, sqrt = 0.9e9 > Y0
  const double trial[6] = {0.3e9, 0.3e9, -0.6e9, 0.0, 0.0, 0.0};
  double s[6];
  for (int k = 0; k < 6; k++) s[k] = trial[k];
  const double dep = m->return_map(s);
  EXPECT_NEAR(dep, (0.9e9 - Y0) / (3.0 * G), 1.0e-12 * (0.3e9 / (3.0 * G)));
  // scaled by Y0 / 0.9e9 = 2/3, szz included
  EXPECT_NEAR(s[XX], 0.2e9, 1.0e-12 * Y0);
  EXPECT_NEAR(s[YY], 0.2e9, 1.0e-12 * Y0);
  EXPECT_NEAR(s[ZZ], -0.4e9, 1.0e-12 * Y0);
  EXPECT_NEAR(three_j2(s), Y0 * Y0, 1.0e-12 * Y0 * Y0);
}

TEST(ElasticPerfectlyPlastic, ZeroYieldRemovesDeviator)
{
  ParamList params("strength elastic-perfectly-plastic", {"shear", "80e9", "yield", "0"});
  const auto m = make_strength("elastic-perfectly-plastic", params);
  double s[6] = {1.0e8, -0.5e8, -0.5e8, 2.0e7, 0.0, 0.0};
  const double seq = std::sqrt(three_j2(s));
  EXPECT_NEAR(m->return_map(s), seq / (3.0 * G), 1.0e-12 * seq / (3.0 * G));
  for (double v : s) EXPECT_EQ(v, 0.0);
}

TEST(NoStrength, HydrodynamicHasNoDeviator)
{
  ParamList params("strength none", {});
  const auto m = make_strength("none", params);
  EXPECT_STREQ(m->style(), "none");
  EXPECT_FALSE(m->has_deviator());
  EXPECT_EQ(m->shear_modulus(), 0.0);
  double s[6] = {1.0e12, -1.0e12, 0.0, 5.0e11, 0.0, 0.0};
  EXPECT_EQ(m->return_map(s), 0.0);
  EXPECT_EQ(s[XX], 1.0e12);

  ParamList extra("strength none", {"shear", "1"});
  EXPECT_NE(material_error([&] {
              make_strength("none", extra);
            }).find("'shear'"),
            std::string::npos);
}

TEST(ElasticStrength, NeverReturns)
{
  ParamList params("strength elastic", {"shear", "80e9"});
  const auto m = make_strength("elastic", params);
  EXPECT_STREQ(m->style(), "elastic");
  EXPECT_TRUE(m->has_deviator());
  EXPECT_DOUBLE_EQ(m->shear_modulus(), G);
  const double trial[6] = {5.0e10, -2.0e10, -3.0e10, 1.0e10, -4.0e10, 2.0e10};
  double s[6];
  for (int k = 0; k < 6; k++) s[k] = trial[k];
  EXPECT_EQ(m->return_map(s), 0.0);
  for (int k = 0; k < 6; k++) EXPECT_EQ(s[k], trial[k]) << k;
}

TEST(StrengthFactory, StylesAndErrors)
{
  const auto styles = strength_styles();
  ASSERT_EQ(styles.size(), 4u);
  EXPECT_EQ(styles[0], "none");
  EXPECT_EQ(styles[1], "elastic");
  EXPECT_EQ(styles[2], "elastic-perfectly-plastic");
  EXPECT_EQ(styles[3], "johnson-cook");

  // unknown style
  ParamList p1("strength zerilli-armstrong", {"shear", "80e9"});
  std::string msg = material_error([&] {
    make_strength("zerilli-armstrong", p1);
  });
  EXPECT_NE(msg.find("unknown strength style 'zerilli-armstrong'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("elastic-perfectly-plastic"), std::string::npos) << msg;

  // missing yield
  ParamList p2("strength elastic-perfectly-plastic", {"shear", "80e9"});
  msg = material_error([&] {
    make_strength("elastic-perfectly-plastic", p2);
  });
  EXPECT_NE(msg.find("'yield'"), std::string::npos) << msg;
  // unknown key
  ParamList p3("strength elastic", {"shear", "80e9", "yield", "1e9"});
  msg = material_error([&] {
    make_strength("elastic", p3);
  });
  EXPECT_NE(msg.find("unknown keyword 'yield'"), std::string::npos) << msg;
  // non-positive shear, negative yield
  ParamList p4("strength elastic", {"shear", "0"});
  msg = material_error([&] {
    make_strength("elastic", p4);
  });
  EXPECT_NE(msg.find("shear must be positive"), std::string::npos) << msg;
  ParamList p5("strength elastic-perfectly-plastic", {"shear", "80e9", "yield", "-1"});
  msg = material_error([&] {
    make_strength("elastic-perfectly-plastic", p5);
  });
  EXPECT_NE(msg.find("yield must be non-negative"), std::string::npos) << msg;
}

// Johnson-Cook for Armco iron (Johnson & Cook 1983): A 175 MPa, B 380 MPa, n 0.32,
// C 0.06, m 0.55, T_melt 1811 K, T_room 293 K, c_v 449 J/(kg K)
static std::unique_ptr<StrengthModel> armco_jc()
{
  ParamList p("strength johnson-cook",
              {"shear", "80e9", "A", "175e6", "B", "380e6", "n", "0.32", "C", "0.06", "m", "0.55",
               "tmelt", "1811", "cv", "449"});
  return make_strength("johnson-cook", p);
}

TEST(JohnsonCook, FlowStressClosedForm)
{
  auto m = armco_jc();
  PlasticState st;
  // quasi-static, room temperature, no plastic strain: A
  EXPECT_NEAR(m->flow_stress(st), 175e6, 1e-6);
  // rates below edot0 = 1/s do not soften
  st.strain_rate = 1e-3;
  EXPECT_NEAR(m->flow_stress(st), 175e6, 1e-6);
  // epsp 0.5, 1e4/s, e = 1e5 J/kg: T = 293 + 1e5/449 K
  st.epsp = 0.5;
  st.strain_rate = 1e4;
  st.energy = 1e5;
  const double tstar = (1e5 / 449.0) / (1811.0 - 293.0);
  const double expected = (175e6 + 380e6 * std::pow(0.5, 0.32)) * (1.0 + 0.06 * std::log(1e4)) *
      (1.0 - std::pow(tstar, 0.55));
  EXPECT_NEAR(m->flow_stress(st), expected, 1e-12 * expected);
  // at and above melt: no strength
  st.energy = 449.0 * (1811.0 - 293.0) * 1.5;
  EXPECT_EQ(m->flow_stress(st), 0.0);
}

TEST(JohnsonCook, ReturnMapOntoCurrentFlowStress)
{
  auto m = armco_jc();
  PlasticState st;
  st.epsp = 0.2;
  st.strain_rate = 1e3;
  const double Y = m->flow_stress(st);
  double s[6] = {8e8, -5e8, -3e8, 2e8, 0.0, 1e8};
  const double seq = std::sqrt(3.0 * j2_invariant(s));
  ASSERT_GT(seq, Y);
  const double dep = m->return_map(s, st);
  EXPECT_NEAR(3.0 * j2_invariant(s), Y * Y, 1e-12 * Y * Y);
  EXPECT_NEAR(dep, (seq - Y) / (3.0 * 80e9), 1e-12 * dep);
}

// heat_fraction f scales the heat taken from the internal energy: T = T_room + f e/c_v
TEST(JohnsonCook, HeatFractionClosedForm)
{
  const std::vector<std::string> armco = {"shear", "80e9", "A",  "175e6", "B", "380e6",
                                          "n",     "0.32", "C",  "0.06",  "m", "0.55",
                                          "tmelt", "1811", "cv", "449"};
  std::vector<std::string> tokens = armco;
  tokens.insert(tokens.end(), {"heat_fraction", "0.9"});
  ParamList p("strength johnson-cook", tokens);
  auto m = make_strength("johnson-cook", p);
  PlasticState st;
  st.epsp = 0.5;
  st.strain_rate = 1e4;
  st.energy = 1e5;
  const double tstar = 0.9 * (1e5 / 449.0) / (1811.0 - 293.0);
  const double expected = (175e6 + 380e6 * std::pow(0.5, 0.32)) * (1.0 + 0.06 * std::log(1e4)) *
      (1.0 - std::pow(tstar, 0.55));
  EXPECT_NEAR(m->flow_stress(st), expected, 1e-12 * expected);
  // the same flow stress as f = 1 at 0.9 times the energy
  PlasticState cooler = st;
  cooler.energy = 0.9e5;
  EXPECT_NEAR(m->flow_stress(st), armco_jc()->flow_stress(cooler), 1e-12 * expected);
  // melt is reached at e = c_v (T_melt - T_room) / f: above the f = 1 melt energy
  st.energy = 0.99 * 449.0 * (1811.0 - 293.0) / 0.9;
  EXPECT_GT(m->flow_stress(st), 0.0);
  st.energy = 1.01 * 449.0 * (1811.0 - 293.0) / 0.9;
  EXPECT_EQ(m->flow_stress(st), 0.0);
  // default 1: the flow stress of armco_jc() itself
  tokens = armco;
  tokens.insert(tokens.end(), {"heat_fraction", "1.0"});
  ParamList q("strength johnson-cook", tokens);
  cooler.energy = 1e5;
  EXPECT_EQ(make_strength("johnson-cook", q)->flow_stress(cooler), armco_jc()->flow_stress(cooler));
}

TEST(JohnsonCook, HeatFractionErrors)
{
  const std::vector<std::string> armco = {"shear", "80e9", "A",  "175e6", "B", "380e6",
                                          "n",     "0.32", "C",  "0.06",  "m", "0.55",
                                          "tmelt", "1811", "cv", "449"};
  for (const char *bad : {"0", "-0.5", "1.1"}) {
    std::vector<std::string> tokens = armco;
    tokens.insert(tokens.end(), {"heat_fraction", bad});
    ParamList p("strength johnson-cook", tokens);
    const std::string msg = material_error([&] {
      make_strength("johnson-cook", p);
    });
    EXPECT_NE(msg.find("strength johnson-cook heat_fraction must be in (0,1], got"),
              std::string::npos)
        << msg;
  }
}

TEST(JohnsonCook, ParameterErrors)
{
  ParamList p("strength johnson-cook",
              {"shear", "80e9", "A", "175e6", "B", "380e6", "n", "0.32", "C", "0.06", "m", "0.55",
               "tmelt", "200", "cv", "449"});
  std::string msg = material_error([&] {
    make_strength("johnson-cook", p);
  });
  EXPECT_NE(msg.find("tmelt must be above troom"), std::string::npos) << msg;
  ParamList q("strength johnson-cook", {"shear", "80e9", "A", "175e6"});
  msg = material_error([&] {
    make_strength("johnson-cook", q);
  });
  EXPECT_NE(msg.find("missing required keyword 'B'"), std::string::npos) << msg;
}
