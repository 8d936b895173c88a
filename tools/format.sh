#!/usr/bin/env bash
# Apply the LAMMPS formatting (.clang-format, the settings of LAMMPS's src/.clang-format)
# to the C++ sources of the plugin and of the unit tests, in place.
#   bash tools/format.sh            # every file of src/SPH-EXLO and unittest/cpp
#   bash tools/format.sh FILE ...   # only these
# CLANG_FORMAT selects the binary (default: clang-format).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
CLANG_FORMAT=${CLANG_FORMAT:-clang-format}
command -v "$CLANG_FORMAT" >/dev/null || { echo "format.sh: no $CLANG_FORMAT (apt-get install clang-format)" >&2; exit 1; }
if [ $# -gt 0 ]; then files=("$@"); else
  mapfile -t files < <(find src/SPH-EXLO unittest/cpp -name '*.cpp' -o -name '*.h' | sort)
fi
"$CLANG_FORMAT" -i --style=file "${files[@]}"
echo "format.sh: formatted ${#files[@]} files with $("$CLANG_FORMAT" --version)"
