// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/mobile_ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:1e61d0b2ef62f3b15e7ea9fa418b2c4749e20064c4ea18644c6b93a6a5aee073
// content:  sha256:210999cc463aae8ae190f71d9dcdd68dfec4512aeef7e8c67867b9a9b1c7169f
/* UR5 on a differential-drive base (URDF assembly): C99 kernels.
 *
 * Source: URDF mobile_ur5.urdf (robot 'mobile_ur5'), imported by derive/urdf.
 * The same kernels as kernels.py (see kernels.h for the calling convention): double
 * precision, no allocation, caller-provided outputs, matrices row-major.
 */
#include "kernels.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

/* Block of states processed together by the batched entry points: inputs are transposed
   into entry-major blocks of NHGEN_LANES states so that the compiler vectorizes the kernel
   body across states (8 doubles fill one AVX-512 register; SSE2 and AVX2 take 4 and 2
   vector operations a block). */
#ifndef NHGEN_LANES
#define NHGEN_LANES 8
#endif

#if defined(__GNUC__) || defined(__clang__)
#define NHGEN_INLINE static inline __attribute__((always_inline))
#else
#define NHGEN_INLINE static inline
#endif

/* Function multiversioning of the block loops: one clone per instruction set, chosen once at
   load time (GNU ifunc). The shipped build uses portable flags only; define NHGEN_NO_CLONES
   to turn this off, or NHGEN_CLONES to an attribute of your own. The clones give the same
   bits as the default code: no FMA contraction (-ffp-contract=off) and no libm calls in the
   kernel bodies. */
#if !defined(NHGEN_CLONES) && !defined(NHGEN_NO_CLONES) && defined(__x86_64__) \
    && defined(__linux__) && defined(__GLIBC__) && defined(__has_attribute)
#if __has_attribute(target_clones) && (!defined(__clang__) || __clang_major__ >= 14)
#define NHGEN_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
#endif
#ifndef NHGEN_CLONES
#define NHGEN_CLONES
#endif

/* sin and cos without libm, branch-free so that loops over states vectorize, and the same
   bits on every platform: x = k pi/2 + r with k = nearest integer to 2x/pi (the 1.5 * 2^52
   shifter), r by Cody-Waite reduction with pi/2 in three parts (fdlibm's pio2_1, pio2_2 and
   pio2_2t; k * pio2_1 and k * pio2_2 are exact for |k| < 2^20), fdlibm's minimax polynomials
   (k_sin.c, k_cos.c) on [-pi/4, pi/4], and the quadrant n = k mod 4 in {-2..2} applied as
   sin x = sin r cos(n pi/2) + cos r sin(n pi/2) with cos(n pi/2) = 1 - |n| and
   sin(n pi/2) = n (2 - |n|), both exact. Error <= 2 ulp for |x| < 1e6 (sin(-0) gives +0).
   Needs double evaluation (FLT_EVAL_METHOD 0, i.e. SSE2 or any 64-bit target) and no
   -ffast-math; otherwise, or with NHGEN_LIBM_TRIG defined, libm is used. */
#if defined(NHGEN_LIBM_TRIG) || !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0 \
    || defined(__FAST_MATH__)
#define nhgen_sin sin
#define nhgen_cos cos
#else
NHGEN_INLINE double nhgen_round_(double x)
{
    return (x + 6755399441055744.0) - 6755399441055744.0;
}

NHGEN_INLINE double nhgen_reduce_(double x, double k)
{
    return ((x - k * 1.57079632673412561417e+00) - k * 6.07710050630396597660e-11)
           - k * 2.02226624879595063154e-21;
}

NHGEN_INLINE double nhgen_ksin_(double r)
{
    const double z = r * r, w = z * z;
    const double p = 8.33333333332248946124e-03
                     + z * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06)
                     + z * w * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
    return r + (z * r) * (-1.66666666666666324348e-01 + z * p);
}

NHGEN_INLINE double nhgen_kcos_(double r)
{
    const double z = r * r, w = z * z;
    const double p = z * (4.16666666666666019037e-02
                          + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05))
                     + w * w * (-2.75573143513906633035e-07
                                + z * (2.08757232129817482790e-09
                                       + z * -1.13596475577881948265e-11));
    const double hz = 0.5 * z, t = 1.0 - hz;
    return t + (((1.0 - t) - hz) + z * p);
}

NHGEN_INLINE double nhgen_sin(double x)
{
    const double k = nhgen_round_(x * 0.63661977236758134308);
    const double r = nhgen_reduce_(x, k);
    const double n = k - 4.0 * nhgen_round_(0.25 * k);
    return nhgen_ksin_(r) * (1.0 - fabs(n)) + nhgen_kcos_(r) * (n * (2.0 - fabs(n)));
}

NHGEN_INLINE double nhgen_cos(double x)
{
    const double k = nhgen_round_(x * 0.63661977236758134308);
    const double r = nhgen_reduce_(x, k);
    const double n = k - 4.0 * nhgen_round_(0.25 * k);
    return nhgen_kcos_(r) * (1.0 - fabs(n)) - nhgen_ksin_(r) * (n * (2.0 - fabs(n)));
}
#endif

/* ---------------------------------------------------------------------------------------
 * mass_matrix: mass matrix M(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    /* Intermediate terms (185) */
    const double _tmp0 = m_wrist_3_link + 21403.0/500.0;
    const double _tmp1 = nhgen_sin(yaw);
    const double _tmp2 = nhgen_sin(shoulder_pan);
    const double _tmp3 = nhgen_cos(yaw);
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp5 = (1329671.0/1000000.0)*_tmp4;
    const double _tmp6 = (2183.0/20000.0)*_tmp3;
    const double _tmp7 = _tmp4*m_wrist_3_link;
    const double _tmp8 = (870613.0/200000.0)*_tmp3;
    const double _tmp9 = nhgen_cos(shoulder_lift);
    const double _tmp10 = _tmp2*_tmp9;
    const double _tmp11 = _tmp4*_tmp9;
    const double _tmp12 = (870613.0/200000.0)*_tmp1;
    const double _tmp13 = (17.0/40.0)*_tmp3;
    const double _tmp14 = _tmp2*m_wrist_3_link;
    const double _tmp15 = _tmp14*_tmp9;
    const double _tmp16 = _tmp11*m_wrist_3_link;
    const double _tmp17 = (17.0/40.0)*_tmp1;
    const double _tmp18 = nhgen_sin(elbow);
    const double _tmp19 = nhgen_sin(shoulder_lift);
    const double _tmp20 = (3050111.0/2000000.0)*_tmp3;
    const double _tmp21 = nhgen_cos(elbow);
    const double _tmp22 = _tmp10*_tmp21;
    const double _tmp23 = (3050111.0/2000000.0)*_tmp1;
    const double _tmp24 = (1569.0/4000.0)*_tmp3;
    const double _tmp25 = _tmp15*_tmp21;
    const double _tmp26 = _tmp21*m_wrist_3_link;
    const double _tmp27 = _tmp11*_tmp26;
    const double _tmp28 = (1569.0/4000.0)*_tmp1;
    const double _tmp29 = (1893.0/20000.0)*_tmp3;
    const double _tmp30 = _tmp19*_tmp2;
    const double _tmp31 = nhgen_sin(wrist_1);
    const double _tmp32 = _tmp31*m_wrist_3_link;
    const double _tmp33 = _tmp18*_tmp30*_tmp32;
    const double _tmp34 = _tmp19*_tmp4;
    const double _tmp35 = _tmp18*_tmp34;
    const double _tmp36 = (1893.0/20000.0)*_tmp1;
    const double _tmp37 = nhgen_cos(wrist_1);
    const double _tmp38 = -1569.0/4000.0*_tmp1*_tmp18*_tmp19*_tmp4*m_wrist_3_link - 3050111.0/2000000.0*_tmp1*_tmp18*_tmp19*_tmp4 - 1893.0/20000.0*_tmp1*_tmp18*_tmp37*_tmp4*_tmp9*m_wrist_3_link - 1893.0/20000.0*_tmp1*_tmp19*_tmp21*_tmp37*_tmp4*m_wrist_3_link - 2183.0/20000.0*_tmp1*_tmp2*m_wrist_3_link - 1329671.0/1000000.0*_tmp1*_tmp2 - 1893.0/20000.0*_tmp1*_tmp21*_tmp31*_tmp4*_tmp9*m_wrist_3_link + _tmp10*_tmp8 + _tmp11*_tmp12 + _tmp11*_tmp21*_tmp23 + _tmp13*_tmp15 + _tmp16*_tmp17 - 1569.0/4000.0*_tmp18*_tmp19*_tmp2*_tmp3*m_wrist_3_link - 3050111.0/2000000.0*_tmp18*_tmp19*_tmp2*_tmp3 - 1893.0/20000.0*_tmp18*_tmp2*_tmp3*_tmp37*_tmp9*m_wrist_3_link - 1893.0/20000.0*_tmp19*_tmp2*_tmp21*_tmp3*_tmp37*m_wrist_3_link - 1893.0/20000.0*_tmp2*_tmp21*_tmp3*_tmp31*_tmp9*m_wrist_3_link + _tmp20*_tmp22 + _tmp24*_tmp25 + _tmp27*_tmp28 + _tmp29*_tmp33 + _tmp3*_tmp5 + _tmp32*_tmp35*_tmp36 + _tmp6*_tmp7;
    const double _tmp39 = -3.0/20.0*_tmp1*m_wrist_3_link - 21209.0/10000.0*_tmp1 - _tmp38;
    const double _tmp40 = -_tmp38;
    const double _tmp41 = _tmp19*m_wrist_3_link;
    const double _tmp42 = _tmp4*_tmp41;
    const double _tmp43 = _tmp19*_tmp21;
    const double _tmp44 = _tmp4*_tmp43;
    const double _tmp45 = _tmp26*_tmp34;
    const double _tmp46 = _tmp14*_tmp19;
    const double _tmp47 = _tmp18*_tmp37;
    const double _tmp48 = _tmp46*_tmp47;
    const double _tmp49 = _tmp18*_tmp9;
    const double _tmp50 = _tmp2*_tmp49;
    const double _tmp51 = _tmp32*_tmp50;
    const double _tmp52 = _tmp21*_tmp32;
    const double _tmp53 = _tmp30*_tmp52;
    const double _tmp54 = (1569.0/4000.0)*_tmp1*_tmp18*_tmp2*_tmp9*m_wrist_3_link + (3050111.0/2000000.0)*_tmp1*_tmp18*_tmp2*_tmp9 + (1569.0/4000.0)*_tmp1*_tmp19*_tmp2*_tmp21*m_wrist_3_link + (3050111.0/2000000.0)*_tmp1*_tmp19*_tmp2*_tmp21 + (17.0/40.0)*_tmp1*_tmp19*_tmp2*m_wrist_3_link + (870613.0/200000.0)*_tmp1*_tmp19*_tmp2 + (1893.0/20000.0)*_tmp1*_tmp2*_tmp21*_tmp37*_tmp9*m_wrist_3_link - _tmp11*_tmp18*_tmp20 - _tmp13*_tmp42 - _tmp16*_tmp18*_tmp24 + (1893.0/20000.0)*_tmp18*_tmp19*_tmp3*_tmp37*_tmp4*m_wrist_3_link + (1893.0/20000.0)*_tmp18*_tmp3*_tmp31*_tmp4*_tmp9*m_wrist_3_link + (1893.0/20000.0)*_tmp19*_tmp21*_tmp3*_tmp31*_tmp4*m_wrist_3_link - _tmp20*_tmp44 - _tmp24*_tmp45 - _tmp27*_tmp29*_tmp37 - _tmp34*_tmp8 - _tmp36*_tmp48 - _tmp36*_tmp51 - _tmp36*_tmp53;
    const double _tmp55 = shoulder_pan + yaw;
    const double _tmp56 = nhgen_cos(_tmp55);
    const double _tmp57 = elbow + shoulder_lift;
    const double _tmp58 = nhgen_sin(_tmp57);
    const double _tmp59 = _tmp57 + wrist_1;
    const double _tmp60 = nhgen_cos(_tmp59);
    const double _tmp61 = _tmp60*m_wrist_3_link;
    const double _tmp62 = (1569.0/4000.0)*_tmp58*m_wrist_3_link + (3050111.0/2000000.0)*_tmp58 + (1893.0/20000.0)*_tmp61;
    const double _tmp63 = -_tmp56*_tmp62;
    const double _tmp64 = (1893.0/20000.0)*_tmp61;
    const double _tmp65 = -_tmp56*_tmp64;
    const double _tmp66 = _tmp18*_tmp42;
    const double _tmp67 = _tmp37*m_wrist_3_link;
    const double _tmp68 = _tmp18*_tmp67;
    const double _tmp69 = _tmp37*_tmp45;
    const double _tmp70 = -1569.0/4000.0*_tmp1*_tmp18*_tmp19*_tmp2*m_wrist_3_link - 3050111.0/2000000.0*_tmp1*_tmp18*_tmp19*_tmp2 - 1893.0/20000.0*_tmp1*_tmp18*_tmp2*_tmp37*_tmp9*m_wrist_3_link - 1893.0/20000.0*_tmp1*_tmp19*_tmp2*_tmp21*_tmp37*m_wrist_3_link - 1893.0/20000.0*_tmp1*_tmp2*_tmp21*_tmp31*_tmp9*m_wrist_3_link + _tmp1*_tmp5 + (2183.0/20000.0)*_tmp1*_tmp7 + _tmp10*_tmp12 + _tmp11*_tmp29*_tmp52 + _tmp11*_tmp29*_tmp68 + _tmp14*_tmp6 + _tmp15*_tmp17 - 1893.0/20000.0*_tmp18*_tmp19*_tmp3*_tmp31*_tmp4*m_wrist_3_link + (1329671.0/1000000.0)*_tmp2*_tmp3 + _tmp20*_tmp35 - 1569.0/4000.0*_tmp21*_tmp3*_tmp4*_tmp9*m_wrist_3_link - 3050111.0/2000000.0*_tmp21*_tmp3*_tmp4*_tmp9 + _tmp22*_tmp23 + _tmp24*_tmp66 + _tmp25*_tmp28 + _tmp29*_tmp69 - 17.0/40.0*_tmp3*_tmp4*_tmp9*m_wrist_3_link - 870613.0/200000.0*_tmp3*_tmp4*_tmp9 + _tmp33*_tmp36;
    const double _tmp71 = (3.0/20.0)*_tmp3*m_wrist_3_link + (21209.0/10000.0)*_tmp3 - _tmp70;
    const double _tmp72 = -_tmp70;
    const double _tmp73 = _tmp21*_tmp30;
    const double _tmp74 = _tmp14*_tmp24;
    const double _tmp75 = _tmp25*_tmp37;
    const double _tmp76 = (1893.0/20000.0)*_tmp1*_tmp18*_tmp19*_tmp37*_tmp4*m_wrist_3_link + (1893.0/20000.0)*_tmp1*_tmp18*_tmp31*_tmp4*_tmp9*m_wrist_3_link + (1893.0/20000.0)*_tmp1*_tmp19*_tmp21*_tmp31*_tmp4*m_wrist_3_link - _tmp11*_tmp18*_tmp23 - _tmp12*_tmp34 - _tmp13*_tmp46 - _tmp16*_tmp18*_tmp28 - _tmp17*_tmp42 + (1893.0/20000.0)*_tmp18*_tmp19*_tmp2*_tmp3*_tmp37*m_wrist_3_link + (1893.0/20000.0)*_tmp18*_tmp2*_tmp3*_tmp31*_tmp9*m_wrist_3_link + (1893.0/20000.0)*_tmp19*_tmp2*_tmp21*_tmp3*_tmp31*m_wrist_3_link - _tmp20*_tmp50 - _tmp20*_tmp73 - _tmp23*_tmp44 - _tmp27*_tmp36*_tmp37 - _tmp28*_tmp45 - _tmp29*_tmp75 - _tmp30*_tmp8 - _tmp43*_tmp74 - _tmp49*_tmp74;
    const double _tmp77 = nhgen_sin(_tmp55);
    const double _tmp78 = -_tmp62*_tmp77;
    const double _tmp79 = -_tmp64*_tmp77;
    const double _tmp80 = (5679.0/200000.0)*_tmp11;
    const double _tmp81 = nhgen_sin(wrist_3);
    const double _tmp82 = (_tmp81*_tmp81);
    const double _tmp83 = (83427634273.0/5000000000000.0)*_tmp82;
    const double _tmp84 = (_tmp19*_tmp19);
    const double _tmp85 = (_tmp31*_tmp31);
    const double _tmp86 = (_tmp18*_tmp18);
    const double _tmp87 = _tmp86*m_wrist_3_link;
    const double _tmp88 = (2970117.0/40000000.0)*_tmp32;
    const double _tmp89 = _tmp84*m_wrist_3_link;
    const double _tmp90 = (51851887.0/40000000.0)*_tmp21;
    const double _tmp91 = _tmp21*_tmp89;
    const double _tmp92 = (32181.0/400000.0)*_tmp52;
    const double _tmp93 = (32181.0/400000.0)*_tmp68;
    const double _tmp94 = (3583449.0/200000000.0)*_tmp85;
    const double _tmp95 = _tmp19*_tmp49;
    const double _tmp96 = _tmp84*_tmp86;
    const double _tmp97 = (83427634273.0/1250000000000.0)*_tmp82;
    const double _tmp98 = _tmp85*_tmp97;
    const double _tmp99 = nhgen_sin(wrist_2);
    const double _tmp100 = (_tmp99*_tmp99);
    const double _tmp101 = _tmp100*_tmp83;
    const double _tmp102 = _tmp85*_tmp96;
    const double _tmp103 = _tmp37*_tmp41;
    const double _tmp104 = _tmp21*_tmp31;
    const double _tmp105 = _tmp104*_tmp47;
    const double _tmp106 = _tmp37*_tmp9;
    const double _tmp107 = _tmp19*_tmp31;
    const double _tmp108 = _tmp106*_tmp107;
    const double _tmp109 = _tmp43*_tmp49;
    const double _tmp110 = _tmp19*_tmp26;
    const double _tmp111 = _tmp26*_tmp95;
    const double _tmp112 = nhgen_cos(wrist_3);
    const double _tmp113 = (83427634273.0/2500000000000.0)*_tmp112;
    const double _tmp114 = nhgen_cos(wrist_2);
    const double _tmp115 = _tmp114*_tmp18;
    const double _tmp116 = _tmp21*_tmp81;
    const double _tmp117 = _tmp115*_tmp116;
    const double _tmp118 = _tmp114*_tmp9;
    const double _tmp119 = _tmp19*_tmp81;
    const double _tmp120 = _tmp118*_tmp119;
    const double _tmp121 = _tmp112*_tmp37;
    const double _tmp122 = _tmp31*_tmp81;
    const double _tmp123 = _tmp114*_tmp122;
    const double _tmp124 = _tmp121*_tmp123;
    const double _tmp125 = (83427634273.0/625000000000.0)*_tmp82;
    const double _tmp126 = (83427634273.0/2500000000000.0)*_tmp100*_tmp82;
    const double _tmp127 = (83427634273.0/625000000000.0)*_tmp85;
    const double _tmp128 = _tmp100*_tmp102*_tmp97 - 83427634273.0/1250000000000.0*_tmp100*_tmp18*_tmp19*_tmp21*_tmp82*_tmp85*_tmp9 - 83427634273.0/1250000000000.0*_tmp100*_tmp18*_tmp21*_tmp31*_tmp37*_tmp82*_tmp84 - 83427634273.0/1250000000000.0*_tmp100*_tmp19*_tmp31*_tmp37*_tmp82*_tmp86*_tmp9 - 83427634273.0/2500000000000.0*_tmp100*_tmp82*_tmp84*_tmp85 - 83427634273.0/2500000000000.0*_tmp100*_tmp82*_tmp84*_tmp86 - 83427634273.0/2500000000000.0*_tmp100*_tmp82*_tmp85*_tmp86 + _tmp101*_tmp84 + _tmp101*_tmp85 + _tmp101*_tmp86 + (1165900078963.0/1250000000000.0)*_tmp102 + (2970117.0/40000000.0)*_tmp103*_tmp9 + _tmp105*_tmp125*_tmp84 + _tmp105*_tmp126 + (1165900078963.0/2500000000000.0)*_tmp105 + (32181.0/400000.0)*_tmp106*_tmp110 + (3583449.0/100000000.0)*_tmp106*_tmp19*_tmp32*_tmp86 + _tmp108*_tmp125*_tmp86 + _tmp108*_tmp126 + (1165900078963.0/2500000000000.0)*_tmp108 + _tmp109*_tmp125*_tmp85 + _tmp109*_tmp126 + (1989566654309.0/1250000000000.0)*_tmp109 + (3583449.0/100000000.0)*_tmp111*_tmp85 + (452817.0/1562500.0)*_tmp111 - 83427634273.0/625000000000.0*_tmp112*_tmp114*_tmp18*_tmp19*_tmp21*_tmp31*_tmp37*_tmp81*_tmp9 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp18*_tmp21*_tmp81*_tmp84 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp18*_tmp21*_tmp81*_tmp85 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp19*_tmp81*_tmp85*_tmp9 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp19*_tmp81*_tmp86*_tmp9 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp31*_tmp37*_tmp81*_tmp84 - 83427634273.0/1250000000000.0*_tmp112*_tmp114*_tmp31*_tmp37*_tmp81*_tmp86 + _tmp112*_tmp117*_tmp127*_tmp84 + _tmp112*_tmp120*_tmp127*_tmp86 + _tmp113*_tmp117 + _tmp113*_tmp120 + (83427634273.0/625000000000.0)*_tmp124*_tmp96 + (83427634273.0/2500000000000.0)*_tmp124 - 2970117.0/20000000.0*_tmp18*_tmp19*_tmp21*_tmp31*_tmp9*m_wrist_3_link - 83427634273.0/1250000000000.0*_tmp18*_tmp19*_tmp21*_tmp82*_tmp9 - 1165900078963.0/1250000000000.0*_tmp18*_tmp19*_tmp21*_tmp85*_tmp9 - 32181.0/400000.0*_tmp18*_tmp19*_tmp31*_tmp9*m_wrist_3_link - 83427634273.0/1250000000000.0*_tmp18*_tmp21*_tmp31*_tmp37*_tmp82 - 1165900078963.0/1250000000000.0*_tmp18*_tmp21*_tmp31*_tmp37*_tmp84 - 3583449.0/200000000.0*_tmp18*_tmp21*_tmp31*_tmp37*m_wrist_3_link - 2970117.0/20000000.0*_tmp18*_tmp21*_tmp37*_tmp84*m_wrist_3_link - 32181.0/400000.0*_tmp18*_tmp37*_tmp84*m_wrist_3_link - 83427634273.0/1250000000000.0*_tmp19*_tmp31*_tmp37*_tmp82*_tmp9 - 1165900078963.0/1250000000000.0*_tmp19*_tmp31*_tmp37*_tmp86*_tmp9 - 3583449.0/200000000.0*_tmp19*_tmp31*_tmp37*_tmp9*m_wrist_3_link - 2970117.0/20000000.0*_tmp19*_tmp37*_tmp86*_tmp9*m_wrist_3_link - 32181.0/400000.0*_tmp21*_tmp31*_tmp84*m_wrist_3_link - 26673.0/80000.0*_tmp21*m_wrist_3_link - 51851887.0/40000000.0*_tmp21 + (2970117.0/40000000.0)*_tmp26*_tmp47 + (3583449.0/100000000.0)*_tmp31*_tmp47*_tmp91 - 2970117.0/40000000.0*_tmp31*_tmp84*m_wrist_3_link + (2970117.0/20000000.0)*_tmp31*_tmp86*_tmp89 - 2970117.0/40000000.0*_tmp31*_tmp86*m_wrist_3_link + (26673.0/80000.0)*_tmp41*_tmp49 - 83427634273.0/625000000000.0*_tmp82*_tmp84*_tmp85*_tmp86 - 83427634273.0/2500000000000.0*_tmp82*_tmp84 - 83427634273.0/2500000000000.0*_tmp82*_tmp85 - 83427634273.0/2500000000000.0*_tmp82*_tmp86 + _tmp83 - 3583449.0/100000000.0*_tmp84*_tmp85*_tmp86*m_wrist_3_link - 1165900078963.0/2500000000000.0*_tmp84*_tmp85 - 452817.0/1562500.0*_tmp84*_tmp86*m_wrist_3_link - 1989566654309.0/1250000000000.0*_tmp84*_tmp86 + _tmp84*_tmp90 + _tmp84*_tmp98 + (786533363323.0/312500000000.0)*_tmp84 - 1165900078963.0/2500000000000.0*_tmp85*_tmp86 - 3583449.0/400000000.0*_tmp85*m_wrist_3_link + (1165900078963.0/5000000000000.0)*_tmp85 + _tmp86*_tmp98 + (1989566654309.0/2500000000000.0)*_tmp86 + _tmp87*_tmp94 + (452817.0/3125000.0)*_tmp87 + _tmp88 + _tmp89*_tmp94 + (8138161.0/25000000.0)*_tmp89 + (26673.0/80000.0)*_tmp91 + _tmp92 + _tmp93 + (51851887.0/40000000.0)*_tmp95 + _tmp96*_tmp97;
    const double _tmp129 = (5679.0/400000.0)*_tmp11;
    const double _tmp130 = _tmp128 - 69279757.0/200000000.0*m_wrist_3_link - 1476289985413.0/500000000000.0;
    const double _tmp131 = -_tmp129*_tmp52 - _tmp129*_tmp68 - _tmp130 - 6549.0/400000.0*_tmp14 + (5679.0/400000.0)*_tmp18*_tmp19*_tmp31*_tmp4*m_wrist_3_link - 3989013.0/20000000.0*_tmp2 + (4707.0/80000.0)*_tmp21*_tmp4*_tmp9*m_wrist_3_link + (9150333.0/40000000.0)*_tmp21*_tmp4*_tmp9 - 9150333.0/40000000.0*_tmp35 + (51.0/800.0)*_tmp4*_tmp9*m_wrist_3_link + (2611839.0/4000000.0)*_tmp4*_tmp9 - 4707.0/80000.0*_tmp66 - 5679.0/400000.0*_tmp69;
    const double _tmp132 = (4707.0/80000.0)*_tmp14;
    const double _tmp133 = (4132419.0/400000000.0)*_tmp32;
    const double _tmp134 = (83427634273.0/5000000000000.0)*_tmp99;
    const double _tmp135 = _tmp121*_tmp134;
    const double _tmp136 = _tmp112*_tmp122;
    const double _tmp137 = _tmp134*_tmp136;
    const double _tmp138 = _tmp83*_tmp99;
    const double _tmp139 = _tmp114*_tmp37;
    const double _tmp140 = _tmp138*_tmp139;
    const double _tmp141 = -4132419.0/400000000.0*_tmp103*_tmp18 + _tmp104*_tmp118*_tmp138 + (4132419.0/400000000.0)*_tmp106*_tmp26 - _tmp107*_tmp115*_tmp138 + (3425127.0/80000000.0)*_tmp110 - _tmp116*_tmp135*_tmp9 + _tmp119*_tmp135*_tmp18 - _tmp132*_tmp43 - _tmp132*_tmp49 - _tmp133*_tmp43 - _tmp133*_tmp49 + _tmp137*_tmp43 + _tmp137*_tmp49 + _tmp140*_tmp43 + _tmp140*_tmp49 + (2763914083.0/40000000000.0)*_tmp43 + (5679.0/400000.0)*_tmp48 + (3425127.0/80000000.0)*_tmp49*m_wrist_3_link + (2763914083.0/40000000000.0)*_tmp49 - 9150333.0/40000000.0*_tmp50 + (5679.0/400000.0)*_tmp51 + (5679.0/400000.0)*_tmp53 - 9150333.0/40000000.0*_tmp73 - 5679.0/400000.0*_tmp75;
    const double _tmp142 = _tmp141 + (1599131051.0/4000000000.0)*_tmp19 - 2611839.0/4000000.0*_tmp30 + (37111.0/800000.0)*_tmp41 - 51.0/800.0*_tmp46;
    const double _tmp143 = 70987500000*_tmp32;
    const double _tmp144 = 51655237500*_tmp32;
    const double _tmp145 = 83427634273*_tmp99;
    const double _tmp146 = _tmp145*_tmp82;
    const double _tmp147 = _tmp139*_tmp146;
    const double _tmp148 = _tmp136*_tmp145;
    const double _tmp149 = -_tmp144 + _tmp147 + _tmp148;
    const double _tmp150 = 70987500000*_tmp37;
    const double _tmp151 = 51655237500*_tmp67;
    const double _tmp152 = _tmp145*_tmp81;
    const double _tmp153 = _tmp152*(-_tmp121 + _tmp123);
    const double _tmp154 = _tmp151*_tmp9 + _tmp153*_tmp9;
    const double _tmp155 = (1.0/5000000000000.0)*_tmp21;
    const double _tmp156 = _tmp114*_tmp146;
    const double _tmp157 = -51655237500*_tmp103 + _tmp106*_tmp156 - _tmp107*_tmp156 + _tmp121*_tmp152*_tmp19 - _tmp144*_tmp9 + _tmp148*_tmp9;
    const double _tmp158 = (1.0/5000000000000.0)*_tmp18;
    const double _tmp159 = _tmp155*(-_tmp15*_tmp150 + _tmp154 + _tmp19*(_tmp143*_tmp2 + _tmp149)) + _tmp158*(_tmp10*_tmp143 + _tmp150*_tmp46 + _tmp157);
    const double _tmp160 = 2*wrist_3;
    const double _tmp161 = nhgen_sin(_tmp160);
    const double _tmp162 = nhgen_sin(_tmp59);
    const double _tmp163 = nhgen_cos(_tmp160);
    const double _tmp164 = (1.0/10000000000000.0)*_tmp60;
    const double _tmp165 = (83427634273.0/10000000000000.0)*_tmp114*_tmp161*_tmp162 - _tmp164*(83427634273*_tmp163 + 2448992365727);
    const double _tmp166 = -85682365727.0/5000000000000.0*_tmp162*_tmp99;
    const double _tmp167 = 214070437500*m_wrist_3_link;
    const double _tmp168 = _tmp158*(_tmp157 + _tmp167*_tmp9 + 345489260375*_tmp9);
    const double _tmp169 = _tmp155*_tmp9*(_tmp151 + _tmp153) + _tmp168 + (1.0/5000000000000.0)*_tmp19*(-_tmp144*_tmp21 + _tmp147*_tmp21 + _tmp148*_tmp21 + _tmp167*_tmp21 + 345489260375*_tmp21 + 231943750000*m_wrist_3_link + 1998913813750);
    const double _tmp170 = _tmp155*(_tmp154 + _tmp19*(_tmp149 + _tmp167 + 345489260375)) + _tmp168;
    const double _tmp171 = (83427634273.0/20000000000000.0)*_tmp162*nhgen_sin(2*wrist_2);
    const double _tmp172 = _tmp161*_tmp99;
    const double _tmp173 = -_tmp163*_tmp171 + _tmp164*(-83427634273*_tmp172 + 103310475000*m_wrist_3_link) + _tmp171;
    const double _tmp174 = _tmp101 - _tmp88;
    const double _tmp175 = (32181.0/800000.0)*_tmp52;
    const double _tmp176 = (32181.0/800000.0)*_tmp68;
    const double _tmp177 = _tmp174 + (32563737.0/200000000.0)*m_wrist_3_link + 1007779537673.0/1250000000000.0;
    const double _tmp178 = -_tmp175 - _tmp176 + _tmp177 + (51851887.0/80000000.0)*_tmp21 + (26673.0/160000.0)*_tmp26;
    const double _tmp179 = (2970117.0/80000000.0)*_tmp32;
    const double _tmp180 = (83427634273.0/5000000000000.0)*_tmp100*_tmp82 - _tmp175 - _tmp176 - _tmp179 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp181 = (83427634273.0/10000000000000.0)*_tmp172;
    const double _tmp182 = (85682365727.0/5000000000000.0)*_tmp114;
    const double _tmp183 = _tmp101 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp184 = -_tmp179 + _tmp183;
    /* Outputs */
    double _blk_out[121] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp39;
    _blk_out[5] = _tmp40;
    _blk_out[6] = _tmp54;
    _blk_out[7] = _tmp63;
    _blk_out[8] = _tmp65;
    _blk_out[12] = _tmp0;
    _blk_out[13] = _tmp71;
    _blk_out[16] = _tmp72;
    _blk_out[17] = _tmp76;
    _blk_out[18] = _tmp78;
    _blk_out[19] = _tmp79;
    _blk_out[22] = _tmp39;
    _blk_out[23] = _tmp71;
    _blk_out[24] = -_tmp128 - 6549.0/200000.0*_tmp14 + (5679.0/200000.0)*_tmp18*_tmp19*_tmp31*_tmp4*m_wrist_3_link - 3989013.0/10000000.0*_tmp2 + (4707.0/40000.0)*_tmp21*_tmp4*_tmp9*m_wrist_3_link + (9150333.0/20000000.0)*_tmp21*_tmp4*_tmp9 - 9150333.0/20000000.0*_tmp35 + (51.0/400.0)*_tmp4*_tmp9*m_wrist_3_link + (2611839.0/2000000.0)*_tmp4*_tmp9 - _tmp52*_tmp80 - 4707.0/40000.0*_tmp66 - _tmp68*_tmp80 - 5679.0/200000.0*_tmp69 + (73779757.0/200000000.0)*m_wrist_3_link + 222782415207983.0/50000000000000.0;
    _blk_out[27] = _tmp131;
    _blk_out[28] = _tmp142;
    _blk_out[29] = _tmp141;
    _blk_out[30] = _tmp159;
    _blk_out[31] = _tmp165;
    _blk_out[32] = _tmp166;
    _blk_out[36] = 1.0/200.0;
    _blk_out[48] = 1.0/200.0;
    _blk_out[55] = _tmp40;
    _blk_out[56] = _tmp72;
    _blk_out[57] = _tmp131;
    _blk_out[60] = -_tmp130;
    _blk_out[61] = _tmp169;
    _blk_out[62] = _tmp170;
    _blk_out[63] = _tmp173;
    _blk_out[64] = _tmp165;
    _blk_out[65] = _tmp166;
    _blk_out[66] = _tmp54;
    _blk_out[67] = _tmp76;
    _blk_out[68] = _tmp142;
    _blk_out[71] = _tmp169;
    _blk_out[72] = _tmp174 + (26673.0/80000.0)*_tmp26 + _tmp90 - _tmp92 - _tmp93 + (68688737.0/200000000.0)*m_wrist_3_link + 6356027827621.0/2500000000000.0;
    _blk_out[73] = _tmp178;
    _blk_out[74] = _tmp180;
    _blk_out[75] = _tmp181;
    _blk_out[76] = _tmp182;
    _blk_out[77] = _tmp63;
    _blk_out[78] = _tmp78;
    _blk_out[79] = _tmp141;
    _blk_out[82] = _tmp170;
    _blk_out[83] = _tmp178;
    _blk_out[84] = _tmp177;
    _blk_out[85] = _tmp184;
    _blk_out[86] = _tmp181;
    _blk_out[87] = _tmp182;
    _blk_out[88] = _tmp65;
    _blk_out[89] = _tmp79;
    _blk_out[90] = _tmp159;
    _blk_out[93] = _tmp173;
    _blk_out[94] = _tmp180;
    _blk_out[95] = _tmp184;
    _blk_out[96] = _tmp183;
    _blk_out[97] = _tmp181;
    _blk_out[98] = _tmp182;
    _blk_out[101] = _tmp165;
    _blk_out[104] = _tmp165;
    _blk_out[105] = _tmp181;
    _blk_out[106] = _tmp181;
    _blk_out[107] = _tmp181;
    _blk_out[108] = (83427634273.0/5000000000000.0)*(_tmp112*_tmp112) + 1182782365727.0/5000000000000.0;
    _blk_out[112] = _tmp166;
    _blk_out[115] = _tmp166;
    _blk_out[116] = _tmp182;
    _blk_out[117] = _tmp182;
    _blk_out[118] = _tmp182;
    _blk_out[120] = 85682365727.0/5000000000000.0;
    /* Total ops: 1309 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
    _out[19 * _ld] = _blk_out[19];
    _out[20 * _ld] = _blk_out[20];
    _out[21 * _ld] = _blk_out[21];
    _out[22 * _ld] = _blk_out[22];
    _out[23 * _ld] = _blk_out[23];
    _out[24 * _ld] = _blk_out[24];
    _out[25 * _ld] = _blk_out[25];
    _out[26 * _ld] = _blk_out[26];
    _out[27 * _ld] = _blk_out[27];
    _out[28 * _ld] = _blk_out[28];
    _out[29 * _ld] = _blk_out[29];
    _out[30 * _ld] = _blk_out[30];
    _out[31 * _ld] = _blk_out[31];
    _out[32 * _ld] = _blk_out[32];
    _out[33 * _ld] = _blk_out[33];
    _out[34 * _ld] = _blk_out[34];
    _out[35 * _ld] = _blk_out[35];
    _out[36 * _ld] = _blk_out[36];
    _out[37 * _ld] = _blk_out[37];
    _out[38 * _ld] = _blk_out[38];
    _out[39 * _ld] = _blk_out[39];
    _out[40 * _ld] = _blk_out[40];
    _out[41 * _ld] = _blk_out[41];
    _out[42 * _ld] = _blk_out[42];
    _out[43 * _ld] = _blk_out[43];
    _out[44 * _ld] = _blk_out[44];
    _out[45 * _ld] = _blk_out[45];
    _out[46 * _ld] = _blk_out[46];
    _out[47 * _ld] = _blk_out[47];
    _out[48 * _ld] = _blk_out[48];
    _out[49 * _ld] = _blk_out[49];
    _out[50 * _ld] = _blk_out[50];
    _out[51 * _ld] = _blk_out[51];
    _out[52 * _ld] = _blk_out[52];
    _out[53 * _ld] = _blk_out[53];
    _out[54 * _ld] = _blk_out[54];
    _out[55 * _ld] = _blk_out[55];
    _out[56 * _ld] = _blk_out[56];
    _out[57 * _ld] = _blk_out[57];
    _out[58 * _ld] = _blk_out[58];
    _out[59 * _ld] = _blk_out[59];
    _out[60 * _ld] = _blk_out[60];
    _out[61 * _ld] = _blk_out[61];
    _out[62 * _ld] = _blk_out[62];
    _out[63 * _ld] = _blk_out[63];
    _out[64 * _ld] = _blk_out[64];
    _out[65 * _ld] = _blk_out[65];
    _out[66 * _ld] = _blk_out[66];
    _out[67 * _ld] = _blk_out[67];
    _out[68 * _ld] = _blk_out[68];
    _out[69 * _ld] = _blk_out[69];
    _out[70 * _ld] = _blk_out[70];
    _out[71 * _ld] = _blk_out[71];
    _out[72 * _ld] = _blk_out[72];
    _out[73 * _ld] = _blk_out[73];
    _out[74 * _ld] = _blk_out[74];
    _out[75 * _ld] = _blk_out[75];
    _out[76 * _ld] = _blk_out[76];
    _out[77 * _ld] = _blk_out[77];
    _out[78 * _ld] = _blk_out[78];
    _out[79 * _ld] = _blk_out[79];
    _out[80 * _ld] = _blk_out[80];
    _out[81 * _ld] = _blk_out[81];
    _out[82 * _ld] = _blk_out[82];
    _out[83 * _ld] = _blk_out[83];
    _out[84 * _ld] = _blk_out[84];
    _out[85 * _ld] = _blk_out[85];
    _out[86 * _ld] = _blk_out[86];
    _out[87 * _ld] = _blk_out[87];
    _out[88 * _ld] = _blk_out[88];
    _out[89 * _ld] = _blk_out[89];
    _out[90 * _ld] = _blk_out[90];
    _out[91 * _ld] = _blk_out[91];
    _out[92 * _ld] = _blk_out[92];
    _out[93 * _ld] = _blk_out[93];
    _out[94 * _ld] = _blk_out[94];
    _out[95 * _ld] = _blk_out[95];
    _out[96 * _ld] = _blk_out[96];
    _out[97 * _ld] = _blk_out[97];
    _out[98 * _ld] = _blk_out[98];
    _out[99 * _ld] = _blk_out[99];
    _out[100 * _ld] = _blk_out[100];
    _out[101 * _ld] = _blk_out[101];
    _out[102 * _ld] = _blk_out[102];
    _out[103 * _ld] = _blk_out[103];
    _out[104 * _ld] = _blk_out[104];
    _out[105 * _ld] = _blk_out[105];
    _out[106 * _ld] = _blk_out[106];
    _out[107 * _ld] = _blk_out[107];
    _out[108 * _ld] = _blk_out[108];
    _out[109 * _ld] = _blk_out[109];
    _out[110 * _ld] = _blk_out[110];
    _out[111 * _ld] = _blk_out[111];
    _out[112 * _ld] = _blk_out[112];
    _out[113 * _ld] = _blk_out[113];
    _out[114 * _ld] = _blk_out[114];
    _out[115 * _ld] = _blk_out[115];
    _out[116 * _ld] = _blk_out[116];
    _out[117 * _ld] = _blk_out[117];
    _out[118 * _ld] = _blk_out[118];
    _out[119 * _ld] = _blk_out[119];
    _out[120 * _ld] = _blk_out[120];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_mass_matrix(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_mass_matrix(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void mobile_ur5_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 11, out);
}

void mobile_ur5_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[121 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 121; ++j)
                out[(i0 + l) * 121 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {11, 11}, 121, 1309,
};

const nhgen_kernel_meta *mobile_ur5_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double yaw_dot = _qd[2 * _ld];
    const double shoulder_pan_dot = _qd[5 * _ld];
    const double shoulder_lift_dot = _qd[6 * _ld];
    const double elbow_dot = _qd[7 * _ld];
    const double wrist_1_dot = _qd[8 * _ld];
    const double wrist_2_dot = _qd[9 * _ld];
    const double wrist_3_dot = _qd[10 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    /* Intermediate terms (446) */
    const double _tmp0 = elbow_dot*wrist_1_dot;
    const double _tmp1 = _tmp0*m_wrist_3_link;
    const double _tmp2 = elbow + shoulder_lift;
    const double _tmp3 = _tmp2 + wrist_1;
    const double _tmp4 = nhgen_sin(_tmp3);
    const double _tmp5 = shoulder_pan + yaw;
    const double _tmp6 = nhgen_cos(_tmp5);
    const double _tmp7 = _tmp4*_tmp6;
    const double _tmp8 = (1893.0/10000.0)*_tmp7;
    const double _tmp9 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp10 = _tmp9*m_wrist_3_link;
    const double _tmp11 = nhgen_sin(_tmp5);
    const double _tmp12 = nhgen_cos(_tmp3);
    const double _tmp13 = (1893.0/10000.0)*_tmp12*m_wrist_3_link*wrist_1_dot;
    const double _tmp14 = _tmp11*_tmp13;
    const double _tmp15 = (wrist_1_dot*wrist_1_dot);
    const double _tmp16 = _tmp15*m_wrist_3_link;
    const double _tmp17 = (1893.0/20000.0)*_tmp16;
    const double _tmp18 = nhgen_cos(_tmp2);
    const double _tmp19 = 784500*m_wrist_3_link;
    const double _tmp20 = _tmp18*_tmp19 + 3050111*_tmp18 - 189300*_tmp4*m_wrist_3_link;
    const double _tmp21 = -_tmp20;
    const double _tmp22 = _tmp21*_tmp6;
    const double _tmp23 = elbow_dot*shoulder_lift_dot;
    const double _tmp24 = (1.0/1000000.0)*_tmp23;
    const double _tmp25 = (1.0/1000000.0)*shoulder_pan_dot;
    const double _tmp26 = nhgen_sin(_tmp2);
    const double _tmp27 = 189300*m_wrist_3_link;
    const double _tmp28 = elbow_dot*(_tmp12*_tmp27 + _tmp19*_tmp26 + 3050111*_tmp26);
    const double _tmp29 = _tmp11*_tmp28;
    const double _tmp30 = (1.0/1000000.0)*yaw_dot;
    const double _tmp31 = (elbow_dot*elbow_dot);
    const double _tmp32 = (1.0/2000000.0)*_tmp31;
    const double _tmp33 = nhgen_cos(yaw);
    const double _tmp34 = nhgen_sin(shoulder_lift);
    const double _tmp35 = nhgen_sin(shoulder_pan);
    const double _tmp36 = _tmp34*_tmp35;
    const double _tmp37 = nhgen_sin(yaw);
    const double _tmp38 = nhgen_cos(shoulder_pan);
    const double _tmp39 = _tmp34*_tmp38;
    const double _tmp40 = 8706130*_tmp39;
    const double _tmp41 = _tmp35*m_wrist_3_link;
    const double _tmp42 = 850000*m_wrist_3_link;
    const double _tmp43 = _tmp37*_tmp39;
    const double _tmp44 = nhgen_cos(shoulder_lift);
    const double _tmp45 = _tmp35*_tmp44;
    const double _tmp46 = nhgen_sin(elbow);
    const double _tmp47 = 3050111*_tmp46;
    const double _tmp48 = _tmp33*_tmp47;
    const double _tmp49 = _tmp38*_tmp44;
    const double _tmp50 = _tmp37*_tmp49;
    const double _tmp51 = nhgen_cos(elbow);
    const double _tmp52 = 3050111*_tmp51;
    const double _tmp53 = _tmp33*_tmp52;
    const double _tmp54 = _tmp19*_tmp46;
    const double _tmp55 = _tmp33*_tmp54;
    const double _tmp56 = _tmp19*_tmp51;
    const double _tmp57 = _tmp33*_tmp36;
    const double _tmp58 = nhgen_cos(wrist_1);
    const double _tmp59 = _tmp46*_tmp58;
    const double _tmp60 = _tmp27*_tmp59;
    const double _tmp61 = nhgen_sin(wrist_1);
    const double _tmp62 = _tmp46*_tmp61;
    const double _tmp63 = _tmp27*_tmp33;
    const double _tmp64 = _tmp44*_tmp61;
    const double _tmp65 = _tmp51*_tmp61;
    const double _tmp66 = _tmp27*_tmp65;
    const double _tmp67 = _tmp45*_tmp51;
    const double _tmp68 = _tmp58*_tmp63;
    const double _tmp69 = _tmp51*_tmp58;
    const double _tmp70 = _tmp27*_tmp69;
    const double _tmp71 = shoulder_lift_dot*(-_tmp27*_tmp37*_tmp38*_tmp46*_tmp64 + 850000*_tmp33*_tmp34*_tmp41 + 8706130*_tmp33*_tmp36 + _tmp36*_tmp53 + _tmp37*_tmp40 + _tmp42*_tmp43 + _tmp43*_tmp52 + _tmp43*_tmp56 - _tmp43*_tmp60 - _tmp43*_tmp66 + _tmp45*_tmp48 + _tmp45*_tmp55 - _tmp45*_tmp62*_tmp63 + _tmp47*_tmp50 + _tmp50*_tmp54 + _tmp50*_tmp70 + _tmp56*_tmp57 - _tmp57*_tmp60 - _tmp57*_tmp66 + _tmp67*_tmp68);
    const double _tmp72 = 8706130*_tmp44;
    const double _tmp73 = _tmp35*_tmp72;
    const double _tmp74 = _tmp38*_tmp72;
    const double _tmp75 = _tmp37*_tmp45;
    const double _tmp76 = _tmp44*m_wrist_3_link;
    const double _tmp77 = 850000*_tmp76;
    const double _tmp78 = _tmp38*_tmp77;
    const double _tmp79 = _tmp36*_tmp37;
    const double _tmp80 = _tmp33*_tmp49;
    const double _tmp81 = _tmp27*_tmp79;
    const double _tmp82 = _tmp27*_tmp75;
    const double _tmp83 = _tmp39*_tmp51;
    const double _tmp84 = _tmp51*_tmp64;
    const double _tmp85 = -_tmp33*_tmp74 - _tmp33*_tmp78 + _tmp37*_tmp73 + _tmp38*_tmp63*_tmp84 + _tmp39*_tmp48 + _tmp39*_tmp55 - _tmp39*_tmp62*_tmp63 + _tmp42*_tmp75 - _tmp47*_tmp79 + _tmp52*_tmp75 - _tmp52*_tmp80 - _tmp54*_tmp79 + _tmp56*_tmp75 - _tmp56*_tmp80 - _tmp59*_tmp82 + _tmp60*_tmp80 + _tmp62*_tmp81 - _tmp65*_tmp82 + _tmp68*_tmp83 - _tmp69*_tmp81;
    const double _tmp86 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp87 = (1.0/2000000.0)*_tmp86;
    const double _tmp88 = 2659342*_tmp38;
    const double _tmp89 = _tmp38*m_wrist_3_link;
    const double _tmp90 = 218300*_tmp33;
    const double _tmp91 = 2659342*_tmp33*_tmp35 + _tmp37*_tmp88 + 218300*_tmp37*_tmp89 + _tmp41*_tmp90 + _tmp85;
    const double _tmp92 = _tmp25*yaw_dot;
    const double _tmp93 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp94 = (1.0/2000000.0)*_tmp93;
    const double _tmp95 = 300000*m_wrist_3_link;
    const double _tmp96 = (yaw_dot*yaw_dot);
    const double _tmp97 = (1.0/2000000.0)*_tmp96;
    const double _tmp98 = _tmp11*_tmp4;
    const double _tmp99 = (1893.0/10000.0)*_tmp98;
    const double _tmp100 = _tmp13*_tmp6;
    const double _tmp101 = _tmp11*_tmp21;
    const double _tmp102 = _tmp28*_tmp6;
    const double _tmp103 = _tmp33*_tmp42;
    const double _tmp104 = _tmp19*_tmp33;
    const double _tmp105 = shoulder_lift_dot*(-_tmp103*_tmp39 - _tmp104*_tmp83 + 189300*_tmp33*_tmp34*_tmp38*_tmp46*_tmp58*m_wrist_3_link + 189300*_tmp33*_tmp34*_tmp38*_tmp51*_tmp61*m_wrist_3_link + 189300*_tmp33*_tmp38*_tmp44*_tmp46*_tmp61*m_wrist_3_link - _tmp33*_tmp40 + 784500*_tmp34*_tmp35*_tmp37*_tmp51*m_wrist_3_link + 3050111*_tmp34*_tmp35*_tmp37*_tmp51 + 850000*_tmp34*_tmp35*_tmp37*m_wrist_3_link + 8706130*_tmp34*_tmp35*_tmp37 + 784500*_tmp35*_tmp37*_tmp44*_tmp46*m_wrist_3_link + 3050111*_tmp35*_tmp37*_tmp44*_tmp46 + 189300*_tmp35*_tmp37*_tmp44*_tmp51*_tmp58*m_wrist_3_link - _tmp39*_tmp53 - _tmp47*_tmp80 - _tmp54*_tmp80 - _tmp59*_tmp81 - _tmp62*_tmp82 - _tmp65*_tmp81 - _tmp70*_tmp80);
    const double _tmp106 = _tmp27*_tmp62;
    const double _tmp107 = _tmp103*_tmp45 + _tmp104*_tmp67 + _tmp106*_tmp43 + _tmp106*_tmp57 - 784500*_tmp33*_tmp34*_tmp35*_tmp46*m_wrist_3_link - 3050111*_tmp33*_tmp34*_tmp35*_tmp46 - 189300*_tmp33*_tmp34*_tmp35*_tmp51*_tmp58*m_wrist_3_link - 189300*_tmp33*_tmp35*_tmp44*_tmp46*_tmp58*m_wrist_3_link - 189300*_tmp33*_tmp35*_tmp44*_tmp51*_tmp61*m_wrist_3_link + _tmp33*_tmp73 - 784500*_tmp34*_tmp37*_tmp38*_tmp46*m_wrist_3_link - 3050111*_tmp34*_tmp37*_tmp38*_tmp46 - 189300*_tmp34*_tmp37*_tmp38*_tmp51*_tmp58*m_wrist_3_link - 189300*_tmp37*_tmp38*_tmp44*_tmp46*_tmp58*m_wrist_3_link - 189300*_tmp37*_tmp38*_tmp44*_tmp51*_tmp61*m_wrist_3_link + _tmp37*_tmp74 + _tmp37*_tmp78 + _tmp45*_tmp53 + _tmp50*_tmp52 + _tmp50*_tmp56;
    const double _tmp108 = _tmp107 + _tmp33*_tmp88 - 218300*_tmp35*_tmp37*m_wrist_3_link - 2659342*_tmp35*_tmp37 + _tmp89*_tmp90;
    const double _tmp109 = -_tmp108;
    const double _tmp110 = 345489260375*_tmp34;
    const double _tmp111 = _tmp46*m_wrist_3_link;
    const double _tmp112 = 214070437500*_tmp34;
    const double _tmp113 = 1143791625000*_tmp51;
    const double _tmp114 = 51655237500*m_wrist_3_link;
    const double _tmp115 = _tmp114*_tmp58;
    const double _tmp116 = _tmp115*_tmp44;
    const double _tmp117 = 294187500000*m_wrist_3_link;
    const double _tmp118 = 70987500000*_tmp41;
    const double _tmp119 = _tmp34*_tmp61;
    const double _tmp120 = _tmp118*_tmp119;
    const double _tmp121 = nhgen_sin(wrist_2);
    const double _tmp122 = nhgen_sin(wrist_3);
    const double _tmp123 = nhgen_cos(wrist_3);
    const double _tmp124 = _tmp122*_tmp123;
    const double _tmp125 = 83427634273*_tmp124;
    const double _tmp126 = _tmp121*_tmp125;
    const double _tmp127 = _tmp119*_tmp126;
    const double _tmp128 = (_tmp122*_tmp122);
    const double _tmp129 = 83427634273*_tmp128;
    const double _tmp130 = nhgen_cos(wrist_2);
    const double _tmp131 = _tmp121*_tmp130;
    const double _tmp132 = _tmp129*_tmp131;
    const double _tmp133 = _tmp132*_tmp58;
    const double _tmp134 = _tmp133*_tmp34;
    const double _tmp135 = _tmp132*_tmp64;
    const double _tmp136 = _tmp110*_tmp46 + _tmp111*_tmp112 + _tmp113*_tmp45 + _tmp114*_tmp84 + _tmp115*_tmp34*_tmp51 + _tmp116*_tmp46 + _tmp117*_tmp67 + _tmp119*_tmp132*_tmp51 + _tmp120*_tmp46 - 83427634273*_tmp121*_tmp122*_tmp123*_tmp34*_tmp51*_tmp58 - 83427634273*_tmp121*_tmp122*_tmp123*_tmp44*_tmp46*_tmp58 - 83427634273*_tmp121*_tmp122*_tmp123*_tmp44*_tmp51*_tmp61 - 83427634273*_tmp121*_tmp128*_tmp130*_tmp44*_tmp51*_tmp58 + _tmp127*_tmp46 + _tmp134*_tmp46 + _tmp135*_tmp46 - 294187500000*_tmp34*_tmp35*_tmp46*m_wrist_3_link - 1143791625000*_tmp34*_tmp35*_tmp46 - 70987500000*_tmp34*_tmp35*_tmp51*_tmp58*m_wrist_3_link - 51655237500*_tmp34*_tmp46*_tmp61*m_wrist_3_link - 70987500000*_tmp35*_tmp44*_tmp46*_tmp58*m_wrist_3_link - 70987500000*_tmp35*_tmp44*_tmp51*_tmp61*m_wrist_3_link - 214070437500*_tmp44*_tmp51*m_wrist_3_link - 345489260375*_tmp44*_tmp51;
    const double _tmp137 = -_tmp136;
    const double _tmp138 = (1.0/5000000000000.0)*_tmp31;
    const double _tmp139 = 318750000000*m_wrist_3_link;
    const double _tmp140 = (1.0/5000000000000.0)*_tmp86;
    const double _tmp141 = _tmp133*_tmp44;
    const double _tmp142 = _tmp132*_tmp61;
    const double _tmp143 = _tmp116 - 83427634273*_tmp121*_tmp122*_tmp123*_tmp44*_tmp58 + _tmp127 + _tmp134 + _tmp135 - 51655237500*_tmp34*_tmp61*m_wrist_3_link;
    const double _tmp144 = _tmp46*(-_tmp120 - _tmp143 + 70987500000*_tmp35*_tmp44*_tmp58*m_wrist_3_link) + _tmp51*(_tmp141 + _tmp34*(-_tmp115 + _tmp118*_tmp58 + _tmp126*_tmp58 - _tmp142) + _tmp64*(-_tmp114 + _tmp118 + _tmp126));
    const double _tmp145 = 2*_tmp38*(109150*m_wrist_3_link + 1329671);
    const double _tmp146 = -_tmp145 + _tmp35*(-_tmp20 - _tmp72 - _tmp77);
    const double _tmp147 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp148 = _tmp147*shoulder_lift_dot;
    const double _tmp149 = (_tmp34*_tmp34);
    const double _tmp150 = 3240742937500*_tmp46;
    const double _tmp151 = _tmp149*_tmp150;
    const double _tmp152 = _tmp34*_tmp44;
    const double _tmp153 = 3979133308618*_tmp152;
    const double _tmp154 = 833531250000*_tmp111;
    const double _tmp155 = _tmp149*_tmp154;
    const double _tmp156 = _tmp34*_tmp76;
    const double _tmp157 = 724507200000*_tmp156;
    const double _tmp158 = _tmp152*_tmp51;
    const double _tmp159 = 3240742937500*_tmp158;
    const double _tmp160 = _tmp58*m_wrist_3_link;
    const double _tmp161 = _tmp160*_tmp51;
    const double _tmp162 = 201131250000*_tmp161;
    const double _tmp163 = _tmp149*_tmp162;
    const double _tmp164 = _tmp111*_tmp61;
    const double _tmp165 = 201131250000*_tmp164;
    const double _tmp166 = _tmp149*_tmp165;
    const double _tmp167 = _tmp156*_tmp51;
    const double _tmp168 = 833531250000*_tmp167;
    const double _tmp169 = _tmp119*_tmp76;
    const double _tmp170 = _tmp169*_tmp51;
    const double _tmp171 = 201131250000*_tmp170;
    const double _tmp172 = _tmp156*_tmp59;
    const double _tmp173 = 201131250000*_tmp172;
    const double _tmp174 = 185632312500*_tmp160;
    const double _tmp175 = _tmp58*_tmp61;
    const double _tmp176 = 1165900078963*_tmp175;
    const double _tmp177 = _tmp46*_tmp51;
    const double _tmp178 = 3979133308618*_tmp177;
    const double _tmp179 = (_tmp46*_tmp46);
    const double _tmp180 = _tmp152*_tmp179;
    const double _tmp181 = 7958266617236*_tmp180;
    const double _tmp182 = _tmp149*_tmp177;
    const double _tmp183 = 7958266617236*_tmp182;
    const double _tmp184 = 2331800157926*_tmp175;
    const double _tmp185 = _tmp179*_tmp184;
    const double _tmp186 = _tmp149*_tmp184;
    const double _tmp187 = (_tmp61*_tmp61);
    const double _tmp188 = 2331800157926*_tmp187;
    const double _tmp189 = _tmp177*_tmp188;
    const double _tmp190 = _tmp152*_tmp188;
    const double _tmp191 = 371264625000*_tmp160;
    const double _tmp192 = _tmp179*_tmp191;
    const double _tmp193 = _tmp149*_tmp191;
    const double _tmp194 = 166855268546*_tmp128;
    const double _tmp195 = _tmp177*_tmp194;
    const double _tmp196 = _tmp152*_tmp194;
    const double _tmp197 = _tmp175*_tmp194;
    const double _tmp198 = _tmp175*m_wrist_3_link;
    const double _tmp199 = 44793112500*_tmp198;
    const double _tmp200 = _tmp125*_tmp130;
    const double _tmp201 = _tmp177*m_wrist_3_link;
    const double _tmp202 = 724507200000*_tmp201;
    const double _tmp203 = _tmp156*_tmp179;
    const double _tmp204 = 1449014400000*_tmp203;
    const double _tmp205 = _tmp149*_tmp201;
    const double _tmp206 = 1449014400000*_tmp205;
    const double _tmp207 = _tmp201*_tmp61;
    const double _tmp208 = 371264625000*_tmp207;
    const double _tmp209 = 371264625000*_tmp169;
    const double _tmp210 = 166855268546*_tmp130;
    const double _tmp211 = _tmp124*_tmp210;
    const double _tmp212 = _tmp179*_tmp211;
    const double _tmp213 = _tmp149*_tmp211;
    const double _tmp214 = _tmp187*_tmp211;
    const double _tmp215 = (_tmp121*_tmp121);
    const double _tmp216 = _tmp129*_tmp215;
    const double _tmp217 = _tmp177*_tmp216;
    const double _tmp218 = _tmp152*_tmp216;
    const double _tmp219 = _tmp175*_tmp216;
    const double _tmp220 = 89586225000*_tmp198;
    const double _tmp221 = _tmp179*_tmp220;
    const double _tmp222 = _tmp149*_tmp220;
    const double _tmp223 = 89586225000*_tmp187;
    const double _tmp224 = _tmp201*_tmp223;
    const double _tmp225 = _tmp156*_tmp223;
    const double _tmp226 = _tmp38*_tmp76;
    const double _tmp227 = 333710537092*_tmp128;
    const double _tmp228 = _tmp180*_tmp227;
    const double _tmp229 = _tmp175*_tmp227;
    const double _tmp230 = _tmp179*_tmp229;
    const double _tmp231 = _tmp182*_tmp227;
    const double _tmp232 = _tmp149*_tmp229;
    const double _tmp233 = _tmp187*_tmp227;
    const double _tmp234 = _tmp177*_tmp233;
    const double _tmp235 = _tmp152*_tmp233;
    const double _tmp236 = _tmp149*_tmp179;
    const double _tmp237 = 742529250000*_tmp160*_tmp236;
    const double _tmp238 = _tmp175*_tmp236;
    const double _tmp239 = 4663600315852*_tmp238;
    const double _tmp240 = 4663600315852*_tmp187;
    const double _tmp241 = _tmp180*_tmp240;
    const double _tmp242 = _tmp182*_tmp240;
    const double _tmp243 = 667421074184*_tmp128;
    const double _tmp244 = _tmp238*_tmp243;
    const double _tmp245 = _tmp187*_tmp243;
    const double _tmp246 = _tmp180*_tmp245;
    const double _tmp247 = _tmp182*_tmp245;
    const double _tmp248 = 179172450000*_tmp198*_tmp236;
    const double _tmp249 = 179172450000*_tmp187;
    const double _tmp250 = _tmp203*_tmp249;
    const double _tmp251 = _tmp205*_tmp249;
    const double _tmp252 = _tmp179*_tmp215;
    const double _tmp253 = _tmp196*_tmp252;
    const double _tmp254 = _tmp197*_tmp252;
    const double _tmp255 = _tmp149*_tmp215;
    const double _tmp256 = _tmp195*_tmp255;
    const double _tmp257 = _tmp197*_tmp255;
    const double _tmp258 = _tmp187*_tmp215;
    const double _tmp259 = _tmp195*_tmp258;
    const double _tmp260 = _tmp196*_tmp258;
    const double _tmp261 = 70987500000*_tmp61;
    const double _tmp262 = _tmp261*_tmp83*m_wrist_3_link;
    const double _tmp263 = _tmp226*_tmp261*_tmp46;
    const double _tmp264 = 70987500000*_tmp111*_tmp39*_tmp58;
    const double _tmp265 = 70987500000*_tmp226*_tmp69;
    const double _tmp266 = _tmp124*_tmp236;
    const double _tmp267 = 333710537092*_tmp130;
    const double _tmp268 = _tmp266*_tmp267;
    const double _tmp269 = _tmp179*_tmp187;
    const double _tmp270 = _tmp124*_tmp267;
    const double _tmp271 = _tmp269*_tmp270;
    const double _tmp272 = _tmp149*_tmp187;
    const double _tmp273 = _tmp270*_tmp272;
    const double _tmp274 = 742529250000*_tmp169*_tmp179;
    const double _tmp275 = 742529250000*_tmp149*_tmp207;
    const double _tmp276 = _tmp177*_tmp58;
    const double _tmp277 = _tmp34*_tmp64;
    const double _tmp278 = _tmp276*_tmp277;
    const double _tmp279 = 4663600315852*_tmp278;
    const double _tmp280 = _tmp156*_tmp276;
    const double _tmp281 = 742529250000*_tmp280;
    const double _tmp282 = 667421074184*_tmp130;
    const double _tmp283 = _tmp187*_tmp266*_tmp282;
    const double _tmp284 = _tmp215*_tmp227;
    const double _tmp285 = _tmp238*_tmp284;
    const double _tmp286 = _tmp228*_tmp258;
    const double _tmp287 = _tmp231*_tmp258;
    const double _tmp288 = _tmp130*_tmp177;
    const double _tmp289 = _tmp152*_tmp288;
    const double _tmp290 = 333710537092*_tmp124;
    const double _tmp291 = _tmp289*_tmp290;
    const double _tmp292 = _tmp175*_tmp288;
    const double _tmp293 = _tmp290*_tmp292;
    const double _tmp294 = _tmp277*_tmp58;
    const double _tmp295 = _tmp270*_tmp294;
    const double _tmp296 = _tmp175*_tmp177;
    const double _tmp297 = 179172450000*_tmp156*_tmp296;
    const double _tmp298 = _tmp243*_tmp278;
    const double _tmp299 = _tmp278*_tmp284;
    const double _tmp300 = _tmp179*_tmp294;
    const double _tmp301 = _tmp124*_tmp282*_tmp300;
    const double _tmp302 = 667421074184*_tmp124;
    const double _tmp303 = _tmp149*_tmp292*_tmp302;
    const double _tmp304 = _tmp187*_tmp289*_tmp302;
    const double _tmp305 = _tmp113*_tmp39 + _tmp117*_tmp83 + _tmp150 + _tmp154 + _tmp162 - _tmp165 + _tmp174 + _tmp176 + _tmp178 - _tmp181 - _tmp183 - _tmp185 - _tmp186 - _tmp189 - _tmp190 - _tmp192 - _tmp193 - _tmp195 - _tmp196 - _tmp197 - _tmp199 + _tmp200 + _tmp202 - _tmp204 - _tmp206 - _tmp208 - _tmp209 - _tmp212 - _tmp213 - _tmp214 + _tmp217 + _tmp218 + _tmp219 + _tmp221 + _tmp222 + _tmp224 + _tmp225 + 294187500000*_tmp226*_tmp46 + _tmp228 + _tmp230 + _tmp231 + _tmp232 + _tmp234 + _tmp235 + _tmp237 + _tmp239 + _tmp241 + _tmp242 - _tmp244 - _tmp246 - _tmp247 - _tmp248 - _tmp250 - _tmp251 - _tmp253 - _tmp254 - _tmp256 - _tmp257 - _tmp259 - _tmp260 - _tmp262 - _tmp263 - _tmp264 + _tmp265 + _tmp268 + _tmp271 + _tmp273 + _tmp274 + _tmp275 - _tmp279 - _tmp281 - _tmp283 + _tmp285 + _tmp286 + _tmp287 - _tmp291 - _tmp293 - _tmp295 + _tmp297 + _tmp298 - _tmp299 + _tmp301 + _tmp303 + _tmp304 + 1143791625000*_tmp46*_tmp49;
    const double _tmp306 = -_tmp151 + _tmp153 - _tmp155 + _tmp157 + _tmp159 - _tmp163 + _tmp166 + _tmp168 - _tmp171 - _tmp173 + _tmp305;
    const double _tmp307 = -_tmp147*_tmp306;
    const double _tmp308 = _tmp144*wrist_1_dot;
    const double _tmp309 = 6481485875000*_tmp149*_tmp46;
    const double _tmp310 = 12584533813168*_tmp152;
    const double _tmp311 = 1667062500000*_tmp111*_tmp149;
    const double _tmp312 = 1627632200000*_tmp156;
    const double _tmp313 = 6481485875000*_tmp158;
    const double _tmp314 = 402262500000*_tmp149;
    const double _tmp315 = _tmp161*_tmp314;
    const double _tmp316 = _tmp164*_tmp314;
    const double _tmp317 = 1667062500000*_tmp167;
    const double _tmp318 = 402262500000*_tmp170;
    const double _tmp319 = 402262500000*_tmp172;
    const double _tmp320 = _tmp139*_tmp39 + _tmp305 - _tmp309 + _tmp310 - _tmp311 + _tmp312 + _tmp313 - _tmp315 + _tmp316 + _tmp317 - _tmp318 - _tmp319 + 3264798750000*_tmp39;
    const double _tmp321 = (1.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp322 = -_tmp320*_tmp321;
    const double _tmp323 = -_tmp162 + _tmp165 - _tmp174 - _tmp176 + _tmp185 + _tmp186 + _tmp189 + _tmp190 + _tmp195 + _tmp196 + _tmp197 + _tmp199 - _tmp200 + _tmp212 + _tmp213 + _tmp214 - _tmp217 - _tmp218 - _tmp219 - _tmp221 - _tmp222 - _tmp224 - _tmp225 - _tmp228 - _tmp230 - _tmp231 - _tmp232 - _tmp234 - _tmp235 - _tmp239 - _tmp241 - _tmp242 + _tmp244 + _tmp246 + _tmp247 + _tmp248 + _tmp250 + _tmp251 + _tmp253 + _tmp254 + _tmp256 + _tmp257 + _tmp259 + _tmp260 - _tmp268 - _tmp271 - _tmp273 + _tmp279 + _tmp283 - _tmp285 - _tmp286 - _tmp287 + _tmp291 + _tmp293 + _tmp295 - _tmp297 - _tmp298 + _tmp299 - _tmp301 - _tmp303 - _tmp304;
    const double _tmp324 = _tmp163 - _tmp166 + _tmp171 + _tmp173 + _tmp323;
    const double _tmp325 = _tmp149*_tmp174 - _tmp149*_tmp192 - _tmp149*_tmp208 - 1165900078963*_tmp152 + 44793112500*_tmp156 + 185632312500*_tmp169 + _tmp174*_tmp179 - 1165900078963*_tmp177 - _tmp179*_tmp209 + 2331800157926*_tmp180 + 2331800157926*_tmp182 + 44793112500*_tmp201 - 89586225000*_tmp203 - 89586225000*_tmp205 + 185632312500*_tmp207 + 371264625000*_tmp280 + _tmp324;
    const double _tmp326 = _tmp262 + _tmp263 + _tmp264 - _tmp265 + _tmp325;
    const double _tmp327 = (1.0/2500000000000.0)*wrist_1_dot;
    const double _tmp328 = _tmp326*_tmp327;
    const double _tmp329 = shoulder_pan_dot*yaw_dot;
    const double _tmp330 = _tmp130*_tmp4;
    const double _tmp331 = 85682365727*_tmp330;
    const double _tmp332 = 2*wrist_3;
    const double _tmp333 = nhgen_sin(_tmp332);
    const double _tmp334 = 83427634273*_tmp333;
    const double _tmp335 = nhgen_cos(_tmp332);
    const double _tmp336 = 83427634273*_tmp335;
    const double _tmp337 = _tmp12*_tmp334 + _tmp330*_tmp336;
    const double _tmp338 = wrist_2_dot*wrist_3_dot;
    const double _tmp339 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp340 = 2*wrist_2;
    const double _tmp341 = nhgen_sin(_tmp340);
    const double _tmp342 = _tmp334*_tmp341*_tmp4;
    const double _tmp343 = -_tmp342;
    const double _tmp344 = 2*_tmp12*_tmp121;
    const double _tmp345 = wrist_3_dot*(-_tmp343 - _tmp344*(_tmp336 + 85682365727));
    const double _tmp346 = (1.0/10000000000000.0)*_tmp345;
    const double _tmp347 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp348 = _tmp130*_tmp152;
    const double _tmp349 = _tmp130*_tmp175;
    const double _tmp350 = _tmp124*_tmp215;
    const double _tmp351 = _tmp179*_tmp350;
    const double _tmp352 = 4*_tmp124;
    const double _tmp353 = _tmp187*_tmp352;
    const double _tmp354 = 4*_tmp288;
    const double _tmp355 = _tmp128*_tmp149;
    const double _tmp356 = _tmp128*_tmp187;
    const double _tmp357 = 4*_tmp348;
    const double _tmp358 = _tmp128*_tmp179;
    const double _tmp359 = 4*_tmp349;
    const double _tmp360 = 8*_tmp124;
    const double _tmp361 = _tmp152*_tmp177;
    const double _tmp362 = 2*_tmp124*_tmp215;
    const double _tmp363 = 4*_tmp272;
    const double _tmp364 = -8*_tmp122*_tmp123*_tmp149*_tmp179*_tmp187 - 2*_tmp122*_tmp123*_tmp149*_tmp179*_tmp215 - 2*_tmp122*_tmp123*_tmp149*_tmp187*_tmp215 - 4*_tmp122*_tmp123*_tmp149*_tmp215*_tmp46*_tmp51*_tmp58*_tmp61 - 2*_tmp122*_tmp123*_tmp149 - 2*_tmp122*_tmp123*_tmp179*_tmp187*_tmp215 - 4*_tmp122*_tmp123*_tmp179*_tmp215*_tmp34*_tmp44*_tmp58*_tmp61 - 2*_tmp122*_tmp123*_tmp179 - 4*_tmp122*_tmp123*_tmp187*_tmp215*_tmp34*_tmp44*_tmp46*_tmp51 - 2*_tmp122*_tmp123*_tmp187 - 4*_tmp122*_tmp123*_tmp34*_tmp44*_tmp46*_tmp51 - 4*_tmp122*_tmp123*_tmp34*_tmp44*_tmp58*_tmp61 - 4*_tmp122*_tmp123*_tmp46*_tmp51*_tmp58*_tmp61 + _tmp124 - 8*_tmp128*_tmp130*_tmp149*_tmp179*_tmp58*_tmp61 - 8*_tmp128*_tmp130*_tmp149*_tmp187*_tmp46*_tmp51 - 8*_tmp128*_tmp130*_tmp179*_tmp187*_tmp34*_tmp44 - 2*_tmp128*_tmp130*_tmp34*_tmp44 - 2*_tmp128*_tmp130*_tmp46*_tmp51 - 2*_tmp128*_tmp130*_tmp58*_tmp61 + 8*_tmp128*_tmp288*_tmp294 - 2*_tmp130*_tmp149*_tmp46*_tmp51 - 2*_tmp130*_tmp149*_tmp58*_tmp61 - 2*_tmp130*_tmp179*_tmp34*_tmp44 - 2*_tmp130*_tmp179*_tmp58*_tmp61 - 2*_tmp130*_tmp187*_tmp34*_tmp44 - 2*_tmp130*_tmp187*_tmp46*_tmp51 - 4*_tmp130*_tmp34*_tmp44*_tmp46*_tmp51*_tmp58*_tmp61 + _tmp149*_tmp350 + _tmp149*_tmp353 + _tmp175*_tmp182*_tmp360 + _tmp179*_tmp353 + _tmp187*_tmp350 + _tmp187*_tmp360*_tmp361 + _tmp236*_tmp352 + _tmp236*_tmp359 + _tmp269*_tmp357 + _tmp272*_tmp354 + _tmp288 + _tmp294*_tmp362 + _tmp296*_tmp362 + _tmp300*_tmp360 + _tmp348 + _tmp349 + _tmp351*_tmp363 + _tmp351 + _tmp354*_tmp355 + _tmp354*_tmp356 + _tmp355*_tmp359 + _tmp356*_tmp357 + _tmp357*_tmp358 + _tmp358*_tmp359 + _tmp361*_tmp362;
    const double _tmp365 = -83427634273.0/2500000000000.0*_tmp364;
    const double _tmp366 = wrist_3_dot*yaw_dot;
    const double _tmp367 = (83427634273.0/10000000000000.0)*_tmp333*(wrist_2_dot*wrist_2_dot);
    const double _tmp368 = _tmp336*nhgen_cos(_tmp340);
    const double _tmp369 = wrist_2 + wrist_3;
    const double _tmp370 = wrist_2 - wrist_3;
    const double _tmp371 = _tmp4*(-_tmp368 + 166855268546*nhgen_cos(_tmp369)*nhgen_cos(_tmp370) + 2448992365727);
    const double _tmp372 = _tmp371*wrist_2_dot;
    const double _tmp373 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp374 = (1.0/10000000000000.0)*wrist_2_dot;
    const double _tmp375 = _tmp122*_tmp130;
    const double _tmp376 = _tmp179*_tmp375;
    const double _tmp377 = _tmp123*_tmp177;
    const double _tmp378 = 2*_tmp149;
    const double _tmp379 = 2*_tmp187;
    const double _tmp380 = _tmp123*_tmp152;
    const double _tmp381 = 2*_tmp179;
    const double _tmp382 = _tmp123*_tmp175;
    const double _tmp383 = 2*_tmp122;
    const double _tmp384 = -2*_tmp122*_tmp130*_tmp149*_tmp179 - 2*_tmp122*_tmp130*_tmp149*_tmp187 - 4*_tmp122*_tmp130*_tmp149*_tmp46*_tmp51*_tmp58*_tmp61 - 2*_tmp122*_tmp130*_tmp179*_tmp187 - 4*_tmp122*_tmp130*_tmp179*_tmp34*_tmp44*_tmp58*_tmp61 - 4*_tmp122*_tmp130*_tmp187*_tmp34*_tmp44*_tmp46*_tmp51 - 4*_tmp123*_tmp149*_tmp179*_tmp58*_tmp61 - 4*_tmp123*_tmp149*_tmp187*_tmp46*_tmp51 - 4*_tmp123*_tmp179*_tmp187*_tmp34*_tmp44 - _tmp123*_tmp34*_tmp44 - _tmp123*_tmp46*_tmp51 - _tmp123*_tmp58*_tmp61 + _tmp149*_tmp375 + _tmp187*_tmp375 + _tmp289*_tmp383 + _tmp292*_tmp383 + 2*_tmp294*_tmp375 + 4*_tmp294*_tmp377 + _tmp363*_tmp376 + _tmp376 + _tmp377*_tmp378 + _tmp377*_tmp379 + _tmp378*_tmp382 + _tmp379*_tmp380 + _tmp380*_tmp381 + _tmp381*_tmp382;
    const double _tmp385 = _tmp121*_tmp122;
    const double _tmp386 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp387 = -_tmp384*_tmp385*_tmp386;
    const double _tmp388 = -_tmp121*_tmp367*_tmp4 + (1.0/5000000000000.0)*_tmp338*(-_tmp331 + _tmp337) + _tmp339*_tmp345 + _tmp339*_tmp372 + _tmp346*shoulder_lift_dot + _tmp346*wrist_1_dot + _tmp347*_tmp365 + _tmp365*_tmp366 + _tmp371*_tmp374*wrist_1_dot + _tmp372*_tmp373 + _tmp387*shoulder_pan_dot + _tmp387*yaw_dot;
    const double _tmp389 = _tmp46*(-_tmp110 - _tmp112*m_wrist_3_link - _tmp143) + _tmp51*(_tmp141 + _tmp34*(-_tmp115 + 83427634273*_tmp121*_tmp122*_tmp123*_tmp58 - _tmp142) + 345489260375*_tmp44 + _tmp64*(-_tmp114 + 83427634273*_tmp121*_tmp122*_tmp123) + 214070437500*_tmp76);
    const double _tmp390 = 83427634273*_tmp12*_tmp341*(1 - _tmp335) + 2*_tmp4*(83427634273*_tmp121*_tmp333 - 103310475000*m_wrist_3_link);
    const double _tmp391 = _tmp19 + 3050111;
    const double _tmp392 = -_tmp150 - _tmp154 - _tmp178 + _tmp181 + _tmp183 + _tmp192 + _tmp193 - _tmp202 + _tmp204 + _tmp206 + _tmp208 + _tmp209 - _tmp237 - _tmp274 - _tmp275 + _tmp281;
    const double _tmp393 = _tmp151 - _tmp153 + _tmp155 - _tmp157 - _tmp159 - _tmp168 + _tmp324 + _tmp392;
    const double _tmp394 = _tmp147*_tmp393;
    const double _tmp395 = _tmp309 - _tmp310 + _tmp311 - _tmp312 - _tmp313 + _tmp315 - _tmp316 - _tmp317 + _tmp318 + _tmp319 + _tmp323 + _tmp392;
    const double _tmp396 = _tmp321*_tmp395;
    const double _tmp397 = _tmp325*_tmp327;
    const double _tmp398 = _tmp390*wrist_1_dot;
    const double _tmp399 = nhgen_cos(elbow + wrist_1);
    const double _tmp400 = _tmp27*_tmp399 + _tmp391*_tmp46;
    const double _tmp401 = (17.0/80000000.0)*_tmp400;
    const double _tmp402 = -_tmp395;
    const double _tmp403 = (1.0/5000000000000.0)*_tmp93;
    const double _tmp404 = (1.0/5000000000000.0)*_tmp96;
    const double _tmp405 = 1700*_tmp399 + 1569*_tmp58;
    const double _tmp406 = (1893.0/80000000.0)*_tmp405;
    const double _tmp407 = (1.0/2500000000000.0)*_tmp329;
    const double _tmp408 = (1893.0/40000000.0)*_tmp405;
    const double _tmp409 = _tmp12*_tmp210*_tmp333 + _tmp368*_tmp4 + _tmp4*(166855268546*nhgen_sin(_tmp369)*nhgen_sin(_tmp370) + 2448992365727);
    const double _tmp410 = _tmp409*shoulder_pan_dot;
    const double _tmp411 = _tmp409*yaw_dot;
    const double _tmp412 = _tmp336 - 85682365727;
    const double _tmp413 = (1.0/10000000000000.0)*_tmp342 - 1.0/10000000000000.0*_tmp344*_tmp412;
    const double _tmp414 = (_tmp123*_tmp123);
    const double _tmp415 = 83427634273*_tmp414;
    const double _tmp416 = _tmp128*_tmp131*_tmp386;
    const double _tmp417 = (83427634273.0/2500000000000.0)*_tmp350*wrist_3_dot;
    const double _tmp418 = (1.0/2500000000000.0)*_tmp121*_tmp338*(_tmp415 - 84555000000) + _tmp130*_tmp367 + _tmp347*_tmp413 + _tmp366*_tmp413 - _tmp374*_tmp410 - _tmp374*_tmp411 + _tmp416*elbow_dot + _tmp416*shoulder_lift_dot + _tmp416*wrist_1_dot + _tmp417*elbow_dot + _tmp417*shoulder_lift_dot + _tmp417*wrist_1_dot;
    const double _tmp419 = -_tmp393;
    const double _tmp420 = (2970117.0/80000000.0)*_tmp160;
    const double _tmp421 = (2970117.0/40000000.0)*_tmp160;
    const double _tmp422 = -_tmp325;
    const double _tmp423 = _tmp121*_tmp147;
    const double _tmp424 = wrist_3_dot*(_tmp415 + 1127365727);
    const double _tmp425 = _tmp121*_tmp424;
    const double _tmp426 = _tmp131*(_tmp414 - 1);
    const double _tmp427 = (83427634273.0/2500000000000.0)*_tmp426;
    const double _tmp428 = (83427634273.0/5000000000000.0)*_tmp31;
    const double _tmp429 = (83427634273.0/5000000000000.0)*_tmp426;
    const double _tmp430 = (1.0/5000000000000.0)*_tmp331 + (1.0/5000000000000.0)*_tmp337;
    const double _tmp431 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp432 = (83427634273.0/2500000000000.0)*_tmp329;
    const double _tmp433 = _tmp384*_tmp385;
    const double _tmp434 = (83427634273.0/5000000000000.0)*_tmp433;
    const double _tmp435 = wrist_2_dot*(_tmp129 - 84555000000);
    const double _tmp436 = _tmp121*_tmp435;
    const double _tmp437 = _tmp124*((_tmp130*_tmp130) - 1);
    const double _tmp438 = (83427634273.0/2500000000000.0)*_tmp437;
    const double _tmp439 = (83427634273.0/5000000000000.0)*_tmp437;
    const double _tmp440 = _tmp343 + _tmp344*_tmp412;
    const double _tmp441 = _tmp339*_tmp440;
    const double _tmp442 = _tmp373*_tmp440;
    const double _tmp443 = _tmp431*_tmp440;
    const double _tmp444 = _tmp430*wrist_2_dot;
    const double _tmp445 = (83427634273.0/5000000000000.0)*_tmp364;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[0] = _tmp1*_tmp8 + _tmp10*_tmp8 + _tmp14*shoulder_pan_dot + _tmp14*yaw_dot + _tmp17*_tmp7 + _tmp22*_tmp24 + _tmp22*_tmp32 + _tmp25*_tmp29 + _tmp25*_tmp71 + _tmp29*_tmp30 + _tmp30*_tmp71 + _tmp85*_tmp87 + _tmp91*_tmp92 + _tmp91*_tmp94 + _tmp97*(-_tmp33*_tmp95 - 4241800*_tmp33 + _tmp91);
    _blk_out[1] = _tmp1*_tmp99 + _tmp10*_tmp99 - _tmp100*shoulder_pan_dot - _tmp100*yaw_dot + _tmp101*_tmp24 + _tmp101*_tmp32 - _tmp102*_tmp25 - _tmp102*_tmp30 + _tmp105*_tmp25 + _tmp105*_tmp30 - _tmp107*_tmp87 + _tmp109*_tmp92 + _tmp109*_tmp94 + _tmp17*_tmp98 + _tmp97*(-_tmp108 - _tmp37*_tmp95 - 4241800*_tmp37);
    _blk_out[2] = _tmp137*_tmp138 + _tmp137*_tmp148 + _tmp140*(-_tmp136 - _tmp139*_tmp45 + 231943750000*_tmp44*m_wrist_3_link + 1998913813750*_tmp44 - 3264798750000*_tmp45) + (1.0/5000000000000.0)*_tmp144*_tmp15 + (3.0/20000000.0)*_tmp146*_tmp329 + (3.0/40000000.0)*_tmp146*_tmp93 + _tmp147*_tmp308 + _tmp307*shoulder_pan_dot + _tmp307*yaw_dot + _tmp308*_tmp321 + _tmp322*shoulder_pan_dot + _tmp322*yaw_dot + _tmp328*shoulder_pan_dot + _tmp328*yaw_dot + _tmp388;
    _blk_out[5] = _tmp138*_tmp389 + _tmp140*(_tmp389 + 1250*_tmp44*(185555000*m_wrist_3_link + 1599131051)) + _tmp148*_tmp389 + (1.0/20000000000000.0)*_tmp15*_tmp390 + _tmp339*_tmp398 + _tmp373*_tmp398 + _tmp388 + _tmp394*shoulder_pan_dot + _tmp394*yaw_dot + _tmp396*shoulder_pan_dot + _tmp396*yaw_dot + _tmp397*shoulder_pan_dot + _tmp397*yaw_dot + (3.0/40000000.0)*_tmp96*(_tmp145 + _tmp18*_tmp35*_tmp391 - _tmp27*_tmp35*_tmp4 + 10*_tmp45*(85000*m_wrist_3_link + 870613));
    _blk_out[6] = -_tmp1*_tmp408 - _tmp10*_tmp408 - _tmp16*_tmp406 - 17.0/40000000.0*_tmp23*_tmp400 - _tmp31*_tmp401 + _tmp320*_tmp404 + _tmp402*_tmp403 + _tmp402*_tmp407 + _tmp418;
    _blk_out[7] = -_tmp0*_tmp421 - _tmp15*_tmp420 + _tmp306*_tmp404 + _tmp401*_tmp86 + _tmp403*_tmp419 + _tmp407*_tmp419 + _tmp418 - _tmp421*_tmp9;
    _blk_out[8] = _tmp23*_tmp421 + _tmp31*_tmp420 - _tmp326*_tmp404 + _tmp403*_tmp422 + _tmp406*_tmp86*m_wrist_3_link + _tmp407*_tmp422 + _tmp418;
    _blk_out[9] = _tmp0*_tmp427 + _tmp15*_tmp429 + _tmp23*_tmp427 + _tmp321*_tmp425 + _tmp327*_tmp425 - 83427634273.0/5000000000000.0*_tmp333*_tmp338 + _tmp339*_tmp410 + _tmp339*_tmp411 + _tmp347*_tmp430 + _tmp366*_tmp430 + _tmp373*_tmp410 + _tmp373*_tmp411 + _tmp410*_tmp431 + _tmp411*_tmp431 + _tmp423*_tmp424 + _tmp426*_tmp428 + _tmp427*_tmp9 + _tmp429*_tmp86 + _tmp432*_tmp433 + _tmp434*_tmp93 + _tmp434*_tmp96;
    _blk_out[10] = _tmp0*_tmp438 + _tmp15*_tmp439 + _tmp23*_tmp438 + _tmp321*_tmp436 + _tmp327*_tmp436 + _tmp364*_tmp432 + _tmp367 + _tmp423*_tmp435 + _tmp428*_tmp437 + _tmp438*_tmp9 + _tmp439*_tmp86 + _tmp441*shoulder_pan_dot + _tmp441*yaw_dot + _tmp442*shoulder_pan_dot + _tmp442*yaw_dot + _tmp443*shoulder_pan_dot + _tmp443*yaw_dot - _tmp444*shoulder_pan_dot - _tmp444*yaw_dot + _tmp445*_tmp93 + _tmp445*_tmp96;
    /* Total ops: 1846 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    eval_bias(q, qd, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_bias(q + l, qd + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void mobile_ur5_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 11, in + 22, out);
}

void mobile_ur5_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_qd[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[11 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 11; ++j)
                out[(i0 + l) * 11 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"qd", 11, "x_dot,y_dot,yaw_dot,left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "generalized velocities"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {11, 1}, 11, 1846,
};

const nhgen_kernel_meta *mobile_ur5_bias_meta(void)
{
    return &bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * input_matrix: input matrix E(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_input_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_p;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[88] = {0.0};
    _blk_out[24] = 1;
    _blk_out[33] = 1;
    _blk_out[42] = 1;
    _blk_out[51] = 1;
    _blk_out[60] = 1;
    _blk_out[69] = 1;
    _blk_out[78] = 1;
    _blk_out[87] = 1;
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
    _out[19 * _ld] = _blk_out[19];
    _out[20 * _ld] = _blk_out[20];
    _out[21 * _ld] = _blk_out[21];
    _out[22 * _ld] = _blk_out[22];
    _out[23 * _ld] = _blk_out[23];
    _out[24 * _ld] = _blk_out[24];
    _out[25 * _ld] = _blk_out[25];
    _out[26 * _ld] = _blk_out[26];
    _out[27 * _ld] = _blk_out[27];
    _out[28 * _ld] = _blk_out[28];
    _out[29 * _ld] = _blk_out[29];
    _out[30 * _ld] = _blk_out[30];
    _out[31 * _ld] = _blk_out[31];
    _out[32 * _ld] = _blk_out[32];
    _out[33 * _ld] = _blk_out[33];
    _out[34 * _ld] = _blk_out[34];
    _out[35 * _ld] = _blk_out[35];
    _out[36 * _ld] = _blk_out[36];
    _out[37 * _ld] = _blk_out[37];
    _out[38 * _ld] = _blk_out[38];
    _out[39 * _ld] = _blk_out[39];
    _out[40 * _ld] = _blk_out[40];
    _out[41 * _ld] = _blk_out[41];
    _out[42 * _ld] = _blk_out[42];
    _out[43 * _ld] = _blk_out[43];
    _out[44 * _ld] = _blk_out[44];
    _out[45 * _ld] = _blk_out[45];
    _out[46 * _ld] = _blk_out[46];
    _out[47 * _ld] = _blk_out[47];
    _out[48 * _ld] = _blk_out[48];
    _out[49 * _ld] = _blk_out[49];
    _out[50 * _ld] = _blk_out[50];
    _out[51 * _ld] = _blk_out[51];
    _out[52 * _ld] = _blk_out[52];
    _out[53 * _ld] = _blk_out[53];
    _out[54 * _ld] = _blk_out[54];
    _out[55 * _ld] = _blk_out[55];
    _out[56 * _ld] = _blk_out[56];
    _out[57 * _ld] = _blk_out[57];
    _out[58 * _ld] = _blk_out[58];
    _out[59 * _ld] = _blk_out[59];
    _out[60 * _ld] = _blk_out[60];
    _out[61 * _ld] = _blk_out[61];
    _out[62 * _ld] = _blk_out[62];
    _out[63 * _ld] = _blk_out[63];
    _out[64 * _ld] = _blk_out[64];
    _out[65 * _ld] = _blk_out[65];
    _out[66 * _ld] = _blk_out[66];
    _out[67 * _ld] = _blk_out[67];
    _out[68 * _ld] = _blk_out[68];
    _out[69 * _ld] = _blk_out[69];
    _out[70 * _ld] = _blk_out[70];
    _out[71 * _ld] = _blk_out[71];
    _out[72 * _ld] = _blk_out[72];
    _out[73 * _ld] = _blk_out[73];
    _out[74 * _ld] = _blk_out[74];
    _out[75 * _ld] = _blk_out[75];
    _out[76 * _ld] = _blk_out[76];
    _out[77 * _ld] = _blk_out[77];
    _out[78 * _ld] = _blk_out[78];
    _out[79 * _ld] = _blk_out[79];
    _out[80 * _ld] = _blk_out[80];
    _out[81 * _ld] = _blk_out[81];
    _out[82 * _ld] = _blk_out[82];
    _out[83 * _ld] = _blk_out[83];
    _out[84 * _ld] = _blk_out[84];
    _out[85 * _ld] = _blk_out[85];
    _out[86 * _ld] = _blk_out[86];
    _out[87 * _ld] = _blk_out[87];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_input_matrix(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_input_matrix(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void mobile_ur5_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 11, out);
}

void mobile_ur5_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[88 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 88; ++j)
                out[(i0 + l) * 88 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {11, 8}, 88, 0,
};

const nhgen_kernel_meta *mobile_ur5_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_matrix: constraint matrix A(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double yaw = _q[2 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = 100*_tmp0;
    const double _tmp2 = nhgen_sin(yaw);
    const double _tmp3 = 100*_tmp2;
    /* Outputs */
    double _blk_out[33] = {0.0};
    _blk_out[0] = _tmp1;
    _blk_out[1] = _tmp3;
    _blk_out[2] = -23;
    _blk_out[3] = -10;
    _blk_out[11] = -_tmp2;
    _blk_out[12] = _tmp0;
    _blk_out[22] = _tmp1;
    _blk_out[23] = _tmp3;
    _blk_out[24] = 23;
    _blk_out[26] = -10;
    /* Total ops: 8 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
    _out[19 * _ld] = _blk_out[19];
    _out[20 * _ld] = _blk_out[20];
    _out[21 * _ld] = _blk_out[21];
    _out[22 * _ld] = _blk_out[22];
    _out[23 * _ld] = _blk_out[23];
    _out[24 * _ld] = _blk_out[24];
    _out[25 * _ld] = _blk_out[25];
    _out[26 * _ld] = _blk_out[26];
    _out[27 * _ld] = _blk_out[27];
    _out[28 * _ld] = _blk_out[28];
    _out[29 * _ld] = _blk_out[29];
    _out[30 * _ld] = _blk_out[30];
    _out[31 * _ld] = _blk_out[31];
    _out[32 * _ld] = _blk_out[32];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_constraint_matrix(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_constraint_matrix(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void mobile_ur5_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 11, out);
}

void mobile_ur5_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[33 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 33; ++j)
                out[(i0 + l) * 33 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_matrix_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {3, 11}, 33, 8,
};

const nhgen_kernel_meta *mobile_ur5_constraint_matrix_meta(void)
{
    return &constraint_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_residual: constraint residual A(q) q'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_residual(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double yaw = _q[2 * _ld];
    const double x_dot = _qd[0 * _ld];
    const double y_dot = _qd[1 * _ld];
    const double yaw_dot = _qd[2 * _ld];
    const double left_wheel_dot = _qd[3 * _ld];
    const double right_wheel_dot = _qd[4 * _ld];
    /* Intermediate terms (3) */
    const double _tmp0 = 23*yaw_dot;
    const double _tmp1 = nhgen_cos(yaw);
    const double _tmp2 = nhgen_sin(yaw);
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = -_tmp0 + 100*_tmp1*x_dot + 100*_tmp2*y_dot - 10*left_wheel_dot;
    _blk_out[1] = _tmp1*y_dot - _tmp2*x_dot;
    _blk_out[2] = _tmp0 + 100*_tmp1*x_dot + 100*_tmp2*y_dot - 10*right_wheel_dot;
    /* Total ops: 22 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    eval_constraint_residual(q, qd, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_constraint_residual(q + l, qd + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void mobile_ur5_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 11, in + 22, out);
}

void mobile_ur5_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_qd[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_residual(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_residual_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"qd", 11, "x_dot,y_dot,yaw_dot,left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "generalized velocities"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {3, 1}, 3, 22,
};

const nhgen_kernel_meta *mobile_ur5_constraint_residual_meta(void)
{
    return &constraint_residual_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double yaw = _q[2 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = (1.0/20.0)*nhgen_cos(yaw);
    const double _tmp1 = (1.0/20.0)*nhgen_sin(yaw);
    /* Outputs */
    double _blk_out[88] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = _tmp0;
    _blk_out[8] = _tmp1;
    _blk_out[9] = _tmp1;
    _blk_out[16] = -5.0/23.0;
    _blk_out[17] = 5.0/23.0;
    _blk_out[24] = 1;
    _blk_out[33] = 1;
    _blk_out[42] = 1;
    _blk_out[51] = 1;
    _blk_out[60] = 1;
    _blk_out[69] = 1;
    _blk_out[78] = 1;
    _blk_out[87] = 1;
    /* Total ops: 7 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
    _out[19 * _ld] = _blk_out[19];
    _out[20 * _ld] = _blk_out[20];
    _out[21 * _ld] = _blk_out[21];
    _out[22 * _ld] = _blk_out[22];
    _out[23 * _ld] = _blk_out[23];
    _out[24 * _ld] = _blk_out[24];
    _out[25 * _ld] = _blk_out[25];
    _out[26 * _ld] = _blk_out[26];
    _out[27 * _ld] = _blk_out[27];
    _out[28 * _ld] = _blk_out[28];
    _out[29 * _ld] = _blk_out[29];
    _out[30 * _ld] = _blk_out[30];
    _out[31 * _ld] = _blk_out[31];
    _out[32 * _ld] = _blk_out[32];
    _out[33 * _ld] = _blk_out[33];
    _out[34 * _ld] = _blk_out[34];
    _out[35 * _ld] = _blk_out[35];
    _out[36 * _ld] = _blk_out[36];
    _out[37 * _ld] = _blk_out[37];
    _out[38 * _ld] = _blk_out[38];
    _out[39 * _ld] = _blk_out[39];
    _out[40 * _ld] = _blk_out[40];
    _out[41 * _ld] = _blk_out[41];
    _out[42 * _ld] = _blk_out[42];
    _out[43 * _ld] = _blk_out[43];
    _out[44 * _ld] = _blk_out[44];
    _out[45 * _ld] = _blk_out[45];
    _out[46 * _ld] = _blk_out[46];
    _out[47 * _ld] = _blk_out[47];
    _out[48 * _ld] = _blk_out[48];
    _out[49 * _ld] = _blk_out[49];
    _out[50 * _ld] = _blk_out[50];
    _out[51 * _ld] = _blk_out[51];
    _out[52 * _ld] = _blk_out[52];
    _out[53 * _ld] = _blk_out[53];
    _out[54 * _ld] = _blk_out[54];
    _out[55 * _ld] = _blk_out[55];
    _out[56 * _ld] = _blk_out[56];
    _out[57 * _ld] = _blk_out[57];
    _out[58 * _ld] = _blk_out[58];
    _out[59 * _ld] = _blk_out[59];
    _out[60 * _ld] = _blk_out[60];
    _out[61 * _ld] = _blk_out[61];
    _out[62 * _ld] = _blk_out[62];
    _out[63 * _ld] = _blk_out[63];
    _out[64 * _ld] = _blk_out[64];
    _out[65 * _ld] = _blk_out[65];
    _out[66 * _ld] = _blk_out[66];
    _out[67 * _ld] = _blk_out[67];
    _out[68 * _ld] = _blk_out[68];
    _out[69 * _ld] = _blk_out[69];
    _out[70 * _ld] = _blk_out[70];
    _out[71 * _ld] = _blk_out[71];
    _out[72 * _ld] = _blk_out[72];
    _out[73 * _ld] = _blk_out[73];
    _out[74 * _ld] = _blk_out[74];
    _out[75 * _ld] = _blk_out[75];
    _out[76 * _ld] = _blk_out[76];
    _out[77 * _ld] = _blk_out[77];
    _out[78 * _ld] = _blk_out[78];
    _out[79 * _ld] = _blk_out[79];
    _out[80 * _ld] = _blk_out[80];
    _out[81 * _ld] = _blk_out[81];
    _out[82 * _ld] = _blk_out[82];
    _out[83 * _ld] = _blk_out[83];
    _out[84 * _ld] = _blk_out[84];
    _out[85 * _ld] = _blk_out[85];
    _out[86 * _ld] = _blk_out[86];
    _out[87 * _ld] = _blk_out[87];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_null_space(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_null_space(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void mobile_ur5_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 11, out);
}

void mobile_ur5_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[88 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 88; ++j)
                out[(i0 + l) * 88 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {11, 8}, 88, 7,
};

const nhgen_kernel_meta *mobile_ur5_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    /* Intermediate terms (267) */
    const double _tmp0 = nhgen_cos(shoulder_pan);
    const double _tmp1 = (1329671.0/46000000.0)*_tmp0;
    const double _tmp2 = nhgen_sin(shoulder_pan);
    const double _tmp3 = nhgen_cos(shoulder_lift);
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = (870613.0/9200000.0)*_tmp4;
    const double _tmp6 = _tmp0*m_wrist_3_link;
    const double _tmp7 = (2183.0/920000.0)*_tmp6;
    const double _tmp8 = nhgen_cos(elbow);
    const double _tmp9 = _tmp4*_tmp8;
    const double _tmp10 = (3050111.0/92000000.0)*_tmp9;
    const double _tmp11 = _tmp2*m_wrist_3_link;
    const double _tmp12 = _tmp11*_tmp3;
    const double _tmp13 = (17.0/1840.0)*_tmp12;
    const double _tmp14 = nhgen_sin(elbow);
    const double _tmp15 = nhgen_sin(shoulder_lift);
    const double _tmp16 = _tmp15*_tmp2;
    const double _tmp17 = _tmp14*_tmp16;
    const double _tmp18 = (3050111.0/92000000.0)*_tmp17;
    const double _tmp19 = _tmp12*_tmp8;
    const double _tmp20 = (1569.0/184000.0)*_tmp19;
    const double _tmp21 = _tmp11*_tmp15;
    const double _tmp22 = _tmp14*_tmp21;
    const double _tmp23 = (1569.0/184000.0)*_tmp22;
    const double _tmp24 = nhgen_sin(wrist_1);
    const double _tmp25 = _tmp24*m_wrist_3_link;
    const double _tmp26 = _tmp17*_tmp25;
    const double _tmp27 = (1893.0/920000.0)*_tmp26;
    const double _tmp28 = _tmp25*_tmp8;
    const double _tmp29 = _tmp28*_tmp4;
    const double _tmp30 = (1893.0/920000.0)*_tmp29;
    const double _tmp31 = nhgen_cos(wrist_1);
    const double _tmp32 = _tmp15*_tmp8;
    const double _tmp33 = _tmp31*_tmp32;
    const double _tmp34 = (1893.0/920000.0)*_tmp11;
    const double _tmp35 = _tmp33*_tmp34;
    const double _tmp36 = _tmp14*_tmp3;
    const double _tmp37 = _tmp31*_tmp36;
    const double _tmp38 = _tmp34*_tmp37;
    const double _tmp39 = (51851887.0/846400000.0)*_tmp8;
    const double _tmp40 = (_tmp24*_tmp24);
    const double _tmp41 = nhgen_sin(wrist_3);
    const double _tmp42 = (_tmp41*_tmp41);
    const double _tmp43 = (83427634273.0/105800000000000.0)*_tmp42;
    const double _tmp44 = (_tmp15*_tmp15);
    const double _tmp45 = (_tmp14*_tmp14);
    const double _tmp46 = _tmp44*_tmp45;
    const double _tmp47 = (83427634273.0/52900000000000.0)*_tmp42;
    const double _tmp48 = _tmp45*_tmp47;
    const double _tmp49 = _tmp44*_tmp47;
    const double _tmp50 = (50691307781.0/2300000000000.0)*_tmp40;
    const double _tmp51 = _tmp40*m_wrist_3_link;
    const double _tmp52 = _tmp0*_tmp3;
    const double _tmp53 = _tmp8*m_wrist_3_link;
    const double _tmp54 = _tmp45*m_wrist_3_link;
    const double _tmp55 = (2970117.0/846400000.0)*_tmp25;
    const double _tmp56 = _tmp44*m_wrist_3_link;
    const double _tmp57 = _tmp52*_tmp8;
    const double _tmp58 = _tmp24*_tmp56;
    const double _tmp59 = _tmp45*_tmp56;
    const double _tmp60 = _tmp3*_tmp6;
    const double _tmp61 = _tmp56*_tmp8;
    const double _tmp62 = _tmp31*m_wrist_3_link;
    const double _tmp63 = _tmp14*_tmp62;
    const double _tmp64 = (3583449.0/4232000000.0)*_tmp40;
    const double _tmp65 = _tmp0*_tmp15;
    const double _tmp66 = _tmp14*_tmp65;
    const double _tmp67 = _tmp15*_tmp36;
    const double _tmp68 = _tmp40*_tmp46;
    const double _tmp69 = (83427634273.0/26450000000000.0)*_tmp42;
    const double _tmp70 = _tmp46*_tmp69;
    const double _tmp71 = _tmp40*_tmp69;
    const double _tmp72 = nhgen_sin(wrist_2);
    const double _tmp73 = (_tmp72*_tmp72);
    const double _tmp74 = _tmp43*_tmp73;
    const double _tmp75 = _tmp42*_tmp68;
    const double _tmp76 = _tmp48*_tmp73;
    const double _tmp77 = _tmp40*_tmp73;
    const double _tmp78 = _tmp40*_tmp59;
    const double _tmp79 = _tmp24*_tmp61;
    const double _tmp80 = _tmp14*_tmp31;
    const double _tmp81 = _tmp56*_tmp80;
    const double _tmp82 = _tmp60*_tmp8;
    const double _tmp83 = _tmp15*_tmp6;
    const double _tmp84 = _tmp14*_tmp83;
    const double _tmp85 = _tmp15*m_wrist_3_link;
    const double _tmp86 = _tmp36*_tmp85;
    const double _tmp87 = _tmp24*_tmp59;
    const double _tmp88 = _tmp53*_tmp80;
    const double _tmp89 = _tmp31*_tmp85;
    const double _tmp90 = _tmp3*_tmp89;
    const double _tmp91 = _tmp24*_tmp8;
    const double _tmp92 = _tmp80*_tmp91;
    const double _tmp93 = _tmp3*_tmp31;
    const double _tmp94 = _tmp15*_tmp24;
    const double _tmp95 = _tmp93*_tmp94;
    const double _tmp96 = _tmp32*_tmp36;
    const double _tmp97 = _tmp45*_tmp95;
    const double _tmp98 = _tmp44*_tmp92;
    const double _tmp99 = _tmp40*_tmp96;
    const double _tmp100 = _tmp28*_tmp80;
    const double _tmp101 = _tmp15*_tmp93;
    const double _tmp102 = _tmp101*_tmp25;
    const double _tmp103 = _tmp101*_tmp54;
    const double _tmp104 = _tmp61*_tmp80;
    const double _tmp105 = _tmp25*_tmp67;
    const double _tmp106 = _tmp25*_tmp66;
    const double _tmp107 = _tmp28*_tmp52;
    const double _tmp108 = (5679.0/4232000.0)*_tmp6;
    const double _tmp109 = _tmp15*_tmp53;
    const double _tmp110 = _tmp109*_tmp93;
    const double _tmp111 = _tmp53*_tmp67;
    const double _tmp112 = nhgen_cos(wrist_3);
    const double _tmp113 = nhgen_cos(wrist_2);
    const double _tmp114 = _tmp112*_tmp113;
    const double _tmp115 = (83427634273.0/52900000000000.0)*_tmp114;
    const double _tmp116 = _tmp14*_tmp41;
    const double _tmp117 = _tmp116*_tmp8;
    const double _tmp118 = _tmp3*_tmp41;
    const double _tmp119 = _tmp118*_tmp15;
    const double _tmp120 = _tmp112*_tmp31;
    const double _tmp121 = _tmp24*_tmp41;
    const double _tmp122 = _tmp113*_tmp121;
    const double _tmp123 = _tmp120*_tmp122;
    const double _tmp124 = (83427634273.0/26450000000000.0)*_tmp45;
    const double _tmp125 = _tmp114*_tmp119;
    const double _tmp126 = (83427634273.0/26450000000000.0)*_tmp44;
    const double _tmp127 = _tmp114*_tmp117;
    const double _tmp128 = (83427634273.0/26450000000000.0)*_tmp40;
    const double _tmp129 = _tmp25*_tmp96;
    const double _tmp130 = _tmp102*_tmp45;
    const double _tmp131 = _tmp79*_tmp80;
    const double _tmp132 = _tmp111*_tmp40;
    const double _tmp133 = (83427634273.0/13225000000000.0)*_tmp42;
    const double _tmp134 = _tmp47*_tmp73;
    const double _tmp135 = _tmp69*_tmp73;
    const double _tmp136 = _tmp73*_tmp96;
    const double _tmp137 = _tmp123*_tmp46;
    const double _tmp138 = (83427634273.0/13225000000000.0)*_tmp40;
    const double _tmp139 = _tmp125*_tmp45;
    const double _tmp140 = _tmp127*_tmp44;
    const double _tmp141 = _tmp123*_tmp96;
    const double _tmp142 = -3583449.0/4232000000.0*_tmp100 - 3583449.0/4232000000.0*_tmp102 - 2970117.0/423200000.0*_tmp103 - 2970117.0/423200000.0*_tmp104 - 32181.0/8464000.0*_tmp105 - 5679.0/4232000.0*_tmp106 + (5679.0/4232000.0)*_tmp107 + _tmp108*_tmp33 + _tmp108*_tmp37 + (6549.0/4232000.0)*_tmp11 + (32181.0/8464000.0)*_tmp110 + (452817.0/33062500.0)*_tmp111 + _tmp115*_tmp117 + _tmp115*_tmp119 - _tmp123*_tmp124 - _tmp123*_tmp126 + (83427634273.0/52900000000000.0)*_tmp123 - _tmp124*_tmp125 - _tmp125*_tmp128 - _tmp126*_tmp127 - _tmp127*_tmp128 - 2970117.0/423200000.0*_tmp129 + (3583449.0/2116000000.0)*_tmp130 + (3583449.0/2116000000.0)*_tmp131 + (3583449.0/2116000000.0)*_tmp132 + _tmp133*_tmp97 + _tmp133*_tmp98 + _tmp133*_tmp99 + _tmp134*_tmp92 + _tmp134*_tmp95 + _tmp134*_tmp96 - _tmp135*_tmp97 - _tmp135*_tmp98 - _tmp136*_tmp71 + (83427634273.0/13225000000000.0)*_tmp137 + _tmp138*_tmp139 + _tmp138*_tmp140 - 83427634273.0/13225000000000.0*_tmp141 + (3989013.0/211600000.0)*_tmp2 + (32181.0/8464000.0)*_tmp28 + _tmp39*_tmp44 - _tmp39 - _tmp40*_tmp47 + _tmp40*_tmp74 - _tmp40*_tmp76 + (50691307781.0/4600000000000.0)*_tmp40 + _tmp43 - _tmp44*_tmp50 + _tmp44*_tmp71 + _tmp44*_tmp74 - _tmp44*_tmp76 + (786533363323.0/6612500000000.0)*_tmp44 - _tmp45*_tmp50 - _tmp45*_tmp55 + _tmp45*_tmp71 + _tmp45*_tmp74 + (1989566654309.0/52900000000000.0)*_tmp45 - 1989566654309.0/26450000000000.0*_tmp46 - _tmp48 - _tmp49*_tmp77 - _tmp49 - 3583449.0/8464000000.0*_tmp51 - 2611839.0/42320000.0*_tmp52 - 26673.0/1692800.0*_tmp53 + _tmp54*_tmp64 + (452817.0/66125000.0)*_tmp54 + _tmp55 + _tmp56*_tmp64 + (8138161.0/529000000.0)*_tmp56 - 9150333.0/423200000.0*_tmp57 - 2970117.0/846400000.0*_tmp58 - 452817.0/33062500.0*_tmp59 - 51.0/8464.0*_tmp60 + (26673.0/1692800.0)*_tmp61 + (32181.0/8464000.0)*_tmp63 + (9150333.0/423200000.0)*_tmp66 + (51851887.0/846400000.0)*_tmp67 + (50691307781.0/1150000000000.0)*_tmp68 - _tmp69*_tmp92 - _tmp69*_tmp95 - _tmp69*_tmp96 + _tmp70*_tmp77 + _tmp70 - 83427634273.0/13225000000000.0*_tmp75 - 3583449.0/2116000000.0*_tmp78 - 32181.0/8464000.0*_tmp79 - 32181.0/8464000.0*_tmp81 - 4707.0/846400.0*_tmp82 + (4707.0/846400.0)*_tmp84 + (26673.0/1692800.0)*_tmp86 + (2970117.0/423200000.0)*_tmp87 + (2970117.0/846400000.0)*_tmp88 + (2970117.0/846400000.0)*_tmp90 + (50691307781.0/2300000000000.0)*_tmp92 + (50691307781.0/2300000000000.0)*_tmp95 + (1989566654309.0/26450000000000.0)*_tmp96 - 50691307781.0/1150000000000.0*_tmp97 - 50691307781.0/1150000000000.0*_tmp98 - 50691307781.0/1150000000000.0*_tmp99;
    const double _tmp143 = _tmp142 - 84359757.0/4232000000.0*m_wrist_3_link - 341294285207983.0/1058000000000000.0;
    const double _tmp144 = _tmp142 - 63199757.0/4232000000.0*m_wrist_3_link - 109560545207983.0/1058000000000000.0;
    const double _tmp145 = (1329671.0/20000000.0)*_tmp0;
    const double _tmp146 = (870613.0/4000000.0)*_tmp4;
    const double _tmp147 = (2183.0/400000.0)*_tmp6;
    const double _tmp148 = (3050111.0/40000000.0)*_tmp9;
    const double _tmp149 = (17.0/800.0)*_tmp12;
    const double _tmp150 = (1569.0/80000.0)*_tmp19;
    const double _tmp151 = (1893.0/400000.0)*_tmp26;
    const double _tmp152 = (1893.0/400000.0)*_tmp11;
    const double _tmp153 = (51851887.0/184000000.0)*_tmp8;
    const double _tmp154 = (83427634273.0/23000000000000.0)*_tmp42;
    const double _tmp155 = (83427634273.0/11500000000000.0)*_tmp42;
    const double _tmp156 = _tmp155*_tmp45;
    const double _tmp157 = _tmp155*_tmp44;
    const double _tmp158 = (50691307781.0/500000000000.0)*_tmp40;
    const double _tmp159 = (2970117.0/184000000.0)*_tmp25;
    const double _tmp160 = (3583449.0/920000000.0)*_tmp40;
    const double _tmp161 = (83427634273.0/5750000000000.0)*_tmp42;
    const double _tmp162 = _tmp161*_tmp40;
    const double _tmp163 = _tmp154*_tmp73;
    const double _tmp164 = (5679.0/1840000.0)*_tmp6;
    const double _tmp165 = _tmp68*_tmp73;
    const double _tmp166 = (83427634273.0/11500000000000.0)*_tmp114;
    const double _tmp167 = (83427634273.0/5750000000000.0)*_tmp45;
    const double _tmp168 = (83427634273.0/5750000000000.0)*_tmp44;
    const double _tmp169 = (83427634273.0/5750000000000.0)*_tmp40;
    const double _tmp170 = (83427634273.0/2875000000000.0)*_tmp42;
    const double _tmp171 = _tmp155*_tmp73;
    const double _tmp172 = _tmp161*_tmp73;
    const double _tmp173 = (83427634273.0/2875000000000.0)*_tmp40;
    const double _tmp174 = -3583449.0/920000000.0*_tmp100 - 3583449.0/920000000.0*_tmp102 - 2970117.0/92000000.0*_tmp103 - 2970117.0/92000000.0*_tmp104 - 32181.0/1840000.0*_tmp105 - 5679.0/1840000.0*_tmp106 + (5679.0/1840000.0)*_tmp107 + (6549.0/1840000.0)*_tmp11 + (32181.0/1840000.0)*_tmp110 + (452817.0/7187500.0)*_tmp111 + _tmp117*_tmp166 + _tmp119*_tmp166 - _tmp123*_tmp167 - _tmp123*_tmp168 + (83427634273.0/11500000000000.0)*_tmp123 - _tmp125*_tmp167 - _tmp125*_tmp169 - _tmp127*_tmp168 - _tmp127*_tmp169 - 2970117.0/92000000.0*_tmp129 + (3583449.0/460000000.0)*_tmp130 + (3583449.0/460000000.0)*_tmp131 + (3583449.0/460000000.0)*_tmp132 - _tmp136*_tmp162 + (83427634273.0/2875000000000.0)*_tmp137 + _tmp139*_tmp173 + _tmp140*_tmp173 - 83427634273.0/2875000000000.0*_tmp141 + _tmp153*_tmp44 - _tmp153 + _tmp154 - _tmp155*_tmp40 - _tmp155*_tmp46*_tmp73 - _tmp156*_tmp77 - _tmp156 - _tmp157*_tmp77 - _tmp157 - _tmp158*_tmp44 - _tmp158*_tmp45 - _tmp159*_tmp45 + _tmp159 + _tmp160*_tmp54 + _tmp160*_tmp56 + _tmp161*_tmp165 + _tmp161*_tmp46 - _tmp161*_tmp92 - _tmp161*_tmp95 - _tmp161*_tmp96 + _tmp162*_tmp44 + _tmp162*_tmp45 + _tmp163*_tmp40 + _tmp163*_tmp44 + _tmp163*_tmp45 + _tmp164*_tmp33 + _tmp164*_tmp37 + _tmp170*_tmp97 + _tmp170*_tmp98 + _tmp170*_tmp99 + _tmp171*_tmp92 + _tmp171*_tmp95 + _tmp171*_tmp96 - _tmp172*_tmp97 - _tmp172*_tmp98 + (3989013.0/92000000.0)*_tmp2 + (32181.0/1840000.0)*_tmp28 + (50691307781.0/1000000000000.0)*_tmp40 + (786533363323.0/1437500000000.0)*_tmp44 + (1989566654309.0/11500000000000.0)*_tmp45 - 1989566654309.0/5750000000000.0*_tmp46 - 3583449.0/1840000000.0*_tmp51 - 2611839.0/18400000.0*_tmp52 - 26673.0/368000.0*_tmp53 + (452817.0/14375000.0)*_tmp54 + (8138161.0/115000000.0)*_tmp56 - 9150333.0/184000000.0*_tmp57 - 2970117.0/184000000.0*_tmp58 - 452817.0/7187500.0*_tmp59 - 51.0/3680.0*_tmp60 + (26673.0/368000.0)*_tmp61 + (32181.0/1840000.0)*_tmp63 + (9150333.0/184000000.0)*_tmp66 + (51851887.0/184000000.0)*_tmp67 + (50691307781.0/250000000000.0)*_tmp68 - 83427634273.0/2875000000000.0*_tmp75 - 3583449.0/460000000.0*_tmp78 - 32181.0/1840000.0*_tmp79 - 32181.0/1840000.0*_tmp81 - 4707.0/368000.0*_tmp82 + (4707.0/368000.0)*_tmp84 + (26673.0/368000.0)*_tmp86 + (2970117.0/92000000.0)*_tmp87 + (2970117.0/184000000.0)*_tmp88 + (2970117.0/184000000.0)*_tmp90 + (50691307781.0/500000000000.0)*_tmp92 + (50691307781.0/500000000000.0)*_tmp95 + (1989566654309.0/5750000000000.0)*_tmp96 - 50691307781.0/250000000000.0*_tmp97 - 50691307781.0/250000000000.0*_tmp98 - 50691307781.0/250000000000.0*_tmp99 - 69279757.0/920000000.0*m_wrist_3_link - 1476289985413.0/2300000000000.0;
    const double _tmp175 = -_tmp145 - _tmp146 - _tmp147 - _tmp148 - _tmp149 - _tmp150 - _tmp151 + _tmp152*_tmp33 + _tmp152*_tmp37 + (3050111.0/40000000.0)*_tmp17 + _tmp174 + (1569.0/80000.0)*_tmp22 + (1893.0/400000.0)*_tmp29;
    const double _tmp176 = (870613.0/4000000.0)*_tmp65;
    const double _tmp177 = (17.0/800.0)*_tmp83;
    const double _tmp178 = _tmp0*_tmp32;
    const double _tmp179 = (3050111.0/40000000.0)*_tmp178;
    const double _tmp180 = _tmp14*_tmp52;
    const double _tmp181 = (3050111.0/40000000.0)*_tmp180;
    const double _tmp182 = (1569.0/80000.0)*_tmp6;
    const double _tmp183 = _tmp182*_tmp32;
    const double _tmp184 = _tmp182*_tmp36;
    const double _tmp185 = (1893.0/400000.0)*_tmp31*_tmp82;
    const double _tmp186 = (4132419.0/1840000000.0)*_tmp25;
    const double _tmp187 = _tmp2*_tmp32;
    const double _tmp188 = (5679.0/1840000.0)*_tmp25;
    const double _tmp189 = _tmp14*_tmp4;
    const double _tmp190 = _tmp154*_tmp72;
    const double _tmp191 = _tmp113*_tmp190;
    const double _tmp192 = (83427634273.0/23000000000000.0)*_tmp72;
    const double _tmp193 = _tmp113*_tmp31;
    const double _tmp194 = _tmp190*_tmp193;
    const double _tmp195 = _tmp112*_tmp121;
    const double _tmp196 = _tmp192*_tmp195;
    const double _tmp197 = _tmp120*_tmp15;
    const double _tmp198 = _tmp116*_tmp192*_tmp197 - _tmp118*_tmp120*_tmp192*_tmp8 - _tmp14*_tmp191*_tmp94 - 4132419.0/1840000000.0*_tmp14*_tmp89 - _tmp186*_tmp32 - _tmp186*_tmp36 + _tmp187*_tmp188 + _tmp188*_tmp189 - 5679.0/1840000.0*_tmp19*_tmp31 + _tmp191*_tmp3*_tmp91 + _tmp194*_tmp32 + _tmp194*_tmp36 + _tmp196*_tmp32 + _tmp196*_tmp36 + (5679.0/1840000.0)*_tmp21*_tmp80 + (4132419.0/1840000000.0)*_tmp53*_tmp93;
    const double _tmp199 = -1893.0/400000.0*_tmp0*_tmp14*_tmp15*_tmp31*m_wrist_3_link - 1893.0/400000.0*_tmp0*_tmp14*_tmp24*_tmp3*m_wrist_3_link - 1893.0/400000.0*_tmp0*_tmp15*_tmp24*_tmp8*m_wrist_3_link + _tmp185 + _tmp198;
    const double _tmp200 = (4707.0/368000.0)*_tmp11;
    const double _tmp201 = (3425127.0/368000000.0)*_tmp109 - 9150333.0/184000000.0*_tmp187 - 9150333.0/184000000.0*_tmp189 - _tmp200*_tmp32 - _tmp200*_tmp36 + (2763914083.0/184000000000.0)*_tmp32 + (3425127.0/368000000.0)*_tmp36*m_wrist_3_link + (2763914083.0/184000000000.0)*_tmp36;
    const double _tmp202 = _tmp179 + _tmp181 + _tmp183 + _tmp184 + _tmp199 + _tmp201;
    const double _tmp203 = (69527437.0/800000000.0)*_tmp15 - 2611839.0/18400000.0*_tmp16 - 51.0/3680.0*_tmp21 + (37111.0/3680000.0)*_tmp85;
    const double _tmp204 = -_tmp176 - _tmp177 - _tmp202 - _tmp203;
    const double _tmp205 = -_tmp202;
    const double _tmp206 = -_tmp199;
    const double _tmp207 = elbow + shoulder_lift + wrist_1;
    const double _tmp208 = nhgen_sin(_tmp207);
    const double _tmp209 = 2*wrist_3;
    const double _tmp210 = nhgen_sin(_tmp209);
    const double _tmp211 = nhgen_cos(_tmp209);
    const double _tmp212 = nhgen_cos(_tmp207);
    const double _tmp213 = _tmp212*(83427634273*_tmp211 + 2448992365727);
    const double _tmp214 = -83427634273.0/46000000000000.0*_tmp113*_tmp208*_tmp210 + (1.0/46000000000000.0)*_tmp213;
    const double _tmp215 = _tmp208*_tmp72;
    const double _tmp216 = (3725320249.0/1000000000000.0)*_tmp215;
    const double _tmp217 = (1569.0/80000.0)*_tmp14*_tmp15*_tmp2*m_wrist_3_link + (3050111.0/40000000.0)*_tmp14*_tmp15*_tmp2 + (1893.0/400000.0)*_tmp14*_tmp2*_tmp3*_tmp31*m_wrist_3_link - _tmp145 - _tmp146 - _tmp147 - _tmp148 - _tmp149 + (1893.0/400000.0)*_tmp15*_tmp2*_tmp31*_tmp8*m_wrist_3_link - _tmp150 - _tmp151 - _tmp174 + (1893.0/400000.0)*_tmp2*_tmp24*_tmp3*_tmp8*m_wrist_3_link;
    const double _tmp218 = (1893.0/400000.0)*_tmp25;
    const double _tmp219 = _tmp178*_tmp218 + _tmp180*_tmp218 - _tmp185 + _tmp198 + (1893.0/400000.0)*_tmp80*_tmp83;
    const double _tmp220 = -_tmp179 - _tmp181 - _tmp183 - _tmp184 + _tmp201 + _tmp219;
    const double _tmp221 = -_tmp176 - _tmp177 + _tmp203 + _tmp220;
    const double _tmp222 = -_tmp214;
    const double _tmp223 = -_tmp216;
    const double _tmp224 = (2970117.0/40000000.0)*_tmp25;
    const double _tmp225 = (83427634273.0/5000000000000.0)*_tmp42;
    const double _tmp226 = (32181.0/400000.0)*_tmp63;
    const double _tmp227 = (32181.0/400000.0)*_tmp28;
    const double _tmp228 = (51851887.0/40000000.0)*_tmp8;
    const double _tmp229 = (3583449.0/200000000.0)*_tmp40;
    const double _tmp230 = (83427634273.0/2500000000000.0)*_tmp114;
    const double _tmp231 = (83427634273.0/1250000000000.0)*_tmp42;
    const double _tmp232 = _tmp231*_tmp40;
    const double _tmp233 = _tmp225*_tmp73;
    const double _tmp234 = (83427634273.0/625000000000.0)*_tmp42;
    const double _tmp235 = (83427634273.0/2500000000000.0)*_tmp42*_tmp73;
    const double _tmp236 = (83427634273.0/625000000000.0)*_tmp40;
    const double _tmp237 = 51655237500*_tmp62;
    const double _tmp238 = 83427634273*_tmp72;
    const double _tmp239 = _tmp238*_tmp41;
    const double _tmp240 = _tmp239*(-_tmp120 + _tmp122);
    const double _tmp241 = (1.0/5000000000000.0)*_tmp8;
    const double _tmp242 = 214070437500*m_wrist_3_link;
    const double _tmp243 = 51655237500*_tmp25;
    const double _tmp244 = _tmp195*_tmp238;
    const double _tmp245 = _tmp238*_tmp42;
    const double _tmp246 = _tmp193*_tmp245;
    const double _tmp247 = _tmp113*_tmp245;
    const double _tmp248 = (1.0/5000000000000.0)*_tmp14*(_tmp197*_tmp239 + _tmp242*_tmp3 - _tmp243*_tmp3 + _tmp244*_tmp3 + _tmp247*_tmp93 - _tmp247*_tmp94 + 345489260375*_tmp3 - 51655237500*_tmp89);
    const double _tmp249 = (1.0/5000000000000.0)*_tmp15*(_tmp242*_tmp8 - _tmp243*_tmp8 + _tmp244*_tmp8 + _tmp246*_tmp8 + 345489260375*_tmp8 + 231943750000*m_wrist_3_link + 1998913813750) + _tmp241*_tmp3*(_tmp237 + _tmp240) + _tmp248;
    const double _tmp250 = _tmp241*(_tmp15*(_tmp242 - _tmp243 + _tmp244 + _tmp246 + 345489260375) + _tmp237*_tmp3 + _tmp240*_tmp3) + _tmp248;
    const double _tmp251 = (83427634273.0/20000000000000.0)*_tmp208*nhgen_sin(2*wrist_2);
    const double _tmp252 = _tmp210*_tmp72;
    const double _tmp253 = -_tmp211*_tmp251 + (1.0/10000000000000.0)*_tmp212*(-83427634273*_tmp252 + 103310475000*m_wrist_3_link) + _tmp251;
    const double _tmp254 = (83427634273.0/10000000000000.0)*_tmp113*_tmp208*_tmp210 - 1.0/10000000000000.0*_tmp213;
    const double _tmp255 = -85682365727.0/5000000000000.0*_tmp215;
    const double _tmp256 = -_tmp224 + _tmp233;
    const double _tmp257 = (32181.0/800000.0)*_tmp28;
    const double _tmp258 = (32181.0/800000.0)*_tmp63;
    const double _tmp259 = _tmp256 + (32563737.0/200000000.0)*m_wrist_3_link + 1007779537673.0/1250000000000.0;
    const double _tmp260 = -_tmp257 - _tmp258 + _tmp259 + (26673.0/160000.0)*_tmp53 + (51851887.0/80000000.0)*_tmp8;
    const double _tmp261 = (2970117.0/80000000.0)*_tmp25;
    const double _tmp262 = -_tmp257 - _tmp258 - _tmp261 + (83427634273.0/5000000000000.0)*_tmp42*_tmp73 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp263 = (83427634273.0/10000000000000.0)*_tmp252;
    const double _tmp264 = (85682365727.0/5000000000000.0)*_tmp113;
    const double _tmp265 = _tmp233 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp266 = -_tmp261 + _tmp265;
    /* Outputs */
    double _blk_out[64] = {0.0};
    _blk_out[0] = _tmp1 + _tmp10 + _tmp13 - _tmp143 - _tmp18 + _tmp20 - _tmp23 + _tmp27 - _tmp30 - _tmp35 - _tmp38 + _tmp5 + _tmp7;
    _blk_out[1] = _tmp144;
    _blk_out[2] = _tmp175;
    _blk_out[3] = _tmp204;
    _blk_out[4] = _tmp205;
    _blk_out[5] = _tmp206;
    _blk_out[6] = _tmp214;
    _blk_out[7] = _tmp216;
    _blk_out[8] = _tmp144;
    _blk_out[9] = -_tmp1 - _tmp10 - _tmp13 - _tmp143 + _tmp18 - _tmp20 + _tmp23 - _tmp27 + _tmp30 + _tmp35 + _tmp38 - _tmp5 - _tmp7;
    _blk_out[10] = _tmp217;
    _blk_out[11] = _tmp221;
    _blk_out[12] = _tmp220;
    _blk_out[13] = _tmp219;
    _blk_out[14] = _tmp222;
    _blk_out[15] = _tmp223;
    _blk_out[16] = _tmp175;
    _blk_out[17] = _tmp217;
    _blk_out[18] = -32181.0/400000.0*_tmp110 - 452817.0/1562500.0*_tmp111 + (83427634273.0/625000000000.0)*_tmp112*_tmp113*_tmp14*_tmp15*_tmp24*_tmp3*_tmp31*_tmp41*_tmp8 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp14*_tmp40*_tmp41*_tmp8 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp14*_tmp41*_tmp44*_tmp8 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp15*_tmp3*_tmp40*_tmp41 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp15*_tmp3*_tmp41*_tmp45 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp24*_tmp31*_tmp41*_tmp44 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp24*_tmp31*_tmp41*_tmp45 - _tmp117*_tmp230 - _tmp119*_tmp230 - 83427634273.0/2500000000000.0*_tmp123 - 3583449.0/100000000.0*_tmp130 - 3583449.0/100000000.0*_tmp131 - 3583449.0/100000000.0*_tmp132 - 83427634273.0/625000000000.0*_tmp137 - _tmp139*_tmp236 + (2970117.0/20000000.0)*_tmp14*_tmp15*_tmp24*_tmp3*_tmp8*m_wrist_3_link + (32181.0/400000.0)*_tmp14*_tmp15*_tmp24*_tmp3*m_wrist_3_link + (83427634273.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp40*_tmp42*_tmp73*_tmp8 + (1165900078963.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp40*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp42*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp42*_tmp44*_tmp73*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp42*_tmp8 + (1165900078963.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp44*_tmp8 + (3583449.0/200000000.0)*_tmp14*_tmp24*_tmp31*_tmp8*m_wrist_3_link + (2970117.0/20000000.0)*_tmp14*_tmp31*_tmp44*_tmp8*m_wrist_3_link + (32181.0/400000.0)*_tmp14*_tmp31*_tmp44*m_wrist_3_link - _tmp140*_tmp236 + (83427634273.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp42*_tmp45*_tmp73 + (83427634273.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp42 + (1165900078963.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp45 + (3583449.0/200000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*m_wrist_3_link + (2970117.0/20000000.0)*_tmp15*_tmp3*_tmp31*_tmp45*m_wrist_3_link - _tmp165*_tmp231 - _tmp224 - _tmp225 - _tmp226 - _tmp227 - _tmp228*_tmp44 - _tmp229*_tmp54 - _tmp229*_tmp56 - _tmp231*_tmp46 - _tmp232*_tmp44 - _tmp232*_tmp45 - _tmp233*_tmp40 - _tmp233*_tmp44 - _tmp233*_tmp45 - _tmp234*_tmp97 - _tmp234*_tmp98 - _tmp234*_tmp99 - _tmp235*_tmp92 - _tmp235*_tmp95 - _tmp235*_tmp96 + (32181.0/400000.0)*_tmp24*_tmp44*_tmp8*m_wrist_3_link + (2970117.0/40000000.0)*_tmp24*_tmp44*m_wrist_3_link + (2970117.0/40000000.0)*_tmp24*_tmp45*m_wrist_3_link + (83427634273.0/625000000000.0)*_tmp40*_tmp42*_tmp44*_tmp45 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42*_tmp44*_tmp73 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42*_tmp45*_tmp73 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42 + (3583449.0/100000000.0)*_tmp40*_tmp44*_tmp45*m_wrist_3_link + (1165900078963.0/2500000000000.0)*_tmp40*_tmp44 + (1165900078963.0/2500000000000.0)*_tmp40*_tmp45 + (3583449.0/400000000.0)*_tmp40*m_wrist_3_link - 1165900078963.0/5000000000000.0*_tmp40 + (83427634273.0/2500000000000.0)*_tmp42*_tmp44*_tmp45*_tmp73 + (83427634273.0/2500000000000.0)*_tmp42*_tmp44 + (83427634273.0/2500000000000.0)*_tmp42*_tmp45 + (452817.0/1562500.0)*_tmp44*_tmp45*m_wrist_3_link + (1989566654309.0/1250000000000.0)*_tmp44*_tmp45 - 786533363323.0/312500000000.0*_tmp44 - 1989566654309.0/2500000000000.0*_tmp45 - 452817.0/3125000.0*_tmp54 - 8138161.0/25000000.0*_tmp56 - 26673.0/80000.0*_tmp61 - 51851887.0/40000000.0*_tmp67 - 1165900078963.0/1250000000000.0*_tmp68 + (26673.0/80000.0)*_tmp8*m_wrist_3_link + (51851887.0/40000000.0)*_tmp8 - 26673.0/80000.0*_tmp86 - 2970117.0/20000000.0*_tmp87 - 2970117.0/40000000.0*_tmp88 - 2970117.0/40000000.0*_tmp90 - 1165900078963.0/2500000000000.0*_tmp92 - 1165900078963.0/2500000000000.0*_tmp95 - 1989566654309.0/1250000000000.0*_tmp96 + (69279757.0/200000000.0)*m_wrist_3_link + 1476289985413.0/500000000000.0;
    _blk_out[19] = _tmp249;
    _blk_out[20] = _tmp250;
    _blk_out[21] = _tmp253;
    _blk_out[22] = _tmp254;
    _blk_out[23] = _tmp255;
    _blk_out[24] = _tmp204;
    _blk_out[25] = _tmp221;
    _blk_out[26] = _tmp249;
    _blk_out[27] = -_tmp226 - _tmp227 + _tmp228 + _tmp256 + (26673.0/80000.0)*_tmp53 + (68688737.0/200000000.0)*m_wrist_3_link + 6356027827621.0/2500000000000.0;
    _blk_out[28] = _tmp260;
    _blk_out[29] = _tmp262;
    _blk_out[30] = _tmp263;
    _blk_out[31] = _tmp264;
    _blk_out[32] = _tmp205;
    _blk_out[33] = _tmp220;
    _blk_out[34] = _tmp250;
    _blk_out[35] = _tmp260;
    _blk_out[36] = _tmp259;
    _blk_out[37] = _tmp266;
    _blk_out[38] = _tmp263;
    _blk_out[39] = _tmp264;
    _blk_out[40] = _tmp206;
    _blk_out[41] = _tmp219;
    _blk_out[42] = _tmp253;
    _blk_out[43] = _tmp262;
    _blk_out[44] = _tmp266;
    _blk_out[45] = _tmp265;
    _blk_out[46] = _tmp263;
    _blk_out[47] = _tmp264;
    _blk_out[48] = _tmp214;
    _blk_out[49] = _tmp222;
    _blk_out[50] = _tmp254;
    _blk_out[51] = _tmp263;
    _blk_out[52] = _tmp263;
    _blk_out[53] = _tmp263;
    _blk_out[54] = (83427634273.0/5000000000000.0)*(_tmp112*_tmp112) + 1182782365727.0/5000000000000.0;
    _blk_out[56] = _tmp216;
    _blk_out[57] = _tmp223;
    _blk_out[58] = _tmp255;
    _blk_out[59] = _tmp264;
    _blk_out[60] = _tmp264;
    _blk_out[61] = _tmp264;
    _blk_out[63] = 85682365727.0/5000000000000.0;
    /* Total ops: 1532 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
    _out[19 * _ld] = _blk_out[19];
    _out[20 * _ld] = _blk_out[20];
    _out[21 * _ld] = _blk_out[21];
    _out[22 * _ld] = _blk_out[22];
    _out[23 * _ld] = _blk_out[23];
    _out[24 * _ld] = _blk_out[24];
    _out[25 * _ld] = _blk_out[25];
    _out[26 * _ld] = _blk_out[26];
    _out[27 * _ld] = _blk_out[27];
    _out[28 * _ld] = _blk_out[28];
    _out[29 * _ld] = _blk_out[29];
    _out[30 * _ld] = _blk_out[30];
    _out[31 * _ld] = _blk_out[31];
    _out[32 * _ld] = _blk_out[32];
    _out[33 * _ld] = _blk_out[33];
    _out[34 * _ld] = _blk_out[34];
    _out[35 * _ld] = _blk_out[35];
    _out[36 * _ld] = _blk_out[36];
    _out[37 * _ld] = _blk_out[37];
    _out[38 * _ld] = _blk_out[38];
    _out[39 * _ld] = _blk_out[39];
    _out[40 * _ld] = _blk_out[40];
    _out[41 * _ld] = _blk_out[41];
    _out[42 * _ld] = _blk_out[42];
    _out[43 * _ld] = _blk_out[43];
    _out[44 * _ld] = _blk_out[44];
    _out[45 * _ld] = _blk_out[45];
    _out[46 * _ld] = _blk_out[46];
    _out[47 * _ld] = _blk_out[47];
    _out[48 * _ld] = _blk_out[48];
    _out[49 * _ld] = _blk_out[49];
    _out[50 * _ld] = _blk_out[50];
    _out[51 * _ld] = _blk_out[51];
    _out[52 * _ld] = _blk_out[52];
    _out[53 * _ld] = _blk_out[53];
    _out[54 * _ld] = _blk_out[54];
    _out[55 * _ld] = _blk_out[55];
    _out[56 * _ld] = _blk_out[56];
    _out[57 * _ld] = _blk_out[57];
    _out[58 * _ld] = _blk_out[58];
    _out[59 * _ld] = _blk_out[59];
    _out[60 * _ld] = _blk_out[60];
    _out[61 * _ld] = _blk_out[61];
    _out[62 * _ld] = _blk_out[62];
    _out[63 * _ld] = _blk_out[63];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_reduced_mass_matrix(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_reduced_mass_matrix(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void mobile_ur5_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 11, out);
}

void mobile_ur5_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[64 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 64; ++j)
                out[(i0 + l) * 64 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {8, 8}, 64, 1532,
};

const nhgen_kernel_meta *mobile_ur5_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    const double wrist_3_dot = _eta[7 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    /* Intermediate terms (524) */
    const double _tmp0 = 2*wrist_3;
    const double _tmp1 = nhgen_sin(_tmp0);
    const double _tmp2 = _tmp1*(wrist_2_dot*wrist_2_dot);
    const double _tmp3 = elbow + shoulder_lift;
    const double _tmp4 = _tmp3 + wrist_1;
    const double _tmp5 = nhgen_sin(_tmp4);
    const double _tmp6 = nhgen_sin(wrist_2);
    const double _tmp7 = _tmp5*_tmp6;
    const double _tmp8 = (83427634273.0/46000000000000.0)*_tmp2*_tmp7;
    const double _tmp9 = (1.0/46000000000000.0)*elbow_dot;
    const double _tmp10 = 2*wrist_2;
    const double _tmp11 = nhgen_cos(_tmp10);
    const double _tmp12 = nhgen_cos(_tmp0);
    const double _tmp13 = wrist_2 + wrist_3;
    const double _tmp14 = wrist_2 - wrist_3;
    const double _tmp15 = -83427634273*_tmp11*_tmp12 + 166855268546*nhgen_cos(_tmp13)*nhgen_cos(_tmp14) + 2448992365727;
    const double _tmp16 = _tmp5*wrist_2_dot;
    const double _tmp17 = -_tmp15*_tmp16;
    const double _tmp18 = (1.0/46000000000000.0)*shoulder_lift_dot;
    const double _tmp19 = (1.0/46000000000000.0)*wrist_1_dot;
    const double _tmp20 = nhgen_sin(_tmp10);
    const double _tmp21 = 83427634273*_tmp1;
    const double _tmp22 = _tmp20*_tmp21*_tmp5;
    const double _tmp23 = -_tmp22;
    const double _tmp24 = 83427634273*_tmp12;
    const double _tmp25 = nhgen_cos(_tmp4);
    const double _tmp26 = 2*_tmp25*_tmp6;
    const double _tmp27 = _tmp23 + _tmp26*(_tmp24 + 85682365727);
    const double _tmp28 = (1.0/46000000000000.0)*wrist_3_dot;
    const double _tmp29 = _tmp27*_tmp28;
    const double _tmp30 = nhgen_cos(wrist_2);
    const double _tmp31 = _tmp30*_tmp5;
    const double _tmp32 = _tmp21*_tmp25 + _tmp24*_tmp31;
    const double _tmp33 = -85682365727*_tmp30*_tmp5 + _tmp32;
    const double _tmp34 = wrist_2_dot*wrist_3_dot;
    const double _tmp35 = (1.0/23000000000000.0)*_tmp34;
    const double _tmp36 = nhgen_sin(shoulder_pan);
    const double _tmp37 = 109150*m_wrist_3_link + 1329671;
    const double _tmp38 = nhgen_cos(shoulder_pan);
    const double _tmp39 = 85000*m_wrist_3_link + 870613;
    const double _tmp40 = nhgen_cos(shoulder_lift);
    const double _tmp41 = _tmp38*_tmp40;
    const double _tmp42 = _tmp39*_tmp41;
    const double _tmp43 = nhgen_cos(_tmp3);
    const double _tmp44 = 784500*m_wrist_3_link;
    const double _tmp45 = _tmp44 + 3050111;
    const double _tmp46 = _tmp43*_tmp45;
    const double _tmp47 = _tmp38*_tmp46;
    const double _tmp48 = -2*_tmp36*_tmp37 - 189300*_tmp38*_tmp5*m_wrist_3_link + 10*_tmp42 + _tmp47 + 300000*m_wrist_3_link + 4241800;
    const double _tmp49 = left_wheel_dot*right_wheel_dot;
    const double _tmp50 = (1.0/423200000.0)*_tmp48*_tmp49;
    const double _tmp51 = (right_wheel_dot*right_wheel_dot);
    const double _tmp52 = -1.0/423200000.0*_tmp48;
    const double _tmp53 = 46*_tmp36*_tmp37;
    const double _tmp54 = 230*_tmp42;
    const double _tmp55 = 23*_tmp47;
    const double _tmp56 = _tmp5*m_wrist_3_link;
    const double _tmp57 = 4353900*_tmp38*_tmp56;
    const double _tmp58 = _tmp37*_tmp38;
    const double _tmp59 = _tmp36*_tmp40;
    const double _tmp60 = 15*_tmp36*_tmp46 - 2839500*_tmp36*_tmp56 + 150*_tmp39*_tmp59 + 30*_tmp58;
    const double _tmp61 = _tmp53 - _tmp54 - _tmp55 + _tmp57 + _tmp60;
    const double _tmp62 = (1.0/2116000000.0)*shoulder_pan_dot;
    const double _tmp63 = _tmp62*left_wheel_dot;
    const double _tmp64 = _tmp62*right_wheel_dot;
    const double _tmp65 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp66 = (1.0/920000000.0)*_tmp65;
    const double _tmp67 = (1.0/11500000000000.0)*elbow_dot;
    const double _tmp68 = nhgen_sin(wrist_1);
    const double _tmp69 = nhgen_sin(elbow);
    const double _tmp70 = _tmp69*m_wrist_3_link;
    const double _tmp71 = _tmp68*_tmp70;
    const double _tmp72 = nhgen_sin(shoulder_lift);
    const double _tmp73 = _tmp38*_tmp72;
    const double _tmp74 = 108847500000*_tmp73;
    const double _tmp75 = _tmp71*_tmp74;
    const double _tmp76 = 108847500000*_tmp41;
    const double _tmp77 = nhgen_cos(elbow);
    const double _tmp78 = _tmp77*m_wrist_3_link;
    const double _tmp79 = _tmp68*_tmp78;
    const double _tmp80 = nhgen_cos(wrist_1);
    const double _tmp81 = _tmp80*m_wrist_3_link;
    const double _tmp82 = _tmp77*_tmp81;
    const double _tmp83 = _tmp69*_tmp81;
    const double _tmp84 = _tmp74*_tmp82 - _tmp75 + _tmp76*_tmp79 + _tmp76*_tmp83;
    const double _tmp85 = 51655237500*m_wrist_3_link;
    const double _tmp86 = _tmp68*_tmp72;
    const double _tmp87 = _tmp69*_tmp85*_tmp86;
    const double _tmp88 = _tmp40*_tmp68;
    const double _tmp89 = _tmp77*_tmp88;
    const double _tmp90 = _tmp85*_tmp89;
    const double _tmp91 = _tmp80*_tmp85;
    const double _tmp92 = _tmp72*_tmp77;
    const double _tmp93 = _tmp91*_tmp92;
    const double _tmp94 = _tmp40*_tmp91;
    const double _tmp95 = _tmp69*_tmp94;
    const double _tmp96 = _tmp40*m_wrist_3_link;
    const double _tmp97 = _tmp36*_tmp96;
    const double _tmp98 = _tmp77*_tmp97;
    const double _tmp99 = 70987500000*_tmp68;
    const double _tmp100 = _tmp98*_tmp99;
    const double _tmp101 = _tmp36*_tmp72;
    const double _tmp102 = 70987500000*_tmp101;
    const double _tmp103 = _tmp102*_tmp82;
    const double _tmp104 = _tmp69*_tmp97;
    const double _tmp105 = 70987500000*_tmp104*_tmp80;
    const double _tmp106 = _tmp102*_tmp71;
    const double _tmp107 = nhgen_sin(wrist_3);
    const double _tmp108 = (_tmp107*_tmp107);
    const double _tmp109 = 83427634273*_tmp108;
    const double _tmp110 = _tmp30*_tmp6;
    const double _tmp111 = _tmp109*_tmp110;
    const double _tmp112 = _tmp111*_tmp80;
    const double _tmp113 = _tmp112*_tmp40;
    const double _tmp114 = _tmp113*_tmp77;
    const double _tmp115 = nhgen_cos(wrist_3);
    const double _tmp116 = _tmp107*_tmp115;
    const double _tmp117 = 83427634273*_tmp116;
    const double _tmp118 = _tmp117*_tmp6;
    const double _tmp119 = _tmp118*_tmp89;
    const double _tmp120 = _tmp118*_tmp80;
    const double _tmp121 = _tmp120*_tmp92;
    const double _tmp122 = _tmp120*_tmp40*_tmp69;
    const double _tmp123 = _tmp111*_tmp77*_tmp86;
    const double _tmp124 = _tmp111*_tmp88;
    const double _tmp125 = _tmp124*_tmp69;
    const double _tmp126 = _tmp69*_tmp80;
    const double _tmp127 = _tmp111*_tmp126*_tmp72;
    const double _tmp128 = _tmp118*_tmp86;
    const double _tmp129 = _tmp128*_tmp69;
    const double _tmp130 = -_tmp100 - _tmp103 - _tmp105 + _tmp106 - _tmp114 - _tmp119 - _tmp121 - _tmp122 + _tmp123 + _tmp125 + _tmp127 + _tmp129 - _tmp87 + _tmp90 + _tmp93 + _tmp95;
    const double _tmp131 = _tmp130 + _tmp84;
    const double _tmp132 = _tmp131*wrist_1_dot;
    const double _tmp133 = (1.0/11500000000000.0)*shoulder_lift_dot;
    const double _tmp134 = (wrist_1_dot*wrist_1_dot);
    const double _tmp135 = (1.0/23000000000000.0)*_tmp134;
    const double _tmp136 = 1753813825000*_tmp77;
    const double _tmp137 = _tmp136*_tmp41;
    const double _tmp138 = 1753813825000*_tmp69;
    const double _tmp139 = 451087500000*_tmp78;
    const double _tmp140 = _tmp139*_tmp41;
    const double _tmp141 = -_tmp137 + _tmp138*_tmp73 - _tmp140 + 451087500000*_tmp70*_tmp73;
    const double _tmp142 = 345489260375*_tmp40;
    const double _tmp143 = _tmp142*_tmp77;
    const double _tmp144 = 345489260375*_tmp72;
    const double _tmp145 = _tmp144*_tmp69;
    const double _tmp146 = 1143791625000*_tmp69;
    const double _tmp147 = _tmp101*_tmp146;
    const double _tmp148 = 214070437500*_tmp96;
    const double _tmp149 = _tmp148*_tmp77;
    const double _tmp150 = 214070437500*_tmp72;
    const double _tmp151 = _tmp150*_tmp70;
    const double _tmp152 = 1143791625000*_tmp77;
    const double _tmp153 = _tmp152*_tmp59;
    const double _tmp154 = 294187500000*_tmp70;
    const double _tmp155 = _tmp101*_tmp154;
    const double _tmp156 = 294187500000*_tmp77;
    const double _tmp157 = _tmp156*_tmp97;
    const double _tmp158 = -_tmp143 + _tmp145 - _tmp147 - _tmp149 + _tmp151 + _tmp153 - _tmp155 + _tmp157;
    const double _tmp159 = _tmp131 + _tmp141 + _tmp158;
    const double _tmp160 = _tmp67*shoulder_lift_dot;
    const double _tmp161 = (elbow_dot*elbow_dot);
    const double _tmp162 = (1.0/23000000000000.0)*_tmp161;
    const double _tmp163 = (83427634273.0/52900000000000.0)*left_wheel_dot;
    const double _tmp164 = _tmp69*_tmp77;
    const double _tmp165 = _tmp115*_tmp164;
    const double _tmp166 = _tmp40*_tmp72;
    const double _tmp167 = _tmp115*_tmp166;
    const double _tmp168 = _tmp68*_tmp80;
    const double _tmp169 = _tmp115*_tmp168;
    const double _tmp170 = (_tmp69*_tmp69);
    const double _tmp171 = _tmp107*_tmp30;
    const double _tmp172 = _tmp170*_tmp171;
    const double _tmp173 = (_tmp72*_tmp72);
    const double _tmp174 = _tmp171*_tmp173;
    const double _tmp175 = (_tmp68*_tmp68);
    const double _tmp176 = 2*_tmp173;
    const double _tmp177 = 2*_tmp175;
    const double _tmp178 = 2*_tmp170;
    const double _tmp179 = 2*_tmp107;
    const double _tmp180 = _tmp164*_tmp30;
    const double _tmp181 = _tmp166*_tmp180;
    const double _tmp182 = _tmp168*_tmp179;
    const double _tmp183 = _tmp166*_tmp30;
    const double _tmp184 = _tmp173*_tmp175;
    const double _tmp185 = 4*_tmp184;
    const double _tmp186 = _tmp170*_tmp175;
    const double _tmp187 = _tmp170*_tmp173;
    const double _tmp188 = _tmp166*_tmp168;
    const double _tmp189 = 4*_tmp180;
    const double _tmp190 = _tmp107*_tmp168;
    const double _tmp191 = 4*_tmp183;
    const double _tmp192 = -_tmp107*_tmp166*_tmp175*_tmp189 + _tmp165*_tmp176 + _tmp165*_tmp177 - _tmp165*_tmp185 + 4*_tmp165*_tmp188 - _tmp165 + _tmp167*_tmp177 + _tmp167*_tmp178 - 4*_tmp167*_tmp186 - _tmp167 + _tmp169*_tmp176 + _tmp169*_tmp178 - 4*_tmp169*_tmp187 - _tmp169 - _tmp170*_tmp190*_tmp191 + _tmp171*_tmp175 - _tmp172*_tmp176 - _tmp172*_tmp177 + _tmp172*_tmp185 + _tmp172 - _tmp173*_tmp189*_tmp190 - _tmp174*_tmp177 + _tmp174 + _tmp179*_tmp181 + _tmp180*_tmp182 + _tmp182*_tmp183;
    const double _tmp193 = _tmp107*_tmp6;
    const double _tmp194 = -_tmp192*_tmp193;
    const double _tmp195 = _tmp194*wrist_2_dot;
    const double _tmp196 = (83427634273.0/52900000000000.0)*right_wheel_dot;
    const double _tmp197 = _tmp192*_tmp193;
    const double _tmp198 = _tmp197*wrist_2_dot;
    const double _tmp199 = (83427634273.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp200 = 5006024750000*_tmp41;
    const double _tmp201 = 488750000000*m_wrist_3_link;
    const double _tmp202 = _tmp201*_tmp41;
    const double _tmp203 = -1998913813750*_tmp40 + 3264798750000*_tmp59 - 231943750000*_tmp96 + 318750000000*_tmp97;
    const double _tmp204 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp205 = (1.0/23000000000000.0)*_tmp204;
    const double _tmp206 = _tmp168*_tmp30;
    const double _tmp207 = 2*_tmp116;
    const double _tmp208 = _tmp170*_tmp207;
    const double _tmp209 = _tmp173*_tmp207;
    const double _tmp210 = 2*_tmp108;
    const double _tmp211 = (_tmp6*_tmp6);
    const double _tmp212 = _tmp116*_tmp211;
    const double _tmp213 = _tmp170*_tmp212;
    const double _tmp214 = _tmp175*_tmp212;
    const double _tmp215 = 4*_tmp116;
    const double _tmp216 = _tmp175*_tmp215;
    const double _tmp217 = _tmp164*_tmp166;
    const double _tmp218 = _tmp168*_tmp215;
    const double _tmp219 = _tmp108*_tmp173;
    const double _tmp220 = _tmp108*_tmp175;
    const double _tmp221 = _tmp108*_tmp170;
    const double _tmp222 = 4*_tmp206;
    const double _tmp223 = _tmp116*_tmp187;
    const double _tmp224 = _tmp175*_tmp223;
    const double _tmp225 = _tmp173*_tmp211;
    const double _tmp226 = _tmp175*_tmp211;
    const double _tmp227 = 8*_tmp116;
    const double _tmp228 = _tmp207*_tmp211;
    const double _tmp229 = _tmp164*_tmp173;
    const double _tmp230 = _tmp168*_tmp229;
    const double _tmp231 = _tmp166*_tmp170;
    const double _tmp232 = _tmp168*_tmp231;
    const double _tmp233 = 8*_tmp108;
    const double _tmp234 = _tmp180*_tmp233;
    const double _tmp235 = 4*_tmp212;
    const double _tmp236 = _tmp116 + _tmp164*_tmp168*_tmp228 - _tmp164*_tmp218 - _tmp166*_tmp218 + _tmp170*_tmp216 + _tmp173*_tmp212 + _tmp173*_tmp216 - _tmp175*_tmp207 + _tmp175*_tmp217*_tmp227 - _tmp176*_tmp180 - _tmp176*_tmp206 - _tmp177*_tmp180 - _tmp177*_tmp183 - _tmp178*_tmp183 - _tmp178*_tmp206 - _tmp180*_tmp210 + _tmp180 - _tmp183*_tmp186*_tmp233 - _tmp183*_tmp210 + _tmp183 + _tmp184*_tmp189 - _tmp184*_tmp234 + _tmp185*_tmp213 + _tmp186*_tmp191 - _tmp187*_tmp206*_tmp233 + _tmp187*_tmp215 + _tmp187*_tmp222 - _tmp188*_tmp189 + _tmp188*_tmp228 + _tmp188*_tmp234 + _tmp189*_tmp219 + _tmp189*_tmp220 + _tmp191*_tmp220 + _tmp191*_tmp221 - _tmp206*_tmp210 + _tmp206 - _tmp208*_tmp225 - _tmp208*_tmp226 - _tmp208 - _tmp209*_tmp226 - _tmp209 + _tmp213 - 4*_tmp214*_tmp217 + _tmp214 - _tmp215*_tmp217 + _tmp217*_tmp228 + _tmp219*_tmp222 + _tmp221*_tmp222 - 8*_tmp224 + _tmp227*_tmp230 + _tmp227*_tmp232 - _tmp230*_tmp235 - _tmp232*_tmp235;
    const double _tmp237 = _tmp236*wrist_3_dot;
    const double _tmp238 = -_tmp236;
    const double _tmp239 = _tmp238*wrist_3_dot;
    const double _tmp240 = 108847500000*_tmp80*_tmp98;
    const double _tmp241 = 108847500000*_tmp101;
    const double _tmp242 = _tmp241*_tmp79;
    const double _tmp243 = 108847500000*_tmp104*_tmp68;
    const double _tmp244 = _tmp241*_tmp83;
    const double _tmp245 = _tmp70*_tmp77;
    const double _tmp246 = _tmp72*_tmp96;
    const double _tmp247 = 185632312500*_tmp81;
    const double _tmp248 = 371264625000*_tmp81;
    const double _tmp249 = _tmp170*_tmp248;
    const double _tmp250 = _tmp170*_tmp246;
    const double _tmp251 = _tmp173*_tmp245;
    const double _tmp252 = _tmp71*_tmp77;
    const double _tmp253 = _tmp246*_tmp68;
    const double _tmp254 = _tmp250*_tmp68;
    const double _tmp255 = 371264625000*_tmp252;
    const double _tmp256 = _tmp164*_tmp246;
    const double _tmp257 = _tmp256*_tmp80;
    const double _tmp258 = 201131250000*_tmp71;
    const double _tmp259 = _tmp173*_tmp258;
    const double _tmp260 = 201131250000*_tmp82;
    const double _tmp261 = _tmp173*_tmp260;
    const double _tmp262 = _tmp253*_tmp77;
    const double _tmp263 = 201131250000*_tmp262;
    const double _tmp264 = _tmp126*_tmp246;
    const double _tmp265 = 201131250000*_tmp264;
    const double _tmp266 = 1165900078963*_tmp168;
    const double _tmp267 = _tmp117*_tmp30;
    const double _tmp268 = _tmp68*_tmp81;
    const double _tmp269 = 44793112500*_tmp268;
    const double _tmp270 = 166855268546*_tmp108;
    const double _tmp271 = _tmp164*_tmp270;
    const double _tmp272 = _tmp166*_tmp270;
    const double _tmp273 = _tmp168*_tmp270;
    const double _tmp274 = 2331800157926*_tmp168;
    const double _tmp275 = _tmp170*_tmp274;
    const double _tmp276 = _tmp173*_tmp274;
    const double _tmp277 = 2331800157926*_tmp175;
    const double _tmp278 = _tmp164*_tmp277;
    const double _tmp279 = _tmp166*_tmp277;
    const double _tmp280 = _tmp168*_tmp187;
    const double _tmp281 = 4663600315852*_tmp280;
    const double _tmp282 = 4663600315852*_tmp175;
    const double _tmp283 = _tmp231*_tmp282;
    const double _tmp284 = _tmp229*_tmp282;
    const double _tmp285 = 333710537092*_tmp108;
    const double _tmp286 = _tmp231*_tmp285;
    const double _tmp287 = _tmp168*_tmp285;
    const double _tmp288 = _tmp170*_tmp287;
    const double _tmp289 = _tmp229*_tmp285;
    const double _tmp290 = _tmp173*_tmp287;
    const double _tmp291 = _tmp175*_tmp285;
    const double _tmp292 = _tmp164*_tmp291;
    const double _tmp293 = _tmp166*_tmp291;
    const double _tmp294 = 89586225000*_tmp268;
    const double _tmp295 = _tmp170*_tmp294;
    const double _tmp296 = _tmp173*_tmp294;
    const double _tmp297 = 89586225000*_tmp175;
    const double _tmp298 = _tmp245*_tmp297;
    const double _tmp299 = _tmp246*_tmp297;
    const double _tmp300 = _tmp109*_tmp211;
    const double _tmp301 = _tmp164*_tmp300;
    const double _tmp302 = _tmp166*_tmp300;
    const double _tmp303 = _tmp168*_tmp300;
    const double _tmp304 = 166855268546*_tmp30;
    const double _tmp305 = _tmp116*_tmp304;
    const double _tmp306 = _tmp170*_tmp305;
    const double _tmp307 = _tmp173*_tmp305;
    const double _tmp308 = _tmp175*_tmp305;
    const double _tmp309 = 333710537092*_tmp30;
    const double _tmp310 = _tmp223*_tmp309;
    const double _tmp311 = _tmp116*_tmp309;
    const double _tmp312 = _tmp186*_tmp311;
    const double _tmp313 = _tmp184*_tmp311;
    const double _tmp314 = _tmp211*_tmp270;
    const double _tmp315 = _tmp231*_tmp314;
    const double _tmp316 = _tmp211*_tmp273;
    const double _tmp317 = _tmp170*_tmp316;
    const double _tmp318 = _tmp229*_tmp314;
    const double _tmp319 = _tmp173*_tmp316;
    const double _tmp320 = _tmp226*_tmp271;
    const double _tmp321 = _tmp226*_tmp272;
    const double _tmp322 = 179172450000*_tmp187*_tmp268;
    const double _tmp323 = 179172450000*_tmp175;
    const double _tmp324 = _tmp250*_tmp323;
    const double _tmp325 = _tmp251*_tmp323;
    const double _tmp326 = 667421074184*_tmp108;
    const double _tmp327 = _tmp280*_tmp326;
    const double _tmp328 = _tmp175*_tmp326;
    const double _tmp329 = _tmp231*_tmp328;
    const double _tmp330 = _tmp229*_tmp328;
    const double _tmp331 = _tmp225*_tmp288;
    const double _tmp332 = _tmp226*_tmp286;
    const double _tmp333 = _tmp226*_tmp289;
    const double _tmp334 = 667421074184*_tmp224*_tmp30;
    const double _tmp335 = _tmp168*_tmp217;
    const double _tmp336 = 4663600315852*_tmp335;
    const double _tmp337 = _tmp326*_tmp335;
    const double _tmp338 = 179172450000*_tmp168*_tmp256;
    const double _tmp339 = 333710537092*_tmp116;
    const double _tmp340 = _tmp181*_tmp339;
    const double _tmp341 = _tmp168*_tmp339;
    const double _tmp342 = _tmp180*_tmp341;
    const double _tmp343 = _tmp183*_tmp341;
    const double _tmp344 = 667421074184*_tmp116;
    const double _tmp345 = _tmp168*_tmp344;
    const double _tmp346 = _tmp170*_tmp183*_tmp345;
    const double _tmp347 = _tmp173*_tmp180*_tmp345;
    const double _tmp348 = _tmp175*_tmp181*_tmp344;
    const double _tmp349 = _tmp211*_tmp217*_tmp287;
    const double _tmp350 = -_tmp247 + _tmp258 - _tmp260 - _tmp266 - _tmp267 + _tmp269 + _tmp271 + _tmp272 + _tmp273 + _tmp275 + _tmp276 + _tmp278 + _tmp279 - _tmp281 - _tmp283 - _tmp284 - _tmp286 - _tmp288 - _tmp289 - _tmp290 - _tmp292 - _tmp293 - _tmp295 - _tmp296 - _tmp298 - _tmp299 - _tmp301 - _tmp302 - _tmp303 + _tmp306 + _tmp307 + _tmp308 - _tmp310 - _tmp312 - _tmp313 + _tmp315 + _tmp317 + _tmp318 + _tmp319 + _tmp320 + _tmp321 + _tmp322 + _tmp324 + _tmp325 + _tmp327 + _tmp329 + _tmp330 - _tmp331 - _tmp332 - _tmp333 + _tmp334 + _tmp336 - _tmp337 - _tmp338 + _tmp340 + _tmp342 + _tmp343 - _tmp346 - _tmp347 - _tmp348 + _tmp349;
    const double _tmp351 = -_tmp259 + _tmp261 + _tmp263 + _tmp265 + _tmp350;
    const double _tmp352 = -1165900078963*_tmp164 - 1165900078963*_tmp166 + _tmp170*_tmp247 + _tmp173*_tmp247 - _tmp173*_tmp249 - _tmp173*_tmp255 + 2331800157926*_tmp229 + 2331800157926*_tmp231 + 44793112500*_tmp245 + 44793112500*_tmp246 - 89586225000*_tmp250 - 89586225000*_tmp251 + 185632312500*_tmp252 + 185632312500*_tmp253 - 371264625000*_tmp254 + 371264625000*_tmp257 + _tmp351;
    const double _tmp353 = 70987500000*_tmp41;
    const double _tmp354 = _tmp353*_tmp82;
    const double _tmp355 = _tmp73*m_wrist_3_link;
    const double _tmp356 = _tmp355*_tmp77*_tmp99;
    const double _tmp357 = _tmp353*_tmp71;
    const double _tmp358 = 70987500000*_tmp73*_tmp83;
    const double _tmp359 = -_tmp354 + _tmp356 + _tmp357 + _tmp358;
    const double _tmp360 = _tmp352 + _tmp359;
    const double _tmp361 = -_tmp240 + _tmp242 + _tmp243 + _tmp244 + _tmp360;
    const double _tmp362 = (1.0/52900000000000.0)*left_wheel_dot;
    const double _tmp363 = _tmp362*wrist_1_dot;
    const double _tmp364 = -_tmp361;
    const double _tmp365 = _tmp364*wrist_1_dot;
    const double _tmp366 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp367 = (1.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp368 = 3240742937500*_tmp69;
    const double _tmp369 = _tmp173*_tmp368;
    const double _tmp370 = 3979133308618*_tmp166;
    const double _tmp371 = 833531250000*_tmp70;
    const double _tmp372 = _tmp173*_tmp371;
    const double _tmp373 = 724507200000*_tmp246;
    const double _tmp374 = _tmp166*_tmp77;
    const double _tmp375 = 3240742937500*_tmp374;
    const double _tmp376 = _tmp246*_tmp77;
    const double _tmp377 = 833531250000*_tmp376;
    const double _tmp378 = 3979133308618*_tmp164;
    const double _tmp379 = 7958266617236*_tmp231;
    const double _tmp380 = 7958266617236*_tmp229;
    const double _tmp381 = _tmp173*_tmp248;
    const double _tmp382 = 724507200000*_tmp245;
    const double _tmp383 = _tmp152*_tmp73;
    const double _tmp384 = _tmp146*_tmp41;
    const double _tmp385 = 1449014400000*_tmp250;
    const double _tmp386 = 1449014400000*_tmp251;
    const double _tmp387 = 371264625000*_tmp253;
    const double _tmp388 = _tmp156*_tmp355;
    const double _tmp389 = _tmp154*_tmp41;
    const double _tmp390 = 742529250000*_tmp187*_tmp81;
    const double _tmp391 = 742529250000*_tmp254;
    const double _tmp392 = 742529250000*_tmp173*_tmp252;
    const double _tmp393 = 742529250000*_tmp257;
    const double _tmp394 = _tmp247 - _tmp249 - _tmp255 - _tmp258 + _tmp260 + _tmp266 + _tmp267 - _tmp269 - _tmp271 - _tmp272 - _tmp273 - _tmp275 - _tmp276 - _tmp278 - _tmp279 + _tmp281 + _tmp283 + _tmp284 + _tmp286 + _tmp288 + _tmp289 + _tmp290 + _tmp292 + _tmp293 + _tmp295 + _tmp296 + _tmp298 + _tmp299 + _tmp301 + _tmp302 + _tmp303 - _tmp306 - _tmp307 - _tmp308 + _tmp310 + _tmp312 + _tmp313 - _tmp315 - _tmp317 - _tmp318 - _tmp319 - _tmp320 - _tmp321 - _tmp322 - _tmp324 - _tmp325 - _tmp327 - _tmp329 - _tmp330 + _tmp331 + _tmp332 + _tmp333 - _tmp334 - _tmp336 + _tmp337 + _tmp338 - _tmp340 - _tmp342 - _tmp343 + _tmp346 + _tmp347 + _tmp348 - _tmp349 + _tmp354 - _tmp356 - _tmp357 - _tmp358 + _tmp368 + _tmp371 + _tmp378 - _tmp379 - _tmp380 - _tmp381 + _tmp382 + _tmp383 + _tmp384 - _tmp385 - _tmp386 - _tmp387 + _tmp388 + _tmp389 + _tmp390 + _tmp391 + _tmp392 - _tmp393;
    const double _tmp395 = _tmp259 - _tmp261 - _tmp263 - _tmp265 - _tmp369 + _tmp370 - _tmp372 + _tmp373 + _tmp375 + _tmp377 + _tmp394;
    const double _tmp396 = _tmp240 - _tmp242 - _tmp243 - _tmp244;
    const double _tmp397 = _tmp101*_tmp136 + _tmp101*_tmp139 + 451087500000*_tmp104 + _tmp138*_tmp59 + _tmp396;
    const double _tmp398 = _tmp395 + _tmp397;
    const double _tmp399 = (1.0/52900000000000.0)*elbow_dot;
    const double _tmp400 = _tmp399*left_wheel_dot;
    const double _tmp401 = _tmp399*right_wheel_dot;
    const double _tmp402 = _tmp67*shoulder_pan_dot;
    const double _tmp403 = 6481485875000*_tmp173*_tmp69;
    const double _tmp404 = 3264798750000*_tmp73;
    const double _tmp405 = 12584533813168*_tmp166;
    const double _tmp406 = 1667062500000*_tmp173*_tmp70;
    const double _tmp407 = 318750000000*_tmp355;
    const double _tmp408 = 1627632200000*_tmp246;
    const double _tmp409 = 6481485875000*_tmp374;
    const double _tmp410 = 402262500000*_tmp173;
    const double _tmp411 = _tmp410*_tmp82;
    const double _tmp412 = _tmp410*_tmp71;
    const double _tmp413 = 1667062500000*_tmp376;
    const double _tmp414 = 402262500000*_tmp262;
    const double _tmp415 = 402262500000*_tmp264;
    const double _tmp416 = _tmp394 - _tmp403 + _tmp404 + _tmp405 - _tmp406 + _tmp407 + _tmp408 + _tmp409 - _tmp411 + _tmp412 + _tmp413 - _tmp414 - _tmp415;
    const double _tmp417 = _tmp101*_tmp201 + 5006024750000*_tmp101;
    const double _tmp418 = _tmp397 + _tmp416 + _tmp417;
    const double _tmp419 = _tmp362*shoulder_lift_dot;
    const double _tmp420 = _tmp366*shoulder_lift_dot;
    const double _tmp421 = _tmp133*shoulder_pan_dot;
    const double _tmp422 = _tmp15*_tmp16;
    const double _tmp423 = -_tmp27;
    const double _tmp424 = _tmp28*_tmp423;
    const double _tmp425 = (left_wheel_dot*left_wheel_dot);
    const double _tmp426 = -_tmp53 + _tmp54 + _tmp55 - _tmp57 + _tmp60;
    const double _tmp427 = -_tmp426;
    const double _tmp428 = _tmp100 + _tmp103 + _tmp105 - _tmp106 + _tmp114 + _tmp119 + _tmp121 + _tmp122 - _tmp123 - _tmp125 - _tmp127 - _tmp129 + _tmp84 + _tmp87 - _tmp90 - _tmp93 - _tmp95;
    const double _tmp429 = _tmp428*wrist_1_dot;
    const double _tmp430 = _tmp141 + _tmp143 - _tmp145 + _tmp147 + _tmp149 - _tmp151 - _tmp153 + _tmp155 - _tmp157 + _tmp428;
    const double _tmp431 = _tmp360 + _tmp396;
    const double _tmp432 = -_tmp431;
    const double _tmp433 = _tmp431*wrist_1_dot;
    const double _tmp434 = _tmp249 + _tmp255 - _tmp368 - _tmp371 - _tmp378 + _tmp379 + _tmp380 + _tmp381 - _tmp382 + _tmp385 + _tmp386 + _tmp387 - _tmp390 - _tmp391 - _tmp392 + _tmp393;
    const double _tmp435 = _tmp351 + _tmp369 - _tmp370 + _tmp372 - _tmp373 - _tmp375 - _tmp377 + _tmp434;
    const double _tmp436 = _tmp359 - _tmp383 - _tmp384 - _tmp388 - _tmp389 + _tmp397;
    const double _tmp437 = _tmp435 + _tmp436;
    const double _tmp438 = -_tmp437;
    const double _tmp439 = _tmp350 + _tmp403 - _tmp405 + _tmp406 - _tmp408 - _tmp409 + _tmp411 - _tmp412 - _tmp413 + _tmp414 + _tmp415 + _tmp434;
    const double _tmp440 = -_tmp404 - _tmp407 + _tmp417 + _tmp436 + _tmp439;
    const double _tmp441 = -_tmp440;
    const double _tmp442 = (83427634273.0/10000000000000.0)*_tmp2;
    const double _tmp443 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp444 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp445 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp446 = _tmp423*wrist_3_dot;
    const double _tmp447 = 83427634273*_tmp20*_tmp25*(1 - _tmp12) + 2*_tmp5*(83427634273*_tmp1*_tmp6 - 103310475000*m_wrist_3_link);
    const double _tmp448 = _tmp447*wrist_1_dot;
    const double _tmp449 = _tmp69*(83427634273*_tmp107*_tmp115*_tmp40*_tmp6*_tmp80 - _tmp112*_tmp72 - _tmp124 - _tmp128 - _tmp144 - _tmp150*m_wrist_3_link + 51655237500*_tmp68*_tmp72*m_wrist_3_link - _tmp94) + _tmp77*(_tmp113 + _tmp142 + _tmp148 + _tmp72*(83427634273*_tmp107*_tmp115*_tmp6*_tmp80 - _tmp111*_tmp68 - _tmp91) + _tmp88*(83427634273*_tmp107*_tmp115*_tmp6 - _tmp85));
    const double _tmp450 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp451 = (83427634273.0/11500000000000.0)*left_wheel_dot;
    const double _tmp452 = (83427634273.0/11500000000000.0)*right_wheel_dot;
    const double _tmp453 = (83427634273.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp454 = -_tmp352;
    const double _tmp455 = left_wheel_dot*wrist_1_dot;
    const double _tmp456 = _tmp352*wrist_1_dot;
    const double _tmp457 = (1.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp458 = -_tmp435;
    const double _tmp459 = -_tmp439;
    const double _tmp460 = nhgen_cos(elbow + wrist_1);
    const double _tmp461 = _tmp45*_tmp69 + 189300*_tmp460*m_wrist_3_link;
    const double _tmp462 = (17.0/80000000.0)*_tmp461;
    const double _tmp463 = (1.0/5000000000000.0)*_tmp65;
    const double _tmp464 = (1.0/105800000000000.0)*_tmp425;
    const double _tmp465 = (1.0/105800000000000.0)*_tmp51;
    const double _tmp466 = m_wrist_3_link*(1700*_tmp460 + 1569*_tmp80);
    const double _tmp467 = (1893.0/80000000.0)*_tmp466;
    const double _tmp468 = elbow_dot*shoulder_lift_dot;
    const double _tmp469 = _tmp367*left_wheel_dot;
    const double _tmp470 = _tmp367*right_wheel_dot;
    const double _tmp471 = (1.0/52900000000000.0)*_tmp49;
    const double _tmp472 = elbow_dot*wrist_1_dot;
    const double _tmp473 = (1893.0/40000000.0)*_tmp466;
    const double _tmp474 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp475 = _tmp1*_tmp25*_tmp304 + _tmp11*_tmp24*_tmp5 + _tmp5*(166855268546*nhgen_sin(_tmp13)*nhgen_sin(_tmp14) + 2448992365727);
    const double _tmp476 = _tmp475*wrist_2_dot;
    const double _tmp477 = (1.0/10000000000000.0)*shoulder_pan_dot;
    const double _tmp478 = (1.0/46000000000000.0)*_tmp476;
    const double _tmp479 = _tmp24 - 85682365727;
    const double _tmp480 = _tmp22 - _tmp26*_tmp479;
    const double _tmp481 = _tmp23 + _tmp26*_tmp479;
    const double _tmp482 = (_tmp115*_tmp115);
    const double _tmp483 = 83427634273*_tmp482;
    const double _tmp484 = (1.0/2500000000000.0)*_tmp6;
    const double _tmp485 = (83427634273.0/2500000000000.0)*elbow_dot;
    const double _tmp486 = _tmp108*_tmp110*wrist_2_dot;
    const double _tmp487 = _tmp212*wrist_3_dot;
    const double _tmp488 = (83427634273.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp489 = (83427634273.0/2500000000000.0)*wrist_1_dot;
    const double _tmp490 = _tmp28*_tmp480*right_wheel_dot + _tmp28*_tmp481*left_wheel_dot + _tmp30*_tmp442 + _tmp34*_tmp484*(_tmp483 - 84555000000) - _tmp476*_tmp477 + _tmp477*_tmp480*wrist_3_dot + _tmp478*left_wheel_dot - _tmp478*right_wheel_dot + _tmp485*_tmp486 + _tmp485*_tmp487 + _tmp486*_tmp488 + _tmp486*_tmp489 + _tmp487*_tmp488 + _tmp487*_tmp489;
    const double _tmp491 = (2970117.0/80000000.0)*_tmp81;
    const double _tmp492 = (2970117.0/40000000.0)*_tmp81;
    const double _tmp493 = wrist_3_dot*(_tmp483 + 1127365727);
    const double _tmp494 = _tmp450*_tmp6;
    const double _tmp495 = _tmp484*_tmp493;
    const double _tmp496 = _tmp110*(_tmp482 - 1);
    const double _tmp497 = (83427634273.0/2500000000000.0)*_tmp496;
    const double _tmp498 = (83427634273.0/5000000000000.0)*_tmp161;
    const double _tmp499 = (83427634273.0/5000000000000.0)*_tmp496;
    const double _tmp500 = 85682365727*_tmp31 + _tmp32;
    const double _tmp501 = _tmp500*wrist_3_dot;
    const double _tmp502 = (1.0/23000000000000.0)*_tmp501;
    const double _tmp503 = (1.0/5000000000000.0)*shoulder_pan_dot;
    const double _tmp504 = (1.0/46000000000000.0)*_tmp475;
    const double _tmp505 = _tmp504*left_wheel_dot;
    const double _tmp506 = _tmp504*right_wheel_dot;
    const double _tmp507 = _tmp475*shoulder_pan_dot;
    const double _tmp508 = (83427634273.0/52900000000000.0)*_tmp49;
    const double _tmp509 = _tmp199*left_wheel_dot;
    const double _tmp510 = _tmp199*right_wheel_dot;
    const double _tmp511 = (83427634273.0/105800000000000.0)*_tmp197;
    const double _tmp512 = (83427634273.0/5000000000000.0)*_tmp65;
    const double _tmp513 = wrist_2_dot*(_tmp109 - 84555000000);
    const double _tmp514 = _tmp484*_tmp513;
    const double _tmp515 = _tmp116*((_tmp30*_tmp30) - 1);
    const double _tmp516 = (83427634273.0/2500000000000.0)*_tmp515;
    const double _tmp517 = (83427634273.0/5000000000000.0)*_tmp515;
    const double _tmp518 = _tmp480*left_wheel_dot;
    const double _tmp519 = _tmp481*right_wheel_dot;
    const double _tmp520 = _tmp481*shoulder_pan_dot;
    const double _tmp521 = _tmp500*wrist_2_dot;
    const double _tmp522 = (1.0/23000000000000.0)*_tmp521;
    const double _tmp523 = (83427634273.0/105800000000000.0)*_tmp236;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = _tmp131*_tmp135 + _tmp132*_tmp133 + _tmp132*_tmp67 + _tmp159*_tmp160 + _tmp159*_tmp162 + _tmp163*_tmp195 + _tmp163*_tmp239 + _tmp17*_tmp18 + _tmp17*_tmp19 + _tmp17*_tmp9 + _tmp196*_tmp198 + _tmp196*_tmp237 + _tmp198*_tmp199 + _tmp199*_tmp237 + _tmp205*(_tmp159 - _tmp200 - _tmp202 + _tmp203) + _tmp29*elbow_dot + _tmp29*shoulder_lift_dot + _tmp29*wrist_1_dot - _tmp33*_tmp35 + _tmp361*_tmp363 + _tmp365*_tmp366 + _tmp365*_tmp367 - _tmp398*_tmp400 + _tmp398*_tmp401 + _tmp398*_tmp402 - _tmp418*_tmp419 + _tmp418*_tmp420 + _tmp418*_tmp421 + _tmp50 + _tmp51*_tmp52 - _tmp61*_tmp63 + _tmp61*_tmp64 + _tmp61*_tmp66 + _tmp8;
    _blk_out[1] = _tmp133*_tmp429 + _tmp135*_tmp428 + _tmp160*_tmp430 + _tmp162*_tmp430 + _tmp163*_tmp198 + _tmp163*_tmp237 + _tmp18*_tmp422 + _tmp19*_tmp422 + _tmp195*_tmp196 + _tmp195*_tmp199 + _tmp196*_tmp239 + _tmp199*_tmp239 + _tmp205*(-_tmp130 - _tmp137 - _tmp140 - _tmp158 - _tmp200 - _tmp202 - _tmp203 + 108847500000*_tmp38*_tmp40*_tmp68*_tmp77*m_wrist_3_link + 108847500000*_tmp38*_tmp40*_tmp69*_tmp80*m_wrist_3_link + 451087500000*_tmp38*_tmp69*_tmp72*m_wrist_3_link + 1753813825000*_tmp38*_tmp69*_tmp72 + 108847500000*_tmp38*_tmp72*_tmp77*_tmp80*m_wrist_3_link - _tmp75) + _tmp33*_tmp35 + _tmp363*_tmp432 + _tmp366*_tmp433 + _tmp367*_tmp433 + _tmp400*_tmp438 + _tmp401*_tmp437 + _tmp402*_tmp437 + _tmp419*_tmp441 + _tmp420*_tmp440 + _tmp421*_tmp440 + _tmp422*_tmp9 + _tmp424*elbow_dot + _tmp424*shoulder_lift_dot + _tmp424*wrist_1_dot + _tmp425*_tmp52 + _tmp426*_tmp63 + _tmp427*_tmp64 + _tmp427*_tmp66 + _tmp429*_tmp67 + _tmp50 - _tmp8;
    _blk_out[2] = _tmp133*_tmp439*right_wheel_dot + _tmp133*_tmp459*left_wheel_dot + (1.0/20000000000000.0)*_tmp134*_tmp447 + (1.0/5000000000000.0)*_tmp161*_tmp449 + _tmp195*_tmp452 + _tmp195*_tmp453 + _tmp198*_tmp451 + (1.0/5000000000000.0)*_tmp204*(1250*_tmp40*(185555000*m_wrist_3_link + 1599131051) + _tmp449) + _tmp237*_tmp451 + _tmp239*_tmp452 + _tmp239*_tmp453 + (1.0/5000000000000.0)*_tmp33*_tmp34 + _tmp422*_tmp443 + _tmp422*_tmp444 + _tmp422*_tmp445 + (1.0/4232000000.0)*_tmp425*_tmp61 + (1.0/4232000000.0)*_tmp426*_tmp51 + _tmp435*_tmp450*shoulder_pan_dot + _tmp435*_tmp67*right_wheel_dot + _tmp439*_tmp457*shoulder_lift_dot - _tmp442*_tmp7 + _tmp443*_tmp446 + _tmp443*_tmp448 + _tmp444*_tmp446 + _tmp444*_tmp448 + _tmp445*_tmp446 + _tmp449*_tmp450*shoulder_lift_dot + (1.0/11500000000000.0)*_tmp454*_tmp455 + _tmp456*_tmp457 + (1.0/11500000000000.0)*_tmp456*right_wheel_dot + _tmp458*_tmp67*left_wheel_dot + (3.0/423200000.0)*_tmp49*(_tmp36*(-8706130*_tmp40 - _tmp43*_tmp44 - 3050111*_tmp43 + 189300*_tmp5*m_wrist_3_link - 850000*_tmp96) - 2*_tmp58);
    _blk_out[3] = -_tmp134*_tmp467 - _tmp161*_tmp462 - _tmp416*_tmp471 + _tmp418*_tmp464 + _tmp439*_tmp469 + _tmp441*_tmp465 + _tmp459*_tmp463 + _tmp459*_tmp470 - 17.0/40000000.0*_tmp461*_tmp468 - _tmp472*_tmp473 - _tmp473*_tmp474 + _tmp490;
    _blk_out[4] = -_tmp134*_tmp491 + _tmp204*_tmp462 - _tmp395*_tmp471 + _tmp398*_tmp464 + _tmp435*_tmp469 + _tmp438*_tmp465 + _tmp458*_tmp463 + _tmp458*_tmp470 - _tmp472*_tmp492 - _tmp474*_tmp492 + _tmp490;
    _blk_out[5] = _tmp161*_tmp491 + _tmp204*_tmp467 + _tmp352*_tmp469 + _tmp360*_tmp471 + _tmp364*_tmp464 + _tmp432*_tmp465 + _tmp454*_tmp463 + _tmp454*_tmp470 + _tmp468*_tmp492 + _tmp490;
    _blk_out[6] = -83427634273.0/5000000000000.0*_tmp1*_tmp34 + _tmp134*_tmp499 + _tmp194*_tmp508 + _tmp194*_tmp509 + _tmp197*_tmp510 + _tmp197*_tmp512 + _tmp204*_tmp499 + _tmp425*_tmp511 + _tmp443*_tmp507 + _tmp444*_tmp507 + _tmp445*_tmp507 - _tmp455*_tmp504 + _tmp468*_tmp497 + _tmp472*_tmp497 + _tmp474*_tmp497 + _tmp493*_tmp494 + _tmp495*shoulder_lift_dot + _tmp495*wrist_1_dot + _tmp496*_tmp498 + _tmp501*_tmp503 - _tmp502*left_wheel_dot + _tmp502*right_wheel_dot - _tmp505*elbow_dot - _tmp505*shoulder_lift_dot + _tmp506*elbow_dot + _tmp506*shoulder_lift_dot + _tmp506*wrist_1_dot + _tmp51*_tmp511;
    _blk_out[7] = _tmp134*_tmp517 + _tmp18*_tmp518 + _tmp18*_tmp519 + _tmp19*_tmp519 + _tmp204*_tmp517 + _tmp236*_tmp510 + _tmp236*_tmp512 + _tmp238*_tmp508 + _tmp238*_tmp509 + _tmp425*_tmp523 + _tmp442 + _tmp443*_tmp520 + _tmp444*_tmp520 + _tmp445*_tmp520 + (1.0/46000000000000.0)*_tmp455*_tmp480 + _tmp468*_tmp516 + _tmp472*_tmp516 + _tmp474*_tmp516 + _tmp494*_tmp513 + _tmp498*_tmp515 - _tmp503*_tmp521 + _tmp51*_tmp523 + _tmp514*shoulder_lift_dot + _tmp514*wrist_1_dot + _tmp518*_tmp9 + _tmp519*_tmp9 + _tmp522*left_wheel_dot - _tmp522*right_wheel_dot;
    /* Total ops: 1626 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_reduced_bias(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_reduced_bias(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void mobile_ur5_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {8, 1}, 8, 1626,
};

const nhgen_kernel_meta *mobile_ur5_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    const double wrist_3_dot = _eta[7 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    /* Intermediate terms (241) */
    const double _tmp0 = nhgen_cos(wrist_2);
    const double _tmp1 = (85682365727.0/5000000000000.0)*wrist_3_dot;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = 2*wrist_3;
    const double _tmp5 = nhgen_sin(_tmp4);
    const double _tmp6 = (83427634273.0/10000000000000.0)*_tmp3*_tmp5*wrist_2_dot;
    const double _tmp7 = elbow + shoulder_lift + wrist_1;
    const double _tmp8 = nhgen_sin(_tmp7);
    const double _tmp9 = _tmp3*_tmp8;
    const double _tmp10 = (3725320249.0/1000000000000.0)*_tmp9*wrist_3_dot;
    const double _tmp11 = nhgen_sin(wrist_3);
    const double _tmp12 = (_tmp11*_tmp11);
    const double _tmp13 = 83427634273*_tmp12;
    const double _tmp14 = 44793112500*m_wrist_3_link;
    const double _tmp15 = (_tmp3*_tmp3);
    const double _tmp16 = _tmp13*_tmp15;
    const double _tmp17 = _tmp14 + _tmp16 + 1197409921037;
    const double _tmp18 = nhgen_sin(wrist_1);
    const double _tmp19 = _tmp18*m_wrist_3_link;
    const double _tmp20 = 185632312500*_tmp19;
    const double _tmp21 = (1.0/5000000000000.0)*elbow_dot;
    const double _tmp22 = 371264625000*_tmp19;
    const double _tmp23 = _tmp16 - _tmp22;
    const double _tmp24 = _tmp23 + 814093425000*m_wrist_3_link + 4031118150692;
    const double _tmp25 = nhgen_cos(_tmp7);
    const double _tmp26 = 83427634273*nhgen_cos(_tmp4);
    const double _tmp27 = -83427634273*_tmp0*_tmp5*_tmp8 + _tmp25*(_tmp26 + 2448992365727);
    const double _tmp28 = -_tmp27*wrist_2_dot;
    const double _tmp29 = nhgen_sin(elbow);
    const double _tmp30 = nhgen_cos(wrist_1);
    const double _tmp31 = _tmp30*m_wrist_3_link;
    const double _tmp32 = _tmp29*_tmp31;
    const double _tmp33 = 201131250000*_tmp32;
    const double _tmp34 = nhgen_cos(elbow);
    const double _tmp35 = _tmp19*_tmp34;
    const double _tmp36 = 201131250000*_tmp35;
    const double _tmp37 = (1.0/5000000000000.0)*shoulder_lift_dot;
    const double _tmp38 = _tmp34*m_wrist_3_link;
    const double _tmp39 = 6481485875000*_tmp34;
    const double _tmp40 = 1667062500000*_tmp38;
    const double _tmp41 = 402262500000*_tmp35;
    const double _tmp42 = 402262500000*_tmp32;
    const double _tmp43 = nhgen_sin(2*wrist_2);
    const double _tmp44 = 83427634273*_tmp3;
    const double _tmp45 = nhgen_cos(shoulder_lift);
    const double _tmp46 = 51655237500*_tmp31;
    const double _tmp47 = nhgen_cos(wrist_3);
    const double _tmp48 = _tmp30*_tmp47;
    const double _tmp49 = _tmp11*_tmp18;
    const double _tmp50 = _tmp0*_tmp49;
    const double _tmp51 = _tmp11*_tmp44;
    const double _tmp52 = _tmp51*(-_tmp48 + _tmp50);
    const double _tmp53 = nhgen_sin(shoulder_lift);
    const double _tmp54 = 214070437500*m_wrist_3_link;
    const double _tmp55 = 51655237500*_tmp19;
    const double _tmp56 = _tmp44*_tmp47*_tmp49;
    const double _tmp57 = _tmp0*_tmp13*_tmp3;
    const double _tmp58 = _tmp30*_tmp57;
    const double _tmp59 = 345489260375*_tmp45;
    const double _tmp60 = _tmp45*_tmp54;
    const double _tmp61 = _tmp45*_tmp55;
    const double _tmp62 = _tmp48*_tmp51;
    const double _tmp63 = _tmp45*_tmp56;
    const double _tmp64 = _tmp18*_tmp57;
    const double _tmp65 = _tmp29*(_tmp45*_tmp58 - _tmp46*_tmp53 + _tmp53*_tmp62 - _tmp53*_tmp64 + _tmp59 + _tmp60 - _tmp61 + _tmp63);
    const double _tmp66 = _tmp34*_tmp45;
    const double _tmp67 = 231943750000*m_wrist_3_link;
    const double _tmp68 = 345489260375*_tmp34;
    const double _tmp69 = _tmp34*_tmp54;
    const double _tmp70 = _tmp34*_tmp55;
    const double _tmp71 = _tmp34*_tmp56;
    const double _tmp72 = _tmp34*_tmp58;
    const double _tmp73 = nhgen_cos(shoulder_pan);
    const double _tmp74 = _tmp45*_tmp73;
    const double _tmp75 = _tmp38*_tmp74;
    const double _tmp76 = 108847500000*_tmp30;
    const double _tmp77 = _tmp75*_tmp76;
    const double _tmp78 = _tmp29*_tmp53;
    const double _tmp79 = _tmp30*_tmp38;
    const double _tmp80 = nhgen_sin(shoulder_pan);
    const double _tmp81 = _tmp45*_tmp80;
    const double _tmp82 = _tmp38*_tmp81;
    const double _tmp83 = 70987500000*_tmp30;
    const double _tmp84 = _tmp53*_tmp80;
    const double _tmp85 = _tmp29*_tmp81;
    const double _tmp86 = _tmp80*m_wrist_3_link;
    const double _tmp87 = _tmp78*_tmp86;
    const double _tmp88 = _tmp29*_tmp30;
    const double _tmp89 = 70987500000*_tmp19*_tmp85 - _tmp29*_tmp61 + _tmp29*_tmp63 + 70987500000*_tmp35*_tmp84 + _tmp45*_tmp57*_tmp88 + 51655237500*_tmp45*_tmp79 - _tmp46*_tmp78 - _tmp53*_tmp70 + _tmp53*_tmp71 + _tmp53*_tmp72 - _tmp62*_tmp66 + _tmp62*_tmp78 + _tmp64*_tmp66 - _tmp64*_tmp78 - _tmp82*_tmp83 + _tmp83*_tmp87;
    const double _tmp90 = -108847500000*_tmp18*_tmp29*_tmp45*_tmp73*m_wrist_3_link - 108847500000*_tmp18*_tmp34*_tmp53*_tmp73*m_wrist_3_link - 108847500000*_tmp29*_tmp30*_tmp53*_tmp73*m_wrist_3_link + _tmp77 + _tmp89;
    const double _tmp91 = (1.0/23000000000000.0)*left_wheel_dot;
    const double _tmp92 = _tmp53*_tmp73;
    const double _tmp93 = _tmp29*_tmp74;
    const double _tmp94 = _tmp73*m_wrist_3_link;
    const double _tmp95 = _tmp78*_tmp94;
    const double _tmp96 = 108847500000*_tmp19*_tmp93 + 108847500000*_tmp35*_tmp92 + _tmp76*_tmp95 - _tmp77 + _tmp89;
    const double _tmp97 = (1.0/23000000000000.0)*right_wheel_dot;
    const double _tmp98 = 1753813825000*_tmp34*_tmp92;
    const double _tmp99 = 1753813825000*_tmp93;
    const double _tmp100 = _tmp38*_tmp92;
    const double _tmp101 = 451087500000*_tmp100;
    const double _tmp102 = _tmp45*_tmp94;
    const double _tmp103 = 451087500000*_tmp102*_tmp29;
    const double _tmp104 = _tmp45*_tmp86;
    const double _tmp105 = -294187500000*_tmp104*_tmp29 + _tmp29*_tmp59 + _tmp29*_tmp60 - 1143791625000*_tmp34*_tmp84 - 294187500000*_tmp38*_tmp84 + _tmp53*_tmp68 + _tmp53*_tmp69 - 1143791625000*_tmp85;
    const double _tmp106 = _tmp101 + _tmp103 + _tmp105 + _tmp90 + _tmp98 + _tmp99;
    const double _tmp107 = (1.0/23000000000000.0)*elbow_dot;
    const double _tmp108 = -_tmp101 - _tmp103 + _tmp105 + _tmp96 - _tmp98 - _tmp99;
    const double _tmp109 = 5006024750000*_tmp92;
    const double _tmp110 = 488750000000*_tmp53*_tmp94;
    const double _tmp111 = _tmp53*_tmp67 - 318750000000*_tmp53*_tmp86 + 1998913813750*_tmp53 - 3264798750000*_tmp84;
    const double _tmp112 = (_tmp29*_tmp29);
    const double _tmp113 = (_tmp53*_tmp53);
    const double _tmp114 = (_tmp18*_tmp18);
    const double _tmp115 = _tmp112*m_wrist_3_link;
    const double _tmp116 = _tmp113*m_wrist_3_link;
    const double _tmp117 = _tmp45*_tmp78;
    const double _tmp118 = _tmp117*m_wrist_3_link;
    const double _tmp119 = _tmp38*_tmp88;
    const double _tmp120 = _tmp45*_tmp53;
    const double _tmp121 = _tmp120*_tmp31;
    const double _tmp122 = _tmp112*_tmp113;
    const double _tmp123 = 2331800157926*_tmp114;
    const double _tmp124 = 166855268546*_tmp12;
    const double _tmp125 = _tmp112*_tmp124;
    const double _tmp126 = _tmp113*_tmp124;
    const double _tmp127 = _tmp66*_tmp78;
    const double _tmp128 = 2331800157926*_tmp18;
    const double _tmp129 = _tmp34*_tmp88;
    const double _tmp130 = _tmp120*_tmp30;
    const double _tmp131 = _tmp112*_tmp116;
    const double _tmp132 = 89586225000*_tmp114;
    const double _tmp133 = _tmp116*_tmp88;
    const double _tmp134 = _tmp117*_tmp19;
    const double _tmp135 = _tmp117*_tmp38;
    const double _tmp136 = _tmp35*_tmp88;
    const double _tmp137 = _tmp130*_tmp19;
    const double _tmp138 = _tmp130*_tmp38;
    const double _tmp139 = _tmp0*_tmp11*_tmp47;
    const double _tmp140 = 166855268546*_tmp139;
    const double _tmp141 = _tmp29*_tmp34;
    const double _tmp142 = _tmp48*_tmp50;
    const double _tmp143 = _tmp122*_tmp19;
    const double _tmp144 = _tmp113*_tmp119;
    const double _tmp145 = _tmp115*_tmp130;
    const double _tmp146 = _tmp127*_tmp19;
    const double _tmp147 = _tmp114*_tmp122;
    const double _tmp148 = 333710537092*_tmp12;
    const double _tmp149 = _tmp114*_tmp148;
    const double _tmp150 = _tmp114*_tmp127;
    const double _tmp151 = 4663600315852*_tmp18;
    const double _tmp152 = _tmp113*_tmp129;
    const double _tmp153 = _tmp148*_tmp18;
    const double _tmp154 = _tmp129*_tmp153;
    const double _tmp155 = _tmp112*_tmp130;
    const double _tmp156 = _tmp130*_tmp153;
    const double _tmp157 = _tmp114*_tmp131;
    const double _tmp158 = _tmp114*_tmp135;
    const double _tmp159 = _tmp113*_tmp136;
    const double _tmp160 = _tmp112*_tmp137;
    const double _tmp161 = 333710537092*_tmp113;
    const double _tmp162 = _tmp139*_tmp141;
    const double _tmp163 = 333710537092*_tmp114;
    const double _tmp164 = 333710537092*_tmp112;
    const double _tmp165 = _tmp120*_tmp139;
    const double _tmp166 = _tmp12*_tmp147;
    const double _tmp167 = _tmp125*_tmp15;
    const double _tmp168 = _tmp114*_tmp15;
    const double _tmp169 = 667421074184*_tmp12;
    const double _tmp170 = _tmp124*_tmp15;
    const double _tmp171 = _tmp169*_tmp18;
    const double _tmp172 = _tmp170*_tmp18;
    const double _tmp173 = 667421074184*_tmp114;
    const double _tmp174 = _tmp113*_tmp162;
    const double _tmp175 = _tmp112*_tmp165;
    const double _tmp176 = _tmp122*_tmp142;
    const double _tmp177 = _tmp127*_tmp142;
    const double _tmp178 = _tmp147*_tmp15;
    const double _tmp179 = _tmp127*_tmp15;
    const double _tmp180 = -_tmp112*_tmp123 + _tmp112*_tmp149 - _tmp112*_tmp15*_tmp156 + _tmp112*_tmp16 - _tmp112*_tmp22 + 3979133308618*_tmp112 - _tmp113*_tmp123 + _tmp113*_tmp149 - _tmp113*_tmp15*_tmp154 + _tmp113*_tmp16 - _tmp113*_tmp167 - _tmp113*_tmp22 + _tmp113*_tmp39 + _tmp113*_tmp40 - _tmp113*_tmp41 + 12584533813168*_tmp113 - _tmp114*_tmp124 - _tmp114*_tmp14 + _tmp114*_tmp16 - _tmp114*_tmp167 + 1165900078963*_tmp114 + _tmp115*_tmp132 + 724507200000*_tmp115 + _tmp116*_tmp132 + 1627632200000*_tmp116 + 6481485875000*_tmp117 + 1667062500000*_tmp118 + 371264625000*_tmp119 + _tmp120*_tmp140 + 371264625000*_tmp121 + _tmp122*_tmp148 - 7958266617236*_tmp122 - _tmp125 - _tmp126*_tmp168 - _tmp126 - _tmp127*_tmp148 + _tmp127*_tmp170 + 7958266617236*_tmp127 + _tmp128*_tmp129 + _tmp128*_tmp130 + _tmp129*_tmp172 + _tmp13 + _tmp130*_tmp172 - 1449014400000*_tmp131 - 402262500000*_tmp133 - 402262500000*_tmp134 + 1449014400000*_tmp135 - 89586225000*_tmp136 - 89586225000*_tmp137 + 402262500000*_tmp138 + _tmp140*_tmp141 - _tmp142*_tmp161 - _tmp142*_tmp164 + 166855268546*_tmp142 + 742529250000*_tmp143 - 742529250000*_tmp144 - 742529250000*_tmp145 - 742529250000*_tmp146 + 4663600315852*_tmp147 + _tmp148*_tmp178 - _tmp149*_tmp179 + _tmp150*_tmp169 - 4663600315852*_tmp150 - _tmp151*_tmp152 - _tmp151*_tmp155 + _tmp152*_tmp171 - _tmp154 + _tmp155*_tmp171 - _tmp156 - 179172450000*_tmp157 + 179172450000*_tmp158 + 179172450000*_tmp159 + 179172450000*_tmp160 - _tmp161*_tmp162 - _tmp162*_tmp163 - _tmp163*_tmp165 - _tmp164*_tmp165 - 667421074184*_tmp166 + _tmp173*_tmp174 + _tmp173*_tmp175 + 667421074184*_tmp176 - 667421074184*_tmp177 + _tmp22 - _tmp39 - _tmp40 + _tmp41 + _tmp42 - 1731993925000*m_wrist_3_link - 14762899854130;
    const double _tmp181 = 64814858750000*_tmp34;
    const double _tmp182 = 834276342730*_tmp12;
    const double _tmp183 = 23318001579260*_tmp114;
    const double _tmp184 = 16670625000000*_tmp38;
    const double _tmp185 = 1668552685460*_tmp12;
    const double _tmp186 = _tmp112*_tmp185;
    const double _tmp187 = _tmp113*_tmp185;
    const double _tmp188 = 3712646250000*_tmp19;
    const double _tmp189 = _tmp34*_tmp74;
    const double _tmp190 = _tmp15*_tmp182;
    const double _tmp191 = 895862250000*_tmp114;
    const double _tmp192 = 3337105370920*_tmp12;
    const double _tmp193 = _tmp114*_tmp192;
    const double _tmp194 = 4022625000000*_tmp35;
    const double _tmp195 = _tmp29*_tmp92;
    const double _tmp196 = _tmp15*_tmp185;
    const double _tmp197 = 23318001579260*_tmp18;
    const double _tmp198 = 46636003158520*_tmp18;
    const double _tmp199 = _tmp18*_tmp192;
    const double _tmp200 = _tmp19*_tmp195;
    const double _tmp201 = _tmp35*_tmp74;
    const double _tmp202 = _tmp100*_tmp30;
    const double _tmp203 = _tmp102*_tmp88;
    const double _tmp204 = 1668552685460*_tmp139;
    const double _tmp205 = 3337105370920*_tmp112;
    const double _tmp206 = 3337105370920*_tmp113;
    const double _tmp207 = 3337105370920*_tmp114;
    const double _tmp208 = _tmp18*_tmp196;
    const double _tmp209 = 6674210741840*_tmp12;
    const double _tmp210 = _tmp18*_tmp209;
    const double _tmp211 = _tmp15*_tmp199;
    const double _tmp212 = 6674210741840*_tmp114;
    const double _tmp213 = -6375000000000*_tmp102 - _tmp112*_tmp183 - _tmp112*_tmp188 + _tmp112*_tmp190 + _tmp112*_tmp193 + 39791333086180*_tmp112 + _tmp113*_tmp181 - _tmp113*_tmp183 + _tmp113*_tmp184 - _tmp113*_tmp188 + _tmp113*_tmp190 + _tmp113*_tmp193 - _tmp113*_tmp194 + 125845338131680*_tmp113 - _tmp114*_tmp185 + _tmp114*_tmp190 - 447931125000*_tmp114*m_wrist_3_link + 11659000789630*_tmp114 + _tmp115*_tmp191 + 7245072000000*_tmp115 + _tmp116*_tmp191 + 16276322000000*_tmp116 + 64814858750000*_tmp117 + 16670625000000*_tmp118 + 3712646250000*_tmp119 + _tmp120*_tmp204 + 3712646250000*_tmp121 + _tmp122*_tmp192 - _tmp122*_tmp196 - 79582666172360*_tmp122 - _tmp127*_tmp192 + _tmp127*_tmp196 + 79582666172360*_tmp127 + _tmp129*_tmp197 - _tmp129*_tmp199 + _tmp129*_tmp208 + _tmp130*_tmp197 - _tmp130*_tmp199 + _tmp130*_tmp208 - 14490144000000*_tmp131 - 4022625000000*_tmp133 - 4022625000000*_tmp134 + 14490144000000*_tmp135 - 895862250000*_tmp136 - 895862250000*_tmp137 + 4022625000000*_tmp138 + _tmp141*_tmp204 - _tmp142*_tmp205 - _tmp142*_tmp206 + 1668552685460*_tmp142 + 7425292500000*_tmp143 - 7425292500000*_tmp144 - 7425292500000*_tmp145 - 7425292500000*_tmp146 + 46636003158520*_tmp147 + _tmp150*_tmp209 - 46636003158520*_tmp150 - _tmp152*_tmp198 + _tmp152*_tmp210 - _tmp152*_tmp211 - _tmp155*_tmp198 + _tmp155*_tmp210 - _tmp155*_tmp211 - 1791724500000*_tmp157 + 1791724500000*_tmp158 + 1791724500000*_tmp159 + 1791724500000*_tmp160 - _tmp162*_tmp206 - _tmp162*_tmp207 - _tmp165*_tmp205 - _tmp165*_tmp207 - 6674210741840*_tmp166 - _tmp168*_tmp186 - _tmp168*_tmp187 + _tmp174*_tmp212 + _tmp175*_tmp212 + 6674210741840*_tmp176 - 6674210741840*_tmp177 + _tmp178*_tmp192 - _tmp179*_tmp193 - _tmp181 + _tmp182 - _tmp184 - _tmp186 - _tmp187 + _tmp188 - 22875832500000*_tmp189 + _tmp194 + 22875832500000*_tmp195 - 1419750000000*_tmp200 + 1419750000000*_tmp201 + 1419750000000*_tmp202 + 1419750000000*_tmp203 + 4022625000000*_tmp32 - 65295975000000*_tmp74 - 5883750000000*_tmp75 + 19945065000000*_tmp80 + 1637250000000*_tmp86 + 5883750000000*_tmp95;
    const double _tmp214 = 1529121650000*_tmp73;
    const double _tmp215 = 5006024750000*_tmp81;
    const double _tmp216 = 125522500000*_tmp94;
    const double _tmp217 = _tmp34*_tmp81;
    const double _tmp218 = 1753813825000*_tmp217;
    const double _tmp219 = 488750000000*_tmp104;
    const double _tmp220 = _tmp29*_tmp84;
    const double _tmp221 = 451087500000*_tmp82;
    const double _tmp222 = _tmp19*_tmp220;
    const double _tmp223 = 108847500000*_tmp222;
    const double _tmp224 = _tmp35*_tmp81;
    const double _tmp225 = _tmp79*_tmp84;
    const double _tmp226 = _tmp104*_tmp88;
    const double _tmp227 = -318750000000*_tmp102 + _tmp180 - 1143791625000*_tmp189 + 1143791625000*_tmp195 - 70987500000*_tmp200 + 70987500000*_tmp201 + 70987500000*_tmp202 + 70987500000*_tmp203 - 3264798750000*_tmp74 - 294187500000*_tmp75 + 997253250000*_tmp80 + 81862500000*_tmp86 + 294187500000*_tmp95;
    const double _tmp228 = 30582433000000*_tmp73;
    const double _tmp229 = 100120495000000*_tmp81;
    const double _tmp230 = 2510450000000*_tmp94;
    const double _tmp231 = 35076276500000*_tmp217;
    const double _tmp232 = 9775000000000*_tmp104;
    const double _tmp233 = 35076276500000*_tmp220;
    const double _tmp234 = 9021750000000*_tmp82;
    const double _tmp235 = 9021750000000*_tmp87;
    const double _tmp236 = 2176950000000*_tmp222;
    const double _tmp237 = 2176950000000*_tmp224;
    const double _tmp238 = 2176950000000*_tmp225;
    const double _tmp239 = 2176950000000*_tmp226;
    const double _tmp240 = _tmp213 - 21089939250000*m_wrist_3_link - 341294285207983;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -_tmp1*_tmp9*shoulder_pan_dot + _tmp10*left_wheel_dot - _tmp10*right_wheel_dot - _tmp106*_tmp107*left_wheel_dot + _tmp107*_tmp108*right_wheel_dot + (1.0/10000000000000.0)*_tmp17*(wrist_1_dot*wrist_1_dot) - 1.0/10000000000000.0*_tmp180*(shoulder_pan_dot*shoulder_pan_dot) + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot + _tmp21*shoulder_lift_dot*(_tmp24 - _tmp33 + 3240742937500*_tmp34 - _tmp36 + 833531250000*_tmp38) + _tmp21*shoulder_pan_dot*(_tmp34*(_tmp45*_tmp46 + _tmp45*_tmp52 + _tmp53*(_tmp54 - _tmp55 + _tmp56 + _tmp58 + 345489260375)) + _tmp65) + _tmp21*wrist_1_dot*(_tmp17 - _tmp20) + (1.0/10000000000000.0)*_tmp24*(elbow_dot*elbow_dot) + (1.0/46000000000000.0)*_tmp27*left_wheel_dot*wrist_2_dot + (1.0/46000000000000.0)*_tmp28*right_wheel_dot + (1.0/10000000000000.0)*_tmp28*shoulder_pan_dot + _tmp37*shoulder_pan_dot*(_tmp53*(_tmp67 + _tmp68 + _tmp69 - _tmp70 + _tmp71 + _tmp72 + 1998913813750) + _tmp65 + _tmp66*(_tmp46 + _tmp52)) + _tmp37*wrist_1_dot*(83427634273*_tmp12*_tmp15 - _tmp20 - _tmp33 - _tmp36 + 44793112500*m_wrist_3_link + 1197409921037) + _tmp6*elbow_dot + _tmp6*shoulder_lift_dot + _tmp6*wrist_1_dot - _tmp90*_tmp91*wrist_1_dot + _tmp91*shoulder_lift_dot*(-_tmp106 - _tmp109 - _tmp110 - _tmp111) + _tmp91*shoulder_pan_dot*(-_tmp214 - _tmp215 - _tmp216 - _tmp218 - _tmp219 + 1753813825000*_tmp220 - _tmp221 - _tmp223 + 108847500000*_tmp224 + 108847500000*_tmp225 + 108847500000*_tmp226 + _tmp227 + 451087500000*_tmp87) + _tmp96*_tmp97*wrist_1_dot + _tmp97*shoulder_lift_dot*(_tmp108 - _tmp109 - _tmp110 + _tmp111) + _tmp97*shoulder_pan_dot*(108847500000*_tmp18*_tmp34*_tmp45*_tmp80*m_wrist_3_link - _tmp214 - _tmp215 - _tmp216 - _tmp218 - _tmp219 - _tmp221 - _tmp223 - _tmp227 + 108847500000*_tmp29*_tmp30*_tmp45*_tmp80*m_wrist_3_link + 451087500000*_tmp29*_tmp53*_tmp80*m_wrist_3_link + 1753813825000*_tmp29*_tmp53*_tmp80 + 108847500000*_tmp30*_tmp34*_tmp53*_tmp80*m_wrist_3_link) + (1.0/2116000000000000.0)*(left_wheel_dot*left_wheel_dot)*(_tmp228 + _tmp229 + _tmp230 + _tmp231 + _tmp232 - _tmp233 + _tmp234 - _tmp235 + _tmp236 - _tmp237 - _tmp238 - _tmp239 - _tmp240) + (1.0/1058000000000000.0)*left_wheel_dot*right_wheel_dot*(_tmp213 - 15799939250000*m_wrist_3_link - 109560545207983) + (1.0/2116000000000000.0)*(right_wheel_dot*right_wheel_dot)*(-_tmp228 - _tmp229 - _tmp230 - _tmp231 - _tmp232 + _tmp233 - _tmp234 + _tmp235 - _tmp236 + _tmp237 + _tmp238 + _tmp239 - _tmp240) + (1.0/10000000000000.0)*(shoulder_lift_dot*shoulder_lift_dot)*(_tmp23 + _tmp39 + _tmp40 - _tmp41 - _tmp42 + 1717218425000*m_wrist_3_link + 12712055655242) + (1.0/20000000000000.0)*shoulder_pan_dot*wrist_1_dot*(2*_tmp25*(-_tmp44*_tmp5 + 103310475000*m_wrist_3_link) - _tmp26*_tmp43*_tmp8 + 83427634273*_tmp43*_tmp8) + (1.0/10000000000000.0)*(wrist_2_dot*wrist_2_dot)*(1266210000000 - _tmp13) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 999 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_kinetic_energy(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_kinetic_energy(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void mobile_ur5_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 999,
};

const nhgen_kernel_meta *mobile_ur5_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double yaw = _q[2 * _ld];
    const double left_wheel = _q[3 * _ld];
    const double right_wheel = _q[4 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    const double wrist_3_dot = _eta[7 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    const double g = _p[1 * _ld];
    /* Intermediate terms (486) */
    const double _tmp0 = -5.0/23.0*left_wheel_dot + (5.0/23.0)*right_wheel_dot;
    const double _tmp1 = nhgen_sin(yaw);
    const double _tmp2 = (1.0/20.0)*_tmp1;
    const double _tmp3 = _tmp2*left_wheel_dot + _tmp2*right_wheel_dot;
    const double _tmp4 = nhgen_cos(yaw);
    const double _tmp5 = (1.0/20.0)*_tmp4;
    const double _tmp6 = _tmp5*left_wheel_dot + _tmp5*right_wheel_dot;
    const double _tmp9 = nhgen_sin(left_wheel);
    const double _tmp11 = nhgen_cos(left_wheel);
    const double _tmp13 = (236666666667.0/100000000000000.0)*left_wheel_dot;
    const double _tmp14 = nhgen_sin(right_wheel);
    const double _tmp16 = nhgen_cos(right_wheel);
    const double _tmp18 = (236666666667.0/100000000000000.0)*right_wheel_dot;
    const double _tmp19 = nhgen_cos(shoulder_pan);
    const double _tmp20 = nhgen_sin(shoulder_pan);
    const double _tmp21 = nhgen_cos(shoulder_lift);
    const double _tmp23 = nhgen_sin(shoulder_lift);
    const double _tmp29 = nhgen_cos(elbow);
    const double _tmp30 = nhgen_sin(elbow);
    const double _tmp38 = nhgen_sin(wrist_1);
    const double _tmp39 = nhgen_cos(wrist_1);
    const double _tmp45 = nhgen_cos(wrist_2);
    const double _tmp46 = nhgen_sin(wrist_2);
    const double _tmp51 = nhgen_cos(wrist_3);
    const double _tmp52 = nhgen_sin(wrist_3);
    const double _tmp80 = (1329671.0/46000000.0)*_tmp19;
    const double _tmp81 = _tmp20*_tmp21;
    const double _tmp82 = (870613.0/9200000.0)*_tmp81;
    const double _tmp83 = _tmp19*m_wrist_3_link;
    const double _tmp84 = (2183.0/920000.0)*_tmp83;
    const double _tmp85 = _tmp29*_tmp81;
    const double _tmp86 = (3050111.0/92000000.0)*_tmp85;
    const double _tmp87 = _tmp20*m_wrist_3_link;
    const double _tmp88 = _tmp21*_tmp87;
    const double _tmp89 = (17.0/1840.0)*_tmp88;
    const double _tmp90 = _tmp20*_tmp23;
    const double _tmp91 = _tmp30*_tmp90;
    const double _tmp92 = (3050111.0/92000000.0)*_tmp91;
    const double _tmp93 = _tmp29*_tmp88;
    const double _tmp94 = (1569.0/184000.0)*_tmp93;
    const double _tmp95 = _tmp23*_tmp87;
    const double _tmp96 = _tmp30*_tmp95;
    const double _tmp97 = (1569.0/184000.0)*_tmp96;
    const double _tmp98 = _tmp38*m_wrist_3_link;
    const double _tmp99 = _tmp91*_tmp98;
    const double _tmp100 = (1893.0/920000.0)*_tmp99;
    const double _tmp101 = _tmp29*_tmp98;
    const double _tmp102 = _tmp101*_tmp81;
    const double _tmp103 = (1893.0/920000.0)*_tmp102;
    const double _tmp104 = _tmp23*_tmp29;
    const double _tmp105 = _tmp104*_tmp39;
    const double _tmp106 = (1893.0/920000.0)*_tmp87;
    const double _tmp107 = _tmp105*_tmp106;
    const double _tmp108 = _tmp21*_tmp30;
    const double _tmp109 = _tmp108*_tmp39;
    const double _tmp110 = _tmp106*_tmp109;
    const double _tmp111 = (51851887.0/846400000.0)*_tmp29;
    const double _tmp112 = (_tmp38*_tmp38);
    const double _tmp113 = (_tmp52*_tmp52);
    const double _tmp114 = (83427634273.0/105800000000000.0)*_tmp113;
    const double _tmp115 = (_tmp23*_tmp23);
    const double _tmp116 = (_tmp30*_tmp30);
    const double _tmp117 = _tmp115*_tmp116;
    const double _tmp118 = (83427634273.0/52900000000000.0)*_tmp113;
    const double _tmp119 = _tmp116*_tmp118;
    const double _tmp120 = _tmp115*_tmp118;
    const double _tmp121 = (50691307781.0/2300000000000.0)*_tmp112;
    const double _tmp122 = _tmp112*m_wrist_3_link;
    const double _tmp123 = _tmp19*_tmp21;
    const double _tmp124 = _tmp29*m_wrist_3_link;
    const double _tmp125 = _tmp116*m_wrist_3_link;
    const double _tmp126 = (2970117.0/846400000.0)*_tmp98;
    const double _tmp127 = _tmp115*m_wrist_3_link;
    const double _tmp128 = _tmp123*_tmp29;
    const double _tmp129 = _tmp127*_tmp38;
    const double _tmp130 = _tmp116*_tmp127;
    const double _tmp131 = _tmp21*_tmp83;
    const double _tmp132 = _tmp127*_tmp29;
    const double _tmp133 = _tmp39*m_wrist_3_link;
    const double _tmp134 = _tmp133*_tmp30;
    const double _tmp135 = (3583449.0/4232000000.0)*_tmp112;
    const double _tmp136 = _tmp19*_tmp23;
    const double _tmp137 = _tmp136*_tmp30;
    const double _tmp138 = _tmp108*_tmp23;
    const double _tmp139 = _tmp112*_tmp117;
    const double _tmp140 = (83427634273.0/26450000000000.0)*_tmp113;
    const double _tmp141 = _tmp117*_tmp140;
    const double _tmp142 = _tmp112*_tmp140;
    const double _tmp143 = (_tmp46*_tmp46);
    const double _tmp144 = _tmp114*_tmp143;
    const double _tmp145 = _tmp113*_tmp139;
    const double _tmp146 = _tmp119*_tmp143;
    const double _tmp147 = _tmp112*_tmp143;
    const double _tmp148 = _tmp112*_tmp130;
    const double _tmp149 = _tmp132*_tmp38;
    const double _tmp150 = _tmp30*_tmp39;
    const double _tmp151 = _tmp127*_tmp150;
    const double _tmp152 = _tmp131*_tmp29;
    const double _tmp153 = _tmp23*_tmp83;
    const double _tmp154 = _tmp153*_tmp30;
    const double _tmp155 = _tmp23*m_wrist_3_link;
    const double _tmp156 = _tmp108*_tmp155;
    const double _tmp157 = _tmp130*_tmp38;
    const double _tmp158 = _tmp124*_tmp150;
    const double _tmp159 = _tmp155*_tmp39;
    const double _tmp160 = _tmp159*_tmp21;
    const double _tmp161 = _tmp29*_tmp38;
    const double _tmp162 = _tmp150*_tmp161;
    const double _tmp163 = _tmp21*_tmp39;
    const double _tmp164 = _tmp23*_tmp38;
    const double _tmp165 = _tmp163*_tmp164;
    const double _tmp166 = _tmp104*_tmp108;
    const double _tmp167 = _tmp116*_tmp165;
    const double _tmp168 = _tmp115*_tmp162;
    const double _tmp169 = _tmp112*_tmp166;
    const double _tmp170 = _tmp101*_tmp150;
    const double _tmp171 = _tmp163*_tmp23;
    const double _tmp172 = _tmp171*_tmp98;
    const double _tmp173 = _tmp125*_tmp171;
    const double _tmp174 = _tmp132*_tmp150;
    const double _tmp175 = _tmp138*_tmp98;
    const double _tmp176 = _tmp137*_tmp98;
    const double _tmp177 = _tmp101*_tmp123;
    const double _tmp178 = (5679.0/4232000.0)*_tmp83;
    const double _tmp179 = _tmp124*_tmp23;
    const double _tmp180 = _tmp163*_tmp179;
    const double _tmp181 = _tmp124*_tmp138;
    const double _tmp182 = _tmp45*_tmp51;
    const double _tmp183 = (83427634273.0/52900000000000.0)*_tmp182;
    const double _tmp184 = _tmp30*_tmp52;
    const double _tmp185 = _tmp184*_tmp29;
    const double _tmp186 = _tmp21*_tmp52;
    const double _tmp187 = _tmp186*_tmp23;
    const double _tmp188 = _tmp39*_tmp51;
    const double _tmp189 = _tmp38*_tmp52;
    const double _tmp190 = _tmp189*_tmp45;
    const double _tmp191 = _tmp188*_tmp190;
    const double _tmp192 = (83427634273.0/26450000000000.0)*_tmp116;
    const double _tmp193 = _tmp182*_tmp187;
    const double _tmp194 = (83427634273.0/26450000000000.0)*_tmp115;
    const double _tmp195 = _tmp182*_tmp185;
    const double _tmp196 = (83427634273.0/26450000000000.0)*_tmp112;
    const double _tmp197 = _tmp166*_tmp98;
    const double _tmp198 = _tmp116*_tmp172;
    const double _tmp199 = _tmp149*_tmp150;
    const double _tmp200 = _tmp112*_tmp181;
    const double _tmp201 = (83427634273.0/13225000000000.0)*_tmp113;
    const double _tmp202 = _tmp118*_tmp143;
    const double _tmp203 = _tmp140*_tmp143;
    const double _tmp204 = _tmp143*_tmp166;
    const double _tmp205 = _tmp117*_tmp191;
    const double _tmp206 = (83427634273.0/13225000000000.0)*_tmp112;
    const double _tmp207 = _tmp116*_tmp193;
    const double _tmp208 = _tmp115*_tmp195;
    const double _tmp209 = _tmp166*_tmp191;
    const double _tmp210 = (32181.0/8464000.0)*_tmp101 + _tmp105*_tmp178 + _tmp109*_tmp178 + _tmp111*_tmp115 - _tmp111 - _tmp112*_tmp118 + _tmp112*_tmp144 - _tmp112*_tmp146 + (50691307781.0/4600000000000.0)*_tmp112 + _tmp114 - _tmp115*_tmp121 + _tmp115*_tmp142 + _tmp115*_tmp144 - _tmp115*_tmp146 + (786533363323.0/6612500000000.0)*_tmp115 - _tmp116*_tmp121 - _tmp116*_tmp126 + _tmp116*_tmp142 + _tmp116*_tmp144 + (1989566654309.0/52900000000000.0)*_tmp116 - 1989566654309.0/26450000000000.0*_tmp117 - _tmp119 - _tmp120*_tmp147 - _tmp120 - 3583449.0/8464000000.0*_tmp122 - 2611839.0/42320000.0*_tmp123 - 26673.0/1692800.0*_tmp124 + _tmp125*_tmp135 + (452817.0/66125000.0)*_tmp125 + _tmp126 + _tmp127*_tmp135 + (8138161.0/529000000.0)*_tmp127 - 9150333.0/423200000.0*_tmp128 - 2970117.0/846400000.0*_tmp129 - 452817.0/33062500.0*_tmp130 - 51.0/8464.0*_tmp131 + (26673.0/1692800.0)*_tmp132 + (32181.0/8464000.0)*_tmp134 + (9150333.0/423200000.0)*_tmp137 + (51851887.0/846400000.0)*_tmp138 + (50691307781.0/1150000000000.0)*_tmp139 - _tmp140*_tmp162 - _tmp140*_tmp165 - _tmp140*_tmp166 + _tmp141*_tmp147 + _tmp141 - _tmp142*_tmp204 - 83427634273.0/13225000000000.0*_tmp145 - 3583449.0/2116000000.0*_tmp148 - 32181.0/8464000.0*_tmp149 - 32181.0/8464000.0*_tmp151 - 4707.0/846400.0*_tmp152 + (4707.0/846400.0)*_tmp154 + (26673.0/1692800.0)*_tmp156 + (2970117.0/423200000.0)*_tmp157 + (2970117.0/846400000.0)*_tmp158 + (2970117.0/846400000.0)*_tmp160 + _tmp162*_tmp202 + (50691307781.0/2300000000000.0)*_tmp162 + _tmp165*_tmp202 + (50691307781.0/2300000000000.0)*_tmp165 + _tmp166*_tmp202 + (1989566654309.0/26450000000000.0)*_tmp166 + _tmp167*_tmp201 - _tmp167*_tmp203 - 50691307781.0/1150000000000.0*_tmp167 + _tmp168*_tmp201 - _tmp168*_tmp203 - 50691307781.0/1150000000000.0*_tmp168 + _tmp169*_tmp201 - 50691307781.0/1150000000000.0*_tmp169 - 3583449.0/4232000000.0*_tmp170 - 3583449.0/4232000000.0*_tmp172 - 2970117.0/423200000.0*_tmp173 - 2970117.0/423200000.0*_tmp174 - 32181.0/8464000.0*_tmp175 - 5679.0/4232000.0*_tmp176 + (5679.0/4232000.0)*_tmp177 + (32181.0/8464000.0)*_tmp180 + (452817.0/33062500.0)*_tmp181 + _tmp183*_tmp185 + _tmp183*_tmp187 - _tmp191*_tmp192 - _tmp191*_tmp194 + (83427634273.0/52900000000000.0)*_tmp191 - _tmp192*_tmp193 - _tmp193*_tmp196 - _tmp194*_tmp195 - _tmp195*_tmp196 - 2970117.0/423200000.0*_tmp197 + (3583449.0/2116000000.0)*_tmp198 + (3583449.0/2116000000.0)*_tmp199 + (3989013.0/211600000.0)*_tmp20 + (3583449.0/2116000000.0)*_tmp200 + (83427634273.0/13225000000000.0)*_tmp205 + _tmp206*_tmp207 + _tmp206*_tmp208 - 83427634273.0/13225000000000.0*_tmp209 + (6549.0/4232000.0)*_tmp87;
    const double _tmp211 = _tmp210 - 84359757.0/4232000000.0*m_wrist_3_link - 341294285207983.0/1058000000000000.0;
    const double _tmp212 = _tmp210 - 63199757.0/4232000000.0*m_wrist_3_link - 109560545207983.0/1058000000000000.0;
    const double _tmp213 = (1329671.0/20000000.0)*_tmp19;
    const double _tmp214 = (870613.0/4000000.0)*_tmp81;
    const double _tmp215 = (2183.0/400000.0)*_tmp83;
    const double _tmp216 = (3050111.0/40000000.0)*_tmp85;
    const double _tmp217 = (17.0/800.0)*_tmp88;
    const double _tmp218 = (1569.0/80000.0)*_tmp93;
    const double _tmp219 = (1893.0/400000.0)*_tmp99;
    const double _tmp220 = (1893.0/400000.0)*_tmp87;
    const double _tmp221 = (51851887.0/184000000.0)*_tmp29;
    const double _tmp222 = (83427634273.0/23000000000000.0)*_tmp113;
    const double _tmp223 = (83427634273.0/11500000000000.0)*_tmp113;
    const double _tmp224 = _tmp116*_tmp223;
    const double _tmp225 = _tmp115*_tmp223;
    const double _tmp226 = (50691307781.0/500000000000.0)*_tmp112;
    const double _tmp227 = (2970117.0/184000000.0)*_tmp98;
    const double _tmp228 = (3583449.0/920000000.0)*_tmp112;
    const double _tmp229 = (83427634273.0/5750000000000.0)*_tmp113;
    const double _tmp230 = _tmp112*_tmp229;
    const double _tmp231 = _tmp143*_tmp222;
    const double _tmp232 = (5679.0/1840000.0)*_tmp83;
    const double _tmp233 = _tmp139*_tmp143;
    const double _tmp234 = (83427634273.0/11500000000000.0)*_tmp182;
    const double _tmp235 = (83427634273.0/5750000000000.0)*_tmp116;
    const double _tmp236 = (83427634273.0/5750000000000.0)*_tmp115;
    const double _tmp237 = (83427634273.0/5750000000000.0)*_tmp112;
    const double _tmp238 = (83427634273.0/2875000000000.0)*_tmp113;
    const double _tmp239 = _tmp143*_tmp223;
    const double _tmp240 = _tmp143*_tmp229;
    const double _tmp241 = (83427634273.0/2875000000000.0)*_tmp112;
    const double _tmp242 = (32181.0/1840000.0)*_tmp101 + _tmp105*_tmp232 + _tmp109*_tmp232 - _tmp112*_tmp223 + _tmp112*_tmp231 + (50691307781.0/1000000000000.0)*_tmp112 + _tmp115*_tmp221 - _tmp115*_tmp226 + _tmp115*_tmp230 + _tmp115*_tmp231 + (786533363323.0/1437500000000.0)*_tmp115 - _tmp116*_tmp226 - _tmp116*_tmp227 + _tmp116*_tmp230 + _tmp116*_tmp231 + (1989566654309.0/11500000000000.0)*_tmp116 - _tmp117*_tmp143*_tmp223 + _tmp117*_tmp229 - 1989566654309.0/5750000000000.0*_tmp117 - 3583449.0/1840000000.0*_tmp122 - 2611839.0/18400000.0*_tmp123 - 26673.0/368000.0*_tmp124 + _tmp125*_tmp228 + (452817.0/14375000.0)*_tmp125 + _tmp127*_tmp228 + (8138161.0/115000000.0)*_tmp127 - 9150333.0/184000000.0*_tmp128 - 2970117.0/184000000.0*_tmp129 - 452817.0/7187500.0*_tmp130 - 51.0/3680.0*_tmp131 + (26673.0/368000.0)*_tmp132 + (32181.0/1840000.0)*_tmp134 + (9150333.0/184000000.0)*_tmp137 + (51851887.0/184000000.0)*_tmp138 + (50691307781.0/250000000000.0)*_tmp139 - 83427634273.0/2875000000000.0*_tmp145 - _tmp147*_tmp224 - _tmp147*_tmp225 - 3583449.0/460000000.0*_tmp148 - 32181.0/1840000.0*_tmp149 - 32181.0/1840000.0*_tmp151 - 4707.0/368000.0*_tmp152 + (4707.0/368000.0)*_tmp154 + (26673.0/368000.0)*_tmp156 + (2970117.0/92000000.0)*_tmp157 + (2970117.0/184000000.0)*_tmp158 + (2970117.0/184000000.0)*_tmp160 - _tmp162*_tmp229 + _tmp162*_tmp239 + (50691307781.0/500000000000.0)*_tmp162 - _tmp165*_tmp229 + _tmp165*_tmp239 + (50691307781.0/500000000000.0)*_tmp165 - _tmp166*_tmp229 + _tmp166*_tmp239 + (1989566654309.0/5750000000000.0)*_tmp166 + _tmp167*_tmp238 - _tmp167*_tmp240 - 50691307781.0/250000000000.0*_tmp167 + _tmp168*_tmp238 - _tmp168*_tmp240 - 50691307781.0/250000000000.0*_tmp168 + _tmp169*_tmp238 - 50691307781.0/250000000000.0*_tmp169 - 3583449.0/920000000.0*_tmp170 - 3583449.0/920000000.0*_tmp172 - 2970117.0/92000000.0*_tmp173 - 2970117.0/92000000.0*_tmp174 - 32181.0/1840000.0*_tmp175 - 5679.0/1840000.0*_tmp176 + (5679.0/1840000.0)*_tmp177 + (32181.0/1840000.0)*_tmp180 + (452817.0/7187500.0)*_tmp181 + _tmp185*_tmp234 + _tmp187*_tmp234 - _tmp191*_tmp235 - _tmp191*_tmp236 + (83427634273.0/11500000000000.0)*_tmp191 - _tmp193*_tmp235 - _tmp193*_tmp237 - _tmp195*_tmp236 - _tmp195*_tmp237 - 2970117.0/92000000.0*_tmp197 + (3583449.0/460000000.0)*_tmp198 + (3583449.0/460000000.0)*_tmp199 + (3989013.0/92000000.0)*_tmp20 + (3583449.0/460000000.0)*_tmp200 - _tmp204*_tmp230 + (83427634273.0/2875000000000.0)*_tmp205 + _tmp207*_tmp241 + _tmp208*_tmp241 - 83427634273.0/2875000000000.0*_tmp209 - _tmp221 + _tmp222 - _tmp224 - _tmp225 + _tmp227 + _tmp229*_tmp233 + (6549.0/1840000.0)*_tmp87 - 69279757.0/920000000.0*m_wrist_3_link - 1476289985413.0/2300000000000.0;
    const double _tmp243 = (1893.0/400000.0)*_tmp102 + _tmp105*_tmp220 + _tmp109*_tmp220 - _tmp213 - _tmp214 - _tmp215 - _tmp216 - _tmp217 - _tmp218 - _tmp219 + _tmp242 + (3050111.0/40000000.0)*_tmp91 + (1569.0/80000.0)*_tmp96;
    const double _tmp244 = (870613.0/4000000.0)*_tmp136;
    const double _tmp245 = (17.0/800.0)*_tmp153;
    const double _tmp246 = _tmp104*_tmp19;
    const double _tmp247 = (3050111.0/40000000.0)*_tmp246;
    const double _tmp248 = _tmp123*_tmp30;
    const double _tmp249 = (3050111.0/40000000.0)*_tmp248;
    const double _tmp250 = (1569.0/80000.0)*_tmp83;
    const double _tmp251 = _tmp104*_tmp250;
    const double _tmp252 = _tmp108*_tmp250;
    const double _tmp253 = (1893.0/400000.0)*_tmp152*_tmp39;
    const double _tmp254 = (4132419.0/1840000000.0)*_tmp98;
    const double _tmp255 = _tmp104*_tmp20;
    const double _tmp256 = (5679.0/1840000.0)*_tmp98;
    const double _tmp257 = _tmp30*_tmp81;
    const double _tmp258 = _tmp222*_tmp46;
    const double _tmp259 = _tmp258*_tmp45;
    const double _tmp260 = (83427634273.0/23000000000000.0)*_tmp46;
    const double _tmp261 = _tmp39*_tmp45;
    const double _tmp262 = _tmp258*_tmp261;
    const double _tmp263 = _tmp189*_tmp51;
    const double _tmp264 = _tmp260*_tmp263;
    const double _tmp265 = _tmp188*_tmp23;
    const double _tmp266 = -_tmp104*_tmp254 + _tmp104*_tmp262 + _tmp104*_tmp264 - _tmp108*_tmp254 + _tmp108*_tmp262 + _tmp108*_tmp264 + (4132419.0/1840000000.0)*_tmp124*_tmp163 + (5679.0/1840000.0)*_tmp150*_tmp95 - 4132419.0/1840000000.0*_tmp159*_tmp30 + _tmp161*_tmp21*_tmp259 - _tmp164*_tmp259*_tmp30 + _tmp184*_tmp260*_tmp265 - _tmp186*_tmp188*_tmp260*_tmp29 + _tmp255*_tmp256 + _tmp256*_tmp257 - 5679.0/1840000.0*_tmp39*_tmp93;
    const double _tmp267 = -1893.0/400000.0*_tmp19*_tmp21*_tmp30*_tmp38*m_wrist_3_link - 1893.0/400000.0*_tmp19*_tmp23*_tmp29*_tmp38*m_wrist_3_link - 1893.0/400000.0*_tmp19*_tmp23*_tmp30*_tmp39*m_wrist_3_link + _tmp253 + _tmp266;
    const double _tmp268 = (4707.0/368000.0)*_tmp87;
    const double _tmp269 = -_tmp104*_tmp268 + (2763914083.0/184000000000.0)*_tmp104 - _tmp108*_tmp268 + (3425127.0/368000000.0)*_tmp108*m_wrist_3_link + (2763914083.0/184000000000.0)*_tmp108 + (3425127.0/368000000.0)*_tmp179 - 9150333.0/184000000.0*_tmp255 - 9150333.0/184000000.0*_tmp257;
    const double _tmp270 = _tmp247 + _tmp249 + _tmp251 + _tmp252 + _tmp267 + _tmp269;
    const double _tmp271 = (37111.0/3680000.0)*_tmp155 + (69527437.0/800000000.0)*_tmp23 - 2611839.0/18400000.0*_tmp90 - 51.0/3680.0*_tmp95;
    const double _tmp272 = -_tmp244 - _tmp245 - _tmp270 - _tmp271;
    const double _tmp273 = -_tmp270;
    const double _tmp274 = -_tmp267;
    const double _tmp275 = elbow + shoulder_lift + wrist_1;
    const double _tmp276 = nhgen_sin(_tmp275);
    const double _tmp277 = 2*wrist_3;
    const double _tmp278 = nhgen_sin(_tmp277);
    const double _tmp279 = nhgen_cos(_tmp277);
    const double _tmp280 = nhgen_cos(_tmp275);
    const double _tmp281 = _tmp280*(83427634273*_tmp279 + 2448992365727);
    const double _tmp282 = -83427634273.0/46000000000000.0*_tmp276*_tmp278*_tmp45 + (1.0/46000000000000.0)*_tmp281;
    const double _tmp283 = _tmp276*_tmp46;
    const double _tmp284 = (3725320249.0/1000000000000.0)*_tmp283;
    const double _tmp285 = (1893.0/400000.0)*_tmp20*_tmp21*_tmp29*_tmp38*m_wrist_3_link + (1893.0/400000.0)*_tmp20*_tmp21*_tmp30*_tmp39*m_wrist_3_link + (1893.0/400000.0)*_tmp20*_tmp23*_tmp29*_tmp39*m_wrist_3_link + (1569.0/80000.0)*_tmp20*_tmp23*_tmp30*m_wrist_3_link + (3050111.0/40000000.0)*_tmp20*_tmp23*_tmp30 - _tmp213 - _tmp214 - _tmp215 - _tmp216 - _tmp217 - _tmp218 - _tmp219 - _tmp242;
    const double _tmp286 = (1893.0/400000.0)*_tmp98;
    const double _tmp287 = (1893.0/400000.0)*_tmp150*_tmp153 + _tmp246*_tmp286 + _tmp248*_tmp286 - _tmp253 + _tmp266;
    const double _tmp288 = -_tmp247 - _tmp249 - _tmp251 - _tmp252 + _tmp269 + _tmp287;
    const double _tmp289 = -_tmp244 - _tmp245 + _tmp271 + _tmp288;
    const double _tmp290 = -_tmp282;
    const double _tmp291 = -_tmp284;
    const double _tmp292 = (2970117.0/40000000.0)*_tmp98;
    const double _tmp293 = (83427634273.0/5000000000000.0)*_tmp113;
    const double _tmp294 = (32181.0/400000.0)*_tmp134;
    const double _tmp295 = (32181.0/400000.0)*_tmp101;
    const double _tmp296 = (51851887.0/40000000.0)*_tmp29;
    const double _tmp297 = (3583449.0/200000000.0)*_tmp112;
    const double _tmp298 = (83427634273.0/2500000000000.0)*_tmp182;
    const double _tmp299 = (83427634273.0/1250000000000.0)*_tmp113;
    const double _tmp300 = _tmp112*_tmp299;
    const double _tmp301 = _tmp143*_tmp293;
    const double _tmp302 = (83427634273.0/625000000000.0)*_tmp113;
    const double _tmp303 = (83427634273.0/2500000000000.0)*_tmp113*_tmp143;
    const double _tmp304 = (83427634273.0/625000000000.0)*_tmp112;
    const double _tmp305 = 51655237500*_tmp133;
    const double _tmp306 = 83427634273*_tmp46;
    const double _tmp307 = _tmp306*_tmp52;
    const double _tmp308 = _tmp307*(-_tmp188 + _tmp190);
    const double _tmp309 = (1.0/5000000000000.0)*_tmp29;
    const double _tmp310 = 214070437500*m_wrist_3_link;
    const double _tmp311 = 51655237500*_tmp98;
    const double _tmp312 = _tmp263*_tmp306;
    const double _tmp313 = _tmp113*_tmp306;
    const double _tmp314 = _tmp261*_tmp313;
    const double _tmp315 = _tmp313*_tmp45;
    const double _tmp316 = (1.0/5000000000000.0)*_tmp30*(-51655237500*_tmp159 + _tmp163*_tmp315 - _tmp164*_tmp315 + _tmp21*_tmp310 - _tmp21*_tmp311 + _tmp21*_tmp312 + 345489260375*_tmp21 + _tmp265*_tmp307);
    const double _tmp317 = _tmp21*_tmp309*(_tmp305 + _tmp308) + (1.0/5000000000000.0)*_tmp23*(_tmp29*_tmp310 - _tmp29*_tmp311 + _tmp29*_tmp312 + _tmp29*_tmp314 + 345489260375*_tmp29 + 231943750000*m_wrist_3_link + 1998913813750) + _tmp316;
    const double _tmp318 = _tmp309*(_tmp21*_tmp305 + _tmp21*_tmp308 + _tmp23*(_tmp310 - _tmp311 + _tmp312 + _tmp314 + 345489260375)) + _tmp316;
    const double _tmp319 = (83427634273.0/20000000000000.0)*_tmp276*nhgen_sin(2*wrist_2);
    const double _tmp320 = _tmp278*_tmp46;
    const double _tmp321 = -_tmp279*_tmp319 + (1.0/10000000000000.0)*_tmp280*(-83427634273*_tmp320 + 103310475000*m_wrist_3_link) + _tmp319;
    const double _tmp322 = (83427634273.0/10000000000000.0)*_tmp276*_tmp278*_tmp45 - 1.0/10000000000000.0*_tmp281;
    const double _tmp323 = -85682365727.0/5000000000000.0*_tmp283;
    const double _tmp324 = -_tmp292 + _tmp301;
    const double _tmp325 = (32181.0/800000.0)*_tmp101;
    const double _tmp326 = (32181.0/800000.0)*_tmp134;
    const double _tmp327 = _tmp324 + (32563737.0/200000000.0)*m_wrist_3_link + 1007779537673.0/1250000000000.0;
    const double _tmp328 = (26673.0/160000.0)*_tmp124 + (51851887.0/80000000.0)*_tmp29 - _tmp325 - _tmp326 + _tmp327;
    const double _tmp329 = (2970117.0/80000000.0)*_tmp98;
    const double _tmp330 = (83427634273.0/5000000000000.0)*_tmp113*_tmp143 - _tmp325 - _tmp326 - _tmp329 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp331 = (83427634273.0/10000000000000.0)*_tmp320;
    const double _tmp332 = (85682365727.0/5000000000000.0)*_tmp45;
    const double _tmp333 = _tmp301 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp334 = -_tmp329 + _tmp333;
    const double _ne0 = -_tmp0*_tmp3;
    const double _ne1 = _tmp0*_tmp6;
    const double _ne2 = _tmp0;
    const double _tmp7 = (_ne2*_ne2);
    const double _tmp8 = (23.0/100.0)*_tmp7;
    const double _tmp10 = _ne2*_tmp9;
    const double _tmp12 = _ne2*_tmp11;
    const double _tmp15 = _ne2*_tmp14;
    const double _tmp17 = _ne2*_tmp16;
    const double _ne3 = _ne0*_tmp4 + _ne1*_tmp1;
    const double _ne4 = -_ne0*_tmp1 + _ne1*_tmp4;
    const double _ne5 = 24*_ne3 + (2.0/5.0)*_tmp7;
    const double _ne6 = 24*_ne4;
    const double _ne9 = -1.0/60.0*_ne6;
    const double _ne10 = _ne4 - _tmp8;
    const double _ne11 = -_tmp10;
    const double _ne12 = _tmp12;
    const double _ne13 = -_tmp12*left_wheel_dot;
    const double _ne14 = -_tmp10*left_wheel_dot;
    const double _ne15 = _ne3*_tmp11 - _tmp9*g;
    const double _tmp64 = _ne15*_tmp11;
    const double _ne16 = _ne3*_tmp9 + _tmp11*g;
    const double _tmp65 = _ne16*_tmp9;
    const double _ne17 = -_ne12*_tmp13 + (263333333333.0/100000000000000.0)*_ne13;
    const double _ne18 = _ne11*_tmp13 + (263333333333.0/100000000000000.0)*_ne14;
    const double _ne19 = _ne4 + _tmp8;
    const double _ne20 = -_tmp15;
    const double _ne21 = _tmp17;
    const double _ne22 = -_tmp17*right_wheel_dot;
    const double _ne23 = -_tmp15*right_wheel_dot;
    const double _ne24 = _ne3*_tmp16 - _tmp14*g;
    const double _tmp68 = _ne24*_tmp16;
    const double _ne25 = _ne3*_tmp14 + _tmp16*g;
    const double _tmp69 = _ne25*_tmp14;
    const double _ne26 = -_ne21*_tmp18 + (263333333333.0/100000000000000.0)*_ne22;
    const double _ne27 = _ne20*_tmp18 + (263333333333.0/100000000000000.0)*_ne23;
    const double _ne28 = _ne3 - 3.0/20.0*_tmp7;
    const double _ne29 = _ne2 + shoulder_pan_dot;
    const double _tmp22 = _ne29*_tmp21;
    const double _tmp24 = _ne29*_tmp23;
    const double _ne30 = _ne28*_tmp19 + _ne4*_tmp20;
    const double _ne31 = -_ne28*_tmp20 + _ne4*_tmp19;
    const double _ne32 = (37.0/10.0)*_ne30;
    const double _ne33 = (37.0/10.0)*_ne31;
    const double _ne35 = -2717.0/20000.0*(_ne29*_ne29) + _ne31;
    const double _ne36 = -_tmp22;
    const double _tmp26 = (_ne36*_ne36);
    const double _ne37 = -_tmp24;
    const double _tmp25 = (58751.0/25000.0)*_ne37;
    const double _tmp27 = (21178327591.0/100000000000.0)*_ne37;
    const double _tmp28 = (1197.0/10000.0)*_ne37 + (17.0/40.0)*shoulder_lift_dot;
    const double _tmp31 = _ne36*_tmp29 - _ne37*_tmp30;
    const double _tmp32 = _ne36*_tmp30 + _ne37*_tmp29;
    const double _ne38 = _tmp24*shoulder_lift_dot;
    const double _ne39 = -_tmp22*shoulder_lift_dot;
    const double _ne40 = -_ne30*_tmp23 - _tmp21*g;
    const double _ne41 = _ne30*_tmp21 - _tmp23*g;
    const double _ne42 = _ne36*_tmp25 + (8393.0/1000.0)*_ne40;
    const double _ne43 = (8393.0/1000.0)*_ne35 - 58751.0/25000.0*_ne38 + _tmp25*shoulder_lift_dot;
    const double _ne44 = (8393.0/1000.0)*_ne41 - 58751.0/25000.0*_tmp26 - 58751.0/25000.0*(shoulder_lift_dot*shoulder_lift_dot);
    const double _ne45 = (22689067591.0/100000000000.0)*_ne38 - 7.0/25.0*_ne43 - _tmp27*shoulder_lift_dot;
    const double _ne46 = _ne36*_tmp27 + (7.0/25.0)*_ne42;
    const double _ne47 = (75537.0/5000000.0)*_ne39;
    const double _ne48 = (17.0/40.0)*_ne36*_ne37 - 1197.0/10000.0*_ne36*shoulder_lift_dot + (1197.0/10000.0)*_ne39 + _ne40;
    const double _ne49 = _ne35 + _ne37*_tmp28 - 17.0/40.0*_ne38 + (1197.0/10000.0)*_tmp26;
    const double _ne50 = -1197.0/10000.0*_ne38 + _ne41 - 17.0/40.0*_tmp26 - _tmp28*shoulder_lift_dot;
    const double _ne51 = _tmp31;
    const double _tmp34 = (_ne51*_ne51);
    const double _ne52 = elbow_dot + shoulder_lift_dot;
    const double _tmp35 = (_ne52*_ne52);
    const double _ne53 = _tmp32;
    const double _tmp33 = (91.0/160.0)*_ne53;
    const double _tmp36 = (11337078389.0/250000000000.0)*_ne53;
    const double _tmp37 = (1569.0/4000.0)*_ne53;
    const double _tmp40 = -_ne51*_tmp38 - _ne53*_tmp39;
    const double _tmp41 = _ne51*_tmp39 - _ne53*_tmp38;
    const double _ne54 = _ne38*_tmp29 - _ne39*_tmp30 - _tmp32*elbow_dot;
    const double _ne55 = _ne38*_tmp30 + _ne39*_tmp29 + _tmp31*elbow_dot;
    const double _ne56 = _ne48*_tmp29 - _ne50*_tmp30;
    const double _ne57 = _ne48*_tmp30 + _ne50*_tmp29;
    const double _ne58 = _ne51*_tmp33 + (91.0/40.0)*_ne56;
    const double _ne59 = (91.0/40.0)*_ne49 + _ne52*_tmp33 - 91.0/160.0*_ne54;
    const double _ne60 = (91.0/40.0)*_ne57 - 91.0/160.0*_tmp34 - 91.0/160.0*_tmp35;
    const double _ne61 = -_ne52*_tmp36 + (12360828389.0/250000000000.0)*_ne54 - 1.0/4.0*_ne59;
    const double _ne62 = _ne51*_tmp36 + (1.0/4.0)*_ne58;
    const double _ne63 = (819.0/200000.0)*_ne55;
    const double _ne64 = _ne51*_tmp37 + _ne56;
    const double _ne65 = _ne49 + _ne52*_tmp37 - 1569.0/4000.0*_ne54;
    const double _ne66 = _ne57 - 1569.0/4000.0*_tmp34 - 1569.0/4000.0*_tmp35;
    const double _ne67 = _tmp40;
    const double _ne68 = _ne52 + wrist_1_dot;
    const double _tmp44 = (93.0/1000.0)*_ne68;
    const double _tmp47 = _ne67*_tmp45 + _ne68*_tmp46;
    const double _tmp48 = -_ne67*_tmp46 + _ne68*_tmp45;
    const double _ne69 = _tmp41;
    const double _tmp42 = (108247244469.0/1000000000000.0)*_ne69;
    const double _ne70 = -_ne54*_tmp38 - _ne55*_tmp39 - _tmp41*wrist_1_dot;
    const double _ne71 = _ne54*_tmp39 - _ne55*_tmp38 + _tmp40*wrist_1_dot;
    const double _tmp43 = (10971.0/50000.0)*_ne71;
    const double _ne72 = -_ne64*_tmp38 - _ne66*_tmp39;
    const double _ne73 = _ne64*_tmp39 - _ne66*_tmp38;
    const double _ne74 = (1219.0/1000.0)*_ne72;
    const double _ne75 = (1219.0/1000.0)*_ne65;
    const double _ne76 = (1219.0/1000.0)*_ne73;
    const double _ne77 = _ne68*_tmp42 + (111172755531.0/1000000000000.0)*_ne70;
    const double _ne78 = -_ne67*_tmp42;
    const double _ne79 = _tmp43;
    const double _ne80 = _ne67*_tmp44 - 93.0/1000.0*_ne71 + _ne72;
    const double _ne81 = _ne65 - 93.0/1000.0*(_ne67*_ne67) - 93.0/1000.0*(_ne69*_ne69);
    const double _ne82 = _ne69*_tmp44 + (93.0/1000.0)*_ne70 + _ne73;
    const double _ne83 = _tmp47;
    const double _ne84 = _tmp48;
    const double _ne85 = _ne69 + wrist_2_dot;
    const double _tmp49 = (108247244469.0/1000000000000.0)*_ne85;
    const double _tmp50 = (1893.0/20000.0)*_ne85;
    const double _tmp53 = _ne83*_tmp51 - _ne85*_tmp52;
    const double _tmp54 = _ne83*_tmp52 + _ne85*_tmp51;
    const double _ne86 = _ne70*_tmp45 + _tmp48*wrist_2_dot;
    const double _ne87 = -_ne70*_tmp46 - _tmp47*wrist_2_dot;
    const double _ne88 = _ne80*_tmp45 + _ne81*_tmp46;
    const double _ne89 = -_ne80*_tmp46 + _ne81*_tmp45;
    const double _ne90 = (1219.0/1000.0)*_ne88;
    const double _ne91 = (1219.0/1000.0)*_ne89;
    const double _ne92 = (1219.0/1000.0)*_ne82;
    const double _ne93 = _ne84*_tmp49 + (111172755531.0/1000000000000.0)*_ne86;
    const double _ne94 = -_ne83*_tmp49 + (111172755531.0/1000000000000.0)*_ne87;
    const double _ne95 = _tmp43;
    const double _ne96 = _ne83*_tmp50 + (1893.0/20000.0)*_ne87 + _ne88;
    const double _ne97 = _ne84*_tmp50 - 1893.0/20000.0*_ne86 + _ne89;
    const double _ne98 = _ne82 - 1893.0/20000.0*(_ne83*_ne83) - 1893.0/20000.0*(_ne84*_ne84);
    const double _ne99 = _tmp53;
    const double _ne100 = _ne84 + wrist_3_dot;
    const double _ne101 = _tmp54;
    const double _tmp55 = (83427634273.0/5000000000000.0)*_ne101;
    const double _ne102 = -_ne71*_tmp52 + _ne86*_tmp51 - _tmp54*wrist_3_dot;
    const double _ne103 = _ne71*_tmp51 + _ne86*_tmp52 + _tmp53*wrist_3_dot;
    const double _ne104 = _ne96*_tmp51 - _ne98*_tmp52;
    const double _ne105 = _ne96*_tmp52 + _ne98*_tmp51;
    const double _ne106 = _ne104*m_wrist_3_link;
    const double _tmp56 = _ne106*_tmp51;
    const double _ne107 = _ne97*m_wrist_3_link;
    const double _ne108 = _ne105*m_wrist_3_link;
    const double _tmp57 = _ne108*_tmp52;
    const double _ne109 = _ne100*_tmp55 + (85682365727.0/5000000000000.0)*_ne102;
    const double _ne110 = (85682365727.0/5000000000000.0)*_ne87 - _ne99*_tmp55;
    const double _ne111 = (16911.0/500000.0)*_ne103;
    const double _ne112 = _ne90 + _tmp56 + _tmp57;
    const double _tmp58 = _ne112*_tmp45;
    const double _ne113 = _ne107 + _ne91;
    const double _tmp59 = _ne113*_tmp46;
    const double _ne114 = -_ne106*_tmp52 + _ne108*_tmp51 + _ne92;
    const double _ne115 = -1893.0/20000.0*_ne107 + _ne109*_tmp51 + _ne111*_tmp52 + _ne93;
    const double _ne116 = _ne110 + _ne94 + (1893.0/20000.0)*_tmp56 + (1893.0/20000.0)*_tmp57;
    const double _ne117 = -_ne109*_tmp52 + _ne111*_tmp51 + _ne95;
    const double _ne118 = _ne74 + _tmp58 - _tmp59;
    const double _ne119 = _ne112*_tmp46 + _ne113*_tmp45 + _ne75;
    const double _ne120 = _ne114 + _ne76;
    const double _ne121 = (93.0/1000.0)*_ne114 + _ne115*_tmp45 - _ne116*_tmp46 + _ne77;
    const double _ne122 = _ne115*_tmp46 + _ne116*_tmp45 + _ne78;
    const double _ne123 = _ne117 + _ne79 - 93.0/1000.0*_tmp58 + (93.0/1000.0)*_tmp59;
    const double _ne124 = _ne118*_tmp39 + _ne120*_tmp38;
    const double _ne125 = -_ne118*_tmp38 + _ne120*_tmp39;
    const double _ne126 = _ne121*_tmp39 + _ne123*_tmp38;
    const double _ne127 = -_ne121*_tmp38 + _ne123*_tmp39;
    const double _ne128 = _ne125 + _ne58;
    const double _tmp60 = _ne128*_tmp29;
    const double _tmp63 = _ne128*_tmp30;
    const double _ne129 = _ne119 + _ne59;
    const double _ne130 = -_ne124 + _ne60;
    const double _tmp61 = _ne130*_tmp30;
    const double _tmp62 = _ne130*_tmp29;
    const double _ne131 = -1569.0/4000.0*_ne119 + _ne127 + _ne61;
    const double _ne132 = _ne122 + (1569.0/4000.0)*_ne125 + _ne62;
    const double _ne133 = -_ne126 + _ne63;
    const double _ne134 = _ne42 + _tmp60 + _tmp61;
    const double _ne135 = _ne129 + _ne43;
    const double _ne136 = _ne44 + _tmp62 - _tmp63;
    const double _ne137 = -17.0/40.0*_ne129 + _ne131*_tmp29 + _ne133*_tmp30 + _ne45 - 1197.0/10000.0*_tmp62 + (1197.0/10000.0)*_tmp63;
    const double _ne138 = _ne132 + _ne46 + (17.0/40.0)*_tmp60 + (17.0/40.0)*_tmp61;
    const double _ne139 = -_ne131*_tmp30 + _ne133*_tmp29 + _ne47 + (1197.0/10000.0)*_tmp60 + (1197.0/10000.0)*_tmp61;
    const double _ne141 = -_ne134*_tmp23 + _ne136*_tmp21;
    const double _ne142 = _ne137*_tmp21 + _ne139*_tmp23;
    const double _ne144 = _ne141 + _ne32;
    const double _tmp72 = _ne144*_tmp19;
    const double _tmp74 = _ne144*_tmp20;
    const double _ne145 = _ne135 + _ne33;
    const double _tmp73 = _ne145*_tmp20;
    const double _tmp75 = _ne145*_tmp19;
    const double _ne148 = -2717.0/20000.0*_ne141 - _ne142;
    const double _ne149 = _ne5 + _tmp64 + _tmp65;
    const double _ne150 = _ne10 + _ne6;
    const double _ne154 = -_ne17*_tmp9 + _ne18*_tmp11 + _ne9 - 23.0/100.0*_tmp64 - 23.0/100.0*_tmp65;
    const double _ne155 = _ne149 + _tmp68 + _tmp69;
    const double _ne156 = _ne150 + _ne19;
    const double _ne160 = _ne154 - _ne26*_tmp14 + _ne27*_tmp16 + (23.0/100.0)*_tmp68 + (23.0/100.0)*_tmp69;
    const double _ne161 = _ne155 + _tmp72 - _tmp73;
    const double _tmp76 = _ne161*_tmp4;
    const double _tmp78 = _ne161*_tmp1;
    const double _ne162 = _ne156 + _tmp74 + _tmp75;
    const double _tmp77 = _ne162*_tmp1;
    const double _tmp79 = _ne162*_tmp4;
    const double _ne166 = _ne148 + _ne160 + (3.0/20.0)*_tmp74 + (3.0/20.0)*_tmp75;
    const double _tmp335 = (5.0/23.0)*_ne166;
    const double _ne167 = _tmp76 - _tmp77;
    const double _ne168 = _tmp78 + _tmp79;
    const double _tmp336 = _ne167*_tmp5 + _ne168*_tmp2;
    /* Outputs */
    double _blk_qdot[11] = {0.0};
    _blk_qdot[0] = _tmp6;
    _blk_qdot[1] = _tmp3;
    _blk_qdot[2] = _tmp0;
    _blk_qdot[3] = left_wheel_dot;
    _blk_qdot[4] = right_wheel_dot;
    _blk_qdot[5] = shoulder_pan_dot;
    _blk_qdot[6] = shoulder_lift_dot;
    _blk_qdot[7] = elbow_dot;
    _blk_qdot[8] = wrist_1_dot;
    _blk_qdot[9] = wrist_2_dot;
    _blk_qdot[10] = wrist_3_dot;
    double _blk_Mr[64] = {0.0};
    _blk_Mr[0] = _tmp100 - _tmp103 - _tmp107 - _tmp110 - _tmp211 + _tmp80 + _tmp82 + _tmp84 + _tmp86 + _tmp89 - _tmp92 + _tmp94 - _tmp97;
    _blk_Mr[1] = _tmp212;
    _blk_Mr[2] = _tmp243;
    _blk_Mr[3] = _tmp272;
    _blk_Mr[4] = _tmp273;
    _blk_Mr[5] = _tmp274;
    _blk_Mr[6] = _tmp282;
    _blk_Mr[7] = _tmp284;
    _blk_Mr[8] = _tmp212;
    _blk_Mr[9] = -_tmp100 + _tmp103 + _tmp107 + _tmp110 - _tmp211 - _tmp80 - _tmp82 - _tmp84 - _tmp86 - _tmp89 + _tmp92 - _tmp94 + _tmp97;
    _blk_Mr[10] = _tmp285;
    _blk_Mr[11] = _tmp289;
    _blk_Mr[12] = _tmp288;
    _blk_Mr[13] = _tmp287;
    _blk_Mr[14] = _tmp290;
    _blk_Mr[15] = _tmp291;
    _blk_Mr[16] = _tmp243;
    _blk_Mr[17] = _tmp285;
    _blk_Mr[18] = (83427634273.0/625000000000.0)*_tmp112*_tmp113*_tmp115*_tmp116 + (83427634273.0/2500000000000.0)*_tmp112*_tmp113*_tmp115*_tmp143 + (83427634273.0/2500000000000.0)*_tmp112*_tmp113*_tmp116*_tmp143 + (83427634273.0/1250000000000.0)*_tmp112*_tmp113*_tmp143*_tmp21*_tmp23*_tmp29*_tmp30 + (83427634273.0/2500000000000.0)*_tmp112*_tmp113 + (3583449.0/100000000.0)*_tmp112*_tmp115*_tmp116*m_wrist_3_link + (1165900078963.0/2500000000000.0)*_tmp112*_tmp115 + (1165900078963.0/2500000000000.0)*_tmp112*_tmp116 + (1165900078963.0/1250000000000.0)*_tmp112*_tmp21*_tmp23*_tmp29*_tmp30 + (83427634273.0/1250000000000.0)*_tmp112*_tmp21*_tmp23*_tmp45*_tmp51*_tmp52 + (83427634273.0/1250000000000.0)*_tmp112*_tmp29*_tmp30*_tmp45*_tmp51*_tmp52 - _tmp112*_tmp301 + (3583449.0/400000000.0)*_tmp112*m_wrist_3_link - 1165900078963.0/5000000000000.0*_tmp112 + (83427634273.0/2500000000000.0)*_tmp113*_tmp115*_tmp116*_tmp143 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp143*_tmp29*_tmp30*_tmp38*_tmp39 + (83427634273.0/2500000000000.0)*_tmp113*_tmp115 + (83427634273.0/1250000000000.0)*_tmp113*_tmp116*_tmp143*_tmp21*_tmp23*_tmp38*_tmp39 + (83427634273.0/2500000000000.0)*_tmp113*_tmp116 + (83427634273.0/1250000000000.0)*_tmp113*_tmp21*_tmp23*_tmp29*_tmp30 + (83427634273.0/1250000000000.0)*_tmp113*_tmp21*_tmp23*_tmp38*_tmp39 + (83427634273.0/1250000000000.0)*_tmp113*_tmp29*_tmp30*_tmp38*_tmp39 + (452817.0/1562500.0)*_tmp115*_tmp116*m_wrist_3_link + (1989566654309.0/1250000000000.0)*_tmp115*_tmp116 + (1165900078963.0/1250000000000.0)*_tmp115*_tmp29*_tmp30*_tmp38*_tmp39 + (2970117.0/20000000.0)*_tmp115*_tmp29*_tmp30*_tmp39*m_wrist_3_link + (83427634273.0/1250000000000.0)*_tmp115*_tmp29*_tmp30*_tmp45*_tmp51*_tmp52 + (32181.0/400000.0)*_tmp115*_tmp29*_tmp38*m_wrist_3_link - _tmp115*_tmp296 + (32181.0/400000.0)*_tmp115*_tmp30*_tmp39*m_wrist_3_link - _tmp115*_tmp300 - _tmp115*_tmp301 + (83427634273.0/1250000000000.0)*_tmp115*_tmp38*_tmp39*_tmp45*_tmp51*_tmp52 + (2970117.0/40000000.0)*_tmp115*_tmp38*m_wrist_3_link - 786533363323.0/312500000000.0*_tmp115 + (1165900078963.0/1250000000000.0)*_tmp116*_tmp21*_tmp23*_tmp38*_tmp39 + (2970117.0/20000000.0)*_tmp116*_tmp21*_tmp23*_tmp39*m_wrist_3_link + (83427634273.0/1250000000000.0)*_tmp116*_tmp21*_tmp23*_tmp45*_tmp51*_tmp52 - _tmp116*_tmp300 - _tmp116*_tmp301 + (83427634273.0/1250000000000.0)*_tmp116*_tmp38*_tmp39*_tmp45*_tmp51*_tmp52 + (2970117.0/40000000.0)*_tmp116*_tmp38*m_wrist_3_link - 1989566654309.0/2500000000000.0*_tmp116 - _tmp117*_tmp299 - _tmp125*_tmp297 - 452817.0/3125000.0*_tmp125 - _tmp127*_tmp297 - 8138161.0/25000000.0*_tmp127 - 26673.0/80000.0*_tmp132 - 51851887.0/40000000.0*_tmp138 - 1165900078963.0/1250000000000.0*_tmp139 - 26673.0/80000.0*_tmp156 - 2970117.0/20000000.0*_tmp157 - 2970117.0/40000000.0*_tmp158 - 2970117.0/40000000.0*_tmp160 - _tmp162*_tmp303 - 1165900078963.0/2500000000000.0*_tmp162 - _tmp165*_tmp303 - 1165900078963.0/2500000000000.0*_tmp165 - _tmp166*_tmp303 - 1989566654309.0/1250000000000.0*_tmp166 - _tmp167*_tmp302 - _tmp168*_tmp302 - _tmp169*_tmp302 - 32181.0/400000.0*_tmp180 - 452817.0/1562500.0*_tmp181 - _tmp185*_tmp298 - _tmp187*_tmp298 - 83427634273.0/2500000000000.0*_tmp191 - 3583449.0/100000000.0*_tmp198 - 3583449.0/100000000.0*_tmp199 - 3583449.0/100000000.0*_tmp200 - 83427634273.0/625000000000.0*_tmp205 - _tmp207*_tmp304 - _tmp208*_tmp304 + (83427634273.0/625000000000.0)*_tmp21*_tmp23*_tmp29*_tmp30*_tmp38*_tmp39*_tmp45*_tmp51*_tmp52 + (2970117.0/20000000.0)*_tmp21*_tmp23*_tmp29*_tmp30*_tmp38*m_wrist_3_link + (32181.0/400000.0)*_tmp21*_tmp23*_tmp30*_tmp38*m_wrist_3_link + (3583449.0/200000000.0)*_tmp21*_tmp23*_tmp38*_tmp39*m_wrist_3_link - _tmp233*_tmp299 + (3583449.0/200000000.0)*_tmp29*_tmp30*_tmp38*_tmp39*m_wrist_3_link + (26673.0/80000.0)*_tmp29*m_wrist_3_link + (51851887.0/40000000.0)*_tmp29 - _tmp292 - _tmp293 - _tmp294 - _tmp295 + (69279757.0/200000000.0)*m_wrist_3_link + 1476289985413.0/500000000000.0;
    _blk_Mr[19] = _tmp317;
    _blk_Mr[20] = _tmp318;
    _blk_Mr[21] = _tmp321;
    _blk_Mr[22] = _tmp322;
    _blk_Mr[23] = _tmp323;
    _blk_Mr[24] = _tmp272;
    _blk_Mr[25] = _tmp289;
    _blk_Mr[26] = _tmp317;
    _blk_Mr[27] = (26673.0/80000.0)*_tmp124 - _tmp294 - _tmp295 + _tmp296 + _tmp324 + (68688737.0/200000000.0)*m_wrist_3_link + 6356027827621.0/2500000000000.0;
    _blk_Mr[28] = _tmp328;
    _blk_Mr[29] = _tmp330;
    _blk_Mr[30] = _tmp331;
    _blk_Mr[31] = _tmp332;
    _blk_Mr[32] = _tmp273;
    _blk_Mr[33] = _tmp288;
    _blk_Mr[34] = _tmp318;
    _blk_Mr[35] = _tmp328;
    _blk_Mr[36] = _tmp327;
    _blk_Mr[37] = _tmp334;
    _blk_Mr[38] = _tmp331;
    _blk_Mr[39] = _tmp332;
    _blk_Mr[40] = _tmp274;
    _blk_Mr[41] = _tmp287;
    _blk_Mr[42] = _tmp321;
    _blk_Mr[43] = _tmp330;
    _blk_Mr[44] = _tmp334;
    _blk_Mr[45] = _tmp333;
    _blk_Mr[46] = _tmp331;
    _blk_Mr[47] = _tmp332;
    _blk_Mr[48] = _tmp282;
    _blk_Mr[49] = _tmp290;
    _blk_Mr[50] = _tmp322;
    _blk_Mr[51] = _tmp331;
    _blk_Mr[52] = _tmp331;
    _blk_Mr[53] = _tmp331;
    _blk_Mr[54] = (83427634273.0/5000000000000.0)*(_tmp51*_tmp51) + 1182782365727.0/5000000000000.0;
    _blk_Mr[56] = _tmp284;
    _blk_Mr[57] = _tmp291;
    _blk_Mr[58] = _tmp323;
    _blk_Mr[59] = _tmp332;
    _blk_Mr[60] = _tmp332;
    _blk_Mr[61] = _tmp332;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = -_tmp335 + _tmp336;
    _blk_Vr[1] = _tmp335 + _tmp336;
    _blk_Vr[2] = _ne148;
    _blk_Vr[3] = _ne138;
    _blk_Vr[4] = _ne132;
    _blk_Vr[5] = _ne122;
    _blk_Vr[6] = _ne117;
    _blk_Vr[7] = _ne110;
    double _blk_rhs[8];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    _blk_rhs[4] = _tau[4 * _ld] - _blk_Vr[4];
    _blk_rhs[5] = _tau[5 * _ld] - _blk_Vr[5];
    _blk_rhs[6] = _tau[6 * _ld] - _blk_Vr[6];
    _blk_rhs[7] = _tau[7 * _ld] - _blk_Vr[7];
    double _blk_etad[8];
    /* _etad = _Mr^-1 _rhs (unrolled LDL^T factorization) */
    {
        const double _a0_0 = _blk_Mr[0];
        const double _a0_1 = _blk_Mr[1];
        const double _a0_2 = _blk_Mr[2];
        const double _a0_3 = _blk_Mr[3];
        const double _a0_4 = _blk_Mr[4];
        const double _a0_5 = _blk_Mr[5];
        const double _a0_6 = _blk_Mr[6];
        const double _a0_7 = _blk_Mr[7];
        const double _a1_0 = _blk_Mr[8];
        const double _a1_1 = _blk_Mr[9];
        const double _a1_2 = _blk_Mr[10];
        const double _a1_3 = _blk_Mr[11];
        const double _a1_4 = _blk_Mr[12];
        const double _a1_5 = _blk_Mr[13];
        const double _a1_6 = _blk_Mr[14];
        const double _a1_7 = _blk_Mr[15];
        const double _a2_0 = _blk_Mr[16];
        const double _a2_1 = _blk_Mr[17];
        const double _a2_2 = _blk_Mr[18];
        const double _a2_3 = _blk_Mr[19];
        const double _a2_4 = _blk_Mr[20];
        const double _a2_5 = _blk_Mr[21];
        const double _a2_6 = _blk_Mr[22];
        const double _a2_7 = _blk_Mr[23];
        const double _a3_0 = _blk_Mr[24];
        const double _a3_1 = _blk_Mr[25];
        const double _a3_2 = _blk_Mr[26];
        const double _a3_3 = _blk_Mr[27];
        const double _a3_4 = _blk_Mr[28];
        const double _a3_5 = _blk_Mr[29];
        const double _a3_6 = _blk_Mr[30];
        const double _a3_7 = _blk_Mr[31];
        const double _a4_0 = _blk_Mr[32];
        const double _a4_1 = _blk_Mr[33];
        const double _a4_2 = _blk_Mr[34];
        const double _a4_3 = _blk_Mr[35];
        const double _a4_4 = _blk_Mr[36];
        const double _a4_5 = _blk_Mr[37];
        const double _a4_6 = _blk_Mr[38];
        const double _a4_7 = _blk_Mr[39];
        const double _a5_0 = _blk_Mr[40];
        const double _a5_1 = _blk_Mr[41];
        const double _a5_2 = _blk_Mr[42];
        const double _a5_3 = _blk_Mr[43];
        const double _a5_4 = _blk_Mr[44];
        const double _a5_5 = _blk_Mr[45];
        const double _a5_6 = _blk_Mr[46];
        const double _a5_7 = _blk_Mr[47];
        const double _a6_0 = _blk_Mr[48];
        const double _a6_1 = _blk_Mr[49];
        const double _a6_2 = _blk_Mr[50];
        const double _a6_3 = _blk_Mr[51];
        const double _a6_4 = _blk_Mr[52];
        const double _a6_5 = _blk_Mr[53];
        const double _a6_6 = _blk_Mr[54];
        const double _a6_7 = _blk_Mr[55];
        const double _a7_0 = _blk_Mr[56];
        const double _a7_1 = _blk_Mr[57];
        const double _a7_2 = _blk_Mr[58];
        const double _a7_3 = _blk_Mr[59];
        const double _a7_4 = _blk_Mr[60];
        const double _a7_5 = _blk_Mr[61];
        const double _a7_6 = _blk_Mr[62];
        const double _a7_7 = _blk_Mr[63];
        const double _b0_0 = _blk_rhs[0];
        const double _b1_0 = _blk_rhs[1];
        const double _b2_0 = _blk_rhs[2];
        const double _b3_0 = _blk_rhs[3];
        const double _b4_0 = _blk_rhs[4];
        const double _b5_0 = _blk_rhs[5];
        const double _b6_0 = _blk_rhs[6];
        const double _b7_0 = _blk_rhs[7];
        const double _d0 = _a0_0;
        const double _e0 = (1.0/_d0);
        const double _w1_0 = _a1_0;
        const double _l1_0 = _e0*_w1_0;
        const double _w2_0 = _a2_0;
        const double _l2_0 = _e0*_w2_0;
        const double _w3_0 = _a3_0;
        const double _l3_0 = _e0*_w3_0;
        const double _w4_0 = _a4_0;
        const double _l4_0 = _e0*_w4_0;
        const double _w5_0 = _a5_0;
        const double _l5_0 = _e0*_w5_0;
        const double _w6_0 = _a6_0;
        const double _l6_0 = _e0*_w6_0;
        const double _w7_0 = _a7_0;
        const double _l7_0 = _e0*_w7_0;
        const double _d1 = _a1_1 - _l1_0*_w1_0;
        const double _e1 = (1.0/_d1);
        const double _w2_1 = _a2_1 - _l1_0*_w2_0;
        const double _l2_1 = _e1*_w2_1;
        const double _w3_1 = _a3_1 - _l1_0*_w3_0;
        const double _l3_1 = _e1*_w3_1;
        const double _w4_1 = _a4_1 - _l1_0*_w4_0;
        const double _l4_1 = _e1*_w4_1;
        const double _w5_1 = _a5_1 - _l1_0*_w5_0;
        const double _l5_1 = _e1*_w5_1;
        const double _w6_1 = _a6_1 - _l1_0*_w6_0;
        const double _l6_1 = _e1*_w6_1;
        const double _w7_1 = _a7_1 - _l1_0*_w7_0;
        const double _l7_1 = _e1*_w7_1;
        const double _d2 = _a2_2 - _l2_0*_w2_0 - _l2_1*_w2_1;
        const double _e2 = (1.0/_d2);
        const double _w3_2 = _a3_2 - _l2_0*_w3_0 - _l2_1*_w3_1;
        const double _l3_2 = _e2*_w3_2;
        const double _w4_2 = _a4_2 - _l2_0*_w4_0 - _l2_1*_w4_1;
        const double _l4_2 = _e2*_w4_2;
        const double _w5_2 = _a5_2 - _l2_0*_w5_0 - _l2_1*_w5_1;
        const double _l5_2 = _e2*_w5_2;
        const double _w6_2 = _a6_2 - _l2_0*_w6_0 - _l2_1*_w6_1;
        const double _l6_2 = _e2*_w6_2;
        const double _w7_2 = _a7_2 - _l2_0*_w7_0 - _l2_1*_w7_1;
        const double _l7_2 = _e2*_w7_2;
        const double _d3 = _a3_3 - _l3_0*_w3_0 - _l3_1*_w3_1 - _l3_2*_w3_2;
        const double _e3 = (1.0/_d3);
        const double _w4_3 = _a4_3 - _l3_0*_w4_0 - _l3_1*_w4_1 - _l3_2*_w4_2;
        const double _l4_3 = _e3*_w4_3;
        const double _w5_3 = _a5_3 - _l3_0*_w5_0 - _l3_1*_w5_1 - _l3_2*_w5_2;
        const double _l5_3 = _e3*_w5_3;
        const double _w6_3 = _a6_3 - _l3_0*_w6_0 - _l3_1*_w6_1 - _l3_2*_w6_2;
        const double _l6_3 = _e3*_w6_3;
        const double _w7_3 = _a7_3 - _l3_0*_w7_0 - _l3_1*_w7_1 - _l3_2*_w7_2;
        const double _l7_3 = _e3*_w7_3;
        const double _d4 = _a4_4 - _l4_0*_w4_0 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3;
        const double _e4 = (1.0/_d4);
        const double _w5_4 = _a5_4 - _l4_0*_w5_0 - _l4_1*_w5_1 - _l4_2*_w5_2 - _l4_3*_w5_3;
        const double _l5_4 = _e4*_w5_4;
        const double _w6_4 = _a6_4 - _l4_0*_w6_0 - _l4_1*_w6_1 - _l4_2*_w6_2 - _l4_3*_w6_3;
        const double _l6_4 = _e4*_w6_4;
        const double _w7_4 = _a7_4 - _l4_0*_w7_0 - _l4_1*_w7_1 - _l4_2*_w7_2 - _l4_3*_w7_3;
        const double _l7_4 = _e4*_w7_4;
        const double _d5 = _a5_5 - _l5_0*_w5_0 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4;
        const double _e5 = (1.0/_d5);
        const double _w6_5 = _a6_5 - _l5_0*_w6_0 - _l5_1*_w6_1 - _l5_2*_w6_2 - _l5_3*_w6_3 - _l5_4*_w6_4;
        const double _l6_5 = _e5*_w6_5;
        const double _w7_5 = _a7_5 - _l5_0*_w7_0 - _l5_1*_w7_1 - _l5_2*_w7_2 - _l5_3*_w7_3 - _l5_4*_w7_4;
        const double _l7_5 = _e5*_w7_5;
        const double _d6 = _a6_6 - _l6_0*_w6_0 - _l6_1*_w6_1 - _l6_2*_w6_2 - _l6_3*_w6_3 - _l6_4*_w6_4 - _l6_5*_w6_5;
        const double _e6 = (1.0/_d6);
        const double _w7_6 = _a7_6 - _l6_0*_w7_0 - _l6_1*_w7_1 - _l6_2*_w7_2 - _l6_3*_w7_3 - _l6_4*_w7_4 - _l6_5*_w7_5;
        const double _l7_6 = _e6*_w7_6;
        const double _d7 = _a7_7 - _l7_0*_w7_0 - _l7_1*_w7_1 - _l7_2*_w7_2 - _l7_3*_w7_3 - _l7_4*_w7_4 - _l7_5*_w7_5 - _l7_6*_w7_6;
        const double _e7 = (1.0/_d7);
        const double _y0_0 = _b0_0;
        const double _y1_0 = _b1_0 - _l1_0*_y0_0;
        const double _y2_0 = _b2_0 - _l2_0*_y0_0 - _l2_1*_y1_0;
        const double _y3_0 = _b3_0 - _l3_0*_y0_0 - _l3_1*_y1_0 - _l3_2*_y2_0;
        const double _y4_0 = _b4_0 - _l4_0*_y0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0;
        const double _y5_0 = _b5_0 - _l5_0*_y0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0;
        const double _y6_0 = _b6_0 - _l6_0*_y0_0 - _l6_1*_y1_0 - _l6_2*_y2_0 - _l6_3*_y3_0 - _l6_4*_y4_0 - _l6_5*_y5_0;
        const double _y7_0 = _b7_0 - _l7_0*_y0_0 - _l7_1*_y1_0 - _l7_2*_y2_0 - _l7_3*_y3_0 - _l7_4*_y4_0 - _l7_5*_y5_0 - _l7_6*_y6_0;
        const double _x7_0 = _e7*_y7_0;
        const double _x6_0 = _e6*_y6_0 - _l7_6*_x7_0;
        const double _x5_0 = _e5*_y5_0 - _l6_5*_x6_0 - _l7_5*_x7_0;
        const double _x4_0 = _e4*_y4_0 - _l5_4*_x5_0 - _l6_4*_x6_0 - _l7_4*_x7_0;
        const double _x3_0 = _e3*_y3_0 - _l4_3*_x4_0 - _l5_3*_x5_0 - _l6_3*_x6_0 - _l7_3*_x7_0;
        const double _x2_0 = _e2*_y2_0 - _l3_2*_x3_0 - _l4_2*_x4_0 - _l5_2*_x5_0 - _l6_2*_x6_0 - _l7_2*_x7_0;
        const double _x1_0 = _e1*_y1_0 - _l2_1*_x2_0 - _l3_1*_x3_0 - _l4_1*_x4_0 - _l5_1*_x5_0 - _l6_1*_x6_0 - _l7_1*_x7_0;
        const double _x0_0 = _e0*_y0_0 - _l1_0*_x1_0 - _l2_0*_x2_0 - _l3_0*_x3_0 - _l4_0*_x4_0 - _l5_0*_x5_0 - _l6_0*_x6_0 - _l7_0*_x7_0;
        _blk_etad[0] = _x0_0;
        _blk_etad[1] = _x1_0;
        _blk_etad[2] = _x2_0;
        _blk_etad[3] = _x3_0;
        _blk_etad[4] = _x4_0;
        _blk_etad[5] = _x5_0;
        _blk_etad[6] = _x6_0;
        _blk_etad[7] = _x7_0;
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_a0_5; (void)_a0_6; (void)_a0_7; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_a1_5; (void)_a1_6; (void)_a1_7; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_a2_5; (void)_a2_6; (void)_a2_7; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_a3_5; (void)_a3_6; (void)_a3_7; (void)_b3_0;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_a4_5; (void)_a4_6; (void)_a4_7; (void)_b4_0;
        (void)_a5_0; (void)_a5_1; (void)_a5_2; (void)_a5_3; (void)_a5_4; (void)_a5_5; (void)_a5_6; (void)_a5_7; (void)_b5_0;
        (void)_a6_0; (void)_a6_1; (void)_a6_2; (void)_a6_3; (void)_a6_4; (void)_a6_5; (void)_a6_6; (void)_a6_7; (void)_b6_0;
        (void)_a7_0; (void)_a7_1; (void)_a7_2; (void)_a7_3; (void)_a7_4; (void)_a7_5; (void)_a7_6; (void)_a7_7; (void)_b7_0;
    }
    double _blk_out[19];
    _blk_out[0] = _blk_qdot[0];
    _blk_out[1] = _blk_qdot[1];
    _blk_out[2] = _blk_qdot[2];
    _blk_out[3] = _blk_qdot[3];
    _blk_out[4] = _blk_qdot[4];
    _blk_out[5] = _blk_qdot[5];
    _blk_out[6] = _blk_qdot[6];
    _blk_out[7] = _blk_qdot[7];
    _blk_out[8] = _blk_qdot[8];
    _blk_out[9] = _blk_qdot[9];
    _blk_out[10] = _blk_qdot[10];
    _blk_out[11] = _blk_etad[0];
    _blk_out[12] = _blk_etad[1];
    _blk_out[13] = _blk_etad[2];
    _blk_out[14] = _blk_etad[3];
    _blk_out[15] = _blk_etad[4];
    _blk_out[16] = _blk_etad[5];
    _blk_out[17] = _blk_etad[6];
    _blk_out[18] = _blk_etad[7];
    /* Total ops: 2137 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
    _out[11 * _ld] = _blk_out[11];
    _out[12 * _ld] = _blk_out[12];
    _out[13 * _ld] = _blk_out[13];
    _out[14 * _ld] = _blk_out[14];
    _out[15 * _ld] = _blk_out[15];
    _out[16 * _ld] = _blk_out[16];
    _out[17 * _ld] = _blk_out[17];
    _out[18 * _ld] = _blk_out[18];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    eval_forward_dynamics(q, eta, tau, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_forward_dynamics(q + l, eta + l, tau + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void mobile_ur5_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 11, in + 19, in + 27, out);
}

void mobile_ur5_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_tau[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[19 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = tau[i * tau_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 19; ++j)
                out[(i0 + l) * 19 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 8, "tau_left_wheel,tau_right_wheel,tau_shoulder_pan,tau_shoulder_lift,tau_elbow,tau_wrist_1,tau_wrist_2,tau_wrist_3", "input torques / forces"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]", 4, forward_dynamics_args_,
    1, {19, 1}, 19, 2137,
};

const nhgen_kernel_meta *mobile_ur5_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' + G'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double wrist_3 = _q[10 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    const double wrist_3_dot = _eta[7 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    const double g = _p[1 * _ld];
    /* Intermediate terms (734) */
    const double _tmp0 = nhgen_cos(shoulder_pan);
    const double _tmp1 = (1329671.0/46000000.0)*_tmp0;
    const double _tmp2 = nhgen_sin(shoulder_pan);
    const double _tmp3 = nhgen_cos(shoulder_lift);
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = (870613.0/9200000.0)*_tmp4;
    const double _tmp6 = _tmp0*m_wrist_3_link;
    const double _tmp7 = (2183.0/920000.0)*_tmp6;
    const double _tmp8 = nhgen_cos(elbow);
    const double _tmp9 = _tmp4*_tmp8;
    const double _tmp10 = (3050111.0/92000000.0)*_tmp9;
    const double _tmp11 = _tmp2*m_wrist_3_link;
    const double _tmp12 = _tmp11*_tmp3;
    const double _tmp13 = (17.0/1840.0)*_tmp12;
    const double _tmp14 = nhgen_sin(elbow);
    const double _tmp15 = nhgen_sin(shoulder_lift);
    const double _tmp16 = _tmp15*_tmp2;
    const double _tmp17 = _tmp14*_tmp16;
    const double _tmp18 = (3050111.0/92000000.0)*_tmp17;
    const double _tmp19 = _tmp12*_tmp8;
    const double _tmp20 = (1569.0/184000.0)*_tmp19;
    const double _tmp21 = _tmp11*_tmp15;
    const double _tmp22 = _tmp14*_tmp21;
    const double _tmp23 = (1569.0/184000.0)*_tmp22;
    const double _tmp24 = nhgen_sin(wrist_1);
    const double _tmp25 = _tmp24*m_wrist_3_link;
    const double _tmp26 = _tmp17*_tmp25;
    const double _tmp27 = (1893.0/920000.0)*_tmp26;
    const double _tmp28 = _tmp25*_tmp8;
    const double _tmp29 = _tmp28*_tmp4;
    const double _tmp30 = (1893.0/920000.0)*_tmp29;
    const double _tmp31 = nhgen_cos(wrist_1);
    const double _tmp32 = _tmp15*_tmp8;
    const double _tmp33 = _tmp31*_tmp32;
    const double _tmp34 = (1893.0/920000.0)*_tmp11;
    const double _tmp35 = _tmp33*_tmp34;
    const double _tmp36 = _tmp14*_tmp3;
    const double _tmp37 = _tmp31*_tmp36;
    const double _tmp38 = _tmp34*_tmp37;
    const double _tmp39 = (51851887.0/846400000.0)*_tmp8;
    const double _tmp40 = (_tmp24*_tmp24);
    const double _tmp41 = nhgen_sin(wrist_3);
    const double _tmp42 = (_tmp41*_tmp41);
    const double _tmp43 = (83427634273.0/105800000000000.0)*_tmp42;
    const double _tmp44 = (_tmp15*_tmp15);
    const double _tmp45 = (_tmp14*_tmp14);
    const double _tmp46 = _tmp44*_tmp45;
    const double _tmp47 = (83427634273.0/52900000000000.0)*_tmp42;
    const double _tmp48 = _tmp45*_tmp47;
    const double _tmp49 = _tmp44*_tmp47;
    const double _tmp50 = (50691307781.0/2300000000000.0)*_tmp40;
    const double _tmp51 = _tmp40*m_wrist_3_link;
    const double _tmp52 = _tmp0*_tmp3;
    const double _tmp53 = _tmp8*m_wrist_3_link;
    const double _tmp54 = _tmp45*m_wrist_3_link;
    const double _tmp55 = (2970117.0/846400000.0)*_tmp25;
    const double _tmp56 = _tmp44*m_wrist_3_link;
    const double _tmp57 = _tmp52*_tmp8;
    const double _tmp58 = _tmp24*_tmp56;
    const double _tmp59 = _tmp45*_tmp56;
    const double _tmp60 = _tmp3*_tmp6;
    const double _tmp61 = _tmp56*_tmp8;
    const double _tmp62 = _tmp31*m_wrist_3_link;
    const double _tmp63 = _tmp14*_tmp62;
    const double _tmp64 = (3583449.0/4232000000.0)*_tmp40;
    const double _tmp65 = _tmp0*_tmp15;
    const double _tmp66 = _tmp14*_tmp65;
    const double _tmp67 = _tmp15*_tmp36;
    const double _tmp68 = _tmp40*_tmp46;
    const double _tmp69 = (83427634273.0/26450000000000.0)*_tmp42;
    const double _tmp70 = _tmp46*_tmp69;
    const double _tmp71 = _tmp40*_tmp69;
    const double _tmp72 = nhgen_sin(wrist_2);
    const double _tmp73 = (_tmp72*_tmp72);
    const double _tmp74 = _tmp43*_tmp73;
    const double _tmp75 = _tmp42*_tmp68;
    const double _tmp76 = _tmp48*_tmp73;
    const double _tmp77 = _tmp40*_tmp73;
    const double _tmp78 = _tmp40*_tmp59;
    const double _tmp79 = _tmp24*_tmp61;
    const double _tmp80 = _tmp14*_tmp56;
    const double _tmp81 = _tmp31*_tmp80;
    const double _tmp82 = _tmp60*_tmp8;
    const double _tmp83 = _tmp15*_tmp6;
    const double _tmp84 = _tmp14*_tmp83;
    const double _tmp85 = _tmp15*m_wrist_3_link;
    const double _tmp86 = _tmp36*_tmp85;
    const double _tmp87 = _tmp24*_tmp59;
    const double _tmp88 = _tmp31*_tmp53;
    const double _tmp89 = _tmp14*_tmp88;
    const double _tmp90 = _tmp3*_tmp85;
    const double _tmp91 = _tmp31*_tmp90;
    const double _tmp92 = _tmp14*_tmp8;
    const double _tmp93 = _tmp24*_tmp31;
    const double _tmp94 = (50691307781.0/2300000000000.0)*_tmp93;
    const double _tmp95 = _tmp15*_tmp3;
    const double _tmp96 = _tmp32*_tmp36;
    const double _tmp97 = _tmp69*_tmp93;
    const double _tmp98 = _tmp45*_tmp95;
    const double _tmp99 = (50691307781.0/1150000000000.0)*_tmp93;
    const double _tmp100 = _tmp44*_tmp92;
    const double _tmp101 = _tmp40*_tmp96;
    const double _tmp102 = _tmp25*_tmp31;
    const double _tmp103 = (3583449.0/4232000000.0)*_tmp102;
    const double _tmp104 = _tmp54*_tmp95;
    const double _tmp105 = (2970117.0/423200000.0)*_tmp31;
    const double _tmp106 = _tmp56*_tmp92;
    const double _tmp107 = _tmp25*_tmp67;
    const double _tmp108 = _tmp25*_tmp66;
    const double _tmp109 = _tmp28*_tmp52;
    const double _tmp110 = (5679.0/4232000.0)*_tmp6;
    const double _tmp111 = _tmp88*_tmp95;
    const double _tmp112 = _tmp53*_tmp67;
    const double _tmp113 = nhgen_cos(wrist_2);
    const double _tmp114 = _tmp113*_tmp92;
    const double _tmp115 = nhgen_cos(wrist_3);
    const double _tmp116 = _tmp115*_tmp41;
    const double _tmp117 = (83427634273.0/52900000000000.0)*_tmp116;
    const double _tmp118 = _tmp113*_tmp95;
    const double _tmp119 = _tmp115*_tmp31;
    const double _tmp120 = _tmp113*_tmp24;
    const double _tmp121 = _tmp120*_tmp41;
    const double _tmp122 = _tmp119*_tmp121;
    const double _tmp123 = _tmp118*_tmp45;
    const double _tmp124 = (83427634273.0/26450000000000.0)*_tmp116;
    const double _tmp125 = (83427634273.0/26450000000000.0)*_tmp122;
    const double _tmp126 = _tmp114*_tmp44;
    const double _tmp127 = _tmp124*_tmp40;
    const double _tmp128 = _tmp25*_tmp96;
    const double _tmp129 = _tmp102*_tmp98;
    const double _tmp130 = _tmp106*_tmp93;
    const double _tmp131 = _tmp112*_tmp40;
    const double _tmp132 = (83427634273.0/13225000000000.0)*_tmp42;
    const double _tmp133 = _tmp132*_tmp93;
    const double _tmp134 = _tmp47*_tmp73;
    const double _tmp135 = _tmp134*_tmp93;
    const double _tmp136 = _tmp73*_tmp97;
    const double _tmp137 = _tmp73*_tmp96;
    const double _tmp138 = _tmp122*_tmp46;
    const double _tmp139 = _tmp116*_tmp40;
    const double _tmp140 = (83427634273.0/13225000000000.0)*_tmp139;
    const double _tmp141 = _tmp122*_tmp96;
    const double _tmp142 = _tmp100*_tmp133 - _tmp100*_tmp136 - _tmp100*_tmp99 + _tmp101*_tmp132 - 50691307781.0/1150000000000.0*_tmp101 - _tmp103*_tmp92 - _tmp103*_tmp95 - _tmp104*_tmp105 - _tmp105*_tmp106 - 32181.0/8464000.0*_tmp107 - 5679.0/4232000.0*_tmp108 + (5679.0/4232000.0)*_tmp109 + (6549.0/4232000.0)*_tmp11 + _tmp110*_tmp33 + _tmp110*_tmp37 + (32181.0/8464000.0)*_tmp111 + (452817.0/33062500.0)*_tmp112 + _tmp114*_tmp117 - _tmp114*_tmp127 + _tmp117*_tmp118 - _tmp118*_tmp127 + (83427634273.0/52900000000000.0)*_tmp122 - _tmp123*_tmp124 + _tmp123*_tmp140 - _tmp124*_tmp126 - _tmp125*_tmp44 - _tmp125*_tmp45 + _tmp126*_tmp140 - 2970117.0/423200000.0*_tmp128 + (3583449.0/2116000000.0)*_tmp129 + (3583449.0/2116000000.0)*_tmp130 + (3583449.0/2116000000.0)*_tmp131 + _tmp133*_tmp98 + _tmp134*_tmp96 + _tmp135*_tmp92 + _tmp135*_tmp95 - _tmp136*_tmp98 - _tmp137*_tmp71 + (83427634273.0/13225000000000.0)*_tmp138 - 83427634273.0/13225000000000.0*_tmp141 + (3989013.0/211600000.0)*_tmp2 + (32181.0/8464000.0)*_tmp28 + _tmp39*_tmp44 - _tmp39 - _tmp40*_tmp47 + _tmp40*_tmp74 - _tmp40*_tmp76 + (50691307781.0/4600000000000.0)*_tmp40 + _tmp43 - _tmp44*_tmp50 + _tmp44*_tmp71 + _tmp44*_tmp74 - _tmp44*_tmp76 + (786533363323.0/6612500000000.0)*_tmp44 - _tmp45*_tmp50 - _tmp45*_tmp55 + _tmp45*_tmp71 + _tmp45*_tmp74 + (1989566654309.0/52900000000000.0)*_tmp45 - 1989566654309.0/26450000000000.0*_tmp46 - _tmp48 - _tmp49*_tmp77 - _tmp49 - 3583449.0/8464000000.0*_tmp51 - 2611839.0/42320000.0*_tmp52 - 26673.0/1692800.0*_tmp53 + _tmp54*_tmp64 + (452817.0/66125000.0)*_tmp54 + _tmp55 + _tmp56*_tmp64 + (8138161.0/529000000.0)*_tmp56 - 9150333.0/423200000.0*_tmp57 - 2970117.0/846400000.0*_tmp58 - 452817.0/33062500.0*_tmp59 - 51.0/8464.0*_tmp60 + (26673.0/1692800.0)*_tmp61 + (32181.0/8464000.0)*_tmp63 + (9150333.0/423200000.0)*_tmp66 + (51851887.0/846400000.0)*_tmp67 + (50691307781.0/1150000000000.0)*_tmp68 - _tmp69*_tmp96 + _tmp70*_tmp77 + _tmp70 - 83427634273.0/13225000000000.0*_tmp75 - 3583449.0/2116000000.0*_tmp78 - 32181.0/8464000.0*_tmp79 - 32181.0/8464000.0*_tmp81 - 4707.0/846400.0*_tmp82 + (4707.0/846400.0)*_tmp84 + (26673.0/1692800.0)*_tmp86 + (2970117.0/423200000.0)*_tmp87 + (2970117.0/846400000.0)*_tmp89 + (2970117.0/846400000.0)*_tmp91 + _tmp92*_tmp94 - _tmp92*_tmp97 + _tmp94*_tmp95 - _tmp95*_tmp97 + (1989566654309.0/26450000000000.0)*_tmp96 - _tmp98*_tmp99;
    const double _tmp143 = _tmp142 - 84359757.0/4232000000.0*m_wrist_3_link - 341294285207983.0/1058000000000000.0;
    const double _tmp144 = _tmp142 - 63199757.0/4232000000.0*m_wrist_3_link - 109560545207983.0/1058000000000000.0;
    const double _tmp145 = (1329671.0/20000000.0)*_tmp0;
    const double _tmp146 = (870613.0/4000000.0)*_tmp4;
    const double _tmp147 = (2183.0/400000.0)*_tmp6;
    const double _tmp148 = (3050111.0/40000000.0)*_tmp9;
    const double _tmp149 = (17.0/800.0)*_tmp12;
    const double _tmp150 = (1569.0/80000.0)*_tmp19;
    const double _tmp151 = (1893.0/400000.0)*_tmp26;
    const double _tmp152 = (1893.0/400000.0)*_tmp11;
    const double _tmp153 = (51851887.0/184000000.0)*_tmp8;
    const double _tmp154 = (83427634273.0/23000000000000.0)*_tmp42;
    const double _tmp155 = (83427634273.0/11500000000000.0)*_tmp42;
    const double _tmp156 = _tmp155*_tmp45;
    const double _tmp157 = _tmp155*_tmp44;
    const double _tmp158 = (50691307781.0/500000000000.0)*_tmp40;
    const double _tmp159 = (2970117.0/184000000.0)*_tmp25;
    const double _tmp160 = (3583449.0/920000000.0)*_tmp40;
    const double _tmp161 = (83427634273.0/5750000000000.0)*_tmp42;
    const double _tmp162 = _tmp161*_tmp40;
    const double _tmp163 = _tmp154*_tmp73;
    const double _tmp164 = _tmp46*_tmp73;
    const double _tmp165 = (50691307781.0/500000000000.0)*_tmp93;
    const double _tmp166 = _tmp161*_tmp93;
    const double _tmp167 = (50691307781.0/250000000000.0)*_tmp93;
    const double _tmp168 = (3583449.0/920000000.0)*_tmp102;
    const double _tmp169 = (2970117.0/92000000.0)*_tmp31;
    const double _tmp170 = (5679.0/1840000.0)*_tmp6;
    const double _tmp171 = _tmp68*_tmp73;
    const double _tmp172 = (83427634273.0/11500000000000.0)*_tmp116;
    const double _tmp173 = (83427634273.0/5750000000000.0)*_tmp116;
    const double _tmp174 = (83427634273.0/5750000000000.0)*_tmp122;
    const double _tmp175 = _tmp173*_tmp40;
    const double _tmp176 = (83427634273.0/2875000000000.0)*_tmp42;
    const double _tmp177 = _tmp176*_tmp93;
    const double _tmp178 = _tmp155*_tmp73;
    const double _tmp179 = _tmp178*_tmp93;
    const double _tmp180 = _tmp166*_tmp73;
    const double _tmp181 = (83427634273.0/2875000000000.0)*_tmp139;
    const double _tmp182 = -_tmp100*_tmp167 + _tmp100*_tmp177 - _tmp100*_tmp180 + _tmp101*_tmp176 - 50691307781.0/250000000000.0*_tmp101 - _tmp104*_tmp169 - _tmp106*_tmp169 - 32181.0/1840000.0*_tmp107 - 5679.0/1840000.0*_tmp108 + (5679.0/1840000.0)*_tmp109 + (6549.0/1840000.0)*_tmp11 + (32181.0/1840000.0)*_tmp111 + (452817.0/7187500.0)*_tmp112 + _tmp114*_tmp172 - _tmp114*_tmp175 + _tmp118*_tmp172 - _tmp118*_tmp175 + (83427634273.0/11500000000000.0)*_tmp122 - _tmp123*_tmp173 + _tmp123*_tmp181 - _tmp126*_tmp173 + _tmp126*_tmp181 - 2970117.0/92000000.0*_tmp128 + (3583449.0/460000000.0)*_tmp129 + (3583449.0/460000000.0)*_tmp130 + (3583449.0/460000000.0)*_tmp131 - _tmp137*_tmp162 + (83427634273.0/2875000000000.0)*_tmp138 - 83427634273.0/2875000000000.0*_tmp141 + _tmp153*_tmp44 - _tmp153 + _tmp154 - _tmp155*_tmp164 - _tmp155*_tmp40 - _tmp156*_tmp77 - _tmp156 - _tmp157*_tmp77 - _tmp157 - _tmp158*_tmp44 - _tmp158*_tmp45 - _tmp159*_tmp45 + _tmp159 + _tmp160*_tmp54 + _tmp160*_tmp56 + _tmp161*_tmp171 + _tmp161*_tmp46 - _tmp161*_tmp96 + _tmp162*_tmp44 + _tmp162*_tmp45 + _tmp163*_tmp40 + _tmp163*_tmp44 + _tmp163*_tmp45 + _tmp165*_tmp92 + _tmp165*_tmp95 - _tmp166*_tmp92 - _tmp166*_tmp95 - _tmp167*_tmp98 - _tmp168*_tmp92 - _tmp168*_tmp95 + _tmp170*_tmp33 + _tmp170*_tmp37 - _tmp174*_tmp44 - _tmp174*_tmp45 + _tmp177*_tmp98 + _tmp178*_tmp96 + _tmp179*_tmp92 + _tmp179*_tmp95 - _tmp180*_tmp98 + (3989013.0/92000000.0)*_tmp2 + (32181.0/1840000.0)*_tmp28 + (50691307781.0/1000000000000.0)*_tmp40 + (786533363323.0/1437500000000.0)*_tmp44 + (1989566654309.0/11500000000000.0)*_tmp45 - 1989566654309.0/5750000000000.0*_tmp46 - 3583449.0/1840000000.0*_tmp51 - 2611839.0/18400000.0*_tmp52 - 26673.0/368000.0*_tmp53 + (452817.0/14375000.0)*_tmp54 + (8138161.0/115000000.0)*_tmp56 - 9150333.0/184000000.0*_tmp57 - 2970117.0/184000000.0*_tmp58 - 452817.0/7187500.0*_tmp59 - 51.0/3680.0*_tmp60 + (26673.0/368000.0)*_tmp61 + (32181.0/1840000.0)*_tmp63 + (9150333.0/184000000.0)*_tmp66 + (51851887.0/184000000.0)*_tmp67 + (50691307781.0/250000000000.0)*_tmp68 - 83427634273.0/2875000000000.0*_tmp75 - 3583449.0/460000000.0*_tmp78 - 32181.0/1840000.0*_tmp79 - 32181.0/1840000.0*_tmp81 - 4707.0/368000.0*_tmp82 + (4707.0/368000.0)*_tmp84 + (26673.0/368000.0)*_tmp86 + (2970117.0/92000000.0)*_tmp87 + (2970117.0/184000000.0)*_tmp89 + (2970117.0/184000000.0)*_tmp91 + (1989566654309.0/5750000000000.0)*_tmp96 - 69279757.0/920000000.0*m_wrist_3_link - 1476289985413.0/2300000000000.0;
    const double _tmp183 = -_tmp145 - _tmp146 - _tmp147 - _tmp148 - _tmp149 - _tmp150 - _tmp151 + _tmp152*_tmp33 + _tmp152*_tmp37 + (3050111.0/40000000.0)*_tmp17 + _tmp182 + (1569.0/80000.0)*_tmp22 + (1893.0/400000.0)*_tmp29;
    const double _tmp184 = (870613.0/4000000.0)*_tmp65;
    const double _tmp185 = (17.0/800.0)*_tmp83;
    const double _tmp186 = _tmp0*_tmp32;
    const double _tmp187 = (3050111.0/40000000.0)*_tmp186;
    const double _tmp188 = _tmp14*_tmp52;
    const double _tmp189 = (3050111.0/40000000.0)*_tmp188;
    const double _tmp190 = (1569.0/80000.0)*_tmp6;
    const double _tmp191 = _tmp190*_tmp32;
    const double _tmp192 = _tmp190*_tmp36;
    const double _tmp193 = (1893.0/400000.0)*_tmp31;
    const double _tmp194 = _tmp193*_tmp82;
    const double _tmp195 = (4132419.0/1840000000.0)*_tmp25;
    const double _tmp196 = _tmp14*_tmp31;
    const double _tmp197 = (5679.0/1840000.0)*_tmp31;
    const double _tmp198 = _tmp2*_tmp32;
    const double _tmp199 = (5679.0/1840000.0)*_tmp25;
    const double _tmp200 = _tmp14*_tmp4;
    const double _tmp201 = _tmp154*_tmp72;
    const double _tmp202 = _tmp120*_tmp201;
    const double _tmp203 = _tmp14*_tmp15;
    const double _tmp204 = _tmp3*_tmp8;
    const double _tmp205 = _tmp41*_tmp72;
    const double _tmp206 = (83427634273.0/23000000000000.0)*_tmp119*_tmp205;
    const double _tmp207 = _tmp113*_tmp31;
    const double _tmp208 = _tmp201*_tmp207;
    const double _tmp209 = (83427634273.0/23000000000000.0)*_tmp116*_tmp24*_tmp72;
    const double _tmp210 = -_tmp19*_tmp197 - _tmp195*_tmp32 - _tmp195*_tmp36 - 4132419.0/1840000000.0*_tmp196*_tmp85 + _tmp197*_tmp22 + _tmp198*_tmp199 + _tmp199*_tmp200 - _tmp202*_tmp203 + _tmp202*_tmp204 + _tmp203*_tmp206 - _tmp204*_tmp206 + _tmp208*_tmp32 + _tmp208*_tmp36 + _tmp209*_tmp32 + _tmp209*_tmp36 + (4132419.0/1840000000.0)*_tmp3*_tmp88;
    const double _tmp211 = -1893.0/400000.0*_tmp0*_tmp14*_tmp15*_tmp31*m_wrist_3_link - 1893.0/400000.0*_tmp0*_tmp14*_tmp24*_tmp3*m_wrist_3_link - 1893.0/400000.0*_tmp0*_tmp15*_tmp24*_tmp8*m_wrist_3_link + _tmp194 + _tmp210;
    const double _tmp212 = (4707.0/368000.0)*_tmp11;
    const double _tmp213 = (3425127.0/368000000.0)*_tmp15*_tmp53 - 9150333.0/184000000.0*_tmp198 - 9150333.0/184000000.0*_tmp200 - _tmp212*_tmp32 - _tmp212*_tmp36 + (2763914083.0/184000000000.0)*_tmp32 + (3425127.0/368000000.0)*_tmp36*m_wrist_3_link + (2763914083.0/184000000000.0)*_tmp36;
    const double _tmp214 = _tmp187 + _tmp189 + _tmp191 + _tmp192 + _tmp211 + _tmp213;
    const double _tmp215 = (69527437.0/800000000.0)*_tmp15 - 2611839.0/18400000.0*_tmp16 - 51.0/3680.0*_tmp21 + (37111.0/3680000.0)*_tmp85;
    const double _tmp216 = -_tmp184 - _tmp185 - _tmp214 - _tmp215;
    const double _tmp217 = -_tmp214;
    const double _tmp218 = -_tmp211;
    const double _tmp219 = elbow + shoulder_lift;
    const double _tmp220 = _tmp219 + wrist_1;
    const double _tmp221 = nhgen_sin(_tmp220);
    const double _tmp222 = _tmp113*_tmp221;
    const double _tmp223 = 2*wrist_3;
    const double _tmp224 = nhgen_sin(_tmp223);
    const double _tmp225 = (83427634273.0/46000000000000.0)*_tmp224;
    const double _tmp226 = nhgen_cos(_tmp223);
    const double _tmp227 = 83427634273*_tmp226;
    const double _tmp228 = nhgen_cos(_tmp220);
    const double _tmp229 = _tmp228*(_tmp227 + 2448992365727);
    const double _tmp230 = -_tmp222*_tmp225 + (1.0/46000000000000.0)*_tmp229;
    const double _tmp231 = _tmp221*_tmp72;
    const double _tmp232 = (3725320249.0/1000000000000.0)*_tmp231;
    const double _tmp233 = (1569.0/80000.0)*_tmp14*_tmp15*_tmp2*m_wrist_3_link + (3050111.0/40000000.0)*_tmp14*_tmp15*_tmp2 + (1893.0/400000.0)*_tmp14*_tmp2*_tmp3*_tmp31*m_wrist_3_link - _tmp145 - _tmp146 - _tmp147 - _tmp148 - _tmp149 + (1893.0/400000.0)*_tmp15*_tmp2*_tmp31*_tmp8*m_wrist_3_link - _tmp150 - _tmp151 - _tmp182 + (1893.0/400000.0)*_tmp2*_tmp24*_tmp3*_tmp8*m_wrist_3_link;
    const double _tmp234 = (1893.0/400000.0)*_tmp25;
    const double _tmp235 = _tmp186*_tmp234 + _tmp188*_tmp234 + _tmp193*_tmp84 - _tmp194 + _tmp210;
    const double _tmp236 = -_tmp187 - _tmp189 - _tmp191 - _tmp192 + _tmp213 + _tmp235;
    const double _tmp237 = -_tmp184 - _tmp185 + _tmp215 + _tmp236;
    const double _tmp238 = -_tmp230;
    const double _tmp239 = -_tmp232;
    const double _tmp240 = (2970117.0/40000000.0)*_tmp25;
    const double _tmp241 = (83427634273.0/5000000000000.0)*_tmp42;
    const double _tmp242 = (32181.0/400000.0)*_tmp63;
    const double _tmp243 = (32181.0/400000.0)*_tmp28;
    const double _tmp244 = (51851887.0/40000000.0)*_tmp8;
    const double _tmp245 = (1165900078963.0/2500000000000.0)*_tmp93;
    const double _tmp246 = (3583449.0/200000000.0)*_tmp40;
    const double _tmp247 = (83427634273.0/2500000000000.0)*_tmp116;
    const double _tmp248 = (83427634273.0/1250000000000.0)*_tmp42;
    const double _tmp249 = _tmp248*_tmp40;
    const double _tmp250 = _tmp241*_tmp73;
    const double _tmp251 = (83427634273.0/625000000000.0)*_tmp42;
    const double _tmp252 = (83427634273.0/2500000000000.0)*_tmp42;
    const double _tmp253 = _tmp252*_tmp73;
    const double _tmp254 = _tmp251*_tmp93;
    const double _tmp255 = _tmp253*_tmp93;
    const double _tmp256 = (83427634273.0/625000000000.0)*_tmp139;
    const double _tmp257 = 51655237500*m_wrist_3_link;
    const double _tmp258 = _tmp257*_tmp31;
    const double _tmp259 = 83427634273*_tmp72;
    const double _tmp260 = _tmp259*_tmp41;
    const double _tmp261 = _tmp260*(-_tmp119 + _tmp121);
    const double _tmp262 = (1.0/5000000000000.0)*_tmp8;
    const double _tmp263 = 231943750000*m_wrist_3_link;
    const double _tmp264 = 345489260375*_tmp8;
    const double _tmp265 = 214070437500*m_wrist_3_link;
    const double _tmp266 = _tmp265*_tmp8;
    const double _tmp267 = _tmp24*_tmp257;
    const double _tmp268 = _tmp267*_tmp8;
    const double _tmp269 = _tmp116*_tmp259;
    const double _tmp270 = _tmp24*_tmp269;
    const double _tmp271 = 83427634273*_tmp42;
    const double _tmp272 = _tmp271*_tmp72;
    const double _tmp273 = _tmp207*_tmp272;
    const double _tmp274 = _tmp273*_tmp8;
    const double _tmp275 = _tmp120*_tmp272;
    const double _tmp276 = _tmp24*_tmp3;
    const double _tmp277 = _tmp269*_tmp276;
    const double _tmp278 = _tmp119*_tmp260;
    const double _tmp279 = _tmp265*_tmp3 + _tmp273*_tmp3 + 345489260375*_tmp3;
    const double _tmp280 = (1.0/5000000000000.0)*_tmp14*(-_tmp15*_tmp258 - _tmp15*_tmp275 + _tmp15*_tmp278 - _tmp267*_tmp3 + _tmp277 + _tmp279);
    const double _tmp281 = (1.0/5000000000000.0)*_tmp15*(_tmp263 + _tmp264 + _tmp266 - _tmp268 + _tmp270*_tmp8 + _tmp274 + 1998913813750) + _tmp262*_tmp3*(_tmp258 + _tmp261) + _tmp280;
    const double _tmp282 = _tmp258*_tmp3;
    const double _tmp283 = _tmp262*(_tmp15*(_tmp265 - _tmp267 + _tmp270 + _tmp273 + 345489260375) + _tmp261*_tmp3 + _tmp282) + _tmp280;
    const double _tmp284 = 2*wrist_2;
    const double _tmp285 = nhgen_sin(_tmp284);
    const double _tmp286 = _tmp221*_tmp285;
    const double _tmp287 = (83427634273.0/20000000000000.0)*_tmp286;
    const double _tmp288 = _tmp224*_tmp72;
    const double _tmp289 = -83427634273*_tmp288 + 103310475000*m_wrist_3_link;
    const double _tmp290 = -_tmp226*_tmp287 + (1.0/10000000000000.0)*_tmp228*_tmp289 + _tmp287;
    const double _tmp291 = (83427634273.0/10000000000000.0)*_tmp113*_tmp221*_tmp224 - 1.0/10000000000000.0*_tmp229;
    const double _tmp292 = -85682365727.0/5000000000000.0*_tmp231;
    const double _tmp293 = -_tmp240 + _tmp250;
    const double _tmp294 = (32181.0/800000.0)*_tmp28;
    const double _tmp295 = (32181.0/800000.0)*_tmp63;
    const double _tmp296 = _tmp293 + (32563737.0/200000000.0)*m_wrist_3_link + 1007779537673.0/1250000000000.0;
    const double _tmp297 = -_tmp294 - _tmp295 + _tmp296 + (26673.0/160000.0)*_tmp53 + (51851887.0/80000000.0)*_tmp8;
    const double _tmp298 = (2970117.0/80000000.0)*_tmp25;
    const double _tmp299 = -_tmp294 - _tmp295 - _tmp298 + (83427634273.0/5000000000000.0)*_tmp42*_tmp73 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp300 = (83427634273.0/10000000000000.0)*_tmp288;
    const double _tmp301 = (85682365727.0/5000000000000.0)*_tmp113;
    const double _tmp302 = _tmp250 + (3583449.0/400000000.0)*m_wrist_3_link + 1197409921037.0/5000000000000.0;
    const double _tmp303 = -_tmp298 + _tmp302;
    const double _tmp304 = (_tmp115*_tmp115);
    const double _tmp305 = (wrist_2_dot*wrist_2_dot);
    const double _tmp306 = _tmp225*_tmp231*_tmp305;
    const double _tmp307 = (1.0/46000000000000.0)*elbow_dot;
    const double _tmp308 = nhgen_cos(_tmp284);
    const double _tmp309 = wrist_2 + wrist_3;
    const double _tmp310 = wrist_2 - wrist_3;
    const double _tmp311 = -83427634273*_tmp226*_tmp308 + 166855268546*nhgen_cos(_tmp309)*nhgen_cos(_tmp310) + 2448992365727;
    const double _tmp312 = _tmp221*wrist_2_dot;
    const double _tmp313 = -_tmp311*_tmp312;
    const double _tmp314 = (1.0/46000000000000.0)*shoulder_lift_dot;
    const double _tmp315 = (1.0/46000000000000.0)*wrist_1_dot;
    const double _tmp316 = 83427634273*_tmp224;
    const double _tmp317 = _tmp286*_tmp316;
    const double _tmp318 = -_tmp317;
    const double _tmp319 = 2*_tmp228*_tmp72;
    const double _tmp320 = _tmp318 + _tmp319*(_tmp227 + 85682365727);
    const double _tmp321 = (1.0/46000000000000.0)*wrist_3_dot;
    const double _tmp322 = _tmp320*_tmp321;
    const double _tmp323 = _tmp222*_tmp227 + _tmp228*_tmp316;
    const double _tmp324 = -85682365727*_tmp113*_tmp221 + _tmp323;
    const double _tmp325 = wrist_2_dot*wrist_3_dot;
    const double _tmp326 = (1.0/23000000000000.0)*_tmp325;
    const double _tmp327 = 109150*m_wrist_3_link + 1329671;
    const double _tmp328 = 85000*m_wrist_3_link + 870613;
    const double _tmp329 = _tmp328*_tmp52;
    const double _tmp330 = nhgen_cos(_tmp219);
    const double _tmp331 = 784500*m_wrist_3_link;
    const double _tmp332 = _tmp331 + 3050111;
    const double _tmp333 = _tmp330*_tmp332;
    const double _tmp334 = _tmp0*_tmp333;
    const double _tmp335 = -189300*_tmp0*_tmp221*m_wrist_3_link - 2*_tmp2*_tmp327 + 10*_tmp329 + _tmp334 + 300000*m_wrist_3_link + 4241800;
    const double _tmp336 = left_wheel_dot*right_wheel_dot;
    const double _tmp337 = (1.0/423200000.0)*_tmp335*_tmp336;
    const double _tmp338 = (right_wheel_dot*right_wheel_dot);
    const double _tmp339 = -1.0/423200000.0*_tmp335;
    const double _tmp340 = 46*_tmp2*_tmp327;
    const double _tmp341 = 230*_tmp329;
    const double _tmp342 = 23*_tmp334;
    const double _tmp343 = 4353900*_tmp221*_tmp6;
    const double _tmp344 = _tmp0*_tmp327;
    const double _tmp345 = -2839500*_tmp11*_tmp221 + 15*_tmp2*_tmp333 + 150*_tmp328*_tmp4 + 30*_tmp344;
    const double _tmp346 = _tmp340 - _tmp341 - _tmp342 + _tmp343 + _tmp345;
    const double _tmp347 = (1.0/2116000000.0)*shoulder_pan_dot;
    const double _tmp348 = _tmp347*left_wheel_dot;
    const double _tmp349 = _tmp347*right_wheel_dot;
    const double _tmp350 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp351 = (1.0/920000000.0)*_tmp350;
    const double _tmp352 = (1.0/11500000000000.0)*elbow_dot;
    const double _tmp353 = 108847500000*_tmp108;
    const double _tmp354 = 108847500000*_tmp6;
    const double _tmp355 = 108847500000*_tmp109 + _tmp33*_tmp354 - _tmp353 + _tmp354*_tmp37;
    const double _tmp356 = _tmp14*_tmp15*_tmp267;
    const double _tmp357 = _tmp268*_tmp3;
    const double _tmp358 = _tmp258*_tmp32;
    const double _tmp359 = _tmp258*_tmp36;
    const double _tmp360 = 70987500000*_tmp29;
    const double _tmp361 = 70987500000*_tmp11;
    const double _tmp362 = _tmp33*_tmp361;
    const double _tmp363 = _tmp361*_tmp37;
    const double _tmp364 = 70987500000*_tmp26;
    const double _tmp365 = _tmp274*_tmp3;
    const double _tmp366 = _tmp277*_tmp8;
    const double _tmp367 = _tmp278*_tmp32;
    const double _tmp368 = _tmp278*_tmp36;
    const double _tmp369 = _tmp275*_tmp32;
    const double _tmp370 = _tmp275*_tmp36;
    const double _tmp371 = _tmp113*_tmp15*_tmp196*_tmp272;
    const double _tmp372 = _tmp15*_tmp270;
    const double _tmp373 = _tmp14*_tmp372;
    const double _tmp374 = -_tmp356 + _tmp357 + _tmp358 + _tmp359 - _tmp360 - _tmp362 - _tmp363 + _tmp364 - _tmp365 - _tmp366 - _tmp367 - _tmp368 + _tmp369 + _tmp370 + _tmp371 + _tmp373;
    const double _tmp375 = _tmp355 + _tmp374;
    const double _tmp376 = _tmp375*wrist_1_dot;
    const double _tmp377 = (1.0/11500000000000.0)*shoulder_lift_dot;
    const double _tmp378 = (wrist_1_dot*wrist_1_dot);
    const double _tmp379 = (1.0/23000000000000.0)*_tmp378;
    const double _tmp380 = 1753813825000*_tmp57;
    const double _tmp381 = 451087500000*_tmp82;
    const double _tmp382 = -_tmp380 - _tmp381 + 1753813825000*_tmp66 + 451087500000*_tmp84;
    const double _tmp383 = _tmp264*_tmp3;
    const double _tmp384 = 345489260375*_tmp15;
    const double _tmp385 = _tmp14*_tmp384;
    const double _tmp386 = 1143791625000*_tmp17;
    const double _tmp387 = _tmp266*_tmp3;
    const double _tmp388 = _tmp15*_tmp265;
    const double _tmp389 = _tmp14*_tmp388;
    const double _tmp390 = 1143791625000*_tmp9;
    const double _tmp391 = 294187500000*_tmp22;
    const double _tmp392 = 294187500000*_tmp19;
    const double _tmp393 = -_tmp383 + _tmp385 - _tmp386 - _tmp387 + _tmp389 + _tmp390 - _tmp391 + _tmp392;
    const double _tmp394 = _tmp375 + _tmp382 + _tmp393;
    const double _tmp395 = _tmp352*shoulder_lift_dot;
    const double _tmp396 = (elbow_dot*elbow_dot);
    const double _tmp397 = (1.0/23000000000000.0)*_tmp396;
    const double _tmp398 = (83427634273.0/52900000000000.0)*left_wheel_dot;
    const double _tmp399 = _tmp115*_tmp92;
    const double _tmp400 = _tmp115*_tmp95;
    const double _tmp401 = _tmp119*_tmp24;
    const double _tmp402 = _tmp113*_tmp41;
    const double _tmp403 = _tmp402*_tmp45;
    const double _tmp404 = _tmp402*_tmp44;
    const double _tmp405 = _tmp40*_tmp402;
    const double _tmp406 = 2*_tmp44;
    const double _tmp407 = 2*_tmp40;
    const double _tmp408 = 2*_tmp45;
    const double _tmp409 = 2*_tmp402;
    const double _tmp410 = 2*_tmp92;
    const double _tmp411 = _tmp121*_tmp31;
    const double _tmp412 = 2*_tmp95;
    const double _tmp413 = 4*_tmp40;
    const double _tmp414 = 4*_tmp46;
    const double _tmp415 = 4*_tmp96;
    const double _tmp416 = 4*_tmp411;
    const double _tmp417 = -_tmp100*_tmp416 + _tmp399*_tmp406 + _tmp399*_tmp407 - _tmp399*_tmp413*_tmp44 - _tmp399 + _tmp400*_tmp407 + _tmp400*_tmp408 - _tmp400*_tmp413*_tmp45 - _tmp400 + _tmp401*_tmp406 + _tmp401*_tmp408 - _tmp401*_tmp414 + _tmp401*_tmp415 - _tmp401 - _tmp403*_tmp407 + _tmp403 - _tmp404*_tmp407 + _tmp404 + _tmp405*_tmp414 - _tmp405*_tmp415 + _tmp405 - _tmp409*_tmp46 + _tmp409*_tmp96 + _tmp410*_tmp411 + _tmp411*_tmp412 - _tmp416*_tmp98;
    const double _tmp418 = -_tmp205*_tmp417;
    const double _tmp419 = _tmp418*wrist_2_dot;
    const double _tmp420 = (83427634273.0/52900000000000.0)*right_wheel_dot;
    const double _tmp421 = _tmp205*_tmp417;
    const double _tmp422 = _tmp421*wrist_2_dot;
    const double _tmp423 = (83427634273.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp424 = 5006024750000*_tmp52;
    const double _tmp425 = 488750000000*_tmp60;
    const double _tmp426 = 318750000000*_tmp12 - _tmp263*_tmp3 - 1998913813750*_tmp3 + 3264798750000*_tmp4;
    const double _tmp427 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp428 = (1.0/23000000000000.0)*_tmp427;
    const double _tmp429 = _tmp120*_tmp31;
    const double _tmp430 = 2*_tmp116;
    const double _tmp431 = _tmp430*_tmp45;
    const double _tmp432 = _tmp430*_tmp44;
    const double _tmp433 = 2*_tmp42;
    const double _tmp434 = _tmp116*_tmp73;
    const double _tmp435 = _tmp40*_tmp434;
    const double _tmp436 = 4*_tmp116;
    const double _tmp437 = _tmp40*_tmp436;
    const double _tmp438 = _tmp401*_tmp41;
    const double _tmp439 = 4*_tmp438;
    const double _tmp440 = 4*_tmp42;
    const double _tmp441 = _tmp413*_tmp42;
    const double _tmp442 = 4*_tmp429;
    const double _tmp443 = _tmp42*_tmp442;
    const double _tmp444 = 8*_tmp116;
    const double _tmp445 = 8*_tmp438;
    const double _tmp446 = _tmp438*_tmp73;
    const double _tmp447 = 8*_tmp42;
    const double _tmp448 = _tmp40*_tmp447;
    const double _tmp449 = _tmp429*_tmp447;
    const double _tmp450 = _tmp439*_tmp73;
    const double _tmp451 = _tmp100*_tmp445 - _tmp100*_tmp450 + _tmp101*_tmp444 - _tmp114*_tmp406 - _tmp114*_tmp407 - _tmp114*_tmp433 + _tmp114*_tmp441 + _tmp114 + _tmp116 - _tmp118*_tmp407 - _tmp118*_tmp408 - _tmp118*_tmp433 + _tmp118*_tmp441 + _tmp118 + _tmp123*_tmp413 + _tmp123*_tmp440 - _tmp123*_tmp448 + _tmp126*_tmp413 + _tmp126*_tmp440 - _tmp126*_tmp448 + _tmp137*_tmp430 - _tmp164*_tmp430 - _tmp40*_tmp430 - _tmp406*_tmp429 - _tmp408*_tmp429 + _tmp410*_tmp446 + _tmp412*_tmp446 - _tmp415*_tmp435 - _tmp429*_tmp433 + _tmp429 - _tmp431*_tmp77 - _tmp431 - _tmp432*_tmp77 - _tmp432 + _tmp434*_tmp44 + _tmp434*_tmp45 + 4*_tmp434*_tmp68 + _tmp435 + _tmp436*_tmp46 - _tmp436*_tmp96 + _tmp437*_tmp44 + _tmp437*_tmp45 - _tmp439*_tmp92 - _tmp439*_tmp95 + _tmp44*_tmp443 + _tmp442*_tmp46 - _tmp442*_tmp96 + _tmp443*_tmp45 - _tmp444*_tmp68 + _tmp445*_tmp98 - _tmp449*_tmp46 + _tmp449*_tmp96 - _tmp450*_tmp98;
    const double _tmp452 = _tmp451*wrist_3_dot;
    const double _tmp453 = -_tmp451;
    const double _tmp454 = _tmp453*wrist_3_dot;
    const double _tmp455 = 108847500000*_tmp31;
    const double _tmp456 = _tmp19*_tmp455;
    const double _tmp457 = 108847500000*_tmp25;
    const double _tmp458 = _tmp198*_tmp457;
    const double _tmp459 = _tmp200*_tmp457;
    const double _tmp460 = _tmp22*_tmp455;
    const double _tmp461 = _tmp14*_tmp53;
    const double _tmp462 = 185632312500*_tmp31;
    const double _tmp463 = 371264625000*_tmp31;
    const double _tmp464 = 185632312500*_tmp25;
    const double _tmp465 = 371264625000*_tmp25;
    const double _tmp466 = _tmp58*_tmp92;
    const double _tmp467 = 201131250000*_tmp14;
    const double _tmp468 = _tmp467*_tmp58;
    const double _tmp469 = _tmp31*_tmp61;
    const double _tmp470 = 201131250000*_tmp469;
    const double _tmp471 = _tmp3*_tmp32;
    const double _tmp472 = _tmp25*_tmp471;
    const double _tmp473 = 201131250000*_tmp472;
    const double _tmp474 = _tmp31*_tmp86;
    const double _tmp475 = 201131250000*_tmp474;
    const double _tmp476 = 1165900078963*_tmp93;
    const double _tmp477 = 185632312500*_tmp62;
    const double _tmp478 = 201131250000*_tmp88;
    const double _tmp479 = _tmp113*_tmp116;
    const double _tmp480 = 83427634273*_tmp479;
    const double _tmp481 = 44793112500*_tmp102;
    const double _tmp482 = 166855268546*_tmp42;
    const double _tmp483 = _tmp482*_tmp92;
    const double _tmp484 = _tmp482*_tmp95;
    const double _tmp485 = _tmp482*_tmp93;
    const double _tmp486 = _tmp25*_tmp467;
    const double _tmp487 = 2331800157926*_tmp93;
    const double _tmp488 = _tmp45*_tmp487;
    const double _tmp489 = _tmp44*_tmp487;
    const double _tmp490 = 2331800157926*_tmp40;
    const double _tmp491 = _tmp490*_tmp92;
    const double _tmp492 = _tmp490*_tmp95;
    const double _tmp493 = _tmp46*_tmp93;
    const double _tmp494 = 4663600315852*_tmp493;
    const double _tmp495 = 4663600315852*_tmp40;
    const double _tmp496 = _tmp495*_tmp98;
    const double _tmp497 = _tmp100*_tmp495;
    const double _tmp498 = 333710537092*_tmp42;
    const double _tmp499 = _tmp498*_tmp98;
    const double _tmp500 = _tmp498*_tmp93;
    const double _tmp501 = _tmp45*_tmp500;
    const double _tmp502 = _tmp100*_tmp498;
    const double _tmp503 = _tmp44*_tmp500;
    const double _tmp504 = _tmp40*_tmp498;
    const double _tmp505 = _tmp504*_tmp92;
    const double _tmp506 = _tmp504*_tmp95;
    const double _tmp507 = 89586225000*_tmp102*_tmp45;
    const double _tmp508 = 89586225000*_tmp56*_tmp93;
    const double _tmp509 = 89586225000*_tmp40*_tmp461;
    const double _tmp510 = 89586225000*_tmp51*_tmp95;
    const double _tmp511 = _tmp271*_tmp73;
    const double _tmp512 = _tmp511*_tmp92;
    const double _tmp513 = _tmp511*_tmp95;
    const double _tmp514 = _tmp511*_tmp93;
    const double _tmp515 = 166855268546*_tmp479;
    const double _tmp516 = _tmp45*_tmp515;
    const double _tmp517 = _tmp44*_tmp515;
    const double _tmp518 = _tmp40*_tmp515;
    const double _tmp519 = 333710537092*_tmp479;
    const double _tmp520 = _tmp46*_tmp519;
    const double _tmp521 = _tmp40*_tmp519;
    const double _tmp522 = _tmp45*_tmp521;
    const double _tmp523 = _tmp44*_tmp521;
    const double _tmp524 = _tmp482*_tmp73;
    const double _tmp525 = _tmp524*_tmp98;
    const double _tmp526 = _tmp485*_tmp73;
    const double _tmp527 = _tmp45*_tmp526;
    const double _tmp528 = _tmp100*_tmp524;
    const double _tmp529 = _tmp44*_tmp526;
    const double _tmp530 = _tmp483*_tmp77;
    const double _tmp531 = _tmp484*_tmp77;
    const double _tmp532 = 179172450000*_tmp59*_tmp93;
    const double _tmp533 = 179172450000*_tmp40;
    const double _tmp534 = _tmp104*_tmp533;
    const double _tmp535 = _tmp106*_tmp533;
    const double _tmp536 = 667421074184*_tmp42;
    const double _tmp537 = _tmp493*_tmp536;
    const double _tmp538 = _tmp40*_tmp536;
    const double _tmp539 = _tmp538*_tmp98;
    const double _tmp540 = _tmp100*_tmp538;
    const double _tmp541 = _tmp164*_tmp500;
    const double _tmp542 = _tmp499*_tmp77;
    const double _tmp543 = _tmp502*_tmp77;
    const double _tmp544 = 667421074184*_tmp479;
    const double _tmp545 = _tmp544*_tmp68;
    const double _tmp546 = _tmp93*_tmp96;
    const double _tmp547 = 4663600315852*_tmp546;
    const double _tmp548 = _tmp536*_tmp546;
    const double _tmp549 = 179172450000*_tmp102*_tmp96;
    const double _tmp550 = _tmp519*_tmp96;
    const double _tmp551 = 333710537092*_tmp122;
    const double _tmp552 = _tmp551*_tmp92;
    const double _tmp553 = _tmp551*_tmp95;
    const double _tmp554 = 667421074184*_tmp122;
    const double _tmp555 = _tmp554*_tmp98;
    const double _tmp556 = _tmp100*_tmp554;
    const double _tmp557 = _tmp101*_tmp544;
    const double _tmp558 = _tmp137*_tmp500;
    const double _tmp559 = -_tmp476 - _tmp477 - _tmp478 - _tmp480 + _tmp481 + _tmp483 + _tmp484 + _tmp485 + _tmp486 + _tmp488 + _tmp489 + _tmp491 + _tmp492 - _tmp494 - _tmp496 - _tmp497 - _tmp499 - _tmp501 - _tmp502 - _tmp503 - _tmp505 - _tmp506 - _tmp507 - _tmp508 - _tmp509 - _tmp510 - _tmp512 - _tmp513 - _tmp514 + _tmp516 + _tmp517 + _tmp518 - _tmp520 - _tmp522 - _tmp523 + _tmp525 + _tmp527 + _tmp528 + _tmp529 + _tmp530 + _tmp531 + _tmp532 + _tmp534 + _tmp535 + _tmp537 + _tmp539 + _tmp540 - _tmp541 - _tmp542 - _tmp543 + _tmp545 + _tmp547 - _tmp548 - _tmp549 + _tmp550 + _tmp552 + _tmp553 - _tmp555 - _tmp556 - _tmp557 + _tmp558;
    const double _tmp560 = -_tmp468 + _tmp470 + _tmp473 + _tmp475 + _tmp559;
    const double _tmp561 = 2331800157926*_tmp100 - 89586225000*_tmp104 - 89586225000*_tmp106 + _tmp112*_tmp463 + 44793112500*_tmp461 + _tmp462*_tmp54 + _tmp462*_tmp56 - _tmp463*_tmp59 + _tmp464*_tmp92 + _tmp464*_tmp95 - _tmp465*_tmp98 - 371264625000*_tmp466 + _tmp560 + 44793112500*_tmp90 - 1165900078963*_tmp92 - 1165900078963*_tmp95 + 2331800157926*_tmp98;
    const double _tmp562 = 70987500000*_tmp31;
    const double _tmp563 = _tmp562*_tmp82;
    const double _tmp564 = 70987500000*_tmp25;
    const double _tmp565 = _tmp186*_tmp564;
    const double _tmp566 = _tmp188*_tmp564;
    const double _tmp567 = _tmp562*_tmp84;
    const double _tmp568 = -_tmp563 + _tmp565 + _tmp566 + _tmp567;
    const double _tmp569 = _tmp561 + _tmp568;
    const double _tmp570 = -_tmp456 + _tmp458 + _tmp459 + _tmp460 + _tmp569;
    const double _tmp571 = (1.0/52900000000000.0)*left_wheel_dot;
    const double _tmp572 = _tmp571*wrist_1_dot;
    const double _tmp573 = -_tmp570;
    const double _tmp574 = _tmp573*wrist_1_dot;
    const double _tmp575 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp576 = (1.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp577 = 3240742937500*_tmp14;
    const double _tmp578 = _tmp44*_tmp577;
    const double _tmp579 = 3979133308618*_tmp95;
    const double _tmp580 = 833531250000*_tmp14;
    const double _tmp581 = _tmp56*_tmp580;
    const double _tmp582 = 724507200000*_tmp90;
    const double _tmp583 = 3240742937500*_tmp471;
    const double _tmp584 = _tmp53*_tmp95;
    const double _tmp585 = 833531250000*_tmp584;
    const double _tmp586 = _tmp580*m_wrist_3_link;
    const double _tmp587 = 3979133308618*_tmp92;
    const double _tmp588 = 7958266617236*_tmp98;
    const double _tmp589 = 7958266617236*_tmp100;
    const double _tmp590 = _tmp463*_tmp54;
    const double _tmp591 = _tmp463*_tmp56;
    const double _tmp592 = 724507200000*_tmp461;
    const double _tmp593 = 1143791625000*_tmp186;
    const double _tmp594 = 1143791625000*_tmp188;
    const double _tmp595 = 1449014400000*_tmp104;
    const double _tmp596 = 1449014400000*_tmp106;
    const double _tmp597 = _tmp465*_tmp92;
    const double _tmp598 = _tmp465*_tmp95;
    const double _tmp599 = 294187500000*_tmp6;
    const double _tmp600 = _tmp32*_tmp599;
    const double _tmp601 = _tmp36*_tmp599;
    const double _tmp602 = 742529250000*_tmp31*_tmp59;
    const double _tmp603 = 742529250000*_tmp25*_tmp98;
    const double _tmp604 = 742529250000*_tmp466;
    const double _tmp605 = 742529250000*_tmp67*_tmp88;
    const double _tmp606 = _tmp476 + _tmp477 + _tmp478 + _tmp480 - _tmp481 - _tmp483 - _tmp484 - _tmp485 - _tmp486 - _tmp488 - _tmp489 - _tmp491 - _tmp492 + _tmp494 + _tmp496 + _tmp497 + _tmp499 + _tmp501 + _tmp502 + _tmp503 + _tmp505 + _tmp506 + _tmp507 + _tmp508 + _tmp509 + _tmp510 + _tmp512 + _tmp513 + _tmp514 - _tmp516 - _tmp517 - _tmp518 + _tmp520 + _tmp522 + _tmp523 - _tmp525 - _tmp527 - _tmp528 - _tmp529 - _tmp530 - _tmp531 - _tmp532 - _tmp534 - _tmp535 - _tmp537 - _tmp539 - _tmp540 + _tmp541 + _tmp542 + _tmp543 - _tmp545 - _tmp547 + _tmp548 + _tmp549 - _tmp550 - _tmp552 - _tmp553 + _tmp555 + _tmp556 + _tmp557 - _tmp558 + _tmp563 - _tmp565 - _tmp566 - _tmp567 + _tmp577 + _tmp586 + _tmp587 - _tmp588 - _tmp589 - _tmp590 - _tmp591 + _tmp592 + _tmp593 + _tmp594 - _tmp595 - _tmp596 - _tmp597 - _tmp598 + _tmp600 + _tmp601 + _tmp602 + _tmp603 + _tmp604 - _tmp605;
    const double _tmp607 = _tmp468 - _tmp470 - _tmp473 - _tmp475 - _tmp578 + _tmp579 - _tmp581 + _tmp582 + _tmp583 + _tmp585 + _tmp606;
    const double _tmp608 = 451087500000*_tmp11;
    const double _tmp609 = _tmp456 - _tmp458 - _tmp459 - _tmp460;
    const double _tmp610 = 1753813825000*_tmp198 + 1753813825000*_tmp200 + _tmp32*_tmp608 + _tmp36*_tmp608 + _tmp609;
    const double _tmp611 = _tmp607 + _tmp610;
    const double _tmp612 = (1.0/52900000000000.0)*elbow_dot;
    const double _tmp613 = _tmp612*left_wheel_dot;
    const double _tmp614 = _tmp612*right_wheel_dot;
    const double _tmp615 = _tmp352*shoulder_pan_dot;
    const double _tmp616 = 6481485875000*_tmp14*_tmp44;
    const double _tmp617 = 3264798750000*_tmp65;
    const double _tmp618 = 12584533813168*_tmp95;
    const double _tmp619 = 1667062500000*_tmp80;
    const double _tmp620 = 318750000000*_tmp83;
    const double _tmp621 = 1627632200000*_tmp90;
    const double _tmp622 = 6481485875000*_tmp471;
    const double _tmp623 = 402262500000*_tmp469;
    const double _tmp624 = 402262500000*_tmp14*_tmp58;
    const double _tmp625 = 1667062500000*_tmp584;
    const double _tmp626 = 402262500000*_tmp472;
    const double _tmp627 = 402262500000*_tmp474;
    const double _tmp628 = _tmp606 - _tmp616 + _tmp617 + _tmp618 - _tmp619 + _tmp620 + _tmp621 + _tmp622 - _tmp623 + _tmp624 + _tmp625 - _tmp626 - _tmp627;
    const double _tmp629 = 5006024750000*_tmp16 + 488750000000*_tmp21;
    const double _tmp630 = _tmp610 + _tmp628 + _tmp629;
    const double _tmp631 = _tmp571*shoulder_lift_dot;
    const double _tmp632 = _tmp575*shoulder_lift_dot;
    const double _tmp633 = _tmp377*shoulder_pan_dot;
    const double _tmp634 = _tmp311*_tmp312;
    const double _tmp635 = -_tmp320;
    const double _tmp636 = _tmp321*_tmp635;
    const double _tmp637 = (left_wheel_dot*left_wheel_dot);
    const double _tmp638 = -_tmp340 + _tmp341 + _tmp342 - _tmp343 + _tmp345;
    const double _tmp639 = -_tmp638;
    const double _tmp640 = _tmp355 + _tmp356 - _tmp357 - _tmp358 - _tmp359 + _tmp360 + _tmp362 + _tmp363 - _tmp364 + _tmp365 + _tmp366 + _tmp367 + _tmp368 - _tmp369 - _tmp370 - _tmp371 - _tmp373;
    const double _tmp641 = _tmp640*wrist_1_dot;
    const double _tmp642 = _tmp382 + _tmp383 - _tmp385 + _tmp386 + _tmp387 - _tmp389 - _tmp390 + _tmp391 - _tmp392 + _tmp640;
    const double _tmp643 = _tmp569 + _tmp609;
    const double _tmp644 = -_tmp643;
    const double _tmp645 = _tmp643*wrist_1_dot;
    const double _tmp646 = -_tmp577 - _tmp586 - _tmp587 + _tmp588 + _tmp589 + _tmp590 + _tmp591 - _tmp592 + _tmp595 + _tmp596 + _tmp597 + _tmp598 - _tmp602 - _tmp603 - _tmp604 + _tmp605;
    const double _tmp647 = _tmp560 + _tmp578 - _tmp579 + _tmp581 - _tmp582 - _tmp583 - _tmp585 + _tmp646;
    const double _tmp648 = _tmp568 - _tmp593 - _tmp594 - _tmp600 - _tmp601 + _tmp610;
    const double _tmp649 = _tmp647 + _tmp648;
    const double _tmp650 = -_tmp649;
    const double _tmp651 = _tmp559 + _tmp616 - _tmp618 + _tmp619 - _tmp621 - _tmp622 + _tmp623 - _tmp624 - _tmp625 + _tmp626 + _tmp627 + _tmp646;
    const double _tmp652 = -_tmp617 - _tmp620 + _tmp629 + _tmp648 + _tmp651;
    const double _tmp653 = -_tmp652;
    const double _tmp654 = (83427634273.0/10000000000000.0)*_tmp224*_tmp305;
    const double _tmp655 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp656 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp657 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp658 = _tmp635*wrist_3_dot;
    const double _tmp659 = -2*_tmp221*_tmp289 + 83427634273*_tmp228*_tmp285*(1 - _tmp226);
    const double _tmp660 = _tmp659*wrist_1_dot;
    const double _tmp661 = _tmp14*(83427634273*_tmp115*_tmp3*_tmp31*_tmp41*_tmp72 + 51655237500*_tmp15*_tmp24*m_wrist_3_link - _tmp15*_tmp273 - _tmp275*_tmp3 - _tmp282 - _tmp372 - _tmp384 - _tmp388) + _tmp8*(_tmp15*(83427634273*_tmp115*_tmp31*_tmp41*_tmp72 - _tmp258 - _tmp275) + _tmp276*(83427634273*_tmp115*_tmp41*_tmp72 - _tmp257) + _tmp279);
    const double _tmp662 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp663 = (83427634273.0/11500000000000.0)*left_wheel_dot;
    const double _tmp664 = (83427634273.0/11500000000000.0)*right_wheel_dot;
    const double _tmp665 = (83427634273.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp666 = -_tmp561;
    const double _tmp667 = left_wheel_dot*wrist_1_dot;
    const double _tmp668 = _tmp561*wrist_1_dot;
    const double _tmp669 = (1.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp670 = -_tmp647;
    const double _tmp671 = -_tmp651;
    const double _tmp672 = nhgen_cos(elbow + wrist_1);
    const double _tmp673 = _tmp14*_tmp332 + 189300*_tmp672*m_wrist_3_link;
    const double _tmp674 = (17.0/80000000.0)*_tmp673;
    const double _tmp675 = (1.0/5000000000000.0)*_tmp350;
    const double _tmp676 = (1.0/105800000000000.0)*_tmp637;
    const double _tmp677 = (1.0/105800000000000.0)*_tmp338;
    const double _tmp678 = m_wrist_3_link*(1569*_tmp31 + 1700*_tmp672);
    const double _tmp679 = (1893.0/80000000.0)*_tmp678;
    const double _tmp680 = elbow_dot*shoulder_lift_dot;
    const double _tmp681 = _tmp576*left_wheel_dot;
    const double _tmp682 = _tmp576*right_wheel_dot;
    const double _tmp683 = (1.0/52900000000000.0)*_tmp336;
    const double _tmp684 = elbow_dot*wrist_1_dot;
    const double _tmp685 = (1893.0/40000000.0)*_tmp678;
    const double _tmp686 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp687 = 166855268546*_tmp113*_tmp224*_tmp228 + _tmp221*_tmp227*_tmp308 + _tmp221*(166855268546*nhgen_sin(_tmp309)*nhgen_sin(_tmp310) + 2448992365727);
    const double _tmp688 = _tmp687*wrist_2_dot;
    const double _tmp689 = (1.0/10000000000000.0)*shoulder_pan_dot;
    const double _tmp690 = (1.0/46000000000000.0)*_tmp688;
    const double _tmp691 = _tmp227 - 85682365727;
    const double _tmp692 = _tmp317 - _tmp319*_tmp691;
    const double _tmp693 = _tmp318 + _tmp319*_tmp691;
    const double _tmp694 = 83427634273*_tmp304;
    const double _tmp695 = (1.0/2500000000000.0)*_tmp72;
    const double _tmp696 = _tmp113*_tmp72;
    const double _tmp697 = _tmp252*_tmp696*wrist_2_dot;
    const double _tmp698 = (83427634273.0/2500000000000.0)*_tmp434*wrist_3_dot;
    const double _tmp699 = _tmp113*_tmp654 + (1893.0/20000.0)*_tmp221*g*m_wrist_3_link + _tmp321*_tmp692*right_wheel_dot + _tmp321*_tmp693*left_wheel_dot + _tmp325*_tmp695*(_tmp694 - 84555000000) - _tmp688*_tmp689 + _tmp689*_tmp692*wrist_3_dot + _tmp690*left_wheel_dot - _tmp690*right_wheel_dot + _tmp697*elbow_dot + _tmp697*shoulder_lift_dot + _tmp697*wrist_1_dot + _tmp698*elbow_dot + _tmp698*shoulder_lift_dot + _tmp698*wrist_1_dot;
    const double _tmp700 = -1.0/2000000.0*_tmp333*g + _tmp699;
    const double _tmp701 = (2970117.0/80000000.0)*_tmp62;
    const double _tmp702 = (2970117.0/40000000.0)*_tmp62;
    const double _tmp703 = wrist_3_dot*(_tmp694 + 1127365727);
    const double _tmp704 = _tmp662*_tmp72;
    const double _tmp705 = _tmp695*_tmp703;
    const double _tmp706 = _tmp696*(_tmp304 - 1);
    const double _tmp707 = (83427634273.0/2500000000000.0)*_tmp706;
    const double _tmp708 = (83427634273.0/5000000000000.0)*_tmp396;
    const double _tmp709 = (83427634273.0/5000000000000.0)*_tmp706;
    const double _tmp710 = 85682365727*_tmp222 + _tmp323;
    const double _tmp711 = _tmp710*wrist_3_dot;
    const double _tmp712 = (1.0/23000000000000.0)*_tmp711;
    const double _tmp713 = (1.0/5000000000000.0)*shoulder_pan_dot;
    const double _tmp714 = (1.0/46000000000000.0)*_tmp687;
    const double _tmp715 = _tmp714*left_wheel_dot;
    const double _tmp716 = _tmp714*right_wheel_dot;
    const double _tmp717 = _tmp687*shoulder_pan_dot;
    const double _tmp718 = (83427634273.0/52900000000000.0)*_tmp336;
    const double _tmp719 = _tmp423*left_wheel_dot;
    const double _tmp720 = _tmp423*right_wheel_dot;
    const double _tmp721 = (83427634273.0/105800000000000.0)*_tmp421;
    const double _tmp722 = (83427634273.0/5000000000000.0)*_tmp350;
    const double _tmp723 = wrist_2_dot*(_tmp271 - 84555000000);
    const double _tmp724 = _tmp695*_tmp723;
    const double _tmp725 = _tmp116*((_tmp113*_tmp113) - 1);
    const double _tmp726 = (83427634273.0/2500000000000.0)*_tmp725;
    const double _tmp727 = (83427634273.0/5000000000000.0)*_tmp725;
    const double _tmp728 = _tmp692*left_wheel_dot;
    const double _tmp729 = _tmp693*right_wheel_dot;
    const double _tmp730 = _tmp693*shoulder_pan_dot;
    const double _tmp731 = _tmp710*wrist_2_dot;
    const double _tmp732 = (1.0/23000000000000.0)*_tmp731;
    const double _tmp733 = (83427634273.0/105800000000000.0)*_tmp451;
    /* Outputs */
    double _blk_Mr[64] = {0.0};
    _blk_Mr[0] = _tmp1 + _tmp10 + _tmp13 - _tmp143 - _tmp18 + _tmp20 - _tmp23 + _tmp27 - _tmp30 - _tmp35 - _tmp38 + _tmp5 + _tmp7;
    _blk_Mr[1] = _tmp144;
    _blk_Mr[2] = _tmp183;
    _blk_Mr[3] = _tmp216;
    _blk_Mr[4] = _tmp217;
    _blk_Mr[5] = _tmp218;
    _blk_Mr[6] = _tmp230;
    _blk_Mr[7] = _tmp232;
    _blk_Mr[8] = _tmp144;
    _blk_Mr[9] = -_tmp1 - _tmp10 - _tmp13 - _tmp143 + _tmp18 - _tmp20 + _tmp23 - _tmp27 + _tmp30 + _tmp35 + _tmp38 - _tmp5 - _tmp7;
    _blk_Mr[10] = _tmp233;
    _blk_Mr[11] = _tmp237;
    _blk_Mr[12] = _tmp236;
    _blk_Mr[13] = _tmp235;
    _blk_Mr[14] = _tmp238;
    _blk_Mr[15] = _tmp239;
    _blk_Mr[16] = _tmp183;
    _blk_Mr[17] = _tmp233;
    _blk_Mr[18] = -_tmp100*_tmp254 - _tmp101*_tmp251 - 32181.0/400000.0*_tmp111 - 452817.0/1562500.0*_tmp112 + (83427634273.0/625000000000.0)*_tmp113*_tmp115*_tmp14*_tmp15*_tmp24*_tmp3*_tmp31*_tmp41*_tmp8 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp14*_tmp40*_tmp41*_tmp8 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp14*_tmp41*_tmp44*_tmp8 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp15*_tmp3*_tmp40*_tmp41 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp15*_tmp3*_tmp41*_tmp45 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp24*_tmp31*_tmp41*_tmp44 + (83427634273.0/1250000000000.0)*_tmp113*_tmp115*_tmp24*_tmp31*_tmp41*_tmp45 - _tmp114*_tmp247 - _tmp118*_tmp247 - 83427634273.0/2500000000000.0*_tmp122 - _tmp123*_tmp256 - _tmp126*_tmp256 - 3583449.0/100000000.0*_tmp129 - 3583449.0/100000000.0*_tmp130 - 3583449.0/100000000.0*_tmp131 - 83427634273.0/625000000000.0*_tmp138 + (2970117.0/20000000.0)*_tmp14*_tmp15*_tmp24*_tmp3*_tmp8*m_wrist_3_link + (32181.0/400000.0)*_tmp14*_tmp15*_tmp24*_tmp3*m_wrist_3_link + (83427634273.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp40*_tmp42*_tmp73*_tmp8 + (1165900078963.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp40*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp15*_tmp3*_tmp42*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp42*_tmp44*_tmp73*_tmp8 + (83427634273.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp42*_tmp8 + (1165900078963.0/1250000000000.0)*_tmp14*_tmp24*_tmp31*_tmp44*_tmp8 + (3583449.0/200000000.0)*_tmp14*_tmp24*_tmp31*_tmp8*m_wrist_3_link + (2970117.0/20000000.0)*_tmp14*_tmp31*_tmp44*_tmp8*m_wrist_3_link + (32181.0/400000.0)*_tmp14*_tmp31*_tmp44*m_wrist_3_link + (83427634273.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp42*_tmp45*_tmp73 + (83427634273.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp42 + (1165900078963.0/1250000000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*_tmp45 + (3583449.0/200000000.0)*_tmp15*_tmp24*_tmp3*_tmp31*m_wrist_3_link + (2970117.0/20000000.0)*_tmp15*_tmp3*_tmp31*_tmp45*m_wrist_3_link - _tmp171*_tmp248 + (32181.0/400000.0)*_tmp24*_tmp44*_tmp8*m_wrist_3_link + (2970117.0/40000000.0)*_tmp24*_tmp44*m_wrist_3_link + (2970117.0/40000000.0)*_tmp24*_tmp45*m_wrist_3_link - _tmp240 - _tmp241 - _tmp242 - _tmp243 - _tmp244*_tmp44 - _tmp245*_tmp92 - _tmp245*_tmp95 - _tmp246*_tmp54 - _tmp246*_tmp56 - _tmp248*_tmp46 - _tmp249*_tmp44 - _tmp249*_tmp45 - _tmp250*_tmp40 - _tmp250*_tmp44 - _tmp250*_tmp45 - _tmp253*_tmp96 - _tmp254*_tmp98 - _tmp255*_tmp92 - _tmp255*_tmp95 + (83427634273.0/625000000000.0)*_tmp40*_tmp42*_tmp44*_tmp45 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42*_tmp44*_tmp73 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42*_tmp45*_tmp73 + (83427634273.0/2500000000000.0)*_tmp40*_tmp42 + (3583449.0/100000000.0)*_tmp40*_tmp44*_tmp45*m_wrist_3_link + (1165900078963.0/2500000000000.0)*_tmp40*_tmp44 + (1165900078963.0/2500000000000.0)*_tmp40*_tmp45 + (3583449.0/400000000.0)*_tmp40*m_wrist_3_link - 1165900078963.0/5000000000000.0*_tmp40 + (83427634273.0/2500000000000.0)*_tmp42*_tmp44*_tmp45*_tmp73 + (83427634273.0/2500000000000.0)*_tmp42*_tmp44 + (83427634273.0/2500000000000.0)*_tmp42*_tmp45 + (452817.0/1562500.0)*_tmp44*_tmp45*m_wrist_3_link + (1989566654309.0/1250000000000.0)*_tmp44*_tmp45 - 786533363323.0/312500000000.0*_tmp44 - 1989566654309.0/2500000000000.0*_tmp45 - 452817.0/3125000.0*_tmp54 - 8138161.0/25000000.0*_tmp56 - 26673.0/80000.0*_tmp61 - 51851887.0/40000000.0*_tmp67 - 1165900078963.0/1250000000000.0*_tmp68 + (26673.0/80000.0)*_tmp8*m_wrist_3_link + (51851887.0/40000000.0)*_tmp8 - 26673.0/80000.0*_tmp86 - 2970117.0/20000000.0*_tmp87 - 2970117.0/40000000.0*_tmp89 - 2970117.0/40000000.0*_tmp91 - 1989566654309.0/1250000000000.0*_tmp96 + (69279757.0/200000000.0)*m_wrist_3_link + 1476289985413.0/500000000000.0;
    _blk_Mr[19] = _tmp281;
    _blk_Mr[20] = _tmp283;
    _blk_Mr[21] = _tmp290;
    _blk_Mr[22] = _tmp291;
    _blk_Mr[23] = _tmp292;
    _blk_Mr[24] = _tmp216;
    _blk_Mr[25] = _tmp237;
    _blk_Mr[26] = _tmp281;
    _blk_Mr[27] = -_tmp242 - _tmp243 + _tmp244 + _tmp293 + (26673.0/80000.0)*_tmp53 + (68688737.0/200000000.0)*m_wrist_3_link + 6356027827621.0/2500000000000.0;
    _blk_Mr[28] = _tmp297;
    _blk_Mr[29] = _tmp299;
    _blk_Mr[30] = _tmp300;
    _blk_Mr[31] = _tmp301;
    _blk_Mr[32] = _tmp217;
    _blk_Mr[33] = _tmp236;
    _blk_Mr[34] = _tmp283;
    _blk_Mr[35] = _tmp297;
    _blk_Mr[36] = _tmp296;
    _blk_Mr[37] = _tmp303;
    _blk_Mr[38] = _tmp300;
    _blk_Mr[39] = _tmp301;
    _blk_Mr[40] = _tmp218;
    _blk_Mr[41] = _tmp235;
    _blk_Mr[42] = _tmp290;
    _blk_Mr[43] = _tmp299;
    _blk_Mr[44] = _tmp303;
    _blk_Mr[45] = _tmp302;
    _blk_Mr[46] = _tmp300;
    _blk_Mr[47] = _tmp301;
    _blk_Mr[48] = _tmp230;
    _blk_Mr[49] = _tmp238;
    _blk_Mr[50] = _tmp291;
    _blk_Mr[51] = _tmp300;
    _blk_Mr[52] = _tmp300;
    _blk_Mr[53] = _tmp300;
    _blk_Mr[54] = (83427634273.0/5000000000000.0)*_tmp304 + 1182782365727.0/5000000000000.0;
    _blk_Mr[56] = _tmp232;
    _blk_Mr[57] = _tmp239;
    _blk_Mr[58] = _tmp292;
    _blk_Mr[59] = _tmp301;
    _blk_Mr[60] = _tmp301;
    _blk_Mr[61] = _tmp301;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = _tmp306 + _tmp307*_tmp313 + _tmp313*_tmp314 + _tmp313*_tmp315 + _tmp322*elbow_dot + _tmp322*shoulder_lift_dot + _tmp322*wrist_1_dot - _tmp324*_tmp326 + _tmp337 + _tmp338*_tmp339 - _tmp346*_tmp348 + _tmp346*_tmp349 + _tmp346*_tmp351 + _tmp352*_tmp376 + _tmp375*_tmp379 + _tmp376*_tmp377 + _tmp394*_tmp395 + _tmp394*_tmp397 + _tmp398*_tmp419 + _tmp398*_tmp454 + _tmp420*_tmp422 + _tmp420*_tmp452 + _tmp422*_tmp423 + _tmp423*_tmp452 + _tmp428*(_tmp394 - _tmp424 - _tmp425 + _tmp426) + _tmp570*_tmp572 + _tmp574*_tmp575 + _tmp574*_tmp576 - _tmp611*_tmp613 + _tmp611*_tmp614 + _tmp611*_tmp615 - _tmp630*_tmp631 + _tmp630*_tmp632 + _tmp630*_tmp633;
    _blk_Vr[1] = -_tmp306 + _tmp307*_tmp634 + _tmp314*_tmp634 + _tmp315*_tmp634 + _tmp324*_tmp326 + _tmp337 + _tmp339*_tmp637 + _tmp348*_tmp638 + _tmp349*_tmp639 + _tmp351*_tmp639 + _tmp352*_tmp641 + _tmp377*_tmp641 + _tmp379*_tmp640 + _tmp395*_tmp642 + _tmp397*_tmp642 + _tmp398*_tmp422 + _tmp398*_tmp452 + _tmp419*_tmp420 + _tmp419*_tmp423 + _tmp420*_tmp454 + _tmp423*_tmp454 + _tmp428*(451087500000*_tmp0*_tmp14*_tmp15*m_wrist_3_link + 1753813825000*_tmp0*_tmp14*_tmp15 + 108847500000*_tmp0*_tmp14*_tmp3*_tmp31*m_wrist_3_link + 108847500000*_tmp0*_tmp15*_tmp31*_tmp8*m_wrist_3_link + 108847500000*_tmp0*_tmp24*_tmp3*_tmp8*m_wrist_3_link - _tmp353 - _tmp374 - _tmp380 - _tmp381 - _tmp393 - _tmp424 - _tmp425 - _tmp426) + _tmp572*_tmp644 + _tmp575*_tmp645 + _tmp576*_tmp645 + _tmp613*_tmp650 + _tmp614*_tmp649 + _tmp615*_tmp649 + _tmp631*_tmp653 + _tmp632*_tmp652 + _tmp633*_tmp652 + _tmp636*elbow_dot + _tmp636*shoulder_lift_dot + _tmp636*wrist_1_dot;
    _blk_Vr[2] = -_tmp231*_tmp654 + (1.0/5000000000000.0)*_tmp324*_tmp325 + (3.0/423200000.0)*_tmp336*(_tmp2*(189300*_tmp221*m_wrist_3_link - 850000*_tmp3*m_wrist_3_link - 8706130*_tmp3 - _tmp330*_tmp331 - 3050111*_tmp330) - 2*_tmp344) + (1.0/4232000000.0)*_tmp338*_tmp638 + (1.0/4232000000.0)*_tmp346*_tmp637 + _tmp352*_tmp647*right_wheel_dot + _tmp352*_tmp670*left_wheel_dot + _tmp377*_tmp651*right_wheel_dot + _tmp377*_tmp671*left_wheel_dot + (1.0/20000000000000.0)*_tmp378*_tmp659 + (1.0/5000000000000.0)*_tmp396*_tmp661 + _tmp419*_tmp664 + _tmp419*_tmp665 + _tmp422*_tmp663 + (1.0/5000000000000.0)*_tmp427*(1250*_tmp3*(185555000*m_wrist_3_link + 1599131051) + _tmp661) + _tmp452*_tmp663 + _tmp454*_tmp664 + _tmp454*_tmp665 + _tmp634*_tmp655 + _tmp634*_tmp656 + _tmp634*_tmp657 + _tmp647*_tmp662*shoulder_pan_dot + _tmp651*_tmp669*shoulder_lift_dot + _tmp655*_tmp658 + _tmp655*_tmp660 + _tmp656*_tmp658 + _tmp656*_tmp660 + _tmp657*_tmp658 + _tmp661*_tmp662*shoulder_lift_dot + (1.0/11500000000000.0)*_tmp666*_tmp667 + _tmp668*_tmp669 + (1.0/11500000000000.0)*_tmp668*right_wheel_dot;
    _blk_Vr[3] = -1.0/200000.0*_tmp3*_tmp328*g - _tmp378*_tmp679 - _tmp396*_tmp674 - _tmp628*_tmp683 + _tmp630*_tmp676 + _tmp651*_tmp681 + _tmp653*_tmp677 + _tmp671*_tmp675 + _tmp671*_tmp682 - 17.0/40000000.0*_tmp673*_tmp680 - _tmp684*_tmp685 - _tmp685*_tmp686 + _tmp700;
    _blk_Vr[4] = -_tmp378*_tmp701 + _tmp427*_tmp674 - _tmp607*_tmp683 + _tmp611*_tmp676 + _tmp647*_tmp681 + _tmp650*_tmp677 + _tmp670*_tmp675 + _tmp670*_tmp682 - _tmp684*_tmp702 - _tmp686*_tmp702 + _tmp700;
    _blk_Vr[5] = _tmp396*_tmp701 + _tmp427*_tmp679 + _tmp561*_tmp681 + _tmp569*_tmp683 + _tmp573*_tmp676 + _tmp644*_tmp677 + _tmp666*_tmp675 + _tmp666*_tmp682 + _tmp680*_tmp702 + _tmp699;
    _blk_Vr[6] = -83427634273.0/5000000000000.0*_tmp224*_tmp325 + _tmp338*_tmp721 + _tmp378*_tmp709 + _tmp418*_tmp718 + _tmp418*_tmp719 + _tmp421*_tmp720 + _tmp421*_tmp722 + _tmp427*_tmp709 + _tmp637*_tmp721 + _tmp655*_tmp717 + _tmp656*_tmp717 + _tmp657*_tmp717 - _tmp667*_tmp714 + _tmp680*_tmp707 + _tmp684*_tmp707 + _tmp686*_tmp707 + _tmp703*_tmp704 + _tmp705*shoulder_lift_dot + _tmp705*wrist_1_dot + _tmp706*_tmp708 + _tmp711*_tmp713 - _tmp712*left_wheel_dot + _tmp712*right_wheel_dot - _tmp715*elbow_dot - _tmp715*shoulder_lift_dot + _tmp716*elbow_dot + _tmp716*shoulder_lift_dot + _tmp716*wrist_1_dot;
    _blk_Vr[7] = _tmp307*_tmp728 + _tmp307*_tmp729 + _tmp314*_tmp728 + _tmp314*_tmp729 + _tmp315*_tmp729 + _tmp338*_tmp733 + _tmp378*_tmp727 + _tmp427*_tmp727 + _tmp451*_tmp720 + _tmp451*_tmp722 + _tmp453*_tmp718 + _tmp453*_tmp719 + _tmp637*_tmp733 + _tmp654 + _tmp655*_tmp730 + _tmp656*_tmp730 + _tmp657*_tmp730 + (1.0/46000000000000.0)*_tmp667*_tmp692 + _tmp680*_tmp726 + _tmp684*_tmp726 + _tmp686*_tmp726 + _tmp704*_tmp723 + _tmp708*_tmp725 - _tmp713*_tmp731 + _tmp724*shoulder_lift_dot + _tmp724*wrist_1_dot + _tmp732*left_wheel_dot - _tmp732*right_wheel_dot;
    double _blk_Mu[8];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld] + _blk_Mr[2]*_u[2 * _ld] + _blk_Mr[3]*_u[3 * _ld] + _blk_Mr[4]*_u[4 * _ld] + _blk_Mr[5]*_u[5 * _ld] + _blk_Mr[6]*_u[6 * _ld] + _blk_Mr[7]*_u[7 * _ld];
    _blk_Mu[1] = _blk_Mr[8]*_u[0 * _ld] + _blk_Mr[9]*_u[1 * _ld] + _blk_Mr[10]*_u[2 * _ld] + _blk_Mr[11]*_u[3 * _ld] + _blk_Mr[12]*_u[4 * _ld] + _blk_Mr[13]*_u[5 * _ld] + _blk_Mr[14]*_u[6 * _ld] + _blk_Mr[15]*_u[7 * _ld];
    _blk_Mu[2] = _blk_Mr[16]*_u[0 * _ld] + _blk_Mr[17]*_u[1 * _ld] + _blk_Mr[18]*_u[2 * _ld] + _blk_Mr[19]*_u[3 * _ld] + _blk_Mr[20]*_u[4 * _ld] + _blk_Mr[21]*_u[5 * _ld] + _blk_Mr[22]*_u[6 * _ld] + _blk_Mr[23]*_u[7 * _ld];
    _blk_Mu[3] = _blk_Mr[24]*_u[0 * _ld] + _blk_Mr[25]*_u[1 * _ld] + _blk_Mr[26]*_u[2 * _ld] + _blk_Mr[27]*_u[3 * _ld] + _blk_Mr[28]*_u[4 * _ld] + _blk_Mr[29]*_u[5 * _ld] + _blk_Mr[30]*_u[6 * _ld] + _blk_Mr[31]*_u[7 * _ld];
    _blk_Mu[4] = _blk_Mr[32]*_u[0 * _ld] + _blk_Mr[33]*_u[1 * _ld] + _blk_Mr[34]*_u[2 * _ld] + _blk_Mr[35]*_u[3 * _ld] + _blk_Mr[36]*_u[4 * _ld] + _blk_Mr[37]*_u[5 * _ld] + _blk_Mr[38]*_u[6 * _ld] + _blk_Mr[39]*_u[7 * _ld];
    _blk_Mu[5] = _blk_Mr[40]*_u[0 * _ld] + _blk_Mr[41]*_u[1 * _ld] + _blk_Mr[42]*_u[2 * _ld] + _blk_Mr[43]*_u[3 * _ld] + _blk_Mr[44]*_u[4 * _ld] + _blk_Mr[45]*_u[5 * _ld] + _blk_Mr[46]*_u[6 * _ld] + _blk_Mr[47]*_u[7 * _ld];
    _blk_Mu[6] = _blk_Mr[48]*_u[0 * _ld] + _blk_Mr[49]*_u[1 * _ld] + _blk_Mr[50]*_u[2 * _ld] + _blk_Mr[51]*_u[3 * _ld] + _blk_Mr[52]*_u[4 * _ld] + _blk_Mr[53]*_u[5 * _ld] + _blk_Mr[54]*_u[6 * _ld] + _blk_Mr[55]*_u[7 * _ld];
    _blk_Mu[7] = _blk_Mr[56]*_u[0 * _ld] + _blk_Mr[57]*_u[1 * _ld] + _blk_Mr[58]*_u[2 * _ld] + _blk_Mr[59]*_u[3 * _ld] + _blk_Mr[60]*_u[4 * _ld] + _blk_Mr[61]*_u[5 * _ld] + _blk_Mr[62]*_u[6 * _ld] + _blk_Mr[63]*_u[7 * _ld];
    double _blk_out[8];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    _blk_out[4] = _blk_Mu[4] + _blk_Vr[4];
    _blk_out[5] = _blk_Mu[5] + _blk_Vr[5];
    _blk_out[6] = _blk_Mu[6] + _blk_Vr[6];
    _blk_out[7] = _blk_Mu[7] + _blk_Vr[7];
    /* Total ops: 3052 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    eval_linearizing_torque(q, eta, u, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_linearizing_torque(q + l, eta + l, u + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void mobile_ur5_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 11, in + 19, in + 27, out);
}

void mobile_ur5_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_u[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_u[j * NHGEN_LANES + (ptrdiff_t)l] = u[i * u_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"u", 8, "u1,u2,u3,u4,u5,u6,u7,u8", "commanded speed accelerations eta'"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' + G'", 4, linearizing_torque_args_,
    1, {8, 1}, 8, 3052,
};

const nhgen_kernel_meta *mobile_ur5_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * potential_energy: potential energy U(q) = -sum m g . p
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_potential_energy(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    const double g = _p[1 * _ld];
    /* Intermediate terms (9) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 196125000*m_wrist_3_link;
    const double _tmp7 = nhgen_cos(wrist_1);
    const double _tmp8 = nhgen_sin(wrist_1);
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/500000000.0)*g*(47325000*_tmp0*_tmp2*_tmp7*m_wrist_3_link + 47325000*_tmp0*_tmp4*_tmp8*m_wrist_3_link - 212500000*_tmp0*m_wrist_3_link - 2176532500*_tmp0 + 47325000*_tmp1*_tmp2*_tmp8*m_wrist_3_link - 47325000*_tmp1*_tmp4*_tmp7*m_wrist_3_link - _tmp3*_tmp6 - 762527750*_tmp3 - _tmp5*_tmp6 - 762527750*_tmp5 + 157079500*m_wrist_3_link + 4689878077);
    /* Total ops: 46 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_potential_energy(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_potential_energy(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_potential_energy(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_potential_energy(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_potential_energy(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_potential_energy(q, p, out);
}

void mobile_ur5_potential_energy_packed(const double *restrict in, double *restrict out)
{
    one_potential_energy(in + 0, in + 11, out);
}

void mobile_ur5_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_potential_energy(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta potential_energy_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta potential_energy_meta_ = {
    "potential_energy", "potential energy U(q) = -sum m g . p", 2, potential_energy_args_,
    0, {1, 1}, 1, 46,
};

const nhgen_kernel_meta *mobile_ur5_potential_energy_meta(void)
{
    return &potential_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * gravity: generalized gravity forces G(q) = dU/dq
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    const double g = _p[1 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = elbow + shoulder_lift;
    const double _tmp1 = nhgen_sin(_tmp0 + wrist_1);
    const double _tmp2 = (1.0/2000000.0)*g*(784500*m_wrist_3_link + 3050111)*nhgen_cos(_tmp0);
    const double _tmp3 = (1893.0/20000.0)*_tmp1*g*m_wrist_3_link;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[6] = (1893.0/20000.0)*_tmp1*g*m_wrist_3_link - _tmp2 - 1.0/200000.0*g*(85000*m_wrist_3_link + 870613)*nhgen_cos(shoulder_lift);
    _blk_out[7] = -_tmp2 + _tmp3;
    _blk_out[8] = _tmp3;
    /* Total ops: 26 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
    _out[9 * _ld] = _blk_out[9];
    _out[10 * _ld] = _blk_out[10];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_gravity(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_gravity(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_gravity(q, p, out);
}

void mobile_ur5_gravity_packed(const double *restrict in, double *restrict out)
{
    one_gravity(in + 0, in + 11, out);
}

void mobile_ur5_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[11 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 11; ++j)
                out[(i0 + l) * 11 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta gravity_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta gravity_meta_ = {
    "gravity", "generalized gravity forces G(q) = dU/dq", 2, gravity_args_,
    1, {11, 1}, 11, 26,
};

const nhgen_kernel_meta *mobile_ur5_gravity_meta(void)
{
    return &gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_gravity: reduced gravity forces G' = S^T G
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double m_wrist_3_link = _p[0 * _ld];
    const double g = _p[1 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = elbow + shoulder_lift;
    const double _tmp1 = nhgen_sin(_tmp0 + wrist_1);
    const double _tmp2 = (1.0/2000000.0)*g*(784500*m_wrist_3_link + 3050111)*nhgen_cos(_tmp0);
    const double _tmp3 = (1893.0/20000.0)*_tmp1*g*m_wrist_3_link;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[3] = (1893.0/20000.0)*_tmp1*g*m_wrist_3_link - _tmp2 - 1.0/200000.0*g*(85000*m_wrist_3_link + 870613)*nhgen_cos(shoulder_lift);
    _blk_out[4] = -_tmp2 + _tmp3;
    _blk_out[5] = _tmp3;
    /* Total ops: 26 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_reduced_gravity(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_reduced_gravity(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_gravity(q, p, out);
}

void mobile_ur5_reduced_gravity_packed(const double *restrict in, double *restrict out)
{
    one_reduced_gravity(in + 0, in + 11, out);
}

void mobile_ur5_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_gravity_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_gravity_meta_ = {
    "reduced_gravity", "reduced gravity forces G' = S^T G", 2, reduced_gravity_args_,
    1, {8, 1}, 8, 26,
};

const nhgen_kernel_meta *mobile_ur5_reduced_gravity_meta(void)
{
    return &reduced_gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * observables: the model's observables and points (manifest observables), one flat vector
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_observables(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    (void)_p;
    const double x = _q[0 * _ld];
    const double y = _q[1 * _ld];
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    /* Intermediate terms (34) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = nhgen_sin(shoulder_pan);
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(yaw);
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp5 = _tmp3*_tmp4;
    const double _tmp6 = _tmp1*_tmp3;
    const double _tmp7 = _tmp0*_tmp4 - _tmp6;
    const double _tmp8 = nhgen_cos(shoulder_lift);
    const double _tmp9 = (17.0/40.0)*_tmp8;
    const double _tmp10 = _tmp2 + _tmp5;
    const double _tmp11 = (823.0/10000.0)*nhgen_cos(wrist_2);
    const double _tmp12 = nhgen_sin(elbow);
    const double _tmp13 = nhgen_sin(shoulder_lift);
    const double _tmp14 = _tmp12*_tmp13;
    const double _tmp15 = _tmp14*_tmp7;
    const double _tmp16 = nhgen_cos(elbow);
    const double _tmp17 = _tmp16*_tmp8;
    const double _tmp18 = _tmp17*_tmp7;
    const double _tmp19 = _tmp15 - _tmp18;
    const double _tmp20 = nhgen_sin(wrist_1);
    const double _tmp21 = (1893.0/20000.0)*_tmp20;
    const double _tmp22 = _tmp12*_tmp8;
    const double _tmp23 = _tmp13*_tmp16;
    const double _tmp24 = -_tmp22*_tmp7 - _tmp23*_tmp7;
    const double _tmp25 = nhgen_cos(wrist_1);
    const double _tmp26 = (1893.0/20000.0)*_tmp25;
    const double _tmp27 = (823.0/10000.0)*nhgen_sin(wrist_2);
    const double _tmp28 = _tmp10*_tmp14;
    const double _tmp29 = _tmp10*_tmp17;
    const double _tmp30 = _tmp28 - _tmp29;
    const double _tmp31 = -_tmp10*_tmp22 - _tmp10*_tmp23;
    const double _tmp32 = _tmp22 + _tmp23;
    const double _tmp33 = _tmp14 - _tmp17;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = (3.0/20.0)*_tmp0 - _tmp10*_tmp11 - 1569.0/4000.0*_tmp15 + (1569.0/4000.0)*_tmp18 + _tmp19*_tmp21 - 2183.0/20000.0*_tmp2 + _tmp24*_tmp26 - _tmp27*(_tmp19*_tmp25 - _tmp20*_tmp24) - 2183.0/20000.0*_tmp5 + _tmp7*_tmp9 + x;
    _blk_out[1] = (2183.0/20000.0)*_tmp0*_tmp4 + _tmp10*_tmp9 + _tmp11*_tmp7 + _tmp21*_tmp30 + _tmp26*_tmp31 - _tmp27*(-_tmp20*_tmp31 + _tmp25*_tmp30) - 1569.0/4000.0*_tmp28 + (1569.0/4000.0)*_tmp29 + (3.0/20.0)*_tmp3 - 2183.0/20000.0*_tmp6 + y;
    _blk_out[2] = -17.0/40.0*_tmp13 + (1893.0/20000.0)*_tmp20*_tmp32 - 1569.0/4000.0*_tmp22 - 1569.0/4000.0*_tmp23 + (1893.0/20000.0)*_tmp25*_tmp33 - _tmp27*(-_tmp20*_tmp33 + _tmp25*_tmp32) + 314159.0/1000000.0;
    /* Total ops: 128 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_observables(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_observables(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_observables(q, eta, p, out);
}

void mobile_ur5_observables_packed(const double *restrict in, double *restrict out)
{
    one_observables(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 11; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_observables(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta observables_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta observables_meta_ = {
    "observables", "the model's observables and points (manifest observables), one flat vector", 3, observables_args_,
    1, {3, 1}, 3, 128,
};

const nhgen_kernel_meta *mobile_ur5_observables_meta(void)
{
    return &observables_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[MOBILE_UR5_N_KERNELS] = {
    &mass_matrix_meta_,
    &bias_meta_,
    &input_matrix_meta_,
    &constraint_matrix_meta_,
    &constraint_residual_meta_,
    &null_space_meta_,
    &reduced_mass_matrix_meta_,
    &reduced_bias_meta_,
    &kinetic_energy_meta_,
    &forward_dynamics_meta_,
    &linearizing_torque_meta_,
    &potential_energy_meta_,
    &gravity_meta_,
    &reduced_gravity_meta_,
    &observables_meta_,
};

const nhgen_kernel_meta *mobile_ur5_kernel_meta(size_t i)
{
    return i < MOBILE_UR5_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[MOBILE_UR5_NP] = {
    0.1879, /* m_wrist_3_link [kg] */
    9.81, /* g [m/s^2] */
};

static const nhgen_model_meta model_meta_ = {
    "mobile_ur5", MOBILE_UR5_NQ, MOBILE_UR5_NETA, MOBILE_UR5_NTAU, MOBILE_UR5_NP, MOBILE_UR5_N_KERNELS,
    "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3",
    "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot",
    "tau_left_wheel,tau_right_wheel,tau_shoulder_pan,tau_shoulder_lift,tau_elbow,tau_wrist_1,tau_wrist_2,tau_wrist_3",
    "m_wrist_3_link,g",
    defaults_,
};

const nhgen_model_meta *mobile_ur5_model_meta(void)
{
    return &model_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Fixed-step RK4 of the plant x = [q, eta], x' = forward_dynamics(q, eta, tau, p), with
 * tau held over each step; same operation order as runtime/integrate.py:rk4_step. One
 * definition (the macro rk4) for rk4_one, one state, and rk4_block, an entry-major block of
 * NHGEN_LANES states.
 * ------------------------------------------------------------------------------------- */
static void rk4_one(double *restrict x, const double *restrict tau,
                    const double *restrict p, const double h)
{
    enum { NX = MOBILE_UR5_NX * 1, Q = MOBILE_UR5_NQ * 1 };
    double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
    one_forward_dynamics(x, x + Q, tau, p, k1);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k1[i];
    one_forward_dynamics(xt, xt + Q, tau, p, k2);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k2[i];
    one_forward_dynamics(xt, xt + Q, tau, p, k3);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + h * k3[i];
    one_forward_dynamics(xt, xt + Q, tau, p, k4);
    for (ptrdiff_t i = 0; i < NX; ++i)
        x[i] = x[i] + (h / 6.0) * (((k1[i] + 2.0 * k2[i]) + 2.0 * k3[i]) + k4[i]);
}

static void rk4_block(double *restrict x, const double *restrict tau,
                    const double *restrict p, const double h)
{
    enum { NX = MOBILE_UR5_NX * NHGEN_LANES, Q = MOBILE_UR5_NQ * NHGEN_LANES };
    double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
    block_forward_dynamics(x, x + Q, tau, p, k1);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k1[i];
    block_forward_dynamics(xt, xt + Q, tau, p, k2);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k2[i];
    block_forward_dynamics(xt, xt + Q, tau, p, k3);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + h * k3[i];
    block_forward_dynamics(xt, xt + Q, tau, p, k4);
    for (ptrdiff_t i = 0; i < NX; ++i)
        x[i] = x[i] + (h / 6.0) * (((k1[i] + 2.0 * k2[i]) + 2.0 * k3[i]) + k4[i]);
}

NHGEN_INLINE int all_finite(const double *x, const ptrdiff_t n)
{
    int ok = 1;
    for (ptrdiff_t i = 0; i < n; ++i)
        ok &= (x[i] - x[i] == 0.0);
    return ok;
}

size_t mobile_ur5_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[MOBILE_UR5_NX];
    for (ptrdiff_t j = 0; j < MOBILE_UR5_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < MOBILE_UR5_NETA; ++j)
        x[MOBILE_UR5_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, MOBILE_UR5_NX))
            return k;
        for (ptrdiff_t j = 0; j < MOBILE_UR5_NX; ++j)
            out[(ptrdiff_t)k * MOBILE_UR5_NX + j] = x[j];
    }
    return nsteps;
}

void mobile_ur5_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[MOBILE_UR5_NX * NHGEN_LANES], b_tau[MOBILE_UR5_NTAU * NHGEN_LANES];
    double b_p[MOBILE_UR5_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < MOBILE_UR5_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < MOBILE_UR5_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < MOBILE_UR5_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < MOBILE_UR5_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * MOBILE_UR5_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < MOBILE_UR5_NX; ++j)
                x_final[(i0 + l) * MOBILE_UR5_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}
