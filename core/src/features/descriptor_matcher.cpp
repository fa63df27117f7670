#include "srs/features/descriptor_matcher.hpp"

#include <Eigen/Dense>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "cpu_features.hpp"
#include "float_dot_products.hpp"
#include "srs/error.hpp"

#if SRS_X86_DISPATCH
#include <immintrin.h>
#endif

namespace srs {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void checkDescriptors(const cv::Mat& d1, const cv::Mat& d2) {
    for (const cv::Mat* d : {&d1, &d2}) {
        if (!d->empty() && (d->type() != CV_32FC1)) {
            throwBadInput("matchDescriptors: descriptors must be CV_32F, got type " +
                          std::to_string(d->type()));
        }
        if (!d->empty() && !cv::checkRange(*d)) {
            throwBadInput("matchDescriptors: descriptors contain NaN or infinite values");
        }
    }
    if (!d1.empty() && !d2.empty() && d1.cols != d2.cols) {
        throwBadInput("matchDescriptors: descriptor widths differ (" + std::to_string(d1.cols) +
                      " and " + std::to_string(d2.cols) + ")");
    }
}

// The exact dot product of the reference: float products (exact in double)
// summed in double in index order.
double exactDot(const float* a, const float* b, int dims) {
    double sum = 0.0;
    for (int k = 0; k < dims; ++k) {
        sum += static_cast<double>(a[k]) * static_cast<double>(b[k]);
    }
    return sum;
}

double angleOf(double dot) {
    return std::acos(std::clamp(dot, -1.0, 1.0));
}  // θ, eq 5.3

struct RowBest {
    int best = -1;
    double bestDot = 0;
    double secondDot = 0;
    bool hasSecond = false;
};

// Offers column j with exact dot `dot` to a row's running best/second best.
void offer(RowBest& row, int j, double dot) {
    if (row.best < 0 || dot > row.bestDot || (dot == row.bestDot && j < row.best)) {
        if (row.best >= 0) {
            if (!row.hasSecond || row.bestDot > row.secondDot) {
                row.secondDot = row.bestDot;
            }
            row.hasSecond = true;
        }
        row.best = j;
        row.bestDot = dot;
    } else if (!row.hasSecond || dot > row.secondDot) {
        row.secondDot = dot;
        row.hasSecond = true;
    }
}

// The ratio rule shared by both implementations: θ1/θ2 < d_ratio, θ2 > 0.
void accept(MatchResult& result, int i, const RowBest& row, double dRatio) {
    if (!row.hasSecond) {
        return;
    }
    const double theta1 = angleOf(row.bestDot);
    const double theta2 = angleOf(row.secondDot);
    if (theta2 > 0.0 && theta1 / theta2 < dRatio) {
        result.matches.push_back({i, row.best, theta1, theta2});
    }
}

#if SRS_X86_DISPATCH
// topTwo's per-lane pass with sixteen lanes: the lanes' 32 values, whose top two
// counted with multiplicity are those of row[0, j) (any lane count gives the same two).
// Returns j, the first value not covered.
__attribute__((target("avx512f"))) int laneTopTwo512(const float* row, int n, float* lanes1,
                                                     float* lanes2) {
    const __m512 lowest = _mm512_set1_ps(-std::numeric_limits<float>::infinity());
    __m512 max1 = lowest;
    __m512 max2 = lowest;
    int j = 0;
    // The zero-masked forms (all lanes kept) of max and min: GCC 12 warns that the
    // plain forms' undefined pass-through may be used uninitialised.
    constexpr __mmask16 all = 0xFFFF;
    for (; j + 16 <= n; j += 16) {
        const __m512 v = _mm512_loadu_ps(row + j);
        max2 = _mm512_maskz_max_ps(all, max2, _mm512_maskz_min_ps(all, max1, v));
        max1 = _mm512_maskz_max_ps(all, max1, v);
    }
    _mm512_storeu_ps(lanes1, max1);
    _mm512_storeu_ps(lanes2, max2);
    return j;
}

// anyCandidate with AVX-512: two registers of sixteen.
__attribute__((target("avx512f"))) bool anyCandidate512(const float* values, const float* floors,
                                                        float rowFloor) {
    const __m512 limit = _mm512_set1_ps(rowFloor);
    const __m512 v0 = _mm512_loadu_ps(values);
    const __m512 v1 = _mm512_loadu_ps(values + 16);
    const __mmask16 hit = _mm512_cmp_ps_mask(v0, limit, _CMP_GE_OQ) |
                          _mm512_cmp_ps_mask(v1, limit, _CMP_GE_OQ) |
                          _mm512_cmp_ps_mask(v0, _mm512_loadu_ps(floors), _CMP_GE_OQ) |
                          _mm512_cmp_ps_mask(v1, _mm512_loadu_ps(floors + 16), _CMP_GE_OQ);
    return hit != 0;
}
#endif

// The two largest values of row[0, n) counted with multiplicity (second ==
// first when the maximum occurs twice; -inf when n == 1). SSE2 keeps a top
// two per lane (AVX-512: sixteen lanes); the lanes' values are then merged.
void topTwo(const float* row, int n, float& first, float& second) {
    constexpr float lowest = -std::numeric_limits<float>::infinity();
    std::array<float, 16> lane1;
    std::array<float, 16> lane2;
    lane1.fill(lowest);
    lane2.fill(lowest);
    int j = 0;
#if SRS_X86_DISPATCH
    if (detail::cpuHasAvx512()) {
        j = laneTopTwo512(row, n, lane1.data(), lane2.data());
    } else
#endif
    {
#if defined(__SSE2__)
        __m128 max1 = _mm_set1_ps(lowest);
        __m128 max2 = _mm_set1_ps(lowest);
        for (; j + 4 <= n; j += 4) {
            const __m128 v = _mm_loadu_ps(row + j);
            max2 = _mm_max_ps(max2, _mm_min_ps(max1, v));
            max1 = _mm_max_ps(max1, v);
        }
        _mm_storeu_ps(lane1.data(), max1);
        _mm_storeu_ps(lane2.data(), max2);
#endif
    }
    first = lowest;
    second = lowest;
    const auto push = [&](float v) {
        if (v > first) {
            second = first;
            first = v;
        } else if (v > second) {
            second = v;
        }
    };
    for (std::size_t k = 0; k < lane1.size(); ++k) {
        push(lane1[k]);
        push(lane2[k]);
    }
    for (; j < n; ++j) {
        push(row[j]);
    }
}

// True when some value[k] >= rowFloor or value[k] >= floors[k], k < 32.
bool anyCandidate(const float* values, const float* floors, float rowFloor) {
#if SRS_X86_DISPATCH
    if (detail::cpuHasAvx512())
        return anyCandidate512(values, floors, rowFloor);
#endif
#if defined(__SSE2__)
    const __m128 limit = _mm_set1_ps(rowFloor);
    __m128 hit = _mm_setzero_ps();
    for (int k = 0; k < 32; k += 4) {
        const __m128 v = _mm_loadu_ps(values + k);
        hit = _mm_or_ps(
            hit, _mm_or_ps(_mm_cmpge_ps(v, limit), _mm_cmpge_ps(v, _mm_loadu_ps(floors + k))));
    }
    return _mm_movemask_ps(hit) != 0;
#else
    bool hit = false;
    for (int k = 0; k < 32; ++k) {
        hit = hit || values[k] >= rowFloor || values[k] >= floors[k];
    }
    return hit;
#endif
}

cv::Mat continuous(const cv::Mat& m) {
    return m.isContinuous() ? m : m.clone();
}

/// Checks the inputs (throws) and starts the result both matchers fill.
MatchResult startResult(const cv::Mat& descriptors1, const cv::Mat& descriptors2, double dRatio) {
    checkDescriptors(descriptors1, descriptors2);
    MatchResult result;
    result.rows1 = descriptors1.rows;
    result.rows2 = descriptors2.rows;
    result.dRatio = dRatio;
    return result;
}

}  // namespace

MatchResult matchDescriptorsBruteForce(const cv::Mat& descriptors1, const cv::Mat& descriptors2,
                                       double dRatio) {
    MatchResult result = startResult(descriptors1, descriptors2, dRatio);
    if (descriptors1.empty() || descriptors2.empty()) {
        return result;
    }
    const int n1 = descriptors1.rows;
    const int n2 = descriptors2.rows;
    const int dims = descriptors1.cols;
    std::vector<double> dots(static_cast<std::size_t>(n1) * n2);
    for (int i = 0; i < n1; ++i) {
        for (int j = 0; j < n2; ++j) {
            dots[static_cast<std::size_t>(i) * n2 + j] =
                exactDot(descriptors1.ptr<float>(i), descriptors2.ptr<float>(j), dims);
        }
    }
    std::vector<int> columnBest(n2, -1);
    for (int j = 0; j < n2; ++j) {
        double best = 0;
        for (int i = 0; i < n1; ++i) {
            const double d = dots[static_cast<std::size_t>(i) * n2 + j];
            if (columnBest[j] < 0 || d > best) {
                best = d;
                columnBest[j] = i;
            }
        }
    }
    for (int i = 0; i < n1; ++i) {
        RowBest row;
        for (int j = 0; j < n2; ++j) {
            offer(row, j, dots[static_cast<std::size_t>(i) * n2 + j]);
        }
        if (columnBest[row.best] == i) {
            ++result.mutualBest;
            accept(result, i, row, dRatio);
        }
    }
    return result;
}

MatchResult matchDescriptors(const cv::Mat& descriptors1, const cv::Mat& descriptors2,
                             double dRatio) {
    MatchResult result = startResult(descriptors1, descriptors2, dRatio);
    if (descriptors1.empty() || descriptors2.empty()) {
        return result;
    }
    const cv::Mat d1 = continuous(descriptors1);
    const cv::Mat d2 = continuous(descriptors2);
    const int n1 = d1.rows;
    const int n2 = d2.rows;
    const int dims = d1.cols;
    const Eigen::Map<const RowMatrix> a(d1.ptr<float>(), n1, dims);
    const Eigen::Map<const RowMatrix> b(d2.ptr<float>(), n2, dims);

    // Rounding bound of the float GEMM: |fl(a·b) - a·b| <= γ_D Σ|a_k b_k| <=
    // γ_D |a| |b| with γ_D ≈ D u, u = 2^-24, whatever the order of the sum and
    // whether it is fused (FMA); taken 4x larger for safety. Any
    // entry within twice the bound of a float extreme is re-evaluated exactly.
    const double maxNorm1 = a.rowwise().norm().maxCoeff();
    const double maxNorm2 = b.rowwise().norm().maxCoeff();
    const double margin = 2.0 * (4.0 * dims * std::ldexp(1.0, -24) * maxNorm1 * maxNorm2 + 1e-30);
    const auto slack = static_cast<float>(margin);

    // m_dotp (eq 5.2) by blocks of rows, each processed while it is in cache:
    // per row, its two largest float values and the entries that may be its
    // exact best or second best; per column, every entry that came within
    // `slack` of the column's running float maximum (a superset of the entries
    // within `slack` of the final maximum, which may be its exact maximum).
    constexpr int kRowBlock = 128;
    constexpr int kColumnBlock = 32;
    RowMatrix block(std::min(kRowBlock, n1), n2);
    const detail::FloatDotProducts dotProducts(d2.ptr<float>(), n2, dims);
    std::vector<float> columnMax(n2, -std::numeric_limits<float>::infinity());
    std::vector<float> columnFloor(n2, -std::numeric_limits<float>::infinity());
    std::vector<std::vector<std::pair<float, int>>> columnNear(n2);
    std::vector<RowBest> rowBest(n1);
    std::vector<int> rowCandidates;
    for (int i0 = 0; i0 < n1; i0 += kRowBlock) {
        const int rows = std::min(kRowBlock, n1 - i0);
        dotProducts.compute(d1.ptr<float>(i0), rows, block.data());
        for (int r = 0; r < rows; ++r) {
            const int i = i0 + r;
            float* row = block.data() + static_cast<std::size_t>(r) * n2;
            float first = 0;
            float second = 0;
            topTwo(row, n2, first, second);
            if (n2 < 2) {
                second = first;
            }
            // The exact top two lie among the entries >= second - slack.
            const float rowFloor = second - slack;
            rowCandidates.clear();
            const auto scan = [&](int begin, int end) {
                for (int j = begin; j < end; ++j) {
                    const float v = row[j];
                    if (v >= rowFloor) {
                        rowCandidates.push_back(j);
                    }
                    if (v >= columnFloor[j]) {
                        if (v > columnMax[j]) {
                            columnMax[j] = v;
                            columnFloor[j] = v - slack;
                        }
                        columnNear[j].emplace_back(v, i);
                    }
                }
            };
            // Blocks of columns tested with vector compares; most hold no candidate.
            static_assert(kColumnBlock == 32);
            int j0 = 0;
            for (; j0 + kColumnBlock <= n2; j0 += kColumnBlock) {
                if (anyCandidate(row + j0, columnFloor.data() + j0, rowFloor)) {
                    scan(j0, j0 + kColumnBlock);
                }
            }
            scan(j0, n2);
            RowBest& best = rowBest[i];
            for (const int j : rowCandidates) {  // increasing j
                offer(best, j, exactDot(d1.ptr<float>(i), d2.ptr<float>(j), dims));
            }
        }
    }
    std::vector<int> columnBest(n2, -2);  // -2: not evaluated yet
    for (int i = 0; i < n1; ++i) {
        const RowBest& best = rowBest[i];
        const int j = best.best;
        if (columnBest[j] == -2) {
            int bestRow = -1;
            double bestDot = 0;
            const float floor = columnMax[j] - slack;
            for (const auto& [value, candidate] : columnNear[j]) {  // increasing row index
                if (value < floor) {
                    continue;
                }
                const double d = exactDot(d1.ptr<float>(candidate), d2.ptr<float>(j), dims);
                if (bestRow < 0 || d > bestDot) {
                    bestRow = candidate;
                    bestDot = d;
                }
            }
            columnBest[j] = bestRow;
        }
        if (columnBest[j] == i) {
            ++result.mutualBest;
            accept(result, i, best, dRatio);
        }
    }
    return result;
}

}  // namespace srs
