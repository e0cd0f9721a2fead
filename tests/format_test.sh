#!/usr/bin/env bash
# The house style (.clang-format) over every C++ source and header of the project: fails, naming each file
# and line that clang-format would change. Usage: format_test.sh SOURCE_DIR
set -uo pipefail
root=${1:?usage: format_test.sh SOURCE_DIR}
cd "$root" || exit 1
command -v clang-format >/dev/null || { echo "format_test: clang-format not found (scripts/setup.sh installs it)"; exit 1; }
mapfile -t files < <(find engine tests shaders \( -name '*.cpp' -o -name '*.h' \) -type f | sort)
[ ${#files[@]} -gt 50 ] || { echo "format_test: only ${#files[@]} C++ files found under $root"; exit 1; }
if ! report=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
    grep -E '^[^ ].*: error:' <<<"$report" | sed 's/ error: code should be clang-formatted.*//' | sort -u
    echo "FAIL: clang-format would change the files above (clang-format -i FILE)"
    exit 1
fi
echo "${#files[@]} files formatted as .clang-format says"
