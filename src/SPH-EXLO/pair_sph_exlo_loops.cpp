/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// The pair loops of pair style sph/exlo: the choice of the loop specialised on the
// kernel, the terms and the viscosity model; the vector loop over packed records and
// blocks of neighbours on the threads of the rank (sph_exlo_pair_pack.h,
// sph_exlo_pair_block.h); the scalar reference loop; and the pairs of wall mirrors. The
// set-up of an evaluation and what follows the loops are in pair_sph_exlo.cpp.

#include "pair_sph_exlo.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"

#include "sph_exlo_pair_block.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_pair_pack.h"
#include "sph_exlo_pair_sums.h"
#include "sph_exlo_state.h"
#include "sph_exlo_tensor.h"

#include <iterator>
#include <utility>
#include <variant>
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

/* ----------------------------------------------------------------------
   the pair sums of one evaluation, through the loop specialised on the kernel
   and the term set of the run
------------------------------------------------------------------------- */

void PairSPHExlo::evaluate_pairs(int flags)
{
  with_kernel_type(kern.type, [&](auto k) {
    dispatch_pairs<decltype(k)::value>(flags);
  });
}

// f(integral_constant<I>) for I = 0, 1, ... until one returns true
template <class F, int... I> static bool any_index(F &&f, std::integer_sequence<int, I...>)
{
  return (f(std::integral_constant<int, I>()) || ...);
}

template <KernelType K> void PairSPHExlo::dispatch_pairs(int flags)
{
  auto run = [&](auto index) {
    constexpr int T = TERM_SETS.set[decltype(index)::value];
    if (flags != T) return false;
    std::visit(
        [&](const auto &visc) {
          real_pairs<K, T>(visc);
          if (!walls.empty()) mirror_pairs<K, T>(visc.wall());
        },
        viscosity);
    return true;
  };
  // every term set term_flags() gives is in TERM_SETS (sph_exlo_pair_interaction.h)
  const bool done = any_index(run, std::make_integer_sequence<int, TERM_SETS.count>());
  if (!done) error->all(FLERR, "pair_style sph/exlo: no pair loop for the term set {}", flags);
}

/* ----------------------------------------------------------------------
   one side of an interaction: a real or LAMMPS ghost atom as it is now
------------------------------------------------------------------------- */

template <bool SPLIT> PairSide PairSPHExlo::side(int i) const
{
  // the bracket split into deviator and pressure (average and pairwise forms), or the
  // per-atom sigma/rho^2 of the symmetric form
  const double *K = (correction == CORRECT_CONSERVATIVE) ? kmat[i] : nullptr;
  if constexpr (SPLIT)
    return {atom->x[i],
            atom->v[i],
            density[i],
            csound[i],
            &state[i][State::S],
            pressure[i],
            art_stress ? art_stress[i] : nullptr,
            &state[i][State::VGRAD],
            K};
  else
    return {atom->x[i],
            atom->v[i],
            density[i],
            csound[i],
            sigma_rho2[i],
            p_rho2[i],
            art_stress ? art_stress[i] : nullptr,
            &state[i][State::VGRAD],
            K};
}

/* ----------------------------------------------------------------------
   the threads of the vector pair loop: those of the rank (comm->nthreads, set
   by package omp or OMP_NUM_THREADS)
------------------------------------------------------------------------- */

int PairSPHExlo::loop_threads() const
{
#if defined(_OPENMP)
  return comm->nthreads > 1 ? comm->nthreads : 1;
#else
  return 1;
#endif
}

// a tally of the virial or of per-atom quantities pair by pair (newton off, per-atom
// virial): the scalar loop does it, which gives the same sums
bool PairSPHExlo::per_pair_tally() const
{
  return vflag_global || vflag_atom || cvflag_atom || eflag_atom;
}

/* ----------------------------------------------------------------------
   the pairs of real (owned and LAMMPS ghost) atoms, specialised on the kernel
   and on the terms switched on. The vector loop packs the atoms, then each
   thread takes a contiguous range of the neighbour list and sums into its own
   records, which are reduced into the arrays of the pair style.
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExlo::real_pairs(const Viscosity &visc)
{
  using T = TermSet<TERMS>;
  // the corrected kernel gradient has no vector loop (yet): its records would need K
  if constexpr (T::KGRAD) {
    scalar_pairs<K, TERMS>(visc);
  } else {
    if (!vector_loop || per_pair_tally()) {
      scalar_pairs<K, TERMS>(visc);
      return;
    }
    const int inum = list->inum;
    const int nall = atom->nlocal + atom->nghost;
    const int nthreads = loop_threads();
    loops_run[1] += 1.0;
    last_loop_threads = nthreads;
    using P = PackedRecord<Viscosity::NEEDS_GRADIENT, T::ART>;
    record_layout = sum_layout(false, TERMS);
    pair_pack.reserve(atom->nmax, P::WIDTH);
    accumulators.reserve(nthreads, atom->nmax, record_layout.width);
    if (static_cast<int>(blocks.size()) < nthreads) blocks.resize(nthreads);

    // thread t of n takes the part [t/n, (t+1)/n) of a range
    auto part = [nthreads](int count, int t) {
      return static_cast<int>(static_cast<long>(count) * t / nthreads);
    };
    auto run = [&](int t) {
      pack_atoms<TERMS, Viscosity::NEEDS_GRADIENT>(part(nall, t), part(nall, t + 1));
      accumulators.of(t).zero(nall);
    };
    auto sum = [&](int t) {
      vector_pairs<K, TERMS>(visc, part(inum, t), part(inum, t + 1), accumulators.of(t), blocks[t]);
    };
    if (nthreads == 1) {
      run(0);
      sum(0);
      reduce_sums(1, 0, nall);
      return;
    }
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
    {
      const int t = omp_get_thread_num();
      run(t);
#pragma omp barrier
      sum(t);
#pragma omp barrier
      reduce_sums(nthreads, part(nall, t), part(nall, t + 1));
    }
#endif
  }
}

/* ----------------------------------------------------------------------
   the records of atoms [first, last) as the pair loop reads them: the bracket
   as side() gives it (the deviator and p in the average form, sigma/rho^2 and
   p/rho^2 in the symmetric form)
------------------------------------------------------------------------- */

template <int TERMS, bool GRADIENT> void PairSPHExlo::pack_atoms(int first, int last)
{
  using T = TermSet<TERMS>;
  using P = PackedRecord<GRADIENT, T::ART>;
  double **v = atom->v;
  const int *type = atom->type;
  for (int i = first; i < last; i++) {
    double *rec = pair_pack.row(i);
    for (int k = 0; k < 3; k++) rec[P::V + k] = v[i][k];
    rec[P::D] = density[i];
    rec[P::C] = csound[i];
    rec[P::PR] = T::AVERAGE ? pressure[i] : p_rho2[i];
    rec[P::MASS] = atom->rmass ? atom->rmass[i] : atom->mass[type[i]];
    const double *A = T::AVERAGE ? &state[i][State::S] : sigma_rho2[i];
    for (int k = 0; k < 6; k++) rec[P::A + k] = A[k];
    if constexpr (GRADIENT)
      for (int k = 0; k < 9; k++) rec[P::L + k] = state[i][State::VGRAD + k];
    if constexpr (T::ART)
      for (int k = 0; k < 6; k++) rec[P::R + k] = art_stress[i][k];
  }
}

/* ----------------------------------------------------------------------
   the neighbours of i within the support among the list entries [first, last)
   (at most one block), from their records, into the columns of a block
------------------------------------------------------------------------- */

template <int TERMS, class Record>
void PairSPHExlo::gather_neighbours(int i, const int *jlist, int first, int last, double cutoff_sq,
                                    NeighbourBlock &block, const RecordArray &sums) const
{
  using T = TermSet<TERMS>;
  const double *x = atom->x[0];    // the rows of atom->x are contiguous
  const int *type = atom->type;
  const int ntp1 = atom->ntypes + 1;
  const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
  // the neighbours within the support, without a jump: every entry is written at the
  // next free place, which advances only for one within the support (the entries in
  // the skin come in no order a jump could be predicted on)
  double *dx = block.column(IN_DX), *dy = block.column(IN_DY), *dz = block.column(IN_DZ);
  double *rsqs = block.column(IN_RSQ);
  int *atoms = block.atom;
  int n = 0;
  for (int jj = first; jj < last; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double *xj = x + 3 * static_cast<size_t>(j);
    const double delx = xi - xj[0], dely = yi - xj[1], delz = zi - xj[2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    atoms[n] = j;
    dx[n] = delx;
    dy[n] = dely;
    dz[n] = delz;
    rsqs[n] = rsq;
    n += rsq < cutoff_sq ? 1 : 0;
  }
  block.n = n;
  // the pair equations read the records of the neighbours, then their sums are added
  // to: ask for the cache lines now, so that their loads overlap
  for (int k = 0; k < n; k++) {
    pair_pack.prefetch(atoms[k], false);
    sums.prefetch(atoms[k], true);
  }
  if constexpr (T::ART) {
    double *art = block.column(IN_ART);
    for (int k = 0; k < n; k++) art[k] = inv_w_spacing[type[i] * ntp1 + type[atoms[k]]];
  }
}

/* ----------------------------------------------------------------------
   the vector loop over the neighbour-list entries [first, last): the pairs of
   each i are evaluated together, a block at a time, then i accumulates in
   registers and the neighbours in the records sums, in the order of the
   neighbour list and with the same arithmetic as the scalar loop
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExlo::vector_pairs(const Viscosity &visc, int first, int last, RecordArray &sums,
                               NeighbourBlock &block)
{
  using T = TermSet<TERMS>;
  using P = PackedRecord<Viscosity::NEEDS_GRADIENT, T::ART>;
  using Sums = PairAccumulator<Cartesian, TERMS>;
  constexpr int N = NeighbourBlock::SIZE;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cutoff_sq = 4.0 * kern.h * kern.h;
  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);
  (void) inum;

  for (int ii = first; ii < last; ii++) {
    const int i = ilist[ii];
    const double *rec = pair_pack.row(i);
    const PairSide a{atom->x[i], rec + P::V, rec[P::D],  rec[P::C],
                     rec + P::A, rec[P::PR], rec + P::R, rec + P::L};
    const double mi = rec[P::MASS];
    double *si = sums.row(i);
    Sums acc(mi, T::AVERAGE ? mi / rec[P::D] : mi, si[Sums::LAYOUT.offset[SUM_MU]]);

    const int *jlist = firstneigh[i];
    const int jnum = same_body ? same_body[i] : numneigh[i];    // other bodies: contact only
    for (int chunk = 0; chunk < jnum; chunk += N) {
      gather_neighbours<TERMS, P>(i, jlist, chunk, chunk + N < jnum ? chunk + N : jnum, cutoff_sq,
                                  block, sums);
      block_interactions<TERMS, Viscosity, K>(kern, visc, a, pair_pack.row(0), block, art_power);

      const double *out = block.column(0);
      for (int k = 0; k < block.n; k++) {
        const double *col = out + k;    // column c of this neighbour is col[c * N]
        const int j = block.atom[k];
        PairRates r;
        for (int m = 0; m < 3; m++) {
          r.acc[m] = col[(OUT_ACC + m) * N];
          r.g[m] = col[(OUT_G + m) * N];
          r.dv[m] = col[(OUT_DV + m) * N];
        }
        r.vdotg = col[OUT_VDOTG * N];
        r.ework = col[OUT_EWORK * N];
        r.compression = col[OUT_COMPRESSION * N];
        r.wx = T::XSPH ? col[OUT_WX * N] : 0.0;
        const double del[3] = {col[IN_DX * N], col[IN_DY * N], col[IN_DZ * N]};
        const double *recj = pair_pack.row(j);
        const double mj = recj[P::MASS];
        double fi[3];
        acc.add(record_sums(sums.row(j), Sums::LAYOUT), newton_pair || j < nlocal, mj,
                T::AVERAGE ? mj / recj[P::D] : mj, del, r, fi);
      }
    }
    acc.finish(record_sums(si, Sums::LAYOUT));
  }
}

/* ----------------------------------------------------------------------
   the records of all threads added into the arrays of the pair style, for the
   atoms [first, last); the compression by its maximum
------------------------------------------------------------------------- */

void PairSPHExlo::reduce_sums(int nthreads, int first, int last)
{
  // the summed fields of the records, then atom by atom: each record is read once (a
  // pass per field would read its cache lines once per field)
  struct Part {
    double *storage;
    int offset, width;
    bool max;
  };
  Part parts[SUM_FIELDS];
  int nparts = 0;
  for (int f = 0; f < SUM_FIELDS; f++)
    if (record_layout.offset[f] >= 0)
      parts[nparts++] = {sum_storage[f], record_layout.offset[f], SUM_TABLE[f].width,
                         SUM_TABLE[f].combine == Combine::MAX};
  for (int t = 0; t < nthreads; t++) {
    const RecordArray &sums = accumulators.of(t);
    for (int i = first; i < last; i++) {
      const double *s = sums.row(i);
      for (int p = 0; p < nparts; p++) {
        const Part &part = parts[p];
        double *to = part.storage + static_cast<size_t>(i) * part.width;
        const double *from = s + part.offset;
        if (part.max) {
          for (int k = 0; k < part.width; k++)
            if (from[k] > to[k]) to[k] = from[k];
        } else {
          for (int k = 0; k < part.width; k++) to[k] += from[k];
        }
      }
    }
  }
}

/* ----------------------------------------------------------------------
   the scalar reference loop, on one thread: i accumulates in registers, j in
   the arrays of the pair style; also the loop that tallies per pair
------------------------------------------------------------------------- */

template <KernelType K, int TERMS, class Viscosity>
void PairSPHExlo::scalar_pairs(const Viscosity &visc)
{
  using T = TermSet<TERMS>;
  loops_run[0] += 1.0;    // the evaluations of this loop, for the tests of the loops
  double **x = atom->x;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int ntp1 = atom->ntypes + 1;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cutoff_sq = 4.0 * kern.h * kern.h;

  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const PairSide a = side<T::AVERAGE>(i);
    const double mi = rmass ? rmass[i] : mass[type[i]];
    PairAccumulator<Cartesian, TERMS> acc(mi, T::AVERAGE ? mi / density[i] : mi, mu_max[i]);

    for_body_neighbours(i, firstneigh, numneigh, [&](int j) SPH_EXLO_LAMBDA_INLINE {
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      if (rsq >= cutoff_sq) return;

      PairRates r;
      const double art = T::ART ? inv_w_spacing[type[i] * ntp1 + type[j]] : 0.0;
      pair_interaction<Cartesian, TERMS, Viscosity, K>(kern, visc, a, side<T::AVERAGE>(j), del, rsq,
                                                       1.0, art, art_power, r);
      const double mj = rmass ? rmass[j] : mass[type[j]];
      double fi[3];
      acc.add(own_sums(j), newton_pair || j < nlocal, mj, T::AVERAGE ? mj / density[j] : mj, del, r,
              fi);
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fi[0], fi[1], fi[2], del[0], del[1],
                     del[2]);
    });
    acc.finish(own_sums(i));
  }
}

/* ----------------------------------------------------------------------
   rigid walls of reflected ghost particles: every particle within the kernel
   support of a wall plane has a mirror image across it with the same mass,
   density, energy and pressure, the reflected deviatoric stress and the
   reflected velocity. Mirrors act on real particles through the same pair
   equations and are never integrated. A mirror of j is within reach of i only
   if j itself is (|x_i - R x_j| >= |x_i - x_j| for i, j on the same side), so
   the neighbour list supplies every pair; the self-image of i comes on top.
------------------------------------------------------------------------- */

template <KernelType K, int TERMS_REAL, class Viscosity>
void PairSPHExlo::mirror_pairs(const Viscosity &visc)
{
  // the mirror's deviator is reflected per pair: the symmetric bracket is formed per
  // pair too, from the deviator and pressure of each side
  constexpr int TERMS = (TERMS_REAL & TERM_AVERAGE) ? TERMS_REAL : (TERMS_REAL | TERM_PAIRWISE);
  using T = TermSet<TERMS>;
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int ntp1 = atom->ntypes + 1;
  const double support = kern.support();
  const double cutoff_sq = support * support;

  for (std::size_t w = 0; w < walls.size(); w++) {
    const MirrorPlane &wall = walls[w];
    const std::vector<char> &held = wall_holds[w];
    // the pairs (i, image of j) in the order of the serial loop over the half list,
    // then grouped by i with that order kept: each thread takes whole atoms i and adds
    // their terms in the same order as one thread, so the sums do not depend on the
    // number of threads
    image_pairs_in_order(wall, held, mirror_order);
    const int npairs = static_cast<int>(mirror_order.size());
    const int nall = atom->nlocal + atom->nghost;
    mirror_first.assign(nall + 1, 0);
    for (const auto &pair : mirror_order) mirror_first[pair.i + 1]++;
    for (int k = 0; k < nall; k++) mirror_first[k + 1] += mirror_first[k];
    mirror_slot.resize(npairs);
    {
      std::vector<int> next(mirror_first.begin(), mirror_first.end() - 1);
      for (int n = 0; n < npairs; n++) mirror_slot[next[mirror_order[n].i]++] = n;
    }
    // the force of each pair on the wall, summed after the threads in the serial order
    mirror_force.assign(3 * static_cast<std::size_t>(npairs), 0.0);

    // the image of particle j, as seen by particle i (formed: the wall holds both)
    auto interact = [&](int i, int j, double *fwall) {
      double xm[3];
      wall.mirror_position(x[j], xm);
      const double del[3] = {x[i][0] - xm[0], x[i][1] - xm[1], x[i][2] - xm[2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      if (rsq >= cutoff_sq) return;
      double vm[3], Am[6], Rm[6], Lm[9];
      PairSide b = side<true>(j);
      wall.mirror_velocity(v[j], vm);
      wall.mirror_stress(b.A, Am);
      if (b.R) wall.mirror_stress(b.R, Rm);
      if (Viscosity::NEEDS_GRADIENT) wall.mirror_gradient(b.L, Lm);
      double Km[9];
      if (b.K) wall.mirror_correction(b.K, Km);
      b.K = b.K ? Km : nullptr;
      b.x = xm;
      b.v = vm;
      b.A = Am;
      b.R = b.R ? Rm : nullptr;
      b.L = Lm;
      PairRates r;
      const double art = art_epsilon > 0.0 ? inv_w_spacing[type[i] * ntp1 + type[j]] : 0.0;
      pair_interaction<Cartesian, TERMS, Viscosity, K>(kern, visc, side<true>(i), b, del, rsq, 1.0,
                                                       art, art_power, r);
      // the accumulation of the real pairs, the image's share left out
      const double mj = mass_of(j);
      PairAccumulator<Cartesian, TERMS> acc(mass_of(i), 0.0, mu_max[i]);
      acc.add_to_i(mj, T::AVERAGE ? mj / density[j] : mj, del, r, fwall);
      acc.finish(own_sums(i));
      if (wall.normal_force) wall.normal_force[i] += wall.side * fwall[wall.axis];
    };
    // (the pairs gather in the layers next to the wall: split by their number)
    atom_loops.for_each_balanced(nall, mirror_first.data(), [&](int i) {
      for (int k = mirror_first[i]; k < mirror_first[i + 1]; k++) {
        const int n = mirror_slot[k];
        interact(i, mirror_order[n].j, &mirror_force[3 * static_cast<std::size_t>(n)]);
      }
    });
    // the reaction on the wall, pair by pair in the serial order (MirrorPlane::tally)
    for (int n = 0; n < npairs; n++)
      for (int d = 0; d < 3; d++)
        wall.force[d] -= mirror_force[3 * static_cast<std::size_t>(n) + d];
  }
}
