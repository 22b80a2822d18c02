// PEPTKIT_KERNEL marks a hot loop to be built twice with GCC on x86-64, for AVX2 (4 doubles a
// vector) and for the portable default (SSE2), the variant the CPU supports chosen at load time;
// the default build stays portable (no -march). FMA is not enabled, so both variants round every
// operation alike. Not inlined, so that each call goes through the chosen variant. Other
// compilers and targets build the loop once.
#pragma once

#if defined(__clang__)
// Clang does not vectorise min/max reductions of doubles without -ffast-math: no warning.
#pragma clang diagnostic ignored "-Wpass-failed"
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PEPTKIT_KERNEL __attribute__((target_clones("avx2", "default"))) __attribute__((noinline))
#else
#define PEPTKIT_KERNEL
#endif
