#!/usr/bin/env bash
# Style and static checks: clang-format (must be clean) and clang-tidy (the checks in
# .clang-tidy; warnings are listed, the exit status says whether there were any).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'fuzz/*.cpp' 'python/src/*.cpp' 'python/src/*.hpp')
clang-format --dry-run -Werror "${files[@]}"
echo "lint: clang-format clean"
if [ "${1:-}" = "--tidy" ]; then
  [ -f build/release/compile_commands.json ] || bash scripts/build.sh release
  mapfile -t sources < <(git ls-files 'src/*.cpp')
  out=$(printf '%s\n' "${sources[@]}" | xargs -P"$(nproc)" -n4 clang-tidy -p build/release --quiet 2>/dev/null | grep -E 'warning:|error:' || true)
  if [ -n "$out" ]; then echo "$out"; exit 1; fi
  echo "lint: clang-tidy clean"
fi
