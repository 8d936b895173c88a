/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: failure (damage) models
------------------------------------------------------------------------- */

// A failure model decides, from the state after a step, whether a particle fails.
// Failure is irreversible: a failed particle carries no tension (its pressure is
// clipped at zero) and no deviatoric stress, so the material around it can open up
// (spall) instead of holding together.

#ifndef SPH_EXLO_FAILURE_H
#define SPH_EXLO_FAILURE_H

#include <memory>
#include <string>
#include <vector>

namespace SPHExlo_NS {

class ParamList;

class FailureModel {
 public:
  virtual ~FailureModel() = default;
  virtual const char *style() const = 0;
  virtual bool active() const { return true; }
  // p the pressure, S the deviatoric stress (Voigt), epsp the plastic strain
  virtual bool fails(double p, const double *S, double epsp) const = 0;
};

class NoFailure : public FailureModel {
 public:
  explicit NoFailure(ParamList &params);
  const char *style() const override { return "none"; }
  bool active() const override { return false; }
  bool fails(double, const double *, double) const override { return false; }
};

// a criterion on the stress; each also fails a particle whose equivalent plastic strain
// exceeds epsp_max (keyword epsp_max, optional: no limit)
class StressCriterion : public FailureModel {
 public:
  bool fails(double p, const double *S, double epsp) const override
  {
    return epsp > epsp_max_ || stress_fails(p, S);
  }

 protected:
  // after the criterion's own keywords: epsp_max, then no keyword may be left
  void finish_with_strain_limit(ParamList &params);

 private:
  double epsp_max_;
  virtual bool stress_fails(double p, const double *S) const = 0;
};

// minimum-pressure spall criterion (e.g. Wilkins 1964; the spall strength of the
// Hugoniot literature): the particle fails when p < pmin (pmin < 0, a tension)
class PressureCutoff : public StressCriterion {
 public:
  explicit PressureCutoff(ParamList &params);
  const char *style() const override { return "pmin"; }

 private:
  double pmin_;
  bool stress_fails(double p, const double *) const override { return p < pmin_; }
};

// maximum principal stress criterion: the particle fails when the largest principal
// value of sigma = -p I + S exceeds smax (> 0)
class PrincipalStress : public StressCriterion {
 public:
  explicit PrincipalStress(ParamList &params);
  const char *style() const override { return "principal-stress"; }

 private:
  double smax_;
  bool stress_fails(double p, const double *S) const override;
};

std::unique_ptr<FailureModel> make_failure(const std::string &style, ParamList &params);
std::vector<std::string> failure_styles();

}    // namespace SPHExlo_NS

#endif
