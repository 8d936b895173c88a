#!/usr/bin/env bash
# Check that the C++ sources follow .clang-format: clang-format --dry-run -Werror, which
# lists every line that tools/format.sh would change and exits non-zero if there is one.
#   bash tools/check_format.sh [DIR ...]    (default: src/SPH-EXLO)
# CLANG_FORMAT selects the binary (default: clang-format).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
CLANG_FORMAT=${CLANG_FORMAT:-clang-format}
command -v "$CLANG_FORMAT" >/dev/null || { echo "check_format.sh: no $CLANG_FORMAT (apt-get install clang-format)" >&2; exit 1; }
dirs=("$@"); [ ${#dirs[@]} -gt 0 ] || dirs=(src/SPH-EXLO)
mapfile -t files < <(find "${dirs[@]}" -name '*.cpp' -o -name '*.h' | sort)
"$CLANG_FORMAT" --dry-run -Werror --style=file "${files[@]}"
echo "check_format.sh: ${#files[@]} files follow .clang-format ($("$CLANG_FORMAT" --version))"
