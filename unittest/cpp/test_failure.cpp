#include "sph_exlo_failure.h"
#include "sph_exlo_params.h"

#include <gtest/gtest.h>

#include <string>

using namespace SPHExlo_NS;

static std::string failure_error(const std::string &style, const std::vector<std::string> &args)
{
  try {
    ParamList p("failure " + style, args);
    make_failure(style, p);
  } catch (MaterialError &e) {
    return e.what();
  }
  return "";
}

TEST(Failure, PressureCutoff)
{
  ParamList p("failure pmin", {"pmin", "-1.0e9"});
  auto f = make_failure("pmin", p);
  const double S[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(f->active());
  EXPECT_FALSE(f->fails(-0.99e9, S, 0.0));
  EXPECT_TRUE(f->fails(-1.01e9, S, 0.0));
  EXPECT_FALSE(f->fails(5.0e9, S, 10.0));    // no epsp_max given
}

TEST(Failure, PrincipalStressIncludesTheDeviator)
{
  ParamList p("failure principal-stress", {"smax", "1.0e9", "epsp_max", "2.0"});
  auto f = make_failure("principal-stress", p);
  // p = -0.5 GPa (tension 0.5 GPa) plus a shear of 0.6 GPa: principal 1.1 GPa
  const double shear[6] = {0, 0, 0, 0.6e9, 0, 0};
  EXPECT_TRUE(f->fails(-0.5e9, shear, 0.0));
  const double none[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(f->fails(-0.5e9, none, 0.0));
  EXPECT_TRUE(f->fails(1.0e9, none, 2.5));    // plastic strain failure
}

TEST(Failure, NoneAndErrors)
{
  ParamList p("failure none", {});
  auto f = make_failure("none", p);
  EXPECT_FALSE(f->active());
  EXPECT_NE(failure_error("pmin", {"pmin", "1.0e9"}).find("pmin must be negative"),
            std::string::npos);
  EXPECT_NE(failure_error("pmin", {}).find("missing required keyword 'pmin'"), std::string::npos);
  EXPECT_NE(failure_error("crack", {}).find("unknown failure style 'crack'"), std::string::npos);
  EXPECT_NE(failure_error("principal-stress", {"smax", "-1"}).find("smax must be positive"),
            std::string::npos);
}
