#pragma once
/// Runtime dispatch of the hot kernels on x86-64: RTPLAN_KERNEL gives a function an AVX2
/// clone beside its baseline (SSE2) one, and the loader picks the one the CPU runs (GCC's
/// target_clones, an ifunc resolved once at start-up). The build itself targets the
/// baseline, so a binary runs on any x86-64. Bit-identical on every path: "avx2" does not
/// enable FMA, the kernels use only + - * / sqrt and comparisons, and -ffp-contract=off
/// keeps every product rounded on its own; vectorising them reorders no sum.
/// Defined only where CMake asks for it (RTPLAN_DISPATCH, x86-64 hosts with ifunc); empty
/// on Arm, in the freestanding images and in the sanitizer and fuzzing builds.
#if defined(RTPLAN_DISPATCH) && defined(__x86_64__) && defined(__gnu_linux__)
#define RTPLAN_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define RTPLAN_KERNEL
#endif
