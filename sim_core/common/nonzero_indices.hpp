// The indices of the non-zero entries of a flag array, in order (stream compaction): how the
// liquefaction update lists the particles its scalar pass must see.
#pragma once

#include <cstddef>
#include <cstdint>

namespace holdwatch {

/// Entries past the count that nonzero_indices() may overwrite: `out` needs room for
/// n + kNonzeroIndicesSlack indices (the AVX-512 version stores 16 at a time).
constexpr std::size_t kNonzeroIndicesSlack = 16;

/// Writes each i < n with flags[i] != 0 (NaN counts as non-zero) to out, in increasing order,
/// and returns how many. AVX-512 compress where the CPU has it, else a branch-free loop; both
/// give the same list.
std::size_t nonzero_indices(const double* flags, std::size_t n, std::int32_t* out);

/// The branch-free loop alone (no padding needed), for the CPUs without AVX-512 and as the
/// reference in tests.
std::size_t nonzero_indices_portable(const double* flags, std::size_t n, std::int32_t* out);

}  // namespace holdwatch
