/*
 * libtendon: velocity dexterity of tendon-driven finger mechanisms.
 *
 * Plain C99 API. Every matrix is row-major (NumPy C order): an r x c matrix M
 * is a pointer to r*c doubles with M[i*c + j] the entry of row i, column j.
 * The caller owns every buffer; the library never allocates memory it hands
 * back, never prints, never aborts and keeps no global mutable state, so every
 * function is re-entrant and may be called from several threads at once
 * (the design functions serialise what is not re-entrant on internal mutexes,
 * the only global state: Ipopt solves, as Ipopt 3.11 with MUMPS is not
 * thread-safe, and NLopt's seeded stochastic searches, as NLopt's random
 * generator is process-global).
 *
 * Every function returns a status (TENDON_OK == 0 or a negative
 * tendon_status code) and, when `err` is not NULL, fills it with the code and
 * a message naming the offending quantity, its index and value.
 *
 * Symbols follow the paper (Li, Zhang, Zhang, "Dexterity analysis on
 * manipulating velocities of finger mechanisms"):
 *   m    number of tendons, n number of joints (m >= n + 1),
 *   A    m x n structure matrix, s_dot = A theta_dot            (eq. 1),
 *   J    d x n fingertip velocity Jacobian, v = J theta_dot     (eq. 6),
 *   s_min, s_max  tendon speed limits, s_min <= A theta_dot <= s_max.
 * Units are the caller's: lengths in L, angles in rad, speeds in L/s.
 */
#ifndef TENDON_TENDON_H
#define TENDON_TENDON_H

#if defined(_WIN32) && defined(TENDON_SHARED)
#  if defined(BUILDING_TENDON)
#    define TENDON_API __declspec(dllexport)
#  else
#    define TENDON_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define TENDON_API __attribute__((visibility("default")))
#else
#  define TENDON_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* Status codes: stable values, never renumbered.                           */
/*   -1xx invalid input, -2xx numerical limits, -3xx optimiser, -9xx system */
/* ------------------------------------------------------------------------ */
typedef enum tendon_status {
    TENDON_OK = 0,
    TENDON_E_NULL_ARGUMENT = -101,    /**< a required pointer is NULL */
    TENDON_E_DIMENSION = -102,        /**< a size is out of range or shapes disagree */
    TENDON_E_NOT_FINITE = -103,       /**< an input holds NaN or +-inf */
    TENDON_E_LIMITS = -104,           /**< speed or tension limits inconsistent (s_min >= s_max, 0 outside; t_min >= t_max, t_min < 0) */
    TENDON_E_RANK_DEFICIENT = -105,   /**< A has rank < n */
    TENDON_E_SINGULAR_SUBSET = -106,  /**< the chosen independent tendons are singular */
    TENDON_E_INVALID_ARGUMENT = -107, /**< any other bad argument (index, tolerance, model) */
    TENDON_E_BUFFER_TOO_SMALL = -108, /**< an output capacity is too small; counts say how much */
    TENDON_E_NUMERICAL = -201,        /**< a decomposition failed to converge, a result left the
                                           double range, or no basis of n constraint rows is
                                           conditioned within rank_tol (polytope vertices) */
    TENDON_E_TOO_LARGE = -202,        /**< combinatorial size above settings.max_combinations */
    TENDON_E_OPTIMIZER = -301,        /**< an optimiser (NLopt, Ipopt) failed */
    TENDON_E_OUT_OF_MEMORY = -901,
    TENDON_E_INTERNAL = -902
} tendon_status;

#define TENDON_MESSAGE_SIZE 256

/** Caller-owned error detail. */
typedef struct tendon_error {
    int code;                           /**< same value as the function's return */
    char message[TENDON_MESSAGE_SIZE];  /**< NUL-terminated, empty on success */
} tendon_error;

/** Name of a status code; total over all ints ("unknown status" otherwise). */
TENDON_API const char *tendon_status_string(int code);

/** Library version "major.minor.patch" (static storage). */
TENDON_API const char *tendon_version(void);

/** The versions this library was built with, as "name=version" pairs joined
 *  by ';' in this order: libtendon, eigen (headers), ipopt (headers), nlopt
 *  (the linked library), e.g. "libtendon=0.1.0;eigen=3.4.0;ipopt=3.11.9;nlopt=2.7.1".
 *  Static storage; never NULL. */
TENDON_API const char *tendon_build_info(void);

/* ------------------------------------------------------------------------ */
/* Settings                                                                 */
/* ------------------------------------------------------------------------ */
typedef struct tendon_settings {
    double rank_tol;        /**< singular values below rank_tol * sigma_max count as 0; in [DBL_EPSILON, 1) */
    double vertex_tol;      /**< relative feasibility / coincidence tolerance of vertices; in [DBL_EPSILON, 1) */
    double isotropy_tol;    /**< relative residual at or below which a finger is isotropic; in (0, 1) */
    double max_combinations;/**< cap on enumerated subsets in vertex/facet enumeration */
} tendon_settings;

/** Fill every field of *s with its default. Functions given settings outside
 *  the documented ranges (or NaN/inf) fail with TENDON_E_INVALID_ARGUMENT. */
TENDON_API void tendon_settings_default(tendon_settings *s);

/* ------------------------------------------------------------------------ */
/* Structure matrix (paper section 2)                                       */
/* ------------------------------------------------------------------------ */

/** Bits of tendon_structure_report.reasons: why A cannot fully control the finger. */
#define TENDON_REASON_TOO_FEW_TENDONS 0x01u /**< m < n + 1 */
#define TENDON_REASON_RANK_DEFICIENT  0x02u /**< rank(A) < n */
#define TENDON_REASON_NO_POSITIVE_TENSION 0x04u /**< no t > 0 with A^T t = 0 */
#define TENDON_REASON_NONCONTIGUOUS   0x08u /**< a tendon skips a joint between two it wraps */
#define TENDON_REASON_ZERO_TENDON     0x10u /**< a tendon wraps no joint at all */

typedef struct tendon_structure_report {
    int rank;                 /**< numerical rank of A */
    int has_tension_vector;   /**< 1 when a strictly positive t with A^T t = 0 exists */
    double tension_margin;    /**< max over null vectors t of min(t)/mean(t), in (0,1]; 0 if none */
    int contiguous;           /**< 1 when every row's non-zeros are over consecutive joints */
    int pseudo_triangular;    /**< 1 when m == n+1 and rows can be ordered into eq. (3) */
    int controllable;         /**< all of: m >= n+1, rank n, positive tension, contiguous */
    unsigned reasons;         /**< TENDON_REASON_* bits, 0 when controllable */
    char reason_text[512];    /**< one human-readable reason per line */
} tendon_structure_report;

/**
 * Analyse the validity conditions of A (m x n, row-major).
 * tension (optional, m doubles): the positive null-space tension vector of
 * largest margin, scaled so its smallest entry is 1; all zeros when none exists.
 * The vector maximises min(t) subject to A^T t = 0, sum(t) = 1, solved exactly
 * by enumerating the vertices of that linear programme (right for any m; ties
 * give their mean), or, when they number more than settings.max_combinations,
 * by the simplex (one optimal vertex): never TENDON_E_TOO_LARGE. The rank is
 * that of A with rows and columns scaled by powers of two (exact).
 */
TENDON_API int tendon_structure_analyze(int m, int n, const double *A,
                                        const tendon_settings *settings,
                                        double *tension,
                                        tendon_structure_report *report,
                                        tendon_error *err);

/**
 * Coordination relation (eqs. 4-5): s_dep = B s_ind for n independent tendons.
 * independent_in: n distinct tendon indices (0-based), or NULL to choose the
 * best-conditioned set (largest sigma_min/sigma_max of A_I; first in
 * lexicographic order among ties).
 * independent_out (n ints), dependent_out (m-n ints, ascending) and
 * B ((m-n) x n, row k for tendon dependent_out[k]) are written.
 * Fails with TENDON_E_SINGULAR_SUBSET when the chosen rows are singular.
 */
TENDON_API int tendon_coordination(int m, int n, const double *A,
                                   const int *independent_in,
                                   const tendon_settings *settings,
                                   int *independent_out, int *dependent_out,
                                   double *B, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Kinematics                                                               */
/* ------------------------------------------------------------------------ */
typedef enum tendon_model {
    TENDON_MODEL_PLANAR = 1,  /**< planar serial chain; params = n link lengths; d = 2 */
    TENDON_MODEL_FINGER3 = 2, /**< the paper's 3-DOF finger (eq. 21); params = l1,l2,l3; d = 3 */
    TENDON_MODEL_DH = 3       /**< revolute chain, standard DH rows (a, alpha, d, theta0); d = 3 */
} tendon_model;

typedef struct tendon_kinematics {
    int model;             /**< a tendon_model value */
    int n_joints;          /**< n */
    const double *params;  /**< planar: n lengths; finger3: 3 lengths; DH: n x 4 row-major */
} tendon_kinematics;

/** Task-space dimension d of a model (2 planar, 3 otherwise). */
TENDON_API int tendon_task_dim(const tendon_kinematics *kin, int *d, tendon_error *err);

/** Fingertip velocity Jacobian J (d x n, row-major) at joint angles q [rad]. */
TENDON_API int tendon_jacobian(const tendon_kinematics *kin, const double *q,
                               double *J, tendon_error *err);

/** Fingertip position p (d) at q [rad], in the base frame. */
TENDON_API int tendon_tip_position(const tendon_kinematics *kin, const double *q,
                                   double *p, tendon_error *err);

/** Positions of the joints and the fingertip at q [rad], in the base frame:
 * points ((n+1) x d, row-major), row i (0-based) the origin of joint i+1's
 * axis, row n the fingertip, equal bit for bit to tendon_tip_position's p.
 * Planar: joint 1 at the origin, joint k+1 where link k ends. finger3: the
 * abduction joint at the origin, the flexions at l1 and l1 + link 2 out.
 * DH: joint i turns about z_{i-1} through frame i-1's origin o_{i-1}.
 * Checks and messages as tendon_tip_position. */
TENDON_API int tendon_joint_positions(const tendon_kinematics *kin, const double *q,
                                      double *points, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Velocity manipulability ellipsoid and isotropy (paper section 3)         */
/* ------------------------------------------------------------------------ */
typedef struct tendon_ellipsoid_summary {
    int rank;          /**< number of non-zero semi-axes */
    double volume;     /**< d-volume, 0 when flat */
    double condition;  /**< largest / smallest semi-axis, +inf when flat */
} tendon_ellipsoid_summary;

/**
 * Image of unit tendon-speed norm ||A theta_dot|| <= 1 under v = J theta_dot:
 * { v : v^T S^+ v <= 1 }, S = J (A^T A)^-1 J^T (eq. 8 is v^T S^-1 v = 1).
 * radii (d, descending), axes (d x d, column k = direction of radii[k]),
 * shape (d x d, = S) are each optional (may be NULL).
 */
TENDON_API int tendon_velocity_ellipsoid(int m, int n, const double *A, int d,
                                         const double *J,
                                         const tendon_settings *settings,
                                         double *radii, double *axes, double *shape,
                                         tendon_ellipsoid_summary *summary,
                                         tendon_error *err);

typedef struct tendon_isotropy_result {
    int isotropic;    /**< residual <= settings.isotropy_tol */
    double c;         /**< best fingertip speed per unit tendon-speed norm */
    double residual;  /**< relative residual, see tendon_isotropy */
} tendon_isotropy_result;

/**
 * Isotropy condition c^2 A^T A = J^T J (eq. 10).
 * Square J: c^2 = <A^T A, J^T J> / <A^T A, A^T A> (Frobenius least squares) and
 * residual = ||c^2 A^T A - J^T J||_F / ||J^T J||_F.
 * d < n (redundant finger): the ellipsoid is a sphere iff S = c^2 I_d with
 * S as in tendon_velocity_ellipsoid; c^2 = trace(S)/d, residual = ||S - c^2 I||_F/||S||_F.
 */
TENDON_API int tendon_isotropy(int m, int n, const double *A, int d, const double *J,
                               const tendon_settings *settings,
                               tendon_isotropy_result *out, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Velocity polytopes (paper section 4)                                     */
/* ------------------------------------------------------------------------ */

/**
 * A convex polytope in V- and H-representation, in caller-owned storage.
 * Set the cap_* fields and pointers; on TENDON_E_BUFFER_TOO_SMALL the count
 * fields hold the sizes needed, so a second call with that much succeeds.
 * Facet f is { x : normals[f] . x = offsets[f] }, the polytope lies on the side
 * normals[f] . x <= offsets[f] (outward unit normal); its vertices are
 * facet_vertices[facet_start[f] .. facet_start[f+1]-1] (indices into vertices).
 */
typedef struct tendon_polytope {
    int cap_vertices;     /**< capacity of vertices (rows of dim doubles) */
    int cap_facets;       /**< capacity of normals (rows), offsets; facet_start holds cap_facets+1 */
    int cap_incidences;   /**< capacity of facet_vertices */
    double *vertices;     /**< n_vertices x dim */
    double *normals;      /**< n_facets x dim */
    double *offsets;      /**< n_facets; distance of facet plane from the origin */
    int *facet_start;     /**< n_facets + 1 */
    int *facet_vertices;  /**< n_incidences */

    int dim;              /**< ambient dimension */
    int n_vertices;
    int n_facets;         /**< 0 when flat */
    int n_incidences;
    int affine_dim;       /**< dimension of the polytope's affine hull */
    int flat;             /**< 1 when affine_dim < dim (singular configuration) */
    double inscribed_radius; /**< v_a (eq. 17): largest origin-centred ball inside; 0 when flat */
    double max_speed;     /**< v_max: largest vertex norm */
} tendon_polytope;

/**
 * Tendon-velocity polytope S_s (figure 4) in the coordinates of n independent
 * tendons: { s_I : s_min_I <= s_I <= s_max_I, s_min_D <= B s_I <= s_max_D }.
 * s_min may be NULL (then s_min = -s_max). Every interval must contain 0 and
 * have positive width. independent: as in tendon_coordination; the set used
 * is written to independent_out (n ints, may be NULL).
 */
TENDON_API int tendon_tendon_polytope(int m, int n, const double *A,
                                      const double *s_min, const double *s_max,
                                      const int *independent,
                                      const tendon_settings *settings,
                                      int *independent_out,
                                      tendon_polytope *out, tendon_error *err);

/**
 * Fingertip velocity polytope S_v = J P (figure 6, eq. 16), with
 * P = { theta_dot : s_min <= A theta_dot <= s_max } (J is d x n, d <= n).
 * Square invertible J: S_v = { v : s_min <= A J^-1 v <= s_max }. Otherwise the
 * convex hull of the images of P's vertices. At a singular configuration S_v is
 * flat: flat = 1, inscribed_radius = 0, no facets, vertices are the extreme
 * points within its affine hull (each is J times a vertex of P). A square J
 * is singular when its 1-norm condition number |J|_1 |J^-1|_1 reaches
 * 1 / settings.rank_tol, the same test as tendon_dexterous_velocity and the
 * maps; a J with fewer rows than joints, by its singular values.
 */
TENDON_API int tendon_velocity_polytope(int m, int n, const double *A, int d,
                                        const double *J,
                                        const double *s_min, const double *s_max,
                                        const tendon_settings *settings,
                                        tendon_polytope *out, tendon_error *err);

/**
 * v_a alone, without vertices (fast path for maps). Square J: closed form
 * min_i min(s_max_i, -s_min_i) / ||row_i(A J^-1)||, 0 when J is singular.
 * d < n (d <= 3): the smallest support value of S_v over a design-fixed set
 * of candidate facet normals (docs/methods.md), equal to the velocity
 * polytope's inscribed radius; near a singularity (and for d > 3) the
 * polytope itself decides. flat (optional) is set to 1 when S_v is flat.
 */
TENDON_API int tendon_dexterous_velocity(int m, int n, const double *A, int d,
                                         const double *J,
                                         const double *s_min, const double *s_max,
                                         const tendon_settings *settings,
                                         double *v_a, int *flat, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Workspace maps (design tools)                                            */
/* ------------------------------------------------------------------------ */

/**
 * Dexterity measures over k configurations in one call:
 *   v_a[i]               = tendon_dexterous_velocity at q_i          [L/s]
 *   volume[i], condition[i] = tendon_velocity_ellipsoid summary at q_i
 *                          (condition = largest/smallest semi-axis, +inf when flat)
 *   isotropy_residual[i] = tendon_isotropy(...).residual at q_i      (relative)
 * with J = tendon_jacobian(kin, q_i). Every value equals the corresponding
 * per-configuration call bit for bit (the same routines compute both).
 * kin: any model with task dimension d <= n; A: m x n row-major; s_min/s_max: m limits (s_min may be
 * NULL = -s_max; s_max is needed only when v_a is requested); Q: k x n
 * row-major joint angles [rad]; each output (k doubles) may be NULL to skip
 * that measure. threads: 1 = the calling thread only, t > 1 = t std::threads
 * on contiguous chunks, 0 = one per hardware core. Inputs are checked once;
 * the v_a loop then allocates nothing per configuration (for d < n the
 * design-fixed data is built once per call; configurations within about 1e-5
 * of a singularity, relative, go through the exact polytope). The ellipsoid and
 * isotropy measures run on the design's R (A = QR) and A^T A, computed once
 * per call; for d <= 3 and n <= 8 they allocate nothing per configuration.
 */
TENDON_API int tendon_dexterity_map(const tendon_kinematics *kin, int m, const double *A,
                                    const double *s_min, const double *s_max, int k,
                                    const double *Q, int threads,
                                    const tendon_settings *settings, double *v_a,
                                    double *volume, double *condition,
                                    double *isotropy_residual, tendon_error *err);

/**
 * The dexterous force over k configurations in one call:
 *   f_a[i] = tendon_dexterous_force(A, J(q_i), t_min, t_max)         [N]
 * bit for bit (the same routine: Z = A^T [t_min, t_max]'s facets {N_k, b_k}
 * are built once per call, then f_a(q) = max(0, min_k b_k / |J(q) N_k^T|)
 * with no allocation per configuration). kin, A, k, Q and threads as in
 * tendon_dexterity_map; t_min (NULL = all 0) and t_max: m tension limits,
 * 0 <= t_min < t_max [N]; f_a: k doubles (may be NULL only when k = 0).
 * A separate entry point, not more arguments of tendon_dexterity_map, so
 * the velocity map's callers are unchanged.
 */
TENDON_API int tendon_force_map(const tendon_kinematics *kin, int m, const double *A,
                                const double *t_min, const double *t_max, int k, const double *Q,
                                int threads, const tendon_settings *settings, double *f_a,
                                tendon_error *err);

/**
 * Posture map: the measures of tendon_dexterity_map and tendon_force_map over
 * k configurations whose structure matrix changes with the posture too (a
 * MuJoCo finger's spatial tendons, A_i = -dL/dq at q_i). The caller evaluates
 * the model at each configuration; for configuration i (0-based):
 *   v_a[i]                  = tendon_dexterous_velocity(A_i, J_i, s_min, s_max)  [L/s]
 *   volume[i], condition[i] = tendon_velocity_ellipsoid(A_i, J_i) summary
 *   isotropy_residual[i]    = tendon_isotropy(A_i, J_i).residual
 *   f_a[i]                  = tendon_dexterous_force(A_i, J_i, t_min, t_max)     [N]
 * bit for bit (the same routines, nothing shared between configurations).
 * A: k x m x n (A_i at A + i*m*n, row-major), J: k x d x n (J_i at J + i*d*n),
 * 1 <= d <= n; each A_i must have rank n. s_min (NULL = -s_max) and s_max: m
 * speed limits, read only when v_a is requested; t_min (NULL = all 0) and
 * t_max: m tension limits, read only when f_a is requested. Each output (k
 * doubles) may be NULL to skip that measure. threads as in
 * tendon_dexterity_map; 1 and t threads give the same outputs, statuses and
 * messages. A non-finite entry, a rank-deficient A_i or any failure of a
 * per-configuration call stops the map with that call's status and a message
 * starting "configuration i: " for the lowest such i; outputs are then
 * unspecified.
 */
TENDON_API int tendon_posture_map(int m, int n, int d, int k, const double *A, const double *J,
                                  const double *s_min, const double *s_max, const double *t_min,
                                  const double *t_max, int threads, const tendon_settings *settings,
                                  double *v_a, double *volume, double *condition,
                                  double *isotropy_residual, double *f_a, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Routing: shared by the isotropic synthesis and the best radii            */
/* ------------------------------------------------------------------------ */

/**
 * A routing: which joints each tendon wraps, in which sense, and which pulley
 * radius each wrap uses. A is then built from radii r as
 * A[i][j] = pattern[i][j] * r[share[i][j]] (0 where pattern[i][j] == 0).
 * The caller owns pattern and share; they are read during the call only.
 */
typedef struct tendon_routing {
    int m;              /**< number of tendons (rows of A), 1..64; default 0 (must be set) */
    int n;              /**< number of joints (columns of A), 1..64; default 0 (must be set) */
    const int *pattern; /**< m x n ints, row-major: the sign of each entry of A, +1/-1/0
                             (zeros stay zero); default NULL (must be set) */
    const int *share;   /**< NULL (default): each non-zero entry has its own radius, numbered
                             row-major; or m x n ints, row-major, radius indices 0..n_radii-1
                             (entries sharing a pulley share an index; ignored at zeros) */
    int n_radii;        /**< number of distinct radii: the non-zeros of pattern when share is
                             NULL, otherwise every index 0..n_radii-1 must be used; default 0 */
} tendon_routing;

/* ------------------------------------------------------------------------ */
/* Isotropic radius synthesis (Ipopt)                                       */
/* ------------------------------------------------------------------------ */

#define TENDON_ISO_NOMINAL 0        /**< minimise sum_p ((r_p - r_nominal_p) / r_nominal_p)^2 */
#define TENDON_ISO_MIN_MAX_RADIUS 1 /**< minimise the largest radius max_p r_p */

/**
 * Radius bounds, in both tendon_isotropic_radii and tendon_best_radii:
 * finite, 1e-100 <= r_min[p] <= r_max[p] <= 1e100 [L] (the best radii also
 * need r_min[p] < r_max[p]: NLopt searches a box of positive width). Only
 * radius ratios matter, so a different length unit brings any design inside.
 */
#define TENDON_RADIUS_MIN 1e-100
#define TENDON_RADIUS_MAX 1e100

/**
 * The isotropic synthesis problem. Fill it with
 * tendon_isotropic_problem_default, then set the routing, the radius bounds
 * and either J or kin and q. Every pointer is caller-owned and read during
 * the call only.
 */
typedef struct tendon_isotropic_problem {
    tendon_routing routing;          /**< the routing; routing.m >= routing.n + 1 */
    const double *J;                 /**< d x n Jacobian, row-major [L/rad] (d = n unless
                                          J_rows says otherwise); used when kin is NULL;
                                          default NULL */
    const tendon_kinematics *kin;    /**< NULL (default: J is used), or the model giving
                                          J = J(kin, q); its task dimension d <= n */
    const double *q;                 /**< n joint angles [rad] when kin is given; default NULL */
    const double *length_min;        /**< NULL (default: link lengths fixed at kin->params), or
                                          the lower bounds of free link lengths [L]: 3 for
                                          finger3, n for planar (not DH); with length_max */
    const double *length_max;        /**< upper bounds of the free link lengths [L]; default NULL;
                                          length bounds follow the radius bounds' rule */
    const double *r_min;             /**< n_radii lower radius bounds [L]; default NULL (must be set) */
    const double *r_max;             /**< n_radii upper radius bounds [L]; default NULL (must be set) */
    const double *r_nominal;         /**< NULL (default: the midpoints of the bounds), or n_radii
                                          radii > 0 [L] that TENDON_ISO_NOMINAL stays close to */
    int J_rows;                      /**< rows d of J when J is given: 0 (default) means d = n,
                                          otherwise 1..n (a redundant finger, d < n); ignored
                                          when kin is given */
} tendon_isotropic_problem;

/** Fill every field of *p with its default (zero sizes, NULL pointers). */
TENDON_API void tendon_isotropic_problem_default(tendon_isotropic_problem *p);

typedef struct tendon_isotropic_options {
    int objective;          /**< TENDON_ISO_NOMINAL (default) or TENDON_ISO_MIN_MAX_RADIUS */
    double tension_margin;  /**< required min(t)/mean(t) of a tension vector, in (0,1); default 0.05 */
    int n_starts;           /**< Ipopt starts: start 0 at the nominal point, others random; default 8 */
    unsigned seed;          /**< start s draws its point from std::mt19937_64(seed + s); default 0 */
    int max_iter;           /**< Ipopt iterations per start; default 500 */
    double residual_tol;    /**< a set is isotropic when tendon_isotropy's residual <= this; default 1e-8 */
} tendon_isotropic_options;

/** Fill every field of *o with its default. */
TENDON_API void tendon_isotropic_options_default(tendon_isotropic_options *o);

#define TENDON_SOLVER_STATUS_NAME_SIZE 64

typedef struct tendon_isotropic_result {
    int feasible;           /**< 1: the returned set passed the independent check; 0: none found */
    double c;               /**< fingertip speed per unit tendon-speed norm of the returned set */
    double residual;        /**< tendon_isotropy residual of the returned set (smallest found if infeasible) */
    double tension_margin;  /**< tendon_structure_analyze's margin min(t)/mean(t) of the returned A */
    double objective;       /**< objective value of the returned set (radii in L) */
    int best_start;         /**< start that produced it (-1: none usable) */
    int n_starts;           /**< starts run */
    unsigned seed;          /**< seed used */
    int solver_status;      /**< Ipopt ApplicationReturnStatus of that start (0 = Solve_Succeeded) */
    char solver_status_name[TENDON_SOLVER_STATUS_NAME_SIZE]; /**< its enumerator name, e.g.
                                 "Solve_Succeeded", "Infeasible_Problem_Detected"; "unknown" for a
                                 value that is not an ApplicationReturnStatus of Ipopt 3.11 */
    int iterations;         /**< Ipopt iterations over all starts */
    char message[TENDON_MESSAGE_SIZE]; /**< what happened, e.g. "no isotropic radius set in these bounds ..." */
} tendon_isotropic_result;

/**
 * Pulley radii r (in [r_min, r_max]) for the fixed routing of *problem such
 * that the finger is isotropic for some c > 0 - square J (d = n): c^2 A^T A =
 * J^T J (eq. 10); redundant finger (d < n): J (A^T A)^-1 J^T = c^2 I_d, the
 * criterion of tendon_isotropy - and some tension vector t > 0
 * with A^T t = 0 has min(t)/mean(t) >= options.tension_margin. With
 * problem->length_min/length_max the link lengths are unknowns too, started
 * from kin->params. problem NULL fails with TENDON_E_NULL_ARGUMENT; options
 * NULL means the defaults.
 * Outputs (each optional): A_out (m x n, row-major), radii_out (n_radii),
 * lengths_out (the link lengths used: 3 for finger3, n for planar, none for
 * DH or a given J), tension_out (m, tendon_structure_analyze's vector,
 * smallest entry 1). When no set is feasible they hold the start of smallest
 * residual and result->feasible = 0: "none in these bounds" is an outcome, not
 * an error. Every returned set is verified independently (tendon_isotropy,
 * positive tension analysis) before feasible is set. Ipopt failures (invalid
 * problem, callback errors) return TENDON_E_OPTIMIZER with Ipopt's status name.
 * Ipopt 3.11 with MUMPS is not thread-safe: solves are serialised by one
 * internal mutex, so concurrent calls are safe but their Ipopt solves do not
 * run in parallel.
 */
TENDON_API int tendon_isotropic_radii(const tendon_isotropic_problem *problem,
                                      const tendon_isotropic_options *options, double *A_out,
                                      double *radii_out, double *lengths_out,
                                      double *tension_out, tendon_isotropic_result *result,
                                      tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Best configuration and best radii (NLopt)                                */
/* ------------------------------------------------------------------------ */

#define TENDON_GLOBAL_DIRECT_L 0  /**< NLOPT_GN_DIRECT_L: deterministic (default) */
#define TENDON_GLOBAL_CRS2 1      /**< NLOPT_GN_CRS2_LM: stochastic, seeded */
#define TENDON_GLOBAL_ISRES 2     /**< NLOPT_GN_ISRES: stochastic, seeded */
#define TENDON_LOCAL_SBPLX 0      /**< NLOPT_LN_SBPLX (default) */
#define TENDON_LOCAL_NELDERMEAD 1 /**< NLOPT_LN_NELDERMEAD */
#define TENDON_LOCAL_BOBYQA 2     /**< NLOPT_LN_BOBYQA */
#define TENDON_LOCAL_NONE 3       /**< no polish */

/**
 * Progress of an NLopt search: called on the calling thread, between two
 * objective evaluations, with the evaluations done so far and the budget
 * (global_evaluations + local_evaluations). The library itself never prints;
 * a caller that wants a progress line prints it here.
 */
typedef void (*tendon_progress_fn)(int evaluations, int budget, void *data);

typedef struct tendon_optimize_options {
    int global_algorithm;   /**< TENDON_GLOBAL_*; default DIRECT_L */
    int local_algorithm;    /**< TENDON_LOCAL_*; default SBPLX (LN_COBYLA when constraints apply) */
    int global_evaluations; /**< evaluation budget of the global search; default 3000 */
    int local_evaluations;  /**< evaluation budget of the polish; default 2000 */
    double xtol_rel;        /**< relative x tolerance of the polish; default 1e-10 */
    unsigned seed;          /**< nlopt_srand seed for the stochastic algorithms; default 0 */
    tendon_progress_fn progress; /**< NULL (default: silent) or called every progress_every
                                      evaluations */
    void *progress_data;    /**< passed to progress; default NULL */
    int progress_every;     /**< evaluations between two progress calls, >= 1; default 100 */
} tendon_optimize_options;

/** Fill every field of *o with its default. */
TENDON_API void tendon_optimize_options_default(tendon_optimize_options *o);

typedef struct tendon_optimum {
    double v_a;                 /**< value at the returned point (re-evaluated there) [L/s] */
    int evaluations;            /**< objective evaluations, global + polish */
    int global_evaluations;     /**< of which in the global search */
    int global_status;          /**< nlopt_result of the global search (> 0 success) */
    int local_status;           /**< nlopt_result of the polish */
    unsigned seed;              /**< seed used */
    char global_algorithm[64];  /**< NLopt name without prefix, e.g. "GN_DIRECT_L" */
    char local_algorithm[64];   /**< e.g. "LN_SBPLX", or "none" */
    int feasible;               /**< best radii: constraints hold at the returned radii */
    double tension_margin;      /**< best radii: min(t)/mean(t) of the returned A */
    double isotropy_residual;   /**< best radii: residual at the isotropy configuration, -1 if none */
    char message[TENDON_MESSAGE_SIZE];
    int excluded_configurations; /**< best radii: configurations left out of the aggregate because
                                      J is singular there (v_a = 0 for every radius set) */
    int failed_evaluations;     /**< best radii: v_a evaluations that raised an error (counted as
                                      v_a = 0, its lower bound; the search goes on) */
} tendon_optimum;

/**
 * The configuration q in the box [q_min, q_max] (n each, rad) maximising v_a
 * (tendon_dexterous_velocity with J = J(kin, q)): a global derivative-free
 * search then a local polish (kept only if it improves). q_out: n doubles.
 * The kinematics must have d <= n (as for tendon_dexterous_velocity).
 * Solver failures return TENDON_E_OPTIMIZER with NLopt's status; hitting the
 * evaluation budget is a normal outcome (status fields of *result).
 */
TENDON_API int tendon_best_configuration(const tendon_kinematics *kin, int m, const double *A,
                                         const double *s_min, const double *s_max,
                                         const double *q_min, const double *q_max,
                                         const tendon_optimize_options *options, double *q_out,
                                         tendon_optimum *result, tendon_error *err);

#define TENDON_AGGREGATE_MIN 0  /**< worst-case v_a over the configurations */
#define TENDON_AGGREGATE_MEAN 1 /**< mean v_a over the configurations */

/**
 * The best radii problem. Fill it with tendon_best_radii_problem_default,
 * then set kin, the routing (routing.n = kin->n_joints), the radius bounds,
 * the speed limits and the configurations. Every pointer is caller-owned and
 * read during the call only.
 */
typedef struct tendon_best_radii_problem {
    const tendon_kinematics *kin; /**< the finger's model, task dimension d <= n; default NULL */
    tendon_routing routing;       /**< the routing; routing.n must equal kin->n_joints */
    const double *r_min;          /**< n_radii lower radius bounds [L]; default NULL (must be set) */
    const double *r_max;          /**< n_radii upper radius bounds [L], each > r_min; default NULL */
    const double *s_min;          /**< NULL (default: -s_max) or m lower tendon speed limits [L/s] */
    const double *s_max;          /**< m upper tendon speed limits [L/s]; default NULL (must be set) */
    int k;                        /**< number of configurations, >= 1; default 0 (must be set) */
    const double *Q;              /**< k x n joint angles, row-major [rad]; default NULL */
    int aggregate;                /**< TENDON_AGGREGATE_MIN (default) or TENDON_AGGREGATE_MEAN */
    double tension_margin;        /**< required min(t)/mean(t) of a tension vector, in (0,1);
                                       default 0.05 */
    int isotropic_at;             /**< -1 (default): no isotropy; otherwise a configuration index
                                       0..k-1 at which isotropy (tendon_isotropy's criterion,
                                       also for d < n) is imposed */
} tendon_best_radii_problem;

/** Fill every field of *p with its default (zero sizes, NULL pointers, see the fields). */
TENDON_API void tendon_best_radii_problem_default(tendon_best_radii_problem *p);

/**
 * Radii within the bounds (the rule of TENDON_RADIUS_MIN, with r_min < r_max)
 * maximising the worst-case or mean v_a over the k configurations Q, keeping
 * a positive tension vector with min(t)/mean(t) >= tension_margin and, when
 * isotropic_at >= 0, isotropy at configuration Q[isotropic_at] (residual <=
 * 1e-8; the polish is then LN_COBYLA with both as constraints).
 * problem NULL fails with TENDON_E_NULL_ARGUMENT; options NULL means the
 * defaults. radii_out: n_radii; A_out (m x n, row-major) optional.
 * result->feasible tells whether the constraints hold at the returned radii.
 * v_a scales as 1/r while isotropy and the tension margin do not depend on the
 * scale of r, so every candidate is scaled down until a radius meets its
 * lower bound: the optimiser searches over radius ratios.
 * Configurations where J is singular by the library's rule (d < n: rank J < d
 * by tendon_dexterous_velocity's singular-value test; d = n: its reciprocal
 * condition test) have v_a = 0 for every radius set: they are found before the
 * search, left out of both aggregates and counted in
 * result->excluded_configurations (the message says so); when every
 * configuration is singular the call fails with TENDON_E_INVALID_ARGUMENT. A v_a
 * evaluation that raises an error does not stop the search: it counts as 0
 * and in result->failed_evaluations.
 */
TENDON_API int tendon_best_radii(const tendon_best_radii_problem *problem,
                                 const tendon_optimize_options *options, double *radii_out,
                                 double *A_out, tendon_optimum *result, tendon_error *err);

/* ------------------------------------------------------------------------ */
/* Force capability (docs/force.md)                                         */
/* ------------------------------------------------------------------------ */
/*   t     m tendon tensions, t_min <= t <= t_max (0 <= t_min < t_max) [N],
 *   tau   joint torques tau = A^T t                               [N L],
 *   f     d-vector tip force, tau = J^T f                          [N].
 * F = { f : J^T f = A^T t, t_min <= t <= t_max }: for d = n and J invertible
 * the zonotope J^-T A^T [t_min, t_max]; for d < n a slice (forces whose
 * torques J^T f the tensions can balance), not a projection. At a singular
 * configuration (rank J < d) F contains a line along null(J^T) when it is not
 * empty: it is reported unbounded, never as a bounded set. */

#define TENDON_ORIGIN_INTERIOR 1    /**< 0 is an interior point of F */
#define TENDON_ORIGIN_BOUNDARY 0    /**< 0 is in F, on its boundary */
#define TENDON_ORIGIN_EXTERIOR (-1) /**< 0 is not in F (or F is empty) */

/**
 * The force polytope F in caller-owned storage (named _set: C has one name
 * space for the function and the type), sized as tendon_polytope (the
 * cap_* fields; on TENDON_E_BUFFER_TOO_SMALL the counts say how much).
 * Facet f is { x : normals[f] . x = offsets[f] }, F lies on the side
 * normals[f] . x <= offsets[f] (outward unit normal); offsets are signed
 * (negative when the origin is beyond the facet). Its vertices are
 * facet_vertices[facet_start[f] .. facet_start[f+1]-1].
 */
typedef struct tendon_force_set {
    int cap_vertices;     /**< capacity of vertices (rows of d) and tensions (rows of m) */
    int cap_facets;       /**< capacity of normals (rows of d), offsets; facet_start holds cap_facets+1 */
    int cap_incidences;   /**< capacity of facet_vertices */
    double *vertices;     /**< n_vertices x d, row-major: the extreme points of F */
    double *tensions;     /**< n_vertices x m, row-major: row k holds tensions t within the
                               limits with A^T t = J^T vertices[k] */
    double *normals;      /**< n_facets x d, row-major */
    double *offsets;      /**< n_facets, signed distances of the facet planes from 0 */
    int *facet_start;     /**< n_facets + 1 */
    int *facet_vertices;  /**< n_incidences */

    int dim;              /**< d */
    int n_vertices;       /**< 0 when empty or unbounded */
    int n_facets;         /**< 0 when empty, flat or unbounded */
    int n_incidences;
    int affine_dim;       /**< dimension of F's affine hull (-1 when empty) */
    int flat;             /**< 1 when non-empty with affine_dim < d */
    int bounded;          /**< 0 at a singular configuration (rank J < d) with F non-empty */
    int empty;            /**< 1 when no tensions within the limits balance any tip force */
    int origin;           /**< TENDON_ORIGIN_INTERIOR / _BOUNDARY / _EXTERIOR */
    double capacity_margin;  /**< smallest signed distance from 0 to a facet plane (irredundant
                                  facets only), negative when 0 is outside; flat F: 0 when 0 is
                                  in F, else -inf; empty: -inf; F = R^d: +inf [N] */
    double inscribed_radius; /**< f_a: largest origin-centred ball in F, 0 unless 0 is interior [N] */
    double max_force;        /**< f_max: largest vertex norm, +inf when unbounded, 0 when empty [N] */
} tendon_force_set;

/**
 * Force polytope F of A (m x n, row-major, rank n) and J (d x n, row-major,
 * 1 <= d <= n) for tensions t_min <= t <= t_max (m each; t_min NULL = all 0;
 * 0 <= t_min < t_max, else TENDON_E_LIMITS). J is singular by the test of
 * tendon_velocity_polytope (square: 1-norm condition number >= 1/rank_tol;
 * d < n: singular values). An empty or unbounded F is a result (its flags),
 * not an error. Every tension row is checked before return
 * (|A^T t - J^T f| <= 1e-9 of the torque scale, t within the limits).
 */
TENDON_API int tendon_force_polytope(int m, int n, const double *A, int d, const double *J,
                                     const double *t_min, const double *t_max,
                                     const tendon_settings *settings,
                                     tendon_force_set *out, tendon_error *err);

/**
 * f_a alone, without vertices (few flops for maps): with the facets
 * N_k . tau <= b_k of Z = A^T [t_min, t_max],
 * f_a = max(0, min_k b_k / |J N_k^T|), exact for every d <= n (the origin is
 * interior iff every such ratio is positive). origin (optional) receives
 * TENDON_ORIGIN_INTERIOR when f_a > 0, else _BOUNDARY or _EXTERIOR.
 */
TENDON_API int tendon_dexterous_force(int m, int n, const double *A, int d, const double *J,
                                      const double *t_min, const double *t_max,
                                      const tendon_settings *settings, double *f_a,
                                      int *origin, tendon_error *err);

/**
 * Force ellipsoid { f : J^T f = A^T W u, |u| <= 1 } = { f : f^T S f <= 1 },
 * S = J (A^T W^2 A)^-1 J^T, W = diag(weights) (m positive tension scales;
 * NULL = all 1). radii (d, descending; +inf along null(J^T) at a singular
 * configuration), axes (d x d row-major, column k = direction of radii[k]) and
 * shape (d x d row-major, = S) are each optional. summary: rank = number of
 * finite semi-axes, volume (+inf when unbounded), condition = largest /
 * smallest semi-axis (+inf when unbounded).
 */
TENDON_API int tendon_force_ellipsoid(int m, int n, const double *A, int d, const double *J,
                                      const double *weights, const tendon_settings *settings,
                                      double *radii, double *axes, double *shape,
                                      tendon_ellipsoid_summary *summary, tendon_error *err);

#ifdef __cplusplus
}
#endif
#endif /* TENDON_TENDON_H */
