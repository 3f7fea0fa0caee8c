// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/tractor_trailer.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:b40d3215336e681928fea31be6833b89677bc34bba17f902033741697ec04b75
// content:  sha256:dcd95c400ff022525c50b1624f5b38b2ceccd1a14714b8d5bead483cf995b88c
/* Differential-drive tractor with one on-axle-hitched passive trailer: C99 kernels.
 *
 * Source: worked example of docs/adding-a-robot.md (not a paper model).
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
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (8) */
    const double _tmp0 = m0 + m1;
    const double _tmp1 = d0*m0;
    const double _tmp2 = -_tmp1*nhgen_sin(theta0);
    const double _tmp3 = d1 - e1;
    const double _tmp7 = _tmp3*m1;
    const double _tmp4 = _tmp7*nhgen_sin(theta1);
    const double _tmp5 = _tmp1*nhgen_cos(theta0);
    const double _tmp6 = -_tmp7*nhgen_cos(theta1);
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp2;
    _blk_out[3] = _tmp4;
    _blk_out[5] = _tmp0;
    _blk_out[6] = _tmp5;
    _blk_out[7] = _tmp6;
    _blk_out[8] = _tmp2;
    _blk_out[9] = _tmp5;
    _blk_out[10] = J0 + (d0*d0)*m0;
    _blk_out[12] = _tmp4;
    _blk_out[13] = _tmp6;
    _blk_out[15] = J1 + m1*(d1*(d1 - 2*e1) + (e1*e1));
    /* Total ops: 24 */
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

void tractor_trailer_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void tractor_trailer_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 4, out);
}

void tractor_trailer_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {4, 4}, 16, 24,
};

const nhgen_kernel_meta *tractor_trailer_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double theta0_dot = _qd[2 * _ld];
    const double theta1_dot = _qd[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (4) */
    const double _tmp1 = (theta1_dot*theta1_dot);
    const double _tmp2 = d1 - e1;
    const double _tmp3 = _tmp1*_tmp2*m1;
    const double _tmp4 = d0*m0*(theta0_dot*theta0_dot);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp3*nhgen_cos(theta1) - _tmp4*nhgen_cos(theta0);
    _blk_out[1] = _tmp3*nhgen_sin(theta1) - _tmp4*nhgen_sin(theta0);
    /* Total ops: 17 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void tractor_trailer_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void tractor_trailer_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 4, in + 8, out);
}

void tractor_trailer_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_qd[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"qd", 4, "x0_dot,y0_dot,theta0_dot,theta1_dot", "generalized velocities"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {4, 1}, 4, 17,
};

const nhgen_kernel_meta *tractor_trailer_bias_meta(void)
{
    return &bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * input_matrix: input matrix E(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_input_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double theta0 = _q[2 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = nhgen_cos(theta0);
    _blk_out[2] = nhgen_sin(theta0);
    _blk_out[5] = 1;
    /* Total ops: 2 */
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

void tractor_trailer_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void tractor_trailer_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 4, out);
}

void tractor_trailer_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {4, 2}, 8, 2,
};

const nhgen_kernel_meta *tractor_trailer_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_matrix: constraint matrix A(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = -nhgen_sin(theta0);
    _blk_out[1] = nhgen_cos(theta0);
    _blk_out[4] = -nhgen_sin(theta1);
    _blk_out[5] = nhgen_cos(theta1);
    _blk_out[7] = -d1;
    /* Total ops: 7 */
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

void tractor_trailer_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void tractor_trailer_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 4, out);
}

void tractor_trailer_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_matrix_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {2, 4}, 8, 7,
};

const nhgen_kernel_meta *tractor_trailer_constraint_matrix_meta(void)
{
    return &constraint_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_residual: constraint residual A(q) q'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_residual(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double x0_dot = _qd[0 * _ld];
    const double y0_dot = _qd[1 * _ld];
    const double theta1_dot = _qd[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -x0_dot*nhgen_sin(theta0) + y0_dot*nhgen_cos(theta0);
    _blk_out[1] = -d1*theta1_dot - x0_dot*nhgen_sin(theta1) + y0_dot*nhgen_cos(theta1);
    /* Total ops: 12 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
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

void tractor_trailer_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void tractor_trailer_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 4, in + 8, out);
}

void tractor_trailer_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_qd[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_residual(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_residual_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"qd", 4, "x0_dot,y0_dot,theta0_dot,theta1_dot", "generalized velocities"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {2, 1}, 2, 12,
};

const nhgen_kernel_meta *tractor_trailer_constraint_residual_meta(void)
{
    return &constraint_residual_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = nhgen_cos(theta0);
    _blk_out[2] = nhgen_sin(theta0);
    _blk_out[5] = 1;
    _blk_out[6] = nhgen_sin(theta0 - theta1)/d1;
    /* Total ops: 5 */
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

void tractor_trailer_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void tractor_trailer_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 4, out);
}

void tractor_trailer_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {4, 2}, 8, 5,
};

const nhgen_kernel_meta *tractor_trailer_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (2) */
    const double _tmp1 = (1.0/(d1*d1));
    const double _tmp2 = _tmp1*(J1 + (e1*e1)*m1);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = (1.0/2.0)*_tmp2 + m0 + (1.0/2.0)*m1 + (1.0/2.0)*(-_tmp2 + m1)*nhgen_cos(2*theta0 - 2*theta1);
    _blk_out[3] = J0 + (d0*d0)*m0;
    /* Total ops: 21 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void tractor_trailer_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void tractor_trailer_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 4, out);
}

void tractor_trailer_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {2, 2}, 4, 21,
};

const nhgen_kernel_meta *tractor_trailer_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = d0*m0;
    const double _tmp1 = (1.0/(d1*d1));
    const double _tmp2 = _tmp1*(J1 + (e1*e1)*m1) - m1;
    const double _tmp3 = v*w;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp0*(w*w) + (1.0/4.0)*_tmp2*(2*_tmp3*nhgen_sin(2*theta0 - 2*theta1) + (v*v)*(-nhgen_cos(theta0 - theta1) + nhgen_cos(3*theta0 - 3*theta1))/d1);
    _blk_out[1] = _tmp0*_tmp3;
    /* Total ops: 32 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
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

void tractor_trailer_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void tractor_trailer_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {2, 1}, 2, 32,
};

const nhgen_kernel_meta *tractor_trailer_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = (1.0/(d1*d1));
    const double _tmp1 = _tmp0*(J1 + (e1*e1)*m1);
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/4.0)*(v*v)*(_tmp1 + 2*m0 + m1 + (-_tmp1 + m1)*nhgen_cos(2*theta0 - 2*theta1)) + (1.0/2.0)*(w*w)*(J0 + (d0*d0)*m0);
    /* Total ops: 26 */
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

void tractor_trailer_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void tractor_trailer_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 26,
};

const nhgen_kernel_meta *tractor_trailer_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (8) */
    const double _tmp0 = (1.0/d1);
    const double _tmp1 = theta0 - theta1;
    const double _tmp3 = (1.0/(d1*d1));
    const double _tmp6 = 2*theta0 - 2*theta1;
    const double _tmp8 = _tmp3*(J1 + (e1*e1)*m1);
    const double _tmp7 = _tmp8 - m1;
    const double _tmp9 = _tmp0*v;
    const double _tmp10 = d0*m0;
    /* Outputs */
    double _blk_qdot[4] = {0.0};
    _blk_qdot[0] = v*nhgen_cos(theta0);
    _blk_qdot[1] = v*nhgen_sin(theta0);
    _blk_qdot[2] = w;
    _blk_qdot[3] = _tmp9*nhgen_sin(_tmp1);
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = -1.0/2.0*_tmp7*nhgen_cos(_tmp6) + (1.0/2.0)*_tmp8 + m0 + (1.0/2.0)*m1;
    _blk_Mr[3] = J0 + (d0*d0)*m0;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp10*(w*w) + (1.0/4.0)*_tmp7*v*(_tmp9*(-nhgen_cos(_tmp1) + nhgen_cos(3*theta0 - 3*theta1)) + 2*w*nhgen_sin(_tmp6));
    _blk_Vr[1] = _tmp10*v*w;
    double _blk_rhs[2];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    double _blk_etad[2];
    /* _etad = _Mr^-1 _rhs (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Mr[0];
        const double _a0_1 = _blk_Mr[1];
        const double _a1_0 = _blk_Mr[2];
        const double _a1_1 = _blk_Mr[3];
        const double _b0_0 = _blk_rhs[0];
        const double _b1_0 = _blk_rhs[1];
        const double _det = _a0_0*_a1_1 - _a0_1*_a1_0;
        const double _inv = 1.0/_det;
        _blk_etad[0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0);
        _blk_etad[1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_b1_0;
    }
    double _blk_out[6];
    _blk_out[0] = _blk_qdot[0];
    _blk_out[1] = _blk_qdot[1];
    _blk_out[2] = _blk_qdot[2];
    _blk_out[3] = _blk_qdot[3];
    _blk_out[4] = _blk_etad[0];
    _blk_out[5] = _blk_etad[1];
    /* Total ops: 50 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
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

void tractor_trailer_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void tractor_trailer_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 4, in + 6, in + 8, out);
}

void tractor_trailer_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_tau[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = tau[i * tau_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"tau", 2, "f,tau", "input torques / forces"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]", 4, forward_dynamics_args_,
    1, {6, 1}, 6, 50,
};

const nhgen_kernel_meta *tractor_trailer_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' (paper 000 eq. 12)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (5) */
    const double _tmp1 = (1.0/(d1*d1));
    const double _tmp4 = 2*theta0 - 2*theta1;
    const double _tmp6 = _tmp1*(J1 + (e1*e1)*m1);
    const double _tmp5 = _tmp6 - m1;
    const double _tmp7 = d0*m0;
    /* Outputs */
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = -1.0/2.0*_tmp5*nhgen_cos(_tmp4) + (1.0/2.0)*_tmp6 + m0 + (1.0/2.0)*m1;
    _blk_Mr[3] = J0 + (d0*d0)*m0;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = (1.0/4.0)*_tmp5*v*(2*w*nhgen_sin(_tmp4) + v*(-nhgen_cos(theta0 - theta1) + nhgen_cos(3*theta0 - 3*theta1))/d1) - _tmp7*(w*w);
    _blk_Vr[1] = _tmp7*v*w;
    double _blk_Mu[2];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld];
    _blk_Mu[1] = _blk_Mr[2]*_u[0 * _ld] + _blk_Mr[3]*_u[1 * _ld];
    double _blk_out[2];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    /* Total ops: 43 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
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

void tractor_trailer_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void tractor_trailer_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 4, in + 6, in + 8, out);
}

void tractor_trailer_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_u[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_u[j * NHGEN_LANES + (ptrdiff_t)l] = u[i * u_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"u", 2, "u1,u2", "commanded speed accelerations eta'"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' (paper 000 eq. 12)", 4, linearizing_torque_args_,
    1, {2, 1}, 2, 43,
};

const nhgen_kernel_meta *tractor_trailer_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_output: point $L$ ahead of the tractor axle: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta0 = _q[2 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double L = _p[7 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_cos(theta0);
    const double _tmp1 = L*_tmp0;
    const double _tmp2 = nhgen_sin(theta0);
    const double _tmp3 = L*_tmp2;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp1 + x0;
    _blk_out[1] = _tmp3 + y0;
    _blk_out[2] = _tmp0*v - _tmp3*w;
    _blk_out[3] = _tmp1*w + _tmp2*v;
    /* Total ops: 12 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_output(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_output(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_output(q, eta, p, out);
}

void tractor_trailer_lookahead_output_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_output(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_output_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_output_meta_ = {
    "lookahead_output", "point $L$ ahead of the tractor axle: outputs and derivatives below r", 3, lookahead_output_args_,
    1, {4, 1}, 4, 12,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_output_meta(void)
{
    return &lookahead_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_decoupling: decoupling matrix Phi (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta0 = _q[2 * _ld];
    const double L = _p[7 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = nhgen_cos(theta0);
    const double _tmp1 = nhgen_sin(theta0);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = -L*_tmp1;
    _blk_out[2] = _tmp1;
    _blk_out[3] = L*_tmp0;
    /* Total ops: 5 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_decoupling(q, eta, p, out);
}

void tractor_trailer_lookahead_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_decoupling(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_decoupling_meta_ = {
    "lookahead_decoupling", "decoupling matrix Phi (lookahead)", 3, lookahead_decoupling_args_,
    2, {2, 2}, 4, 5,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_decoupling_meta(void)
{
    return &lookahead_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_drift: drift of y^(r) = drift + Phi u (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double L = _p[7 * _ld];
    /* Intermediate terms (3) */
    const double _tmp0 = nhgen_sin(theta0);
    const double _tmp1 = nhgen_cos(theta0);
    const double _tmp2 = L*w;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -w*(_tmp0*v + _tmp1*_tmp2);
    _blk_out[1] = w*(-_tmp0*_tmp2 + _tmp1*v);
    /* Total ops: 12 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_drift(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_drift(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_drift(q, eta, p, out);
}

void tractor_trailer_lookahead_drift_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_drift(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_drift_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_drift_meta_ = {
    "lookahead_drift", "drift of y^(r) = drift + Phi u (lookahead)", 3, lookahead_drift_args_,
    1, {2, 1}, 2, 12,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_drift_meta(void)
{
    return &lookahead_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_det_decoupling: det Phi (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_det_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    const double L = _p[7 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = L;
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_det_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_det_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_decoupling(q, eta, p, out);
}

void tractor_trailer_lookahead_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_decoupling(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_decoupling_meta_ = {
    "lookahead_det_decoupling", "det Phi (lookahead)", 3, lookahead_det_decoupling_args_,
    0, {1, 1}, 1, 0,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_det_decoupling_meta(void)
{
    return &lookahead_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_det_factors: factors of det Phi (lookahead), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_det_factors(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    const double L = _p[7 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = L;
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_det_factors(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_det_factors(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_factors(q, eta, p, out);
}

void tractor_trailer_lookahead_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_factors(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_factors_meta_ = {
    "lookahead_det_factors", "factors of det Phi (lookahead), ordered as the manifest's singular_set", 3, lookahead_det_factors_args_,
    1, {1, 1}, 1, 0,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_det_factors_meta(void)
{
    return &lookahead_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_det_factors_D_q: Jacobian of the det Phi factors (lookahead) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_det_factors_D_q(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    (void)_eta;
    (void)_p;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[4] = {0.0};
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_lookahead_det_factors_D_q(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_det_factors_D_q(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_factors_D_q(q, eta, p, out);
}

void tractor_trailer_lookahead_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_factors_D_q(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_lookahead_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_factors_D_q_meta_ = {
    "lookahead_det_factors_D_q", "Jacobian of the det Phi factors (lookahead) with respect to q", 3, lookahead_det_factors_D_q_args_,
    2, {1, 4}, 4, 0,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_det_factors_D_q_meta(void)
{
    return &lookahead_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    const double L = _p[7 * _ld];
    /* Intermediate terms (11) */
    const double _tmp0 = nhgen_cos(theta0);
    const double _tmp1 = nhgen_sin(theta0);
    const double _tmp5 = (w*w);
    const double _tmp7 = (1.0/(d1*d1));
    const double _tmp10 = 2*theta0 - 2*theta1;
    const double _tmp12 = _tmp7*(J1 + (e1*e1)*m1);
    const double _tmp11 = _tmp12 - m1;
    const double _tmp13 = L*_tmp1;
    const double _tmp14 = L*_tmp0;
    const double _tmp17 = v*w;
    const double _tmp16 = d0*m0;
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp0;
    _blk_Phi[1] = -_tmp13;
    _blk_Phi[2] = _tmp1;
    _blk_Phi[3] = _tmp14;
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = -_tmp1*_tmp17 - _tmp14*_tmp5;
    _blk_drift[1] = _tmp0*_tmp17 - _tmp13*_tmp5;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = -1.0/2.0*_tmp11*nhgen_cos(_tmp10) + (1.0/2.0)*_tmp12 + m0 + (1.0/2.0)*m1;
    _blk_Mr[3] = J0 + (d0*d0)*m0;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = (1.0/4.0)*_tmp11*v*(2*w*nhgen_sin(_tmp10) + v*(-nhgen_cos(theta0 - theta1) + nhgen_cos(3*theta0 - 3*theta1))/d1) - _tmp16*_tmp5;
    _blk_Vr[1] = _tmp16*_tmp17;
    double _blk_e[2];
    _blk_e[0] = _v[0 * _ld] - _blk_drift[0];
    _blk_e[1] = _v[1 * _ld] - _blk_drift[1];
    double _blk_uu[2];
    /* _uu = _Phi^-1 _e (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Phi[0];
        const double _a0_1 = _blk_Phi[1];
        const double _a1_0 = _blk_Phi[2];
        const double _a1_1 = _blk_Phi[3];
        const double _b0_0 = _blk_e[0];
        const double _b1_0 = _blk_e[1];
        const double _det = _a0_0*_a1_1 - _a0_1*_a1_0;
        const double _inv = 1.0/_det;
        _blk_uu[0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0);
        _blk_uu[1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_b1_0;
    }
    double _blk_Mu[2];
    _blk_Mu[0] = _blk_Mr[0]*_blk_uu[0] + _blk_Mr[1]*_blk_uu[1];
    _blk_Mu[1] = _blk_Mr[2]*_blk_uu[0] + _blk_Mr[3]*_blk_uu[1];
    double _blk_out[2];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    /* Total ops: 55 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_lookahead_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    eval_lookahead_linearizing_torque(q, eta, v, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_lookahead_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_lookahead_linearizing_torque(q + l, eta + l, v + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_lookahead_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_lookahead_linearizing_torque(q, eta, v, p, out);
}

void tractor_trailer_lookahead_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_linearizing_torque(in + 0, in + 4, in + 6, in + 8, out);
}

void tractor_trailer_lookahead_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_v[j * NHGEN_LANES + (ptrdiff_t)l] = v[i * v_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_linearizing_torque(b_q, b_eta, b_v, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_linearizing_torque_meta_ = {
    "lookahead_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead)", 4, lookahead_linearizing_torque_args_,
    1, {2, 1}, 2, 55,
};

const nhgen_kernel_meta *tractor_trailer_lookahead_linearizing_torque_meta(void)
{
    return &lookahead_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_output: trailer and tractor headings: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = theta1;
    _blk_out[1] = theta0;
    _blk_out[2] = v*nhgen_sin(theta0 - theta1)/d1;
    _blk_out[3] = w;
    /* Total ops: 4 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_output(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_output(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_output(q, eta, p, out);
}

void tractor_trailer_headings_output_packed(const double *restrict in, double *restrict out)
{
    one_headings_output(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_output_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_output_meta_ = {
    "headings_output", "trailer and tractor headings: outputs and derivatives below r", 3, headings_output_args_,
    1, {4, 1}, 4, 4,
};

const nhgen_kernel_meta *tractor_trailer_headings_output_meta(void)
{
    return &headings_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_decoupling: decoupling matrix Phi (headings)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = nhgen_sin(theta0 - theta1)/d1;
    _blk_out[3] = 1;
    /* Total ops: 3 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_decoupling(q, eta, p, out);
}

void tractor_trailer_headings_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_headings_decoupling(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_decoupling_meta_ = {
    "headings_decoupling", "decoupling matrix Phi (headings)", 3, headings_decoupling_args_,
    2, {2, 2}, 4, 3,
};

const nhgen_kernel_meta *tractor_trailer_headings_decoupling_meta(void)
{
    return &headings_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_drift: drift of y^(r) = drift + Phi u (headings)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = v*w*nhgen_cos(theta0 - theta1)/d1 - 1.0/2.0*(v*v)*nhgen_sin(2*theta0 - 2*theta1)/(d1*d1);
    /* Total ops: 15 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_drift(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_drift(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_drift(q, eta, p, out);
}

void tractor_trailer_headings_drift_packed(const double *restrict in, double *restrict out)
{
    one_headings_drift(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_drift_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_drift_meta_ = {
    "headings_drift", "drift of y^(r) = drift + Phi u (headings)", 3, headings_drift_args_,
    1, {2, 1}, 2, 15,
};

const nhgen_kernel_meta *tractor_trailer_headings_drift_meta(void)
{
    return &headings_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_det_decoupling: det Phi (headings)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_det_decoupling(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = nhgen_sin(theta0 - theta1)/d1;
    /* Total ops: 3 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_det_decoupling(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_det_decoupling(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_det_decoupling(q, eta, p, out);
}

void tractor_trailer_headings_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_headings_det_decoupling(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_det_decoupling_meta_ = {
    "headings_det_decoupling", "det Phi (headings)", 3, headings_det_decoupling_args_,
    0, {1, 1}, 1, 3,
};

const nhgen_kernel_meta *tractor_trailer_headings_det_decoupling_meta(void)
{
    return &headings_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_det_factors: factors of det Phi (headings), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_det_factors(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double d1 = _p[5 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = nhgen_sin(theta0 - theta1);
    _blk_out[1] = d1;
    /* Total ops: 2 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_det_factors(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_det_factors(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_det_factors(q, eta, p, out);
}

void tractor_trailer_headings_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_headings_det_factors(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_det_factors_meta_ = {
    "headings_det_factors", "factors of det Phi (headings), ordered as the manifest's singular_set", 3, headings_det_factors_args_,
    1, {2, 1}, 2, 2,
};

const nhgen_kernel_meta *tractor_trailer_headings_det_factors_meta(void)
{
    return &headings_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_det_factors_D_q: Jacobian of the det Phi factors (headings) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_det_factors_D_q(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    (void)_p;
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = nhgen_cos(theta0 - theta1);
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[2] = _tmp0;
    _blk_out[3] = -_tmp0;
    /* Total ops: 3 */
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
static void one_headings_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_headings_det_factors_D_q(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_det_factors_D_q(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_headings_det_factors_D_q(q, eta, p, out);
}

void tractor_trailer_headings_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_headings_det_factors_D_q(in + 0, in + 4, in + 6, out);
}

void tractor_trailer_headings_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_det_factors_D_q_meta_ = {
    "headings_det_factors_D_q", "Jacobian of the det Phi factors (headings) with respect to q", 3, headings_det_factors_D_q_args_,
    2, {2, 4}, 8, 3,
};

const nhgen_kernel_meta *tractor_trailer_headings_det_factors_D_q_meta(void)
{
    return &headings_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * headings_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (headings)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_headings_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta0 = _q[2 * _ld];
    const double theta1 = _q[3 * _ld];
    const double v = _eta[0 * _ld];
    const double w = _eta[1 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double d0 = _p[2 * _ld];
    const double m1 = _p[3 * _ld];
    const double J1 = _p[4 * _ld];
    const double d1 = _p[5 * _ld];
    const double e1 = _p[6 * _ld];
    /* Intermediate terms (11) */
    const double _tmp0 = (1.0/d1);
    const double _tmp1 = theta0 - theta1;
    const double _tmp2 = nhgen_cos(_tmp1);
    const double _tmp4 = (1.0/(d1*d1));
    const double _tmp5 = (v*v);
    const double _tmp6 = 2*theta0 - 2*theta1;
    const double _tmp12 = _tmp4*(J1 + (e1*e1)*m1);
    const double _tmp11 = _tmp12 - m1;
    const double _tmp13 = v*w;
    const double _tmp14 = nhgen_sin(_tmp6);
    const double _tmp15 = d0*m0;
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp0*nhgen_sin(_tmp1);
    _blk_Phi[3] = 1;
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = _tmp0*_tmp13*_tmp2 - 1.0/2.0*_tmp14*_tmp4*_tmp5;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = -1.0/2.0*_tmp11*nhgen_cos(_tmp6) + (1.0/2.0)*_tmp12 + m0 + (1.0/2.0)*m1;
    _blk_Mr[3] = J0 + (d0*d0)*m0;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = (1.0/4.0)*_tmp11*(_tmp0*_tmp5*(-_tmp2 + nhgen_cos(3*theta0 - 3*theta1)) + 2*_tmp13*_tmp14) - _tmp15*(w*w);
    _blk_Vr[1] = _tmp13*_tmp15;
    double _blk_e[2];
    _blk_e[0] = _v[0 * _ld] - _blk_drift[0];
    _blk_e[1] = _v[1 * _ld] - _blk_drift[1];
    double _blk_uu[2];
    /* _uu = _Phi^-1 _e (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Phi[0];
        const double _a0_1 = _blk_Phi[1];
        const double _a1_0 = _blk_Phi[2];
        const double _a1_1 = _blk_Phi[3];
        const double _b0_0 = _blk_e[0];
        const double _b1_0 = _blk_e[1];
        const double _det = _a0_0*_a1_1 - _a0_1*_a1_0;
        const double _inv = 1.0/_det;
        _blk_uu[0] = _inv*(-_a0_1*_b1_0 + _a1_1*_b0_0);
        _blk_uu[1] = _inv*(_a0_0*_b1_0 - _a1_0*_b0_0);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_b1_0;
    }
    double _blk_Mu[2];
    _blk_Mu[0] = _blk_Mr[0]*_blk_uu[0] + _blk_Mr[1]*_blk_uu[1];
    _blk_Mu[1] = _blk_Mr[2]*_blk_uu[0] + _blk_Mr[3]*_blk_uu[1];
    double _blk_out[2];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    /* Total ops: 52 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_headings_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    eval_headings_linearizing_torque(q, eta, v, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_headings_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_headings_linearizing_torque(q + l, eta + l, v + l, p + l, out + l, NHGEN_LANES);
}

void tractor_trailer_headings_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_headings_linearizing_torque(q, eta, v, p, out);
}

void tractor_trailer_headings_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_headings_linearizing_torque(in + 0, in + 4, in + 6, in + 8, out);
}

void tractor_trailer_headings_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_p[8 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_v[j * NHGEN_LANES + (ptrdiff_t)l] = v[i * v_stride + j];
            for (ptrdiff_t j = 0; j < 8; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_headings_linearizing_torque(b_q, b_eta, b_v, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta headings_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta0,theta1", "generalized coordinates"},
    {"eta", 2, "v,w", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"p", 8, "m0,J0,d0,m1,J1,d1,e1,L", "model parameters"},
};

static const nhgen_kernel_meta headings_linearizing_torque_meta_ = {
    "headings_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (headings)", 4, headings_linearizing_torque_args_,
    1, {2, 1}, 2, 52,
};

const nhgen_kernel_meta *tractor_trailer_headings_linearizing_torque_meta(void)
{
    return &headings_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[TRACTOR_TRAILER_N_KERNELS] = {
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
    &lookahead_output_meta_,
    &lookahead_decoupling_meta_,
    &lookahead_drift_meta_,
    &lookahead_det_decoupling_meta_,
    &lookahead_det_factors_meta_,
    &lookahead_det_factors_D_q_meta_,
    &lookahead_linearizing_torque_meta_,
    &headings_output_meta_,
    &headings_decoupling_meta_,
    &headings_drift_meta_,
    &headings_det_decoupling_meta_,
    &headings_det_factors_meta_,
    &headings_det_factors_D_q_meta_,
    &headings_linearizing_torque_meta_,
};

const nhgen_kernel_meta *tractor_trailer_kernel_meta(size_t i)
{
    return i < TRACTOR_TRAILER_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[TRACTOR_TRAILER_NP] = {
    10.0, /* m0 [kg] */
    0.5, /* J0 [kg m^2] */
    0.1, /* d0 [m] */
    5.0, /* m1 [kg] */
    0.4, /* J1 [kg m^2] */
    0.8, /* d1 [m] */
    0.4, /* e1 [m] */
    0.3, /* L [m] */
};

static const nhgen_model_meta model_meta_ = {
    "tractor_trailer", TRACTOR_TRAILER_NQ, TRACTOR_TRAILER_NETA, TRACTOR_TRAILER_NTAU, TRACTOR_TRAILER_NP, TRACTOR_TRAILER_N_KERNELS,
    "x0,y0,theta0,theta1",
    "v,w",
    "f,tau",
    "m0,J0,d0,m1,J1,d1,e1,L",
    defaults_,
};

const nhgen_model_meta *tractor_trailer_model_meta(void)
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
    enum { NX = TRACTOR_TRAILER_NX * 1, Q = TRACTOR_TRAILER_NQ * 1 };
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
    enum { NX = TRACTOR_TRAILER_NX * NHGEN_LANES, Q = TRACTOR_TRAILER_NQ * NHGEN_LANES };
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

size_t tractor_trailer_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[TRACTOR_TRAILER_NX];
    for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NETA; ++j)
        x[TRACTOR_TRAILER_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, TRACTOR_TRAILER_NX))
            return k;
        for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NX; ++j)
            out[(ptrdiff_t)k * TRACTOR_TRAILER_NX + j] = x[j];
    }
    return nsteps;
}

void tractor_trailer_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[TRACTOR_TRAILER_NX * NHGEN_LANES], b_tau[TRACTOR_TRAILER_NTAU * NHGEN_LANES];
    double b_p[TRACTOR_TRAILER_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < TRACTOR_TRAILER_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < TRACTOR_TRAILER_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * TRACTOR_TRAILER_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < TRACTOR_TRAILER_NX; ++j)
                x_final[(i0 + l) * TRACTOR_TRAILER_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}
