"""Growth of an undamped oscillation under the time integration of fix sph/exlo.

    python bench/integrator_growth.py

The fix advances x and v as velocity Verlet, and rho, e and S with the predictor-corrector
q* = q + dt dq, q = q0 + dt/2 (dq + dq*), the rates of the last evaluation kept as state
(src/SPH-EXLO/fix_sph_exlo.cpp). For the elastic wave v' = -k s, s' = k v (velocity and stress
of one Fourier mode, k = omega) that is one evaluation per step with the stored rates
(a, ds): the amplification matrix below. Its spectral radius minus one is the growth of
the mode's amplitude per step at omega dt = z; it is positive for every z > 0 and of order
z^4, so the energy of a mode that no viscosity damps grows by about twice that per step,
and per unit time as dt^3 (a third of the step: a 27th of the growth).
"""

import numpy as np


def amplification(z):
    """The matrix that maps (v, s, a, ds) of one step to the next, k = 1, dt = z."""
    def step(y):
        v, s, a, ds = y
        v_pred, s_pred = v + z * a, s + z * ds        # predictor
        a_new, ds_new = -s_pred, v_pred               # one evaluation at the predicted state
        v_new = v + 0.5 * z * (a + a_new)             # corrector
        s_new = s + 0.5 * z * (ds + ds_new)
        return np.array([v_new, s_new, a_new, ds_new])
    return np.column_stack([step(e) for e in np.eye(4)])


def growth_per_step(z):
    return max(abs(np.linalg.eigvals(amplification(z)))) - 1.0


if __name__ == "__main__":
    print("omega dt   amplitude growth per step   energy growth per unit time relative to omega dt = 0.1")
    base = 2.0 * growth_per_step(0.1) / 0.1
    for z in [0.05, 0.1, 0.2, 0.3, 0.6, 1.0]:
        g = growth_per_step(z)
        print(f"{z:8.2f}   {g:+.3e}                  {2.0 * g / z / base:8.2f}")
