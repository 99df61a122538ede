#!/usr/bin/python3
# The PyTorch peer of `train_bench lstm7` (bench/train_bench.cpp; docs/training.md "Speed"): one
# training epoch of the example network of docs/training.md in torch, the same work as imucal's trainer:
#   LSTM 7->16 (torch nn.LSTM, gates i f g o, h0 = c0 = 0 in every window) + dense 16->3 (nn.Linear),
#   265 windows of 1000 samples (265,000 samples), shuffled every epoch, mini-batches of 32
#   (8 x 32 + 9), MSE (Eq. 5.1, every sample counts), Adam (beta 0.9, 0.999, eps 1e-8, lr 0.003),
#   float64 like imucal's trainer (--dtype float32 for torch's faster single precision),
#   torch.set_num_threads(2). The inputs are z-scored-like N(0, 1) values: the cost does not
#   depend on them.
# Prints seconds per epoch, wall clock and process CPU (median of the timed epochs after a warm-up
# epoch). With --pair BENCH it alternates, round by round, `BENCH lstm7` (imucal, its own process)
# and the torch epochs in this process, and prints the ratio torch / imucal of every round (wall
# clock and CPU time), their medians and the ratio of the fastest rounds. On a loaded machine the
# wall clock is noisy; with --threads 1 the CPU ratio is the ratio of work, and half of it bounds
# from below what torch's 2 threads could reach on an idle machine.
# Run with Debian's python (python3-torch, python3-numpy: scripts/bootstrap.sh --peers):
#   /usr/bin/python3 bench/train_peer.py [--epochs 3] [--dtype float64|float32] [--threads 2]
#   /usr/bin/python3 bench/train_peer.py --pair build/bin/train_bench --rounds 5
import argparse
import statistics
import subprocess
import sys
import time

import torch

WINDOWS, T, BATCH, INPUTS, HIDDEN, OUTPUTS = 265, 1000, 32, 7, 16, 3


class Net(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.lstm = torch.nn.LSTM(INPUTS, HIDDEN)  # time-major: (T, B, features)
        self.dense = torch.nn.Linear(HIDDEN, OUTPUTS)

    def forward(self, x):
        h, _ = self.lstm(x)
        return self.dense(h)


def make_peer(dtype):
    torch.manual_seed(1)
    x = torch.randn(T, WINDOWS, INPUTS, dtype=dtype)
    y = torch.randn(T, WINDOWS, OUTPUTS, dtype=dtype)
    net = Net().to(dtype)
    opt = torch.optim.Adam(net.parameters(), lr=0.003, betas=(0.9, 0.999), eps=1e-8)
    return x, y, net, opt


def epoch(x, y, net, opt):
    order = torch.randperm(WINDOWS)
    last = 0.0
    for k in range(0, WINDOWS, BATCH):
        idx = order[k : k + BATCH]
        xb, yb = x[:, idx], y[:, idx]
        opt.zero_grad(set_to_none=True)
        loss = torch.nn.functional.mse_loss(net(xb), yb)
        loss.backward()
        opt.step()
        last = loss.item()
    return last


def median_after_warmup(f, epochs):
    """f() once to warm up, then `epochs` times: (median wall s, best wall s, median CPU s)."""
    f()
    wall, cpu = [], []
    for _ in range(epochs):
        t0, c0 = time.perf_counter(), time.process_time()
        f()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), min(wall), statistics.median(cpu)


def imucal_seconds(bench, epochs):
    """`bench lstm7`: (median wall s, median CPU s) per epoch after its warm-up epoch."""
    out = subprocess.run([bench, "lstm7", str(epochs + 1)], check=True, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        key, _, value = line.partition(" ")
        if key in ("lstm7_seconds_per_epoch", "lstm7_cpu_seconds_per_epoch"):
            found[key] = float(value)
    if len(found) != 2:
        sys.exit(f"train_peer: {bench} lstm7 printed no lstm7_seconds_per_epoch / lstm7_cpu_seconds_per_epoch lines "
                 f"(an older train_bench?):\n{out}")
    return found["lstm7_seconds_per_epoch"], found["lstm7_cpu_seconds_per_epoch"]


def main():
    ap = argparse.ArgumentParser(description="PyTorch peer of `train_bench lstm7` (seconds per training epoch)")
    ap.add_argument("--epochs", type=int, default=3, help="timed epochs after the warm-up, per round (3)")
    ap.add_argument("--dtype", choices=["float64", "float32"], default="float64", help="torch's precision (float64)")
    ap.add_argument("--threads", type=int, default=2, help="torch.set_num_threads (2)")
    ap.add_argument("--pair", metavar="BENCH", help="imucal's train_bench to alternate with (build/bin/train_bench)")
    ap.add_argument("--rounds", type=int, default=5, help="with --pair: rounds of (imucal, torch) (5)")
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    peer = make_peer(getattr(torch, a.dtype))
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, {a.dtype}; LSTM {INPUTS}->{HIDDEN} + "
          f"dense {HIDDEN}->{OUTPUTS}, {WINDOWS} windows x {T}, batch {BATCH}, Adam", flush=True)
    if not a.pair:
        wall, best, cpu = median_after_warmup(lambda: epoch(*peer), a.epochs)
        print(f"torch: {wall:.3f} s/epoch (median of {a.epochs} after a warm-up epoch, best {best:.3f}; "
              f"process CPU {cpu:.3f} s/epoch)")
        return
    wall_ratio, cpu_ratio, ours_wall, theirs_wall = [], [], [], []
    for r in range(a.rounds):
        ours, ours_cpu = imucal_seconds(a.pair, a.epochs)
        theirs, _, theirs_cpu = median_after_warmup(lambda: epoch(*peer), a.epochs)
        ours_wall.append(ours)
        theirs_wall.append(theirs)
        wall_ratio.append(theirs / ours)
        cpu_ratio.append(theirs_cpu / ours_cpu)
        print(f"round {r + 1}: imucal {ours:.3f} s/epoch (CPU {ours_cpu:.3f}), torch {theirs:.3f} s/epoch "
              f"(CPU {theirs_cpu:.3f}): torch/imucal {wall_ratio[-1]:.2f}x wall, {cpu_ratio[-1]:.2f}x CPU", flush=True)
    print(f"median torch/imucal over {a.rounds} rounds: {statistics.median(wall_ratio):.2f}x wall clock "
          f"(min {min(wall_ratio):.2f}x, max {max(wall_ratio):.2f}x; fastest rounds "
          f"{min(theirs_wall):.3f} / {min(ours_wall):.3f} s = {min(theirs_wall) / min(ours_wall):.2f}x), "
          f"{statistics.median(cpu_ratio):.2f}x CPU time")


if __name__ == "__main__":
    main()
