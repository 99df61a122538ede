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

// The policy runs use the runtime's prepared parameters (folded biases and panel layout in its
// model copy, the network plan that goes with it).
__attribute__((noinline)) const float* prepare_policy_paths(const imucal::Runtime& rt) {
  const imucal::Model& m = rt.model();
  imucal::make_correction_params(m.accel.matrix, m.accel.bias, m.gyro.matrix, m.gyro.bias,
                                 m.gyro_g_sensitivity, g_cal);
  g_lim.gyro_range = m.gyro.range;
  g_lim.accel_range = m.accel.range;
  g_net = rt.network();
  return m.nn.weights;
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

int main() {
  fw_write0("imucal-bench-nn 1 mps2-an386 cortex-m4f\n");
  fw_print_kv("runtime_size", static_cast<std::uint32_t>(sizeof(imucal::Runtime)));
  auto* rt = ::new (static_cast<void*>(g_runtime_storage)) imucal::Runtime();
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
  const float* w = prepare_policy_paths(*rt);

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
  fw_write0(g_sink == g_sink ? "status 0\n" : "status 0 (nan sink)\n");
  return 0;
}
