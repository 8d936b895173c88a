/* ----------------------------------------------------------------------
   SPH-EXLO: equations of state
------------------------------------------------------------------------- */

#include "sph_exlo_eos.h"

#include "sph_exlo_params.h"
#include "sph_exlo_registry.h"

#include <cmath>

namespace SPHExlo_NS {

/* ---------------------------------------------------------------------- */

LinearEOS::LinearEOS(double rho0, ParamList &params) : EquationOfState(rho0)
{
  c0_ = params.require("c0");
  params.finish();
  require_positive(c0_, "eos linear c0");
}

double LinearEOS::pressure(double rho, double /*e*/) const
{
  return rho0_ * c0_ * c0_ * (rho / rho0_ - 1.0);
}

double LinearEOS::bulk_sound_speed_sq(double /*rho*/, double /*e*/) const
{
  return c0_ * c0_;
}

/* ---------------------------------------------------------------------- */

MieGruneisenEOS::MieGruneisenEOS(double rho0, ParamList &params) : EquationOfState(rho0)
{
  c0_ = params.require("c0");
  s_ = params.require("s");
  gamma0_ = params.require("gamma");
  const double limit = params.optional("compression_limit", 0.8);
  params.finish();
  require_positive(c0_, "eos mie-gruneisen c0");
  require_nonnegative(s_, "eos mie-gruneisen s");
  require_nonnegative(gamma0_, "eos mie-gruneisen gamma");
  if (!(limit > 0.0 && limit < 1.0))
    throw MaterialError("eos mie-gruneisen compression_limit must be in (0,1), got " +
                        format_number(limit));
  // s <= 1 has no Hugoniot singularity; the guard is then never reached
  mu_max_ = (s_ > 1.0) ? limit / (s_ - 1.0) : HUGE_VAL;
}

void MieGruneisenEOS::cold_compression(double mu, double &p, double &dpdmu) const
{
  const double K = rho0_ * c0_ * c0_;
  const double a = 1.0 - 0.5 * gamma0_;
  const double b = s_ - 1.0;
  const double den = 1.0 - b * mu;
  const double num = mu * (1.0 + a * mu);
  p = K * num / (den * den);
  // d/dmu [num/den^2] = ((1 + 2 a mu) den + 2 b num) / den^3
  dpdmu = K * ((1.0 + 2.0 * a * mu) * den + 2.0 * b * num) / (den * den * den);
}

void MieGruneisenEOS::cold(double mu, double &p, double &dpdmu) const
{
  if (mu < 0.0) {
    p = rho0_ * c0_ * c0_ * mu;
    dpdmu = rho0_ * c0_ * c0_;
  } else if (mu <= mu_max_) {
    cold_compression(mu, p, dpdmu);
  } else {
    double pmax, slope;
    cold_compression(mu_max_, pmax, slope);
    p = pmax + slope * (mu - mu_max_);
    dpdmu = slope;
  }
}

double MieGruneisenEOS::pressure(double rho, double e) const
{
  double pc, dpdmu;
  cold(rho / rho0_ - 1.0, pc, dpdmu);
  return pc + gamma0_ * rho0_ * e;
}

double MieGruneisenEOS::bulk_sound_speed_sq(double rho, double e) const
{
  double pc, dpdmu;
  cold(rho / rho0_ - 1.0, pc, dpdmu);
  const double p = pc + gamma0_ * rho0_ * e;
  // (dp/drho)_e = (1/rho0) dp_c/dmu and (dp/de)_rho = Gamma0 rho0
  return dpdmu / rho0_ + p * gamma0_ * rho0_ / (rho * rho);
}

/* ---------------------------------------------------------------------- */

TaitEOS::TaitEOS(double rho0, ParamList &params) : EquationOfState(rho0)
{
  c0_ = params.require("c0");
  gamma_ = params.optional("gamma", 7.0);
  params.finish();
  require_positive(c0_, "eos tait c0");
  if (!(gamma_ >= 1.0))
    throw MaterialError("eos tait gamma must be >= 1, got " + format_number(gamma_));
  B_ = rho0_ * c0_ * c0_ / gamma_;
}

double TaitEOS::pressure(double rho, double /*e*/) const
{
  return B_ * (std::pow(rho / rho0_, gamma_) - 1.0);
}

double TaitEOS::bulk_sound_speed_sq(double rho, double /*e*/) const
{
  // dp/drho = gamma B / rho0 (rho/rho0)^(gamma-1) = c0^2 (rho/rho0)^(gamma-1)
  return c0_ * c0_ * std::pow(rho / rho0_, gamma_ - 1.0);
}

/* ---------------------------------------------------------------------- */

IdealGasEOS::IdealGasEOS(double rho0, ParamList &params) : EquationOfState(rho0)
{
  gamma_ = params.require("gamma");
  c0_ = params.require("c0");
  params.finish();
  if (!(gamma_ > 1.0))
    throw MaterialError("eos ideal-gas gamma must be > 1, got " + format_number(gamma_));
  require_positive(c0_, "eos ideal-gas c0");
}

double IdealGasEOS::pressure(double rho, double e) const
{
  return (gamma_ - 1.0) * rho * e;
}

double IdealGasEOS::bulk_sound_speed_sq(double /*rho*/, double e) const
{
  // (dp/drho)_e + p/rho^2 (dp/de)_rho = (gamma-1) e + (gamma-1)^2 e = gamma p / rho
  return gamma_ * (gamma_ - 1.0) * e;
}

/* ---------------------------------------------------------------------- */

TillotsonEOS::TillotsonEOS(double rho0, ParamList &params) : EquationOfState(rho0)
{
  A_ = params.require("A");
  B_ = params.require("B");
  a_ = params.require("a");
  b_ = params.require("b");
  alpha_ = params.require("alpha");
  beta_ = params.require("beta");
  E0_ = params.require("E0");
  Eiv_ = params.require("Eiv");
  Ecv_ = params.require("Ecv");
  params.finish();
  require_positive(A_, "eos tillotson A");
  require_nonnegative(B_, "eos tillotson B");
  // a > 0: the expanded hot branch tends to the ideal gas p = a rho e
  require_positive(a_, "eos tillotson a");
  require_nonnegative(b_, "eos tillotson b");
  require_positive(alpha_, "eos tillotson alpha");
  require_positive(beta_, "eos tillotson beta");
  require_positive(E0_, "eos tillotson E0");
  require_nonnegative(Eiv_, "eos tillotson Eiv");
  if (!(Ecv_ > Eiv_))
    throw MaterialError("eos tillotson Ecv must be greater than Eiv, got Ecv " +
                        format_number(Ecv_) + " and Eiv " + format_number(Eiv_));
  c0_ = std::sqrt(A_ / rho0_);    // the bulk sound speed at (rho0, e = 0)
}

TillotsonEOS::Region TillotsonEOS::region(double rho, double e) const
{
  if (rho >= rho0_) return Region::COMPRESSED;
  if (e <= Eiv_) return Region::COLD_EXPANDED;
  if (e >= Ecv_) return Region::HOT_EXPANDED;
  return Region::HYBRID;
}

// the branch p_c and its partial derivatives; rho > 0
TillotsonEOS::Branch TillotsonEOS::condensed(double rho, double e) const
{
  const double eta = rho / rho0_;
  const double mu = eta - 1.0;
  // 1/omega = 1 / (1 + x), x = e/(E0 eta^2), with e < 0 taken as 0 (x = 0). x may
  // overflow to infinity for eta -> 0: 1/omega is then 0 and (1 - 1/omega)/omega =
  // x/omega^2 stays 0
  const double x = (e > 0.0) ? e / (E0_ * eta * eta) : 0.0;
  const double iw = 1.0 / (1.0 + x);
  Branch br;
  br.p = (a_ + b_ * iw) * rho * e + A_ * mu + B_ * mu * mu;
  // d/de [e/omega] = 1/omega^2;  d/drho [rho/omega] = 1/omega + 2 x/omega^2
  br.dpde = rho * (a_ + b_ * iw * iw);
  br.dpdrho = (a_ + b_ * iw) * e + 2.0 * b_ * e * (1.0 - iw) * iw + (A_ + 2.0 * B_ * mu) / rho0_;
  return br;
}

// the branch p_e and its partial derivatives; 0 < rho (used for rho < rho0)
TillotsonEOS::Branch TillotsonEOS::expanded(double rho, double e) const
{
  const double eta = rho / rho0_;
  const double mu = eta - 1.0;
  const double nu = rho0_ / rho - 1.0;
  const double X = std::exp(-alpha_ * nu * nu);
  Branch br;
  br.p = a_ * rho * e;
  br.dpde = a_ * rho;
  br.dpdrho = a_ * e;
  // far expanded, exp(-alpha nu^2) underflows: only the ideal-gas term a rho e is left
  // (avoids 0 * inf in the derivative terms below)
  if (X == 0.0) return br;
  const double x = (e > 0.0) ? e / (E0_ * eta * eta) : 0.0;
  const double iw = 1.0 / (1.0 + x);
  const double Y = std::exp(-beta_ * nu);
  // dnu/drho = -rho0/rho^2
  const double dnu = -(rho0_ / rho) / rho;
  const double Q = b_ * rho * e * iw + A_ * mu * Y;
  double dQ = b_ * e * iw + 2.0 * b_ * e * (1.0 - iw) * iw;
  if (Y != 0.0) dQ += A_ * Y * (1.0 / rho0_ - beta_ * mu * dnu);
  // dX/drho = -2 alpha nu X dnu/drho
  br.p += Q * X;
  br.dpde += rho * b_ * iw * iw * X;
  br.dpdrho += X * dQ - 2.0 * alpha_ * nu * dnu * Q * X;
  return br;
}

TillotsonEOS::Branch TillotsonEOS::evaluate(double rho, double e) const
{
  switch (region(rho, e)) {
    case Region::COMPRESSED:
    case Region::COLD_EXPANDED:
      return condensed(rho, e);
    case Region::HOT_EXPANDED:
      return expanded(rho, e);
    case Region::HYBRID:
    default:
      break;
  }
  // linear in e between the two branches; the weight's own e-derivative adds
  // (p_e - p_c)/(Ecv - Eiv) to (dp/de)_rho
  const Branch pc = condensed(rho, e);
  const Branch pe = expanded(rho, e);
  const double w = (e - Eiv_) / (Ecv_ - Eiv_);
  Branch br;
  br.p = w * pe.p + (1.0 - w) * pc.p;
  br.dpdrho = w * pe.dpdrho + (1.0 - w) * pc.dpdrho;
  br.dpde = w * pe.dpde + (1.0 - w) * pc.dpde + (pe.p - pc.p) / (Ecv_ - Eiv_);
  return br;
}

double TillotsonEOS::pressure(double rho, double e) const
{
  if (rho > 0.0) return evaluate(rho, e).p;
  // rho <= 0 (the run is stopped by the caller): the rho -> 0+ limits, p_c -> B - A and
  // p_e -> 0, blended as in the hybrid region
  switch (region(rho, e)) {
    case Region::COLD_EXPANDED:
      return B_ - A_;
    case Region::HOT_EXPANDED:
      return 0.0;
    default:
      return (Ecv_ - e) / (Ecv_ - Eiv_) * (B_ - A_);
  }
}

double TillotsonEOS::bulk_sound_speed_sq(double rho, double e) const
{
  if (!(rho > 0.0)) {
    // rho <= 0: the hot branch tends to the ideal gas, c^2 -> a (1 + a) e; in the other
    // regions the limit is unbounded (p/rho^2 (dp/de) with p -> B - A): 0 gives the floor
    return region(rho, e) == Region::HOT_EXPANDED ? a_ * (1.0 + a_) * e : 0.0;
  }
  const Branch br = evaluate(rho, e);
  // (dp/drho)_e + p/rho^2 (dp/de)_rho, as (p/rho)((dp/de)/rho) so that rho^2 cannot underflow
  return br.dpdrho + (br.p / rho) * (br.dpde / rho);
}

/* ---------------------------------------------------------------------- */

namespace {
  using Entry = ModelEntry<EquationOfState, double, ParamList &>;

  // the checked-in table of eos styles: add a new model here
  const Entry eos_table[] = {
      {"linear", &create_model<EquationOfState, LinearEOS, double, ParamList &>},
      {"mie-gruneisen", &create_model<EquationOfState, MieGruneisenEOS, double, ParamList &>},
      {"tait", &create_model<EquationOfState, TaitEOS, double, ParamList &>},
      {"ideal-gas", &create_model<EquationOfState, IdealGasEOS, double, ParamList &>},
      {"tillotson", &create_model<EquationOfState, TillotsonEOS, double, ParamList &>},
  };
}    // namespace

std::unique_ptr<EquationOfState> make_eos(const std::string &style, double rho0, ParamList &params)
{
  return make_model(eos_table, "eos", style, rho0, params);
}

std::vector<std::string> eos_styles()
{
  return model_styles(eos_table);
}

}    // namespace SPHExlo_NS
