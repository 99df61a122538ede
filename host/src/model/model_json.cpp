#include "model/model_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "model/activation_names.hpp"
#include "model/calibration.hpp"

namespace imucal::host {
namespace {

using nlohmann::json;

Channel channel_from_name(const std::string& n, const std::string& src, const std::string& key,
                          bool allow_temp) {
  const std::optional<Channel> c = host::channel_from_name(n);
  if (c && (allow_temp || *c != Channel::kTemp)) return *c;
  std::string expected;
  for (const char* name : kSensorColumns) expected += (expected.empty() ? "" : " ") + std::string(name);
  if (allow_temp) expected += " " + std::string(kTempColumn);
  throw InputError(src + ": '" + key + "': unknown channel '" + n + "' (expected " + expected + ")");
}

// parse_nn's number arrays and matrices: the checks of io/json_read.hpp.
std::vector<double> numbers(const json& j, const std::string& src, const std::string& key,
                            std::size_t expect) {
  return JsonReader(src).numbers(j, key, expect);
}

std::vector<double> matrix(const json& j, const std::string& src, const std::string& key, std::size_t rows,
                           std::size_t cols) {
  return JsonReader(src).number_rows(j, key, rows, cols);
}

// A positive integer, clamped to the u32 range (require_capacity refuses anything that wide).
std::uint32_t dim(const json& layer, const char* name, const std::string& src, const std::string& key) {
  if (!layer.contains(name) || !layer[name].is_number_integer() || layer[name].get<long long>() <= 0) {
    throw InputError(src + ": '" + key + "." + name + "' must be a positive integer");
  }
  return static_cast<std::uint32_t>(std::min<long long>(layer[name].get<long long>(), UINT32_MAX));
}

// imucal::check_nn_capacity (capacity.hpp) on what parse_nn has read so far, in this reader's words:
// the counts, then nn.layers[0, n_layers_read) -- `layer` (key `key`) the last of them, whose widths
// are named in_name and out_name.
void require_capacity(const NnDims& dims, const NnSection& nn, std::size_t n_layers_read,
                      const std::string& src, const json& layer = json(), const std::string& key = "",
                      const char* in_name = "", const char* out_name = "") {
  CapacityFault f;
  if (check_nn_capacity(dims, nn.layers, n_layers_read, &f) == IMUCAL_OK) return;
  const std::string cap = std::to_string(f.capacity);
  switch (f.limit) {
    case CapacityLimit::kInputs: throw InputError(src + ": 'nn.inputs' has more than " + cap + " channels");
    case CapacityLimit::kOutputs: throw InputError(src + ": 'nn.outputs' has more than " + cap + " channels");
    case CapacityLimit::kLayers: throw InputError(src + ": 'nn.layers' has more than " + cap + " layers");
    case CapacityLimit::kWidth: {
      const char* name = f.input_side ? in_name : out_name;
      const long long asked = layer[name].get<long long>();  // f.value is clamped to u32
      throw InputError(src + ": '" + key + "." + name + "' = " + std::to_string(asked) +
                       " exceeds the runtime's capacity " + cap);
    }
    default: throw InputError(src + ": the network has more weights than the runtime's capacity " + cap);
  }
}

Activation activation_from(const std::string& a, const std::string& src, const std::string& key) {
  if (const std::optional<Activation> act = activation_from_name(a)) return *act;
  throw InputError(src + ": '" + key + ".activation' = '" + a + "' (expected " + activation_names_text() +
                   ")");
}

// Within capacity: require_capacity() has checked the layer's weight count, the arrays have its shape.
// A weight beyond a float (inf in the blob) is refused (found by fuzz/).
void append(NnSection& nn, const std::vector<double>& v, const std::string& src) {
  for (double x : v) {
    nn.weights[nn.n_weights++] = static_cast<float>(x);
    if (!std::isfinite(nn.weights[nn.n_weights - 1]))
      throw InputError(src +
                       ": a weight of 'nn.layers' is beyond the range of the blob's float (|w| <= 3.4e38)");
  }
}

void parse_nn(const json& j, NnSection& nn, const std::string& src) {
  const JsonReader r(src);
  r.known_keys(
      j, "nn",
      {"mode", "inputs", "input_mean", "input_std", "outputs", "output_mean", "output_std", "layers"});
  const std::string mode = j.value("mode", "residual");
  if (mode == "residual")
    nn.mode = NnMode::kResidual;
  else if (mode == "replace")
    nn.mode = NnMode::kReplace;
  else
    throw InputError(src + ": 'nn.mode' = '" + mode + "' (expected residual or replace)");
  if (!j.contains("inputs") || !j["inputs"].is_array() || j["inputs"].empty())
    throw InputError(src + ": 'nn.inputs' must be a non-empty array of channel names");
  if (!j.contains("outputs") || !j["outputs"].is_array() || j["outputs"].empty())
    throw InputError(src + ": 'nn.outputs' must be a non-empty array of channel names");
  NnDims dims{0, j["inputs"].size(), j["outputs"].size(), 0};
  require_capacity(dims, nn, 0, src);
  nn.n_inputs = static_cast<std::uint32_t>(j["inputs"].size());
  nn.n_outputs = static_cast<std::uint32_t>(j["outputs"].size());
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i)
    nn.input_channel[i] = channel_from_name(j["inputs"][i].get<std::string>(), src, "nn.inputs", true);
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i)
    nn.output_channel[i] = channel_from_name(j["outputs"][i].get<std::string>(), src, "nn.outputs", false);
  auto vec_or = [&](const char* key, std::size_t n, double fill) {
    return j.contains(key) ? numbers(j[key], src, std::string("nn.") + key, n) : std::vector<double>(n, fill);
  };
  const auto im = vec_or("input_mean", nn.n_inputs, 0.0), is = vec_or("input_std", nn.n_inputs, 1.0);
  const auto om = vec_or("output_mean", nn.n_outputs, 0.0), os = vec_or("output_std", nn.n_outputs, 1.0);
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) {
    if (!(is[i] > 0)) throw InputError(src + ": 'nn.input_std' must be positive");
    nn.input_mean[i] = static_cast<float>(im[i]);
    nn.input_std[i] = static_cast<float>(is[i]);
  }
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) {
    nn.output_mean[i] = static_cast<float>(om[i]);
    nn.output_std[i] = static_cast<float>(os[i]);
  }
  for (const auto* v : {nn.input_mean, nn.input_std})
    for (std::uint32_t i = 0; i < nn.n_inputs; ++i)
      if (!std::isfinite(v[i]))
        throw InputError(src +
                         ": 'nn.input_mean' / 'nn.input_std' hold a value beyond the blob's float (3.4e38)");
  for (const auto* v : {nn.output_mean, nn.output_std})
    for (std::uint32_t i = 0; i < nn.n_outputs; ++i)
      if (!std::isfinite(v[i]))
        throw InputError(
            src + ": 'nn.output_mean' / 'nn.output_std' hold a value beyond the blob's float (3.4e38)");
  if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty())
    throw InputError(src + ": 'nn.layers' must be a non-empty array");
  dims.n_layers = j["layers"].size();
  require_capacity(dims, nn, 0, src);
  std::uint32_t width = nn.n_inputs;
  for (std::size_t l = 0; l < j["layers"].size(); ++l) {
    const json& L = j["layers"][l];
    const std::string key = "nn.layers[" + std::to_string(l) + "]";
    NnLayerDesc& d = nn.layers[l];
    d.weight_offset = nn.n_weights;
    r.object(L, key);
    const std::string type = L.value("type", "");
    if (type == "dense") {
      r.known_keys(L, key, {"type", "in", "out", "activation", "weight", "bias"});
      d.type = LayerType::kDense;
      d.in = dim(L, "in", src, key);
      d.out = dim(L, "out", src, key);
      require_capacity(dims, nn, l + 1, src, L, key, "in", "out");
      d.activation = activation_from(L.value("activation", "none"), src, key);
      append(nn, matrix(L.value("weight", json()), src, key + ".weight", d.out, d.in), src);
      append(nn, numbers(L.value("bias", json()), src, key + ".bias", d.out), src);
    } else if (type == "lstm") {
      r.known_keys(L, key,
                   {"type", "input_size", "hidden_size", "weight_ih", "weight_hh", "bias_ih", "bias_hh"});
      d.type = LayerType::kLstm;
      d.in = dim(L, "input_size", src, key);
      d.out = dim(L, "hidden_size", src, key);
      require_capacity(dims, nn, l + 1, src, L, key, "input_size", "hidden_size");
      d.activation = Activation::kNone;
      const std::size_t h4 = 4u * d.out;
      append(nn, matrix(L.value("weight_ih", json()), src, key + ".weight_ih", h4, d.in), src);
      append(nn, matrix(L.value("weight_hh", json()), src, key + ".weight_hh", h4, d.out), src);
      append(nn, numbers(L.value("bias_ih", json()), src, key + ".bias_ih", h4), src);
      append(nn, numbers(L.value("bias_hh", json()), src, key + ".bias_hh", h4), src);
    } else {
      throw InputError(src + ": '" + key + ".type' = '" + type + "' (expected dense or lstm)");
    }
    if (d.in != width) {
      throw InputError(src + ": '" + key + "' takes " + std::to_string(d.in) + " inputs but receives " +
                       std::to_string(width));
    }
    width = d.out;
  }
  nn.n_layers = static_cast<std::uint32_t>(j["layers"].size());
  if (width != nn.n_outputs) {
    throw InputError(src + ": the last layer gives " + std::to_string(width) +
                     " values but 'nn.outputs' names " + std::to_string(nn.n_outputs));
  }
}

template <typename T>
json numbers_of(const T* v, std::size_t n) {
  json a = json::array();
  for (std::size_t i = 0; i < n; ++i) a.push_back(static_cast<double>(v[i]));
  return a;
}
template <typename T>
json matrix_of(const T* v, std::size_t rows, std::size_t cols) {
  json a = json::array();
  for (std::size_t r = 0; r < rows; ++r) a.push_back(numbers_of(v + r * cols, cols));
  return a;
}

template <typename T>
json layer_of(LayerType type, std::uint32_t in, std::uint32_t out, Activation activation, const T* w) {
  json L;
  if (type == LayerType::kDense) {
    L = {{"type", "dense"}, {"in", in}, {"out", out}, {"activation", activation_name(activation)}};
    L["weight"] = matrix_of(w, out, in);
    L["bias"] = numbers_of(w + out * in, out);
  } else {
    const std::size_t h4 = 4u * out;
    L = {{"type", "lstm"}, {"input_size", in}, {"hidden_size", out}};
    L["weight_ih"] = matrix_of(w, h4, in);
    L["weight_hh"] = matrix_of(w + h4 * in, h4, out);
    L["bias_ih"] = numbers_of(w + h4 * (in + out), h4);
    L["bias_hh"] = numbers_of(w + h4 * (in + out) + h4, h4);
  }
  return L;
}

}  // namespace

json numbers_json(const float* v, std::size_t n) { return numbers_of(v, n); }
json numbers_json(const double* v, std::size_t n) { return numbers_of(v, n); }

json layer_json(LayerType type, std::uint32_t in, std::uint32_t out, Activation activation, const float* w) {
  return layer_of(type, in, out, activation, w);
}
json layer_json(LayerType type, std::uint32_t in, std::uint32_t out, Activation activation, const double* w) {
  return layer_of(type, in, out, activation, w);
}

const char* nn_mode_name(NnMode mode) { return mode == NnMode::kResidual ? "residual" : "replace"; }

Model model_from_json(const json& j, const std::string& src) try {
  const Calibration cal = calibration_from_json(j, src);
  Model m;
  try {
    m = calibration_to_model(cal);
  } catch (const InputError& e) {  // name the file (a value beyond a float: found by fuzz/)
    throw InputError(src + ": " + e.what());
  }
  if (j.value("format", "") == "imucal.model" && j.contains("nn") && !j["nn"].is_null()) {
    parse_nn(j["nn"], m.nn, src);
  }
  return m;
} catch (const json::exception& e) {  // a value of another type than the key takes (found by fuzz/)
  throw InputError(src + ": a key holds a value of the wrong type (" + e.what() +
                   "): see docs/interfaces.md for the types");
}

json model_to_json(const Model& m) {
  json j = calibration_to_json(model_to_calibration(m));
  j["format"] = "imucal.model";
  j.erase("quality");
  const NnSection& nn = m.nn;
  if (nn.mode == NnMode::kNone) return j;
  json n;
  n["mode"] = nn_mode_name(nn.mode);
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) n["inputs"].push_back(channel_name(nn.input_channel[i]));
  n["input_mean"] = numbers_json(nn.input_mean, nn.n_inputs);
  n["input_std"] = numbers_json(nn.input_std, nn.n_inputs);
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) n["outputs"].push_back(channel_name(nn.output_channel[i]));
  n["output_mean"] = numbers_json(nn.output_mean, nn.n_outputs);
  n["output_std"] = numbers_json(nn.output_std, nn.n_outputs);
  n["layers"] = json::array();
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    n["layers"].push_back(layer_json(d.type, d.in, d.out, d.activation, nn.weights + d.weight_offset));
  }
  j["nn"] = n;
  return j;
}

}  // namespace imucal::host
