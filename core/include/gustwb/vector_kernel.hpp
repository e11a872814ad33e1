// GUSTWB_VECTOR_KERNEL marks a batch kernel (a loop the compiler vectorises) to be compiled twice,
// for AVX2 and for the baseline x86-64 of the portable build, the one run chosen when the library
// is loaded by what the CPU has (GCC's target_clones, resolved through an ifunc). AVX2 without FMA:
// no multiply-add is contracted, so the two clones give the same bits and a result does not depend
// on the machine. Empty where the build already targets AVX2 (-march=native on such a machine),
// on other compilers and on other architectures.
//
// On the NACA 0012 grid (16384 cells, HLLEW) the AVX2 clones of the flux and of the residual's
// reconstruction make the inviscid residual 0.57 times as dear as the SSE2 ones
// (tests/bench/bench_flow.cpp). Measure before marking a kernel: LU-SGS's spectral radii, cloned,
// made the sweep pair 1.7 times as dear on this machine's EPYC, and are not marked.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define GUSTWB_VECTOR_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define GUSTWB_VECTOR_KERNEL
#endif
