#!/usr/bin/env bash
# Monte Carlo of the demo's least-squares calibration over seeds: per parameter class, the RMS and
# worst |estimate - truth| against the fit's 1-sigma (white + correlated noise) and the accuracy goal (docs/calibration.md, "Accuracy").
# Usage: scripts/calibration-monte-carlo.sh [SEEDS (default 60)] [IMUCAL (default build/bin/imucal)]
# Each seed runs `imucal demo --seed N` (about 2 s); the output is a table on stdout.
set -euo pipefail
seeds=${1:-60}
imucal=${2:-build/bin/imucal}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for s in $(seq 1 "$seeds"); do "$imucal" demo --seed "$s" --out-dir "" >>"$out"; done
echo "lsq calibration error over $seeds seeds (each axis of each seed is one sample):"
printf "%-14s %-6s %9s %9s %13s %7s %7s\n" parameter unit rms worst "1-sigma" goal misses
awk '$NF=="yes"||$NF=="NO" {
       key=$1" "$2; unit[key]=$(NF-7); e=$(NF-3); if (e<0) e=-e
       n[key]++; s[key]+=e*e; if (e>m[key]) m[key]=e; sig[key]=$(NF-2); goal[key]=$(NF-1); if ($NF=="NO") bad[key]++ }
     END { for (k in n) printf "%-14s %-6s %9.3f %9.3f %13.3f %7.1f %7d\n", k, unit[k], sqrt(s[k]/n[k]), m[k], sig[k], goal[k], bad[k] }' "$out" | sort
