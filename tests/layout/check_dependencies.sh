#!/bin/sh
# tests/layout/check_dependencies.sh ROOT: the module dependency direction of STYLE.md ("One
# concept per file") and docs/ARCHITECTURE.md ("Dependencies"), checked on the #include lines
# of ROOT's sources (*.h, *.hpp, *.cpp):
#   raster/            includes no formats/, frontends/, SDL or CLI11 header
#   formats/           includes no raster/, frontends/, SDL or CLI11 header
#   frontends/viewer/  includes no frontends/cli/, frontends/window/, SDL or CLI11 header
#                      (the viewer library sits below both programs)
#   frontends/cli/     includes no frontends/window/ or SDL header
#   frontends/ headers include no CLI11 header (only .cpp files do: frontends/cli/cli11_fwd.h)
# so frontends -> formats, raster; SDL only in frontends/window; CLI11 only in frontends/cli.
# Prints every include that breaks a rule as FILE:LINE: the line, and why; exits 1 if there is
# one, 2 on a bad argument, 0 otherwise (with a count of the files scanned, so that a tree
# with no sources cannot pass silently: that is exit 1 too).
# tests/layout/test_check_dependencies.sh proves that each rule catches a planted violation.
set -u
root=${1:-}
[ -n "$root" ] && [ -d "$root" ] || { echo "usage: $0 ROOT (the repository)" >&2; exit 2; }
cd "$root" || exit 2

include='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]'
sdl='SDL[0-9]*[/.]'
cli11='CLI/'
violations=0
scanned=0

# check DIR REGEX WHY [headers]: every include in DIR's sources (with "headers": its *.h and
# *.hpp only, not counted again as scanned) whose path matches REGEX is a violation.
check() {
    dir=$1 forbidden=$2 why=$3 only=${4:-}
    [ -d "$dir" ] || return 0
    if [ "$only" = headers ]; then
        files=$(find "$dir" -type f \( -name '*.h' -o -name '*.hpp' \) | sort)
    else
        files=$(find "$dir" -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' \) | sort)
    fi
    for file in $files; do
        [ "$only" = headers ] || scanned=$((scanned + 1))
        # grep -n prefixes LINE:, so the second pattern allows for it.
        hits=$(grep -nE "$include($forbidden)" "$file")
        [ -n "$hits" ] || continue
        echo "$hits" | while IFS= read -r hit; do
            echo "$file:${hit%%:*}: ${hit#*:}    <- $why"
        done
        violations=$((violations + $(echo "$hits" | wc -l)))
    done
}

check raster "formats/|frontends/|$sdl|$cli11" \
    "raster/ includes no formats/, frontends/, SDL or CLI11"
check formats "raster/|frontends/|$sdl|$cli11" \
    "formats/ includes no raster/, frontends/, SDL or CLI11"
check frontends/viewer "frontends/cli/|frontends/window/|$sdl|$cli11" \
    "frontends/viewer/ includes no frontends/cli/, frontends/window/, SDL or CLI11"
check frontends/cli "frontends/window/|$sdl" \
    "frontends/cli/ includes no frontends/window/ or SDL (SDL is frontends/window's alone)"
check frontends "$cli11" \
    "a frontends/ header includes no CLI11 (a .cpp does; headers use frontends/cli/cli11_fwd.h)" headers

if [ "$scanned" -eq 0 ]; then
    echo "FAILED: no sources under $root/{raster,formats,frontends/viewer,frontends/cli}"
    exit 1
fi
if [ "$violations" -gt 0 ]; then
    echo "FAILED: $violations include(s) against the dependency direction in $scanned files"
    exit 1
fi
echo "dependency direction kept: $scanned files scanned, no include against it"
