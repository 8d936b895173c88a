/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: keyword/value parameter lists for material models
------------------------------------------------------------------------- */

#ifndef SPH_EXLO_PARAMS_H
#define SPH_EXLO_PARAMS_H

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace SPHExlo_NS {

// every problem with a material definition is reported through this exception; the
// LAMMPS styles turn it into a LAMMPS error that names the file and line
class MaterialError : public std::runtime_error {
 public:
  explicit MaterialError(const std::string &msg) : std::runtime_error(msg) {}
};

// strict conversion of a whole token to a finite double; throws MaterialError naming
// the keyword when the token is not a number. Only decimal notation is accepted
// (digits, one '.', an exponent after 'e' or 'E', signs): no hexadecimal floats, no
// 'inf' or 'nan', nothing that overflows or underflows to zero
double parse_number(const std::string &token, const std::string &what);

// a word of the input as it may be shown in an error message: control characters and
// bytes outside ASCII (a byte-order mark, a non-breaking space, a NUL) are written as
// \xNN so that an invisible character is visible, and a word longer than 60 characters
// is cut with '...'
std::string printable(const std::string &word);

// a number for a message, in the shortest of %g with 6 digits (1e-300 stays 1e-300,
// where std::to_string would write 0.000000)
std::string format_number(double value);

// The "key value key value ..." list that follows a model name. Each model takes the
// keys it knows with require()/optional(); finish() rejects whatever is left, so a
// misspelt key is an error instead of being silently ignored.
class ParamList {
 public:
  ParamList(std::string owner, const std::vector<std::string> &tokens);

  double require(const std::string &key);
  double optional(const std::string &key, double fallback);
  void finish() const;
  const std::string &owner() const { return owner_; }

 private:
  std::string owner_;
  std::vector<std::pair<std::string, double>> values_;
  std::vector<bool> used_;
  const double *take(const std::string &key);
};

// checks shared by all models
void require_positive(double value, const std::string &what);
void require_nonnegative(double value, const std::string &what);

}    // namespace SPHExlo_NS

#endif
