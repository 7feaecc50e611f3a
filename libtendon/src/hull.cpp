// qhull (reentrant, libqhull_r) behind one call. qhull reports its errors by
// a return code (it longjmps back into qh_new_qhull) and writes their text to
// an error FILE*: here a memory stream, read back into the exception, so that
// the library never prints. QHULL_LIB_CHECK is not used: on a mismatch it
// calls exit().
#include "hull.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

namespace tendon {

namespace {

// A memory stream for qhull's messages, closed and freed on every path.
struct ErrorStream {
    char *buf = nullptr;
    size_t len = 0;
    FILE *f = nullptr;
    ErrorStream() : f(open_memstream(&buf, &len)) {}
    ~ErrorStream() {
        if (f) std::fclose(f);
        std::free(buf);
    }
    std::string first_line() {
        if (!f) return "";
        std::fflush(f);
        std::string s(buf ? buf : "", len);
        const size_t nl = s.find('\n');
        return nl == std::string::npos ? s : s.substr(0, nl);
    }
};

// qhull's facets copied out of its structures (qh is live).
std::vector<HullFacet> copy_facets(qhT *qh, const RowMat &W) {
    const int dim = int(W.cols()), k = int(W.rows());
    std::vector<HullFacet> out;
    facetT *facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
        HullFacet F;
        F.normal.assign(facet->normal, facet->normal + dim);
        // The offset from the points themselves, not qhull's -facet->offset:
        // then no input row lies outside the halfspace by rounding.
        double b = -std::numeric_limits<double>::infinity();
        for (int i = 0; i < k; ++i) {
            double s = 0.0;
            for (int c = 0; c < dim; ++c) s += F.normal[c] * W(i, c);
            b = std::max(b, s);
        }
        F.offset = b;
        FOREACHvertex_(facet->vertices) F.points.push_back(qh_pointid(qh, vertex->point));
        std::sort(F.points.begin(), F.points.end());
        out.push_back(std::move(F));
    }
    return out;
}

}  // namespace

std::vector<HullFacet> qhull_facets(const RowMat &W) {
    const int dim = int(W.cols()), k = int(W.rows());
    // qhull sees the points scaled by a power of two to unit size (exact):
    // its determinants of points near 1e170 would overflow.
    const double big = W.size() ? W.cwiseAbs().maxCoeff() : 0.0;
    const Pow2 down(big > 0.0 && std::isfinite(big) ? -std::ilogb(big) : 0);
    std::vector<double> pts(size_t(k) * dim);
    for (int i = 0; i < k; ++i)
        for (int c = 0; c < dim; ++c) pts[size_t(i) * dim + c] = down(W(i, c));
    ErrorStream err;
    if (!err.f) fail(TENDON_E_NUMERICAL, "convex hull: no memory for qhull's message stream");
    qhT qh_qh;
    qhT *qh = &qh_qh;
    qh_zero(qh, err.f);
    char options[] = "qhull";
    const int code = qh_new_qhull(qh, dim, k, pts.data(), False, options, nullptr, err.f);
    std::vector<HullFacet> out;
    std::string msg;
    if (code == 0) {
        try {
            out = copy_facets(qh, W);
        } catch (...) {
            msg = "convex hull: out of memory copying qhull's facets";
        }
    } else {
        msg = err.first_line();
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (code != 0 || !msg.empty())
        fail(TENDON_E_NUMERICAL, format("convex hull of %d points in %d dimensions failed in qhull: %.160s",
                                        k, dim, msg.c_str()));
    return out;
}

}  // namespace tendon
