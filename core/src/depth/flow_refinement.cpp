#include "srs/depth/flow_refinement.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace srs {

namespace {

/// Zero-mean, unit-norm copy of a patch; false when it is flat. `centred`, when
/// given, receives the zero-mean patch before the scaling.
bool normalise(cv::Mat& patch, cv::Mat* centred = nullptr) {
    const cv::Scalar mean = cv::mean(patch);
    patch -= mean[0];
    if (centred)
        patch.copyTo(*centred);
    const double norm = cv::norm(patch);
    if (norm < 1e-6)
        return false;
    patch /= norm;
    return true;
}

/// 2-D Gauss-Newton alignment (Lucas-Kanade with gain and offset) of the f1
/// patch `t` (zero mean) against f2 around (x, y): minimises
/// Σ (t − a W(x + δx, y + δy) − b)² for δ, the gain a from the covariance, W
/// sampled bilinearly with central-difference gradients; up to `iterations`
/// steps, each below one pixel; with `fixedRow` in x only (the same sums).
/// False when the patch is flat, anticorrelated, the system is singular, a step
/// diverges or the window leaves the frame.
bool alignSubPixel(const cv::Mat& grey2, const cv::Mat& t, int r, int iterations, bool fixedRow,
                   double& x, double& y) {
    const int side = 2 * r + 1;
    const double count = static_cast<double>(side * side);
    const cv::Size wideSize(side + 2, side + 2);
    cv::Mat w;
    for (int it = 0; it < iterations; ++it) {
        if (x - r - 2 < 0 || y - r - 2 < 0 || x + r + 3 >= grey2.cols || y + r + 3 >= grey2.rows)
            return false;
        cv::getRectSubPix(grey2, wideSize,
                          cv::Point2f(static_cast<float>(x), static_cast<float>(y)), w, CV_32F);
        double sw = 0, sww = 0, stw = 0;                   // W and its products
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;  // gradients gx, gy
        double sxw = 0, syw = 0, stx = 0, sty = 0;
        for (int yy = 0; yy < side; ++yy) {
            const float* tp = t.ptr<float>(yy);
            const float* above = w.ptr<float>(yy);
            const float* here = w.ptr<float>(yy + 1);
            const float* below = w.ptr<float>(yy + 2);
            for (int xx = 0; xx < side; ++xx) {
                const double wv = here[xx + 1];
                const double gx = 0.5 * (here[xx + 2] - here[xx]);
                const double gy = 0.5 * (below[xx + 1] - above[xx + 1]);
                const double tv = tp[xx];
                sw += wv;
                sww += wv * wv;
                stw += tv * wv;
                sx += gx;
                sy += gy;
                sxx += gx * gx;
                syy += gy * gy;
                sxy += gx * gy;
                sxw += gx * wv;
                syw += gy * wv;
                stx += tv * gx;
                sty += tv * gy;
            }
        }
        // Centred sums (t already has zero mean).
        const double varW = sww - sw * sw / count;
        if (varW < 1e-9)
            return false;
        const double gain = stw / varW;
        if (!(gain > 0.0))
            return false;
        const double cxx = sxx - sx * sx / count, cyy = syy - sy * sy / count,
                     cxy = sxy - sx * sy / count;
        const double bx = stx / gain - (sxw - sx * sw / count);
        const double by = sty / gain - (syw - sy * sw / count);
        double dx = 0.0, dy = 0.0;
        if (fixedRow) {
            if (!(cxx > 1e-9))
                return false;
            dx = bx / cxx;
        } else {
            const double det = cxx * cyy - cxy * cxy;
            if (!(det > 1e-9 * (cxx + cyy) * (cxx + cyy)))
                return false;
            dx = (cyy * bx - cxy * by) / det;
            dy = (cxx * by - cxy * bx) / det;
        }
        if (!(std::abs(dx) < 1.0 && std::abs(dy) < 1.0))
            return false;
        x += dx;
        y += dy;
        if (std::abs(dx) < 1e-3 && std::abs(dy) < 1e-3)
            break;
    }
    return true;
}

}  // namespace

RefinedFlows refineFlows(const cv::Mat& grey1, const cv::Mat& grey2,
                         std::span<const FlowCorrespondence> flows,
                         const FlowRefinementParameters& parameters) {
    RefinedFlows out;
    out.flows.assign(flows.begin(), flows.end());
    out.correlation.assign(flows.size(), std::numeric_limits<float>::quiet_NaN());
    out.accepted.assign(flows.size(), 1);
    if (parameters.radius <= 0 || flows.empty())
        return out;
    CV_Assert(grey1.type() == CV_32F && grey2.type() == CV_32F && grey1.size() == grey2.size());
    const int r = parameters.radius;
    const int s = std::max(parameters.searchPx, 1);
    const cv::Size patchSize(2 * r + 1, 2 * r + 1);
    const cv::Size stripSize(2 * (r + s) + 1, 2 * r + 1);
    const auto inside = [&](float x, float y, int halfWidth) {
        return x - static_cast<float>(halfWidth) >= 0.f && y - static_cast<float>(r) >= 0.f &&
               x + static_cast<float>(halfWidth) + 1.f < static_cast<float>(grey1.cols) &&
               y + static_cast<float>(r) + 1.f < static_cast<float>(grey1.rows);
    };
    cv::Mat patch, strip, centred;  // centred: the f1 patch with zero mean, for the alignment
    const bool align = parameters.iterations > 0;
    const int side = 2 * r + 1;
    const double count = static_cast<double>(side * side);
    std::vector<double> score(static_cast<std::size_t>(2 * s + 1));
    for (std::size_t i = 0; i < flows.size(); ++i) {
        const auto& f = flows[i];
        if (!inside(f.x1, f.y1, r) || !inside(f.x2, f.y2, r + s))
            continue;
        cv::getRectSubPix(grey1, patchSize, cv::Point2f(f.x1, f.y1), patch, CV_32F);
        if (!normalise(patch, align ? &centred : nullptr))
            continue;
        // f2 around the match, at the same sub-pixel phase, one strip for all
        // offsets. The patch has zero mean and unit norm, so the ZNCC with a
        // window w is Σ p·w / sqrt(Σ w² − (Σ w)² / N).
        cv::getRectSubPix(grey2, stripSize, cv::Point2f(f.x2, f.y2), strip, CV_32F);
        int best = -1;
        for (int d = -s; d <= s; ++d) {
            double dot = 0.0, sum = 0.0, sumSq = 0.0;
            for (int y = 0; y < side; ++y) {
                const float* p = patch.ptr<float>(y);
                const float* w = strip.ptr<float>(y) + (d + s);
                for (int x = 0; x < side; ++x) {
                    dot += static_cast<double>(p[x]) * w[x];
                    sum += w[x];
                    sumSq += static_cast<double>(w[x]) * w[x];
                }
            }
            const double variance = sumSq - sum * sum / count;
            const auto k = static_cast<std::size_t>(d + s);
            score[k] = variance > 1e-12 ? dot / std::sqrt(variance) : -1.0;
            if (best < 0 || score[k] > score[static_cast<std::size_t>(best)])
                best = static_cast<int>(k);
        }
        const double peak = score[static_cast<std::size_t>(best)];
        out.correlation[i] = static_cast<float>(peak);
        out.accepted[i] = peak >= parameters.minCorrelation ? 1 : 0;
        double offset = best - s;
        if (best > 0 && best < 2 * s) {  // parabola through the peak and its neighbours
            const double a = score[static_cast<std::size_t>(best - 1)],
                         c = score[static_cast<std::size_t>(best + 1)];
            const double denominator = a - 2.0 * peak + c;
            if (denominator < 0.0)
                offset += std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
        } else {
            out.accepted[i] = 0;  // the best offset is at the search border: no peak found
        }
        double x2 = f.x2 + offset;
        double y2 = f.y2;
        if (out.accepted[i] && align) {
            // From the ZNCC peak, x and y together: a y2 off by its SURF
            // localisation shifts the best x of an oblique texture (aperture).
            double x = x2, y = y2;
            if (alignSubPixel(grey2, centred, r, parameters.iterations, parameters.fixedRow, x,
                              y) &&
                std::abs(x - x2) < 0.5 && std::abs(y - y2) < 1.0) {
                x2 = x;
                y2 = y;
            }
        }
        out.flows[i].x2 = static_cast<float>(x2);
        out.flows[i].y2 = static_cast<float>(y2);
    }
    return out;
}

}  // namespace srs
