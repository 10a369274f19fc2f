// The pair kernel four pairs at a time (AVX2, double precision). Every lane does exactly
// the operations of pair_force (sim/pair_kernel.hpp) in the same order, without fused
// multiply-adds, so the bytes are the same as the scalar kernel's (tests/test_pair_kernel.cpp).
// The pairs that are apart and not bonded are settled first, one by one; the lanes take only
// pairs with a force to compute.
// Only this file's own functions are compiled for AVX2 (each marked SOILBIN_AVX2; gcc and
// clang both take the attribute), so the library still runs on any x86-64 and the shared
// inline code is compiled once, for the baseline.
#include <cstddef>

#include "sim/pair_kernel.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

namespace soilbin {

bool pair_forces_avx2_available() {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}

}  // namespace soilbin

#define SOILBIN_AVX2 __attribute__((target("avx2")))

namespace soilbin {

namespace {

using D4 = __m256d;  // four lanes, one pair each; GCC's vector extensions give + - * /

struct V3 {
  D4 x, y, z;
};

SOILBIN_AVX2 inline D4 splat(double v) { return _mm256_set1_pd(v); }
SOILBIN_AVX2 inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
SOILBIN_AVX2 inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
SOILBIN_AVX2 inline V3 operator*(D4 s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
SOILBIN_AVX2 inline V3 operator*(const V3& a, D4 s) { return {a.x * s, a.y * s, a.z * s}; }
// The order of Eigen's three-term sums on x86-64 (SSE2 packets): (x + y) + z. (Eigen without
// vectorization would sum x + (y + z); tests/test_pair_kernel.cpp would say so.)
SOILBIN_AVX2 inline D4 dot(const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
SOILBIN_AVX2 inline D4 squared_norm(const V3& a) { return (a.x * a.x + a.y * a.y) + a.z * a.z; }
SOILBIN_AVX2 inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Lane by lane: yes where mask is set, otherwise no.
SOILBIN_AVX2 inline D4 select(D4 mask, D4 yes, D4 no) { return _mm256_blendv_pd(no, yes, mask); }
SOILBIN_AVX2 inline V3 select(D4 mask, const V3& yes, const V3& no) {
  return {select(mask, yes.x, no.x), select(mask, yes.y, no.y), select(mask, yes.z, no.z)};
}
SOILBIN_AVX2 inline D4 less(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
SOILBIN_AVX2 inline D4 less_equal(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
SOILBIN_AVX2 inline D4 greater(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
SOILBIN_AVX2 inline D4 greater_equal(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
SOILBIN_AVX2 inline D4 equal(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
SOILBIN_AVX2 inline D4 either(D4 a, D4 b) { return _mm256_or_pd(a, b); }

// Four stored vectors, lane l from v[l].
SOILBIN_AVX2 inline V3 load(const Vec3* v0, const Vec3* v1, const Vec3* v2, const Vec3* v3) {
  return {_mm256_set_pd(v3->x(), v2->x(), v1->x(), v0->x()), _mm256_set_pd(v3->y(), v2->y(), v1->y(), v0->y()),
          _mm256_set_pd(v3->z(), v2->z(), v1->z(), v0->z())};
}

// Four consecutive vectors (twelve doubles, x y z x y z ...) into lanes, and back.
SOILBIN_AVX2 inline V3 load_consecutive(const Vec3* v) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three packed doubles");
  const double* p = v->data();
  const D4 m0 = _mm256_loadu_pd(p), m1 = _mm256_loadu_pd(p + 4), m2 = _mm256_loadu_pd(p + 8);
  const D4 t0 = _mm256_permute2f128_pd(m0, m1, 0x30);  // x0 y0 x2 y2
  const D4 t1 = _mm256_permute2f128_pd(m0, m2, 0x21);  // z0 x1 z2 x3
  const D4 t2 = _mm256_permute2f128_pd(m1, m2, 0x30);  // y1 z1 y3 z3
  return {_mm256_shuffle_pd(t0, t1, 0xA), _mm256_shuffle_pd(t0, t2, 0x5), _mm256_shuffle_pd(t1, t2, 0xA)};
}

SOILBIN_AVX2 inline void store_consecutive(const V3& v, Vec3* out) {
  double* p = out->data();
  const D4 t0 = _mm256_shuffle_pd(v.x, v.y, 0x0);  // x0 y0 x2 y2
  const D4 t1 = _mm256_shuffle_pd(v.z, v.x, 0xA);  // z0 x1 z2 x3
  const D4 t2 = _mm256_shuffle_pd(v.y, v.z, 0xF);  // y1 z1 y3 z3
  _mm256_storeu_pd(p, _mm256_permute2f128_pd(t0, t1, 0x20));
  _mm256_storeu_pd(p + 4, _mm256_permute2f128_pd(t2, t0, 0x30));
  _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(t1, t2, 0x31));
}

struct Lanes {
  alignas(32) double x[4], y[4], z[4];
  SOILBIN_AVX2 explicit Lanes(const V3& v) {
    _mm256_store_pd(x, v.x);
    _mm256_store_pd(y, v.y);
    _mm256_store_pd(z, v.z);
  }
  Vec3 operator[](int l) const { return Vec3(x[l], y[l], z[l]); }
};

// A lane mask from the bits of movemask (bit l set: lane l).
SOILBIN_AVX2 inline D4 lane_mask(int bits) {
  const __m256i lane_bit = _mm256_set_epi64x(8, 4, 2, 1);
  return _mm256_castsi256_pd(
      _mm256_cmpgt_epi64(_mm256_and_si256(_mm256_set1_epi64x(bits), lane_bit), _mm256_setzero_si256()));
}

// The four pairs of a block: their indices, in increasing order, and whether they are four
// in a row (then their per-pair data is loaded and stored as whole vectors).
struct Block {
  std::ptrdiff_t pair[4];
  bool in_a_row;
};

// Four result slots (nine floats each). The doubles round to nearest, as static_cast<float>
// does. An inactive lane (apart, not bonded) is left to pair_apart, which clears a slot only
// when it is not zero already (a -0 from an earlier step stays -0).
SOILBIN_AVX2 inline void store_results(const PairKernel& c, const Block& k, int active_bits, const V3& force,
                          const V3& torque_i, const V3& torque_j) {
  static_assert(sizeof(PairResult) == 9 * sizeof(float), "PairResult is nine floats");
  __m128 r0 = _mm256_cvtpd_ps(force.x), r1 = _mm256_cvtpd_ps(force.y), r2 = _mm256_cvtpd_ps(force.z), r3 = _mm256_cvtpd_ps(torque_i.x);
  __m128 s0 = _mm256_cvtpd_ps(torque_i.y), s1 = _mm256_cvtpd_ps(torque_i.z), s2 = _mm256_cvtpd_ps(torque_j.x), s3 = _mm256_cvtpd_ps(torque_j.y);
  alignas(16) float last[4];
  _mm_store_ps(last, _mm256_cvtpd_ps(torque_j.z));
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);  // now lane by lane: fx fy fz tix
  _MM_TRANSPOSE4_PS(s0, s1, s2, s3);  // tiy tiz tjx tjy
  const __m128 first[4] = {r0, r1, r2, r3}, second[4] = {s0, s1, s2, s3};
  for (int l = 0; l < 4; ++l) {
    if (!(active_bits >> l & 1)) {
      pair_apart(c, k.pair[l]);
      continue;
    }
    float* slot = reinterpret_cast<float*>(c.result + k.pair[l]);
    _mm_storeu_ps(slot, first[l]);
    _mm_storeu_ps(slot + 4, second[l]);
    slot[8] = last[l];
  }
}

// Four particles' kinematics, transposed into lanes.
struct KinematicsLanes {
  V3 position, velocity, spin;
  D4 radius;
  alignas(16) std::uint32_t law_class[4];
};

SOILBIN_AVX2 inline KinematicsLanes load_kinematics(const Kinematics* kin, const Index* index) {
  const Kinematics& k0 = kin[index[0]];
  const Kinematics& k1 = kin[index[1]];
  const Kinematics& k2 = kin[index[2]];
  const Kinematics& k3 = kin[index[3]];
  KinematicsLanes out;
  {  // x y z r of each particle: a 4 x 4 transpose
    const D4 r0 = _mm256_loadu_pd(&k0.x), r1 = _mm256_loadu_pd(&k1.x);
    const D4 r2 = _mm256_loadu_pd(&k2.x), r3 = _mm256_loadu_pd(&k3.x);
    const D4 t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const D4 t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    out.position = {_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
                    _mm256_permute2f128_pd(t0, t2, 0x31)};
    out.radius = _mm256_permute2f128_pd(t1, t3, 0x31);
  }
  {  // vx vy vz wx, then wy wz class: two 4 x 4 transposes of floats
    __m128 a0 = _mm_loadu_ps(&k0.vx), a1 = _mm_loadu_ps(&k1.vx), a2 = _mm_loadu_ps(&k2.vx), a3 = _mm_loadu_ps(&k3.vx);
    _MM_TRANSPOSE4_PS(a0, a1, a2, a3);
    __m128 b0 = _mm_loadu_ps(&k0.wy), b1 = _mm_loadu_ps(&k1.wy), b2 = _mm_loadu_ps(&k2.wy), b3 = _mm_loadu_ps(&k3.wy);
    _MM_TRANSPOSE4_PS(b0, b1, b2, b3);
    out.velocity = {_mm256_cvtps_pd(a0), _mm256_cvtps_pd(a1), _mm256_cvtps_pd(a2)};
    out.spin = {_mm256_cvtps_pd(a3), _mm256_cvtps_pd(b0), _mm256_cvtps_pd(b1)};
    _mm_store_si128(reinterpret_cast<__m128i*>(out.law_class), _mm_castps_si128(b2));
  }
  return out;
}

static_assert(offsetof(Kinematics, r) == 3 * sizeof(double), "x y z r are loaded as one row");
static_assert(offsetof(Kinematics, wy) == offsetof(Kinematics, vx) + 4 * sizeof(float), "velocity rows");
static_assert(offsetof(Kinematics, law_class) == offsetof(Kinematics, wy) + 2 * sizeof(float), "class row");
static_assert(sizeof(Kinematics) >= offsetof(Kinematics, wy) + 4 * sizeof(float), "the class row is read whole");

// The four pairs' laws, field by field (one broadcast when the lanes share a law).
struct LawLanes {
  D4 kn, ks, friction, normal_damping, shear_damping, sliding_damping;
  D4 kn_area, ks_area, ks_polar, kn_inertia, inv_area, r_over_i, normal_strength, shear_strength;
};

constexpr int kLawDoubles = static_cast<int>(sizeof(PairLaw) / sizeof(double));
static_assert(sizeof(PairLaw) == 14 * sizeof(double), "PairLaw is 14 doubles, read by index");
static_assert(offsetof(PairLaw, contact) == 0 && offsetof(PairLaw, beam) == 6 * sizeof(double) &&
                  offsetof(LinearContact, shear_damping) == 4 * sizeof(double) &&
                  offsetof(LinearContact, sliding_damping) == 5 * sizeof(double) &&
                  offsetof(BondBeam, shear_strength) == 7 * sizeof(double),
              "PairLaw's fields in the order load_laws reads them");

SOILBIN_AVX2 inline LawLanes load_laws(const PairLaw* law, const std::size_t* index) {
  LawLanes out;
  D4* fields[14] = {&out.kn,       &out.ks,       &out.friction,   &out.normal_damping, &out.shear_damping,
                    &out.sliding_damping, &out.kn_area,  &out.ks_area,  &out.ks_polar,   &out.kn_inertia,     &out.inv_area,
                    &out.r_over_i, &out.normal_strength, &out.shear_strength};
  if (index[0] == index[1] && index[0] == index[2] && index[0] == index[3]) {
    const double* one = reinterpret_cast<const double*>(&law[index[0]]);
    for (int f = 0; f < kLawDoubles; ++f) *fields[f] = splat(one[f]);
    return out;
  }
  const double* l0 = reinterpret_cast<const double*>(&law[index[0]]);
  const double* l1 = reinterpret_cast<const double*>(&law[index[1]]);
  const double* l2 = reinterpret_cast<const double*>(&law[index[2]]);
  const double* l3 = reinterpret_cast<const double*>(&law[index[3]]);
  for (int f = 0; f < kLawDoubles; ++f) *fields[f] = _mm256_set_pd(l3[f], l2[f], l1[f], l0[f]);
  return out;
}

// rotate_into_plane (sim/vec.hpp), lane by lane, its branches as selections.
SOILBIN_AVX2 inline V3 rotate_into_plane(const V3& stored, const V3& n) {
  const D4 one = splat(1.0);
  const D4 along = dot(n, stored);
  const D4 old2 = squared_norm(stored);
  const D4 x = along * along / old2;
  const D4 series = one + x * (splat(0.5) + splat(0.375) * x);
  const D4 root = one / _mm256_sqrt_pd(one - x);
  const D4 scale = select(less(x, splat(1e-4)), series, root);
  V3 turned = scale * (stored - along * n);
  turned = select(less(x, one), turned, V3{splat(0.0), splat(0.0), splat(0.0)});
  return select(equal(along, splat(0.0)), stored, turned);
}

// The four pairs of block k. Returns how many bonds broke.
SOILBIN_AVX2 std::size_t pair_block(const PairKernel& c, const Block& k) {
  std::int32_t bond[4];
  Index ends_i[4], ends_j[4];
  int bonded_bits = 0;
  for (int l = 0; l < 4; ++l) {
    bond[l] = c.bond[k.pair[l]];
    ends_i[l] = c.i[k.pair[l]];
    ends_j[l] = c.j[k.pair[l]];
    if (bond[l] >= 0 && c.bonds->intact[bond[l]]) bonded_bits |= 1 << l;
  }

  const KinematicsLanes a = load_kinematics(c.kin, ends_i);
  const KinematicsLanes b = load_kinematics(c.kin, ends_j);
  const V3 delta = b.position - a.position;
  const D4 reach = a.radius + b.radius;
  const D4 dist2 = squared_norm(delta);
  const D4 touching = less(dist2, reach * reach);
  const int touching_bits = _mm256_movemask_pd(touching);
  if ((touching_bits | bonded_bits) == 0) {
    for (int l = 0; l < 4; ++l) pair_apart(c, k.pair[l]);
    return 0;
  }

  const D4 dist = _mm256_sqrt_pd(dist2);
  const V3 n = (splat(1.0) / dist) * delta;
  const D4 overlap = reach - dist;
  const D4 arm_i = a.radius - splat(0.5) * overlap;
  const D4 arm_j = b.radius - splat(0.5) * overlap;
  std::size_t law_index[4];
  for (int l = 0; l < 4; ++l)
    law_index[l] = c.law_index(a.law_class[l], b.law_class[l], k.pair[l]);
  const LawLanes law = load_laws(c.law, law_index);
  const V3 v_rel = (b.velocity - cross(b.spin, arm_j * n)) - (a.velocity + cross(a.spin, arm_i * n));
  const D4 dt = splat(c.dt);
  const D4 zero = splat(0.0);
  const V3 zero3{zero, zero, zero};

  // Contact (linear_contact_force, sim/contact_model.hpp).
  const D4 vn = dot(v_rel, n);
  const V3 vt = v_rel - vn * n;
  const V3 shear_before = k.in_a_row ? load_consecutive(c.shear + k.pair[0])
                                     : load(c.shear + k.pair[0], c.shear + k.pair[1], c.shear + k.pair[2],
                                            c.shear + k.pair[3]);
  V3 fs = rotate_into_plane(shear_before, n) +
          (law.ks * dt) * vt;
  const D4 fn = law.kn * overlap;
  const D4 fs_max = law.friction * fn;
  const D4 fs2 = squared_norm(fs);
  const D4 sliding = greater(fs2, fs_max * fs_max);
  fs = select(sliding, (fs_max / _mm256_sqrt_pd(fs2)) * fs, fs);
  // While sliding: zero (as the scalar law's untouched zero, not 0 * vt), or PFC's full shear.
  const V3 sliding_dashpot = select(equal(law.sliding_damping, zero), zero3, law.sliding_damping * vt);
  const V3 shear_dashpot = select(sliding, sliding_dashpot, law.shear_damping * vt);
  V3 f = ((law.normal_damping * vn - fn) * n + fs) + shear_dashpot;
  f = select(touching, f, zero3);

  // Bond (parallel_bond_step, sim/bond_model.hpp).
  V3 moment = zero3;
  int intact_bits = 0;
  V3 bond_fs = zero3, bond_ms = zero3;
  D4 bond_fn = zero, bond_mn = zero;
  if (bonded_bits) {
    const BondList& bl = *c.bonds;
    // After a list build the bonds are in pair order, so four bonded lanes are often four
    // bonds in a row (each index checked: bonds added later may sit elsewhere).
    const bool consecutive = bonded_bits == 0xF && bond[1] == bond[0] + 1 && bond[2] == bond[0] + 2 &&
                             bond[3] == bond[0] + 3;
    D4 normal_before, twist_before;
    V3 shear_before, bend_before;
    if (consecutive) {
      const std::size_t q = static_cast<std::size_t>(bond[0]);
      normal_before = _mm256_loadu_pd(&bl.normal_force[q]);
      twist_before = _mm256_loadu_pd(&bl.twist_moment[q]);
      shear_before = load_consecutive(&bl.shear_force[q]);
      bend_before = load_consecutive(&bl.bend_moment[q]);
    } else {
      const Vec3 none = Vec3::Zero();
      alignas(32) double normal[4], twist[4];
      const Vec3 *shear[4], *bend[4];
      for (int l = 0; l < 4; ++l) {
        const bool on = bonded_bits >> l & 1;
        normal[l] = on ? bl.normal_force[bond[l]] : 0.0;
        twist[l] = on ? bl.twist_moment[bond[l]] : 0.0;
        shear[l] = on ? &bl.shear_force[bond[l]] : &none;
        bend[l] = on ? &bl.bend_moment[bond[l]] : &none;
      }
      normal_before = _mm256_load_pd(normal);
      twist_before = _mm256_load_pd(twist);
      shear_before = load(shear[0], shear[1], shear[2], shear[3]);
      bend_before = load(bend[0], bend[1], bend[2], bend[3]);
    }
    const V3 d_shear = (v_rel - vn * n) * dt;
    const D4 d_approach = -vn * dt;
    const V3 d_theta = dt * (b.spin - a.spin);
    const D4 d_twist = dot(d_theta, n);
    const V3 d_bend = d_theta - d_twist * n;
    bond_fn = normal_before + law.kn_area * d_approach;
    bond_fs = rotate_into_plane(shear_before, n) + law.ks_area * d_shear;
    bond_mn = twist_before + law.ks_polar * d_twist;
    bond_ms = rotate_into_plane(bend_before, n) + law.kn_inertia * d_bend;
    const D4 sigma_room = law.normal_strength + bond_fn * law.inv_area;
    const D4 abs_mn = _mm256_andnot_pd(splat(-0.0), bond_mn);
    const D4 tau_room = law.shear_strength - abs_mn * (splat(0.5) * law.r_over_i);
    const D4 broken =
        either(either(less_equal(sigma_room, zero),
                      greater_equal(squared_norm(bond_ms) * (law.r_over_i * law.r_over_i), sigma_room * sigma_room)),
               either(less_equal(tau_room, zero),
                      greater_equal(squared_norm(bond_fs) * (law.inv_area * law.inv_area), tau_room * tau_room)));
    intact_bits = bonded_bits & ~_mm256_movemask_pd(broken);
    const D4 holds = lane_mask(intact_bits);
    const V3 bond_force = (-bond_fn) * n + bond_fs;
    f = select(holds, f + bond_force, f);
    moment = select(holds, bond_mn * n + bond_ms, zero3);
  }

  // Contact history: the spring where touching, forgotten otherwise.
  const V3 shear_after = select(touching, fs, zero3);
  const D4 normal_after = select(touching, fn, zero);
  if (k.in_a_row) {
    store_consecutive(shear_after, c.shear + k.pair[0]);
    _mm256_storeu_pd(c.normal_force + k.pair[0], normal_after);
  } else {
    const Lanes shear_lanes(shear_after);
    alignas(32) double normal_lanes[4];
    _mm256_store_pd(normal_lanes, normal_after);
    for (int l = 0; l < 4; ++l) {
      c.shear[k.pair[l]] = shear_lanes[l];
      c.normal_force[k.pair[l]] = normal_lanes[l];
    }
  }

  const V3 n_cross_f = cross(n, f);
  store_results(c, k, touching_bits | bonded_bits, f, arm_i * n_cross_f + moment, arm_j * n_cross_f - moment);

  std::size_t broke = 0;
  if (intact_bits == 0xF && bond[1] == bond[0] + 1 && bond[2] == bond[0] + 2 && bond[3] == bond[0] + 3) {
    BondList& bl = *c.bonds;
    const std::size_t q = static_cast<std::size_t>(bond[0]);
    _mm256_storeu_pd(&bl.normal_force[q], bond_fn);
    _mm256_storeu_pd(&bl.twist_moment[q], bond_mn);
    store_consecutive(bond_fs, &bl.shear_force[q]);
    store_consecutive(bond_ms, &bl.bend_moment[q]);
  } else if (bonded_bits) {
    BondList& bl = *c.bonds;
    const Lanes bond_shear(bond_fs), bond_bend(bond_ms);
    alignas(32) double bond_normal[4], bond_twist[4];
    _mm256_store_pd(bond_normal, bond_fn);
    _mm256_store_pd(bond_twist, bond_mn);
    for (int l = 0; l < 4; ++l) {
      if (!(bonded_bits >> l & 1)) continue;
      const std::size_t q = static_cast<std::size_t>(bond[l]);
      if (intact_bits >> l & 1) {
        bl.normal_force[q] = bond_normal[l];
        bl.shear_force[q] = bond_shear[l];
        bl.twist_moment[q] = bond_twist[l];
        bl.bend_moment[q] = bond_bend[l];
      } else {
        bl.intact[q] = 0;
        ++broke;
      }
    }
  }
  return broke;
}

}  // namespace

SOILBIN_AVX2 std::size_t pair_forces_avx2(const PairKernel& c, std::ptrdiff_t begin, std::ptrdiff_t end) {
  // First the pairs that are apart and not bonded (a fifth to a third of a list, more with a
  // wider skin) are settled one by one, by the same test as pair_force's; the others are
  // gathered and computed four at a time, so that no lane is spent on a pair with no force.
  std::ptrdiff_t active[kPairChunk];
  std::ptrdiff_t count = 0;
  for (std::ptrdiff_t k = begin; k < end; ++k) {
    // The partner's line is the latency that bounds this loop: ask for it early.
    if (k + kPrefetchDistance < c.size) __builtin_prefetch(&c.kin[c.j[k + kPrefetchDistance]]);
    const std::int32_t bond = c.bond[k];
    if (!(bond >= 0 && c.bonds->intact[bond])) {
      const Kinematics& a = c.kin[c.i[k]];
      const Kinematics& b = c.kin[c.j[k]];
      const Vec3 delta(b.x - a.x, b.y - a.y, b.z - a.z);
      const double reach = a.r + b.r;
      if (!(delta.squaredNorm() < reach * reach)) {
        pair_apart(c, k);
        continue;
      }
    }
    active[count++] = k;
  }
  std::size_t broke = 0;
  std::ptrdiff_t at = 0;
  for (; at + 4 <= count; at += 4) {
    const Block block{{active[at], active[at + 1], active[at + 2], active[at + 3]},
                      active[at + 3] == active[at] + 3};
    broke += pair_block(c, block);
  }
  for (; at < count; ++at) broke += pair_force(c, active[at]);
  return broke;
}

}  // namespace soilbin

#undef SOILBIN_AVX2

#else  // no AVX2 kernel in this build

namespace soilbin {
bool pair_forces_avx2_available() { return false; }
std::size_t pair_forces_avx2(const PairKernel& c, std::ptrdiff_t begin, std::ptrdiff_t end) {
  std::size_t broke = 0;
  for (std::ptrdiff_t k = begin; k < end; ++k) broke += pair_force(c, k);
  return broke;
}
}  // namespace soilbin

#endif
