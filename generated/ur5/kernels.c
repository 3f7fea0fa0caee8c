// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:39bdfda40a4d81e38d705e2d2d2172972fa96706391921e6a7dd09c7fe3fc89a
// content:  sha256:1ad5beb0d009d7c5622d95320ab7ea2692b96b90f89f3dc00225d0918f03c93b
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
    /* Intermediate terms (62) */
    const double _tmp0 = nhgen_sin(wrist_3);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = (83427634273.0/5000000000000.0)*_tmp1;
    const double _tmp3 = nhgen_sin(elbow);
    const double _tmp4 = (_tmp3*_tmp3);
    const double _tmp5 = nhgen_sin(shoulder_lift);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp7 = nhgen_sin(wrist_1);
    const double _tmp8 = (_tmp7*_tmp7);
    const double _tmp9 = nhgen_cos(elbow);
    const double _tmp10 = nhgen_cos(wrist_1);
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = _tmp11*_tmp5;
    const double _tmp13 = _tmp12*_tmp3;
    const double _tmp14 = _tmp4*_tmp6;
    const double _tmp15 = _tmp14*_tmp7;
    const double _tmp16 = _tmp10*_tmp3;
    const double _tmp17 = _tmp10*_tmp12;
    const double _tmp18 = (83427634273.0/1250000000000.0)*_tmp1;
    const double _tmp19 = _tmp18*_tmp8;
    const double _tmp20 = nhgen_sin(wrist_2);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp22 = _tmp2*_tmp21;
    const double _tmp23 = _tmp14*_tmp8;
    const double _tmp24 = _tmp13*_tmp9;
    const double _tmp25 = _tmp7*_tmp9;
    const double _tmp26 = _tmp16*_tmp25;
    const double _tmp27 = _tmp17*_tmp7;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = nhgen_cos(wrist_3);
    const double _tmp30 = _tmp0*_tmp28*_tmp29;
    const double _tmp31 = (83427634273.0/2500000000000.0)*_tmp30;
    const double _tmp32 = _tmp3*_tmp9;
    const double _tmp33 = (83427634273.0/625000000000.0)*_tmp1;
    const double _tmp34 = (83427634273.0/2500000000000.0)*_tmp1*_tmp21;
    const double _tmp35 = (83427634273.0/625000000000.0)*_tmp30;
    const double _tmp36 = _tmp35*_tmp8;
    const double _tmp37 = (5580849843.0/400000000000.0)*_tmp7;
    const double _tmp38 = (60468099.0/4000000000.0)*_tmp16 + (60468099.0/4000000000.0)*_tmp25 + _tmp37 - 1087156307.0/800000000.0*_tmp9;
    const double _tmp39 = elbow + shoulder_lift;
    const double _tmp40 = _tmp39 + wrist_1;
    const double _tmp41 = nhgen_sin(_tmp40);
    const double _tmp42 = (83427634273.0/20000000000000.0)*_tmp41*nhgen_sin(2*wrist_2);
    const double _tmp43 = 2*wrist_3;
    const double _tmp44 = nhgen_cos(_tmp43);
    const double _tmp45 = nhgen_cos(_tmp40);
    const double _tmp46 = nhgen_sin(_tmp43);
    const double _tmp47 = _tmp20*_tmp46;
    const double _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1.0/20000000000000.0)*_tmp45*(38824076505 - 166855268546*_tmp47);
    const double _tmp49 = _tmp48 + (61714095293.0/800000000000.0)*nhgen_sin(_tmp39);
    const double _tmp50 = _tmp49 + (3267993671.0/8000000000.0)*_tmp5;
    const double _tmp51 = (83427634273.0/10000000000000.0)*_tmp28*_tmp41*_tmp46 - 1.0/10000000000000.0*_tmp45*(83427634273*_tmp44 + 2448992365727);
    const double _tmp52 = -85682365727.0/5000000000000.0*_tmp20*_tmp41;
    const double _tmp53 = -83427634273.0/5000000000000.0*_tmp1*_tmp21;
    const double _tmp54 = (60468099.0/8000000000.0)*_tmp16 + (60468099.0/8000000000.0)*_tmp25 + _tmp53;
    const double _tmp55 = -_tmp37 - _tmp54 + (1087156307.0/1600000000.0)*_tmp9 + 8368172610499.0/10000000000000.0;
    const double _tmp56 = (5580849843.0/800000000000.0)*_tmp7;
    const double _tmp57 = -_tmp54 - _tmp56 + 4823306187503.0/20000000000000.0;
    const double _tmp58 = (83427634273.0/10000000000000.0)*_tmp47;
    const double _tmp59 = (85682365727.0/5000000000000.0)*_tmp28;
    const double _tmp60 = _tmp22 + 4823306187503.0/20000000000000.0;
    const double _tmp61 = -_tmp56 + _tmp60;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (83427634273.0/625000000000.0)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273.0/1250000000000.0)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273.0/625000000000.0)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp4 + (83427634273.0/2500000000000.0)*_tmp1*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp8 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843.0/200000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843.0/200000000000.0)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099.0/4000000000.0)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843.0/200000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099.0/4000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497.0/5000000000000.0)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307.0/800000000.0*_tmp13 - _tmp14*_tmp18 - 5580849843.0/200000000000.0*_tmp15 - 5580849843.0/400000000000.0*_tmp16*_tmp9 - 60468099.0/4000000000.0*_tmp17*_tmp9 - 5580849843.0/400000000000.0*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497.0/5000000000000.0*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749.0/1250000000000.0*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497.0/10000000000000.0*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497.0/10000000000000.0*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749.0/1250000000000.0)*_tmp4*_tmp6 + (5580849843.0/400000000000.0)*_tmp4*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp4*_tmp8 - 2057634105749.0/2500000000000.0*_tmp4 + (60468099.0/4000000000.0)*_tmp6*_tmp7*_tmp9 + (5580849843.0/400000000000.0)*_tmp6*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp6*_tmp8 - 1087156307.0/800000000.0*_tmp6*_tmp9 - 3222591475887.0/1250000000000.0*_tmp6 - 4629933812497.0/20000000000000.0*_tmp8 + 1207067321011.0/400000000000.0;
    _blk_out[1] = _tmp50;
    _blk_out[2] = _tmp49;
    _blk_out[3] = _tmp48;
    _blk_out[4] = _tmp51;
    _blk_out[5] = _tmp52;
    _blk_out[6] = _tmp50;
    _blk_out[7] = -_tmp38 - _tmp53 + 26069441994599.0/10000000000000.0;
    _blk_out[8] = _tmp55;
    _blk_out[9] = _tmp57;
    _blk_out[10] = _tmp58;
    _blk_out[11] = _tmp59;
    _blk_out[12] = _tmp49;
    _blk_out[13] = _tmp55;
    _blk_out[14] = _tmp22 - _tmp37 + 8368172610499.0/10000000000000.0;
    _blk_out[15] = _tmp61;
    _blk_out[16] = _tmp58;
    _blk_out[17] = _tmp59;
    _blk_out[18] = _tmp48;
    _blk_out[19] = _tmp57;
    _blk_out[20] = _tmp61;
    _blk_out[21] = _tmp60;
    _blk_out[22] = _tmp58;
    _blk_out[23] = _tmp59;
    _blk_out[24] = _tmp51;
    _blk_out[25] = _tmp58;
    _blk_out[26] = _tmp58;
    _blk_out[27] = _tmp58;
    _blk_out[28] = (83427634273.0/5000000000000.0)*(_tmp29*_tmp29) + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp52;
    _blk_out[31] = _tmp59;
    _blk_out[32] = _tmp59;
    _blk_out[33] = _tmp59;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 446 */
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
    2, {6, 6}, 36, 446,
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
    /* Intermediate terms (197) */
    const double _tmp0 = elbow + wrist_1;
    const double _tmp1 = _tmp0 + shoulder_lift;
    const double _tmp2 = nhgen_sin(_tmp1);
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = 2*wrist_3;
    const double _tmp5 = nhgen_sin(_tmp4);
    const double _tmp6 = (83427634273.0/10000000000000.0)*_tmp5*(wrist_2_dot*wrist_2_dot);
    const double _tmp7 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp8 = 2*wrist_2;
    const double _tmp9 = nhgen_cos(_tmp4);
    const double _tmp10 = 83427634273*_tmp9;
    const double _tmp11 = _tmp10*nhgen_cos(_tmp8);
    const double _tmp12 = wrist_2 + wrist_3;
    const double _tmp13 = wrist_2 - wrist_3;
    const double _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*nhgen_cos(_tmp12)*nhgen_cos(_tmp13) + 2448992365727);
    const double _tmp15 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp16 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp17 = nhgen_sin(_tmp8);
    const double _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5;
    const double _tmp19 = -_tmp18;
    const double _tmp20 = nhgen_cos(_tmp1);
    const double _tmp21 = 2*_tmp20*_tmp3;
    const double _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727));
    const double _tmp23 = nhgen_cos(wrist_2);
    const double _tmp24 = _tmp2*_tmp23;
    const double _tmp25 = 85682365727*_tmp24;
    const double _tmp26 = 83427634273*_tmp20;
    const double _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5;
    const double _tmp28 = wrist_2_dot*wrist_3_dot;
    const double _tmp29 = 166855268546*_tmp5;
    const double _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505);
    const double _tmp31 = _tmp30*wrist_1_dot;
    const double _tmp32 = (wrist_1_dot*wrist_1_dot);
    const double _tmp33 = nhgen_cos(elbow);
    const double _tmp34 = nhgen_cos(shoulder_lift);
    const double _tmp35 = nhgen_cos(wrist_1);
    const double _tmp36 = nhgen_sin(wrist_3);
    const double _tmp37 = (_tmp36*_tmp36);
    const double _tmp38 = 333710537092*_tmp37;
    const double _tmp39 = _tmp23*_tmp3;
    const double _tmp40 = _tmp38*_tmp39;
    const double _tmp41 = _tmp35*_tmp40;
    const double _tmp42 = nhgen_cos(wrist_3);
    const double _tmp43 = _tmp36*_tmp42;
    const double _tmp44 = 333710537092*_tmp43;
    const double _tmp45 = _tmp3*_tmp44;
    const double _tmp46 = nhgen_sin(wrist_1);
    const double _tmp47 = _tmp34*_tmp46;
    const double _tmp48 = nhgen_sin(shoulder_lift);
    const double _tmp49 = 38824076505*_tmp35;
    const double _tmp50 = nhgen_sin(elbow);
    const double _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48);
    const double _tmp52 = (elbow_dot*elbow_dot);
    const double _tmp53 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp54 = (_tmp50*_tmp50);
    const double _tmp55 = _tmp23*_tmp36;
    const double _tmp56 = _tmp54*_tmp55;
    const double _tmp57 = (_tmp48*_tmp48);
    const double _tmp58 = (_tmp46*_tmp46);
    const double _tmp59 = _tmp33*_tmp50;
    const double _tmp60 = _tmp42*_tmp59;
    const double _tmp61 = 2*_tmp57;
    const double _tmp62 = 2*_tmp58;
    const double _tmp63 = _tmp34*_tmp48;
    const double _tmp64 = _tmp42*_tmp63;
    const double _tmp65 = 2*_tmp54;
    const double _tmp66 = _tmp35*_tmp46;
    const double _tmp67 = _tmp42*_tmp66;
    const double _tmp68 = _tmp23*_tmp59;
    const double _tmp69 = _tmp63*_tmp68;
    const double _tmp70 = 2*_tmp36;
    const double _tmp71 = _tmp66*_tmp68;
    const double _tmp72 = _tmp47*_tmp48;
    const double _tmp73 = _tmp35*_tmp72;
    const double _tmp74 = _tmp57*_tmp58;
    const double _tmp75 = 4*_tmp74;
    const double _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71;
    const double _tmp77 = shoulder_pan_dot*wrist_2_dot;
    const double _tmp78 = _tmp3*_tmp36;
    const double _tmp79 = _tmp23*_tmp63;
    const double _tmp80 = _tmp23*_tmp66;
    const double _tmp81 = (_tmp3*_tmp3);
    const double _tmp82 = _tmp43*_tmp81;
    const double _tmp83 = _tmp58*_tmp82;
    const double _tmp84 = _tmp54*_tmp57;
    const double _tmp85 = 4*_tmp43;
    const double _tmp86 = _tmp43*_tmp54;
    const double _tmp87 = _tmp58*_tmp86;
    const double _tmp88 = 4*_tmp37;
    const double _tmp89 = _tmp57*_tmp68;
    const double _tmp90 = 4*_tmp58;
    const double _tmp91 = _tmp37*_tmp90;
    const double _tmp92 = _tmp54*_tmp79;
    const double _tmp93 = 4*_tmp80;
    const double _tmp94 = _tmp37*_tmp93;
    const double _tmp95 = _tmp59*_tmp63;
    const double _tmp96 = 8*_tmp43;
    const double _tmp97 = 2*_tmp43*_tmp81;
    const double _tmp98 = _tmp57*_tmp59;
    const double _tmp99 = _tmp54*_tmp72;
    const double _tmp100 = _tmp35*_tmp99;
    const double _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97;
    const double _tmp102 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp103 = 139521246075*_tmp35;
    const double _tmp104 = 279042492150*_tmp35;
    const double _tmp105 = _tmp104*_tmp54;
    const double _tmp106 = _tmp46*_tmp59;
    const double _tmp107 = _tmp54*_tmp63;
    const double _tmp108 = 279042492150*_tmp72;
    const double _tmp109 = 279042492150*_tmp106;
    const double _tmp110 = _tmp46*_tmp50;
    const double _tmp111 = 151170247500*_tmp110;
    const double _tmp112 = _tmp33*_tmp35;
    const double _tmp113 = 151170247500*_tmp112;
    const double _tmp114 = _tmp33*_tmp72;
    const double _tmp115 = _tmp35*_tmp50*_tmp63;
    const double _tmp116 = 667421074184*_tmp37;
    const double _tmp117 = _tmp116*_tmp59;
    const double _tmp118 = _tmp116*_tmp63;
    const double _tmp119 = _tmp116*_tmp66;
    const double _tmp120 = 9259867624994*_tmp66;
    const double _tmp121 = 9259867624994*_tmp58;
    const double _tmp122 = _tmp66*_tmp84;
    const double _tmp123 = 18519735249988*_tmp58;
    const double _tmp124 = 1334842148368*_tmp37;
    const double _tmp125 = _tmp107*_tmp124;
    const double _tmp126 = _tmp124*_tmp66;
    const double _tmp127 = _tmp124*_tmp98;
    const double _tmp128 = _tmp124*_tmp58;
    const double _tmp129 = _tmp38*_tmp81;
    const double _tmp130 = 667421074184*_tmp23;
    const double _tmp131 = _tmp130*_tmp43;
    const double _tmp132 = 1334842148368*_tmp23;
    const double _tmp133 = _tmp43*_tmp84;
    const double _tmp134 = _tmp132*_tmp43;
    const double _tmp135 = _tmp54*_tmp81;
    const double _tmp136 = _tmp57*_tmp81;
    const double _tmp137 = _tmp58*_tmp81;
    const double _tmp138 = 2669684296736*_tmp37;
    const double _tmp139 = _tmp138*_tmp58;
    const double _tmp140 = _tmp124*_tmp81;
    const double _tmp141 = 2669684296736*_tmp23;
    const double _tmp142 = _tmp59*_tmp73;
    const double _tmp143 = 1334842148368*_tmp43;
    const double _tmp144 = 2669684296736*_tmp43;
    const double _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66;
    const double _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145;
    const double _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98;
    const double _tmp148 = _tmp16*shoulder_pan_dot;
    const double _tmp149 = 13589453837500*_tmp50;
    const double _tmp150 = _tmp33*_tmp63;
    const double _tmp151 = 558084984300*_tmp35;
    const double _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99;
    const double _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63;
    const double _tmp154 = _tmp7*shoulder_pan_dot;
    const double _tmp155 = 302340495000*_tmp57;
    const double _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63;
    const double _tmp157 = _tmp15*shoulder_pan_dot;
    const double _tmp158 = nhgen_cos(_tmp0);
    const double _tmp159 = 1700*_tmp158 + 1569*_tmp35;
    const double _tmp160 = (3556947.0/800000000000.0)*_tmp159;
    const double _tmp161 = 3556947*_tmp158 + 319751855*_tmp50;
    const double _tmp162 = (17.0/8000000000.0)*_tmp161;
    const double _tmp163 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp164 = (1.0/20000000000000.0)*_tmp163;
    const double _tmp165 = elbow_dot*wrist_1_dot;
    const double _tmp166 = (3556947.0/400000000000.0)*_tmp159;
    const double _tmp167 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp168 = elbow_dot*shoulder_lift_dot;
    const double _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*nhgen_sin(_tmp12)*nhgen_sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29;
    const double _tmp170 = _tmp10 - 85682365727;
    const double _tmp171 = (_tmp42*_tmp42);
    const double _tmp172 = 83427634273*_tmp171;
    const double _tmp173 = (1.0/2500000000000.0)*_tmp3;
    const double _tmp174 = (83427634273.0/2500000000000.0)*elbow_dot;
    const double _tmp175 = _tmp37*_tmp39*wrist_2_dot;
    const double _tmp176 = _tmp82*wrist_3_dot;
    const double _tmp177 = (83427634273.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp178 = (83427634273.0/2500000000000.0)*wrist_1_dot;
    const double _tmp179 = (1.0/10000000000000.0)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1.0/10000000000000.0*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6;
    const double _tmp180 = (5580849843.0/800000000000.0)*_tmp35;
    const double _tmp181 = (5580849843.0/400000000000.0)*_tmp35;
    const double _tmp182 = _tmp173*elbow_dot;
    const double _tmp183 = wrist_3_dot*(_tmp172 + 1127365727);
    const double _tmp184 = _tmp173*_tmp183;
    const double _tmp185 = _tmp39*(_tmp171 - 1);
    const double _tmp186 = (83427634273.0/2500000000000.0)*_tmp185;
    const double _tmp187 = (83427634273.0/5000000000000.0)*_tmp52;
    const double _tmp188 = (83427634273.0/5000000000000.0)*_tmp185;
    const double _tmp189 = (1.0/5000000000000.0)*_tmp25 + (1.0/5000000000000.0)*_tmp27;
    const double _tmp190 = (83427634273.0/5000000000000.0)*_tmp163;
    const double _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000);
    const double _tmp192 = _tmp173*_tmp191;
    const double _tmp193 = _tmp43*((_tmp23*_tmp23) - 1);
    const double _tmp194 = (83427634273.0/2500000000000.0)*_tmp193;
    const double _tmp195 = (83427634273.0/5000000000000.0)*_tmp193;
    const double _tmp196 = _tmp170*_tmp21 + _tmp19;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = -83427634273.0/2500000000000.0*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1.0/5000000000000.0)*_tmp28*(-_tmp25 + _tmp27) + (1.0/20000000000000.0)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1.0/20000000000000.0)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1.0/20000000000000.0)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273.0/2500000000000.0*_tmp76*_tmp77*_tmp78;
    _blk_out[1] = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17.0/4000000000.0*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179;
    _blk_out[2] = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32;
    _blk_out[3] = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52;
    _blk_out[4] = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273.0/5000000000000.0*_tmp28*_tmp5;
    _blk_out[5] = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6;
    /* Total ops: 938 */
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
    1, {6, 1}, 6, 938,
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
    /* Intermediate terms (62) */
    const double _tmp0 = nhgen_sin(wrist_3);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = (83427634273.0/5000000000000.0)*_tmp1;
    const double _tmp3 = nhgen_sin(elbow);
    const double _tmp4 = (_tmp3*_tmp3);
    const double _tmp5 = nhgen_sin(shoulder_lift);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp7 = nhgen_sin(wrist_1);
    const double _tmp8 = (_tmp7*_tmp7);
    const double _tmp9 = nhgen_cos(elbow);
    const double _tmp10 = nhgen_cos(wrist_1);
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = _tmp11*_tmp5;
    const double _tmp13 = _tmp12*_tmp3;
    const double _tmp14 = _tmp4*_tmp6;
    const double _tmp15 = _tmp14*_tmp7;
    const double _tmp16 = _tmp10*_tmp3;
    const double _tmp17 = _tmp10*_tmp12;
    const double _tmp18 = (83427634273.0/1250000000000.0)*_tmp1;
    const double _tmp19 = _tmp18*_tmp8;
    const double _tmp20 = nhgen_sin(wrist_2);
    const double _tmp21 = (_tmp20*_tmp20);
    const double _tmp22 = _tmp2*_tmp21;
    const double _tmp23 = _tmp14*_tmp8;
    const double _tmp24 = _tmp13*_tmp9;
    const double _tmp25 = _tmp7*_tmp9;
    const double _tmp26 = _tmp16*_tmp25;
    const double _tmp27 = _tmp17*_tmp7;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = nhgen_cos(wrist_3);
    const double _tmp30 = _tmp0*_tmp28*_tmp29;
    const double _tmp31 = (83427634273.0/2500000000000.0)*_tmp30;
    const double _tmp32 = _tmp3*_tmp9;
    const double _tmp33 = (83427634273.0/625000000000.0)*_tmp1;
    const double _tmp34 = (83427634273.0/2500000000000.0)*_tmp1*_tmp21;
    const double _tmp35 = (83427634273.0/625000000000.0)*_tmp30;
    const double _tmp36 = _tmp35*_tmp8;
    const double _tmp37 = (5580849843.0/400000000000.0)*_tmp7;
    const double _tmp38 = (60468099.0/4000000000.0)*_tmp16 + (60468099.0/4000000000.0)*_tmp25 + _tmp37 - 1087156307.0/800000000.0*_tmp9;
    const double _tmp39 = elbow + shoulder_lift;
    const double _tmp40 = _tmp39 + wrist_1;
    const double _tmp41 = nhgen_sin(_tmp40);
    const double _tmp42 = (83427634273.0/20000000000000.0)*_tmp41*nhgen_sin(2*wrist_2);
    const double _tmp43 = 2*wrist_3;
    const double _tmp44 = nhgen_cos(_tmp43);
    const double _tmp45 = nhgen_cos(_tmp40);
    const double _tmp46 = nhgen_sin(_tmp43);
    const double _tmp47 = _tmp20*_tmp46;
    const double _tmp48 = -_tmp42*_tmp44 + _tmp42 + (1.0/20000000000000.0)*_tmp45*(38824076505 - 166855268546*_tmp47);
    const double _tmp49 = _tmp48 + (61714095293.0/800000000000.0)*nhgen_sin(_tmp39);
    const double _tmp50 = _tmp49 + (3267993671.0/8000000000.0)*_tmp5;
    const double _tmp51 = (83427634273.0/10000000000000.0)*_tmp28*_tmp41*_tmp46 - 1.0/10000000000000.0*_tmp45*(83427634273*_tmp44 + 2448992365727);
    const double _tmp52 = -85682365727.0/5000000000000.0*_tmp20*_tmp41;
    const double _tmp53 = -83427634273.0/5000000000000.0*_tmp1*_tmp21;
    const double _tmp54 = (60468099.0/8000000000.0)*_tmp16 + (60468099.0/8000000000.0)*_tmp25 + _tmp53;
    const double _tmp55 = -_tmp37 - _tmp54 + (1087156307.0/1600000000.0)*_tmp9 + 8368172610499.0/10000000000000.0;
    const double _tmp56 = (5580849843.0/800000000000.0)*_tmp7;
    const double _tmp57 = -_tmp54 - _tmp56 + 4823306187503.0/20000000000000.0;
    const double _tmp58 = (83427634273.0/10000000000000.0)*_tmp47;
    const double _tmp59 = (85682365727.0/5000000000000.0)*_tmp28;
    const double _tmp60 = _tmp22 + 4823306187503.0/20000000000000.0;
    const double _tmp61 = -_tmp56 + _tmp60;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (83427634273.0/625000000000.0)*_tmp0*_tmp10*_tmp11*_tmp28*_tmp29*_tmp3*_tmp5*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp4*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp28*_tmp29*_tmp6*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp4*_tmp5 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp28*_tmp29*_tmp5*_tmp8 + (83427634273.0/1250000000000.0)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp6*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp28*_tmp29*_tmp3*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp21*_tmp4*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp21*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp21*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp4*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp4*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp21*_tmp6*_tmp8 + (83427634273.0/625000000000.0)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp4 + (83427634273.0/2500000000000.0)*_tmp1*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp8 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843.0/200000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5 - _tmp10*_tmp15*_tmp35 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843.0/200000000000.0)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099.0/4000000000.0)*_tmp10*_tmp3*_tmp6 - _tmp10*_tmp31*_tmp7 + (5580849843.0/200000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099.0/4000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497.0/5000000000000.0)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp31 - _tmp12*_tmp36*_tmp4 - 1087156307.0/800000000.0*_tmp13 - _tmp14*_tmp18 - 5580849843.0/200000000000.0*_tmp15 - 5580849843.0/400000000000.0*_tmp16*_tmp9 - 60468099.0/4000000000.0*_tmp17*_tmp9 - 5580849843.0/400000000000.0*_tmp17 - _tmp18*_tmp21*_tmp23 - _tmp19*_tmp4 - _tmp19*_tmp6 - _tmp2 - _tmp22*_tmp4 - _tmp22*_tmp6 - _tmp22*_tmp8 - 4629933812497.0/5000000000000.0*_tmp23 - _tmp24*_tmp33*_tmp8 - _tmp24*_tmp34 - 2057634105749.0/1250000000000.0*_tmp24 - _tmp26*_tmp33*_tmp6 - _tmp26*_tmp34 - 4629933812497.0/10000000000000.0*_tmp26 - _tmp27*_tmp33*_tmp4 - _tmp27*_tmp34 - 4629933812497.0/10000000000000.0*_tmp27 - _tmp31*_tmp32 - _tmp32*_tmp36*_tmp6 - _tmp38 + (2057634105749.0/1250000000000.0)*_tmp4*_tmp6 + (5580849843.0/400000000000.0)*_tmp4*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp4*_tmp8 - 2057634105749.0/2500000000000.0*_tmp4 + (60468099.0/4000000000.0)*_tmp6*_tmp7*_tmp9 + (5580849843.0/400000000000.0)*_tmp6*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp6*_tmp8 - 1087156307.0/800000000.0*_tmp6*_tmp9 - 3222591475887.0/1250000000000.0*_tmp6 - 4629933812497.0/20000000000000.0*_tmp8 + 1207067321011.0/400000000000.0;
    _blk_out[1] = _tmp50;
    _blk_out[2] = _tmp49;
    _blk_out[3] = _tmp48;
    _blk_out[4] = _tmp51;
    _blk_out[5] = _tmp52;
    _blk_out[6] = _tmp50;
    _blk_out[7] = -_tmp38 - _tmp53 + 26069441994599.0/10000000000000.0;
    _blk_out[8] = _tmp55;
    _blk_out[9] = _tmp57;
    _blk_out[10] = _tmp58;
    _blk_out[11] = _tmp59;
    _blk_out[12] = _tmp49;
    _blk_out[13] = _tmp55;
    _blk_out[14] = _tmp22 - _tmp37 + 8368172610499.0/10000000000000.0;
    _blk_out[15] = _tmp61;
    _blk_out[16] = _tmp58;
    _blk_out[17] = _tmp59;
    _blk_out[18] = _tmp48;
    _blk_out[19] = _tmp57;
    _blk_out[20] = _tmp61;
    _blk_out[21] = _tmp60;
    _blk_out[22] = _tmp58;
    _blk_out[23] = _tmp59;
    _blk_out[24] = _tmp51;
    _blk_out[25] = _tmp58;
    _blk_out[26] = _tmp58;
    _blk_out[27] = _tmp58;
    _blk_out[28] = (83427634273.0/5000000000000.0)*(_tmp29*_tmp29) + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp52;
    _blk_out[31] = _tmp59;
    _blk_out[32] = _tmp59;
    _blk_out[33] = _tmp59;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 446 */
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
    2, {6, 6}, 36, 446,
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
    /* Intermediate terms (197) */
    const double _tmp0 = elbow + wrist_1;
    const double _tmp1 = _tmp0 + shoulder_lift;
    const double _tmp2 = nhgen_sin(_tmp1);
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = 2*wrist_3;
    const double _tmp5 = nhgen_sin(_tmp4);
    const double _tmp6 = (83427634273.0/10000000000000.0)*_tmp5*(wrist_2_dot*wrist_2_dot);
    const double _tmp7 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp8 = 2*wrist_2;
    const double _tmp9 = nhgen_cos(_tmp4);
    const double _tmp10 = 83427634273*_tmp9;
    const double _tmp11 = _tmp10*nhgen_cos(_tmp8);
    const double _tmp12 = wrist_2 + wrist_3;
    const double _tmp13 = wrist_2 - wrist_3;
    const double _tmp14 = _tmp2*wrist_2_dot*(-_tmp11 + 166855268546*nhgen_cos(_tmp12)*nhgen_cos(_tmp13) + 2448992365727);
    const double _tmp15 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp16 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp17 = nhgen_sin(_tmp8);
    const double _tmp18 = 83427634273*_tmp17*_tmp2*_tmp5;
    const double _tmp19 = -_tmp18;
    const double _tmp20 = nhgen_cos(_tmp1);
    const double _tmp21 = 2*_tmp20*_tmp3;
    const double _tmp22 = wrist_3_dot*(-_tmp19 - _tmp21*(_tmp10 + 85682365727));
    const double _tmp23 = nhgen_cos(wrist_2);
    const double _tmp24 = _tmp2*_tmp23;
    const double _tmp25 = 85682365727*_tmp24;
    const double _tmp26 = 83427634273*_tmp20;
    const double _tmp27 = _tmp10*_tmp24 + _tmp26*_tmp5;
    const double _tmp28 = wrist_2_dot*wrist_3_dot;
    const double _tmp29 = 166855268546*_tmp5;
    const double _tmp30 = _tmp17*_tmp26*(1 - _tmp9) + _tmp2*(_tmp29*_tmp3 - 38824076505);
    const double _tmp31 = _tmp30*wrist_1_dot;
    const double _tmp32 = (wrist_1_dot*wrist_1_dot);
    const double _tmp33 = nhgen_cos(elbow);
    const double _tmp34 = nhgen_cos(shoulder_lift);
    const double _tmp35 = nhgen_cos(wrist_1);
    const double _tmp36 = nhgen_sin(wrist_3);
    const double _tmp37 = (_tmp36*_tmp36);
    const double _tmp38 = 333710537092*_tmp37;
    const double _tmp39 = _tmp23*_tmp3;
    const double _tmp40 = _tmp38*_tmp39;
    const double _tmp41 = _tmp35*_tmp40;
    const double _tmp42 = nhgen_cos(wrist_3);
    const double _tmp43 = _tmp36*_tmp42;
    const double _tmp44 = 333710537092*_tmp43;
    const double _tmp45 = _tmp3*_tmp44;
    const double _tmp46 = nhgen_sin(wrist_1);
    const double _tmp47 = _tmp34*_tmp46;
    const double _tmp48 = nhgen_sin(shoulder_lift);
    const double _tmp49 = 38824076505*_tmp35;
    const double _tmp50 = nhgen_sin(elbow);
    const double _tmp51 = _tmp33*(_tmp34*_tmp41 + 1542852382325*_tmp34 + _tmp47*(_tmp45 - 38824076505) + _tmp48*(333710537092*_tmp3*_tmp35*_tmp36*_tmp42 - _tmp40*_tmp46 - _tmp49)) + _tmp50*(333710537092*_tmp3*_tmp34*_tmp35*_tmp36*_tmp42 - _tmp34*_tmp49 - _tmp40*_tmp47 - _tmp41*_tmp48 - _tmp45*_tmp46*_tmp48 + 38824076505*_tmp46*_tmp48 - 1542852382325*_tmp48);
    const double _tmp52 = (elbow_dot*elbow_dot);
    const double _tmp53 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp54 = (_tmp50*_tmp50);
    const double _tmp55 = _tmp23*_tmp36;
    const double _tmp56 = _tmp54*_tmp55;
    const double _tmp57 = (_tmp48*_tmp48);
    const double _tmp58 = (_tmp46*_tmp46);
    const double _tmp59 = _tmp33*_tmp50;
    const double _tmp60 = _tmp42*_tmp59;
    const double _tmp61 = 2*_tmp57;
    const double _tmp62 = 2*_tmp58;
    const double _tmp63 = _tmp34*_tmp48;
    const double _tmp64 = _tmp42*_tmp63;
    const double _tmp65 = 2*_tmp54;
    const double _tmp66 = _tmp35*_tmp46;
    const double _tmp67 = _tmp42*_tmp66;
    const double _tmp68 = _tmp23*_tmp59;
    const double _tmp69 = _tmp63*_tmp68;
    const double _tmp70 = 2*_tmp36;
    const double _tmp71 = _tmp66*_tmp68;
    const double _tmp72 = _tmp47*_tmp48;
    const double _tmp73 = _tmp35*_tmp72;
    const double _tmp74 = _tmp57*_tmp58;
    const double _tmp75 = 4*_tmp74;
    const double _tmp76 = -4*_tmp23*_tmp33*_tmp34*_tmp36*_tmp48*_tmp50*_tmp58 - 4*_tmp23*_tmp33*_tmp35*_tmp36*_tmp46*_tmp50*_tmp57 - 4*_tmp23*_tmp34*_tmp35*_tmp36*_tmp46*_tmp48*_tmp54 - 2*_tmp23*_tmp36*_tmp54*_tmp57 - 2*_tmp23*_tmp36*_tmp54*_tmp58 - 2*_tmp23*_tmp36*_tmp57*_tmp58 - 4*_tmp33*_tmp42*_tmp50*_tmp57*_tmp58 - _tmp33*_tmp42*_tmp50 - 4*_tmp34*_tmp42*_tmp48*_tmp54*_tmp58 - _tmp34*_tmp42*_tmp48 - 4*_tmp35*_tmp42*_tmp46*_tmp54*_tmp57 - _tmp35*_tmp42*_tmp46 + _tmp55*_tmp57 + _tmp55*_tmp58 + 2*_tmp55*_tmp73 + _tmp56*_tmp75 + _tmp56 + _tmp60*_tmp61 + _tmp60*_tmp62 + 4*_tmp60*_tmp73 + _tmp61*_tmp67 + _tmp62*_tmp64 + _tmp64*_tmp65 + _tmp65*_tmp67 + _tmp69*_tmp70 + _tmp70*_tmp71;
    const double _tmp77 = shoulder_pan_dot*wrist_2_dot;
    const double _tmp78 = _tmp3*_tmp36;
    const double _tmp79 = _tmp23*_tmp63;
    const double _tmp80 = _tmp23*_tmp66;
    const double _tmp81 = (_tmp3*_tmp3);
    const double _tmp82 = _tmp43*_tmp81;
    const double _tmp83 = _tmp58*_tmp82;
    const double _tmp84 = _tmp54*_tmp57;
    const double _tmp85 = 4*_tmp43;
    const double _tmp86 = _tmp43*_tmp54;
    const double _tmp87 = _tmp58*_tmp86;
    const double _tmp88 = 4*_tmp37;
    const double _tmp89 = _tmp57*_tmp68;
    const double _tmp90 = 4*_tmp58;
    const double _tmp91 = _tmp37*_tmp90;
    const double _tmp92 = _tmp54*_tmp79;
    const double _tmp93 = 4*_tmp80;
    const double _tmp94 = _tmp37*_tmp93;
    const double _tmp95 = _tmp59*_tmp63;
    const double _tmp96 = 8*_tmp43;
    const double _tmp97 = 2*_tmp43*_tmp81;
    const double _tmp98 = _tmp57*_tmp59;
    const double _tmp99 = _tmp54*_tmp72;
    const double _tmp100 = _tmp35*_tmp99;
    const double _tmp101 = _tmp100*_tmp96 - 4*_tmp23*_tmp33*_tmp34*_tmp35*_tmp46*_tmp48*_tmp50 - 8*_tmp23*_tmp33*_tmp37*_tmp50*_tmp57*_tmp58 - 2*_tmp23*_tmp33*_tmp37*_tmp50 - 2*_tmp23*_tmp33*_tmp50*_tmp57 - 2*_tmp23*_tmp33*_tmp50*_tmp58 - 8*_tmp23*_tmp34*_tmp37*_tmp48*_tmp54*_tmp58 - 2*_tmp23*_tmp34*_tmp37*_tmp48 - 2*_tmp23*_tmp34*_tmp48*_tmp54 - 2*_tmp23*_tmp34*_tmp48*_tmp58 - 8*_tmp23*_tmp35*_tmp37*_tmp46*_tmp54*_tmp57 - 2*_tmp23*_tmp35*_tmp37*_tmp46 - 2*_tmp23*_tmp35*_tmp46*_tmp54 - 2*_tmp23*_tmp35*_tmp46*_tmp57 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50*_tmp58*_tmp81 - 4*_tmp33*_tmp34*_tmp36*_tmp42*_tmp48*_tmp50 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50*_tmp57*_tmp81 - 4*_tmp33*_tmp35*_tmp36*_tmp42*_tmp46*_tmp50 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48*_tmp54*_tmp81 - 4*_tmp34*_tmp35*_tmp36*_tmp42*_tmp46*_tmp48 - 8*_tmp36*_tmp42*_tmp54*_tmp57*_tmp58 - 2*_tmp36*_tmp42*_tmp54*_tmp57*_tmp81 - 2*_tmp36*_tmp42*_tmp54*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp54 - 2*_tmp36*_tmp42*_tmp57*_tmp58*_tmp81 - 2*_tmp36*_tmp42*_tmp57 - 2*_tmp36*_tmp42*_tmp58 + 8*_tmp37*_tmp68*_tmp73 + _tmp43 + _tmp54*_tmp82 + _tmp54*_tmp94 + _tmp57*_tmp82 + _tmp57*_tmp94 + _tmp58*_tmp95*_tmp96 + _tmp59*_tmp66*_tmp97 + _tmp66*_tmp96*_tmp98 + _tmp68*_tmp75 + _tmp68*_tmp91 + _tmp68 + _tmp73*_tmp97 + _tmp74*_tmp85 + _tmp79*_tmp91 + _tmp79 + _tmp80 + 4*_tmp83*_tmp84 + _tmp83 + _tmp84*_tmp85 + _tmp84*_tmp93 + 4*_tmp87 + _tmp88*_tmp89 + _tmp88*_tmp92 + _tmp90*_tmp92 + _tmp95*_tmp97;
    const double _tmp102 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp103 = 139521246075*_tmp35;
    const double _tmp104 = 279042492150*_tmp35;
    const double _tmp105 = _tmp104*_tmp54;
    const double _tmp106 = _tmp46*_tmp59;
    const double _tmp107 = _tmp54*_tmp63;
    const double _tmp108 = 279042492150*_tmp72;
    const double _tmp109 = 279042492150*_tmp106;
    const double _tmp110 = _tmp46*_tmp50;
    const double _tmp111 = 151170247500*_tmp110;
    const double _tmp112 = _tmp33*_tmp35;
    const double _tmp113 = 151170247500*_tmp112;
    const double _tmp114 = _tmp33*_tmp72;
    const double _tmp115 = _tmp35*_tmp50*_tmp63;
    const double _tmp116 = 667421074184*_tmp37;
    const double _tmp117 = _tmp116*_tmp59;
    const double _tmp118 = _tmp116*_tmp63;
    const double _tmp119 = _tmp116*_tmp66;
    const double _tmp120 = 9259867624994*_tmp66;
    const double _tmp121 = 9259867624994*_tmp58;
    const double _tmp122 = _tmp66*_tmp84;
    const double _tmp123 = 18519735249988*_tmp58;
    const double _tmp124 = 1334842148368*_tmp37;
    const double _tmp125 = _tmp107*_tmp124;
    const double _tmp126 = _tmp124*_tmp66;
    const double _tmp127 = _tmp124*_tmp98;
    const double _tmp128 = _tmp124*_tmp58;
    const double _tmp129 = _tmp38*_tmp81;
    const double _tmp130 = 667421074184*_tmp23;
    const double _tmp131 = _tmp130*_tmp43;
    const double _tmp132 = 1334842148368*_tmp23;
    const double _tmp133 = _tmp43*_tmp84;
    const double _tmp134 = _tmp132*_tmp43;
    const double _tmp135 = _tmp54*_tmp81;
    const double _tmp136 = _tmp57*_tmp81;
    const double _tmp137 = _tmp58*_tmp81;
    const double _tmp138 = 2669684296736*_tmp37;
    const double _tmp139 = _tmp138*_tmp58;
    const double _tmp140 = _tmp124*_tmp81;
    const double _tmp141 = 2669684296736*_tmp23;
    const double _tmp142 = _tmp59*_tmp73;
    const double _tmp143 = 1334842148368*_tmp43;
    const double _tmp144 = 2669684296736*_tmp43;
    const double _tmp145 = -_tmp100*_tmp141*_tmp43 - _tmp103 - _tmp107*_tmp123 + _tmp107*_tmp139 + _tmp111 - _tmp113 + _tmp117*_tmp136 + _tmp117*_tmp137 + _tmp117 + _tmp118*_tmp135 + _tmp118*_tmp137 + _tmp118 + _tmp119*_tmp135 + _tmp119*_tmp136 + _tmp119 + _tmp120*_tmp54 + _tmp120*_tmp57 + _tmp121*_tmp59 + _tmp121*_tmp63 + _tmp122*_tmp138 - _tmp122*_tmp140 - 18519735249988*_tmp122 - _tmp123*_tmp98 - _tmp125*_tmp137 - _tmp125 - _tmp126*_tmp54 - _tmp126*_tmp57 - _tmp127*_tmp137 - _tmp127 - _tmp128*_tmp59 - _tmp128*_tmp63 - _tmp129*_tmp59 - _tmp129*_tmp63 - _tmp129*_tmp66 + _tmp130*_tmp86 + _tmp131*_tmp57 + _tmp131*_tmp58 - _tmp132*_tmp133 - _tmp132*_tmp87 + _tmp133*_tmp141*_tmp58 + _tmp134*_tmp73 - _tmp134*_tmp74 - _tmp138*_tmp142 + _tmp139*_tmp98 + _tmp140*_tmp142 + 18519735249988*_tmp142 + _tmp143*_tmp69 + _tmp143*_tmp71 - _tmp144*_tmp58*_tmp69 - _tmp144*_tmp66*_tmp89 - _tmp23*_tmp44 - 4629933812497*_tmp66;
    const double _tmp146 = -_tmp111*_tmp57 + _tmp113*_tmp57 + 151170247500*_tmp114 + 151170247500*_tmp115 + _tmp145;
    const double _tmp147 = _tmp103*_tmp54 + _tmp103*_tmp57 + _tmp104*_tmp95 - _tmp105*_tmp57 + 139521246075*_tmp106 + 9259867624994*_tmp107 - _tmp108*_tmp54 - _tmp109*_tmp57 + _tmp146 - 4629933812497*_tmp59 - 4629933812497*_tmp63 + 139521246075*_tmp72 + 9259867624994*_tmp98;
    const double _tmp148 = _tmp16*shoulder_pan_dot;
    const double _tmp149 = 13589453837500*_tmp50;
    const double _tmp150 = _tmp33*_tmp63;
    const double _tmp151 = 558084984300*_tmp35;
    const double _tmp152 = _tmp104*_tmp57 + _tmp105 - 558084984300*_tmp106*_tmp57 + 32922145691984*_tmp107 + _tmp108 + _tmp109 - _tmp149 - _tmp151*_tmp84 + _tmp151*_tmp95 - 16461072845992*_tmp59 + 32922145691984*_tmp98 - 558084984300*_tmp99;
    const double _tmp153 = _tmp146 + _tmp149*_tmp57 - 13589453837500*_tmp150 + _tmp152 - 16461072845992*_tmp63;
    const double _tmp154 = _tmp7*shoulder_pan_dot;
    const double _tmp155 = 302340495000*_tmp57;
    const double _tmp156 = -_tmp110*_tmp155 + _tmp112*_tmp155 + 302340495000*_tmp114 + 302340495000*_tmp115 + _tmp145 - 27178907675000*_tmp150 + _tmp152 + 27178907675000*_tmp50*_tmp57 - 51561463614192*_tmp63;
    const double _tmp157 = _tmp15*shoulder_pan_dot;
    const double _tmp158 = nhgen_cos(_tmp0);
    const double _tmp159 = 1700*_tmp158 + 1569*_tmp35;
    const double _tmp160 = (3556947.0/800000000000.0)*_tmp159;
    const double _tmp161 = 3556947*_tmp158 + 319751855*_tmp50;
    const double _tmp162 = (17.0/8000000000.0)*_tmp161;
    const double _tmp163 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp164 = (1.0/20000000000000.0)*_tmp163;
    const double _tmp165 = elbow_dot*wrist_1_dot;
    const double _tmp166 = (3556947.0/400000000000.0)*_tmp159;
    const double _tmp167 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp168 = elbow_dot*shoulder_lift_dot;
    const double _tmp169 = _tmp11*_tmp2 + _tmp2*(166855268546*nhgen_sin(_tmp12)*nhgen_sin(_tmp13) + 2448992365727) + _tmp20*_tmp23*_tmp29;
    const double _tmp170 = _tmp10 - 85682365727;
    const double _tmp171 = (_tmp42*_tmp42);
    const double _tmp172 = 83427634273*_tmp171;
    const double _tmp173 = (1.0/2500000000000.0)*_tmp3;
    const double _tmp174 = (83427634273.0/2500000000000.0)*elbow_dot;
    const double _tmp175 = _tmp37*_tmp39*wrist_2_dot;
    const double _tmp176 = _tmp82*wrist_3_dot;
    const double _tmp177 = (83427634273.0/2500000000000.0)*shoulder_lift_dot;
    const double _tmp178 = (83427634273.0/2500000000000.0)*wrist_1_dot;
    const double _tmp179 = (1.0/10000000000000.0)*_tmp102*(-_tmp170*_tmp21 + _tmp18) - 1.0/10000000000000.0*_tmp169*_tmp77 + _tmp173*_tmp28*(_tmp172 - 84555000000) + _tmp174*_tmp175 + _tmp174*_tmp176 + _tmp175*_tmp177 + _tmp175*_tmp178 + _tmp176*_tmp177 + _tmp176*_tmp178 + _tmp23*_tmp6;
    const double _tmp180 = (5580849843.0/800000000000.0)*_tmp35;
    const double _tmp181 = (5580849843.0/400000000000.0)*_tmp35;
    const double _tmp182 = _tmp173*elbow_dot;
    const double _tmp183 = wrist_3_dot*(_tmp172 + 1127365727);
    const double _tmp184 = _tmp173*_tmp183;
    const double _tmp185 = _tmp39*(_tmp171 - 1);
    const double _tmp186 = (83427634273.0/2500000000000.0)*_tmp185;
    const double _tmp187 = (83427634273.0/5000000000000.0)*_tmp52;
    const double _tmp188 = (83427634273.0/5000000000000.0)*_tmp185;
    const double _tmp189 = (1.0/5000000000000.0)*_tmp25 + (1.0/5000000000000.0)*_tmp27;
    const double _tmp190 = (83427634273.0/5000000000000.0)*_tmp163;
    const double _tmp191 = wrist_2_dot*(83427634273*_tmp37 - 84555000000);
    const double _tmp192 = _tmp173*_tmp191;
    const double _tmp193 = _tmp43*((_tmp23*_tmp23) - 1);
    const double _tmp194 = (83427634273.0/2500000000000.0)*_tmp193;
    const double _tmp195 = (83427634273.0/5000000000000.0)*_tmp193;
    const double _tmp196 = _tmp170*_tmp21 + _tmp19;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = -83427634273.0/2500000000000.0*_tmp101*_tmp102 + _tmp14*_tmp15 + _tmp14*_tmp16 + _tmp14*_tmp7 + _tmp147*_tmp148 + _tmp15*_tmp22 + _tmp15*_tmp31 + _tmp153*_tmp154 + _tmp156*_tmp157 + _tmp16*_tmp22 - _tmp2*_tmp3*_tmp6 + _tmp22*_tmp7 + (1.0/5000000000000.0)*_tmp28*(-_tmp25 + _tmp27) + (1.0/20000000000000.0)*_tmp30*_tmp32 + _tmp31*_tmp7 + (1.0/20000000000000.0)*_tmp51*_tmp52 + _tmp51*_tmp7*shoulder_lift_dot + (1.0/20000000000000.0)*_tmp53*(8169984177500*_tmp34 + _tmp51) - 83427634273.0/2500000000000.0*_tmp76*_tmp77*_tmp78;
    _blk_out[1] = -_tmp156*_tmp164 - _tmp160*_tmp32 - 17.0/4000000000.0*_tmp161*_tmp168 - _tmp162*_tmp52 - _tmp165*_tmp166 - _tmp166*_tmp167 + _tmp179;
    _blk_out[2] = -_tmp153*_tmp164 + _tmp162*_tmp53 - _tmp165*_tmp181 - _tmp167*_tmp181 + _tmp179 - _tmp180*_tmp32;
    _blk_out[3] = -_tmp147*_tmp164 + _tmp160*_tmp53 + _tmp168*_tmp181 + _tmp179 + _tmp180*_tmp52;
    _blk_out[4] = _tmp102*_tmp189 + _tmp148*_tmp169 + _tmp154*_tmp169 + _tmp157*_tmp169 + _tmp165*_tmp186 + _tmp167*_tmp186 + _tmp168*_tmp186 + _tmp182*_tmp183 + _tmp184*shoulder_lift_dot + _tmp184*wrist_1_dot + _tmp185*_tmp187 + _tmp188*_tmp32 + _tmp188*_tmp53 + _tmp190*_tmp76*_tmp78 - 83427634273.0/5000000000000.0*_tmp28*_tmp5;
    _blk_out[5] = _tmp101*_tmp190 + _tmp148*_tmp196 + _tmp154*_tmp196 + _tmp157*_tmp196 + _tmp165*_tmp194 + _tmp167*_tmp194 + _tmp168*_tmp194 + _tmp182*_tmp191 + _tmp187*_tmp193 - _tmp189*_tmp77 + _tmp192*shoulder_lift_dot + _tmp192*wrist_1_dot + _tmp195*_tmp32 + _tmp195*_tmp53 + _tmp6;
    /* Total ops: 938 */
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
    1, {6, 1}, 6, 938,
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
    /* Intermediate terms (68) */
    const double _tmp0 = nhgen_cos(wrist_2);
    const double _tmp1 = (85682365727.0/5000000000000.0)*wrist_3_dot;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(wrist_2);
    const double _tmp4 = 2*wrist_3;
    const double _tmp5 = nhgen_sin(_tmp4);
    const double _tmp6 = _tmp3*_tmp5;
    const double _tmp7 = (83427634273.0/10000000000000.0)*_tmp6*wrist_2_dot;
    const double _tmp8 = elbow + shoulder_lift + wrist_1;
    const double _tmp9 = nhgen_sin(_tmp8);
    const double _tmp10 = nhgen_sin(wrist_3);
    const double _tmp11 = (_tmp10*_tmp10);
    const double _tmp12 = (_tmp3*_tmp3);
    const double _tmp13 = 333710537092*_tmp11;
    const double _tmp14 = _tmp12*_tmp13;
    const double _tmp15 = _tmp14 + 4823306187503;
    const double _tmp16 = nhgen_sin(wrist_1);
    const double _tmp17 = 139521246075*_tmp16;
    const double _tmp18 = -_tmp17;
    const double _tmp19 = (1.0/20000000000000.0)*elbow_dot;
    const double _tmp20 = _tmp11*_tmp12;
    const double _tmp21 = nhgen_cos(elbow);
    const double _tmp22 = _tmp16*_tmp21;
    const double _tmp23 = nhgen_cos(wrist_1);
    const double _tmp24 = nhgen_sin(elbow);
    const double _tmp25 = _tmp23*_tmp24;
    const double _tmp26 = _tmp17 + 151170247500*_tmp22 + 151170247500*_tmp25;
    const double _tmp27 = (1.0/20000000000000.0)*shoulder_lift_dot;
    const double _tmp28 = nhgen_cos(_tmp8);
    const double _tmp29 = 83427634273*nhgen_cos(_tmp4);
    const double _tmp30 = -166855268546*_tmp11*_tmp12;
    const double _tmp31 = nhgen_sin(2*wrist_2);
    const double _tmp32 = nhgen_cos(shoulder_lift);
    const double _tmp33 = 38824076505*_tmp23;
    const double _tmp34 = nhgen_cos(wrist_3);
    const double _tmp35 = _tmp23*_tmp34;
    const double _tmp36 = _tmp10*_tmp16;
    const double _tmp37 = _tmp0*_tmp36;
    const double _tmp38 = 333710537092*_tmp3;
    const double _tmp39 = _tmp10*_tmp38;
    const double _tmp40 = _tmp39*(-_tmp35 + _tmp37);
    const double _tmp41 = nhgen_sin(shoulder_lift);
    const double _tmp42 = 38824076505*_tmp16;
    const double _tmp43 = _tmp34*_tmp36*_tmp38;
    const double _tmp44 = _tmp0*_tmp13*_tmp3;
    const double _tmp45 = _tmp23*_tmp44;
    const double _tmp46 = _tmp24*(-_tmp16*_tmp41*_tmp44 - _tmp32*_tmp42 + _tmp32*_tmp43 + _tmp32*_tmp45 + 1542852382325*_tmp32 - _tmp33*_tmp41 + _tmp35*_tmp39*_tmp41);
    const double _tmp47 = _tmp21*_tmp32;
    const double _tmp48 = (_tmp24*_tmp24);
    const double _tmp49 = (_tmp41*_tmp41);
    const double _tmp50 = (_tmp16*_tmp16);
    const double _tmp51 = _tmp32*_tmp41;
    const double _tmp52 = _tmp23*_tmp51;
    const double _tmp53 = _tmp41*_tmp47;
    const double _tmp54 = _tmp24*_tmp53;
    const double _tmp55 = _tmp22*_tmp25;
    const double _tmp56 = _tmp16*_tmp52;
    const double _tmp57 = _tmp48*_tmp49;
    const double _tmp58 = _tmp0*_tmp10*_tmp34;
    const double _tmp59 = 667421074184*_tmp58;
    const double _tmp60 = _tmp21*_tmp24;
    const double _tmp61 = _tmp35*_tmp37;
    const double _tmp62 = _tmp50*_tmp57;
    const double _tmp63 = 1334842148368*_tmp11;
    const double _tmp64 = _tmp50*_tmp63;
    const double _tmp65 = 2669684296736*_tmp11;
    const double _tmp66 = 667421074184*_tmp20;
    const double _tmp67 = 2669684296736*_tmp50;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -_tmp1*_tmp3*_tmp9*shoulder_pan_dot + (1.0/40000000000000.0)*_tmp15*(wrist_1_dot*wrist_1_dot) + _tmp19*shoulder_pan_dot*(_tmp21*(_tmp32*_tmp33 + _tmp32*_tmp40 + _tmp41*(-_tmp42 + _tmp43 + _tmp45 + 1542852382325)) + _tmp46) + _tmp19*wrist_1_dot*(_tmp15 + _tmp18) + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot + _tmp27*shoulder_pan_dot*(_tmp41*(-_tmp21*_tmp42 + _tmp21*_tmp45 + 1542852382325*_tmp21 + _tmp22*_tmp34*_tmp39 + 8169984177500) + _tmp46 + _tmp47*(_tmp33 + _tmp40)) + _tmp27*wrist_1_dot*(333710537092*_tmp11*_tmp12 - _tmp26 + 4823306187503) + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1.0/20000000000000.0)*(elbow_dot*elbow_dot)*(_tmp18 + 166855268546*_tmp20 + 8368172610499) + (1.0/10000000000000.0)*elbow_dot*shoulder_lift_dot*(-_tmp17 + 6794726918750*_tmp21 - 75585123750*_tmp22 - 75585123750*_tmp25 - _tmp30 + 8368172610499) + (1.0/20000000000000.0)*(shoulder_lift_dot*shoulder_lift_dot)*(13589453837500*_tmp21 - _tmp26 - _tmp30 + 26069441994599) + (1.0/40000000000000.0)*(shoulder_pan_dot*shoulder_pan_dot)*(2669684296736*_tmp0*_tmp10*_tmp16*_tmp21*_tmp23*_tmp24*_tmp32*_tmp34*_tmp41 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp16*_tmp23*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp49 + 1334842148368*_tmp0*_tmp10*_tmp21*_tmp24*_tmp34*_tmp50 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp48 + 1334842148368*_tmp0*_tmp10*_tmp32*_tmp34*_tmp41*_tmp50 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 1334842148368*_tmp11*_tmp12*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 1334842148368*_tmp11*_tmp12*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp49 + 667421074184*_tmp11*_tmp12*_tmp48*_tmp50 + 667421074184*_tmp11*_tmp12*_tmp49*_tmp50 + 1334842148368*_tmp11*_tmp16*_tmp21*_tmp23*_tmp24 + 1334842148368*_tmp11*_tmp16*_tmp23*_tmp32*_tmp41 + 1334842148368*_tmp11*_tmp21*_tmp24*_tmp32*_tmp41 + 2669684296736*_tmp11*_tmp48*_tmp49*_tmp50 + 667421074184*_tmp11*_tmp48 + 667421074184*_tmp11*_tmp49 + 667421074184*_tmp11*_tmp50 - _tmp13 - _tmp14*_tmp48 - _tmp14*_tmp49 - _tmp14*_tmp50 + 18519735249988*_tmp16*_tmp21*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp16*_tmp21*_tmp24*_tmp32*_tmp41 + 302340495000*_tmp16*_tmp21*_tmp49 + 18519735249988*_tmp16*_tmp23*_tmp32*_tmp41*_tmp48 + 302340495000*_tmp16*_tmp24*_tmp32*_tmp41 + 279042492150*_tmp16*_tmp48 + 279042492150*_tmp16*_tmp49 - 558084984300*_tmp16*_tmp57 - 279042492150*_tmp16 - 1334842148368*_tmp20*_tmp62 + 558084984300*_tmp21*_tmp23*_tmp24*_tmp49 + 18519735249988*_tmp21*_tmp24*_tmp32*_tmp41*_tmp50 - 279042492150*_tmp21*_tmp25 - 27178907675000*_tmp21*_tmp49 + 27178907675000*_tmp21 - 302340495000*_tmp22 + 302340495000*_tmp23*_tmp24*_tmp49 + 558084984300*_tmp23*_tmp32*_tmp41*_tmp48 - 302340495000*_tmp23*_tmp53 - 27178907675000*_tmp24*_tmp51 - 302340495000*_tmp25 + 32922145691984*_tmp48*_tmp49 + 9259867624994*_tmp48*_tmp50 - _tmp48*_tmp51*_tmp58*_tmp67 - _tmp48*_tmp56*_tmp65 - _tmp48*_tmp64 - 16461072845992*_tmp48 + 9259867624994*_tmp49*_tmp50 - _tmp49*_tmp55*_tmp65 - _tmp49*_tmp58*_tmp60*_tmp67 - _tmp49*_tmp64 - 51561463614192*_tmp49 - _tmp50*_tmp54*_tmp65 - 4629933812497*_tmp50 - _tmp51*_tmp59 - 279042492150*_tmp52 - _tmp54*_tmp66 - 32922145691984*_tmp54 - _tmp55*_tmp66 - 9259867624994*_tmp55 - _tmp56*_tmp66 - 9259867624994*_tmp56 - 2669684296736*_tmp57*_tmp61 - _tmp57*_tmp63 - _tmp59*_tmp60 - 667421074184*_tmp61 - 18519735249988*_tmp62 + 60353366050550) + (1.0/20000000000000.0)*shoulder_pan_dot*wrist_1_dot*(_tmp28*(38824076505 - 166855268546*_tmp6) - _tmp29*_tmp31*_tmp9 + 83427634273*_tmp31*_tmp9) + (1.0/10000000000000.0)*shoulder_pan_dot*wrist_2_dot*(83427634273*_tmp0*_tmp5*_tmp9 - _tmp28*(_tmp29 + 2448992365727)) + (1.0/10000000000000.0)*(wrist_2_dot*wrist_2_dot)*(1266210000000 - 83427634273*_tmp11) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 494 */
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
    0, {1, 1}, 1, 494,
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
    /* Intermediate terms (202) */
    const double _tmp0 = nhgen_cos(shoulder_lift);
    const double _tmp1 = _tmp0*shoulder_pan_dot;
    const double _tmp2 = nhgen_sin(shoulder_lift);
    const double _tmp3 = _tmp2*shoulder_pan_dot;
    const double _tmp8 = nhgen_cos(elbow);
    const double _tmp9 = nhgen_sin(elbow);
    const double _tmp17 = nhgen_sin(wrist_1);
    const double _tmp18 = nhgen_cos(wrist_1);
    const double _tmp24 = nhgen_cos(wrist_2);
    const double _tmp25 = nhgen_sin(wrist_2);
    const double _tmp30 = nhgen_cos(wrist_3);
    const double _tmp31 = nhgen_sin(wrist_3);
    const double _tmp48 = (_tmp31*_tmp31);
    const double _tmp49 = (83427634273.0/5000000000000.0)*_tmp48;
    const double _tmp50 = (_tmp9*_tmp9);
    const double _tmp51 = (_tmp2*_tmp2);
    const double _tmp52 = (_tmp17*_tmp17);
    const double _tmp53 = _tmp0*_tmp2;
    const double _tmp54 = _tmp53*_tmp9;
    const double _tmp55 = _tmp50*_tmp51;
    const double _tmp56 = _tmp17*_tmp55;
    const double _tmp57 = _tmp18*_tmp9;
    const double _tmp58 = _tmp18*_tmp53;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp48;
    const double _tmp60 = _tmp52*_tmp59;
    const double _tmp61 = (_tmp25*_tmp25);
    const double _tmp62 = _tmp49*_tmp61;
    const double _tmp63 = _tmp52*_tmp55;
    const double _tmp64 = _tmp54*_tmp8;
    const double _tmp65 = _tmp17*_tmp8;
    const double _tmp66 = _tmp57*_tmp65;
    const double _tmp67 = _tmp17*_tmp58;
    const double _tmp68 = _tmp24*_tmp30*_tmp31;
    const double _tmp69 = (83427634273.0/2500000000000.0)*_tmp68;
    const double _tmp70 = _tmp8*_tmp9;
    const double _tmp71 = (83427634273.0/625000000000.0)*_tmp48;
    const double _tmp72 = (83427634273.0/2500000000000.0)*_tmp48*_tmp61;
    const double _tmp73 = (83427634273.0/625000000000.0)*_tmp68;
    const double _tmp74 = _tmp52*_tmp73;
    const double _tmp75 = (5580849843.0/400000000000.0)*_tmp17;
    const double _tmp76 = (60468099.0/4000000000.0)*_tmp57 + (60468099.0/4000000000.0)*_tmp65 + _tmp75 - 1087156307.0/800000000.0*_tmp8;
    const double _tmp77 = elbow + shoulder_lift;
    const double _tmp78 = _tmp77 + wrist_1;
    const double _tmp79 = nhgen_sin(_tmp78);
    const double _tmp80 = (83427634273.0/20000000000000.0)*_tmp79*nhgen_sin(2*wrist_2);
    const double _tmp81 = 2*wrist_3;
    const double _tmp82 = nhgen_cos(_tmp81);
    const double _tmp83 = nhgen_cos(_tmp78);
    const double _tmp84 = nhgen_sin(_tmp81);
    const double _tmp85 = _tmp25*_tmp84;
    const double _tmp86 = -_tmp80*_tmp82 + _tmp80 + (1.0/20000000000000.0)*_tmp83*(38824076505 - 166855268546*_tmp85);
    const double _tmp87 = _tmp86 + (61714095293.0/800000000000.0)*nhgen_sin(_tmp77);
    const double _tmp88 = (3267993671.0/8000000000.0)*_tmp2 + _tmp87;
    const double _tmp89 = (83427634273.0/10000000000000.0)*_tmp24*_tmp79*_tmp84 - 1.0/10000000000000.0*_tmp83*(83427634273*_tmp82 + 2448992365727);
    const double _tmp90 = -85682365727.0/5000000000000.0*_tmp25*_tmp79;
    const double _tmp91 = -83427634273.0/5000000000000.0*_tmp48*_tmp61;
    const double _tmp92 = (60468099.0/8000000000.0)*_tmp57 + (60468099.0/8000000000.0)*_tmp65 + _tmp91;
    const double _tmp93 = -_tmp75 + (1087156307.0/1600000000.0)*_tmp8 - _tmp92 + 8368172610499.0/10000000000000.0;
    const double _tmp94 = (5580849843.0/800000000000.0)*_tmp17;
    const double _tmp95 = -_tmp92 - _tmp94 + 4823306187503.0/20000000000000.0;
    const double _tmp96 = (83427634273.0/10000000000000.0)*_tmp85;
    const double _tmp97 = (85682365727.0/5000000000000.0)*_tmp24;
    const double _tmp98 = _tmp62 + 4823306187503.0/20000000000000.0;
    const double _tmp99 = -_tmp94 + _tmp98;
    const double _ne1 = -2717.0/20000.0*(shoulder_pan_dot*shoulder_pan_dot);
    const double _ne2 = -_tmp1;
    const double _tmp5 = (_ne2*_ne2);
    const double _ne3 = -_tmp3;
    const double _tmp4 = (58751.0/25000.0)*_ne3;
    const double _tmp6 = (21178327591.0/100000000000.0)*_ne3;
    const double _tmp7 = (1197.0/10000.0)*_ne3 + (17.0/40.0)*shoulder_lift_dot;
    const double _tmp10 = _ne2*_tmp8 - _ne3*_tmp9;
    const double _tmp11 = _ne2*_tmp9 + _ne3*_tmp8;
    const double _ne4 = _tmp3*shoulder_lift_dot;
    const double _ne5 = -_tmp1*shoulder_lift_dot;
    const double _ne6 = -_tmp0*g;
    const double _ne7 = -_tmp2*g;
    const double _ne8 = _ne2*_tmp4 + (8393.0/1000.0)*_ne6;
    const double _ne9 = (8393.0/1000.0)*_ne1 - 58751.0/25000.0*_ne4 + _tmp4*shoulder_lift_dot;
    const double _ne10 = (8393.0/1000.0)*_ne7 - 58751.0/25000.0*_tmp5 - 58751.0/25000.0*(shoulder_lift_dot*shoulder_lift_dot);
    const double _ne11 = (22689067591.0/100000000000.0)*_ne4 - 7.0/25.0*_ne9 - _tmp6*shoulder_lift_dot;
    const double _ne12 = _ne2*_tmp6 + (7.0/25.0)*_ne8;
    const double _ne13 = (75537.0/5000000.0)*_ne5;
    const double _ne14 = (17.0/40.0)*_ne2*_ne3 - 1197.0/10000.0*_ne2*shoulder_lift_dot + (1197.0/10000.0)*_ne5 + _ne6;
    const double _ne15 = _ne1 + _ne3*_tmp7 - 17.0/40.0*_ne4 + (1197.0/10000.0)*_tmp5;
    const double _ne16 = -1197.0/10000.0*_ne4 + _ne7 - 17.0/40.0*_tmp5 - _tmp7*shoulder_lift_dot;
    const double _ne17 = _tmp10;
    const double _tmp13 = (_ne17*_ne17);
    const double _ne18 = elbow_dot + shoulder_lift_dot;
    const double _tmp14 = (_ne18*_ne18);
    const double _ne19 = _tmp11;
    const double _tmp12 = (91.0/160.0)*_ne19;
    const double _tmp15 = (11337078389.0/250000000000.0)*_ne19;
    const double _tmp16 = (1569.0/4000.0)*_ne19;
    const double _tmp19 = -_ne17*_tmp17 - _ne19*_tmp18;
    const double _tmp20 = _ne17*_tmp18 - _ne19*_tmp17;
    const double _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot;
    const double _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot;
    const double _ne22 = _ne14*_tmp8 - _ne16*_tmp9;
    const double _ne23 = _ne14*_tmp9 + _ne16*_tmp8;
    const double _ne24 = _ne17*_tmp12 + (91.0/40.0)*_ne22;
    const double _ne25 = (91.0/40.0)*_ne15 + _ne18*_tmp12 - 91.0/160.0*_ne20;
    const double _ne26 = (91.0/40.0)*_ne23 - 91.0/160.0*_tmp13 - 91.0/160.0*_tmp14;
    const double _ne27 = -_ne18*_tmp15 + (12360828389.0/250000000000.0)*_ne20 - 1.0/4.0*_ne25;
    const double _ne28 = _ne17*_tmp15 + (1.0/4.0)*_ne24;
    const double _ne29 = (819.0/200000.0)*_ne21;
    const double _ne30 = _ne17*_tmp16 + _ne22;
    const double _ne31 = _ne15 + _ne18*_tmp16 - 1569.0/4000.0*_ne20;
    const double _ne32 = _ne23 - 1569.0/4000.0*_tmp13 - 1569.0/4000.0*_tmp14;
    const double _ne33 = _tmp19;
    const double _ne34 = _ne18 + wrist_1_dot;
    const double _tmp23 = (93.0/1000.0)*_ne34;
    const double _tmp26 = _ne33*_tmp24 + _ne34*_tmp25;
    const double _tmp27 = -_ne33*_tmp25 + _ne34*_tmp24;
    const double _ne35 = _tmp20;
    const double _tmp21 = (108247244469.0/1000000000000.0)*_ne35;
    const double _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot;
    const double _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot;
    const double _tmp22 = (10971.0/50000.0)*_ne37;
    const double _ne38 = -_ne30*_tmp17 - _ne32*_tmp18;
    const double _ne39 = _ne30*_tmp18 - _ne32*_tmp17;
    const double _ne40 = (1219.0/1000.0)*_ne38;
    const double _ne41 = (1219.0/1000.0)*_ne31;
    const double _ne42 = (1219.0/1000.0)*_ne39;
    const double _ne43 = _ne34*_tmp21 + (111172755531.0/1000000000000.0)*_ne36;
    const double _ne44 = -_ne33*_tmp21;
    const double _ne45 = _tmp22;
    const double _ne46 = _ne33*_tmp23 - 93.0/1000.0*_ne37 + _ne38;
    const double _ne47 = _ne31 - 93.0/1000.0*(_ne33*_ne33) - 93.0/1000.0*(_ne35*_ne35);
    const double _ne48 = _ne35*_tmp23 + (93.0/1000.0)*_ne36 + _ne39;
    const double _ne49 = _tmp26;
    const double _ne50 = _tmp27;
    const double _ne51 = _ne35 + wrist_2_dot;
    const double _tmp28 = (108247244469.0/1000000000000.0)*_ne51;
    const double _tmp29 = (1893.0/20000.0)*_ne51;
    const double _tmp32 = _ne49*_tmp30 - _ne51*_tmp31;
    const double _tmp33 = _ne49*_tmp31 + _ne51*_tmp30;
    const double _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot;
    const double _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot;
    const double _ne54 = _ne46*_tmp24 + _ne47*_tmp25;
    const double _ne55 = -_ne46*_tmp25 + _ne47*_tmp24;
    const double _ne56 = (1219.0/1000.0)*_ne54;
    const double _ne57 = (1219.0/1000.0)*_ne55;
    const double _ne58 = (1219.0/1000.0)*_ne48;
    const double _ne59 = _ne50*_tmp28 + (111172755531.0/1000000000000.0)*_ne52;
    const double _ne60 = -_ne49*_tmp28 + (111172755531.0/1000000000000.0)*_ne53;
    const double _ne61 = _tmp22;
    const double _ne62 = _ne49*_tmp29 + (1893.0/20000.0)*_ne53 + _ne54;
    const double _ne63 = _ne50*_tmp29 - 1893.0/20000.0*_ne52 + _ne55;
    const double _ne64 = _ne48 - 1893.0/20000.0*(_ne49*_ne49) - 1893.0/20000.0*(_ne50*_ne50);
    const double _ne65 = _tmp32;
    const double _ne66 = _ne50 + wrist_3_dot;
    const double _ne67 = _tmp33;
    const double _tmp34 = (83427634273.0/5000000000000.0)*_ne67;
    const double _ne68 = -_ne37*_tmp31 + _ne52*_tmp30 - _tmp33*wrist_3_dot;
    const double _ne69 = _ne37*_tmp30 + _ne52*_tmp31 + _tmp32*wrist_3_dot;
    const double _ne70 = _ne62*_tmp30 - _ne64*_tmp31;
    const double _ne71 = _ne62*_tmp31 + _ne64*_tmp30;
    const double _ne72 = (1879.0/10000.0)*_ne70;
    const double _tmp35 = _ne72*_tmp30;
    const double _ne73 = (1879.0/10000.0)*_ne63;
    const double _ne74 = (1879.0/10000.0)*_ne71;
    const double _tmp36 = _ne74*_tmp31;
    const double _ne75 = _ne66*_tmp34 + (85682365727.0/5000000000000.0)*_ne68;
    const double _ne76 = (85682365727.0/5000000000000.0)*_ne53 - _ne65*_tmp34;
    const double _ne77 = (16911.0/500000.0)*_ne69;
    const double _ne78 = _ne56 + _tmp35 + _tmp36;
    const double _tmp37 = _ne78*_tmp24;
    const double _ne79 = _ne57 + _ne73;
    const double _tmp38 = _ne79*_tmp25;
    const double _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30;
    const double _ne81 = _ne59 - 1893.0/20000.0*_ne73 + _ne75*_tmp30 + _ne77*_tmp31;
    const double _ne82 = _ne60 + _ne76 + (1893.0/20000.0)*_tmp35 + (1893.0/20000.0)*_tmp36;
    const double _ne83 = _ne61 - _ne75*_tmp31 + _ne77*_tmp30;
    const double _ne84 = _ne40 + _tmp37 - _tmp38;
    const double _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24;
    const double _ne86 = _ne42 + _ne80;
    const double _ne87 = _ne43 + (93.0/1000.0)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25;
    const double _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24;
    const double _ne89 = _ne45 + _ne83 - 93.0/1000.0*_tmp37 + (93.0/1000.0)*_tmp38;
    const double _ne90 = _ne84*_tmp18 + _ne86*_tmp17;
    const double _ne91 = -_ne84*_tmp17 + _ne86*_tmp18;
    const double _ne92 = _ne87*_tmp18 + _ne89*_tmp17;
    const double _ne93 = -_ne87*_tmp17 + _ne89*_tmp18;
    const double _ne94 = _ne24 + _ne91;
    const double _tmp39 = _ne94*_tmp8;
    const double _tmp42 = _ne94*_tmp9;
    const double _ne95 = _ne25 + _ne85;
    const double _ne96 = _ne26 - _ne90;
    const double _tmp40 = _ne96*_tmp9;
    const double _tmp41 = _ne96*_tmp8;
    const double _ne97 = _ne27 - 1569.0/4000.0*_ne85 + _ne93;
    const double _ne98 = _ne28 + _ne88 + (1569.0/4000.0)*_ne91;
    const double _ne99 = _ne29 - _ne92;
    const double _ne100 = _ne8 + _tmp39 + _tmp40;
    const double _ne102 = _ne10 + _tmp41 - _tmp42;
    const double _ne103 = _ne11 - 17.0/40.0*_ne95 + _ne97*_tmp8 + _ne99*_tmp9 - 1197.0/10000.0*_tmp41 + (1197.0/10000.0)*_tmp42;
    const double _ne104 = _ne12 + _ne98 + (17.0/40.0)*_tmp39 + (17.0/40.0)*_tmp40;
    const double _ne105 = _ne13 - _ne97*_tmp9 + _ne99*_tmp8 + (1197.0/10000.0)*_tmp39 + (1197.0/10000.0)*_tmp40;
    const double _ne107 = -_ne100*_tmp2 + _ne102*_tmp0;
    const double _ne108 = _ne103*_tmp0 + _ne105*_tmp2;
    const double _ne112 = -2717.0/20000.0*_ne107 - _ne108;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = shoulder_pan_dot;
    _blk_qdot[1] = shoulder_lift_dot;
    _blk_qdot[2] = elbow_dot;
    _blk_qdot[3] = wrist_1_dot;
    _blk_qdot[4] = wrist_2_dot;
    _blk_qdot[5] = wrist_3_dot;
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (83427634273.0/625000000000.0)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp24*_tmp30*_tmp31*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48*_tmp50*_tmp61 + (83427634273.0/1250000000000.0)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp48 + (4629933812497.0/5000000000000.0)*_tmp0*_tmp17*_tmp18*_tmp2*_tmp50 + (5580849843.0/200000000000.0)*_tmp0*_tmp17*_tmp2*_tmp8*_tmp9 + (60468099.0/4000000000.0)*_tmp0*_tmp17*_tmp2*_tmp9 + (5580849843.0/200000000000.0)*_tmp0*_tmp18*_tmp2*_tmp50 + (83427634273.0/1250000000000.0)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273.0/1250000000000.0)*_tmp0*_tmp2*_tmp24*_tmp30*_tmp31*_tmp52 + (83427634273.0/1250000000000.0)*_tmp0*_tmp2*_tmp48*_tmp52*_tmp61*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp2*_tmp48*_tmp8*_tmp9 + (4629933812497.0/5000000000000.0)*_tmp0*_tmp2*_tmp52*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp50 + (83427634273.0/1250000000000.0)*_tmp17*_tmp18*_tmp24*_tmp30*_tmp31*_tmp51 + (83427634273.0/1250000000000.0)*_tmp17*_tmp18*_tmp48*_tmp51*_tmp61*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp17*_tmp18*_tmp48*_tmp8*_tmp9 + (4629933812497.0/5000000000000.0)*_tmp17*_tmp18*_tmp51*_tmp8*_tmp9 - _tmp17*_tmp18*_tmp69 + (5580849843.0/400000000000.0)*_tmp17*_tmp50 + (60468099.0/4000000000.0)*_tmp17*_tmp51*_tmp8 + (5580849843.0/400000000000.0)*_tmp17*_tmp51 + (5580849843.0/200000000000.0)*_tmp18*_tmp51*_tmp8*_tmp9 + (60468099.0/4000000000.0)*_tmp18*_tmp51*_tmp9 - _tmp18*_tmp56*_tmp73 + (83427634273.0/1250000000000.0)*_tmp24*_tmp30*_tmp31*_tmp51*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp24*_tmp30*_tmp31*_tmp52*_tmp8*_tmp9 + (83427634273.0/625000000000.0)*_tmp48*_tmp50*_tmp51*_tmp52 + (83427634273.0/2500000000000.0)*_tmp48*_tmp50*_tmp51*_tmp61 + (83427634273.0/2500000000000.0)*_tmp48*_tmp50*_tmp52*_tmp61 + (83427634273.0/2500000000000.0)*_tmp48*_tmp50 + (83427634273.0/2500000000000.0)*_tmp48*_tmp51*_tmp52*_tmp61 + (83427634273.0/2500000000000.0)*_tmp48*_tmp51 + (83427634273.0/2500000000000.0)*_tmp48*_tmp52 - _tmp49 + (2057634105749.0/1250000000000.0)*_tmp50*_tmp51 + (4629933812497.0/10000000000000.0)*_tmp50*_tmp52 - _tmp50*_tmp53*_tmp74 - _tmp50*_tmp60 - _tmp50*_tmp62 - _tmp50*_tmp67*_tmp71 - 2057634105749.0/2500000000000.0*_tmp50 + (4629933812497.0/10000000000000.0)*_tmp51*_tmp52 - _tmp51*_tmp60 - _tmp51*_tmp62 - _tmp51*_tmp66*_tmp71 - _tmp51*_tmp70*_tmp74 - 1087156307.0/800000000.0*_tmp51*_tmp8 - 3222591475887.0/1250000000000.0*_tmp51 - _tmp52*_tmp62 - _tmp52*_tmp64*_tmp71 - 4629933812497.0/20000000000000.0*_tmp52 - _tmp53*_tmp69 - 1087156307.0/800000000.0*_tmp54 - _tmp55*_tmp59 - 5580849843.0/200000000000.0*_tmp56 - 5580849843.0/400000000000.0*_tmp57*_tmp8 - 60468099.0/4000000000.0*_tmp58*_tmp8 - 5580849843.0/400000000000.0*_tmp58 - _tmp59*_tmp61*_tmp63 - 4629933812497.0/5000000000000.0*_tmp63 - _tmp64*_tmp72 - 2057634105749.0/1250000000000.0*_tmp64 - _tmp66*_tmp72 - 4629933812497.0/10000000000000.0*_tmp66 - _tmp67*_tmp72 - 4629933812497.0/10000000000000.0*_tmp67 - _tmp69*_tmp70 - _tmp76 + 1207067321011.0/400000000000.0;
    _blk_Mr[1] = _tmp88;
    _blk_Mr[2] = _tmp87;
    _blk_Mr[3] = _tmp86;
    _blk_Mr[4] = _tmp89;
    _blk_Mr[5] = _tmp90;
    _blk_Mr[6] = _tmp88;
    _blk_Mr[7] = -_tmp76 - _tmp91 + 26069441994599.0/10000000000000.0;
    _blk_Mr[8] = _tmp93;
    _blk_Mr[9] = _tmp95;
    _blk_Mr[10] = _tmp96;
    _blk_Mr[11] = _tmp97;
    _blk_Mr[12] = _tmp87;
    _blk_Mr[13] = _tmp93;
    _blk_Mr[14] = _tmp62 - _tmp75 + 8368172610499.0/10000000000000.0;
    _blk_Mr[15] = _tmp99;
    _blk_Mr[16] = _tmp96;
    _blk_Mr[17] = _tmp97;
    _blk_Mr[18] = _tmp86;
    _blk_Mr[19] = _tmp95;
    _blk_Mr[20] = _tmp99;
    _blk_Mr[21] = _tmp98;
    _blk_Mr[22] = _tmp96;
    _blk_Mr[23] = _tmp97;
    _blk_Mr[24] = _tmp89;
    _blk_Mr[25] = _tmp96;
    _blk_Mr[26] = _tmp96;
    _blk_Mr[27] = _tmp96;
    _blk_Mr[28] = (83427634273.0/5000000000000.0)*(_tmp30*_tmp30) + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp90;
    _blk_Mr[31] = _tmp97;
    _blk_Mr[32] = _tmp97;
    _blk_Mr[33] = _tmp97;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = _ne112;
    _blk_Vr[1] = _ne104;
    _blk_Vr[2] = _ne98;
    _blk_Vr[3] = _ne88;
    _blk_Vr[4] = _ne83;
    _blk_Vr[5] = _ne76;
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
    /* Total ops: 890 */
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
    1, {12, 1}, 12, 890,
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
    /* Intermediate terms (225) */
    const double _tmp0 = nhgen_sin(wrist_3);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = (83427634273.0/5000000000000.0)*_tmp1;
    const double _tmp3 = nhgen_sin(elbow);
    const double _tmp4 = (_tmp3*_tmp3);
    const double _tmp5 = nhgen_sin(shoulder_lift);
    const double _tmp6 = (_tmp5*_tmp5);
    const double _tmp7 = nhgen_sin(wrist_1);
    const double _tmp8 = (_tmp7*_tmp7);
    const double _tmp9 = nhgen_cos(elbow);
    const double _tmp10 = nhgen_cos(wrist_1);
    const double _tmp11 = nhgen_cos(shoulder_lift);
    const double _tmp12 = _tmp11*_tmp5;
    const double _tmp13 = _tmp4*_tmp6;
    const double _tmp14 = _tmp10*_tmp3;
    const double _tmp15 = _tmp14*_tmp9;
    const double _tmp16 = (5580849843.0/400000000000.0)*_tmp10;
    const double _tmp17 = (83427634273.0/1250000000000.0)*_tmp1;
    const double _tmp18 = _tmp17*_tmp8;
    const double _tmp19 = nhgen_sin(wrist_2);
    const double _tmp20 = (_tmp19*_tmp19);
    const double _tmp21 = _tmp2*_tmp20;
    const double _tmp22 = _tmp13*_tmp8;
    const double _tmp23 = _tmp10*_tmp9;
    const double _tmp24 = _tmp3*_tmp9;
    const double _tmp25 = _tmp12*_tmp24;
    const double _tmp26 = _tmp7*_tmp9;
    const double _tmp27 = _tmp14*_tmp26;
    const double _tmp28 = _tmp11*_tmp7;
    const double _tmp29 = _tmp28*_tmp5;
    const double _tmp30 = _tmp10*_tmp29;
    const double _tmp31 = nhgen_cos(wrist_2);
    const double _tmp32 = _tmp24*_tmp31;
    const double _tmp33 = nhgen_cos(wrist_3);
    const double _tmp34 = _tmp0*_tmp33;
    const double _tmp35 = (83427634273.0/2500000000000.0)*_tmp34;
    const double _tmp36 = _tmp12*_tmp31;
    const double _tmp37 = _tmp10*_tmp7;
    const double _tmp38 = _tmp31*_tmp37;
    const double _tmp39 = (83427634273.0/625000000000.0)*_tmp1;
    const double _tmp40 = _tmp27*_tmp6;
    const double _tmp41 = _tmp25*_tmp8;
    const double _tmp42 = (83427634273.0/2500000000000.0)*_tmp1;
    const double _tmp43 = _tmp20*_tmp42;
    const double _tmp44 = _tmp13*_tmp34;
    const double _tmp45 = _tmp34*_tmp4;
    const double _tmp46 = _tmp45*_tmp8;
    const double _tmp47 = _tmp6*_tmp8;
    const double _tmp48 = _tmp34*_tmp47;
    const double _tmp49 = (5580849843.0/400000000000.0)*_tmp7;
    const double _tmp50 = (60468099.0/4000000000.0)*_tmp14 + (60468099.0/4000000000.0)*_tmp26 + _tmp49 - 1087156307.0/800000000.0*_tmp9;
    const double _tmp51 = elbow + shoulder_lift;
    const double _tmp52 = _tmp51 + wrist_1;
    const double _tmp53 = nhgen_sin(_tmp52);
    const double _tmp54 = 2*wrist_2;
    const double _tmp55 = nhgen_sin(_tmp54);
    const double _tmp56 = _tmp53*_tmp55;
    const double _tmp57 = (83427634273.0/20000000000000.0)*_tmp56;
    const double _tmp58 = 2*wrist_3;
    const double _tmp59 = nhgen_cos(_tmp58);
    const double _tmp60 = nhgen_cos(_tmp52);
    const double _tmp61 = nhgen_sin(_tmp58);
    const double _tmp62 = _tmp19*_tmp61;
    const double _tmp63 = 166855268546*_tmp62 - 38824076505;
    const double _tmp64 = -_tmp57*_tmp59 + _tmp57 - 1.0/20000000000000.0*_tmp60*_tmp63;
    const double _tmp65 = _tmp64 + (61714095293.0/800000000000.0)*nhgen_sin(_tmp51);
    const double _tmp66 = (3267993671.0/8000000000.0)*_tmp5 + _tmp65;
    const double _tmp67 = 83427634273*_tmp59;
    const double _tmp68 = (83427634273.0/10000000000000.0)*_tmp31*_tmp53*_tmp61 - 1.0/10000000000000.0*_tmp60*(_tmp67 + 2448992365727);
    const double _tmp69 = -85682365727.0/5000000000000.0*_tmp19*_tmp53;
    const double _tmp70 = -83427634273.0/5000000000000.0*_tmp1*_tmp20;
    const double _tmp71 = (60468099.0/8000000000.0)*_tmp14 + (60468099.0/8000000000.0)*_tmp26 + _tmp70;
    const double _tmp72 = -_tmp49 - _tmp71 + (1087156307.0/1600000000.0)*_tmp9 + 8368172610499.0/10000000000000.0;
    const double _tmp73 = (5580849843.0/800000000000.0)*_tmp7;
    const double _tmp74 = -_tmp71 - _tmp73 + 4823306187503.0/20000000000000.0;
    const double _tmp75 = (83427634273.0/10000000000000.0)*_tmp62;
    const double _tmp76 = (85682365727.0/5000000000000.0)*_tmp31;
    const double _tmp77 = _tmp21 + 4823306187503.0/20000000000000.0;
    const double _tmp78 = -_tmp73 + _tmp77;
    const double _tmp79 = (_tmp33*_tmp33);
    const double _tmp80 = (wrist_2_dot*wrist_2_dot);
    const double _tmp81 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp82 = _tmp67*nhgen_cos(_tmp54);
    const double _tmp83 = wrist_2 + wrist_3;
    const double _tmp84 = wrist_2 - wrist_3;
    const double _tmp85 = _tmp53*wrist_2_dot*(-_tmp82 + 166855268546*nhgen_cos(_tmp83)*nhgen_cos(_tmp84) + 2448992365727);
    const double _tmp86 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp87 = (1.0/10000000000000.0)*wrist_1_dot;
    const double _tmp88 = 83427634273*_tmp56*_tmp61;
    const double _tmp89 = -_tmp88;
    const double _tmp90 = 2*_tmp19*_tmp60;
    const double _tmp91 = wrist_3_dot*(-_tmp89 - _tmp90*(_tmp67 + 85682365727));
    const double _tmp92 = _tmp31*_tmp53;
    const double _tmp93 = 85682365727*_tmp92;
    const double _tmp94 = 83427634273*_tmp60;
    const double _tmp95 = _tmp61*_tmp94 + _tmp67*_tmp92;
    const double _tmp96 = wrist_2_dot*wrist_3_dot;
    const double _tmp97 = _tmp53*_tmp63 + _tmp55*_tmp94*(1 - _tmp59);
    const double _tmp98 = _tmp97*wrist_1_dot;
    const double _tmp99 = (wrist_1_dot*wrist_1_dot);
    const double _tmp100 = 333710537092*_tmp1;
    const double _tmp101 = _tmp19*_tmp31;
    const double _tmp102 = _tmp100*_tmp101;
    const double _tmp103 = _tmp10*_tmp102;
    const double _tmp104 = 333710537092*_tmp34;
    const double _tmp105 = _tmp104*_tmp19;
    const double _tmp106 = 38824076505*_tmp10;
    const double _tmp107 = _tmp3*(333710537092*_tmp0*_tmp10*_tmp11*_tmp19*_tmp33 - _tmp102*_tmp28 - _tmp103*_tmp5 - _tmp105*_tmp5*_tmp7 - _tmp106*_tmp11 + 38824076505*_tmp5*_tmp7 - 1542852382325*_tmp5) + _tmp9*(_tmp103*_tmp11 + 1542852382325*_tmp11 + _tmp28*(_tmp105 - 38824076505) + _tmp5*(333710537092*_tmp0*_tmp10*_tmp19*_tmp33 - _tmp102*_tmp7 - _tmp106));
    const double _tmp108 = (elbow_dot*elbow_dot);
    const double _tmp109 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp110 = _tmp0*_tmp31;
    const double _tmp111 = _tmp110*_tmp8;
    const double _tmp112 = _tmp24*_tmp33;
    const double _tmp113 = 2*_tmp6;
    const double _tmp114 = 2*_tmp8;
    const double _tmp115 = _tmp12*_tmp33;
    const double _tmp116 = 2*_tmp4;
    const double _tmp117 = _tmp33*_tmp37;
    const double _tmp118 = _tmp12*_tmp32;
    const double _tmp119 = 2*_tmp110;
    const double _tmp120 = -4*_tmp0*_tmp10*_tmp11*_tmp31*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp3*_tmp31*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp31*_tmp5*_tmp8*_tmp9 + 2*_tmp0*_tmp118 - 2*_tmp0*_tmp31*_tmp4*_tmp6 - 2*_tmp0*_tmp31*_tmp4*_tmp8 - 2*_tmp0*_tmp31*_tmp6*_tmp8 - 4*_tmp10*_tmp33*_tmp4*_tmp6*_tmp7 - _tmp10*_tmp33*_tmp7 - 4*_tmp11*_tmp33*_tmp4*_tmp5*_tmp8 - _tmp11*_tmp33*_tmp5 + _tmp110*_tmp4 + _tmp110*_tmp6 + 4*_tmp111*_tmp13 + _tmp111 + _tmp112*_tmp113 + _tmp112*_tmp114 + _tmp113*_tmp117 + _tmp114*_tmp115 + _tmp115*_tmp116 + 4*_tmp115*_tmp27 + _tmp116*_tmp117 + _tmp119*_tmp27 + _tmp119*_tmp30 - 4*_tmp3*_tmp33*_tmp6*_tmp8*_tmp9 - _tmp3*_tmp33*_tmp9;
    const double _tmp121 = shoulder_pan_dot*wrist_2_dot;
    const double _tmp122 = _tmp0*_tmp19;
    const double _tmp123 = _tmp20*_tmp34;
    const double _tmp124 = 4*_tmp34;
    const double _tmp125 = 4*_tmp1;
    const double _tmp126 = 4*_tmp8;
    const double _tmp127 = _tmp1*_tmp126;
    const double _tmp128 = _tmp36*_tmp4;
    const double _tmp129 = 4*_tmp38;
    const double _tmp130 = _tmp1*_tmp129;
    const double _tmp131 = 8*_tmp34;
    const double _tmp132 = 2*_tmp20*_tmp34;
    const double _tmp133 = _tmp30*_tmp45;
    const double _tmp134 = -4*_tmp0*_tmp10*_tmp11*_tmp20*_tmp33*_tmp4*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp11*_tmp33*_tmp5*_tmp7 - 4*_tmp0*_tmp10*_tmp20*_tmp3*_tmp33*_tmp6*_tmp7*_tmp9 - 4*_tmp0*_tmp10*_tmp3*_tmp33*_tmp7*_tmp9 - 4*_tmp0*_tmp11*_tmp20*_tmp3*_tmp33*_tmp5*_tmp8*_tmp9 - 4*_tmp0*_tmp11*_tmp3*_tmp33*_tmp5*_tmp9 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp6 - 2*_tmp0*_tmp20*_tmp33*_tmp4*_tmp8 - 2*_tmp0*_tmp20*_tmp33*_tmp6*_tmp8 - 8*_tmp0*_tmp33*_tmp4*_tmp6*_tmp8 - 2*_tmp0*_tmp33*_tmp4 - 2*_tmp0*_tmp33*_tmp6 - 2*_tmp0*_tmp33*_tmp8 - 8*_tmp1*_tmp10*_tmp31*_tmp4*_tmp6*_tmp7 - 2*_tmp1*_tmp10*_tmp31*_tmp7 - 8*_tmp1*_tmp11*_tmp31*_tmp4*_tmp5*_tmp8 - 2*_tmp1*_tmp11*_tmp31*_tmp5 + 8*_tmp1*_tmp27*_tmp36 - 8*_tmp1*_tmp3*_tmp31*_tmp6*_tmp8*_tmp9 - 2*_tmp1*_tmp3*_tmp31*_tmp9 - 4*_tmp10*_tmp11*_tmp3*_tmp31*_tmp5*_tmp7*_tmp9 - 2*_tmp10*_tmp31*_tmp4*_tmp7 - 2*_tmp10*_tmp31*_tmp6*_tmp7 - 2*_tmp11*_tmp31*_tmp4*_tmp5 - 2*_tmp11*_tmp31*_tmp5*_tmp8 + 4*_tmp123*_tmp22 + _tmp123*_tmp4 + _tmp123*_tmp6 + _tmp123*_tmp8 + _tmp124*_tmp13 + _tmp124*_tmp47 + _tmp125*_tmp128 + _tmp125*_tmp32*_tmp6 + _tmp126*_tmp128 + _tmp127*_tmp32 + _tmp127*_tmp36 + _tmp129*_tmp13 + _tmp130*_tmp4 + _tmp130*_tmp6 + _tmp131*_tmp40 + _tmp131*_tmp41 + _tmp132*_tmp25 + _tmp132*_tmp27 + _tmp132*_tmp30 + 8*_tmp133 - 2*_tmp3*_tmp31*_tmp6*_tmp9 - 2*_tmp3*_tmp31*_tmp8*_tmp9 + 4*_tmp32*_tmp47 + _tmp32 + _tmp34 + _tmp36 + _tmp38 + 4*_tmp46;
    const double _tmp135 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp136 = 139521246075*_tmp10;
    const double _tmp137 = 279042492150*_tmp10;
    const double _tmp138 = _tmp26*_tmp3;
    const double _tmp139 = _tmp12*_tmp4;
    const double _tmp140 = _tmp24*_tmp6;
    const double _tmp141 = 279042492150*_tmp29;
    const double _tmp142 = _tmp3*_tmp6;
    const double _tmp143 = _tmp142*_tmp26;
    const double _tmp144 = _tmp12*_tmp15;
    const double _tmp145 = _tmp3*_tmp7;
    const double _tmp146 = 151170247500*_tmp145;
    const double _tmp147 = 151170247500*_tmp23;
    const double _tmp148 = 151170247500*_tmp12;
    const double _tmp149 = 667421074184*_tmp1;
    const double _tmp150 = _tmp149*_tmp24;
    const double _tmp151 = _tmp12*_tmp149;
    const double _tmp152 = _tmp149*_tmp37;
    const double _tmp153 = 9259867624994*_tmp37;
    const double _tmp154 = 9259867624994*_tmp8;
    const double _tmp155 = _tmp13*_tmp37;
    const double _tmp156 = 18519735249988*_tmp8;
    const double _tmp157 = 1334842148368*_tmp1;
    const double _tmp158 = _tmp139*_tmp157;
    const double _tmp159 = _tmp157*_tmp37;
    const double _tmp160 = _tmp140*_tmp157;
    const double _tmp161 = _tmp157*_tmp8;
    const double _tmp162 = _tmp100*_tmp20;
    const double _tmp163 = 667421074184*_tmp31;
    const double _tmp164 = _tmp163*_tmp34;
    const double _tmp165 = 1334842148368*_tmp31;
    const double _tmp166 = _tmp20*_tmp4;
    const double _tmp167 = _tmp20*_tmp6;
    const double _tmp168 = _tmp20*_tmp8;
    const double _tmp169 = 2669684296736*_tmp1;
    const double _tmp170 = _tmp169*_tmp8;
    const double _tmp171 = _tmp157*_tmp20;
    const double _tmp172 = 2669684296736*_tmp31;
    const double _tmp173 = _tmp12*_tmp27;
    const double _tmp174 = _tmp118*_tmp34;
    const double _tmp175 = _tmp165*_tmp34;
    const double _tmp176 = -_tmp104*_tmp31 + _tmp12*_tmp154 - _tmp12*_tmp161 - _tmp12*_tmp162 - _tmp133*_tmp172 - _tmp136 - _tmp139*_tmp156 + _tmp139*_tmp170 - _tmp140*_tmp156 + _tmp140*_tmp170 + _tmp146 - _tmp147 + _tmp150*_tmp167 + _tmp150*_tmp168 + _tmp150 + _tmp151*_tmp166 + _tmp151*_tmp168 + _tmp151 + _tmp152*_tmp166 + _tmp152*_tmp167 + _tmp152 + _tmp153*_tmp4 + _tmp153*_tmp6 + _tmp154*_tmp24 + _tmp155*_tmp169 - _tmp155*_tmp171 - 18519735249988*_tmp155 - _tmp158*_tmp168 - _tmp158 - _tmp159*_tmp4 - _tmp159*_tmp6 - _tmp160*_tmp168 - _tmp160 - _tmp161*_tmp24 - _tmp162*_tmp24 - _tmp162*_tmp37 + _tmp163*_tmp45 + _tmp164*_tmp6 + _tmp164*_tmp8 - _tmp165*_tmp44 - _tmp165*_tmp46 - _tmp165*_tmp48 - _tmp169*_tmp173 + _tmp171*_tmp173 + _tmp172*_tmp22*_tmp34 - _tmp172*_tmp34*_tmp40 + 18519735249988*_tmp173 - 2669684296736*_tmp174*_tmp8 + 1334842148368*_tmp174 + _tmp175*_tmp27 + _tmp175*_tmp30 - 4629933812497*_tmp37;
    const double _tmp177 = _tmp14*_tmp148 - _tmp146*_tmp6 + _tmp147*_tmp6 + _tmp148*_tmp26 + _tmp176;
    const double _tmp178 = -4629933812497*_tmp12 - _tmp13*_tmp137 + _tmp136*_tmp4 + _tmp136*_tmp6 + 139521246075*_tmp138 + 9259867624994*_tmp139 + 9259867624994*_tmp140 - _tmp141*_tmp4 - 279042492150*_tmp143 + 279042492150*_tmp144 + _tmp177 - 4629933812497*_tmp24 + 139521246075*_tmp29;
    const double _tmp179 = _tmp87*shoulder_pan_dot;
    const double _tmp180 = 13589453837500*_tmp3;
    const double _tmp181 = _tmp12*_tmp9;
    const double _tmp182 = -558084984300*_tmp10*_tmp13 + _tmp137*_tmp4 + _tmp137*_tmp6 + 279042492150*_tmp138 + 32922145691984*_tmp139 + 32922145691984*_tmp140 + _tmp141 - 558084984300*_tmp143 + 558084984300*_tmp144 - _tmp180 - 16461072845992*_tmp24 - 558084984300*_tmp29*_tmp4;
    const double _tmp183 = -16461072845992*_tmp12 + _tmp177 + _tmp180*_tmp6 - 13589453837500*_tmp181 + _tmp182;
    const double _tmp184 = _tmp81*shoulder_pan_dot;
    const double _tmp185 = 302340495000*_tmp6;
    const double _tmp186 = 302340495000*_tmp12;
    const double _tmp187 = -51561463614192*_tmp12 + _tmp14*_tmp186 + 27178907675000*_tmp142 - _tmp145*_tmp185 + _tmp176 - 27178907675000*_tmp181 + _tmp182 + _tmp185*_tmp23 + _tmp186*_tmp26;
    const double _tmp188 = _tmp86*shoulder_pan_dot;
    const double _tmp189 = nhgen_cos(elbow + wrist_1);
    const double _tmp190 = 1569*_tmp10 + 1700*_tmp189;
    const double _tmp191 = (3556947.0/800000000000.0)*_tmp190;
    const double _tmp192 = 3556947*_tmp189 + 319751855*_tmp3;
    const double _tmp193 = (17.0/8000000000.0)*_tmp192;
    const double _tmp194 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp195 = (1.0/20000000000000.0)*_tmp194;
    const double _tmp196 = elbow_dot*wrist_1_dot;
    const double _tmp197 = (3556947.0/400000000000.0)*_tmp190;
    const double _tmp198 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp199 = elbow_dot*shoulder_lift_dot;
    const double _tmp200 = 166855268546*_tmp31*_tmp60*_tmp61 + _tmp53*_tmp82 + _tmp53*(166855268546*nhgen_sin(_tmp83)*nhgen_sin(_tmp84) + 2448992365727);
    const double _tmp201 = _tmp67 - 85682365727;
    const double _tmp202 = (83427634273.0/10000000000000.0)*_tmp61*_tmp80;
    const double _tmp203 = 83427634273*_tmp79;
    const double _tmp204 = (1.0/2500000000000.0)*_tmp19;
    const double _tmp205 = _tmp101*_tmp42*wrist_2_dot;
    const double _tmp206 = (83427634273.0/2500000000000.0)*_tmp123*wrist_3_dot;
    const double _tmp207 = -1.0/10000000000000.0*_tmp121*_tmp200 + (1.0/10000000000000.0)*_tmp135*(-_tmp201*_tmp90 + _tmp88) + _tmp202*_tmp31 + _tmp204*_tmp96*(_tmp203 - 84555000000) + _tmp205*elbow_dot + _tmp205*shoulder_lift_dot + _tmp205*wrist_1_dot + _tmp206*elbow_dot + _tmp206*shoulder_lift_dot + _tmp206*wrist_1_dot + (3556947.0/200000000.0)*_tmp53*g;
    const double _tmp208 = _tmp207 - 63950371.0/40000000.0*g*nhgen_cos(_tmp51);
    const double _tmp209 = (5580849843.0/800000000000.0)*_tmp10;
    const double _tmp210 = _tmp204*elbow_dot;
    const double _tmp211 = wrist_3_dot*(_tmp203 + 1127365727);
    const double _tmp212 = _tmp204*_tmp211;
    const double _tmp213 = _tmp101*(_tmp79 - 1);
    const double _tmp214 = (83427634273.0/2500000000000.0)*_tmp213;
    const double _tmp215 = (83427634273.0/5000000000000.0)*_tmp108;
    const double _tmp216 = (83427634273.0/5000000000000.0)*_tmp213;
    const double _tmp217 = (1.0/5000000000000.0)*_tmp93 + (1.0/5000000000000.0)*_tmp95;
    const double _tmp218 = (83427634273.0/5000000000000.0)*_tmp194;
    const double _tmp219 = wrist_2_dot*(83427634273*_tmp1 - 84555000000);
    const double _tmp220 = _tmp204*_tmp219;
    const double _tmp221 = _tmp34*((_tmp31*_tmp31) - 1);
    const double _tmp222 = (83427634273.0/2500000000000.0)*_tmp221;
    const double _tmp223 = (83427634273.0/5000000000000.0)*_tmp221;
    const double _tmp224 = _tmp201*_tmp90 + _tmp89;
    /* Outputs */
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (83427634273.0/625000000000.0)*_tmp0*_tmp10*_tmp11*_tmp3*_tmp31*_tmp33*_tmp5*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp4*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp10*_tmp31*_tmp33*_tmp6*_tmp7 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp4*_tmp5 + (83427634273.0/1250000000000.0)*_tmp0*_tmp11*_tmp31*_tmp33*_tmp5*_tmp8 + (83427634273.0/1250000000000.0)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp6*_tmp9 + (83427634273.0/1250000000000.0)*_tmp0*_tmp3*_tmp31*_tmp33*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp20*_tmp4*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp11*_tmp5*_tmp7 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp20*_tmp3*_tmp6*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp10*_tmp3*_tmp7*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp20*_tmp3*_tmp5*_tmp8*_tmp9 + (83427634273.0/1250000000000.0)*_tmp1*_tmp11*_tmp3*_tmp5*_tmp9 + (83427634273.0/2500000000000.0)*_tmp1*_tmp20*_tmp4*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp20*_tmp4*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp20*_tmp6*_tmp8 + (83427634273.0/625000000000.0)*_tmp1*_tmp4*_tmp6*_tmp8 + (83427634273.0/2500000000000.0)*_tmp1*_tmp4 + (83427634273.0/2500000000000.0)*_tmp1*_tmp6 + (83427634273.0/2500000000000.0)*_tmp1*_tmp8 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5*_tmp7 + (5580849843.0/200000000000.0)*_tmp10*_tmp11*_tmp4*_tmp5 + (4629933812497.0/5000000000000.0)*_tmp10*_tmp3*_tmp6*_tmp7*_tmp9 + (5580849843.0/200000000000.0)*_tmp10*_tmp3*_tmp6*_tmp9 + (60468099.0/4000000000.0)*_tmp10*_tmp3*_tmp6 + (5580849843.0/200000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7*_tmp9 + (60468099.0/4000000000.0)*_tmp11*_tmp3*_tmp5*_tmp7 + (4629933812497.0/5000000000000.0)*_tmp11*_tmp3*_tmp5*_tmp8*_tmp9 - _tmp12*_tmp16 - 60468099.0/4000000000.0*_tmp12*_tmp23 - 1087156307.0/800000000.0*_tmp12*_tmp3 - _tmp13*_tmp17 - 5580849843.0/200000000000.0*_tmp13*_tmp7 - 5580849843.0/400000000000.0*_tmp15 - _tmp17*_tmp20*_tmp22 - _tmp18*_tmp4 - _tmp18*_tmp6 - _tmp2 - _tmp21*_tmp4 - _tmp21*_tmp6 - _tmp21*_tmp8 - 4629933812497.0/5000000000000.0*_tmp22 - _tmp25*_tmp43 - 2057634105749.0/1250000000000.0*_tmp25 - _tmp27*_tmp43 - 4629933812497.0/10000000000000.0*_tmp27 - _tmp30*_tmp39*_tmp4 - _tmp30*_tmp43 - 4629933812497.0/10000000000000.0*_tmp30 - _tmp32*_tmp35 - 83427634273.0/625000000000.0*_tmp32*_tmp48 - _tmp35*_tmp36 - _tmp35*_tmp38 - 83427634273.0/625000000000.0*_tmp36*_tmp46 - 83427634273.0/625000000000.0*_tmp38*_tmp44 - _tmp39*_tmp40 - _tmp39*_tmp41 + (2057634105749.0/1250000000000.0)*_tmp4*_tmp6 + (5580849843.0/400000000000.0)*_tmp4*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp4*_tmp8 - 2057634105749.0/2500000000000.0*_tmp4 - _tmp50 + (60468099.0/4000000000.0)*_tmp6*_tmp7*_tmp9 + (5580849843.0/400000000000.0)*_tmp6*_tmp7 + (4629933812497.0/10000000000000.0)*_tmp6*_tmp8 - 1087156307.0/800000000.0*_tmp6*_tmp9 - 3222591475887.0/1250000000000.0*_tmp6 - 4629933812497.0/20000000000000.0*_tmp8 + 1207067321011.0/400000000000.0;
    _blk_Mr[1] = _tmp66;
    _blk_Mr[2] = _tmp65;
    _blk_Mr[3] = _tmp64;
    _blk_Mr[4] = _tmp68;
    _blk_Mr[5] = _tmp69;
    _blk_Mr[6] = _tmp66;
    _blk_Mr[7] = -_tmp50 - _tmp70 + 26069441994599.0/10000000000000.0;
    _blk_Mr[8] = _tmp72;
    _blk_Mr[9] = _tmp74;
    _blk_Mr[10] = _tmp75;
    _blk_Mr[11] = _tmp76;
    _blk_Mr[12] = _tmp65;
    _blk_Mr[13] = _tmp72;
    _blk_Mr[14] = _tmp21 - _tmp49 + 8368172610499.0/10000000000000.0;
    _blk_Mr[15] = _tmp78;
    _blk_Mr[16] = _tmp75;
    _blk_Mr[17] = _tmp76;
    _blk_Mr[18] = _tmp64;
    _blk_Mr[19] = _tmp74;
    _blk_Mr[20] = _tmp78;
    _blk_Mr[21] = _tmp77;
    _blk_Mr[22] = _tmp75;
    _blk_Mr[23] = _tmp76;
    _blk_Mr[24] = _tmp68;
    _blk_Mr[25] = _tmp75;
    _blk_Mr[26] = _tmp75;
    _blk_Mr[27] = _tmp75;
    _blk_Mr[28] = (83427634273.0/5000000000000.0)*_tmp79 + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp69;
    _blk_Mr[31] = _tmp76;
    _blk_Mr[32] = _tmp76;
    _blk_Mr[33] = _tmp76;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = (1.0/20000000000000.0)*_tmp107*_tmp108 + _tmp107*_tmp81*shoulder_lift_dot + (1.0/20000000000000.0)*_tmp109*(_tmp107 + 8169984177500*_tmp11) - 83427634273.0/2500000000000.0*_tmp120*_tmp121*_tmp122 - 83427634273.0/2500000000000.0*_tmp134*_tmp135 + _tmp178*_tmp179 + _tmp183*_tmp184 + _tmp187*_tmp188 - _tmp53*_tmp75*_tmp80 + _tmp81*_tmp85 + _tmp81*_tmp91 + _tmp81*_tmp98 + _tmp85*_tmp86 + _tmp85*_tmp87 + _tmp86*_tmp91 + _tmp86*_tmp98 + _tmp87*_tmp91 + (1.0/5000000000000.0)*_tmp96*(-_tmp93 + _tmp95) + (1.0/20000000000000.0)*_tmp97*_tmp99;
    _blk_Vr[1] = -_tmp108*_tmp193 - 1773169.0/400000.0*_tmp11*g - _tmp187*_tmp195 - _tmp191*_tmp99 - 17.0/4000000000.0*_tmp192*_tmp199 - _tmp196*_tmp197 - _tmp197*_tmp198 + _tmp208;
    _blk_Vr[2] = _tmp109*_tmp193 - _tmp16*_tmp196 - _tmp16*_tmp198 - _tmp183*_tmp195 + _tmp208 - _tmp209*_tmp99;
    _blk_Vr[3] = _tmp108*_tmp209 + _tmp109*_tmp191 + _tmp16*_tmp199 - _tmp178*_tmp195 + _tmp207;
    _blk_Vr[4] = _tmp109*_tmp216 + _tmp120*_tmp122*_tmp218 + _tmp135*_tmp217 + _tmp179*_tmp200 + _tmp184*_tmp200 + _tmp188*_tmp200 + _tmp196*_tmp214 + _tmp198*_tmp214 + _tmp199*_tmp214 + _tmp210*_tmp211 + _tmp212*shoulder_lift_dot + _tmp212*wrist_1_dot + _tmp213*_tmp215 + _tmp216*_tmp99 - 83427634273.0/5000000000000.0*_tmp61*_tmp96;
    _blk_Vr[5] = _tmp109*_tmp223 - _tmp121*_tmp217 + _tmp134*_tmp218 + _tmp179*_tmp224 + _tmp184*_tmp224 + _tmp188*_tmp224 + _tmp196*_tmp222 + _tmp198*_tmp222 + _tmp199*_tmp222 + _tmp202 + _tmp210*_tmp219 + _tmp215*_tmp221 + _tmp220*shoulder_lift_dot + _tmp220*wrist_1_dot + _tmp223*_tmp99;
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
    /* Total ops: 1351 */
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
    1, {6, 1}, 6, 1351,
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
    /* Intermediate terms (8) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 177847350*nhgen_cos(wrist_1);
    const double _tmp7 = 177847350*nhgen_sin(wrist_1);
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000.0)*g*(_tmp0*_tmp2*_tmp6 - 44329225000*_tmp0 - _tmp1*_tmp4*_tmp6 + _tmp3*_tmp7 - 15987592750*_tmp3 + _tmp5*_tmp7 - 15987592750*_tmp5 + 15151591301);
    /* Total ops: 28 */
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
    0, {1, 1}, 1, 28,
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
    /* Intermediate terms (4) */
    const double _tmp0 = elbow + shoulder_lift;
    const double _tmp1 = (63950371.0/40000000.0)*g*nhgen_cos(_tmp0);
    const double _tmp2 = nhgen_sin(_tmp0 + wrist_1);
    const double _tmp3 = (3556947.0/200000000.0)*_tmp2*g;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[1] = -_tmp1 + (3556947.0/200000000.0)*_tmp2*g - 1773169.0/400000.0*g*nhgen_cos(shoulder_lift);
    _blk_out[2] = -_tmp1 + _tmp3;
    _blk_out[3] = _tmp3;
    /* Total ops: 20 */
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
    1, {6, 1}, 6, 20,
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
    /* Intermediate terms (4) */
    const double _tmp0 = elbow + shoulder_lift;
    const double _tmp1 = (63950371.0/40000000.0)*g*nhgen_cos(_tmp0);
    const double _tmp2 = nhgen_sin(_tmp0 + wrist_1);
    const double _tmp3 = (3556947.0/200000000.0)*_tmp2*g;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[1] = -_tmp1 + (3556947.0/200000000.0)*_tmp2*g - 1773169.0/400000.0*g*nhgen_cos(shoulder_lift);
    _blk_out[2] = -_tmp1 + _tmp3;
    _blk_out[3] = _tmp3;
    /* Total ops: 20 */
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
    1, {6, 1}, 6, 20,
};

const nhgen_kernel_meta *ur5_reduced_gravity_meta(void)
{
    return &reduced_gravity_meta_;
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
