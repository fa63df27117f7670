#include "srs/features/epipolar_verification.hpp"
#include "srs/seed_mixing.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "srs/error.hpp"

namespace srs {
namespace {

using Matrix3 = Eigen::Matrix3d;

// Hartley normalisation: centroid to the origin, mean distance √2.
bool normalisation(const std::vector<cv::Point2f>& points, Matrix3& transform) {
    double cx = 0;
    double cy = 0;
    for (const auto& p : points) {
        cx += p.x;
        cy += p.y;
    }
    cx /= static_cast<double>(points.size());
    cy /= static_cast<double>(points.size());
    double meanDistance = 0;
    for (const auto& p : points) {
        meanDistance += std::hypot(p.x - cx, p.y - cy);
    }
    meanDistance /= static_cast<double>(points.size());
    if (!(meanDistance > 1e-12)) {
        return false;
    }
    const double k = std::sqrt(2.0) / meanDistance;
    transform << k, 0, -k * cx, 0, k, -k * cy, 0, 0, 1;
    return true;
}

// Normalised eight-point least squares on the pairs `sample` of (a, b):
// smallest right singular vector of the k x 9 design matrix, then rank 2.
Matrix3 fitFundamental(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b,
                       const std::vector<int>& sample, std::size_t count) {
    Eigen::MatrixXd design(static_cast<Eigen::Index>(std::max<std::size_t>(count, 9)), 9);
    design.setZero();
    for (std::size_t r = 0; r < count; ++r) {
        const Eigen::Vector2d& p = a[sample[r]];
        const Eigen::Vector2d& q = b[sample[r]];
        design.row(static_cast<Eigen::Index>(r)) << q.x() * p.x(), q.x() * p.y(), q.x(),
            q.y() * p.x(), q.y() * p.y(), q.y(), p.x(), p.y(), 1.0;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeFullV);
    const Eigen::VectorXd f = svd.matrixV().col(8);
    Matrix3 fm;
    fm << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);
    const Eigen::JacobiSVD<Matrix3> rank(fm, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d s = rank.singularValues();
    s(2) = 0.0;
    return rank.matrixU() * s.asDiagonal() * rank.matrixV().transpose();
}

double sampson(const Matrix3& f, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const Eigen::Vector3d x1(p.x(), p.y(), 1.0);
    const Eigen::Vector3d x2(q.x(), q.y(), 1.0);
    const Eigen::Vector3d fx1 = f * x1;
    const Eigen::Vector3d ftx2 = f.transpose() * x2;
    const double e = x2.dot(fx1);
    const double denominator =
        fx1(0) * fx1(0) + fx1(1) * fx1(1) + ftx2(0) * ftx2(0) + ftx2(1) * ftx2(1);
    return denominator > 0.0 ? e * e / denominator : std::numeric_limits<double>::infinity();
}

}  // namespace

EpipolarResult verifyEpipolar(const std::vector<cv::Point2f>& points1,
                              const std::vector<cv::Point2f>& points2,
                              const std::vector<unsigned char>& kept,
                              const FeatureParameters& params, std::uint64_t seed) {
    if (points1.size() != points2.size())
        return verifyEpipolar(points1, points2, params, seed);  // refused, naming the lengths
    if (kept.size() != points1.size())
        throwBadInput("verifyEpipolar: " + std::to_string(kept.size()) + " kept marks for " +
                      std::to_string(points1.size()) + " pairs");
    if (std::all_of(kept.begin(), kept.end(), [](unsigned char k) { return k != 0; }))
        return verifyEpipolar(points1, points2, params, seed);
    std::vector<cv::Point2f> kept1, kept2;
    for (std::size_t i = 0; i < kept.size(); ++i)
        if (kept[i]) {
            kept1.push_back(points1[i]);
            kept2.push_back(points2[i]);
        }
    EpipolarResult out = verifyEpipolar(kept1, kept2, params, seed);
    std::vector<unsigned char> all(kept.size(), 0);
    for (std::size_t i = 0, j = 0; i < kept.size(); ++i)
        if (kept[i])
            all[i] = out.inliers[j++];
    out.inliers = std::move(all);
    return out;
}

double sampsonDistanceSquared(const cv::Matx33d& f, const cv::Point2d& p1,
                              const cv::Point2d& p2) noexcept {
    Matrix3 m;
    m << f(0, 0), f(0, 1), f(0, 2), f(1, 0), f(1, 1), f(1, 2), f(2, 0), f(2, 1), f(2, 2);
    return sampson(m, {p1.x, p1.y}, {p2.x, p2.y});
}

EpipolarResult verifyEpipolar(const std::vector<cv::Point2f>& points1,
                              const std::vector<cv::Point2f>& points2,
                              const FeatureParameters& params, std::uint64_t seed) {
    if (points1.size() != points2.size()) {
        throwBadInput("verifyEpipolar: " + std::to_string(points1.size()) +
                      " points in frame 1 but " + std::to_string(points2.size()) + " in frame 2");
    }
    for (const auto* list : {&points1, &points2}) {
        for (const auto& p : *list) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                throwBadInput("verifyEpipolar: non-finite point coordinates");
            }
        }
    }
    EpipolarResult result;
    result.seed = seed;
    const std::size_t n = points1.size();
    const bool keepWhenSkipped = params.ransacBelowMinimum == FeatureParameters::BelowMinimum::Keep;
    const auto skip = [&](std::string reason) {
        result.ransacRan = false;
        result.skippedReason = std::move(reason);
        result.inliers.assign(n, keepWhenSkipped ? 1 : 0);
        result.inlierCount = keepWhenSkipped ? static_cast<int>(n) : 0;
        return result;
    };
    const std::size_t minimum =
        std::max<std::size_t>(8, static_cast<std::size_t>(params.ransacMinPoints));
    if (n < minimum) {
        return skip(std::to_string(n) +
                    " matches, fewer than features.ransac_min_points = " + std::to_string(minimum));
    }
    Matrix3 t1;
    Matrix3 t2;
    if (!normalisation(points1, t1) || !normalisation(points2, t2)) {
        return skip("degenerate: all points of a frame coincide");
    }
    std::vector<Eigen::Vector2d> a(n);
    std::vector<Eigen::Vector2d> b(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = (t1 * Eigen::Vector3d(points1[i].x, points1[i].y, 1.0)).head<2>();
        b[i] = (t2 * Eigen::Vector3d(points2[i].x, points2[i].y, 1.0)).head<2>();
    }
    const std::size_t sampleSize = std::min(
        n, std::max<std::size_t>(8, static_cast<std::size_t>(params.ransacPointsPerTrial)));
    const double tolerance = params.ransacTolerance;
    const double confidence = params.ransacConfidence;

    std::vector<unsigned char> bestMask;
    int bestCount = -1;
    std::vector<unsigned char> mask(n);
    std::vector<int> order(n);
    for (int run = 0; run < params.ransacRuns; ++run) {
        std::mt19937_64 rng(splitMix64(seed ^ splitMix64(static_cast<std::uint64_t>(run))));
        std::iota(order.begin(), order.end(), 0);
        int runBest = -1;
        std::vector<unsigned char> runMask;
        double trialsNeeded = params.ransacMaxTrials;
        int trial = 0;
        for (; trial < params.ransacMaxTrials && trial < trialsNeeded; ++trial) {
            // Partial Fisher-Yates: the first sampleSize entries are a uniform sample.
            for (std::size_t k = 0; k < sampleSize; ++k) {
                const std::size_t j = k + static_cast<std::size_t>(rng() % (n - k));
                std::swap(order[k], order[j]);
            }
            const Matrix3 f = fitFundamental(a, b, order, sampleSize);
            int count = 0;
            for (std::size_t i = 0; i < n; ++i) {
                mask[i] = sampson(f, a[i], b[i]) < tolerance ? 1 : 0;
                count += mask[i];
            }
            if (count > runBest) {
                runBest = count;
                runMask = mask;
                // Adaptive number of trials (Hartley & Zisserman 2004, alg 4.5).
                const double w = static_cast<double>(count) / static_cast<double>(n);
                const double pAllInliers = std::pow(w, static_cast<double>(sampleSize));
                if (pAllInliers >= 1.0) {
                    trialsNeeded = 0;
                } else if (pAllInliers > 0.0) {
                    trialsNeeded = std::log(1.0 - confidence) / std::log(1.0 - pAllInliers);
                }
            }
        }
        result.inliersPerRun.push_back(runBest);
        result.trialsPerRun.push_back(trial);
        if (runBest > bestCount) {
            bestCount = runBest;
            bestMask = runMask;
            result.bestRun = run;
        }
    }
    result.ransacRan = true;
    result.inliers = bestMask;
    result.inlierCount = std::max(0, bestCount);
    // Refit on the winning inliers (all pairs if fewer than eight).
    std::vector<int> support;
    for (std::size_t i = 0; i < n; ++i) {
        if (bestMask[i]) {
            support.push_back(static_cast<int>(i));
        }
    }
    if (support.size() < 8) {
        support.resize(n);
        std::iota(support.begin(), support.end(), 0);
    }
    const Matrix3 fn = fitFundamental(a, b, support, support.size());
    Matrix3 f = t2.transpose() * fn * t1;  // back to pixels
    const double norm = f.norm();
    if (norm > 0) {
        f /= norm;
    }
    // Fix the overall sign: the largest-magnitude entry is positive.
    Eigen::Index r = 0;
    Eigen::Index c = 0;
    f.cwiseAbs().maxCoeff(&r, &c);
    if (f(r, c) < 0) {
        f = -f;
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            result.fundamental(i, j) = f(i, j);
        }
    }
    return result;
}

}  // namespace srs
