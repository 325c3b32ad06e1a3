// The message decoders' fuzz targets share one input layout: the first byte picks one of the
// nine holdwatch topic types (in the order of the list given), the rest is that type's bytes on
// the wire. The committed corpora depend on this order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace holdwatch::fuzz {

template <class T>
struct TypeTag {
  using type = T;
};

/// Calls decode(TypeTag<T>{}, bytes, size) for the type picked by data[0] among Types.
template <class... Types, class Decode>
int decode_picked_type(const std::uint8_t* data, std::size_t size, Decode&& decode) {
  if (size < 1 || size > (1u << 20)) return 0;
  const std::size_t pick = data[0] % sizeof...(Types);
  std::size_t k = 0;
  ((k++ == pick ? decode(TypeTag<Types>{}, data + 1, size - 1) : void()), ...);
  return 0;
}

/// The converter to the plain message may refuse a value it cannot hold (an enum out of range,
/// a bad time) with std::invalid_argument; anything else escapes to the fuzzer.
template <class Converter, class Wire>
void convert_or_refuse(const Wire& m) {
  try {
    Converter::from_message(m);
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace holdwatch::fuzz
