#include "model/model_json.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>

#include "io/errors.hpp"
#include "model/calibration.hpp"

namespace imucal::host {
namespace {

using nlohmann::json;

const char* const kChannelNames[] = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};

Channel channel_from_name(const std::string& n, const std::string& src, const std::string& key,
                          bool allow_temp) {
  for (int i = 0; i < 7; ++i) {
    if (n == kChannelNames[i] && (allow_temp || i < 6)) return static_cast<Channel>(i);
  }
  throw InputError(src + ": '" + key + "': unknown channel '" + n + "' (expected gx gy gz ax ay az" +
                   (allow_temp ? " temp)" : ")"));
}

std::vector<double> numbers(const json& j, const std::string& src, const std::string& key,
                            std::size_t expect) {
  if (!j.is_array()) throw InputError(src + ": '" + key + "' must be an array");
  if (j.size() != expect) {
    throw InputError(src + ": '" + key + "' has " + std::to_string(j.size()) + " entries, expected " +
                     std::to_string(expect));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw InputError(src + ": '" + key + "[" + std::to_string(i) + "]' must be a number");
    const double x = j[i].get<double>();
    if (!std::isfinite(x)) throw InputError(src + ": '" + key + "' has a non-finite value");
    v.push_back(x);
  }
  return v;
}

std::vector<double> matrix(const json& j, const std::string& src, const std::string& key,
                           std::size_t rows, std::size_t cols) {
  if (!j.is_array() || j.size() != rows) {
    throw InputError(src + ": '" + key + "' must be " + std::to_string(rows) + " rows of " +
                     std::to_string(cols));
  }
  std::vector<double> out;
  for (std::size_t r = 0; r < rows; ++r) {
    auto row = numbers(j[r], src, key + "[" + std::to_string(r) + "]", cols);
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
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
  if (a == "none" || a == "linear") return Activation::kNone;
  if (a == "tanh") return Activation::kTanh;
  if (a == "sigmoid") return Activation::kSigmoid;
  if (a == "relu") return Activation::kRelu;
  throw InputError(src + ": '" + key + ".activation' = '" + a + "' (expected none, tanh, sigmoid, relu)");
}

const char* activation_name(Activation a) {
  switch (a) {
    case Activation::kTanh: return "tanh";
    case Activation::kSigmoid: return "sigmoid";
    case Activation::kRelu: return "relu";
    default: return "none";
  }
}

// Within capacity: require_capacity() has checked the layer's weight count, the arrays have its shape.
// (The source name is unused since that check moved out; the parameter stays until the callers change.)
void append(NnSection& nn, const std::vector<double>& v, const std::string& /*src*/) {
  for (double x : v) nn.weights[nn.n_weights++] = static_cast<float>(x);
}

void parse_nn(const json& j, NnSection& nn, const std::string& src) {
  const std::string mode = j.value("mode", "residual");
  if (mode == "residual") nn.mode = NnMode::kResidual;
  else if (mode == "replace") nn.mode = NnMode::kReplace;
  else throw InputError(src + ": 'nn.mode' = '" + mode + "' (expected residual or replace)");
  if (!j.contains("inputs") || !j["inputs"].is_array() || j["inputs"].empty()) throw InputError(src + ": 'nn.inputs' must be a non-empty array of channel names");
  if (!j.contains("outputs") || !j["outputs"].is_array() || j["outputs"].empty()) throw InputError(src + ": 'nn.outputs' must be a non-empty array of channel names");
  NnDims dims{0, j["inputs"].size(), j["outputs"].size(), 0};
  require_capacity(dims, nn, 0, src);
  nn.n_inputs = static_cast<std::uint32_t>(j["inputs"].size());
  nn.n_outputs = static_cast<std::uint32_t>(j["outputs"].size());
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) nn.input_channel[i] = channel_from_name(j["inputs"][i].get<std::string>(), src, "nn.inputs", true);
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) nn.output_channel[i] = channel_from_name(j["outputs"][i].get<std::string>(), src, "nn.outputs", false);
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
  if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty()) throw InputError(src + ": 'nn.layers' must be a non-empty array");
  dims.n_layers = j["layers"].size();
  require_capacity(dims, nn, 0, src);
  std::uint32_t width = nn.n_inputs;
  for (std::size_t l = 0; l < j["layers"].size(); ++l) {
    const json& L = j["layers"][l];
    const std::string key = "nn.layers[" + std::to_string(l) + "]";
    NnLayerDesc& d = nn.layers[l];
    d.weight_offset = nn.n_weights;
    const std::string type = L.value("type", "");
    if (type == "dense") {
      d.type = LayerType::kDense;
      d.in = dim(L, "in", src, key);
      d.out = dim(L, "out", src, key);
      require_capacity(dims, nn, l + 1, src, L, key, "in", "out");
      d.activation = activation_from(L.value("activation", "none"), src, key);
      append(nn, matrix(L.value("weight", json()), src, key + ".weight", d.out, d.in), src);
      append(nn, numbers(L.value("bias", json()), src, key + ".bias", d.out), src);
    } else if (type == "lstm") {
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
    throw InputError(src + ": the last layer gives " + std::to_string(width) + " values but 'nn.outputs' names " +
                     std::to_string(nn.n_outputs));
  }
}

json floats(const float* v, std::size_t n) {
  json a = json::array();
  for (std::size_t i = 0; i < n; ++i) a.push_back(static_cast<double>(v[i]));
  return a;
}
json float_matrix(const float* v, std::size_t rows, std::size_t cols) {
  json a = json::array();
  for (std::size_t r = 0; r < rows; ++r) a.push_back(floats(v + r * cols, cols));
  return a;
}

}  // namespace

const char* channel_name(Channel c) {
  const auto i = static_cast<std::uint32_t>(c);
  return i < 7 ? kChannelNames[i] : "?";
}

Model model_from_json(const json& j, const std::string& src) {
  const Calibration cal = calibration_from_json(j, src);
  Model m = calibration_to_model(cal);
  if (j.value("format", "") == "imucal.model" && j.contains("nn") && !j["nn"].is_null()) {
    parse_nn(j["nn"], m.nn, src);
  }
  return m;
}

json model_to_json(const Model& m) {
  json j = calibration_to_json(model_to_calibration(m));
  j["format"] = "imucal.model";
  j.erase("quality");
  const NnSection& nn = m.nn;
  if (nn.mode == NnMode::kNone) return j;
  json n;
  n["mode"] = nn.mode == NnMode::kResidual ? "residual" : "replace";
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) n["inputs"].push_back(channel_name(nn.input_channel[i]));
  n["input_mean"] = floats(nn.input_mean, nn.n_inputs);
  n["input_std"] = floats(nn.input_std, nn.n_inputs);
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) n["outputs"].push_back(channel_name(nn.output_channel[i]));
  n["output_mean"] = floats(nn.output_mean, nn.n_outputs);
  n["output_std"] = floats(nn.output_std, nn.n_outputs);
  n["layers"] = json::array();
  for (std::uint32_t l = 0; l < nn.n_layers; ++l) {
    const NnLayerDesc& d = nn.layers[l];
    const float* w = nn.weights + d.weight_offset;
    json L;
    if (d.type == LayerType::kDense) {
      L = {{"type", "dense"}, {"in", d.in}, {"out", d.out}, {"activation", activation_name(d.activation)}};
      L["weight"] = float_matrix(w, d.out, d.in);
      L["bias"] = floats(w + d.out * d.in, d.out);
    } else {
      const std::size_t h4 = 4u * d.out;
      L = {{"type", "lstm"}, {"input_size", d.in}, {"hidden_size", d.out}};
      L["weight_ih"] = float_matrix(w, h4, d.in);
      L["weight_hh"] = float_matrix(w + h4 * d.in, h4, d.out);
      L["bias_ih"] = floats(w + h4 * (d.in + d.out), h4);
      L["bias_hh"] = floats(w + h4 * (d.in + d.out) + h4, h4);
    }
    n["layers"].push_back(L);
  }
  j["nn"] = n;
  return j;
}

}  // namespace imucal::host
