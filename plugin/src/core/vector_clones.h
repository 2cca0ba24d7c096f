// vector_clones.h: DLLS_VECTOR_CLONES compiles a hot loop for AVX2 as well as for the baseline
// and picks one when the library loads (GCC/Clang function multiversioning on x86-64 ELF).
// AVX2 without FMA: the clones perform the same IEEE operations, so their results agree bit
// for bit, and an image never depends on the machine that rendered it.
#pragma once

// DLLS_MEMBER_VECTOR_CLONES is the same for member functions defined out of line, which clang
// 14 does not multiversion (it leaves the symbol undefined): there, the baseline only.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(DLLS_NO_VECTOR_CLONES)
#define DLLS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#if defined(__clang__)
#define DLLS_MEMBER_VECTOR_CLONES
#else
#define DLLS_MEMBER_VECTOR_CLONES DLLS_VECTOR_CLONES
#endif
#else
#define DLLS_VECTOR_CLONES
#define DLLS_MEMBER_VECTOR_CLONES
#endif
