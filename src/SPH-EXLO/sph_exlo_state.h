/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: layout of the per-atom state owned by fix sph/exlo
------------------------------------------------------------------------- */

// One row of doubles per atom. The first columns are the physical state a user sees
// as f_ID[1..9]; the rest is what the predictor-corrector needs to carry across a
// step, a migration and a restart so that a split run continues bit-for-bit the way
// an uninterrupted one would.

#ifndef SPH_EXLO_STATE_H
#define SPH_EXLO_STATE_H

namespace SPHExlo_NS {
namespace State {
  enum Column {
    RHO = 0,            // mass density
    ENERGY = 1,         // specific internal energy
    S = 2,              // deviatoric stress xx yy zz xy xz yz: columns 2..7
    EPSP = 8,           // equivalent plastic strain
    INITIALIZED = 9,    // 0 until density/energy/stress are set from the material
    HAS_RATES = 10,     // 1 once the rates below belong to the current state
    ACC = 11,           // acceleration of the last force evaluation: 11..13
    DRHO = 14,          // density rate
    DENERGY = 15,       // energy rate of the last evaluation at the velocity the next step
                        // starts from (sph_exlo_compatible_energy.h)
    DS = 16,            // deviatoric stress rate: 16..21
    V_START = 22,       // velocity at the start of the step: 22..24
    RHO_START = 25,
    ENERGY_START = 26,
    S_START = 27,        // 27..32
    V_END = 33,          // velocity at the end of the last step: 33..35; a change between
                         // runs (velocity command, Python) invalidates the stored rates
    STRAIN_RATE = 36,    // equivalent strain rate of the last step (rate-dependent strength)
    XSPH = 37,           // XSPH velocity correction of the last evaluation: 37..39
    RHO_END = 40,        // density and energy at the end of the last step: a change between
    ENERGY_END = 41,     // runs (from Python) invalidates the stored rates like V_END
    DAMAGE = 42,         // 0 intact, 1 failed (no tension, no deviatoric stress)
    PRESSURE = 43,       // pressure of the EOS at the current density and energy, zero in
                         // tension once failed: what the pair style and the output use
    SOUND_SPEED = 44,    // bulk sound speed of the EOS at the same state
    X_END = 45,          // unwrapped position at the end of the last step: 45..47; a change
                         // between runs (change_box remap, displace_atoms) leaves the state stale
    VGRAD = 48,          // velocity gradient L of the last force evaluation, row-major: 48..56;
                         // the limited viscosity reconstructs the velocities of a pair from it
    NCOLUMNS = 57
  };
  // number of leading columns documented as per-atom output of the fix
  constexpr int NPUBLIC = 9;

  // a state that is not the reference state of its material (density rho0, no
  // deviator, no plastic strain): the body has deformed, and the particle spacing is no
  // longer that of the lattice it was made on (set-up checks must not measure it)
  inline bool deformed(const double *s, double rho0)
  {
    bool away = s[RHO] > (1.0 + 1.0e-9) * rho0 || s[RHO] < (1.0 - 1.0e-9) * rho0 || s[EPSP] != 0.0;
    for (int k = 0; k < 6; k++) away = away || s[S + k] != 0.0;
    return away;
  }
}    // namespace State
}    // namespace SPHExlo_NS

#endif
