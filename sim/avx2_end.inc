// The end of the AVX2 region begun by sim/avx2_begin.inc.
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
