// Force capability (docs/force.md): the force polytope
// F = { f : J^T f = A^T t, lo <= t <= hi }, the dexterous force f_a and the
// force ellipsoid.
//
// Z = A^T [lo, hi] is a zonotope in R^n, full-dimensional as A has rank n.
// Its facets are exactly the hyperplanes spanned by n-1 linearly independent
// rows a_i (generators): for each such normal nu the offsets are
// h(+-nu) = sum_i max(+-nu.a_i lo_i, +-nu.a_i hi_i). With those K rows
// N tau <= b, F = { f : (N J^T) f <= b }, an H-representation in R^d.
//  - d = n, J invertible: F = J^-T Z; its vertices are J^-T times Z's
//    vertices, the corners A^T t of the tension box that are extreme (each
//    with its tension vector t for free), and every row of N is a facet.
//  - d < n: vertices are the basic solutions of d tight rows of N J^T (as
//    box_polytope does), facets the rows whose tight vertices span d-1
//    dimensions; a vertex's tensions are fixed by the face of Z its torque
//    lies on and the rest is a small exact basic-solution problem.
//  - rank J < d (the velocity side's singularity test): F contains a line
//    along null(J^T) when non-empty; it is reported unbounded, and its
//    emptiness, origin and margins come from the bounded set in range(J).
//
// Z is in zonotope.cpp, the slice { f : G f <= b } in force_slice.cpp, a
// vertex's tensions in tensions.cpp.
#include "force.hpp"

#include "ellipsoid.hpp"
#include "force_slice.hpp"
#include "rank.hpp"
#include "small_matrix.hpp"
#include "tensions.hpp"
#include "zonotope.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

namespace tendon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- measures --------------------------------------------------------------------

struct OriginInfo {
    int origin = TENDON_ORIGIN_INTERIOR;
    double f_a = kInf;  // min_k b_k / |J N_k^T| over non-zero rows (inf if none)
    bool empty = false; // a zero row with b_k < 0: J^T f never meets Z
};

// g[k] = |Js N_k^T| for every row k of Z (Js d x n, row-major); returns the
// largest. Rows come in pairs (nu, -nu) and negation is exact, so the pair's
// second row has the first's value, bit for bit: computed once (maps). NN > 0
// fixes n at compile time (unrolled loops for the common fingers).
template <int NN>
double row_image_norms(const ZonoH &Z, const double *Js, int d, int n_rt, double *g) {
    const int n = NN > 0 ? NN : n_rt;
    double gmax = 0.0;
    for (int k = 0; k < Z.rows(); k += 2) {
        const double *nu = Z.N.data() + size_t(k) * n;
        double sum = 0.0;
        for (int r = 0; r < d; ++r) {
            double x = 0.0;
            for (int c = 0; c < n; ++c) x += Js[r * n + c] * nu[c];
            sum += x * x;
        }
        g[k] = g[k + 1] = std::sqrt(sum);
        gmax = std::max(gmax, g[k]);
    }
    return gmax;
}

// g: scratch of Z.rows() doubles (the caller's, so maps allocate nothing).
OriginInfo origin_info(const ZonoH &Z, const CMap &J, const tendon_settings &st, double *g) {
    OriginInfo o;
    const double rank_tol = st.rank_tol, tol = st.vertex_tol * Z.scale;
    // |J N_k^T| on J scaled by a power of two (exact): the squares of a J of
    // 1e-200 underflowed to 0 and every row looked constraint-free (f_a inf).
    const int d = int(J.rows()), n = int(J.cols());
    double Js[kMaxJoints * kMaxJoints];  // d <= n <= kMaxJoints
    const Pow2 up(scale_to_unit(J.data(), d * n, Js));
    const double gmax = n == 3   ? row_image_norms<3>(Z, Js, d, n, g)
                        : n == 4 ? row_image_norms<4>(Z, Js, d, n, g)
                                 : row_image_norms<0>(Z, Js, d, n, g);
    double bmin = kInf;
    for (int k = 0; k < Z.rows(); k += 2) {
        const double b0 = Z.b[k], b1 = Z.b[k + 1];
        if (!(g[k] > rank_tol * gmax)) {
            if (b0 < -tol || b1 < -tol) o.empty = true;
            continue;
        }
        const double b = std::min(b0, b1);
        bmin = std::min(bmin, b);
        // Rounded division by the pair's common g > 0 is monotone in the
        // offset: the smaller offset's quotient is the smaller, bit for bit.
        o.f_a = std::min(o.f_a, b / up(g[k]));
    }
    if (o.empty || bmin < -tol) {
        o.origin = TENDON_ORIGIN_EXTERIOR;
        o.f_a = 0.0;
    } else if (!(bmin > tol)) {
        o.origin = TENDON_ORIGIN_BOUNDARY;
        o.f_a = 0.0;
    }
    return o;
}

// The velocity side's singularity test: square J by its 1-norm condition
// number (square_jacobian_singular), otherwise by singular values. Returns
// the rank to use.
int force_jacobian_rank(const CMap &J, const tendon_settings &st) {
    const int d = int(J.rows()), n = int(J.cols());
    if (d != n) return numerical_rank(Mat(J), st.rank_tol);
    const Small Js = J;
    const Eigen::PartialPivLU<Small> lu(Js);
    const Small inv = lu.inverse();
    // The test passes over a NaN column sum, and Eigen's inverse of an exactly
    // singular J is NaN: that J is singular too.
    if (inv.allFinite() && !square_jacobian_singular(d, Js.data(), inv.data(), st.rank_tol)) return d;
    return std::min(numerical_rank(Mat(J), st.rank_tol), d - 1);
}

void finish(ForcePolytope &F) {
    F.max_norm = 0.0;
    for (int v = 0; v < F.vertices.rows(); ++v) F.max_norm = std::max(F.max_norm, F.vertices.row(v).stableNorm());
    if (F.empty) {
        F.bounded = true;
        F.origin = TENDON_ORIGIN_EXTERIOR;
        F.inscribed_radius = 0.0;
        F.capacity_margin = -kInf;
        return;
    }
    if (F.flat) {
        F.inscribed_radius = 0.0;
        F.capacity_margin = F.origin == TENDON_ORIGIN_EXTERIOR ? -kInf : 0.0;
    } else if (F.bounded) {
        F.capacity_margin = F.offsets.size() ? F.offsets.minCoeff() : 0.0;
    }
    if (!F.bounded) F.max_norm = kInf;
}

// Facet f of F from row k of Z: normal J N_k^T / |.|, offset b_k / |.|.
void facets_from_rows(const ZonoH &Z, const CMap &J, const std::vector<int> &rows, ForcePolytope &F) {
    const int d = int(J.rows());
    F.normals.resize(rows.size(), d);
    F.offsets.resize(rows.size());
    // On J scaled by a power of two (exact): |J N^T|^2 of a J of 1e300 overflowed.
    const double jmax = J.cwiseAbs().maxCoeff();
    const Pow2 down(jmax > 0.0 ? -std::ilogb(jmax) : 0), up(jmax > 0.0 ? std::ilogb(jmax) : 0);
    for (size_t f = 0; f < rows.size(); ++f) {
        double len2 = 0.0;
        for (int r = 0; r < d; ++r) {
            double x = 0.0;
            for (int c = 0; c < J.cols(); ++c) x += down(J(r, c)) * Z.N(rows[f], c);
            F.normals(f, r) = x;
            len2 += x * x;
        }
        const double len = std::sqrt(len2);
        F.normals.row(f) /= len;
        F.offsets[f] = Z.b[rows[f]] / up(len);
    }
}

void square_case(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, const ZonoH &Z,
                 const tendon_settings &st, ForcePolytope &F) {
    RowMat T;
    zonotope_vertices(A, lo, hi, Z, st, T, F.tensions);
    // Z is full-dimensional, so it has vertices; none means the face test
    // could not resolve them (tension ranges far apart in size, found by
    // fuzzing: t_max 1.9e-301 beside 5).
    if (T.rows() == 0)
        fail(TENDON_E_NUMERICAL,
             "force polytope: no tension corner is resolved as a vertex (tension ranges too far apart)");
    const Small Jt = J.transpose();
    const Eigen::PartialPivLU<Small> lu(Jt);
    F.vertices = RowMat(lu.solve(T.transpose()).transpose());
    if (!F.vertices.allFinite()) fail(TENDON_E_NUMERICAL, "a force polytope vertex exceeds the double range");
    F.affine_dim = F.dim;
    const double tol = st.vertex_tol * Z.scale;
    std::vector<int> rows(Z.rows());
    F.facets.resize(Z.rows());
    for (int k = 0; k < Z.rows(); ++k) {
        std::vector<int> &tight = F.facets[k];
        tight.reserve(T.rows());
        for (int v = 0; v < T.rows(); ++v)
            if (std::abs(row_dot(Z.N, k, T.data() + size_t(v) * T.cols()) - Z.b[k]) <= tol) tight.push_back(v);
        rows[k] = k;
    }
    facets_from_rows(Z, J, rows, F);
    check_tensions(A, lo, hi, T, F.tensions, Z.scale);
}

RowMat zono_rows(const ZonoH &Z) { return Z.N.topRows(Z.rows()); }

void slice_case(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, const ZonoH &Z,
                const tendon_settings &st, ForcePolytope &F) {
    const RowMat G = zono_rows(Z) * J.transpose();
    const Vec b = Eigen::Map<const Vec>(Z.b.data(), Z.rows());
    HPoly P = hpolytope(G, b, st.vertex_tol * Z.scale, st);
    F.empty = P.empty;
    F.flat = P.flat;
    F.affine_dim = P.affine_dim;
    F.vertices = P.V;
    F.facets = P.facets;
    facets_from_rows(Z, J, P.facet_rows, F);
    const RowMat T = P.V * J;  // rows tau = J^T f
    F.tensions.resize(P.V.rows(), A.rows());
    for (int v = 0; v < P.V.rows(); ++v)
        F.tensions.row(v) = vertex_tensions(A, lo, hi, Z, T.row(v).transpose(), st).transpose();
    check_tensions(A, lo, hi, T, F.tensions, Z.scale);
}

// rank J = r < d: F = { U_r y + z : z in null(J^T), (N V_r S_r) y <= b }.
void singular_case(const CMap &J, const ZonoH &Z, int r, const tendon_settings &st, ForcePolytope &F) {
    F.bounded = false;
    F.affine_dim = F.dim;
    if (r == 0) {  // J = 0: F = R^d or empty
        F.empty = *std::min_element(Z.b.begin(), Z.b.end()) < -st.vertex_tol * Z.scale;
        if (!F.empty) F.capacity_margin = kInf;
        return;
    }
    Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeThinV);
    const Mat VS = svd.matrixV().leftCols(r) * svd.singularValues().head(r).asDiagonal();
    const RowMat G = zono_rows(Z) * VS;
    const Vec b = Eigen::Map<const Vec>(Z.b.data(), Z.rows());
    HPoly P = hpolytope(G, b, st.vertex_tol * Z.scale, st);
    F.empty = P.empty;
    F.flat = P.flat;
    if (P.empty) F.affine_dim = -1;
    else F.affine_dim = P.affine_dim + F.dim - r;
    if (P.empty || P.flat) return;
    // Margins of the bounded set in range(J): the facets' distances.
    double margin = kInf;
    for (int k : P.facet_rows) margin = std::min(margin, b[k] / G.row(k).norm());
    F.capacity_margin = margin;
}

void require_force_exponent(int k) {
    if (k < -1000 || k > 1000)
        fail(TENDON_E_NUMERICAL,
             format("force polytope: the force scale max|A| max(t_max) / max|J| = 2^%d is outside "
                    "the double range; express A, J or the tension limits in other units",
                    k));
}

// F(A, J, [lo, hi]) = 2^(ea + et - ej) F(A 2^-ea, J 2^-ej, [lo, hi] 2^-et),
// with tensions 2^et: exact in binary, and on unit-size data no row norm,
// support value or cofactor under- or overflows (an A of 1e-170 squares to
// zero and would seem to have no generators at all).
struct UnitScaled {
    int ea, ej, et;
    RowMat A, J;
    Vec lo, hi;
    UnitScaled(const CMap &A_, const CMap &J_, const Vec &lo_, const Vec &hi_)
        : ea(pow2_exponent(A_)), ej(pow2_exponent(J_)), et(pow2_exponent(hi_.transpose())),
          A(A_.unaryExpr(Pow2(-ea))), J(J_.unaryExpr(Pow2(-ej))), lo(lo_.unaryExpr(Pow2(-et))),
          hi(hi_.unaryExpr(Pow2(-et))) {}
    // Forces of the unit problem are of order one: beyond 2^+-1000 the
    // caller's forces leave the normal double range (a tension of 1e-300 N
    // through a J of 1e180 gives 1e-480 N, which rounds to zero).
    void require_representable() const { require_force_exponent(force_exponent()); }
    CMap Am() const { return CMap(A.data(), A.rows(), A.cols()); }
    CMap Jm() const { return CMap(J.data(), J.rows(), J.cols()); }
    int force_exponent() const { return ea + et - ej; }
};

// A force (or force-set measure) back in the caller's units; one that leaves
// the double range is refused rather than returned as inf.
double force_in_units(double f, const Pow2 &up) {
    const double v = up(f);
    if (std::isfinite(f) && !std::isfinite(v))
        fail(TENDON_E_NUMERICAL,
             "force polytope: tip forces exceed the double range (express A, J or the tension "
             "limits in other units)");
    return v;
}

// The same for a measure of the whole set (its largest vertex, f_a): one
// that the scaling takes from non-zero to below the normal range (the force
// scale max|A| max(t_max) / max|J| can be in range while the set is not,
// e.g. the long row of A with the tiny limit) would come back as 0, the
// vertices as the origin. Refused, as beyond the range.
double force_measure_in_units(double f, const Pow2 &up) {
    const double v = force_in_units(f, up);
    if (f != 0.0 && !(std::abs(v) >= DBL_MIN))
        fail(TENDON_E_NUMERICAL,
             format("force polytope: tip forces fall below the double range (about 2^%d); express "
                    "A, J or the tension limits in other units",
                    std::ilogb(f) + up.e));
    return v;
}

// Clamped to the caller's limits: scaling a subnormal limit is not exact, a
// tension at its limit in the unit problem may round just outside it.
void scale_back(const UnitScaled &u, const Vec &lo, const Vec &hi, ForcePolytope &F) {
    const Pow2 up(u.force_exponent()), tension(u.et);
    F.vertices = F.vertices.unaryExpr([&](double v) { return force_in_units(v, up); });
    F.offsets = F.offsets.unaryExpr([&](double v) { return force_in_units(v, up); });
    for (int v = 0; v < F.tensions.rows(); ++v)
        for (int i = 0; i < F.tensions.cols(); ++i)
            F.tensions(v, i) = std::clamp(tension(F.tensions(v, i)), lo[i], hi[i]);
    F.inscribed_radius = force_in_units(F.inscribed_radius, up);
    F.max_norm = force_measure_in_units(F.max_norm, up);
    F.capacity_margin = force_in_units(F.capacity_margin, up);
}

ForcePolytope unit_force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                  const tendon_settings &st) {
    const int d = int(J.rows());
    const int r = force_jacobian_rank(J, st);
    // Refused before Z's C(m, n-1) subsets are spent on a request the
    // corner enumeration cannot answer.
    if (r == d && d == int(A.cols())) {
        const int q = int(corner_generators(A).size()), n = int(A.cols());
        require_corners_within(q, 2.0 * binomial(q, n - 1), n, st);
    }
    const ZonoH Z = zonotope_facets(A, lo, hi, st);
    ForcePolytope F;
    F.dim = d;
    std::vector<double> g(Z.rows());
    const OriginInfo o = origin_info(Z, J, st, g.data());
    F.origin = o.origin;
    F.inscribed_radius = o.f_a;
    if (r < d) singular_case(J, Z, r, st, F);
    else if (d == int(A.cols())) square_case(A, J, lo, hi, Z, st, F);
    else slice_case(A, J, lo, hi, Z, st, F);
    finish(F);
    return F;
}

void require_supported_joints(const CMap &A) {
    if (A.cols() > kMaxJoints)
        fail(TENDON_E_DIMENSION,
             format("force polytope: n = %d joints, at most %d supported", int(A.cols()), kMaxJoints));
}

}  // namespace

ForcePolytope force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                             const tendon_settings &st) {
    require_supported_joints(A);
    const UnitScaled u(A, J, lo, hi);
    u.require_representable();
    ForcePolytope F = unit_force_polytope(u.Am(), u.Jm(), u.lo, u.hi, st);
    scale_back(u, lo, hi, F);
    return F;
}

// f_a as two halves, the design's (once) and the configuration's (per J),
// so a map and a single call run the same operations: A and the limits are
// scaled by 2^-ea and 2^-et, J by 2^-ej, exactly as UnitScaled does.
ForceDesign force_design(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st) {
    require_supported_joints(A);
    ForceDesign D;
    D.ea = pow2_exponent(A);
    D.et = pow2_exponent(hi.transpose());
    const RowMat As = A.unaryExpr(Pow2(-D.ea));
    const Vec los = lo.unaryExpr(Pow2(-D.et)), his = hi.unaryExpr(Pow2(-D.et));
    D.Z = zonotope_facets(CMap(As.data(), As.rows(), As.cols()), los, his, st);
    return D;
}

int force_design_work_size(const ForceDesign &D, int d, int n) { return d * n + D.Z.rows(); }

double dexterous_force_at(const ForceDesign &D, const CMap &J, const tendon_settings &st,
                          double *work, int *origin) {
    const int d = int(J.rows()), n = int(J.cols());
    double *Js = work;
    const int ej = scale_to_unit(J.data(), d * n, Js);
    require_force_exponent(D.ea + D.et - ej);
    const OriginInfo o = origin_info(D.Z, CMap(Js, d, n), st, work + d * n);
    if (origin) *origin = o.origin;
    return force_measure_in_units(o.f_a, Pow2(D.ea + D.et - ej));
}

double dexterous_force(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                       const tendon_settings &st, int *origin) {
    require_supported_joints(A);
    // The force scale is refused before the zonotope is built, as force_polytope does.
    require_force_exponent(pow2_exponent(A) + pow2_exponent(hi.transpose()) - pow2_exponent(J));
    const ForceDesign D = force_design(A, lo, hi, st);
    std::vector<double> work(force_design_work_size(D, int(J.rows()), int(J.cols())));
    return dexterous_force_at(D, J, st, work.data(), origin);
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_force_polytope(int m, int n, const double *A, int d, const double *J,
                                     const double *t_min, const double *t_max,
                                     const tendon_settings *settings, tendon_force_set *out,
                                     tendon_error *err) {
    return guard(err, [&] {
        require_ptr(out, "out");
        checked_inputs(
            m, n, A, d, J, Limits::tension, t_min, t_max, settings, [] {},
            [&](const CheckedInputs &in) { write_polytope(force_polytope(in.A, in.J, in.lo, in.hi, in.st), m, out); });
    });
}

TENDON_API int tendon_dexterous_force(int m, int n, const double *A, int d, const double *J,
                                      const double *t_min, const double *t_max,
                                      const tendon_settings *settings, double *f_a, int *origin,
                                      tendon_error *err) {
    return guard(err, [&] {
        require_ptr(f_a, "f_a");
        checked_inputs(
            m, n, A, d, J, Limits::tension, t_min, t_max, settings, [] {},
            [&](const CheckedInputs &in) { *f_a = dexterous_force(in.A, in.J, in.lo, in.hi, in.st, origin); });
    });
}

// The force ellipsoid is the polar of the velocity ellipsoid of (W A, J):
// S = J ((WA)^T (WA))^-1 J^T is the same matrix, its semi-axes are the
// reciprocals along the same axes.
TENDON_API int tendon_force_ellipsoid(int m, int n, const double *A, int d, const double *J,
                                      const double *weights, const tendon_settings *settings,
                                      double *radii, double *axes, double *shape,
                                      tendon_ellipsoid_summary *summary, tendon_error *err) {
    return guard(err, [&] {
        check_A_J(m, n, A, d, J);
        const tendon_settings st = settings_or_default(settings);
        RowMat WA = CMap(A, m, n);
        if (weights) {
            require_finite(weights, m, "weights");
            for (int i = 0; i < m; ++i) {
                if (!(weights[i] > 0.0))
                    fail(TENDON_E_INVALID_ARGUMENT,
                         format("tension scale weights[%d] = %g must be > 0", i, weights[i]));
                WA.row(i) *= weights[i];
            }
            if (!WA.allFinite())
                fail(TENDON_E_NUMERICAL,
                     "force ellipsoid: weights x A exceeds the double range; express the tension "
                     "scales in other units");
        }
        const CMap WAm(WA.data(), m, n), Jm(J, d, n);
        require_rank(WAm, st.rank_tol);
        const EllipsoidResult e = velocity_ellipsoid(WAm, Jm, st);
        const double inf = std::numeric_limits<double>::infinity();
        Vec r(d);
        Mat ax(d, d);
        for (int k = 0; k < d; ++k) {  // ascending velocity radii = descending force radii
            const int src = d - 1 - k;
            r[k] = src < e.rank ? 1.0 / e.radii[src] : inf;
            ax.col(k) = e.axes.col(src);
        }
        if (radii) std::copy(r.data(), r.data() + d, radii);
        if (axes) MMap(axes, d, d) = ax;
        if (shape) MMap(shape, d, d) = e.shape;
        if (summary) {
            const bool full = e.rank == d;
            const double vol = full ? std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0) * r.prod() : inf;
            *summary = tendon_ellipsoid_summary{e.rank, vol, full ? r[0] / r[d - 1] : inf};
        }
    });
}

}  // extern "C"
