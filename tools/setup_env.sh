# Shared set-up of the two README commands (sourced, not run): a virtual environment
# in .venv (or $SPHEXLO_VENV) with the LAMMPS wheel, MPICH, and SPH-EXLO built from this
# checkout and installed into it.
set -euo pipefail
SPHEXLO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SPHEXLO_VENV=${SPHEXLO_VENV:-$SPHEXLO_ROOT/.venv}

need_apt=()
command -v cmake >/dev/null 2>&1 || need_apt+=(cmake)
command -v c++ >/dev/null 2>&1 || need_apt+=(g++)
if [ "${SPHEXLO_NEED_GTEST:-0}" = 1 ] && [ ! -e /usr/include/gtest/gtest.h ]; then
  need_apt+=(libgtest-dev)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "sphexlo: installing ${need_apt[*]} with apt-get"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}"
  else
    echo "sphexlo: please install ${need_apt[*]} first" >&2
    exit 1
  fi
fi

if [ ! -x "$SPHEXLO_VENV/bin/python" ]; then
  echo "sphexlo: creating $SPHEXLO_VENV"
  python3 -m venv "$SPHEXLO_VENV"
fi
echo "sphexlo: building and installing the plugin into $SPHEXLO_VENV"
"$SPHEXLO_VENV/bin/python" -m pip install -q "$SPHEXLO_ROOT[wheel,test]"
export PATH="$SPHEXLO_VENV/bin:$PATH"
