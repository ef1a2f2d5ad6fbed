#!/usr/bin/env bash
# Fails, naming the files and lines, when a C++ source of the project is not laid out as
# .clang-format says (STYLE §15: Google base, 100 columns, no bin-packing). `make test` runs it
# as the CTest test Style.SourcesAreClangFormatted; `clang-format -i FILE` mends a file.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
if ! command -v clang-format > /dev/null; then
  echo "check-format: clang-format not found (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
find src apps tests bench examples fuzz \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print0 |
  sort -z | xargs -0 clang-format --dry-run -Werror
