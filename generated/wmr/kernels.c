// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/wmr.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:173d3c8f099a94a7c89ef990137f570bf35d8457c397c26c49ef4b853e2e1c0e
// content:  sha256:6db32502f75cef1d8871da66b4a413bfaef78cb3774c6e0f3f15dfa3e2e669fb
/* Differential-drive platform (Sarkar-Yun-Kumar), paper 000: C99 kernels.
 *
 * Source: paper 000 (dynamic path following with a temporary path generator), eq. (1)-(31).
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
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp16 = 2*m_w;
    const double _tmp1 = _tmp16 + m_c;
    const double _tmp7 = (r*r);
    const double _tmp9 = (1.0/(b*b));
    const double _tmp17 = (1.0/4.0)*_tmp7*(_tmp16 + _tmp9*(I_c + 2*I_m + (d*d)*m_c));
    const double _tmp14 = I_w + _tmp17;
    const double _tmp18 = (1.0/2.0)*d*m_c*r/b;
    const double _tmp19 = _tmp18*nhgen_sin(phi);
    const double _tmp21 = _tmp18*nhgen_cos(phi);
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[0] = _tmp1;
    _blk_out[2] = -_tmp19;
    _blk_out[3] = _tmp19;
    _blk_out[5] = _tmp1;
    _blk_out[6] = _tmp21;
    _blk_out[7] = -_tmp21;
    _blk_out[8] = -_tmp19;
    _blk_out[9] = _tmp21;
    _blk_out[10] = _tmp14;
    _blk_out[11] = -_tmp17;
    _blk_out[12] = _tmp19;
    _blk_out[13] = -_tmp21;
    _blk_out[14] = -_tmp17;
    _blk_out[15] = _tmp14;
    /* Total ops: 29 */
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

void wmr_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void wmr_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 4, out);
}

void wmr_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {4, 4}, 16, 29,
};

const nhgen_kernel_meta *wmr_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _qd[2 * _ld];
    const double theta_l_dot = _qd[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (1) */
    const double _tmp0 = (1.0/4.0)*d*m_c*(r*r)*(theta_l_dot*(-theta_l_dot + 2*theta_r_dot) - (theta_r_dot*theta_r_dot))/(b*b);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp0*nhgen_cos(phi);
    _blk_out[1] = _tmp0*nhgen_sin(phi);
    /* Total ops: 16 */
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

void wmr_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void wmr_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 4, in + 8, out);
}

void wmr_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_qd[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"qd", 4, "x0_dot,y0_dot,theta_r_dot,theta_l_dot", "generalized velocities"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {4, 1}, 4, 16,
};

const nhgen_kernel_meta *wmr_bias_meta(void)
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
    double _blk_out[8] = {0.0};
    _blk_out[4] = 1;
    _blk_out[7] = 1;
    /* Total ops: 0 */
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

void wmr_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void wmr_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 4, out);
}

void wmr_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {4, 2}, 8, 0,
};

const nhgen_kernel_meta *wmr_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_matrix: constraint matrix A(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (3) */
    const double _tmp0 = -nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = (1.0/2.0)*r;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = _tmp1;
    _blk_out[4] = -_tmp1;
    _blk_out[5] = _tmp0;
    _blk_out[6] = _tmp2;
    _blk_out[7] = _tmp2;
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

void wmr_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void wmr_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 4, out);
}

void wmr_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_matrix_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {2, 4}, 8, 5,
};

const nhgen_kernel_meta *wmr_constraint_matrix_meta(void)
{
    return &constraint_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_residual: constraint residual A(q) q'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_residual(const double *_q, const double *_qd, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double x0_dot = _qd[0 * _ld];
    const double y0_dot = _qd[1 * _ld];
    const double theta_r_dot = _qd[2 * _ld];
    const double theta_l_dot = _qd[3 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (3) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = (1.0/2.0)*r;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp0*x0_dot + _tmp1*y0_dot;
    _blk_out[1] = -_tmp0*y0_dot - _tmp1*x0_dot + _tmp2*(theta_l_dot + theta_r_dot);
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

void wmr_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void wmr_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 4, in + 8, out);
}

void wmr_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_qd[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_residual(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_residual_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"qd", 4, "x0_dot,y0_dot,theta_r_dot,theta_l_dot", "generalized velocities"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {2, 1}, 2, 12,
};

const nhgen_kernel_meta *wmr_constraint_residual_meta(void)
{
    return &constraint_residual_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (3) */
    const double _tmp0 = (1.0/2.0)*r;
    const double _tmp1 = _tmp0*nhgen_cos(phi);
    const double _tmp2 = _tmp0*nhgen_sin(phi);
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = _tmp1;
    _blk_out[1] = _tmp1;
    _blk_out[2] = _tmp2;
    _blk_out[3] = _tmp2;
    _blk_out[4] = 1;
    _blk_out[7] = 1;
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

void wmr_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void wmr_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 4, out);
}

void wmr_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {4, 2}, 8, 5,
};

const nhgen_kernel_meta *wmr_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (6) */
    const double _tmp0 = (r*r);
    const double _tmp3 = (1.0/(b*b));
    const double _tmp9 = _tmp3*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp10 = (1.0/4.0)*_tmp0;
    const double _tmp7 = I_w + _tmp10*(_tmp9 + m_c + 4*m_w);
    const double _tmp8 = _tmp10*(-_tmp9 + m_c);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp7;
    _blk_out[1] = _tmp8;
    _blk_out[2] = _tmp8;
    _blk_out[3] = _tmp7;
    /* Total ops: 17 */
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

void wmr_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void wmr_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 4, out);
}

void wmr_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {2, 2}, 4, 17,
};

const nhgen_kernel_meta *wmr_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (3) */
    const double _tmp0 = theta_l_dot - theta_r_dot;
    const double _tmp1 = (1.0/4.0)*d*m_c*(r*r*r)/(b*b);
    const double _tmp2 = _tmp0*_tmp1;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp2*theta_l_dot;
    _blk_out[1] = _tmp2*theta_r_dot;
    /* Total ops: 11 */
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

void wmr_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void wmr_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 4, in + 6, out);
}

void wmr_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {2, 1}, 2, 11,
};

const nhgen_kernel_meta *wmr_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = (r*r);
    const double _tmp1 = (1.0/(b*b));
    const double _tmp7 = _tmp1*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp6 = (1.0/2.0)*I_w + (1.0/8.0)*_tmp0*(_tmp7 + m_c + 4*m_w);
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/4.0)*_tmp0*theta_l_dot*theta_r_dot*(-_tmp7 + m_c) + _tmp6*((theta_l_dot*theta_l_dot) + (theta_r_dot*theta_r_dot));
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

void wmr_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void wmr_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 4, in + 6, out);
}

void wmr_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 26,
};

const nhgen_kernel_meta *wmr_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp3 = (r*r);
    const double _tmp6 = (1.0/(b*b));
    const double _tmp13 = _tmp6*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp14 = (1.0/4.0)*_tmp3;
    const double _tmp10 = I_w + _tmp14*(_tmp13 + m_c + 4*m_w);
    const double _tmp11 = _tmp14*(-_tmp13 + m_c);
    const double _tmp12 = theta_l_dot - theta_r_dot;
    const double _tmp15 = (1.0/2.0)*r*(theta_l_dot + theta_r_dot);
    const double _tmp16 = (1.0/4.0)*_tmp12*_tmp6*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_qdot[4] = {0.0};
    _blk_qdot[0] = _tmp15*nhgen_cos(phi);
    _blk_qdot[1] = _tmp15*nhgen_sin(phi);
    _blk_qdot[2] = theta_r_dot;
    _blk_qdot[3] = theta_l_dot;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp10;
    _blk_Mr[1] = _tmp11;
    _blk_Mr[2] = _tmp11;
    _blk_Mr[3] = _tmp10;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp16*theta_l_dot;
    _blk_Vr[1] = _tmp16*theta_r_dot;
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
    /* Total ops: 34 */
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

void wmr_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void wmr_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 4, in + 6, in + 8, out);
}

void wmr_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_tau[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 2, "tau_r,tau_l", "input torques / forces"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]", 4, forward_dynamics_args_,
    1, {6, 1}, 6, 34,
};

const nhgen_kernel_meta *wmr_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' (paper 000 eq. 12)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (8) */
    const double _tmp0 = (r*r);
    const double _tmp3 = (1.0/(b*b));
    const double _tmp10 = _tmp3*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp11 = (1.0/4.0)*_tmp0;
    const double _tmp7 = I_w + _tmp11*(_tmp10 + m_c + 4*m_w);
    const double _tmp8 = _tmp11*(-_tmp10 + m_c);
    const double _tmp9 = theta_l_dot - theta_r_dot;
    const double _tmp12 = (1.0/4.0)*_tmp3*_tmp9*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp7;
    _blk_Mr[1] = _tmp8;
    _blk_Mr[2] = _tmp8;
    _blk_Mr[3] = _tmp7;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp12*theta_l_dot;
    _blk_Vr[1] = _tmp12*theta_r_dot;
    double _blk_Mu[2];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld];
    _blk_Mu[1] = _blk_Mr[2]*_u[0 * _ld] + _blk_Mr[3]*_u[1 * _ld];
    double _blk_out[2];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    /* Total ops: 27 */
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

void wmr_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void wmr_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 4, in + 6, in + 8, out);
}

void wmr_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_u[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"u", 2, "u1,u2", "commanded speed accelerations eta'"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' (paper 000 eq. 12)", 4, linearizing_torque_args_,
    1, {2, 1}, 2, 27,
};

const nhgen_kernel_meta *wmr_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * observables: the model's observables and points (manifest observables), one flat vector
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_observables(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (5) */
    const double _tmp0 = (1.0/2.0)*r;
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = _tmp2*b;
    const double _tmp4 = _tmp1*b;
    /* Outputs */
    double _blk_out[14] = {0.0};
    _blk_out[0] = phi;
    _blk_out[1] = _tmp0*(theta_l_dot + theta_r_dot);
    _blk_out[2] = _tmp0*(-theta_l_dot + theta_r_dot)/b;
    _blk_out[3] = r;
    _blk_out[4] = b;
    _blk_out[5] = L;
    _blk_out[6] = x0;
    _blk_out[7] = y0;
    _blk_out[8] = L*_tmp1 + x0;
    _blk_out[9] = L*_tmp2 + y0;
    _blk_out[10] = _tmp3 + x0;
    _blk_out[11] = -_tmp4 + y0;
    _blk_out[12] = -_tmp3 + x0;
    _blk_out[13] = _tmp4 + y0;
    /* Total ops: 18 */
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

void wmr_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_observables(q, eta, p, out);
}

void wmr_observables_packed(const double *restrict in, double *restrict out)
{
    one_observables(in + 0, in + 4, in + 6, out);
}

void wmr_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[14 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_observables(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 14; ++j)
                out[(i0 + l) * 14 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta observables_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta observables_meta_ = {
    "observables", "the model's observables and points (manifest observables), one flat vector", 3, observables_args_,
    1, {14, 1}, 14, 18,
};

const nhgen_kernel_meta *wmr_observables_meta(void)
{
    return &observables_meta_;
}

/* ---------------------------------------------------------------------------------------
 * state_from_pose: [q; eta] of a planar pose and speed
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_state_from_pose(const double *_pose, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double pose_x = _pose[0 * _ld];
    const double pose_y = _pose[1 * _ld];
    const double pose_heading = _pose[2 * _ld];
    const double pose_speed = _pose[3 * _ld];
    const double pose_yaw_rate = _pose[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (5) */
    const double _tmp0 = (1.0/r);
    const double _tmp1 = _tmp0*b;
    const double _tmp2 = _tmp1*pose_heading;
    const double _tmp3 = _tmp1*pose_yaw_rate;
    const double _tmp4 = _tmp0*pose_speed;
    /* Outputs */
    double _blk_out[6] = {0.0};
    _blk_out[0] = pose_x;
    _blk_out[1] = pose_y;
    _blk_out[2] = _tmp2;
    _blk_out[3] = -_tmp2;
    _blk_out[4] = _tmp3 + _tmp4;
    _blk_out[5] = -_tmp3 + _tmp4;
    /* Total ops: 8 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
    _out[5 * _ld] = _blk_out[5];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_state_from_pose(const double *restrict pose, const double *restrict p, double *restrict out)
{
    eval_state_from_pose(pose, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_state_from_pose(const double *restrict pose, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_state_from_pose(pose + l, p + l, out + l, NHGEN_LANES);
}

void wmr_state_from_pose(const double *restrict pose, const double *restrict p, double *restrict out)
{
    one_state_from_pose(pose, p, out);
}

void wmr_state_from_pose_packed(const double *restrict in, double *restrict out)
{
    one_state_from_pose(in + 0, in + 5, out);
}

void wmr_state_from_pose_batch(size_t n, const double *restrict pose, ptrdiff_t pose_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_pose[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_pose[j * NHGEN_LANES + (ptrdiff_t)l] = pose[i * pose_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_state_from_pose(b_pose, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta state_from_pose_args_[] = {
    {"pose", 5, "pose_x,pose_y,pose_heading,pose_speed,pose_yaw_rate", "planar pose and speed: x, y, heading, forward speed, yaw rate"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta state_from_pose_meta_ = {
    "state_from_pose", "[q; eta] of a planar pose and speed", 2, state_from_pose_args_,
    1, {6, 1}, 6, 8,
};

const nhgen_kernel_meta *wmr_state_from_pose_meta(void)
{
    return &state_from_pose_meta_;
}

/* ---------------------------------------------------------------------------------------
 * heading_turn: dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_heading_turn(const double *_q, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_q;
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Intermediate terms (1) */
    const double _tmp0 = b/r;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[2] = _tmp0;
    _blk_out[3] = -_tmp0;
    /* Total ops: 2 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_heading_turn(const double *restrict q, const double *restrict p, double *restrict out)
{
    eval_heading_turn(q, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_heading_turn(const double *restrict q, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_heading_turn(q + l, p + l, out + l, NHGEN_LANES);
}

void wmr_heading_turn(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_heading_turn(q, p, out);
}

void wmr_heading_turn_packed(const double *restrict in, double *restrict out)
{
    one_heading_turn(in + 0, in + 4, out);
}

void wmr_heading_turn_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_heading_turn(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta heading_turn_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta heading_turn_meta_ = {
    "heading_turn", "dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading", 2, heading_turn_args_,
    1, {4, 1}, 4, 2,
};

const nhgen_kernel_meta *wmr_heading_turn_meta(void)
{
    return &heading_turn_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_output: the look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = L*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = L*_tmp2;
    const double _tmp4 = (1.0/2.0)*r;
    const double _tmp5 = _tmp4*(theta_l_dot + theta_r_dot);
    const double _tmp6 = theta_l_dot - theta_r_dot;
    const double _tmp7 = _tmp4/b;
    const double _tmp8 = _tmp6*_tmp7;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp1 + x0;
    _blk_out[1] = _tmp3 + y0;
    _blk_out[2] = _tmp0*_tmp5 + _tmp3*_tmp8;
    _blk_out[3] = -_tmp1*_tmp8 + _tmp2*_tmp5;
    /* Total ops: 18 */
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

void wmr_lookahead_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_output(q, eta, p, out);
}

void wmr_lookahead_output_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_output(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_output_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_output_meta_ = {
    "lookahead_output", "the look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r", 3, lookahead_output_args_,
    1, {4, 1}, 4, 18,
};

const nhgen_kernel_meta *wmr_lookahead_output_meta(void)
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
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp8 = (1.0/2.0)*r;
    const double _tmp9 = _tmp1*_tmp8;
    const double _tmp4 = L/b;
    const double _tmp5 = _tmp4*_tmp9;
    const double _tmp10 = _tmp0*_tmp8;
    const double _tmp7 = _tmp10*_tmp4;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp10 - _tmp5;
    _blk_out[1] = _tmp10 + _tmp5;
    _blk_out[2] = _tmp7 + _tmp9;
    _blk_out[3] = -_tmp7 + _tmp9;
    /* Total ops: 12 */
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

void wmr_lookahead_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_decoupling(q, eta, p, out);
}

void wmr_lookahead_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_decoupling(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_decoupling_meta_ = {
    "lookahead_decoupling", "decoupling matrix Phi (lookahead)", 3, lookahead_decoupling_args_,
    2, {2, 2}, 4, 12,
};

const nhgen_kernel_meta *wmr_lookahead_decoupling_meta(void)
{
    return &lookahead_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_drift: drift of y^(r) = drift + Phi u (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_drift(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp0 = (theta_l_dot*theta_l_dot);
    const double _tmp1 = (theta_r_dot*theta_r_dot);
    const double _tmp2 = _tmp0 - _tmp1;
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/4.0)*(r*r);
    const double _tmp5 = _tmp4/b;
    const double _tmp6 = nhgen_cos(phi);
    const double _tmp7 = L*_tmp4*(-_tmp0 - _tmp1 + 2*theta_l_dot*theta_r_dot)/(b*b);
    const double _tmp8 = _tmp2*_tmp5;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = _tmp3*_tmp8 + _tmp6*_tmp7;
    _blk_out[1] = _tmp3*_tmp7 - _tmp6*_tmp8;
    /* Total ops: 23 */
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

void wmr_lookahead_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_drift(q, eta, p, out);
}

void wmr_lookahead_drift_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_drift(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_drift_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_drift_meta_ = {
    "lookahead_drift", "drift of y^(r) = drift + Phi u (lookahead)", 3, lookahead_drift_args_,
    1, {2, 1}, 2, 23,
};

const nhgen_kernel_meta *wmr_lookahead_drift_meta(void)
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
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -1.0/2.0*L*(r*r)/b;
    /* Total ops: 5 */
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

void wmr_lookahead_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_decoupling(q, eta, p, out);
}

void wmr_lookahead_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_decoupling(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_decoupling_meta_ = {
    "lookahead_det_decoupling", "det Phi (lookahead)", 3, lookahead_det_decoupling_args_,
    0, {1, 1}, 1, 5,
};

const nhgen_kernel_meta *wmr_lookahead_det_decoupling_meta(void)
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
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = L;
    _blk_out[1] = r;
    _blk_out[2] = b;
    /* Total ops: 0 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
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

void wmr_lookahead_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_factors(q, eta, p, out);
}

void wmr_lookahead_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_factors(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_factors_meta_ = {
    "lookahead_det_factors", "factors of det Phi (lookahead), ordered as the manifest's singular_set", 3, lookahead_det_factors_args_,
    1, {3, 1}, 3, 0,
};

const nhgen_kernel_meta *wmr_lookahead_det_factors_meta(void)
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
    double _blk_out[12] = {0.0};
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

void wmr_lookahead_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_lookahead_det_factors_D_q(q, eta, p, out);
}

void wmr_lookahead_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_det_factors_D_q(in + 0, in + 4, in + 6, out);
}

void wmr_lookahead_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_det_factors_D_q_meta_ = {
    "lookahead_det_factors_D_q", "Jacobian of the det Phi factors (lookahead) with respect to q", 3, lookahead_det_factors_D_q_args_,
    2, {3, 4}, 12, 0,
};

const nhgen_kernel_meta *wmr_lookahead_det_factors_D_q_meta(void)
{
    return &lookahead_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * lookahead_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_lookahead_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (20) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp4 = (1.0/b);
    const double _tmp9 = (theta_l_dot*theta_l_dot);
    const double _tmp10 = (theta_r_dot*theta_r_dot);
    const double _tmp11 = -_tmp10 + _tmp9;
    const double _tmp12 = (r*r);
    const double _tmp15 = (1.0/(b*b));
    const double _tmp24 = (1.0/4.0)*_tmp12;
    const double _tmp16 = L*_tmp15*_tmp24*(-_tmp10 - _tmp9 + 2*theta_l_dot*theta_r_dot);
    const double _tmp25 = _tmp15*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp21 = I_w + _tmp24*(_tmp25 + m_c + 4*m_w);
    const double _tmp22 = _tmp24*(-_tmp25 + m_c);
    const double _tmp23 = theta_l_dot - theta_r_dot;
    const double _tmp26 = L*_tmp4;
    const double _tmp27 = _tmp1*_tmp26;
    const double _tmp28 = (1.0/2.0)*r;
    const double _tmp29 = _tmp0*_tmp26;
    const double _tmp30 = _tmp11*_tmp24*_tmp4;
    const double _tmp31 = (1.0/4.0)*_tmp15*_tmp23*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp28*(_tmp0 - _tmp27);
    _blk_Phi[1] = _tmp28*(_tmp0 + _tmp27);
    _blk_Phi[2] = _tmp28*(_tmp1 + _tmp29);
    _blk_Phi[3] = _tmp28*(_tmp1 - _tmp29);
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = _tmp0*_tmp16 + _tmp1*_tmp30;
    _blk_drift[1] = -_tmp0*_tmp30 + _tmp1*_tmp16;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp21;
    _blk_Mr[1] = _tmp22;
    _blk_Mr[2] = _tmp22;
    _blk_Mr[3] = _tmp21;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp31*theta_l_dot;
    _blk_Vr[1] = _tmp31*theta_r_dot;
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
    /* Total ops: 60 */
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

void wmr_lookahead_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_lookahead_linearizing_torque(q, eta, v, p, out);
}

void wmr_lookahead_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_lookahead_linearizing_torque(in + 0, in + 4, in + 6, in + 8, out);
}

void wmr_lookahead_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_lookahead_linearizing_torque(b_q, b_eta, b_v, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta lookahead_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta lookahead_linearizing_torque_meta_ = {
    "lookahead_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead)", 4, lookahead_linearizing_torque_args_,
    1, {2, 1}, 2, 60,
};

const nhgen_kernel_meta *wmr_lookahead_linearizing_torque_meta(void)
{
    return &lookahead_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_output: distance to a circle and forward speed: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_output(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double R = _c[2 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (10) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp12 = y0 - yf;
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp13 = x0 - xf;
    const double _tmp14 = theta_l_dot + theta_r_dot;
    const double _tmp8 = (1.0/sqrt(L*(L + 2*_tmp0*_tmp12 + 2*_tmp13*_tmp3) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf)));
    const double _tmp11 = (1.0/b);
    const double _tmp15 = theta_l_dot - theta_r_dot;
    const double _tmp16 = (1.0/2.0)*r;
    const double _tmp17 = L*_tmp11*_tmp15;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = -R + sqrt(((L*_tmp0 + _tmp12)*(L*_tmp0 + _tmp12)) + ((L*_tmp3 + _tmp13)*(L*_tmp3 + _tmp13)));
    _blk_out[1] = _tmp14*_tmp16;
    _blk_out[2] = _tmp16*_tmp8*(L*_tmp14 + _tmp0*(_tmp12*_tmp14 + _tmp13*_tmp17) + _tmp3*(-_tmp12*_tmp17 + _tmp13*_tmp14));
    /* Total ops: 56 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_output(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_output(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_output(q, eta, c, p, out);
}

void wmr_circle_output_packed(const double *restrict in, double *restrict out)
{
    one_circle_output(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_output(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_output_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_output_meta_ = {
    "circle_output", "distance to a circle and forward speed: outputs and derivatives below r", 4, circle_output_args_,
    1, {3, 1}, 3, 56,
};

const nhgen_kernel_meta *wmr_circle_output_meta(void)
{
    return &circle_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_decoupling: decoupling matrix Phi (circle)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp13 = x0 - xf;
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp14 = y0 - yf;
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp15 = (1.0/2.0)*r;
    const double _tmp6 = _tmp15/sqrt(L*(L + 2*_tmp1*_tmp13 + 2*_tmp14*_tmp4) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf));
    const double _tmp16 = L/b;
    const double _tmp17 = _tmp14*_tmp16;
    const double _tmp18 = _tmp13*_tmp16;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp6*(L + _tmp1*(_tmp13 + _tmp17) + _tmp4*(-_tmp18 + y0 - yf));
    _blk_out[1] = _tmp6*(L + _tmp1*(-_tmp17 + x0 - xf) + _tmp4*(_tmp14 + _tmp18));
    _blk_out[2] = _tmp15;
    _blk_out[3] = _tmp15;
    /* Total ops: 46 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_decoupling(q, eta, c, p, out);
}

void wmr_circle_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_circle_decoupling(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_decoupling_meta_ = {
    "circle_decoupling", "decoupling matrix Phi (circle)", 4, circle_decoupling_args_,
    2, {2, 2}, 4, 46,
};

const nhgen_kernel_meta *wmr_circle_decoupling_meta(void)
{
    return &circle_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_drift: drift of y^(r) = drift + Phi u (circle)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_drift(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (21) */
    const double _tmp0 = (1.0/b);
    const double _tmp39 = theta_l_dot + theta_r_dot;
    const double _tmp33 = x0 - xf;
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp34 = y0 - yf;
    const double _tmp8 = nhgen_sin(phi);
    const double _tmp10 = L*(L + 2*_tmp33*_tmp5 + 2*_tmp34*_tmp8) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp11 = (1.0/(_tmp10*sqrt(_tmp10)));
    const double _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5);
    const double _tmp40 = theta_l_dot - theta_r_dot;
    const double _tmp41 = L*_tmp0;
    const double _tmp44 = _tmp40*_tmp41;
    const double _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39;
    const double _tmp19 = (1.0/sqrt(_tmp10));
    const double _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44;
    const double _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5;
    const double _tmp43 = (1.0/4.0)*(r*r);
    const double _tmp27 = _tmp0*_tmp43*(_tmp12*_tmp38 + _tmp19*(_tmp18*_tmp5 - _tmp22*_tmp8));
    const double _tmp29 = _tmp11*(-L*_tmp5 - _tmp33);
    const double _tmp31 = _tmp11*(-L*_tmp8 - _tmp34);
    const double _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38));
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32);
    /* Total ops: 89 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_drift(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_drift(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_drift(q, eta, c, p, out);
}

void wmr_circle_drift_packed(const double *restrict in, double *restrict out)
{
    one_circle_drift(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_drift(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_drift_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_drift_meta_ = {
    "circle_drift", "drift of y^(r) = drift + Phi u (circle)", 4, circle_drift_args_,
    1, {2, 1}, 2, 89,
};

const nhgen_kernel_meta *wmr_circle_drift_meta(void)
{
    return &circle_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_det_decoupling: det Phi (circle)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_det_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = x0 - xf;
    const double _tmp3 = y0 - yf;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -1.0/2.0*L*(r*r)*(_tmp0*_tmp2 - _tmp1*_tmp3)/(b*sqrt(L*(L + 2*_tmp0*_tmp3 + 2*_tmp1*_tmp2) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf)));
    /* Total ops: 35 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_det_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_det_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_det_decoupling(q, eta, c, p, out);
}

void wmr_circle_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_circle_det_decoupling(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_det_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_det_decoupling_meta_ = {
    "circle_det_decoupling", "det Phi (circle)", 4, circle_det_decoupling_args_,
    0, {1, 1}, 1, 35,
};

const nhgen_kernel_meta *wmr_circle_det_decoupling_meta(void)
{
    return &circle_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_det_factors: factors of det Phi (circle), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_det_factors(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = x0 - xf;
    const double _tmp3 = y0 - yf;
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = L;
    _blk_out[1] = r;
    _blk_out[2] = _tmp0*_tmp2 - _tmp1*_tmp3;
    _blk_out[3] = b;
    _blk_out[4] = L*(L + 2*_tmp0*_tmp3 + 2*_tmp1*_tmp2) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    /* Total ops: 26 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_det_factors(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_det_factors(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_det_factors(q, eta, c, p, out);
}

void wmr_circle_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_circle_det_factors(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_det_factors(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_det_factors_meta_ = {
    "circle_det_factors", "factors of det Phi (circle), ordered as the manifest's singular_set", 4, circle_det_factors_args_,
    1, {5, 1}, 5, 26,
};

const nhgen_kernel_meta *wmr_circle_det_factors_meta(void)
{
    return &circle_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_det_factors_D_q: Jacobian of the det Phi factors (circle) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_det_factors_D_q(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp8 = y0 - yf;
    const double _tmp9 = x0 - xf;
    const double _tmp10 = r/b;
    const double _tmp3 = (1.0/2.0)*_tmp10*(_tmp0*_tmp8 + _tmp1*_tmp9);
    const double _tmp7 = L*_tmp10*(-_tmp0*_tmp9 + _tmp1*_tmp8);
    const double _tmp11 = 2*L;
    /* Outputs */
    double _blk_out[20] = {0.0};
    _blk_out[8] = _tmp0;
    _blk_out[9] = -_tmp1;
    _blk_out[10] = _tmp3;
    _blk_out[11] = -_tmp3;
    _blk_out[16] = _tmp1*_tmp11 + 2*x0 - 2*xf;
    _blk_out[17] = _tmp0*_tmp11 + 2*y0 - 2*yf;
    _blk_out[18] = _tmp7;
    _blk_out[19] = -_tmp7;
    /* Total ops: 29 */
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_det_factors_D_q(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_det_factors_D_q(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_det_factors_D_q(q, eta, c, p, out);
}

void wmr_circle_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_circle_det_factors_D_q(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_circle_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_det_factors_D_q(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 20; ++j)
                out[(i0 + l) * 20 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_det_factors_D_q_meta_ = {
    "circle_det_factors_D_q", "Jacobian of the det Phi factors (circle) with respect to q", 4, circle_det_factors_D_q_args_,
    2, {5, 4}, 20, 29,
};

const nhgen_kernel_meta *wmr_circle_det_factors_D_q_meta(void)
{
    return &circle_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_law: path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_law(const double *_q, const double *_eta, const double *_c, const double *_g, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double R = _c[2 * _ld];
    const double k1 = _g[0 * _ld];
    const double k2 = _g[1 * _ld];
    const double k3 = _g[2 * _ld];
    const double y2d = _g[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (51) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp64 = y0 - yf;
    const double _tmp96 = L*_tmp0;
    const double _tmp3 = _tmp64 + _tmp96;
    const double _tmp4 = nhgen_cos(phi);
    const double _tmp65 = x0 - xf;
    const double _tmp97 = L*_tmp4;
    const double _tmp7 = _tmp65 + _tmp97;
    const double _tmp8 = -R + sqrt((_tmp3*_tmp3) + (_tmp7*_tmp7));
    const double _tmp83 = theta_l_dot + theta_r_dot;
    const double _tmp98 = _tmp0*_tmp64;
    const double _tmp99 = _tmp4*_tmp65;
    const double _tmp11 = L*(L + 2*_tmp98 + 2*_tmp99) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp12 = (1.0/sqrt(_tmp11));
    const double _tmp16 = (1.0/b);
    const double _tmp87 = theta_l_dot - theta_r_dot;
    const double _tmp100 = L*_tmp16;
    const double _tmp101 = _tmp100*_tmp65;
    const double _tmp20 = _tmp101*_tmp87 + _tmp64*_tmp83;
    const double _tmp102 = _tmp100*_tmp64;
    const double _tmp23 = -_tmp102*_tmp87 + _tmp65*_tmp83;
    const double _tmp74 = r*(L*_tmp83 + _tmp0*_tmp20 + _tmp23*_tmp4);
    const double _tmp103 = (1.0/2.0)*_tmp74;
    const double _tmp104 = _tmp103*_tmp12;
    const double _tmp27 = _tmp104*k1 + _tmp8*k2;
    const double _tmp105 = (1.0/2.0)*r;
    const double _tmp106 = _tmp105*_tmp83;
    const double _tmp28 = k3*(_tmp106 - y2d);
    const double _tmp107 = _tmp105*_tmp12;
    const double _tmp32 = _tmp107*(L + _tmp0*(-_tmp101 + y0 - yf) + _tmp4*(_tmp102 + _tmp65));
    const double _tmp33 = _tmp107*(L + _tmp0*(_tmp101 + _tmp64) + _tmp4*(-_tmp102 + x0 - xf));
    const double _tmp34 = _tmp105*(_tmp32 - _tmp33);
    const double _tmp35 = (1.0/_tmp34);
    const double _tmp37 = (1.0/(_tmp11*sqrt(_tmp11)));
    const double _tmp95 = _tmp0*_tmp65 - _tmp4*_tmp64;
    const double _tmp108 = (r*r);
    const double _tmp109 = _tmp37*_tmp95;
    const double _tmp110 = L*_tmp109;
    const double _tmp117 = (1.0/4.0)*_tmp108;
    const double _tmp41 = _tmp117*_tmp16*((L*L)*_tmp109*_tmp83 + _tmp0*(_tmp110*_tmp20 - _tmp12*_tmp23) + _tmp4*(_tmp110*_tmp23 + _tmp12*_tmp20));
    const double _tmp111 = _tmp103*_tmp37;
    const double _tmp112 = _tmp16*_tmp87;
    const double _tmp46 = _tmp105*(_tmp0*(_tmp107*(_tmp0*_tmp83 - _tmp112*_tmp97) - _tmp111*_tmp3) + _tmp4*(_tmp107*(_tmp112*_tmp96 + _tmp4*_tmp83) - _tmp111*_tmp7));
    const double _tmp47 = _tmp105*(-_tmp27 - theta_l_dot*(-_tmp41 + _tmp46) - theta_r_dot*(_tmp41 + _tmp46));
    const double _tmp48 = _tmp35*(_tmp28*_tmp33 + _tmp47);
    const double _tmp49 = _tmp35*(-_tmp28*_tmp32 - _tmp47);
    const double _tmp55 = (1.0/(b*b));
    const double _tmp80 = _tmp55*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp61 = _tmp117*(-_tmp80 + m_c);
    const double _tmp63 = I_w + _tmp117*(_tmp80 + m_c + 4*m_w);
    const double _tmp115 = (1.0/4.0)*_tmp55*_tmp87*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_out[12] = {0.0};
    _blk_out[0] = _tmp8;
    _blk_out[1] = _tmp106;
    _blk_out[2] = _tmp104;
    _blk_out[3] = -_tmp27;
    _blk_out[4] = -_tmp28;
    _blk_out[5] = _tmp48;
    _blk_out[6] = _tmp49;
    _blk_out[7] = _tmp34;
    _blk_out[8] = (1.0/2.0)*((1.0/2.0)*_tmp108 + (_tmp32*_tmp32) + (_tmp33*_tmp33) + sqrt((((-_tmp105 + _tmp32)*(-_tmp105 + _tmp32)) + ((_tmp105 + _tmp33)*(_tmp105 + _tmp33)))*(((-_tmp105 + _tmp33)*(-_tmp105 + _tmp33)) + ((_tmp105 + _tmp32)*(_tmp105 + _tmp32)))))/fabs(_tmp34);
    _blk_out[9] = fabs(_tmp95)/sqrt((_tmp95*_tmp95) + ((_tmp98 + _tmp99)*(_tmp98 + _tmp99)));
    _blk_out[10] = -_tmp115*theta_l_dot + _tmp48*_tmp63 + _tmp49*_tmp61;
    _blk_out[11] = _tmp115*theta_r_dot + _tmp48*_tmp61 + _tmp49*_tmp63;
    /* Total ops: 204 */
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
static void one_circle_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    eval_circle_law(q, eta, c, g, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_law(q + l, eta + l, c + l, g + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    one_circle_law(q, eta, c, g, p, out);
}

void wmr_circle_law_packed(const double *restrict in, double *restrict out)
{
    one_circle_law(in + 0, in + 4, in + 6, in + 9, in + 13, out);
}

void wmr_circle_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_g[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_g[j * NHGEN_LANES + (ptrdiff_t)l] = g[i * g_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_law(b_q, b_eta, b_c, b_g, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_law_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"g", 4, "k1,k2,k3,y2d", "gains k1, k2, k3 and the desired speed y2d"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_law_meta_ = {
    "circle_law", "path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", 5, circle_law_args_,
    1, {12, 1}, 12, 204,
};

const nhgen_kernel_meta *wmr_circle_law_meta(void)
{
    return &circle_law_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (33) */
    const double _tmp45 = x0 - xf;
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp46 = y0 - yf;
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp6 = L*(L + 2*_tmp1*_tmp45 + 2*_tmp4*_tmp46) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp10 = (1.0/b);
    const double _tmp58 = theta_l_dot + theta_r_dot;
    const double _tmp18 = (1.0/(_tmp6*sqrt(_tmp6)));
    const double _tmp19 = L*_tmp18*(-_tmp1*_tmp46 + _tmp4*_tmp45);
    const double _tmp59 = theta_l_dot - theta_r_dot;
    const double _tmp60 = L*_tmp10;
    const double _tmp61 = _tmp45*_tmp60;
    const double _tmp24 = _tmp46*_tmp58 + _tmp59*_tmp61;
    const double _tmp62 = _tmp46*_tmp60;
    const double _tmp25 = _tmp45*_tmp58 - _tmp59*_tmp62;
    const double _tmp50 = (1.0/sqrt(_tmp6));
    const double _tmp53 = L*_tmp58 + _tmp1*_tmp25 + _tmp24*_tmp4;
    const double _tmp54 = (r*r);
    const double _tmp63 = (1.0/4.0)*_tmp54;
    const double _tmp30 = _tmp10*_tmp63*(_tmp19*_tmp53 + _tmp50*(_tmp1*_tmp24 - _tmp25*_tmp4));
    const double _tmp64 = L*_tmp1;
    const double _tmp31 = _tmp18*(-_tmp45 - _tmp64);
    const double _tmp65 = L*_tmp4;
    const double _tmp33 = _tmp18*(-_tmp46 - _tmp65);
    const double _tmp66 = _tmp10*_tmp59;
    const double _tmp34 = _tmp63*(_tmp1*(_tmp31*_tmp53 + _tmp50*(_tmp1*_tmp58 + _tmp65*_tmp66)) + _tmp4*(_tmp33*_tmp53 + _tmp50*(_tmp4*_tmp58 - _tmp64*_tmp66)));
    const double _tmp38 = (1.0/(b*b));
    const double _tmp57 = _tmp38*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp42 = I_w + _tmp63*(_tmp57 + m_c + 4*m_w);
    const double _tmp43 = _tmp63*(-_tmp57 + m_c);
    const double _tmp67 = (1.0/2.0)*r;
    const double _tmp68 = _tmp50*_tmp67;
    const double _tmp69 = (1.0/4.0)*_tmp38*_tmp59*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp68*(L + _tmp1*(_tmp45 + _tmp62) + _tmp4*(-_tmp61 + y0 - yf));
    _blk_Phi[1] = _tmp68*(L + _tmp1*(-_tmp62 + x0 - xf) + _tmp4*(_tmp46 + _tmp61));
    _blk_Phi[2] = _tmp67;
    _blk_Phi[3] = _tmp67;
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = theta_l_dot*(-_tmp30 + _tmp34) + theta_r_dot*(_tmp30 + _tmp34);
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp42;
    _blk_Mr[1] = _tmp43;
    _blk_Mr[2] = _tmp43;
    _blk_Mr[3] = _tmp42;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp69*theta_l_dot;
    _blk_Vr[1] = _tmp69*theta_r_dot;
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
    /* Total ops: 133 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_linearizing_torque(q, eta, v, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_linearizing_torque(q + l, eta + l, v + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_linearizing_torque(q, eta, v, c, p, out);
}

void wmr_circle_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_circle_linearizing_torque(in + 0, in + 4, in + 6, in + 8, in + 11, out);
}

void wmr_circle_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_linearizing_torque(b_q, b_eta, b_v, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"c", 3, "xf,yf,R", "constants of the circle outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_linearizing_torque_meta_ = {
    "circle_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle)", 5, circle_linearizing_torque_args_,
    1, {2, 1}, 2, 133,
};

const nhgen_kernel_meta *wmr_circle_linearizing_torque_meta(void)
{
    return &circle_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_output: distance to a straight line and forward speed: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_output(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double C = _c[2 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = theta_l_dot + theta_r_dot;
    const double _tmp4 = (1.0/2.0)*r;
    const double _tmp5 = (1.0/b);
    const double _tmp6 = _tmp5*(theta_l_dot - theta_r_dot);
    const double _tmp7 = L*_tmp6;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C);
    _blk_out[1] = _tmp3*_tmp4;
    _blk_out[2] = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp7) + _tmp2*(A*_tmp7 + B*_tmp3));
    /* Total ops: 35 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_output(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_output(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_output(q, eta, c, p, out);
}

void wmr_line_output_packed(const double *restrict in, double *restrict out)
{
    one_line_output(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_output(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_output_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_output_meta_ = {
    "line_output", "distance to a straight line and forward speed: outputs and derivatives below r", 4, line_output_args_,
    1, {3, 1}, 3, 35,
};

const nhgen_kernel_meta *wmr_line_output_meta(void)
{
    return &line_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_decoupling: decoupling matrix Phi (line)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (7) */
    const double _tmp0 = L/b;
    const double _tmp1 = B*_tmp0;
    const double _tmp2 = (1.0/2.0)*r;
    const double _tmp3 = _tmp2/sqrt((A*A) + (B*B));
    const double _tmp4 = _tmp3*nhgen_cos(phi);
    const double _tmp5 = A*_tmp0;
    const double _tmp6 = _tmp3*nhgen_sin(phi);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5);
    _blk_out[1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5);
    _blk_out[2] = _tmp2;
    _blk_out[3] = _tmp2;
    /* Total ops: 24 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_decoupling(q, eta, c, p, out);
}

void wmr_line_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_line_decoupling(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_decoupling_meta_ = {
    "line_decoupling", "decoupling matrix Phi (line)", 4, line_decoupling_args_,
    2, {2, 2}, 4, 24,
};

const nhgen_kernel_meta *wmr_line_decoupling_meta(void)
{
    return &line_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_drift: drift of y^(r) = drift + Phi u (line)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_drift(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = (1.0/b);
    const double _tmp6 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp9 = theta_l_dot + theta_r_dot;
    const double _tmp10 = theta_l_dot - theta_r_dot;
    const double _tmp11 = _tmp0*_tmp10;
    const double _tmp12 = L*_tmp11;
    const double _tmp13 = (1.0/2.0)*r;
    const double _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*nhgen_cos(phi) - (A*_tmp9 - B*_tmp12)*nhgen_sin(phi));
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp11*_tmp13*_tmp8;
    /* Total ops: 28 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_drift(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_drift(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_drift(q, eta, c, p, out);
}

void wmr_line_drift_packed(const double *restrict in, double *restrict out)
{
    one_line_drift(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_drift(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_drift_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_drift_meta_ = {
    "line_drift", "drift of y^(r) = drift + Phi u (line)", 4, line_drift_args_,
    1, {2, 1}, 2, 28,
};

const nhgen_kernel_meta *wmr_line_drift_meta(void)
{
    return &line_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_det_decoupling: det Phi (line)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_det_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = -1.0/2.0*L*(r*r)*(A*nhgen_sin(phi) - B*nhgen_cos(phi))/(b*sqrt((A*A) + (B*B)));
    /* Total ops: 17 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_det_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_det_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_det_decoupling(q, eta, c, p, out);
}

void wmr_line_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_line_det_decoupling(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_det_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_det_decoupling_meta_ = {
    "line_det_decoupling", "det Phi (line)", 4, line_det_decoupling_args_,
    0, {1, 1}, 1, 17,
};

const nhgen_kernel_meta *wmr_line_det_decoupling_meta(void)
{
    return &line_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_det_factors: factors of det Phi (line), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_det_factors(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = L;
    _blk_out[1] = r;
    _blk_out[2] = A*nhgen_sin(phi) - B*nhgen_cos(phi);
    _blk_out[3] = b;
    _blk_out[4] = (A*A) + (B*B);
    /* Total ops: 8 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_det_factors(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_det_factors(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_det_factors(q, eta, c, p, out);
}

void wmr_line_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_line_det_factors(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_det_factors(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_det_factors_meta_ = {
    "line_det_factors", "factors of det Phi (line), ordered as the manifest's singular_set", 4, line_det_factors_args_,
    1, {5, 1}, 5, 8,
};

const nhgen_kernel_meta *wmr_line_det_factors_meta(void)
{
    return &line_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_det_factors_D_q: Jacobian of the det Phi factors (line) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_det_factors_D_q(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (1) */
    const double _tmp0 = (1.0/2.0)*r*(A*nhgen_cos(phi) + B*nhgen_sin(phi))/b;
    /* Outputs */
    double _blk_out[20] = {0.0};
    _blk_out[10] = _tmp0;
    _blk_out[11] = -_tmp0;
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_det_factors_D_q(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_det_factors_D_q(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_det_factors_D_q(q, eta, c, p, out);
}

void wmr_line_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_line_det_factors_D_q(in + 0, in + 4, in + 6, in + 9, out);
}

void wmr_line_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_det_factors_D_q(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 20; ++j)
                out[(i0 + l) * 20 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_det_factors_D_q_meta_ = {
    "line_det_factors_D_q", "Jacobian of the det Phi factors (line) with respect to q", 4, line_det_factors_D_q_args_,
    2, {5, 4}, 20, 9,
};

const nhgen_kernel_meta *wmr_line_det_factors_D_q_meta(void)
{
    return &line_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_law: path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_law(const double *_q, const double *_eta, const double *_c, const double *_g, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double C = _c[2 * _ld];
    const double k1 = _g[0 * _ld];
    const double k2 = _g[1 * _ld];
    const double k3 = _g[2 * _ld];
    const double y2d = _g[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (37) */
    const double _tmp0 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C);
    const double _tmp47 = theta_l_dot + theta_r_dot;
    const double _tmp48 = (1.0/2.0)*r;
    const double _tmp5 = _tmp47*_tmp48;
    const double _tmp9 = (1.0/b);
    const double _tmp49 = theta_l_dot - theta_r_dot;
    const double _tmp50 = L*_tmp9;
    const double _tmp51 = B*_tmp50;
    const double _tmp12 = A*_tmp47 - _tmp49*_tmp51;
    const double _tmp52 = A*_tmp50;
    const double _tmp15 = B*_tmp47 + _tmp49*_tmp52;
    const double _tmp53 = _tmp0*_tmp48;
    const double _tmp17 = _tmp53*(_tmp1*_tmp12 + _tmp15*_tmp2);
    const double _tmp18 = _tmp17*k1 + _tmp3*k2;
    const double _tmp19 = k3*(_tmp5 - y2d);
    const double _tmp22 = _tmp53*(_tmp1*(A - _tmp51) + _tmp2*(B + _tmp52));
    const double _tmp24 = _tmp1*_tmp53*(A + _tmp51);
    const double _tmp25 = -B + _tmp52;
    const double _tmp54 = _tmp2*_tmp25;
    const double _tmp26 = _tmp24 - _tmp53*_tmp54;
    const double _tmp27 = _tmp48*(-_tmp22 + _tmp26);
    const double _tmp28 = (1.0/_tmp27);
    const double _tmp29 = _tmp53*(_tmp1*_tmp15 - _tmp12*_tmp2);
    const double _tmp30 = _tmp48*(-_tmp18 + (1.0/2.0)*_tmp29*_tmp49*_tmp9*r);
    const double _tmp31 = _tmp28*(_tmp19*_tmp22 + _tmp30);
    const double _tmp32 = _tmp28*(-_tmp19*_tmp26 - _tmp30);
    const double _tmp33 = (r*r);
    const double _tmp36 = A*_tmp2 - B*_tmp1;
    const double _tmp38 = (1.0/(b*b));
    const double _tmp55 = _tmp38*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp56 = (1.0/4.0)*_tmp33;
    const double _tmp44 = _tmp56*(-_tmp55 + m_c);
    const double _tmp46 = I_w + _tmp56*(_tmp55 + m_c + 4*m_w);
    const double _tmp58 = (1.0/4.0)*_tmp38*_tmp49*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_out[12] = {0.0};
    _blk_out[0] = _tmp3;
    _blk_out[1] = _tmp5;
    _blk_out[2] = _tmp17;
    _blk_out[3] = -_tmp18;
    _blk_out[4] = -_tmp19;
    _blk_out[5] = _tmp31;
    _blk_out[6] = _tmp32;
    _blk_out[7] = _tmp27;
    _blk_out[8] = 2*((_tmp22*_tmp22) + (_tmp26*_tmp26) + (1.0/2.0)*_tmp33 + sqrt((((_tmp22 - _tmp48)*(_tmp22 - _tmp48)) + ((_tmp26 + _tmp48)*(_tmp26 + _tmp48)))*(((_tmp22 + _tmp48)*(_tmp22 + _tmp48)) + ((_tmp26 - _tmp48)*(_tmp26 - _tmp48)))))/fabs(r*(_tmp0*_tmp54*r + 2*_tmp22 - 2*_tmp24));
    _blk_out[9] = fabs(_tmp36)/sqrt((_tmp36*_tmp36) + ((A*_tmp1 + B*_tmp2)*(A*_tmp1 + B*_tmp2)));
    _blk_out[10] = _tmp31*_tmp46 + _tmp32*_tmp44 - _tmp58*theta_l_dot;
    _blk_out[11] = _tmp31*_tmp44 + _tmp32*_tmp46 + _tmp58*theta_r_dot;
    /* Total ops: 152 */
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
static void one_line_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    eval_line_law(q, eta, c, g, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_law(q + l, eta + l, c + l, g + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    one_line_law(q, eta, c, g, p, out);
}

void wmr_line_law_packed(const double *restrict in, double *restrict out)
{
    one_line_law(in + 0, in + 4, in + 6, in + 9, in + 13, out);
}

void wmr_line_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_g[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_g[j * NHGEN_LANES + (ptrdiff_t)l] = g[i * g_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_law(b_q, b_eta, b_c, b_g, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_law_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"g", 4, "k1,k2,k3,y2d", "gains k1, k2, k3 and the desired speed y2d"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_law_meta_ = {
    "line_law", "path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", 5, line_law_args_,
    1, {12, 1}, 12, 152,
};

const nhgen_kernel_meta *wmr_line_law_meta(void)
{
    return &line_law_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (19) */
    const double _tmp0 = (1.0/b);
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp4 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp25 = theta_l_dot + theta_r_dot;
    const double _tmp26 = theta_l_dot - theta_r_dot;
    const double _tmp27 = L*_tmp0;
    const double _tmp28 = A*_tmp27;
    const double _tmp29 = nhgen_sin(phi);
    const double _tmp31 = B*_tmp27;
    const double _tmp32 = (1.0/2.0)*r;
    const double _tmp33 = _tmp32*_tmp4;
    const double _tmp14 = _tmp33*(-_tmp29*(A*_tmp25 - _tmp26*_tmp31) + _tmp3*(B*_tmp25 + _tmp26*_tmp28));
    const double _tmp15 = (r*r);
    const double _tmp18 = (1.0/(b*b));
    const double _tmp34 = _tmp18*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp35 = (1.0/4.0)*_tmp15;
    const double _tmp22 = I_w + _tmp35*(_tmp34 + m_c + 4*m_w);
    const double _tmp23 = _tmp35*(-_tmp34 + m_c);
    const double _tmp36 = (1.0/4.0)*_tmp18*_tmp26*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp33*(_tmp29*(B - _tmp28) + _tmp3*(A + _tmp31));
    _blk_Phi[1] = _tmp33*(_tmp29*(B + _tmp28) + _tmp3*(A - _tmp31));
    _blk_Phi[2] = _tmp32;
    _blk_Phi[3] = _tmp32;
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = -_tmp0*_tmp14*_tmp26*_tmp32;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp22;
    _blk_Mr[1] = _tmp23;
    _blk_Mr[2] = _tmp23;
    _blk_Mr[3] = _tmp22;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp36*theta_l_dot;
    _blk_Vr[1] = _tmp36*theta_r_dot;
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
    /* Total ops: 68 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_linearizing_torque(q, eta, v, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_linearizing_torque(q + l, eta + l, v + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_linearizing_torque(q, eta, v, c, p, out);
}

void wmr_line_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_line_linearizing_torque(in + 0, in + 4, in + 6, in + 8, in + 11, out);
}

void wmr_line_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_c[3 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 3; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_linearizing_torque(b_q, b_eta, b_v, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"c", 3, "A,B,C", "constants of the line outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_linearizing_torque_meta_ = {
    "line_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line)", 5, line_linearizing_torque_args_,
    1, {2, 1}, 2, 68,
};

const nhgen_kernel_meta *wmr_line_linearizing_torque_meta(void)
{
    return &line_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_output: distance to a circle and modified speed: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_output(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double R = _c[2 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (10) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp12 = y0 - yf;
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp13 = x0 - xf;
    const double _tmp14 = theta_l_dot + theta_r_dot;
    const double _tmp8 = (1.0/sqrt(L*(L + 2*_tmp0*_tmp12 + 2*_tmp13*_tmp3) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf)));
    const double _tmp11 = (1.0/b);
    const double _tmp16 = theta_l_dot - theta_r_dot;
    const double _tmp17 = (1.0/2.0)*r;
    const double _tmp18 = L*_tmp11*_tmp16;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = -R + sqrt(((L*_tmp0 + _tmp12)*(L*_tmp0 + _tmp12)) + ((L*_tmp3 + _tmp13)*(L*_tmp3 + _tmp13)));
    _blk_out[1] = _tmp17*(_tmp14*a1 - _tmp16*a2*(1 - a1));
    _blk_out[2] = _tmp17*_tmp8*(L*_tmp14 + _tmp0*(_tmp12*_tmp14 + _tmp13*_tmp18) + _tmp3*(-_tmp12*_tmp18 + _tmp13*_tmp14));
    /* Total ops: 61 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_output(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_output(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_output(q, eta, c, p, out);
}

void wmr_circle_modified_output_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_output(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_output(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_output_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_output_meta_ = {
    "circle_modified_output", "distance to a circle and modified speed: outputs and derivatives below r", 4, circle_modified_output_args_,
    1, {3, 1}, 3, 61,
};

const nhgen_kernel_meta *wmr_circle_modified_output_meta(void)
{
    return &circle_modified_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_decoupling: decoupling matrix Phi (circle_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (14) */
    const double _tmp14 = x0 - xf;
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = 2*L;
    const double _tmp15 = y0 - yf;
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp5 = (1.0/2.0)*r;
    const double _tmp6 = _tmp5/sqrt((L*L) + _tmp2*(_tmp1*_tmp14 + _tmp15*_tmp4) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf));
    const double _tmp7 = L*_tmp6;
    const double _tmp8 = L/b;
    const double _tmp9 = _tmp14*_tmp8;
    const double _tmp10 = _tmp4*_tmp6;
    const double _tmp11 = _tmp15*_tmp8;
    const double _tmp12 = _tmp1*_tmp6;
    const double _tmp13 = a1*a2;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp10*(-_tmp9 + y0 - yf) + _tmp12*(_tmp11 + _tmp14) + _tmp7;
    _blk_out[1] = _tmp10*(_tmp15 + _tmp9) + _tmp12*(-_tmp11 + x0 - xf) + _tmp7;
    _blk_out[2] = _tmp5*(-_tmp13 + a1 + a2);
    _blk_out[3] = _tmp5*(_tmp13 + a1 - a2);
    /* Total ops: 54 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_decoupling(q, eta, c, p, out);
}

void wmr_circle_modified_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_decoupling(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_decoupling_meta_ = {
    "circle_modified_decoupling", "decoupling matrix Phi (circle_modified)", 4, circle_modified_decoupling_args_,
    2, {2, 2}, 4, 54,
};

const nhgen_kernel_meta *wmr_circle_modified_decoupling_meta(void)
{
    return &circle_modified_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_drift: drift of y^(r) = drift + Phi u (circle_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_drift(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (21) */
    const double _tmp0 = (1.0/b);
    const double _tmp39 = theta_l_dot + theta_r_dot;
    const double _tmp33 = x0 - xf;
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp34 = y0 - yf;
    const double _tmp8 = nhgen_sin(phi);
    const double _tmp10 = L*(L + 2*_tmp33*_tmp5 + 2*_tmp34*_tmp8) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp11 = (1.0/(_tmp10*sqrt(_tmp10)));
    const double _tmp12 = L*_tmp11*(_tmp33*_tmp8 - _tmp34*_tmp5);
    const double _tmp40 = theta_l_dot - theta_r_dot;
    const double _tmp41 = L*_tmp0;
    const double _tmp44 = _tmp40*_tmp41;
    const double _tmp18 = _tmp33*_tmp44 + _tmp34*_tmp39;
    const double _tmp19 = (1.0/sqrt(_tmp10));
    const double _tmp22 = _tmp33*_tmp39 - _tmp34*_tmp44;
    const double _tmp38 = L*_tmp39 + _tmp18*_tmp8 + _tmp22*_tmp5;
    const double _tmp43 = (1.0/4.0)*(r*r);
    const double _tmp27 = _tmp0*_tmp43*(_tmp12*_tmp38 + _tmp19*(_tmp18*_tmp5 - _tmp22*_tmp8));
    const double _tmp29 = _tmp11*(-L*_tmp5 - _tmp33);
    const double _tmp31 = _tmp11*(-L*_tmp8 - _tmp34);
    const double _tmp32 = _tmp43*(_tmp5*(_tmp19*(_tmp39*_tmp5 + _tmp44*_tmp8) + _tmp29*_tmp38) + _tmp8*(_tmp19*(_tmp39*_tmp8 - _tmp44*_tmp5) + _tmp31*_tmp38));
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = theta_l_dot*(-_tmp27 + _tmp32) + theta_r_dot*(_tmp27 + _tmp32);
    /* Total ops: 89 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_drift(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_drift(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_drift(q, eta, c, p, out);
}

void wmr_circle_modified_drift_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_drift(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_drift(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_drift_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_drift_meta_ = {
    "circle_modified_drift", "drift of y^(r) = drift + Phi u (circle_modified)", 4, circle_modified_drift_args_,
    1, {2, 1}, 2, 89,
};

const nhgen_kernel_meta *wmr_circle_modified_drift_meta(void)
{
    return &circle_modified_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_det_decoupling: det Phi (circle_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_det_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (7) */
    const double _tmp2 = nhgen_cos(phi);
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp5 = x0 - xf;
    const double _tmp7 = y0 - yf;
    const double _tmp8 = _tmp2*_tmp5;
    const double _tmp9 = _tmp4*_tmp7;
    const double _tmp10 = L + _tmp8 + _tmp9;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/2.0)*(r*r)*(L*a1*(_tmp2*_tmp7 - _tmp4*_tmp5) + _tmp10*a2*b*(a1 - 1))/(b*sqrt(L*(L + 2*_tmp8 + 2*_tmp9) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf)));
    /* Total ops: 42 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_det_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_det_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_det_decoupling(q, eta, c, p, out);
}

void wmr_circle_modified_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_det_decoupling(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_det_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_det_decoupling_meta_ = {
    "circle_modified_det_decoupling", "det Phi (circle_modified)", 4, circle_modified_det_decoupling_args_,
    0, {1, 1}, 1, 42,
};

const nhgen_kernel_meta *wmr_circle_modified_det_decoupling_meta(void)
{
    return &circle_modified_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_det_factors: factors of det Phi (circle_modified), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_det_factors(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (7) */
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp6 = x0 - xf;
    const double _tmp8 = y0 - yf;
    const double _tmp9 = _tmp2*_tmp8;
    const double _tmp10 = _tmp5*_tmp6;
    const double _tmp11 = L + _tmp10 + _tmp9;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = r;
    _blk_out[1] = L*a1*(-_tmp2*_tmp6 + _tmp5*_tmp8) + _tmp11*a2*b*(a1 - 1);
    _blk_out[2] = b;
    _blk_out[3] = L*(L + 2*_tmp10 + 2*_tmp9) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    /* Total ops: 35 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_det_factors(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_det_factors(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_det_factors(q, eta, c, p, out);
}

void wmr_circle_modified_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_det_factors(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_det_factors(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_det_factors_meta_ = {
    "circle_modified_det_factors", "factors of det Phi (circle_modified), ordered as the manifest's singular_set", 4, circle_modified_det_factors_args_,
    1, {4, 1}, 4, 35,
};

const nhgen_kernel_meta *wmr_circle_modified_det_factors_meta(void)
{
    return &circle_modified_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_det_factors_D_q: Jacobian of the det Phi factors (circle_modified) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_det_factors_D_q(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (13) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp15 = x0 - xf;
    const double _tmp16 = y0 - yf;
    const double _tmp25 = _tmp0*_tmp15 - _tmp16*_tmp3;
    const double _tmp26 = a2*b;
    const double _tmp27 = _tmp25*_tmp26;
    const double _tmp28 = r/b;
    const double _tmp10 = (1.0/2.0)*_tmp28*(_tmp27 + a1*(L*(-_tmp0*_tmp16 - _tmp15*_tmp3) - _tmp27));
    const double _tmp23 = a1 - 1;
    const double _tmp29 = L*a1;
    const double _tmp30 = 2*L;
    const double _tmp31 = L*_tmp25*_tmp28;
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[4] = -_tmp0*_tmp29 + _tmp23*_tmp3*a2*b;
    _blk_out[5] = _tmp0*_tmp23*_tmp26 + _tmp29*_tmp3;
    _blk_out[6] = _tmp10;
    _blk_out[7] = -_tmp10;
    _blk_out[12] = _tmp3*_tmp30 + 2*x0 - 2*xf;
    _blk_out[13] = _tmp0*_tmp30 + 2*y0 - 2*yf;
    _blk_out[14] = -_tmp31;
    _blk_out[15] = _tmp31;
    /* Total ops: 46 */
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
static void one_circle_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_det_factors_D_q(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_det_factors_D_q(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_det_factors_D_q(q, eta, c, p, out);
}

void wmr_circle_modified_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_det_factors_D_q(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_circle_modified_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_det_factors_D_q(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_det_factors_D_q_meta_ = {
    "circle_modified_det_factors_D_q", "Jacobian of the det Phi factors (circle_modified) with respect to q", 4, circle_modified_det_factors_D_q_args_,
    2, {4, 4}, 16, 46,
};

const nhgen_kernel_meta *wmr_circle_modified_det_factors_D_q_meta(void)
{
    return &circle_modified_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_law: path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_law(const double *_q, const double *_eta, const double *_c, const double *_g, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double R = _c[2 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double k1 = _g[0 * _ld];
    const double k2 = _g[1 * _ld];
    const double k3 = _g[2 * _ld];
    const double y2d = _g[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (69) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp81 = y0 - yf;
    const double _tmp106 = L*_tmp0;
    const double _tmp3 = _tmp106 + _tmp81;
    const double _tmp4 = nhgen_cos(phi);
    const double _tmp82 = x0 - xf;
    const double _tmp107 = L*_tmp4;
    const double _tmp7 = _tmp107 + _tmp82;
    const double _tmp8 = -R + sqrt((_tmp3*_tmp3) + (_tmp7*_tmp7));
    const double _tmp108 = theta_l_dot + theta_r_dot;
    const double _tmp109 = (1.0/2.0)*r;
    const double _tmp10 = _tmp108*_tmp109;
    const double _tmp110 = theta_l_dot - theta_r_dot;
    const double _tmp134 = a1 - 1;
    const double _tmp13 = _tmp10*a1 + _tmp109*_tmp110*_tmp134*a2;
    const double _tmp111 = _tmp0*_tmp81;
    const double _tmp112 = _tmp4*_tmp82;
    const double _tmp14 = L*(L + 2*_tmp111 + 2*_tmp112) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp15 = (1.0/sqrt(_tmp14));
    const double _tmp19 = (1.0/b);
    const double _tmp113 = L*_tmp19;
    const double _tmp114 = _tmp113*_tmp82;
    const double _tmp23 = _tmp108*_tmp81 + _tmp110*_tmp114;
    const double _tmp115 = _tmp113*_tmp81;
    const double _tmp26 = _tmp108*_tmp82 - _tmp110*_tmp115;
    const double _tmp116 = L*_tmp10;
    const double _tmp93 = 2*_tmp116 + r*(_tmp0*_tmp23 + _tmp26*_tmp4);
    const double _tmp117 = (1.0/2.0)*_tmp15;
    const double _tmp118 = _tmp117*_tmp93;
    const double _tmp30 = _tmp118*k1 + _tmp8*k2;
    const double _tmp31 = k3*(_tmp13 - y2d);
    const double _tmp33 = _tmp115 - x0 + xf;
    const double _tmp119 = _tmp109*_tmp15;
    const double _tmp36 = _tmp119*(L + _tmp0*(_tmp114 + _tmp81));
    const double _tmp96 = _tmp119*_tmp33*_tmp4 - _tmp36;
    const double _tmp39 = a1*(1 - a2) + a2;
    const double _tmp41 = a1*(a2 + 1) - a2;
    const double _tmp42 = _tmp114 - y0 + yf;
    const double _tmp43 = _tmp119*(L + _tmp4*(_tmp115 + _tmp82));
    const double _tmp97 = _tmp0*_tmp119*_tmp42 - _tmp43;
    const double _tmp120 = r*(_tmp39*_tmp96 - _tmp41*_tmp97);
    const double _tmp45 = (1.0/2.0)*_tmp120;
    const double _tmp46 = (1.0/_tmp45);
    const double _tmp48 = (1.0/(_tmp14*sqrt(_tmp14)));
    const double _tmp121 = _tmp0*_tmp82 - _tmp4*_tmp81;
    const double _tmp130 = L*_tmp121;
    const double _tmp49 = _tmp130*_tmp48;
    const double _tmp52 = _tmp109*_tmp19*(_tmp109*(_tmp0*(-_tmp15*_tmp26 + _tmp23*_tmp49) + _tmp4*(_tmp15*_tmp23 + _tmp26*_tmp49)) + _tmp116*_tmp49);
    const double _tmp122 = (1.0/2.0)*_tmp48*_tmp93;
    const double _tmp123 = _tmp110*_tmp19*r;
    const double _tmp131 = 2*_tmp10;
    const double _tmp57 = _tmp109*(_tmp0*(_tmp117*(_tmp0*_tmp131 - _tmp107*_tmp123) - _tmp122*_tmp3) + _tmp4*(_tmp117*(_tmp106*_tmp123 + _tmp131*_tmp4) - _tmp122*_tmp7));
    const double _tmp58 = -_tmp30 - theta_l_dot*(-_tmp52 + _tmp57) - theta_r_dot*(_tmp52 + _tmp57);
    const double _tmp60 = _tmp46*(-_tmp31*_tmp96 + (1.0/2.0)*_tmp41*_tmp58*r);
    const double _tmp124 = _tmp109*_tmp39;
    const double _tmp61 = _tmp46*(-_tmp124*_tmp58 + _tmp31*_tmp97);
    const double _tmp62 = (r*r);
    const double _tmp125 = _tmp111 + _tmp112;
    const double _tmp126 = a2*b;
    const double _tmp132 = L + _tmp125;
    const double _tmp72 = _tmp126*_tmp132*_tmp134 - _tmp130*a1;
    const double _tmp73 = (1.0/(b*b));
    const double _tmp105 = _tmp73*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp127 = (1.0/4.0)*_tmp62;
    const double _tmp78 = _tmp127*(-_tmp105 + m_c);
    const double _tmp80 = I_w + _tmp127*(_tmp105 + m_c + 4*m_w);
    const double _tmp128 = _tmp109*_tmp41;
    const double _tmp129 = (1.0/4.0)*_tmp110*_tmp73*d*m_c*(r*r*r);
    const double _tmp133 = _tmp121*_tmp126;
    /* Outputs */
    double _blk_out[12] = {0.0};
    _blk_out[0] = _tmp8;
    _blk_out[1] = _tmp13;
    _blk_out[2] = _tmp118;
    _blk_out[3] = -_tmp30;
    _blk_out[4] = -_tmp31;
    _blk_out[5] = _tmp60;
    _blk_out[6] = _tmp61;
    _blk_out[7] = _tmp45;
    _blk_out[8] = (_tmp127*((_tmp39*_tmp39) + (_tmp41*_tmp41)) + (_tmp96*_tmp96) + (_tmp97*_tmp97) + sqrt((((-_tmp124 - _tmp96)*(-_tmp124 - _tmp96)) + ((_tmp128 - _tmp97)*(_tmp128 - _tmp97)))*(((_tmp124 - _tmp96)*(_tmp124 - _tmp96)) + ((-_tmp128 - _tmp97)*(-_tmp128 - _tmp97)))))/fabs(_tmp120);
    _blk_out[9] = fabs(_tmp72)/sqrt((_tmp72*_tmp72) + ((_tmp133 + a1*(-L*_tmp125 - _tmp133))*(_tmp133 + a1*(-L*_tmp125 - _tmp133))));
    _blk_out[10] = -_tmp129*theta_l_dot + _tmp60*_tmp80 + _tmp61*_tmp78;
    _blk_out[11] = _tmp129*theta_r_dot + _tmp60*_tmp78 + _tmp61*_tmp80;
    /* Total ops: 244 */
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
static void one_circle_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    eval_circle_modified_law(q, eta, c, g, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_law(q + l, eta + l, c + l, g + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    one_circle_modified_law(q, eta, c, g, p, out);
}

void wmr_circle_modified_law_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_law(in + 0, in + 4, in + 6, in + 11, in + 15, out);
}

void wmr_circle_modified_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_g[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_g[j * NHGEN_LANES + (ptrdiff_t)l] = g[i * g_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_law(b_q, b_eta, b_c, b_g, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_law_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"g", 4, "k1,k2,k3,y2d", "gains k1, k2, k3 and the desired speed y2d"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_law_meta_ = {
    "circle_modified_law", "path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", 5, circle_modified_law_args_,
    1, {12, 1}, 12, 244,
};

const nhgen_kernel_meta *wmr_circle_modified_law_meta(void)
{
    return &circle_modified_law_meta_;
}

/* ---------------------------------------------------------------------------------------
 * circle_modified_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_circle_modified_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double xf = _c[0 * _ld];
    const double yf = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (33) */
    const double _tmp46 = x0 - xf;
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp47 = y0 - yf;
    const double _tmp4 = nhgen_sin(phi);
    const double _tmp6 = L*(L + 2*_tmp1*_tmp46 + 2*_tmp4*_tmp47) + x0*(x0 - 2*xf) + (xf*xf) + y0*(y0 - 2*yf) + (yf*yf);
    const double _tmp10 = (1.0/b);
    const double _tmp59 = theta_l_dot + theta_r_dot;
    const double _tmp19 = (1.0/(_tmp6*sqrt(_tmp6)));
    const double _tmp20 = L*_tmp19*(-_tmp1*_tmp47 + _tmp4*_tmp46);
    const double _tmp60 = theta_l_dot - theta_r_dot;
    const double _tmp61 = L*_tmp10;
    const double _tmp62 = _tmp46*_tmp61;
    const double _tmp25 = _tmp47*_tmp59 + _tmp60*_tmp62;
    const double _tmp63 = _tmp47*_tmp61;
    const double _tmp26 = _tmp46*_tmp59 - _tmp60*_tmp63;
    const double _tmp51 = (1.0/sqrt(_tmp6));
    const double _tmp54 = L*_tmp59 + _tmp1*_tmp26 + _tmp25*_tmp4;
    const double _tmp55 = (r*r);
    const double _tmp64 = (1.0/4.0)*_tmp55;
    const double _tmp31 = _tmp10*_tmp64*(_tmp20*_tmp54 + _tmp51*(_tmp1*_tmp25 - _tmp26*_tmp4));
    const double _tmp65 = L*_tmp1;
    const double _tmp32 = _tmp19*(-_tmp46 - _tmp65);
    const double _tmp66 = L*_tmp4;
    const double _tmp34 = _tmp19*(-_tmp47 - _tmp66);
    const double _tmp67 = _tmp10*_tmp60;
    const double _tmp35 = _tmp64*(_tmp1*(_tmp32*_tmp54 + _tmp51*(_tmp1*_tmp59 + _tmp66*_tmp67)) + _tmp4*(_tmp34*_tmp54 + _tmp51*(_tmp4*_tmp59 - _tmp65*_tmp67)));
    const double _tmp39 = (1.0/(b*b));
    const double _tmp58 = _tmp39*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp43 = I_w + _tmp64*(_tmp58 + m_c + 4*m_w);
    const double _tmp44 = _tmp64*(-_tmp58 + m_c);
    const double _tmp68 = (1.0/2.0)*r;
    const double _tmp69 = _tmp51*_tmp68;
    const double _tmp70 = (1.0/4.0)*_tmp39*_tmp60*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp69*(L + _tmp1*(_tmp46 + _tmp63) + _tmp4*(-_tmp62 + y0 - yf));
    _blk_Phi[1] = _tmp69*(L + _tmp1*(-_tmp63 + x0 - xf) + _tmp4*(_tmp47 + _tmp62));
    _blk_Phi[2] = _tmp68*(a1*(1 - a2) + a2);
    _blk_Phi[3] = _tmp68*(a1*(a2 + 1) - a2);
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = theta_l_dot*(-_tmp31 + _tmp35) + theta_r_dot*(_tmp31 + _tmp35);
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp43;
    _blk_Mr[1] = _tmp44;
    _blk_Mr[2] = _tmp44;
    _blk_Mr[3] = _tmp43;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp70*theta_l_dot;
    _blk_Vr[1] = _tmp70*theta_r_dot;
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
    /* Total ops: 141 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_circle_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_circle_modified_linearizing_torque(q, eta, v, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_circle_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_circle_modified_linearizing_torque(q + l, eta + l, v + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_circle_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_circle_modified_linearizing_torque(q, eta, v, c, p, out);
}

void wmr_circle_modified_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_circle_modified_linearizing_torque(in + 0, in + 4, in + 6, in + 8, in + 13, out);
}

void wmr_circle_modified_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_circle_modified_linearizing_torque(b_q, b_eta, b_v, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta circle_modified_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"c", 5, "xf,yf,R,a1,a2", "constants of the circle_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta circle_modified_linearizing_torque_meta_ = {
    "circle_modified_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified)", 5, circle_modified_linearizing_torque_args_,
    1, {2, 1}, 2, 141,
};

const nhgen_kernel_meta *wmr_circle_modified_linearizing_torque_meta(void)
{
    return &circle_modified_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_output: distance to a line and modified speed: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_output(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double C = _c[2 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (9) */
    const double _tmp0 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = theta_l_dot + theta_r_dot;
    const double _tmp4 = (1.0/2.0)*r;
    const double _tmp5 = (1.0/b);
    const double _tmp7 = theta_l_dot - theta_r_dot;
    const double _tmp6 = _tmp5*_tmp7;
    const double _tmp8 = L*_tmp6;
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = _tmp0*(A*(L*_tmp1 + x0) + B*(L*_tmp2 + y0) + C);
    _blk_out[1] = _tmp4*(_tmp3*a1 - _tmp7*a2*(1 - a1));
    _blk_out[2] = _tmp0*_tmp4*(_tmp1*(A*_tmp3 - B*_tmp8) + _tmp2*(A*_tmp8 + B*_tmp3));
    /* Total ops: 40 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_output(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_output(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_output(q, eta, c, p, out);
}

void wmr_line_modified_output_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_output(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_output(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_output_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_output_meta_ = {
    "line_modified_output", "distance to a line and modified speed: outputs and derivatives below r", 4, line_modified_output_args_,
    1, {3, 1}, 3, 40,
};

const nhgen_kernel_meta *wmr_line_modified_output_meta(void)
{
    return &line_modified_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_decoupling: decoupling matrix Phi (line_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = L/b;
    const double _tmp1 = B*_tmp0;
    const double _tmp2 = (1.0/2.0)*r;
    const double _tmp3 = _tmp2/sqrt((A*A) + (B*B));
    const double _tmp4 = _tmp3*nhgen_cos(phi);
    const double _tmp5 = A*_tmp0;
    const double _tmp6 = _tmp3*nhgen_sin(phi);
    const double _tmp7 = a1*a2;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp4*(A + _tmp1) + _tmp6*(B - _tmp5);
    _blk_out[1] = _tmp4*(A - _tmp1) + _tmp6*(B + _tmp5);
    _blk_out[2] = _tmp2*(-_tmp7 + a1 + a2);
    _blk_out[3] = _tmp2*(_tmp7 + a1 - a2);
    /* Total ops: 31 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_decoupling(q, eta, c, p, out);
}

void wmr_line_modified_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_decoupling(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_decoupling_meta_ = {
    "line_modified_decoupling", "decoupling matrix Phi (line_modified)", 4, line_modified_decoupling_args_,
    2, {2, 2}, 4, 31,
};

const nhgen_kernel_meta *wmr_line_modified_decoupling_meta(void)
{
    return &line_modified_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_drift: drift of y^(r) = drift + Phi u (line_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_drift(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (8) */
    const double _tmp0 = (1.0/b);
    const double _tmp6 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp9 = theta_l_dot + theta_r_dot;
    const double _tmp10 = theta_l_dot - theta_r_dot;
    const double _tmp11 = _tmp0*_tmp10;
    const double _tmp12 = L*_tmp11;
    const double _tmp13 = (1.0/2.0)*r;
    const double _tmp8 = _tmp13*_tmp6*((A*_tmp12 + B*_tmp9)*nhgen_cos(phi) - (A*_tmp9 - B*_tmp12)*nhgen_sin(phi));
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp11*_tmp13*_tmp8;
    /* Total ops: 28 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_drift(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_drift(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_drift(q, eta, c, p, out);
}

void wmr_line_modified_drift_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_drift(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_drift(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_drift_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_drift_meta_ = {
    "line_modified_drift", "drift of y^(r) = drift + Phi u (line_modified)", 4, line_modified_drift_args_,
    1, {2, 1}, 2, 28,
};

const nhgen_kernel_meta *wmr_line_modified_drift_meta(void)
{
    return &line_modified_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_det_decoupling: det Phi (line_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_det_decoupling(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (3) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp3 = a2*b;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/2.0)*(r*r)*(-_tmp3*(A*_tmp1 + B*_tmp0) + a1*(A*(-L*_tmp0 + _tmp1*a2*b) + B*(L*_tmp1 + _tmp0*_tmp3)))/(b*sqrt((A*A) + (B*B)));
    /* Total ops: 29 */
    _out[0 * _ld] = _blk_out[0];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_det_decoupling(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_det_decoupling(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_det_decoupling(q, eta, c, p, out);
}

void wmr_line_modified_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_det_decoupling(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_det_decoupling(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_det_decoupling_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_det_decoupling_meta_ = {
    "line_modified_det_decoupling", "det Phi (line_modified)", 4, line_modified_det_decoupling_args_,
    0, {1, 1}, 1, 29,
};

const nhgen_kernel_meta *wmr_line_modified_det_decoupling_meta(void)
{
    return &line_modified_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_det_factors: factors of det Phi (line_modified), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_det_factors(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (3) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp3 = a2*b;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = r;
    _blk_out[1] = -_tmp3*(A*_tmp1 + B*_tmp0) + a1*(A*(-L*_tmp0 + _tmp1*a2*b) + B*(L*_tmp1 + _tmp0*_tmp3));
    _blk_out[2] = b;
    _blk_out[3] = (A*A) + (B*B);
    /* Total ops: 22 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_det_factors(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_det_factors(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_det_factors(q, eta, c, p, out);
}

void wmr_line_modified_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_det_factors(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_det_factors(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_det_factors_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_det_factors_meta_ = {
    "line_modified_det_factors", "factors of det Phi (line_modified), ordered as the manifest's singular_set", 4, line_modified_det_factors_args_,
    1, {4, 1}, 4, 22,
};

const nhgen_kernel_meta *wmr_line_modified_det_factors_meta(void)
{
    return &line_modified_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_det_factors_D_q: Jacobian of the det Phi factors (line_modified) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_det_factors_D_q(const double *_q, const double *_eta, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_eta;
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp5 = a2*b;
    const double _tmp4 = (1.0/2.0)*r*(_tmp5*(A*_tmp2 - B*_tmp0) + a1*(-A*(L*_tmp0 + _tmp2*_tmp5) + B*(-L*_tmp2 + _tmp0*a2*b)))/b;
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[6] = _tmp4;
    _blk_out[7] = -_tmp4;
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
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_det_factors_D_q(q, eta, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_det_factors_D_q(q + l, eta + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_det_factors_D_q(q, eta, c, p, out);
}

void wmr_line_modified_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_det_factors_D_q(in + 0, in + 4, in + 6, in + 11, out);
}

void wmr_line_modified_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_det_factors_D_q(b_q, b_eta, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_det_factors_D_q_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_det_factors_D_q_meta_ = {
    "line_modified_det_factors_D_q", "Jacobian of the det Phi factors (line_modified) with respect to q", 4, line_modified_det_factors_D_q_args_,
    2, {4, 4}, 16, 23,
};

const nhgen_kernel_meta *wmr_line_modified_det_factors_D_q_meta(void)
{
    return &line_modified_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_law: path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_law(const double *_q, const double *_eta, const double *_c, const double *_g, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x0 = _q[0 * _ld];
    const double y0 = _q[1 * _ld];
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double C = _c[2 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double k1 = _g[0 * _ld];
    const double k2 = _g[1 * _ld];
    const double k3 = _g[2 * _ld];
    const double y2d = _g[3 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (47) */
    const double _tmp0 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp1 = nhgen_cos(phi);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp56 = L*_tmp1;
    const double _tmp57 = L*_tmp3;
    const double _tmp5 = _tmp0*(A*(_tmp56 + x0) + B*(_tmp57 + y0) + C);
    const double _tmp58 = theta_l_dot - theta_r_dot;
    const double _tmp59 = theta_l_dot + theta_r_dot;
    const double _tmp60 = (1.0/2.0)*r;
    const double _tmp9 = _tmp60*(-_tmp58*a2*(1 - a1) + _tmp59*a1);
    const double _tmp13 = (1.0/b);
    const double _tmp61 = L*_tmp13;
    const double _tmp62 = B*_tmp61;
    const double _tmp16 = A*_tmp59 - _tmp58*_tmp62;
    const double _tmp63 = A*_tmp61;
    const double _tmp19 = B*_tmp59 + _tmp58*_tmp63;
    const double _tmp64 = _tmp0*_tmp60;
    const double _tmp21 = _tmp64*(_tmp1*_tmp16 + _tmp19*_tmp3);
    const double _tmp22 = _tmp21*k1 + _tmp5*k2;
    const double _tmp23 = k3*(_tmp9 - y2d);
    const double _tmp26 = _tmp64*(_tmp1*(A - _tmp62) + _tmp3*(B + _tmp63));
    const double _tmp28 = a1*(1 - a2) + a2;
    const double _tmp31 = a1*(a2 + 1) - a2;
    const double _tmp32 = _tmp1*_tmp64*(A + _tmp62);
    const double _tmp33 = -B + _tmp63;
    const double _tmp65 = _tmp3*_tmp33*_tmp64 - _tmp32;
    const double _tmp66 = _tmp26*_tmp28;
    const double _tmp76 = _tmp31*_tmp65 + _tmp66;
    const double _tmp35 = -_tmp60*_tmp76;
    const double _tmp36 = (1.0/_tmp35);
    const double _tmp37 = _tmp64*(_tmp1*_tmp19 - _tmp16*_tmp3);
    const double _tmp38 = _tmp13*_tmp37*_tmp58*_tmp60 - _tmp22;
    const double _tmp68 = _tmp31*_tmp60;
    const double _tmp40 = _tmp36*(_tmp23*_tmp26 + _tmp38*_tmp68);
    const double _tmp69 = _tmp28*_tmp60;
    const double _tmp41 = _tmp36*(_tmp23*_tmp65 - _tmp38*_tmp69);
    const double _tmp42 = (r*r);
    const double _tmp70 = a2*b;
    const double _tmp71 = -_tmp1*_tmp70 + _tmp57;
    const double _tmp72 = _tmp3*_tmp70 + _tmp56;
    const double _tmp47 = _tmp70*(A*_tmp1 + B*_tmp3) + a1*(A*_tmp71 - B*_tmp72);
    const double _tmp48 = (1.0/(b*b));
    const double _tmp73 = _tmp48*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp74 = (1.0/4.0)*_tmp42;
    const double _tmp53 = _tmp74*(-_tmp73 + m_c);
    const double _tmp55 = I_w + _tmp74*(_tmp73 + m_c + 4*m_w);
    const double _tmp75 = (1.0/4.0)*_tmp48*_tmp58*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_out[12] = {0.0};
    _blk_out[0] = _tmp5;
    _blk_out[1] = _tmp9;
    _blk_out[2] = _tmp21;
    _blk_out[3] = -_tmp22;
    _blk_out[4] = -_tmp23;
    _blk_out[5] = _tmp40;
    _blk_out[6] = _tmp41;
    _blk_out[7] = _tmp35;
    _blk_out[8] = ((_tmp26*_tmp26) + (_tmp65*_tmp65) + _tmp74*((_tmp28*_tmp28) + (_tmp31*_tmp31)) + sqrt((((_tmp26 - _tmp69)*(_tmp26 - _tmp69)) + ((-_tmp65 + _tmp68)*(-_tmp65 + _tmp68)))*(((_tmp26 + _tmp69)*(_tmp26 + _tmp69)) + ((-_tmp65 - _tmp68)*(-_tmp65 - _tmp68)))))/fabs(_tmp76*r);
    _blk_out[9] = fabs(_tmp47)/sqrt((_tmp47*_tmp47) + ((_tmp70*(A*_tmp3 - B*_tmp1) + a1*(-A*_tmp72 - B*_tmp71))*(_tmp70*(A*_tmp3 - B*_tmp1) + a1*(-A*_tmp72 - B*_tmp71))));
    _blk_out[10] = _tmp40*_tmp55 + _tmp41*_tmp53 - _tmp75*theta_l_dot;
    _blk_out[11] = _tmp40*_tmp53 + _tmp41*_tmp55 + _tmp75*theta_r_dot;
    /* Total ops: 181 */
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
static void one_line_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    eval_line_modified_law(q, eta, c, g, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_law(q + l, eta + l, c + l, g + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out)
{
    one_line_modified_law(q, eta, c, g, p, out);
}

void wmr_line_modified_law_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_law(in + 0, in + 4, in + 6, in + 11, in + 15, out);
}

void wmr_line_modified_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_g[4 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
    double b_out[12 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 2; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_g[j * NHGEN_LANES + (ptrdiff_t)l] = g[i * g_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_law(b_q, b_eta, b_c, b_g, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 12; ++j)
                out[(i0 + l) * 12 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_law_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"g", 4, "k1,k2,k3,y2d", "gains k1, k2, k3 and the desired speed y2d"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_law_meta_ = {
    "line_modified_law", "path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque", 5, line_modified_law_args_,
    1, {12, 1}, 12, 181,
};

const nhgen_kernel_meta *wmr_line_modified_law_meta(void)
{
    return &line_modified_law_meta_;
}

/* ---------------------------------------------------------------------------------------
 * line_modified_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_line_modified_linearizing_torque(const double *_q, const double *_eta, const double *_v, const double *_c, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double theta_r = _q[2 * _ld];
    const double theta_l = _q[3 * _ld];
    const double theta_r_dot = _eta[0 * _ld];
    const double theta_l_dot = _eta[1 * _ld];
    const double A = _c[0 * _ld];
    const double B = _c[1 * _ld];
    const double a1 = _c[3 * _ld];
    const double a2 = _c[4 * _ld];
    const double m_c = _p[0 * _ld];
    const double m_w = _p[1 * _ld];
    const double I_c = _p[2 * _ld];
    const double I_w = _p[3 * _ld];
    const double I_m = _p[4 * _ld];
    const double d = _p[5 * _ld];
    const double b = _p[6 * _ld];
    const double r = _p[7 * _ld];
    const double L = _p[8 * _ld];
    /* Abbreviations */
    const double phi = (1.0/2.0)*r*(-theta_l + theta_r)/b;
    /* Intermediate terms (19) */
    const double _tmp0 = (1.0/b);
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp4 = (1.0/sqrt((A*A) + (B*B)));
    const double _tmp26 = theta_l_dot + theta_r_dot;
    const double _tmp27 = theta_l_dot - theta_r_dot;
    const double _tmp28 = L*_tmp0;
    const double _tmp29 = A*_tmp28;
    const double _tmp30 = nhgen_sin(phi);
    const double _tmp32 = B*_tmp28;
    const double _tmp33 = (1.0/2.0)*r;
    const double _tmp34 = _tmp33*_tmp4;
    const double _tmp15 = _tmp34*(_tmp3*(B*_tmp26 + _tmp27*_tmp29) - _tmp30*(A*_tmp26 - _tmp27*_tmp32));
    const double _tmp16 = (r*r);
    const double _tmp19 = (1.0/(b*b));
    const double _tmp35 = _tmp19*(I_c + 2*I_m + (d*d)*m_c);
    const double _tmp36 = (1.0/4.0)*_tmp16;
    const double _tmp23 = I_w + _tmp36*(_tmp35 + m_c + 4*m_w);
    const double _tmp24 = _tmp36*(-_tmp35 + m_c);
    const double _tmp37 = (1.0/4.0)*_tmp19*_tmp27*d*m_c*(r*r*r);
    /* Outputs */
    double _blk_Phi[4] = {0.0};
    _blk_Phi[0] = _tmp34*(_tmp3*(A + _tmp32) + _tmp30*(B - _tmp29));
    _blk_Phi[1] = _tmp34*(_tmp3*(A - _tmp32) + _tmp30*(B + _tmp29));
    _blk_Phi[2] = _tmp33*(a1*(1 - a2) + a2);
    _blk_Phi[3] = _tmp33*(a1*(a2 + 1) - a2);
    double _blk_drift[2] = {0.0};
    _blk_drift[0] = -_tmp0*_tmp15*_tmp27*_tmp33;
    double _blk_Mr[4] = {0.0};
    _blk_Mr[0] = _tmp23;
    _blk_Mr[1] = _tmp24;
    _blk_Mr[2] = _tmp24;
    _blk_Mr[3] = _tmp23;
    double _blk_Vr[2] = {0.0};
    _blk_Vr[0] = -_tmp37*theta_l_dot;
    _blk_Vr[1] = _tmp37*theta_r_dot;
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
    /* Total ops: 76 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_line_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    eval_line_modified_linearizing_torque(q, eta, v, c, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_line_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_line_modified_linearizing_torque(q + l, eta + l, v + l, c + l, p + l, out + l, NHGEN_LANES);
}

void wmr_line_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out)
{
    one_line_modified_linearizing_torque(q, eta, v, c, p, out);
}

void wmr_line_modified_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_line_modified_linearizing_torque(in + 0, in + 4, in + 6, in + 8, in + 13, out);
}

void wmr_line_modified_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[4 * NHGEN_LANES];
    double b_eta[2 * NHGEN_LANES];
    double b_v[2 * NHGEN_LANES];
    double b_c[5 * NHGEN_LANES];
    double b_p[9 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_c[j * NHGEN_LANES + (ptrdiff_t)l] = c[i * c_stride + j];
            for (ptrdiff_t j = 0; j < 9; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_line_modified_linearizing_torque(b_q, b_eta, b_v, b_c, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta line_modified_linearizing_torque_args_[] = {
    {"q", 4, "x0,y0,theta_r,theta_l", "generalized coordinates"},
    {"eta", 2, "theta_r_dot,theta_l_dot", "independent speeds, q' = S(q) eta"},
    {"v", 2, "v1,v2", "commanded highest output derivatives y^(r)"},
    {"c", 5, "A,B,C,a1,a2", "constants of the line_modified outputs"},
    {"p", 9, "m_c,m_w,I_c,I_w,I_m,d,b,r,L", "model parameters"},
};

static const nhgen_kernel_meta line_modified_linearizing_torque_meta_ = {
    "line_modified_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified)", 5, line_modified_linearizing_torque_args_,
    1, {2, 1}, 2, 76,
};

const nhgen_kernel_meta *wmr_line_modified_linearizing_torque_meta(void)
{
    return &line_modified_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[WMR_N_KERNELS] = {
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
    &observables_meta_,
    &state_from_pose_meta_,
    &heading_turn_meta_,
    &lookahead_output_meta_,
    &lookahead_decoupling_meta_,
    &lookahead_drift_meta_,
    &lookahead_det_decoupling_meta_,
    &lookahead_det_factors_meta_,
    &lookahead_det_factors_D_q_meta_,
    &lookahead_linearizing_torque_meta_,
    &circle_output_meta_,
    &circle_decoupling_meta_,
    &circle_drift_meta_,
    &circle_det_decoupling_meta_,
    &circle_det_factors_meta_,
    &circle_det_factors_D_q_meta_,
    &circle_law_meta_,
    &circle_linearizing_torque_meta_,
    &line_output_meta_,
    &line_decoupling_meta_,
    &line_drift_meta_,
    &line_det_decoupling_meta_,
    &line_det_factors_meta_,
    &line_det_factors_D_q_meta_,
    &line_law_meta_,
    &line_linearizing_torque_meta_,
    &circle_modified_output_meta_,
    &circle_modified_decoupling_meta_,
    &circle_modified_drift_meta_,
    &circle_modified_det_decoupling_meta_,
    &circle_modified_det_factors_meta_,
    &circle_modified_det_factors_D_q_meta_,
    &circle_modified_law_meta_,
    &circle_modified_linearizing_torque_meta_,
    &line_modified_output_meta_,
    &line_modified_decoupling_meta_,
    &line_modified_drift_meta_,
    &line_modified_det_decoupling_meta_,
    &line_modified_det_factors_meta_,
    &line_modified_det_factors_D_q_meta_,
    &line_modified_law_meta_,
    &line_modified_linearizing_torque_meta_,
};

const nhgen_kernel_meta *wmr_kernel_meta(size_t i)
{
    return i < WMR_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[WMR_NP] = {
    9.6, /* m_c [kg] */
    0.5, /* m_w [kg] */
    0.08, /* I_c [kg m^2] */
    0.0016, /* I_w [kg m^2] */
    0.0008, /* I_m [kg m^2] */
    0.05, /* d [m] */
    0.3, /* b [m] */
    0.08, /* r [m] */
    0.2, /* L [m] */
};

static const nhgen_model_meta model_meta_ = {
    "wmr", WMR_NQ, WMR_NETA, WMR_NTAU, WMR_NP, WMR_N_KERNELS,
    "x0,y0,theta_r,theta_l",
    "theta_r_dot,theta_l_dot",
    "tau_r,tau_l",
    "m_c,m_w,I_c,I_w,I_m,d,b,r,L",
    defaults_,
};

const nhgen_model_meta *wmr_model_meta(void)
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
    enum { NX = WMR_NX * 1, Q = WMR_NQ * 1 };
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
    enum { NX = WMR_NX * NHGEN_LANES, Q = WMR_NQ * NHGEN_LANES };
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

size_t wmr_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[WMR_NX];
    for (ptrdiff_t j = 0; j < WMR_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < WMR_NETA; ++j)
        x[WMR_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, WMR_NX))
            return k;
        for (ptrdiff_t j = 0; j < WMR_NX; ++j)
            out[(ptrdiff_t)k * WMR_NX + j] = x[j];
    }
    return nsteps;
}

void wmr_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[WMR_NX * NHGEN_LANES], b_tau[WMR_NTAU * NHGEN_LANES];
    double b_p[WMR_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < WMR_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < WMR_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < WMR_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < WMR_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * WMR_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < WMR_NX; ++j)
                x_final[(i0 + l) * WMR_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}

/* ---------------------------------------------------------------------------------------
 * Path-following stepper: rows through control instants with the law held in C
 *
 * Each row advances from its instant k[i] towards kend, one control instant at a time:
 * observables; the hand-back test of a temporary path (remaining arc); the segment-end test;
 * y1 to the desired path and the generator's trigger; a1, a2 of the modified output; the
 * generated <family>_law (outputs, v, u, tau, det/cond Phi, normalised factors); the
 * monitor's tests and the torque bound; RK4 of the plant over the period with tau held.
 * An instant at which Python has a decision to take, or might have one (a test within
 * PF_MARGIN of its threshold), is not applied: the row stops there with why[i] saying
 * which test (PF_STOP_*), and the runtime takes that instant itself, exactly as without the
 * stepper (runtime/controllers/stepper.py). Every `every`-th instant is recorded as
 * [x, tau, diagnostics] in rec (n, cap, PF_NREC; rec NULL: none); `last` (NULL: not kept)
 * holds the latest instant applied. With `track` the metrics of runtime/metrics.py:Tracker
 * are accumulated per row (PF_T_*), and a row beyond the batch's distance bound stops (far).
 * Memory is field-major (PF_NF, mem_ld), fields PF_M_*; settings (n, PF_NS), PF_S_*.
 *
 * Eight rows or more go through a lane block (pf_run_block): NHGEN_LANES rows stored
 * entry-major, the generated kernels (observables, <family>_law, RK4 of forward_dynamics)
 * called once per instant for the whole block -- the loops the compiler vectorizes across
 * the rows, with the same bits as the one-row call (same operations, no FMA contraction) --
 * and the tests taken lane by lane, after the instant's libm calls of every lane (atan2,
 * hypot, cos and sin, kept in libm for the bits of the Python controller; one call after
 * the other, so that the processor overlaps them); a lane whose row stops takes the next
 * row. Fewer rows go one at a time (pf_run_one, the same code with one lane). Nothing is
 * built for the records when none is kept (rec and last NULL: a sweep).
 * ------------------------------------------------------------------------------------- */
enum {
    PF_M_segment = 0,
    PF_M_dk = 1,
    PF_M_da = 2,
    PF_M_db = 3,
    PF_M_dc = 4,
    PF_M_dd = 5,
    PF_M_dthr = 6,
    PF_M_temp = 7,
    PF_M_tx = 8,
    PF_M_ty = 9,
    PF_M_tR = 10,
    PF_M_ts = 11,
    PF_M_t_angle = 12,
    PF_M_case = 13,
    PF_M_sigma = 14,
    PF_M_a1 = 15,
    PF_M_a2 = 16,
    PF_M_det_prev = 17,
    PF_M_n_temporary = 18,
    PF_M_n_hand_back = 19,
    PF_NF = 20
};
enum {
    PF_S_k1 = 0,
    PF_S_k2 = 1,
    PF_S_k3 = 2,
    PF_S_y2d = 3,
    PF_S_a1_min = 4,
    PF_S_gen = 5,
    PF_S_mod = 6,
    PF_S_hand_back = 7,
    PF_S_cond_max = 8,
    PF_S_factor_min = 9,
    PF_S_torque_max = 10,
    PF_S_end_kind = 11,
    PF_S_end1 = 12,
    PF_S_end2 = 13,
    PF_S_end3 = 14,
    PF_S_end4 = 15,
    PF_S_end5 = 16,
    PF_S_end6 = 17,
    PF_S_end7 = 18,
    PF_NS = 19
};
enum {
    PF_STOP_end = 0,
    PF_STOP_segment = 1,
    PF_STOP_hand_back = 2,
    PF_STOP_trigger = 3,
    PF_STOP_turn_side = 4,
    PF_STOP_monitor = 5,
    PF_STOP_torque = 6,
    PF_STOP_non_finite = 7,
    PF_STOP_full = 8,
    PF_STOP_far = 9,
    PF_NREC = 21
};

#define PF_PI 3.141592653589793
#define PF_TWO_PI 6.283185307179586
/* a test closer than this (relative) to its threshold goes to Python */
#define PF_MARGIN 1e-9

/* x mod 2 pi with the sign of 2 pi, as Python's % and numpy.mod */
static double pf_mod2pi(const double x)
{
    double r = fmod(x, PF_TWO_PI);
    if (r != 0.0) {
        if (r < 0.0)
            r += PF_TWO_PI;
    } else {
        r = 0.0;
    }
    return r;
}

/* runtime/paths.py:project for one primitive pr = (kind, a, b, c, d), a circle's
   rho = hypot(px - a, py - b) given (computed beforehand: the stepper takes the libm calls of
   a block's lanes one after the other) */
static inline void pf_project_rho(const double *pr, const double px, const double py,
                                  const double rho, double *dist, double *tx, double *ty)
{
    if (pr[0] == 1.0) {
        *dist = -(px - pr[1]) * pr[4] + (py - pr[2]) * pr[3];
        *tx = pr[3];
        *ty = pr[4];
        return;
    }
    const double ex = px - pr[1], ey = py - pr[2];
    const int pos = rho > 0.0;
    const double safe = pos ? rho : 1.0;
    const double erx = pos ? ex / safe : 1.0, ery = ey / safe;
    *dist = rho - pr[3];
    *tx = -pr[4] * ery;
    *ty = pr[4] * erx;
}

/* runtime/paths.py:project for one primitive pr = (kind, a, b, c, d) */
static void pf_project(const double *pr, const double px, const double py, double *dist,
                       double *tx, double *ty)
{
    pf_project_rho(pr, px, py, pr[0] == 1.0 ? 0.0 : hypot(px - pr[1], py - pr[2]), dist, tx,
                   ty);
}

/* Progress along the active segment minus its length (>= 0: the end is reached), as
   runtime/paths.py:Segment.progress (settings end_kind, end1..end7). */
static double pf_past_end(const double *s, const double px, const double py)
{
    if (s[PF_S_end_kind] == 1.0)  /* line: point, direction, start abscissa; length end7 */
        return (((px - s[PF_S_end1]) * s[PF_S_end3] + (py - s[PF_S_end2]) * s[PF_S_end4])
                - s[PF_S_end5]) - s[PF_S_end7];
    /* arc: centre, sense, start angle, gap, radius; length end7 */
    const double da = s[PF_S_end3] * (atan2(py - s[PF_S_end2], px - s[PF_S_end1]) - s[PF_S_end4]);
    const double gap = s[PF_S_end5];
    double m = fmod(da + gap, PF_TWO_PI);
    if (m != 0.0 && m < 0.0)
        m += PF_TWO_PI;
    return (m - gap) * s[PF_S_end6] - s[PF_S_end7];
}

/* Where each family's law kernel puts its blocks (family index: 2 line? + modified?). */
static const int PF_Y1[4] = {0, 0, 0, 0};
static const int PF_Y2[4] = {1, 1, 1, 1};
static const int PF_Y1D[4] = {2, 2, 2, 2};
static const int PF_V[4] = {3, 3, 3, 3};
static const int PF_DET[4] = {7, 7, 7, 7};
static const int PF_COND[4] = {8, 8, 8, 8};
static const int PF_FAC[4] = {9, 9, 9, 9};
static const int PF_NFAC[4] = {1, 1, 1, 1};
static const int PF_TAU[4] = {10, 10, 10, 10};

/* The metrics of runtime/metrics.py:Tracker accumulated over the instants applied, per row
   (track, (n, PF_NT)): inputs sd, ss (settle distance and speed), y2d, dmax (the batch's
   distance bound), then the tracker's row fields. */
enum {
    PF_T_sd = 0,
    PF_T_ss = 1,
    PF_T_y2d = 2,
    PF_T_dmax = 3,
    PF_T_last_bad = 4,
    PF_T_last_ok = 5,
    PF_T_peak = 6,
    PF_T_last_y1 = 7,
    PF_T_last_ev = 8,
    PF_T_proj_sum = 9,
    PF_T_proj_cnt = 10,
    PF_T_samples = 11,
    PF_NT = 12
};
/* runtime/metrics.py:Tracker.add_many for one instant kk of one row: settled, the last
   unsettled instant, peak |tau|, the last errors, the samples and, in the tail, the heading
   projection. */
static void pf_track(double *restrict tr, const long kk, const long tail_from, const double y1,
                     const double ev, const double peak, const double proj)
{
    const int ok = fabs(y1) < tr[PF_T_sd] && fabs(ev) < tr[PF_T_ss];
    tr[PF_T_last_ok] = ok ? 1.0 : 0.0;
    if (!ok && (double)kk > tr[PF_T_last_bad])
        tr[PF_T_last_bad] = (double)kk;
    if (peak > tr[PF_T_peak])
        tr[PF_T_peak] = peak;
    tr[PF_T_last_y1] = y1;
    tr[PF_T_last_ev] = ev;
    tr[PF_T_samples] += 1.0;
    if (kk >= tail_from) {
        tr[PF_T_proj_sum] += proj;
        tr[PF_T_proj_cnt] += 1.0;
    }
}

static size_t pf_run_one(const size_t i0, const size_t i1, const ptrdiff_t ld,
        double *restrict x, double *restrict mem, const double *restrict pc,
        const double *restrict pp, const double *restrict set, long *restrict k,
        const long kend, const double h, const long substeps, const long every,
        double *restrict rec, const long cap, long *restrict nrec, double *restrict last,
        int *restrict why, double *restrict track, const long tail_from)
{
    enum { L = 1, NX = WMR_NX, NQ = WMR_NQ, NP = WMR_NP,
           NTAU = WMR_NTAU, NOB = 14, W = 12 };
    const double hsub = h / (double)substeps;
    double bx[NX * L], bxn[NX * L], bpc[NP * L], bpp[NP * L], bg[4 * L], bc[5 * L] = {0.0};
    double btau[NTAU * L] = {0.0}, ob[NOB * L], obp[NOB * L], law[4][W * L];
    double m[PF_NF * L], sigma[L] = {0.0}, a1[L] = {0.0}, a2[L] = {0.0}, y1d[L] = {0.0};
    double mt[3 * L] = {0.0}, tg[4 * L] = {0.0};
    double ang[L], rho_d[L], rho_a[L], rho_t[L], cs[L], sn[L];  /* libm results, by lane */
    const double *s[L];
    size_t row[L], next = i0, stopped = 0;
    long kk[L];
    int act[L], stop[L], fam[L], same[L], tg_ok[L];
#define PF_LOAD(l_, i_)                                                             \
    do {                                                                            \
        const ptrdiff_t ln = (l_);                                                  \
        const size_t in = (i_);                                                     \
        row[ln] = in;                                                               \
        s[ln] = set + in * PF_NS;                                                   \
        for (ptrdiff_t j = 0; j < NX; ++j)                                          \
            bx[j * L + ln] = x[in * NX + j];                                        \
        for (ptrdiff_t j = 0; j < NP; ++j) {                                        \
            bpc[j * L + ln] = pc[in * NP + j];                                      \
            bpp[j * L + ln] = pp[in * NP + j];                                      \
        }                                                                           \
        for (ptrdiff_t j = 0; j < 4; ++j)                                           \
            bg[j * L + ln] = s[ln][PF_S_k1 + j]; /* k1, k2, k3, y2d */              \
        for (ptrdiff_t f = 0; f < PF_NF; ++f)                                       \
            m[f * L + ln] = mem[f * ld + (ptrdiff_t)in];                            \
        kk[ln] = k[in];                                                             \
        same[ln] = memcmp(pc + in * NP, pp + in * NP, NP * sizeof(double)) == 0;    \
        stop[ln] = PF_STOP_end;                                                     \
        fam[ln] = 0;                                                                \
        tg_ok[ln] = 0;                                                              \
    } while (0)
    for (ptrdiff_t l = 0; l < L; ++l) {  /* a copy of the first row until a lane takes one */
        PF_LOAD(l, i0);
        act[l] = 0;
    }
    int held[L] = {0};
    for (;;) {
        /* a lane whose row stopped hands it back and takes the next row that has instants
           left (a row at kend already is left as it is, why = end) */
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (act[l])
                continue;
            if (held[l]) {
                const size_t i = row[l];
                for (ptrdiff_t j = 0; j < NX; ++j)
                    x[i * NX + j] = bx[j * L + l];
                for (ptrdiff_t f = 0; f < PF_NF; ++f)
                    mem[f * ld + (ptrdiff_t)i] = m[f * L + l];
                k[i] = kk[l];
                why[i] = stop[l];
                stopped += stop[l] != PF_STOP_end;
                held[l] = 0;
            }
            for (; next < i1 && !held[l]; ++next) {
                if (k[next] >= kend) {
                    why[next] = PF_STOP_end;
                    continue;
                }
                PF_LOAD(l, next);
                held[l] = act[l] = 1;
            }
        }
#undef PF_LOAD
        int live = 0, present = 0, other = 0;
        for (ptrdiff_t l = 0; l < L; ++l) {
            live |= act[l];
            other |= act[l] && !same[l];
        }
        if (!live)
            break;
        one_observables(bx, bx + NQ * L, bpc, ob);
        if (track && other)  /* the plant's observables, where its parameters differ */
            one_observables(bx, bx + NQ * L, bpp, obp);
#define PF_HALT(code) { stop[l] = (code); act[l] = 0; continue; }
#define PF_M(f) m[PF_M_##f * L + l]
#define PF_OB(j) ob[(j) * L + l]
        /* the instant's libm calls first, lane after lane with nothing in between (independent
           calls: the processor overlaps them), the same calls on the same operands as
           pf_project and the tests below: a temporary path's angle, the projections' hypot,
           the heading's cosine and sine */
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double px = PF_OB(8), py = PF_OB(8 + 1);
            const int T = PF_M(temp) == 1.0;
            if (T)
                ang[l] = atan2(py - PF_M(ty), px - PF_M(tx));
            rho_d[l] = PF_M(dk) == 1.0 ? 0.0 : hypot(px - PF_M(da), py - PF_M(db));
            if (s[l][PF_S_mod] != 0.0) {
                const double phi = PF_OB(0);
                cs[l] = cos(phi);
                sn[l] = sin(phi);
                const double cx = T ? PF_M(tx) : PF_M(da), cy = T ? PF_M(ty) : PF_M(db);
                rho_a[l] = T || PF_M(dk) != 1.0
                    ? hypot(PF_OB(6) - cx, PF_OB(6 + 1) - cy) : 0.0;
                rho_t[l] = T ? hypot(px - cx, py - cy) : 0.0;
            }
        }
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double *sl = s[l];
            if (rec && (kk[l] % every) == 0 && nrec[row[l]] >= cap)
                PF_HALT(PF_STOP_full)
            const double px = PF_OB(8), py = PF_OB(8 + 1);
            const int T = PF_M(temp) == 1.0;
            sigma[l] = PF_M(sigma);
            if (T) {  /* runtime/temporary_path.py:arc_to and the hand-back rule */
                const double s_new = pf_mod2pi(PF_M(ts) * (PF_M(t_angle) - ang[l]));
                if (s_new <= sl[PF_S_hand_back] + PF_MARGIN || s_new - sigma[l] > PF_PI - PF_MARGIN)
                    PF_HALT(PF_STOP_hand_back)
                sigma[l] = s_new;
            } else if (sl[PF_S_end_kind] != 0.0
                       && pf_past_end(sl, px, py) >= -PF_MARGIN * (1.0 + sl[PF_S_end7])) {
                PF_HALT(PF_STOP_segment)
            }
            const double desired[5] = {PF_M(dk), PF_M(da), PF_M(db), PF_M(dc), PF_M(dd)};
            double xix, xiy;
            pf_project_rho(desired, px, py, rho_d[l], &y1d[l], &xix, &xiy);
            if (!T && sl[PF_S_gen] != 0.0 && !(fabs(y1d[l]) <= PF_M(dthr) * (1.0 - PF_MARGIN)))
                PF_HALT(PF_STOP_trigger)
            const double active[5] = {T ? 0.0 : PF_M(dk), T ? PF_M(tx) : PF_M(da),
                                      T ? PF_M(ty) : PF_M(db), T ? PF_M(tR) : PF_M(dc),
                                      T ? PF_M(ts) : PF_M(dd)};
            const int mod = sl[PF_S_mod] != 0.0;
            a1[l] = PF_M(a1);
            a2[l] = PF_M(a2);
            tg_ok[l] = 0;
            if (mod) {  /* a1 at the axle's closest point, a2 at the look-ahead point's */
                const double ux = cs[l], uy = sn[l];
                double d0, x0x, x0y;
                pf_project_rho(active, PF_OB(6), PF_OB(6 + 1), rho_a[l], &d0,
                               &x0x, &x0y);
                a1[l] = 0.5 * (1.0 + x0x * ux + x0y * uy);
                /* on the desired path, the tangent at the axle and the heading the tracker's
                   projection takes (below) */
                tg_ok[l] = !T;
                tg[0 * L + l] = x0x;
                tg[1 * L + l] = x0y;
                tg[2 * L + l] = ux;
                tg[3 * L + l] = uy;
                if (a1[l] < sl[PF_S_a1_min])
                    a1[l] = sl[PF_S_a1_min];
                if (T)
                    pf_project_rho(active, px, py, rho_t[l], &d0, &xix, &xiy);
                const double cross = ux * xiy - uy * xix;
                if (fabs(cross) < PF_MARGIN)
                    PF_HALT(PF_STOP_turn_side)
                a2[l] = cross >= 0.0 ? 1.0 : -1.0;
            }
            const int line = !T && PF_M(dk) == 1.0;
            /* runtime/paths.py:kernel_constants, then a1, a2 */
            bc[0 * L + l] = line ? -active[4] : active[1];
            bc[1 * L + l] = line ? active[3] : active[2];
            bc[2 * L + l] = line ? active[4] * active[1] - active[3] * active[2] : active[3];
            bc[3 * L + l] = a1[l];
            bc[4 * L + l] = a2[l];
            fam[l] = (line ? 2 : 0) + (mod ? 1 : 0);
            present |= 1 << fam[l];
#undef PF_OB
        }
        if (present & (1 << 0))
            one_circle_law(bx, bx + NQ * L, bc, bg, bpc, law[0]);
        if (present & (1 << 1))
            one_circle_modified_law(bx, bx + NQ * L, bc, bg, bpc, law[1]);
        if (present & (1 << 2))
            one_line_law(bx, bx + NQ * L, bc, bg, bpc, law[2]);
        if (present & (1 << 3))
            one_line_modified_law(bx, bx + NQ * L, bc, bg, bpc, law[3]);
        live = 0;
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double *sl = s[l];
            const double *out = law[fam[l]];
#define PF_OUT(j) out[(j) * L + l]
            const double det = PF_OUT(PF_DET[fam[l]]), cond = PF_OUT(PF_COND[fam[l]]);
            double smin = INFINITY;
            for (int j = 0; j < PF_NFAC[fam[l]]; ++j) {
                double f = PF_OUT(PF_FAC[fam[l]] + j);
                if (f != f)
                    f = 0.0;  /* 0/0 and inf/inf: vanished (runtime/singularity.py) */
                if (f < smin)
                    smin = f;
            }
            /* runtime/singularity.py:SingularityMonitor.codes, with the margin */
            const double dp = PF_M(det_prev);
            const int crossed = dp == dp && dp != 0.0 && ((det > 0.0) != (dp > 0.0));
            if (!(det - det == 0.0) || det == 0.0 || crossed
                || !(cond <= sl[PF_S_cond_max] * (1.0 - PF_MARGIN))
                || !(smin >= sl[PF_S_factor_min] * (1.0 + PF_MARGIN)))
                PF_HALT(PF_STOP_monitor)
            int big = 0;
            double peak = 0.0;
            for (ptrdiff_t j = 0; j < NTAU; ++j) {
                const double tj = PF_OUT(PF_TAU[fam[l]] + j);
                btau[j * L + l] = tj;
                big |= !(fabs(tj) <= sl[PF_S_torque_max] * (1.0 - PF_MARGIN));
                peak = fabs(tj) > peak ? fabs(tj) : peak;
            }
            if (big)
                PF_HALT(PF_STOP_torque)
#undef PF_OUT
            if (track) {  /* runtime/metrics.py:Tracker.add, with the plant's observables */
                const double *tr = track + row[l] * PF_NT;
                const double *po = same[l] ? ob : obp;
                const double ev = po[1 * L + l] - tr[PF_T_y2d];
                double proj = 0.0;
                if (kk[l] >= tail_from && same[l] && tg_ok[l]) {  /* as computed for a1 */
                    proj = tg[0 * L + l] * tg[2 * L + l] + tg[1 * L + l] * tg[3 * L + l];
                } else if (kk[l] >= tail_from) {  /* heading on the desired path's tangent at
                                                      the axle */
                    const double desired[5] = {PF_M(dk), PF_M(da), PF_M(db), PF_M(dc), PF_M(dd)};
                    const double php = po[0 * L + l];
                    double d0, tgx, tgy;
                    pf_project(desired, po[6 * L + l], po[(6 + 1) * L + l],
                               &d0, &tgx, &tgy);
                    proj = tgx * cos(php) + tgy * sin(php);
                }
                mt[0 * L + l] = ev;
                mt[1 * L + l] = peak;
                mt[2 * L + l] = proj;
            }
            live = 1;
        }
        if (!live)
            continue;
        for (ptrdiff_t j = 0; j < NX * L; ++j)
            bxn[j] = bx[j];
        for (long j = 0; j < substeps; ++j)
            rk4_one(bxn, btau, bpp, hsub);
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            int finite = 1;
            for (ptrdiff_t j = 0; j < NX; ++j)
                finite &= bxn[j * L + l] - bxn[j * L + l] == 0.0;
            if (!finite)
                PF_HALT(PF_STOP_non_finite)
            /* the instant is taken: record it and its metrics, then (unless the row went
               beyond the distance bound) commit memory and state */
            const double *out = law[fam[l]];
            const int fa = fam[l];
            PF_M(sigma) = sigma[l];
            PF_M(a1) = a1[l];
            PF_M(a2) = a2[l];
            const int keep = rec && (kk[l] % every) == 0;
            if (last || keep) {  /* the record row, only where it is kept (a sweep: never) */
                double r[PF_NREC];
                for (ptrdiff_t j = 0; j < NX; ++j)
                    r[j] = bx[j * L + l];
                for (ptrdiff_t j = 0; j < NTAU; ++j)
                    r[NX + j] = btau[j * L + l];
                double *dg = r + NX + NTAU;
                dg[0] = y1d[l];
                dg[1] = out[PF_Y1[fa] * L + l];
                dg[2] = out[PF_Y1D[fa] * L + l];
                dg[3] = out[PF_Y2[fa] * L + l];
                dg[4] = out[PF_DET[fa] * L + l];
                dg[5] = out[PF_COND[fa] * L + l];
                dg[6] = PF_M(temp);
                dg[7] = PF_M(segment);
                dg[8] = PF_M(case);
                dg[9] = a1[l];
                dg[10] = a2[l];
                dg[11] = out[PF_V[fa] * L + l];
                dg[12] = out[(PF_V[fa] + 1) * L + l];
                if (last)
                    for (ptrdiff_t j = 0; j < PF_NREC; ++j)
                        last[row[l] * PF_NREC + j] = r[j];
                if (keep) {
                    double *dst = rec + ((ptrdiff_t)row[l] * cap + nrec[row[l]]) * PF_NREC;
                    for (ptrdiff_t j = 0; j < PF_NREC; ++j)
                        dst[j] = r[j];
                    nrec[row[l]] += 1;
                }
            }
            if (track) {
                double *tr = track + row[l] * PF_NT;
                pf_track(tr, kk[l], tail_from, y1d[l], mt[0 * L + l], mt[1 * L + l],
                         mt[2 * L + l]);
                if (!(fabs(y1d[l]) <= tr[PF_T_dmax]))  /* diverged: counted, not applied */
                    PF_HALT(PF_STOP_far)
            }
            PF_M(det_prev) = out[PF_DET[fa] * L + l];
            for (ptrdiff_t j = 0; j < NX; ++j)
                bx[j * L + l] = bxn[j * L + l];
            kk[l] += 1;
            if (kk[l] >= kend)
                act[l] = 0;  /* stop stays PF_STOP_end */
        }
#undef PF_M
#undef PF_HALT
    }
    return stopped;
}

static size_t pf_run_block(const size_t i0, const size_t i1, const ptrdiff_t ld,
        double *restrict x, double *restrict mem, const double *restrict pc,
        const double *restrict pp, const double *restrict set, long *restrict k,
        const long kend, const double h, const long substeps, const long every,
        double *restrict rec, const long cap, long *restrict nrec, double *restrict last,
        int *restrict why, double *restrict track, const long tail_from)
{
    enum { L = NHGEN_LANES, NX = WMR_NX, NQ = WMR_NQ, NP = WMR_NP,
           NTAU = WMR_NTAU, NOB = 14, W = 12 };
    const double hsub = h / (double)substeps;
    double bx[NX * L], bxn[NX * L], bpc[NP * L], bpp[NP * L], bg[4 * L], bc[5 * L] = {0.0};
    double btau[NTAU * L] = {0.0}, ob[NOB * L], obp[NOB * L], law[4][W * L];
    double m[PF_NF * L], sigma[L] = {0.0}, a1[L] = {0.0}, a2[L] = {0.0}, y1d[L] = {0.0};
    double mt[3 * L] = {0.0}, tg[4 * L] = {0.0};
    double ang[L], rho_d[L], rho_a[L], rho_t[L], cs[L], sn[L];  /* libm results, by lane */
    const double *s[L];
    size_t row[L], next = i0, stopped = 0;
    long kk[L];
    int act[L], stop[L], fam[L], same[L], tg_ok[L];
#define PF_LOAD(l_, i_)                                                             \
    do {                                                                            \
        const ptrdiff_t ln = (l_);                                                  \
        const size_t in = (i_);                                                     \
        row[ln] = in;                                                               \
        s[ln] = set + in * PF_NS;                                                   \
        for (ptrdiff_t j = 0; j < NX; ++j)                                          \
            bx[j * L + ln] = x[in * NX + j];                                        \
        for (ptrdiff_t j = 0; j < NP; ++j) {                                        \
            bpc[j * L + ln] = pc[in * NP + j];                                      \
            bpp[j * L + ln] = pp[in * NP + j];                                      \
        }                                                                           \
        for (ptrdiff_t j = 0; j < 4; ++j)                                           \
            bg[j * L + ln] = s[ln][PF_S_k1 + j]; /* k1, k2, k3, y2d */              \
        for (ptrdiff_t f = 0; f < PF_NF; ++f)                                       \
            m[f * L + ln] = mem[f * ld + (ptrdiff_t)in];                            \
        kk[ln] = k[in];                                                             \
        same[ln] = memcmp(pc + in * NP, pp + in * NP, NP * sizeof(double)) == 0;    \
        stop[ln] = PF_STOP_end;                                                     \
        fam[ln] = 0;                                                                \
        tg_ok[ln] = 0;                                                              \
    } while (0)
    for (ptrdiff_t l = 0; l < L; ++l) {  /* a copy of the first row until a lane takes one */
        PF_LOAD(l, i0);
        act[l] = 0;
    }
    int held[L] = {0};
    for (;;) {
        /* a lane whose row stopped hands it back and takes the next row that has instants
           left (a row at kend already is left as it is, why = end) */
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (act[l])
                continue;
            if (held[l]) {
                const size_t i = row[l];
                for (ptrdiff_t j = 0; j < NX; ++j)
                    x[i * NX + j] = bx[j * L + l];
                for (ptrdiff_t f = 0; f < PF_NF; ++f)
                    mem[f * ld + (ptrdiff_t)i] = m[f * L + l];
                k[i] = kk[l];
                why[i] = stop[l];
                stopped += stop[l] != PF_STOP_end;
                held[l] = 0;
            }
            for (; next < i1 && !held[l]; ++next) {
                if (k[next] >= kend) {
                    why[next] = PF_STOP_end;
                    continue;
                }
                PF_LOAD(l, next);
                held[l] = act[l] = 1;
            }
        }
#undef PF_LOAD
        int live = 0, present = 0, other = 0;
        for (ptrdiff_t l = 0; l < L; ++l) {
            live |= act[l];
            other |= act[l] && !same[l];
        }
        if (!live)
            break;
        block_observables(bx, bx + NQ * L, bpc, ob);
        if (track && other)  /* the plant's observables, where its parameters differ */
            block_observables(bx, bx + NQ * L, bpp, obp);
#define PF_HALT(code) { stop[l] = (code); act[l] = 0; continue; }
#define PF_M(f) m[PF_M_##f * L + l]
#define PF_OB(j) ob[(j) * L + l]
        /* the instant's libm calls first, lane after lane with nothing in between (independent
           calls: the processor overlaps them), the same calls on the same operands as
           pf_project and the tests below: a temporary path's angle, the projections' hypot,
           the heading's cosine and sine */
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double px = PF_OB(8), py = PF_OB(8 + 1);
            const int T = PF_M(temp) == 1.0;
            if (T)
                ang[l] = atan2(py - PF_M(ty), px - PF_M(tx));
            rho_d[l] = PF_M(dk) == 1.0 ? 0.0 : hypot(px - PF_M(da), py - PF_M(db));
            if (s[l][PF_S_mod] != 0.0) {
                const double phi = PF_OB(0);
                cs[l] = cos(phi);
                sn[l] = sin(phi);
                const double cx = T ? PF_M(tx) : PF_M(da), cy = T ? PF_M(ty) : PF_M(db);
                rho_a[l] = T || PF_M(dk) != 1.0
                    ? hypot(PF_OB(6) - cx, PF_OB(6 + 1) - cy) : 0.0;
                rho_t[l] = T ? hypot(px - cx, py - cy) : 0.0;
            }
        }
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double *sl = s[l];
            if (rec && (kk[l] % every) == 0 && nrec[row[l]] >= cap)
                PF_HALT(PF_STOP_full)
            const double px = PF_OB(8), py = PF_OB(8 + 1);
            const int T = PF_M(temp) == 1.0;
            sigma[l] = PF_M(sigma);
            if (T) {  /* runtime/temporary_path.py:arc_to and the hand-back rule */
                const double s_new = pf_mod2pi(PF_M(ts) * (PF_M(t_angle) - ang[l]));
                if (s_new <= sl[PF_S_hand_back] + PF_MARGIN || s_new - sigma[l] > PF_PI - PF_MARGIN)
                    PF_HALT(PF_STOP_hand_back)
                sigma[l] = s_new;
            } else if (sl[PF_S_end_kind] != 0.0
                       && pf_past_end(sl, px, py) >= -PF_MARGIN * (1.0 + sl[PF_S_end7])) {
                PF_HALT(PF_STOP_segment)
            }
            const double desired[5] = {PF_M(dk), PF_M(da), PF_M(db), PF_M(dc), PF_M(dd)};
            double xix, xiy;
            pf_project_rho(desired, px, py, rho_d[l], &y1d[l], &xix, &xiy);
            if (!T && sl[PF_S_gen] != 0.0 && !(fabs(y1d[l]) <= PF_M(dthr) * (1.0 - PF_MARGIN)))
                PF_HALT(PF_STOP_trigger)
            const double active[5] = {T ? 0.0 : PF_M(dk), T ? PF_M(tx) : PF_M(da),
                                      T ? PF_M(ty) : PF_M(db), T ? PF_M(tR) : PF_M(dc),
                                      T ? PF_M(ts) : PF_M(dd)};
            const int mod = sl[PF_S_mod] != 0.0;
            a1[l] = PF_M(a1);
            a2[l] = PF_M(a2);
            tg_ok[l] = 0;
            if (mod) {  /* a1 at the axle's closest point, a2 at the look-ahead point's */
                const double ux = cs[l], uy = sn[l];
                double d0, x0x, x0y;
                pf_project_rho(active, PF_OB(6), PF_OB(6 + 1), rho_a[l], &d0,
                               &x0x, &x0y);
                a1[l] = 0.5 * (1.0 + x0x * ux + x0y * uy);
                /* on the desired path, the tangent at the axle and the heading the tracker's
                   projection takes (below) */
                tg_ok[l] = !T;
                tg[0 * L + l] = x0x;
                tg[1 * L + l] = x0y;
                tg[2 * L + l] = ux;
                tg[3 * L + l] = uy;
                if (a1[l] < sl[PF_S_a1_min])
                    a1[l] = sl[PF_S_a1_min];
                if (T)
                    pf_project_rho(active, px, py, rho_t[l], &d0, &xix, &xiy);
                const double cross = ux * xiy - uy * xix;
                if (fabs(cross) < PF_MARGIN)
                    PF_HALT(PF_STOP_turn_side)
                a2[l] = cross >= 0.0 ? 1.0 : -1.0;
            }
            const int line = !T && PF_M(dk) == 1.0;
            /* runtime/paths.py:kernel_constants, then a1, a2 */
            bc[0 * L + l] = line ? -active[4] : active[1];
            bc[1 * L + l] = line ? active[3] : active[2];
            bc[2 * L + l] = line ? active[4] * active[1] - active[3] * active[2] : active[3];
            bc[3 * L + l] = a1[l];
            bc[4 * L + l] = a2[l];
            fam[l] = (line ? 2 : 0) + (mod ? 1 : 0);
            present |= 1 << fam[l];
#undef PF_OB
        }
        if (present & (1 << 0))
            block_circle_law(bx, bx + NQ * L, bc, bg, bpc, law[0]);
        if (present & (1 << 1))
            block_circle_modified_law(bx, bx + NQ * L, bc, bg, bpc, law[1]);
        if (present & (1 << 2))
            block_line_law(bx, bx + NQ * L, bc, bg, bpc, law[2]);
        if (present & (1 << 3))
            block_line_modified_law(bx, bx + NQ * L, bc, bg, bpc, law[3]);
        live = 0;
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            const double *sl = s[l];
            const double *out = law[fam[l]];
#define PF_OUT(j) out[(j) * L + l]
            const double det = PF_OUT(PF_DET[fam[l]]), cond = PF_OUT(PF_COND[fam[l]]);
            double smin = INFINITY;
            for (int j = 0; j < PF_NFAC[fam[l]]; ++j) {
                double f = PF_OUT(PF_FAC[fam[l]] + j);
                if (f != f)
                    f = 0.0;  /* 0/0 and inf/inf: vanished (runtime/singularity.py) */
                if (f < smin)
                    smin = f;
            }
            /* runtime/singularity.py:SingularityMonitor.codes, with the margin */
            const double dp = PF_M(det_prev);
            const int crossed = dp == dp && dp != 0.0 && ((det > 0.0) != (dp > 0.0));
            if (!(det - det == 0.0) || det == 0.0 || crossed
                || !(cond <= sl[PF_S_cond_max] * (1.0 - PF_MARGIN))
                || !(smin >= sl[PF_S_factor_min] * (1.0 + PF_MARGIN)))
                PF_HALT(PF_STOP_monitor)
            int big = 0;
            double peak = 0.0;
            for (ptrdiff_t j = 0; j < NTAU; ++j) {
                const double tj = PF_OUT(PF_TAU[fam[l]] + j);
                btau[j * L + l] = tj;
                big |= !(fabs(tj) <= sl[PF_S_torque_max] * (1.0 - PF_MARGIN));
                peak = fabs(tj) > peak ? fabs(tj) : peak;
            }
            if (big)
                PF_HALT(PF_STOP_torque)
#undef PF_OUT
            if (track) {  /* runtime/metrics.py:Tracker.add, with the plant's observables */
                const double *tr = track + row[l] * PF_NT;
                const double *po = same[l] ? ob : obp;
                const double ev = po[1 * L + l] - tr[PF_T_y2d];
                double proj = 0.0;
                if (kk[l] >= tail_from && same[l] && tg_ok[l]) {  /* as computed for a1 */
                    proj = tg[0 * L + l] * tg[2 * L + l] + tg[1 * L + l] * tg[3 * L + l];
                } else if (kk[l] >= tail_from) {  /* heading on the desired path's tangent at
                                                      the axle */
                    const double desired[5] = {PF_M(dk), PF_M(da), PF_M(db), PF_M(dc), PF_M(dd)};
                    const double php = po[0 * L + l];
                    double d0, tgx, tgy;
                    pf_project(desired, po[6 * L + l], po[(6 + 1) * L + l],
                               &d0, &tgx, &tgy);
                    proj = tgx * cos(php) + tgy * sin(php);
                }
                mt[0 * L + l] = ev;
                mt[1 * L + l] = peak;
                mt[2 * L + l] = proj;
            }
            live = 1;
        }
        if (!live)
            continue;
        for (ptrdiff_t j = 0; j < NX * L; ++j)
            bxn[j] = bx[j];
        for (long j = 0; j < substeps; ++j)
            rk4_block(bxn, btau, bpp, hsub);
        for (ptrdiff_t l = 0; l < L; ++l) {
            if (!act[l])
                continue;
            int finite = 1;
            for (ptrdiff_t j = 0; j < NX; ++j)
                finite &= bxn[j * L + l] - bxn[j * L + l] == 0.0;
            if (!finite)
                PF_HALT(PF_STOP_non_finite)
            /* the instant is taken: record it and its metrics, then (unless the row went
               beyond the distance bound) commit memory and state */
            const double *out = law[fam[l]];
            const int fa = fam[l];
            PF_M(sigma) = sigma[l];
            PF_M(a1) = a1[l];
            PF_M(a2) = a2[l];
            const int keep = rec && (kk[l] % every) == 0;
            if (last || keep) {  /* the record row, only where it is kept (a sweep: never) */
                double r[PF_NREC];
                for (ptrdiff_t j = 0; j < NX; ++j)
                    r[j] = bx[j * L + l];
                for (ptrdiff_t j = 0; j < NTAU; ++j)
                    r[NX + j] = btau[j * L + l];
                double *dg = r + NX + NTAU;
                dg[0] = y1d[l];
                dg[1] = out[PF_Y1[fa] * L + l];
                dg[2] = out[PF_Y1D[fa] * L + l];
                dg[3] = out[PF_Y2[fa] * L + l];
                dg[4] = out[PF_DET[fa] * L + l];
                dg[5] = out[PF_COND[fa] * L + l];
                dg[6] = PF_M(temp);
                dg[7] = PF_M(segment);
                dg[8] = PF_M(case);
                dg[9] = a1[l];
                dg[10] = a2[l];
                dg[11] = out[PF_V[fa] * L + l];
                dg[12] = out[(PF_V[fa] + 1) * L + l];
                if (last)
                    for (ptrdiff_t j = 0; j < PF_NREC; ++j)
                        last[row[l] * PF_NREC + j] = r[j];
                if (keep) {
                    double *dst = rec + ((ptrdiff_t)row[l] * cap + nrec[row[l]]) * PF_NREC;
                    for (ptrdiff_t j = 0; j < PF_NREC; ++j)
                        dst[j] = r[j];
                    nrec[row[l]] += 1;
                }
            }
            if (track) {
                double *tr = track + row[l] * PF_NT;
                pf_track(tr, kk[l], tail_from, y1d[l], mt[0 * L + l], mt[1 * L + l],
                         mt[2 * L + l]);
                if (!(fabs(y1d[l]) <= tr[PF_T_dmax]))  /* diverged: counted, not applied */
                    PF_HALT(PF_STOP_far)
            }
            PF_M(det_prev) = out[PF_DET[fa] * L + l];
            for (ptrdiff_t j = 0; j < NX; ++j)
                bx[j * L + l] = bxn[j * L + l];
            kk[l] += 1;
            if (kk[l] >= kend)
                act[l] = 0;  /* stop stays PF_STOP_end */
        }
#undef PF_M
#undef PF_HALT
    }
    return stopped;
}

size_t wmr_path_following_run(size_t n, double *restrict x, double *restrict mem,
                                  ptrdiff_t mem_ld, const double *restrict pc,
                                  const double *restrict pp, const double *restrict set,
                                  long *restrict k, long kend, double h, long substeps,
                                  long every, double *restrict rec, long cap,
                                  long *restrict nrec, double *restrict last,
                                  int *restrict why, double *restrict track, long tail_from)
{
    /* a lane block for many rows (a lane takes the next row when its row stops), one row
       at a time for fewer rows than a block */
    if (n == 0)
        return 0;
    if (n >= NHGEN_LANES)
        return pf_run_block(0, n, mem_ld, x, mem, pc, pp, set, k, kend, h, substeps, every, rec,
                            cap, nrec, last, why, track, tail_from);
    return pf_run_one(0, n, mem_ld, x, mem, pc, pp, set, k, kend, h, substeps, every, rec, cap,
                      nrec, last, why, track, tail_from);
}

const char *wmr_path_following_layout(int what)
{
    switch (what) {
    case 0:
        return "segment,dk,da,db,dc,dd,dthr,temp,tx,ty,tR,ts,t_angle,case,sigma,a1,a2,det_prev,n_temporary,n_hand_back";
    case 1:
        return "k1,k2,k3,y2d,a1_min,gen,mod,hand_back,cond_max,factor_min,torque_max,end_kind,end1,end2,end3,end4,end5,end6,end7";
    case 2:
        return "end,segment,hand_back,trigger,turn_side,monitor,torque,non_finite,full,far";
    case 3:
        return "y1,y1_active,y1_dot_active,y2_active,det_phi,cond_phi,mode,segment,case,a1,a2,v1,v2";
    case 4:
        return "sd,ss,y2d,dmax,last_bad,last_ok,peak,last_y1,last_ev,proj_sum,proj_cnt,samples";
    default:
        return "";
    }
}
