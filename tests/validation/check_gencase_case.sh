#!/usr/bin/env bash
# Runs gencase on a case that must generate, and checks that every output exists and that the
# printed particle counts add up. Exit 77 (skip) when the case file is absent (../shared).
# Usage: check_gencase_case.sh GENCASE CASE_Def.xml WORKDIR
set -u
gencase="$1"; case_file="$2"; work="$3"
[ -f "$case_file" ] || { echo "skip: $case_file not present"; exit 77; }
name=$(basename "$case_file" .xml); name=${name%_Def}
rm -rf "$work"; mkdir -p "$work"
"$gencase" "$case_file" "$work/$name" >"$work/stdout" 2>"$work/stderr" || {
    echo "FAIL: gencase exit $?"; cat "$work/stderr"; exit 1; }
cat "$work/stdout"
for suffix in .xml .bsp _All.vtp _Bound.vtp _Fluid.vtp; do
    [ -s "$work/$name$suffix" ] || { echo "FAIL: $name$suffix missing"; exit 1; }
done
# "Particles: N (fixed a, moving b, floating c, fluid d)" must add up, and the blocks too.
read -r total a b c d < <(sed -n 's/^Particles: \([0-9]*\) (fixed \([0-9]*\), moving \([0-9]*\), floating \([0-9]*\), fluid \([0-9]*\)).*/\1 \2 \3 \4 \5/p' "$work/stdout")
[ -n "${total:-}" ] || { echo "FAIL: no particle summary"; exit 1; }
[ $((a + b + c + d)) -eq "$total" ] || { echo "FAIL: counts do not add up"; exit 1; }
blocks=$(awk '/^  (fixed|moving|floating|fluid) /{s+=$5} END{print s+0}' "$work/stdout")
[ "$blocks" -eq "$total" ] || { echo "FAIL: mk blocks sum to $blocks, not $total"; exit 1; }
[ "$total" -gt 0 ] || { echo "FAIL: no particles"; exit 1; }
echo "ok: $total particles"
