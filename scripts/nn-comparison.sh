#!/usr/bin/env bash
# The three-way comparison (docs/evaluation.md) on the simulated sensor with nonlinear errors
# (preset xsens-mti-g-710-nonlinear, docs/imu-spec.md): classical only, hybrid (classical +
# residual network) and the thesis's pure network, plus the oracle, on unseen trajectories of the
# thesis's 5.3.4 kinds. docs/evaluation.md explains the set-up and gives the figures.
#   scripts/nn-comparison.sh [OUT_DIR] [DURATION_SCALE]      (defaults: build/nn-comparison, 0.25)
# Needs build/bin/imucal. About 15-20 minutes on 2 cores at the default scale.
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

# The training set is dynamic motion only, on purpose: a rate target on step data (the thesis's
# training set) teaches a network the training levels (it learns E[true | measured], which for a
# few discrete levels, or for an axis that does not move, shrinks the noise towards them) and that
# fails on other levels or motions, as the thesis found in 5.3.4. Rich motion makes the prior of
# the true rate broad and smooth, so the network can only learn the sensor's error function.
echo "== training set: six dynamic runs (other motions than the test's), 840 s each, rates up to ~3 rad/s, 20..36 degC"
i=0
for spec in "20 16 2 600 0 1.0" "36 -16 2 600 90 1.4" "28 0 8 840 0 1.8" "24 12 3 400 45 1.2" "34 -12 3 400 180 1.6" \
            "30 0 6 500 270 2.0"; do
  read -r t0 dt sw per ph amp <<< "$spec"
  i=$((i + 1))
  temp_profile "temp_$i.json" "$t0" "$dt" "$sw" "$per" "$ph"
  sim --scenario dynamic --motion-seed $((100 + i)) --motion-amplitude "$amp" --duration-scale 2 --imu "temp_$i.json" \
    --seed $((10 + i)) -o "train_dynamic_$i.csv"
done

echo "== unseen test set (thesis 5.3.4): +1..-1 rad/s in halved steps (119), -1..+2 rad/s (60 steps), the dynamic run"
sim --scenario step-rates --rates=1:-1:119 --duration-scale "$scale" --seed 21 -o test_halved_steps.csv
sim --scenario step-rates --rates=-1:2:60 --duration-scale "$scale" --seed 22 -o test_minus1_to_plus2.csv
sim --scenario dynamic --seed 23 -o test_dynamic.csv

echo "== classical calibration the thesis's way: six-position + rate test (imucal calibrate --method lsq)"
sim --scenario six-position --seed 31 -o six.csv
sim --scenario rate-test --seed 32 -o rate.csv
"$imucal" calibrate --method lsq -i six.csv -i rate.csv -o classical_turntable.cal.json > /dev/null
"$imucal" export -i classical_turntable.cal.json -o classical_turntable.bin > /dev/null

dynamic_set='["train_dynamic_1.csv", "train_dynamic_2.csv", "train_dynamic_3.csv", "train_dynamic_4.csv", "train_dynamic_5.csv", "train_dynamic_6.csv"]'
all_inputs='["gx", "gy", "gz", "ax", "ay", "az", "temp"]'
layers='[{"type": "dense", "out": 16, "activation": "tanh"}, {"type": "dense", "out": 6, "activation": "none"}]'
# Outputs: gyro and accel (6) for our models, gyro (3) for the thesis's recipe.
outputs='["gx", "gy", "gz", "ax", "ay", "az"]'
targets='["true_gx", "true_gy", "true_gz", "true_ax", "true_ay", "true_az"]'
config() {  # FILE CALIBRATION MODE DATA INPUTS TRAINING
  cat > "$1" <<JSON
{ "data": { "train": $4 },
  "calibration": "$2",
  "target": { "kind": "rate", "columns": $targets },
  "model": { "inputs": $5, "outputs": $outputs, "mode": "$3", "layers": $layers },
  "training": $6 }
JSON
}
ours='{"optimizer": "lm", "max_epochs": 60, "split": [0.8, 0.2], "split_blocks": 40, "sample_stride": 3,
       "validation_patience": 0, "seed": 1}'
# The thesis's recipe (5.3.3/5.3.4): step rates -1..+1 rad/s (60 levels) as training data, gyro in,
# rates out, Levenberg-Marquardt, 60/20/20 in contiguous blocks (MATLAB divideblock). The width is
# the runtime's capacity (32 max; the thesis used 60-100 neurons, which fit no blob).
thesis='{"optimizer": "lm", "max_epochs": 200, "split": [0.6, 0.2, 0.2], "sample_stride": 3,
         "validation_patience": 6, "seed": 1}'
sim --scenario step-rates --duration-scale "$scale" --seed 41 -o thesis_steps.csv
config hybrid.cfg.json fit residual "$dynamic_set" "$all_inputs" "$ours"
config pure.cfg.json none replace "$dynamic_set" "$all_inputs" "$ours"
lstm_training='{"optimizer": "adam", "max_epochs": 40, "mini_batch_size": 16, "sequence_length": 1000,
  "initial_learn_rate": 0.003, "learn_rate_schedule": "piecewise", "learn_rate_drop_factor": 0.5,
  "learn_rate_drop_period": 10, "split": [0.8, 0.2], "split_blocks": 40, "validation_patience": 0, "warmup": 50, "seed": 1}'
layers='[{"type": "lstm", "hidden_size": 16}, {"type": "dense", "out": 6, "activation": "none"}]' \
  config hybrid_lstm.cfg.json fit residual "$dynamic_set" "$all_inputs" "$lstm_training"
outputs='["gx", "gy", "gz"]' targets='["true_gx", "true_gy", "true_gz"]' \
  layers='[{"type": "dense", "out": 32, "activation": "tanh"}, {"type": "dense", "out": 3, "activation": "none"}]' \
  config thesis.cfg.json none replace '["thesis_steps.csv"]' '["gx", "gy", "gz"]' "$thesis"
echo "== training: hybrid (least-squares Eq. 2.14 fit on the training set, then a residual network)"
time "$imucal" train --config hybrid.cfg.json -o hybrid.model.json -q
echo "== training: hybrid with the example LSTM 7->16 + dense 16->6 (Adam, BPTT over 5 s windows)"
time "$imucal" train --config hybrid_lstm.cfg.json -o hybrid_lstm.model.json -q
echo "== training: pure network on the same data (no calibration, rates out)"
time "$imucal" train --config pure.cfg.json -o pure.model.json -q
echo "== training: the thesis's pure network on the thesis's data"
time "$imucal" train --config thesis.cfg.json -o thesis.model.json -q

echo "== evaluation (RMS of 1 s means of the gyro error, deg/h; /oracle = over the oracle's)"
"$imucal" evaluate -i test_halved_steps.csv -i test_minus1_to_plus2.csv -i test_dynamic.csv \
  -m hybrid.model.bin --name hybrid -m hybrid_lstm.model.bin --name "hybrid lstm" \
  -m classical_turntable.bin --name "classical 6-pos+rate" \
  -m pure.model.bin --name "pure, same data" -m thesis.model.bin --name "pure, thesis recipe" \
  --json evaluation.json | tee evaluation.txt
