// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/spatial_mm.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:f59e3d6814c2c89f1b2813060f24b891dfe9f7fd5e83f0fa62890fe2c94d9c76
// content:  sha256:7730783e5e7f49df2eb23e9e3d7db9c66cfb7d983f8b1d1ac88f9972c5783a12
/* Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm: C99 kernels.
 *
 * Source: derive/models/spatial_mm.py (issue 18); the platform of paper 001's DDMM.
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
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    /* Intermediate terms (41) */
    const double _tmp0 = m0 + m1 + m2 + mt;
    const double _tmp1 = phi + th1;
    const double _tmp2 = nhgen_sin(_tmp1);
    const double _tmp3 = th2 + th3;
    const double _tmp4 = nhgen_cos(_tmp3);
    const double _tmp5 = lc2*m2;
    const double _tmp6 = _tmp4*_tmp5;
    const double _tmp7 = nhgen_cos(th2);
    const double _tmp8 = l1*m2;
    const double _tmp9 = _tmp8 + lc1*m1;
    const double _tmp10 = _tmp7*_tmp9;
    const double _tmp11 = _tmp10*_tmp2 + _tmp2*_tmp6;
    const double _tmp12 = -_tmp11 + l*m0*nhgen_sin(phi);
    const double _tmp13 = -_tmp11;
    const double _tmp14 = nhgen_cos(_tmp1);
    const double _tmp15 = nhgen_sin(_tmp3);
    const double _tmp16 = _tmp15*_tmp5;
    const double _tmp17 = _tmp14*_tmp16;
    const double _tmp18 = nhgen_sin(th2);
    const double _tmp19 = _tmp18*_tmp9;
    const double _tmp20 = -_tmp14*_tmp19 - _tmp17;
    const double _tmp21 = -_tmp17;
    const double _tmp22 = _tmp10*_tmp14 + _tmp14*_tmp6;
    const double _tmp23 = _tmp22 - l*m0*nhgen_cos(phi);
    const double _tmp24 = _tmp16*_tmp2;
    const double _tmp25 = -_tmp19*_tmp2 - _tmp24;
    const double _tmp26 = -_tmp24;
    const double _tmp27 = 2*th2;
    const double _tmp28 = (l1*l1)*m2;
    const double _tmp29 = (lc1*lc1)*m1;
    const double _tmp30 = (lc2*lc2)*m2;
    const double _tmp31 = _tmp8*lc2;
    const double _tmp32 = _tmp31*nhgen_cos(th3);
    const double _tmp33 = _tmp27 + 2*th3;
    const double _tmp34 = _tmp28 + _tmp29;
    const double _tmp35 = (1.0/2.0)*I1_xx + I1_xz*nhgen_sin(_tmp27) + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + I2_xz*nhgen_sin(_tmp33) + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp28 + (1.0/2.0)*_tmp29 + (1.0/2.0)*_tmp30 + _tmp31*nhgen_cos(_tmp27 + th3) + _tmp32 + (1.0/2.0)*(-I1_xx + I1_zz + _tmp34)*nhgen_cos(_tmp27) + (1.0/2.0)*(-I2_xx + I2_zz + _tmp30)*nhgen_cos(_tmp33);
    const double _tmp36 = I2_xy*_tmp15 + I2_yz*_tmp4;
    const double _tmp37 = -I1_xy*_tmp18 - I1_yz*_tmp7 - _tmp36;
    const double _tmp38 = -_tmp36;
    const double _tmp39 = I2_yy + _tmp30;
    const double _tmp40 = _tmp32 + _tmp39;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp12;
    _blk_out[3] = _tmp13;
    _blk_out[4] = _tmp20;
    _blk_out[5] = _tmp21;
    _blk_out[7] = _tmp0;
    _blk_out[8] = _tmp23;
    _blk_out[9] = _tmp22;
    _blk_out[10] = _tmp25;
    _blk_out[11] = _tmp26;
    _blk_out[12] = _tmp12;
    _blk_out[13] = _tmp23;
    _blk_out[14] = I0_zz + _tmp35 + (l*l)*m0;
    _blk_out[15] = _tmp35;
    _blk_out[16] = _tmp37;
    _blk_out[17] = _tmp38;
    _blk_out[18] = _tmp13;
    _blk_out[19] = _tmp22;
    _blk_out[20] = _tmp35;
    _blk_out[21] = _tmp35;
    _blk_out[22] = _tmp37;
    _blk_out[23] = _tmp38;
    _blk_out[24] = _tmp20;
    _blk_out[25] = _tmp25;
    _blk_out[26] = _tmp37;
    _blk_out[27] = _tmp37;
    _blk_out[28] = I1_yy + 2*_tmp32 + _tmp34 + _tmp39;
    _blk_out[29] = _tmp40;
    _blk_out[30] = _tmp21;
    _blk_out[31] = _tmp26;
    _blk_out[32] = _tmp38;
    _blk_out[33] = _tmp38;
    _blk_out[34] = _tmp40;
    _blk_out[35] = _tmp39;
    /* Total ops: 113 */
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

void spatial_mm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void spatial_mm_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 6, out);
}

void spatial_mm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[36 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 36; ++j)
                out[(i0 + l) * 36 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {6, 6}, 36, 113,
};

const nhgen_kernel_meta *spatial_mm_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double phi_dot = _qd[2 * _ld];
    const double th1_dot = _qd[3 * _ld];
    const double th2_dot = _qd[4 * _ld];
    const double th3_dot = _qd[5 * _ld];
    const double m0 = _p[0 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    /* Intermediate terms (40) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = nhgen_sin(_tmp0);
    const double _tmp3 = th2 + th3;
    const double _tmp4 = nhgen_sin(_tmp3);
    const double _tmp9 = nhgen_cos(_tmp0);
    const double _tmp10 = nhgen_cos(_tmp3);
    const double _tmp15 = (th3_dot*th3_dot);
    const double _tmp16 = nhgen_cos(th2);
    const double _tmp72 = l1*m2;
    const double _tmp18 = _tmp72 + lc1*m1;
    const double _tmp73 = lc2*m2;
    const double _tmp74 = _tmp10*_tmp73;
    const double _tmp54 = _tmp16*_tmp18 + _tmp74;
    const double _tmp24 = nhgen_sin(th2);
    const double _tmp75 = _tmp4*_tmp73;
    const double _tmp76 = 2*th2_dot;
    const double _tmp25 = _tmp76*(_tmp18*_tmp24 + _tmp75);
    const double _tmp27 = (th1_dot*th1_dot);
    const double _tmp28 = (th2_dot*th2_dot);
    const double _tmp29 = (phi_dot*phi_dot);
    const double _tmp33 = I2_xy*_tmp10 - I2_yz*_tmp4;
    const double _tmp77 = 2*th2;
    const double _tmp36 = _tmp77 + 2*th3;
    const double _tmp41 = nhgen_sin(_tmp36);
    const double _tmp42 = -I2_xx + I2_zz + (lc2*lc2)*m2;
    const double _tmp71 = -2*I2_xz*nhgen_cos(_tmp36) + _tmp41*_tmp42;
    const double _tmp78 = _tmp72*lc2;
    const double _tmp79 = 2*_tmp78;
    const double _tmp80 = _tmp16*_tmp4*_tmp79 + _tmp71;
    const double _tmp43 = -_tmp80*th3_dot;
    const double _tmp45 = -2*I1_xz*nhgen_cos(_tmp77) + _tmp71 + _tmp79*nhgen_sin(_tmp77 + th3) + (-I1_xx + I1_zz + (l1*l1)*m2 + (lc1*lc1)*m1)*nhgen_sin(_tmp77);
    const double _tmp63 = phi_dot + th1_dot;
    const double _tmp81 = 2*th3_dot;
    const double _tmp47 = -_tmp15*_tmp33 + _tmp28*(-I1_xy*_tmp16 + I1_yz*_tmp24 - _tmp33) + _tmp43*_tmp63 - th2_dot*(_tmp33*_tmp81 + _tmp45*_tmp63);
    const double _tmp65 = _tmp63*(_tmp25 + _tmp75*_tmp81);
    const double _tmp66 = _tmp27 + 2*phi_dot*th1_dot;
    const double _tmp67 = _tmp15 + _tmp76*th3_dot;
    const double _tmp68 = _tmp54*(_tmp28 + _tmp66) + _tmp67*_tmp74;
    const double _tmp69 = (1.0/2.0)*_tmp29 + (1.0/2.0)*_tmp66;
    const double _tmp82 = _tmp78*nhgen_sin(th3);
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp1*_tmp65 + _tmp29*(-_tmp54*_tmp9 + l*m0*nhgen_cos(phi)) - _tmp68*_tmp9;
    _blk_out[1] = -_tmp1*_tmp68 + _tmp29*(-_tmp1*_tmp54 + l*m0*nhgen_sin(phi)) - _tmp65*_tmp9;
    _blk_out[2] = _tmp47;
    _blk_out[3] = _tmp47;
    _blk_out[4] = _tmp45*_tmp69 - _tmp67*_tmp82;
    _blk_out[5] = _tmp28*_tmp82 + _tmp69*_tmp80;
    /* Total ops: 124 */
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

void spatial_mm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void spatial_mm_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 6, in + 12, out);
}

void spatial_mm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_qd[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"qd", 6, "x_F_dot,y_F_dot,phi_dot,th1_dot,th2_dot,th3_dot", "generalized velocities"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {6, 1}, 6, 124,
};

const nhgen_kernel_meta *spatial_mm_bias_meta(void)
{
    return &bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * input_matrix: input matrix E(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_input_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = (1.0/r);
    const double _tmp1 = _tmp0*nhgen_cos(phi);
    const double _tmp2 = _tmp0*nhgen_sin(phi);
    const double _tmp3 = (1.0/2.0)*_tmp0*b;
    /* Outputs */
    double _blk_out[30] = {0.0};
    _blk_out[0] = _tmp1;
    _blk_out[1] = _tmp1;
    _blk_out[5] = _tmp2;
    _blk_out[6] = _tmp2;
    _blk_out[10] = -_tmp3;
    _blk_out[11] = _tmp3;
    _blk_out[17] = 1;
    _blk_out[23] = 1;
    _blk_out[29] = 1;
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

void spatial_mm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void spatial_mm_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 6, out);
}

void spatial_mm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[30 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 30; ++j)
                out[(i0 + l) * 30 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {6, 5}, 30, 8,
};

const nhgen_kernel_meta *spatial_mm_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_matrix: constraint matrix A(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double l = _p[29 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = nhgen_sin(phi);
    _blk_out[1] = -nhgen_cos(phi);
    _blk_out[2] = l;
    /* Total ops: 3 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void spatial_mm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void spatial_mm_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 6, out);
}

void spatial_mm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_matrix_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {1, 6}, 6, 3,
};

const nhgen_kernel_meta *spatial_mm_constraint_matrix_meta(void)
{
    return &constraint_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_residual: constraint residual A(q) q'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_residual(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double x_F_dot = _qd[0 * _ld];
    const double y_F_dot = _qd[1 * _ld];
    const double phi_dot = _qd[2 * _ld];
    const double l = _p[29 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = l*phi_dot + x_F_dot*nhgen_sin(phi) - y_F_dot*nhgen_cos(phi);
    /* Total ops: 7 */
    _out[0 * _ld] = _blk_out[0];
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

void spatial_mm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void spatial_mm_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 6, in + 12, out);
}

void spatial_mm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_qd[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_residual(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_residual_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"qd", 6, "x_F_dot,y_F_dot,phi_dot,th1_dot,th2_dot,th3_dot", "generalized velocities"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {1, 1}, 1, 7,
};

const nhgen_kernel_meta *spatial_mm_constraint_residual_meta(void)
{
    return &constraint_residual_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (9) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = r/b;
    const double _tmp5 = _tmp4*l;
    const double _tmp6 = _tmp3*_tmp5;
    const double _tmp7 = _tmp1*_tmp3;
    const double _tmp8 = _tmp0*_tmp5;
    /* Outputs */
    double _blk_out[30] = {0.0};
    _blk_out[0] = _tmp2 + _tmp6;
    _blk_out[1] = _tmp2 - _tmp6;
    _blk_out[5] = _tmp7 - _tmp8;
    _blk_out[6] = _tmp7 + _tmp8;
    _blk_out[10] = -_tmp4;
    _blk_out[11] = _tmp4;
    _blk_out[17] = 1;
    _blk_out[23] = 1;
    _blk_out[29] = 1;
    /* Total ops: 14 */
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

void spatial_mm_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void spatial_mm_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 6, out);
}

void spatial_mm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[30 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 30; ++j)
                out[(i0 + l) * 30 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {6, 5}, 30, 14,
};

const nhgen_kernel_meta *spatial_mm_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (69) */
    const double _tmp0 = nhgen_sin(th1);
    const double _tmp1 = nhgen_cos(th2);
    const double _tmp98 = l1*m2;
    const double _tmp3 = _tmp98 + lc1*m1;
    const double _tmp6 = (r*r);
    const double _tmp7 = (1.0/b);
    const double _tmp10 = th2 + th3;
    const double _tmp11 = nhgen_cos(_tmp10);
    const double _tmp16 = (1.0/(b*b));
    const double _tmp99 = m1 + m2 + mt;
    const double _tmp100 = (lc1*lc1)*m1;
    const double _tmp101 = (l1*l1);
    const double _tmp102 = (lc2*lc2);
    const double _tmp103 = (1.0/2.0)*m2;
    const double _tmp88 = (1.0/2.0)*I1_xx + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp100 + _tmp103*(_tmp101 + _tmp102);
    const double _tmp28 = _tmp16*(I0_zz + _tmp88 + _tmp99*(l*l));
    const double _tmp104 = _tmp102*m2;
    const double _tmp29 = -I2_xx + I2_zz + _tmp104;
    const double _tmp105 = 2*th2;
    const double _tmp31 = _tmp105 + 2*th3;
    const double _tmp32 = nhgen_cos(_tmp31);
    const double _tmp35 = _tmp100 + _tmp101*m2;
    const double _tmp36 = -I1_xx + I1_zz + _tmp35;
    const double _tmp37 = nhgen_cos(_tmp105);
    const double _tmp41 = nhgen_cos(th1);
    const double _tmp89 = I1_xz*nhgen_sin(_tmp105) + I2_xz*nhgen_sin(_tmp31);
    const double _tmp106 = lc2*m2;
    const double _tmp107 = _tmp1*_tmp3 + _tmp106*_tmp11;
    const double _tmp90 = _tmp107*_tmp41;
    const double _tmp108 = _tmp90*l;
    const double _tmp109 = _tmp98*lc2;
    const double _tmp110 = 2*_tmp1*_tmp109*_tmp11;
    const double _tmp48 = _tmp16*_tmp6*(2*_tmp108 + _tmp110 + _tmp89);
    const double _tmp111 = _tmp29*_tmp32;
    const double _tmp112 = _tmp36*_tmp37;
    const double _tmp91 = (1.0/2.0)*_tmp111 + (1.0/2.0)*_tmp112;
    const double _tmp113 = 4*_tmp28;
    const double _tmp123 = _tmp99 + m0;
    const double _tmp49 = _tmp48 + (1.0/4.0)*_tmp6*(_tmp113 + _tmp123 + 4*_tmp16*_tmp91);
    const double _tmp92 = -_tmp111 - _tmp112;
    const double _tmp52 = -_tmp48 + (1.0/4.0)*_tmp6*(-_tmp113 + _tmp123 + 2*_tmp16*_tmp92);
    const double _tmp93 = _tmp88 + _tmp89;
    const double _tmp114 = _tmp7*r;
    const double _tmp59 = _tmp114*(_tmp108 + _tmp110 + _tmp93);
    const double _tmp115 = _tmp0*_tmp107;
    const double _tmp116 = (1.0/2.0)*r;
    const double _tmp94 = _tmp115*_tmp116;
    const double _tmp60 = -_tmp59 + (1.0/2.0)*_tmp7*_tmp92*r - _tmp94;
    const double _tmp62 = nhgen_sin(th2);
    const double _tmp65 = nhgen_sin(_tmp10);
    const double _tmp95 = I2_xy*_tmp65 + I2_yz*_tmp11;
    const double _tmp117 = _tmp0*l;
    const double _tmp71 = _tmp114*(_tmp106*_tmp117*_tmp65 + _tmp95);
    const double _tmp118 = _tmp103*_tmp41*_tmp65*lc2*r;
    const double _tmp72 = -_tmp118 + _tmp71;
    const double _tmp96 = I1_xy*_tmp62 + I1_yz*_tmp1;
    const double _tmp119 = _tmp3*_tmp62;
    const double _tmp75 = _tmp114*(_tmp117*_tmp119 + _tmp96);
    const double _tmp120 = _tmp116*_tmp119*_tmp41;
    const double _tmp76 = -_tmp120 + _tmp72 + _tmp75;
    const double _tmp77 = _tmp114*_tmp91 + _tmp59 - _tmp94;
    const double _tmp78 = _tmp118 + _tmp71;
    const double _tmp79 = -_tmp120 - _tmp75 - _tmp78;
    const double _tmp83 = -_tmp95 - _tmp96;
    const double _tmp85 = I2_yy + _tmp104;
    const double _tmp121 = nhgen_cos(th3);
    const double _tmp122 = _tmp109*_tmp121;
    const double _tmp86 = _tmp122 + _tmp85;
    const double _tmp97 = _tmp115*_tmp6*_tmp7;
    /* Outputs */
    double _blk_out[25] = {0.0};
    _blk_out[0] = _tmp49 + _tmp97;
    _blk_out[1] = _tmp52;
    _blk_out[2] = _tmp60;
    _blk_out[3] = _tmp76;
    _blk_out[4] = _tmp72;
    _blk_out[5] = _tmp52;
    _blk_out[6] = _tmp49 - _tmp97;
    _blk_out[7] = _tmp77;
    _blk_out[8] = _tmp79;
    _blk_out[9] = -_tmp78;
    _blk_out[10] = _tmp60;
    _blk_out[11] = _tmp77;
    _blk_out[12] = _tmp109*(_tmp121 + nhgen_cos(_tmp105 + th3)) + _tmp91 + _tmp93;
    _blk_out[13] = _tmp83;
    _blk_out[14] = -_tmp95;
    _blk_out[15] = _tmp76;
    _blk_out[16] = _tmp79;
    _blk_out[17] = _tmp83;
    _blk_out[18] = I1_yy + 2*_tmp122 + _tmp35 + _tmp85;
    _blk_out[19] = _tmp86;
    _blk_out[20] = _tmp72;
    _blk_out[21] = -_tmp78;
    _blk_out[22] = -_tmp95;
    _blk_out[23] = _tmp86;
    _blk_out[24] = _tmp85;
    /* Total ops: 162 */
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

void spatial_mm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void spatial_mm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 6, out);
}

void spatial_mm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[25 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 25; ++j)
                out[(i0 + l) * 25 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {5, 5}, 25, 162,
};

const nhgen_kernel_meta *spatial_mm_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double mt = _p[5 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (108) */
    const double _tmp0 = nhgen_cos(th1);
    const double _tmp1 = th2 + th3;
    const double _tmp2 = nhgen_cos(_tmp1);
    const double _tmp6 = nhgen_sin(_tmp1);
    const double _tmp7 = (1.0/b);
    const double _tmp10 = nhgen_sin(th1);
    const double _tmp190 = I2_yz*_tmp6;
    const double _tmp191 = lc2*m2;
    const double _tmp192 = _tmp10*l;
    const double _tmp193 = 2*_tmp7;
    const double _tmp15 = _tmp193*(-_tmp190 + _tmp2*(I2_xy + _tmp191*_tmp192));
    const double _tmp194 = _tmp191*_tmp2;
    const double _tmp195 = _tmp0*_tmp194;
    const double _tmp16 = _tmp15 - _tmp195;
    const double _tmp18 = (th3_dot*th3_dot);
    const double _tmp20 = nhgen_cos(th2);
    const double _tmp196 = l1*m2;
    const double _tmp22 = _tmp196 + lc1*m1;
    const double _tmp197 = _tmp20*_tmp22;
    const double _tmp142 = _tmp194 + _tmp197;
    const double _tmp198 = _tmp192*_tmp193;
    const double _tmp199 = _tmp0 - _tmp198;
    const double _tmp27 = _tmp142*_tmp199;
    const double _tmp29 = (th1_dot*th1_dot);
    const double _tmp34 = (r*r);
    const double _tmp36 = (1.0/(b*b));
    const double _tmp37 = th1 - th2;
    const double _tmp39 = _tmp1 - th1;
    const double _tmp200 = _tmp22*nhgen_cos(_tmp37);
    const double _tmp201 = _tmp191*nhgen_cos(_tmp39);
    const double _tmp41 = _tmp200 + _tmp201;
    const double _tmp42 = th1 + th2;
    const double _tmp44 = _tmp1 + th1;
    const double _tmp202 = _tmp22*nhgen_cos(_tmp42);
    const double _tmp203 = _tmp191*nhgen_cos(_tmp44);
    const double _tmp46 = _tmp202 + _tmp203;
    const double _tmp204 = 2*l;
    const double _tmp47 = _tmp36*(_tmp204*(m1 + m2 + mt) + _tmp41 + _tmp46);
    const double _tmp51 = (theta_r_dot*theta_r_dot);
    const double _tmp205 = 2*th2;
    const double _tmp57 = _tmp205 + 2*th3;
    const double _tmp58 = nhgen_sin(_tmp57);
    const double _tmp59 = -I2_xx + I2_zz + (lc2*lc2)*m2;
    const double _tmp184 = -2*I2_xz*nhgen_cos(_tmp57) + _tmp58*_tmp59;
    const double _tmp206 = _tmp191*_tmp6;
    const double _tmp207 = _tmp0*_tmp204;
    const double _tmp155 = _tmp184 + _tmp206*_tmp207;
    const double _tmp208 = _tmp155*_tmp7;
    const double _tmp209 = _tmp10*_tmp206;
    const double _tmp69 = _tmp208 + _tmp209;
    const double _tmp71 = nhgen_sin(th2);
    const double _tmp156 = I1_xy*_tmp20 - I1_yz*_tmp71;
    const double _tmp74 = (th2_dot*th2_dot);
    const double _tmp77 = nhgen_sin(_tmp44);
    const double _tmp79 = nhgen_sin(_tmp39);
    const double _tmp157 = _tmp191*l*(_tmp77 + _tmp79);
    const double _tmp80 = _tmp193*(_tmp157 + _tmp184);
    const double _tmp81 = -_tmp203 + _tmp80;
    const double _tmp210 = _tmp196*lc2;
    const double _tmp83 = _tmp210*nhgen_sin(_tmp205 + th3);
    const double _tmp211 = _tmp210*nhgen_sin(th3);
    const double _tmp160 = _tmp211 + _tmp83;
    const double _tmp212 = _tmp160*_tmp193;
    const double _tmp86 = _tmp201 + _tmp212 + _tmp81;
    const double _tmp92 = nhgen_sin(_tmp205);
    const double _tmp93 = -I1_xx + I1_zz + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp103 = nhgen_sin(_tmp37);
    const double _tmp105 = nhgen_sin(_tmp42);
    const double _tmp161 = _tmp22*l*(-_tmp103 + _tmp105);
    const double _tmp162 = -2*I1_xz*nhgen_cos(_tmp205) + 2*_tmp83 + _tmp92*_tmp93;
    const double _tmp106 = _tmp193*(_tmp161 + _tmp162);
    const double _tmp107 = _tmp106 - _tmp202 + _tmp41 + _tmp81;
    const double _tmp109 = -_tmp15 - _tmp195;
    const double _tmp110 = _tmp0*_tmp142 + _tmp197*_tmp198;
    const double _tmp111 = _tmp110 + _tmp194*_tmp198;
    const double _tmp112 = (theta_l_dot*theta_l_dot);
    const double _tmp115 = -_tmp208 + _tmp209;
    const double _tmp116 = -_tmp201 + _tmp80;
    const double _tmp117 = _tmp116 + _tmp203 + _tmp212;
    const double _tmp119 = _tmp106 + _tmp116 - _tmp200 + _tmp46;
    const double _tmp121 = I2_xy*_tmp2 - _tmp190;
    const double _tmp127 = _tmp160 + _tmp184;
    const double _tmp129 = _tmp162 + _tmp184;
    const double _tmp164 = _tmp18 + 2*th2_dot*th3_dot;
    const double _tmp213 = 2*th1_dot;
    const double _tmp169 = _tmp107*th2_dot - _tmp213*_tmp27 + _tmp86*th3_dot;
    const double _tmp214 = _tmp22*_tmp71;
    const double _tmp176 = _tmp162 + _tmp207*_tmp214;
    const double _tmp177 = _tmp111*_tmp213 + _tmp117*th3_dot + _tmp119*th2_dot;
    const double _tmp189 = theta_l_dot - theta_r_dot;
    const double _tmp215 = (1.0/2.0)*_tmp164;
    const double _tmp216 = (1.0/2.0)*_tmp29;
    const double _tmp217 = (1.0/2.0)*_tmp7;
    const double _tmp218 = _tmp189*r;
    const double _tmp219 = _tmp217*_tmp218;
    const double _tmp234 = theta_l_dot*theta_r_dot;
    const double _tmp221 = (1.0/2.0)*_tmp34*_tmp47;
    const double _tmp222 = _tmp156*_tmp193;
    const double _tmp223 = (1.0/2.0)*_tmp74;
    const double _tmp224 = _tmp176*_tmp7;
    const double _tmp225 = _tmp10*_tmp214;
    const double _tmp226 = _tmp20*_tmp210*_tmp6;
    const double _tmp227 = _tmp193*_tmp226;
    const double _tmp228 = _tmp234*_tmp34*_tmp36;
    const double _tmp229 = _tmp129*th2_dot;
    const double _tmp230 = _tmp184 + 2*_tmp226;
    const double _tmp231 = 4*_tmp218*th1_dot;
    const double _tmp232 = (1.0/4.0)*_tmp7;
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = r*(_tmp16*_tmp215 - _tmp169*_tmp219 - _tmp216*_tmp27 + _tmp221*(_tmp234 - _tmp51) + _tmp223*(_tmp16 - _tmp197*_tmp199 + _tmp222) + th1_dot*(th2_dot*(_tmp224 + _tmp225 + _tmp69) + th3_dot*(_tmp227 + _tmp69)));
    _blk_out[1] = r*(_tmp109*_tmp215 - _tmp111*_tmp216 + _tmp177*_tmp219 + _tmp221*(-_tmp112 + _tmp234) + _tmp223*(-_tmp110 - _tmp15 - _tmp222) + th1_dot*(th2_dot*(_tmp115 - _tmp224 + _tmp225) + th3_dot*(_tmp115 - _tmp227)));
    _blk_out[2] = -_tmp10*_tmp142*_tmp204*_tmp228 - _tmp121*_tmp164 + _tmp217*(2*_tmp218*(_tmp127*th3_dot + _tmp229) + _tmp34*(_tmp111*_tmp51 - _tmp112*_tmp27)) + _tmp74*(-_tmp121 - _tmp156) + th1_dot*(-_tmp229 - _tmp230*th3_dot);
    _blk_out[3] = _tmp129*_tmp216 - _tmp164*_tmp211 - _tmp228*(_tmp129 + _tmp157 + _tmp161) + _tmp232*(-_tmp129*_tmp231 + _tmp34*(_tmp107*_tmp112 + _tmp119*_tmp51));
    _blk_out[4] = _tmp211*_tmp74 + _tmp216*_tmp230 - _tmp228*(_tmp127 + _tmp157) + _tmp232*(-_tmp127*_tmp231 + _tmp34*(_tmp112*_tmp86 + _tmp117*_tmp51));
    /* Total ops: 280 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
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

void spatial_mm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void spatial_mm_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 6, in + 11, out);
}

void spatial_mm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {5, 1}, 5, 280,
};

const nhgen_kernel_meta *spatial_mm_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (64) */
    const double _tmp78 = (lc2*lc2);
    const double _tmp105 = _tmp78*m2;
    const double _tmp1 = I2_yy + _tmp105;
    const double _tmp5 = th2 + th3;
    const double _tmp6 = nhgen_sin(_tmp5);
    const double _tmp8 = nhgen_cos(_tmp5);
    const double _tmp106 = I2_yz*_tmp8;
    const double _tmp10 = I2_xy*_tmp6 + _tmp106;
    const double _tmp11 = nhgen_sin(th2);
    const double _tmp13 = nhgen_cos(th2);
    const double _tmp107 = (lc1*lc1)*m1;
    const double _tmp17 = _tmp107 + (l1*l1)*m2;
    const double _tmp18 = nhgen_cos(th1);
    const double _tmp22 = (1.0/b);
    const double _tmp108 = l*nhgen_sin(th1);
    const double _tmp109 = lc2*m2;
    const double _tmp110 = 2*_tmp22;
    const double _tmp25 = _tmp110*(_tmp106 + _tmp6*(I2_xy + _tmp108*_tmp109));
    const double _tmp111 = _tmp109*_tmp18*_tmp6;
    const double _tmp26 = _tmp111 + _tmp25;
    const double _tmp29 = -_tmp111 + _tmp25;
    const double _tmp112 = l1*m2;
    const double _tmp31 = _tmp112 + lc1*m1;
    const double _tmp113 = I1_yz*_tmp13;
    const double _tmp34 = _tmp110*(_tmp11*(I1_xy + _tmp108*_tmp31) + _tmp113);
    const double _tmp114 = 2*th2;
    const double _tmp36 = _tmp114 + 2*th3;
    const double _tmp37 = I2_zz + _tmp105;
    const double _tmp38 = (-I2_xx + _tmp37)*nhgen_cos(_tmp36);
    const double _tmp39 = I1_zz + _tmp17;
    const double _tmp40 = (-I1_xx + _tmp39)*nhgen_cos(_tmp114);
    const double _tmp89 = I1_xx + I2_xx + 2*It_zz;
    const double _tmp43 = _tmp37 + _tmp39 + _tmp89;
    const double _tmp44 = th1 + th2;
    const double _tmp46 = th1 - th2;
    const double _tmp48 = _tmp5 + th1;
    const double _tmp50 = _tmp5 - th1;
    const double _tmp53 = nhgen_cos(_tmp44);
    const double _tmp56 = nhgen_cos(_tmp46);
    const double _tmp57 = nhgen_cos(_tmp48);
    const double _tmp60 = nhgen_cos(_tmp50);
    const double _tmp115 = _tmp112*lc2;
    const double _tmp61 = _tmp115*nhgen_cos(_tmp114 + th3);
    const double _tmp95 = _tmp109*(_tmp57 + _tmp60) + _tmp31*(_tmp53 + _tmp56);
    const double _tmp96 = 2*I1_xz*nhgen_sin(_tmp114) + 2*I2_xz*nhgen_sin(_tmp36) + _tmp38 + _tmp40;
    const double _tmp97 = _tmp43 + _tmp96;
    const double _tmp116 = 2*_tmp61;
    const double _tmp117 = lc2*nhgen_cos(th3);
    const double _tmp118 = 2*_tmp117;
    const double _tmp119 = _tmp112*_tmp118;
    const double _tmp62 = _tmp110*(_tmp116 + _tmp119 + _tmp95*l + _tmp97);
    const double _tmp65 = (r*r);
    const double _tmp66 = (1.0/(b*b));
    const double _tmp98 = m1 + m2 + mt;
    const double _tmp72 = 2*_tmp66*(2*I0_zz + I1_zz + I2_zz + _tmp107 + _tmp116 + _tmp89 + _tmp96 + 2*l*(_tmp95 + _tmp98*l) + m2*(_tmp78 + l1*(_tmp118 + l1)));
    const double _tmp99 = _tmp98 + m0;
    const double _tmp77 = _tmp72 + _tmp99;
    const double _tmp101 = _tmp31*(nhgen_sin(_tmp44) + nhgen_sin(_tmp46));
    const double _tmp102 = nhgen_sin(_tmp48) - nhgen_sin(_tmp50);
    const double _tmp120 = _tmp101 + _tmp102*_tmp109;
    const double _tmp121 = 2*th3_dot;
    const double _tmp122 = _tmp11*_tmp18*_tmp31;
    const double _tmp123 = 2*th2_dot;
    const double _tmp124 = _tmp110*_tmp120;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/2.0)*_tmp1*(th3_dot*th3_dot) + (1.0/8.0)*_tmp65*(theta_l_dot*(theta_l_dot*(_tmp124 + _tmp77) - 2*theta_r_dot*(_tmp72 - _tmp99)) + (theta_r_dot*theta_r_dot)*(-_tmp124 + _tmp77)) + (1.0/4.0)*r*(theta_l_dot*(_tmp121*_tmp29 + _tmp123*(-_tmp122 + _tmp29 + _tmp34) - th1_dot*(_tmp120 + _tmp62)) + theta_r_dot*(-_tmp121*_tmp26 - _tmp123*(_tmp122 + _tmp26 + _tmp34) + th1_dot*(-_tmp120 + _tmp62))) + (1.0/4.0)*th1_dot*(-4*_tmp10*th3_dot + th1_dot*(4*_tmp115*_tmp13*_tmp8 + _tmp97) - 4*th2_dot*(I1_xy*_tmp11 + _tmp10 + _tmp113)) + (1.0/2.0)*th2_dot*(_tmp121*(_tmp1 + _tmp112*_tmp117) + th2_dot*(I1_yy + _tmp1 + _tmp119 + _tmp17));
    /* Total ops: 200 */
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

void spatial_mm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void spatial_mm_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 6, in + 11, out);
}

void spatial_mm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 200,
};

const nhgen_kernel_meta *spatial_mm_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (145) */
    const double _tmp1 = nhgen_cos(th3);
    const double _tmp3 = nhgen_sin(th3);
    const double _tmp156 = I2_xz*_tmp3;
    const double _tmp6 = I2_xx*_tmp1 - _tmp156;
    const double _tmp9 = I2_xy*_tmp1 - I2_yz*_tmp3;
    const double _tmp11 = I2_xy*_tmp3 + I2_yz*_tmp1;
    const double _tmp12 = nhgen_cos(th2);
    const double _tmp13 = nhgen_sin(th2);
    const double _tmp25 = nhgen_cos(th1);
    const double _tmp27 = nhgen_sin(th1);
    const double _tmp37 = (l*l);
    const double _tmp40 = nhgen_cos(phi);
    const double _tmp41 = nhgen_sin(phi);
    const double _tmp50 = (1.0/b);
    const double _tmp157 = _tmp50*r;
    const double _tmp52 = _tmp157*(-theta_l_dot + theta_r_dot);
    const double _tmp53 = (theta_l_dot*theta_l_dot);
    const double _tmp54 = (theta_r_dot*theta_r_dot);
    const double _tmp113 = (r*r);
    const double _tmp56 = (1.0/(b*b));
    const double _tmp62 = (th2_dot*th2_dot);
    const double _tmp92 = (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt;
    const double _tmp158 = _tmp1*lc2;
    const double _tmp159 = l1*m2;
    const double _tmp10 = _tmp159*(2*_tmp158 + l1) + (lc1*lc1)*m1;
    const double _tmp160 = (lc2*lc2)*m2;
    const double _cr1 = I2_yy + _tmp160;
    const double _cr2 = I2_zz + _tmp160;
    const double _tmp161 = I2_xz*_tmp1;
    const double _tmp8 = -_cr2*_tmp3 + _tmp161;
    const double _cr3 = lc1*m1 + m2*(_tmp158 + l1);
    const double _tmp162 = _tmp13*_tmp3;
    const double _tmp163 = lc2*m2;
    const double _tmp14 = _cr3*_tmp12 - _tmp162*_tmp163;
    const double _tmp164 = _tmp12*_tmp3;
    const double _tmp18 = _cr3*_tmp13 + _tmp163*_tmp164;
    const double _cr5 = I1_xx + _tmp1*_tmp6 - _tmp3*_tmp8;
    const double _cr6 = I1_xy + _tmp9;
    const double _cr7 = I1_xz + _tmp1*_tmp8 + _tmp3*(-_tmp159*lc2 + _tmp6);
    const double _cr8 = I1_yy + _cr1 + _tmp10;
    const double _cr9 = I1_yz + _tmp11;
    const double _tmp24 = _cr6*_tmp13 + _cr9*_tmp12;
    const double _cr10 = I1_zz + _tmp1*(_cr2*_tmp1 + _tmp156) + _tmp10 + _tmp3*(I2_xx*_tmp3 + _tmp161);
    const double _cr18 = It_zz + _tmp12*(_cr10*_tmp12 + _cr7*_tmp13) + _tmp13*(_cr5*_tmp13 + _cr7*_tmp12);
    const double _tmp165 = _tmp14*_tmp25;
    const double _tmp166 = l*m0;
    const double _cr19 = _tmp165 - _tmp166;
    const double _tmp167 = _tmp14*_tmp27;
    const double _tmp168 = 2*_tmp50*l;
    const double _tmp169 = _cr19*_tmp168;
    const double _tmp170 = (1.0/2.0)*r;
    const double _tmp86 = -_tmp170*(_tmp167 + _tmp169);
    const double _tmp171 = (1.0/2.0)*_tmp113*_tmp50;
    const double _tmp95 = _tmp171*(-_tmp167 + _tmp169);
    const double _cr27 = I0_zz + _cr18 + _tmp37*m0;
    const double _tmp128 = _tmp56*(_cr27 + _tmp37*(m0 + m1 + m2 + mt));
    const double _tmp94 = _tmp113*(_tmp128 + _tmp92);
    const double _tmp96 = -_tmp113*(_tmp128 - _tmp92) + _tmp50*_tmp86*r - _tmp95;
    const double _cr39 = _cr1 + _tmp158*_tmp159;
    const double _tmp129 = _tmp1*_tmp13 + _tmp164;
    const double _cr45 = _tmp11*_tmp12 + _tmp13*_tmp9;
    const double _tmp172 = _tmp27*l;
    const double _tmp173 = _tmp129*_tmp163;
    const double _tmp103 = _tmp157*(_cr45 + _tmp172*_tmp173);
    const double _tmp174 = _tmp170*_tmp25;
    const double _tmp175 = _tmp173*_tmp174;
    const double _tmp104 = _tmp103 - _tmp175;
    const double _tmp107 = -_tmp103 - _tmp175;
    const double _tmp100 = _tmp157*(_tmp172*_tmp18 + _tmp24);
    const double _tmp176 = _tmp174*_tmp18;
    const double _tmp101 = _tmp100 - _tmp176;
    const double _tmp106 = -_tmp100 - _tmp176;
    const double _tmp97 = _tmp157*(_cr18 + _tmp165*l);
    const double _tmp177 = _tmp167*_tmp170;
    const double _tmp98 = -_tmp177 - _tmp97;
    const double _tmp105 = -_tmp177 + _tmp97;
    const double _ne1 = _tmp113*_tmp56*l*(-_tmp53 - _tmp54 + 2*theta_l_dot*theta_r_dot);
    const double _ne2 = _tmp171*(-_tmp53 + _tmp54);
    const double _ne3 = m0*(_ne1 + (_tmp52*_tmp52)*l);
    const double _ne8 = _tmp52 + th1_dot;
    const double _ne9 = _ne1*_tmp25 + _ne2*_tmp27;
    const double _ne10 = -_ne1*_tmp27 + _ne2*_tmp25;
    const double _tmp64 = -I1_yy*th2_dot + _ne8*(I1_xy*_tmp13 + I1_yz*_tmp12);
    const double _tmp178 = I1_yz*th2_dot;
    const double _tmp179 = I1_xz*_tmp13;
    const double _tmp65 = _ne8*(I1_zz*_tmp12 + _tmp179) - _tmp178;
    const double _tmp180 = I1_xy*th2_dot;
    const double _tmp181 = I1_xz*_tmp12;
    const double _tmp66 = _ne8*(I1_xx*_tmp13 + _tmp181) - _tmp180;
    const double _tmp140 = _ne8*(_tmp1*_tmp12 - _tmp162);
    const double _ne18 = _ne9*_tmp12 + _tmp13*g;
    const double _ne19 = -_ne9*_tmp13 + _tmp12*g;
    const double _tmp141 = (_ne8*_ne8);
    const double _tmp142 = (_tmp12*_tmp12)*_tmp141 + _tmp62;
    const double _ne20 = m1*(_ne18 - _tmp142*lc1);
    const double _tmp182 = _tmp13*lc1;
    const double _tmp183 = 2*_ne8*th2_dot;
    const double _ne21 = m1*(_ne10 - _tmp182*_tmp183);
    const double _tmp184 = _tmp12*_tmp141;
    const double _ne22 = m1*(_ne19 + _tmp182*_tmp184);
    const double _ne23 = _ne8*(_tmp12*(I1_xx*th2_dot - _tmp64) - _tmp179*th2_dot) - _tmp65*th2_dot;
    const double _ne24 = -_ne22*lc1 + _ne8*(_tmp12*(_tmp180 + _tmp66) - _tmp13*(_tmp178 + _tmp65));
    const double _ne25 = _ne21*lc1 + _ne8*(_tmp13*(-I1_zz*th2_dot + _tmp64) + _tmp181*th2_dot) + _tmp66*th2_dot;
    const double _ne26 = _ne18 - _tmp142*l1;
    const double _tmp186 = _tmp13*l1;
    const double _ne27 = _ne10 - _tmp183*_tmp186;
    const double _ne28 = _ne19 + _tmp184*_tmp186;
    const double _tmp155 = th2_dot + th3_dot;
    const double _tmp187 = I2_yz*_tmp155;
    const double _tmp188 = _ne8*_tmp129;
    const double _tmp189 = I2_xz*_tmp188;
    const double _tmp71 = I2_zz*_tmp140 - _tmp187 + _tmp189;
    const double _tmp72 = I2_xy*_tmp188 - I2_yy*_tmp155 + I2_yz*_tmp140;
    const double _tmp190 = I2_xz*_tmp140;
    const double _tmp191 = I2_xy*_tmp155;
    const double _tmp73 = I2_xx*_tmp188 + _tmp190 - _tmp191;
    const double _ne34 = _ne26*_tmp1 + _ne28*_tmp3;
    const double _ne35 = -_ne26*_tmp3 + _ne28*_tmp1;
    const double _ne36 = m2*(_ne34 - lc2*((_tmp140*_tmp140) + (_tmp155*_tmp155)));
    const double _tmp192 = _tmp188*lc2;
    const double _ne37 = m2*(_ne27 - 2*_tmp155*_tmp192);
    const double _ne38 = m2*(_ne35 + _tmp140*_tmp192);
    const double _tmp74 = _ne36*_tmp3 + _ne38*_tmp1;
    const double _ne39 = -_tmp140*_tmp72 + _tmp155*(I2_xx*_tmp140 - _tmp189 - _tmp71);
    const double _ne40 = -_ne38*lc2 + _tmp140*(_tmp191 + _tmp73) - _tmp188*(_tmp187 + _tmp71);
    const double _ne41 = _ne37*lc2 + _tmp155*(-I2_zz*_tmp188 + _tmp190 + _tmp73) + _tmp188*_tmp72;
    const double _ne42 = _ne20 + _ne36*_tmp1 - _ne38*_tmp3;
    const double _ne43 = _ne21 + _ne37;
    const double _ne44 = _ne22 + _tmp74;
    const double _tmp75 = _ne42*_tmp12 - _ne44*_tmp13;
    const double _ne45 = _ne23 + _ne39*_tmp1 - _ne41*_tmp3;
    const double _ne46 = _ne24 + _ne40 - _tmp74*l1;
    const double _ne47 = _ne25 + _ne37*l1 + _ne39*_tmp3 + _ne41*_tmp1;
    const double _ne48 = _ne9*mt + _tmp75;
    const double _ne49 = _ne10*mt + _ne43;
    const double _tmp76 = _ne48*_tmp25 - _ne49*_tmp27;
    const double _tmp77 = _ne48*_tmp27 + _ne49*_tmp25;
    const double _ne53 = _ne45*_tmp13 + _ne47*_tmp12;
    const double _ne54 = _ne3 + _tmp76;
    const double _ne55 = _ne2*m0 + _tmp77;
    const double _ne59 = -_ne2*_tmp166 + _ne53;
    const double _tmp110 = _tmp157*(_ne55*l + _ne59);
    const double _tmp193 = _tmp168*_tmp41;
    const double _tmp194 = _tmp168*_tmp40;
    const double _tmp197 = _ne54*_tmp170;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = _tmp170*(theta_l_dot*(_tmp193 + _tmp40) + theta_r_dot*(-_tmp193 + _tmp40));
    _blk_qdot[1] = _tmp170*(theta_l_dot*(-_tmp194 + _tmp41) + theta_r_dot*(_tmp194 + _tmp41));
    _blk_qdot[2] = _tmp52;
    _blk_qdot[3] = th1_dot;
    _blk_qdot[4] = th2_dot;
    _blk_qdot[5] = th3_dot;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = -2*_tmp157*_tmp86 + _tmp94;
    _blk_Mr[1] = _tmp96;
    _blk_Mr[2] = _tmp98;
    _blk_Mr[3] = _tmp101;
    _blk_Mr[4] = _tmp104;
    _blk_Mr[5] = _tmp96;
    _blk_Mr[6] = _tmp94 + 2*_tmp95;
    _blk_Mr[7] = _tmp105;
    _blk_Mr[8] = _tmp106;
    _blk_Mr[9] = _tmp107;
    _blk_Mr[10] = _tmp98;
    _blk_Mr[11] = _tmp105;
    _blk_Mr[12] = _cr18;
    _blk_Mr[13] = -_tmp24;
    _blk_Mr[14] = -_cr45;
    _blk_Mr[15] = _tmp101;
    _blk_Mr[16] = _tmp106;
    _blk_Mr[17] = -_tmp24;
    _blk_Mr[18] = _cr8;
    _blk_Mr[19] = _cr39;
    _blk_Mr[20] = _tmp104;
    _blk_Mr[21] = _tmp107;
    _blk_Mr[22] = -_cr45;
    _blk_Mr[23] = _cr39;
    _blk_Mr[24] = _cr1;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = -_tmp110 + _tmp197;
    _blk_Vr[1] = _tmp110 + _tmp197;
    _blk_Vr[2] = _ne53;
    _blk_Vr[3] = -_ne46;
    _blk_Vr[4] = -_ne40;
    double _blk_rhs[5];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    _blk_rhs[4] = _tau[4 * _ld] - _blk_Vr[4];
    double _blk_etad[5];
    /* _etad = _Mr^-1 _rhs (unrolled LDL^T factorization) */
    {
        const double _a0_0 = _blk_Mr[0];
        const double _a0_1 = _blk_Mr[1];
        const double _a0_2 = _blk_Mr[2];
        const double _a0_3 = _blk_Mr[3];
        const double _a0_4 = _blk_Mr[4];
        const double _a1_0 = _blk_Mr[5];
        const double _a1_1 = _blk_Mr[6];
        const double _a1_2 = _blk_Mr[7];
        const double _a1_3 = _blk_Mr[8];
        const double _a1_4 = _blk_Mr[9];
        const double _a2_0 = _blk_Mr[10];
        const double _a2_1 = _blk_Mr[11];
        const double _a2_2 = _blk_Mr[12];
        const double _a2_3 = _blk_Mr[13];
        const double _a2_4 = _blk_Mr[14];
        const double _a3_0 = _blk_Mr[15];
        const double _a3_1 = _blk_Mr[16];
        const double _a3_2 = _blk_Mr[17];
        const double _a3_3 = _blk_Mr[18];
        const double _a3_4 = _blk_Mr[19];
        const double _a4_0 = _blk_Mr[20];
        const double _a4_1 = _blk_Mr[21];
        const double _a4_2 = _blk_Mr[22];
        const double _a4_3 = _blk_Mr[23];
        const double _a4_4 = _blk_Mr[24];
        const double _b0_0 = _blk_rhs[0];
        const double _b1_0 = _blk_rhs[1];
        const double _b2_0 = _blk_rhs[2];
        const double _b3_0 = _blk_rhs[3];
        const double _b4_0 = _blk_rhs[4];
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
        const double _d1 = _a1_1 - _l1_0*_w1_0;
        const double _e1 = (1.0/_d1);
        const double _w2_1 = _a2_1 - _l1_0*_w2_0;
        const double _l2_1 = _e1*_w2_1;
        const double _w3_1 = _a3_1 - _l1_0*_w3_0;
        const double _l3_1 = _e1*_w3_1;
        const double _w4_1 = _a4_1 - _l1_0*_w4_0;
        const double _l4_1 = _e1*_w4_1;
        const double _d2 = _a2_2 - _l2_0*_w2_0 - _l2_1*_w2_1;
        const double _e2 = (1.0/_d2);
        const double _w3_2 = _a3_2 - _l2_0*_w3_0 - _l2_1*_w3_1;
        const double _l3_2 = _e2*_w3_2;
        const double _w4_2 = _a4_2 - _l2_0*_w4_0 - _l2_1*_w4_1;
        const double _l4_2 = _e2*_w4_2;
        const double _d3 = _a3_3 - _l3_0*_w3_0 - _l3_1*_w3_1 - _l3_2*_w3_2;
        const double _e3 = (1.0/_d3);
        const double _w4_3 = _a4_3 - _l3_0*_w4_0 - _l3_1*_w4_1 - _l3_2*_w4_2;
        const double _l4_3 = _e3*_w4_3;
        const double _d4 = _a4_4 - _l4_0*_w4_0 - _l4_1*_w4_1 - _l4_2*_w4_2 - _l4_3*_w4_3;
        const double _e4 = (1.0/_d4);
        const double _y0_0 = _b0_0;
        const double _y1_0 = _b1_0 - _l1_0*_y0_0;
        const double _y2_0 = _b2_0 - _l2_0*_y0_0 - _l2_1*_y1_0;
        const double _y3_0 = _b3_0 - _l3_0*_y0_0 - _l3_1*_y1_0 - _l3_2*_y2_0;
        const double _y4_0 = _b4_0 - _l4_0*_y0_0 - _l4_1*_y1_0 - _l4_2*_y2_0 - _l4_3*_y3_0;
        const double _x4_0 = _e4*_y4_0;
        const double _x3_0 = _e3*_y3_0 - _l4_3*_x4_0;
        const double _x2_0 = _e2*_y2_0 - _l3_2*_x3_0 - _l4_2*_x4_0;
        const double _x1_0 = _e1*_y1_0 - _l2_1*_x2_0 - _l3_1*_x3_0 - _l4_1*_x4_0;
        const double _x0_0 = _e0*_y0_0 - _l1_0*_x1_0 - _l2_0*_x2_0 - _l3_0*_x3_0 - _l4_0*_x4_0;
        _blk_etad[0] = _x0_0;
        _blk_etad[1] = _x1_0;
        _blk_etad[2] = _x2_0;
        _blk_etad[3] = _x3_0;
        _blk_etad[4] = _x4_0;
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0;
    }
    double _blk_out[11];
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
    /* Total ops: 391 */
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

void spatial_mm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void spatial_mm_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 6, in + 11, in + 16, out);
}

void spatial_mm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_tau[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[11 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = tau[i * tau_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 11; ++j)
                out[(i0 + l) * 11 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 5, "tau_l,tau_r,tau_1,tau_2,tau_3", "input torques / forces"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]", 4, forward_dynamics_args_,
    1, {11, 1}, 11, 391,
};

const nhgen_kernel_meta *spatial_mm_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' + G'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (171) */
    const double _tmp0 = nhgen_sin(th1);
    const double _tmp1 = nhgen_cos(th2);
    const double _tmp193 = l1*m2;
    const double _tmp3 = _tmp193 + lc1*m1;
    const double _tmp6 = (r*r);
    const double _tmp7 = (1.0/b);
    const double _tmp10 = th2 + th3;
    const double _tmp11 = nhgen_cos(_tmp10);
    const double _tmp16 = (1.0/(b*b));
    const double _tmp194 = (lc1*lc1)*m1;
    const double _tmp195 = m1 + m2 + mt;
    const double _tmp196 = 2*_tmp195;
    const double _tmp197 = (l1*l1);
    const double _tmp198 = (lc2*lc2);
    const double _tmp199 = m2*(_tmp197 + _tmp198);
    const double _tmp28 = (1.0/2.0)*_tmp16*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp194 + _tmp196*(l*l) + _tmp199);
    const double _tmp200 = _tmp198*m2;
    const double _tmp29 = -I2_xx + I2_zz + _tmp200;
    const double _tmp201 = 2*th2;
    const double _tmp31 = _tmp201 + 2*th3;
    const double _tmp32 = nhgen_cos(_tmp31);
    const double _tmp35 = _tmp194 + _tmp197*m2;
    const double _tmp36 = -I1_xx + I1_zz + _tmp35;
    const double _tmp37 = nhgen_cos(_tmp201);
    const double _tmp39 = nhgen_sin(_tmp201);
    const double _tmp41 = nhgen_sin(_tmp31);
    const double _tmp43 = nhgen_cos(th1);
    const double _tmp202 = _tmp3*l;
    const double _tmp203 = _tmp202*_tmp43;
    const double _tmp204 = _tmp193*lc2;
    const double _tmp205 = _tmp11*_tmp204;
    const double _tmp206 = 2*_tmp1;
    const double _tmp207 = lc2*m2;
    const double _tmp208 = _tmp11*_tmp207;
    const double _tmp209 = _tmp208*_tmp43;
    const double _tmp210 = _tmp209*l;
    const double _tmp211 = I1_xz*_tmp39 + I2_xz*_tmp41;
    const double _tmp212 = _tmp16*_tmp6;
    const double _tmp50 = _tmp212*(_tmp206*(_tmp203 + _tmp205) + 2*_tmp210 + _tmp211);
    const double _tmp213 = 4*_tmp28;
    const double _tmp214 = _tmp29*_tmp32;
    const double _tmp215 = _tmp36*_tmp37;
    const double _tmp216 = _tmp214 + _tmp215;
    const double _tmp217 = 2*_tmp16*_tmp216;
    const double _tmp218 = _tmp195 + m0;
    const double _tmp283 = _tmp213 + _tmp217;
    const double _tmp51 = _tmp50 + (1.0/4.0)*_tmp6*(_tmp218 + _tmp283);
    const double _tmp54 = -_tmp50 + (1.0/4.0)*_tmp6*(_tmp218 - _tmp283);
    const double _tmp58 = (1.0/2.0)*I1_xx + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp194 + (1.0/2.0)*_tmp199;
    const double _tmp219 = _tmp211 + _tmp58;
    const double _tmp220 = _tmp7*r;
    const double _tmp61 = _tmp220*(_tmp1*(_tmp203 + 2*_tmp205) + _tmp210 + _tmp219);
    const double _tmp221 = _tmp1*_tmp3;
    const double _tmp222 = _tmp208 + _tmp221;
    const double _tmp223 = _tmp0*_tmp222;
    const double _tmp224 = (1.0/2.0)*r;
    const double _tmp284 = _tmp216*_tmp7;
    const double _tmp62 = -_tmp224*(_tmp223 + _tmp284) - _tmp61;
    const double _tmp63 = nhgen_sin(th2);
    const double _tmp67 = nhgen_sin(_tmp10);
    const double _tmp225 = I2_yz*_tmp11;
    const double _tmp226 = _tmp0*_tmp207;
    const double _tmp227 = I2_xy + _tmp226*l;
    const double _tmp73 = _tmp220*(_tmp225 + _tmp227*_tmp67);
    const double _tmp228 = _tmp224*_tmp43;
    const double _tmp229 = _tmp207*_tmp228*_tmp67;
    const double _tmp74 = -_tmp229 + _tmp73;
    const double _tmp230 = I1_yz*_tmp1;
    const double _tmp78 = _tmp220*(_tmp230 + _tmp63*(I1_xy + _tmp0*_tmp202));
    const double _tmp231 = _tmp3*_tmp63;
    const double _tmp232 = _tmp228*_tmp231;
    const double _tmp79 = -_tmp232 + _tmp74 + _tmp78;
    const double _tmp80 = _tmp224*(-_tmp223 + _tmp284) + _tmp61;
    const double _tmp81 = _tmp229 + _tmp73;
    const double _tmp82 = -_tmp232 - _tmp78 - _tmp81;
    const double _tmp85 = _tmp201 + th3;
    const double _tmp86 = I2_xy*_tmp67 + _tmp225;
    const double _tmp87 = -I1_xy*_tmp63 - _tmp230 - _tmp86;
    const double _tmp89 = I2_yy + _tmp200;
    const double _tmp233 = nhgen_cos(th3);
    const double _tmp234 = _tmp204*_tmp233;
    const double _tmp90 = _tmp234 + _tmp89;
    const double _tmp235 = I2_yz*_tmp67;
    const double _tmp236 = 2*_tmp7;
    const double _tmp95 = _tmp236*(_tmp11*_tmp227 - _tmp235);
    const double _tmp96 = -_tmp209 + _tmp95;
    const double _tmp98 = (th3_dot*th3_dot);
    const double _tmp101 = _tmp222*_tmp43;
    const double _tmp237 = _tmp236*l;
    const double _tmp102 = _tmp101 - _tmp223*_tmp237;
    const double _tmp107 = th1 - th2;
    const double _tmp109 = _tmp10 - th1;
    const double _tmp238 = _tmp3*nhgen_cos(_tmp107);
    const double _tmp239 = _tmp207*nhgen_cos(_tmp109);
    const double _tmp111 = _tmp238 + _tmp239;
    const double _tmp112 = th1 + th2;
    const double _tmp114 = _tmp10 + th1;
    const double _tmp240 = _tmp3*nhgen_cos(_tmp112);
    const double _tmp241 = _tmp207*nhgen_cos(_tmp114);
    const double _tmp116 = _tmp240 + _tmp241;
    const double _tmp117 = _tmp212*(_tmp111 + _tmp116 + _tmp196*l);
    const double _tmp121 = (theta_r_dot*theta_r_dot);
    const double _tmp242 = _tmp226*_tmp67;
    const double _tmp243 = _tmp207*l;
    const double _tmp244 = _tmp29*_tmp41;
    const double _tmp245 = 2*I2_xz*_tmp32;
    const double _tmp286 = _tmp244 - _tmp245;
    const double _tmp247 = 2*_tmp243*_tmp43*_tmp67 + _tmp286;
    const double _tmp287 = _tmp247*_tmp7;
    const double _tmp132 = _tmp242 + _tmp287;
    const double _tmp248 = I1_xy*_tmp1 - I1_yz*_tmp63;
    const double _tmp135 = _tmp236*_tmp248;
    const double _tmp136 = (th2_dot*th2_dot);
    const double _tmp139 = nhgen_sin(_tmp114);
    const double _tmp141 = nhgen_sin(_tmp109);
    const double _tmp249 = _tmp243*(_tmp139 + _tmp141);
    const double _tmp142 = _tmp236*(_tmp249 + _tmp286);
    const double _tmp143 = _tmp142 - _tmp241;
    const double _tmp250 = nhgen_sin(_tmp85);
    const double _tmp251 = nhgen_sin(th3);
    const double _tmp252 = _tmp204*(_tmp250 + _tmp251);
    const double _tmp147 = _tmp236*_tmp252;
    const double _tmp148 = _tmp143 + _tmp147 + _tmp239;
    const double _tmp161 = nhgen_sin(_tmp107);
    const double _tmp163 = nhgen_sin(_tmp112);
    const double _tmp253 = _tmp202*(-_tmp161 + _tmp163);
    const double _tmp254 = -2*I1_xz*_tmp37 + 2*_tmp204*_tmp250 + _tmp36*_tmp39;
    const double _tmp164 = _tmp236*(_tmp253 + _tmp254);
    const double _tmp165 = _tmp111 + _tmp143 + _tmp164 - _tmp240;
    const double _tmp167 = -_tmp209 - _tmp95;
    const double _tmp255 = _tmp0*_tmp237;
    const double _tmp168 = _tmp101 + _tmp221*_tmp255;
    const double _tmp169 = _tmp168 + _tmp208*_tmp255;
    const double _tmp170 = (theta_l_dot*theta_l_dot);
    const double _tmp173 = _tmp242 - _tmp287;
    const double _tmp174 = _tmp142 - _tmp239;
    const double _tmp175 = _tmp147 + _tmp174 + _tmp241;
    const double _tmp177 = _tmp116 + _tmp164 + _tmp174 - _tmp238;
    const double _tmp179 = I2_xy*_tmp11 - _tmp235;
    const double _tmp185 = _tmp252 + _tmp286;
    const double _tmp187 = _tmp254 + _tmp286;
    const double _tmp256 = _tmp223*_tmp6*_tmp7;
    const double _tmp259 = 2*th2_dot;
    const double _tmp260 = _tmp259*th3_dot + _tmp98;
    const double _tmp261 = (1.0/2.0)*_tmp260;
    const double _tmp288 = theta_l_dot*theta_r_dot;
    const double _tmp263 = (1.0/2.0)*_tmp117;
    const double _tmp264 = (1.0/2.0)*_tmp136;
    const double _tmp289 = _tmp102*th1_dot;
    const double _tmp265 = _tmp148*th3_dot + _tmp165*th2_dot - 2*_tmp289;
    const double _tmp266 = (1.0/2.0)*_tmp220;
    const double _tmp267 = _tmp204*_tmp206*_tmp67;
    const double _tmp268 = _tmp267*_tmp7;
    const double _tmp269 = 2*th3_dot;
    const double _tmp270 = _tmp0*_tmp231;
    const double _tmp271 = 2*_tmp203*_tmp63 + _tmp254;
    const double _tmp272 = (1.0/2.0)*th1_dot;
    const double _tmp273 = _tmp169*th1_dot;
    const double _tmp274 = _tmp175*th3_dot + _tmp177*th2_dot + 2*_tmp273;
    const double _tmp275 = _tmp212*_tmp288;
    const double _tmp276 = _tmp187*th2_dot;
    const double _tmp290 = theta_l_dot - theta_r_dot;
    const double _tmp278 = (1.0/2.0)*(th1_dot*th1_dot);
    const double _tmp279 = _tmp11*g;
    const double _tmp280 = _tmp251*l1;
    const double _tmp291 = _tmp290*r;
    const double _tmp281 = -4*_tmp291*th1_dot;
    const double _tmp282 = (1.0/4.0)*_tmp7;
    const double _tmp294 = _tmp271*_tmp7;
    const double _tmp298 = _tmp266*_tmp290;
    const double _tmp300 = _tmp267 + _tmp286;
    /* Outputs */
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp256 + _tmp51;
    _blk_Mr[1] = _tmp54;
    _blk_Mr[2] = _tmp62;
    _blk_Mr[3] = _tmp79;
    _blk_Mr[4] = _tmp74;
    _blk_Mr[5] = _tmp54;
    _blk_Mr[6] = -_tmp256 + _tmp51;
    _blk_Mr[7] = _tmp80;
    _blk_Mr[8] = _tmp82;
    _blk_Mr[9] = -_tmp81;
    _blk_Mr[10] = _tmp62;
    _blk_Mr[11] = _tmp80;
    _blk_Mr[12] = _tmp204*(_tmp233 + nhgen_cos(_tmp85)) + (1.0/2.0)*_tmp214 + (1.0/2.0)*_tmp215 + _tmp219;
    _blk_Mr[13] = _tmp87;
    _blk_Mr[14] = -_tmp86;
    _blk_Mr[15] = _tmp79;
    _blk_Mr[16] = _tmp82;
    _blk_Mr[17] = _tmp87;
    _blk_Mr[18] = I1_yy + 2*_tmp234 + _tmp35 + _tmp89;
    _blk_Mr[19] = _tmp90;
    _blk_Mr[20] = _tmp74;
    _blk_Mr[21] = -_tmp81;
    _blk_Mr[22] = -_tmp86;
    _blk_Mr[23] = _tmp90;
    _blk_Mr[24] = _tmp89;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = r*(_tmp261*_tmp96 + _tmp263*(-_tmp121 + _tmp288) + _tmp264*(_tmp135 + _tmp221*(_tmp255 - _tmp43) + _tmp96) - _tmp265*_tmp298 + _tmp272*(_tmp259*(_tmp132 + _tmp270 + _tmp294) + _tmp269*(_tmp132 + _tmp268) - _tmp289));
    _blk_Vr[1] = r*(_tmp167*_tmp261 + _tmp263*(-_tmp170 + _tmp288) + _tmp264*(-_tmp135 - _tmp168 - _tmp95) + _tmp272*(_tmp259*(_tmp173 + _tmp270 - _tmp294) + _tmp269*(_tmp173 - _tmp268) - _tmp273) + _tmp274*_tmp298);
    _blk_Vr[2] = _tmp136*(-_tmp179 - _tmp248) - _tmp179*_tmp260 - 2*_tmp223*_tmp275*l + (1.0/2.0)*_tmp7*(2*_tmp291*(_tmp185*th3_dot + _tmp276) + _tmp6*(-_tmp102*_tmp170 + _tmp121*_tmp169)) + th1_dot*(-_tmp276 - _tmp300*th3_dot);
    _blk_Vr[3] = _tmp187*_tmp278 + _tmp207*(-_tmp260*_tmp280 + _tmp279) + _tmp221*g - _tmp275*(_tmp187 + _tmp249 + _tmp253) + _tmp282*(_tmp187*_tmp281 + _tmp6*(_tmp121*_tmp177 + _tmp165*_tmp170));
    _blk_Vr[4] = _tmp207*(_tmp136*_tmp280 + _tmp279) - _tmp275*(_tmp185 + _tmp249) + _tmp278*_tmp300 + _tmp282*(_tmp185*_tmp281 + _tmp6*(_tmp121*_tmp175 + _tmp148*_tmp170));
    double _blk_Mu[5];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld] + _blk_Mr[2]*_u[2 * _ld] + _blk_Mr[3]*_u[3 * _ld] + _blk_Mr[4]*_u[4 * _ld];
    _blk_Mu[1] = _blk_Mr[5]*_u[0 * _ld] + _blk_Mr[6]*_u[1 * _ld] + _blk_Mr[7]*_u[2 * _ld] + _blk_Mr[8]*_u[3 * _ld] + _blk_Mr[9]*_u[4 * _ld];
    _blk_Mu[2] = _blk_Mr[10]*_u[0 * _ld] + _blk_Mr[11]*_u[1 * _ld] + _blk_Mr[12]*_u[2 * _ld] + _blk_Mr[13]*_u[3 * _ld] + _blk_Mr[14]*_u[4 * _ld];
    _blk_Mu[3] = _blk_Mr[15]*_u[0 * _ld] + _blk_Mr[16]*_u[1 * _ld] + _blk_Mr[17]*_u[2 * _ld] + _blk_Mr[18]*_u[3 * _ld] + _blk_Mr[19]*_u[4 * _ld];
    _blk_Mu[4] = _blk_Mr[20]*_u[0 * _ld] + _blk_Mr[21]*_u[1 * _ld] + _blk_Mr[22]*_u[2 * _ld] + _blk_Mr[23]*_u[3 * _ld] + _blk_Mr[24]*_u[4 * _ld];
    double _blk_out[5];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    _blk_out[4] = _blk_Mu[4] + _blk_Vr[4];
    /* Total ops: 418 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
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

void spatial_mm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void spatial_mm_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 6, in + 11, in + 16, out);
}

void spatial_mm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_u[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_u[j * NHGEN_LANES + (ptrdiff_t)l] = u[i * u_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"u", 5, "u1,u2,u3,u4,u5", "commanded speed accelerations eta'"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' + G'", 4, linearizing_torque_args_,
    1, {5, 1}, 5, 418,
};

const nhgen_kernel_meta *spatial_mm_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * potential_energy: potential energy U(q) = -sum m g . p
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_potential_energy(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m0 = _p[0 * _ld];
    const double h0 = _p[4 * _ld];
    const double mt = _p[5 * _ld];
    const double ht = _p[9 * _ld];
    const double h = _p[10 * _ld];
    const double m1 = _p[11 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double lc2 = _p[28 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = g*(h*(m1 + m2) + h0*m0 + ht*mt + lc2*m2*nhgen_sin(th2 + th3) + (l1*m2 + lc1*m1)*nhgen_sin(th2));
    /* Total ops: 18 */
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

void spatial_mm_potential_energy(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_potential_energy(q, p, out);
}

void spatial_mm_potential_energy_packed(const double *restrict in, double *restrict out)
{
    one_potential_energy(in + 0, in + 6, out);
}

void spatial_mm_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_potential_energy(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta potential_energy_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta potential_energy_meta_ = {
    "potential_energy", "potential energy U(q) = -sum m g . p", 2, potential_energy_args_,
    0, {1, 1}, 1, 18,
};

const nhgen_kernel_meta *spatial_mm_potential_energy_meta(void)
{
    return &potential_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * gravity: generalized gravity forces G(q) = dU/dq
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m1 = _p[11 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double lc2 = _p[28 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = g*lc2*m2*nhgen_cos(th2 + th3);
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[4] = _tmp0 + g*(l1*m2 + lc1*m1)*nhgen_cos(th2);
    _blk_out[5] = _tmp0;
    /* Total ops: 12 */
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

void spatial_mm_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_gravity(q, p, out);
}

void spatial_mm_gravity_packed(const double *restrict in, double *restrict out)
{
    one_gravity(in + 0, in + 6, out);
}

void spatial_mm_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta gravity_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta gravity_meta_ = {
    "gravity", "generalized gravity forces G(q) = dU/dq", 2, gravity_args_,
    1, {6, 1}, 6, 12,
};

const nhgen_kernel_meta *spatial_mm_gravity_meta(void)
{
    return &gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_gravity: reduced gravity forces G' = S^T G
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_gravity(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m1 = _p[11 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double lc2 = _p[28 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = g*lc2*m2*nhgen_cos(th2 + th3);
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[3] = _tmp0 + g*(l1*m2 + lc1*m1)*nhgen_cos(th2);
    _blk_out[4] = _tmp0;
    /* Total ops: 12 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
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

void spatial_mm_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_gravity(q, p, out);
}

void spatial_mm_reduced_gravity_packed(const double *restrict in, double *restrict out)
{
    one_reduced_gravity(in + 0, in + 6, out);
}

void spatial_mm_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_gravity(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_gravity_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta reduced_gravity_meta_ = {
    "reduced_gravity", "reduced gravity forces G' = S^T G", 2, reduced_gravity_args_,
    1, {5, 1}, 5, 12,
};

const nhgen_kernel_meta *spatial_mm_reduced_gravity_meta(void)
{
    return &reduced_gravity_meta_;
}

/* ---------------------------------------------------------------------------------------
 * observables: the model's observables and points (manifest observables), one flat vector
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_observables(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double h = _p[10 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (18) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = _tmp0*l;
    const double _tmp2 = _tmp1 - x_F;
    const double _tmp3 = -_tmp2;
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp5 = _tmp4*l;
    const double _tmp6 = _tmp5 - y_F;
    const double _tmp7 = -_tmp6;
    const double _tmp8 = phi + th1;
    const double _tmp9 = nhgen_cos(_tmp8);
    const double _tmp10 = l1*nhgen_cos(th2);
    const double _tmp11 = nhgen_sin(_tmp8);
    const double _tmp12 = th2 + th3;
    const double _tmp13 = _tmp10 + l2*nhgen_cos(_tmp12);
    const double _tmp14 = h + l1*nhgen_sin(th2);
    const double _tmp15 = (1.0/2.0)*b;
    const double _tmp16 = _tmp15*_tmp4;
    const double _tmp17 = _tmp0*_tmp15;
    /* Outputs */
    double _blk_out[23] = {0.0};
    _blk_out[0] = phi;
    _blk_out[1] = l;
    _blk_out[2] = _tmp3;
    _blk_out[3] = _tmp7;
    _blk_out[4] = _tmp3;
    _blk_out[5] = _tmp7;
    _blk_out[6] = x_F;
    _blk_out[7] = y_F;
    _blk_out[8] = _tmp10*_tmp9 + x_F;
    _blk_out[9] = _tmp10*_tmp11 + y_F;
    _blk_out[10] = _tmp13*_tmp9 + x_F;
    _blk_out[11] = _tmp11*_tmp13 + y_F;
    _blk_out[12] = h;
    _blk_out[13] = _tmp14;
    _blk_out[14] = _tmp14 + l2*nhgen_sin(_tmp12);
    _blk_out[15] = (1.0/2.0)*r*(theta_l_dot + theta_r_dot);
    _blk_out[16] = r*(-theta_l_dot + theta_r_dot)/b;
    _blk_out[17] = r;
    _blk_out[18] = _tmp15;
    _blk_out[19] = -_tmp16 - _tmp2;
    _blk_out[20] = _tmp17 - _tmp5 + y_F;
    _blk_out[21] = -_tmp1 + _tmp16 + x_F;
    _blk_out[22] = -_tmp17 - _tmp6;
    /* Total ops: 48 */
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

void spatial_mm_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_observables(q, eta, p, out);
}

void spatial_mm_observables_packed(const double *restrict in, double *restrict out)
{
    one_observables(in + 0, in + 6, in + 11, out);
}

void spatial_mm_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[23 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_observables(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 23; ++j)
                out[(i0 + l) * 23 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta observables_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta observables_meta_ = {
    "observables", "the model's observables and points (manifest observables), one flat vector", 3, observables_args_,
    1, {23, 1}, 23, 48,
};

const nhgen_kernel_meta *spatial_mm_observables_meta(void)
{
    return &observables_meta_;
}

/* ---------------------------------------------------------------------------------------
 * posture_links: posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_posture_links(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double h0 = _p[4 * _ld];
    const double h = _p[10 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (9) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = nhgen_cos(_tmp0);
    const double _tmp2 = l1*nhgen_cos(th2);
    const double _tmp3 = _tmp1*_tmp2 + x_F;
    const double _tmp4 = nhgen_sin(_tmp0);
    const double _tmp5 = _tmp2*_tmp4 + y_F;
    const double _tmp6 = h + l1*nhgen_sin(th2);
    const double _tmp7 = th2 + th3;
    const double _tmp8 = _tmp2 + l2*nhgen_cos(_tmp7);
    /* Outputs */
    double _blk_out[18] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = h0;
    _blk_out[3] = x_F;
    _blk_out[4] = y_F;
    _blk_out[5] = h;
    _blk_out[6] = x_F;
    _blk_out[7] = y_F;
    _blk_out[8] = h;
    _blk_out[9] = _tmp3;
    _blk_out[10] = _tmp5;
    _blk_out[11] = _tmp6;
    _blk_out[12] = _tmp3;
    _blk_out[13] = _tmp5;
    _blk_out[14] = _tmp6;
    _blk_out[15] = _tmp1*_tmp8 + x_F;
    _blk_out[16] = _tmp4*_tmp8 + y_F;
    _blk_out[17] = _tmp6 + l2*nhgen_sin(_tmp7);
    /* Total ops: 23 */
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

void spatial_mm_posture_links(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_posture_links(q, p, out);
}

void spatial_mm_posture_links_packed(const double *restrict in, double *restrict out)
{
    one_posture_links(in + 0, in + 6, out);
}

void spatial_mm_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[18 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_posture_links(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 18; ++j)
                out[(i0 + l) * 18 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta posture_links_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta posture_links_meta_ = {
    "posture_links", "posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks)", 2, posture_links_args_,
    1, {18, 1}, 18, 23,
};

const nhgen_kernel_meta *spatial_mm_posture_links_meta(void)
{
    return &posture_links_meta_;
}

/* ---------------------------------------------------------------------------------------
 * posture_base: posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_posture_base(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double h0 = _p[4 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (56) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp66 = (1.0/2.0)*b;
    const double _tmp4 = _tmp66 + 1.0/50.0;
    const double _tmp67 = _tmp0*l;
    const double _tmp7 = _tmp67 - x_F;
    const double _tmp68 = _tmp2*_tmp4;
    const double _tmp8 = -_tmp68 + _tmp7;
    const double _tmp69 = (1.0/4.0)*_tmp0;
    const double _tmp9 = -_tmp69 - _tmp8;
    const double _tmp70 = _tmp2*l - y_F;
    const double _tmp12 = (1.0/4.0)*_tmp2 + _tmp70;
    const double _tmp71 = _tmp0*_tmp4;
    const double _tmp13 = -_tmp12 - _tmp71;
    const double _tmp14 = l + 1.0/10.0;
    const double _tmp17 = _tmp14*_tmp2 - _tmp70;
    const double _tmp18 = _tmp68 + _tmp7;
    const double _tmp72 = _tmp2*_tmp66;
    const double _tmp22 = _tmp7 + _tmp72;
    const double _tmp74 = _tmp0*r;
    const double _tmp23 = -_tmp22 + _tmp74;
    const double _tmp75 = _tmp0*_tmp66;
    const double _tmp26 = -_tmp70 + _tmp75;
    const double _tmp76 = _tmp2*r;
    const double _tmp27 = _tmp26 + _tmp76;
    const double _tmp28 = sqrt(3);
    const double _tmp77 = (1.0/2.0)*_tmp74;
    const double _tmp78 = _tmp28*_tmp77;
    const double _tmp32 = -_tmp22 + _tmp78;
    const double _tmp79 = (1.0/2.0)*_tmp76;
    const double _tmp80 = _tmp28*_tmp79;
    const double _tmp35 = _tmp26 + _tmp80;
    const double _tmp38 = -_tmp22 + _tmp77;
    const double _tmp39 = _tmp26 + _tmp79;
    const double _tmp81 = (1.0/2.0)*r;
    const double _tmp42 = _tmp81*(_tmp28 + 2);
    const double _tmp45 = -_tmp22 - _tmp77;
    const double _tmp47 = _tmp26 - _tmp79;
    const double _tmp48 = -_tmp22 - _tmp78;
    const double _tmp50 = _tmp26 - _tmp80;
    const double _tmp52 = _tmp81*(2 - _tmp28);
    const double _tmp53 = -_tmp67 + _tmp72 + x_F;
    const double _tmp54 = _tmp53 + _tmp74;
    const double _tmp55 = _tmp70 + _tmp75;
    const double _tmp56 = -_tmp55 + _tmp76;
    const double _tmp57 = _tmp53 + _tmp78;
    const double _tmp58 = -_tmp55 + _tmp80;
    const double _tmp59 = _tmp53 + _tmp77;
    const double _tmp60 = -_tmp55 + _tmp79;
    const double _tmp62 = _tmp53 - _tmp77;
    const double _tmp63 = -_tmp55 - _tmp79;
    const double _tmp64 = _tmp53 - _tmp78;
    const double _tmp65 = -_tmp55 - _tmp80;
    const double _tmp85 = _tmp0*_tmp14;
    const double _tmp86 = (3.0/2.0)*r;
    const double _tmp87 = 2*r;
    /* Outputs */
    double _blk_out[93] = {0.0};
    _blk_out[0] = _tmp9;
    _blk_out[1] = _tmp13;
    _blk_out[2] = h0;
    _blk_out[3] = -_tmp8 + _tmp85;
    _blk_out[4] = _tmp17 - _tmp71;
    _blk_out[5] = h0;
    _blk_out[6] = -_tmp18 + _tmp85;
    _blk_out[7] = _tmp17 + _tmp71;
    _blk_out[8] = h0;
    _blk_out[9] = -_tmp18 - _tmp69;
    _blk_out[10] = -_tmp12 + _tmp71;
    _blk_out[11] = h0;
    _blk_out[12] = _tmp9;
    _blk_out[13] = _tmp13;
    _blk_out[14] = h0;
    _blk_out[15] = _tmp23;
    _blk_out[16] = _tmp27;
    _blk_out[17] = r;
    _blk_out[18] = _tmp32;
    _blk_out[19] = _tmp35;
    _blk_out[20] = _tmp86;
    _blk_out[21] = _tmp38;
    _blk_out[22] = _tmp39;
    _blk_out[23] = _tmp42;
    _blk_out[24] = -_tmp22;
    _blk_out[25] = _tmp26;
    _blk_out[26] = _tmp87;
    _blk_out[27] = _tmp45;
    _blk_out[28] = _tmp47;
    _blk_out[29] = _tmp42;
    _blk_out[30] = _tmp48;
    _blk_out[31] = _tmp50;
    _blk_out[32] = _tmp86;
    _blk_out[33] = -_tmp22 - _tmp74;
    _blk_out[34] = _tmp26 - _tmp76;
    _blk_out[35] = r;
    _blk_out[36] = _tmp48;
    _blk_out[37] = _tmp50;
    _blk_out[38] = _tmp81;
    _blk_out[39] = _tmp45;
    _blk_out[40] = _tmp47;
    _blk_out[41] = _tmp52;
    _blk_out[42] = -_tmp22;
    _blk_out[43] = _tmp26;
    _blk_out[45] = _tmp38;
    _blk_out[46] = _tmp39;
    _blk_out[47] = _tmp52;
    _blk_out[48] = _tmp32;
    _blk_out[49] = _tmp35;
    _blk_out[50] = _tmp81;
    _blk_out[51] = _tmp23;
    _blk_out[52] = _tmp27;
    _blk_out[53] = r;
    _blk_out[54] = _tmp54;
    _blk_out[55] = _tmp56;
    _blk_out[56] = r;
    _blk_out[57] = _tmp57;
    _blk_out[58] = _tmp58;
    _blk_out[59] = _tmp86;
    _blk_out[60] = _tmp59;
    _blk_out[61] = _tmp60;
    _blk_out[62] = _tmp42;
    _blk_out[63] = _tmp53;
    _blk_out[64] = -_tmp55;
    _blk_out[65] = _tmp87;
    _blk_out[66] = _tmp62;
    _blk_out[67] = _tmp63;
    _blk_out[68] = _tmp42;
    _blk_out[69] = _tmp64;
    _blk_out[70] = _tmp65;
    _blk_out[71] = _tmp86;
    _blk_out[72] = _tmp53 - _tmp74;
    _blk_out[73] = -_tmp55 - _tmp76;
    _blk_out[74] = r;
    _blk_out[75] = _tmp64;
    _blk_out[76] = _tmp65;
    _blk_out[77] = _tmp81;
    _blk_out[78] = _tmp62;
    _blk_out[79] = _tmp63;
    _blk_out[80] = _tmp52;
    _blk_out[81] = _tmp53;
    _blk_out[82] = -_tmp55;
    _blk_out[84] = _tmp59;
    _blk_out[85] = _tmp60;
    _blk_out[86] = _tmp52;
    _blk_out[87] = _tmp57;
    _blk_out[88] = _tmp58;
    _blk_out[89] = _tmp81;
    _blk_out[90] = _tmp54;
    _blk_out[91] = _tmp56;
    _blk_out[92] = r;
    /* Total ops: 89 */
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

void spatial_mm_posture_base(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_posture_base(q, p, out);
}

void spatial_mm_posture_base_packed(const double *restrict in, double *restrict out)
{
    one_posture_base(in + 0, in + 6, out);
}

void spatial_mm_posture_base_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[93 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_posture_base(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 93; ++j)
                out[(i0 + l) * 93 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta posture_base_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta posture_base_meta_ = {
    "posture_base", "posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks)", 2, posture_base_args_,
    1, {93, 1}, 93, 89,
};

const nhgen_kernel_meta *spatial_mm_posture_base_meta(void)
{
    return &posture_base_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_output: platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (6) */
    const double _tmp0 = r*nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*theta_l_dot + (1.0/2.0)*theta_r_dot;
    const double _tmp2 = theta_l_dot - theta_r_dot;
    const double _tmp3 = r*nhgen_sin(phi);
    const double _tmp4 = l/b;
    const double _tmp5 = _tmp2*_tmp4;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = _tmp0*_tmp1 + _tmp3*_tmp5;
    _blk_out[3] = -_tmp0*_tmp5 + _tmp1*_tmp3;
    /* Total ops: 16 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_output(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_output(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_output(q, eta, p, out);
}

void spatial_mm_platform_output_packed(const double *restrict in, double *restrict out)
{
    one_platform_output(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_output_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_output_meta_ = {
    "platform_output", "platform map $[\\dot x_F, \\dot y_F]$ from the wheel rates: outputs and derivatives below r", 3, platform_output_args_,
    1, {4, 1}, 4, 16,
};

const nhgen_kernel_meta *spatial_mm_platform_output_meta(void)
{
    return &platform_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_decoupling: decoupling matrix Phi (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double phi = _q[2 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (8) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = l*r/b;
    const double _tmp5 = _tmp3*_tmp4;
    const double _tmp6 = _tmp1*_tmp3;
    const double _tmp7 = _tmp0*_tmp4;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp2 + _tmp5;
    _blk_out[1] = _tmp2 - _tmp5;
    _blk_out[2] = _tmp6 - _tmp7;
    _blk_out[3] = _tmp6 + _tmp7;
    /* Total ops: 13 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_decoupling(q, eta, p, out);
}

void spatial_mm_platform_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_decoupling_meta_ = {
    "platform_decoupling", "decoupling matrix Phi (platform)", 3, platform_decoupling_args_,
    2, {2, 2}, 4, 13,
};

const nhgen_kernel_meta *spatial_mm_platform_decoupling_meta(void)
{
    return &platform_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_drift: drift of y^(r) = drift + Phi u (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (9) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = (r*r);
    const double _tmp4 = _tmp3*nhgen_sin(phi);
    const double _tmp5 = (1.0/2.0)/b;
    const double _tmp6 = _tmp3*nhgen_cos(phi);
    const double _tmp7 = l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/(b*b);
    const double _tmp8 = _tmp2*_tmp5;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = _tmp4*_tmp8 + _tmp6*_tmp7;
    _blk_out[1] = _tmp4*_tmp7 - _tmp6*_tmp8;
    /* Total ops: 24 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_drift(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_drift(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_drift(q, eta, p, out);
}

void spatial_mm_platform_drift_packed(const double *restrict in, double *restrict out)
{
    one_platform_drift(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_drift_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_drift_meta_ = {
    "platform_drift", "drift of y^(r) = drift + Phi u (platform)", 3, platform_drift_args_,
    1, {2, 1}, 2, 24,
};

const nhgen_kernel_meta *spatial_mm_platform_drift_meta(void)
{
    return &platform_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_decoupling: det Phi (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = l*(r*r)/b;
    /* Total ops: 3 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_det_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_det_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_decoupling(q, eta, p, out);
}

void spatial_mm_platform_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_det_decoupling_meta_ = {
    "platform_det_decoupling", "det Phi (platform)", 3, platform_det_decoupling_args_,
    0, {1, 1}, 1, 3,
};

const nhgen_kernel_meta *spatial_mm_platform_det_decoupling_meta(void)
{
    return &platform_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_factors: factors of det Phi (platform), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_factors(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = l;
    _blk_out[1] = r;
    _blk_out[2] = b;
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_det_factors(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_det_factors(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_factors(q, eta, p, out);
}

void spatial_mm_platform_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_factors(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_factors_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_det_factors_meta_ = {
    "platform_det_factors", "factors of det Phi (platform), ordered as the manifest's singular_set", 3, platform_det_factors_args_,
    1, {3, 1}, 3, 0,
};

const nhgen_kernel_meta *spatial_mm_platform_det_factors_meta(void)
{
    return &platform_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_factors_D_q: Jacobian of the det Phi factors (platform) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_factors_D_q(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    (void)_p;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[18] = {0.0};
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_platform_det_factors_D_q(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_platform_det_factors_D_q(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_factors_D_q(q, eta, p, out);
}

void spatial_mm_platform_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_factors_D_q(in + 0, in + 6, in + 11, out);
}

void spatial_mm_platform_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[18 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 18; ++j)
                out[(i0 + l) * 18 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_factors_D_q_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta platform_det_factors_D_q_meta_ = {
    "platform_det_factors_D_q", "Jacobian of the det Phi factors (platform) with respect to q", 3, platform_det_factors_D_q_args_,
    2, {3, 6}, 18, 0,
};

const nhgen_kernel_meta *spatial_mm_platform_det_factors_D_q_meta(void)
{
    return &platform_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_output: tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double h = _p[10 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (26) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = l1*nhgen_cos(th2);
    const double _tmp2 = th2 + th3;
    const double _tmp3 = l2*nhgen_cos(_tmp2);
    const double _tmp4 = _tmp1 + _tmp3;
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp6 = (1.0/2.0)*r*(theta_l_dot + theta_r_dot);
    const double _tmp7 = nhgen_sin(phi);
    const double _tmp8 = theta_l_dot - theta_r_dot;
    const double _tmp9 = r/b;
    const double _tmp10 = _tmp9*l;
    const double _tmp11 = _tmp9*theta_r_dot;
    const double _tmp12 = _tmp9*theta_l_dot;
    const double _tmp25 = _tmp11 - _tmp12 + th1_dot;
    const double _tmp14 = _tmp25 + th2_dot;
    const double _tmp15 = _tmp0 + th2;
    const double _tmp16 = (1.0/2.0)*l1;
    const double _tmp17 = _tmp25 - th2_dot;
    const double _tmp18 = _tmp0 - th2;
    const double _tmp19 = th2_dot + th3_dot;
    const double _tmp20 = _tmp19 + _tmp25;
    const double _tmp21 = _tmp0 + _tmp2;
    const double _tmp22 = (1.0/2.0)*l2;
    const double _tmp23 = _tmp19 - _tmp25;
    const double _tmp24 = _tmp18 - th3;
    const double _tmp26 = _tmp10*_tmp8;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp4*nhgen_cos(_tmp0) + x_F;
    _blk_out[1] = _tmp4*nhgen_sin(_tmp0) + y_F;
    _blk_out[2] = h + l1*nhgen_sin(th2) + l2*nhgen_sin(_tmp2);
    _blk_out[3] = -_tmp16*(_tmp14*nhgen_sin(_tmp15) + _tmp17*nhgen_sin(_tmp18)) + _tmp22*(-_tmp20*nhgen_sin(_tmp21) + _tmp23*nhgen_sin(_tmp24)) + _tmp26*_tmp7 + _tmp5*_tmp6;
    _blk_out[4] = _tmp16*(_tmp14*nhgen_cos(_tmp15) + _tmp17*nhgen_cos(_tmp18)) + _tmp22*(_tmp20*nhgen_cos(_tmp21) - _tmp23*nhgen_cos(_tmp24)) - _tmp26*_tmp5 + _tmp6*_tmp7;
    _blk_out[5] = _tmp1*th2_dot + _tmp19*_tmp3;
    /* Total ops: 80 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_output(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_output(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_output(q, eta, p, out);
}

void spatial_mm_arm_output_packed(const double *restrict in, double *restrict out)
{
    one_arm_output(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_output_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_output_meta_ = {
    "arm_output", "tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r", 3, arm_output_args_,
    1, {6, 1}, 6, 80,
};

const nhgen_kernel_meta *spatial_mm_arm_output_meta(void)
{
    return &arm_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_decoupling: decoupling matrix Phi (arm)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (19) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = _tmp0 + th2;
    const double _tmp4 = th2 + th3;
    const double _tmp5 = _tmp0 + _tmp4;
    const double _tmp8 = _tmp0 - th2;
    const double _tmp10 = _tmp8 - th3;
    const double _tmp18 = nhgen_sin(_tmp10);
    const double _tmp19 = nhgen_sin(_tmp5);
    const double _tmp20 = (1.0/2.0)*l2;
    const double _tmp12 = _tmp20*(_tmp18 - _tmp19);
    const double _tmp13 = nhgen_cos(_tmp1);
    const double _tmp14 = nhgen_cos(_tmp5);
    const double _tmp21 = nhgen_cos(_tmp10);
    const double _tmp17 = _tmp20*(-_tmp14 + _tmp21);
    const double _tmp22 = nhgen_sin(_tmp1);
    const double _tmp23 = nhgen_sin(_tmp8);
    const double _tmp24 = (1.0/2.0)*l1;
    const double _tmp25 = nhgen_cos(_tmp8);
    const double _tmp26 = l2*nhgen_cos(_tmp4);
    /* Outputs */
    double _blk_out[9] = {0.0};
    _blk_out[0] = -_tmp20*(_tmp18 + _tmp19) - _tmp24*(_tmp22 + _tmp23);
    _blk_out[1] = _tmp12 + _tmp24*(-_tmp22 + _tmp23);
    _blk_out[2] = _tmp12;
    _blk_out[3] = _tmp20*(_tmp14 + _tmp21) + _tmp24*(_tmp13 + _tmp25);
    _blk_out[4] = -_tmp17 + (1.0/2.0)*l1*(_tmp13 - _tmp25);
    _blk_out[5] = -_tmp17;
    _blk_out[7] = _tmp26 + l1*nhgen_cos(th2);
    _blk_out[8] = _tmp26;
    /* Total ops: 44 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
    _out[7 * _ld] = _blk_out[7];
    _out[8 * _ld] = _blk_out[8];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_decoupling(q, eta, p, out);
}

void spatial_mm_arm_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_arm_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[9 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 9; ++j)
                out[(i0 + l) * 9 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_decoupling_meta_ = {
    "arm_decoupling", "decoupling matrix Phi (arm)", 3, arm_decoupling_args_,
    2, {3, 3}, 9, 44,
};

const nhgen_kernel_meta *spatial_mm_arm_decoupling_meta(void)
{
    return &arm_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_drift: drift of y^(r) = drift + Phi u (arm)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (33) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (r*r);
    const double _tmp5 = (1.0/b);
    const double _tmp7 = nhgen_cos(phi);
    const double _tmp8 = (1.0/(b*b));
    const double _tmp38 = _tmp0 + _tmp1 - 2*theta_l_dot*theta_r_dot;
    const double _tmp39 = _tmp4*_tmp8;
    const double _tmp47 = _tmp38*_tmp39;
    const double _tmp10 = -_tmp47*l;
    const double _tmp11 = phi + th1;
    const double _tmp12 = _tmp11 + th2;
    const double _tmp18 = (th2_dot*th2_dot);
    const double _tmp40 = theta_l_dot - theta_r_dot;
    const double _tmp41 = _tmp5*r;
    const double _tmp48 = _tmp40*_tmp41;
    const double _tmp20 = (1.0/2.0)*_tmp18 + (1.0/2.0)*_tmp47 + (1.0/2.0)*th1_dot*(-2*_tmp48 + th1_dot);
    const double _tmp43 = -_tmp48 + th1_dot;
    const double _tmp21 = _tmp20 + _tmp43*th2_dot;
    const double _tmp23 = _tmp11 - th2;
    const double _tmp44 = _tmp48 - th1_dot;
    const double _tmp24 = _tmp20 + _tmp44*th2_dot;
    const double _tmp26 = th2 + th3;
    const double _tmp27 = _tmp11 + _tmp26;
    const double _tmp32 = (th3_dot*th3_dot);
    const double _tmp45 = th2_dot*th3_dot;
    const double _tmp34 = (1.0/2.0)*_tmp32 + _tmp45;
    const double _tmp35 = l2*(-_tmp21 - _tmp34 + _tmp44*th3_dot);
    const double _tmp36 = _tmp23 - th3;
    const double _tmp37 = l2*(-_tmp24 - _tmp34 + _tmp43*th3_dot);
    const double _tmp46 = (1.0/2.0)*_tmp2*_tmp4*_tmp5;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = _tmp10*_tmp7 + _tmp3*_tmp46 + _tmp35*nhgen_cos(_tmp27) + _tmp37*nhgen_cos(_tmp36) - l1*(_tmp21*nhgen_cos(_tmp12) + _tmp24*nhgen_cos(_tmp23));
    _blk_out[1] = _tmp10*_tmp3 + _tmp35*nhgen_sin(_tmp27) + _tmp37*nhgen_sin(_tmp36) - _tmp46*_tmp7 - l1*(_tmp21*nhgen_sin(_tmp12) + _tmp24*nhgen_sin(_tmp23));
    _blk_out[2] = -_tmp18*l1*nhgen_sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp45)*nhgen_sin(_tmp26);
    /* Total ops: 99 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_drift(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_drift(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_drift(q, eta, p, out);
}

void spatial_mm_arm_drift_packed(const double *restrict in, double *restrict out)
{
    one_arm_drift(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_drift_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_drift_meta_ = {
    "arm_drift", "drift of y^(r) = drift + Phi u (arm)", 3, arm_drift_args_,
    1, {3, 1}, 3, 99,
};

const nhgen_kernel_meta *spatial_mm_arm_drift_meta(void)
{
    return &arm_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_det_decoupling: det Phi (arm)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_det_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -l1*l2*(l1*nhgen_cos(th2) + l2*nhgen_cos(th2 + th3))*nhgen_sin(th3);
    /* Total ops: 11 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_det_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_det_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_det_decoupling(q, eta, p, out);
}

void spatial_mm_arm_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_arm_det_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_det_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_det_decoupling_meta_ = {
    "arm_det_decoupling", "det Phi (arm)", 3, arm_det_decoupling_args_,
    0, {1, 1}, 1, 11,
};

const nhgen_kernel_meta *spatial_mm_arm_det_decoupling_meta(void)
{
    return &arm_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_det_factors: factors of det Phi (arm), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_det_factors(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = l1;
    _blk_out[1] = l2;
    _blk_out[2] = nhgen_sin(th3);
    _blk_out[3] = l1*nhgen_cos(th2) + l2*nhgen_cos(th2 + th3);
    /* Total ops: 7 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_det_factors(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_det_factors(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_det_factors(q, eta, p, out);
}

void spatial_mm_arm_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_arm_det_factors(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_det_factors_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_det_factors_meta_ = {
    "arm_det_factors", "factors of det Phi (arm), ordered as the manifest's singular_set", 3, arm_det_factors_args_,
    1, {4, 1}, 4, 7,
};

const nhgen_kernel_meta *spatial_mm_arm_det_factors_meta(void)
{
    return &arm_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * arm_det_factors_D_q: Jacobian of the det Phi factors (arm) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_arm_det_factors_D_q(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = l2*nhgen_sin(th2 + th3);
    /* Outputs */
    double _blk_out[24] = {0.0};
    _blk_out[17] = nhgen_cos(th3);
    _blk_out[22] = -_tmp0 - l1*nhgen_sin(th2);
    _blk_out[23] = -_tmp0;
    /* Total ops: 9 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_arm_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_arm_det_factors_D_q(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_arm_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_arm_det_factors_D_q(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_arm_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_arm_det_factors_D_q(q, eta, p, out);
}

void spatial_mm_arm_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_arm_det_factors_D_q(in + 0, in + 6, in + 11, out);
}

void spatial_mm_arm_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[24 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_arm_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 24; ++j)
                out[(i0 + l) * 24 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta arm_det_factors_D_q_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta arm_det_factors_D_q_meta_ = {
    "arm_det_factors_D_q", "Jacobian of the det Phi factors (arm) with respect to q", 3, arm_det_factors_D_q_args_,
    2, {4, 6}, 24, 9,
};

const nhgen_kernel_meta *spatial_mm_arm_det_factors_D_q_meta(void)
{
    return &arm_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_output: mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double h = _p[10 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (28) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = l1*nhgen_cos(th2);
    const double _tmp2 = th2 + th3;
    const double _tmp3 = l2*nhgen_cos(_tmp2);
    const double _tmp4 = _tmp1 + _tmp3;
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp6 = (1.0/2.0)*r*(theta_l_dot + theta_r_dot);
    const double _tmp7 = nhgen_sin(phi);
    const double _tmp8 = theta_l_dot - theta_r_dot;
    const double _tmp9 = r/b;
    const double _tmp10 = _tmp9*l;
    const double _tmp27 = _tmp10*_tmp8;
    const double _tmp11 = _tmp27*_tmp7 + _tmp5*_tmp6;
    const double _tmp12 = -_tmp27*_tmp5 + _tmp6*_tmp7;
    const double _tmp13 = _tmp9*theta_r_dot;
    const double _tmp14 = _tmp9*theta_l_dot;
    const double _tmp28 = _tmp13 - _tmp14 + th1_dot;
    const double _tmp16 = _tmp28 - th2_dot;
    const double _tmp17 = _tmp0 - th2;
    const double _tmp18 = (1.0/2.0)*l1;
    const double _tmp19 = _tmp28 + th2_dot;
    const double _tmp20 = _tmp0 + th2;
    const double _tmp21 = th2_dot + th3_dot;
    const double _tmp22 = _tmp21 - _tmp28;
    const double _tmp23 = _tmp17 - th3;
    const double _tmp24 = (1.0/2.0)*l2;
    const double _tmp25 = _tmp21 + _tmp28;
    const double _tmp26 = _tmp0 + _tmp2;
    /* Outputs */
    double _blk_out[10] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = _tmp4*nhgen_cos(_tmp0) + x_F;
    _blk_out[3] = _tmp4*nhgen_sin(_tmp0) + y_F;
    _blk_out[4] = h + l1*nhgen_sin(th2) + l2*nhgen_sin(_tmp2);
    _blk_out[5] = _tmp11;
    _blk_out[6] = _tmp12;
    _blk_out[7] = _tmp11 - _tmp18*(_tmp16*nhgen_sin(_tmp17) + _tmp19*nhgen_sin(_tmp20)) + _tmp24*(_tmp22*nhgen_sin(_tmp23) - _tmp25*nhgen_sin(_tmp26));
    _blk_out[8] = _tmp12 + _tmp18*(_tmp16*nhgen_cos(_tmp17) + _tmp19*nhgen_cos(_tmp20)) + _tmp24*(-_tmp22*nhgen_cos(_tmp23) + _tmp25*nhgen_cos(_tmp26));
    _blk_out[9] = _tmp1*th2_dot + _tmp21*_tmp3;
    /* Total ops: 80 */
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

void spatial_mm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_output(q, eta, p, out);
}

void spatial_mm_task_output_packed(const double *restrict in, double *restrict out)
{
    one_task_output(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[10 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 10; ++j)
                out[(i0 + l) * 10 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_output_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_output_meta_ = {
    "task_output", "mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r", 3, task_output_args_,
    1, {10, 1}, 10, 80,
};

const nhgen_kernel_meta *spatial_mm_task_output_meta(void)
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
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (36) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp40 = 2*_tmp4*l;
    const double _tmp41 = _tmp3*_tmp40;
    const double _tmp42 = (1.0/2.0)*r;
    const double _tmp7 = _tmp42*(_tmp0 + _tmp41);
    const double _tmp43 = _tmp0*_tmp40;
    const double _tmp10 = _tmp42*(_tmp3 + _tmp43);
    const double _tmp11 = phi + th1;
    const double _tmp12 = _tmp11 + th2;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp16 = _tmp11 - th2;
    const double _tmp17 = nhgen_sin(_tmp16);
    const double _tmp18 = th2 + th3;
    const double _tmp19 = _tmp11 + _tmp18;
    const double _tmp20 = nhgen_sin(_tmp19);
    const double _tmp22 = _tmp16 - th3;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp44 = l1*(_tmp13 + _tmp17);
    const double _tmp45 = l2*(_tmp20 + _tmp23);
    const double _tmp46 = _tmp4*_tmp42;
    const double _tmp24 = _tmp46*(_tmp44 + _tmp45);
    const double _tmp47 = (1.0/2.0)*l2;
    const double _tmp31 = _tmp47*(-_tmp20 + _tmp23);
    const double _tmp32 = nhgen_cos(_tmp12);
    const double _tmp33 = nhgen_cos(_tmp16);
    const double _tmp34 = nhgen_cos(_tmp19);
    const double _tmp35 = nhgen_cos(_tmp22);
    const double _tmp48 = l1*(_tmp32 + _tmp33);
    const double _tmp49 = l2*(_tmp34 + _tmp35);
    const double _tmp36 = _tmp46*(_tmp48 + _tmp49);
    const double _tmp39 = _tmp47*(-_tmp34 + _tmp35);
    const double _tmp50 = _tmp0 - _tmp41;
    const double _tmp51 = _tmp3 - _tmp43;
    const double _tmp52 = l2*nhgen_cos(_tmp18);
    /* Outputs */
    double _blk_out[25] = {0.0};
    _blk_out[0] = _tmp7;
    _blk_out[1] = _tmp42*_tmp50;
    _blk_out[5] = _tmp42*_tmp51;
    _blk_out[6] = _tmp10;
    _blk_out[10] = _tmp24 + _tmp7;
    _blk_out[11] = -_tmp24 + (1.0/2.0)*_tmp50*r;
    _blk_out[12] = -1.0/2.0*_tmp44 - 1.0/2.0*_tmp45;
    _blk_out[13] = _tmp31 + (1.0/2.0)*l1*(-_tmp13 + _tmp17);
    _blk_out[14] = _tmp31;
    _blk_out[15] = -_tmp36 + (1.0/2.0)*_tmp51*r;
    _blk_out[16] = _tmp10 + _tmp36;
    _blk_out[17] = (1.0/2.0)*_tmp48 + (1.0/2.0)*_tmp49;
    _blk_out[18] = -_tmp39 + (1.0/2.0)*l1*(_tmp32 - _tmp33);
    _blk_out[19] = -_tmp39;
    _blk_out[23] = _tmp52 + l1*nhgen_cos(th2);
    _blk_out[24] = _tmp52;
    /* Total ops: 77 */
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

void spatial_mm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_decoupling(q, eta, p, out);
}

void spatial_mm_task_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[25 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 25; ++j)
                out[(i0 + l) * 25 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_decoupling_meta_ = {
    "task_decoupling", "decoupling matrix Phi (task)", 3, task_decoupling_args_,
    2, {5, 5}, 25, 77,
};

const nhgen_kernel_meta *spatial_mm_task_decoupling_meta(void)
{
    return &task_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_drift: drift of y^(r) = drift + Phi u (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (35) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (r*r);
    const double _tmp5 = (1.0/b);
    const double _tmp7 = nhgen_cos(phi);
    const double _tmp8 = (1.0/(b*b));
    const double _tmp40 = _tmp0 + _tmp1 - 2*theta_l_dot*theta_r_dot;
    const double _tmp41 = _tmp4*_tmp8;
    const double _tmp49 = _tmp40*_tmp41;
    const double _tmp10 = -_tmp49*l;
    const double _tmp42 = (1.0/2.0)*_tmp2*_tmp4*_tmp5;
    const double _tmp11 = _tmp10*_tmp7 + _tmp3*_tmp42;
    const double _tmp12 = _tmp10*_tmp3 - _tmp42*_tmp7;
    const double _tmp13 = phi + th1;
    const double _tmp14 = _tmp13 - th2;
    const double _tmp20 = (th2_dot*th2_dot);
    const double _tmp43 = theta_l_dot - theta_r_dot;
    const double _tmp44 = _tmp5*r;
    const double _tmp50 = _tmp43*_tmp44;
    const double _tmp22 = (1.0/2.0)*_tmp20 + (1.0/2.0)*_tmp49 + (1.0/2.0)*th1_dot*(-2*_tmp50 + th1_dot);
    const double _tmp46 = _tmp50 - th1_dot;
    const double _tmp23 = _tmp22 + _tmp46*th2_dot;
    const double _tmp25 = _tmp13 + th2;
    const double _tmp47 = -_tmp50 + th1_dot;
    const double _tmp26 = _tmp22 + _tmp47*th2_dot;
    const double _tmp28 = _tmp14 - th3;
    const double _tmp33 = (th3_dot*th3_dot);
    const double _tmp48 = th2_dot*th3_dot;
    const double _tmp35 = (1.0/2.0)*_tmp33 + _tmp48;
    const double _tmp36 = l2*(-_tmp23 - _tmp35 + _tmp47*th3_dot);
    const double _tmp37 = th2 + th3;
    const double _tmp38 = _tmp13 + _tmp37;
    const double _tmp39 = l2*(-_tmp26 - _tmp35 + _tmp46*th3_dot);
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = _tmp11;
    _blk_out[1] = _tmp12;
    _blk_out[2] = _tmp11 + _tmp36*nhgen_cos(_tmp28) + _tmp39*nhgen_cos(_tmp38) - l1*(_tmp23*nhgen_cos(_tmp14) + _tmp26*nhgen_cos(_tmp25));
    _blk_out[3] = _tmp12 + _tmp36*nhgen_sin(_tmp28) + _tmp39*nhgen_sin(_tmp38) - l1*(_tmp23*nhgen_sin(_tmp14) + _tmp26*nhgen_sin(_tmp25));
    _blk_out[4] = -_tmp20*l1*nhgen_sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp48)*nhgen_sin(_tmp37);
    /* Total ops: 99 */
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

void spatial_mm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_drift(q, eta, p, out);
}

void spatial_mm_task_drift_packed(const double *restrict in, double *restrict out)
{
    one_task_drift(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_drift_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_drift_meta_ = {
    "task_drift", "drift of y^(r) = drift + Phi u (task)", 3, task_drift_args_,
    1, {5, 1}, 5, 99,
};

const nhgen_kernel_meta *spatial_mm_task_drift_meta(void)
{
    return &task_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_decoupling: det Phi (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -l*l1*l2*(r*r)*(l1*nhgen_cos(th2) + l2*nhgen_cos(th2 + th3))*nhgen_sin(th3)/b;
    /* Total ops: 15 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_det_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_det_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_decoupling(q, eta, p, out);
}

void spatial_mm_task_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_det_decoupling(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_decoupling_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_det_decoupling_meta_ = {
    "task_det_decoupling", "det Phi (task)", 3, task_det_decoupling_args_,
    0, {1, 1}, 1, 15,
};

const nhgen_kernel_meta *spatial_mm_task_det_decoupling_meta(void)
{
    return &task_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_factors: factors of det Phi (task), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_factors(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[7] = {0.0};
    _blk_out[0] = l;
    _blk_out[1] = l1;
    _blk_out[2] = l2;
    _blk_out[3] = nhgen_sin(th3);
    _blk_out[4] = r;
    _blk_out[5] = l1*nhgen_cos(th2) + l2*nhgen_cos(th2 + th3);
    _blk_out[6] = b;
    /* Total ops: 7 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
    _out[6 * _ld] = _blk_out[6];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_det_factors(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_det_factors(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors(q, eta, p, out);
}

void spatial_mm_task_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[7 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 7; ++j)
                out[(i0 + l) * 7 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_meta_ = {
    "task_det_factors", "factors of det Phi (task), ordered as the manifest's singular_set", 3, task_det_factors_args_,
    1, {7, 1}, 7, 7,
};

const nhgen_kernel_meta *spatial_mm_task_det_factors_meta(void)
{
    return &task_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_factors_D_q: Jacobian of the det Phi factors (task) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_factors_D_q(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double l1 = _p[18 * _ld];
    const double l2 = _p[27 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = l2*nhgen_sin(th2 + th3);
    /* Outputs */
    double _blk_out[42] = {0.0};
    _blk_out[23] = nhgen_cos(th3);
    _blk_out[34] = -_tmp0 - l1*nhgen_sin(th2);
    _blk_out[35] = -_tmp0;
    /* Total ops: 9 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_det_factors_D_q(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_det_factors_D_q(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors_D_q(q, eta, p, out);
}

void spatial_mm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors_D_q(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[42 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 42; ++j)
                out[(i0 + l) * 42 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_D_q_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_D_q_meta_ = {
    "task_det_factors_D_q", "Jacobian of the det Phi factors (task) with respect to q", 3, task_det_factors_D_q_args_,
    2, {7, 6}, 42, 9,
};

const nhgen_kernel_meta *spatial_mm_task_det_factors_D_q_meta(void)
{
    return &task_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' + G' (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double l2 = _p[27 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    const double g = _p[32 * _ld];
    /* Intermediate terms (224) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp246 = 2*_tmp4;
    const double _tmp247 = _tmp246*l;
    const double _tmp248 = _tmp247*_tmp3;
    const double _tmp360 = (1.0/2.0)*r;
    const double _tmp8 = _tmp360*(_tmp0 + _tmp248);
    const double _tmp250 = _tmp0*_tmp247;
    const double _tmp11 = _tmp360*(_tmp250 + _tmp3);
    const double _tmp12 = th1 + th2;
    const double _tmp13 = _tmp12 + phi;
    const double _tmp14 = nhgen_sin(_tmp13);
    const double _tmp17 = th1 - th2;
    const double _tmp18 = _tmp17 + phi;
    const double _tmp19 = nhgen_sin(_tmp18);
    const double _tmp20 = th2 + th3;
    const double _tmp21 = _tmp20 + th1;
    const double _tmp22 = _tmp21 + phi;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp25 = _tmp18 - th3;
    const double _tmp26 = nhgen_sin(_tmp25);
    const double _tmp251 = l1*(_tmp14 + _tmp19);
    const double _tmp252 = l2*(_tmp23 + _tmp26);
    const double _tmp253 = _tmp360*_tmp4;
    const double _tmp27 = _tmp253*(_tmp251 + _tmp252);
    const double _tmp254 = (1.0/2.0)*l2;
    const double _tmp34 = _tmp254*(-_tmp23 + _tmp26);
    const double _tmp35 = nhgen_cos(_tmp13);
    const double _tmp36 = nhgen_cos(_tmp18);
    const double _tmp37 = nhgen_cos(_tmp22);
    const double _tmp38 = nhgen_cos(_tmp25);
    const double _tmp255 = l1*(_tmp35 + _tmp36);
    const double _tmp256 = l2*(_tmp37 + _tmp38);
    const double _tmp39 = _tmp253*(_tmp255 + _tmp256);
    const double _tmp42 = _tmp254*(-_tmp37 + _tmp38);
    const double _tmp43 = nhgen_cos(th2);
    const double _tmp45 = nhgen_cos(_tmp20);
    const double _tmp47 = (theta_l_dot*theta_l_dot);
    const double _tmp48 = (theta_r_dot*theta_r_dot);
    const double _tmp49 = _tmp47 - _tmp48;
    const double _tmp50 = (r*r);
    const double _tmp53 = (1.0/(b*b));
    const double _tmp361 = theta_l_dot*theta_r_dot;
    const double _tmp374 = 2*_tmp361;
    const double _tmp257 = -_tmp374 + _tmp47 + _tmp48;
    const double _tmp258 = _tmp50*_tmp53;
    const double _tmp259 = _tmp258*l;
    const double _tmp56 = -_tmp257*_tmp259;
    const double _tmp260 = (1.0/2.0)*_tmp4;
    const double _tmp261 = _tmp260*_tmp49*_tmp50;
    const double _tmp57 = _tmp0*_tmp56 + _tmp261*_tmp3;
    const double _tmp58 = -_tmp0*_tmp261 + _tmp3*_tmp56;
    const double _tmp64 = (th2_dot*th2_dot);
    const double _tmp262 = (1.0/2.0)*_tmp64;
    const double _tmp263 = (1.0/2.0)*_tmp53;
    const double _tmp264 = _tmp263*_tmp50;
    const double _tmp362 = theta_l_dot - theta_r_dot;
    const double _tmp267 = _tmp4*r;
    const double _tmp363 = _tmp267*_tmp362;
    const double _tmp269 = (1.0/2.0)*th1_dot;
    const double _tmp71 = _tmp257*_tmp264 + _tmp262 + _tmp269*(-2*_tmp363 + th1_dot);
    const double _tmp376 = _tmp363 - th1_dot;
    const double _tmp385 = _tmp376*th2_dot;
    const double _tmp72 = _tmp385 + _tmp71;
    const double _tmp74 = -_tmp385 + _tmp71;
    const double _tmp80 = (th3_dot*th3_dot);
    const double _tmp272 = th2_dot*th3_dot;
    const double _tmp83 = _tmp272 + (1.0/2.0)*_tmp80;
    const double _tmp386 = _tmp376*th3_dot;
    const double _tmp84 = l2*(-_tmp386 - _tmp72 - _tmp83);
    const double _tmp85 = l2*(_tmp386 - _tmp74 - _tmp83);
    const double _tmp86 = nhgen_sin(th2);
    const double _tmp87 = nhgen_sin(_tmp20);
    const double _tmp89 = nhgen_sin(th1);
    const double _tmp273 = l1*m2;
    const double _tmp91 = _tmp273 + lc1*m1;
    const double _tmp274 = (lc1*lc1)*m1;
    const double _tmp275 = m1 + m2 + mt;
    const double _tmp276 = 2*_tmp275;
    const double _tmp277 = (l1*l1);
    const double _tmp278 = (lc2*lc2);
    const double _tmp279 = m2*(_tmp277 + _tmp278);
    const double _tmp110 = _tmp263*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp274 + _tmp276*(l*l) + _tmp279);
    const double _tmp280 = _tmp278*m2;
    const double _tmp111 = -I2_xx + I2_zz + _tmp280;
    const double _tmp281 = 2*th2;
    const double _tmp113 = _tmp281 + 2*th3;
    const double _tmp114 = nhgen_cos(_tmp113);
    const double _tmp116 = _tmp274 + _tmp277*m2;
    const double _tmp117 = -I1_xx + I1_zz + _tmp116;
    const double _tmp118 = nhgen_cos(_tmp281);
    const double _tmp120 = nhgen_sin(_tmp281);
    const double _tmp122 = nhgen_sin(_tmp113);
    const double _tmp124 = nhgen_cos(th1);
    const double _tmp282 = _tmp43*_tmp91;
    const double _tmp283 = lc2*m2;
    const double _tmp284 = _tmp283*_tmp45;
    const double _tmp285 = _tmp282 + _tmp284;
    const double _tmp286 = _tmp124*_tmp285;
    const double _tmp287 = _tmp286*l;
    const double _tmp288 = _tmp273*lc2;
    const double _tmp289 = 2*_tmp288;
    const double _tmp290 = _tmp289*_tmp43;
    const double _tmp291 = I1_xz*_tmp120 + I2_xz*_tmp122;
    const double _tmp292 = _tmp290*_tmp45 + _tmp291;
    const double _tmp130 = _tmp258*(2*_tmp287 + _tmp292);
    const double _tmp293 = 4*_tmp110;
    const double _tmp294 = _tmp111*_tmp114;
    const double _tmp295 = _tmp117*_tmp118;
    const double _tmp296 = _tmp294 + _tmp295;
    const double _tmp297 = 2*_tmp296*_tmp53;
    const double _tmp298 = _tmp275 + m0;
    const double _tmp364 = _tmp293 + _tmp297;
    const double _tmp131 = _tmp130 + (1.0/4.0)*_tmp50*(_tmp298 + _tmp364);
    const double _tmp134 = -_tmp130 + (1.0/4.0)*_tmp50*(_tmp298 - _tmp364);
    const double _tmp137 = (1.0/2.0)*I1_xx + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp274 + (1.0/2.0)*_tmp279;
    const double _tmp138 = _tmp267*(_tmp137 + _tmp287 + _tmp292);
    const double _tmp299 = _tmp296*_tmp4;
    const double _tmp300 = _tmp285*_tmp89;
    const double _tmp139 = -_tmp138 - _tmp360*(_tmp299 + _tmp300);
    const double _tmp301 = I2_yz*_tmp45;
    const double _tmp302 = _tmp283*_tmp89;
    const double _tmp303 = I2_xy + _tmp302*l;
    const double _tmp148 = _tmp267*(_tmp301 + _tmp303*_tmp87);
    const double _tmp304 = _tmp124*_tmp360;
    const double _tmp305 = _tmp283*_tmp304*_tmp87;
    const double _tmp149 = _tmp148 - _tmp305;
    const double _tmp306 = I1_yz*_tmp43;
    const double _tmp307 = _tmp91*l;
    const double _tmp153 = _tmp267*(_tmp306 + _tmp86*(I1_xy + _tmp307*_tmp89));
    const double _tmp308 = _tmp86*_tmp91;
    const double _tmp309 = _tmp304*_tmp308;
    const double _tmp154 = _tmp149 + _tmp153 - _tmp309;
    const double _tmp155 = _tmp138 + _tmp360*(_tmp299 - _tmp300);
    const double _tmp156 = _tmp148 + _tmp305;
    const double _tmp157 = -_tmp153 - _tmp156 - _tmp309;
    const double _tmp161 = _tmp281 + th3;
    const double _tmp162 = I2_xy*_tmp87 + _tmp301;
    const double _tmp163 = -I1_xy*_tmp86 - _tmp162 - _tmp306;
    const double _tmp165 = I2_yy + _tmp280;
    const double _tmp310 = nhgen_cos(th3);
    const double _tmp311 = _tmp288*_tmp310;
    const double _tmp166 = _tmp165 + _tmp311;
    const double _tmp312 = I2_yz*_tmp87;
    const double _tmp171 = _tmp246*(_tmp303*_tmp45 - _tmp312);
    const double _tmp313 = _tmp124*_tmp284;
    const double _tmp172 = _tmp171 - _tmp313;
    const double _tmp175 = -_tmp247*_tmp300 + _tmp286;
    const double _tmp179 = _tmp20 - th1;
    const double _tmp314 = _tmp91*nhgen_cos(_tmp17);
    const double _tmp315 = _tmp283*nhgen_cos(_tmp179);
    const double _tmp181 = _tmp314 + _tmp315;
    const double _tmp316 = _tmp91*nhgen_cos(_tmp12);
    const double _tmp317 = _tmp283*nhgen_cos(_tmp21);
    const double _tmp184 = _tmp316 + _tmp317;
    const double _tmp185 = _tmp181 + _tmp184 + _tmp276*l;
    const double _tmp318 = _tmp302*_tmp87;
    const double _tmp319 = _tmp283*l;
    const double _tmp320 = 2*_tmp124;
    const double _tmp321 = _tmp111*_tmp122;
    const double _tmp322 = 2*I2_xz*_tmp114;
    const double _tmp366 = _tmp321 - _tmp322;
    const double _tmp324 = _tmp319*_tmp320*_tmp87 + _tmp366;
    const double _tmp367 = _tmp324*_tmp4;
    const double _tmp197 = _tmp318 + _tmp367;
    const double _tmp325 = I1_xy*_tmp43 - I1_yz*_tmp86;
    const double _tmp199 = _tmp246*_tmp325;
    const double _tmp201 = nhgen_sin(_tmp21);
    const double _tmp203 = nhgen_sin(_tmp179);
    const double _tmp326 = _tmp319*(_tmp201 + _tmp203);
    const double _tmp204 = _tmp246*(_tmp326 + _tmp366);
    const double _tmp205 = _tmp204 - _tmp317;
    const double _tmp327 = nhgen_sin(_tmp161);
    const double _tmp328 = nhgen_sin(th3);
    const double _tmp329 = _tmp288*(_tmp327 + _tmp328);
    const double _tmp209 = _tmp246*_tmp329;
    const double _tmp210 = _tmp205 + _tmp209 + _tmp315;
    const double _tmp220 = nhgen_sin(_tmp17);
    const double _tmp222 = nhgen_sin(_tmp12);
    const double _tmp330 = _tmp307*(-_tmp220 + _tmp222);
    const double _tmp331 = -2*I1_xz*_tmp118 + _tmp117*_tmp120 + _tmp289*_tmp327;
    const double _tmp223 = _tmp246*(_tmp330 + _tmp331);
    const double _tmp224 = _tmp181 + _tmp205 + _tmp223 - _tmp316;
    const double _tmp226 = -_tmp171 - _tmp313;
    const double _tmp332 = _tmp247*_tmp89;
    const double _tmp227 = _tmp282*_tmp332 + _tmp286;
    const double _tmp228 = _tmp227 + _tmp284*_tmp332;
    const double _tmp230 = _tmp318 - _tmp367;
    const double _tmp231 = _tmp204 - _tmp315;
    const double _tmp232 = _tmp209 + _tmp231 + _tmp317;
    const double _tmp234 = _tmp184 + _tmp223 + _tmp231 - _tmp314;
    const double _tmp236 = I2_xy*_tmp45 - _tmp312;
    const double _tmp240 = _tmp329 + _tmp366;
    const double _tmp241 = _tmp331 + _tmp366;
    const double _tmp333 = _tmp0 - _tmp248;
    const double _tmp334 = -_tmp250 + _tmp3;
    const double _tmp335 = _tmp45*l2;
    const double _tmp336 = _tmp64*l1;
    const double _tmp337 = 2*_tmp272 + _tmp80;
    const double _tmp338 = _tmp300*_tmp4*_tmp50;
    const double _tmp341 = (1.0/2.0)*_tmp337;
    const double _tmp343 = _tmp185*_tmp264;
    const double _tmp368 = _tmp175*th1_dot;
    const double _tmp344 = _tmp210*th3_dot + _tmp224*th2_dot - 2*_tmp368;
    const double _tmp345 = _tmp246*_tmp288*_tmp43*_tmp87;
    const double _tmp346 = 2*th3_dot;
    const double _tmp347 = _tmp308*_tmp89;
    const double _tmp348 = _tmp307*_tmp320*_tmp86 + _tmp331;
    const double _tmp349 = 2*th2_dot;
    const double _tmp350 = _tmp228*th1_dot;
    const double _tmp351 = _tmp232*th3_dot + _tmp234*th2_dot + 2*_tmp350;
    const double _tmp353 = _tmp241*th2_dot;
    const double _tmp354 = _tmp290*_tmp87;
    const double _tmp355 = (1.0/2.0)*(th1_dot*th1_dot);
    const double _tmp356 = _tmp258*_tmp361;
    const double _tmp357 = _tmp45*g;
    const double _tmp369 = _tmp362*r;
    const double _tmp358 = -4*_tmp369*th1_dot;
    const double _tmp359 = (1.0/4.0)*_tmp4;
    const double _tmp372 = _tmp348*_tmp4;
    const double _tmp378 = _tmp334*_tmp360;
    const double _tmp381 = _tmp253*_tmp362;
    const double _tmp382 = _tmp354 + _tmp366;
    /* Outputs */
    double _blk_Phi[25] = {0.0};
    _blk_Phi[0] = _tmp8;
    _blk_Phi[1] = _tmp333*_tmp360;
    _blk_Phi[5] = _tmp378;
    _blk_Phi[6] = _tmp11;
    _blk_Phi[10] = _tmp27 + _tmp8;
    _blk_Phi[11] = -_tmp27 + (1.0/2.0)*_tmp333*r;
    _blk_Phi[12] = -1.0/2.0*_tmp251 - 1.0/2.0*_tmp252;
    _blk_Phi[13] = _tmp34 + (1.0/2.0)*l1*(-_tmp14 + _tmp19);
    _blk_Phi[14] = _tmp34;
    _blk_Phi[15] = _tmp378 - _tmp39;
    _blk_Phi[16] = _tmp11 + _tmp39;
    _blk_Phi[17] = (1.0/2.0)*_tmp255 + (1.0/2.0)*_tmp256;
    _blk_Phi[18] = -_tmp42 + (1.0/2.0)*l1*(_tmp35 - _tmp36);
    _blk_Phi[19] = -_tmp42;
    _blk_Phi[23] = _tmp335 + _tmp43*l1;
    _blk_Phi[24] = _tmp335;
    double _blk_drift[5] = {0.0};
    _blk_drift[0] = _tmp57;
    _blk_drift[1] = _tmp58;
    _blk_drift[2] = _tmp37*_tmp85 + _tmp38*_tmp84 + _tmp57 - l1*(_tmp35*_tmp74 + _tmp36*_tmp72);
    _blk_drift[3] = _tmp23*_tmp85 + _tmp26*_tmp84 + _tmp58 - l1*(_tmp14*_tmp74 + _tmp19*_tmp72);
    _blk_drift[4] = -_tmp336*_tmp86 - _tmp87*l2*(_tmp337 + _tmp64);
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp131 + _tmp338;
    _blk_Mr[1] = _tmp134;
    _blk_Mr[2] = _tmp139;
    _blk_Mr[3] = _tmp154;
    _blk_Mr[4] = _tmp149;
    _blk_Mr[5] = _tmp134;
    _blk_Mr[6] = _tmp131 - _tmp338;
    _blk_Mr[7] = _tmp155;
    _blk_Mr[8] = _tmp157;
    _blk_Mr[9] = -_tmp156;
    _blk_Mr[10] = _tmp139;
    _blk_Mr[11] = _tmp155;
    _blk_Mr[12] = _tmp137 + _tmp288*(_tmp310 + nhgen_cos(_tmp161)) + _tmp291 + (1.0/2.0)*_tmp294 + (1.0/2.0)*_tmp295;
    _blk_Mr[13] = _tmp163;
    _blk_Mr[14] = -_tmp162;
    _blk_Mr[15] = _tmp154;
    _blk_Mr[16] = _tmp157;
    _blk_Mr[17] = _tmp163;
    _blk_Mr[18] = I1_yy + _tmp116 + _tmp165 + 2*_tmp311;
    _blk_Mr[19] = _tmp166;
    _blk_Mr[20] = _tmp149;
    _blk_Mr[21] = -_tmp156;
    _blk_Mr[22] = -_tmp162;
    _blk_Mr[23] = _tmp166;
    _blk_Mr[24] = _tmp165;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = r*(_tmp172*_tmp341 + _tmp262*(_tmp172 + _tmp199 + _tmp282*(-_tmp124 + 2*_tmp4*_tmp89*l)) + _tmp269*(_tmp346*(_tmp197 + _tmp345) + _tmp349*(_tmp197 + _tmp347 + _tmp372) - _tmp368) + _tmp343*(_tmp361 - _tmp48) - _tmp344*_tmp381);
    _blk_Vr[1] = r*(_tmp226*_tmp341 + _tmp262*(-_tmp171 - _tmp199 - _tmp227) + _tmp269*(_tmp346*(_tmp230 - _tmp345) + _tmp349*(_tmp230 + _tmp347 - _tmp372) - _tmp350) + _tmp343*(_tmp361 - _tmp47) + _tmp351*_tmp381);
    _blk_Vr[2] = -_tmp236*_tmp337 - _tmp259*_tmp300*_tmp374 + _tmp260*(2*_tmp369*(_tmp240*th3_dot + _tmp353) + _tmp50*(-_tmp175*_tmp47 + _tmp228*_tmp48)) + _tmp64*(-_tmp236 - _tmp325) + th1_dot*(-_tmp353 - _tmp382*th3_dot);
    _blk_Vr[3] = _tmp241*_tmp355 + _tmp282*g + _tmp283*(-_tmp328*_tmp337*l1 + _tmp357) - _tmp356*(_tmp241 + _tmp326 + _tmp330) + _tmp359*(_tmp241*_tmp358 + _tmp50*(_tmp224*_tmp47 + _tmp234*_tmp48));
    _blk_Vr[4] = _tmp283*(_tmp328*_tmp336 + _tmp357) + _tmp355*_tmp382 - _tmp356*(_tmp240 + _tmp326) + _tmp359*(_tmp240*_tmp358 + _tmp50*(_tmp210*_tmp47 + _tmp232*_tmp48));
    double _blk_e[5];
    _blk_e[0] = _v[0 * _ld] - _blk_drift[0];
    _blk_e[1] = _v[1 * _ld] - _blk_drift[1];
    _blk_e[2] = _v[2 * _ld] - _blk_drift[2];
    _blk_e[3] = _v[3 * _ld] - _blk_drift[3];
    _blk_e[4] = _v[4 * _ld] - _blk_drift[4];
    double _blk_uu[5];
    /* _uu = _Phi^-1 _e (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Phi[0];
        const double _a0_1 = _blk_Phi[1];
        const double _a0_2 = _blk_Phi[2];
        const double _a0_3 = _blk_Phi[3];
        const double _a0_4 = _blk_Phi[4];
        const double _a1_0 = _blk_Phi[5];
        const double _a1_1 = _blk_Phi[6];
        const double _a1_2 = _blk_Phi[7];
        const double _a1_3 = _blk_Phi[8];
        const double _a1_4 = _blk_Phi[9];
        const double _a2_0 = _blk_Phi[10];
        const double _a2_1 = _blk_Phi[11];
        const double _a2_2 = _blk_Phi[12];
        const double _a2_3 = _blk_Phi[13];
        const double _a2_4 = _blk_Phi[14];
        const double _a3_0 = _blk_Phi[15];
        const double _a3_1 = _blk_Phi[16];
        const double _a3_2 = _blk_Phi[17];
        const double _a3_3 = _blk_Phi[18];
        const double _a3_4 = _blk_Phi[19];
        const double _a4_0 = _blk_Phi[20];
        const double _a4_1 = _blk_Phi[21];
        const double _a4_2 = _blk_Phi[22];
        const double _a4_3 = _blk_Phi[23];
        const double _a4_4 = _blk_Phi[24];
        const double _b0_0 = _blk_e[0];
        const double _b1_0 = _blk_e[1];
        const double _b2_0 = _blk_e[2];
        const double _b3_0 = _blk_e[3];
        const double _b4_0 = _blk_e[4];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a1_1*_a1_2;
        const double _s128 = _a1_3*_a2_1;
        const double _s129 = _s128 + _s88;
        const double _s130 = _s127 + _s129;
        const double _s131 = _a1_1*_a2_2;
        const double _s132 = _a2_1*_a2_3;
        const double _s133 = _s132 + _s58;
        const double _s134 = _s131 + _s133;
        const double _s135 = _a1_1*_a4_2;
        const double _s136 = _a2_1*_a4_3 + _s66;
        const double _s137 = _s135 + _s136;
        const double _s138 = _a0_2*_a1_1;
        const double _s139 = _a0_3*_a2_1 + _s138;
        const double _s140 = _a2_3 + _a4_4;
        const double _s141 = -_s140;
        const double _s142 = _a1_3*_a2_2;
        const double _s143 = _a1_4*_a4_2;
        const double _s144 = _s142 + _s143;
        const double _s145 = _a2_4*_a4_3;
        const double _s146 = -_a2_3*_a4_4 + _s145;
        const double _s147 = -_a1_2*_s141 - _s144 - _s146;
        const double _s148 = _a2_2*_a2_3;
        const double _s149 = _a2_2*_a4_3;
        const double _s150 = _a2_3*_a4_4 - _s145;
        const double _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144;
        const double _s152 = -_a1_2 - _s140;
        const double _s153 = _s127 + _s89;
        const double _s154 = _a1_1*_a3_2;
        const double _s155 = _s154 + _s78;
        const double _s156 = _s135 + _s81;
        const double _s157 = _a1_3*_a3_2 + _s143;
        const double _s158 = -_a1_2*_s22 - _s157 - _s27;
        const double _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22;
        const double _s160 = -_a1_2 - _s21;
        const double _s161 = _a1_4*_a3_1;
        const double _s162 = _s128 + _s161;
        const double _s163 = _s127 + _s162;
        const double _s164 = _a2_4*_a3_1;
        const double _s165 = _s132 + _s164;
        const double _s166 = _s131 + _s165;
        const double _s167 = _a3_1*_a3_4;
        const double _s168 = _a2_1*_a3_3 + _s167;
        const double _s169 = _s154 + _s168;
        const double _s170 = _a2_3 + _a3_4;
        const double _s171 = -_s170;
        const double _s172 = _a1_4*_a3_2 + _s142;
        const double _s173 = _a2_4*_a3_3;
        const double _s174 = -_a2_3*_a3_4 + _s173;
        const double _s175 = -_a1_2*_s171 - _s172 - _s174;
        const double _s176 = _a2_4*_a3_2;
        const double _s177 = _a2_2*_a3_3;
        const double _s178 = _a2_3*_a3_4 - _s173;
        const double _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172;
        const double _s180 = -_a1_2 - _s170;
        const double _s181 = _a1_0*_a1_2;
        const double _s182 = _s181 + _s20;
        const double _s183 = _a1_0*_a3_2;
        const double _s184 = _s183 + _s8;
        const double _s185 = _a1_0*_a4_2;
        const double _s186 = _s12 + _s185;
        const double _s187 = _a0_2*_a1_0;
        const double _s188 = _a0_3*_a3_0;
        const double _s189 = _a0_4*_a4_0;
        const double _s190 = _s188 + _s189;
        const double _s191 = _a1_4*_a3_0;
        const double _s192 = _a1_3*_a2_0;
        const double _s193 = _s181 + _s192;
        const double _s194 = _s191 + _s193;
        const double _s195 = _a2_4*_a3_0;
        const double _s196 = _a2_0*_a2_3;
        const double _s197 = _a1_0*_a2_2 + _s196;
        const double _s198 = _s195 + _s197;
        const double _s199 = _a3_0*_a3_4;
        const double _s200 = _a2_0*_a3_3 + _s199;
        const double _s201 = _s183 + _s200;
        const double _s202 = _a0_4*_a3_0;
        const double _s203 = _a0_3*_a2_0;
        const double _s204 = _s187 + _s203;
        const double _s205 = _a0_2*_a2_0;
        const double _s206 = _s19 + _s193;
        const double _s207 = _s197 + _s2;
        const double _s208 = _a2_0*_a4_3 + _s11;
        const double _s209 = _s185 + _s208;
        const double _s210 = _a0_1*_a2_0;
        const double _s211 = _a1_0*_a1_1;
        const double _s212 = _s192 + _s211;
        const double _s213 = _s19 + _s212;
        const double _s214 = _a1_0*_a2_1;
        const double _s215 = _s196 + _s214;
        const double _s216 = _s2 + _s215;
        const double _s217 = _a1_0*_a4_1;
        const double _s218 = _s208 + _s217;
        const double _s219 = _a0_1*_a1_0;
        const double _s220 = _s203 + _s219;
        const double _s221 = _s20 + _s211;
        const double _s222 = _a1_0*_a3_1;
        const double _s223 = _s222 + _s8;
        const double _s224 = _s12 + _s217;
        const double _s225 = _s191 + _s212;
        const double _s226 = _s195 + _s215;
        const double _s227 = _s200 + _s222;
        const double _s228 = _s19 + _s211;
        const double _s229 = _s228 + _s53;
        const double _s230 = _s222 + _s42;
        const double _s231 = _s230 + _s7;
        const double _s232 = _s11 + _s217;
        const double _s233 = _s232 + _s46;
        const double _s234 = _a0_2*_a3_0;
        const double _s235 = _s189 + _s234;
        const double _s236 = _a1_2*_a3_1;
        const double _s237 = _s236 + _s88;
        const double _s238 = _s17 + _s211;
        const double _s239 = _s191 + _s238;
        const double _s240 = _s0 + _s214;
        const double _s241 = _s195 + _s240;
        const double _s242 = _s222 + _s5;
        const double _s243 = _s199 + _s242;
        const double _s244 = _s205 + _s219;
        const double _s245 = _a2_2 + _a3_4;
        const double _s246 = -_s245;
        const double _s247 = _s161 + _s86;
        const double _s248 = _s17 + _s228;
        const double _s249 = _s2 + _s240;
        const double _s250 = _s10 + _s232;
        const double _s251 = _a2_2 + _a4_4;
        const double _s252 = -_s251;
        const double _s253 = _s86 + _s88;
        const double _s254 = _a0_3*_a4_0;
        const double _s255 = _s234 + _s254;
        const double _s256 = _s110 + _s238;
        const double _s257 = _s101 + _s240;
        const double _s258 = _s105 + _s217;
        const double _s259 = _s10 + _s258;
        const double _s260 = _a2_2 + _a4_3;
        const double _s261 = -_s260;
        const double _s262 = _a2_3*_a4_2;
        const double _s263 = _a1_3*_a4_1;
        const double _s264 = _s263 + _s86;
        const double _s265 = _s110 + _s211 + _s53;
        const double _s266 = _s103 + _s230;
        const double _s267 = _s258 + _s46;
        const double _s268 = _s236 + _s263;
        const double _s269 = _s18 + _s238;
        const double _s270 = _s1 + _s240;
        const double _s271 = _s242 + _s6;
        const double _s272 = _a2_2 + _a3_3;
        const double _s273 = -_s272;
        const double _s274 = _s86 + _s87;
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_uu[0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)));
        _blk_uu[1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)));
        _blk_uu[2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)));
        _blk_uu[3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)));
        _blk_uu[4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0;
    }
    double _blk_Mu[5];
    _blk_Mu[0] = _blk_Mr[0]*_blk_uu[0] + _blk_Mr[1]*_blk_uu[1] + _blk_Mr[2]*_blk_uu[2] + _blk_Mr[3]*_blk_uu[3] + _blk_Mr[4]*_blk_uu[4];
    _blk_Mu[1] = _blk_Mr[5]*_blk_uu[0] + _blk_Mr[6]*_blk_uu[1] + _blk_Mr[7]*_blk_uu[2] + _blk_Mr[8]*_blk_uu[3] + _blk_Mr[9]*_blk_uu[4];
    _blk_Mu[2] = _blk_Mr[10]*_blk_uu[0] + _blk_Mr[11]*_blk_uu[1] + _blk_Mr[12]*_blk_uu[2] + _blk_Mr[13]*_blk_uu[3] + _blk_Mr[14]*_blk_uu[4];
    _blk_Mu[3] = _blk_Mr[15]*_blk_uu[0] + _blk_Mr[16]*_blk_uu[1] + _blk_Mr[17]*_blk_uu[2] + _blk_Mr[18]*_blk_uu[3] + _blk_Mr[19]*_blk_uu[4];
    _blk_Mu[4] = _blk_Mr[20]*_blk_uu[0] + _blk_Mr[21]*_blk_uu[1] + _blk_Mr[22]*_blk_uu[2] + _blk_Mr[23]*_blk_uu[3] + _blk_Mr[24]*_blk_uu[4];
    double _blk_out[5];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    _blk_out[4] = _blk_Mu[4] + _blk_Vr[4];
    /* Total ops: 543 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    eval_task_linearizing_torque(q, eta, v, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_linearizing_torque(q + l, eta + l, v + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_task_linearizing_torque(q, eta, v, p, out);
}

void spatial_mm_task_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_task_linearizing_torque(in + 0, in + 6, in + 11, in + 16, out);
}

void spatial_mm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_v[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_v[j * NHGEN_LANES + (ptrdiff_t)l] = v[i * v_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_linearizing_torque(b_q, b_eta, b_v, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_linearizing_torque_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"v", 5, "v1,v2,v3,v4,v5", "commanded highest output derivatives y^(r)"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_linearizing_torque_meta_ = {
    "task_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' + G' (task)", 4, task_linearizing_torque_args_,
    1, {5, 1}, 5, 543,
};

const nhgen_kernel_meta *spatial_mm_task_linearizing_torque_meta(void)
{
    return &task_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_operational_mass: Mbar = J^-T M' J^-1 (task, eq. 24)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_operational_mass(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double l2 = _p[27 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (107) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp173 = 2*l;
    const double _tmp174 = _tmp173*_tmp4;
    const double _tmp175 = _tmp174*_tmp3;
    const double _tmp176 = (1.0/2.0)*r;
    const double _tmp8 = _tmp176*(_tmp0 + _tmp175);
    const double _tmp11 = phi + th1;
    const double _tmp12 = _tmp11 + th2;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp16 = _tmp11 - th2;
    const double _tmp17 = nhgen_sin(_tmp16);
    const double _tmp18 = th2 + th3;
    const double _tmp19 = _tmp11 + _tmp18;
    const double _tmp20 = nhgen_sin(_tmp19);
    const double _tmp22 = _tmp16 - th3;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp129 = l1*(_tmp13 + _tmp17);
    const double _tmp130 = l2*(_tmp20 + _tmp23);
    const double _tmp177 = _tmp176*_tmp4;
    const double _tmp24 = _tmp177*(_tmp129 + _tmp130);
    const double _tmp25 = nhgen_cos(_tmp12);
    const double _tmp26 = nhgen_cos(_tmp16);
    const double _tmp27 = nhgen_cos(_tmp19);
    const double _tmp28 = nhgen_cos(_tmp22);
    const double _tmp132 = l1*(_tmp25 + _tmp26);
    const double _tmp133 = l2*(_tmp27 + _tmp28);
    const double _tmp29 = _tmp177*(_tmp132 + _tmp133);
    const double _tmp178 = _tmp0*_tmp174;
    const double _tmp30 = _tmp176*(_tmp178 + _tmp3);
    const double _tmp179 = (1.0/2.0)*l2;
    const double _tmp39 = _tmp179*(-_tmp20 + _tmp23);
    const double _tmp40 = _tmp179*(-_tmp27 + _tmp28);
    const double _tmp41 = nhgen_cos(th2);
    const double _tmp43 = nhgen_cos(_tmp18);
    const double _tmp45 = nhgen_sin(th1);
    const double _tmp180 = l1*m2;
    const double _tmp47 = _tmp180 + lc1*m1;
    const double _tmp50 = (r*r);
    const double _tmp57 = (1.0/(b*b));
    const double _tmp138 = m1 + m2 + mt;
    const double _tmp139 = (l1*l1);
    const double _tmp140 = (lc2*lc2);
    const double _tmp141 = m2*(_tmp139 + _tmp140);
    const double _tmp181 = (lc1*lc1)*m1;
    const double _tmp69 = (1.0/2.0)*_tmp57*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + 2*_tmp138*(l*l) + _tmp141 + _tmp181);
    const double _tmp182 = _tmp140*m2;
    const double _tmp70 = -I2_xx + I2_zz + _tmp182;
    const double _tmp183 = 2*th2;
    const double _tmp72 = _tmp183 + 2*th3;
    const double _tmp73 = nhgen_cos(_tmp72);
    const double _tmp76 = _tmp139*m2 + _tmp181;
    const double _tmp77 = -I1_xx + I1_zz + _tmp76;
    const double _tmp78 = nhgen_cos(_tmp183);
    const double _tmp82 = nhgen_cos(th1);
    const double _tmp150 = I1_xz*nhgen_sin(_tmp183) + I2_xz*nhgen_sin(_tmp72);
    const double _tmp184 = _tmp43*lc2;
    const double _tmp185 = _tmp184*m2;
    const double _tmp186 = _tmp185*_tmp82;
    const double _tmp187 = _tmp47*l;
    const double _tmp188 = _tmp187*_tmp82;
    const double _tmp189 = _tmp180*_tmp184;
    const double _tmp88 = _tmp50*_tmp57*(_tmp150 + _tmp173*_tmp186 + 2*_tmp41*(_tmp188 + _tmp189));
    const double _tmp190 = _tmp70*_tmp73;
    const double _tmp191 = _tmp77*_tmp78;
    const double _tmp154 = _tmp190 + _tmp191;
    const double _tmp156 = _tmp138 + m0;
    const double _tmp192 = 2*_tmp154*_tmp57 + 4*_tmp69;
    const double _tmp193 = (1.0/4.0)*_tmp50;
    const double _tmp89 = _tmp193*(_tmp156 + _tmp192) + _tmp88;
    const double _tmp92 = _tmp193*(_tmp156 - _tmp192) - _tmp88;
    const double _tmp95 = (1.0/2.0)*I1_xx + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp141 + (1.0/2.0)*_tmp181;
    const double _tmp158 = _tmp150 + _tmp95;
    const double _tmp194 = _tmp4*r;
    const double _tmp96 = _tmp194*(_tmp158 + _tmp186*l + _tmp41*(_tmp188 + 2*_tmp189));
    const double _tmp161 = _tmp45*(_tmp185 + _tmp41*_tmp47);
    const double _tmp195 = _tmp154*_tmp4;
    const double _tmp97 = -_tmp176*(_tmp161 + _tmp195) - _tmp96;
    const double _tmp99 = nhgen_sin(th2);
    const double _tmp102 = nhgen_sin(_tmp18);
    const double _tmp196 = I2_yz*_tmp43;
    const double _tmp197 = lc2*m2;
    const double _tmp108 = _tmp194*(_tmp102*(I2_xy + _tmp197*_tmp45*l) + _tmp196);
    const double _tmp198 = _tmp176*_tmp82;
    const double _tmp199 = _tmp102*_tmp197*_tmp198;
    const double _tmp109 = _tmp108 - _tmp199;
    const double _tmp200 = I1_yz*_tmp41;
    const double _tmp112 = _tmp194*(_tmp200 + _tmp99*(I1_xy + _tmp187*_tmp45));
    const double _tmp201 = _tmp198*_tmp47*_tmp99;
    const double _tmp113 = _tmp109 + _tmp112 - _tmp201;
    const double _tmp114 = _tmp176*(-_tmp161 + _tmp195) + _tmp96;
    const double _tmp115 = _tmp108 + _tmp199;
    const double _tmp116 = -_tmp112 - _tmp115 - _tmp201;
    const double _tmp120 = I2_xy*_tmp102 + _tmp196;
    const double _tmp121 = -I1_xy*_tmp99 - _tmp120 - _tmp200;
    const double _tmp123 = I2_yy + _tmp182;
    const double _tmp168 = nhgen_cos(th3);
    const double _tmp202 = _tmp180*lc2;
    const double _tmp203 = _tmp168*_tmp202;
    const double _tmp124 = _tmp123 + _tmp203;
    const double _tmp171 = -_tmp178 + _tmp3;
    const double _tmp172 = _tmp0 - _tmp175;
    const double _tmp204 = _tmp171*_tmp176;
    const double _tmp205 = _tmp172*_tmp176;
    const double _tmp206 = _tmp43*l2;
    const double _tmp207 = _tmp161*_tmp4*_tmp50;
    /* Outputs */
    double _blk_JT[25] = {0.0};
    _blk_JT[0] = _tmp8;
    _blk_JT[1] = _tmp204;
    _blk_JT[2] = _tmp24 + _tmp8;
    _blk_JT[3] = _tmp204 - _tmp29;
    _blk_JT[5] = _tmp205;
    _blk_JT[6] = _tmp30;
    _blk_JT[7] = _tmp205 - _tmp24;
    _blk_JT[8] = _tmp29 + _tmp30;
    _blk_JT[12] = -1.0/2.0*_tmp129 - 1.0/2.0*_tmp130;
    _blk_JT[13] = (1.0/2.0)*_tmp132 + (1.0/2.0)*_tmp133;
    _blk_JT[17] = _tmp39 + (1.0/2.0)*l1*(-_tmp13 + _tmp17);
    _blk_JT[18] = -_tmp40 + (1.0/2.0)*l1*(_tmp25 - _tmp26);
    _blk_JT[19] = _tmp206 + _tmp41*l1;
    _blk_JT[22] = _tmp39;
    _blk_JT[23] = -_tmp40;
    _blk_JT[24] = _tmp206;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp207 + _tmp89;
    _blk_Mr[1] = _tmp92;
    _blk_Mr[2] = _tmp97;
    _blk_Mr[3] = _tmp113;
    _blk_Mr[4] = _tmp109;
    _blk_Mr[5] = _tmp92;
    _blk_Mr[6] = -_tmp207 + _tmp89;
    _blk_Mr[7] = _tmp114;
    _blk_Mr[8] = _tmp116;
    _blk_Mr[9] = -_tmp115;
    _blk_Mr[10] = _tmp97;
    _blk_Mr[11] = _tmp114;
    _blk_Mr[12] = _tmp158 + (1.0/2.0)*_tmp190 + (1.0/2.0)*_tmp191 + _tmp202*(_tmp168 + nhgen_cos(_tmp183 + th3));
    _blk_Mr[13] = _tmp121;
    _blk_Mr[14] = -_tmp120;
    _blk_Mr[15] = _tmp113;
    _blk_Mr[16] = _tmp116;
    _blk_Mr[17] = _tmp121;
    _blk_Mr[18] = I1_yy + _tmp123 + 2*_tmp203 + _tmp76;
    _blk_Mr[19] = _tmp124;
    _blk_Mr[20] = _tmp109;
    _blk_Mr[21] = -_tmp115;
    _blk_Mr[22] = -_tmp120;
    _blk_Mr[23] = _tmp124;
    _blk_Mr[24] = _tmp123;
    double _blk_Z[25];
    /* _Z = _JT^-1 _Mr (adjugate over determinant) */
    {
        const double _a0_0 = _blk_JT[0];
        const double _a0_1 = _blk_JT[1];
        const double _a0_2 = _blk_JT[2];
        const double _a0_3 = _blk_JT[3];
        const double _a0_4 = _blk_JT[4];
        const double _a1_0 = _blk_JT[5];
        const double _a1_1 = _blk_JT[6];
        const double _a1_2 = _blk_JT[7];
        const double _a1_3 = _blk_JT[8];
        const double _a1_4 = _blk_JT[9];
        const double _a2_0 = _blk_JT[10];
        const double _a2_1 = _blk_JT[11];
        const double _a2_2 = _blk_JT[12];
        const double _a2_3 = _blk_JT[13];
        const double _a2_4 = _blk_JT[14];
        const double _a3_0 = _blk_JT[15];
        const double _a3_1 = _blk_JT[16];
        const double _a3_2 = _blk_JT[17];
        const double _a3_3 = _blk_JT[18];
        const double _a3_4 = _blk_JT[19];
        const double _a4_0 = _blk_JT[20];
        const double _a4_1 = _blk_JT[21];
        const double _a4_2 = _blk_JT[22];
        const double _a4_3 = _blk_JT[23];
        const double _a4_4 = _blk_JT[24];
        const double _b0_0 = _blk_Mr[0];
        const double _b0_1 = _blk_Mr[1];
        const double _b0_2 = _blk_Mr[2];
        const double _b0_3 = _blk_Mr[3];
        const double _b0_4 = _blk_Mr[4];
        const double _b1_0 = _blk_Mr[5];
        const double _b1_1 = _blk_Mr[6];
        const double _b1_2 = _blk_Mr[7];
        const double _b1_3 = _blk_Mr[8];
        const double _b1_4 = _blk_Mr[9];
        const double _b2_0 = _blk_Mr[10];
        const double _b2_1 = _blk_Mr[11];
        const double _b2_2 = _blk_Mr[12];
        const double _b2_3 = _blk_Mr[13];
        const double _b2_4 = _blk_Mr[14];
        const double _b3_0 = _blk_Mr[15];
        const double _b3_1 = _blk_Mr[16];
        const double _b3_2 = _blk_Mr[17];
        const double _b3_3 = _blk_Mr[18];
        const double _b3_4 = _blk_Mr[19];
        const double _b4_0 = _blk_Mr[20];
        const double _b4_1 = _blk_Mr[21];
        const double _b4_2 = _blk_Mr[22];
        const double _b4_3 = _blk_Mr[23];
        const double _b4_4 = _blk_Mr[24];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82);
        const double _s128 = _a1_1*_a1_2;
        const double _s129 = _a1_3*_a2_1;
        const double _s130 = _s129 + _s88;
        const double _s131 = _s128 + _s130;
        const double _s132 = _a1_1*_a2_2;
        const double _s133 = _a2_1*_a2_3;
        const double _s134 = _s133 + _s58;
        const double _s135 = _s132 + _s134;
        const double _s136 = _a1_1*_a4_2;
        const double _s137 = _a2_1*_a4_3 + _s66;
        const double _s138 = _s136 + _s137;
        const double _s139 = _a0_2*_a1_1;
        const double _s140 = _a0_3*_a2_1 + _s139;
        const double _s141 = _a2_3 + _a4_4;
        const double _s142 = -_s141;
        const double _s143 = _a1_3*_a2_2;
        const double _s144 = _a1_4*_a4_2;
        const double _s145 = _s143 + _s144;
        const double _s146 = _a2_4*_a4_3;
        const double _s147 = -_a2_3*_a4_4 + _s146;
        const double _s148 = -_a1_2*_s142 - _s145 - _s147;
        const double _s149 = _a2_2*_a2_3;
        const double _s150 = _a2_2*_a4_3;
        const double _s151 = _a2_3*_a4_4 - _s146;
        const double _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145;
        const double _s153 = -_a1_2 - _s141;
        const double _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138);
        const double _s155 = _s128 + _s89;
        const double _s156 = _a1_1*_a3_2;
        const double _s157 = _s156 + _s78;
        const double _s158 = _s136 + _s81;
        const double _s159 = _a1_3*_a3_2 + _s144;
        const double _s160 = -_a1_2*_s22 - _s159 - _s27;
        const double _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22;
        const double _s162 = -_a1_2 - _s21;
        const double _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158);
        const double _s164 = _a1_4*_a3_1;
        const double _s165 = _s129 + _s164;
        const double _s166 = _s128 + _s165;
        const double _s167 = _a2_4*_a3_1;
        const double _s168 = _s133 + _s167;
        const double _s169 = _s132 + _s168;
        const double _s170 = _a3_1*_a3_4;
        const double _s171 = _a2_1*_a3_3 + _s170;
        const double _s172 = _s156 + _s171;
        const double _s173 = _a2_3 + _a3_4;
        const double _s174 = -_s173;
        const double _s175 = _a1_4*_a3_2 + _s143;
        const double _s176 = _a2_4*_a3_3;
        const double _s177 = -_a2_3*_a3_4 + _s176;
        const double _s178 = -_a1_2*_s174 - _s175 - _s177;
        const double _s179 = _a2_4*_a3_2;
        const double _s180 = _a2_2*_a3_3;
        const double _s181 = _a2_3*_a3_4 - _s176;
        const double _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175;
        const double _s183 = -_a1_2 - _s173;
        const double _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172);
        const double _s185 = _a1_0*_a1_2;
        const double _s186 = _s185 + _s20;
        const double _s187 = _a1_0*_a3_2;
        const double _s188 = _s187 + _s8;
        const double _s189 = _a1_0*_a4_2;
        const double _s190 = _s12 + _s189;
        const double _s191 = _a0_2*_a1_0;
        const double _s192 = _a0_3*_a3_0;
        const double _s193 = _a0_4*_a4_0;
        const double _s194 = _s192 + _s193;
        const double _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190);
        const double _s196 = _a1_4*_a3_0;
        const double _s197 = _a1_3*_a2_0;
        const double _s198 = _s185 + _s197;
        const double _s199 = _s196 + _s198;
        const double _s200 = _a2_4*_a3_0;
        const double _s201 = _a2_0*_a2_3;
        const double _s202 = _a1_0*_a2_2 + _s201;
        const double _s203 = _s200 + _s202;
        const double _s204 = _a3_0*_a3_4;
        const double _s205 = _a2_0*_a3_3 + _s204;
        const double _s206 = _s187 + _s205;
        const double _s207 = _a0_4*_a3_0;
        const double _s208 = _a0_3*_a2_0;
        const double _s209 = _s191 + _s208;
        const double _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206);
        const double _s211 = _a0_2*_a2_0;
        const double _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13);
        const double _s213 = _s19 + _s198;
        const double _s214 = _s2 + _s202;
        const double _s215 = _a2_0*_a4_3 + _s11;
        const double _s216 = _s189 + _s215;
        const double _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216);
        const double _s218 = _a0_1*_a2_0;
        const double _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93);
        const double _s220 = _a1_0*_a1_1;
        const double _s221 = _s197 + _s220;
        const double _s222 = _s19 + _s221;
        const double _s223 = _a1_0*_a2_1;
        const double _s224 = _s201 + _s223;
        const double _s225 = _s2 + _s224;
        const double _s226 = _a1_0*_a4_1;
        const double _s227 = _s215 + _s226;
        const double _s228 = _a0_1*_a1_0;
        const double _s229 = _s208 + _s228;
        const double _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147);
        const double _s231 = _s20 + _s220;
        const double _s232 = _a1_0*_a3_1;
        const double _s233 = _s232 + _s8;
        const double _s234 = _s12 + _s226;
        const double _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89);
        const double _s236 = _s196 + _s221;
        const double _s237 = _s200 + _s224;
        const double _s238 = _s205 + _s232;
        const double _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177);
        const double _s240 = _s19 + _s220;
        const double _s241 = _s240 + _s53;
        const double _s242 = _s232 + _s42;
        const double _s243 = _s242 + _s7;
        const double _s244 = _s11 + _s226;
        const double _s245 = _s244 + _s46;
        const double _s246 = _a0_2*_a3_0;
        const double _s247 = _s193 + _s246;
        const double _s248 = _a1_2*_a3_1;
        const double _s249 = _s248 + _s88;
        const double _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60);
        const double _s251 = _s17 + _s220;
        const double _s252 = _s196 + _s251;
        const double _s253 = _s0 + _s223;
        const double _s254 = _s200 + _s253;
        const double _s255 = _s232 + _s5;
        const double _s256 = _s204 + _s255;
        const double _s257 = _s211 + _s228;
        const double _s258 = _a2_2 + _a3_4;
        const double _s259 = -_s258;
        const double _s260 = _s164 + _s86;
        const double _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260);
        const double _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48);
        const double _s263 = _s17 + _s240;
        const double _s264 = _s2 + _s253;
        const double _s265 = _s10 + _s244;
        const double _s266 = _a2_2 + _a4_4;
        const double _s267 = -_s266;
        const double _s268 = _s86 + _s88;
        const double _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268);
        const double _s270 = _a0_3*_a4_0;
        const double _s271 = _s246 + _s270;
        const double _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106);
        const double _s273 = _s110 + _s251;
        const double _s274 = _s101 + _s253;
        const double _s275 = _s105 + _s226;
        const double _s276 = _s10 + _s275;
        const double _s277 = _a2_2 + _a4_3;
        const double _s278 = -_s277;
        const double _s279 = _a2_3*_a4_2;
        const double _s280 = _a1_3*_a4_1;
        const double _s281 = _s280 + _s86;
        const double _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281);
        const double _s283 = _s110 + _s220 + _s53;
        const double _s284 = _s103 + _s242;
        const double _s285 = _s275 + _s46;
        const double _s286 = _s248 + _s280;
        const double _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286);
        const double _s288 = _s18 + _s251;
        const double _s289 = _s1 + _s253;
        const double _s290 = _s255 + _s6;
        const double _s291 = _a2_2 + _a3_3;
        const double _s292 = -_s291;
        const double _s293 = _s86 + _s87;
        const double _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293);
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_Z[0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184);
        _blk_Z[1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184);
        _blk_Z[2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184);
        _blk_Z[3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184);
        _blk_Z[4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184);
        _blk_Z[5] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210);
        _blk_Z[6] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210);
        _blk_Z[7] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210);
        _blk_Z[8] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210);
        _blk_Z[9] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210);
        _blk_Z[10] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239);
        _blk_Z[11] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239);
        _blk_Z[12] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239);
        _blk_Z[13] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239);
        _blk_Z[14] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239);
        _blk_Z[15] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261);
        _blk_Z[16] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261);
        _blk_Z[17] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261);
        _blk_Z[18] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261);
        _blk_Z[19] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261);
        _blk_Z[20] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294);
        _blk_Z[21] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294);
        _blk_Z[22] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294);
        _blk_Z[23] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294);
        _blk_Z[24] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3; (void)_b0_4;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3; (void)_b1_4;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3; (void)_b2_4;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3; (void)_b3_4;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0; (void)_b4_1; (void)_b4_2; (void)_b4_3; (void)_b4_4;
    }
    double _blk_ZT[25];
    _blk_ZT[0] = _blk_Z[0];
    _blk_ZT[1] = _blk_Z[5];
    _blk_ZT[2] = _blk_Z[10];
    _blk_ZT[3] = _blk_Z[15];
    _blk_ZT[4] = _blk_Z[20];
    _blk_ZT[5] = _blk_Z[1];
    _blk_ZT[6] = _blk_Z[6];
    _blk_ZT[7] = _blk_Z[11];
    _blk_ZT[8] = _blk_Z[16];
    _blk_ZT[9] = _blk_Z[21];
    _blk_ZT[10] = _blk_Z[2];
    _blk_ZT[11] = _blk_Z[7];
    _blk_ZT[12] = _blk_Z[12];
    _blk_ZT[13] = _blk_Z[17];
    _blk_ZT[14] = _blk_Z[22];
    _blk_ZT[15] = _blk_Z[3];
    _blk_ZT[16] = _blk_Z[8];
    _blk_ZT[17] = _blk_Z[13];
    _blk_ZT[18] = _blk_Z[18];
    _blk_ZT[19] = _blk_Z[23];
    _blk_ZT[20] = _blk_Z[4];
    _blk_ZT[21] = _blk_Z[9];
    _blk_ZT[22] = _blk_Z[14];
    _blk_ZT[23] = _blk_Z[19];
    _blk_ZT[24] = _blk_Z[24];
    double _blk_Mbar[25];
    /* _Mbar = _JT^-1 _ZT (adjugate over determinant) */
    {
        const double _a0_0 = _blk_JT[0];
        const double _a0_1 = _blk_JT[1];
        const double _a0_2 = _blk_JT[2];
        const double _a0_3 = _blk_JT[3];
        const double _a0_4 = _blk_JT[4];
        const double _a1_0 = _blk_JT[5];
        const double _a1_1 = _blk_JT[6];
        const double _a1_2 = _blk_JT[7];
        const double _a1_3 = _blk_JT[8];
        const double _a1_4 = _blk_JT[9];
        const double _a2_0 = _blk_JT[10];
        const double _a2_1 = _blk_JT[11];
        const double _a2_2 = _blk_JT[12];
        const double _a2_3 = _blk_JT[13];
        const double _a2_4 = _blk_JT[14];
        const double _a3_0 = _blk_JT[15];
        const double _a3_1 = _blk_JT[16];
        const double _a3_2 = _blk_JT[17];
        const double _a3_3 = _blk_JT[18];
        const double _a3_4 = _blk_JT[19];
        const double _a4_0 = _blk_JT[20];
        const double _a4_1 = _blk_JT[21];
        const double _a4_2 = _blk_JT[22];
        const double _a4_3 = _blk_JT[23];
        const double _a4_4 = _blk_JT[24];
        const double _b0_0 = _blk_ZT[0];
        const double _b0_1 = _blk_ZT[1];
        const double _b0_2 = _blk_ZT[2];
        const double _b0_3 = _blk_ZT[3];
        const double _b0_4 = _blk_ZT[4];
        const double _b1_0 = _blk_ZT[5];
        const double _b1_1 = _blk_ZT[6];
        const double _b1_2 = _blk_ZT[7];
        const double _b1_3 = _blk_ZT[8];
        const double _b1_4 = _blk_ZT[9];
        const double _b2_0 = _blk_ZT[10];
        const double _b2_1 = _blk_ZT[11];
        const double _b2_2 = _blk_ZT[12];
        const double _b2_3 = _blk_ZT[13];
        const double _b2_4 = _blk_ZT[14];
        const double _b3_0 = _blk_ZT[15];
        const double _b3_1 = _blk_ZT[16];
        const double _b3_2 = _blk_ZT[17];
        const double _b3_3 = _blk_ZT[18];
        const double _b3_4 = _blk_ZT[19];
        const double _b4_0 = _blk_ZT[20];
        const double _b4_1 = _blk_ZT[21];
        const double _b4_2 = _blk_ZT[22];
        const double _b4_3 = _blk_ZT[23];
        const double _b4_4 = _blk_ZT[24];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82);
        const double _s128 = _a1_1*_a1_2;
        const double _s129 = _a1_3*_a2_1;
        const double _s130 = _s129 + _s88;
        const double _s131 = _s128 + _s130;
        const double _s132 = _a1_1*_a2_2;
        const double _s133 = _a2_1*_a2_3;
        const double _s134 = _s133 + _s58;
        const double _s135 = _s132 + _s134;
        const double _s136 = _a1_1*_a4_2;
        const double _s137 = _a2_1*_a4_3 + _s66;
        const double _s138 = _s136 + _s137;
        const double _s139 = _a0_2*_a1_1;
        const double _s140 = _a0_3*_a2_1 + _s139;
        const double _s141 = _a2_3 + _a4_4;
        const double _s142 = -_s141;
        const double _s143 = _a1_3*_a2_2;
        const double _s144 = _a1_4*_a4_2;
        const double _s145 = _s143 + _s144;
        const double _s146 = _a2_4*_a4_3;
        const double _s147 = -_a2_3*_a4_4 + _s146;
        const double _s148 = -_a1_2*_s142 - _s145 - _s147;
        const double _s149 = _a2_2*_a2_3;
        const double _s150 = _a2_2*_a4_3;
        const double _s151 = _a2_3*_a4_4 - _s146;
        const double _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145;
        const double _s153 = -_a1_2 - _s141;
        const double _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138);
        const double _s155 = _s128 + _s89;
        const double _s156 = _a1_1*_a3_2;
        const double _s157 = _s156 + _s78;
        const double _s158 = _s136 + _s81;
        const double _s159 = _a1_3*_a3_2 + _s144;
        const double _s160 = -_a1_2*_s22 - _s159 - _s27;
        const double _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22;
        const double _s162 = -_a1_2 - _s21;
        const double _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158);
        const double _s164 = _a1_4*_a3_1;
        const double _s165 = _s129 + _s164;
        const double _s166 = _s128 + _s165;
        const double _s167 = _a2_4*_a3_1;
        const double _s168 = _s133 + _s167;
        const double _s169 = _s132 + _s168;
        const double _s170 = _a3_1*_a3_4;
        const double _s171 = _a2_1*_a3_3 + _s170;
        const double _s172 = _s156 + _s171;
        const double _s173 = _a2_3 + _a3_4;
        const double _s174 = -_s173;
        const double _s175 = _a1_4*_a3_2 + _s143;
        const double _s176 = _a2_4*_a3_3;
        const double _s177 = -_a2_3*_a3_4 + _s176;
        const double _s178 = -_a1_2*_s174 - _s175 - _s177;
        const double _s179 = _a2_4*_a3_2;
        const double _s180 = _a2_2*_a3_3;
        const double _s181 = _a2_3*_a3_4 - _s176;
        const double _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175;
        const double _s183 = -_a1_2 - _s173;
        const double _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172);
        const double _s185 = _a1_0*_a1_2;
        const double _s186 = _s185 + _s20;
        const double _s187 = _a1_0*_a3_2;
        const double _s188 = _s187 + _s8;
        const double _s189 = _a1_0*_a4_2;
        const double _s190 = _s12 + _s189;
        const double _s191 = _a0_2*_a1_0;
        const double _s192 = _a0_3*_a3_0;
        const double _s193 = _a0_4*_a4_0;
        const double _s194 = _s192 + _s193;
        const double _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190);
        const double _s196 = _a1_4*_a3_0;
        const double _s197 = _a1_3*_a2_0;
        const double _s198 = _s185 + _s197;
        const double _s199 = _s196 + _s198;
        const double _s200 = _a2_4*_a3_0;
        const double _s201 = _a2_0*_a2_3;
        const double _s202 = _a1_0*_a2_2 + _s201;
        const double _s203 = _s200 + _s202;
        const double _s204 = _a3_0*_a3_4;
        const double _s205 = _a2_0*_a3_3 + _s204;
        const double _s206 = _s187 + _s205;
        const double _s207 = _a0_4*_a3_0;
        const double _s208 = _a0_3*_a2_0;
        const double _s209 = _s191 + _s208;
        const double _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206);
        const double _s211 = _a0_2*_a2_0;
        const double _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13);
        const double _s213 = _s19 + _s198;
        const double _s214 = _s2 + _s202;
        const double _s215 = _a2_0*_a4_3 + _s11;
        const double _s216 = _s189 + _s215;
        const double _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216);
        const double _s218 = _a0_1*_a2_0;
        const double _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93);
        const double _s220 = _a1_0*_a1_1;
        const double _s221 = _s197 + _s220;
        const double _s222 = _s19 + _s221;
        const double _s223 = _a1_0*_a2_1;
        const double _s224 = _s201 + _s223;
        const double _s225 = _s2 + _s224;
        const double _s226 = _a1_0*_a4_1;
        const double _s227 = _s215 + _s226;
        const double _s228 = _a0_1*_a1_0;
        const double _s229 = _s208 + _s228;
        const double _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147);
        const double _s231 = _s20 + _s220;
        const double _s232 = _a1_0*_a3_1;
        const double _s233 = _s232 + _s8;
        const double _s234 = _s12 + _s226;
        const double _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89);
        const double _s236 = _s196 + _s221;
        const double _s237 = _s200 + _s224;
        const double _s238 = _s205 + _s232;
        const double _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177);
        const double _s240 = _s19 + _s220;
        const double _s241 = _s240 + _s53;
        const double _s242 = _s232 + _s42;
        const double _s243 = _s242 + _s7;
        const double _s244 = _s11 + _s226;
        const double _s245 = _s244 + _s46;
        const double _s246 = _a0_2*_a3_0;
        const double _s247 = _s193 + _s246;
        const double _s248 = _a1_2*_a3_1;
        const double _s249 = _s248 + _s88;
        const double _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60);
        const double _s251 = _s17 + _s220;
        const double _s252 = _s196 + _s251;
        const double _s253 = _s0 + _s223;
        const double _s254 = _s200 + _s253;
        const double _s255 = _s232 + _s5;
        const double _s256 = _s204 + _s255;
        const double _s257 = _s211 + _s228;
        const double _s258 = _a2_2 + _a3_4;
        const double _s259 = -_s258;
        const double _s260 = _s164 + _s86;
        const double _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260);
        const double _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48);
        const double _s263 = _s17 + _s240;
        const double _s264 = _s2 + _s253;
        const double _s265 = _s10 + _s244;
        const double _s266 = _a2_2 + _a4_4;
        const double _s267 = -_s266;
        const double _s268 = _s86 + _s88;
        const double _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268);
        const double _s270 = _a0_3*_a4_0;
        const double _s271 = _s246 + _s270;
        const double _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106);
        const double _s273 = _s110 + _s251;
        const double _s274 = _s101 + _s253;
        const double _s275 = _s105 + _s226;
        const double _s276 = _s10 + _s275;
        const double _s277 = _a2_2 + _a4_3;
        const double _s278 = -_s277;
        const double _s279 = _a2_3*_a4_2;
        const double _s280 = _a1_3*_a4_1;
        const double _s281 = _s280 + _s86;
        const double _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281);
        const double _s283 = _s110 + _s220 + _s53;
        const double _s284 = _s103 + _s242;
        const double _s285 = _s275 + _s46;
        const double _s286 = _s248 + _s280;
        const double _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286);
        const double _s288 = _s18 + _s251;
        const double _s289 = _s1 + _s253;
        const double _s290 = _s255 + _s6;
        const double _s291 = _a2_2 + _a3_3;
        const double _s292 = -_s291;
        const double _s293 = _s86 + _s87;
        const double _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293);
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_Mbar[0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184);
        _blk_Mbar[1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184);
        _blk_Mbar[2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184);
        _blk_Mbar[3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184);
        _blk_Mbar[4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184);
        _blk_Mbar[5] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210);
        _blk_Mbar[6] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210);
        _blk_Mbar[7] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210);
        _blk_Mbar[8] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210);
        _blk_Mbar[9] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210);
        _blk_Mbar[10] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239);
        _blk_Mbar[11] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239);
        _blk_Mbar[12] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239);
        _blk_Mbar[13] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239);
        _blk_Mbar[14] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239);
        _blk_Mbar[15] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261);
        _blk_Mbar[16] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261);
        _blk_Mbar[17] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261);
        _blk_Mbar[18] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261);
        _blk_Mbar[19] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261);
        _blk_Mbar[20] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294);
        _blk_Mbar[21] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294);
        _blk_Mbar[22] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294);
        _blk_Mbar[23] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294);
        _blk_Mbar[24] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3; (void)_b0_4;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3; (void)_b1_4;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3; (void)_b2_4;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3; (void)_b3_4;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0; (void)_b4_1; (void)_b4_2; (void)_b4_3; (void)_b4_4;
    }
    /* Total ops: 242 */
    _out[0 * _ld] = _blk_Mbar[0];
    _out[1 * _ld] = _blk_Mbar[1];
    _out[2 * _ld] = _blk_Mbar[2];
    _out[3 * _ld] = _blk_Mbar[3];
    _out[4 * _ld] = _blk_Mbar[4];
    _out[5 * _ld] = _blk_Mbar[5];
    _out[6 * _ld] = _blk_Mbar[6];
    _out[7 * _ld] = _blk_Mbar[7];
    _out[8 * _ld] = _blk_Mbar[8];
    _out[9 * _ld] = _blk_Mbar[9];
    _out[10 * _ld] = _blk_Mbar[10];
    _out[11 * _ld] = _blk_Mbar[11];
    _out[12 * _ld] = _blk_Mbar[12];
    _out[13 * _ld] = _blk_Mbar[13];
    _out[14 * _ld] = _blk_Mbar[14];
    _out[15 * _ld] = _blk_Mbar[15];
    _out[16 * _ld] = _blk_Mbar[16];
    _out[17 * _ld] = _blk_Mbar[17];
    _out[18 * _ld] = _blk_Mbar[18];
    _out[19 * _ld] = _blk_Mbar[19];
    _out[20 * _ld] = _blk_Mbar[20];
    _out[21 * _ld] = _blk_Mbar[21];
    _out[22 * _ld] = _blk_Mbar[22];
    _out[23 * _ld] = _blk_Mbar[23];
    _out[24 * _ld] = _blk_Mbar[24];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_task_operational_mass(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_operational_mass(q + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_task_operational_mass(q, p, out);
}

void spatial_mm_task_operational_mass_packed(const double *restrict in, double *restrict out)
{
    one_task_operational_mass(in + 0, in + 6, out);
}

void spatial_mm_task_operational_mass_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[25 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_operational_mass(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 25; ++j)
                out[(i0 + l) * 25 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_operational_mass_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_operational_mass_meta_ = {
    "task_operational_mass", "Mbar = J^-T M' J^-1 (task, eq. 24)", 2, task_operational_mass_args_,
    2, {5, 5}, 25, 242,
};

const nhgen_kernel_meta *spatial_mm_task_operational_mass_meta(void)
{
    return &task_operational_mass_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_operational_bias: Vbar = J^-T V' - Mbar J' eta (task, eq. 24)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_operational_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double th3 = _q[5 * _ld];
    const double theta_l_dot = _eta[0 * _ld];
    const double theta_r_dot = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double th3_dot = _eta[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double I0_zz = _p[3 * _ld];
    const double mt = _p[5 * _ld];
    const double It_zz = _p[8 * _ld];
    const double m1 = _p[11 * _ld];
    const double I1_xx = _p[12 * _ld];
    const double I1_yy = _p[13 * _ld];
    const double I1_zz = _p[14 * _ld];
    const double I1_xy = _p[15 * _ld];
    const double I1_xz = _p[16 * _ld];
    const double I1_yz = _p[17 * _ld];
    const double l1 = _p[18 * _ld];
    const double lc1 = _p[19 * _ld];
    const double m2 = _p[20 * _ld];
    const double I2_xx = _p[21 * _ld];
    const double I2_yy = _p[22 * _ld];
    const double I2_zz = _p[23 * _ld];
    const double I2_xy = _p[24 * _ld];
    const double I2_xz = _p[25 * _ld];
    const double I2_yz = _p[26 * _ld];
    const double l2 = _p[27 * _ld];
    const double lc2 = _p[28 * _ld];
    const double l = _p[29 * _ld];
    const double b = _p[30 * _ld];
    const double r = _p[31 * _ld];
    /* Intermediate terms (220) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp247 = 2*_tmp4;
    const double _tmp248 = _tmp247*l;
    const double _tmp249 = _tmp248*_tmp3;
    const double _tmp250 = (1.0/2.0)*r;
    const double _tmp8 = _tmp250*(_tmp0 + _tmp249);
    const double _tmp11 = th1 + th2;
    const double _tmp12 = _tmp11 + phi;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp16 = th1 - th2;
    const double _tmp17 = _tmp16 + phi;
    const double _tmp18 = nhgen_sin(_tmp17);
    const double _tmp19 = th2 + th3;
    const double _tmp20 = _tmp19 + th1;
    const double _tmp21 = _tmp20 + phi;
    const double _tmp22 = nhgen_sin(_tmp21);
    const double _tmp24 = _tmp17 - th3;
    const double _tmp25 = nhgen_sin(_tmp24);
    const double _tmp251 = l1*(_tmp13 + _tmp18);
    const double _tmp252 = l2*(_tmp22 + _tmp25);
    const double _tmp253 = _tmp250*_tmp4;
    const double _tmp26 = _tmp253*(_tmp251 + _tmp252);
    const double _tmp27 = nhgen_cos(_tmp12);
    const double _tmp28 = nhgen_cos(_tmp17);
    const double _tmp29 = nhgen_cos(_tmp21);
    const double _tmp30 = nhgen_cos(_tmp24);
    const double _tmp254 = l1*(_tmp27 + _tmp28);
    const double _tmp255 = l2*(_tmp29 + _tmp30);
    const double _tmp31 = _tmp253*(_tmp254 + _tmp255);
    const double _tmp256 = _tmp0*_tmp248;
    const double _tmp32 = _tmp250*(_tmp256 + _tmp3);
    const double _tmp257 = (1.0/2.0)*l2;
    const double _tmp41 = _tmp257*(-_tmp22 + _tmp25);
    const double _tmp42 = _tmp257*(-_tmp29 + _tmp30);
    const double _tmp43 = nhgen_cos(th2);
    const double _tmp45 = nhgen_cos(_tmp19);
    const double _tmp47 = nhgen_sin(th1);
    const double _tmp258 = l1*m2;
    const double _tmp49 = _tmp258 + lc1*m1;
    const double _tmp52 = (r*r);
    const double _tmp59 = (1.0/(b*b));
    const double _tmp259 = (lc1*lc1)*m1;
    const double _tmp260 = m1 + m2 + mt;
    const double _tmp261 = 2*_tmp260;
    const double _tmp262 = (l1*l1);
    const double _tmp263 = (lc2*lc2);
    const double _tmp264 = m2*(_tmp262 + _tmp263);
    const double _tmp265 = (1.0/2.0)*_tmp59;
    const double _tmp71 = _tmp265*(2*I0_zz + I1_xx + I1_zz + I2_xx + I2_zz + 2*It_zz + _tmp259 + _tmp261*(l*l) + _tmp264);
    const double _tmp266 = _tmp263*m2;
    const double _tmp72 = -I2_xx + I2_zz + _tmp266;
    const double _tmp267 = 2*th2;
    const double _tmp74 = _tmp267 + 2*th3;
    const double _tmp75 = nhgen_cos(_tmp74);
    const double _tmp78 = _tmp259 + _tmp262*m2;
    const double _tmp79 = -I1_xx + I1_zz + _tmp78;
    const double _tmp80 = nhgen_cos(_tmp267);
    const double _tmp82 = nhgen_sin(_tmp267);
    const double _tmp84 = nhgen_sin(_tmp74);
    const double _tmp86 = nhgen_cos(th1);
    const double _tmp268 = _tmp49*l;
    const double _tmp269 = _tmp268*_tmp86;
    const double _tmp270 = _tmp258*lc2;
    const double _tmp271 = _tmp270*_tmp45;
    const double _tmp272 = 2*_tmp43;
    const double _tmp273 = lc2*m2;
    const double _tmp274 = _tmp273*_tmp45;
    const double _tmp275 = _tmp274*_tmp86;
    const double _tmp276 = _tmp275*l;
    const double _tmp277 = I1_xz*_tmp82 + I2_xz*_tmp84;
    const double _tmp278 = _tmp52*_tmp59;
    const double _tmp92 = _tmp278*(_tmp272*(_tmp269 + _tmp271) + 2*_tmp276 + _tmp277);
    const double _tmp279 = 4*_tmp71;
    const double _tmp280 = _tmp72*_tmp75;
    const double _tmp281 = _tmp79*_tmp80;
    const double _tmp282 = _tmp280 + _tmp281;
    const double _tmp283 = 2*_tmp282*_tmp59;
    const double _tmp284 = _tmp260 + m0;
    const double _tmp285 = (1.0/4.0)*_tmp52;
    const double _tmp356 = _tmp279 + _tmp283;
    const double _tmp93 = _tmp285*(_tmp284 + _tmp356) + _tmp92;
    const double _tmp96 = _tmp285*(_tmp284 - _tmp356) - _tmp92;
    const double _tmp99 = (1.0/2.0)*I1_xx + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp259 + (1.0/2.0)*_tmp264;
    const double _tmp286 = _tmp277 + _tmp99;
    const double _tmp287 = _tmp4*r;
    const double _tmp100 = _tmp287*(_tmp276 + _tmp286 + _tmp43*(_tmp269 + 2*_tmp271));
    const double _tmp288 = _tmp282*_tmp4;
    const double _tmp289 = _tmp43*_tmp49;
    const double _tmp290 = _tmp274 + _tmp289;
    const double _tmp291 = _tmp290*_tmp47;
    const double _tmp101 = -_tmp100 - _tmp250*(_tmp288 + _tmp291);
    const double _tmp102 = nhgen_sin(th2);
    const double _tmp106 = nhgen_sin(_tmp19);
    const double _tmp292 = I2_yz*_tmp45;
    const double _tmp293 = _tmp273*_tmp47;
    const double _tmp294 = I2_xy + _tmp293*l;
    const double _tmp112 = _tmp287*(_tmp106*_tmp294 + _tmp292);
    const double _tmp295 = _tmp250*_tmp86;
    const double _tmp296 = _tmp106*_tmp273*_tmp295;
    const double _tmp113 = _tmp112 - _tmp296;
    const double _tmp297 = I1_yz*_tmp43;
    const double _tmp117 = _tmp287*(_tmp102*(I1_xy + _tmp268*_tmp47) + _tmp297);
    const double _tmp298 = _tmp102*_tmp49;
    const double _tmp299 = _tmp295*_tmp298;
    const double _tmp118 = _tmp113 + _tmp117 - _tmp299;
    const double _tmp119 = _tmp100 + _tmp250*(_tmp288 - _tmp291);
    const double _tmp120 = _tmp112 + _tmp296;
    const double _tmp121 = -_tmp117 - _tmp120 - _tmp299;
    const double _tmp125 = _tmp267 + th3;
    const double _tmp126 = I2_xy*_tmp106 + _tmp292;
    const double _tmp127 = -I1_xy*_tmp102 - _tmp126 - _tmp297;
    const double _tmp129 = I2_yy + _tmp266;
    const double _tmp300 = nhgen_cos(th3);
    const double _tmp301 = _tmp270*_tmp300;
    const double _tmp130 = _tmp129 + _tmp301;
    const double _tmp302 = I2_yz*_tmp106;
    const double _tmp135 = _tmp247*(_tmp294*_tmp45 - _tmp302);
    const double _tmp136 = _tmp135 - _tmp275;
    const double _tmp138 = (th3_dot*th3_dot);
    const double _tmp141 = _tmp290*_tmp86;
    const double _tmp142 = _tmp141 - _tmp248*_tmp291;
    const double _tmp144 = (th1_dot*th1_dot);
    const double _tmp149 = _tmp19 - th1;
    const double _tmp303 = _tmp49*nhgen_cos(_tmp16);
    const double _tmp304 = _tmp273*nhgen_cos(_tmp149);
    const double _tmp151 = _tmp303 + _tmp304;
    const double _tmp305 = _tmp49*nhgen_cos(_tmp11);
    const double _tmp306 = _tmp273*nhgen_cos(_tmp20);
    const double _tmp154 = _tmp305 + _tmp306;
    const double _tmp155 = _tmp151 + _tmp154 + _tmp261*l;
    const double _tmp160 = (theta_r_dot*theta_r_dot);
    const double _tmp307 = _tmp106*_tmp293;
    const double _tmp308 = _tmp273*l;
    const double _tmp309 = _tmp72*_tmp84;
    const double _tmp310 = 2*I2_xz*_tmp75;
    const double _tmp358 = _tmp309 - _tmp310;
    const double _tmp312 = 2*_tmp106*_tmp308*_tmp86 + _tmp358;
    const double _tmp359 = _tmp312*_tmp4;
    const double _tmp171 = _tmp307 + _tmp359;
    const double _tmp313 = I1_xy*_tmp43 - I1_yz*_tmp102;
    const double _tmp174 = _tmp247*_tmp313;
    const double _tmp175 = (th2_dot*th2_dot);
    const double _tmp178 = nhgen_sin(_tmp20);
    const double _tmp180 = nhgen_sin(_tmp149);
    const double _tmp314 = _tmp308*(_tmp178 + _tmp180);
    const double _tmp181 = _tmp247*(_tmp314 + _tmp358);
    const double _tmp182 = _tmp181 - _tmp306;
    const double _tmp315 = nhgen_sin(_tmp125);
    const double _tmp316 = nhgen_sin(th3);
    const double _tmp317 = _tmp270*(_tmp315 + _tmp316);
    const double _tmp186 = _tmp247*_tmp317;
    const double _tmp187 = _tmp182 + _tmp186 + _tmp304;
    const double _tmp198 = nhgen_sin(_tmp16);
    const double _tmp200 = nhgen_sin(_tmp11);
    const double _tmp318 = _tmp268*(-_tmp198 + _tmp200);
    const double _tmp319 = -2*I1_xz*_tmp80 + 2*_tmp270*_tmp315 + _tmp79*_tmp82;
    const double _tmp201 = _tmp247*(_tmp318 + _tmp319);
    const double _tmp202 = _tmp151 + _tmp182 + _tmp201 - _tmp305;
    const double _tmp204 = -_tmp135 - _tmp275;
    const double _tmp320 = _tmp248*_tmp47;
    const double _tmp205 = _tmp141 + _tmp289*_tmp320;
    const double _tmp206 = _tmp205 + _tmp274*_tmp320;
    const double _tmp207 = (theta_l_dot*theta_l_dot);
    const double _tmp210 = _tmp307 - _tmp359;
    const double _tmp211 = _tmp181 - _tmp304;
    const double _tmp212 = _tmp186 + _tmp211 + _tmp306;
    const double _tmp214 = _tmp154 + _tmp201 + _tmp211 - _tmp303;
    const double _tmp216 = I2_xy*_tmp45 - _tmp302;
    const double _tmp222 = _tmp317 + _tmp358;
    const double _tmp227 = _tmp319 + _tmp358;
    const double _tmp235 = -_tmp160 + _tmp207;
    const double _tmp360 = theta_l_dot*theta_r_dot;
    const double _tmp369 = 2*_tmp360;
    const double _tmp321 = _tmp160 + _tmp207 - _tmp369;
    const double _tmp322 = _tmp278*l;
    const double _tmp236 = -_tmp321*_tmp322;
    const double _tmp323 = (1.0/2.0)*_tmp4;
    const double _tmp324 = _tmp235*_tmp323*_tmp52;
    const double _tmp237 = _tmp0*_tmp236 + _tmp3*_tmp324;
    const double _tmp238 = -_tmp0*_tmp324 + _tmp236*_tmp3;
    const double _tmp325 = (1.0/2.0)*_tmp144;
    const double _tmp326 = (1.0/2.0)*_tmp175;
    const double _tmp361 = theta_l_dot - theta_r_dot;
    const double _tmp362 = _tmp287*_tmp361;
    const double _tmp330 = _tmp265*_tmp52;
    const double _tmp239 = _tmp321*_tmp330 + _tmp325 + _tmp326 - _tmp362*th1_dot;
    const double _tmp370 = _tmp362 - th1_dot;
    const double _tmp377 = _tmp370*th2_dot;
    const double _tmp240 = _tmp239 + _tmp377;
    const double _tmp242 = _tmp239 - _tmp377;
    const double _tmp333 = th2_dot*th3_dot;
    const double _tmp244 = (1.0/2.0)*_tmp138 + _tmp333;
    const double _tmp378 = _tmp370*th3_dot;
    const double _tmp245 = l2*(-_tmp240 - _tmp244 - _tmp378);
    const double _tmp246 = l2*(-_tmp242 - _tmp244 + _tmp378);
    const double _tmp334 = -_tmp256 + _tmp3;
    const double _tmp335 = _tmp0 - _tmp249;
    const double _tmp336 = _tmp45*l2;
    const double _tmp337 = _tmp291*_tmp4*_tmp52;
    const double _tmp340 = _tmp138 + 2*_tmp333;
    const double _tmp341 = (1.0/2.0)*_tmp340;
    const double _tmp343 = _tmp155*_tmp330;
    const double _tmp363 = 2*th1_dot;
    const double _tmp344 = -_tmp142*_tmp363 + _tmp187*th3_dot + _tmp202*th2_dot;
    const double _tmp345 = _tmp106*_tmp270*_tmp272;
    const double _tmp346 = _tmp345*_tmp4;
    const double _tmp347 = _tmp298*_tmp47;
    const double _tmp348 = 2*_tmp102*_tmp269 + _tmp319;
    const double _tmp349 = _tmp206*_tmp363 + _tmp212*th3_dot + _tmp214*th2_dot;
    const double _tmp351 = _tmp227*th2_dot;
    const double _tmp352 = _tmp270*_tmp316;
    const double _tmp353 = _tmp278*_tmp360;
    const double _tmp364 = _tmp361*r;
    const double _tmp354 = -4*_tmp364*th1_dot;
    const double _tmp355 = (1.0/4.0)*_tmp4;
    const double _tmp367 = _tmp348*_tmp4;
    const double _tmp373 = _tmp253*_tmp361;
    const double _tmp375 = _tmp345 + _tmp358;
    /* Outputs */
    double _blk_JT[25] = {0.0};
    _blk_JT[0] = _tmp8;
    _blk_JT[1] = _tmp250*_tmp334;
    _blk_JT[2] = _tmp26 + _tmp8;
    _blk_JT[3] = -_tmp31 + (1.0/2.0)*_tmp334*r;
    _blk_JT[5] = _tmp250*_tmp335;
    _blk_JT[6] = _tmp32;
    _blk_JT[7] = -_tmp26 + (1.0/2.0)*_tmp335*r;
    _blk_JT[8] = _tmp31 + _tmp32;
    _blk_JT[12] = -1.0/2.0*_tmp251 - 1.0/2.0*_tmp252;
    _blk_JT[13] = (1.0/2.0)*_tmp254 + (1.0/2.0)*_tmp255;
    _blk_JT[17] = _tmp41 + (1.0/2.0)*l1*(-_tmp13 + _tmp18);
    _blk_JT[18] = -_tmp42 + (1.0/2.0)*l1*(_tmp27 - _tmp28);
    _blk_JT[19] = _tmp336 + _tmp43*l1;
    _blk_JT[22] = _tmp41;
    _blk_JT[23] = -_tmp42;
    _blk_JT[24] = _tmp336;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp337 + _tmp93;
    _blk_Mr[1] = _tmp96;
    _blk_Mr[2] = _tmp101;
    _blk_Mr[3] = _tmp118;
    _blk_Mr[4] = _tmp113;
    _blk_Mr[5] = _tmp96;
    _blk_Mr[6] = -_tmp337 + _tmp93;
    _blk_Mr[7] = _tmp119;
    _blk_Mr[8] = _tmp121;
    _blk_Mr[9] = -_tmp120;
    _blk_Mr[10] = _tmp101;
    _blk_Mr[11] = _tmp119;
    _blk_Mr[12] = _tmp270*(_tmp300 + nhgen_cos(_tmp125)) + (1.0/2.0)*_tmp280 + (1.0/2.0)*_tmp281 + _tmp286;
    _blk_Mr[13] = _tmp127;
    _blk_Mr[14] = -_tmp126;
    _blk_Mr[15] = _tmp118;
    _blk_Mr[16] = _tmp121;
    _blk_Mr[17] = _tmp127;
    _blk_Mr[18] = I1_yy + _tmp129 + 2*_tmp301 + _tmp78;
    _blk_Mr[19] = _tmp130;
    _blk_Mr[20] = _tmp113;
    _blk_Mr[21] = -_tmp120;
    _blk_Mr[22] = -_tmp126;
    _blk_Mr[23] = _tmp130;
    _blk_Mr[24] = _tmp129;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = r*(_tmp136*_tmp341 - _tmp142*_tmp325 + _tmp326*(_tmp136 + _tmp174 + _tmp289*(_tmp320 - _tmp86)) + _tmp343*(-_tmp160 + _tmp360) - _tmp344*_tmp373 + th1_dot*(th2_dot*(_tmp171 + _tmp347 + _tmp367) + th3_dot*(_tmp171 + _tmp346)));
    _blk_Vr[1] = r*(_tmp204*_tmp341 - _tmp206*_tmp325 + _tmp326*(-_tmp135 - _tmp174 - _tmp205) + _tmp343*(-_tmp207 + _tmp360) + _tmp349*_tmp373 + th1_dot*(th2_dot*(_tmp210 + _tmp347 - _tmp367) + th3_dot*(_tmp210 - _tmp346)));
    _blk_Vr[2] = _tmp175*(-_tmp216 - _tmp313) - _tmp216*_tmp340 - _tmp291*_tmp322*_tmp369 + _tmp323*(2*_tmp364*(_tmp222*th3_dot + _tmp351) + _tmp52*(-_tmp142*_tmp207 + _tmp160*_tmp206)) + th1_dot*(-_tmp351 - _tmp375*th3_dot);
    _blk_Vr[3] = _tmp227*_tmp325 - _tmp340*_tmp352 - _tmp353*(_tmp227 + _tmp314 + _tmp318) + _tmp355*(_tmp227*_tmp354 + _tmp52*(_tmp160*_tmp214 + _tmp202*_tmp207));
    _blk_Vr[4] = _tmp175*_tmp352 + _tmp325*_tmp375 - _tmp353*(_tmp222 + _tmp314) + _tmp355*(_tmp222*_tmp354 + _tmp52*(_tmp160*_tmp212 + _tmp187*_tmp207));
    double _blk_Jdv[5] = {0.0};
    _blk_Jdv[0] = _tmp237;
    _blk_Jdv[1] = _tmp238;
    _blk_Jdv[2] = _tmp237 + _tmp245*_tmp30 + _tmp246*_tmp29 - l1*(_tmp240*_tmp28 + _tmp242*_tmp27);
    _blk_Jdv[3] = _tmp22*_tmp246 + _tmp238 + _tmp245*_tmp25 - l1*(_tmp13*_tmp242 + _tmp18*_tmp240);
    _blk_Jdv[4] = -_tmp102*_tmp175*l1 - _tmp106*l2*(_tmp175 + _tmp340);
    double _blk_Z[25];
    /* _Z = _JT^-1 _Mr (adjugate over determinant) */
    {
        const double _a0_0 = _blk_JT[0];
        const double _a0_1 = _blk_JT[1];
        const double _a0_2 = _blk_JT[2];
        const double _a0_3 = _blk_JT[3];
        const double _a0_4 = _blk_JT[4];
        const double _a1_0 = _blk_JT[5];
        const double _a1_1 = _blk_JT[6];
        const double _a1_2 = _blk_JT[7];
        const double _a1_3 = _blk_JT[8];
        const double _a1_4 = _blk_JT[9];
        const double _a2_0 = _blk_JT[10];
        const double _a2_1 = _blk_JT[11];
        const double _a2_2 = _blk_JT[12];
        const double _a2_3 = _blk_JT[13];
        const double _a2_4 = _blk_JT[14];
        const double _a3_0 = _blk_JT[15];
        const double _a3_1 = _blk_JT[16];
        const double _a3_2 = _blk_JT[17];
        const double _a3_3 = _blk_JT[18];
        const double _a3_4 = _blk_JT[19];
        const double _a4_0 = _blk_JT[20];
        const double _a4_1 = _blk_JT[21];
        const double _a4_2 = _blk_JT[22];
        const double _a4_3 = _blk_JT[23];
        const double _a4_4 = _blk_JT[24];
        const double _b0_0 = _blk_Mr[0];
        const double _b0_1 = _blk_Mr[1];
        const double _b0_2 = _blk_Mr[2];
        const double _b0_3 = _blk_Mr[3];
        const double _b0_4 = _blk_Mr[4];
        const double _b1_0 = _blk_Mr[5];
        const double _b1_1 = _blk_Mr[6];
        const double _b1_2 = _blk_Mr[7];
        const double _b1_3 = _blk_Mr[8];
        const double _b1_4 = _blk_Mr[9];
        const double _b2_0 = _blk_Mr[10];
        const double _b2_1 = _blk_Mr[11];
        const double _b2_2 = _blk_Mr[12];
        const double _b2_3 = _blk_Mr[13];
        const double _b2_4 = _blk_Mr[14];
        const double _b3_0 = _blk_Mr[15];
        const double _b3_1 = _blk_Mr[16];
        const double _b3_2 = _blk_Mr[17];
        const double _b3_3 = _blk_Mr[18];
        const double _b3_4 = _blk_Mr[19];
        const double _b4_0 = _blk_Mr[20];
        const double _b4_1 = _blk_Mr[21];
        const double _b4_2 = _blk_Mr[22];
        const double _b4_3 = _blk_Mr[23];
        const double _b4_4 = _blk_Mr[24];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82);
        const double _s128 = _a1_1*_a1_2;
        const double _s129 = _a1_3*_a2_1;
        const double _s130 = _s129 + _s88;
        const double _s131 = _s128 + _s130;
        const double _s132 = _a1_1*_a2_2;
        const double _s133 = _a2_1*_a2_3;
        const double _s134 = _s133 + _s58;
        const double _s135 = _s132 + _s134;
        const double _s136 = _a1_1*_a4_2;
        const double _s137 = _a2_1*_a4_3 + _s66;
        const double _s138 = _s136 + _s137;
        const double _s139 = _a0_2*_a1_1;
        const double _s140 = _a0_3*_a2_1 + _s139;
        const double _s141 = _a2_3 + _a4_4;
        const double _s142 = -_s141;
        const double _s143 = _a1_3*_a2_2;
        const double _s144 = _a1_4*_a4_2;
        const double _s145 = _s143 + _s144;
        const double _s146 = _a2_4*_a4_3;
        const double _s147 = -_a2_3*_a4_4 + _s146;
        const double _s148 = -_a1_2*_s142 - _s145 - _s147;
        const double _s149 = _a2_2*_a2_3;
        const double _s150 = _a2_2*_a4_3;
        const double _s151 = _a2_3*_a4_4 - _s146;
        const double _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145;
        const double _s153 = -_a1_2 - _s141;
        const double _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138);
        const double _s155 = _s128 + _s89;
        const double _s156 = _a1_1*_a3_2;
        const double _s157 = _s156 + _s78;
        const double _s158 = _s136 + _s81;
        const double _s159 = _a1_3*_a3_2 + _s144;
        const double _s160 = -_a1_2*_s22 - _s159 - _s27;
        const double _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22;
        const double _s162 = -_a1_2 - _s21;
        const double _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158);
        const double _s164 = _a1_4*_a3_1;
        const double _s165 = _s129 + _s164;
        const double _s166 = _s128 + _s165;
        const double _s167 = _a2_4*_a3_1;
        const double _s168 = _s133 + _s167;
        const double _s169 = _s132 + _s168;
        const double _s170 = _a3_1*_a3_4;
        const double _s171 = _a2_1*_a3_3 + _s170;
        const double _s172 = _s156 + _s171;
        const double _s173 = _a2_3 + _a3_4;
        const double _s174 = -_s173;
        const double _s175 = _a1_4*_a3_2 + _s143;
        const double _s176 = _a2_4*_a3_3;
        const double _s177 = -_a2_3*_a3_4 + _s176;
        const double _s178 = -_a1_2*_s174 - _s175 - _s177;
        const double _s179 = _a2_4*_a3_2;
        const double _s180 = _a2_2*_a3_3;
        const double _s181 = _a2_3*_a3_4 - _s176;
        const double _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175;
        const double _s183 = -_a1_2 - _s173;
        const double _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172);
        const double _s185 = _a1_0*_a1_2;
        const double _s186 = _s185 + _s20;
        const double _s187 = _a1_0*_a3_2;
        const double _s188 = _s187 + _s8;
        const double _s189 = _a1_0*_a4_2;
        const double _s190 = _s12 + _s189;
        const double _s191 = _a0_2*_a1_0;
        const double _s192 = _a0_3*_a3_0;
        const double _s193 = _a0_4*_a4_0;
        const double _s194 = _s192 + _s193;
        const double _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190);
        const double _s196 = _a1_4*_a3_0;
        const double _s197 = _a1_3*_a2_0;
        const double _s198 = _s185 + _s197;
        const double _s199 = _s196 + _s198;
        const double _s200 = _a2_4*_a3_0;
        const double _s201 = _a2_0*_a2_3;
        const double _s202 = _a1_0*_a2_2 + _s201;
        const double _s203 = _s200 + _s202;
        const double _s204 = _a3_0*_a3_4;
        const double _s205 = _a2_0*_a3_3 + _s204;
        const double _s206 = _s187 + _s205;
        const double _s207 = _a0_4*_a3_0;
        const double _s208 = _a0_3*_a2_0;
        const double _s209 = _s191 + _s208;
        const double _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206);
        const double _s211 = _a0_2*_a2_0;
        const double _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13);
        const double _s213 = _s19 + _s198;
        const double _s214 = _s2 + _s202;
        const double _s215 = _a2_0*_a4_3 + _s11;
        const double _s216 = _s189 + _s215;
        const double _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216);
        const double _s218 = _a0_1*_a2_0;
        const double _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93);
        const double _s220 = _a1_0*_a1_1;
        const double _s221 = _s197 + _s220;
        const double _s222 = _s19 + _s221;
        const double _s223 = _a1_0*_a2_1;
        const double _s224 = _s201 + _s223;
        const double _s225 = _s2 + _s224;
        const double _s226 = _a1_0*_a4_1;
        const double _s227 = _s215 + _s226;
        const double _s228 = _a0_1*_a1_0;
        const double _s229 = _s208 + _s228;
        const double _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147);
        const double _s231 = _s20 + _s220;
        const double _s232 = _a1_0*_a3_1;
        const double _s233 = _s232 + _s8;
        const double _s234 = _s12 + _s226;
        const double _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89);
        const double _s236 = _s196 + _s221;
        const double _s237 = _s200 + _s224;
        const double _s238 = _s205 + _s232;
        const double _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177);
        const double _s240 = _s19 + _s220;
        const double _s241 = _s240 + _s53;
        const double _s242 = _s232 + _s42;
        const double _s243 = _s242 + _s7;
        const double _s244 = _s11 + _s226;
        const double _s245 = _s244 + _s46;
        const double _s246 = _a0_2*_a3_0;
        const double _s247 = _s193 + _s246;
        const double _s248 = _a1_2*_a3_1;
        const double _s249 = _s248 + _s88;
        const double _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60);
        const double _s251 = _s17 + _s220;
        const double _s252 = _s196 + _s251;
        const double _s253 = _s0 + _s223;
        const double _s254 = _s200 + _s253;
        const double _s255 = _s232 + _s5;
        const double _s256 = _s204 + _s255;
        const double _s257 = _s211 + _s228;
        const double _s258 = _a2_2 + _a3_4;
        const double _s259 = -_s258;
        const double _s260 = _s164 + _s86;
        const double _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260);
        const double _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48);
        const double _s263 = _s17 + _s240;
        const double _s264 = _s2 + _s253;
        const double _s265 = _s10 + _s244;
        const double _s266 = _a2_2 + _a4_4;
        const double _s267 = -_s266;
        const double _s268 = _s86 + _s88;
        const double _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268);
        const double _s270 = _a0_3*_a4_0;
        const double _s271 = _s246 + _s270;
        const double _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106);
        const double _s273 = _s110 + _s251;
        const double _s274 = _s101 + _s253;
        const double _s275 = _s105 + _s226;
        const double _s276 = _s10 + _s275;
        const double _s277 = _a2_2 + _a4_3;
        const double _s278 = -_s277;
        const double _s279 = _a2_3*_a4_2;
        const double _s280 = _a1_3*_a4_1;
        const double _s281 = _s280 + _s86;
        const double _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281);
        const double _s283 = _s110 + _s220 + _s53;
        const double _s284 = _s103 + _s242;
        const double _s285 = _s275 + _s46;
        const double _s286 = _s248 + _s280;
        const double _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286);
        const double _s288 = _s18 + _s251;
        const double _s289 = _s1 + _s253;
        const double _s290 = _s255 + _s6;
        const double _s291 = _a2_2 + _a3_3;
        const double _s292 = -_s291;
        const double _s293 = _s86 + _s87;
        const double _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293);
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_Z[0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184);
        _blk_Z[1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184);
        _blk_Z[2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184);
        _blk_Z[3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184);
        _blk_Z[4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184);
        _blk_Z[5] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210);
        _blk_Z[6] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210);
        _blk_Z[7] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210);
        _blk_Z[8] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210);
        _blk_Z[9] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210);
        _blk_Z[10] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239);
        _blk_Z[11] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239);
        _blk_Z[12] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239);
        _blk_Z[13] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239);
        _blk_Z[14] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239);
        _blk_Z[15] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261);
        _blk_Z[16] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261);
        _blk_Z[17] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261);
        _blk_Z[18] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261);
        _blk_Z[19] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261);
        _blk_Z[20] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294);
        _blk_Z[21] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294);
        _blk_Z[22] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294);
        _blk_Z[23] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294);
        _blk_Z[24] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3; (void)_b0_4;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3; (void)_b1_4;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3; (void)_b2_4;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3; (void)_b3_4;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0; (void)_b4_1; (void)_b4_2; (void)_b4_3; (void)_b4_4;
    }
    double _blk_ZT[25];
    _blk_ZT[0] = _blk_Z[0];
    _blk_ZT[1] = _blk_Z[5];
    _blk_ZT[2] = _blk_Z[10];
    _blk_ZT[3] = _blk_Z[15];
    _blk_ZT[4] = _blk_Z[20];
    _blk_ZT[5] = _blk_Z[1];
    _blk_ZT[6] = _blk_Z[6];
    _blk_ZT[7] = _blk_Z[11];
    _blk_ZT[8] = _blk_Z[16];
    _blk_ZT[9] = _blk_Z[21];
    _blk_ZT[10] = _blk_Z[2];
    _blk_ZT[11] = _blk_Z[7];
    _blk_ZT[12] = _blk_Z[12];
    _blk_ZT[13] = _blk_Z[17];
    _blk_ZT[14] = _blk_Z[22];
    _blk_ZT[15] = _blk_Z[3];
    _blk_ZT[16] = _blk_Z[8];
    _blk_ZT[17] = _blk_Z[13];
    _blk_ZT[18] = _blk_Z[18];
    _blk_ZT[19] = _blk_Z[23];
    _blk_ZT[20] = _blk_Z[4];
    _blk_ZT[21] = _blk_Z[9];
    _blk_ZT[22] = _blk_Z[14];
    _blk_ZT[23] = _blk_Z[19];
    _blk_ZT[24] = _blk_Z[24];
    double _blk_Mbar[25];
    /* _Mbar = _JT^-1 _ZT (adjugate over determinant) */
    {
        const double _a0_0 = _blk_JT[0];
        const double _a0_1 = _blk_JT[1];
        const double _a0_2 = _blk_JT[2];
        const double _a0_3 = _blk_JT[3];
        const double _a0_4 = _blk_JT[4];
        const double _a1_0 = _blk_JT[5];
        const double _a1_1 = _blk_JT[6];
        const double _a1_2 = _blk_JT[7];
        const double _a1_3 = _blk_JT[8];
        const double _a1_4 = _blk_JT[9];
        const double _a2_0 = _blk_JT[10];
        const double _a2_1 = _blk_JT[11];
        const double _a2_2 = _blk_JT[12];
        const double _a2_3 = _blk_JT[13];
        const double _a2_4 = _blk_JT[14];
        const double _a3_0 = _blk_JT[15];
        const double _a3_1 = _blk_JT[16];
        const double _a3_2 = _blk_JT[17];
        const double _a3_3 = _blk_JT[18];
        const double _a3_4 = _blk_JT[19];
        const double _a4_0 = _blk_JT[20];
        const double _a4_1 = _blk_JT[21];
        const double _a4_2 = _blk_JT[22];
        const double _a4_3 = _blk_JT[23];
        const double _a4_4 = _blk_JT[24];
        const double _b0_0 = _blk_ZT[0];
        const double _b0_1 = _blk_ZT[1];
        const double _b0_2 = _blk_ZT[2];
        const double _b0_3 = _blk_ZT[3];
        const double _b0_4 = _blk_ZT[4];
        const double _b1_0 = _blk_ZT[5];
        const double _b1_1 = _blk_ZT[6];
        const double _b1_2 = _blk_ZT[7];
        const double _b1_3 = _blk_ZT[8];
        const double _b1_4 = _blk_ZT[9];
        const double _b2_0 = _blk_ZT[10];
        const double _b2_1 = _blk_ZT[11];
        const double _b2_2 = _blk_ZT[12];
        const double _b2_3 = _blk_ZT[13];
        const double _b2_4 = _blk_ZT[14];
        const double _b3_0 = _blk_ZT[15];
        const double _b3_1 = _blk_ZT[16];
        const double _b3_2 = _blk_ZT[17];
        const double _b3_3 = _blk_ZT[18];
        const double _b3_4 = _blk_ZT[19];
        const double _b4_0 = _blk_ZT[20];
        const double _b4_1 = _blk_ZT[21];
        const double _b4_2 = _blk_ZT[22];
        const double _b4_3 = _blk_ZT[23];
        const double _b4_4 = _blk_ZT[24];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82);
        const double _s128 = _a1_1*_a1_2;
        const double _s129 = _a1_3*_a2_1;
        const double _s130 = _s129 + _s88;
        const double _s131 = _s128 + _s130;
        const double _s132 = _a1_1*_a2_2;
        const double _s133 = _a2_1*_a2_3;
        const double _s134 = _s133 + _s58;
        const double _s135 = _s132 + _s134;
        const double _s136 = _a1_1*_a4_2;
        const double _s137 = _a2_1*_a4_3 + _s66;
        const double _s138 = _s136 + _s137;
        const double _s139 = _a0_2*_a1_1;
        const double _s140 = _a0_3*_a2_1 + _s139;
        const double _s141 = _a2_3 + _a4_4;
        const double _s142 = -_s141;
        const double _s143 = _a1_3*_a2_2;
        const double _s144 = _a1_4*_a4_2;
        const double _s145 = _s143 + _s144;
        const double _s146 = _a2_4*_a4_3;
        const double _s147 = -_a2_3*_a4_4 + _s146;
        const double _s148 = -_a1_2*_s142 - _s145 - _s147;
        const double _s149 = _a2_2*_a2_3;
        const double _s150 = _a2_2*_a4_3;
        const double _s151 = _a2_3*_a4_4 - _s146;
        const double _s152 = -_a1_2*_s151 - _a1_3*(_s149 + _s24) - _a1_4*(_s150 + _s32) - _s142*_s145;
        const double _s153 = -_a1_2 - _s141;
        const double _s154 = _a0_1*_s152 + _a0_2*(_a1_2*_s131 + _a1_3*_s135 + _a1_4*_s138) + _a0_3*(_a2_2*_s131 + _a2_3*_s135 + _a2_4*_s138) + _a0_4*(_a4_2*_s131 + _a4_3*_s135 + _a4_4*_s138) - _s148*(-_s125 - _s140) - _s153*(-_a0_2*_s131 - _a0_3*_s135 - _a0_4*_s138);
        const double _s155 = _s128 + _s89;
        const double _s156 = _a1_1*_a3_2;
        const double _s157 = _s156 + _s78;
        const double _s158 = _s136 + _s81;
        const double _s159 = _a1_3*_a3_2 + _s144;
        const double _s160 = -_a1_2*_s22 - _s159 - _s27;
        const double _s161 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s159*_s22;
        const double _s162 = -_a1_2 - _s21;
        const double _s163 = -_a0_1*_s161 - _a0_2*(_a1_2*_s155 + _a1_3*_s157 + _a1_4*_s158) - _a0_3*(_a3_2*_s155 + _a3_3*_s157 + _a3_4*_s158) - _a0_4*(_a4_2*_s155 + _a4_3*_s157 + _a4_4*_s158) + _s160*(-_s126 - _s139) + _s162*(-_a0_2*_s155 - _a0_3*_s157 - _a0_4*_s158);
        const double _s164 = _a1_4*_a3_1;
        const double _s165 = _s129 + _s164;
        const double _s166 = _s128 + _s165;
        const double _s167 = _a2_4*_a3_1;
        const double _s168 = _s133 + _s167;
        const double _s169 = _s132 + _s168;
        const double _s170 = _a3_1*_a3_4;
        const double _s171 = _a2_1*_a3_3 + _s170;
        const double _s172 = _s156 + _s171;
        const double _s173 = _a2_3 + _a3_4;
        const double _s174 = -_s173;
        const double _s175 = _a1_4*_a3_2 + _s143;
        const double _s176 = _a2_4*_a3_3;
        const double _s177 = -_a2_3*_a3_4 + _s176;
        const double _s178 = -_a1_2*_s174 - _s175 - _s177;
        const double _s179 = _a2_4*_a3_2;
        const double _s180 = _a2_2*_a3_3;
        const double _s181 = _a2_3*_a3_4 - _s176;
        const double _s182 = -_a1_2*_s181 - _a1_3*(_s149 + _s179) - _a1_4*(_a3_2*_a3_4 + _s180) - _s174*_s175;
        const double _s183 = -_a1_2 - _s173;
        const double _s184 = -_a0_1*_s182 - _a0_2*(_a1_2*_s166 + _a1_3*_s169 + _a1_4*_s172) - _a0_3*(_a2_2*_s166 + _a2_3*_s169 + _a2_4*_s172) - _a0_4*(_a3_2*_s166 + _a3_3*_s169 + _a3_4*_s172) + _s178*(-_a0_4*_a3_1 - _s140) + _s183*(-_a0_2*_s166 - _a0_3*_s169 - _a0_4*_s172);
        const double _s185 = _a1_0*_a1_2;
        const double _s186 = _s185 + _s20;
        const double _s187 = _a1_0*_a3_2;
        const double _s188 = _s187 + _s8;
        const double _s189 = _a1_0*_a4_2;
        const double _s190 = _s12 + _s189;
        const double _s191 = _a0_2*_a1_0;
        const double _s192 = _a0_3*_a3_0;
        const double _s193 = _a0_4*_a4_0;
        const double _s194 = _s192 + _s193;
        const double _s195 = _a0_0*_s161 + _a0_2*(_a1_2*_s186 + _a1_3*_s188 + _a1_4*_s190) + _a0_3*(_a3_2*_s186 + _a3_3*_s188 + _a3_4*_s190) + _a0_4*(_a4_2*_s186 + _a4_3*_s188 + _a4_4*_s190) - _s160*(-_s191 - _s194) - _s162*(-_a0_2*_s186 - _a0_3*_s188 - _a0_4*_s190);
        const double _s196 = _a1_4*_a3_0;
        const double _s197 = _a1_3*_a2_0;
        const double _s198 = _s185 + _s197;
        const double _s199 = _s196 + _s198;
        const double _s200 = _a2_4*_a3_0;
        const double _s201 = _a2_0*_a2_3;
        const double _s202 = _a1_0*_a2_2 + _s201;
        const double _s203 = _s200 + _s202;
        const double _s204 = _a3_0*_a3_4;
        const double _s205 = _a2_0*_a3_3 + _s204;
        const double _s206 = _s187 + _s205;
        const double _s207 = _a0_4*_a3_0;
        const double _s208 = _a0_3*_a2_0;
        const double _s209 = _s191 + _s208;
        const double _s210 = _a0_0*_s182 + _a0_2*(_a1_2*_s199 + _a1_3*_s203 + _a1_4*_s206) + _a0_3*(_a2_2*_s199 + _a2_3*_s203 + _a2_4*_s206) + _a0_4*(_a3_2*_s199 + _a3_3*_s203 + _a3_4*_s206) - _s178*(-_s207 - _s209) - _s183*(-_a0_2*_s199 - _a0_3*_s203 - _a0_4*_s206);
        const double _s211 = _a0_2*_a2_0;
        const double _s212 = -_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s194 - _s211) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13);
        const double _s213 = _s19 + _s198;
        const double _s214 = _s2 + _s202;
        const double _s215 = _a2_0*_a4_3 + _s11;
        const double _s216 = _s189 + _s215;
        const double _s217 = -_a0_0*_s152 - _a0_2*(_a1_2*_s213 + _a1_3*_s214 + _a1_4*_s216) - _a0_3*(_a2_2*_s213 + _a2_3*_s214 + _a2_4*_s216) - _a0_4*(_a4_2*_s213 + _a4_3*_s214 + _a4_4*_s216) + _s148*(-_s193 - _s209) + _s153*(-_a0_2*_s213 - _a0_3*_s214 - _a0_4*_s216);
        const double _s218 = _a0_1*_a2_0;
        const double _s219 = _a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s194 - _s218) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93);
        const double _s220 = _a1_0*_a1_1;
        const double _s221 = _s197 + _s220;
        const double _s222 = _s19 + _s221;
        const double _s223 = _a1_0*_a2_1;
        const double _s224 = _s201 + _s223;
        const double _s225 = _s2 + _s224;
        const double _s226 = _a1_0*_a4_1;
        const double _s227 = _s215 + _s226;
        const double _s228 = _a0_1*_a1_0;
        const double _s229 = _s208 + _s228;
        const double _s230 = _a0_0*(-_a1_1*_s151 - _a1_3*_s134 - _a1_4*_s137 - _s130*_s142) + _a0_1*(_a1_1*_s222 + _a1_3*_s225 + _a1_4*_s227) + _a0_3*(_a2_1*_s222 + _a2_3*_s225 + _a2_4*_s227) + _a0_4*(_a4_1*_s222 + _a4_3*_s225 + _a4_4*_s227) - (-_a1_1 - _s141)*(-_a0_1*_s222 - _a0_3*_s225 - _a0_4*_s227) - (-_s193 - _s229)*(-_a1_1*_s142 - _s130 - _s147);
        const double _s231 = _s20 + _s220;
        const double _s232 = _a1_0*_a3_1;
        const double _s233 = _s232 + _s8;
        const double _s234 = _s12 + _s226;
        const double _s235 = -_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s231 + _a1_3*_s233 + _a1_4*_s234) - _a0_3*(_a3_1*_s231 + _a3_3*_s233 + _a3_4*_s234) - _a0_4*(_a4_1*_s231 + _a4_3*_s233 + _a4_4*_s234) + (-_a1_1 - _s21)*(-_a0_1*_s231 - _a0_3*_s233 - _a0_4*_s234) + (-_s194 - _s228)*(-_a1_1*_s22 - _s27 - _s89);
        const double _s236 = _s196 + _s221;
        const double _s237 = _s200 + _s224;
        const double _s238 = _s205 + _s232;
        const double _s239 = -_a0_0*(-_a1_1*_s181 - _a1_3*_s168 - _a1_4*_s171 - _s165*_s174) - _a0_1*(_a1_1*_s236 + _a1_3*_s237 + _a1_4*_s238) - _a0_3*(_a2_1*_s236 + _a2_3*_s237 + _a2_4*_s238) - _a0_4*(_a3_1*_s236 + _a3_3*_s237 + _a3_4*_s238) + (-_a1_1 - _s173)*(-_a0_1*_s236 - _a0_3*_s237 - _a0_4*_s238) + (-_s207 - _s229)*(-_a1_1*_s174 - _s165 - _s177);
        const double _s240 = _s19 + _s220;
        const double _s241 = _s240 + _s53;
        const double _s242 = _s232 + _s42;
        const double _s243 = _s242 + _s7;
        const double _s244 = _s11 + _s226;
        const double _s245 = _s244 + _s46;
        const double _s246 = _a0_2*_a3_0;
        const double _s247 = _s193 + _s246;
        const double _s248 = _a1_2*_a3_1;
        const double _s249 = _s248 + _s88;
        const double _s250 = _a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s249*_s56) + _a0_1*(_a1_1*_s241 + _a1_2*_s243 + _a1_4*_s245) + _a0_2*(_a3_1*_s241 + _a3_2*_s243 + _a3_4*_s245) + _a0_4*(_a4_1*_s241 + _a4_2*_s243 + _a4_4*_s245) - (-_a1_1 - _s55)*(-_a0_1*_s241 - _a0_2*_s243 - _a0_4*_s245) - (-_s228 - _s247)*(-_a1_1*_s56 - _s249 - _s60);
        const double _s251 = _s17 + _s220;
        const double _s252 = _s196 + _s251;
        const double _s253 = _s0 + _s223;
        const double _s254 = _s200 + _s253;
        const double _s255 = _s232 + _s5;
        const double _s256 = _s204 + _s255;
        const double _s257 = _s211 + _s228;
        const double _s258 = _a2_2 + _a3_4;
        const double _s259 = -_s258;
        const double _s260 = _s164 + _s86;
        const double _s261 = _a0_0*(-_a1_1*(_a2_2*_a3_4 - _s179) - _a1_2*(_s167 + _s72) - _a1_4*(_s170 + _s76) - _s259*_s260) + _a0_1*(_a1_1*_s252 + _a1_2*_s254 + _a1_4*_s256) + _a0_2*(_a2_1*_s252 + _a2_2*_s254 + _a2_4*_s256) + _a0_4*(_a3_1*_s252 + _a3_2*_s254 + _a3_4*_s256) - (-_a1_1 - _s258)*(-_a0_1*_s252 - _a0_2*_s254 - _a0_4*_s256) - (-_s207 - _s257)*(-_a1_1*_s259 + _a2_2*_a3_4 - _s179 - _s260);
        const double _s262 = -_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s218 - _s247) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48);
        const double _s263 = _s17 + _s240;
        const double _s264 = _s2 + _s253;
        const double _s265 = _s10 + _s244;
        const double _s266 = _a2_2 + _a4_4;
        const double _s267 = -_s266;
        const double _s268 = _s86 + _s88;
        const double _s269 = -_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s267*_s268) - _a0_1*(_a1_1*_s263 + _a1_2*_s264 + _a1_4*_s265) - _a0_2*(_a2_1*_s263 + _a2_2*_s264 + _a2_4*_s265) - _a0_4*(_a4_1*_s263 + _a4_2*_s264 + _a4_4*_s265) + (-_a1_1 - _s266)*(-_a0_1*_s263 - _a0_2*_s264 - _a0_4*_s265) + (-_s193 - _s257)*(-_a1_1*_s267 + _a2_2*_a4_4 - _s24 - _s268);
        const double _s270 = _a0_3*_a4_0;
        const double _s271 = _s246 + _s270;
        const double _s272 = _a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s218 - _s271) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106);
        const double _s273 = _s110 + _s251;
        const double _s274 = _s101 + _s253;
        const double _s275 = _s105 + _s226;
        const double _s276 = _s10 + _s275;
        const double _s277 = _a2_2 + _a4_3;
        const double _s278 = -_s277;
        const double _s279 = _a2_3*_a4_2;
        const double _s280 = _a1_3*_a4_1;
        const double _s281 = _s280 + _s86;
        const double _s282 = _a0_0*(-_a1_1*(_s150 - _s279) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s278*_s281) + _a0_1*(_a1_1*_s273 + _a1_2*_s274 + _a1_3*_s276) + _a0_2*(_a2_1*_s273 + _a2_2*_s274 + _a2_3*_s276) + _a0_3*(_a4_1*_s273 + _a4_2*_s274 + _a4_3*_s276) - (-_a1_1 - _s277)*(-_a0_1*_s273 - _a0_2*_s274 - _a0_3*_s276) - (-_s257 - _s270)*(-_a1_1*_s278 + _a2_2*_a4_3 - _s279 - _s281);
        const double _s283 = _s110 + _s220 + _s53;
        const double _s284 = _s103 + _s242;
        const double _s285 = _s275 + _s46;
        const double _s286 = _s248 + _s280;
        const double _s287 = -_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s286) - _a0_1*(_a1_1*_s283 + _a1_2*_s284 + _a1_3*_s285) - _a0_2*(_a3_1*_s283 + _a3_2*_s284 + _a3_3*_s285) - _a0_3*(_a4_1*_s283 + _a4_2*_s284 + _a4_3*_s285) + (-_a1_1 - _s111)*(-_a0_1*_s283 - _a0_2*_s284 - _a0_3*_s285) + (-_s228 - _s271)*(-_a1_1*_s112 - _s116 - _s286);
        const double _s288 = _s18 + _s251;
        const double _s289 = _s1 + _s253;
        const double _s290 = _s255 + _s6;
        const double _s291 = _a2_2 + _a3_3;
        const double _s292 = -_s291;
        const double _s293 = _s86 + _s87;
        const double _s294 = -_a0_0*(-_a1_1*(_s180 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s292*_s293) - _a0_1*(_a1_1*_s288 + _a1_2*_s289 + _a1_3*_s290) - _a0_2*(_a2_1*_s288 + _a2_2*_s289 + _a2_3*_s290) - _a0_3*(_a3_1*_s288 + _a3_2*_s289 + _a3_3*_s290) + (-_a1_1 - _s291)*(-_a0_1*_s288 - _a0_2*_s289 - _a0_3*_s290) + (-_s192 - _s257)*(-_a1_1*_s292 + _a2_2*_a3_3 - _s23 - _s293);
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_Mbar[0] = _inv*(_b0_0*_s90 + _b1_0*_s127 + _b2_0*_s163 + _b3_0*_s154 + _b4_0*_s184);
        _blk_Mbar[1] = _inv*(_b0_1*_s90 + _b1_1*_s127 + _b2_1*_s163 + _b3_1*_s154 + _b4_1*_s184);
        _blk_Mbar[2] = _inv*(_b0_2*_s90 + _b1_2*_s127 + _b2_2*_s163 + _b3_2*_s154 + _b4_2*_s184);
        _blk_Mbar[3] = _inv*(_b0_3*_s90 + _b1_3*_s127 + _b2_3*_s163 + _b3_3*_s154 + _b4_3*_s184);
        _blk_Mbar[4] = _inv*(_b0_4*_s90 + _b1_4*_s127 + _b2_4*_s163 + _b3_4*_s154 + _b4_4*_s184);
        _blk_Mbar[5] = _inv*(_b0_0*_s37 + _b1_0*_s212 + _b2_0*_s195 + _b3_0*_s217 + _b4_0*_s210);
        _blk_Mbar[6] = _inv*(_b0_1*_s37 + _b1_1*_s212 + _b2_1*_s195 + _b3_1*_s217 + _b4_1*_s210);
        _blk_Mbar[7] = _inv*(_b0_2*_s37 + _b1_2*_s212 + _b2_2*_s195 + _b3_2*_s217 + _b4_2*_s210);
        _blk_Mbar[8] = _inv*(_b0_3*_s37 + _b1_3*_s212 + _b2_3*_s195 + _b3_3*_s217 + _b4_3*_s210);
        _blk_Mbar[9] = _inv*(_b0_4*_s37 + _b1_4*_s212 + _b2_4*_s195 + _b3_4*_s217 + _b4_4*_s210);
        _blk_Mbar[10] = _inv*(_b0_0*_s100 + _b1_0*_s219 + _b2_0*_s235 + _b3_0*_s230 + _b4_0*_s239);
        _blk_Mbar[11] = _inv*(_b0_1*_s100 + _b1_1*_s219 + _b2_1*_s235 + _b3_1*_s230 + _b4_1*_s239);
        _blk_Mbar[12] = _inv*(_b0_2*_s100 + _b1_2*_s219 + _b2_2*_s235 + _b3_2*_s230 + _b4_2*_s239);
        _blk_Mbar[13] = _inv*(_b0_3*_s100 + _b1_3*_s219 + _b2_3*_s235 + _b3_3*_s230 + _b4_3*_s239);
        _blk_Mbar[14] = _inv*(_b0_4*_s100 + _b1_4*_s219 + _b2_4*_s235 + _b3_4*_s230 + _b4_4*_s239);
        _blk_Mbar[15] = _inv*(_b0_0*_s71 + _b1_0*_s262 + _b2_0*_s250 + _b3_0*_s269 + _b4_0*_s261);
        _blk_Mbar[16] = _inv*(_b0_1*_s71 + _b1_1*_s262 + _b2_1*_s250 + _b3_1*_s269 + _b4_1*_s261);
        _blk_Mbar[17] = _inv*(_b0_2*_s71 + _b1_2*_s262 + _b2_2*_s250 + _b3_2*_s269 + _b4_2*_s261);
        _blk_Mbar[18] = _inv*(_b0_3*_s71 + _b1_3*_s262 + _b2_3*_s250 + _b3_3*_s269 + _b4_3*_s261);
        _blk_Mbar[19] = _inv*(_b0_4*_s71 + _b1_4*_s262 + _b2_4*_s250 + _b3_4*_s269 + _b4_4*_s261);
        _blk_Mbar[20] = _inv*(_b0_0*_s124 + _b1_0*_s272 + _b2_0*_s287 + _b3_0*_s282 + _b4_0*_s294);
        _blk_Mbar[21] = _inv*(_b0_1*_s124 + _b1_1*_s272 + _b2_1*_s287 + _b3_1*_s282 + _b4_1*_s294);
        _blk_Mbar[22] = _inv*(_b0_2*_s124 + _b1_2*_s272 + _b2_2*_s287 + _b3_2*_s282 + _b4_2*_s294);
        _blk_Mbar[23] = _inv*(_b0_3*_s124 + _b1_3*_s272 + _b2_3*_s287 + _b3_3*_s282 + _b4_3*_s294);
        _blk_Mbar[24] = _inv*(_b0_4*_s124 + _b1_4*_s272 + _b2_4*_s287 + _b3_4*_s282 + _b4_4*_s294);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3; (void)_b0_4;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3; (void)_b1_4;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3; (void)_b2_4;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3; (void)_b3_4;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0; (void)_b4_1; (void)_b4_2; (void)_b4_3; (void)_b4_4;
    }
    double _blk_a[5];
    /* _a = _JT^-1 _Vr (adjugate over determinant) */
    {
        const double _a0_0 = _blk_JT[0];
        const double _a0_1 = _blk_JT[1];
        const double _a0_2 = _blk_JT[2];
        const double _a0_3 = _blk_JT[3];
        const double _a0_4 = _blk_JT[4];
        const double _a1_0 = _blk_JT[5];
        const double _a1_1 = _blk_JT[6];
        const double _a1_2 = _blk_JT[7];
        const double _a1_3 = _blk_JT[8];
        const double _a1_4 = _blk_JT[9];
        const double _a2_0 = _blk_JT[10];
        const double _a2_1 = _blk_JT[11];
        const double _a2_2 = _blk_JT[12];
        const double _a2_3 = _blk_JT[13];
        const double _a2_4 = _blk_JT[14];
        const double _a3_0 = _blk_JT[15];
        const double _a3_1 = _blk_JT[16];
        const double _a3_2 = _blk_JT[17];
        const double _a3_3 = _blk_JT[18];
        const double _a3_4 = _blk_JT[19];
        const double _a4_0 = _blk_JT[20];
        const double _a4_1 = _blk_JT[21];
        const double _a4_2 = _blk_JT[22];
        const double _a4_3 = _blk_JT[23];
        const double _a4_4 = _blk_JT[24];
        const double _b0_0 = _blk_Vr[0];
        const double _b1_0 = _blk_Vr[1];
        const double _b2_0 = _blk_Vr[2];
        const double _b3_0 = _blk_Vr[3];
        const double _b4_0 = _blk_Vr[4];
        const double _s0 = _a2_0*_a2_2;
        const double _s1 = _a2_3*_a3_0;
        const double _s2 = _a2_4*_a4_0;
        const double _s3 = _s1 + _s2;
        const double _s4 = _s0 + _s3;
        const double _s5 = _a2_0*_a3_2;
        const double _s6 = _a3_0*_a3_3;
        const double _s7 = _a3_4*_a4_0;
        const double _s8 = _s6 + _s7;
        const double _s9 = _s5 + _s8;
        const double _s10 = _a2_0*_a4_2;
        const double _s11 = _a4_0*_a4_4;
        const double _s12 = _a3_0*_a4_3 + _s11;
        const double _s13 = _s10 + _s12;
        const double _s14 = _a2_2*_s4 + _a2_3*_s9 + _a2_4*_s13;
        const double _s15 = _a3_2*_s4 + _a3_3*_s9 + _a3_4*_s13;
        const double _s16 = _a4_2*_s4 + _a4_3*_s9 + _a4_4*_s13;
        const double _s17 = _a1_2*_a2_0;
        const double _s18 = _a1_3*_a3_0;
        const double _s19 = _a1_4*_a4_0;
        const double _s20 = _s18 + _s19;
        const double _s21 = _a3_3 + _a4_4;
        const double _s22 = -_s21;
        const double _s23 = _a2_3*_a3_2;
        const double _s24 = _a2_4*_a4_2;
        const double _s25 = _s23 + _s24;
        const double _s26 = _a3_4*_a4_3;
        const double _s27 = -_a3_3*_a4_4 + _s26;
        const double _s28 = -_a2_2*_s22 - _s25 - _s27;
        const double _s29 = _a3_4*_a4_2;
        const double _s30 = _a3_2*_a3_3 + _s29;
        const double _s31 = _a3_2*_a4_3;
        const double _s32 = _a4_2*_a4_4;
        const double _s33 = _s31 + _s32;
        const double _s34 = _a3_3*_a4_4 - _s26;
        const double _s35 = -_a2_2*_s34 - _a2_3*_s30 - _a2_4*_s33 - _s22*_s25;
        const double _s36 = -_a2_2 - _s21;
        const double _s37 = _a1_0*_s35 + _a1_2*_s14 + _a1_3*_s15 + _a1_4*_s16 - _s28*(-_s17 - _s20) - _s36*(-_a1_2*_s4 - _a1_3*_s9 - _a1_4*_s13);
        const double _s38 = _a2_0*_a2_1;
        const double _s39 = _a2_2*_a3_0 + _s38;
        const double _s40 = _s2 + _s39;
        const double _s41 = _a2_0*_a3_1;
        const double _s42 = _a3_0*_a3_2;
        const double _s43 = _s41 + _s42;
        const double _s44 = _s43 + _s7;
        const double _s45 = _a2_0*_a4_1;
        const double _s46 = _a3_0*_a4_2;
        const double _s47 = _s45 + _s46;
        const double _s48 = _s11 + _s47;
        const double _s49 = _a2_1*_s40 + _a2_2*_s44 + _a2_4*_s48;
        const double _s50 = _a3_1*_s40 + _a3_2*_s44 + _a3_4*_s48;
        const double _s51 = _a4_1*_s40 + _a4_2*_s44 + _a4_4*_s48;
        const double _s52 = _a1_1*_a2_0;
        const double _s53 = _a1_2*_a3_0;
        const double _s54 = _s52 + _s53;
        const double _s55 = _a3_2 + _a4_4;
        const double _s56 = -_s55;
        const double _s57 = _a2_2*_a3_1;
        const double _s58 = _a2_4*_a4_1;
        const double _s59 = _s57 + _s58;
        const double _s60 = -_a3_2*_a4_4 + _s29;
        const double _s61 = -_a2_1*_s56 - _s59 - _s60;
        const double _s62 = _a3_1*_a3_2;
        const double _s63 = _a3_4*_a4_1;
        const double _s64 = _s62 + _s63;
        const double _s65 = _a3_1*_a4_2;
        const double _s66 = _a4_1*_a4_4;
        const double _s67 = _s65 + _s66;
        const double _s68 = _a3_2*_a4_4 - _s29;
        const double _s69 = -_a2_1*_s68 - _a2_2*_s64 - _a2_4*_s67 - _s56*_s59;
        const double _s70 = -_a2_1 - _s55;
        const double _s71 = _a1_0*_s69 + _a1_1*_s49 + _a1_2*_s50 + _a1_4*_s51 - _s61*(-_s19 - _s54) - _s70*(-_a1_1*_s40 - _a1_2*_s44 - _a1_4*_s48);
        const double _s72 = _a2_1*_a2_2;
        const double _s73 = _a2_3*_a3_1;
        const double _s74 = _s58 + _s73;
        const double _s75 = _s72 + _s74;
        const double _s76 = _a2_1*_a3_2;
        const double _s77 = _a3_1*_a3_3;
        const double _s78 = _s63 + _s77;
        const double _s79 = _s76 + _s78;
        const double _s80 = _a2_1*_a4_2;
        const double _s81 = _a3_1*_a4_3 + _s66;
        const double _s82 = _s80 + _s81;
        const double _s83 = _a2_2*_s75 + _a2_3*_s79 + _a2_4*_s82;
        const double _s84 = _a3_2*_s75 + _a3_3*_s79 + _a3_4*_s82;
        const double _s85 = _a4_2*_s75 + _a4_3*_s79 + _a4_4*_s82;
        const double _s86 = _a1_2*_a2_1;
        const double _s87 = _a1_3*_a3_1;
        const double _s88 = _a1_4*_a4_1;
        const double _s89 = _s87 + _s88;
        const double _s90 = -_a1_1*_s35 - _a1_2*_s83 - _a1_3*_s84 - _a1_4*_s85 + _s28*(-_s86 - _s89) + _s36*(-_a1_2*_s75 - _a1_3*_s79 - _a1_4*_s82);
        const double _s91 = _s3 + _s38;
        const double _s92 = _s41 + _s8;
        const double _s93 = _s12 + _s45;
        const double _s94 = _a2_1*_s91 + _a2_3*_s92 + _a2_4*_s93;
        const double _s95 = _a3_1*_s91 + _a3_3*_s92 + _a3_4*_s93;
        const double _s96 = _a4_1*_s91 + _a4_3*_s92 + _a4_4*_s93;
        const double _s97 = -_a2_1*_s22 - _s27 - _s74;
        const double _s98 = -_a2_1*_s34 - _a2_3*_s78 - _a2_4*_s81 - _s22*_s74;
        const double _s99 = -_a2_1 - _s21;
        const double _s100 = -_a1_0*_s98 - _a1_1*_s94 - _a1_3*_s95 - _a1_4*_s96 + _s97*(-_s20 - _s52) + _s99*(-_a1_1*_s91 - _a1_3*_s92 - _a1_4*_s93);
        const double _s101 = _a2_3*_a4_0;
        const double _s102 = _s101 + _s39;
        const double _s103 = _a3_3*_a4_0;
        const double _s104 = _s103 + _s43;
        const double _s105 = _a4_0*_a4_3;
        const double _s106 = _s105 + _s47;
        const double _s107 = _a2_1*_s102 + _a2_2*_s104 + _a2_3*_s106;
        const double _s108 = _a3_1*_s102 + _a3_2*_s104 + _a3_3*_s106;
        const double _s109 = _a4_1*_s102 + _a4_2*_s104 + _a4_3*_s106;
        const double _s110 = _a1_3*_a4_0;
        const double _s111 = _a3_2 + _a4_3;
        const double _s112 = -_s111;
        const double _s113 = _a2_3*_a4_1;
        const double _s114 = _s113 + _s57;
        const double _s115 = _a3_3*_a4_2;
        const double _s116 = -_a3_2*_a4_3 + _s115;
        const double _s117 = -_a2_1*_s112 - _s114 - _s116;
        const double _s118 = _a3_3*_a4_1 + _s62;
        const double _s119 = _a4_1*_a4_3;
        const double _s120 = _s119 + _s65;
        const double _s121 = -_s115 + _s31;
        const double _s122 = -_a2_1*_s121 - _a2_2*_s118 - _a2_3*_s120 - _s112*_s114;
        const double _s123 = -_a2_1 - _s111;
        const double _s124 = -_a1_0*_s122 - _a1_1*_s107 - _a1_2*_s108 - _a1_3*_s109 + _s117*(-_s110 - _s54) + _s123*(-_a1_1*_s102 - _a1_2*_s104 - _a1_3*_s106);
        const double _s125 = _a0_4*_a4_1;
        const double _s126 = _a0_3*_a3_1 + _s125;
        const double _s127 = _a1_1*_a1_2;
        const double _s128 = _a1_3*_a2_1;
        const double _s129 = _s128 + _s88;
        const double _s130 = _s127 + _s129;
        const double _s131 = _a1_1*_a2_2;
        const double _s132 = _a2_1*_a2_3;
        const double _s133 = _s132 + _s58;
        const double _s134 = _s131 + _s133;
        const double _s135 = _a1_1*_a4_2;
        const double _s136 = _a2_1*_a4_3 + _s66;
        const double _s137 = _s135 + _s136;
        const double _s138 = _a0_2*_a1_1;
        const double _s139 = _a0_3*_a2_1 + _s138;
        const double _s140 = _a2_3 + _a4_4;
        const double _s141 = -_s140;
        const double _s142 = _a1_3*_a2_2;
        const double _s143 = _a1_4*_a4_2;
        const double _s144 = _s142 + _s143;
        const double _s145 = _a2_4*_a4_3;
        const double _s146 = -_a2_3*_a4_4 + _s145;
        const double _s147 = -_a1_2*_s141 - _s144 - _s146;
        const double _s148 = _a2_2*_a2_3;
        const double _s149 = _a2_2*_a4_3;
        const double _s150 = _a2_3*_a4_4 - _s145;
        const double _s151 = -_a1_2*_s150 - _a1_3*(_s148 + _s24) - _a1_4*(_s149 + _s32) - _s141*_s144;
        const double _s152 = -_a1_2 - _s140;
        const double _s153 = _s127 + _s89;
        const double _s154 = _a1_1*_a3_2;
        const double _s155 = _s154 + _s78;
        const double _s156 = _s135 + _s81;
        const double _s157 = _a1_3*_a3_2 + _s143;
        const double _s158 = -_a1_2*_s22 - _s157 - _s27;
        const double _s159 = -_a1_2*_s34 - _a1_3*_s30 - _a1_4*_s33 - _s157*_s22;
        const double _s160 = -_a1_2 - _s21;
        const double _s161 = _a1_4*_a3_1;
        const double _s162 = _s128 + _s161;
        const double _s163 = _s127 + _s162;
        const double _s164 = _a2_4*_a3_1;
        const double _s165 = _s132 + _s164;
        const double _s166 = _s131 + _s165;
        const double _s167 = _a3_1*_a3_4;
        const double _s168 = _a2_1*_a3_3 + _s167;
        const double _s169 = _s154 + _s168;
        const double _s170 = _a2_3 + _a3_4;
        const double _s171 = -_s170;
        const double _s172 = _a1_4*_a3_2 + _s142;
        const double _s173 = _a2_4*_a3_3;
        const double _s174 = -_a2_3*_a3_4 + _s173;
        const double _s175 = -_a1_2*_s171 - _s172 - _s174;
        const double _s176 = _a2_4*_a3_2;
        const double _s177 = _a2_2*_a3_3;
        const double _s178 = _a2_3*_a3_4 - _s173;
        const double _s179 = -_a1_2*_s178 - _a1_3*(_s148 + _s176) - _a1_4*(_a3_2*_a3_4 + _s177) - _s171*_s172;
        const double _s180 = -_a1_2 - _s170;
        const double _s181 = _a1_0*_a1_2;
        const double _s182 = _s181 + _s20;
        const double _s183 = _a1_0*_a3_2;
        const double _s184 = _s183 + _s8;
        const double _s185 = _a1_0*_a4_2;
        const double _s186 = _s12 + _s185;
        const double _s187 = _a0_2*_a1_0;
        const double _s188 = _a0_3*_a3_0;
        const double _s189 = _a0_4*_a4_0;
        const double _s190 = _s188 + _s189;
        const double _s191 = _a1_4*_a3_0;
        const double _s192 = _a1_3*_a2_0;
        const double _s193 = _s181 + _s192;
        const double _s194 = _s191 + _s193;
        const double _s195 = _a2_4*_a3_0;
        const double _s196 = _a2_0*_a2_3;
        const double _s197 = _a1_0*_a2_2 + _s196;
        const double _s198 = _s195 + _s197;
        const double _s199 = _a3_0*_a3_4;
        const double _s200 = _a2_0*_a3_3 + _s199;
        const double _s201 = _s183 + _s200;
        const double _s202 = _a0_4*_a3_0;
        const double _s203 = _a0_3*_a2_0;
        const double _s204 = _s187 + _s203;
        const double _s205 = _a0_2*_a2_0;
        const double _s206 = _s19 + _s193;
        const double _s207 = _s197 + _s2;
        const double _s208 = _a2_0*_a4_3 + _s11;
        const double _s209 = _s185 + _s208;
        const double _s210 = _a0_1*_a2_0;
        const double _s211 = _a1_0*_a1_1;
        const double _s212 = _s192 + _s211;
        const double _s213 = _s19 + _s212;
        const double _s214 = _a1_0*_a2_1;
        const double _s215 = _s196 + _s214;
        const double _s216 = _s2 + _s215;
        const double _s217 = _a1_0*_a4_1;
        const double _s218 = _s208 + _s217;
        const double _s219 = _a0_1*_a1_0;
        const double _s220 = _s203 + _s219;
        const double _s221 = _s20 + _s211;
        const double _s222 = _a1_0*_a3_1;
        const double _s223 = _s222 + _s8;
        const double _s224 = _s12 + _s217;
        const double _s225 = _s191 + _s212;
        const double _s226 = _s195 + _s215;
        const double _s227 = _s200 + _s222;
        const double _s228 = _s19 + _s211;
        const double _s229 = _s228 + _s53;
        const double _s230 = _s222 + _s42;
        const double _s231 = _s230 + _s7;
        const double _s232 = _s11 + _s217;
        const double _s233 = _s232 + _s46;
        const double _s234 = _a0_2*_a3_0;
        const double _s235 = _s189 + _s234;
        const double _s236 = _a1_2*_a3_1;
        const double _s237 = _s236 + _s88;
        const double _s238 = _s17 + _s211;
        const double _s239 = _s191 + _s238;
        const double _s240 = _s0 + _s214;
        const double _s241 = _s195 + _s240;
        const double _s242 = _s222 + _s5;
        const double _s243 = _s199 + _s242;
        const double _s244 = _s205 + _s219;
        const double _s245 = _a2_2 + _a3_4;
        const double _s246 = -_s245;
        const double _s247 = _s161 + _s86;
        const double _s248 = _s17 + _s228;
        const double _s249 = _s2 + _s240;
        const double _s250 = _s10 + _s232;
        const double _s251 = _a2_2 + _a4_4;
        const double _s252 = -_s251;
        const double _s253 = _s86 + _s88;
        const double _s254 = _a0_3*_a4_0;
        const double _s255 = _s234 + _s254;
        const double _s256 = _s110 + _s238;
        const double _s257 = _s101 + _s240;
        const double _s258 = _s105 + _s217;
        const double _s259 = _s10 + _s258;
        const double _s260 = _a2_2 + _a4_3;
        const double _s261 = -_s260;
        const double _s262 = _a2_3*_a4_2;
        const double _s263 = _a1_3*_a4_1;
        const double _s264 = _s263 + _s86;
        const double _s265 = _s110 + _s211 + _s53;
        const double _s266 = _s103 + _s230;
        const double _s267 = _s258 + _s46;
        const double _s268 = _s236 + _s263;
        const double _s269 = _s18 + _s238;
        const double _s270 = _s1 + _s240;
        const double _s271 = _s242 + _s6;
        const double _s272 = _a2_2 + _a3_3;
        const double _s273 = -_s272;
        const double _s274 = _s86 + _s87;
        const double _det = _a0_0*_s90 + _a0_1*_s37 + _a0_2*_s100 + _a0_3*_s71 + _a0_4*_s124;
        const double _inv = 1.0/_det;
        _blk_a[0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)));
        _blk_a[1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)));
        _blk_a[2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)));
        _blk_a[3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)));
        _blk_a[4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_a0_4; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_a1_4; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_a2_4; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_a3_4; (void)_b3_0;
        (void)_a4_0; (void)_a4_1; (void)_a4_2; (void)_a4_3; (void)_a4_4; (void)_b4_0;
    }
    double _blk_b[5];
    _blk_b[0] = _blk_Mbar[0]*_blk_Jdv[0] + _blk_Mbar[1]*_blk_Jdv[1] + _blk_Mbar[2]*_blk_Jdv[2] + _blk_Mbar[3]*_blk_Jdv[3] + _blk_Mbar[4]*_blk_Jdv[4];
    _blk_b[1] = _blk_Mbar[5]*_blk_Jdv[0] + _blk_Mbar[6]*_blk_Jdv[1] + _blk_Mbar[7]*_blk_Jdv[2] + _blk_Mbar[8]*_blk_Jdv[3] + _blk_Mbar[9]*_blk_Jdv[4];
    _blk_b[2] = _blk_Mbar[10]*_blk_Jdv[0] + _blk_Mbar[11]*_blk_Jdv[1] + _blk_Mbar[12]*_blk_Jdv[2] + _blk_Mbar[13]*_blk_Jdv[3] + _blk_Mbar[14]*_blk_Jdv[4];
    _blk_b[3] = _blk_Mbar[15]*_blk_Jdv[0] + _blk_Mbar[16]*_blk_Jdv[1] + _blk_Mbar[17]*_blk_Jdv[2] + _blk_Mbar[18]*_blk_Jdv[3] + _blk_Mbar[19]*_blk_Jdv[4];
    _blk_b[4] = _blk_Mbar[20]*_blk_Jdv[0] + _blk_Mbar[21]*_blk_Jdv[1] + _blk_Mbar[22]*_blk_Jdv[2] + _blk_Mbar[23]*_blk_Jdv[3] + _blk_Mbar[24]*_blk_Jdv[4];
    double _blk_out[5];
    _blk_out[0] = _blk_a[0] - _blk_b[0];
    _blk_out[1] = _blk_a[1] - _blk_b[1];
    _blk_out[2] = _blk_a[2] - _blk_b[2];
    _blk_out[3] = _blk_a[3] - _blk_b[3];
    _blk_out[4] = _blk_a[4] - _blk_b[4];
    /* Total ops: 536 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_operational_bias(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_operational_bias(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void spatial_mm_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_operational_bias(q, eta, p, out);
}

void spatial_mm_task_operational_bias_packed(const double *restrict in, double *restrict out)
{
    one_task_operational_bias(in + 0, in + 6, in + 11, out);
}

void spatial_mm_task_operational_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[6 * NHGEN_LANES];
    double b_eta[5 * NHGEN_LANES];
    double b_p[33 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 6; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 33; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_operational_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_operational_bias_args_[] = {
    {"q", 6, "x_F,y_F,phi,th1,th2,th3", "generalized coordinates"},
    {"eta", 5, "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot", "independent speeds, q' = S(q) eta"},
    {"p", 33, "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g", "model parameters"},
};

static const nhgen_kernel_meta task_operational_bias_meta_ = {
    "task_operational_bias", "Vbar = J^-T V' - Mbar J' eta (task, eq. 24)", 3, task_operational_bias_args_,
    1, {5, 1}, 5, 536,
};

const nhgen_kernel_meta *spatial_mm_task_operational_bias_meta(void)
{
    return &task_operational_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[SPATIAL_MM_N_KERNELS] = {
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
    &platform_output_meta_,
    &platform_decoupling_meta_,
    &platform_drift_meta_,
    &platform_det_decoupling_meta_,
    &platform_det_factors_meta_,
    &platform_det_factors_D_q_meta_,
    &arm_output_meta_,
    &arm_decoupling_meta_,
    &arm_drift_meta_,
    &arm_det_decoupling_meta_,
    &arm_det_factors_meta_,
    &arm_det_factors_D_q_meta_,
    &task_output_meta_,
    &task_decoupling_meta_,
    &task_drift_meta_,
    &task_det_decoupling_meta_,
    &task_det_factors_meta_,
    &task_det_factors_D_q_meta_,
    &task_linearizing_torque_meta_,
    &task_operational_mass_meta_,
    &task_operational_bias_meta_,
};

const nhgen_kernel_meta *spatial_mm_kernel_meta(size_t i)
{
    return i < SPATIAL_MM_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[SPATIAL_MM_NP] = {
    50.0, /* m0 [kg] */
    0.54, /* I0_xx [kg m^2] */
    1.208, /* I0_yy [kg m^2] */
    1.417, /* I0_zz [kg m^2] */
    0.2, /* h0 [m] */
    3.0, /* mt [kg] */
    0.0083, /* It_xx [kg m^2] */
    0.0083, /* It_yy [kg m^2] */
    0.0054, /* It_zz [kg m^2] */
    0.4, /* ht [m] */
    0.5, /* h [m] */
    4.0, /* m1 [kg] */
    0.004, /* I1_xx [kg m^2] */
    0.0533, /* I1_yy [kg m^2] */
    0.0533, /* I1_zz [kg m^2] */
    0.0004, /* I1_xy [kg m^2] */
    0.002, /* I1_xz [kg m^2] */
    -0.0003, /* I1_yz [kg m^2] */
    0.4, /* l1 [m] */
    0.2, /* lc1 [m] */
    3.0, /* m2 [kg] */
    0.003, /* I2_xx [kg m^2] */
    0.0306, /* I2_yy [kg m^2] */
    0.0306, /* I2_zz [kg m^2] */
    -0.0002, /* I2_xy [kg m^2] */
    0.001, /* I2_xz [kg m^2] */
    0.0002, /* I2_yz [kg m^2] */
    0.35, /* l2 [m] */
    0.15, /* lc2 [m] */
    0.3, /* l [m] */
    0.3, /* b [m] */
    0.1, /* r [m] */
    9.81, /* g [m/s^2] */
};

static const nhgen_model_meta model_meta_ = {
    "spatial_mm", SPATIAL_MM_NQ, SPATIAL_MM_NETA, SPATIAL_MM_NTAU, SPATIAL_MM_NP, SPATIAL_MM_N_KERNELS,
    "x_F,y_F,phi,th1,th2,th3",
    "theta_l_dot,theta_r_dot,th1_dot,th2_dot,th3_dot",
    "tau_l,tau_r,tau_1,tau_2,tau_3",
    "m0,I0_xx,I0_yy,I0_zz,h0,mt,It_xx,It_yy,It_zz,ht,h,m1,I1_xx,I1_yy,I1_zz,I1_xy,I1_xz,I1_yz,l1,lc1,m2,I2_xx,I2_yy,I2_zz,I2_xy,I2_xz,I2_yz,l2,lc2,l,b,r,g",
    defaults_,
};

const nhgen_model_meta *spatial_mm_model_meta(void)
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
    enum { NX = SPATIAL_MM_NX * 1, Q = SPATIAL_MM_NQ * 1 };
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
    enum { NX = SPATIAL_MM_NX * NHGEN_LANES, Q = SPATIAL_MM_NQ * NHGEN_LANES };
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

size_t spatial_mm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[SPATIAL_MM_NX];
    for (ptrdiff_t j = 0; j < SPATIAL_MM_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < SPATIAL_MM_NETA; ++j)
        x[SPATIAL_MM_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, SPATIAL_MM_NX))
            return k;
        for (ptrdiff_t j = 0; j < SPATIAL_MM_NX; ++j)
            out[(ptrdiff_t)k * SPATIAL_MM_NX + j] = x[j];
    }
    return nsteps;
}

void spatial_mm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[SPATIAL_MM_NX * NHGEN_LANES], b_tau[SPATIAL_MM_NTAU * NHGEN_LANES];
    double b_p[SPATIAL_MM_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < SPATIAL_MM_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < SPATIAL_MM_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < SPATIAL_MM_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < SPATIAL_MM_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * SPATIAL_MM_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < SPATIAL_MM_NX; ++j)
                x_final[(i0 + l) * SPATIAL_MM_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}
