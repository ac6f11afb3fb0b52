/* The per-sub-step force laws of sim.world, compiled (docs/platform.md, compiled force
 * kernel).
 *
 * Two types:
 *   Profile  the ramp profile's segments and the constant-time nearest-point search of
 *            sim.terrain.Terrain.nearest_point;
 *   Forces   one run's force state: the slewed element per corner, the tyre bristles, the
 *            aerodynamic impulse; per 1 ms sub-step it turns PyBullet's joint, link and base
 *            states into the joint efforts, the tyre forces and the aerodynamic force.
 *
 * Every law is the one of sim.physics.forces.ForceLaws (the readable Python form) with the
 * same floating-point operations in the same order, so a run is bit-identical with either
 * (tests/sim/test_native.py).  Compile without floating-point contraction
 * (-ffp-contract=off): a fused multiply-add would round differently from Python.
 * The quaternion-to-matrix map is Bullet's btMatrix3x3::setRotation (double precision),
 * the map pybullet.getMatrixFromQuaternion applies, checked bit for bit by the same test.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>

#ifndef SOURCE_SHA256
#error "build with -DSOURCE_SHA256=\"<sha256 of this file>\" (python -m sim.native.build)"
#endif

#define REACH_M 1.0          /* the search is exact within this distance of the surface */
#define MAX_CANDIDATES 64

/* ----------------------------------------------------------------------------------- */
/* Profile                                                                               */

typedef struct {
    double x0, z0, dx, dz, inv_len2;
} Segment;

typedef struct {           /* a polyline of facets on a circle: vertex k at angle a0 + k da */
    Py_ssize_t first, count;
    double cx, cz, radius, sx, sz, a0, da;
} Arc;

typedef struct {
    PyObject_HEAD
    Segment *seg;
    Py_ssize_t n;
    Py_ssize_t singles[8];
    int n_singles;
    Arc arcs[2];
    int n_arcs;
    Py_ssize_t strip_first, strip_count;   /* uniformly spaced in x (the washboard) */
    double strip_x0, strip_step;
    double x_lo, x_hi;                     /* outside: the plane z = 0 */
    int flat;
} Profile;

static void Profile_dealloc(Profile *self) {
    PyMem_Free(self->seg);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int as_double(PyObject *o, double *out) {
    *out = PyFloat_AsDouble(o);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

/* Profile(segments, singles, arcs, strip, x_lo, x_hi)
 *   segments: sequence of (x0, z0, dx, dz, 1/length^2) in profile order (empty: flat);
 *   singles:  indices that are always candidates;
 *   arcs:     sequence of (first, count, cx, cz, radius, sx, sz, a0, da): facets first ..
 *             first+count-1, vertex k at angle a0 + k da where the angle of (x, z) is
 *             atan2(sx (x - cx), sz (z - cz));
 *   strip:    None or (first, count, x0, step): facet k spans x0 + k step .. + step. */
static int Profile_init(Profile *self, PyObject *args, PyObject *kwds) {
    static char *kw[] = {"segments", "singles", "arcs", "strip", "x_lo", "x_hi", NULL};
    PyObject *segments, *singles, *arcs, *strip;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "OOOOdd", kw, &segments, &singles, &arcs,
                                     &strip, &self->x_lo, &self->x_hi))
        return -1;
    PyObject *fast = PySequence_Fast(segments, "segments must be a sequence");
    if (!fast) return -1;
    self->n = PySequence_Fast_GET_SIZE(fast);
    self->flat = self->n == 0;
    PyMem_Free(self->seg);
    self->seg = PyMem_Calloc(self->n ? self->n : 1, sizeof(Segment));
    if (!self->seg) { Py_DECREF(fast); PyErr_NoMemory(); return -1; }
    for (Py_ssize_t i = 0; i < self->n; i++) {
        Segment *s = &self->seg[i];
        if (!PyArg_ParseTuple(PySequence_Fast_GET_ITEM(fast, i), "ddddd;segment: 5 numbers",
                              &s->x0, &s->z0, &s->dx, &s->dz, &s->inv_len2)) {
            Py_DECREF(fast);
            return -1;
        }
    }
    Py_DECREF(fast);
    fast = PySequence_Fast(singles, "singles must be a sequence");
    if (!fast) return -1;
    self->n_singles = (int)PySequence_Fast_GET_SIZE(fast);
    if (self->n_singles > 8) {
        Py_DECREF(fast);
        PyErr_SetString(PyExc_ValueError, "at most 8 single segments");
        return -1;
    }
    for (int i = 0; i < self->n_singles; i++) {
        self->singles[i] = PyLong_AsSsize_t(PySequence_Fast_GET_ITEM(fast, i));
        if (self->singles[i] < 0 || self->singles[i] >= self->n) {
            Py_DECREF(fast);
            if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "single index out of range");
            return -1;
        }
    }
    Py_DECREF(fast);
    fast = PySequence_Fast(arcs, "arcs must be a sequence");
    if (!fast) return -1;
    self->n_arcs = (int)PySequence_Fast_GET_SIZE(fast);
    if (self->n_arcs > 2) {
        Py_DECREF(fast);
        PyErr_SetString(PyExc_ValueError, "at most 2 arcs");
        return -1;
    }
    for (int i = 0; i < self->n_arcs; i++) {
        Arc *a = &self->arcs[i];
        if (!PyArg_ParseTuple(PySequence_Fast_GET_ITEM(fast, i), "nnddddddd;arc: 9 fields",
                              &a->first, &a->count, &a->cx, &a->cz, &a->radius, &a->sx, &a->sz,
                              &a->a0, &a->da)) {
            Py_DECREF(fast);
            return -1;
        }
        if (a->count < 1 || a->first < 0 || a->first + a->count > self->n) {
            Py_DECREF(fast);
            PyErr_SetString(PyExc_ValueError, "arc facets out of range");
            return -1;
        }
    }
    Py_DECREF(fast);
    self->strip_count = 0;
    if (strip != Py_None) {
        if (!PyArg_ParseTuple(strip, "nndd;strip: 4 fields", &self->strip_first,
                              &self->strip_count, &self->strip_x0, &self->strip_step))
            return -1;
        if (self->strip_count < 1 || self->strip_first < 0
            || self->strip_first + self->strip_count > self->n || !(self->strip_step > 0.0)) {
            PyErr_SetString(PyExc_ValueError, "strip facets out of range");
            return -1;
        }
    }
    return 0;
}

typedef struct {
    Py_ssize_t idx[MAX_CANDIDATES];
    int n;
} Candidates;

static void add_range(Candidates *c, Py_ssize_t lo, Py_ssize_t hi, Py_ssize_t first,
                      Py_ssize_t count) {
    if (lo < 0) lo = 0;
    if (hi > count - 1) hi = count - 1;
    for (Py_ssize_t k = lo; k <= hi && c->n < MAX_CANDIDATES; k++) c->idx[c->n++] = first + k;
}

static Py_ssize_t floor_index(double v) {
    if (!(v > -1e9)) return -1000000000;      /* also NaN */
    if (v > 1e9) return 1000000000;
    return (Py_ssize_t)floor(v);
}

/* The segment nearest to (x, z); ties go to the earlier segment in profile order, as a
 * scan of all segments in that order with a strict < would choose. */
static void consider(const Profile *p, Py_ssize_t i, double x, double z, double *best,
                     Py_ssize_t *best_i, double *bx, double *bz) {
    const Segment *s = &p->seg[i];
    double ex = x - s->x0, ez = z - s->z0;
    double t = (ex * s->dx + ez * s->dz) * s->inv_len2;
    t = t < 1.0 ? t : 1.0;
    t = t > 0.0 ? t : 0.0;
    double px = s->x0 + t * s->dx, pz = s->z0 + t * s->dz;
    double ddx = x - px, ddz = z - pz;
    double d2 = ddx * ddx + ddz * ddz;
    if (d2 < *best || (d2 == *best && i < *best_i)) {
        *best = d2;
        *best_i = i;
        *bx = px;
        *bz = pz;
    }
}

static int spans(const Segment *s, double x) {
    double ex = x - s->x0;
    return 0.0 < s->dx && 0.0 <= ex && ex <= s->dx;
}

/* Nearest profile point and signed distance (sim.terrain.Terrain.nearest_point). */
static void profile_nearest(const Profile *p, double x, double z, double *out_px,
                            double *out_pz, double *out_d) {
    if (p->flat || x < p->x_lo || x > p->x_hi) {
        *out_px = x;
        *out_pz = 0.0;
        *out_d = z;
        return;
    }
    /* the side: z >= h(x) on the first segment (in profile order) spanning x */
    Candidates span = {.n = 0};
    for (int i = 0; i < p->n_singles; i++) span.idx[span.n++] = p->singles[i];
    for (int i = 0; i < p->n_arcs; i++) {
        const Arc *a = &p->arcs[i];
        double sn = a->sx * (x - a->cx) / a->radius;
        if (sn < -1.0 || sn > 1.0) continue;
        Py_ssize_t k = floor_index((asin(sn) - a->a0) / a->da);
        add_range(&span, k - 1, k + 1, a->first, a->count);
    }
    if (p->strip_count) {
        Py_ssize_t k = floor_index((x - p->strip_x0) / p->strip_step);
        add_range(&span, k - 1, k + 1, p->strip_first, p->strip_count);
    }
    Py_ssize_t side = -1;
    for (int i = 0; i < span.n; i++) {
        Py_ssize_t j = span.idx[i];
        if ((side < 0 || j < side) && spans(&p->seg[j], x)) side = j;
    }
    int above = 1;                 /* no segment spans x: in the air */
    if (side >= 0) {
        const Segment *s = &p->seg[side];
        above = (z - s->z0) * s->dx >= s->dz * (x - s->x0);
    }
    /* the nearest point: the single segments, the arc facets about the point's angle, the
     * strip facets within the distance found so far */
    double best = INFINITY, bx = x, bz = 0.0;
    Py_ssize_t best_i = p->n;
    for (int i = 0; i < p->n_singles; i++) consider(p, p->singles[i], x, z, &best, &best_i, &bx, &bz);
    for (int i = 0; i < p->n_arcs; i++) {
        const Arc *a = &p->arcs[i];
        Py_ssize_t k = floor_index((atan2(a->sx * (x - a->cx), a->sz * (z - a->cz)) - a->a0) / a->da);
        Candidates c = {.n = 0};
        add_range(&c, k - 1, k + 1, a->first, a->count);
        for (int j = 0; j < c.n; j++) consider(p, c.idx[j], x, z, &best, &best_i, &bx, &bz);
    }
    if (p->strip_count) {
        Py_ssize_t k = floor_index((x - p->strip_x0) / p->strip_step);
        Candidates c = {.n = 0};
        add_range(&c, k - 1, k + 1, p->strip_first, p->strip_count);
        for (int j = 0; j < c.n; j++) consider(p, c.idx[j], x, z, &best, &best_i, &bx, &bz);
        double w = sqrt(best);
        w = w < REACH_M ? w : REACH_M;
        Py_ssize_t lo = floor_index((x - w - p->strip_x0) / p->strip_step) - 1;
        Py_ssize_t hi = floor_index((x + w - p->strip_x0) / p->strip_step) + 1;
        if (lo < 0) lo = 0;
        if (hi > p->strip_count - 1) hi = p->strip_count - 1;
        for (Py_ssize_t j = lo; j <= hi; j++)
            consider(p, p->strip_first + j, x, z, &best, &best_i, &bx, &bz);
    }
    double dist = sqrt(best);
    *out_px = bx;
    *out_pz = bz;
    *out_d = above ? dist : -dist;
}

static PyObject *Profile_nearest_point(Profile *self, PyObject *const *args, Py_ssize_t n) {
    double x, z, px, pz, d;
    if (n != 2) {
        PyErr_SetString(PyExc_TypeError, "nearest_point(x, z)");
        return NULL;
    }
    if (as_double(args[0], &x) || as_double(args[1], &z)) return NULL;
    profile_nearest(self, x, z, &px, &pz, &d);
    return Py_BuildValue("(ddd)", px, pz, d);
}

static PyMethodDef Profile_methods[] = {
    {"nearest_point", (PyCFunction)(void (*)(void))Profile_nearest_point, METH_FASTCALL,
     "nearest_point(x, z) -> (px, pz, signed distance): sim.terrain.Terrain.nearest_point"},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject ProfileType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "dart_s_forces.Profile",
    .tp_basicsize = sizeof(Profile),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Ramp profile segments with the constant-time nearest-point search.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Profile_init,
    .tp_dealloc = (destructor)Profile_dealloc,
    .tp_methods = Profile_methods,
};

/* ----------------------------------------------------------------------------------- */
/* Forces                                                                                */

typedef struct {
    PyObject_HEAD
    Profile *profile;
    /* element and wheel (sim.world.World.step) */
    double dt, du, k, c_comp, c_reb, q_free, bump_on, droop_on, c_stop, d_stop, d_stop_reb,
        rho_l0, m_r, p_prog;
    int motor_on, drag_on, tyre_on, aero_on;
    double peak_torque, peak_power, coulomb, viscous, smoothing;
    /* tyre (sim.physics.tyre) */
    double tk, tk2, tc, t_long, t_lat, t_damp, r_free, mu;
    /* aero (sim.physics.aero) */
    double rho_air, cdax, cday, cdaz, x_cp, total_mass;
    /* state */
    double element[4];
    double slide[4][2];
    int contact[4];
    double deflection[4];
    double aero_dvz;
    /* the world (bind): PyBullet's functions and their fixed arguments */
    PyObject *get_joint_states, *set_motors, *get_link_states, *apply_force, *get_base_pose,
        *get_base_velocity, *step_simulation;
    PyObject *args_joints, *args_motors, *args_wheels, *args_base, *args_none;
    PyObject *kw_client, *kw_motors, *kw_links, *body, *wheel_ids[4], *world_frame, *base_link;
} Forces;

static void Forces_unbind(Forces *self) {
    Py_CLEAR(self->get_joint_states); Py_CLEAR(self->set_motors); Py_CLEAR(self->get_link_states);
    Py_CLEAR(self->apply_force); Py_CLEAR(self->get_base_pose); Py_CLEAR(self->get_base_velocity);
    Py_CLEAR(self->step_simulation); Py_CLEAR(self->args_joints); Py_CLEAR(self->args_motors);
    Py_CLEAR(self->args_wheels); Py_CLEAR(self->args_base); Py_CLEAR(self->args_none);
    Py_CLEAR(self->kw_client); Py_CLEAR(self->kw_motors); Py_CLEAR(self->kw_links);
    Py_CLEAR(self->body); Py_CLEAR(self->world_frame); Py_CLEAR(self->base_link);
    for (int i = 0; i < 4; i++) Py_CLEAR(self->wheel_ids[i]);
}

static void Forces_dealloc(Forces *self) {
    Forces_unbind(self);
    Py_XDECREF(self->profile);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int Forces_init(Forces *self, PyObject *args, PyObject *kwds) {
    static char *kw[] = {
        "profile", "dt", "slew_per_s", "spring_rate", "damper_compression", "damper_rebound",
        "free_extension", "bump_on", "droop_on", "stop_coeff", "stop_damping_per_zone",
        "stop_rebound_damping_per_zone", "offset_scale", "motion_ratio", "progressive_coeff",
        "motor_on", "peak_torque", "peak_power",
        "drag_on", "coulomb", "viscous", "smoothing",
        "tyre_on", "tyre_k", "tyre_k2", "tyre_c", "tyre_k_long", "tyre_k_lat", "tyre_c_t",
        "free_radius", "mu",
        "aero_on", "air_density", "cda_x", "cda_y", "cda_z", "x_cp", "total_mass", NULL};
    PyObject *profile;
    double slew;
    if (!PyArg_ParseTupleAndKeywords(
            args, kwds, "O!$" "dddddddddddddd" "pdd" "pddd" "pdddddddd" "pdddddd", kw, &ProfileType, &profile,
            &self->dt, &slew, &self->k, &self->c_comp, &self->c_reb, &self->q_free,
            &self->bump_on, &self->droop_on, &self->c_stop, &self->d_stop, &self->d_stop_reb,
            &self->rho_l0, &self->m_r, &self->p_prog, &self->motor_on, &self->peak_torque,
            &self->peak_power, &self->drag_on, &self->coulomb, &self->viscous, &self->smoothing,
            &self->tyre_on, &self->tk, &self->tk2, &self->tc, &self->t_long, &self->t_lat,
            &self->t_damp, &self->r_free, &self->mu, &self->aero_on, &self->rho_air,
            &self->cdax, &self->cday, &self->cdaz, &self->x_cp, &self->total_mass))
        return -1;
    Py_INCREF(profile);
    Py_XSETREF(self->profile, (Profile *)profile);
    self->du = slew * self->dt;
    for (int i = 0; i < 4; i++) {
        self->element[i] = 0.0;
        self->slide[i][0] = self->slide[i][1] = 0.0;
        self->contact[i] = 0;
        self->deflection[i] = 0.0;
    }
    self->aero_dvz = 0.0;
    return 0;
}

static int read_doubles(PyObject *seq, double *out, Py_ssize_t n, const char *what) {
    PyObject *fast = PySequence_Fast(seq, what);
    if (!fast) return -1;
    if (PySequence_Fast_GET_SIZE(fast) != n) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd values", what, n);
        Py_DECREF(fast);
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        if (as_double(PySequence_Fast_GET_ITEM(fast, i), &out[i])) {
            Py_DECREF(fast);
            return -1;
        }
    }
    Py_DECREF(fast);
    return 0;
}

/* item i of a tuple of tuples, element j, as a double */
static int nested(PyObject *outer, Py_ssize_t i, Py_ssize_t j, double *out) {
    PyObject *inner = PySequence_GetItem(outer, i);
    if (!inner) return -1;
    PyObject *item = PySequence_GetItem(inner, j);
    Py_DECREF(inner);
    if (!item) return -1;
    int rc = as_double(item, out);
    Py_DECREF(item);
    return rc;
}

static double wheel_offset(const Forces *f, double u) {
    return f->rho_l0 * (f->m_r * u + f->p_prog * u * u);
}

/* The 8 joint efforts of one sub-step (4 elements, 4 wheels) from the joint states, the
 * elements first slewed toward u_cmd: sim.physics.forces.ForceLaws.joint_forces.  Element:
 * F = k (q_free + w(u) - q) - c qd + stop, c the rebound rate for qd > 0 and the
 * compression rate otherwise; the bump stop's damping d_stop pen qd uses its rebound rate
 * (d_stop times the stop_rebound_damping fraction) for qd > 0. */
static PyObject *joint_forces(Forces *self, const double u_cmd[4], const double torque[4],
                              PyObject *states) {
    double q[4], qd[4], spin[4];
    for (int i = 0; i < 4; i++) {
        if (nested(states, i, 0, &q[i]) || nested(states, i, 1, &qd[i])
            || nested(states, 4 + i, 1, &spin[i]))
            return NULL;
    }
    PyObject *out = PyList_New(8);
    if (!out) return NULL;
    double du = self->du;
    for (int i = 0; i < 4; i++) {
        double e = u_cmd[i] - self->element[i];
        if (e != 0.0) self->element[i] += e > du ? du : (e < -du ? -du : e);
    }
    for (int i = 0; i < 4; i++) {
        int rebound = qd[i] > 0.0;
        double c = rebound ? self->c_reb : self->c_comp;
        double f = self->k * (self->q_free + wheel_offset(self, self->element[i]) - q[i])
                   - c * qd[i];
        if (q[i] < self->bump_on) {
            double pen = self->bump_on - q[i];
            double d = rebound ? self->d_stop_reb : self->d_stop;
            f += self->c_stop * pen * pen - d * pen * qd[i];
        } else if (q[i] > self->droop_on) {
            double pen = q[i] - self->droop_on;
            f -= self->c_stop * pen * pen;
        }
        PyList_SET_ITEM(out, i, PyFloat_FromDouble(f));
    }
    for (int i = 0; i < 4; i++) {
        double tau = torque[i], w = spin[i];
        if (self->motor_on && !(tau * w <= 0.0)) {
            double bound = self->peak_power / fabs(w);
            bound = bound < self->peak_torque ? bound : self->peak_torque;
            double lo = -bound;
            double m = tau < bound ? tau : bound;
            tau = m > lo ? m : lo;
        }
        if (self->drag_on)
            tau += -(self->coulomb * tanh(w / self->smoothing) + self->viscous * w);
        PyList_SET_ITEM(out, 4 + i, PyFloat_FromDouble(tau));
    }
    return out;
}

/* row-major body -> world rotation of the quaternion (x, y, z, w): Bullet's setRotation */
static void quat_matrix(const double q[4], double m[9]) {
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double d = x * x + y * y + z * z + w * w;
    double s = 2.0 / d;
    double xs = x * s, ys = y * s, zs = z * s;
    double wx = w * xs, wy = w * ys, wz = w * zs;
    double xx = x * xs, xy = x * ys, xz = x * zs;
    double yy = y * ys, yz = y * zs, zz = z * zs;
    m[0] = 1.0 - (yy + zz); m[1] = xy - wz;         m[2] = xz + wy;
    m[3] = xy + wz;         m[4] = 1.0 - (xx + zz); m[5] = yz - wx;
    m[6] = xz - wy;         m[7] = yz + wx;         m[8] = 1.0 - (xx + yy);
}

static int read_vec(PyObject *outer, Py_ssize_t i, double *out, Py_ssize_t n, const char *what) {
    PyObject *inner = PySequence_GetItem(outer, i);
    if (!inner) return -1;
    int rc = read_doubles(inner, out, n, what);
    Py_DECREF(inner);
    return rc;
}

static PyObject *triple(double a, double b, double c) {
    return Py_BuildValue("(ddd)", a, b, c);
}

/* Per wheel None or (force, point), world frame, from the wheel links' states:
 * sim.physics.forces.ForceLaws.tyres (the radial spring-damper and the brush force). */
static PyObject *tyres(Forces *self, PyObject *links) {
    PyObject *out = PyTuple_New(4);
    if (!out) return NULL;
    double r_free = self->r_free;
    for (int i = 0; i < 4; i++) {
        double c[3], orn[4], vel[3], ang[3];
        PyObject *lk = PySequence_GetItem(links, i);
        if (!lk) { Py_DECREF(out); return NULL; }
        int rc = read_vec(lk, 0, c, 3, "link position") || read_vec(lk, 1, orn, 4, "link orientation")
                 || read_vec(lk, 6, vel, 3, "link velocity") || read_vec(lk, 7, ang, 3, "link angular velocity");
        Py_DECREF(lk);
        if (rc) { Py_DECREF(out); return NULL; }
        double px, pz, dist;
        profile_nearest(self->profile, c[0], c[2], &px, &pz, &dist);
        double deflection = r_free - dist;
        self->deflection[i] = deflection > 0.0 ? deflection : 0.0;
        if (deflection <= 0.0) {
            self->contact[i] = 0;
            self->slide[i][0] = self->slide[i][1] = 0.0;
            Py_INCREF(Py_None);
            PyTuple_SET_ITEM(out, i, Py_None);
            continue;
        }
        double ex = c[0] - px, ez = c[2] - pz;
        double norm = sqrt(ex * ex + ez * ez);
        if (norm == 0.0) {
            Py_DECREF(out);
            PyErr_SetString(PyExc_ZeroDivisionError, "wheel centre on the ground profile");
            return NULL;
        }
        double sign = dist >= 0.0 ? 1.0 : -1.0;
        double nx = sign * ex / norm, nz = sign * ez / norm;
        double rate = -(vel[0] * nx + vel[2] * nz);
        double f_n = (self->tk + self->tk2 * deflection) * deflection + self->tc * rate;
        f_n = f_n > 0.0 ? f_n : 0.0;
        self->contact[i] = f_n > 0.0;
        double arm = r_free - deflection;
        double rx = -nx * arm, rz = -nz * arm;
        double vpx = vel[0] + ang[1] * rz;
        double vpy = vel[1] + ang[2] * rx - ang[0] * rz;
        double vpz = vel[2] - ang[1] * rx;
        double m[9];
        quat_matrix(orn, m);
        double ax = m[1], ay = m[4], az = m[7];
        double lx = ay * nz, ly = az * nx - ax * nz, lz = -ay * nx;
        double ln = sqrt(lx * lx + ly * ly + lz * lz);
        lx = lx / ln; ly = ly / ln; lz = lz / ln;
        double tx = -nz * ly, ty = nz * lx - nx * lz, tz = nx * ly;
        double slip[2] = {vpx * lx + vpy * ly + vpz * lz, vpx * tx + vpy * ty + vpz * tz};
        double stiff[2] = {self->t_long, self->t_lat};
        double force[2];
        for (int a = 0; a < 2; a++) {
            self->slide[i][a] += slip[a] * self->dt;
            force[a] = -(stiff[a] * self->slide[i][a] + self->t_damp * slip[a]);
        }
        double limit = self->mu * f_n;
        double mag = sqrt(force[0] * force[0] + force[1] * force[1]);
        if (mag > limit) {
            double scale = limit / mag;
            for (int a = 0; a < 2; a++) {
                force[a] *= scale;
                self->slide[i][a] = -(force[a] + self->t_damp * slip[a]) / stiff[a];
            }
        }
        double f_long = force[0], f_lat = force[1];
        PyObject *fw = triple(f_n * nx + f_long * lx + f_lat * tx, f_long * ly + f_lat * ty,
                              f_n * nz + f_long * lz + f_lat * tz);
        PyObject *at = triple(c[0] + rx, c[1], c[2] + rz);
        PyObject *pair = (fw && at) ? PyTuple_Pack(2, fw, at) : NULL;
        Py_XDECREF(fw);
        Py_XDECREF(at);
        if (!pair) { Py_DECREF(out); return NULL; }
        PyTuple_SET_ITEM(out, i, pair);
    }
    return out;
}

/* (force, point), world frame, from the base pose and velocity: sim.physics.forces.
 * ForceLaws.aero (cross-flow drag at the centre of pressure). */
static PyObject *aero(Forces *self, PyObject *position, PyObject *orientation,
                      PyObject *velocity) {
    double pos[3], q[4], vel[3], r[9];
    if (read_doubles(position, pos, 3, "position") || read_doubles(orientation, q, 4, "orientation")
        || read_doubles(velocity, vel, 3, "velocity"))
        return NULL;
    quat_matrix(q, r);
    double u = r[0] * vel[0] + r[3] * vel[1] + r[6] * vel[2];
    double v = r[1] * vel[0] + r[4] * vel[1] + r[7] * vel[2];
    double w = r[2] * vel[0] + r[5] * vel[1] + r[8] * vel[2];
    double half_rho = 0.5 * self->rho_air;
    double fb0 = -half_rho * self->cdax * u * fabs(u);
    double fb1 = -half_rho * self->cday * v * fabs(v);
    double fb2 = -half_rho * self->cdaz * w * fabs(w);
    double fw0 = r[0] * fb0 + r[1] * fb1 + r[2] * fb2;
    double fw1 = r[3] * fb0 + r[4] * fb1 + r[5] * fb2;
    double fw2 = r[6] * fb0 + r[7] * fb1 + r[8] * fb2;
    double x_cp = self->x_cp;
    self->aero_dvz += fw2 * self->dt / self->total_mass;
    return Py_BuildValue("((ddd)(ddd))", fw0, fw1, fw2, pos[0] + r[0] * x_cp,
                         pos[1] + r[3] * x_cp, pos[2] + r[6] * x_cp);
}

/* bind(pybullet, client, body, joints, wheels): the PyBullet functions step() calls and
 * their fixed arguments (the module's attributes as they are now). */
static PyObject *Forces_bind(Forces *self, PyObject *args, PyObject *kwds) {
    static char *kw[] = {"pybullet", "client", "body", "joints", "wheels", NULL};
    PyObject *pb, *client, *body, *joints, *wheels;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "OOOOO", kw, &pb, &client, &body, &joints,
                                     &wheels))
        return NULL;
    Forces_unbind(self);
    PyObject *torque_control = NULL;
    joints = PySequence_List(joints);
    wheels = PySequence_List(wheels);
    if (!joints || !wheels || PyList_GET_SIZE(joints) != 8 || PyList_GET_SIZE(wheels) != 4) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "8 joints and 4 wheels");
        goto fail;
    }
    if (!(self->get_joint_states = PyObject_GetAttrString(pb, "getJointStates"))
        || !(self->set_motors = PyObject_GetAttrString(pb, "setJointMotorControlArray"))
        || !(self->get_link_states = PyObject_GetAttrString(pb, "getLinkStates"))
        || !(self->apply_force = PyObject_GetAttrString(pb, "applyExternalForce"))
        || !(self->get_base_pose = PyObject_GetAttrString(pb, "getBasePositionAndOrientation"))
        || !(self->get_base_velocity = PyObject_GetAttrString(pb, "getBaseVelocity"))
        || !(self->step_simulation = PyObject_GetAttrString(pb, "stepSimulation"))
        || !(torque_control = PyObject_GetAttrString(pb, "TORQUE_CONTROL"))
        || !(self->world_frame = PyObject_GetAttrString(pb, "WORLD_FRAME")))
        goto fail;
    self->body = Py_NewRef(body);
    self->base_link = PyLong_FromLong(-1);
    for (int i = 0; i < 4; i++) self->wheel_ids[i] = Py_NewRef(PyList_GET_ITEM(wheels, i));
    if (!self->base_link
        || !(self->args_joints = PyTuple_Pack(2, body, joints))
        || !(self->args_motors = PyTuple_Pack(3, body, joints, torque_control))
        || !(self->args_wheels = PyTuple_Pack(2, body, wheels))
        || !(self->args_base = PyTuple_Pack(1, body))
        || !(self->args_none = PyTuple_New(0))
        || !(self->kw_client = Py_BuildValue("{s:O}", "physicsClientId", client))
        || !(self->kw_motors = Py_BuildValue("{s:O,s:O}", "forces", Py_None,
                                             "physicsClientId", client))
        || !(self->kw_links = Py_BuildValue("{s:i,s:i,s:O}", "computeLinkVelocity", 1,
                                            "computeForwardKinematics", 1,
                                            "physicsClientId", client)))
        goto fail;
    Py_DECREF(torque_control);
    Py_DECREF(joints);
    Py_DECREF(wheels);
    Py_RETURN_NONE;
fail:
    Py_XDECREF(torque_control);
    Py_XDECREF(joints);
    Py_XDECREF(wheels);
    Forces_unbind(self);
    return NULL;
}

static PyObject *call(PyObject *fn, PyObject *args, PyObject *kw) {
    return PyObject_Call(fn, args, kw);
}

/* apply (force, point) to link ``link`` in the world frame */
static int push(Forces *self, PyObject *link, PyObject *pair) {
    PyObject *args = PyTuple_Pack(5, self->body, link, PyTuple_GET_ITEM(pair, 0),
                                  PyTuple_GET_ITEM(pair, 1), self->world_frame);
    if (!args) return -1;
    PyObject *r = call(self->apply_force, args, self->kw_client);
    Py_DECREF(args);
    if (!r) return -1;
    Py_DECREF(r);
    return 0;
}

/* step(wheel_torque, u_cmd, substeps): sim.physics.forces.ForceLaws.step, the PyBullet calls
 * of each sub-step in the same order (sim.world.World.step). */
static PyObject *Forces_step(Forces *self, PyObject *const *args, Py_ssize_t n) {
    double u_cmd[4], torque[4];
    if (n != 3) {
        PyErr_SetString(PyExc_TypeError, "step(wheel_torque, u_cmd, substeps)");
        return NULL;
    }
    if (!self->body) {
        PyErr_SetString(PyExc_RuntimeError, "step() before bind()");
        return NULL;
    }
    if (read_doubles(args[0], torque, 4, "wheel_torque") || read_doubles(args[1], u_cmd, 4, "u_cmd"))
        return NULL;
    long substeps = PyLong_AsLong(args[2]);
    if (substeps == -1 && PyErr_Occurred()) return NULL;
    for (long k = 0; k < substeps; k++) {
        PyObject *states = call(self->get_joint_states, self->args_joints, self->kw_client);
        if (!states) return NULL;
        PyObject *efforts = joint_forces(self, u_cmd, torque, states);
        Py_DECREF(states);
        if (!efforts) return NULL;
        int rc = PyDict_SetItemString(self->kw_motors, "forces", efforts);
        Py_DECREF(efforts);
        if (rc) return NULL;
        PyObject *r = call(self->set_motors, self->args_motors, self->kw_motors);
        if (!r) return NULL;
        Py_DECREF(r);
        if (self->tyre_on) {
            PyObject *links = call(self->get_link_states, self->args_wheels, self->kw_links);
            if (!links) return NULL;
            PyObject *applied = tyres(self, links);
            Py_DECREF(links);
            if (!applied) return NULL;
            for (int i = 0; i < 4; i++) {
                PyObject *pair = PyTuple_GET_ITEM(applied, i);
                if (pair != Py_None && push(self, self->wheel_ids[i], pair)) {
                    Py_DECREF(applied);
                    return NULL;
                }
            }
            Py_DECREF(applied);
        }
        if (self->aero_on) {
            PyObject *pose = call(self->get_base_pose, self->args_base, self->kw_client);
            if (!pose) return NULL;
            PyObject *velocity = call(self->get_base_velocity, self->args_base, self->kw_client);
            if (!velocity) { Py_DECREF(pose); return NULL; }
            PyObject *pair = NULL;
            if (PyTuple_Check(pose) && PyTuple_GET_SIZE(pose) == 2 && PyTuple_Check(velocity)
                && PyTuple_GET_SIZE(velocity) == 2)
                pair = aero(self, PyTuple_GET_ITEM(pose, 0), PyTuple_GET_ITEM(pose, 1),
                            PyTuple_GET_ITEM(velocity, 0));
            else
                PyErr_SetString(PyExc_TypeError, "base pose and velocity: pairs expected");
            Py_DECREF(pose);
            Py_DECREF(velocity);
            if (!pair) return NULL;
            rc = push(self, self->base_link, pair);
            Py_DECREF(pair);
            if (rc) return NULL;
        }
        r = call(self->step_simulation, self->args_none, self->kw_client);
        if (!r) return NULL;
        Py_DECREF(r);
    }
    Py_RETURN_NONE;
}

static PyObject *Forces_place(Forces *self, PyObject *Py_UNUSED(ignored)) {
    for (int i = 0; i < 4; i++) self->slide[i][0] = self->slide[i][1] = 0.0;
    self->aero_dvz = 0.0;
    Py_RETURN_NONE;
}

static PyObject *Forces_get_element_u(Forces *self, void *closure) {
    return Py_BuildValue("(dddd)", self->element[0], self->element[1], self->element[2],
                         self->element[3]);
}

static PyObject *Forces_get_tyre_deflection(Forces *self, void *closure) {
    return Py_BuildValue("(dddd)", self->deflection[0], self->deflection[1],
                         self->deflection[2], self->deflection[3]);
}

static PyObject *Forces_get_tyre_contact(Forces *self, void *closure) {
    return Py_BuildValue("(NNNN)", PyBool_FromLong(self->contact[0]),
                         PyBool_FromLong(self->contact[1]), PyBool_FromLong(self->contact[2]),
                         PyBool_FromLong(self->contact[3]));
}

static PyObject *Forces_get_aero_dvz(Forces *self, void *closure) {
    return PyFloat_FromDouble(self->aero_dvz);
}

static PyGetSetDef Forces_getset[] = {
    {"element_u", (getter)Forces_get_element_u, NULL, "slewed element state per corner", NULL},
    {"tyre_deflection", (getter)Forces_get_tyre_deflection, NULL,
     "radial tyre deflection per wheel at the last sub-step (m, >= 0)", NULL},
    {"tyre_contact", (getter)Forces_get_tyre_contact, NULL,
     "per wheel: the tyre carried load at the last sub-step", NULL},
    {"aero_dvz", (getter)Forces_get_aero_dvz, NULL,
     "aerodynamic vertical impulse per unit total mass since placing (m/s)", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef Forces_methods[] = {
    {"bind", (PyCFunction)(void (*)(void))Forces_bind, METH_VARARGS | METH_KEYWORDS,
     "bind(pybullet, client, body, joints, wheels): the world step() drives"},
    {"step", (PyCFunction)(void (*)(void))Forces_step, METH_FASTCALL,
     "step(wheel_torque, u_cmd, substeps): the sub-steps of one control step"},
    {"place", (PyCFunction)Forces_place, METH_NOARGS,
     "reset the tyre bristles and the aerodynamic impulse (World.place)"},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject ForcesType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "dart_s_forces.Forces",
    .tp_basicsize = sizeof(Forces),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One run's per-sub-step force laws (sim.physics.forces.ForceLaws, compiled).",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Forces_init,
    .tp_dealloc = (destructor)Forces_dealloc,
    .tp_methods = Forces_methods,
    .tp_getset = Forces_getset,
};

static PyObject *matrix_from_quaternion(PyObject *mod, PyObject *arg) {
    double q[4], m[9];
    if (read_doubles(arg, q, 4, "quaternion")) return NULL;
    quat_matrix(q, m);
    return Py_BuildValue("(ddddddddd)", m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}

static PyMethodDef module_methods[] = {
    {"matrix_from_quaternion", matrix_from_quaternion, METH_O,
     "row-major rotation matrix of (x, y, z, w), as pybullet.getMatrixFromQuaternion"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "dart_s_forces",
    "Compiled per-sub-step force laws of the DART-S platform (sim.native).", -1,
    module_methods,
};

PyMODINIT_FUNC PyInit_dart_s_forces(void) {
    if (PyType_Ready(&ProfileType) < 0 || PyType_Ready(&ForcesType) < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m) return NULL;
    Py_INCREF(&ProfileType);
    Py_INCREF(&ForcesType);
    if (PyModule_AddObject(m, "Profile", (PyObject *)&ProfileType) < 0
        || PyModule_AddObject(m, "Forces", (PyObject *)&ForcesType) < 0
        || PyModule_AddStringConstant(m, "SOURCE_SHA256", SOURCE_SHA256) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
