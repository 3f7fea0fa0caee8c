// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:f50bf74df959a40a0516d8d1fc307bee2851244a4e20b5244cea007b06749712
// content:  sha256:5f79bc1d9cee6e5c993269c4c00d326304f8069b235a7c6c1d260eab7138c6f9
/* UR5 arm (example-robot-data URDF): C99 kernels.
 *
 * Source: URDF ur5_robot.urdf (robot 'ur5'), imported by derive/urdf.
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
    (void)_p;
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    /* Intermediate terms (65) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp135 = _tmp16 - 1;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp142 = (83427634273.0/5000000000000.0)*_tmp136;
    const double _tmp77 = nhgen_sin(wrist_2);
    const double _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4;
    const double _tmp103 = _tmp102*_tmp26;
    const double _tmp104 = _tmp2*_tmp25;
    const double _tmp137 = _tmp4*_tmp6;
    const double _tmp105 = _tmp104 - _tmp137;
    const double _tmp106 = _tmp15*nhgen_sin(wrist_3);
    const double _tmp107 = (83427634273.0/5000000000000.0)*_tmp77;
    const double _tmp138 = _tmp0*_tmp105;
    const double _tmp139 = _tmp0*_tmp102;
    const double _tmp85 = -7764815301.0/4000000000000.0*_tmp103 + _tmp107*(_tmp106*(_tmp103 + _tmp138) + _tmp9*(-_tmp135*_tmp139 + _tmp26*(-_tmp104 + _tmp105*_tmp16 + _tmp137))) - 7764815301.0/4000000000000.0*_tmp138;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp0*_tmp25 + (61714095293.0/800000000000.0)*_tmp26*_tmp6 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp108 = _tmp106*_tmp9;
    const double _tmp109 = 83427634273*_tmp108;
    const double _tmp110 = 83427634273*_tmp16 + 1182782365727;
    const double _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6;
    const double _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25;
    const double _tmp91 = (1.0/5000000000000.0)*_tmp0*(_tmp111*_tmp4 + _tmp112*_tmp2) + (1.0/5000000000000.0)*_tmp26*(-_tmp111*_tmp2 + _tmp112*_tmp4);
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(_tmp105*_tmp26 - _tmp139);
    const double _tmp113 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp93 = _tmp113 - _tmp142;
    const double _tmp94 = (5580849843.0/400000000000.0)*_tmp2 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp114 = _tmp26*_tmp4;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp0*_tmp2 + (60468099.0/8000000000.0)*_tmp114;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp115 = _tmp108*_tmp4;
    const double _tmp117 = 333710537092*_tmp16 + 4296223275405;
    const double _tmp143 = _tmp117 + 333710537092*_tmp136;
    const double _tmp119 = 2*_tmp5;
    const double _tmp120 = _tmp119 - 1;
    const double _tmp121 = 333710537092*_tmp108;
    const double _tmp122 = 4296223275405*_tmp5;
    const double _tmp123 = _tmp2*(667421074184*_tmp115 + 139521246075);
    const double _tmp140 = _tmp120*_tmp16;
    const double _tmp126 = 166855268546*_tmp10;
    const double _tmp144 = _tmp122 - _tmp123 + 166855268546*_tmp140;
    const double _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144;
    const double _tmp128 = _tmp127 - 3767457879045;
    const double _tmp129 = 2*_tmp1;
    const double _tmp131 = 75585123750*_tmp2;
    const double _tmp133 = _tmp106*_tmp107;
    const double _tmp134 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp141 = _tmp120*_tmp121;
    const double _tmp146 = _tmp143*_tmp2 + 139521246075;
    const double _tmp147 = 1 - _tmp129;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (1.0/10000000000000.0)*_tmp0*_tmp26*(_tmp141 + _tmp146*_tmp4) + (1.0/10000000000000.0)*_tmp1*_tmp128 - _tmp142 + (1.0/20000000000000.0)*_tmp143*_tmp5 - 1.0/10000000000000.0*_tmp2*(333710537092*_tmp115 + 139521246075) + (1.0/10000000000000.0)*_tmp25*_tmp6*(_tmp141*_tmp147 + 2*_tmp26*(_tmp0*_tmp128 + _tmp131 - 6794726918750) + _tmp4*(-151170247500*_tmp0 - 279042492150*_tmp1 + _tmp143*_tmp147*_tmp2 + 139521246075)) + (1.0/10000000000000.0)*_tmp7*(2*_tmp0*(-_tmp131 + _tmp26*(-_tmp141 - _tmp146*_tmp4) + 6794726918750) - 151170247500*_tmp114 + _tmp127 + _tmp129*(_tmp126*(-_tmp119 + _tmp140 + 1) + _tmp144 + 3767457879045) + 13782737505055) + 20623041469853.0/20000000000000.0;
    _blk_out[1] = _tmp87;
    _blk_out[2] = _tmp86;
    _blk_out[3] = _tmp85;
    _blk_out[4] = _tmp91;
    _blk_out[5] = _tmp92;
    _blk_out[6] = _tmp87;
    _blk_out[7] = (17.0/4000000000.0)*_tmp0*(319751855 - 3556947*_tmp2) - 60468099.0/4000000000.0*_tmp114 - _tmp94 + 5247259452629.0/2000000000000.0;
    _blk_out[8] = _tmp97;
    _blk_out[9] = _tmp99;
    _blk_out[10] = _tmp133;
    _blk_out[11] = _tmp134;
    _blk_out[12] = _tmp86;
    _blk_out[13] = _tmp97;
    _blk_out[14] = -_tmp95;
    _blk_out[15] = -_tmp98;
    _blk_out[16] = _tmp133;
    _blk_out[17] = _tmp134;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = -_tmp98;
    _blk_out[21] = -_tmp113 + _tmp142 + 1031403344919.0/4000000000000.0;
    _blk_out[22] = _tmp133;
    _blk_out[23] = _tmp134;
    _blk_out[24] = _tmp91;
    _blk_out[25] = _tmp133;
    _blk_out[26] = _tmp133;
    _blk_out[27] = _tmp133;
    _blk_out[28] = _tmp113 + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp92;
    _blk_out[31] = _tmp134;
    _blk_out[32] = _tmp134;
    _blk_out[33] = _tmp134;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 222 */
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

void ur5_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void ur5_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 6, out);
}

void ur5_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[36 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 36; ++j)
                out[(i0 + l) * 36 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {6, 6}, 36, 222,
};

const nhgen_kernel_meta *ur5_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    const double shoulder_pan_dot = _qd[0 * _ld];
    const double shoulder_lift_dot = _qd[1 * _ld];
    const double elbow_dot = _qd[2 * _ld];
    const double wrist_1_dot = _qd[3 * _ld];
    const double wrist_2_dot = _qd[4 * _ld];
    const double wrist_3_dot = _qd[5 * _ld];
    /* Intermediate terms (129) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp347 = _tmp13*_tmp14;
    const double _tmp348 = _tmp28*_tmp347;
    const double _tmp349 = _tmp2*_tmp348;
    const double _tmp220 = _tmp24*_tmp6 + _tmp349;
    const double _tmp350 = _tmp348*_tmp6;
    const double _tmp222 = -_tmp2*_tmp24 + _tmp350;
    const double _tmp31 = 83427634273*_tmp1*(-_tmp10*_tmp222 + _tmp220*_tmp3) + 83427634273*_tmp7*(_tmp10*_tmp220 + _tmp222*_tmp3);
    const double _tmp351 = _tmp10*_tmp2;
    const double _tmp352 = _tmp3*_tmp6;
    const double _tmp314 = _tmp351 + _tmp352;
    const double _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3;
    const double _tmp353 = _tmp1*_tmp314;
    const double _tmp354 = _tmp315*_tmp7;
    const double _tmp355 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp355*(_tmp31 + 1127365727*_tmp353 + 1127365727*_tmp354);
    const double _tmp54 = (_tmp28*_tmp28);
    const double _tmp231 = _tmp24 - 1;
    const double _tmp356 = _tmp1*_tmp315;
    const double _tmp357 = _tmp314*_tmp7;
    const double _tmp358 = _tmp356 - _tmp357;
    const double _tmp56 = 83427634273*_tmp231*_tmp358*_tmp54;
    const double _tmp359 = 83427634273*_tmp24;
    const double _tmp236 = _tmp359 + 549677365727;
    const double _tmp360 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp57 = _tmp360*(-_tmp236*_tmp358 + _tmp56);
    const double _tmp361 = _tmp353 + _tmp354;
    const double _tmp362 = _tmp231*_tmp28;
    const double _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362;
    const double _tmp364 = 333710537092*_tmp0;
    const double _tmp406 = _tmp363*_tmp364;
    const double _tmp74 = -38824076505*_tmp356 + 38824076505*_tmp357 + _tmp406;
    const double _tmp78 = (wrist_1_dot*wrist_1_dot);
    const double _tmp365 = _tmp1*_tmp6;
    const double _tmp80 = 1542852382325*_tmp2*_tmp7 - 1542852382325*_tmp365 - _tmp74;
    const double _tmp81 = (elbow_dot*elbow_dot);
    const double _tmp82 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp84 = (_tmp7*_tmp7);
    const double _tmp85 = (_tmp2*_tmp2);
    const double _tmp86 = (_tmp3*_tmp3);
    const double _tmp366 = 2*_tmp85;
    const double _tmp245 = _tmp366 - 1;
    const double _tmp367 = 2*_tmp84;
    const double _tmp331 = _tmp367 - 1;
    const double _tmp368 = 2*_tmp86;
    const double _tmp251 = _tmp368 - 1;
    const double _tmp369 = _tmp351*_tmp352;
    const double _tmp256 = _tmp251 + 4*_tmp369;
    const double _tmp335 = _tmp251*_tmp366 - _tmp256;
    const double _tmp370 = _tmp1*_tmp7;
    const double _tmp371 = _tmp335*_tmp370;
    const double _tmp372 = _tmp10*_tmp3;
    const double _tmp373 = _tmp2*_tmp6;
    const double _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373;
    const double _tmp259 = -_tmp331*_tmp374 - _tmp371;
    const double _tmp375 = _tmp335*_tmp84;
    const double _tmp376 = _tmp251*_tmp85;
    const double _tmp377 = 2*_tmp370*_tmp374;
    const double _tmp378 = 2*_tmp369;
    const double _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86;
    const double _tmp264 = _tmp263 - 1;
    const double _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1);
    const double _tmp125 = _tmp28*(2*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54);
    const double _tmp379 = _tmp2*_tmp365*_tmp7;
    const double _tmp407 = _tmp245*_tmp331;
    const double _tmp268 = -4*_tmp379 + _tmp407;
    const double _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373;
    const double _tmp380 = 333710537092*_tmp54;
    const double _tmp381 = 333710537092*_tmp348;
    const double _tmp382 = 8592446550810*_tmp85;
    const double _tmp383 = 8592446550810*_tmp84;
    const double _tmp384 = 1334842148368*_tmp348;
    const double _tmp173 = 333710537092*_tmp24*_tmp259*(_tmp54 + 1) + _tmp268*_tmp381 + _tmp3*(_tmp10*(-_tmp245*_tmp383 + _tmp268*_tmp380 + _tmp346*_tmp384 + 17184893101620*_tmp379 + _tmp382 - 4296223275405) - 139521246075) - _tmp346*_tmp380 + _tmp368*(_tmp370*(_tmp245*_tmp380 + _tmp373*_tmp384 - _tmp382 + 4296223275405) + _tmp373*(_tmp331*_tmp380 - _tmp383 + 4296223275405) - _tmp381*_tmp407);
    const double _tmp385 = _tmp2*_tmp352;
    const double _tmp386 = _tmp3*_tmp85;
    const double _tmp387 = _tmp351*_tmp6;
    const double _tmp174 = 151170247500*_tmp1*(_tmp10*_tmp85 + _tmp385) + _tmp173 + 151170247500*_tmp7*(-_tmp386 + _tmp387);
    const double _tmp388 = 9301416405*_tmp10;
    const double _tmp175 = _tmp174 + 139521246075*_tmp3*(-_tmp245*_tmp84 + _tmp85) + 15*_tmp370*(_tmp245*_tmp388 + 18602832810*_tmp385 + 572829770054*_tmp85 - 286414885027) + 15*_tmp373*(_tmp331*_tmp388 + 572829770054*_tmp84 - 286414885027);
    const double _tmp389 = _tmp245*_tmp3;
    const double _tmp390 = 3100472135*_tmp10;
    const double _tmp391 = 2*_tmp373;
    const double _tmp181 = 90*_tmp370*(_tmp245*_tmp390 + 6200944270*_tmp385 - 167442572402*_tmp85 + 83721286201) + 279042492150*_tmp386 - 279042492150*_tmp387 + 90*_tmp84*(-3100472135*_tmp389 + _tmp391*(_tmp390 - 83721286201));
    const double _tmp182 = -13589453837500*_tmp1*_tmp85 + _tmp174 + _tmp181 + 10*_tmp373*(753491575809 - 1358945383750*_tmp7);
    const double _tmp392 = 3556947*_tmp10;
    const double _tmp281 = _tmp392 - 319751855;
    const double _tmp183 = 42500*_tmp1*(_tmp245*_tmp392 + 7113894*_tmp385 - 639503710*_tmp85 + 319751855) + _tmp173 + _tmp181 - 27565475010110*_tmp373 + 42500*_tmp7*(_tmp281*_tmp391 - 3556947*_tmp389);
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp186 = -_tmp1*_tmp281 + 3556947*_tmp3*_tmp7;
    const double _tmp188 = -1700*_tmp1*_tmp10 + _tmp3*(1700*_tmp7 + 1569);
    const double _tmp283 = 83427634273*_tmp349 + 633105000000*_tmp6;
    const double _tmp284 = -633105000000*_tmp2 + 83427634273*_tmp350;
    const double _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3);
    const double _tmp197 = _tmp31 - 84555000000*_tmp353 - 84555000000*_tmp354;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp286 = elbow_dot + shoulder_lift_dot;
    const double _tmp287 = _tmp286 + wrist_1_dot;
    const double _tmp291 = _tmp359 - 84555000000;
    const double _tmp393 = _tmp197*shoulder_pan_dot;
    const double _tmp394 = 83427634273*_tmp347;
    const double _tmp395 = 2*shoulder_pan_dot;
    const double _tmp396 = 83427634273*wrist_2_dot;
    const double _tmp397 = 83427634273*_tmp362;
    const double _tmp205 = _tmp355*(_tmp0*_tmp393 - _tmp201*_tmp287*_tmp394) + (1.0/5000000000000.0)*wrist_2_dot*(2*_tmp0*(-_tmp287*_tmp397 + _tmp291*wrist_3_dot) + _tmp194*_tmp395 + _tmp348*_tmp396);
    const double _tmp293 = _tmp359 + 1127365727;
    const double _tmp294 = -_tmp361*_tmp394;
    const double _tmp398 = -_tmp28*_tmp358;
    const double _tmp216 = _tmp293*_tmp398 + _tmp294;
    const double _tmp295 = 10000000000000*_tmp57 - _tmp74*wrist_1_dot;
    const double _tmp297 = 7764815301*_tmp10 - 308570476465;
    const double _tmp399 = 2*elbow_dot;
    const double _tmp301 = _tmp399*shoulder_lift_dot + _tmp81;
    const double _tmp400 = 2*wrist_1_dot;
    const double _tmp303 = _tmp286*_tmp400 + _tmp78;
    const double _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82;
    const double _tmp401 = (1.0/5000000000000.0)*_tmp0;
    const double _tmp403 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp404 = (3556947.0/800000000000.0)*_tmp188;
    const double _tmp405 = (5580849843.0/800000000000.0)*_tmp3;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp355*wrist_2_dot*(_tmp291*_tmp398 + _tmp294) + _tmp401*(5000000000000*_tmp287*_tmp33 + _tmp396*(-_tmp112*_tmp395 + _tmp13*_tmp14*_tmp358*wrist_2_dot)) + _tmp57*wrist_1_dot - 1.0/20000000000000.0*_tmp74*_tmp78 + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(5*_tmp2*(-7764815301*_tmp1*_tmp3 - _tmp297*_tmp7 + 1633996835500) - _tmp406 + 5*_tmp6*(_tmp1*_tmp297 - 7764815301*_tmp3*_tmp7)) + (1.0/10000000000000.0)*elbow_dot*(_tmp182*shoulder_pan_dot + _tmp295 + _tmp80*shoulder_lift_dot) + (1.0/10000000000000.0)*shoulder_lift_dot*(_tmp183*shoulder_pan_dot + _tmp295) + (1.0/10000000000000.0)*shoulder_pan_dot*(-333710537092*_tmp125*wrist_3_dot + _tmp175*wrist_1_dot);
    _blk_out[1] = -_tmp183*_tmp403 - 17.0/8000000000.0*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404;
    _blk_out[2] = -_tmp182*_tmp403 + (17.0/8000000000.0)*_tmp186*_tmp82 + _tmp205 - _tmp303*_tmp405;
    _blk_out[3] = -_tmp175*_tmp403 + _tmp205 + _tmp301*_tmp405 + _tmp404*_tmp82;
    _blk_out[4] = -83427634273.0/2500000000000.0*_tmp347*wrist_2_dot*wrist_3_dot + _tmp401*(83427634273*_tmp112*_tmp184 + 2*_tmp287*_tmp293*wrist_3_dot + _tmp307*_tmp397) + (1.0/2500000000000.0)*shoulder_pan_dot*(-_tmp194*_tmp287 + _tmp216*wrist_3_dot);
    _blk_out[5] = -1.0/2500000000000.0*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273.0/5000000000000.0)*_tmp125*_tmp184 + (83427634273.0/5000000000000.0)*_tmp13*_tmp14*(_tmp201*_tmp307 + (wrist_2_dot*wrist_2_dot)) - _tmp216*_tmp360*shoulder_pan_dot;
    /* Total ops: 484 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void ur5_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void ur5_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 6, in + 12, out);
}

void ur5_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_qd[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"qd", 6, "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "generalized velocities"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {6, 1}, 6, 484,
};

const nhgen_kernel_meta *ur5_bias_meta(void)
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
    double _blk_out[36] = {0.0};
    _blk_out[0] = 1;
    _blk_out[7] = 1;
    _blk_out[14] = 1;
    _blk_out[21] = 1;
    _blk_out[28] = 1;
    _blk_out[35] = 1;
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

void ur5_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void ur5_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 6, out);
}

void ur5_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[36 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 36; ++j)
                out[(i0 + l) * 36 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {6, 6}, 36, 0,
};

const nhgen_kernel_meta *ur5_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_p;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = 1;
    _blk_out[7] = 1;
    _blk_out[14] = 1;
    _blk_out[21] = 1;
    _blk_out[28] = 1;
    _blk_out[35] = 1;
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

void ur5_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void ur5_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 6, out);
}

void ur5_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[36 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 36; ++j)
                out[(i0 + l) * 36 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {6, 6}, 36, 0,
};

const nhgen_kernel_meta *ur5_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    /* Intermediate terms (65) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp135 = _tmp16 - 1;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp142 = (83427634273.0/5000000000000.0)*_tmp136;
    const double _tmp77 = nhgen_sin(wrist_2);
    const double _tmp102 = _tmp2*_tmp6 + _tmp25*_tmp4;
    const double _tmp103 = _tmp102*_tmp26;
    const double _tmp104 = _tmp2*_tmp25;
    const double _tmp137 = _tmp4*_tmp6;
    const double _tmp105 = _tmp104 - _tmp137;
    const double _tmp106 = _tmp15*nhgen_sin(wrist_3);
    const double _tmp107 = (83427634273.0/5000000000000.0)*_tmp77;
    const double _tmp138 = _tmp0*_tmp105;
    const double _tmp139 = _tmp0*_tmp102;
    const double _tmp85 = -7764815301.0/4000000000000.0*_tmp103 + _tmp107*(_tmp106*(_tmp103 + _tmp138) + _tmp9*(-_tmp135*_tmp139 + _tmp26*(-_tmp104 + _tmp105*_tmp16 + _tmp137))) - 7764815301.0/4000000000000.0*_tmp138;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp0*_tmp25 + (61714095293.0/800000000000.0)*_tmp26*_tmp6 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp108 = _tmp106*_tmp9;
    const double _tmp109 = 83427634273*_tmp108;
    const double _tmp110 = 83427634273*_tmp16 + 1182782365727;
    const double _tmp111 = _tmp109*_tmp25 - _tmp110*_tmp6;
    const double _tmp112 = _tmp109*_tmp6 + _tmp110*_tmp25;
    const double _tmp91 = (1.0/5000000000000.0)*_tmp0*(_tmp111*_tmp4 + _tmp112*_tmp2) + (1.0/5000000000000.0)*_tmp26*(-_tmp111*_tmp2 + _tmp112*_tmp4);
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(_tmp105*_tmp26 - _tmp139);
    const double _tmp113 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp93 = _tmp113 - _tmp142;
    const double _tmp94 = (5580849843.0/400000000000.0)*_tmp2 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp114 = _tmp26*_tmp4;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp0*_tmp2 + (60468099.0/8000000000.0)*_tmp114;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp115 = _tmp108*_tmp4;
    const double _tmp117 = 333710537092*_tmp16 + 4296223275405;
    const double _tmp143 = _tmp117 + 333710537092*_tmp136;
    const double _tmp119 = 2*_tmp5;
    const double _tmp120 = _tmp119 - 1;
    const double _tmp121 = 333710537092*_tmp108;
    const double _tmp122 = 4296223275405*_tmp5;
    const double _tmp123 = _tmp2*(667421074184*_tmp115 + 139521246075);
    const double _tmp140 = _tmp120*_tmp16;
    const double _tmp126 = 166855268546*_tmp10;
    const double _tmp144 = _tmp122 - _tmp123 + 166855268546*_tmp140;
    const double _tmp127 = _tmp126*(_tmp120 - _tmp140) - _tmp144;
    const double _tmp128 = _tmp127 - 3767457879045;
    const double _tmp129 = 2*_tmp1;
    const double _tmp131 = 75585123750*_tmp2;
    const double _tmp133 = _tmp106*_tmp107;
    const double _tmp134 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp141 = _tmp120*_tmp121;
    const double _tmp146 = _tmp143*_tmp2 + 139521246075;
    const double _tmp147 = 1 - _tmp129;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (1.0/10000000000000.0)*_tmp0*_tmp26*(_tmp141 + _tmp146*_tmp4) + (1.0/10000000000000.0)*_tmp1*_tmp128 - _tmp142 + (1.0/20000000000000.0)*_tmp143*_tmp5 - 1.0/10000000000000.0*_tmp2*(333710537092*_tmp115 + 139521246075) + (1.0/10000000000000.0)*_tmp25*_tmp6*(_tmp141*_tmp147 + 2*_tmp26*(_tmp0*_tmp128 + _tmp131 - 6794726918750) + _tmp4*(-151170247500*_tmp0 - 279042492150*_tmp1 + _tmp143*_tmp147*_tmp2 + 139521246075)) + (1.0/10000000000000.0)*_tmp7*(2*_tmp0*(-_tmp131 + _tmp26*(-_tmp141 - _tmp146*_tmp4) + 6794726918750) - 151170247500*_tmp114 + _tmp127 + _tmp129*(_tmp126*(-_tmp119 + _tmp140 + 1) + _tmp144 + 3767457879045) + 13782737505055) + 20623041469853.0/20000000000000.0;
    _blk_out[1] = _tmp87;
    _blk_out[2] = _tmp86;
    _blk_out[3] = _tmp85;
    _blk_out[4] = _tmp91;
    _blk_out[5] = _tmp92;
    _blk_out[6] = _tmp87;
    _blk_out[7] = (17.0/4000000000.0)*_tmp0*(319751855 - 3556947*_tmp2) - 60468099.0/4000000000.0*_tmp114 - _tmp94 + 5247259452629.0/2000000000000.0;
    _blk_out[8] = _tmp97;
    _blk_out[9] = _tmp99;
    _blk_out[10] = _tmp133;
    _blk_out[11] = _tmp134;
    _blk_out[12] = _tmp86;
    _blk_out[13] = _tmp97;
    _blk_out[14] = -_tmp95;
    _blk_out[15] = -_tmp98;
    _blk_out[16] = _tmp133;
    _blk_out[17] = _tmp134;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = -_tmp98;
    _blk_out[21] = -_tmp113 + _tmp142 + 1031403344919.0/4000000000000.0;
    _blk_out[22] = _tmp133;
    _blk_out[23] = _tmp134;
    _blk_out[24] = _tmp91;
    _blk_out[25] = _tmp133;
    _blk_out[26] = _tmp133;
    _blk_out[27] = _tmp133;
    _blk_out[28] = _tmp113 + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp92;
    _blk_out[31] = _tmp134;
    _blk_out[32] = _tmp134;
    _blk_out[33] = _tmp134;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 222 */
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

void ur5_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void ur5_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 6, out);
}

void ur5_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[36 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 36; ++j)
                out[(i0 + l) * 36 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {6, 6}, 36, 222,
};

const nhgen_kernel_meta *ur5_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    const double shoulder_pan_dot = _eta[0 * _ld];
    const double shoulder_lift_dot = _eta[1 * _ld];
    const double elbow_dot = _eta[2 * _ld];
    const double wrist_1_dot = _eta[3 * _ld];
    const double wrist_2_dot = _eta[4 * _ld];
    const double wrist_3_dot = _eta[5 * _ld];
    /* Intermediate terms (129) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp347 = _tmp13*_tmp14;
    const double _tmp348 = _tmp28*_tmp347;
    const double _tmp349 = _tmp2*_tmp348;
    const double _tmp220 = _tmp24*_tmp6 + _tmp349;
    const double _tmp350 = _tmp348*_tmp6;
    const double _tmp222 = -_tmp2*_tmp24 + _tmp350;
    const double _tmp31 = 83427634273*_tmp1*(-_tmp10*_tmp222 + _tmp220*_tmp3) + 83427634273*_tmp7*(_tmp10*_tmp220 + _tmp222*_tmp3);
    const double _tmp351 = _tmp10*_tmp2;
    const double _tmp352 = _tmp3*_tmp6;
    const double _tmp314 = _tmp351 + _tmp352;
    const double _tmp315 = _tmp10*_tmp6 - _tmp2*_tmp3;
    const double _tmp353 = _tmp1*_tmp314;
    const double _tmp354 = _tmp315*_tmp7;
    const double _tmp355 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp355*(_tmp31 + 1127365727*_tmp353 + 1127365727*_tmp354);
    const double _tmp54 = (_tmp28*_tmp28);
    const double _tmp231 = _tmp24 - 1;
    const double _tmp356 = _tmp1*_tmp315;
    const double _tmp357 = _tmp314*_tmp7;
    const double _tmp358 = _tmp356 - _tmp357;
    const double _tmp56 = 83427634273*_tmp231*_tmp358*_tmp54;
    const double _tmp359 = 83427634273*_tmp24;
    const double _tmp236 = _tmp359 + 549677365727;
    const double _tmp360 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp57 = _tmp360*(-_tmp236*_tmp358 + _tmp56);
    const double _tmp361 = _tmp353 + _tmp354;
    const double _tmp362 = _tmp231*_tmp28;
    const double _tmp363 = _tmp347*_tmp358 - _tmp361*_tmp362;
    const double _tmp364 = 333710537092*_tmp0;
    const double _tmp406 = _tmp363*_tmp364;
    const double _tmp74 = -38824076505*_tmp356 + 38824076505*_tmp357 + _tmp406;
    const double _tmp78 = (wrist_1_dot*wrist_1_dot);
    const double _tmp365 = _tmp1*_tmp6;
    const double _tmp80 = 1542852382325*_tmp2*_tmp7 - 1542852382325*_tmp365 - _tmp74;
    const double _tmp81 = (elbow_dot*elbow_dot);
    const double _tmp82 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp84 = (_tmp7*_tmp7);
    const double _tmp85 = (_tmp2*_tmp2);
    const double _tmp86 = (_tmp3*_tmp3);
    const double _tmp366 = 2*_tmp85;
    const double _tmp245 = _tmp366 - 1;
    const double _tmp367 = 2*_tmp84;
    const double _tmp331 = _tmp367 - 1;
    const double _tmp368 = 2*_tmp86;
    const double _tmp251 = _tmp368 - 1;
    const double _tmp369 = _tmp351*_tmp352;
    const double _tmp256 = _tmp251 + 4*_tmp369;
    const double _tmp335 = _tmp251*_tmp366 - _tmp256;
    const double _tmp370 = _tmp1*_tmp7;
    const double _tmp371 = _tmp335*_tmp370;
    const double _tmp372 = _tmp10*_tmp3;
    const double _tmp373 = _tmp2*_tmp6;
    const double _tmp374 = _tmp245*_tmp372 + _tmp251*_tmp373;
    const double _tmp259 = -_tmp331*_tmp374 - _tmp371;
    const double _tmp375 = _tmp335*_tmp84;
    const double _tmp376 = _tmp251*_tmp85;
    const double _tmp377 = 2*_tmp370*_tmp374;
    const double _tmp378 = 2*_tmp369;
    const double _tmp263 = _tmp375 - _tmp376 - _tmp377 + _tmp378 + _tmp86;
    const double _tmp264 = _tmp263 - 1;
    const double _tmp112 = _tmp259*_tmp347 + _tmp28*(_tmp24*_tmp264 - _tmp375 + _tmp376 + _tmp377 - _tmp378 - _tmp86 + 1);
    const double _tmp125 = _tmp28*(2*_tmp24*(_tmp371 + _tmp372*(_tmp245*_tmp367 - _tmp366 + 1) + _tmp373*(_tmp251*_tmp367 - _tmp368 + 1)) + _tmp259) + _tmp347*(_tmp263 + _tmp264*_tmp54);
    const double _tmp379 = _tmp2*_tmp365*_tmp7;
    const double _tmp407 = _tmp245*_tmp331;
    const double _tmp268 = -4*_tmp379 + _tmp407;
    const double _tmp346 = _tmp245*_tmp370 + _tmp331*_tmp373;
    const double _tmp380 = 333710537092*_tmp54;
    const double _tmp381 = 333710537092*_tmp348;
    const double _tmp382 = 8592446550810*_tmp85;
    const double _tmp383 = 8592446550810*_tmp84;
    const double _tmp384 = 1334842148368*_tmp348;
    const double _tmp173 = 333710537092*_tmp24*_tmp259*(_tmp54 + 1) + _tmp268*_tmp381 + _tmp3*(_tmp10*(-_tmp245*_tmp383 + _tmp268*_tmp380 + _tmp346*_tmp384 + 17184893101620*_tmp379 + _tmp382 - 4296223275405) - 139521246075) - _tmp346*_tmp380 + _tmp368*(_tmp370*(_tmp245*_tmp380 + _tmp373*_tmp384 - _tmp382 + 4296223275405) + _tmp373*(_tmp331*_tmp380 - _tmp383 + 4296223275405) - _tmp381*_tmp407);
    const double _tmp385 = _tmp2*_tmp352;
    const double _tmp386 = _tmp3*_tmp85;
    const double _tmp387 = _tmp351*_tmp6;
    const double _tmp174 = 151170247500*_tmp1*(_tmp10*_tmp85 + _tmp385) + _tmp173 + 151170247500*_tmp7*(-_tmp386 + _tmp387);
    const double _tmp388 = 9301416405*_tmp10;
    const double _tmp175 = _tmp174 + 139521246075*_tmp3*(-_tmp245*_tmp84 + _tmp85) + 15*_tmp370*(_tmp245*_tmp388 + 18602832810*_tmp385 + 572829770054*_tmp85 - 286414885027) + 15*_tmp373*(_tmp331*_tmp388 + 572829770054*_tmp84 - 286414885027);
    const double _tmp389 = _tmp245*_tmp3;
    const double _tmp390 = 3100472135*_tmp10;
    const double _tmp391 = 2*_tmp373;
    const double _tmp181 = 90*_tmp370*(_tmp245*_tmp390 + 6200944270*_tmp385 - 167442572402*_tmp85 + 83721286201) + 279042492150*_tmp386 - 279042492150*_tmp387 + 90*_tmp84*(-3100472135*_tmp389 + _tmp391*(_tmp390 - 83721286201));
    const double _tmp182 = -13589453837500*_tmp1*_tmp85 + _tmp174 + _tmp181 + 10*_tmp373*(753491575809 - 1358945383750*_tmp7);
    const double _tmp392 = 3556947*_tmp10;
    const double _tmp281 = _tmp392 - 319751855;
    const double _tmp183 = 42500*_tmp1*(_tmp245*_tmp392 + 7113894*_tmp385 - 639503710*_tmp85 + 319751855) + _tmp173 + _tmp181 - 27565475010110*_tmp373 + 42500*_tmp7*(_tmp281*_tmp391 - 3556947*_tmp389);
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp186 = -_tmp1*_tmp281 + 3556947*_tmp3*_tmp7;
    const double _tmp188 = -1700*_tmp1*_tmp10 + _tmp3*(1700*_tmp7 + 1569);
    const double _tmp283 = 83427634273*_tmp349 + 633105000000*_tmp6;
    const double _tmp284 = -633105000000*_tmp2 + 83427634273*_tmp350;
    const double _tmp194 = _tmp1*(_tmp10*_tmp283 + _tmp284*_tmp3) + _tmp56 + _tmp7*(_tmp10*_tmp284 - _tmp283*_tmp3);
    const double _tmp197 = _tmp31 - 84555000000*_tmp353 - 84555000000*_tmp354;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp286 = elbow_dot + shoulder_lift_dot;
    const double _tmp287 = _tmp286 + wrist_1_dot;
    const double _tmp291 = _tmp359 - 84555000000;
    const double _tmp393 = _tmp197*shoulder_pan_dot;
    const double _tmp394 = 83427634273*_tmp347;
    const double _tmp395 = 2*shoulder_pan_dot;
    const double _tmp396 = 83427634273*wrist_2_dot;
    const double _tmp397 = 83427634273*_tmp362;
    const double _tmp205 = _tmp355*(_tmp0*_tmp393 - _tmp201*_tmp287*_tmp394) + (1.0/5000000000000.0)*wrist_2_dot*(2*_tmp0*(-_tmp287*_tmp397 + _tmp291*wrist_3_dot) + _tmp194*_tmp395 + _tmp348*_tmp396);
    const double _tmp293 = _tmp359 + 1127365727;
    const double _tmp294 = -_tmp361*_tmp394;
    const double _tmp398 = -_tmp28*_tmp358;
    const double _tmp216 = _tmp293*_tmp398 + _tmp294;
    const double _tmp295 = 10000000000000*_tmp57 - _tmp74*wrist_1_dot;
    const double _tmp297 = 7764815301*_tmp10 - 308570476465;
    const double _tmp399 = 2*elbow_dot;
    const double _tmp301 = _tmp399*shoulder_lift_dot + _tmp81;
    const double _tmp400 = 2*wrist_1_dot;
    const double _tmp303 = _tmp286*_tmp400 + _tmp78;
    const double _tmp307 = _tmp399*(shoulder_lift_dot + wrist_1_dot) + _tmp400*shoulder_lift_dot + _tmp78 + _tmp81 + _tmp82;
    const double _tmp401 = (1.0/5000000000000.0)*_tmp0;
    const double _tmp403 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp404 = (3556947.0/800000000000.0)*_tmp188;
    const double _tmp405 = (5580849843.0/800000000000.0)*_tmp3;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp355*wrist_2_dot*(_tmp291*_tmp398 + _tmp294) + _tmp401*(5000000000000*_tmp287*_tmp33 + _tmp396*(-_tmp112*_tmp395 + _tmp13*_tmp14*_tmp358*wrist_2_dot)) + _tmp57*wrist_1_dot - 1.0/20000000000000.0*_tmp74*_tmp78 + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(5*_tmp2*(-7764815301*_tmp1*_tmp3 - _tmp297*_tmp7 + 1633996835500) - _tmp406 + 5*_tmp6*(_tmp1*_tmp297 - 7764815301*_tmp3*_tmp7)) + (1.0/10000000000000.0)*elbow_dot*(_tmp182*shoulder_pan_dot + _tmp295 + _tmp80*shoulder_lift_dot) + (1.0/10000000000000.0)*shoulder_lift_dot*(_tmp183*shoulder_pan_dot + _tmp295) + (1.0/10000000000000.0)*shoulder_pan_dot*(-333710537092*_tmp125*wrist_3_dot + _tmp175*wrist_1_dot);
    _blk_out[1] = -_tmp183*_tmp403 - 17.0/8000000000.0*_tmp186*_tmp301 + _tmp205 - _tmp303*_tmp404;
    _blk_out[2] = -_tmp182*_tmp403 + (17.0/8000000000.0)*_tmp186*_tmp82 + _tmp205 - _tmp303*_tmp405;
    _blk_out[3] = -_tmp175*_tmp403 + _tmp205 + _tmp301*_tmp405 + _tmp404*_tmp82;
    _blk_out[4] = -83427634273.0/2500000000000.0*_tmp347*wrist_2_dot*wrist_3_dot + _tmp401*(83427634273*_tmp112*_tmp184 + 2*_tmp287*_tmp293*wrist_3_dot + _tmp307*_tmp397) + (1.0/2500000000000.0)*shoulder_pan_dot*(-_tmp194*_tmp287 + _tmp216*wrist_3_dot);
    _blk_out[5] = -1.0/2500000000000.0*_tmp0*_tmp287*(_tmp293*wrist_2_dot + _tmp393) + (83427634273.0/5000000000000.0)*_tmp125*_tmp184 + (83427634273.0/5000000000000.0)*_tmp13*_tmp14*(_tmp201*_tmp307 + (wrist_2_dot*wrist_2_dot)) - _tmp216*_tmp360*shoulder_pan_dot;
    /* Total ops: 484 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void ur5_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void ur5_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 6, in + 12, out);
}

void ur5_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 6, "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {6, 1}, 6, 484,
};

const nhgen_kernel_meta *ur5_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    const double shoulder_pan_dot = _eta[0 * _ld];
    const double shoulder_lift_dot = _eta[1 * _ld];
    const double elbow_dot = _eta[2 * _ld];
    const double wrist_1_dot = _eta[3 * _ld];
    const double wrist_2_dot = _eta[4 * _ld];
    const double wrist_3_dot = _eta[5 * _ld];
    /* Intermediate terms (62) */
    const double _tmp0 = nhgen_cos(wrist_2);
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = nhgen_cos(wrist_3);
    const double _tmp8 = (_tmp4*_tmp4);
    const double _tmp10 = (_tmp0*_tmp0);
    const double _tmp14 = nhgen_sin(wrist_1);
    const double _tmp56 = _tmp8 - 1;
    const double _tmp107 = 333710537092*_tmp8;
    const double _tmp108 = _tmp10*_tmp56;
    const double _tmp109 = 333710537092*_tmp108;
    const double _tmp110 = -_tmp107 + _tmp109 + 5157016724595;
    const double _tmp17 = -_tmp110 + 139521246075*_tmp14;
    const double _tmp111 = 139521246075*_tmp14;
    const double _tmp112 = 166855268546*_tmp8;
    const double _tmp113 = 166855268546*_tmp108;
    const double _tmp19 = _tmp111 + _tmp112 - _tmp113;
    const double _tmp20 = _tmp19 - 8535027879045;
    const double _tmp21 = nhgen_cos(shoulder_lift);
    const double _tmp22 = nhgen_cos(wrist_1);
    const double _tmp23 = nhgen_sin(elbow);
    const double _tmp26 = nhgen_cos(elbow);
    const double _tmp27 = nhgen_sin(shoulder_lift);
    const double _tmp114 = 151170247500*_tmp26;
    const double _tmp115 = _tmp22*_tmp23;
    const double _tmp32 = _tmp114*_tmp14 + 151170247500*_tmp115;
    const double _tmp116 = _tmp21*_tmp23;
    const double _tmp117 = _tmp26*_tmp27;
    const double _tmp100 = _tmp116 + _tmp117;
    const double _tmp101 = _tmp21*_tmp26 - _tmp23*_tmp27;
    const double _tmp118 = _tmp100*_tmp14;
    const double _tmp119 = _tmp101*_tmp22;
    const double _tmp120 = -_tmp100*_tmp22 - _tmp101*_tmp14;
    const double _tmp121 = _tmp4*nhgen_sin(wrist_3);
    const double _tmp122 = 333710537092*_tmp3;
    const double _tmp50 = -38824076505*_tmp118 + 38824076505*_tmp119 + _tmp122*(_tmp0*_tmp120*_tmp56 + _tmp121*(_tmp118 - _tmp119));
    const double _tmp51 = 1542852382325*_tmp116 + 1542852382325*_tmp117 + _tmp50;
    const double _tmp52 = (_tmp26*_tmp26);
    const double _tmp54 = (_tmp22*_tmp22);
    const double _tmp55 = (_tmp21*_tmp21);
    const double _tmp74 = 83427634273*_tmp8 + 1182782365727;
    const double _tmp123 = _tmp0*wrist_3_dot;
    const double _tmp124 = _tmp121*wrist_2_dot;
    const double _tmp79 = _tmp122*_tmp124 + 342729462908*_tmp123;
    const double _tmp125 = _tmp0*_tmp121;
    const double _tmp126 = 83427634273*_tmp125;
    const double _tmp82 = _tmp126*_tmp26 + _tmp23*_tmp74;
    const double _tmp83 = _tmp126*_tmp23 - _tmp26*_tmp74;
    const double _tmp85 = _tmp107 + 4296223275405;
    const double _tmp86 = _tmp109 + _tmp85;
    const double _tmp104 = 2*_tmp54 - 1;
    const double _tmp92 = _tmp112 - 3767457879045;
    const double _tmp93 = -_tmp104*_tmp113 - _tmp54*_tmp85 + _tmp92;
    const double _tmp127 = 2*_tmp52;
    const double _tmp128 = _tmp127 - 1;
    const double _tmp129 = _tmp23*_tmp26;
    const double _tmp97 = 1334842148368*_tmp125*_tmp129 - _tmp128*_tmp85;
    const double _tmp98 = -_tmp114 - 279042492150*_tmp52 + 139521246075;
    const double _tmp130 = _tmp125*_tmp22;
    const double _tmp131 = 333710537092*_tmp125;
    const double _tmp132 = -_tmp104*_tmp128;
    const double _tmp133 = 2*_tmp23;
    const double _tmp134 = 4*_tmp115*_tmp14*_tmp26;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000000.0)*_tmp74*(wrist_2_dot*wrist_2_dot) + (1.0/20000000000000.0)*elbow_dot*(-_tmp17*wrist_1_dot - _tmp20*elbow_dot + _tmp51*shoulder_pan_dot + _tmp79 + 2*shoulder_lift_dot*(-75585123750*_tmp115 - _tmp20 + 21250*_tmp26*(319751855 - 3556947*_tmp14))) + (1.0/20000000000000.0)*shoulder_lift_dot*(_tmp79 + shoulder_lift_dot*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + shoulder_pan_dot*(8169984177500*_tmp27 + _tmp51) + wrist_1_dot*(-_tmp17 - _tmp32)) + (1.0/40000000000000.0)*shoulder_pan_dot*(685458925816*_tmp120*_tmp3*wrist_3_dot + 2*_tmp50*wrist_1_dot + shoulder_pan_dot*(-_tmp109 + _tmp127*(_tmp14*(667421074184*_tmp130 + 139521246075) + _tmp93) + 2*_tmp129*(_tmp104*_tmp131 + _tmp22*(_tmp14*_tmp86 + 139521246075)) - 2*_tmp14*(333710537092*_tmp130 + 139521246075) + 2*_tmp21*_tmp27*(_tmp131*_tmp132 + _tmp133*(75585123750*_tmp14 + _tmp26*(_tmp111 + _tmp93) - 6794726918750) + _tmp22*(_tmp14*(-_tmp109*_tmp128 + _tmp97) + _tmp98)) + _tmp54*_tmp86 + 2*_tmp55*(166855268546*_tmp10*(_tmp132 + _tmp134 + _tmp8*(_tmp104*_tmp128 - _tmp134)) + _tmp112 - _tmp127*_tmp92 + _tmp133*(_tmp131*_tmp26 - 88923675*_tmp22*(1569*_tmp26 + 850)) + _tmp14*(2*_tmp22*(-_tmp128*_tmp131 - _tmp129*_tmp85) + _tmp98) + 13589453837500*_tmp26 - _tmp54*_tmp97 + 13782737505055) + 20623041469853) + 8*wrist_2_dot*(_tmp14*(_tmp21*_tmp82 - _tmp27*_tmp83) + _tmp22*(_tmp21*_tmp83 + _tmp27*_tmp82))) + (1.0/40000000000000.0)*wrist_1_dot*(_tmp110*wrist_1_dot + 685458925816*_tmp123 + 667421074184*_tmp124*_tmp3) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 254 */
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

void ur5_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void ur5_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 6, in + 12, out);
}

void ur5_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 6, "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 254,
};

const nhgen_kernel_meta *ur5_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    const double shoulder_pan_dot = _eta[0 * _ld];
    const double shoulder_lift_dot = _eta[1 * _ld];
    const double elbow_dot = _eta[2 * _ld];
    const double wrist_1_dot = _eta[3 * _ld];
    const double wrist_2_dot = _eta[4 * _ld];
    const double wrist_3_dot = _eta[5 * _ld];
    const double g = _p[0 * _ld];
    /* Intermediate terms (182) */
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_sin(shoulder_lift);
    const double _tmp6 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp11 = nhgen_cos(elbow);
    const double _tmp12 = nhgen_sin(elbow);
    const double _tmp21 = nhgen_sin(wrist_1);
    const double _tmp22 = nhgen_cos(wrist_1);
    const double _tmp31 = nhgen_cos(wrist_2);
    const double _tmp32 = nhgen_sin(wrist_2);
    const double _tmp40 = nhgen_cos(wrist_3);
    const double _tmp41 = nhgen_sin(wrist_3);
    const double _tmp46 = (_tmp11*_tmp11);
    const double _tmp48 = (_tmp22*_tmp22);
    const double _tmp137 = (_tmp1*_tmp1);
    const double _tmp51 = (_tmp31*_tmp31);
    const double _tmp56 = (_tmp40*_tmp40);
    const double _tmp138 = _tmp56 - 1;
    const double _tmp219 = _tmp11*_tmp21;
    const double _tmp220 = _tmp12*_tmp22;
    const double _tmp189 = _tmp219 + _tmp220;
    const double _tmp190 = _tmp11*_tmp22 - _tmp12*_tmp21;
    const double _tmp221 = _tmp1*_tmp190;
    const double _tmp222 = _tmp40*_tmp41;
    const double _tmp223 = -_tmp1*_tmp189 - _tmp190*_tmp3;
    const double _tmp224 = (83427634273.0/5000000000000.0)*_tmp32;
    const double _tmp258 = _tmp189*_tmp3;
    const double _tmp122 = (7764815301.0/4000000000000.0)*_tmp221 + _tmp224*(_tmp138*_tmp223*_tmp31 + _tmp222*(-_tmp221 + _tmp258)) - 7764815301.0/4000000000000.0*_tmp258;
    const double _tmp225 = _tmp1*_tmp12;
    const double _tmp226 = _tmp11*_tmp3;
    const double _tmp123 = _tmp122 + (61714095293.0/800000000000.0)*_tmp225 + (61714095293.0/800000000000.0)*_tmp226;
    const double _tmp124 = _tmp123 + (3267993671.0/8000000000.0)*_tmp3;
    const double _tmp155 = 83427634273*_tmp56 + 1182782365727;
    const double _tmp227 = _tmp222*_tmp31;
    const double _tmp259 = _tmp22*_tmp227;
    const double _tmp156 = _tmp155*_tmp21 + 83427634273*_tmp259;
    const double _tmp157 = -_tmp155*_tmp22 + 83427634273*_tmp21*_tmp31*_tmp40*_tmp41;
    const double _tmp128 = (1.0/5000000000000.0)*_tmp1*(_tmp11*_tmp157 + _tmp12*_tmp156) + (1.0/5000000000000.0)*_tmp3*(_tmp11*_tmp156 - _tmp12*_tmp157);
    const double _tmp129 = (85682365727.0/5000000000000.0)*_tmp223*_tmp32;
    const double _tmp228 = (83427634273.0/5000000000000.0)*_tmp56;
    const double _tmp229 = _tmp138*_tmp51;
    const double _tmp230 = (83427634273.0/5000000000000.0)*_tmp229;
    const double _tmp200 = -_tmp228 + _tmp230;
    const double _tmp131 = -_tmp200 + (5580849843.0/400000000000.0)*_tmp21;
    const double _tmp132 = _tmp131 - 1707005575809.0/2000000000000.0;
    const double _tmp133 = (60468099.0/8000000000.0)*_tmp219 + (60468099.0/8000000000.0)*_tmp220;
    const double _tmp134 = (1087156307.0/1600000000.0)*_tmp11 - _tmp132 - _tmp133;
    const double _tmp231 = _tmp200 + 1031403344919.0/4000000000000.0;
    const double _tmp135 = (5580849843.0/800000000000.0)*_tmp21 - _tmp231;
    const double _tmp136 = -_tmp133 - _tmp135;
    const double _tmp159 = shoulder_pan_dot*(-_tmp1*_tmp11 + _tmp12*_tmp3);
    const double _tmp160 = _tmp225 + _tmp226;
    const double _tmp161 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _ne13 = -_tmp161*(_tmp137 + (_tmp3*_tmp3));
    const double _ne17 = -_tmp137*_tmp161 - _tmp6;
    const double _tmp232 = _tmp161*_tmp3;
    const double _ne18 = (1.0/40.0)*_tmp1*(17*_tmp232 - 40*g);
    const double _tmp233 = 2717*shoulder_pan_dot;
    const double _tmp234 = _tmp3*shoulder_lift_dot;
    const double _ne19 = -1197.0/10000.0*_ne13 - 1.0/20000.0*shoulder_pan_dot*(_tmp233 + 17000*_tmp234);
    const double _tmp235 = _tmp3*g;
    const double _ne20 = (17.0/40.0)*_ne17 - _tmp235;
    const double _tmp19 = (_tmp159*_tmp159);
    const double _tmp205 = elbow_dot + shoulder_lift_dot;
    const double _tmp15 = (_tmp205*_tmp205);
    const double _tmp236 = -_tmp159*_tmp21 + _tmp160*_tmp22*shoulder_pan_dot;
    const double _tmp237 = _tmp160*shoulder_pan_dot;
    const double _tmp238 = _tmp159*_tmp22 + _tmp21*_tmp237;
    const double _ne26 = _ne18*_tmp11 - _ne20*_tmp12;
    const double _ne27 = _ne18*_tmp12 + _ne20*_tmp11;
    const double _ne36 = -_tmp15 - _tmp19;
    const double _tmp239 = _tmp159*_tmp237;
    const double _ne37 = _ne26 - 1569.0/4000.0*_tmp239;
    const double _tmp240 = _tmp205*_tmp237;
    const double _ne38 = _ne19 - 1569.0/2000.0*_tmp240;
    const double _ne39 = _ne27 + (1569.0/4000.0)*_ne36;
    const double _tmp29 = (_tmp236*_tmp236);
    const double _tmp261 = _tmp205 + wrist_1_dot;
    const double _tmp33 = _tmp236*_tmp31 + _tmp261*_tmp32;
    const double _tmp34 = -_tmp236*_tmp32 + _tmp261*_tmp31;
    const double _tmp26 = (_tmp238*_tmp238);
    const double _ne43 = -_tmp238*_tmp261;
    const double _ne44 = _tmp236*_tmp261;
    const double _ne45 = -_ne37*_tmp21 - _ne39*_tmp22;
    const double _ne46 = _ne37*_tmp22 - _ne39*_tmp21;
    const double _ne48 = -_ne44 + _tmp236*_tmp261;
    const double _ne51 = -_tmp26 - _tmp29;
    const double _tmp241 = _tmp238*_tmp261;
    const double _ne54 = _ne43 + _tmp241;
    const double _ne56 = _ne45 + (93.0/1000.0)*_ne48;
    const double _ne57 = _ne38 + (93.0/1000.0)*_ne51;
    const double _ne58 = _ne46 + (93.0/1000.0)*_ne54;
    const double _tmp38 = (_tmp33*_tmp33);
    const double _tmp35 = (_tmp34*_tmp34);
    const double _ne61 = _tmp238 + wrist_2_dot;
    const double _tmp42 = -_ne61*_tmp41 + _tmp33*_tmp40;
    const double _tmp43 = _ne61*_tmp40 + _tmp33*_tmp41;
    const double _ne62 = _ne43*_tmp31 + _tmp34*wrist_2_dot;
    const double _ne63 = -_ne43*_tmp32 - _tmp33*wrist_2_dot;
    const double _ne64 = _ne56*_tmp31 + _ne57*_tmp32;
    const double _ne65 = -_ne56*_tmp32 + _ne57*_tmp31;
    const double _tmp242 = _ne61*_tmp33;
    const double _ne68 = _ne63 + _tmp242;
    const double _tmp243 = _ne61*_tmp34;
    const double _ne71 = -_ne62 + _tmp243;
    const double _ne74 = -_tmp35 - _tmp38;
    const double _ne75 = _ne64 + (1893.0/20000.0)*_ne68;
    const double _ne76 = _ne65 + (1893.0/20000.0)*_ne71;
    const double _ne77 = _ne58 + (1893.0/20000.0)*_ne74;
    const double _ne79 = _tmp34 + wrist_3_dot;
    const double _ne81 = -_ne44*_tmp41 + _ne62*_tmp40 - _tmp43*wrist_3_dot;
    const double _ne82 = _ne44*_tmp40 + _ne62*_tmp41 + _tmp42*wrist_3_dot;
    const double _ne83 = _ne75*_tmp40 - _ne77*_tmp41;
    const double _ne84 = _ne75*_tmp41 + _ne77*_tmp40;
    const double _ne86 = (8393.0/25000.0)*_tmp1*(7*_tmp232 - 25*g);
    const double _ne87 = -8393.0/20000000.0*shoulder_pan_dot*(_tmp233 + 11200*_tmp234);
    const double _ne88 = (58751.0/25000.0)*_ne17 - 8393.0/1000.0*_tmp235;
    const double _ne89 = -7.0/25.0*_ne87 + (21933697591.0/50000000000.0)*_tmp3*shoulder_lift_dot*shoulder_pan_dot;
    const double _ne90 = (7.0/25.0)*_ne86 + (21178327591.0/100000000000.0)*_tmp1*_tmp232;
    const double _ne92 = (91.0/40.0)*_ne26 - 91.0/160.0*_tmp239;
    const double _ne93 = (91.0/40.0)*_ne19 - 91.0/80.0*_tmp240;
    const double _ne94 = (91.0/40.0)*_ne27 + (91.0/160.0)*_ne36;
    const double _ne95 = -1.0/4.0*_ne93 + (11848953389.0/125000000000.0)*_tmp160*_tmp205*shoulder_pan_dot;
    const double _ne96 = (1.0/4.0)*_ne92 - 11337078389.0/250000000000.0*_tmp239;
    const double _ne101 = (111172755531.0/1000000000000.0)*_ne43 + (108247244469.0/1000000000000.0)*_tmp241;
    const double _ne107 = (111172755531.0/1000000000000.0)*_ne62 + (108247244469.0/1000000000000.0)*_tmp243;
    const double _ne108 = (111172755531.0/1000000000000.0)*_ne63 - 108247244469.0/1000000000000.0*_tmp242;
    const double _tmp244 = (83427634273.0/5000000000000.0)*_tmp43;
    const double _ne113 = _ne79*_tmp244 + (85682365727.0/5000000000000.0)*_ne81;
    const double _ne114 = (85682365727.0/5000000000000.0)*_ne63 - _tmp244*_tmp42;
    const double _tmp245 = (1879.0/10000.0)*_ne83;
    const double _tmp262 = (1879.0/10000.0)*_ne84;
    const double _ne116 = _tmp245*_tmp40 + _tmp262*_tmp41;
    const double _ne117 = -_tmp245*_tmp41 + _tmp262*_tmp40;
    const double _ne118 = _ne116 + (1219.0/1000.0)*_ne64;
    const double _ne119 = (1219.0/1000.0)*_ne65 + (1879.0/10000.0)*_ne76;
    const double _ne120 = _ne117 + (1219.0/1000.0)*_ne58;
    const double _tmp246 = (16911.0/500000.0)*_ne82;
    const double _ne121 = _ne107 + _ne113*_tmp40 - 3556947.0/200000000.0*_ne76 + _tmp246*_tmp41;
    const double _ne122 = _ne108 + _ne114 + (1893.0/20000.0)*_ne116;
    const double _tmp247 = (10971.0/50000.0)*_ne44;
    const double _ne123 = -_ne113*_tmp41 + _tmp246*_tmp40 + _tmp247;
    const double _ne124 = _ne118*_tmp31 - _ne119*_tmp32;
    const double _ne125 = _ne118*_tmp32 + _ne119*_tmp31;
    const double _ne126 = _ne124 + (1219.0/1000.0)*_ne45;
    const double _ne127 = _ne125 + (1219.0/1000.0)*_ne38;
    const double _ne128 = _ne120 + (1219.0/1000.0)*_ne46;
    const double _ne129 = _ne101 + (93.0/1000.0)*_ne120 + _ne121*_tmp31 - _ne122*_tmp32;
    const double _ne130 = _ne121*_tmp32 + _ne122*_tmp31 - 108247244469.0/1000000000000.0*_tmp236*_tmp238;
    const double _ne131 = _ne123 - 93.0/1000.0*_ne124 + _tmp247;
    const double _ne132 = -_ne126*_tmp21 + _ne128*_tmp22;
    const double _ne133 = -_ne126*_tmp22 - _ne128*_tmp21;
    const double _ne134 = _ne132 + _ne92;
    const double _ne135 = _ne127 + _ne93;
    const double _ne136 = _ne133 + _ne94;
    const double _ne137 = -1569.0/4000.0*_ne127 - _ne129*_tmp21 + _ne131*_tmp22 + _ne95;
    const double _ne138 = _ne130 + (1569.0/4000.0)*_ne132 + _ne96;
    const double _ne139 = -_ne129*_tmp22 - _ne131*_tmp21 + (819.0/200000.0)*_tmp159*_tmp205;
    const double _ne140 = _ne134*_tmp11 + _ne136*_tmp12;
    const double _ne141 = -_ne134*_tmp12 + _ne136*_tmp11;
    const double _ne142 = _ne140 + _ne86;
    const double _ne144 = _ne141 + _ne88;
    const double _ne145 = -17.0/40.0*_ne135 + _ne137*_tmp11 + _ne139*_tmp12 - 1197.0/10000.0*_ne141 + _ne89;
    const double _ne146 = _ne138 + (17.0/40.0)*_ne140 + _ne90;
    const double _ne147 = -_ne137*_tmp12 + _ne139*_tmp11 + (1197.0/10000.0)*_ne140 - 75537.0/5000000.0*_tmp1*shoulder_lift_dot*shoulder_pan_dot;
    const double _ne148 = -_ne142*_tmp3 + _ne144*_tmp1;
    const double _ne152 = -_ne145*_tmp1 - _ne147*_tmp3 - 2717.0/20000.0*_ne148;
    const double _tmp177 = 333710537092*_tmp56 + 4296223275405;
    const double _tmp216 = _tmp177 + 333710537092*_tmp229;
    const double _tmp180 = 2*_tmp48 - 1;
    const double _tmp183 = _tmp21*(667421074184*_tmp259 + 139521246075);
    const double _tmp218 = _tmp183 + 166855268546*_tmp229 + 166855268546*_tmp56;
    const double _tmp249 = _tmp216*_tmp48;
    const double _tmp250 = -_tmp218 + _tmp249;
    const double _tmp263 = _tmp250 + 3767457879045;
    const double _tmp251 = 333710537092*_tmp180*_tmp227;
    const double _tmp252 = _tmp21*_tmp216 + 139521246075;
    const double _tmp253 = 75585123750*_tmp21;
    const double _tmp254 = 2*_tmp46;
    const double _tmp255 = 1 - _tmp254;
    const double _tmp256 = _tmp222*_tmp224;
    const double _tmp257 = (85682365727.0/5000000000000.0)*_tmp31;
    const double _tmp264 = _tmp22*_tmp252 + _tmp251;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = shoulder_pan_dot;
    _blk_qdot[1] = shoulder_lift_dot;
    _blk_qdot[2] = elbow_dot;
    _blk_qdot[3] = wrist_1_dot;
    _blk_qdot[4] = wrist_2_dot;
    _blk_qdot[5] = wrist_3_dot;
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (1.0/10000000000000.0)*_tmp1*_tmp3*(2*_tmp12*(-_tmp11*_tmp263 + _tmp253 - 6794726918750) + _tmp22*(-151170247500*_tmp11 + _tmp21*_tmp216*_tmp255 - 279042492150*_tmp46 + 139521246075) + _tmp251*_tmp255) + (1.0/10000000000000.0)*_tmp11*_tmp12*_tmp264 + (1.0/10000000000000.0)*_tmp137*(2*_tmp11*(-_tmp12*_tmp264 - _tmp253 + 6794726918750) - 151170247500*_tmp220 - _tmp250 + _tmp254*_tmp263 + 13782737505055) - 1.0/10000000000000.0*_tmp21*(333710537092*_tmp259 + 139521246075) - _tmp230 + (1.0/20000000000000.0)*_tmp249 - 1.0/10000000000000.0*_tmp263*_tmp46 + 20623041469853.0/20000000000000.0;
    _blk_Mr[1] = _tmp124;
    _blk_Mr[2] = _tmp123;
    _blk_Mr[3] = _tmp122;
    _blk_Mr[4] = _tmp128;
    _blk_Mr[5] = _tmp129;
    _blk_Mr[6] = _tmp124;
    _blk_Mr[7] = (17.0/4000000000.0)*_tmp11*(319751855 - 3556947*_tmp21) - _tmp131 - 60468099.0/4000000000.0*_tmp220 + 5247259452629.0/2000000000000.0;
    _blk_Mr[8] = _tmp134;
    _blk_Mr[9] = _tmp136;
    _blk_Mr[10] = _tmp256;
    _blk_Mr[11] = _tmp257;
    _blk_Mr[12] = _tmp123;
    _blk_Mr[13] = _tmp134;
    _blk_Mr[14] = -_tmp132;
    _blk_Mr[15] = -_tmp135;
    _blk_Mr[16] = _tmp256;
    _blk_Mr[17] = _tmp257;
    _blk_Mr[18] = _tmp122;
    _blk_Mr[19] = _tmp136;
    _blk_Mr[20] = -_tmp135;
    _blk_Mr[21] = _tmp231;
    _blk_Mr[22] = _tmp256;
    _blk_Mr[23] = _tmp257;
    _blk_Mr[24] = _tmp128;
    _blk_Mr[25] = _tmp256;
    _blk_Mr[26] = _tmp256;
    _blk_Mr[27] = _tmp256;
    _blk_Mr[28] = _tmp228 + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp129;
    _blk_Mr[31] = _tmp257;
    _blk_Mr[32] = _tmp257;
    _blk_Mr[33] = _tmp257;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = _ne152;
    _blk_Vr[1] = _ne146;
    _blk_Vr[2] = _ne138;
    _blk_Vr[3] = _ne130;
    _blk_Vr[4] = _ne123;
    _blk_Vr[5] = _ne114;
    double _blk_rhs[6];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    _blk_rhs[4] = _tau[4 * _ld] - _blk_Vr[4];
    _blk_rhs[5] = _tau[5 * _ld] - _blk_Vr[5];
    double _blk_etad[6];
    /* _etad = _Mr^-1 _rhs (unrolled LDL^T factorization) */
    {
        const double _a0_0 = _blk_Mr[0];
        const double _a0_1 = _blk_Mr[1];
        const double _a0_2 = _blk_Mr[2];
        const double _a0_3 = _blk_Mr[3];
        const double _a0_4 = _blk_Mr[4];
        const double _a0_5 = _blk_Mr[5];
        const double _a1_0 = _blk_Mr[6];
        const double _a1_1 = _blk_Mr[7];
        const double _a1_2 = _blk_Mr[8];
        const double _a1_3 = _blk_Mr[9];
        const double _a1_4 = _blk_Mr[10];
        const double _a1_5 = _blk_Mr[11];
        const double _a2_0 = _blk_Mr[12];
        const double _a2_1 = _blk_Mr[13];
        const double _a2_2 = _blk_Mr[14];
        const double _a2_3 = _blk_Mr[15];
        const double _a2_4 = _blk_Mr[16];
        const double _a2_5 = _blk_Mr[17];
        const double _a3_0 = _blk_Mr[18];
        const double _a3_1 = _blk_Mr[19];
        const double _a3_2 = _blk_Mr[20];
        const double _a3_3 = _blk_Mr[21];
        const double _a3_4 = _blk_Mr[22];
        const double _a3_5 = _blk_Mr[23];
        const double _a4_0 = _blk_Mr[24];
        const double _a4_1 = _blk_Mr[25];
        const double _a4_2 = _blk_Mr[26];
        const double _a4_3 = _blk_Mr[27];
        const double _a4_4 = _blk_Mr[28];
        const double _a4_5 = _blk_Mr[29];
        const double _a5_0 = _blk_Mr[30];
        const double _a5_1 = _blk_Mr[31];
        const double _a5_2 = _blk_Mr[32];
        const double _a5_3 = _blk_Mr[33];
        const double _a5_4 = _blk_Mr[34];
        const double _a5_5 = _blk_Mr[35];
        const double _b0_0 = _blk_rhs[0];
        const double _b1_0 = _blk_rhs[1];
        const double _b2_0 = _blk_rhs[2];
        const double _b3_0 = _blk_rhs[3];
        const double _b4_0 = _blk_rhs[4];
        const double _b5_0 = _blk_rhs[5];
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
        const double _d2 = _a2_2 - _l2_0*_w2_0 - _l2_1*_w2_1;
        const double _e2 = (1.0/_d2);
        const double _w3_2 = _a3_2 - _l2_0*_w3_0 - _l2_1*_w3_1;
        const double _l3_2 = _e2*_w3_2;
        const double _w4_2 = _a4_2 - _l2_0*_w4_0 - _l2_1*_w4_1;
        const double _l4_2 = _e2*_w4_2;
        const double _w5_2 = _a5_2 - _l2_0*_w5_0 - _l2_1*_w5_1;
        const double _l5_2 = _e2*_w5_2;
        const double _d3 = _a3_3 - _l3_0*_w3_0 - _l3_1*_w3_1 - _l3_2*_w3_2;
        const double _e3 = (1.0/_d3);
        const double _w4_3 = _a4_3 - _l3_0*_w4_0 - _l3_1*_w4_1 - _l3_2*_w4_2;
        const double _l4_3 = _e3*_w4_3;
        const double _w5_3 = _a5_3 - _l3_0*_w5_0 - _l3_1*_w5_1 - _l3_2*_w5_2;
        const double _l5_3 = _e3*_w5_3;
        const double _d4 = _a4_4 - _l4_0*_w4_0 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3;
        const double _e4 = (1.0/_d4);
        const double _w5_4 = _a5_4 - _l4_0*_w5_0 - _l4_1*_w5_1 - _l4_2*_w5_2 - _l4_3*_w5_3;
        const double _l5_4 = _e4*_w5_4;
        const double _d5 = _a5_5 - _l5_0*_w5_0 - _l5_1*_w5_1 - _l5_2*_w5_2 - _l5_3*_w5_3 - _l5_4*_w5_4;
        const double _e5 = (1.0/_d5);
        const double _y0_0 = _b0_0;
        const double _y1_0 = _b1_0 - _l1_0*_y0_0;
        const double _y2_0 = _b2_0 - _l2_0*_y0_0 - _l2_1*_y1_0;
        const double _y3_0 = _b3_0 - _l3_0*_y0_0 - _l3_1*_y1_0 - _l3_2*_y2_0;
        const double _y4_0 = _b4_0 - _l4_0*_y0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0;
        const double _y5_0 = _b5_0 - _l5_0*_y0_0 - _l5_1*_y1_0 - _l5_2*_y2_0 - _l5_3*_y3_0 - _l5_4*_y4_0;
        const double _x5_0 = _e5*_y5_0;
        const double _x4_0 = _e4*_y4_0 - _l5_4*_x5_0;
        const double _x3_0 = _e3*_y3_0 - _l4_3*_x4_0 - _l5_3*_x5_0;
        const double _x2_0 = _e2*_y2_0 - _l3_2*_x3_0 - _l4_2*_x4_0 - _l5_2*_x5_0;
        const double _x1_0 = _e1*_y1_0 - _l2_1*_x2_0 - _l3_1*_x3_0 - _l4_1*_x4_0 - _l5_1*_x5_0;
        const double _x0_0 = _e0*_y0_0 - _l1_0*_x1_0 - _l2_0*_x2_0 - _l3_0*_x3_0 - _l4_0*_x4_0 - _l5_0*_x5_0;
        _blk_etad[0] = _x0_0;
        _blk_etad[1] = _x1_0;
        _blk_etad[2] = _x2_0;
        _blk_etad[3] = _x3_0;
        _blk_etad[4] = _x4_0;
        _blk_etad[5] = _x5_0;
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_a0_5; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_a1_5; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_a2_5; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_a3_5; (void)_b3_0;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_a4_5; (void)_b4_0;
        (void)_a5_0; (void)_a5_1; (void)_a5_2; (void)_a5_3; (void)_a5_4; (void)_a5_5; (void)_b5_0;
    }
    double _blk_out[12];
    _blk_out[0] = _blk_qdot[0];
    _blk_out[1] = _blk_qdot[1];
    _blk_out[2] = _blk_qdot[2];
    _blk_out[3] = _blk_qdot[3];
    _blk_out[4] = _blk_qdot[4];
    _blk_out[5] = _blk_qdot[5];
    _blk_out[6] = _blk_etad[0];
    _blk_out[7] = _blk_etad[1];
    _blk_out[8] = _blk_etad[2];
    _blk_out[9] = _blk_etad[3];
    _blk_out[10] = _blk_etad[4];
    _blk_out[11] = _blk_etad[5];
    /* Total ops: 579 */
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

void ur5_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void ur5_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 6, in + 12, in + 18, out);
}

void ur5_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[6 * NHGEN_LANES];
    double b_tau[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = tau[i * tau_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 6, "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 6, "tau_shoulder_pan,tau_shoulder_lift,tau_elbow,tau_wrist_1,tau_wrist_2,tau_wrist_3", "input torques / forces"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]", 4, forward_dynamics_args_,
    1, {12, 1}, 12, 579,
};

const nhgen_kernel_meta *ur5_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' + G'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    const double wrist_3 = _q[5 * _ld];
    const double shoulder_pan_dot = _eta[0 * _ld];
    const double shoulder_lift_dot = _eta[1 * _ld];
    const double elbow_dot = _eta[2 * _ld];
    const double wrist_1_dot = _eta[3 * _ld];
    const double wrist_2_dot = _eta[4 * _ld];
    const double wrist_3_dot = _eta[5 * _ld];
    const double g = _p[0 * _ld];
    /* Intermediate terms (172) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp52 = nhgen_sin(wrist_3);
    const double _tmp405 = _tmp16 - 1;
    const double _tmp406 = (83427634273.0/5000000000000.0)*_tmp10*_tmp405;
    const double _tmp86 = nhgen_sin(wrist_2);
    const double _tmp290 = _tmp2*_tmp6;
    const double _tmp291 = _tmp25*_tmp4;
    const double _tmp292 = _tmp290 + _tmp291;
    const double _tmp293 = _tmp26*_tmp292;
    const double _tmp294 = _tmp2*_tmp25;
    const double _tmp295 = _tmp4*_tmp6;
    const double _tmp296 = _tmp294 - _tmp295;
    const double _tmp407 = _tmp0*_tmp296;
    const double _tmp300 = _tmp15*_tmp52;
    const double _tmp301 = _tmp16*_tmp292;
    const double _tmp302 = _tmp292 - _tmp301;
    const double _tmp303 = _tmp16*_tmp296;
    const double _tmp304 = -_tmp294 + _tmp295 + _tmp303;
    const double _tmp305 = _tmp0*_tmp302 + _tmp26*_tmp304;
    const double _tmp306 = (83427634273.0/5000000000000.0)*_tmp86;
    const double _tmp423 = _tmp293 + _tmp407;
    const double _tmp433 = _tmp300*_tmp423;
    const double _tmp96 = -7764815301.0/4000000000000.0*_tmp293 + _tmp306*(_tmp305*_tmp9 + _tmp433) - 7764815301.0/4000000000000.0*_tmp407;
    const double _tmp307 = _tmp0*_tmp25;
    const double _tmp308 = _tmp26*_tmp6;
    const double _tmp97 = (61714095293.0/800000000000.0)*_tmp307 + (61714095293.0/800000000000.0)*_tmp308 + _tmp96;
    const double _tmp98 = (3267993671.0/8000000000.0)*_tmp25 + _tmp97;
    const double _tmp309 = _tmp300*_tmp9;
    const double _tmp310 = 83427634273*_tmp309;
    const double _tmp311 = 83427634273*_tmp16;
    const double _tmp312 = _tmp311 + 1182782365727;
    const double _tmp313 = _tmp25*_tmp310 - _tmp312*_tmp6;
    const double _tmp314 = _tmp25*_tmp312 + _tmp310*_tmp6;
    const double _tmp104 = (1.0/5000000000000.0)*_tmp0*(_tmp2*_tmp314 + _tmp313*_tmp4) + (1.0/5000000000000.0)*_tmp26*(-_tmp2*_tmp313 + _tmp314*_tmp4);
    const double _tmp315 = _tmp0*_tmp292;
    const double _tmp409 = _tmp26*_tmp296;
    const double _tmp424 = _tmp315 - _tmp409;
    const double _tmp318 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp108 = _tmp318 - _tmp406;
    const double _tmp109 = _tmp108 + (5580849843.0/400000000000.0)*_tmp2;
    const double _tmp110 = _tmp109 - 1707005575809.0/2000000000000.0;
    const double _tmp319 = _tmp26*_tmp4;
    const double _tmp111 = (60468099.0/8000000000.0)*_tmp0*_tmp2 + (60468099.0/8000000000.0)*_tmp319;
    const double _tmp112 = (1087156307.0/1600000000.0)*_tmp0 - _tmp110 - _tmp111;
    const double _tmp113 = _tmp108 + (5580849843.0/800000000000.0)*_tmp2 - 1031403344919.0/4000000000000.0;
    const double _tmp114 = -_tmp111 - _tmp113;
    const double _tmp320 = _tmp292*_tmp309;
    const double _tmp126 = 83427634273*_tmp0*(_tmp303 + _tmp320) + 83427634273*_tmp26*(-_tmp296*_tmp309 + _tmp301);
    const double _tmp321 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp128 = _tmp321*(_tmp126 + 1127365727*_tmp293 + 1127365727*_tmp407);
    const double _tmp149 = 83427634273*_tmp10*_tmp305;
    const double _tmp322 = 83427634273*_tmp301;
    const double _tmp323 = -_tmp296*_tmp311;
    const double _tmp324 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp150 = _tmp324*(_tmp0*(549677365727*_tmp290 + 549677365727*_tmp291 + _tmp322) + _tmp149 + _tmp26*(-549677365727*_tmp294 + 549677365727*_tmp295 + _tmp323));
    const double _tmp325 = 333710537092*_tmp86;
    const double _tmp410 = _tmp26*_tmp302;
    const double _tmp435 = _tmp300*_tmp424;
    const double _tmp167 = 38824076505*_tmp315 + _tmp325*(-_tmp435 + _tmp9*(-_tmp405*_tmp407 + _tmp410)) - 38824076505*_tmp409;
    const double _tmp171 = (wrist_1_dot*wrist_1_dot);
    const double _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - 1542852382325*_tmp25*_tmp26;
    const double _tmp174 = (elbow_dot*elbow_dot);
    const double _tmp175 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp326 = 2*_tmp7 - 1;
    const double _tmp328 = _tmp2*_tmp4;
    const double _tmp411 = 2*_tmp5;
    const double _tmp330 = _tmp411 - 1;
    const double _tmp332 = _tmp25*_tmp6;
    const double _tmp412 = _tmp326*_tmp328 + _tmp330*_tmp332;
    const double _tmp413 = 2*_tmp1;
    const double _tmp414 = _tmp326*_tmp5;
    const double _tmp336 = _tmp290*_tmp291;
    const double _tmp337 = _tmp326 + 4*_tmp336;
    const double _tmp338 = _tmp337 - 2*_tmp414;
    const double _tmp339 = _tmp0*_tmp26;
    const double _tmp437 = _tmp413 - 1;
    const double _tmp438 = _tmp412*_tmp437;
    const double _tmp341 = _tmp338*_tmp339 - _tmp438;
    const double _tmp342 = 2*_tmp336;
    const double _tmp343 = 2*_tmp339;
    const double _tmp344 = _tmp326*_tmp411 - _tmp337;
    const double _tmp429 = _tmp343*_tmp412;
    const double _tmp345 = _tmp1*_tmp344 + _tmp342 - _tmp414 - _tmp429 + _tmp7;
    const double _tmp346 = _tmp345 - 1;
    const double _tmp187 = _tmp300*_tmp341 + _tmp9*(_tmp1*_tmp338 + _tmp16*_tmp346 - _tmp342 + _tmp414 + _tmp429 - _tmp7 + 1);
    const double _tmp347 = _tmp339*_tmp344 + _tmp438;
    const double _tmp195 = _tmp300*(_tmp10*_tmp346 + _tmp345) + _tmp9*(2*_tmp16*_tmp347 + _tmp341);
    const double _tmp348 = 333710537092*_tmp16;
    const double _tmp349 = 333710537092*_tmp309;
    const double _tmp350 = _tmp348 + 4296223275405;
    const double _tmp351 = _tmp332*_tmp350;
    const double _tmp352 = 8592446550810*_tmp7;
    const double _tmp353 = 1334842148368*_tmp309*_tmp332;
    const double _tmp415 = _tmp326*_tmp348 + _tmp352 - _tmp353 - 4296223275405;
    const double _tmp416 = _tmp326*_tmp349 + _tmp351;
    const double _tmp417 = 333710537092*_tmp10;
    const double _tmp246 = _tmp348*(_tmp326*_tmp339 + _tmp332*_tmp437) + _tmp349*(-4*_tmp307*_tmp308 + _tmp326*_tmp437) + _tmp4*(_tmp2*(4*_tmp339*_tmp416 - _tmp415*_tmp437) - 139521246075) + _tmp411*(-_tmp339*_tmp415 - _tmp416*_tmp437) + _tmp417*(_tmp16*_tmp341 + _tmp347);
    const double _tmp357 = _tmp291*_tmp6;
    const double _tmp358 = _tmp4*_tmp7;
    const double _tmp359 = _tmp25*_tmp290;
    const double _tmp360 = 151170247500*_tmp0;
    const double _tmp247 = _tmp246 + 151170247500*_tmp26*(_tmp2*_tmp7 + _tmp357) + _tmp360*(-_tmp358 + _tmp359);
    const double _tmp361 = 9301416405*_tmp2;
    const double _tmp362 = _tmp332*(_tmp361 + 286414885027);
    const double _tmp363 = -_tmp326*_tmp4;
    const double _tmp248 = 15*_tmp1*(2*_tmp362 + 9301416405*_tmp363) + _tmp247 + 15*_tmp339*(_tmp326*_tmp361 + 18602832810*_tmp357 + 572829770054*_tmp7 - 286414885027) + 139521246075*_tmp358 - 15*_tmp362;
    const double _tmp364 = 3100472135*_tmp2;
    const double _tmp251 = 90*_tmp1*(2*_tmp332*(_tmp364 - 83721286201) + 3100472135*_tmp363) + 90*_tmp339*(_tmp326*_tmp364 + 6200944270*_tmp357 - 167442572402*_tmp7 + 83721286201) + 279042492150*_tmp358 - 279042492150*_tmp359;
    const double _tmp252 = _tmp247 + _tmp251 - 13589453837500*_tmp26*_tmp7 + 10*_tmp332*(753491575809 - 1358945383750*_tmp0);
    const double _tmp365 = 3556947*_tmp2;
    const double _tmp366 = _tmp365 - 319751855;
    const double _tmp367 = _tmp366*_tmp6;
    const double _tmp253 = 42500*_tmp0*(2*_tmp25*_tmp367 + 3556947*_tmp363) + _tmp246 + _tmp251 + 42500*_tmp26*(_tmp326*_tmp365 + 7113894*_tmp357 - 639503710*_tmp7 + 319751855) - 27565475010110*_tmp332;
    const double _tmp255 = _tmp0*(3556947*_tmp291 + _tmp367) + _tmp26*(-_tmp25*_tmp366 + 3556947*_tmp295);
    const double _tmp257 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp369 = _tmp0*_tmp4;
    const double _tmp259 = -_tmp26*_tmp366 + 3556947*_tmp369;
    const double _tmp261 = -1700*_tmp2*_tmp26 + _tmp4*(1700*_tmp0 + 1569);
    const double _tmp267 = _tmp0*(83427634273*_tmp15*_tmp296*_tmp52*_tmp9 - 633105000000*_tmp290 - 633105000000*_tmp291) + _tmp149 + _tmp26*(633105000000*_tmp294 - 633105000000*_tmp295 + 83427634273*_tmp320);
    const double _tmp271 = _tmp126 - 84555000000*_tmp293 - 84555000000*_tmp407;
    const double _tmp275 = _tmp10 - 1;
    const double _tmp370 = elbow_dot + shoulder_lift_dot;
    const double _tmp371 = _tmp370 + wrist_1_dot;
    const double _tmp372 = 83427634273*_tmp371;
    const double _tmp373 = 2*shoulder_pan_dot;
    const double _tmp374 = 83427634273*wrist_2_dot;
    const double _tmp375 = _tmp405*_tmp9;
    const double _tmp419 = _tmp271*shoulder_pan_dot;
    const double _tmp279 = _tmp321*(-_tmp275*_tmp300*_tmp372 + _tmp419*_tmp86) + (1.0/5000000000000.0)*wrist_2_dot*(_tmp267*_tmp373 + _tmp309*_tmp374 + 2*_tmp86*(-_tmp372*_tmp375 + wrist_3_dot*(_tmp311 - 84555000000)));
    const double _tmp281 = _tmp311 + 1127365727;
    const double _tmp376 = -83427634273*_tmp433;
    const double _tmp287 = _tmp376 + _tmp9*(_tmp0*(1127365727*_tmp290 + 1127365727*_tmp291 + _tmp322) + _tmp26*(-1127365727*_tmp294 + 1127365727*_tmp295 + _tmp323));
    const double _tmp430 = _tmp350 + _tmp405*_tmp417;
    const double _tmp378 = 4296223275405*_tmp5;
    const double _tmp379 = _tmp2*(667421074184*_tmp309*_tmp4 + 139521246075);
    const double _tmp420 = _tmp16*_tmp330;
    const double _tmp381 = 166855268546*_tmp10;
    const double _tmp431 = _tmp378 - _tmp379 + 166855268546*_tmp420;
    const double _tmp382 = _tmp381*(_tmp330 - _tmp420) - _tmp431;
    const double _tmp383 = _tmp382 - 3767457879045;
    const double _tmp385 = 75585123750*_tmp2;
    const double _tmp387 = -85682365727.0/5000000000000.0*_tmp424*_tmp86;
    const double _tmp388 = _tmp300*_tmp306;
    const double _tmp389 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp391 = 10000000000000*_tmp150 - _tmp167*wrist_1_dot;
    const double _tmp392 = _tmp300*wrist_2_dot;
    const double _tmp393 = (1.0/5000000000000.0)*_tmp86;
    const double _tmp394 = 7764815301*_tmp2 - 308570476465;
    const double _tmp395 = (1.0/20000000000000.0)*_tmp257;
    const double _tmp396 = 2*elbow_dot;
    const double _tmp397 = _tmp174 + _tmp396*shoulder_lift_dot;
    const double _tmp398 = (17.0/8000000000.0)*_tmp259;
    const double _tmp399 = 2*wrist_1_dot;
    const double _tmp400 = _tmp171 + _tmp370*_tmp399;
    const double _tmp401 = (3556947.0/800000000000.0)*_tmp261;
    const double _tmp402 = (5580849843.0/800000000000.0)*_tmp4;
    const double _tmp403 = _tmp281*_tmp371;
    const double _tmp404 = _tmp171 + _tmp174 + _tmp175 + _tmp396*(shoulder_lift_dot + wrist_1_dot) + _tmp399*shoulder_lift_dot;
    const double _tmp421 = _tmp330*_tmp349;
    const double _tmp439 = _tmp2*_tmp430 + 139521246075;
    /* Outputs */
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (1.0/10000000000000.0)*_tmp1*_tmp383 - 1.0/10000000000000.0*_tmp2*(_tmp349*_tmp4 + 139521246075) + (1.0/10000000000000.0)*_tmp332*(2*_tmp26*(_tmp0*_tmp383 + _tmp385 - 6794726918750) + _tmp4*(-279042492150*_tmp1 - _tmp2*_tmp430*_tmp437 - _tmp360 + 139521246075) - _tmp421*_tmp437) + (1.0/10000000000000.0)*_tmp339*(_tmp4*_tmp439 + _tmp421) - _tmp406 + (1.0/20000000000000.0)*_tmp430*_tmp5 + (1.0/10000000000000.0)*_tmp7*(2*_tmp0*(_tmp26*(-_tmp4*_tmp439 - _tmp421) - _tmp385 + 6794726918750) - 151170247500*_tmp319 + _tmp382 + _tmp413*(_tmp381*(-_tmp411 + _tmp420 + 1) + _tmp431 + 3767457879045) + 13782737505055) + 20623041469853.0/20000000000000.0;
    _blk_Mr[1] = _tmp98;
    _blk_Mr[2] = _tmp97;
    _blk_Mr[3] = _tmp96;
    _blk_Mr[4] = _tmp104;
    _blk_Mr[5] = _tmp387;
    _blk_Mr[6] = _tmp98;
    _blk_Mr[7] = -17.0/4000000000.0*_tmp0*_tmp366 - _tmp109 - 60468099.0/4000000000.0*_tmp319 + 5247259452629.0/2000000000000.0;
    _blk_Mr[8] = _tmp112;
    _blk_Mr[9] = _tmp114;
    _blk_Mr[10] = _tmp388;
    _blk_Mr[11] = _tmp389;
    _blk_Mr[12] = _tmp97;
    _blk_Mr[13] = _tmp112;
    _blk_Mr[14] = -_tmp110;
    _blk_Mr[15] = -_tmp113;
    _blk_Mr[16] = _tmp388;
    _blk_Mr[17] = _tmp389;
    _blk_Mr[18] = _tmp96;
    _blk_Mr[19] = _tmp114;
    _blk_Mr[20] = -_tmp113;
    _blk_Mr[21] = -_tmp318 + _tmp406 + 1031403344919.0/4000000000000.0;
    _blk_Mr[22] = _tmp388;
    _blk_Mr[23] = _tmp389;
    _blk_Mr[24] = _tmp104;
    _blk_Mr[25] = _tmp388;
    _blk_Mr[26] = _tmp388;
    _blk_Mr[27] = _tmp388;
    _blk_Mr[28] = _tmp318 + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp387;
    _blk_Mr[31] = _tmp389;
    _blk_Mr[32] = _tmp389;
    _blk_Mr[33] = _tmp389;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = _tmp150*wrist_1_dot - 1.0/20000000000000.0*_tmp167*_tmp171 + (1.0/20000000000000.0)*_tmp173*_tmp174 + (1.0/20000000000000.0)*_tmp175*(5*_tmp25*(_tmp26*_tmp394 - 7764815301*_tmp369) + _tmp325*(_tmp435 + _tmp9*(_tmp0*_tmp304 - _tmp410)) + 5*_tmp6*(-_tmp0*_tmp394 - 7764815301*_tmp319 + 1633996835500)) + _tmp321*wrist_2_dot*(_tmp376 + _tmp9*(_tmp0*(83427634273*_tmp16*_tmp292 - 84555000000*_tmp290 - 84555000000*_tmp291) + _tmp26*(84555000000*_tmp294 - 84555000000*_tmp295 + _tmp323))) + _tmp393*(5000000000000*_tmp128*_tmp371 - _tmp374*(_tmp187*_tmp373 + _tmp392*_tmp424)) + (1.0/10000000000000.0)*elbow_dot*(_tmp173*shoulder_lift_dot + _tmp252*shoulder_pan_dot + _tmp391) + (1.0/10000000000000.0)*shoulder_lift_dot*(_tmp253*shoulder_pan_dot + _tmp391) + (1.0/10000000000000.0)*shoulder_pan_dot*(-333710537092*_tmp195*wrist_3_dot + _tmp248*wrist_1_dot);
    _blk_Vr[1] = -_tmp253*_tmp395 + _tmp279 - _tmp397*_tmp398 - _tmp400*_tmp401 + (1.0/200000000.0)*g*(_tmp255 - 886584500*_tmp6);
    _blk_Vr[2] = _tmp175*_tmp398 - _tmp252*_tmp395 + (1.0/200000000.0)*_tmp255*g + _tmp279 - _tmp400*_tmp402;
    _blk_Vr[3] = _tmp175*_tmp401 - _tmp248*_tmp395 + _tmp279 + _tmp397*_tmp402 + (3556947.0/200000000.0)*_tmp424*g;
    _blk_Vr[4] = -83427634273.0/2500000000000.0*_tmp392*wrist_3_dot + _tmp393*(83427634273*_tmp187*_tmp257 + 83427634273*_tmp375*_tmp404 + 2*_tmp403*wrist_3_dot) + (1.0/2500000000000.0)*shoulder_pan_dot*(-_tmp267*_tmp371 + _tmp287*wrist_3_dot);
    _blk_Vr[5] = (83427634273.0/5000000000000.0)*_tmp195*_tmp257 - _tmp287*_tmp324*shoulder_pan_dot + (83427634273.0/5000000000000.0)*_tmp300*(_tmp275*_tmp404 + (wrist_2_dot*wrist_2_dot)) - 1.0/2500000000000.0*_tmp86*(_tmp371*_tmp419 + _tmp403*wrist_2_dot);
    double _blk_Mu[6];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld] + _blk_Mr[2]*_u[2 * _ld] + _blk_Mr[3]*_u[3 * _ld] + _blk_Mr[4]*_u[4 * _ld] + _blk_Mr[5]*_u[5 * _ld];
    _blk_Mu[1] = _blk_Mr[6]*_u[0 * _ld] + _blk_Mr[7]*_u[1 * _ld] + _blk_Mr[8]*_u[2 * _ld] + _blk_Mr[9]*_u[3 * _ld] + _blk_Mr[10]*_u[4 * _ld] + _blk_Mr[11]*_u[5 * _ld];
    _blk_Mu[2] = _blk_Mr[12]*_u[0 * _ld] + _blk_Mr[13]*_u[1 * _ld] + _blk_Mr[14]*_u[2 * _ld] + _blk_Mr[15]*_u[3 * _ld] + _blk_Mr[16]*_u[4 * _ld] + _blk_Mr[17]*_u[5 * _ld];
    _blk_Mu[3] = _blk_Mr[18]*_u[0 * _ld] + _blk_Mr[19]*_u[1 * _ld] + _blk_Mr[20]*_u[2 * _ld] + _blk_Mr[21]*_u[3 * _ld] + _blk_Mr[22]*_u[4 * _ld] + _blk_Mr[23]*_u[5 * _ld];
    _blk_Mu[4] = _blk_Mr[24]*_u[0 * _ld] + _blk_Mr[25]*_u[1 * _ld] + _blk_Mr[26]*_u[2 * _ld] + _blk_Mr[27]*_u[3 * _ld] + _blk_Mr[28]*_u[4 * _ld] + _blk_Mr[29]*_u[5 * _ld];
    _blk_Mu[5] = _blk_Mr[30]*_u[0 * _ld] + _blk_Mr[31]*_u[1 * _ld] + _blk_Mr[32]*_u[2 * _ld] + _blk_Mr[33]*_u[3 * _ld] + _blk_Mr[34]*_u[4 * _ld] + _blk_Mr[35]*_u[5 * _ld];
    double _blk_out[6];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    _blk_out[4] = _blk_Mu[4] + _blk_Vr[4];
    _blk_out[5] = _blk_Mu[5] + _blk_Vr[5];
    /* Total ops: 703 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void ur5_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void ur5_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 6, in + 12, in + 18, out);
}

void ur5_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[6 * NHGEN_LANES];
    double b_u[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_u[j * NHGEN_LANES + (ptrdiff_t)l] = u[i * u_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"eta", 6, "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot", "independent speeds, q' = S(q) eta"},
    {"u", 6, "u1,u2,u3,u4,u5,u6", "commanded speed accelerations eta'"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' + G'", 4, linearizing_torque_args_,
    1, {6, 1}, 6, 703,
};

const nhgen_kernel_meta *ur5_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * potential_energy: potential energy U(q) = -sum m g . p
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_potential_energy(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double g = _p[0 * _ld];
    /* Intermediate terms (6) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp8 = 177847350*nhgen_sin(wrist_1) - 15987592750;
    const double _tmp9 = 177847350*nhgen_cos(wrist_1);
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000.0)*g*(_tmp0*(_tmp2*_tmp9 + _tmp4*_tmp8 - 44329225000) + _tmp1*(_tmp2*_tmp8 - _tmp4*_tmp9) + 15151591301);
    /* Total ops: 22 */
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

void ur5_potential_energy(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_potential_energy(q, p, out);
}

void ur5_potential_energy_packed(const double *restrict in, double *restrict out)
{
    one_potential_energy(in + 0, in + 6, out);
}

void ur5_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_potential_energy(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta potential_energy_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta potential_energy_meta_ = {
    "potential_energy", "potential energy U(q) = -sum m g . p", 2, potential_energy_args_,
    0, {1, 1}, 1, 22,
};

const nhgen_kernel_meta *ur5_potential_energy_meta(void)
{
    return &potential_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * gravity: generalized gravity forces G(q) = dU/dq
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double g = _p[0 * _ld];
    /* Intermediate terms (14) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_sin(shoulder_lift);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = nhgen_sin(wrist_1);
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = _tmp0*_tmp1*_tmp8;
    const double _tmp10 = _tmp2*_tmp4*_tmp8;
    const double _tmp11 = _tmp5*_tmp6;
    const double _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9;
    const double _tmp13 = (1.0/200000000.0)*g;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[1] = _tmp13*(-886584500*_tmp0 + _tmp12);
    _blk_out[2] = _tmp12*_tmp13;
    _blk_out[3] = (3556947.0/200000000.0)*g*(_tmp10 + _tmp11 - _tmp7 + _tmp9);
    /* Total ops: 36 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void ur5_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_gravity(q, p, out);
}

void ur5_gravity_packed(const double *restrict in, double *restrict out)
{
    one_gravity(in + 0, in + 6, out);
}

void ur5_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta gravity_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta gravity_meta_ = {
    "gravity", "generalized gravity forces G(q) = dU/dq", 2, gravity_args_,
    1, {6, 1}, 6, 36,
};

const nhgen_kernel_meta *ur5_gravity_meta(void)
{
    return &gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_gravity: reduced gravity forces G' = S^T G
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double g = _p[0 * _ld];
    /* Intermediate terms (14) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_sin(shoulder_lift);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = nhgen_sin(wrist_1);
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = nhgen_cos(wrist_1);
    const double _tmp9 = _tmp0*_tmp1*_tmp8;
    const double _tmp10 = _tmp2*_tmp4*_tmp8;
    const double _tmp11 = _tmp5*_tmp6;
    const double _tmp12 = 3556947*_tmp10 + 3556947*_tmp11 + 319751855*_tmp3 - 319751855*_tmp5 - 3556947*_tmp7 + 3556947*_tmp9;
    const double _tmp13 = (1.0/200000000.0)*g;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[1] = _tmp13*(-886584500*_tmp0 + _tmp12);
    _blk_out[2] = _tmp12*_tmp13;
    _blk_out[3] = (3556947.0/200000000.0)*g*(_tmp10 + _tmp11 - _tmp7 + _tmp9);
    /* Total ops: 36 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void ur5_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_gravity(q, p, out);
}

void ur5_reduced_gravity_packed(const double *restrict in, double *restrict out)
{
    one_reduced_gravity(in + 0, in + 6, out);
}

void ur5_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_gravity_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta reduced_gravity_meta_ = {
    "reduced_gravity", "reduced gravity forces G' = S^T G", 2, reduced_gravity_args_,
    1, {6, 1}, 6, 36,
};

const nhgen_kernel_meta *ur5_reduced_gravity_meta(void)
{
    return &reduced_gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * posture_links: posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_posture_links(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double shoulder_pan = _q[0 * _ld];
    const double shoulder_lift = _q[1 * _ld];
    const double elbow = _q[2 * _ld];
    const double wrist_1 = _q[3 * _ld];
    const double wrist_2 = _q[4 * _ld];
    /* Intermediate terms (47) */
    const double _tmp0 = nhgen_sin(shoulder_pan);
    const double _tmp2 = nhgen_cos(shoulder_pan);
    const double _tmp4 = nhgen_cos(shoulder_lift);
    const double _tmp86 = (17.0/40.0)*_tmp4;
    const double _tmp6 = (323.0/20000.0)*_tmp0 - _tmp2*_tmp86;
    const double _tmp10 = _tmp0*_tmp86 + (323.0/20000.0)*_tmp2;
    const double _tmp11 = nhgen_sin(shoulder_lift);
    const double _tmp13 = (17.0/40.0)*_tmp11 - 89159.0/1000000.0;
    const double _tmp15 = nhgen_cos(elbow);
    const double _tmp16 = nhgen_sin(elbow);
    const double _tmp87 = _tmp11*_tmp16;
    const double _tmp60 = -_tmp15*_tmp4 + _tmp87;
    const double _tmp88 = (1569.0/4000.0)*_tmp60;
    const double _tmp21 = -_tmp2*_tmp88 - _tmp6;
    const double _tmp26 = -_tmp0*_tmp88 + _tmp10;
    const double _tmp89 = _tmp11*_tmp15;
    const double _tmp90 = _tmp16*_tmp4;
    const double _tmp91 = (1569.0/4000.0)*_tmp90;
    const double _tmp31 = _tmp13 + (1569.0/4000.0)*_tmp89 + _tmp91;
    const double _tmp77 = 1700*_tmp4 - 1569*_tmp60;
    const double _tmp92 = (2183.0/20000.0)*_tmp0;
    const double _tmp93 = (1.0/4000.0)*_tmp77;
    const double _tmp34 = -_tmp2*_tmp93 + _tmp92;
    const double _tmp36 = _tmp0*_tmp93 + (2183.0/20000.0)*_tmp2;
    const double _tmp39 = nhgen_sin(wrist_1);
    const double _tmp66 = _tmp89 + _tmp90;
    const double _tmp42 = nhgen_cos(wrist_1);
    const double _tmp69 = 1569*_tmp15 + 1700;
    const double _tmp94 = _tmp39*_tmp60;
    const double _tmp104 = _tmp42*_tmp66;
    const double _tmp79 = 1893*_tmp104 - 1893*_tmp94;
    const double _tmp44 = (1.0/20000.0)*_tmp2*(5*_tmp4*_tmp69 - _tmp79 - 7845*_tmp87) - _tmp92;
    const double _tmp80 = -_tmp104 + _tmp94;
    const double _tmp47 = (1893.0/20000.0)*_tmp0*_tmp80 + _tmp36;
    const double _tmp95 = _tmp39*_tmp66;
    const double _tmp96 = _tmp42*_tmp60;
    const double _tmp97 = (1893.0/20000.0)*_tmp95 + (1893.0/20000.0)*_tmp96;
    const double _tmp50 = -1.0/4000.0*_tmp11*_tmp69 - _tmp91 + _tmp97 + 89159.0/1000000.0;
    const double _tmp84 = nhgen_sin(wrist_2);
    const double _tmp85 = _tmp84*(_tmp95 + _tmp96);
    const double _tmp98 = nhgen_cos(wrist_2);
    const double _tmp99 = (823.0/10000.0)*_tmp0;
    const double _tmp53 = (1.0/20000.0)*_tmp2*(-_tmp79 - 1646*_tmp85) - _tmp34 - _tmp98*_tmp99;
    const double _tmp54 = (823.0/10000.0)*_tmp2*_tmp98 + _tmp47 - _tmp85*_tmp99;
    const double _tmp55 = -_tmp31 + (823.0/10000.0)*_tmp80*_tmp84 + _tmp97;
    const double _tmp101 = -2717.0/20000.0*_tmp0;
    const double _tmp102 = (2717.0/20000.0)*_tmp2;
    /* Outputs */
    double _blk_out[60] = {0.0};
    _blk_out[5] = 89159.0/1000000.0;
    _blk_out[8] = 89159.0/1000000.0;
    _blk_out[9] = _tmp101;
    _blk_out[10] = _tmp102;
    _blk_out[11] = 89159.0/1000000.0;
    _blk_out[12] = _tmp101;
    _blk_out[13] = _tmp102;
    _blk_out[14] = 89159.0/1000000.0;
    _blk_out[15] = -_tmp6;
    _blk_out[16] = _tmp10;
    _blk_out[17] = -_tmp13;
    _blk_out[18] = -_tmp6;
    _blk_out[19] = _tmp10;
    _blk_out[20] = -_tmp13;
    _blk_out[21] = _tmp21;
    _blk_out[22] = _tmp26;
    _blk_out[23] = -_tmp31;
    _blk_out[24] = _tmp21;
    _blk_out[25] = _tmp26;
    _blk_out[26] = -_tmp31;
    _blk_out[27] = -_tmp34;
    _blk_out[28] = _tmp36;
    _blk_out[29] = -_tmp31;
    _blk_out[30] = -_tmp34;
    _blk_out[31] = _tmp36;
    _blk_out[32] = -_tmp31;
    _blk_out[33] = _tmp44;
    _blk_out[34] = _tmp47;
    _blk_out[35] = _tmp50;
    _blk_out[36] = _tmp44;
    _blk_out[37] = _tmp47;
    _blk_out[38] = _tmp50;
    _blk_out[39] = _tmp53;
    _blk_out[40] = _tmp54;
    _blk_out[41] = _tmp55;
    _blk_out[48] = _tmp44;
    _blk_out[49] = _tmp47;
    _blk_out[50] = _tmp50;
    _blk_out[51] = _tmp53;
    _blk_out[52] = _tmp54;
    _blk_out[53] = _tmp55;
    /* Total ops: 130 */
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

void ur5_posture_links(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_posture_links(q, p, out);
}

void ur5_posture_links_packed(const double *restrict in, double *restrict out)
{
    one_posture_links(in + 0, in + 6, out);
}

void ur5_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[1 * NHGEN_LANES];
    double b_out[60 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 1; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_posture_links(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 60; ++j)
                out[(i0 + l) * 60 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta posture_links_args_[] = {
    {"q", 6, "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3", "generalized coordinates"},
    {"p", 1, "g", "model parameters"},
};

static const nhgen_kernel_meta posture_links_meta_ = {
    "posture_links", "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", 2, posture_links_args_,
    1, {60, 1}, 60, 130,
};

const nhgen_kernel_meta *ur5_posture_links_meta(void)
{
    return &posture_links_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[UR5_N_KERNELS] = {
    &mass_matrix_meta_,
    &bias_meta_,
    &input_matrix_meta_,
    &null_space_meta_,
    &reduced_mass_matrix_meta_,
    &reduced_bias_meta_,
    &kinetic_energy_meta_,
    &forward_dynamics_meta_,
    &linearizing_torque_meta_,
    &potential_energy_meta_,
    &gravity_meta_,
    &reduced_gravity_meta_,
    &posture_links_meta_,
};

const nhgen_kernel_meta *ur5_kernel_meta(size_t i)
{
    return i < UR5_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[UR5_NP] = {
    9.81, /* g [m/s^2] */
};

static const nhgen_model_meta model_meta_ = {
    "ur5", UR5_NQ, UR5_NETA, UR5_NTAU, UR5_NP, UR5_N_KERNELS,
    "shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3",
    "shoulder_pan_dot,shoulder_lift_dot,elbow_dot,wrist_1_dot,wrist_2_dot,wrist_3_dot",
    "tau_shoulder_pan,tau_shoulder_lift,tau_elbow,tau_wrist_1,tau_wrist_2,tau_wrist_3",
    "g",
    defaults_,
};

const nhgen_model_meta *ur5_model_meta(void)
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
    enum { NX = UR5_NX * 1, Q = UR5_NQ * 1 };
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
    enum { NX = UR5_NX * NHGEN_LANES, Q = UR5_NQ * NHGEN_LANES };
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

size_t ur5_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[UR5_NX];
    for (ptrdiff_t j = 0; j < UR5_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < UR5_NETA; ++j)
        x[UR5_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, UR5_NX))
            return k;
        for (ptrdiff_t j = 0; j < UR5_NX; ++j)
            out[(ptrdiff_t)k * UR5_NX + j] = x[j];
    }
    return nsteps;
}

void ur5_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[UR5_NX * NHGEN_LANES], b_tau[UR5_NTAU * NHGEN_LANES];
    double b_p[UR5_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < UR5_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < UR5_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < UR5_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < UR5_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * UR5_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < UR5_NX; ++j)
                x_final[(i0 + l) * UR5_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}
