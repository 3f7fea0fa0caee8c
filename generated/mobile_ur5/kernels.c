// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/mobile_ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:7d7ea78f1dc7c5f166622a2406b6bb2d5a4c387c82f9a0dbe94e2560edae63a9
// content:  sha256:4dad4e755e834162e05c269aa6fd1152ba65ae11c1ecd162249cadfc61a84b07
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
    /* Intermediate terms (145) */
    const double _tmp0 = m_wrist_3_link + 21403.0/500.0;
    const double _tmp1 = nhgen_sin(yaw);
    const double _tmp2 = nhgen_sin(shoulder_pan);
    const double _tmp3 = nhgen_cos(yaw);
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp9 = nhgen_cos(shoulder_lift);
    const double _tmp18 = nhgen_sin(elbow);
    const double _tmp19 = nhgen_sin(shoulder_lift);
    const double _tmp21 = nhgen_cos(elbow);
    const double _tmp34 = nhgen_sin(wrist_1);
    const double _tmp39 = nhgen_cos(wrist_1);
    const double _tmp209 = 2659342*_tmp2;
    const double _tmp210 = 3050111*_tmp18*_tmp19;
    const double _tmp211 = 3050111*_tmp21 + 8706130;
    const double _tmp289 = _tmp211*_tmp9;
    const double _tmp212 = _tmp210 - _tmp289;
    const double _tmp214 = (1.0/2000000.0)*_tmp1;
    const double _tmp215 = -_tmp2*_tmp212 + 2659342*_tmp4;
    const double _tmp216 = (1.0/2000000.0)*_tmp3;
    const double _tmp217 = 2183*_tmp2;
    const double _tmp218 = 631*_tmp21*_tmp39;
    const double _tmp219 = 631*_tmp34 - 2615;
    const double _tmp220 = 3*_tmp19;
    const double _tmp221 = _tmp18*_tmp39;
    const double _tmp222 = 1893*_tmp221;
    const double _tmp224 = 3*_tmp21;
    const double _tmp290 = _tmp18*_tmp219 - _tmp218;
    const double _tmp291 = _tmp219*_tmp224 + _tmp222 - 8500;
    const double _tmp313 = _tmp220*_tmp290 - _tmp291*_tmp9;
    const double _tmp226 = _tmp2*_tmp313 + 2183*_tmp4;
    const double _tmp227 = (1.0/20000.0)*m_wrist_3_link;
    const double _tmp292 = _tmp209 + _tmp212*_tmp4;
    const double _tmp323 = _tmp217 - _tmp313*_tmp4;
    const double _tmp40 = -_tmp214*_tmp292 + _tmp215*_tmp216 + _tmp227*(-_tmp1*_tmp323 + _tmp226*_tmp3);
    const double _tmp228 = (3.0/20.0)*m_wrist_3_link + 21209.0/10000.0;
    const double _tmp41 = -_tmp1*_tmp228 - _tmp40;
    const double _tmp229 = _tmp1*_tmp2;
    const double _tmp230 = _tmp18*_tmp9;
    const double _tmp231 = _tmp19*_tmp21;
    const double _tmp232 = (3050111.0/2000000.0)*_tmp230 + (3050111.0/2000000.0)*_tmp231;
    const double _tmp233 = _tmp3*_tmp4;
    const double _tmp234 = _tmp19*_tmp39;
    const double _tmp235 = 631*_tmp234;
    const double _tmp293 = _tmp39*_tmp9;
    const double _tmp236 = 631*_tmp293;
    const double _tmp294 = _tmp19*_tmp219 - _tmp236;
    const double _tmp295 = _tmp219*_tmp9 + _tmp235;
    const double _tmp314 = _tmp18*_tmp295 + _tmp21*_tmp294;
    const double _tmp238 = (3.0/20000.0)*m_wrist_3_link;
    const double _tmp324 = _tmp229 - _tmp233;
    const double _tmp62 = -_tmp232*_tmp324 + _tmp238*_tmp314*_tmp324;
    const double _tmp240 = 85000*m_wrist_3_link + 870613;
    const double _tmp241 = (1.0/200000.0)*_tmp19;
    const double _tmp298 = _tmp240*_tmp241;
    const double _tmp63 = _tmp298*_tmp324 - _tmp62;
    const double _tmp242 = _tmp234 + _tmp34*_tmp9;
    const double _tmp243 = _tmp18*_tmp242;
    const double _tmp244 = _tmp19*_tmp34 - _tmp293;
    const double _tmp299 = _tmp21*_tmp244 + _tmp243;
    const double _tmp248 = (1893.0/20000.0)*m_wrist_3_link;
    const double _tmp317 = _tmp248*_tmp299;
    const double _tmp65 = -_tmp317*_tmp324;
    const double _tmp70 = _tmp214*_tmp215 + _tmp216*_tmp292 + _tmp227*(_tmp1*_tmp226 + _tmp3*_tmp323);
    const double _tmp71 = _tmp228*_tmp3 - _tmp70;
    const double _tmp250 = _tmp1*_tmp4;
    const double _tmp251 = _tmp2*_tmp3;
    const double _tmp301 = _tmp250 + _tmp251;
    const double _tmp79 = _tmp301*(_tmp232 - _tmp238*_tmp314);
    const double _tmp80 = -_tmp298*_tmp301 - _tmp79;
    const double _tmp82 = _tmp301*_tmp317;
    const double _tmp87 = (_tmp21*_tmp21);
    const double _tmp88 = (_tmp39*_tmp39);
    const double _tmp89 = (_tmp9*_tmp9);
    const double _tmp91 = nhgen_cos(wrist_2);
    const double _tmp92 = (_tmp91*_tmp91);
    const double _tmp100 = nhgen_cos(wrist_3);
    const double _tmp101 = (_tmp100*_tmp100);
    const double _tmp133 = nhgen_sin(wrist_3);
    const double _tmp252 = (83427634273.0/5000000000000.0)*_tmp92;
    const double _tmp327 = 1 - _tmp101;
    const double _tmp161 = _tmp252*_tmp327;
    const double _tmp253 = 185632312500*m_wrist_3_link;
    const double _tmp254 = _tmp100*_tmp133;
    const double _tmp302 = _tmp254*_tmp91;
    const double _tmp255 = 83427634273*_tmp302;
    const double _tmp256 = _tmp255*_tmp39;
    const double _tmp257 = 83427634273*_tmp92;
    const double _tmp258 = 83427634273*_tmp101;
    const double _tmp259 = _tmp258*(_tmp92 + 1);
    const double _tmp303 = _tmp257 - _tmp259;
    const double _tmp261 = -_tmp303 - 44793112500*m_wrist_3_link + 1082472444690;
    const double _tmp262 = 2*_tmp88;
    const double _tmp263 = _tmp262 - 1;
    const double _tmp264 = 814093425000*m_wrist_3_link;
    const double _tmp265 = 4*_tmp34*(_tmp256 + 92816156250*m_wrist_3_link);
    const double _tmp304 = _tmp261*_tmp262;
    const double _tmp319 = _tmp303 + _tmp304;
    const double _tmp305 = _tmp264 - _tmp265 + 1730760784965;
    const double _tmp328 = _tmp305 + _tmp319;
    const double _tmp270 = 2*_tmp87;
    const double _tmp271 = -16090500*_tmp221;
    const double _tmp306 = _tmp255*_tmp263;
    const double _tmp307 = _tmp261*_tmp34;
    const double _tmp308 = _tmp253 + _tmp307;
    const double _tmp309 = 1 - _tmp270;
    const double _tmp310 = _tmp219*m_wrist_3_link;
    const double _tmp320 = _tmp306 + _tmp308*_tmp39;
    const double _tmp329 = _tmp18*_tmp320;
    const double _tmp162 = _tmp161 + (1.0/2500000000000.0)*_tmp19*_tmp9*(_tmp18*(-_tmp21*_tmp328 + 318750000*_tmp310 - 3240742937500) + _tmp306*_tmp309 + _tmp39*(_tmp307*_tmp309 + 118312500*m_wrist_3_link*(-1700*_tmp21 - 3138*_tmp87 + 1569))) + (1.0/2500000000000.0)*_tmp21*_tmp329 + (1.0/5000000000000.0)*_tmp261*_tmp88 - 1.0/5000000000000.0*_tmp328*_tmp87 - 1.0/2500000000000.0*_tmp34*(_tmp253 + _tmp256) + (1.0/5000000000000.0)*_tmp89*(4*_tmp21*(-159375000*_tmp310 - _tmp329 + 1620371468750) + _tmp270*_tmp328 + 333710537092*_tmp302*_tmp34*_tmp39 - _tmp319 + 25000*m_wrist_3_link*(_tmp271 + 14850585*_tmp34 + 3561263) + 6874639719585);
    const double _tmp164 = _tmp162 + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    const double _tmp272 = _tmp2*(109150*m_wrist_3_link + 1329671);
    const double _tmp273 = _tmp4*(-_tmp210 + _tmp289 + 100*_tmp313*m_wrist_3_link);
    const double _tmp165 = _tmp164 - 3.0/20000000.0*_tmp272 + (3.0/40000000.0)*_tmp273;
    const double _tmp166 = (1.0/4000000000.0)*_tmp19*(185555000*m_wrist_3_link + 1599131051);
    const double _tmp174 = nhgen_sin(wrist_2);
    const double _tmp274 = _tmp21*_tmp242;
    const double _tmp311 = _tmp18*_tmp244;
    const double _tmp321 = _tmp274 - _tmp311;
    const double _tmp276 = (83427634273.0/5000000000000.0)*_tmp174;
    const double _tmp322 = _tmp299*m_wrist_3_link;
    const double _tmp277 = _tmp276*(_tmp254*_tmp299 + _tmp321*_tmp327*_tmp91) - 4132419.0/400000000.0*_tmp322;
    const double _tmp188 = (5679.0/400000.0)*_tmp2*_tmp322 + _tmp277;
    const double _tmp278 = (3425127.0/80000000.0)*m_wrist_3_link + 2763914083.0/40000000000.0;
    const double _tmp312 = _tmp230 + _tmp231;
    const double _tmp189 = _tmp278*_tmp312;
    const double _tmp279 = 784500*m_wrist_3_link + 3050111;
    const double _tmp190 = _tmp188 + _tmp189 - 3.0/40000000.0*_tmp2*_tmp279*_tmp312;
    const double _tmp191 = _tmp166 - 3.0/4000000.0*_tmp19*_tmp2*_tmp240 + _tmp190;
    const double _tmp280 = _tmp258 + 1182782365727;
    const double _tmp281 = _tmp255*_tmp34 - _tmp280*_tmp39;
    const double _tmp282 = _tmp256 + _tmp280*_tmp34;
    const double _tmp196 = (1.0/5000000000000.0)*_tmp18*(-_tmp19*_tmp281 + _tmp282*_tmp9) + (1.0/5000000000000.0)*_tmp21*(_tmp19*_tmp282 + _tmp281*_tmp9);
    const double _tmp197 = -85682365727.0/5000000000000.0*_tmp174*_tmp321;
    const double _tmp198 = _tmp189 + _tmp277;
    const double _tmp199 = _tmp166 + _tmp198;
    const double _tmp283 = (83427634273.0/5000000000000.0)*_tmp101;
    const double _tmp202 = _tmp161 + _tmp283;
    const double _tmp203 = _tmp202 + (2970117.0/40000000.0)*_tmp34*m_wrist_3_link;
    const double _tmp204 = _tmp203 - 32563737.0/200000000.0*m_wrist_3_link - 822909156993.0/1000000000000.0;
    const double _tmp205 = (32181.0/800000.0)*m_wrist_3_link*(_tmp21*_tmp34 + _tmp221);
    const double _tmp206 = -_tmp204 - _tmp205 + (17.0/80000000.0)*_tmp21*_tmp279;
    const double _tmp207 = _tmp202 + (5679.0/400000000.0)*m_wrist_3_link*(2615*_tmp34 - 631) - 128083755531.0/500000000000.0;
    const double _tmp208 = -_tmp205 - _tmp207;
    const double _tmp287 = _tmp254*_tmp276;
    const double _tmp288 = (85682365727.0/5000000000000.0)*_tmp91;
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
    _blk_out[24] = _tmp162 - 3.0/10000000.0*_tmp272 + (3.0/20000000.0)*_tmp273 + (78892963.0/400000000.0)*m_wrist_3_link + 125069409372853.0/50000000000000.0;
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
    _blk_out[63] = _tmp277;
    _blk_out[64] = _tmp196;
    _blk_out[65] = _tmp197;
    _blk_out[66] = _tmp63;
    _blk_out[67] = _tmp80;
    _blk_out[68] = _tmp191;
    _blk_out[71] = _tmp199;
    _blk_out[72] = -_tmp203 + (51851887.0/40000000.0)*_tmp21 + (1.0/200000000.0)*m_wrist_3_link*(-25500*_tmp21*_tmp219 + _tmp271 + 68688737) + 2559096657903.0/1000000000000.0;
    _blk_out[73] = _tmp206;
    _blk_out[74] = _tmp208;
    _blk_out[75] = _tmp287;
    _blk_out[76] = _tmp288;
    _blk_out[77] = -_tmp62;
    _blk_out[78] = -_tmp79;
    _blk_out[79] = _tmp190;
    _blk_out[82] = _tmp198;
    _blk_out[83] = _tmp206;
    _blk_out[84] = -_tmp204;
    _blk_out[85] = -_tmp207;
    _blk_out[86] = _tmp287;
    _blk_out[87] = _tmp288;
    _blk_out[88] = _tmp65;
    _blk_out[89] = _tmp82;
    _blk_out[90] = _tmp188;
    _blk_out[93] = _tmp277;
    _blk_out[94] = _tmp208;
    _blk_out[95] = -_tmp207;
    _blk_out[96] = -_tmp252 + _tmp283*(_tmp92 - 1) + (3583449.0/400000000.0)*m_wrist_3_link + 128083755531.0/500000000000.0;
    _blk_out[97] = _tmp287;
    _blk_out[98] = _tmp288;
    _blk_out[101] = _tmp196;
    _blk_out[104] = _tmp196;
    _blk_out[105] = _tmp287;
    _blk_out[106] = _tmp287;
    _blk_out[107] = _tmp287;
    _blk_out[108] = _tmp283 + 1182782365727.0/5000000000000.0;
    _blk_out[112] = _tmp197;
    _blk_out[115] = _tmp197;
    _blk_out[116] = _tmp288;
    _blk_out[117] = _tmp288;
    _blk_out[118] = _tmp288;
    _blk_out[120] = 85682365727.0/5000000000000.0;
    /* Total ops: 400 */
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
    2, {11, 11}, 121, 400,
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
    /* Intermediate terms (222) */
    const double _tmp0 = nhgen_sin(wrist_1);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_sin(shoulder_lift);
    const double _tmp5 = nhgen_sin(yaw);
    const double _tmp6 = nhgen_sin(shoulder_pan);
    const double _tmp9 = nhgen_cos(wrist_1);
    const double _tmp10 = nhgen_cos(shoulder_lift);
    const double _tmp13 = nhgen_cos(yaw);
    const double _tmp14 = nhgen_cos(shoulder_pan);
    const double _tmp17 = nhgen_cos(elbow);
    const double _tmp758 = _tmp13*_tmp14;
    const double _tmp759 = _tmp5*_tmp6;
    const double _tmp598 = _tmp758 - _tmp759;
    const double _tmp760 = _tmp1*_tmp10;
    const double _tmp761 = _tmp17*_tmp2;
    const double _tmp601 = _tmp760 + _tmp761;
    const double _tmp762 = _tmp1*_tmp2;
    const double _tmp604 = -_tmp10*_tmp17 + _tmp762;
    const double _tmp689 = _tmp0*_tmp604 - _tmp601*_tmp9;
    const double _tmp33 = (wrist_1_dot*wrist_1_dot);
    const double _tmp763 = _tmp13*_tmp6;
    const double _tmp764 = _tmp14*_tmp5;
    const double _tmp609 = _tmp763 + _tmp764;
    const double _tmp765 = _tmp0*_tmp601;
    const double _tmp766 = _tmp604*_tmp9;
    const double _tmp695 = _tmp765 + _tmp766;
    const double _tmp767 = 631*_tmp0;
    const double _tmp614 = _tmp598*_tmp767 - 2615*_tmp758 + 2615*_tmp759;
    const double _tmp768 = 631*_tmp9;
    const double _tmp769 = _tmp10*_tmp768;
    const double _tmp450 = -_tmp2*_tmp614 + _tmp598*_tmp769;
    const double _tmp770 = _tmp2*_tmp768;
    const double _tmp702 = _tmp10*_tmp614 + _tmp598*_tmp770;
    const double _tmp771 = 3050111*_tmp604;
    const double _tmp772 = 300*m_wrist_3_link;
    const double _tmp70 = _tmp598*_tmp771 + _tmp772*(_tmp1*_tmp450 + _tmp17*_tmp702);
    const double _tmp455 = -_tmp609*_tmp767 + 2615*_tmp763 + 2615*_tmp764;
    const double _tmp456 = _tmp2*_tmp455 + _tmp609*_tmp769;
    const double _tmp621 = _tmp10*_tmp455 - _tmp609*_tmp770;
    const double _tmp773 = 3050111*_tmp601;
    const double _tmp86 = _tmp609*_tmp773 + _tmp772*(_tmp1*_tmp621 + _tmp17*_tmp456);
    const double _tmp88 = (elbow_dot*elbow_dot);
    const double _tmp457 = 85000*m_wrist_3_link + 870613;
    const double _tmp774 = 10*_tmp457;
    const double _tmp775 = _tmp2*_tmp774;
    const double _tmp95 = shoulder_lift_dot*(_tmp609*_tmp775 + _tmp86);
    const double _tmp101 = -_tmp10*_tmp598*_tmp774 + _tmp70;
    const double _tmp102 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp459 = 218300*m_wrist_3_link + 2659342;
    const double _tmp107 = _tmp101 + _tmp459*_tmp609;
    const double _tmp109 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp112 = (yaw_dot*yaw_dot);
    const double _tmp131 = _tmp609*_tmp771 + _tmp772*(_tmp1*_tmp456 - _tmp17*_tmp621);
    const double _tmp132 = _tmp598*_tmp773 + _tmp772*(-_tmp1*_tmp702 + _tmp17*_tmp450);
    const double _tmp134 = shoulder_lift_dot*(-_tmp132 - _tmp598*_tmp775);
    const double _tmp462 = 3050111*_tmp17 + 8706130;
    const double _tmp466 = _tmp767 - 2615;
    const double _tmp776 = _tmp1*_tmp9;
    const double _tmp777 = _tmp17*_tmp466;
    const double _tmp468 = -1893*_tmp776 - 3*_tmp777 + 8500;
    const double _tmp778 = 3050111*_tmp762;
    const double _tmp779 = _tmp10*_tmp468;
    const double _tmp780 = _tmp17*_tmp768;
    const double _tmp781 = 3*_tmp2;
    const double _tmp782 = 100*m_wrist_3_link;
    const double _tmp135 = _tmp609*(_tmp10*_tmp462 - _tmp778) + _tmp782*(_tmp609*_tmp779 + _tmp781*(-_tmp1*_tmp455 - _tmp609*_tmp780));
    const double _tmp136 = _tmp135 + _tmp459*_tmp598;
    const double _tmp143 = nhgen_cos(wrist_2);
    const double _tmp144 = nhgen_sin(wrist_2);
    const double _tmp150 = nhgen_cos(wrist_3);
    const double _tmp151 = nhgen_sin(wrist_3);
    const double _tmp155 = (_tmp150*_tmp150);
    const double _tmp477 = _tmp155 - 1;
    const double _tmp783 = _tmp689*m_wrist_3_link;
    const double _tmp784 = _tmp143*_tmp477;
    const double _tmp785 = _tmp150*_tmp151;
    const double _tmp786 = _tmp689*_tmp785;
    const double _tmp787 = 83427634273*_tmp144;
    const double _tmp159 = 51655237500*_tmp783 + _tmp787*(_tmp695*_tmp784 - _tmp786);
    const double _tmp160 = _tmp159 - 70987500000*_tmp6*_tmp783;
    const double _tmp482 = 1712563500*m_wrist_3_link + 2763914083;
    const double _tmp483 = 784500*m_wrist_3_link + 3050111;
    const double _tmp788 = 125*_tmp604;
    const double _tmp163 = _tmp160 + _tmp788*(-_tmp482 + 3000*_tmp483*_tmp6);
    const double _tmp165 = 1250*_tmp10*(185555000*m_wrist_3_link + 1599131051);
    const double _tmp635 = _tmp1*_tmp466 - _tmp780;
    const double _tmp168 = _tmp14*_tmp459 + _tmp6*(_tmp10*_tmp462 - _tmp778 + _tmp782*(_tmp635*_tmp781 + _tmp779));
    const double _tmp172 = (_tmp10*_tmp10);
    const double _tmp184 = (_tmp17*_tmp17);
    const double _tmp189 = (_tmp9*_tmp9);
    const double _tmp194 = (_tmp143*_tmp143);
    const double _tmp789 = 2*_tmp184;
    const double _tmp721 = _tmp789 - 1;
    const double _tmp790 = 2*_tmp172;
    const double _tmp791 = _tmp790 - 1;
    const double _tmp491 = 1650065*_tmp0 - 3618193;
    const double _tmp792 = 83427634273*_tmp155;
    const double _tmp495 = _tmp792*(_tmp194 + 1);
    const double _tmp793 = 83427634273*_tmp194;
    const double _tmp643 = -_tmp495 + _tmp793;
    const double _tmp794 = 225000*_tmp491*m_wrist_3_link;
    const double _tmp497 = _tmp643 - _tmp794 + 1730760784965;
    const double _tmp727 = _tmp643 - 1082472444690;
    const double _tmp795 = _tmp727 + 44793112500*m_wrist_3_link;
    const double _tmp796 = -_tmp789*_tmp795;
    const double _tmp509 = _tmp795 + _tmp796;
    const double _tmp797 = _tmp10*_tmp2;
    const double _tmp798 = _tmp143*_tmp785;
    const double _tmp799 = 333710537092*_tmp798;
    const double _tmp800 = _tmp797*_tmp799;
    const double _tmp510 = -_tmp795 + _tmp800;
    const double _tmp801 = _tmp721*_tmp791;
    const double _tmp734 = 4*_tmp760*_tmp761 - _tmp801;
    const double _tmp802 = _tmp1*_tmp17;
    const double _tmp803 = _tmp799*_tmp802;
    const double _tmp515 = -_tmp795 + _tmp803;
    const double _tmp654 = -_tmp515 + _tmp796;
    const double _tmp804 = 83427634273*_tmp143;
    const double _tmp805 = _tmp785*_tmp804;
    const double _tmp659 = _tmp721*_tmp805 - _tmp795*_tmp802;
    const double _tmp807 = _tmp0*m_wrist_3_link;
    const double _tmp808 = 4*_tmp659*_tmp797;
    const double _tmp809 = 2*_tmp189;
    const double _tmp305 = _tmp797*(_tmp497*_tmp789 - _tmp643 + 371264625000*_tmp807) - _tmp801*_tmp805 + _tmp802*(_tmp497*_tmp790 - _tmp643 + _tmp794 + _tmp800 - 1730760784965) + _tmp809*(_tmp509*_tmp797 + _tmp802*(-_tmp510 - _tmp790*_tmp795) + _tmp805*(_tmp721*_tmp790 - _tmp789 + 1)) + _tmp9*(_tmp0*(_tmp654*_tmp791 - _tmp808) - 185632312500*_tmp734*m_wrist_3_link);
    const double _tmp810 = 3240742937500*_tmp1;
    const double _tmp811 = 5*_tmp797;
    const double _tmp306 = _tmp172*_tmp810 + _tmp305 + _tmp811*(648148587500*_tmp17 - 346152156993) + 75000*m_wrist_3_link*(-4250*_tmp172*_tmp635 + _tmp797*(-2681750*_tmp776 - 4250*_tmp777 - 10854579));
    const double _tmp812 = _tmp10*_tmp466;
    const double _tmp313 = 375000*_tmp14*(3050111*_tmp760 + 3050111*_tmp761 + _tmp772*(_tmp1*(-_tmp770 - _tmp812) + _tmp17*(-_tmp2*_tmp466 + _tmp769)));
    const double _tmp314 = _tmp306 + _tmp313;
    const double _tmp813 = 2*_tmp2;
    const double _tmp317 = _tmp305 + _tmp791*_tmp810 + _tmp811*(1296297175000*_tmp17 + 1374927943917) + 25000*m_wrist_3_link*(12750*_tmp1*(5230*_tmp172 - _tmp767*_tmp791 - 1262*_tmp797*_tmp9 - 2615) + 12750*_tmp17*(631*_tmp791*_tmp9 - _tmp812*_tmp813) + 3561263*_tmp797);
    const double _tmp814 = 3750000*_tmp457;
    const double _tmp318 = _tmp14*_tmp2*_tmp814 + _tmp313 + _tmp317;
    const double _tmp665 = _tmp809 - 1;
    const double _tmp529 = 2615*_tmp0 - 631;
    const double _tmp815 = -70987500*_tmp529*m_wrist_3_link;
    const double _tmp816 = _tmp727 - _tmp795*_tmp809;
    const double _tmp531 = -_tmp815 - _tmp816;
    const double _tmp817 = 1700*_tmp17;
    const double _tmp533 = _tmp817 - 1569;
    const double _tmp818 = _tmp665*_tmp721;
    const double _tmp323 = _tmp1*(_tmp17*(_tmp510*_tmp809 + _tmp531*_tmp790 + _tmp727 - _tmp800 + _tmp815) + 201131250000*_tmp172*_tmp807) - _tmp791*_tmp805*_tmp818 + _tmp797*(_tmp531*_tmp789 + _tmp816 + 23662500*m_wrist_3_link*(5*_tmp0*_tmp533 + 1893)) + _tmp9*(_tmp0*(_tmp509 - _tmp654*_tmp790 - _tmp803 + _tmp808) + 118312500*m_wrist_3_link*(_tmp172*(-3138*_tmp184 - _tmp533) + 1569*_tmp184 + _tmp760*_tmp813*(1569*_tmp17 + 850) - 1569));
    const double _tmp819 = _tmp695*m_wrist_3_link;
    const double _tmp324 = 70987500000*_tmp14*_tmp819 + _tmp323;
    const double _tmp536 = _tmp792 + 549677365727;
    const double _tmp820 = _tmp477*_tmp793;
    const double _tmp333 = _tmp689*wrist_2_dot*(-_tmp536 + _tmp820);
    const double _tmp821 = _tmp0*_tmp9;
    const double _tmp822 = -_tmp665*(_tmp721*_tmp797 + _tmp791*_tmp802) + _tmp734*_tmp821;
    const double _tmp679 = _tmp665*_tmp802 + _tmp721*_tmp821;
    const double _tmp823 = _tmp0*_tmp17*_tmp776;
    const double _tmp757 = -_tmp818 + 4*_tmp823;
    const double _tmp824 = _tmp172*_tmp757 + _tmp184*_tmp665 - _tmp189 + 2*_tmp679*_tmp797 - 2*_tmp823;
    const double _tmp544 = -_tmp824 - 1;
    const double _tmp363 = _tmp143*(-2*_tmp155*_tmp822 + _tmp822) + _tmp785*(_tmp194*_tmp544 - _tmp824);
    const double _tmp545 = _tmp10*_tmp798 + _tmp155*_tmp2;
    const double _tmp546 = _tmp10*_tmp155 - _tmp2*_tmp798;
    const double _tmp369 = 83427634273*_tmp0*(_tmp1*_tmp546 + _tmp17*_tmp545) + 83427634273*_tmp9*(_tmp1*_tmp545 - _tmp17*_tmp546);
    const double _tmp825 = _tmp144*wrist_3_dot;
    const double _tmp371 = _tmp825*(_tmp369 + 1127365727*_tmp765 + 1127365727*_tmp766);
    const double _tmp376 = _tmp143*(_tmp155*_tmp544 + _tmp824 + 1) + _tmp785*_tmp822;
    const double _tmp548 = elbow_dot + shoulder_lift_dot;
    const double _tmp549 = _tmp548 + wrist_1_dot;
    const double _tmp683 = shoulder_pan_dot + yaw_dot;
    const double _tmp556 = _tmp792 - 84555000000;
    const double _tmp826 = (1.0/2500000000000.0)*_tmp549;
    const double _tmp827 = 2*_tmp683;
    const double _tmp828 = _tmp143*_tmp689;
    const double _tmp829 = 83427634273*_tmp785;
    const double _tmp830 = _tmp695*_tmp829;
    const double _tmp831 = 2*wrist_3_dot;
    const double _tmp832 = (1.0/5000000000000.0)*wrist_2_dot;
    const double _tmp382 = -83427634273.0/2500000000000.0*_tmp363*_tmp683*wrist_3_dot + _tmp826*(_tmp333 + _tmp371) + _tmp832*(_tmp787*(-_tmp376*_tmp827 + _tmp786*wrist_2_dot) + _tmp831*(-_tmp556*_tmp828 - _tmp830));
    const double _tmp383 = _tmp159 - _tmp482*_tmp788;
    const double _tmp833 = _tmp9*m_wrist_3_link;
    const double _tmp390 = _tmp1*(-_tmp466*_tmp772 + 3050111) + 189300*_tmp17*_tmp833;
    const double _tmp394 = -1700*_tmp0*_tmp1 + _tmp9*(_tmp817 + 1569);
    const double _tmp560 = _tmp10*_tmp805 + 633105000000*_tmp2;
    const double _tmp561 = -633105000000*_tmp10 + 83427634273*_tmp143*_tmp150*_tmp151*_tmp2;
    const double _tmp397 = _tmp0*(_tmp1*_tmp560 + _tmp17*_tmp561) + _tmp689*_tmp820 + _tmp9*(_tmp1*_tmp561 - _tmp17*_tmp560);
    const double _tmp401 = _tmp369 - 84555000000*_tmp765 - 84555000000*_tmp766;
    const double _tmp405 = _tmp194 - 1;
    const double _tmp834 = _tmp401*_tmp683;
    const double _tmp835 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp408 = _tmp832*(_tmp397*_tmp827 + 2*_tmp556*_tmp825 + _tmp804*(-2*_tmp144*_tmp477*_tmp549 + _tmp150*_tmp151*wrist_2_dot)) + _tmp835*(_tmp144*_tmp834 - _tmp405*_tmp549*_tmp829);
    const double _tmp563 = _tmp792 + 1127365727;
    const double _tmp421 = -_tmp563*_tmp828 - _tmp830;
    const double _tmp836 = 189300*wrist_1_dot;
    const double _tmp837 = _tmp819*_tmp836;
    const double _tmp567 = -_tmp609*_tmp837 + _tmp95;
    const double _tmp838 = 2*shoulder_lift_dot;
    const double _tmp570 = _tmp33 + _tmp838*wrist_1_dot;
    const double _tmp573 = 300000*m_wrist_3_link + 4241800;
    const double _tmp577 = _tmp134 + _tmp598*_tmp837;
    const double _tmp581 = _tmp109 + 2*shoulder_pan_dot*yaw_dot;
    const double _tmp590 = _tmp838*elbow_dot + _tmp88;
    const double _tmp592 = _tmp33 + 2*_tmp548*wrist_1_dot;
    const double _tmp595 = _tmp112 + _tmp581;
    const double _tmp596 = _tmp102 + _tmp570 + _tmp88 + 2*elbow_dot*(shoulder_lift_dot + wrist_1_dot);
    const double _tmp839 = (1.0/2000000.0)*_tmp102;
    const double _tmp840 = (1.0/2000000.0)*_tmp109;
    const double _tmp841 = (1.0/1000000.0)*yaw_dot;
    const double _tmp842 = (1.0/2000000.0)*_tmp88;
    const double _tmp843 = _tmp598*_tmp783;
    const double _tmp844 = (1893.0/20000.0)*_tmp570;
    const double _tmp845 = (1.0/1000000.0)*shoulder_pan_dot;
    const double _tmp846 = (1.0/2000000.0)*_tmp112;
    const double _tmp847 = (1.0/1000000.0)*elbow_dot;
    const double _tmp848 = _tmp609*_tmp783;
    const double _tmp849 = (1.0/5000000000000.0)*_tmp33;
    const double _tmp850 = (1.0/5000000000000.0)*_tmp88;
    const double _tmp851 = (3.0/40000000.0)*_tmp168;
    const double _tmp852 = (1.0/2500000000000.0)*_tmp683*wrist_1_dot;
    const double _tmp853 = (1.0/5000000000000.0)*_tmp102;
    const double _tmp854 = _tmp160*wrist_1_dot;
    const double _tmp855 = (1.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp856 = (1.0/2500000000000.0)*elbow_dot;
    const double _tmp857 = _tmp159*wrist_1_dot;
    const double _tmp858 = (1.0/5000000000000.0)*_tmp112;
    const double _tmp859 = (1.0/5000000000000.0)*_tmp581;
    const double _tmp860 = (17.0/80000000.0)*_tmp390;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[0] = _tmp101*_tmp839 + _tmp107*_tmp840 + _tmp567*_tmp841 + _tmp70*_tmp842 - _tmp843*_tmp844 + _tmp845*(_tmp107*yaw_dot + _tmp567) + _tmp846*(_tmp107 - _tmp13*_tmp573) + _tmp847*(_tmp683*_tmp86 + _tmp70*shoulder_lift_dot - _tmp836*_tmp843);
    _blk_out[1] = _tmp131*_tmp842 - _tmp135*_tmp839 - _tmp136*_tmp840 + _tmp577*_tmp841 - _tmp844*_tmp848 + _tmp845*(-_tmp136*yaw_dot + _tmp577) + _tmp846*(-_tmp136 - _tmp5*_tmp573) + _tmp847*(_tmp131*shoulder_lift_dot - _tmp132*_tmp683 - _tmp836*_tmp848);
    _blk_out[2] = _tmp160*_tmp849 + _tmp163*_tmp850 + _tmp324*_tmp852 + _tmp382 - _tmp581*_tmp851 + _tmp853*(-_tmp10*_tmp6*_tmp814 + _tmp163 + _tmp165) + _tmp855*(-_tmp318*_tmp683 + _tmp854) + _tmp856*(_tmp163*shoulder_lift_dot - _tmp314*_tmp683 + _tmp854);
    _blk_out[5] = _tmp112*_tmp851 + _tmp159*_tmp849 + _tmp323*_tmp852 + _tmp382 + _tmp383*_tmp850 + _tmp853*(_tmp165 + _tmp383) + _tmp855*(-_tmp317*_tmp683 + _tmp857) + _tmp856*(-_tmp306*_tmp683 + _tmp383*shoulder_lift_dot + _tmp857);
    _blk_out[6] = _tmp317*_tmp859 + _tmp318*_tmp858 - 1893.0/80000000.0*_tmp394*_tmp592*m_wrist_3_link + _tmp408 - _tmp590*_tmp860;
    _blk_out[7] = _tmp102*_tmp860 + _tmp306*_tmp859 + _tmp314*_tmp858 + _tmp408 - 2970117.0/80000000.0*_tmp592*_tmp833;
    _blk_out[8] = -_tmp323*_tmp859 - _tmp324*_tmp858 + _tmp408 + (1893.0/80000000.0)*m_wrist_3_link*(_tmp102*_tmp394 + 1569*_tmp590*_tmp9);
    _blk_out[9] = (1.0/5000000000000.0)*_tmp144*(83427634273*_tmp376*_tmp595 + _tmp549*_tmp563*_tmp831 + 83427634273*_tmp596*_tmp784) - _tmp397*_tmp683*_tmp826 + _tmp835*(_tmp421*_tmp683 - 83427634273*_tmp785*wrist_2_dot);
    _blk_out[10] = -_tmp144*_tmp826*(_tmp563*wrist_2_dot + _tmp834) + (83427634273.0/5000000000000.0)*_tmp150*_tmp151*(_tmp405*_tmp596 + (wrist_2_dot*wrist_2_dot)) + (83427634273.0/5000000000000.0)*_tmp363*_tmp595 - 1.0/2500000000000.0*_tmp421*_tmp683*wrist_2_dot;
    /* Total ops: 768 */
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
    1, {11, 1}, 11, 768,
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
    /* Intermediate terms (4) */
    const double _tmp1 = nhgen_cos(yaw);
    const double _tmp2 = nhgen_sin(yaw);
    const double _tmp3 = 23*yaw_dot;
    const double _tmp4 = 100*_tmp1*x_dot + 100*_tmp2*y_dot;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = -_tmp3 + _tmp4 - 10*left_wheel_dot;
    _blk_out[1] = _tmp1*y_dot - _tmp2*x_dot;
    _blk_out[2] = _tmp3 + _tmp4 - 10*right_wheel_dot;
    /* Total ops: 17 */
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
    1, {3, 1}, 3, 17,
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
    /* Intermediate terms (148) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp3 = nhgen_sin(shoulder_pan);
    const double _tmp5 = nhgen_cos(wrist_2);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = (_tmp8*_tmp8);
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = (_tmp11*_tmp11);
    const double _tmp20 = nhgen_cos(wrist_3);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp27 = nhgen_sin(wrist_1);
    const double _tmp32 = nhgen_cos(shoulder_pan);
    const double _tmp50 = nhgen_sin(shoulder_lift);
    const double _tmp51 = nhgen_sin(elbow);
    const double _tmp131 = nhgen_sin(wrist_3);
    const double _tmp743 = 631*_tmp27;
    const double _tmp520 = _tmp743 - 2615;
    const double _tmp744 = _tmp0*_tmp520;
    const double _tmp745 = _tmp51*_tmp8;
    const double _tmp619 = 3*_tmp744 + 1893*_tmp745 - 8500;
    const double _tmp525 = 3050111*_tmp0 + 8706130;
    const double _tmp746 = 100*m_wrist_3_link;
    const double _tmp685 = _tmp525 - _tmp619*_tmp746;
    const double _tmp747 = 2*_tmp9;
    const double _tmp528 = _tmp747 - 1;
    const double _tmp534 = 1700*_tmp0 + 3138*_tmp1 - 1569;
    const double _tmp748 = 83427634273*_tmp21;
    const double _tmp539 = _tmp748*(_tmp6 + 1);
    const double _tmp623 = _tmp539 - 83427634273*_tmp6;
    const double _tmp749 = 44793112500*m_wrist_3_link;
    const double _tmp541 = _tmp623 - _tmp749 + 1082472444690;
    const double _tmp750 = _tmp131*_tmp20;
    const double _tmp751 = _tmp750*_tmp8;
    const double _tmp752 = 83427634273*_tmp5;
    const double _tmp753 = _tmp751*_tmp752;
    const double _tmp547 = 4*_tmp27*(_tmp753 + 92816156250*m_wrist_3_link);
    const double _tmp694 = _tmp541*_tmp747 - _tmp623;
    const double _tmp755 = -_tmp547 + _tmp694 + 814093425000*m_wrist_3_link + 1730760784965;
    const double _tmp756 = 2*_tmp1;
    const double _tmp634 = 1 - _tmp756;
    const double _tmp757 = _tmp750*_tmp752;
    const double _tmp758 = _tmp528*_tmp757;
    const double _tmp759 = _tmp520*m_wrist_3_link;
    const double _tmp760 = 318750000*_tmp759;
    const double _tmp761 = 118312500*_tmp534*m_wrist_3_link;
    const double _tmp762 = _tmp27*_tmp541;
    const double _tmp550 = _tmp50*(_tmp51*(-_tmp0*_tmp755 + _tmp760 - 3240742937500) + _tmp634*_tmp758 + _tmp8*(_tmp634*_tmp762 - _tmp761));
    const double _tmp639 = 300*_tmp759 - 3050111;
    const double _tmp763 = 185632312500*m_wrist_3_link;
    const double _tmp641 = _tmp762 + _tmp763;
    const double _tmp704 = _tmp641*_tmp8 + _tmp758;
    const double _tmp764 = 16090500*_tmp745;
    const double _tmp564 = 14850585*_tmp27 - _tmp764 + 3561263;
    const double _tmp765 = 25000*_tmp564*m_wrist_3_link;
    const double _tmp766 = _tmp27*_tmp750;
    const double _tmp767 = _tmp5*_tmp766*_tmp8;
    const double _tmp768 = 333710537092*_tmp767;
    const double _tmp769 = _tmp51*_tmp704;
    const double _tmp770 = 159375000*_tmp759 + _tmp769 - 1620371468750;
    const double _tmp771 = 4*_tmp0;
    const double _tmp569 = _tmp12*(-_tmp694 + _tmp755*_tmp756 + _tmp765 + _tmp768 - _tmp770*_tmp771 + 6874639719585);
    const double _tmp571 = _tmp21 - 1;
    const double _tmp772 = -_tmp1*_tmp755;
    const double _tmp773 = _tmp541*_tmp9;
    const double _tmp774 = _tmp571*_tmp6;
    const double _tmp775 = _tmp32*_tmp685;
    const double _tmp776 = _tmp0*_tmp704;
    const double _tmp777 = _tmp32*_tmp50*_tmp639;
    const double _tmp574 = (1.0/52900000000000.0)*_tmp11*(_tmp550 + 375000*_tmp775) - 3989013.0/211600000.0*_tmp3 + (1.0/52900000000000.0)*_tmp51*(_tmp776 + 375000*_tmp777) + (1.0/105800000000000.0)*_tmp569 - 83427634273.0/52900000000000.0*_tmp767 + (1.0/105800000000000.0)*_tmp772 + (1.0/105800000000000.0)*_tmp773 - 83427634273.0/105800000000000.0*_tmp774;
    const double _tmp778 = _tmp50*_tmp8;
    const double _tmp779 = _tmp0*_tmp32*_tmp778;
    const double _tmp215 = _tmp574 - 3.0/846400000.0*m_wrist_3_link*(990039*_tmp27 + 436600*_tmp3 + 378600*_tmp779);
    const double _tmp575 = _tmp32*(109150*m_wrist_3_link + 1329671);
    const double _tmp576 = _tmp3*(_tmp11*_tmp525 - 3050111*_tmp50*_tmp51 + _tmp746*(-_tmp11*_tmp619 + 3*_tmp50*(-631*_tmp0*_tmp8 + _tmp51*_tmp520)));
    const double _tmp224 = (1.0/46000000.0)*_tmp575 + (1.0/92000000.0)*_tmp576;
    const double _tmp225 = -_tmp215 - 57732963.0/8464000000.0*m_wrist_3_link - 11847539372853.0/1058000000000000.0;
    const double _tmp359 = (1.0/20000000.0)*_tmp575 + (1.0/40000000.0)*_tmp576;
    const double _tmp780 = 29701170*_tmp27;
    const double _tmp581 = 6549000*_tmp3 + 5679000*_tmp779 + _tmp780 - 69892963;
    const double _tmp781 = (3989013.0/92000000.0)*_tmp3;
    const double _tmp783 = (1.0/23000000000000.0)*_tmp773;
    const double _tmp784 = (83427634273.0/23000000000000.0)*_tmp774;
    const double _tmp785 = (1.0/1840000000.0)*_tmp581*m_wrist_3_link;
    const double _tmp786 = (83427634273.0/11500000000000.0)*_tmp767;
    const double _tmp787 = _tmp776 + 187500*_tmp777;
    const double _tmp788 = (1.0/11500000000000.0)*_tmp51;
    const double _tmp789 = 187500*_tmp775;
    const double _tmp790 = (1.0/11500000000000.0)*_tmp11;
    const double _tmp360 = (1.0/23000000000000.0)*_tmp1*_tmp755 + (1.0/23000000000000.0)*_tmp12*(_tmp694 - _tmp755*_tmp756 - _tmp765 - _tmp768 + _tmp770*_tmp771 - 6874639719585) - _tmp359 + _tmp781 - _tmp783 + _tmp784 + _tmp785 + _tmp786 - _tmp787*_tmp788 + _tmp790*(_tmp50*(_tmp51*(_tmp0*_tmp755 - _tmp760 + 3240742937500) + _tmp757*(_tmp528*_tmp756 - _tmp747 + 1) + _tmp8*(_tmp27*(_tmp541*_tmp756 - _tmp623 + _tmp749 - 1082472444690) + _tmp761)) - _tmp789) - 4991599270617.0/23000000000000.0;
    const double _tmp791 = _tmp11*_tmp8;
    const double _tmp667 = -_tmp27*_tmp50 + _tmp791;
    const double _tmp668 = _tmp11*_tmp27 + _tmp778;
    const double _tmp731 = _tmp0*_tmp667 - _tmp51*_tmp668;
    const double _tmp377 = nhgen_sin(wrist_2);
    const double _tmp596 = 3000*_tmp3 - 2183;
    const double _tmp732 = _tmp0*_tmp668 + _tmp51*_tmp667;
    const double _tmp792 = _tmp5*_tmp571;
    const double _tmp599 = _tmp377*(-_tmp731*_tmp750 - _tmp732*_tmp792);
    const double _tmp793 = _tmp731*m_wrist_3_link;
    const double _tmp406 = -1893.0/1840000000.0*_tmp596*_tmp793 + (83427634273.0/23000000000000.0)*_tmp599;
    const double _tmp794 = (1893.0/400000.0)*_tmp32*_tmp793;
    const double _tmp407 = _tmp406 + _tmp794;
    const double _tmp600 = 784500*m_wrist_3_link + 3050111;
    const double _tmp795 = _tmp0*_tmp50;
    const double _tmp796 = _tmp11*_tmp51;
    const double _tmp676 = _tmp795 + _tmp796;
    const double _tmp604 = -3.0/184000000.0*_tmp3*_tmp600 + (3425127.0/368000000.0)*m_wrist_3_link + 2763914083.0/184000000000.0;
    const double _tmp797 = _tmp32*_tmp600;
    const double _tmp798 = (1.0/40000000.0)*_tmp676;
    const double _tmp427 = _tmp407 + _tmp798*(40000000*_tmp604 + _tmp797);
    const double _tmp605 = 85000*m_wrist_3_link + 870613;
    const double _tmp606 = 185555000*m_wrist_3_link + 1599131051;
    const double _tmp429 = -_tmp427 + (1.0/18400000000.0)*_tmp50*(200*_tmp605*(15*_tmp3 - 23*_tmp32) - _tmp606);
    const double _tmp607 = _tmp748 + 1182782365727;
    const double _tmp608 = _tmp27*_tmp607 + _tmp753;
    const double _tmp610 = -_tmp607*_tmp8 + _tmp752*_tmp766;
    const double _tmp611 = _tmp51*(_tmp11*_tmp608 - _tmp50*_tmp610);
    const double _tmp612 = _tmp0*(_tmp11*_tmp610 + _tmp50*_tmp608);
    const double _tmp435 = (1.0/23000000000000.0)*_tmp611 + (1.0/23000000000000.0)*_tmp612;
    const double _tmp440 = -_tmp359 + (1.0/23000000000000.0)*_tmp569 + (1.0/23000000000000.0)*_tmp772 - _tmp781 + _tmp783 - _tmp784 - _tmp785 - _tmp786 + _tmp787*_tmp788 + _tmp790*(_tmp550 + _tmp789) + 4991599270617.0/23000000000000.0;
    const double _tmp799 = 83427634273*_tmp377;
    const double _tmp615 = -1143791625000*_tmp3 + _tmp799*(_tmp766 - _tmp792*_tmp8) + 37500*m_wrist_3_link*(-7845000*_tmp3 + _tmp596*_tmp743 + 5708545) + 345489260375;
    const double _tmp680 = _tmp27*_tmp792 + _tmp751;
    const double _tmp742 = 23662500*_tmp596*_tmp8*m_wrist_3_link + _tmp680*_tmp799;
    const double _tmp441 = (1.0/23000000000000.0)*_tmp11*(-_tmp0*_tmp742 + _tmp51*_tmp615) - 1.0/40000000.0*_tmp32*(10*_tmp50*_tmp605 + _tmp600*_tmp676 + 189300*_tmp793) + (1.0/23000000000000.0)*_tmp50*(_tmp0*_tmp615 - 3750000*_tmp3*_tmp605 + _tmp51*_tmp742 + 231943750000*m_wrist_3_link + 1998913813750);
    const double _tmp442 = _tmp406 - _tmp794;
    const double _tmp443 = _tmp442 + _tmp798*(40000000*_tmp604 - _tmp797);
    const double _tmp800 = (83427634273.0/5000000000000.0)*_tmp599;
    const double _tmp499 = (2763914083.0/40000000000.0)*_tmp795 + (2763914083.0/40000000000.0)*_tmp796 + _tmp800 + (6549.0/400000000.0)*m_wrist_3_link*(_tmp0*(-_tmp50*_tmp520 + 631*_tmp791) + _tmp51*(-_tmp11*_tmp520 - 631*_tmp778));
    const double _tmp500 = _tmp499 + (1.0/4000000000.0)*_tmp50*_tmp606;
    const double _tmp501 = (4132419.0/400000000.0)*_tmp793 + _tmp800;
    const double _tmp506 = (1.0/5000000000000.0)*_tmp611 + (1.0/5000000000000.0)*_tmp612;
    const double _tmp801 = (83427634273.0/5000000000000.0)*_tmp21;
    const double _tmp802 = (83427634273.0/5000000000000.0)*_tmp6;
    const double _tmp803 = -_tmp571*_tmp802;
    const double _tmp508 = _tmp801 + _tmp803;
    const double _tmp509 = (2970117.0/40000000.0)*_tmp27*m_wrist_3_link + _tmp508;
    const double _tmp510 = _tmp509 - 32563737.0/200000000.0*m_wrist_3_link - 822909156993.0/1000000000000.0;
    const double _tmp511 = (32181.0/800000.0)*m_wrist_3_link*(_tmp0*_tmp27 + _tmp745);
    const double _tmp512 = (17.0/80000000.0)*_tmp0*_tmp600 - _tmp510 - _tmp511;
    const double _tmp513 = _tmp508 + (5679.0/400000000.0)*m_wrist_3_link*(2615*_tmp27 - 631) - 128083755531.0/500000000000.0;
    const double _tmp514 = -_tmp511 - _tmp513;
    const double _tmp808 = _tmp377*_tmp732;
    const double _tmp809 = (3725320249.0/1000000000000.0)*_tmp808;
    const double _tmp811 = -85682365727.0/5000000000000.0*_tmp808;
    const double _tmp812 = (83427634273.0/5000000000000.0)*_tmp377*_tmp750;
    const double _tmp813 = (85682365727.0/5000000000000.0)*_tmp5;
    /* Outputs */
    double _blk_out[64] = {0.0};
    _blk_out[0] = _tmp215 + _tmp224 + (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    _blk_out[1] = _tmp225;
    _blk_out[2] = _tmp360;
    _blk_out[3] = _tmp429;
    _blk_out[4] = -_tmp427;
    _blk_out[5] = -_tmp407;
    _blk_out[6] = -_tmp435;
    _blk_out[7] = _tmp809;
    _blk_out[8] = _tmp225;
    _blk_out[9] = -_tmp224 + _tmp574 + (1.0/8464000000.0)*m_wrist_3_link*(-13098000*_tmp3 - 11358000*_tmp779 - _tmp780 + 100052963) + 243581279372853.0/1058000000000000.0;
    _blk_out[10] = _tmp440;
    _blk_out[11] = _tmp441;
    _blk_out[12] = _tmp443;
    _blk_out[13] = _tmp442;
    _blk_out[14] = _tmp435;
    _blk_out[15] = -_tmp809;
    _blk_out[16] = _tmp360;
    _blk_out[17] = _tmp440;
    _blk_out[18] = (1.0/2500000000000.0)*_tmp0*_tmp769 + (1.0/2500000000000.0)*_tmp11*_tmp550 - 1.0/2500000000000.0*_tmp27*(_tmp753 + _tmp763) + (1.0/5000000000000.0)*_tmp569 + (1.0/5000000000000.0)*_tmp772 + (1.0/5000000000000.0)*_tmp773 + _tmp803 + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    _blk_out[19] = _tmp500;
    _blk_out[20] = _tmp499;
    _blk_out[21] = _tmp501;
    _blk_out[22] = _tmp506;
    _blk_out[23] = _tmp811;
    _blk_out[24] = _tmp429;
    _blk_out[25] = _tmp441;
    _blk_out[26] = _tmp500;
    _blk_out[27] = (51851887.0/40000000.0)*_tmp0 - _tmp509 + (1.0/200000000.0)*m_wrist_3_link*(-25500*_tmp744 - _tmp764 + 68688737) + 2559096657903.0/1000000000000.0;
    _blk_out[28] = _tmp512;
    _blk_out[29] = _tmp514;
    _blk_out[30] = _tmp812;
    _blk_out[31] = _tmp813;
    _blk_out[32] = -_tmp427;
    _blk_out[33] = _tmp443;
    _blk_out[34] = _tmp499;
    _blk_out[35] = _tmp512;
    _blk_out[36] = -_tmp510;
    _blk_out[37] = -_tmp513;
    _blk_out[38] = _tmp812;
    _blk_out[39] = _tmp813;
    _blk_out[40] = -_tmp407;
    _blk_out[41] = _tmp442;
    _blk_out[42] = _tmp501;
    _blk_out[43] = _tmp514;
    _blk_out[44] = -_tmp513;
    _blk_out[45] = _tmp801*(_tmp6 - 1) - _tmp802 + (3583449.0/400000000.0)*m_wrist_3_link + 128083755531.0/500000000000.0;
    _blk_out[46] = _tmp812;
    _blk_out[47] = _tmp813;
    _blk_out[48] = -_tmp435;
    _blk_out[49] = _tmp435;
    _blk_out[50] = _tmp506;
    _blk_out[51] = _tmp812;
    _blk_out[52] = _tmp812;
    _blk_out[53] = _tmp812;
    _blk_out[54] = _tmp801 + 1182782365727.0/5000000000000.0;
    _blk_out[56] = _tmp809;
    _blk_out[57] = -_tmp809;
    _blk_out[58] = _tmp811;
    _blk_out[59] = _tmp813;
    _blk_out[60] = _tmp813;
    _blk_out[61] = _tmp813;
    _blk_out[63] = 85682365727.0/5000000000000.0;
    /* Total ops: 541 */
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
    2, {8, 8}, 64, 541,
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
    /* Intermediate terms (226) */
    const double _tmp0 = nhgen_cos(wrist_1);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp5 = nhgen_sin(shoulder_lift);
    const double _tmp6 = nhgen_cos(elbow);
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp877 = _tmp1*_tmp2;
    const double _tmp878 = _tmp5*_tmp6;
    const double _tmp685 = _tmp877 + _tmp878;
    const double _tmp879 = _tmp2*_tmp5;
    const double _tmp687 = _tmp1*_tmp6 - _tmp879;
    const double _tmp783 = _tmp0*_tmp685 + _tmp687*_tmp9;
    const double _tmp15 = nhgen_sin(wrist_2);
    const double _tmp16 = (wrist_2_dot*wrist_2_dot);
    const double _tmp17 = nhgen_cos(wrist_3);
    const double _tmp20 = nhgen_sin(shoulder_pan);
    const double _tmp21 = nhgen_cos(shoulder_pan);
    const double _tmp505 = 109150*m_wrist_3_link + 1329671;
    const double _tmp508 = _tmp1*(3050111*_tmp6 + 8706130);
    const double _tmp512 = 631*_tmp9 - 2615;
    const double _tmp880 = 631*_tmp0;
    const double _tmp691 = -_tmp2*_tmp512 + _tmp6*_tmp880;
    const double _tmp881 = _tmp0*_tmp2;
    const double _tmp882 = _tmp512*_tmp6;
    const double _tmp695 = 1893*_tmp881 + 3*_tmp882 - 8500;
    const double _tmp788 = _tmp1*_tmp695 + 3*_tmp5*_tmp691;
    const double _tmp883 = -_tmp508 + 100*_tmp788*m_wrist_3_link + 3050111*_tmp879;
    const double _tmp884 = -_tmp21*_tmp883;
    const double _tmp885 = _tmp20*_tmp505;
    const double _tmp27 = _tmp884 - 2*_tmp885 + 300000*m_wrist_3_link + 4241800;
    const double _tmp30 = (right_wheel_dot*right_wheel_dot);
    const double _tmp35 = (_tmp17*_tmp17);
    const double _tmp39 = nhgen_cos(wrist_2);
    const double _tmp886 = nhgen_sin(wrist_3);
    const double _tmp887 = _tmp17*_tmp886;
    const double _tmp888 = _tmp39*_tmp887;
    const double _tmp889 = _tmp6*_tmp888;
    const double _tmp523 = _tmp2*_tmp35 + _tmp889;
    const double _tmp890 = _tmp2*_tmp888;
    const double _tmp525 = -_tmp35*_tmp6 + _tmp890;
    const double _tmp42 = 83427634273*_tmp0*(_tmp1*_tmp525 + _tmp5*_tmp523) + 83427634273*_tmp9*(_tmp1*_tmp523 - _tmp5*_tmp525);
    const double _tmp891 = _tmp0*_tmp687;
    const double _tmp892 = _tmp685*_tmp9;
    const double _tmp43 = _tmp42 - 1127365727*_tmp891 + 1127365727*_tmp892;
    const double _tmp798 = _tmp891 - _tmp892;
    const double _tmp893 = 83427634273*_tmp35;
    const double _tmp532 = _tmp893 - 84555000000;
    const double _tmp894 = _tmp39*_tmp783;
    const double _tmp895 = 83427634273*_tmp798*_tmp887;
    const double _tmp63 = -_tmp532*_tmp894 - _tmp895;
    const double _tmp69 = (_tmp39*_tmp39);
    const double _tmp534 = _tmp35 - 1;
    const double _tmp539 = _tmp893 + 549677365727;
    const double _tmp896 = 83427634273*_tmp69;
    const double _tmp897 = _tmp534*_tmp896;
    const double _tmp72 = _tmp783*(_tmp539 - _tmp897);
    const double _tmp898 = 15*_tmp20;
    const double _tmp899 = _tmp21*_tmp505;
    const double _tmp100 = -_tmp883*_tmp898 + 30*_tmp899;
    const double _tmp900 = 46*_tmp885;
    const double _tmp901 = 23*_tmp21;
    const double _tmp101 = _tmp100 + _tmp883*_tmp901 + _tmp900;
    const double _tmp105 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp902 = 3000*_tmp20;
    const double _tmp545 = _tmp902 - 2183;
    const double _tmp903 = 4600*_tmp21;
    const double _tmp904 = _tmp783*m_wrist_3_link;
    const double _tmp905 = _tmp783*_tmp887;
    const double _tmp906 = -_tmp39*_tmp534*_tmp798 + _tmp905;
    const double _tmp907 = 83427634273*_tmp15;
    const double _tmp142 = 23662500*_tmp904*(-_tmp545 + _tmp903) - _tmp906*_tmp907;
    const double _tmp144 = (wrist_1_dot*wrist_1_dot);
    const double _tmp550 = 784500*m_wrist_3_link + 3050111;
    const double _tmp552 = 1712563500*m_wrist_3_link + 2763914083;
    const double _tmp553 = -_tmp550*_tmp902 + _tmp552;
    const double _tmp908 = 125*_tmp687;
    const double _tmp159 = _tmp142 - _tmp908*(_tmp550*_tmp903 + _tmp553);
    const double _tmp161 = (elbow_dot*elbow_dot);
    const double _tmp167 = -51655237500*_tmp904 + _tmp906*_tmp907;
    const double _tmp168 = _tmp167 + _tmp552*_tmp908;
    const double _tmp169 = 1250*_tmp1*(185555000*m_wrist_3_link + 1599131051) + _tmp168;
    const double _tmp556 = 85000*m_wrist_3_link + 870613;
    const double _tmp909 = 3750000*_tmp556;
    const double _tmp170 = -_tmp1*_tmp20*_tmp909 + _tmp169;
    const double _tmp171 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp174 = (_tmp6*_tmp6);
    const double _tmp176 = (_tmp1*_tmp1);
    const double _tmp178 = (_tmp0*_tmp0);
    const double _tmp910 = 2*_tmp178;
    const double _tmp724 = _tmp910 - 1;
    const double _tmp911 = 2*_tmp176;
    const double _tmp912 = _tmp911 - 1;
    const double _tmp913 = 2*_tmp174;
    const double _tmp914 = _tmp913 - 1;
    const double _tmp915 = _tmp912*_tmp914;
    const double _tmp823 = 4*_tmp877*_tmp878 - _tmp915;
    const double _tmp916 = _tmp0*_tmp9;
    const double _tmp917 = _tmp1*_tmp5;
    const double _tmp918 = _tmp2*_tmp6;
    const double _tmp919 = -_tmp724*(_tmp912*_tmp918 + _tmp914*_tmp917) + _tmp823*_tmp916;
    const double _tmp738 = _tmp724*_tmp917 + _tmp912*_tmp916;
    const double _tmp920 = _tmp724*_tmp912;
    const double _tmp830 = 4*_tmp916*_tmp917 - _tmp920;
    const double _tmp921 = 2*_tmp917;
    const double _tmp922 = _tmp174*_tmp830 + _tmp176*_tmp724 - _tmp178 + 2*_tmp738*_tmp918 - _tmp916*_tmp921;
    const double _tmp579 = -_tmp922 - 1;
    const double _tmp217 = _tmp39*(_tmp35*_tmp579 + _tmp922 + 1) + _tmp887*_tmp919;
    const double _tmp236 = _tmp39*(-2*_tmp35*_tmp919 + _tmp919) + _tmp887*(_tmp579*_tmp69 - _tmp922);
    const double _tmp586 = _tmp893*(_tmp69 + 1);
    const double _tmp741 = _tmp586 - _tmp896;
    const double _tmp831 = _tmp741 + 1082472444690;
    const double _tmp923 = 44793112500*m_wrist_3_link;
    const double _tmp589 = _tmp831 - _tmp923;
    const double _tmp591 = 2615*_tmp9 - 631;
    const double _tmp924 = _tmp589*_tmp910;
    const double _tmp925 = 70987500*_tmp591*m_wrist_3_link;
    const double _tmp593 = _tmp831 - _tmp924 + _tmp925;
    const double _tmp926 = 333710537092*_tmp888;
    const double _tmp927 = _tmp918*_tmp926;
    const double _tmp598 = _tmp589 + _tmp927;
    const double _tmp928 = 1700*_tmp6;
    const double _tmp600 = _tmp928 - 1569;
    const double _tmp929 = _tmp917*_tmp926;
    const double _tmp602 = _tmp589 + _tmp929;
    const double _tmp930 = _tmp589*_tmp911;
    const double _tmp750 = -_tmp602 + _tmp930;
    const double _tmp605 = -_tmp831 + _tmp923 + _tmp930;
    const double _tmp932 = 83427634273*_tmp888;
    const double _tmp753 = _tmp589*_tmp917 + _tmp912*_tmp932;
    const double _tmp933 = _tmp9*m_wrist_3_link;
    const double _tmp934 = 4*_tmp753*_tmp918;
    const double _tmp362 = _tmp0*(_tmp9*(_tmp605 - _tmp750*_tmp913 - _tmp929 + _tmp934) + 118312500*m_wrist_3_link*(1569*_tmp174 + _tmp176*(-3138*_tmp174 - _tmp600) + 2*_tmp5*_tmp877*(1569*_tmp6 + 850) - 1569)) + _tmp2*(201131250000*_tmp176*_tmp933 + _tmp6*(_tmp593*_tmp911 - _tmp831 + _tmp924 - _tmp925)) - _tmp914*_tmp920*_tmp932 + _tmp917*(_tmp593*_tmp913 + _tmp598*_tmp910 - _tmp831 - _tmp927 + 23662500*m_wrist_3_link*(5*_tmp600*_tmp9 + 1893));
    const double _tmp935 = _tmp798*m_wrist_3_link;
    const double _tmp363 = -70987500000*_tmp21*_tmp935 + _tmp362;
    const double _tmp936 = 108847500000*_tmp20*_tmp935;
    const double _tmp374 = _tmp363 - _tmp936;
    const double _tmp608 = 1650065*_tmp9 - 3618193;
    const double _tmp845 = 225000*_tmp608*m_wrist_3_link + _tmp741 - 1730760784965;
    const double _tmp387 = _tmp0*(-185632312500*_tmp823*m_wrist_3_link + _tmp9*(_tmp750*_tmp914 - _tmp934)) + _tmp910*(_tmp605*_tmp918 + _tmp917*(_tmp589*_tmp913 - _tmp598) + _tmp932*(-_tmp911 + _tmp912*_tmp913 + 1)) - _tmp915*_tmp932 + _tmp917*(_tmp741 - _tmp845*_tmp913 + 371264625000*_tmp933) + _tmp918*(-_tmp845*_tmp912 + _tmp929);
    const double _tmp937 = 3240742937500*_tmp2;
    const double _tmp938 = 5*_tmp917;
    const double _tmp388 = _tmp176*_tmp937 + _tmp387 + _tmp938*(648148587500*_tmp6 - 346152156993) + 75000*m_wrist_3_link*(4250*_tmp176*_tmp691 + _tmp917*(-2681750*_tmp881 - 4250*_tmp882 - 10854579));
    const double _tmp939 = 300*m_wrist_3_link;
    const double _tmp390 = 375000*_tmp21*(3050111*_tmp877 + 3050111*_tmp878 + _tmp939*(_tmp1*_tmp691 + _tmp5*(-_tmp2*_tmp880 - _tmp882)));
    const double _tmp391 = _tmp388 + _tmp390;
    const double _tmp849 = 575000*_tmp20*(_tmp550*_tmp685 + 189300*_tmp935);
    const double _tmp399 = _tmp391 + _tmp849;
    const double _tmp407 = _tmp387 + _tmp912*_tmp937 + _tmp938*(1296297175000*_tmp6 + 1374927943917) + 25000*m_wrist_3_link*(12750*_tmp2*(-1262*_tmp0*_tmp917 - _tmp512*_tmp911 + 631*_tmp9 - 2615) + 12750*_tmp6*(-_tmp512*_tmp921 + _tmp880*_tmp912) + 3561263*_tmp917);
    const double _tmp408 = _tmp21*_tmp5*_tmp909 + _tmp390 + _tmp407;
    const double _tmp940 = 5750000*_tmp556;
    const double _tmp941 = _tmp20*_tmp5*_tmp940 + _tmp849;
    const double _tmp409 = _tmp408 + _tmp941;
    const double _tmp414 = (left_wheel_dot*left_wheel_dot);
    const double _tmp418 = _tmp100 + 23*_tmp884 - _tmp900;
    const double _tmp765 = _tmp898 + _tmp901;
    const double _tmp421 = _tmp167 + 4732500000*_tmp765*_tmp904;
    const double _tmp852 = -_tmp550*_tmp687 + 189300*_tmp783*m_wrist_3_link;
    const double _tmp942 = 25000*_tmp765*_tmp852;
    const double _tmp424 = _tmp168 + _tmp942;
    const double _tmp425 = _tmp363 + _tmp936;
    const double _tmp428 = _tmp391 - _tmp849;
    const double _tmp430 = _tmp408 - _tmp941;
    const double _tmp943 = _tmp0*m_wrist_3_link;
    const double _tmp457 = _tmp2*(-_tmp512*_tmp939 + 3050111) + 189300*_tmp6*_tmp943;
    const double _tmp464 = _tmp0*(_tmp928 + 1569) - 1700*_tmp2*_tmp9;
    const double _tmp620 = -633105000000*_tmp6 + 83427634273*_tmp890;
    const double _tmp621 = 633105000000*_tmp2 + 83427634273*_tmp889;
    const double _tmp470 = _tmp0*(-_tmp1*_tmp621 + _tmp5*_tmp620) - _tmp783*_tmp897 + _tmp9*(_tmp1*_tmp620 + _tmp5*_tmp621);
    const double _tmp477 = _tmp42 + 84555000000*_tmp891 - 84555000000*_tmp892;
    const double _tmp483 = _tmp69 - 1;
    const double _tmp623 = 5*right_wheel_dot + 23*shoulder_pan_dot;
    const double _tmp624 = _tmp623 - 5*left_wheel_dot;
    const double _tmp768 = elbow_dot + shoulder_lift_dot;
    const double _tmp854 = _tmp768 + wrist_1_dot;
    const double _tmp944 = _tmp624*wrist_2_dot;
    const double _tmp945 = (1.0/57500000000000.0)*_tmp470;
    const double _tmp946 = _tmp854*wrist_3_dot;
    const double _tmp947 = _tmp477*_tmp624;
    const double _tmp948 = _tmp39*_tmp534;
    const double _tmp949 = 23*wrist_2_dot;
    const double _tmp950 = (1.0/57500000000000.0)*_tmp15;
    const double _tmp486 = (83427634273.0/5000000000000.0)*_tmp887*(_tmp16*_tmp39 - 2*_tmp483*_tmp946) + _tmp944*_tmp945 + _tmp950*(_tmp947*wrist_3_dot + _tmp949*(_tmp532*wrist_3_dot - 83427634273*_tmp854*_tmp948));
    const double _tmp633 = _tmp893 + 1127365727;
    const double _tmp496 = _tmp633*_tmp894 + _tmp895;
    const double _tmp638 = _tmp63*wrist_3_dot - _tmp72*wrist_1_dot;
    const double _tmp951 = 83427634273*_tmp236;
    const double _tmp952 = _tmp951*wrist_3_dot;
    const double _tmp642 = -_tmp374*wrist_1_dot + _tmp952;
    const double _tmp953 = 25000*shoulder_pan_dot;
    const double _tmp648 = _tmp101*_tmp953 + _tmp409*shoulder_lift_dot + _tmp642;
    const double _tmp660 = -_tmp425*wrist_1_dot + _tmp952;
    const double _tmp662 = _tmp418*_tmp953 + _tmp430*shoulder_lift_dot + _tmp660;
    const double _tmp779 = 1918835588279*_tmp16*_tmp905 + 166855268546*_tmp217*_tmp944 - 46*_tmp43*_tmp946;
    const double _tmp954 = _tmp72*wrist_2_dot;
    const double _tmp955 = 23*_tmp954;
    const double _tmp667 = 23*_tmp167*wrist_1_dot + _tmp955;
    const double _tmp956 = 2*elbow_dot;
    const double _tmp672 = _tmp161 + _tmp956*shoulder_lift_dot;
    const double _tmp957 = 2*wrist_1_dot;
    const double _tmp675 = _tmp144 + _tmp768*_tmp957;
    const double _tmp678 = left_wheel_dot - right_wheel_dot;
    const double _tmp958 = (1.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp679 = (1.0/5000000000000.0)*_tmp105 - _tmp678*_tmp958;
    const double _tmp681 = _tmp144 + _tmp161 + _tmp171 + _tmp956*(shoulder_lift_dot + wrist_1_dot) + _tmp957*shoulder_lift_dot;
    const double _tmp682 = 529*_tmp105 + 25*_tmp30 + 25*_tmp414 - 10*_tmp623*left_wheel_dot + 230*right_wheel_dot*shoulder_pan_dot;
    const double _tmp959 = _tmp15*_tmp779;
    const double _tmp876 = (1.0/11500000000000.0)*_tmp638*wrist_2_dot + (1.0/529000000000000.0)*_tmp959;
    const double _tmp960 = (1.0/920000000.0)*_tmp105;
    const double _tmp961 = (1.0/23000000000000.0)*_tmp144;
    const double _tmp962 = (1.0/23000000000000.0)*_tmp161;
    const double _tmp963 = (1.0/423200000.0)*_tmp27;
    const double _tmp964 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp965 = 125000*_tmp27*right_wheel_dot;
    const double _tmp966 = (1.0/52900000000000.0)*left_wheel_dot;
    const double _tmp967 = _tmp142*wrist_1_dot;
    const double _tmp968 = (1.0/11500000000000.0)*shoulder_lift_dot;
    const double _tmp969 = (1.0/23000000000000.0)*_tmp171;
    const double _tmp970 = 23*shoulder_lift_dot;
    const double _tmp971 = (1.0/264500000000000.0)*elbow_dot;
    const double _tmp972 = _tmp421*wrist_1_dot;
    const double _tmp973 = (1.0/57500000000000.0)*wrist_3_dot;
    const double _tmp974 = (1.0/105800000000000.0)*_tmp30;
    const double _tmp975 = (1.0/105800000000000.0)*_tmp414;
    const double _tmp976 = (17.0/80000000.0)*_tmp457;
    const double _tmp977 = _tmp964*left_wheel_dot;
    const double _tmp978 = (1893.0/80000000.0)*m_wrist_3_link;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = _tmp101*_tmp960 + _tmp142*_tmp961 + _tmp159*_tmp962 - _tmp30*_tmp963 + _tmp642*_tmp958 + _tmp648*_tmp964 + _tmp876 + _tmp966*(-_tmp648 + _tmp965) + _tmp968*(_tmp409*shoulder_pan_dot - _tmp954 + _tmp967) + _tmp969*(-_tmp170 - 375000*_tmp20*_tmp852 + 575000*_tmp21*_tmp883) + _tmp971*(_tmp159*_tmp970 + _tmp399*_tmp624 - _tmp955 + 23*_tmp967);
    _blk_out[1] = -_tmp414*_tmp963 - _tmp418*_tmp960 + _tmp421*_tmp961 + _tmp424*_tmp962 - _tmp660*_tmp958 - _tmp662*_tmp964 - _tmp876 + _tmp966*(_tmp662 + _tmp965) + _tmp968*(-_tmp430*shoulder_pan_dot + _tmp954 + _tmp972) + _tmp969*(-_tmp1*_tmp21*_tmp940 + _tmp170 + _tmp942) + _tmp971*(_tmp424*_tmp970 - _tmp428*_tmp624 + _tmp955 + 23*_tmp972);
    _blk_out[2] = (1.0/4232000000.0)*_tmp101*_tmp414 + (1.0/5000000000000.0)*_tmp144*_tmp167 + (1.0/5000000000000.0)*_tmp161*_tmp168 + (1.0/5000000000000.0)*_tmp169*_tmp171 + (1.0/4232000000.0)*_tmp30*_tmp418 - 1.0/115000000000000.0*_tmp959 + _tmp973*(-_tmp624*_tmp951 - _tmp63*_tmp949) + (1.0/57500000000000.0)*elbow_dot*(_tmp168*_tmp970 - _tmp388*_tmp624 + _tmp667) + (3.0/423200000.0)*left_wheel_dot*right_wheel_dot*(_tmp20*_tmp883 - 2*_tmp899) + (1.0/57500000000000.0)*shoulder_lift_dot*(-_tmp407*_tmp624 + _tmp667) + (1.0/57500000000000.0)*wrist_1_dot*(_tmp362*_tmp624 + _tmp955);
    _blk_out[3] = _tmp407*_tmp679 - _tmp408*_tmp977 + _tmp409*_tmp975 + _tmp430*_tmp974 - _tmp464*_tmp675*_tmp978 + _tmp486 - _tmp672*_tmp976;
    _blk_out[4] = _tmp171*_tmp976 + _tmp388*_tmp679 - _tmp391*_tmp977 + _tmp399*_tmp975 + _tmp428*_tmp974 + _tmp486 - 2970117.0/80000000.0*_tmp675*_tmp943;
    _blk_out[5] = (1.0/115000000000000.0)*_tmp362*(-23*_tmp105 + 10*_tmp678*shoulder_pan_dot) + _tmp363*_tmp977 - _tmp374*_tmp975 - _tmp425*_tmp974 + _tmp486 + _tmp978*(1569*_tmp0*_tmp672 + _tmp171*_tmp464);
    _blk_out[6] = (1.0/2645000000000000.0)*_tmp15*(83427634273*_tmp217*_tmp682 + 1058*_tmp633*_tmp946 + 44133218530417*_tmp681*_tmp948) - _tmp624*_tmp854*_tmp945 + _tmp973*(_tmp496*_tmp624 - 1918835588279*_tmp887*wrist_2_dot);
    _blk_out[7] = (83427634273.0/5000000000000.0)*_tmp17*_tmp886*(_tmp16 + _tmp483*_tmp681) + (83427634273.0/2645000000000000.0)*_tmp236*_tmp682 - 1.0/57500000000000.0*_tmp496*_tmp624*wrist_2_dot - _tmp854*_tmp950*(_tmp633*_tmp949 + _tmp947);
    /* Total ops: 783 */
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
    1, {8, 1}, 8, 783,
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
    /* Intermediate terms (124) */
    const double _tmp0 = nhgen_cos(wrist_2);
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = nhgen_cos(wrist_3);
    const double _tmp8 = (_tmp4*_tmp4);
    const double _tmp11 = (_tmp0*_tmp0);
    const double _tmp458 = _tmp8 - 1;
    const double _tmp15 = nhgen_sin(wrist_1);
    const double _tmp567 = 83427634273*_tmp8;
    const double _tmp568 = _tmp11*_tmp458;
    const double _tmp569 = 83427634273*_tmp568;
    const double _tmp18 = _tmp567 - _tmp569;
    const double _tmp19 = _tmp18 + 70987500*m_wrist_3_link*(2615*_tmp15 - 631) - 1280837555310;
    const double _tmp21 = nhgen_cos(wrist_1);
    const double _tmp22 = nhgen_cos(shoulder_lift);
    const double _tmp23 = nhgen_sin(elbow);
    const double _tmp26 = nhgen_cos(elbow);
    const double _tmp27 = nhgen_sin(shoulder_lift);
    const double _tmp570 = _tmp22*_tmp23;
    const double _tmp571 = _tmp26*_tmp27;
    const double _tmp572 = _tmp570 + _tmp571;
    const double _tmp573 = _tmp23*_tmp27;
    const double _tmp556 = _tmp22*_tmp26 - _tmp573;
    const double _tmp574 = _tmp15*_tmp556 + _tmp21*_tmp572;
    const double _tmp37 = 371264625000*_tmp15*m_wrist_3_link + _tmp18;
    const double _tmp576 = 814093425000*m_wrist_3_link;
    const double _tmp38 = _tmp37 - _tmp576 - 4114545784965;
    const double _tmp577 = _tmp21*_tmp23;
    const double _tmp43 = 201131250000*m_wrist_3_link*(_tmp15*_tmp26 + _tmp577);
    const double _tmp473 = _tmp567 + 1182782365727;
    const double _tmp578 = _tmp4*nhgen_sin(wrist_3);
    const double _tmp579 = _tmp0*_tmp578;
    const double _tmp580 = 83427634273*_tmp579;
    const double _tmp477 = _tmp23*_tmp473 + _tmp26*_tmp580;
    const double _tmp478 = _tmp23*_tmp580 - _tmp26*_tmp473;
    const double _tmp52 = _tmp15*(_tmp22*_tmp477 - _tmp27*_tmp478) + _tmp21*(_tmp22*_tmp478 + _tmp27*_tmp477);
    const double _tmp558 = -_tmp15*_tmp572 + _tmp21*_tmp556;
    const double _tmp581 = _tmp558*m_wrist_3_link;
    const double _tmp582 = 51655237500*_tmp581;
    const double _tmp583 = _tmp558*_tmp578;
    const double _tmp584 = _tmp0*_tmp458;
    const double _tmp585 = 83427634273*_tmp3;
    const double _tmp629 = _tmp574*_tmp584 + _tmp583;
    const double _tmp83 = -_tmp582 + _tmp585*_tmp629;
    const double _tmp89 = _tmp582 - _tmp585*_tmp629;
    const double _tmp484 = 1712563500*m_wrist_3_link + 2763914083;
    const double _tmp586 = 125*_tmp484;
    const double _tmp90 = _tmp572*_tmp586 + _tmp89;
    const double _tmp93 = 1250*_tmp27*(185555000*m_wrist_3_link + 1599131051) + _tmp90;
    const double _tmp94 = nhgen_cos(shoulder_pan);
    const double _tmp100 = nhgen_sin(shoulder_pan);
    const double _tmp114 = -70987500000*_tmp100*_tmp581 + _tmp89;
    const double _tmp488 = 784500*m_wrist_3_link + 3050111;
    const double _tmp490 = _tmp488*_tmp572;
    const double _tmp587 = 189300*_tmp581;
    const double _tmp588 = _tmp490 + _tmp587;
    const double _tmp589 = 575000*_tmp588*_tmp94;
    const double _tmp590 = 375000*_tmp100;
    const double _tmp138 = -_tmp588*_tmp590 + _tmp90;
    const double _tmp142 = 5750000*_tmp27*_tmp94*(85000*m_wrist_3_link + 870613) + _tmp589;
    const double _tmp143 = (_tmp26*_tmp26);
    const double _tmp146 = (_tmp21*_tmp21);
    const double _tmp148 = (_tmp22*_tmp22);
    const double _tmp630 = 2*_tmp146;
    const double _tmp496 = _tmp630 - 1;
    const double _tmp592 = -44793112500*m_wrist_3_link;
    const double _tmp501 = -_tmp567 - _tmp592;
    const double _tmp502 = _tmp501 - _tmp569 - 1082472444690;
    const double _tmp593 = _tmp567 + _tmp569;
    const double _tmp504 = _tmp592 + _tmp593 + 1082472444690;
    const double _tmp505 = 631*_tmp15 - 2615;
    const double _tmp594 = _tmp21*_tmp580;
    const double _tmp507 = 4*_tmp15*(_tmp594 + 92816156250*m_wrist_3_link);
    const double _tmp508 = _tmp502*_tmp630 + _tmp593;
    const double _tmp563 = -_tmp507 + _tmp576 + 1730760784965;
    const double _tmp509 = _tmp508 - _tmp563;
    const double _tmp596 = _tmp505*m_wrist_3_link;
    const double _tmp597 = 2*_tmp143;
    const double _tmp598 = _tmp496*_tmp580;
    const double _tmp510 = _tmp27*(_tmp21*(_tmp15*(_tmp502*_tmp597 + _tmp504) + 118312500*m_wrist_3_link*(-3138*_tmp143 - 1700*_tmp26 + 1569)) + _tmp23*(_tmp26*_tmp509 + 318750000*_tmp596 - 3240742937500) + _tmp598*(1 - _tmp597));
    const double _tmp599 = 185632312500*m_wrist_3_link;
    const double _tmp512 = _tmp26*(_tmp21*(_tmp15*_tmp504 + _tmp599) + _tmp598);
    const double _tmp600 = _tmp15*_tmp21*_tmp579;
    const double _tmp601 = 16090500*_tmp577;
    const double _tmp602 = 25000*m_wrist_3_link;
    const double _tmp520 = _tmp148*(4*_tmp26*(_tmp23*(_tmp21*(_tmp15*_tmp502 - _tmp599) - _tmp598) - 159375000*_tmp596 + 1620371468750) + _tmp508 + _tmp597*(_tmp504*_tmp630 + _tmp563 - _tmp593) + 333710537092*_tmp600 + _tmp602*(14850585*_tmp15 - _tmp601 + 3561263) + 6874639719585);
    const double _tmp603 = _tmp143*_tmp509;
    const double _tmp604 = _tmp146*_tmp504;
    const double _tmp521 = _tmp520 + _tmp603 + _tmp604 + 4991599270617;
    const double _tmp302 = -2*_tmp15*(_tmp594 + _tmp599) + 2*_tmp22*_tmp510 + 2*_tmp23*_tmp512 + _tmp521 - _tmp569 + 873662037500*m_wrist_3_link;
    const double _tmp605 = _tmp26*_tmp505;
    const double _tmp606 = 1893*_tmp577 + 3*_tmp605 - 8500;
    const double _tmp527 = 3050111*_tmp26 + 8706130;
    const double _tmp607 = 100*m_wrist_3_link;
    const double _tmp528 = _tmp527 - _tmp606*_tmp607;
    const double _tmp530 = _tmp27*(300*_tmp596 - 3050111);
    const double _tmp608 = 375000*_tmp94;
    const double _tmp531 = -19945065000000*_tmp100 + 20*_tmp22*(_tmp510 + _tmp528*_tmp608) + 20*_tmp23*(_tmp512 + _tmp530*_tmp608) + 10*_tmp520 - 834276342730*_tmp568 - 1668552685460*_tmp600 + 10*_tmp603 + 10*_tmp604;
    const double _tmp609 = _tmp21*_tmp571*_tmp94;
    const double _tmp439 = _tmp531 - 3750000*m_wrist_3_link*(436600*_tmp100 + 990039*_tmp15 + 378600*_tmp609);
    const double _tmp532 = 109150*m_wrist_3_link + 1329671;
    const double _tmp566 = -631*_tmp21*_tmp26 + _tmp23*_tmp505;
    const double _tmp610 = _tmp22*_tmp527;
    const double _tmp611 = 3050111*_tmp573;
    const double _tmp612 = 3*_tmp566;
    const double _tmp613 = _tmp27*_tmp612;
    const double _tmp631 = _tmp22*_tmp606 - _tmp613;
    const double _tmp539 = _tmp100*(-_tmp607*_tmp631 + _tmp610 - _tmp611);
    const double _tmp614 = _tmp532*_tmp94;
    const double _tmp456 = 575000*_tmp539 + 1150000*_tmp614;
    const double _tmp457 = 11500000*_tmp539 + 23000000*_tmp614;
    const double _tmp615 = _tmp0*wrist_3_dot;
    const double _tmp616 = _tmp3*_tmp578*wrist_2_dot;
    const double _tmp544 = 171364731454*_tmp615 + 166855268546*_tmp616;
    const double _tmp617 = 2*wrist_1_dot;
    const double _tmp618 = _tmp3*_tmp574*wrist_3_dot;
    const double _tmp632 = _tmp52*wrist_2_dot;
    const double _tmp619 = 92*_tmp632;
    const double _tmp620 = 7882777646884*_tmp618;
    const double _tmp621 = 108847500000*_tmp581*_tmp94;
    const double _tmp622 = 92*wrist_1_dot;
    const double _tmp623 = 92*shoulder_lift_dot;
    const double _tmp624 = 92*shoulder_pan_dot;
    const double _tmp625 = 29701170*_tmp15;
    const double _tmp626 = 187500*_tmp94;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000000.0)*_tmp473*(wrist_2_dot*wrist_2_dot) + (1.0/230000000000000.0)*elbow_dot*(-46*_tmp19*wrist_1_dot - 23*_tmp38*elbow_dot + 3941388823442*_tmp615 + 3837671176558*_tmp616 + 46*_tmp90*shoulder_pan_dot + 10*left_wheel_dot*(-_tmp138 - _tmp589) + 10*right_wheel_dot*(_tmp138 - _tmp589) + 46*shoulder_lift_dot*(1062500*_tmp26*_tmp488 - _tmp38 - _tmp43)) + (1.0/2116000000000000.0)*left_wheel_dot*(-_tmp619 + _tmp620 + _tmp622*(-_tmp114 - _tmp621) + _tmp623*(375000*_tmp100*(_tmp27*(_tmp26*_tmp488 + 850000*m_wrist_3_link + 8706130) + _tmp488*_tmp570 + _tmp587) - _tmp142 - _tmp93) + _tmp624*(750000*_tmp100*_tmp532 - _tmp302 - _tmp456 + _tmp608*(_tmp607*_tmp631 - _tmp610 + _tmp611)) + left_wheel_dot*(_tmp439 + _tmp457 + 12506620375000*m_wrist_3_link + 243581279372853) + 2*right_wheel_dot*(-_tmp439 - 7216620375000*m_wrist_3_link - 11847539372853)) + (1.0/2116000000000000.0)*right_wheel_dot*(_tmp619 - _tmp620 + _tmp622*(_tmp114 - _tmp621) + _tmp623*(-_tmp142 + 125*_tmp27*(_tmp26*_tmp484 + 1855550000*m_wrist_3_link + 15991310510) + _tmp570*_tmp586 + _tmp590*(-_tmp27*_tmp527 - 3050111*_tmp570 + 100*m_wrist_3_link*(_tmp22*_tmp612 + _tmp27*_tmp606)) - _tmp83) + _tmp624*(-997253250000*_tmp100 + 2*_tmp22*(_tmp510 + _tmp528*_tmp626) + 2*_tmp23*(_tmp512 + _tmp530*_tmp626) - _tmp456 + _tmp521 - _tmp569 - 166855268546*_tmp600 + 12500*m_wrist_3_link*(-6549000*_tmp100 - 5679000*_tmp609 - _tmp625 + 69892963)) + right_wheel_dot*(-_tmp457 + _tmp531 + 125000*m_wrist_3_link*(-13098000*_tmp100 - 11358000*_tmp609 - _tmp625 + 100052963) + 243581279372853)) + (1.0/10000000000000.0)*shoulder_lift_dot*(_tmp544 + _tmp617*(-_tmp19 - _tmp43) + 2*_tmp93*shoulder_pan_dot + shoulder_lift_dot*(6481485875000*_tmp26 - _tmp37 + _tmp602*(-_tmp601 - 25500*_tmp605 + 68688737) + 12795483289515)) + (1.0/10000000000000.0)*shoulder_pan_dot*(_tmp302*shoulder_pan_dot - _tmp617*_tmp83 - 171364731454*_tmp618 + 2*_tmp632) + (1.0/10000000000000.0)*wrist_1_dot*(_tmp544 + wrist_1_dot*(_tmp501 + _tmp569 + 1280837555310)) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 486 */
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
    0, {1, 1}, 1, 486,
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
    /* Intermediate terms (274) */
    const double _tmp1 = nhgen_sin(wrist_3);
    const double _tmp3 = nhgen_cos(wrist_3);
    const double _tmp6 = nhgen_cos(wrist_2);
    const double _tmp8 = nhgen_sin(wrist_2);
    const double _tmp12 = nhgen_cos(wrist_1);
    const double _tmp14 = nhgen_sin(wrist_1);
    const double _tmp24 = nhgen_cos(elbow);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp39 = nhgen_sin(shoulder_lift);
    const double _tmp41 = nhgen_cos(shoulder_lift);
    const double _tmp54 = nhgen_cos(shoulder_pan);
    const double _tmp56 = nhgen_sin(shoulder_pan);
    const double _tmp60 = m_wrist_3_link + 21403.0/500.0;
    const double _tmp61 = nhgen_sin(left_wheel);
    const double _tmp62 = nhgen_sin(right_wheel);
    const double _tmp63 = nhgen_cos(left_wheel);
    const double _tmp64 = nhgen_cos(right_wheel);
    const double _tmp67 = -5.0/23.0*left_wheel_dot + (5.0/23.0)*right_wheel_dot;
    const double _tmp79 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp113 = nhgen_cos(yaw);
    const double _tmp114 = nhgen_sin(yaw);
    const double _tmp21 = (4707.0/80000000.0)*m_wrist_3_link*(2615 - 1262*_tmp14) + 566741645931.0/1000000000000.0;
    const double _tmp140 = (85682365727.0/5000000000000.0)*(_tmp1*_tmp1) + (16911.0/500000.0)*(_tmp3*_tmp3);
    const double _tmp234 = (3583449.0/400000000.0)*m_wrist_3_link;
    const double _cr1 = -_tmp140 + _tmp234 + 405328071691.0/2500000000000.0;
    const double _cr3 = _tmp234 + 320773071691.0/2500000000000.0;
    const double _cr4 = _tmp140 + 10971.0/50000.0;
    const double _cr5 = (93.0/1000.0)*m_wrist_3_link + 113367.0/1000000.0;
    const double _tmp142 = (_tmp6*_tmp6);
    const double _tmp143 = (_tmp8*_tmp8);
    const double _tmp235 = (8649.0/1000000.0)*m_wrist_3_link;
    const double _cr6 = _cr1*_tmp142 + _cr3*_tmp143 + _tmp235 + 121715886531.0/1000000000000.0;
    const double _cr7 = _tmp6*_tmp8*(_cr1 - _cr3);
    const double _tmp236 = (83427634273.0/5000000000000.0)*_tmp1*_tmp3;
    const double _tmp237 = _tmp236*_tmp6;
    const double _tmp238 = _tmp12*_tmp237;
    const double _tmp19 = -_cr6*_tmp14 + _tmp238;
    const double _cr9 = _cr1*(1 - _tmp142) + _cr3*(1 - _tmp143) + 111172755531.0/1000000000000.0;
    const double _tmp239 = _tmp236*_tmp8;
    const double _cr10 = _tmp239 - 176049.0/20000000.0*m_wrist_3_link;
    const double _tmp22 = _cr10*_tmp12 - _cr7*_tmp14;
    const double _tmp23 = _cr10*_tmp14 + _cr7*_tmp12;
    const double _cr11 = _cr4 + _tmp235 + 229963131.0/1000000000.0;
    const double _tmp240 = -_tmp14*_tmp237;
    const double _tmp17 = _cr11*_tmp12 + _tmp240;
    const double _cr13 = (3.0/20000.0)*m_wrist_3_link*(2615 - 631*_tmp14) + 3050111.0/2000000.0;
    const double _tmp241 = _cr13*_tmp26;
    const double _tmp242 = _tmp12*_tmp24;
    const double _tmp243 = (1893.0/20000.0)*m_wrist_3_link;
    const double _tmp28 = _tmp241 + _tmp242*_tmp243;
    const double _tmp244 = _cr13*_tmp24;
    const double _tmp245 = _tmp12*_tmp26;
    const double _tmp36 = (17.0/20.0)*_tmp244 - 32181.0/400000.0*_tmp245*m_wrist_3_link;
    const double _tmp246 = _tmp12*_tmp17;
    const double _tmp247 = _tmp14*_tmp19;
    const double _cr14 = _tmp21 + _tmp246 - _tmp247;
    const double _cr16 = -1.0/80000000.0*_tmp12*(80000000*_tmp19 + 2970117*m_wrist_3_link) - _tmp14*_tmp17;
    const double _tmp32 = -_cr14*_tmp26 + _cr16*_tmp24;
    const double _cr17 = _cr9 + _tmp21;
    const double _cr18 = -1569.0/4000.0*_cr5 - _tmp23;
    const double _tmp248 = _tmp22*_tmp24;
    const double _tmp37 = _cr18*_tmp26 + _tmp248;
    const double _tmp249 = _tmp22*_tmp26;
    const double _tmp38 = _cr18*_tmp24 - _tmp249;
    const double _cr19 = _cr11 + _cr6 - _tmp246 + _tmp247 + 819.0/200000.0;
    const double _tmp34 = -_cr16*_tmp26 + _cr19*_tmp24;
    const double _cr21 = _cr5 - 1197.0/10000.0*m_wrist_3_link - 5641461.0/10000000.0;
    const double _tmp50 = (2717.0/10000.0)*_cr21 + (7382089.0/400000000.0)*m_wrist_3_link;
    const double _tmp157 = m_wrist_3_link*(8500 - 1893*_tmp245);
    const double _cr22 = (1.0/20000.0)*_tmp157 + _tmp244 + 870613.0/200000.0;
    const double _tmp42 = -_cr22*_tmp41 + _tmp28*_tmp39;
    const double _tmp250 = _tmp28*_tmp41;
    const double _tmp45 = -_cr22*_tmp39 - _tmp250;
    const double _tmp251 = -1197.0/5000.0*_cr5;
    const double _tmp252 = _tmp26*_tmp32;
    const double _tmp253 = _tmp24*_tmp34;
    const double _cr23 = _cr14 + _cr19 + _tmp251 + _tmp252 - _tmp253 + _tmp36 + (19495309.0/100000000.0)*m_wrist_3_link + 45092894727.0/25000000000.0;
    const double _tmp254 = (2265921.0/200000000.0)*m_wrist_3_link;
    const double _cr24 = (1197.0/10000.0)*_tmp241 + _tmp242*_tmp254 + _tmp37;
    const double _cr25 = (1.0/800000.0)*_tmp24*(-32181*_tmp12*m_wrist_3_link + 800000*_tmp32) + (1.0/40.0)*_tmp26*(-17*_cr13 + 40*_tmp34);
    const double _tmp48 = -_cr23*_tmp39 + _cr25*_tmp41;
    const double _cr26 = _cr17 + _tmp36 + (289.0/1600.0)*m_wrist_3_link + 173618750091.0/100000000000.0;
    const double _cr27 = -17.0/40.0*_cr5 + (1197.0/200000000.0)*_tmp157 + (1197.0/10000.0)*_tmp244 + _tmp38 + 95904837.0/400000000.0;
    const double _cr28 = _tmp251 - _tmp252 + _tmp253 + (1432809.0/100000000.0)*m_wrist_3_link + 8263568817.0/100000000000.0;
    const double _tmp46 = -_cr25*_tmp39 + _cr28*_tmp41;
    const double _cr30 = _cr21 + (2717.0/20000.0)*m_wrist_3_link + 17804501.0/10000000.0;
    const double _tmp255 = _cr30*_tmp56;
    const double _tmp256 = _tmp42*_tmp54;
    const double _tmp58 = -_tmp255 - _tmp256;
    const double _tmp59 = _cr30*_tmp54 - _tmp42*_tmp56;
    const double _cr37 = _cr23 + _cr28 + _tmp39*_tmp48 - _tmp41*_tmp46 + _tmp50 + 49706829217.0/200000000000.0;
    const double _cr45 = _cr37 + (3.0/20.0)*_tmp58;
    const double _tmp257 = (5.0/23.0)*_cr45;
    const double _tmp258 = (1.0/20.0)*_tmp59;
    const double _tmp122 = -_tmp257 - _tmp258;
    const double _tmp136 = _tmp257 - _tmp258;
    const double _cr49 = -_cr24*_tmp41 - _cr27*_tmp39 - 2717.0/20000.0*_tmp45;
    const double _tmp259 = (3.0/20.0)*_tmp56;
    const double _cr54 = _cr49 + _tmp259*_tmp45;
    const double _tmp260 = (5.0/23.0)*_cr54;
    const double _tmp125 = -_tmp260 + (1.0/20.0)*_tmp45*_tmp54;
    const double _tmp261 = (1.0/20.0)*_tmp54;
    const double _tmp137 = _tmp260 + _tmp261*_tmp45;
    const double _cr55 = -_tmp243*_tmp245 + _tmp244;
    const double _cr57 = (1197.0/10000.0)*_tmp28 + _tmp37;
    const double _cr58 = _cr17 + (17.0/40.0)*_cr55;
    const double _cr59 = (1197.0/10000.0)*_cr55 + _tmp38;
    const double _cr60 = -_cr55*_tmp39 - _tmp250;
    const double _cr63 = -_cr57*_tmp41 - _cr59*_tmp39 - 2717.0/20000.0*_cr60;
    const double _cr68 = _cr60*_tmp259 + _cr63;
    const double _tmp262 = (5.0/23.0)*_cr68;
    const double _tmp263 = _cr60*_tmp261;
    const double _tmp128 = -_tmp262 + _tmp263;
    const double _tmp138 = _tmp262 + _tmp263;
    const double _cr72 = _cr9 - 2970117.0/80000000.0*_tmp14*m_wrist_3_link;
    const double _tmp171 = _tmp14*_tmp24 + _tmp245;
    const double _tmp172 = -_tmp14*_tmp26 + _tmp242;
    const double _cr76 = _tmp172*_tmp254 - _tmp23*_tmp26 + _tmp248;
    const double _cr77 = _cr72 - 32181.0/800000.0*_tmp171*m_wrist_3_link;
    const double _cr78 = -_tmp171*_tmp254 - _tmp23*_tmp24 - _tmp249;
    const double _cr79 = _tmp243*(_tmp171*_tmp39 - _tmp172*_tmp41);
    const double _cr82 = -_cr76*_tmp41 - _cr78*_tmp39 - 2717.0/20000.0*_cr79;
    const double _cr87 = _cr79*_tmp259 + _cr82;
    const double _tmp264 = (5.0/23.0)*_cr87;
    const double _tmp265 = _cr79*_tmp261;
    const double _tmp131 = -_tmp264 + _tmp265;
    const double _tmp139 = _tmp264 + _tmp265;
    const double _cr90 = _cr4*_tmp12 + _tmp240;
    const double _cr91 = -_cr4*_tmp14 - _tmp238;
    const double _cr92 = _cr90*_tmp24 + _cr91*_tmp26;
    const double _cr93 = -_cr90*_tmp26 + _cr91*_tmp24;
    const double _cr95 = -_cr92*_tmp41 - _cr93*_tmp39;
    const double _cr105 = -85682365727.0/5000000000000.0*_tmp8*(_tmp171*_tmp41 + _tmp172*_tmp39);
    const double _cr110 = _cr37 - 3.0/10.0*_tmp255 - 3.0/10.0*_tmp256 + (263333333333.0/100000000000000.0)*(_tmp61*_tmp61) + (263333333333.0/100000000000000.0)*(_tmp62*_tmp62) + (263333333333.0/100000000000000.0)*(_tmp63*_tmp63) + (263333333333.0/100000000000000.0)*(_tmp64*_tmp64) + (9.0/400.0)*m_wrist_3_link + 1497801666667.0/1000000000000.0;
    const double _tmp266 = (25.0/529.0)*_cr110;
    const double _tmp118 = _tmp266 + (1.0/400.0)*_tmp60 + 1.0/200.0;
    const double _tmp119 = -_tmp266 + (1.0/400.0)*_tmp60;
    const double _tmp228 = (1.0/20.0)*left_wheel_dot + (1.0/20.0)*right_wheel_dot;
    const double _tmp68 = (_tmp67*_tmp67);
    const double _ne20 = _tmp67 + shoulder_pan_dot;
    const double _tmp267 = _tmp228*_tmp67;
    const double _ne21 = _tmp267*_tmp56 - 3.0/20.0*_tmp54*_tmp68;
    const double _ne22 = _tmp259*_tmp68 + _tmp267*_tmp54;
    const double _tmp178 = (_ne20*_ne20);
    const double _ne25 = _ne22 - 2717.0/20000.0*_tmp178;
    const double _tmp179 = _ne20*(-_tmp24*_tmp41 + _tmp26*_tmp39);
    const double _tmp180 = _ne20*(_tmp24*_tmp39 + _tmp26*_tmp41);
    const double _ne30 = -_ne21*_tmp39 - _tmp41*g;
    const double _ne31 = _ne21*_tmp41 - _tmp39*g;
    const double _tmp181 = (_tmp41*_tmp41);
    const double _ne36 = -_tmp178*(_tmp181 + (_tmp39*_tmp39));
    const double _ne40 = -_tmp178*_tmp181 - _tmp79;
    const double _tmp268 = _tmp178*_tmp39*_tmp41;
    const double _ne41 = _ne30 + (17.0/40.0)*_tmp268;
    const double _tmp269 = _ne20*shoulder_lift_dot;
    const double _tmp270 = _tmp269*_tmp39;
    const double _ne42 = _ne25 - 1197.0/10000.0*_ne36 - 17.0/20.0*_tmp270;
    const double _ne43 = _ne31 + (17.0/40.0)*_ne40;
    const double _tmp90 = (_tmp179*_tmp179);
    const double _tmp233 = elbow_dot + shoulder_lift_dot;
    const double _tmp86 = (_tmp233*_tmp233);
    const double _tmp271 = _tmp12*_tmp180 - _tmp14*_tmp179;
    const double _tmp272 = _tmp12*_tmp179 + _tmp14*_tmp180;
    const double _ne49 = _ne41*_tmp24 - _ne43*_tmp26;
    const double _ne50 = _ne41*_tmp26 + _ne43*_tmp24;
    const double _ne59 = -_tmp86 - _tmp90;
    const double _tmp273 = _tmp179*_tmp180;
    const double _ne60 = _ne49 - 1569.0/4000.0*_tmp273;
    const double _tmp274 = _tmp180*_tmp233;
    const double _ne61 = _ne42 - 1569.0/2000.0*_tmp274;
    const double _ne62 = _ne50 + (1569.0/4000.0)*_ne59;
    const double _tmp98 = (_tmp271*_tmp271);
    const double _tmp290 = _tmp233 + wrist_1_dot;
    const double _tmp100 = _tmp271*_tmp6 + _tmp290*_tmp8;
    const double _tmp101 = -_tmp271*_tmp8 + _tmp290*_tmp6;
    const double _tmp95 = (_tmp272*_tmp272);
    const double _ne66 = -_tmp272*_tmp290;
    const double _ne67 = _tmp271*_tmp290;
    const double _ne68 = -_ne60*_tmp14 - _ne62*_tmp12;
    const double _ne69 = _ne60*_tmp12 - _ne62*_tmp14;
    const double _ne71 = -_ne67 + _tmp271*_tmp290;
    const double _ne74 = -_tmp95 - _tmp98;
    const double _tmp275 = _tmp272*_tmp290;
    const double _ne77 = _ne66 + _tmp275;
    const double _ne79 = _ne68 + (93.0/1000.0)*_ne71;
    const double _ne80 = _ne61 + (93.0/1000.0)*_ne74;
    const double _ne81 = _ne69 + (93.0/1000.0)*_ne77;
    const double _tmp105 = (_tmp100*_tmp100);
    const double _tmp102 = (_tmp101*_tmp101);
    const double _ne84 = _tmp272 + wrist_2_dot;
    const double _tmp107 = -_ne84*_tmp1 + _tmp100*_tmp3;
    const double _tmp108 = _ne84*_tmp3 + _tmp1*_tmp100;
    const double _ne85 = _ne66*_tmp6 + _tmp101*wrist_2_dot;
    const double _ne86 = -_ne66*_tmp8 - _tmp100*wrist_2_dot;
    const double _ne87 = _ne79*_tmp6 + _ne80*_tmp8;
    const double _ne88 = -_ne79*_tmp8 + _ne80*_tmp6;
    const double _tmp276 = _ne84*_tmp100;
    const double _ne91 = _ne86 + _tmp276;
    const double _tmp277 = _ne84*_tmp101;
    const double _ne94 = -_ne85 + _tmp277;
    const double _ne97 = -_tmp102 - _tmp105;
    const double _ne98 = _ne87 + (1893.0/20000.0)*_ne91;
    const double _ne99 = _ne88 + (1893.0/20000.0)*_ne94;
    const double _ne100 = _ne81 + (1893.0/20000.0)*_ne97;
    const double _ne102 = _tmp101 + wrist_3_dot;
    const double _ne104 = -_ne67*_tmp1 + _ne85*_tmp3 - _tmp108*wrist_3_dot;
    const double _ne105 = _ne67*_tmp3 + _ne85*_tmp1 + _tmp107*wrist_3_dot;
    const double _ne106 = -_ne100*_tmp1 + _ne98*_tmp3;
    const double _ne107 = _ne100*_tmp3 + _ne98*_tmp1;
    const double _ne121 = (8393.0/1000.0)*_ne30 + (58751.0/25000.0)*_tmp268;
    const double _ne122 = (8393.0/1000.0)*_ne25 - 58751.0/12500.0*_tmp270;
    const double _ne123 = (8393.0/1000.0)*_ne31 + (58751.0/25000.0)*_ne40;
    const double _ne124 = -7.0/25.0*_ne122 + (21933697591.0/50000000000.0)*_ne20*_tmp39*shoulder_lift_dot;
    const double _ne125 = (7.0/25.0)*_ne121 + (21178327591.0/100000000000.0)*_tmp268;
    const double _ne127 = (91.0/40.0)*_ne49 - 91.0/160.0*_tmp273;
    const double _ne128 = (91.0/40.0)*_ne42 - 91.0/80.0*_tmp274;
    const double _ne129 = (91.0/40.0)*_ne50 + (91.0/160.0)*_ne59;
    const double _ne130 = -1.0/4.0*_ne128 + (11848953389.0/125000000000.0)*_tmp180*_tmp233;
    const double _ne131 = (1.0/4.0)*_ne127 - 11337078389.0/250000000000.0*_tmp273;
    const double _ne136 = (111172755531.0/1000000000000.0)*_ne66 + (108247244469.0/1000000000000.0)*_tmp275;
    const double _ne142 = (111172755531.0/1000000000000.0)*_ne85 + (108247244469.0/1000000000000.0)*_tmp277;
    const double _ne143 = (111172755531.0/1000000000000.0)*_ne86 - 108247244469.0/1000000000000.0*_tmp276;
    const double _tmp278 = (83427634273.0/5000000000000.0)*_tmp108;
    const double _ne148 = _ne102*_tmp278 + (85682365727.0/5000000000000.0)*_ne104;
    const double _ne149 = (85682365727.0/5000000000000.0)*_ne86 - _tmp107*_tmp278;
    const double _ne151 = m_wrist_3_link*(_ne106*_tmp3 + _ne107*_tmp1);
    const double _ne152 = m_wrist_3_link*(-_ne106*_tmp1 + _ne107*_tmp3);
    const double _ne153 = _ne151 + (1219.0/1000.0)*_ne87;
    const double _tmp279 = _ne99*m_wrist_3_link;
    const double _ne154 = (1219.0/1000.0)*_ne88 + _tmp279;
    const double _ne155 = _ne152 + (1219.0/1000.0)*_ne81;
    const double _tmp280 = (16911.0/500000.0)*_ne105;
    const double _ne156 = _ne142 + _ne148*_tmp3 + _tmp1*_tmp280 - 1893.0/20000.0*_tmp279;
    const double _ne157 = _ne143 + _ne149 + (1893.0/20000.0)*_ne151;
    const double _tmp281 = (10971.0/50000.0)*_ne67;
    const double _ne158 = -_ne148*_tmp1 + _tmp280*_tmp3 + _tmp281;
    const double _ne159 = _ne153*_tmp6 - _ne154*_tmp8;
    const double _ne160 = _ne153*_tmp8 + _ne154*_tmp6;
    const double _ne161 = _ne159 + (1219.0/1000.0)*_ne68;
    const double _ne162 = _ne160 + (1219.0/1000.0)*_ne61;
    const double _ne163 = _ne155 + (1219.0/1000.0)*_ne69;
    const double _ne164 = _ne136 + (93.0/1000.0)*_ne155 + _ne156*_tmp6 - _ne157*_tmp8;
    const double _ne165 = _ne156*_tmp8 + _ne157*_tmp6 - 108247244469.0/1000000000000.0*_tmp271*_tmp272;
    const double _ne166 = _ne158 - 93.0/1000.0*_ne159 + _tmp281;
    const double _ne167 = -_ne161*_tmp14 + _ne163*_tmp12;
    const double _ne168 = -_ne161*_tmp12 - _ne163*_tmp14;
    const double _ne169 = _ne127 + _ne167;
    const double _ne170 = _ne128 + _ne162;
    const double _ne171 = _ne129 + _ne168;
    const double _ne172 = _ne130 - 1569.0/4000.0*_ne162 - _ne164*_tmp14 + _ne166*_tmp12;
    const double _ne173 = _ne131 + _ne165 + (1569.0/4000.0)*_ne167;
    const double _ne174 = -_ne164*_tmp12 - _ne166*_tmp14 + (819.0/200000.0)*_tmp179*_tmp233;
    const double _ne175 = _ne169*_tmp24 + _ne171*_tmp26;
    const double _ne176 = -_ne169*_tmp26 + _ne171*_tmp24;
    const double _ne177 = _ne121 + _ne175;
    const double _ne178 = _ne122 + _ne170;
    const double _ne179 = _ne123 + _ne176;
    const double _ne180 = _ne124 - 17.0/40.0*_ne170 + _ne172*_tmp24 + _ne174*_tmp26 - 1197.0/10000.0*_ne176;
    const double _ne181 = _ne125 + _ne173 + (17.0/40.0)*_ne175;
    const double _ne182 = -_ne172*_tmp26 + _ne174*_tmp24 + (1197.0/10000.0)*_ne175 - 75537.0/5000000.0*_tmp269*_tmp41;
    const double _ne183 = -_ne177*_tmp39 + _ne179*_tmp41;
    const double _ne185 = _ne183 + (37.0/10.0)*_ne21;
    const double _ne186 = _ne178 + (37.0/10.0)*_ne22;
    const double _ne189 = -_ne180*_tmp41 - _ne182*_tmp39 - 2717.0/20000.0*_ne183;
    const double _ne190 = _ne185*_tmp54 - _ne186*_tmp56;
    const double _ne191 = _ne185*_tmp56 + _ne186*_tmp54;
    const double _ne192 = _ne190 + (2.0/5.0)*_tmp68;
    const double _ne197 = _ne189 + (3.0/20.0)*_ne191 - 2.0/5.0*_tmp267;
    const double _tmp282 = (1.0/46.0)*_tmp59;
    const double _tmp283 = (5.0/23.0)*_cr95;
    const double _tmp285 = (5.0/23.0)*_cr105;
    const double _tmp287 = (85682365727.0/5000000000000.0)*_tmp6;
    const double _tmp288 = (1.0/20.0)*_ne192;
    const double _tmp289 = (5.0/23.0)*_ne197;
    /* Outputs */
    double _blk_qdot[11] = {0.0};
    _blk_qdot[0] = _tmp113*_tmp228;
    _blk_qdot[1] = _tmp114*_tmp228;
    _blk_qdot[2] = _tmp67;
    _blk_qdot[3] = left_wheel_dot;
    _blk_qdot[4] = right_wheel_dot;
    _blk_qdot[5] = shoulder_pan_dot;
    _blk_qdot[6] = shoulder_lift_dot;
    _blk_qdot[7] = elbow_dot;
    _blk_qdot[8] = wrist_1_dot;
    _blk_qdot[9] = wrist_2_dot;
    _blk_qdot[10] = wrist_3_dot;
    double _blk_Mr[64] = {0.0};
    _blk_Mr[0] = _tmp118 + _tmp282;
    _blk_Mr[1] = _tmp119;
    _blk_Mr[2] = _tmp122;
    _blk_Mr[3] = _tmp125;
    _blk_Mr[4] = _tmp128;
    _blk_Mr[5] = _tmp131;
    _blk_Mr[6] = -_tmp283;
    _blk_Mr[7] = -_tmp285;
    _blk_Mr[8] = _tmp119;
    _blk_Mr[9] = _tmp118 - _tmp282;
    _blk_Mr[10] = _tmp136;
    _blk_Mr[11] = _tmp137;
    _blk_Mr[12] = _tmp138;
    _blk_Mr[13] = _tmp139;
    _blk_Mr[14] = _tmp283;
    _blk_Mr[15] = _tmp285;
    _blk_Mr[16] = _tmp122;
    _blk_Mr[17] = _tmp136;
    _blk_Mr[18] = _cr37;
    _blk_Mr[19] = _cr49;
    _blk_Mr[20] = _cr63;
    _blk_Mr[21] = _cr82;
    _blk_Mr[22] = _cr95;
    _blk_Mr[23] = _cr105;
    _blk_Mr[24] = _tmp125;
    _blk_Mr[25] = _tmp137;
    _blk_Mr[26] = _cr49;
    _blk_Mr[27] = _cr26;
    _blk_Mr[28] = _cr58;
    _blk_Mr[29] = _cr77;
    _blk_Mr[30] = _tmp239;
    _blk_Mr[31] = _tmp287;
    _blk_Mr[32] = _tmp128;
    _blk_Mr[33] = _tmp138;
    _blk_Mr[34] = _cr63;
    _blk_Mr[35] = _cr58;
    _blk_Mr[36] = _cr17;
    _blk_Mr[37] = _cr72;
    _blk_Mr[38] = _tmp239;
    _blk_Mr[39] = _tmp287;
    _blk_Mr[40] = _tmp131;
    _blk_Mr[41] = _tmp139;
    _blk_Mr[42] = _cr82;
    _blk_Mr[43] = _cr77;
    _blk_Mr[44] = _cr72;
    _blk_Mr[45] = _cr9;
    _blk_Mr[46] = _tmp239;
    _blk_Mr[47] = _tmp287;
    _blk_Mr[48] = -_tmp283;
    _blk_Mr[49] = _tmp283;
    _blk_Mr[50] = _cr95;
    _blk_Mr[51] = _tmp239;
    _blk_Mr[52] = _tmp239;
    _blk_Mr[53] = _tmp239;
    _blk_Mr[54] = _cr4;
    _blk_Mr[56] = -_tmp285;
    _blk_Mr[57] = _tmp285;
    _blk_Mr[58] = _cr105;
    _blk_Mr[59] = _tmp287;
    _blk_Mr[60] = _tmp287;
    _blk_Mr[61] = _tmp287;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = _tmp288 - _tmp289;
    _blk_Vr[1] = _tmp288 + _tmp289;
    _blk_Vr[2] = _ne189;
    _blk_Vr[3] = _ne181;
    _blk_Vr[4] = _ne173;
    _blk_Vr[5] = _ne165;
    _blk_Vr[6] = _ne158;
    _blk_Vr[7] = _ne149;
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
    /* Total ops: 844 */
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
    1, {19, 1}, 19, 844,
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
    /* Intermediate terms (331) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp3 = nhgen_sin(shoulder_pan);
    const double _tmp5 = nhgen_cos(wrist_2);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = (_tmp8*_tmp8);
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = (_tmp11*_tmp11);
    const double _tmp20 = nhgen_cos(wrist_3);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp27 = nhgen_sin(wrist_1);
    const double _tmp32 = nhgen_cos(shoulder_pan);
    const double _tmp50 = nhgen_sin(shoulder_lift);
    const double _tmp51 = nhgen_sin(elbow);
    const double _tmp134 = nhgen_sin(wrist_3);
    const double _tmp1434 = 631*_tmp27;
    const double _tmp968 = _tmp1434 - 2615;
    const double _tmp1435 = _tmp0*_tmp968;
    const double _tmp1436 = _tmp51*_tmp8;
    const double _tmp1244 = 3*_tmp1435 + 1893*_tmp1436 - 8500;
    const double _tmp1437 = 3050111*_tmp0;
    const double _tmp974 = _tmp1437 + 8706130;
    const double _tmp1438 = 100*m_wrist_3_link;
    const double _tmp1296 = _tmp1244*_tmp1438 - _tmp974;
    const double _tmp1439 = 2*_tmp9;
    const double _tmp1246 = _tmp1439 - 1;
    const double _tmp1440 = 1700*_tmp0;
    const double _tmp984 = 3138*_tmp1 + _tmp1440 - 1569;
    const double _tmp1441 = 83427634273*_tmp21;
    const double _tmp990 = _tmp1441*(_tmp6 + 1);
    const double _tmp1442 = 83427634273*_tmp6;
    const double _tmp1248 = _tmp1442 - _tmp990;
    const double _tmp1301 = _tmp1248 - 1082472444690;
    const double _tmp1443 = _tmp1301 + 44793112500*m_wrist_3_link;
    const double _tmp1444 = _tmp134*_tmp20;
    const double _tmp1445 = _tmp1444*_tmp8;
    const double _tmp1446 = _tmp1445*_tmp5;
    const double _tmp1447 = 83427634273*_tmp1446;
    const double _tmp1001 = 4*_tmp27*(_tmp1447 + 92816156250*m_wrist_3_link);
    const double _tmp1307 = _tmp1248 + 1730760784965;
    const double _tmp1448 = -_tmp1439*_tmp1443;
    const double _tmp1449 = -_tmp1001 + _tmp1307 + _tmp1448 + 814093425000*m_wrist_3_link;
    const double _tmp1450 = 2*_tmp1;
    const double _tmp1451 = _tmp1450 - 1;
    const double _tmp1452 = _tmp1444*_tmp5;
    const double _tmp1453 = 83427634273*_tmp1452;
    const double _tmp1454 = _tmp1246*_tmp1453;
    const double _tmp1455 = _tmp1451*_tmp1454;
    const double _tmp1456 = _tmp968*m_wrist_3_link;
    const double _tmp1457 = 318750000*_tmp1456;
    const double _tmp1458 = 118312500*m_wrist_3_link;
    const double _tmp1459 = _tmp1458*_tmp984;
    const double _tmp1460 = -_tmp1443*_tmp27;
    const double _tmp1004 = _tmp50*(-_tmp1455 + _tmp51*(-_tmp0*_tmp1449 + _tmp1457 - 3240742937500) + _tmp8*(-_tmp1451*_tmp1460 - _tmp1459));
    const double _tmp1322 = 300*_tmp1456 - 3050111;
    const double _tmp1461 = 185632312500*m_wrist_3_link;
    const double _tmp1255 = _tmp1460 + _tmp1461;
    const double _tmp1324 = _tmp1255*_tmp8 + _tmp1454;
    const double _tmp1462 = 16090500*_tmp1436;
    const double _tmp1019 = -_tmp1462 + 14850585*_tmp27 + 3561263;
    const double _tmp1464 = 25000*m_wrist_3_link;
    const double _tmp1465 = _tmp1019*_tmp1464;
    const double _tmp1466 = _tmp1444*_tmp27*_tmp5;
    const double _tmp1467 = _tmp1466*_tmp8;
    const double _tmp1468 = 333710537092*_tmp1467;
    const double _tmp1469 = _tmp1324*_tmp51;
    const double _tmp1470 = 159375000*_tmp1456 + _tmp1469 - 1620371468750;
    const double _tmp1471 = 4*_tmp0;
    const double _tmp1024 = _tmp12*(-_tmp1248 - _tmp1448 + _tmp1449*_tmp1450 + _tmp1465 + _tmp1468 - _tmp1470*_tmp1471 + 6874639719585);
    const double _tmp1026 = _tmp21 - 1;
    const double _tmp1472 = -_tmp1*_tmp1449;
    const double _tmp1473 = _tmp1026*_tmp6;
    const double _tmp1474 = -_tmp1443*_tmp9;
    const double _tmp1475 = _tmp1296*_tmp32;
    const double _tmp1476 = _tmp0*_tmp1324;
    const double _tmp1477 = 375000*_tmp32;
    const double _tmp1478 = _tmp1322*_tmp50;
    const double _tmp1029 = (1.0/105800000000000.0)*_tmp1024 + (1.0/52900000000000.0)*_tmp11*(_tmp1004 - 375000*_tmp1475) - 83427634273.0/52900000000000.0*_tmp1467 + (1.0/105800000000000.0)*_tmp1472 - 83427634273.0/105800000000000.0*_tmp1473 + (1.0/105800000000000.0)*_tmp1474 - 3989013.0/211600000.0*_tmp3 + (1.0/52900000000000.0)*_tmp51*(_tmp1476 + _tmp1477*_tmp1478);
    const double _tmp1479 = _tmp50*_tmp8;
    const double _tmp1480 = _tmp0*_tmp1479*_tmp32;
    const double _tmp225 = _tmp1029 - 3.0/846400000.0*m_wrist_3_link*(378600*_tmp1480 + 990039*_tmp27 + 436600*_tmp3);
    const double _tmp1030 = 109150*m_wrist_3_link + 1329671;
    const double _tmp1260 = 631*_tmp0*_tmp8 - _tmp51*_tmp968;
    const double _tmp1344 = _tmp11*_tmp1244 + 3*_tmp1260*_tmp50;
    const double _tmp1481 = _tmp50*_tmp51;
    const double _tmp1482 = 3050111*_tmp1481;
    const double _tmp1483 = -_tmp11*_tmp974 + _tmp1344*_tmp1438 + _tmp1482;
    const double _tmp1484 = _tmp1030*_tmp32;
    const double _tmp1485 = -_tmp1483*_tmp3;
    const double _tmp234 = (1.0/46000000.0)*_tmp1484 + (1.0/92000000.0)*_tmp1485;
    const double _tmp235 = -_tmp225 - 57732963.0/8464000000.0*m_wrist_3_link - 11847539372853.0/1058000000000000.0;
    const double _tmp370 = (1.0/20000000.0)*_tmp1484 + (1.0/40000000.0)*_tmp1485;
    const double _tmp1486 = 29701170*_tmp27;
    const double _tmp1044 = 5679000*_tmp1480 + _tmp1486 + 6549000*_tmp3 - 69892963;
    const double _tmp1053 = -_tmp1443*_tmp1450 + _tmp1443;
    const double _tmp1487 = (3989013.0/92000000.0)*_tmp3;
    const double _tmp1489 = (83427634273.0/23000000000000.0)*_tmp1473;
    const double _tmp1490 = (1.0/1840000000.0)*_tmp1044*m_wrist_3_link;
    const double _tmp1491 = (1.0/23000000000000.0)*_tmp1474;
    const double _tmp1492 = (83427634273.0/11500000000000.0)*_tmp1467;
    const double _tmp1493 = _tmp1476 + 187500*_tmp1478*_tmp32;
    const double _tmp1494 = (1.0/11500000000000.0)*_tmp51;
    const double _tmp1495 = 187500*_tmp1475;
    const double _tmp1496 = (1.0/11500000000000.0)*_tmp11;
    const double _tmp371 = (1.0/23000000000000.0)*_tmp1*_tmp1449 + (1.0/23000000000000.0)*_tmp12*(_tmp1248 + _tmp1448 - _tmp1449*_tmp1450 - _tmp1465 - _tmp1468 + _tmp1470*_tmp1471 - 6874639719585) + _tmp1487 + _tmp1489 + _tmp1490 - _tmp1491 + _tmp1492 - _tmp1493*_tmp1494 + _tmp1496*(_tmp1495 + _tmp50*(_tmp1455 + _tmp51*(_tmp0*_tmp1449 - _tmp1457 + 3240742937500) + _tmp8*(_tmp1053*_tmp27 + _tmp1459))) - _tmp370 - 4991599270617.0/23000000000000.0;
    const double _tmp1497 = _tmp11*_tmp8;
    const double _tmp1498 = _tmp27*_tmp50;
    const double _tmp1263 = _tmp1497 - _tmp1498;
    const double _tmp1265 = _tmp11*_tmp27 + _tmp1479;
    const double _tmp1499 = _tmp0*_tmp1263;
    const double _tmp1500 = _tmp1265*_tmp51;
    const double _tmp1361 = _tmp1499 - _tmp1500;
    const double _tmp391 = nhgen_sin(wrist_2);
    const double _tmp1501 = 3000*_tmp3;
    const double _tmp1066 = _tmp1501 - 2183;
    const double _tmp1364 = _tmp0*_tmp1265 + _tmp1263*_tmp51;
    const double _tmp1502 = _tmp1026*_tmp5;
    const double _tmp1503 = _tmp1361*_tmp1444;
    const double _tmp1076 = _tmp391*(-_tmp1364*_tmp1502 - _tmp1503);
    const double _tmp1504 = _tmp1361*m_wrist_3_link;
    const double _tmp420 = -1893.0/1840000000.0*_tmp1066*_tmp1504 + (83427634273.0/23000000000000.0)*_tmp1076;
    const double _tmp1505 = _tmp1504*_tmp32;
    const double _tmp1506 = (1893.0/400000.0)*_tmp1505;
    const double _tmp421 = _tmp1506 + _tmp420;
    const double _tmp1077 = 784500*m_wrist_3_link + 3050111;
    const double _tmp1507 = _tmp0*_tmp50;
    const double _tmp1508 = _tmp11*_tmp51;
    const double _tmp1269 = _tmp1507 + _tmp1508;
    const double _tmp1082 = 1712563500*m_wrist_3_link + 2763914083;
    const double _tmp1083 = -_tmp1077*_tmp1501 + _tmp1082;
    const double _tmp1509 = 4600*_tmp1077*_tmp32;
    const double _tmp1510 = (1.0/184000000000.0)*_tmp1269;
    const double _tmp441 = _tmp1510*(_tmp1083 + _tmp1509) + _tmp421;
    const double _tmp1085 = 85000*m_wrist_3_link + 870613;
    const double _tmp1087 = 185555000*m_wrist_3_link + 1599131051;
    const double _tmp1511 = 15*_tmp3;
    const double _tmp1512 = 23*_tmp32;
    const double _tmp444 = -_tmp441 + (1.0/18400000000.0)*_tmp50*(200*_tmp1085*(_tmp1511 - _tmp1512) - _tmp1087);
    const double _tmp1088 = _tmp1441 + 1182782365727;
    const double _tmp1089 = _tmp1088*_tmp27 + _tmp1447;
    const double _tmp1093 = -_tmp1088*_tmp8 + 83427634273*_tmp134*_tmp20*_tmp27*_tmp5;
    const double _tmp1094 = _tmp51*(_tmp1089*_tmp11 - _tmp1093*_tmp50);
    const double _tmp1095 = _tmp0*(_tmp1089*_tmp50 + _tmp1093*_tmp11);
    const double _tmp452 = (1.0/23000000000000.0)*_tmp1094 + (1.0/23000000000000.0)*_tmp1095;
    const double _tmp457 = (1.0/23000000000000.0)*_tmp1024 + (1.0/23000000000000.0)*_tmp1472 - _tmp1487 - _tmp1489 - _tmp1490 + _tmp1491 - _tmp1492 + _tmp1493*_tmp1494 + _tmp1496*(_tmp1004 - _tmp1495) - _tmp370 + 4991599270617.0/23000000000000.0;
    const double _tmp1513 = 83427634273*_tmp391;
    const double _tmp1101 = _tmp1513*(_tmp134*_tmp20*_tmp27 - _tmp1502*_tmp8) - 1143791625000*_tmp3 + 37500*m_wrist_3_link*(_tmp1066*_tmp1434 - 7845000*_tmp3 + 5708545) + 345489260375;
    const double _tmp1514 = _tmp1077*_tmp1269 + 189300*_tmp1504;
    const double _tmp1380 = _tmp1445 + _tmp1502*_tmp27;
    const double _tmp1515 = _tmp1085*_tmp50;
    const double _tmp1516 = _tmp1514 + 10*_tmp1515;
    const double _tmp1517 = _tmp8*m_wrist_3_link;
    const double _tmp1518 = 23662500*_tmp1066*_tmp1517 + _tmp1380*_tmp1513;
    const double _tmp1519 = 3750000*_tmp1085*_tmp3;
    const double _tmp458 = (1.0/23000000000000.0)*_tmp11*(-_tmp0*_tmp1518 + _tmp1101*_tmp51) - 1.0/40000000.0*_tmp1516*_tmp32 + (1.0/23000000000000.0)*_tmp50*(_tmp0*_tmp1101 + _tmp1518*_tmp51 - _tmp1519 + 231943750000*m_wrist_3_link + 1998913813750);
    const double _tmp459 = -_tmp1506 + _tmp420;
    const double _tmp460 = _tmp1510*(_tmp1083 - _tmp1509) + _tmp459;
    const double _tmp1520 = _tmp50*_tmp968;
    const double _tmp1107 = 631*_tmp1497 - _tmp1520;
    const double _tmp1273 = _tmp11*_tmp968 + 631*_tmp1479;
    const double _tmp1109 = m_wrist_3_link*(_tmp0*_tmp1107 - _tmp1273*_tmp51);
    const double _tmp1521 = (83427634273.0/5000000000000.0)*_tmp1076;
    const double _tmp515 = (6549.0/400000000.0)*_tmp1109 + (2763914083.0/40000000000.0)*_tmp1507 + (2763914083.0/40000000000.0)*_tmp1508 + _tmp1521;
    const double _tmp516 = (1.0/4000000000.0)*_tmp1087*_tmp50 + _tmp515;
    const double _tmp517 = (4132419.0/400000000.0)*_tmp1504 + _tmp1521;
    const double _tmp523 = (1.0/5000000000000.0)*_tmp1094 + (1.0/5000000000000.0)*_tmp1095;
    const double _tmp1522 = (83427634273.0/5000000000000.0)*_tmp6;
    const double _tmp1523 = _tmp1026*_tmp1522;
    const double _tmp528 = -_tmp1523 + (83427634273.0/5000000000000.0)*_tmp21;
    const double _tmp1524 = _tmp27*m_wrist_3_link;
    const double _tmp529 = (2970117.0/40000000.0)*_tmp1524 + _tmp528;
    const double _tmp530 = _tmp529 - 32563737.0/200000000.0*m_wrist_3_link - 822909156993.0/1000000000000.0;
    const double _tmp531 = (32181.0/800000.0)*m_wrist_3_link*(_tmp0*_tmp27 + _tmp1436);
    const double _tmp532 = (17.0/80000000.0)*_tmp0*_tmp1077 - _tmp530 - _tmp531;
    const double _tmp1114 = 2615*_tmp27 - 631;
    const double _tmp1526 = _tmp1114*m_wrist_3_link;
    const double _tmp533 = (5679.0/400000000.0)*_tmp1526 + _tmp528 - 128083755531.0/500000000000.0;
    const double _tmp534 = -_tmp531 - _tmp533;
    const double _tmp537 = (wrist_2_dot*wrist_2_dot);
    const double _tmp1527 = _tmp1030*_tmp3;
    const double _tmp541 = -_tmp1483*_tmp32 - 2*_tmp1527 + 300000*m_wrist_3_link + 4241800;
    const double _tmp544 = (right_wheel_dot*right_wheel_dot);
    const double _tmp1118 = _tmp1446 + _tmp21*_tmp27;
    const double _tmp1119 = _tmp1466 - _tmp21*_tmp8;
    const double _tmp553 = 83427634273*_tmp0*(_tmp11*_tmp1119 + _tmp1118*_tmp50) + 83427634273*_tmp51*(_tmp11*_tmp1118 - _tmp1119*_tmp50);
    const double _tmp554 = -1127365727*_tmp1499 + 1127365727*_tmp1500 + _tmp553;
    const double _tmp1120 = _tmp1441 - 84555000000;
    const double _tmp1528 = _tmp1364*_tmp5;
    const double _tmp1529 = 83427634273*_tmp1503;
    const double _tmp571 = -_tmp1120*_tmp1528 - _tmp1529;
    const double _tmp1122 = _tmp1441 + 549677365727;
    const double _tmp1530 = _tmp1026*_tmp1442;
    const double _tmp579 = _tmp1364*(_tmp1122 - _tmp1530);
    const double _tmp599 = -_tmp1483*_tmp1511 + 30*_tmp1484;
    const double _tmp1531 = 46*_tmp1527;
    const double _tmp600 = _tmp1483*_tmp1512 + _tmp1531 + _tmp599;
    const double _tmp604 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp1532 = _tmp1364*m_wrist_3_link;
    const double _tmp1533 = _tmp1364*_tmp1444;
    const double _tmp1534 = _tmp1361*_tmp1502 - _tmp1533;
    const double _tmp638 = _tmp1513*_tmp1534 + 23662500*_tmp1532*(-_tmp1066 + 4600*_tmp32);
    const double _tmp640 = (wrist_1_dot*wrist_1_dot);
    const double _tmp1535 = _tmp0*_tmp11;
    const double _tmp1128 = _tmp1077*(-_tmp1535 + _tmp50*_tmp51);
    const double _tmp1279 = -125*_tmp1481 + 125*_tmp1535;
    const double _tmp656 = -_tmp1083*_tmp1279 + 575000*_tmp1128*_tmp32 + _tmp638;
    const double _tmp658 = (elbow_dot*elbow_dot);
    const double _tmp664 = -51655237500*_tmp1532 - 83427634273*_tmp1534*_tmp391;
    const double _tmp665 = _tmp1082*_tmp1279 + _tmp664;
    const double _tmp666 = 1250*_tmp1087*_tmp11 + _tmp665;
    const double _tmp667 = -_tmp11*_tmp1519 + _tmp666;
    const double _tmp668 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp1536 = 2*_tmp12;
    const double _tmp1400 = _tmp1536 - 1;
    const double _tmp1537 = _tmp11*_tmp50;
    const double _tmp1281 = _tmp1246*_tmp1537 + _tmp1400*_tmp27*_tmp8;
    const double _tmp1538 = _tmp1246*_tmp1400;
    const double _tmp1539 = _tmp1497*_tmp1498;
    const double _tmp1540 = -_tmp1538 + 4*_tmp1539;
    const double _tmp1541 = _tmp1281*_tmp1451;
    const double _tmp1542 = _tmp0*_tmp51;
    const double _tmp1144 = _tmp1540*_tmp1542 - _tmp1541;
    const double _tmp1543 = _tmp12*_tmp1246;
    const double _tmp1544 = 2*_tmp1281*_tmp1542;
    const double _tmp1545 = 2*_tmp1539;
    const double _tmp1149 = -_tmp1*_tmp1540 - _tmp1543 - _tmp1544 + _tmp1545 + _tmp9;
    const double _tmp1150 = _tmp1149 - 1;
    const double _tmp695 = _tmp1144*_tmp1444 + _tmp5*(_tmp1*_tmp1540 + _tmp1150*_tmp21 + _tmp1543 + _tmp1544 - _tmp1545 - _tmp9 + 1);
    const double _tmp714 = _tmp1444*(_tmp1149 + _tmp1150*_tmp6) + _tmp5*(_tmp1144 + 2*_tmp21*(-_tmp1540*_tmp1542 + _tmp1541));
    const double _tmp1546 = 70987500*_tmp1526;
    const double _tmp1151 = -_tmp1301 - _tmp1448 + _tmp1546;
    const double _tmp1152 = _tmp1301 - _tmp1546;
    const double _tmp1547 = 333710537092*_tmp1452*_tmp1537;
    const double _tmp1154 = -_tmp1443 + _tmp1547;
    const double _tmp1548 = -_tmp1443*_tmp1536;
    const double _tmp1411 = _tmp1154 - _tmp1548;
    const double _tmp1286 = _tmp1400*_tmp1453 - _tmp1443*_tmp1537;
    const double _tmp1551 = _tmp1286*_tmp1471*_tmp51;
    const double _tmp833 = _tmp0*(201131250000*_tmp11*_tmp1498*m_wrist_3_link + _tmp51*(_tmp1151*_tmp1536 + _tmp1152 + _tmp1154*_tmp1439 - _tmp1547)) + 201131250000*_tmp12*_tmp1524*_tmp51 - _tmp1451*_tmp1453*_tmp1538 + _tmp1537*(_tmp1151*_tmp1450 + _tmp1152 + _tmp1448) + _tmp8*(_tmp1458*(1569*_tmp1 - _tmp12*_tmp984 + 2*_tmp1508*_tmp50*(1569*_tmp0 + 850) - 1569) + _tmp27*(_tmp1411*_tmp1450 + _tmp1443 - _tmp1547 + _tmp1548 + _tmp1551));
    const double _tmp834 = -70987500000*_tmp1505 + _tmp833;
    const double _tmp1552 = 108847500000*_tmp1504*_tmp3;
    const double _tmp841 = -_tmp1552 + _tmp834;
    const double _tmp1160 = 1650065*_tmp27 - 3618193;
    const double _tmp1553 = 225000*_tmp1160*m_wrist_3_link - _tmp1307;
    const double _tmp850 = -_tmp1400*_tmp1451*_tmp1453 + _tmp1439*(_tmp1053*_tmp1537 - _tmp1411*_tmp1542 + _tmp1453*(_tmp1400*_tmp1450 - _tmp1536 + 1)) + _tmp1537*(-_tmp1248 - _tmp1450*_tmp1553 + 371264625000*_tmp1524) + _tmp1542*(-_tmp1536*_tmp1553 + _tmp1547 + _tmp1553) + _tmp8*(_tmp1461*(_tmp1400*_tmp1451 - 4*_tmp1507*_tmp1508) + _tmp27*(-_tmp1411*_tmp1451 - _tmp1551));
    const double _tmp1554 = 3240742937500*_tmp51;
    const double _tmp1555 = 5*_tmp1537;
    const double _tmp851 = _tmp12*_tmp1554 + _tmp1555*(648148587500*_tmp0 - 346152156993) + _tmp850 + 75000*m_wrist_3_link*(4250*_tmp12*_tmp1260 + _tmp1537*(-4250*_tmp1435 - 2681750*_tmp1436 - 10854579));
    const double _tmp853 = _tmp1477*(300*_tmp1109 + _tmp1437*_tmp50 + 3050111*_tmp1508);
    const double _tmp854 = _tmp851 + _tmp853;
    const double _tmp1556 = 575000*_tmp3;
    const double _tmp862 = _tmp1514*_tmp1556 + _tmp854;
    const double _tmp871 = _tmp1400*_tmp1554 + _tmp1464*(12750*_tmp0*(-2*_tmp11*_tmp1520 + 631*_tmp1400*_tmp8) + 3561263*_tmp1537 + 12750*_tmp51*(-1262*_tmp1497*_tmp50 - _tmp1536*_tmp968 + 631*_tmp27 - 2615)) + _tmp1555*(1296297175000*_tmp0 + 1374927943917) + _tmp850;
    const double _tmp872 = 3750000*_tmp1515*_tmp32 + _tmp853 + _tmp871;
    const double _tmp873 = _tmp1516*_tmp1556 + _tmp872;
    const double _tmp877 = (left_wheel_dot*left_wheel_dot);
    const double _tmp881 = -_tmp1483*_tmp1512 - _tmp1531 + _tmp599;
    const double _tmp1421 = _tmp1511 + _tmp1512;
    const double _tmp884 = 4732500000*_tmp1421*_tmp1532 + _tmp664;
    const double _tmp1557 = _tmp1128 + 189300*_tmp1532;
    const double _tmp886 = 25000*_tmp1421*_tmp1557;
    const double _tmp887 = _tmp665 + _tmp886;
    const double _tmp888 = _tmp1552 + _tmp834;
    const double _tmp890 = -_tmp1514*_tmp1556;
    const double _tmp891 = _tmp854 + _tmp890;
    const double _tmp893 = -5750000*_tmp1515*_tmp3 + _tmp872 + _tmp890;
    const double _tmp924 = 189300*_tmp0*_tmp1517 - _tmp1322*_tmp51;
    const double _tmp931 = -1700*_tmp27*_tmp51 + _tmp8*(_tmp1440 + 1569);
    const double _tmp1170 = 83427634273*_tmp1466 - 633105000000*_tmp8;
    const double _tmp1171 = _tmp1447 + 633105000000*_tmp27;
    const double _tmp937 = _tmp0*(-_tmp11*_tmp1171 + _tmp1170*_tmp50) - _tmp1364*_tmp1530 + _tmp51*(_tmp11*_tmp1170 + _tmp1171*_tmp50);
    const double _tmp944 = 84555000000*_tmp1499 - 84555000000*_tmp1500 + _tmp553;
    const double _tmp1172 = _tmp6 - 1;
    const double _tmp1174 = 5*right_wheel_dot + 23*shoulder_pan_dot;
    const double _tmp1175 = _tmp1174 - 5*left_wheel_dot;
    const double _tmp1290 = elbow_dot + shoulder_lift_dot;
    const double _tmp1423 = _tmp1290 + wrist_1_dot;
    const double _tmp1558 = _tmp1175*wrist_2_dot;
    const double _tmp1559 = (1.0/57500000000000.0)*_tmp937;
    const double _tmp1560 = _tmp1423*wrist_3_dot;
    const double _tmp1561 = (83427634273.0/5000000000000.0)*_tmp1444;
    const double _tmp1562 = _tmp1175*_tmp944;
    const double _tmp1563 = 23*wrist_2_dot;
    const double _tmp1564 = (1.0/57500000000000.0)*_tmp391;
    const double _tmp953 = _tmp1558*_tmp1559 + _tmp1561*(-2*_tmp1172*_tmp1560 + _tmp5*_tmp537) + _tmp1564*(_tmp1562*wrist_3_dot + _tmp1563*(_tmp1120*wrist_3_dot - 83427634273*_tmp1423*_tmp1502));
    const double _tmp1184 = _tmp1441 + 1127365727;
    const double _tmp962 = _tmp1184*_tmp1528 + _tmp1529;
    const double _tmp1199 = _tmp571*wrist_3_dot - _tmp579*wrist_1_dot;
    const double _tmp1565 = 83427634273*_tmp714;
    const double _tmp1566 = _tmp1565*wrist_3_dot;
    const double _tmp1202 = _tmp1566 - _tmp841*wrist_1_dot;
    const double _tmp1567 = 25000*shoulder_pan_dot;
    const double _tmp1208 = _tmp1202 + _tmp1567*_tmp600 + _tmp873*shoulder_lift_dot;
    const double _tmp1220 = _tmp1566 - _tmp888*wrist_1_dot;
    const double _tmp1222 = _tmp1220 + _tmp1567*_tmp881 + _tmp893*shoulder_lift_dot;
    const double _tmp1433 = 1918835588279*_tmp1533*_tmp537 + 166855268546*_tmp1558*_tmp695 - 46*_tmp1560*_tmp554;
    const double _tmp1568 = _tmp579*wrist_2_dot;
    const double _tmp1569 = 23*_tmp1568;
    const double _tmp1227 = _tmp1569 + 23*_tmp664*wrist_1_dot;
    const double _tmp1570 = 2*elbow_dot;
    const double _tmp1232 = _tmp1570*shoulder_lift_dot + _tmp658;
    const double _tmp1571 = 2*wrist_1_dot;
    const double _tmp1235 = _tmp1290*_tmp1571 + _tmp640;
    const double _tmp1238 = left_wheel_dot - right_wheel_dot;
    const double _tmp1572 = (1.0/11500000000000.0)*shoulder_pan_dot;
    const double _tmp1239 = -_tmp1238*_tmp1572 + (1.0/5000000000000.0)*_tmp604;
    const double _tmp1242 = _tmp1570*(shoulder_lift_dot + wrist_1_dot) + _tmp1571*shoulder_lift_dot + _tmp640 + _tmp658 + _tmp668;
    const double _tmp1243 = -10*_tmp1174*left_wheel_dot + 25*_tmp544 + 529*_tmp604 + 25*_tmp877 + 230*right_wheel_dot*shoulder_pan_dot;
    const double _tmp1576 = _tmp1364*_tmp391;
    const double _tmp1577 = (3725320249.0/1000000000000.0)*_tmp1576;
    const double _tmp1579 = -85682365727.0/5000000000000.0*_tmp1576;
    const double _tmp1580 = _tmp1561*_tmp391;
    const double _tmp1581 = (85682365727.0/5000000000000.0)*_tmp5;
    const double _tmp1583 = (83427634273.0/5000000000000.0)*_tmp21;
    const double _tmp1584 = (1.0/423200000.0)*_tmp541;
    const double _tmp1585 = (1.0/920000000.0)*_tmp604;
    const double _tmp1586 = _tmp638*wrist_1_dot;
    const double _tmp1587 = (1.0/52900000000000.0)*right_wheel_dot;
    const double _tmp1588 = 23*shoulder_lift_dot;
    const double _tmp1589 = _tmp1433*_tmp391;
    const double _tmp1590 = (1.0/11500000000000.0)*_tmp1199*wrist_2_dot + (1.0/529000000000000.0)*_tmp1589;
    const double _tmp1591 = _tmp884*wrist_1_dot;
    const double _tmp1592 = (1.0/57500000000000.0)*wrist_3_dot;
    const double _tmp1593 = (1.0/2000000.0)*g;
    const double _tmp1594 = (17.0/80000000.0)*_tmp924;
    const double _tmp1595 = (1.0/105800000000000.0)*_tmp544;
    const double _tmp1596 = (1.0/105800000000000.0)*_tmp877;
    const double _tmp1597 = (1893.0/80000000.0)*m_wrist_3_link;
    const double _tmp1598 = _tmp1587*left_wheel_dot;
    const double _tmp1599 = _tmp1175*_tmp962;
    /* Outputs */
    double _blk_Mr[64] = {0.0};
    _blk_Mr[0] = _tmp225 + _tmp234 + (100052963.0/8464000000.0)*m_wrist_3_link + 243581279372853.0/1058000000000000.0;
    _blk_Mr[1] = _tmp235;
    _blk_Mr[2] = _tmp371;
    _blk_Mr[3] = _tmp444;
    _blk_Mr[4] = -_tmp441;
    _blk_Mr[5] = -_tmp421;
    _blk_Mr[6] = -_tmp452;
    _blk_Mr[7] = _tmp1577;
    _blk_Mr[8] = _tmp235;
    _blk_Mr[9] = _tmp1029 - _tmp234 + (1.0/8464000000.0)*m_wrist_3_link*(-11358000*_tmp1480 - _tmp1486 - 13098000*_tmp3 + 100052963) + 243581279372853.0/1058000000000000.0;
    _blk_Mr[10] = _tmp457;
    _blk_Mr[11] = _tmp458;
    _blk_Mr[12] = _tmp460;
    _blk_Mr[13] = _tmp459;
    _blk_Mr[14] = _tmp452;
    _blk_Mr[15] = -_tmp1577;
    _blk_Mr[16] = _tmp371;
    _blk_Mr[17] = _tmp457;
    _blk_Mr[18] = (1.0/2500000000000.0)*_tmp0*_tmp1469 + (1.0/2500000000000.0)*_tmp1004*_tmp11 + (1.0/5000000000000.0)*_tmp1024 + (1.0/5000000000000.0)*_tmp1472 + (1.0/5000000000000.0)*_tmp1474 - _tmp1523 - 1.0/2500000000000.0*_tmp27*(_tmp1447 + _tmp1461) + (69892963.0/400000000.0)*m_wrist_3_link + 4991599270617.0/5000000000000.0;
    _blk_Mr[19] = _tmp516;
    _blk_Mr[20] = _tmp515;
    _blk_Mr[21] = _tmp517;
    _blk_Mr[22] = _tmp523;
    _blk_Mr[23] = _tmp1579;
    _blk_Mr[24] = _tmp444;
    _blk_Mr[25] = _tmp458;
    _blk_Mr[26] = _tmp516;
    _blk_Mr[27] = (51851887.0/40000000.0)*_tmp0 - _tmp529 + (1.0/200000000.0)*m_wrist_3_link*(-25500*_tmp1435 - _tmp1462 + 68688737) + 2559096657903.0/1000000000000.0;
    _blk_Mr[28] = _tmp532;
    _blk_Mr[29] = _tmp534;
    _blk_Mr[30] = _tmp1580;
    _blk_Mr[31] = _tmp1581;
    _blk_Mr[32] = -_tmp441;
    _blk_Mr[33] = _tmp460;
    _blk_Mr[34] = _tmp515;
    _blk_Mr[35] = _tmp532;
    _blk_Mr[36] = -_tmp530;
    _blk_Mr[37] = -_tmp533;
    _blk_Mr[38] = _tmp1580;
    _blk_Mr[39] = _tmp1581;
    _blk_Mr[40] = -_tmp421;
    _blk_Mr[41] = _tmp459;
    _blk_Mr[42] = _tmp517;
    _blk_Mr[43] = _tmp534;
    _blk_Mr[44] = -_tmp533;
    _blk_Mr[45] = _tmp1172*_tmp1583 - _tmp1522 + (3583449.0/400000000.0)*m_wrist_3_link + 128083755531.0/500000000000.0;
    _blk_Mr[46] = _tmp1580;
    _blk_Mr[47] = _tmp1581;
    _blk_Mr[48] = -_tmp452;
    _blk_Mr[49] = _tmp452;
    _blk_Mr[50] = _tmp523;
    _blk_Mr[51] = _tmp1580;
    _blk_Mr[52] = _tmp1580;
    _blk_Mr[53] = _tmp1580;
    _blk_Mr[54] = _tmp1583 + 1182782365727.0/5000000000000.0;
    _blk_Mr[56] = _tmp1577;
    _blk_Mr[57] = -_tmp1577;
    _blk_Mr[58] = _tmp1579;
    _blk_Mr[59] = _tmp1581;
    _blk_Mr[60] = _tmp1581;
    _blk_Mr[61] = _tmp1581;
    _blk_Mr[63] = 85682365727.0/5000000000000.0;
    double _blk_Vr[8] = {0.0};
    _blk_Vr[0] = _tmp1202*_tmp1572 + _tmp1208*_tmp1587 - _tmp1584*_tmp544 + _tmp1585*_tmp600 + _tmp1590 + (1.0/23000000000000.0)*_tmp638*_tmp640 + (1.0/23000000000000.0)*_tmp656*_tmp658 + (1.0/23000000000000.0)*_tmp668*(575000*_tmp1483*_tmp32 - 375000*_tmp1557*_tmp3 - _tmp667) + (1.0/264500000000000.0)*elbow_dot*(_tmp1175*_tmp862 - _tmp1569 + 23*_tmp1586 + _tmp1588*_tmp656) + (1.0/52900000000000.0)*left_wheel_dot*(-_tmp1208 + 125000*_tmp541*right_wheel_dot) + (1.0/11500000000000.0)*shoulder_lift_dot*(-_tmp1568 + _tmp1586 + _tmp873*shoulder_pan_dot);
    _blk_Vr[1] = -_tmp1220*_tmp1572 - _tmp1222*_tmp1587 - _tmp1584*_tmp877 - _tmp1585*_tmp881 - _tmp1590 + (1.0/23000000000000.0)*_tmp640*_tmp884 + (1.0/23000000000000.0)*_tmp658*_tmp887 + (1.0/23000000000000.0)*_tmp668*(-5750000*_tmp1085*_tmp11*_tmp32 + _tmp667 + _tmp886) + (1.0/264500000000000.0)*elbow_dot*(-_tmp1175*_tmp891 + _tmp1569 + _tmp1588*_tmp887 + 23*_tmp1591) + (1.0/52900000000000.0)*left_wheel_dot*(_tmp1222 + 125000*_tmp541*right_wheel_dot) + (1.0/11500000000000.0)*shoulder_lift_dot*(_tmp1568 + _tmp1591 - _tmp893*shoulder_pan_dot);
    _blk_Vr[2] = -1.0/115000000000000.0*_tmp1589 + _tmp1592*(-_tmp1175*_tmp1565 - _tmp1563*_tmp571) + (1.0/4232000000.0)*_tmp544*_tmp881 + (1.0/4232000000.0)*_tmp600*_tmp877 + (1.0/5000000000000.0)*_tmp640*_tmp664 + (1.0/5000000000000.0)*_tmp658*_tmp665 + (1.0/5000000000000.0)*_tmp666*_tmp668 + (1.0/57500000000000.0)*elbow_dot*(-_tmp1175*_tmp851 + _tmp1227 + _tmp1588*_tmp665) + (3.0/423200000.0)*left_wheel_dot*right_wheel_dot*(_tmp1483*_tmp3 - 2*_tmp1484) + (1.0/57500000000000.0)*shoulder_lift_dot*(-_tmp1175*_tmp871 + _tmp1227) + (1.0/57500000000000.0)*wrist_1_dot*(_tmp1175*_tmp833 + _tmp1569);
    _blk_Vr[3] = -_tmp1232*_tmp1594 - _tmp1235*_tmp1597*_tmp931 + _tmp1239*_tmp871 + _tmp1483*_tmp1593 + _tmp1595*_tmp893 + _tmp1596*_tmp873 - _tmp1598*_tmp872 + _tmp953;
    _blk_Vr[4] = -2970117.0/80000000.0*_tmp1235*_tmp1517 + _tmp1239*_tmp851 + _tmp1593*(-_tmp11*_tmp1437 + _tmp1482 + 300*m_wrist_3_link*(_tmp0*_tmp1273 + _tmp1107*_tmp51)) + _tmp1594*_tmp668 + _tmp1595*_tmp891 + _tmp1596*_tmp862 - _tmp1598*_tmp854 + _tmp953;
    _blk_Vr[5] = -_tmp1595*_tmp888 - _tmp1596*_tmp841 + _tmp1597*(1569*_tmp1232*_tmp8 + 4000*_tmp1364*g + _tmp668*_tmp931) + _tmp1598*_tmp834 + (1.0/115000000000000.0)*_tmp833*(10*_tmp1238*shoulder_pan_dot - 23*_tmp604) + _tmp953;
    _blk_Vr[6] = -_tmp1175*_tmp1423*_tmp1559 + _tmp1592*(-1918835588279*_tmp1444*wrist_2_dot + _tmp1599) + (1.0/2645000000000000.0)*_tmp391*(1058*_tmp1184*_tmp1560 + 44133218530417*_tmp1242*_tmp1502 + 83427634273*_tmp1243*_tmp695);
    _blk_Vr[7] = (83427634273.0/2645000000000000.0)*_tmp1243*_tmp714 + (83427634273.0/5000000000000.0)*_tmp134*_tmp20*(_tmp1172*_tmp1242 + _tmp537) - _tmp1423*_tmp1564*(_tmp1184*_tmp1563 + _tmp1562) - 1.0/57500000000000.0*_tmp1599*wrist_2_dot;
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
    /* Total ops: 1233 */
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
    1, {8, 1}, 8, 1233,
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
    /* Intermediate terms (7) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp7 = nhgen_cos(wrist_1);
    const double _tmp8 = nhgen_sin(wrist_1);
    const double _tmp9 = 631*_tmp8 - 2615;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/500000000.0)*g*(-250*_tmp0*(3050111*_tmp4 + 8706130) - 762527750*_tmp1*_tmp2 + 500*m_wrist_3_link*(50*_tmp0*(1893*_tmp2*_tmp7 + 3*_tmp4*_tmp9 - 8500) + 150*_tmp1*(_tmp2*_tmp9 - 631*_tmp4*_tmp7) + 314159) + 4689878077);
    /* Total ops: 37 */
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
    0, {1, 1}, 1, 37,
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
    /* Intermediate terms (14) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = nhgen_sin(shoulder_lift);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp14 = nhgen_cos(wrist_1);
    const double _tmp15 = 3050111*_tmp2*_tmp3;
    const double _tmp16 = 3050111*_tmp4;
    const double _tmp17 = _tmp14*_tmp4;
    const double _tmp18 = 631*_tmp9 - 2615;
    const double _tmp19 = _tmp3*(631*_tmp17 - _tmp18*_tmp2);
    const double _tmp20 = _tmp14*_tmp2;
    const double _tmp21 = _tmp18*_tmp4;
    const double _tmp22 = (1.0/2000000.0)*g;
    /* Outputs */
    double _blk_out[11] = {0.0};
    _blk_out[6] = _tmp22*(-_tmp0*(_tmp16 + 8706130) + _tmp15 + 100*m_wrist_3_link*(_tmp0*(1893*_tmp20 + 3*_tmp21 - 8500) + 3*_tmp19));
    _blk_out[7] = _tmp22*(-_tmp0*_tmp16 + _tmp15 + 300*m_wrist_3_link*(_tmp0*(631*_tmp20 + _tmp21) + _tmp19));
    _blk_out[8] = (1893.0/20000.0)*g*m_wrist_3_link*(_tmp0*(_tmp20 + _tmp4*_tmp9) + _tmp3*(_tmp17 - _tmp2*_tmp9));
    /* Total ops: 54 */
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
    1, {11, 1}, 11, 54,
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
    /* Intermediate terms (14) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = nhgen_sin(shoulder_lift);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp9 = nhgen_sin(wrist_1);
    const double _tmp14 = nhgen_cos(wrist_1);
    const double _tmp15 = 3050111*_tmp2*_tmp3;
    const double _tmp16 = 3050111*_tmp4;
    const double _tmp17 = _tmp14*_tmp4;
    const double _tmp18 = 631*_tmp9 - 2615;
    const double _tmp19 = _tmp3*(631*_tmp17 - _tmp18*_tmp2);
    const double _tmp20 = _tmp14*_tmp2;
    const double _tmp21 = _tmp18*_tmp4;
    const double _tmp22 = (1.0/2000000.0)*g;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[3] = _tmp22*(-_tmp0*(_tmp16 + 8706130) + _tmp15 + 100*m_wrist_3_link*(_tmp0*(1893*_tmp20 + 3*_tmp21 - 8500) + 3*_tmp19));
    _blk_out[4] = _tmp22*(-_tmp0*_tmp16 + _tmp15 + 300*m_wrist_3_link*(_tmp0*(631*_tmp20 + _tmp21) + _tmp19));
    _blk_out[5] = (1893.0/20000.0)*g*m_wrist_3_link*(_tmp0*(_tmp20 + _tmp4*_tmp9) + _tmp3*(_tmp17 - _tmp2*_tmp9));
    /* Total ops: 54 */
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
    1, {8, 1}, 8, 54,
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
    /* Intermediate terms (25) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = nhgen_sin(shoulder_pan);
    const double _tmp3 = nhgen_sin(yaw);
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp47 = _tmp0*_tmp4;
    const double _tmp7 = -_tmp1*_tmp3 + _tmp47;
    const double _tmp8 = nhgen_cos(shoulder_lift);
    const double _tmp48 = _tmp3*_tmp4;
    const double _tmp10 = _tmp0*_tmp1 + _tmp48;
    const double _tmp12 = nhgen_sin(elbow);
    const double _tmp13 = nhgen_sin(shoulder_lift);
    const double _tmp16 = nhgen_cos(elbow);
    const double _tmp49 = _tmp12*_tmp13;
    const double _tmp37 = -_tmp16*_tmp8 + _tmp49;
    const double _tmp20 = nhgen_sin(wrist_1);
    const double _tmp50 = _tmp12*_tmp8;
    const double _tmp39 = _tmp13*_tmp16 + _tmp50;
    const double _tmp25 = nhgen_cos(wrist_1);
    const double _tmp43 = 3.0/20.0 - 2183.0/20000.0*_tmp1;
    const double _tmp45 = 1569*_tmp16 + 1700;
    const double _tmp46 = (1.0/4000.0)*_tmp45*_tmp8 - 1569.0/4000.0*_tmp49;
    const double _tmp51 = (823.0/10000.0)*nhgen_cos(wrist_2);
    const double _tmp52 = _tmp20*_tmp37;
    const double _tmp53 = nhgen_sin(wrist_2);
    const double _tmp54 = -1893.0/20000.0*_tmp25*_tmp39 + _tmp46 + (1893.0/20000.0)*_tmp52 - 823.0/10000.0*_tmp53*(_tmp20*_tmp39 + _tmp25*_tmp37);
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = _tmp0*_tmp43 - _tmp10*_tmp51 - 2183.0/20000.0*_tmp48 + _tmp54*_tmp7 + x;
    _blk_out[1] = _tmp10*_tmp54 + _tmp3*_tmp43 + (2183.0/20000.0)*_tmp47 + _tmp51*_tmp7 + y;
    _blk_out[2] = -1.0/4000.0*_tmp13*_tmp45 + (1893.0/20000.0)*_tmp20*_tmp39 + (1893.0/20000.0)*_tmp25*_tmp37 - 1569.0/4000.0*_tmp50 - 823.0/10000.0*_tmp53*(_tmp25*_tmp39 - _tmp52) + 314159.0/1000000.0;
    /* Total ops: 91 */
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
    1, {3, 1}, 3, 91,
};

const nhgen_kernel_meta *mobile_ur5_observables_meta(void)
{
    return &observables_meta_;
}

/* ---------------------------------------------------------------------------------------
 * posture_links: posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_posture_links(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double x = _q[0 * _ld];
    const double y = _q[1 * _ld];
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    /* Intermediate terms (55) */
    const double _tmp0 = nhgen_sin(yaw);
    const double _tmp2 = nhgen_cos(yaw);
    const double _tmp4 = (3.0/20.0)*_tmp2 + x;
    const double _tmp5 = (3.0/20.0)*_tmp0 + y;
    const double _tmp6 = nhgen_cos(shoulder_pan);
    const double _tmp8 = nhgen_sin(shoulder_pan);
    const double _tmp77 = _tmp0*_tmp6;
    const double _tmp78 = _tmp2*_tmp8;
    const double _tmp10 = _tmp4 - 2717.0/20000.0*_tmp77 - 2717.0/20000.0*_tmp78;
    const double _tmp79 = _tmp0*_tmp8;
    const double _tmp97 = _tmp2*_tmp6;
    const double _tmp13 = _tmp5 - 2717.0/20000.0*_tmp79 + (2717.0/20000.0)*_tmp97;
    const double _tmp14 = -_tmp79 + _tmp97;
    const double _tmp15 = nhgen_cos(shoulder_lift);
    const double _tmp81 = (17.0/40.0)*_tmp15;
    const double _tmp17 = _tmp14*_tmp81 + _tmp4;
    const double _tmp18 = _tmp17 - 323.0/20000.0*_tmp77 - 323.0/20000.0*_tmp78;
    const double _tmp19 = _tmp77 + _tmp78;
    const double _tmp20 = _tmp19*_tmp81 + _tmp5;
    const double _tmp21 = _tmp20 - 323.0/20000.0*_tmp79 + (323.0/20000.0)*_tmp97;
    const double _tmp22 = nhgen_sin(shoulder_lift);
    const double _tmp24 = (17.0/40.0)*_tmp22 - 314159.0/1000000.0;
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp29 = nhgen_cos(elbow);
    const double _tmp70 = _tmp15*_tmp29 - _tmp22*_tmp26;
    const double _tmp98 = (1569.0/4000.0)*_tmp70;
    const double _tmp100 = _tmp14*_tmp98;
    const double _tmp33 = _tmp100 + _tmp18;
    const double _tmp84 = _tmp19*_tmp98;
    const double _tmp37 = _tmp21 + _tmp84;
    const double _tmp85 = _tmp15*_tmp26;
    const double _tmp86 = (1569.0/4000.0)*_tmp85;
    const double _tmp87 = _tmp22*_tmp29;
    const double _tmp42 = _tmp24 + _tmp86 + (1569.0/4000.0)*_tmp87;
    const double _tmp44 = _tmp100 + _tmp17 - 2183.0/20000.0*_tmp77 - 2183.0/20000.0*_tmp78;
    const double _tmp45 = _tmp20 - 2183.0/20000.0*_tmp79 + _tmp84 + (2183.0/20000.0)*_tmp97;
    const double _tmp47 = nhgen_sin(wrist_1);
    const double _tmp76 = _tmp85 + _tmp87;
    const double _tmp50 = nhgen_cos(wrist_1);
    const double _tmp88 = _tmp47*_tmp70 + _tmp50*_tmp76;
    const double _tmp89 = (1893.0/20000.0)*_tmp88;
    const double _tmp52 = -_tmp14*_tmp89 + _tmp44;
    const double _tmp55 = -_tmp19*_tmp89 + _tmp45;
    const double _tmp90 = _tmp50*_tmp70;
    const double _tmp99 = _tmp47*_tmp76;
    const double _tmp91 = (1893.0/20000.0)*_tmp90 - 1893.0/20000.0*_tmp99;
    const double _tmp58 = -1.0/4000.0*_tmp22*(1569*_tmp29 + 1700) - _tmp86 - _tmp91 + 314159.0/1000000.0;
    const double _tmp92 = (823.0/10000.0)*nhgen_cos(wrist_2);
    const double _tmp93 = (823.0/10000.0)*nhgen_sin(wrist_2);
    const double _tmp94 = _tmp93*(-_tmp90 + _tmp99);
    const double _tmp61 = -_tmp14*_tmp94 - _tmp19*_tmp92 + _tmp52;
    const double _tmp62 = _tmp14*_tmp92 - _tmp19*_tmp94 + _tmp55;
    const double _tmp63 = -_tmp42 - _tmp88*_tmp93 - _tmp91;
    const double _tmp95 = (23.0/100.0)*_tmp0;
    const double _tmp96 = (23.0/100.0)*_tmp2;
    /* Outputs */
    double _blk_out[78] = {0.0};
    _blk_out[0] = x;
    _blk_out[1] = y;
    _blk_out[2] = 1.0/10.0;
    _blk_out[3] = -_tmp95 + x;
    _blk_out[4] = _tmp96 + y;
    _blk_out[5] = 1.0/10.0;
    _blk_out[6] = x;
    _blk_out[7] = y;
    _blk_out[8] = 1.0/10.0;
    _blk_out[9] = _tmp95 + x;
    _blk_out[10] = -_tmp96 + y;
    _blk_out[11] = 1.0/10.0;
    _blk_out[12] = x;
    _blk_out[13] = y;
    _blk_out[14] = 1.0/10.0;
    _blk_out[15] = _tmp4;
    _blk_out[16] = _tmp5;
    _blk_out[17] = 9.0/40.0;
    _blk_out[18] = _tmp4;
    _blk_out[19] = _tmp5;
    _blk_out[20] = 9.0/40.0;
    _blk_out[21] = _tmp4;
    _blk_out[22] = _tmp5;
    _blk_out[23] = 9.0/40.0;
    _blk_out[24] = _tmp4;
    _blk_out[25] = _tmp5;
    _blk_out[26] = 9.0/40.0;
    _blk_out[27] = _tmp4;
    _blk_out[28] = _tmp5;
    _blk_out[29] = 314159.0/1000000.0;
    _blk_out[30] = _tmp4;
    _blk_out[31] = _tmp5;
    _blk_out[32] = 9.0/40.0;
    _blk_out[33] = _tmp4;
    _blk_out[34] = _tmp5;
    _blk_out[35] = 9.0/40.0;
    _blk_out[36] = _tmp4;
    _blk_out[37] = _tmp5;
    _blk_out[38] = 314159.0/1000000.0;
    _blk_out[39] = _tmp10;
    _blk_out[40] = _tmp13;
    _blk_out[41] = 314159.0/1000000.0;
    _blk_out[42] = _tmp10;
    _blk_out[43] = _tmp13;
    _blk_out[44] = 314159.0/1000000.0;
    _blk_out[45] = _tmp18;
    _blk_out[46] = _tmp21;
    _blk_out[47] = -_tmp24;
    _blk_out[48] = _tmp18;
    _blk_out[49] = _tmp21;
    _blk_out[50] = -_tmp24;
    _blk_out[51] = _tmp33;
    _blk_out[52] = _tmp37;
    _blk_out[53] = -_tmp42;
    _blk_out[54] = _tmp33;
    _blk_out[55] = _tmp37;
    _blk_out[56] = -_tmp42;
    _blk_out[57] = _tmp44;
    _blk_out[58] = _tmp45;
    _blk_out[59] = -_tmp42;
    _blk_out[60] = _tmp44;
    _blk_out[61] = _tmp45;
    _blk_out[62] = -_tmp42;
    _blk_out[63] = _tmp52;
    _blk_out[64] = _tmp55;
    _blk_out[65] = _tmp58;
    _blk_out[66] = _tmp52;
    _blk_out[67] = _tmp55;
    _blk_out[68] = _tmp58;
    _blk_out[69] = _tmp61;
    _blk_out[70] = _tmp62;
    _blk_out[71] = _tmp63;
    _blk_out[72] = _tmp52;
    _blk_out[73] = _tmp55;
    _blk_out[74] = _tmp58;
    _blk_out[75] = _tmp61;
    _blk_out[76] = _tmp62;
    _blk_out[77] = _tmp63;
    /* Total ops: 161 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_posture_links(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_posture_links(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_posture_links(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_posture_links(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_posture_links(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_posture_links(q, p, out);
}

void mobile_ur5_posture_links_packed(const double *restrict in, double *restrict out)
{
    one_posture_links(in + 0, in + 11, out);
}

void mobile_ur5_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[78 * NHGEN_LANES];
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
        block_posture_links(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 78; ++j)
                out[(i0 + l) * 78 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta posture_links_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta posture_links_meta_ = {
    "posture_links", "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", 2, posture_links_args_,
    1, {78, 1}, 78, 161,
};

const nhgen_kernel_meta *mobile_ur5_posture_links_meta(void)
{
    return &posture_links_meta_;
}

/* ---------------------------------------------------------------------------------------
 * posture_base: posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_posture_base(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double x = _q[0 * _ld];
    const double y = _q[1 * _ld];
    const double yaw = _q[2 * _ld];
    /* Intermediate terms (49) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = (7.0/20.0)*_tmp0;
    const double _tmp2 = nhgen_sin(yaw);
    const double _tmp3 = (7.0/25.0)*_tmp2;
    const double _tmp4 = _tmp3 + x;
    const double _tmp5 = -_tmp1 + _tmp4;
    const double _tmp7 = (7.0/20.0)*_tmp2;
    const double _tmp8 = (7.0/25.0)*_tmp0;
    const double _tmp9 = -_tmp7 - _tmp8 + y;
    const double _tmp10 = (1.0/5.0)*_tmp0;
    const double _tmp11 = (1.0/5.0)*_tmp2 + y;
    const double _tmp13 = (1.0/10.0)*_tmp0;
    const double _tmp14 = (23.0/100.0)*_tmp2;
    const double _tmp15 = _tmp14 - x;
    const double _tmp16 = -_tmp13 - _tmp15;
    const double _tmp17 = (1.0/10.0)*_tmp2;
    const double _tmp18 = (23.0/100.0)*_tmp0;
    const double _tmp19 = _tmp18 + y;
    const double _tmp20 = -_tmp17 + _tmp19;
    const double _tmp21 = sqrt(3);
    const double _tmp22 = (1.0/20.0)*_tmp0;
    const double _tmp23 = _tmp21*_tmp22;
    const double _tmp24 = -_tmp15 - _tmp23;
    const double _tmp25 = (1.0/20.0)*_tmp2;
    const double _tmp26 = _tmp21*_tmp25;
    const double _tmp27 = _tmp19 - _tmp26;
    const double _tmp28 = -_tmp15 - _tmp22;
    const double _tmp29 = _tmp19 - _tmp25;
    const double _tmp30 = (1.0/20.0)*_tmp21;
    const double _tmp31 = _tmp30 + 1.0/10.0;
    const double _tmp32 = -_tmp14 + x;
    const double _tmp33 = _tmp22 + _tmp32;
    const double _tmp34 = _tmp19 + _tmp25;
    const double _tmp35 = _tmp23 + _tmp32;
    const double _tmp36 = _tmp19 + _tmp26;
    const double _tmp37 = 1.0/10.0 - _tmp30;
    const double _tmp38 = _tmp14 + x;
    const double _tmp39 = -_tmp13 + _tmp38;
    const double _tmp40 = _tmp18 - y;
    const double _tmp41 = -_tmp17 - _tmp40;
    const double _tmp42 = -_tmp23 + _tmp38;
    const double _tmp43 = -_tmp26 - _tmp40;
    const double _tmp44 = -_tmp22 + _tmp38;
    const double _tmp45 = -_tmp25 - _tmp40;
    const double _tmp46 = -_tmp18 + y;
    const double _tmp47 = _tmp22 + _tmp38;
    const double _tmp48 = _tmp25 + _tmp46;
    const double _tmp49 = _tmp23 + _tmp38;
    const double _tmp50 = _tmp26 + _tmp46;
    /* Outputs */
    double _blk_out[93] = {0.0};
    _blk_out[0] = _tmp5;
    _blk_out[1] = _tmp9;
    _blk_out[2] = 1.0/10.0;
    _blk_out[3] = _tmp10 + _tmp4;
    _blk_out[4] = _tmp11 - _tmp8;
    _blk_out[5] = 1.0/10.0;
    _blk_out[6] = _tmp10 - _tmp3 + x;
    _blk_out[7] = _tmp11 + _tmp8;
    _blk_out[8] = 1.0/10.0;
    _blk_out[9] = -_tmp1 - _tmp3 + x;
    _blk_out[10] = -_tmp7 + _tmp8 + y;
    _blk_out[11] = 1.0/10.0;
    _blk_out[12] = _tmp5;
    _blk_out[13] = _tmp9;
    _blk_out[14] = 1.0/10.0;
    _blk_out[15] = _tmp16;
    _blk_out[16] = _tmp20;
    _blk_out[17] = 1.0/10.0;
    _blk_out[18] = _tmp24;
    _blk_out[19] = _tmp27;
    _blk_out[20] = 3.0/20.0;
    _blk_out[21] = _tmp28;
    _blk_out[22] = _tmp29;
    _blk_out[23] = _tmp31;
    _blk_out[24] = _tmp32;
    _blk_out[25] = _tmp19;
    _blk_out[26] = 1.0/5.0;
    _blk_out[27] = _tmp33;
    _blk_out[28] = _tmp34;
    _blk_out[29] = _tmp31;
    _blk_out[30] = _tmp35;
    _blk_out[31] = _tmp36;
    _blk_out[32] = 3.0/20.0;
    _blk_out[33] = _tmp13 + _tmp32;
    _blk_out[34] = _tmp17 + _tmp19;
    _blk_out[35] = 1.0/10.0;
    _blk_out[36] = _tmp35;
    _blk_out[37] = _tmp36;
    _blk_out[38] = 1.0/20.0;
    _blk_out[39] = _tmp33;
    _blk_out[40] = _tmp34;
    _blk_out[41] = _tmp37;
    _blk_out[42] = _tmp32;
    _blk_out[43] = _tmp19;
    _blk_out[45] = _tmp28;
    _blk_out[46] = _tmp29;
    _blk_out[47] = _tmp37;
    _blk_out[48] = _tmp24;
    _blk_out[49] = _tmp27;
    _blk_out[50] = 1.0/20.0;
    _blk_out[51] = _tmp16;
    _blk_out[52] = _tmp20;
    _blk_out[53] = 1.0/10.0;
    _blk_out[54] = _tmp39;
    _blk_out[55] = _tmp41;
    _blk_out[56] = 1.0/10.0;
    _blk_out[57] = _tmp42;
    _blk_out[58] = _tmp43;
    _blk_out[59] = 3.0/20.0;
    _blk_out[60] = _tmp44;
    _blk_out[61] = _tmp45;
    _blk_out[62] = _tmp31;
    _blk_out[63] = _tmp38;
    _blk_out[64] = _tmp46;
    _blk_out[65] = 1.0/5.0;
    _blk_out[66] = _tmp47;
    _blk_out[67] = _tmp48;
    _blk_out[68] = _tmp31;
    _blk_out[69] = _tmp49;
    _blk_out[70] = _tmp50;
    _blk_out[71] = 3.0/20.0;
    _blk_out[72] = _tmp13 + _tmp38;
    _blk_out[73] = _tmp17 + _tmp46;
    _blk_out[74] = 1.0/10.0;
    _blk_out[75] = _tmp49;
    _blk_out[76] = _tmp50;
    _blk_out[77] = 1.0/20.0;
    _blk_out[78] = _tmp47;
    _blk_out[79] = _tmp48;
    _blk_out[80] = _tmp37;
    _blk_out[81] = _tmp38;
    _blk_out[82] = _tmp46;
    _blk_out[84] = _tmp44;
    _blk_out[85] = _tmp45;
    _blk_out[86] = _tmp37;
    _blk_out[87] = _tmp42;
    _blk_out[88] = _tmp43;
    _blk_out[89] = 1.0/20.0;
    _blk_out[90] = _tmp39;
    _blk_out[91] = _tmp41;
    _blk_out[92] = 1.0/10.0;
    /* Total ops: 100 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_posture_base(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_posture_base(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_posture_base(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_posture_base(q + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_posture_base(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_posture_base(q, p, out);
}

void mobile_ur5_posture_base_packed(const double *restrict in, double *restrict out)
{
    one_posture_base(in + 0, in + 11, out);
}

void mobile_ur5_posture_base_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[93 * NHGEN_LANES];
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
        block_posture_base(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 93; ++j)
                out[(i0 + l) * 93 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta posture_base_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta posture_base_meta_ = {
    "posture_base", "posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)", 2, posture_base_args_,
    1, {93, 1}, 93, 100,
};

const nhgen_kernel_meta *mobile_ur5_posture_base_meta(void)
{
    return &posture_base_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_output: task: the base point (link arm_mount), the tool point (link tool0) (declared by link names, derive/mechanics/task.py): outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double x = _q[0 * _ld];
    const double y = _q[1 * _ld];
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    /* Intermediate terms (56) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = (3.0/20.0)*_tmp0 + x;
    const double _tmp2 = nhgen_sin(yaw);
    const double _tmp3 = (3.0/20.0)*_tmp2 + y;
    const double _tmp4 = nhgen_cos(shoulder_pan);
    const double _tmp7 = nhgen_sin(shoulder_pan);
    const double _tmp10 = nhgen_cos(wrist_1);
    const double _tmp157 = _tmp0*_tmp4;
    const double _tmp158 = _tmp2*_tmp7;
    const double _tmp12 = _tmp157 - _tmp158;
    const double _tmp13 = nhgen_sin(elbow);
    const double _tmp14 = nhgen_sin(shoulder_lift);
    const double _tmp17 = nhgen_cos(elbow);
    const double _tmp18 = nhgen_cos(shoulder_lift);
    const double _tmp159 = _tmp13*_tmp14;
    const double _tmp52 = _tmp159 - _tmp17*_tmp18;
    const double _tmp22 = nhgen_sin(wrist_1);
    const double _tmp160 = _tmp13*_tmp18;
    const double _tmp54 = _tmp14*_tmp17 + _tmp160;
    const double _tmp26 = nhgen_sin(wrist_2);
    const double _tmp161 = _tmp0*_tmp7;
    const double _tmp162 = _tmp2*_tmp4;
    const double _tmp29 = _tmp161 + _tmp162;
    const double _tmp30 = nhgen_cos(wrist_2);
    const double _tmp57 = (1.0/20.0)*left_wheel_dot + (1.0/20.0)*right_wheel_dot;
    const double _tmp58 = left_wheel_dot - right_wheel_dot;
    const double _tmp163 = (3.0/92.0)*_tmp58;
    const double _tmp48 = _tmp0*_tmp57 + _tmp163*_tmp2;
    const double _tmp61 = 1569*_tmp17 + 1700;
    const double _tmp62 = -1569*_tmp159 + _tmp18*_tmp61;
    const double _tmp68 = -5*left_wheel_dot + 5*right_wheel_dot + 23*shoulder_pan_dot;
    const double _tmp164 = 1646*_tmp26;
    const double _tmp72 = _tmp164*(elbow_dot + shoulder_lift_dot + wrist_1_dot);
    const double _tmp165 = 1646*_tmp30;
    const double _tmp74 = -_tmp165*wrist_2_dot + 1893*elbow_dot + 1893*shoulder_lift_dot + 1893*wrist_1_dot;
    const double _tmp115 = _tmp10*_tmp74 + _tmp22*_tmp72;
    const double _tmp77 = _tmp10*_tmp72 + 7845*elbow_dot + 7845*shoulder_lift_dot;
    const double _tmp116 = _tmp22*_tmp74 - _tmp77;
    const double _tmp147 = _tmp115*_tmp13 + _tmp116*_tmp17 - 8500*shoulder_lift_dot;
    const double _tmp153 = _tmp115*_tmp17 - _tmp116*_tmp13;
    const double _tmp166 = -23*_tmp14*_tmp147 + 23*_tmp153*_tmp18 + _tmp165*_tmp68 - 10915*left_wheel_dot + 10915*right_wheel_dot + 50209*shoulder_pan_dot;
    const double _tmp167 = 1893*_tmp10;
    const double _tmp125 = _tmp68*(_tmp164*_tmp22 + _tmp167);
    const double _tmp129 = _tmp10*_tmp164 - 1893*_tmp22;
    const double _tmp156 = _tmp129*_tmp68 - 39225*left_wheel_dot + 39225*right_wheel_dot + 180435*shoulder_pan_dot;
    const double _tmp168 = 37858*_tmp26*wrist_2_dot;
    const double _tmp169 = _tmp125*_tmp17 + _tmp13*_tmp156;
    const double _tmp170 = -_tmp125*_tmp13 + _tmp156*_tmp17 - 42500*left_wheel_dot + 42500*right_wheel_dot + 195500*shoulder_pan_dot;
    const double _tmp99 = _tmp14*_tmp169 + _tmp168 - _tmp170*_tmp18;
    const double _tmp100 = -_tmp166*_tmp4 + _tmp7*_tmp99;
    const double _tmp171 = _tmp10*_tmp52;
    const double _tmp172 = _tmp22*_tmp54;
    const double _tmp137 = -_tmp164*(_tmp171 + _tmp172) - _tmp167*_tmp54 + 1893*_tmp22*_tmp52 + 5*_tmp62;
    const double _tmp173 = (823.0/10000.0)*_tmp30;
    const double _tmp174 = (1.0/460000.0)*_tmp0;
    const double _tmp175 = (1.0/460000.0)*_tmp2;
    /* Outputs */
    double _blk_out[10] = {0.0};
    _blk_out[0] = _tmp1;
    _blk_out[1] = _tmp3;
    _blk_out[2] = _tmp1 + (1.0/20000.0)*_tmp12*_tmp137 - 2183.0/20000.0*_tmp161 - 2183.0/20000.0*_tmp162 - _tmp173*_tmp29;
    _blk_out[3] = _tmp12*_tmp173 + (1.0/20000.0)*_tmp137*_tmp29 + (2183.0/20000.0)*_tmp157 - 2183.0/20000.0*_tmp158 + _tmp3;
    _blk_out[4] = -1.0/4000.0*_tmp14*_tmp61 - 1569.0/4000.0*_tmp160 + (1893.0/20000.0)*_tmp171 + (1893.0/20000.0)*_tmp172 - 823.0/10000.0*_tmp26*(_tmp10*_tmp54 - _tmp22*_tmp52) + 314159.0/1000000.0;
    _blk_out[5] = _tmp48;
    _blk_out[6] = -_tmp0*_tmp163 + _tmp2*_tmp57;
    _blk_out[7] = _tmp100*_tmp174 + _tmp175*(_tmp166*_tmp7 + _tmp4*_tmp99) + _tmp48;
    _blk_out[8] = _tmp174*(-_tmp166*_tmp7 + _tmp4*(-_tmp14*_tmp169 - _tmp168 + _tmp170*_tmp18) - 15000*left_wheel_dot + 15000*right_wheel_dot) + _tmp175*(_tmp100 + 23000*left_wheel_dot + 23000*right_wheel_dot);
    _blk_out[9] = (1.0/20000.0)*_tmp14*_tmp153 + (1.0/20000.0)*_tmp147*_tmp18;
    /* Total ops: 217 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_output(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_output(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_output(q, eta, p, out);
}

void mobile_ur5_task_output_packed(const double *restrict in, double *restrict out)
{
    one_task_output(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[10 * NHGEN_LANES];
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
        block_task_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 10; ++j)
                out[(i0 + l) * 10 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_output_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta task_output_meta_ = {
    "task_output", "task: the base point (link arm_mount), the tool point (link tool0) (declared by link names, derive/mechanics/task.py): outputs and derivatives below r", 3, task_output_args_,
    1, {10, 1}, 10, 217,
};

const nhgen_kernel_meta *mobile_ur5_task_output_meta(void)
{
    return &task_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_decoupling: decoupling matrix Phi (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    (void)_p;
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    /* Intermediate terms (70) */
    const double _tmp0 = nhgen_sin(yaw);
    const double _tmp2 = nhgen_cos(yaw);
    const double _tmp94 = (1.0/20.0)*_tmp0;
    const double _tmp95 = (3.0/92.0)*_tmp2;
    const double _tmp8 = _tmp94 - _tmp95;
    const double _tmp9 = nhgen_cos(shoulder_pan);
    const double _tmp11 = nhgen_sin(shoulder_pan);
    const double _tmp13 = nhgen_cos(wrist_2);
    const double _tmp16 = nhgen_cos(shoulder_lift);
    const double _tmp19 = nhgen_cos(elbow);
    const double _tmp22 = nhgen_sin(elbow);
    const double _tmp23 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(wrist_1);
    const double _tmp31 = nhgen_cos(wrist_1);
    const double _tmp38 = nhgen_sin(wrist_2);
    const double _tmp96 = 1646*_tmp13 + 2183;
    const double _tmp97 = _tmp11*_tmp96;
    const double _tmp98 = 1646*_tmp38;
    const double _tmp99 = _tmp26*_tmp98 + 1893*_tmp31;
    const double _tmp100 = _tmp19*_tmp99;
    const double _tmp101 = 1893*_tmp26;
    const double _tmp102 = _tmp31*_tmp98;
    const double _tmp103 = -_tmp101 + _tmp102 + 7845;
    const double _tmp143 = _tmp100 + _tmp103*_tmp22;
    const double _tmp105 = _tmp22*_tmp99;
    const double _tmp144 = _tmp103*_tmp19 - _tmp105;
    const double _tmp154 = _tmp143*_tmp23;
    const double _tmp155 = _tmp144 + 8500;
    const double _tmp160 = _tmp154 - _tmp155*_tmp16;
    const double _tmp108 = _tmp160*_tmp9 + _tmp97;
    const double _tmp109 = (1.0/92000.0)*_tmp0;
    const double _tmp110 = _tmp9*_tmp96;
    const double _tmp111 = _tmp11*_tmp160 - _tmp110;
    const double _tmp112 = (1.0/92000.0)*_tmp2;
    const double _tmp46 = _tmp109*(_tmp108 - 3000) + _tmp111*_tmp112;
    const double _tmp113 = _tmp0*_tmp11;
    const double _tmp114 = _tmp101 - _tmp102;
    const double _tmp145 = _tmp105 + _tmp114*_tmp19;
    const double _tmp146 = (1.0/20000.0)*_tmp23;
    const double _tmp147 = _tmp100 - _tmp114*_tmp22;
    const double _tmp148 = (1.0/20000.0)*_tmp16;
    const double _tmp116 = _tmp145*_tmp146 - _tmp147*_tmp148;
    const double _tmp120 = _tmp2*_tmp9;
    const double _tmp69 = _tmp113*_tmp116 + (1.0/20000.0)*_tmp120*(-_tmp145*_tmp23 + _tmp147*_tmp16);
    const double _tmp149 = (1569.0/4000.0)*_tmp16;
    const double _tmp150 = (1569.0/4000.0)*_tmp23;
    const double _tmp121 = _tmp149*_tmp22 + _tmp150*_tmp19;
    const double _tmp156 = _tmp113 - _tmp120;
    const double _tmp70 = -_tmp121*_tmp156 + _tmp69;
    const double _tmp74 = _tmp108*_tmp112 + _tmp109*(-_tmp11*_tmp160 + _tmp110);
    const double _tmp124 = _tmp0*_tmp9;
    const double _tmp125 = _tmp143*_tmp148 + _tmp144*_tmp146;
    const double _tmp126 = _tmp11*_tmp2;
    const double _tmp152 = _tmp124 + _tmp126;
    const double _tmp87 = _tmp125*_tmp152;
    const double _tmp92 = _tmp145*_tmp148 + _tmp146*_tmp147;
    const double _tmp93 = -_tmp149*_tmp19 + _tmp150*_tmp22 + _tmp92;
    const double _tmp127 = (3.0/92.0)*_tmp0;
    const double _tmp128 = (1.0/20.0)*_tmp2;
    const double _tmp129 = _tmp94 + _tmp95;
    const double _tmp130 = (1.0/20000.0)*_tmp0;
    const double _tmp131 = (1.0/20000.0)*_tmp2;
    const double _tmp134 = (17.0/40.0)*_tmp23;
    const double _tmp136 = (823.0/10000.0)*_tmp38;
    const double _tmp137 = _tmp19*_tmp26 + _tmp22*_tmp31;
    const double _tmp138 = _tmp137*_tmp23;
    const double _tmp139 = _tmp19*_tmp31 - _tmp22*_tmp26;
    const double _tmp153 = _tmp138 - _tmp139*_tmp16;
    const double _tmp142 = (823.0/10000.0)*_tmp13;
    const double _tmp159 = _tmp142*_tmp153;
    /* Outputs */
    double _blk_out[40] = {0.0};
    _blk_out[0] = _tmp127 + _tmp128;
    _blk_out[1] = -_tmp127 + (1.0/20.0)*_tmp2;
    _blk_out[8] = _tmp8;
    _blk_out[9] = _tmp129;
    _blk_out[16] = _tmp128 - _tmp46;
    _blk_out[17] = _tmp128 + _tmp46;
    _blk_out[18] = _tmp108*_tmp130 + _tmp111*_tmp131;
    _blk_out[19] = _tmp134*_tmp156 - _tmp70;
    _blk_out[20] = -_tmp70;
    _blk_out[21] = -_tmp69;
    _blk_out[22] = _tmp136*_tmp152 + _tmp156*_tmp159;
    _blk_out[24] = _tmp74 + _tmp8;
    _blk_out[25] = _tmp129 - _tmp74;
    _blk_out[26] = _tmp111*_tmp130 + _tmp131*(-_tmp160*_tmp9 - _tmp97);
    _blk_out[27] = -_tmp134*_tmp152 - _tmp87;
    _blk_out[28] = -_tmp87;
    _blk_out[29] = _tmp116*_tmp152;
    _blk_out[30] = _tmp136*_tmp156 - _tmp152*_tmp159;
    _blk_out[35] = -17.0/40.0*_tmp16 + _tmp93;
    _blk_out[36] = _tmp93;
    _blk_out[37] = _tmp92;
    _blk_out[38] = _tmp142*(-_tmp137*_tmp16 - _tmp139*_tmp23);
    /* Total ops: 157 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_decoupling(q, eta, p, out);
}

void mobile_ur5_task_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_decoupling(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[40 * NHGEN_LANES];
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
        block_task_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 40; ++j)
                out[(i0 + l) * 40 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_decoupling_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta task_decoupling_meta_ = {
    "task_decoupling", "decoupling matrix Phi (task)", 3, task_decoupling_args_,
    2, {5, 8}, 40, 157,
};

const nhgen_kernel_meta *mobile_ur5_task_decoupling_meta(void)
{
    return &task_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_drift: drift of y^(r) = drift + Phi u (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double yaw = _q[2 * _ld];
    const double shoulder_pan = _q[5 * _ld];
    const double shoulder_lift = _q[6 * _ld];
    const double elbow = _q[7 * _ld];
    const double wrist_1 = _q[8 * _ld];
    const double wrist_2 = _q[9 * _ld];
    const double left_wheel_dot = _eta[0 * _ld];
    const double right_wheel_dot = _eta[1 * _ld];
    const double shoulder_pan_dot = _eta[2 * _ld];
    const double shoulder_lift_dot = _eta[3 * _ld];
    const double elbow_dot = _eta[4 * _ld];
    const double wrist_1_dot = _eta[5 * _ld];
    const double wrist_2_dot = _eta[6 * _ld];
    /* Intermediate terms (71) */
    const double _tmp0 = nhgen_cos(yaw);
    const double _tmp1 = nhgen_sin(yaw);
    const double _tmp2 = (left_wheel_dot*left_wheel_dot);
    const double _tmp5 = (right_wheel_dot*right_wheel_dot);
    const double _tmp16 = nhgen_sin(shoulder_pan);
    const double _tmp19 = nhgen_cos(shoulder_pan);
    const double _tmp28 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp30 = nhgen_cos(shoulder_lift);
    const double _tmp34 = nhgen_cos(wrist_2);
    const double _tmp40 = nhgen_sin(shoulder_lift);
    const double _tmp46 = nhgen_sin(wrist_2);
    const double _tmp71 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp77 = (wrist_2_dot*wrist_2_dot);
    const double _tmp79 = nhgen_sin(elbow);
    const double _tmp84 = nhgen_cos(elbow);
    const double _tmp119 = (elbow_dot*elbow_dot);
    const double _tmp128 = nhgen_cos(wrist_1);
    const double _tmp133 = nhgen_sin(wrist_1);
    const double _tmp232 = (wrist_1_dot*wrist_1_dot);
    const double _tmp233 = _tmp2 - _tmp5;
    const double _tmp234 = -15.0/2116.0*_tmp2 - 15.0/2116.0*_tmp5 + (15.0/1058.0)*left_wheel_dot*right_wheel_dot;
    const double _tmp291 = 5*right_wheel_dot + 23*shoulder_pan_dot;
    const double _tmp318 = _tmp291 - 5*left_wheel_dot;
    const double _tmp293 = elbow_dot + shoulder_lift_dot;
    const double _tmp294 = _tmp318*(_tmp293 + wrist_1_dot);
    const double _tmp319 = 1646*_tmp34;
    const double _tmp247 = -_tmp319*wrist_2_dot + 1893*elbow_dot + 1893*shoulder_lift_dot + 1893*wrist_1_dot;
    const double _tmp320 = _tmp247*_tmp318;
    const double _tmp321 = 1646*_tmp46;
    const double _tmp322 = _tmp294*_tmp321;
    const double _tmp323 = _tmp128*_tmp320 + _tmp133*_tmp322;
    const double _tmp324 = _tmp128*_tmp322 - _tmp133*_tmp320 + 7845*_tmp293*_tmp318;
    const double _tmp325 = _tmp291*left_wheel_dot;
    const double _tmp326 = right_wheel_dot*shoulder_pan_dot;
    const double _tmp261 = 25*_tmp2 + 529*_tmp28 - 10*_tmp325 + 230*_tmp326 + 25*_tmp5 + 529*_tmp77;
    const double _tmp262 = 54575*_tmp2 + 1154807*_tmp28 - 21830*_tmp325 + 502090*_tmp326 + 54575*_tmp5;
    const double _tmp303 = _tmp261*_tmp319 + _tmp262;
    const double _tmp327 = 46*_tmp30;
    const double _tmp328 = 8500*_tmp318*shoulder_lift_dot;
    const double _tmp329 = 46*_tmp40;
    const double _tmp344 = _tmp323*_tmp84 + _tmp324*_tmp79;
    const double _tmp345 = -_tmp323*_tmp79 + _tmp324*_tmp84 + _tmp328;
    const double _tmp263 = _tmp303 + _tmp327*_tmp344 + _tmp329*_tmp345;
    const double _tmp265 = shoulder_lift_dot + wrist_1_dot;
    const double _tmp330 = _tmp265*elbow_dot;
    const double _tmp331 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp268 = 529*_tmp119 + 529*_tmp232 + _tmp261 + 1058*_tmp330 + 1058*_tmp331 + 529*_tmp71;
    const double _tmp270 = _tmp265 + elbow_dot;
    const double _tmp332 = _tmp270*_tmp34*wrist_2_dot;
    const double _tmp271 = 1001397*_tmp119 + 47325*_tmp2 + 1001397*_tmp232 + 1001397*_tmp28 - 18930*_tmp325 + 435390*_tmp326 + 2002794*_tmp330 + 2002794*_tmp331 - 1741468*_tmp332 + 47325*_tmp5 + 1001397*_tmp71;
    const double _tmp333 = _tmp268*_tmp321;
    const double _tmp307 = _tmp128*_tmp271 + _tmp133*_tmp333;
    const double _tmp334 = elbow_dot*shoulder_lift_dot;
    const double _tmp275 = 4150005*_tmp119 + 196125*_tmp2 + 4150005*_tmp28 - 78450*_tmp325 + 1804350*_tmp326 + 8300010*_tmp334 + 196125*_tmp5 + 4150005*_tmp71;
    const double _tmp310 = _tmp128*_tmp333 - _tmp133*_tmp271 + _tmp275;
    const double _tmp279 = 212500*_tmp2 + 4496500*_tmp28 - 85000*_tmp325 + 1955000*_tmp326 + 212500*_tmp5 + 4496500*_tmp71;
    const double _tmp335 = 75716*_tmp318*_tmp46*wrist_2_dot;
    const double _tmp336 = _tmp307*_tmp84 + _tmp310*_tmp79;
    const double _tmp337 = _tmp279 - _tmp307*_tmp79 + _tmp310*_tmp84;
    const double _tmp346 = -_tmp30*_tmp337 + _tmp335 + _tmp336*_tmp40;
    const double _tmp283 = _tmp16*_tmp263 + _tmp19*_tmp346 - 75000*_tmp2 - 75000*_tmp5 + 150000*left_wheel_dot*right_wheel_dot;
    const double _tmp286 = _tmp119 + _tmp232 + 2*_tmp330 + 2*_tmp331 + _tmp71 + _tmp77;
    const double _tmp288 = 1893*_tmp119 + 1893*_tmp232 + 3786*_tmp330 + 3786*_tmp331 - 3292*_tmp332 + 1893*_tmp71;
    const double _tmp338 = _tmp286*_tmp321;
    const double _tmp290 = 7845*_tmp119 + _tmp128*_tmp338 - _tmp133*_tmp288 + 15690*_tmp334 + 7845*_tmp71;
    const double _tmp317 = _tmp128*_tmp288 + _tmp133*_tmp338;
    const double _tmp339 = (1.0/92.0)*_tmp233;
    const double _tmp340 = (1.0/10580000.0)*_tmp0;
    const double _tmp341 = 115000*_tmp2;
    const double _tmp342 = 115000*_tmp5;
    const double _tmp343 = (1.0/10580000.0)*_tmp1;
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = _tmp0*_tmp234 + _tmp1*_tmp339;
    _blk_out[1] = -_tmp0*_tmp339 + _tmp1*_tmp234;
    _blk_out[2] = _tmp283*_tmp340 + _tmp343*(-_tmp16*_tmp346 + _tmp19*_tmp263 + _tmp341 - _tmp342);
    _blk_out[3] = _tmp283*_tmp343 + _tmp340*(_tmp16*_tmp346 + _tmp19*(-_tmp303 - _tmp327*_tmp344 - _tmp329*_tmp345) - _tmp341 + _tmp342);
    _blk_out[4] = (1.0/20000.0)*_tmp30*(_tmp290*_tmp79 + _tmp317*_tmp84) + (1.0/20000.0)*_tmp40*(_tmp290*_tmp84 - _tmp317*_tmp79 + 8500*_tmp71);
    /* Total ops: 268 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_drift(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_drift(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void mobile_ur5_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_drift(q, eta, p, out);
}

void mobile_ur5_task_drift_packed(const double *restrict in, double *restrict out)
{
    one_task_drift(in + 0, in + 11, in + 19, out);
}

void mobile_ur5_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[11 * NHGEN_LANES];
    double b_eta[8 * NHGEN_LANES];
    double b_p[2 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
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
        block_task_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_drift_args_[] = {
    {"q", 11, "x,y,yaw,left_wheel,right_wheel,shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 8, "left_wheel_dot,right_wheel_dot,shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 2, "m_wrist_3_link,g", "model parameters"},
};

static const nhgen_kernel_meta task_drift_meta_ = {
    "task_drift", "drift of y^(r) = drift + Phi u (task)", 3, task_drift_args_,
    1, {5, 1}, 5, 268,
};

const nhgen_kernel_meta *mobile_ur5_task_drift_meta(void)
{
    return &task_drift_meta_;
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
    &posture_links_meta_,
    &posture_base_meta_,
    &task_output_meta_,
    &task_decoupling_meta_,
    &task_drift_meta_,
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
