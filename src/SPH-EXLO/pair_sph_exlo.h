/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/exlo,PairSPHExlo);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_EXLO_H
#define LMP_PAIR_SPH_EXLO_H

#include "pair.h"

#include "sph_exlo_interface.h"
#include "sph_exlo_kernel.h"
#include "sph_exlo_mirror.h"
#include "sph_exlo_pair_block.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_pair_pack.h"
#include "sph_exlo_pair_sums.h"
#include "sph_exlo_threads.h"
#include "sph_exlo_viscosity.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class SPHExloContact;
struct ScatterSums;    // pair_sph_exlo_scatter.h

// The SPH sums of solid mechanics over a half neighbour list. The per-atom state is
// owned by fix sph/exlo (read here through its per-atom array, never written); the
// rates of each evaluation go into a ParticleRates that the fix reads through extract().
class PairSPHExlo : public Pair {
 public:
  PairSPHExlo(class LAMMPS *);
  ~PairSPHExlo() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

 protected:
  enum MomentumForm { SYMMETRIC, AVERAGE };

  SPHExlo_NS::Kernel kern;
  double h_input;    // smoothing length as given, the kernel is set up in init_style
  SPHExlo_NS::KernelType kernel_type;
  SPHExlo_NS::ViscosityType viscosity_type;
  double alpha, beta, eta2;        // viscosity coefficients, eta2 = (eta h)^2 / h^2
  bool viscous_tension = false;    // the limited viscosity also on separating pairs
  SPHExlo_NS::ViscosityModel viscosity;
  int ghost_gradient = 0;         // 1: the viscosity reads the velocity gradient of ghost atoms
  int ghost_acceleration = 0;     // 1: contact friction reads the acceleration of ghost atoms
  double stable_courant = 1.0;    // largest stable cfl of the viscosity model
  // which pair loop ran, for the tests (extract sph/exlo:vector_loops, :scalar_loops,
  // :loop_threads): evaluations of the real pairs by each loop (the scalar one runs on one
  // thread), threads of the last evaluation by the vector loop
  double loops_run[2] = {0.0, 0.0};
  double last_loop_threads = 0.0;
  int axisymmetric = 0;    // 1: the particles are rings about the y axis (sph/exlo/rz)
  // the per-atom loops of an evaluation on the threads of the rank (sph_exlo_threads.h)
  SPHExlo_NS::AtomLoops atom_loops;
  double pair_atom_threads = 0.0;
  int momentum_form;
  double art_epsilon;                   // Monaghan artificial stress factor, 0 = off
  int art_power;                        // exponent n of W(r)/W(dp)
  std::vector<double> inv_w_spacing;    // 1/W(dp) per type pair, flattened

  std::string material_file;
  SPHExlo_NS::MaterialTable materials;
  SPHExlo_NS::ParticleRates rates;
  const SPHExlo_NS::Material &material(int itype) const { return materials.of_type(itype); }

  class Fix *fix_state;    // fix sph/exlo: the owner of the per-atom state
  double **state;          // its per-atom array, refreshed before every evaluation

  // transient per-atom work arrays, recomputed by every compute()
  int nmax;
  double *density, *pressure, *csound;    // as seen by this evaluation
  double *drho, *denergy, *mu_max, *viscous_signal;
  double **vgrad;         // 9 components of sum m_j (v_j - v_i) x grad W, then L = dv/dx
  double **art_stress;    // Monaghan artificial stress R per atom (if enabled)
  double *p_rho2;         // p / rho^2 per atom (symmetric form)
  double **sigma_rho2;    // sigma / rho^2 per atom, Voigt order (symmetric form)
  double **xsph;          // sum_j m_j/rhobar (v_j - v_i) W_ij per atom
  bool any_strength;      // some material has a deviator: the velocity gradient is needed
  bool xsph_on;
  bool density_summation;    // density from sum_j m_j W_ij instead of continuity
  double *rho_sum;
  enum { STAGE_RATES, STAGE_DENSITY, STAGE_MOMENT };
  int comm_stage;    // what the reverse communication carries
  // Randles-Libersky correction of the velocity gradient: none, of every use of it
  // (stress, density and energy rates), of the stress update alone, or the corrected
  // kernel gradient in every equation, the momentum equation included (conservative)
  enum { CORRECT_NONE = 0, CORRECT_FULL = 1, CORRECT_STRESS = 2, CORRECT_CONSERVATIVE = 3 };
  int correction;
  double **kmat;    // moment matrix sum_j m_j (x_j - x_i) x grad W per atom
  enum { ISOLATED_ERROR, ISOLATED_FREE };
  int isolated_policy;      // what a particle without any neighbour in its support does
  double *support_count;    // interactions within the kernel support per atom
  // the storage of each summed field (sph_exlo_pair_sums.h): rows of its width, nullptr
  // where it has none; bound before every evaluation (atom->f may have moved)
  double *sum_storage[SPHExlo_NS::SUM_FIELDS] = {};
  virtual void bind_sums();
  // the fields the loops of this evaluation sum, for the reverse communication
  SPHExlo_NS::SumLayout evaluation_sums;

  // the pair loop: vector (packed records and blocks of neighbours, on the threads of the
  // rank, comm->nthreads as package omp sets it) or the scalar reference (one thread)
  int vector_loop;
  SPHExlo_NS::SumLayout record_layout;               // of the per-thread sum records
  SPHExlo_NS::RecordArray pair_pack;                 // per atom: what the loop reads
  SPHExlo_NS::PairAccumulators accumulators;         // per thread and atom: what it sums
  std::vector<SPHExlo_NS::NeighbourBlock> blocks;    // one per thread
  int loop_threads() const;
  bool per_pair_tally() const;

  std::unique_ptr<SPHExloContact> contact;    // nullptr without the contact keyword
  const int *same_body;    // with contact: per local atom, neighbours of its own body
  // visit(j) for each neighbour j of i in the pair equations, in the order of the list:
  // with contact those of its own body, which come first (other bodies: contact only)
  template <class Visit>
  SPH_EXLO_PAIR_INLINE void for_body_neighbours(int i, int *const *firstneigh, const int *numneigh,
                                                const Visit &visit) const
  {
    const int *jlist = firstneigh[i];
    const int jnum = body_neighbours(i, numneigh);
    for (int jj = 0; jj < jnum; jj++) visit(jlist[jj] & NEIGHMASK);
  }
  // how many of the first neighbours of i are of its own body
  int body_neighbours(int i, const int *numneigh) const
  {
    return same_body ? same_body[i] : numneigh[i];
  }

  std::vector<SPHExlo_NS::MirrorSource *> mirror_sources;
  std::vector<SPHExlo_NS::MirrorPlane> walls;    // refreshed before every evaluation
  // per local and ghost atom: whether the wall of the current loop holds it
  // (MirrorPlane::holds); a pair with an image is formed when the wall holds both
  // per wall and local or ghost atom: whether the wall holds it (sph_exlo_mirror.h), from
  // the state the fix forwarded; found once per evaluation, so that density summation,
  // the moment matrices and the force loop form the same pairs with images
  std::vector<std::vector<char>> wall_holds;
  // the pairs with the images of a wall in the order of the serial loop, and per atom
  // (first index into mirror_slot) the positions in that order of its own pairs
  struct MirrorPair {
    int i, j;
  };
  std::vector<MirrorPair> mirror_order;
  void image_pairs_in_order(const SPHExlo_NS::MirrorPlane &wall, const std::vector<char> &held,
                            std::vector<MirrorPair> &pairs) const;
  std::vector<int> mirror_first, mirror_slot;
  std::vector<double> mirror_force;
  void find_holds();

  int term_flags() const;
  SPHExlo_NS::TermOptions term_options() const;
  int reverse_size() const;
  double mass_of(int i) const;

  void begin_evaluation();
  void start_sums(int i);    // density, pressure, sound speed and zeroed sums of atom i
  void zero_sums(int i);
  template <bool SPLIT> SPHExlo_NS::PairSide side(int i) const;
  void evaluate_pairs(int flags);    // the loops, in pair_sph_exlo_loops.cpp
  template <SPHExlo_NS::KernelType K> void dispatch_pairs(int flags);
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void real_pairs(const Viscosity &);
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void scalar_pairs(const Viscosity &);
  template <int TERMS, bool GRADIENT> void pack_atoms(int first, int last);
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void vector_pairs(const Viscosity &, int first, int last, SPHExlo_NS::RecordArray &sums,
                    SPHExlo_NS::NeighbourBlock &block);
  template <int TERMS, class Record>
  void gather_neighbours(int i, const int *jlist, int first, int last, double cutoff_sq,
                         SPHExlo_NS::NeighbourBlock &block,
                         const SPHExlo_NS::RecordArray &sums) const;
  void reduce_sums(int nthreads, int first, int last);
  // the sums of atom i in the storage of the pair style
  friend struct ScatterSums;
  SPH_EXLO_PAIR_INLINE SPHExlo_NS::AtomSums own_sums(int i) const
  {
    SPHExlo_NS::AtomSums sums;
    SPHExlo_NS::for_each_field([&](auto f) SPH_EXLO_LAMBDA_INLINE {
      constexpr int F = decltype(f)::value;
      double *storage = sum_storage[F];
      sums.at[F] = storage ? storage + static_cast<size_t>(i) * SPHExlo_NS::SUM_TABLE[F].width
                           : nullptr;
    });
    return sums;
  }
  template <SPHExlo_NS::KernelType K, int TERMS, class Viscosity>
  void mirror_pairs(const Viscosity &);
  double viscous_signal_of(double c, double mu) const;
  void sum_density();
  // the pairs of the half list with a scatter to j, on the threads of the rank
  SPHExlo_NS::PairAccumulators scatter_records;    // per thread and atom: the shares of j
  // (pair_sph_exlo_scatter.h)
  template <class Rows, class StartAtom, class Visit>
  void scatter_pairs(const Rows &rows, bool threaded, const StartAtom &start_atom,
                     const Visit &visit);
  void correction_matrices();
  static double correction_norm(const double *K);
  static constexpr double MAX_CORRECTION = 2.0;    // largest |K|: that of a plane free surface
  bool sums_moment() const { return correction == CORRECT_FULL || correction == CORRECT_STRESS; }
  void finish_rates();
  void finish_corrected(int i, const SPHExlo_NS::Material &mat, const double L[3][3]);
  bool moment_inverse(const double *moment, double scale, double inv[3][3]) const;
  void correct_gradient(const double *moment, double scale, double L[3][3], double &drho_i,
                        double rho_i) const;
  void check_isolated(int i) const;
  void check_positions();
  void require_coherent_units() const;
  std::vector<double> nearest;    // per atom: distance to the nearest neighbour at set-up
  bool positions_checked = false;
  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  void read_materials(const std::string &file, const std::vector<std::string> &names);
  void broadcast(std::string &text) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
