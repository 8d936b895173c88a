/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: keyword tables of model families
------------------------------------------------------------------------- */

// Each model family (EOS, strength, failure) selects its concrete class by keyword
// from a checked-in table of {style, creator}; these templates hold the lookup once.

#ifndef SPH_EXLO_REGISTRY_H
#define SPH_EXLO_REGISTRY_H

#include "sph_exlo_params.h"

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace SPHExlo_NS {

template <class Base, class... Args> struct ModelEntry {
  const char *style;
  std::unique_ptr<Base> (*creator)(Args...);
};

// creator of a concrete model T for a table entry
template <class Base, class T, class... Args> std::unique_ptr<Base> create_model(Args... args)
{
  return std::make_unique<T>(args...);
}

template <class Base, class... Args, std::size_t N, class... Given>
std::unique_ptr<Base> make_model(const ModelEntry<Base, Args...> (&table)[N],
                                 const std::string &family, const std::string &style,
                                 Given &&...given)
{
  for (const auto &entry : table)
    if (style == entry.style) return entry.creator(std::forward<Given>(given)...);
  std::string known;
  for (const auto &entry : table) known += std::string(" ") + entry.style;
  throw MaterialError("unknown " + family + " style '" + printable(style) + "' (known:" + known +
                      ")");
}

template <class Base, class... Args, std::size_t N>
std::vector<std::string> model_styles(const ModelEntry<Base, Args...> (&table)[N])
{
  std::vector<std::string> names;
  for (const auto &entry : table) names.emplace_back(entry.style);
  return names;
}

}    // namespace SPHExlo_NS

#endif
