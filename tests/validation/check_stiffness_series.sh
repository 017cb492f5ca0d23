#!/usr/bin/env bash
# The modified MSDEM tends to the rigid theory as the contacts stiffen (doc/theory.md "Compliance
# of a block face on its corner"): BoxTopple2D at dp DP and each Young's modulus E, against the
# reference with the corners rounded to dp/2. Each tenfold E must divide both the velocity error
# (to the first landing) and the landing lead by a factor in [RATIO_MIN, RATIO_MAX] per decade
# (measured 2.0-2.1 at dp 0.02, close to E^(-1/3) = 2.15: doc/validation.md "Contact stiffness"),
# so the error vanishes in the rigid limit; and the lead must stay a lead (the compliant
# multi-sphere corner tips early, never late).
# Usage: check_stiffness_series.sh GENCASE BLOCKSPH ROOT DP WORKDIR RATIO_MIN RATIO_MAX E1 E2 [E3 ...]
set -u
gencase="$1"; blocksph="$2"; root="$3"; dp="$4"; work="$5"; ratio_min="$6"; ratio_max="$7"
shift 7
rm -rf "$work"; mkdir -p "$work"
runs=()
for e in "$@"; do
    d="$work/E$e"; mkdir -p "$d"
    /usr/bin/python3 "$root/tools/theory/box_cases.py" BoxTopple2D "$dp" "$d/BoxTopple2D_Def.xml" \
        --young-modulus "$e" || { echo "FAIL: box_cases.py E=$e"; exit 1; }
    "$gencase" "$d/BoxTopple2D_Def.xml" "$d/g/BoxTopple2D" --no-vtk >"$d/gencase.log" 2>&1 ||
        { cat "$d/gencase.log"; exit 1; }
    "$blocksph" "$d/g/BoxTopple2D" "$d/run" --dem modified --no-vtk --threads 1 --tmax 1.25 \
        >"$d/run.log" 2>&1 || { echo "FAIL: blocksph E=$e"; tail -5 "$d/run.log"; exit 1; }
    runs+=("E$e=$d/run")
done
/usr/bin/python3 "$root/tools/compare_dem.py" BoxTopple2D --corner-radius \
    "$(/usr/bin/python3 -c "print($dp / 2)")" --runs "${runs[@]}" --png "$work/series.png" \
    --json "$work/series.json" || exit 1
/usr/bin/python3 - "$work/series.json" "$ratio_min" "$ratio_max" "$@" <<'PY'
import json, math, sys
result, lo, hi, moduli = json.load(open(sys.argv[1])), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4:]
rows = [result["runs"]["E" + e] for e in moduli]
ok = True
for e, r in zip(moduli, rows):
    lead = r["landing_error_ms"]
    print(f"E = {e} Pa: error {r['error_percent']:.3f} %, landing {lead:+.1f} ms")
    ok = ok and lead is not None and lead < 0 and r["coverage"] > 0.999
for (e0, r0), (e1, r1) in zip(zip(moduli, rows), zip(moduli[1:], rows[1:])):
    decades = math.log10(float(e1) / float(e0))
    for name, a, b in (("error", r0["error_percent"], r1["error_percent"]),
                       ("landing lead", -r0["landing_error_ms"], -r1["landing_error_ms"])):
        per_decade = (a / b) ** (1.0 / decades)
        print(f"  {e0} -> {e1}: {name} divided by {per_decade:.2f} per decade "
              f"(allowed {lo}-{hi})")
        ok = ok and lo <= per_decade <= hi
sys.exit(0 if ok else 1)
PY
