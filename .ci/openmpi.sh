#!/usr/bin/env bash
# CI: the second build path. A LAMMPS of one's own, built with Debian's Open MPI (cached
# outside the clone by tools/build_lammps_openmpi.sh), then
#   1. the commands of the README section "On a cluster with your own LAMMPS and Open
#      MPI", run as they stand there: the plugin by both routes (LAMMPS_DIR of the
#      installed LAMMPS, LAMMPS_SOURCE_DIR of its sources), the Python package without
#      the lammps wheel, a 2-rank run;
#   2. the examples taylor-3d (refine 1), taylor-rz and contact (in.projectile) on 2
#      ranks with Open MPI's mpirun, each compared with the same run of the lammps wheel
#      (the .venv of tools/setup_env.sh, MPICH) to 1e-10 relative; taylor-rz also with
#      the plugin of the source-tree route;
#   3. the configure-time refusal of a LAMMPS older than the minimum, and the headers of
#      an installed LAMMPS whose CMake target names <prefix>/include;
#   4. the MPI and restart tests of the pytest suite against the Open MPI LAMMPS.
# Prints the time of each part. Locally, SPHEXLO_SKIP_OPENMPI=1 skips it all (not in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

die() { echo "openmpi.sh: ERROR: $*" >&2; exit 1; }
say() { echo "openmpi.sh: $*"; }

if [ "${SPHEXLO_SKIP_OPENMPI:-0}" = 1 ]; then
  [ "${CI:-}" = true ] && die "SPHEXLO_SKIP_OPENMPI=1 is not honoured in CI"
  say "skipped (SPHEXLO_SKIP_OPENMPI=1)"
  exit 0
fi

t_start=$SECONDS
# the wheel environment of the default suite: its lmp and MPICH mpirun give the reference
if [ ! -x "$root/.venv/bin/lmp" ] || [ ! -x "$root/.venv/bin/mpirun" ]; then
  bash -c "source '$root/tools/setup_env.sh'"
fi
wheel_lmp=$root/.venv/bin/lmp
wheel_mpirun=$root/.venv/bin/mpirun
wheel_python=$root/.venv/bin/python
[ -x "$wheel_lmp" ] && [ -x "$wheel_mpirun" ] || die "no lmp/mpirun of the lammps wheel in $root/.venv"

# nothing of the wheel's environment on the PATH: mpicxx and mpirun are Open MPI's
PATH=$(echo "$PATH" | tr ':' '\n' | grep -v -x -F "$root/.venv/bin" | paste -sd: -)
export PATH
unset LAMMPS_PLUGIN_PATH SPHEXLO_PLUGIN SPHEXLO_LMP SPHEXLO_MPIRUN VIRTUAL_ENV || true

# 0. LAMMPS with Open MPI, from the cache or built now
t0=$SECONDS
cache=$(bash "$root/tools/build_lammps_openmpi.sh" | tail -n 1) || die "the LAMMPS build failed"
t_lammps=$((SECONDS - t0))
[ -x "$cache/prefix/bin/lmp" ] || die "no lmp in $cache/prefix/bin"
mpirun --version 2>&1 | grep -q "Open MPI" || die "mpirun on the PATH ($(command -v mpirun)) is not Open MPI"
mpicxx --showme:version 2>&1 | grep -q "Open MPI" || die "mpicxx on the PATH is not Open MPI's"
# Open MPI refuses root and more ranks than cores unless told
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

export LAMMPS_SRC=$cache/src LAMMPS_PREFIX=$cache/prefix SPHEXLO=$root
work=$root/build/openmpi
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# 1. the README's commands, verbatim
t0=$SECONDS
sed -n '/^<!-- cluster commands: begin/,/^<!-- cluster commands: end/p' "$root/README.md" \
  | sed -e '1,/^```bash$/d' -e '/^```$/,$d' > cluster.sh
[ "$(grep -c . cluster.sh)" -gt 5 ] || die "no cluster commands found in README.md"
say "running the README's cluster commands (cluster.sh) in $work"
(bash -euxo pipefail cluster.sh) > cluster.log 2>&1 \
  || { tail -60 cluster.log; die "the README's cluster commands failed (log: $work/cluster.log)"; }
grep -q "^LAMMPS (4 Feb 2025)" cluster.log || { tail -40 cluster.log; die "the README's run did not use LAMMPS 4 Feb 2025"; }
grep -q "^TAYLOR " cluster.log || { tail -40 cluster.log; die "the README's taylor-rz run printed no TAYLOR line"; }
grep "^TAYLOR " cluster.log | sed 's/^/openmpi.sh: README run: /'
t_readme=$((SECONDS - t0))
plugin_dir=$work/build-sphexlo
plugin_src_dir=$work/build-sphexlo-src
for d in "$plugin_dir" "$plugin_src_dir"; do
  [ -f "$d/sphexloplugin.so" ] || die "no $d/sphexloplugin.so after the README's commands"
done

# 2. the examples on 2 ranks, Open MPI against the wheel
t0=$SECONDS
cmp_fail=0
run_case() {  # name folder input: runs it four ways at most, compares
  local name=$1 folder=$2 input=$3 kind
  for kind in openmpi wheel source-route; do
    [ "$kind" = source-route ] && [ "$name" != taylor-rz ] && continue
    local dir=$work/runs/$kind
    mkdir -p "$dir"
    [ -d "$dir/examples" ] || cp -r "$root/examples" "$root/potentials" "$dir/"
    local here=$dir/examples/$folder
    # the example unchanged, then a dump of every particle at full precision
    printf 'include %s\nwrite_dump all custom cmp.%s.dump id type x y z vx vy vz c_s[*] modify format float %%.17g\n' \
      "$input" "$name" > "$here/in.cmp.$name"
    local cmd
    case $kind in
      openmpi) cmd=(env LAMMPS_PLUGIN_PATH="$plugin_dir" mpirun -np 2 "$LAMMPS_PREFIX/bin/lmp") ;;
      source-route) cmd=(env LAMMPS_PLUGIN_PATH="$plugin_src_dir" mpirun -np 2 "$LAMMPS_PREFIX/bin/lmp") ;;
      wheel) cmd=("$wheel_mpirun" -np 2 "$wheel_lmp") ;;
    esac
    local t1=$SECONDS
    (cd "$here" && "${cmd[@]}" -in "in.cmp.$name" -log none -nocite) > "$work/$name.$kind.log" 2>&1 \
      || { tail -40 "$work/$name.$kind.log"; die "$name ($kind) failed (log: $work/$name.$kind.log)"; }
    grep -q "2 by 1 by 1 MPI processor grid\|1 by 2 by 1 MPI processor grid\|1 by 1 by 2 MPI processor grid" \
      "$work/$name.$kind.log" || die "$name ($kind) did not run on 2 ranks (log: $work/$name.$kind.log)"
    say "$name ($kind, 2 ranks, $((SECONDS - t1)) s): $(grep -E '^(TAYLOR|PROJECTILE) ' "$work/$name.$kind.log" | tail -n 1)"
  done
  "$wheel_python" "$root/.ci/compare_dumps.py" --label "$name Open MPI vs wheel" \
    "$work/runs/openmpi/examples/$folder/cmp.$name.dump" "$work/runs/wheel/examples/$folder/cmp.$name.dump" \
    | tee -a "$work/compare.txt" || cmp_fail=1
  if [ "$name" = taylor-rz ]; then
    "$wheel_python" "$root/.ci/compare_dumps.py" --label "$name plugin of LAMMPS_SOURCE_DIR vs LAMMPS_DIR" \
      "$work/runs/source-route/examples/$folder/cmp.$name.dump" "$work/runs/openmpi/examples/$folder/cmp.$name.dump" \
      | tee -a "$work/compare.txt" || cmp_fail=1
  fi
}
run_case taylor-3d taylor-3d in.taylor3d
run_case taylor-rz taylor-rz in.taylor-rz
run_case contact contact in.projectile
[ "$cmp_fail" = 0 ] || die "the Open MPI runs differ from the wheel's (see above)"
t_examples=$((SECONDS - t0))

# 3. a LAMMPS older than the minimum is refused at configure time, with the reason
t0=$SECONDS
mkdir -p old-lammps/src
echo '#define LAMMPS_VERSION "29 Sep 2021"' > old-lammps/src/version.h
touch old-lammps/src/lammps.h
if cmake -S "$root" -B build-old -D LAMMPS_SOURCE_DIR="$work/old-lammps/src" > old.log 2>&1; then
  die "configuring against LAMMPS 29 Sep 2021 succeeded; it must be refused"
fi
refusal=$(tr -s ' \n' ' ' < old.log)   # CMake wraps the message
refusal=${refusal#*CMake Error at }
case $refusal in
  *"SPH-EXLO needs LAMMPS 4 Feb 2025 or newer"*"version 29 Sep 2021"*) ;;
  *) cat old.log; die "the refusal of LAMMPS 29 Sep 2021 does not give the reason" ;;
esac
say "LAMMPS 29 Sep 2021 refused at configure time: ${refusal%%Call Stack*}"
# ... and an installed LAMMPS whose CMake target names <prefix>/include instead of
# <prefix>/include/lammps (as some releases do) still gives the plugin its headers
mkdir -p other-prefix/lib
ln -s "$LAMMPS_PREFIX/include" "$LAMMPS_PREFIX/bin" other-prefix/
ln -s "$LAMMPS_PREFIX"/lib/liblammps* other-prefix/lib/
cp -r "$LAMMPS_PREFIX/lib/cmake" other-prefix/lib/
sed -i 's|"${_IMPORT_PREFIX}/include/lammps"|"${_IMPORT_PREFIX}/include"|' \
  other-prefix/lib/cmake/LAMMPS/LAMMPS_Targets.cmake
grep -q 'INTERFACE_INCLUDE_DIRECTORIES "${_IMPORT_PREFIX}/include"$' \
  other-prefix/lib/cmake/LAMMPS/LAMMPS_Targets.cmake || die "could not rewrite the include folder of LAMMPS::lammps"
cmake -S "$root" -B build-other -D LAMMPS_DIR="$work/other-prefix/lib/cmake/LAMMPS" > other.log 2>&1 \
  || { cat other.log; die "configuring against a LAMMPS target without include/lammps failed"; }
grep -q -- "$work/other-prefix/include/lammps" build-other/CMakeFiles/sphexloplugin.dir/flags.make \
  || { cat build-other/CMakeFiles/sphexloplugin.dir/flags.make; die "the plugin does not get <prefix>/include/lammps"; }
say "LAMMPS_DIR with a target naming <prefix>/include: <prefix>/include/lammps added"
t_old=$((SECONDS - t0))

# 4. the MPI and restart tests against the Open MPI LAMMPS, in the README's environment
t0=$SECONDS
venv-sphexlo/bin/pip install -q "pytest>=7"
say "pytest: MPI and restart tests with $LAMMPS_PREFIX/bin/lmp and Open MPI's mpirun"
(cd "$root" && env LD_LIBRARY_PATH="$LAMMPS_PREFIX/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
   SPHEXLO_LMP="$LAMMPS_PREFIX/bin/lmp" SPHEXLO_MPIRUN=mpirun \
   LAMMPS_PLUGIN_PATH="$plugin_dir" SPHEXLO_PLUGIN="$plugin_dir/sphexloplugin.so" \
   "$work/venv-sphexlo/bin/python" -m pytest -q -p no:cacheprovider \
     unittest/python/test_parallel_restart.py \
     "unittest/python/test_axisymmetric.py::test_two_ranks_agree_with_one" \
     "unittest/python/test_contact.py::test_ranks_newton_and_restart" \
     "unittest/python/test_friction.py::test_ranks_newton_and_restart" \
     "unittest/python/test_pair_loop.py::test_vector_loop_matches_scalar_reference" \
     "unittest/python/test_walls.py::test_taylor_with_wall_on_one_and_two_ranks" \
     "unittest/python/test_python_api.py::test_fields_gathered_from_two_ranks" \
     unittest/python/test_collectives.py \
     unittest/python/test_plugin_lookup.py) \
  || die "the MPI and restart tests failed against the Open MPI LAMMPS"
t_pytest=$((SECONDS - t0))

say "timings (s): LAMMPS $t_lammps ($(cat "$cache/last-run")), README commands $t_readme, examples $t_examples, version and include checks $t_old, pytest $t_pytest, total $((SECONDS - t_start))"
say "dump comparisons:"
sed 's/^/openmpi.sh:   /' "$work/compare.txt"
