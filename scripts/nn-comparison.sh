#!/usr/bin/env bash
# Issue #5's three-way comparison on the simulated sensor with nonlinear errors
# (preset xsens-mti-g-710-nonlinear, docs/imu-spec.md): classical only, hybrid (classical +
# residual network) and the thesis's pure network, plus the oracle, on unseen trajectories of the
# thesis's 5.3.4 kinds. docs/evaluation.md explains the set-up and gives the figures.
#   scripts/nn-comparison.sh [OUT_DIR] [DURATION_SCALE]      (defaults: build/nn-comparison, 0.25)
# Needs build/bin/imucal. About 10 minutes on 2 cores at the default scale.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/nn-comparison}
scale=${2:-0.25}
imucal=${IMUCAL:-$root/build/bin/imucal}
mkdir -p "$out"
cd "$out"
preset=(--preset xsens-mti-g-710-nonlinear)
sim() { "$imucal" simulate "${preset[@]}" "$@" > /dev/null; }
temp_profile() {  # FILE START_C DELTA_C SWING_C SWING_PERIOD_S PHASE_DEG
  printf '{"temperature": {"start_c": %s, "warmup_delta_c": %s, "swing_c": %s, "swing_period_s": %s, "swing_phase_deg": %s}}\n' \
    "$2" "$3" "$4" "$5" "$6" > "$1"
}

echo "== training set: step rates -2.5..+2.5 rad/s (41 levels) about each axis, warming and cooling; one dynamic run"
temp_profile warm.json 22 14 2 1200 0
temp_profile cool.json 36 -14 2 1200 90
temp_profile swing.json 28 0 5 300 0
sim --scenario step-rates --up z --rates=-2.5:2.5:41 --duration-scale "$scale" --imu warm.json --seed 11 -o train_z_warm.csv
sim --scenario step-rates --up z --rates=2.5:-2.5:41 --duration-scale "$scale" --imu cool.json --seed 12 -o train_z_cool.csv
sim --scenario step-rates --up x --rates=-2.5:2.5:41 --duration-scale "$scale" --imu warm.json --seed 13 -o train_x.csv
sim --scenario step-rates --up y --rates=2.5:-2.5:41 --duration-scale "$scale" --imu cool.json --seed 14 -o train_y.csv
sim --scenario dynamic --motion-seed 101 --motion-amplitude 1.6 --imu swing.json --seed 15 -o train_dynamic.csv

echo "== unseen test set (thesis 5.3.4): +1..-1 rad/s in halved steps (119), -1..+2 rad/s (60 steps), the dynamic run"
sim --scenario step-rates --rates=1:-1:119 --duration-scale "$scale" --seed 21 -o test_halved_steps.csv
sim --scenario step-rates --rates=-1:2:60 --duration-scale "$scale" --seed 22 -o test_minus1_to_plus2.csv
sim --scenario dynamic --seed 23 -o test_dynamic.csv

echo "== classical calibration the thesis's way: six-position + rate test (imucal calibrate --method lsq)"
sim --scenario six-position --seed 31 -o six.csv
sim --scenario rate-test --seed 32 -o rate.csv
"$imucal" calibrate --method lsq -i six.csv -i rate.csv -o classical_turntable.cal.json > /dev/null
"$imucal" export -i classical_turntable.cal.json -o classical_turntable.bin > /dev/null

train_list='["train_z_warm.csv", "train_z_cool.csv", "train_x.csv", "train_y.csv", "train_dynamic.csv"]'
layers='[{"type": "dense", "out": 24, "activation": "tanh"}, {"type": "dense", "out": 3, "activation": "none"}]'
training='{"optimizer": "lm", "max_epochs": 200, "split": [0.8, 0.2], "split_blocks": 40, "sample_stride": 16,
           "validation_patience": 8, "seed": 1}'
config() {  # FILE CALIBRATION MODE
  cat > "$1" <<JSON
{ "data": { "train": $train_list },
  "calibration": "$2",
  "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
  "model": { "inputs": ["gx", "gy", "gz", "ax", "ay", "az", "temp"], "outputs": ["gx", "gy", "gz"], "mode": "$3",
             "layers": $layers },
  "training": $training }
JSON
}
config hybrid.cfg.json fit residual
config pure.cfg.json none replace
echo "== training: hybrid (least-squares Eq. 2.14 fit on the training set, then a residual network)"
time "$imucal" train --config hybrid.cfg.json -o hybrid.model.json -q
echo "== training: pure network (the thesis's: raw samples in, rates out)"
time "$imucal" train --config pure.cfg.json -o pure.model.json -q

echo "== evaluation (RMS of 1 s means of the gyro error, deg/h; /oracle = over the oracle's)"
"$imucal" evaluate -i test_halved_steps.csv -i test_minus1_to_plus2.csv -i test_dynamic.csv \
  -m hybrid.model.bin --name hybrid -m pure.model.bin --name pure -m classical_turntable.bin --name "classical 6-pos+rate" \
  --json evaluation.json | tee evaluation.txt
