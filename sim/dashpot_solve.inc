// The solve of one particle's implicit dashpots, (M + h D) dx = dt (force, torque), written
// once over a lane type L: a double (one particle: sim/dashpot_block.cpp) or four doubles
// (four particles: sim/dashpot_solve_avx2.cpp). Every lane does the same operations in the
// same order, without fused multiply-adds, so both give the same bytes.
//
// No include guard, on purpose (as sim/pair_law.inc): each instruction set compiles this file
// once, in a namespace of its own (SOILBIN_SOLVE_NAMESPACE); L needs + - * / and unary -.
#ifndef SOILBIN_SOLVE_NAMESPACE
#error "define SOILBIN_SOLVE_NAMESPACE before including dashpot_solve.inc"
#endif

namespace SOILBIN_SOLVE_NAMESPACE {

// The block's sums (DashpotBlock), lane by lane; symmetric 3x3 matrices as (xx, yy, zz, xy, xz, yz).
template <class L>
struct BlockLanes {
  L move, turn, move_nn[6], turn_nn[6], coupling[3];
};

template <class L>
struct Vec3Lanes {
  L x, y, z;
};

template <class L>
[[gnu::always_inline]] inline void inverse(const L a[6], L one, L out[6]) {
  const L c00 = a[1] * a[2] - a[5] * a[5], c01 = a[4] * a[5] - a[3] * a[2], c02 = a[3] * a[5] - a[4] * a[1];
  const L inv_det = one / (a[0] * c00 + a[3] * c01 + a[4] * c02);
  out[0] = c00 * inv_det;
  out[1] = (a[0] * a[2] - a[4] * a[4]) * inv_det;
  out[2] = (a[0] * a[1] - a[3] * a[3]) * inv_det;
  out[3] = c01 * inv_det;
  out[4] = c02 * inv_det;
  out[5] = (a[3] * a[4] - a[0] * a[5]) * inv_det;
}

template <class L>
[[gnu::always_inline]] inline Vec3Lanes<L> times(const L a[6], L x, L y, L z) {
  return {a[0] * x + a[3] * y + a[4] * z, a[3] * x + a[1] * y + a[5] * z, a[4] * x + a[5] * y + a[2] * z};
}

template <class L>
[[gnu::always_inline]] inline Vec3Lanes<L> cross(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class L>
[[gnu::always_inline]] inline L dot(const Vec3Lanes<L>& a, const Vec3Lanes<L>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}

// (M + h D) by the Schur complement of its translation block, with the block's structure:
// both diagonal blocks symmetric, the coupling h [s]x skew (s = the sums' coupling), so that
// [[T, -h [s]x], [h [s]x, R]] (dv, dw) = dt (force, torque). h is the step times the weight
// of the new velocity (Model::Damping::implicit_weight). `zero` and `one` as lanes.
template <class L>
[[gnu::always_inline]] inline void implicit_increment(const BlockLanes<L>& own, L mass, L inertia, L dt, L h,
                                                      const Vec3Lanes<L>& force, const Vec3Lanes<L>& torque, L zero,
                                                      L one, Vec3Lanes<L>& dv, Vec3Lanes<L>& dw) {
  L t[6], r[6];
  for (int c = 0; c < 6; ++c) {
    t[c] = h * own.move_nn[c];
    r[c] = -h * own.turn_nn[c];
  }
  const L t_iso = mass + h * own.move, r_iso = inertia + h * own.turn;
  for (int c = 0; c < 3; ++c) {
    t[c] = t[c] + t_iso;
    r[c] = r[c] + r_iso;
  }
  L t_inverse[6];
  inverse(t, one, t_inverse);
  const Vec3Lanes<L> s{h * own.coupling[0], h * own.coupling[1], h * own.coupling[2]};
  // The top-right block is X = -[s]x; Y = T^-1 X column by column (X e_k = e_k x s).
  const Vec3Lanes<L> y0 = times(t_inverse, zero, -s.z, s.y);
  const Vec3Lanes<L> y1 = times(t_inverse, s.z, zero, -s.x);
  const Vec3Lanes<L> y2 = times(t_inverse, -s.y, s.x, zero);
  // The Schur complement R - X^T Y, symmetric; X^T Y = [s]x Y has the columns s x y_k.
  const Vec3Lanes<L> z0 = cross(s, y0), z1 = cross(s, y1), z2 = cross(s, y2);
  const L schur[6] = {r[0] - z0.x, r[1] - z1.y, r[2] - z2.z, r[3] - z1.x, r[4] - z2.x, r[5] - z2.y};
  const Vec3Lanes<L> bt{dt * force.x, dt * force.y, dt * force.z};
  const Vec3Lanes<L> br{dt * torque.x, dt * torque.y, dt * torque.z};
  L schur_inverse[6];
  inverse(schur, one, schur_inverse);
  dw = times(schur_inverse, br.x - dot(y0, bt), br.y - dot(y1, bt), br.z - dot(y2, bt));  // S^-1 (br - Y^T bt)
  const Vec3Lanes<L> tb = times(t_inverse, bt.x, bt.y, bt.z);
  dv = {tb.x - (dw.x * y0.x + dw.y * y1.x + dw.z * y2.x), tb.y - (dw.x * y0.y + dw.y * y1.y + dw.z * y2.y),
        tb.z - (dw.x * y0.z + dw.y * y1.z + dw.z * y2.z)};
}

}  // namespace SOILBIN_SOLVE_NAMESPACE
