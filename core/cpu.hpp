#pragma once
// What this CPU can run beyond the x86-64 baseline, asked once: the vector kernels (the pair
// law and the implicit dashpots' solve in AVX2) run only where it says so.
namespace soilbin {

inline bool cpu_has_avx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace soilbin
