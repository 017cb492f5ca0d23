#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the default case end to end and says where
# the results are. Usage: tools/run.sh [CASE]   (CASE = a folder of xml_cases/, default BallBowl2D)
#
# Today "end to end" is gencase (particles, normals, body properties, VTK) and a plot of the
# particles with their surface normals; the blocksph solver joins when it lands (issues 3-5).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
case_name="${1:-BallBowl2D}"
case_file="$root/xml_cases/$case_name/${case_name}_Def.xml"
[ -f "$case_file" ] || { echo "run.sh: no case $case_file" >&2; exit 2; }

"$root/tools/install_deps.sh"
"$root/tools/build.sh"
bin="${BLOCKSPH_BUILD_DIR:-$root/build}/bin"

out="$root/out/$case_name"
rm -rf "$out"
mkdir -p "$out"
echo "== gencase $case_name"
"$bin/gencase" "$case_file" "$out/$case_name" | tee "$out/gencase.log"
echo "== plot"
/usr/bin/python3 "$root/tools/plot_particles.py" "$out/$case_name.bsp" "$out/${case_name}_particles.png"

echo
echo "Results of $case_name are in $out:"
row() { printf '  %-28s %s\n' "$1" "$2"; }
row "$case_name.xml" "resolved case (constants, particle blocks, body properties)"
row "$case_name.bsp" "particles (binary; doc/file-formats.md)"
row "${case_name}_All.vtp" "particles for ParaView (also _Bound.vtp, _Fluid.vtp)"
row "${case_name}_particles.png" "particles coloured by type, with boundary surface normals"
row "gencase.log" "the gencase log"
