// Whether this test binary runs under AddressSanitizer (scripts/test.sh --sanitize).
//
// Resident memory is then not the program's: freed blocks wait in ASan's quarantine (up to
// 256 MB) before reuse, so it grows for minutes by design. Tests that bound resident memory
// leave that bound to LeakSanitizer at exit there; everything else they check still holds.
#pragma once

#include <limits>

namespace holdwatch::test_support {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

// `kb` as the bound of a resident-memory growth in kB, or no bound under AddressSanitizer.
constexpr long rssBoundKb(long kb) {
  return kUnderAddressSanitizer ? std::numeric_limits<long>::max() : kb;
}

}  // namespace holdwatch::test_support
