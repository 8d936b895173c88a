/* ----------------------------------------------------------------------
   SPH-EXLO: strength (deviatoric stress) models
------------------------------------------------------------------------- */

#include "sph_exlo_strength.h"

#include "sph_exlo_params.h"
#include "sph_exlo_registry.h"
#include "sph_exlo_tensor.h"

#include <cmath>

namespace SPHExlo_NS {

NoStrength::NoStrength(ParamList &params)
{
  params.finish();
}

ElasticStrength::ElasticStrength(ParamList &params)
{
  shear_ = params.require("shear");
  params.finish();
  require_positive(shear_, "strength elastic shear");
}

ElasticPerfectlyPlastic::ElasticPerfectlyPlastic(ParamList &params)
{
  shear_ = params.require("shear");
  yield_ = params.require("yield");
  params.finish();
  require_positive(shear_, "strength elastic-perfectly-plastic shear");
  require_nonnegative(yield_, "strength elastic-perfectly-plastic yield");
}

double radial_return(double *s, double yield, double shear_modulus)
{
  const double seq = von_mises(s);
  if (seq <= yield) return 0.0;
  const double scale = yield / seq;
  for (int k = 0; k < 6; k++) s[k] *= scale;
  return (seq - yield) / (3.0 * shear_modulus);
}

/* ---------------------------------------------------------------------- */

JohnsonCook::JohnsonCook(ParamList &params)
{
  shear_ = params.require("shear");
  A_ = params.require("A");
  B_ = params.require("B");
  n_ = params.require("n");
  C_ = params.require("C");
  m_ = params.require("m");
  tmelt_ = params.require("tmelt");
  cv_ = params.require("cv");
  troom_ = params.optional("troom", 293.0);
  edot0_ = params.optional("edot0", 1.0);
  heat_fraction_ = params.optional("heat_fraction", 1.0);
  params.finish();
  const std::string me = "strength johnson-cook ";
  require_positive(shear_, me + "shear");
  require_nonnegative(A_, me + "A");
  require_nonnegative(B_, me + "B");
  require_nonnegative(n_, me + "n");
  require_nonnegative(C_, me + "C");
  require_positive(m_, me + "m");
  require_positive(cv_, me + "cv");
  require_positive(edot0_, me + "edot0");
  require_positive(troom_, me + "troom");
  if (!(tmelt_ > troom_))
    throw MaterialError(me + "tmelt must be above troom, got " + format_number(tmelt_));
  // more heat than internal energy, or none at all, is no Taylor-Quinney coefficient
  if (!(heat_fraction_ > 0.0 && heat_fraction_ <= 1.0))
    throw MaterialError(me + "heat_fraction must be in (0,1], got " +
                        format_number(heat_fraction_));
}

double JohnsonCook::flow_stress(const PlasticState &state) const
{
  const double hardening = A_ + B_ * std::pow(std::fmax(state.epsp, 0.0), n_);
  const double rate = 1.0 + C_ * std::log(std::fmax(state.strain_rate / edot0_, 1.0));
  const double T = troom_ + heat_fraction_ * std::fmax(state.energy, 0.0) / cv_;
  const double Tstar = std::fmin(std::fmax((T - troom_) / (tmelt_ - troom_), 0.0), 1.0);
  return hardening * rate * (1.0 - std::pow(Tstar, m_));
}

/* ---------------------------------------------------------------------- */

namespace {
  using Entry = ModelEntry<StrengthModel, ParamList &>;

  // the checked-in table of strength styles: add a new model here
  const Entry strength_table[] = {
      {"none", &create_model<StrengthModel, NoStrength, ParamList &>},
      {"elastic", &create_model<StrengthModel, ElasticStrength, ParamList &>},
      {"elastic-perfectly-plastic",
       &create_model<StrengthModel, ElasticPerfectlyPlastic, ParamList &>},
      {"johnson-cook", &create_model<StrengthModel, JohnsonCook, ParamList &>},
  };
}    // namespace

std::unique_ptr<StrengthModel> make_strength(const std::string &style, ParamList &params)
{
  return make_model(strength_table, "strength", style, params);
}

std::vector<std::string> strength_styles()
{
  return model_styles(strength_table);
}

}    // namespace SPHExlo_NS
