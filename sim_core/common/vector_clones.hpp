// HOLDWATCH_VECTOR_CLONES: a loop function compiled also for AVX2 (4 doubles a vector) and
// AVX-512 (8), the version chosen at load time for the CPU it runs on. sim_core is built
// without FMA contraction (sim_core/CMakeLists.txt), so every version gives the same bits.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HOLDWATCH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HOLDWATCH_VECTOR_CLONES
#endif
