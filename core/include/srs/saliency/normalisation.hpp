#pragma once
// The two map normalisations of the saliency model: N1, the content-based global
// non-linear amplification (eq 4.2, Itti 1998), and N2, the iterative
// difference-of-Gaussians competition (eq 4.4, Itti & Koch 2001).
#include <opencv2/core.hpp>

namespace srs {

/// What N1 saw and did to one map.
struct N1Stats {
    double inputMax = 0.0;      ///< largest input value (the map is scaled by M_g / inputMax)
    double meanLocalMax = 0.0;  ///< m_av: mean of the local maxima other than the global one
    int localMaxima = 0;        ///< how many local maxima entered m_av
    double factor = 0.0;        ///< (M_g - m_av)^2
};

/// Mean of the local maxima of `map` (8-neighbourhood; a pixel counts when it is >= all its
/// neighbours) whose value lies in [threshold, globalMax), i.e. the global maximum excluded.
/// Returns 0 when there is none; `count` receives their number.
[[nodiscard]] double meanOfLocalMaxima(const cv::Mat& map, double globalMax, double threshold,
                                       int* count = nullptr);

/// Maps whose maximum is at most this are rounding noise (every feature lies in [0, 1]): N1
/// returns zeros instead of amplifying them to M_g.
inline constexpr double kN1MinimumContrast = 1e-5;

/// N1 (eq 4.2): scale `map` (CV_32F, >= 0) to [0, M_g], then multiply by (M_g - m_av)^2.
/// Local maxima below localMaxThreshold x M_g are noise and ignored. A map whose maximum is at
/// most kN1MinimumContrast comes back as zeros.
[[nodiscard]] cv::Mat normaliseN1(const cv::Mat& map, double mg, double localMaxThreshold,
                                  N1Stats* stats = nullptr);

/// N1 writing into `out` (reused when it already has the right size and type).
void normaliseN1Into(const cv::Mat& map, cv::Mat& out, double mg, double localMaxThreshold,
                     N1Stats* stats = nullptr);

struct N2Settings {
    int iterations = 3;
    double inputMax = 10.0;         ///< the map is first scaled to [0, inputMax]
    double excitationSigma = 0.02;  ///< fraction of the map width
    double inhibitionSigma = 0.25;
    double excitation = 0.5;         ///< c_ex
    double inhibition = 1.5;         ///< c_inh
    double globalInhibition = 0.02;  ///< C_inh as a fraction of the current maximum
};

/// The sampled Gaussian of N2 as a column vector (CV_32F): unit sum over radius ceil(3 sigma),
/// then cut at `maxRadius` without renormalising.
[[nodiscard]] cv::Mat n2GaussianKernel(double sigma, int maxRadius);

/// N2 (Itti & Koch 2001): M <- |M + c_ex^2 G_ex*M - c_inh^2 G_inh*M - C_inh max(M)|_{>=0},
/// iterated, after scaling M to [0, inputMax]; borders are reflected; both Gaussians are cut
/// at min(rows, cols) / 2 - 1 pixels.
[[nodiscard]] cv::Mat normaliseN2(const cv::Mat& map, const N2Settings& settings);

}  // namespace srs
