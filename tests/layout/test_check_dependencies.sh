#!/bin/sh
# tests/layout/test_check_dependencies.sh CHECKER: proves that check_dependencies.sh can fail.
# In a scratch tree with one clean file per module it must pass; then, one at a time, an
# include that breaks each rule is planted (on line 3 of a file) and the checker must exit 1
# naming that FILE:3. An empty tree must fail too. Prints one line per case; exits 1 if any
# case went wrong.
set -u
checker=${1:?usage: $0 CHECKER}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/facet-layout.XXXXXX") || exit 1
trap 'rm -rf "$scratch"' EXIT
failures=0

clean_tree() {
    rm -rf "$scratch/tree"
    for dir in raster formats/stl frontends/viewer frontends/cli frontends/window; do
        mkdir -p "$scratch/tree/$dir"
    done
    printf '// ok\n#include "raster/state.h"\n#include <vector>\n' >"$scratch/tree/raster/a.h"
    printf '// ok\n#include "formats/scene.h"\n#include <zlib.h>\n' >"$scratch/tree/formats/stl/a.cpp"
    printf '// ok\n#include "raster/state.h"\n#include "formats/scene.h"\n' \
        >"$scratch/tree/frontends/viewer/a.cpp"
    printf '// ok\n#include "frontends/viewer/a.h"\n#include <CLI/CLI.hpp>\n' \
        >"$scratch/tree/frontends/cli/a.cpp"
    printf '// ok\n#include "frontends/cli/cli11_fwd.h"\n' >"$scratch/tree/frontends/cli/a.h"
    printf '// ok\n#include <SDL2/SDL.h>\n#include "frontends/cli/a.h"\n' \
        >"$scratch/tree/frontends/window/a.cpp"
}

# expect_violation FILE INCLUDE: with INCLUDE as line 3 of FILE, the checker fails naming FILE:3.
expect_violation() {
    file=$1 line=$2
    clean_tree
    printf '// planted\n// by the test\n%s\n' "$line" >"$scratch/tree/$file"
    out=$(sh "$checker" "$scratch/tree" 2>&1)
    rc=$?
    if [ "$rc" -eq 1 ] && printf '%s\n' "$out" | grep -qF "$file:3:"; then
        echo "ok: caught $file:3: $line"
    else
        echo "WRONG: $file:3: $line not caught (exit $rc):"
        printf '%s\n' "$out"
        failures=$((failures + 1))
    fi
}

clean_tree
if out=$(sh "$checker" "$scratch/tree" 2>&1); then
    echo "ok: a clean tree passes"
else
    echo "WRONG: a clean tree fails:"
    printf '%s\n' "$out"
    failures=$((failures + 1))
fi

expect_violation raster/b.cpp '#include "formats/scene.h"'
expect_violation raster/b.h '#include "frontends/viewer/camera.h"'
expect_violation raster/b.h '  #  include <SDL2/SDL.h>'
expect_violation formats/stl/b.cpp '#include "raster/renderer.h"'
expect_violation formats/b.h '#include "frontends/cli/cli.h"'
expect_violation formats/b.hpp '#include <CLI/CLI.hpp>'
expect_violation frontends/viewer/b.cpp '#include <CLI/CLI.hpp>'
expect_violation frontends/viewer/b.h '#include <SDL.h>'
expect_violation frontends/viewer/b.h '#include "frontends/cli/render_command.h"'
expect_violation frontends/viewer/b.cpp '#include "frontends/window/window.h"'
expect_violation frontends/cli/b.cpp '#include <SDL2/SDL_events.h>'
expect_violation frontends/cli/b.h '#include "frontends/window/window.h"'
expect_violation frontends/cli/b.h '#include <CLI/CLI.hpp>'
expect_violation frontends/window/b.hpp '#include <CLI/App.hpp>'

rm -rf "$scratch/tree" && mkdir -p "$scratch/tree"
if sh "$checker" "$scratch/tree" >/dev/null 2>&1; then
    echo "WRONG: an empty tree passes"
    failures=$((failures + 1))
else
    echo "ok: an empty tree fails"
fi

[ "$failures" -eq 0 ] || { echo "FAILED: $failures case(s)"; exit 1; }
echo "check_dependencies.sh catches every planted violation"
