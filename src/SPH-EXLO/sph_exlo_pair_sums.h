/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the table of what a pair loop sums into each atom
------------------------------------------------------------------------- */

// Every pair loop (real pairs, wall mirrors, and in axisymmetry the pairs and the images
// across the axis) adds the same fields to its atoms: force, continuity and energy rates,
// number of interactions, largest compression, and the sums of the velocity gradient,
// XSPH, the moment matrix and the hoop factor. SUM_TABLE lists them once: name, width, how
// the values of several pairs, threads and ranks combine (added, or the largest kept),
// what weighs the pair's term, whether the term changes sign from one side of the pair to
// the other, and when the field is summed. From it follow the layout of the per-thread
// sum records of the vector loop, AtomSums, the zeroing before the loops, the reduction
// of the threads and the reverse communication of the pair style. The term itself is
// written once, in pair_term(), and add_pair_side() adds it for every field of the run.
//
// A new summed field is one row here, its term in pair_term() and its storage in
// PairSPHExlo::bind_sums() (doc/src/developer.rst has a worked example).

#ifndef SPH_EXLO_PAIR_SUMS_H
#define SPH_EXLO_PAIR_SUMS_H

#include "sph_exlo_pair_interaction.h"

#include <utility>

// the accumulation runs for every pair: its pieces must inline into the loops, where the
// fields and their offsets are constants (the compiler's size limits would stop it)
#if defined(__GNUC__)
#define SPH_EXLO_PAIR_INLINE inline __attribute__((always_inline))
#define SPH_EXLO_LAMBDA_INLINE __attribute__((always_inline))
#else
#define SPH_EXLO_PAIR_INLINE inline
#define SPH_EXLO_LAMBDA_INLINE
#endif

namespace SPHExlo_NS {

enum SumField {
  SUM_FORCE,    // m_i m_j acc (atom->f; LAMMPS reverse-communicates it)
  SUM_DRHO,     // m_j (v_i - v_j) . grad_i W: the continuity rate (Cartesian)
  SUM_DE,       // m_j ework: the energy rate of the pair terms
  SUM_COUNT,    // interactions within the support
  SUM_MU,       // largest compression -mu of the viscosity
  SUM_VGRAD,    // w_j (v_j - v_i) x grad_i W: the velocity gradient, before scaling
  SUM_XSPH,     // m_j W_ij / dbar (v_j - v_i): XSPH
  SUM_KMAT,     // m_j (x_j - x_i) x grad_i W: the moment matrix of the correction
  SUM_HOOP,     // m_j d(1/eta) grad_r W: the kernel hoop factor (axisymmetric)
  SUM_FIELDS
};

// how the values of several pairs, threads or ranks combine
enum class Combine { ADD, MAX };
// what weighs a pair's term for one side: nothing, m_i m_j, the other side's mass, or its
// weight in the velocity gradient (m, m/rho in the average form; -m across the rz axis)
enum class Weight { NONE, MASS_PRODUCT, MASS, GRADIENT };
// the geometries whose loops sum a field
enum class Geometries { BOTH, CARTESIAN, AXISYMMETRIC };

struct SumRow {
  const char *name;
  int width;    // doubles per atom in the storage (3-D; rz uses the in-plane part)
  Combine combine;
  Weight weight;
  bool odd;    // j adds minus the term of i (with its own weight): vectors along dv
  int term;    // the PairTerm that switches the field on, 0: always summed
  Geometries geometry;
  bool reverse;    // reverse-communicated by the pair style (the force by LAMMPS)
};

inline constexpr SumRow SUM_TABLE[SUM_FIELDS] = {
    {"force", 3, Combine::ADD, Weight::MASS_PRODUCT, true, 0, Geometries::BOTH, false},
    {"drho", 1, Combine::ADD, Weight::MASS, false, 0, Geometries::CARTESIAN, true},
    {"denergy", 1, Combine::ADD, Weight::MASS, false, 0, Geometries::BOTH, true},
    {"count", 1, Combine::ADD, Weight::NONE, false, 0, Geometries::BOTH, true},
    {"mu_max", 1, Combine::MAX, Weight::NONE, false, 0, Geometries::BOTH, true},
    {"vgrad", 9, Combine::ADD, Weight::GRADIENT, false, TERM_STRENGTH, Geometries::BOTH, true},
    {"xsph", 3, Combine::ADD, Weight::MASS, true, TERM_XSPH, Geometries::BOTH, true},
    {"kmat", 9, Combine::ADD, Weight::MASS, false, TERM_CORRECTION, Geometries::CARTESIAN, true},
    {"hoop", 1, Combine::ADD, Weight::MASS, false, 0, Geometries::AXISYMMETRIC, true},
};

// whether the loops of a geometry with a term set sum the field
constexpr bool summed(int field, bool axisymmetric, int terms)
{
  const SumRow &row = SUM_TABLE[field];
  if (row.geometry == Geometries::CARTESIAN && axisymmetric) return false;
  if (row.geometry == Geometries::AXISYMMETRIC && !axisymmetric) return false;
  return row.term == 0 || (terms & row.term) != 0;
}

// where each summed field lies in a record of sums (offset -1: not summed)
struct SumLayout {
  int offset[SUM_FIELDS] = {};
  int width = 0;      // of the whole record
  int reverse = 0;    // doubles per atom in the reverse communication
};

constexpr SumLayout sum_layout(bool axisymmetric, int terms)
{
  SumLayout layout;
  for (int f = 0; f < SUM_FIELDS; f++) {
    layout.offset[f] = -1;
    if (!summed(f, axisymmetric, terms)) continue;
    layout.offset[f] = layout.width;
    layout.width += SUM_TABLE[f].width;
    if (SUM_TABLE[f].reverse) layout.reverse += SUM_TABLE[f].width;
  }
  return layout;
}

// the most a reverse communication of the pair style carries per atom
constexpr int max_reverse_width()
{
  int width = 0;
  for (int f = 0; f < SUM_FIELDS; f++)
    if (SUM_TABLE[f].reverse) width += SUM_TABLE[f].width;
  return width;
}

// where a pair loop adds the sums of one atom: a pointer per field (nullptr where the
// field is not summed or has no storage)
struct AtomSums {
  double *at[SUM_FIELDS];
};

// the sums in a record laid out by layout
SPH_EXLO_PAIR_INLINE AtomSums record_sums(double *row, const SumLayout &layout)
{
  AtomSums s;
  for (int f = 0; f < SUM_FIELDS; f++)
    s.at[f] = layout.offset[f] >= 0 ? row + layout.offset[f] : nullptr;
  return s;
}

template <class F, int... I>
SPH_EXLO_PAIR_INLINE void for_each_field(F &&f, std::integer_sequence<int, I...>)
{
  (f(std::integral_constant<int, I>()), ...);
}
// f(std::integral_constant<int, FIELD>) for every field of the table
template <class F> SPH_EXLO_PAIR_INLINE void for_each_field(F &&f)
{
  for_each_field(f, std::make_integer_sequence<int, SUM_FIELDS>());
}

// the values of field FIELD of one atom added (or the larger kept) into another's
template <int FIELD> SPH_EXLO_PAIR_INLINE void combine_row(double *to, const double *from)
{
  constexpr SumRow row = SUM_TABLE[FIELD];
  for (int k = 0; k < row.width; k++) {
    if constexpr (row.combine == Combine::MAX) {
      if (from[k] > to[k]) to[k] = from[k];
    } else {
      to[k] += from[k];
    }
  }
}

// the same for a field known at run time
inline void combine_field(int field, double *to, const double *from)
{
  for_each_field([&](auto f) {
    if (decltype(f)::value == field) combine_row<decltype(f)::value>(to, from);
  });
}

// the sums of a record laid out by layout combined into those of an atom
SPH_EXLO_PAIR_INLINE void combine_record(const SumLayout &layout, const double *record,
                                         const AtomSums &to)
{
  for_each_field([&](auto f) SPH_EXLO_LAMBDA_INLINE {
    constexpr int F = decltype(f)::value;
    if (layout.offset[F] >= 0) combine_row<F>(to.at[F], record + layout.offset[F]);
  });
}

// the term of one pair in one field, for the side whose other side has the weight w,
// passed component by component to add(k, value). DIM components of a vector and the
// DIM x DIM block of a 3x3 matrix (row-major), so that rz sums in the meridian plane.
template <int FIELD, int DIM, class Add>
SPH_EXLO_PAIR_INLINE void pair_term(double w, const PairRates &r, const double *del, Add &&add)
{
  if constexpr (FIELD == SUM_FORCE) {
    for (int k = 0; k < DIM; k++) add(k, w * r.acc[k]);
  } else if constexpr (FIELD == SUM_DRHO) {
    add(0, w * r.vdotg);
  } else if constexpr (FIELD == SUM_DE) {
    add(0, w * r.ework);
  } else if constexpr (FIELD == SUM_COUNT) {
    add(0, 1.0);
  } else if constexpr (FIELD == SUM_MU) {
    add(0, r.compression);
  } else if constexpr (FIELD == SUM_VGRAD) {
    // (v_j - v_i) x grad_i W; for j, grad_j W_ji = -g and v_i - v_j = dv: the same product
    for (int p = 0; p < DIM; p++) {
      const double wv = w * -r.dv[p];
      for (int q = 0; q < DIM; q++) add(3 * p + q, wv * r.g[q]);
    }
  } else if constexpr (FIELD == SUM_XSPH) {
    for (int k = 0; k < DIM; k++) add(k, w * r.wx * -r.dv[k]);
  } else if constexpr (FIELD == SUM_KMAT) {
    // (x_j - x_i) x grad_i W, even in the exchange of i and j like the velocity gradient
    for (int p = 0; p < DIM; p++) {
      const double wd = w * -del[p];
      for (int q = 0; q < DIM; q++) add(3 * p + q, wd * r.g[q]);
    }
  } else if constexpr (FIELD == SUM_HOOP) {
    add(0, w * r.hoop);
  }
}

// what the other side of a pair weighs in the sums of one side
struct SideWeights {
  double mass;        // m
  double gradient;    // weight in the velocity gradient
};

// the terms of pair (i, j) added to the sums of one side for every field the loops of the
// geometry sum with the term set: side i (first = true), or side j, which adds minus the
// term of the odd fields. mm = m_i m_j; on side i the force term is returned in fi.
template <class Geometry, int TERMS>
SPH_EXLO_PAIR_INLINE void add_pair_side(const AtomSums &to, bool first, const SideWeights &other,
                                        double mm, const double *del, const PairRates &r,
                                        double *fi)
{
  for_each_field([&](auto field) SPH_EXLO_LAMBDA_INLINE {
    constexpr int F = decltype(field)::value;
    constexpr SumRow row = SUM_TABLE[F];
    if constexpr (summed(F, Geometry::AXISYMMETRIC, TERMS)) {
      double *s = to.at[F];
      double w = 1.0;
      if constexpr (row.weight == Weight::MASS_PRODUCT) w = mm;
      if constexpr (row.weight == Weight::MASS) w = other.mass;
      if constexpr (row.weight == Weight::GRADIENT) w = other.gradient;
      const bool negate = row.odd && !first;
      pair_term<F, Geometry::DIM>(w, r, del, [&](int k, double value) SPH_EXLO_LAMBDA_INLINE {
        if constexpr (row.combine == Combine::MAX) {
          if (value > s[k]) s[k] = value;
        } else if (negate) {
          s[k] -= value;
        } else {
          s[k] += value;
        }
        if constexpr (F == SUM_FORCE)
          if (first) fi[k] = value;
      });
    }
  });
}

// the sums of atom i over its pairs, held in registers, and what one pair (i, j) adds to
// both atoms: the accumulation of the scalar and of the vector pair loop and of the wall
// mirrors, so that every loop adds the same products in the order it visits the pairs
template <class Geometry, int TERMS> struct PairAccumulator {
  static constexpr SumLayout LAYOUT = sum_layout(Geometry::AXISYMMETRIC, TERMS);
  SideWeights self;    // of i, as it weighs in the sums of j
  double s[LAYOUT.width] = {};
  AtomSums own;

  SPH_EXLO_PAIR_INLINE PairAccumulator(double mass_i, double weight_i, double mu_i) :
      self{mass_i, weight_i}
  {
    s[LAYOUT.offset[SUM_MU]] = mu_i;
    own = record_sums(s, LAYOUT);
  }

  // what the pair with j (mass mj, weight lwj in L_i) adds to i alone: the pairs with
  // the images of a wall, whose image receives nothing. The force on i is returned in fi.
  SPH_EXLO_PAIR_INLINE void add_to_i(double mj, double lwj, const double *del, const PairRates &r,
                                     double *fi)
  {
    add_pair_side<Geometry, TERMS>(own, true, {mj, lwj}, self.mass * mj, del, r, fi);
  }

  // the pair with j; j gets its share only with to_j. The force on i is returned in fi.
  SPH_EXLO_PAIR_INLINE void add(const AtomSums &j, bool to_j, double mj, double lwj,
                                const double *del, const PairRates &r, double *fi)
  {
    const double mm = self.mass * mj;
    add_pair_side<Geometry, TERMS>(own, true, {mj, lwj}, mm, del, r, fi);
    if (to_j) add_pair_side<Geometry, TERMS>(j, false, self, mm, del, r, fi);
  }

  // the sums of i combined with its own
  SPH_EXLO_PAIR_INLINE void finish(const AtomSums &i) const { combine_record(LAYOUT, s, i); }
};

}    // namespace SPHExlo_NS

#endif
