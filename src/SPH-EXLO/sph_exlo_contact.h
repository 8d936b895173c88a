/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: contact between bodies, owned by pair style sph/exlo
------------------------------------------------------------------------- */

#ifndef LMP_SPH_EXLO_CONTACT_H
#define LMP_SPH_EXLO_CONTACT_H

#include "pointers.h"

#include "sph_exlo_interface.h"
#include "sph_exlo_pair_pack.h"

#include <vector>

namespace LAMMPS_NS {

// Hertz contact between particles of different bodies (atom types or molecule IDs),
// and the reordering of the neighbour lists that keeps the SPH sums inside each body
// (sph_exlo_contact.cpp). Created by the contact keyword of the pair style.
class SPHExloContact : protected Pointers {
 public:
  SPHExloContact(class LAMMPS *, class Pair *owner);

  // contact type|molecule [stiffness s] [friction mu] at arg[iarg]; returns the next
  // keyword's index
  int settings(int narg, char **arg, int iarg);
  void init(const SPHExlo_NS::MaterialTable &materials, double h);
  // before every evaluation: the list is reordered if it was rebuilt since the last one
  void prepare(class NeighList *list);
  // per local atom: how many of its neighbours, listed first, belong to its own body
  const int *same_body_counts() const { return same_body_count.data(); }
  // the contact forces; marks atoms near another body as not isolated. With friction,
  // state is the per-atom state (velocity and acceleration of the last step, also of
  // the ghosts) and the friction heat goes into the energy rates denergy
  // On nthreads threads; returns how many ran.
  int compute(class NeighList *list, int nthreads, double *support_count, double **state,
              double *denergy);
  double energy() const { return contact_energy_local; }
  // this rank's share of the heat rate of the friction in the last evaluation
  double heat_rate() const { return friction_heat_local; }
  // the Coulomb coefficient between bodies, 0 = frictionless
  double friction() const { return contact_friction; }
  // per local atom: the bound on the frequency sqrt(k/m_reduced) of the contacts it may
  // reach within a step
  double *frequency() { return contact_omega.data(); }

 private:
  class Pair *pair;    // for the energy and virial tallies
  enum ContactBody { CONTACT_TYPE, CONTACT_MOLECULE };
  int contact_body = CONTACT_TYPE;
  double contact_stiffness = 1.0;    // factor on the stiffness taken from the materials
  double contact_friction = 0.0;     // Coulomb coefficient mu
  double support_sq = 0.0;           // (2h)^2
  std::vector<tagint> body_ids;      // body id of each local and ghost atom
  std::vector<int> same_body_count;
  bigint partition_build = -1;    // neighbor->ncalls of the reordered list
  class NeighList *partition_list = nullptr;
  std::vector<double> contact_omega;     // per local (and ghost) atom, for the time step
  std::vector<double> contact_radius;    // per type: half the particle spacing
  std::vector<double> contact_k;         // per type pair: stiffness prefactor, flattened
  std::vector<double> contact_wmax;      // per type pair: contact frequency at full overlap
  double contact_energy_local = 0.0;
  double friction_heat_local = 0.0;

  void partition_neighbours(class NeighList *list);
  template <class Share>
  void add_friction(int i, int j, const double *del, double r, double fmag, double **state,
                    const Share &to_i, const Share &to_j, bool share_j) const;
  // per thread: the shares of the neighbours j (pair_sph_exlo_scatter.h)
  SPHExlo_NS::PairAccumulators records;
  // per local and ghost atom: its share of the contact energy and of the friction heat
  std::vector<double> energy_share, heat_share;
};

}    // namespace LAMMPS_NS

#endif
