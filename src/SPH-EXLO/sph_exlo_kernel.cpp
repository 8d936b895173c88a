/* ----------------------------------------------------------------------
   SPH-EXLO: smoothing kernels
------------------------------------------------------------------------- */

#include "sph_exlo_kernel.h"

#include <cmath>
#include <stdexcept>

namespace SPHExlo_NS {

namespace {
  // the keyword table of the kernels: name, alias, type and the normalisation constants
  // sigma_d of W = sigma_d / h^d f(q) in 2-D and 3-D (sources in Kernel::Kernel)
  struct KernelEntry {
    const char *name, *alias;
    KernelType type;
    double sigma2, sigma3;
  };
  const KernelEntry kernel_table[] = {
      {"cubic", "cubic-spline", KernelType::CUBIC_SPLINE, 10.0 / (7.0 * M_PI), 1.0 / M_PI},
      {"wendland2", "wendland-c2", KernelType::WENDLAND_C2, 7.0 / (4.0 * M_PI),
       21.0 / (16.0 * M_PI)},
      {"wendland4", "wendland-c4", KernelType::WENDLAND_C4, 9.0 / (4.0 * M_PI),
       495.0 / (256.0 * M_PI)}};

  const KernelEntry &entry_of(KernelType type)
  {
    for (const auto &entry : kernel_table)
      if (entry.type == type) return entry;
    return kernel_table[0];    // not reached: every KernelType has a row
  }
}    // namespace

bool kernel_from_name(const std::string &name, KernelType &type)
{
  for (const auto &entry : kernel_table)
    if (name == entry.name || name == entry.alias) {
      type = entry.type;
      return true;
    }
  return false;
}

const char *kernel_name(KernelType type)
{
  return entry_of(type).name;
}

Kernel::Kernel(KernelType t, int d, double hh) : type(t), dim(d), h(hh)
{
  if (d != 2 && d != 3) throw std::invalid_argument("kernel dimension must be 2 or 3");
  if (!(hh > 0.0)) throw std::invalid_argument("smoothing length must be positive");
  inv_h = 1.0 / h;
  // normalisation constants sigma_d, W = sigma_d / h^d f(q), chosen so that the integral
  // of W over the plane (d = 2) or space (d = 3) is 1; all are written for support 2h.
  // Cubic B-spline: Monaghan (2005) Rep. Prog. Phys. 68, 1703. Wendland C2 and C4:
  // Wendland (1995) Adv. Comput. Math. 4, 389 for the functions, Dehnen & Aly (2012)
  // MNRAS 425, 1068 for the constants at support H; with H = 2h their C4 values
  // 9/(pi H^2) and 495/(32 pi H^3) become the ones below. Derivation for C4: with
  // s = q/2, f = g(s) = (1 - s)^6 (35/3 s^2 + 6 s + 1), and int_0^1 s^k (1 - s)^6 ds =
  // k! 6! / (k + 7)! (1/56, 1/252, 1/840, 1/2310 for k = 1..4),
  //   2-D: 2 pi int_0^2 q   f dq = 8 pi  int_0^1 s   g ds = 8 pi  (1/56 + 6/252 + 35/2520)
  //                              = 8 pi / 18 = 4 pi / 9,             sigma_2 = 9 / (4 pi)
  //   3-D: 4 pi int_0^2 q^2 f dq = 32 pi int_0^1 s^2 g ds = 32 pi (1/252 + 6/840 + 35/6930)
  //                              = 32 pi 8 / 495 = 256 pi / 495,     sigma_3 = 495 / (256 pi)
  const double sigma = (d == 2) ? entry_of(type).sigma2 : entry_of(type).sigma3;
  norm = sigma / std::pow(h, d);
}

}    // namespace SPHExlo_NS
