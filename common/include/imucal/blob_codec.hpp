// The blob codec: a version-1 or -2 blob (byte map in blob_layout.hpp) to a Model (model.hpp) and
// back, noexcept and allocation-free; blob_write() is the exact inverse of blob_parse() for every
// model blob_parse() accepts. Defined in common/src/blob_parse.cpp (blob_parse, blob_payload_size)
// and common/src/blob_write.cpp (blob_write).
#pragma once

#include <cstddef>
#include <cstdint>

#include "imucal/model.hpp"
#include "imucal/status.h"

namespace imucal {

// Validates and decodes a blob of exactly `size` bytes into `out`. Checks, in order: size vs
// header, magic, version (0 and newer are refused), header size, header CRC, total size, payload
// CRC, reserved fields, sensor id, then every section's codes, dimensions against the compiled
// capacity (check_nn_capacity, capacity.hpp), finiteness, and that both matrices M have a finite
// inverse. On failure `out` is left in an unspecified but valid state.
imucal_status_t blob_parse(const std::uint8_t* data, std::size_t size, Model& out) noexcept;

// The same checks, keeping less (ModelSpec: no network arrays or weights, no temperature terms;
// each of them is still read and checked). What the target runtime decodes first, on its stack;
// then it copies the rest straight from the blob into its arena (the two functions below).
imucal_status_t blob_parse_spec(const std::uint8_t* data, std::size_t size,
                                ModelSpec& out) noexcept;

// The same for a classical-only runtime: a blob with a network is refused with
// IMUCAL_ERR_UNSUPPORTED once its mode is read (its network is not decoded; no code for it).
imucal_status_t blob_parse_spec_classical(const std::uint8_t* data, std::size_t size,
                                          ModelSpec& out) noexcept;

// From a blob that blob_parse_spec() accepted with `nn`: the network's arrays (if arrays is
// non-null) and its weights (if weights is non-null: nn.n_weights floats, layer l at
// nn.layers[l].weight_offset), as blob_parse() stores them.
void blob_read_nn(const std::uint8_t* data, const NnShape& nn, NnArrays* arrays,
                  float* weights) noexcept;
// From such a blob of `size` bytes with temperature terms: the terms, as blob_parse() stores them.
void blob_read_temperature(const std::uint8_t* data, std::size_t size,
                           TemperatureTerms<float>& t) noexcept;

// Exact payload size for a model's nn dimensions (calibration + nn section), for writers.
std::size_t blob_payload_size(const NnShape& nn) noexcept;
// The same for a whole model: + the temperature section when it has temperature terms.
std::size_t blob_payload_size(const Model& model) noexcept;
// The version blob_write() gives a model: 1 without temperature terms, 2 with them.
std::uint16_t blob_version_for(const Model& model) noexcept;

// Encodes `model` as a blob of blob_version_for(model) into buf (capacity cap). On success
// *written is the blob's size. Refuses (without writing past cap) a model that blob_parse would
// refuse for its dimensions or temperature degree.
imucal_status_t blob_write(const Model& model, std::uint8_t* buf, std::size_t cap,
                           std::size_t* written) noexcept;

}  // namespace imucal
