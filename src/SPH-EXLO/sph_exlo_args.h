/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: argument parsing shared by the styles
------------------------------------------------------------------------- */

#ifndef SPH_EXLO_ARGS_H
#define SPH_EXLO_ARGS_H

#include "error.h"
#include "utils.h"

#include <initializer_list>
#include <string>

namespace SPHExlo_NS {

// a floating-point argument of a style keyword; unlike utils::numeric() the error
// names the command and the keyword, so the user knows which value is wrong
inline double numeric_arg(LAMMPS_NS::Error *error, const std::string &command,
                          const std::string &keyword, const std::string &text)
{
  if (!LAMMPS_NS::utils::is_double(text))
    error->all(FLERR, "{}: {} expects a number, got '{}'", command, keyword, text);
  return std::stod(text);
}

// a keyword value that must be one of a few words: returns the index of the word; the
// error lists the choices
inline int choice_arg(LAMMPS_NS::Error *error, const std::string &command,
                      const std::string &keyword, const std::string &text,
                      std::initializer_list<const char *> choices)
{
  int index = 0;
  std::string known;
  for (const char *choice : choices) {
    if (text == choice) return index;
    known += (index++ ? " or " : "") + std::string(choice);
  }
  error->all(FLERR, "{}: {} must be {}, got {}", command, keyword, known, text);
  return -1;
}

// a floating-point keyword value with a lower bound (inclusive or not)
inline double bounded_arg(LAMMPS_NS::Error *error, const std::string &command,
                          const std::string &keyword, const std::string &text, double lower,
                          bool inclusive)
{
  const double value = numeric_arg(error, command, keyword, text);
  if (!(inclusive ? value >= lower : value > lower))
    error->all(FLERR, "{}: {} must be {} {}, got {}", command, keyword, inclusive ? ">=" : ">",
               lower, text);
  return value;
}

}    // namespace SPHExlo_NS

#endif
