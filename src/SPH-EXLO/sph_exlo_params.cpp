/* ----------------------------------------------------------------------
   SPH-EXLO: keyword/value parameter lists for material models
------------------------------------------------------------------------- */

#include "sph_exlo_params.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unordered_set>

namespace SPHExlo_NS {

namespace {
  // [+-] digits [. digits] [(e|E) [+-] digits], with at least one digit in the mantissa
  bool is_decimal(const std::string &token)
  {
    std::size_t i = 0;
    const std::size_t n = token.size();
    auto digits = [&]() {
      const std::size_t start = i;
      while (i < n && token[i] >= '0' && token[i] <= '9') i++;
      return i - start;
    };
    if (i < n && (token[i] == '+' || token[i] == '-')) i++;
    std::size_t mantissa = digits();
    if (i < n && token[i] == '.') {
      i++;
      mantissa += digits();
    }
    if (mantissa == 0) return false;
    if (i < n && (token[i] == 'e' || token[i] == 'E')) {
      i++;
      if (i < n && (token[i] == '+' || token[i] == '-')) i++;
      if (digits() == 0) return false;
    }
    return i == n;
  }
}    // namespace

double parse_number(const std::string &token, const std::string &what)
{
  if (token.empty()) throw MaterialError(what + ": missing value");
  if (!is_decimal(token))
    throw MaterialError(what + ": expected a finite number, got '" + printable(token) + "'");
  errno = 0;
  char *end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  // ERANGE is overflow to +-HUGE_VAL or underflow to a subnormal or zero; a subnormal is
  // no value any material parameter could mean either
  if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(value))
    throw MaterialError(what + ": number out of range, got '" + printable(token) + "'");
  return value;
}

std::string printable(const std::string &word)
{
  static constexpr std::size_t MAX_SHOWN = 60;
  std::string out;
  const std::size_t n = std::min(word.size(), MAX_SHOWN);
  for (std::size_t i = 0; i < n; i++) {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c < 0x20 || c >= 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    } else {
      out += word[i];
    }
  }
  if (word.size() > MAX_SHOWN) out += "... (" + std::to_string(word.size()) + " characters)";
  return out;
}

std::string format_number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

ParamList::ParamList(std::string owner, const std::vector<std::string> &tokens) :
    owner_(std::move(owner))
{
  if (tokens.size() % 2 != 0)
    throw MaterialError(owner_ + ": keyword '" + printable(tokens.back()) + "' has no value");
  std::unordered_set<std::string> keys;
  for (std::size_t i = 0; i < tokens.size(); i += 2) {
    if (!keys.insert(tokens[i]).second)
      throw MaterialError(owner_ + ": keyword '" + printable(tokens[i]) + "' given twice");
    values_.emplace_back(tokens[i],
                         parse_number(tokens[i + 1], owner_ + " " + printable(tokens[i])));
  }
  used_.assign(values_.size(), false);
}

// the value of key, marked as used; nullptr if the list does not have it
const double *ParamList::take(const std::string &key)
{
  for (std::size_t i = 0; i < values_.size(); i++)
    if (values_[i].first == key) {
      used_[i] = true;
      return &values_[i].second;
    }
  return nullptr;
}

double ParamList::require(const std::string &key)
{
  const double *value = take(key);
  if (!value) throw MaterialError(owner_ + ": missing required keyword '" + key + "'");
  return *value;
}

double ParamList::optional(const std::string &key, double fallback)
{
  const double *value = take(key);
  return value ? *value : fallback;
}

void ParamList::finish() const
{
  for (std::size_t i = 0; i < values_.size(); i++)
    if (!used_[i])
      throw MaterialError(owner_ + ": unknown keyword '" + printable(values_[i].first) + "'");
}

void require_positive(double value, const std::string &what)
{
  if (!(value > 0.0)) throw MaterialError(what + " must be positive, got " + format_number(value));
}

void require_nonnegative(double value, const std::string &what)
{
  if (!(value >= 0.0))
    throw MaterialError(what + " must be non-negative, got " + format_number(value));
}

}    // namespace SPHExlo_NS
