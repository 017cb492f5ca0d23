#!/usr/bin/env bash
# Runs a DEM validation case with both contact models and checks the modified MSDEM against the
# theory: its error (tools/compare_dem.py) must be below MAX_PERCENT; the original's is printed
# for the record, at its own (coarser) spacing because it needs many more steps.
# Usage: check_dem_case.sh GENCASE BLOCKSPH ROOT CASE DP DP_ORIGINAL MAX_PERCENT WORKDIR
set -u
gencase="$1"; blocksph="$2"; root="$3"; case_name="$4"; dp="$5"; dp_original="$6"; max="$7"
work="$8"
rm -rf "$work"; mkdir -p "$work"
for model in modified original; do
    spacing=$dp; [ "$model" = original ] && spacing=$dp_original
    "$gencase" "$root/xml_cases/$case_name/${case_name}_Def.xml" "$work/g_$model/$case_name" \
        --dp "$spacing" --no-vtk >"$work/gencase.log" 2>&1 || { cat "$work/gencase.log"; exit 1; }
    rc=0
    # One thread: small DEM scenes gain nothing from two, and ctest -j2 runs two tests at once.
    "$blocksph" "$work/g_$model/$case_name" "$work/$model" --dem "$model" --no-vtk --threads 1 \
        >"$work/$model.log" 2>&1 || rc=$?
    # Exit 3 (unstable) is a result for the original model; for the modified it fails the test.
    if [ "$rc" -ne 0 ] && { [ "$model" = modified ] || [ "$rc" -ne 3 ]; }; then
        echo "FAIL: blocksph --dem $model exit $rc"; tail -5 "$work/$model.log"; exit 1
    fi
    grep -m1 "wall time" "$work/$model.log" | sed "s/^/$model (dp $spacing): /"
done
/usr/bin/python3 "$root/tools/compare_dem.py" "$case_name" --runs "modified=$work/modified" \
    "original=$work/original" --png "$work/$case_name.png" --json "$work/$case_name.json" || exit 1
/usr/bin/python3 - "$work/$case_name.json" "$max" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); limit = float(sys.argv[2])
m = d["runs"]["modified"]; o = d["runs"]["original"]
print(f'{d["case"]}: {d["metric"]}: modified {m["error_percent"]:.3f} % (limit {limit} %), '
      f'original {o["error_percent"]:.3f} % (recorded)')
sys.exit(0 if m["coverage"] > 0.999 and m["error_percent"] < limit else 1)
PY
