// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/spatial_mm.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:8fe52eabfdb8ff4d69fb0d052e17bb1eaa84ebd9a37360c7744228a9bb555176
// content:  sha256:13aa7f215eaf39ade5607c37570985ea21a6a6c6b61f0aaac05c73ec77291ee2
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
    /* Intermediate terms (43) */
    const double _tmp0 = m0 + m1 + m2 + mt;
    const double _tmp1 = th2 + th3;
    const double _tmp2 = phi + th1;
    const double _tmp3 = _tmp1 + _tmp2;
    const double _tmp4 = (1.0/2.0)*lc2*m2;
    const double _tmp5 = _tmp4*nhgen_sin(_tmp3);
    const double _tmp6 = _tmp2 + th2;
    const double _tmp7 = l1*m2;
    const double _tmp8 = _tmp7 + lc1*m1;
    const double _tmp9 = (1.0/2.0)*_tmp8;
    const double _tmp10 = _tmp9*nhgen_sin(_tmp6);
    const double _tmp11 = _tmp2 - th2;
    const double _tmp12 = _tmp11 - th3;
    const double _tmp13 = _tmp4*nhgen_sin(_tmp12);
    const double _tmp14 = _tmp9*nhgen_sin(_tmp11);
    const double _tmp15 = _tmp10 + _tmp13 + _tmp14 + _tmp5;
    const double _tmp16 = -_tmp15 + l*m0*nhgen_sin(phi);
    const double _tmp17 = -_tmp15;
    const double _tmp18 = _tmp13 - _tmp5;
    const double _tmp19 = -_tmp10 + _tmp14 + _tmp18;
    const double _tmp20 = nhgen_cos(_tmp3);
    const double _tmp21 = nhgen_cos(_tmp6);
    const double _tmp22 = _tmp4*nhgen_cos(_tmp12);
    const double _tmp23 = _tmp9*nhgen_cos(_tmp11);
    const double _tmp24 = _tmp20*_tmp4 + _tmp21*_tmp9 + _tmp22 + _tmp23;
    const double _tmp25 = _tmp24 - l*m0*nhgen_cos(phi);
    const double _tmp26 = -1.0/2.0*_tmp20*lc2*m2 + _tmp22;
    const double _tmp27 = (1.0/2.0)*_tmp21*_tmp8 - _tmp23 - _tmp26;
    const double _tmp28 = -_tmp26;
    const double _tmp29 = 2*th2;
    const double _tmp30 = (l1*l1)*m2;
    const double _tmp31 = (lc1*lc1)*m1;
    const double _tmp32 = (lc2*lc2)*m2;
    const double _tmp33 = _tmp7*lc2;
    const double _tmp34 = _tmp33*nhgen_cos(th3);
    const double _tmp35 = _tmp29 + 2*th3;
    const double _tmp36 = _tmp30 + _tmp31;
    const double _tmp37 = (1.0/2.0)*I1_xx + I1_xz*nhgen_sin(_tmp29) + (1.0/2.0)*I1_zz + (1.0/2.0)*I2_xx + I2_xz*nhgen_sin(_tmp35) + (1.0/2.0)*I2_zz + It_zz + (1.0/2.0)*_tmp30 + (1.0/2.0)*_tmp31 + (1.0/2.0)*_tmp32 + _tmp33*nhgen_cos(_tmp29 + th3) + _tmp34 + (1.0/2.0)*(-I1_xx + I1_zz + _tmp36)*nhgen_cos(_tmp29) + (1.0/2.0)*(-I2_xx + I2_zz + _tmp32)*nhgen_cos(_tmp35);
    const double _tmp38 = I2_xy*nhgen_sin(_tmp1) + I2_yz*nhgen_cos(_tmp1);
    const double _tmp39 = -I1_xy*nhgen_sin(th2) - I1_yz*nhgen_cos(th2) - _tmp38;
    const double _tmp40 = -_tmp38;
    const double _tmp41 = I2_yy + _tmp32;
    const double _tmp42 = _tmp34 + _tmp41;
    /* Outputs */
    double _blk_out[36] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp16;
    _blk_out[3] = _tmp17;
    _blk_out[4] = _tmp19;
    _blk_out[5] = _tmp18;
    _blk_out[7] = _tmp0;
    _blk_out[8] = _tmp25;
    _blk_out[9] = _tmp24;
    _blk_out[10] = _tmp27;
    _blk_out[11] = _tmp28;
    _blk_out[12] = _tmp16;
    _blk_out[13] = _tmp25;
    _blk_out[14] = I0_zz + _tmp37 + (l*l)*m0;
    _blk_out[15] = _tmp37;
    _blk_out[16] = _tmp39;
    _blk_out[17] = _tmp40;
    _blk_out[18] = _tmp17;
    _blk_out[19] = _tmp24;
    _blk_out[20] = _tmp37;
    _blk_out[21] = _tmp37;
    _blk_out[22] = _tmp39;
    _blk_out[23] = _tmp40;
    _blk_out[24] = _tmp19;
    _blk_out[25] = _tmp27;
    _blk_out[26] = _tmp39;
    _blk_out[27] = _tmp39;
    _blk_out[28] = I1_yy + 2*_tmp34 + _tmp36 + _tmp41;
    _blk_out[29] = _tmp42;
    _blk_out[30] = _tmp18;
    _blk_out[31] = _tmp28;
    _blk_out[32] = _tmp40;
    _blk_out[33] = _tmp40;
    _blk_out[34] = _tmp42;
    _blk_out[35] = _tmp41;
    /* Total ops: 131 */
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
    2, {6, 6}, 36, 131,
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
    /* Intermediate terms (52) */
    const double _tmp0 = th2_dot*th3_dot;
    const double _tmp1 = th2 + th3;
    const double _tmp2 = phi + th1;
    const double _tmp3 = _tmp1 + _tmp2;
    const double _tmp4 = nhgen_cos(_tmp3);
    const double _tmp5 = _tmp2 - th2;
    const double _tmp6 = _tmp5 - th3;
    const double _tmp7 = nhgen_cos(_tmp6);
    const double _tmp8 = lc2*m2;
    const double _tmp9 = _tmp8*(_tmp4 + _tmp7);
    const double _tmp10 = (th3_dot*th3_dot);
    const double _tmp11 = (1.0/2.0)*_tmp10;
    const double _tmp12 = _tmp8*th3_dot;
    const double _tmp13 = _tmp12*(-_tmp4 + _tmp7);
    const double _tmp14 = _tmp2 + th2;
    const double _tmp15 = l1*m2;
    const double _tmp16 = _tmp15 + lc1*m1;
    const double _tmp17 = _tmp16*nhgen_cos(_tmp14);
    const double _tmp18 = _tmp4*_tmp8;
    const double _tmp19 = _tmp16*nhgen_cos(_tmp5) + _tmp7*_tmp8;
    const double _tmp20 = _tmp17 + _tmp18 + _tmp19;
    const double _tmp21 = phi_dot*th1_dot;
    const double _tmp22 = (th1_dot*th1_dot);
    const double _tmp23 = (1.0/2.0)*_tmp20;
    const double _tmp24 = (th2_dot*th2_dot);
    const double _tmp25 = th2_dot*(-_tmp17 - _tmp18 + _tmp19);
    const double _tmp26 = (1.0/2.0)*(phi_dot*phi_dot);
    const double _tmp27 = nhgen_sin(_tmp3);
    const double _tmp28 = nhgen_sin(_tmp6);
    const double _tmp29 = _tmp8*(_tmp27 + _tmp28);
    const double _tmp30 = _tmp12*(-_tmp27 + _tmp28);
    const double _tmp31 = _tmp16*nhgen_sin(_tmp14);
    const double _tmp32 = _tmp27*_tmp8;
    const double _tmp33 = _tmp16*nhgen_sin(_tmp5) + _tmp28*_tmp8;
    const double _tmp34 = _tmp31 + _tmp32 + _tmp33;
    const double _tmp35 = (1.0/2.0)*_tmp34;
    const double _tmp36 = th2_dot*(-_tmp31 - _tmp32 + _tmp33);
    const double _tmp37 = I2_xy*nhgen_cos(_tmp1) - I2_yz*nhgen_sin(_tmp1);
    const double _tmp38 = -_tmp37;
    const double _tmp39 = 2*_tmp0;
    const double _tmp40 = _tmp15*lc2;
    const double _tmp41 = _tmp40*nhgen_sin(th3);
    const double _tmp42 = 2*th2;
    const double _tmp43 = _tmp40*nhgen_sin(_tmp42 + th3);
    const double _tmp44 = _tmp42 + 2*th3;
    const double _tmp45 = -2*I2_xz*nhgen_cos(_tmp44) + (-I2_xx + I2_zz + (lc2*lc2)*m2)*nhgen_sin(_tmp44);
    const double _tmp46 = _tmp41 + _tmp43 + _tmp45;
    const double _tmp47 = -_tmp46*th3_dot;
    const double _tmp48 = -2*I1_xz*nhgen_cos(_tmp42) + 2*_tmp43 + _tmp45 + (-I1_xx + I1_zz + (l1*l1)*m2 + (lc1*lc1)*m1)*nhgen_sin(_tmp42);
    const double _tmp49 = -_tmp48*th2_dot;
    const double _tmp50 = _tmp10*_tmp38 + _tmp24*(-I1_xy*nhgen_cos(th2) + I1_yz*nhgen_sin(th2) - _tmp37) + _tmp38*_tmp39 + _tmp47*phi_dot + _tmp47*th1_dot + _tmp49*phi_dot + _tmp49*th1_dot;
    const double _tmp51 = (1.0/2.0)*_tmp22;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = -_tmp0*_tmp9 - _tmp11*_tmp9 + _tmp13*phi_dot + _tmp13*th1_dot - _tmp20*_tmp21 - _tmp22*_tmp23 - _tmp23*_tmp24 + _tmp25*phi_dot + _tmp25*th1_dot + _tmp26*(-_tmp20 + 2*l*m0*nhgen_cos(phi));
    _blk_out[1] = -_tmp0*_tmp29 - _tmp11*_tmp29 - _tmp21*_tmp34 - _tmp22*_tmp35 - _tmp24*_tmp35 + _tmp26*(-_tmp34 + 2*l*m0*nhgen_sin(phi)) + _tmp30*phi_dot + _tmp30*th1_dot + _tmp36*phi_dot + _tmp36*th1_dot;
    _blk_out[2] = _tmp50;
    _blk_out[3] = _tmp50;
    _blk_out[4] = -_tmp10*_tmp41 + _tmp21*_tmp48 + _tmp26*_tmp48 - _tmp39*_tmp41 + _tmp48*_tmp51;
    _blk_out[5] = _tmp21*_tmp46 + _tmp24*_tmp41 + _tmp26*_tmp46 + _tmp46*_tmp51;
    /* Total ops: 189 */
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
    1, {6, 1}, 6, 189,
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
    /* Intermediate terms (101) */
    const double _tmp0 = l1*m2;
    const double _tmp1 = _tmp0 + lc1*m1;
    const double _tmp2 = th1 + th2;
    const double _tmp3 = _tmp1*nhgen_sin(_tmp2);
    const double _tmp4 = (r*r);
    const double _tmp5 = (1.0/b);
    const double _tmp6 = (1.0/2.0)*_tmp4*_tmp5;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = th1 - th2;
    const double _tmp9 = _tmp1*nhgen_sin(_tmp8);
    const double _tmp10 = _tmp6*_tmp9;
    const double _tmp11 = _tmp2 + th3;
    const double _tmp12 = lc2*nhgen_sin(_tmp11);
    const double _tmp13 = _tmp6*m2;
    const double _tmp14 = _tmp12*_tmp13;
    const double _tmp15 = th2 + th3;
    const double _tmp16 = _tmp15 - th1;
    const double _tmp17 = lc2*nhgen_sin(_tmp16);
    const double _tmp18 = _tmp13*_tmp17;
    const double _tmp19 = (1.0/4.0)*m2;
    const double _tmp20 = (1.0/(b*b));
    const double _tmp21 = (1.0/2.0)*I1_xx;
    const double _tmp22 = (1.0/2.0)*I1_zz;
    const double _tmp23 = (1.0/2.0)*I2_xx;
    const double _tmp24 = (1.0/2.0)*I2_zz;
    const double _tmp25 = _tmp20*(l*l);
    const double _tmp26 = (lc1*lc1)*m1;
    const double _tmp27 = (1.0/2.0)*_tmp26;
    const double _tmp28 = (l1*l1)*m2;
    const double _tmp29 = (1.0/2.0)*_tmp28;
    const double _tmp30 = (lc2*lc2)*m2;
    const double _tmp31 = (1.0/2.0)*_tmp30;
    const double _tmp32 = I0_zz*_tmp20 + It_zz*_tmp20 + _tmp20*_tmp21 + _tmp20*_tmp22 + _tmp20*_tmp23 + _tmp20*_tmp24 + _tmp20*_tmp27 + _tmp20*_tmp29 + _tmp20*_tmp31 + _tmp25*m1 + _tmp25*m2 + _tmp25*mt;
    const double _tmp33 = -I2_xx + I2_zz + _tmp30;
    const double _tmp34 = 2*th2;
    const double _tmp35 = _tmp34 + 2*th3;
    const double _tmp36 = nhgen_cos(_tmp35);
    const double _tmp37 = (1.0/2.0)*_tmp33*_tmp36;
    const double _tmp38 = _tmp20*_tmp4;
    const double _tmp39 = _tmp26 + _tmp28;
    const double _tmp40 = -I1_xx + I1_zz + _tmp39;
    const double _tmp41 = nhgen_cos(_tmp34);
    const double _tmp42 = (1.0/2.0)*_tmp40*_tmp41;
    const double _tmp43 = I1_xz*nhgen_sin(_tmp34);
    const double _tmp44 = I2_xz*nhgen_sin(_tmp35);
    const double _tmp45 = nhgen_cos(_tmp2);
    const double _tmp46 = _tmp38*l;
    const double _tmp47 = _tmp1*_tmp46;
    const double _tmp48 = nhgen_cos(_tmp8);
    const double _tmp49 = nhgen_cos(_tmp11);
    const double _tmp50 = lc2*m2;
    const double _tmp51 = _tmp46*_tmp50;
    const double _tmp52 = nhgen_cos(_tmp16);
    const double _tmp53 = _tmp0*lc2;
    const double _tmp54 = _tmp53*nhgen_cos(th3);
    const double _tmp55 = _tmp53*nhgen_cos(_tmp34 + th3);
    const double _tmp56 = _tmp38*_tmp43 + _tmp38*_tmp44 + _tmp38*_tmp54 + _tmp38*_tmp55 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp49*_tmp51 + _tmp51*_tmp52;
    const double _tmp57 = _tmp37*_tmp38 + _tmp38*_tmp42 + _tmp4*(_tmp19 + _tmp32 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt) + _tmp56;
    const double _tmp58 = -_tmp33;
    const double _tmp59 = -_tmp40;
    const double _tmp60 = (1.0/2.0)*_tmp20*_tmp36*_tmp4*_tmp58 + (1.0/2.0)*_tmp20*_tmp4*_tmp41*_tmp59 + _tmp4*(-_tmp32 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt) - _tmp56;
    const double _tmp61 = _tmp19*r;
    const double _tmp62 = _tmp12*_tmp61;
    const double _tmp63 = (1.0/4.0)*r;
    const double _tmp64 = _tmp3*_tmp63;
    const double _tmp65 = _tmp17*_tmp61;
    const double _tmp66 = _tmp5*r;
    const double _tmp67 = (1.0/2.0)*_tmp66*l;
    const double _tmp68 = _tmp50*_tmp67;
    const double _tmp69 = _tmp52*_tmp68;
    const double _tmp70 = -_tmp65 + _tmp69;
    const double _tmp71 = _tmp63*_tmp9;
    const double _tmp72 = _tmp1*_tmp67;
    const double _tmp73 = _tmp48*_tmp72;
    const double _tmp74 = _tmp71 + _tmp73;
    const double _tmp75 = It_zz + _tmp21 + _tmp22 + _tmp23 + _tmp24 + _tmp27 + _tmp29 + _tmp31;
    const double _tmp76 = _tmp45*_tmp72;
    const double _tmp77 = _tmp49*_tmp68;
    const double _tmp78 = _tmp43*_tmp66 + _tmp44*_tmp66 + _tmp54*_tmp66 + _tmp55*_tmp66 + _tmp66*_tmp75 + _tmp76 + _tmp77;
    const double _tmp79 = (1.0/2.0)*_tmp36*_tmp5*_tmp58*r + (1.0/2.0)*_tmp41*_tmp5*_tmp59*r - _tmp62 - _tmp64 - _tmp70 - _tmp74 - _tmp78;
    const double _tmp80 = -_tmp64;
    const double _tmp81 = -_tmp62;
    const double _tmp82 = I2_xy*nhgen_sin(_tmp15);
    const double _tmp83 = I2_yz*nhgen_cos(_tmp15);
    const double _tmp84 = _tmp66*_tmp82 + _tmp66*_tmp83 - _tmp77;
    const double _tmp85 = _tmp70 + _tmp81 + _tmp84;
    const double _tmp86 = I1_xy*nhgen_sin(th2);
    const double _tmp87 = I1_yz*nhgen_cos(th2);
    const double _tmp88 = _tmp66*_tmp86 + _tmp66*_tmp87 - _tmp76;
    const double _tmp89 = _tmp74 + _tmp80 + _tmp85 + _tmp88;
    const double _tmp90 = _tmp65 + _tmp69;
    const double _tmp91 = -_tmp71 + _tmp73;
    const double _tmp92 = _tmp37*_tmp66 + _tmp42*_tmp66 + _tmp78 + _tmp80 + _tmp81 + _tmp90 + _tmp91;
    const double _tmp93 = _tmp62 + _tmp84 + _tmp90;
    const double _tmp94 = -_tmp64 - _tmp88 - _tmp91 - _tmp93;
    const double _tmp95 = -_tmp93;
    const double _tmp96 = _tmp82 + _tmp83;
    const double _tmp97 = -_tmp86 - _tmp87 - _tmp96;
    const double _tmp98 = -_tmp96;
    const double _tmp99 = I2_yy + _tmp30;
    const double _tmp100 = _tmp54 + _tmp99;
    /* Outputs */
    double _blk_out[25] = {0.0};
    _blk_out[0] = _tmp10 + _tmp14 - _tmp18 + _tmp57 + _tmp7;
    _blk_out[1] = _tmp60;
    _blk_out[2] = _tmp79;
    _blk_out[3] = _tmp89;
    _blk_out[4] = _tmp85;
    _blk_out[5] = _tmp60;
    _blk_out[6] = -_tmp10 - _tmp14 + _tmp18 + _tmp57 - _tmp7;
    _blk_out[7] = _tmp92;
    _blk_out[8] = _tmp94;
    _blk_out[9] = _tmp95;
    _blk_out[10] = _tmp79;
    _blk_out[11] = _tmp92;
    _blk_out[12] = _tmp37 + _tmp42 + _tmp43 + _tmp44 + _tmp54 + _tmp55 + _tmp75;
    _blk_out[13] = _tmp97;
    _blk_out[14] = _tmp98;
    _blk_out[15] = _tmp89;
    _blk_out[16] = _tmp94;
    _blk_out[17] = _tmp97;
    _blk_out[18] = I1_yy + _tmp39 + 2*_tmp54 + _tmp99;
    _blk_out[19] = _tmp100;
    _blk_out[20] = _tmp85;
    _blk_out[21] = _tmp95;
    _blk_out[22] = _tmp98;
    _blk_out[23] = _tmp100;
    _blk_out[24] = _tmp99;
    /* Total ops: 263 */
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
    2, {5, 5}, 25, 263,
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
    /* Intermediate terms (106) */
    const double _tmp0 = (1.0/(b*b));
    const double _tmp1 = (r*r);
    const double _tmp2 = 2*l;
    const double _tmp3 = th1 + th2;
    const double _tmp4 = l1*m2;
    const double _tmp5 = lc1*m1;
    const double _tmp6 = _tmp4 + _tmp5;
    const double _tmp7 = _tmp6*nhgen_cos(_tmp3);
    const double _tmp8 = th1 - th2;
    const double _tmp9 = _tmp6*nhgen_cos(_tmp8);
    const double _tmp10 = _tmp3 + th3;
    const double _tmp11 = lc2*m2;
    const double _tmp12 = _tmp11*nhgen_cos(_tmp10);
    const double _tmp13 = th2 + th3;
    const double _tmp14 = _tmp13 - th1;
    const double _tmp15 = _tmp11*nhgen_cos(_tmp14);
    const double _tmp16 = _tmp12 + _tmp15;
    const double _tmp17 = _tmp16 + _tmp7 + _tmp9;
    const double _tmp18 = _tmp17 + _tmp2*(m1 + m2 + mt);
    const double _tmp19 = -2*_tmp0*_tmp1*_tmp18*theta_l_dot*theta_r_dot;
    const double _tmp20 = (theta_r_dot*theta_r_dot);
    const double _tmp21 = _tmp1*_tmp20;
    const double _tmp22 = 2*_tmp0*_tmp18;
    const double _tmp23 = (th3_dot*th3_dot);
    const double _tmp24 = I2_xy*nhgen_cos(_tmp13);
    const double _tmp25 = (1.0/b);
    const double _tmp26 = 4*_tmp25;
    const double _tmp27 = _tmp24*_tmp26;
    const double _tmp28 = nhgen_sin(_tmp13);
    const double _tmp29 = I2_yz*_tmp26*_tmp28;
    const double _tmp30 = nhgen_sin(_tmp10);
    const double _tmp31 = _tmp2*_tmp25;
    const double _tmp32 = _tmp11*_tmp31;
    const double _tmp33 = _tmp30*_tmp32;
    const double _tmp34 = nhgen_sin(_tmp14);
    const double _tmp35 = _tmp32*_tmp34;
    const double _tmp36 = -_tmp33 + _tmp35;
    const double _tmp37 = -_tmp27 + _tmp29 + _tmp36;
    const double _tmp38 = _tmp16 + _tmp37;
    const double _tmp39 = 2*th2_dot;
    const double _tmp40 = _tmp39*th3_dot;
    const double _tmp41 = (th1_dot*th1_dot);
    const double _tmp42 = nhgen_sin(_tmp3);
    const double _tmp43 = _tmp31*_tmp6;
    const double _tmp44 = _tmp42*_tmp43;
    const double _tmp45 = nhgen_sin(_tmp8);
    const double _tmp46 = _tmp43*_tmp45;
    const double _tmp47 = -_tmp46;
    const double _tmp48 = _tmp17 - _tmp44 + _tmp47;
    const double _tmp49 = _tmp36 + _tmp48;
    const double _tmp50 = 2*_tmp25;
    const double _tmp51 = nhgen_sin(th3);
    const double _tmp52 = _tmp4*lc2;
    const double _tmp53 = _tmp51*_tmp52;
    const double _tmp54 = 2*th2;
    const double _tmp55 = _tmp52*nhgen_sin(_tmp54 + th3);
    const double _tmp56 = _tmp54 + 2*th3;
    const double _tmp57 = I2_xz*nhgen_cos(_tmp56);
    const double _tmp58 = (-I2_xx + I2_zz + (lc2*lc2)*m2)*nhgen_sin(_tmp56);
    const double _tmp59 = -_tmp26*_tmp57 + _tmp33 + _tmp35 + _tmp50*_tmp58;
    const double _tmp60 = _tmp50*_tmp53 + _tmp50*_tmp55 + _tmp59;
    const double _tmp61 = -_tmp12 + _tmp15;
    const double _tmp62 = _tmp60 + _tmp61;
    const double _tmp63 = _tmp50*r;
    const double _tmp64 = _tmp63*theta_r_dot;
    const double _tmp65 = (th2_dot*th2_dot);
    const double _tmp66 = nhgen_cos(th2);
    const double _tmp67 = I1_xy*_tmp66;
    const double _tmp68 = _tmp26*_tmp67;
    const double _tmp69 = nhgen_sin(th2);
    const double _tmp70 = I1_yz*_tmp26*_tmp69;
    const double _tmp71 = I1_xz*nhgen_cos(_tmp54);
    const double _tmp72 = (-I1_xx + I1_zz + (l1*l1)*m2 + (lc1*lc1)*m1)*nhgen_sin(_tmp54);
    const double _tmp73 = _tmp26*_tmp55 - _tmp26*_tmp71 + _tmp44 + _tmp47 + _tmp50*_tmp72 + _tmp59;
    const double _tmp74 = _tmp61 - _tmp7 + _tmp73 + _tmp9;
    const double _tmp75 = _tmp25*r;
    const double _tmp76 = _tmp75*theta_l_dot;
    const double _tmp77 = (1.0/4.0)*r;
    const double _tmp78 = (theta_l_dot*theta_l_dot);
    const double _tmp79 = _tmp1*_tmp78;
    const double _tmp80 = _tmp33 - _tmp35;
    const double _tmp81 = _tmp27 - _tmp29 + _tmp80;
    const double _tmp82 = _tmp16 + _tmp81;
    const double _tmp83 = _tmp17 + _tmp44 + _tmp46;
    const double _tmp84 = _tmp80 + _tmp83;
    const double _tmp85 = _tmp12 - _tmp15;
    const double _tmp86 = _tmp60 + _tmp85;
    const double _tmp87 = th1_dot*th3_dot;
    const double _tmp88 = _tmp7 + _tmp73 + _tmp85 - _tmp9;
    const double _tmp89 = th1_dot*th2_dot;
    const double _tmp90 = _tmp75*theta_r_dot;
    const double _tmp91 = -I2_yz*_tmp28 + _tmp24;
    const double _tmp92 = -_tmp91;
    const double _tmp93 = _tmp0*_tmp1*theta_l_dot*theta_r_dot;
    const double _tmp94 = -2*_tmp57 + _tmp58;
    const double _tmp95 = _tmp53 + _tmp55 + _tmp94;
    const double _tmp96 = _tmp95*th3_dot;
    const double _tmp97 = 2*_tmp55 - 2*_tmp71 + _tmp72 + _tmp94;
    const double _tmp98 = _tmp97*th2_dot;
    const double _tmp99 = (1.0/4.0)*_tmp25;
    const double _tmp100 = _tmp79*_tmp99;
    const double _tmp101 = _tmp21*_tmp99;
    const double _tmp102 = _tmp6*l;
    const double _tmp103 = _tmp11*l;
    const double _tmp104 = _tmp103*_tmp30 + _tmp103*_tmp34;
    const double _tmp105 = _tmp95*th1_dot;
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = _tmp77*(-_tmp19 - _tmp21*_tmp22 - _tmp23*_tmp38 + 2*_tmp25*_tmp49*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp62*r*th3_dot*theta_r_dot + 2*_tmp25*_tmp74*r*th2_dot*theta_r_dot - _tmp38*_tmp40 - _tmp39*_tmp74*_tmp76 - _tmp41*_tmp49 - _tmp49*_tmp64*th1_dot - _tmp62*_tmp63*th3_dot*theta_l_dot + 2*_tmp62*th1_dot*th3_dot - _tmp65*(_tmp37 + _tmp48 - _tmp68 + _tmp70) + 2*_tmp74*th1_dot*th2_dot);
    _blk_out[1] = _tmp77*(-_tmp19 - _tmp22*_tmp79 - _tmp23*_tmp82 + 2*_tmp25*_tmp84*r*th1_dot*theta_l_dot + 2*_tmp25*_tmp86*r*th3_dot*theta_l_dot + 2*_tmp25*_tmp88*r*th2_dot*theta_l_dot - _tmp39*_tmp88*_tmp90 - _tmp40*_tmp82 - _tmp41*_tmp84 - _tmp64*_tmp84*th1_dot - _tmp64*_tmp86*th3_dot - _tmp65*(_tmp68 - _tmp70 + _tmp81 + _tmp83) - 2*_tmp86*_tmp87 - 2*_tmp88*_tmp89);
    _blk_out[2] = -_tmp100*_tmp49 + _tmp101*_tmp84 + _tmp2*_tmp93*(-_tmp11*_tmp66*nhgen_cos(th3) - _tmp4*_tmp66 - _tmp5*_tmp66 + _tmp51*_tmp69*lc2*m2)*nhgen_sin(th1) + _tmp23*_tmp92 + _tmp40*_tmp92 + _tmp65*(I1_yz*_tmp69 - _tmp67 - _tmp91) + _tmp76*_tmp96 + _tmp76*_tmp98 - _tmp87*_tmp95 - _tmp89*_tmp97 - _tmp90*_tmp96 - _tmp90*_tmp98;
    _blk_out[3] = (1.0/4.0)*_tmp1*_tmp20*_tmp25*_tmp88 + (1.0/4.0)*_tmp1*_tmp25*_tmp74*_tmp78 - _tmp23*_tmp53 + _tmp25*_tmp97*r*th1_dot*theta_r_dot - _tmp40*_tmp53 + (1.0/2.0)*_tmp41*_tmp97 - _tmp76*_tmp97*th1_dot - _tmp93*(_tmp102*_tmp42 - _tmp102*_tmp45 + _tmp104 + _tmp97);
    _blk_out[4] = _tmp100*_tmp62 + _tmp101*_tmp86 - _tmp105*_tmp76 + _tmp105*_tmp90 + (1.0/2.0)*_tmp41*_tmp95 + _tmp53*_tmp65 - _tmp93*(_tmp104 + _tmp95);
    /* Total ops: 358 */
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
    1, {5, 1}, 5, 358,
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
    /* Intermediate terms (79) */
    const double _tmp0 = (lc2*lc2)*m2;
    const double _tmp1 = I2_yy + _tmp0;
    const double _tmp2 = l1*m2;
    const double _tmp3 = _tmp2*lc2;
    const double _tmp4 = _tmp3*nhgen_cos(th3);
    const double _tmp5 = th2 + th3;
    const double _tmp6 = I2_xy*nhgen_sin(_tmp5);
    const double _tmp7 = I2_yz*nhgen_cos(_tmp5);
    const double _tmp8 = _tmp6 + _tmp7;
    const double _tmp9 = I1_xy*nhgen_sin(th2);
    const double _tmp10 = I1_yz*nhgen_cos(th2);
    const double _tmp11 = 2*_tmp4;
    const double _tmp12 = (lc1*lc1)*m1;
    const double _tmp13 = (l1*l1)*m2;
    const double _tmp14 = _tmp12 + _tmp13;
    const double _tmp15 = _tmp5 - th1;
    const double _tmp16 = lc2*m2;
    const double _tmp17 = _tmp16*nhgen_sin(_tmp15);
    const double _tmp18 = _tmp5 + th1;
    const double _tmp19 = _tmp16*nhgen_sin(_tmp18);
    const double _tmp20 = nhgen_cos(_tmp15);
    const double _tmp21 = (1.0/b);
    const double _tmp22 = 2*_tmp21;
    const double _tmp23 = _tmp16*l;
    const double _tmp24 = _tmp22*_tmp23;
    const double _tmp25 = _tmp20*_tmp24;
    const double _tmp26 = _tmp19 + _tmp25;
    const double _tmp27 = 4*_tmp21;
    const double _tmp28 = nhgen_cos(_tmp18);
    const double _tmp29 = _tmp24*_tmp28;
    const double _tmp30 = _tmp27*_tmp6 + _tmp27*_tmp7 - _tmp29;
    const double _tmp31 = _tmp17 + _tmp26 + _tmp30;
    const double _tmp32 = (1.0/4.0)*r;
    const double _tmp33 = _tmp32*theta_r_dot;
    const double _tmp34 = -_tmp17;
    const double _tmp35 = -_tmp19 + _tmp25;
    const double _tmp36 = _tmp30 + _tmp34 + _tmp35;
    const double _tmp37 = _tmp32*theta_l_dot;
    const double _tmp38 = 2*th2;
    const double _tmp39 = _tmp38 + 2*th3;
    const double _tmp40 = I2_zz + _tmp0;
    const double _tmp41 = (-I2_xx + _tmp40)*nhgen_cos(_tmp39);
    const double _tmp42 = I1_zz + _tmp14;
    const double _tmp43 = (-I1_xx + _tmp42)*nhgen_cos(_tmp38);
    const double _tmp44 = I1_xz*nhgen_sin(_tmp38);
    const double _tmp45 = I2_xz*nhgen_sin(_tmp39);
    const double _tmp46 = _tmp3*nhgen_cos(_tmp38 + th3);
    const double _tmp47 = I1_xx + I2_xx + 2*It_zz + _tmp40 + _tmp42;
    const double _tmp48 = th1 - th2;
    const double _tmp49 = _tmp2 + lc1*m1;
    const double _tmp50 = _tmp49*nhgen_sin(_tmp48);
    const double _tmp51 = -_tmp50;
    const double _tmp52 = th1 + th2;
    const double _tmp53 = _tmp49*nhgen_sin(_tmp52);
    const double _tmp54 = nhgen_cos(_tmp48);
    const double _tmp55 = _tmp49*l;
    const double _tmp56 = _tmp22*_tmp55;
    const double _tmp57 = _tmp54*_tmp56;
    const double _tmp58 = _tmp53 + _tmp57;
    const double _tmp59 = nhgen_cos(_tmp52);
    const double _tmp60 = _tmp56*_tmp59;
    const double _tmp61 = _tmp10*_tmp27 + _tmp27*_tmp9 - _tmp60;
    const double _tmp62 = -_tmp53 + _tmp57;
    const double _tmp63 = _tmp22*_tmp41 + _tmp22*_tmp43 + _tmp22*_tmp47 + _tmp27*_tmp4 + _tmp27*_tmp44 + _tmp27*_tmp45 + _tmp27*_tmp46 + _tmp29 + _tmp60;
    const double _tmp64 = _tmp32*th1_dot;
    const double _tmp65 = (r*r);
    const double _tmp66 = (1.0/(b*b));
    const double _tmp67 = 2*_tmp66;
    const double _tmp68 = 4*_tmp66;
    const double _tmp69 = _tmp68*(l*l);
    const double _tmp70 = _tmp55*_tmp68;
    const double _tmp71 = _tmp23*_tmp68;
    const double _tmp72 = I0_zz*_tmp68 + I1_xx*_tmp67 + I1_zz*_tmp67 + I2_xx*_tmp67 + I2_zz*_tmp67 + It_zz*_tmp68 + _tmp0*_tmp67 + _tmp12*_tmp67 + _tmp13*_tmp67 + _tmp20*_tmp71 + _tmp28*_tmp71 + _tmp4*_tmp68 + _tmp41*_tmp67 + _tmp43*_tmp67 + _tmp44*_tmp68 + _tmp45*_tmp68 + _tmp46*_tmp68 + _tmp54*_tmp70 + _tmp59*_tmp70 + _tmp69*m1 + _tmp69*m2 + _tmp69*mt;
    const double _tmp73 = _tmp22*_tmp53;
    const double _tmp74 = _tmp22*_tmp50;
    const double _tmp75 = _tmp17*_tmp22;
    const double _tmp76 = _tmp19*_tmp22;
    const double _tmp77 = _tmp72 + m0 + m1 + m2 + mt;
    const double _tmp78 = (1.0/8.0)*_tmp65;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/2.0)*_tmp1*(th3_dot*th3_dot) - _tmp31*_tmp33*th3_dot - _tmp33*th2_dot*(_tmp31 + _tmp51 + _tmp58 + _tmp61) + _tmp36*_tmp37*th3_dot + _tmp37*th2_dot*(_tmp36 + _tmp50 + _tmp61 + _tmp62) - _tmp64*theta_l_dot*(_tmp26 + _tmp34 + _tmp50 + _tmp58 + _tmp63) + _tmp64*theta_r_dot*(_tmp17 + _tmp35 + _tmp51 + _tmp62 + _tmp63) - 1.0/4.0*_tmp65*theta_l_dot*theta_r_dot*(_tmp72 - m0 - m1 - m2 - mt) + _tmp78*(theta_l_dot*theta_l_dot)*(_tmp73 + _tmp74 - _tmp75 + _tmp76 + _tmp77) + _tmp78*(theta_r_dot*theta_r_dot)*(-_tmp73 - _tmp74 + _tmp75 - _tmp76 + _tmp77) - _tmp8*th1_dot*th3_dot + (1.0/4.0)*(th1_dot*th1_dot)*(_tmp11 + _tmp41 + _tmp43 + 2*_tmp44 + 2*_tmp45 + 2*_tmp46 + _tmp47) - th1_dot*th2_dot*(_tmp10 + _tmp8 + _tmp9) + (1.0/2.0)*(th2_dot*th2_dot)*(I1_yy + _tmp1 + _tmp11 + _tmp14) + th2_dot*th3_dot*(_tmp1 + _tmp4);
    /* Total ops: 266 */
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
    0, {1, 1}, 1, 266,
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
    /* Intermediate terms (196) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp5 = _tmp4*r;
    const double _tmp6 = _tmp5*l;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = _tmp1*_tmp3;
    const double _tmp9 = _tmp0*_tmp6;
    const double _tmp10 = _tmp5*theta_l_dot;
    const double _tmp11 = th1 + th2;
    const double _tmp12 = nhgen_sin(_tmp11);
    const double _tmp13 = l1*m2;
    const double _tmp14 = lc1*m1;
    const double _tmp15 = _tmp13 + _tmp14;
    const double _tmp16 = _tmp15*_tmp4;
    const double _tmp17 = _tmp12*_tmp16;
    const double _tmp18 = (r*r);
    const double _tmp19 = (1.0/2.0)*_tmp18;
    const double _tmp20 = _tmp17*_tmp19;
    const double _tmp21 = th1 - th2;
    const double _tmp22 = nhgen_sin(_tmp21);
    const double _tmp23 = _tmp16*_tmp22;
    const double _tmp24 = _tmp19*_tmp23;
    const double _tmp25 = _tmp11 + th3;
    const double _tmp26 = nhgen_sin(_tmp25);
    const double _tmp27 = lc2*m2;
    const double _tmp28 = _tmp27*_tmp4;
    const double _tmp29 = _tmp19*_tmp28;
    const double _tmp30 = _tmp26*_tmp29;
    const double _tmp31 = th2 + th3;
    const double _tmp32 = _tmp31 - th1;
    const double _tmp33 = nhgen_sin(_tmp32);
    const double _tmp34 = _tmp29*_tmp33;
    const double _tmp35 = (1.0/4.0)*m2;
    const double _tmp36 = (1.0/(b*b));
    const double _tmp37 = (1.0/2.0)*I1_xx;
    const double _tmp38 = (1.0/2.0)*I1_zz;
    const double _tmp39 = (1.0/2.0)*I2_xx;
    const double _tmp40 = (1.0/2.0)*I2_zz;
    const double _tmp41 = _tmp36*(l*l);
    const double _tmp42 = (lc1*lc1)*m1;
    const double _tmp43 = (1.0/2.0)*_tmp42;
    const double _tmp44 = (l1*l1)*m2;
    const double _tmp45 = (1.0/2.0)*_tmp44;
    const double _tmp46 = (lc2*lc2)*m2;
    const double _tmp47 = (1.0/2.0)*_tmp46;
    const double _tmp48 = I0_zz*_tmp36 + It_zz*_tmp36 + _tmp36*_tmp37 + _tmp36*_tmp38 + _tmp36*_tmp39 + _tmp36*_tmp40 + _tmp36*_tmp43 + _tmp36*_tmp45 + _tmp36*_tmp47 + _tmp41*m1 + _tmp41*m2 + _tmp41*mt;
    const double _tmp49 = -I2_xx + I2_zz + _tmp46;
    const double _tmp50 = 2*th2;
    const double _tmp51 = _tmp50 + 2*th3;
    const double _tmp52 = nhgen_cos(_tmp51);
    const double _tmp53 = (1.0/2.0)*_tmp49*_tmp52;
    const double _tmp54 = _tmp18*_tmp36;
    const double _tmp55 = _tmp42 + _tmp44;
    const double _tmp56 = -I1_xx + I1_zz + _tmp55;
    const double _tmp57 = nhgen_cos(_tmp50);
    const double _tmp58 = (1.0/2.0)*_tmp56*_tmp57;
    const double _tmp59 = nhgen_sin(_tmp50);
    const double _tmp60 = I1_xz*_tmp59;
    const double _tmp61 = nhgen_sin(_tmp51);
    const double _tmp62 = I2_xz*_tmp61;
    const double _tmp63 = _tmp15*nhgen_cos(_tmp11);
    const double _tmp64 = _tmp54*l;
    const double _tmp65 = _tmp15*nhgen_cos(_tmp21);
    const double _tmp66 = _tmp27*nhgen_cos(_tmp25);
    const double _tmp67 = _tmp27*nhgen_cos(_tmp32);
    const double _tmp68 = nhgen_cos(th3);
    const double _tmp69 = _tmp13*lc2;
    const double _tmp70 = _tmp68*_tmp69;
    const double _tmp71 = _tmp50 + th3;
    const double _tmp72 = _tmp69*nhgen_cos(_tmp71);
    const double _tmp73 = _tmp54*_tmp60 + _tmp54*_tmp62 + _tmp54*_tmp70 + _tmp54*_tmp72 + _tmp63*_tmp64 + _tmp64*_tmp65 + _tmp64*_tmp66 + _tmp64*_tmp67;
    const double _tmp74 = _tmp18*(_tmp35 + _tmp48 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt) + _tmp53*_tmp54 + _tmp54*_tmp58 + _tmp73;
    const double _tmp75 = -_tmp49;
    const double _tmp76 = -_tmp56;
    const double _tmp77 = (1.0/2.0)*_tmp18*_tmp36*_tmp52*_tmp75 + (1.0/2.0)*_tmp18*_tmp36*_tmp57*_tmp76 + _tmp18*(-_tmp48 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt) - _tmp73;
    const double _tmp78 = _tmp35*lc2*r;
    const double _tmp79 = _tmp26*_tmp78;
    const double _tmp80 = (1.0/4.0)*r;
    const double _tmp81 = _tmp15*_tmp80;
    const double _tmp82 = _tmp12*_tmp81;
    const double _tmp83 = _tmp33*_tmp78;
    const double _tmp84 = _tmp1*_tmp4;
    const double _tmp85 = _tmp84*l;
    const double _tmp86 = _tmp67*_tmp85;
    const double _tmp87 = -_tmp83 + _tmp86;
    const double _tmp88 = _tmp22*_tmp81;
    const double _tmp89 = _tmp65*_tmp85;
    const double _tmp90 = _tmp88 + _tmp89;
    const double _tmp91 = It_zz + _tmp37 + _tmp38 + _tmp39 + _tmp40 + _tmp43 + _tmp45 + _tmp47;
    const double _tmp92 = _tmp63*_tmp85;
    const double _tmp93 = _tmp66*_tmp85;
    const double _tmp94 = _tmp5*_tmp60 + _tmp5*_tmp62 + _tmp5*_tmp70 + _tmp5*_tmp72 + _tmp5*_tmp91 + _tmp92 + _tmp93;
    const double _tmp95 = (1.0/2.0)*_tmp4*_tmp52*_tmp75*r + (1.0/2.0)*_tmp4*_tmp57*_tmp76*r - _tmp79 - _tmp82 - _tmp87 - _tmp90 - _tmp94;
    const double _tmp96 = -_tmp82;
    const double _tmp97 = -_tmp79;
    const double _tmp98 = nhgen_sin(_tmp31);
    const double _tmp99 = I2_xy*_tmp98;
    const double _tmp100 = nhgen_cos(_tmp31);
    const double _tmp101 = I2_yz*_tmp100;
    const double _tmp102 = _tmp101*_tmp5 + _tmp5*_tmp99 - _tmp93;
    const double _tmp103 = _tmp102 + _tmp87 + _tmp97;
    const double _tmp104 = nhgen_sin(th2);
    const double _tmp105 = I1_xy*_tmp104;
    const double _tmp106 = nhgen_cos(th2);
    const double _tmp107 = I1_yz*_tmp106;
    const double _tmp108 = _tmp105*_tmp5 + _tmp107*_tmp5 - _tmp92;
    const double _tmp109 = _tmp103 + _tmp108 + _tmp90 + _tmp96;
    const double _tmp110 = _tmp83 + _tmp86;
    const double _tmp111 = -_tmp88 + _tmp89;
    const double _tmp112 = _tmp110 + _tmp111 + _tmp49*_tmp52*_tmp84 + _tmp56*_tmp57*_tmp84 + _tmp94 + _tmp96 + _tmp97;
    const double _tmp113 = _tmp102 + _tmp110 + _tmp79;
    const double _tmp114 = -_tmp108 - _tmp111 - _tmp113 - _tmp82;
    const double _tmp115 = -_tmp113;
    const double _tmp116 = _tmp101 + _tmp99;
    const double _tmp117 = -_tmp105 - _tmp107 - _tmp116;
    const double _tmp118 = -_tmp116;
    const double _tmp119 = I2_yy + _tmp46;
    const double _tmp120 = _tmp119 + _tmp70;
    const double _tmp121 = 2*l;
    const double _tmp122 = _tmp66 + _tmp67;
    const double _tmp123 = _tmp122 + _tmp63 + _tmp65;
    const double _tmp124 = _tmp121*(m1 + m2 + mt) + _tmp123;
    const double _tmp125 = -2*_tmp124*_tmp18*_tmp36*theta_l_dot*theta_r_dot;
    const double _tmp126 = (theta_r_dot*theta_r_dot);
    const double _tmp127 = 2*_tmp124*_tmp54;
    const double _tmp128 = (th3_dot*th3_dot);
    const double _tmp129 = I2_xy*_tmp100;
    const double _tmp130 = 4*_tmp4;
    const double _tmp131 = _tmp129*_tmp130;
    const double _tmp132 = I2_yz*_tmp130*_tmp98;
    const double _tmp133 = _tmp121*_tmp28;
    const double _tmp134 = _tmp133*_tmp26;
    const double _tmp135 = _tmp133*_tmp33;
    const double _tmp136 = -_tmp134 + _tmp135;
    const double _tmp137 = -_tmp131 + _tmp132 + _tmp136;
    const double _tmp138 = _tmp122 + _tmp137;
    const double _tmp139 = 2*th2_dot;
    const double _tmp140 = _tmp139*th3_dot;
    const double _tmp141 = (th1_dot*th1_dot);
    const double _tmp142 = _tmp121*_tmp17;
    const double _tmp143 = _tmp121*_tmp23;
    const double _tmp144 = -_tmp143;
    const double _tmp145 = _tmp123 - _tmp142 + _tmp144;
    const double _tmp146 = _tmp136 + _tmp145;
    const double _tmp147 = 2*_tmp4;
    const double _tmp148 = nhgen_sin(th3);
    const double _tmp149 = _tmp148*_tmp69;
    const double _tmp150 = _tmp69*nhgen_sin(_tmp71);
    const double _tmp151 = I2_xz*_tmp52;
    const double _tmp152 = _tmp49*_tmp61;
    const double _tmp153 = -_tmp130*_tmp151 + _tmp134 + _tmp135 + _tmp147*_tmp152;
    const double _tmp154 = _tmp147*_tmp149 + _tmp147*_tmp150 + _tmp153;
    const double _tmp155 = -_tmp66 + _tmp67;
    const double _tmp156 = _tmp154 + _tmp155;
    const double _tmp157 = _tmp5*theta_r_dot;
    const double _tmp158 = 2*_tmp157;
    const double _tmp159 = (th2_dot*th2_dot);
    const double _tmp160 = I1_xy*_tmp106;
    const double _tmp161 = _tmp130*_tmp160;
    const double _tmp162 = I1_yz*_tmp104*_tmp130;
    const double _tmp163 = I1_xz*_tmp57;
    const double _tmp164 = _tmp56*_tmp59;
    const double _tmp165 = _tmp130*_tmp150 - _tmp130*_tmp163 + _tmp142 + _tmp144 + _tmp147*_tmp164 + _tmp153;
    const double _tmp166 = _tmp155 + _tmp165 - _tmp63 + _tmp65;
    const double _tmp167 = (theta_l_dot*theta_l_dot);
    const double _tmp168 = _tmp134 - _tmp135;
    const double _tmp169 = _tmp131 - _tmp132 + _tmp168;
    const double _tmp170 = _tmp122 + _tmp169;
    const double _tmp171 = _tmp123 + _tmp142 + _tmp143;
    const double _tmp172 = _tmp168 + _tmp171;
    const double _tmp173 = _tmp66 - _tmp67;
    const double _tmp174 = _tmp154 + _tmp173;
    const double _tmp175 = th1_dot*th3_dot;
    const double _tmp176 = _tmp165 + _tmp173 + _tmp63 - _tmp65;
    const double _tmp177 = th1_dot*th2_dot;
    const double _tmp178 = -I2_yz*_tmp98 + _tmp129;
    const double _tmp179 = -_tmp178;
    const double _tmp180 = _tmp54*theta_l_dot*theta_r_dot;
    const double _tmp181 = -2*_tmp151 + _tmp152;
    const double _tmp182 = _tmp149 + _tmp150 + _tmp181;
    const double _tmp183 = _tmp182*th3_dot;
    const double _tmp184 = 2*_tmp150 - 2*_tmp163 + _tmp164 + _tmp181;
    const double _tmp185 = _tmp184*th2_dot;
    const double _tmp186 = (1.0/4.0)*_tmp18*_tmp4;
    const double _tmp187 = _tmp167*_tmp186;
    const double _tmp188 = _tmp126*_tmp186;
    const double _tmp189 = _tmp100*_tmp27*g;
    const double _tmp190 = (1.0/2.0)*_tmp141;
    const double _tmp191 = _tmp184*th1_dot;
    const double _tmp192 = _tmp15*l;
    const double _tmp193 = _tmp27*l;
    const double _tmp194 = _tmp193*_tmp26 + _tmp193*_tmp33;
    const double _tmp195 = _tmp182*th1_dot;
    /* Outputs */
    double _blk_qdot[6] = {0.0};
    _blk_qdot[0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7);
    _blk_qdot[1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9);
    _blk_qdot[2] = -_tmp10 + _tmp4*r*theta_r_dot;
    _blk_qdot[3] = th1_dot;
    _blk_qdot[4] = th2_dot;
    _blk_qdot[5] = th3_dot;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp20 + _tmp24 + _tmp30 - _tmp34 + _tmp74;
    _blk_Mr[1] = _tmp77;
    _blk_Mr[2] = _tmp95;
    _blk_Mr[3] = _tmp109;
    _blk_Mr[4] = _tmp103;
    _blk_Mr[5] = _tmp77;
    _blk_Mr[6] = -_tmp20 - _tmp24 - _tmp30 + _tmp34 + _tmp74;
    _blk_Mr[7] = _tmp112;
    _blk_Mr[8] = _tmp114;
    _blk_Mr[9] = _tmp115;
    _blk_Mr[10] = _tmp95;
    _blk_Mr[11] = _tmp112;
    _blk_Mr[12] = _tmp53 + _tmp58 + _tmp60 + _tmp62 + _tmp70 + _tmp72 + _tmp91;
    _blk_Mr[13] = _tmp117;
    _blk_Mr[14] = _tmp118;
    _blk_Mr[15] = _tmp109;
    _blk_Mr[16] = _tmp114;
    _blk_Mr[17] = _tmp117;
    _blk_Mr[18] = I1_yy + _tmp119 + _tmp55 + 2*_tmp70;
    _blk_Mr[19] = _tmp120;
    _blk_Mr[20] = _tmp103;
    _blk_Mr[21] = _tmp115;
    _blk_Mr[22] = _tmp118;
    _blk_Mr[23] = _tmp120;
    _blk_Mr[24] = _tmp119;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = _tmp80*(-_tmp10*_tmp139*_tmp166 - 2*_tmp10*_tmp156*th3_dot - _tmp125 - _tmp126*_tmp127 - _tmp128*_tmp138 - _tmp138*_tmp140 - _tmp141*_tmp146 - _tmp146*_tmp158*th1_dot + 2*_tmp146*_tmp4*r*th1_dot*theta_l_dot + 2*_tmp156*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp156*th1_dot*th3_dot - _tmp159*(_tmp137 + _tmp145 - _tmp161 + _tmp162) + 2*_tmp166*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp166*th1_dot*th2_dot);
    _blk_Vr[1] = _tmp80*(-_tmp125 - _tmp127*_tmp167 - _tmp128*_tmp170 - _tmp139*_tmp157*_tmp176 - _tmp140*_tmp170 - _tmp141*_tmp172 - _tmp158*_tmp172*th1_dot - _tmp158*_tmp174*th3_dot - _tmp159*(_tmp161 - _tmp162 + _tmp169 + _tmp171) + 2*_tmp172*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp174*_tmp175 + 2*_tmp174*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp176*_tmp177 + 2*_tmp176*_tmp4*r*th2_dot*theta_l_dot);
    _blk_Vr[2] = _tmp10*_tmp183 + _tmp10*_tmp185 + _tmp121*_tmp180*(_tmp104*_tmp148*lc2*m2 - _tmp106*_tmp13 - _tmp106*_tmp14 - _tmp106*_tmp27*_tmp68)*nhgen_sin(th1) + _tmp128*_tmp179 + _tmp140*_tmp179 - _tmp146*_tmp187 - _tmp157*_tmp183 - _tmp157*_tmp185 + _tmp159*(I1_yz*_tmp104 - _tmp160 - _tmp178) + _tmp172*_tmp188 - _tmp175*_tmp182 - _tmp177*_tmp184;
    _blk_Vr[3] = -_tmp10*_tmp191 + _tmp106*_tmp15*g - _tmp128*_tmp149 - _tmp140*_tmp149 + _tmp157*_tmp191 + _tmp166*_tmp187 + _tmp176*_tmp188 - _tmp180*(_tmp12*_tmp192 + _tmp184 - _tmp192*_tmp22 + _tmp194) + _tmp184*_tmp190 + _tmp189;
    _blk_Vr[4] = -_tmp10*_tmp195 + _tmp149*_tmp159 + _tmp156*_tmp187 + _tmp157*_tmp195 + _tmp174*_tmp188 - _tmp180*(_tmp182 + _tmp194) + _tmp182*_tmp190 + _tmp189;
    double _blk_rhs[5];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    _blk_rhs[4] = _tau[4 * _ld] - _blk_Vr[4];
    double _blk_etad[5];
    /* _etad = _Mr^-1 _rhs (adjugate over determinant) */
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
        _blk_etad[0] = _inv*(_b0_0*_s90 + _b1_0*(_a0_1*_s35 + _a0_2*_s83 + _a0_3*_s84 + _a0_4*_s85 - _s28*(-_a0_2*_a2_1 - _s126) - _s36*(-_a0_2*_s75 - _a0_3*_s79 - _a0_4*_s82)) + _b2_0*(-_a0_1*_s159 - _a0_2*(_a1_2*_s153 + _a1_3*_s155 + _a1_4*_s156) - _a0_3*(_a3_2*_s153 + _a3_3*_s155 + _a3_4*_s156) - _a0_4*(_a4_2*_s153 + _a4_3*_s155 + _a4_4*_s156) + _s158*(-_s126 - _s138) + _s160*(-_a0_2*_s153 - _a0_3*_s155 - _a0_4*_s156)) + _b3_0*(_a0_1*_s151 + _a0_2*(_a1_2*_s130 + _a1_3*_s134 + _a1_4*_s137) + _a0_3*(_a2_2*_s130 + _a2_3*_s134 + _a2_4*_s137) + _a0_4*(_a4_2*_s130 + _a4_3*_s134 + _a4_4*_s137) - _s147*(-_s125 - _s139) - _s152*(-_a0_2*_s130 - _a0_3*_s134 - _a0_4*_s137)) + _b4_0*(-_a0_1*_s179 - _a0_2*(_a1_2*_s163 + _a1_3*_s166 + _a1_4*_s169) - _a0_3*(_a2_2*_s163 + _a2_3*_s166 + _a2_4*_s169) - _a0_4*(_a3_2*_s163 + _a3_3*_s166 + _a3_4*_s169) + _s175*(-_a0_4*_a3_1 - _s139) + _s180*(-_a0_2*_s163 - _a0_3*_s166 - _a0_4*_s169)));
        _blk_etad[1] = _inv*(_b0_0*_s37 + _b1_0*(-_a0_0*_s35 - _a0_2*_s14 - _a0_3*_s15 - _a0_4*_s16 + _s28*(-_s190 - _s205) + _s36*(-_a0_2*_s4 - _a0_3*_s9 - _a0_4*_s13)) + _b2_0*(_a0_0*_s159 + _a0_2*(_a1_2*_s182 + _a1_3*_s184 + _a1_4*_s186) + _a0_3*(_a3_2*_s182 + _a3_3*_s184 + _a3_4*_s186) + _a0_4*(_a4_2*_s182 + _a4_3*_s184 + _a4_4*_s186) - _s158*(-_s187 - _s190) - _s160*(-_a0_2*_s182 - _a0_3*_s184 - _a0_4*_s186)) + _b3_0*(-_a0_0*_s151 - _a0_2*(_a1_2*_s206 + _a1_3*_s207 + _a1_4*_s209) - _a0_3*(_a2_2*_s206 + _a2_3*_s207 + _a2_4*_s209) - _a0_4*(_a4_2*_s206 + _a4_3*_s207 + _a4_4*_s209) + _s147*(-_s189 - _s204) + _s152*(-_a0_2*_s206 - _a0_3*_s207 - _a0_4*_s209)) + _b4_0*(_a0_0*_s179 + _a0_2*(_a1_2*_s194 + _a1_3*_s198 + _a1_4*_s201) + _a0_3*(_a2_2*_s194 + _a2_3*_s198 + _a2_4*_s201) + _a0_4*(_a3_2*_s194 + _a3_3*_s198 + _a3_4*_s201) - _s175*(-_s202 - _s204) - _s180*(-_a0_2*_s194 - _a0_3*_s198 - _a0_4*_s201)));
        _blk_etad[2] = _inv*(_b0_0*_s100 + _b1_0*(_a0_0*_s98 + _a0_1*_s94 + _a0_3*_s95 + _a0_4*_s96 - _s97*(-_s190 - _s210) - _s99*(-_a0_1*_s91 - _a0_3*_s92 - _a0_4*_s93)) + _b2_0*(-_a0_0*(-_a1_1*_s34 - _a1_3*_s78 - _a1_4*_s81 - _s22*_s89) - _a0_1*(_a1_1*_s221 + _a1_3*_s223 + _a1_4*_s224) - _a0_3*(_a3_1*_s221 + _a3_3*_s223 + _a3_4*_s224) - _a0_4*(_a4_1*_s221 + _a4_3*_s223 + _a4_4*_s224) + (-_a1_1 - _s21)*(-_a0_1*_s221 - _a0_3*_s223 - _a0_4*_s224) + (-_s190 - _s219)*(-_a1_1*_s22 - _s27 - _s89)) + _b3_0*(_a0_0*(-_a1_1*_s150 - _a1_3*_s133 - _a1_4*_s136 - _s129*_s141) + _a0_1*(_a1_1*_s213 + _a1_3*_s216 + _a1_4*_s218) + _a0_3*(_a2_1*_s213 + _a2_3*_s216 + _a2_4*_s218) + _a0_4*(_a4_1*_s213 + _a4_3*_s216 + _a4_4*_s218) - (-_a1_1 - _s140)*(-_a0_1*_s213 - _a0_3*_s216 - _a0_4*_s218) - (-_s189 - _s220)*(-_a1_1*_s141 - _s129 - _s146)) + _b4_0*(-_a0_0*(-_a1_1*_s178 - _a1_3*_s165 - _a1_4*_s168 - _s162*_s171) - _a0_1*(_a1_1*_s225 + _a1_3*_s226 + _a1_4*_s227) - _a0_3*(_a2_1*_s225 + _a2_3*_s226 + _a2_4*_s227) - _a0_4*(_a3_1*_s225 + _a3_3*_s226 + _a3_4*_s227) + (-_a1_1 - _s170)*(-_a0_1*_s225 - _a0_3*_s226 - _a0_4*_s227) + (-_s202 - _s220)*(-_a1_1*_s171 - _s162 - _s174)));
        _blk_etad[3] = _inv*(_b0_0*_s71 + _b1_0*(-_a0_0*_s69 - _a0_1*_s49 - _a0_2*_s50 - _a0_4*_s51 + _s61*(-_s210 - _s235) + _s70*(-_a0_1*_s40 - _a0_2*_s44 - _a0_4*_s48)) + _b2_0*(_a0_0*(-_a1_1*_s68 - _a1_2*_s64 - _a1_4*_s67 - _s237*_s56) + _a0_1*(_a1_1*_s229 + _a1_2*_s231 + _a1_4*_s233) + _a0_2*(_a3_1*_s229 + _a3_2*_s231 + _a3_4*_s233) + _a0_4*(_a4_1*_s229 + _a4_2*_s231 + _a4_4*_s233) - (-_a1_1 - _s55)*(-_a0_1*_s229 - _a0_2*_s231 - _a0_4*_s233) - (-_s219 - _s235)*(-_a1_1*_s56 - _s237 - _s60)) + _b3_0*(-_a0_0*(-_a1_1*(_a2_2*_a4_4 - _s24) - _a1_2*(_s58 + _s72) - _a1_4*(_s66 + _s80) - _s252*_s253) - _a0_1*(_a1_1*_s248 + _a1_2*_s249 + _a1_4*_s250) - _a0_2*(_a2_1*_s248 + _a2_2*_s249 + _a2_4*_s250) - _a0_4*(_a4_1*_s248 + _a4_2*_s249 + _a4_4*_s250) + (-_a1_1 - _s251)*(-_a0_1*_s248 - _a0_2*_s249 - _a0_4*_s250) + (-_s189 - _s244)*(-_a1_1*_s252 + _a2_2*_a4_4 - _s24 - _s253)) + _b4_0*(_a0_0*(-_a1_1*(_a2_2*_a3_4 - _s176) - _a1_2*(_s164 + _s72) - _a1_4*(_s167 + _s76) - _s246*_s247) + _a0_1*(_a1_1*_s239 + _a1_2*_s241 + _a1_4*_s243) + _a0_2*(_a2_1*_s239 + _a2_2*_s241 + _a2_4*_s243) + _a0_4*(_a3_1*_s239 + _a3_2*_s241 + _a3_4*_s243) - (-_a1_1 - _s245)*(-_a0_1*_s239 - _a0_2*_s241 - _a0_4*_s243) - (-_s202 - _s244)*(-_a1_1*_s246 + _a2_2*_a3_4 - _s176 - _s247)));
        _blk_etad[4] = _inv*(_b0_0*_s124 + _b1_0*(_a0_0*_s122 + _a0_1*_s107 + _a0_2*_s108 + _a0_3*_s109 - _s117*(-_s210 - _s255) - _s123*(-_a0_1*_s102 - _a0_2*_s104 - _a0_3*_s106)) + _b2_0*(-_a0_0*(-_a1_1*_s121 - _a1_2*_s118 - _a1_3*_s120 - _s112*_s268) - _a0_1*(_a1_1*_s265 + _a1_2*_s266 + _a1_3*_s267) - _a0_2*(_a3_1*_s265 + _a3_2*_s266 + _a3_3*_s267) - _a0_3*(_a4_1*_s265 + _a4_2*_s266 + _a4_3*_s267) + (-_a1_1 - _s111)*(-_a0_1*_s265 - _a0_2*_s266 - _a0_3*_s267) + (-_s219 - _s255)*(-_a1_1*_s112 - _s116 - _s268)) + _b3_0*(_a0_0*(-_a1_1*(_s149 - _s262) - _a1_2*(_s113 + _s72) - _a1_3*(_s119 + _s80) - _s261*_s264) + _a0_1*(_a1_1*_s256 + _a1_2*_s257 + _a1_3*_s259) + _a0_2*(_a2_1*_s256 + _a2_2*_s257 + _a2_3*_s259) + _a0_3*(_a4_1*_s256 + _a4_2*_s257 + _a4_3*_s259) - (-_a1_1 - _s260)*(-_a0_1*_s256 - _a0_2*_s257 - _a0_3*_s259) - (-_s244 - _s254)*(-_a1_1*_s261 + _a2_2*_a4_3 - _s262 - _s264)) + _b4_0*(-_a0_0*(-_a1_1*(_s177 - _s23) - _a1_2*(_s72 + _s73) - _a1_3*(_s76 + _s77) - _s273*_s274) - _a0_1*(_a1_1*_s269 + _a1_2*_s270 + _a1_3*_s271) - _a0_2*(_a2_1*_s269 + _a2_2*_s270 + _a2_3*_s271) - _a0_3*(_a3_1*_s269 + _a3_2*_s270 + _a3_3*_s271) + (-_a1_1 - _s272)*(-_a0_1*_s269 - _a0_2*_s270 - _a0_3*_s271) + (-_s188 - _s244)*(-_a1_1*_s273 + _a2_2*_a3_3 - _s23 - _s274)));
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
    /* Total ops: 585 */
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
    1, {11, 1}, 11, 585,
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
    /* Intermediate terms (187) */
    const double _tmp0 = th1 + th2;
    const double _tmp1 = nhgen_sin(_tmp0);
    const double _tmp2 = l1*m2;
    const double _tmp3 = lc1*m1;
    const double _tmp4 = _tmp2 + _tmp3;
    const double _tmp5 = (1.0/b);
    const double _tmp6 = _tmp4*_tmp5;
    const double _tmp7 = _tmp1*_tmp6;
    const double _tmp8 = (r*r);
    const double _tmp9 = (1.0/2.0)*_tmp8;
    const double _tmp10 = _tmp7*_tmp9;
    const double _tmp11 = th1 - th2;
    const double _tmp12 = nhgen_sin(_tmp11);
    const double _tmp13 = _tmp12*_tmp6;
    const double _tmp14 = _tmp13*_tmp9;
    const double _tmp15 = _tmp0 + th3;
    const double _tmp16 = nhgen_sin(_tmp15);
    const double _tmp17 = lc2*m2;
    const double _tmp18 = _tmp17*_tmp5;
    const double _tmp19 = _tmp18*_tmp9;
    const double _tmp20 = _tmp16*_tmp19;
    const double _tmp21 = th2 + th3;
    const double _tmp22 = _tmp21 - th1;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp24 = _tmp19*_tmp23;
    const double _tmp25 = (1.0/4.0)*m2;
    const double _tmp26 = (1.0/(b*b));
    const double _tmp27 = (1.0/2.0)*I1_xx;
    const double _tmp28 = (1.0/2.0)*I1_zz;
    const double _tmp29 = (1.0/2.0)*I2_xx;
    const double _tmp30 = (1.0/2.0)*I2_zz;
    const double _tmp31 = _tmp26*(l*l);
    const double _tmp32 = (lc1*lc1)*m1;
    const double _tmp33 = (1.0/2.0)*_tmp32;
    const double _tmp34 = (l1*l1)*m2;
    const double _tmp35 = (1.0/2.0)*_tmp34;
    const double _tmp36 = (lc2*lc2)*m2;
    const double _tmp37 = (1.0/2.0)*_tmp36;
    const double _tmp38 = I0_zz*_tmp26 + It_zz*_tmp26 + _tmp26*_tmp27 + _tmp26*_tmp28 + _tmp26*_tmp29 + _tmp26*_tmp30 + _tmp26*_tmp33 + _tmp26*_tmp35 + _tmp26*_tmp37 + _tmp31*m1 + _tmp31*m2 + _tmp31*mt;
    const double _tmp39 = -I2_xx + I2_zz + _tmp36;
    const double _tmp40 = 2*th2;
    const double _tmp41 = _tmp40 + 2*th3;
    const double _tmp42 = nhgen_cos(_tmp41);
    const double _tmp43 = (1.0/2.0)*_tmp39*_tmp42;
    const double _tmp44 = _tmp26*_tmp8;
    const double _tmp45 = _tmp32 + _tmp34;
    const double _tmp46 = -I1_xx + I1_zz + _tmp45;
    const double _tmp47 = nhgen_cos(_tmp40);
    const double _tmp48 = (1.0/2.0)*_tmp46*_tmp47;
    const double _tmp49 = nhgen_sin(_tmp40);
    const double _tmp50 = I1_xz*_tmp49;
    const double _tmp51 = nhgen_sin(_tmp41);
    const double _tmp52 = I2_xz*_tmp51;
    const double _tmp53 = _tmp4*nhgen_cos(_tmp0);
    const double _tmp54 = _tmp44*l;
    const double _tmp55 = _tmp4*nhgen_cos(_tmp11);
    const double _tmp56 = _tmp17*nhgen_cos(_tmp15);
    const double _tmp57 = _tmp17*nhgen_cos(_tmp22);
    const double _tmp58 = nhgen_cos(th3);
    const double _tmp59 = _tmp2*lc2;
    const double _tmp60 = _tmp58*_tmp59;
    const double _tmp61 = _tmp40 + th3;
    const double _tmp62 = _tmp59*nhgen_cos(_tmp61);
    const double _tmp63 = _tmp44*_tmp50 + _tmp44*_tmp52 + _tmp44*_tmp60 + _tmp44*_tmp62 + _tmp53*_tmp54 + _tmp54*_tmp55 + _tmp54*_tmp56 + _tmp54*_tmp57;
    const double _tmp64 = _tmp43*_tmp44 + _tmp44*_tmp48 + _tmp63 + _tmp8*(_tmp25 + _tmp38 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt);
    const double _tmp65 = -_tmp39;
    const double _tmp66 = -_tmp46;
    const double _tmp67 = (1.0/2.0)*_tmp26*_tmp42*_tmp65*_tmp8 + (1.0/2.0)*_tmp26*_tmp47*_tmp66*_tmp8 - _tmp63 + _tmp8*(-_tmp38 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt);
    const double _tmp68 = _tmp25*lc2*r;
    const double _tmp69 = _tmp16*_tmp68;
    const double _tmp70 = (1.0/4.0)*r;
    const double _tmp71 = _tmp4*_tmp70;
    const double _tmp72 = _tmp1*_tmp71;
    const double _tmp73 = _tmp23*_tmp68;
    const double _tmp74 = _tmp5*r;
    const double _tmp75 = (1.0/2.0)*_tmp74*l;
    const double _tmp76 = _tmp57*_tmp75;
    const double _tmp77 = -_tmp73 + _tmp76;
    const double _tmp78 = _tmp12*_tmp71;
    const double _tmp79 = _tmp55*_tmp75;
    const double _tmp80 = _tmp78 + _tmp79;
    const double _tmp81 = It_zz + _tmp27 + _tmp28 + _tmp29 + _tmp30 + _tmp33 + _tmp35 + _tmp37;
    const double _tmp82 = _tmp53*_tmp75;
    const double _tmp83 = _tmp56*_tmp75;
    const double _tmp84 = _tmp50*_tmp74 + _tmp52*_tmp74 + _tmp60*_tmp74 + _tmp62*_tmp74 + _tmp74*_tmp81 + _tmp82 + _tmp83;
    const double _tmp85 = (1.0/2.0)*_tmp42*_tmp5*_tmp65*r + (1.0/2.0)*_tmp47*_tmp5*_tmp66*r - _tmp69 - _tmp72 - _tmp77 - _tmp80 - _tmp84;
    const double _tmp86 = -_tmp72;
    const double _tmp87 = -_tmp69;
    const double _tmp88 = nhgen_sin(_tmp21);
    const double _tmp89 = I2_xy*_tmp88;
    const double _tmp90 = nhgen_cos(_tmp21);
    const double _tmp91 = I2_yz*_tmp90;
    const double _tmp92 = _tmp74*_tmp89 + _tmp74*_tmp91 - _tmp83;
    const double _tmp93 = _tmp77 + _tmp87 + _tmp92;
    const double _tmp94 = nhgen_sin(th2);
    const double _tmp95 = I1_xy*_tmp94;
    const double _tmp96 = nhgen_cos(th2);
    const double _tmp97 = I1_yz*_tmp96;
    const double _tmp98 = _tmp74*_tmp95 + _tmp74*_tmp97 - _tmp82;
    const double _tmp99 = _tmp80 + _tmp86 + _tmp93 + _tmp98;
    const double _tmp100 = _tmp73 + _tmp76;
    const double _tmp101 = -_tmp78 + _tmp79;
    const double _tmp102 = _tmp100 + _tmp101 + _tmp43*_tmp74 + _tmp48*_tmp74 + _tmp84 + _tmp86 + _tmp87;
    const double _tmp103 = _tmp100 + _tmp69 + _tmp92;
    const double _tmp104 = -_tmp101 - _tmp103 - _tmp72 - _tmp98;
    const double _tmp105 = -_tmp103;
    const double _tmp106 = _tmp89 + _tmp91;
    const double _tmp107 = -_tmp106 - _tmp95 - _tmp97;
    const double _tmp108 = -_tmp106;
    const double _tmp109 = I2_yy + _tmp36;
    const double _tmp110 = _tmp109 + _tmp60;
    const double _tmp111 = 2*l;
    const double _tmp112 = _tmp56 + _tmp57;
    const double _tmp113 = _tmp112 + _tmp53 + _tmp55;
    const double _tmp114 = _tmp111*(m1 + m2 + mt) + _tmp113;
    const double _tmp115 = -2*_tmp114*_tmp26*_tmp8*theta_l_dot*theta_r_dot;
    const double _tmp116 = (theta_r_dot*theta_r_dot);
    const double _tmp117 = 2*_tmp114*_tmp44;
    const double _tmp118 = (th3_dot*th3_dot);
    const double _tmp119 = I2_xy*_tmp90;
    const double _tmp120 = 4*_tmp5;
    const double _tmp121 = _tmp119*_tmp120;
    const double _tmp122 = I2_yz*_tmp120*_tmp88;
    const double _tmp123 = _tmp111*_tmp18;
    const double _tmp124 = _tmp123*_tmp16;
    const double _tmp125 = _tmp123*_tmp23;
    const double _tmp126 = -_tmp124 + _tmp125;
    const double _tmp127 = -_tmp121 + _tmp122 + _tmp126;
    const double _tmp128 = _tmp112 + _tmp127;
    const double _tmp129 = 2*th2_dot;
    const double _tmp130 = _tmp129*th3_dot;
    const double _tmp131 = (th1_dot*th1_dot);
    const double _tmp132 = _tmp111*_tmp7;
    const double _tmp133 = _tmp111*_tmp13;
    const double _tmp134 = -_tmp133;
    const double _tmp135 = _tmp113 - _tmp132 + _tmp134;
    const double _tmp136 = _tmp126 + _tmp135;
    const double _tmp137 = 2*_tmp5;
    const double _tmp138 = nhgen_sin(th3);
    const double _tmp139 = _tmp138*_tmp59;
    const double _tmp140 = _tmp59*nhgen_sin(_tmp61);
    const double _tmp141 = I2_xz*_tmp42;
    const double _tmp142 = _tmp39*_tmp51;
    const double _tmp143 = -_tmp120*_tmp141 + _tmp124 + _tmp125 + _tmp137*_tmp142;
    const double _tmp144 = _tmp137*_tmp139 + _tmp137*_tmp140 + _tmp143;
    const double _tmp145 = -_tmp56 + _tmp57;
    const double _tmp146 = _tmp144 + _tmp145;
    const double _tmp147 = _tmp74*theta_r_dot;
    const double _tmp148 = 2*_tmp147;
    const double _tmp149 = _tmp74*theta_l_dot;
    const double _tmp150 = (th2_dot*th2_dot);
    const double _tmp151 = I1_xy*_tmp96;
    const double _tmp152 = _tmp120*_tmp151;
    const double _tmp153 = I1_yz*_tmp120*_tmp94;
    const double _tmp154 = I1_xz*_tmp47;
    const double _tmp155 = _tmp46*_tmp49;
    const double _tmp156 = _tmp120*_tmp140 - _tmp120*_tmp154 + _tmp132 + _tmp134 + _tmp137*_tmp155 + _tmp143;
    const double _tmp157 = _tmp145 + _tmp156 - _tmp53 + _tmp55;
    const double _tmp158 = (theta_l_dot*theta_l_dot);
    const double _tmp159 = _tmp124 - _tmp125;
    const double _tmp160 = _tmp121 - _tmp122 + _tmp159;
    const double _tmp161 = _tmp112 + _tmp160;
    const double _tmp162 = _tmp113 + _tmp132 + _tmp133;
    const double _tmp163 = _tmp159 + _tmp162;
    const double _tmp164 = _tmp56 - _tmp57;
    const double _tmp165 = _tmp144 + _tmp164;
    const double _tmp166 = th1_dot*th3_dot;
    const double _tmp167 = _tmp156 + _tmp164 + _tmp53 - _tmp55;
    const double _tmp168 = th1_dot*th2_dot;
    const double _tmp169 = -I2_yz*_tmp88 + _tmp119;
    const double _tmp170 = -_tmp169;
    const double _tmp171 = _tmp44*theta_l_dot*theta_r_dot;
    const double _tmp172 = -2*_tmp141 + _tmp142;
    const double _tmp173 = _tmp139 + _tmp140 + _tmp172;
    const double _tmp174 = _tmp173*th3_dot;
    const double _tmp175 = 2*_tmp140 - 2*_tmp154 + _tmp155 + _tmp172;
    const double _tmp176 = _tmp175*th2_dot;
    const double _tmp177 = (1.0/4.0)*_tmp5*_tmp8;
    const double _tmp178 = _tmp158*_tmp177;
    const double _tmp179 = _tmp116*_tmp177;
    const double _tmp180 = _tmp17*_tmp90*g;
    const double _tmp181 = (1.0/2.0)*_tmp131;
    const double _tmp182 = _tmp175*th1_dot;
    const double _tmp183 = _tmp4*l;
    const double _tmp184 = _tmp17*l;
    const double _tmp185 = _tmp16*_tmp184 + _tmp184*_tmp23;
    const double _tmp186 = _tmp173*th1_dot;
    /* Outputs */
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp10 + _tmp14 + _tmp20 - _tmp24 + _tmp64;
    _blk_Mr[1] = _tmp67;
    _blk_Mr[2] = _tmp85;
    _blk_Mr[3] = _tmp99;
    _blk_Mr[4] = _tmp93;
    _blk_Mr[5] = _tmp67;
    _blk_Mr[6] = -_tmp10 - _tmp14 - _tmp20 + _tmp24 + _tmp64;
    _blk_Mr[7] = _tmp102;
    _blk_Mr[8] = _tmp104;
    _blk_Mr[9] = _tmp105;
    _blk_Mr[10] = _tmp85;
    _blk_Mr[11] = _tmp102;
    _blk_Mr[12] = _tmp43 + _tmp48 + _tmp50 + _tmp52 + _tmp60 + _tmp62 + _tmp81;
    _blk_Mr[13] = _tmp107;
    _blk_Mr[14] = _tmp108;
    _blk_Mr[15] = _tmp99;
    _blk_Mr[16] = _tmp104;
    _blk_Mr[17] = _tmp107;
    _blk_Mr[18] = I1_yy + _tmp109 + _tmp45 + 2*_tmp60;
    _blk_Mr[19] = _tmp110;
    _blk_Mr[20] = _tmp93;
    _blk_Mr[21] = _tmp105;
    _blk_Mr[22] = _tmp108;
    _blk_Mr[23] = _tmp110;
    _blk_Mr[24] = _tmp109;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = _tmp70*(-_tmp115 - _tmp116*_tmp117 - _tmp118*_tmp128 - _tmp128*_tmp130 - _tmp129*_tmp149*_tmp157 - _tmp131*_tmp136 - _tmp136*_tmp148*th1_dot + 2*_tmp136*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp146*_tmp149*th3_dot + 2*_tmp146*_tmp5*r*th3_dot*theta_r_dot + 2*_tmp146*th1_dot*th3_dot - _tmp150*(_tmp127 + _tmp135 - _tmp152 + _tmp153) + 2*_tmp157*_tmp5*r*th2_dot*theta_r_dot + 2*_tmp157*th1_dot*th2_dot);
    _blk_Vr[1] = _tmp70*(-_tmp115 - _tmp117*_tmp158 - _tmp118*_tmp161 - _tmp129*_tmp147*_tmp167 - _tmp130*_tmp161 - _tmp131*_tmp163 - _tmp148*_tmp163*th1_dot - _tmp148*_tmp165*th3_dot - _tmp150*(_tmp152 - _tmp153 + _tmp160 + _tmp162) + 2*_tmp163*_tmp5*r*th1_dot*theta_l_dot - 2*_tmp165*_tmp166 + 2*_tmp165*_tmp5*r*th3_dot*theta_l_dot - 2*_tmp167*_tmp168 + 2*_tmp167*_tmp5*r*th2_dot*theta_l_dot);
    _blk_Vr[2] = _tmp111*_tmp171*(_tmp138*_tmp94*lc2*m2 - _tmp17*_tmp58*_tmp96 - _tmp2*_tmp96 - _tmp3*_tmp96)*nhgen_sin(th1) + _tmp118*_tmp170 + _tmp130*_tmp170 - _tmp136*_tmp178 - _tmp147*_tmp174 - _tmp147*_tmp176 + _tmp149*_tmp174 + _tmp149*_tmp176 + _tmp150*(I1_yz*_tmp94 - _tmp151 - _tmp169) + _tmp163*_tmp179 - _tmp166*_tmp173 - _tmp168*_tmp175;
    _blk_Vr[3] = -_tmp118*_tmp139 - _tmp130*_tmp139 + _tmp147*_tmp182 - _tmp149*_tmp182 + _tmp157*_tmp178 + _tmp167*_tmp179 - _tmp171*(_tmp1*_tmp183 - _tmp12*_tmp183 + _tmp175 + _tmp185) + _tmp175*_tmp181 + _tmp180 + _tmp4*_tmp96*g;
    _blk_Vr[4] = _tmp139*_tmp150 + _tmp146*_tmp178 + _tmp147*_tmp186 - _tmp149*_tmp186 + _tmp165*_tmp179 - _tmp171*(_tmp173 + _tmp185) + _tmp173*_tmp181 + _tmp180;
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
    /* Total ops: 562 */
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
    1, {5, 1}, 5, 562,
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
    _blk_out[0] = g*lc2*m2*nhgen_sin(th2 + th3) + g*(l1*m2 + lc1*m1)*nhgen_sin(th2) + g*(h*m1 + h*m2 + h0*m0 + ht*mt);
    /* Total ops: 21 */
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
    0, {1, 1}, 1, 21,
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
    /* Intermediate terms (5) */
    const double _tmp0 = r*nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*theta_l_dot + (1.0/2.0)*theta_r_dot;
    const double _tmp2 = theta_l_dot - theta_r_dot;
    const double _tmp3 = r*nhgen_sin(phi);
    const double _tmp4 = l/b;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = _tmp0*_tmp1 + _tmp2*_tmp3*_tmp4;
    _blk_out[3] = -_tmp0*_tmp2*_tmp4 + _tmp1*_tmp3;
    /* Total ops: 17 */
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
    1, {4, 1}, 4, 17,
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
    /* Intermediate terms (8) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = (r*r);
    const double _tmp4 = _tmp3*nhgen_sin(phi);
    const double _tmp5 = (1.0/2.0)/b;
    const double _tmp6 = _tmp3*nhgen_cos(phi);
    const double _tmp7 = l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/(b*b);
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = _tmp2*_tmp4*_tmp5 + _tmp6*_tmp7;
    _blk_out[1] = -_tmp2*_tmp5*_tmp6 + _tmp4*_tmp7;
    /* Total ops: 25 */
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
    1, {2, 1}, 2, 25,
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
    /* Intermediate terms (25) */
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
    const double _tmp13 = _tmp11 - _tmp12 + th1_dot;
    const double _tmp14 = _tmp13 + th2_dot;
    const double _tmp15 = _tmp0 + th2;
    const double _tmp16 = (1.0/2.0)*l1;
    const double _tmp17 = _tmp13 - th2_dot;
    const double _tmp18 = _tmp0 - th2;
    const double _tmp19 = th2_dot + th3_dot;
    const double _tmp20 = _tmp13 + _tmp19;
    const double _tmp21 = _tmp0 + _tmp2;
    const double _tmp22 = (1.0/2.0)*l2;
    const double _tmp23 = -_tmp11 + _tmp12 + _tmp19 - th1_dot;
    const double _tmp24 = _tmp18 - th3;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = _tmp4*nhgen_cos(_tmp0) + x_F;
    _blk_out[1] = _tmp4*nhgen_sin(_tmp0) + y_F;
    _blk_out[2] = h + l1*nhgen_sin(th2) + l2*nhgen_sin(_tmp2);
    _blk_out[3] = _tmp10*_tmp7*_tmp8 - _tmp14*_tmp16*nhgen_sin(_tmp15) - _tmp16*_tmp17*nhgen_sin(_tmp18) - _tmp20*_tmp22*nhgen_sin(_tmp21) + _tmp22*_tmp23*nhgen_sin(_tmp24) + _tmp5*_tmp6;
    _blk_out[4] = -_tmp10*_tmp5*_tmp8 + _tmp14*_tmp16*nhgen_cos(_tmp15) + _tmp16*_tmp17*nhgen_cos(_tmp18) + _tmp20*_tmp22*nhgen_cos(_tmp21) - _tmp22*_tmp23*nhgen_cos(_tmp24) + _tmp6*_tmp7;
    _blk_out[5] = _tmp1*th2_dot + _tmp19*_tmp3;
    /* Total ops: 87 */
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
    1, {6, 1}, 6, 87,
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
    const double _tmp2 = (1.0/2.0)*l1;
    const double _tmp3 = _tmp2*nhgen_sin(_tmp1);
    const double _tmp4 = th2 + th3;
    const double _tmp5 = _tmp0 + _tmp4;
    const double _tmp6 = (1.0/2.0)*l2;
    const double _tmp7 = _tmp6*nhgen_sin(_tmp5);
    const double _tmp8 = _tmp0 - th2;
    const double _tmp9 = _tmp2*nhgen_sin(_tmp8);
    const double _tmp10 = _tmp8 - th3;
    const double _tmp11 = _tmp6*nhgen_sin(_tmp10);
    const double _tmp12 = _tmp11 - _tmp7;
    const double _tmp13 = nhgen_cos(_tmp1);
    const double _tmp14 = nhgen_cos(_tmp5);
    const double _tmp15 = _tmp2*nhgen_cos(_tmp8);
    const double _tmp16 = _tmp6*nhgen_cos(_tmp10);
    const double _tmp17 = -1.0/2.0*_tmp14*l2 + _tmp16;
    const double _tmp18 = l2*nhgen_cos(_tmp4);
    /* Outputs */
    double _blk_out[9] = {0.0};
    _blk_out[0] = -_tmp11 - _tmp3 - _tmp7 - _tmp9;
    _blk_out[1] = _tmp12 - _tmp3 + _tmp9;
    _blk_out[2] = _tmp12;
    _blk_out[3] = _tmp13*_tmp2 + _tmp14*_tmp6 + _tmp15 + _tmp16;
    _blk_out[4] = (1.0/2.0)*_tmp13*l1 - _tmp15 - _tmp17;
    _blk_out[5] = -_tmp17;
    _blk_out[7] = _tmp18 + l1*nhgen_cos(th2);
    _blk_out[8] = _tmp18;
    /* Total ops: 47 */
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
    2, {3, 3}, 9, 47,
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
    /* Intermediate terms (38) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (r*r);
    const double _tmp5 = (1.0/b);
    const double _tmp6 = (1.0/2.0)*_tmp4*_tmp5;
    const double _tmp7 = nhgen_cos(phi);
    const double _tmp8 = (1.0/(b*b));
    const double _tmp9 = _tmp4*_tmp8;
    const double _tmp10 = _tmp9*l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot);
    const double _tmp11 = phi + th1;
    const double _tmp12 = _tmp11 + th2;
    const double _tmp13 = th1_dot*th2_dot;
    const double _tmp14 = _tmp5*r;
    const double _tmp15 = _tmp14*th2_dot;
    const double _tmp16 = _tmp15*theta_r_dot;
    const double _tmp17 = _tmp15*theta_l_dot;
    const double _tmp18 = (th2_dot*th2_dot);
    const double _tmp19 = (1.0/2.0)*_tmp9;
    const double _tmp20 = _tmp0*_tmp19 + _tmp1*_tmp19 + _tmp14*th1_dot*theta_r_dot + (1.0/2.0)*_tmp18 - _tmp4*_tmp8*theta_l_dot*theta_r_dot - _tmp5*r*th1_dot*theta_l_dot + (1.0/2.0)*(th1_dot*th1_dot);
    const double _tmp21 = _tmp13 + _tmp16 - _tmp17 + _tmp20;
    const double _tmp22 = -_tmp21*l1;
    const double _tmp23 = _tmp11 - th2;
    const double _tmp24 = -_tmp13 - _tmp16 + _tmp17 + _tmp20;
    const double _tmp25 = -_tmp24*l1;
    const double _tmp26 = th2 + th3;
    const double _tmp27 = _tmp11 + _tmp26;
    const double _tmp28 = th1_dot*th3_dot;
    const double _tmp29 = _tmp14*th3_dot;
    const double _tmp30 = _tmp29*theta_r_dot;
    const double _tmp31 = _tmp29*theta_l_dot;
    const double _tmp32 = (th3_dot*th3_dot);
    const double _tmp33 = th2_dot*th3_dot;
    const double _tmp34 = (1.0/2.0)*_tmp32 + _tmp33;
    const double _tmp35 = l2*(-_tmp21 - _tmp28 - _tmp30 + _tmp31 - _tmp34);
    const double _tmp36 = _tmp23 - th3;
    const double _tmp37 = l2*(-_tmp24 + _tmp28 + _tmp30 - _tmp31 - _tmp34);
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6 + _tmp22*nhgen_cos(_tmp12) + _tmp25*nhgen_cos(_tmp23) + _tmp35*nhgen_cos(_tmp27) + _tmp37*nhgen_cos(_tmp36);
    _blk_out[1] = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7 + _tmp22*nhgen_sin(_tmp12) + _tmp25*nhgen_sin(_tmp23) + _tmp35*nhgen_sin(_tmp27) + _tmp37*nhgen_sin(_tmp36);
    _blk_out[2] = -_tmp18*l1*nhgen_sin(th2) - l2*(_tmp18 + _tmp32 + 2*_tmp33)*nhgen_sin(_tmp26);
    /* Total ops: 121 */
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
    1, {3, 1}, 3, 121,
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
    /* Intermediate terms (27) */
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
    const double _tmp11 = _tmp10*_tmp7*_tmp8 + _tmp5*_tmp6;
    const double _tmp12 = -_tmp10*_tmp5*_tmp8 + _tmp6*_tmp7;
    const double _tmp13 = _tmp9*theta_r_dot;
    const double _tmp14 = _tmp9*theta_l_dot;
    const double _tmp15 = _tmp13 - _tmp14 + th1_dot;
    const double _tmp16 = _tmp15 - th2_dot;
    const double _tmp17 = _tmp0 - th2;
    const double _tmp18 = (1.0/2.0)*l1;
    const double _tmp19 = _tmp15 + th2_dot;
    const double _tmp20 = _tmp0 + th2;
    const double _tmp21 = th2_dot + th3_dot;
    const double _tmp22 = -_tmp13 + _tmp14 + _tmp21 - th1_dot;
    const double _tmp23 = _tmp17 - th3;
    const double _tmp24 = (1.0/2.0)*l2;
    const double _tmp25 = _tmp15 + _tmp21;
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
    _blk_out[7] = _tmp11 - _tmp16*_tmp18*nhgen_sin(_tmp17) - _tmp18*_tmp19*nhgen_sin(_tmp20) + _tmp22*_tmp24*nhgen_sin(_tmp23) - _tmp24*_tmp25*nhgen_sin(_tmp26);
    _blk_out[8] = _tmp12 + _tmp16*_tmp18*nhgen_cos(_tmp17) + _tmp18*_tmp19*nhgen_cos(_tmp20) - _tmp22*_tmp24*nhgen_cos(_tmp23) + _tmp24*_tmp25*nhgen_cos(_tmp26);
    _blk_out[9] = _tmp1*th2_dot + _tmp21*_tmp3;
    /* Total ops: 87 */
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
    1, {10, 1}, 10, 87,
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
    /* Intermediate terms (41) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp5 = _tmp4*l*r;
    const double _tmp6 = _tmp3*_tmp5;
    const double _tmp7 = _tmp2 + _tmp6;
    const double _tmp8 = _tmp1*_tmp3;
    const double _tmp9 = _tmp0*_tmp5;
    const double _tmp10 = _tmp8 + _tmp9;
    const double _tmp11 = phi + th1;
    const double _tmp12 = _tmp11 + th2;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp14 = _tmp1*_tmp4;
    const double _tmp15 = _tmp14*l1;
    const double _tmp16 = _tmp11 - th2;
    const double _tmp17 = nhgen_sin(_tmp16);
    const double _tmp18 = th2 + th3;
    const double _tmp19 = _tmp11 + _tmp18;
    const double _tmp20 = nhgen_sin(_tmp19);
    const double _tmp21 = _tmp14*l2;
    const double _tmp22 = _tmp16 - th3;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp24 = _tmp13*_tmp15 + _tmp15*_tmp17 + _tmp20*_tmp21 + _tmp21*_tmp23;
    const double _tmp25 = (1.0/2.0)*l1;
    const double _tmp26 = _tmp13*_tmp25;
    const double _tmp27 = (1.0/2.0)*l2;
    const double _tmp28 = _tmp20*_tmp27;
    const double _tmp29 = _tmp17*_tmp25;
    const double _tmp30 = _tmp23*_tmp27;
    const double _tmp31 = -_tmp28 + _tmp30;
    const double _tmp32 = nhgen_cos(_tmp12);
    const double _tmp33 = nhgen_cos(_tmp16);
    const double _tmp34 = nhgen_cos(_tmp19);
    const double _tmp35 = nhgen_cos(_tmp22);
    const double _tmp36 = _tmp15*_tmp32 + _tmp15*_tmp33 + _tmp21*_tmp34 + _tmp21*_tmp35;
    const double _tmp37 = _tmp25*_tmp33;
    const double _tmp38 = _tmp27*_tmp35;
    const double _tmp39 = -1.0/2.0*_tmp34*l2 + _tmp38;
    const double _tmp40 = l2*nhgen_cos(_tmp18);
    /* Outputs */
    double _blk_out[25] = {0.0};
    _blk_out[0] = _tmp7;
    _blk_out[1] = _tmp2 - _tmp6;
    _blk_out[5] = _tmp8 - _tmp9;
    _blk_out[6] = _tmp10;
    _blk_out[10] = _tmp24 + _tmp7;
    _blk_out[11] = (1.0/2.0)*_tmp0*r - _tmp24 - _tmp6;
    _blk_out[12] = -_tmp26 - _tmp28 - _tmp29 - _tmp30;
    _blk_out[13] = -_tmp26 + _tmp29 + _tmp31;
    _blk_out[14] = _tmp31;
    _blk_out[15] = (1.0/2.0)*_tmp3*r - _tmp36 - _tmp9;
    _blk_out[16] = _tmp10 + _tmp36;
    _blk_out[17] = _tmp25*_tmp32 + _tmp27*_tmp34 + _tmp37 + _tmp38;
    _blk_out[18] = (1.0/2.0)*_tmp32*l1 - _tmp37 - _tmp39;
    _blk_out[19] = -_tmp39;
    _blk_out[23] = _tmp40 + l1*nhgen_cos(th2);
    _blk_out[24] = _tmp40;
    /* Total ops: 88 */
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
    2, {5, 5}, 25, 88,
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
    /* Intermediate terms (40) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (r*r);
    const double _tmp5 = (1.0/b);
    const double _tmp6 = (1.0/2.0)*_tmp4*_tmp5;
    const double _tmp7 = nhgen_cos(phi);
    const double _tmp8 = (1.0/(b*b));
    const double _tmp9 = _tmp4*_tmp8;
    const double _tmp10 = _tmp9*l*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot);
    const double _tmp11 = _tmp10*_tmp7 + _tmp2*_tmp3*_tmp6;
    const double _tmp12 = _tmp10*_tmp3 - _tmp2*_tmp6*_tmp7;
    const double _tmp13 = phi + th1;
    const double _tmp14 = _tmp13 - th2;
    const double _tmp15 = th1_dot*th2_dot;
    const double _tmp16 = _tmp5*r;
    const double _tmp17 = _tmp16*th2_dot;
    const double _tmp18 = _tmp17*theta_l_dot;
    const double _tmp19 = _tmp17*theta_r_dot;
    const double _tmp20 = (th2_dot*th2_dot);
    const double _tmp21 = (1.0/2.0)*_tmp9;
    const double _tmp22 = _tmp0*_tmp21 + _tmp1*_tmp21 + _tmp16*th1_dot*theta_r_dot + (1.0/2.0)*_tmp20 - _tmp4*_tmp8*theta_l_dot*theta_r_dot - _tmp5*r*th1_dot*theta_l_dot + (1.0/2.0)*(th1_dot*th1_dot);
    const double _tmp23 = -_tmp15 + _tmp18 - _tmp19 + _tmp22;
    const double _tmp24 = -_tmp23*l1;
    const double _tmp25 = _tmp13 + th2;
    const double _tmp26 = _tmp15 - _tmp18 + _tmp19 + _tmp22;
    const double _tmp27 = -_tmp26*l1;
    const double _tmp28 = _tmp14 - th3;
    const double _tmp29 = th1_dot*th3_dot;
    const double _tmp30 = _tmp16*th3_dot;
    const double _tmp31 = _tmp30*theta_l_dot;
    const double _tmp32 = _tmp30*theta_r_dot;
    const double _tmp33 = (th3_dot*th3_dot);
    const double _tmp34 = th2_dot*th3_dot;
    const double _tmp35 = (1.0/2.0)*_tmp33 + _tmp34;
    const double _tmp36 = l2*(-_tmp23 + _tmp29 - _tmp31 + _tmp32 - _tmp35);
    const double _tmp37 = th2 + th3;
    const double _tmp38 = _tmp13 + _tmp37;
    const double _tmp39 = l2*(-_tmp26 - _tmp29 + _tmp31 - _tmp32 - _tmp35);
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = _tmp11;
    _blk_out[1] = _tmp12;
    _blk_out[2] = _tmp11 + _tmp24*nhgen_cos(_tmp14) + _tmp27*nhgen_cos(_tmp25) + _tmp36*nhgen_cos(_tmp28) + _tmp39*nhgen_cos(_tmp38);
    _blk_out[3] = _tmp12 + _tmp24*nhgen_sin(_tmp14) + _tmp27*nhgen_sin(_tmp25) + _tmp36*nhgen_sin(_tmp28) + _tmp39*nhgen_sin(_tmp38);
    _blk_out[4] = -_tmp20*l1*nhgen_sin(th2) - l2*(_tmp20 + _tmp33 + 2*_tmp34)*nhgen_sin(_tmp37);
    /* Total ops: 121 */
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
    1, {5, 1}, 5, 121,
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
 * task_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task)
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
    /* Intermediate terms (241) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp5 = _tmp4*r;
    const double _tmp6 = _tmp5*l;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = _tmp2 + _tmp7;
    const double _tmp9 = _tmp1*_tmp3;
    const double _tmp10 = _tmp0*_tmp6;
    const double _tmp11 = _tmp10 + _tmp9;
    const double _tmp12 = th1 + th2;
    const double _tmp13 = _tmp12 + phi;
    const double _tmp14 = nhgen_sin(_tmp13);
    const double _tmp15 = _tmp1*_tmp4;
    const double _tmp16 = _tmp15*l1;
    const double _tmp17 = th1 - th2;
    const double _tmp18 = _tmp17 + phi;
    const double _tmp19 = nhgen_sin(_tmp18);
    const double _tmp20 = th2 + th3;
    const double _tmp21 = _tmp20 + th1;
    const double _tmp22 = _tmp21 + phi;
    const double _tmp23 = nhgen_sin(_tmp22);
    const double _tmp24 = _tmp15*l2;
    const double _tmp25 = _tmp18 - th3;
    const double _tmp26 = nhgen_sin(_tmp25);
    const double _tmp27 = _tmp14*_tmp16 + _tmp16*_tmp19 + _tmp23*_tmp24 + _tmp24*_tmp26;
    const double _tmp28 = (1.0/2.0)*l1;
    const double _tmp29 = _tmp14*_tmp28;
    const double _tmp30 = (1.0/2.0)*l2;
    const double _tmp31 = _tmp23*_tmp30;
    const double _tmp32 = _tmp19*_tmp28;
    const double _tmp33 = _tmp26*_tmp30;
    const double _tmp34 = -_tmp31 + _tmp33;
    const double _tmp35 = nhgen_cos(_tmp13);
    const double _tmp36 = nhgen_cos(_tmp18);
    const double _tmp37 = nhgen_cos(_tmp22);
    const double _tmp38 = nhgen_cos(_tmp25);
    const double _tmp39 = _tmp16*_tmp35 + _tmp16*_tmp36 + _tmp24*_tmp37 + _tmp24*_tmp38;
    const double _tmp40 = _tmp28*_tmp36;
    const double _tmp41 = _tmp30*_tmp38;
    const double _tmp42 = -1.0/2.0*_tmp37*l2 + _tmp41;
    const double _tmp43 = nhgen_cos(th2);
    const double _tmp44 = _tmp43*l1;
    const double _tmp45 = nhgen_cos(_tmp20);
    const double _tmp46 = _tmp45*l2;
    const double _tmp47 = (theta_l_dot*theta_l_dot);
    const double _tmp48 = (theta_r_dot*theta_r_dot);
    const double _tmp49 = _tmp47 - _tmp48;
    const double _tmp50 = (r*r);
    const double _tmp51 = _tmp4*_tmp50;
    const double _tmp52 = (1.0/2.0)*_tmp51;
    const double _tmp53 = (1.0/(b*b));
    const double _tmp54 = _tmp50*_tmp53;
    const double _tmp55 = _tmp54*l;
    const double _tmp56 = _tmp55*(-_tmp47 - _tmp48 + 2*theta_l_dot*theta_r_dot);
    const double _tmp57 = _tmp0*_tmp56 + _tmp3*_tmp49*_tmp52;
    const double _tmp58 = -_tmp0*_tmp49*_tmp52 + _tmp3*_tmp56;
    const double _tmp59 = th1_dot*th2_dot;
    const double _tmp60 = _tmp5*th2_dot;
    const double _tmp61 = _tmp60*theta_l_dot;
    const double _tmp62 = _tmp60*theta_r_dot;
    const double _tmp63 = (th1_dot*th1_dot);
    const double _tmp64 = (1.0/2.0)*_tmp63;
    const double _tmp65 = (th2_dot*th2_dot);
    const double _tmp66 = (1.0/2.0)*_tmp54;
    const double _tmp67 = _tmp5*th1_dot;
    const double _tmp68 = _tmp67*theta_r_dot;
    const double _tmp69 = -_tmp4*r*th1_dot*theta_l_dot + _tmp47*_tmp66 + _tmp48*_tmp66 - _tmp50*_tmp53*theta_l_dot*theta_r_dot + _tmp64 + (1.0/2.0)*_tmp65 + _tmp68;
    const double _tmp70 = -_tmp59 + _tmp61 - _tmp62 + _tmp69;
    const double _tmp71 = -_tmp70*l1;
    const double _tmp72 = _tmp59 - _tmp61 + _tmp62 + _tmp69;
    const double _tmp73 = -_tmp72*l1;
    const double _tmp74 = th1_dot*th3_dot;
    const double _tmp75 = _tmp5*th3_dot;
    const double _tmp76 = _tmp75*theta_l_dot;
    const double _tmp77 = _tmp75*theta_r_dot;
    const double _tmp78 = (th3_dot*th3_dot);
    const double _tmp79 = th2_dot*th3_dot;
    const double _tmp80 = (1.0/2.0)*_tmp78 + _tmp79;
    const double _tmp81 = l2*(-_tmp70 + _tmp74 - _tmp76 + _tmp77 - _tmp80);
    const double _tmp82 = l2*(-_tmp72 - _tmp74 + _tmp76 - _tmp77 - _tmp80);
    const double _tmp83 = nhgen_sin(th2);
    const double _tmp84 = nhgen_sin(_tmp20);
    const double _tmp85 = 2*_tmp79;
    const double _tmp86 = nhgen_sin(_tmp12);
    const double _tmp87 = l1*m2;
    const double _tmp88 = lc1*m1;
    const double _tmp89 = _tmp87 + _tmp88;
    const double _tmp90 = _tmp52*_tmp89;
    const double _tmp91 = _tmp86*_tmp90;
    const double _tmp92 = nhgen_sin(_tmp17);
    const double _tmp93 = _tmp90*_tmp92;
    const double _tmp94 = nhgen_sin(_tmp21);
    const double _tmp95 = lc2*m2;
    const double _tmp96 = _tmp52*_tmp95;
    const double _tmp97 = _tmp94*_tmp96;
    const double _tmp98 = _tmp20 - th1;
    const double _tmp99 = nhgen_sin(_tmp98);
    const double _tmp100 = _tmp96*_tmp99;
    const double _tmp101 = (1.0/4.0)*m2;
    const double _tmp102 = (1.0/2.0)*I1_xx;
    const double _tmp103 = (1.0/2.0)*I1_zz;
    const double _tmp104 = (1.0/2.0)*I2_xx;
    const double _tmp105 = (1.0/2.0)*I2_zz;
    const double _tmp106 = _tmp53*(l*l);
    const double _tmp107 = (lc1*lc1)*m1;
    const double _tmp108 = (1.0/2.0)*_tmp107;
    const double _tmp109 = (l1*l1)*m2;
    const double _tmp110 = (1.0/2.0)*_tmp109;
    const double _tmp111 = (lc2*lc2)*m2;
    const double _tmp112 = (1.0/2.0)*_tmp111;
    const double _tmp113 = I0_zz*_tmp53 + It_zz*_tmp53 + _tmp102*_tmp53 + _tmp103*_tmp53 + _tmp104*_tmp53 + _tmp105*_tmp53 + _tmp106*m1 + _tmp106*m2 + _tmp106*mt + _tmp108*_tmp53 + _tmp110*_tmp53 + _tmp112*_tmp53;
    const double _tmp114 = -I2_xx + I2_zz + _tmp111;
    const double _tmp115 = 2*th2;
    const double _tmp116 = _tmp115 + 2*th3;
    const double _tmp117 = nhgen_cos(_tmp116);
    const double _tmp118 = (1.0/2.0)*_tmp114*_tmp117;
    const double _tmp119 = _tmp107 + _tmp109;
    const double _tmp120 = -I1_xx + I1_zz + _tmp119;
    const double _tmp121 = nhgen_cos(_tmp115);
    const double _tmp122 = (1.0/2.0)*_tmp120*_tmp121;
    const double _tmp123 = nhgen_sin(_tmp115);
    const double _tmp124 = I1_xz*_tmp123;
    const double _tmp125 = nhgen_sin(_tmp116);
    const double _tmp126 = I2_xz*_tmp125;
    const double _tmp127 = _tmp89*nhgen_cos(_tmp12);
    const double _tmp128 = _tmp89*nhgen_cos(_tmp17);
    const double _tmp129 = _tmp95*nhgen_cos(_tmp21);
    const double _tmp130 = _tmp95*nhgen_cos(_tmp98);
    const double _tmp131 = nhgen_cos(th3);
    const double _tmp132 = _tmp87*lc2;
    const double _tmp133 = _tmp131*_tmp132;
    const double _tmp134 = _tmp115 + th3;
    const double _tmp135 = _tmp132*nhgen_cos(_tmp134);
    const double _tmp136 = _tmp124*_tmp54 + _tmp126*_tmp54 + _tmp127*_tmp55 + _tmp128*_tmp55 + _tmp129*_tmp55 + _tmp130*_tmp55 + _tmp133*_tmp54 + _tmp135*_tmp54;
    const double _tmp137 = _tmp118*_tmp54 + _tmp122*_tmp54 + _tmp136 + _tmp50*(_tmp101 + _tmp113 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt);
    const double _tmp138 = -_tmp114;
    const double _tmp139 = -_tmp120;
    const double _tmp140 = (1.0/2.0)*_tmp117*_tmp138*_tmp50*_tmp53 + (1.0/2.0)*_tmp121*_tmp139*_tmp50*_tmp53 - _tmp136 + _tmp50*(-_tmp113 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt);
    const double _tmp141 = _tmp101*lc2*r;
    const double _tmp142 = _tmp141*_tmp94;
    const double _tmp143 = (1.0/4.0)*r;
    const double _tmp144 = _tmp143*_tmp89;
    const double _tmp145 = _tmp144*_tmp86;
    const double _tmp146 = _tmp141*_tmp99;
    const double _tmp147 = _tmp15*l;
    const double _tmp148 = _tmp130*_tmp147;
    const double _tmp149 = -_tmp146 + _tmp148;
    const double _tmp150 = _tmp144*_tmp92;
    const double _tmp151 = _tmp128*_tmp147;
    const double _tmp152 = _tmp150 + _tmp151;
    const double _tmp153 = It_zz + _tmp102 + _tmp103 + _tmp104 + _tmp105 + _tmp108 + _tmp110 + _tmp112;
    const double _tmp154 = _tmp127*_tmp147;
    const double _tmp155 = _tmp129*_tmp147;
    const double _tmp156 = _tmp124*_tmp5 + _tmp126*_tmp5 + _tmp133*_tmp5 + _tmp135*_tmp5 + _tmp153*_tmp5 + _tmp154 + _tmp155;
    const double _tmp157 = (1.0/2.0)*_tmp117*_tmp138*_tmp4*r + (1.0/2.0)*_tmp121*_tmp139*_tmp4*r - _tmp142 - _tmp145 - _tmp149 - _tmp152 - _tmp156;
    const double _tmp158 = -_tmp145;
    const double _tmp159 = -_tmp142;
    const double _tmp160 = I2_xy*_tmp84;
    const double _tmp161 = I2_yz*_tmp45;
    const double _tmp162 = -_tmp155 + _tmp160*_tmp5 + _tmp161*_tmp5;
    const double _tmp163 = _tmp149 + _tmp159 + _tmp162;
    const double _tmp164 = I1_xy*_tmp83;
    const double _tmp165 = I1_yz*_tmp43;
    const double _tmp166 = -_tmp154 + _tmp164*_tmp5 + _tmp165*_tmp5;
    const double _tmp167 = _tmp152 + _tmp158 + _tmp163 + _tmp166;
    const double _tmp168 = _tmp146 + _tmp148;
    const double _tmp169 = -_tmp150 + _tmp151;
    const double _tmp170 = _tmp114*_tmp117*_tmp15 + _tmp120*_tmp121*_tmp15 + _tmp156 + _tmp158 + _tmp159 + _tmp168 + _tmp169;
    const double _tmp171 = _tmp142 + _tmp162 + _tmp168;
    const double _tmp172 = -_tmp145 - _tmp166 - _tmp169 - _tmp171;
    const double _tmp173 = -_tmp171;
    const double _tmp174 = _tmp160 + _tmp161;
    const double _tmp175 = -_tmp164 - _tmp165 - _tmp174;
    const double _tmp176 = -_tmp174;
    const double _tmp177 = I2_yy + _tmp111;
    const double _tmp178 = _tmp133 + _tmp177;
    const double _tmp179 = 2*l;
    const double _tmp180 = _tmp129 + _tmp130;
    const double _tmp181 = _tmp127 + _tmp128 + _tmp180;
    const double _tmp182 = _tmp179*(m1 + m2 + mt) + _tmp181;
    const double _tmp183 = -2*_tmp182*_tmp50*_tmp53*theta_l_dot*theta_r_dot;
    const double _tmp184 = 2*_tmp182*_tmp54;
    const double _tmp185 = I2_xy*_tmp45;
    const double _tmp186 = 4*_tmp4;
    const double _tmp187 = _tmp185*_tmp186;
    const double _tmp188 = I2_yz*_tmp186*_tmp84;
    const double _tmp189 = _tmp179*_tmp4;
    const double _tmp190 = _tmp189*_tmp95;
    const double _tmp191 = _tmp190*_tmp94;
    const double _tmp192 = _tmp190*_tmp99;
    const double _tmp193 = -_tmp191 + _tmp192;
    const double _tmp194 = -_tmp187 + _tmp188 + _tmp193;
    const double _tmp195 = _tmp180 + _tmp194;
    const double _tmp196 = _tmp189*_tmp89;
    const double _tmp197 = _tmp196*_tmp86;
    const double _tmp198 = _tmp196*_tmp92;
    const double _tmp199 = -_tmp198;
    const double _tmp200 = _tmp181 - _tmp197 + _tmp199;
    const double _tmp201 = _tmp193 + _tmp200;
    const double _tmp202 = 2*_tmp4;
    const double _tmp203 = nhgen_sin(th3);
    const double _tmp204 = _tmp132*_tmp203;
    const double _tmp205 = _tmp132*nhgen_sin(_tmp134);
    const double _tmp206 = I2_xz*_tmp117;
    const double _tmp207 = _tmp114*_tmp125;
    const double _tmp208 = -_tmp186*_tmp206 + _tmp191 + _tmp192 + _tmp202*_tmp207;
    const double _tmp209 = _tmp202*_tmp204 + _tmp202*_tmp205 + _tmp208;
    const double _tmp210 = -_tmp129 + _tmp130;
    const double _tmp211 = _tmp209 + _tmp210;
    const double _tmp212 = I1_xy*_tmp43;
    const double _tmp213 = _tmp186*_tmp212;
    const double _tmp214 = I1_yz*_tmp186*_tmp83;
    const double _tmp215 = I1_xz*_tmp121;
    const double _tmp216 = _tmp120*_tmp123;
    const double _tmp217 = _tmp186*_tmp205 - _tmp186*_tmp215 + _tmp197 + _tmp199 + _tmp202*_tmp216 + _tmp208;
    const double _tmp218 = -_tmp127 + _tmp128 + _tmp210 + _tmp217;
    const double _tmp219 = _tmp191 - _tmp192;
    const double _tmp220 = _tmp187 - _tmp188 + _tmp219;
    const double _tmp221 = _tmp180 + _tmp220;
    const double _tmp222 = _tmp181 + _tmp197 + _tmp198;
    const double _tmp223 = _tmp219 + _tmp222;
    const double _tmp224 = _tmp129 - _tmp130;
    const double _tmp225 = _tmp209 + _tmp224;
    const double _tmp226 = _tmp127 - _tmp128 + _tmp217 + _tmp224;
    const double _tmp227 = -I2_yz*_tmp84 + _tmp185;
    const double _tmp228 = -_tmp227;
    const double _tmp229 = theta_l_dot*theta_r_dot;
    const double _tmp230 = -2*_tmp206 + _tmp207;
    const double _tmp231 = _tmp204 + _tmp205 + _tmp230;
    const double _tmp232 = 2*_tmp205 - 2*_tmp215 + _tmp216 + _tmp230;
    const double _tmp233 = (1.0/4.0)*_tmp51;
    const double _tmp234 = _tmp233*_tmp47;
    const double _tmp235 = _tmp233*_tmp48;
    const double _tmp236 = _tmp67*theta_l_dot;
    const double _tmp237 = _tmp89*l;
    const double _tmp238 = _tmp95*l;
    const double _tmp239 = _tmp238*_tmp94 + _tmp238*_tmp99;
    const double _tmp240 = _tmp229*_tmp54;
    /* Outputs */
    double _blk_Phi[25] = {0.0};
    _blk_Phi[0] = _tmp8;
    _blk_Phi[1] = _tmp2 - _tmp7;
    _blk_Phi[5] = -_tmp10 + _tmp9;
    _blk_Phi[6] = _tmp11;
    _blk_Phi[10] = _tmp27 + _tmp8;
    _blk_Phi[11] = (1.0/2.0)*_tmp0*r - _tmp27 - _tmp7;
    _blk_Phi[12] = -_tmp29 - _tmp31 - _tmp32 - _tmp33;
    _blk_Phi[13] = -_tmp29 + _tmp32 + _tmp34;
    _blk_Phi[14] = _tmp34;
    _blk_Phi[15] = -_tmp10 + (1.0/2.0)*_tmp3*r - _tmp39;
    _blk_Phi[16] = _tmp11 + _tmp39;
    _blk_Phi[17] = _tmp28*_tmp35 + _tmp30*_tmp37 + _tmp40 + _tmp41;
    _blk_Phi[18] = (1.0/2.0)*_tmp35*l1 - _tmp40 - _tmp42;
    _blk_Phi[19] = -_tmp42;
    _blk_Phi[23] = _tmp44 + _tmp46;
    _blk_Phi[24] = _tmp46;
    double _blk_drift[5] = {0.0};
    _blk_drift[0] = _tmp57;
    _blk_drift[1] = _tmp58;
    _blk_drift[2] = _tmp35*_tmp73 + _tmp36*_tmp71 + _tmp37*_tmp82 + _tmp38*_tmp81 + _tmp57;
    _blk_drift[3] = _tmp14*_tmp73 + _tmp19*_tmp71 + _tmp23*_tmp82 + _tmp26*_tmp81 + _tmp58;
    _blk_drift[4] = -_tmp65*_tmp83*l1 - _tmp84*l2*(_tmp65 + _tmp78 + _tmp85);
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = -_tmp100 + _tmp137 + _tmp91 + _tmp93 + _tmp97;
    _blk_Mr[1] = _tmp140;
    _blk_Mr[2] = _tmp157;
    _blk_Mr[3] = _tmp167;
    _blk_Mr[4] = _tmp163;
    _blk_Mr[5] = _tmp140;
    _blk_Mr[6] = _tmp100 + _tmp137 - _tmp91 - _tmp93 - _tmp97;
    _blk_Mr[7] = _tmp170;
    _blk_Mr[8] = _tmp172;
    _blk_Mr[9] = _tmp173;
    _blk_Mr[10] = _tmp157;
    _blk_Mr[11] = _tmp170;
    _blk_Mr[12] = _tmp118 + _tmp122 + _tmp124 + _tmp126 + _tmp133 + _tmp135 + _tmp153;
    _blk_Mr[13] = _tmp175;
    _blk_Mr[14] = _tmp176;
    _blk_Mr[15] = _tmp167;
    _blk_Mr[16] = _tmp172;
    _blk_Mr[17] = _tmp175;
    _blk_Mr[18] = I1_yy + _tmp119 + 2*_tmp133 + _tmp177;
    _blk_Mr[19] = _tmp178;
    _blk_Mr[20] = _tmp163;
    _blk_Mr[21] = _tmp173;
    _blk_Mr[22] = _tmp176;
    _blk_Mr[23] = _tmp178;
    _blk_Mr[24] = _tmp177;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = _tmp143*(-_tmp183 - _tmp184*_tmp48 - _tmp195*_tmp78 - _tmp195*_tmp85 + 2*_tmp201*_tmp4*r*th1_dot*theta_l_dot - _tmp201*_tmp63 - 2*_tmp201*_tmp68 + 2*_tmp211*_tmp4*r*th3_dot*theta_r_dot - 2*_tmp211*_tmp76 + 2*_tmp211*th1_dot*th3_dot + 2*_tmp218*_tmp4*r*th2_dot*theta_r_dot - 2*_tmp218*_tmp61 + 2*_tmp218*th1_dot*th2_dot - _tmp65*(_tmp194 + _tmp200 - _tmp213 + _tmp214));
    _blk_Vr[1] = _tmp143*(-_tmp183 - _tmp184*_tmp47 - _tmp221*_tmp78 - _tmp221*_tmp85 + 2*_tmp223*_tmp4*r*th1_dot*theta_l_dot - _tmp223*_tmp63 - 2*_tmp223*_tmp68 + 2*_tmp225*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp225*_tmp74 - 2*_tmp225*_tmp77 + 2*_tmp226*_tmp4*r*th2_dot*theta_l_dot - 2*_tmp226*_tmp59 - 2*_tmp226*_tmp62 - _tmp65*(_tmp213 - _tmp214 + _tmp220 + _tmp222));
    _blk_Vr[2] = -_tmp201*_tmp234 + _tmp223*_tmp235 + _tmp228*_tmp78 + _tmp228*_tmp85 + 2*_tmp229*_tmp55*(-_tmp131*_tmp43*_tmp95 + _tmp203*_tmp83*lc2*m2 - _tmp43*_tmp88 - _tmp44*m2)*nhgen_sin(th1) - _tmp231*_tmp74 + _tmp231*_tmp76 - _tmp231*_tmp77 - _tmp232*_tmp59 + _tmp232*_tmp61 - _tmp232*_tmp62 + _tmp65*(I1_yz*_tmp83 - _tmp212 - _tmp227);
    _blk_Vr[3] = -_tmp204*_tmp78 - _tmp204*_tmp85 + (1.0/4.0)*_tmp218*_tmp4*_tmp47*_tmp50 + (1.0/4.0)*_tmp226*_tmp4*_tmp48*_tmp50 - _tmp232*_tmp236 + _tmp232*_tmp4*r*th1_dot*theta_r_dot + (1.0/2.0)*_tmp232*_tmp63 - _tmp240*(_tmp232 + _tmp237*_tmp86 - _tmp237*_tmp92 + _tmp239);
    _blk_Vr[4] = _tmp204*_tmp65 + _tmp211*_tmp234 + _tmp225*_tmp235 - _tmp231*_tmp236 + _tmp231*_tmp64 + _tmp231*_tmp68 - _tmp240*(_tmp231 + _tmp239);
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
    /* Total ops: 725 */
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
    "task_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task)", 4, task_linearizing_torque_args_,
    1, {5, 1}, 5, 725,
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
    /* Intermediate terms (141) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp5 = _tmp4*r;
    const double _tmp6 = _tmp5*l;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = _tmp2 + _tmp7;
    const double _tmp9 = _tmp1*_tmp3;
    const double _tmp10 = _tmp0*_tmp6;
    const double _tmp11 = th1 + th2;
    const double _tmp12 = _tmp11 + phi;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp14 = _tmp1*_tmp4;
    const double _tmp15 = _tmp14*l1;
    const double _tmp16 = th1 - th2;
    const double _tmp17 = _tmp16 + phi;
    const double _tmp18 = nhgen_sin(_tmp17);
    const double _tmp19 = th2 + th3;
    const double _tmp20 = _tmp19 + th1;
    const double _tmp21 = _tmp20 + phi;
    const double _tmp22 = nhgen_sin(_tmp21);
    const double _tmp23 = _tmp14*l2;
    const double _tmp24 = _tmp17 - th3;
    const double _tmp25 = nhgen_sin(_tmp24);
    const double _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25;
    const double _tmp27 = nhgen_cos(_tmp12);
    const double _tmp28 = nhgen_cos(_tmp17);
    const double _tmp29 = nhgen_cos(_tmp21);
    const double _tmp30 = nhgen_cos(_tmp24);
    const double _tmp31 = _tmp15*_tmp27 + _tmp15*_tmp28 + _tmp23*_tmp29 + _tmp23*_tmp30;
    const double _tmp32 = _tmp10 + _tmp9;
    const double _tmp33 = (1.0/2.0)*l1;
    const double _tmp34 = _tmp13*_tmp33;
    const double _tmp35 = (1.0/2.0)*l2;
    const double _tmp36 = _tmp22*_tmp35;
    const double _tmp37 = _tmp18*_tmp33;
    const double _tmp38 = _tmp25*_tmp35;
    const double _tmp39 = _tmp28*_tmp33;
    const double _tmp40 = _tmp30*_tmp35;
    const double _tmp41 = -_tmp36 + _tmp38;
    const double _tmp42 = -1.0/2.0*_tmp29*l2 + _tmp40;
    const double _tmp43 = nhgen_cos(th2);
    const double _tmp44 = nhgen_cos(_tmp19);
    const double _tmp45 = _tmp44*l2;
    const double _tmp46 = l1*m2;
    const double _tmp47 = _tmp46 + lc1*m1;
    const double _tmp48 = _tmp47*nhgen_sin(_tmp11);
    const double _tmp49 = (r*r);
    const double _tmp50 = (1.0/2.0)*_tmp4*_tmp49;
    const double _tmp51 = _tmp48*_tmp50;
    const double _tmp52 = _tmp47*nhgen_sin(_tmp16);
    const double _tmp53 = _tmp50*_tmp52;
    const double _tmp54 = lc2*nhgen_sin(_tmp20);
    const double _tmp55 = _tmp50*m2;
    const double _tmp56 = _tmp54*_tmp55;
    const double _tmp57 = _tmp19 - th1;
    const double _tmp58 = lc2*nhgen_sin(_tmp57);
    const double _tmp59 = _tmp55*_tmp58;
    const double _tmp60 = (1.0/4.0)*m2;
    const double _tmp61 = (1.0/(b*b));
    const double _tmp62 = (1.0/2.0)*I1_xx;
    const double _tmp63 = (1.0/2.0)*I1_zz;
    const double _tmp64 = (1.0/2.0)*I2_xx;
    const double _tmp65 = (1.0/2.0)*I2_zz;
    const double _tmp66 = _tmp61*(l*l);
    const double _tmp67 = (lc1*lc1)*m1;
    const double _tmp68 = (1.0/2.0)*_tmp67;
    const double _tmp69 = (l1*l1)*m2;
    const double _tmp70 = (1.0/2.0)*_tmp69;
    const double _tmp71 = (lc2*lc2)*m2;
    const double _tmp72 = (1.0/2.0)*_tmp71;
    const double _tmp73 = I0_zz*_tmp61 + It_zz*_tmp61 + _tmp61*_tmp62 + _tmp61*_tmp63 + _tmp61*_tmp64 + _tmp61*_tmp65 + _tmp61*_tmp68 + _tmp61*_tmp70 + _tmp61*_tmp72 + _tmp66*m1 + _tmp66*m2 + _tmp66*mt;
    const double _tmp74 = -I2_xx + I2_zz + _tmp71;
    const double _tmp75 = 2*th2;
    const double _tmp76 = _tmp75 + 2*th3;
    const double _tmp77 = nhgen_cos(_tmp76);
    const double _tmp78 = (1.0/2.0)*_tmp74*_tmp77;
    const double _tmp79 = _tmp49*_tmp61;
    const double _tmp80 = _tmp67 + _tmp69;
    const double _tmp81 = -I1_xx + I1_zz + _tmp80;
    const double _tmp82 = nhgen_cos(_tmp75);
    const double _tmp83 = (1.0/2.0)*_tmp81*_tmp82;
    const double _tmp84 = I1_xz*nhgen_sin(_tmp75);
    const double _tmp85 = I2_xz*nhgen_sin(_tmp76);
    const double _tmp86 = nhgen_cos(_tmp11);
    const double _tmp87 = _tmp79*l;
    const double _tmp88 = _tmp47*_tmp87;
    const double _tmp89 = nhgen_cos(_tmp16);
    const double _tmp90 = nhgen_cos(_tmp20);
    const double _tmp91 = lc2*m2;
    const double _tmp92 = _tmp87*_tmp91;
    const double _tmp93 = nhgen_cos(_tmp57);
    const double _tmp94 = _tmp46*lc2;
    const double _tmp95 = _tmp94*nhgen_cos(th3);
    const double _tmp96 = _tmp94*nhgen_cos(_tmp75 + th3);
    const double _tmp97 = _tmp79*_tmp84 + _tmp79*_tmp85 + _tmp79*_tmp95 + _tmp79*_tmp96 + _tmp86*_tmp88 + _tmp88*_tmp89 + _tmp90*_tmp92 + _tmp92*_tmp93;
    const double _tmp98 = _tmp49*(_tmp60 + _tmp73 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt) + _tmp78*_tmp79 + _tmp79*_tmp83 + _tmp97;
    const double _tmp99 = -_tmp74;
    const double _tmp100 = -_tmp81;
    const double _tmp101 = (1.0/2.0)*_tmp100*_tmp49*_tmp61*_tmp82 + (1.0/2.0)*_tmp49*_tmp61*_tmp77*_tmp99 + _tmp49*(-_tmp73 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt) - _tmp97;
    const double _tmp102 = _tmp60*r;
    const double _tmp103 = _tmp102*_tmp54;
    const double _tmp104 = (1.0/4.0)*r;
    const double _tmp105 = _tmp104*_tmp48;
    const double _tmp106 = _tmp102*_tmp58;
    const double _tmp107 = _tmp14*l;
    const double _tmp108 = _tmp107*_tmp91;
    const double _tmp109 = _tmp108*_tmp93;
    const double _tmp110 = -_tmp106 + _tmp109;
    const double _tmp111 = _tmp104*_tmp52;
    const double _tmp112 = _tmp107*_tmp47;
    const double _tmp113 = _tmp112*_tmp89;
    const double _tmp114 = _tmp111 + _tmp113;
    const double _tmp115 = It_zz + _tmp62 + _tmp63 + _tmp64 + _tmp65 + _tmp68 + _tmp70 + _tmp72;
    const double _tmp116 = _tmp112*_tmp86;
    const double _tmp117 = _tmp108*_tmp90;
    const double _tmp118 = _tmp115*_tmp5 + _tmp116 + _tmp117 + _tmp5*_tmp84 + _tmp5*_tmp85 + _tmp5*_tmp95 + _tmp5*_tmp96;
    const double _tmp119 = (1.0/2.0)*_tmp100*_tmp4*_tmp82*r - _tmp103 - _tmp105 - _tmp110 - _tmp114 - _tmp118 + (1.0/2.0)*_tmp4*_tmp77*_tmp99*r;
    const double _tmp120 = -_tmp105;
    const double _tmp121 = -_tmp103;
    const double _tmp122 = I2_xy*nhgen_sin(_tmp19);
    const double _tmp123 = I2_yz*_tmp44;
    const double _tmp124 = -_tmp117 + _tmp122*_tmp5 + _tmp123*_tmp5;
    const double _tmp125 = _tmp110 + _tmp121 + _tmp124;
    const double _tmp126 = I1_xy*nhgen_sin(th2);
    const double _tmp127 = I1_yz*_tmp43;
    const double _tmp128 = -_tmp116 + _tmp126*_tmp5 + _tmp127*_tmp5;
    const double _tmp129 = _tmp114 + _tmp120 + _tmp125 + _tmp128;
    const double _tmp130 = _tmp106 + _tmp109;
    const double _tmp131 = -_tmp111 + _tmp113;
    const double _tmp132 = _tmp118 + _tmp120 + _tmp121 + _tmp130 + _tmp131 + _tmp14*_tmp74*_tmp77 + _tmp14*_tmp81*_tmp82;
    const double _tmp133 = _tmp103 + _tmp124 + _tmp130;
    const double _tmp134 = -_tmp105 - _tmp128 - _tmp131 - _tmp133;
    const double _tmp135 = -_tmp133;
    const double _tmp136 = _tmp122 + _tmp123;
    const double _tmp137 = -_tmp126 - _tmp127 - _tmp136;
    const double _tmp138 = -_tmp136;
    const double _tmp139 = I2_yy + _tmp71;
    const double _tmp140 = _tmp139 + _tmp95;
    /* Outputs */
    double _blk_JT[25] = {0.0};
    _blk_JT[0] = _tmp8;
    _blk_JT[1] = -_tmp10 + _tmp9;
    _blk_JT[2] = _tmp26 + _tmp8;
    _blk_JT[3] = -_tmp10 + (1.0/2.0)*_tmp3*r - _tmp31;
    _blk_JT[5] = _tmp2 - _tmp7;
    _blk_JT[6] = _tmp32;
    _blk_JT[7] = (1.0/2.0)*_tmp0*r - _tmp26 - _tmp7;
    _blk_JT[8] = _tmp31 + _tmp32;
    _blk_JT[12] = -_tmp34 - _tmp36 - _tmp37 - _tmp38;
    _blk_JT[13] = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40;
    _blk_JT[17] = -_tmp34 + _tmp37 + _tmp41;
    _blk_JT[18] = (1.0/2.0)*_tmp27*l1 - _tmp39 - _tmp42;
    _blk_JT[19] = _tmp43*l1 + _tmp45;
    _blk_JT[22] = _tmp41;
    _blk_JT[23] = -_tmp42;
    _blk_JT[24] = _tmp45;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp51 + _tmp53 + _tmp56 - _tmp59 + _tmp98;
    _blk_Mr[1] = _tmp101;
    _blk_Mr[2] = _tmp119;
    _blk_Mr[3] = _tmp129;
    _blk_Mr[4] = _tmp125;
    _blk_Mr[5] = _tmp101;
    _blk_Mr[6] = -_tmp51 - _tmp53 - _tmp56 + _tmp59 + _tmp98;
    _blk_Mr[7] = _tmp132;
    _blk_Mr[8] = _tmp134;
    _blk_Mr[9] = _tmp135;
    _blk_Mr[10] = _tmp119;
    _blk_Mr[11] = _tmp132;
    _blk_Mr[12] = _tmp115 + _tmp78 + _tmp83 + _tmp84 + _tmp85 + _tmp95 + _tmp96;
    _blk_Mr[13] = _tmp137;
    _blk_Mr[14] = _tmp138;
    _blk_Mr[15] = _tmp129;
    _blk_Mr[16] = _tmp134;
    _blk_Mr[17] = _tmp137;
    _blk_Mr[18] = I1_yy + _tmp139 + _tmp80 + 2*_tmp95;
    _blk_Mr[19] = _tmp140;
    _blk_Mr[20] = _tmp125;
    _blk_Mr[21] = _tmp135;
    _blk_Mr[22] = _tmp138;
    _blk_Mr[23] = _tmp140;
    _blk_Mr[24] = _tmp139;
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
    /* Total ops: 346 */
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
    2, {5, 5}, 25, 346,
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
    /* Intermediate terms (240) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*r;
    const double _tmp2 = _tmp0*_tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp5 = _tmp4*r;
    const double _tmp6 = _tmp5*l;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = _tmp2 + _tmp7;
    const double _tmp9 = _tmp1*_tmp3;
    const double _tmp10 = _tmp0*_tmp6;
    const double _tmp11 = th1 + th2;
    const double _tmp12 = _tmp11 + phi;
    const double _tmp13 = nhgen_sin(_tmp12);
    const double _tmp14 = _tmp1*_tmp4;
    const double _tmp15 = _tmp14*l1;
    const double _tmp16 = th1 - th2;
    const double _tmp17 = _tmp16 + phi;
    const double _tmp18 = nhgen_sin(_tmp17);
    const double _tmp19 = th2 + th3;
    const double _tmp20 = _tmp19 + th1;
    const double _tmp21 = _tmp20 + phi;
    const double _tmp22 = nhgen_sin(_tmp21);
    const double _tmp23 = _tmp14*l2;
    const double _tmp24 = _tmp17 - th3;
    const double _tmp25 = nhgen_sin(_tmp24);
    const double _tmp26 = _tmp13*_tmp15 + _tmp15*_tmp18 + _tmp22*_tmp23 + _tmp23*_tmp25;
    const double _tmp27 = nhgen_cos(_tmp12);
    const double _tmp28 = nhgen_cos(_tmp17);
    const double _tmp29 = nhgen_cos(_tmp21);
    const double _tmp30 = nhgen_cos(_tmp24);
    const double _tmp31 = _tmp15*_tmp27 + _tmp15*_tmp28 + _tmp23*_tmp29 + _tmp23*_tmp30;
    const double _tmp32 = _tmp10 + _tmp9;
    const double _tmp33 = (1.0/2.0)*l1;
    const double _tmp34 = _tmp13*_tmp33;
    const double _tmp35 = (1.0/2.0)*l2;
    const double _tmp36 = _tmp22*_tmp35;
    const double _tmp37 = _tmp18*_tmp33;
    const double _tmp38 = _tmp25*_tmp35;
    const double _tmp39 = _tmp28*_tmp33;
    const double _tmp40 = _tmp30*_tmp35;
    const double _tmp41 = -_tmp36 + _tmp38;
    const double _tmp42 = -1.0/2.0*_tmp29*l2 + _tmp40;
    const double _tmp43 = nhgen_cos(th2);
    const double _tmp44 = _tmp43*l1;
    const double _tmp45 = nhgen_cos(_tmp19);
    const double _tmp46 = _tmp45*l2;
    const double _tmp47 = nhgen_sin(_tmp11);
    const double _tmp48 = l1*m2;
    const double _tmp49 = lc1*m1;
    const double _tmp50 = _tmp48 + _tmp49;
    const double _tmp51 = _tmp4*_tmp50;
    const double _tmp52 = _tmp47*_tmp51;
    const double _tmp53 = (r*r);
    const double _tmp54 = (1.0/2.0)*_tmp53;
    const double _tmp55 = _tmp52*_tmp54;
    const double _tmp56 = nhgen_sin(_tmp16);
    const double _tmp57 = _tmp51*_tmp56;
    const double _tmp58 = _tmp54*_tmp57;
    const double _tmp59 = nhgen_sin(_tmp20);
    const double _tmp60 = lc2*m2;
    const double _tmp61 = _tmp4*_tmp54;
    const double _tmp62 = _tmp60*_tmp61;
    const double _tmp63 = _tmp59*_tmp62;
    const double _tmp64 = _tmp19 - th1;
    const double _tmp65 = nhgen_sin(_tmp64);
    const double _tmp66 = _tmp62*_tmp65;
    const double _tmp67 = (1.0/4.0)*m2;
    const double _tmp68 = (1.0/(b*b));
    const double _tmp69 = (1.0/2.0)*I1_xx;
    const double _tmp70 = (1.0/2.0)*I1_zz;
    const double _tmp71 = (1.0/2.0)*I2_xx;
    const double _tmp72 = (1.0/2.0)*I2_zz;
    const double _tmp73 = _tmp68*(l*l);
    const double _tmp74 = (lc1*lc1)*m1;
    const double _tmp75 = (1.0/2.0)*_tmp74;
    const double _tmp76 = (l1*l1)*m2;
    const double _tmp77 = (1.0/2.0)*_tmp76;
    const double _tmp78 = (lc2*lc2)*m2;
    const double _tmp79 = (1.0/2.0)*_tmp78;
    const double _tmp80 = I0_zz*_tmp68 + It_zz*_tmp68 + _tmp68*_tmp69 + _tmp68*_tmp70 + _tmp68*_tmp71 + _tmp68*_tmp72 + _tmp68*_tmp75 + _tmp68*_tmp77 + _tmp68*_tmp79 + _tmp73*m1 + _tmp73*m2 + _tmp73*mt;
    const double _tmp81 = -I2_xx + I2_zz + _tmp78;
    const double _tmp82 = 2*th2;
    const double _tmp83 = _tmp82 + 2*th3;
    const double _tmp84 = nhgen_cos(_tmp83);
    const double _tmp85 = (1.0/2.0)*_tmp81*_tmp84;
    const double _tmp86 = _tmp53*_tmp68;
    const double _tmp87 = _tmp74 + _tmp76;
    const double _tmp88 = -I1_xx + I1_zz + _tmp87;
    const double _tmp89 = nhgen_cos(_tmp82);
    const double _tmp90 = (1.0/2.0)*_tmp88*_tmp89;
    const double _tmp91 = nhgen_sin(_tmp82);
    const double _tmp92 = I1_xz*_tmp91;
    const double _tmp93 = nhgen_sin(_tmp83);
    const double _tmp94 = I2_xz*_tmp93;
    const double _tmp95 = _tmp50*nhgen_cos(_tmp11);
    const double _tmp96 = _tmp86*l;
    const double _tmp97 = _tmp50*nhgen_cos(_tmp16);
    const double _tmp98 = _tmp60*nhgen_cos(_tmp20);
    const double _tmp99 = _tmp60*nhgen_cos(_tmp64);
    const double _tmp100 = nhgen_cos(th3);
    const double _tmp101 = _tmp48*lc2;
    const double _tmp102 = _tmp100*_tmp101;
    const double _tmp103 = _tmp82 + th3;
    const double _tmp104 = _tmp101*nhgen_cos(_tmp103);
    const double _tmp105 = _tmp102*_tmp86 + _tmp104*_tmp86 + _tmp86*_tmp92 + _tmp86*_tmp94 + _tmp95*_tmp96 + _tmp96*_tmp97 + _tmp96*_tmp98 + _tmp96*_tmp99;
    const double _tmp106 = _tmp105 + _tmp53*(_tmp67 + _tmp80 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*mt) + _tmp85*_tmp86 + _tmp86*_tmp90;
    const double _tmp107 = -_tmp81;
    const double _tmp108 = -_tmp88;
    const double _tmp109 = -_tmp105 + (1.0/2.0)*_tmp107*_tmp53*_tmp68*_tmp84 + (1.0/2.0)*_tmp108*_tmp53*_tmp68*_tmp89 + _tmp53*(-_tmp80 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2 + (1.0/4.0)*mt);
    const double _tmp110 = _tmp67*lc2*r;
    const double _tmp111 = _tmp110*_tmp59;
    const double _tmp112 = (1.0/4.0)*r;
    const double _tmp113 = _tmp112*_tmp50;
    const double _tmp114 = _tmp113*_tmp47;
    const double _tmp115 = _tmp110*_tmp65;
    const double _tmp116 = _tmp14*l;
    const double _tmp117 = _tmp116*_tmp99;
    const double _tmp118 = -_tmp115 + _tmp117;
    const double _tmp119 = _tmp113*_tmp56;
    const double _tmp120 = _tmp116*_tmp97;
    const double _tmp121 = _tmp119 + _tmp120;
    const double _tmp122 = It_zz + _tmp69 + _tmp70 + _tmp71 + _tmp72 + _tmp75 + _tmp77 + _tmp79;
    const double _tmp123 = _tmp116*_tmp95;
    const double _tmp124 = _tmp116*_tmp98;
    const double _tmp125 = _tmp102*_tmp5 + _tmp104*_tmp5 + _tmp122*_tmp5 + _tmp123 + _tmp124 + _tmp5*_tmp92 + _tmp5*_tmp94;
    const double _tmp126 = (1.0/2.0)*_tmp107*_tmp4*_tmp84*r + (1.0/2.0)*_tmp108*_tmp4*_tmp89*r - _tmp111 - _tmp114 - _tmp118 - _tmp121 - _tmp125;
    const double _tmp127 = -_tmp114;
    const double _tmp128 = -_tmp111;
    const double _tmp129 = nhgen_sin(_tmp19);
    const double _tmp130 = I2_xy*_tmp129;
    const double _tmp131 = I2_yz*_tmp45;
    const double _tmp132 = -_tmp124 + _tmp130*_tmp5 + _tmp131*_tmp5;
    const double _tmp133 = _tmp118 + _tmp128 + _tmp132;
    const double _tmp134 = nhgen_sin(th2);
    const double _tmp135 = I1_xy*_tmp134;
    const double _tmp136 = I1_yz*_tmp43;
    const double _tmp137 = -_tmp123 + _tmp135*_tmp5 + _tmp136*_tmp5;
    const double _tmp138 = _tmp121 + _tmp127 + _tmp133 + _tmp137;
    const double _tmp139 = _tmp115 + _tmp117;
    const double _tmp140 = -_tmp119 + _tmp120;
    const double _tmp141 = _tmp125 + _tmp127 + _tmp128 + _tmp139 + _tmp14*_tmp81*_tmp84 + _tmp14*_tmp88*_tmp89 + _tmp140;
    const double _tmp142 = _tmp111 + _tmp132 + _tmp139;
    const double _tmp143 = -_tmp114 - _tmp137 - _tmp140 - _tmp142;
    const double _tmp144 = -_tmp142;
    const double _tmp145 = _tmp130 + _tmp131;
    const double _tmp146 = -_tmp135 - _tmp136 - _tmp145;
    const double _tmp147 = -_tmp145;
    const double _tmp148 = I2_yy + _tmp78;
    const double _tmp149 = _tmp102 + _tmp148;
    const double _tmp150 = 2*l;
    const double _tmp151 = _tmp98 + _tmp99;
    const double _tmp152 = _tmp151 + _tmp95 + _tmp97;
    const double _tmp153 = _tmp150*(m1 + m2 + mt) + _tmp152;
    const double _tmp154 = -2*_tmp153*_tmp53*_tmp68*theta_l_dot*theta_r_dot;
    const double _tmp155 = (theta_r_dot*theta_r_dot);
    const double _tmp156 = 2*_tmp153*_tmp86;
    const double _tmp157 = (th3_dot*th3_dot);
    const double _tmp158 = I2_xy*_tmp45;
    const double _tmp159 = 4*_tmp4;
    const double _tmp160 = _tmp158*_tmp159;
    const double _tmp161 = I2_yz*_tmp129*_tmp159;
    const double _tmp162 = _tmp150*_tmp4*_tmp60;
    const double _tmp163 = _tmp162*_tmp59;
    const double _tmp164 = _tmp162*_tmp65;
    const double _tmp165 = -_tmp163 + _tmp164;
    const double _tmp166 = -_tmp160 + _tmp161 + _tmp165;
    const double _tmp167 = _tmp151 + _tmp166;
    const double _tmp168 = th2_dot*th3_dot;
    const double _tmp169 = 2*_tmp168;
    const double _tmp170 = (th1_dot*th1_dot);
    const double _tmp171 = _tmp150*_tmp52;
    const double _tmp172 = _tmp150*_tmp57;
    const double _tmp173 = -_tmp172;
    const double _tmp174 = _tmp152 - _tmp171 + _tmp173;
    const double _tmp175 = _tmp165 + _tmp174;
    const double _tmp176 = 2*_tmp4;
    const double _tmp177 = nhgen_sin(th3);
    const double _tmp178 = _tmp101*_tmp177;
    const double _tmp179 = _tmp101*nhgen_sin(_tmp103);
    const double _tmp180 = I2_xz*_tmp84;
    const double _tmp181 = _tmp81*_tmp93;
    const double _tmp182 = -_tmp159*_tmp180 + _tmp163 + _tmp164 + _tmp176*_tmp181;
    const double _tmp183 = _tmp176*_tmp178 + _tmp176*_tmp179 + _tmp182;
    const double _tmp184 = -_tmp98 + _tmp99;
    const double _tmp185 = _tmp183 + _tmp184;
    const double _tmp186 = _tmp5*th1_dot;
    const double _tmp187 = _tmp186*theta_r_dot;
    const double _tmp188 = _tmp5*th3_dot;
    const double _tmp189 = _tmp188*theta_l_dot;
    const double _tmp190 = (th2_dot*th2_dot);
    const double _tmp191 = I1_xy*_tmp43;
    const double _tmp192 = _tmp159*_tmp191;
    const double _tmp193 = I1_yz*_tmp134*_tmp159;
    const double _tmp194 = I1_xz*_tmp89;
    const double _tmp195 = _tmp88*_tmp91;
    const double _tmp196 = _tmp159*_tmp179 - _tmp159*_tmp194 + _tmp171 + _tmp173 + _tmp176*_tmp195 + _tmp182;
    const double _tmp197 = _tmp184 + _tmp196 - _tmp95 + _tmp97;
    const double _tmp198 = _tmp5*th2_dot;
    const double _tmp199 = _tmp198*theta_l_dot;
    const double _tmp200 = (theta_l_dot*theta_l_dot);
    const double _tmp201 = _tmp163 - _tmp164;
    const double _tmp202 = _tmp160 - _tmp161 + _tmp201;
    const double _tmp203 = _tmp151 + _tmp202;
    const double _tmp204 = _tmp152 + _tmp171 + _tmp172;
    const double _tmp205 = _tmp201 + _tmp204;
    const double _tmp206 = _tmp98 - _tmp99;
    const double _tmp207 = _tmp183 + _tmp206;
    const double _tmp208 = th1_dot*th3_dot;
    const double _tmp209 = _tmp188*theta_r_dot;
    const double _tmp210 = _tmp196 + _tmp206 + _tmp95 - _tmp97;
    const double _tmp211 = th1_dot*th2_dot;
    const double _tmp212 = _tmp198*theta_r_dot;
    const double _tmp213 = -I2_yz*_tmp129 + _tmp158;
    const double _tmp214 = -_tmp213;
    const double _tmp215 = _tmp86*theta_l_dot*theta_r_dot;
    const double _tmp216 = -2*_tmp180 + _tmp181;
    const double _tmp217 = _tmp178 + _tmp179 + _tmp216;
    const double _tmp218 = 2*_tmp179 - 2*_tmp194 + _tmp195 + _tmp216;
    const double _tmp219 = (1.0/4.0)*_tmp4*_tmp53;
    const double _tmp220 = _tmp200*_tmp219;
    const double _tmp221 = _tmp155*_tmp219;
    const double _tmp222 = _tmp186*theta_l_dot;
    const double _tmp223 = _tmp50*l;
    const double _tmp224 = _tmp60*l;
    const double _tmp225 = _tmp224*_tmp59 + _tmp224*_tmp65;
    const double _tmp226 = (1.0/2.0)*_tmp170;
    const double _tmp227 = -_tmp155 + _tmp200;
    const double _tmp228 = _tmp96*(-_tmp155 - _tmp200 + 2*theta_l_dot*theta_r_dot);
    const double _tmp229 = _tmp0*_tmp228 + _tmp227*_tmp3*_tmp61;
    const double _tmp230 = -_tmp0*_tmp227*_tmp61 + _tmp228*_tmp3;
    const double _tmp231 = (1.0/2.0)*_tmp86;
    const double _tmp232 = _tmp155*_tmp231 + _tmp187 + (1.0/2.0)*_tmp190 + _tmp200*_tmp231 + _tmp226 - _tmp4*r*th1_dot*theta_l_dot - _tmp53*_tmp68*theta_l_dot*theta_r_dot;
    const double _tmp233 = _tmp199 - _tmp211 - _tmp212 + _tmp232;
    const double _tmp234 = -_tmp233*l1;
    const double _tmp235 = -_tmp199 + _tmp211 + _tmp212 + _tmp232;
    const double _tmp236 = -_tmp235*l1;
    const double _tmp237 = (1.0/2.0)*_tmp157 + _tmp168;
    const double _tmp238 = l2*(-_tmp189 + _tmp208 + _tmp209 - _tmp233 - _tmp237);
    const double _tmp239 = l2*(_tmp189 - _tmp208 - _tmp209 - _tmp235 - _tmp237);
    /* Outputs */
    double _blk_JT[25] = {0.0};
    _blk_JT[0] = _tmp8;
    _blk_JT[1] = -_tmp10 + _tmp9;
    _blk_JT[2] = _tmp26 + _tmp8;
    _blk_JT[3] = -_tmp10 + (1.0/2.0)*_tmp3*r - _tmp31;
    _blk_JT[5] = _tmp2 - _tmp7;
    _blk_JT[6] = _tmp32;
    _blk_JT[7] = (1.0/2.0)*_tmp0*r - _tmp26 - _tmp7;
    _blk_JT[8] = _tmp31 + _tmp32;
    _blk_JT[12] = -_tmp34 - _tmp36 - _tmp37 - _tmp38;
    _blk_JT[13] = _tmp27*_tmp33 + _tmp29*_tmp35 + _tmp39 + _tmp40;
    _blk_JT[17] = -_tmp34 + _tmp37 + _tmp41;
    _blk_JT[18] = (1.0/2.0)*_tmp27*l1 - _tmp39 - _tmp42;
    _blk_JT[19] = _tmp44 + _tmp46;
    _blk_JT[22] = _tmp41;
    _blk_JT[23] = -_tmp42;
    _blk_JT[24] = _tmp46;
    double _blk_Mr[25] = {0.0};
    _blk_Mr[0] = _tmp106 + _tmp55 + _tmp58 + _tmp63 - _tmp66;
    _blk_Mr[1] = _tmp109;
    _blk_Mr[2] = _tmp126;
    _blk_Mr[3] = _tmp138;
    _blk_Mr[4] = _tmp133;
    _blk_Mr[5] = _tmp109;
    _blk_Mr[6] = _tmp106 - _tmp55 - _tmp58 - _tmp63 + _tmp66;
    _blk_Mr[7] = _tmp141;
    _blk_Mr[8] = _tmp143;
    _blk_Mr[9] = _tmp144;
    _blk_Mr[10] = _tmp126;
    _blk_Mr[11] = _tmp141;
    _blk_Mr[12] = _tmp102 + _tmp104 + _tmp122 + _tmp85 + _tmp90 + _tmp92 + _tmp94;
    _blk_Mr[13] = _tmp146;
    _blk_Mr[14] = _tmp147;
    _blk_Mr[15] = _tmp138;
    _blk_Mr[16] = _tmp143;
    _blk_Mr[17] = _tmp146;
    _blk_Mr[18] = I1_yy + 2*_tmp102 + _tmp148 + _tmp87;
    _blk_Mr[19] = _tmp149;
    _blk_Mr[20] = _tmp133;
    _blk_Mr[21] = _tmp144;
    _blk_Mr[22] = _tmp147;
    _blk_Mr[23] = _tmp149;
    _blk_Mr[24] = _tmp148;
    double _blk_Vr[5] = {0.0};
    _blk_Vr[0] = _tmp112*(-_tmp154 - _tmp155*_tmp156 - _tmp157*_tmp167 - _tmp167*_tmp169 - _tmp170*_tmp175 - 2*_tmp175*_tmp187 + 2*_tmp175*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp185*_tmp189 + 2*_tmp185*_tmp4*r*th3_dot*theta_r_dot + 2*_tmp185*th1_dot*th3_dot - _tmp190*(_tmp166 + _tmp174 - _tmp192 + _tmp193) - 2*_tmp197*_tmp199 + 2*_tmp197*_tmp4*r*th2_dot*theta_r_dot + 2*_tmp197*th1_dot*th2_dot);
    _blk_Vr[1] = _tmp112*(-_tmp154 - _tmp156*_tmp200 - _tmp157*_tmp203 - _tmp169*_tmp203 - _tmp170*_tmp205 - 2*_tmp187*_tmp205 - _tmp190*(_tmp192 - _tmp193 + _tmp202 + _tmp204) + 2*_tmp205*_tmp4*r*th1_dot*theta_l_dot - 2*_tmp207*_tmp208 - 2*_tmp207*_tmp209 + 2*_tmp207*_tmp4*r*th3_dot*theta_l_dot - 2*_tmp210*_tmp211 - 2*_tmp210*_tmp212 + 2*_tmp210*_tmp4*r*th2_dot*theta_l_dot);
    _blk_Vr[2] = _tmp150*_tmp215*(-_tmp100*_tmp43*_tmp60 + _tmp134*_tmp177*lc2*m2 - _tmp43*_tmp49 - _tmp44*m2)*nhgen_sin(th1) + _tmp157*_tmp214 + _tmp169*_tmp214 - _tmp175*_tmp220 + _tmp189*_tmp217 + _tmp190*(I1_yz*_tmp134 - _tmp191 - _tmp213) + _tmp199*_tmp218 + _tmp205*_tmp221 - _tmp208*_tmp217 - _tmp209*_tmp217 - _tmp211*_tmp218 - _tmp212*_tmp218;
    _blk_Vr[3] = (1.0/4.0)*_tmp155*_tmp210*_tmp4*_tmp53 - _tmp157*_tmp178 - _tmp169*_tmp178 + (1.0/2.0)*_tmp170*_tmp218 + (1.0/4.0)*_tmp197*_tmp200*_tmp4*_tmp53 - _tmp215*(_tmp218 + _tmp223*_tmp47 - _tmp223*_tmp56 + _tmp225) - _tmp218*_tmp222 + _tmp218*_tmp4*r*th1_dot*theta_r_dot;
    _blk_Vr[4] = _tmp178*_tmp190 + _tmp185*_tmp220 + _tmp187*_tmp217 + _tmp207*_tmp221 - _tmp215*(_tmp217 + _tmp225) - _tmp217*_tmp222 + _tmp217*_tmp226;
    double _blk_Jdv[5] = {0.0};
    _blk_Jdv[0] = _tmp229;
    _blk_Jdv[1] = _tmp230;
    _blk_Jdv[2] = _tmp229 + _tmp234*_tmp28 + _tmp236*_tmp27 + _tmp238*_tmp30 + _tmp239*_tmp29;
    _blk_Jdv[3] = _tmp13*_tmp236 + _tmp18*_tmp234 + _tmp22*_tmp239 + _tmp230 + _tmp238*_tmp25;
    _blk_Jdv[4] = -_tmp129*l2*(_tmp157 + _tmp169 + _tmp190) - _tmp134*_tmp190*l1;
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
    /* Total ops: 726 */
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
    1, {5, 1}, 5, 726,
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
