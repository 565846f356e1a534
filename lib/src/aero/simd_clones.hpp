#pragma once
// detail: BLADEROW_SIMD_CLONES marks a hot numerical loop of the cascade aerodynamics for GCC's
// function multiversioning (target_clones): an FMA copy (which implies AVX: 256-bit vectors),
// chosen when the program loads on a CPU that supports FMA, and the baseline x86-64 (SSE2)
// copy otherwise. ("arch=haswell" would dispatch on the CPU model, not its features: an EPYC
// or a later Xeon would get the baseline copy.) The library is built
// without -march (portable binaries), so without this these loops run at half the vector width.
// FMA contraction changes the rounding of a * b + c only: the aero tests compare against their
// independent twins (dense solve, values before the fast path) at 1e-12, unchanged.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define BLADEROW_SIMD_CLONES __attribute__((target_clones("fma", "default")))
#else
#define BLADEROW_SIMD_CLONES
#endif
