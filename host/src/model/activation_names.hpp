// The activation names of the model JSON and the training config, once for the host. The index in
// kActivationNames is the blob's code (imucal::Activation of common/include/imucal/blob_layout.hpp):
//   none     y = x            ("linear" is read as none)
//   tanh     y = tanh(x)
//   sigmoid  y = 1 / (1 + exp(-x))
//   relu     y = max(0, x)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "imucal/blob_layout.hpp"

namespace imucal::host {

// By code.
inline constexpr std::array<const char*, 4> kActivationNames = {"none", "tanh", "sigmoid", "relu"};
inline constexpr const char* kActivationAlias = "linear";  // read as none

// The name of an activation ("none" for a code outside the table, as the writers always did).
inline const char* activation_name(Activation a) {
  const auto i = static_cast<std::uint32_t>(a);
  return i < kActivationNames.size() ? kActivationNames[i] : kActivationNames[0];
}

// The activation of a name or of the alias; nullopt for any other name.
inline std::optional<Activation> activation_from_name(const std::string& name) {
  if (name == kActivationAlias) return Activation::kNone;
  for (std::uint32_t i = 0; i < kActivationNames.size(); ++i) {
    if (name == kActivationNames[i]) return static_cast<Activation>(i);
  }
  return std::nullopt;
}

// "none, tanh, sigmoid, relu": the names a message lists as expected (the alias left out).
inline std::string activation_names_text() {
  std::string s;
  for (const char* n : kActivationNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace imucal::host
