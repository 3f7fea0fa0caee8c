// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/clmm.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:584eecbce2c1f7492be92826dc3af1ecbffc2e26720f429d92f7a60f85385615
// content:  sha256:38917c1911d79777592b7644bcb78b132eb604a0d59898e3511731bb3772d745
/* Car-like (tricycle) mobile manipulator (CLMM), paper 001: C99 kernels.
 *
 * Source: paper 001 (planning and model-based control of mobile manipulators), eq. (8)-(15).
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
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (18) */
    const double _tmp0 = m0 + m1 + m2;
    const double _tmp1 = d0 - l;
    const double _tmp2 = phi + th1;
    const double _tmp3 = _tmp2 + th2;
    const double _tmp19 = l1*m2;
    const double _tmp7 = _tmp19 + lc1*m1;
    const double _tmp20 = lc2*m2;
    const double _tmp21 = _tmp20*nhgen_sin(_tmp3);
    const double _tmp8 = _tmp21 + _tmp7*nhgen_sin(_tmp2);
    const double _tmp22 = _tmp1*m0;
    const double _tmp9 = -_tmp22*nhgen_sin(phi) - _tmp8;
    const double _tmp23 = _tmp20*nhgen_cos(_tmp3);
    const double _tmp13 = _tmp23 + _tmp7*nhgen_cos(_tmp2);
    const double _tmp14 = _tmp13 + _tmp22*nhgen_cos(phi);
    const double _tmp16 = J2 + (lc2*lc2)*m2;
    const double _tmp24 = lc2*nhgen_cos(th2);
    const double _tmp17 = J1 + _tmp16 + _tmp19*(2*_tmp24 + l1) + (lc1*lc1)*m1;
    const double _tmp18 = _tmp16 + _tmp19*_tmp24;
    /* Outputs */
    double _blk_out[25] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[2] = _tmp9;
    _blk_out[3] = -_tmp8;
    _blk_out[4] = -_tmp21;
    _blk_out[6] = _tmp0;
    _blk_out[7] = _tmp14;
    _blk_out[8] = _tmp13;
    _blk_out[9] = _tmp23;
    _blk_out[10] = _tmp9;
    _blk_out[11] = _tmp14;
    _blk_out[12] = J0 + _tmp17 + m0*(d0*(d0 - 2*l) + (l*l));
    _blk_out[13] = _tmp17;
    _blk_out[14] = _tmp18;
    _blk_out[15] = -_tmp8;
    _blk_out[16] = _tmp13;
    _blk_out[17] = _tmp17;
    _blk_out[18] = _tmp17;
    _blk_out[19] = _tmp18;
    _blk_out[20] = -_tmp21;
    _blk_out[21] = _tmp23;
    _blk_out[22] = _tmp18;
    _blk_out[23] = _tmp18;
    _blk_out[24] = _tmp16;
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

void clmm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void clmm_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 5, out);
}

void clmm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[25 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 25; ++j)
                out[(i0 + l) * 25 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta mass_matrix_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {5, 5}, 25, 54,
};

const nhgen_kernel_meta *clmm_mass_matrix_meta(void)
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
    const double phi_dot = _qd[2 * _ld];
    const double th1_dot = _qd[3 * _ld];
    const double th2_dot = _qd[4 * _ld];
    const double m0 = _p[0 * _ld];
    const double m1 = _p[2 * _ld];
    const double m2 = _p[4 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (18) */
    const double _tmp0 = (th2_dot*th2_dot);
    const double _tmp1 = phi + th1;
    const double _tmp2 = _tmp1 + th2;
    const double _tmp8 = (th1_dot*th1_dot);
    const double _tmp20 = l1*m2;
    const double _tmp10 = _tmp20 + lc1*m1;
    const double _tmp21 = lc2*m2;
    const double _tmp22 = _tmp21*nhgen_cos(_tmp2);
    const double _tmp11 = _tmp10*nhgen_cos(_tmp1) + _tmp22;
    const double _tmp13 = (phi_dot*phi_dot);
    const double _tmp14 = -d0 + l;
    const double _tmp23 = _tmp21*nhgen_sin(_tmp2);
    const double _tmp17 = _tmp10*nhgen_sin(_tmp1) + _tmp23;
    const double _tmp24 = 2*phi_dot;
    const double _tmp25 = _tmp20*lc2*nhgen_sin(th2);
    const double _tmp19 = -_tmp25*th2_dot*(_tmp24 + 2*th1_dot + th2_dot);
    const double _tmp26 = _tmp24*th1_dot + _tmp8;
    const double _tmp27 = _tmp0 + 2*th2_dot*(phi_dot + th1_dot);
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = -_tmp11*_tmp26 + _tmp13*(-_tmp11 + _tmp14*m0*nhgen_cos(phi)) - _tmp22*_tmp27;
    _blk_out[1] = _tmp13*(_tmp14*m0*nhgen_sin(phi) - _tmp17) - _tmp17*_tmp26 - _tmp23*_tmp27;
    _blk_out[2] = _tmp19;
    _blk_out[3] = _tmp19;
    _blk_out[4] = _tmp25*(_tmp13 + _tmp26);
    /* Total ops: 56 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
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

void clmm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void clmm_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 5, in + 10, out);
}

void clmm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_qd[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_bias(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta bias_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"qd", 5, "x_F_dot,y_F_dot,phi_dot,th1_dot,th2_dot", "generalized velocities"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {5, 1}, 5, 56,
};

const nhgen_kernel_meta *clmm_bias_meta(void)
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
    const double phi = _q[2 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    /* Outputs */
    double _blk_out[20] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = -_tmp1;
    _blk_out[4] = _tmp1;
    _blk_out[5] = _tmp0;
    _blk_out[14] = 1;
    _blk_out[19] = 1;
    /* Total ops: 3 */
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

void clmm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void clmm_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 5, out);
}

void clmm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_input_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 20; ++j)
                out[(i0 + l) * 20 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta input_matrix_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {5, 4}, 20, 3,
};

const nhgen_kernel_meta *clmm_input_matrix_meta(void)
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
    const double l = _p[10 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[5] = {0.0};
    _blk_out[0] = nhgen_sin(phi);
    _blk_out[1] = -nhgen_cos(phi);
    _blk_out[2] = l;
    /* Total ops: 3 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
    _out[4 * _ld] = _blk_out[4];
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

void clmm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void clmm_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 5, out);
}

void clmm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 5; ++j)
                out[(i0 + l) * 5 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_matrix_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {1, 5}, 5, 3,
};

const nhgen_kernel_meta *clmm_constraint_matrix_meta(void)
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
    const double l = _p[10 * _ld];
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

void clmm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void clmm_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 5, in + 10, out);
}

void clmm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_qd[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_qd[j * NHGEN_LANES + (ptrdiff_t)l] = qd[i * qd_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_constraint_residual(b_q, b_qd, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta constraint_residual_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"qd", 5, "x_F_dot,y_F_dot,phi_dot,th1_dot,th2_dot", "generalized velocities"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {1, 1}, 1, 7,
};

const nhgen_kernel_meta *clmm_constraint_residual_meta(void)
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
    const double l = _p[10 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    /* Outputs */
    double _blk_out[20] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = -_tmp1;
    _blk_out[4] = _tmp1;
    _blk_out[5] = _tmp0;
    _blk_out[9] = (1.0/l);
    _blk_out[14] = 1;
    _blk_out[19] = 1;
    /* Total ops: 4 */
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

void clmm_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void clmm_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 5, out);
}

void clmm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_null_space(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 20; ++j)
                out[(i0 + l) * 20 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta null_space_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {5, 4}, 20, 4,
};

const nhgen_kernel_meta *clmm_null_space_meta(void)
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
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (21) */
    const double _tmp0 = m1 + m2;
    const double _tmp1 = (1.0/l);
    const double _tmp2 = th1 + th2;
    const double _tmp30 = l1*m2;
    const double _tmp6 = _tmp30 + lc1*m1;
    const double _tmp31 = lc2*m2;
    const double _tmp32 = _tmp31*nhgen_sin(_tmp2);
    const double _tmp25 = _tmp32 + _tmp6*nhgen_sin(th1);
    const double _tmp11 = (1.0/(l*l));
    const double _tmp26 = J2 + (lc2*lc2)*m2;
    const double _tmp27 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp33 = _tmp26 + _tmp27;
    const double _tmp34 = _tmp31*nhgen_cos(_tmp2);
    const double _tmp28 = _tmp34 + _tmp6*nhgen_cos(th1);
    const double _tmp35 = _tmp30*lc2*nhgen_cos(th2);
    const double _tmp36 = 2*_tmp35;
    const double _tmp39 = _tmp33 + _tmp36;
    const double _tmp22 = _tmp1*_tmp39 + _tmp28;
    const double _tmp29 = _tmp26 + _tmp35;
    const double _tmp23 = _tmp1*_tmp29 + _tmp34;
    const double _tmp38 = -_tmp1*_tmp25;
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[0] = _tmp0 + m0;
    _blk_out[1] = _tmp38;
    _blk_out[2] = -_tmp25;
    _blk_out[3] = -_tmp32;
    _blk_out[4] = _tmp38;
    _blk_out[5] = _tmp0 + 2*_tmp1*_tmp28 + _tmp11*(J0 + _tmp39 + (d0*d0)*m0);
    _blk_out[6] = _tmp22;
    _blk_out[7] = _tmp23;
    _blk_out[8] = -_tmp25;
    _blk_out[9] = _tmp22;
    _blk_out[10] = _tmp39;
    _blk_out[11] = _tmp29;
    _blk_out[12] = -_tmp32;
    _blk_out[13] = _tmp23;
    _blk_out[14] = _tmp29;
    _blk_out[15] = _tmp26;
    /* Total ops: 55 */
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

void clmm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void clmm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 5, out);
}

void clmm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_mass_matrix(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_mass_matrix_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {4, 4}, 16, 55,
};

const nhgen_kernel_meta *clmm_reduced_mass_matrix_meta(void)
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double m1 = _p[2 * _ld];
    const double m2 = _p[4 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (21) */
    const double _tmp0 = (th2_dot*th2_dot);
    const double _tmp1 = th1 + th2;
    const double _tmp2 = nhgen_cos(_tmp1);
    const double _tmp7 = (1.0/l);
    const double _tmp10 = (th1_dot*th1_dot);
    const double _tmp28 = l1*m2;
    const double _tmp12 = _tmp28 + lc1*m1;
    const double _tmp29 = lc2*m2;
    const double _tmp30 = _tmp2*_tmp29;
    const double _tmp31 = _tmp12*nhgen_cos(th1) + _tmp30;
    const double _tmp17 = _tmp7*(_tmp31 + d0*m0) + m1 + m2;
    const double _tmp18 = (u2*u2);
    const double _tmp20 = nhgen_sin(_tmp1);
    const double _tmp21 = nhgen_sin(th2);
    const double _tmp32 = _tmp21*l1;
    const double _tmp24 = _tmp20 + _tmp32*_tmp7;
    const double _tmp27 = _tmp12*nhgen_sin(th1) + _tmp20*_tmp29;
    const double _tmp33 = _tmp7*u2;
    const double _tmp34 = 2*th1_dot;
    const double _tmp35 = _tmp10 + _tmp33*_tmp34;
    const double _tmp36 = _tmp0 + 2*th2_dot*(_tmp33 + th1_dot);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = -_tmp17*_tmp18*_tmp7 - _tmp30*_tmp36 - _tmp31*_tmp35;
    _blk_out[1] = _tmp17*_tmp7*u1*u2 - _tmp24*_tmp29*_tmp36 - _tmp27*_tmp35;
    _blk_out[2] = -_tmp21*_tmp28*_tmp36*lc2 + _tmp7*(_tmp18*_tmp27 + _tmp31*u1*u2);
    _blk_out[3] = _tmp29*(_tmp10*_tmp32 + _tmp7*(_tmp18*_tmp24 + u2*(_tmp2*u1 + _tmp32*_tmp34)));
    /* Total ops: 70 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void clmm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void clmm_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 5, in + 9, out);
}

void clmm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_reduced_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta reduced_bias_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {4, 1}, 4, 70,
};

const nhgen_kernel_meta *clmm_reduced_bias_meta(void)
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (20) */
    const double _tmp0 = m1 + m2;
    const double _tmp1 = th1 + th2;
    const double _tmp19 = J2 + (lc2*lc2)*m2;
    const double _tmp25 = l1*m2;
    const double _tmp8 = _tmp25 + lc1*m1;
    const double _tmp26 = lc2*m2;
    const double _tmp27 = _tmp26*nhgen_sin(_tmp1);
    const double _tmp9 = u1*(_tmp27 + _tmp8*nhgen_sin(th1));
    const double _tmp10 = (1.0/l);
    const double _tmp20 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp28 = _tmp19 + _tmp20;
    const double _tmp18 = (1.0/(l*l));
    const double _tmp29 = _tmp25*lc2*nhgen_cos(th2);
    const double _tmp22 = _tmp19 + _tmp29;
    const double _tmp30 = _tmp26*nhgen_cos(_tmp1);
    const double _tmp24 = _tmp30 + _tmp8*nhgen_cos(th1);
    const double _tmp31 = 2*u2;
    const double _tmp32 = 2*_tmp9;
    const double _tmp33 = 2*_tmp29;
    const double _tmp35 = _tmp28 + _tmp33;
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = (1.0/2.0)*th1_dot*(2*_tmp22*th2_dot + _tmp31*(_tmp10*_tmp35 + _tmp24) - _tmp32 + _tmp35*th1_dot) + (1.0/2.0)*th2_dot*(_tmp19*th2_dot - 2*_tmp27*u1 + _tmp31*(_tmp10*_tmp22 + _tmp30)) + (1.0/2.0)*(u1*u1)*(_tmp0 + m0) + (1.0/2.0)*u2*(-_tmp10*_tmp32 + u2*(_tmp0 + 2*_tmp10*_tmp24 + _tmp18*(J0 + _tmp35 + (d0*d0)*m0)));
    /* Total ops: 80 */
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

void clmm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void clmm_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 5, in + 9, out);
}

void clmm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_kinetic_energy(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta kinetic_energy_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 80,
};

const nhgen_kernel_meta *clmm_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *_q, const double *_eta, const double *_tau, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (37) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp2 = (1.0/l);
    const double _tmp4 = m1 + m2;
    const double _tmp5 = th1 + th2;
    const double _tmp6 = nhgen_sin(_tmp5);
    const double _tmp54 = l1*m2;
    const double _tmp10 = _tmp54 + lc1*m1;
    const double _tmp55 = lc2*m2;
    const double _tmp56 = _tmp55*_tmp6;
    const double _tmp49 = _tmp10*nhgen_sin(th1) + _tmp56;
    const double _tmp16 = (1.0/(l*l));
    const double _tmp22 = nhgen_cos(_tmp5);
    const double _tmp50 = J2 + (lc2*lc2)*m2;
    const double _tmp51 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp57 = _tmp50 + _tmp51;
    const double _tmp58 = _tmp22*_tmp55;
    const double _tmp59 = _tmp10*nhgen_cos(th1) + _tmp58;
    const double _tmp60 = _tmp54*lc2;
    const double _tmp61 = _tmp60*nhgen_cos(th2);
    const double _tmp62 = 2*_tmp61;
    const double _tmp71 = _tmp57 + _tmp62;
    const double _tmp32 = _tmp2*_tmp71 + _tmp59;
    const double _tmp64 = _tmp50 + _tmp61;
    const double _tmp33 = _tmp2*_tmp64 + _tmp58;
    const double _tmp35 = (th2_dot*th2_dot);
    const double _tmp39 = (th1_dot*th1_dot);
    const double _tmp41 = _tmp2*(_tmp59 + d0*m0) + _tmp4;
    const double _tmp42 = (u2*u2);
    const double _tmp44 = nhgen_sin(th2);
    const double _tmp65 = _tmp44*l1;
    const double _tmp46 = _tmp2*_tmp65 + _tmp6;
    const double _tmp66 = _tmp2*u2;
    const double _tmp52 = _tmp39 + 2*_tmp66*th1_dot;
    const double _tmp53 = _tmp35 + 2*th2_dot*(_tmp66 + th1_dot);
    const double _tmp67 = -_tmp2*_tmp49;
    const double _tmp70 = u1*u2;
    /* Outputs */
    double _blk_qdot[5] = {0.0};
    _blk_qdot[0] = _tmp0*u1 - _tmp1*u2;
    _blk_qdot[1] = _tmp0*u2 + _tmp1*u1;
    _blk_qdot[2] = _tmp66;
    _blk_qdot[3] = th1_dot;
    _blk_qdot[4] = th2_dot;
    double _blk_Mr[16] = {0.0};
    _blk_Mr[0] = _tmp4 + m0;
    _blk_Mr[1] = _tmp67;
    _blk_Mr[2] = -_tmp49;
    _blk_Mr[3] = -_tmp56;
    _blk_Mr[4] = _tmp67;
    _blk_Mr[5] = _tmp16*(J0 + _tmp71 + (d0*d0)*m0) + 2*_tmp2*_tmp59 + _tmp4;
    _blk_Mr[6] = _tmp32;
    _blk_Mr[7] = _tmp33;
    _blk_Mr[8] = -_tmp49;
    _blk_Mr[9] = _tmp32;
    _blk_Mr[10] = _tmp71;
    _blk_Mr[11] = _tmp64;
    _blk_Mr[12] = -_tmp56;
    _blk_Mr[13] = _tmp33;
    _blk_Mr[14] = _tmp64;
    _blk_Mr[15] = _tmp50;
    double _blk_Vr[4] = {0.0};
    _blk_Vr[0] = -_tmp2*_tmp41*_tmp42 - _tmp52*_tmp59 - _tmp53*_tmp58;
    _blk_Vr[1] = _tmp2*_tmp41*u1*u2 - _tmp46*_tmp53*_tmp55 - _tmp49*_tmp52;
    _blk_Vr[2] = _tmp2*(_tmp42*_tmp49 + _tmp59*_tmp70) - _tmp44*_tmp53*_tmp60;
    _blk_Vr[3] = _tmp55*(_tmp2*(_tmp22*_tmp70 + _tmp42*_tmp46) + _tmp52*_tmp65);
    double _blk_rhs[4];
    _blk_rhs[0] = _tau[0 * _ld] - _blk_Vr[0];
    _blk_rhs[1] = _tau[1 * _ld] - _blk_Vr[1];
    _blk_rhs[2] = _tau[2 * _ld] - _blk_Vr[2];
    _blk_rhs[3] = _tau[3 * _ld] - _blk_Vr[3];
    double _blk_etad[4];
    /* _etad = _Mr^-1 _rhs (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Mr[0];
        const double _a0_1 = _blk_Mr[1];
        const double _a0_2 = _blk_Mr[2];
        const double _a0_3 = _blk_Mr[3];
        const double _a1_0 = _blk_Mr[4];
        const double _a1_1 = _blk_Mr[5];
        const double _a1_2 = _blk_Mr[6];
        const double _a1_3 = _blk_Mr[7];
        const double _a2_0 = _blk_Mr[8];
        const double _a2_1 = _blk_Mr[9];
        const double _a2_2 = _blk_Mr[10];
        const double _a2_3 = _blk_Mr[11];
        const double _a3_0 = _blk_Mr[12];
        const double _a3_1 = _blk_Mr[13];
        const double _a3_2 = _blk_Mr[14];
        const double _a3_3 = _blk_Mr[15];
        const double _b0_0 = _blk_rhs[0];
        const double _b1_0 = _blk_rhs[1];
        const double _b2_0 = _blk_rhs[2];
        const double _b3_0 = _blk_rhs[3];
        const double _s0 = _a2_2*_a3_3;
        const double _s1 = _a1_2*_a2_3;
        const double _s2 = _a1_3*_a3_2;
        const double _s3 = _a2_3*_a3_2;
        const double _s4 = _a1_2*_a3_3;
        const double _s5 = _a1_3*_a2_2;
        const double _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5;
        const double _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1;
        const double _s8 = _a1_0*_a2_1;
        const double _s9 = _a1_1*_a3_0;
        const double _s10 = _a2_0*_a3_1;
        const double _s11 = _a1_0*_a3_1;
        const double _s12 = _a1_1*_a2_0;
        const double _s13 = _a2_1*_a3_0;
        const double _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8;
        const double _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8;
        const double _s16 = _a0_2*_a3_1;
        const double _s17 = _a0_3*_a3_2;
        const double _s18 = _a0_2*_a3_3;
        const double _s19 = _a0_2*_a1_3;
        const double _s20 = _a0_3*_a2_2;
        const double _s21 = _a0_2*_a2_3;
        const double _s22 = _a0_0*_a3_3;
        const double _s23 = _a0_1*_a3_0;
        const double _s24 = _a0_0*_a3_1;
        const double _s25 = _a0_0*_a1_1;
        const double _s26 = _a0_1*_a2_0;
        const double _s27 = _a0_0*_a2_1;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        _blk_etad[0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19));
        _blk_etad[1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19));
        _blk_etad[2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25));
        _blk_etad[3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0;
    }
    double _blk_out[9];
    _blk_out[0] = _blk_qdot[0];
    _blk_out[1] = _blk_qdot[1];
    _blk_out[2] = _blk_qdot[2];
    _blk_out[3] = _blk_qdot[3];
    _blk_out[4] = _blk_qdot[4];
    _blk_out[5] = _blk_etad[0];
    _blk_out[6] = _blk_etad[1];
    _blk_out[7] = _blk_etad[2];
    _blk_out[8] = _blk_etad[3];
    /* Total ops: 112 */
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

void clmm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void clmm_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 5, in + 9, in + 13, out);
}

void clmm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_tau[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[9 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = tau[i * tau_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_forward_dynamics(b_q, b_eta, b_tau, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 9; ++j)
                out[(i0 + l) * 9 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta forward_dynamics_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 4, "f_1,f_2,tau_1,tau_2", "input torques / forces"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]", 4, forward_dynamics_args_,
    1, {9, 1}, 9, 112,
};

const nhgen_kernel_meta *clmm_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' (paper 000 eq. 12)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *_q, const double *_eta, const double *_u, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (37) */
    const double _tmp0 = m1 + m2;
    const double _tmp1 = (1.0/l);
    const double _tmp2 = th1 + th2;
    const double _tmp3 = nhgen_sin(_tmp2);
    const double _tmp55 = l1*m2;
    const double _tmp7 = _tmp55 + lc1*m1;
    const double _tmp56 = lc2*m2;
    const double _tmp57 = _tmp3*_tmp56;
    const double _tmp49 = _tmp57 + _tmp7*nhgen_sin(th1);
    const double _tmp13 = (1.0/(l*l));
    const double _tmp19 = nhgen_cos(_tmp2);
    const double _tmp50 = J2 + (lc2*lc2)*m2;
    const double _tmp51 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp58 = _tmp50 + _tmp51;
    const double _tmp59 = _tmp19*_tmp56;
    const double _tmp60 = _tmp59 + _tmp7*nhgen_cos(th1);
    const double _tmp61 = _tmp55*lc2;
    const double _tmp62 = _tmp61*nhgen_cos(th2);
    const double _tmp63 = 2*_tmp62;
    const double _tmp71 = _tmp58 + _tmp63;
    const double _tmp30 = _tmp1*_tmp71 + _tmp60;
    const double _tmp65 = _tmp50 + _tmp62;
    const double _tmp31 = _tmp1*_tmp65 + _tmp59;
    const double _tmp33 = (th2_dot*th2_dot);
    const double _tmp36 = (th1_dot*th1_dot);
    const double _tmp39 = _tmp0 + _tmp1*(_tmp60 + d0*m0);
    const double _tmp40 = (u2*u2);
    const double _tmp42 = nhgen_sin(th2);
    const double _tmp66 = _tmp42*l1;
    const double _tmp45 = _tmp1*_tmp66 + _tmp3;
    const double _tmp67 = 2*th1_dot;
    const double _tmp52 = _tmp33 + _tmp67*th2_dot;
    const double _tmp53 = _tmp1*_tmp67*u2 + _tmp36;
    const double _tmp68 = 2*_tmp1;
    const double _tmp69 = th2_dot*u2;
    const double _tmp54 = _tmp52 + _tmp68*_tmp69;
    const double _tmp70 = -_tmp1*_tmp49;
    /* Outputs */
    double _blk_Mr[16] = {0.0};
    _blk_Mr[0] = _tmp0 + m0;
    _blk_Mr[1] = _tmp70;
    _blk_Mr[2] = -_tmp49;
    _blk_Mr[3] = -_tmp57;
    _blk_Mr[4] = _tmp70;
    _blk_Mr[5] = _tmp0 + _tmp13*(J0 + _tmp71 + (d0*d0)*m0) + _tmp60*_tmp68;
    _blk_Mr[6] = _tmp30;
    _blk_Mr[7] = _tmp31;
    _blk_Mr[8] = -_tmp49;
    _blk_Mr[9] = _tmp30;
    _blk_Mr[10] = _tmp71;
    _blk_Mr[11] = _tmp65;
    _blk_Mr[12] = -_tmp57;
    _blk_Mr[13] = _tmp31;
    _blk_Mr[14] = _tmp65;
    _blk_Mr[15] = _tmp50;
    double _blk_Vr[4] = {0.0};
    _blk_Vr[0] = -_tmp1*(_tmp39*_tmp40 + 2*_tmp59*_tmp69) - _tmp52*_tmp59 - _tmp53*_tmp60;
    _blk_Vr[1] = _tmp1*_tmp39*u1*u2 - _tmp45*_tmp54*_tmp56 - _tmp49*_tmp53;
    _blk_Vr[2] = _tmp1*(_tmp40*_tmp49 + _tmp60*u1*u2) - _tmp42*_tmp54*_tmp61;
    _blk_Vr[3] = _tmp56*(_tmp1*(_tmp40*_tmp45 + u2*(_tmp19*u1 + _tmp66*_tmp67)) + _tmp36*_tmp66);
    double _blk_Mu[4];
    _blk_Mu[0] = _blk_Mr[0]*_u[0 * _ld] + _blk_Mr[1]*_u[1 * _ld] + _blk_Mr[2]*_u[2 * _ld] + _blk_Mr[3]*_u[3 * _ld];
    _blk_Mu[1] = _blk_Mr[4]*_u[0 * _ld] + _blk_Mr[5]*_u[1 * _ld] + _blk_Mr[6]*_u[2 * _ld] + _blk_Mr[7]*_u[3 * _ld];
    _blk_Mu[2] = _blk_Mr[8]*_u[0 * _ld] + _blk_Mr[9]*_u[1 * _ld] + _blk_Mr[10]*_u[2 * _ld] + _blk_Mr[11]*_u[3 * _ld];
    _blk_Mu[3] = _blk_Mr[12]*_u[0 * _ld] + _blk_Mr[13]*_u[1 * _ld] + _blk_Mr[14]*_u[2 * _ld] + _blk_Mr[15]*_u[3 * _ld];
    double _blk_out[4];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    /* Total ops: 111 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void clmm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void clmm_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 5, in + 9, in + 13, out);
}

void clmm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_u[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_u[j * NHGEN_LANES + (ptrdiff_t)l] = u[i * u_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_linearizing_torque(b_q, b_eta, b_u, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta linearizing_torque_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"u", 4, "u_cmd1,u_cmd2,u_cmd3,u_cmd4", "commanded speed accelerations eta'"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' (paper 000 eq. 12)", 4, linearizing_torque_args_,
    1, {4, 1}, 4, 111,
};

const nhgen_kernel_meta *clmm_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    const double l = _p[10 * _ld];
    const double r = _p[11 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (7) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp2 = -d0 + l;
    const double _tmp3 = phi + th1;
    const double _tmp4 = l1*nhgen_cos(_tmp3) + x_F;
    const double _tmp5 = l1*nhgen_sin(_tmp3) + y_F;
    const double _tmp6 = _tmp3 + th2;
    /* Outputs */
    double _blk_out[19] = {0.0};
    _blk_out[0] = phi;
    _blk_out[1] = l;
    _blk_out[2] = -_tmp0*l + x_F;
    _blk_out[3] = -_tmp1*l + y_F;
    _blk_out[4] = -_tmp0*_tmp2 + x_F;
    _blk_out[5] = -_tmp1*_tmp2 + y_F;
    _blk_out[6] = x_F;
    _blk_out[7] = y_F;
    _blk_out[8] = _tmp4;
    _blk_out[9] = _tmp5;
    _blk_out[10] = _tmp4 + l2*nhgen_cos(_tmp6);
    _blk_out[11] = _tmp5 + l2*nhgen_sin(_tmp6);
    _blk_out[12] = u1;
    _blk_out[13] = u2/l;
    _blk_out[14] = r;
    _blk_out[15] = sqrt((u1*u1) + (u2*u2))/r;
    _blk_out[16] = atan2(u2, u1);
    _blk_out[17] = x_F;
    _blk_out[18] = y_F;
    /* Total ops: 33 */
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

void clmm_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_observables(q, eta, p, out);
}

void clmm_observables_packed(const double *restrict in, double *restrict out)
{
    one_observables(in + 0, in + 5, in + 9, out);
}

void clmm_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[19 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_observables(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 19; ++j)
                out[(i0 + l) * 19 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta observables_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta observables_meta_ = {
    "observables", "the model's observables and points (manifest observables), one flat vector", 3, observables_args_,
    1, {19, 1}, 19, 33,
};

const nhgen_kernel_meta *clmm_observables_meta(void)
{
    return &observables_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_output: platform map $[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)_p;
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = _tmp0*u1 - _tmp1*u2;
    _blk_out[3] = _tmp0*u2 + _tmp1*u1;
    /* Total ops: 8 */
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

void clmm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_output(q, eta, p, out);
}

void clmm_platform_output_packed(const double *restrict in, double *restrict out)
{
    one_platform_output(in + 0, in + 5, in + 9, out);
}

void clmm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_output_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_output_meta_ = {
    "platform_output", "platform map $[\\dot x_F, \\dot y_F] = R(\\phi)\\,[u_1, u_2]$: outputs and derivatives below r", 3, platform_output_args_,
    1, {4, 1}, 4, 8,
};

const nhgen_kernel_meta *clmm_platform_output_meta(void)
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
    (void)_p;
    const double phi = _q[2 * _ld];
    /* Intermediate terms (2) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = -_tmp1;
    _blk_out[2] = _tmp1;
    _blk_out[3] = _tmp0;
    /* Total ops: 3 */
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

void clmm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_decoupling(q, eta, p, out);
}

void clmm_platform_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_decoupling(in + 0, in + 5, in + 9, out);
}

void clmm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_decoupling_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_decoupling_meta_ = {
    "platform_decoupling", "decoupling matrix Phi (platform)", 3, platform_decoupling_args_,
    2, {2, 2}, 4, 3,
};

const nhgen_kernel_meta *clmm_platform_decoupling_meta(void)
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double l = _p[10 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = (1.0/l);
    const double _tmp3 = nhgen_cos(phi);
    const double _tmp4 = _tmp1*u2;
    /* Outputs */
    double _blk_out[2] = {0.0};
    _blk_out[0] = -_tmp4*(_tmp0*u1 + _tmp3*u2);
    _blk_out[1] = _tmp4*(-_tmp0*u2 + _tmp3*u1);
    /* Total ops: 13 */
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

void clmm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_drift(q, eta, p, out);
}

void clmm_platform_drift_packed(const double *restrict in, double *restrict out)
{
    one_platform_drift(in + 0, in + 5, in + 9, out);
}

void clmm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[2 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 2; ++j)
                out[(i0 + l) * 2 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_drift_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_drift_meta_ = {
    "platform_drift", "drift of y^(r) = drift + Phi u (platform)", 3, platform_drift_args_,
    1, {2, 1}, 2, 13,
};

const nhgen_kernel_meta *clmm_platform_drift_meta(void)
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
    (void)_p;
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = 1;
    /* Total ops: 0 */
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

void clmm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_decoupling(q, eta, p, out);
}

void clmm_platform_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_decoupling(in + 0, in + 5, in + 9, out);
}

void clmm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_decoupling_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_det_decoupling_meta_ = {
    "platform_det_decoupling", "det Phi (platform)", 3, platform_det_decoupling_args_,
    0, {1, 1}, 1, 0,
};

const nhgen_kernel_meta *clmm_platform_det_decoupling_meta(void)
{
    return &platform_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_output: mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_output(const double *_q, const double *_eta, const double *_p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = _q[0 * _ld];
    const double y_F = _q[1 * _ld];
    const double phi = _q[2 * _ld];
    const double th1 = _q[3 * _ld];
    const double th2 = _q[4 * _ld];
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    const double l = _p[10 * _ld];
    /* Intermediate terms (12) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = l1*nhgen_cos(_tmp0);
    const double _tmp2 = _tmp0 + th2;
    const double _tmp3 = l2*nhgen_cos(_tmp2);
    const double _tmp4 = l1*nhgen_sin(_tmp0);
    const double _tmp5 = l2*nhgen_sin(_tmp2);
    const double _tmp6 = nhgen_cos(phi);
    const double _tmp7 = nhgen_sin(phi);
    const double _tmp8 = _tmp7*u2;
    const double _tmp9 = _tmp6*u2 + _tmp7*u1;
    const double _tmp10 = th1_dot + u2/l;
    const double _tmp11 = _tmp10 + th2_dot;
    /* Outputs */
    double _blk_out[8] = {0.0};
    _blk_out[0] = x_F;
    _blk_out[1] = y_F;
    _blk_out[2] = _tmp1 + _tmp3 + x_F;
    _blk_out[3] = _tmp4 + _tmp5 + y_F;
    _blk_out[4] = _tmp6*u1 - _tmp8;
    _blk_out[5] = _tmp9;
    _blk_out[6] = -_tmp10*_tmp4 - _tmp11*_tmp5 + _tmp6*u1 - _tmp8;
    _blk_out[7] = _tmp1*_tmp10 + _tmp11*_tmp3 + _tmp9;
    /* Total ops: 35 */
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

void clmm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_output(q, eta, p, out);
}

void clmm_task_output_packed(const double *restrict in, double *restrict out)
{
    one_task_output(in + 0, in + 5, in + 9, out);
}

void clmm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[8 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_output(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 8; ++j)
                out[(i0 + l) * 8 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_output_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_output_meta_ = {
    "task_output", "mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r", 3, task_output_args_,
    1, {8, 1}, 8, 35,
};

const nhgen_kernel_meta *clmm_task_output_meta(void)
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
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    const double l = _p[10 * _ld];
    /* Intermediate terms (11) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp2 = (1.0/l);
    const double _tmp3 = phi + th1;
    const double _tmp4 = l1*nhgen_sin(_tmp3);
    const double _tmp5 = _tmp3 + th2;
    const double _tmp6 = l2*nhgen_sin(_tmp5);
    const double _tmp7 = l1*nhgen_cos(_tmp3);
    const double _tmp8 = l2*nhgen_cos(_tmp5);
    const double _tmp9 = _tmp4 + _tmp6;
    const double _tmp10 = _tmp7 + _tmp8;
    /* Outputs */
    double _blk_out[16] = {0.0};
    _blk_out[0] = _tmp0;
    _blk_out[1] = -_tmp1;
    _blk_out[4] = _tmp1;
    _blk_out[5] = _tmp0;
    _blk_out[8] = _tmp0;
    _blk_out[9] = -_tmp1 - _tmp2*_tmp9;
    _blk_out[10] = -_tmp9;
    _blk_out[11] = -_tmp6;
    _blk_out[12] = _tmp1;
    _blk_out[13] = _tmp0 + _tmp10*_tmp2;
    _blk_out[14] = _tmp10;
    _blk_out[15] = _tmp8;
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

void clmm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_decoupling(q, eta, p, out);
}

void clmm_task_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_decoupling(in + 0, in + 5, in + 9, out);
}

void clmm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_decoupling_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_decoupling_meta_ = {
    "task_decoupling", "decoupling matrix Phi (task)", 3, task_decoupling_args_,
    2, {4, 4}, 16, 23,
};

const nhgen_kernel_meta *clmm_task_decoupling_meta(void)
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    const double l = _p[10 * _ld];
    /* Intermediate terms (12) */
    const double _tmp0 = nhgen_sin(phi);
    const double _tmp1 = (1.0/l);
    const double _tmp4 = nhgen_cos(phi);
    const double _tmp5 = (u2*u2);
    const double _tmp7 = _tmp1*(_tmp0*u1*u2 + _tmp4*_tmp5);
    const double _tmp9 = phi + th1;
    const double _tmp15 = 2*_tmp1*u2;
    const double _tmp11 = _tmp5/(l*l) + th1_dot*(_tmp15 + th1_dot);
    const double _tmp13 = _tmp9 + th2;
    const double _tmp14 = l2*(_tmp11 + th2_dot*(_tmp15 + 2*th1_dot + th2_dot));
    const double _tmp16 = -_tmp0*_tmp5 + _tmp4*u1*u2;
    const double _tmp17 = _tmp11*l1;
    /* Outputs */
    double _blk_out[4] = {0.0};
    _blk_out[0] = -_tmp7;
    _blk_out[1] = _tmp1*_tmp16;
    _blk_out[2] = -_tmp14*nhgen_cos(_tmp13) - _tmp17*nhgen_cos(_tmp9) - _tmp7;
    _blk_out[3] = _tmp1*_tmp16 - _tmp14*nhgen_sin(_tmp13) - _tmp17*nhgen_sin(_tmp9);
    /* Total ops: 45 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void clmm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_drift(q, eta, p, out);
}

void clmm_task_drift_packed(const double *restrict in, double *restrict out)
{
    one_task_drift(in + 0, in + 5, in + 9, out);
}

void clmm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_drift(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_drift_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_drift_meta_ = {
    "task_drift", "drift of y^(r) = drift + Phi u (task)", 3, task_drift_args_,
    1, {4, 1}, 4, 45,
};

const nhgen_kernel_meta *clmm_task_drift_meta(void)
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
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[1] = {0.0};
    _blk_out[0] = l1*l2*nhgen_sin(th2);
    /* Total ops: 3 */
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

void clmm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_decoupling(q, eta, p, out);
}

void clmm_task_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_det_decoupling(in + 0, in + 5, in + 9, out);
}

void clmm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[1 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_decoupling(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 1; ++j)
                out[(i0 + l) * 1 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_decoupling_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_decoupling_meta_ = {
    "task_det_decoupling", "det Phi (task)", 3, task_det_decoupling_args_,
    0, {1, 1}, 1, 3,
};

const nhgen_kernel_meta *clmm_task_det_decoupling_meta(void)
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
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[3] = {0.0};
    _blk_out[0] = l1;
    _blk_out[1] = l2;
    _blk_out[2] = nhgen_sin(th2);
    /* Total ops: 1 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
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

void clmm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors(q, eta, p, out);
}

void clmm_task_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors(in + 0, in + 5, in + 9, out);
}

void clmm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[3 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_meta_ = {
    "task_det_factors", "factors of det Phi (task), ordered as the manifest's singular_set", 3, task_det_factors_args_,
    1, {3, 1}, 3, 1,
};

const nhgen_kernel_meta *clmm_task_det_factors_meta(void)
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
    (void)_p;
    const double th2 = _q[4 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double _blk_out[15] = {0.0};
    _blk_out[14] = nhgen_cos(th2);
    /* Total ops: 1 */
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

void clmm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors_D_q(q, eta, p, out);
}

void clmm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors_D_q(in + 0, in + 5, in + 9, out);
}

void clmm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[15 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 15; ++j)
                out[(i0 + l) * 15 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_D_q_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_D_q_meta_ = {
    "task_det_factors_D_q", "Jacobian of the det Phi factors (task) with respect to q", 3, task_det_factors_D_q_args_,
    2, {3, 5}, 15, 1,
};

const nhgen_kernel_meta *clmm_task_det_factors_D_q_meta(void)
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
    const double u1 = _eta[0 * _ld];
    const double u2 = _eta[1 * _ld];
    const double th1_dot = _eta[2 * _ld];
    const double th2_dot = _eta[3 * _ld];
    const double m0 = _p[0 * _ld];
    const double J0 = _p[1 * _ld];
    const double m1 = _p[2 * _ld];
    const double J1 = _p[3 * _ld];
    const double m2 = _p[4 * _ld];
    const double J2 = _p[5 * _ld];
    const double l1 = _p[6 * _ld];
    const double l2 = _p[7 * _ld];
    const double lc1 = _p[8 * _ld];
    const double lc2 = _p[9 * _ld];
    const double l = _p[10 * _ld];
    const double d0 = _p[12 * _ld];
    /* Intermediate terms (50) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp2 = (1.0/l);
    const double _tmp3 = phi + th1;
    const double _tmp5 = _tmp3 + th2;
    const double _tmp11 = (u2*u2);
    const double _tmp68 = u1*u2;
    const double _tmp13 = _tmp2*(_tmp0*_tmp11 + _tmp1*_tmp68);
    const double _tmp15 = (th1_dot*th1_dot);
    const double _tmp16 = (1.0/(l*l));
    const double _tmp69 = _tmp2*u2;
    const double _tmp70 = 2*th1_dot;
    const double _tmp61 = _tmp15 + _tmp69*_tmp70;
    const double _tmp19 = _tmp11*_tmp16 + _tmp61;
    const double _tmp20 = (th2_dot*th2_dot);
    const double _tmp62 = _tmp20 + 2*th2_dot*(_tmp69 + th1_dot);
    const double _tmp23 = _tmp19 + _tmp62;
    const double _tmp24 = m1 + m2;
    const double _tmp25 = th1 + th2;
    const double _tmp26 = nhgen_sin(_tmp25);
    const double _tmp71 = l1*m2;
    const double _tmp30 = _tmp71 + lc1*m1;
    const double _tmp72 = lc2*m2;
    const double _tmp73 = _tmp26*_tmp72;
    const double _tmp63 = _tmp30*nhgen_sin(th1) + _tmp73;
    const double _tmp41 = nhgen_cos(_tmp25);
    const double _tmp64 = J2 + (lc2*lc2)*m2;
    const double _tmp65 = J1 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp74 = _tmp64 + _tmp65;
    const double _tmp75 = _tmp41*_tmp72;
    const double _tmp76 = _tmp30*nhgen_cos(th1) + _tmp75;
    const double _tmp77 = _tmp71*lc2;
    const double _tmp78 = _tmp77*nhgen_cos(th2);
    const double _tmp79 = 2*_tmp78;
    const double _tmp89 = _tmp74 + _tmp79;
    const double _tmp51 = _tmp2*_tmp89 + _tmp76;
    const double _tmp81 = _tmp64 + _tmp78;
    const double _tmp52 = _tmp2*_tmp81 + _tmp75;
    const double _tmp54 = _tmp2*(_tmp76 + d0*m0) + _tmp24;
    const double _tmp55 = nhgen_sin(th2);
    const double _tmp82 = _tmp55*l1;
    const double _tmp58 = _tmp2*_tmp82 + _tmp26;
    const double _tmp83 = l1*nhgen_sin(_tmp3);
    const double _tmp84 = l2*nhgen_sin(_tmp5);
    const double _tmp66 = _tmp83 + _tmp84;
    const double _tmp85 = l1*nhgen_cos(_tmp3);
    const double _tmp86 = l2*nhgen_cos(_tmp5);
    const double _tmp67 = _tmp85 + _tmp86;
    const double _tmp87 = _tmp0*_tmp68 - _tmp1*_tmp11;
    const double _tmp88 = -_tmp2*_tmp63;
    /* Outputs */
    double _blk_Phi[16] = {0.0};
    _blk_Phi[0] = _tmp0;
    _blk_Phi[1] = -_tmp1;
    _blk_Phi[4] = _tmp1;
    _blk_Phi[5] = _tmp0;
    _blk_Phi[8] = _tmp0;
    _blk_Phi[9] = -_tmp1 - _tmp2*_tmp66;
    _blk_Phi[10] = -_tmp66;
    _blk_Phi[11] = -_tmp84;
    _blk_Phi[12] = _tmp1;
    _blk_Phi[13] = _tmp0 + _tmp2*_tmp67;
    _blk_Phi[14] = _tmp67;
    _blk_Phi[15] = _tmp86;
    double _blk_drift[4] = {0.0};
    _blk_drift[0] = -_tmp13;
    _blk_drift[1] = _tmp2*_tmp87;
    _blk_drift[2] = -_tmp13 - _tmp19*_tmp85 - _tmp23*_tmp86;
    _blk_drift[3] = -_tmp19*_tmp83 + _tmp2*_tmp87 - _tmp23*_tmp84;
    double _blk_Mr[16] = {0.0};
    _blk_Mr[0] = _tmp24 + m0;
    _blk_Mr[1] = _tmp88;
    _blk_Mr[2] = -_tmp63;
    _blk_Mr[3] = -_tmp73;
    _blk_Mr[4] = _tmp88;
    _blk_Mr[5] = _tmp16*(J0 + _tmp89 + (d0*d0)*m0) + 2*_tmp2*_tmp76 + _tmp24;
    _blk_Mr[6] = _tmp51;
    _blk_Mr[7] = _tmp52;
    _blk_Mr[8] = -_tmp63;
    _blk_Mr[9] = _tmp51;
    _blk_Mr[10] = _tmp89;
    _blk_Mr[11] = _tmp81;
    _blk_Mr[12] = -_tmp73;
    _blk_Mr[13] = _tmp52;
    _blk_Mr[14] = _tmp81;
    _blk_Mr[15] = _tmp64;
    double _blk_Vr[4] = {0.0};
    _blk_Vr[0] = -_tmp11*_tmp2*_tmp54 - _tmp61*_tmp76 - _tmp62*_tmp75;
    _blk_Vr[1] = _tmp2*_tmp54*u1*u2 - _tmp58*_tmp62*_tmp72 - _tmp61*_tmp63;
    _blk_Vr[2] = _tmp2*(_tmp11*_tmp63 + _tmp68*_tmp76) - _tmp55*_tmp62*_tmp77;
    _blk_Vr[3] = _tmp72*(_tmp15*_tmp82 + _tmp2*(_tmp11*_tmp58 + u2*(_tmp41*u1 + _tmp70*_tmp82)));
    double _blk_e[4];
    _blk_e[0] = _v[0 * _ld] - _blk_drift[0];
    _blk_e[1] = _v[1 * _ld] - _blk_drift[1];
    _blk_e[2] = _v[2 * _ld] - _blk_drift[2];
    _blk_e[3] = _v[3 * _ld] - _blk_drift[3];
    double _blk_uu[4];
    /* _uu = _Phi^-1 _e (adjugate over determinant) */
    {
        const double _a0_0 = _blk_Phi[0];
        const double _a0_1 = _blk_Phi[1];
        const double _a0_2 = _blk_Phi[2];
        const double _a0_3 = _blk_Phi[3];
        const double _a1_0 = _blk_Phi[4];
        const double _a1_1 = _blk_Phi[5];
        const double _a1_2 = _blk_Phi[6];
        const double _a1_3 = _blk_Phi[7];
        const double _a2_0 = _blk_Phi[8];
        const double _a2_1 = _blk_Phi[9];
        const double _a2_2 = _blk_Phi[10];
        const double _a2_3 = _blk_Phi[11];
        const double _a3_0 = _blk_Phi[12];
        const double _a3_1 = _blk_Phi[13];
        const double _a3_2 = _blk_Phi[14];
        const double _a3_3 = _blk_Phi[15];
        const double _b0_0 = _blk_e[0];
        const double _b1_0 = _blk_e[1];
        const double _b2_0 = _blk_e[2];
        const double _b3_0 = _blk_e[3];
        const double _s0 = _a2_2*_a3_3;
        const double _s1 = _a1_2*_a2_3;
        const double _s2 = _a1_3*_a3_2;
        const double _s3 = _a2_3*_a3_2;
        const double _s4 = _a1_2*_a3_3;
        const double _s5 = _a1_3*_a2_2;
        const double _s6 = _a1_1*_s0 - _a1_1*_s3 + _a2_1*_s2 - _a2_1*_s4 + _a3_1*_s1 - _a3_1*_s5;
        const double _s7 = _a1_0*_a2_3*_a3_2 - _a1_0*_s0 + _a1_2*_a2_0*_a3_3 + _a1_3*_a2_2*_a3_0 - _a2_0*_s2 - _a3_0*_s1;
        const double _s8 = _a1_0*_a2_1;
        const double _s9 = _a1_1*_a3_0;
        const double _s10 = _a2_0*_a3_1;
        const double _s11 = _a1_0*_a3_1;
        const double _s12 = _a1_1*_a2_0;
        const double _s13 = _a2_1*_a3_0;
        const double _s14 = _a1_3*_s10 - _a1_3*_s13 - _a2_3*_s11 + _a2_3*_s9 - _a3_3*_s12 + _a3_3*_s8;
        const double _s15 = _a1_0*_a2_2*_a3_1 + _a1_1*_a2_0*_a3_2 + _a1_2*_a2_1*_a3_0 - _a1_2*_s10 - _a2_2*_s9 - _a3_2*_s8;
        const double _s16 = _a0_2*_a3_1;
        const double _s17 = _a0_3*_a3_2;
        const double _s18 = _a0_2*_a3_3;
        const double _s19 = _a0_2*_a1_3;
        const double _s20 = _a0_3*_a2_2;
        const double _s21 = _a0_2*_a2_3;
        const double _s22 = _a0_0*_a3_3;
        const double _s23 = _a0_1*_a3_0;
        const double _s24 = _a0_0*_a3_1;
        const double _s25 = _a0_0*_a1_1;
        const double _s26 = _a0_1*_a2_0;
        const double _s27 = _a0_0*_a2_1;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        _blk_uu[0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19));
        _blk_uu[1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19));
        _blk_uu[2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25));
        _blk_uu[3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0;
    }
    double _blk_Mu[4];
    _blk_Mu[0] = _blk_Mr[0]*_blk_uu[0] + _blk_Mr[1]*_blk_uu[1] + _blk_Mr[2]*_blk_uu[2] + _blk_Mr[3]*_blk_uu[3];
    _blk_Mu[1] = _blk_Mr[4]*_blk_uu[0] + _blk_Mr[5]*_blk_uu[1] + _blk_Mr[6]*_blk_uu[2] + _blk_Mr[7]*_blk_uu[3];
    _blk_Mu[2] = _blk_Mr[8]*_blk_uu[0] + _blk_Mr[9]*_blk_uu[1] + _blk_Mr[10]*_blk_uu[2] + _blk_Mr[11]*_blk_uu[3];
    _blk_Mu[3] = _blk_Mr[12]*_blk_uu[0] + _blk_Mr[13]*_blk_uu[1] + _blk_Mr[14]*_blk_uu[2] + _blk_Mr[15]*_blk_uu[3];
    double _blk_out[4];
    _blk_out[0] = _blk_Mu[0] + _blk_Vr[0];
    _blk_out[1] = _blk_Mu[1] + _blk_Vr[1];
    _blk_out[2] = _blk_Mu[2] + _blk_Vr[2];
    _blk_out[3] = _blk_Mu[3] + _blk_Vr[3];
    /* Total ops: 151 */
    _out[0 * _ld] = _blk_out[0];
    _out[1 * _ld] = _blk_out[1];
    _out[2 * _ld] = _blk_out[2];
    _out[3 * _ld] = _blk_out[3];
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

void clmm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_task_linearizing_torque(q, eta, v, p, out);
}

void clmm_task_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_task_linearizing_torque(in + 0, in + 5, in + 9, in + 13, out);
}

void clmm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_v[4 * NHGEN_LANES];
    double b_p[13 * NHGEN_LANES];
    double b_out[4 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_v[j * NHGEN_LANES + (ptrdiff_t)l] = v[i * v_stride + j];
            for (ptrdiff_t j = 0; j < 13; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_linearizing_torque(b_q, b_eta, b_v, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_linearizing_torque_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "u1,u2,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"v", 4, "v1,v2,v3,v4", "commanded highest output derivatives y^(r)"},
    {"p", 13, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_linearizing_torque_meta_ = {
    "task_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task)", 4, task_linearizing_torque_args_,
    1, {4, 1}, 4, 151,
};

const nhgen_kernel_meta *clmm_task_linearizing_torque_meta(void)
{
    return &task_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[CLMM_N_KERNELS] = {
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
    &platform_output_meta_,
    &platform_decoupling_meta_,
    &platform_drift_meta_,
    &platform_det_decoupling_meta_,
    &task_output_meta_,
    &task_decoupling_meta_,
    &task_drift_meta_,
    &task_det_decoupling_meta_,
    &task_det_factors_meta_,
    &task_det_factors_D_q_meta_,
    &task_linearizing_torque_meta_,
};

const nhgen_kernel_meta *clmm_kernel_meta(size_t i)
{
    return i < CLMM_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[CLMM_NP] = {
    50.0, /* m0 [kg] */
    1.417, /* J0 [kg m^2] */
    4.0, /* m1 [kg] */
    0.03, /* J1 [kg m^2] */
    3.5, /* m2 [kg] */
    0.036, /* J2 [kg m^2] */
    0.3, /* l1 [m] */
    0.35, /* l2 [m] */
    0.15, /* lc1 [m] */
    0.12, /* lc2 [m] */
    0.3, /* l [m] */
    0.1, /* r [m] */
    0.0, /* d0 [m] */
};

static const nhgen_model_meta model_meta_ = {
    "clmm", CLMM_NQ, CLMM_NETA, CLMM_NTAU, CLMM_NP, CLMM_N_KERNELS,
    "x_F,y_F,phi,th1,th2",
    "u1,u2,th1_dot,th2_dot",
    "f_1,f_2,tau_1,tau_2",
    "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,r,d0",
    defaults_,
};

const nhgen_model_meta *clmm_model_meta(void)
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
    enum { NX = CLMM_NX * 1, Q = CLMM_NQ * 1 };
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
    enum { NX = CLMM_NX * NHGEN_LANES, Q = CLMM_NQ * NHGEN_LANES };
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

size_t clmm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[CLMM_NX];
    for (ptrdiff_t j = 0; j < CLMM_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < CLMM_NETA; ++j)
        x[CLMM_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, CLMM_NX))
            return k;
        for (ptrdiff_t j = 0; j < CLMM_NX; ++j)
            out[(ptrdiff_t)k * CLMM_NX + j] = x[j];
    }
    return nsteps;
}

void clmm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[CLMM_NX * NHGEN_LANES], b_tau[CLMM_NTAU * NHGEN_LANES];
    double b_p[CLMM_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < CLMM_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < CLMM_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < CLMM_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < CLMM_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * CLMM_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < CLMM_NX; ++j)
                x_final[(i0 + l) * CLMM_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}
