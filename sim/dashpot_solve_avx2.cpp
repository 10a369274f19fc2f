// The implicit dashpots' solve four particles at a time (AVX2, double precision): the solve of
// sim/dashpot_solve.inc compiled for a lane of four doubles, so that every lane does exactly
// the operations of the scalar solve in the same order, without fused multiply-adds, and the
// bytes are the same. Only this file's functions are compiled for AVX2 (the region between
// the target pragmas), so the library still runs on any x86-64.
#include "core/cpu.hpp"
#include "sim/dashpot_block.hpp"

#if defined(__x86_64__) && defined(__GNUC__)

namespace soilbin {
bool implicit_increments_avx2_available() { return cpu_has_avx2(); }
}  // namespace soilbin

#include "sim/avx2_begin.inc"

namespace soilbin {

#define SOILBIN_SOLVE_NAMESPACE avx2_solve
#include "sim/dashpot_solve.inc"
#undef SOILBIN_SOLVE_NAMESPACE

namespace {

using D4 = double __attribute__((vector_size(32)));  // GCC's vector extensions give + - * / and unary -

inline D4 load(const double* p) { return *reinterpret_cast<const D4*>(p); }  // (32-byte aligned arrays)
inline void store(double* p, D4 v) { *reinterpret_cast<D4*>(p) = v; }

}  // namespace

void implicit_increments_avx2(IncrementGroup& g, double dt, double hold) {
  avx2_solve::BlockLanes<D4> b;
  b.move = load(g.move);
  b.turn = load(g.turn);
  for (int c = 0; c < 6; ++c) {
    b.move_nn[c] = load(g.move_nn[c]);
    b.turn_nn[c] = load(g.turn_nn[c]);
  }
  for (int c = 0; c < 3; ++c) b.coupling[c] = load(g.coupling[c]);
  const D4 zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0}, step = {dt, dt, dt, dt};
  const D4 held = {hold, hold, hold, hold};
  avx2_solve::Vec3Lanes<D4> v, w;
  avx2_solve::implicit_increment(b, load(g.mass), load(g.inertia), step, held,
                                 {load(g.force[0]), load(g.force[1]), load(g.force[2])},
                                 {load(g.torque[0]), load(g.torque[1]), load(g.torque[2])}, zero, one, v, w);
  store(g.dv[0], v.x);
  store(g.dv[1], v.y);
  store(g.dv[2], v.z);
  store(g.dw[0], w.x);
  store(g.dw[1], w.y);
  store(g.dw[2], w.z);
}

}  // namespace soilbin

#include "sim/avx2_end.inc"

#else  // no AVX2 solve in this build

namespace soilbin {
bool implicit_increments_avx2_available() { return false; }
void implicit_increments_avx2(IncrementGroup&, double, double) {}
}  // namespace soilbin

#endif
