// imucal NN benchmark firmware for QEMU mps2-an386 (Cortex-M4F): the reference model
// (models/golden/reference_model.json: Eq. 2.13/2.14 on both sensors + LSTM 6->16 + dense 16->3,
// linked in as models/golden/imucal_reference_model_blob.c) through imucal::Runtime::correct(), and
// the same per-sample path with each activation policy (correct_sample<float, Exact/Fast>), one
// measured call per sample over a deterministic stream (bench_stream.h, its NaN samples skipped
// so that every measured step runs the network). Prints, through semihosting:
//   runtime_size N
//   load S name
//   insns_per_sample <which> min A median B max C samples N source systick
//   stack_correct N
//   nn_sample i gx gy gz ax ay az flags   (float bits; Runtime::correct from reset, all samples)
//   status 0
// Instructions from SysTick under -icount shift=10 (README.md); the TCG-plugin tool
// (../shared/tools/qemu-insn-count/count.sh ELF imucal_bench_begin imucal_bench_end) counts every
// region exactly: the first kSamples regions are Runtime::correct, then libm, then fast.
#include <cmath>
#include <cstdint>
#include <new>

#include "bench_markers.h"
#include "bench_stream.h"
#include "fw_support.h"
#include "imucal/blob_codec.hpp"
#include "imucal/correction.hpp"
#include "imucal/runtime.hpp"
#include "imucal_reference_model_blob.h"

namespace {

constexpr std::uint32_t kCalibRegions = 4;
constexpr std::uint32_t kSamples = 1000;

std::uint32_t ticks_to_insns(std::uint32_t ticks) { return (ticks * 40u + 512u) / 1024u; }
std::uint32_t region_insns() {
  return ticks_to_insns((imucal_bench_t0 - imucal_bench_t1) & 0x00FFFFFFu);
}

alignas(imucal::Runtime) unsigned char g_runtime_storage[sizeof(imucal::Runtime)];
// Arenas sized by the blobs: the reference model needs about 7 KiB; the thesis-size networks up to
// about 90 KiB (the LSTM 6->60 -> dense 60 -> 3 variant).
constexpr std::size_t kArenaBytes = 8192;
alignas(imucal::kArenaAlign) unsigned char g_arena[kArenaBytes];
constexpr std::size_t kThesisArenaBytes = 96u * 1024u;
alignas(imucal::kArenaAlign) unsigned char g_thesis_arena[kThesisArenaBytes];
imucal::Runtime g_thesis_rt;
imucal::Model g_model;  // the blob decoded for the policy runs, then the thesis-size models
std::uint8_t g_blob[imucal::kMaxBlobBytes];
imucal::nn::NetworkState<float> g_state;  // for the policy runs (the runtime's own state stays put)
std::uint32_t g_insns[kSamples];
float g_sink;

void print_insns(const char* which, std::uint32_t calib) {
  for (std::uint32_t i = 0; i < kSamples; ++i)
    g_insns[i] = g_insns[i] > calib ? g_insns[i] - calib : 0u;
  fw_sort_u32(g_insns, kSamples);
  fw_line l;
  fw_line_reset(&l);
  fw_line_str(&l, "insns_per_sample ");
  fw_line_str(&l, which);
  fw_line_str(&l, " min ");
  fw_line_u32(&l, g_insns[0]);
  fw_line_str(&l, " median ");
  fw_line_u32(&l, g_insns[kSamples / 2]);
  fw_line_str(&l, " max ");
  fw_line_u32(&l, g_insns[kSamples - 1]);
  fw_line_str(&l, " samples ");
  fw_line_u32(&l, kSamples);
  fw_line_str(&l, " source systick");
  fw_line_end(&l);
}

// Next stream sample with finite values (the stream has NaN/inf every 50 samples).
void next_finite(imucal_bench_stream* st, imucal::ImuSample& in) {
  for (;;) {
    imucal_bench_stream_next(st, in.gyro, in.accel, &in.temp);
    bool ok = std::isfinite(in.temp);
    for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(in.gyro[k]) && std::isfinite(in.accel[k]);
    if (ok) return;
  }
}

imucal::CorrectionParams<float> g_cal;
imucal::SampleLimits<float> g_lim;
imucal::nn::NetworkParams<float> g_net;

// The policy runs prepare the blob as Runtime::load does (folded biases, panel layout), in the
// fixed-capacity forms (the runtime's working weights are private).
__attribute__((noinline)) const float* prepare_policy_paths(const unsigned char* blob,
                                                            std::size_t size) {
  imucal::Model& m = g_model;
  if (imucal::blob_parse(blob, size, m) != IMUCAL_OK) return nullptr;
  imucal::make_correction_params(m.accel.matrix, m.accel.bias, m.gyro.matrix, m.gyro.bias,
                                 m.gyro_g_sensitivity, g_cal);
  g_lim.gyro_range = m.gyro.range;
  g_lim.accel_range = m.accel.range;
  if (imucal::nn::make_network_params(m.nn, g_net) != IMUCAL_OK) return nullptr;
  imucal::nn::fold_lstm_biases(g_net, m.nn.weights);
  imucal::nn::pack_network(g_net, m.nn.weights, g_state.load_scratch(), g_net.output_std);
  return m.nn.weights;
}

// A thesis-size network (thesis 5.3.3: a dense hidden layer of 60 or 100 neurons; an LSTM of 60
// feeding it) on the reference model's calibration: deterministic small weights (xorshift32),
// residual on the gyro. Only its size and cost matter here.
struct ThesisLayer {
  imucal::LayerType type;
  std::uint32_t in, out;
  imucal::Activation act;
};

__attribute__((noinline)) std::size_t make_thesis_blob(const ThesisLayer* layers, std::uint32_t n) {
  imucal::Model& m = g_model;
  if (imucal::blob_parse(imucal_reference_model_blob, imucal_reference_model_blob_size, m) !=
      IMUCAL_OK) {
    return 0;
  }
  imucal::NnSection& nn = m.nn;
  nn.mode = imucal::NnMode::kResidual;
  nn.n_inputs = 6;
  nn.n_outputs = 3;
  nn.n_layers = n;
  for (std::uint32_t k = 0; k < 6; ++k) {
    nn.input_channel[k] = static_cast<imucal::Channel>(k);
    nn.input_mean[k] = 0.0f;
    nn.input_std[k] = k < 3 ? 1.0f : 9.81f;
  }
  for (std::uint32_t o = 0; o < 3; ++o) {
    nn.output_channel[o] = static_cast<imucal::Channel>(o);
    nn.output_mean[o] = 0.0f;
    nn.output_std[o] = 1e-3f;
  }
  std::uint32_t used = 0, x = 2463534242u;
  for (std::uint32_t l = 0; l < n; ++l) {
    imucal::NnLayerDesc& d = nn.layers[l];
    d.type = layers[l].type;
    d.in = layers[l].in;
    d.out = layers[l].out;
    d.activation = layers[l].act;
    d.weight_offset = used;
    const auto count = static_cast<std::uint32_t>(imucal::layer_weight_count(d.type, d.in, d.out));
    for (std::uint32_t i = 0; i < count; ++i) {
      x ^= x << 13;
      x ^= x >> 17;
      x ^= x << 5;
      nn.weights[used + i] = (static_cast<float>(x >> 8) * (1.0f / 16777216.0f) - 0.5f) * 0.2f;
    }
    used += count;
  }
  nn.n_weights = used;
  std::size_t written = 0;
  if (imucal::blob_write(m, g_blob, sizeof g_blob, &written) != IMUCAL_OK) return 0;
  return written;
}

template <typename Act>
__attribute__((noinline)) std::uint32_t policy_step(const float* w, const imucal::ImuSample& in,
                                                    imucal::CorrectedSample& out) {
  return imucal::correct_sample<float, Act>(g_cal, g_lim, g_net, w, g_state, in.gyro, in.accel,
                                            in.temp, out.gyro, out.accel);
}

template <typename F>
__attribute__((noinline)) void measure(F&& step) {
  imucal_bench_stream st;
  imucal_bench_stream_init(&st, IMUCAL_BENCH_STREAM_SEED);
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    imucal::ImuSample in;
    imucal::CorrectedSample out;
    next_finite(&st, in);
    imucal_bench_begin();
    step(in, out);
    imucal_bench_end();
    g_insns[i] = region_insns();
    g_sink += out.gyro[0];
  }
}

// The runtime's outputs for the parity test (tests/hil/nn_firmware_parity.cpp): from reset,
// the first kSamples stream samples, NaN/inf ones included, as float bits:
//   nn_sample i gx gy gz ax ay az flags
__attribute__((noinline)) void print_samples(imucal::Runtime& rt) {
  rt.reset();
  imucal_bench_stream st;
  imucal_bench_stream_init(&st, IMUCAL_BENCH_STREAM_SEED);
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    imucal::ImuSample in;
    imucal::CorrectedSample out;
    imucal_bench_stream_next(&st, in.gyro, in.accel, &in.temp);
    const std::uint32_t flags = rt.correct(in, out);
    fw_line l;
    fw_line_reset(&l);
    fw_line_str(&l, "nn_sample ");
    fw_line_u32(&l, i);
    for (int k = 0; k < 6; ++k) {
      const float v = k < 3 ? out.gyro[k] : out.accel[k - 3];
      std::uint32_t bits;
      __builtin_memcpy(&bits, &v, sizeof bits);
      fw_line_str(&l, " ");
      fw_line_hex(&l, bits);
    }
    fw_line_str(&l, " ");
    fw_line_u32(&l, flags);
    fw_line_end(&l);
  }
}

}  // namespace

// One thesis-size configuration: its blob, the arena it needs, the runtime's RAM (object + arena)
// and the instructions per sample of Runtime::correct:
//   config NAME weights W arena_used A runtime_ram R insns_per_sample min A median B max C
__attribute__((noinline)) bool run_thesis(const char* name, const ThesisLayer* layers,
                                          std::uint32_t n, std::uint32_t calib) {
  const std::size_t size = make_thesis_blob(layers, n);
  fw_line l;
  fw_line_reset(&l);
  g_thesis_rt.set_arena(g_thesis_arena, kThesisArenaBytes);
  const imucal_status_t st = size == 0 ? IMUCAL_ERR_SIZE : g_thesis_rt.load(g_blob, size);
  fw_line_str(&l, "config ");
  fw_line_str(&l, name);
  if (st != IMUCAL_OK) {
    fw_line_str(&l, " load ");
    fw_line_str(&l, imucal_status_name(st));
    fw_line_end(&l);
    return false;
  }
  measure([&](const imucal::ImuSample& in, imucal::CorrectedSample& out) {
    g_thesis_rt.correct(in, out);
  });
  for (std::uint32_t i = 0; i < kSamples; ++i)
    g_insns[i] = g_insns[i] > calib ? g_insns[i] - calib : 0u;
  fw_sort_u32(g_insns, kSamples);
  fw_line_str(&l, " weights ");
  fw_line_u32(&l, g_model.nn.n_weights);
  fw_line_str(&l, " arena_used ");
  fw_line_u32(&l, static_cast<std::uint32_t>(g_thesis_rt.arena_used_bytes()));
  fw_line_str(&l, " runtime_ram ");
  fw_line_u32(&l,
              static_cast<std::uint32_t>(sizeof(imucal::Runtime) + g_thesis_rt.arena_used_bytes()));
  fw_line_str(&l, " insns_per_sample min ");
  fw_line_u32(&l, g_insns[0]);
  fw_line_str(&l, " median ");
  fw_line_u32(&l, g_insns[kSamples / 2]);
  fw_line_str(&l, " max ");
  fw_line_u32(&l, g_insns[kSamples - 1]);
  fw_line_end(&l);
  return true;
}

int main() {
  fw_write0("imucal-bench-nn 1 mps2-an386 cortex-m4f\n");
  fw_print_kv("runtime_size", static_cast<std::uint32_t>(sizeof(imucal::Runtime)));
  auto* rt = ::new (static_cast<void*>(g_runtime_storage)) imucal::Runtime(g_arena, kArenaBytes);
  const imucal_status_t status =
      rt->load(imucal_reference_model_blob, imucal_reference_model_blob_size);
  fw_line l;
  fw_line_reset(&l);
  fw_line_str(&l, "load ");
  fw_line_u32(&l, static_cast<std::uint32_t>(status));
  fw_line_str(&l, " ");
  fw_line_str(&l, imucal_status_name(status));
  fw_line_end(&l);
  if (status != IMUCAL_OK) {
    fw_write0("status 1\n");
    return 1;
  }
  fw_print_kv("arena_used", static_cast<std::uint32_t>(rt->arena_used_bytes()));
  fw_print_kv("runtime_ram",
              static_cast<std::uint32_t>(sizeof(imucal::Runtime) + rt->arena_used_bytes()));
  const float* w =
      prepare_policy_paths(imucal_reference_model_blob, imucal_reference_model_blob_size);
  if (w == nullptr) {
    fw_write0("status 1\n");
    return 1;
  }
  fw_print_kv("nn_weights", g_model.nn.n_weights);

  fw_systick_start();
  std::uint32_t calib = 0xFFFFFFFFu;
  for (std::uint32_t i = 0; i < kCalibRegions; ++i) {
    imucal_bench_begin();
    imucal_bench_end();
    const std::uint32_t n = region_insns();
    calib = n < calib ? n : calib;
  }
  const std::uint32_t sp = fw_stack_pointer();
  fw_stack_paint();
  measure([&](const imucal::ImuSample& in, imucal::CorrectedSample& out) { rt->correct(in, out); });
  const std::uint32_t stack_correct = sp - fw_stack_lowest_used();
  print_insns(imucal::nn::kFastActivations ? "runtime_fast" : "runtime_libm", calib);
  fw_print_kv("stack_correct", stack_correct);

  g_state.reset();
  measure([&](const imucal::ImuSample& in, imucal::CorrectedSample& out) {
    policy_step<imucal::nn::ExactActivations>(w, in, out);
  });
  print_insns("libm", calib);
  g_state.reset();
  measure([&](const imucal::ImuSample& in, imucal::CorrectedSample& out) {
    policy_step<imucal::nn::FastActivations>(w, in, out);
  });
  print_insns("fast", calib);
  print_samples(*rt);

  using imucal::Activation;
  using imucal::LayerType;
  const ThesisLayer fnn60[] = {{LayerType::kDense, 6, 60, Activation::kTanh},
                               {LayerType::kDense, 60, 3, Activation::kNone}};
  const ThesisLayer fnn100[] = {{LayerType::kDense, 6, 100, Activation::kTanh},
                                {LayerType::kDense, 100, 3, Activation::kNone}};
  const ThesisLayer lstm60_fnn60[] = {{LayerType::kLstm, 6, 60, Activation::kNone},
                                      {LayerType::kDense, 60, 60, Activation::kTanh},
                                      {LayerType::kDense, 60, 3, Activation::kNone}};
  const bool thesis_ok = run_thesis("fnn_6_60_3", fnn60, 2, calib) &&
                         run_thesis("fnn_6_100_3", fnn100, 2, calib) &&
                         run_thesis("lstm60_fnn60", lstm60_fnn60, 3, calib);
  if (!thesis_ok) {
    fw_write0("status 1\n");
    return 1;
  }
  fw_write0(g_sink == g_sink ? "status 0\n" : "status 0 (nan sink)\n");
  return 0;
}
