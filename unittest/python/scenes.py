"""Small scene builders shared by the tests: each issues LAMMPS commands."""

import math

from conftest import IRON

RHO0 = 7850.0

# the uniformly compressed block of the virial tests: ArmcoIronElastic,
# potentials/iron.sphexlo
C0, S, GAMMA0 = 3630.0, 1.8, 1.81
MU = 0.01
DX0 = 1.0e-3
HFAC = 1.2
CELLS = 8                                           # lattice cells per side of the box


def base(lmp, dim, boundary, box, dx, smoothing=1.2, skin=0.2):
    """Units, box (in lattice units of spacing dx), neighbour settings."""
    lmp.command("units si")
    lmp.command(f"dimension {dim}")
    lmp.command(f"boundary {boundary}")
    lmp.command("atom_style atomic")
    lmp.command("atom_modify map array")
    lmp.command(f"lattice {'sq' if dim == 2 else 'sc'} {dx}")
    lmp.command(f"region box block {box}")
    lmp.command("create_box 2 box")
    lmp.command(f"neighbor {skin * dx} bin")
    return smoothing * dx


def sph(lmp, dx, dim, h, materials, pair_options="", fix_options="cfl 0.3"):
    """Mass from the reference density, pair, fix and the standard per-atom compute."""
    volume = dx**dim  # per unit thickness in 2-D plane strain
    lmp.command(f"mass * {RHO0 * volume}")
    lmp.command(f"pair_style sph/exlo {h} {pair_options}")
    lmp.command(f"pair_coeff * * {IRON} {materials}")
    lmp.command(f"fix int all sph/exlo {fix_options}")
    lmp.command("compute s all sph/exlo/atom rho p e sxx syy szz sxy sxz syz seqv epsp")


def two_blocks(pair_options="", fix_options="", velocity="-200.0 0 0"):
    """Input text of a plastic collision of two Armco iron blocks (2 x 360 particles, 1 mm
    spacing), block b moving at `velocity` (m/s); the fix store/state *site* keeps the
    initial lattice site of every atom, to match atoms across runs whose atom IDs differ
    (create_atoms numbers them by domain decomposition)."""
    return f"""
units           si
dimension       3
boundary        s s s
atom_style      atomic
atom_modify     map array
lattice         sc 1.0e-3
region          box block -1 26 -1 6 -1 6
create_box      1 box
region          a block 0 9.5 0 5 0 5
region          b block 12 21.5 0 5 0 5
create_atoms    1 region a
create_atoms    1 region b
group           b region b
mass            1 7.85e-6
neighbor        2.0e-4 bin
pair_style      sph/exlo 1.2e-3 {pair_options}
pair_coeff      * * {IRON} ArmcoIron
fix             int all sph/exlo cfl 0.3 {fix_options}
velocity        b set {velocity} units box
fix             site all store/state 0 x y z
"""


def mie_gruneisen_pressure(mu):
    """Compression branch at e = 0 (LS-DYNA EOS 4 with a = 0; Meyers 1994, ch. 4)."""
    return RHO0 * C0**2 * mu * (1.0 + (1.0 - GAMMA0 / 2.0) * mu) / (1.0 - (S - 1.0) * mu) ** 2


def cubic_spline_dwdr(r, h):
    """dW/dr of the 3-D cubic B-spline, support 2h (Monaghan 1992)."""
    q = r / h
    sigma = 1.0 / (math.pi * h**3)
    if q < 1.0:
        return sigma / h * (-3.0 * q + 2.25 * q * q)
    if q < 2.0:
        return sigma / h * (-0.75 * (2.0 - q) ** 2)
    return 0.0


def wendland2_dwdr(r, h):
    """dW/dr of the 3-D Wendland C2 kernel, support 2h: W = 21/(16 pi h^3) t^4 (2q + 1),
    t = 1 - q/2 (Dehnen & Aly 2012)."""
    q = r / h
    if q >= 2.0:
        return 0.0
    return 21.0 / (16.0 * math.pi * h**3) / h * (-5.0 * q * (1.0 - q / 2.0) ** 3)


def wendland4_dwdr(r, h):
    """dW/dr of the 3-D Wendland C4 kernel, support 2h:
    W = 495/(256 pi h^3) t^6 (35/12 q^2 + 3q + 1), t = 1 - q/2 (Dehnen & Aly 2012)."""
    q = r / h
    if q >= 2.0:
        return 0.0
    t = 1.0 - q / 2.0
    return 495.0 / (256.0 * math.pi * h**3) / h * (-14.0 / 3.0 * q * t**5 * (1.0 + 2.5 * q))


KERNEL_DWDR = {"cubic": cubic_spline_dwdr, "wendland2": wendland2_dwdr, "wendland4": wendland4_dwdr}


def lattice_factor(dx, h, dwdr):
    """l = -(1/3) tr sum_j dx^3 r_ij (x) grad_i W_ij over a simple-cubic lattice."""
    n = int(math.ceil(2.0 * h / dx)) + 1
    total = 0.0
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            for k in range(-n, n + 1):
                r = dx * math.sqrt(i * i + j * j + k * k)
                if r == 0.0 or r >= 2.0 * h:
                    continue
                # r (x) grad W has trace r . (r/r) dW/dr = r dW/dr
                total += dx**3 * r * dwdr(r, h)
    return -total / 3.0


def compressed_block(lmp, loop="vector", per_atom=False, newton="on", pair_options=""):
    """A periodic simple-cubic block of ArmcoIronElastic, uniformly compressed by MU and at
    rest (see test_virial.py), set up with run 0; returns (dx, rho, h)."""
    dx = DX0 * (1.0 + MU) ** (-1.0 / 3.0)
    rho = RHO0 * (1.0 + MU)
    h = HFAC * dx
    for cmd in [
        "units si", "atom_style atomic", "atom_modify map array", "boundary p p p",
        f"newton {newton}", f"lattice sc {dx}",
        f"region box block 0 {CELLS} 0 {CELLS} 0 {CELLS}", "create_box 1 box",
        "create_atoms 1 box", f"mass 1 {RHO0 * DX0**3}",
        "fix props all property/atom d_sph_rho", f"set group all d_sph_rho {rho}",
        f"neighbor {0.2 * dx} bin",
        f"pair_style sph/exlo {h} loop {loop} {pair_options}", f"pair_coeff * * {IRON} ArmcoIronElastic",
        "fix int all sph/exlo",
        "compute s all sph/exlo/atom rho p sxx",
        "thermo_style custom step press pxx pyy pzz pxy pxz pyz",
    ]:
        lmp.command(cmd)
    if per_atom:
        lmp.command("compute sa all stress/atom NULL")
        lmp.command("compute sum all reduce sum c_sa[1] c_sa[2] c_sa[3]")
        lmp.command("thermo_style custom step press pxx pyy pzz pxy pxz pyz c_sum[1]")
    lmp.command("run 0 post no")
    return dx, rho, h
