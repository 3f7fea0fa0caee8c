// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ddmm.py
// template: kernels.c.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:d7f5a5568b820d363388dd7663cc5cf369ba3ebb59b0183b632679932c5725aa
// content:  sha256:1293ff71eaba524052043b369be3968403b9182d220957339224c35ecfa69626
/* Differential-drive mobile manipulator (DDMM), paper 001: C99 kernels.
 *
 * Source: paper 001 (planning and model-based control of mobile manipulators), eq. (1)-(27).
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
NHGEN_INLINE void eval_mass_matrix(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (22) */
    const double _tmp0 = m0 + m1 + m2;
    const double _tmp1 = nhgen_sin(phi);
    const double _tmp2 = phi + th1;
    const double _tmp3 = nhgen_sin(_tmp2);
    const double _tmp4 = l1*m2;
    const double _tmp5 = lc1*m1;
    const double _tmp6 = _tmp2 + th2;
    const double _tmp7 = lc2*m2;
    const double _tmp8 = _tmp7*nhgen_sin(_tmp6);
    const double _tmp9 = _tmp3*_tmp4 + _tmp3*_tmp5 + _tmp8;
    const double _tmp10 = -_tmp1*d0*m0 + _tmp1*l*m0 - _tmp9;
    const double _tmp11 = -_tmp9;
    const double _tmp12 = -_tmp8;
    const double _tmp13 = m0*nhgen_cos(phi);
    const double _tmp14 = nhgen_cos(_tmp2);
    const double _tmp15 = _tmp7*nhgen_cos(_tmp6);
    const double _tmp16 = _tmp14*_tmp4 + _tmp14*_tmp5 + _tmp15;
    const double _tmp17 = _tmp13*d0 - _tmp13*l + _tmp16;
    const double _tmp18 = _tmp4*lc2*nhgen_cos(th2);
    const double _tmp19 = J2 + (lc2*lc2)*m2;
    const double _tmp20 = J1 + 2*_tmp18 + _tmp19 + (l1*l1)*m2 + (lc1*lc1)*m1;
    const double _tmp21 = _tmp18 + _tmp19;
    /* Outputs */
    double blk_out[25] = {0.0};
    blk_out[0] = _tmp0;
    blk_out[2] = _tmp10;
    blk_out[3] = _tmp11;
    blk_out[4] = _tmp12;
    blk_out[6] = _tmp0;
    blk_out[7] = _tmp17;
    blk_out[8] = _tmp16;
    blk_out[9] = _tmp15;
    blk_out[10] = _tmp10;
    blk_out[11] = _tmp17;
    blk_out[12] = J0 + _tmp20 + (d0*d0)*m0 - 2*d0*l*m0 + (l*l)*m0;
    blk_out[13] = _tmp20;
    blk_out[14] = _tmp21;
    blk_out[15] = _tmp11;
    blk_out[16] = _tmp16;
    blk_out[17] = _tmp20;
    blk_out[18] = _tmp20;
    blk_out[19] = _tmp21;
    blk_out[20] = _tmp12;
    blk_out[21] = _tmp15;
    blk_out[22] = _tmp21;
    blk_out[23] = _tmp21;
    blk_out[24] = _tmp19;
    /* Total ops: 63 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
    _out[16 * _ld] = blk_out[16];
    _out[17 * _ld] = blk_out[17];
    _out[18 * _ld] = blk_out[18];
    _out[19 * _ld] = blk_out[19];
    _out[20 * _ld] = blk_out[20];
    _out[21 * _ld] = blk_out[21];
    _out[22 * _ld] = blk_out[22];
    _out[23 * _ld] = blk_out[23];
    _out[24 * _ld] = blk_out[24];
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

void ddmm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_mass_matrix(q, p, out);
}

void ddmm_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_mass_matrix(in + 0, in + 5, out);
}

void ddmm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[25 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta mass_matrix_meta_ = {
    "mass_matrix", "mass matrix M(q)", 2, mass_matrix_args_,
    2, {5, 5}, 25, 63,
};

const nhgen_kernel_meta *ddmm_mass_matrix_meta(void)
{
    return &mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * bias: velocity terms V(q, q') (Christoffel form)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_bias(const double *q, const double *qd, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double phi_dot = qd[2 * _ld];
    const double th1_dot = qd[3 * _ld];
    const double th2_dot = qd[4 * _ld];
    const double m0 = p[0 * _ld];
    const double m1 = p[2 * _ld];
    const double m2 = p[4 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (28) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (phi_dot*phi_dot);
    const double _tmp2 = _tmp1*m0;
    const double _tmp3 = phi + th1;
    const double _tmp4 = nhgen_cos(_tmp3);
    const double _tmp5 = _tmp1*_tmp4;
    const double _tmp6 = l1*m2;
    const double _tmp7 = (th1_dot*th1_dot);
    const double _tmp8 = _tmp4*_tmp7;
    const double _tmp9 = lc1*m1;
    const double _tmp10 = 2*phi_dot;
    const double _tmp11 = _tmp10*th1_dot;
    const double _tmp12 = _tmp11*_tmp4;
    const double _tmp13 = _tmp3 + th2;
    const double _tmp14 = lc2*m2;
    const double _tmp15 = _tmp14*nhgen_cos(_tmp13);
    const double _tmp16 = (th2_dot*th2_dot);
    const double _tmp17 = _tmp15*th2_dot;
    const double _tmp18 = 2*th1_dot;
    const double _tmp19 = nhgen_sin(phi);
    const double _tmp20 = nhgen_sin(_tmp3);
    const double _tmp21 = _tmp20*_tmp6;
    const double _tmp22 = _tmp20*_tmp9;
    const double _tmp23 = _tmp14*nhgen_sin(_tmp13);
    const double _tmp24 = _tmp23*th2_dot;
    const double _tmp25 = _tmp6*lc2*nhgen_sin(th2);
    const double _tmp26 = _tmp25*th2_dot;
    const double _tmp27 = -_tmp10*_tmp26 - _tmp16*_tmp25 - _tmp18*_tmp26;
    /* Outputs */
    double blk_out[5] = {0.0};
    blk_out[0] = _tmp0*_tmp1*l*m0 - _tmp0*_tmp2*d0 - _tmp1*_tmp15 - _tmp10*_tmp17 - _tmp11*_tmp15 - _tmp12*_tmp6 - _tmp12*_tmp9 - _tmp15*_tmp16 - _tmp15*_tmp7 - _tmp17*_tmp18 - _tmp5*_tmp6 - _tmp5*_tmp9 - _tmp6*_tmp8 - _tmp8*_tmp9;
    blk_out[1] = _tmp1*_tmp19*l*m0 - _tmp1*_tmp21 - _tmp1*_tmp22 - _tmp1*_tmp23 - _tmp10*_tmp24 - _tmp11*_tmp21 - _tmp11*_tmp22 - _tmp11*_tmp23 - _tmp16*_tmp23 - _tmp18*_tmp24 - _tmp19*_tmp2*d0 - _tmp21*_tmp7 - _tmp22*_tmp7 - _tmp23*_tmp7;
    blk_out[2] = _tmp27;
    blk_out[3] = _tmp27;
    blk_out[4] = _tmp1*_tmp25 + _tmp11*_tmp25 + _tmp25*_tmp7;
    /* Total ops: 102 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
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

void ddmm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_bias(q, qd, p, out);
}

void ddmm_bias_packed(const double *restrict in, double *restrict out)
{
    one_bias(in + 0, in + 5, in + 10, out);
}

void ddmm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_qd[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta bias_meta_ = {
    "bias", "velocity terms V(q, q') (Christoffel form)", 3, bias_args_,
    1, {5, 1}, 5, 102,
};

const nhgen_kernel_meta *ddmm_bias_meta(void)
{
    return &bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * input_matrix: input matrix E(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_input_matrix(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (4) */
    const double _tmp0 = (1.0/r);
    const double _tmp1 = _tmp0*nhgen_cos(phi);
    const double _tmp2 = _tmp0*nhgen_sin(phi);
    const double _tmp3 = (1.0/2.0)*_tmp0*b;
    /* Outputs */
    double blk_out[20] = {0.0};
    blk_out[0] = _tmp1;
    blk_out[1] = _tmp1;
    blk_out[4] = _tmp2;
    blk_out[5] = _tmp2;
    blk_out[8] = -_tmp3;
    blk_out[9] = _tmp3;
    blk_out[14] = 1;
    blk_out[19] = 1;
    /* Total ops: 8 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
    _out[16 * _ld] = blk_out[16];
    _out[17 * _ld] = blk_out[17];
    _out[18 * _ld] = blk_out[18];
    _out[19 * _ld] = blk_out[19];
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

void ddmm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_input_matrix(q, p, out);
}

void ddmm_input_matrix_packed(const double *restrict in, double *restrict out)
{
    one_input_matrix(in + 0, in + 5, out);
}

void ddmm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta input_matrix_meta_ = {
    "input_matrix", "input matrix E(q)", 2, input_matrix_args_,
    2, {5, 4}, 20, 8,
};

const nhgen_kernel_meta *ddmm_input_matrix_meta(void)
{
    return &input_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_matrix: constraint matrix A(q)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_matrix(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double l = p[10 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[5] = {0.0};
    blk_out[0] = nhgen_sin(phi);
    blk_out[1] = -nhgen_cos(phi);
    blk_out[2] = l;
    /* Total ops: 3 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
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

void ddmm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_constraint_matrix(q, p, out);
}

void ddmm_constraint_matrix_packed(const double *restrict in, double *restrict out)
{
    one_constraint_matrix(in + 0, in + 5, out);
}

void ddmm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[5 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta constraint_matrix_meta_ = {
    "constraint_matrix", "constraint matrix A(q)", 2, constraint_matrix_args_,
    2, {1, 5}, 5, 3,
};

const nhgen_kernel_meta *ddmm_constraint_matrix_meta(void)
{
    return &constraint_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * constraint_residual: constraint residual A(q) q'
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_constraint_residual(const double *q, const double *qd, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double x_F_dot = qd[0 * _ld];
    const double y_F_dot = qd[1 * _ld];
    const double phi_dot = qd[2 * _ld];
    const double l = p[10 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[1] = {0.0};
    blk_out[0] = l*phi_dot + x_F_dot*nhgen_sin(phi) - y_F_dot*nhgen_cos(phi);
    /* Total ops: 7 */
    _out[0 * _ld] = blk_out[0];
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

void ddmm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out)
{
    one_constraint_residual(q, qd, p, out);
}

void ddmm_constraint_residual_packed(const double *restrict in, double *restrict out)
{
    one_constraint_residual(in + 0, in + 5, in + 10, out);
}

void ddmm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_qd[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta constraint_residual_meta_ = {
    "constraint_residual", "constraint residual A(q) q'", 3, constraint_residual_args_,
    1, {1, 1}, 1, 7,
};

const nhgen_kernel_meta *ddmm_constraint_residual_meta(void)
{
    return &constraint_residual_meta_;
}

/* ---------------------------------------------------------------------------------------
 * null_space: null-space basis S(q), q' = S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_null_space(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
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
    double blk_out[20] = {0.0};
    blk_out[0] = _tmp2 + _tmp6;
    blk_out[1] = _tmp2 - _tmp6;
    blk_out[4] = _tmp7 - _tmp8;
    blk_out[5] = _tmp7 + _tmp8;
    blk_out[8] = -_tmp4;
    blk_out[9] = _tmp4;
    blk_out[14] = 1;
    blk_out[19] = 1;
    /* Total ops: 14 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
    _out[16 * _ld] = blk_out[16];
    _out[17 * _ld] = blk_out[17];
    _out[18 * _ld] = blk_out[18];
    _out[19 * _ld] = blk_out[19];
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

void ddmm_null_space(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_null_space(q, p, out);
}

void ddmm_null_space_packed(const double *restrict in, double *restrict out)
{
    one_null_space(in + 0, in + 5, out);
}

void ddmm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[20 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta null_space_meta_ = {
    "null_space", "null-space basis S(q), q' = S eta", 2, null_space_args_,
    2, {5, 4}, 20, 14,
};

const nhgen_kernel_meta *ddmm_null_space_meta(void)
{
    return &null_space_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_mass_matrix: reduced mass matrix S^T M S
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_mass_matrix(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (43) */
    const double _tmp0 = (r*r);
    const double _tmp1 = (1.0/b);
    const double _tmp2 = nhgen_sin(th1);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = l1*m2;
    const double _tmp5 = _tmp3*_tmp4;
    const double _tmp6 = lc1*m1;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = _tmp1*lc2;
    const double _tmp9 = th1 + th2;
    const double _tmp10 = m2*nhgen_sin(_tmp9);
    const double _tmp11 = _tmp10*_tmp8;
    const double _tmp12 = (1.0/(b*b));
    const double _tmp13 = _tmp12*(l*l);
    const double _tmp14 = (lc1*lc1)*m1;
    const double _tmp15 = (l1*l1)*m2;
    const double _tmp16 = (lc2*lc2)*m2;
    const double _tmp17 = l*nhgen_cos(th1);
    const double _tmp18 = 2*_tmp12;
    const double _tmp19 = _tmp17*_tmp18;
    const double _tmp20 = l*m2*nhgen_cos(_tmp9);
    const double _tmp21 = _tmp4*nhgen_cos(th2);
    const double _tmp22 = _tmp21*lc2;
    const double _tmp23 = 2*_tmp22;
    const double _tmp24 = J0*_tmp12 + J1*_tmp12 + J2*_tmp12 + _tmp12*_tmp14 + _tmp12*_tmp15 + _tmp12*_tmp16 + _tmp12*_tmp23 + _tmp12*(d0*d0)*m0 + _tmp13*m1 + _tmp13*m2 + _tmp18*_tmp20*lc2 + _tmp19*_tmp4 + _tmp19*_tmp6;
    const double _tmp25 = _tmp24 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp26 = _tmp0*(-_tmp24 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp27 = (1.0/2.0)*_tmp10*lc2;
    const double _tmp28 = (1.0/2.0)*_tmp2;
    const double _tmp29 = _tmp28*_tmp4;
    const double _tmp30 = _tmp28*_tmp6;
    const double _tmp31 = _tmp1*_tmp17;
    const double _tmp32 = _tmp21*_tmp8;
    const double _tmp33 = J2*_tmp1 + _tmp1*_tmp16 + _tmp20*_tmp8;
    const double _tmp34 = J1*_tmp1 + _tmp1*_tmp14 + _tmp1*_tmp15 + _tmp31*_tmp4 + _tmp31*_tmp6 + 2*_tmp32 + _tmp33;
    const double _tmp35 = -r*(_tmp27 + _tmp29 + _tmp30 + _tmp34);
    const double _tmp36 = _tmp32 + _tmp33;
    const double _tmp37 = -r*(_tmp27 + _tmp36);
    const double _tmp38 = -_tmp27;
    const double _tmp39 = r*(-_tmp29 - _tmp30 + _tmp34 + _tmp38);
    const double _tmp40 = r*(_tmp36 + _tmp38);
    const double _tmp41 = J2 + _tmp16;
    const double _tmp42 = _tmp22 + _tmp41;
    /* Outputs */
    double blk_out[16] = {0.0};
    blk_out[0] = _tmp0*(_tmp11 + _tmp25 + _tmp5 + _tmp7);
    blk_out[1] = _tmp26;
    blk_out[2] = _tmp35;
    blk_out[3] = _tmp37;
    blk_out[4] = _tmp26;
    blk_out[5] = _tmp0*(-_tmp11 + _tmp25 - _tmp5 - _tmp7);
    blk_out[6] = _tmp39;
    blk_out[7] = _tmp40;
    blk_out[8] = _tmp35;
    blk_out[9] = _tmp39;
    blk_out[10] = J1 + _tmp14 + _tmp15 + _tmp23 + _tmp41;
    blk_out[11] = _tmp42;
    blk_out[12] = _tmp37;
    blk_out[13] = _tmp40;
    blk_out[14] = _tmp42;
    blk_out[15] = _tmp41;
    /* Total ops: 129 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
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

void ddmm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_reduced_mass_matrix(q, p, out);
}

void ddmm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out)
{
    one_reduced_mass_matrix(in + 0, in + 5, out);
}

void ddmm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta reduced_mass_matrix_meta_ = {
    "reduced_mass_matrix", "reduced mass matrix S^T M S", 2, reduced_mass_matrix_args_,
    2, {4, 4}, 16, 129,
};

const nhgen_kernel_meta *ddmm_reduced_mass_matrix_meta(void)
{
    return &reduced_mass_matrix_meta_;
}

/* ---------------------------------------------------------------------------------------
 * reduced_bias: reduced velocity terms S^T M S' eta + S^T V
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_reduced_bias(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double m1 = p[2 * _ld];
    const double m2 = p[4 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (77) */
    const double _tmp0 = (th2_dot*th2_dot);
    const double _tmp1 = th1 + th2;
    const double _tmp2 = nhgen_cos(_tmp1);
    const double _tmp3 = lc2*m2;
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = (1.0/2.0)*_tmp4;
    const double _tmp6 = (1.0/b);
    const double _tmp7 = _tmp6*l;
    const double _tmp8 = nhgen_sin(_tmp1);
    const double _tmp9 = _tmp3*_tmp8;
    const double _tmp10 = _tmp7*_tmp9;
    const double _tmp11 = nhgen_sin(th2);
    const double _tmp12 = _tmp11*l1;
    const double _tmp13 = _tmp12*_tmp3;
    const double _tmp14 = _tmp13*_tmp6;
    const double _tmp15 = _tmp10 + _tmp14;
    const double _tmp16 = _tmp4*th2_dot;
    const double _tmp17 = 2*th2_dot;
    const double _tmp18 = _tmp10*_tmp17 + _tmp14*_tmp17;
    const double _tmp19 = (th1_dot*th1_dot);
    const double _tmp20 = nhgen_sin(th1);
    const double _tmp21 = l1*m2;
    const double _tmp22 = _tmp20*_tmp21;
    const double _tmp23 = _tmp22*_tmp7;
    const double _tmp24 = lc1*m1;
    const double _tmp25 = _tmp20*_tmp24;
    const double _tmp26 = _tmp25*_tmp7;
    const double _tmp27 = nhgen_cos(th1);
    const double _tmp28 = (1.0/2.0)*_tmp27;
    const double _tmp29 = _tmp21*_tmp28;
    const double _tmp30 = _tmp24*_tmp28;
    const double _tmp31 = _tmp29 + _tmp30 + _tmp5;
    const double _tmp32 = (theta_r_dot*theta_r_dot);
    const double _tmp33 = (1.0/(b*b));
    const double _tmp34 = (r*r);
    const double _tmp35 = _tmp33*_tmp34;
    const double _tmp36 = _tmp35*d0*m0;
    const double _tmp37 = _tmp35*l;
    const double _tmp38 = _tmp37*m1;
    const double _tmp39 = _tmp37*m2;
    const double _tmp40 = _tmp27*_tmp35;
    const double _tmp41 = _tmp21*_tmp40;
    const double _tmp42 = _tmp24*_tmp40;
    const double _tmp43 = _tmp35*_tmp4;
    const double _tmp44 = -_tmp36 - _tmp38 - _tmp39 - _tmp41 - _tmp42 - _tmp43;
    const double _tmp45 = _tmp6*r;
    const double _tmp46 = _tmp45*th1_dot;
    const double _tmp47 = _tmp27*_tmp46;
    const double _tmp48 = _tmp21*_tmp47;
    const double _tmp49 = _tmp24*_tmp47;
    const double _tmp50 = _tmp4*_tmp46;
    const double _tmp51 = _tmp16*_tmp45;
    const double _tmp52 = _tmp33*r;
    const double _tmp53 = _tmp52*l;
    const double _tmp54 = 2*_tmp53*th1_dot;
    const double _tmp55 = _tmp22*_tmp54;
    const double _tmp56 = _tmp25*_tmp54;
    const double _tmp57 = _tmp54*_tmp9;
    const double _tmp58 = _tmp17*_tmp53*_tmp9;
    const double _tmp59 = _tmp13*_tmp17;
    const double _tmp60 = _tmp52*_tmp59;
    const double _tmp61 = _tmp55 + _tmp56 + _tmp57 + _tmp58 + _tmp60;
    const double _tmp62 = _tmp48 + _tmp49 + _tmp50 + _tmp51;
    const double _tmp63 = _tmp36*theta_r_dot + _tmp38*theta_r_dot + _tmp39*theta_r_dot + _tmp41*theta_r_dot + _tmp42*theta_r_dot + _tmp43*theta_r_dot;
    const double _tmp64 = (theta_l_dot*theta_l_dot);
    const double _tmp65 = _tmp61 + _tmp62;
    const double _tmp66 = 2*theta_r_dot;
    const double _tmp67 = _tmp22*_tmp37;
    const double _tmp68 = _tmp25*_tmp37;
    const double _tmp69 = _tmp37*_tmp8;
    const double _tmp70 = _tmp3*_tmp69;
    const double _tmp71 = _tmp34*_tmp6;
    const double _tmp72 = _tmp29*_tmp71 + _tmp30*_tmp71 + _tmp5*_tmp71;
    const double _tmp73 = _tmp12*_tmp46;
    const double _tmp74 = _tmp12*_tmp35;
    const double _tmp75 = (1.0/2.0)*_tmp2*_tmp71;
    const double _tmp76 = _tmp69 + _tmp74;
    /* Outputs */
    double blk_out[4] = {0.0};
    blk_out[0] = r*(_tmp0*(_tmp15 - _tmp5) + _tmp19*(_tmp10 + _tmp23 + _tmp26 - _tmp31) + _tmp32*_tmp44 + th1_dot*(-_tmp16 + _tmp18) + theta_l_dot*(-_tmp55 - _tmp56 - _tmp57 - _tmp58 - _tmp60 + _tmp62 + _tmp63) + theta_r_dot*(-_tmp48 - _tmp49 - _tmp50 - _tmp51 + _tmp61));
    blk_out[1] = r*(_tmp0*(-_tmp15 - _tmp5) + _tmp19*(-_tmp10 - _tmp23 - _tmp26 - _tmp31) + _tmp44*_tmp64 - _tmp65*theta_r_dot + th1_dot*(-_tmp16 - _tmp18) + theta_l_dot*(_tmp63 + _tmp65));
    blk_out[2] = -_tmp0*_tmp13 - _tmp14*_tmp66*r*th2_dot + _tmp32*(_tmp67 + _tmp68 + _tmp70 + _tmp72) - _tmp59*th1_dot + _tmp64*(_tmp20*_tmp33*_tmp34*l*l1*m2 + _tmp20*_tmp33*_tmp34*l*lc1*m1 + _tmp33*_tmp34*_tmp8*l*lc2*m2 - _tmp72) + theta_l_dot*(2*_tmp11*_tmp6*l1*lc2*m2*r*th2_dot - _tmp66*_tmp67 - _tmp66*_tmp68 - _tmp66*_tmp70);
    blk_out[3] = _tmp3*(_tmp12*_tmp19 + _tmp32*(_tmp75 + _tmp76) + _tmp64*(-_tmp75 + _tmp76) + _tmp66*_tmp73 + theta_l_dot*(-_tmp66*_tmp69 - _tmp66*_tmp74 - 2*_tmp73));
    /* Total ops: 222 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_reduced_bias(q, eta, p, out);
}

void ddmm_reduced_bias_packed(const double *restrict in, double *restrict out)
{
    one_reduced_bias(in + 0, in + 5, in + 9, out);
}

void ddmm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta reduced_bias_meta_ = {
    "reduced_bias", "reduced velocity terms S^T M S' eta + S^T V", 3, reduced_bias_args_,
    1, {4, 1}, 4, 222,
};

const nhgen_kernel_meta *ddmm_reduced_bias_meta(void)
{
    return &reduced_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * kinetic_energy: kinetic energy 1/2 eta^T S^T M S eta
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_kinetic_energy(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (82) */
    const double _tmp0 = th1_dot*th2_dot;
    const double _tmp1 = (th1_dot*th1_dot);
    const double _tmp2 = (1.0/2.0)*_tmp1;
    const double _tmp3 = (1.0/2.0)*(th2_dot*th2_dot);
    const double _tmp4 = (lc2*lc2);
    const double _tmp5 = _tmp4*m2;
    const double _tmp6 = theta_l_dot*theta_r_dot;
    const double _tmp7 = _tmp6*m0;
    const double _tmp8 = (r*r);
    const double _tmp9 = (1.0/4.0)*_tmp8;
    const double _tmp10 = _tmp6*_tmp9;
    const double _tmp11 = (1.0/b);
    const double _tmp12 = _tmp11*r;
    const double _tmp13 = _tmp12*theta_r_dot;
    const double _tmp14 = _tmp13*th1_dot;
    const double _tmp15 = J2*th2_dot;
    const double _tmp16 = l1*m2;
    const double _tmp17 = _tmp16*lc2*nhgen_cos(th2);
    const double _tmp18 = (l1*l1);
    const double _tmp19 = _tmp2*m2;
    const double _tmp20 = (lc1*lc1)*m1;
    const double _tmp21 = (theta_l_dot*theta_l_dot);
    const double _tmp22 = (1.0/8.0)*_tmp8;
    const double _tmp23 = _tmp22*m0;
    const double _tmp24 = (theta_r_dot*theta_r_dot);
    const double _tmp25 = _tmp22*m1;
    const double _tmp26 = _tmp22*m2;
    const double _tmp27 = _tmp12*theta_l_dot;
    const double _tmp28 = _tmp27*th1_dot;
    const double _tmp29 = (1.0/2.0)*nhgen_sin(th1);
    const double _tmp30 = r*th1_dot;
    const double _tmp31 = _tmp29*_tmp30;
    const double _tmp32 = _tmp16*_tmp31;
    const double _tmp33 = lc1*m1;
    const double _tmp34 = _tmp31*_tmp33;
    const double _tmp35 = _tmp8/(b*b);
    const double _tmp36 = _tmp35*_tmp6;
    const double _tmp37 = _tmp18*m2;
    const double _tmp38 = _tmp5*th2_dot;
    const double _tmp39 = lc2*m2;
    const double _tmp40 = th1 + th2;
    const double _tmp41 = (1.0/2.0)*nhgen_sin(_tmp40);
    const double _tmp42 = _tmp39*_tmp41;
    const double _tmp43 = _tmp30*_tmp42;
    const double _tmp44 = _tmp42*r*th2_dot;
    const double _tmp45 = (1.0/2.0)*_tmp35;
    const double _tmp46 = J0*_tmp45;
    const double _tmp47 = J1*_tmp45;
    const double _tmp48 = J2*_tmp45;
    const double _tmp49 = nhgen_cos(th1);
    const double _tmp50 = _tmp14*l;
    const double _tmp51 = _tmp49*_tmp50;
    const double _tmp52 = _tmp13*th2_dot;
    const double _tmp53 = _tmp49*l;
    const double _tmp54 = _tmp28*_tmp53;
    const double _tmp55 = 2*_tmp17;
    const double _tmp56 = _tmp27*th2_dot;
    const double _tmp57 = (d0*d0);
    const double _tmp58 = (l*l);
    const double _tmp59 = _tmp58*m1;
    const double _tmp60 = _tmp58*m2;
    const double _tmp61 = nhgen_cos(_tmp40);
    const double _tmp62 = _tmp39*_tmp61;
    const double _tmp63 = _tmp62*l;
    const double _tmp64 = _tmp21*_tmp45;
    const double _tmp65 = _tmp57*m0;
    const double _tmp66 = _tmp24*_tmp45;
    const double _tmp67 = _tmp16*_tmp21;
    const double _tmp68 = _tmp11*_tmp8;
    const double _tmp69 = _tmp29*_tmp68;
    const double _tmp70 = _tmp16*_tmp24;
    const double _tmp71 = _tmp33*_tmp69;
    const double _tmp72 = _tmp35*l;
    const double _tmp73 = _tmp49*_tmp72;
    const double _tmp74 = _tmp33*_tmp73;
    const double _tmp75 = _tmp17*_tmp35;
    const double _tmp76 = 2*_tmp36;
    const double _tmp77 = _tmp53*_tmp76;
    const double _tmp78 = _tmp21*_tmp39;
    const double _tmp79 = _tmp41*_tmp68;
    const double _tmp80 = _tmp24*_tmp39;
    const double _tmp81 = _tmp61*_tmp72;
    /* Outputs */
    double blk_out[1] = {0.0};
    blk_out[0] = -J0*_tmp36 + J1*_tmp14 + J1*_tmp2 - J1*_tmp28 - J1*_tmp36 + J2*_tmp0 + J2*_tmp14 + J2*_tmp2 - J2*_tmp28 + J2*_tmp3 - J2*_tmp36 + _tmp0*_tmp17 + _tmp0*_tmp5 + _tmp1*_tmp17 + _tmp10*m1 + _tmp10*m2 + _tmp13*_tmp15 + _tmp13*_tmp38 + _tmp14*_tmp20 + _tmp14*_tmp37 + _tmp14*_tmp5 + _tmp14*_tmp55 - _tmp15*_tmp27 + _tmp16*_tmp51 - _tmp16*_tmp54 - _tmp16*_tmp77 + _tmp17*_tmp52 - _tmp17*_tmp56 - _tmp17*_tmp76 + _tmp18*_tmp19 + _tmp19*_tmp4 + _tmp2*_tmp20 - _tmp20*_tmp28 - _tmp20*_tmp36 + _tmp20*_tmp64 + _tmp20*_tmp66 + _tmp21*_tmp23 + _tmp21*_tmp25 + _tmp21*_tmp26 + _tmp21*_tmp46 + _tmp21*_tmp47 + _tmp21*_tmp48 + _tmp21*_tmp71 + _tmp21*_tmp74 + _tmp21*_tmp75 + _tmp23*_tmp24 + _tmp24*_tmp25 + _tmp24*_tmp26 + _tmp24*_tmp46 + _tmp24*_tmp47 + _tmp24*_tmp48 - _tmp24*_tmp71 + _tmp24*_tmp74 + _tmp24*_tmp75 - _tmp27*_tmp38 - _tmp28*_tmp37 - _tmp28*_tmp5 - _tmp28*_tmp55 - _tmp28*_tmp63 + _tmp3*_tmp5 - _tmp32*theta_l_dot - _tmp32*theta_r_dot + _tmp33*_tmp51 - _tmp33*_tmp54 - _tmp33*_tmp77 - _tmp34*theta_l_dot - _tmp34*theta_r_dot - _tmp35*_tmp57*_tmp7 - _tmp36*_tmp37 - _tmp36*_tmp5 - _tmp36*_tmp59 - _tmp36*_tmp60 + _tmp37*_tmp64 + _tmp37*_tmp66 - _tmp43*theta_l_dot - _tmp43*theta_r_dot - _tmp44*theta_l_dot - _tmp44*theta_r_dot + _tmp5*_tmp64 + _tmp5*_tmp66 + _tmp50*_tmp62 + _tmp52*_tmp63 - _tmp56*_tmp63 + _tmp59*_tmp64 + _tmp59*_tmp66 + _tmp60*_tmp64 + _tmp60*_tmp66 - _tmp63*_tmp76 + _tmp64*_tmp65 + _tmp65*_tmp66 + _tmp67*_tmp69 + _tmp67*_tmp73 - _tmp69*_tmp70 + _tmp7*_tmp9 + _tmp70*_tmp73 + _tmp78*_tmp79 + _tmp78*_tmp81 - _tmp79*_tmp80 + _tmp80*_tmp81;
    /* Total ops: 288 */
    _out[0 * _ld] = blk_out[0];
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

void ddmm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_kinetic_energy(q, eta, p, out);
}

void ddmm_kinetic_energy_packed(const double *restrict in, double *restrict out)
{
    one_kinetic_energy(in + 0, in + 5, in + 9, out);
}

void ddmm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta kinetic_energy_meta_ = {
    "kinetic_energy", "kinetic energy 1/2 eta^T S^T M S eta", 3, kinetic_energy_args_,
    0, {1, 1}, 1, 288,
};

const nhgen_kernel_meta *ddmm_kinetic_energy_meta(void)
{
    return &kinetic_energy_meta_;
}

/* ---------------------------------------------------------------------------------------
 * forward_dynamics: [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_forward_dynamics(const double *q, const double *eta, const double *tau, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (116) */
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
    const double _tmp10 = (r*r);
    const double _tmp11 = nhgen_sin(th1);
    const double _tmp12 = _tmp11*_tmp4;
    const double _tmp13 = l1*m2;
    const double _tmp14 = _tmp12*_tmp13;
    const double _tmp15 = lc1*m1;
    const double _tmp16 = _tmp12*_tmp15;
    const double _tmp17 = th1 + th2;
    const double _tmp18 = nhgen_sin(_tmp17);
    const double _tmp19 = lc2*m2;
    const double _tmp20 = _tmp18*_tmp19;
    const double _tmp21 = _tmp20*_tmp4;
    const double _tmp22 = (1.0/(b*b));
    const double _tmp23 = _tmp22*m0;
    const double _tmp24 = _tmp22*(l*l);
    const double _tmp25 = (lc1*lc1)*m1;
    const double _tmp26 = (l1*l1)*m2;
    const double _tmp27 = (lc2*lc2)*m2;
    const double _tmp28 = nhgen_cos(th1);
    const double _tmp29 = _tmp13*_tmp28;
    const double _tmp30 = 2*_tmp22;
    const double _tmp31 = _tmp30*l;
    const double _tmp32 = _tmp15*_tmp28;
    const double _tmp33 = nhgen_cos(_tmp17);
    const double _tmp34 = _tmp19*_tmp33;
    const double _tmp35 = _tmp19*l1*nhgen_cos(th2);
    const double _tmp36 = 2*_tmp35;
    const double _tmp37 = J0*_tmp22 + J1*_tmp22 + J2*_tmp22 + _tmp22*_tmp25 + _tmp22*_tmp26 + _tmp22*_tmp27 + _tmp22*_tmp36 + _tmp23*(d0*d0) + _tmp24*m1 + _tmp24*m2 + _tmp29*_tmp31 + _tmp31*_tmp32 + _tmp31*_tmp34;
    const double _tmp38 = _tmp37 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp39 = _tmp10*(-_tmp37 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp40 = (1.0/2.0)*_tmp20;
    const double _tmp41 = (1.0/2.0)*_tmp11;
    const double _tmp42 = _tmp13*_tmp41;
    const double _tmp43 = _tmp15*_tmp41;
    const double _tmp44 = _tmp4*l;
    const double _tmp45 = _tmp35*_tmp4;
    const double _tmp46 = J2*_tmp4 + _tmp27*_tmp4 + _tmp34*_tmp44;
    const double _tmp47 = J1*_tmp4 + _tmp25*_tmp4 + _tmp26*_tmp4 + _tmp29*_tmp44 + _tmp32*_tmp44 + 2*_tmp45 + _tmp46;
    const double _tmp48 = -r*(_tmp40 + _tmp42 + _tmp43 + _tmp47);
    const double _tmp49 = _tmp45 + _tmp46;
    const double _tmp50 = -r*(_tmp40 + _tmp49);
    const double _tmp51 = -_tmp40;
    const double _tmp52 = r*(-_tmp42 - _tmp43 + _tmp47 + _tmp51);
    const double _tmp53 = r*(_tmp49 + _tmp51);
    const double _tmp54 = J2 + _tmp27;
    const double _tmp55 = _tmp35 + _tmp54;
    const double _tmp56 = (th2_dot*th2_dot);
    const double _tmp57 = (1.0/2.0)*_tmp34;
    const double _tmp58 = _tmp21*l;
    const double _tmp59 = nhgen_sin(th2);
    const double _tmp60 = _tmp59*l1;
    const double _tmp61 = _tmp19*_tmp60;
    const double _tmp62 = _tmp4*_tmp61;
    const double _tmp63 = _tmp58 + _tmp62;
    const double _tmp64 = _tmp34*th2_dot;
    const double _tmp65 = 2*th2_dot;
    const double _tmp66 = _tmp58*_tmp65 + _tmp62*_tmp65;
    const double _tmp67 = (th1_dot*th1_dot);
    const double _tmp68 = _tmp14*l;
    const double _tmp69 = _tmp16*l;
    const double _tmp70 = (1.0/2.0)*_tmp28;
    const double _tmp71 = _tmp13*_tmp70;
    const double _tmp72 = _tmp15*_tmp70;
    const double _tmp73 = _tmp57 + _tmp71 + _tmp72;
    const double _tmp74 = (theta_r_dot*theta_r_dot);
    const double _tmp75 = _tmp10*_tmp23*d0;
    const double _tmp76 = _tmp10*_tmp22;
    const double _tmp77 = _tmp76*l;
    const double _tmp78 = _tmp77*m1;
    const double _tmp79 = _tmp77*m2;
    const double _tmp80 = _tmp29*_tmp76;
    const double _tmp81 = _tmp32*_tmp76;
    const double _tmp82 = _tmp34*_tmp76;
    const double _tmp83 = -_tmp75 - _tmp78 - _tmp79 - _tmp80 - _tmp81 - _tmp82;
    const double _tmp84 = _tmp5*th1_dot;
    const double _tmp85 = _tmp29*_tmp84;
    const double _tmp86 = _tmp32*_tmp84;
    const double _tmp87 = _tmp34*_tmp84;
    const double _tmp88 = _tmp5*_tmp64;
    const double _tmp89 = _tmp31*r;
    const double _tmp90 = _tmp89*th1_dot;
    const double _tmp91 = _tmp11*_tmp90;
    const double _tmp92 = _tmp13*_tmp91;
    const double _tmp93 = _tmp15*_tmp91;
    const double _tmp94 = _tmp20*_tmp90;
    const double _tmp95 = _tmp20*_tmp89*th2_dot;
    const double _tmp96 = _tmp30*_tmp61*r*th2_dot;
    const double _tmp97 = _tmp92 + _tmp93 + _tmp94 + _tmp95 + _tmp96;
    const double _tmp98 = _tmp85 + _tmp86 + _tmp87 + _tmp88;
    const double _tmp99 = _tmp75*theta_r_dot + _tmp78*theta_r_dot + _tmp79*theta_r_dot + _tmp80*theta_r_dot + _tmp81*theta_r_dot + _tmp82*theta_r_dot;
    const double _tmp100 = (theta_l_dot*theta_l_dot);
    const double _tmp101 = _tmp97 + _tmp98;
    const double _tmp102 = _tmp61*_tmp65;
    const double _tmp103 = _tmp5*theta_r_dot;
    const double _tmp104 = _tmp11*_tmp77;
    const double _tmp105 = _tmp104*_tmp13;
    const double _tmp106 = 2*theta_r_dot;
    const double _tmp107 = _tmp104*_tmp15;
    const double _tmp108 = _tmp20*_tmp77;
    const double _tmp109 = _tmp10*_tmp4;
    const double _tmp110 = _tmp109*_tmp57 + _tmp109*_tmp71 + _tmp109*_tmp72;
    const double _tmp111 = 2*_tmp60;
    const double _tmp112 = _tmp60*_tmp76;
    const double _tmp113 = _tmp18*_tmp77;
    const double _tmp114 = (1.0/2.0)*_tmp109*_tmp33;
    const double _tmp115 = _tmp112 + _tmp113;
    /* Outputs */
    double blk_qdot[5] = {0.0};
    blk_qdot[0] = theta_l_dot*(_tmp2 + _tmp7) + theta_r_dot*(_tmp2 - _tmp7);
    blk_qdot[1] = theta_l_dot*(_tmp8 - _tmp9) + theta_r_dot*(_tmp8 + _tmp9);
    blk_qdot[2] = _tmp4*r*theta_r_dot - _tmp5*theta_l_dot;
    blk_qdot[3] = th1_dot;
    blk_qdot[4] = th2_dot;
    double blk_Mr[16] = {0.0};
    blk_Mr[0] = _tmp10*(_tmp14 + _tmp16 + _tmp21 + _tmp38);
    blk_Mr[1] = _tmp39;
    blk_Mr[2] = _tmp48;
    blk_Mr[3] = _tmp50;
    blk_Mr[4] = _tmp39;
    blk_Mr[5] = _tmp10*(-_tmp14 - _tmp16 - _tmp21 + _tmp38);
    blk_Mr[6] = _tmp52;
    blk_Mr[7] = _tmp53;
    blk_Mr[8] = _tmp48;
    blk_Mr[9] = _tmp52;
    blk_Mr[10] = J1 + _tmp25 + _tmp26 + _tmp36 + _tmp54;
    blk_Mr[11] = _tmp55;
    blk_Mr[12] = _tmp50;
    blk_Mr[13] = _tmp53;
    blk_Mr[14] = _tmp55;
    blk_Mr[15] = _tmp54;
    double blk_Vr[4] = {0.0};
    blk_Vr[0] = r*(_tmp56*(-_tmp57 + _tmp63) + _tmp67*(_tmp58 + _tmp68 + _tmp69 - _tmp73) + _tmp74*_tmp83 + th1_dot*(-_tmp64 + _tmp66) + theta_l_dot*(-_tmp92 - _tmp93 - _tmp94 - _tmp95 - _tmp96 + _tmp98 + _tmp99) + theta_r_dot*(-_tmp85 - _tmp86 - _tmp87 - _tmp88 + _tmp97));
    blk_Vr[1] = r*(_tmp100*_tmp83 - _tmp101*theta_r_dot + _tmp56*(-_tmp57 - _tmp63) + _tmp67*(-_tmp58 - _tmp68 - _tmp69 - _tmp73) + th1_dot*(-_tmp64 - _tmp66) + theta_l_dot*(_tmp101 + _tmp99));
    blk_Vr[2] = _tmp100*(_tmp10*_tmp11*_tmp22*l*l1*m2 + _tmp10*_tmp11*_tmp22*l*lc1*m1 + _tmp10*_tmp18*_tmp22*l*lc2*m2 - _tmp110) - _tmp102*_tmp103 - _tmp102*th1_dot - _tmp56*_tmp61 + _tmp74*(_tmp105 + _tmp107 + _tmp108 + _tmp110) + theta_l_dot*(-_tmp105*_tmp106 - _tmp106*_tmp107 - _tmp106*_tmp108 + 2*_tmp4*_tmp59*l1*lc2*m2*r*th2_dot);
    blk_Vr[3] = _tmp19*(_tmp100*(-_tmp114 + _tmp115) + _tmp103*_tmp111*th1_dot + _tmp60*_tmp67 + _tmp74*(_tmp114 + _tmp115) + theta_l_dot*(-_tmp106*_tmp112 - _tmp106*_tmp113 - _tmp111*_tmp84));
    double blk_rhs[4];
    blk_rhs[0] = tau[0 * _ld] - blk_Vr[0];
    blk_rhs[1] = tau[1 * _ld] - blk_Vr[1];
    blk_rhs[2] = tau[2 * _ld] - blk_Vr[2];
    blk_rhs[3] = tau[3 * _ld] - blk_Vr[3];
    double blk_etad[4];
    /* etad = Mr^-1 rhs (adjugate over determinant) */
    {
        const double _a0_0 = blk_Mr[0];
        const double _a0_1 = blk_Mr[1];
        const double _a0_2 = blk_Mr[2];
        const double _a0_3 = blk_Mr[3];
        const double _a1_0 = blk_Mr[4];
        const double _a1_1 = blk_Mr[5];
        const double _a1_2 = blk_Mr[6];
        const double _a1_3 = blk_Mr[7];
        const double _a2_0 = blk_Mr[8];
        const double _a2_1 = blk_Mr[9];
        const double _a2_2 = blk_Mr[10];
        const double _a2_3 = blk_Mr[11];
        const double _a3_0 = blk_Mr[12];
        const double _a3_1 = blk_Mr[13];
        const double _a3_2 = blk_Mr[14];
        const double _a3_3 = blk_Mr[15];
        const double _b0_0 = blk_rhs[0];
        const double _b1_0 = blk_rhs[1];
        const double _b2_0 = blk_rhs[2];
        const double _b3_0 = blk_rhs[3];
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
        blk_etad[0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19));
        blk_etad[1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19));
        blk_etad[2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25));
        blk_etad[3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0;
    }
    double blk_out[9];
    blk_out[0] = blk_qdot[0];
    blk_out[1] = blk_qdot[1];
    blk_out[2] = blk_qdot[2];
    blk_out[3] = blk_qdot[3];
    blk_out[4] = blk_qdot[4];
    blk_out[5] = blk_etad[0];
    blk_out[6] = blk_etad[1];
    blk_out[7] = blk_etad[2];
    blk_out[8] = blk_etad[3];
    /* Total ops: 354 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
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

void ddmm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out)
{
    one_forward_dynamics(q, eta, tau, p, out);
}

void ddmm_forward_dynamics_packed(const double *restrict in, double *restrict out)
{
    one_forward_dynamics(in + 0, in + 5, in + 9, in + 13, out);
}

void ddmm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_tau[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"tau", 4, "tau_l,tau_r,tau_1,tau_2", "input torques / forces"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta forward_dynamics_meta_ = {
    "forward_dynamics", "[q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]", 4, forward_dynamics_args_,
    1, {9, 1}, 9, 354,
};

const nhgen_kernel_meta *ddmm_forward_dynamics_meta(void)
{
    return &forward_dynamics_meta_;
}

/* ---------------------------------------------------------------------------------------
 * linearizing_torque: tau = S^T M S u + V' (paper 000 eq. 12)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_linearizing_torque(const double *q, const double *eta, const double *u, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (107) */
    const double _tmp0 = (r*r);
    const double _tmp1 = (1.0/b);
    const double _tmp2 = nhgen_sin(th1);
    const double _tmp3 = _tmp1*_tmp2;
    const double _tmp4 = l1*m2;
    const double _tmp5 = _tmp3*_tmp4;
    const double _tmp6 = lc1*m1;
    const double _tmp7 = _tmp3*_tmp6;
    const double _tmp8 = th1 + th2;
    const double _tmp9 = nhgen_sin(_tmp8);
    const double _tmp10 = lc2*m2;
    const double _tmp11 = _tmp10*_tmp9;
    const double _tmp12 = _tmp1*_tmp11;
    const double _tmp13 = (1.0/(b*b));
    const double _tmp14 = _tmp13*m0;
    const double _tmp15 = _tmp13*(l*l);
    const double _tmp16 = (lc1*lc1)*m1;
    const double _tmp17 = (l1*l1)*m2;
    const double _tmp18 = (lc2*lc2)*m2;
    const double _tmp19 = nhgen_cos(th1);
    const double _tmp20 = _tmp19*_tmp4;
    const double _tmp21 = 2*_tmp13;
    const double _tmp22 = _tmp21*l;
    const double _tmp23 = _tmp19*_tmp6;
    const double _tmp24 = nhgen_cos(_tmp8);
    const double _tmp25 = _tmp10*_tmp24;
    const double _tmp26 = _tmp10*l1*nhgen_cos(th2);
    const double _tmp27 = 2*_tmp26;
    const double _tmp28 = J0*_tmp13 + J1*_tmp13 + J2*_tmp13 + _tmp13*_tmp16 + _tmp13*_tmp17 + _tmp13*_tmp18 + _tmp13*_tmp27 + _tmp14*(d0*d0) + _tmp15*m1 + _tmp15*m2 + _tmp20*_tmp22 + _tmp22*_tmp23 + _tmp22*_tmp25;
    const double _tmp29 = _tmp28 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp30 = _tmp0*(-_tmp28 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp31 = (1.0/2.0)*_tmp11;
    const double _tmp32 = (1.0/2.0)*_tmp2;
    const double _tmp33 = _tmp32*_tmp4;
    const double _tmp34 = _tmp32*_tmp6;
    const double _tmp35 = _tmp1*l;
    const double _tmp36 = _tmp1*_tmp26;
    const double _tmp37 = J2*_tmp1 + _tmp1*_tmp18 + _tmp25*_tmp35;
    const double _tmp38 = J1*_tmp1 + _tmp1*_tmp16 + _tmp1*_tmp17 + _tmp20*_tmp35 + _tmp23*_tmp35 + 2*_tmp36 + _tmp37;
    const double _tmp39 = -r*(_tmp31 + _tmp33 + _tmp34 + _tmp38);
    const double _tmp40 = _tmp36 + _tmp37;
    const double _tmp41 = -r*(_tmp31 + _tmp40);
    const double _tmp42 = -_tmp31;
    const double _tmp43 = r*(-_tmp33 - _tmp34 + _tmp38 + _tmp42);
    const double _tmp44 = r*(_tmp40 + _tmp42);
    const double _tmp45 = J2 + _tmp18;
    const double _tmp46 = _tmp26 + _tmp45;
    const double _tmp47 = (th2_dot*th2_dot);
    const double _tmp48 = (1.0/2.0)*_tmp25;
    const double _tmp49 = _tmp12*l;
    const double _tmp50 = nhgen_sin(th2);
    const double _tmp51 = _tmp50*l1;
    const double _tmp52 = _tmp10*_tmp51;
    const double _tmp53 = _tmp1*_tmp52;
    const double _tmp54 = _tmp49 + _tmp53;
    const double _tmp55 = _tmp25*th2_dot;
    const double _tmp56 = 2*th2_dot;
    const double _tmp57 = _tmp49*_tmp56 + _tmp53*_tmp56;
    const double _tmp58 = (th1_dot*th1_dot);
    const double _tmp59 = _tmp5*l;
    const double _tmp60 = _tmp7*l;
    const double _tmp61 = (1.0/2.0)*_tmp19;
    const double _tmp62 = _tmp4*_tmp61;
    const double _tmp63 = _tmp6*_tmp61;
    const double _tmp64 = _tmp48 + _tmp62 + _tmp63;
    const double _tmp65 = (theta_r_dot*theta_r_dot);
    const double _tmp66 = _tmp0*_tmp14*d0;
    const double _tmp67 = _tmp0*_tmp13;
    const double _tmp68 = _tmp67*l;
    const double _tmp69 = _tmp68*m1;
    const double _tmp70 = _tmp68*m2;
    const double _tmp71 = _tmp20*_tmp67;
    const double _tmp72 = _tmp23*_tmp67;
    const double _tmp73 = _tmp25*_tmp67;
    const double _tmp74 = -_tmp66 - _tmp69 - _tmp70 - _tmp71 - _tmp72 - _tmp73;
    const double _tmp75 = _tmp1*r;
    const double _tmp76 = _tmp75*th1_dot;
    const double _tmp77 = _tmp20*_tmp76;
    const double _tmp78 = _tmp23*_tmp76;
    const double _tmp79 = _tmp25*_tmp76;
    const double _tmp80 = _tmp55*_tmp75;
    const double _tmp81 = _tmp22*r;
    const double _tmp82 = _tmp81*th1_dot;
    const double _tmp83 = _tmp2*_tmp82;
    const double _tmp84 = _tmp4*_tmp83;
    const double _tmp85 = _tmp6*_tmp83;
    const double _tmp86 = _tmp11*_tmp82;
    const double _tmp87 = _tmp11*_tmp81*th2_dot;
    const double _tmp88 = r*th2_dot;
    const double _tmp89 = _tmp21*_tmp52*_tmp88;
    const double _tmp90 = _tmp84 + _tmp85 + _tmp86 + _tmp87 + _tmp89;
    const double _tmp91 = _tmp77 + _tmp78 + _tmp79 + _tmp80;
    const double _tmp92 = _tmp66*theta_r_dot + _tmp69*theta_r_dot + _tmp70*theta_r_dot + _tmp71*theta_r_dot + _tmp72*theta_r_dot + _tmp73*theta_r_dot;
    const double _tmp93 = (theta_l_dot*theta_l_dot);
    const double _tmp94 = _tmp90 + _tmp91;
    const double _tmp95 = 2*theta_r_dot;
    const double _tmp96 = _tmp2*_tmp68;
    const double _tmp97 = _tmp4*_tmp96;
    const double _tmp98 = _tmp6*_tmp96;
    const double _tmp99 = _tmp11*_tmp68;
    const double _tmp100 = _tmp0*_tmp1;
    const double _tmp101 = _tmp100*_tmp48 + _tmp100*_tmp62 + _tmp100*_tmp63;
    const double _tmp102 = _tmp51*_tmp76;
    const double _tmp103 = _tmp51*_tmp67;
    const double _tmp104 = _tmp68*_tmp9;
    const double _tmp105 = (1.0/2.0)*_tmp100*_tmp24;
    const double _tmp106 = _tmp103 + _tmp104;
    /* Outputs */
    double blk_Mr[16] = {0.0};
    blk_Mr[0] = _tmp0*(_tmp12 + _tmp29 + _tmp5 + _tmp7);
    blk_Mr[1] = _tmp30;
    blk_Mr[2] = _tmp39;
    blk_Mr[3] = _tmp41;
    blk_Mr[4] = _tmp30;
    blk_Mr[5] = _tmp0*(-_tmp12 + _tmp29 - _tmp5 - _tmp7);
    blk_Mr[6] = _tmp43;
    blk_Mr[7] = _tmp44;
    blk_Mr[8] = _tmp39;
    blk_Mr[9] = _tmp43;
    blk_Mr[10] = J1 + _tmp16 + _tmp17 + _tmp27 + _tmp45;
    blk_Mr[11] = _tmp46;
    blk_Mr[12] = _tmp41;
    blk_Mr[13] = _tmp44;
    blk_Mr[14] = _tmp46;
    blk_Mr[15] = _tmp45;
    double blk_Vr[4] = {0.0};
    blk_Vr[0] = r*(_tmp47*(-_tmp48 + _tmp54) + _tmp58*(_tmp49 + _tmp59 + _tmp60 - _tmp64) + _tmp65*_tmp74 + th1_dot*(-_tmp55 + _tmp57) + theta_l_dot*(-_tmp84 - _tmp85 - _tmp86 - _tmp87 - _tmp89 + _tmp91 + _tmp92) + theta_r_dot*(-_tmp77 - _tmp78 - _tmp79 - _tmp80 + _tmp90));
    blk_Vr[1] = r*(_tmp47*(-_tmp48 - _tmp54) + _tmp58*(-_tmp49 - _tmp59 - _tmp60 - _tmp64) + _tmp74*_tmp93 - _tmp94*theta_r_dot + th1_dot*(-_tmp55 - _tmp57) + theta_l_dot*(_tmp92 + _tmp94));
    blk_Vr[2] = -_tmp47*_tmp52 - _tmp52*_tmp56*th1_dot - _tmp53*_tmp88*_tmp95 + _tmp65*(_tmp101 + _tmp97 + _tmp98 + _tmp99) + _tmp93*(_tmp0*_tmp13*_tmp2*l*l1*m2 + _tmp0*_tmp13*_tmp2*l*lc1*m1 + _tmp0*_tmp13*_tmp9*l*lc2*m2 - _tmp101) + theta_l_dot*(2*_tmp1*_tmp50*l1*lc2*m2*r*th2_dot - _tmp95*_tmp97 - _tmp95*_tmp98 - _tmp95*_tmp99);
    blk_Vr[3] = _tmp10*(_tmp102*_tmp95 + _tmp51*_tmp58 + _tmp65*(_tmp105 + _tmp106) + _tmp93*(-_tmp105 + _tmp106) + theta_l_dot*(-2*_tmp102 - _tmp103*_tmp95 - _tmp104*_tmp95));
    double blk_Mu[4];
    blk_Mu[0] = blk_Mr[0]*u[0 * _ld] + blk_Mr[1]*u[1 * _ld] + blk_Mr[2]*u[2 * _ld] + blk_Mr[3]*u[3 * _ld];
    blk_Mu[1] = blk_Mr[4]*u[0 * _ld] + blk_Mr[5]*u[1 * _ld] + blk_Mr[6]*u[2 * _ld] + blk_Mr[7]*u[3 * _ld];
    blk_Mu[2] = blk_Mr[8]*u[0 * _ld] + blk_Mr[9]*u[1 * _ld] + blk_Mr[10]*u[2 * _ld] + blk_Mr[11]*u[3 * _ld];
    blk_Mu[3] = blk_Mr[12]*u[0 * _ld] + blk_Mr[13]*u[1 * _ld] + blk_Mr[14]*u[2 * _ld] + blk_Mr[15]*u[3 * _ld];
    double blk_out[4];
    blk_out[0] = blk_Mu[0] + blk_Vr[0];
    blk_out[1] = blk_Mu[1] + blk_Vr[1];
    blk_out[2] = blk_Mu[2] + blk_Vr[2];
    blk_out[3] = blk_Mu[3] + blk_Vr[3];
    /* Total ops: 331 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out)
{
    one_linearizing_torque(q, eta, u, p, out);
}

void ddmm_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_linearizing_torque(in + 0, in + 5, in + 9, in + 13, out);
}

void ddmm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_u[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"u", 4, "u1,u2,u3,u4", "commanded speed accelerations eta'"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta linearizing_torque_meta_ = {
    "linearizing_torque", "tau = S^T M S u + V' (paper 000 eq. 12)", 4, linearizing_torque_args_,
    1, {4, 1}, 4, 331,
};

const nhgen_kernel_meta *ddmm_linearizing_torque_meta(void)
{
    return &linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_output: platform map [x_F', y_F'] from the wheel rates: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_output(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = q[0 * _ld];
    const double y_F = q[1 * _ld];
    const double phi = q[2 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (7) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = l/b;
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = (1.0/2.0)*_tmp2;
    const double _tmp6 = _tmp0*_tmp3;
    /* Outputs */
    double blk_out[4] = {0.0};
    blk_out[0] = x_F;
    blk_out[1] = y_F;
    blk_out[2] = r*(_tmp1*theta_l_dot + _tmp1*theta_r_dot + _tmp4*theta_l_dot - _tmp4*theta_r_dot);
    blk_out[3] = r*(_tmp5*theta_l_dot + _tmp5*theta_r_dot - _tmp6*theta_l_dot + _tmp6*theta_r_dot);
    /* Total ops: 23 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_output(q, eta, p, out);
}

void ddmm_platform_output_packed(const double *restrict in, double *restrict out)
{
    one_platform_output(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_output_meta_ = {
    "platform_output", "platform map [x_F', y_F'] from the wheel rates: outputs and derivatives below r", 3, platform_output_args_,
    1, {4, 1}, 4, 23,
};

const nhgen_kernel_meta *ddmm_platform_output_meta(void)
{
    return &platform_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_decoupling: decoupling matrix Phi (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_decoupling(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)eta;
    const double phi = q[2 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (7) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = l/b;
    const double _tmp4 = _tmp2*_tmp3;
    const double _tmp5 = (1.0/2.0)*_tmp2;
    const double _tmp6 = _tmp0*_tmp3;
    /* Outputs */
    double blk_out[4] = {0.0};
    blk_out[0] = r*(_tmp1 + _tmp4);
    blk_out[1] = r*(_tmp1 - _tmp4);
    blk_out[2] = r*(_tmp5 - _tmp6);
    blk_out[3] = r*(_tmp5 + _tmp6);
    /* Total ops: 15 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_decoupling(q, eta, p, out);
}

void ddmm_platform_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_decoupling(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_decoupling_meta_ = {
    "platform_decoupling", "decoupling matrix Phi (platform)", 3, platform_decoupling_args_,
    2, {2, 2}, 4, 15,
};

const nhgen_kernel_meta *ddmm_platform_decoupling_meta(void)
{
    return &platform_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_drift: drift of y^(r) = drift + Phi u (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_drift(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (11) */
    const double _tmp0 = (1.0/b);
    const double _tmp1 = _tmp0*theta_l_dot;
    const double _tmp2 = (r*r);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/2.0)*_tmp3;
    const double _tmp5 = nhgen_cos(phi);
    const double _tmp6 = _tmp0*theta_r_dot;
    const double _tmp7 = _tmp0*_tmp5*l*theta_l_dot - _tmp4*theta_l_dot - _tmp4*theta_r_dot - _tmp5*_tmp6*l;
    const double _tmp8 = (1.0/2.0)*_tmp5;
    const double _tmp9 = _tmp3*l;
    const double _tmp10 = _tmp1*_tmp9 - _tmp6*_tmp9 + _tmp8*theta_l_dot + _tmp8*theta_r_dot;
    /* Outputs */
    double blk_out[2] = {0.0};
    blk_out[0] = _tmp0*_tmp2*_tmp7*theta_r_dot - _tmp1*_tmp2*_tmp7;
    blk_out[1] = _tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2;
    /* Total ops: 38 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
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

void ddmm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_drift(q, eta, p, out);
}

void ddmm_platform_drift_packed(const double *restrict in, double *restrict out)
{
    one_platform_drift(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_drift_meta_ = {
    "platform_drift", "drift of y^(r) = drift + Phi u (platform)", 3, platform_drift_args_,
    1, {2, 1}, 2, 38,
};

const nhgen_kernel_meta *ddmm_platform_drift_meta(void)
{
    return &platform_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_decoupling: det Phi (platform)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_decoupling(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)q;
    (void)eta;
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[1] = {0.0};
    blk_out[0] = l*(r*r)/b;
    /* Total ops: 3 */
    _out[0 * _ld] = blk_out[0];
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

void ddmm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_decoupling(q, eta, p, out);
}

void ddmm_platform_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_decoupling(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_det_decoupling_meta_ = {
    "platform_det_decoupling", "det Phi (platform)", 3, platform_det_decoupling_args_,
    0, {1, 1}, 1, 3,
};

const nhgen_kernel_meta *ddmm_platform_det_decoupling_meta(void)
{
    return &platform_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_factors: factors of det Phi (platform), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_factors(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)q;
    (void)eta;
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[3] = {0.0};
    blk_out[0] = l;
    blk_out[1] = r;
    blk_out[2] = b;
    /* Total ops: 0 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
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

void ddmm_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_factors(q, eta, p, out);
}

void ddmm_platform_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_factors(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 3; ++j)
                out[(i0 + l) * 3 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_factors_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_det_factors_meta_ = {
    "platform_det_factors", "factors of det Phi (platform), ordered as the manifest's singular_set", 3, platform_det_factors_args_,
    1, {3, 1}, 3, 0,
};

const nhgen_kernel_meta *ddmm_platform_det_factors_meta(void)
{
    return &platform_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * platform_det_factors_D_q: Jacobian of the det Phi factors (platform) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_platform_det_factors_D_q(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)q;
    (void)eta;
    (void)p;
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[15] = {0.0};
    /* Total ops: 0 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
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

void ddmm_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_platform_det_factors_D_q(q, eta, p, out);
}

void ddmm_platform_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_platform_det_factors_D_q(in + 0, in + 5, in + 9, out);
}

void ddmm_platform_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_platform_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 15; ++j)
                out[(i0 + l) * 15 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta platform_det_factors_D_q_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta platform_det_factors_D_q_meta_ = {
    "platform_det_factors_D_q", "Jacobian of the det Phi factors (platform) with respect to q", 3, platform_det_factors_D_q_args_,
    2, {3, 5}, 15, 0,
};

const nhgen_kernel_meta *ddmm_platform_det_factors_D_q_meta(void)
{
    return &platform_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_output: mount point F and end effector E, x = [x_F, y_F, x_E, y_E]: outputs and derivatives below r
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_output(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = q[0 * _ld];
    const double y_F = q[1 * _ld];
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (24) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = l1*nhgen_cos(_tmp0);
    const double _tmp2 = _tmp0 + th2;
    const double _tmp3 = l2*nhgen_cos(_tmp2);
    const double _tmp4 = nhgen_sin(_tmp0);
    const double _tmp5 = _tmp4*l1;
    const double _tmp6 = nhgen_sin(_tmp2);
    const double _tmp7 = _tmp6*l2;
    const double _tmp8 = nhgen_cos(phi);
    const double _tmp9 = (1.0/2.0)*_tmp8;
    const double _tmp10 = nhgen_sin(phi);
    const double _tmp11 = (1.0/b);
    const double _tmp12 = _tmp11*l;
    const double _tmp13 = _tmp10*_tmp12;
    const double _tmp14 = _tmp13*theta_r_dot;
    const double _tmp15 = (1.0/2.0)*_tmp10;
    const double _tmp16 = _tmp15*theta_l_dot;
    const double _tmp17 = _tmp15*theta_r_dot;
    const double _tmp18 = _tmp12*_tmp8;
    const double _tmp19 = _tmp18*theta_r_dot;
    const double _tmp20 = _tmp18*theta_l_dot;
    const double _tmp21 = _tmp11*r;
    const double _tmp22 = _tmp21*theta_r_dot;
    const double _tmp23 = _tmp21*theta_l_dot;
    /* Outputs */
    double blk_out[8] = {0.0};
    blk_out[0] = x_F;
    blk_out[1] = y_F;
    blk_out[2] = _tmp1 + _tmp3 + x_F;
    blk_out[3] = _tmp5 + _tmp7 + y_F;
    blk_out[4] = r*(_tmp13*theta_l_dot - _tmp14 + _tmp9*theta_l_dot + _tmp9*theta_r_dot);
    blk_out[5] = r*(_tmp16 + _tmp17 + _tmp19 - _tmp20);
    blk_out[6] = _tmp10*_tmp11*l*r*theta_l_dot + _tmp11*_tmp4*l1*r*theta_l_dot + _tmp11*_tmp6*l2*r*theta_l_dot - _tmp14*r - _tmp22*_tmp5 - _tmp22*_tmp7 - _tmp5*th1_dot - _tmp7*th1_dot - _tmp7*th2_dot + (1.0/2.0)*_tmp8*r*theta_l_dot + (1.0/2.0)*_tmp8*r*theta_r_dot;
    blk_out[7] = _tmp1*_tmp22 - _tmp1*_tmp23 + _tmp1*th1_dot + _tmp16*r + _tmp17*r + _tmp19*r - _tmp20*r + _tmp22*_tmp3 - _tmp23*_tmp3 + _tmp3*th1_dot + _tmp3*th2_dot;
    /* Total ops: 96 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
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

void ddmm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_output(q, eta, p, out);
}

void ddmm_task_output_packed(const double *restrict in, double *restrict out)
{
    one_task_output(in + 0, in + 5, in + 9, out);
}

void ddmm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_output_meta_ = {
    "task_output", "mount point F and end effector E, x = [x_F, y_F, x_E, y_E]: outputs and derivatives below r", 3, task_output_args_,
    1, {8, 1}, 8, 96,
};

const nhgen_kernel_meta *ddmm_task_output_meta(void)
{
    return &task_output_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_decoupling: decoupling matrix Phi (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_decoupling(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)eta;
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (18) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = (1.0/b);
    const double _tmp4 = _tmp3*l;
    const double _tmp5 = _tmp2*_tmp4;
    const double _tmp6 = _tmp1 + _tmp5;
    const double _tmp7 = (1.0/2.0)*_tmp2;
    const double _tmp8 = _tmp0*_tmp4;
    const double _tmp9 = _tmp7 + _tmp8;
    const double _tmp10 = phi + th1;
    const double _tmp11 = l1*nhgen_sin(_tmp10);
    const double _tmp12 = _tmp10 + th2;
    const double _tmp13 = l2*nhgen_sin(_tmp12);
    const double _tmp14 = _tmp11*_tmp3 + _tmp13*_tmp3;
    const double _tmp15 = l1*nhgen_cos(_tmp10);
    const double _tmp16 = l2*nhgen_cos(_tmp12);
    const double _tmp17 = _tmp15*_tmp3 + _tmp16*_tmp3;
    /* Outputs */
    double blk_out[16] = {0.0};
    blk_out[0] = _tmp6*r;
    blk_out[1] = r*(_tmp1 - _tmp5);
    blk_out[4] = r*(_tmp7 - _tmp8);
    blk_out[5] = _tmp9*r;
    blk_out[8] = r*(_tmp14 + _tmp6);
    blk_out[9] = r*((1.0/2.0)*_tmp0 - _tmp14 - _tmp5);
    blk_out[10] = -_tmp11 - _tmp13;
    blk_out[11] = -_tmp13;
    blk_out[12] = r*(-_tmp17 + (1.0/2.0)*_tmp2 - _tmp8);
    blk_out[13] = r*(_tmp17 + _tmp9);
    blk_out[14] = _tmp15 + _tmp16;
    blk_out[15] = _tmp16;
    /* Total ops: 48 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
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

void ddmm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_decoupling(q, eta, p, out);
}

void ddmm_task_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_decoupling(in + 0, in + 5, in + 9, out);
}

void ddmm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_decoupling_meta_ = {
    "task_decoupling", "decoupling matrix Phi (task)", 3, task_decoupling_args_,
    2, {4, 4}, 16, 48,
};

const nhgen_kernel_meta *ddmm_task_decoupling_meta(void)
{
    return &task_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_drift: drift of y^(r) = drift + Phi u (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_drift(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (31) */
    const double _tmp0 = (1.0/b);
    const double _tmp1 = _tmp0*theta_l_dot;
    const double _tmp2 = (r*r);
    const double _tmp3 = nhgen_sin(phi);
    const double _tmp4 = (1.0/2.0)*_tmp3;
    const double _tmp5 = _tmp4*theta_l_dot;
    const double _tmp6 = _tmp4*theta_r_dot;
    const double _tmp7 = nhgen_cos(phi);
    const double _tmp8 = _tmp0*theta_r_dot;
    const double _tmp9 = _tmp7*_tmp8*l;
    const double _tmp10 = _tmp0*_tmp7*l*theta_l_dot - _tmp5 - _tmp6 - _tmp9;
    const double _tmp11 = (1.0/2.0)*_tmp7;
    const double _tmp12 = _tmp3*l;
    const double _tmp13 = _tmp12*_tmp8;
    const double _tmp14 = _tmp1*_tmp12 + _tmp11*theta_l_dot + _tmp11*theta_r_dot - _tmp13;
    const double _tmp15 = phi + th1;
    const double _tmp16 = _tmp15 + th2;
    const double _tmp17 = nhgen_cos(_tmp16);
    const double _tmp18 = _tmp17*l2;
    const double _tmp19 = _tmp8*r;
    const double _tmp20 = -_tmp0*_tmp17*l2*r*theta_l_dot + _tmp18*_tmp19 + _tmp18*th1_dot + _tmp18*th2_dot;
    const double _tmp21 = nhgen_cos(_tmp15);
    const double _tmp22 = l1*th1_dot;
    const double _tmp23 = -_tmp0*_tmp21*l1*r*theta_l_dot + _tmp19*_tmp21*l1 + _tmp20 + _tmp21*_tmp22;
    const double _tmp24 = r*(_tmp0*_tmp7*l*r*theta_l_dot - _tmp23 - _tmp5*r - _tmp6*r - _tmp9*r);
    const double _tmp25 = nhgen_sin(_tmp16);
    const double _tmp26 = _tmp25*l2;
    const double _tmp27 = -_tmp0*_tmp25*l2*r*theta_l_dot + _tmp19*_tmp26 + _tmp26*th1_dot + _tmp26*th2_dot;
    const double _tmp28 = nhgen_sin(_tmp15);
    const double _tmp29 = -_tmp0*_tmp28*l1*r*theta_l_dot + _tmp19*_tmp28*l1 + _tmp22*_tmp28 + _tmp27;
    const double _tmp30 = r*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp13*r - _tmp29 + (1.0/2.0)*_tmp7*r*theta_l_dot + (1.0/2.0)*_tmp7*r*theta_r_dot);
    /* Outputs */
    double blk_out[4] = {0.0};
    blk_out[0] = _tmp0*_tmp10*_tmp2*theta_r_dot - _tmp1*_tmp10*_tmp2;
    blk_out[1] = _tmp0*_tmp14*_tmp2*theta_r_dot - _tmp1*_tmp14*_tmp2;
    blk_out[2] = -_tmp1*_tmp24 - _tmp20*th2_dot - _tmp23*th1_dot + _tmp24*_tmp8;
    blk_out[3] = -_tmp1*_tmp30 - _tmp27*th2_dot - _tmp29*th1_dot + _tmp30*_tmp8;
    /* Total ops: 130 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_drift(q, eta, p, out);
}

void ddmm_task_drift_packed(const double *restrict in, double *restrict out)
{
    one_task_drift(in + 0, in + 5, in + 9, out);
}

void ddmm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_drift_meta_ = {
    "task_drift", "drift of y^(r) = drift + Phi u (task)", 3, task_drift_args_,
    1, {4, 1}, 4, 130,
};

const nhgen_kernel_meta *ddmm_task_drift_meta(void)
{
    return &task_drift_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_decoupling: det Phi (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_decoupling(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)eta;
    const double th2 = q[4 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[1] = {0.0};
    blk_out[0] = l*l1*l2*(r*r)*nhgen_sin(th2)/b;
    /* Total ops: 7 */
    _out[0 * _ld] = blk_out[0];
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

void ddmm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_decoupling(q, eta, p, out);
}

void ddmm_task_det_decoupling_packed(const double *restrict in, double *restrict out)
{
    one_task_det_decoupling(in + 0, in + 5, in + 9, out);
}

void ddmm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_decoupling_meta_ = {
    "task_det_decoupling", "det Phi (task)", 3, task_det_decoupling_args_,
    0, {1, 1}, 1, 7,
};

const nhgen_kernel_meta *ddmm_task_det_decoupling_meta(void)
{
    return &task_det_decoupling_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_factors: factors of det Phi (task), ordered as the manifest's singular_set
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_factors(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)eta;
    const double th2 = q[4 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[6] = {0.0};
    blk_out[0] = l;
    blk_out[1] = l1;
    blk_out[2] = l2;
    blk_out[3] = nhgen_sin(th2);
    blk_out[4] = r;
    blk_out[5] = b;
    /* Total ops: 1 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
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

void ddmm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors(q, eta, p, out);
}

void ddmm_task_det_factors_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors(in + 0, in + 5, in + 9, out);
}

void ddmm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[6 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 6; ++j)
                out[(i0 + l) * 6 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_meta_ = {
    "task_det_factors", "factors of det Phi (task), ordered as the manifest's singular_set", 3, task_det_factors_args_,
    1, {6, 1}, 6, 1,
};

const nhgen_kernel_meta *ddmm_task_det_factors_meta(void)
{
    return &task_det_factors_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_det_factors_D_q: Jacobian of the det Phi factors (task) with respect to q
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_det_factors_D_q(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    (void)eta;
    (void)p;
    const double th2 = q[4 * _ld];
    /* Intermediate terms (0) */
    /* Outputs */
    double blk_out[30] = {0.0};
    blk_out[19] = nhgen_cos(th2);
    /* Total ops: 1 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
    _out[16 * _ld] = blk_out[16];
    _out[17 * _ld] = blk_out[17];
    _out[18 * _ld] = blk_out[18];
    _out[19 * _ld] = blk_out[19];
    _out[20 * _ld] = blk_out[20];
    _out[21 * _ld] = blk_out[21];
    _out[22 * _ld] = blk_out[22];
    _out[23 * _ld] = blk_out[23];
    _out[24 * _ld] = blk_out[24];
    _out[25 * _ld] = blk_out[25];
    _out[26 * _ld] = blk_out[26];
    _out[27 * _ld] = blk_out[27];
    _out[28 * _ld] = blk_out[28];
    _out[29 * _ld] = blk_out[29];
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

void ddmm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_det_factors_D_q(q, eta, p, out);
}

void ddmm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out)
{
    one_task_det_factors_D_q(in + 0, in + 5, in + 9, out);
}

void ddmm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[30 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_det_factors_D_q(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 30; ++j)
                out[(i0 + l) * 30 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_det_factors_D_q_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_det_factors_D_q_meta_ = {
    "task_det_factors_D_q", "Jacobian of the det Phi factors (task) with respect to q", 3, task_det_factors_D_q_args_,
    2, {6, 5}, 30, 1,
};

const nhgen_kernel_meta *ddmm_task_det_factors_D_q_meta(void)
{
    return &task_det_factors_D_q_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_tracking_terms: [outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_tracking_terms(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double x_F = q[0 * _ld];
    const double y_F = q[1 * _ld];
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    /* Intermediate terms (47) */
    const double _tmp0 = phi + th1;
    const double _tmp1 = l1*nhgen_cos(_tmp0);
    const double _tmp2 = _tmp0 + th2;
    const double _tmp3 = l2*nhgen_cos(_tmp2);
    const double _tmp4 = _tmp1 + _tmp3;
    const double _tmp5 = nhgen_sin(_tmp0);
    const double _tmp6 = _tmp5*l1;
    const double _tmp7 = nhgen_sin(_tmp2);
    const double _tmp8 = _tmp7*l2;
    const double _tmp9 = _tmp6 + _tmp8;
    const double _tmp10 = nhgen_cos(phi);
    const double _tmp11 = (1.0/2.0)*_tmp10;
    const double _tmp12 = nhgen_sin(phi);
    const double _tmp13 = (1.0/b);
    const double _tmp14 = _tmp13*l;
    const double _tmp15 = _tmp12*_tmp14;
    const double _tmp16 = _tmp15*theta_r_dot;
    const double _tmp17 = _tmp11*theta_l_dot + _tmp11*theta_r_dot + _tmp15*theta_l_dot - _tmp16;
    const double _tmp18 = (1.0/2.0)*_tmp12;
    const double _tmp19 = _tmp18*theta_l_dot;
    const double _tmp20 = _tmp18*theta_r_dot;
    const double _tmp21 = _tmp10*_tmp14;
    const double _tmp22 = _tmp21*theta_r_dot;
    const double _tmp23 = _tmp21*theta_l_dot;
    const double _tmp24 = _tmp19 + _tmp20 + _tmp22 - _tmp23;
    const double _tmp25 = _tmp13*_tmp6;
    const double _tmp26 = r*theta_r_dot;
    const double _tmp27 = _tmp13*_tmp8;
    const double _tmp28 = -_tmp13*_tmp7*l2*r*theta_l_dot + _tmp26*_tmp27 + _tmp8*th1_dot + _tmp8*th2_dot;
    const double _tmp29 = -_tmp13*_tmp5*l1*r*theta_l_dot + _tmp25*_tmp26 + _tmp28 + _tmp6*th1_dot;
    const double _tmp30 = (1.0/2.0)*_tmp10*r*theta_l_dot + (1.0/2.0)*_tmp10*r*theta_r_dot + _tmp12*_tmp13*l*r*theta_l_dot - _tmp16*r - _tmp29;
    const double _tmp31 = _tmp1*_tmp13;
    const double _tmp32 = r*theta_l_dot;
    const double _tmp33 = _tmp13*_tmp3;
    const double _tmp34 = _tmp26*_tmp33 + _tmp3*th1_dot + _tmp3*th2_dot - _tmp32*_tmp33;
    const double _tmp35 = _tmp1*th1_dot + _tmp26*_tmp31 - _tmp31*_tmp32 + _tmp34;
    const double _tmp36 = _tmp19*r + _tmp20*r + _tmp22*r - _tmp23*r + _tmp35;
    const double _tmp37 = _tmp11 + _tmp15;
    const double _tmp38 = _tmp18 + _tmp21;
    const double _tmp39 = _tmp25 + _tmp27;
    const double _tmp40 = _tmp31 + _tmp33;
    const double _tmp41 = -_tmp24;
    const double _tmp42 = (r*r);
    const double _tmp43 = _tmp13*_tmp42;
    const double _tmp44 = _tmp13*r;
    const double _tmp45 = -_tmp36*_tmp44;
    const double _tmp46 = _tmp30*_tmp44;
    /* Outputs */
    double blk_out[64] = {0.0};
    blk_out[0] = x_F;
    blk_out[1] = y_F;
    blk_out[2] = _tmp4 + x_F;
    blk_out[3] = _tmp9 + y_F;
    blk_out[4] = _tmp17*r;
    blk_out[5] = _tmp24*r;
    blk_out[6] = _tmp30;
    blk_out[7] = _tmp36;
    blk_out[8] = _tmp37*r;
    blk_out[9] = r*(_tmp11 - _tmp15);
    blk_out[12] = r*(_tmp18 - _tmp21);
    blk_out[13] = _tmp38*r;
    blk_out[16] = r*(_tmp37 + _tmp39);
    blk_out[17] = r*((1.0/2.0)*_tmp10 - _tmp15 - _tmp39);
    blk_out[18] = -_tmp9;
    blk_out[19] = -_tmp8;
    blk_out[20] = r*((1.0/2.0)*_tmp12 - _tmp21 - _tmp40);
    blk_out[21] = r*(_tmp38 + _tmp40);
    blk_out[22] = _tmp4;
    blk_out[23] = _tmp3;
    blk_out[24] = _tmp13*_tmp41*_tmp42*theta_r_dot - _tmp41*_tmp43*theta_l_dot;
    blk_out[25] = _tmp13*_tmp17*_tmp42*theta_r_dot - _tmp17*_tmp43*theta_l_dot;
    blk_out[26] = -_tmp34*th2_dot - _tmp35*th1_dot - _tmp45*theta_l_dot + _tmp45*theta_r_dot;
    blk_out[27] = -_tmp28*th2_dot - _tmp29*th1_dot - _tmp46*theta_l_dot + _tmp46*theta_r_dot;
    blk_out[28] = l;
    blk_out[29] = l1;
    blk_out[30] = l2;
    blk_out[31] = nhgen_sin(th2);
    blk_out[32] = r;
    blk_out[33] = b;
    blk_out[53] = nhgen_cos(th2);
    /* Total ops: 158 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
    _out[4 * _ld] = blk_out[4];
    _out[5 * _ld] = blk_out[5];
    _out[6 * _ld] = blk_out[6];
    _out[7 * _ld] = blk_out[7];
    _out[8 * _ld] = blk_out[8];
    _out[9 * _ld] = blk_out[9];
    _out[10 * _ld] = blk_out[10];
    _out[11 * _ld] = blk_out[11];
    _out[12 * _ld] = blk_out[12];
    _out[13 * _ld] = blk_out[13];
    _out[14 * _ld] = blk_out[14];
    _out[15 * _ld] = blk_out[15];
    _out[16 * _ld] = blk_out[16];
    _out[17 * _ld] = blk_out[17];
    _out[18 * _ld] = blk_out[18];
    _out[19 * _ld] = blk_out[19];
    _out[20 * _ld] = blk_out[20];
    _out[21 * _ld] = blk_out[21];
    _out[22 * _ld] = blk_out[22];
    _out[23 * _ld] = blk_out[23];
    _out[24 * _ld] = blk_out[24];
    _out[25 * _ld] = blk_out[25];
    _out[26 * _ld] = blk_out[26];
    _out[27 * _ld] = blk_out[27];
    _out[28 * _ld] = blk_out[28];
    _out[29 * _ld] = blk_out[29];
    _out[30 * _ld] = blk_out[30];
    _out[31 * _ld] = blk_out[31];
    _out[32 * _ld] = blk_out[32];
    _out[33 * _ld] = blk_out[33];
    _out[34 * _ld] = blk_out[34];
    _out[35 * _ld] = blk_out[35];
    _out[36 * _ld] = blk_out[36];
    _out[37 * _ld] = blk_out[37];
    _out[38 * _ld] = blk_out[38];
    _out[39 * _ld] = blk_out[39];
    _out[40 * _ld] = blk_out[40];
    _out[41 * _ld] = blk_out[41];
    _out[42 * _ld] = blk_out[42];
    _out[43 * _ld] = blk_out[43];
    _out[44 * _ld] = blk_out[44];
    _out[45 * _ld] = blk_out[45];
    _out[46 * _ld] = blk_out[46];
    _out[47 * _ld] = blk_out[47];
    _out[48 * _ld] = blk_out[48];
    _out[49 * _ld] = blk_out[49];
    _out[50 * _ld] = blk_out[50];
    _out[51 * _ld] = blk_out[51];
    _out[52 * _ld] = blk_out[52];
    _out[53 * _ld] = blk_out[53];
    _out[54 * _ld] = blk_out[54];
    _out[55 * _ld] = blk_out[55];
    _out[56 * _ld] = blk_out[56];
    _out[57 * _ld] = blk_out[57];
    _out[58 * _ld] = blk_out[58];
    _out[59 * _ld] = blk_out[59];
    _out[60 * _ld] = blk_out[60];
    _out[61 * _ld] = blk_out[61];
    _out[62 * _ld] = blk_out[62];
    _out[63 * _ld] = blk_out[63];
}

/* one state: the body compiled once, shared by the single, packed and stepper calls */
static void one_task_tracking_terms(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    eval_task_tracking_terms(q, eta, p, out, 1);
}

/* one block of NHGEN_LANES states stored entry-major: the loop the compiler vectorizes */
NHGEN_CLONES
static void block_task_tracking_terms(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    for (ptrdiff_t l = 0; l < NHGEN_LANES; ++l)
        eval_task_tracking_terms(q + l, eta + l, p + l, out + l, NHGEN_LANES);
}

void ddmm_task_tracking_terms(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_tracking_terms(q, eta, p, out);
}

void ddmm_task_tracking_terms_packed(const double *restrict in, double *restrict out)
{
    one_task_tracking_terms(in + 0, in + 5, in + 9, out);
}

void ddmm_task_tracking_terms_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[64 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 4; ++j)
                b_eta[j * NHGEN_LANES + (ptrdiff_t)l] = eta[i * eta_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_tracking_terms(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 64; ++j)
                out[(i0 + l) * 64 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_tracking_terms_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_tracking_terms_meta_ = {
    "task_tracking_terms", "[outputs, Phi (row-major), drift, det Phi factors, their q-Jacobian (row-major)] (task)", 3, task_tracking_terms_args_,
    1, {64, 1}, 64, 158,
};

const nhgen_kernel_meta *ddmm_task_tracking_terms_meta(void)
{
    return &task_tracking_terms_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_linearizing_torque: tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_linearizing_torque(const double *q, const double *eta, const double *v, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (147) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = (1.0/b);
    const double _tmp4 = _tmp3*l;
    const double _tmp5 = _tmp2*_tmp4;
    const double _tmp6 = _tmp1 + _tmp5;
    const double _tmp7 = (1.0/2.0)*_tmp2;
    const double _tmp8 = _tmp0*_tmp4;
    const double _tmp9 = _tmp7 + _tmp8;
    const double _tmp10 = phi + th1;
    const double _tmp11 = nhgen_sin(_tmp10);
    const double _tmp12 = _tmp11*l1;
    const double _tmp13 = _tmp12*_tmp3;
    const double _tmp14 = _tmp10 + th2;
    const double _tmp15 = nhgen_sin(_tmp14);
    const double _tmp16 = _tmp15*l2;
    const double _tmp17 = _tmp16*_tmp3;
    const double _tmp18 = _tmp13 + _tmp17;
    const double _tmp19 = nhgen_cos(_tmp10);
    const double _tmp20 = _tmp19*l1;
    const double _tmp21 = _tmp20*_tmp3;
    const double _tmp22 = nhgen_cos(_tmp14);
    const double _tmp23 = _tmp22*l2;
    const double _tmp24 = _tmp23*_tmp3;
    const double _tmp25 = _tmp21 + _tmp24;
    const double _tmp26 = _tmp7*theta_l_dot;
    const double _tmp27 = _tmp7*theta_r_dot;
    const double _tmp28 = _tmp8*theta_r_dot;
    const double _tmp29 = _tmp0*_tmp3*l*theta_l_dot - _tmp26 - _tmp27 - _tmp28;
    const double _tmp30 = (r*r);
    const double _tmp31 = _tmp3*_tmp30;
    const double _tmp32 = _tmp5*theta_r_dot;
    const double _tmp33 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp32 + _tmp5*theta_l_dot;
    const double _tmp34 = r*theta_r_dot;
    const double _tmp35 = -_tmp22*_tmp3*l2*r*theta_l_dot + _tmp23*th1_dot + _tmp23*th2_dot + _tmp24*_tmp34;
    const double _tmp36 = -_tmp19*_tmp3*l1*r*theta_l_dot + _tmp20*th1_dot + _tmp21*_tmp34 + _tmp35;
    const double _tmp37 = _tmp3*r;
    const double _tmp38 = _tmp37*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp26*r - _tmp27*r - _tmp28*r - _tmp36);
    const double _tmp39 = -_tmp15*_tmp3*l2*r*theta_l_dot + _tmp16*th1_dot + _tmp16*th2_dot + _tmp17*_tmp34;
    const double _tmp40 = -_tmp11*_tmp3*l1*r*theta_l_dot + _tmp12*th1_dot + _tmp13*_tmp34 + _tmp39;
    const double _tmp41 = _tmp37*((1.0/2.0)*_tmp0*r*theta_l_dot + (1.0/2.0)*_tmp0*r*theta_r_dot + _tmp2*_tmp3*l*r*theta_l_dot - _tmp32*r - _tmp40);
    const double _tmp42 = nhgen_sin(th1);
    const double _tmp43 = _tmp3*_tmp42;
    const double _tmp44 = l1*m2;
    const double _tmp45 = _tmp43*_tmp44;
    const double _tmp46 = lc1*m1;
    const double _tmp47 = _tmp43*_tmp46;
    const double _tmp48 = th1 + th2;
    const double _tmp49 = nhgen_sin(_tmp48);
    const double _tmp50 = lc2*m2;
    const double _tmp51 = _tmp49*_tmp50;
    const double _tmp52 = _tmp3*_tmp51;
    const double _tmp53 = (1.0/(b*b));
    const double _tmp54 = _tmp53*m0;
    const double _tmp55 = _tmp53*(l*l);
    const double _tmp56 = (lc1*lc1)*m1;
    const double _tmp57 = (l1*l1)*m2;
    const double _tmp58 = (lc2*lc2)*m2;
    const double _tmp59 = nhgen_cos(th1);
    const double _tmp60 = _tmp44*_tmp59;
    const double _tmp61 = 2*_tmp53;
    const double _tmp62 = _tmp61*l;
    const double _tmp63 = _tmp46*_tmp59;
    const double _tmp64 = nhgen_cos(_tmp48);
    const double _tmp65 = _tmp50*_tmp64;
    const double _tmp66 = _tmp50*l1*nhgen_cos(th2);
    const double _tmp67 = 2*_tmp66;
    const double _tmp68 = J0*_tmp53 + J1*_tmp53 + J2*_tmp53 + _tmp53*_tmp56 + _tmp53*_tmp57 + _tmp53*_tmp58 + _tmp53*_tmp67 + _tmp54*(d0*d0) + _tmp55*m1 + _tmp55*m2 + _tmp60*_tmp62 + _tmp62*_tmp63 + _tmp62*_tmp65;
    const double _tmp69 = _tmp68 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp70 = _tmp30*(-_tmp68 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp71 = (1.0/2.0)*_tmp51;
    const double _tmp72 = (1.0/2.0)*_tmp42;
    const double _tmp73 = _tmp44*_tmp72;
    const double _tmp74 = _tmp46*_tmp72;
    const double _tmp75 = _tmp4*_tmp59;
    const double _tmp76 = _tmp3*_tmp66;
    const double _tmp77 = J2*_tmp3 + _tmp3*_tmp58 + _tmp4*_tmp65;
    const double _tmp78 = J1*_tmp3 + _tmp3*_tmp56 + _tmp3*_tmp57 + _tmp44*_tmp75 + _tmp46*_tmp75 + 2*_tmp76 + _tmp77;
    const double _tmp79 = -r*(_tmp71 + _tmp73 + _tmp74 + _tmp78);
    const double _tmp80 = _tmp76 + _tmp77;
    const double _tmp81 = -r*(_tmp71 + _tmp80);
    const double _tmp82 = -_tmp71;
    const double _tmp83 = r*(-_tmp73 - _tmp74 + _tmp78 + _tmp82);
    const double _tmp84 = r*(_tmp80 + _tmp82);
    const double _tmp85 = J2 + _tmp58;
    const double _tmp86 = _tmp66 + _tmp85;
    const double _tmp87 = (th2_dot*th2_dot);
    const double _tmp88 = (1.0/2.0)*_tmp65;
    const double _tmp89 = _tmp4*_tmp51;
    const double _tmp90 = nhgen_sin(th2);
    const double _tmp91 = _tmp90*l1;
    const double _tmp92 = _tmp50*_tmp91;
    const double _tmp93 = _tmp3*_tmp92;
    const double _tmp94 = _tmp89 + _tmp93;
    const double _tmp95 = _tmp65*th2_dot;
    const double _tmp96 = 2*th2_dot;
    const double _tmp97 = _tmp89*_tmp96 + _tmp93*_tmp96;
    const double _tmp98 = (th1_dot*th1_dot);
    const double _tmp99 = _tmp4*_tmp42;
    const double _tmp100 = _tmp44*_tmp99;
    const double _tmp101 = _tmp46*_tmp99;
    const double _tmp102 = (1.0/2.0)*_tmp59;
    const double _tmp103 = _tmp102*_tmp44;
    const double _tmp104 = _tmp102*_tmp46;
    const double _tmp105 = _tmp103 + _tmp104 + _tmp88;
    const double _tmp106 = (theta_r_dot*theta_r_dot);
    const double _tmp107 = _tmp30*_tmp54*d0;
    const double _tmp108 = _tmp30*_tmp53;
    const double _tmp109 = _tmp108*l;
    const double _tmp110 = _tmp109*m1;
    const double _tmp111 = _tmp109*m2;
    const double _tmp112 = _tmp108*_tmp59;
    const double _tmp113 = _tmp112*_tmp44;
    const double _tmp114 = _tmp112*_tmp46;
    const double _tmp115 = _tmp108*_tmp65;
    const double _tmp116 = -_tmp107 - _tmp110 - _tmp111 - _tmp113 - _tmp114 - _tmp115;
    const double _tmp117 = _tmp37*th1_dot;
    const double _tmp118 = _tmp117*_tmp60;
    const double _tmp119 = _tmp117*_tmp63;
    const double _tmp120 = _tmp117*_tmp65;
    const double _tmp121 = _tmp37*_tmp95;
    const double _tmp122 = _tmp62*r;
    const double _tmp123 = _tmp122*th1_dot;
    const double _tmp124 = _tmp123*_tmp42;
    const double _tmp125 = _tmp124*_tmp44;
    const double _tmp126 = _tmp124*_tmp46;
    const double _tmp127 = _tmp123*_tmp51;
    const double _tmp128 = _tmp122*_tmp51*th2_dot;
    const double _tmp129 = _tmp92*th2_dot;
    const double _tmp130 = _tmp129*_tmp61*r;
    const double _tmp131 = _tmp125 + _tmp126 + _tmp127 + _tmp128 + _tmp130;
    const double _tmp132 = _tmp118 + _tmp119 + _tmp120 + _tmp121;
    const double _tmp133 = _tmp107*theta_r_dot + _tmp110*theta_r_dot + _tmp111*theta_r_dot + _tmp113*theta_r_dot + _tmp114*theta_r_dot + _tmp115*theta_r_dot;
    const double _tmp134 = (theta_l_dot*theta_l_dot);
    const double _tmp135 = _tmp131 + _tmp132;
    const double _tmp136 = 2*theta_r_dot;
    const double _tmp137 = _tmp109*_tmp42;
    const double _tmp138 = _tmp137*_tmp44;
    const double _tmp139 = _tmp137*_tmp46;
    const double _tmp140 = _tmp109*_tmp51;
    const double _tmp141 = _tmp103*_tmp31 + _tmp104*_tmp31 + _tmp31*_tmp88;
    const double _tmp142 = _tmp117*_tmp91;
    const double _tmp143 = _tmp108*_tmp91;
    const double _tmp144 = _tmp109*_tmp49;
    const double _tmp145 = (1.0/2.0)*_tmp31*_tmp64;
    const double _tmp146 = _tmp143 + _tmp144;
    /* Outputs */
    double blk_Phi[16] = {0.0};
    blk_Phi[0] = _tmp6*r;
    blk_Phi[1] = r*(_tmp1 - _tmp5);
    blk_Phi[4] = r*(_tmp7 - _tmp8);
    blk_Phi[5] = _tmp9*r;
    blk_Phi[8] = r*(_tmp18 + _tmp6);
    blk_Phi[9] = r*((1.0/2.0)*_tmp0 - _tmp18 - _tmp5);
    blk_Phi[10] = -_tmp12 - _tmp16;
    blk_Phi[11] = -_tmp16;
    blk_Phi[12] = r*((1.0/2.0)*_tmp2 - _tmp25 - _tmp8);
    blk_Phi[13] = r*(_tmp25 + _tmp9);
    blk_Phi[14] = _tmp20 + _tmp23;
    blk_Phi[15] = _tmp23;
    double blk_drift[4] = {0.0};
    blk_drift[0] = _tmp29*_tmp3*_tmp30*theta_r_dot - _tmp29*_tmp31*theta_l_dot;
    blk_drift[1] = _tmp3*_tmp30*_tmp33*theta_r_dot - _tmp31*_tmp33*theta_l_dot;
    blk_drift[2] = -_tmp35*th2_dot - _tmp36*th1_dot - _tmp38*theta_l_dot + _tmp38*theta_r_dot;
    blk_drift[3] = -_tmp39*th2_dot - _tmp40*th1_dot - _tmp41*theta_l_dot + _tmp41*theta_r_dot;
    double blk_Mr[16] = {0.0};
    blk_Mr[0] = _tmp30*(_tmp45 + _tmp47 + _tmp52 + _tmp69);
    blk_Mr[1] = _tmp70;
    blk_Mr[2] = _tmp79;
    blk_Mr[3] = _tmp81;
    blk_Mr[4] = _tmp70;
    blk_Mr[5] = _tmp30*(-_tmp45 - _tmp47 - _tmp52 + _tmp69);
    blk_Mr[6] = _tmp83;
    blk_Mr[7] = _tmp84;
    blk_Mr[8] = _tmp79;
    blk_Mr[9] = _tmp83;
    blk_Mr[10] = J1 + _tmp56 + _tmp57 + _tmp67 + _tmp85;
    blk_Mr[11] = _tmp86;
    blk_Mr[12] = _tmp81;
    blk_Mr[13] = _tmp84;
    blk_Mr[14] = _tmp86;
    blk_Mr[15] = _tmp85;
    double blk_Vr[4] = {0.0};
    blk_Vr[0] = r*(_tmp106*_tmp116 + _tmp87*(-_tmp88 + _tmp94) + _tmp98*(_tmp100 + _tmp101 - _tmp105 + _tmp89) + th1_dot*(-_tmp95 + _tmp97) + theta_l_dot*(-_tmp125 - _tmp126 - _tmp127 - _tmp128 - _tmp130 + _tmp132 + _tmp133) + theta_r_dot*(-_tmp118 - _tmp119 - _tmp120 - _tmp121 + _tmp131));
    blk_Vr[1] = r*(_tmp116*_tmp134 - _tmp135*theta_r_dot + _tmp87*(-_tmp88 - _tmp94) + _tmp98*(-_tmp100 - _tmp101 - _tmp105 - _tmp89) + th1_dot*(-_tmp95 - _tmp97) + theta_l_dot*(_tmp133 + _tmp135));
    blk_Vr[2] = _tmp106*(_tmp138 + _tmp139 + _tmp140 + _tmp141) - _tmp129*_tmp136*_tmp37 + _tmp134*(-_tmp141 + _tmp30*_tmp42*_tmp53*l*l1*m2 + _tmp30*_tmp42*_tmp53*l*lc1*m1 + _tmp30*_tmp49*_tmp53*l*lc2*m2) - _tmp87*_tmp92 - _tmp92*_tmp96*th1_dot + theta_l_dot*(-_tmp136*_tmp138 - _tmp136*_tmp139 - _tmp136*_tmp140 + 2*_tmp3*_tmp90*l1*lc2*m2*r*th2_dot);
    blk_Vr[3] = _tmp50*(_tmp106*(_tmp145 + _tmp146) + _tmp134*(-_tmp145 + _tmp146) + _tmp136*_tmp142 + _tmp91*_tmp98 + theta_l_dot*(-_tmp136*_tmp143 - _tmp136*_tmp144 - 2*_tmp142));
    double blk_e[4];
    blk_e[0] = v[0 * _ld] - blk_drift[0];
    blk_e[1] = v[1 * _ld] - blk_drift[1];
    blk_e[2] = v[2 * _ld] - blk_drift[2];
    blk_e[3] = v[3 * _ld] - blk_drift[3];
    double blk_uu[4];
    /* uu = Phi^-1 e (adjugate over determinant) */
    {
        const double _a0_0 = blk_Phi[0];
        const double _a0_1 = blk_Phi[1];
        const double _a0_2 = blk_Phi[2];
        const double _a0_3 = blk_Phi[3];
        const double _a1_0 = blk_Phi[4];
        const double _a1_1 = blk_Phi[5];
        const double _a1_2 = blk_Phi[6];
        const double _a1_3 = blk_Phi[7];
        const double _a2_0 = blk_Phi[8];
        const double _a2_1 = blk_Phi[9];
        const double _a2_2 = blk_Phi[10];
        const double _a2_3 = blk_Phi[11];
        const double _a3_0 = blk_Phi[12];
        const double _a3_1 = blk_Phi[13];
        const double _a3_2 = blk_Phi[14];
        const double _a3_3 = blk_Phi[15];
        const double _b0_0 = blk_e[0];
        const double _b1_0 = blk_e[1];
        const double _b2_0 = blk_e[2];
        const double _b3_0 = blk_e[3];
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
        blk_uu[0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19));
        blk_uu[1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19));
        blk_uu[2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25));
        blk_uu[3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0;
    }
    double blk_Mu[4];
    blk_Mu[0] = blk_Mr[0]*blk_uu[0] + blk_Mr[1]*blk_uu[1] + blk_Mr[2]*blk_uu[2] + blk_Mr[3]*blk_uu[3];
    blk_Mu[1] = blk_Mr[4]*blk_uu[0] + blk_Mr[5]*blk_uu[1] + blk_Mr[6]*blk_uu[2] + blk_Mr[7]*blk_uu[3];
    blk_Mu[2] = blk_Mr[8]*blk_uu[0] + blk_Mr[9]*blk_uu[1] + blk_Mr[10]*blk_uu[2] + blk_Mr[11]*blk_uu[3];
    blk_Mu[3] = blk_Mr[12]*blk_uu[0] + blk_Mr[13]*blk_uu[1] + blk_Mr[14]*blk_uu[2] + blk_Mr[15]*blk_uu[3];
    double blk_out[4];
    blk_out[0] = blk_Mu[0] + blk_Vr[0];
    blk_out[1] = blk_Mu[1] + blk_Vr[1];
    blk_out[2] = blk_Mu[2] + blk_Vr[2];
    blk_out[3] = blk_Mu[3] + blk_Vr[3];
    /* Total ops: 489 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out)
{
    one_task_linearizing_torque(q, eta, v, p, out);
}

void ddmm_task_linearizing_torque_packed(const double *restrict in, double *restrict out)
{
    one_task_linearizing_torque(in + 0, in + 5, in + 9, in + 13, out);
}

void ddmm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_v[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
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
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"v", 4, "v1,v2,v3,v4", "commanded highest output derivatives y^(r)"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_linearizing_torque_meta_ = {
    "task_linearizing_torque", "tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task)", 4, task_linearizing_torque_args_,
    1, {4, 1}, 4, 489,
};

const nhgen_kernel_meta *ddmm_task_linearizing_torque_meta(void)
{
    return &task_linearizing_torque_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_operational_mass: Mbar = J^-T M' J^-1 (task, eq. 24)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_operational_mass(const double *q, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (59) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = (1.0/b);
    const double _tmp4 = _tmp3*l;
    const double _tmp5 = _tmp2*_tmp4;
    const double _tmp6 = _tmp1 + _tmp5;
    const double _tmp7 = (1.0/2.0)*_tmp2;
    const double _tmp8 = _tmp0*_tmp4;
    const double _tmp9 = phi + th1;
    const double _tmp10 = l1*nhgen_sin(_tmp9);
    const double _tmp11 = _tmp9 + th2;
    const double _tmp12 = l2*nhgen_sin(_tmp11);
    const double _tmp13 = _tmp10*_tmp3 + _tmp12*_tmp3;
    const double _tmp14 = l1*nhgen_cos(_tmp9);
    const double _tmp15 = l2*nhgen_cos(_tmp11);
    const double _tmp16 = _tmp14*_tmp3 + _tmp15*_tmp3;
    const double _tmp17 = _tmp7 + _tmp8;
    const double _tmp18 = (r*r);
    const double _tmp19 = nhgen_sin(th1);
    const double _tmp20 = _tmp19*_tmp3;
    const double _tmp21 = l1*m2;
    const double _tmp22 = _tmp20*_tmp21;
    const double _tmp23 = lc1*m1;
    const double _tmp24 = _tmp20*_tmp23;
    const double _tmp25 = th1 + th2;
    const double _tmp26 = lc2*m2;
    const double _tmp27 = _tmp26*nhgen_sin(_tmp25);
    const double _tmp28 = _tmp27*_tmp3;
    const double _tmp29 = (1.0/(b*b));
    const double _tmp30 = _tmp29*(l*l);
    const double _tmp31 = (lc1*lc1)*m1;
    const double _tmp32 = (l1*l1)*m2;
    const double _tmp33 = (lc2*lc2)*m2;
    const double _tmp34 = nhgen_cos(th1);
    const double _tmp35 = 2*_tmp29*l;
    const double _tmp36 = _tmp34*_tmp35;
    const double _tmp37 = _tmp26*nhgen_cos(_tmp25);
    const double _tmp38 = _tmp21*lc2*nhgen_cos(th2);
    const double _tmp39 = 2*_tmp38;
    const double _tmp40 = J0*_tmp29 + J1*_tmp29 + J2*_tmp29 + _tmp21*_tmp36 + _tmp23*_tmp36 + _tmp29*_tmp31 + _tmp29*_tmp32 + _tmp29*_tmp33 + _tmp29*_tmp39 + _tmp29*(d0*d0)*m0 + _tmp30*m1 + _tmp30*m2 + _tmp35*_tmp37;
    const double _tmp41 = _tmp40 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp42 = _tmp18*(-_tmp40 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp43 = (1.0/2.0)*_tmp27;
    const double _tmp44 = (1.0/2.0)*_tmp19;
    const double _tmp45 = _tmp21*_tmp44;
    const double _tmp46 = _tmp23*_tmp44;
    const double _tmp47 = _tmp34*_tmp4;
    const double _tmp48 = _tmp3*_tmp38;
    const double _tmp49 = J2*_tmp3 + _tmp3*_tmp33 + _tmp37*_tmp4;
    const double _tmp50 = J1*_tmp3 + _tmp21*_tmp47 + _tmp23*_tmp47 + _tmp3*_tmp31 + _tmp3*_tmp32 + 2*_tmp48 + _tmp49;
    const double _tmp51 = -r*(_tmp43 + _tmp45 + _tmp46 + _tmp50);
    const double _tmp52 = _tmp48 + _tmp49;
    const double _tmp53 = -r*(_tmp43 + _tmp52);
    const double _tmp54 = -_tmp43;
    const double _tmp55 = r*(-_tmp45 - _tmp46 + _tmp50 + _tmp54);
    const double _tmp56 = r*(_tmp52 + _tmp54);
    const double _tmp57 = J2 + _tmp33;
    const double _tmp58 = _tmp38 + _tmp57;
    /* Outputs */
    double blk_JT[16] = {0.0};
    blk_JT[0] = _tmp6*r;
    blk_JT[1] = r*(_tmp7 - _tmp8);
    blk_JT[2] = r*(_tmp13 + _tmp6);
    blk_JT[3] = r*(-_tmp16 + (1.0/2.0)*_tmp2 - _tmp8);
    blk_JT[4] = r*(_tmp1 - _tmp5);
    blk_JT[5] = _tmp17*r;
    blk_JT[6] = r*((1.0/2.0)*_tmp0 - _tmp13 - _tmp5);
    blk_JT[7] = r*(_tmp16 + _tmp17);
    blk_JT[10] = -_tmp10 - _tmp12;
    blk_JT[11] = _tmp14 + _tmp15;
    blk_JT[14] = -_tmp12;
    blk_JT[15] = _tmp15;
    double blk_Mr[16] = {0.0};
    blk_Mr[0] = _tmp18*(_tmp22 + _tmp24 + _tmp28 + _tmp41);
    blk_Mr[1] = _tmp42;
    blk_Mr[2] = _tmp51;
    blk_Mr[3] = _tmp53;
    blk_Mr[4] = _tmp42;
    blk_Mr[5] = _tmp18*(-_tmp22 - _tmp24 - _tmp28 + _tmp41);
    blk_Mr[6] = _tmp55;
    blk_Mr[7] = _tmp56;
    blk_Mr[8] = _tmp51;
    blk_Mr[9] = _tmp55;
    blk_Mr[10] = J1 + _tmp31 + _tmp32 + _tmp39 + _tmp57;
    blk_Mr[11] = _tmp58;
    blk_Mr[12] = _tmp53;
    blk_Mr[13] = _tmp56;
    blk_Mr[14] = _tmp58;
    blk_Mr[15] = _tmp57;
    double blk_Z[16];
    /* Z = JT^-1 Mr (adjugate over determinant) */
    {
        const double _a0_0 = blk_JT[0];
        const double _a0_1 = blk_JT[1];
        const double _a0_2 = blk_JT[2];
        const double _a0_3 = blk_JT[3];
        const double _a1_0 = blk_JT[4];
        const double _a1_1 = blk_JT[5];
        const double _a1_2 = blk_JT[6];
        const double _a1_3 = blk_JT[7];
        const double _a2_0 = blk_JT[8];
        const double _a2_1 = blk_JT[9];
        const double _a2_2 = blk_JT[10];
        const double _a2_3 = blk_JT[11];
        const double _a3_0 = blk_JT[12];
        const double _a3_1 = blk_JT[13];
        const double _a3_2 = blk_JT[14];
        const double _a3_3 = blk_JT[15];
        const double _b0_0 = blk_Mr[0];
        const double _b0_1 = blk_Mr[1];
        const double _b0_2 = blk_Mr[2];
        const double _b0_3 = blk_Mr[3];
        const double _b1_0 = blk_Mr[4];
        const double _b1_1 = blk_Mr[5];
        const double _b1_2 = blk_Mr[6];
        const double _b1_3 = blk_Mr[7];
        const double _b2_0 = blk_Mr[8];
        const double _b2_1 = blk_Mr[9];
        const double _b2_2 = blk_Mr[10];
        const double _b2_3 = blk_Mr[11];
        const double _b3_0 = blk_Mr[12];
        const double _b3_1 = blk_Mr[13];
        const double _b3_2 = blk_Mr[14];
        const double _b3_3 = blk_Mr[15];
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
        const double _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16;
        const double _s19 = _a0_2*_a3_3;
        const double _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16;
        const double _s21 = _a0_2*_a1_3;
        const double _s22 = _a0_3*_a2_2;
        const double _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21;
        const double _s24 = _a0_2*_a2_3;
        const double _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24;
        const double _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21;
        const double _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21;
        const double _s28 = _a0_0*_a3_3;
        const double _s29 = _a0_1*_a3_0;
        const double _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29;
        const double _s31 = _a0_0*_a3_1;
        const double _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31;
        const double _s33 = _a0_0*_a1_1;
        const double _s34 = _a0_1*_a2_0;
        const double _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33;
        const double _s36 = _a0_0*_a2_1;
        const double _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36;
        const double _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33;
        const double _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        blk_Z[0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23);
        blk_Z[1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23);
        blk_Z[2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23);
        blk_Z[3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23);
        blk_Z[4] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27);
        blk_Z[5] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27);
        blk_Z[6] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27);
        blk_Z[7] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27);
        blk_Z[8] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35);
        blk_Z[9] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35);
        blk_Z[10] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35);
        blk_Z[11] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35);
        blk_Z[12] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39);
        blk_Z[13] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39);
        blk_Z[14] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39);
        blk_Z[15] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3;
    }
    double blk_ZT[16];
    blk_ZT[0] = blk_Z[0];
    blk_ZT[1] = blk_Z[4];
    blk_ZT[2] = blk_Z[8];
    blk_ZT[3] = blk_Z[12];
    blk_ZT[4] = blk_Z[1];
    blk_ZT[5] = blk_Z[5];
    blk_ZT[6] = blk_Z[9];
    blk_ZT[7] = blk_Z[13];
    blk_ZT[8] = blk_Z[2];
    blk_ZT[9] = blk_Z[6];
    blk_ZT[10] = blk_Z[10];
    blk_ZT[11] = blk_Z[14];
    blk_ZT[12] = blk_Z[3];
    blk_ZT[13] = blk_Z[7];
    blk_ZT[14] = blk_Z[11];
    blk_ZT[15] = blk_Z[15];
    double blk_Mbar[16];
    /* Mbar = JT^-1 ZT (adjugate over determinant) */
    {
        const double _a0_0 = blk_JT[0];
        const double _a0_1 = blk_JT[1];
        const double _a0_2 = blk_JT[2];
        const double _a0_3 = blk_JT[3];
        const double _a1_0 = blk_JT[4];
        const double _a1_1 = blk_JT[5];
        const double _a1_2 = blk_JT[6];
        const double _a1_3 = blk_JT[7];
        const double _a2_0 = blk_JT[8];
        const double _a2_1 = blk_JT[9];
        const double _a2_2 = blk_JT[10];
        const double _a2_3 = blk_JT[11];
        const double _a3_0 = blk_JT[12];
        const double _a3_1 = blk_JT[13];
        const double _a3_2 = blk_JT[14];
        const double _a3_3 = blk_JT[15];
        const double _b0_0 = blk_ZT[0];
        const double _b0_1 = blk_ZT[1];
        const double _b0_2 = blk_ZT[2];
        const double _b0_3 = blk_ZT[3];
        const double _b1_0 = blk_ZT[4];
        const double _b1_1 = blk_ZT[5];
        const double _b1_2 = blk_ZT[6];
        const double _b1_3 = blk_ZT[7];
        const double _b2_0 = blk_ZT[8];
        const double _b2_1 = blk_ZT[9];
        const double _b2_2 = blk_ZT[10];
        const double _b2_3 = blk_ZT[11];
        const double _b3_0 = blk_ZT[12];
        const double _b3_1 = blk_ZT[13];
        const double _b3_2 = blk_ZT[14];
        const double _b3_3 = blk_ZT[15];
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
        const double _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16;
        const double _s19 = _a0_2*_a3_3;
        const double _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16;
        const double _s21 = _a0_2*_a1_3;
        const double _s22 = _a0_3*_a2_2;
        const double _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21;
        const double _s24 = _a0_2*_a2_3;
        const double _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24;
        const double _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21;
        const double _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21;
        const double _s28 = _a0_0*_a3_3;
        const double _s29 = _a0_1*_a3_0;
        const double _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29;
        const double _s31 = _a0_0*_a3_1;
        const double _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31;
        const double _s33 = _a0_0*_a1_1;
        const double _s34 = _a0_1*_a2_0;
        const double _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33;
        const double _s36 = _a0_0*_a2_1;
        const double _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36;
        const double _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33;
        const double _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        blk_Mbar[0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23);
        blk_Mbar[1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23);
        blk_Mbar[2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23);
        blk_Mbar[3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23);
        blk_Mbar[4] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27);
        blk_Mbar[5] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27);
        blk_Mbar[6] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27);
        blk_Mbar[7] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27);
        blk_Mbar[8] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35);
        blk_Mbar[9] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35);
        blk_Mbar[10] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35);
        blk_Mbar[11] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35);
        blk_Mbar[12] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39);
        blk_Mbar[13] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39);
        blk_Mbar[14] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39);
        blk_Mbar[15] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3;
    }
    /* Total ops: 173 */
    _out[0 * _ld] = blk_Mbar[0];
    _out[1 * _ld] = blk_Mbar[1];
    _out[2 * _ld] = blk_Mbar[2];
    _out[3 * _ld] = blk_Mbar[3];
    _out[4 * _ld] = blk_Mbar[4];
    _out[5 * _ld] = blk_Mbar[5];
    _out[6 * _ld] = blk_Mbar[6];
    _out[7 * _ld] = blk_Mbar[7];
    _out[8 * _ld] = blk_Mbar[8];
    _out[9 * _ld] = blk_Mbar[9];
    _out[10 * _ld] = blk_Mbar[10];
    _out[11 * _ld] = blk_Mbar[11];
    _out[12 * _ld] = blk_Mbar[12];
    _out[13 * _ld] = blk_Mbar[13];
    _out[14 * _ld] = blk_Mbar[14];
    _out[15 * _ld] = blk_Mbar[15];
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

void ddmm_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out)
{
    one_task_operational_mass(q, p, out);
}

void ddmm_task_operational_mass_packed(const double *restrict in, double *restrict out)
{
    one_task_operational_mass(in + 0, in + 5, out);
}

void ddmm_task_operational_mass_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
    double b_out[16 * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            /* a partial last block repeats its last state */
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < 5; ++j)
                b_q[j * NHGEN_LANES + (ptrdiff_t)l] = q[i * q_stride + j];
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_operational_mass(b_q, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 16; ++j)
                out[(i0 + l) * 16 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_operational_mass_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_operational_mass_meta_ = {
    "task_operational_mass", "Mbar = J^-T M' J^-1 (task, eq. 24)", 2, task_operational_mass_args_,
    2, {4, 4}, 16, 173,
};

const nhgen_kernel_meta *ddmm_task_operational_mass_meta(void)
{
    return &task_operational_mass_meta_;
}

/* ---------------------------------------------------------------------------------------
 * task_operational_bias: Vbar = J^-T V' - Mbar J' eta (task, eq. 24)
 * ------------------------------------------------------------------------------------- */
NHGEN_INLINE void eval_task_operational_bias(const double *q, const double *eta, const double *p, double *_out, const ptrdiff_t _ld)
{
    /* Inputs */
    const double phi = q[2 * _ld];
    const double th1 = q[3 * _ld];
    const double th2 = q[4 * _ld];
    const double theta_l_dot = eta[0 * _ld];
    const double theta_r_dot = eta[1 * _ld];
    const double th1_dot = eta[2 * _ld];
    const double th2_dot = eta[3 * _ld];
    const double m0 = p[0 * _ld];
    const double J0 = p[1 * _ld];
    const double m1 = p[2 * _ld];
    const double J1 = p[3 * _ld];
    const double m2 = p[4 * _ld];
    const double J2 = p[5 * _ld];
    const double l1 = p[6 * _ld];
    const double l2 = p[7 * _ld];
    const double lc1 = p[8 * _ld];
    const double lc2 = p[9 * _ld];
    const double l = p[10 * _ld];
    const double b = p[11 * _ld];
    const double r = p[12 * _ld];
    const double d0 = p[13 * _ld];
    /* Intermediate terms (147) */
    const double _tmp0 = nhgen_cos(phi);
    const double _tmp1 = (1.0/2.0)*_tmp0;
    const double _tmp2 = nhgen_sin(phi);
    const double _tmp3 = (1.0/b);
    const double _tmp4 = _tmp3*l;
    const double _tmp5 = _tmp2*_tmp4;
    const double _tmp6 = _tmp1 + _tmp5;
    const double _tmp7 = (1.0/2.0)*_tmp2;
    const double _tmp8 = _tmp0*_tmp4;
    const double _tmp9 = phi + th1;
    const double _tmp10 = nhgen_sin(_tmp9);
    const double _tmp11 = _tmp10*l1;
    const double _tmp12 = _tmp11*_tmp3;
    const double _tmp13 = _tmp9 + th2;
    const double _tmp14 = nhgen_sin(_tmp13);
    const double _tmp15 = _tmp14*l2;
    const double _tmp16 = _tmp15*_tmp3;
    const double _tmp17 = _tmp12 + _tmp16;
    const double _tmp18 = nhgen_cos(_tmp9);
    const double _tmp19 = _tmp18*l1;
    const double _tmp20 = _tmp19*_tmp3;
    const double _tmp21 = nhgen_cos(_tmp13);
    const double _tmp22 = _tmp21*l2;
    const double _tmp23 = _tmp22*_tmp3;
    const double _tmp24 = _tmp20 + _tmp23;
    const double _tmp25 = _tmp7 + _tmp8;
    const double _tmp26 = (r*r);
    const double _tmp27 = nhgen_sin(th1);
    const double _tmp28 = _tmp27*_tmp3;
    const double _tmp29 = l1*m2;
    const double _tmp30 = _tmp28*_tmp29;
    const double _tmp31 = lc1*m1;
    const double _tmp32 = _tmp28*_tmp31;
    const double _tmp33 = th1 + th2;
    const double _tmp34 = nhgen_sin(_tmp33);
    const double _tmp35 = lc2*m2;
    const double _tmp36 = _tmp34*_tmp35;
    const double _tmp37 = _tmp3*_tmp36;
    const double _tmp38 = (1.0/(b*b));
    const double _tmp39 = _tmp38*m0;
    const double _tmp40 = _tmp38*(l*l);
    const double _tmp41 = (lc1*lc1)*m1;
    const double _tmp42 = (l1*l1)*m2;
    const double _tmp43 = (lc2*lc2)*m2;
    const double _tmp44 = nhgen_cos(th1);
    const double _tmp45 = _tmp29*_tmp44;
    const double _tmp46 = 2*_tmp38;
    const double _tmp47 = _tmp46*l;
    const double _tmp48 = _tmp31*_tmp44;
    const double _tmp49 = nhgen_cos(_tmp33);
    const double _tmp50 = _tmp35*_tmp49;
    const double _tmp51 = _tmp35*l1*nhgen_cos(th2);
    const double _tmp52 = 2*_tmp51;
    const double _tmp53 = J0*_tmp38 + J1*_tmp38 + J2*_tmp38 + _tmp38*_tmp41 + _tmp38*_tmp42 + _tmp38*_tmp43 + _tmp38*_tmp52 + _tmp39*(d0*d0) + _tmp40*m1 + _tmp40*m2 + _tmp45*_tmp47 + _tmp47*_tmp48 + _tmp47*_tmp50;
    const double _tmp54 = _tmp53 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2;
    const double _tmp55 = _tmp26*(-_tmp53 + (1.0/4.0)*m0 + (1.0/4.0)*m1 + (1.0/4.0)*m2);
    const double _tmp56 = (1.0/2.0)*_tmp36;
    const double _tmp57 = (1.0/2.0)*_tmp27;
    const double _tmp58 = _tmp29*_tmp57;
    const double _tmp59 = _tmp31*_tmp57;
    const double _tmp60 = _tmp4*_tmp44;
    const double _tmp61 = _tmp3*_tmp51;
    const double _tmp62 = J2*_tmp3 + _tmp3*_tmp43 + _tmp4*_tmp50;
    const double _tmp63 = J1*_tmp3 + _tmp29*_tmp60 + _tmp3*_tmp41 + _tmp3*_tmp42 + _tmp31*_tmp60 + 2*_tmp61 + _tmp62;
    const double _tmp64 = -r*(_tmp56 + _tmp58 + _tmp59 + _tmp63);
    const double _tmp65 = _tmp61 + _tmp62;
    const double _tmp66 = -r*(_tmp56 + _tmp65);
    const double _tmp67 = -_tmp56;
    const double _tmp68 = r*(-_tmp58 - _tmp59 + _tmp63 + _tmp67);
    const double _tmp69 = r*(_tmp65 + _tmp67);
    const double _tmp70 = J2 + _tmp43;
    const double _tmp71 = _tmp51 + _tmp70;
    const double _tmp72 = (th2_dot*th2_dot);
    const double _tmp73 = (1.0/2.0)*_tmp50;
    const double _tmp74 = _tmp36*_tmp4;
    const double _tmp75 = nhgen_sin(th2);
    const double _tmp76 = _tmp75*l1;
    const double _tmp77 = _tmp35*_tmp76;
    const double _tmp78 = _tmp3*_tmp77;
    const double _tmp79 = _tmp74 + _tmp78;
    const double _tmp80 = _tmp50*th2_dot;
    const double _tmp81 = 2*th2_dot;
    const double _tmp82 = _tmp74*_tmp81 + _tmp78*_tmp81;
    const double _tmp83 = (th1_dot*th1_dot);
    const double _tmp84 = _tmp27*_tmp4;
    const double _tmp85 = _tmp29*_tmp84;
    const double _tmp86 = _tmp31*_tmp84;
    const double _tmp87 = (1.0/2.0)*_tmp44;
    const double _tmp88 = _tmp29*_tmp87;
    const double _tmp89 = _tmp31*_tmp87;
    const double _tmp90 = _tmp73 + _tmp88 + _tmp89;
    const double _tmp91 = (theta_r_dot*theta_r_dot);
    const double _tmp92 = _tmp26*_tmp39*d0;
    const double _tmp93 = _tmp26*_tmp38;
    const double _tmp94 = _tmp93*l;
    const double _tmp95 = _tmp94*m1;
    const double _tmp96 = _tmp94*m2;
    const double _tmp97 = _tmp44*_tmp93;
    const double _tmp98 = _tmp29*_tmp97;
    const double _tmp99 = _tmp31*_tmp97;
    const double _tmp100 = _tmp50*_tmp93;
    const double _tmp101 = -_tmp100 - _tmp92 - _tmp95 - _tmp96 - _tmp98 - _tmp99;
    const double _tmp102 = _tmp3*r;
    const double _tmp103 = _tmp102*th1_dot;
    const double _tmp104 = _tmp103*_tmp45;
    const double _tmp105 = _tmp103*_tmp48;
    const double _tmp106 = _tmp103*_tmp50;
    const double _tmp107 = _tmp102*_tmp80;
    const double _tmp108 = _tmp47*r;
    const double _tmp109 = _tmp108*th1_dot;
    const double _tmp110 = _tmp109*_tmp27;
    const double _tmp111 = _tmp110*_tmp29;
    const double _tmp112 = _tmp110*_tmp31;
    const double _tmp113 = _tmp109*_tmp36;
    const double _tmp114 = _tmp108*_tmp36*th2_dot;
    const double _tmp115 = _tmp77*th2_dot;
    const double _tmp116 = _tmp115*_tmp46*r;
    const double _tmp117 = _tmp111 + _tmp112 + _tmp113 + _tmp114 + _tmp116;
    const double _tmp118 = _tmp104 + _tmp105 + _tmp106 + _tmp107;
    const double _tmp119 = _tmp100*theta_r_dot + _tmp92*theta_r_dot + _tmp95*theta_r_dot + _tmp96*theta_r_dot + _tmp98*theta_r_dot + _tmp99*theta_r_dot;
    const double _tmp120 = (theta_l_dot*theta_l_dot);
    const double _tmp121 = _tmp117 + _tmp118;
    const double _tmp122 = 2*theta_r_dot;
    const double _tmp123 = _tmp27*_tmp94;
    const double _tmp124 = _tmp123*_tmp29;
    const double _tmp125 = _tmp123*_tmp31;
    const double _tmp126 = _tmp36*_tmp94;
    const double _tmp127 = _tmp26*_tmp3;
    const double _tmp128 = _tmp127*_tmp73 + _tmp127*_tmp88 + _tmp127*_tmp89;
    const double _tmp129 = _tmp103*_tmp76;
    const double _tmp130 = _tmp76*_tmp93;
    const double _tmp131 = _tmp34*_tmp94;
    const double _tmp132 = (1.0/2.0)*_tmp127*_tmp49;
    const double _tmp133 = _tmp130 + _tmp131;
    const double _tmp134 = _tmp7*theta_l_dot;
    const double _tmp135 = _tmp7*theta_r_dot;
    const double _tmp136 = _tmp8*theta_r_dot;
    const double _tmp137 = _tmp0*_tmp3*l*theta_l_dot - _tmp134 - _tmp135 - _tmp136;
    const double _tmp138 = _tmp5*theta_r_dot;
    const double _tmp139 = _tmp1*theta_l_dot + _tmp1*theta_r_dot - _tmp138 + _tmp5*theta_l_dot;
    const double _tmp140 = r*theta_r_dot;
    const double _tmp141 = _tmp140*_tmp23 - _tmp21*_tmp3*l2*r*theta_l_dot + _tmp22*th1_dot + _tmp22*th2_dot;
    const double _tmp142 = _tmp140*_tmp20 + _tmp141 - _tmp18*_tmp3*l1*r*theta_l_dot + _tmp19*th1_dot;
    const double _tmp143 = _tmp102*(_tmp0*_tmp3*l*r*theta_l_dot - _tmp134*r - _tmp135*r - _tmp136*r - _tmp142);
    const double _tmp144 = -_tmp14*_tmp3*l2*r*theta_l_dot + _tmp140*_tmp16 + _tmp15*th1_dot + _tmp15*th2_dot;
    const double _tmp145 = -_tmp10*_tmp3*l1*r*theta_l_dot + _tmp11*th1_dot + _tmp12*_tmp140 + _tmp144;
    const double _tmp146 = _tmp102*((1.0/2.0)*_tmp0*r*theta_l_dot + (1.0/2.0)*_tmp0*r*theta_r_dot - _tmp138*r - _tmp145 + _tmp2*_tmp3*l*r*theta_l_dot);
    /* Outputs */
    double blk_JT[16] = {0.0};
    blk_JT[0] = _tmp6*r;
    blk_JT[1] = r*(_tmp7 - _tmp8);
    blk_JT[2] = r*(_tmp17 + _tmp6);
    blk_JT[3] = r*((1.0/2.0)*_tmp2 - _tmp24 - _tmp8);
    blk_JT[4] = r*(_tmp1 - _tmp5);
    blk_JT[5] = _tmp25*r;
    blk_JT[6] = r*((1.0/2.0)*_tmp0 - _tmp17 - _tmp5);
    blk_JT[7] = r*(_tmp24 + _tmp25);
    blk_JT[10] = -_tmp11 - _tmp15;
    blk_JT[11] = _tmp19 + _tmp22;
    blk_JT[14] = -_tmp15;
    blk_JT[15] = _tmp22;
    double blk_Mr[16] = {0.0};
    blk_Mr[0] = _tmp26*(_tmp30 + _tmp32 + _tmp37 + _tmp54);
    blk_Mr[1] = _tmp55;
    blk_Mr[2] = _tmp64;
    blk_Mr[3] = _tmp66;
    blk_Mr[4] = _tmp55;
    blk_Mr[5] = _tmp26*(-_tmp30 - _tmp32 - _tmp37 + _tmp54);
    blk_Mr[6] = _tmp68;
    blk_Mr[7] = _tmp69;
    blk_Mr[8] = _tmp64;
    blk_Mr[9] = _tmp68;
    blk_Mr[10] = J1 + _tmp41 + _tmp42 + _tmp52 + _tmp70;
    blk_Mr[11] = _tmp71;
    blk_Mr[12] = _tmp66;
    blk_Mr[13] = _tmp69;
    blk_Mr[14] = _tmp71;
    blk_Mr[15] = _tmp70;
    double blk_Vr[4] = {0.0};
    blk_Vr[0] = r*(_tmp101*_tmp91 + _tmp72*(-_tmp73 + _tmp79) + _tmp83*(_tmp74 + _tmp85 + _tmp86 - _tmp90) + th1_dot*(-_tmp80 + _tmp82) + theta_l_dot*(-_tmp111 - _tmp112 - _tmp113 - _tmp114 - _tmp116 + _tmp118 + _tmp119) + theta_r_dot*(-_tmp104 - _tmp105 - _tmp106 - _tmp107 + _tmp117));
    blk_Vr[1] = r*(_tmp101*_tmp120 - _tmp121*theta_r_dot + _tmp72*(-_tmp73 - _tmp79) + _tmp83*(-_tmp74 - _tmp85 - _tmp86 - _tmp90) + th1_dot*(-_tmp80 - _tmp82) + theta_l_dot*(_tmp119 + _tmp121));
    blk_Vr[2] = -_tmp102*_tmp115*_tmp122 + _tmp120*(-_tmp128 + _tmp26*_tmp27*_tmp38*l*l1*m2 + _tmp26*_tmp27*_tmp38*l*lc1*m1 + _tmp26*_tmp34*_tmp38*l*lc2*m2) - _tmp72*_tmp77 - _tmp77*_tmp81*th1_dot + _tmp91*(_tmp124 + _tmp125 + _tmp126 + _tmp128) + theta_l_dot*(-_tmp122*_tmp124 - _tmp122*_tmp125 - _tmp122*_tmp126 + 2*_tmp3*_tmp75*l1*lc2*m2*r*th2_dot);
    blk_Vr[3] = _tmp35*(_tmp120*(-_tmp132 + _tmp133) + _tmp122*_tmp129 + _tmp76*_tmp83 + _tmp91*(_tmp132 + _tmp133) + theta_l_dot*(-_tmp122*_tmp130 - _tmp122*_tmp131 - 2*_tmp129));
    double blk_Jdv[4] = {0.0};
    blk_Jdv[0] = -_tmp127*_tmp137*theta_l_dot + _tmp137*_tmp26*_tmp3*theta_r_dot;
    blk_Jdv[1] = -_tmp127*_tmp139*theta_l_dot + _tmp139*_tmp26*_tmp3*theta_r_dot;
    blk_Jdv[2] = -_tmp141*th2_dot - _tmp142*th1_dot - _tmp143*theta_l_dot + _tmp143*theta_r_dot;
    blk_Jdv[3] = -_tmp144*th2_dot - _tmp145*th1_dot - _tmp146*theta_l_dot + _tmp146*theta_r_dot;
    double blk_Z[16];
    /* Z = JT^-1 Mr (adjugate over determinant) */
    {
        const double _a0_0 = blk_JT[0];
        const double _a0_1 = blk_JT[1];
        const double _a0_2 = blk_JT[2];
        const double _a0_3 = blk_JT[3];
        const double _a1_0 = blk_JT[4];
        const double _a1_1 = blk_JT[5];
        const double _a1_2 = blk_JT[6];
        const double _a1_3 = blk_JT[7];
        const double _a2_0 = blk_JT[8];
        const double _a2_1 = blk_JT[9];
        const double _a2_2 = blk_JT[10];
        const double _a2_3 = blk_JT[11];
        const double _a3_0 = blk_JT[12];
        const double _a3_1 = blk_JT[13];
        const double _a3_2 = blk_JT[14];
        const double _a3_3 = blk_JT[15];
        const double _b0_0 = blk_Mr[0];
        const double _b0_1 = blk_Mr[1];
        const double _b0_2 = blk_Mr[2];
        const double _b0_3 = blk_Mr[3];
        const double _b1_0 = blk_Mr[4];
        const double _b1_1 = blk_Mr[5];
        const double _b1_2 = blk_Mr[6];
        const double _b1_3 = blk_Mr[7];
        const double _b2_0 = blk_Mr[8];
        const double _b2_1 = blk_Mr[9];
        const double _b2_2 = blk_Mr[10];
        const double _b2_3 = blk_Mr[11];
        const double _b3_0 = blk_Mr[12];
        const double _b3_1 = blk_Mr[13];
        const double _b3_2 = blk_Mr[14];
        const double _b3_3 = blk_Mr[15];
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
        const double _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16;
        const double _s19 = _a0_2*_a3_3;
        const double _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16;
        const double _s21 = _a0_2*_a1_3;
        const double _s22 = _a0_3*_a2_2;
        const double _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21;
        const double _s24 = _a0_2*_a2_3;
        const double _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24;
        const double _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21;
        const double _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21;
        const double _s28 = _a0_0*_a3_3;
        const double _s29 = _a0_1*_a3_0;
        const double _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29;
        const double _s31 = _a0_0*_a3_1;
        const double _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31;
        const double _s33 = _a0_0*_a1_1;
        const double _s34 = _a0_1*_a2_0;
        const double _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33;
        const double _s36 = _a0_0*_a2_1;
        const double _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36;
        const double _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33;
        const double _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        blk_Z[0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23);
        blk_Z[1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23);
        blk_Z[2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23);
        blk_Z[3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23);
        blk_Z[4] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27);
        blk_Z[5] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27);
        blk_Z[6] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27);
        blk_Z[7] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27);
        blk_Z[8] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35);
        blk_Z[9] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35);
        blk_Z[10] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35);
        blk_Z[11] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35);
        blk_Z[12] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39);
        blk_Z[13] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39);
        blk_Z[14] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39);
        blk_Z[15] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3;
    }
    double blk_ZT[16];
    blk_ZT[0] = blk_Z[0];
    blk_ZT[1] = blk_Z[4];
    blk_ZT[2] = blk_Z[8];
    blk_ZT[3] = blk_Z[12];
    blk_ZT[4] = blk_Z[1];
    blk_ZT[5] = blk_Z[5];
    blk_ZT[6] = blk_Z[9];
    blk_ZT[7] = blk_Z[13];
    blk_ZT[8] = blk_Z[2];
    blk_ZT[9] = blk_Z[6];
    blk_ZT[10] = blk_Z[10];
    blk_ZT[11] = blk_Z[14];
    blk_ZT[12] = blk_Z[3];
    blk_ZT[13] = blk_Z[7];
    blk_ZT[14] = blk_Z[11];
    blk_ZT[15] = blk_Z[15];
    double blk_Mbar[16];
    /* Mbar = JT^-1 ZT (adjugate over determinant) */
    {
        const double _a0_0 = blk_JT[0];
        const double _a0_1 = blk_JT[1];
        const double _a0_2 = blk_JT[2];
        const double _a0_3 = blk_JT[3];
        const double _a1_0 = blk_JT[4];
        const double _a1_1 = blk_JT[5];
        const double _a1_2 = blk_JT[6];
        const double _a1_3 = blk_JT[7];
        const double _a2_0 = blk_JT[8];
        const double _a2_1 = blk_JT[9];
        const double _a2_2 = blk_JT[10];
        const double _a2_3 = blk_JT[11];
        const double _a3_0 = blk_JT[12];
        const double _a3_1 = blk_JT[13];
        const double _a3_2 = blk_JT[14];
        const double _a3_3 = blk_JT[15];
        const double _b0_0 = blk_ZT[0];
        const double _b0_1 = blk_ZT[1];
        const double _b0_2 = blk_ZT[2];
        const double _b0_3 = blk_ZT[3];
        const double _b1_0 = blk_ZT[4];
        const double _b1_1 = blk_ZT[5];
        const double _b1_2 = blk_ZT[6];
        const double _b1_3 = blk_ZT[7];
        const double _b2_0 = blk_ZT[8];
        const double _b2_1 = blk_ZT[9];
        const double _b2_2 = blk_ZT[10];
        const double _b2_3 = blk_ZT[11];
        const double _b3_0 = blk_ZT[12];
        const double _b3_1 = blk_ZT[13];
        const double _b3_2 = blk_ZT[14];
        const double _b3_3 = blk_ZT[15];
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
        const double _s18 = _a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16;
        const double _s19 = _a0_2*_a3_3;
        const double _s20 = -_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s19 + _a1_3*_s16;
        const double _s21 = _a0_2*_a1_3;
        const double _s22 = _a0_3*_a2_2;
        const double _s23 = _a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s22 - _a2_1*_s21;
        const double _s24 = _a0_2*_a2_3;
        const double _s25 = _a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s19 - _a3_0*_s22 + _a3_0*_s24;
        const double _s26 = _a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s21;
        const double _s27 = _a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s22 - _a1_0*_s24 + _a2_0*_s21;
        const double _s28 = _a0_0*_a3_3;
        const double _s29 = _a0_1*_a3_0;
        const double _s30 = _a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s28 - _a2_3*_s29;
        const double _s31 = _a0_0*_a3_1;
        const double _s32 = -_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s28 + _a1_3*_s29 - _a1_3*_s31;
        const double _s33 = _a0_0*_a1_1;
        const double _s34 = _a0_1*_a2_0;
        const double _s35 = _a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s34 - _a2_3*_s33;
        const double _s36 = _a0_0*_a2_1;
        const double _s37 = _a0_2*_s10 - _a0_2*_s13 + _a2_2*_s29 - _a2_2*_s31 - _a3_2*_s34 + _a3_2*_s36;
        const double _s38 = _a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s29 - _a3_2*_s33;
        const double _s39 = -_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s34 - _a1_2*_s36 + _a2_2*_s33;
        const double _det = _a0_0*_s6 + _a0_1*_s7 + _a0_2*_s14 + _a0_3*_s15;
        const double _inv = 1.0/_det;
        blk_Mbar[0] = _inv*(_b0_0*_s6 + _b1_0*_s18 + _b2_0*_s20 + _b3_0*_s23);
        blk_Mbar[1] = _inv*(_b0_1*_s6 + _b1_1*_s18 + _b2_1*_s20 + _b3_1*_s23);
        blk_Mbar[2] = _inv*(_b0_2*_s6 + _b1_2*_s18 + _b2_2*_s20 + _b3_2*_s23);
        blk_Mbar[3] = _inv*(_b0_3*_s6 + _b1_3*_s18 + _b2_3*_s20 + _b3_3*_s23);
        blk_Mbar[4] = _inv*(_b0_0*_s7 + _b1_0*_s25 + _b2_0*_s26 + _b3_0*_s27);
        blk_Mbar[5] = _inv*(_b0_1*_s7 + _b1_1*_s25 + _b2_1*_s26 + _b3_1*_s27);
        blk_Mbar[6] = _inv*(_b0_2*_s7 + _b1_2*_s25 + _b2_2*_s26 + _b3_2*_s27);
        blk_Mbar[7] = _inv*(_b0_3*_s7 + _b1_3*_s25 + _b2_3*_s26 + _b3_3*_s27);
        blk_Mbar[8] = _inv*(_b0_0*_s14 + _b1_0*_s30 + _b2_0*_s32 + _b3_0*_s35);
        blk_Mbar[9] = _inv*(_b0_1*_s14 + _b1_1*_s30 + _b2_1*_s32 + _b3_1*_s35);
        blk_Mbar[10] = _inv*(_b0_2*_s14 + _b1_2*_s30 + _b2_2*_s32 + _b3_2*_s35);
        blk_Mbar[11] = _inv*(_b0_3*_s14 + _b1_3*_s30 + _b2_3*_s32 + _b3_3*_s35);
        blk_Mbar[12] = _inv*(_b0_0*_s15 + _b1_0*_s37 + _b2_0*_s38 + _b3_0*_s39);
        blk_Mbar[13] = _inv*(_b0_1*_s15 + _b1_1*_s37 + _b2_1*_s38 + _b3_1*_s39);
        blk_Mbar[14] = _inv*(_b0_2*_s15 + _b1_2*_s37 + _b2_2*_s38 + _b3_2*_s39);
        blk_Mbar[15] = _inv*(_b0_3*_s15 + _b1_3*_s37 + _b2_3*_s38 + _b3_3*_s39);
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0; (void)_b0_1; (void)_b0_2; (void)_b0_3;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0; (void)_b1_1; (void)_b1_2; (void)_b1_3;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0; (void)_b2_1; (void)_b2_2; (void)_b2_3;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0; (void)_b3_1; (void)_b3_2; (void)_b3_3;
    }
    double blk_a[4];
    /* a = JT^-1 Vr (adjugate over determinant) */
    {
        const double _a0_0 = blk_JT[0];
        const double _a0_1 = blk_JT[1];
        const double _a0_2 = blk_JT[2];
        const double _a0_3 = blk_JT[3];
        const double _a1_0 = blk_JT[4];
        const double _a1_1 = blk_JT[5];
        const double _a1_2 = blk_JT[6];
        const double _a1_3 = blk_JT[7];
        const double _a2_0 = blk_JT[8];
        const double _a2_1 = blk_JT[9];
        const double _a2_2 = blk_JT[10];
        const double _a2_3 = blk_JT[11];
        const double _a3_0 = blk_JT[12];
        const double _a3_1 = blk_JT[13];
        const double _a3_2 = blk_JT[14];
        const double _a3_3 = blk_JT[15];
        const double _b0_0 = blk_Vr[0];
        const double _b1_0 = blk_Vr[1];
        const double _b2_0 = blk_Vr[2];
        const double _b3_0 = blk_Vr[3];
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
        blk_a[0] = _inv*(_b0_0*_s6 + _b1_0*(_a0_1*_a2_3*_a3_2 - _a0_1*_s0 + _a0_2*_a2_1*_a3_3 + _a0_3*_a2_2*_a3_1 - _a2_1*_s17 - _a2_3*_s16) + _b2_0*(-_a0_1*_s2 + _a0_1*_s4 - _a0_3*_a1_2*_a3_1 + _a1_1*_s17 - _a1_1*_s18 + _a1_3*_s16) + _b3_0*(_a0_1*_a1_3*_a2_2 - _a0_1*_s1 + _a0_2*_a1_1*_a2_3 + _a0_3*_a1_2*_a2_1 - _a1_1*_s20 - _a2_1*_s19));
        blk_a[1] = _inv*(_b0_0*_s7 + _b1_0*(_a0_0*_s0 - _a0_0*_s3 + _a2_0*_s17 - _a2_0*_s18 - _a3_0*_s20 + _a3_0*_s21) + _b2_0*(_a0_0*_a1_3*_a3_2 - _a0_0*_s4 + _a0_2*_a1_0*_a3_3 + _a0_3*_a1_2*_a3_0 - _a1_0*_s17 - _a3_0*_s19) + _b3_0*(_a0_0*_s1 - _a0_0*_s5 - _a0_3*_a1_2*_a2_0 + _a1_0*_s20 - _a1_0*_s21 + _a2_0*_s19));
        blk_a[2] = _inv*(_b0_0*_s14 + _b1_0*(_a0_0*_a2_3*_a3_1 + _a0_1*_a2_0*_a3_3 + _a0_3*_a2_1*_a3_0 - _a0_3*_s10 - _a2_1*_s22 - _a2_3*_s23) + _b2_0*(-_a0_1*_a1_0*_a3_3 + _a0_3*_s11 - _a0_3*_s9 + _a1_1*_s22 + _a1_3*_s23 - _a1_3*_s24) + _b3_0*(_a0_0*_a1_3*_a2_1 + _a0_1*_a1_0*_a2_3 + _a0_3*_a1_1*_a2_0 - _a0_3*_s8 - _a1_3*_s26 - _a2_3*_s25));
        blk_a[3] = _inv*(_b0_0*_s15 + _b1_0*(_a0_2*_s10 - _a0_2*_s13 + _a2_2*_s23 - _a2_2*_s24 - _a3_2*_s26 + _a3_2*_s27) + _b2_0*(_a0_0*_a1_2*_a3_1 + _a0_1*_a1_0*_a3_2 + _a0_2*_a1_1*_a3_0 - _a0_2*_s11 - _a1_2*_s23 - _a3_2*_s25) + _b3_0*(-_a0_1*_a1_0*_a2_2 - _a0_2*_s12 + _a0_2*_s8 + _a1_2*_s26 - _a1_2*_s27 + _a2_2*_s25));
        /* every binding counts as used, whichever entries the closed form needs */
        (void)_a0_0; (void)_a0_1; (void)_a0_2; (void)_a0_3; (void)_b0_0;
        (void)_a1_0; (void)_a1_1; (void)_a1_2; (void)_a1_3; (void)_b1_0;
        (void)_a2_0; (void)_a2_1; (void)_a2_2; (void)_a2_3; (void)_b2_0;
        (void)_a3_0; (void)_a3_1; (void)_a3_2; (void)_a3_3; (void)_b3_0;
    }
    double blk_b[4];
    blk_b[0] = blk_Mbar[0]*blk_Jdv[0] + blk_Mbar[1]*blk_Jdv[1] + blk_Mbar[2]*blk_Jdv[2] + blk_Mbar[3]*blk_Jdv[3];
    blk_b[1] = blk_Mbar[4]*blk_Jdv[0] + blk_Mbar[5]*blk_Jdv[1] + blk_Mbar[6]*blk_Jdv[2] + blk_Mbar[7]*blk_Jdv[3];
    blk_b[2] = blk_Mbar[8]*blk_Jdv[0] + blk_Mbar[9]*blk_Jdv[1] + blk_Mbar[10]*blk_Jdv[2] + blk_Mbar[11]*blk_Jdv[3];
    blk_b[3] = blk_Mbar[12]*blk_Jdv[0] + blk_Mbar[13]*blk_Jdv[1] + blk_Mbar[14]*blk_Jdv[2] + blk_Mbar[15]*blk_Jdv[3];
    double blk_out[4];
    blk_out[0] = blk_a[0] - blk_b[0];
    blk_out[1] = blk_a[1] - blk_b[1];
    blk_out[2] = blk_a[2] - blk_b[2];
    blk_out[3] = blk_a[3] - blk_b[3];
    /* Total ops: 489 */
    _out[0 * _ld] = blk_out[0];
    _out[1 * _ld] = blk_out[1];
    _out[2 * _ld] = blk_out[2];
    _out[3 * _ld] = blk_out[3];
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

void ddmm_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out)
{
    one_task_operational_bias(q, eta, p, out);
}

void ddmm_task_operational_bias_packed(const double *restrict in, double *restrict out)
{
    one_task_operational_bias(in + 0, in + 5, in + 9, out);
}

void ddmm_task_operational_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out)
{
    double b_q[5 * NHGEN_LANES];
    double b_eta[4 * NHGEN_LANES];
    double b_p[14 * NHGEN_LANES];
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
            for (ptrdiff_t j = 0; j < 14; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        block_task_operational_bias(b_q, b_eta, b_p, b_out);
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < 4; ++j)
                out[(i0 + l) * 4 + j] = b_out[j * NHGEN_LANES + l];
    }
}

static const nhgen_arg_meta task_operational_bias_args_[] = {
    {"q", 5, "x_F,y_F,phi,th1,th2", "generalized coordinates"},
    {"eta", 4, "theta_l_dot,theta_r_dot,th1_dot,th2_dot", "independent speeds, q' = S(q) eta"},
    {"p", 14, "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0", "model parameters"},
};

static const nhgen_kernel_meta task_operational_bias_meta_ = {
    "task_operational_bias", "Vbar = J^-T V' - Mbar J' eta (task, eq. 24)", 3, task_operational_bias_args_,
    1, {4, 1}, 4, 489,
};

const nhgen_kernel_meta *ddmm_task_operational_bias_meta(void)
{
    return &task_operational_bias_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Kernel table and model metadata
 * ------------------------------------------------------------------------------------- */
static const nhgen_kernel_meta *const kernel_table_[DDMM_N_KERNELS] = {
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
    &platform_output_meta_,
    &platform_decoupling_meta_,
    &platform_drift_meta_,
    &platform_det_decoupling_meta_,
    &platform_det_factors_meta_,
    &platform_det_factors_D_q_meta_,
    &task_output_meta_,
    &task_decoupling_meta_,
    &task_drift_meta_,
    &task_det_decoupling_meta_,
    &task_det_factors_meta_,
    &task_det_factors_D_q_meta_,
    &task_tracking_terms_meta_,
    &task_linearizing_torque_meta_,
    &task_operational_mass_meta_,
    &task_operational_bias_meta_,
};

const nhgen_kernel_meta *ddmm_kernel_meta(size_t i)
{
    return i < DDMM_N_KERNELS ? kernel_table_[i] : NULL;
}

static const double defaults_[DDMM_NP] = {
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
    0.3, /* b [m] */
    0.1, /* r [m] */
    0.0, /* d0 [m] */
};

static const nhgen_model_meta model_meta_ = {
    "ddmm", DDMM_NQ, DDMM_NETA, DDMM_NTAU, DDMM_NP, DDMM_N_KERNELS,
    "x_F,y_F,phi,th1,th2",
    "theta_l_dot,theta_r_dot,th1_dot,th2_dot",
    "tau_l,tau_r,tau_1,tau_2",
    "m0,J0,m1,J1,m2,J2,l1,l2,lc1,lc2,l,b,r,d0",
    defaults_,
};

const nhgen_model_meta *ddmm_model_meta(void)
{
    return &model_meta_;
}

/* ---------------------------------------------------------------------------------------
 * Fixed-step RK4 of the plant x = [q, eta], x' = forward_dynamics(q, eta, tau, p), with
 * tau held over each step; same operation order as runtime/integrate.py:rk4_step. rk4_one
 * advances one state, rk4_block an entry-major block of NHGEN_LANES states.
 * ------------------------------------------------------------------------------------- */
static void rk4_one(double *restrict x, const double *restrict tau,
                    const double *restrict p, const double h)
{
    double k1[DDMM_NX], k2[DDMM_NX], k3[DDMM_NX], k4[DDMM_NX], xt[DDMM_NX];
    one_forward_dynamics(x, x + DDMM_NQ, tau, p, k1);
    for (ptrdiff_t i = 0; i < DDMM_NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k1[i];
    one_forward_dynamics(xt, xt + DDMM_NQ, tau, p, k2);
    for (ptrdiff_t i = 0; i < DDMM_NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k2[i];
    one_forward_dynamics(xt, xt + DDMM_NQ, tau, p, k3);
    for (ptrdiff_t i = 0; i < DDMM_NX; ++i)
        xt[i] = x[i] + h * k3[i];
    one_forward_dynamics(xt, xt + DDMM_NQ, tau, p, k4);
    for (ptrdiff_t i = 0; i < DDMM_NX; ++i)
        x[i] = x[i] + (h / 6.0) * (((k1[i] + 2.0 * k2[i]) + 2.0 * k3[i]) + k4[i]);
}

/* the same on an entry-major block of NHGEN_LANES states */
static void rk4_block(double *restrict x, const double *restrict tau,
                      const double *restrict p, const double h)
{
    enum { L = NHGEN_LANES, NX = DDMM_NX * NHGEN_LANES };
    double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
    block_forward_dynamics(x, x + DDMM_NQ * L, tau, p, k1);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k1[i];
    block_forward_dynamics(xt, xt + DDMM_NQ * L, tau, p, k2);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + (0.5 * h) * k2[i];
    block_forward_dynamics(xt, xt + DDMM_NQ * L, tau, p, k3);
    for (ptrdiff_t i = 0; i < NX; ++i)
        xt[i] = x[i] + h * k3[i];
    block_forward_dynamics(xt, xt + DDMM_NQ * L, tau, p, k4);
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

size_t ddmm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out)
{
    double x[DDMM_NX];
    for (ptrdiff_t j = 0; j < DDMM_NQ; ++j)
        x[j] = q[j];
    for (ptrdiff_t j = 0; j < DDMM_NETA; ++j)
        x[DDMM_NQ + j] = eta[j];
    for (size_t k = 0; k < nsteps; ++k) {
        rk4_one(x, tau + (ptrdiff_t)k * tau_step_stride, p, dt);
        if (!all_finite(x, DDMM_NX))
            return k;
        for (ptrdiff_t j = 0; j < DDMM_NX; ++j)
            out[(ptrdiff_t)k * DDMM_NX + j] = x[j];
    }
    return nsteps;
}

void ddmm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj)
{
    double b_x[DDMM_NX * NHGEN_LANES], b_tau[DDMM_NTAU * NHGEN_LANES];
    double b_p[DDMM_NP * NHGEN_LANES];
    for (size_t i0 = 0; i0 < n; i0 += NHGEN_LANES) {
        const size_t nb = n - i0 < NHGEN_LANES ? n - i0 : NHGEN_LANES;
        for (size_t l = 0; l < NHGEN_LANES; ++l) {
            const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
            for (ptrdiff_t j = 0; j < DDMM_NX; ++j)
                b_x[j * NHGEN_LANES + (ptrdiff_t)l] = x0[i * x0_stride + j];
            for (ptrdiff_t j = 0; j < DDMM_NP; ++j)
                b_p[j * NHGEN_LANES + (ptrdiff_t)l] = p[i * p_stride + j];
        }
        for (size_t k = 0; k < nsteps; ++k) {
            for (size_t l = 0; l < NHGEN_LANES; ++l) {
                const ptrdiff_t i = (ptrdiff_t)(i0 + (l < nb ? l : nb - 1));
                const double *ti = tau + i * tau_stride + (ptrdiff_t)k * tau_step_stride;
                for (ptrdiff_t j = 0; j < DDMM_NTAU; ++j)
                    b_tau[j * NHGEN_LANES + (ptrdiff_t)l] = ti[j];
            }
            rk4_block(b_x, b_tau, b_p, dt);
            if (traj != NULL)
                for (size_t l = 0; l < nb; ++l)
                    for (size_t j = 0; j < DDMM_NX; ++j)
                        traj[((i0 + l) * nsteps + k) * DDMM_NX + j] = b_x[j * NHGEN_LANES + l];
        }
        for (size_t l = 0; l < nb; ++l)
            for (size_t j = 0; j < DDMM_NX; ++j)
                x_final[(i0 + l) * DDMM_NX + j] = b_x[j * NHGEN_LANES + l];
    }
}

/* ---------------------------------------------------------------------------------------
 * Closed-loop tracking of the task outputs over nsteps control periods of length dt.
 * At each control instant: y = task_output(q, eta, c, pc); v = -G (y - yref);
 * tau = task_linearizing_torque(q, eta, v, c, pc), held over `substeps` RK4 steps of
 * forward_dynamics(q, eta, tau, pp). Row k of rec (width DDMM_TASK_TRACK_WIDTH) is
 * [x_k, tau_k, y_k, v_k, det Phi_k, Phi_k (row-major)] at the instant t0 + k dt.
 * ------------------------------------------------------------------------------------- */
size_t ddmm_task_rk4_track(const double *restrict x0, const double *restrict c,
                              const double *restrict gain, const double *restrict yref,
                              const double *restrict pc, const double *restrict pp, double dt,
                              size_t substeps, size_t nsteps, double tau_max,
                              double *restrict rec, double *restrict x_final,
                              int *restrict status)
{
    enum { NY = DDMM_TASK_NY, NK = DDMM_TASK_NK };
    double x[DDMM_NX], y[NY], v[NK], tau[DDMM_NTAU], phi[NK * NK], det = 0.0;
    double det_prev = 0.0;
    const double h = dt / (double)substeps;
    (void)c;
    for (ptrdiff_t j = 0; j < DDMM_NX; ++j)
        x[j] = x0[j];
    int st = DDMM_TRACK_OK;
    size_t rows = nsteps;
    for (size_t k = 0; k < nsteps; ++k) {
        double *row = rec + (ptrdiff_t)k * DDMM_TASK_TRACK_WIDTH;
        one_task_output(x, x + DDMM_NQ, pc, y);
        for (ptrdiff_t i = 0; i < NK; ++i) {
            double acc = 0.0;
            for (ptrdiff_t j = 0; j < NY; ++j)
                acc += gain[i * NY + j] * (y[j] - yref[j]);
            v[i] = -acc;
        }
        one_task_linearizing_torque(x, x + DDMM_NQ, v, pc, tau);
        one_task_decoupling(x, x + DDMM_NQ, pc, phi);
        one_task_det_decoupling(x, x + DDMM_NQ, pc, &det);
        for (ptrdiff_t j = 0; j < DDMM_NX; ++j)
            row[j] = x[j];
        for (ptrdiff_t j = 0; j < DDMM_NTAU; ++j)
            row[DDMM_NX + j] = tau[j];
        for (ptrdiff_t j = 0; j < NY; ++j)
            row[DDMM_NX + DDMM_NTAU + j] = y[j];
        for (ptrdiff_t j = 0; j < NK; ++j)
            row[DDMM_NX + DDMM_NTAU + NY + j] = v[j];
        row[DDMM_NX + DDMM_NTAU + NY + NK] = det;
        for (ptrdiff_t j = 0; j < NK * NK; ++j)
            row[DDMM_NX + DDMM_NTAU + NY + NK + 1 + j] = phi[j];
        if (!(det - det == 0.0) || det == 0.0)
            st = DDMM_TRACK_SINGULAR;
        else if (k > 0 && (det > 0.0) != (det_prev > 0.0))
            st = DDMM_TRACK_SIGN_CHANGE;
        for (ptrdiff_t j = 0; j < DDMM_NTAU; ++j)
            if (st == DDMM_TRACK_OK && !(fabs(tau[j]) <= tau_max))
                st = DDMM_TRACK_TORQUE;
        if (st != DDMM_TRACK_OK) {
            rows = k + 1;
            break;
        }
        det_prev = det;
        for (size_t s = 0; s < substeps; ++s)
            rk4_one(x, tau, pp, h);
        if (!all_finite(x, DDMM_NX)) {
            st = DDMM_TRACK_NONFINITE;
            rows = k + 1;
            break;
        }
    }
    for (ptrdiff_t j = 0; j < DDMM_NX; ++j)
        x_final[j] = x[j];
    *status = st;
    return rows;
}
