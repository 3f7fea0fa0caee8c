// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ur5.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:28c007d147ae4caf9d128be7165a1de508e4c4c60377971b66fd5be2e2b40236
// content:  sha256:48fff9bfd5c57f2c86dcc20274355fe149f5e71d2c69186eec2d2e291653dd80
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
    /* Intermediate terms (108) */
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
    const double _tmp102 = _tmp11 - _tmp70;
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
    const double _tmp103 = _tmp82 - 7764815301.0/4000000000000.0;
    const double _tmp104 = -_tmp74 + _tmp83;
    const double _tmp105 = _tmp44 + _tmp80 + _tmp81;
    const double _tmp106 = _tmp105 - _tmp76;
    const double _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp88 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp89 = _tmp17*_tmp2;
    const double _tmp90 = (83427634273.0/5000000000000.0)*_tmp51;
    const double _tmp107 = _tmp88 + _tmp89;
    const double _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727.0/5000000000000.0)*_tmp73 - 1182782365727.0/5000000000000.0*_tmp75;
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26);
    const double _tmp93 = _tmp102 + _tmp17;
    const double _tmp94 = _tmp3 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp100 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp108 = _tmp24 - 753491575809.0/1000000000000.0;
    const double _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809.0/2000000000000.0) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099.0/4000000000.0)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307.0/800000000.0*_tmp28 - _tmp3 + (5580849843.0/400000000000.0)*_tmp33 + (5580849843.0/400000000000.0)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081.0/1000000000000.0)*_tmp38 - _tmp42 - 5580849843.0/200000000000.0*_tmp43 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 + (859244655081.0/2000000000000.0)*_tmp46 - 859244655081.0/1000000000000.0*_tmp47 - 859244655081.0/1000000000000.0*_tmp48 - 859244655081.0/1000000000000.0*_tmp49 + _tmp5*(_tmp17 + 859244655081.0/4000000000000.0) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307.0/800000000.0)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843.0/200000000000.0*_tmp33 - _tmp53*_tmp69 + 2756547501011.0/2000000000000.0) + 20623041469853.0/20000000000000.0;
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
    _blk_out[15] = -_tmp98;
    _blk_out[16] = _tmp82;
    _blk_out[17] = _tmp100;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = -_tmp98;
    _blk_out[21] = -_tmp102 - _tmp17 + 1031403344919.0/4000000000000.0;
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
    /* Total ops: 324 */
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
    2, {6, 6}, 36, 324,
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
    /* Intermediate terms (259) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp226 = _tmp2*_tmp3;
    const double _tmp5 = _tmp1*_tmp226;
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp227 = _tmp3*_tmp7;
    const double _tmp9 = _tmp227*_tmp6;
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp11 = _tmp2*_tmp7;
    const double _tmp12 = _tmp10*_tmp11;
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp228 = _tmp13*_tmp14;
    const double _tmp16 = (83427634273.0/5000000000000.0)*(wrist_2_dot*wrist_2_dot);
    const double _tmp17 = _tmp16*_tmp228;
    const double _tmp18 = _tmp0*elbow_dot;
    const double _tmp19 = 1127365727*_tmp3;
    const double _tmp229 = _tmp10*_tmp7;
    const double _tmp20 = _tmp229*_tmp6;
    const double _tmp230 = _tmp1*_tmp10;
    const double _tmp22 = _tmp2*_tmp230;
    const double _tmp23 = _tmp1*_tmp6;
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp25 = 83427634273*_tmp24;
    const double _tmp26 = _tmp25*_tmp3;
    const double _tmp27 = _tmp10*_tmp23;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = _tmp228*_tmp28;
    const double _tmp30 = 83427634273*_tmp29;
    const double _tmp231 = _tmp20 + _tmp22;
    const double _tmp232 = _tmp11 - _tmp23;
    const double _tmp234 = _tmp12 + _tmp5 + _tmp9;
    const double _tmp235 = _tmp234 - _tmp27;
    const double _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30;
    const double _tmp32 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31);
    const double _tmp34 = _tmp0*_tmp33;
    const double _tmp236 = 84555000000*_tmp28;
    const double _tmp36 = 83427634273*_tmp228;
    const double _tmp37 = _tmp3*_tmp36;
    const double _tmp38 = _tmp23*_tmp37;
    const double _tmp39 = _tmp22*_tmp36;
    const double _tmp40 = _tmp20*_tmp36;
    const double _tmp41 = _tmp11*_tmp37;
    const double _tmp237 = _tmp24*_tmp28;
    const double _tmp43 = 83427634273*_tmp237;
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
    const double _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53;
    const double _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54;
    const double _tmp57 = _tmp48*(549677365727*_tmp12 + _tmp238 - 549677365727*_tmp27 + 549677365727*_tmp5 + _tmp56 + 549677365727*_tmp9);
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
    const double _tmp69 = _tmp228*_tmp68;
    const double _tmp70 = _tmp27*_tmp69;
    const double _tmp71 = _tmp11*_tmp3;
    const double _tmp72 = _tmp237*_tmp68;
    const double _tmp73 = _tmp71*_tmp72;
    const double _tmp239 = 333710537092*_tmp3;
    const double _tmp240 = 333710537092*_tmp10;
    const double _tmp241 = _tmp230*_tmp6;
    const double _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73;
    const double _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092*_tmp229))) - 38824076505*_tmp241 + _tmp242;
    const double _tmp76 = -_tmp74*wrist_1_dot;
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
    const double _tmp243 = _tmp1*_tmp7;
    const double _tmp95 = _tmp228*_tmp85;
    const double _tmp96 = 2*_tmp95;
    const double _tmp97 = _tmp228*_tmp86;
    const double _tmp98 = 2*_tmp97;
    const double _tmp244 = _tmp2*_tmp6;
    const double _tmp100 = _tmp228*_tmp84;
    const double _tmp101 = 2*_tmp100;
    const double _tmp245 = _tmp10*_tmp3;
    const double _tmp103 = _tmp11*_tmp23;
    const double _tmp104 = 4*_tmp103;
    const double _tmp105 = 2*_tmp237;
    const double _tmp106 = 4*_tmp245;
    const double _tmp107 = _tmp105*_tmp243;
    const double _tmp108 = _tmp105*_tmp244;
    const double _tmp109 = _tmp228*_tmp245;
    const double _tmp110 = _tmp85*_tmp88;
    const double _tmp246 = 4*_tmp86;
    const double _tmp247 = _tmp92 + _tmp93;
    const double _tmp248 = _tmp107 + _tmp108;
    const double _tmp249 = _tmp246*_tmp85 + 1;
    const double _tmp250 = _tmp84*_tmp85;
    const double _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1) + _tmp245*(4*_tmp250 + 1);
    const double _tmp252 = _tmp10*_tmp226*_tmp6;
    const double _tmp253 = 2*_tmp85;
    const double _tmp254 = 4*_tmp85;
    const double _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4*_tmp252 + _tmp253 + 2*_tmp86);
    const double _tmp256 = _tmp255 + 1;
    const double _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2*_tmp244 + 2*_tmp245) - _tmp249*_tmp84 - 2*_tmp252 - _tmp85 - _tmp86 + 1) + _tmp85*_tmp92 + _tmp88 + _tmp90;
    const double _tmp113 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp114 = _tmp0*shoulder_pan_dot;
    const double _tmp115 = 2*_tmp91;
    const double _tmp116 = _tmp228*_tmp54;
    const double _tmp117 = _tmp116*_tmp86;
    const double _tmp118 = _tmp228*_tmp243;
    const double _tmp119 = 2*_tmp245;
    const double _tmp120 = _tmp228*_tmp244;
    const double _tmp121 = 2*_tmp116;
    const double _tmp122 = _tmp121*_tmp245;
    const double _tmp123 = 8*_tmp86;
    const double _tmp257 = _tmp84 + _tmp85;
    const double _tmp258 = 4*_tmp84;
    const double _tmp259 = _tmp115 + _tmp122;
    const double _tmp260 = _tmp95 + _tmp97;
    const double _tmp125 = _tmp100*(_tmp246*_tmp85 + 1) + _tmp103*(_tmp121 + 2*_tmp228) + _tmp116*_tmp257 + _tmp117*(4*_tmp250 + 1) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251);
    const double _tmp126 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp127 = 139521246075*_tmp3;
    const double _tmp128 = 279042492150*_tmp3;
    const double _tmp129 = _tmp128*_tmp84;
    const double _tmp130 = 139521246075*_tmp10;
    const double _tmp131 = _tmp244*_tmp84;
    const double _tmp132 = _tmp243*_tmp85;
    const double _tmp133 = 279042492150*_tmp10;
    const double _tmp134 = 151170247500*_tmp227;
    const double _tmp135 = _tmp1*_tmp85;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp137 = _tmp12*_tmp6;
    const double _tmp138 = _tmp226*_tmp23;
    const double _tmp139 = 333710537092*_tmp24;
    const double _tmp140 = _tmp139*_tmp243;
    const double _tmp141 = _tmp139*_tmp244;
    const double _tmp142 = _tmp139*_tmp245;
    const double _tmp143 = 333710537092*_tmp54;
    const double _tmp144 = 8592446550810*_tmp245;
    const double _tmp145 = 8592446550810*_tmp86;
    const double _tmp146 = _tmp245*_tmp250;
    const double _tmp147 = 17184893101620*_tmp86;
    const double _tmp148 = 667421074184*_tmp54;
    const double _tmp149 = _tmp131*_tmp148;
    const double _tmp150 = _tmp148*_tmp245;
    const double _tmp151 = _tmp150*_tmp84;
    const double _tmp152 = 667421074184*_tmp228;
    const double _tmp153 = _tmp132*_tmp148;
    const double _tmp154 = _tmp150*_tmp85;
    const double _tmp155 = _tmp148*_tmp86;
    const double _tmp156 = _tmp155*_tmp243;
    const double _tmp157 = _tmp155*_tmp244;
    const double _tmp158 = 667421074184*_tmp24;
    const double _tmp159 = _tmp158*_tmp245;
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
    const double _tmp170 = _tmp103*_tmp245;
    const double _tmp171 = 1334842148368*_tmp109;
    const double _tmp172 = _tmp161*_tmp170;
    const double _tmp261 = _tmp166 - 17184893101620;
    const double _tmp262 = -_tmp147 + _tmp158 + _tmp168;
    const double _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28;
    const double _tmp173 = _tmp103*(2669684296736*_tmp228*_tmp91 - 1334842148368*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405) + 333710537092*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368*_tmp89*_tmp97;
    const double _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173;
    const double _tmp264 = _tmp133 + 8592446550810;
    const double _tmp265 = _tmp243 + _tmp244;
    const double _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405*_tmp243 - 4296223275405*_tmp244;
    const double _tmp176 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp177 = 13589453837500*_tmp1;
    const double _tmp178 = _tmp11*_tmp6;
    const double _tmp179 = 558084984300*_tmp3;
    const double _tmp180 = 558084984300*_tmp10;
    const double _tmp266 = _tmp180 - 15069831516180;
    const double _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090*_tmp243;
    const double _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp244;
    const double _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 302340495000*_tmp227*_tmp85 - 151170247500*_tmp230 - 27565475010110*_tmp244;
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp185 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp186 = _tmp1*(319751855 - 3556947*_tmp10) + 3556947*_tmp227;
    const double _tmp188 = 1700*_tmp227 - 1700*_tmp230 + 1569*_tmp3;
    const double _tmp190 = elbow_dot*shoulder_lift_dot;
    const double _tmp191 = elbow_dot*wrist_1_dot;
    const double _tmp192 = -3556947.0/400000000000.0*_tmp188;
    const double _tmp193 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp267 = _tmp231 + _tmp83;
    const double _tmp194 = -633105000000*_tmp12 + 633105000000*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9;
    const double _tmp195 = _tmp48*shoulder_pan_dot;
    const double _tmp196 = 84555000000*_tmp3;
    const double _tmp197 = _tmp196*_tmp232 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31;
    const double _tmp198 = (1.0/2500000000000.0)*_tmp126;
    const double _tmp199 = _tmp24 - 1;
    const double _tmp200 = -_tmp113*_tmp199;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp202 = _tmp228*wrist_3_dot;
    const double _tmp203 = -83427634273.0/2500000000000.0*_tmp201*_tmp202;
    const double _tmp204 = _tmp200*_tmp62;
    const double _tmp268 = shoulder_lift_dot + wrist_1_dot;
    const double _tmp269 = _tmp268 + elbow_dot;
    const double _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268;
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
    const double _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47;
    const double _tmp216 = _tmp215*_tmp235 + _tmp270;
    const double _tmp217 = -1.0/2500000000000.0*_tmp194;
    const double _tmp218 = _tmp217*shoulder_pan_dot;
    const double _tmp219 = (83427634273.0/5000000000000.0)*_tmp184;
    const double _tmp220 = _tmp208*_tmp48;
    const double _tmp221 = _tmp0*_tmp220;
    const double _tmp222 = _tmp201*_tmp228;
    const double _tmp223 = (83427634273.0/2500000000000.0)*_tmp222;
    const double _tmp224 = (83427634273.0/5000000000000.0)*_tmp222;
    const double _tmp225 = -1.0/2500000000000.0*_tmp197;
    const double _tmp271 = _tmp191 + _tmp193;
    const double _tmp272 = _tmp78 + _tmp82;
    const double _tmp273 = _tmp190 + _tmp271;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273.0/2500000000000.0*_tmp125*_tmp126 + (1.0/10000000000000.0)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1.0/20000000000000.0*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(_tmp11*(_tmp64 + 1542852382325) + 8169984177500*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505*_tmp27 - _tmp79);
    _blk_out[1] = -_tmp183*_tmp185 - _tmp186*((17.0/4000000000.0)*_tmp190 + (17.0/8000000000.0)*_tmp81) - 3556947.0/800000000000.0*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205;
    _blk_out[2] = -_tmp182*_tmp185 + (17.0/8000000000.0)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271;
    _blk_out[3] = -_tmp175*_tmp185 + (3556947.0/800000000000.0)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81;
    _blk_out[4] = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot);
    _blk_out[5] = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot);
    /* Total ops: 765 */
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
    1, {6, 1}, 6, 765,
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
    /* Intermediate terms (108) */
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
    const double _tmp102 = _tmp11 - _tmp70;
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
    const double _tmp103 = _tmp82 - 7764815301.0/4000000000000.0;
    const double _tmp104 = -_tmp74 + _tmp83;
    const double _tmp105 = _tmp44 + _tmp80 + _tmp81;
    const double _tmp106 = _tmp105 - _tmp76;
    const double _tmp85 = _tmp103*_tmp73 - _tmp103*_tmp75 + _tmp104*_tmp27 + _tmp104*_tmp39 + _tmp106*_tmp79 - _tmp106*_tmp84;
    const double _tmp86 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp85;
    const double _tmp87 = (3267993671.0/8000000000.0)*_tmp25 + _tmp86;
    const double _tmp88 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp89 = _tmp17*_tmp2;
    const double _tmp90 = (83427634273.0/5000000000000.0)*_tmp51;
    const double _tmp107 = _tmp88 + _tmp89;
    const double _tmp91 = _tmp106*_tmp90 + _tmp107*_tmp27 + _tmp107*_tmp39 + _tmp17*(_tmp73 - _tmp75) + (1182782365727.0/5000000000000.0)*_tmp73 - 1182782365727.0/5000000000000.0*_tmp75;
    const double _tmp92 = (85682365727.0/5000000000000.0)*_tmp77*(-_tmp105 + _tmp2*_tmp25*_tmp26);
    const double _tmp93 = _tmp102 + _tmp17;
    const double _tmp94 = _tmp3 + _tmp93;
    const double _tmp95 = _tmp94 - 1707005575809.0/2000000000000.0;
    const double _tmp96 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp97 = (1087156307.0/1600000000.0)*_tmp0 - _tmp95 - _tmp96;
    const double _tmp98 = (5580849843.0/800000000000.0)*_tmp2 + _tmp93 - 1031403344919.0/4000000000000.0;
    const double _tmp99 = -_tmp96 - _tmp98;
    const double _tmp100 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp108 = _tmp24 - 753491575809.0/1000000000000.0;
    const double _tmp109 = _tmp17 + _tmp3 + _tmp37 - _tmp8;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = _tmp1*(_tmp109 - _tmp54*_tmp69 - 753491575809.0/2000000000000.0) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) + _tmp102 + _tmp108*_tmp40 - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) + _tmp18*(-_tmp108 + _tmp36 - _tmp55*_tmp68) + _tmp2*(_tmp27*_tmp44*_tmp68 + (60468099.0/4000000000.0)*_tmp28) - _tmp20 - _tmp22 - _tmp23 - 1087156307.0/800000000.0*_tmp28 - _tmp3 + (5580849843.0/400000000000.0)*_tmp33 + (5580849843.0/400000000000.0)*_tmp35 - _tmp36*(_tmp40 + _tmp45 + _tmp46) + (859244655081.0/1000000000000.0)*_tmp38 - _tmp42 - 5580849843.0/200000000000.0*_tmp43 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 + (859244655081.0/2000000000000.0)*_tmp46 - 859244655081.0/1000000000000.0*_tmp47 - 859244655081.0/1000000000000.0*_tmp48 - 859244655081.0/1000000000000.0*_tmp49 + _tmp5*(_tmp17 + 859244655081.0/4000000000000.0) - _tmp52*(_tmp53 + _tmp54 + _tmp55) + _tmp53*(_tmp66 + _tmp67) + _tmp54*(_tmp65 + _tmp67) + _tmp55*(_tmp65 + _tmp66) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp47 + _tmp48 + _tmp49) + _tmp7*((1087156307.0/800000000.0)*_tmp0 + _tmp109 - _tmp30 - _tmp32 - 5580849843.0/200000000000.0*_tmp33 - _tmp53*_tmp69 + 2756547501011.0/2000000000000.0) + 20623041469853.0/20000000000000.0;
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
    _blk_out[15] = -_tmp98;
    _blk_out[16] = _tmp82;
    _blk_out[17] = _tmp100;
    _blk_out[18] = _tmp85;
    _blk_out[19] = _tmp99;
    _blk_out[20] = -_tmp98;
    _blk_out[21] = -_tmp102 - _tmp17 + 1031403344919.0/4000000000000.0;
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
    /* Total ops: 324 */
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
    2, {6, 6}, 36, 324,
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
    /* Intermediate terms (259) */
    const double _tmp0 = nhgen_sin(wrist_2);
    const double _tmp1 = nhgen_sin(elbow);
    const double _tmp2 = nhgen_cos(shoulder_lift);
    const double _tmp3 = nhgen_cos(wrist_1);
    const double _tmp226 = _tmp2*_tmp3;
    const double _tmp5 = _tmp1*_tmp226;
    const double _tmp6 = nhgen_sin(shoulder_lift);
    const double _tmp7 = nhgen_cos(elbow);
    const double _tmp227 = _tmp3*_tmp7;
    const double _tmp9 = _tmp227*_tmp6;
    const double _tmp10 = nhgen_sin(wrist_1);
    const double _tmp11 = _tmp2*_tmp7;
    const double _tmp12 = _tmp10*_tmp11;
    const double _tmp13 = nhgen_cos(wrist_3);
    const double _tmp14 = nhgen_sin(wrist_3);
    const double _tmp228 = _tmp13*_tmp14;
    const double _tmp16 = (83427634273.0/5000000000000.0)*(wrist_2_dot*wrist_2_dot);
    const double _tmp17 = _tmp16*_tmp228;
    const double _tmp18 = _tmp0*elbow_dot;
    const double _tmp19 = 1127365727*_tmp3;
    const double _tmp229 = _tmp10*_tmp7;
    const double _tmp20 = _tmp229*_tmp6;
    const double _tmp230 = _tmp1*_tmp10;
    const double _tmp22 = _tmp2*_tmp230;
    const double _tmp23 = _tmp1*_tmp6;
    const double _tmp24 = (_tmp13*_tmp13);
    const double _tmp25 = 83427634273*_tmp24;
    const double _tmp26 = _tmp25*_tmp3;
    const double _tmp27 = _tmp10*_tmp23;
    const double _tmp28 = nhgen_cos(wrist_2);
    const double _tmp29 = _tmp228*_tmp28;
    const double _tmp30 = 83427634273*_tmp29;
    const double _tmp231 = _tmp20 + _tmp22;
    const double _tmp232 = _tmp11 - _tmp23;
    const double _tmp234 = _tmp12 + _tmp5 + _tmp9;
    const double _tmp235 = _tmp234 - _tmp27;
    const double _tmp31 = _tmp231*_tmp25 - _tmp232*_tmp26 + _tmp235*_tmp30;
    const double _tmp32 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp33 = _tmp32*(-_tmp19*_tmp232 + 1127365727*_tmp20 + 1127365727*_tmp22 + _tmp31);
    const double _tmp34 = _tmp0*_tmp33;
    const double _tmp236 = 84555000000*_tmp28;
    const double _tmp36 = 83427634273*_tmp228;
    const double _tmp37 = _tmp3*_tmp36;
    const double _tmp38 = _tmp23*_tmp37;
    const double _tmp39 = _tmp22*_tmp36;
    const double _tmp40 = _tmp20*_tmp36;
    const double _tmp41 = _tmp11*_tmp37;
    const double _tmp237 = _tmp24*_tmp28;
    const double _tmp43 = 83427634273*_tmp237;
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
    const double _tmp238 = -_tmp50 + _tmp51 + _tmp52 + _tmp53;
    const double _tmp56 = _tmp235*_tmp55 - _tmp238*_tmp54;
    const double _tmp57 = _tmp48*(549677365727*_tmp12 + _tmp238 - 549677365727*_tmp27 + 549677365727*_tmp5 + _tmp56 + 549677365727*_tmp9);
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
    const double _tmp69 = _tmp228*_tmp68;
    const double _tmp70 = _tmp27*_tmp69;
    const double _tmp71 = _tmp11*_tmp3;
    const double _tmp72 = _tmp237*_tmp68;
    const double _tmp73 = _tmp71*_tmp72;
    const double _tmp239 = 333710537092*_tmp3;
    const double _tmp240 = 333710537092*_tmp10;
    const double _tmp241 = _tmp230*_tmp6;
    const double _tmp242 = _tmp59 + _tmp60 + _tmp61 + _tmp65 + _tmp66 + _tmp67 + _tmp70 + _tmp73;
    const double _tmp74 = -_tmp0*(_tmp2*(_tmp1*(_tmp228*_tmp239 + _tmp237*_tmp240) + _tmp7*(_tmp228*_tmp240 + _tmp239*_tmp28)) + _tmp6*(333710537092*_tmp227*_tmp228 + _tmp237*(_tmp1*_tmp239 + 333710537092*_tmp229))) - 38824076505*_tmp241 + _tmp242;
    const double _tmp76 = -_tmp74*wrist_1_dot;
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
    const double _tmp243 = _tmp1*_tmp7;
    const double _tmp95 = _tmp228*_tmp85;
    const double _tmp96 = 2*_tmp95;
    const double _tmp97 = _tmp228*_tmp86;
    const double _tmp98 = 2*_tmp97;
    const double _tmp244 = _tmp2*_tmp6;
    const double _tmp100 = _tmp228*_tmp84;
    const double _tmp101 = 2*_tmp100;
    const double _tmp245 = _tmp10*_tmp3;
    const double _tmp103 = _tmp11*_tmp23;
    const double _tmp104 = 4*_tmp103;
    const double _tmp105 = 2*_tmp237;
    const double _tmp106 = 4*_tmp245;
    const double _tmp107 = _tmp105*_tmp243;
    const double _tmp108 = _tmp105*_tmp244;
    const double _tmp109 = _tmp228*_tmp245;
    const double _tmp110 = _tmp85*_tmp88;
    const double _tmp246 = 4*_tmp86;
    const double _tmp247 = _tmp92 + _tmp93;
    const double _tmp248 = _tmp107 + _tmp108;
    const double _tmp249 = _tmp246*_tmp85 + 1;
    const double _tmp250 = _tmp84*_tmp85;
    const double _tmp251 = _tmp243*_tmp249 + _tmp244*(_tmp246*_tmp84 + 1) + _tmp245*(4*_tmp250 + 1);
    const double _tmp252 = _tmp10*_tmp226*_tmp6;
    const double _tmp253 = 2*_tmp85;
    const double _tmp254 = 4*_tmp85;
    const double _tmp255 = _tmp243*(_tmp244*_tmp246 + _tmp245*_tmp254) + _tmp253*_tmp86 + _tmp84*(4*_tmp252 + _tmp253 + 2*_tmp86);
    const double _tmp256 = _tmp255 + 1;
    const double _tmp112 = _tmp103*_tmp105 + _tmp104*(_tmp109 + _tmp91) + _tmp110*_tmp246 - _tmp228*_tmp251 + _tmp24*_tmp91 + _tmp243*(_tmp106*_tmp89 + _tmp96 + _tmp98) + _tmp244*(_tmp101 + _tmp106*_tmp87 + _tmp98) + _tmp245*(_tmp101 + _tmp248 + _tmp96) + _tmp247*_tmp86 + _tmp28*(-_tmp24*_tmp256 - _tmp243*(2*_tmp244 + 2*_tmp245) - _tmp249*_tmp84 - 2*_tmp252 - _tmp85 - _tmp86 + 1) + _tmp85*_tmp92 + _tmp88 + _tmp90;
    const double _tmp113 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp114 = _tmp0*shoulder_pan_dot;
    const double _tmp115 = 2*_tmp91;
    const double _tmp116 = _tmp228*_tmp54;
    const double _tmp117 = _tmp116*_tmp86;
    const double _tmp118 = _tmp228*_tmp243;
    const double _tmp119 = 2*_tmp245;
    const double _tmp120 = _tmp228*_tmp244;
    const double _tmp121 = 2*_tmp116;
    const double _tmp122 = _tmp121*_tmp245;
    const double _tmp123 = 8*_tmp86;
    const double _tmp257 = _tmp84 + _tmp85;
    const double _tmp258 = 4*_tmp84;
    const double _tmp259 = _tmp115 + _tmp122;
    const double _tmp260 = _tmp95 + _tmp97;
    const double _tmp125 = _tmp100*(_tmp246*_tmp85 + 1) + _tmp103*(_tmp121 + 2*_tmp228) + _tmp116*_tmp257 + _tmp117*(4*_tmp250 + 1) + _tmp119*(_tmp118 + _tmp120) - _tmp228*(_tmp255 + _tmp256*_tmp54) + _tmp243*(_tmp123*_tmp90 + _tmp259 + _tmp93) + _tmp244*(_tmp123*_tmp88 + _tmp259 + _tmp92) + _tmp245*(_tmp105 + 8*_tmp110 + _tmp247) + _tmp248 + _tmp260 + _tmp28*(_tmp104*_tmp245 - _tmp24*(_tmp243*(_tmp246 + 8*_tmp252 + _tmp254) + _tmp244*(_tmp246 + _tmp258) + _tmp245*(_tmp254 + _tmp258)) - _tmp251);
    const double _tmp126 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp127 = 139521246075*_tmp3;
    const double _tmp128 = 279042492150*_tmp3;
    const double _tmp129 = _tmp128*_tmp84;
    const double _tmp130 = 139521246075*_tmp10;
    const double _tmp131 = _tmp244*_tmp84;
    const double _tmp132 = _tmp243*_tmp85;
    const double _tmp133 = 279042492150*_tmp10;
    const double _tmp134 = 151170247500*_tmp227;
    const double _tmp135 = _tmp1*_tmp85;
    const double _tmp136 = _tmp10*_tmp135;
    const double _tmp137 = _tmp12*_tmp6;
    const double _tmp138 = _tmp226*_tmp23;
    const double _tmp139 = 333710537092*_tmp24;
    const double _tmp140 = _tmp139*_tmp243;
    const double _tmp141 = _tmp139*_tmp244;
    const double _tmp142 = _tmp139*_tmp245;
    const double _tmp143 = 333710537092*_tmp54;
    const double _tmp144 = 8592446550810*_tmp245;
    const double _tmp145 = 8592446550810*_tmp86;
    const double _tmp146 = _tmp245*_tmp250;
    const double _tmp147 = 17184893101620*_tmp86;
    const double _tmp148 = 667421074184*_tmp54;
    const double _tmp149 = _tmp131*_tmp148;
    const double _tmp150 = _tmp148*_tmp245;
    const double _tmp151 = _tmp150*_tmp84;
    const double _tmp152 = 667421074184*_tmp228;
    const double _tmp153 = _tmp132*_tmp148;
    const double _tmp154 = _tmp150*_tmp85;
    const double _tmp155 = _tmp148*_tmp86;
    const double _tmp156 = _tmp155*_tmp243;
    const double _tmp157 = _tmp155*_tmp244;
    const double _tmp158 = 667421074184*_tmp24;
    const double _tmp159 = _tmp158*_tmp245;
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
    const double _tmp170 = _tmp103*_tmp245;
    const double _tmp171 = 1334842148368*_tmp109;
    const double _tmp172 = _tmp161*_tmp170;
    const double _tmp261 = _tmp166 - 17184893101620;
    const double _tmp262 = -_tmp147 + _tmp158 + _tmp168;
    const double _tmp263 = _tmp143 + _tmp145 + _tmp160 - _tmp171*_tmp28;
    const double _tmp173 = _tmp103*(2669684296736*_tmp228*_tmp91 - 1334842148368*_tmp29) - _tmp127 + _tmp131*_tmp262 + _tmp132*_tmp262 - _tmp140 - _tmp141 - _tmp142 + _tmp144*_tmp257 + _tmp146*_tmp261 - _tmp149 - _tmp151 - _tmp152*(_tmp87 + _tmp89 + _tmp91) - _tmp153 - _tmp154 - _tmp156 - _tmp157 + _tmp159*_tmp257 - _tmp162 - _tmp164 - _tmp165 + _tmp167*_tmp260 - _tmp169*_tmp86*_tmp95 - _tmp170*_tmp261 + _tmp172 + _tmp24*(_tmp149 + _tmp151 + _tmp153 + _tmp154 + _tmp156 + _tmp157) + _tmp243*_tmp263 + _tmp244*_tmp263 + _tmp245*(2669684296736*_tmp118*_tmp89 + _tmp120*_tmp169 + _tmp143 - 4296223275405) + 333710537092*_tmp29 + _tmp54*(-_tmp140 - _tmp141 - _tmp142 - _tmp162 - _tmp164 - _tmp165 + _tmp172) + 1334842148368*_tmp89*_tmp97;
    const double _tmp174 = -_tmp134*_tmp85 + 151170247500*_tmp136 + 151170247500*_tmp137 + 151170247500*_tmp138 + _tmp173;
    const double _tmp264 = _tmp133 + 8592446550810;
    const double _tmp265 = _tmp243 + _tmp244;
    const double _tmp175 = _tmp103*_tmp128 + _tmp127*_tmp257 - _tmp129*_tmp85 - _tmp130*_tmp265 + _tmp131*_tmp264 + _tmp132*_tmp264 + _tmp174 - 4296223275405*_tmp243 - 4296223275405*_tmp244;
    const double _tmp176 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp177 = 13589453837500*_tmp1;
    const double _tmp178 = _tmp11*_tmp6;
    const double _tmp179 = 558084984300*_tmp3;
    const double _tmp180 = 558084984300*_tmp10;
    const double _tmp266 = _tmp180 - 15069831516180;
    const double _tmp181 = _tmp128*_tmp85 + _tmp129 + _tmp131*_tmp266 + _tmp132*_tmp266 - _tmp133*_tmp265 + _tmp179*(_tmp103 - _tmp250) + 7534915758090*_tmp243;
    const double _tmp182 = _tmp174 - _tmp177*_tmp85 - 13589453837500*_tmp178 + _tmp181 + 7534915758090*_tmp244;
    const double _tmp183 = _tmp134 - 27178907675000*_tmp135 + 302340495000*_tmp136 + 302340495000*_tmp137 + 302340495000*_tmp138 + _tmp173 + _tmp177 - 27178907675000*_tmp178 + _tmp181 - 302340495000*_tmp227*_tmp85 - 151170247500*_tmp230 - 27565475010110*_tmp244;
    const double _tmp184 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp185 = (1.0/20000000000000.0)*_tmp184;
    const double _tmp186 = _tmp1*(319751855 - 3556947*_tmp10) + 3556947*_tmp227;
    const double _tmp188 = 1700*_tmp227 - 1700*_tmp230 + 1569*_tmp3;
    const double _tmp190 = elbow_dot*shoulder_lift_dot;
    const double _tmp191 = elbow_dot*wrist_1_dot;
    const double _tmp192 = -3556947.0/400000000000.0*_tmp188;
    const double _tmp193 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp267 = _tmp231 + _tmp83;
    const double _tmp194 = -633105000000*_tmp12 + 633105000000*_tmp27 + _tmp30*(_tmp267 - _tmp71) - 633105000000*_tmp5 + _tmp56 - 633105000000*_tmp9;
    const double _tmp195 = _tmp48*shoulder_pan_dot;
    const double _tmp196 = 84555000000*_tmp3;
    const double _tmp197 = _tmp196*_tmp232 - 84555000000*_tmp20 - 84555000000*_tmp22 + _tmp31;
    const double _tmp198 = (1.0/2500000000000.0)*_tmp126;
    const double _tmp199 = _tmp24 - 1;
    const double _tmp200 = -_tmp113*_tmp199;
    const double _tmp201 = _tmp54 - 1;
    const double _tmp202 = _tmp228*wrist_3_dot;
    const double _tmp203 = -83427634273.0/2500000000000.0*_tmp201*_tmp202;
    const double _tmp204 = _tmp200*_tmp62;
    const double _tmp268 = shoulder_lift_dot + wrist_1_dot;
    const double _tmp269 = _tmp268 + elbow_dot;
    const double _tmp205 = _tmp0*(_tmp197*_tmp198 + _tmp49*(_tmp25 - 84555000000)) + _tmp16*_tmp29 + _tmp18*_tmp200*_tmp28 + _tmp194*_tmp195 + _tmp203*_tmp269 + _tmp204*_tmp268;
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
    const double _tmp270 = -_tmp38 - _tmp39 - _tmp40 + _tmp41 - _tmp44 + _tmp45 + _tmp46 + _tmp47;
    const double _tmp216 = _tmp215*_tmp235 + _tmp270;
    const double _tmp217 = -1.0/2500000000000.0*_tmp194;
    const double _tmp218 = _tmp217*shoulder_pan_dot;
    const double _tmp219 = (83427634273.0/5000000000000.0)*_tmp184;
    const double _tmp220 = _tmp208*_tmp48;
    const double _tmp221 = _tmp0*_tmp220;
    const double _tmp222 = _tmp201*_tmp228;
    const double _tmp223 = (83427634273.0/2500000000000.0)*_tmp222;
    const double _tmp224 = (83427634273.0/5000000000000.0)*_tmp222;
    const double _tmp225 = -1.0/2500000000000.0*_tmp197;
    const double _tmp271 = _tmp191 + _tmp193;
    const double _tmp272 = _tmp78 + _tmp82;
    const double _tmp273 = _tmp190 + _tmp271;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp0*_tmp17*(_tmp1*_tmp10*_tmp6 - _tmp234) - _tmp112*_tmp113*_tmp114 - 83427634273.0/2500000000000.0*_tmp125*_tmp126 + (1.0/10000000000000.0)*_tmp175*_tmp176 + _tmp18*_tmp33 + _tmp268*_tmp34 + _tmp269*_tmp57 + _tmp49*(-_tmp234*_tmp236 + _tmp236*_tmp241 + _tmp270) + _tmp58*(_tmp182*shoulder_pan_dot + _tmp76 + _tmp80*shoulder_lift_dot) - 1.0/20000000000000.0*_tmp74*_tmp78 + _tmp77*(_tmp183*shoulder_pan_dot + _tmp76) + (1.0/20000000000000.0)*_tmp80*_tmp81 + (1.0/20000000000000.0)*_tmp82*(_tmp11*(_tmp64 + 1542852382325) + 8169984177500*_tmp2 + _tmp234*_tmp69 - _tmp242 + _tmp267*_tmp72 + 38824076505*_tmp27 - _tmp79);
    _blk_out[1] = -_tmp183*_tmp185 - _tmp186*((17.0/4000000000.0)*_tmp190 + (17.0/8000000000.0)*_tmp81) - 3556947.0/800000000000.0*_tmp188*_tmp78 + _tmp192*_tmp271 + _tmp205;
    _blk_out[2] = -_tmp182*_tmp185 + (17.0/8000000000.0)*_tmp186*_tmp82 + _tmp205 - _tmp206*_tmp78 - _tmp207*_tmp271;
    _blk_out[3] = -_tmp175*_tmp185 + (3556947.0/800000000000.0)*_tmp188*_tmp82 + _tmp190*_tmp207 + _tmp205 + _tmp206*_tmp81;
    _blk_out[4] = _tmp0*_tmp112*_tmp219 - _tmp113*_tmp202 + _tmp176*_tmp217 + _tmp18*_tmp209 + _tmp198*_tmp216 + _tmp210*_tmp268 + _tmp211*_tmp213 + _tmp212*_tmp273 + _tmp214*_tmp272 + _tmp218*(elbow_dot + shoulder_lift_dot);
    _blk_out[5] = _tmp125*_tmp219 + _tmp17 - _tmp18*_tmp220 - _tmp195*_tmp216 + _tmp213*_tmp222 - _tmp221*_tmp268 + _tmp223*_tmp273 + _tmp224*_tmp272 + _tmp225*(_tmp0*_tmp176 + _tmp114*shoulder_lift_dot + _tmp18*shoulder_pan_dot);
    /* Total ops: 765 */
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
    1, {6, 1}, 6, 765,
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
    /* Intermediate terms (109) */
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
    const double _tmp100 = _tmp11 - _tmp13;
    const double _tmp101 = _tmp12 - 5157016724595;
    const double _tmp17 = _tmp100 + _tmp101 + _tmp15;
    const double _tmp102 = (1.0/20000000000000.0)*elbow_dot;
    const double _tmp103 = 166855268546*_tmp8;
    const double _tmp19 = _tmp10*(166855268546 - _tmp103) + _tmp103 + _tmp15;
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
    const double _tmp104 = (1.0/20000000000000.0)*shoulder_lift_dot;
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
    const double _tmp105 = _tmp47 - 38824076505;
    const double _tmp106 = -_tmp44 + _tmp48;
    const double _tmp107 = _tmp25 + _tmp29 + _tmp31;
    const double _tmp108 = _tmp107 - _tmp41;
    const double _tmp50 = _tmp105*_tmp36 - _tmp105*_tmp38 + _tmp106*_tmp24 + _tmp106*_tmp30 + _tmp108*_tmp46 - _tmp108*_tmp49;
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
    const double _tmp109 = _tmp9 + 1182782365727;
    const double _tmp110 = _tmp2 + _tmp7;
    const double _tmp111 = _tmp34 + _tmp39;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000000.0)*_tmp109*(wrist_2_dot*wrist_2_dot) + elbow_dot*(-_tmp102*_tmp20 + _tmp110 + (1.0/10000000000000.0)*shoulder_lift_dot*(-_tmp20 - 75585123750*_tmp24 + 6794726918750*_tmp26 - 75585123750*_tmp30)) + shoulder_lift_dot*(_tmp104*(-_tmp19 + 13589453837500*_tmp26 - _tmp32 + 26236297263145) + _tmp110) + shoulder_pan_dot*(_tmp1*_tmp3*(-_tmp107 + _tmp14*_tmp23*_tmp27) + _tmp102*_tmp51 + _tmp104*(8169984177500*_tmp27 + _tmp51) + (1.0/20000000000000.0)*_tmp50*wrist_1_dot + (1.0/40000000000000.0)*shoulder_pan_dot*(_tmp10*(-_tmp64 - _tmp66 - _tmp67 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92) + _tmp100 - 302340495000*_tmp21*_tmp29 + _tmp24*(279042492150*_tmp26 + _tmp27*_tmp31*_tmp98 - 558084984300*_tmp61 - _tmp69) + _tmp30*(558084984300*_tmp62 - _tmp69) + 302340495000*_tmp35*_tmp40 + _tmp52*(_tmp12 + _tmp53 - _tmp56 - 558084984300*_tmp70 + _tmp72 - _tmp84*_tmp99 - 7534915758090) - _tmp53 + _tmp54*(_tmp12 + 4296223275405) + _tmp55*(_tmp12 + _tmp53 - _tmp56 + _tmp72 + _tmp85*_tmp94 + 27565475010110) - _tmp57 - _tmp58 - _tmp59 + 15069831516180*_tmp60 + 27178907675000*_tmp61 - 27178907675000*_tmp62 - _tmp64 - _tmp66 - _tmp67 - _tmp68*(_tmp22*_tmp98 + 558084984300) + 279042492150*_tmp70 + _tmp71*(_tmp60 - _tmp74 - _tmp77 - _tmp78) + 17184893101620*_tmp73 - 15069831516180*_tmp74 - _tmp76 + 8592446550810*_tmp77 + 8592446550810*_tmp78 - 17184893101620*_tmp79 + _tmp8*(_tmp57 + _tmp58 + _tmp59 + _tmp75 + _tmp76) - 17184893101620*_tmp80 - 17184893101620*_tmp81 - _tmp82*(_tmp83 + _tmp84 + _tmp85) + _tmp83*_tmp97 + _tmp84*(_tmp95 + _tmp97) + _tmp85*_tmp95 + _tmp86 + _tmp87 + _tmp88 - _tmp90 - _tmp91 - _tmp92 + _tmp93*(_tmp79 + _tmp80 + _tmp81) + _tmp96*(_tmp94 - _tmp99) + 20623041469853) + (1.0/5000000000000.0)*wrist_2_dot*(_tmp108*_tmp43 + _tmp109*_tmp36 - _tmp109*_tmp38 + _tmp111*_tmp24 + _tmp111*_tmp30)) + wrist_1_dot*(-_tmp102*_tmp17 + _tmp104*(-_tmp17 - _tmp32) + _tmp110 + (1.0/40000000000000.0)*wrist_1_dot*(-_tmp100 - _tmp101)) + (85682365727.0/10000000000000.0)*(wrist_3_dot*wrist_3_dot);
    /* Total ops: 325 */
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
    0, {1, 1}, 1, 325,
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
    /* Intermediate terms (239) */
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
    const double _tmp48 = (_tmp8*_tmp8);
    const double _tmp49 = (5580849843.0/400000000000.0)*_tmp17;
    const double _tmp50 = (_tmp18*_tmp18);
    const double _tmp51 = (_tmp0*_tmp0);
    const double _tmp52 = (859244655081.0/2000000000000.0)*_tmp50;
    const double _tmp53 = (_tmp24*_tmp24);
    const double _tmp54 = (83427634273.0/5000000000000.0)*_tmp53;
    const double _tmp55 = _tmp48*_tmp54;
    const double _tmp56 = _tmp51*_tmp54;
    const double _tmp57 = _tmp50*_tmp54;
    const double _tmp58 = (_tmp30*_tmp30);
    const double _tmp59 = (83427634273.0/5000000000000.0)*_tmp58;
    const double _tmp60 = _tmp48*_tmp51;
    const double _tmp61 = (83427634273.0/2500000000000.0)*_tmp58;
    const double _tmp62 = _tmp60*_tmp61;
    const double _tmp63 = _tmp50*_tmp61;
    const double _tmp64 = _tmp48*_tmp63;
    const double _tmp65 = _tmp51*_tmp63;
    const double _tmp66 = (5580849843.0/200000000000.0)*_tmp17;
    const double _tmp67 = _tmp0*_tmp9;
    const double _tmp68 = _tmp2*_tmp67;
    const double _tmp69 = _tmp17*_tmp8;
    const double _tmp70 = (60468099.0/4000000000.0)*_tmp69;
    const double _tmp71 = _tmp18*_tmp9;
    const double _tmp72 = (60468099.0/4000000000.0)*_tmp71;
    const double _tmp73 = _tmp71*_tmp8;
    const double _tmp74 = _tmp0*_tmp18;
    const double _tmp75 = _tmp2*_tmp74;
    const double _tmp76 = (83427634273.0/2500000000000.0)*_tmp53;
    const double _tmp77 = _tmp50*_tmp76;
    const double _tmp78 = _tmp50*_tmp60;
    const double _tmp79 = _tmp2*_tmp8;
    const double _tmp80 = _tmp67*_tmp79;
    const double _tmp81 = (83427634273.0/1250000000000.0)*_tmp78;
    const double _tmp82 = _tmp53*_tmp81;
    const double _tmp83 = _tmp48*_tmp75;
    const double _tmp84 = _tmp18*_tmp79;
    const double _tmp85 = _tmp69*_tmp71;
    const double _tmp86 = _tmp17*_tmp75;
    const double _tmp87 = _tmp17*_tmp83;
    const double _tmp88 = _tmp51*_tmp85;
    const double _tmp89 = _tmp50*_tmp80;
    const double _tmp90 = _tmp30*_tmp31;
    const double _tmp91 = _tmp24*_tmp90;
    const double _tmp92 = (83427634273.0/2500000000000.0)*_tmp91;
    const double _tmp93 = _tmp8*_tmp9;
    const double _tmp94 = _tmp0*_tmp2;
    const double _tmp95 = _tmp17*_tmp18;
    const double _tmp96 = _tmp61*_tmp80;
    const double _tmp97 = _tmp61*_tmp85;
    const double _tmp98 = _tmp61*_tmp86;
    const double _tmp99 = (83427634273.0/1250000000000.0)*_tmp58;
    const double _tmp100 = _tmp87*_tmp99;
    const double _tmp101 = _tmp88*_tmp99;
    const double _tmp102 = _tmp89*_tmp99;
    const double _tmp103 = (83427634273.0/1250000000000.0)*_tmp53;
    const double _tmp104 = (83427634273.0/1250000000000.0)*_tmp91;
    const double _tmp105 = _tmp104*_tmp48;
    const double _tmp106 = _tmp104*_tmp51;
    const double _tmp107 = _tmp104*_tmp50;
    const double _tmp108 = (83427634273.0/625000000000.0)*_tmp91;
    const double _tmp109 = _tmp108*_tmp50;
    const double _tmp110 = _tmp54*_tmp58;
    const double _tmp141 = _tmp110 - _tmp54;
    const double _tmp112 = _tmp2*_tmp9;
    const double _tmp113 = _tmp112*_tmp18;
    const double _tmp114 = (7764815301.0/4000000000000.0)*_tmp17;
    const double _tmp115 = _tmp74*_tmp8;
    const double _tmp116 = _tmp112*_tmp17;
    const double _tmp117 = (83427634273.0/5000000000000.0)*_tmp25;
    const double _tmp118 = _tmp117*_tmp24;
    const double _tmp119 = _tmp18*_tmp67;
    const double _tmp120 = _tmp0*_tmp69;
    const double _tmp121 = _tmp117*_tmp90;
    const double _tmp122 = _tmp121*_tmp17;
    const double _tmp123 = _tmp24*_tmp25*_tmp59;
    const double _tmp142 = _tmp121 - 7764815301.0/4000000000000.0;
    const double _tmp143 = _tmp67 + _tmp79;
    const double _tmp144 = _tmp119 + _tmp120 + _tmp84;
    const double _tmp145 = -_tmp116 + _tmp144;
    const double _tmp124 = _tmp113*_tmp142 - _tmp114*_tmp143 - _tmp115*_tmp142 + _tmp118*_tmp145 + _tmp122*_tmp143 - _tmp123*_tmp145;
    const double _tmp125 = _tmp124 + (61714095293.0/800000000000.0)*_tmp67 + (61714095293.0/800000000000.0)*_tmp79;
    const double _tmp126 = _tmp125 + (3267993671.0/8000000000.0)*_tmp2;
    const double _tmp127 = (1182782365727.0/5000000000000.0)*_tmp17;
    const double _tmp128 = _tmp17*_tmp59;
    const double _tmp129 = (83427634273.0/5000000000000.0)*_tmp91;
    const double _tmp146 = _tmp59 + 1182782365727.0/5000000000000.0;
    const double _tmp130 = _tmp113*_tmp146 - _tmp115*_tmp146 + _tmp127*_tmp143 + _tmp128*_tmp143 + _tmp129*_tmp145;
    const double _tmp131 = (85682365727.0/5000000000000.0)*_tmp25*(-_tmp144 + _tmp17*_tmp2*_tmp9);
    const double _tmp132 = -_tmp141 + _tmp59;
    const double _tmp133 = _tmp132 + _tmp49;
    const double _tmp134 = _tmp133 - 1707005575809.0/2000000000000.0;
    const double _tmp135 = (60468099.0/8000000000.0)*_tmp69 + (60468099.0/8000000000.0)*_tmp71;
    const double _tmp136 = -_tmp134 - _tmp135 + (1087156307.0/1600000000.0)*_tmp8;
    const double _tmp137 = _tmp132 + (5580849843.0/800000000000.0)*_tmp17 - 1031403344919.0/4000000000000.0;
    const double _tmp138 = -_tmp135 - _tmp137;
    const double _tmp139 = (85682365727.0/5000000000000.0)*_tmp24;
    const double _ne1 = -2717.0/20000.0*(shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp5 = (_tmp1*_tmp1);
    const double _tmp4 = -58751.0/25000.0*_tmp3;
    const double _tmp6 = -21178327591.0/100000000000.0*_tmp3;
    const double _tmp7 = -1197.0/10000.0*_tmp3 + (17.0/40.0)*shoulder_lift_dot;
    const double _tmp10 = -_tmp1*_tmp8 + _tmp3*_tmp9;
    const double _tmp11 = -_tmp1*_tmp9 - _tmp3*_tmp8;
    const double _ne4 = _tmp3*shoulder_lift_dot;
    const double _ne5 = -_tmp1*shoulder_lift_dot;
    const double _ne6 = -_tmp0*g;
    const double _ne7 = -_tmp2*g;
    const double _ne8 = (8393.0/1000.0)*_ne6 - _tmp1*_tmp4;
    const double _ne9 = (8393.0/1000.0)*_ne1 - 58751.0/25000.0*_ne4 + _tmp4*shoulder_lift_dot;
    const double _ne10 = (8393.0/1000.0)*_ne7 - 58751.0/25000.0*_tmp5 - 58751.0/25000.0*(shoulder_lift_dot*shoulder_lift_dot);
    const double _ne11 = (22689067591.0/100000000000.0)*_ne4 - 7.0/25.0*_ne9 - _tmp6*shoulder_lift_dot;
    const double _ne12 = (7.0/25.0)*_ne8 - _tmp1*_tmp6;
    const double _ne13 = (75537.0/5000000.0)*_ne5;
    const double _ne14 = (1197.0/10000.0)*_ne5 + _ne6 - _tmp1*(-17.0/40.0*_tmp3 - 1197.0/10000.0*shoulder_lift_dot);
    const double _ne15 = _ne1 - 17.0/40.0*_ne4 - _tmp3*_tmp7 + (1197.0/10000.0)*_tmp5;
    const double _ne16 = -1197.0/10000.0*_ne4 + _ne7 - 17.0/40.0*_tmp5 - _tmp7*shoulder_lift_dot;
    const double _tmp13 = (_tmp10*_tmp10);
    const double _ne18 = elbow_dot + shoulder_lift_dot;
    const double _tmp14 = (_ne18*_ne18);
    const double _tmp12 = (91.0/160.0)*_tmp11;
    const double _tmp15 = (11337078389.0/250000000000.0)*_tmp11;
    const double _tmp16 = (1569.0/4000.0)*_tmp11;
    const double _tmp19 = -_tmp10*_tmp17 - _tmp11*_tmp18;
    const double _tmp20 = _tmp10*_tmp18 - _tmp11*_tmp17;
    const double _ne20 = _ne4*_tmp8 - _ne5*_tmp9 - _tmp11*elbow_dot;
    const double _ne21 = _ne4*_tmp9 + _ne5*_tmp8 + _tmp10*elbow_dot;
    const double _ne22 = _ne14*_tmp8 - _ne16*_tmp9;
    const double _ne23 = _ne14*_tmp9 + _ne16*_tmp8;
    const double _ne24 = (91.0/40.0)*_ne22 + _tmp10*_tmp12;
    const double _ne25 = (91.0/40.0)*_ne15 + _ne18*_tmp12 - 91.0/160.0*_ne20;
    const double _ne26 = (91.0/40.0)*_ne23 - 91.0/160.0*_tmp13 - 91.0/160.0*_tmp14;
    const double _ne27 = -_ne18*_tmp15 + (12360828389.0/250000000000.0)*_ne20 - 1.0/4.0*_ne25;
    const double _ne28 = (1.0/4.0)*_ne24 + _tmp10*_tmp15;
    const double _ne29 = (819.0/200000.0)*_ne21;
    const double _ne30 = _ne22 + _tmp10*_tmp16;
    const double _ne31 = _ne15 + _ne18*_tmp16 - 1569.0/4000.0*_ne20;
    const double _ne32 = _ne23 - 1569.0/4000.0*_tmp13 - 1569.0/4000.0*_tmp14;
    const double _ne34 = _ne18 + wrist_1_dot;
    const double _tmp23 = (93.0/1000.0)*_ne34;
    const double _tmp26 = _ne34*_tmp25 + _tmp19*_tmp24;
    const double _tmp27 = _ne34*_tmp24 - _tmp19*_tmp25;
    const double _tmp21 = (108247244469.0/1000000000000.0)*_tmp20;
    const double _ne36 = -_ne20*_tmp17 - _ne21*_tmp18 - _tmp20*wrist_1_dot;
    const double _ne37 = _ne20*_tmp18 - _ne21*_tmp17 + _tmp19*wrist_1_dot;
    const double _tmp22 = (10971.0/50000.0)*_ne37;
    const double _ne38 = -_ne30*_tmp17 - _ne32*_tmp18;
    const double _ne39 = _ne30*_tmp18 - _ne32*_tmp17;
    const double _ne40 = (1219.0/1000.0)*_ne38;
    const double _ne41 = (1219.0/1000.0)*_ne31;
    const double _ne42 = (1219.0/1000.0)*_ne39;
    const double _ne43 = _ne34*_tmp21 + (111172755531.0/1000000000000.0)*_ne36;
    const double _ne44 = -_tmp19*_tmp21;
    const double _ne46 = -93.0/1000.0*_ne37 + _ne38 + _tmp19*_tmp23;
    const double _ne47 = _ne31 - 93.0/1000.0*(_tmp19*_tmp19) - 93.0/1000.0*(_tmp20*_tmp20);
    const double _ne48 = (93.0/1000.0)*_ne36 + _ne39 + _tmp20*_tmp23;
    const double _ne51 = _tmp20 + wrist_2_dot;
    const double _tmp28 = (108247244469.0/1000000000000.0)*_ne51;
    const double _tmp29 = (1893.0/20000.0)*_ne51;
    const double _tmp32 = -_ne51*_tmp31 + _tmp26*_tmp30;
    const double _tmp33 = _ne51*_tmp30 + _tmp26*_tmp31;
    const double _ne52 = _ne36*_tmp24 + _tmp27*wrist_2_dot;
    const double _ne53 = -_ne36*_tmp25 - _tmp26*wrist_2_dot;
    const double _ne54 = _ne46*_tmp24 + _ne47*_tmp25;
    const double _ne55 = -_ne46*_tmp25 + _ne47*_tmp24;
    const double _ne56 = (1219.0/1000.0)*_ne54;
    const double _ne57 = (1219.0/1000.0)*_ne55;
    const double _ne58 = (1219.0/1000.0)*_ne48;
    const double _ne59 = (111172755531.0/1000000000000.0)*_ne52 + _tmp27*_tmp28;
    const double _ne60 = (111172755531.0/1000000000000.0)*_ne53 - _tmp26*_tmp28;
    const double _ne62 = (1893.0/20000.0)*_ne53 + _ne54 + _tmp26*_tmp29;
    const double _ne63 = -1893.0/20000.0*_ne52 + _ne55 + _tmp27*_tmp29;
    const double _ne64 = _ne48 - 1893.0/20000.0*(_tmp26*_tmp26) - 1893.0/20000.0*(_tmp27*_tmp27);
    const double _ne66 = _tmp27 + wrist_3_dot;
    const double _tmp34 = (83427634273.0/5000000000000.0)*_tmp33;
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
    const double _ne76 = (85682365727.0/5000000000000.0)*_ne53 - _tmp32*_tmp34;
    const double _ne77 = (16911.0/500000.0)*_ne69;
    const double _ne78 = _ne56 + _tmp35 + _tmp36;
    const double _tmp37 = _ne78*_tmp24;
    const double _ne79 = _ne57 + _ne73;
    const double _tmp38 = _ne79*_tmp25;
    const double _ne80 = _ne58 - _ne72*_tmp31 + _ne74*_tmp30;
    const double _ne81 = _ne59 - 1893.0/20000.0*_ne73 + _ne75*_tmp30 + _ne77*_tmp31;
    const double _ne82 = _ne60 + _ne76 + (1893.0/20000.0)*_tmp35 + (1893.0/20000.0)*_tmp36;
    const double _ne83 = -_ne75*_tmp31 + _ne77*_tmp30 + _tmp22;
    const double _ne84 = _ne40 + _tmp37 - _tmp38;
    const double _ne85 = _ne41 + _ne78*_tmp25 + _ne79*_tmp24;
    const double _ne86 = _ne42 + _ne80;
    const double _ne87 = _ne43 + (93.0/1000.0)*_ne80 + _ne81*_tmp24 - _ne82*_tmp25;
    const double _ne88 = _ne44 + _ne81*_tmp25 + _ne82*_tmp24;
    const double _ne89 = _ne83 + _tmp22 - 93.0/1000.0*_tmp37 + (93.0/1000.0)*_tmp38;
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
    const double _tmp148 = _tmp94 + _tmp95;
    const double _tmp149 = _tmp66 - 753491575809.0/1000000000000.0;
    const double _tmp151 = -_tmp49 + _tmp52 - _tmp59 - _tmp77;
    const double _tmp152 = _tmp70 + _tmp72 - 1087156307.0/800000000.0*_tmp8;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = shoulder_pan_dot;
    _blk_qdot[1] = shoulder_lift_dot;
    _blk_qdot[2] = elbow_dot;
    _blk_qdot[3] = wrist_1_dot;
    _blk_qdot[4] = wrist_2_dot;
    _blk_qdot[5] = wrist_3_dot;
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = -60468099.0/4000000000.0*_tmp0*_tmp84 - _tmp100 - _tmp101 - _tmp102 + _tmp103*(_tmp87 + _tmp88 + _tmp89) + _tmp105*_tmp148 + _tmp106*(_tmp93 + _tmp95) + _tmp107*(_tmp93 + _tmp94) - _tmp141 + _tmp149*_tmp80 + _tmp17*(_tmp108*_tmp67*_tmp84 + (60468099.0/4000000000.0)*_tmp68) + _tmp48*(-_tmp109*_tmp94 - _tmp151 - 753491575809.0/2000000000000.0) - _tmp49 + _tmp50*(_tmp59 + 859244655081.0/4000000000000.0) + _tmp51*(-_tmp109*_tmp93 - _tmp151 - _tmp152 - 5580849843.0/200000000000.0*_tmp73 + 2756547501011.0/2000000000000.0) + _tmp53*(-_tmp100 - _tmp101 - _tmp102 - _tmp62 - _tmp64 - _tmp65 + _tmp96 + _tmp97 + _tmp98) - _tmp55 - _tmp56 - _tmp57 + _tmp58*(_tmp55 + _tmp56 + _tmp57 + _tmp81 + _tmp82) + _tmp60*(-_tmp108*_tmp95 - _tmp149 + _tmp76) - _tmp62 - _tmp64 - _tmp65 - 1087156307.0/800000000.0*_tmp68 + (5580849843.0/400000000000.0)*_tmp73 + (5580849843.0/400000000000.0)*_tmp75 - _tmp76*(_tmp80 + _tmp85 + _tmp86) + (859244655081.0/1000000000000.0)*_tmp78 - _tmp82 - 5580849843.0/200000000000.0*_tmp83 + (859244655081.0/2000000000000.0)*_tmp85 + (859244655081.0/2000000000000.0)*_tmp86 - 859244655081.0/1000000000000.0*_tmp87 - 859244655081.0/1000000000000.0*_tmp88 - 859244655081.0/1000000000000.0*_tmp89 - _tmp92*(_tmp148 + _tmp93) + _tmp96 + _tmp97 + _tmp98 + 20623041469853.0/20000000000000.0;
    _blk_Mr[1] = _tmp126;
    _blk_Mr[2] = _tmp125;
    _blk_Mr[3] = _tmp124;
    _blk_Mr[4] = _tmp130;
    _blk_Mr[5] = _tmp131;
    _blk_Mr[6] = _tmp126;
    _blk_Mr[7] = -_tmp133 - _tmp152 + 5247259452629.0/2000000000000.0;
    _blk_Mr[8] = _tmp136;
    _blk_Mr[9] = _tmp138;
    _blk_Mr[10] = _tmp121;
    _blk_Mr[11] = _tmp139;
    _blk_Mr[12] = _tmp125;
    _blk_Mr[13] = _tmp136;
    _blk_Mr[14] = -_tmp134;
    _blk_Mr[15] = -_tmp137;
    _blk_Mr[16] = _tmp121;
    _blk_Mr[17] = _tmp139;
    _blk_Mr[18] = _tmp124;
    _blk_Mr[19] = _tmp138;
    _blk_Mr[20] = -_tmp137;
    _blk_Mr[21] = _tmp141 - _tmp59 + 1031403344919.0/4000000000000.0;
    _blk_Mr[22] = _tmp121;
    _blk_Mr[23] = _tmp139;
    _blk_Mr[24] = _tmp130;
    _blk_Mr[25] = _tmp121;
    _blk_Mr[26] = _tmp121;
    _blk_Mr[27] = _tmp121;
    _blk_Mr[28] = _tmp146;
    _blk_Mr[30] = _tmp131;
    _blk_Mr[31] = _tmp139;
    _blk_Mr[32] = _tmp139;
    _blk_Mr[33] = _tmp139;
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
    /* Total ops: 759 */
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
    1, {12, 1}, 12, 759,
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
    /* Intermediate terms (333) */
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
    const double _tmp296 = _tmp25*_tmp6;
    const double _tmp35 = (5580849843.0/400000000000.0)*_tmp4;
    const double _tmp36 = (83427634273.0/2500000000000.0)*_tmp10;
    const double _tmp37 = _tmp36*_tmp5;
    const double _tmp38 = _tmp18*_tmp5;
    const double _tmp39 = _tmp0*_tmp25;
    const double _tmp40 = _tmp27*_tmp39;
    const double _tmp41 = (83427634273.0/1250000000000.0)*_tmp38;
    const double _tmp42 = _tmp10*_tmp41;
    const double _tmp43 = _tmp1*_tmp296;
    const double _tmp44 = _tmp39*_tmp4;
    const double _tmp45 = _tmp29*_tmp31;
    const double _tmp297 = _tmp2*_tmp4;
    const double _tmp47 = _tmp296*_tmp297;
    const double _tmp48 = _tmp297*_tmp43;
    const double _tmp49 = _tmp45*_tmp7;
    const double _tmp50 = _tmp40*_tmp5;
    const double _tmp298 = _tmp0*_tmp26;
    const double _tmp52 = nhgen_sin(wrist_3);
    const double _tmp299 = _tmp15*_tmp52;
    const double _tmp54 = (83427634273.0/2500000000000.0)*_tmp299;
    const double _tmp55 = _tmp296*_tmp9;
    const double _tmp56 = _tmp19*_tmp40;
    const double _tmp57 = _tmp19*_tmp45;
    const double _tmp58 = _tmp19*_tmp47;
    const double _tmp59 = (83427634273.0/1250000000000.0)*_tmp16;
    const double _tmp60 = _tmp48*_tmp59;
    const double _tmp61 = _tmp49*_tmp59;
    const double _tmp62 = _tmp50*_tmp59;
    const double _tmp63 = (83427634273.0/1250000000000.0)*_tmp10;
    const double _tmp64 = _tmp296*_tmp299;
    const double _tmp65 = _tmp1*_tmp9;
    const double _tmp66 = (83427634273.0/1250000000000.0)*_tmp65;
    const double _tmp67 = _tmp297*_tmp299;
    const double _tmp68 = _tmp298*_tmp299;
    const double _tmp69 = _tmp7*_tmp9;
    const double _tmp70 = (83427634273.0/1250000000000.0)*_tmp69;
    const double _tmp71 = _tmp5*_tmp9;
    const double _tmp72 = (83427634273.0/1250000000000.0)*_tmp71;
    const double _tmp73 = _tmp299*_tmp7;
    const double _tmp74 = _tmp65*_tmp73;
    const double _tmp75 = _tmp299*_tmp5;
    const double _tmp76 = _tmp69*_tmp75;
    const double _tmp77 = _tmp2*_tmp27;
    const double _tmp78 = _tmp44*_tmp77;
    const double _tmp79 = _tmp11*_tmp16;
    const double _tmp300 = _tmp11 - _tmp79;
    const double _tmp301 = _tmp25*_tmp26;
    const double _tmp82 = (7764815301.0/4000000000000.0)*_tmp4;
    const double _tmp83 = (7764815301.0/4000000000000.0)*_tmp2;
    const double _tmp84 = _tmp0*_tmp6;
    const double _tmp85 = _tmp2*_tmp301;
    const double _tmp86 = nhgen_sin(wrist_2);
    const double _tmp87 = _tmp86*_tmp9;
    const double _tmp88 = (83427634273.0/5000000000000.0)*_tmp87;
    const double _tmp89 = _tmp27*_tmp4;
    const double _tmp90 = _tmp29*_tmp6;
    const double _tmp91 = (83427634273.0/5000000000000.0)*_tmp299;
    const double _tmp92 = _tmp86*_tmp91;
    const double _tmp93 = _tmp4*_tmp92;
    const double _tmp94 = _tmp2*_tmp39;
    const double _tmp95 = _tmp17*_tmp87;
    const double _tmp302 = _tmp77 + _tmp94;
    const double _tmp303 = _tmp27 + _tmp39;
    const double _tmp304 = _tmp82 - _tmp93;
    const double _tmp305 = _tmp44 + _tmp89 + _tmp90;
    const double _tmp306 = _tmp305 - _tmp85;
    const double _tmp96 = -_tmp301*_tmp304 + _tmp302*_tmp92 - _tmp303*_tmp83 + _tmp304*_tmp84 + _tmp306*_tmp88 - _tmp306*_tmp95;
    const double _tmp97 = (61714095293.0/800000000000.0)*_tmp27 + (61714095293.0/800000000000.0)*_tmp39 + _tmp96;
    const double _tmp98 = (3267993671.0/8000000000.0)*_tmp25 + _tmp97;
    const double _tmp99 = (1182782365727.0/5000000000000.0)*_tmp4;
    const double _tmp100 = (1182782365727.0/5000000000000.0)*_tmp2;
    const double _tmp101 = _tmp17*_tmp4;
    const double _tmp102 = _tmp17*_tmp2;
    const double _tmp103 = _tmp9*_tmp91;
    const double _tmp307 = _tmp301 - _tmp84;
    const double _tmp104 = _tmp100*_tmp303 + _tmp101*_tmp307 + _tmp102*_tmp303 + _tmp103*_tmp306 + _tmp307*_tmp99;
    const double _tmp308 = _tmp2*_tmp301;
    const double _tmp105 = _tmp305 - _tmp308;
    const double _tmp106 = -_tmp105*_tmp86;
    const double _tmp107 = (85682365727.0/5000000000000.0)*_tmp106;
    const double _tmp108 = _tmp17 + _tmp300;
    const double _tmp109 = _tmp108 + _tmp3;
    const double _tmp110 = _tmp109 - 1707005575809.0/2000000000000.0;
    const double _tmp111 = (60468099.0/8000000000.0)*_tmp29 + (60468099.0/8000000000.0)*_tmp31;
    const double _tmp112 = (1087156307.0/1600000000.0)*_tmp0 - _tmp110 - _tmp111;
    const double _tmp113 = _tmp108 + (5580849843.0/800000000000.0)*_tmp2 - 1031403344919.0/4000000000000.0;
    const double _tmp114 = -_tmp111 - _tmp113;
    const double _tmp115 = (85682365727.0/5000000000000.0)*_tmp9;
    const double _tmp117 = _tmp91*(wrist_2_dot*wrist_2_dot);
    const double _tmp118 = _tmp86*elbow_dot;
    const double _tmp119 = 1127365727*_tmp4;
    const double _tmp120 = 1127365727*_tmp2;
    const double _tmp121 = 83427634273*_tmp16;
    const double _tmp122 = _tmp121*_tmp4;
    const double _tmp123 = _tmp121*_tmp2;
    const double _tmp124 = 83427634273*_tmp299;
    const double _tmp125 = _tmp124*_tmp9;
    const double _tmp126 = _tmp122*_tmp307 + _tmp123*_tmp303 + _tmp125*_tmp306;
    const double _tmp127 = (1.0/2500000000000.0)*wrist_3_dot;
    const double _tmp128 = _tmp127*(_tmp119*_tmp307 + _tmp120*_tmp303 + _tmp126);
    const double _tmp129 = _tmp128*_tmp86;
    const double _tmp130 = 84555000000*_tmp9;
    const double _tmp131 = _tmp124*_tmp4;
    const double _tmp132 = _tmp131*_tmp301;
    const double _tmp133 = _tmp124*_tmp77;
    const double _tmp134 = _tmp124*_tmp94;
    const double _tmp135 = _tmp131*_tmp84;
    const double _tmp309 = _tmp16*_tmp9;
    const double _tmp137 = 83427634273*_tmp309;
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
    const double _tmp310 = -_tmp144 + _tmp145 + _tmp146 + _tmp147;
    const double _tmp149 = -_tmp10*_tmp310 + _tmp148*_tmp306;
    const double _tmp150 = _tmp142*(_tmp149 + _tmp310 + 549677365727*_tmp44 - 549677365727*_tmp85 + 549677365727*_tmp89 + 549677365727*_tmp90);
    const double _tmp151 = (1.0/10000000000000.0)*elbow_dot;
    const double _tmp152 = 38824076505*_tmp89;
    const double _tmp153 = 38824076505*_tmp44;
    const double _tmp154 = 38824076505*_tmp90;
    const double _tmp155 = 333710537092*_tmp9;
    const double _tmp156 = _tmp155*_tmp86;
    const double _tmp157 = _tmp156*_tmp4;
    const double _tmp158 = _tmp157*_tmp301;
    const double _tmp159 = _tmp156*_tmp77;
    const double _tmp160 = _tmp156*_tmp94;
    const double _tmp161 = 333710537092*_tmp86;
    const double _tmp162 = _tmp161*_tmp299;
    const double _tmp163 = _tmp162*_tmp85;
    const double _tmp164 = _tmp161*_tmp309;
    const double _tmp165 = _tmp164*_tmp4;
    const double _tmp166 = _tmp165*_tmp84;
    const double _tmp311 = 333710537092*_tmp6;
    const double _tmp312 = _tmp311*_tmp4;
    const double _tmp313 = _tmp2*_tmp311 + 333710537092*_tmp25*_tmp4;
    const double _tmp314 = 333710537092*_tmp16;
    const double _tmp315 = _tmp152 + _tmp153 + _tmp154 + _tmp158 + _tmp159 + _tmp160 + _tmp163 + _tmp166;
    const double _tmp167 = -38824076505*_tmp308 + _tmp315 - _tmp86*(_tmp0*(_tmp299*_tmp313 + _tmp9*(_tmp2*_tmp25*_tmp314 + _tmp312)) + _tmp26*(_tmp299*_tmp312 + _tmp309*_tmp313));
    const double _tmp169 = -_tmp167*wrist_1_dot;
    const double _tmp170 = (1.0/10000000000000.0)*shoulder_lift_dot;
    const double _tmp171 = (wrist_1_dot*wrist_1_dot);
    const double _tmp172 = 1542852382325*_tmp301;
    const double _tmp173 = 1542852382325*_tmp0*_tmp6 - _tmp167 - _tmp172;
    const double _tmp174 = (elbow_dot*elbow_dot);
    const double _tmp175 = (shoulder_lift_dot*shoulder_lift_dot);
    const double _tmp176 = _tmp16*_tmp65;
    const double _tmp177 = _tmp16*_tmp69;
    const double _tmp178 = 2*_tmp65;
    const double _tmp179 = 2*_tmp69;
    const double _tmp180 = 2*_tmp73;
    const double _tmp181 = 2*_tmp75;
    const double _tmp182 = _tmp1*_tmp299;
    const double _tmp183 = 2*_tmp182;
    const double _tmp184 = 2*_tmp309;
    const double _tmp185 = 4*_tmp78;
    const double _tmp186 = _tmp176*_tmp7;
    const double _tmp316 = _tmp297 + _tmp298;
    const double _tmp317 = _tmp296 + _tmp298;
    const double _tmp318 = _tmp40 + _tmp45;
    const double _tmp319 = _tmp318 + _tmp47;
    const double _tmp320 = _tmp178 + _tmp179;
    const double _tmp321 = 4*_tmp5;
    const double _tmp322 = _tmp321*_tmp7 + 1;
    const double _tmp323 = 4*_tmp7;
    const double _tmp324 = _tmp296*_tmp321 + _tmp297*_tmp323;
    const double _tmp325 = _tmp1*_tmp324 + _tmp296 + _tmp297 + _tmp298*_tmp322;
    const double _tmp326 = 2*_tmp297;
    const double _tmp327 = 2*_tmp5;
    const double _tmp328 = 4*_tmp297;
    const double _tmp329 = _tmp1*(_tmp296*_tmp328 + _tmp327 + 2*_tmp7) + _tmp298*_tmp324 + _tmp327*_tmp7;
    const double _tmp330 = _tmp329 + 1;
    const double _tmp187 = _tmp176 + _tmp177 + _tmp178*_tmp7 + _tmp180*_tmp316 + _tmp181*_tmp317 + _tmp183*(_tmp296 + _tmp297) + _tmp184*_tmp319 + _tmp185*_tmp299 - _tmp299*_tmp325 + 4*_tmp45*_tmp69 + 4*_tmp47*_tmp65 + _tmp5*(4*_tmp186 + _tmp320) + _tmp71*(_tmp16 + 4*_tmp40) + _tmp9*(-_tmp1*_tmp322 - _tmp16*_tmp330 - _tmp296*_tmp326 - _tmp298*(2*_tmp296 + _tmp326) - _tmp5 - _tmp7 + 1);
    const double _tmp188 = (83427634273.0/2500000000000.0)*wrist_2_dot;
    const double _tmp189 = _tmp86*shoulder_pan_dot;
    const double _tmp190 = 2*_tmp71;
    const double _tmp191 = _tmp10*_tmp299;
    const double _tmp192 = 2*_tmp299;
    const double _tmp193 = 2*_tmp191;
    const double _tmp194 = 8*_tmp5;
    const double _tmp331 = _tmp1 + _tmp7;
    const double _tmp332 = _tmp184 + _tmp190;
    const double _tmp195 = _tmp182 + _tmp191*(_tmp331 + 4*_tmp38 + _tmp5) + _tmp192*_tmp318 + _tmp193*_tmp319 + _tmp296*(_tmp176*_tmp194 + _tmp178 + _tmp332) + _tmp297*(_tmp184 + 8*_tmp186 + _tmp320 + 2*_tmp64) + _tmp298*(_tmp177*_tmp194 + _tmp179 + _tmp332) - _tmp299*(_tmp10*_tmp330 + _tmp329) + _tmp73 + _tmp75*(4*_tmp18 + 1) + _tmp9*(-_tmp16*(_tmp1*(4*_tmp296 + _tmp328) + _tmp298*(8*_tmp296*_tmp297 + _tmp321 + _tmp323) + _tmp324) + _tmp185 - _tmp325);
    const double _tmp196 = shoulder_pan_dot*wrist_3_dot;
    const double _tmp197 = 139521246075*_tmp4;
    const double _tmp198 = 279042492150*_tmp4;
    const double _tmp199 = _tmp26*_tmp29;
    const double _tmp200 = _tmp2*_tmp296;
    const double _tmp201 = _tmp298*_tmp7;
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
    const double _tmp213 = _tmp298*_tmp314;
    const double _tmp214 = _tmp296*_tmp314;
    const double _tmp215 = _tmp297*_tmp314;
    const double _tmp216 = 333710537092*_tmp10;
    const double _tmp217 = 8592446550810*_tmp297;
    const double _tmp218 = 8592446550810*_tmp5;
    const double _tmp219 = _tmp18*_tmp297;
    const double _tmp220 = 17184893101620*_tmp5;
    const double _tmp221 = 667421074184*_tmp10;
    const double _tmp222 = _tmp221*_tmp43;
    const double _tmp223 = _tmp221*_tmp297;
    const double _tmp224 = _tmp1*_tmp223;
    const double _tmp225 = 667421074184*_tmp299;
    const double _tmp226 = _tmp201*_tmp221;
    const double _tmp227 = _tmp223*_tmp7;
    const double _tmp228 = _tmp221*_tmp5;
    const double _tmp229 = _tmp228*_tmp298;
    const double _tmp230 = _tmp228*_tmp296;
    const double _tmp231 = 667421074184*_tmp16;
    const double _tmp232 = _tmp231*_tmp297;
    const double _tmp233 = _tmp231*_tmp5;
    const double _tmp234 = 1334842148368*_tmp16;
    const double _tmp235 = _tmp219*_tmp234;
    const double _tmp236 = _tmp234*_tmp5;
    const double _tmp237 = _tmp236*_tmp43;
    const double _tmp238 = _tmp201*_tmp236;
    const double _tmp239 = 1334842148368*_tmp10;
    const double _tmp240 = 1334842148368*_tmp65;
    const double _tmp241 = _tmp239*_tmp5;
    const double _tmp242 = _tmp299*_tmp40;
    const double _tmp243 = 1334842148368*_tmp9;
    const double _tmp244 = _tmp299*_tmp45;
    const double _tmp245 = _tmp234*_tmp78;
    const double _tmp333 = _tmp217 + _tmp232;
    const double _tmp334 = _tmp239 - 17184893101620;
    const double _tmp335 = -_tmp220 + _tmp231 + _tmp241;
    const double _tmp246 = _tmp1*_tmp333 + _tmp10*(-_tmp213 - _tmp214 - _tmp215 - _tmp235 - _tmp237 - _tmp238 + _tmp245) + _tmp155*_tmp299 + _tmp16*(_tmp222 + _tmp224 + _tmp226 + _tmp227 + _tmp229 + _tmp230) - _tmp197 + _tmp201*_tmp335 - _tmp213 - _tmp214 - _tmp215 + _tmp216*(_tmp296 + _tmp316) + _tmp218*_tmp317 + _tmp219*_tmp334 - _tmp222 - _tmp224 - _tmp225*(_tmp65 + _tmp69 + _tmp71) - _tmp226 - _tmp227 - _tmp229 - _tmp230 + _tmp233*_tmp317 - _tmp235 - _tmp237 - _tmp238 + _tmp240*(_tmp73 + _tmp75) + _tmp242*(-_tmp243 + 2669684296736*_tmp71) + _tmp244*(-_tmp243 + 2669684296736*_tmp69) + _tmp245 + _tmp297*(2669684296736*_tmp64*_tmp65 - 4296223275405) + _tmp333*_tmp7 - _tmp334*_tmp78 + _tmp335*_tmp43 - 2669684296736*_tmp5*_tmp74 - 1334842148368*_tmp55*_tmp67 + 1334842148368*_tmp76;
    const double _tmp247 = -_tmp207*_tmp7 + 151170247500*_tmp208 + 151170247500*_tmp210 + 151170247500*_tmp211 + _tmp246;
    const double _tmp248 = -_tmp18*_tmp198 + _tmp197*_tmp331 - 139521246075*_tmp199 - 139521246075*_tmp200 + 8592446550810*_tmp201 + 279042492150*_tmp202 + 279042492150*_tmp204 + 279042492150*_tmp205 + _tmp247 - 4296223275405*_tmp296 - 4296223275405*_tmp298 + 8592446550810*_tmp43;
    const double _tmp249 = shoulder_pan_dot*wrist_1_dot;
    const double _tmp250 = 13589453837500*_tmp26;
    const double _tmp251 = -558084984300*_tmp18*_tmp4 + _tmp198*_tmp331 - 279042492150*_tmp199 - 279042492150*_tmp200 - 15069831516180*_tmp201 + 558084984300*_tmp202 + 558084984300*_tmp204 + 558084984300*_tmp205 + 7534915758090*_tmp298 - 15069831516180*_tmp43;
    const double _tmp252 = -13589453837500*_tmp209 + _tmp247 - _tmp250*_tmp7 + _tmp251 + 7534915758090*_tmp296;
    const double _tmp336 = _tmp2*_tmp26;
    const double _tmp253 = -27178907675000*_tmp203 - 302340495000*_tmp206*_tmp7 + _tmp207 + 302340495000*_tmp208 - 27178907675000*_tmp209 + 302340495000*_tmp210 + 302340495000*_tmp211 + _tmp246 + _tmp250 + _tmp251 - 27565475010110*_tmp296 - 151170247500*_tmp336;
    const double _tmp254 = 319751855*_tmp26;
    const double _tmp255 = _tmp25*_tmp254 + 3556947*_tmp44 - 319751855*_tmp84 - 3556947*_tmp85 + 3556947*_tmp89 + 3556947*_tmp90;
    const double _tmp256 = (1.0/200000000.0)*g;
    const double _tmp257 = (shoulder_pan_dot*shoulder_pan_dot);
    const double _tmp258 = (1.0/20000000000000.0)*_tmp257;
    const double _tmp259 = 3556947*_tmp206 + _tmp254 - 3556947*_tmp336;
    const double _tmp261 = 1700*_tmp206 - 1700*_tmp336 + 1569*_tmp4;
    const double _tmp263 = elbow_dot*shoulder_lift_dot;
    const double _tmp264 = elbow_dot*wrist_1_dot;
    const double _tmp265 = -3556947.0/400000000000.0*_tmp261;
    const double _tmp266 = shoulder_lift_dot*wrist_1_dot;
    const double _tmp337 = _tmp132 + _tmp133 + _tmp134 - _tmp135;
    const double _tmp267 = _tmp149 + _tmp337*_tmp9 - 633105000000*_tmp44 + 633105000000*_tmp85 - 633105000000*_tmp89 - 633105000000*_tmp90;
    const double _tmp268 = _tmp142*shoulder_pan_dot;
    const double _tmp269 = 84555000000*_tmp2;
    const double _tmp270 = 84555000000*_tmp4;
    const double _tmp271 = _tmp126 - _tmp269*_tmp303 - _tmp270*_tmp307;
    const double _tmp272 = (1.0/2500000000000.0)*_tmp196;
    const double _tmp273 = _tmp16 - 1;
    const double _tmp274 = -_tmp188*_tmp273;
    const double _tmp275 = _tmp10 - 1;
    const double _tmp276 = _tmp299*wrist_3_dot;
    const double _tmp277 = -83427634273.0/2500000000000.0*_tmp275*_tmp276;
    const double _tmp278 = _tmp274*_tmp87;
    const double _tmp338 = shoulder_lift_dot + wrist_1_dot;
    const double _tmp339 = _tmp338 + elbow_dot;
    const double _tmp279 = _tmp267*_tmp268 + _tmp277*_tmp339 + _tmp278*_tmp338 + _tmp86*(_tmp143*(_tmp121 - 84555000000) + _tmp271*_tmp272) + _tmp9*(_tmp117 + _tmp118*_tmp274);
    const double _tmp280 = (5580849843.0/800000000000.0)*_tmp4;
    const double _tmp281 = _tmp121 + 1127365727;
    const double _tmp282 = _tmp127*_tmp281;
    const double _tmp283 = _tmp282*_tmp86;
    const double _tmp284 = (83427634273.0/2500000000000.0)*_tmp273*_tmp87;
    const double _tmp285 = _tmp273*_tmp88;
    const double _tmp286 = 1127365727*_tmp9;
    const double _tmp287 = -_tmp132 - _tmp133 - _tmp134 + _tmp135 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + _tmp286*_tmp306;
    const double _tmp288 = -1.0/2500000000000.0*_tmp267;
    const double _tmp289 = _tmp288*shoulder_pan_dot;
    const double _tmp290 = (83427634273.0/5000000000000.0)*_tmp257;
    const double _tmp291 = _tmp142*_tmp281;
    const double _tmp292 = _tmp291*_tmp86;
    const double _tmp293 = _tmp275*_tmp54;
    const double _tmp294 = _tmp275*_tmp91;
    const double _tmp295 = -1.0/2500000000000.0*_tmp271;
    const double _tmp340 = _tmp24 - 753491575809.0/1000000000000.0;
    const double _tmp341 = _tmp17 + _tmp3 + _tmp37 - _tmp8;
    const double _tmp342 = _tmp264 + _tmp266;
    const double _tmp343 = _tmp263 + _tmp342;
    const double _tmp344 = _tmp171 + _tmp174 + _tmp175;
    /* Outputs */
    double _blk_Mr[36] = {0.0};
    _blk_Mr[0] = _tmp1*(_tmp341 - 753491575809.0/2000000000000.0) + _tmp10*(-_tmp20 - _tmp22 - _tmp23 + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62) - _tmp12 - _tmp13 - _tmp14 + _tmp16*(_tmp12 + _tmp13 + _tmp14 + _tmp41 + _tmp42) - _tmp18*_tmp340 - _tmp20 - _tmp22 - _tmp23 + _tmp28*((60468099.0/4000000000.0)*_tmp2 - 1087156307.0/800000000.0) + _tmp296*(_tmp35 - 83427634273.0/625000000000.0*_tmp65*_tmp75) - 83427634273.0/625000000000.0*_tmp297*_tmp74 - 83427634273.0/625000000000.0*_tmp298*_tmp76 + (83427634273.0/625000000000.0)*_tmp299*_tmp78*_tmp9 - _tmp3 + _tmp300 + (5580849843.0/400000000000.0)*_tmp33 + _tmp340*_tmp40 + _tmp36*(_tmp18 - _tmp319) + (859244655081.0/1000000000000.0)*_tmp38 - 5580849843.0/200000000000.0*_tmp4*_tmp43 - _tmp42 - 60468099.0/4000000000.0*_tmp44*_tmp6 + (859244655081.0/2000000000000.0)*_tmp45 + (859244655081.0/2000000000000.0)*_tmp47 - 859244655081.0/1000000000000.0*_tmp48 - 859244655081.0/1000000000000.0*_tmp49 + _tmp5*(_tmp17 + 859244655081.0/4000000000000.0) - 859244655081.0/1000000000000.0*_tmp50 - _tmp54*(_tmp316*_tmp9 + _tmp55) + _tmp56 + _tmp57 + _tmp58 - _tmp60 - _tmp61 - _tmp62 + _tmp63*(_tmp48 + _tmp49 + _tmp50) + _tmp64*(_tmp66 + _tmp72) + _tmp67*(_tmp66 + _tmp70) + _tmp68*(_tmp70 + _tmp72) + _tmp7*((1087156307.0/800000000.0)*_tmp0 - _tmp30 - _tmp32 - 5580849843.0/200000000000.0*_tmp33 + _tmp341 + 2756547501011.0/2000000000000.0) + 20623041469853.0/20000000000000.0;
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
    _blk_Mr[15] = -_tmp113;
    _blk_Mr[16] = _tmp92;
    _blk_Mr[17] = _tmp115;
    _blk_Mr[18] = _tmp96;
    _blk_Mr[19] = _tmp114;
    _blk_Mr[20] = -_tmp113;
    _blk_Mr[21] = -_tmp17 - _tmp300 + 1031403344919.0/4000000000000.0;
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
    _blk_Vr[0] = _tmp106*_tmp117 + _tmp118*_tmp128 + _tmp129*_tmp338 + _tmp143*(-_tmp130*_tmp305 - _tmp138 + _tmp139 + _tmp140 + _tmp141 + 84555000000*_tmp2*_tmp25*_tmp26*_tmp9 - _tmp337) + _tmp150*_tmp339 + _tmp151*(_tmp169 + _tmp173*shoulder_lift_dot + _tmp252*shoulder_pan_dot) - 1.0/20000000000000.0*_tmp167*_tmp171 + _tmp170*(_tmp169 + _tmp253*shoulder_pan_dot) + (1.0/20000000000000.0)*_tmp173*_tmp174 + (1.0/20000000000000.0)*_tmp175*(_tmp162*_tmp305 + _tmp164*_tmp302 + _tmp165*_tmp301 - _tmp172 - _tmp315 + 8169984177500*_tmp6 + _tmp84*(_tmp157 + 1542852382325) + 38824076505*_tmp85) - _tmp187*_tmp188*_tmp189 - 83427634273.0/2500000000000.0*_tmp195*_tmp196 + (1.0/10000000000000.0)*_tmp248*_tmp249;
    _blk_Vr[1] = -3556947.0/800000000000.0*_tmp171*_tmp261 - _tmp253*_tmp258 + _tmp256*(_tmp255 - 886584500*_tmp6) - _tmp259*((17.0/8000000000.0)*_tmp174 + (17.0/4000000000.0)*_tmp263) + _tmp265*_tmp342 + _tmp279;
    _blk_Vr[2] = -_tmp171*_tmp280 + (17.0/8000000000.0)*_tmp175*_tmp259 - _tmp252*_tmp258 + _tmp255*_tmp256 + _tmp279 - _tmp342*_tmp35;
    _blk_Vr[3] = (3556947.0/200000000.0)*_tmp105*g + _tmp174*_tmp280 + (3556947.0/800000000000.0)*_tmp175*_tmp261 - _tmp248*_tmp258 + _tmp263*_tmp35 + _tmp279;
    _blk_Vr[4] = _tmp118*_tmp282 + _tmp187*_tmp290*_tmp86 - _tmp188*_tmp276 + _tmp249*_tmp288 + _tmp272*_tmp287 + _tmp283*_tmp338 + _tmp284*_tmp343 + _tmp285*_tmp344 + _tmp289*(elbow_dot + shoulder_lift_dot);
    _blk_Vr[5] = _tmp117 - _tmp118*_tmp291 + _tmp195*_tmp290 - _tmp268*_tmp287 - _tmp292*_tmp338 + _tmp293*_tmp343 + _tmp294*_tmp344 + _tmp295*(_tmp118*shoulder_pan_dot + _tmp189*shoulder_lift_dot + _tmp249*_tmp86);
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
    /* Total ops: 1066 */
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
    1, {6, 1}, 6, 1066,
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
    /* Intermediate terms (9) */
    const double _tmp0 = nhgen_sin(shoulder_lift);
    const double _tmp1 = nhgen_cos(shoulder_lift);
    const double _tmp2 = nhgen_sin(elbow);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = nhgen_cos(elbow);
    const double _tmp5 = _tmp0*_tmp4;
    const double _tmp6 = 177847350*nhgen_cos(wrist_1);
    const double _tmp7 = 177847350*nhgen_sin(wrist_1);
    const double _tmp8 = _tmp7 - 15987592750;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/10000000000.0)*g*(_tmp0*(_tmp2*_tmp6 - 44329225000) - _tmp1*_tmp4*_tmp6 + _tmp3*_tmp8 + _tmp5*_tmp8 + 15151591301);
    /* Total ops: 24 */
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
    0, {1, 1}, 1, 24,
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
