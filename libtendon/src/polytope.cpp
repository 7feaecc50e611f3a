// Velocity polytopes (paper section 4): the tendon-velocity polytope S_s
// (figure 4), the fingertip velocity polytope S_v (figure 6, eq. 16), and the
// dexterous manipulating velocity v_a (eq. 17).
//
// They reduce to two exact routines: `box_polytope` (box_polytope.cpp), the
// polytope { x : lo <= M x <= hi } of a full-column-rank M, and `point_hull`
// (point_hull.cpp). When J is not square and invertible, S_v = J P is the
// convex hull of the images of P's vertices.
#include "polytope.hpp"
#include "redundant.hpp"

#include "box_polytope.hpp"
#include "small_lu.hpp"
#include "rank.hpp"
#include "ellipsoid.hpp"
#include "point_hull.hpp"
#include "structure.hpp"
#include "support.hpp"
#include "workspace.hpp"

#include <algorithm>
#include <limits>

namespace tendon {

namespace {

// Above this count (C(m, n) 2^n bases of P) the enumeration gives way to
// support queries, even below settings.max_combinations: a measured
// crossover, docs/benchmarks.md.
constexpr double kEnumerationCrossover = 1e5;
constexpr int kMaxSupportJoints = 12;

// For square J: false when J is singular (square_jacobian_singular) or the
// result leaves the double range; otherwise Ms and k with row i of A J^-1 =
// row i of Ms times 2^-k[i]. Each row of A and J as a whole are scaled by
// powers of two and Ms is an LU solve (J_s^T Ms^T = A_s^T), so neither a
// denormal nor a 1e300 J overflows. Rows of A are scaled one by one: scaling
// A by its largest entry turns a row of 9.9e-324 beside one of 10 into 0, and
// the one-way tendon it carries is lost. (Raw LU kernels rather than
// PartialPivLU, whose rcond estimate can call an exactly singular J
// invertible.)
bool scaled_task_matrix(const CMap &A, const CMap &J, const tendon_settings &st, Mat &Ms,
                        std::vector<int> &k) {
    const int m = int(A.rows()), n = int(A.cols());
    const double jmax = J.cwiseAbs().maxCoeff();
    if (!(jmax > 0.0)) return false;
    const int ej = std::ilogb(jmax);
    // Js, and Js^T factored in place: the LU that solves for the rows of Ms,
    // which also gives Js^-1 for the singularity test.
    std::vector<double> js(n * n), lu(n * n), inv(n * n), col(n);
    std::vector<int> perm(n);
    const Pow2 jscale(-ej);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) js[r * n + c] = jscale(J(r, c));
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) lu[r * n + c] = js[c * n + r];
    lu_factor(lu.data(), perm.data(), n);
    lu_inverse_of_transpose(lu.data(), perm.data(), n, inv.data());
    if (square_jacobian_singular(n, js.data(), inv.data(), st.rank_tol)) return false;
    // Row i of Ms solves Js^T y = (row i of A / 2^ea_i)^T.
    Ms.resize(m, n);
    k.assign(m, 0);
    for (int i = 0; i < m; ++i) {
        const double amax = A.row(i).cwiseAbs().maxCoeff();
        const int ea = amax > 0.0 ? std::ilogb(amax) : 0;
        const Pow2 as(-ea);
        for (int c = 0; c < n; ++c) col[c] = as(A(i, c));
        lu_solve(lu.data(), perm.data(), n, col.data());
        for (int c = 0; c < n; ++c) Ms(i, c) = col[c];
        k[i] = ej - ea;  // row i of A J^-1 = row i of Ms 2^(ea - ej)
    }
    return Ms.allFinite();
}

// S_v for a square J as the box polytope of A J^-1: S_v = { v : lo <= A J^-1 v
// <= hi }. True with P set when that gives a full-dimensional S_v; false when
// the caller must build S_v as J P instead, with *j_singular set when J is
// singular (square_jacobian_singular).
bool square_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                              const tendon_settings &st, Polytope &P, bool *j_singular) {
    Mat Ms;
    std::vector<int> k;
    if (!scaled_task_matrix(A, J, st, Ms, k)) {
        // J singular: S_v is flat by definition, even where A's own near-null
        // direction lines up with J's and the exact J P still has some
        // thickness.
        *j_singular = true;
        return false;
    }
    try {
        P = box_polytope(Ms, lo, hi, st, k.data());
        // J invertible but S_v thinner than vertex_tol (J nearly singular):
        // the ends of the sliver are ill-conditioned intersections in this
        // representation, so the caller builds the flat polytope from J times
        // the vertices of P, as for a singular J. (Its affine dimension is not
        // reused: the merged vertices can under-count it, e.g. 0 for a sliver
        // of length 10; the points of J P are accurate.)
        return !P.flat;
    } catch (const Error &e) {
        // No basis of A J^-1 is well enough conditioned (J passed the
        // singularity test, but cond(J) cond(A) is past 1/rank_tol), or a
        // vertex of A J^-1's polytope left the double range: J P does not
        // divide by J and may still succeed.
        if (e.code != TENDON_E_NUMERICAL) throw;
        return false;
    }
}

}  // namespace

namespace {

// The flat S_v of affine dimension r < d: the hull of the points W (J times
// P's vertices and the origin) inside the r-dimensional span of their leading
// right singular vectors (ws, of W), its vertices returned in task space.
Polytope flat_hull(const RowMat &W, const Eigen::JacobiSVD<Mat> &ws, int r,
                   const tendon_settings &st) {
    const int d = int(W.cols());
    Polytope P;
    P.dim = d;
    P.affine_dim = r;
    P.flat = true;
    if (r == 0) {
        P.vertices = RowMat::Zero(1, d);
        finish_measures(P);
        return P;
    }
    // The affine hull (through the origin, which is inside) is spanned by the
    // leading right singular vectors of the points themselves: equal to
    // range(J) when J is singular, and also right when the flatness comes
    // from a sliver of the limits (not from J).
    const Mat Ur = ws.matrixV().leftCols(r);
    const RowMat Wr = W * Ur;
    const Polytope inner = point_hull(Wr, st);
    // The hull in r coordinates only selects the extreme points; each is
    // returned as it was, J times a vertex of P, not projected back onto the
    // r-dimensional subspace: projecting would move a sliver's vertices by
    // its thickness (up to vertex_tol times its length), enough to break the
    // speed limits by 20 % of a limit. point_hull returns copies of its input
    // rows (up to exact power-of-two scaling), so the nearest input row is
    // the one.
    P.vertices.resize(inner.vertices.rows(), d);
    for (int v = 0; v < inner.vertices.rows(); ++v) {
        int src = 0;
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < Wr.rows(); ++i) {
            const double dist = (Wr.row(i) - inner.vertices.row(v)).cwiseAbs().maxCoeff();
            if (dist < best) {
                best = dist;
                src = i;
            }
        }
        P.vertices.row(v) = W.row(src);
    }
    finish_measures(P);
    return P;
}

// S_v = J P for a projection (d < n) or a square J the A J^-1 path cannot
// use: the hull of J times the vertices of P, flat when J or the points have
// rank below d (always when J is singular).
Polytope projected_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                     const tendon_settings &st, bool j_singular) {
    const int d = int(J.rows());
    const Polytope joint = box_polytope(Mat(A), lo, hi, st);
    // The images of P's vertices, plus the origin: 0 is in P, so it is in
    // S_v exactly. For a nearly rank-deficient A (P a sliver ~1e11 long that
    // J projects across) the images carry large rounding errors and their
    // hull could miss the origin (a facet offset of -0.55); with the origin
    // among the points it never does. It is dropped again if not extreme.
    RowMat W(joint.vertices.rows() + 1, d);
    W.topRows(joint.vertices.rows()) = joint.vertices * J.transpose();
    W.row(joint.vertices.rows()).setZero();
    require_finite_velocities(W);  // before the hull compares inf points
    int r = jacobian_rank(J, st.rank_tol);
    // The points' own rank at vertex_tol (the hull contains the origin, so its
    // affine hull is their span): a J of full rank can still map P onto a set
    // thinner than the tolerance.
    Eigen::JacobiSVD<Mat> ws(Mat(W), Eigen::ComputeFullV);
    r = std::min(r, rank_of(ws, st.vertex_tol));
    if (j_singular) r = std::min(r, d - 1);
    if (r == d) return point_hull(W, st);
    return flat_hull(W, ws, r, st);
}

}  // namespace

namespace {

// S_v from support queries (support.cpp): the hull of the points they found,
// or, when flat, its extreme points (J times vertices of P, as flat_hull).
Polytope support_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                   const tendon_settings &st, bool j_singular) {
    const int d = int(J.rows());
    int r = jacobian_rank(J, st.rank_tol);
    if (j_singular) r = std::min(r, d - 1);
    const SupportHull H = support_hull(A, J, lo, hi, r, st);
    require_finite_velocities(H.W);
    if (H.affine_dim == d) return point_hull(H.W, st);
    Polytope P;
    P.dim = d;
    P.affine_dim = H.affine_dim;
    P.flat = true;
    P.vertices.resize(H.extreme.size(), d);
    for (size_t a = 0; a < H.extreme.size(); ++a) P.vertices.row(a) = H.W.row(H.extreme[a]);
    finish_measures(P);
    return P;
}

}  // namespace

bool support_path(const CMap &A, int d, const tendon_settings &st) {
    // d <= 3; n <= kMaxSupportJoints: the oracle's dense simplex refactors
    // its n x n basis at every pivot.
    if (d > 3 || A.cols() > kMaxSupportJoints) return false;
    int kept = 0;
    for (int i = 0; i < A.rows(); ++i) kept += A.row(i).cwiseAbs().maxCoeff() > 0.0;
    const int n = int(A.cols());
    return n > 30 || binomial(kept, n) * std::ldexp(1.0, n) > std::min(st.max_combinations, kEnumerationCrossover);
}

namespace {

// Every path's result: a vertex or facet offset beyond the double range is an
// error (as the enumeration reports it), never an infinite vertex whose hull
// rules would give v_a = 0.
Polytope finite_or_fail(Polytope P) {
    require_finite_velocities(P.vertices);
    require_finite_velocities(P.normals);
    require_finite_velocities(P.offsets);
    return P;
}

Polytope any_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                               const tendon_settings &st);

}  // namespace

Polytope velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                           const tendon_settings &st) {
    return finite_or_fail(any_velocity_polytope(A, J, lo, hi, st));
}

namespace {

// A square J invertible by the condition test, whose S_v came from J P (no
// basis of A J^-1 was well enough conditioned): P's vertices carry errors
// of about cond(A) eps, which J can spread beyond S_v's own thickness. The
// closed-form v_a is right to cond(J) eps; a hull that disagrees with it by
// more than the resolution vertex_tol v_max is refused, never returned.
void require_closed_form_agrees(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                const tendon_settings &st, const Polytope &P) {
    bool flat = false;
    const double va = dexterous_velocity(A, J, lo, hi, st, &flat);
    if (flat || std::abs(va - P.inscribed_radius) <= st.vertex_tol * P.max_norm) return;
    fail(TENDON_E_NUMERICAL,
         format("S_v cannot be resolved to settings.vertex_tol: its hull from J times P's vertices "
                "has v_a = %.6g, the closed form %.6g; A and J are too ill-conditioned together "
                "(check their condition numbers)",
                P.inscribed_radius, va));
}

Polytope any_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                               const tendon_settings &st) {
    bool j_singular = false;
    // Beyond the enumeration of P's vertices, S_v from support queries.
    const bool support = support_path(A, int(J.rows()), st);
    if (J.rows() == A.cols()) {
        Polytope P;
        if (!support && square_velocity_polytope(A, J, lo, hi, st, P, &j_singular)) return P;
        if (support) {
            Mat Ms;
            std::vector<int> k;
            j_singular = !scaled_task_matrix(A, J, st, Ms, k);
        }
    }
    if (support) return support_velocity_polytope(A, J, lo, hi, st, j_singular);
    Polytope P = projected_velocity_polytope(A, J, lo, hi, st, j_singular);
    if (J.rows() == A.cols() && !j_singular && !P.flat) require_closed_form_agrees(A, J, lo, hi, st, P);
    return P;
}

}  // namespace

Polytope tendon_space_polytope(const CMap &A, const Vec &lo, const Vec &hi, const int *independent,
                               const tendon_settings &st, std::vector<int> &used) {
    const Coordination c = coordination(A, independent, st);
    used = c.independent;
    // In coordinates s_I, every tendon speed is row i of A A_I^-1 times s_I:
    // exactly e_a for the independent tendon a, and row k of B (computed
    // backward-stably, finite) for dependent tendon k. Forming A A_I^-1
    // numerically would give independent rows off e_a by cond(A_I) * eps (1e-4
    // for a nearly singular A_I: vertices break the tendons' own limits), and
    // overflow for a denormal A_I.
    const int n = int(A.cols());
    Mat M = Mat::Zero(A.rows(), n);
    for (int a = 0; a < n; ++a) M(c.independent[a], a) = 1.0;
    for (size_t k = 0; k < c.dependent.size(); ++k) M.row(c.dependent[k]) = c.B.row(k);
    return box_polytope(M, lo, hi, st);
}

double dexterous_velocity(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                          const tendon_settings &st, bool *flat) {
    const int n = int(A.cols()), d = int(J.rows());
    if (d != n) {
        // The kernel shared with the workspace maps (redundant.cpp): the
        // design-fixed candidate normals, or the polytope near a singularity.
        const RedundantDesign D = redundant_design(A, lo, hi, d, st);
        std::vector<double> work(redundant_work_size(D));
        return redundant_dexterous_velocity(D, A, J, lo, hi, st, work.data(), flat);
    }
    // The allocation-free kernel shared with the workspace maps (workspace.cpp),
    // so that a map and per-configuration calls agree bit for bit.
    std::vector<double> work(square_va_work_size(n));
    return square_dexterous_velocity(int(A.rows()), n, A.data(), J.data(), lo.data(), hi.data(),
                                     st.rank_tol, work.data(), flat);
}


}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_tendon_polytope(int m, int n, const double *A, const double *s_min,
                                      const double *s_max, const int *independent,
                                      const tendon_settings *settings, int *independent_out,
                                      tendon_polytope *out, tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, kNoJacobian, nullptr, Limits::speed, s_min, s_max, settings,
            [&] { require_ptr(out, "out"); },
            [&](const CheckedInputs &in) {
                std::vector<int> used;
                const Polytope P = tendon_space_polytope(in.A, in.lo, in.hi, independent, in.st, used);
                if (independent_out) std::copy(used.begin(), used.end(), independent_out);
                write_polytope(P, out);
            });
    });
}

TENDON_API int tendon_velocity_polytope(int m, int n, const double *A, int d, const double *J,
                                        const double *s_min, const double *s_max,
                                        const tendon_settings *settings, tendon_polytope *out,
                                        tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, d, J, Limits::speed, s_min, s_max, settings, [&] { require_ptr(out, "out"); },
            [&](const CheckedInputs &in) { write_polytope(velocity_polytope(in.A, in.J, in.lo, in.hi, in.st), out); });
    });
}

TENDON_API int tendon_dexterous_velocity(int m, int n, const double *A, int d, const double *J,
                                         const double *s_min, const double *s_max,
                                         const tendon_settings *settings, double *v_a, int *flat,
                                         tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, d, J, Limits::speed, s_min, s_max, settings, [&] { require_ptr(v_a, "v_a"); },
            [&](const CheckedInputs &in) {
                bool f = false;
                *v_a = dexterous_velocity(in.A, in.J, in.lo, in.hi, in.st, &f);
                if (flat) *flat = f;
            });
    });
}

}  // extern "C"
