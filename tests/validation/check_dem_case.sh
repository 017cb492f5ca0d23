#!/usr/bin/env bash
# Runs a DEM validation case with both contact models and checks the modified MSDEM against the
# theory: its error (tools/compare_dem.py) must be below MAX_PERCENT; the original's is printed
# for the record (and must stay below ORIGINAL_MAX when given), at its own spacing because it
# needs many more steps.
# Usage: check_dem_case.sh GENCASE BLOCKSPH ROOT CASE DP DP_ORIGINAL MAX_PERCENT WORKDIR
#                          [TMAX [ORIGINAL_MAX [LANDING_MAX]]]
# LANDING_MAX (box cases, %): the modified run must land within this share of the theory's
# landing time (compare_dem.py compares the velocities up to the first landing and reports the
# landing time separately).
# The box cases (BoxTopple2D, BoxWall2D) are written at each dp by tools/theory/box_cases.py
# (their particles sit on odd multiples of dp/2, which gencase --dp alone cannot move) and each
# model's run is compared with the reference whose corners are rounded to that run's dp/2 (the
# multi-sphere box's contact surface, compare_dem.py --corner-radius). TMAX (s, optional) ends
# the runs early: nothing after the theory's landing is compared.
set -u
gencase="$1"; blocksph="$2"; root="$3"; case_name="$4"; dp="$5"; dp_original="$6"; max="$7"
work="$8"; tmax="${9:-}"; original_max="${10:-}"; landing_max="${11:-}"
rm -rf "$work"; mkdir -p "$work"
is_box=0
case "$case_name" in BoxTopple2D | BoxWall2D) is_box=1 ;; esac
for model in modified original; do
    spacing=$dp; [ "$model" = original ] && spacing=$dp_original
    if [ "$is_box" -eq 1 ]; then
        def="$work/${case_name}_dp${spacing}_Def.xml"
        /usr/bin/python3 "$root/tools/theory/box_cases.py" "$case_name" "$spacing" "$def" ||
            { echo "FAIL: box_cases.py $case_name $spacing"; exit 1; }
        gencase_args=("$def" "$work/g_$model/$case_name" --no-vtk)
    else
        gencase_args=("$root/xml_cases/$case_name/${case_name}_Def.xml" "$work/g_$model/$case_name"
                      --dp "$spacing" --no-vtk)
    fi
    "$gencase" "${gencase_args[@]}" >"$work/gencase.log" 2>&1 || { cat "$work/gencase.log"; exit 1; }
    run_args=(--dem "$model" --no-vtk --threads 1)
    [ -n "$tmax" ] && run_args+=(--tmax "$tmax")
    rc=0
    # One thread: small DEM scenes gain nothing from two, and ctest -j2 runs two tests at once.
    "$blocksph" "$work/g_$model/$case_name" "$work/$model" "${run_args[@]}" \
        >"$work/$model.log" 2>&1 || rc=$?
    # Exit 3 (unstable) is a result for the original model; for the modified it fails the test.
    if [ "$rc" -ne 0 ] && { [ "$model" = modified ] || [ "$rc" -ne 3 ]; }; then
        echo "FAIL: blocksph --dem $model exit $rc"; tail -5 "$work/$model.log"; exit 1
    fi
    grep -m1 "wall time" "$work/$model.log" | sed "s/^/$model (dp $spacing): /"
    reference=()
    if [ "$is_box" -eq 1 ]; then
        reference=(--corner-radius "$(/usr/bin/python3 -c "print($spacing / 2)")")
    fi
    /usr/bin/python3 "$root/tools/compare_dem.py" "$case_name" --runs "$model=$work/$model" \
        "${reference[@]}" --png "$work/${case_name}_$model.png" \
        --json "$work/${case_name}_$model.json" || exit 1
done
/usr/bin/python3 - "$work/${case_name}_modified.json" "$work/${case_name}_original.json" "$max" \
    "$original_max" "$landing_max" <<'PY'
import json, sys
m_file, o_file, limit, o_limit, l_limit = (sys.argv[1], sys.argv[2], float(sys.argv[3]),
                                           sys.argv[4], sys.argv[5])
m_run, o_run = json.load(open(m_file)), json.load(open(o_file))
m, o = m_run["runs"]["modified"], o_run["runs"]["original"]
ref = "" if not m_run.get("corner_radius_m") else " (corners rounded to dp/2)"
print(f'{m_run["case"]}: {m_run["metric"]}{ref}: modified {m["error_percent"]:.3f} % '
      f'(limit {limit} %), original {o["error_percent"]:.3f} % (recorded'
      + (f', limit {o_limit} %)' if o_limit else ')'))
ok = m["coverage"] > 0.999 and m["error_percent"] < limit
if o_limit:
    ok = ok and o["error_percent"] < float(o_limit)


def landing(r):
    e = r.get("landing_error_percent")
    return "none" if e is None else f'{r["landing_error_ms"]:+.1f} ms ({e:+.2f} %)'


if "landing_s" in m:
    print(f'landing against the theory ({m_run["theory_landing_s"]:.4f} s): modified '
          f'{landing(m)}' + (f' (limit {l_limit} %)' if l_limit else '')
          + f', original {landing(o)} (recorded)')
if l_limit:
    e = m.get("landing_error_percent")
    ok = ok and e is not None and abs(e) < float(l_limit)
sys.exit(0 if ok else 1)
PY
