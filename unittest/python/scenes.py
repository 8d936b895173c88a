"""Small scene builders shared by the tests: each issues LAMMPS commands."""

from conftest import IRON

RHO0 = 7850.0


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
