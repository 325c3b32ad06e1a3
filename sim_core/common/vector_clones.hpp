// HOLDWATCH_VECTOR_CLONES: a loop function compiled also for AVX2 (4 doubles a vector) and
// AVX-512 (8), the version chosen at load time for the CPU it runs on. sim_core is built
// without FMA contraction (sim_core/CMakeLists.txt), so every version gives the same bits.
//
// HOLDWATCH_FMA_CLONES: a function that calls std::fma, compiled also for x86-64-v3 (AVX2 and
// FMA, every x86 CPU since about 2013), where a fused multiply-add is one instruction; the
// baseline version calls the C library's fma. std::fma rounds once, exactly, on every CPU, so
// both versions give the same bits (elsewhere FMA hardware is the baseline, or the library's).
//
// HOLDWATCH_BASELINE_ONLY (a compile definition) builds the baseline versions alone: the test
// sim_core_cpu_versions_give_the_same_bits compares such a build with the normal one.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(HOLDWATCH_BASELINE_ONLY)
#define HOLDWATCH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define HOLDWATCH_FMA_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define HOLDWATCH_VECTOR_CLONES
#define HOLDWATCH_FMA_CLONES
#endif
