#!/usr/bin/env bash
# Issue 10's figure (docs/protocol.md#figure): the same network trained once on a simulated
# rate-table recording with the simulator's truth columns, once on the same recording written
# without them (`simulate --no-truth`) and given truth by `imucal truth` from the scenario's
# protocol (with its cycloidal ramps between the levels: truth on them from the fitted start
# times), once with the ramps masked (`truth --no-ramps`), and a diagnostic (the simulator's truth
# masked on the same rows); all evaluated on unseen step-rates recordings with simulator truth.
#   scripts/protocol-truth-comparison.sh [OUT_DIR]      (default build/protocol-truth-comparison)
# Needs build/bin/imucal and awk. About 16 minutes on 2 cores measured (four hybrid trainings of 3-4 min; slower when the machine is shared).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/protocol-truth-comparison}
imucal=${IMUCAL:-$root/build/bin/imucal}
mkdir -p "$out"
cd "$out"
preset=(--preset xsens-mti-g-710-nonlinear)
sim() { "$imucal" simulate "${preset[@]}" "$@" > /dev/null; }

echo "== training recording: step-rates -1..+1 rad/s (60 levels, 30 s each), with and without truth"
sim --scenario step-rates --duration-scale 0.25 --seed 41 -o train_sim.csv
sim --scenario step-rates --duration-scale 0.25 --seed 41 --no-truth --protocol-out train.protocol.json -o train_bench.csv
# 2.5 s rests at both ends: half-second windows and guards (docs/protocol.md#matching).
"$imucal" truth -i train_bench.csv --protocol train.protocol.json --window 0.5 --guard 0.5 -o train_protocol.csv |
  tail -n 3
"$imucal" truth -i train_bench.csv --protocol train.protocol.json --window 0.5 --guard 0.5 --no-ramps \
  -o train_protocol_masked.csv | tail -n 2
# Diagnostic: the simulator's truth with the rows `truth --no-ramps` masks set to NaN (masking alone).
mask() {  # PROTOCOL_TRUTH.csv SIM.csv OUT.csv: SIM's true_* set to nan where PROTOCOL_TRUTH's are
  awk -F, -v OFS=, 'FNR == 1 { f++ } /^#/ { if (f == 2) print; next }
    f == 1 { if (!h1) { h1 = 1; next } n1++; v[n1] = $10; next }
    f == 2 { if (!h2) { h2 = 1; print; next } n2++; if (v[n2] == "nan") for (i = 10; i <= 16; i++) $i = "nan"; print }' \
    "$1" "$2" > "$3"
}
mask train_protocol_masked.csv train_sim.csv train_sim_masked.csv

echo "== unseen test recordings with simulator truth (thesis 5.3.4)"
sim --scenario step-rates --rates=1:-1:119 --duration-scale 0.25 --seed 21 -o test_halved_steps.csv
sim --scenario step-rates --rates=-1:2:60 --duration-scale 0.25 --seed 22 -o test_minus1_to_plus2.csv

config() {  # FILE DATA
  cat > "$1" <<JSON
{ "data": { "train": ["$2"] },
  "calibration": "fit",
  "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz", "true_ax", "true_ay", "true_az"] },
  "model": { "inputs": ["gx", "gy", "gz", "ax", "ay", "az", "temp"], "outputs": ["gx", "gy", "gz", "ax", "ay", "az"],
             "mode": "residual",
             "layers": [{"type": "dense", "out": 16, "activation": "tanh"}, {"type": "dense", "out": 6, "activation": "none"}] },
  "training": {"optimizer": "lm", "max_epochs": 60, "split": [0.8, 0.2], "split_blocks": 40, "sample_stride": 3,
               "validation_patience": 0, "seed": 1} }
JSON
}
for truth in sim protocol protocol_masked sim_masked; do
  config "hybrid_$truth.cfg.json" "train_$truth.csv"
  echo "== training: hybrid on train_$truth.csv"
  "$imucal" train --config "hybrid_$truth.cfg.json" -o "hybrid_$truth.model.json" -q
done

echo "== evaluation (RMS of 1 s means, deg/h and ug; /oracle = over the oracle's)"
"$imucal" evaluate -i test_halved_steps.csv -i test_minus1_to_plus2.csv \
  -m hybrid_sim.model.bin --name "simulator truth" -m hybrid_protocol.model.bin --name "protocol truth, ramps" \
  -m hybrid_protocol_masked.model.bin --name "protocol truth, masked" \
  -m hybrid_sim_masked.model.bin --name "sim truth, masked" --no-classical --json evaluation.json | tee evaluation.txt
