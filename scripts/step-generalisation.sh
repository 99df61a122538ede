#!/usr/bin/env bash
# Issue 11's second table (docs/evaluation.md#trained-on-turntable-steps): corrections fitted on what
# a single-axis rate table produces -- step rates, each axis up in turn, 21 levels from -1 to +1
# rad/s held 20 s, on the nonlinear preset over a drifting temperature, truth from the test protocol
# only (`simulate --no-truth` + `imucal truth`) -- scored on three unseen tests: +1 to -1 rad/s in 41
# halved steps held 10 s, three-axis dynamic motion, and -1 to +2 rad/s. The structured model's rows:
# on the table's holds alone (the accelerometer from a six-position test's CAL.json: --accel-from), and
# with the six-position recording (truth from its protocol) among the holds, whose up and down poses
# observe the gyro g-sensitivity G and the accelerometer jointly with the rate holds. Two hybrids on
# top of the latter: a network on 1 s window means, and a network whose only input is temperature.
#   scripts/step-generalisation.sh [OUT_DIR]      (default build/step-generalisation)
# Needs build/bin/imucal. About two minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/step-generalisation}
imucal=${IMUCAL:-$root/build/bin/imucal}
mkdir -p "$out"
cd "$out"
spec() {  # FILE START_C RAMP_DELTA_C RAMP_S: the nonlinear preset on a linear temperature ramp
  printf '{"preset": "xsens-mti-g-710-nonlinear", "temperature": {"start_c": %s, "warmup_delta_c": 0, "swing_c": 0, "ramp_delta_c": %s, "ramp_duration_s": %s}}\n' \
    "$2" "$3" "$4" > "$1"
}
hold20=$(awk 'BEGIN { printf "%.6f", 20 / 120 }')  # step-rates holds are 120 s at scale 1
hold10=$(awk 'BEGIN { printf "%.6f", 10 / 120 }')

# Two training protocols: the levels swept once (-1 -> +1), as a table script would, and swept
# both ways (-1 -> +1 -> -1). During a monotonic temperature drift the one-way sweep confounds the
# scale tempco with the quadratic scale (the level is a linear function of time, so s u ~ a s + b s^2):
# `--method holds` refuses it (and says to sweep both ways). The two-way sweep separates them.
up_down=$(awk 'BEGIN { for (i = 0; i <= 20; i++) printf "%s%.1f", (i ? "," : ""), -1 + 0.1 * i;
                      for (i = 19; i >= 0; i--) printf ",%.1f", -1 + 0.1 * i }')
for sweep in one-way two-way; do
  rates=--rates=-1:1:21
  ramp_s=500
  if [ "$sweep" = two-way ]; then rates=--rates=$up_down; ramp_s=950; fi
  echo "== training ($sweep): step-rates -1..+1 rad/s (21 levels, 20 s), x, y, z up in turn, 20 -> 41 degC; truth from the protocol"
  seed=100
  start=20
  for up in x y z; do
    spec "train_$up.json" "$start" 7 "$ramp_s"
    "$imucal" simulate --scenario step-rates --imu "train_$up.json" --up "$up" "$rates" --duration-scale "$hold20" \
      --seed $((++seed)) --no-truth --protocol-out "train_${sweep}_$up.protocol.json" -o "train_${sweep}_${up}_bench.csv" > /dev/null
    # 1.7 s rests at both ends: 0.4 s windows, 0.2 s guards; the 0.1 rad/s levels are above a 2 deg/s static limit
    "$imucal" truth -i "train_${sweep}_${up}_bench.csv" --protocol "train_${sweep}_$up.protocol.json" --window 0.4 \
      --guard 0.2 --min-segment 0.2 --static-rate 2 -o "train_${sweep}_$up.csv" | tail -n 1
    start=$((start + 7))
  done
done
# The accelerometer is not observable from up-only poses (bias and scale confounded), nor is the
# gyro's G (row i sees b_i + G_i . f at three f): a six-position test at one temperature observes both.
# Recorded as a bench would (no truth columns), it gives the classical calibration (lsq, with a rate
# test) of the first row and the accelerometer of --accel-from; with truth from its protocol, its
# static holds join the rate holds in the structured fit.
spec six.json 30 0 1
"$imucal" simulate --scenario six-position --imu six.json --seed 99 --no-truth --protocol-out six.protocol.json \
  -o six_bench.csv > /dev/null
"$imucal" truth -i six_bench.csv --protocol six.protocol.json -o six_truth.csv | tail -n 1
"$imucal" simulate --scenario rate-test --imu six.json --seed 98 -o rate.csv > /dev/null
"$imucal" calibrate --method lsq -i six_bench.csv -i rate.csv -o six.cal.json > /dev/null

echo "== unseen tests (simulator truth, for scoring only)"
spec test_steps.json 24 10 600
"$imucal" simulate --scenario step-rates --imu test_steps.json --rates=1:-1:41 --duration-scale "$hold10" --seed 201 \
  -o test_halved_steps.csv > /dev/null
spec test_dyn.json 38 -12 420
"$imucal" simulate --scenario dynamic --imu test_dyn.json --seed 202 -o test_dynamic.csv > /dev/null
spec test_ext.json 26 8 400
"$imucal" simulate --scenario step-rates --imu test_ext.json --rates=-1:2:31 --duration-scale "$hold10" --seed 203 \
  -o test_minus1_to_plus2.csv > /dev/null

echo "== corrections"
for sweep in one-way two-way; do
  train=(-i "train_${sweep}_x.csv" -i "train_${sweep}_y.csv" -i "train_${sweep}_z.csv")
  for m in linear structured; do
    deg=0
    if [ $m = structured ]; then deg=1; fi
    if "$imucal" calibrate --method holds "${train[@]}" --temp-degree $deg --accel-from six.cal.json \
      -o "$m-$sweep.cal.json" > "$m-$sweep.log" 2>&1; then
      tail -n +2 "$m-$sweep.log"
      "$imucal" export -i "$m-$sweep.cal.json" -o "$m-$sweep.bin" > /dev/null
    else
      echo "  $m ($sweep) refused: $(cat "$m-$sweep.log")"
    fi
  done
done
echo "  structured (two-way) + six-position statics among the holds (G and the accelerometer fitted jointly):"
"$imucal" calibrate --method holds "${train[@]}" -i six_truth.csv --temp-degree 1 -o structured-six.cal.json |
  tail -n +2
"$imucal" export -i structured-six.cal.json -o structured-six.bin > /dev/null
"$imucal" export -i six.cal.json -o six.bin > /dev/null

# Hybrids on top of structured-six, on the same training files: (1) a dense 7 -> 16 tanh -> 3 residual
# trained on 1 s window means of the holds (rows whose truth is finite and constant, 200 samples at
# 200 Hz: the noise averaged out of the inputs, as the structured fit's windows); (2) a dense 1 -> 8
# tanh -> 3 residual whose only input is temperature (it cannot see the rates, so it cannot learn the
# training levels). Both Levenberg-Marquardt, 40 epochs, split 0.8/0.2 in 40 blocks.
window_means() {  # CSV -> the means of 200-row windows of constant finite truth, metadata kept
  awk -v W=200 'BEGIN { FS = OFS = "," }
    /^#/ { print; next }
    !hdr { hdr = 1; print; nc = NF
           for (i = 1; i <= NF; i++) { if ($i ~ /^true_[ga][xyz]$/) tol[i] = ($i ~ /^true_g/) ? 1e-3 : 2e-2
                                       if ($i == "label") lab = i }
           next }
    { for (i in tol) if (tolower($i) == "nan") { n = 0; next }
      if (n > 0) for (i in tol) { d = $i - first[i]; if (d < 0) d = -d; if (d > tol[i]) n = 0 }
      if (n == 0) { for (i = 1; i <= nc; i++) { s[i] = 0; first[i] = $i }; l = lab ? $lab : "" }
      for (i = 1; i <= nc; i++) if (i != lab) s[i] += $i
      if (++n == W) { line = ""
        for (i = 1; i <= nc; i++) line = line (i > 1 ? OFS : "") (i == lab ? l : sprintf("%.12g", s[i] / n))
        print line; n = 0 } }' "$1"
}
files='"train_two-way_x.csv", "train_two-way_y.csv", "train_two-way_z.csv", "six_truth.csv"'
for f in train_two-way_x train_two-way_y train_two-way_z six_truth; do window_means "$f.csv" > "means_$f.csv"; done
hybrid() {  # NAME FILES INPUTS HIDDEN STRIDE
  printf '{ "data": { "train": [%s] }, "calibration": "structured-six.cal.json",
  "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
  "model": { "inputs": [%s], "outputs": ["gx", "gy", "gz"], "mode": "residual",
             "layers": [ { "type": "dense", "out": %s, "activation": "tanh" }, { "type": "dense", "out": 3, "activation": "none" } ] },
  "training": { "optimizer": "lm", "max_epochs": 40, "sample_stride": %s, "split": [0.8, 0.2], "split_blocks": 40, "seed": 1 } }\n' \
    "$2" "$3" "$4" "$5" > "$1.train.json"
  "$imucal" train --config "$1.train.json" -o "$1.json" -q 2> "$1.train.log" || { cat "$1.train.log"; exit 1; }
  echo "  $1: trained ($4 hidden, stride $5) -> $1.bin"
}
mean_files='"means_train_two-way_x.csv", "means_train_two-way_y.csv", "means_train_two-way_z.csv", "means_six_truth.csv"'
hybrid hybrid-window-means "$mean_files" '"gx", "gy", "gz", "ax", "ay", "az", "temp"' 16 1
hybrid hybrid-temperature-only "$files" '"temp"' 8 5

for t in test_halved_steps test_dynamic test_minus1_to_plus2; do
  echo "== $t"
  models=(-m six.bin --name classical-lsq)
  for m in linear-one-way structured-one-way linear-two-way structured-two-way structured-six \
    hybrid-window-means hybrid-temperature-only; do
    if [ -f "$m.bin" ]; then models+=(-m "$m.bin" --name "$m"); fi
  done
  "$imucal" evaluate -i "$t.csv" "${models[@]}"
done
