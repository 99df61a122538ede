#!/usr/bin/env bash
# Issue 10's temperature figure (docs/evaluation.md#temperature-terms-the-classical-chain-across-a-20-40-degc-ramp):
# the classical chain calibrated by `lsq` on six-position + rate-test recordings of the preset
# xsens-mti-g-710-nonlinear held at 20, 30 and 40 degC, without and with temperature terms
# (--temp-degree 1 and 2: bias and scale polynomials in T - T_ref, the quadratic scale q and the gyro
# g-sensitivity G), evaluated against the oracle on an unseen dynamic run over a 20 -> 40 degC ramp.
#   scripts/temperature-figure.sh [OUT_DIR]      (default build/temperature-figure)
# Needs build/bin/imucal. About a minute on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/temperature-figure}
imucal=${IMUCAL:-$root/build/bin/imucal}
mkdir -p "$out"
cd "$out"
const() {  # TEMP_C -> const<T>.json: the preset held at T (no warm-up, no swing)
  printf '{"preset": "xsens-mti-g-710-nonlinear", "temperature": {"start_c": %s, "warmup_delta_c": 0, "swing_c": 0}}\n' \
    "$1" > "const$1.json"
}
inputs=()
seed=10
for T in 20 30 40; do
  const "$T"
  "$imucal" simulate --scenario six-position --imu "const$T.json" --seed $((++seed)) -o "six_$T.csv" > /dev/null
  "$imucal" simulate --scenario rate-test --imu "const$T.json" --seed $((++seed)) -o "rate_$T.csv" > /dev/null
  inputs+=(-i "six_$T.csv" -i "rate_$T.csv")
done
printf '{"preset": "xsens-mti-g-710-nonlinear", "temperature": {"start_c": 20, "warmup_delta_c": 0, "swing_c": 0, "ramp_delta_c": 20, "ramp_duration_s": 420}}\n' > ramp.json
"$imucal" simulate --scenario dynamic --imu ramp.json --seed 77 -o test_dyn_ramp.csv > /dev/null

echo "== calibrate (lsq): linear, then temperature degree 1 and 2"
"$imucal" calibrate --method lsq "${inputs[@]}" -o lin.cal.json > /dev/null
for d in 1 2; do
  "$imucal" calibrate --method lsq "${inputs[@]}" --temp-degree $d -o "t$d.cal.json" | grep -E "temperature|quadratic|g-sensitivity"
done
for m in lin t1 t2; do "$imucal" export -i "$m.cal.json" -o "$m.bin" > /dev/null; done

echo "== unseen: dynamic motion on a 20 -> 40 degC ramp (RMS of 1 s window means, and / oracle)"
"$imucal" evaluate -i test_dyn_ramp.csv -m lin.bin --name linear -m t1.bin --name temp-deg1 -m t2.bin --name temp-deg2
