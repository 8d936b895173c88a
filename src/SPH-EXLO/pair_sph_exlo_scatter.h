/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the pairs of the half neighbour list with a share for both atoms,
   on the threads of the rank
------------------------------------------------------------------------- */

// A loop over the half list adds to atom i and to its neighbour j. One thread adds both
// in place, in the order of the list. With threads, each takes a contiguous part of the
// list and adds the shares of its atoms i in place (each i is in the part of one thread)
// and those of their neighbours j into records of its own, which are then added in place
// atom by atom, thread by thread: the order of the sums then depends on the number of
// threads, as in the vector pair loop. The rows of an atom are either one per-atom array
// of a given width (ScatterRows: density summation, moment matrices) or the summed
// fields of the table (ScatterSums, sph_exlo_pair_sums.h: the rz pairs).

#ifndef PAIR_SPH_EXLO_SCATTER_H
#define PAIR_SPH_EXLO_SCATTER_H

#include "pair_sph_exlo.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"

#include <utility>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace LAMMPS_NS {

// the rows of a per-atom array of width doubles
struct ScatterRows {
  double *target;
  int width;
  int record_width() const { return width; }
  double *own(int i) const { return target + static_cast<size_t>(i) * width; }
  double *in_record(double *row) const { return row; }
  void add_record(int i, const double *row) const
  {
    double *to = own(i);
    for (int c = 0; c < width; c++) to[c] += row[c];
  }
};

// the summed fields of an atom, laid out in records by layout
struct ScatterSums {
  const PairSPHExlo *pair;
  SPHExlo_NS::SumLayout layout;
  int record_width() const { return layout.width; }
  SPHExlo_NS::AtomSums own(int i) const { return pair->own_sums(i); }
  SPHExlo_NS::AtomSums in_record(double *row) const { return SPHExlo_NS::record_sums(row, layout); }
  void add_record(int i, const double *row) const
  {
    SPHExlo_NS::combine_record(layout, row, own(i));
  }
};

// The pairs of the half list, entries [range(i).first, range(i).second) of every atom i,
// with start_atom(i, to_i) before the neighbours of i and visit(i, j, to_i, to_j, share_j)
// for each; share_j is false where j takes no share (a ghost with newton off). On nthreads
// threads (records: one record array per thread); returns how many ran.
template <class Rows, class Range, class StartAtom, class Visit>
int scatter_half_list(const Atom *atom, int newton_pair, NeighList *list, int nthreads,
                      SPHExlo_NS::PairAccumulators &records, const Rows &rows, const Range &range,
                      const StartAtom &start_atom, const Visit &visit)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  int **firstneigh = list->firstneigh;
  // the list entries [first, last), the shares of j into share_of(j)
  auto pairs = [&](int first, int last, const auto &share_of) {
    for (int ii = first; ii < last; ii++) {
      const int i = ilist[ii];
      const auto to_i = rows.own(i);
      start_atom(i, to_i);
      const int *jlist = firstneigh[i];
      const auto [jfirst, jend] = range(i);
      for (int jj = jfirst; jj < jend; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        visit(i, j, to_i, share_of(j), newton_pair || j < nlocal);
      }
    }
  };
  if (nthreads == 1) {
    pairs(0, inum, [&](int j) {
      return rows.own(j);
    });
    return 1;
  }
  int ran = 1;
#if defined(_OPENMP)
  records.reserve(nthreads, atom->nmax, rows.record_width());
  auto part = [nthreads](int count, int t) {
    return static_cast<int>(static_cast<long>(count) * t / nthreads);
  };
  ran = nthreads;
#pragma omp parallel num_threads(nthreads)
  {
    const int t = omp_get_thread_num();
#pragma omp single nowait
    ran = omp_get_num_threads();
    SPHExlo_NS::RecordArray &own = records.of(t);
    own.zero(nall);
    pairs(part(inum, t), part(inum, t + 1), [&](int j) {
      return rows.in_record(own.row(j));
    });
#pragma omp barrier
    for (int k = part(nall, t); k < part(nall, t + 1); k++)
      for (int s = 0; s < nthreads; s++) rows.add_record(k, records.of(s).row(k));
  }
#endif
  return ran;
}

// the pairs of i with the neighbours of its own body (all of them without contact);
// threaded = false keeps one thread (a loop that tallies per pair)
template <class Rows, class StartAtom, class Visit>
void PairSPHExlo::scatter_pairs(const Rows &rows, bool threaded, const StartAtom &start_atom,
                                const Visit &visit)
{
  const int *numneigh = list->numneigh;
  auto range = [this, numneigh](int i) {
    return std::pair<int, int>(0, body_neighbours(i, numneigh));
  };
  const int ran = scatter_half_list(atom, force->newton_pair, list, threaded ? loop_threads() : 1,
                                    scatter_records, rows, range, start_atom, visit);
  atom_loops.note_threads(ran);
}

}    // namespace LAMMPS_NS

#endif
