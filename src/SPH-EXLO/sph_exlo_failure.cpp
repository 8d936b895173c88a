/* ----------------------------------------------------------------------
   SPH-EXLO: failure (damage) models
------------------------------------------------------------------------- */

#include "sph_exlo_failure.h"

#include "sph_exlo_params.h"
#include "sph_exlo_registry.h"
#include "sph_exlo_tensor.h"

#include <cmath>

namespace SPHExlo_NS {

NoFailure::NoFailure(ParamList &params)
{
  params.finish();
}

void StressCriterion::finish_with_strain_limit(ParamList &params)
{
  epsp_max_ = params.optional("epsp_max", HUGE_VAL);
  params.finish();
  require_positive(epsp_max_, params.owner() + " epsp_max");
}

PressureCutoff::PressureCutoff(ParamList &params)
{
  pmin_ = params.require("pmin");
  finish_with_strain_limit(params);
  if (!(pmin_ < 0.0))
    throw MaterialError("failure pmin: pmin must be negative (a tension), got " +
                        format_number(pmin_));
}

PrincipalStress::PrincipalStress(ParamList &params)
{
  smax_ = params.require("smax");
  finish_with_strain_limit(params);
  require_positive(smax_, "failure principal-stress smax");
}

bool PrincipalStress::stress_fails(double p, const double *S) const
{
  double sigma[6];
  for (int k = 0; k < 6; k++) sigma[k] = S[k];
  for (int k = 0; k < 3; k++) sigma[k] -= p;
  double eval[3], evec[3][3];
  symmetric_eigen(sigma, eval, evec);
  return std::fmax(eval[0], std::fmax(eval[1], eval[2])) > smax_;
}

/* ---------------------------------------------------------------------- */

namespace {
  using Entry = ModelEntry<FailureModel, ParamList &>;

  // the checked-in table of failure styles: add a new model here
  const Entry failure_table[] = {
      {"none", &create_model<FailureModel, NoFailure, ParamList &>},
      {"pmin", &create_model<FailureModel, PressureCutoff, ParamList &>},
      {"principal-stress", &create_model<FailureModel, PrincipalStress, ParamList &>},
  };
}    // namespace

std::unique_ptr<FailureModel> make_failure(const std::string &style, ParamList &params)
{
  return make_model(failure_table, "failure", style, params);
}

std::vector<std::string> failure_styles()
{
  return model_styles(failure_table);
}

}    // namespace SPHExlo_NS
