#!/usr/bin/env bash
# Runs the DEM validation cases (paper Figs. 4-5) with both contact models and compares them with
# the theory: out/dem/CASE/{original,modified}/ and out/dem/CASE.png / CASE.json.
# Usage: tools/dem_cases.sh [CASE ...]   (default: BallBowl2D BoxTopple2D BoxWall2D)
# Needs build/bin/gencase and build/bin/blocksph (tools/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/out/dem"
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(BallBowl2D BoxTopple2D BoxWall2D)
for bin in gencase blocksph; do
    [ -x "$root/build/bin/$bin" ] || { echo "missing build/bin/$bin: run tools/build.sh" >&2; exit 1; }
done
for c in "${cases[@]}"; do
    mkdir -p "$out/$c"
    "$root/build/bin/gencase" "$root/xml_cases/$c/${c}_Def.xml" "$out/$c/gencase/$c" --no-vtk >/dev/null
    for model in original modified; do
        echo "== $c ($model)"
        "$root/build/bin/blocksph" "$out/$c/gencase/$c" "$out/$c/$model" --dem "$model" --no-vtk >/dev/null
    done
    /usr/bin/python3 "$root/tools/compare_dem.py" "$c" --runs "original=$out/$c/original" \
        "modified=$out/$c/modified" --png "$out/$c.png" --json "$out/$c.json"
done
