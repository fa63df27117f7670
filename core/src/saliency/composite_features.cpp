#include "srs/saliency/composite_features.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {

cv::Mat intensityFeature(const cv::Mat& bgr) {
    CV_Assert(bgr.type() == CV_8UC3);
    cv::Mat out(bgr.size(), CV_32F);
    constexpr float kScale = 1.0f / (3.0f * 255.0f);
    for (int y = 0; y < bgr.rows; ++y) {
        const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(y);
        float* o = out.ptr<float>(y);
        for (int x = 0; x < bgr.cols; ++x) {
            o[x] = static_cast<float>(p[x][0] + p[x][1] + p[x][2]) * kScale;
        }
    }
    return out;
}

OpponentColour opponentColourFeature(const cv::Mat& bgr, const cv::Mat& intensity,
                                     double intensityThreshold) {
    CV_Assert(bgr.type() == CV_8UC3 && intensity.type() == CV_32FC1);
    OpponentColour c;
    const cv::Size size = bgr.size();
    for (cv::Mat* m : {&c.r, &c.g, &c.b, &c.red, &c.green, &c.blue, &c.yellow, &c.redGreen,
                       &c.blueYellow, &c.composite}) {
        m->create(size, CV_32F);
    }
    double maxIntensity = 0.0;
    cv::minMaxLoc(intensity, nullptr, &maxIntensity);
    const float threshold = static_cast<float>(intensityThreshold * maxIntensity);
    for (int y = 0; y < size.height; ++y) {
        const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(y);
        const float* in = intensity.ptr<float>(y);
        float* r = c.r.ptr<float>(y);
        float* g = c.g.ptr<float>(y);
        float* b = c.b.ptr<float>(y);
        float* R = c.red.ptr<float>(y);
        float* G = c.green.ptr<float>(y);
        float* B = c.blue.ptr<float>(y);
        float* Y = c.yellow.ptr<float>(y);
        float* rg = c.redGreen.ptr<float>(y);
        float* by = c.blueYellow.ptr<float>(y);
        float* comp = c.composite.ptr<float>(y);
        for (int x = 0; x < size.width; ++x) {
            const float sum = static_cast<float>(p[x][0] + p[x][1] + p[x][2]);
            float rr = 0.0f, gg = 0.0f, bb = 0.0f;
            // Chromaticity removes the illuminant's intensity (colour constancy, sec 3.4.2);
            // it is meaningless in the dark, hence the threshold (Itti 1998).
            if (sum > 0.0f && in[x] > threshold) {
                rr = p[x][2] / sum;
                gg = p[x][1] / sum;
                bb = p[x][0] / sum;
            }
            r[x] = rr;
            g[x] = gg;
            b[x] = bb;
            R[x] = std::max(0.0f, rr - 0.5f * (gg + bb));
            G[x] = std::max(0.0f, gg - 0.5f * (rr + bb));
            B[x] = std::max(0.0f, bb - 0.5f * (rr + gg));
            Y[x] = std::max(0.0f, 0.5f * (rr + gg) - 0.5f * std::abs(rr - gg) - bb);
            rg[x] = R[x] - G[x];
            by[x] = B[x] - Y[x];
            comp[x] = 0.5f * (std::abs(rg[x]) + std::abs(by[x]));
        }
    }
    return c;
}

OrientationFeature orientationFeature(const cv::Mat& intensity, const SaliencyParameters& p) {
    CV_Assert(intensity.type() == CV_32FC1);
    // Even Gabor with an isotropic envelope (the oriented filters of Greenspan et al. 1994
    // that Itti 1998 uses): g(x, y) = e^{-(x^2+y^2)/2s^2} cos(k (x cos t + y sin t)).
    // cos(a + b) = cos a cos b - sin a sin b makes it the difference of two separable
    // filters; its DC part, a multiple of the Gaussian envelope, is removed by subtracting that
    // multiple of the Gaussian-blurred intensity, so flat regions give no response.
    const double sigma = p.gaborSigma;
    const double k = 2.0 * CV_PI / p.gaborWavelength;
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    const int size = 2 * radius + 1;
    cv::Mat envelope(size, 1, CV_64F);
    for (int i = 0; i < size; ++i) {
        const double x = i - radius;
        envelope.at<double>(i) = std::exp(-0.5 * x * x / (sigma * sigma));
    }
    const double envelopeSum2d = cv::sum(envelope)[0] * cv::sum(envelope)[0];
    cv::Mat blurred;
    cv::Mat envelopeF;
    envelope.convertTo(envelopeF, CV_32F);
    cv::sepFilter2D(intensity, blurred, CV_32F, envelopeF, envelopeF, cv::Point(-1, -1), 0.0,
                    cv::BORDER_REFLECT_101);
    OrientationFeature o;
    o.composite = cv::Mat::zeros(intensity.size(), CV_32F);
    cv::Mat odd;  // scratch for the sin-sin term
    for (size_t t = 0; t < o.responses.size(); ++t) {
        const double theta = OrientationFeature::kDegrees[t] * CV_PI / 180.0;
        const double kx = k * std::cos(theta), ky = k * std::sin(theta);
        cv::Mat cx(size, 1, CV_64F), cy(size, 1, CV_64F), sx(size, 1, CV_64F), sy(size, 1, CV_64F);
        for (int i = 0; i < size; ++i) {
            const double x = i - radius;
            const double e = envelope.at<double>(i);
            cx.at<double>(i) = e * std::cos(kx * x);
            sx.at<double>(i) = e * std::sin(kx * x);
            cy.at<double>(i) = e * std::cos(ky * x);
            sy.at<double>(i) = e * std::sin(ky * x);
        }
        // The 2-D kernel, only for its DC and L1 norm.
        const cv::Mat kernel2d = cy * cx.t() - sy * sx.t();
        const double dc = cv::sum(kernel2d)[0] / envelopeSum2d;
        const cv::Mat zeroMean = kernel2d - dc * (envelope * envelope.t());
        const double l1 = cv::norm(zeroMean, cv::NORM_L1);
        cv::Mat cxF, cyF, sxF, syF;
        cx.convertTo(cxF, CV_32F);
        cy.convertTo(cyF, CV_32F);
        sx.convertTo(sxF, CV_32F);
        sy.convertTo(syF, CV_32F);
        cv::Mat& response = o.responses[t];
        cv::sepFilter2D(intensity, response, CV_32F, cxF, cyF, cv::Point(-1, -1), 0.0,
                        cv::BORDER_REFLECT_101);
        if (std::abs(std::sin(theta)) > 1e-12 && std::abs(std::cos(theta)) > 1e-12) {
            cv::sepFilter2D(intensity, odd, CV_32F, sxF, syF, cv::Point(-1, -1), 0.0,
                            cv::BORDER_REFLECT_101);
            cv::subtract(response, odd, response);
        }
        cv::scaleAdd(blurred, -dc, response, response);
        cv::absdiff(response, cv::Scalar::all(0.0), response);
        response.convertTo(response, CV_32F, 1.0 / l1);
        cv::scaleAdd(response, 0.25, o.composite, o.composite);
    }
    return o;
}

LongEdgeFeature longEdgeFeature(const cv::Mat& intensity, const SaliencyParameters& p) {
    CV_Assert(intensity.type() == CV_32FC1);
    LongEdgeFeature e;
    cv::Mat grey;
    intensity.convertTo(grey, CV_8U, 255.0);
    cv::Canny(grey, e.canny, p.edgeCannyLow, p.edgeCannyHigh, 3, true);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(e.canny, labels, stats, centroids, 8, CV_32S);
    std::vector<unsigned char> keep(static_cast<size_t>(n), 0);
    e.edgeCount = n - 1;
    for (int i = 1; i < n; ++i) {
        if (stats.at<int>(i, cv::CC_STAT_AREA) >= p.longEdgeMinLength) {
            keep[static_cast<size_t>(i)] = 255;
            ++e.longEdgeCount;
        }
    }
    e.longEdges = cv::Mat::zeros(grey.size(), CV_8U);
    for (int y = 0; y < labels.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        unsigned char* out = e.longEdges.ptr<unsigned char>(y);
        for (int x = 0; x < labels.cols; ++x)
            out[x] = keep[static_cast<size_t>(l[x])];
    }
    e.longEdges.convertTo(e.composite, CV_32F, 1.0 / 255.0);
    return e;
}

}  // namespace srs
