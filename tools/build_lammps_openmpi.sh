#!/usr/bin/env bash
# Builds a LAMMPS of one's own against Debian's Open MPI, as a cluster user would, into a
# cache folder outside the clone, and prints where it is (last line: the cache folder).
#
#   bash tools/build_lammps_openmpi.sh            # prints e.g. /var/cache/sphexlo-lammps-20250204
#
# The source is Debian's source package of LAMMPS in Debian 13 "trixie", the current
# Debian stable release: lammps 20250204+dfsg.1-2 (upstream LAMMPS 4 Feb 2025). Stable,
# because its package no longer moves (sid's does, and its old tarballs leave the archive),
# because it is what a Debian-based cluster gets, and because the source comes through
# apt from Debian's signed archive, with the sha256 of its orig tarball pinned below as
# well. Debian 12's own package (29 Sep 2021) is too old for SPH-EXLO: see
# SPHEXLO_MIN_LAMMPS in CMakeLists.txt. Only the source index of trixie is read, through a
# private apt configuration under the cache folder; the machine's apt sources are left as
# they are.
#
# The build: PKG_PLUGIN, MPI (Open MPI from libopenmpi-dev), shared liblammps, no other
# package, installed into <cache>/prefix by `cmake --install` (the Python module is
# installed from <cache>/src/python by the README's cluster commands). A finished build is marked
# by <cache>/stamp, which holds the version and the options; a later run with the same
# stamp reuses it. Variables:
#   SPHEXLO_LAMMPS_CACHE  cache folder (default /var/cache/sphexlo-lammps-<version>)
#   SPHEXLO_JOBS          parallel compile jobs (default 2)
set -euo pipefail

deb_version=20250204+dfsg.1-2
upstream=20250204
orig=lammps_20250204+dfsg.1.orig.tar.xz
orig_sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
cache=${SPHEXLO_LAMMPS_CACHE:-/var/cache/sphexlo-lammps-$upstream}
jobs=${SPHEXLO_JOBS:-2}

die() { echo "build_lammps_openmpi: ERROR: $*" >&2; exit 1; }
say() { echo "build_lammps_openmpi: $*" >&2; }

options=(-D CMAKE_BUILD_TYPE=Release -D BUILD_MPI=on -D BUILD_OMP=off -D BUILD_SHARED_LIBS=on
  -D PKG_PLUGIN=on -D LAMMPS_SIZES=smallbig -D WITH_JPEG=off -D WITH_PNG=off -D WITH_GZIP=on
  -D WITH_FFMPEG=off -D WITH_CURL=off -D BUILD_TOOLS=off -D BUILD_DOC=off
  -D CMAKE_INSTALL_PREFIX="$cache/prefix"
  -D CMAKE_INSTALL_LIBDIR=lib -D CMAKE_INSTALL_RPATH="$cache/prefix/lib")
stamp_text="lammps $deb_version sha256 $orig_sha256 options ${options[*]}"

# the base packages of this path: compiler, CMake, Debian's Open MPI
need=()
command -v cmake >/dev/null 2>&1 || need+=(cmake)
command -v c++ >/dev/null 2>&1 || need+=(g++)
command -v xz >/dev/null 2>&1 || need+=(xz-utils)
[ -x /usr/bin/mpicxx.openmpi ] || need+=(libopenmpi-dev)
[ -x /usr/bin/mpirun.openmpi ] || need+=(openmpi-bin)
if [ ${#need[@]} -gt 0 ]; then
  [ "$(id -u)" = 0 ] || die "please install ${need[*]} (Debian packages) first"
  say "installing ${need[*]} with apt-get"
  apt-get update -qq >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >&2 \
    || die "apt-get install ${need[*]} failed"
fi

mkdir -p "$cache" || die "cannot create the cache folder $cache"
exec 9>"$cache/lock"
flock 9   # one build at a time in this cache

if [ -f "$cache/stamp" ] && [ "$(cat "$cache/stamp")" = "$stamp_text" ] \
   && [ -x "$cache/prefix/bin/lmp" ]; then
  say "reusing the LAMMPS $upstream build in $cache"
  echo "from the cache" > "$cache/last-run"
  echo "$cache"
  exit 0
fi
rm -f "$cache/stamp"
t0=$SECONDS

# 1. the source: Debian's source package, through a private apt configuration
if [ ! -f "$cache/src/.complete" ]; then
  apt_dir=$cache/apt
  mkdir -p "$apt_dir/etc" "$apt_dir/lists/partial" "$apt_dir/dl"
  cat > "$apt_dir/etc/trixie-src.sources" <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/etc"
    -o "Dir::State::Lists=$apt_dir/lists" -o Dir::Etc::Preferences=/dev/null
    -o Dir::Etc::PreferencesParts=/dev/null -o APT::Sandbox::User=root)
  if [ ! -f "$apt_dir/dl/$orig" ]; then
    say "reading Debian trixie's source index"
    apt-get "${apt_opts[@]}" update -qq >&2 || die "apt-get update of the trixie source index failed"
    # only the tarballs: the .dsc is not served to this machine, and the orig tarball is
    # checked against the signed index by apt and against the pinned sha256 below
    say "downloading the source package lammps=$deb_version"
    (cd "$apt_dir/dl" && apt-get "${apt_opts[@]}" source --download-only --tar-only -qq "lammps=$deb_version" >&2) \
      || die "apt-get source lammps=$deb_version failed (is the version still in trixie?)"
  fi
  echo "$orig_sha256  $apt_dir/dl/$orig" | sha256sum -c --status \
    || die "sha256 of $orig is not the pinned $orig_sha256"
  say "sha256 of $orig verified"
  rm -rf "$cache/src"
  mkdir -p "$cache/src"
  tar -xJf "$apt_dir/dl/$orig" -C "$cache/src" --strip-components=1 || die "cannot unpack $orig"
  [ -f "$cache/src/src/version.h" ] || die "$orig has no src/version.h"
  touch "$cache/src/.complete"
fi
t1=$SECONDS

# 2. configure, build, install
rm -rf "$cache/build" "$cache/prefix"
say "configuring LAMMPS $upstream with Open MPI"
cmake -S "$cache/src/cmake" -B "$cache/build" \
  -D MPI_CXX_COMPILER=/usr/bin/mpicxx.openmpi -D MPI_C_COMPILER=/usr/bin/mpicc.openmpi \
  -D MPIEXEC_EXECUTABLE=/usr/bin/mpirun.openmpi "${options[@]}" > "$cache/configure.log" 2>&1 \
  || { tail -40 "$cache/configure.log" >&2; die "configuring LAMMPS failed (log: $cache/configure.log)"; }
say "building LAMMPS $upstream with $jobs jobs (log: $cache/build.log)"
cmake --build "$cache/build" -j "$jobs" > "$cache/build.log" 2>&1 \
  || { tail -40 "$cache/build.log" >&2; die "building LAMMPS failed (log: $cache/build.log)"; }
cmake --install "$cache/build" > "$cache/install.log" 2>&1 \
  || { tail -40 "$cache/install.log" >&2; die "installing LAMMPS failed (log: $cache/install.log)"; }
[ -x "$cache/prefix/bin/lmp" ] || die "no $cache/prefix/bin/lmp after the install"
t2=$SECONDS
echo "$stamp_text" > "$cache/stamp"
say "LAMMPS $upstream: source $((t1 - t0)) s, build and install $((t2 - t1)) s"
echo "built from scratch: source $((t1 - t0)) s, build and install $((t2 - t1)) s" > "$cache/last-run"
echo "$cache"
