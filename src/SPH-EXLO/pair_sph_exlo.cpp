/* ----------------------------------------------------------------------
   SPH-EXLO: solid-mechanics SPH for extreme deformation, a LAMMPS plugin package.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

// Pair style sph/exlo: one pass over a half neighbour list evaluates
//   continuity  drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
//   momentum    dv_i/dt   = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
//   energy      de_i/dt   = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij
//                           + S_i : edot_i / rho_i
//   velocity gradient L_i = 1/rho_i sum_j m_j (v_j - v_i) x grad_i W_ij
// through pair_interaction() (sph_exlo_pair_interaction.h). The weights of L match those
// of the momentum equation, so that the work of the deviatoric stress on the velocity is
// exactly the deviatoric part of de/dt and total energy is conserved by the spatial
// discretisation (Monaghan 2005, Rep. Prog. Phys. 68, 1703; Libersky et al. 1993,
// J. Comput. Phys. 109, 67). The stress itself, its rate and the EOS are updated by
// fix sph/exlo (sph_exlo_stress_update.h).

#include "pair_sph_exlo.h"
#include "pair_sph_exlo_scatter.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "sph_exlo_args.h"
#include "sph_exlo_contact.h"
#include "sph_exlo_pair_interaction.h"
#include "sph_exlo_params.h"
#include "sph_exlo_state.h"
#include "sph_exlo_stress_update.h"
#include "sph_exlo_tensor.h"
#include "sph_exlo_timestep.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <utility>
#include <variant>

using namespace LAMMPS_NS;
using namespace SPHExlo_NS;

static const char cite_sphexlo[] =
    "SPH-EXLO package: solid-mechanics SPH for extreme deformation in LAMMPS\n\n"
    "@TechReport{LeeCho2011,\n"
    " author = {M. Lee and Y. Cho},\n"
    " title = {Integration of 3-Dim {SPH} Scheme into the {ExLO} Code},\n"
    " institution = {Sejong University},\n"
    " year = 2011,\n"
    " note = {In Korean, with an English abstract}\n"
    "}\n\n"
    "@Article{Libersky1993,\n"
    " author = {L. D. Libersky and A. G. Petschek and T. C. Carney and J. R. Hipp and "
    "F. A. Allahdadi},\n"
    " title = {High Strain {L}agrangian Hydrodynamics: A Three-Dimensional {SPH} Code for "
    "Dynamic Material Response},\n"
    " journal = {J. Comput. Phys.},\n"
    " year = 1993,\n"
    " volume = 109,\n"
    " pages = {67--75}\n"
    "}\n\n";

/* ---------------------------------------------------------------------- */

PairSPHExlo::PairSPHExlo(LAMMPS *lmp) :
    Pair(lmp), h_input(0.0), kernel_type(KernelType::CUBIC_SPLINE),
    viscosity_type(ViscosityType::MONAGHAN), alpha(1.0), beta(1.0), eta2(0.01),
    momentum_form(SYMMETRIC), art_epsilon(0.0), art_power(4), fix_state(nullptr), state(nullptr),
    nmax(0), density(nullptr), pressure(nullptr), csound(nullptr), drho(nullptr), denergy(nullptr),
    mu_max(nullptr), viscous_signal(nullptr), vgrad(nullptr), art_stress(nullptr), p_rho2(nullptr),
    sigma_rho2(nullptr), xsph(nullptr), any_strength(true), xsph_on(false),
    density_summation(false), rho_sum(nullptr), comm_stage(STAGE_RATES), correction(0),
    kmat(nullptr), isolated_policy(ISOLATED_ERROR), support_count(nullptr), vector_loop(1),
    same_body(nullptr)
{
  single_enable = 0;
  restartinfo = 0;    // like other file-based styles: re-issue pair_style/pair_coeff
  one_coeff = 1;
  manybody_flag = 1;
  comm_forward = 9;                      // the summed density, or the gradient correction K
  comm_reverse = max_reverse_width();    // the summed fields (sph_exlo_pair_sums.h)
  if (lmp->citeme) lmp->citeme->add(cite_sphexlo);
}

/* ---------------------------------------------------------------------- */

PairSPHExlo::~PairSPHExlo()
{
  if (copymode) return;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  destroy_work_arrays();
}

void PairSPHExlo::destroy_work_arrays()
{
  memory->destroy(density);
  memory->destroy(pressure);
  memory->destroy(csound);
  memory->destroy(drho);
  memory->destroy(denergy);
  memory->destroy(mu_max);
  memory->destroy(viscous_signal);
  memory->destroy(vgrad);
  memory->destroy(art_stress);
  memory->destroy(p_rho2);
  memory->destroy(sigma_rho2);
  memory->destroy(xsph);
  memory->destroy(rho_sum);
  memory->destroy(kmat);
  memory->destroy(support_count);
}

/* ---------------------------------------------------------------------- */

void PairSPHExlo::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   The SPH equations are written without conversion factors: a = f / m, a pressure
   is a force per area, a density a mass per volume, and 1/2 m v^2 an energy. That
   holds in the coherent unit styles (si, cgs, micro, nano, lj), where LAMMPS's
   ftm2v, mvv2e and nktv2p are 1. In metal, real and electron it does not (metal:
   mass in g/mol, pressure in bar, energy in eV), and a run would take a sound speed
   of 370 A/ps for 51.7: refuse them rather than convert half of the equations.
------------------------------------------------------------------------- */

void PairSPHExlo::require_coherent_units() const
{
  if (force->ftm2v == 1.0 && force->mvv2e == 1.0 && force->nktv2p == 1.0) return;
  error->all(FLERR,
             "pair_style {}: units {} is not supported: its mass, force, energy and pressure "
             "units are not coherent (ftm2v {:.6g}, mvv2e {:.6g}, nktv2p {:.6g}), and the SPH "
             "equations carry no conversion factors; use units si, cgs, micro or nano (with a "
             "material file written in those units)",
             force->pair_style ? force->pair_style : "sph/exlo", update->unit_style, force->ftm2v,
             force->mvv2e, force->nktv2p);
}

/* ----------------------------------------------------------------------
   pair_style sph/exlo h keyword value ...
------------------------------------------------------------------------- */

void PairSPHExlo::settings(int narg, char **arg)
{
  const std::string cmd = "pair_style sph/exlo";
  if (narg < 1) utils::missing_cmd_args(FLERR, "pair_style sph/exlo", error);
  require_coherent_units();
  h_input = numeric_arg(error, "pair_style sph/exlo", "h", arg[0]);
  if (!(h_input > 0.0))
    error->all(FLERR, "pair_style sph/exlo: smoothing length h must be > 0, got {}", arg[0]);

  // defaults (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, 543, with beta = alpha
  // as often used for solids, e.g. Libersky et al. 1993)
  kernel_type = KernelType::CUBIC_SPLINE;
  alpha = 1.0;
  beta = 1.0;
  eta2 = 0.01;
  viscous_tension = false;
  momentum_form = SYMMETRIC;
  art_epsilon = 0.0;
  art_power = 4;
  density_summation = false;
  correction = 0;
  isolated_policy = ISOLATED_ERROR;
  vector_loop = 1;
  // the set of work arrays depends on the options: rebuild them at the next compute
  destroy_work_arrays();
  nmax = 0;
  viscosity_type = ViscosityType::MONAGHAN;
  contact.reset();

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "artificial_stress") {
      // artificial_stress epsilon n
      if (iarg + 2 >= narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/exlo artificial_stress", error);
      art_epsilon = numeric_arg(error, "pair_style sph/exlo", key, arg[iarg + 1]);
      if (!(art_epsilon >= 0.0 && art_epsilon < 1.0))
        error->all(FLERR, "pair_style sph/exlo: artificial_stress epsilon must be in [0,1), got {}",
                   arg[iarg + 1]);
      const double n =
          numeric_arg(error, "pair_style sph/exlo", "artificial_stress n", arg[iarg + 2]);
      if (!(n >= 1.0 && n == static_cast<int>(n)))
        error->all(FLERR,
                   "pair_style sph/exlo: artificial_stress n must be an integer >= 1, got {}",
                   arg[iarg + 2]);
      art_power = static_cast<int>(n);
      iarg += 3;
      continue;
    }
    if (key == "contact") {
      contact = std::make_unique<SPHExloContact>(lmp, this);
      iarg = contact->settings(narg, arg, iarg);
      continue;
    }
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_style sph/exlo " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "kernel") {
      if (!kernel_from_name(value, kernel_type))
        error->all(FLERR,
                   "pair_style sph/exlo: unknown kernel {} (use cubic, wendland2 or wendland4)",
                   value);
    } else if (key == "viscosity") {
      if (!viscosity_from_name(value, viscosity_type))
        error->all(FLERR,
                   "pair_style sph/exlo: unknown viscosity {} (use monaghan, limited or balsara)",
                   value);
    } else if (key == "tension") {
      viscous_tension = utils::logical(FLERR, value, false, lmp) != 0;
    } else if (key == "alpha") {
      alpha = bounded_arg(error, cmd, key, value, 0.0, true);
    } else if (key == "beta") {
      beta = bounded_arg(error, cmd, key, value, 0.0, true);
    } else if (key == "eta") {
      const double eta = bounded_arg(error, cmd, key, value, 0.0, false);
      eta2 = eta * eta;
    } else if (key == "density") {
      density_summation = choice_arg(error, cmd, key, value, {"continuity", "summation"}) == 1;
    } else if (key == "isolated") {
      isolated_policy = choice_arg(error, cmd, key, value, {"error", "free"}) == 0 ? ISOLATED_ERROR
                                                                                   : ISOLATED_FREE;
    } else if (key == "correction") {
      // yes is the earlier name of full
      if (value == "yes")
        correction = CORRECT_FULL;
      else
        correction = choice_arg(error, cmd, key, value, {"no", "full", "stress", "conservative"});
    } else if (key == "loop") {
      vector_loop = choice_arg(error, cmd, key, value, {"scalar", "vector"});
    } else if (key == "momentum") {
      momentum_form = choice_arg(error, cmd, key, value, {"symmetric", "average"}) == 0 ? SYMMETRIC
                                                                                        : AVERAGE;
    } else {
      error->all(FLERR, "pair_style sph/exlo: unknown keyword {}", key);
    }
    iarg += 2;
  }
  if (correction == CORRECT_CONSERVATIVE && density_summation)
    error->all(FLERR, "pair_style sph/exlo: correction conservative needs density continuity");
  if (!term_options_allowed(term_options()))
    error->all(FLERR, "pair_style sph/exlo: correction {} needs momentum symmetric",
               correction == CORRECT_FULL
                   ? "full"
                   : (correction == CORRECT_STRESS ? "stress" : "conservative"));
}

/* ----------------------------------------------------------------------
   pair_coeff * * file.sphexlo name_1 ... name_ntypes
------------------------------------------------------------------------- */

void PairSPHExlo::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "pair_coeff sph/exlo: expected * * file and one material name per atom type "
               "({} types), got {} arguments",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "pair_coeff sph/exlo: the first two arguments must be * *");

  std::vector<std::string> names;
  for (int i = 3; i < narg; i++) names.emplace_back(arg[i]);
  read_materials(arg[2], names);

  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) setflag[i][j] = 1;
}

/* ---------------------------------------------------------------------- */

void PairSPHExlo::read_materials(const std::string &file, const std::vector<std::string> &names)
{
  // LAMMPS_POTENTIALS is searched too, as for any potential file
  std::string path = utils::get_potential_file_path(file);
  if (path.empty()) path = file;

  // rank 0 reads the file and broadcasts its text (or why it could not be read); every
  // rank parses the same text
  std::string text, failure;
  if (comm->me == 0) {
    try {
      text = read_material_text(path);
    } catch (MaterialError &e) {
      failure = e.what();
    }
  }
  broadcast(failure);
  if (!failure.empty()) error->all(FLERR, "pair_coeff sph/exlo: {}", failure);
  broadcast(text);
  std::vector<Material> all;
  try {
    all = parse_material_text(text, path);
  } catch (MaterialError &e) {
    error->all(FLERR, "pair_coeff sph/exlo: {}", e.what());
  }

  // keep each material used by some type once, in order of first use
  std::vector<int> used_index;
  materials.type2material.assign(names.size() + 1, -1);
  for (std::size_t t = 0; t < names.size(); t++) {
    int found = -1;
    for (std::size_t m = 0; m < all.size(); m++)
      if (all[m].name == names[t]) found = m;
    if (found < 0)
      error->all(FLERR, "pair_coeff sph/exlo: material {} (atom type {}) not found in {}", names[t],
                 t + 1, file);
    if (all[found].units != update->unit_style)
      error->all(FLERR,
                 "pair_coeff sph/exlo: material {} in {} is written in units {}, but the "
                 "simulation uses units {}",
                 names[t], file, all[found].units, update->unit_style);
    int slot = -1;
    for (std::size_t u = 0; u < used_index.size(); u++)
      if (used_index[u] == found) slot = u;
    if (slot < 0) {
      used_index.push_back(found);
      slot = used_index.size() - 1;
    }
    materials.type2material[t + 1] = slot;
  }
  materials.materials.clear();
  for (int idx : used_index) materials.materials.push_back(std::move(all[idx]));
  material_file = file;
  // suspicious but legal values (e.g. a yield stress above the shear modulus)
  for (const auto &mat : materials.materials)
    for (const auto &warning : mat.warnings)
      if (comm->me == 0) error->warning(FLERR, "pair_coeff sph/exlo: {}", warning);
}

// a string from rank 0 to every rank
void PairSPHExlo::broadcast(std::string &text) const
{
  bigint size = text.size();
  MPI_Bcast(&size, 1, MPI_LMP_BIGINT, 0, world);
  text.resize(size);
  if (size > 0) MPI_Bcast(&text[0], static_cast<int>(size), MPI_CHAR, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairSPHExlo::init_style()
{
  auto fixes = modify->get_fix_by_style("^sph/exlo$");
  if (fixes.size() != 1)
    error->all(FLERR, "pair_style {} requires exactly one fix sph/exlo, found {}",
               force->pair_style, fixes.size());
  fix_state = fixes[0];

  // without any deviatoric strength the velocity gradient is never needed
  any_strength = false;
  for (const auto &mat : materials.materials)
    if (mat.strength->has_deviator()) any_strength = true;

  // the walls: every fix that offers mirror planes
  mirror_sources.clear();
  for (auto *ifix : modify->get_fix_list()) {
    int dim = 0;
    auto *source = static_cast<MirrorSource *>(ifix->extract("sph/exlo:mirror_planes", dim));
    if (source) mirror_sources.push_back(source);
  }

  // one wall per face: two would both reflect the same particles
  std::vector<MirrorPlane> planes;
  for (auto *source : mirror_sources) source->append_planes(planes);
  for (std::size_t a = 0; a < planes.size(); a++)
    for (std::size_t b = a + 1; b < planes.size(); b++)
      if (planes[a].axis == planes[b].axis && planes[a].side == planes[b].side)
        error->all(FLERR,
                   "pair_style {}: two walls on face {}{} (at {} and {}, from two fix "
                   "wall/sph/exlo commands); one wall per face",
                   force->pair_style, "xyz"[planes[a].axis], planes[a].side > 0 ? "lo" : "hi",
                   planes[a].position, planes[b].position);

  const int dim = domain->dimension;
  kern = Kernel(kernel_type, dim, h_input);
  viscosity = make_viscosity(viscosity_type, alpha, beta, eta2, h_input, viscous_tension);

  // the artificial stress scales with W(r)/W(dp), dp the initial particle spacing,
  // taken from the per-type mass and the reference density: dp = (m/rho0)^(1/d)
  inv_w_spacing.clear();
  if (art_epsilon > 0.0) {
    if (atom->rmass_flag)
      error->all(FLERR, "pair_style sph/exlo artificial_stress needs per-type masses");
    const int n = atom->ntypes;
    inv_w_spacing.assign((n + 1) * (n + 1), 0.0);
    for (int i = 1; i <= n; i++)
      for (int j = 1; j <= n; j++) {
        const double dpi = reference_spacing(atom->mass[i], material(i).rho0, dim);
        const double dpj = reference_spacing(atom->mass[j], material(j).rho0, dim);
        inv_w_spacing[i * (n + 1) + j] = 1.0 / kern.w(0.5 * (dpi + dpj));
      }
  }
  if (contact) contact->init(materials, h_input);
  neighbor->add_request(this);
}

/* ---------------------------------------------------------------------- */

double PairSPHExlo::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "pair_style sph/exlo: pair_coeff is not set");
  return 2.0 * h_input;
}

/* ---------------------------------------------------------------------- */

void PairSPHExlo::grow_work_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  destroy_work_arrays();
  memory->create(density, nmax, "sph/exlo:density");
  memory->create(pressure, nmax, "sph/exlo:pressure");
  memory->create(csound, nmax, "sph/exlo:csound");
  memory->create(drho, nmax, "sph/exlo:drho");
  memory->create(denergy, nmax, "sph/exlo:denergy");
  memory->create(mu_max, nmax, "sph/exlo:mu_max");
  memory->create(viscous_signal, nmax, "sph/exlo:viscous_signal");
  memory->create(vgrad, nmax, 9, "sph/exlo:vgrad");
  if (art_epsilon > 0.0) memory->create(art_stress, nmax, 6, "sph/exlo:art_stress");
  memory->create(p_rho2, nmax, "sph/exlo:p_rho2");
  memory->create(xsph, nmax, 3, "sph/exlo:xsph");
  if (density_summation) memory->create(rho_sum, nmax, "sph/exlo:rho_sum");
  if (correction) memory->create(kmat, nmax, 9, "sph/exlo:kmat");
  memory->create(sigma_rho2, nmax, 6, "sph/exlo:sigma_rho2");
  memory->create(support_count, nmax, "sph/exlo:support_count");
  rates.drho = drho;
  rates.denergy = denergy;
  rates.vgrad = vgrad;
  rates.xsph = xsph;
  rates.rho_sum = rho_sum;
  rates.sound_speed = csound;
  rates.viscous_signal = viscous_signal;
}

/* ----------------------------------------------------------------------
   what every evaluation of either geometry starts with: the current state of
   the owner fix, the wall planes and the bodies of the contact keyword
------------------------------------------------------------------------- */

void PairSPHExlo::begin_evaluation()
{
  grow_work_arrays();
  bind_sums();
  atom_loops.set_threads(loop_threads());
  atom_loops.clear();
  state = fix_state->array_atom;
  xsph_on = false;
  int dim = 0;
  auto *eps = static_cast<double *>(fix_state->extract("xsph", dim));
  if (eps) xsph_on = *eps > 0.0;
  walls.clear();
  for (auto *source : mirror_sources) source->append_planes(walls);
  same_body = nullptr;
  rates.contact_frequency = nullptr;
  rates.contact_energy = 0.0;
  rates.contact_heat = 0.0;
  if (contact) {
    contact->prepare(list);
    same_body = contact->same_body_counts();
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHExlo::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  begin_evaluation();
  if (update->setupflag) check_positions();
  find_holds();
  if (density_summation) sum_density();

  const int nall = atom->nlocal + atom->nghost;
  atom_loops.for_each(nall, [this](int i) {
    start_sums(i);
  });
  if (correction == CORRECT_CONSERVATIVE) correction_matrices();

  if (art_epsilon > 0.0)
    atom_loops.for_each(nall, [this](int i) {
      double sigma[6];
      for (int k = 0; k < 6; k++) sigma[k] = state[i][State::S + k];
      sigma[XX] -= pressure[i];
      sigma[YY] -= pressure[i];
      sigma[ZZ] -= pressure[i];
      artificial_stress(sigma, density[i], art_epsilon, art_stress[i]);
    });

  // the symmetric bracket sigma_i/rho_i^2 + sigma_j/rho_j^2 is a sum of per-atom
  // terms: form them once per atom instead of twice per pair
  if (momentum_form == SYMMETRIC)
    atom_loops.for_each(nall, [this](int i) {
      const double inv_rho2 = 1.0 / (density[i] * density[i]);
      p_rho2[i] = pressure[i] * inv_rho2;
      for (int k = 0; k < 6; k++) sigma_rho2[i][k] = state[i][State::S + k] * inv_rho2;
      for (int k = 0; k < 3; k++) sigma_rho2[i][k] -= p_rho2[i];
    });

  const int flags = term_flags();
  evaluation_sums = sum_layout(false, flags);
  evaluate_pairs(flags);
  if (contact) {
    atom_loops.note_threads(contact->compute(list, loop_threads(), support_count, state, denergy));
    rates.contact_frequency = contact->frequency();
    rates.contact_energy = contact->energy();
    rates.contact_heat = contact->heat_rate();
  }

  if (force->newton_pair) comm->reverse_comm(this, reverse_size());
  finish_rates();

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the terms of the pair equations this run needs, for the specialised loops
------------------------------------------------------------------------- */

int PairSPHExlo::term_flags() const
{
  return term_set(term_options());
}

TermOptions PairSPHExlo::term_options() const
{
  // L is needed for the deviator and for the viscosity models that reconstruct the
  // velocity from it (also of materials without strength)
  const int corrected = sums_moment()
      ? TERMS_MOMENT
      : (correction == CORRECT_CONSERVATIVE ? TERMS_CONSERVATIVE : TERMS_UNCORRECTED);
  return {art_epsilon > 0.0, any_strength || viscosity_traits(viscosity).needs_gradient, xsph_on,
          momentum_form == AVERAGE, corrected};
}

/* ----------------------------------------------------------------------
   density, pressure and sound speed of atom i as this evaluation sees them, and
   its sums set to zero. The pressure and sound speed are those fix sph/exlo
   stored with the state; with density by summation they follow the summed density.
------------------------------------------------------------------------- */

void PairSPHExlo::start_sums(int i)
{
  const double *s = state[i];
  if (density_summation) {
    density[i] = rho_sum[i];
    StressUpdate::pressure_and_sound_speed(material(atom->type[i]), rho_sum[i], s[State::ENERGY],
                                           s[State::DAMAGE] != 0.0, pressure[i], csound[i]);
  } else {
    density[i] = s[State::RHO];
    pressure[i] = s[State::PRESSURE];
    csound[i] = s[State::SOUND_SPEED];
  }
  zero_sums(i);
}

// every summed field with storage set to zero for atom i (the force: by LAMMPS)
void PairSPHExlo::zero_sums(int i)
{
  for_each_field([&](auto f) SPH_EXLO_LAMBDA_INLINE {
    constexpr int F = decltype(f)::value;
    constexpr int width = SUM_TABLE[F].width;
    if (F == SUM_FORCE || !sum_storage[F]) return;
    double *row = sum_storage[F] + static_cast<size_t>(i) * width;
    for (int k = 0; k < width; k++) row[k] = 0.0;
  });
}

// the storage of each summed field: the force of LAMMPS and the work arrays (rows of
// the field's width, contiguous as memory->create makes them)
void PairSPHExlo::bind_sums()
{
  auto rows = [](double **array) {
    return array ? array[0] : nullptr;
  };
  for (auto &storage : sum_storage) storage = nullptr;
  sum_storage[SUM_FORCE] = rows(atom->f);
  sum_storage[SUM_DRHO] = drho;
  sum_storage[SUM_DE] = denergy;
  sum_storage[SUM_COUNT] = support_count;
  sum_storage[SUM_MU] = mu_max;
  sum_storage[SUM_VGRAD] = rows(vgrad);
  sum_storage[SUM_XSPH] = rows(xsph);
  sum_storage[SUM_KMAT] = rows(kmat);
}

double PairSPHExlo::mass_of(int i) const
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}

/* ----------------------------------------------------------------------
   density by summation rho_i = sum_j m_j W_ij (self term included), with the
   mirror images of the walls, for owned atoms and then their ghosts
------------------------------------------------------------------------- */

void PairSPHExlo::sum_density()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double support = kern.support();
  const double cutoff_sq = support * support;
  auto mirror_distance = [](const MirrorPlane &wall, const double *xa, const double *xb) {
    double xm[3];
    wall.mirror_position(xb, xm);
    return std::sqrt((xa[0] - xm[0]) * (xa[0] - xm[0]) + (xa[1] - xm[1]) * (xa[1] - xm[1]) +
                     (xa[2] - xm[2]) * (xa[2] - xm[2]));
  };

  atom_loops.for_each(nall, [&](int i) {
    rho_sum[i] = (i < nlocal) ? mass_of(i) * kern.w(0.0) : 0.0;
  });

  // the images as the force loop forms them: of j for i when the wall holds both
  auto self_images = [&](int i, double *to_i) {
    for (std::size_t w = 0; w < walls.size(); w++)
      if (walls[w].distance(x[i]) < support && wall_holds[w][i])
        to_i[0] += mass_of(i) * kern.w(mirror_distance(walls[w], x[i], x[i]));
  };
  auto pair = [&](int i, int j, double *to_i, double *to_j, bool share_j) {
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (rsq >= cutoff_sq) return;
    const double w = kern.w(std::sqrt(rsq));
    to_i[0] += mass_of(j) * w;
    if (share_j) to_j[0] += mass_of(i) * w;
    for (std::size_t w = 0; w < walls.size(); w++) {
      const MirrorPlane &wall = walls[w];
      if (wall.distance(x[i]) >= support || wall.distance(x[j]) >= support) continue;
      if (!wall_holds[w][i] || !wall_holds[w][j]) continue;
      const double wm = kern.w(mirror_distance(wall, x[i], x[j]));
      to_i[0] += mass_of(j) * wm;                 // image of j seen by i
      if (share_j) to_j[0] += mass_of(i) * wm;    // image of i seen by j
    }
  };
  scatter_pairs(ScatterRows{rho_sum, 1}, true, self_images, pair);
  if (newton_pair) {
    comm_stage = STAGE_DENSITY;
    comm->reverse_comm(this, 1);
    comm_stage = STAGE_RATES;
  }
  comm->forward_comm(this);
}

// whether each wall holds each local and ghost atom (sph_exlo_mirror.h), with the
// pressure of the state (with density by summation, that of the last step's density)
void PairSPHExlo::find_holds()
{
  const int nall = atom->nlocal + atom->nghost;
  double **v = atom->v;
  wall_holds.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); w++) {
    const MirrorPlane &wall = walls[w];
    std::vector<char> &held = wall_holds[w];
    held.resize(nall);
    atom_loops.for_each(nall, [&](int k) {
      held[k] = wall.holds(state[k][State::PRESSURE], &state[k][State::S], v[k]);
    });
  }
}

/* ----------------------------------------------------------------------
   the pairs (i, image of j) that a wall forms, in the order of the serial loop
   over the half neighbour list: the self-image of each i near the wall, then
   its neighbours j near the wall, as (i, j) and (j, i); formed only when the
   wall holds both (sph_exlo_mirror.h). A mirror of j is within reach of i only
   if j itself is, so the neighbour list supplies every pair.
------------------------------------------------------------------------- */

void PairSPHExlo::image_pairs_in_order(const MirrorPlane &wall, const std::vector<char> &held,
                                       std::vector<MirrorPair> &pairs) const
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double support = kern.support();
  pairs.clear();
  auto record = [&](int i, int j) {
    if (held[i] && held[j]) pairs.push_back({i, j});
  };
  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (wall.distance(x[i]) >= support) continue;
    record(i, i);
    // the mirror of j belongs to j's body: the same-body rule applies to it
    for_body_neighbours(i, firstneigh, numneigh, [&](int j) {
      if (wall.distance(x[j]) >= support) return;
      record(i, j);
      if (newton_pair || j < nlocal) record(j, i);
    });
  }
}

// a bound of the spectral norm of a 3x3 matrix, sqrt(|K|_1 |K|_inf) >= |K|_2, exact for
// a diagonal one
double PairSPHExlo::correction_norm(const double *K)
{
  double row = 0.0, col = 0.0;
  for (int a = 0; a < 3; a++) {
    row = std::fmax(row, std::fabs(K[3 * a]) + std::fabs(K[3 * a + 1]) + std::fabs(K[3 * a + 2]));
    col = std::fmax(col, std::fabs(K[a]) + std::fabs(K[3 + a]) + std::fabs(K[6 + a]));
  }
  return std::sqrt(row * col);
}

/* ----------------------------------------------------------------------
   the gradient correction of correction conservative, before the pair loop: the
   moment matrix M_i = sum_j m_j/rho_i (x_j - x_i) x grad_i W_ij over the same
   neighbours and wall mirrors as the pair equations, and K_i = M_i^-T, so that
   K_i grad_i W reproduces the gradient of every linear field exactly, also where
   the neighbourhood is truncated (free surfaces) or stretched unevenly (the
   rim of an impact face, stretched along the hoop and squeezed along the axis).
   K of the ghosts comes by forward communication. A particle whose M is nearly
   singular (|det M| below 1e-3 of a full neighbourhood's) keeps K = I.
------------------------------------------------------------------------- */

void PairSPHExlo::correction_matrices()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double support = kern.support();
  const double cutoff_sq = support * support;

  // the moment product of a pair at separation del = x_i - x_j (the same for i and j)
  auto moment = [&](double *Mi, double mj, const double *del) {
    const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    if (rsq >= cutoff_sq) return;
    const double gw = kern.dw_over_r(std::sqrt(rsq));
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) Mi[3 * a + b] -= mj * del[a] * gw * del[b];
  };

  scatter_pairs(
      ScatterRows{kmat[0], 9}, true,
      [](int, double *) {
      },
      [&](int i, int j, double *to_i, double *to_j, bool share_j) {
        const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
        moment(to_i, mass_of(j), del);
        if (share_j) moment(to_j, mass_of(i), del);
      });
  // the mirrors of the walls, as mirror_pairs sees them: the image of j acts on i
  for (std::size_t w = 0; w < walls.size(); w++) {
    const MirrorPlane &wall = walls[w];
    const std::vector<char> &held = wall_holds[w];
    auto image = [&](int i, int j) {
      double xm[3];
      wall.mirror_position(x[j], xm);
      const double del[3] = {x[i][0] - xm[0], x[i][1] - xm[1], x[i][2] - xm[2]};
      moment(kmat[i], mass_of(j), del);
    };
    image_pairs_in_order(wall, held, mirror_order);
    for (const auto &pair : mirror_order) image(pair.i, pair.j);
  }
  comm_stage = STAGE_MOMENT;
  if (newton_pair) comm->reverse_comm(this, 9);

  atom_loops.for_each(nlocal, [&](int i) {
    double inv[3][3];
    double *K = kmat[i];
    if (!moment_inverse(kmat[i], 1.0 / density[i], inv)) {
      for (int k = 0; k < 9; k++) K[k] = (k % 4 == 0) ? 1.0 : 0.0;
      return;
    }
    for (int k = 0; k < 9; k++) K[k] = inv[k % 3][k / 3];    // K = M^-T
    // the correction of a plane free surface (a half-space of neighbours) doubles the
    // normal gradient; edges and corners need more (|K| 3.4 and 4.3 on a cubic lattice
    // at h = 1.2 dx), spikes and strands of particles more still, and the stable step
    // shrinks with |K|. K is limited to that of a surface, |K| = 2, so that the step is
    // at least half the plain one; a limited K is a partial correction, and any K keeps
    // the scheme conservative
    const double amplification = correction_norm(K);
    if (amplification > MAX_CORRECTION)
      for (int k = 0; k < 9; k++) K[k] *= MAX_CORRECTION / amplification;
  });
  comm->forward_comm(this, 9);
  comm_stage = STAGE_RATES;
}

/* ----------------------------------------------------------------------
   per-atom completion once the sums are complete: the velocity gradient, the
   stress power in the energy equation and the viscous signal speed
------------------------------------------------------------------------- */

void PairSPHExlo::finish_rates()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const bool average = (momentum_form == AVERAGE);

  std::atomic<bool> isolated{false};
  atom_loops.for_each(nlocal, [&](int i) {
    if (support_count[i] == 0.0) isolated.store(true, std::memory_order_relaxed);
    const Material &mat = material(type[i]);
    const double rhoi = density[i];
    const double scale = average ? 1.0 : 1.0 / rhoi;
    double L[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) L[a][b] = vgrad[i][3 * a + b] * scale;
    if (correction == CORRECT_CONSERVATIVE) {
      finish_corrected(i, mat, L);
      return;
    }
    // correction full: the corrected gradient in every rate, the stress power included
    // (which the uncorrected force does not do work with)
    if (correction == CORRECT_FULL) correct_gradient(kmat[i], scale, L, drho[i], rhoi);
    // otherwise the stress power of the energy equation is that of the kernel sums, the
    // one the momentum equation does work with: only then is the total energy conserved
    if (mat.strength->has_deviator()) {
      double d[6];
      strain_rate(L, d);
      denergy[i] += contract(&state[i][State::S], d) / rhoi;
    }
    // correction stress: the corrected gradient drives the stress update (and the
    // viscosity's reconstruction) alone; continuity and energy keep the kernel sums
    if (correction == CORRECT_STRESS) {
      double drho_unchanged = drho[i];
      correct_gradient(kmat[i], scale, L, drho_unchanged, rhoi);
    }
    for (int k = 0; k < 9; k++) vgrad[i][k] = L[k / 3][k % 3];
    viscous_signal[i] = viscous_signal_of(csound[i], mu_max[i]);
  });
  // (the error is raised after the threaded loop, for the first such atom)
  if (isolated)
    for (int i = 0; i < nlocal; i++) check_isolated(i);
}

/* ----------------------------------------------------------------------
   completion of atom i with correction conservative: the corrected gradient
   L~ = L K^T in every equation, continuity, the stress power sigma : L~ (pressure
   included; the pair sums hold the viscous heating only) and the stress update.
   This is the work of the corrected momentum equation, so the total energy is
   conserved.
------------------------------------------------------------------------- */

void PairSPHExlo::finish_corrected(int i, const Material &mat, const double L[3][3])
{
  const double rhoi = density[i];
  const double *K = kmat[i];
  double C[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      C[a][b] = L[a][0] * K[3 * b] + L[a][1] * K[3 * b + 1] + L[a][2] * K[3 * b + 2];
  const double trace = C[0][0] + C[1][1] + C[2][2];
  drho[i] = -rhoi * trace;
  double power = -pressure[i] * trace;
  if (mat.strength->has_deviator()) {
    double d[6];
    strain_rate(C, d);
    power += contract(&state[i][State::S], d);
  }
  denergy[i] += power / rhoi;
  for (int k = 0; k < 9; k++) vgrad[i][k] = C[k / 3][k % 3];
  // K amplifies the kernel gradient by up to its norm (about 2 at a free surface), and
  // with it the stiffness the elastic waves see: the signal speed of the time step
  // grows by the same factor, bounded by sqrt(|K|_1 |K|_inf) >= |K|_2
  const double amplification = std::fmax(1.0, correction_norm(K));
  const double c_long = longitudinal_speed(csound[i], mat.strength->shear_modulus(), rhoi);
  viscous_signal[i] = viscous_signal_of(csound[i], mu_max[i]) + (amplification - 1.0) * c_long;
}

// the signal speed the viscosity model adds to the time step of a compressed particle
double PairSPHExlo::viscous_signal_of(double c, double mu) const
{
  return std::visit(
      [&](const auto &visc) {
        return visc.signal(c, mu);
      },
      viscosity);
}

/* ----------------------------------------------------------------------
   at the set-up of a run: the distance of every atom to its nearest neighbour
   (the particle spacing, for the mass check of fix sph/exlo), and at the first
   set-up two particles at one position, which have no direction between them:
   the kernel gradient vanishes and they never separate (continuity), or their
   density doubles (summation)
------------------------------------------------------------------------- */

void PairSPHExlo::check_positions()
{
  double **x = atom->x;
  // closer than 0.05 h (0.06 dx at h = 1.2 dx) at set-up is no arrangement a lattice, a
  // data file or a compressed body gives (the Taylor foot's closest pairs are 0.77 dx):
  // two particles meant to be one, whose pair forces are ill-conditioned
  const double tiny_sq = 0.05 * 0.05 * kern.h * kern.h;
  nearest.assign(atom->nlocal + atom->nghost, HUGE_VAL);
  rates.nearest = nearest.data();
  const bool first = !positions_checked;
  positions_checked = true;
  const auto [inum, ilist, numneigh, firstneigh] = neighbour_arrays(list);
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double r = std::sqrt(rsq);
      nearest[i] = std::fmin(nearest[i], r);
      nearest[j] = std::fmin(nearest[j], r);
      if (first && rsq == 0.0)
        error->one(FLERR,
                   "pair_style {}: atoms {} and {} are at the same position ({:.6g}, {:.6g}, "
                   "{:.6g}) at step {}",
                   force->pair_style, atom->tag[i], atom->tag[j], x[i][0], x[i][1], x[i][2],
                   update->ntimestep);
      if (first && rsq <= tiny_sq)
        error->one(FLERR,
                   "pair_style {}: atoms {} and {} are {:.6g} apart at ({:.6g}, {:.6g}, {:.6g}) "
                   "at step {}, closer than 0.05 h = {:.6g}: two particles at almost one "
                   "position (created twice?)",
                   force->pair_style, atom->tag[i], atom->tag[j], r, x[i][0], x[i][1], x[i][2],
                   update->ntimestep, 0.05 * kern.h);
    }
  }
}

/* ----------------------------------------------------------------------
   a particle with no partner in its kernel support gets no rates at all: with
   continuity density it flies on with frozen stress, with summation density its
   density collapses to m W(0). Fragments of a debris cloud may do that legitimately
   (isolated free), elsewhere it means the resolution or the time step has failed.
------------------------------------------------------------------------- */

void PairSPHExlo::check_isolated(int i) const
{
  if (support_count[i] == 0.0 && isolated_policy == ISOLATED_ERROR)
    error->one(FLERR,
               "pair_style {}: atom {} has no neighbour within the kernel support 2h = {} at "
               "step {} (isolated particle; use the keyword 'isolated free' to let fragments "
               "fly freely)",
               force->pair_style, atom->tag[i], kern.support(), update->ntimestep);
}

/* ----------------------------------------------------------------------
   the inverse of the moment matrix M = scale * moment (in 2d with M_zz = 1);
   false for a particle with too few neighbours for an invertible M (|det M| far
   below that of a full lattice neighbourhood, det = 1), which keeps the plain
   gradient
------------------------------------------------------------------------- */

bool PairSPHExlo::moment_inverse(const double *moment, double scale, double inv[3][3]) const
{
  double M[3][3];
  for (int k = 0; k < 9; k++) M[k / 3][k % 3] = moment[k] * scale;
  if (kern.dim == 2) {
    M[0][2] = M[1][2] = M[2][0] = M[2][1] = 0.0;
    M[2][2] = 1.0;
  }
  const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
      M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
      M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  if (!(std::fabs(det) > 1.0e-3)) return false;
  inv[0][0] = (M[1][1] * M[2][2] - M[1][2] * M[2][1]) / det;
  inv[0][1] = (M[0][2] * M[2][1] - M[0][1] * M[2][2]) / det;
  inv[0][2] = (M[0][1] * M[1][2] - M[0][2] * M[1][1]) / det;
  inv[1][0] = (M[1][2] * M[2][0] - M[1][0] * M[2][2]) / det;
  inv[1][1] = (M[0][0] * M[2][2] - M[0][2] * M[2][0]) / det;
  inv[1][2] = (M[0][2] * M[1][0] - M[0][0] * M[1][2]) / det;
  inv[2][0] = (M[1][0] * M[2][1] - M[1][1] * M[2][0]) / det;
  inv[2][1] = (M[0][1] * M[2][0] - M[0][0] * M[2][1]) / det;
  inv[2][2] = (M[0][0] * M[1][1] - M[0][1] * M[1][0]) / det;
  return true;
}

/* ----------------------------------------------------------------------
   Randles-Libersky normalisation of the velocity gradient (Randles & Libersky
   1996, CMAME 139, 375): with M = sum_j m_j/rho_i (x_j - x_i) x grad_i W_ij the
   kernel sum gives L_raw = L_true M for a linear velocity field, so L = L_raw M^-1
   is exact for it, also at free surfaces; the density rate follows as
   -rho tr(L). The momentum equation keeps the uncorrected, conservative form.
------------------------------------------------------------------------- */

void PairSPHExlo::correct_gradient(const double *moment, double scale, double L[3][3],
                                   double &drho_i, double rho_i) const
{
  double inv[3][3];
  if (!moment_inverse(moment, scale, inv)) return;
  double C[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      C[a][b] = L[a][0] * inv[0][b] + L[a][1] * inv[1][b] + L[a][2] * inv[2][b];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) L[a][b] = C[a][b];
  drho_i = -rho_i * (L[0][0] + L[1][1] + L[2][2]);
}

/* ----------------------------------------------------------------------
   forward communication: the summed density of the ghosts (the state itself is
   communicated by its owner, fix sph/exlo)
------------------------------------------------------------------------- */

int PairSPHExlo::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (comm_stage == STAGE_MOMENT) {
    int m = 0;
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 9; k++) buf[m++] = kmat[list[i]][k];
    return m;
  }
  for (int i = 0; i < n; i++) buf[i] = rho_sum[list[i]];
  return n;
}

void PairSPHExlo::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_stage == STAGE_MOMENT) {
    int m = 0;
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 9; k++) kmat[first + i][k] = buf[m++];
    return;
  }
  for (int i = 0; i < n; i++) rho_sum[first + i] = buf[i];
}

int PairSPHExlo::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  if (comm_stage == STAGE_DENSITY) {
    for (int i = first; i < last; i++) buf[m++] = rho_sum[i];
    return m;
  }
  if (comm_stage == STAGE_MOMENT) {
    for (int i = first; i < last; i++)
      for (int k = 0; k < 9; k++) buf[m++] = kmat[i][k];
    return m;
  }
  // the fields this evaluation sums, in the order of the table
  for (int i = first; i < last; i++)
    for (int f = 0; f < SUM_FIELDS; f++) {
      if (!SUM_TABLE[f].reverse || evaluation_sums.offset[f] < 0) continue;
      const int width = SUM_TABLE[f].width;
      const double *row = sum_storage[f] + static_cast<size_t>(i) * width;
      for (int k = 0; k < width; k++) buf[m++] = row[k];
    }
  return m;
}

void PairSPHExlo::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_stage == STAGE_DENSITY) {
    for (int i = 0; i < n; i++) rho_sum[list[i]] += buf[m++];
    return;
  }
  if (comm_stage == STAGE_MOMENT) {
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 9; k++) kmat[list[i]][k] += buf[m++];
    return;
  }
  for (int i = 0; i < n; i++)
    for (int f = 0; f < SUM_FIELDS; f++) {
      if (!SUM_TABLE[f].reverse || evaluation_sums.offset[f] < 0) continue;
      const int width = SUM_TABLE[f].width;
      combine_field(f, sum_storage[f] + static_cast<size_t>(list[i]) * width, buf + m);
      m += width;
    }
}

int PairSPHExlo::reverse_size() const
{
  return evaluation_sums.reverse;
}

/* ---------------------------------------------------------------------- */

double PairSPHExlo::memory_usage()
{
  // the per-atom work arrays, the neighbour blocks and the sums of the other threads
  double bytes = static_cast<double>(nmax) * (9 + 9 + 6 + 3) * sizeof(double);
  if (art_stress) bytes += static_cast<double>(nmax) * 6 * sizeof(double);
  if (rho_sum) bytes += static_cast<double>(nmax) * sizeof(double);
  if (kmat) bytes += static_cast<double>(nmax) * 9 * sizeof(double);
  bytes += static_cast<double>(blocks.size()) * NeighbourBlock::bytes();
  return bytes + pair_pack.bytes() + accumulators.bytes();
}

/* ----------------------------------------------------------------------
   h: the smoothing length; sph/exlo:materials and sph/exlo:rates: what fix
   sph/exlo and compute sph/exlo/atom read (sph_exlo_interface.h)
------------------------------------------------------------------------- */

void *PairSPHExlo::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "h") == 0) return (void *) &h_input;
  if (strcmp(name, "sph/exlo:materials") == 0) return (void *) &materials;
  // whether a particle is a ring (x = r) whose volume is 2 pi r dx^2 (particle_volume)
  if (strcmp(name, "sph/exlo:axisymmetric") == 0) return (void *) &axisymmetric;
  if (strcmp(name, "sph/exlo:rates") == 0) return (void *) &rates;
  // the constants of the viscosity of the settings (the model itself is made at init)
  auto traits = [&]() {
    return viscosity_traits(
        make_viscosity(viscosity_type, alpha, beta, eta2, h_input, viscous_tension));
  };
  if (strcmp(name, "sph/exlo:stable_cfl") == 0) {
    stable_courant = traits().stable_cfl;
    return (void *) &stable_courant;
  }
  // the keyword of the viscosity model, for messages about its stable step
  if (strcmp(name, "sph/exlo:viscosity") == 0) {
    for (const auto &entry : viscosity_models)
      if (entry.type == viscosity_type) return (void *) entry.name;
    return nullptr;
  }
  if (strcmp(name, "sph/exlo:ghost_gradient") == 0) {
    ghost_gradient = traits().needs_gradient;
    return (void *) &ghost_gradient;
  }
  // which loop evaluated the real pairs (counts since the pair style was defined) and
  // on how many threads the last vector evaluation ran: for the tests of the loops
  if (strcmp(name, "sph/exlo:scalar_loops") == 0) return (void *) &loops_run[0];
  if (strcmp(name, "sph/exlo:vector_loops") == 0) return (void *) &loops_run[1];
  if (strcmp(name, "sph/exlo:loop_threads") == 0) return (void *) &last_loop_threads;
  // the fewest threads a per-atom loop of the last evaluation ran on, and of the last
  // step of fix sph/exlo (sph_exlo_threads.h)
  if (strcmp(name, "sph/exlo:atom_threads") == 0) {
    pair_atom_threads = atom_loops.fewest_threads();
    return (void *) &pair_atom_threads;
  }
  if (strcmp(name, "sph/exlo:fix_atom_threads") == 0 && fix_state)
    return fix_state->extract("sph/exlo:atom_threads", dim);
  // contact friction reads the acceleration of the last step of the ghost atoms
  if (strcmp(name, "sph/exlo:ghost_acceleration") == 0) {
    ghost_acceleration = contact && contact->friction() > 0.0;
    return (void *) &ghost_acceleration;
  }
  return nullptr;
}
