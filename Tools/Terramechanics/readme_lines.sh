#!/bin/sh
# readme_lines.sh: runs every line of README.md's ```sh blocks, in order, as a new user would after the build, and
# fails when one fails (issue 23: the README runs as written). The optional parts "[--option ...]" are left out,
# a line ending in "\" is joined with the next. The lines run in a scratch copy of the checkout (the tracked and
# new files; build/ and the tools' links point at this checkout's build), so that nothing here is written: the
# outputs land in the copy's out/ and Content/, which are removed at the end (README_LINES_KEEP=1 keeps them).
#
#   sh Tools/Terramechanics/readme_lines.sh         # after sh Tools/Terramechanics/build.sh
#
# README_LINES_SKIP_SUITE=1 skips the lines that run the whole physics_tests (CI runs the suite on its own); they
# are reported as skipped. Exit 0 when every line ran with exit 0, else 1; each line's status and time is printed.
set -u
here=$(cd "$(dirname "$0")/../.." && pwd)
readme="$here/README.md"
[ -f "$readme" ] || { echo "readme_lines.sh: no README.md at $here" >&2; exit 2; }
[ -d "$here/build" ] || { echo "readme_lines.sh: no build/ (run sh Tools/Terramechanics/build.sh first)" >&2; exit 2; }

scratch=$(mktemp -d "${TMPDIR:-/tmp}/acres_readme.XXXXXX") || exit 2
cleanup() { [ "${README_LINES_KEEP:-0}" = 1 ] && echo "kept $scratch" || rm -rf "$scratch"; }
trap cleanup EXIT INT TERM

# The scratch copy: the files git knows (tracked and new, not ignored), the build and the tools' links.
(cd "$here" && git ls-files -z -co --exclude-standard | xargs -0 cp --parents -t "$scratch" 2>/dev/null) ||
    { echo "readme_lines.sh: cannot copy the checkout" >&2; exit 2; }
ln -s "$here/build" "$scratch/build"
for b in terramechanics physics_tests terramechanics_bench; do
    [ -e "$here/build/Tools/Terramechanics/$b" ] && ln -sf "$here/build/Tools/Terramechanics/$b" "$scratch/Tools/Terramechanics/$b"
done

# The lines: inside ```sh fences, joined at a trailing backslash, optional [--...] groups removed.
lines="$scratch/.readme_lines"
awk '
    /^```sh[[:space:]]*$/ { inblock = 1; next }
    /^```/ { inblock = 0; next }
    inblock {
        line = $0
        if (sub(/\\[[:space:]]*$/, "", line)) { held = held line " "; next }
        line = held line; held = ""
        while (match(line, / \[--?[^]]*\]/)) line = substr(line, 1, RSTART - 1) substr(line, RSTART + RLENGTH)
        if (line ~ /^[[:space:]]*(#|$)/) next
        print line
    }' "$readme" >"$lines"

total=0; failed=0; skipped=0
start_all=$(date +%s)
while IFS= read -r line; do
    total=$((total + 1))
    case "$line" in
    *physics_tests*)
        if [ "${README_LINES_SKIP_SUITE:-0}" = 1 ] && ! printf '%s' "$line" | grep -q -- '--export'; then
            echo "skip  line $total: $line"; skipped=$((skipped + 1)); continue
        fi ;;
    esac
    t0=$(date +%s)
    (cd "$scratch" && sh -c "$line") >"$scratch/.out" 2>&1 </dev/null
    rc=$?
    t1=$(date +%s)
    if [ $rc -eq 0 ]; then
        echo "ok    line $total ($((t1 - t0)) s): $line"
    else
        failed=$((failed + 1))
        echo "FAIL  line $total ($((t1 - t0)) s, exit $rc): $line"
        tail -n 15 "$scratch/.out" | sed 's/^/      /'
    fi
done <"$lines"
echo "readme_lines.sh: $total lines, $failed failed, $skipped skipped, $(( $(date +%s) - start_all )) s"
[ "$total" -gt 0 ] && [ $failed -eq 0 ]
