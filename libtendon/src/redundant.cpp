// v_a for redundant fingers (d < n) as a minimum of support values over a
// design-fixed candidate set of facet normals (docs/methods.md):
//   every facet of S_v = J P is the image of a face G of P whose edge
//   directions map onto d-1 independent vectors J e, so its unit normal u is
//   orthogonal to d-1 of the images J e of P's edge directions; and for every
//   unit u the support value h(u) = max_v u . (J v) over P's vertices is
//   >= v_a, with equality at the closest facet. Hence
//     v_a = min over candidate normals u of h(u),
//   the candidates being +-(J e)^perp (d = 2) and +-(J e1 x J e2) (d = 3).
// Candidates from nearly parallel images are noisy but still unit vectors, so
// they can only give upper bounds, never a wrong minimum.
#include "redundant.hpp"

#include "box_polytope.hpp"
#include "polytope.hpp"
#include "norms.hpp"
#include "rank.hpp"
#include "support.hpp"

#include <algorithm>
#include <limits>

namespace tendon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Caps on the design-fixed candidate set (beyond them the exact path runs).
constexpr double kMaxSubsets = 20000.0;
constexpr long kMaxPairs = 200000;
// Above this many candidate normals per configuration (C(ne, 2) for d = 3,
// ne for d = 2, ne <= C(m, n - 1)) v_a comes from support queries instead,
// for single calls and maps alike (so that both agree bit for bit): about
// 0.1-0.2 ms per configuration from (8, 5, 3) to (50, 7, 3), where 1000
// candidates cost as much with their design data, and (10, 7, 3)'s 21 945
// cost more than the whole S_v (make bench, docs/benchmarks.md).
constexpr double kMaxCandidates = 1000.0;

// The candidate normals per configuration for kept non-zero rows.
double candidate_count(int kept, int n, int d) {
    const double ne = binomial(kept, n - 1);
    return d == 3 ? ne * (ne - 1.0) / 2.0 : d == 2 ? ne : 1.0;
}

// Unit row i of A (its direction), or false for a zero row.
bool unit_row(const CMap &A, int i, double *out) {
    const int n = int(A.cols());
    const auto row = [&](int j) { return A(i, j); };
    const double big = max_abs(n, row);
    if (!(big > 0.0)) return false;
    const double s = norm_over(n, big, row);
    for (int j = 0; j < n; ++j) out[j] = A(i, j) / big / s;
    return true;
}

// e with its largest entry made positive (the first of equal ones).
void canonical_sign(double *e, int n) {
    int k = 0;
    for (int j = 1; j < n; ++j)
        if (std::abs(e[j]) > std::abs(e[k])) k = j;
    if (e[k] < 0.0)
        for (int j = 0; j < n; ++j) e[j] = -e[j];
}

bool already_in(const std::vector<double> &E, int ne, const double *e, int n) {
    for (int r = 0; r < ne; ++r) {
        double diff = 0.0;
        for (int j = 0; j < n; ++j) diff = std::max(diff, std::abs(E[r * n + j] - e[j]));
        if (diff <= 1e-14) return true;
    }
    return false;
}

// The null vectors of every rank-(n-1) subset of n-1 unit rows U (kept x n),
// canonical sign, each once: a superset of P's edge directions.
void edge_directions(const RowMat &U, double rank_tol, RedundantDesign &D) {
    const int n = int(U.cols()), kept = int(U.rows());
    std::vector<int> idx(n - 1);
    for (int i = 0; i < n - 1; ++i) idx[i] = i;
    Mat S(n - 1, n);
    std::vector<double> e(n);
    do {
        for (int r = 0; r < n - 1; ++r) S.row(r) = U.row(idx[r]);
        Eigen::JacobiSVD<Mat> svd(S, Eigen::ComputeFullV);
        const Vec &sv = svd.singularValues();
        if (!(sv[0] > 0.0) || !(sv[n - 2] > rank_tol * sv[0])) continue;
        for (int j = 0; j < n; ++j) e[j] = svd.matrixV()(j, n - 1);
        canonical_sign(e.data(), n);
        if (already_in(D.E, D.ne, e.data(), n)) continue;
        D.E.insert(D.E.end(), e.begin(), e.end());
        ++D.ne;
    } while (next_combination(idx, kept));
}

// P's vertices scaled by a power of two (largest entry in [1, 2)) and their
// singular-value ratio; false when P is flat or has no usable vertices.
bool design_vertices(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st,
                     RedundantDesign &D) {
    const Polytope P = box_polytope(Mat(A), lo, hi, st);
    if (P.flat || P.vertices.rows() < D.n + 1 || !P.vertices.allFinite()) return false;
    const double big = P.vertices.cwiseAbs().maxCoeff();
    if (!(big > 0.0)) return false;
    D.eV = std::ilogb(big);
    D.nv = int(P.vertices.rows());
    D.V.resize(size_t(D.nv) * D.n);
    for (int v = 0; v < D.nv; ++v)
        for (int j = 0; j < D.n; ++j) D.V[v * D.n + j] = std::ldexp(P.vertices(v, j), -D.eV);
    const Vec sv = singular_values(Eigen::Map<const RowMat>(D.V.data(), D.nv, D.n));
    D.rhoV = sv[0] > 0.0 ? sv[D.n - 1] / sv[0] : 0.0;
    return D.rhoV > 0.0;
}

}  // namespace

RedundantDesign redundant_design(const CMap &A, const Vec &lo, const Vec &hi, int d,
                                 const tendon_settings &st) {
    RedundantDesign D;
    D.n = int(A.cols());
    D.d = d;
    if (d < 1 || d >= D.n) return D;
    RowMat U(A.rows(), D.n);
    int kept = 0;
    for (int i = 0; i < A.rows(); ++i)
        if (unit_row(A, i, U.data() + kept * D.n)) ++kept;
    U.conservativeResize(kept, D.n);
    // Too many bases to enumerate: every configuration takes v_a from
    // support queries (support_dexterous_velocity).
    D.support = support_path(A, d, st);
    if (!D.support && candidate_count(kept, D.n, d) > kMaxCandidates) {
        // Where support queries apply at all (support_path's conditions
        // other than the size of the enumeration).
        tendon_settings any = st;
        any.max_combinations = 0.0;
        D.support = support_path(A, d, any);
    }
    if (D.support) return D;
    // P does not depend on J: an error here (too many bases, no well-conditioned
    // basis) is the one the polytope raises for every configuration.
    if (!design_vertices(A, lo, hi, st, D)) return D;
    if (d > 3 || kept < D.n || binomial(kept, D.n - 1) > kMaxSubsets) return D;
    edge_directions(U, st.rank_tol, D);
    if (d == 3 && long(D.ne) * (D.ne - 1) / 2 > kMaxPairs) return D;
    D.usable = d == 1 || D.ne >= d - 1;
    return D;
}

namespace {

// Largest and smallest of u . (X, Y, Z)[v] over the nv images (SoA, dim
// coordinates), four accumulators for instruction-level parallelism. Stops
// early once the partial hmax and -hmin are both >= bound: the candidate's
// min(h(u), h(-u)) is then >= bound, so it cannot lower a minimum that is
// already at bound, while one that can is never stopped (its partial values
// stay below its full ones). The minimum is the same, bit for bit.
template <int DIM>
inline void support_pair(const double *X, int nv, const double *u, double bound, double &hmax,
                         double &hmin) {
    const double *Y = X + nv, *Z = X + 2 * nv;
    double mx[4] = {-kInf, -kInf, -kInf, -kInf}, mn[4] = {kInf, kInf, kInf, kInf};
    int v = 0;
    for (; v + 4 <= nv; v += 4) {
        for (int l = 0; l < 4; ++l) {
            double t = u[0] * X[v + l];
            if (DIM > 1) t += u[1] * Y[v + l];
            if (DIM > 2) t += u[2] * Z[v + l];
            mx[l] = t > mx[l] ? t : mx[l];
            mn[l] = t < mn[l] ? t : mn[l];
        }
        if (v & 4) {  // every 8 images
            hmax = std::max(std::max(mx[0], mx[1]), std::max(mx[2], mx[3]));
            hmin = std::min(std::min(mn[0], mn[1]), std::min(mn[2], mn[3]));
            if (hmax >= bound && -hmin >= bound) return;
        }
    }
    for (; v < nv; ++v) {
        double t = u[0] * X[v];
        if (DIM > 1) t += u[1] * Y[v];
        if (DIM > 2) t += u[2] * Z[v];
        mx[0] = t > mx[0] ? t : mx[0];
        mn[0] = t < mn[0] ? t : mn[0];
    }
    hmax = std::max(std::max(mx[0], mx[1]), std::max(mx[2], mx[3]));
    hmin = std::min(std::min(mn[0], mn[1]), std::min(mn[2], mn[3]));
}

// Candidate directions are normalised a block at a time, apart from their
// support loops: the square root and division of one then do not wait on
// the (early-exit) branch of the loop before it.
constexpr int kBlock = 32;

// min(h(u), h(-u)) folded into va for the count candidate directions c (not
// unit) of a block.
template <int DIM>
inline void fold_block(const double *X, int nv, const double (*c)[3], int count, double &va) {
    double inv[kBlock];
    bool normal[kBlock];
    for (int i = 0; i < count; ++i) {
        double s = 0.0;
        for (int l = 0; l < DIM; ++l) s += c[i][l] * c[i][l];
        normal[i] = s > 0.0 && std::isfinite(s);  // else J e = 0 or J e1 || J e2: no normal
        inv[i] = 1.0 / std::sqrt(s);
    }
    for (int i = 0; i < count; ++i) {
        if (!normal[i]) continue;
        double u[3] = {0.0, 0.0, 0.0};
        for (int l = 0; l < DIM; ++l) u[l] = c[i][l] * inv[i];
        double hmax, hmin;
        support_pair<DIM>(X, nv, u, va, hmax, hmin);
        va = std::min(va, std::min(hmax, -hmin));
    }
}

// The minimum support value over the candidates, for J' (scaled) whose
// vertex images are X (SoA) and edge images W (ne x d).
template <int DIM>
double candidate_minimum(const RedundantDesign &D, const double *X, const double *W) {
    double va = kInf, c[kBlock][3] = {};
    int count = 0;
    auto add = [&](double x, double y, double z) {
        c[count][0] = x;
        c[count][1] = y;
        c[count][2] = z;
        if (++count == kBlock) {
            fold_block<DIM>(X, D.nv, c, count, va);
            count = 0;
        }
    };
    if (DIM == 1) {
        add(1.0, 0.0, 0.0);
    } else if (DIM == 2) {
        for (int e = 0; e < D.ne; ++e) add(-W[2 * e + 1], W[2 * e], 0.0);
    } else {
        for (int a = 0; a < D.ne; ++a)
            for (int b = a + 1; b < D.ne; ++b) {
                const double *p = W + 3 * a, *q = W + 3 * b;
                add(p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]);
            }
    }
    fold_block<DIM>(X, D.nv, c, count, va);
    return va;
}

// A lower bound of (sigma_min / sigma_max)^2 of J' (d x n): det(G) / tr(G)^d
// for G = J' J'^T (det = prod lambda <= lambda_min lambda_max^(d-1), tr >= lambda_max).
double gram_ratio_bound(int d, int n, const double *J) {
    double G[9];
    for (int a = 0; a < d; ++a)
        for (int b = 0; b < d; ++b) {
            double s = 0.0;
            for (int j = 0; j < n; ++j) s += J[a * n + j] * J[b * n + j];
            G[a * d + b] = s;
        }
    if (d == 1) return G[0] > 0.0 ? 1.0 : 0.0;
    double det, tr;
    if (d == 2) {
        det = G[0] * G[3] - G[1] * G[2];
        tr = G[0] + G[3];
        return tr > 0.0 ? det / (tr * tr) : 0.0;
    }
    det = G[0] * (G[4] * G[8] - G[5] * G[7]) - G[1] * (G[3] * G[8] - G[5] * G[6]) +
          G[2] * (G[3] * G[7] - G[4] * G[6]);
    tr = G[0] + G[4] + G[8];
    return tr > 0.0 ? det / (tr * tr * tr) : 0.0;
}

}  // namespace

bool redundant_fast_va(const RedundantDesign &D, const double *J, const tendon_settings &st,
                       double *work, double &va) {
    if (!D.usable) return false;
    const int n = D.n, d = D.d;
    double jmax = 0.0;
    for (int e = 0; e < d * n; ++e) jmax = std::max(jmax, std::abs(J[e]));
    if (!(jmax > 0.0) || !std::isfinite(jmax)) return false;
    // J' = J / 2^eJ with its largest entry in [1, 2): exact, and v_a scales with J.
    const int eJ = exponent_of(jmax);
    double *Js = work, *X = work + d * n, *W = X + d * D.nv;
    const Pow2 down(-eJ);
    for (int e = 0; e < d * n; ++e) Js[e] = down(J[e]);
    // The polytope calls S_v flat when sigma_min/sigma_max of J is not above
    // rank_tol, or that of J V^T (>= rho_J rho_V) not above vertex_tol: decide
    // here only with a margin of 1e3 on both, and well above the bound's own
    // rounding (1e-12 on the squared ratio).
    const double ratio2 = gram_ratio_bound(d, n, Js);
    const double need = 1e3 * std::max(st.rank_tol, st.vertex_tol / D.rhoV);
    if (!(ratio2 > 1e-12) || !(ratio2 > need * need)) return false;
    for (int c = 0; c < d; ++c)
        for (int v = 0; v < D.nv; ++v) {
            double s = 0.0;
            for (int j = 0; j < n; ++j) s += Js[c * n + j] * D.V[v * n + j];
            X[c * D.nv + v] = s;
        }
    for (int e = 0; e < D.ne; ++e)
        for (int c = 0; c < d; ++c) {
            double s = 0.0;
            for (int j = 0; j < n; ++j) s += Js[c * n + j] * D.E[e * n + j];
            W[e * d + c] = s;
        }
    double m;
    if (d == 1) m = candidate_minimum<1>(D, X, W);
    else if (d == 2) m = candidate_minimum<2>(D, X, W);
    else m = candidate_minimum<3>(D, X, W);
    if (!std::isfinite(m)) return false;
    // 0 is in P, so every support value is >= 0 up to rounding (origin on a facet).
    va = std::ldexp(std::max(0.0, m), eJ + D.eV);
    return true;
}

double redundant_dexterous_velocity(const RedundantDesign &D, const CMap &A, const CMap &J,
                                    const Vec &lo, const Vec &hi, const tendon_settings &st,
                                    double *work, bool *flat) {
    double va = 0.0;
    if (redundant_fast_va(D, J.data(), st, work, va)) {
        if (flat) *flat = false;
        return va;
    }
    // Near or at a singularity: the polytope's own rule. A rank-deficient J
    // makes S_v flat before any hull is built.
    if (jacobian_rank(J, st.rank_tol) < int(J.rows())) {
        if (flat) *flat = true;
        return 0.0;
    }
    // Beyond the enumeration of P's vertices: v_a from support queries alone.
    if (D.support) return support_dexterous_velocity(A, J, lo, hi, st, flat);
    const Polytope P = velocity_polytope(A, J, lo, hi, st);
    if (flat) *flat = P.flat;
    return P.inscribed_radius;
}

}  // namespace tendon
