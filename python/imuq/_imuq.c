/* imuq._imuq: the CPython extension over the unchanged C library (public headers only).
 *
 * Arrays cross the boundary through the buffer protocol (C-contiguous float32 / uint32 /
 * int32 buffers that the Python layer, imuq/_filters.py and imuq/quat.py, prepares with
 * numpy), so the extension needs no numpy headers to build. Every library status below zero
 * becomes an imuq.ImuqError carrying the status name ("IMUQ_ERR_NOT_FINITE", ...). */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "imuq/can.h"
#include "imuq/convert_f32.h"
#include "imuq/fixed.h"
#include "imuq/fixed_conv.h"
#include "imuq/interp_f32.h"
#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"
#include "imuq/quat_f32.h"
#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"
#include "imuq/status.h"

static PyObject *ImuqError; /* imuq.ImuqError(ValueError): .status, .name, .index */

/* Raises ImuqError for status st (index < 0: no sample index) with a message. */
static PyObject *raise_status(imuq_status_t st, Py_ssize_t index, const char *fmt, ...)
{
    char msg[512];
    PyObject *exc;
    PyObject *v;
    va_list ap;
    va_start(ap, fmt);
    (void)PyOS_vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    exc = PyObject_CallFunction(ImuqError, "s", msg);
    if (exc == NULL) {
        return NULL;
    }
    v = PyLong_FromLong((long)st);
    if (v != NULL) {
        (void)PyObject_SetAttrString(exc, "status", v);
        Py_DECREF(v);
    }
    v = PyUnicode_FromString(imuq_status_str(st));
    if (v != NULL) {
        (void)PyObject_SetAttrString(exc, "name", v);
        Py_DECREF(v);
    }
    if (index >= 0) {
        v = PyLong_FromSsize_t(index);
    } else {
        v = Py_None;
        Py_INCREF(v);
    }
    if (v != NULL) {
        (void)PyObject_SetAttrString(exc, "index", v);
        Py_DECREF(v);
    }
    PyErr_SetObject(ImuqError, exc);
    Py_DECREF(exc);
    return NULL;
}

/* ---- the configuration table ------------------------------------------------------------
 * ONE row per keyword argument of each filter family, float and fixed variant side by side:
 * the Python name, the member of the float config, the member of the fixed config and its
 * format. Defaults are read from the library's const default objects, never copied here.
 * When a config struct changes, change its rows (and nothing else). */
typedef enum {
    FMT_NONE = 0, /* the variant has no such member */
    FMT_F32,      /* float, physical unit */
    FMT_FIX,      /* int32 fixed point with `frac` fractional bits */
    FMT_DT_UQ32,  /* imuq_dt_q32_t, UQ0.32 s */
    FMT_EARTH,    /* imuq_earth_frame_t, from "enu" / "ned" / "nwu" */
    FMT_START     /* imuq_madgwick_start_t, from "first_sample" / "identity" */
} field_fmt_t;

typedef struct {
    const char *name;  /* keyword argument */
    size_t off_f32;    /* offset in the float config */
    field_fmt_t f32;   /* FMT_F32, FMT_EARTH, FMT_START or FMT_NONE */
    size_t off_q30;    /* offset in the fixed config */
    field_fmt_t q30;   /* format in the fixed config */
    unsigned frac;     /* FMT_FIX: fractional bits */
    const char *unit;  /* for messages and docs */
} field_t;

#define RCF(m) offsetof(imuq_robust_config_f32_t, m)
#define RCQ(m) offsetof(imuq_robust_config_q30_t, m)
#define ROBUST_ROW(name, qm, frac, unit) {#name, RCF(name), FMT_F32, RCQ(qm), FMT_FIX, frac, unit}
static const field_t robust_fields[] = {
    ROBUST_ROW(tau_acc_s, tau_acc_s_q16, 16, "s"),
    ROBUST_ROW(tau_heading_s, tau_heading_s_q16, 16, "s"),
    ROBUST_ROW(rest_tau_s, rest_tau_s_q16, 16, "s"),
    ROBUST_ROW(rest_min_s, rest_min_s_q16, 16, "s"),
    ROBUST_ROW(rest_gyr_rad_s, rest_gyr_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(rest_acc_m_s2, rest_acc_m_s2_q16, 16, "m/s^2"),
    ROBUST_ROW(rest_rate_rad_s, rest_rate_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(bias_sigma_init_rad_s, bias_sigma_init_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(bias_sigma_motion_rad_s, bias_sigma_motion_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(bias_sigma_rest_rad_s, bias_sigma_rest_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(bias_forget_s, bias_forget_s_q16, 16, "s"),
    ROBUST_ROW(tau_bias_s, tau_bias_s_q16, 16, "s"),
    ROBUST_ROW(bias_max_rad_s, bias_max_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(bias_acc_m_s2, bias_acc_m_s2_q16, 16, "m/s^2"),
    ROBUST_ROW(jerk_m_s3, jerk_m_s3_q8, 8, "m/s^3"),
    ROBUST_ROW(jerk_hold_s, jerk_hold_s_q16, 16, "s"),
    ROBUST_ROW(tau_mag_ref_s, tau_mag_ref_s_q16, 16, "s"),
    ROBUST_ROW(mag_norm_rel, mag_norm_rel_q30, 30, "1"),
    ROBUST_ROW(mag_dip_rad, mag_dip_rad_q29, 29, "rad"),
    ROBUST_ROW(mag_new_field_s, mag_new_field_s_q16, 16, "s"),
    ROBUST_ROW(mag_new_field_rad, mag_new_field_rad_q16, 16, "rad"),
    ROBUST_ROW(mag_reject_max_s, mag_reject_max_s_q16, 16, "s"),
    ROBUST_ROW(mag_latency_s, mag_latency_s_q16, 16, "s"),
    ROBUST_ROW(gyro_range_rad_s, gyro_range_rad_s_q25, 25, "rad/s"),
    ROBUST_ROW(clip_recover_s, clip_recover_s_q16, 16, "s"),
    ROBUST_ROW(init_s, init_s_q16, 16, "s"),
    {"dt_max_s", RCF(dt_max_s), FMT_F32, RCQ(dt_max_s_uq32), FMT_DT_UQ32, 0, "s"},
    {"earth", RCF(earth), FMT_EARTH, RCQ(earth), FMT_EARTH, 0, ""},
    {NULL, 0, FMT_NONE, 0, FMT_NONE, 0, NULL}};

#define MCF(m) offsetof(imuq_madgwick_config_f32_t, m)
#define MCQ(m) offsetof(imuq_madgwick_config_q30_t, m)
static const field_t madgwick_fields[] = {
    {"beta", MCF(beta), FMT_F32, MCQ(beta_rad_s_q25), FMT_FIX, 25, "rad/s"},
    {"zeta", MCF(zeta), FMT_F32, MCQ(zeta_rad_s2_q25), FMT_FIX, 25, "rad/s^2"},
    {"dt_max_s", MCF(dt_max_s), FMT_F32, MCQ(dt_max_s_uq32), FMT_DT_UQ32, 0, "s"},
    {"earth", MCF(earth), FMT_EARTH, MCQ(earth), FMT_EARTH, 0, ""},
    {"start", MCF(start), FMT_START, MCQ(start), FMT_START, 0, ""},
    {NULL, 0, FMT_NONE, 0, FMT_NONE, 0, NULL}};

static const char *const earth_names[] = {"enu", "ned", "nwu"};
static const char *const start_names[] = {"first_sample", "identity"};

typedef enum { K_MADGWICK_F32 = 0, K_MADGWICK_Q30, K_ROBUST_F32, K_ROBUST_Q30, K_COUNT } kind_t;

static const field_t *kind_fields(int kind)
{
    return (kind == K_MADGWICK_F32 || kind == K_MADGWICK_Q30) ? madgwick_fields : robust_fields;
}

static int kind_fixed(int kind)
{
    return kind == K_MADGWICK_Q30 || kind == K_ROBUST_Q30;
}

static const void *kind_default(int kind)
{
    switch (kind) {
    case K_MADGWICK_F32: return &imuq_madgwick_default_config_f32;
    case K_MADGWICK_Q30: return &imuq_madgwick_default_config_q30;
    case K_ROBUST_F32: return &imuq_robust_default_config_f32;
    default: return &imuq_robust_default_config_q30;
    }
}

static size_t kind_config_size(int kind)
{
    switch (kind) {
    case K_MADGWICK_F32: return sizeof(imuq_madgwick_config_f32_t);
    case K_MADGWICK_Q30: return sizeof(imuq_madgwick_config_q30_t);
    case K_ROBUST_F32: return sizeof(imuq_robust_config_f32_t);
    default: return sizeof(imuq_robust_config_q30_t);
    }
}

/* The Python value of one config member. */
static PyObject *field_get(const field_t *f, int fixed, const unsigned char *cfg)
{
    const field_fmt_t fmt = fixed ? f->q30 : f->f32;
    const unsigned char *p = cfg + (fixed ? f->off_q30 : f->off_f32);
    switch (fmt) {
    case FMT_F32: {
        float v;
        memcpy(&v, p, sizeof v);
        return PyFloat_FromDouble((double)v);
    }
    case FMT_FIX: {
        int32_t v;
        memcpy(&v, p, sizeof v);
        return PyFloat_FromDouble((double)imuq_fixed_to_f32(v, f->frac));
    }
    case FMT_DT_UQ32: {
        uint32_t v;
        memcpy(&v, p, sizeof v);
        return PyFloat_FromDouble((double)imuq_dt_q32_to_f32(v));
    }
    case FMT_EARTH: {
        imuq_earth_frame_t e;
        memcpy(&e, p, sizeof e);
        return PyUnicode_FromString(((unsigned)e < 3u) ? earth_names[e] : "?");
    }
    case FMT_START: {
        imuq_madgwick_start_t s;
        memcpy(&s, p, sizeof s);
        return PyUnicode_FromString(((unsigned)s < 2u) ? start_names[s] : "?");
    }
    default: Py_RETURN_NONE;
    }
}

static int name_index(PyObject *value, const char *const *names, int n)
{
    const char *s;
    int i;
    if (!PyUnicode_Check(value)) {
        return -1;
    }
    s = PyUnicode_AsUTF8(value);
    if (s == NULL) {
        PyErr_Clear();
        return -1;
    }
    for (i = 0; i < n; ++i) {
        if (strcmp(s, names[i]) == 0) {
            return i;
        }
    }
    return -1;
}

/* Sets one config member from a Python value; 0, or -1 with ImuqError(IMUQ_ERR_CONFIG) set. */
static int field_set(const field_t *f, int fixed, unsigned char *cfg, PyObject *value)
{
    const field_fmt_t fmt = fixed ? f->q30 : f->f32;
    unsigned char *p = cfg + (fixed ? f->off_q30 : f->off_f32);
    if (fmt == FMT_EARTH || fmt == FMT_START) {
        const int k = (fmt == FMT_EARTH) ? name_index(value, earth_names, 3)
                                         : name_index(value, start_names, 2);
        if (k < 0) {
            (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s must be %s", f->name,
                               (fmt == FMT_EARTH) ? "'enu', 'ned' or 'nwu'"
                                                  : "'first_sample' or 'identity'");
            return -1;
        }
        if (fmt == FMT_EARTH) {
            const imuq_earth_frame_t e = (imuq_earth_frame_t)k;
            memcpy(p, &e, sizeof e);
        } else {
            const imuq_madgwick_start_t s = (imuq_madgwick_start_t)k;
            memcpy(p, &s, sizeof s);
        }
        return 0;
    }
    {
        double d;
        float x;
        if (PyBool_Check(value) || !PyNumber_Check(value)) {
            (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s must be a number (%s)", f->name, f->unit);
            return -1;
        }
        d = PyFloat_AsDouble(value);
        if (d == -1.0 && PyErr_Occurred()) {
            PyErr_Clear();
            (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s must be a number (%s)", f->name, f->unit);
            return -1;
        }
        x = (float)d;
        if (!isfinite(x)) {
            (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s = %g is not a finite float32", f->name, d);
            return -1;
        }
        if (fmt == FMT_F32) {
            memcpy(p, &x, sizeof x);
        } else if (fmt == FMT_FIX) {
            /* a value the format cannot hold would saturate silently: refuse it instead */
            const double lim = ldexp(1.0, 31 - (int)f->frac);
            int32_t v;
            if (!(d > -lim && d < lim)) {
                (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s = %g is outside the Q%u.%u range",
                                   f->name, d, 31u - f->frac, f->frac);
                return -1;
            }
            v = imuq_fixed_from_f32(x, f->frac);
            memcpy(p, &v, sizeof v);
        } else if (fmt == FMT_DT_UQ32) {
            uint32_t v;
            if (!(d >= 0.0 && d < 1.0)) {
                (void)raise_status(IMUQ_ERR_CONFIG, -1, "%s = %g is outside the UQ0.32 range [0, 1)",
                                   f->name, d);
                return -1;
            }
            v = imuq_dt_q32_from_f32(x);
            memcpy(p, &v, sizeof v);
        }
        return 0;
    }
}

/* ---- the filter object ------------------------------------------------------------------- */
typedef struct {
    PyObject_HEAD
    int kind;
    union {
        imuq_madgwick_f32_t mf;
        imuq_madgwick_q30_t mq;
        imuq_robust_f32_t rf;
        imuq_robust_q30_t rq;
    } u;
    union {
        imuq_madgwick_config_f32_t mf;
        imuq_madgwick_config_q30_t mq;
        imuq_robust_config_f32_t rf;
        imuq_robust_config_q30_t rq;
    } cfg;
    union { /* the robust filters keep a pointer to these */
        imuq_robust_params_f32_t rf;
        imuq_robust_params_q30_t rq;
    } par;
} FilterObject;

static imuq_vec3_f32_t v3(const float *p)
{
    imuq_vec3_f32_t v;
    v.x = p[0];
    v.y = p[1];
    v.z = p[2];
    return v;
}

static int all_finite(const float *p, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(p[i])) {
            return 0;
        }
    }
    return 1;
}

/* One sample through the filter (mag NULL: IMU update). The fixed variants take the sample in
 * the same physical units, converted as imuq-replay's adapters do (gyro Q6.25 rad/s, acc and
 * mag Q15.16, dt UQ0.32 s). A NaN/Inf there would convert to 0: it is rejected instead, by a
 * dt = 0 update (so the library's rejection counter and flag record it), and reported as
 * IMUQ_ERR_NOT_FINITE like the float filters do. */
static imuq_status_t filter_step(FilterObject *f, const float *g, const float *a, const float *m,
                                 float dt)
{
    switch (f->kind) {
    case K_MADGWICK_F32:
        return (m == NULL) ? imuq_madgwick_update_imu_f32(&f->u.mf, v3(g), v3(a), dt)
                           : imuq_madgwick_update_marg_f32(&f->u.mf, v3(g), v3(a), v3(m), dt);
    case K_ROBUST_F32:
        return (m == NULL) ? imuq_robust_update_imu_f32(&f->u.rf, v3(g), v3(a), dt)
                           : imuq_robust_update_marg_f32(&f->u.rf, v3(g), v3(a), v3(m), dt);
    default: {
        const int finite = all_finite(g, 3) && all_finite(a, 3) && (m == NULL || all_finite(m, 3)) &&
                           isfinite(dt);
        const imuq_vec3_q25_t gq = imuq_vec3_q25_from_f32(v3(g));
        const imuq_vec3_q16_t aq = imuq_vec3_q16_from_f32(v3(a));
        const imuq_dt_q32_t dq = finite ? imuq_dt_q32_from_f32(dt) : 0u;
        imuq_status_t st;
        if (f->kind == K_MADGWICK_Q30) {
            st = (m == NULL) ? imuq_madgwick_update_imu_q30(&f->u.mq, gq, aq, dq)
                             : imuq_madgwick_update_marg_q30(&f->u.mq, gq, aq,
                                                             imuq_vec3_q16_from_f32(v3(m)), dq);
        } else {
            st = (m == NULL) ? imuq_robust_update_imu_q30(&f->u.rq, gq, aq, dq)
                             : imuq_robust_update_marg_q30(&f->u.rq, gq, aq,
                                                           imuq_vec3_q16_from_f32(v3(m)), dq);
        }
        return finite ? st : IMUQ_ERR_NOT_FINITE;
    }
    }
}

static imuq_quat_f32_t filter_quat(const FilterObject *f)
{
    switch (f->kind) {
    case K_MADGWICK_F32: return imuq_madgwick_get_quat_f32(&f->u.mf);
    case K_MADGWICK_Q30: return imuq_quat_q30_to_f32(imuq_madgwick_get_quat_q30(&f->u.mq));
    case K_ROBUST_F32: return imuq_robust_get_quat_f32(&f->u.rf);
    default: return imuq_quat_q30_to_f32(imuq_robust_get_quat_q30(&f->u.rq));
    }
}

static uint32_t filter_flags(const FilterObject *f)
{
    switch (f->kind) {
    case K_MADGWICK_F32: return imuq_madgwick_get_flags_f32(&f->u.mf);
    case K_MADGWICK_Q30: return imuq_madgwick_get_flags_q30(&f->u.mq);
    case K_ROBUST_F32: return imuq_robust_get_flags_f32(&f->u.rf);
    default: return imuq_robust_get_flags_q30(&f->u.rq);
    }
}

static imuq_status_t filter_init(FilterObject *f)
{
    switch (f->kind) {
    case K_MADGWICK_F32: return imuq_madgwick_init_f32(&f->u.mf, &f->cfg.mf);
    case K_MADGWICK_Q30: return imuq_madgwick_init_q30(&f->u.mq, &f->cfg.mq);
    case K_ROBUST_F32: {
        const imuq_status_t st = imuq_robust_params_init_f32(&f->par.rf, &f->cfg.rf);
        return st != IMUQ_OK ? st : imuq_robust_init_f32(&f->u.rf, &f->par.rf);
    }
    default: {
        const imuq_status_t st = imuq_robust_params_init_q30(&f->par.rq, &f->cfg.rq);
        return st != IMUQ_OK ? st : imuq_robust_init_q30(&f->u.rq, &f->par.rq);
    }
    }
}

static int Filter_init(FilterObject *self, PyObject *args, PyObject *kwds)
{
    int kind;
    const field_t *fields;
    imuq_status_t st;
    if (!PyArg_ParseTuple(args, "i", &kind)) {
        return -1;
    }
    if (kind < 0 || kind >= K_COUNT) {
        PyErr_SetString(PyExc_ValueError, "unknown filter kind");
        return -1;
    }
    self->kind = kind;
    fields = kind_fields(kind);
    memcpy(&self->cfg, kind_default(kind), kind_config_size(kind));
    if (kwds != NULL) {
        PyObject *key;
        PyObject *value;
        Py_ssize_t pos = 0;
        while (PyDict_Next(kwds, &pos, &key, &value)) {
            const char *name = PyUnicode_AsUTF8(key);
            const field_t *fl;
            if (name == NULL) {
                return -1;
            }
            for (fl = fields; fl->name != NULL; ++fl) {
                if (strcmp(fl->name, name) == 0 &&
                    (kind_fixed(kind) ? fl->q30 : fl->f32) != FMT_NONE) {
                    break;
                }
            }
            if (fl->name == NULL) {
                PyErr_Format(PyExc_TypeError, "unknown configuration keyword '%s'", name);
                return -1;
            }
            if (field_set(fl, kind_fixed(kind), (unsigned char *)&self->cfg, value) != 0) {
                return -1;
            }
        }
    }
    st = filter_init(self);
    if (st != IMUQ_OK) {
        (void)raise_status(st, -1, "the library refused the configuration (%s): a value is outside the range "
                           "documented for its config field (include/imuq/*.h)",
                           imuq_status_str(st));
        return -1;
    }
    return 0;
}

/* A sequence of 3 numbers into out; 0, or -1 with ImuqError(IMUQ_ERR_LENGTH) or TypeError. */
static int parse_vec3(PyObject *o, const char *what, float out[3])
{
    PyObject *seq = PySequence_Fast(o, "");
    Py_ssize_t i;
    if (seq == NULL) {
        PyErr_Clear();
        PyErr_Format(PyExc_TypeError, "%s must be a sequence of 3 numbers", what);
        return -1;
    }
    if (PySequence_Fast_GET_SIZE(seq) != 3) {
        Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
        Py_DECREF(seq);
        (void)raise_status(IMUQ_ERR_LENGTH, -1, "%s has %zd components, not 3", what, n);
        return -1;
    }
    for (i = 0; i < 3; ++i) {
        const double d = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, i));
        if (d == -1.0 && PyErr_Occurred()) {
            Py_DECREF(seq);
            PyErr_Clear();
            PyErr_Format(PyExc_TypeError, "%s must be a sequence of 3 numbers", what);
            return -1;
        }
        out[i] = (float)d;
    }
    Py_DECREF(seq);
    return 0;
}

static PyObject *quat_tuple(imuq_quat_f32_t q)
{
    return Py_BuildValue("(dddd)", (double)q.w, (double)q.x, (double)q.y, (double)q.z);
}

/* update(gyr, acc, mag, dt) -> flags; raises ImuqError on a rejected sample. */
static PyObject *Filter_update(FilterObject *self, PyObject *args)
{
    PyObject *og, *oa, *om;
    double dt;
    float g[3], a[3], m[3];
    imuq_status_t st;
    if (!PyArg_ParseTuple(args, "OOOd", &og, &oa, &om, &dt)) {
        return NULL;
    }
    if (parse_vec3(og, "gyr", g) != 0 || parse_vec3(oa, "acc", a) != 0 ||
        (om != Py_None && parse_vec3(om, "mag", m) != 0)) {
        return NULL;
    }
    st = filter_step(self, g, a, (om == Py_None) ? NULL : m, (float)dt);
    if (st < 0) {
        return raise_status(st, -1, "sample rejected (%s); the filter state is unchanged",
                            imuq_status_str(st));
    }
    return PyLong_FromUnsignedLong((unsigned long)filter_flags(self));
}

/* A writable or read-only C-contiguous buffer of at least `need` items of `size` bytes. */
static int get_buf(PyObject *o, Py_buffer *b, int writable, Py_ssize_t size, Py_ssize_t need,
                   const char *what)
{
    if (PyObject_GetBuffer(o, b, PyBUF_C_CONTIGUOUS | (writable ? PyBUF_WRITABLE : 0)) != 0) {
        return -1;
    }
    if (b->len < size * need) {
        PyBuffer_Release(b);
        (void)raise_status(IMUQ_ERR_LENGTH, -1, "%s: buffer of %zd bytes, %zd needed", what,
                           b->len, size * need);
        return -1;
    }
    return 0;
}

/* One batch sample's bookkeeping: the estimate and flags into row k; returns 1 to stop. */
static int batch_store(imuq_status_t st, imuq_quat_f32_t qk, uint32_t flags, Py_ssize_t k,
                       float *q, uint32_t *fl, int stop, imuq_status_t *first, Py_ssize_t *first_k)
{
    if (st < 0) {
        flags |= IMUQ_ROBUST_FLAG_REJECTED; /* bit 3 in every filter */
        if (*first_k < 0) {
            *first = st;
            *first_k = k;
        }
        if (stop) {
            return 1;
        }
    }
    q[4 * k + 0] = qk.w;
    q[4 * k + 1] = qk.x;
    q[4 * k + 2] = qk.y;
    q[4 * k + 3] = qk.z;
    fl[k] = flags;
    return 0;
}

/* The float filters' loops with the filter chosen once (the per-sample dispatch of
 * filter_step costs about 10 % of a Madgwick update); the fixed ones go through filter_step. */
#define IMUQ_BATCH_LOOP(F, STATE)                                                                  \
    for (k = 0; k < n; ++k) {                                                                      \
        const float dtk = dt[dt_each ? k : 0];                                                     \
        const imuq_status_t st =                                                                   \
            (m == NULL) ? imuq_##F##_update_imu_f32(STATE, v3(g + 3 * k), v3(a + 3 * k), dtk)      \
                        : imuq_##F##_update_marg_f32(STATE, v3(g + 3 * k), v3(a + 3 * k),          \
                                                     v3(m + 3 * k), dtk);                          \
        if (batch_store(st, imuq_##F##_get_quat_f32(STATE), imuq_##F##_get_flags_f32(STATE), k, q, \
                        fl, stop, &first, &first_k)) {                                             \
            break;                                                                                 \
        }                                                                                          \
    }

/* update_batch(n, gyr, acc, mag|None, dt, dt_per_sample, quat_out, flags_out, stop_on_error)
 * -> (samples processed, first status < 0 or 0, its index or -1). Buffers: float32 n x 3,
 * float32 dt (n or 1), float32 n x 4, uint32 n. The loop runs without the GIL. */
static PyObject *Filter_update_batch(FilterObject *self, PyObject *args)
{
    Py_ssize_t n, k;
    PyObject *og, *oa, *om, *odt, *oq, *of;
    int dt_each, stop;
    Py_buffer bg, ba, bm, bdt, bq, bf;
    imuq_status_t first = IMUQ_OK;
    Py_ssize_t first_k = -1;
    if (!PyArg_ParseTuple(args, "nOOOOpOOp", &n, &og, &oa, &om, &odt, &dt_each, &oq, &of, &stop)) {
        return NULL;
    }
    if (n < 0) {
        return raise_status(IMUQ_ERR_LENGTH, -1, "negative sample count");
    }
    if (get_buf(og, &bg, 0, 12, n, "gyr") != 0) {
        return NULL;
    }
    if (get_buf(oa, &ba, 0, 12, n, "acc") != 0) {
        goto fail_a;
    }
    if (om != Py_None && get_buf(om, &bm, 0, 12, n, "mag") != 0) {
        goto fail_m;
    }
    if (get_buf(odt, &bdt, 0, 4, dt_each ? n : 1, "dt") != 0) {
        goto fail_dt;
    }
    if (get_buf(oq, &bq, 1, 16, n, "quat out") != 0) {
        goto fail_q;
    }
    if (get_buf(of, &bf, 1, 4, n, "flags out") != 0) {
        goto fail_f;
    }
    {
        const float *g = bg.buf;
        const float *a = ba.buf;
        const float *m = (om != Py_None) ? (const float *)bm.buf : NULL;
        const float *dt = bdt.buf;
        float *q = bq.buf;
        uint32_t *fl = bf.buf;
        Py_BEGIN_ALLOW_THREADS
        if (self->kind == K_MADGWICK_F32) {
            IMUQ_BATCH_LOOP(madgwick, &self->u.mf)
        } else if (self->kind == K_ROBUST_F32) {
            IMUQ_BATCH_LOOP(robust, &self->u.rf)
        } else {
            for (k = 0; k < n; ++k) {
                const imuq_status_t st = filter_step(self, g + 3 * k, a + 3 * k,
                                                     (m != NULL) ? m + 3 * k : NULL,
                                                     dt[dt_each ? k : 0]);
                if (batch_store(st, filter_quat(self), filter_flags(self), k, q, fl, stop, &first,
                                &first_k)) {
                    break;
                }
            }
        }
        Py_END_ALLOW_THREADS
    }
    PyBuffer_Release(&bf);
    PyBuffer_Release(&bq);
    PyBuffer_Release(&bdt);
    if (om != Py_None) {
        PyBuffer_Release(&bm);
    }
    PyBuffer_Release(&ba);
    PyBuffer_Release(&bg);
    return Py_BuildValue("(nin)", k, (int)first, first_k);
fail_f:
    PyBuffer_Release(&bq);
fail_q:
    PyBuffer_Release(&bdt);
fail_dt:
    if (om != Py_None) {
        PyBuffer_Release(&bm);
    }
fail_m:
    PyBuffer_Release(&ba);
fail_a:
    PyBuffer_Release(&bg);
    return NULL;
}

static PyObject *Filter_reset(FilterObject *self, PyObject *noargs)
{
    imuq_status_t st;
    (void)noargs;
    switch (self->kind) {
    case K_MADGWICK_F32: st = imuq_madgwick_reset_f32(&self->u.mf); break;
    case K_MADGWICK_Q30: st = imuq_madgwick_reset_q30(&self->u.mq); break;
    case K_ROBUST_F32: st = imuq_robust_reset_f32(&self->u.rf); break;
    default: st = imuq_robust_reset_q30(&self->u.rq); break;
    }
    if (st < 0) {
        return raise_status(st, -1, "reset failed (%s)", imuq_status_str(st));
    }
    Py_RETURN_NONE;
}

static PyObject *Filter_quat(FilterObject *self, PyObject *noargs)
{
    (void)noargs;
    return quat_tuple(filter_quat(self));
}

static PyObject *Filter_flags(FilterObject *self, PyObject *noargs)
{
    (void)noargs;
    return PyLong_FromUnsignedLong((unsigned long)filter_flags(self));
}

static PyObject *Filter_rejected(FilterObject *self, PyObject *noargs)
{
    uint32_t r;
    (void)noargs;
    switch (self->kind) {
    case K_MADGWICK_F32: r = imuq_madgwick_get_rejected_f32(&self->u.mf); break;
    case K_MADGWICK_Q30: r = imuq_madgwick_get_rejected_q30(&self->u.mq); break;
    case K_ROBUST_F32: r = imuq_robust_get_rejected_f32(&self->u.rf); break;
    default: r = imuq_robust_get_rejected_q30(&self->u.rq); break;
    }
    return PyLong_FromUnsignedLong((unsigned long)r);
}

static PyObject *Filter_bias(FilterObject *self, PyObject *noargs)
{
    imuq_vec3_f32_t b;
    (void)noargs;
    switch (self->kind) {
    case K_MADGWICK_F32: b = imuq_madgwick_get_bias_f32(&self->u.mf); break;
    case K_MADGWICK_Q30: b = imuq_vec3_q25_to_f32(imuq_madgwick_get_bias_q30(&self->u.mq)); break;
    case K_ROBUST_F32: b = imuq_robust_get_bias_f32(&self->u.rf); break;
    default: b = imuq_vec3_q25_to_f32(imuq_robust_get_bias_q30(&self->u.rq)); break;
    }
    return Py_BuildValue("(ddd)", (double)b.x, (double)b.y, (double)b.z);
}

/* A config struct of filter kind `kind` as a dict of the table's keywords. */
static PyObject *config_dict(int kind, const void *cfg)
{
    const field_t *fl;
    PyObject *d = PyDict_New();
    if (d == NULL) {
        return NULL;
    }
    for (fl = kind_fields(kind); fl->name != NULL; ++fl) {
        PyObject *v;
        if ((kind_fixed(kind) ? fl->q30 : fl->f32) == FMT_NONE) {
            continue;
        }
        v = field_get(fl, kind_fixed(kind), (const unsigned char *)cfg);
        if (v == NULL || PyDict_SetItemString(d, fl->name, v) != 0) {
            Py_XDECREF(v);
            Py_DECREF(d);
            return NULL;
        }
        Py_DECREF(v);
    }
    return d;
}

/* The configuration in effect. */
static PyObject *Filter_config(FilterObject *self, PyObject *noargs)
{
    (void)noargs;
    return config_dict(self->kind, &self->cfg);
}

static PyMethodDef Filter_methods[] = {
    {"update", (PyCFunction)Filter_update, METH_VARARGS, "update(gyr, acc, mag|None, dt) -> flags"},
    {"update_batch", (PyCFunction)Filter_update_batch, METH_VARARGS,
     "update_batch(n, gyr, acc, mag, dt, dt_each, q_out, flags_out, stop) -> (done, status, index)"},
    {"reset", (PyCFunction)Filter_reset, METH_NOARGS, "reset()"},
    {"quat", (PyCFunction)Filter_quat, METH_NOARGS, "quat() -> (w, x, y, z)"},
    {"flags", (PyCFunction)Filter_flags, METH_NOARGS, "flags() -> int"},
    {"rejected", (PyCFunction)Filter_rejected, METH_NOARGS, "rejected() -> int"},
    {"bias", (PyCFunction)Filter_bias, METH_NOARGS, "bias() -> (x, y, z) rad/s"},
    {"config", (PyCFunction)Filter_config, METH_NOARGS, "config() -> dict"},
    {NULL, NULL, 0, NULL}};

static PyTypeObject FilterType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "imuq._imuq.Filter",
    .tp_basicsize = sizeof(FilterObject),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "Filter(kind, **config): one imuq filter state (use imuq.MadgwickFilter etc.)",
    .tp_methods = Filter_methods,
    .tp_init = (initproc)Filter_init,
    .tp_new = PyType_GenericNew,
};

/* default_config(kind) -> dict, read from the library's default object. */
static PyObject *mod_default_config(PyObject *mod, PyObject *args)
{
    int kind;
    (void)mod;
    if (!PyArg_ParseTuple(args, "i", &kind)) {
        return NULL;
    }
    if (kind < 0 || kind >= K_COUNT) {
        PyErr_SetString(PyExc_ValueError, "unknown filter kind");
        return NULL;
    }
    return config_dict(kind, kind_default(kind));
}

/* ---- vectorised quaternion helpers ---------------------------------------------------------
 * quat_op(op, n, out, a[, b[, t]]): element-wise over n items of C-contiguous float32
 * buffers (the Python layer broadcasts). Returns the worst status seen (0 or a negative
 * status, or 1 for gimbal lock) so that quat.py can report it. */
enum {
    OP_MUL = 0, OP_CONJ, OP_NORMALIZE, OP_ROTATE, OP_ROTATE_INV, OP_TO_MATRIX, OP_FROM_MATRIX,
    OP_TO_EULER, OP_FROM_EULER, OP_SLERP, OP_NLERP, OP_INVERSE, OP_COUNT
};
/* item sizes in floats: out, a, b, t */
static const int op_sizes[OP_COUNT][4] = {
    {4, 4, 4, 0}, {4, 4, 0, 0}, {4, 4, 0, 0}, {3, 4, 3, 0}, {3, 4, 3, 0}, {9, 4, 0, 0},
    {4, 9, 0, 0}, {3, 4, 0, 0}, {4, 3, 0, 0}, {4, 4, 4, 1}, {4, 4, 4, 1}, {4, 4, 0, 0}};

static imuq_quat_f32_t q4(const float *p)
{
    imuq_quat_f32_t q;
    q.w = p[0];
    q.x = p[1];
    q.y = p[2];
    q.z = p[3];
    return q;
}

static void put_q(float *p, imuq_quat_f32_t q)
{
    p[0] = q.w;
    p[1] = q.x;
    p[2] = q.y;
    p[3] = q.z;
}

static void put_v(float *p, imuq_vec3_f32_t v)
{
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
}

static imuq_status_t quat_op_one(int op, float *o, const float *a, const float *b, const float *t)
{
    imuq_quat_f32_t q;
    imuq_status_t st = IMUQ_OK;
    switch (op) {
    case OP_MUL: put_q(o, imuq_quat_mul_f32(q4(a), q4(b))); break;
    case OP_CONJ: put_q(o, imuq_quat_conj_f32(q4(a))); break;
    case OP_NORMALIZE: st = imuq_quat_normalize_f32(q4(a), &q); put_q(o, q); break;
    case OP_INVERSE: st = imuq_quat_inverse_f32(q4(a), &q); put_q(o, q); break;
    case OP_ROTATE: put_v(o, imuq_quat_rotate_f32(q4(a), v3(b))); break;
    case OP_ROTATE_INV: put_v(o, imuq_quat_rotate_inv_f32(q4(a), v3(b))); break;
    case OP_TO_MATRIX: {
        const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(a));
        memcpy(o, m.m, sizeof m.m);
        break;
    }
    case OP_FROM_MATRIX: {
        imuq_mat3_f32_t m;
        memcpy(m.m, a, sizeof m.m);
        st = imuq_quat_from_mat3_f32(&m, &q);
        put_q(o, q);
        break;
    }
    case OP_TO_EULER: {
        imuq_euler_f32_t e;
        st = imuq_quat_to_euler_f32(q4(a), &e);
        o[0] = e.roll;
        o[1] = e.pitch;
        o[2] = e.yaw;
        break;
    }
    case OP_FROM_EULER: {
        imuq_euler_f32_t e;
        e.roll = a[0];
        e.pitch = a[1];
        e.yaw = a[2];
        put_q(o, imuq_quat_from_euler_f32(e));
        if (!all_finite(a, 3)) {
            st = IMUQ_ERR_NOT_FINITE;
        }
        break;
    }
    case OP_SLERP: st = imuq_quat_slerp_f32(q4(a), q4(b), t[0], &q); put_q(o, q); break;
    default: st = imuq_quat_nlerp_f32(q4(a), q4(b), t[0], &q); put_q(o, q); break;
    }
    return st;
}

static PyObject *mod_quat_op(PyObject *mod, PyObject *args)
{
    int op;
    Py_ssize_t n, k;
    PyObject *oo, *oa, *ob = Py_None, *ot = Py_None;
    Py_buffer bo, ba, bb, bt;
    int worst = 0;
    Py_ssize_t worst_k = -1;
    (void)mod;
    if (!PyArg_ParseTuple(args, "inOO|OO", &op, &n, &oo, &oa, &ob, &ot)) {
        return NULL;
    }
    if (op < 0 || op >= OP_COUNT || n < 0) {
        PyErr_SetString(PyExc_ValueError, "bad quat_op arguments");
        return NULL;
    }
    if ((op_sizes[op][2] != 0 && ob == Py_None) || (op_sizes[op][3] != 0 && ot == Py_None)) {
        PyErr_SetString(PyExc_TypeError, "missing operand");
        return NULL;
    }
    if (get_buf(oo, &bo, 1, 4 * op_sizes[op][0], n, "out") != 0) {
        return NULL;
    }
    if (get_buf(oa, &ba, 0, 4 * op_sizes[op][1], n, "a") != 0) {
        PyBuffer_Release(&bo);
        return NULL;
    }
    if (op_sizes[op][2] != 0 && get_buf(ob, &bb, 0, 4 * op_sizes[op][2], n, "b") != 0) {
        PyBuffer_Release(&ba);
        PyBuffer_Release(&bo);
        return NULL;
    }
    if (op_sizes[op][3] != 0 && get_buf(ot, &bt, 0, 4, n, "t") != 0) {
        PyBuffer_Release(&bb);
        PyBuffer_Release(&ba);
        PyBuffer_Release(&bo);
        return NULL;
    }
    {
        float *o = bo.buf;
        const float *a = ba.buf;
        const float *b = (op_sizes[op][2] != 0) ? (const float *)bb.buf : NULL;
        const float *t = (op_sizes[op][3] != 0) ? (const float *)bt.buf : NULL;
        const int so = op_sizes[op][0], sa = op_sizes[op][1], sb = op_sizes[op][2];
        Py_BEGIN_ALLOW_THREADS
        for (k = 0; k < n; ++k) {
            const imuq_status_t st = quat_op_one(op, o + so * k, a + sa * k,
                                                 (b != NULL) ? b + sb * k : NULL,
                                                 (t != NULL) ? t + k : NULL);
            /* an error outranks an informational status */
            if (st != IMUQ_OK && worst_k < 0) {
                worst = (int)st;
                worst_k = k;
            } else if (st < 0 && worst > 0) {
                worst = (int)st;
                worst_k = k;
            }
        }
        Py_END_ALLOW_THREADS
    }
    if (op_sizes[op][3] != 0) {
        PyBuffer_Release(&bt);
    }
    if (op_sizes[op][2] != 0) {
        PyBuffer_Release(&bb);
    }
    PyBuffer_Release(&ba);
    PyBuffer_Release(&bo);
    return Py_BuildValue("(in)", worst, worst_k);
}

/* ---- CAN codec ------------------------------------------------------------------------- */
static int dict_float(PyObject *d, const char *key, Py_ssize_t idx, float *out)
{
    PyObject *v = PyDict_GetItemString(d, key); /* borrowed */
    double x;
    if (v == NULL) {
        return 0; /* absent: keep the zero value */
    }
    if (idx >= 0) {
        PyObject *seq = PySequence_Fast(v, "");
        if (seq == NULL || PySequence_Fast_GET_SIZE(seq) <= idx) {
            Py_XDECREF(seq);
            PyErr_Clear();
            PyErr_Format(PyExc_TypeError, "values['%s'] has too few components", key);
            return -1;
        }
        x = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, idx));
        Py_DECREF(seq);
    } else {
        x = PyFloat_AsDouble(v);
    }
    if (x == -1.0 && PyErr_Occurred()) {
        return -1;
    }
    *out = (float)x;
    return 0;
}

static int dict_u32(PyObject *d, const char *key, uint32_t *out)
{
    PyObject *v = PyDict_GetItemString(d, key);
    unsigned long x;
    if (v == NULL) {
        return 0;
    }
    x = PyLong_AsUnsignedLong(v);
    if (PyErr_Occurred()) {
        return -1;
    }
    if (x > 0xFFFFFFFFul) {
        PyErr_Format(PyExc_OverflowError, "values['%s'] does not fit 32 bits", key);
        return -1;
    }
    *out = (uint32_t)x;
    return 0;
}

/* can_encode(msg, values: dict, counter, node, base_id, extended) -> (id, data, fd, status) */
static PyObject *mod_can_encode(PyObject *mod, PyObject *args)
{
    int msg, counter, node, extended;
    unsigned long base;
    PyObject *d;
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_addr_t addr;
    imuq_can_frame_t fr;
    imuq_status_t st;
    (void)mod;
    if (!PyArg_ParseTuple(args, "iO!iikp", &msg, &PyDict_Type, &d, &counter, &node, &base,
                          &extended)) {
        return NULL;
    }
    if (dict_float(d, "quat", 0, &v.quat.w) || dict_float(d, "quat", 1, &v.quat.x) ||
        dict_float(d, "quat", 2, &v.quat.y) || dict_float(d, "quat", 3, &v.quat.z) ||
        dict_float(d, "euler", 0, &v.euler.roll) || dict_float(d, "euler", 1, &v.euler.pitch) ||
        dict_float(d, "euler", 2, &v.euler.yaw) || dict_float(d, "gyr_rad_s", 0, &v.gyr_rad_s.x) ||
        dict_float(d, "gyr_rad_s", 1, &v.gyr_rad_s.y) ||
        dict_float(d, "gyr_rad_s", 2, &v.gyr_rad_s.z) ||
        dict_float(d, "acc_m_s2", 0, &v.acc_m_s2.x) || dict_float(d, "acc_m_s2", 1, &v.acc_m_s2.y) ||
        dict_float(d, "acc_m_s2", 2, &v.acc_m_s2.z) || dict_u32(d, "flags", &v.flags) ||
        dict_u32(d, "rejected_samples", &v.rejected_samples) || dict_u32(d, "errors", &v.errors) ||
        dict_u32(d, "sample_count", &v.sample_count) ||
        dict_u32(d, "timestamp_us", &v.timestamp_us)) {
        return NULL;
    }
    if (msg < 0 || msg >= (int)IMUQ_CAN_MSG_COUNT) {
        return raise_status(IMUQ_ERR_UNKNOWN_ID, -1, "unknown message %d", msg);
    }
    if (node < 0 || node > (int)IMUQ_CAN_MAX_NODE || counter < 0 || counter > 255 ||
        base > 0x1FFFFFFFul) {
        return raise_status(IMUQ_ERR_RANGE, -1, "node must be 0..15, counter 0..255, base_id 29 bits");
    }
    addr.base_id = (uint32_t)base;
    addr.extended = extended != 0;
    addr.node_id = (uint8_t)node;
    st = imuq_can_encode(&addr, (imuq_can_msg_t)msg, (uint8_t)counter, &v, &fr);
    if (st < 0) {
        return raise_status(st, -1, "encode failed (%s)", imuq_status_str(st));
    }
    return Py_BuildValue("(ky#ii)", (unsigned long)fr.id, (const char *)fr.data, (Py_ssize_t)fr.len,
                         (int)fr.fd, (int)st);
}

typedef struct {
    PyObject_HEAD
    imuq_can_rx_t rx;
} DecoderObject;

static int Decoder_init(DecoderObject *self, PyObject *args, PyObject *kwds)
{
    static char *kw[] = {"base_id", "extended", "node_mask", NULL};
    unsigned long base = IMUQ_CAN_DEFAULT_BASE_ID;
    int extended = 0;
    unsigned long mask = 0xFFFFul;
    imuq_can_rx_config_t cfg;
    imuq_status_t st;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "|kpk", kw, &base, &extended, &mask)) {
        return -1;
    }
    if (base > 0x1FFFFFFFul || mask > 0xFFFFul) {
        (void)raise_status(IMUQ_ERR_CONFIG, -1, "base_id must fit 29 bits and node_mask 16 bits");
        return -1;
    }
    cfg.base_id = (uint32_t)base;
    cfg.extended = extended != 0;
    cfg.node_mask = (uint16_t)mask;
    st = imuq_can_rx_init(&self->rx, &cfg);
    if (st != IMUQ_OK) {
        (void)raise_status(st, -1, "decoder configuration refused (%s)", imuq_status_str(st));
        return -1;
    }
    return 0;
}

/* decode(id, data, fd, extended) -> (status, msg, node, counter, lost, repeated, values) */
static PyObject *Decoder_decode(DecoderObject *self, PyObject *args)
{
    unsigned long id;
    Py_buffer data;
    int fd, extended;
    imuq_can_frame_t fr;
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    imuq_status_t st;
    PyObject *vals;
    if (!PyArg_ParseTuple(args, "ky*pp", &id, &data, &fd, &extended)) {
        return NULL;
    }
    memset(&fr, 0, sizeof fr);
    if (data.len > (Py_ssize_t)IMUQ_CAN_MAX_DLEN || id > 0x1FFFFFFFul) {
        PyBuffer_Release(&data);
        return raise_status(IMUQ_ERR_LENGTH, -1, "a CAN payload has at most 64 bytes, an id 29 bits");
    }
    fr.id = (uint32_t)id;
    fr.fd = fd != 0;
    fr.extended = extended != 0;
    fr.len = (uint8_t)data.len;
    memcpy(fr.data, data.buf, (size_t)data.len);
    PyBuffer_Release(&data);
    st = imuq_can_rx_decode(&self->rx, &fr, &v, &r);
    vals = Py_BuildValue(
        "{s(dddd)s(ddd)s(ddd)s(ddd)sksksksksks(dddd)}", "quat", (double)v.quat.w, (double)v.quat.x,
        (double)v.quat.y, (double)v.quat.z, "euler", (double)v.euler.roll, (double)v.euler.pitch,
        (double)v.euler.yaw, "gyr_rad_s", (double)v.gyr_rad_s.x, (double)v.gyr_rad_s.y,
        (double)v.gyr_rad_s.z, "acc_m_s2", (double)v.acc_m_s2.x, (double)v.acc_m_s2.y,
        (double)v.acc_m_s2.z, "flags", (unsigned long)v.flags, "rejected_samples",
        (unsigned long)v.rejected_samples, "errors", (unsigned long)v.errors, "sample_count",
        (unsigned long)v.sample_count, "timestamp_us", (unsigned long)v.timestamp_us, "quat_wire",
        (double)r.quat_wire.w, (double)r.quat_wire.x, (double)r.quat_wire.y, (double)r.quat_wire.z);
    if (vals == NULL) {
        return NULL;
    }
    return Py_BuildValue("(iiiikiN)", (int)st, (int)r.msg, (int)r.node_id, (int)r.counter,
                         (unsigned long)r.lost, (int)r.repeated, vals);
}

static PyMethodDef Decoder_methods[] = {
    {"decode", (PyCFunction)Decoder_decode, METH_VARARGS,
     "decode(id, data, fd, extended) -> (status, msg, node, counter, lost, repeated, values)"},
    {NULL, NULL, 0, NULL}};

static PyTypeObject DecoderType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "imuq._imuq.Decoder",
    .tp_basicsize = sizeof(DecoderObject),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "Decoder(base_id=0x100, extended=False, node_mask=0xFFFF): CAN receive state",
    .tp_methods = Decoder_methods,
    .tp_init = (initproc)Decoder_init,
    .tp_new = PyType_GenericNew,
};

static PyObject *mod_status_name(PyObject *mod, PyObject *args)
{
    int st;
    (void)mod;
    if (!PyArg_ParseTuple(args, "i", &st)) {
        return NULL;
    }
    return PyUnicode_FromString(imuq_status_str((imuq_status_t)st));
}

static PyMethodDef module_methods[] = {
    {"default_config", mod_default_config, METH_VARARGS, "default_config(kind) -> dict"},
    {"quat_op", mod_quat_op, METH_VARARGS, "quat_op(op, n, out, a[, b[, t]]) -> (status, index)"},
    {"can_encode", mod_can_encode, METH_VARARGS,
     "can_encode(msg, values, counter, node, base_id, extended) -> (id, data, fd, status)"},
    {"status_name", mod_status_name, METH_VARARGS, "status_name(status) -> str"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "imuq._imuq",
                                        "CPython extension over the imuq C library.", -1,
                                        module_methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__imuq(void);
PyMODINIT_FUNC PyInit__imuq(void)
{
    PyObject *m;
    static const struct {
        const char *name;
        long value;
    } consts[] = {
        {"KIND_MADGWICK_F32", K_MADGWICK_F32}, {"KIND_MADGWICK_Q30", K_MADGWICK_Q30},
        {"KIND_ROBUST_F32", K_ROBUST_F32}, {"KIND_ROBUST_Q30", K_ROBUST_Q30},
        {"OP_MUL", OP_MUL}, {"OP_CONJ", OP_CONJ}, {"OP_NORMALIZE", OP_NORMALIZE},
        {"OP_ROTATE", OP_ROTATE}, {"OP_ROTATE_INV", OP_ROTATE_INV},
        {"OP_TO_MATRIX", OP_TO_MATRIX}, {"OP_FROM_MATRIX", OP_FROM_MATRIX},
        {"OP_TO_EULER", OP_TO_EULER}, {"OP_FROM_EULER", OP_FROM_EULER}, {"OP_SLERP", OP_SLERP},
        {"OP_NLERP", OP_NLERP}, {"OP_INVERSE", OP_INVERSE},
        {"FLAG_INITIALISED", (long)IMUQ_ROBUST_FLAG_INITIALISED},
        {"FLAG_GYRO_ONLY", (long)IMUQ_ROBUST_FLAG_GYRO_ONLY},
        {"FLAG_IMU_ONLY", (long)IMUQ_ROBUST_FLAG_IMU_ONLY},
        {"FLAG_REJECTED", (long)IMUQ_ROBUST_FLAG_REJECTED},
        {"FLAG_AT_REST", (long)IMUQ_ROBUST_FLAG_AT_REST},
        {"FLAG_BIAS_LEARNING", (long)IMUQ_ROBUST_FLAG_BIAS_LEARNING},
        {"FLAG_ACC_GATED", (long)IMUQ_ROBUST_FLAG_ACC_GATED},
        {"FLAG_MAG_REJECTED", (long)IMUQ_ROBUST_FLAG_MAG_REJECTED},
        {"FLAG_MAG_NEW_FIELD", (long)IMUQ_ROBUST_FLAG_MAG_NEW_FIELD},
        {"CAN_MSG_COUNT", (long)IMUQ_CAN_MSG_COUNT},
        {"CAN_DEFAULT_BASE_ID", (long)IMUQ_CAN_DEFAULT_BASE_ID},
    };
    size_t i;
    if (PyType_Ready(&FilterType) < 0 || PyType_Ready(&DecoderType) < 0) {
        return NULL;
    }
    m = PyModule_Create(&module_def);
    if (m == NULL) {
        return NULL;
    }
    ImuqError = PyErr_NewExceptionWithDoc(
        "imuq.ImuqError",
        "An imuq library status below zero. Attributes: status (int), name (the library's "
        "status name, e.g. 'IMUQ_ERR_NOT_FINITE'), index (sample index or None).",
        PyExc_ValueError, NULL);
    if (ImuqError == NULL || PyModule_AddObject(m, "ImuqError", ImuqError) != 0) {
        Py_XDECREF(ImuqError);
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(ImuqError); /* the module owns one reference, the static pointer another */
    Py_INCREF(&FilterType);
    Py_INCREF(&DecoderType);
    if (PyModule_AddObject(m, "Filter", (PyObject *)&FilterType) != 0 ||
        PyModule_AddObject(m, "Decoder", (PyObject *)&DecoderType) != 0) {
        Py_DECREF(m);
        return NULL;
    }
    for (i = 0; i < sizeof consts / sizeof consts[0]; ++i) {
        if (PyModule_AddIntConstant(m, consts[i].name, consts[i].value) != 0) {
            Py_DECREF(m);
            return NULL;
        }
    }
    for (i = 0; i < (size_t)IMUQ_CAN_MSG_COUNT; ++i) {
        char key[32];
        (void)PyOS_snprintf(key, sizeof key, "CAN_MSG_NAME_%u", (unsigned)i);
        if (PyModule_AddStringConstant(m, key, imuq_can_msg_name((imuq_can_msg_t)i)) != 0) {
            Py_DECREF(m);
            return NULL;
        }
    }
    return m;
}
