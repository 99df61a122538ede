#!/bin/bash
# Paired run of `imucal allan` (two builds) against AllanTools on the same recording (issue #14,
# docs/allan.md "Speed"): for each round, BEFORE, AFTER and AllanTools (numpy.load / loadtxt then
# allantools.oadev(taus='octave') per axis) one after the other; prints CPU (user + sys, s),
# wall (s) and peak RSS (KiB) from /usr/bin/time.
#   bench/allan_peer.sh ROUNDS DIR csv|npy BEFORE_IMUCAL AFTER_IMUCAL ALLANTOOLS_DIR
# DIR holds rate.csv (header gx,gy,gz) and rate.npy (float64, N x 3), 200 Hz. ALLANTOOLS_DIR is a
# checkout of aewallin/allantools (outside the repo); python3 is Debian's, with numpy.
# IMUCAL_ARGS (environment, optional) is appended to both imucal commands, e.g. "--no-fit" for
# AllanTools' own work (the octave OADEV only, no noise fit and its ~60 extra factors).
set -eu
R=$1 D=$2 IN=$3 BEFORE=$4 AFTER=$5 AT=$6
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/at_job.py" <<PY
import sys, numpy as np
sys.path.insert(0, '$AT')
import allantools
p = sys.argv[1]
y = np.load(p) if p.endswith('.npy') else np.loadtxt(p, delimiter=',', skiprows=1)
for k in range(y.shape[1]):
    allantools.oadev(y[:, k], rate=200.0, data_type='freq', taus='octave')
PY
for r in $(seq 1 "$R"); do
  for who in before after allantools; do
    case $who in
      before | after)
        B=$BEFORE
        [ "$who" = after ] && B=$AFTER
        if [ "$IN" = csv ]; then
          cmd="$B allan -i $D/rate.csv --rate 200 --taus octave -o $T/out.$who.json ${IMUCAL_ARGS:-}"
        else
          cmd="$B allan --format npy -i $D/rate.npy --column-names gx,gy,gz --rate 200 --taus octave -o $T/out.$who.json ${IMUCAL_ARGS:-}"
        fi
        ;;
      allantools) cmd="/usr/bin/python3 $T/at_job.py $D/rate.$IN" ;;
    esac
    /usr/bin/time -f "%U %S %e %M" -o "$T/t.txt" $cmd > /dev/null 2>&1
    read -r u s e m < "$T/t.txt"
    echo "$IN round $r $who cpu $(echo "$u + $s" | bc) s (user $u sys $s) wall $e s maxrss $m KiB"
  done
  cmp -s "$T/out.before.json" "$T/out.after.json" || echo "$IN round $r: before and after outputs differ (source path aside?)"
done
