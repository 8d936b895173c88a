/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
------------------------------------------------------------------------- */

// Smoothing kernels with compact support 2h, normalised in 2-D and 3-D.
// Plain inline functions of plain arguments so the pair loop can inline them
// and a later GPU port can reuse them unchanged.

#ifndef SPH_EXLO_KERNEL_H
#define SPH_EXLO_KERNEL_H

#include <string>
#include <type_traits>

namespace SPHExlo_NS {

enum class KernelType { CUBIC_SPLINE, WENDLAND_C2, WENDLAND_C4 };

// parse a kernel keyword; returns false for an unknown name
bool kernel_from_name(const std::string &name, KernelType &type);
const char *kernel_name(KernelType type);

// f(std::integral_constant<KernelType, K>()) for the kernel type known at run time: the
// one switch over the kernel types, through which the loops specialised on the kernel
// are chosen
template <class F> inline decltype(auto) with_kernel_type(KernelType type, F &&f)
{
  switch (type) {
    case KernelType::WENDLAND_C2:
      return f(std::integral_constant<KernelType, KernelType::WENDLAND_C2>());
    case KernelType::WENDLAND_C4:
      return f(std::integral_constant<KernelType, KernelType::WENDLAND_C4>());
    case KernelType::CUBIC_SPLINE:
      break;
  }
  return f(std::integral_constant<KernelType, KernelType::CUBIC_SPLINE>());
}

struct Kernel {
  KernelType type = KernelType::CUBIC_SPLINE;
  int dim = 3;          // 2 (plane strain) or 3
  double h = 0.0;       // smoothing length, support radius is 2h
  double norm = 0.0;    // dimension-dependent normalisation sigma_d / h^d
  double inv_h = 0.0;

  Kernel() = default;
  Kernel(KernelType t, int d, double hh);

  double support() const { return 2.0 * h; }

  // kernel value W(r)
  inline double w(double r) const
  {
    return with_kernel_type(type, [&](auto k) {
      return w_as<decltype(k)::value>(r);
    });
  }

  // (1/r) dW/dr, the factor that multiplies the separation vector x_i - x_j to give
  // grad_i W_ij. All kernels have dW/dr ~ r near the origin, so this is finite at
  // r = 0 and the gradient itself vanishes there: no division by r is needed.
  inline double dw_over_r(double r) const
  {
    return with_kernel_type(type, [&](auto k) {
      return dw_over_r_as<decltype(k)::value>(r);
    });
  }

  // dW/dr
  inline double dwdr(double r) const { return dw_over_r(r) * r; }

  // the same for a kernel type known at compile time, for loops specialised on it.
  // One formula per kernel, q = r/h, t = 1 - q/2:
  //   cubic spline  1 - 3/2 q^2 + 3/4 q^3 (q < 1),  (2 - q)^3 / 4 (1 <= q < 2)
  //   Wendland C2   t^4 (2 q + 1)
  //   Wendland C4   t^6 (35/12 q^2 + 3 q + 1)
  template <KernelType K> inline double w_as(double r) const
  {
    // every branch is evaluated and the result selected, so that a vector loop over
    // pairs needs no jump (the divisions cannot trap: q > 0 where they are used)
    const double q = r * inv_h;
    double value;
    if constexpr (K == KernelType::CUBIC_SPLINE) {
      const double inner = norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      const double t = 2.0 - q;
      const double outer = norm * 0.25 * t * t * t;
      value = q < 1.0 ? inner : outer;
    } else if constexpr (K == KernelType::WENDLAND_C2) {
      const double t = 1.0 - 0.5 * q;
      const double t2 = t * t;
      value = norm * t2 * t2 * (2.0 * q + 1.0);
    } else {
      static_assert(K == KernelType::WENDLAND_C4, "w_as: no formula for this kernel type");
      const double t = 1.0 - 0.5 * q;
      const double t2 = t * t;
      value = norm * t2 * t2 * t2 * ((35.0 / 12.0) * q * q + 3.0 * q + 1.0);
    }
    return q >= 2.0 ? 0.0 : value;
  }

  // (1/q) dW/dq in units of norm / h^2:
  //   cubic spline  -3 + 9/4 q (q < 1),  -3/4 (2 - q)^2 / q (1 <= q < 2)
  //   Wendland C2   -5 t^3
  //   Wendland C4   -14/3 t^5 (1 + 5/2 q)
  template <KernelType K> inline double dw_over_r_as(double r) const
  {
    const double q = r * inv_h;
    const double c = norm * inv_h * inv_h;
    double value;
    if constexpr (K == KernelType::CUBIC_SPLINE) {
      const double inner = c * (-3.0 + 2.25 * q);
      const double t = 2.0 - q;
      const double outer = -c * 0.75 * t * t / q;
      value = q < 1.0 ? inner : outer;
    } else if constexpr (K == KernelType::WENDLAND_C2) {
      const double t = 1.0 - 0.5 * q;
      value = -c * 5.0 * t * t * t;
    } else {
      static_assert(K == KernelType::WENDLAND_C4, "dw_over_r_as: no formula for this kernel type");
      const double t = 1.0 - 0.5 * q;
      const double t2 = t * t;
      value = -c * (14.0 / 3.0) * t2 * t2 * t * (1.0 + 2.5 * q);
    }
    return q >= 2.0 ? 0.0 : value;
  }
};

}    // namespace SPHExlo_NS

#endif
