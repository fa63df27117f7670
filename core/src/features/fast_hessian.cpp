#include "fast_hessian.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "cpu_features.hpp"
#include "srs/parallel_for.hpp"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace srs {

int surfFilterSize(int octave, int layer) noexcept {
    return 3 * ((1 << (octave + 1)) * (layer + 1) + 1);
}

HessianBoxResponses hessianBoxResponses(const IntegralImage& integral, int x, int y,
                                        int filterSize) noexcept {
    const int l = filterSize / 3;  // lobe length (odd)
    const int half = (filterSize - 1) / 2;
    const int lobeHalf = (l - 1) / 2;
    const auto box = [&](int x0, int y0, int x1, int y1) {
        // Inclusive pixel bounds -> half-open integral coordinates.
        return static_cast<double>(integral.boxSumUnchecked(x0, y0, x1 + 1, y1 + 1));
    };
    // Dyy: three lobes (+1, -2, +1) of height l and width 2l - 1 stacked
    // vertically = the whole 3l x (2l - 1) box minus 3 x the middle lobe.
    const double dyy = box(x - (l - 1), y - half, x + (l - 1), y + half) -
                       3.0 * box(x - (l - 1), y - lobeHalf, x + (l - 1), y + lobeHalf);
    const double dxx = box(x - half, y - (l - 1), x + half, y + (l - 1)) -
                       3.0 * box(x - lobeHalf, y - (l - 1), x + lobeHalf, y + (l - 1));
    // Dxy: four l x l lobes around a one-pixel cross, + on the main diagonal.
    const double dxy = box(x - l, y - l, x - 1, y - 1) + box(x + 1, y + 1, x + l, y + l) -
                       box(x + 1, y - l, x + l, y - 1) - box(x - l, y + 1, x - 1, y + l);
    const double inverseArea = 1.0 / (static_cast<double>(filterSize) * filterSize);
    return {dxx * inverseArea, dyy * inverseArea, dxy * inverseArea};
}

namespace detail {
void computeResponseRows(const IntegralImage& integral, int size, int step, int rowBegin,
                         int rowEnd, int colBegin, int colEnd, int cols, float* determinant);
}  // namespace detail

cv::Mat hessianDeterminantMap(const IntegralImage& integral, int filterSize, int step) {
    const int rows = (integral.height() - 1) / step + 1;
    const int cols = (integral.width() - 1) / step + 1;
    cv::Mat map = cv::Mat::zeros(rows, cols, CV_32F);
    if (integral.empty()) {
        return map;
    }
    const int half = (filterSize - 1) / 2;
    const int begin = (half + step - 1) / step;
    const int rowEnd =
        integral.height() - 1 - half >= 0 ? (integral.height() - 1 - half) / step + 1 : 0;
    const int colEnd =
        integral.width() - 1 - half >= 0 ? (integral.width() - 1 - half) / step + 1 : 0;
    if (rowEnd > begin && colEnd > begin) {
        detail::computeResponseRows(integral, filterSize, step, begin, rowEnd, begin, colEnd, cols,
                                    map.ptr<float>());
    }
    return map;
}

namespace detail {
namespace {

struct ResponseLayer {
    int filterSize = 0;
    int rowBegin = 0;  ///< rows/columns of the octave grid where the filter fits
    int rowEnd = 0;    ///< (half-open)
    int colBegin = 0;
    int colEnd = 0;
    /// Octave grid, rows x cols, in a per-thread workspace reused across calls
    /// (fresh pages are expensive). Only the region where the filter fits is
    /// written, and only that region is ever read.
    float* determinant = nullptr;
};

// Response maps of the calling thread, kept between calls.
std::vector<std::vector<float>>& responseWorkspace() {
    thread_local std::vector<std::vector<float>> workspace;
    return workspace;
}

struct Octave {
    int step = 1;
    int rows = 0;
    int cols = 0;
    std::vector<ResponseLayer> layers;
};

constexpr int kRowsPerTask = 16;

// Solves the 3x3 system a x = b by Cramer's rule; false if singular.
bool solve3(const std::array<std::array<double, 3>, 3>& a, const std::array<double, 3>& b,
            std::array<double, 3>& x) {
    const auto det3 = [](const std::array<std::array<double, 3>, 3>& m) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(a);
    if (!(std::abs(d) > 1e-300)) {
        return false;
    }
    for (int c = 0; c < 3; ++c) {
        auto m = a;
        for (int r = 0; r < 3; ++r) {
            m[r][c] = b[r];
        }
        x[c] = det3(m) / d;
    }
    return true;
}

// computeResponseRows for a grid step known at compile time (kStep > 0), so
// that the column loop reads the table at a constant stride and the compiler
// vectorises it (the step-1 octave is most of the work), or for any step (0).
// Exact integer sums and the same float operations in every lane: the result
// is the same bit for bit whichever instantiation runs.
template <int kStep>
[[gnu::always_inline]] inline void responseRows(const IntegralImage& integral, int size,
                                                int runtimeStep, int rowBegin, int rowEnd,
                                                int colBegin, int colEnd, int cols,
                                                float* determinant) {
    const int step = kStep > 0 ? kStep : runtimeStep;
    const int l = size / 3;
    const int half = (size - 1) / 2;
    const int lobeHalf = (l - 1) / 2;
    const float inverseArea = 1.0F / (static_cast<float>(size) * static_cast<float>(size));
    for (int r = rowBegin; r < rowEnd; ++r) {
        const int y = r * step;
        const std::uint32_t* yFullTop = integral.row(y - half);
        const std::uint32_t* yFullBottom = integral.row(y + half + 1);
        const std::uint32_t* yMidTop = integral.row(y - lobeHalf);
        const std::uint32_t* yMidBottom = integral.row(y + lobeHalf + 1);
        const std::uint32_t* xTop = integral.row(y - (l - 1));
        const std::uint32_t* xBottom = integral.row(y + l);
        const std::uint32_t* upperTop = integral.row(y - l);
        const std::uint32_t* upperBottom = integral.row(y);
        const std::uint32_t* lowerTop = integral.row(y + 1);
        const std::uint32_t* lowerBottom = integral.row(y + l + 1);
        const auto box = [](const std::uint32_t* top, const std::uint32_t* bottom, int x0, int x1) {
            return static_cast<std::int32_t>(bottom[x1] - bottom[x0] - top[x1] + top[x0]);
        };
        float* det = determinant + static_cast<std::size_t>(r) * cols;
        for (int c = colBegin; c < colEnd; ++c) {
            const int x = c * step;
            const std::int32_t dyy = box(yFullTop, yFullBottom, x - (l - 1), x + l) -
                                     3 * box(yMidTop, yMidBottom, x - (l - 1), x + l);
            const std::int32_t dxx = box(xTop, xBottom, x - half, x + half + 1) -
                                     3 * box(xTop, xBottom, x - lobeHalf, x + lobeHalf + 1);
            const std::int32_t dxy = box(upperTop, upperBottom, x - l, x) +
                                     box(lowerTop, lowerBottom, x + 1, x + l + 1) -
                                     box(upperTop, upperBottom, x + 1, x + l + 1) -
                                     box(lowerTop, lowerBottom, x - l, x);
            const float fxx = static_cast<float>(dxx) * inverseArea;
            const float fyy = static_cast<float>(dyy) * inverseArea;
            const float fxy = static_cast<float>(dxy) * inverseArea;
            det[c] = fxx * fyy - 0.81F * fxy * fxy;  // det(H_approx), paper eq 4
        }
    }
}

// The step-specialised loops (inlined into each caller, so compiled for its target)...
[[gnu::always_inline]] inline void responseRowsForStep(const IntegralImage& integral, int size,
                                                       int step, int rowBegin, int rowEnd,
                                                       int colBegin, int colEnd, int cols,
                                                       float* determinant) {
    switch (step) {
        case 1:
            responseRows<1>(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                            determinant);
            break;
        case 2:
            responseRows<2>(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                            determinant);
            break;
        default:
            responseRows<0>(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                            determinant);
            break;
    }
}

// ...for the baseline target...
void responseRowsByStep(const IntegralImage& integral, int size, int step, int rowBegin, int rowEnd,
                        int colBegin, int colEnd, int cols, float* determinant) {
    responseRowsForStep(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                        determinant);
}

#if SRS_X86_DISPATCH
// ...and for AVX2 (eight lanes instead of four), chosen at run time where the
// CPU has it. AVX2 without FMA: each lane does exactly the baseline's integer
// and float operations, so both give the same bits.
__attribute__((target("avx2"))) void responseRowsByStepAvx2(const IntegralImage& integral, int size,
                                                            int step, int rowBegin, int rowEnd,
                                                            int colBegin, int colEnd, int cols,
                                                            float* determinant) {
    responseRowsForStep(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                        determinant);
}
#endif

// Whether any of values[0..3] exceeds `threshold` and its 8 neighbours in the
// grid of row length `cols` (false also for NaN, like the scalar tests).
// Reads values[-cols - 1 .. cols + 4].
bool sameLayerMaximumAmongFour(const float* values, int cols, float threshold) noexcept {
#if defined(__SSE2__)
    const __m128 v = _mm_loadu_ps(values);
    __m128 ok = _mm_cmpgt_ps(v, _mm_set1_ps(threshold));
    ok = _mm_and_ps(ok, _mm_cmpgt_ps(v, _mm_loadu_ps(values - 1)));
    ok = _mm_and_ps(ok, _mm_cmpgt_ps(v, _mm_loadu_ps(values + 1)));
    for (const int dr : {-cols, cols}) {
        const float* row = values + dr;
        ok = _mm_and_ps(ok, _mm_cmpgt_ps(v, _mm_loadu_ps(row - 1)));
        ok = _mm_and_ps(ok, _mm_cmpgt_ps(v, _mm_loadu_ps(row)));
        ok = _mm_and_ps(ok, _mm_cmpgt_ps(v, _mm_loadu_ps(row + 1)));
    }
    return _mm_movemask_ps(ok) != 0;
#else
    for (int k = 0; k < 4; ++k) {
        const float* centre = values + k;
        bool maximum = *centre > threshold;
        for (int dr = -1; dr <= 1 && maximum; ++dr) {
            for (int dc = -1; dc <= 1 && maximum; ++dc) {
                maximum = (dr == 0 && dc == 0) || *centre > centre[dr * cols + dc];
            }
        }
        if (maximum) {
            return true;
        }
    }
    return false;
#endif
}

}  // namespace

// Determinant and Laplacian sign of rows [rowBegin, rowEnd) and columns
// [colBegin, colEnd) of the grid of step `step`, for filter size `size`: the
// same box filters as hessianBoxResponses, with the table rows and column
// offsets hoisted out of the loop and float arithmetic on exact integer sums.
void computeResponseRows(const IntegralImage& integral, int size, int step, int rowBegin,
                         int rowEnd, int colBegin, int colEnd, int cols, float* determinant) {
#if SRS_X86_DISPATCH
    if (cpuHasAvx2()) {
        responseRowsByStepAvx2(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols,
                               determinant);
        return;
    }
#endif
    responseRowsByStep(integral, size, step, rowBegin, rowEnd, colBegin, colEnd, cols, determinant);
}

FastHessianDetections detectFastHessian(const IntegralImage& integral,
                                        const FeatureParameters& params, const cv::Mat& mask,
                                        int threads) {
    FastHessianDetections out;
    const int width = integral.width();
    const int height = integral.height();
    if (width == 0 || height == 0) {
        return out;
    }
    const int layerCount = params.surfLayers;

    // Build the octave grids and the valid region of each layer.
    std::vector<Octave> octaves;
    for (int o = 0; o < params.surfOctaves; ++o) {
        Octave octave;
        octave.step = params.surfInitialSampling << o;
        octave.rows = (height - 1) / octave.step + 1;
        octave.cols = (width - 1) / octave.step + 1;
        for (int k = 0; k < layerCount; ++k) {
            ResponseLayer layer;
            layer.filterSize = surfFilterSize(o, k);
            const int half = (layer.filterSize - 1) / 2;
            layer.rowBegin = (half + octave.step - 1) / octave.step;
            layer.colBegin = layer.rowBegin;
            layer.rowEnd = height - 1 - half >= 0 ? (height - 1 - half) / octave.step + 1 : 0;
            layer.colEnd = width - 1 - half >= 0 ? (width - 1 - half) / octave.step + 1 : 0;
            layer.rowEnd = std::max(layer.rowEnd, layer.rowBegin);
            layer.colEnd = std::max(layer.colEnd, layer.colBegin);
            const auto cells = static_cast<std::size_t>(octave.rows) * octave.cols;
            auto& workspace = responseWorkspace();
            const std::size_t slot = static_cast<std::size_t>(o) * layerCount + k;
            if (workspace.size() <= slot) {
                workspace.resize(slot + 1);
            }
            if (workspace[slot].size() < cells) {
                workspace[slot].resize(cells);
            }
            layer.determinant = workspace[slot].data();
            octave.layers.push_back(layer);
        }
        octaves.push_back(std::move(octave));
    }

    // Response maps: one task per (octave, layer, band of rows).
    struct ResponseTask {
        int octave, layer, rowBegin, rowEnd;
    };
    std::vector<ResponseTask> responseTasks;
    for (int o = 0; o < static_cast<int>(octaves.size()); ++o) {
        for (int k = 0; k < layerCount; ++k) {
            const ResponseLayer& layer = octaves[o].layers[k];
            for (int r = layer.rowBegin; r < layer.rowEnd; r += kRowsPerTask) {
                responseTasks.push_back({o, k, r, std::min(r + kRowsPerTask, layer.rowEnd)});
            }
        }
    }
    parallelFor(static_cast<int>(responseTasks.size()), threads, [&](int t) {
        const ResponseTask& task = responseTasks[t];
        Octave& octave = octaves[task.octave];
        ResponseLayer& layer = octave.layers[task.layer];
        computeResponseRows(integral, layer.filterSize, octave.step, task.rowBegin, task.rowEnd,
                            layer.colBegin, layer.colEnd, octave.cols, layer.determinant);
    });

    // 3x3x3 non-maximum suppression and quadratic interpolation: one task per
    // (octave, middle layer, band of rows), results concatenated in task order.
    struct DetectTask {
        int octave, layer, rowBegin, rowEnd;
    };
    std::vector<DetectTask> detectTasks;
    for (int o = 0; o < static_cast<int>(octaves.size()); ++o) {
        for (int k = 1; k + 1 < layerCount; ++k) {
            const ResponseLayer& upper =
                octaves[o].layers[k + 1];  // largest filter: smallest region
            for (int r = upper.rowBegin + 1; r + 1 < upper.rowEnd; r += kRowsPerTask) {
                detectTasks.push_back({o, k, r, std::min(r + kRowsPerTask, upper.rowEnd - 1)});
            }
        }
    }
    struct DetectOutput {
        std::vector<SurfKeypoint> keypoints;
        int candidates = 0, rejectedByInterpolation = 0, rejectedByMask = 0;
    };
    std::vector<DetectOutput> outputs(detectTasks.size());
    const float threshold = static_cast<float>(params.surfHessianThreshold);
    const bool hasMask = !mask.empty();
    parallelFor(static_cast<int>(detectTasks.size()), threads, [&](int t) {
        const DetectTask& task = detectTasks[t];
        const Octave& octave = octaves[task.octave];
        const ResponseLayer& below = octave.layers[task.layer - 1];
        const ResponseLayer& here = octave.layers[task.layer];
        const ResponseLayer& above = octave.layers[task.layer + 1];
        const int cols = octave.cols;
        DetectOutput& result = outputs[t];
        const int colBegin = above.colBegin + 1;
        const int colEnd = above.colEnd - 1;
        for (int r = task.rowBegin; r < task.rowEnd; ++r) {
            const float* hereRow = here.determinant + static_cast<std::size_t>(r) * cols;
            for (int c = colBegin; c < colEnd; ++c) {
                // Four columns at a time: skip those that are not above the
                // threshold and their 8 neighbours in this layer (most are not).
                if (c + 4 <= colEnd && !sameLayerMaximumAmongFour(hereRow + c, cols, threshold)) {
                    c += 3;
                    continue;
                }
                const std::size_t centre = static_cast<std::size_t>(r) * cols + c;
                const float v = here.determinant[centre];
                if (!(v > threshold)) {
                    continue;
                }
                bool isMaximum = true;
                for (const ResponseLayer* layer : {&below, &here, &above}) {
                    for (int dr = -1; dr <= 1 && isMaximum; ++dr) {
                        const float* row = layer->determinant + centre + dr * cols;
                        for (int dc = -1; dc <= 1; ++dc) {
                            if (layer == &here && dr == 0 && dc == 0) {
                                continue;
                            }
                            if (!(v > row[dc])) {
                                isMaximum = false;
                                break;
                            }
                        }
                    }
                    if (!isMaximum) {
                        break;
                    }
                }
                if (!isMaximum) {
                    continue;
                }
                ++result.candidates;
                // 3-D quadratic fit (Brown & Lowe 2002): offset = -H^-1 g.
                const auto at = [&](const ResponseLayer& layer, int dr, int dc) {
                    return static_cast<double>(layer.determinant[centre + dr * cols + dc]);
                };
                const double dx = (at(here, 0, 1) - at(here, 0, -1)) / 2.0;
                const double dy = (at(here, 1, 0) - at(here, -1, 0)) / 2.0;
                const double ds = (at(above, 0, 0) - at(below, 0, 0)) / 2.0;
                const double dxx = at(here, 0, 1) + at(here, 0, -1) - 2.0 * v;
                const double dyy = at(here, 1, 0) + at(here, -1, 0) - 2.0 * v;
                const double dss = at(above, 0, 0) + at(below, 0, 0) - 2.0 * v;
                const double dxy =
                    (at(here, 1, 1) - at(here, 1, -1) - at(here, -1, 1) + at(here, -1, -1)) / 4.0;
                const double dxs =
                    (at(above, 0, 1) - at(above, 0, -1) - at(below, 0, 1) + at(below, 0, -1)) / 4.0;
                const double dys =
                    (at(above, 1, 0) - at(above, -1, 0) - at(below, 1, 0) + at(below, -1, 0)) / 4.0;
                std::array<double, 3> offset{};
                const bool solved = solve3({{{dxx, dxy, dxs}, {dxy, dyy, dys}, {dxs, dys, dss}}},
                                           {-dx, -dy, -ds}, offset);
                if (!solved || !(std::abs(offset[0]) < 1.0) || !(std::abs(offset[1]) < 1.0) ||
                    !(std::abs(offset[2]) < 1.0)) {
                    ++result.rejectedByInterpolation;
                    continue;
                }
                SurfKeypoint kp;
                kp.x = static_cast<float>((c + offset[0]) * octave.step);
                kp.y = static_cast<float>((r + offset[1]) * octave.step);
                const double sizeStep = above.filterSize - here.filterSize;
                const double filterSize = here.filterSize + offset[2] * sizeStep;
                kp.scale = static_cast<float>(1.2 * filterSize / 9.0);  // s = 1.2 L / 9
                kp.response = static_cast<float>(
                    v + 0.5 * (dx * offset[0] + dy * offset[1] + ds * offset[2]));
                // Sign of the Laplacian (trace of H) at the detected sample.
                const HessianBoxResponses h = hessianBoxResponses(integral, c * octave.step,
                                                                  r * octave.step, here.filterSize);
                kp.laplacian = h.dxx + h.dyy >= 0 ? 1 : -1;
                kp.octave = task.octave;
                kp.layer = task.layer;
                if (hasMask) {
                    const int mx =
                        std::clamp(static_cast<int>(std::lround(kp.x)), 0, mask.cols - 1);
                    const int my =
                        std::clamp(static_cast<int>(std::lround(kp.y)), 0, mask.rows - 1);
                    if (mask.at<unsigned char>(my, mx) == 0) {
                        ++result.rejectedByMask;
                        continue;
                    }
                }
                result.keypoints.push_back(kp);
            }
        }
    });
    for (DetectOutput& o : outputs) {
        out.candidates += o.candidates;
        out.rejectedByInterpolation += o.rejectedByInterpolation;
        out.rejectedByMask += o.rejectedByMask;
        out.keypoints.insert(out.keypoints.end(), o.keypoints.begin(), o.keypoints.end());
    }
    return out;
}

}  // namespace detail
}  // namespace srs
