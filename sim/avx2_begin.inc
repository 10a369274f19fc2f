// The start of a region of functions compiled for AVX2 (ended by sim/avx2_end.inc). Include
// every header before it: what it defines inline is then compiled once, for the baseline.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
