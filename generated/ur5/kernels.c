// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:0f15a02308855c8fe4355409fae27833e60f9d1c5914a1cb004a6e4fd2469317
// content:  sha256:3a41672936d53833d6998d3f340c8cb58bd351d4c6d7d14f452bccd1749ee6ab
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
    /* Intermediate terms (102) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp3 = (5580849843.0/400000000000.0)*_tmp2;
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp8 = (859244655081.0/2000000000000.0)*_tmp5;
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp11 = (83427634273.0/5000000000000.0)*_tmp10;
    const double _tmp12 = _tmp1*_tmp11;
    const double _tmp13 = _tmp11*_tmp7;
    const double _tmp14 = _tmp11*_tmp5;
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp17 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp18 = _tmp1*_tmp7;
    const double _tmp19 = (83427634273.0/2500000000000.0)*_tmp16;
    const double _tmp20 = _tmp18*_tmp19;
    const double _tmp21 = _tmp19*_tmp5;
    const double _tmp22 = _tmp1*_tmp21;
    const double _tmp23 = _tmp21*_tmp7;
    const double _tmp24 = (5580849843.0/200000000000.0)*_tmp2;
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp27 = _tmp26*_tmp6;
    const double _tmp28 = _tmp25*_tmp27;
    const double _tmp29 = _tmp0*_tmp2;
    const double _tmp30 = (60468099.0/4000000000.0)*_tmp29;
    const double _tmp31 = _tmp26*_tmp4;
    const double _tmp32 = (60468099.0/4000000000.0)*_tmp31;
    const double _tmp33 = _tmp0*_tmp31;
    const double _tmp34 = _tmp4*_tmp6;
    const double _tmp35 = _tmp25*_tmp34;
    const double _tmp36 = (83427634273.0/2500000000000.0)*_tmp10;
    const double _tmp37 = _tmp36*_tmp5;
    const double _tmp38 = _tmp18*_tmp5;
    const double _tmp39 = _tmp0*_tmp25;
    const double _tmp40 = _tmp27*_tmp39;
    const double _tmp41 = (83427634273.0/1250000000000.0)*_tmp38;
    const double _tmp42 = _tmp10*_tmp41;
    const double _tmp43 = _tmp1*_tmp35;
    const double _tmp44 = _tmp39*_tmp4;
    const double _tmp45 = _tmp29*_tmp31;
    const double _tmp46 = _tmp2*_tmp35;
    const double _tmp47 = _tmp2*_tmp43;
    const double _tmp48 = _tmp45*_tmp7;
    const double _tmp49 = _tmp40*_tmp5;
    const double _tmp50 = _tmp15*nhgen_sin(wrist_3);
    const double _tmp51 = _tmp50*_tmp9;
    const double _tmp52 = (83427634273.0/2500000000000.0)*_tmp51;
    const double _tmp53 = _tmp0*_tmp26;
    const double _tmp54 = _tmp25*_tmp6;
    const double _tmp55 = _tmp2*_tmp4;
    const double _tmp56 = _tmp19*_tmp40;
    const double _tmp57 = _tmp19*_tmp45;
    const double _tmp58 = _tmp19*_tmp46;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp16;
    const double _tmp60 = _tmp47*_tmp59;
    const double _tmp61 = _tmp48*_tmp59;
    const double _tmp62 = _tmp49*_tmp59;
    const double _tmp63 = (83427634273.0/1250000000000.0)*_tmp10;
    const double _tmp64 = (83427634273.0/1250000000000.0)*_tmp51;
    const double _tmp65 = _tmp1*_tmp64;
    const double _tmp66 = _tmp64*_tmp7;
    const double _tmp67 = _tmp5*_tmp64;
    const double _tmp68 = (83427634273.0/625000000000.0)*_tmp51;
    const double _tmp69 = _tmp5*_tmp68;
    const double _tmp70 = _tmp11*_tmp16;
    const double _tmp71 = _tmp11 - _tmp70;
    const double _tmp72 = _tmp25*_tmp26;
    const double _tmp73 = _tmp4*_tmp72;
    const double _tmp74 = (7764815301.0/4000000000000.0)*_tmp2;
    const double _tmp75 = _tmp0*_tmp34;
    const double _tmp76 = _tmp2*_tmp72;
    const double _tmp77 = nhgen_sin(wrist_2);
    const double _tmp78 = (83427634273.0/5000000000000.0)*_tmp77;
    const double _tmp79 = _tmp78*_tmp9;
    const double _tmp80 = _tmp27*_tmp4;
    const double _tmp81 = _tmp29*_tmp6;
    const double _tmp82 = _tmp50*_tmp78;
    const double _tmp83 = _tmp2*_tmp82;
    const double _tmp84 = _tmp17*_tmp77*_tmp9;
    const double _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301.0/4000000000000.0*_tmp73 - _tmp75*_tmp82 + (7764815301.0/4000000000000.0)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp88 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp89 = _tmp17*_tmp2;
    const double _tmp90 = (83427634273.0/5000000000000.0)*_tmp51;
    const double _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727.0/5000000000000.0)*_tmp73 - 1182782365727.0/5000000000000.0*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90;
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81);
    const double _tmp93 = _tmp17 + _tmp71;
    const double _tmp94 = _tmp3 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp100 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp101 = -_tmp98;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (1087156307.0/800000000.0)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809.0/2000000000000.0*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809.0/1000000000000.0)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099.0/4000000000.0)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307.0/800000000.0*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843.0/200000000000.0*_tmp33*_tmp7 + (5580849843.0/400000000000.0)*_tmp33 + (5580849843.0/400000000000.0)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081.0/1000000000000.0)*_tmp38 - 753491575809.0/1000000000000.0*_tmp40 - _tmp42 - 5580849843.0/200000000000.0*_tmp43 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 + (859244655081.0/2000000000000.0)*_tmp46 + _tmp47*_tmp63 - 859244655081.0/1000000000000.0*_tmp47 + _tmp48*_tmp63 - 859244655081.0/1000000000000.0*_tmp48 + _tmp49*_tmp63 - 859244655081.0/1000000000000.0*_tmp49 + (859244655081.0/4000000000000.0)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011.0/2000000000000.0)*_tmp7 + _tmp71 + 20623041469853.0/20000000000000.0;
    _blk_out[1] = _tmp87;
    _blk_out[2] = _tmp86;
    _blk_out[3] = _tmp85;
    _blk_out[4] = _tmp91;
    _blk_out[5] = _tmp92;
    _blk_out[6] = _tmp87;
    _blk_out[7] = (1087156307.0/800000000.0)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629.0/2000000000000.0;
    _blk_out[8] = _tmp97;
    _blk_out[9] = _tmp99;
    _blk_out[10] = _tmp82;
    _blk_out[11] = _tmp100;
    _blk_out[12] = _tmp86;
    _blk_out[13] = _tmp97;
    _blk_out[14] = -_tmp95;
    _blk_out[15] = _tmp101;
    _blk_out[16] = _tmp82;
    _blk_out[17] = _tmp100;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = _tmp101;
    _blk_out[21] = -_tmp11 - _tmp17 + _tmp70 + 1031403344919.0/4000000000000.0;
    _blk_out[22] = _tmp82;
    _blk_out[23] = _tmp100;
    _blk_out[24] = _tmp91;
    _blk_out[25] = _tmp82;
    _blk_out[26] = _tmp82;
    _blk_out[27] = _tmp82;
    _blk_out[28] = _tmp17 + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp92;
    _blk_out[31] = _tmp100;
    _blk_out[32] = _tmp100;
    _blk_out[33] = _tmp100;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 398 */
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
    2, {6, 6}, 36, 398,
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
    /* Intermediate terms (226) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = _tmp1*_tmp4;
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp8 = _tmp3*_tmp7;
    const double _tmp9 = _tmp6*_tmp8;
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp11 = _tmp2*_tmp7;
    const double _tmp12 = _tmp10*_tmp11;
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp15 = _tmp13*_tmp14;
    const double _tmp16 = (83427634273.0/5000000000000.0)*(wrist_2_dot*wrist_2_dot);
    const double _tmp17 = _tmp15*_tmp16;
    const double _tmp18 = _tmp0*elbow_dot;
    const double _tmp19 = 1127365727*_tmp3;
    const double _tmp20 = _tmp10*_tmp6*_tmp7;
    const double _tmp21 = _tmp1*_tmp10;
    const double _tmp22 = _tmp2*_tmp21;
    const double _tmp23 = _tmp1*_tmp6;
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp25 = 83427634273*_tmp24;
    const double _tmp26 = _tmp25*_tmp3;
    const double _tmp27 = _tmp10*_tmp23;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = _tmp15*_tmp28;
    const double _tmp30 = 83427634273*_tmp29;
    const double _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9;
    const double _tmp32 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31);
    const double _tmp34 = _tmp0*_tmp33;
    const double _tmp35 = 84555000000*_tmp28;
    const double _tmp36 = 83427634273*_tmp15;
    const double _tmp37 = _tmp3*_tmp36;
    const double _tmp38 = _tmp23*_tmp37;
    const double _tmp39 = _tmp22*_tmp36;
    const double _tmp40 = _tmp20*_tmp36;
    const double _tmp41 = _tmp11*_tmp37;
    const double _tmp42 = _tmp24*_tmp28;
    const double _tmp43 = 83427634273*_tmp42;
    const double _tmp44 = _tmp27*_tmp43;
    const double _tmp45 = _tmp43*_tmp5;
    const double _tmp46 = _tmp43*_tmp9;
    const double _tmp47 = _tmp12*_tmp43;
    const double _tmp48 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp49 = _tmp48*wrist_3_dot;
    const double _tmp50 = _tmp25*_tmp27;
    const double _tmp51 = _tmp12*_tmp25;
    const double _tmp52 = _tmp25*_tmp9;
    const double _tmp53 = _tmp25*_tmp5;
    const double _tmp54 = (_tmp28*_tmp28);
    const double _tmp55 = 83427634273*_tmp54;
    const double _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9;
    const double _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9);
    const double _tmp58 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp59 = 38824076505*_tmp5;
    const double _tmp60 = 38824076505*_tmp9;
    const double _tmp61 = 38824076505*_tmp12;
    const double _tmp62 = _tmp0*_tmp28;
    const double _tmp63 = 333710537092*_tmp62;
    const double _tmp64 = _tmp3*_tmp63;
    const double _tmp65 = _tmp23*_tmp64;
    const double _tmp66 = _tmp22*_tmp63;
    const double _tmp67 = _tmp20*_tmp63;
    const double _tmp68 = 333710537092*_tmp0;
    const double _tmp69 = _tmp15*_tmp68;
    const double _tmp70 = _tmp27*_tmp69;
    const double _tmp71 = _tmp11*_tmp3;
    const double _tmp72 = _tmp42*_tmp68;
    const double _tmp73 = _tmp71*_tmp72;
    const double _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73;
    const double _tmp75 = -_tmp74;
    const double _tmp76 = _tmp75*wrist_1_dot;
    const double _tmp77 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp78 = (wrist_1_dot*wrist_1_dot);
    const double _tmp79 = 1542852382325*_tmp23;
    const double _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79;
    const double _tmp81 = (elbow_dot*elbow_dot);
    const double _tmp82 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp83 = _tmp23*_tmp3;
    const double _tmp84 = (_tmp7*_tmp7);
    const double _tmp85 = (_tmp2*_tmp2);
    const double _tmp86 = (_tmp3*_tmp3);
    const double _tmp87 = _tmp28*_tmp84;
    const double _tmp88 = _tmp24*_tmp87;
    const double _tmp89 = _tmp28*_tmp85;
    const double _tmp90 = _tmp24*_tmp89;
    const double _tmp91 = _tmp28*_tmp86;
    const double _tmp92 = 2*_tmp87;
    const double _tmp93 = 2*_tmp89;
    const double _tmp94 = _tmp1*_tmp7;
    const double _tmp95 = _tmp15*_tmp85;
    const double _tmp96 = 2*_tmp95;
    const double _tmp97 = _tmp15*_tmp86;
    const double _tmp98 = 2*_tmp97;
    const double _tmp99 = _tmp2*_tmp6;
    const double _tmp100 = _tmp15*_tmp84;
    const double _tmp101 = 2*_tmp100;
    const double _tmp102 = _tmp10*_tmp3;
    const double _tmp103 = _tmp11*_tmp23;
    const double _tmp104 = 4*_tmp103;
    const double _tmp105 = 2*_tmp42;
    const double _tmp106 = 4*_tmp102;
    const double _tmp107 = _tmp105*_tmp94;
    const double _tmp108 = _tmp105*_tmp99;
    const double _tmp109 = _tmp102*_tmp15;
    const double _tmp110 = _tmp85*_tmp88;
    const double _tmp111 = 4*_tmp86;
    const double _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99;
    const double _tmp113 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp114 = _tmp0*shoulder_pan_dot;
    const double _tmp115 = 2*_tmp91;
    const double _tmp116 = _tmp15*_tmp54;
    const double _tmp117 = _tmp116*_tmp86;
    const double _tmp118 = _tmp15*_tmp94;
    const double _tmp119 = 2*_tmp102;
    const double _tmp120 = _tmp15*_tmp99;
    const double _tmp121 = 2*_tmp116;
    const double _tmp122 = _tmp102*_tmp121;
    const double _tmp123 = 8*_tmp86;
    const double _tmp124 = _tmp84*_tmp85;
    const double _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97;
    const double _tmp126 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp127 = 139521246075*_tmp3;
    const double _tmp128 = 279042492150*_tmp3;
    const double _tmp129 = _tmp128*_tmp84;
    const double _tmp130 = 139521246075*_tmp10;
    const double _tmp131 = _tmp84*_tmp99;
    const double _tmp132 = _tmp85*_tmp94;
    const double _tmp133 = 279042492150*_tmp10;
    const double _tmp134 = 151170247500*_tmp8;
    const double _tmp135 = _tmp1*_tmp85;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp137 = _tmp12*_tmp6;
    const double _tmp138 = _tmp23*_tmp4;
    const double _tmp139 = 333710537092*_tmp24;
    const double _tmp140 = _tmp139*_tmp94;
    const double _tmp141 = _tmp139*_tmp99;
    const double _tmp142 = _tmp102*_tmp139;
    const double _tmp143 = 333710537092*_tmp54;
    const double _tmp144 = 8592446550810*_tmp102;
    const double _tmp145 = 8592446550810*_tmp86;
    const double _tmp146 = _tmp102*_tmp124;
    const double _tmp147 = 17184893101620*_tmp86;
    const double _tmp148 = 667421074184*_tmp54;
    const double _tmp149 = _tmp131*_tmp148;
    const double _tmp150 = _tmp102*_tmp148;
    const double _tmp151 = _tmp150*_tmp84;
    const double _tmp152 = 667421074184*_tmp15;
    const double _tmp153 = _tmp132*_tmp148;
    const double _tmp154 = _tmp150*_tmp85;
    const double _tmp155 = _tmp148*_tmp86;
    const double _tmp156 = _tmp155*_tmp94;
    const double _tmp157 = _tmp155*_tmp99;
    const double _tmp158 = 667421074184*_tmp24;
    const double _tmp159 = _tmp102*_tmp158;
    const double _tmp160 = _tmp158*_tmp86;
    const double _tmp161 = 1334842148368*_tmp24;
    const double _tmp162 = _tmp146*_tmp161;
    const double _tmp163 = _tmp161*_tmp86;
    const double _tmp164 = _tmp131*_tmp163;
    const double _tmp165 = _tmp132*_tmp163;
    const double _tmp166 = 1334842148368*_tmp54;
    const double _tmp167 = 1334842148368*_tmp87;
    const double _tmp168 = _tmp166*_tmp86;
    const double _tmp169 = 2669684296736*_tmp87;
    const double _tmp170 = _tmp102*_tmp103;
    const double _tmp171 = 1334842148368*_tmp109;
    const double _tmp172 = _tmp161*_tmp170;
    const double _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97;
    const double _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173;
    const double _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99;
    const double _tmp176 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp177 = 13589453837500*_tmp1;
    const double _tmp178 = _tmp11*_tmp6;
    const double _tmp179 = 558084984300*_tmp3;
    const double _tmp180 = 558084984300*_tmp10;
    const double _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94;
    const double _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99;
    const double _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99;
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp185 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8;
    const double _tmp187 = -_tmp186;
    const double _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8;
    const double _tmp189 = -_tmp188;
    const double _tmp190 = elbow_dot*shoulder_lift_dot;
    const double _tmp191 = elbow_dot*wrist_1_dot;
    const double _tmp192 = (3556947.0/400000000000.0)*_tmp189;
    const double _tmp193 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9;
    const double _tmp195 = _tmp48*shoulder_pan_dot;
    const double _tmp196 = 84555000000*_tmp3;
    const double _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31;
    const double _tmp198 = (1.0/2500000000000.0)*_tmp126;
    const double _tmp199 = _tmp24 - 1;
    const double _tmp200 = -_tmp113*_tmp199;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp202 = _tmp15*wrist_3_dot;
    const double _tmp203 = -83427634273.0/2500000000000.0*_tmp201*_tmp202;
    const double _tmp204 = _tmp200*_tmp62;
    const double _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot;
    const double _tmp206 = (5580849843.0/800000000000.0)*_tmp3;
    const double _tmp207 = (5580849843.0/400000000000.0)*_tmp3;
    const double _tmp208 = _tmp25 + 1127365727;
    const double _tmp209 = _tmp208*_tmp32;
    const double _tmp210 = _tmp0*_tmp209;
    const double _tmp211 = _tmp199*_tmp62;
    const double _tmp212 = (83427634273.0/2500000000000.0)*_tmp211;
    const double _tmp213 = (83427634273.0/5000000000000.0)*_tmp81;
    const double _tmp214 = (83427634273.0/5000000000000.0)*_tmp211;
    const double _tmp215 = 1127365727*_tmp28;
    const double _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47;
    const double _tmp217 = -1.0/2500000000000.0*_tmp194;
    const double _tmp218 = _tmp217*shoulder_pan_dot;
    const double _tmp219 = (83427634273.0/5000000000000.0)*_tmp184;
    const double _tmp220 = _tmp208*_tmp48;
    const double _tmp221 = _tmp0*_tmp220;
    const double _tmp222 = _tmp15*_tmp201;
    const double _tmp223 = (83427634273.0/2500000000000.0)*_tmp222;
    const double _tmp224 = (83427634273.0/5000000000000.0)*_tmp222;
    const double _tmp225 = -1.0/2500000000000.0*_tmp197;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273.0/2500000000000.0*_tmp125*_tmp126 + (1.0/10000000000000.0)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1.0/20000000000000.0)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79);
    _blk_out[1] = -_tmp183*_tmp185 + (17.0/4000000000.0)*_tmp187*_tmp190 + (17.0/8000000000.0)*_tmp187*_tmp81 + (3556947.0/800000000000.0)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205;
    _blk_out[2] = -_tmp182*_tmp185 + (17.0/8000000000.0)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78;
    _blk_out[3] = -_tmp175*_tmp185 + (3556947.0/800000000000.0)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81;
    _blk_out[4] = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot;
    _blk_out[5] = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82;
    /* Total ops: 1170 */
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
    1, {6, 1}, 6, 1170,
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
    /* Intermediate terms (102) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp3 = (5580849843.0/400000000000.0)*_tmp2;
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp8 = (859244655081.0/2000000000000.0)*_tmp5;
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp11 = (83427634273.0/5000000000000.0)*_tmp10;
    const double _tmp12 = _tmp1*_tmp11;
    const double _tmp13 = _tmp11*_tmp7;
    const double _tmp14 = _tmp11*_tmp5;
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp17 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp18 = _tmp1*_tmp7;
    const double _tmp19 = (83427634273.0/2500000000000.0)*_tmp16;
    const double _tmp20 = _tmp18*_tmp19;
    const double _tmp21 = _tmp19*_tmp5;
    const double _tmp22 = _tmp1*_tmp21;
    const double _tmp23 = _tmp21*_tmp7;
    const double _tmp24 = (5580849843.0/200000000000.0)*_tmp2;
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp27 = _tmp26*_tmp6;
    const double _tmp28 = _tmp25*_tmp27;
    const double _tmp29 = _tmp0*_tmp2;
    const double _tmp30 = (60468099.0/4000000000.0)*_tmp29;
    const double _tmp31 = _tmp26*_tmp4;
    const double _tmp32 = (60468099.0/4000000000.0)*_tmp31;
    const double _tmp33 = _tmp0*_tmp31;
    const double _tmp34 = _tmp4*_tmp6;
    const double _tmp35 = _tmp25*_tmp34;
    const double _tmp36 = (83427634273.0/2500000000000.0)*_tmp10;
    const double _tmp37 = _tmp36*_tmp5;
    const double _tmp38 = _tmp18*_tmp5;
    const double _tmp39 = _tmp0*_tmp25;
    const double _tmp40 = _tmp27*_tmp39;
    const double _tmp41 = (83427634273.0/1250000000000.0)*_tmp38;
    const double _tmp42 = _tmp10*_tmp41;
    const double _tmp43 = _tmp1*_tmp35;
    const double _tmp44 = _tmp39*_tmp4;
    const double _tmp45 = _tmp29*_tmp31;
    const double _tmp46 = _tmp2*_tmp35;
    const double _tmp47 = _tmp2*_tmp43;
    const double _tmp48 = _tmp45*_tmp7;
    const double _tmp49 = _tmp40*_tmp5;
    const double _tmp50 = _tmp15*nhgen_sin(wrist_3);
    const double _tmp51 = _tmp50*_tmp9;
    const double _tmp52 = (83427634273.0/2500000000000.0)*_tmp51;
    const double _tmp53 = _tmp0*_tmp26;
    const double _tmp54 = _tmp25*_tmp6;
    const double _tmp55 = _tmp2*_tmp4;
    const double _tmp56 = _tmp19*_tmp40;
    const double _tmp57 = _tmp19*_tmp45;
    const double _tmp58 = _tmp19*_tmp46;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp16;
    const double _tmp60 = _tmp47*_tmp59;
    const double _tmp61 = _tmp48*_tmp59;
    const double _tmp62 = _tmp49*_tmp59;
    const double _tmp63 = (83427634273.0/1250000000000.0)*_tmp10;
    const double _tmp64 = (83427634273.0/1250000000000.0)*_tmp51;
    const double _tmp65 = _tmp1*_tmp64;
    const double _tmp66 = _tmp64*_tmp7;
    const double _tmp67 = _tmp5*_tmp64;
    const double _tmp68 = (83427634273.0/625000000000.0)*_tmp51;
    const double _tmp69 = _tmp5*_tmp68;
    const double _tmp70 = _tmp11*_tmp16;
    const double _tmp71 = _tmp11 - _tmp70;
    const double _tmp72 = _tmp25*_tmp26;
    const double _tmp73 = _tmp4*_tmp72;
    const double _tmp74 = (7764815301.0/4000000000000.0)*_tmp2;
    const double _tmp75 = _tmp0*_tmp34;
    const double _tmp76 = _tmp2*_tmp72;
    const double _tmp77 = nhgen_sin(wrist_2);
    const double _tmp78 = (83427634273.0/5000000000000.0)*_tmp77;
    const double _tmp79 = _tmp78*_tmp9;
    const double _tmp80 = _tmp27*_tmp4;
    const double _tmp81 = _tmp29*_tmp6;
    const double _tmp82 = _tmp50*_tmp78;
    const double _tmp83 = _tmp2*_tmp82;
    const double _tmp84 = _tmp17*_tmp77*_tmp9;
    const double _tmp85 = -_tmp27*_tmp74 + _tmp27*_tmp83 - _tmp39*_tmp74 + _tmp39*_tmp83 + _tmp44*_tmp79 - _tmp44*_tmp84 + _tmp73*_tmp82 - 7764815301.0/4000000000000.0*_tmp73 - _tmp75*_tmp82 + (7764815301.0/4000000000000.0)*_tmp75 - _tmp76*_tmp79 + _tmp76*_tmp84 + _tmp79*_tmp80 + _tmp79*_tmp81 - _tmp80*_tmp84 - _tmp81*_tmp84;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp88 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp89 = _tmp17*_tmp2;
    const double _tmp90 = (83427634273.0/5000000000000.0)*_tmp51;
    const double _tmp91 = _tmp17*_tmp73 - _tmp17*_tmp75 + _tmp27*_tmp88 + _tmp27*_tmp89 + _tmp39*_tmp88 + _tmp39*_tmp89 + _tmp44*_tmp90 + (1182782365727.0/5000000000000.0)*_tmp73 - 1182782365727.0/5000000000000.0*_tmp75 - _tmp76*_tmp90 + _tmp80*_tmp90 + _tmp81*_tmp90;
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(_tmp2*_tmp25*_tmp26 - _tmp44 - _tmp80 - _tmp81);
    const double _tmp93 = _tmp17 + _tmp71;
    const double _tmp94 = _tmp3 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp100 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp101 = -_tmp98;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = (1087156307.0/800000000.0)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp54*_tmp69 - _tmp1*_tmp8 - 753491575809.0/2000000000000.0*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 - _tmp18*_tmp55*_tmp68 + (753491575809.0/1000000000000.0)*_tmp18 + _tmp2*_tmp27*_tmp44*_tmp68 + (60468099.0/4000000000.0)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307.0/800000000.0*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843.0/200000000000.0*_tmp33*_tmp7 + (5580849843.0/400000000000.0)*_tmp33 + (5580849843.0/400000000000.0)*_tmp35 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp46 + _tmp37*_tmp7 + (859244655081.0/1000000000000.0)*_tmp38 - 753491575809.0/1000000000000.0*_tmp40 - _tmp42 - 5580849843.0/200000000000.0*_tmp43 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 + (859244655081.0/2000000000000.0)*_tmp46 + _tmp47*_tmp63 - 859244655081.0/1000000000000.0*_tmp47 + _tmp48*_tmp63 - 859244655081.0/1000000000000.0*_tmp48 + _tmp49*_tmp63 - 859244655081.0/1000000000000.0*_tmp49 + (859244655081.0/4000000000000.0)*_tmp5 - _tmp52*_tmp53 - _tmp52*_tmp54 - _tmp52*_tmp55 + _tmp53*_tmp66 + _tmp53*_tmp67 - _tmp53*_tmp69*_tmp7 + _tmp54*_tmp65 + _tmp54*_tmp67 + _tmp55*_tmp65 + _tmp55*_tmp66 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 - _tmp7*_tmp8 + (2756547501011.0/2000000000000.0)*_tmp7 + _tmp71 + 20623041469853.0/20000000000000.0;
    _blk_out[1] = _tmp87;
    _blk_out[2] = _tmp86;
    _blk_out[3] = _tmp85;
    _blk_out[4] = _tmp91;
    _blk_out[5] = _tmp92;
    _blk_out[6] = _tmp87;
    _blk_out[7] = (1087156307.0/800000000.0)*_tmp0 - _tmp30 - _tmp32 - _tmp94 + 5247259452629.0/2000000000000.0;
    _blk_out[8] = _tmp97;
    _blk_out[9] = _tmp99;
    _blk_out[10] = _tmp82;
    _blk_out[11] = _tmp100;
    _blk_out[12] = _tmp86;
    _blk_out[13] = _tmp97;
    _blk_out[14] = -_tmp95;
    _blk_out[15] = _tmp101;
    _blk_out[16] = _tmp82;
    _blk_out[17] = _tmp100;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = _tmp101;
    _blk_out[21] = -_tmp11 - _tmp17 + _tmp70 + 1031403344919.0/4000000000000.0;
    _blk_out[22] = _tmp82;
    _blk_out[23] = _tmp100;
    _blk_out[24] = _tmp91;
    _blk_out[25] = _tmp82;
    _blk_out[26] = _tmp82;
    _blk_out[27] = _tmp82;
    _blk_out[28] = _tmp17 + 1182782365727.0/5000000000000.0;
    _blk_out[30] = _tmp92;
    _blk_out[31] = _tmp100;
    _blk_out[32] = _tmp100;
    _blk_out[33] = _tmp100;
    _blk_out[35] = 85682365727.0/5000000000000.0;
    /* Total ops: 398 */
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
    2, {6, 6}, 36, 398,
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
    /* Intermediate terms (226) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = _tmp1*_tmp4;
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp8 = _tmp3*_tmp7;
    const double _tmp9 = _tmp6*_tmp8;
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp11 = _tmp2*_tmp7;
    const double _tmp12 = _tmp10*_tmp11;
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp15 = _tmp13*_tmp14;
    const double _tmp16 = (83427634273.0/5000000000000.0)*(wrist_2_dot*wrist_2_dot);
    const double _tmp17 = _tmp15*_tmp16;
    const double _tmp18 = _tmp0*elbow_dot;
    const double _tmp19 = 1127365727*_tmp3;
    const double _tmp20 = _tmp10*_tmp6*_tmp7;
    const double _tmp21 = _tmp1*_tmp10;
    const double _tmp22 = _tmp2*_tmp21;
    const double _tmp23 = _tmp1*_tmp6;
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp25 = 83427634273*_tmp24;
    const double _tmp26 = _tmp25*_tmp3;
    const double _tmp27 = _tmp10*_tmp23;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = _tmp15*_tmp28;
    const double _tmp30 = 83427634273*_tmp29;
    const double _tmp31 = -_tmp11*_tmp26 + _tmp12*_tmp30 + _tmp20*_tmp25 + _tmp22*_tmp25 + _tmp23*_tmp26 - _tmp27*_tmp30 + _tmp30*_tmp5 + _tmp30*_tmp9;
    const double _tmp32 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp32*(-_tmp11*_tmp19 + _tmp19*_tmp23 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31);
    const double _tmp34 = _tmp0*_tmp33;
    const double _tmp35 = 84555000000*_tmp28;
    const double _tmp36 = 83427634273*_tmp15;
    const double _tmp37 = _tmp3*_tmp36;
    const double _tmp38 = _tmp23*_tmp37;
    const double _tmp39 = _tmp22*_tmp36;
    const double _tmp40 = _tmp20*_tmp36;
    const double _tmp41 = _tmp11*_tmp37;
    const double _tmp42 = _tmp24*_tmp28;
    const double _tmp43 = 83427634273*_tmp42;
    const double _tmp44 = _tmp27*_tmp43;
    const double _tmp45 = _tmp43*_tmp5;
    const double _tmp46 = _tmp43*_tmp9;
    const double _tmp47 = _tmp12*_tmp43;
    const double _tmp48 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp49 = _tmp48*wrist_3_dot;
    const double _tmp50 = _tmp25*_tmp27;
    const double _tmp51 = _tmp12*_tmp25;
    const double _tmp52 = _tmp25*_tmp9;
    const double _tmp53 = _tmp25*_tmp5;
    const double _tmp54 = (_tmp28*_tmp28);
    const double _tmp55 = 83427634273*_tmp54;
    const double _tmp56 = _tmp12*_tmp55 - _tmp27*_tmp55 + _tmp5*_tmp55 + _tmp50*_tmp54 - _tmp51*_tmp54 - _tmp52*_tmp54 - _tmp53*_tmp54 + _tmp55*_tmp9;
    const double _tmp57 = _tmp48*(549677365727*_tmp12 - 549677365727*_tmp27 + 549677365727*_tmp5 - _tmp50 + _tmp51 + _tmp52 + _tmp53 + _tmp56 + 549677365727*_tmp9);
    const double _tmp58 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp59 = 38824076505*_tmp5;
    const double _tmp60 = 38824076505*_tmp9;
    const double _tmp61 = 38824076505*_tmp12;
    const double _tmp62 = _tmp0*_tmp28;
    const double _tmp63 = 333710537092*_tmp62;
    const double _tmp64 = _tmp3*_tmp63;
    const double _tmp65 = _tmp23*_tmp64;
    const double _tmp66 = _tmp22*_tmp63;
    const double _tmp67 = _tmp20*_tmp63;
    const double _tmp68 = 333710537092*_tmp0;
    const double _tmp69 = _tmp15*_tmp68;
    const double _tmp70 = _tmp27*_tmp69;
    const double _tmp71 = _tmp11*_tmp3;
    const double _tmp72 = _tmp42*_tmp68;
    const double _tmp73 = _tmp71*_tmp72;
    const double _tmp74 = -333710537092*_tmp0*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28 - 333710537092*_tmp0*_tmp1*_tmp13*_tmp14*_tmp2*_tmp3 - 333710537092*_tmp0*_tmp1*_tmp24*_tmp28*_tmp3*_tmp6 - 333710537092*_tmp0*_tmp10*_tmp13*_tmp14*_tmp2*_tmp7 - 333710537092*_tmp0*_tmp10*_tmp24*_tmp28*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp13*_tmp14*_tmp3*_tmp6*_tmp7 - 333710537092*_tmp0*_tmp2*_tmp28*_tmp3*_tmp7 - 38824076505*_tmp1*_tmp10*_tmp6 + _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73;
    const double _tmp75 = -_tmp74;
    const double _tmp76 = _tmp75*wrist_1_dot;
    const double _tmp77 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp78 = (wrist_1_dot*wrist_1_dot);
    const double _tmp79 = 1542852382325*_tmp23;
    const double _tmp80 = 1542852382325*_tmp2*_tmp7 - _tmp74 - _tmp79;
    const double _tmp81 = (elbow_dot*elbow_dot);
    const double _tmp82 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp83 = _tmp23*_tmp3;
    const double _tmp84 = (_tmp7*_tmp7);
    const double _tmp85 = (_tmp2*_tmp2);
    const double _tmp86 = (_tmp3*_tmp3);
    const double _tmp87 = _tmp28*_tmp84;
    const double _tmp88 = _tmp24*_tmp87;
    const double _tmp89 = _tmp28*_tmp85;
    const double _tmp90 = _tmp24*_tmp89;
    const double _tmp91 = _tmp28*_tmp86;
    const double _tmp92 = 2*_tmp87;
    const double _tmp93 = 2*_tmp89;
    const double _tmp94 = _tmp1*_tmp7;
    const double _tmp95 = _tmp15*_tmp85;
    const double _tmp96 = 2*_tmp95;
    const double _tmp97 = _tmp15*_tmp86;
    const double _tmp98 = 2*_tmp97;
    const double _tmp99 = _tmp2*_tmp6;
    const double _tmp100 = _tmp15*_tmp84;
    const double _tmp101 = 2*_tmp100;
    const double _tmp102 = _tmp10*_tmp3;
    const double _tmp103 = _tmp11*_tmp23;
    const double _tmp104 = 4*_tmp103;
    const double _tmp105 = 2*_tmp42;
    const double _tmp106 = 4*_tmp102;
    const double _tmp107 = _tmp105*_tmp94;
    const double _tmp108 = _tmp105*_tmp99;
    const double _tmp109 = _tmp102*_tmp15;
    const double _tmp110 = _tmp85*_tmp88;
    const double _tmp111 = 4*_tmp86;
    const double _tmp112 = -4*_tmp1*_tmp10*_tmp24*_tmp28*_tmp3*_tmp7*_tmp85 - 2*_tmp1*_tmp10*_tmp28*_tmp3*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp13*_tmp14*_tmp7 - 4*_tmp1*_tmp2*_tmp24*_tmp28*_tmp6*_tmp7*_tmp86 - 2*_tmp1*_tmp2*_tmp28*_tmp6*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp13*_tmp14*_tmp3 - 4*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp84 - 2*_tmp10*_tmp2*_tmp28*_tmp3*_tmp6 + _tmp101*_tmp102 + _tmp101*_tmp99 + _tmp102*_tmp107 + _tmp102*_tmp108 + _tmp102*_tmp96 + _tmp103*_tmp105 + _tmp104*_tmp109 + _tmp104*_tmp91 + _tmp106*_tmp87*_tmp99 + _tmp106*_tmp89*_tmp94 + _tmp110*_tmp111 - 4*_tmp13*_tmp14*_tmp2*_tmp6*_tmp84*_tmp86 - _tmp13*_tmp14*_tmp2*_tmp6 - 2*_tmp24*_tmp28*_tmp84*_tmp85 - 2*_tmp24*_tmp28*_tmp84*_tmp86 - 2*_tmp24*_tmp28*_tmp85*_tmp86 - _tmp24*_tmp28 + _tmp24*_tmp91 - 4*_tmp28*_tmp84*_tmp85*_tmp86 - _tmp28*_tmp84 - _tmp28*_tmp85 - _tmp28*_tmp86 + _tmp28 + _tmp85*_tmp92 + _tmp86*_tmp92 + _tmp86*_tmp93 + _tmp88 + _tmp90 + _tmp94*_tmp96 + _tmp94*_tmp98 + _tmp98*_tmp99;
    const double _tmp113 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp114 = _tmp0*shoulder_pan_dot;
    const double _tmp115 = 2*_tmp91;
    const double _tmp116 = _tmp15*_tmp54;
    const double _tmp117 = _tmp116*_tmp86;
    const double _tmp118 = _tmp15*_tmp94;
    const double _tmp119 = 2*_tmp102;
    const double _tmp120 = _tmp15*_tmp99;
    const double _tmp121 = 2*_tmp116;
    const double _tmp122 = _tmp102*_tmp121;
    const double _tmp123 = 8*_tmp86;
    const double _tmp124 = _tmp84*_tmp85;
    const double _tmp125 = -4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp54*_tmp7*_tmp85 - 4*_tmp1*_tmp10*_tmp13*_tmp14*_tmp3*_tmp7*_tmp85 - 8*_tmp1*_tmp10*_tmp2*_tmp24*_tmp28*_tmp3*_tmp6*_tmp7 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp54*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp13*_tmp14*_tmp2*_tmp6*_tmp7*_tmp86 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp85 - 4*_tmp1*_tmp24*_tmp28*_tmp7*_tmp86 - 4*_tmp1*_tmp28*_tmp7*_tmp85*_tmp86 - _tmp1*_tmp28*_tmp7 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp54*_tmp6*_tmp84 - 4*_tmp10*_tmp13*_tmp14*_tmp2*_tmp3*_tmp6*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp84 - 4*_tmp10*_tmp24*_tmp28*_tmp3*_tmp85 - 4*_tmp10*_tmp28*_tmp3*_tmp84*_tmp85 - _tmp10*_tmp28*_tmp3 + _tmp100*_tmp111*_tmp85 + _tmp100 + _tmp102*_tmp104*_tmp28 + _tmp102*_tmp105 + 8*_tmp102*_tmp110 + _tmp102*_tmp92 + _tmp102*_tmp93 + _tmp103*_tmp121 + 2*_tmp103*_tmp15 + _tmp107 + _tmp108 + _tmp115*_tmp94 + _tmp115*_tmp99 + _tmp116*_tmp84 + _tmp116*_tmp85 + 4*_tmp117*_tmp124 + _tmp117 + _tmp118*_tmp119 + _tmp119*_tmp120 + _tmp122*_tmp94 + _tmp122*_tmp99 + _tmp123*_tmp88*_tmp99 + _tmp123*_tmp90*_tmp94 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp54*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp54*_tmp85*_tmp86 - _tmp13*_tmp14*_tmp54 - 2*_tmp13*_tmp14*_tmp84*_tmp85 - 2*_tmp13*_tmp14*_tmp84*_tmp86 - 2*_tmp13*_tmp14*_tmp85*_tmp86 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp84 - 4*_tmp2*_tmp24*_tmp28*_tmp6*_tmp86 - 4*_tmp2*_tmp28*_tmp6*_tmp84*_tmp86 - _tmp2*_tmp28*_tmp6 + _tmp92*_tmp99 + _tmp93*_tmp94 + _tmp95 + _tmp97;
    const double _tmp126 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp127 = 139521246075*_tmp3;
    const double _tmp128 = 279042492150*_tmp3;
    const double _tmp129 = _tmp128*_tmp84;
    const double _tmp130 = 139521246075*_tmp10;
    const double _tmp131 = _tmp84*_tmp99;
    const double _tmp132 = _tmp85*_tmp94;
    const double _tmp133 = 279042492150*_tmp10;
    const double _tmp134 = 151170247500*_tmp8;
    const double _tmp135 = _tmp1*_tmp85;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp137 = _tmp12*_tmp6;
    const double _tmp138 = _tmp23*_tmp4;
    const double _tmp139 = 333710537092*_tmp24;
    const double _tmp140 = _tmp139*_tmp94;
    const double _tmp141 = _tmp139*_tmp99;
    const double _tmp142 = _tmp102*_tmp139;
    const double _tmp143 = 333710537092*_tmp54;
    const double _tmp144 = 8592446550810*_tmp102;
    const double _tmp145 = 8592446550810*_tmp86;
    const double _tmp146 = _tmp102*_tmp124;
    const double _tmp147 = 17184893101620*_tmp86;
    const double _tmp148 = 667421074184*_tmp54;
    const double _tmp149 = _tmp131*_tmp148;
    const double _tmp150 = _tmp102*_tmp148;
    const double _tmp151 = _tmp150*_tmp84;
    const double _tmp152 = 667421074184*_tmp15;
    const double _tmp153 = _tmp132*_tmp148;
    const double _tmp154 = _tmp150*_tmp85;
    const double _tmp155 = _tmp148*_tmp86;
    const double _tmp156 = _tmp155*_tmp94;
    const double _tmp157 = _tmp155*_tmp99;
    const double _tmp158 = 667421074184*_tmp24;
    const double _tmp159 = _tmp102*_tmp158;
    const double _tmp160 = _tmp158*_tmp86;
    const double _tmp161 = 1334842148368*_tmp24;
    const double _tmp162 = _tmp146*_tmp161;
    const double _tmp163 = _tmp161*_tmp86;
    const double _tmp164 = _tmp131*_tmp163;
    const double _tmp165 = _tmp132*_tmp163;
    const double _tmp166 = 1334842148368*_tmp54;
    const double _tmp167 = 1334842148368*_tmp87;
    const double _tmp168 = _tmp166*_tmp86;
    const double _tmp169 = 2669684296736*_tmp87;
    const double _tmp170 = _tmp102*_tmp103;
    const double _tmp171 = 1334842148368*_tmp109;
    const double _tmp172 = _tmp161*_tmp170;
    const double _tmp173 = 2669684296736*_tmp102*_tmp118*_tmp89 + _tmp102*_tmp120*_tmp169 + _tmp102*_tmp143 - 4296223275405*_tmp102 + 2669684296736*_tmp103*_tmp15*_tmp91 - 1334842148368*_tmp103*_tmp29 - _tmp127 - _tmp131*_tmp147 + _tmp131*_tmp158 + _tmp131*_tmp168 - _tmp132*_tmp147 + _tmp132*_tmp158 + _tmp132*_tmp168 - _tmp140*_tmp54 - _tmp140 - _tmp141*_tmp54 - _tmp141 - _tmp142*_tmp54 - _tmp142 + _tmp143*_tmp94 + _tmp143*_tmp99 + _tmp144*_tmp84 + _tmp144*_tmp85 + _tmp145*_tmp94 + _tmp145*_tmp99 + _tmp146*_tmp166 - 17184893101620*_tmp146 + _tmp149*_tmp24 - _tmp149 + _tmp151*_tmp24 - _tmp151 - _tmp152*_tmp87 - _tmp152*_tmp89 - _tmp152*_tmp91 + _tmp153*_tmp24 - _tmp153 + _tmp154*_tmp24 - _tmp154 + _tmp156*_tmp24 - _tmp156 + _tmp157*_tmp24 - _tmp157 + _tmp159*_tmp84 + _tmp159*_tmp85 + _tmp160*_tmp94 + _tmp160*_tmp99 - _tmp162*_tmp54 - _tmp162 - _tmp164*_tmp54 - _tmp164 - _tmp165*_tmp54 - _tmp165 - _tmp166*_tmp170 + _tmp167*_tmp95 + _tmp167*_tmp97 - _tmp169*_tmp86*_tmp95 + 17184893101620*_tmp170 - _tmp171*_tmp28*_tmp94 - _tmp171*_tmp28*_tmp99 + _tmp172*_tmp54 + _tmp172 + 333710537092*_tmp29 + 1334842148368*_tmp89*_tmp97;
    const double _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173;
    const double _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp84 + _tmp127*_tmp85 - _tmp129*_tmp85 - _tmp130*_tmp94 - _tmp130*_tmp99 + _tmp131*_tmp133 + 8592446550810*_tmp131 + _tmp132*_tmp133 + 8592446550810*_tmp132 + _tmp174 - 4296223275405*_tmp94 - 4296223275405*_tmp99;
    const double _tmp176 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp177 = 13589453837500*_tmp1;
    const double _tmp178 = _tmp11*_tmp6;
    const double _tmp179 = 558084984300*_tmp3;
    const double _tmp180 = 558084984300*_tmp10;
    const double _tmp181 = _tmp103*_tmp179 - _tmp124*_tmp179 + _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp180 - 15069831516180*_tmp131 + _tmp132*_tmp180 - 15069831516180*_tmp132 - _tmp133*_tmp94 - _tmp133*_tmp99 + 7534915758090*_tmp94;
    const double _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp99;
    const double _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 151170247500*_tmp21 - 302340495000*_tmp8*_tmp85 - 27565475010110*_tmp99;
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp185 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp186 = -3556947*_tmp1*_tmp10 + 319751855*_tmp1 + 3556947*_tmp8;
    const double _tmp187 = -_tmp186;
    const double _tmp188 = -1700*_tmp1*_tmp10 + 1569*_tmp3 + 1700*_tmp8;
    const double _tmp189 = -_tmp188;
    const double _tmp190 = elbow_dot*shoulder_lift_dot;
    const double _tmp191 = elbow_dot*wrist_1_dot;
    const double _tmp192 = (3556947.0/400000000000.0)*_tmp189;
    const double _tmp193 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp194 = -633105000000*_tmp12 + _tmp20*_tmp30 + _tmp22*_tmp30 + 633105000000*_tmp27 - _tmp30*_tmp71 + _tmp30*_tmp83 - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9;
    const double _tmp195 = _tmp48*shoulder_pan_dot;
    const double _tmp196 = 84555000000*_tmp3;
    const double _tmp197 = _tmp11*_tmp196 - _tmp196*_tmp23 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31;
    const double _tmp198 = (1.0/2500000000000.0)*_tmp126;
    const double _tmp199 = _tmp24 - 1;
    const double _tmp200 = -_tmp113*_tmp199;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp202 = _tmp15*wrist_3_dot;
    const double _tmp203 = -83427634273.0/2500000000000.0*_tmp201*_tmp202;
    const double _tmp204 = _tmp200*_tmp62;
    const double _tmp205 = _tmp0*_tmp197*_tmp198 + _tmp0*_tmp49*(_tmp25 - 84555000000) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*elbow_dot + _tmp203*shoulder_lift_dot + _tmp203*wrist_1_dot + _tmp204*shoulder_lift_dot + _tmp204*wrist_1_dot;
    const double _tmp206 = (5580849843.0/800000000000.0)*_tmp3;
    const double _tmp207 = (5580849843.0/400000000000.0)*_tmp3;
    const double _tmp208 = _tmp25 + 1127365727;
    const double _tmp209 = _tmp208*_tmp32;
    const double _tmp210 = _tmp0*_tmp209;
    const double _tmp211 = _tmp199*_tmp62;
    const double _tmp212 = (83427634273.0/2500000000000.0)*_tmp211;
    const double _tmp213 = (83427634273.0/5000000000000.0)*_tmp81;
    const double _tmp214 = (83427634273.0/5000000000000.0)*_tmp211;
    const double _tmp215 = 1127365727*_tmp28;
    const double _tmp216 = _tmp12*_tmp215 - _tmp215*_tmp27 + _tmp215*_tmp5 + _tmp215*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47;
    const double _tmp217 = -1.0/2500000000000.0*_tmp194;
    const double _tmp218 = _tmp217*shoulder_pan_dot;
    const double _tmp219 = (83427634273.0/5000000000000.0)*_tmp184;
    const double _tmp220 = _tmp208*_tmp48;
    const double _tmp221 = _tmp0*_tmp220;
    const double _tmp222 = _tmp15*_tmp201;
    const double _tmp223 = (83427634273.0/2500000000000.0)*_tmp222;
    const double _tmp224 = (83427634273.0/5000000000000.0)*_tmp222;
    const double _tmp225 = -1.0/2500000000000.0*_tmp197;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp12 - _tmp5 - _tmp9) - _tmp112*_tmp113*_tmp114 - 83427634273.0/2500000000000.0*_tmp125*_tmp126 + (1.0/10000000000000.0)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp182*_tmp58*shoulder_pan_dot + _tmp183*_tmp77*shoulder_pan_dot + _tmp34*shoulder_lift_dot + _tmp34*wrist_1_dot + _tmp49*(84555000000*_tmp1*_tmp10*_tmp28*_tmp6 - _tmp12*_tmp35 - _tmp35*_tmp5 - _tmp35*_tmp9 - _tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47) + _tmp57*elbow_dot + _tmp57*shoulder_lift_dot + _tmp57*wrist_1_dot + _tmp58*_tmp76 + _tmp58*_tmp80*shoulder_lift_dot + (1.0/20000000000000.0)*_tmp75*_tmp78 + _tmp76*_tmp77 + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(_tmp11*_tmp64 + 1542852382325*_tmp11 + _tmp12*_tmp69 + 8169984177500*_tmp2 + _tmp20*_tmp72 + _tmp22*_tmp72 + 38824076505*_tmp27 + _tmp5*_tmp69 - _tmp59 - _tmp60 - _tmp61 - _tmp65 - _tmp66 - _tmp67 + _tmp69*_tmp9 - _tmp70 + _tmp72*_tmp83 - _tmp73 - _tmp79);
    _blk_out[1] = -_tmp183*_tmp185 + (17.0/4000000000.0)*_tmp187*_tmp190 + (17.0/8000000000.0)*_tmp187*_tmp81 + (3556947.0/800000000000.0)*_tmp189*_tmp78 + _tmp191*_tmp192 + _tmp192*_tmp193 + _tmp205;
    _blk_out[2] = -_tmp182*_tmp185 + (17.0/8000000000.0)*_tmp186*_tmp82 - _tmp191*_tmp207 - _tmp193*_tmp207 + _tmp205 - _tmp206*_tmp78;
    _blk_out[3] = -_tmp175*_tmp185 + (3556947.0/800000000000.0)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81;
    _blk_out[4] = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp190*_tmp212 + _tmp191*_tmp212 + _tmp193*_tmp212 + _tmp198*_tmp216 + _tmp210*shoulder_lift_dot + _tmp210*wrist_1_dot + _tmp211*_tmp213 + _tmp214*_tmp78 + _tmp214*_tmp82 + _tmp218*elbow_dot + _tmp218*shoulder_lift_dot;
    _blk_out[5] = _tmp0*_tmp176*_tmp225 + _tmp114*_tmp225*shoulder_lift_dot + _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 + _tmp18*_tmp225*shoulder_pan_dot + _tmp190*_tmp223 + _tmp191*_tmp223 + _tmp193*_tmp223 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*shoulder_lift_dot - _tmp221*wrist_1_dot + _tmp224*_tmp78 + _tmp224*_tmp82;
    /* Total ops: 1170 */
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
    1, {6, 1}, 6, 1170,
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
    /* Intermediate terms (100) */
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
    const double _tmp10 = (_tmp0*_tmp0);
    const double _tmp11 = 333710537092*_tmp10;
    const double _tmp12 = 333710537092*_tmp8;
    const double _tmp13 = _tmp11*_tmp8;
    const double _tmp14 = nhgen_sin(wrist_1);
    const double _tmp15 = 139521246075*_tmp14;
    const double _tmp16 = _tmp11 - _tmp13;
    const double _tmp17 = _tmp12 + _tmp15 + _tmp16 - 5157016724595;
    const double _tmp18 = (1.0/20000000000000.0)*elbow_dot;
    const double _tmp19 = -166855268546*_tmp10*_tmp8 + 166855268546*_tmp10 + _tmp15 + 166855268546*_tmp8;
    const double _tmp20 = _tmp19 - 8535027879045;
    const double _tmp21 = nhgen_cos(shoulder_lift);
    const double _tmp22 = nhgen_cos(wrist_1);
    const double _tmp23 = nhgen_sin(elbow);
    const double _tmp24 = _tmp22*_tmp23;
    const double _tmp25 = _tmp21*_tmp24;
    const double _tmp26 = nhgen_cos(elbow);
    const double _tmp27 = nhgen_sin(shoulder_lift);
    const double _tmp28 = _tmp26*_tmp27;
    const double _tmp29 = _tmp22*_tmp28;
    const double _tmp30 = _tmp14*_tmp26;
    const double _tmp31 = _tmp21*_tmp30;
    const double _tmp32 = 151170247500*_tmp24 + 151170247500*_tmp30;
    const double _tmp33 = (1.0/20000000000000.0)*shoulder_lift_dot;
    const double _tmp34 = 1182782365727*_tmp27;
    const double _tmp35 = _tmp21*_tmp23;
    const double _tmp36 = _tmp14*_tmp35;
    const double _tmp37 = _tmp21*_tmp22;
    const double _tmp38 = _tmp26*_tmp37;
    const double _tmp39 = _tmp27*_tmp9;
    const double _tmp40 = _tmp14*_tmp27;
    const double _tmp41 = _tmp23*_tmp40;
    const double _tmp42 = _tmp0*_tmp5;
    const double _tmp43 = 83427634273*_tmp42;
    const double _tmp44 = 38824076505*_tmp27;
    const double _tmp45 = _tmp0*_tmp3;
    const double _tmp46 = 333710537092*_tmp45;
    const double _tmp47 = 333710537092*_tmp6;
    const double _tmp48 = _tmp27*_tmp47;
    const double _tmp49 = _tmp12*_tmp45;
    const double _tmp50 = -_tmp24*_tmp44 + _tmp24*_tmp48 + _tmp25*_tmp46 - _tmp25*_tmp49 + _tmp29*_tmp46 - _tmp29*_tmp49 - _tmp30*_tmp44 + _tmp30*_tmp48 + _tmp31*_tmp46 - _tmp31*_tmp49 + _tmp36*_tmp47 - 38824076505*_tmp36 - _tmp38*_tmp47 + 38824076505*_tmp38 - _tmp41*_tmp46 + _tmp41*_tmp49;
    const double _tmp51 = 1542852382325*_tmp28 + 1542852382325*_tmp35 + _tmp50;
    const double _tmp52 = (_tmp26*_tmp26);
    const double _tmp53 = 279042492150*_tmp14;
    const double _tmp54 = (_tmp22*_tmp22);
    const double _tmp55 = (_tmp21*_tmp21);
    const double _tmp56 = 8592446550810*_tmp54;
    const double _tmp57 = _tmp11*_tmp52;
    const double _tmp58 = _tmp11*_tmp55;
    const double _tmp59 = _tmp11*_tmp54;
    const double _tmp60 = _tmp52*_tmp55;
    const double _tmp61 = _tmp26*_tmp55;
    const double _tmp62 = _tmp27*_tmp35;
    const double _tmp63 = 667421074184*_tmp8;
    const double _tmp64 = _tmp60*_tmp63;
    const double _tmp65 = _tmp54*_tmp63;
    const double _tmp66 = _tmp52*_tmp65;
    const double _tmp67 = _tmp55*_tmp65;
    const double _tmp68 = _tmp14*_tmp60;
    const double _tmp69 = 302340495000*_tmp55;
    const double _tmp70 = _tmp27*_tmp37;
    const double _tmp71 = 667421074184*_tmp10;
    const double _tmp72 = _tmp54*_tmp71;
    const double _tmp73 = _tmp54*_tmp60;
    const double _tmp74 = _tmp28*_tmp35;
    const double _tmp75 = 1334842148368*_tmp73;
    const double _tmp76 = _tmp10*_tmp75;
    const double _tmp77 = _tmp24*_tmp30;
    const double _tmp78 = _tmp37*_tmp40;
    const double _tmp79 = _tmp52*_tmp78;
    const double _tmp80 = _tmp55*_tmp77;
    const double _tmp81 = _tmp54*_tmp74;
    const double _tmp82 = 667421074184*_tmp42;
    const double _tmp83 = _tmp23*_tmp26;
    const double _tmp84 = _tmp21*_tmp27;
    const double _tmp85 = _tmp14*_tmp22;
    const double _tmp86 = _tmp63*_tmp74;
    const double _tmp87 = _tmp63*_tmp77;
    const double _tmp88 = _tmp63*_tmp78;
    const double _tmp89 = 1334842148368*_tmp8;
    const double _tmp90 = _tmp79*_tmp89;
    const double _tmp91 = _tmp80*_tmp89;
    const double _tmp92 = _tmp81*_tmp89;
    const double _tmp93 = 1334842148368*_tmp10;
    const double _tmp94 = 1334842148368*_tmp42;
    const double _tmp95 = _tmp52*_tmp94;
    const double _tmp96 = _tmp23*_tmp61;
    const double _tmp97 = _tmp54*_tmp94;
    const double _tmp98 = 2669684296736*_tmp42;
    const double _tmp99 = _tmp54*_tmp98;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = _tmp1*_tmp3*shoulder_pan_dot*(_tmp14*_tmp23*_tmp27 - _tmp25 - _tmp29 - _tmp31) - _tmp17*_tmp18*wrist_1_dot + _tmp18*_tmp51*shoulder_pan_dot + _tmp2*elbow_dot + _tmp2*shoulder_lift_dot + _tmp2*wrist_1_dot - 1.0/20000000000000.0*_tmp20*(elbow_dot*elbow_dot) + _tmp33*shoulder_pan_dot*(8169984177500*_tmp27 + _tmp51) + _tmp33*wrist_1_dot*(-_tmp17 - _tmp32) + (1.0/20000000000000.0)*_tmp50*shoulder_pan_dot*wrist_1_dot + _tmp7*elbow_dot + _tmp7*shoulder_lift_dot + _tmp7*wrist_1_dot + (1.0/10000000000000.0)*elbow_dot*shoulder_lift_dot*(-_tmp20 - 75585123750*_tmp24 + 6794726918750*_tmp26 - 75585123750*_tmp30) + (1.0/20000000000000.0)*(shoulder_lift_dot*shoulder_lift_dot)*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + (1.0/40000000000000.0)*(shoulder_pan_dot*shoulder_pan_dot)*(-_tmp10*_tmp64 - _tmp10*_tmp66 - _tmp10*_tmp67 + _tmp10*_tmp86 + _tmp10*_tmp87 + _tmp10*_tmp88 - _tmp10*_tmp90 - _tmp10*_tmp91 - _tmp10*_tmp92 + _tmp12*_tmp52 + _tmp12*_tmp54 + _tmp12*_tmp55 + _tmp16 - 302340495000*_tmp21*_tmp29 - _tmp22*_tmp68*_tmp98 + 279042492150*_tmp24*_tmp26 + _tmp24*_tmp27*_tmp31*_tmp98 - 558084984300*_tmp24*_tmp61 - _tmp24*_tmp69 + 558084984300*_tmp30*_tmp62 - _tmp30*_tmp69 + 302340495000*_tmp35*_tmp40 + _tmp52*_tmp53 - _tmp52*_tmp56 - 558084984300*_tmp52*_tmp70 + _tmp52*_tmp72 - _tmp52*_tmp84*_tmp99 - 7534915758090*_tmp52 + _tmp53*_tmp55 - _tmp53 + 4296223275405*_tmp54 - _tmp55*_tmp56 + _tmp55*_tmp72 + _tmp55*_tmp85*_tmp94 + 27565475010110*_tmp55 + _tmp57*_tmp8 - _tmp57 + _tmp58*_tmp8 - _tmp58 + _tmp59*_tmp8 - _tmp59 + _tmp60*_tmp71 + 15069831516180*_tmp60 + 27178907675000*_tmp61 - 27178907675000*_tmp62 - _tmp64 - _tmp66 - _tmp67 - 558084984300*_tmp68 + 279042492150*_tmp70 - _tmp71*_tmp74 - _tmp71*_tmp77 - _tmp71*_tmp78 + 17184893101620*_tmp73 - 15069831516180*_tmp74 + _tmp75*_tmp8 + _tmp76*_tmp8 - _tmp76 + 8592446550810*_tmp77 + 8592446550810*_tmp78 + _tmp79*_tmp93 - 17184893101620*_tmp79 + _tmp80*_tmp93 - 17184893101620*_tmp80 + _tmp81*_tmp93 - 17184893101620*_tmp81 - _tmp82*_tmp83 - _tmp82*_tmp84 - _tmp82*_tmp85 + _tmp83*_tmp97 + _tmp84*_tmp95 + _tmp84*_tmp97 + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp94*_tmp96 - _tmp96*_tmp99 + 20623041469853) + (1.0/5000000000000.0)*shoulder_pan_dot*wrist_2_dot*(_tmp24*_tmp34 + _tmp24*_tmp39 + _tmp25*_tmp43 + _tmp29*_tmp43 + _tmp30*_tmp34 + _tmp30*_tmp39 + _tmp31*_tmp43 + _tmp36*_tmp9 + 1182782365727*_tmp36 - _tmp38*_tmp9 - 1182782365727*_tmp38 - _tmp41*_tmp43) + (1.0/40000000000000.0)*(wrist_1_dot*wrist_1_dot)*(-_tmp11 - _tmp12 + _tmp13 + 5157016724595) + (1.0/10000000000000.0)*(wrist_2_dot*wrist_2_dot)*(_tmp9 + 1182782365727) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 414 */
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
    0, {1, 1}, 1, 414,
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
    /* Intermediate terms (296) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp3 = (5580849843.0/400000000000.0)*_tmp2;
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp8 = (859244655081.0/2000000000000.0)*_tmp5;
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp11 = (83427634273.0/5000000000000.0)*_tmp10;
    const double _tmp12 = _tmp1*_tmp11;
    const double _tmp13 = _tmp11*_tmp7;
    const double _tmp14 = _tmp11*_tmp5;
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp17 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp18 = _tmp1*_tmp7;
    const double _tmp19 = (83427634273.0/2500000000000.0)*_tmp16;
    const double _tmp20 = _tmp18*_tmp19;
    const double _tmp21 = _tmp19*_tmp5;
    const double _tmp22 = _tmp1*_tmp21;
    const double _tmp23 = _tmp21*_tmp7;
    const double _tmp24 = (5580849843.0/200000000000.0)*_tmp2;
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp27 = _tmp26*_tmp6;
    const double _tmp28 = _tmp25*_tmp27;
    const double _tmp29 = _tmp0*_tmp2;
    const double _tmp30 = (60468099.0/4000000000.0)*_tmp29;
    const double _tmp31 = _tmp26*_tmp4;
    const double _tmp32 = (60468099.0/4000000000.0)*_tmp31;
    const double _tmp33 = _tmp0*_tmp31;
    const double _tmp34 = _tmp25*_tmp6;
    const double _tmp35 = (5580849843.0/400000000000.0)*_tmp4;
    const double _tmp36 = (83427634273.0/2500000000000.0)*_tmp10;
    const double _tmp37 = _tmp36*_tmp5;
    const double _tmp38 = _tmp18*_tmp5;
    const double _tmp39 = _tmp0*_tmp25;
    const double _tmp40 = _tmp27*_tmp39;
    const double _tmp41 = (83427634273.0/1250000000000.0)*_tmp38;
    const double _tmp42 = _tmp10*_tmp41;
    const double _tmp43 = _tmp1*_tmp34;
    const double _tmp44 = _tmp39*_tmp4;
    const double _tmp45 = _tmp29*_tmp31;
    const double _tmp46 = _tmp2*_tmp4;
    const double _tmp47 = _tmp34*_tmp46;
    const double _tmp48 = _tmp43*_tmp46;
    const double _tmp49 = _tmp45*_tmp7;
    const double _tmp50 = _tmp40*_tmp5;
    const double _tmp51 = _tmp0*_tmp26;
    const double _tmp52 = nhgen_sin(wrist_3);
    const double _tmp53 = _tmp15*_tmp52;
    const double _tmp54 = (83427634273.0/2500000000000.0)*_tmp53;
    const double _tmp55 = _tmp34*_tmp9;
    const double _tmp56 = _tmp19*_tmp40;
    const double _tmp57 = _tmp19*_tmp45;
    const double _tmp58 = _tmp19*_tmp47;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp16;
    const double _tmp60 = _tmp48*_tmp59;
    const double _tmp61 = _tmp49*_tmp59;
    const double _tmp62 = _tmp50*_tmp59;
    const double _tmp63 = (83427634273.0/1250000000000.0)*_tmp10;
    const double _tmp64 = _tmp34*_tmp53;
    const double _tmp65 = _tmp1*_tmp9;
    const double _tmp66 = (83427634273.0/1250000000000.0)*_tmp65;
    const double _tmp67 = _tmp46*_tmp53;
    const double _tmp68 = _tmp51*_tmp53;
    const double _tmp69 = _tmp7*_tmp9;
    const double _tmp70 = (83427634273.0/1250000000000.0)*_tmp69;
    const double _tmp71 = _tmp5*_tmp9;
    const double _tmp72 = (83427634273.0/1250000000000.0)*_tmp71;
    const double _tmp73 = _tmp53*_tmp7;
    const double _tmp74 = _tmp65*_tmp73;
    const double _tmp75 = _tmp5*_tmp53;
    const double _tmp76 = _tmp69*_tmp75;
    const double _tmp77 = _tmp2*_tmp27;
    const double _tmp78 = _tmp44*_tmp77;
    const double _tmp79 = _tmp11*_tmp16;
    const double _tmp80 = _tmp11 - _tmp79;
    const double _tmp81 = _tmp25*_tmp26;
    const double _tmp82 = (7764815301.0/4000000000000.0)*_tmp4;
    const double _tmp83 = (7764815301.0/4000000000000.0)*_tmp2;
    const double _tmp84 = _tmp0*_tmp6;
    const double _tmp85 = _tmp2*_tmp81;
    const double _tmp86 = nhgen_sin(wrist_2);
    const double _tmp87 = _tmp86*_tmp9;
    const double _tmp88 = (83427634273.0/5000000000000.0)*_tmp87;
    const double _tmp89 = _tmp27*_tmp4;
    const double _tmp90 = _tmp29*_tmp6;
    const double _tmp91 = (83427634273.0/5000000000000.0)*_tmp53;
    const double _tmp92 = _tmp86*_tmp91;
    const double _tmp93 = _tmp4*_tmp92;
    const double _tmp94 = _tmp2*_tmp39;
    const double _tmp95 = _tmp17*_tmp87;
    const double _tmp96 = -_tmp27*_tmp83 - _tmp39*_tmp83 + _tmp44*_tmp88 - _tmp44*_tmp95 + _tmp77*_tmp92 - _tmp81*_tmp82 + _tmp81*_tmp93 + _tmp82*_tmp84 - _tmp84*_tmp93 - _tmp85*_tmp88 + _tmp85*_tmp95 + _tmp88*_tmp89 + _tmp88*_tmp90 - _tmp89*_tmp95 - _tmp90*_tmp95 + _tmp92*_tmp94;
    const double _tmp97 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp96;
    const double _tmp98 = (3267993671.0/8000000000.0)*_tmp25 + _tmp97;
    const double _tmp99 = (1182782365727.0/5000000000000.0)*_tmp4;
    const double _tmp100 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp101 = _tmp17*_tmp4;
    const double _tmp102 = _tmp17*_tmp2;
    const double _tmp103 = _tmp9*_tmp91;
    const double _tmp104 = _tmp100*_tmp27 + _tmp100*_tmp39 + _tmp101*_tmp81 - _tmp101*_tmp84 + _tmp102*_tmp27 + _tmp102*_tmp39 + _tmp103*_tmp44 - _tmp103*_tmp85 + _tmp103*_tmp89 + _tmp103*_tmp90 + _tmp81*_tmp99 - _tmp84*_tmp99;
    const double _tmp105 = -_tmp2*_tmp25*_tmp26 + _tmp44 + _tmp89 + _tmp90;
    const double _tmp106 = -_tmp105*_tmp86;
    const double _tmp107 = (85682365727.0/5000000000000.0)*_tmp106;
    const double _tmp108 = _tmp17 + _tmp80;
    const double _tmp109 = _tmp108 + _tmp3;
    const double _tmp110 = _tmp109 - 1707005575809.0/2000000000000.0;
    const double _tmp111 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp112 = (1087156307.0/1600000000.0)*_tmp0 - _tmp110 - _tmp111;
    const double _tmp113 = _tmp108 + (5580849843.0/800000000000.0)*_tmp2 - 1031403344919.0/4000000000000.0;
    const double _tmp114 = -_tmp111 - _tmp113;
    const double _tmp115 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp116 = -_tmp113;
    const double _tmp117 = _tmp91*(wrist_2_dot*wrist_2_dot);
    const double _tmp118 = _tmp86*elbow_dot;
    const double _tmp119 = 1127365727*_tmp4;
    const double _tmp120 = 1127365727*_tmp2;
    const double _tmp121 = 83427634273*_tmp16;
    const double _tmp122 = _tmp121*_tmp4;
    const double _tmp123 = _tmp121*_tmp2;
    const double _tmp124 = 83427634273*_tmp53;
    const double _tmp125 = _tmp124*_tmp9;
    const double _tmp126 = _tmp122*_tmp81 - _tmp122*_tmp84 + _tmp123*_tmp27 + _tmp123*_tmp39 + _tmp125*_tmp44 - _tmp125*_tmp85 + _tmp125*_tmp89 + _tmp125*_tmp90;
    const double _tmp127 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp128 = _tmp127*(_tmp119*_tmp81 - _tmp119*_tmp84 + _tmp120*_tmp27 + _tmp120*_tmp39 + _tmp126);
    const double _tmp129 = _tmp128*_tmp86;
    const double _tmp130 = 84555000000*_tmp9;
    const double _tmp131 = _tmp124*_tmp4;
    const double _tmp132 = _tmp131*_tmp81;
    const double _tmp133 = _tmp124*_tmp77;
    const double _tmp134 = _tmp124*_tmp94;
    const double _tmp135 = _tmp131*_tmp84;
    const double _tmp136 = _tmp16*_tmp9;
    const double _tmp137 = 83427634273*_tmp136;
    const double _tmp138 = _tmp137*_tmp85;
    const double _tmp139 = _tmp137*_tmp89;
    const double _tmp140 = _tmp137*_tmp44;
    const double _tmp141 = _tmp137*_tmp90;
    const double _tmp142 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp143 = _tmp142*wrist_3_dot;
    const double _tmp144 = _tmp121*_tmp85;
    const double _tmp145 = _tmp121*_tmp90;
    const double _tmp146 = _tmp121*_tmp44;
    const double _tmp147 = _tmp121*_tmp89;
    const double _tmp148 = 83427634273*_tmp10;
    const double _tmp149 = _tmp10*_tmp144 - _tmp10*_tmp145 - _tmp10*_tmp146 - _tmp10*_tmp147 + _tmp148*_tmp44 - _tmp148*_tmp85 + _tmp148*_tmp89 + _tmp148*_tmp90;
    const double _tmp150 = _tmp142*(-_tmp144 + _tmp145 + _tmp146 + _tmp147 + _tmp149 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90);
    const double _tmp151 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp152 = 38824076505*_tmp89;
    const double _tmp153 = 38824076505*_tmp44;
    const double _tmp154 = 38824076505*_tmp90;
    const double _tmp155 = 333710537092*_tmp9;
    const double _tmp156 = _tmp155*_tmp86;
    const double _tmp157 = _tmp156*_tmp4;
    const double _tmp158 = _tmp157*_tmp81;
    const double _tmp159 = _tmp156*_tmp77;
    const double _tmp160 = _tmp156*_tmp94;
    const double _tmp161 = 333710537092*_tmp86;
    const double _tmp162 = _tmp161*_tmp53;
    const double _tmp163 = _tmp162*_tmp85;
    const double _tmp164 = _tmp136*_tmp161;
    const double _tmp165 = _tmp164*_tmp4;
    const double _tmp166 = _tmp165*_tmp84;
    const double _tmp167 = -333710537092*_tmp0*_tmp15*_tmp2*_tmp52*_tmp6*_tmp86 - 333710537092*_tmp0*_tmp15*_tmp25*_tmp4*_tmp52*_tmp86 - 333710537092*_tmp0*_tmp16*_tmp2*_tmp25*_tmp86*_tmp9 - 333710537092*_tmp0*_tmp4*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp15*_tmp26*_tmp4*_tmp52*_tmp6*_tmp86 + _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 - 333710537092*_tmp16*_tmp2*_tmp26*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp16*_tmp25*_tmp26*_tmp4*_tmp86*_tmp9 + _tmp160 + _tmp163 + _tmp166 - 38824076505*_tmp2*_tmp25*_tmp26;
    const double _tmp168 = -_tmp167;
    const double _tmp169 = _tmp168*wrist_1_dot;
    const double _tmp170 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp171 = (wrist_1_dot*wrist_1_dot);
    const double _tmp172 = 1542852382325*_tmp81;
    const double _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172;
    const double _tmp174 = (elbow_dot*elbow_dot);
    const double _tmp175 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp176 = _tmp16*_tmp65;
    const double _tmp177 = _tmp16*_tmp69;
    const double _tmp178 = 2*_tmp65;
    const double _tmp179 = 2*_tmp69;
    const double _tmp180 = 2*_tmp73;
    const double _tmp181 = 2*_tmp75;
    const double _tmp182 = _tmp1*_tmp53;
    const double _tmp183 = 2*_tmp182;
    const double _tmp184 = 2*_tmp136;
    const double _tmp185 = 4*_tmp78;
    const double _tmp186 = _tmp176*_tmp7;
    const double _tmp187 = -4*_tmp0*_tmp15*_tmp26*_tmp5*_tmp52*_tmp7 - _tmp0*_tmp15*_tmp26*_tmp52 - 4*_tmp0*_tmp16*_tmp2*_tmp26*_tmp4*_tmp7*_tmp9 - 4*_tmp0*_tmp16*_tmp25*_tmp26*_tmp5*_tmp6*_tmp9 - 2*_tmp0*_tmp2*_tmp26*_tmp4*_tmp9 - 2*_tmp0*_tmp25*_tmp26*_tmp6*_tmp9 - 4*_tmp1*_tmp15*_tmp2*_tmp4*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp25*_tmp5*_tmp52*_tmp6 - 4*_tmp1*_tmp16*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 - 2*_tmp1*_tmp16*_tmp5*_tmp9 - 2*_tmp1*_tmp16*_tmp7*_tmp9 - 4*_tmp1*_tmp5*_tmp7*_tmp9 - _tmp1*_tmp9 - _tmp15*_tmp2*_tmp4*_tmp52 - _tmp15*_tmp25*_tmp52*_tmp6 - 2*_tmp16*_tmp5*_tmp7*_tmp9 + _tmp16*_tmp71 - _tmp16*_tmp9 + _tmp176 + _tmp177 + _tmp178*_tmp5 + _tmp178*_tmp7 + _tmp179*_tmp5 + _tmp180*_tmp46 + _tmp180*_tmp51 + _tmp181*_tmp34 + _tmp181*_tmp51 + _tmp183*_tmp34 + _tmp183*_tmp46 + _tmp184*_tmp40 + _tmp184*_tmp45 + _tmp184*_tmp47 + _tmp185*_tmp53 + 4*_tmp186*_tmp5 - 2*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 + 4*_tmp40*_tmp71 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 - _tmp5*_tmp9 - _tmp7*_tmp9 + _tmp9;
    const double _tmp188 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp189 = _tmp86*shoulder_pan_dot;
    const double _tmp190 = 2*_tmp71;
    const double _tmp191 = _tmp10*_tmp53;
    const double _tmp192 = 2*_tmp53;
    const double _tmp193 = 2*_tmp191;
    const double _tmp194 = 8*_tmp5;
    const double _tmp195 = -4*_tmp0*_tmp10*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp10*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 4*_tmp0*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 8*_tmp0*_tmp16*_tmp2*_tmp25*_tmp26*_tmp4*_tmp6*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp5*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp7*_tmp9 - 4*_tmp0*_tmp26*_tmp5*_tmp7*_tmp9 - _tmp0*_tmp26*_tmp9 - 4*_tmp1*_tmp10*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp10*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp10*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp16*_tmp2*_tmp4*_tmp9 - 4*_tmp1*_tmp16*_tmp25*_tmp6*_tmp9 + _tmp1*_tmp191 - 4*_tmp1*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp1*_tmp25*_tmp5*_tmp6*_tmp9 - 2*_tmp10*_tmp15*_tmp5*_tmp52*_tmp7 - _tmp10*_tmp15*_tmp52 - 2*_tmp15*_tmp5*_tmp52*_tmp7 - 4*_tmp16*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp16*_tmp25*_tmp5*_tmp6*_tmp9 + _tmp176*_tmp194*_tmp34 + _tmp177*_tmp194*_tmp51 + _tmp178*_tmp34 + _tmp178*_tmp46 + _tmp179*_tmp46 + _tmp179*_tmp51 + 4*_tmp18*_tmp75 + _tmp182 + _tmp184*_tmp34 + _tmp184*_tmp46 + _tmp184*_tmp51 + _tmp185*_tmp9 + 8*_tmp186*_tmp46 + _tmp190*_tmp34 + _tmp190*_tmp51 + 4*_tmp191*_tmp38 + _tmp191*_tmp5 + _tmp191*_tmp7 + _tmp192*_tmp40 + _tmp192*_tmp45 + _tmp193*_tmp40 + _tmp193*_tmp45 + _tmp193*_tmp47 - _tmp2*_tmp4*_tmp9 - _tmp25*_tmp6*_tmp9 + 2*_tmp46*_tmp64 + _tmp73 + _tmp75;
    const double _tmp196 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp197 = 139521246075*_tmp4;
    const double _tmp198 = 279042492150*_tmp4;
    const double _tmp199 = _tmp26*_tmp29;
    const double _tmp200 = _tmp2*_tmp34;
    const double _tmp201 = _tmp51*_tmp7;
    const double _tmp202 = _tmp2*_tmp43;
    const double _tmp203 = _tmp26*_tmp7;
    const double _tmp204 = _tmp203*_tmp29;
    const double _tmp205 = _tmp27*_tmp44;
    const double _tmp206 = _tmp0*_tmp4;
    const double _tmp207 = 151170247500*_tmp206;
    const double _tmp208 = _tmp2*_tmp203;
    const double _tmp209 = _tmp39*_tmp6;
    const double _tmp210 = _tmp2*_tmp209;
    const double _tmp211 = _tmp25*_tmp89;
    const double _tmp212 = 333710537092*_tmp16;
    const double _tmp213 = _tmp212*_tmp51;
    const double _tmp214 = _tmp212*_tmp34;
    const double _tmp215 = _tmp212*_tmp46;
    const double _tmp216 = 333710537092*_tmp10;
    const double _tmp217 = 8592446550810*_tmp46;
    const double _tmp218 = 8592446550810*_tmp5;
    const double _tmp219 = _tmp18*_tmp46;
    const double _tmp220 = 17184893101620*_tmp5;
    const double _tmp221 = 667421074184*_tmp10;
    const double _tmp222 = _tmp221*_tmp43;
    const double _tmp223 = _tmp221*_tmp46;
    const double _tmp224 = _tmp1*_tmp223;
    const double _tmp225 = 667421074184*_tmp53;
    const double _tmp226 = _tmp201*_tmp221;
    const double _tmp227 = _tmp223*_tmp7;
    const double _tmp228 = _tmp221*_tmp5;
    const double _tmp229 = _tmp228*_tmp51;
    const double _tmp230 = _tmp228*_tmp34;
    const double _tmp231 = 667421074184*_tmp16;
    const double _tmp232 = _tmp231*_tmp46;
    const double _tmp233 = _tmp231*_tmp5;
    const double _tmp234 = 1334842148368*_tmp16;
    const double _tmp235 = _tmp219*_tmp234;
    const double _tmp236 = _tmp234*_tmp5;
    const double _tmp237 = _tmp236*_tmp43;
    const double _tmp238 = _tmp201*_tmp236;
    const double _tmp239 = 1334842148368*_tmp10;
    const double _tmp240 = 1334842148368*_tmp65;
    const double _tmp241 = _tmp239*_tmp5;
    const double _tmp242 = _tmp40*_tmp53;
    const double _tmp243 = 1334842148368*_tmp9;
    const double _tmp244 = _tmp45*_tmp53;
    const double _tmp245 = _tmp234*_tmp78;
    const double _tmp246 = _tmp1*_tmp217 + _tmp1*_tmp232 - _tmp10*_tmp213 - _tmp10*_tmp214 - _tmp10*_tmp215 - _tmp10*_tmp235 - _tmp10*_tmp237 - _tmp10*_tmp238 + _tmp10*_tmp245 + _tmp155*_tmp53 + _tmp16*_tmp222 + _tmp16*_tmp224 + _tmp16*_tmp226 + _tmp16*_tmp227 + _tmp16*_tmp229 + _tmp16*_tmp230 - _tmp197 - _tmp201*_tmp220 + _tmp201*_tmp231 + _tmp201*_tmp241 - _tmp213 - _tmp214 - _tmp215 + _tmp216*_tmp34 + _tmp216*_tmp46 + _tmp216*_tmp51 + _tmp217*_tmp7 + _tmp218*_tmp34 + _tmp218*_tmp51 + _tmp219*_tmp239 - 17184893101620*_tmp219 - _tmp220*_tmp43 - _tmp222 - _tmp224 - _tmp225*_tmp65 - _tmp225*_tmp69 - _tmp225*_tmp71 - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp231*_tmp43 + _tmp232*_tmp7 + _tmp233*_tmp34 + _tmp233*_tmp51 - _tmp235 - _tmp237 - _tmp238 - _tmp239*_tmp78 + _tmp240*_tmp73 + _tmp240*_tmp75 + _tmp241*_tmp43 - _tmp242*_tmp243 + 2669684296736*_tmp242*_tmp71 - _tmp243*_tmp244 + 2669684296736*_tmp244*_tmp69 + _tmp245 + 2669684296736*_tmp46*_tmp64*_tmp65 - 4296223275405*_tmp46 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76 + 17184893101620*_tmp78;
    const double _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246;
    const double _tmp248 = _tmp1*_tmp197 - _tmp18*_tmp198 + _tmp197*_tmp7 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp34 + 8592446550810*_tmp43 - 4296223275405*_tmp51;
    const double _tmp249 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp250 = 13589453837500*_tmp26;
    const double _tmp251 = _tmp1*_tmp198 - 558084984300*_tmp18*_tmp4 + _tmp198*_tmp7 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 - 15069831516180*_tmp43 + 7534915758090*_tmp51;
    const double _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp34;
    const double _tmp253 = -151170247500*_tmp2*_tmp26 - 27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp34;
    const double _tmp254 = 319751855*_tmp26;
    const double _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90;
    const double _tmp256 = (1.0/200000000.0)*g;
    const double _tmp257 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp258 = (1.0/20000000000000.0)*_tmp257;
    const double _tmp259 = -3556947*_tmp2*_tmp26 + 3556947*_tmp206 + _tmp254;
    const double _tmp260 = -_tmp259;
    const double _tmp261 = -1700*_tmp2*_tmp26 + 1700*_tmp206 + 1569*_tmp4;
    const double _tmp262 = -_tmp261;
    const double _tmp263 = elbow_dot*shoulder_lift_dot;
    const double _tmp264 = elbow_dot*wrist_1_dot;
    const double _tmp265 = (3556947.0/400000000000.0)*_tmp262;
    const double _tmp266 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp267 = _tmp132*_tmp9 + _tmp133*_tmp9 + _tmp134*_tmp9 - _tmp135*_tmp9 + _tmp149 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90;
    const double _tmp268 = _tmp142*shoulder_pan_dot;
    const double _tmp269 = 84555000000*_tmp2;
    const double _tmp270 = 84555000000*_tmp4;
    const double _tmp271 = _tmp126 - _tmp269*_tmp27 - _tmp269*_tmp39 - _tmp270*_tmp81 + _tmp270*_tmp84;
    const double _tmp272 = (1.0/2500000000000.0)*_tmp196;
    const double _tmp273 = _tmp16 - 1;
    const double _tmp274 = -_tmp188*_tmp273;
    const double _tmp275 = _tmp10 - 1;
    const double _tmp276 = _tmp53*wrist_3_dot;
    const double _tmp277 = -83427634273.0/2500000000000.0*_tmp275*_tmp276;
    const double _tmp278 = _tmp274*_tmp87;
    const double _tmp279 = _tmp117*_tmp9 + _tmp118*_tmp274*_tmp9 + _tmp143*_tmp86*(_tmp121 - 84555000000) + _tmp267*_tmp268 + _tmp271*_tmp272*_tmp86 + _tmp277*elbow_dot + _tmp277*shoulder_lift_dot + _tmp277*wrist_1_dot + _tmp278*shoulder_lift_dot + _tmp278*wrist_1_dot;
    const double _tmp280 = (5580849843.0/800000000000.0)*_tmp4;
    const double _tmp281 = _tmp121 + 1127365727;
    const double _tmp282 = _tmp127*_tmp281;
    const double _tmp283 = _tmp282*_tmp86;
    const double _tmp284 = (83427634273.0/2500000000000.0)*_tmp273*_tmp87;
    const double _tmp285 = _tmp273*_tmp88;
    const double _tmp286 = 1127365727*_tmp9;
    const double _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp44 - _tmp286*_tmp85 + _tmp286*_tmp89 + _tmp286*_tmp90;
    const double _tmp288 = -1.0/2500000000000.0*_tmp267;
    const double _tmp289 = _tmp288*shoulder_pan_dot;
    const double _tmp290 = (83427634273.0/5000000000000.0)*_tmp257;
    const double _tmp291 = _tmp142*_tmp281;
    const double _tmp292 = _tmp291*_tmp86;
    const double _tmp293 = _tmp275*_tmp54;
    const double _tmp294 = _tmp275*_tmp91;
    const double _tmp295 = -1.0/2500000000000.0*_tmp271;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = shoulder_pan_dot;
    _blk_qdot[1] = shoulder_lift_dot;
    _blk_qdot[2] = elbow_dot;
    _blk_qdot[3] = wrist_1_dot;
    _blk_qdot[4] = wrist_2_dot;
    _blk_qdot[5] = wrist_3_dot;
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (1087156307.0/800000000.0)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp8 - 753491575809.0/2000000000000.0*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 + (753491575809.0/1000000000000.0)*_tmp18 + (60468099.0/4000000000.0)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307.0/800000000.0*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843.0/200000000000.0*_tmp33*_tmp7 + (5580849843.0/400000000000.0)*_tmp33 + _tmp34*_tmp35 - 83427634273.0/625000000000.0*_tmp34*_tmp65*_tmp75 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp47 + _tmp37*_tmp7 + (859244655081.0/1000000000000.0)*_tmp38 - 5580849843.0/200000000000.0*_tmp4*_tmp43 - 753491575809.0/1000000000000.0*_tmp40 - _tmp42 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 - _tmp46*_tmp54*_tmp9 - 83427634273.0/625000000000.0*_tmp46*_tmp74 + (859244655081.0/2000000000000.0)*_tmp47 + _tmp48*_tmp63 - 859244655081.0/1000000000000.0*_tmp48 + _tmp49*_tmp63 - 859244655081.0/1000000000000.0*_tmp49 + (859244655081.0/4000000000000.0)*_tmp5 + _tmp50*_tmp63 - 859244655081.0/1000000000000.0*_tmp50 - _tmp51*_tmp54*_tmp9 - 83427634273.0/625000000000.0*_tmp51*_tmp76 + (83427634273.0/625000000000.0)*_tmp53*_tmp78*_tmp9 - _tmp54*_tmp55 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp64*_tmp66 + _tmp64*_tmp72 + _tmp66*_tmp67 + _tmp67*_tmp70 + _tmp68*_tmp70 + _tmp68*_tmp72 - _tmp7*_tmp8 + (2756547501011.0/2000000000000.0)*_tmp7 + _tmp80 + 20623041469853.0/20000000000000.0;
    _blk_Mr[1] = _tmp98;
    _blk_Mr[2] = _tmp97;
    _blk_Mr[3] = _tmp96;
    _blk_Mr[4] = _tmp104;
    _blk_Mr[5] = _tmp107;
    _blk_Mr[6] = _tmp98;
    _blk_Mr[7] = (1087156307.0/800000000.0)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629.0/2000000000000.0;
    _blk_Mr[8] = _tmp112;
    _blk_Mr[9] = _tmp114;
    _blk_Mr[10] = _tmp92;
    _blk_Mr[11] = _tmp115;
    _blk_Mr[12] = _tmp97;
    _blk_Mr[13] = _tmp112;
    _blk_Mr[14] = -_tmp110;
    _blk_Mr[15] = _tmp116;
    _blk_Mr[16] = _tmp92;
    _blk_Mr[17] = _tmp115;
    _blk_Mr[18] = _tmp96;
    _blk_Mr[19] = _tmp114;
    _blk_Mr[20] = _tmp116;
    _blk_Mr[21] = -_tmp11 - _tmp17 + _tmp79 + 1031403344919.0/4000000000000.0;
    _blk_Mr[22] = _tmp92;
    _blk_Mr[23] = _tmp115;
    _blk_Mr[24] = _tmp104;
    _blk_Mr[25] = _tmp92;
    _blk_Mr[26] = _tmp92;
    _blk_Mr[27] = _tmp92;
    _blk_Mr[28] = _tmp17 + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp107;
    _blk_Mr[31] = _tmp115;
    _blk_Mr[32] = _tmp115;
    _blk_Mr[33] = _tmp115;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*shoulder_lift_dot + _tmp129*wrist_1_dot + _tmp143*(-_tmp130*_tmp44 - _tmp130*_tmp89 - _tmp130*_tmp90 - _tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9) + _tmp150*elbow_dot + _tmp150*shoulder_lift_dot + _tmp150*wrist_1_dot + _tmp151*_tmp169 + _tmp151*_tmp173*shoulder_lift_dot + _tmp151*_tmp252*shoulder_pan_dot + (1.0/20000000000000.0)*_tmp168*_tmp171 + _tmp169*_tmp170 + _tmp170*_tmp253*shoulder_pan_dot + (1.0/20000000000000.0)*_tmp173*_tmp174 + (1.0/20000000000000.0)*_tmp175*(-_tmp152 - _tmp153 - _tmp154 + _tmp157*_tmp84 - _tmp158 - _tmp159 - _tmp160 + _tmp162*_tmp44 + _tmp162*_tmp89 + _tmp162*_tmp90 - _tmp163 + _tmp164*_tmp77 + _tmp164*_tmp94 + _tmp165*_tmp81 - _tmp166 - _tmp172 + 8169984177500*_tmp6 + 1542852382325*_tmp84 + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273.0/2500000000000.0*_tmp195*_tmp196 + (1.0/10000000000000.0)*_tmp248*_tmp249;
    _blk_Vr[1] = (3556947.0/800000000000.0)*_tmp171*_tmp262 + (17.0/8000000000.0)*_tmp174*_tmp260 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) + (17.0/4000000000.0)*_tmp260*_tmp263 + _tmp264*_tmp265 + _tmp265*_tmp266 + _tmp279;
    _blk_Vr[2] = -_tmp171*_tmp280 + (17.0/8000000000.0)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 - _tmp264*_tmp35 - _tmp266*_tmp35 + _tmp279;
    _blk_Vr[3] = (3556947.0/200000000.0)*_tmp105*g + _tmp174*_tmp280 + (3556947.0/800000000000.0)*_tmp175*_tmp261 - _tmp248*_tmp258 + _tmp263*_tmp35 + _tmp279;
    _blk_Vr[4] = _tmp118*_tmp282 + _tmp171*_tmp285 + _tmp174*_tmp285 + _tmp175*_tmp285 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp263*_tmp284 + _tmp264*_tmp284 + _tmp266*_tmp284 + _tmp272*_tmp287 + _tmp283*shoulder_lift_dot + _tmp283*wrist_1_dot + _tmp289*elbow_dot + _tmp289*shoulder_lift_dot;
    _blk_Vr[5] = _tmp117 - _tmp118*_tmp291 + _tmp118*_tmp295*shoulder_pan_dot + _tmp171*_tmp294 + _tmp174*_tmp294 + _tmp175*_tmp294 + _tmp189*_tmp295*shoulder_lift_dot + _tmp195*_tmp290 + _tmp249*_tmp295*_tmp86 + _tmp263*_tmp293 + _tmp264*_tmp293 + _tmp266*_tmp293 - _tmp268*_tmp287 - _tmp292*shoulder_lift_dot - _tmp292*wrist_1_dot;
    double _blk_rhs[6];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    _blk_rhs[4] = _tau[4 * _ld] - _blk_Vr[4];
    _blk_rhs[5] = _tau[5 * _ld] - _blk_Vr[5];
    double _blk_etad[6];
    /* _etad = _Mr^-1 _rhs (adjugate over determinant) */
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
        const double _s0 = _a4_4 + _a5_5;
        const double _s1 = _a3_3 + _s0;
        const double _s2 = -_s1;
        const double _s3 = _a2_3*_a3_2;
        const double _s4 = _a2_4*_a4_2;
        const double _s5 = _a2_5*_a5_2;
        const double _s6 = _s4 + _s5;
        const double _s7 = _s3 + _s6;
        const double _s8 = -_s0;
        const double _s9 = _a3_4*_a4_3;
        const double _s10 = _a3_5*_a5_3;
        const double _s11 = _s10 + _s9;
        const double _s12 = _a4_5*_a5_4;
        const double _s13 = -_a4_4*_a5_5 + _s12;
        const double _s14 = _a3_3*_s8 + _s11 + _s13;
        const double _s15 = -_a2_2*_s2 - _s14 - _s7;
        const double _s16 = _a2_1*_a2_2;
        const double _s17 = _a2_3*_a3_1;
        const double _s18 = _a2_4*_a4_1;
        const double _s19 = _a2_5*_a5_1;
        const double _s20 = _s18 + _s19;
        const double _s21 = _s17 + _s20;
        const double _s22 = _s16 + _s21;
        const double _s23 = _a2_1*_a3_2;
        const double _s24 = _a3_1*_a3_3;
        const double _s25 = _a3_4*_a4_1;
        const double _s26 = _a3_5*_a5_1;
        const double _s27 = _s25 + _s26;
        const double _s28 = _s24 + _s27;
        const double _s29 = _s23 + _s28;
        const double _s30 = _a2_1*_a4_2;
        const double _s31 = _a3_1*_a4_3;
        const double _s32 = _a4_1*_a4_4;
        const double _s33 = _a4_5*_a5_1;
        const double _s34 = _s32 + _s33;
        const double _s35 = _s31 + _s34;
        const double _s36 = _s30 + _s35;
        const double _s37 = _a2_1*_a5_2;
        const double _s38 = _a3_1*_a5_3;
        const double _s39 = _a5_1*_a5_5;
        const double _s40 = _a4_1*_a5_4 + _s39;
        const double _s41 = _s38 + _s40;
        const double _s42 = _s37 + _s41;
        const double _s43 = _a1_2*_a2_1;
        const double _s44 = _a1_3*_a3_1;
        const double _s45 = _a1_4*_a4_1;
        const double _s46 = _a1_5*_a5_1;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s44 + _s47;
        const double _s49 = -_s14;
        const double _s50 = -_s7;
        const double _s51 = _a3_2*_a3_3;
        const double _s52 = _a3_4*_a4_2;
        const double _s53 = _a3_5*_a5_2;
        const double _s54 = _s52 + _s53;
        const double _s55 = _s51 + _s54;
        const double _s56 = _a3_2*_a4_3;
        const double _s57 = _a4_2*_a4_4;
        const double _s58 = _a4_5*_a5_2;
        const double _s59 = _s57 + _s58;
        const double _s60 = _s56 + _s59;
        const double _s61 = _a3_2*_a5_3;
        const double _s62 = _a5_2*_a5_5;
        const double _s63 = _a4_2*_a5_4 + _s62;
        const double _s64 = _s61 + _s63;
        const double _s65 = _a2_3*_s55 + _a2_4*_s60 + _a2_5*_s64;
        const double _s66 = _a4_5*_a5_3;
        const double _s67 = _a4_3*_a4_4 + _s66;
        const double _s68 = _a4_3*_a5_4;
        const double _s69 = _a5_3*_a5_5;
        const double _s70 = _s68 + _s69;
        const double _s71 = _a4_4*_a5_5 - _s12;
        const double _s72 = _a3_3*_s71 + _a3_4*_s67 + _a3_5*_s70 + _s11*_s8;
        const double _s73 = -_a2_2*_s49 + _s2*_s50 - _s65 - _s72;
        const double _s74 = _a2_2*_s22 + _a2_3*_s29 + _a2_4*_s36 + _a2_5*_s42;
        const double _s75 = _a3_2*_s22 + _a3_3*_s29 + _a3_4*_s36 + _a3_5*_s42;
        const double _s76 = _a4_2*_s22 + _a4_3*_s29 + _a4_4*_s36 + _a4_5*_s42;
        const double _s77 = _a5_2*_s22 + _a5_3*_s29 + _a5_4*_s36 + _a5_5*_s42;
        const double _s78 = _a2_2*_s74 + _a2_3*_s75 + _a2_4*_s76 + _a2_5*_s77;
        const double _s79 = _a3_2*_s74 + _a3_3*_s75 + _a3_4*_s76 + _a3_5*_s77;
        const double _s80 = _a4_2*_s74 + _a4_3*_s75 + _a4_4*_s76 + _a4_5*_s77;
        const double _s81 = _a5_2*_s74 + _a5_3*_s75 + _a5_4*_s76 + _a5_5*_s77;
        const double _s82 = _a3_3*_s55 + _a3_4*_s60 + _a3_5*_s64;
        const double _s83 = _a4_3*_s55 + _a4_4*_s60 + _a4_5*_s64;
        const double _s84 = _a5_3*_s55 + _a5_4*_s60 + _a5_5*_s64;
        const double _s85 = -_s72;
        const double _s86 = -_a2_2*_s85 - _a2_3*_s82 - _a2_4*_s83 - _a2_5*_s84 - _s2*_s65 + _s49*_s50;
        const double _s87 = -_a2_2 - _s1;
        const double _s88 = _a1_1*_s86 + _a1_2*_s78 + _a1_3*_s79 + _a1_4*_s80 + _a1_5*_s81 - _s15*(-_a1_2*_s22 - _a1_3*_s29 - _a1_4*_s36 - _a1_5*_s42) - _s73*(-_s43 - _s48) - _s87*(-_a1_2*_s74 - _a1_3*_s75 - _a1_4*_s76 - _a1_5*_s77);
        const double _s89 = -_a2_1*_s2 - _s14 - _s21;
        const double _s90 = _a2_3*_a3_0;
        const double _s91 = _a2_0*_a2_1;
        const double _s92 = _a2_4*_a4_0;
        const double _s93 = _a2_5*_a5_0;
        const double _s94 = _s92 + _s93;
        const double _s95 = _s91 + _s94;
        const double _s96 = _s90 + _s95;
        const double _s97 = _a3_0*_a3_3;
        const double _s98 = _a2_0*_a3_1;
        const double _s99 = _a3_4*_a4_0;
        const double _s100 = _a3_5*_a5_0;
        const double _s101 = _s100 + _s99;
        const double _s102 = _s101 + _s98;
        const double _s103 = _s102 + _s97;
        const double _s104 = _a3_0*_a4_3;
        const double _s105 = _a2_0*_a4_1;
        const double _s106 = _a4_0*_a4_4;
        const double _s107 = _a4_5*_a5_0;
        const double _s108 = _s106 + _s107;
        const double _s109 = _s105 + _s108;
        const double _s110 = _s104 + _s109;
        const double _s111 = _a3_0*_a5_3;
        const double _s112 = _a2_0*_a5_1;
        const double _s113 = _a5_0*_a5_5;
        const double _s114 = _a4_0*_a5_4 + _s113;
        const double _s115 = _s112 + _s114;
        const double _s116 = _s111 + _s115;
        const double _s117 = _a1_3*_a3_0;
        const double _s118 = _a1_1*_a2_0;
        const double _s119 = _a1_4*_a4_0;
        const double _s120 = _a1_5*_a5_0;
        const double _s121 = _s119 + _s120;
        const double _s122 = _s118 + _s121;
        const double _s123 = -_s21;
        const double _s124 = _a2_3*_s28 + _a2_4*_s35 + _a2_5*_s41;
        const double _s125 = -_a2_1*_s49 + _s123*_s2 - _s124 - _s72;
        const double _s126 = _a2_1*_s96 + _a2_3*_s103 + _a2_4*_s110 + _a2_5*_s116;
        const double _s127 = _a3_1*_s96 + _a3_3*_s103 + _a3_4*_s110 + _a3_5*_s116;
        const double _s128 = _a4_1*_s96 + _a4_3*_s103 + _a4_4*_s110 + _a4_5*_s116;
        const double _s129 = _a5_1*_s96 + _a5_3*_s103 + _a5_4*_s110 + _a5_5*_s116;
        const double _s130 = _a2_1*_s126 + _a2_3*_s127 + _a2_4*_s128 + _a2_5*_s129;
        const double _s131 = _a3_1*_s126 + _a3_3*_s127 + _a3_4*_s128 + _a3_5*_s129;
        const double _s132 = _a4_1*_s126 + _a4_3*_s127 + _a4_4*_s128 + _a4_5*_s129;
        const double _s133 = _a5_1*_s126 + _a5_3*_s127 + _a5_4*_s128 + _a5_5*_s129;
        const double _s134 = _a3_3*_s28 + _a3_4*_s35 + _a3_5*_s41;
        const double _s135 = _a4_3*_s28 + _a4_4*_s35 + _a4_5*_s41;
        const double _s136 = _a5_3*_s28 + _a5_4*_s35 + _a5_5*_s41;
        const double _s137 = -_a2_1*_s85 - _a2_3*_s134 - _a2_4*_s135 - _a2_5*_s136 + _s123*_s49 - _s124*_s2;
        const double _s138 = -_a2_1 - _s1;
        const double _s139 = _a1_0*_s137 + _a1_1*_s130 + _a1_3*_s131 + _a1_4*_s132 + _a1_5*_s133 - _s125*(-_s117 - _s122) - _s138*(-_a1_1*_s126 - _a1_3*_s127 - _a1_4*_s128 - _a1_5*_s129) - _s89*(-_a1_1*_s96 - _a1_3*_s103 - _a1_4*_s110 - _a1_5*_s116);
        const double _s140 = _a4_3 + _a5_5;
        const double _s141 = _a3_2 + _s140;
        const double _s142 = -_s141;
        const double _s143 = _a2_2*_a3_1;
        const double _s144 = _a2_3*_a4_1;
        const double _s145 = _s143 + _s144;
        const double _s146 = _s145 + _s19;
        const double _s147 = -_s140;
        const double _s148 = _a3_3*_a4_2;
        const double _s149 = _s148 + _s53;
        const double _s150 = -_a4_3*_a5_5 + _s66;
        const double _s151 = _a3_2*_s147 + _s149 + _s150;
        const double _s152 = -_a2_1*_s142 - _s146 - _s151;
        const double _s153 = _a2_3*_a4_0;
        const double _s154 = _s153 + _s93;
        const double _s155 = _a2_2*_a3_0;
        const double _s156 = _s155 + _s91;
        const double _s157 = _s154 + _s156;
        const double _s158 = _a3_0*_a3_2;
        const double _s159 = _a3_3*_a4_0 + _s158;
        const double _s160 = _s159 + _s98;
        const double _s161 = _s100 + _s160;
        const double _s162 = _a4_0*_a4_3;
        const double _s163 = _s107 + _s162;
        const double _s164 = _a3_0*_a4_2;
        const double _s165 = _s105 + _s164;
        const double _s166 = _s163 + _s165;
        const double _s167 = _a4_0*_a5_3;
        const double _s168 = _s113 + _s167;
        const double _s169 = _a3_0*_a5_2;
        const double _s170 = _s112 + _s169;
        const double _s171 = _s168 + _s170;
        const double _s172 = _a1_3*_a4_0;
        const double _s173 = _s120 + _s172;
        const double _s174 = _a1_2*_a3_0;
        const double _s175 = _s118 + _s174;
        const double _s176 = -_s151;
        const double _s177 = -_s146;
        const double _s178 = _a3_1*_a3_2;
        const double _s179 = _a3_3*_a4_1 + _s178;
        const double _s180 = _s179 + _s26;
        const double _s181 = _a3_1*_a4_2;
        const double _s182 = _a4_1*_a4_3;
        const double _s183 = _s181 + _s182;
        const double _s184 = _s183 + _s33;
        const double _s185 = _a3_1*_a5_2;
        const double _s186 = _a4_1*_a5_3;
        const double _s187 = _s185 + _s186;
        const double _s188 = _s187 + _s39;
        const double _s189 = _a2_2*_s180 + _a2_3*_s184 + _a2_5*_s188;
        const double _s190 = _a4_2*_a4_3;
        const double _s191 = _s190 + _s58;
        const double _s192 = _a4_2*_a5_3;
        const double _s193 = _s192 + _s62;
        const double _s194 = _a4_3*_a5_5 - _s66;
        const double _s195 = _a3_2*_s194 + _a3_3*_s191 + _a3_5*_s193 + _s147*_s149;
        const double _s196 = -_a2_1*_s176 + _s142*_s177 - _s189 - _s195;
        const double _s197 = _a2_1*_s157 + _a2_2*_s161 + _a2_3*_s166 + _a2_5*_s171;
        const double _s198 = _a3_1*_s157 + _a3_2*_s161 + _a3_3*_s166 + _a3_5*_s171;
        const double _s199 = _a4_1*_s157 + _a4_2*_s161 + _a4_3*_s166 + _a4_5*_s171;
        const double _s200 = _a5_1*_s157 + _a5_2*_s161 + _a5_3*_s166 + _a5_5*_s171;
        const double _s201 = _a2_1*_s197 + _a2_2*_s198 + _a2_3*_s199 + _a2_5*_s200;
        const double _s202 = _a3_1*_s197 + _a3_2*_s198 + _a3_3*_s199 + _a3_5*_s200;
        const double _s203 = _a4_1*_s197 + _a4_2*_s198 + _a4_3*_s199 + _a4_5*_s200;
        const double _s204 = _a5_1*_s197 + _a5_2*_s198 + _a5_3*_s199 + _a5_5*_s200;
        const double _s205 = _a3_2*_s180 + _a3_3*_s184 + _a3_5*_s188;
        const double _s206 = _a4_2*_s180 + _a4_3*_s184 + _a4_5*_s188;
        const double _s207 = _a5_2*_s180 + _a5_3*_s184 + _a5_5*_s188;
        const double _s208 = -_s195;
        const double _s209 = -_a2_1*_s208 - _a2_2*_s205 - _a2_3*_s206 - _a2_5*_s207 - _s142*_s189 + _s176*_s177;
        const double _s210 = -_a2_1 - _s141;
        const double _s211 = _a1_0*_s209 + _a1_1*_s201 + _a1_2*_s202 + _a1_3*_s203 + _a1_5*_s204 - _s152*(-_a1_1*_s157 - _a1_2*_s161 - _a1_3*_s166 - _a1_5*_s171) - _s196*(-_s173 - _s175) - _s210*(-_a1_1*_s197 - _a1_2*_s198 - _a1_3*_s199 - _a1_5*_s200);
        const double _s212 = _a2_0*_a2_2;
        const double _s213 = _s212 + _s90;
        const double _s214 = _s213 + _s94;
        const double _s215 = _a2_0*_a3_2;
        const double _s216 = _s215 + _s97;
        const double _s217 = _s101 + _s216;
        const double _s218 = _a2_0*_a4_2;
        const double _s219 = _s104 + _s218;
        const double _s220 = _s108 + _s219;
        const double _s221 = _a2_0*_a5_2;
        const double _s222 = _s111 + _s221;
        const double _s223 = _s114 + _s222;
        const double _s224 = _a1_2*_a2_0;
        const double _s225 = _s117 + _s224;
        const double _s226 = _a2_2*_s214 + _a2_3*_s217 + _a2_4*_s220 + _a2_5*_s223;
        const double _s227 = _a3_2*_s214 + _a3_3*_s217 + _a3_4*_s220 + _a3_5*_s223;
        const double _s228 = _a4_2*_s214 + _a4_3*_s217 + _a4_4*_s220 + _a4_5*_s223;
        const double _s229 = _a5_2*_s214 + _a5_3*_s217 + _a5_4*_s220 + _a5_5*_s223;
        const double _s230 = _a2_2*_s226 + _a2_3*_s227 + _a2_4*_s228 + _a2_5*_s229;
        const double _s231 = _a3_2*_s226 + _a3_3*_s227 + _a3_4*_s228 + _a3_5*_s229;
        const double _s232 = _a4_2*_s226 + _a4_3*_s227 + _a4_4*_s228 + _a4_5*_s229;
        const double _s233 = _a5_2*_s226 + _a5_3*_s227 + _a5_4*_s228 + _a5_5*_s229;
        const double _s234 = -_a1_0*_s86 - _a1_2*_s230 - _a1_3*_s231 - _a1_4*_s232 - _a1_5*_s233 + _s15*(-_a1_2*_s214 - _a1_3*_s217 - _a1_4*_s220 - _a1_5*_s223) + _s73*(-_s121 - _s225) + _s87*(-_a1_2*_s226 - _a1_3*_s227 - _a1_4*_s228 - _a1_5*_s229);
        const double _s235 = _a3_2 + _s0;
        const double _s236 = -_s235;
        const double _s237 = _s143 + _s20;
        const double _s238 = _a3_2*_s8 + _s13 + _s54;
        const double _s239 = -_a2_1*_s236 - _s237 - _s238;
        const double _s240 = _s155 + _s95;
        const double _s241 = _s102 + _s158;
        const double _s242 = _s109 + _s164;
        const double _s243 = _s115 + _s169;
        const double _s244 = -_s238;
        const double _s245 = -_s237;
        const double _s246 = _s178 + _s27;
        const double _s247 = _s181 + _s34;
        const double _s248 = _s185 + _s40;
        const double _s249 = _a2_2*_s246 + _a2_4*_s247 + _a2_5*_s248;
        const double _s250 = _a3_2*_s71 + _a3_4*_s59 + _a3_5*_s63 + _s54*_s8;
        const double _s251 = -_a2_1*_s244 + _s236*_s245 - _s249 - _s250;
        const double _s252 = _a2_1*_s240 + _a2_2*_s241 + _a2_4*_s242 + _a2_5*_s243;
        const double _s253 = _a3_1*_s240 + _a3_2*_s241 + _a3_4*_s242 + _a3_5*_s243;
        const double _s254 = _a4_1*_s240 + _a4_2*_s241 + _a4_4*_s242 + _a4_5*_s243;
        const double _s255 = _a5_1*_s240 + _a5_2*_s241 + _a5_4*_s242 + _a5_5*_s243;
        const double _s256 = _a2_1*_s252 + _a2_2*_s253 + _a2_4*_s254 + _a2_5*_s255;
        const double _s257 = _a3_1*_s252 + _a3_2*_s253 + _a3_4*_s254 + _a3_5*_s255;
        const double _s258 = _a4_1*_s252 + _a4_2*_s253 + _a4_4*_s254 + _a4_5*_s255;
        const double _s259 = _a5_1*_s252 + _a5_2*_s253 + _a5_4*_s254 + _a5_5*_s255;
        const double _s260 = _a3_2*_s246 + _a3_4*_s247 + _a3_5*_s248;
        const double _s261 = _a4_2*_s246 + _a4_4*_s247 + _a4_5*_s248;
        const double _s262 = _a5_2*_s246 + _a5_4*_s247 + _a5_5*_s248;
        const double _s263 = -_s250;
        const double _s264 = -_a2_1*_s263 - _a2_2*_s260 - _a2_4*_s261 - _a2_5*_s262 - _s236*_s249 + _s244*_s245;
        const double _s265 = -_a2_1 - _s235;
        const double _s266 = -_a1_0*_s264 - _a1_1*_s256 - _a1_2*_s257 - _a1_4*_s258 - _a1_5*_s259 + _s239*(-_a1_1*_s240 - _a1_2*_s241 - _a1_4*_s242 - _a1_5*_s243) + _s251*(-_s122 - _s174) + _s265*(-_a1_1*_s252 - _a1_2*_s253 - _a1_4*_s254 - _a1_5*_s255);
        const double _s267 = _a4_3 + _a5_4;
        const double _s268 = _a3_2 + _s267;
        const double _s269 = -_s268;
        const double _s270 = _a2_4*_a5_1;
        const double _s271 = _s145 + _s270;
        const double _s272 = -_s267;
        const double _s273 = _a3_4*_a5_2;
        const double _s274 = _s148 + _s273;
        const double _s275 = _a4_4*_a5_3;
        const double _s276 = -_a4_3*_a5_4 + _s275;
        const double _s277 = _a3_2*_s272 + _s274 + _s276;
        const double _s278 = -_a2_1*_s269 - _s271 - _s277;
        const double _s279 = _a2_4*_a5_0;
        const double _s280 = _s153 + _s279;
        const double _s281 = _s156 + _s280;
        const double _s282 = _a3_4*_a5_0;
        const double _s283 = _s160 + _s282;
        const double _s284 = _a4_4*_a5_0 + _s162;
        const double _s285 = _s165 + _s284;
        const double _s286 = _a5_0*_a5_4;
        const double _s287 = _s167 + _s286;
        const double _s288 = _s170 + _s287;
        const double _s289 = _a1_4*_a5_0;
        const double _s290 = _s172 + _s289;
        const double _s291 = -_s277;
        const double _s292 = -_s271;
        const double _s293 = _a3_4*_a5_1;
        const double _s294 = _s179 + _s293;
        const double _s295 = _a4_4*_a5_1;
        const double _s296 = _s183 + _s295;
        const double _s297 = _a5_1*_a5_4;
        const double _s298 = _s187 + _s297;
        const double _s299 = _a2_2*_s294 + _a2_3*_s296 + _a2_4*_s298;
        const double _s300 = _a4_4*_a5_2 + _s190;
        const double _s301 = _a5_2*_a5_4;
        const double _s302 = _s192 + _s301;
        const double _s303 = -_s275 + _s68;
        const double _s304 = _a3_2*_s303 + _a3_3*_s300 + _a3_4*_s302 + _s272*_s274;
        const double _s305 = -_a2_1*_s291 + _s269*_s292 - _s299 - _s304;
        const double _s306 = _a2_1*_s281 + _a2_2*_s283 + _a2_3*_s285 + _a2_4*_s288;
        const double _s307 = _a3_1*_s281 + _a3_2*_s283 + _a3_3*_s285 + _a3_4*_s288;
        const double _s308 = _a4_1*_s281 + _a4_2*_s283 + _a4_3*_s285 + _a4_4*_s288;
        const double _s309 = _a5_1*_s281 + _a5_2*_s283 + _a5_3*_s285 + _a5_4*_s288;
        const double _s310 = _a2_1*_s306 + _a2_2*_s307 + _a2_3*_s308 + _a2_4*_s309;
        const double _s311 = _a3_1*_s306 + _a3_2*_s307 + _a3_3*_s308 + _a3_4*_s309;
        const double _s312 = _a4_1*_s306 + _a4_2*_s307 + _a4_3*_s308 + _a4_4*_s309;
        const double _s313 = _a5_1*_s306 + _a5_2*_s307 + _a5_3*_s308 + _a5_4*_s309;
        const double _s314 = _a3_2*_s294 + _a3_3*_s296 + _a3_4*_s298;
        const double _s315 = _a4_2*_s294 + _a4_3*_s296 + _a4_4*_s298;
        const double _s316 = _a5_2*_s294 + _a5_3*_s296 + _a5_4*_s298;
        const double _s317 = -_s304;
        const double _s318 = -_a2_1*_s317 - _a2_2*_s314 - _a2_3*_s315 - _a2_4*_s316 - _s269*_s299 + _s291*_s292;
        const double _s319 = -_a2_1 - _s268;
        const double _s320 = -_a1_0*_s318 - _a1_1*_s310 - _a1_2*_s311 - _a1_3*_s312 - _a1_4*_s313 + _s278*(-_a1_1*_s281 - _a1_2*_s283 - _a1_3*_s285 - _a1_4*_s288) + _s305*(-_s175 - _s290) + _s319*(-_a1_1*_s306 - _a1_2*_s307 - _a1_3*_s308 - _a1_4*_s309);
        const double _s321 = _a1_5*_a5_2;
        const double _s322 = _a1_4*_a4_2 + _s321;
        const double _s323 = _a1_3*_a3_2 + _s322;
        const double _s324 = -_a1_2*_s2 - _s14 - _s323;
        const double _s325 = _a1_1*_a1_2;
        const double _s326 = _s325 + _s48;
        const double _s327 = _a1_1*_a3_2;
        const double _s328 = _s28 + _s327;
        const double _s329 = _a1_1*_a4_2;
        const double _s330 = _s329 + _s35;
        const double _s331 = _a1_1*_a5_2;
        const double _s332 = _s331 + _s41;
        const double _s333 = _a0_2*_a1_1;
        const double _s334 = _a0_5*_a5_1;
        const double _s335 = _a0_4*_a4_1 + _s334;
        const double _s336 = _a0_3*_a3_1 + _s335;
        const double _s337 = -_s323;
        const double _s338 = _a1_3*_s55 + _a1_4*_s60 + _a1_5*_s64;
        const double _s339 = -_a1_2*_s49 + _s2*_s337 - _s338 - _s72;
        const double _s340 = _a1_2*_s326 + _a1_3*_s328 + _a1_4*_s330 + _a1_5*_s332;
        const double _s341 = _a3_2*_s326 + _a3_3*_s328 + _a3_4*_s330 + _a3_5*_s332;
        const double _s342 = _a4_2*_s326 + _a4_3*_s328 + _a4_4*_s330 + _a4_5*_s332;
        const double _s343 = _a5_2*_s326 + _a5_3*_s328 + _a5_4*_s330 + _a5_5*_s332;
        const double _s344 = -_a1_2*_s85 - _a1_3*_s82 - _a1_4*_s83 - _a1_5*_s84 - _s2*_s338 + _s337*_s49;
        const double _s345 = -_a1_2 - _s1;
        const double _s346 = _a3_4 + _a5_5;
        const double _s347 = _a2_3 + _s346;
        const double _s348 = -_s347;
        const double _s349 = _a1_3*_a2_2;
        const double _s350 = _a1_4*_a3_2 + _s349;
        const double _s351 = _s321 + _s350;
        const double _s352 = -_s346;
        const double _s353 = _a2_4*_a3_3;
        const double _s354 = _a2_5*_a5_3;
        const double _s355 = _s353 + _s354;
        const double _s356 = _a3_5*_a5_4;
        const double _s357 = -_a3_4*_a5_5 + _s356;
        const double _s358 = _a2_3*_s352 + _s355 + _s357;
        const double _s359 = -_a1_2*_s348 - _s351 - _s358;
        const double _s360 = _a1_3*_a2_1;
        const double _s361 = _a1_4*_a3_1;
        const double _s362 = _s360 + _s361;
        const double _s363 = _s362 + _s46;
        const double _s364 = _s325 + _s363;
        const double _s365 = _a1_1*_a2_2;
        const double _s366 = _a2_1*_a2_3;
        const double _s367 = _a2_4*_a3_1;
        const double _s368 = _s366 + _s367;
        const double _s369 = _s19 + _s368;
        const double _s370 = _s365 + _s369;
        const double _s371 = _a3_1*_a3_4;
        const double _s372 = _a2_1*_a3_3 + _s371;
        const double _s373 = _s26 + _s372;
        const double _s374 = _s327 + _s373;
        const double _s375 = _a2_1*_a5_3;
        const double _s376 = _a3_1*_a5_4 + _s39;
        const double _s377 = _s375 + _s376;
        const double _s378 = _s331 + _s377;
        const double _s379 = _a0_3*_a2_1 + _s333;
        const double _s380 = _a0_4*_a3_1 + _s379;
        const double _s381 = -_s358;
        const double _s382 = -_s351;
        const double _s383 = _a2_2*_a2_3;
        const double _s384 = _a2_4*_a3_2;
        const double _s385 = _s384 + _s5;
        const double _s386 = _s383 + _s385;
        const double _s387 = _a2_2*_a3_3;
        const double _s388 = _a3_2*_a3_4;
        const double _s389 = _s388 + _s53;
        const double _s390 = _s387 + _s389;
        const double _s391 = _a2_2*_a5_3;
        const double _s392 = _a3_2*_a5_4 + _s62;
        const double _s393 = _s391 + _s392;
        const double _s394 = _a1_3*_s386 + _a1_4*_s390 + _a1_5*_s393;
        const double _s395 = _a3_3*_a3_4;
        const double _s396 = _a3_3*_a5_4;
        const double _s397 = _a3_4*_a5_5 - _s356;
        const double _s398 = _a2_3*_s397 + _a2_4*(_s10 + _s395) + _a2_5*(_s396 + _s69) + _s352*_s355;
        const double _s399 = -_a1_2*_s381 + _s348*_s382 - _s394 - _s398;
        const double _s400 = _a1_2*_s364 + _a1_3*_s370 + _a1_4*_s374 + _a1_5*_s378;
        const double _s401 = _a2_2*_s364 + _a2_3*_s370 + _a2_4*_s374 + _a2_5*_s378;
        const double _s402 = _a3_2*_s364 + _a3_3*_s370 + _a3_4*_s374 + _a3_5*_s378;
        const double _s403 = _a5_2*_s364 + _a5_3*_s370 + _a5_4*_s374 + _a5_5*_s378;
        const double _s404 = -_s398;
        const double _s405 = -_a1_2*_s404 - _a1_3*(_a2_3*_s386 + _a2_4*_s390 + _a2_5*_s393) - _a1_4*(_a3_3*_s386 + _a3_4*_s390 + _a3_5*_s393) - _a1_5*(_a5_3*_s386 + _a5_4*_s390 + _a5_5*_s393) - _s348*_s394 + _s381*_s382;
        const double _s406 = -_a1_2 - _s347;
        const double _s407 = _a2_3 + _s0;
        const double _s408 = -_s407;
        const double _s409 = _s322 + _s349;
        const double _s410 = _a2_4*_a4_3 + _s354;
        const double _s411 = _a2_3*_s8 + _s13 + _s410;
        const double _s412 = -_a1_2*_s408 - _s409 - _s411;
        const double _s413 = _s360 + _s47;
        const double _s414 = _s325 + _s413;
        const double _s415 = _s20 + _s366;
        const double _s416 = _s365 + _s415;
        const double _s417 = _a2_1*_a4_3;
        const double _s418 = _s34 + _s417;
        const double _s419 = _s329 + _s418;
        const double _s420 = _s375 + _s40;
        const double _s421 = _s331 + _s420;
        const double _s422 = -_s411;
        const double _s423 = -_s409;
        const double _s424 = _s383 + _s6;
        const double _s425 = _a2_2*_a4_3;
        const double _s426 = _s425 + _s59;
        const double _s427 = _s391 + _s63;
        const double _s428 = _a1_3*_s424 + _a1_4*_s426 + _a1_5*_s427;
        const double _s429 = _a2_3*_s71 + _a2_4*_s67 + _a2_5*_s70 + _s410*_s8;
        const double _s430 = -_a1_2*_s422 + _s408*_s423 - _s428 - _s429;
        const double _s431 = _a1_2*_s414 + _a1_3*_s416 + _a1_4*_s419 + _a1_5*_s421;
        const double _s432 = _a2_2*_s414 + _a2_3*_s416 + _a2_4*_s419 + _a2_5*_s421;
        const double _s433 = _a4_2*_s414 + _a4_3*_s416 + _a4_4*_s419 + _a4_5*_s421;
        const double _s434 = _a5_2*_s414 + _a5_3*_s416 + _a5_4*_s419 + _a5_5*_s421;
        const double _s435 = -_s429;
        const double _s436 = -_a1_2*_s435 - _a1_3*(_a2_3*_s424 + _a2_4*_s426 + _a2_5*_s427) - _a1_4*(_a4_3*_s424 + _a4_4*_s426 + _a4_5*_s427) - _a1_5*(_a5_3*_s424 + _a5_4*_s426 + _a5_5*_s427) - _s408*_s428 + _s422*_s423;
        const double _s437 = -_a1_2 - _s407;
        const double _s438 = _a3_4 + _a4_5;
        const double _s439 = _a2_3 + _s438;
        const double _s440 = -_s439;
        const double _s441 = _a1_5*_a4_2 + _s350;
        const double _s442 = -_s438;
        const double _s443 = _a2_5*_a4_3 + _s353;
        const double _s444 = _a3_5*_a4_4;
        const double _s445 = -_a3_4*_a4_5 + _s444;
        const double _s446 = _a2_3*_s442 + _s443 + _s445;
        const double _s447 = -_a1_2*_s440 - _s441 - _s446;
        const double _s448 = _a1_5*_a4_1;
        const double _s449 = _s362 + _s448;
        const double _s450 = _s325 + _s449;
        const double _s451 = _a2_5*_a4_1;
        const double _s452 = _s368 + _s451;
        const double _s453 = _s365 + _s452;
        const double _s454 = _a3_5*_a4_1;
        const double _s455 = _s372 + _s454;
        const double _s456 = _s327 + _s455;
        const double _s457 = _a4_1*_a4_5;
        const double _s458 = _a3_1*_a4_4 + _s457;
        const double _s459 = _s417 + _s458;
        const double _s460 = _s329 + _s459;
        const double _s461 = -_s446;
        const double _s462 = -_s441;
        const double _s463 = _a2_5*_a4_2;
        const double _s464 = _s384 + _s463;
        const double _s465 = _s383 + _s464;
        const double _s466 = _a3_5*_a4_2;
        const double _s467 = _s388 + _s466;
        const double _s468 = _s387 + _s467;
        const double _s469 = _a4_2*_a4_5;
        const double _s470 = _a3_2*_a4_4 + _s469;
        const double _s471 = _s425 + _s470;
        const double _s472 = _a1_3*_s465 + _a1_4*_s468 + _a1_5*_s471;
        const double _s473 = _a3_5*_a4_3;
        const double _s474 = _a3_3*_a4_4;
        const double _s475 = _a3_4*_a4_5 - _s444;
        const double _s476 = _a2_3*_s475 + _a2_4*(_s395 + _s473) + _a2_5*(_a4_3*_a4_5 + _s474) + _s442*_s443;
        const double _s477 = -_a1_2*_s461 + _s440*_s462 - _s472 - _s476;
        const double _s478 = _a1_2*_s450 + _a1_3*_s453 + _a1_4*_s456 + _a1_5*_s460;
        const double _s479 = _a2_2*_s450 + _a2_3*_s453 + _a2_4*_s456 + _a2_5*_s460;
        const double _s480 = _a3_2*_s450 + _a3_3*_s453 + _a3_4*_s456 + _a3_5*_s460;
        const double _s481 = _a4_2*_s450 + _a4_3*_s453 + _a4_4*_s456 + _a4_5*_s460;
        const double _s482 = -_s476;
        const double _s483 = -_a1_2*_s482 - _a1_3*(_a2_3*_s465 + _a2_4*_s468 + _a2_5*_s471) - _a1_4*(_a3_3*_s465 + _a3_4*_s468 + _a3_5*_s471) - _a1_5*(_a4_3*_s465 + _a4_4*_s468 + _a4_5*_s471) - _s440*_s472 + _s461*_s462;
        const double _s484 = -_a1_2 - _s439;
        const double _s485 = _a0_4*_a4_0;
        const double _s486 = _a0_5*_a5_0;
        const double _s487 = _s485 + _s486;
        const double _s488 = _a0_2*_a2_0;
        const double _s489 = _a0_3*_a3_0;
        const double _s490 = _s488 + _s489;
        const double _s491 = _a1_3*_a2_0;
        const double _s492 = _a1_0*_a1_2;
        const double _s493 = _s121 + _s492;
        const double _s494 = _s491 + _s493;
        const double _s495 = _a2_0*_a2_3;
        const double _s496 = _a1_0*_a2_2 + _s495;
        const double _s497 = _s496 + _s94;
        const double _s498 = _a2_0*_a4_3;
        const double _s499 = _a1_0*_a4_2;
        const double _s500 = _s108 + _s499;
        const double _s501 = _s498 + _s500;
        const double _s502 = _a2_0*_a5_3;
        const double _s503 = _a1_0*_a5_2;
        const double _s504 = _s114 + _s503;
        const double _s505 = _s502 + _s504;
        const double _s506 = _a0_3*_a2_0;
        const double _s507 = _a0_2*_a1_0;
        const double _s508 = _s487 + _s507;
        const double _s509 = _a1_2*_s494 + _a1_3*_s497 + _a1_4*_s501 + _a1_5*_s505;
        const double _s510 = _a2_2*_s494 + _a2_3*_s497 + _a2_4*_s501 + _a2_5*_s505;
        const double _s511 = _a4_2*_s494 + _a4_3*_s497 + _a4_4*_s501 + _a4_5*_s505;
        const double _s512 = _a5_2*_s494 + _a5_3*_s497 + _a5_4*_s501 + _a5_5*_s505;
        const double _s513 = _a1_5*_a4_0;
        const double _s514 = _a1_4*_a3_0;
        const double _s515 = _s491 + _s514;
        const double _s516 = _s492 + _s515;
        const double _s517 = _s513 + _s516;
        const double _s518 = _a2_5*_a4_0;
        const double _s519 = _a2_4*_a3_0;
        const double _s520 = _s496 + _s519;
        const double _s521 = _s518 + _s520;
        const double _s522 = _a3_5*_a4_0;
        const double _s523 = _a1_0*_a3_2;
        const double _s524 = _a3_0*_a3_4;
        const double _s525 = _a2_0*_a3_3 + _s524;
        const double _s526 = _s523 + _s525;
        const double _s527 = _s522 + _s526;
        const double _s528 = _a4_0*_a4_5;
        const double _s529 = _a3_0*_a4_4 + _s528;
        const double _s530 = _s498 + _s529;
        const double _s531 = _s499 + _s530;
        const double _s532 = _a0_5*_a4_0;
        const double _s533 = _a0_4*_a3_0;
        const double _s534 = _s506 + _s533;
        const double _s535 = _s507 + _s534;
        const double _s536 = _a1_2*_s517 + _a1_3*_s521 + _a1_4*_s527 + _a1_5*_s531;
        const double _s537 = _a2_2*_s517 + _a2_3*_s521 + _a2_4*_s527 + _a2_5*_s531;
        const double _s538 = _a3_2*_s517 + _a3_3*_s521 + _a3_4*_s527 + _a3_5*_s531;
        const double _s539 = _a4_2*_s517 + _a4_3*_s521 + _a4_4*_s527 + _a4_5*_s531;
        const double _s540 = _s117 + _s493;
        const double _s541 = _s101 + _s97;
        const double _s542 = _s523 + _s541;
        const double _s543 = _s104 + _s500;
        const double _s544 = _s111 + _s504;
        const double _s545 = _a1_2*_s540 + _a1_3*_s542 + _a1_4*_s543 + _a1_5*_s544;
        const double _s546 = _a3_2*_s540 + _a3_3*_s542 + _a3_4*_s543 + _a3_5*_s544;
        const double _s547 = _a4_2*_s540 + _a4_3*_s542 + _a4_4*_s543 + _a4_5*_s544;
        const double _s548 = _a5_2*_s540 + _a5_3*_s542 + _a5_4*_s543 + _a5_5*_s544;
        const double _s549 = _s120 + _s516;
        const double _s550 = _s520 + _s93;
        const double _s551 = _s100 + _s526;
        const double _s552 = _a3_0*_a5_4 + _s113;
        const double _s553 = _s502 + _s552;
        const double _s554 = _s503 + _s553;
        const double _s555 = _a1_2*_s549 + _a1_3*_s550 + _a1_4*_s551 + _a1_5*_s554;
        const double _s556 = _a2_2*_s549 + _a2_3*_s550 + _a2_4*_s551 + _a2_5*_s554;
        const double _s557 = _a3_2*_s549 + _a3_3*_s550 + _a3_4*_s551 + _a3_5*_s554;
        const double _s558 = _a5_2*_s549 + _a5_3*_s550 + _a5_4*_s551 + _a5_5*_s554;
        const double _s559 = _a1_0*_a1_1;
        const double _s560 = _s121 + _s559;
        const double _s561 = _s117 + _s560;
        const double _s562 = _a1_0*_a3_1;
        const double _s563 = _s541 + _s562;
        const double _s564 = _a1_0*_a4_1;
        const double _s565 = _s108 + _s564;
        const double _s566 = _s104 + _s565;
        const double _s567 = _a1_0*_a5_1;
        const double _s568 = _s114 + _s567;
        const double _s569 = _s111 + _s568;
        const double _s570 = _a0_1*_a1_0;
        const double _s571 = _s487 + _s489;
        const double _s572 = -_s48;
        const double _s573 = _a1_3*_s28 + _a1_4*_s35 + _a1_5*_s41;
        const double _s574 = _a1_1*_s561 + _a1_3*_s563 + _a1_4*_s566 + _a1_5*_s569;
        const double _s575 = _a3_1*_s561 + _a3_3*_s563 + _a3_4*_s566 + _a3_5*_s569;
        const double _s576 = _a4_1*_s561 + _a4_3*_s563 + _a4_4*_s566 + _a4_5*_s569;
        const double _s577 = _a5_1*_s561 + _a5_3*_s563 + _a5_4*_s566 + _a5_5*_s569;
        const double _s578 = _s515 + _s559;
        const double _s579 = _s120 + _s578;
        const double _s580 = _a1_0*_a2_1;
        const double _s581 = _s495 + _s580;
        const double _s582 = _s519 + _s581;
        const double _s583 = _s582 + _s93;
        const double _s584 = _s525 + _s562;
        const double _s585 = _s100 + _s584;
        const double _s586 = _s553 + _s567;
        const double _s587 = _s534 + _s570;
        const double _s588 = -_s363;
        const double _s589 = _a1_3*_s369 + _a1_4*_s373 + _a1_5*_s377;
        const double _s590 = _a1_1*_s579 + _a1_3*_s583 + _a1_4*_s585 + _a1_5*_s586;
        const double _s591 = _a2_1*_s579 + _a2_3*_s583 + _a2_4*_s585 + _a2_5*_s586;
        const double _s592 = _a3_1*_s579 + _a3_3*_s583 + _a3_4*_s585 + _a3_5*_s586;
        const double _s593 = _a5_1*_s579 + _a5_3*_s583 + _a5_4*_s585 + _a5_5*_s586;
        const double _s594 = _a0_1*_a2_0;
        const double _s595 = _s491 + _s560;
        const double _s596 = _s581 + _s94;
        const double _s597 = _s498 + _s565;
        const double _s598 = _s502 + _s568;
        const double _s599 = _s487 + _s570;
        const double _s600 = -_s413;
        const double _s601 = _a1_3*_s415 + _a1_4*_s418 + _a1_5*_s420;
        const double _s602 = _a1_1*_s595 + _a1_3*_s596 + _a1_4*_s597 + _a1_5*_s598;
        const double _s603 = _a2_1*_s595 + _a2_3*_s596 + _a2_4*_s597 + _a2_5*_s598;
        const double _s604 = _a4_1*_s595 + _a4_3*_s596 + _a4_4*_s597 + _a4_5*_s598;
        const double _s605 = _a5_1*_s595 + _a5_3*_s596 + _a5_4*_s597 + _a5_5*_s598;
        const double _s606 = _s513 + _s578;
        const double _s607 = _s518 + _s582;
        const double _s608 = _s522 + _s584;
        const double _s609 = _s530 + _s564;
        const double _s610 = -_s449;
        const double _s611 = _a1_3*_s452 + _a1_4*_s455 + _a1_5*_s459;
        const double _s612 = _a1_1*_s606 + _a1_3*_s607 + _a1_4*_s608 + _a1_5*_s609;
        const double _s613 = _a2_1*_s606 + _a2_3*_s607 + _a2_4*_s608 + _a2_5*_s609;
        const double _s614 = _a3_1*_s606 + _a3_3*_s607 + _a3_4*_s608 + _a3_5*_s609;
        const double _s615 = _a4_1*_s606 + _a4_3*_s607 + _a4_4*_s608 + _a4_5*_s609;
        const double _s616 = _a0_2*_a3_0;
        const double _s617 = _s594 + _s616;
        const double _s618 = _a2_2 + _s0;
        const double _s619 = -_s618;
        const double _s620 = _s43 + _s47;
        const double _s621 = _a2_2*_s8 + _s13 + _s6;
        const double _s622 = _s224 + _s560;
        const double _s623 = _s212 + _s580;
        const double _s624 = _s623 + _s94;
        const double _s625 = _s218 + _s565;
        const double _s626 = _s221 + _s568;
        const double _s627 = -_s621;
        const double _s628 = -_s620;
        const double _s629 = _s16 + _s20;
        const double _s630 = _s30 + _s34;
        const double _s631 = _s37 + _s40;
        const double _s632 = _a1_2*_s629 + _a1_4*_s630 + _a1_5*_s631;
        const double _s633 = _a2_2*_s71 + _a2_4*_s59 + _a2_5*_s63 + _s6*_s8;
        const double _s634 = _a1_1*_s622 + _a1_2*_s624 + _a1_4*_s625 + _a1_5*_s626;
        const double _s635 = _a2_1*_s622 + _a2_2*_s624 + _a2_4*_s625 + _a2_5*_s626;
        const double _s636 = _a4_1*_s622 + _a4_2*_s624 + _a4_4*_s625 + _a4_5*_s626;
        const double _s637 = _a5_1*_s622 + _a5_2*_s624 + _a5_4*_s625 + _a5_5*_s626;
        const double _s638 = _a2_2 + _s438;
        const double _s639 = -_s638;
        const double _s640 = _s361 + _s43;
        const double _s641 = _s448 + _s640;
        const double _s642 = _a2_2*_s442 + _s445 + _s464;
        const double _s643 = _s224 + _s559;
        const double _s644 = _s514 + _s643;
        const double _s645 = _s513 + _s644;
        const double _s646 = _s519 + _s623;
        const double _s647 = _s518 + _s646;
        const double _s648 = _s215 + _s524;
        const double _s649 = _s522 + _s562;
        const double _s650 = _s648 + _s649;
        const double _s651 = _s218 + _s564;
        const double _s652 = _s529 + _s651;
        const double _s653 = _s488 + _s533;
        const double _s654 = _s532 + _s570;
        const double _s655 = -_s642;
        const double _s656 = -_s641;
        const double _s657 = _s16 + _s367;
        const double _s658 = _s451 + _s657;
        const double _s659 = _s23 + _s371;
        const double _s660 = _s454 + _s659;
        const double _s661 = _s30 + _s458;
        const double _s662 = _a1_2*_s658 + _a1_4*_s660 + _a1_5*_s661;
        const double _s663 = _a2_2*_s475 + _a2_4*_s467 + _a2_5*_s470 + _s442*_s464;
        const double _s664 = _a1_1*_s645 + _a1_2*_s647 + _a1_4*_s650 + _a1_5*_s652;
        const double _s665 = _a2_1*_s645 + _a2_2*_s647 + _a2_4*_s650 + _a2_5*_s652;
        const double _s666 = _a3_1*_s645 + _a3_2*_s647 + _a3_4*_s650 + _a3_5*_s652;
        const double _s667 = _a4_1*_s645 + _a4_2*_s647 + _a4_4*_s650 + _a4_5*_s652;
        const double _s668 = _a1_2*_a3_1;
        const double _s669 = _s47 + _s668;
        const double _s670 = _s174 + _s560;
        const double _s671 = _s101 + _s158 + _s562;
        const double _s672 = _s164 + _s565;
        const double _s673 = _s169 + _s568;
        const double _s674 = -_s669;
        const double _s675 = _a1_2*_s246 + _a1_4*_s247 + _a1_5*_s248;
        const double _s676 = _a1_1*_s670 + _a1_2*_s671 + _a1_4*_s672 + _a1_5*_s673;
        const double _s677 = _a3_1*_s670 + _a3_2*_s671 + _a3_4*_s672 + _a3_5*_s673;
        const double _s678 = _a4_1*_s670 + _a4_2*_s671 + _a4_4*_s672 + _a4_5*_s673;
        const double _s679 = _a5_1*_s670 + _a5_2*_s671 + _a5_4*_s672 + _a5_5*_s673;
        const double _s680 = _a2_2 + _s346;
        const double _s681 = -_s680;
        const double _s682 = _s46 + _s640;
        const double _s683 = _a2_2*_s352 + _s357 + _s385;
        const double _s684 = _s120 + _s644;
        const double _s685 = _s646 + _s93;
        const double _s686 = _s100 + _s562;
        const double _s687 = _s648 + _s686;
        const double _s688 = _s221 + _s567;
        const double _s689 = _s552 + _s688;
        const double _s690 = _s486 + _s570;
        const double _s691 = -_s683;
        const double _s692 = -_s682;
        const double _s693 = _s19 + _s657;
        const double _s694 = _s26 + _s659;
        const double _s695 = _s37 + _s376;
        const double _s696 = _a1_2*_s693 + _a1_4*_s694 + _a1_5*_s695;
        const double _s697 = _a2_2*_s397 + _a2_4*_s389 + _a2_5*_s392 + _s352*_s385;
        const double _s698 = _a1_1*_s684 + _a1_2*_s685 + _a1_4*_s687 + _a1_5*_s689;
        const double _s699 = _a2_1*_s684 + _a2_2*_s685 + _a2_4*_s687 + _a2_5*_s689;
        const double _s700 = _a3_1*_s684 + _a3_2*_s685 + _a3_4*_s687 + _a3_5*_s689;
        const double _s701 = _a5_1*_s684 + _a5_2*_s685 + _a5_4*_s687 + _a5_5*_s689;
        const double _s702 = _a1_3*_a4_1;
        const double _s703 = _s46 + _s702;
        const double _s704 = _s668 + _s703;
        const double _s705 = _s174 + _s559;
        const double _s706 = _s173 + _s705;
        const double _s707 = _s159 + _s686;
        const double _s708 = _s164 + _s564;
        const double _s709 = _s163 + _s708;
        const double _s710 = _s169 + _s567;
        const double _s711 = _s168 + _s710;
        const double _s712 = _a0_3*_a4_0;
        const double _s713 = _s690 + _s712;
        const double _s714 = -_s704;
        const double _s715 = _a1_2*_s180 + _a1_3*_s184 + _a1_5*_s188;
        const double _s716 = _a1_1*_s706 + _a1_2*_s707 + _a1_3*_s709 + _a1_5*_s711;
        const double _s717 = _a3_1*_s706 + _a3_2*_s707 + _a3_3*_s709 + _a3_5*_s711;
        const double _s718 = _a4_1*_s706 + _a4_2*_s707 + _a4_3*_s709 + _a4_5*_s711;
        const double _s719 = _a5_1*_s706 + _a5_2*_s707 + _a5_3*_s709 + _a5_5*_s711;
        const double _s720 = _a3_3 + _a5_5;
        const double _s721 = _a2_2 + _s720;
        const double _s722 = -_s721;
        const double _s723 = _s43 + _s44;
        const double _s724 = _s46 + _s723;
        const double _s725 = -_s720;
        const double _s726 = _s3 + _s5;
        const double _s727 = _a2_2*_s725 - _a3_3*_a5_5 + _s10 + _s726;
        const double _s728 = _s225 + _s559;
        const double _s729 = _s120 + _s728;
        const double _s730 = _s213 + _s580;
        const double _s731 = _s730 + _s93;
        const double _s732 = _s216 + _s686;
        const double _s733 = _s222 + _s567;
        const double _s734 = _s113 + _s733;
        const double _s735 = -_s727;
        const double _s736 = -_s724;
        const double _s737 = _s16 + _s19;
        const double _s738 = _s17 + _s737;
        const double _s739 = _s23 + _s24;
        const double _s740 = _s26 + _s739;
        const double _s741 = _s37 + _s39;
        const double _s742 = _s38 + _s741;
        const double _s743 = _a1_2*_s738 + _a1_3*_s740 + _a1_5*_s742;
        const double _s744 = _a2_2*(_a3_3*_a5_5 - _s10) + _a2_3*(_s51 + _s53) + _a2_5*(_s61 + _s62) + _s725*_s726;
        const double _s745 = _a1_1*_s729 + _a1_2*_s731 + _a1_3*_s732 + _a1_5*_s734;
        const double _s746 = _a2_1*_s729 + _a2_2*_s731 + _a2_3*_s732 + _a2_5*_s734;
        const double _s747 = _a3_1*_s729 + _a3_2*_s731 + _a3_3*_s732 + _a3_5*_s734;
        const double _s748 = _a5_1*_s729 + _a5_2*_s731 + _a5_3*_s732 + _a5_5*_s734;
        const double _s749 = _s617 + _s712;
        const double _s750 = _a2_2 + _s140;
        const double _s751 = -_s750;
        const double _s752 = _s43 + _s703;
        const double _s753 = _a2_3*_a4_2;
        const double _s754 = _s5 + _s753;
        const double _s755 = _a2_2*_s147 + _s150 + _s754;
        const double _s756 = _s173 + _s643;
        const double _s757 = _s154 + _s623;
        const double _s758 = _s163 + _s651;
        const double _s759 = _s168 + _s688;
        const double _s760 = -_s755;
        const double _s761 = -_s752;
        const double _s762 = _s144 + _s737;
        const double _s763 = _s182 + _s30;
        const double _s764 = _s33 + _s763;
        const double _s765 = _s186 + _s741;
        const double _s766 = _a1_2*_s762 + _a1_3*_s764 + _a1_5*_s765;
        const double _s767 = _a2_2*_s194 + _a2_3*_s191 + _a2_5*_s193 + _s147*_s754;
        const double _s768 = _a1_1*_s756 + _a1_2*_s757 + _a1_3*_s758 + _a1_5*_s759;
        const double _s769 = _a2_1*_s756 + _a2_2*_s757 + _a2_3*_s758 + _a2_5*_s759;
        const double _s770 = _a4_1*_s756 + _a4_2*_s757 + _a4_3*_s758 + _a4_5*_s759;
        const double _s771 = _a5_1*_s756 + _a5_2*_s757 + _a5_3*_s758 + _a5_5*_s759;
        const double _s772 = _a3_3 + _a4_5;
        const double _s773 = _a2_2 + _s772;
        const double _s774 = -_s773;
        const double _s775 = _s448 + _s723;
        const double _s776 = -_s772;
        const double _s777 = _s3 + _s463;
        const double _s778 = _a2_2*_s776 - _a3_3*_a4_5 + _s473 + _s777;
        const double _s779 = _s513 + _s728;
        const double _s780 = _s518 + _s730;
        const double _s781 = _s216 + _s649;
        const double _s782 = _s219 + _s564;
        const double _s783 = _s528 + _s782;
        const double _s784 = -_s778;
        const double _s785 = -_s775;
        const double _s786 = _s16 + _s17;
        const double _s787 = _s451 + _s786;
        const double _s788 = _s454 + _s739;
        const double _s789 = _s30 + _s31;
        const double _s790 = _s457 + _s789;
        const double _s791 = _a1_2*_s787 + _a1_3*_s788 + _a1_5*_s790;
        const double _s792 = _a2_2*(_a3_3*_a4_5 - _s473) + _a2_3*(_s466 + _s51) + _a2_5*(_s469 + _s56) + _s776*_s777;
        const double _s793 = _a1_1*_s779 + _a1_2*_s780 + _a1_3*_s781 + _a1_5*_s783;
        const double _s794 = _a2_1*_s779 + _a2_2*_s780 + _a2_3*_s781 + _a2_5*_s783;
        const double _s795 = _a3_1*_s779 + _a3_2*_s780 + _a3_3*_s781 + _a3_5*_s783;
        const double _s796 = _a4_1*_s779 + _a4_2*_s780 + _a4_3*_s781 + _a4_5*_s783;
        const double _s797 = _a0_4*_a5_0;
        const double _s798 = _a2_2 + _s267;
        const double _s799 = -_s798;
        const double _s800 = _a1_4*_a5_1;
        const double _s801 = _s702 + _s800;
        const double _s802 = _s43 + _s801;
        const double _s803 = _a2_4*_a5_2;
        const double _s804 = _s753 + _s803;
        const double _s805 = _a2_2*_s272 + _s276 + _s804;
        const double _s806 = _s290 + _s643;
        const double _s807 = _s280 + _s623;
        const double _s808 = _s284 + _s651;
        const double _s809 = _s287 + _s688;
        const double _s810 = _s570 + _s797;
        const double _s811 = _s712 + _s810;
        const double _s812 = -_s805;
        const double _s813 = -_s802;
        const double _s814 = _s144 + _s16 + _s270;
        const double _s815 = _s295 + _s763;
        const double _s816 = _s297 + _s37;
        const double _s817 = _s186 + _s816;
        const double _s818 = _a1_2*_s814 + _a1_3*_s815 + _a1_4*_s817;
        const double _s819 = _a2_2*_s303 + _a2_3*_s300 + _a2_4*_s302 + _s272*_s804;
        const double _s820 = _a1_1*_s806 + _a1_2*_s807 + _a1_3*_s808 + _a1_4*_s809;
        const double _s821 = _a2_1*_s806 + _a2_2*_s807 + _a2_3*_s808 + _a2_4*_s809;
        const double _s822 = _a4_1*_s806 + _a4_2*_s807 + _a4_3*_s808 + _a4_4*_s809;
        const double _s823 = _a5_1*_s806 + _a5_2*_s807 + _a5_3*_s808 + _a5_4*_s809;
        const double _s824 = _a3_3 + _a4_4;
        const double _s825 = _a2_2 + _s824;
        const double _s826 = -_s825;
        const double _s827 = _s45 + _s723;
        const double _s828 = -_s824;
        const double _s829 = _s3 + _s4;
        const double _s830 = _a2_2*_s828 - _a3_3*_a4_4 + _s829 + _s9;
        const double _s831 = _s119 + _s728;
        const double _s832 = _s730 + _s92;
        const double _s833 = _s216 + _s562 + _s99;
        const double _s834 = _s106 + _s782;
        const double _s835 = -_s830;
        const double _s836 = -_s827;
        const double _s837 = _s18 + _s786;
        const double _s838 = _s25 + _s739;
        const double _s839 = _s32 + _s789;
        const double _s840 = _a1_2*_s837 + _a1_3*_s838 + _a1_4*_s839;
        const double _s841 = _a2_2*(_s474 - _s9) + _a2_3*(_s51 + _s52) + _a2_4*(_s56 + _s57) + _s828*_s829;
        const double _s842 = _a1_1*_s831 + _a1_2*_s832 + _a1_3*_s833 + _a1_4*_s834;
        const double _s843 = _a2_1*_s831 + _a2_2*_s832 + _a2_3*_s833 + _a2_4*_s834;
        const double _s844 = _a3_1*_s831 + _a3_2*_s832 + _a3_3*_s833 + _a3_4*_s834;
        const double _s845 = _a4_1*_s831 + _a4_2*_s832 + _a4_3*_s833 + _a4_4*_s834;
        const double _s846 = _s668 + _s801;
        const double _s847 = _s290 + _s705;
        const double _s848 = _s282 + _s562;
        const double _s849 = _s159 + _s848;
        const double _s850 = _s284 + _s708;
        const double _s851 = _s287 + _s710;
        const double _s852 = -_s846;
        const double _s853 = _a1_2*_s294 + _a1_3*_s296 + _a1_4*_s298;
        const double _s854 = _a1_1*_s847 + _a1_2*_s849 + _a1_3*_s850 + _a1_4*_s851;
        const double _s855 = _a3_1*_s847 + _a3_2*_s849 + _a3_3*_s850 + _a3_4*_s851;
        const double _s856 = _a4_1*_s847 + _a4_2*_s849 + _a4_3*_s850 + _a4_4*_s851;
        const double _s857 = _a5_1*_s847 + _a5_2*_s849 + _a5_3*_s850 + _a5_4*_s851;
        const double _s858 = _a3_3 + _a5_4;
        const double _s859 = _a2_2 + _s858;
        const double _s860 = -_s859;
        const double _s861 = _s723 + _s800;
        const double _s862 = -_s858;
        const double _s863 = _a3_4*_a5_3;
        const double _s864 = _s3 + _s803;
        const double _s865 = _a2_2*_s862 - _a3_3*_a5_4 + _s863 + _s864;
        const double _s866 = _s289 + _s728;
        const double _s867 = _s279 + _s730;
        const double _s868 = _s216 + _s848;
        const double _s869 = _s286 + _s733;
        const double _s870 = -_s865;
        const double _s871 = -_s861;
        const double _s872 = _s270 + _s786;
        const double _s873 = _s293 + _s739;
        const double _s874 = _s38 + _s816;
        const double _s875 = _a1_2*_s872 + _a1_3*_s873 + _a1_4*_s874;
        const double _s876 = _a2_2*(_s396 - _s863) + _a2_3*(_s273 + _s51) + _a2_4*(_s301 + _s61) + _s862*_s864;
        const double _s877 = _a1_1*_s866 + _a1_2*_s867 + _a1_3*_s868 + _a1_4*_s869;
        const double _s878 = _a2_1*_s866 + _a2_2*_s867 + _a2_3*_s868 + _a2_4*_s869;
        const double _s879 = _a3_1*_s866 + _a3_2*_s867 + _a3_3*_s868 + _a3_4*_s869;
        const double _s880 = _a5_1*_s866 + _a5_2*_s867 + _a5_3*_s868 + _a5_4*_s869;
        const double _det = _a0_0*_s88 + _a0_1*_s234 + _a0_2*_s139 + _a0_3*_s266 + _a0_4*_s211 + _a0_5*_s320;
        const double _inv = 1.0/_det;
        _blk_etad[0] = _inv*(_b0_0*_s88 + _b1_0*(-_a0_1*_s86 - _a0_2*_s78 - _a0_3*_s79 - _a0_4*_s80 - _a0_5*_s81 + _s15*(-_a0_2*_s22 - _a0_3*_s29 - _a0_4*_s36 - _a0_5*_s42) + _s73*(-_a0_2*_a2_1 - _s336) + _s87*(-_a0_2*_s74 - _a0_3*_s75 - _a0_4*_s76 - _a0_5*_s77)) + _b2_0*(_a0_1*_s344 + _a0_2*(_a1_2*_s340 + _a1_3*_s341 + _a1_4*_s342 + _a1_5*_s343) + _a0_3*(_a3_2*_s340 + _a3_3*_s341 + _a3_4*_s342 + _a3_5*_s343) + _a0_4*(_a4_2*_s340 + _a4_3*_s341 + _a4_4*_s342 + _a4_5*_s343) + _a0_5*(_a5_2*_s340 + _a5_3*_s341 + _a5_4*_s342 + _a5_5*_s343) - _s324*(-_a0_2*_s326 - _a0_3*_s328 - _a0_4*_s330 - _a0_5*_s332) - _s339*(-_s333 - _s336) - _s345*(-_a0_2*_s340 - _a0_3*_s341 - _a0_4*_s342 - _a0_5*_s343)) + _b3_0*(-_a0_1*_s436 - _a0_2*(_a1_2*_s431 + _a1_3*_s432 + _a1_4*_s433 + _a1_5*_s434) - _a0_3*(_a2_2*_s431 + _a2_3*_s432 + _a2_4*_s433 + _a2_5*_s434) - _a0_4*(_a4_2*_s431 + _a4_3*_s432 + _a4_4*_s433 + _a4_5*_s434) - _a0_5*(_a5_2*_s431 + _a5_3*_s432 + _a5_4*_s433 + _a5_5*_s434) + _s412*(-_a0_2*_s414 - _a0_3*_s416 - _a0_4*_s419 - _a0_5*_s421) + _s430*(-_s335 - _s379) + _s437*(-_a0_2*_s431 - _a0_3*_s432 - _a0_4*_s433 - _a0_5*_s434)) + _b4_0*(_a0_1*_s405 + _a0_2*(_a1_2*_s400 + _a1_3*_s401 + _a1_4*_s402 + _a1_5*_s403) + _a0_3*(_a2_2*_s400 + _a2_3*_s401 + _a2_4*_s402 + _a2_5*_s403) + _a0_4*(_a3_2*_s400 + _a3_3*_s401 + _a3_4*_s402 + _a3_5*_s403) + _a0_5*(_a5_2*_s400 + _a5_3*_s401 + _a5_4*_s402 + _a5_5*_s403) - _s359*(-_a0_2*_s364 - _a0_3*_s370 - _a0_4*_s374 - _a0_5*_s378) - _s399*(-_s334 - _s380) - _s406*(-_a0_2*_s400 - _a0_3*_s401 - _a0_4*_s402 - _a0_5*_s403)) + _b5_0*(-_a0_1*_s483 - _a0_2*(_a1_2*_s478 + _a1_3*_s479 + _a1_4*_s480 + _a1_5*_s481) - _a0_3*(_a2_2*_s478 + _a2_3*_s479 + _a2_4*_s480 + _a2_5*_s481) - _a0_4*(_a3_2*_s478 + _a3_3*_s479 + _a3_4*_s480 + _a3_5*_s481) - _a0_5*(_a4_2*_s478 + _a4_3*_s479 + _a4_4*_s480 + _a4_5*_s481) + _s447*(-_a0_2*_s450 - _a0_3*_s453 - _a0_4*_s456 - _a0_5*_s460) + _s477*(-_a0_5*_a4_1 - _s380) + _s484*(-_a0_2*_s478 - _a0_3*_s479 - _a0_4*_s480 - _a0_5*_s481)));
        _blk_etad[1] = _inv*(_b0_0*_s234 + _b1_0*(_a0_0*_s86 + _a0_2*_s230 + _a0_3*_s231 + _a0_4*_s232 + _a0_5*_s233 - _s15*(-_a0_2*_s214 - _a0_3*_s217 - _a0_4*_s220 - _a0_5*_s223) - _s73*(-_s487 - _s490) - _s87*(-_a0_2*_s226 - _a0_3*_s227 - _a0_4*_s228 - _a0_5*_s229)) + _b2_0*(-_a0_0*_s344 - _a0_2*(_a1_2*_s545 + _a1_3*_s546 + _a1_4*_s547 + _a1_5*_s548) - _a0_3*(_a3_2*_s545 + _a3_3*_s546 + _a3_4*_s547 + _a3_5*_s548) - _a0_4*(_a4_2*_s545 + _a4_3*_s546 + _a4_4*_s547 + _a4_5*_s548) - _a0_5*(_a5_2*_s545 + _a5_3*_s546 + _a5_4*_s547 + _a5_5*_s548) + _s324*(-_a0_2*_s540 - _a0_3*_s542 - _a0_4*_s543 - _a0_5*_s544) + _s339*(-_s489 - _s508) + _s345*(-_a0_2*_s545 - _a0_3*_s546 - _a0_4*_s547 - _a0_5*_s548)) + _b3_0*(_a0_0*_s436 + _a0_2*(_a1_2*_s509 + _a1_3*_s510 + _a1_4*_s511 + _a1_5*_s512) + _a0_3*(_a2_2*_s509 + _a2_3*_s510 + _a2_4*_s511 + _a2_5*_s512) + _a0_4*(_a4_2*_s509 + _a4_3*_s510 + _a4_4*_s511 + _a4_5*_s512) + _a0_5*(_a5_2*_s509 + _a5_3*_s510 + _a5_4*_s511 + _a5_5*_s512) - _s412*(-_a0_2*_s494 - _a0_3*_s497 - _a0_4*_s501 - _a0_5*_s505) - _s430*(-_s506 - _s508) - _s437*(-_a0_2*_s509 - _a0_3*_s510 - _a0_4*_s511 - _a0_5*_s512)) + _b4_0*(-_a0_0*_s405 - _a0_2*(_a1_2*_s555 + _a1_3*_s556 + _a1_4*_s557 + _a1_5*_s558) - _a0_3*(_a2_2*_s555 + _a2_3*_s556 + _a2_4*_s557 + _a2_5*_s558) - _a0_4*(_a3_2*_s555 + _a3_3*_s556 + _a3_4*_s557 + _a3_5*_s558) - _a0_5*(_a5_2*_s555 + _a5_3*_s556 + _a5_4*_s557 + _a5_5*_s558) + _s359*(-_a0_2*_s549 - _a0_3*_s550 - _a0_4*_s551 - _a0_5*_s554) + _s399*(-_s486 - _s535) + _s406*(-_a0_2*_s555 - _a0_3*_s556 - _a0_4*_s557 - _a0_5*_s558)) + _b5_0*(_a0_0*_s483 + _a0_2*(_a1_2*_s536 + _a1_3*_s537 + _a1_4*_s538 + _a1_5*_s539) + _a0_3*(_a2_2*_s536 + _a2_3*_s537 + _a2_4*_s538 + _a2_5*_s539) + _a0_4*(_a3_2*_s536 + _a3_3*_s537 + _a3_4*_s538 + _a3_5*_s539) + _a0_5*(_a4_2*_s536 + _a4_3*_s537 + _a4_4*_s538 + _a4_5*_s539) - _s447*(-_a0_2*_s517 - _a0_3*_s521 - _a0_4*_s527 - _a0_5*_s531) - _s477*(-_s532 - _s535) - _s484*(-_a0_2*_s536 - _a0_3*_s537 - _a0_4*_s538 - _a0_5*_s539)));
        _blk_etad[2] = _inv*(_b0_0*_s139 + _b1_0*(-_a0_0*_s137 - _a0_1*_s130 - _a0_3*_s131 - _a0_4*_s132 - _a0_5*_s133 + _s125*(-_s571 - _s594) + _s138*(-_a0_1*_s126 - _a0_3*_s127 - _a0_4*_s128 - _a0_5*_s129) + _s89*(-_a0_1*_s96 - _a0_3*_s103 - _a0_4*_s110 - _a0_5*_s116)) + _b2_0*(_a0_0*(-_a1_1*_s85 - _a1_3*_s134 - _a1_4*_s135 - _a1_5*_s136 - _s2*_s573 + _s49*_s572) + _a0_1*(_a1_1*_s574 + _a1_3*_s575 + _a1_4*_s576 + _a1_5*_s577) + _a0_3*(_a3_1*_s574 + _a3_3*_s575 + _a3_4*_s576 + _a3_5*_s577) + _a0_4*(_a4_1*_s574 + _a4_3*_s575 + _a4_4*_s576 + _a4_5*_s577) + _a0_5*(_a5_1*_s574 + _a5_3*_s575 + _a5_4*_s576 + _a5_5*_s577) - (-_a1_1 - _s1)*(-_a0_1*_s574 - _a0_3*_s575 - _a0_4*_s576 - _a0_5*_s577) - (-_s570 - _s571)*(-_a1_1*_s49 + _s2*_s572 - _s573 - _s72) - (-_a1_1*_s2 - _s14 - _s48)*(-_a0_1*_s561 - _a0_3*_s563 - _a0_4*_s566 - _a0_5*_s569)) + _b3_0*(-_a0_0*(-_a1_1*_s435 - _a1_3*(_a2_3*_s415 + _a2_4*_s418 + _a2_5*_s420) - _a1_4*(_a4_3*_s415 + _a4_4*_s418 + _a4_5*_s420) - _a1_5*(_a5_3*_s415 + _a5_4*_s418 + _a5_5*_s420) - _s408*_s601 + _s422*_s600) - _a0_1*(_a1_1*_s602 + _a1_3*_s603 + _a1_4*_s604 + _a1_5*_s605) - _a0_3*(_a2_1*_s602 + _a2_3*_s603 + _a2_4*_s604 + _a2_5*_s605) - _a0_4*(_a4_1*_s602 + _a4_3*_s603 + _a4_4*_s604 + _a4_5*_s605) - _a0_5*(_a5_1*_s602 + _a5_3*_s603 + _a5_4*_s604 + _a5_5*_s605) + (-_a1_1 - _s407)*(-_a0_1*_s602 - _a0_3*_s603 - _a0_4*_s604 - _a0_5*_s605) + (-_s506 - _s599)*(-_a1_1*_s422 + _s408*_s600 - _s429 - _s601) + (-_a1_1*_s408 - _s411 - _s413)*(-_a0_1*_s595 - _a0_3*_s596 - _a0_4*_s597 - _a0_5*_s598)) + _b4_0*(_a0_0*(-_a1_1*_s404 - _a1_3*(_a2_3*_s369 + _a2_4*_s373 + _a2_5*_s377) - _a1_4*(_a3_3*_s369 + _a3_4*_s373 + _a3_5*_s377) - _a1_5*(_a5_3*_s369 + _a5_4*_s373 + _a5_5*_s377) - _s348*_s589 + _s381*_s588) + _a0_1*(_a1_1*_s590 + _a1_3*_s591 + _a1_4*_s592 + _a1_5*_s593) + _a0_3*(_a2_1*_s590 + _a2_3*_s591 + _a2_4*_s592 + _a2_5*_s593) + _a0_4*(_a3_1*_s590 + _a3_3*_s591 + _a3_4*_s592 + _a3_5*_s593) + _a0_5*(_a5_1*_s590 + _a5_3*_s591 + _a5_4*_s592 + _a5_5*_s593) - (-_a1_1 - _s347)*(-_a0_1*_s590 - _a0_3*_s591 - _a0_4*_s592 - _a0_5*_s593) - (-_s486 - _s587)*(-_a1_1*_s381 + _s348*_s588 - _s398 - _s589) - (-_a1_1*_s348 - _s358 - _s363)*(-_a0_1*_s579 - _a0_3*_s583 - _a0_4*_s585 - _a0_5*_s586)) + _b5_0*(-_a0_0*(-_a1_1*_s482 - _a1_3*(_a2_3*_s452 + _a2_4*_s455 + _a2_5*_s459) - _a1_4*(_a3_3*_s452 + _a3_4*_s455 + _a3_5*_s459) - _a1_5*(_a4_3*_s452 + _a4_4*_s455 + _a4_5*_s459) - _s440*_s611 + _s461*_s610) - _a0_1*(_a1_1*_s612 + _a1_3*_s613 + _a1_4*_s614 + _a1_5*_s615) - _a0_3*(_a2_1*_s612 + _a2_3*_s613 + _a2_4*_s614 + _a2_5*_s615) - _a0_4*(_a3_1*_s612 + _a3_3*_s613 + _a3_4*_s614 + _a3_5*_s615) - _a0_5*(_a4_1*_s612 + _a4_3*_s613 + _a4_4*_s614 + _a4_5*_s615) + (-_a1_1 - _s439)*(-_a0_1*_s612 - _a0_3*_s613 - _a0_4*_s614 - _a0_5*_s615) + (-_s532 - _s587)*(-_a1_1*_s461 + _s440*_s610 - _s476 - _s611) + (-_a1_1*_s440 - _s446 - _s449)*(-_a0_1*_s606 - _a0_3*_s607 - _a0_4*_s608 - _a0_5*_s609)));
        _blk_etad[3] = _inv*(_b0_0*_s266 + _b1_0*(_a0_0*_s264 + _a0_1*_s256 + _a0_2*_s257 + _a0_4*_s258 + _a0_5*_s259 - _s239*(-_a0_1*_s240 - _a0_2*_s241 - _a0_4*_s242 - _a0_5*_s243) - _s251*(-_s487 - _s617) - _s265*(-_a0_1*_s252 - _a0_2*_s253 - _a0_4*_s254 - _a0_5*_s255)) + _b2_0*(-_a0_0*(-_a1_1*_s263 - _a1_2*_s260 - _a1_4*_s261 - _a1_5*_s262 - _s236*_s675 + _s244*_s674) - _a0_1*(_a1_1*_s676 + _a1_2*_s677 + _a1_4*_s678 + _a1_5*_s679) - _a0_2*(_a3_1*_s676 + _a3_2*_s677 + _a3_4*_s678 + _a3_5*_s679) - _a0_4*(_a4_1*_s676 + _a4_2*_s677 + _a4_4*_s678 + _a4_5*_s679) - _a0_5*(_a5_1*_s676 + _a5_2*_s677 + _a5_4*_s678 + _a5_5*_s679) + (-_a1_1 - _s235)*(-_a0_1*_s676 - _a0_2*_s677 - _a0_4*_s678 - _a0_5*_s679) + (-_s599 - _s616)*(-_a1_1*_s244 + _s236*_s674 - _s250 - _s675) + (-_a1_1*_s236 - _s238 - _s669)*(-_a0_1*_s670 - _a0_2*_s671 - _a0_4*_s672 - _a0_5*_s673)) + _b3_0*(_a0_0*(_a1_1*_s633 - _a1_2*(_a2_2*_s629 + _a2_4*_s630 + _a2_5*_s631) - _a1_4*(_a4_2*_s629 + _a4_4*_s630 + _a4_5*_s631) - _a1_5*(_a5_2*_s629 + _a5_4*_s630 + _a5_5*_s631) - _s619*_s632 + _s627*_s628) + _a0_1*(_a1_1*_s634 + _a1_2*_s635 + _a1_4*_s636 + _a1_5*_s637) + _a0_2*(_a2_1*_s634 + _a2_2*_s635 + _a2_4*_s636 + _a2_5*_s637) + _a0_4*(_a4_1*_s634 + _a4_2*_s635 + _a4_4*_s636 + _a4_5*_s637) + _a0_5*(_a5_1*_s634 + _a5_2*_s635 + _a5_4*_s636 + _a5_5*_s637) - (-_a1_1 - _s618)*(-_a0_1*_s634 - _a0_2*_s635 - _a0_4*_s636 - _a0_5*_s637) - (-_s488 - _s599)*(-_a1_1*_s627 + _s619*_s628 - _s632 - _s633) - (-_a1_1*_s619 - _s620 - _s621)*(-_a0_1*_s622 - _a0_2*_s624 - _a0_4*_s625 - _a0_5*_s626)) + _b4_0*(-_a0_0*(_a1_1*_s697 - _a1_2*(_a2_2*_s693 + _a2_4*_s694 + _a2_5*_s695) - _a1_4*(_a3_2*_s693 + _a3_4*_s694 + _a3_5*_s695) - _a1_5*(_a5_2*_s693 + _a5_4*_s694 + _a5_5*_s695) - _s681*_s696 + _s691*_s692) - _a0_1*(_a1_1*_s698 + _a1_2*_s699 + _a1_4*_s700 + _a1_5*_s701) - _a0_2*(_a2_1*_s698 + _a2_2*_s699 + _a2_4*_s700 + _a2_5*_s701) - _a0_4*(_a3_1*_s698 + _a3_2*_s699 + _a3_4*_s700 + _a3_5*_s701) - _a0_5*(_a5_1*_s698 + _a5_2*_s699 + _a5_4*_s700 + _a5_5*_s701) + (-_a1_1 - _s680)*(-_a0_1*_s698 - _a0_2*_s699 - _a0_4*_s700 - _a0_5*_s701) + (-_s653 - _s690)*(-_a1_1*_s691 + _s681*_s692 - _s696 - _s697) + (-_a1_1*_s681 - _s682 - _s683)*(-_a0_1*_s684 - _a0_2*_s685 - _a0_4*_s687 - _a0_5*_s689)) + _b5_0*(_a0_0*(_a1_1*_s663 - _a1_2*(_a2_2*_s658 + _a2_4*_s660 + _a2_5*_s661) - _a1_4*(_a3_2*_s658 + _a3_4*_s660 + _a3_5*_s661) - _a1_5*(_a4_2*_s658 + _a4_4*_s660 + _a4_5*_s661) - _s639*_s662 + _s655*_s656) + _a0_1*(_a1_1*_s664 + _a1_2*_s665 + _a1_4*_s666 + _a1_5*_s667) + _a0_2*(_a2_1*_s664 + _a2_2*_s665 + _a2_4*_s666 + _a2_5*_s667) + _a0_4*(_a3_1*_s664 + _a3_2*_s665 + _a3_4*_s666 + _a3_5*_s667) + _a0_5*(_a4_1*_s664 + _a4_2*_s665 + _a4_4*_s666 + _a4_5*_s667) - (-_a1_1 - _s638)*(-_a0_1*_s664 - _a0_2*_s665 - _a0_4*_s666 - _a0_5*_s667) - (-_s653 - _s654)*(-_a1_1*_s655 + _s639*_s656 - _s662 - _s663) - (-_a1_1*_s639 - _s641 - _s642)*(-_a0_1*_s645 - _a0_2*_s647 - _a0_4*_s650 - _a0_5*_s652)));
        _blk_etad[4] = _inv*(_b0_0*_s211 + _b1_0*(-_a0_0*_s209 - _a0_1*_s201 - _a0_2*_s202 - _a0_3*_s203 - _a0_5*_s204 + _s152*(-_a0_1*_s157 - _a0_2*_s161 - _a0_3*_s166 - _a0_5*_s171) + _s196*(-_s486 - _s749) + _s210*(-_a0_1*_s197 - _a0_2*_s198 - _a0_3*_s199 - _a0_5*_s200)) + _b2_0*(_a0_0*(-_a1_1*_s208 - _a1_2*_s205 - _a1_3*_s206 - _a1_5*_s207 - _s142*_s715 + _s176*_s714) + _a0_1*(_a1_1*_s716 + _a1_2*_s717 + _a1_3*_s718 + _a1_5*_s719) + _a0_2*(_a3_1*_s716 + _a3_2*_s717 + _a3_3*_s718 + _a3_5*_s719) + _a0_3*(_a4_1*_s716 + _a4_2*_s717 + _a4_3*_s718 + _a4_5*_s719) + _a0_5*(_a5_1*_s716 + _a5_2*_s717 + _a5_3*_s718 + _a5_5*_s719) - (-_a1_1 - _s141)*(-_a0_1*_s716 - _a0_2*_s717 - _a0_3*_s718 - _a0_5*_s719) - (-_s616 - _s713)*(-_a1_1*_s176 + _s142*_s714 - _s195 - _s715) - (-_a1_1*_s142 - _s151 - _s704)*(-_a0_1*_s706 - _a0_2*_s707 - _a0_3*_s709 - _a0_5*_s711)) + _b3_0*(-_a0_0*(_a1_1*_s767 - _a1_2*(_a2_2*_s762 + _a2_3*_s764 + _a2_5*_s765) - _a1_3*(_a4_2*_s762 + _a4_3*_s764 + _a4_5*_s765) - _a1_5*(_a5_2*_s762 + _a5_3*_s764 + _a5_5*_s765) - _s751*_s766 + _s760*_s761) - _a0_1*(_a1_1*_s768 + _a1_2*_s769 + _a1_3*_s770 + _a1_5*_s771) - _a0_2*(_a2_1*_s768 + _a2_2*_s769 + _a2_3*_s770 + _a2_5*_s771) - _a0_3*(_a4_1*_s768 + _a4_2*_s769 + _a4_3*_s770 + _a4_5*_s771) - _a0_5*(_a5_1*_s768 + _a5_2*_s769 + _a5_3*_s770 + _a5_5*_s771) + (-_a1_1 - _s750)*(-_a0_1*_s768 - _a0_2*_s769 - _a0_3*_s770 - _a0_5*_s771) + (-_s488 - _s713)*(-_a1_1*_s760 + _s751*_s761 - _s766 - _s767) + (-_a1_1*_s751 - _s752 - _s755)*(-_a0_1*_s756 - _a0_2*_s757 - _a0_3*_s758 - _a0_5*_s759)) + _b4_0*(_a0_0*(_a1_1*_s744 - _a1_2*(_a2_2*_s738 + _a2_3*_s740 + _a2_5*_s742) - _a1_3*(_a3_2*_s738 + _a3_3*_s740 + _a3_5*_s742) - _a1_5*(_a5_2*_s738 + _a5_3*_s740 + _a5_5*_s742) - _s722*_s743 + _s735*_s736) + _a0_1*(_a1_1*_s745 + _a1_2*_s746 + _a1_3*_s747 + _a1_5*_s748) + _a0_2*(_a2_1*_s745 + _a2_2*_s746 + _a2_3*_s747 + _a2_5*_s748) + _a0_3*(_a3_1*_s745 + _a3_2*_s746 + _a3_3*_s747 + _a3_5*_s748) + _a0_5*(_a5_1*_s745 + _a5_2*_s746 + _a5_3*_s747 + _a5_5*_s748) - (-_a1_1 - _s721)*(-_a0_1*_s745 - _a0_2*_s746 - _a0_3*_s747 - _a0_5*_s748) - (-_s490 - _s690)*(-_a1_1*_s735 + _s722*_s736 - _s743 - _s744) - (-_a1_1*_s722 - _s724 - _s727)*(-_a0_1*_s729 - _a0_2*_s731 - _a0_3*_s732 - _a0_5*_s734)) + _b5_0*(-_a0_0*(_a1_1*_s792 - _a1_2*(_a2_2*_s787 + _a2_3*_s788 + _a2_5*_s790) - _a1_3*(_a3_2*_s787 + _a3_3*_s788 + _a3_5*_s790) - _a1_5*(_a4_2*_s787 + _a4_3*_s788 + _a4_5*_s790) - _s774*_s791 + _s784*_s785) - _a0_1*(_a1_1*_s793 + _a1_2*_s794 + _a1_3*_s795 + _a1_5*_s796) - _a0_2*(_a2_1*_s793 + _a2_2*_s794 + _a2_3*_s795 + _a2_5*_s796) - _a0_3*(_a3_1*_s793 + _a3_2*_s794 + _a3_3*_s795 + _a3_5*_s796) - _a0_5*(_a4_1*_s793 + _a4_2*_s794 + _a4_3*_s795 + _a4_5*_s796) + (-_a1_1 - _s773)*(-_a0_1*_s793 - _a0_2*_s794 - _a0_3*_s795 - _a0_5*_s796) + (-_s490 - _s654)*(-_a1_1*_s784 + _s774*_s785 - _s791 - _s792) + (-_a1_1*_s774 - _s775 - _s778)*(-_a0_1*_s779 - _a0_2*_s780 - _a0_3*_s781 - _a0_5*_s783)));
        _blk_etad[5] = _inv*(_b0_0*_s320 + _b1_0*(_a0_0*_s318 + _a0_1*_s310 + _a0_2*_s311 + _a0_3*_s312 + _a0_4*_s313 - _s278*(-_a0_1*_s281 - _a0_2*_s283 - _a0_3*_s285 - _a0_4*_s288) - _s305*(-_s749 - _s797) - _s319*(-_a0_1*_s306 - _a0_2*_s307 - _a0_3*_s308 - _a0_4*_s309)) + _b2_0*(-_a0_0*(-_a1_1*_s317 - _a1_2*_s314 - _a1_3*_s315 - _a1_4*_s316 - _s269*_s853 + _s291*_s852) - _a0_1*(_a1_1*_s854 + _a1_2*_s855 + _a1_3*_s856 + _a1_4*_s857) - _a0_2*(_a3_1*_s854 + _a3_2*_s855 + _a3_3*_s856 + _a3_4*_s857) - _a0_3*(_a4_1*_s854 + _a4_2*_s855 + _a4_3*_s856 + _a4_4*_s857) - _a0_4*(_a5_1*_s854 + _a5_2*_s855 + _a5_3*_s856 + _a5_4*_s857) + (-_a1_1 - _s268)*(-_a0_1*_s854 - _a0_2*_s855 - _a0_3*_s856 - _a0_4*_s857) + (-_s616 - _s811)*(-_a1_1*_s291 + _s269*_s852 - _s304 - _s853) + (-_a1_1*_s269 - _s277 - _s846)*(-_a0_1*_s847 - _a0_2*_s849 - _a0_3*_s850 - _a0_4*_s851)) + _b3_0*(_a0_0*(_a1_1*_s819 - _a1_2*(_a2_2*_s814 + _a2_3*_s815 + _a2_4*_s817) - _a1_3*(_a4_2*_s814 + _a4_3*_s815 + _a4_4*_s817) - _a1_4*(_a5_2*_s814 + _a5_3*_s815 + _a5_4*_s817) - _s799*_s818 + _s812*_s813) + _a0_1*(_a1_1*_s820 + _a1_2*_s821 + _a1_3*_s822 + _a1_4*_s823) + _a0_2*(_a2_1*_s820 + _a2_2*_s821 + _a2_3*_s822 + _a2_4*_s823) + _a0_3*(_a4_1*_s820 + _a4_2*_s821 + _a4_3*_s822 + _a4_4*_s823) + _a0_4*(_a5_1*_s820 + _a5_2*_s821 + _a5_3*_s822 + _a5_4*_s823) - (-_a1_1 - _s798)*(-_a0_1*_s820 - _a0_2*_s821 - _a0_3*_s822 - _a0_4*_s823) - (-_s488 - _s811)*(-_a1_1*_s812 + _s799*_s813 - _s818 - _s819) - (-_a1_1*_s799 - _s802 - _s805)*(-_a0_1*_s806 - _a0_2*_s807 - _a0_3*_s808 - _a0_4*_s809)) + _b4_0*(-_a0_0*(_a1_1*_s876 - _a1_2*(_a2_2*_s872 + _a2_3*_s873 + _a2_4*_s874) - _a1_3*(_a3_2*_s872 + _a3_3*_s873 + _a3_4*_s874) - _a1_4*(_a5_2*_s872 + _a5_3*_s873 + _a5_4*_s874) - _s860*_s875 + _s870*_s871) - _a0_1*(_a1_1*_s877 + _a1_2*_s878 + _a1_3*_s879 + _a1_4*_s880) - _a0_2*(_a2_1*_s877 + _a2_2*_s878 + _a2_3*_s879 + _a2_4*_s880) - _a0_3*(_a3_1*_s877 + _a3_2*_s878 + _a3_3*_s879 + _a3_4*_s880) - _a0_4*(_a5_1*_s877 + _a5_2*_s878 + _a5_3*_s879 + _a5_4*_s880) + (-_a1_1 - _s859)*(-_a0_1*_s877 - _a0_2*_s878 - _a0_3*_s879 - _a0_4*_s880) + (-_s490 - _s810)*(-_a1_1*_s870 + _s860*_s871 - _s875 - _s876) + (-_a1_1*_s860 - _s861 - _s865)*(-_a0_1*_s866 - _a0_2*_s867 - _a0_3*_s868 - _a0_4*_s869)) + _b5_0*(_a0_0*(_a1_1*_s841 - _a1_2*(_a2_2*_s837 + _a2_3*_s838 + _a2_4*_s839) - _a1_3*(_a3_2*_s837 + _a3_3*_s838 + _a3_4*_s839) - _a1_4*(_a4_2*_s837 + _a4_3*_s838 + _a4_4*_s839) - _s826*_s840 + _s835*_s836) + _a0_1*(_a1_1*_s842 + _a1_2*_s843 + _a1_3*_s844 + _a1_4*_s845) + _a0_2*(_a2_1*_s842 + _a2_2*_s843 + _a2_3*_s844 + _a2_4*_s845) + _a0_3*(_a3_1*_s842 + _a3_2*_s843 + _a3_3*_s844 + _a3_4*_s845) + _a0_4*(_a4_1*_s842 + _a4_2*_s843 + _a4_3*_s844 + _a4_4*_s845) - (-_a1_1 - _s825)*(-_a0_1*_s842 - _a0_2*_s843 - _a0_3*_s844 - _a0_4*_s845) - (-_s485 - _s490 - _s570)*(-_a1_1*_s835 + _s826*_s836 - _s840 - _s841) - (-_a1_1*_s826 - _s827 - _s830)*(-_a0_1*_s831 - _a0_2*_s832 - _a0_3*_s833 - _a0_4*_s834)));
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
    /* Total ops: 1550 */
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
    1, {12, 1}, 12, 1550,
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
    /* Intermediate terms (296) */
    const double _tmp0 = nhgen_cos(elbow);
    const double _tmp1 = (_tmp0*_tmp0);
    const double _tmp2 = nhgen_sin(wrist_1);
    const double _tmp3 = (5580849843.0/400000000000.0)*_tmp2;
    const double _tmp4 = nhgen_cos(wrist_1);
    const double _tmp5 = (_tmp4*_tmp4);
    const double _tmp6 = nhgen_cos(shoulder_lift);
    const double _tmp7 = (_tmp6*_tmp6);
    const double _tmp8 = (859244655081.0/2000000000000.0)*_tmp5;
    const double _tmp9 = nhgen_cos(wrist_2);
    const double _tmp10 = (_tmp9*_tmp9);
    const double _tmp11 = (83427634273.0/5000000000000.0)*_tmp10;
    const double _tmp12 = _tmp1*_tmp11;
    const double _tmp13 = _tmp11*_tmp7;
    const double _tmp14 = _tmp11*_tmp5;
    const double _tmp15 = nhgen_cos(wrist_3);
    const double _tmp16 = (_tmp15*_tmp15);
    const double _tmp17 = (83427634273.0/5000000000000.0)*_tmp16;
    const double _tmp18 = _tmp1*_tmp7;
    const double _tmp19 = (83427634273.0/2500000000000.0)*_tmp16;
    const double _tmp20 = _tmp18*_tmp19;
    const double _tmp21 = _tmp19*_tmp5;
    const double _tmp22 = _tmp1*_tmp21;
    const double _tmp23 = _tmp21*_tmp7;
    const double _tmp24 = (5580849843.0/200000000000.0)*_tmp2;
    const double _tmp25 = nhgen_sin(shoulder_lift);
    const double _tmp26 = nhgen_sin(elbow);
    const double _tmp27 = _tmp26*_tmp6;
    const double _tmp28 = _tmp25*_tmp27;
    const double _tmp29 = _tmp0*_tmp2;
    const double _tmp30 = (60468099.0/4000000000.0)*_tmp29;
    const double _tmp31 = _tmp26*_tmp4;
    const double _tmp32 = (60468099.0/4000000000.0)*_tmp31;
    const double _tmp33 = _tmp0*_tmp31;
    const double _tmp34 = _tmp25*_tmp6;
    const double _tmp35 = (5580849843.0/400000000000.0)*_tmp4;
    const double _tmp36 = (83427634273.0/2500000000000.0)*_tmp10;
    const double _tmp37 = _tmp36*_tmp5;
    const double _tmp38 = _tmp18*_tmp5;
    const double _tmp39 = _tmp0*_tmp25;
    const double _tmp40 = _tmp27*_tmp39;
    const double _tmp41 = (83427634273.0/1250000000000.0)*_tmp38;
    const double _tmp42 = _tmp10*_tmp41;
    const double _tmp43 = _tmp1*_tmp34;
    const double _tmp44 = _tmp39*_tmp4;
    const double _tmp45 = _tmp29*_tmp31;
    const double _tmp46 = _tmp2*_tmp4;
    const double _tmp47 = _tmp34*_tmp46;
    const double _tmp48 = _tmp43*_tmp46;
    const double _tmp49 = _tmp45*_tmp7;
    const double _tmp50 = _tmp40*_tmp5;
    const double _tmp51 = _tmp0*_tmp26;
    const double _tmp52 = nhgen_sin(wrist_3);
    const double _tmp53 = _tmp15*_tmp52;
    const double _tmp54 = (83427634273.0/2500000000000.0)*_tmp53;
    const double _tmp55 = _tmp34*_tmp9;
    const double _tmp56 = _tmp19*_tmp40;
    const double _tmp57 = _tmp19*_tmp45;
    const double _tmp58 = _tmp19*_tmp47;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp16;
    const double _tmp60 = _tmp48*_tmp59;
    const double _tmp61 = _tmp49*_tmp59;
    const double _tmp62 = _tmp50*_tmp59;
    const double _tmp63 = (83427634273.0/1250000000000.0)*_tmp10;
    const double _tmp64 = _tmp34*_tmp53;
    const double _tmp65 = _tmp1*_tmp9;
    const double _tmp66 = (83427634273.0/1250000000000.0)*_tmp65;
    const double _tmp67 = _tmp46*_tmp53;
    const double _tmp68 = _tmp51*_tmp53;
    const double _tmp69 = _tmp7*_tmp9;
    const double _tmp70 = (83427634273.0/1250000000000.0)*_tmp69;
    const double _tmp71 = _tmp5*_tmp9;
    const double _tmp72 = (83427634273.0/1250000000000.0)*_tmp71;
    const double _tmp73 = _tmp53*_tmp7;
    const double _tmp74 = _tmp65*_tmp73;
    const double _tmp75 = _tmp5*_tmp53;
    const double _tmp76 = _tmp69*_tmp75;
    const double _tmp77 = _tmp2*_tmp27;
    const double _tmp78 = _tmp44*_tmp77;
    const double _tmp79 = _tmp11*_tmp16;
    const double _tmp80 = _tmp11 - _tmp79;
    const double _tmp81 = _tmp25*_tmp26;
    const double _tmp82 = (7764815301.0/4000000000000.0)*_tmp4;
    const double _tmp83 = (7764815301.0/4000000000000.0)*_tmp2;
    const double _tmp84 = _tmp0*_tmp6;
    const double _tmp85 = _tmp2*_tmp81;
    const double _tmp86 = nhgen_sin(wrist_2);
    const double _tmp87 = _tmp86*_tmp9;
    const double _tmp88 = (83427634273.0/5000000000000.0)*_tmp87;
    const double _tmp89 = _tmp27*_tmp4;
    const double _tmp90 = _tmp29*_tmp6;
    const double _tmp91 = (83427634273.0/5000000000000.0)*_tmp53;
    const double _tmp92 = _tmp86*_tmp91;
    const double _tmp93 = _tmp4*_tmp92;
    const double _tmp94 = _tmp2*_tmp39;
    const double _tmp95 = _tmp17*_tmp87;
    const double _tmp96 = -_tmp27*_tmp83 - _tmp39*_tmp83 + _tmp44*_tmp88 - _tmp44*_tmp95 + _tmp77*_tmp92 - _tmp81*_tmp82 + _tmp81*_tmp93 + _tmp82*_tmp84 - _tmp84*_tmp93 - _tmp85*_tmp88 + _tmp85*_tmp95 + _tmp88*_tmp89 + _tmp88*_tmp90 - _tmp89*_tmp95 - _tmp90*_tmp95 + _tmp92*_tmp94;
    const double _tmp97 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp96;
    const double _tmp98 = (3267993671.0/8000000000.0)*_tmp25 + _tmp97;
    const double _tmp99 = (1182782365727.0/5000000000000.0)*_tmp4;
    const double _tmp100 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp101 = _tmp17*_tmp4;
    const double _tmp102 = _tmp17*_tmp2;
    const double _tmp103 = _tmp9*_tmp91;
    const double _tmp104 = _tmp100*_tmp27 + _tmp100*_tmp39 + _tmp101*_tmp81 - _tmp101*_tmp84 + _tmp102*_tmp27 + _tmp102*_tmp39 + _tmp103*_tmp44 - _tmp103*_tmp85 + _tmp103*_tmp89 + _tmp103*_tmp90 + _tmp81*_tmp99 - _tmp84*_tmp99;
    const double _tmp105 = -_tmp2*_tmp25*_tmp26 + _tmp44 + _tmp89 + _tmp90;
    const double _tmp106 = -_tmp105*_tmp86;
    const double _tmp107 = (85682365727.0/5000000000000.0)*_tmp106;
    const double _tmp108 = _tmp17 + _tmp80;
    const double _tmp109 = _tmp108 + _tmp3;
    const double _tmp110 = _tmp109 - 1707005575809.0/2000000000000.0;
    const double _tmp111 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp112 = (1087156307.0/1600000000.0)*_tmp0 - _tmp110 - _tmp111;
    const double _tmp113 = _tmp108 + (5580849843.0/800000000000.0)*_tmp2 - 1031403344919.0/4000000000000.0;
    const double _tmp114 = -_tmp111 - _tmp113;
    const double _tmp115 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp116 = -_tmp113;
    const double _tmp117 = _tmp91*(wrist_2_dot*wrist_2_dot);
    const double _tmp118 = _tmp86*elbow_dot;
    const double _tmp119 = 1127365727*_tmp4;
    const double _tmp120 = 1127365727*_tmp2;
    const double _tmp121 = 83427634273*_tmp16;
    const double _tmp122 = _tmp121*_tmp4;
    const double _tmp123 = _tmp121*_tmp2;
    const double _tmp124 = 83427634273*_tmp53;
    const double _tmp125 = _tmp124*_tmp9;
    const double _tmp126 = _tmp122*_tmp81 - _tmp122*_tmp84 + _tmp123*_tmp27 + _tmp123*_tmp39 + _tmp125*_tmp44 - _tmp125*_tmp85 + _tmp125*_tmp89 + _tmp125*_tmp90;
    const double _tmp127 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp128 = _tmp127*(_tmp119*_tmp81 - _tmp119*_tmp84 + _tmp120*_tmp27 + _tmp120*_tmp39 + _tmp126);
    const double _tmp129 = _tmp128*_tmp86;
    const double _tmp130 = 84555000000*_tmp9;
    const double _tmp131 = _tmp124*_tmp4;
    const double _tmp132 = _tmp131*_tmp81;
    const double _tmp133 = _tmp124*_tmp77;
    const double _tmp134 = _tmp124*_tmp94;
    const double _tmp135 = _tmp131*_tmp84;
    const double _tmp136 = _tmp16*_tmp9;
    const double _tmp137 = 83427634273*_tmp136;
    const double _tmp138 = _tmp137*_tmp85;
    const double _tmp139 = _tmp137*_tmp89;
    const double _tmp140 = _tmp137*_tmp44;
    const double _tmp141 = _tmp137*_tmp90;
    const double _tmp142 = (1.0/2500000000000.0)*wrist_2_dot;
    const double _tmp143 = _tmp142*wrist_3_dot;
    const double _tmp144 = _tmp121*_tmp85;
    const double _tmp145 = _tmp121*_tmp90;
    const double _tmp146 = _tmp121*_tmp44;
    const double _tmp147 = _tmp121*_tmp89;
    const double _tmp148 = 83427634273*_tmp10;
    const double _tmp149 = _tmp10*_tmp144 - _tmp10*_tmp145 - _tmp10*_tmp146 - _tmp10*_tmp147 + _tmp148*_tmp44 - _tmp148*_tmp85 + _tmp148*_tmp89 + _tmp148*_tmp90;
    const double _tmp150 = _tmp142*(-_tmp144 + _tmp145 + _tmp146 + _tmp147 + _tmp149 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90);
    const double _tmp151 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp152 = 38824076505*_tmp89;
    const double _tmp153 = 38824076505*_tmp44;
    const double _tmp154 = 38824076505*_tmp90;
    const double _tmp155 = 333710537092*_tmp9;
    const double _tmp156 = _tmp155*_tmp86;
    const double _tmp157 = _tmp156*_tmp4;
    const double _tmp158 = _tmp157*_tmp81;
    const double _tmp159 = _tmp156*_tmp77;
    const double _tmp160 = _tmp156*_tmp94;
    const double _tmp161 = 333710537092*_tmp86;
    const double _tmp162 = _tmp161*_tmp53;
    const double _tmp163 = _tmp162*_tmp85;
    const double _tmp164 = _tmp136*_tmp161;
    const double _tmp165 = _tmp164*_tmp4;
    const double _tmp166 = _tmp165*_tmp84;
    const double _tmp167 = -333710537092*_tmp0*_tmp15*_tmp2*_tmp52*_tmp6*_tmp86 - 333710537092*_tmp0*_tmp15*_tmp25*_tmp4*_tmp52*_tmp86 - 333710537092*_tmp0*_tmp16*_tmp2*_tmp25*_tmp86*_tmp9 - 333710537092*_tmp0*_tmp4*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp15*_tmp26*_tmp4*_tmp52*_tmp6*_tmp86 + _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 - 333710537092*_tmp16*_tmp2*_tmp26*_tmp6*_tmp86*_tmp9 - 333710537092*_tmp16*_tmp25*_tmp26*_tmp4*_tmp86*_tmp9 + _tmp160 + _tmp163 + _tmp166 - 38824076505*_tmp2*_tmp25*_tmp26;
    const double _tmp168 = -_tmp167;
    const double _tmp169 = _tmp168*wrist_1_dot;
    const double _tmp170 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp171 = (wrist_1_dot*wrist_1_dot);
    const double _tmp172 = 1542852382325*_tmp81;
    const double _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172;
    const double _tmp174 = (elbow_dot*elbow_dot);
    const double _tmp175 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp176 = _tmp16*_tmp65;
    const double _tmp177 = _tmp16*_tmp69;
    const double _tmp178 = 2*_tmp65;
    const double _tmp179 = 2*_tmp69;
    const double _tmp180 = 2*_tmp73;
    const double _tmp181 = 2*_tmp75;
    const double _tmp182 = _tmp1*_tmp53;
    const double _tmp183 = 2*_tmp182;
    const double _tmp184 = 2*_tmp136;
    const double _tmp185 = 4*_tmp78;
    const double _tmp186 = _tmp176*_tmp7;
    const double _tmp187 = -4*_tmp0*_tmp15*_tmp26*_tmp5*_tmp52*_tmp7 - _tmp0*_tmp15*_tmp26*_tmp52 - 4*_tmp0*_tmp16*_tmp2*_tmp26*_tmp4*_tmp7*_tmp9 - 4*_tmp0*_tmp16*_tmp25*_tmp26*_tmp5*_tmp6*_tmp9 - 2*_tmp0*_tmp2*_tmp26*_tmp4*_tmp9 - 2*_tmp0*_tmp25*_tmp26*_tmp6*_tmp9 - 4*_tmp1*_tmp15*_tmp2*_tmp4*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp25*_tmp5*_tmp52*_tmp6 - 4*_tmp1*_tmp16*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 - 2*_tmp1*_tmp16*_tmp5*_tmp9 - 2*_tmp1*_tmp16*_tmp7*_tmp9 - 4*_tmp1*_tmp5*_tmp7*_tmp9 - _tmp1*_tmp9 - _tmp15*_tmp2*_tmp4*_tmp52 - _tmp15*_tmp25*_tmp52*_tmp6 - 2*_tmp16*_tmp5*_tmp7*_tmp9 + _tmp16*_tmp71 - _tmp16*_tmp9 + _tmp176 + _tmp177 + _tmp178*_tmp5 + _tmp178*_tmp7 + _tmp179*_tmp5 + _tmp180*_tmp46 + _tmp180*_tmp51 + _tmp181*_tmp34 + _tmp181*_tmp51 + _tmp183*_tmp34 + _tmp183*_tmp46 + _tmp184*_tmp40 + _tmp184*_tmp45 + _tmp184*_tmp47 + _tmp185*_tmp53 + 4*_tmp186*_tmp5 - 2*_tmp2*_tmp25*_tmp4*_tmp6*_tmp9 + 4*_tmp40*_tmp71 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 - _tmp5*_tmp9 - _tmp7*_tmp9 + _tmp9;
    const double _tmp188 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp189 = _tmp86*shoulder_pan_dot;
    const double _tmp190 = 2*_tmp71;
    const double _tmp191 = _tmp10*_tmp53;
    const double _tmp192 = 2*_tmp53;
    const double _tmp193 = 2*_tmp191;
    const double _tmp194 = 8*_tmp5;
    const double _tmp195 = -4*_tmp0*_tmp10*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp10*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 4*_tmp0*_tmp15*_tmp2*_tmp26*_tmp4*_tmp52*_tmp7 - 4*_tmp0*_tmp15*_tmp25*_tmp26*_tmp5*_tmp52*_tmp6 - 8*_tmp0*_tmp16*_tmp2*_tmp25*_tmp26*_tmp4*_tmp6*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp5*_tmp9 - 4*_tmp0*_tmp16*_tmp26*_tmp7*_tmp9 - 4*_tmp0*_tmp26*_tmp5*_tmp7*_tmp9 - _tmp0*_tmp26*_tmp9 - 4*_tmp1*_tmp10*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp10*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp10*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp15*_tmp2*_tmp25*_tmp4*_tmp52*_tmp6 - 2*_tmp1*_tmp15*_tmp5*_tmp52 - 2*_tmp1*_tmp15*_tmp52*_tmp7 - 4*_tmp1*_tmp16*_tmp2*_tmp4*_tmp9 - 4*_tmp1*_tmp16*_tmp25*_tmp6*_tmp9 + _tmp1*_tmp191 - 4*_tmp1*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp1*_tmp25*_tmp5*_tmp6*_tmp9 - 2*_tmp10*_tmp15*_tmp5*_tmp52*_tmp7 - _tmp10*_tmp15*_tmp52 - 2*_tmp15*_tmp5*_tmp52*_tmp7 - 4*_tmp16*_tmp2*_tmp4*_tmp7*_tmp9 - 4*_tmp16*_tmp25*_tmp5*_tmp6*_tmp9 + _tmp176*_tmp194*_tmp34 + _tmp177*_tmp194*_tmp51 + _tmp178*_tmp34 + _tmp178*_tmp46 + _tmp179*_tmp46 + _tmp179*_tmp51 + 4*_tmp18*_tmp75 + _tmp182 + _tmp184*_tmp34 + _tmp184*_tmp46 + _tmp184*_tmp51 + _tmp185*_tmp9 + 8*_tmp186*_tmp46 + _tmp190*_tmp34 + _tmp190*_tmp51 + 4*_tmp191*_tmp38 + _tmp191*_tmp5 + _tmp191*_tmp7 + _tmp192*_tmp40 + _tmp192*_tmp45 + _tmp193*_tmp40 + _tmp193*_tmp45 + _tmp193*_tmp47 - _tmp2*_tmp4*_tmp9 - _tmp25*_tmp6*_tmp9 + 2*_tmp46*_tmp64 + _tmp73 + _tmp75;
    const double _tmp196 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp197 = 139521246075*_tmp4;
    const double _tmp198 = 279042492150*_tmp4;
    const double _tmp199 = _tmp26*_tmp29;
    const double _tmp200 = _tmp2*_tmp34;
    const double _tmp201 = _tmp51*_tmp7;
    const double _tmp202 = _tmp2*_tmp43;
    const double _tmp203 = _tmp26*_tmp7;
    const double _tmp204 = _tmp203*_tmp29;
    const double _tmp205 = _tmp27*_tmp44;
    const double _tmp206 = _tmp0*_tmp4;
    const double _tmp207 = 151170247500*_tmp206;
    const double _tmp208 = _tmp2*_tmp203;
    const double _tmp209 = _tmp39*_tmp6;
    const double _tmp210 = _tmp2*_tmp209;
    const double _tmp211 = _tmp25*_tmp89;
    const double _tmp212 = 333710537092*_tmp16;
    const double _tmp213 = _tmp212*_tmp51;
    const double _tmp214 = _tmp212*_tmp34;
    const double _tmp215 = _tmp212*_tmp46;
    const double _tmp216 = 333710537092*_tmp10;
    const double _tmp217 = 8592446550810*_tmp46;
    const double _tmp218 = 8592446550810*_tmp5;
    const double _tmp219 = _tmp18*_tmp46;
    const double _tmp220 = 17184893101620*_tmp5;
    const double _tmp221 = 667421074184*_tmp10;
    const double _tmp222 = _tmp221*_tmp43;
    const double _tmp223 = _tmp221*_tmp46;
    const double _tmp224 = _tmp1*_tmp223;
    const double _tmp225 = 667421074184*_tmp53;
    const double _tmp226 = _tmp201*_tmp221;
    const double _tmp227 = _tmp223*_tmp7;
    const double _tmp228 = _tmp221*_tmp5;
    const double _tmp229 = _tmp228*_tmp51;
    const double _tmp230 = _tmp228*_tmp34;
    const double _tmp231 = 667421074184*_tmp16;
    const double _tmp232 = _tmp231*_tmp46;
    const double _tmp233 = _tmp231*_tmp5;
    const double _tmp234 = 1334842148368*_tmp16;
    const double _tmp235 = _tmp219*_tmp234;
    const double _tmp236 = _tmp234*_tmp5;
    const double _tmp237 = _tmp236*_tmp43;
    const double _tmp238 = _tmp201*_tmp236;
    const double _tmp239 = 1334842148368*_tmp10;
    const double _tmp240 = 1334842148368*_tmp65;
    const double _tmp241 = _tmp239*_tmp5;
    const double _tmp242 = _tmp40*_tmp53;
    const double _tmp243 = 1334842148368*_tmp9;
    const double _tmp244 = _tmp45*_tmp53;
    const double _tmp245 = _tmp234*_tmp78;
    const double _tmp246 = _tmp1*_tmp217 + _tmp1*_tmp232 - _tmp10*_tmp213 - _tmp10*_tmp214 - _tmp10*_tmp215 - _tmp10*_tmp235 - _tmp10*_tmp237 - _tmp10*_tmp238 + _tmp10*_tmp245 + _tmp155*_tmp53 + _tmp16*_tmp222 + _tmp16*_tmp224 + _tmp16*_tmp226 + _tmp16*_tmp227 + _tmp16*_tmp229 + _tmp16*_tmp230 - _tmp197 - _tmp201*_tmp220 + _tmp201*_tmp231 + _tmp201*_tmp241 - _tmp213 - _tmp214 - _tmp215 + _tmp216*_tmp34 + _tmp216*_tmp46 + _tmp216*_tmp51 + _tmp217*_tmp7 + _tmp218*_tmp34 + _tmp218*_tmp51 + _tmp219*_tmp239 - 17184893101620*_tmp219 - _tmp220*_tmp43 - _tmp222 - _tmp224 - _tmp225*_tmp65 - _tmp225*_tmp69 - _tmp225*_tmp71 - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp231*_tmp43 + _tmp232*_tmp7 + _tmp233*_tmp34 + _tmp233*_tmp51 - _tmp235 - _tmp237 - _tmp238 - _tmp239*_tmp78 + _tmp240*_tmp73 + _tmp240*_tmp75 + _tmp241*_tmp43 - _tmp242*_tmp243 + 2669684296736*_tmp242*_tmp71 - _tmp243*_tmp244 + 2669684296736*_tmp244*_tmp69 + _tmp245 + 2669684296736*_tmp46*_tmp64*_tmp65 - 4296223275405*_tmp46 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76 + 17184893101620*_tmp78;
    const double _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246;
    const double _tmp248 = _tmp1*_tmp197 - _tmp18*_tmp198 + _tmp197*_tmp7 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp34 + 8592446550810*_tmp43 - 4296223275405*_tmp51;
    const double _tmp249 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp250 = 13589453837500*_tmp26;
    const double _tmp251 = _tmp1*_tmp198 - 558084984300*_tmp18*_tmp4 + _tmp198*_tmp7 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 - 15069831516180*_tmp43 + 7534915758090*_tmp51;
    const double _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp34;
    const double _tmp253 = -151170247500*_tmp2*_tmp26 - 27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp34;
    const double _tmp254 = 319751855*_tmp26;
    const double _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90;
    const double _tmp256 = (1.0/200000000.0)*g;
    const double _tmp257 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp258 = (1.0/20000000000000.0)*_tmp257;
    const double _tmp259 = -3556947*_tmp2*_tmp26 + 3556947*_tmp206 + _tmp254;
    const double _tmp260 = -_tmp259;
    const double _tmp261 = -1700*_tmp2*_tmp26 + 1700*_tmp206 + 1569*_tmp4;
    const double _tmp262 = -_tmp261;
    const double _tmp263 = elbow_dot*shoulder_lift_dot;
    const double _tmp264 = elbow_dot*wrist_1_dot;
    const double _tmp265 = (3556947.0/400000000000.0)*_tmp262;
    const double _tmp266 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp267 = _tmp132*_tmp9 + _tmp133*_tmp9 + _tmp134*_tmp9 - _tmp135*_tmp9 + _tmp149 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90;
    const double _tmp268 = _tmp142*shoulder_pan_dot;
    const double _tmp269 = 84555000000*_tmp2;
    const double _tmp270 = 84555000000*_tmp4;
    const double _tmp271 = _tmp126 - _tmp269*_tmp27 - _tmp269*_tmp39 - _tmp270*_tmp81 + _tmp270*_tmp84;
    const double _tmp272 = (1.0/2500000000000.0)*_tmp196;
    const double _tmp273 = _tmp16 - 1;
    const double _tmp274 = -_tmp188*_tmp273;
    const double _tmp275 = _tmp10 - 1;
    const double _tmp276 = _tmp53*wrist_3_dot;
    const double _tmp277 = -83427634273.0/2500000000000.0*_tmp275*_tmp276;
    const double _tmp278 = _tmp274*_tmp87;
    const double _tmp279 = _tmp117*_tmp9 + _tmp118*_tmp274*_tmp9 + _tmp143*_tmp86*(_tmp121 - 84555000000) + _tmp267*_tmp268 + _tmp271*_tmp272*_tmp86 + _tmp277*elbow_dot + _tmp277*shoulder_lift_dot + _tmp277*wrist_1_dot + _tmp278*shoulder_lift_dot + _tmp278*wrist_1_dot;
    const double _tmp280 = (5580849843.0/800000000000.0)*_tmp4;
    const double _tmp281 = _tmp121 + 1127365727;
    const double _tmp282 = _tmp127*_tmp281;
    const double _tmp283 = _tmp282*_tmp86;
    const double _tmp284 = (83427634273.0/2500000000000.0)*_tmp273*_tmp87;
    const double _tmp285 = _tmp273*_tmp88;
    const double _tmp286 = 1127365727*_tmp9;
    const double _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp44 - _tmp286*_tmp85 + _tmp286*_tmp89 + _tmp286*_tmp90;
    const double _tmp288 = -1.0/2500000000000.0*_tmp267;
    const double _tmp289 = _tmp288*shoulder_pan_dot;
    const double _tmp290 = (83427634273.0/5000000000000.0)*_tmp257;
    const double _tmp291 = _tmp142*_tmp281;
    const double _tmp292 = _tmp291*_tmp86;
    const double _tmp293 = _tmp275*_tmp54;
    const double _tmp294 = _tmp275*_tmp91;
    const double _tmp295 = -1.0/2500000000000.0*_tmp271;
    /* Outputs */
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = (1087156307.0/800000000.0)*_tmp0*_tmp7 + _tmp1*_tmp17 + _tmp1*_tmp3 + _tmp1*_tmp37 - _tmp1*_tmp8 - 753491575809.0/2000000000000.0*_tmp1 - _tmp10*_tmp20 - _tmp10*_tmp22 - _tmp10*_tmp23 + _tmp10*_tmp56 + _tmp10*_tmp57 + _tmp10*_tmp58 - _tmp10*_tmp60 - _tmp10*_tmp61 - _tmp10*_tmp62 + _tmp12*_tmp16 - _tmp12 + _tmp13*_tmp16 - _tmp13 + _tmp14*_tmp16 - _tmp14 + _tmp16*_tmp41 + _tmp16*_tmp42 + _tmp17*_tmp5 + _tmp17*_tmp7 - _tmp18*_tmp24 + _tmp18*_tmp36 + (753491575809.0/1000000000000.0)*_tmp18 + (60468099.0/4000000000.0)*_tmp2*_tmp28 - _tmp20 - _tmp22 - _tmp23 + _tmp24*_tmp40 - 1087156307.0/800000000.0*_tmp28 + _tmp3*_tmp7 - _tmp3 - _tmp30*_tmp7 - _tmp32*_tmp7 - 5580849843.0/200000000000.0*_tmp33*_tmp7 + (5580849843.0/400000000000.0)*_tmp33 + _tmp34*_tmp35 - 83427634273.0/625000000000.0*_tmp34*_tmp65*_tmp75 - _tmp36*_tmp40 - _tmp36*_tmp45 - _tmp36*_tmp47 + _tmp37*_tmp7 + (859244655081.0/1000000000000.0)*_tmp38 - 5580849843.0/200000000000.0*_tmp4*_tmp43 - 753491575809.0/1000000000000.0*_tmp40 - _tmp42 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 - _tmp46*_tmp54*_tmp9 - 83427634273.0/625000000000.0*_tmp46*_tmp74 + (859244655081.0/2000000000000.0)*_tmp47 + _tmp48*_tmp63 - 859244655081.0/1000000000000.0*_tmp48 + _tmp49*_tmp63 - 859244655081.0/1000000000000.0*_tmp49 + (859244655081.0/4000000000000.0)*_tmp5 + _tmp50*_tmp63 - 859244655081.0/1000000000000.0*_tmp50 - _tmp51*_tmp54*_tmp9 - 83427634273.0/625000000000.0*_tmp51*_tmp76 + (83427634273.0/625000000000.0)*_tmp53*_tmp78*_tmp9 - _tmp54*_tmp55 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp64*_tmp66 + _tmp64*_tmp72 + _tmp66*_tmp67 + _tmp67*_tmp70 + _tmp68*_tmp70 + _tmp68*_tmp72 - _tmp7*_tmp8 + (2756547501011.0/2000000000000.0)*_tmp7 + _tmp80 + 20623041469853.0/20000000000000.0;
    _blk_Mr[1] = _tmp98;
    _blk_Mr[2] = _tmp97;
    _blk_Mr[3] = _tmp96;
    _blk_Mr[4] = _tmp104;
    _blk_Mr[5] = _tmp107;
    _blk_Mr[6] = _tmp98;
    _blk_Mr[7] = (1087156307.0/800000000.0)*_tmp0 - _tmp109 - _tmp30 - _tmp32 + 5247259452629.0/2000000000000.0;
    _blk_Mr[8] = _tmp112;
    _blk_Mr[9] = _tmp114;
    _blk_Mr[10] = _tmp92;
    _blk_Mr[11] = _tmp115;
    _blk_Mr[12] = _tmp97;
    _blk_Mr[13] = _tmp112;
    _blk_Mr[14] = -_tmp110;
    _blk_Mr[15] = _tmp116;
    _blk_Mr[16] = _tmp92;
    _blk_Mr[17] = _tmp115;
    _blk_Mr[18] = _tmp96;
    _blk_Mr[19] = _tmp114;
    _blk_Mr[20] = _tmp116;
    _blk_Mr[21] = -_tmp11 - _tmp17 + _tmp79 + 1031403344919.0/4000000000000.0;
    _blk_Mr[22] = _tmp92;
    _blk_Mr[23] = _tmp115;
    _blk_Mr[24] = _tmp104;
    _blk_Mr[25] = _tmp92;
    _blk_Mr[26] = _tmp92;
    _blk_Mr[27] = _tmp92;
    _blk_Mr[28] = _tmp17 + 1182782365727.0/5000000000000.0;
    _blk_Mr[30] = _tmp107;
    _blk_Mr[31] = _tmp115;
    _blk_Mr[32] = _tmp115;
    _blk_Mr[33] = _tmp115;
    _blk_Mr[35] = 85682365727.0/5000000000000.0;
    double _blk_Vr[6] = {0.0};
    _blk_Vr[0] = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*shoulder_lift_dot + _tmp129*wrist_1_dot + _tmp143*(-_tmp130*_tmp44 - _tmp130*_tmp89 - _tmp130*_tmp90 - _tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9) + _tmp150*elbow_dot + _tmp150*shoulder_lift_dot + _tmp150*wrist_1_dot + _tmp151*_tmp169 + _tmp151*_tmp173*shoulder_lift_dot + _tmp151*_tmp252*shoulder_pan_dot + (1.0/20000000000000.0)*_tmp168*_tmp171 + _tmp169*_tmp170 + _tmp170*_tmp253*shoulder_pan_dot + (1.0/20000000000000.0)*_tmp173*_tmp174 + (1.0/20000000000000.0)*_tmp175*(-_tmp152 - _tmp153 - _tmp154 + _tmp157*_tmp84 - _tmp158 - _tmp159 - _tmp160 + _tmp162*_tmp44 + _tmp162*_tmp89 + _tmp162*_tmp90 - _tmp163 + _tmp164*_tmp77 + _tmp164*_tmp94 + _tmp165*_tmp81 - _tmp166 - _tmp172 + 8169984177500*_tmp6 + 1542852382325*_tmp84 + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273.0/2500000000000.0*_tmp195*_tmp196 + (1.0/10000000000000.0)*_tmp248*_tmp249;
    _blk_Vr[1] = (3556947.0/800000000000.0)*_tmp171*_tmp262 + (17.0/8000000000.0)*_tmp174*_tmp260 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) + (17.0/4000000000.0)*_tmp260*_tmp263 + _tmp264*_tmp265 + _tmp265*_tmp266 + _tmp279;
    _blk_Vr[2] = -_tmp171*_tmp280 + (17.0/8000000000.0)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 - _tmp264*_tmp35 - _tmp266*_tmp35 + _tmp279;
    _blk_Vr[3] = (3556947.0/200000000.0)*_tmp105*g + _tmp174*_tmp280 + (3556947.0/800000000000.0)*_tmp175*_tmp261 - _tmp248*_tmp258 + _tmp263*_tmp35 + _tmp279;
    _blk_Vr[4] = _tmp118*_tmp282 + _tmp171*_tmp285 + _tmp174*_tmp285 + _tmp175*_tmp285 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp263*_tmp284 + _tmp264*_tmp284 + _tmp266*_tmp284 + _tmp272*_tmp287 + _tmp283*shoulder_lift_dot + _tmp283*wrist_1_dot + _tmp289*elbow_dot + _tmp289*shoulder_lift_dot;
    _blk_Vr[5] = _tmp117 - _tmp118*_tmp291 + _tmp118*_tmp295*shoulder_pan_dot + _tmp171*_tmp294 + _tmp174*_tmp294 + _tmp175*_tmp294 + _tmp189*_tmp295*shoulder_lift_dot + _tmp195*_tmp290 + _tmp249*_tmp295*_tmp86 + _tmp263*_tmp293 + _tmp264*_tmp293 + _tmp266*_tmp293 - _tmp268*_tmp287 - _tmp292*shoulder_lift_dot - _tmp292*wrist_1_dot;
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
    /* Total ops: 1550 */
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
    1, {6, 1}, 6, 1550,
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
