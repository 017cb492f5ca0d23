#!/usr/bin/env bash
# gencase speed and memory benchmark (doc/performance.md): a 3D box of about 10 million
# particles, with 1 and 2 threads, without and with the VTK files. Prints generation time,
# particles per second, total wall time and peak memory.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
bin="${BLOCKSPH_BUILD_DIR:-$root/build}/bin/gencase"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case_file="$root/benchmarks/gencase/Box10M_Def.xml"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
printf "%-8s %-8s %12s %12s %14s %10s %12s\n" threads vtk particles gen_s particles/s total_s peak_MiB
for threads in 1 2; do
    for vtk in no yes; do
        opts=(--threads "$threads"); [ "$vtk" = no ] && opts+=(--no-vtk)
        /usr/bin/time -f "%e %M" -o "$work/time" "$bin" "$case_file" "$work/out/Box" "${opts[@]}" >"$work/log"
        read -r total kib <"$work/time"
        np=$(sed -n 's/^Particles: \([0-9]*\).*/\1/p' "$work/log")
        gen=$(sed -n 's/^Time: generation \([0-9.]*\) s.*/\1/p' "$work/log")
        rate=$(awk -v n="$np" -v t="$gen" 'BEGIN{printf "%.3g", n/t}')
        printf "%-8s %-8s %12s %12s %14s %10s %12d\n" "$threads" "$vtk" "$np" "$gen" "$rate" "$total" $((kib / 1024))
        rm -rf "$work/out"
    done
done
