// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/mobile_ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:fe568f996166a6dd20d1d9a2dafef2edb8cc49aa9b721e0d16f3501ade8a401e
// content:  sha256:a0313bcacd1231858bafcb49e5cb48e6e4cbc81a69916e107b5213c31e60f981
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
    /* Intermediate terms (232) */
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
    const double _tmp22 = _tmp21*_tmp9;
    const double _tmp23 = _tmp2*_tmp22;
    const double _tmp24 = _tmp11*_tmp21;
    const double _tmp25 = (3050111.0/2000000.0)*_tmp1;
    const double _tmp26 = (1569.0/4000.0)*_tmp3;
    const double _tmp27 = _tmp14*_tmp22;
    const double _tmp28 = _tmp21*m_wrist_3_link;
    const double _tmp29 = _tmp11*_tmp28;
    const double _tmp30 = (1569.0/4000.0)*_tmp1;
    const double _tmp211 = _tmp19*_tmp2;
    const double _tmp32 = _tmp18*_tmp211;
    const double _tmp212 = (1893.0/20000.0)*m_wrist_3_link;
    const double _tmp34 = nhgen_sin(wrist_1);
    const double _tmp35 = _tmp3*_tmp34;
    const double _tmp36 = _tmp212*_tmp35;
    const double _tmp213 = _tmp18*_tmp19;
    const double _tmp38 = _tmp213*_tmp34;
    const double _tmp39 = nhgen_cos(wrist_1);
    const double _tmp214 = (1329671.0/1000000.0)*_tmp2;
    const double _tmp215 = (3050111.0/2000000.0)*_tmp213;
    const double _tmp216 = _tmp39*_tmp9;
    const double _tmp217 = (1569.0/4000.0)*_tmp19 + (1893.0/20000.0)*_tmp216;
    const double _tmp218 = _tmp19*_tmp39;
    const double _tmp219 = _tmp34*_tmp9;
    const double _tmp220 = (1893.0/20000.0)*_tmp218 + (1893.0/20000.0)*_tmp219;
    const double _tmp221 = _tmp18*_tmp217 + _tmp21*_tmp220;
    const double _tmp222 = _tmp2*_tmp3;
    const double _tmp40 = _tmp1*(-_tmp214 + _tmp4*(_tmp212*_tmp38 - _tmp215)) + _tmp10*_tmp8 + _tmp11*_tmp12 + _tmp13*_tmp15 + _tmp16*_tmp17 + _tmp20*_tmp23 + _tmp24*_tmp25 + _tmp26*_tmp27 + _tmp29*_tmp30 + _tmp3*(-3050111.0/2000000.0*_tmp18*_tmp211 + _tmp5) + _tmp32*_tmp36 + _tmp6*_tmp7 - m_wrist_3_link*(_tmp1*((2183.0/20000.0)*_tmp2 + _tmp221*_tmp4) + _tmp221*_tmp222);
    const double _tmp223 = (3.0/20.0)*m_wrist_3_link + 21209.0/10000.0;
    const double _tmp41 = -_tmp1*_tmp223 - _tmp40;
    const double _tmp43 = _tmp19*_tmp4;
    const double _tmp44 = _tmp19*m_wrist_3_link;
    const double _tmp45 = _tmp4*_tmp44;
    const double _tmp224 = _tmp19*_tmp21;
    const double _tmp47 = _tmp224*_tmp4;
    const double _tmp48 = _tmp16*_tmp18;
    const double _tmp49 = _tmp21*_tmp44;
    const double _tmp50 = _tmp4*_tmp49;
    const double _tmp51 = _tmp18*_tmp39;
    const double _tmp52 = _tmp211*_tmp51;
    const double _tmp53 = _tmp1*_tmp52;
    const double _tmp225 = _tmp18*_tmp9;
    const double _tmp55 = _tmp2*_tmp225;
    const double _tmp56 = _tmp1*_tmp34;
    const double _tmp57 = _tmp55*_tmp56;
    const double _tmp58 = _tmp21*_tmp211;
    const double _tmp59 = _tmp56*_tmp58;
    const double _tmp60 = _tmp3*_tmp39;
    const double _tmp61 = _tmp24*_tmp60;
    const double _tmp226 = _tmp48 + _tmp50;
    const double _tmp227 = _tmp11*_tmp18;
    const double _tmp228 = _tmp53 + _tmp57 + _tmp59 + _tmp61;
    const double _tmp229 = _tmp1*_tmp2;
    const double _tmp230 = _tmp224*_tmp34;
    const double _tmp62 = _tmp20*(_tmp227 + _tmp47) + _tmp212*_tmp228 + _tmp226*_tmp26 - _tmp229*((3050111.0/2000000.0)*_tmp224 + (3050111.0/2000000.0)*_tmp225) - m_wrist_3_link*(_tmp229*(_tmp21*_tmp217 + (1569.0/4000.0)*_tmp225) + _tmp3*_tmp4*(_tmp18*_tmp220 + (1893.0/20000.0)*_tmp230));
    const double _tmp231 = (17.0/40.0)*m_wrist_3_link + 870613.0/200000.0;
    const double _tmp63 = _tmp1*_tmp19*_tmp2*_tmp231 - _tmp13*_tmp45 - _tmp43*_tmp8 - _tmp62;
    const double _tmp65 = _tmp212*(_tmp1*_tmp2*_tmp21*_tmp39*_tmp9 - _tmp228 + _tmp3*_tmp4*(_tmp18*(_tmp218 + _tmp219) + _tmp230));
    const double _tmp66 = _tmp213*_tmp4;
    const double _tmp67 = _tmp18*_tmp45;
    const double _tmp68 = _tmp212*_tmp3;
    const double _tmp69 = _tmp224*_tmp39;
    const double _tmp70 = _tmp1*(-_tmp2*(_tmp215 + _tmp221*m_wrist_3_link) + _tmp5 + (2183.0/20000.0)*_tmp7) + _tmp10*_tmp12 + _tmp14*_tmp6 + _tmp15*_tmp17 + _tmp20*_tmp66 + _tmp212*_tmp32*_tmp56 + _tmp23*_tmp25 + _tmp24*_tmp36 + _tmp26*_tmp67 + _tmp27*_tmp30 + _tmp3*(_tmp214 - _tmp4*(_tmp212*_tmp213*_tmp34 + _tmp9*(_tmp21*((1569.0/4000.0)*m_wrist_3_link + 3050111.0/2000000.0) + _tmp231))) + _tmp68*(_tmp11*_tmp51 + _tmp4*_tmp69);
    const double _tmp71 = _tmp223*_tmp3 - _tmp70;
    const double _tmp73 = _tmp14*_tmp19;
    const double _tmp75 = _tmp14*_tmp26;
    const double _tmp76 = _tmp23*_tmp60;
    const double _tmp77 = _tmp1*_tmp39;
    const double _tmp78 = _tmp24*_tmp77;
    const double _tmp233 = _tmp55 + _tmp58;
    const double _tmp234 = _tmp227 + _tmp47;
    const double _tmp235 = _tmp224 + _tmp225;
    const double _tmp236 = _tmp1*_tmp4;
    const double _tmp79 = _tmp20*_tmp233 + _tmp212*(_tmp76 + _tmp78) + _tmp226*_tmp30 + _tmp234*_tmp25 + _tmp235*_tmp75 - m_wrist_3_link*(_tmp18*(_tmp220*_tmp222 + _tmp220*_tmp236) + _tmp230*((1893.0/20000.0)*_tmp222 + (1893.0/20000.0)*_tmp236));
    const double _tmp80 = -_tmp12*_tmp43 - _tmp13*_tmp73 - _tmp17*_tmp45 - _tmp211*_tmp8 - _tmp79;
    const double _tmp82 = _tmp212*(_tmp233*_tmp35 + _tmp234*_tmp56 + _tmp3*_tmp52 + _tmp66*_tmp77 - _tmp76 - _tmp78);
    const double _tmp83 = _tmp34*m_wrist_3_link;
    const double _tmp84 = (5679.0/200000.0)*_tmp83;
    const double _tmp85 = _tmp39*_tmp50;
    const double _tmp86 = _tmp16*_tmp51;
    const double _tmp87 = (_tmp21*_tmp21);
    const double _tmp88 = (_tmp39*_tmp39);
    const double _tmp89 = (_tmp9*_tmp9);
    const double _tmp90 = (108247244469.0/250000000000.0)*_tmp88;
    const double _tmp91 = nhgen_cos(wrist_2);
    const double _tmp92 = (_tmp91*_tmp91);
    const double _tmp93 = (83427634273.0/5000000000000.0)*_tmp92;
    const double _tmp94 = _tmp87*_tmp93;
    const double _tmp95 = _tmp89*_tmp93;
    const double _tmp96 = _tmp88*_tmp93;
    const double _tmp237 = (3583449.0/400000000.0)*m_wrist_3_link;
    const double _tmp98 = (2970117.0/40000000.0)*_tmp83;
    const double _tmp99 = _tmp89*m_wrist_3_link;
    const double _tmp100 = nhgen_cos(wrist_3);
    const double _tmp101 = (_tmp100*_tmp100);
    const double _tmp238 = (83427634273.0/5000000000000.0)*_tmp101;
    const double _tmp103 = _tmp87*_tmp89;
    const double _tmp104 = (83427634273.0/2500000000000.0)*_tmp101;
    const double _tmp105 = _tmp103*_tmp104;
    const double _tmp106 = _tmp104*_tmp88;
    const double _tmp107 = _tmp106*_tmp87;
    const double _tmp108 = _tmp106*_tmp89;
    const double _tmp109 = _tmp19*_tmp225;
    const double _tmp110 = _tmp21*_tmp99;
    const double _tmp111 = (3583449.0/200000000.0)*_tmp88;
    const double _tmp112 = _tmp87*_tmp99;
    const double _tmp113 = (83427634273.0/2500000000000.0)*_tmp92;
    const double _tmp114 = _tmp113*_tmp88;
    const double _tmp115 = _tmp103*_tmp88;
    const double _tmp116 = _tmp224*_tmp225;
    const double _tmp117 = (83427634273.0/1250000000000.0)*_tmp115;
    const double _tmp118 = _tmp117*_tmp92;
    const double _tmp119 = (3583449.0/100000000.0)*_tmp88;
    const double _tmp120 = (2970117.0/20000000.0)*_tmp83;
    const double _tmp121 = _tmp21*_tmp83;
    const double _tmp122 = (32181.0/400000.0)*_tmp121;
    const double _tmp124 = _tmp216*_tmp44;
    const double _tmp125 = (108247244469.0/250000000000.0)*_tmp34;
    const double _tmp126 = _tmp21*_tmp51;
    const double _tmp127 = _tmp19*_tmp216;
    const double _tmp128 = (108247244469.0/125000000000.0)*_tmp34;
    const double _tmp129 = _tmp127*_tmp87;
    const double _tmp130 = _tmp126*_tmp89;
    const double _tmp131 = _tmp116*_tmp88;
    const double _tmp132 = _tmp113*_tmp34;
    const double _tmp133 = nhgen_sin(wrist_3);
    const double _tmp239 = _tmp100*_tmp133;
    const double _tmp135 = _tmp239*_tmp91;
    const double _tmp136 = (83427634273.0/2500000000000.0)*_tmp135;
    const double _tmp137 = _tmp18*_tmp21;
    const double _tmp138 = _tmp19*_tmp9;
    const double _tmp139 = _tmp34*_tmp39;
    const double _tmp140 = _tmp225*_tmp49;
    const double _tmp141 = _tmp121*_tmp51;
    const double _tmp142 = _tmp22*_tmp39;
    const double _tmp143 = _tmp104*_tmp116;
    const double _tmp144 = _tmp104*_tmp34;
    const double _tmp145 = _tmp126*_tmp144;
    const double _tmp146 = _tmp127*_tmp144;
    const double _tmp147 = (83427634273.0/1250000000000.0)*_tmp101;
    const double _tmp148 = _tmp147*_tmp34;
    const double _tmp149 = _tmp129*_tmp148;
    const double _tmp150 = _tmp130*_tmp148;
    const double _tmp151 = _tmp131*_tmp147;
    const double _tmp152 = (83427634273.0/1250000000000.0)*_tmp92;
    const double _tmp153 = _tmp152*_tmp34;
    const double _tmp154 = (83427634273.0/1250000000000.0)*_tmp135;
    const double _tmp155 = _tmp154*_tmp87;
    const double _tmp156 = _tmp154*_tmp89;
    const double _tmp157 = _tmp154*_tmp88;
    const double _tmp158 = (83427634273.0/625000000000.0)*_tmp135;
    const double _tmp159 = _tmp158*_tmp88;
    const double _tmp160 = _tmp101*_tmp93;
    const double _tmp240 = _tmp160 - _tmp93;
    const double _tmp241 = _tmp119 - 32563737.0/100000000.0;
    const double _tmp242 = _tmp113 - _tmp120 + 346152156993.0/500000000000.0;
    const double _tmp243 = _tmp114 + _tmp238 - _tmp90 + _tmp98;
    const double _tmp162 = _tmp101*(_tmp117 + _tmp118 + _tmp94 + _tmp95 + _tmp96) + _tmp103*(-_tmp139*_tmp158 + _tmp242) - _tmp105 - _tmp107 - _tmp108 + _tmp109*((32181.0/400000.0)*_tmp83 - 51851887.0/40000000.0) + (26673.0/80000.0)*_tmp110 - _tmp112*_tmp241 + (108247244469.0/125000000000.0)*_tmp115 - _tmp116*_tmp242 - _tmp118 + (2970117.0/40000000.0)*_tmp124 + _tmp126*(_tmp125 - _tmp132) + _tmp127*(_tmp125 - _tmp132 - 3583449.0/200000000.0*_tmp83) + _tmp129*(-_tmp128 + _tmp153 + (3583449.0/100000000.0)*_tmp83) + _tmp130*(-_tmp128 + _tmp153) + _tmp131*(_tmp152 - 108247244469.0/125000000000.0) - _tmp136*(_tmp137 + _tmp138 + _tmp139) + _tmp137*(_tmp156 + _tmp157) + _tmp138*(_tmp155 + _tmp157) + _tmp139*(_tmp155 + _tmp156) + _tmp140*_tmp241 - 3583449.0/200000000.0*_tmp141 + _tmp143 + _tmp145 + _tmp146 - _tmp149 - _tmp150 - _tmp151 + _tmp158*_tmp225*_tmp34*_tmp69 - _tmp240 - _tmp44*((32181.0/400000.0)*_tmp142 + (26673.0/80000.0)*_tmp225) + _tmp51*(-2970117.0/20000000.0*_tmp110 + (2970117.0/40000000.0)*_tmp28 - 32181.0/400000.0*_tmp99) + _tmp87*(-2970117.0/20000000.0*_tmp124 - _tmp138*_tmp159 + _tmp243 + m_wrist_3_link*(_tmp111 - 32563737.0/200000000.0) - 346152156993.0/1000000000000.0) + _tmp88*(-_tmp237 + _tmp238 + 108247244469.0/500000000000.0) + _tmp89*(-_tmp122 - _tmp137*_tmp159 + (3583449.0/100000000.0)*_tmp141 + (51851887.0/40000000.0)*_tmp21 + _tmp243 + 1374927943917.0/1000000000000.0) + _tmp92*(-_tmp105 - _tmp107 - _tmp108 + _tmp143 + _tmp145 + _tmp146 - _tmp149 - _tmp150 - _tmp151) - _tmp94 - _tmp95 - _tmp96 - _tmp98 + _tmp99*(_tmp111 + 3561263.0/200000000.0);
    const double _tmp163 = (5679.0/400000.0)*_tmp83;
    const double _tmp164 = _tmp162 + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    const double _tmp165 = (2611839.0/4000000.0)*_tmp11 - 6549.0/400000.0*_tmp14 + (51.0/800.0)*_tmp16 + _tmp163*(-_tmp24 + _tmp66) + _tmp164 - 3989013.0/20000000.0*_tmp2 + (9150333.0/40000000.0)*_tmp24 + (4707.0/80000.0)*_tmp29 - 9150333.0/40000000.0*_tmp66 - 4707.0/80000.0*_tmp67 - 5679.0/400000.0*_tmp85 - 5679.0/400000.0*_tmp86;
    const double _tmp166 = (1599131051.0/4000000000.0)*_tmp19 + (37111.0/800000.0)*_tmp44;
    const double _tmp167 = (4707.0/80000.0)*_tmp14;
    const double _tmp168 = (5679.0/400000.0)*_tmp14;
    const double _tmp169 = _tmp213*_tmp39;
    const double _tmp170 = (4132419.0/400000000.0)*_tmp83;
    const double _tmp171 = _tmp170*_tmp224;
    const double _tmp172 = _tmp170*_tmp225;
    const double _tmp173 = (4132419.0/400000000.0)*_tmp44*_tmp51;
    const double _tmp174 = nhgen_sin(wrist_2);
    const double _tmp175 = (83427634273.0/5000000000000.0)*_tmp174;
    const double _tmp176 = _tmp175*_tmp91;
    const double _tmp177 = _tmp176*_tmp38;
    const double _tmp178 = _tmp22*_tmp34;
    const double _tmp179 = _tmp225*_tmp39;
    const double _tmp180 = _tmp174*_tmp238*_tmp91;
    const double _tmp181 = _tmp178*_tmp180;
    const double _tmp182 = _tmp180*_tmp69;
    const double _tmp183 = _tmp179*_tmp180;
    const double _tmp184 = _tmp175*_tmp239;
    const double _tmp185 = _tmp142*_tmp184;
    const double _tmp186 = _tmp184*_tmp34;
    const double _tmp244 = _tmp178 + _tmp179 + _tmp69;
    const double _tmp245 = _tmp171 + _tmp172 + _tmp173 + _tmp177 + _tmp181 + _tmp182 + _tmp183 + _tmp185;
    const double _tmp187 = (4132419.0/400000000.0)*_tmp142*m_wrist_3_link + _tmp169*_tmp184 + _tmp176*_tmp244 + _tmp180*_tmp38 + _tmp186*_tmp235 - _tmp245;
    const double _tmp246 = -_tmp142 + _tmp169;
    const double _tmp188 = _tmp163*_tmp233 + _tmp168*_tmp246 + _tmp187;
    const double _tmp189 = (2763914083.0/40000000000.0)*_tmp224 + _tmp225*((3425127.0/80000000.0)*m_wrist_3_link + 2763914083.0/40000000000.0) + (3425127.0/80000000.0)*_tmp49;
    const double _tmp190 = -_tmp167*_tmp235 + _tmp188 + _tmp189 - 9150333.0/40000000.0*_tmp55 - 9150333.0/40000000.0*_tmp58;
    const double _tmp191 = _tmp166 + _tmp190 - 2611839.0/4000000.0*_tmp211 - 51.0/800.0*_tmp73;
    const double _tmp192 = (1182782365727.0/5000000000000.0)*_tmp39;
    const double _tmp193 = (1182782365727.0/5000000000000.0)*_tmp34;
    const double _tmp194 = _tmp238*_tmp34;
    const double _tmp195 = (83427634273.0/5000000000000.0)*_tmp135;
    const double _tmp196 = _tmp192*(_tmp213 - _tmp22) + _tmp193*_tmp235 + _tmp194*_tmp235 + _tmp195*(_tmp244 - _tmp38) + _tmp238*_tmp246;
    const double _tmp197 = (85682365727.0/5000000000000.0)*_tmp174*(_tmp18*_tmp19*_tmp34 - _tmp244);
    const double _tmp198 = _tmp187 + _tmp189;
    const double _tmp199 = _tmp166 + _tmp198;
    const double _tmp247 = (83427634273.0/5000000000000.0)*_tmp219;
    const double _tmp200 = _tmp174*(_tmp18*(_tmp239*((83427634273.0/5000000000000.0)*_tmp218 + _tmp247) + _tmp91*(_tmp19*_tmp238*_tmp34 + (83427634273.0/5000000000000.0)*_tmp216)) + _tmp21*(_tmp19*((83427634273.0/5000000000000.0)*_tmp239*_tmp34 + (83427634273.0/5000000000000.0)*_tmp39*_tmp91) + _tmp247*_tmp91)) + (4132419.0/400000000.0)*_tmp21*_tmp39*_tmp9*m_wrist_3_link - _tmp245;
    const double _tmp201 = _tmp51*m_wrist_3_link;
    const double _tmp202 = _tmp238 - _tmp240;
    const double _tmp203 = _tmp202 + _tmp98;
    const double _tmp204 = _tmp203 - 32563737.0/200000000.0*m_wrist_3_link - 822909156993.0/1000000000000.0;
    const double _tmp205 = (32181.0/800000.0)*_tmp121 + (32181.0/800000.0)*_tmp201;
    const double _tmp206 = -_tmp204 - _tmp205 + _tmp21*((26673.0/160000.0)*m_wrist_3_link + 51851887.0/80000000.0);
    const double _tmp207 = _tmp202 - _tmp237 + (2970117.0/80000000.0)*_tmp83 - 128083755531.0/500000000000.0;
    const double _tmp208 = -_tmp205 - _tmp207;
    const double _tmp209 = (85682365727.0/5000000000000.0)*_tmp91;
    const double _tmp248 = _tmp84 - 9150333.0/20000000.0;
    /* Outputs */
    double _blk_out[121] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp41;
    _blk_out[5] = -_tmp40;
    _blk_out[6] = _tmp63;
    _blk_out[7] = -_tmp62;
    _blk_out[8] = _tmp65;
    _blk_out[12] = _tmp0;
    _blk_out[13] = _tmp71;
    _blk_out[16] = -_tmp70;
    _blk_out[17] = _tmp80;
    _blk_out[18] = -_tmp79;
    _blk_out[19] = _tmp82;
    _blk_out[22] = _tmp41;
    _blk_out[23] = _tmp71;
    _blk_out[24] = (2611839.0/2000000.0)*_tmp11 - 6549.0/200000.0*_tmp14 + (51.0/400.0)*_tmp16 + _tmp162 - 3989013.0/10000000.0*_tmp2 - _tmp24*_tmp248 + _tmp248*_tmp66 + (4707.0/40000.0)*_tmp29 - 4707.0/40000.0*_tmp67 - 5679.0/200000.0*_tmp85 - 5679.0/200000.0*_tmp86 + (78892963.0/400000000.0)*m_wrist_3_link + 125069409372853.0/50000000000000.0;
    _blk_out[27] = _tmp165;
    _blk_out[28] = _tmp191;
    _blk_out[29] = _tmp190;
    _blk_out[30] = _tmp188;
    _blk_out[31] = _tmp196;
    _blk_out[32] = _tmp197;
    _blk_out[36] = 1.0/200.0;
    _blk_out[48] = 1.0/200.0;
    _blk_out[55] = -_tmp40;
    _blk_out[56] = -_tmp70;
    _blk_out[57] = _tmp165;
    _blk_out[60] = _tmp164;
    _blk_out[61] = _tmp199;
    _blk_out[62] = _tmp198;
    _blk_out[63] = _tmp200;
    _blk_out[64] = _tmp196;
    _blk_out[65] = _tmp197;
    _blk_out[66] = _tmp63;
    _blk_out[67] = _tmp80;
    _blk_out[68] = _tmp191;
    _blk_out[71] = _tmp199;
    _blk_out[72] = -_tmp122 - 32181.0/400000.0*_tmp201 - _tmp203 + _tmp21*((26673.0/80000.0)*m_wrist_3_link + 51851887.0/40000000.0) + (68688737.0/200000000.0)*m_wrist_3_link + 2559096657903.0/1000000000000.0;
    _blk_out[73] = _tmp206;
    _blk_out[74] = _tmp208;
    _blk_out[75] = _tmp184;
    _blk_out[76] = _tmp209;
    _blk_out[77] = -_tmp62;
    _blk_out[78] = -_tmp79;
    _blk_out[79] = _tmp190;
    _blk_out[82] = _tmp198;
    _blk_out[83] = _tmp206;
    _blk_out[84] = -_tmp204;
    _blk_out[85] = -_tmp207;
    _blk_out[86] = _tmp184;
    _blk_out[87] = _tmp209;
    _blk_out[88] = _tmp65;
    _blk_out[89] = _tmp82;
    _blk_out[90] = _tmp188;
    _blk_out[93] = _tmp200;
    _blk_out[94] = _tmp208;
    _blk_out[95] = -_tmp207;
    _blk_out[96] = _tmp237 - _tmp238 + _tmp240 + 128083755531.0/500000000000.0;
    _blk_out[97] = _tmp184;
    _blk_out[98] = _tmp209;
    _blk_out[101] = _tmp196;
    _blk_out[104] = _tmp196;
    _blk_out[105] = _tmp184;
    _blk_out[106] = _tmp184;
    _blk_out[107] = _tmp184;
    _blk_out[108] = _tmp238 + 1182782365727.0/5000000000000.0;
    _blk_out[112] = _tmp197;
    _blk_out[115] = _tmp197;
    _blk_out[116] = _tmp209;
    _blk_out[117] = _tmp209;
    _blk_out[118] = _tmp209;
    _blk_out[120] = 85682365727.0/5000000000000.0;
    /* Total ops: 840 */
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
    2, {11, 11}, 121, 840,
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
    /* Intermediate terms (497) */
    const double _tmp0 = nhgen_sin(wrist_1);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_sin(shoulder_lift);
    const double _tmp440 = _tmp1*_tmp2;
    const double _tmp4 = _tmp0*_tmp440;
    const double _tmp5 = nhgen_sin(yaw);
    const double _tmp6 = nhgen_sin(shoulder_pan);
    const double _tmp441 = _tmp5*_tmp6;
    const double _tmp8 = _tmp4*_tmp441;
    const double _tmp9 = nhgen_cos(wrist_1);
    const double _tmp10 = nhgen_cos(shoulder_lift);
    const double _tmp442 = _tmp1*_tmp10;
    const double _tmp12 = _tmp442*_tmp9;
    const double _tmp13 = nhgen_cos(yaw);
    const double _tmp14 = nhgen_cos(shoulder_pan);
    const double _tmp443 = _tmp13*_tmp14;
    const double _tmp16 = _tmp14*_tmp2;
    const double _tmp17 = nhgen_cos(elbow);
    const double _tmp444 = _tmp17*_tmp9;
    const double _tmp19 = _tmp16*_tmp444;
    const double _tmp445 = _tmp10*_tmp17;
    const double _tmp21 = _tmp0*_tmp445;
    const double _tmp22 = _tmp21*_tmp443;
    const double _tmp23 = _tmp4*_tmp443;
    const double _tmp24 = _tmp5*_tmp9;
    const double _tmp446 = _tmp10*_tmp6;
    const double _tmp26 = _tmp1*_tmp446;
    const double _tmp27 = _tmp2*_tmp444;
    const double _tmp28 = _tmp21*_tmp441;
    const double _tmp447 = _tmp22 - _tmp23 - _tmp28 + _tmp8;
    const double _tmp29 = _tmp12*_tmp443 + _tmp13*_tmp19 - _tmp24*_tmp26 - _tmp27*_tmp441 + _tmp447;
    const double _tmp30 = m_wrist_3_link*wrist_1_dot;
    const double _tmp31 = (1893.0/10000.0)*_tmp30;
    const double _tmp32 = _tmp29*_tmp31;
    const double _tmp33 = (wrist_1_dot*wrist_1_dot);
    const double _tmp34 = _tmp33*m_wrist_3_link;
    const double _tmp35 = (1893.0/20000.0)*_tmp34;
    const double _tmp448 = _tmp13*_tmp6;
    const double _tmp37 = _tmp440*_tmp9;
    const double _tmp38 = _tmp14*_tmp24;
    const double _tmp449 = _tmp0*_tmp1;
    const double _tmp40 = _tmp446*_tmp449;
    const double _tmp41 = _tmp14*_tmp442;
    const double _tmp42 = _tmp2*_tmp6;
    const double _tmp43 = _tmp13*_tmp42;
    const double _tmp44 = _tmp17*_tmp43;
    const double _tmp45 = _tmp0*_tmp44;
    const double _tmp46 = _tmp16*_tmp17;
    const double _tmp47 = _tmp46*_tmp5;
    const double _tmp48 = _tmp0*_tmp47;
    const double _tmp450 = _tmp14*_tmp5;
    const double _tmp451 = _tmp45 + _tmp48;
    const double _tmp49 = _tmp31*(-_tmp0*_tmp41*_tmp5 + _tmp10*_tmp17*_tmp9*(_tmp448 + _tmp450) - _tmp13*_tmp40 - _tmp37*_tmp448 - _tmp38*_tmp440 - _tmp451);
    const double _tmp50 = 3050111*_tmp1;
    const double _tmp51 = _tmp42*_tmp50;
    const double _tmp52 = _tmp13*_tmp50;
    const double _tmp53 = 3050111*_tmp445;
    const double _tmp54 = _tmp53*_tmp6;
    const double _tmp452 = 784500*m_wrist_3_link;
    const double _tmp56 = _tmp441*_tmp452;
    const double _tmp57 = _tmp440*_tmp452;
    const double _tmp58 = _tmp443*_tmp445;
    const double _tmp453 = 189300*m_wrist_3_link;
    const double _tmp60 = _tmp9*m_wrist_3_link;
    const double _tmp61 = _tmp26*_tmp60;
    const double _tmp62 = _tmp10*m_wrist_3_link;
    const double _tmp63 = _tmp1*_tmp62;
    const double _tmp64 = _tmp63*_tmp9;
    const double _tmp65 = _tmp17*_tmp60;
    const double _tmp66 = 189300*_tmp65;
    const double _tmp67 = _tmp42*_tmp5;
    const double _tmp68 = _tmp13*_tmp46;
    const double _tmp69 = 189300*_tmp60;
    const double _tmp454 = -_tmp440 + _tmp445;
    const double _tmp70 = _tmp16*_tmp52 + _tmp443*(-_tmp53 + _tmp57 + 189300*_tmp64) + _tmp447*_tmp453 - _tmp452*_tmp58 + _tmp454*_tmp56 + _tmp5*(-_tmp51 + _tmp54 - 189300*_tmp61) - _tmp66*_tmp67 + _tmp68*_tmp69;
    const double _tmp71 = (1.0/1000000.0)*elbow_dot;
    const double _tmp72 = _tmp71*shoulder_lift_dot;
    const double _tmp73 = _tmp10*_tmp14;
    const double _tmp74 = _tmp5*_tmp50;
    const double _tmp75 = _tmp1*m_wrist_3_link;
    const double _tmp76 = 784500*_tmp75;
    const double _tmp78 = 784500*_tmp63;
    const double _tmp79 = _tmp440*_tmp60;
    const double _tmp80 = 189300*_tmp448;
    const double _tmp81 = 189300*_tmp450;
    const double _tmp82 = _tmp0*_tmp75;
    const double _tmp83 = 189300*_tmp446*_tmp82;
    const double _tmp84 = _tmp449*_tmp62;
    const double _tmp85 = _tmp445*_tmp60;
    const double _tmp455 = _tmp452 + 3050111;
    const double _tmp456 = _tmp79 - _tmp85;
    const double _tmp86 = _tmp13*(_tmp446*_tmp76 - _tmp83) + _tmp44*_tmp455 + _tmp446*_tmp52 + _tmp450*_tmp78 - _tmp451*_tmp453 + _tmp455*_tmp47 - _tmp456*_tmp80 + _tmp73*_tmp74 + _tmp81*(-_tmp456 - _tmp84);
    const double _tmp87 = _tmp71*_tmp86;
    const double _tmp88 = (elbow_dot*elbow_dot);
    const double _tmp89 = (1.0/2000000.0)*_tmp88;
    const double _tmp90 = (1.0/1000000.0)*shoulder_pan_dot;
    const double _tmp91 = 8706130*_tmp5;
    const double _tmp92 = 8706130*_tmp13;
    const double _tmp93 = _tmp16*m_wrist_3_link;
    const double _tmp94 = 850000*_tmp93;
    const double _tmp458 = 850000*m_wrist_3_link;
    const double _tmp95 = shoulder_lift_dot*(_tmp16*_tmp91 + _tmp42*_tmp92 + _tmp43*_tmp458 + _tmp5*_tmp94 + _tmp86);
    const double _tmp96 = (1.0/1000000.0)*yaw_dot;
    const double _tmp97 = 8706130*_tmp446;
    const double _tmp98 = 850000*_tmp62;
    const double _tmp99 = _tmp446*m_wrist_3_link;
    const double _tmp100 = 850000*_tmp99;
    const double _tmp459 = _tmp100 + _tmp97;
    const double _tmp101 = -_tmp443*_tmp98 + _tmp459*_tmp5 + _tmp70 - _tmp73*_tmp92;
    const double _tmp102 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp103 = (1.0/2000000.0)*_tmp102;
    const double _tmp104 = 2659342*_tmp14;
    const double _tmp460 = 218300*m_wrist_3_link;
    const double _tmp106 = _tmp14*_tmp460;
    const double _tmp461 = _tmp104 + _tmp106;
    const double _tmp107 = _tmp101 + _tmp448*(_tmp460 + 2659342) + _tmp461*_tmp5;
    const double _tmp108 = _tmp90*yaw_dot;
    const double _tmp109 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp110 = (1.0/2000000.0)*_tmp109;
    const double _tmp111 = 300000*m_wrist_3_link;
    const double _tmp112 = (yaw_dot*yaw_dot);
    const double _tmp113 = (1.0/2000000.0)*_tmp112;
    const double _tmp114 = _tmp13*_tmp26;
    const double _tmp115 = _tmp21*_tmp448;
    const double _tmp116 = _tmp21*_tmp450;
    const double _tmp117 = _tmp4*_tmp448;
    const double _tmp118 = _tmp4*_tmp450;
    const double _tmp462 = _tmp115 + _tmp116;
    const double _tmp119 = _tmp114*_tmp9 - _tmp117 - _tmp118 + _tmp12*_tmp450 + _tmp19*_tmp5 + _tmp27*_tmp448 + _tmp462;
    const double _tmp120 = _tmp119*_tmp31;
    const double _tmp121 = _tmp0*_tmp17*_tmp67;
    const double _tmp122 = _tmp445*_tmp9;
    const double _tmp463 = _tmp440*_tmp9;
    const double _tmp464 = _tmp17*_tmp2;
    const double _tmp123 = _tmp31*(-_tmp121 - _tmp122*_tmp443 + _tmp13*_tmp14*(_tmp0*(_tmp442 + _tmp464) + _tmp463) - _tmp37*_tmp441 + _tmp5*(-_tmp40 + _tmp444*_tmp446));
    const double _tmp124 = _tmp13*_tmp54;
    const double _tmp125 = _tmp450*_tmp53;
    const double _tmp126 = _tmp445*_tmp452;
    const double _tmp127 = _tmp126*_tmp448;
    const double _tmp128 = _tmp126*_tmp450;
    const double _tmp129 = _tmp117*_tmp453;
    const double _tmp130 = _tmp118*_tmp453;
    const double _tmp131 = -_tmp124 - _tmp125 - _tmp127 - _tmp128 - _tmp129 + _tmp13*_tmp51 - _tmp130 + _tmp16*_tmp74 + 189300*_tmp38*_tmp63 + _tmp43*_tmp66 + _tmp453*_tmp462 + _tmp57*(_tmp448 + _tmp450) + _tmp69*(_tmp114 + _tmp47);
    const double _tmp465 = _tmp452 + 3050111;
    const double _tmp132 = _tmp121*_tmp453 + 189300*_tmp441*_tmp79 + _tmp443*_tmp78 - _tmp443*m_wrist_3_link*(_tmp0*(189300*_tmp442 + 189300*_tmp464) + 189300*_tmp463) + _tmp455*_tmp68 + _tmp5*(-_tmp6*(_tmp10*(_tmp1*_tmp465 + _tmp444*_tmp453) + _tmp464*_tmp465) + _tmp83) + _tmp52*_tmp73 + _tmp58*_tmp69;
    const double _tmp133 = -_tmp132*_tmp71;
    const double _tmp134 = shoulder_lift_dot*(-_tmp13*_tmp94 - _tmp132 - _tmp16*_tmp92 + _tmp2*_tmp5*_tmp6*(_tmp458 + 8706130));
    const double _tmp466 = 3050111*_tmp440;
    const double _tmp467 = 189300*_tmp448 + 189300*_tmp450;
    const double _tmp468 = _tmp10*_tmp467;
    const double _tmp469 = _tmp2*_tmp9;
    const double _tmp135 = _tmp124 + _tmp125 + _tmp127 + _tmp128 + _tmp129 + _tmp13*(_tmp459 - _tmp466*_tmp6) + _tmp130 - _tmp450*_tmp466 + _tmp450*_tmp98 + _tmp73*_tmp91 - m_wrist_3_link*(_tmp1*(_tmp2*(784500*_tmp448 + 784500*_tmp450) + _tmp468*_tmp9) + _tmp17*(_tmp0*_tmp468 + _tmp467*_tmp469));
    const double _tmp136 = _tmp13*_tmp461 + _tmp135 - _tmp441*(_tmp460 + 2659342);
    const double _tmp138 = 1143791625000*_tmp6;
    const double _tmp139 = _tmp6*m_wrist_3_link;
    const double _tmp140 = 294187500000*_tmp139;
    const double _tmp141 = 70987500000*_tmp139;
    const double _tmp142 = 51655237500*m_wrist_3_link;
    const double _tmp143 = nhgen_cos(wrist_2);
    const double _tmp144 = nhgen_sin(wrist_2);
    const double _tmp145 = _tmp143*_tmp144;
    const double _tmp146 = 83427634273*_tmp145;
    const double _tmp147 = _tmp0*_tmp442;
    const double _tmp149 = _tmp0*_tmp464;
    const double _tmp150 = nhgen_cos(wrist_3);
    const double _tmp151 = nhgen_sin(wrist_3);
    const double _tmp470 = _tmp150*_tmp151;
    const double _tmp153 = 83427634273*_tmp470;
    const double _tmp154 = _tmp144*_tmp153;
    const double _tmp155 = (_tmp150*_tmp150);
    const double _tmp156 = _tmp143*_tmp155;
    const double _tmp157 = 83427634273*_tmp156;
    const double _tmp158 = _tmp144*_tmp157;
    const double _tmp471 = _tmp21 - _tmp4;
    const double _tmp472 = _tmp12 + _tmp27;
    const double _tmp473 = _tmp471 + _tmp472;
    const double _tmp474 = -_tmp122 + _tmp147 + _tmp149 + _tmp37;
    const double _tmp159 = -_tmp142*_tmp471 - _tmp146*_tmp474 + _tmp154*_tmp473 + _tmp158*_tmp474 - 51655237500*_tmp2*_tmp65 - 51655237500*_tmp64;
    const double _tmp160 = _tmp141*_tmp471 + _tmp159 + 70987500000*_tmp42*_tmp65 + 70987500000*_tmp61;
    const double _tmp161 = 214070437500*m_wrist_3_link;
    const double _tmp162 = _tmp161*_tmp454 - 345489260375*_tmp440 + 345489260375*_tmp445;
    const double _tmp163 = -_tmp138*_tmp454 - _tmp140*_tmp454 + _tmp160 + _tmp162;
    const double _tmp164 = (1.0/5000000000000.0)*_tmp88;
    const double _tmp165 = 1998913813750*_tmp10 + 231943750000*_tmp62;
    const double _tmp166 = (1.0/5000000000000.0)*_tmp102;
    const double _tmp167 = (1.0/5000000000000.0)*_tmp33;
    const double _tmp476 = 189300*_tmp10;
    const double _tmp168 = _tmp139*(189300*_tmp4 + 784500*_tmp445) + _tmp459 + _tmp461 + _tmp54 - _tmp6*(_tmp466 + m_wrist_3_link*(_tmp1*(784500*_tmp2 + _tmp476*_tmp9) + _tmp17*(_tmp0*_tmp476 + 189300*_tmp469)));
    const double _tmp170 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp171 = _tmp170*shoulder_lift_dot;
    const double _tmp172 = (_tmp10*_tmp10);
    const double _tmp477 = _tmp1*_tmp172;
    const double _tmp174 = _tmp477*m_wrist_3_link;
    const double _tmp175 = _tmp2*_tmp445;
    const double _tmp176 = 201131250000*_tmp0*_tmp174;
    const double _tmp478 = _tmp172*_tmp65;
    const double _tmp177 = 201131250000*_tmp478;
    const double _tmp178 = _tmp175*m_wrist_3_link;
    const double _tmp179 = 201131250000*_tmp2*_tmp21*m_wrist_3_link;
    const double _tmp180 = 201131250000*_tmp37*_tmp62;
    const double _tmp181 = 185632312500*_tmp60;
    const double _tmp479 = _tmp0*_tmp9;
    const double _tmp183 = 1082472444690*_tmp479;
    const double _tmp184 = (_tmp17*_tmp17);
    const double _tmp185 = 2164944889380*_tmp479;
    const double _tmp186 = _tmp184*_tmp185;
    const double _tmp187 = _tmp172*_tmp185;
    const double _tmp480 = _tmp1*_tmp17;
    const double _tmp189 = (_tmp9*_tmp9);
    const double _tmp190 = 2164944889380*_tmp189;
    const double _tmp191 = _tmp190*_tmp480;
    const double _tmp481 = _tmp10*_tmp2;
    const double _tmp193 = _tmp190*_tmp481;
    const double _tmp194 = (_tmp143*_tmp143);
    const double _tmp195 = 83427634273*_tmp194;
    const double _tmp196 = _tmp195*_tmp480;
    const double _tmp197 = _tmp195*_tmp481;
    const double _tmp198 = _tmp195*_tmp479;
    const double _tmp199 = _tmp143*_tmp470;
    const double _tmp200 = 83427634273*_tmp199;
    const double _tmp201 = 44793112500*m_wrist_3_link;
    const double _tmp202 = _tmp201*_tmp479;
    const double _tmp203 = 83427634273*_tmp155;
    const double _tmp204 = _tmp203*_tmp480;
    const double _tmp205 = _tmp203*_tmp481;
    const double _tmp206 = _tmp203*_tmp479;
    const double _tmp207 = _tmp184*_tmp481;
    const double _tmp208 = _tmp172*_tmp480;
    const double _tmp209 = 166855268546*_tmp155;
    const double _tmp210 = _tmp207*_tmp209;
    const double _tmp211 = _tmp184*_tmp479;
    const double _tmp212 = _tmp209*_tmp211;
    const double _tmp213 = _tmp208*_tmp209;
    const double _tmp214 = _tmp172*_tmp479;
    const double _tmp215 = _tmp209*_tmp214;
    const double _tmp216 = _tmp189*_tmp209;
    const double _tmp217 = _tmp216*_tmp480;
    const double _tmp218 = _tmp216*_tmp481;
    const double _tmp219 = _tmp194*_tmp204;
    const double _tmp220 = _tmp194*_tmp205;
    const double _tmp221 = _tmp194*_tmp206;
    const double _tmp222 = 89586225000*m_wrist_3_link;
    const double _tmp223 = _tmp211*_tmp222;
    const double _tmp224 = _tmp214*_tmp222;
    const double _tmp225 = _tmp480*m_wrist_3_link;
    const double _tmp226 = 89586225000*_tmp189;
    const double _tmp227 = _tmp225*_tmp226;
    const double _tmp228 = _tmp2*_tmp62;
    const double _tmp229 = _tmp226*_tmp228;
    const double _tmp230 = 166855268546*_tmp194;
    const double _tmp231 = _tmp207*_tmp230;
    const double _tmp232 = _tmp230*_tmp479;
    const double _tmp233 = _tmp184*_tmp232;
    const double _tmp234 = _tmp143*_tmp184;
    const double _tmp235 = 166855268546*_tmp470;
    const double _tmp236 = _tmp234*_tmp235;
    const double _tmp237 = _tmp208*_tmp230;
    const double _tmp238 = _tmp172*_tmp232;
    const double _tmp239 = _tmp143*_tmp172;
    const double _tmp240 = _tmp235*_tmp239;
    const double _tmp241 = _tmp189*_tmp230;
    const double _tmp242 = _tmp241*_tmp480;
    const double _tmp243 = _tmp241*_tmp481;
    const double _tmp244 = _tmp143*_tmp189;
    const double _tmp245 = _tmp235*_tmp244;
    const double _tmp246 = 371264625000*_tmp0;
    const double _tmp482 = _tmp172*_tmp184;
    const double _tmp248 = _tmp184*_tmp228;
    const double _tmp249 = _tmp208*m_wrist_3_link;
    const double _tmp250 = 4329889778760*_tmp479;
    const double _tmp251 = _tmp250*_tmp482;
    const double _tmp252 = 4329889778760*_tmp189;
    const double _tmp253 = _tmp207*_tmp252;
    const double _tmp254 = _tmp208*_tmp252;
    const double _tmp255 = _tmp479*_tmp482;
    const double _tmp256 = 333710537092*_tmp194;
    const double _tmp257 = _tmp255*_tmp256;
    const double _tmp258 = _tmp172*_tmp470;
    const double _tmp259 = 333710537092*_tmp234;
    const double _tmp260 = _tmp258*_tmp259;
    const double _tmp261 = _tmp189*_tmp256;
    const double _tmp262 = _tmp207*_tmp261;
    const double _tmp263 = _tmp189*_tmp470;
    const double _tmp264 = _tmp259*_tmp263;
    const double _tmp265 = _tmp208*_tmp261;
    const double _tmp266 = 333710537092*_tmp239*_tmp263;
    const double _tmp267 = 179172450000*m_wrist_3_link;
    const double _tmp268 = _tmp255*_tmp267;
    const double _tmp269 = 179172450000*_tmp189;
    const double _tmp270 = _tmp248*_tmp269;
    const double _tmp271 = _tmp249*_tmp269;
    const double _tmp272 = _tmp155*_tmp231;
    const double _tmp273 = _tmp155*_tmp233;
    const double _tmp274 = _tmp155*_tmp237;
    const double _tmp275 = _tmp155*_tmp238;
    const double _tmp276 = _tmp155*_tmp242;
    const double _tmp277 = _tmp155*_tmp243;
    const double _tmp278 = 333710537092*_tmp155;
    const double _tmp279 = _tmp255*_tmp278;
    const double _tmp280 = _tmp189*_tmp278;
    const double _tmp281 = _tmp207*_tmp280;
    const double _tmp282 = _tmp208*_tmp280;
    const double _tmp283 = _tmp440*_tmp445;
    const double _tmp284 = _tmp250*_tmp283;
    const double _tmp285 = _tmp194*_tmp279;
    const double _tmp286 = _tmp194*_tmp281;
    const double _tmp287 = _tmp194*_tmp282;
    const double _tmp288 = 667421074184*_tmp234;
    const double _tmp289 = _tmp189*_tmp258*_tmp288;
    const double _tmp290 = _tmp283*_tmp479;
    const double _tmp291 = _tmp278*_tmp290;
    const double _tmp292 = _tmp267*_tmp290;
    const double _tmp293 = _tmp256*_tmp290;
    const double _tmp294 = 333710537092*_tmp199*_tmp283;
    const double _tmp295 = _tmp470*_tmp479;
    const double _tmp296 = 333710537092*_tmp295;
    const double _tmp483 = _tmp143*_tmp296;
    const double _tmp297 = _tmp480*_tmp483;
    const double _tmp298 = _tmp481*_tmp483;
    const double _tmp299 = _tmp470*_tmp481;
    const double _tmp300 = _tmp288*_tmp299*_tmp479;
    const double _tmp301 = _tmp470*_tmp480;
    const double _tmp302 = 667421074184*_tmp239*_tmp301*_tmp479;
    const double _tmp303 = 667421074184*_tmp244*_tmp283*_tmp470;
    const double _tmp304 = _tmp194*_tmp291;
    const double _tmp484 = 371264625000*_tmp9;
    const double _tmp485 = 742529250000*_tmp481;
    const double _tmp486 = _tmp0*_tmp172;
    const double _tmp305 = _tmp181 + _tmp183 - _tmp186 - _tmp187 - _tmp191 - _tmp193 - _tmp196 - _tmp197 - _tmp198 - _tmp200 - _tmp202 + _tmp204 + _tmp205 + _tmp206 + 3461521569930*_tmp207 + 3461521569930*_tmp208 - _tmp210 - _tmp212 - _tmp213 - _tmp215 - _tmp217 - _tmp218 + _tmp219 + _tmp220 + _tmp221 + _tmp223 + _tmp224 + _tmp227 + _tmp229 + _tmp231 + _tmp233 + _tmp236 + _tmp237 + _tmp238 + _tmp240 + _tmp242 + _tmp243 + _tmp245 + _tmp246*(_tmp225 + _tmp228) + 1628186850000*_tmp248 + 1628186850000*_tmp249 + _tmp251 + _tmp253 + _tmp254 - _tmp257 - _tmp260 - _tmp262 - _tmp264 - _tmp265 - _tmp266 - _tmp268 - _tmp270 - _tmp271 - _tmp272 - _tmp273 - _tmp274 - _tmp275 - _tmp276 - _tmp277 + _tmp279 + _tmp281 + _tmp282 - _tmp284 + _tmp285 + _tmp286 + _tmp287 + _tmp289 - _tmp291 + _tmp292 + _tmp293 + _tmp294 + _tmp297 + _tmp298 - _tmp300 - _tmp302 - _tmp303 - _tmp304 - 1730760784965*_tmp480 + 742529250000*_tmp482*_tmp60 - m_wrist_3_link*(_tmp172*_tmp484 + _tmp184*(_tmp0*_tmp485 + _tmp484) + _tmp480*(_tmp485*_tmp9 + 742529250000*_tmp486 + 814093425000));
    const double _tmp306 = 833531250000*_tmp174 + 3240742937500*_tmp175 - _tmp176 + _tmp177 + 833531250000*_tmp178 - _tmp179 - _tmp180 + _tmp305 + 3240742937500*_tmp477 - _tmp481*(814093425000*m_wrist_3_link + 1730760784965);
    const double _tmp307 = _tmp46*m_wrist_3_link;
    const double _tmp308 = 70987500000*_tmp0*_tmp307;
    const double _tmp309 = 70987500000*_tmp14;
    const double _tmp310 = _tmp309*_tmp84;
    const double _tmp311 = _tmp309*_tmp79;
    const double _tmp312 = _tmp309*_tmp85;
    const double _tmp313 = 294187500000*_tmp14*_tmp63 + 294187500000*_tmp307 - _tmp308 - _tmp310 - _tmp311 + _tmp312 + 1143791625000*_tmp41 + 1143791625000*_tmp46;
    const double _tmp314 = _tmp306 + _tmp313;
    const double _tmp315 = -_tmp170*_tmp314;
    const double _tmp316 = _tmp160*wrist_1_dot;
    const double _tmp487 = 402262500000*_tmp481;
    const double _tmp317 = -3240742937500*_tmp1 + 1667062500000*_tmp174 + 6481485875000*_tmp175 + 1667062500000*_tmp178 + 89031575000*_tmp228 + _tmp305 + 6481485875000*_tmp477 + 402262500000*_tmp478 + 6874639719585*_tmp481 + 201131250000*_tmp82 - m_wrist_3_link*(_tmp1*(402262500000*_tmp486 + _tmp487*_tmp9 + 833531250000) + _tmp17*(_tmp0*_tmp487 + 201131250000*_tmp9));
    const double _tmp318 = 3264798750000*_tmp16 + _tmp313 + _tmp317 + 318750000000*_tmp93;
    const double _tmp319 = (1.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp320 = -_tmp318*_tmp319;
    const double _tmp321 = 185632312500*_tmp0;
    const double _tmp322 = 371264625000*_tmp60;
    const double _tmp488 = _tmp184 - 1;
    const double _tmp323 = _tmp176 - _tmp177 + _tmp179 + _tmp180 + _tmp181*(_tmp172 + _tmp488) - _tmp183 + _tmp186 + _tmp187 + _tmp191 + _tmp193 + _tmp196 + _tmp197 + _tmp198 + _tmp200 + _tmp202 - _tmp204 - _tmp205 - _tmp206 + 2164944889380*_tmp207 + 2164944889380*_tmp208 + _tmp210 + _tmp212 + _tmp213 + _tmp215 + _tmp217 + _tmp218 - _tmp219 - _tmp220 - _tmp221 - _tmp223 - _tmp224 - _tmp225*_tmp321 - _tmp227 + _tmp228*(44793112500 - _tmp321) - _tmp229 - _tmp231 - _tmp233 - _tmp236 - _tmp237 - _tmp238 - _tmp240 - _tmp242 - _tmp243 - _tmp245 + _tmp246*(_tmp248 + _tmp249) - 89586225000*_tmp248 - 89586225000*_tmp249 - _tmp251 - _tmp253 - _tmp254 + _tmp257 + _tmp260 + _tmp262 + _tmp264 + _tmp265 + _tmp266 + _tmp268 + _tmp270 + _tmp271 + _tmp272 + _tmp273 + _tmp274 + _tmp275 + _tmp276 + _tmp277 - _tmp279 - _tmp281 - _tmp282 + _tmp284 - _tmp285 - _tmp286 - _tmp287 - _tmp289 + _tmp291 - _tmp292 - _tmp293 - _tmp294 - _tmp297 - _tmp298 + _tmp300 + _tmp302 + _tmp303 + _tmp304 + _tmp322*(_tmp283 - _tmp482) + _tmp480*(_tmp201 - 1082472444690) - 1082472444690*_tmp481;
    const double _tmp324 = _tmp308 + _tmp310 + _tmp311 - _tmp312 + _tmp323;
    const double _tmp325 = (1.0/2500000000000.0)*wrist_1_dot;
    const double _tmp326 = _tmp324*_tmp325;
    const double _tmp327 = shoulder_pan_dot*yaw_dot;
    const double _tmp328 = _tmp203*_tmp4;
    const double _tmp329 = _tmp203*_tmp21;
    const double _tmp330 = _tmp203*_tmp27;
    const double _tmp331 = _tmp12*_tmp203;
    const double _tmp489 = -_tmp328 + _tmp329 + _tmp330 + _tmp331;
    const double _tmp332 = -_tmp194*_tmp489 + _tmp195*_tmp473;
    const double _tmp333 = wrist_2_dot*(549677365727*_tmp12 + 549677365727*_tmp21 + 549677365727*_tmp27 + _tmp332 - 549677365727*_tmp4 + _tmp489);
    const double _tmp490 = 84555000000*_tmp143;
    const double _tmp335 = _tmp153*_tmp37;
    const double _tmp336 = _tmp147*_tmp153;
    const double _tmp337 = _tmp149*_tmp153;
    const double _tmp338 = _tmp122*_tmp153;
    const double _tmp339 = _tmp157*_tmp4;
    const double _tmp340 = _tmp12*_tmp157;
    const double _tmp341 = _tmp157*_tmp27;
    const double _tmp342 = _tmp157*_tmp21;
    const double _tmp343 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp344 = _tmp343*wrist_3_dot;
    const double _tmp345 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp346 = _tmp184*_tmp470;
    const double _tmp347 = 2*_tmp239;
    const double _tmp348 = 2*_tmp244;
    const double _tmp349 = 2*_tmp156;
    const double _tmp350 = _tmp349*_tmp480;
    const double _tmp351 = 2*_tmp234;
    const double _tmp352 = _tmp349*_tmp481;
    const double _tmp353 = _tmp194*_tmp470;
    const double _tmp354 = _tmp184*_tmp353;
    const double _tmp355 = 2*_tmp283;
    const double _tmp356 = 2*_tmp479;
    const double _tmp357 = 4*_tmp283;
    const double _tmp491 = 4*_tmp172;
    const double _tmp492 = _tmp189*_tmp491;
    const double _tmp359 = _tmp353*_tmp356;
    const double _tmp360 = _tmp155*_tmp239;
    const double _tmp361 = _tmp155*_tmp234;
    const double _tmp362 = 8*_tmp361;
    const double _tmp493 = 4*_tmp189;
    const double _tmp494 = 4*_tmp184;
    const double _tmp495 = _tmp440*_tmp445;
    const double _tmp496 = _tmp189*_tmp494 + 1;
    const double _tmp497 = _tmp479*(4*_tmp482 + 1) + _tmp480*(_tmp492 + 1) + _tmp481*_tmp496;
    const double _tmp498 = _tmp347 + _tmp351;
    const double _tmp499 = _tmp348 + _tmp359;
    const double _tmp500 = _tmp492 + 1;
    const double _tmp501 = 2*_tmp184;
    const double _tmp502 = _tmp172*(2*_tmp189 + 4*_tmp444*_tmp449 + _tmp501) + _tmp189*_tmp501 + _tmp481*(_tmp479*_tmp494 + _tmp480*_tmp493);
    const double _tmp503 = _tmp502 + 1;
    const double _tmp504 = _tmp350 + _tmp352;
    const double _tmp363 = _tmp143*(-_tmp155*(_tmp479*(_tmp491 + _tmp494 + 8*_tmp495) + _tmp480*(_tmp491 + _tmp493) + _tmp481*(_tmp493 + _tmp494)) + _tmp357*_tmp479 - _tmp497) + _tmp214*_tmp362 + _tmp258 + _tmp263 + _tmp346*_tmp500 + _tmp353*(_tmp172 + _tmp189 + _tmp355) + _tmp354*_tmp500 + _tmp355*_tmp470 + _tmp356*(_tmp299 + _tmp301) - _tmp470*(_tmp194*_tmp503 + _tmp502) + _tmp479*(_tmp349 + _tmp498) + _tmp480*(8*_tmp189*_tmp360 + _tmp347 + _tmp499) + _tmp481*(_tmp189*_tmp362 + _tmp351 + _tmp499) + _tmp504;
    const double _tmp364 = -83427634273.0/2500000000000.0*_tmp363;
    const double _tmp365 = wrist_3_dot*yaw_dot;
    const double _tmp366 = 1127365727*_tmp9;
    const double _tmp367 = 1127365727*_tmp0;
    const double _tmp368 = _tmp0*_tmp203;
    const double _tmp505 = _tmp442 + _tmp464;
    const double _tmp369 = _tmp200*_tmp473 + _tmp203*(-_tmp122 + _tmp37) + _tmp368*_tmp505;
    const double _tmp370 = _tmp144*wrist_3_dot;
    const double _tmp371 = _tmp370*(-_tmp366*_tmp454 + _tmp367*_tmp505 + _tmp369);
    const double _tmp372 = _tmp144*shoulder_pan_dot;
    const double _tmp373 = 2*_tmp258;
    const double _tmp374 = 2*_tmp263;
    const double _tmp375 = 2*_tmp346;
    const double _tmp376 = _tmp143*(-_tmp155*_tmp503 - _tmp172*_tmp496 - _tmp189 - _tmp479*(2*_tmp480 + 2*_tmp481) - _tmp488 - 2*_tmp495) + _tmp172*_tmp351 + _tmp189*_tmp498 + _tmp244*(_tmp155 + _tmp357) + _tmp283*_tmp349 + _tmp295*_tmp357 + _tmp360 + _tmp361*_tmp500 - _tmp470*_tmp497 + _tmp479*(4*_tmp234*_tmp481 + 4*_tmp239*_tmp480 + _tmp373 + _tmp375 + _tmp504) + _tmp480*(_tmp373 + _tmp374) + _tmp481*(_tmp374 + _tmp375);
    const double _tmp377 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp378 = -_tmp376*_tmp377;
    const double _tmp379 = _tmp144*yaw_dot;
    const double _tmp380 = (83427634273.0/5000000000000.0)*(wrist_2_dot*wrist_2_dot);
    const double _tmp381 = _tmp380*_tmp470;
    const double _tmp506 = _tmp345 + _tmp365;
    const double _tmp507 = _tmp170 + _tmp319;
    const double _tmp508 = _tmp325 + _tmp507;
    const double _tmp509 = _tmp21 + _tmp472;
    const double _tmp510 = -_tmp335 - _tmp336 - _tmp337 + _tmp338 - _tmp339 + _tmp340 + _tmp341 + _tmp342;
    const double _tmp382 = _tmp144*_tmp381*(_tmp0*_tmp1*_tmp2 - _tmp509) + _tmp333*_tmp508 + _tmp344*(_tmp0*_tmp440*_tmp490 - _tmp490*_tmp509 + _tmp510) + _tmp364*_tmp506 + _tmp371*_tmp508 + _tmp378*(_tmp372 + _tmp379);
    const double _tmp383 = _tmp159 + _tmp162;
    const double _tmp384 = -_tmp170*_tmp306;
    const double _tmp385 = _tmp159*wrist_1_dot;
    const double _tmp386 = -_tmp317*_tmp319;
    const double _tmp387 = _tmp323*_tmp325;
    const double _tmp388 = (1.0/5000000000000.0)*_tmp109;
    const double _tmp389 = (1.0/5000000000000.0)*_tmp112;
    const double _tmp390 = -_tmp449*_tmp453 + _tmp50 + _tmp66 + _tmp76;
    const double _tmp392 = (1.0/2500000000000.0)*_tmp327;
    const double _tmp393 = elbow_dot*shoulder_lift_dot;
    const double _tmp394 = 1700*_tmp444 - 1700*_tmp449 + 1569*_tmp9;
    const double _tmp396 = -1893.0/40000000.0*_tmp30*_tmp394;
    const double _tmp397 = -633105000000*_tmp12 + _tmp200*_tmp474 - 633105000000*_tmp21 - 633105000000*_tmp27 + _tmp332 + 633105000000*_tmp4;
    const double _tmp398 = _tmp343*_tmp397;
    const double _tmp399 = 84555000000*_tmp0;
    const double _tmp400 = 84555000000*_tmp9;
    const double _tmp401 = _tmp369 - _tmp399*_tmp505 + _tmp400*_tmp454;
    const double _tmp402 = (1.0/2500000000000.0)*_tmp144*_tmp401;
    const double _tmp403 = _tmp155 - 1;
    const double _tmp511 = _tmp145*_tmp403;
    const double _tmp404 = -_tmp377*_tmp511;
    const double _tmp405 = _tmp194 - 1;
    const double _tmp406 = _tmp470*wrist_3_dot;
    const double _tmp407 = -83427634273.0/2500000000000.0*_tmp405*_tmp406;
    const double _tmp512 = shoulder_pan_dot + yaw_dot;
    const double _tmp513 = elbow_dot + shoulder_lift_dot;
    const double _tmp514 = _tmp513 + wrist_1_dot;
    const double _tmp408 = _tmp144*_tmp344*(_tmp203 - 84555000000) + _tmp199*_tmp380 + _tmp398*_tmp512 + _tmp402*_tmp506 + _tmp404*_tmp514 + _tmp407*_tmp514;
    const double _tmp409 = (2970117.0/80000000.0)*_tmp60;
    const double _tmp410 = (2970117.0/40000000.0)*_tmp60;
    const double _tmp411 = elbow_dot*wrist_1_dot;
    const double _tmp412 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp414 = _tmp203 + 1127365727;
    const double _tmp415 = _tmp370*_tmp414;
    const double _tmp417 = (83427634273.0/2500000000000.0)*_tmp511;
    const double _tmp418 = (83427634273.0/5000000000000.0)*_tmp88;
    const double _tmp419 = (83427634273.0/5000000000000.0)*_tmp511;
    const double _tmp420 = 1127365727*_tmp143;
    const double _tmp421 = _tmp420*_tmp473 + _tmp510;
    const double _tmp422 = (1.0/2500000000000.0)*_tmp421;
    const double _tmp424 = -_tmp170*_tmp397;
    const double _tmp425 = -_tmp319*_tmp397;
    const double _tmp426 = -_tmp325*_tmp397;
    const double _tmp427 = _tmp144*_tmp376;
    const double _tmp428 = (83427634273.0/2500000000000.0)*_tmp327;
    const double _tmp429 = (83427634273.0/5000000000000.0)*_tmp427;
    const double _tmp430 = _tmp144*_tmp414*wrist_2_dot;
    const double _tmp431 = _tmp405*_tmp470;
    const double _tmp432 = (83427634273.0/2500000000000.0)*_tmp431;
    const double _tmp433 = (83427634273.0/5000000000000.0)*_tmp431;
    const double _tmp435 = -_tmp170*_tmp401;
    const double _tmp436 = -_tmp319*_tmp401;
    const double _tmp437 = -_tmp325*_tmp401;
    const double _tmp438 = -_tmp343*_tmp421;
    const double _tmp439 = (83427634273.0/5000000000000.0)*_tmp363;
    const double _tmp515 = _tmp108 + _tmp110;
    const double _tmp516 = _tmp72 + _tmp89;
    const double _tmp517 = _tmp90 + _tmp96;
    const double _tmp518 = _tmp111 + 4241800;
    const double _tmp519 = _tmp164 + _tmp171;
    const double _tmp520 = _tmp315 + _tmp320 + _tmp326;
    const double _tmp521 = _tmp384 + _tmp386 + _tmp387;
    const double _tmp522 = _tmp388 + _tmp392;
    const double _tmp523 = _tmp411 + _tmp412;
    const double _tmp524 = _tmp102 + _tmp33;
    const double _tmp525 = _tmp109 + _tmp112;
    const double _tmp526 = _tmp393 + _tmp523;
    const double _tmp527 = _tmp424 + _tmp425 + _tmp426;
    const double _tmp528 = _tmp435 + _tmp436 + _tmp437;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[0] = _tmp101*_tmp103 + _tmp107*_tmp515 + _tmp113*(_tmp107 - _tmp13*_tmp518) + _tmp29*_tmp35 + _tmp32*_tmp513 + _tmp49*_tmp512 + _tmp512*_tmp87 + _tmp516*_tmp70 + _tmp517*_tmp95;
    _blk_out[1] = -_tmp103*_tmp135 + _tmp113*(-_tmp136 - _tmp5*_tmp518) + _tmp119*_tmp35 + _tmp120*_tmp513 + _tmp123*_tmp512 + _tmp131*_tmp516 + _tmp133*_tmp512 + _tmp134*_tmp517 - _tmp136*_tmp515;
    _blk_out[2] = _tmp160*_tmp167 + _tmp163*_tmp519 + _tmp166*(_tmp163 + _tmp165 - 3264798750000*_tmp446 - 318750000000*_tmp99) - _tmp168*((3.0/40000000.0)*_tmp109 + (3.0/20000000.0)*_tmp327) + _tmp316*_tmp507 + _tmp382 + _tmp520*shoulder_pan_dot + _tmp520*yaw_dot;
    _blk_out[5] = (3.0/40000000.0)*_tmp112*_tmp168 + _tmp159*_tmp167 + _tmp166*(_tmp165 + _tmp383) + _tmp382 + _tmp383*_tmp519 + _tmp385*_tmp507 + _tmp521*shoulder_pan_dot + _tmp521*yaw_dot;
    _blk_out[6] = _tmp317*_tmp522 + _tmp318*_tmp389 - 1893.0/80000000.0*_tmp34*_tmp394 - _tmp390*((17.0/40000000.0)*_tmp393 + (17.0/80000000.0)*_tmp88) + _tmp396*_tmp513 + _tmp408;
    _blk_out[7] = (17.0/80000000.0)*_tmp102*_tmp390 + _tmp306*_tmp522 + _tmp314*_tmp389 - _tmp33*_tmp409 + _tmp408 - _tmp410*_tmp523;
    _blk_out[8] = (1893.0/80000000.0)*_tmp102*_tmp394*m_wrist_3_link - _tmp323*_tmp522 - _tmp324*_tmp389 + _tmp393*_tmp410 + _tmp408 + _tmp409*_tmp88;
    _blk_out[9] = -_tmp377*_tmp406 + _tmp415*_tmp508 + _tmp417*_tmp526 + _tmp418*_tmp511 + _tmp419*_tmp524 + _tmp422*_tmp506 + _tmp427*_tmp428 + _tmp429*_tmp525 + _tmp527*shoulder_pan_dot + _tmp527*yaw_dot;
    _blk_out[10] = _tmp363*_tmp428 + _tmp372*_tmp528 + _tmp379*_tmp528 + _tmp381 + _tmp418*_tmp431 - _tmp430*_tmp508 + _tmp432*_tmp526 + _tmp433*_tmp524 + _tmp438*_tmp512 + _tmp439*_tmp525;
    /* Total ops: 1415 */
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
    1, {11, 1}, 11, 1415,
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
    /* Intermediate terms (524) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = (346152156993.0/21160000000000.0)*_tmp1;
    const double _tmp3 = nhgen_sin(shoulder_pan);
    const double _tmp4 = (3989013.0/211600000.0)*_tmp3;
    const double _tmp5 = nhgen_cos(wrist_2);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp7 = (83427634273.0/105800000000000.0)*_tmp6;
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = (_tmp8*_tmp8);
    const double _tmp10 = (108247244469.0/10580000000000.0)*_tmp9;
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = (_tmp11*_tmp11);
    const double _tmp13 = (1374927943917.0/21160000000000.0)*_tmp12;
    const double _tmp14 = (108247244469.0/5290000000000.0)*_tmp9;
    const double _tmp15 = _tmp1*_tmp14;
    const double _tmp16 = _tmp12*_tmp14;
    const double _tmp17 = _tmp1*_tmp7;
    const double _tmp18 = _tmp12*_tmp7;
    const double _tmp19 = _tmp7*_tmp9;
    const double _tmp20 = nhgen_cos(wrist_3);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp22 = _tmp21*_tmp7;
    const double _tmp23 = _tmp1*m_wrist_3_link;
    const double _tmp24 = (32563737.0/4232000000.0)*_tmp23;
    const double _tmp25 = _tmp9*m_wrist_3_link;
    const double _tmp26 = (3583449.0/8464000000.0)*_tmp25;
    const double _tmp27 = nhgen_sin(wrist_1);
    const double _tmp28 = _tmp27*m_wrist_3_link;
    const double _tmp29 = (2970117.0/846400000.0)*_tmp28;
    const double _tmp30 = _tmp3*m_wrist_3_link;
    const double _tmp31 = (6549.0/4232000.0)*_tmp30;
    const double _tmp32 = nhgen_cos(shoulder_pan);
    const double _tmp33 = _tmp11*_tmp32;
    const double _tmp34 = (2611839.0/42320000.0)*_tmp33;
    const double _tmp35 = _tmp12*m_wrist_3_link;
    const double _tmp36 = (3561263.0/4232000000.0)*_tmp35;
    const double _tmp37 = _tmp0*_tmp12;
    const double _tmp38 = (51851887.0/846400000.0)*_tmp37;
    const double _tmp39 = (83427634273.0/105800000000000.0)*_tmp21;
    const double _tmp40 = _tmp1*_tmp39;
    const double _tmp41 = _tmp12*_tmp39;
    const double _tmp42 = _tmp39*_tmp9;
    const double _tmp43 = _tmp1*_tmp12;
    const double _tmp44 = (346152156993.0/10580000000000.0)*_tmp43;
    const double _tmp45 = (83427634273.0/52900000000000.0)*_tmp21;
    const double _tmp46 = _tmp43*_tmp45;
    const double _tmp47 = _tmp45*_tmp9;
    const double _tmp48 = _tmp1*_tmp47;
    const double _tmp49 = _tmp12*_tmp47;
    const double _tmp50 = nhgen_sin(shoulder_lift);
    const double _tmp51 = nhgen_sin(elbow);
    const double _tmp517 = _tmp11*_tmp51;
    const double _tmp53 = _tmp50*_tmp517;
    const double _tmp54 = (51851887.0/846400000.0)*_tmp53;
    const double _tmp55 = _tmp32*_tmp50;
    const double _tmp56 = _tmp51*_tmp55;
    const double _tmp57 = (9150333.0/423200000.0)*_tmp56;
    const double _tmp518 = _tmp32*m_wrist_3_link;
    const double _tmp59 = _tmp11*_tmp518;
    const double _tmp60 = (51.0/8464.0)*_tmp59;
    const double _tmp61 = _tmp0*_tmp35;
    const double _tmp62 = (26673.0/1692800.0)*_tmp61;
    const double _tmp63 = _tmp23*_tmp27;
    const double _tmp64 = (2970117.0/846400000.0)*_tmp63;
    const double _tmp65 = _tmp12*_tmp29;
    const double _tmp66 = _tmp23*_tmp9;
    const double _tmp67 = (3583449.0/4232000000.0)*_tmp66;
    const double _tmp68 = _tmp12*_tmp25;
    const double _tmp69 = (3583449.0/4232000000.0)*_tmp68;
    const double _tmp70 = _tmp0*_tmp33;
    const double _tmp71 = (9150333.0/423200000.0)*_tmp70;
    const double _tmp72 = _tmp12*_tmp23;
    const double _tmp73 = (32563737.0/2116000000.0)*_tmp72;
    const double _tmp74 = (83427634273.0/52900000000000.0)*_tmp6;
    const double _tmp75 = _tmp43*_tmp74;
    const double _tmp76 = _tmp74*_tmp9;
    const double _tmp77 = _tmp1*_tmp76;
    const double _tmp78 = _tmp12*_tmp76;
    const double _tmp79 = _tmp17*_tmp21;
    const double _tmp80 = _tmp18*_tmp21;
    const double _tmp81 = _tmp19*_tmp21;
    const double _tmp82 = _tmp43*_tmp9;
    const double _tmp83 = (108247244469.0/2645000000000.0)*_tmp82;
    const double _tmp519 = _tmp0*_tmp50;
    const double _tmp85 = _tmp517*_tmp519;
    const double _tmp86 = (346152156993.0/10580000000000.0)*_tmp85;
    const double _tmp87 = (83427634273.0/26450000000000.0)*_tmp82;
    const double _tmp88 = _tmp6*_tmp87;
    const double _tmp89 = _tmp46*_tmp6;
    const double _tmp90 = _tmp48*_tmp6;
    const double _tmp91 = _tmp49*_tmp6;
    const double _tmp92 = _tmp12*_tmp66;
    const double _tmp93 = (3583449.0/2116000000.0)*_tmp92;
    const double _tmp94 = _tmp12*_tmp63;
    const double _tmp95 = (2970117.0/423200000.0)*_tmp94;
    const double _tmp96 = _tmp28*_tmp37;
    const double _tmp97 = (32181.0/8464000.0)*_tmp96;
    const double _tmp520 = _tmp51*_tmp8;
    const double _tmp99 = _tmp35*_tmp520;
    const double _tmp100 = (32181.0/8464000.0)*_tmp99;
    const double _tmp101 = _tmp50*m_wrist_3_link;
    const double _tmp102 = _tmp101*_tmp517;
    const double _tmp103 = (26673.0/1692800.0)*_tmp102;
    const double _tmp521 = _tmp50*_tmp51;
    const double _tmp105 = (4707.0/846400.0)*_tmp518;
    const double _tmp106 = _tmp105*_tmp521;
    const double _tmp522 = _tmp0*_tmp11;
    const double _tmp108 = _tmp105*_tmp522;
    const double _tmp523 = _tmp0*_tmp520;
    const double _tmp109 = _tmp523*m_wrist_3_link;
    const double _tmp110 = (2970117.0/846400000.0)*_tmp109;
    const double _tmp524 = _tmp11*_tmp8;
    const double _tmp112 = _tmp101*_tmp524;
    const double _tmp113 = (2970117.0/846400000.0)*_tmp112;
    const double _tmp114 = _tmp21*_tmp87;
    const double _tmp115 = (108247244469.0/5290000000000.0)*_tmp27;
    const double _tmp117 = _tmp115*_tmp523;
    const double _tmp118 = _tmp50*_tmp524;
    const double _tmp119 = _tmp115*_tmp118;
    const double _tmp120 = (108247244469.0/2645000000000.0)*_tmp27;
    const double _tmp121 = _tmp1*_tmp118;
    const double _tmp122 = _tmp120*_tmp121;
    const double _tmp123 = _tmp37*_tmp520;
    const double _tmp124 = _tmp120*_tmp123;
    const double _tmp125 = _tmp85*_tmp9;
    const double _tmp126 = (108247244469.0/2645000000000.0)*_tmp125;
    const double _tmp127 = _tmp74*_tmp85;
    const double _tmp128 = _tmp27*_tmp74;
    const double _tmp129 = _tmp128*_tmp523;
    const double _tmp130 = _tmp118*_tmp128;
    const double _tmp131 = nhgen_sin(wrist_3);
    const double _tmp525 = _tmp131*_tmp20;
    const double _tmp133 = _tmp5*_tmp525;
    const double _tmp134 = (83427634273.0/52900000000000.0)*_tmp133;
    const double _tmp135 = _tmp0*_tmp51;
    const double _tmp136 = _tmp134*_tmp135;
    const double _tmp137 = _tmp11*_tmp50;
    const double _tmp138 = _tmp134*_tmp137;
    const double _tmp139 = _tmp27*_tmp8;
    const double _tmp140 = _tmp134*_tmp139;
    const double _tmp141 = _tmp85*m_wrist_3_link;
    const double _tmp142 = (32563737.0/2116000000.0)*_tmp141;
    const double _tmp143 = _tmp0*_tmp28;
    const double _tmp144 = _tmp143*_tmp520;
    const double _tmp145 = (3583449.0/4232000000.0)*_tmp144;
    const double _tmp146 = _tmp118*_tmp28;
    const double _tmp147 = (3583449.0/4232000000.0)*_tmp146;
    const double _tmp148 = _tmp118*_tmp23;
    const double _tmp149 = (2970117.0/423200000.0)*_tmp148;
    const double _tmp150 = _tmp520*_tmp61;
    const double _tmp151 = (2970117.0/423200000.0)*_tmp150;
    const double _tmp152 = _tmp519*_tmp8;
    const double _tmp153 = _tmp11*_tmp152;
    const double _tmp154 = _tmp153*m_wrist_3_link;
    const double _tmp155 = (32181.0/8464000.0)*_tmp154;
    const double _tmp156 = (5679.0/4232000.0)*_tmp28;
    const double _tmp157 = _tmp156*_tmp70;
    const double _tmp158 = (5679.0/4232000.0)*_tmp518;
    const double _tmp159 = _tmp152*_tmp158;
    const double _tmp160 = _tmp517*_tmp8;
    const double _tmp161 = _tmp158*_tmp160;
    const double _tmp162 = _tmp156*_tmp56;
    const double _tmp163 = _tmp28*_tmp53;
    const double _tmp164 = (32181.0/8464000.0)*_tmp163;
    const double _tmp165 = _tmp21*_tmp88;
    const double _tmp166 = _tmp45*_tmp85;
    const double _tmp167 = _tmp27*_tmp45;
    const double _tmp168 = _tmp167*_tmp523;
    const double _tmp169 = _tmp118*_tmp167;
    const double _tmp170 = (83427634273.0/26450000000000.0)*_tmp21;
    const double _tmp171 = _tmp121*_tmp27;
    const double _tmp172 = _tmp170*_tmp171;
    const double _tmp173 = _tmp123*_tmp27;
    const double _tmp174 = _tmp170*_tmp173;
    const double _tmp175 = _tmp125*_tmp170;
    const double _tmp176 = _tmp28*_tmp85;
    const double _tmp177 = (2970117.0/423200000.0)*_tmp176;
    const double _tmp178 = _tmp118*_tmp63;
    const double _tmp179 = (3583449.0/2116000000.0)*_tmp178;
    const double _tmp180 = _tmp520*_tmp96;
    const double _tmp181 = (3583449.0/2116000000.0)*_tmp180;
    const double _tmp182 = _tmp25*_tmp85;
    const double _tmp183 = (3583449.0/2116000000.0)*_tmp182;
    const double _tmp184 = (83427634273.0/26450000000000.0)*_tmp6;
    const double _tmp185 = _tmp171*_tmp184;
    const double _tmp186 = (83427634273.0/26450000000000.0)*_tmp133;
    const double _tmp187 = _tmp1*_tmp186;
    const double _tmp188 = _tmp137*_tmp187;
    const double _tmp189 = _tmp139*_tmp187;
    const double _tmp190 = _tmp173*_tmp184;
    const double _tmp191 = _tmp37*_tmp51;
    const double _tmp192 = _tmp186*_tmp191;
    const double _tmp193 = _tmp12*_tmp139;
    const double _tmp194 = _tmp186*_tmp193;
    const double _tmp195 = _tmp125*_tmp184;
    const double _tmp196 = _tmp186*_tmp9;
    const double _tmp197 = _tmp135*_tmp196;
    const double _tmp198 = _tmp137*_tmp196;
    const double _tmp199 = _tmp166*_tmp6;
    const double _tmp200 = _tmp168*_tmp6;
    const double _tmp201 = _tmp169*_tmp6;
    const double _tmp202 = (83427634273.0/13225000000000.0)*_tmp133;
    const double _tmp203 = _tmp139*_tmp43;
    const double _tmp204 = _tmp202*_tmp203;
    const double _tmp205 = _tmp202*_tmp9;
    const double _tmp206 = _tmp1*_tmp137;
    const double _tmp207 = _tmp205*_tmp206;
    const double _tmp208 = _tmp191*_tmp205;
    const double _tmp209 = _tmp172*_tmp6;
    const double _tmp210 = _tmp174*_tmp6;
    const double _tmp211 = _tmp175*_tmp6;
    const double _tmp212 = _tmp27*_tmp517;
    const double _tmp213 = _tmp152*_tmp212;
    const double _tmp214 = _tmp202*_tmp213;
    const double _tmp215 = _tmp10 - _tmp100 - _tmp103 - _tmp106 + _tmp108 + _tmp110 + _tmp113 + _tmp114 + _tmp117 + _tmp119 - _tmp122 - _tmp124 - _tmp126 - _tmp127 - _tmp129 + _tmp13 - _tmp130 - _tmp136 - _tmp138 - _tmp140 - _tmp142 - _tmp145 - _tmp147 - _tmp149 - _tmp15 - _tmp151 - _tmp155 - _tmp157 - _tmp159 - _tmp16 - _tmp161 + _tmp162 + _tmp164 + _tmp165 + _tmp166 + _tmp168 + _tmp169 - _tmp17 - _tmp172 - _tmp174 - _tmp175 + _tmp177 + _tmp179 - _tmp18 + _tmp181 + _tmp183 + _tmp185 + _tmp188 + _tmp189 - _tmp19 + _tmp190 + _tmp192 + _tmp194 + _tmp195 + _tmp197 + _tmp198 + _tmp199 - _tmp2 + _tmp200 + _tmp201 - _tmp204 - _tmp207 - _tmp208 - _tmp209 - _tmp210 - _tmp211 + _tmp214 - _tmp22 - _tmp24 - _tmp26 - _tmp29 - _tmp31 + _tmp34 + _tmp36 + _tmp38 - _tmp4 + _tmp40 + _tmp41 + _tmp42 + _tmp44 - _tmp46 - _tmp48 - _tmp49 - _tmp54 - _tmp57 + _tmp60 + _tmp62 + _tmp64 + _tmp65 + _tmp67 + _tmp69 + _tmp7 + _tmp71 + _tmp73 + _tmp75 + _tmp77 + _tmp78 + _tmp79 + _tmp80 + _tmp81 + _tmp83 - _tmp86 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp93 - _tmp95 - _tmp97;
    const double _tmp216 = _tmp11*_tmp3;
    const double _tmp217 = _tmp3*_tmp50;
    const double _tmp218 = _tmp217*_tmp51;
    const double _tmp219 = _tmp11*_tmp30;
    const double _tmp220 = _tmp0*_tmp216;
    const double _tmp221 = (1569.0/184000.0)*_tmp30;
    const double _tmp222 = (1893.0/920000.0)*_tmp28;
    const double _tmp223 = (1893.0/920000.0)*_tmp30;
    const double _tmp526 = _tmp222 - 3050111.0/92000000.0;
    const double _tmp527 = _tmp152 + _tmp160;
    const double _tmp528 = _tmp521 - _tmp522;
    const double _tmp224 = (870613.0/9200000.0)*_tmp216 + _tmp218*_tmp526 + (17.0/1840.0)*_tmp219 - _tmp220*_tmp526 - _tmp221*_tmp528 - _tmp223*_tmp527 + (1329671.0/46000000.0)*_tmp32 + (2183.0/920000.0)*_tmp518;
    const double _tmp225 = -_tmp215 - 57732963.0/8464000000.0*m_wrist_3_link - 11847539372853.0/1058000000000000.0;
    const double _tmp226 = (346152156993.0/4600000000000.0)*_tmp1;
    const double _tmp227 = (3989013.0/92000000.0)*_tmp3;
    const double _tmp228 = (69892963.0/1840000000.0)*m_wrist_3_link;
    const double _tmp229 = (83427634273.0/23000000000000.0)*_tmp6;
    const double _tmp230 = (108247244469.0/2300000000000.0)*_tmp9;
    const double _tmp231 = (1374927943917.0/4600000000000.0)*_tmp12;
    const double _tmp232 = (108247244469.0/1150000000000.0)*_tmp9;
    const double _tmp233 = _tmp1*_tmp232;
    const double _tmp234 = _tmp12*_tmp232;
    const double _tmp235 = _tmp1*_tmp229;
    const double _tmp236 = _tmp12*_tmp229;
    const double _tmp237 = _tmp229*_tmp9;
    const double _tmp238 = _tmp21*_tmp229;
    const double _tmp239 = (32563737.0/920000000.0)*_tmp23;
    const double _tmp240 = (3583449.0/1840000000.0)*_tmp25;
    const double _tmp241 = (2970117.0/184000000.0)*_tmp28;
    const double _tmp242 = (6549.0/1840000.0)*_tmp30;
    const double _tmp243 = (2611839.0/18400000.0)*_tmp33;
    const double _tmp244 = (3561263.0/920000000.0)*_tmp35;
    const double _tmp245 = (51851887.0/184000000.0)*_tmp37;
    const double _tmp529 = (83427634273.0/23000000000000.0)*_tmp21;
    const double _tmp247 = _tmp1*_tmp529;
    const double _tmp248 = _tmp12*_tmp529;
    const double _tmp249 = _tmp529*_tmp9;
    const double _tmp250 = (346152156993.0/2300000000000.0)*_tmp43;
    const double _tmp251 = (83427634273.0/11500000000000.0)*_tmp21;
    const double _tmp252 = _tmp251*_tmp43;
    const double _tmp253 = _tmp251*_tmp9;
    const double _tmp254 = _tmp1*_tmp253;
    const double _tmp255 = _tmp12*_tmp253;
    const double _tmp256 = (51851887.0/184000000.0)*_tmp53;
    const double _tmp257 = (9150333.0/184000000.0)*_tmp56;
    const double _tmp258 = (51.0/3680.0)*_tmp59;
    const double _tmp259 = (26673.0/368000.0)*_tmp61;
    const double _tmp260 = (2970117.0/184000000.0)*_tmp63;
    const double _tmp261 = _tmp12*_tmp241;
    const double _tmp262 = (3583449.0/920000000.0)*_tmp66;
    const double _tmp263 = (3583449.0/920000000.0)*_tmp68;
    const double _tmp264 = (9150333.0/184000000.0)*_tmp70;
    const double _tmp265 = (32563737.0/460000000.0)*_tmp72;
    const double _tmp266 = (83427634273.0/11500000000000.0)*_tmp6;
    const double _tmp267 = _tmp266*_tmp43;
    const double _tmp268 = _tmp266*_tmp9;
    const double _tmp269 = _tmp1*_tmp268;
    const double _tmp270 = _tmp12*_tmp268;
    const double _tmp271 = _tmp21*_tmp235;
    const double _tmp272 = _tmp21*_tmp236;
    const double _tmp273 = _tmp21*_tmp237;
    const double _tmp274 = (108247244469.0/575000000000.0)*_tmp82;
    const double _tmp275 = (346152156993.0/2300000000000.0)*_tmp85;
    const double _tmp276 = (83427634273.0/5750000000000.0)*_tmp82;
    const double _tmp277 = _tmp276*_tmp6;
    const double _tmp278 = _tmp21*_tmp267;
    const double _tmp279 = _tmp21*_tmp269;
    const double _tmp280 = _tmp21*_tmp270;
    const double _tmp281 = (3583449.0/460000000.0)*_tmp92;
    const double _tmp282 = (2970117.0/92000000.0)*_tmp94;
    const double _tmp283 = (32181.0/1840000.0)*_tmp96;
    const double _tmp284 = (32181.0/1840000.0)*_tmp99;
    const double _tmp285 = (26673.0/368000.0)*_tmp102;
    const double _tmp286 = (4707.0/368000.0)*_tmp518;
    const double _tmp287 = _tmp286*_tmp521;
    const double _tmp288 = _tmp286*_tmp522;
    const double _tmp289 = (2970117.0/184000000.0)*_tmp109;
    const double _tmp290 = (2970117.0/184000000.0)*_tmp112;
    const double _tmp291 = _tmp21*_tmp276;
    const double _tmp292 = (108247244469.0/1150000000000.0)*_tmp27;
    const double _tmp293 = _tmp292*_tmp523;
    const double _tmp294 = _tmp118*_tmp292;
    const double _tmp295 = (108247244469.0/575000000000.0)*_tmp27;
    const double _tmp296 = _tmp121*_tmp295;
    const double _tmp297 = _tmp123*_tmp295;
    const double _tmp298 = (108247244469.0/575000000000.0)*_tmp125;
    const double _tmp299 = _tmp266*_tmp85;
    const double _tmp300 = _tmp266*_tmp27;
    const double _tmp301 = _tmp300*_tmp523;
    const double _tmp302 = _tmp118*_tmp300;
    const double _tmp303 = (83427634273.0/11500000000000.0)*_tmp133;
    const double _tmp304 = _tmp135*_tmp303;
    const double _tmp305 = _tmp137*_tmp303;
    const double _tmp306 = _tmp139*_tmp303;
    const double _tmp307 = (32563737.0/460000000.0)*_tmp141;
    const double _tmp308 = (3583449.0/920000000.0)*_tmp144;
    const double _tmp309 = (3583449.0/920000000.0)*_tmp146;
    const double _tmp310 = (2970117.0/92000000.0)*_tmp148;
    const double _tmp311 = (2970117.0/92000000.0)*_tmp150;
    const double _tmp312 = (32181.0/1840000.0)*_tmp154;
    const double _tmp313 = (5679.0/1840000.0)*_tmp28;
    const double _tmp314 = _tmp313*_tmp70;
    const double _tmp315 = (5679.0/1840000.0)*_tmp518;
    const double _tmp316 = _tmp152*_tmp315;
    const double _tmp317 = _tmp160*_tmp315;
    const double _tmp318 = _tmp313*_tmp56;
    const double _tmp319 = (32181.0/1840000.0)*_tmp163;
    const double _tmp320 = _tmp291*_tmp6;
    const double _tmp321 = _tmp251*_tmp85;
    const double _tmp322 = _tmp251*_tmp27;
    const double _tmp323 = _tmp322*_tmp523;
    const double _tmp324 = _tmp118*_tmp322;
    const double _tmp325 = (83427634273.0/5750000000000.0)*_tmp21;
    const double _tmp326 = _tmp171*_tmp325;
    const double _tmp327 = _tmp173*_tmp325;
    const double _tmp328 = _tmp125*_tmp325;
    const double _tmp329 = (2970117.0/92000000.0)*_tmp176;
    const double _tmp330 = (3583449.0/460000000.0)*_tmp178;
    const double _tmp331 = (3583449.0/460000000.0)*_tmp180;
    const double _tmp332 = (3583449.0/460000000.0)*_tmp182;
    const double _tmp333 = (83427634273.0/5750000000000.0)*_tmp6;
    const double _tmp334 = _tmp171*_tmp333;
    const double _tmp335 = (83427634273.0/5750000000000.0)*_tmp133;
    const double _tmp336 = _tmp1*_tmp335;
    const double _tmp337 = _tmp137*_tmp336;
    const double _tmp338 = _tmp139*_tmp336;
    const double _tmp339 = _tmp173*_tmp333;
    const double _tmp340 = _tmp191*_tmp335;
    const double _tmp341 = _tmp193*_tmp335;
    const double _tmp342 = _tmp125*_tmp333;
    const double _tmp343 = _tmp335*_tmp9;
    const double _tmp344 = _tmp135*_tmp343;
    const double _tmp345 = _tmp137*_tmp343;
    const double _tmp346 = _tmp21*_tmp299;
    const double _tmp347 = _tmp21*_tmp301;
    const double _tmp348 = _tmp21*_tmp302;
    const double _tmp349 = (83427634273.0/2875000000000.0)*_tmp133;
    const double _tmp350 = _tmp203*_tmp349;
    const double _tmp351 = _tmp349*_tmp9;
    const double _tmp352 = _tmp206*_tmp351;
    const double _tmp353 = _tmp191*_tmp351;
    const double _tmp354 = _tmp21*_tmp334;
    const double _tmp355 = _tmp21*_tmp339;
    const double _tmp356 = _tmp21*_tmp342;
    const double _tmp357 = _tmp213*_tmp349;
    const double _tmp358 = (1893.0/400000.0)*_tmp28;
    const double _tmp530 = (1893.0/400000.0)*_tmp50;
    const double _tmp359 = (870613.0/4000000.0)*_tmp216 + _tmp218*_tmp358 + (17.0/800.0)*_tmp219 + (3050111.0/40000000.0)*_tmp220 - _tmp3*((3050111.0/40000000.0)*_tmp521 + m_wrist_3_link*(_tmp0*((1893.0/400000.0)*_tmp11*_tmp27 + _tmp530*_tmp8) + _tmp51*((1569.0/80000.0)*_tmp50 + (1893.0/400000.0)*_tmp524))) + (1569.0/80000.0)*_tmp30*_tmp522 + (1329671.0/20000000.0)*_tmp32 + (2183.0/400000.0)*_tmp518;
    const double _tmp360 = _tmp226 + _tmp227 - _tmp228 - _tmp229 - _tmp230 - _tmp231 + _tmp233 + _tmp234 + _tmp235 + _tmp236 + _tmp237 + _tmp238 + _tmp239 + _tmp240 + _tmp241 + _tmp242 - _tmp243 - _tmp244 - _tmp245 - _tmp247 - _tmp248 - _tmp249 - _tmp250 + _tmp252 + _tmp254 + _tmp255 + _tmp256 + _tmp257 - _tmp258 - _tmp259 - _tmp260 - _tmp261 - _tmp262 - _tmp263 - _tmp264 - _tmp265 - _tmp267 - _tmp269 - _tmp270 - _tmp271 - _tmp272 - _tmp273 - _tmp274 + _tmp275 + _tmp277 + _tmp278 + _tmp279 + _tmp280 + _tmp281 + _tmp282 + _tmp283 + _tmp284 + _tmp285 + _tmp287 - _tmp288 - _tmp289 - _tmp290 - _tmp291 - _tmp293 - _tmp294 + _tmp296 + _tmp297 + _tmp298 + _tmp299 + _tmp301 + _tmp302 + _tmp304 + _tmp305 + _tmp306 + _tmp307 + _tmp308 + _tmp309 + _tmp310 + _tmp311 + _tmp312 + _tmp314 + _tmp316 + _tmp317 - _tmp318 - _tmp319 - _tmp320 - _tmp321 - _tmp323 - _tmp324 + _tmp326 + _tmp327 + _tmp328 - _tmp329 - _tmp330 - _tmp331 - _tmp332 - _tmp334 - _tmp337 - _tmp338 - _tmp339 - _tmp340 - _tmp341 - _tmp342 - _tmp344 - _tmp345 - _tmp346 - _tmp347 - _tmp348 + _tmp350 + _tmp352 + _tmp353 + _tmp354 + _tmp355 + _tmp356 - _tmp357 - _tmp359 - 4991599270617.0/23000000000000.0;
    const double _tmp361 = (69527437.0/800000000.0)*_tmp50;
    const double _tmp362 = (2611839.0/18400000.0)*_tmp217;
    const double _tmp363 = (37111.0/3680000.0)*_tmp101;
    const double _tmp364 = (51.0/3680.0)*_tmp30*_tmp50;
    const double _tmp365 = _tmp522*_tmp8;
    const double _tmp366 = (1893.0/400000.0)*_tmp518;
    const double _tmp367 = _tmp365*_tmp366;
    const double _tmp368 = _tmp367 - _tmp518*(_tmp27*((1893.0/400000.0)*_tmp517 + (1893.0/400000.0)*_tmp519) + _tmp520*_tmp530);
    const double _tmp369 = (4132419.0/1840000000.0)*_tmp28;
    const double _tmp370 = _tmp369*_tmp519;
    const double _tmp371 = _tmp369*_tmp517;
    const double _tmp372 = _tmp101*_tmp520;
    const double _tmp373 = (4132419.0/1840000000.0)*_tmp372;
    const double _tmp374 = _tmp365*m_wrist_3_link;
    const double _tmp375 = (4132419.0/1840000000.0)*_tmp374;
    const double _tmp376 = _tmp27*_tmp521;
    const double _tmp377 = nhgen_sin(wrist_2);
    const double _tmp378 = (83427634273.0/23000000000000.0)*_tmp377;
    const double _tmp379 = _tmp378*_tmp5;
    const double _tmp380 = _tmp376*_tmp379;
    const double _tmp381 = (5679.0/1840000.0)*_tmp30;
    const double _tmp382 = _tmp365*_tmp381;
    const double _tmp383 = _tmp3*_tmp519;
    const double _tmp384 = _tmp313*_tmp383;
    const double _tmp385 = _tmp216*_tmp51;
    const double _tmp386 = _tmp313*_tmp385;
    const double _tmp387 = _tmp521*_tmp8;
    const double _tmp388 = _tmp381*_tmp387;
    const double _tmp389 = _tmp27*_tmp522;
    const double _tmp390 = _tmp389*_tmp5;
    const double _tmp391 = _tmp378*_tmp390;
    const double _tmp392 = _tmp152*_tmp379;
    const double _tmp393 = _tmp160*_tmp379;
    const double _tmp394 = _tmp377*_tmp529;
    const double _tmp395 = _tmp390*_tmp394;
    const double _tmp396 = _tmp394*_tmp5;
    const double _tmp397 = _tmp152*_tmp396;
    const double _tmp398 = _tmp160*_tmp396;
    const double _tmp399 = _tmp378*_tmp525;
    const double _tmp400 = _tmp365*_tmp399;
    const double _tmp401 = _tmp376*_tmp396;
    const double _tmp402 = _tmp27*_tmp519;
    const double _tmp403 = _tmp399*_tmp402;
    const double _tmp404 = _tmp212*_tmp399;
    const double _tmp405 = _tmp387*_tmp399;
    const double _tmp406 = -_tmp370 - _tmp371 - _tmp373 + _tmp375 - _tmp380 - _tmp382 + _tmp384 + _tmp386 + _tmp388 + _tmp391 + _tmp392 + _tmp393 - _tmp395 - _tmp397 - _tmp398 - _tmp400 + _tmp401 + _tmp403 + _tmp404 + _tmp405;
    const double _tmp407 = _tmp368 + _tmp406;
    const double _tmp408 = _tmp32*_tmp519;
    const double _tmp409 = (3050111.0/40000000.0)*_tmp408;
    const double _tmp410 = _tmp33*_tmp51;
    const double _tmp411 = (3050111.0/40000000.0)*_tmp410;
    const double _tmp412 = (1569.0/80000.0)*_tmp518;
    const double _tmp413 = _tmp412*_tmp519;
    const double _tmp414 = _tmp412*_tmp517;
    const double _tmp532 = _tmp409 + _tmp411 + _tmp413 + _tmp414;
    const double _tmp416 = (2763914083.0/184000000000.0)*_tmp519;
    const double _tmp417 = (2763914083.0/184000000000.0)*_tmp517;
    const double _tmp418 = (9150333.0/184000000.0)*_tmp383;
    const double _tmp419 = (9150333.0/184000000.0)*_tmp385;
    const double _tmp420 = (3425127.0/368000000.0)*m_wrist_3_link;
    const double _tmp421 = _tmp420*_tmp519;
    const double _tmp422 = _tmp420*_tmp517;
    const double _tmp423 = (4707.0/368000.0)*_tmp30;
    const double _tmp424 = _tmp423*_tmp519;
    const double _tmp425 = _tmp423*_tmp517;
    const double _tmp426 = _tmp416 + _tmp417 - _tmp418 - _tmp419 + _tmp421 + _tmp422 - _tmp424 - _tmp425;
    const double _tmp427 = _tmp407 + _tmp426 + _tmp532;
    const double _tmp428 = (17.0/800.0)*_tmp50*_tmp518 + (870613.0/4000000.0)*_tmp55;
    const double _tmp429 = -_tmp361 + _tmp362 - _tmp363 + _tmp364 - _tmp427 - _tmp428;
    const double _tmp432 = (51425320249.0/1000000000000.0)*_tmp27;
    const double _tmp433 = _tmp27*_tmp529;
    const double _tmp434 = (83427634273.0/23000000000000.0)*_tmp133;
    const double _tmp533 = _tmp517 + _tmp519;
    const double _tmp534 = _tmp389 + _tmp527;
    const double _tmp435 = -83427634273.0/23000000000000.0*_tmp27*_tmp5*_tmp521*_tmp525 + _tmp387*_tmp529 + _tmp432*_tmp533 + _tmp433*_tmp533 + _tmp434*_tmp534 + _tmp8*((51425320249.0/1000000000000.0)*_tmp521 - _tmp522*(_tmp529 + 51425320249.0/1000000000000.0));
    const double _tmp535 = -_tmp376 + _tmp534;
    const double _tmp438 = (3725320249.0/1000000000000.0)*_tmp377;
    const double _tmp439 = _tmp438*_tmp535;
    const double _tmp440 = -_tmp226 - _tmp227 + _tmp228 + _tmp229 + _tmp230 + _tmp231 - _tmp233 - _tmp234 - _tmp235 - _tmp236 - _tmp237 - _tmp238 - _tmp239 - _tmp240 - _tmp241 - _tmp242 + _tmp243 + _tmp244 + _tmp245 + _tmp247 + _tmp248 + _tmp249 + _tmp250 - _tmp252 - _tmp254 - _tmp255 - _tmp256 - _tmp257 + _tmp258 + _tmp259 + _tmp260 + _tmp261 + _tmp262 + _tmp263 + _tmp264 + _tmp265 + _tmp267 + _tmp269 + _tmp270 + _tmp271 + _tmp272 + _tmp273 + _tmp274 - _tmp275 - _tmp277 - _tmp278 - _tmp279 - _tmp280 - _tmp281 - _tmp282 - _tmp283 - _tmp284 - _tmp285 - _tmp287 + _tmp288 + _tmp289 + _tmp290 + _tmp291 + _tmp293 + _tmp294 - _tmp296 - _tmp297 - _tmp298 - _tmp299 - _tmp301 - _tmp302 - _tmp304 - _tmp305 - _tmp306 - _tmp307 - _tmp308 - _tmp309 - _tmp310 - _tmp311 - _tmp312 - _tmp314 - _tmp316 - _tmp317 + _tmp318 + _tmp319 + _tmp320 + _tmp321 + _tmp323 + _tmp324 - _tmp326 - _tmp327 - _tmp328 + _tmp329 + _tmp330 + _tmp331 + _tmp332 + _tmp334 + _tmp337 + _tmp338 + _tmp339 + _tmp340 + _tmp341 + _tmp342 + _tmp344 + _tmp345 + _tmp346 + _tmp347 + _tmp348 - _tmp350 - _tmp352 - _tmp353 - _tmp354 - _tmp355 - _tmp356 + _tmp357 - _tmp359 + 4991599270617.0/23000000000000.0;
    const double _tmp441 = _tmp361 - _tmp362 + _tmp363 - _tmp364 - _tmp368 - _tmp370 - _tmp371 - _tmp373 + _tmp375 - _tmp380 - _tmp382 + _tmp384 + _tmp386 + _tmp388 + _tmp391 + _tmp392 + _tmp393 - _tmp395 - _tmp397 - _tmp398 - _tmp400 + _tmp401 + _tmp403 + _tmp404 + _tmp405 + _tmp416 + _tmp417 - _tmp418 - _tmp419 + _tmp421 + _tmp422 - _tmp424 - _tmp425 - _tmp428 - _tmp532;
    const double _tmp442 = _tmp358*(_tmp408 + _tmp410) + _tmp366*_tmp387 - _tmp367 + _tmp406;
    const double _tmp443 = _tmp426 + _tmp442 - _tmp532;
    const double _tmp445 = -_tmp438*_tmp535;
    const double _tmp446 = (108247244469.0/250000000000.0)*_tmp9;
    const double _tmp447 = (83427634273.0/5000000000000.0)*_tmp6;
    const double _tmp448 = _tmp1*_tmp447;
    const double _tmp449 = _tmp12*_tmp447;
    const double _tmp450 = _tmp447*_tmp9;
    const double _tmp536 = (3583449.0/400000000.0)*m_wrist_3_link;
    const double _tmp452 = (2970117.0/40000000.0)*_tmp28;
    const double _tmp537 = (83427634273.0/5000000000000.0)*_tmp21;
    const double _tmp454 = (83427634273.0/2500000000000.0)*_tmp21;
    const double _tmp455 = _tmp43*_tmp454;
    const double _tmp456 = _tmp454*_tmp9;
    const double _tmp457 = _tmp1*_tmp456;
    const double _tmp458 = _tmp12*_tmp456;
    const double _tmp459 = (83427634273.0/2500000000000.0)*_tmp6;
    const double _tmp460 = _tmp459*_tmp9;
    const double _tmp461 = (83427634273.0/1250000000000.0)*_tmp82;
    const double _tmp462 = _tmp461*_tmp6;
    const double _tmp463 = (108247244469.0/250000000000.0)*_tmp27;
    const double _tmp464 = (108247244469.0/125000000000.0)*_tmp27;
    const double _tmp465 = _tmp27*_tmp459;
    const double _tmp466 = (83427634273.0/2500000000000.0)*_tmp133;
    const double _tmp467 = (32181.0/400000.0)*m_wrist_3_link;
    const double _tmp468 = _tmp454*_tmp85;
    const double _tmp469 = _tmp27*_tmp454;
    const double _tmp470 = _tmp469*_tmp523;
    const double _tmp471 = _tmp118*_tmp469;
    const double _tmp472 = (83427634273.0/1250000000000.0)*_tmp21;
    const double _tmp473 = _tmp171*_tmp472;
    const double _tmp474 = _tmp173*_tmp472;
    const double _tmp475 = _tmp125*_tmp472;
    const double _tmp476 = (83427634273.0/1250000000000.0)*_tmp6;
    const double _tmp477 = (83427634273.0/1250000000000.0)*_tmp133;
    const double _tmp478 = _tmp1*_tmp477;
    const double _tmp479 = _tmp477*_tmp9;
    const double _tmp480 = (83427634273.0/625000000000.0)*_tmp133;
    const double _tmp481 = _tmp480*_tmp9;
    const double _tmp482 = _tmp21*_tmp447;
    const double _tmp483 = _tmp447 - _tmp482;
    const double _tmp484 = (3425127.0/80000000.0)*m_wrist_3_link;
    const double _tmp485 = (4132419.0/400000000.0)*_tmp372;
    const double _tmp486 = (4132419.0/400000000.0)*_tmp28;
    const double _tmp487 = _tmp486*_tmp517;
    const double _tmp488 = _tmp486*_tmp519;
    const double _tmp489 = (83427634273.0/5000000000000.0)*_tmp377;
    const double _tmp490 = _tmp489*_tmp5;
    const double _tmp491 = _tmp376*_tmp490;
    const double _tmp492 = _tmp489*_tmp525;
    const double _tmp493 = _tmp365*_tmp492;
    const double _tmp494 = _tmp377*_tmp537;
    const double _tmp495 = _tmp494*_tmp5;
    const double _tmp496 = _tmp160*_tmp495;
    const double _tmp497 = _tmp152*_tmp495;
    const double _tmp498 = _tmp390*_tmp494;
    const double _tmp499 = (4132419.0/400000000.0)*_tmp374 + _tmp376*_tmp495 + _tmp390*_tmp489 + _tmp484*_tmp533 - _tmp485 - _tmp487 - _tmp488 + _tmp490*_tmp527 - _tmp491 + _tmp492*(_tmp212 + _tmp387 + _tmp402) - _tmp493 - _tmp496 - _tmp497 - _tmp498 + (2763914083.0/40000000000.0)*_tmp517 + (2763914083.0/40000000000.0)*_tmp519;
    const double _tmp500 = (37111.0/800000.0)*_tmp101 + _tmp499 + (1599131051.0/4000000000.0)*_tmp50;
    const double _tmp538 = (83427634273.0/5000000000000.0)*_tmp525;
    const double _tmp539 = (83427634273.0/5000000000000.0)*_tmp11;
    const double _tmp501 = (4132419.0/400000000.0)*_tmp0*_tmp11*_tmp8*m_wrist_3_link + _tmp377*(_tmp27*(_tmp0*(_tmp5*_tmp539 + _tmp50*_tmp538) + _tmp51*(_tmp5*_tmp50*_tmp537 + _tmp525*_tmp539)) + _tmp8*(_tmp5*((83427634273.0/5000000000000.0)*_tmp517 + (83427634273.0/5000000000000.0)*_tmp519) + _tmp521*_tmp538)) - _tmp485 - _tmp487 - _tmp488 - _tmp491 - _tmp493 - _tmp496 - _tmp497 - _tmp498;
    const double _tmp502 = (1182782365727.0/5000000000000.0)*_tmp8;
    const double _tmp503 = (1182782365727.0/5000000000000.0)*_tmp27;
    const double _tmp504 = _tmp27*_tmp537;
    const double _tmp505 = (83427634273.0/5000000000000.0)*_tmp133;
    const double _tmp506 = _tmp502*_tmp528 + _tmp503*_tmp533 + _tmp504*_tmp533 + _tmp505*_tmp535 + _tmp537*(-_tmp365 + _tmp387);
    const double _tmp507 = -85682365727.0/5000000000000.0*_tmp377*_tmp535;
    const double _tmp508 = _tmp483 + _tmp537;
    const double _tmp509 = _tmp452 + _tmp508;
    const double _tmp541 = (32563737.0/200000000.0)*m_wrist_3_link;
    const double _tmp510 = _tmp509 - _tmp541 - 822909156993.0/1000000000000.0;
    const double _tmp511 = (32181.0/800000.0)*_tmp143 + (32181.0/800000.0)*_tmp520*m_wrist_3_link;
    const double _tmp512 = _tmp0*((26673.0/160000.0)*m_wrist_3_link + 51851887.0/80000000.0) - _tmp510 - _tmp511;
    const double _tmp513 = (2970117.0/80000000.0)*_tmp28 + _tmp508 - _tmp536 - 128083755531.0/500000000000.0;
    const double _tmp514 = -_tmp511 - _tmp513;
    const double _tmp515 = (85682365727.0/5000000000000.0)*_tmp5;
    const double _tmp542 = (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    const double _tmp543 = _tmp459 + 346152156993.0/500000000000.0;
    const double _tmp544 = _tmp463 - _tmp465;
    /* Outputs */
    double _blk_out[64] = {0.0};
    _blk_out[0] = _tmp215 + _tmp224 + _tmp542;
    _blk_out[1] = _tmp225;
    _blk_out[2] = _tmp360;
    _blk_out[3] = _tmp429;
    _blk_out[4] = -_tmp427;
    _blk_out[5] = -_tmp407;
    _blk_out[6] = -_tmp435;
    _blk_out[7] = _tmp439;
    _blk_out[8] = _tmp225;
    _blk_out[9] = _tmp10 - _tmp100 - _tmp103 - _tmp106 + _tmp108 + _tmp110 + _tmp113 + _tmp114 + _tmp117 + _tmp119 - _tmp122 - _tmp124 - _tmp126 - _tmp127 - _tmp129 + _tmp13 - _tmp130 - _tmp136 - _tmp138 - _tmp140 - _tmp142 - _tmp145 - _tmp147 - _tmp149 - _tmp15 - _tmp151 - _tmp155 - _tmp157 - _tmp159 - _tmp16 - _tmp161 + _tmp162 + _tmp164 + _tmp165 + _tmp166 + _tmp168 + _tmp169 - _tmp17 - _tmp172 - _tmp174 - _tmp175 + _tmp177 + _tmp179 - _tmp18 + _tmp181 + _tmp183 + _tmp185 + _tmp188 + _tmp189 - _tmp19 + _tmp190 + _tmp192 + _tmp194 + _tmp195 + _tmp197 + _tmp198 + _tmp199 - _tmp2 + _tmp200 + _tmp201 - _tmp204 - _tmp207 - _tmp208 - _tmp209 - _tmp210 - _tmp211 + _tmp214 - _tmp22 - _tmp224 - _tmp24 - _tmp26 - _tmp29 - _tmp31 + _tmp34 + _tmp36 + _tmp38 - _tmp4 + _tmp40 + _tmp41 + _tmp42 + _tmp44 - _tmp46 - _tmp48 - _tmp49 - _tmp54 + _tmp542 - _tmp57 + _tmp60 + _tmp62 + _tmp64 + _tmp65 + _tmp67 + _tmp69 + _tmp7 + _tmp71 + _tmp73 + _tmp75 + _tmp77 + _tmp78 + _tmp79 + _tmp80 + _tmp81 + _tmp83 - _tmp86 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp93 - _tmp95 - _tmp97;
    _blk_out[10] = _tmp440;
    _blk_out[11] = _tmp441;
    _blk_out[12] = _tmp443;
    _blk_out[13] = _tmp442;
    _blk_out[14] = _tmp435;
    _blk_out[15] = _tmp445;
    _blk_out[16] = _tmp360;
    _blk_out[17] = _tmp440;
    _blk_out[18] = _tmp1*(-_tmp446 + _tmp460 + _tmp537 - _tmp541 - 346152156993.0/1000000000000.0) - 26673.0/80000.0*_tmp102 + (2970117.0/40000000.0)*_tmp109 + (2970117.0/40000000.0)*_tmp112 + _tmp118*_tmp544 + _tmp12*((51851887.0/40000000.0)*_tmp0 - _tmp446 + _tmp452 + _tmp460 + _tmp537 + 1374927943917.0/1000000000000.0) - 108247244469.0/125000000000.0*_tmp125 + _tmp135*(-_tmp466 + _tmp479) + _tmp137*(-_tmp466 + _tmp478 + _tmp479) + _tmp139*(-_tmp466 + _tmp478) - 32563737.0/100000000.0*_tmp141 - 3583449.0/200000000.0*_tmp144 - 3583449.0/200000000.0*_tmp146 - 2970117.0/20000000.0*_tmp148 - 2970117.0/20000000.0*_tmp150 - _tmp153*_tmp467 + (32181.0/400000.0)*_tmp163 + (2970117.0/20000000.0)*_tmp176 + (3583449.0/100000000.0)*_tmp178 + (3583449.0/100000000.0)*_tmp180 + (3583449.0/100000000.0)*_tmp182 + _tmp191*(_tmp477 - _tmp481) + _tmp193*_tmp477 - _tmp206*_tmp481 + _tmp21*(_tmp448 + _tmp449 + _tmp450 + _tmp461 + _tmp462) + (3561263.0/200000000.0)*_tmp35 + _tmp43*_tmp543 - _tmp448 - _tmp449 - _tmp450 - _tmp452 - _tmp455 - _tmp457 - _tmp458 - _tmp462 - _tmp464*(_tmp121 + _tmp123) + _tmp468 + _tmp470 + _tmp471 - _tmp473 - _tmp474 - _tmp475 + _tmp476*(_tmp125 + _tmp171 + _tmp173) + _tmp480*(-_tmp203 + _tmp213) + _tmp483 + _tmp523*_tmp544 - 51851887.0/40000000.0*_tmp53 - _tmp543*_tmp85 + _tmp6*(-_tmp455 - _tmp457 - _tmp458 + _tmp468 + _tmp470 + _tmp471 - _tmp473 - _tmp474 - _tmp475) + (26673.0/80000.0)*_tmp61 + (2970117.0/40000000.0)*_tmp63 + (3583449.0/200000000.0)*_tmp66 + (3583449.0/200000000.0)*_tmp68 + (32563737.0/100000000.0)*_tmp72 + (108247244469.0/125000000000.0)*_tmp82 + _tmp9*(-_tmp536 + _tmp537 + 108247244469.0/500000000000.0) - 3583449.0/100000000.0*_tmp92 - 2970117.0/20000000.0*_tmp94 - 32181.0/400000.0*_tmp96 - 32181.0/400000.0*_tmp99 + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    _blk_out[19] = _tmp500;
    _blk_out[20] = _tmp499;
    _blk_out[21] = _tmp501;
    _blk_out[22] = _tmp506;
    _blk_out[23] = _tmp507;
    _blk_out[24] = _tmp429;
    _blk_out[25] = _tmp441;
    _blk_out[26] = _tmp500;
    _blk_out[27] = _tmp0*((26673.0/80000.0)*m_wrist_3_link + 51851887.0/40000000.0) - 32181.0/400000.0*_tmp143 - _tmp467*_tmp520 - _tmp509 + (68688737.0/200000000.0)*m_wrist_3_link + 2559096657903.0/1000000000000.0;
    _blk_out[28] = _tmp512;
    _blk_out[29] = _tmp514;
    _blk_out[30] = _tmp492;
    _blk_out[31] = _tmp515;
    _blk_out[32] = -_tmp427;
    _blk_out[33] = _tmp443;
    _blk_out[34] = _tmp499;
    _blk_out[35] = _tmp512;
    _blk_out[36] = -_tmp510;
    _blk_out[37] = -_tmp513;
    _blk_out[38] = _tmp492;
    _blk_out[39] = _tmp515;
    _blk_out[40] = -_tmp407;
    _blk_out[41] = _tmp442;
    _blk_out[42] = _tmp501;
    _blk_out[43] = _tmp514;
    _blk_out[44] = -_tmp513;
    _blk_out[45] = -_tmp447 + _tmp482 + _tmp536 - _tmp537 + 128083755531.0/500000000000.0;
    _blk_out[46] = _tmp492;
    _blk_out[47] = _tmp515;
    _blk_out[48] = -_tmp435;
    _blk_out[49] = _tmp435;
    _blk_out[50] = _tmp506;
    _blk_out[51] = _tmp492;
    _blk_out[52] = _tmp492;
    _blk_out[53] = _tmp492;
    _blk_out[54] = _tmp537 + 1182782365727.0/5000000000000.0;
    _blk_out[56] = _tmp439;
    _blk_out[57] = _tmp445;
    _blk_out[58] = _tmp507;
    _blk_out[59] = _tmp515;
    _blk_out[60] = _tmp515;
    _blk_out[61] = _tmp515;
    _blk_out[63] = 85682365727.0/5000000000000.0;
    /* Total ops: 1611 */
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
    2, {8, 8}, 64, 1611,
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
    /* Intermediate terms (544) */
    const double _tmp0 = nhgen_cos(wrist_1);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp513 = _tmp1*_tmp2;
    const double _tmp4 = _tmp0*_tmp513;
    const double _tmp5 = nhgen_sin(shoulder_lift);
    const double _tmp6 = nhgen_cos(elbow);
    const double _tmp7 = _tmp0*_tmp6;
    const double _tmp8 = _tmp5*_tmp7;
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp514 = _tmp1*_tmp6;
    const double _tmp11 = _tmp514*_tmp9;
    const double _tmp515 = _tmp2*_tmp5;
    const double _tmp13 = _tmp515*_tmp9;
    const double _tmp516 = _tmp11 - _tmp13 + _tmp4 + _tmp8;
    const double _tmp15 = nhgen_sin(wrist_2);
    const double _tmp16 = (wrist_2_dot*wrist_2_dot);
    const double _tmp17 = nhgen_cos(wrist_3);
    const double _tmp18 = _tmp17*nhgen_sin(wrist_3);
    const double _tmp19 = (83427634273.0/23000000000000.0)*_tmp15*_tmp16*_tmp18;
    const double _tmp20 = nhgen_sin(shoulder_pan);
    const double _tmp21 = nhgen_cos(shoulder_pan);
    const double _tmp22 = _tmp1*_tmp21;
    const double _tmp23 = _tmp22*m_wrist_3_link;
    const double _tmp24 = _tmp22*_tmp6;
    const double _tmp25 = _tmp24*m_wrist_3_link;
    const double _tmp26 = _tmp21*m_wrist_3_link;
    const double _tmp517 = 189300*_tmp13;
    const double _tmp518 = 3050111*_tmp515;
    const double _tmp519 = 189300*_tmp9;
    const double _tmp520 = _tmp5*_tmp6;
    const double _tmp521 = _tmp0*(189300*_tmp513 + 189300*_tmp520) + _tmp514*_tmp519 + 784500*_tmp515;
    const double _tmp27 = -2659342*_tmp20 - _tmp21*_tmp518 + 8706130*_tmp22 + 850000*_tmp23 + 3050111*_tmp24 + 784500*_tmp25 + _tmp26*_tmp517 + m_wrist_3_link*(-218300*_tmp20 - _tmp21*_tmp521 + 300000) + 4241800;
    const double _tmp28 = left_wheel_dot*right_wheel_dot;
    const double _tmp522 = (1.0/423200000.0)*_tmp27;
    const double _tmp29 = _tmp28*_tmp522;
    const double _tmp30 = (right_wheel_dot*right_wheel_dot);
    const double _tmp32 = (1.0/11500000000000.0)*elbow_dot;
    const double _tmp33 = 1127365727*_tmp9;
    const double _tmp35 = (_tmp17*_tmp17);
    const double _tmp523 = 83427634273*_tmp35;
    const double _tmp37 = _tmp0*_tmp523;
    const double _tmp38 = _tmp523*_tmp9;
    const double _tmp39 = nhgen_cos(wrist_2);
    const double _tmp40 = _tmp18*_tmp39;
    const double _tmp41 = 83427634273*_tmp40;
    const double _tmp524 = _tmp513 + _tmp520;
    const double _tmp525 = _tmp514 - _tmp515;
    const double _tmp42 = -_tmp37*_tmp525 + _tmp38*_tmp524 + _tmp41*_tmp516;
    const double _tmp43 = _tmp0*(-1127365727*_tmp514 + 1127365727*_tmp515) + _tmp33*_tmp524 + _tmp42;
    const double _tmp44 = _tmp15*wrist_3_dot;
    const double _tmp526 = _tmp43*_tmp44;
    const double _tmp46 = (1.0/11500000000000.0)*shoulder_lift_dot;
    const double _tmp47 = (1.0/11500000000000.0)*wrist_1_dot;
    const double _tmp48 = 84555000000*_tmp39;
    const double _tmp49 = _tmp0*_tmp515;
    const double _tmp50 = 83427634273*_tmp18;
    const double _tmp51 = _tmp49*_tmp50;
    const double _tmp52 = _tmp50*_tmp9;
    const double _tmp53 = _tmp513*_tmp52;
    const double _tmp54 = _tmp52*_tmp520;
    const double _tmp55 = _tmp0*_tmp514;
    const double _tmp56 = _tmp50*_tmp55;
    const double _tmp57 = _tmp35*_tmp39;
    const double _tmp58 = 83427634273*_tmp57;
    const double _tmp59 = _tmp13*_tmp58;
    const double _tmp60 = _tmp4*_tmp58;
    const double _tmp61 = _tmp58*_tmp8;
    const double _tmp62 = _tmp11*_tmp58;
    const double _tmp63 = _tmp48*_tmp516 + _tmp51 + _tmp53 + _tmp54 - _tmp56 + _tmp59 - _tmp60 - _tmp61 - _tmp62;
    const double _tmp64 = wrist_2_dot*wrist_3_dot;
    const double _tmp65 = (1.0/11500000000000.0)*_tmp64;
    const double _tmp66 = _tmp11*_tmp523;
    const double _tmp67 = _tmp523*_tmp8;
    const double _tmp68 = _tmp4*_tmp523;
    const double _tmp69 = (_tmp39*_tmp39);
    const double _tmp70 = 83427634273*_tmp69;
    const double _tmp527 = _tmp66 + _tmp67 + _tmp68;
    const double _tmp71 = _tmp516*_tmp70 + _tmp69*(_tmp13*_tmp523 - _tmp527);
    const double _tmp72 = 549677365727*_tmp11 + 549677365727*_tmp4 - _tmp515*_tmp9*(_tmp523 + 549677365727) + _tmp527 + _tmp71 + 549677365727*_tmp8;
    const double _tmp528 = _tmp72*wrist_2_dot;
    const double _tmp74 = 61164866*_tmp20;
    const double _tmp75 = 200240990*_tmp22;
    const double _tmp76 = _tmp20*m_wrist_3_link;
    const double _tmp77 = 5020900*_tmp76;
    const double _tmp78 = 70152553*_tmp24;
    const double _tmp79 = 19550000*_tmp23;
    const double _tmp80 = _tmp21*_tmp515;
    const double _tmp81 = 70152553*_tmp80;
    const double _tmp82 = 18043500*_tmp25;
    const double _tmp83 = _tmp26*_tmp515;
    const double _tmp84 = 18043500*_tmp83;
    const double _tmp85 = 4353900*_tmp26;
    const double _tmp86 = _tmp13*_tmp85;
    const double _tmp87 = _tmp25*_tmp9;
    const double _tmp88 = 4353900*_tmp87;
    const double _tmp89 = _tmp8*_tmp85;
    const double _tmp90 = _tmp0*m_wrist_3_link;
    const double _tmp91 = _tmp2*_tmp22;
    const double _tmp92 = _tmp90*_tmp91;
    const double _tmp93 = 4353900*_tmp92;
    const double _tmp94 = _tmp1*_tmp20;
    const double _tmp95 = _tmp20*_tmp515;
    const double _tmp96 = _tmp1*_tmp76;
    const double _tmp97 = _tmp6*_tmp94;
    const double _tmp98 = 11767500*_tmp76;
    const double _tmp99 = 2839500*_tmp76;
    const double _tmp100 = 39890130*_tmp21 + 3274500*_tmp26 - _tmp516*_tmp99 + _tmp525*_tmp98 + 130591950*_tmp94 - 45751665*_tmp95 + 12750000*_tmp96 + 45751665*_tmp97;
    const double _tmp529 = _tmp74 - _tmp75 + _tmp77 - _tmp78 - _tmp79 + _tmp81 - _tmp82 + _tmp84 - _tmp86 + _tmp88 + _tmp89 + _tmp93;
    const double _tmp101 = _tmp100 + _tmp529;
    const double _tmp102 = (1.0/2116000000.0)*shoulder_pan_dot;
    const double _tmp103 = _tmp102*left_wheel_dot;
    const double _tmp104 = _tmp102*right_wheel_dot;
    const double _tmp105 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp106 = (1.0/920000000.0)*_tmp105;
    const double _tmp107 = 51655237500*m_wrist_3_link;
    const double _tmp108 = _tmp107*_tmp13;
    const double _tmp109 = _tmp107*_tmp11;
    const double _tmp110 = _tmp6*_tmp90;
    const double _tmp111 = 51655237500*_tmp110*_tmp5;
    const double _tmp112 = _tmp1*m_wrist_3_link;
    const double _tmp113 = _tmp0*_tmp112;
    const double _tmp114 = 51655237500*_tmp113*_tmp2;
    const double _tmp115 = _tmp15*_tmp39;
    const double _tmp116 = 83427634273*_tmp115;
    const double _tmp117 = _tmp116*_tmp55;
    const double _tmp118 = 70987500000*_tmp76;
    const double _tmp119 = _tmp11*_tmp118;
    const double _tmp120 = _tmp118*_tmp8;
    const double _tmp121 = _tmp118*_tmp4;
    const double _tmp122 = _tmp118*_tmp13;
    const double _tmp123 = _tmp116*_tmp9;
    const double _tmp124 = _tmp123*_tmp520;
    const double _tmp125 = _tmp123*_tmp513;
    const double _tmp126 = _tmp116*_tmp49;
    const double _tmp127 = _tmp15*_tmp58;
    const double _tmp128 = _tmp520*_tmp9;
    const double _tmp129 = _tmp127*_tmp128;
    const double _tmp130 = _tmp513*_tmp9;
    const double _tmp131 = _tmp127*_tmp130;
    const double _tmp132 = _tmp127*_tmp49;
    const double _tmp133 = _tmp15*_tmp50;
    const double _tmp134 = _tmp11*_tmp133;
    const double _tmp135 = _tmp133*_tmp8;
    const double _tmp136 = _tmp133*_tmp4;
    const double _tmp137 = _tmp127*_tmp55;
    const double _tmp138 = _tmp13*_tmp133;
    const double _tmp139 = 108847500000*_tmp26;
    const double _tmp140 = _tmp13*_tmp139;
    const double _tmp141 = _tmp139*_tmp8 - _tmp140 + 108847500000*_tmp87 + 108847500000*_tmp92;
    const double _tmp530 = _tmp119 + _tmp120 + _tmp121 - _tmp122;
    const double _tmp531 = _tmp108 - _tmp109 - _tmp111 - _tmp114 + _tmp117 - _tmp124 - _tmp125 - _tmp126 + _tmp129 + _tmp131 + _tmp132 + _tmp134 + _tmp135 + _tmp136 - _tmp137 - _tmp138;
    const double _tmp142 = _tmp141 - _tmp530 - _tmp531;
    const double _tmp143 = _tmp142*wrist_1_dot;
    const double _tmp144 = (wrist_1_dot*wrist_1_dot);
    const double _tmp145 = (1.0/23000000000000.0)*_tmp144;
    const double _tmp146 = 345489260375*_tmp514;
    const double _tmp147 = 345489260375*_tmp515;
    const double _tmp148 = 1143791625000*_tmp95;
    const double _tmp149 = 214070437500*m_wrist_3_link;
    const double _tmp150 = _tmp149*_tmp514;
    const double _tmp151 = _tmp149*_tmp515;
    const double _tmp152 = 1143791625000*_tmp97;
    const double _tmp153 = 294187500000*_tmp76;
    const double _tmp154 = _tmp153*_tmp515;
    const double _tmp155 = _tmp153*_tmp514;
    const double _tmp156 = 1753813825000*_tmp24;
    const double _tmp157 = 451087500000*_tmp25;
    const double _tmp532 = _tmp156 + _tmp157;
    const double _tmp158 = -_tmp532 + 1753813825000*_tmp80 + 451087500000*_tmp83;
    const double _tmp159 = _tmp142 - _tmp146 + _tmp147 - _tmp148 - _tmp150 + _tmp151 + _tmp152 - _tmp154 + _tmp155 + _tmp158;
    const double _tmp160 = _tmp32*shoulder_lift_dot;
    const double _tmp161 = (elbow_dot*elbow_dot);
    const double _tmp162 = (1.0/23000000000000.0)*_tmp161;
    const double _tmp163 = 5006024750000*_tmp22;
    const double _tmp164 = 488750000000*_tmp23;
    const double _tmp166 = _tmp148 - _tmp152 + _tmp154 - _tmp155;
    const double _tmp168 = _tmp146 - _tmp147 + _tmp150 - _tmp151 + _tmp531;
    const double _tmp169 = 1998913813750*_tmp1 + 231943750000*_tmp112 + _tmp168;
    const double _tmp170 = _tmp169 - 3264798750000*_tmp94 - 318750000000*_tmp96;
    const double _tmp171 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp172 = (1.0/23000000000000.0)*_tmp171;
    const double _tmp173 = (83427634273.0/52900000000000.0)*left_wheel_dot;
    const double _tmp174 = (_tmp6*_tmp6);
    const double _tmp175 = _tmp174*_tmp39;
    const double _tmp176 = (_tmp1*_tmp1);
    const double _tmp177 = _tmp176*_tmp39;
    const double _tmp178 = (_tmp0*_tmp0);
    const double _tmp179 = _tmp178*_tmp39;
    const double _tmp180 = _tmp2*_tmp6;
    const double _tmp181 = _tmp18*_tmp180;
    const double _tmp182 = _tmp1*_tmp5;
    const double _tmp183 = _tmp18*_tmp182;
    const double _tmp184 = _tmp0*_tmp9;
    const double _tmp185 = _tmp18*_tmp184;
    const double _tmp186 = _tmp175*_tmp35;
    const double _tmp187 = _tmp177*_tmp35;
    const double _tmp188 = _tmp179*_tmp35;
    const double _tmp189 = 2*_tmp175;
    const double _tmp190 = 2*_tmp178;
    const double _tmp191 = _tmp514*_tmp515;
    const double _tmp192 = 2*_tmp191;
    const double _tmp193 = _tmp180*_tmp39;
    const double _tmp194 = 2*_tmp184;
    const double _tmp195 = _tmp182*_tmp39;
    const double _tmp196 = _tmp176*_tmp18;
    const double _tmp197 = 2*_tmp180;
    const double _tmp198 = _tmp178*_tmp18;
    const double _tmp199 = _tmp174*_tmp18;
    const double _tmp200 = 2*_tmp182;
    const double _tmp201 = 4*_tmp178;
    const double _tmp202 = _tmp175*_tmp176;
    const double _tmp203 = 2*_tmp176;
    const double _tmp204 = 4*_tmp191;
    const double _tmp205 = 2*_tmp57;
    const double _tmp206 = 4*_tmp184;
    const double _tmp207 = _tmp180*_tmp206;
    const double _tmp208 = _tmp180*_tmp205;
    const double _tmp209 = _tmp182*_tmp206;
    const double _tmp210 = _tmp182*_tmp205;
    const double _tmp211 = _tmp180*_tmp201;
    const double _tmp212 = _tmp182*_tmp201;
    const double _tmp213 = _tmp199*_tmp206;
    const double _tmp214 = _tmp176*_tmp201;
    const double _tmp215 = _tmp187*_tmp206;
    const double _tmp216 = _tmp186*_tmp206;
    const double _tmp533 = _tmp209 - 1;
    const double _tmp534 = _tmp208 + _tmp210;
    const double _tmp535 = _tmp190 - 1;
    const double _tmp536 = _tmp207 + _tmp535;
    const double _tmp537 = _tmp189 - _tmp213;
    const double _tmp538 = _tmp203 - _tmp214;
    const double _tmp539 = -_tmp535 - _tmp538;
    const double _tmp217 = _tmp175*_tmp533 + _tmp176*_tmp537 + _tmp177*_tmp536 + _tmp178*_tmp189 - _tmp179 - _tmp180*_tmp215 - _tmp181 - _tmp182*_tmp216 - _tmp183 + _tmp184*_tmp534 - _tmp185 + _tmp186*_tmp539 - _tmp187*_tmp535 + _tmp188 + _tmp191*_tmp205 + _tmp194*(-_tmp193 - _tmp195 + _tmp196 + _tmp199) + _tmp196*(_tmp197 - _tmp211) + _tmp198*(_tmp197 + _tmp200) + _tmp199*(_tmp200 - _tmp212) - _tmp201*_tmp202 + _tmp204*(_tmp179 + _tmp185 - _tmp188) + _tmp39*(1 - _tmp192) - _tmp57;
    const double _tmp540 = _tmp15*_tmp217;
    const double _tmp219 = -_tmp540*wrist_2_dot;
    const double _tmp220 = (83427634273.0/52900000000000.0)*right_wheel_dot;
    const double _tmp222 = _tmp540*wrist_2_dot;
    const double _tmp223 = (83427634273.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp224 = _tmp184*_tmp39;
    const double _tmp225 = _tmp18*_tmp69;
    const double _tmp226 = 2*_tmp177;
    const double _tmp227 = 2*_tmp179;
    const double _tmp228 = _tmp199*_tmp69;
    const double _tmp229 = _tmp196*_tmp69;
    const double _tmp230 = _tmp198*_tmp69;
    const double _tmp231 = 4*_tmp180;
    const double _tmp232 = 4*_tmp182;
    const double _tmp233 = _tmp194*_tmp225;
    const double _tmp234 = 8*_tmp186;
    const double _tmp235 = _tmp184*_tmp191;
    const double _tmp541 = _tmp227 + _tmp233;
    const double _tmp543 = _tmp198 - _tmp224 + _tmp230;
    const double _tmp236 = -_tmp175*_tmp212 - _tmp177*_tmp211 + _tmp180*(8*_tmp178*_tmp187 + _tmp226 + _tmp541) + _tmp182*(_tmp178*_tmp234 + _tmp537 + _tmp541) + _tmp184*(_tmp176*_tmp234 + _tmp189 + _tmp205 + _tmp226) - _tmp186*_tmp232 - _tmp187*_tmp231 - _tmp188*(_tmp231 + _tmp232) + _tmp192*(_tmp18 + _tmp225) - _tmp193 + _tmp194*(_tmp181 + _tmp183) - _tmp195 - _tmp196*_tmp536 + _tmp199*_tmp539 - _tmp202*_tmp206 - _tmp204*_tmp543 - _tmp215 - _tmp216 - _tmp225 + _tmp228*(-_tmp190 - _tmp533 - _tmp538) - _tmp229*_tmp536 - 8*_tmp235*_tmp57 + _tmp534 + _tmp543;
    const double _tmp237 = _tmp236*wrist_3_dot;
    const double _tmp239 = -_tmp236*wrist_3_dot;
    const double _tmp240 = 70987500000*_tmp24*_tmp90;
    const double _tmp241 = _tmp26*_tmp5;
    const double _tmp242 = _tmp241*_tmp6;
    const double _tmp243 = 70987500000*_tmp242*_tmp9;
    const double _tmp244 = _tmp2*m_wrist_3_link;
    const double _tmp245 = _tmp244*_tmp9;
    const double _tmp246 = 70987500000*_tmp22*_tmp245;
    const double _tmp247 = 70987500000*_tmp0*_tmp83;
    const double _tmp248 = 185632312500*_tmp90;
    const double _tmp249 = 1082472444690*_tmp184;
    const double _tmp250 = _tmp180*m_wrist_3_link;
    const double _tmp251 = _tmp112*_tmp5;
    const double _tmp252 = _tmp9*_tmp90;
    const double _tmp253 = 44793112500*_tmp252;
    const double _tmp254 = 185632312500*_tmp9;
    const double _tmp255 = _tmp176*_tmp180;
    const double _tmp256 = 2164944889380*_tmp178;
    const double _tmp257 = _tmp180*_tmp256;
    const double _tmp258 = _tmp180*_tmp70;
    const double _tmp259 = _tmp180*_tmp523;
    const double _tmp260 = _tmp174*_tmp182;
    const double _tmp261 = _tmp182*_tmp256;
    const double _tmp262 = _tmp182*_tmp70;
    const double _tmp263 = _tmp182*_tmp523;
    const double _tmp264 = 2164944889380*_tmp184;
    const double _tmp265 = _tmp174*_tmp264;
    const double _tmp266 = _tmp176*_tmp264;
    const double _tmp267 = _tmp184*_tmp70;
    const double _tmp268 = _tmp184*_tmp523;
    const double _tmp269 = 201131250000*_tmp245;
    const double _tmp270 = _tmp176*_tmp269;
    const double _tmp271 = _tmp176*_tmp250;
    const double _tmp272 = 89586225000*_tmp178;
    const double _tmp273 = _tmp250*_tmp272;
    const double _tmp274 = _tmp174*_tmp251;
    const double _tmp275 = _tmp251*_tmp272;
    const double _tmp276 = 89586225000*_tmp252;
    const double _tmp277 = _tmp174*_tmp276;
    const double _tmp278 = _tmp176*_tmp276;
    const double _tmp279 = 201131250000*_tmp110;
    const double _tmp280 = _tmp176*_tmp279;
    const double _tmp281 = _tmp113*_tmp515;
    const double _tmp282 = 201131250000*_tmp281;
    const double _tmp283 = _tmp11*_tmp5*m_wrist_3_link;
    const double _tmp284 = 201131250000*_tmp283;
    const double _tmp285 = 166855268546*_tmp18;
    const double _tmp286 = _tmp175*_tmp285;
    const double _tmp287 = _tmp177*_tmp285;
    const double _tmp288 = _tmp179*_tmp285;
    const double _tmp289 = 371264625000*_tmp90;
    const double _tmp290 = _tmp174*_tmp289;
    const double _tmp291 = 371264625000*_tmp9;
    const double _tmp292 = _tmp250*_tmp291;
    const double _tmp293 = _tmp251*_tmp291;
    const double _tmp294 = 4329889778760*_tmp178;
    const double _tmp295 = _tmp255*_tmp294;
    const double _tmp296 = 166855268546*_tmp69;
    const double _tmp297 = _tmp255*_tmp296;
    const double _tmp298 = 166855268546*_tmp35;
    const double _tmp299 = _tmp255*_tmp298;
    const double _tmp300 = _tmp178*_tmp296;
    const double _tmp301 = _tmp180*_tmp300;
    const double _tmp302 = _tmp178*_tmp298;
    const double _tmp303 = _tmp180*_tmp302;
    const double _tmp304 = _tmp259*_tmp69;
    const double _tmp305 = _tmp260*_tmp294;
    const double _tmp306 = _tmp260*_tmp296;
    const double _tmp307 = _tmp260*_tmp298;
    const double _tmp308 = _tmp182*_tmp300;
    const double _tmp309 = _tmp182*_tmp302;
    const double _tmp310 = _tmp263*_tmp69;
    const double _tmp311 = _tmp174*_tmp176;
    const double _tmp312 = _tmp184*_tmp311;
    const double _tmp313 = 4329889778760*_tmp312;
    const double _tmp314 = _tmp184*_tmp296;
    const double _tmp315 = _tmp174*_tmp314;
    const double _tmp316 = _tmp184*_tmp298;
    const double _tmp317 = _tmp174*_tmp316;
    const double _tmp318 = _tmp176*_tmp314;
    const double _tmp319 = _tmp176*_tmp316;
    const double _tmp320 = _tmp268*_tmp69;
    const double _tmp321 = 4329889778760*_tmp235;
    const double _tmp322 = 179172450000*_tmp178;
    const double _tmp323 = _tmp271*_tmp322;
    const double _tmp324 = _tmp274*_tmp322;
    const double _tmp325 = 179172450000*_tmp252*_tmp311;
    const double _tmp326 = 179172450000*_tmp11*_tmp515*_tmp90;
    const double _tmp327 = 333710537092*_tmp175;
    const double _tmp328 = _tmp196*_tmp327;
    const double _tmp329 = _tmp198*_tmp327;
    const double _tmp330 = 333710537092*_tmp177*_tmp198;
    const double _tmp331 = 333710537092*_tmp191*_tmp40;
    const double _tmp332 = 333710537092*_tmp185;
    const double _tmp333 = _tmp193*_tmp332;
    const double _tmp334 = _tmp195*_tmp332;
    const double _tmp335 = 333710537092*_tmp69;
    const double _tmp336 = _tmp178*_tmp335;
    const double _tmp337 = _tmp255*_tmp336;
    const double _tmp338 = 333710537092*_tmp35;
    const double _tmp339 = _tmp178*_tmp338;
    const double _tmp340 = _tmp255*_tmp339;
    const double _tmp341 = _tmp299*_tmp69;
    const double _tmp342 = _tmp303*_tmp69;
    const double _tmp343 = _tmp260*_tmp336;
    const double _tmp344 = _tmp260*_tmp339;
    const double _tmp345 = _tmp307*_tmp69;
    const double _tmp346 = _tmp309*_tmp69;
    const double _tmp347 = _tmp312*_tmp335;
    const double _tmp348 = _tmp312*_tmp338;
    const double _tmp349 = _tmp317*_tmp69;
    const double _tmp350 = _tmp319*_tmp69;
    const double _tmp351 = _tmp235*_tmp335;
    const double _tmp352 = _tmp235*_tmp338;
    const double _tmp353 = 667421074184*_tmp175;
    const double _tmp354 = _tmp178*_tmp196*_tmp353;
    const double _tmp355 = 667421074184*_tmp179*_tmp18*_tmp191;
    const double _tmp356 = 667421074184*_tmp177*_tmp181*_tmp184;
    const double _tmp357 = _tmp183*_tmp184*_tmp353;
    const double _tmp358 = _tmp337*_tmp35;
    const double _tmp359 = _tmp343*_tmp35;
    const double _tmp360 = _tmp347*_tmp35;
    const double _tmp361 = _tmp35*_tmp351;
    const double _tmp544 = _tmp248 + _tmp293;
    const double _tmp545 = 44793112500 - _tmp254;
    const double _tmp546 = -_tmp290 + _tmp292;
    const double _tmp362 = _tmp174*_tmp544 + _tmp176*(_tmp248 + _tmp546) - 1082472444690*_tmp180 - 1082472444690*_tmp182 + _tmp191*_tmp289 - _tmp248 - _tmp249 + _tmp250*_tmp545 + _tmp251*_tmp545 + _tmp253 + 2164944889380*_tmp255 + _tmp257 + _tmp258 - _tmp259 + 2164944889380*_tmp260 + _tmp261 + _tmp262 - _tmp263 + _tmp265 + _tmp266 + _tmp267 - _tmp268 + _tmp270 - 89586225000*_tmp271 - _tmp273 - 89586225000*_tmp274 - _tmp275 - _tmp277 - _tmp278 - _tmp280 + _tmp282 + _tmp284 - _tmp286 - _tmp287 - _tmp288 - _tmp295 - _tmp297 + _tmp299 - _tmp301 + _tmp303 - _tmp304 - _tmp305 - _tmp306 + _tmp307 - _tmp308 + _tmp309 - _tmp310 - _tmp313 - _tmp315 + _tmp317 - _tmp318 + _tmp319 - _tmp320 + _tmp321 + _tmp323 + _tmp324 + _tmp325 - _tmp326 + _tmp328 + _tmp329 + _tmp330 - _tmp331 - _tmp333 - _tmp334 + _tmp337 - _tmp340 + _tmp341 + _tmp342 + _tmp343 - _tmp344 + _tmp345 + _tmp346 + _tmp347 - _tmp348 + _tmp349 + _tmp350 - _tmp351 + _tmp352 - _tmp354 + _tmp355 + _tmp356 + _tmp357 - _tmp358 - _tmp359 - _tmp360 + _tmp361 + _tmp41;
    const double _tmp363 = -_tmp240 + _tmp243 + _tmp246 + _tmp247 + _tmp362;
    const double _tmp364 = 108847500000*_tmp76;
    const double _tmp365 = _tmp364*_tmp55;
    const double _tmp366 = _tmp5*_tmp76;
    const double _tmp367 = _tmp366*_tmp6;
    const double _tmp547 = 108847500000*_tmp9;
    const double _tmp369 = _tmp367*_tmp547;
    const double _tmp370 = _tmp513*_tmp76;
    const double _tmp371 = _tmp370*_tmp547;
    const double _tmp372 = _tmp364*_tmp49;
    const double _tmp548 = -_tmp365 + _tmp369 + _tmp371 + _tmp372;
    const double _tmp374 = _tmp363 + _tmp548;
    const double _tmp375 = (1.0/52900000000000.0)*left_wheel_dot;
    const double _tmp376 = _tmp375*wrist_1_dot;
    const double _tmp378 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp379 = _tmp378*wrist_1_dot;
    const double _tmp380 = _tmp47*shoulder_pan_dot;
    const double _tmp381 = 3240742937500*_tmp2;
    const double _tmp382 = 833531250000*_tmp244;
    const double _tmp383 = _tmp5*_tmp514;
    const double _tmp384 = _tmp383*m_wrist_3_link;
    const double _tmp385 = 742529250000*_tmp90;
    const double _tmp386 = 742529250000*_tmp9;
    const double _tmp549 = 1628186850000 - _tmp386;
    const double _tmp387 = -_tmp176*_tmp289 - 1730760784965*_tmp180 + _tmp249 - 814093425000*_tmp250 - _tmp253 + 3461521569930*_tmp255 - _tmp257 - _tmp258 + _tmp259 + 3461521569930*_tmp260 - _tmp261 - _tmp262 + _tmp263 - _tmp265 - _tmp266 - _tmp267 + _tmp268 + _tmp271*_tmp549 + _tmp273 + _tmp274*_tmp549 + _tmp275 + _tmp277 + _tmp278 + _tmp286 + _tmp287 + _tmp288 + _tmp295 + _tmp297 - _tmp299 + _tmp301 - _tmp303 + _tmp304 + _tmp305 + _tmp306 - _tmp307 + _tmp308 - _tmp309 + _tmp310 + _tmp313 + _tmp315 - _tmp317 + _tmp318 - _tmp319 + _tmp320 - _tmp321 - _tmp323 - _tmp324 - _tmp325 + _tmp326 - _tmp328 - _tmp329 - _tmp330 + _tmp331 + _tmp333 + _tmp334 - _tmp337 + _tmp340 - _tmp341 - _tmp342 - _tmp343 + _tmp344 - _tmp345 - _tmp346 - _tmp347 + _tmp348 - _tmp349 - _tmp350 + _tmp351 - _tmp352 + _tmp354 - _tmp355 - _tmp356 - _tmp357 + _tmp358 + _tmp359 + _tmp360 - _tmp361 + _tmp385*(-_tmp191 + _tmp311) - _tmp41 + _tmp544 + _tmp546;
    const double _tmp388 = _tmp176*(_tmp381 + _tmp382) - 1730760784965*_tmp182 - 814093425000*_tmp251 - _tmp270 + _tmp280 - _tmp282 - _tmp284 + 3240742937500*_tmp383 + 833531250000*_tmp384 + _tmp387;
    const double _tmp389 = _tmp21*_tmp5;
    const double _tmp390 = 294187500000*_tmp22*_tmp244 + _tmp240 + 294187500000*_tmp242 - _tmp243 - _tmp246 - _tmp247 + 1143791625000*_tmp389*_tmp6 + 1143791625000*_tmp91;
    const double _tmp391 = _tmp388 + _tmp390;
    const double _tmp392 = _tmp20*_tmp5;
    const double _tmp393 = 1753813825000*_tmp392*_tmp6;
    const double _tmp394 = 1753813825000*_tmp2*_tmp94;
    const double _tmp395 = 451087500000*_tmp367;
    const double _tmp396 = 451087500000*_tmp370;
    const double _tmp550 = _tmp393 + _tmp394 + _tmp395 + _tmp396;
    const double _tmp398 = -_tmp548 + _tmp550;
    const double _tmp399 = _tmp391 + _tmp398;
    const double _tmp400 = (1.0/52900000000000.0)*elbow_dot;
    const double _tmp401 = _tmp400*left_wheel_dot;
    const double _tmp402 = _tmp400*right_wheel_dot;
    const double _tmp403 = _tmp32*shoulder_pan_dot;
    const double _tmp404 = 5006024750000*_tmp392;
    const double _tmp405 = 488750000000*_tmp366;
    const double _tmp406 = 402262500000*_tmp176;
    const double _tmp407 = _tmp176*(6481485875000*_tmp2 + 1667062500000*_tmp244) + 6874639719585*_tmp182 + 89031575000*_tmp251 + _tmp269 - _tmp279 - 402262500000*_tmp281 - 402262500000*_tmp283 - _tmp381 - _tmp382 + 6481485875000*_tmp383 + 1667062500000*_tmp384 + _tmp387 + _tmp406*(_tmp110 - _tmp245);
    const double _tmp408 = 318750000000*_tmp241 + 3264798750000*_tmp389 + _tmp390 + _tmp407;
    const double _tmp551 = _tmp404 + _tmp405;
    const double _tmp409 = _tmp398 + _tmp408 + _tmp551;
    const double _tmp410 = _tmp375*shoulder_lift_dot;
    const double _tmp411 = _tmp378*shoulder_lift_dot;
    const double _tmp412 = _tmp46*shoulder_pan_dot;
    const double _tmp414 = (left_wheel_dot*left_wheel_dot);
    const double _tmp418 = _tmp100 - _tmp529;
    const double _tmp420 = _tmp141 + _tmp530;
    const double _tmp421 = _tmp420 + _tmp531;
    const double _tmp422 = _tmp421*wrist_1_dot;
    const double _tmp423 = _tmp158 + _tmp166 + _tmp420;
    const double _tmp424 = _tmp168 + _tmp423;
    const double _tmp425 = _tmp363 - _tmp548;
    const double _tmp427 = _tmp548 - _tmp550;
    const double _tmp428 = _tmp391 + _tmp427;
    const double _tmp430 = _tmp408 + _tmp427 - _tmp551;
    const double _tmp432 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp433 = _tmp18*_tmp432;
    const double _tmp434 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp435 = (1.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp436 = (1.0/2500000000000.0)*wrist_1_dot;
    const double _tmp437 = (1.0/2500000000000.0)*_tmp64;
    const double _tmp438 = _tmp531*wrist_1_dot;
    const double _tmp439 = (83427634273.0/11500000000000.0)*right_wheel_dot;
    const double _tmp440 = (83427634273.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp441 = (83427634273.0/11500000000000.0)*left_wheel_dot;
    const double _tmp443 = _tmp47*left_wheel_dot;
    const double _tmp444 = _tmp47*right_wheel_dot;
    const double _tmp445 = _tmp362*shoulder_pan_dot;
    const double _tmp446 = _tmp32*left_wheel_dot;
    const double _tmp448 = _tmp32*right_wheel_dot;
    const double _tmp449 = -_tmp388*shoulder_pan_dot;
    const double _tmp450 = _tmp46*left_wheel_dot;
    const double _tmp452 = _tmp46*right_wheel_dot;
    const double _tmp453 = -_tmp407*shoulder_pan_dot;
    const double _tmp454 = (1.0/5000000000000.0)*_tmp105;
    const double _tmp455 = (1.0/105800000000000.0)*_tmp414;
    const double _tmp456 = (1.0/105800000000000.0)*_tmp30;
    const double _tmp457 = 189300*_tmp110 + _tmp2*(-_tmp519*m_wrist_3_link + 3050111) + 784500*_tmp244;
    const double _tmp459 = (1.0/11500000000000.0)*left_wheel_dot;
    const double _tmp460 = (1.0/11500000000000.0)*right_wheel_dot;
    const double _tmp461 = _tmp460*shoulder_pan_dot;
    const double _tmp462 = (1.0/52900000000000.0)*_tmp28;
    const double _tmp463 = elbow_dot*shoulder_lift_dot;
    const double _tmp464 = 1569*_tmp0 - 1700*_tmp2*_tmp9 + 1700*_tmp7;
    const double _tmp466 = (1893.0/80000000.0)*m_wrist_3_link;
    const double _tmp467 = elbow_dot*wrist_1_dot;
    const double _tmp468 = -1893.0/40000000.0*_tmp464*m_wrist_3_link;
    const double _tmp469 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp470 = -633105000000*_tmp11 + 633105000000*_tmp13 - 633105000000*_tmp4 + _tmp41*(_tmp128 + _tmp130 + _tmp49 - _tmp55) + _tmp71 - 633105000000*_tmp8;
    const double _tmp471 = _tmp470*wrist_2_dot;
    const double _tmp472 = (1.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp474 = _tmp459*wrist_2_dot;
    const double _tmp475 = 84555000000*_tmp9;
    const double _tmp476 = 84555000000*_tmp0;
    const double _tmp477 = _tmp42 - _tmp475*_tmp524 + _tmp476*_tmp525;
    const double _tmp478 = _tmp44*_tmp477;
    const double _tmp479 = _tmp459*wrist_3_dot;
    const double _tmp552 = _tmp15*_tmp477;
    const double _tmp481 = _tmp35 - 1;
    const double _tmp553 = _tmp115*_tmp481;
    const double _tmp482 = -83427634273.0/2500000000000.0*_tmp553*wrist_2_dot;
    const double _tmp483 = _tmp69 - 1;
    const double _tmp484 = (83427634273.0/2500000000000.0)*_tmp18;
    const double _tmp554 = _tmp483*_tmp484;
    const double _tmp485 = -_tmp554*wrist_3_dot;
    const double _tmp555 = _tmp471 + _tmp478;
    const double _tmp556 = elbow_dot + shoulder_lift_dot + wrist_1_dot;
    const double _tmp486 = _tmp15*_tmp437*(_tmp523 - 84555000000) + _tmp40*_tmp432 + _tmp460*_tmp555 - _tmp470*_tmp474 + _tmp472*_tmp555 - _tmp479*_tmp552 + _tmp482*_tmp556 + _tmp485*_tmp556;
    const double _tmp487 = (2970117.0/80000000.0)*_tmp90;
    const double _tmp488 = (2970117.0/40000000.0)*_tmp90;
    const double _tmp489 = _tmp523 + 1127365727;
    const double _tmp490 = _tmp44*_tmp489;
    const double _tmp492 = (83427634273.0/2500000000000.0)*_tmp553;
    const double _tmp493 = (83427634273.0/5000000000000.0)*_tmp161;
    const double _tmp494 = (83427634273.0/5000000000000.0)*_tmp553;
    const double _tmp495 = 1127365727*_tmp39;
    const double _tmp496 = _tmp495*_tmp516 - _tmp51 - _tmp53 - _tmp54 + _tmp56 - _tmp59 + _tmp60 + _tmp61 + _tmp62;
    const double _tmp498 = _tmp496*wrist_3_dot;
    const double _tmp499 = -_tmp470*shoulder_pan_dot;
    const double _tmp500 = (83427634273.0/52900000000000.0)*_tmp28;
    const double _tmp501 = _tmp223*left_wheel_dot;
    const double _tmp502 = _tmp223*right_wheel_dot;
    const double _tmp503 = (83427634273.0/105800000000000.0)*_tmp540;
    const double _tmp504 = (83427634273.0/5000000000000.0)*_tmp105;
    const double _tmp505 = _tmp15*_tmp489*wrist_2_dot;
    const double _tmp507 = _tmp18*_tmp483;
    const double _tmp508 = (83427634273.0/5000000000000.0)*_tmp507;
    const double _tmp510 = -_tmp552*shoulder_pan_dot;
    const double _tmp511 = -_tmp496*wrist_2_dot;
    const double _tmp512 = (83427634273.0/105800000000000.0)*_tmp236;
    const double _tmp557 = _tmp160 + _tmp162;
    const double _tmp558 = _tmp222 + _tmp237;
    const double _tmp559 = _tmp379 + _tmp380;
    const double _tmp560 = -_tmp526 - _tmp528;
    const double _tmp561 = _tmp143 + _tmp560;
    const double _tmp562 = _tmp104 + _tmp106;
    const double _tmp563 = _tmp402 + _tmp403;
    const double _tmp564 = _tmp411 + _tmp412;
    const double _tmp565 = _tmp163 + _tmp164;
    const double _tmp566 = _tmp220 + _tmp223;
    const double _tmp567 = _tmp526 + _tmp528;
    const double _tmp568 = _tmp422 + _tmp567;
    const double _tmp569 = _tmp439 + _tmp440;
    const double _tmp570 = _tmp438 + _tmp567;
    const double _tmp571 = _tmp454 + _tmp461;
    const double _tmp572 = _tmp467 + _tmp469;
    const double _tmp573 = _tmp500 + _tmp501;
    const double _tmp574 = _tmp502 + _tmp504;
    const double _tmp575 = _tmp144 + _tmp171;
    const double _tmp576 = _tmp460 + _tmp472;
    const double _tmp577 = _tmp30 + _tmp414;
    const double _tmp578 = _tmp443 + _tmp446 + _tmp450;
    const double _tmp579 = _tmp444 + _tmp448 + _tmp452;
    const double _tmp580 = _tmp434 + _tmp435 + _tmp436;
    const double _tmp581 = _tmp463 + _tmp572;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = _tmp101*(-_tmp103 + _tmp562) + _tmp142*_tmp145 + _tmp159*_tmp557 + _tmp172*(-_tmp140 - _tmp166 - _tmp170 + _tmp21*(1753813825000*_tmp515 + m_wrist_3_link*(_tmp0*(108847500000*_tmp513 + 108847500000*_tmp520) + _tmp514*_tmp547 + 451087500000*_tmp515)) - _tmp530 - _tmp532 - _tmp565) + _tmp173*(_tmp219 + _tmp239) + _tmp19*_tmp516 + _tmp220*_tmp558 + _tmp223*_tmp558 + _tmp29 - _tmp30*_tmp522 + _tmp32*_tmp561 + _tmp374*_tmp376 - _tmp374*_tmp559 + _tmp399*(-_tmp401 + _tmp563) + _tmp409*(-_tmp410 + _tmp564) + _tmp46*_tmp561 + _tmp47*_tmp560 + _tmp63*_tmp65;
    _blk_out[1] = _tmp103*_tmp418 + _tmp145*_tmp421 + _tmp172*(_tmp170 + _tmp423 - _tmp565) + _tmp173*_tmp558 - _tmp19*_tmp516 + _tmp219*_tmp566 + _tmp239*_tmp566 + _tmp29 + _tmp32*_tmp568 - _tmp376*_tmp425 + _tmp401*_tmp428 + _tmp410*_tmp430 - _tmp414*_tmp522 - _tmp418*_tmp562 + _tmp424*_tmp557 + _tmp425*_tmp559 - _tmp428*_tmp563 - _tmp430*_tmp564 + _tmp46*_tmp568 + _tmp47*_tmp567 - _tmp63*_tmp65;
    _blk_out[2] = (1.0/4232000000.0)*_tmp101*_tmp414 + (1.0/5000000000000.0)*_tmp144*_tmp531 - _tmp15*_tmp433*_tmp516 + (1.0/5000000000000.0)*_tmp161*_tmp168 + (1.0/5000000000000.0)*_tmp169*_tmp171 + _tmp219*_tmp569 + _tmp239*_tmp569 + (3.0/423200000.0)*_tmp28*(_tmp20*(_tmp518 + _tmp521*m_wrist_3_link) - 2659342*_tmp21 - 218300*_tmp26 - _tmp76*(784500*_tmp514 + _tmp517) - 8706130*_tmp94 - 850000*_tmp96 - 3050111*_tmp97) + (1.0/4232000000.0)*_tmp30*_tmp418 - _tmp362*_tmp443 + _tmp362*_tmp444 + _tmp388*_tmp446 - _tmp388*_tmp448 + _tmp407*_tmp450 - _tmp407*_tmp452 + _tmp434*(_tmp168*shoulder_lift_dot + _tmp449 + _tmp570) + _tmp435*(_tmp453 + _tmp570) + _tmp436*(_tmp445 + _tmp567) - _tmp437*_tmp63 + _tmp441*_tmp558;
    _blk_out[3] = -_tmp144*_tmp464*_tmp466 + _tmp407*_tmp571 - _tmp408*_tmp462 + _tmp409*_tmp455 + _tmp430*_tmp456 + _tmp453*_tmp459 - _tmp457*((17.0/80000000.0)*_tmp161 + (17.0/40000000.0)*_tmp463) + _tmp468*_tmp572 + _tmp486;
    _blk_out[4] = -_tmp144*_tmp487 + (17.0/80000000.0)*_tmp171*_tmp457 + _tmp388*_tmp571 - _tmp391*_tmp462 + _tmp399*_tmp455 + _tmp428*_tmp456 + _tmp449*_tmp459 + _tmp486 - _tmp488*_tmp572;
    _blk_out[5] = _tmp161*_tmp487 + _tmp171*_tmp464*_tmp466 - _tmp362*_tmp571 + _tmp363*_tmp462 - _tmp374*_tmp455 - _tmp425*_tmp456 + _tmp445*_tmp459 + _tmp463*_tmp488 + _tmp486;
    _blk_out[6] = _tmp470*_tmp578 - _tmp470*_tmp579 - _tmp479*_tmp496 - _tmp484*_tmp64 + _tmp490*_tmp580 + _tmp492*_tmp581 + _tmp493*_tmp553 + _tmp494*_tmp575 + _tmp498*_tmp576 + _tmp499*_tmp580 + _tmp503*_tmp577 - _tmp540*_tmp573 + _tmp540*_tmp574;
    _blk_out[7] = -_tmp236*_tmp573 + _tmp236*_tmp574 + _tmp433 + _tmp474*_tmp496 + _tmp493*_tmp507 - _tmp505*_tmp580 + _tmp508*_tmp575 + _tmp510*_tmp580 + _tmp511*_tmp576 + _tmp512*_tmp577 + _tmp552*_tmp578 - _tmp552*_tmp579 + _tmp554*_tmp581;
    /* Total ops: 1413 */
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
    1, {8, 1}, 8, 1413,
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
    /* Intermediate terms (459) */
    const double _tmp0 = nhgen_cos(wrist_2);
    const double _tmp1 = (85682365727.0/5000000000000.0)*wrist_3_dot;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = nhgen_cos(wrist_3);
    const double _tmp5 = _tmp4*nhgen_sin(wrist_3);
    const double _tmp6 = _tmp3*_tmp5;
    const double _tmp7 = (83427634273.0/5000000000000.0)*_tmp6*wrist_2_dot;
    const double _tmp8 = (_tmp4*_tmp4);
    const double _tmp9 = 83427634273*_tmp8;
    const double _tmp458 = 44793112500*m_wrist_3_link;
    const double _tmp11 = (_tmp0*_tmp0);
    const double _tmp12 = 83427634273*_tmp11;
    const double _tmp13 = _tmp12*_tmp8;
    const double _tmp459 = _tmp12 - _tmp13;
    const double _tmp15 = nhgen_sin(wrist_1);
    const double _tmp16 = _tmp15*m_wrist_3_link;
    const double _tmp18 = _tmp459 + _tmp9;
    const double _tmp19 = 185632312500*_tmp16 + _tmp18 - _tmp458 - 1280837555310;
    const double _tmp20 = (1.0/5000000000000.0)*elbow_dot;
    const double _tmp21 = nhgen_cos(wrist_1);
    const double _tmp22 = nhgen_cos(shoulder_lift);
    const double _tmp23 = nhgen_sin(elbow);
    const double _tmp460 = _tmp22*_tmp23;
    const double _tmp25 = _tmp21*_tmp460;
    const double _tmp26 = nhgen_cos(elbow);
    const double _tmp27 = nhgen_sin(shoulder_lift);
    const double _tmp461 = _tmp26*_tmp27;
    const double _tmp29 = _tmp21*_tmp461;
    const double _tmp462 = _tmp22*_tmp26;
    const double _tmp31 = _tmp15*_tmp462;
    const double _tmp463 = _tmp23*_tmp27;
    const double _tmp33 = _tmp15*_tmp463;
    const double _tmp464 = _tmp25 + _tmp29 + _tmp31;
    const double _tmp34 = -_tmp33 + _tmp464;
    const double _tmp35 = (3725320249.0/1000000000000.0)*_tmp3*wrist_3_dot;
    const double _tmp36 = 371264625000*_tmp16;
    const double _tmp37 = _tmp18 + _tmp36;
    const double _tmp466 = 814093425000*m_wrist_3_link;
    const double _tmp38 = _tmp37 - _tmp466 - 4114545784965;
    const double _tmp40 = _tmp16*_tmp26;
    const double _tmp41 = _tmp21*_tmp23;
    const double _tmp42 = _tmp41*m_wrist_3_link;
    const double _tmp43 = 201131250000*_tmp40 + 201131250000*_tmp42;
    const double _tmp44 = (1.0/5000000000000.0)*shoulder_lift_dot;
    const double _tmp45 = 1182782365727*_tmp21;
    const double _tmp46 = 1182782365727*_tmp15;
    const double _tmp47 = _tmp21*_tmp9;
    const double _tmp48 = _tmp15*_tmp9;
    const double _tmp49 = _tmp0*_tmp5;
    const double _tmp50 = 83427634273*_tmp33;
    const double _tmp51 = 83427634273*_tmp49;
    const double _tmp467 = _tmp46 + _tmp48;
    const double _tmp468 = _tmp45 + _tmp47;
    const double _tmp52 = _tmp460*_tmp467 + _tmp461*_tmp467 - _tmp462*_tmp468 + _tmp463*_tmp468 + _tmp464*_tmp51 - _tmp49*_tmp50;
    const double _tmp53 = (1.0/23000000000000.0)*left_wheel_dot;
    const double _tmp54 = _tmp52*wrist_2_dot;
    const double _tmp55 = (1.0/23000000000000.0)*right_wheel_dot;
    const double _tmp56 = (1.0/5000000000000.0)*shoulder_pan_dot;
    const double _tmp57 = _tmp27*m_wrist_3_link;
    const double _tmp58 = 51655237500*_tmp41*_tmp57;
    const double _tmp59 = 51655237500*_tmp16;
    const double _tmp60 = _tmp460*_tmp59;
    const double _tmp61 = _tmp461*_tmp59;
    const double _tmp62 = _tmp26*m_wrist_3_link;
    const double _tmp63 = _tmp21*_tmp22;
    const double _tmp64 = 51655237500*_tmp62*_tmp63;
    const double _tmp65 = _tmp0*_tmp3;
    const double _tmp66 = _tmp50*_tmp65;
    const double _tmp67 = 83427634273*_tmp65;
    const double _tmp68 = _tmp25*_tmp67;
    const double _tmp69 = _tmp29*_tmp67;
    const double _tmp70 = _tmp31*_tmp67;
    const double _tmp71 = 83427634273*_tmp6;
    const double _tmp72 = _tmp21*_tmp71;
    const double _tmp73 = _tmp463*_tmp72;
    const double _tmp74 = _tmp15*_tmp71;
    const double _tmp75 = _tmp460*_tmp74;
    const double _tmp76 = _tmp461*_tmp74;
    const double _tmp77 = _tmp462*_tmp72;
    const double _tmp78 = _tmp65*_tmp9;
    const double _tmp79 = _tmp33*_tmp78;
    const double _tmp80 = _tmp25*_tmp78;
    const double _tmp81 = _tmp29*_tmp78;
    const double _tmp82 = _tmp31*_tmp78;
    const double _tmp469 = _tmp58 + _tmp60 + _tmp61 - _tmp64 + _tmp66 - _tmp68 - _tmp69 - _tmp70 - _tmp73 - _tmp75 - _tmp76 + _tmp77 - _tmp79 + _tmp80 + _tmp81 + _tmp82;
    const double _tmp84 = 345489260375*_tmp461;
    const double _tmp85 = 345489260375*_tmp460;
    const double _tmp86 = _tmp27*_tmp62;
    const double _tmp87 = 214070437500*_tmp86;
    const double _tmp88 = 214070437500*_tmp460*m_wrist_3_link;
    const double _tmp90 = -_tmp469 + _tmp84 + _tmp85 + _tmp87 + _tmp88;
    const double _tmp91 = 1998913813750*_tmp27;
    const double _tmp92 = 231943750000*_tmp57;
    const double _tmp93 = _tmp90 + _tmp91 + _tmp92;
    const double _tmp94 = nhgen_cos(shoulder_pan);
    const double _tmp95 = _tmp22*_tmp94;
    const double _tmp96 = _tmp62*_tmp95;
    const double _tmp470 = 108847500000*_tmp21;
    const double _tmp98 = _tmp470*_tmp96;
    const double _tmp472 = 108847500000*_tmp460 + 108847500000*_tmp461;
    const double _tmp473 = _tmp94*m_wrist_3_link;
    const double _tmp99 = -_tmp473*(_tmp15*_tmp472 + _tmp463*_tmp470) + _tmp98;
    const double _tmp100 = nhgen_sin(shoulder_pan);
    const double _tmp101 = _tmp100*_tmp22;
    const double _tmp102 = _tmp101*_tmp62;
    const double _tmp103 = 70987500000*_tmp21;
    const double _tmp104 = _tmp102*_tmp103;
    const double _tmp105 = _tmp100*_tmp461;
    const double _tmp106 = 70987500000*_tmp16;
    const double _tmp107 = _tmp105*_tmp106;
    const double _tmp108 = _tmp101*_tmp23;
    const double _tmp109 = _tmp106*_tmp108;
    const double _tmp110 = _tmp100*m_wrist_3_link;
    const double _tmp111 = _tmp110*_tmp463;
    const double _tmp112 = _tmp103*_tmp111;
    const double _tmp113 = -_tmp104 + _tmp107 + _tmp109 + _tmp112;
    const double _tmp114 = _tmp113 - _tmp469;
    const double _tmp115 = _tmp461*_tmp94;
    const double _tmp116 = 108847500000*_tmp16;
    const double _tmp117 = _tmp23*_tmp95;
    const double _tmp119 = _tmp463*_tmp473;
    const double _tmp120 = _tmp116*(_tmp115 + _tmp117) + _tmp119*_tmp470 - _tmp98;
    const double _tmp121 = 1753813825000*_tmp115;
    const double _tmp122 = 1753813825000*_tmp117;
    const double _tmp123 = _tmp27*_tmp94;
    const double _tmp124 = _tmp123*_tmp62;
    const double _tmp125 = 451087500000*_tmp124;
    const double _tmp126 = 451087500000*_tmp460*_tmp473;
    const double _tmp474 = _tmp121 + _tmp122 + _tmp125 + _tmp126;
    const double _tmp127 = _tmp474 + _tmp99;
    const double _tmp128 = 1143791625000*_tmp105;
    const double _tmp130 = 1143791625000*_tmp108;
    const double _tmp132 = _tmp100*_tmp27;
    const double _tmp133 = _tmp132*_tmp62;
    const double _tmp134 = 294187500000*_tmp133;
    const double _tmp136 = 294187500000*_tmp110*_tmp460;
    const double _tmp475 = _tmp113 - _tmp128 - _tmp130 - _tmp134 - _tmp136;
    const double _tmp138 = _tmp475 + _tmp90;
    const double _tmp139 = (1.0/23000000000000.0)*elbow_dot;
    const double _tmp140 = 3264798750000*_tmp132;
    const double _tmp141 = 318750000000*_tmp110*_tmp27;
    const double _tmp142 = 5006024750000*_tmp123 + _tmp127 + 488750000000*_tmp27*_tmp473;
    const double _tmp143 = (_tmp26*_tmp26);
    const double _tmp144 = 1730760784965*_tmp143;
    const double _tmp145 = 873662037500*m_wrist_3_link;
    const double _tmp146 = (_tmp21*_tmp21);
    const double _tmp147 = 1082472444690*_tmp146;
    const double _tmp148 = (_tmp22*_tmp22);
    const double _tmp149 = 6874639719585*_tmp148;
    const double _tmp150 = 2164944889380*_tmp146;
    const double _tmp151 = _tmp143*_tmp150;
    const double _tmp152 = _tmp148*_tmp150;
    const double _tmp153 = _tmp143*_tmp466;
    const double _tmp154 = _tmp12*_tmp143;
    const double _tmp155 = _tmp12*_tmp148;
    const double _tmp156 = _tmp12*_tmp146;
    const double _tmp157 = _tmp146*_tmp458;
    const double _tmp158 = _tmp143*_tmp9;
    const double _tmp159 = _tmp148*_tmp9;
    const double _tmp160 = _tmp146*_tmp9;
    const double _tmp161 = _tmp148*m_wrist_3_link;
    const double _tmp162 = 89031575000*_tmp161;
    const double _tmp163 = _tmp143*_tmp148;
    const double _tmp164 = 3461521569930*_tmp163;
    const double _tmp476 = _tmp148*_tmp26;
    const double _tmp165 = 6481485875000*_tmp476;
    const double _tmp166 = _tmp27*_tmp460;
    const double _tmp167 = 6481485875000*_tmp166;
    const double _tmp168 = 166855268546*_tmp8;
    const double _tmp169 = _tmp163*_tmp168;
    const double _tmp170 = _tmp146*_tmp168;
    const double _tmp171 = _tmp143*_tmp170;
    const double _tmp172 = _tmp148*_tmp170;
    const double _tmp173 = _tmp13*_tmp143;
    const double _tmp174 = _tmp13*_tmp148;
    const double _tmp175 = _tmp13*_tmp146;
    const double _tmp176 = _tmp143*m_wrist_3_link;
    const double _tmp177 = 89586225000*_tmp146;
    const double _tmp178 = _tmp176*_tmp177;
    const double _tmp179 = _tmp161*_tmp177;
    const double _tmp180 = 166855268546*_tmp11;
    const double _tmp181 = _tmp163*_tmp180;
    const double _tmp182 = _tmp146*_tmp180;
    const double _tmp183 = _tmp143*_tmp182;
    const double _tmp184 = _tmp148*_tmp182;
    const double _tmp185 = _tmp143*_tmp36;
    const double _tmp186 = _tmp148*_tmp36;
    const double _tmp187 = _tmp143*_tmp161;
    const double _tmp188 = 1628186850000*_tmp187;
    const double _tmp477 = _tmp148*_tmp62;
    const double _tmp189 = 1667062500000*_tmp477;
    const double _tmp190 = _tmp146*_tmp163;
    const double _tmp191 = 4329889778760*_tmp190;
    const double _tmp192 = _tmp460*_tmp461;
    const double _tmp193 = 3461521569930*_tmp192;
    const double _tmp194 = _tmp460*_tmp57;
    const double _tmp195 = 1667062500000*_tmp194;
    const double _tmp196 = _tmp16*_tmp163;
    const double _tmp197 = 742529250000*_tmp196;
    const double _tmp199 = _tmp16*_tmp476;
    const double _tmp200 = 402262500000*_tmp199;
    const double _tmp201 = _tmp161*_tmp41;
    const double _tmp202 = 402262500000*_tmp201;
    const double _tmp203 = 333710537092*_tmp190;
    const double _tmp204 = _tmp11*_tmp203;
    const double _tmp205 = _tmp146*_tmp187;
    const double _tmp206 = 179172450000*_tmp205;
    const double _tmp207 = _tmp11*_tmp169;
    const double _tmp208 = _tmp11*_tmp171;
    const double _tmp209 = _tmp11*_tmp172;
    const double _tmp210 = _tmp203*_tmp8;
    const double _tmp211 = _tmp41*_tmp62;
    const double _tmp212 = 371264625000*_tmp211;
    const double _tmp213 = _tmp57*_tmp63;
    const double _tmp214 = 371264625000*_tmp213;
    const double _tmp215 = 2164944889380*_tmp15;
    const double _tmp216 = _tmp26*_tmp41;
    const double _tmp217 = _tmp215*_tmp216;
    const double _tmp218 = _tmp27*_tmp63;
    const double _tmp219 = _tmp215*_tmp218;
    const double _tmp220 = 4329889778760*_tmp15;
    const double _tmp221 = _tmp143*_tmp218;
    const double _tmp222 = _tmp220*_tmp221;
    const double _tmp223 = _tmp41*_tmp476;
    const double _tmp224 = _tmp220*_tmp223;
    const double _tmp225 = _tmp146*_tmp192;
    const double _tmp226 = 4329889778760*_tmp225;
    const double _tmp227 = _tmp166*_tmp62;
    const double _tmp228 = 1628186850000*_tmp227;
    const double _tmp229 = _tmp176*_tmp218;
    const double _tmp230 = 742529250000*_tmp229;
    const double _tmp232 = _tmp41*_tmp477;
    const double _tmp233 = 742529250000*_tmp232;
    const double _tmp234 = _tmp63*_tmp86;
    const double _tmp235 = 402262500000*_tmp234;
    const double _tmp236 = _tmp180*_tmp192;
    const double _tmp237 = _tmp15*_tmp180;
    const double _tmp238 = _tmp216*_tmp237;
    const double _tmp239 = _tmp218*_tmp237;
    const double _tmp240 = 166855268546*_tmp49;
    const double _tmp241 = _tmp23*_tmp26;
    const double _tmp242 = _tmp240*_tmp241;
    const double _tmp243 = _tmp22*_tmp27;
    const double _tmp244 = _tmp240*_tmp243;
    const double _tmp245 = _tmp15*_tmp21;
    const double _tmp246 = _tmp240*_tmp245;
    const double _tmp247 = _tmp40*_tmp41;
    const double _tmp248 = 89586225000*_tmp247;
    const double _tmp249 = _tmp16*_tmp218;
    const double _tmp250 = 89586225000*_tmp249;
    const double _tmp251 = _tmp168*_tmp192;
    const double _tmp252 = _tmp15*_tmp168;
    const double _tmp253 = _tmp216*_tmp252;
    const double _tmp254 = _tmp218*_tmp252;
    const double _tmp255 = _tmp204*_tmp8;
    const double _tmp256 = _tmp16*_tmp166;
    const double _tmp257 = 402262500000*_tmp256;
    const double _tmp258 = 333710537092*_tmp8;
    const double _tmp259 = _tmp15*_tmp221;
    const double _tmp260 = _tmp258*_tmp259;
    const double _tmp261 = _tmp15*_tmp223;
    const double _tmp262 = _tmp258*_tmp261;
    const double _tmp263 = _tmp225*_tmp258;
    const double _tmp264 = _tmp11*_tmp251;
    const double _tmp265 = _tmp11*_tmp253;
    const double _tmp266 = _tmp11*_tmp254;
    const double _tmp267 = _tmp16*_tmp221;
    const double _tmp268 = 179172450000*_tmp267;
    const double _tmp269 = _tmp199*_tmp41;
    const double _tmp270 = 179172450000*_tmp269;
    const double _tmp271 = _tmp146*_tmp227;
    const double _tmp272 = 179172450000*_tmp271;
    const double _tmp273 = 333710537092*_tmp11;
    const double _tmp274 = _tmp259*_tmp273;
    const double _tmp275 = 333710537092*_tmp49;
    const double _tmp276 = _tmp143*_tmp275;
    const double _tmp277 = _tmp243*_tmp276;
    const double _tmp278 = _tmp245*_tmp276;
    const double _tmp279 = _tmp261*_tmp273;
    const double _tmp280 = _tmp23*_tmp476;
    const double _tmp281 = _tmp275*_tmp280;
    const double _tmp282 = _tmp148*_tmp245;
    const double _tmp283 = _tmp275*_tmp282;
    const double _tmp284 = _tmp225*_tmp273;
    const double _tmp285 = _tmp146*_tmp275;
    const double _tmp286 = _tmp241*_tmp285;
    const double _tmp287 = _tmp243*_tmp285;
    const double _tmp288 = _tmp16*_tmp192;
    const double _tmp289 = 742529250000*_tmp288;
    const double _tmp290 = 667421074184*_tmp49;
    const double _tmp291 = _tmp163*_tmp245;
    const double _tmp292 = _tmp290*_tmp291;
    const double _tmp293 = _tmp146*_tmp290;
    const double _tmp294 = _tmp143*_tmp243;
    const double _tmp295 = _tmp293*_tmp294;
    const double _tmp296 = _tmp280*_tmp293;
    const double _tmp297 = _tmp11*_tmp260;
    const double _tmp298 = _tmp11*_tmp262;
    const double _tmp299 = _tmp11*_tmp263;
    const double _tmp300 = _tmp15*_tmp29*_tmp460;
    const double _tmp301 = _tmp290*_tmp300;
    const double _tmp302 = -_tmp144 + _tmp145 + _tmp147 + _tmp149 - _tmp151 - _tmp152 - _tmp153 - _tmp154 - _tmp155 - _tmp156 - _tmp157 + _tmp158 + _tmp159 + _tmp160 + _tmp162 + _tmp164 + _tmp165 - _tmp167 - _tmp169 - _tmp171 - _tmp172 + _tmp173 + _tmp174 + _tmp175 + _tmp178 + _tmp179 + _tmp181 + _tmp183 + _tmp184 + _tmp185 + _tmp186 + _tmp188 + _tmp189 + _tmp191 - _tmp193 - _tmp195 - _tmp197 - _tmp200 - _tmp202 - _tmp204 - _tmp206 - _tmp207 - _tmp208 - _tmp209 + _tmp210 + _tmp212 + _tmp214 + _tmp217 + _tmp219 - _tmp222 - _tmp224 - _tmp226 - _tmp228 - _tmp230 - _tmp233 - _tmp235 - _tmp236 - _tmp238 - _tmp239 - _tmp242 - _tmp244 - _tmp246 - _tmp248 - _tmp250 + _tmp251 + _tmp253 + _tmp254 + _tmp255 + _tmp257 - _tmp260 - _tmp262 - _tmp263 + _tmp264 + _tmp265 + _tmp266 + _tmp268 + _tmp270 + _tmp272 + _tmp274 + _tmp277 + _tmp278 + _tmp279 + _tmp281 + _tmp283 + _tmp284 + _tmp286 + _tmp287 + _tmp289 - _tmp292 - _tmp295 - _tmp296 - _tmp297 - _tmp298 - _tmp299 + _tmp301 - _tmp36 + _tmp459 + 4991599270617;
    const double _tmp303 = 19945065000000*_tmp100;
    const double _tmp304 = 17307607849650*_tmp143;
    const double _tmp305 = 834276342730*_tmp11;
    const double _tmp306 = 10824724446900*_tmp146;
    const double _tmp307 = 68746397195850*_tmp148;
    const double _tmp308 = 21649448893800*_tmp146;
    const double _tmp309 = _tmp143*_tmp308;
    const double _tmp310 = _tmp148*_tmp308;
    const double _tmp311 = 8140934250000*_tmp176;
    const double _tmp312 = 3712646250000*_tmp16;
    const double _tmp313 = 1637250000000*_tmp110;
    const double _tmp314 = _tmp143*_tmp305;
    const double _tmp315 = _tmp148*_tmp305;
    const double _tmp316 = _tmp146*_tmp305;
    const double _tmp317 = _tmp305*_tmp8;
    const double _tmp318 = 447931125000*_tmp146*m_wrist_3_link;
    const double _tmp319 = 834276342730*_tmp8;
    const double _tmp320 = _tmp143*_tmp319;
    const double _tmp321 = _tmp148*_tmp319;
    const double _tmp322 = _tmp146*_tmp319;
    const double _tmp323 = 890315750000*_tmp161;
    const double _tmp324 = 34615215699300*_tmp163;
    const double _tmp325 = 64814858750000*_tmp476;
    const double _tmp326 = 65295975000000*_tmp95;
    const double _tmp327 = 64814858750000*_tmp166;
    const double _tmp328 = _tmp123*_tmp23;
    const double _tmp329 = 22875832500000*_tmp328;
    const double _tmp330 = 1668552685460*_tmp8;
    const double _tmp331 = _tmp163*_tmp330;
    const double _tmp332 = _tmp146*_tmp330;
    const double _tmp333 = _tmp143*_tmp332;
    const double _tmp334 = _tmp148*_tmp332;
    const double _tmp335 = _tmp314*_tmp8;
    const double _tmp336 = _tmp315*_tmp8;
    const double _tmp337 = _tmp316*_tmp8;
    const double _tmp338 = 895862250000*_tmp146;
    const double _tmp339 = _tmp176*_tmp338;
    const double _tmp340 = _tmp161*_tmp338;
    const double _tmp341 = 1668552685460*_tmp11;
    const double _tmp342 = _tmp163*_tmp341;
    const double _tmp343 = _tmp146*_tmp341;
    const double _tmp344 = _tmp143*_tmp343;
    const double _tmp345 = _tmp148*_tmp343;
    const double _tmp346 = _tmp143*_tmp312;
    const double _tmp347 = _tmp148*_tmp312;
    const double _tmp348 = _tmp22*_tmp473;
    const double _tmp349 = 6375000000000*_tmp348;
    const double _tmp350 = 16281868500000*_tmp187;
    const double _tmp351 = 16670625000000*_tmp477;
    const double _tmp352 = _tmp26*_tmp95;
    const double _tmp353 = 22875832500000*_tmp352;
    const double _tmp354 = 43298897787600*_tmp190;
    const double _tmp355 = 34615215699300*_tmp192;
    const double _tmp356 = 16670625000000*_tmp194;
    const double _tmp357 = 7425292500000*_tmp196;
    const double _tmp358 = 5883750000000*_tmp119;
    const double _tmp359 = 4022625000000*_tmp199;
    const double _tmp360 = 4022625000000*_tmp201;
    const double _tmp361 = 3337105370920*_tmp190;
    const double _tmp362 = _tmp11*_tmp361;
    const double _tmp363 = 1791724500000*_tmp205;
    const double _tmp364 = _tmp11*_tmp331;
    const double _tmp365 = _tmp11*_tmp333;
    const double _tmp366 = _tmp11*_tmp334;
    const double _tmp367 = _tmp361*_tmp8;
    const double _tmp368 = 3712646250000*_tmp211;
    const double _tmp369 = 3712646250000*_tmp213;
    const double _tmp370 = 5883750000000*_tmp96;
    const double _tmp371 = 21649448893800*_tmp15;
    const double _tmp372 = _tmp216*_tmp371;
    const double _tmp373 = _tmp218*_tmp371;
    const double _tmp374 = 43298897787600*_tmp15;
    const double _tmp375 = _tmp221*_tmp374;
    const double _tmp376 = _tmp223*_tmp374;
    const double _tmp377 = 43298897787600*_tmp225;
    const double _tmp378 = 16281868500000*_tmp227;
    const double _tmp379 = 7425292500000*_tmp229;
    const double _tmp380 = 7425292500000*_tmp232;
    const double _tmp381 = 4022625000000*_tmp234;
    const double _tmp382 = _tmp192*_tmp341;
    const double _tmp383 = _tmp15*_tmp341;
    const double _tmp384 = _tmp216*_tmp383;
    const double _tmp385 = _tmp218*_tmp383;
    const double _tmp386 = 1668552685460*_tmp49;
    const double _tmp387 = _tmp241*_tmp386;
    const double _tmp388 = _tmp243*_tmp386;
    const double _tmp389 = _tmp245*_tmp386;
    const double _tmp390 = _tmp40*_tmp95;
    const double _tmp391 = 1419750000000*_tmp390;
    const double _tmp392 = _tmp124*_tmp21;
    const double _tmp393 = 1419750000000*_tmp392;
    const double _tmp394 = _tmp25*_tmp473;
    const double _tmp395 = 1419750000000*_tmp394;
    const double _tmp396 = 895862250000*_tmp247;
    const double _tmp397 = 895862250000*_tmp249;
    const double _tmp398 = _tmp16*_tmp328;
    const double _tmp399 = 1419750000000*_tmp398;
    const double _tmp400 = _tmp192*_tmp330;
    const double _tmp401 = _tmp15*_tmp330;
    const double _tmp402 = _tmp216*_tmp401;
    const double _tmp403 = _tmp218*_tmp401;
    const double _tmp404 = _tmp362*_tmp8;
    const double _tmp405 = 4022625000000*_tmp256;
    const double _tmp406 = 3337105370920*_tmp8;
    const double _tmp407 = _tmp259*_tmp406;
    const double _tmp408 = _tmp261*_tmp406;
    const double _tmp409 = _tmp225*_tmp406;
    const double _tmp410 = _tmp11*_tmp400;
    const double _tmp411 = _tmp11*_tmp402;
    const double _tmp412 = _tmp11*_tmp403;
    const double _tmp413 = 1791724500000*_tmp267;
    const double _tmp414 = 1791724500000*_tmp269;
    const double _tmp415 = 1791724500000*_tmp271;
    const double _tmp416 = 3337105370920*_tmp11;
    const double _tmp417 = _tmp259*_tmp416;
    const double _tmp418 = 3337105370920*_tmp49;
    const double _tmp419 = _tmp143*_tmp418;
    const double _tmp420 = _tmp243*_tmp419;
    const double _tmp421 = _tmp245*_tmp419;
    const double _tmp422 = _tmp261*_tmp416;
    const double _tmp423 = _tmp280*_tmp418;
    const double _tmp424 = _tmp282*_tmp418;
    const double _tmp425 = _tmp225*_tmp416;
    const double _tmp426 = _tmp146*_tmp418;
    const double _tmp427 = _tmp241*_tmp426;
    const double _tmp428 = _tmp243*_tmp426;
    const double _tmp429 = 7425292500000*_tmp288;
    const double _tmp430 = 6674210741840*_tmp49;
    const double _tmp431 = _tmp291*_tmp430;
    const double _tmp432 = _tmp146*_tmp430;
    const double _tmp433 = _tmp294*_tmp432;
    const double _tmp434 = _tmp280*_tmp432;
    const double _tmp435 = _tmp11*_tmp407;
    const double _tmp436 = _tmp11*_tmp408;
    const double _tmp437 = _tmp11*_tmp409;
    const double _tmp438 = _tmp300*_tmp430;
    const double _tmp478 = _tmp303 + _tmp304 - _tmp305 - _tmp306 - _tmp307 + _tmp309 + _tmp310 + _tmp311 + _tmp312 + _tmp313 + _tmp314 + _tmp315 + _tmp316 + _tmp317 + _tmp318 - _tmp320 - _tmp321 - _tmp322 - _tmp323 - _tmp324 - _tmp325 - _tmp326 + _tmp327 + _tmp329 + _tmp331 + _tmp333 + _tmp334 - _tmp335 - _tmp336 - _tmp337 - _tmp339 - _tmp340 - _tmp342 - _tmp344 - _tmp345 - _tmp346 - _tmp347 - _tmp349 - _tmp350 - _tmp351 - _tmp353 - _tmp354 + _tmp355 + _tmp356 + _tmp357 + _tmp358 + _tmp359 + _tmp360 + _tmp362 + _tmp363 + _tmp364 + _tmp365 + _tmp366 - _tmp367 - _tmp368 - _tmp369 - _tmp370 - _tmp372 - _tmp373 + _tmp375 + _tmp376 + _tmp377 + _tmp378 + _tmp379 + _tmp380 + _tmp381 + _tmp382 + _tmp384 + _tmp385 + _tmp387 + _tmp388 + _tmp389 + _tmp391 + _tmp393 + _tmp395 + _tmp396 + _tmp397 - _tmp399 - _tmp400 - _tmp402 - _tmp403 - _tmp404 - _tmp405 + _tmp407 + _tmp408 + _tmp409 - _tmp410 - _tmp411 - _tmp412 - _tmp413 - _tmp414 - _tmp415 - _tmp417 - _tmp420 - _tmp421 - _tmp422 - _tmp423 - _tmp424 - _tmp425 - _tmp427 - _tmp428 - _tmp429 + _tmp431 + _tmp433 + _tmp434 + _tmp435 + _tmp436 + _tmp437 - _tmp438;
    const double _tmp440 = 997253250000*_tmp100;
    const double _tmp441 = 81862500000*_tmp110;
    const double _tmp442 = 3264798750000*_tmp95;
    const double _tmp443 = 1143791625000*_tmp328;
    const double _tmp444 = 318750000000*_tmp348;
    const double _tmp445 = 1143791625000*_tmp352;
    const double _tmp446 = 294187500000*_tmp119;
    const double _tmp447 = 294187500000*_tmp96;
    const double _tmp448 = 70987500000*_tmp390;
    const double _tmp449 = 70987500000*_tmp392;
    const double _tmp450 = 70987500000*_tmp394;
    const double _tmp451 = 70987500000*_tmp398;
    const double _tmp452 = _tmp110*_tmp22;
    const double _tmp453 = _tmp101*_tmp26;
    const double _tmp454 = _tmp132*_tmp23;
    const double _tmp455 = _tmp16*_tmp454;
    const double _tmp456 = -_tmp100*(1753813825000*_tmp463 + m_wrist_3_link*(108847500000*_tmp15*_tmp462 + _tmp21*_tmp472 + 451087500000*_tmp463)) + 5006024750000*_tmp101 + 451087500000*_tmp102 + 488750000000*_tmp452 + 1753813825000*_tmp453 + 108847500000*_tmp455 + 125522500000*_tmp473 + 1529121650000*_tmp94;
    const double _tmp457 = _tmp101*(100120495000000 - 2176950000000*_tmp40) + 9021750000000*_tmp102 - 2176950000000*_tmp110*_tmp25 - 9021750000000*_tmp111 - 2176950000000*_tmp133*_tmp21 + 9775000000000*_tmp452 + 35076276500000*_tmp453 - 35076276500000*_tmp454 + 2176950000000*_tmp455 + 2510450000000*_tmp473 + 30582433000000*_tmp94;
    const double _tmp479 = _tmp2 + _tmp7;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = _tmp54*(_tmp55 + _tmp56) + elbow_dot*(-1.0/10000000000000.0*_tmp38*elbow_dot + _tmp479) + left_wheel_dot*(_tmp139*(-_tmp127 - _tmp138) + _tmp34*_tmp35 + (1.0/2116000000000000.0)*left_wheel_dot*(_tmp457 - _tmp478 + 12506620375000*m_wrist_3_link + 243581279372853) + (1.0/1058000000000000.0)*right_wheel_dot*(_tmp478 - 7216620375000*m_wrist_3_link - 11847539372853)) + right_wheel_dot*(_tmp139*(_tmp120 + _tmp138 - _tmp474) - _tmp34*_tmp35 + (1.0/2116000000000000.0)*right_wheel_dot*(-_tmp457 - _tmp478 + 12506620375000*m_wrist_3_link + 243581279372853)) + shoulder_lift_dot*(_tmp20*(_tmp26*(833531250000*m_wrist_3_link + 3240742937500) - _tmp38 - _tmp43) + _tmp479 + _tmp53*(_tmp140 + _tmp141 - _tmp142 - _tmp475 - _tmp93) + _tmp55*(-_tmp104 + _tmp107 + _tmp109 + _tmp112 - _tmp128 - _tmp130 - _tmp134 - _tmp136 - _tmp140 - _tmp141 - _tmp142 - _tmp469 + _tmp84 + _tmp85 + _tmp87 + _tmp88 + _tmp91 + _tmp92) + (1.0/10000000000000.0)*shoulder_lift_dot*(_tmp26*(1667062500000*m_wrist_3_link + 6481485875000) - _tmp37 - 402262500000*_tmp40 - 402262500000*_tmp42 + 1717218425000*m_wrist_3_link + 12795483289515)) + shoulder_pan_dot*(-_tmp1*_tmp3*_tmp34 + _tmp20*_tmp90 + (1.0/10000000000000.0)*_tmp302*shoulder_pan_dot + _tmp44*_tmp93 + _tmp53*(-_tmp302 + _tmp440 + _tmp441 - _tmp442 + _tmp443 - _tmp444 - _tmp445 + _tmp446 - _tmp447 + _tmp448 + _tmp449 + _tmp450 - _tmp451 - _tmp456) + _tmp55*(-_tmp144 + _tmp145 + _tmp147 + _tmp149 - _tmp151 - _tmp152 - _tmp153 - _tmp154 - _tmp155 - _tmp156 - _tmp157 + _tmp158 + _tmp159 + _tmp160 + _tmp162 + _tmp164 + _tmp165 - _tmp167 - _tmp169 - _tmp171 - _tmp172 + _tmp173 + _tmp174 + _tmp175 + _tmp178 + _tmp179 + _tmp181 + _tmp183 + _tmp184 + _tmp185 + _tmp186 + _tmp188 + _tmp189 + _tmp191 - _tmp193 - _tmp195 - _tmp197 - _tmp200 - _tmp202 - _tmp204 - _tmp206 - _tmp207 - _tmp208 - _tmp209 + _tmp210 + _tmp212 + _tmp214 + _tmp217 + _tmp219 - _tmp222 - _tmp224 - _tmp226 - _tmp228 - _tmp230 - _tmp233 - _tmp235 - _tmp236 - _tmp238 - _tmp239 - _tmp242 - _tmp244 - _tmp246 - _tmp248 - _tmp250 + _tmp251 + _tmp253 + _tmp254 + _tmp255 + _tmp257 - _tmp260 - _tmp262 - _tmp263 + _tmp264 + _tmp265 + _tmp266 + _tmp268 + _tmp270 + _tmp272 + _tmp274 + _tmp277 + _tmp278 + _tmp279 + _tmp281 + _tmp283 + _tmp284 + _tmp286 + _tmp287 + _tmp289 - _tmp292 - _tmp295 - _tmp296 - _tmp297 - _tmp298 - _tmp299 + _tmp301 - _tmp36 - _tmp440 - _tmp441 + _tmp442 - _tmp443 + _tmp444 + _tmp445 - _tmp446 + _tmp447 - _tmp448 - _tmp449 - _tmp450 + _tmp451 - _tmp456 + _tmp459 + 4991599270617)) + wrist_1_dot*(-_tmp19*_tmp20 + _tmp44*(-_tmp19 - _tmp43) - _tmp469*_tmp56 + _tmp479 + _tmp53*(-_tmp114 - _tmp99) + _tmp55*(_tmp114 + _tmp120) + (1.0/10000000000000.0)*wrist_1_dot*(_tmp458 - _tmp459 - _tmp9 + 1280837555310)) + wrist_2_dot*(-_tmp52*_tmp53 + (1.0/10000000000000.0)*wrist_2_dot*(_tmp9 + 1182782365727)) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 1040 */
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
    0, {1, 1}, 1, 1040,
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
    /* Intermediate terms (732) */
    const double _tmp0 = -5.0/23.0*left_wheel_dot + (5.0/23.0)*right_wheel_dot;
    const double _tmp1 = nhgen_sin(yaw);
    const double _tmp2 = (1.0/20.0)*_tmp1;
    const double _tmp587 = left_wheel_dot + right_wheel_dot;
    const double _tmp3 = _tmp2*_tmp587;
    const double _tmp4 = nhgen_cos(yaw);
    const double _tmp5 = (1.0/20.0)*_tmp4;
    const double _tmp6 = _tmp5*_tmp587;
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
    const double _tmp80 = (_tmp29*_tmp29);
    const double _tmp81 = (346152156993.0/21160000000000.0)*_tmp80;
    const double _tmp82 = (3989013.0/211600000.0)*_tmp20;
    const double _tmp83 = (_tmp45*_tmp45);
    const double _tmp84 = (83427634273.0/105800000000000.0)*_tmp83;
    const double _tmp85 = (_tmp39*_tmp39);
    const double _tmp86 = (108247244469.0/10580000000000.0)*_tmp85;
    const double _tmp87 = (_tmp21*_tmp21);
    const double _tmp88 = (1374927943917.0/21160000000000.0)*_tmp87;
    const double _tmp89 = (108247244469.0/5290000000000.0)*_tmp85;
    const double _tmp90 = _tmp80*_tmp89;
    const double _tmp91 = _tmp87*_tmp89;
    const double _tmp92 = _tmp80*_tmp84;
    const double _tmp93 = _tmp84*_tmp87;
    const double _tmp94 = _tmp84*_tmp85;
    const double _tmp95 = (_tmp51*_tmp51);
    const double _tmp96 = _tmp84*_tmp95;
    const double _tmp97 = _tmp80*m_wrist_3_link;
    const double _tmp98 = (32563737.0/4232000000.0)*_tmp97;
    const double _tmp99 = _tmp85*m_wrist_3_link;
    const double _tmp100 = (3583449.0/8464000000.0)*_tmp99;
    const double _tmp101 = _tmp38*m_wrist_3_link;
    const double _tmp102 = (2970117.0/846400000.0)*_tmp101;
    const double _tmp103 = _tmp20*m_wrist_3_link;
    const double _tmp104 = (6549.0/4232000.0)*_tmp103;
    const double _tmp105 = _tmp19*_tmp21;
    const double _tmp106 = (2611839.0/42320000.0)*_tmp105;
    const double _tmp107 = _tmp87*m_wrist_3_link;
    const double _tmp108 = (3561263.0/4232000000.0)*_tmp107;
    const double _tmp109 = _tmp29*_tmp87;
    const double _tmp110 = (51851887.0/846400000.0)*_tmp109;
    const double _tmp111 = (83427634273.0/105800000000000.0)*_tmp95;
    const double _tmp112 = _tmp111*_tmp80;
    const double _tmp113 = _tmp111*_tmp87;
    const double _tmp114 = _tmp111*_tmp85;
    const double _tmp115 = _tmp80*_tmp87;
    const double _tmp116 = (346152156993.0/10580000000000.0)*_tmp115;
    const double _tmp117 = (83427634273.0/52900000000000.0)*_tmp95;
    const double _tmp118 = _tmp115*_tmp117;
    const double _tmp119 = _tmp117*_tmp85;
    const double _tmp120 = _tmp119*_tmp80;
    const double _tmp121 = _tmp119*_tmp87;
    const double _tmp588 = _tmp21*_tmp30;
    const double _tmp123 = _tmp23*_tmp588;
    const double _tmp124 = (51851887.0/846400000.0)*_tmp123;
    const double _tmp125 = _tmp19*_tmp23;
    const double _tmp126 = _tmp125*_tmp30;
    const double _tmp127 = (9150333.0/423200000.0)*_tmp126;
    const double _tmp589 = _tmp19*m_wrist_3_link;
    const double _tmp129 = _tmp21*_tmp589;
    const double _tmp130 = (51.0/8464.0)*_tmp129;
    const double _tmp131 = _tmp107*_tmp29;
    const double _tmp132 = (26673.0/1692800.0)*_tmp131;
    const double _tmp133 = _tmp38*_tmp97;
    const double _tmp134 = (2970117.0/846400000.0)*_tmp133;
    const double _tmp135 = _tmp102*_tmp87;
    const double _tmp136 = _tmp85*_tmp97;
    const double _tmp137 = (3583449.0/4232000000.0)*_tmp136;
    const double _tmp138 = _tmp87*_tmp99;
    const double _tmp139 = (3583449.0/4232000000.0)*_tmp138;
    const double _tmp140 = _tmp105*_tmp29;
    const double _tmp141 = (9150333.0/423200000.0)*_tmp140;
    const double _tmp142 = _tmp87*_tmp97;
    const double _tmp143 = (32563737.0/2116000000.0)*_tmp142;
    const double _tmp144 = (83427634273.0/52900000000000.0)*_tmp83;
    const double _tmp145 = _tmp115*_tmp144;
    const double _tmp146 = _tmp144*_tmp85;
    const double _tmp147 = _tmp146*_tmp80;
    const double _tmp148 = _tmp146*_tmp87;
    const double _tmp149 = _tmp92*_tmp95;
    const double _tmp150 = _tmp93*_tmp95;
    const double _tmp151 = _tmp94*_tmp95;
    const double _tmp152 = _tmp115*_tmp85;
    const double _tmp153 = (108247244469.0/2645000000000.0)*_tmp152;
    const double _tmp154 = _tmp23*_tmp29;
    const double _tmp155 = _tmp154*_tmp588;
    const double _tmp156 = (346152156993.0/10580000000000.0)*_tmp155;
    const double _tmp157 = (83427634273.0/26450000000000.0)*_tmp152;
    const double _tmp158 = _tmp157*_tmp83;
    const double _tmp159 = _tmp118*_tmp83;
    const double _tmp160 = _tmp120*_tmp83;
    const double _tmp161 = _tmp121*_tmp83;
    const double _tmp162 = _tmp136*_tmp87;
    const double _tmp163 = (3583449.0/2116000000.0)*_tmp162;
    const double _tmp164 = _tmp133*_tmp87;
    const double _tmp165 = (2970117.0/423200000.0)*_tmp164;
    const double _tmp166 = _tmp101*_tmp109;
    const double _tmp167 = (32181.0/8464000.0)*_tmp166;
    const double _tmp590 = _tmp30*_tmp39;
    const double _tmp169 = _tmp107*_tmp590;
    const double _tmp170 = (32181.0/8464000.0)*_tmp169;
    const double _tmp171 = _tmp23*m_wrist_3_link;
    const double _tmp172 = _tmp171*_tmp588;
    const double _tmp173 = (26673.0/1692800.0)*_tmp172;
    const double _tmp591 = _tmp23*_tmp30;
    const double _tmp175 = (4707.0/846400.0)*_tmp589;
    const double _tmp176 = _tmp175*_tmp591;
    const double _tmp592 = _tmp21*_tmp29;
    const double _tmp178 = _tmp175*_tmp592;
    const double _tmp593 = _tmp29*_tmp590;
    const double _tmp179 = _tmp593*m_wrist_3_link;
    const double _tmp180 = (2970117.0/846400000.0)*_tmp179;
    const double _tmp181 = _tmp21*_tmp39;
    const double _tmp182 = _tmp171*_tmp181;
    const double _tmp183 = (2970117.0/846400000.0)*_tmp182;
    const double _tmp184 = _tmp157*_tmp95;
    const double _tmp185 = (108247244469.0/5290000000000.0)*_tmp38;
    const double _tmp187 = _tmp185*_tmp593;
    const double _tmp188 = _tmp181*_tmp23;
    const double _tmp189 = _tmp185*_tmp188;
    const double _tmp190 = (108247244469.0/2645000000000.0)*_tmp38;
    const double _tmp191 = _tmp188*_tmp80;
    const double _tmp192 = _tmp190*_tmp191;
    const double _tmp193 = _tmp109*_tmp590;
    const double _tmp194 = _tmp190*_tmp193;
    const double _tmp195 = _tmp155*_tmp85;
    const double _tmp196 = (108247244469.0/2645000000000.0)*_tmp195;
    const double _tmp197 = _tmp144*_tmp155;
    const double _tmp198 = _tmp144*_tmp38;
    const double _tmp199 = _tmp198*_tmp593;
    const double _tmp200 = _tmp188*_tmp198;
    const double _tmp594 = _tmp51*_tmp52;
    const double _tmp202 = _tmp45*_tmp594;
    const double _tmp203 = (83427634273.0/52900000000000.0)*_tmp202;
    const double _tmp204 = _tmp29*_tmp30;
    const double _tmp205 = _tmp203*_tmp204;
    const double _tmp206 = _tmp21*_tmp23;
    const double _tmp207 = _tmp203*_tmp206;
    const double _tmp208 = _tmp38*_tmp39;
    const double _tmp209 = _tmp203*_tmp208;
    const double _tmp210 = _tmp155*m_wrist_3_link;
    const double _tmp211 = (32563737.0/2116000000.0)*_tmp210;
    const double _tmp212 = _tmp101*_tmp29;
    const double _tmp213 = _tmp212*_tmp590;
    const double _tmp214 = (3583449.0/4232000000.0)*_tmp213;
    const double _tmp215 = _tmp101*_tmp188;
    const double _tmp216 = (3583449.0/4232000000.0)*_tmp215;
    const double _tmp217 = _tmp188*_tmp97;
    const double _tmp218 = (2970117.0/423200000.0)*_tmp217;
    const double _tmp219 = _tmp131*_tmp590;
    const double _tmp220 = (2970117.0/423200000.0)*_tmp219;
    const double _tmp221 = _tmp154*_tmp39;
    const double _tmp222 = _tmp21*_tmp221;
    const double _tmp223 = _tmp222*m_wrist_3_link;
    const double _tmp224 = (32181.0/8464000.0)*_tmp223;
    const double _tmp225 = (5679.0/4232000.0)*_tmp101;
    const double _tmp226 = _tmp140*_tmp225;
    const double _tmp227 = (5679.0/4232000.0)*_tmp589;
    const double _tmp228 = _tmp221*_tmp227;
    const double _tmp229 = _tmp39*_tmp588;
    const double _tmp230 = _tmp227*_tmp229;
    const double _tmp231 = _tmp126*_tmp225;
    const double _tmp232 = _tmp101*_tmp123;
    const double _tmp233 = (32181.0/8464000.0)*_tmp232;
    const double _tmp234 = _tmp158*_tmp95;
    const double _tmp235 = _tmp117*_tmp155;
    const double _tmp236 = _tmp117*_tmp38;
    const double _tmp237 = _tmp236*_tmp593;
    const double _tmp238 = _tmp188*_tmp236;
    const double _tmp239 = (83427634273.0/26450000000000.0)*_tmp95;
    const double _tmp240 = _tmp191*_tmp38;
    const double _tmp241 = _tmp239*_tmp240;
    const double _tmp242 = _tmp193*_tmp38;
    const double _tmp243 = _tmp239*_tmp242;
    const double _tmp244 = _tmp195*_tmp239;
    const double _tmp245 = _tmp101*_tmp155;
    const double _tmp246 = (2970117.0/423200000.0)*_tmp245;
    const double _tmp247 = _tmp133*_tmp188;
    const double _tmp248 = (3583449.0/2116000000.0)*_tmp247;
    const double _tmp249 = _tmp166*_tmp590;
    const double _tmp250 = (3583449.0/2116000000.0)*_tmp249;
    const double _tmp251 = _tmp155*_tmp99;
    const double _tmp252 = (3583449.0/2116000000.0)*_tmp251;
    const double _tmp253 = (83427634273.0/26450000000000.0)*_tmp83;
    const double _tmp254 = _tmp240*_tmp253;
    const double _tmp255 = (83427634273.0/26450000000000.0)*_tmp202;
    const double _tmp256 = _tmp255*_tmp80;
    const double _tmp257 = _tmp206*_tmp256;
    const double _tmp258 = _tmp208*_tmp256;
    const double _tmp259 = _tmp242*_tmp253;
    const double _tmp260 = _tmp109*_tmp30;
    const double _tmp261 = _tmp255*_tmp260;
    const double _tmp262 = _tmp208*_tmp87;
    const double _tmp263 = _tmp255*_tmp262;
    const double _tmp264 = _tmp195*_tmp253;
    const double _tmp265 = _tmp255*_tmp85;
    const double _tmp266 = _tmp204*_tmp265;
    const double _tmp267 = _tmp206*_tmp265;
    const double _tmp268 = _tmp235*_tmp83;
    const double _tmp269 = _tmp237*_tmp83;
    const double _tmp270 = _tmp238*_tmp83;
    const double _tmp271 = (83427634273.0/13225000000000.0)*_tmp202;
    const double _tmp272 = _tmp115*_tmp208;
    const double _tmp273 = _tmp271*_tmp272;
    const double _tmp274 = _tmp271*_tmp85;
    const double _tmp275 = _tmp206*_tmp80;
    const double _tmp276 = _tmp274*_tmp275;
    const double _tmp277 = _tmp260*_tmp274;
    const double _tmp278 = _tmp241*_tmp83;
    const double _tmp279 = _tmp243*_tmp83;
    const double _tmp280 = _tmp244*_tmp83;
    const double _tmp281 = _tmp38*_tmp588;
    const double _tmp282 = _tmp221*_tmp281;
    const double _tmp283 = _tmp271*_tmp282;
    const double _tmp595 = _tmp100 + _tmp102 + _tmp104 - _tmp106 - _tmp108 - _tmp110 - _tmp112 - _tmp113 - _tmp114 - _tmp116 + _tmp118 + _tmp120 + _tmp121 + _tmp124 + _tmp127 - _tmp130 - _tmp132 - _tmp134 - _tmp135 - _tmp137 - _tmp139 - _tmp141 - _tmp143 - _tmp145 - _tmp147 - _tmp148 - _tmp149 - _tmp150 - _tmp151 - _tmp153 + _tmp156 + _tmp158 + _tmp159 + _tmp160 + _tmp161 + _tmp163 + _tmp165 + _tmp167 + _tmp170 + _tmp173 + _tmp176 - _tmp178 - _tmp180 - _tmp183 - _tmp184 - _tmp187 - _tmp189 + _tmp192 + _tmp194 + _tmp196 + _tmp197 + _tmp199 + _tmp200 + _tmp205 + _tmp207 + _tmp209 + _tmp211 + _tmp214 + _tmp216 + _tmp218 + _tmp220 + _tmp224 + _tmp226 + _tmp228 + _tmp230 - _tmp231 - _tmp233 - _tmp234 - _tmp235 - _tmp237 - _tmp238 + _tmp241 + _tmp243 + _tmp244 - _tmp246 - _tmp248 - _tmp250 - _tmp252 - _tmp254 - _tmp257 - _tmp258 - _tmp259 - _tmp261 - _tmp263 - _tmp264 - _tmp266 - _tmp267 - _tmp268 - _tmp269 - _tmp270 + _tmp273 + _tmp276 + _tmp277 + _tmp278 + _tmp279 + _tmp280 - _tmp283 + _tmp81 + _tmp82 - _tmp84 - _tmp86 - _tmp88 + _tmp90 + _tmp91 + _tmp92 + _tmp93 + _tmp94 + _tmp96 + _tmp98;
    const double _tmp285 = _tmp20*_tmp21;
    const double _tmp286 = _tmp20*_tmp23;
    const double _tmp287 = _tmp286*_tmp30;
    const double _tmp288 = _tmp103*_tmp21;
    const double _tmp289 = _tmp285*_tmp29;
    const double _tmp290 = (1569.0/184000.0)*_tmp103;
    const double _tmp291 = (1893.0/920000.0)*_tmp101;
    const double _tmp292 = (1893.0/920000.0)*_tmp103;
    const double _tmp596 = _tmp291 - 3050111.0/92000000.0;
    const double _tmp597 = _tmp221 + _tmp229;
    const double _tmp598 = _tmp591 - _tmp592;
    const double _tmp293 = (1329671.0/46000000.0)*_tmp19 + (870613.0/9200000.0)*_tmp285 + _tmp287*_tmp596 + (17.0/1840.0)*_tmp288 - _tmp289*_tmp596 - _tmp290*_tmp598 - _tmp292*_tmp597 + (2183.0/920000.0)*_tmp589;
    const double _tmp294 = _tmp595 - 57732963.0/8464000000.0*m_wrist_3_link - 11847539372853.0/1058000000000000.0;
    const double _tmp295 = (346152156993.0/4600000000000.0)*_tmp80;
    const double _tmp296 = (3989013.0/92000000.0)*_tmp20;
    const double _tmp297 = (69892963.0/1840000000.0)*m_wrist_3_link;
    const double _tmp298 = (83427634273.0/23000000000000.0)*_tmp83;
    const double _tmp299 = (108247244469.0/2300000000000.0)*_tmp85;
    const double _tmp300 = (1374927943917.0/4600000000000.0)*_tmp87;
    const double _tmp301 = (108247244469.0/1150000000000.0)*_tmp85;
    const double _tmp302 = _tmp301*_tmp80;
    const double _tmp303 = _tmp301*_tmp87;
    const double _tmp304 = _tmp298*_tmp80;
    const double _tmp305 = _tmp298*_tmp87;
    const double _tmp306 = _tmp298*_tmp85;
    const double _tmp307 = _tmp298*_tmp95;
    const double _tmp308 = (32563737.0/920000000.0)*_tmp97;
    const double _tmp309 = (3583449.0/1840000000.0)*_tmp99;
    const double _tmp310 = (2970117.0/184000000.0)*_tmp101;
    const double _tmp311 = (6549.0/1840000.0)*_tmp103;
    const double _tmp312 = (2611839.0/18400000.0)*_tmp105;
    const double _tmp313 = (3561263.0/920000000.0)*_tmp107;
    const double _tmp314 = (51851887.0/184000000.0)*_tmp109;
    const double _tmp599 = (83427634273.0/23000000000000.0)*_tmp95;
    const double _tmp316 = _tmp599*_tmp80;
    const double _tmp317 = _tmp599*_tmp87;
    const double _tmp318 = _tmp599*_tmp85;
    const double _tmp319 = (346152156993.0/2300000000000.0)*_tmp115;
    const double _tmp320 = (83427634273.0/11500000000000.0)*_tmp95;
    const double _tmp321 = _tmp115*_tmp320;
    const double _tmp322 = _tmp320*_tmp85;
    const double _tmp323 = _tmp322*_tmp80;
    const double _tmp324 = _tmp322*_tmp87;
    const double _tmp325 = (51851887.0/184000000.0)*_tmp123;
    const double _tmp326 = (9150333.0/184000000.0)*_tmp126;
    const double _tmp327 = (51.0/3680.0)*_tmp129;
    const double _tmp328 = (26673.0/368000.0)*_tmp131;
    const double _tmp329 = (2970117.0/184000000.0)*_tmp133;
    const double _tmp330 = _tmp310*_tmp87;
    const double _tmp331 = (3583449.0/920000000.0)*_tmp136;
    const double _tmp332 = (3583449.0/920000000.0)*_tmp138;
    const double _tmp333 = (9150333.0/184000000.0)*_tmp140;
    const double _tmp334 = (32563737.0/460000000.0)*_tmp142;
    const double _tmp335 = (83427634273.0/11500000000000.0)*_tmp83;
    const double _tmp336 = _tmp115*_tmp335;
    const double _tmp337 = _tmp335*_tmp85;
    const double _tmp338 = _tmp337*_tmp80;
    const double _tmp339 = _tmp337*_tmp87;
    const double _tmp340 = _tmp304*_tmp95;
    const double _tmp341 = _tmp305*_tmp95;
    const double _tmp342 = _tmp306*_tmp95;
    const double _tmp343 = (108247244469.0/575000000000.0)*_tmp152;
    const double _tmp344 = (346152156993.0/2300000000000.0)*_tmp155;
    const double _tmp345 = (83427634273.0/5750000000000.0)*_tmp152;
    const double _tmp346 = _tmp345*_tmp83;
    const double _tmp347 = _tmp336*_tmp95;
    const double _tmp348 = _tmp338*_tmp95;
    const double _tmp349 = _tmp339*_tmp95;
    const double _tmp350 = (3583449.0/460000000.0)*_tmp162;
    const double _tmp351 = (2970117.0/92000000.0)*_tmp164;
    const double _tmp352 = (32181.0/1840000.0)*_tmp166;
    const double _tmp353 = (32181.0/1840000.0)*_tmp169;
    const double _tmp354 = (26673.0/368000.0)*_tmp172;
    const double _tmp355 = (4707.0/368000.0)*_tmp589;
    const double _tmp356 = _tmp355*_tmp591;
    const double _tmp357 = _tmp355*_tmp592;
    const double _tmp358 = (2970117.0/184000000.0)*_tmp179;
    const double _tmp359 = (2970117.0/184000000.0)*_tmp182;
    const double _tmp360 = _tmp345*_tmp95;
    const double _tmp361 = (108247244469.0/1150000000000.0)*_tmp38;
    const double _tmp362 = _tmp361*_tmp593;
    const double _tmp363 = _tmp188*_tmp361;
    const double _tmp364 = (108247244469.0/575000000000.0)*_tmp38;
    const double _tmp365 = _tmp191*_tmp364;
    const double _tmp366 = _tmp193*_tmp364;
    const double _tmp367 = (108247244469.0/575000000000.0)*_tmp195;
    const double _tmp368 = _tmp155*_tmp335;
    const double _tmp369 = _tmp335*_tmp38;
    const double _tmp370 = _tmp369*_tmp593;
    const double _tmp371 = _tmp188*_tmp369;
    const double _tmp372 = (83427634273.0/11500000000000.0)*_tmp202;
    const double _tmp373 = _tmp204*_tmp372;
    const double _tmp374 = _tmp206*_tmp372;
    const double _tmp375 = _tmp208*_tmp372;
    const double _tmp376 = (32563737.0/460000000.0)*_tmp210;
    const double _tmp377 = (3583449.0/920000000.0)*_tmp213;
    const double _tmp378 = (3583449.0/920000000.0)*_tmp215;
    const double _tmp379 = (2970117.0/92000000.0)*_tmp217;
    const double _tmp380 = (2970117.0/92000000.0)*_tmp219;
    const double _tmp381 = (32181.0/1840000.0)*_tmp223;
    const double _tmp382 = (5679.0/1840000.0)*_tmp101;
    const double _tmp383 = _tmp140*_tmp382;
    const double _tmp384 = (5679.0/1840000.0)*_tmp589;
    const double _tmp385 = _tmp221*_tmp384;
    const double _tmp386 = _tmp229*_tmp384;
    const double _tmp387 = _tmp126*_tmp382;
    const double _tmp388 = (32181.0/1840000.0)*_tmp232;
    const double _tmp389 = _tmp360*_tmp83;
    const double _tmp390 = _tmp155*_tmp320;
    const double _tmp391 = _tmp320*_tmp38;
    const double _tmp392 = _tmp391*_tmp593;
    const double _tmp393 = _tmp188*_tmp391;
    const double _tmp394 = (83427634273.0/5750000000000.0)*_tmp95;
    const double _tmp395 = _tmp240*_tmp394;
    const double _tmp396 = _tmp242*_tmp394;
    const double _tmp397 = _tmp195*_tmp394;
    const double _tmp398 = (2970117.0/92000000.0)*_tmp245;
    const double _tmp399 = (3583449.0/460000000.0)*_tmp247;
    const double _tmp400 = (3583449.0/460000000.0)*_tmp249;
    const double _tmp401 = (3583449.0/460000000.0)*_tmp251;
    const double _tmp402 = (83427634273.0/5750000000000.0)*_tmp83;
    const double _tmp403 = _tmp240*_tmp402;
    const double _tmp404 = (83427634273.0/5750000000000.0)*_tmp202;
    const double _tmp405 = _tmp404*_tmp80;
    const double _tmp406 = _tmp206*_tmp405;
    const double _tmp407 = _tmp208*_tmp405;
    const double _tmp408 = _tmp242*_tmp402;
    const double _tmp409 = _tmp260*_tmp404;
    const double _tmp410 = _tmp262*_tmp404;
    const double _tmp411 = _tmp195*_tmp402;
    const double _tmp412 = _tmp404*_tmp85;
    const double _tmp413 = _tmp204*_tmp412;
    const double _tmp414 = _tmp206*_tmp412;
    const double _tmp415 = _tmp368*_tmp95;
    const double _tmp416 = _tmp370*_tmp95;
    const double _tmp417 = _tmp371*_tmp95;
    const double _tmp418 = (83427634273.0/2875000000000.0)*_tmp202;
    const double _tmp419 = _tmp272*_tmp418;
    const double _tmp420 = _tmp418*_tmp85;
    const double _tmp421 = _tmp275*_tmp420;
    const double _tmp422 = _tmp260*_tmp420;
    const double _tmp423 = _tmp403*_tmp95;
    const double _tmp424 = _tmp408*_tmp95;
    const double _tmp425 = _tmp411*_tmp95;
    const double _tmp426 = _tmp282*_tmp418;
    const double _tmp427 = (1893.0/400000.0)*_tmp101;
    const double _tmp600 = (1893.0/400000.0)*_tmp29;
    const double _tmp601 = _tmp38*_tmp600 + (1893.0/400000.0)*_tmp590;
    const double _tmp428 = (1569.0/80000.0)*_tmp103*_tmp592 + (1329671.0/20000000.0)*_tmp19 - _tmp20*((3050111.0/40000000.0)*_tmp591 + m_wrist_3_link*(_tmp21*_tmp601 + _tmp23*((1569.0/80000.0)*_tmp30 + _tmp39*_tmp600))) + (870613.0/4000000.0)*_tmp285 + _tmp287*_tmp427 + (17.0/800.0)*_tmp288 + (3050111.0/40000000.0)*_tmp289 + (2183.0/400000.0)*_tmp589;
    const double _tmp429 = _tmp295 + _tmp296 - _tmp297 - _tmp298 - _tmp299 - _tmp300 + _tmp302 + _tmp303 + _tmp304 + _tmp305 + _tmp306 + _tmp307 + _tmp308 + _tmp309 + _tmp310 + _tmp311 - _tmp312 - _tmp313 - _tmp314 - _tmp316 - _tmp317 - _tmp318 - _tmp319 + _tmp321 + _tmp323 + _tmp324 + _tmp325 + _tmp326 - _tmp327 - _tmp328 - _tmp329 - _tmp330 - _tmp331 - _tmp332 - _tmp333 - _tmp334 - _tmp336 - _tmp338 - _tmp339 - _tmp340 - _tmp341 - _tmp342 - _tmp343 + _tmp344 + _tmp346 + _tmp347 + _tmp348 + _tmp349 + _tmp350 + _tmp351 + _tmp352 + _tmp353 + _tmp354 + _tmp356 - _tmp357 - _tmp358 - _tmp359 - _tmp360 - _tmp362 - _tmp363 + _tmp365 + _tmp366 + _tmp367 + _tmp368 + _tmp370 + _tmp371 + _tmp373 + _tmp374 + _tmp375 + _tmp376 + _tmp377 + _tmp378 + _tmp379 + _tmp380 + _tmp381 + _tmp383 + _tmp385 + _tmp386 - _tmp387 - _tmp388 - _tmp389 - _tmp390 - _tmp392 - _tmp393 + _tmp395 + _tmp396 + _tmp397 - _tmp398 - _tmp399 - _tmp400 - _tmp401 - _tmp403 - _tmp406 - _tmp407 - _tmp408 - _tmp409 - _tmp410 - _tmp411 - _tmp413 - _tmp414 - _tmp415 - _tmp416 - _tmp417 + _tmp419 + _tmp421 + _tmp422 + _tmp423 + _tmp424 + _tmp425 - _tmp426 - _tmp428 - 4991599270617.0/23000000000000.0;
    const double _tmp430 = (69527437.0/800000000.0)*_tmp23;
    const double _tmp431 = (2611839.0/18400000.0)*_tmp286;
    const double _tmp432 = (37111.0/3680000.0)*_tmp171;
    const double _tmp433 = (51.0/3680.0)*_tmp103*_tmp23;
    const double _tmp434 = _tmp39*_tmp592;
    const double _tmp435 = (1893.0/400000.0)*_tmp589;
    const double _tmp436 = _tmp434*_tmp435;
    const double _tmp437 = _tmp436 - _tmp589*(_tmp23*_tmp601 + (1893.0/400000.0)*_tmp38*_tmp588);
    const double _tmp438 = (4132419.0/1840000000.0)*_tmp101;
    const double _tmp439 = _tmp154*_tmp438;
    const double _tmp440 = _tmp438*_tmp588;
    const double _tmp441 = _tmp171*_tmp590;
    const double _tmp442 = (4132419.0/1840000000.0)*_tmp441;
    const double _tmp443 = _tmp434*m_wrist_3_link;
    const double _tmp444 = (4132419.0/1840000000.0)*_tmp443;
    const double _tmp445 = _tmp38*_tmp591;
    const double _tmp446 = (83427634273.0/23000000000000.0)*_tmp46;
    const double _tmp447 = _tmp446*_tmp45;
    const double _tmp448 = _tmp445*_tmp447;
    const double _tmp449 = (5679.0/1840000.0)*_tmp103;
    const double _tmp450 = _tmp434*_tmp449;
    const double _tmp451 = _tmp154*_tmp20;
    const double _tmp452 = _tmp382*_tmp451;
    const double _tmp453 = _tmp285*_tmp30;
    const double _tmp454 = _tmp382*_tmp453;
    const double _tmp455 = _tmp39*_tmp591;
    const double _tmp456 = _tmp449*_tmp455;
    const double _tmp457 = _tmp38*_tmp592;
    const double _tmp458 = _tmp45*_tmp457;
    const double _tmp459 = _tmp446*_tmp458;
    const double _tmp460 = _tmp221*_tmp447;
    const double _tmp461 = _tmp229*_tmp447;
    const double _tmp462 = _tmp46*_tmp599;
    const double _tmp463 = _tmp458*_tmp462;
    const double _tmp464 = _tmp45*_tmp462;
    const double _tmp465 = _tmp221*_tmp464;
    const double _tmp466 = _tmp229*_tmp464;
    const double _tmp467 = _tmp446*_tmp594;
    const double _tmp468 = _tmp434*_tmp467;
    const double _tmp469 = _tmp445*_tmp464;
    const double _tmp470 = _tmp154*_tmp38;
    const double _tmp471 = _tmp467*_tmp470;
    const double _tmp472 = _tmp281*_tmp467;
    const double _tmp473 = _tmp455*_tmp467;
    const double _tmp474 = -_tmp439 - _tmp440 - _tmp442 + _tmp444 - _tmp448 - _tmp450 + _tmp452 + _tmp454 + _tmp456 + _tmp459 + _tmp460 + _tmp461 - _tmp463 - _tmp465 - _tmp466 - _tmp468 + _tmp469 + _tmp471 + _tmp472 + _tmp473;
    const double _tmp475 = _tmp437 + _tmp474;
    const double _tmp476 = _tmp154*_tmp19;
    const double _tmp477 = (3050111.0/40000000.0)*_tmp476;
    const double _tmp478 = _tmp105*_tmp30;
    const double _tmp479 = (3050111.0/40000000.0)*_tmp478;
    const double _tmp480 = (1569.0/80000.0)*_tmp589;
    const double _tmp481 = _tmp154*_tmp480;
    const double _tmp482 = _tmp480*_tmp588;
    const double _tmp603 = _tmp477 + _tmp479 + _tmp481 + _tmp482;
    const double _tmp484 = (2763914083.0/184000000000.0)*_tmp154;
    const double _tmp485 = (2763914083.0/184000000000.0)*_tmp588;
    const double _tmp486 = (9150333.0/184000000.0)*_tmp451;
    const double _tmp487 = (9150333.0/184000000.0)*_tmp453;
    const double _tmp488 = (3425127.0/368000000.0)*m_wrist_3_link;
    const double _tmp489 = _tmp154*_tmp488;
    const double _tmp490 = _tmp488*_tmp588;
    const double _tmp491 = (4707.0/368000.0)*_tmp103;
    const double _tmp492 = _tmp154*_tmp491;
    const double _tmp493 = _tmp491*_tmp588;
    const double _tmp494 = _tmp484 + _tmp485 - _tmp486 - _tmp487 + _tmp489 + _tmp490 - _tmp492 - _tmp493;
    const double _tmp495 = _tmp475 + _tmp494 + _tmp603;
    const double _tmp496 = (870613.0/4000000.0)*_tmp125 + (17.0/800.0)*_tmp23*_tmp589;
    const double _tmp497 = -_tmp430 + _tmp431 - _tmp432 + _tmp433 - _tmp495 - _tmp496;
    const double _tmp500 = (51425320249.0/1000000000000.0)*_tmp38;
    const double _tmp501 = _tmp38*_tmp599;
    const double _tmp502 = (83427634273.0/23000000000000.0)*_tmp202;
    const double _tmp604 = _tmp500 + _tmp501;
    const double _tmp605 = _tmp457 + _tmp597;
    const double _tmp606 = _tmp38*_tmp45;
    const double _tmp503 = _tmp154*_tmp604 + _tmp39*((51425320249.0/1000000000000.0)*_tmp591 - _tmp592*(_tmp599 + 51425320249.0/1000000000000.0)) + _tmp455*_tmp599 + _tmp502*_tmp605 + _tmp588*_tmp604 - 83427634273.0/23000000000000.0*_tmp591*_tmp594*_tmp606;
    const double _tmp607 = -_tmp445 + _tmp605;
    const double _tmp506 = (3725320249.0/1000000000000.0)*_tmp46;
    const double _tmp507 = _tmp506*_tmp607;
    const double _tmp508 = -_tmp295 - _tmp296 + _tmp297 + _tmp298 + _tmp299 + _tmp300 - _tmp302 - _tmp303 - _tmp304 - _tmp305 - _tmp306 - _tmp307 - _tmp308 - _tmp309 - _tmp310 - _tmp311 + _tmp312 + _tmp313 + _tmp314 + _tmp316 + _tmp317 + _tmp318 + _tmp319 - _tmp321 - _tmp323 - _tmp324 - _tmp325 - _tmp326 + _tmp327 + _tmp328 + _tmp329 + _tmp330 + _tmp331 + _tmp332 + _tmp333 + _tmp334 + _tmp336 + _tmp338 + _tmp339 + _tmp340 + _tmp341 + _tmp342 + _tmp343 - _tmp344 - _tmp346 - _tmp347 - _tmp348 - _tmp349 - _tmp350 - _tmp351 - _tmp352 - _tmp353 - _tmp354 - _tmp356 + _tmp357 + _tmp358 + _tmp359 + _tmp360 + _tmp362 + _tmp363 - _tmp365 - _tmp366 - _tmp367 - _tmp368 - _tmp370 - _tmp371 - _tmp373 - _tmp374 - _tmp375 - _tmp376 - _tmp377 - _tmp378 - _tmp379 - _tmp380 - _tmp381 - _tmp383 - _tmp385 - _tmp386 + _tmp387 + _tmp388 + _tmp389 + _tmp390 + _tmp392 + _tmp393 - _tmp395 - _tmp396 - _tmp397 + _tmp398 + _tmp399 + _tmp400 + _tmp401 + _tmp403 + _tmp406 + _tmp407 + _tmp408 + _tmp409 + _tmp410 + _tmp411 + _tmp413 + _tmp414 + _tmp415 + _tmp416 + _tmp417 - _tmp419 - _tmp421 - _tmp422 - _tmp423 - _tmp424 - _tmp425 + _tmp426 - _tmp428 + 4991599270617.0/23000000000000.0;
    const double _tmp509 = _tmp430 - _tmp431 + _tmp432 - _tmp433 - _tmp437 - _tmp439 - _tmp440 - _tmp442 + _tmp444 - _tmp448 - _tmp450 + _tmp452 + _tmp454 + _tmp456 + _tmp459 + _tmp460 + _tmp461 - _tmp463 - _tmp465 - _tmp466 - _tmp468 + _tmp469 + _tmp471 + _tmp472 + _tmp473 + _tmp484 + _tmp485 - _tmp486 - _tmp487 + _tmp489 + _tmp490 - _tmp492 - _tmp493 - _tmp496 - _tmp603;
    const double _tmp510 = _tmp427*(_tmp476 + _tmp478) + _tmp435*_tmp455 - _tmp436 + _tmp474;
    const double _tmp511 = _tmp494 + _tmp510 - _tmp603;
    const double _tmp513 = -_tmp506*_tmp607;
    const double _tmp514 = (108247244469.0/250000000000.0)*_tmp85;
    const double _tmp515 = (83427634273.0/5000000000000.0)*_tmp83;
    const double _tmp516 = _tmp515*_tmp80;
    const double _tmp517 = _tmp515*_tmp87;
    const double _tmp518 = _tmp515*_tmp85;
    const double _tmp608 = (3583449.0/400000000.0)*m_wrist_3_link;
    const double _tmp520 = (2970117.0/40000000.0)*_tmp101;
    const double _tmp609 = (83427634273.0/5000000000000.0)*_tmp95;
    const double _tmp522 = (83427634273.0/2500000000000.0)*_tmp95;
    const double _tmp523 = _tmp115*_tmp522;
    const double _tmp524 = _tmp522*_tmp85;
    const double _tmp525 = _tmp524*_tmp80;
    const double _tmp526 = _tmp524*_tmp87;
    const double _tmp527 = (83427634273.0/2500000000000.0)*_tmp83;
    const double _tmp528 = _tmp527*_tmp85;
    const double _tmp529 = (83427634273.0/1250000000000.0)*_tmp152;
    const double _tmp530 = _tmp529*_tmp83;
    const double _tmp531 = (108247244469.0/250000000000.0)*_tmp38;
    const double _tmp532 = (108247244469.0/125000000000.0)*_tmp38;
    const double _tmp533 = _tmp38*_tmp527;
    const double _tmp534 = (83427634273.0/2500000000000.0)*_tmp202;
    const double _tmp535 = (32181.0/400000.0)*m_wrist_3_link;
    const double _tmp536 = _tmp155*_tmp522;
    const double _tmp537 = _tmp38*_tmp522;
    const double _tmp538 = _tmp537*_tmp593;
    const double _tmp539 = _tmp188*_tmp537;
    const double _tmp540 = (83427634273.0/1250000000000.0)*_tmp95;
    const double _tmp541 = _tmp240*_tmp540;
    const double _tmp542 = _tmp242*_tmp540;
    const double _tmp543 = _tmp195*_tmp540;
    const double _tmp544 = (83427634273.0/1250000000000.0)*_tmp83;
    const double _tmp545 = (83427634273.0/1250000000000.0)*_tmp202;
    const double _tmp546 = _tmp545*_tmp80;
    const double _tmp547 = _tmp545*_tmp85;
    const double _tmp548 = (83427634273.0/625000000000.0)*_tmp202;
    const double _tmp549 = _tmp548*_tmp85;
    const double _tmp550 = _tmp515*_tmp95;
    const double _tmp551 = _tmp515 - _tmp550;
    const double _tmp552 = (3425127.0/80000000.0)*m_wrist_3_link;
    const double _tmp553 = (4132419.0/400000000.0)*_tmp441;
    const double _tmp554 = (4132419.0/400000000.0)*_tmp101;
    const double _tmp555 = _tmp554*_tmp588;
    const double _tmp556 = _tmp154*_tmp554;
    const double _tmp557 = (83427634273.0/5000000000000.0)*_tmp46;
    const double _tmp558 = _tmp45*_tmp557;
    const double _tmp559 = _tmp445*_tmp558;
    const double _tmp560 = _tmp557*_tmp594;
    const double _tmp561 = _tmp434*_tmp560;
    const double _tmp562 = _tmp46*_tmp609;
    const double _tmp563 = _tmp45*_tmp562;
    const double _tmp564 = _tmp229*_tmp563;
    const double _tmp565 = _tmp221*_tmp563;
    const double _tmp566 = _tmp458*_tmp562;
    const double _tmp610 = _tmp552 + 2763914083.0/40000000000.0;
    const double _tmp611 = _tmp553 + _tmp555 + _tmp556 + _tmp559 + _tmp561 + _tmp564 + _tmp565 + _tmp566;
    const double _tmp567 = _tmp154*_tmp610 + (4132419.0/400000000.0)*_tmp443 + _tmp445*_tmp563 + _tmp458*_tmp557 + _tmp558*_tmp597 + _tmp560*(_tmp281 + _tmp455 + _tmp470) + _tmp588*_tmp610 - _tmp611;
    const double _tmp568 = (37111.0/800000.0)*_tmp171 + (1599131051.0/4000000000.0)*_tmp23 + _tmp567;
    const double _tmp612 = (83427634273.0/5000000000000.0)*_tmp45;
    const double _tmp613 = (83427634273.0/5000000000000.0)*_tmp594;
    const double _tmp614 = _tmp38*_tmp613 + _tmp39*_tmp612;
    const double _tmp569 = (4132419.0/400000000.0)*_tmp21*_tmp29*_tmp39*m_wrist_3_link + _tmp46*(_tmp21*(_tmp29*_tmp38*_tmp612 + _tmp30*_tmp614) + _tmp23*(_tmp29*_tmp614 + _tmp30*(_tmp39*_tmp613 + _tmp606*_tmp609))) - _tmp611;
    const double _tmp570 = (1182782365727.0/5000000000000.0)*_tmp39;
    const double _tmp571 = (1182782365727.0/5000000000000.0)*_tmp38;
    const double _tmp572 = _tmp38*_tmp609;
    const double _tmp573 = (83427634273.0/5000000000000.0)*_tmp202;
    const double _tmp615 = _tmp571 + _tmp572;
    const double _tmp574 = _tmp154*_tmp615 + _tmp570*_tmp598 + _tmp573*_tmp607 + _tmp588*_tmp615 + _tmp609*(-_tmp434 + _tmp455);
    const double _tmp575 = -85682365727.0/5000000000000.0*_tmp46*_tmp607;
    const double _tmp576 = _tmp551 + _tmp609;
    const double _tmp577 = _tmp520 + _tmp576;
    const double _tmp616 = (32563737.0/200000000.0)*m_wrist_3_link;
    const double _tmp578 = _tmp577 - _tmp616 - 822909156993.0/1000000000000.0;
    const double _tmp579 = (32181.0/800000.0)*_tmp212 + (32181.0/800000.0)*_tmp590*m_wrist_3_link;
    const double _tmp580 = _tmp29*((26673.0/160000.0)*m_wrist_3_link + 51851887.0/80000000.0) - _tmp578 - _tmp579;
    const double _tmp581 = (2970117.0/80000000.0)*_tmp101 + _tmp576 - _tmp608 - 128083755531.0/500000000000.0;
    const double _tmp582 = -_tmp579 - _tmp581;
    const double _tmp583 = (85682365727.0/5000000000000.0)*_tmp45;
    const double _ne0 = -_tmp0*_tmp3;
    const double _ne1 = _tmp0*_tmp6;
    const double _tmp7 = (_tmp0*_tmp0);
    const double _tmp8 = (23.0/100.0)*_tmp7;
    const double _tmp10 = _tmp0*_tmp9;
    const double _tmp12 = _tmp0*_tmp11;
    const double _tmp15 = _tmp0*_tmp14;
    const double _tmp17 = _tmp0*_tmp16;
    const double _ne3 = _ne0*_tmp4 + _ne1*_tmp1;
    const double _ne4 = -_ne0*_tmp1 + _ne1*_tmp4;
    const double _ne5 = 24*_ne3 + (2.0/5.0)*_tmp7;
    const double _ne6 = 24*_ne4;
    const double _ne9 = -1.0/60.0*_ne6;
    const double _ne10 = _ne4 - _tmp8;
    const double _ne13 = -_tmp12*left_wheel_dot;
    const double _ne14 = -_tmp10*left_wheel_dot;
    const double _ne15 = _ne3*_tmp11 - _tmp9*g;
    const double _tmp64 = _ne15*_tmp11;
    const double _ne16 = _ne3*_tmp9 + _tmp11*g;
    const double _tmp65 = _ne16*_tmp9;
    const double _ne17 = (263333333333.0/100000000000000.0)*_ne13 - _tmp12*_tmp13;
    const double _ne18 = (263333333333.0/100000000000000.0)*_ne14 - _tmp10*_tmp13;
    const double _ne19 = _ne4 + _tmp8;
    const double _ne22 = -_tmp17*right_wheel_dot;
    const double _ne23 = -_tmp15*right_wheel_dot;
    const double _ne24 = _ne3*_tmp16 - _tmp14*g;
    const double _tmp68 = _ne24*_tmp16;
    const double _ne25 = _ne3*_tmp14 + _tmp16*g;
    const double _tmp69 = _ne25*_tmp14;
    const double _ne26 = (263333333333.0/100000000000000.0)*_ne22 - _tmp17*_tmp18;
    const double _ne27 = (263333333333.0/100000000000000.0)*_ne23 - _tmp15*_tmp18;
    const double _ne28 = _ne3 - 3.0/20.0*_tmp7;
    const double _ne29 = _tmp0 + shoulder_pan_dot;
    const double _tmp22 = _ne29*_tmp21;
    const double _tmp24 = _ne29*_tmp23;
    const double _ne30 = _ne28*_tmp19 + _ne4*_tmp20;
    const double _ne31 = -_ne28*_tmp20 + _ne4*_tmp19;
    const double _ne32 = (37.0/10.0)*_ne30;
    const double _ne33 = (37.0/10.0)*_ne31;
    const double _ne35 = -2717.0/20000.0*(_ne29*_ne29) + _ne31;
    const double _tmp26 = (_tmp22*_tmp22);
    const double _tmp25 = -58751.0/25000.0*_tmp24;
    const double _tmp27 = -21178327591.0/100000000000.0*_tmp24;
    const double _tmp28 = -1197.0/10000.0*_tmp24 + (17.0/40.0)*shoulder_lift_dot;
    const double _tmp31 = -_tmp22*_tmp29 + _tmp24*_tmp30;
    const double _tmp32 = -_tmp22*_tmp30 - _tmp24*_tmp29;
    const double _ne38 = _tmp24*shoulder_lift_dot;
    const double _ne39 = -_tmp22*shoulder_lift_dot;
    const double _ne40 = -_ne30*_tmp23 - _tmp21*g;
    const double _ne41 = _ne30*_tmp21 - _tmp23*g;
    const double _ne42 = (8393.0/1000.0)*_ne40 - _tmp22*_tmp25;
    const double _ne43 = (8393.0/1000.0)*_ne35 - 58751.0/25000.0*_ne38 + _tmp25*shoulder_lift_dot;
    const double _ne44 = (8393.0/1000.0)*_ne41 - 58751.0/25000.0*_tmp26 - 58751.0/25000.0*(shoulder_lift_dot*shoulder_lift_dot);
    const double _ne45 = (22689067591.0/100000000000.0)*_ne38 - 7.0/25.0*_ne43 - _tmp27*shoulder_lift_dot;
    const double _ne46 = (7.0/25.0)*_ne42 - _tmp22*_tmp27;
    const double _ne47 = (75537.0/5000000.0)*_ne39;
    const double _ne48 = (1197.0/10000.0)*_ne39 + _ne40 - _tmp22*(-17.0/40.0*_tmp24 - 1197.0/10000.0*shoulder_lift_dot);
    const double _ne49 = _ne35 - 17.0/40.0*_ne38 - _tmp24*_tmp28 + (1197.0/10000.0)*_tmp26;
    const double _ne50 = -1197.0/10000.0*_ne38 + _ne41 - 17.0/40.0*_tmp26 - _tmp28*shoulder_lift_dot;
    const double _tmp34 = (_tmp31*_tmp31);
    const double _ne52 = elbow_dot + shoulder_lift_dot;
    const double _tmp35 = (_ne52*_ne52);
    const double _tmp33 = (91.0/160.0)*_tmp32;
    const double _tmp36 = (11337078389.0/250000000000.0)*_tmp32;
    const double _tmp37 = (1569.0/4000.0)*_tmp32;
    const double _tmp40 = -_tmp31*_tmp38 - _tmp32*_tmp39;
    const double _tmp41 = _tmp31*_tmp39 - _tmp32*_tmp38;
    const double _ne54 = _ne38*_tmp29 - _ne39*_tmp30 - _tmp32*elbow_dot;
    const double _ne55 = _ne38*_tmp30 + _ne39*_tmp29 + _tmp31*elbow_dot;
    const double _ne56 = _ne48*_tmp29 - _ne50*_tmp30;
    const double _ne57 = _ne48*_tmp30 + _ne50*_tmp29;
    const double _ne58 = (91.0/40.0)*_ne56 + _tmp31*_tmp33;
    const double _ne59 = (91.0/40.0)*_ne49 + _ne52*_tmp33 - 91.0/160.0*_ne54;
    const double _ne60 = (91.0/40.0)*_ne57 - 91.0/160.0*_tmp34 - 91.0/160.0*_tmp35;
    const double _ne61 = -_ne52*_tmp36 + (12360828389.0/250000000000.0)*_ne54 - 1.0/4.0*_ne59;
    const double _ne62 = (1.0/4.0)*_ne58 + _tmp31*_tmp36;
    const double _ne63 = (819.0/200000.0)*_ne55;
    const double _ne64 = _ne56 + _tmp31*_tmp37;
    const double _ne65 = _ne49 + _ne52*_tmp37 - 1569.0/4000.0*_ne54;
    const double _ne66 = _ne57 - 1569.0/4000.0*_tmp34 - 1569.0/4000.0*_tmp35;
    const double _ne68 = _ne52 + wrist_1_dot;
    const double _tmp44 = (93.0/1000.0)*_ne68;
    const double _tmp47 = _ne68*_tmp46 + _tmp40*_tmp45;
    const double _tmp48 = _ne68*_tmp45 - _tmp40*_tmp46;
    const double _tmp42 = (108247244469.0/1000000000000.0)*_tmp41;
    const double _ne70 = -_ne54*_tmp38 - _ne55*_tmp39 - _tmp41*wrist_1_dot;
    const double _ne71 = _ne54*_tmp39 - _ne55*_tmp38 + _tmp40*wrist_1_dot;
    const double _tmp43 = (10971.0/50000.0)*_ne71;
    const double _ne72 = -_ne64*_tmp38 - _ne66*_tmp39;
    const double _ne73 = _ne64*_tmp39 - _ne66*_tmp38;
    const double _ne74 = (1219.0/1000.0)*_ne72;
    const double _ne75 = (1219.0/1000.0)*_ne65;
    const double _ne76 = (1219.0/1000.0)*_ne73;
    const double _ne77 = _ne68*_tmp42 + (111172755531.0/1000000000000.0)*_ne70;
    const double _ne78 = -_tmp40*_tmp42;
    const double _ne80 = -93.0/1000.0*_ne71 + _ne72 + _tmp40*_tmp44;
    const double _ne81 = _ne65 - 93.0/1000.0*(_tmp40*_tmp40) - 93.0/1000.0*(_tmp41*_tmp41);
    const double _ne82 = (93.0/1000.0)*_ne70 + _ne73 + _tmp41*_tmp44;
    const double _ne85 = _tmp41 + wrist_2_dot;
    const double _tmp49 = (108247244469.0/1000000000000.0)*_ne85;
    const double _tmp50 = (1893.0/20000.0)*_ne85;
    const double _tmp53 = -_ne85*_tmp52 + _tmp47*_tmp51;
    const double _tmp54 = _ne85*_tmp51 + _tmp47*_tmp52;
    const double _ne86 = _ne70*_tmp45 + _tmp48*wrist_2_dot;
    const double _ne87 = -_ne70*_tmp46 - _tmp47*wrist_2_dot;
    const double _ne88 = _ne80*_tmp45 + _ne81*_tmp46;
    const double _ne89 = -_ne80*_tmp46 + _ne81*_tmp45;
    const double _ne90 = (1219.0/1000.0)*_ne88;
    const double _ne91 = (1219.0/1000.0)*_ne89;
    const double _ne92 = (1219.0/1000.0)*_ne82;
    const double _ne93 = (111172755531.0/1000000000000.0)*_ne86 + _tmp48*_tmp49;
    const double _ne94 = (111172755531.0/1000000000000.0)*_ne87 - _tmp47*_tmp49;
    const double _ne96 = (1893.0/20000.0)*_ne87 + _ne88 + _tmp47*_tmp50;
    const double _ne97 = -1893.0/20000.0*_ne86 + _ne89 + _tmp48*_tmp50;
    const double _ne98 = _ne82 - 1893.0/20000.0*(_tmp47*_tmp47) - 1893.0/20000.0*(_tmp48*_tmp48);
    const double _ne100 = _tmp48 + wrist_3_dot;
    const double _tmp55 = (83427634273.0/5000000000000.0)*_tmp54;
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
    const double _ne110 = (85682365727.0/5000000000000.0)*_ne87 - _tmp53*_tmp55;
    const double _ne111 = (16911.0/500000.0)*_ne103;
    const double _ne112 = _ne90 + _tmp56 + _tmp57;
    const double _tmp58 = _ne112*_tmp45;
    const double _ne113 = _ne107 + _ne91;
    const double _tmp59 = _ne113*_tmp46;
    const double _ne114 = -_ne106*_tmp52 + _ne108*_tmp51 + _ne92;
    const double _ne115 = -1893.0/20000.0*_ne107 + _ne109*_tmp51 + _ne111*_tmp52 + _ne93;
    const double _ne116 = _ne110 + _ne94 + (1893.0/20000.0)*_tmp56 + (1893.0/20000.0)*_tmp57;
    const double _ne117 = -_ne109*_tmp52 + _ne111*_tmp51 + _tmp43;
    const double _ne118 = _ne74 + _tmp58 - _tmp59;
    const double _ne119 = _ne112*_tmp46 + _ne113*_tmp45 + _ne75;
    const double _ne120 = _ne114 + _ne76;
    const double _ne121 = (93.0/1000.0)*_ne114 + _ne115*_tmp45 - _ne116*_tmp46 + _ne77;
    const double _ne122 = _ne115*_tmp46 + _ne116*_tmp45 + _ne78;
    const double _ne123 = _ne117 + _tmp43 - 93.0/1000.0*_tmp58 + (93.0/1000.0)*_tmp59;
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
    const double _tmp585 = (5.0/23.0)*_ne166;
    const double _ne167 = _tmp76 - _tmp77;
    const double _ne168 = _tmp78 + _tmp79;
    const double _tmp586 = _ne167*_tmp5 + _ne168*_tmp2;
    const double _tmp617 = _tmp527 + 346152156993.0/500000000000.0;
    const double _tmp618 = _tmp531 - _tmp533;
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
    _blk_Mr[0] = _tmp293 - _tmp595 + (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    _blk_Mr[1] = _tmp294;
    _blk_Mr[2] = _tmp429;
    _blk_Mr[3] = _tmp497;
    _blk_Mr[4] = -_tmp495;
    _blk_Mr[5] = -_tmp475;
    _blk_Mr[6] = -_tmp503;
    _blk_Mr[7] = _tmp507;
    _blk_Mr[8] = _tmp294;
    _blk_Mr[9] = -_tmp293 - _tmp595 + (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    _blk_Mr[10] = _tmp508;
    _blk_Mr[11] = _tmp509;
    _blk_Mr[12] = _tmp511;
    _blk_Mr[13] = _tmp510;
    _blk_Mr[14] = _tmp503;
    _blk_Mr[15] = _tmp513;
    _blk_Mr[16] = _tmp429;
    _blk_Mr[17] = _tmp508;
    _blk_Mr[18] = (3561263.0/200000000.0)*_tmp107 + _tmp115*_tmp617 - 51851887.0/40000000.0*_tmp123 + (26673.0/80000.0)*_tmp131 + (2970117.0/40000000.0)*_tmp133 + (3583449.0/200000000.0)*_tmp136 + (3583449.0/200000000.0)*_tmp138 + (32563737.0/100000000.0)*_tmp142 + (108247244469.0/125000000000.0)*_tmp152 - _tmp155*_tmp617 - 3583449.0/100000000.0*_tmp162 - 2970117.0/20000000.0*_tmp164 - 32181.0/400000.0*_tmp166 - 32181.0/400000.0*_tmp169 - 26673.0/80000.0*_tmp172 + (2970117.0/40000000.0)*_tmp179 + (2970117.0/40000000.0)*_tmp182 + _tmp188*_tmp618 - 108247244469.0/125000000000.0*_tmp195 + _tmp204*(-_tmp534 + _tmp547) + _tmp206*(-_tmp534 + _tmp546 + _tmp547) + _tmp208*(-_tmp534 + _tmp546) - 32563737.0/100000000.0*_tmp210 - 3583449.0/200000000.0*_tmp213 - 3583449.0/200000000.0*_tmp215 - 2970117.0/20000000.0*_tmp217 - 2970117.0/20000000.0*_tmp219 - _tmp222*_tmp535 + (32181.0/400000.0)*_tmp232 + (2970117.0/20000000.0)*_tmp245 + (3583449.0/100000000.0)*_tmp247 + (3583449.0/100000000.0)*_tmp249 + (3583449.0/100000000.0)*_tmp251 + _tmp260*(_tmp545 - _tmp549) + _tmp262*_tmp545 - _tmp275*_tmp549 - _tmp516 - _tmp517 - _tmp518 - _tmp520 - _tmp523 - _tmp525 - _tmp526 - _tmp530 - _tmp532*(_tmp191 + _tmp193) + _tmp536 + _tmp538 + _tmp539 - _tmp541 - _tmp542 - _tmp543 + _tmp544*(_tmp195 + _tmp240 + _tmp242) + _tmp548*(-_tmp272 + _tmp282) + _tmp551 + _tmp593*_tmp618 + _tmp80*(-_tmp514 + _tmp528 + _tmp609 - _tmp616 - 346152156993.0/1000000000000.0) + _tmp83*(-_tmp523 - _tmp525 - _tmp526 + _tmp536 + _tmp538 + _tmp539 - _tmp541 - _tmp542 - _tmp543) + _tmp85*(-_tmp608 + _tmp609 + 108247244469.0/500000000000.0) + _tmp87*((51851887.0/40000000.0)*_tmp29 - _tmp514 + _tmp520 + _tmp528 + _tmp609 + 1374927943917.0/1000000000000.0) + _tmp95*(_tmp516 + _tmp517 + _tmp518 + _tmp529 + _tmp530) + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    _blk_Mr[19] = _tmp568;
    _blk_Mr[20] = _tmp567;
    _blk_Mr[21] = _tmp569;
    _blk_Mr[22] = _tmp574;
    _blk_Mr[23] = _tmp575;
    _blk_Mr[24] = _tmp497;
    _blk_Mr[25] = _tmp509;
    _blk_Mr[26] = _tmp568;
    _blk_Mr[27] = -32181.0/400000.0*_tmp212 + _tmp29*((26673.0/80000.0)*m_wrist_3_link + 51851887.0/40000000.0) - _tmp535*_tmp590 - _tmp577 + (68688737.0/200000000.0)*m_wrist_3_link + 2559096657903.0/1000000000000.0;
    _blk_Mr[28] = _tmp580;
    _blk_Mr[29] = _tmp582;
    _blk_Mr[30] = _tmp560;
    _blk_Mr[31] = _tmp583;
    _blk_Mr[32] = -_tmp495;
    _blk_Mr[33] = _tmp511;
    _blk_Mr[34] = _tmp567;
    _blk_Mr[35] = _tmp580;
    _blk_Mr[36] = -_tmp578;
    _blk_Mr[37] = -_tmp581;
    _blk_Mr[38] = _tmp560;
    _blk_Mr[39] = _tmp583;
    _blk_Mr[40] = -_tmp475;
    _blk_Mr[41] = _tmp510;
    _blk_Mr[42] = _tmp569;
    _blk_Mr[43] = _tmp582;
    _blk_Mr[44] = -_tmp581;
    _blk_Mr[45] = -_tmp515 + _tmp550 + _tmp608 - _tmp609 + 128083755531.0/500000000000.0;
    _blk_Mr[46] = _tmp560;
    _blk_Mr[47] = _tmp583;
    _blk_Mr[48] = -_tmp503;
    _blk_Mr[49] = _tmp503;
    _blk_Mr[50] = _tmp574;
    _blk_Mr[51] = _tmp560;
    _blk_Mr[52] = _tmp560;
    _blk_Mr[53] = _tmp560;
    _blk_Mr[54] = _tmp609 + 1182782365727.0/5000000000000.0;
    _blk_Mr[56] = _tmp507;
    _blk_Mr[57] = _tmp513;
    _blk_Mr[58] = _tmp575;
    _blk_Mr[59] = _tmp583;
    _blk_Mr[60] = _tmp583;
    _blk_Mr[61] = _tmp583;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = -_tmp585 + _tmp586;
    _blk_Vr[1] = _tmp585 + _tmp586;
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
    /* Total ops: 2089 */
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
    1, {19, 1}, 19, 2089,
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
    /* Intermediate terms (1020) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = (346152156993.0/21160000000000.0)*_tmp1;
    const double _tmp3 = nhgen_sin(shoulder_pan);
    const double _tmp4 = (3989013.0/211600000.0)*_tmp3;
    const double _tmp5 = nhgen_cos(wrist_2);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp7 = (83427634273.0/105800000000000.0)*_tmp6;
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = (_tmp8*_tmp8);
    const double _tmp10 = (108247244469.0/10580000000000.0)*_tmp9;
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = (_tmp11*_tmp11);
    const double _tmp13 = (1374927943917.0/21160000000000.0)*_tmp12;
    const double _tmp14 = (108247244469.0/5290000000000.0)*_tmp9;
    const double _tmp15 = _tmp1*_tmp14;
    const double _tmp16 = _tmp12*_tmp14;
    const double _tmp17 = _tmp1*_tmp7;
    const double _tmp18 = _tmp12*_tmp7;
    const double _tmp19 = _tmp7*_tmp9;
    const double _tmp20 = nhgen_cos(wrist_3);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp22 = _tmp21*_tmp7;
    const double _tmp23 = _tmp1*m_wrist_3_link;
    const double _tmp24 = (32563737.0/4232000000.0)*_tmp23;
    const double _tmp25 = _tmp9*m_wrist_3_link;
    const double _tmp26 = (3583449.0/8464000000.0)*_tmp25;
    const double _tmp27 = nhgen_sin(wrist_1);
    const double _tmp978 = _tmp27*m_wrist_3_link;
    const double _tmp29 = (2970117.0/846400000.0)*_tmp978;
    const double _tmp30 = _tmp3*m_wrist_3_link;
    const double _tmp31 = (6549.0/4232000.0)*_tmp30;
    const double _tmp32 = nhgen_cos(shoulder_pan);
    const double _tmp33 = _tmp11*_tmp32;
    const double _tmp34 = (2611839.0/42320000.0)*_tmp33;
    const double _tmp35 = _tmp12*m_wrist_3_link;
    const double _tmp36 = (3561263.0/4232000000.0)*_tmp35;
    const double _tmp37 = _tmp0*_tmp12;
    const double _tmp38 = (51851887.0/846400000.0)*_tmp37;
    const double _tmp39 = (83427634273.0/105800000000000.0)*_tmp21;
    const double _tmp40 = _tmp1*_tmp39;
    const double _tmp41 = _tmp12*_tmp39;
    const double _tmp42 = _tmp39*_tmp9;
    const double _tmp43 = _tmp1*_tmp12;
    const double _tmp44 = (346152156993.0/10580000000000.0)*_tmp43;
    const double _tmp45 = (83427634273.0/52900000000000.0)*_tmp21;
    const double _tmp46 = _tmp43*_tmp45;
    const double _tmp47 = _tmp45*_tmp9;
    const double _tmp48 = _tmp1*_tmp47;
    const double _tmp49 = _tmp12*_tmp47;
    const double _tmp50 = nhgen_sin(shoulder_lift);
    const double _tmp51 = nhgen_sin(elbow);
    const double _tmp979 = _tmp11*_tmp51;
    const double _tmp53 = _tmp50*_tmp979;
    const double _tmp54 = (51851887.0/846400000.0)*_tmp53;
    const double _tmp55 = _tmp32*_tmp50;
    const double _tmp56 = _tmp51*_tmp55;
    const double _tmp57 = (9150333.0/423200000.0)*_tmp56;
    const double _tmp980 = _tmp32*m_wrist_3_link;
    const double _tmp59 = _tmp11*_tmp980;
    const double _tmp60 = (51.0/8464.0)*_tmp59;
    const double _tmp61 = _tmp0*_tmp35;
    const double _tmp62 = (26673.0/1692800.0)*_tmp61;
    const double _tmp63 = _tmp23*_tmp27;
    const double _tmp64 = (2970117.0/846400000.0)*_tmp63;
    const double _tmp65 = _tmp12*_tmp29;
    const double _tmp66 = _tmp23*_tmp9;
    const double _tmp67 = (3583449.0/4232000000.0)*_tmp66;
    const double _tmp68 = _tmp12*_tmp25;
    const double _tmp69 = (3583449.0/4232000000.0)*_tmp68;
    const double _tmp70 = _tmp0*_tmp33;
    const double _tmp71 = (9150333.0/423200000.0)*_tmp70;
    const double _tmp72 = _tmp12*_tmp23;
    const double _tmp73 = (32563737.0/2116000000.0)*_tmp72;
    const double _tmp74 = (83427634273.0/52900000000000.0)*_tmp6;
    const double _tmp75 = _tmp43*_tmp74;
    const double _tmp76 = _tmp74*_tmp9;
    const double _tmp77 = _tmp1*_tmp76;
    const double _tmp78 = _tmp12*_tmp76;
    const double _tmp79 = _tmp17*_tmp21;
    const double _tmp80 = _tmp18*_tmp21;
    const double _tmp81 = _tmp19*_tmp21;
    const double _tmp82 = _tmp43*_tmp9;
    const double _tmp83 = (108247244469.0/2645000000000.0)*_tmp82;
    const double _tmp981 = _tmp0*_tmp50;
    const double _tmp85 = _tmp979*_tmp981;
    const double _tmp86 = (346152156993.0/10580000000000.0)*_tmp85;
    const double _tmp87 = (83427634273.0/26450000000000.0)*_tmp82;
    const double _tmp88 = _tmp6*_tmp87;
    const double _tmp89 = _tmp46*_tmp6;
    const double _tmp90 = _tmp48*_tmp6;
    const double _tmp91 = _tmp49*_tmp6;
    const double _tmp92 = _tmp12*_tmp66;
    const double _tmp93 = (3583449.0/2116000000.0)*_tmp92;
    const double _tmp94 = _tmp12*_tmp63;
    const double _tmp95 = (2970117.0/423200000.0)*_tmp94;
    const double _tmp96 = _tmp37*_tmp978;
    const double _tmp97 = (32181.0/8464000.0)*_tmp96;
    const double _tmp98 = _tmp35*_tmp51;
    const double _tmp99 = _tmp8*_tmp98;
    const double _tmp100 = (32181.0/8464000.0)*_tmp99;
    const double _tmp101 = _tmp50*m_wrist_3_link;
    const double _tmp102 = _tmp101*_tmp979;
    const double _tmp103 = (26673.0/1692800.0)*_tmp102;
    const double _tmp982 = _tmp50*_tmp51;
    const double _tmp105 = (4707.0/846400.0)*_tmp980;
    const double _tmp106 = _tmp105*_tmp982;
    const double _tmp983 = _tmp0*_tmp11;
    const double _tmp108 = _tmp105*_tmp983;
    const double _tmp109 = _tmp0*m_wrist_3_link;
    const double _tmp110 = _tmp109*_tmp51;
    const double _tmp111 = (2970117.0/846400000.0)*_tmp8;
    const double _tmp112 = _tmp110*_tmp111;
    const double _tmp113 = _tmp101*_tmp11;
    const double _tmp114 = _tmp111*_tmp113;
    const double _tmp115 = _tmp21*_tmp87;
    const double _tmp116 = _tmp0*_tmp51;
    const double _tmp117 = _tmp27*_tmp8;
    const double _tmp118 = (108247244469.0/5290000000000.0)*_tmp117;
    const double _tmp119 = _tmp116*_tmp118;
    const double _tmp120 = _tmp11*_tmp50;
    const double _tmp121 = _tmp118*_tmp120;
    const double _tmp122 = _tmp1*_tmp120;
    const double _tmp123 = (108247244469.0/2645000000000.0)*_tmp117;
    const double _tmp124 = _tmp122*_tmp123;
    const double _tmp125 = _tmp37*_tmp51;
    const double _tmp126 = _tmp123*_tmp125;
    const double _tmp127 = _tmp85*_tmp9;
    const double _tmp128 = (108247244469.0/2645000000000.0)*_tmp127;
    const double _tmp129 = _tmp74*_tmp85;
    const double _tmp130 = _tmp117*_tmp74;
    const double _tmp131 = _tmp116*_tmp130;
    const double _tmp132 = _tmp120*_tmp130;
    const double _tmp133 = _tmp116*_tmp5;
    const double _tmp134 = nhgen_sin(wrist_3);
    const double _tmp984 = _tmp134*_tmp20;
    const double _tmp136 = (83427634273.0/52900000000000.0)*_tmp984;
    const double _tmp137 = _tmp133*_tmp136;
    const double _tmp138 = _tmp120*_tmp5;
    const double _tmp139 = _tmp136*_tmp138;
    const double _tmp140 = _tmp117*_tmp5;
    const double _tmp141 = _tmp136*_tmp140;
    const double _tmp142 = _tmp85*m_wrist_3_link;
    const double _tmp143 = (32563737.0/2116000000.0)*_tmp142;
    const double _tmp144 = _tmp8*_tmp978;
    const double _tmp145 = (3583449.0/4232000000.0)*_tmp144;
    const double _tmp146 = _tmp116*_tmp145;
    const double _tmp147 = _tmp120*_tmp145;
    const double _tmp148 = _tmp120*_tmp23;
    const double _tmp149 = (2970117.0/423200000.0)*_tmp8;
    const double _tmp150 = _tmp148*_tmp149;
    const double _tmp151 = _tmp116*_tmp35;
    const double _tmp152 = _tmp149*_tmp151;
    const double _tmp153 = _tmp8*_tmp981;
    const double _tmp154 = _tmp11*m_wrist_3_link;
    const double _tmp155 = _tmp153*_tmp154;
    const double _tmp156 = (32181.0/8464000.0)*_tmp155;
    const double _tmp157 = (5679.0/4232000.0)*_tmp978;
    const double _tmp158 = _tmp157*_tmp70;
    const double _tmp159 = (5679.0/4232000.0)*_tmp980;
    const double _tmp160 = _tmp153*_tmp159;
    const double _tmp161 = _tmp8*_tmp979;
    const double _tmp162 = _tmp159*_tmp161;
    const double _tmp163 = _tmp157*_tmp56;
    const double _tmp164 = _tmp53*_tmp978;
    const double _tmp165 = (32181.0/8464000.0)*_tmp164;
    const double _tmp166 = _tmp21*_tmp88;
    const double _tmp167 = _tmp45*_tmp85;
    const double _tmp168 = _tmp117*_tmp45;
    const double _tmp169 = _tmp116*_tmp168;
    const double _tmp170 = _tmp120*_tmp168;
    const double _tmp171 = (83427634273.0/26450000000000.0)*_tmp21;
    const double _tmp172 = _tmp117*_tmp122;
    const double _tmp173 = _tmp171*_tmp172;
    const double _tmp174 = _tmp117*_tmp125;
    const double _tmp175 = _tmp171*_tmp174;
    const double _tmp176 = _tmp127*_tmp171;
    const double _tmp177 = _tmp85*_tmp978;
    const double _tmp178 = (2970117.0/423200000.0)*_tmp177;
    const double _tmp179 = _tmp117*_tmp148;
    const double _tmp180 = (3583449.0/2116000000.0)*_tmp179;
    const double _tmp181 = _tmp125*_tmp144;
    const double _tmp182 = (3583449.0/2116000000.0)*_tmp181;
    const double _tmp183 = _tmp25*_tmp85;
    const double _tmp184 = (3583449.0/2116000000.0)*_tmp183;
    const double _tmp185 = (83427634273.0/26450000000000.0)*_tmp6;
    const double _tmp186 = _tmp172*_tmp185;
    const double _tmp187 = _tmp120*_tmp984;
    const double _tmp188 = _tmp1*_tmp5;
    const double _tmp189 = (83427634273.0/26450000000000.0)*_tmp188;
    const double _tmp190 = _tmp187*_tmp189;
    const double _tmp191 = _tmp117*_tmp984;
    const double _tmp192 = _tmp189*_tmp191;
    const double _tmp193 = _tmp174*_tmp185;
    const double _tmp194 = _tmp116*_tmp984;
    const double _tmp195 = _tmp12*_tmp5;
    const double _tmp196 = (83427634273.0/26450000000000.0)*_tmp195;
    const double _tmp197 = _tmp194*_tmp196;
    const double _tmp198 = _tmp191*_tmp196;
    const double _tmp199 = _tmp127*_tmp185;
    const double _tmp200 = _tmp5*_tmp9;
    const double _tmp201 = (83427634273.0/26450000000000.0)*_tmp200;
    const double _tmp202 = _tmp194*_tmp201;
    const double _tmp203 = _tmp187*_tmp201;
    const double _tmp204 = _tmp167*_tmp6;
    const double _tmp205 = _tmp169*_tmp6;
    const double _tmp206 = _tmp170*_tmp6;
    const double _tmp207 = _tmp12*_tmp984;
    const double _tmp208 = _tmp188*_tmp207;
    const double _tmp209 = _tmp117*_tmp208;
    const double _tmp210 = (83427634273.0/13225000000000.0)*_tmp209;
    const double _tmp211 = _tmp9*_tmp984;
    const double _tmp212 = _tmp120*_tmp188;
    const double _tmp213 = _tmp211*_tmp212;
    const double _tmp214 = (83427634273.0/13225000000000.0)*_tmp213;
    const double _tmp215 = _tmp195*_tmp211;
    const double _tmp216 = _tmp116*_tmp215;
    const double _tmp217 = (83427634273.0/13225000000000.0)*_tmp216;
    const double _tmp218 = _tmp173*_tmp6;
    const double _tmp219 = _tmp175*_tmp6;
    const double _tmp220 = _tmp176*_tmp6;
    const double _tmp221 = _tmp27*_tmp979;
    const double _tmp222 = _tmp153*_tmp221;
    const double _tmp223 = _tmp222*_tmp5*_tmp984;
    const double _tmp224 = (83427634273.0/13225000000000.0)*_tmp223;
    const double _tmp225 = _tmp10 - _tmp100 - _tmp103 - _tmp106 + _tmp108 + _tmp112 + _tmp114 + _tmp115 + _tmp119 + _tmp121 - _tmp124 - _tmp126 - _tmp128 - _tmp129 + _tmp13 - _tmp131 - _tmp132 - _tmp137 - _tmp139 - _tmp141 - _tmp143 - _tmp146 - _tmp147 - _tmp15 - _tmp150 - _tmp152 - _tmp156 - _tmp158 - _tmp16 - _tmp160 - _tmp162 + _tmp163 + _tmp165 + _tmp166 + _tmp167 + _tmp169 - _tmp17 + _tmp170 - _tmp173 - _tmp175 - _tmp176 + _tmp178 - _tmp18 + _tmp180 + _tmp182 + _tmp184 + _tmp186 - _tmp19 + _tmp190 + _tmp192 + _tmp193 + _tmp197 + _tmp198 + _tmp199 - _tmp2 + _tmp202 + _tmp203 + _tmp204 + _tmp205 + _tmp206 - _tmp210 - _tmp214 - _tmp217 - _tmp218 - _tmp219 - _tmp22 - _tmp220 + _tmp224 - _tmp24 - _tmp26 - _tmp29 - _tmp31 + _tmp34 + _tmp36 + _tmp38 - _tmp4 + _tmp40 + _tmp41 + _tmp42 + _tmp44 - _tmp46 - _tmp48 - _tmp49 - _tmp54 - _tmp57 + _tmp60 + _tmp62 + _tmp64 + _tmp65 + _tmp67 + _tmp69 + _tmp7 + _tmp71 + _tmp73 + _tmp75 + _tmp77 + _tmp78 + _tmp79 + _tmp80 + _tmp81 + _tmp83 - _tmp86 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp93 - _tmp95 - _tmp97;
    const double _tmp226 = _tmp11*_tmp3;
    const double _tmp227 = _tmp3*_tmp50;
    const double _tmp228 = _tmp227*_tmp51;
    const double _tmp229 = _tmp11*_tmp30;
    const double _tmp230 = _tmp0*_tmp226;
    const double _tmp231 = (1569.0/184000.0)*_tmp30;
    const double _tmp232 = (1893.0/920000.0)*_tmp978;
    const double _tmp233 = (1893.0/920000.0)*_tmp30;
    const double _tmp985 = _tmp232 - 3050111.0/92000000.0;
    const double _tmp986 = _tmp153 + _tmp161;
    const double _tmp987 = _tmp982 - _tmp983;
    const double _tmp234 = (870613.0/9200000.0)*_tmp226 + _tmp228*_tmp985 + (17.0/1840.0)*_tmp229 - _tmp230*_tmp985 - _tmp231*_tmp987 - _tmp233*_tmp986 + (1329671.0/46000000.0)*_tmp32 + (2183.0/920000.0)*_tmp980;
    const double _tmp235 = -_tmp225 - 57732963.0/8464000000.0*m_wrist_3_link - 11847539372853.0/1058000000000000.0;
    const double _tmp236 = (346152156993.0/4600000000000.0)*_tmp1;
    const double _tmp237 = (3989013.0/92000000.0)*_tmp3;
    const double _tmp238 = (69892963.0/1840000000.0)*m_wrist_3_link;
    const double _tmp239 = (83427634273.0/23000000000000.0)*_tmp6;
    const double _tmp240 = (108247244469.0/2300000000000.0)*_tmp9;
    const double _tmp241 = (1374927943917.0/4600000000000.0)*_tmp12;
    const double _tmp242 = (108247244469.0/1150000000000.0)*_tmp9;
    const double _tmp243 = _tmp1*_tmp242;
    const double _tmp244 = _tmp12*_tmp242;
    const double _tmp245 = _tmp1*_tmp239;
    const double _tmp246 = _tmp12*_tmp239;
    const double _tmp247 = _tmp239*_tmp9;
    const double _tmp248 = _tmp21*_tmp239;
    const double _tmp249 = (32563737.0/920000000.0)*_tmp23;
    const double _tmp250 = (3583449.0/1840000000.0)*_tmp25;
    const double _tmp251 = (2970117.0/184000000.0)*_tmp978;
    const double _tmp252 = (6549.0/1840000.0)*_tmp30;
    const double _tmp253 = (2611839.0/18400000.0)*_tmp33;
    const double _tmp254 = (3561263.0/920000000.0)*_tmp35;
    const double _tmp255 = (51851887.0/184000000.0)*_tmp37;
    const double _tmp989 = (83427634273.0/23000000000000.0)*_tmp21;
    const double _tmp257 = _tmp1*_tmp989;
    const double _tmp258 = _tmp12*_tmp989;
    const double _tmp259 = _tmp9*_tmp989;
    const double _tmp260 = (346152156993.0/2300000000000.0)*_tmp43;
    const double _tmp261 = (83427634273.0/11500000000000.0)*_tmp21;
    const double _tmp262 = _tmp261*_tmp43;
    const double _tmp263 = _tmp261*_tmp9;
    const double _tmp264 = _tmp1*_tmp263;
    const double _tmp265 = _tmp12*_tmp263;
    const double _tmp266 = (51851887.0/184000000.0)*_tmp53;
    const double _tmp267 = (9150333.0/184000000.0)*_tmp56;
    const double _tmp268 = (51.0/3680.0)*_tmp59;
    const double _tmp269 = (26673.0/368000.0)*_tmp61;
    const double _tmp270 = (2970117.0/184000000.0)*_tmp63;
    const double _tmp271 = _tmp12*_tmp251;
    const double _tmp272 = (3583449.0/920000000.0)*_tmp66;
    const double _tmp273 = (3583449.0/920000000.0)*_tmp68;
    const double _tmp274 = (9150333.0/184000000.0)*_tmp70;
    const double _tmp275 = (32563737.0/460000000.0)*_tmp72;
    const double _tmp276 = (83427634273.0/11500000000000.0)*_tmp6;
    const double _tmp277 = _tmp276*_tmp43;
    const double _tmp278 = _tmp276*_tmp9;
    const double _tmp279 = _tmp1*_tmp278;
    const double _tmp280 = _tmp12*_tmp278;
    const double _tmp281 = _tmp21*_tmp245;
    const double _tmp282 = _tmp21*_tmp246;
    const double _tmp283 = _tmp21*_tmp247;
    const double _tmp284 = (108247244469.0/575000000000.0)*_tmp82;
    const double _tmp285 = (346152156993.0/2300000000000.0)*_tmp85;
    const double _tmp286 = (83427634273.0/5750000000000.0)*_tmp82;
    const double _tmp287 = _tmp286*_tmp6;
    const double _tmp288 = _tmp21*_tmp277;
    const double _tmp289 = _tmp21*_tmp279;
    const double _tmp290 = _tmp21*_tmp280;
    const double _tmp291 = (3583449.0/460000000.0)*_tmp92;
    const double _tmp292 = (2970117.0/92000000.0)*_tmp94;
    const double _tmp293 = (32181.0/1840000.0)*_tmp96;
    const double _tmp294 = (32181.0/1840000.0)*_tmp99;
    const double _tmp295 = (26673.0/368000.0)*_tmp102;
    const double _tmp296 = (4707.0/368000.0)*_tmp980;
    const double _tmp297 = _tmp296*_tmp982;
    const double _tmp298 = _tmp296*_tmp983;
    const double _tmp299 = (2970117.0/184000000.0)*_tmp8;
    const double _tmp300 = _tmp110*_tmp299;
    const double _tmp301 = _tmp113*_tmp299;
    const double _tmp302 = _tmp21*_tmp286;
    const double _tmp303 = (108247244469.0/1150000000000.0)*_tmp117;
    const double _tmp304 = _tmp116*_tmp303;
    const double _tmp305 = _tmp120*_tmp303;
    const double _tmp306 = (108247244469.0/575000000000.0)*_tmp117;
    const double _tmp307 = _tmp122*_tmp306;
    const double _tmp308 = _tmp125*_tmp306;
    const double _tmp309 = (108247244469.0/575000000000.0)*_tmp127;
    const double _tmp310 = _tmp276*_tmp85;
    const double _tmp311 = _tmp117*_tmp276;
    const double _tmp312 = _tmp116*_tmp311;
    const double _tmp313 = _tmp120*_tmp311;
    const double _tmp314 = (83427634273.0/11500000000000.0)*_tmp984;
    const double _tmp315 = _tmp133*_tmp314;
    const double _tmp316 = _tmp138*_tmp314;
    const double _tmp317 = _tmp140*_tmp314;
    const double _tmp318 = (32563737.0/460000000.0)*_tmp142;
    const double _tmp319 = (3583449.0/920000000.0)*_tmp144;
    const double _tmp320 = _tmp116*_tmp319;
    const double _tmp321 = _tmp120*_tmp319;
    const double _tmp322 = (2970117.0/92000000.0)*_tmp8;
    const double _tmp323 = _tmp148*_tmp322;
    const double _tmp324 = _tmp151*_tmp322;
    const double _tmp325 = (32181.0/1840000.0)*_tmp155;
    const double _tmp326 = (5679.0/1840000.0)*_tmp978;
    const double _tmp327 = _tmp326*_tmp70;
    const double _tmp328 = (5679.0/1840000.0)*_tmp980;
    const double _tmp329 = _tmp153*_tmp328;
    const double _tmp330 = _tmp161*_tmp328;
    const double _tmp331 = _tmp326*_tmp56;
    const double _tmp332 = (32181.0/1840000.0)*_tmp164;
    const double _tmp333 = _tmp302*_tmp6;
    const double _tmp334 = _tmp261*_tmp85;
    const double _tmp335 = _tmp117*_tmp261;
    const double _tmp336 = _tmp116*_tmp335;
    const double _tmp337 = _tmp120*_tmp335;
    const double _tmp338 = (83427634273.0/5750000000000.0)*_tmp21;
    const double _tmp339 = _tmp172*_tmp338;
    const double _tmp340 = _tmp174*_tmp338;
    const double _tmp341 = _tmp127*_tmp338;
    const double _tmp342 = (2970117.0/92000000.0)*_tmp177;
    const double _tmp343 = (3583449.0/460000000.0)*_tmp179;
    const double _tmp344 = (3583449.0/460000000.0)*_tmp181;
    const double _tmp345 = (3583449.0/460000000.0)*_tmp183;
    const double _tmp346 = (83427634273.0/5750000000000.0)*_tmp6;
    const double _tmp347 = _tmp172*_tmp346;
    const double _tmp348 = (83427634273.0/5750000000000.0)*_tmp188;
    const double _tmp349 = _tmp187*_tmp348;
    const double _tmp350 = _tmp191*_tmp348;
    const double _tmp351 = _tmp174*_tmp346;
    const double _tmp352 = (83427634273.0/5750000000000.0)*_tmp195;
    const double _tmp353 = _tmp194*_tmp352;
    const double _tmp354 = _tmp191*_tmp352;
    const double _tmp355 = _tmp127*_tmp346;
    const double _tmp356 = (83427634273.0/5750000000000.0)*_tmp200;
    const double _tmp357 = _tmp194*_tmp356;
    const double _tmp358 = _tmp187*_tmp356;
    const double _tmp359 = _tmp21*_tmp310;
    const double _tmp360 = _tmp21*_tmp312;
    const double _tmp361 = _tmp21*_tmp313;
    const double _tmp362 = (83427634273.0/2875000000000.0)*_tmp209;
    const double _tmp363 = (83427634273.0/2875000000000.0)*_tmp213;
    const double _tmp364 = (83427634273.0/2875000000000.0)*_tmp216;
    const double _tmp365 = _tmp21*_tmp347;
    const double _tmp366 = _tmp21*_tmp351;
    const double _tmp367 = _tmp21*_tmp355;
    const double _tmp368 = (83427634273.0/2875000000000.0)*_tmp223;
    const double _tmp369 = (1893.0/400000.0)*_tmp978;
    const double _tmp990 = _tmp30*_tmp983;
    const double _tmp991 = (1893.0/400000.0)*_tmp11;
    const double _tmp992 = _tmp50*_tmp8;
    const double _tmp370 = (870613.0/4000000.0)*_tmp226 + _tmp228*_tmp369 + (17.0/800.0)*_tmp229 + (3050111.0/40000000.0)*_tmp230 - _tmp3*((3050111.0/40000000.0)*_tmp982 + m_wrist_3_link*(_tmp0*(_tmp27*_tmp991 + (1893.0/400000.0)*_tmp992) + _tmp51*((1569.0/80000.0)*_tmp50 + _tmp8*_tmp991))) + (1329671.0/20000000.0)*_tmp32 + (2183.0/400000.0)*_tmp980 + (1569.0/80000.0)*_tmp990;
    const double _tmp371 = _tmp236 + _tmp237 - _tmp238 - _tmp239 - _tmp240 - _tmp241 + _tmp243 + _tmp244 + _tmp245 + _tmp246 + _tmp247 + _tmp248 + _tmp249 + _tmp250 + _tmp251 + _tmp252 - _tmp253 - _tmp254 - _tmp255 - _tmp257 - _tmp258 - _tmp259 - _tmp260 + _tmp262 + _tmp264 + _tmp265 + _tmp266 + _tmp267 - _tmp268 - _tmp269 - _tmp270 - _tmp271 - _tmp272 - _tmp273 - _tmp274 - _tmp275 - _tmp277 - _tmp279 - _tmp280 - _tmp281 - _tmp282 - _tmp283 - _tmp284 + _tmp285 + _tmp287 + _tmp288 + _tmp289 + _tmp290 + _tmp291 + _tmp292 + _tmp293 + _tmp294 + _tmp295 + _tmp297 - _tmp298 - _tmp300 - _tmp301 - _tmp302 - _tmp304 - _tmp305 + _tmp307 + _tmp308 + _tmp309 + _tmp310 + _tmp312 + _tmp313 + _tmp315 + _tmp316 + _tmp317 + _tmp318 + _tmp320 + _tmp321 + _tmp323 + _tmp324 + _tmp325 + _tmp327 + _tmp329 + _tmp330 - _tmp331 - _tmp332 - _tmp333 - _tmp334 - _tmp336 - _tmp337 + _tmp339 + _tmp340 + _tmp341 - _tmp342 - _tmp343 - _tmp344 - _tmp345 - _tmp347 - _tmp349 - _tmp350 - _tmp351 - _tmp353 - _tmp354 - _tmp355 - _tmp357 - _tmp358 - _tmp359 - _tmp360 - _tmp361 + _tmp362 + _tmp363 + _tmp364 + _tmp365 + _tmp366 + _tmp367 - _tmp368 - _tmp370 - 4991599270617.0/23000000000000.0;
    const double _tmp372 = (69527437.0/800000000.0)*_tmp50;
    const double _tmp373 = (2611839.0/18400000.0)*_tmp227;
    const double _tmp374 = (37111.0/3680000.0)*_tmp101;
    const double _tmp375 = _tmp30*_tmp50;
    const double _tmp376 = (51.0/3680.0)*_tmp375;
    const double _tmp377 = (1893.0/400000.0)*_tmp980;
    const double _tmp378 = _tmp8*_tmp983;
    const double _tmp379 = _tmp377*_tmp378;
    const double _tmp380 = _tmp379 - _tmp980*(_tmp27*((1893.0/400000.0)*_tmp979 + (1893.0/400000.0)*_tmp981) + (1893.0/400000.0)*_tmp8*_tmp982);
    const double _tmp381 = (4132419.0/1840000000.0)*_tmp978;
    const double _tmp382 = _tmp381*_tmp981;
    const double _tmp383 = _tmp381*_tmp979;
    const double _tmp384 = _tmp101*_tmp51;
    const double _tmp385 = _tmp384*_tmp8;
    const double _tmp386 = (4132419.0/1840000000.0)*_tmp385;
    const double _tmp387 = _tmp8*m_wrist_3_link;
    const double _tmp388 = _tmp387*_tmp983;
    const double _tmp389 = (4132419.0/1840000000.0)*_tmp388;
    const double _tmp390 = _tmp27*_tmp982;
    const double _tmp391 = nhgen_sin(wrist_2);
    const double _tmp392 = _tmp391*_tmp5;
    const double _tmp393 = (83427634273.0/23000000000000.0)*_tmp392;
    const double _tmp394 = _tmp390*_tmp393;
    const double _tmp395 = (5679.0/1840000.0)*_tmp30;
    const double _tmp396 = _tmp378*_tmp395;
    const double _tmp397 = _tmp3*_tmp981;
    const double _tmp398 = _tmp326*_tmp397;
    const double _tmp399 = _tmp226*_tmp51;
    const double _tmp400 = _tmp326*_tmp399;
    const double _tmp401 = _tmp8*_tmp982;
    const double _tmp402 = _tmp395*_tmp401;
    const double _tmp403 = _tmp27*_tmp983;
    const double _tmp404 = _tmp393*_tmp403;
    const double _tmp405 = _tmp153*_tmp393;
    const double _tmp406 = _tmp161*_tmp393;
    const double _tmp994 = _tmp21*_tmp5;
    const double _tmp408 = (83427634273.0/23000000000000.0)*_tmp391;
    const double _tmp409 = _tmp408*_tmp994;
    const double _tmp410 = _tmp403*_tmp409;
    const double _tmp411 = _tmp153*_tmp409;
    const double _tmp412 = _tmp161*_tmp409;
    const double _tmp413 = _tmp408*_tmp984;
    const double _tmp414 = _tmp378*_tmp413;
    const double _tmp415 = _tmp390*_tmp409;
    const double _tmp416 = _tmp27*_tmp981;
    const double _tmp417 = _tmp413*_tmp416;
    const double _tmp418 = _tmp221*_tmp413;
    const double _tmp419 = _tmp401*_tmp413;
    const double _tmp420 = -_tmp382 - _tmp383 - _tmp386 + _tmp389 - _tmp394 - _tmp396 + _tmp398 + _tmp400 + _tmp402 + _tmp404 + _tmp405 + _tmp406 - _tmp410 - _tmp411 - _tmp412 - _tmp414 + _tmp415 + _tmp417 + _tmp418 + _tmp419;
    const double _tmp421 = _tmp380 + _tmp420;
    const double _tmp422 = _tmp32*_tmp981;
    const double _tmp423 = (3050111.0/40000000.0)*_tmp422;
    const double _tmp424 = _tmp33*_tmp51;
    const double _tmp425 = (3050111.0/40000000.0)*_tmp424;
    const double _tmp426 = (1569.0/80000.0)*_tmp980;
    const double _tmp427 = _tmp426*_tmp981;
    const double _tmp428 = _tmp426*_tmp979;
    const double _tmp995 = _tmp423 + _tmp425 + _tmp427 + _tmp428;
    const double _tmp430 = (2763914083.0/184000000000.0)*_tmp981;
    const double _tmp431 = (2763914083.0/184000000000.0)*_tmp979;
    const double _tmp432 = (9150333.0/184000000.0)*_tmp397;
    const double _tmp433 = (9150333.0/184000000.0)*_tmp399;
    const double _tmp434 = (3425127.0/368000000.0)*m_wrist_3_link;
    const double _tmp435 = _tmp434*_tmp981;
    const double _tmp436 = _tmp434*_tmp979;
    const double _tmp437 = (4707.0/368000.0)*_tmp30;
    const double _tmp438 = _tmp437*_tmp981;
    const double _tmp439 = _tmp437*_tmp979;
    const double _tmp440 = _tmp430 + _tmp431 - _tmp432 - _tmp433 + _tmp435 + _tmp436 - _tmp438 - _tmp439;
    const double _tmp441 = _tmp421 + _tmp440 + _tmp995;
    const double _tmp442 = _tmp50*_tmp980;
    const double _tmp443 = (17.0/800.0)*_tmp442 + (870613.0/4000000.0)*_tmp55;
    const double _tmp444 = -_tmp372 + _tmp373 - _tmp374 + _tmp376 - _tmp441 - _tmp443;
    const double _tmp447 = (51425320249.0/1000000000000.0)*_tmp27;
    const double _tmp448 = _tmp27*_tmp989;
    const double _tmp449 = (83427634273.0/23000000000000.0)*_tmp984;
    const double _tmp450 = _tmp449*_tmp5;
    const double _tmp451 = _tmp403*_tmp5;
    const double _tmp996 = _tmp979 + _tmp981;
    const double _tmp997 = _tmp27*_tmp982;
    const double _tmp452 = _tmp447*_tmp996 + _tmp448*_tmp996 + _tmp449*_tmp451 + _tmp450*_tmp986 - 83427634273.0/23000000000000.0*_tmp5*_tmp984*_tmp997 + _tmp8*(_tmp982*(_tmp989 + 51425320249.0/1000000000000.0) - _tmp983*(_tmp989 + 51425320249.0/1000000000000.0));
    const double _tmp999 = _tmp403 + _tmp986;
    const double _tmp1000 = -_tmp390 + _tmp999;
    const double _tmp455 = (3725320249.0/1000000000000.0)*_tmp391;
    const double _tmp456 = _tmp1000*_tmp455;
    const double _tmp457 = -_tmp236 - _tmp237 + _tmp238 + _tmp239 + _tmp240 + _tmp241 - _tmp243 - _tmp244 - _tmp245 - _tmp246 - _tmp247 - _tmp248 - _tmp249 - _tmp250 - _tmp251 - _tmp252 + _tmp253 + _tmp254 + _tmp255 + _tmp257 + _tmp258 + _tmp259 + _tmp260 - _tmp262 - _tmp264 - _tmp265 - _tmp266 - _tmp267 + _tmp268 + _tmp269 + _tmp270 + _tmp271 + _tmp272 + _tmp273 + _tmp274 + _tmp275 + _tmp277 + _tmp279 + _tmp280 + _tmp281 + _tmp282 + _tmp283 + _tmp284 - _tmp285 - _tmp287 - _tmp288 - _tmp289 - _tmp290 - _tmp291 - _tmp292 - _tmp293 - _tmp294 - _tmp295 - _tmp297 + _tmp298 + _tmp300 + _tmp301 + _tmp302 + _tmp304 + _tmp305 - _tmp307 - _tmp308 - _tmp309 - _tmp310 - _tmp312 - _tmp313 - _tmp315 - _tmp316 - _tmp317 - _tmp318 - _tmp320 - _tmp321 - _tmp323 - _tmp324 - _tmp325 - _tmp327 - _tmp329 - _tmp330 + _tmp331 + _tmp332 + _tmp333 + _tmp334 + _tmp336 + _tmp337 - _tmp339 - _tmp340 - _tmp341 + _tmp342 + _tmp343 + _tmp344 + _tmp345 + _tmp347 + _tmp349 + _tmp350 + _tmp351 + _tmp353 + _tmp354 + _tmp355 + _tmp357 + _tmp358 + _tmp359 + _tmp360 + _tmp361 - _tmp362 - _tmp363 - _tmp364 - _tmp365 - _tmp366 - _tmp367 + _tmp368 - _tmp370 + 4991599270617.0/23000000000000.0;
    const double _tmp458 = _tmp372 - _tmp373 + _tmp374 - _tmp376 - _tmp380 - _tmp382 - _tmp383 - _tmp386 + _tmp389 - _tmp394 - _tmp396 + _tmp398 + _tmp400 + _tmp402 + _tmp404 + _tmp405 + _tmp406 - _tmp410 - _tmp411 - _tmp412 - _tmp414 + _tmp415 + _tmp417 + _tmp418 + _tmp419 + _tmp430 + _tmp431 - _tmp432 - _tmp433 + _tmp435 + _tmp436 - _tmp438 - _tmp439 - _tmp443 - _tmp995;
    const double _tmp459 = _tmp369*(_tmp422 + _tmp424) + _tmp377*_tmp401 - _tmp379 + _tmp420;
    const double _tmp460 = _tmp440 + _tmp459 - _tmp995;
    const double _tmp462 = -_tmp1000*_tmp455;
    const double _tmp463 = (108247244469.0/250000000000.0)*_tmp9;
    const double _tmp464 = (83427634273.0/5000000000000.0)*_tmp6;
    const double _tmp465 = _tmp1*_tmp464;
    const double _tmp466 = _tmp12*_tmp464;
    const double _tmp467 = _tmp464*_tmp9;
    const double _tmp1001 = (3583449.0/400000000.0)*m_wrist_3_link;
    const double _tmp469 = (2970117.0/40000000.0)*_tmp978;
    const double _tmp470 = (83427634273.0/5000000000000.0)*_tmp21;
    const double _tmp471 = (83427634273.0/2500000000000.0)*_tmp21;
    const double _tmp472 = _tmp43*_tmp471;
    const double _tmp473 = _tmp471*_tmp9;
    const double _tmp474 = _tmp1*_tmp473;
    const double _tmp475 = _tmp12*_tmp473;
    const double _tmp476 = (83427634273.0/2500000000000.0)*_tmp6;
    const double _tmp477 = _tmp476*_tmp9;
    const double _tmp478 = (83427634273.0/1250000000000.0)*_tmp82;
    const double _tmp479 = _tmp478*_tmp6;
    const double _tmp480 = (2970117.0/40000000.0)*_tmp8;
    const double _tmp481 = (108247244469.0/250000000000.0)*_tmp117;
    const double _tmp482 = (108247244469.0/125000000000.0)*_tmp117;
    const double _tmp483 = _tmp117*_tmp476;
    const double _tmp484 = (83427634273.0/2500000000000.0)*_tmp984;
    const double _tmp485 = (3583449.0/200000000.0)*_tmp144;
    const double _tmp486 = (2970117.0/20000000.0)*_tmp8;
    const double _tmp487 = _tmp471*_tmp85;
    const double _tmp488 = _tmp117*_tmp471;
    const double _tmp489 = _tmp116*_tmp488;
    const double _tmp490 = _tmp120*_tmp488;
    const double _tmp491 = (83427634273.0/1250000000000.0)*_tmp21;
    const double _tmp492 = _tmp172*_tmp491;
    const double _tmp493 = _tmp174*_tmp491;
    const double _tmp494 = _tmp127*_tmp491;
    const double _tmp495 = (83427634273.0/1250000000000.0)*_tmp6;
    const double _tmp496 = (83427634273.0/1250000000000.0)*_tmp188;
    const double _tmp497 = (83427634273.0/1250000000000.0)*_tmp195;
    const double _tmp498 = (83427634273.0/1250000000000.0)*_tmp200;
    const double _tmp499 = _tmp21*_tmp464;
    const double _tmp500 = _tmp464 - _tmp499;
    const double _tmp501 = (3425127.0/80000000.0)*m_wrist_3_link;
    const double _tmp502 = (4132419.0/400000000.0)*_tmp385;
    const double _tmp503 = (4132419.0/400000000.0)*_tmp978;
    const double _tmp504 = _tmp503*_tmp979;
    const double _tmp505 = _tmp503*_tmp981;
    const double _tmp506 = (83427634273.0/5000000000000.0)*_tmp392;
    const double _tmp507 = _tmp390*_tmp506;
    const double _tmp508 = (83427634273.0/5000000000000.0)*_tmp984;
    const double _tmp509 = _tmp391*_tmp508;
    const double _tmp510 = _tmp378*_tmp509;
    const double _tmp511 = _tmp392*_tmp470;
    const double _tmp512 = _tmp161*_tmp511;
    const double _tmp513 = _tmp153*_tmp511;
    const double _tmp514 = _tmp403*_tmp511;
    const double _tmp1002 = _tmp221 + _tmp401 + _tmp416;
    const double _tmp1003 = _tmp502 + _tmp504 + _tmp505 + _tmp507 + _tmp510 + _tmp512 + _tmp513 + _tmp514;
    const double _tmp515 = _tmp1002*_tmp509 - _tmp1003 + (4132419.0/400000000.0)*_tmp388 + _tmp390*_tmp511 + _tmp501*_tmp996 + _tmp506*_tmp999 + (2763914083.0/40000000000.0)*_tmp979 + (2763914083.0/40000000000.0)*_tmp981;
    const double _tmp516 = (37111.0/800000.0)*_tmp101 + (1599131051.0/4000000000.0)*_tmp50 + _tmp515;
    const double _tmp1004 = (83427634273.0/5000000000000.0)*_tmp11;
    const double _tmp1005 = (83427634273.0/5000000000000.0)*_tmp50;
    const double _tmp517 = (4132419.0/400000000.0)*_tmp0*_tmp11*_tmp8*m_wrist_3_link - _tmp1003 + _tmp391*(_tmp27*(_tmp0*(_tmp1004*_tmp5 + _tmp1005*_tmp984) + _tmp51*(_tmp1004*_tmp984 + _tmp1005*_tmp994)) + _tmp8*(_tmp5*((83427634273.0/5000000000000.0)*_tmp979 + (83427634273.0/5000000000000.0)*_tmp981) + (83427634273.0/5000000000000.0)*_tmp982*_tmp984));
    const double _tmp518 = (1182782365727.0/5000000000000.0)*_tmp8;
    const double _tmp519 = (1182782365727.0/5000000000000.0)*_tmp27;
    const double _tmp520 = _tmp470*_tmp8;
    const double _tmp521 = _tmp27*_tmp470;
    const double _tmp522 = _tmp5*_tmp508;
    const double _tmp1006 = _tmp518 + _tmp520;
    const double _tmp523 = _tmp1006*_tmp982 - _tmp1006*_tmp983 + _tmp451*_tmp508 + _tmp519*_tmp996 + _tmp521*_tmp996 + _tmp522*(-_tmp390 + _tmp986);
    const double _tmp524 = -_tmp1000*_tmp391;
    const double _tmp525 = (85682365727.0/5000000000000.0)*_tmp524;
    const double _tmp526 = _tmp0*_tmp978;
    const double _tmp527 = _tmp387*_tmp51;
    const double _tmp528 = _tmp470 + _tmp500;
    const double _tmp529 = _tmp469 + _tmp528;
    const double _tmp1008 = (32563737.0/200000000.0)*m_wrist_3_link;
    const double _tmp530 = -_tmp1008 + _tmp529 - 822909156993.0/1000000000000.0;
    const double _tmp531 = (32181.0/800000.0)*_tmp526 + (32181.0/800000.0)*_tmp527;
    const double _tmp532 = _tmp0*((26673.0/160000.0)*m_wrist_3_link + 51851887.0/80000000.0) - _tmp530 - _tmp531;
    const double _tmp533 = -_tmp1001 + _tmp528 + (2970117.0/80000000.0)*_tmp978 - 128083755531.0/500000000000.0;
    const double _tmp534 = -_tmp531 - _tmp533;
    const double _tmp535 = (85682365727.0/5000000000000.0)*_tmp5;
    const double _tmp537 = (wrist_2_dot*wrist_2_dot);
    const double _tmp538 = _tmp537*_tmp984;
    const double _tmp539 = 8706130*_tmp11;
    const double _tmp540 = 189300*_tmp978;
    const double _tmp1009 = 3050111*_tmp982;
    const double _tmp1010 = 189300*_tmp11;
    const double _tmp1011 = m_wrist_3_link*(_tmp0*(_tmp1010*_tmp27 + 189300*_tmp992) + _tmp51*(_tmp1010*_tmp8 + 784500*_tmp50));
    const double _tmp1012 = _tmp1009 + _tmp1011 - _tmp539;
    const double _tmp541 = -_tmp1012*_tmp32 - _tmp3*(218300*m_wrist_3_link + 2659342) + _tmp540*_tmp56 + 850000*_tmp59 + 3050111*_tmp70 + 784500*_tmp980*_tmp983 + 300000*m_wrist_3_link + 4241800;
    const double _tmp542 = left_wheel_dot*right_wheel_dot;
    const double _tmp1013 = (1.0/423200000.0)*_tmp541;
    const double _tmp543 = _tmp1013*_tmp542;
    const double _tmp544 = (right_wheel_dot*right_wheel_dot);
    const double _tmp546 = (1.0/11500000000000.0)*elbow_dot;
    const double _tmp547 = 1127365727*_tmp27;
    const double _tmp1014 = 83427634273*_tmp21;
    const double _tmp549 = _tmp1014*_tmp8;
    const double _tmp550 = _tmp1014*_tmp27;
    const double _tmp551 = 83427634273*_tmp5;
    const double _tmp552 = _tmp551*_tmp984;
    const double _tmp553 = _tmp1000*_tmp552 + _tmp549*_tmp987 + _tmp550*_tmp996;
    const double _tmp554 = _tmp547*_tmp996 + _tmp553 + _tmp8*(1127365727*_tmp982 - 1127365727*_tmp983);
    const double _tmp555 = _tmp391*wrist_3_dot;
    const double _tmp1015 = _tmp554*_tmp555;
    const double _tmp557 = (1.0/11500000000000.0)*shoulder_lift_dot;
    const double _tmp558 = (1.0/11500000000000.0)*wrist_1_dot;
    const double _tmp559 = 84555000000*_tmp5;
    const double _tmp560 = 83427634273*_tmp984;
    const double _tmp561 = _tmp401*_tmp560;
    const double _tmp562 = _tmp27*_tmp560;
    const double _tmp563 = _tmp562*_tmp979;
    const double _tmp564 = _tmp562*_tmp981;
    const double _tmp565 = _tmp378*_tmp560;
    const double _tmp566 = 83427634273*_tmp994;
    const double _tmp567 = _tmp390*_tmp566;
    const double _tmp568 = _tmp161*_tmp566;
    const double _tmp569 = _tmp153*_tmp566;
    const double _tmp570 = _tmp403*_tmp566;
    const double _tmp571 = _tmp1000*_tmp559 + _tmp561 + _tmp563 + _tmp564 - _tmp565 + _tmp567 - _tmp568 - _tmp569 - _tmp570;
    const double _tmp572 = wrist_2_dot*wrist_3_dot;
    const double _tmp573 = (1.0/11500000000000.0)*_tmp572;
    const double _tmp574 = _tmp1014*_tmp403;
    const double _tmp575 = _tmp1014*_tmp153;
    const double _tmp576 = _tmp1014*_tmp161;
    const double _tmp577 = 83427634273*_tmp6;
    const double _tmp1016 = _tmp574 + _tmp575 + _tmp576;
    const double _tmp578 = _tmp1000*_tmp577 + _tmp6*(_tmp1014*_tmp390 - _tmp1016);
    const double _tmp579 = _tmp1016 + 549677365727*_tmp153 + 549677365727*_tmp161 + 549677365727*_tmp403 + _tmp578 - _tmp997*(_tmp1014 + 549677365727);
    const double _tmp1017 = _tmp579*wrist_2_dot;
    const double _tmp581 = 61164866*_tmp3;
    const double _tmp582 = 200240990*_tmp33;
    const double _tmp583 = 5020900*_tmp30;
    const double _tmp584 = 70152553*_tmp70;
    const double _tmp585 = 19550000*_tmp59;
    const double _tmp586 = 70152553*_tmp56;
    const double _tmp587 = 18043500*_tmp980;
    const double _tmp588 = _tmp587*_tmp983;
    const double _tmp589 = _tmp587*_tmp982;
    const double _tmp590 = 4353900*_tmp978;
    const double _tmp591 = _tmp56*_tmp590;
    const double _tmp592 = _tmp590*_tmp70;
    const double _tmp593 = 4353900*_tmp980;
    const double _tmp594 = _tmp153*_tmp593;
    const double _tmp595 = _tmp161*_tmp593;
    const double _tmp596 = 11767500*_tmp30;
    const double _tmp597 = 2839500*_tmp978;
    const double _tmp598 = 2839500*_tmp30;
    const double _tmp1018 = _tmp597 - 45751665;
    const double _tmp599 = _tmp1018*_tmp228 - _tmp1018*_tmp230 + 130591950*_tmp226 + 12750000*_tmp229 + 39890130*_tmp32 - _tmp596*_tmp987 - _tmp598*_tmp986 + 3274500*_tmp980;
    const double _tmp1019 = _tmp581 - _tmp582 + _tmp583 - _tmp584 - _tmp585 + _tmp586 - _tmp588 + _tmp589 - _tmp591 + _tmp592 + _tmp594 + _tmp595;
    const double _tmp600 = _tmp1019 + _tmp599;
    const double _tmp601 = (1.0/2116000000.0)*shoulder_pan_dot;
    const double _tmp602 = _tmp601*left_wheel_dot;
    const double _tmp603 = _tmp601*right_wheel_dot;
    const double _tmp604 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp605 = (1.0/920000000.0)*_tmp604;
    const double _tmp606 = 51655237500*_tmp978;
    const double _tmp607 = _tmp606*_tmp982;
    const double _tmp608 = _tmp606*_tmp983;
    const double _tmp609 = 51655237500*m_wrist_3_link;
    const double _tmp610 = _tmp153*_tmp609;
    const double _tmp611 = _tmp161*_tmp609;
    const double _tmp612 = _tmp391*_tmp551;
    const double _tmp613 = _tmp378*_tmp612;
    const double _tmp614 = 70987500000*_tmp978;
    const double _tmp615 = _tmp230*_tmp614;
    const double _tmp616 = 70987500000*_tmp30;
    const double _tmp617 = _tmp153*_tmp616;
    const double _tmp618 = _tmp161*_tmp616;
    const double _tmp619 = _tmp228*_tmp614;
    const double _tmp620 = _tmp27*_tmp612;
    const double _tmp621 = _tmp620*_tmp981;
    const double _tmp622 = _tmp620*_tmp979;
    const double _tmp623 = _tmp401*_tmp612;
    const double _tmp624 = _tmp391*_tmp566;
    const double _tmp625 = _tmp416*_tmp624;
    const double _tmp626 = _tmp221*_tmp624;
    const double _tmp627 = _tmp401*_tmp624;
    const double _tmp628 = _tmp391*_tmp560;
    const double _tmp629 = _tmp403*_tmp628;
    const double _tmp630 = _tmp153*_tmp628;
    const double _tmp631 = _tmp161*_tmp628;
    const double _tmp632 = _tmp378*_tmp624;
    const double _tmp633 = _tmp390*_tmp628;
    const double _tmp634 = 108847500000*_tmp978;
    const double _tmp635 = _tmp56*_tmp634;
    const double _tmp636 = 108847500000*_tmp980;
    const double _tmp637 = _tmp634*_tmp70 - _tmp635 + _tmp636*_tmp986;
    const double _tmp1020 = _tmp615 + _tmp617 + _tmp618 - _tmp619;
    const double _tmp1021 = _tmp607 - _tmp608 - _tmp610 - _tmp611 + _tmp613 - _tmp621 - _tmp622 - _tmp623 + _tmp625 + _tmp626 + _tmp627 + _tmp629 + _tmp630 + _tmp631 - _tmp632 - _tmp633;
    const double _tmp638 = -_tmp1020 - _tmp1021 + _tmp637;
    const double _tmp639 = _tmp638*wrist_1_dot;
    const double _tmp640 = (wrist_1_dot*wrist_1_dot);
    const double _tmp641 = (1.0/23000000000000.0)*_tmp640;
    const double _tmp642 = 345489260375*_tmp983;
    const double _tmp643 = 345489260375*_tmp982;
    const double _tmp644 = 1143791625000*_tmp228;
    const double _tmp645 = _tmp983*m_wrist_3_link;
    const double _tmp646 = 214070437500*_tmp645;
    const double _tmp647 = 214070437500*_tmp384;
    const double _tmp648 = 1143791625000*_tmp230;
    const double _tmp649 = 294187500000*_tmp30;
    const double _tmp650 = _tmp649*_tmp982;
    const double _tmp651 = _tmp649*_tmp983;
    const double _tmp652 = 1753813825000*_tmp70;
    const double _tmp653 = 451087500000*_tmp980;
    const double _tmp654 = _tmp653*_tmp983;
    const double _tmp655 = 1753813825000*_tmp56 - _tmp652 + _tmp653*_tmp982 - _tmp654;
    const double _tmp656 = _tmp638 - _tmp642 + _tmp643 - _tmp644 - _tmp646 + _tmp647 + _tmp648 - _tmp650 + _tmp651 + _tmp655;
    const double _tmp657 = _tmp546*shoulder_lift_dot;
    const double _tmp658 = (elbow_dot*elbow_dot);
    const double _tmp659 = (1.0/23000000000000.0)*_tmp658;
    const double _tmp660 = 5006024750000*_tmp33;
    const double _tmp661 = 488750000000*_tmp59;
    const double _tmp663 = _tmp644 - _tmp648 + _tmp650 - _tmp651;
    const double _tmp665 = _tmp1021 + _tmp642 - _tmp643 + _tmp646 - _tmp647;
    const double _tmp666 = 1998913813750*_tmp11 + 231943750000*_tmp154 + _tmp665;
    const double _tmp667 = -3264798750000*_tmp226 - 318750000000*_tmp229 + _tmp666;
    const double _tmp668 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp669 = (1.0/23000000000000.0)*_tmp668;
    const double _tmp670 = (83427634273.0/52900000000000.0)*left_wheel_dot;
    const double _tmp671 = _tmp188*_tmp21;
    const double _tmp672 = _tmp195*_tmp21;
    const double _tmp673 = _tmp200*_tmp21;
    const double _tmp674 = 2*_tmp188;
    const double _tmp675 = 2*_tmp9;
    const double _tmp676 = 2*_tmp85;
    const double _tmp677 = 2*_tmp117;
    const double _tmp678 = _tmp1*_tmp984;
    const double _tmp679 = 2*_tmp120;
    const double _tmp680 = 4*_tmp9;
    const double _tmp681 = _tmp12*_tmp188;
    const double _tmp682 = _tmp12*_tmp671;
    const double _tmp683 = 4*_tmp85;
    const double _tmp684 = 2*_tmp994;
    const double _tmp685 = 4*_tmp117;
    const double _tmp686 = _tmp116*_tmp195;
    const double _tmp687 = _tmp116*_tmp684;
    const double _tmp688 = _tmp120*_tmp684;
    const double _tmp689 = 4*_tmp125;
    const double _tmp690 = _tmp120*_tmp680;
    const double _tmp691 = 4*_tmp43;
    const double _tmp692 = 4*_tmp222;
    const double _tmp693 = _tmp672*_tmp685;
    const double _tmp694 = _tmp671*_tmp685;
    const double _tmp1022 = _tmp687 + _tmp688;
    const double _tmp1023 = _tmp683 - 1;
    const double _tmp1024 = -_tmp195 + _tmp671 + _tmp672;
    const double _tmp1025 = _tmp133 + _tmp138;
    const double _tmp1026 = _tmp691 + 1;
    const double _tmp695 = _tmp1022*_tmp117 + _tmp1023*_tmp200 - _tmp1023*_tmp673 - _tmp1024*_tmp675 + _tmp1024 - _tmp1026*_tmp191 - _tmp116*_tmp693 - _tmp120*_tmp694 - _tmp187 - _tmp188 - _tmp194 + _tmp211*(2*_tmp116 + _tmp679 - _tmp689) + _tmp5*(1 - _tmp676) + _tmp674*(_tmp12 + _tmp9) + _tmp677*(-_tmp1025 + _tmp207 + _tmp678) + _tmp678*(_tmp679 - _tmp690) + _tmp680*(-_tmp681 + _tmp682) - 2*_tmp682 + _tmp684*_tmp85 + _tmp685*(_tmp212 + _tmp686) + _tmp984*(2*_tmp125 + _tmp692) - _tmp994;
    const double _tmp1027 = _tmp391*_tmp695;
    const double _tmp697 = -_tmp1027*wrist_2_dot;
    const double _tmp698 = (83427634273.0/52900000000000.0)*right_wheel_dot;
    const double _tmp700 = _tmp1027*wrist_2_dot;
    const double _tmp701 = (83427634273.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp702 = _tmp6*_tmp984;
    const double _tmp703 = 2*_tmp195;
    const double _tmp704 = 2*_tmp200;
    const double _tmp705 = _tmp6*_tmp678;
    const double _tmp706 = _tmp207*_tmp6;
    const double _tmp707 = _tmp211*_tmp6;
    const double _tmp708 = 2*_tmp43;
    const double _tmp709 = 4*_tmp116;
    const double _tmp710 = 4*_tmp120;
    const double _tmp711 = _tmp677*_tmp702;
    const double _tmp712 = _tmp120*_tmp685;
    const double _tmp713 = 8*_tmp9;
    const double _tmp1028 = _tmp704 + _tmp711;
    const double _tmp1029 = _tmp1026 - _tmp683;
    const double _tmp1030 = 1 - _tmp712;
    const double _tmp1031 = _tmp207 + _tmp706;
    const double _tmp714 = _tmp1022 + _tmp1029*_tmp211 + _tmp1029*_tmp707 + _tmp1030*_tmp678 + _tmp1030*_tmp705 + _tmp1031 + _tmp116*(_tmp1028 + _tmp672*_tmp713 + _tmp703) + _tmp117*(_tmp674 + 8*_tmp682 + _tmp684 + _tmp703) + _tmp120*(_tmp1028 + _tmp671*_tmp713 + _tmp674) - _tmp133 - _tmp138 - _tmp140 - _tmp188*_tmp690 - _tmp191*_tmp689 - 8*_tmp222*_tmp994 + _tmp5*_tmp692 - _tmp671*_tmp710 - _tmp672*_tmp709 - _tmp673*(_tmp709 + _tmp710) - _tmp675*(_tmp1031 + _tmp678 + _tmp705) + _tmp677*(_tmp187 + _tmp194) - _tmp680*_tmp686 - _tmp681*_tmp685 - _tmp693 - _tmp694 + _tmp702*(-_tmp125*_tmp685 + _tmp676 - _tmp708 - 1) + _tmp984*(_tmp676 - _tmp708);
    const double _tmp715 = _tmp714*wrist_3_dot;
    const double _tmp717 = -_tmp714*wrist_3_dot;
    const double _tmp718 = 70987500000*_tmp980;
    const double _tmp719 = _tmp378*_tmp718;
    const double _tmp720 = _tmp422*_tmp614;
    const double _tmp721 = _tmp424*_tmp614;
    const double _tmp722 = _tmp401*_tmp718;
    const double _tmp723 = 185632312500*_tmp387;
    const double _tmp724 = 1082472444690*_tmp117;
    const double _tmp725 = 44793112500*_tmp144;
    const double _tmp726 = 185632312500*_tmp8;
    const double _tmp727 = 185632312500*_tmp978;
    const double _tmp728 = 2164944889380*_tmp9;
    const double _tmp729 = _tmp116*_tmp728;
    const double _tmp730 = _tmp116*_tmp577;
    const double _tmp731 = _tmp1014*_tmp116;
    const double _tmp732 = _tmp120*_tmp728;
    const double _tmp733 = _tmp120*_tmp577;
    const double _tmp734 = _tmp1014*_tmp120;
    const double _tmp735 = 2164944889380*_tmp117;
    const double _tmp736 = _tmp1*_tmp735;
    const double _tmp737 = _tmp12*_tmp735;
    const double _tmp738 = _tmp117*_tmp577;
    const double _tmp739 = _tmp1014*_tmp117;
    const double _tmp740 = _tmp12*_tmp51;
    const double _tmp741 = _tmp740*_tmp978;
    const double _tmp742 = 201131250000*_tmp741;
    const double _tmp743 = 89586225000*_tmp25;
    const double _tmp744 = _tmp116*_tmp743;
    const double _tmp745 = 89586225000*_tmp23;
    const double _tmp746 = _tmp120*_tmp743;
    const double _tmp747 = _tmp117*_tmp745;
    const double _tmp748 = 89586225000*_tmp12*_tmp144;
    const double _tmp749 = _tmp0*_tmp8;
    const double _tmp750 = _tmp35*_tmp749;
    const double _tmp751 = 201131250000*_tmp750;
    const double _tmp752 = _tmp101*_tmp161;
    const double _tmp753 = 201131250000*_tmp752;
    const double _tmp754 = _tmp11*_tmp981;
    const double _tmp755 = _tmp754*_tmp978;
    const double _tmp756 = 201131250000*_tmp755;
    const double _tmp757 = 166855268546*_tmp984;
    const double _tmp758 = _tmp188*_tmp757;
    const double _tmp759 = _tmp195*_tmp757;
    const double _tmp760 = _tmp200*_tmp757;
    const double _tmp761 = 371264625000*_tmp8;
    const double _tmp762 = 371264625000*_tmp978;
    const double _tmp763 = _tmp120*_tmp63;
    const double _tmp764 = _tmp153*_tmp979;
    const double _tmp765 = _tmp764*m_wrist_3_link;
    const double _tmp766 = 4329889778760*_tmp9;
    const double _tmp767 = _tmp125*_tmp766;
    const double _tmp768 = 166855268546*_tmp6;
    const double _tmp769 = _tmp125*_tmp768;
    const double _tmp770 = 166855268546*_tmp21;
    const double _tmp771 = _tmp125*_tmp770;
    const double _tmp772 = _tmp768*_tmp9;
    const double _tmp773 = _tmp116*_tmp772;
    const double _tmp774 = _tmp770*_tmp9;
    const double _tmp775 = _tmp116*_tmp774;
    const double _tmp776 = _tmp6*_tmp731;
    const double _tmp777 = _tmp122*_tmp766;
    const double _tmp778 = _tmp122*_tmp768;
    const double _tmp779 = _tmp122*_tmp770;
    const double _tmp780 = _tmp120*_tmp772;
    const double _tmp781 = _tmp120*_tmp774;
    const double _tmp782 = _tmp6*_tmp734;
    const double _tmp783 = _tmp117*_tmp43;
    const double _tmp784 = 4329889778760*_tmp783;
    const double _tmp785 = _tmp117*_tmp768;
    const double _tmp786 = _tmp1*_tmp785;
    const double _tmp787 = _tmp117*_tmp770;
    const double _tmp788 = _tmp1*_tmp787;
    const double _tmp789 = _tmp12*_tmp785;
    const double _tmp790 = _tmp12*_tmp787;
    const double _tmp791 = _tmp6*_tmp739;
    const double _tmp792 = 4329889778760*_tmp222;
    const double _tmp793 = 179172450000*_tmp125*_tmp25;
    const double _tmp794 = 179172450000*_tmp120*_tmp66;
    const double _tmp795 = 179172450000*_tmp117*_tmp72;
    const double _tmp796 = 179172450000*_tmp764*_tmp978;
    const double _tmp797 = 333710537092*_tmp188;
    const double _tmp798 = _tmp207*_tmp797;
    const double _tmp799 = _tmp211*_tmp797;
    const double _tmp800 = 333710537092*_tmp215;
    const double _tmp801 = _tmp85*_tmp984;
    const double _tmp802 = 333710537092*_tmp5*_tmp801;
    const double _tmp803 = 333710537092*_tmp191;
    const double _tmp804 = _tmp133*_tmp803;
    const double _tmp805 = _tmp138*_tmp803;
    const double _tmp806 = 333710537092*_tmp6;
    const double _tmp807 = _tmp806*_tmp9;
    const double _tmp808 = _tmp125*_tmp807;
    const double _tmp809 = 333710537092*_tmp21;
    const double _tmp810 = _tmp809*_tmp9;
    const double _tmp811 = _tmp125*_tmp810;
    const double _tmp812 = _tmp6*_tmp771;
    const double _tmp813 = _tmp6*_tmp775;
    const double _tmp814 = _tmp122*_tmp807;
    const double _tmp815 = _tmp122*_tmp810;
    const double _tmp816 = _tmp6*_tmp779;
    const double _tmp817 = _tmp6*_tmp781;
    const double _tmp818 = _tmp783*_tmp806;
    const double _tmp819 = _tmp783*_tmp809;
    const double _tmp820 = _tmp6*_tmp788;
    const double _tmp821 = _tmp6*_tmp790;
    const double _tmp822 = _tmp222*_tmp806;
    const double _tmp823 = _tmp222*_tmp809;
    const double _tmp824 = 667421074184*_tmp208*_tmp9;
    const double _tmp825 = 667421074184*_tmp200*_tmp801;
    const double _tmp826 = 667421074184*_tmp117;
    const double _tmp827 = _tmp194*_tmp195*_tmp826;
    const double _tmp828 = _tmp187*_tmp188*_tmp826;
    const double _tmp829 = _tmp21*_tmp808;
    const double _tmp830 = _tmp21*_tmp814;
    const double _tmp831 = _tmp21*_tmp818;
    const double _tmp832 = _tmp21*_tmp822;
    const double _tmp1032 = _tmp23 + _tmp35;
    const double _tmp1033 = _tmp727 + 1082472444690;
    const double _tmp833 = _tmp1032*_tmp726 - _tmp1033*_tmp116 + 44793112500*_tmp110 + 44793112500*_tmp113 - _tmp120*(_tmp1033 + _tmp745) + 2164944889380*_tmp122 + _tmp125*(_tmp762 + 2164944889380) - 89586225000*_tmp151 + _tmp552 - _tmp72*_tmp761 - _tmp723 - _tmp724 + _tmp725 + _tmp729 + _tmp730 - _tmp731 + _tmp732 + _tmp733 - _tmp734 + _tmp736 + _tmp737 + _tmp738 - _tmp739 + _tmp742 - _tmp744 - _tmp746 - _tmp747 - _tmp748 - _tmp751 + _tmp753 + _tmp756 - _tmp758 - _tmp759 - _tmp760 + 371264625000*_tmp763 + 371264625000*_tmp765 - _tmp767 - _tmp769 + _tmp771 - _tmp773 + _tmp775 - _tmp776 - _tmp777 - _tmp778 + _tmp779 - _tmp780 + _tmp781 - _tmp782 - _tmp784 - _tmp786 + _tmp788 - _tmp789 + _tmp790 - _tmp791 + _tmp792 + _tmp793 + _tmp794 + _tmp795 - _tmp796 + _tmp798 + _tmp799 + _tmp800 - _tmp802 - _tmp804 - _tmp805 + _tmp808 - _tmp811 + _tmp812 + _tmp813 + _tmp814 - _tmp815 + _tmp816 + _tmp817 + _tmp818 - _tmp819 + _tmp820 + _tmp821 - _tmp822 + _tmp823 - _tmp824 + _tmp825 + _tmp827 + _tmp828 - _tmp829 - _tmp830 - _tmp831 + _tmp832;
    const double _tmp834 = -_tmp719 + _tmp720 + _tmp721 + _tmp722 + _tmp833;
    const double _tmp835 = 108847500000*_tmp30;
    const double _tmp836 = _tmp378*_tmp835;
    const double _tmp837 = _tmp397*_tmp634;
    const double _tmp838 = _tmp399*_tmp634;
    const double _tmp839 = _tmp401*_tmp835;
    const double _tmp1034 = -_tmp836 + _tmp837 + _tmp838 + _tmp839;
    const double _tmp841 = _tmp1034 + _tmp834;
    const double _tmp842 = (1.0/52900000000000.0)*left_wheel_dot;
    const double _tmp843 = _tmp842*wrist_1_dot;
    const double _tmp845 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp846 = _tmp845*wrist_1_dot;
    const double _tmp847 = _tmp558*shoulder_pan_dot;
    const double _tmp848 = 3240742937500*_tmp51;
    const double _tmp849 = _tmp154*_tmp981;
    const double _tmp850 = -_tmp1032*_tmp761 - 814093425000*_tmp110 + _tmp116*(_tmp762 - 1730760784965) + _tmp120*_tmp762 + 3461521569930*_tmp122 + _tmp125*(3461521569930 - 742529250000*_tmp978) + 1628186850000*_tmp148 + 1628186850000*_tmp151 - _tmp552 + 742529250000*_tmp72*_tmp8 + _tmp723 + _tmp724 - _tmp725 - _tmp729 - _tmp730 + _tmp731 - _tmp732 - _tmp733 + _tmp734 - _tmp736 - _tmp737 - _tmp738 + _tmp739 + _tmp744 + _tmp746 + _tmp747 + _tmp748 + _tmp758 + _tmp759 + _tmp760 - 742529250000*_tmp763 - 742529250000*_tmp765 + _tmp767 + _tmp769 - _tmp771 + _tmp773 - _tmp775 + _tmp776 + _tmp777 + _tmp778 - _tmp779 + _tmp780 - _tmp781 + _tmp782 + _tmp784 + _tmp786 - _tmp788 + _tmp789 - _tmp790 + _tmp791 - _tmp792 - _tmp793 - _tmp794 - _tmp795 + _tmp796 - _tmp798 - _tmp799 - _tmp800 + _tmp802 + _tmp804 + _tmp805 - _tmp808 + _tmp811 - _tmp812 - _tmp813 - _tmp814 + _tmp815 - _tmp816 - _tmp817 - _tmp818 + _tmp819 - _tmp820 - _tmp821 + _tmp822 - _tmp823 + _tmp824 - _tmp825 - _tmp827 - _tmp828 + _tmp829 + _tmp830 + _tmp831 - _tmp832;
    const double _tmp851 = -814093425000*_tmp113 + _tmp12*_tmp848 - 1730760784965*_tmp120 - _tmp742 + _tmp751 - _tmp753 + 3240742937500*_tmp754 - _tmp756 + 833531250000*_tmp849 + _tmp850 + 833531250000*_tmp98;
    const double _tmp852 = 294187500000*_tmp980;
    const double _tmp853 = 1143791625000*_tmp422 + 1143791625000*_tmp424 + _tmp719 - _tmp720 - _tmp721 - _tmp722 + _tmp852*_tmp996;
    const double _tmp854 = _tmp851 + _tmp853;
    const double _tmp855 = 1753813825000*_tmp397;
    const double _tmp856 = 1753813825000*_tmp399;
    const double _tmp857 = 451087500000*_tmp30;
    const double _tmp858 = _tmp857*_tmp981;
    const double _tmp859 = _tmp857*_tmp979;
    const double _tmp1035 = _tmp855 + _tmp856 + _tmp858 + _tmp859;
    const double _tmp861 = -_tmp1034 + _tmp1035;
    const double _tmp862 = _tmp854 + _tmp861;
    const double _tmp863 = (1.0/52900000000000.0)*elbow_dot;
    const double _tmp864 = _tmp863*left_wheel_dot;
    const double _tmp865 = _tmp863*right_wheel_dot;
    const double _tmp866 = _tmp546*shoulder_pan_dot;
    const double _tmp867 = 5006024750000*_tmp227;
    const double _tmp868 = 488750000000*_tmp375;
    const double _tmp869 = _tmp51*m_wrist_3_link;
    const double _tmp870 = _tmp109*_tmp8;
    const double _tmp871 = 89031575000*_tmp113 + 6874639719585*_tmp120 + 201131250000*_tmp51*_tmp978 + 6481485875000*_tmp740 - 402262500000*_tmp741 + 402262500000*_tmp750 - 402262500000*_tmp752 + 6481485875000*_tmp754 - 402262500000*_tmp755 - _tmp848 + 1667062500000*_tmp849 + _tmp850 - 833531250000*_tmp869 - 201131250000*_tmp870 + 1667062500000*_tmp98;
    const double _tmp872 = 318750000000*_tmp442 + 3264798750000*_tmp55 + _tmp853 + _tmp871;
    const double _tmp1036 = _tmp867 + _tmp868;
    const double _tmp873 = _tmp1036 + _tmp861 + _tmp872;
    const double _tmp874 = _tmp842*shoulder_lift_dot;
    const double _tmp875 = _tmp845*shoulder_lift_dot;
    const double _tmp876 = _tmp557*shoulder_pan_dot;
    const double _tmp877 = (left_wheel_dot*left_wheel_dot);
    const double _tmp881 = -_tmp1019 + _tmp599;
    const double _tmp883 = _tmp1020 + _tmp637;
    const double _tmp884 = _tmp1021 + _tmp883;
    const double _tmp885 = _tmp884*wrist_1_dot;
    const double _tmp886 = _tmp655 + _tmp663 + _tmp883;
    const double _tmp887 = _tmp665 + _tmp886;
    const double _tmp888 = -_tmp1034 + _tmp834;
    const double _tmp890 = _tmp1034 - _tmp1035;
    const double _tmp891 = _tmp854 + _tmp890;
    const double _tmp893 = -_tmp1036 + _tmp872 + _tmp890;
    const double _tmp895 = _tmp508*_tmp537;
    const double _tmp896 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp897 = (1.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp898 = (1.0/2500000000000.0)*wrist_1_dot;
    const double _tmp899 = (1.0/2500000000000.0)*_tmp572;
    const double _tmp900 = _tmp1021*wrist_1_dot;
    const double _tmp901 = (83427634273.0/11500000000000.0)*right_wheel_dot;
    const double _tmp902 = (83427634273.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp903 = (83427634273.0/11500000000000.0)*left_wheel_dot;
    const double _tmp905 = _tmp558*left_wheel_dot;
    const double _tmp906 = _tmp558*right_wheel_dot;
    const double _tmp907 = _tmp833*shoulder_pan_dot;
    const double _tmp908 = _tmp546*left_wheel_dot;
    const double _tmp910 = _tmp546*right_wheel_dot;
    const double _tmp911 = -_tmp851*shoulder_pan_dot;
    const double _tmp912 = _tmp557*left_wheel_dot;
    const double _tmp914 = _tmp557*right_wheel_dot;
    const double _tmp915 = -_tmp871*shoulder_pan_dot;
    const double _tmp916 = 3050111*_tmp983;
    const double _tmp917 = 784500*_tmp645;
    const double _tmp918 = _tmp540*_tmp982;
    const double _tmp919 = (1.0/2000000.0)*g;
    const double _tmp920 = (1.0/5000000000000.0)*_tmp604;
    const double _tmp921 = (1.0/105800000000000.0)*_tmp877;
    const double _tmp922 = (1.0/105800000000000.0)*_tmp544;
    const double _tmp923 = 3050111*_tmp51;
    const double _tmp924 = -189300*_tmp51*_tmp978 + 784500*_tmp869 + 189300*_tmp870 + _tmp923;
    const double _tmp926 = (1.0/11500000000000.0)*left_wheel_dot;
    const double _tmp927 = (1.0/11500000000000.0)*right_wheel_dot;
    const double _tmp928 = _tmp927*shoulder_pan_dot;
    const double _tmp929 = (1.0/52900000000000.0)*_tmp542;
    const double _tmp930 = elbow_dot*shoulder_lift_dot;
    const double _tmp931 = -1700*_tmp27*_tmp51 + 1700*_tmp749 + 1569*_tmp8;
    const double _tmp933 = (1893.0/80000000.0)*m_wrist_3_link;
    const double _tmp934 = elbow_dot*wrist_1_dot;
    const double _tmp935 = -1893.0/40000000.0*_tmp931*m_wrist_3_link;
    const double _tmp936 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp937 = -633105000000*_tmp153 - 633105000000*_tmp161 + 633105000000*_tmp390 - 633105000000*_tmp403 + _tmp552*(_tmp1002 - _tmp378) + _tmp578;
    const double _tmp938 = _tmp937*wrist_2_dot;
    const double _tmp939 = (1.0/2500000000000.0)*shoulder_pan_dot;
    const double _tmp941 = _tmp926*wrist_2_dot;
    const double _tmp942 = 84555000000*_tmp27;
    const double _tmp943 = 84555000000*_tmp8;
    const double _tmp944 = _tmp553 - _tmp942*_tmp996 - _tmp943*_tmp987;
    const double _tmp945 = _tmp555*_tmp944;
    const double _tmp946 = _tmp926*wrist_3_dot;
    const double _tmp1037 = _tmp391*_tmp944;
    const double _tmp948 = _tmp21 - 1;
    const double _tmp949 = (83427634273.0/2500000000000.0)*_tmp392;
    const double _tmp1038 = _tmp948*_tmp949;
    const double _tmp950 = -_tmp1038*wrist_2_dot;
    const double _tmp951 = _tmp6 - 1;
    const double _tmp1039 = _tmp484*_tmp951;
    const double _tmp952 = -_tmp1039*wrist_3_dot;
    const double _tmp1040 = _tmp938 + _tmp945;
    const double _tmp1041 = elbow_dot + shoulder_lift_dot + wrist_1_dot;
    const double _tmp953 = -_tmp1037*_tmp946 + _tmp1040*_tmp927 + _tmp1040*_tmp939 + _tmp1041*_tmp950 + _tmp1041*_tmp952 + _tmp391*_tmp899*(_tmp1014 - 84555000000) + _tmp5*_tmp895 - _tmp937*_tmp941;
    const double _tmp954 = 189300*m_wrist_3_link;
    const double _tmp955 = (2970117.0/80000000.0)*_tmp387;
    const double _tmp956 = (2970117.0/40000000.0)*_tmp387;
    const double _tmp957 = _tmp1014 + 1127365727;
    const double _tmp958 = _tmp555*_tmp957;
    const double _tmp960 = _tmp506*_tmp948;
    const double _tmp961 = 1127365727*_tmp5;
    const double _tmp962 = _tmp1000*_tmp961 - _tmp561 - _tmp563 - _tmp564 + _tmp565 - _tmp567 + _tmp568 + _tmp569 + _tmp570;
    const double _tmp964 = _tmp962*wrist_3_dot;
    const double _tmp965 = -_tmp937*shoulder_pan_dot;
    const double _tmp966 = (83427634273.0/52900000000000.0)*_tmp542;
    const double _tmp967 = _tmp701*left_wheel_dot;
    const double _tmp968 = _tmp701*right_wheel_dot;
    const double _tmp969 = (83427634273.0/105800000000000.0)*_tmp1027;
    const double _tmp970 = (83427634273.0/5000000000000.0)*_tmp604;
    const double _tmp971 = _tmp391*_tmp957*wrist_2_dot;
    const double _tmp973 = _tmp508*_tmp951;
    const double _tmp975 = -_tmp1037*shoulder_pan_dot;
    const double _tmp976 = -_tmp962*wrist_2_dot;
    const double _tmp977 = (83427634273.0/105800000000000.0)*_tmp714;
    const double _tmp1042 = (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    const double _tmp1043 = _tmp476 + 346152156993.0/500000000000.0;
    const double _tmp1044 = _tmp481 - _tmp483 - _tmp485;
    const double _tmp1046 = -_tmp1015 - _tmp1017;
    const double _tmp1047 = _tmp657 + _tmp659;
    const double _tmp1048 = _tmp700 + _tmp715;
    const double _tmp1049 = _tmp846 + _tmp847;
    const double _tmp1050 = _tmp1046 + _tmp639;
    const double _tmp1051 = _tmp603 + _tmp605;
    const double _tmp1052 = _tmp865 + _tmp866;
    const double _tmp1053 = _tmp875 + _tmp876;
    const double _tmp1054 = 108847500000*_tmp11;
    const double _tmp1055 = _tmp660 + _tmp661;
    const double _tmp1056 = _tmp1015 + _tmp1017;
    const double _tmp1057 = _tmp698 + _tmp701;
    const double _tmp1058 = _tmp1056 + _tmp885;
    const double _tmp1059 = _tmp901 + _tmp902;
    const double _tmp1060 = _tmp1056 + _tmp900;
    const double _tmp1061 = _tmp920 + _tmp928;
    const double _tmp1062 = _tmp934 + _tmp936;
    const double _tmp1063 = _tmp966 + _tmp967;
    const double _tmp1064 = _tmp968 + _tmp970;
    const double _tmp1065 = _tmp927 + _tmp939;
    const double _tmp1066 = _tmp544 + _tmp877;
    const double _tmp1067 = _tmp905 + _tmp908 + _tmp912;
    const double _tmp1068 = _tmp906 + _tmp910 + _tmp914;
    const double _tmp1069 = _tmp896 + _tmp897 + _tmp898;
    const double _tmp1070 = _tmp1062 + _tmp930;
    const double _tmp1071 = _tmp640 + _tmp658 + _tmp668;
    /* Outputs */
    double _blk_Mr[64] = {0.0};
    _blk_Mr[0] = _tmp1042 + _tmp225 + _tmp234;
    _blk_Mr[1] = _tmp235;
    _blk_Mr[2] = _tmp371;
    _blk_Mr[3] = _tmp444;
    _blk_Mr[4] = -_tmp441;
    _blk_Mr[5] = -_tmp421;
    _blk_Mr[6] = -_tmp452;
    _blk_Mr[7] = _tmp456;
    _blk_Mr[8] = _tmp235;
    _blk_Mr[9] = _tmp10 - _tmp100 - _tmp103 + _tmp1042 - _tmp106 + _tmp108 + _tmp112 + _tmp114 + _tmp115 + _tmp119 + _tmp121 - _tmp124 - _tmp126 - _tmp128 - _tmp129 + _tmp13 - _tmp131 - _tmp132 - _tmp137 - _tmp139 - _tmp141 - _tmp143 - _tmp146 - _tmp147 - _tmp15 - _tmp150 - _tmp152 - _tmp156 - _tmp158 - _tmp16 - _tmp160 - _tmp162 + _tmp163 + _tmp165 + _tmp166 + _tmp167 + _tmp169 - _tmp17 + _tmp170 - _tmp173 - _tmp175 - _tmp176 + _tmp178 - _tmp18 + _tmp180 + _tmp182 + _tmp184 + _tmp186 - _tmp19 + _tmp190 + _tmp192 + _tmp193 + _tmp197 + _tmp198 + _tmp199 - _tmp2 + _tmp202 + _tmp203 + _tmp204 + _tmp205 + _tmp206 - _tmp210 - _tmp214 - _tmp217 - _tmp218 - _tmp219 - _tmp22 - _tmp220 + _tmp224 - _tmp234 - _tmp24 - _tmp26 - _tmp29 - _tmp31 + _tmp34 + _tmp36 + _tmp38 - _tmp4 + _tmp40 + _tmp41 + _tmp42 + _tmp44 - _tmp46 - _tmp48 - _tmp49 - _tmp54 - _tmp57 + _tmp60 + _tmp62 + _tmp64 + _tmp65 + _tmp67 + _tmp69 + _tmp7 + _tmp71 + _tmp73 + _tmp75 + _tmp77 + _tmp78 + _tmp79 + _tmp80 + _tmp81 + _tmp83 - _tmp86 - _tmp88 - _tmp89 - _tmp90 - _tmp91 - _tmp93 - _tmp95 - _tmp97;
    _blk_Mr[10] = _tmp457;
    _blk_Mr[11] = _tmp458;
    _blk_Mr[12] = _tmp460;
    _blk_Mr[13] = _tmp459;
    _blk_Mr[14] = _tmp452;
    _blk_Mr[15] = _tmp462;
    _blk_Mr[16] = _tmp371;
    _blk_Mr[17] = _tmp457;
    _blk_Mr[18] = _tmp1*(-_tmp1008 - _tmp463 + _tmp470 + _tmp477 - 346152156993.0/1000000000000.0) - 26673.0/80000.0*_tmp102 + _tmp1043*_tmp43 - _tmp1043*_tmp85 + _tmp1044*_tmp116 + _tmp1044*_tmp120 + _tmp12*((51851887.0/40000000.0)*_tmp0 - _tmp463 + _tmp469 + _tmp470 + _tmp477 + 1374927943917.0/1000000000000.0) - 108247244469.0/125000000000.0*_tmp127 - 32563737.0/100000000.0*_tmp142 - 32181.0/400000.0*_tmp155 + (32181.0/400000.0)*_tmp164 + (2970117.0/20000000.0)*_tmp177 + (3583449.0/100000000.0)*_tmp179 + (3583449.0/100000000.0)*_tmp181 + (3583449.0/100000000.0)*_tmp183 + _tmp187*(_tmp496 + _tmp498) + _tmp191*(_tmp496 + _tmp497) + _tmp194*(_tmp497 + _tmp498) - 83427634273.0/625000000000.0*_tmp209 + _tmp21*(_tmp465 + _tmp466 + _tmp467 + _tmp478 + _tmp479) - 83427634273.0/625000000000.0*_tmp213 - 83427634273.0/625000000000.0*_tmp216 + (83427634273.0/625000000000.0)*_tmp223 + (3561263.0/200000000.0)*_tmp35 - _tmp465 - _tmp466 - _tmp467 - _tmp469 - _tmp472 - _tmp474 - _tmp475 - _tmp479 + _tmp480*(_tmp110 + _tmp113) - _tmp482*(_tmp122 + _tmp125) - _tmp484*(_tmp1025 + _tmp140) - _tmp486*(_tmp148 + _tmp151) + _tmp487 + _tmp489 + _tmp490 - _tmp492 - _tmp493 - _tmp494 + _tmp495*(_tmp127 + _tmp172 + _tmp174) + _tmp500 - 51851887.0/40000000.0*_tmp53 + _tmp6*(-_tmp472 - _tmp474 - _tmp475 + _tmp487 + _tmp489 + _tmp490 - _tmp492 - _tmp493 - _tmp494) + (26673.0/80000.0)*_tmp61 + (2970117.0/40000000.0)*_tmp63 + (3583449.0/200000000.0)*_tmp66 + (3583449.0/200000000.0)*_tmp68 + (32563737.0/100000000.0)*_tmp72 + (108247244469.0/125000000000.0)*_tmp82 + _tmp9*(-_tmp1001 + _tmp470 + 108247244469.0/500000000000.0) - 3583449.0/100000000.0*_tmp92 - 2970117.0/20000000.0*_tmp94 - 32181.0/400000.0*_tmp96 - 32181.0/400000.0*_tmp99 + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    _blk_Mr[19] = _tmp516;
    _blk_Mr[20] = _tmp515;
    _blk_Mr[21] = _tmp517;
    _blk_Mr[22] = _tmp523;
    _blk_Mr[23] = _tmp525;
    _blk_Mr[24] = _tmp444;
    _blk_Mr[25] = _tmp458;
    _blk_Mr[26] = _tmp516;
    _blk_Mr[27] = _tmp0*((26673.0/80000.0)*m_wrist_3_link + 51851887.0/40000000.0) - 32181.0/400000.0*_tmp526 - 32181.0/400000.0*_tmp527 - _tmp529 + (68688737.0/200000000.0)*m_wrist_3_link + 2559096657903.0/1000000000000.0;
    _blk_Mr[28] = _tmp532;
    _blk_Mr[29] = _tmp534;
    _blk_Mr[30] = _tmp509;
    _blk_Mr[31] = _tmp535;
    _blk_Mr[32] = -_tmp441;
    _blk_Mr[33] = _tmp460;
    _blk_Mr[34] = _tmp515;
    _blk_Mr[35] = _tmp532;
    _blk_Mr[36] = -_tmp530;
    _blk_Mr[37] = -_tmp533;
    _blk_Mr[38] = _tmp509;
    _blk_Mr[39] = _tmp535;
    _blk_Mr[40] = -_tmp421;
    _blk_Mr[41] = _tmp459;
    _blk_Mr[42] = _tmp517;
    _blk_Mr[43] = _tmp534;
    _blk_Mr[44] = -_tmp533;
    _blk_Mr[45] = _tmp1001 - _tmp464 - _tmp470 + _tmp499 + 128083755531.0/500000000000.0;
    _blk_Mr[46] = _tmp509;
    _blk_Mr[47] = _tmp535;
    _blk_Mr[48] = -_tmp452;
    _blk_Mr[49] = _tmp452;
    _blk_Mr[50] = _tmp523;
    _blk_Mr[51] = _tmp509;
    _blk_Mr[52] = _tmp509;
    _blk_Mr[53] = _tmp509;
    _blk_Mr[54] = _tmp470 + 1182782365727.0/5000000000000.0;
    _blk_Mr[56] = _tmp456;
    _blk_Mr[57] = _tmp462;
    _blk_Mr[58] = _tmp525;
    _blk_Mr[59] = _tmp535;
    _blk_Mr[60] = _tmp535;
    _blk_Mr[61] = _tmp535;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = _tmp1000*_tmp408*_tmp538 - _tmp1013*_tmp544 + _tmp1046*_tmp558 + _tmp1047*_tmp656 + _tmp1048*_tmp698 + _tmp1048*_tmp701 - _tmp1049*_tmp841 + _tmp1050*_tmp546 + _tmp1050*_tmp557 + _tmp543 + _tmp571*_tmp573 + _tmp600*(_tmp1051 - _tmp602) + _tmp638*_tmp641 + _tmp669*(-_tmp1020 - _tmp1055 + _tmp32*(1753813825000*_tmp982 + m_wrist_3_link*(_tmp0*(_tmp1054*_tmp27 + 108847500000*_tmp992) + _tmp51*(_tmp1054*_tmp8 + 451087500000*_tmp50))) - _tmp635 - _tmp652 - _tmp654 - _tmp663 - _tmp667) + _tmp670*(_tmp697 + _tmp717) + _tmp841*_tmp843 + _tmp862*(_tmp1052 - _tmp864) + _tmp873*(_tmp1053 - _tmp874);
    _blk_Vr[1] = -_tmp1013*_tmp877 + _tmp1047*_tmp887 + _tmp1048*_tmp670 + _tmp1049*_tmp888 - _tmp1051*_tmp881 - _tmp1052*_tmp891 - _tmp1053*_tmp893 + _tmp1056*_tmp558 + _tmp1057*_tmp697 + _tmp1057*_tmp717 + _tmp1058*_tmp546 + _tmp1058*_tmp557 + (83427634273.0/23000000000000.0)*_tmp524*_tmp538 + _tmp543 - _tmp571*_tmp573 + _tmp602*_tmp881 + _tmp641*_tmp884 + _tmp669*(-_tmp1055 + _tmp667 + _tmp886) - _tmp843*_tmp888 + _tmp864*_tmp891 + _tmp874*_tmp893;
    _blk_Vr[2] = (1.0/5000000000000.0)*_tmp1021*_tmp640 + _tmp1048*_tmp903 + _tmp1059*_tmp697 + _tmp1059*_tmp717 + _tmp524*_tmp895 + (3.0/423200000.0)*_tmp542*(_tmp1012*_tmp3 - _tmp228*_tmp540 - 850000*_tmp229 - 3050111*_tmp230 - 2659342*_tmp32 - 218300*_tmp980 - 784500*_tmp990) + (1.0/4232000000.0)*_tmp544*_tmp881 - _tmp571*_tmp899 + (1.0/4232000000.0)*_tmp600*_tmp877 + (1.0/5000000000000.0)*_tmp658*_tmp665 + (1.0/5000000000000.0)*_tmp666*_tmp668 - _tmp833*_tmp905 + _tmp833*_tmp906 + _tmp851*_tmp908 - _tmp851*_tmp910 + _tmp871*_tmp912 - _tmp871*_tmp914 + _tmp896*(_tmp1060 + _tmp665*shoulder_lift_dot + _tmp911) + _tmp897*(_tmp1060 + _tmp915) + _tmp898*(_tmp1056 + _tmp907);
    _blk_Vr[3] = _tmp1061*_tmp871 + _tmp1062*_tmp935 - _tmp640*_tmp931*_tmp933 - _tmp872*_tmp929 + _tmp873*_tmp921 + _tmp893*_tmp922 + _tmp915*_tmp926 + _tmp919*(_tmp1009 + _tmp1011 - 850000*_tmp154 - _tmp539 - _tmp916 - _tmp917 - _tmp918) - _tmp924*((17.0/80000000.0)*_tmp658 + (17.0/40000000.0)*_tmp930) + _tmp953;
    _blk_Vr[4] = _tmp1061*_tmp851 - _tmp1062*_tmp956 - _tmp640*_tmp955 + (17.0/80000000.0)*_tmp668*_tmp924 - _tmp854*_tmp929 + _tmp862*_tmp921 + _tmp891*_tmp922 + _tmp911*_tmp926 + _tmp919*(784500*_tmp384 + _tmp50*_tmp923 + _tmp540*_tmp983 - _tmp916 - _tmp917 - _tmp918 + _tmp954*_tmp986) + _tmp953;
    _blk_Vr[5] = (1893.0/20000.0)*_tmp1000*g*m_wrist_3_link - _tmp1061*_tmp833 + _tmp658*_tmp955 + _tmp668*_tmp931*_tmp933 + _tmp834*_tmp929 - _tmp841*_tmp921 - _tmp888*_tmp922 + _tmp907*_tmp926 + _tmp930*_tmp956 + _tmp953;
    _blk_Vr[6] = -_tmp1027*_tmp1063 + _tmp1027*_tmp1064 + _tmp1038*_tmp1070 + _tmp1065*_tmp964 + _tmp1066*_tmp969 + _tmp1067*_tmp937 - _tmp1068*_tmp937 + _tmp1069*_tmp958 + _tmp1069*_tmp965 + _tmp1071*_tmp960 - _tmp484*_tmp572 - _tmp946*_tmp962;
    _blk_Vr[7] = _tmp1037*_tmp1067 - _tmp1037*_tmp1068 + _tmp1039*_tmp1070 - _tmp1063*_tmp714 + _tmp1064*_tmp714 + _tmp1065*_tmp976 + _tmp1066*_tmp977 - _tmp1069*_tmp971 + _tmp1069*_tmp975 + _tmp1071*_tmp973 + _tmp895 + _tmp941*_tmp962;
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
    /* Total ops: 2982 */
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
    1, {8, 1}, 8, 2982,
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
    /* Intermediate terms (12) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 196125000*m_wrist_3_link;
    const double _tmp7 = nhgen_cos(wrist_1);
    const double _tmp8 = nhgen_sin(wrist_1);
    const double _tmp9 = _tmp6 + 762527750;
    const double _tmp10 = 47325000*_tmp8;
    const double _tmp11 = 47325000*_tmp7;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/500000000.0)*g*(-2176532500*_tmp0 - _tmp3*_tmp9 - _tmp5*_tmp9 + m_wrist_3_link*(_tmp0*(_tmp10*_tmp4 + _tmp11*_tmp2 - 212500000) + _tmp1*(_tmp10*_tmp2 - _tmp11*_tmp4) + 157079500) + 4689878077);
    /* Total ops: 33 */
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
    0, {1, 1}, 1, 33,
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
    /* Intermediate terms (21) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp1 = _tmp0*m_wrist_3_link;
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = nhgen_sin(shoulder_lift);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 3050111*_tmp5;
    const double _tmp7 = 784500*m_wrist_3_link;
    const double _tmp8 = _tmp5*_tmp7;
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp10 = _tmp2*_tmp3;
    const double _tmp11 = _tmp10*_tmp9;
    const double _tmp12 = 189300*m_wrist_3_link;
    const double _tmp13 = _tmp11*_tmp12;
    const double _tmp14 = nhgen_cos(wrist_1);
    const double _tmp15 = (1.0/2000000.0)*g;
    const double _tmp19 = _tmp14*_tmp2;
    const double _tmp20 = _tmp14*_tmp4;
    const double _tmp17 = _tmp20*_tmp3;
    const double _tmp18 = _tmp5*_tmp9;
    const double _tmp21 = _tmp17 + _tmp18;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[6] = _tmp15*(-8706130*_tmp0 - 850000*_tmp1 - _tmp13 + 3050111*_tmp2*_tmp3 - _tmp6 - _tmp8 + m_wrist_3_link*(_tmp0*(189300*_tmp19 + 189300*_tmp4*_tmp9) + _tmp3*(784500*_tmp2 + 189300*_tmp20)));
    _blk_out[7] = _tmp15*(189300*_tmp1*_tmp19 + _tmp10*(_tmp7 + 3050111) + _tmp12*_tmp21 - _tmp13 - _tmp6 - _tmp8);
    _blk_out[8] = (1893.0/20000.0)*g*m_wrist_3_link*(_tmp0*_tmp19 - _tmp11 + _tmp21);
    /* Total ops: 61 */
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
    1, {11, 1}, 11, 61,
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
    /* Intermediate terms (21) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp1 = _tmp0*m_wrist_3_link;
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = nhgen_sin(shoulder_lift);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 3050111*_tmp5;
    const double _tmp7 = 784500*m_wrist_3_link;
    const double _tmp8 = _tmp5*_tmp7;
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp10 = _tmp2*_tmp3;
    const double _tmp11 = _tmp10*_tmp9;
    const double _tmp12 = 189300*m_wrist_3_link;
    const double _tmp13 = _tmp11*_tmp12;
    const double _tmp14 = nhgen_cos(wrist_1);
    const double _tmp15 = (1.0/2000000.0)*g;
    const double _tmp19 = _tmp14*_tmp2;
    const double _tmp20 = _tmp14*_tmp4;
    const double _tmp17 = _tmp20*_tmp3;
    const double _tmp18 = _tmp5*_tmp9;
    const double _tmp21 = _tmp17 + _tmp18;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[3] = _tmp15*(-8706130*_tmp0 - 850000*_tmp1 - _tmp13 + 3050111*_tmp2*_tmp3 - _tmp6 - _tmp8 + m_wrist_3_link*(_tmp0*(189300*_tmp19 + 189300*_tmp4*_tmp9) + _tmp3*(784500*_tmp2 + 189300*_tmp20)));
    _blk_out[4] = _tmp15*(189300*_tmp1*_tmp19 + _tmp10*(_tmp7 + 3050111) + _tmp12*_tmp21 - _tmp13 - _tmp6 - _tmp8);
    _blk_out[5] = (1893.0/20000.0)*g*m_wrist_3_link*(_tmp0*_tmp19 - _tmp11 + _tmp21);
    /* Total ops: 61 */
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
    1, {8, 1}, 8, 61,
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
    /* Intermediate terms (35) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = nhgen_sin(shoulder_pan);
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(yaw);
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp5 = _tmp3*_tmp4;
    const double _tmp6 = _tmp1*_tmp3;
    const double _tmp34 = _tmp0*_tmp4;
    const double _tmp7 = _tmp34 - _tmp6;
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
    const double _tmp35 = _tmp22 + _tmp23;
    const double _tmp24 = -_tmp35*_tmp7;
    const double _tmp25 = nhgen_cos(wrist_1);
    const double _tmp26 = (1893.0/20000.0)*_tmp25;
    const double _tmp27 = (823.0/10000.0)*nhgen_sin(wrist_2);
    const double _tmp28 = _tmp10*_tmp14;
    const double _tmp29 = _tmp10*_tmp17;
    const double _tmp30 = _tmp28 - _tmp29;
    const double _tmp31 = -_tmp10*_tmp35;
    const double _tmp33 = _tmp14 - _tmp17;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = (3.0/20.0)*_tmp0 - _tmp10*_tmp11 - 1569.0/4000.0*_tmp15 + (1569.0/4000.0)*_tmp18 + _tmp19*_tmp21 - 2183.0/20000.0*_tmp2 + _tmp24*_tmp26 - _tmp27*(_tmp19*_tmp25 - _tmp20*_tmp24) - 2183.0/20000.0*_tmp5 + _tmp7*_tmp9 + x;
    _blk_out[1] = _tmp10*_tmp9 + _tmp11*_tmp7 + _tmp21*_tmp30 + _tmp26*_tmp31 - _tmp27*(-_tmp20*_tmp31 + _tmp25*_tmp30) - 1569.0/4000.0*_tmp28 + (1569.0/4000.0)*_tmp29 + (3.0/20.0)*_tmp3 + (2183.0/20000.0)*_tmp34 - 2183.0/20000.0*_tmp6 + y;
    _blk_out[2] = -17.0/40.0*_tmp13 + (1893.0/20000.0)*_tmp20*_tmp35 - 1569.0/4000.0*_tmp22 - 1569.0/4000.0*_tmp23 + (1893.0/20000.0)*_tmp25*_tmp33 - _tmp27*(-_tmp20*_tmp33 + _tmp25*_tmp35) + 314159.0/1000000.0;
    /* Total ops: 123 */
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
    1, {3, 1}, 3, 123,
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
