#ifndef granular_core_fnv1a_h
#define granular_core_fnv1a_h

/**
 * @file
 * FNV-1a, 64 bit: the checksum of the checkpoint files and of the DEM
 * benchmark's state. Not cryptographic; it catches a torn or altered file
 * and tells two bit patterns apart. Chain calls over pieces by passing the
 * previous result as `h`.
 */

#include <cstddef>
#include <cstdint>

namespace granular
{
  constexpr std::uint64_t fnv1a_offset = 14695981039346656037ull;

  inline std::uint64_t fnv1a(const void *data, std::size_t n, std::uint64_t h = fnv1a_offset)
  {
    const auto *bytes = static_cast<const unsigned char *>(data);
    for (std::size_t i = 0; i < n; ++i)
      h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
  }
} // namespace granular

#endif
