// AHC of 1-D values (thesis sec 5.2.3): the O(n log n) neighbour-heap algorithm
// against a brute-force O(n^3) reference written from the linkage definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "srs/depth/hierarchical_clustering.hpp"
#include "srs/error.hpp"

namespace srs {
namespace {

// Linkage costs straight from their definitions over the members.
double definitionCost(const std::vector<double>& a, const std::vector<double>& b,
                      AhcLinkage linkage) {
    switch (linkage) {
        case AhcLinkage::Single: {
            double best = std::numeric_limits<double>::infinity();
            for (double x : a)
                for (double y : b)
                    best = std::min(best, std::abs(x - y));
            return best;
        }
        case AhcLinkage::Average: {
            double sum = 0;
            for (double x : a)
                for (double y : b)
                    sum += std::abs(x - y);
            return sum / (a.size() * b.size());
        }
        case AhcLinkage::Ward: {  // increase of the within-cluster sum of squares
            auto sse = [](const std::vector<double>& v) {
                double mean = 0;
                for (double x : v)
                    mean += x;
                mean /= v.size();
                double s = 0;
                for (double x : v)
                    s += (x - mean) * (x - mean);
                return s;
            };
            std::vector<double> both = a;
            both.insert(both.end(), b.begin(), b.end());
            return sse(both) - sse(a) - sse(b);
        }
    }
    return 0;
}

// Brute force: every step scans all pairs of clusters. Clusters are kept in the
// order of their smallest sorted position so ties resolve like the fast code.
std::vector<int> bruteForceLabels(const std::vector<double>& values, int k, AhcLinkage linkage) {
    const int n = static_cast<int>(values.size());
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return values[a] < values[b]; });
    std::vector<std::vector<int>> clusters;  // sorted positions
    for (int i = 0; i < n; ++i)
        clusters.push_back({i});
    auto members = [&](const std::vector<int>& c) {
        std::vector<double> m;
        for (int p : c)
            m.push_back(values[order[p]]);
        return m;
    };
    while (static_cast<int>(clusters.size()) > std::max(k, 1)) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t bi = 0, bj = 1;
        for (std::size_t i = 0; i < clusters.size(); ++i)
            for (std::size_t j = i + 1; j < clusters.size(); ++j) {
                const double c =
                    definitionCost(members(clusters[i]), members(clusters[j]), linkage);
                if (c < best) {
                    best = c;
                    bi = i;
                    bj = j;
                }
            }
        clusters[bi].insert(clusters[bi].end(), clusters[bj].begin(), clusters[bj].end());
        std::sort(clusters[bi].begin(), clusters[bi].end());
        clusters.erase(clusters.begin() + bj);
        std::sort(clusters.begin(), clusters.end());
    }
    std::vector<int> labels(n);
    for (std::size_t c = 0; c < clusters.size(); ++c)
        for (int p : clusters[c])
            labels[order[p]] = static_cast<int>(c);
    return labels;
}

class AhcVersusBruteForce : public ::testing::TestWithParam<AhcLinkage> {};

TEST_P(AhcVersusBruteForce, SamePartitionOnRandomInputs) {
    const AhcLinkage linkage = GetParam();
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 250; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 40);
        const int k = 1 + static_cast<int>(rng() % n);
        std::vector<double> values(n);
        // Mixtures of a few layers, like clustered proximities.
        std::uniform_real_distribution<double> centre(0.0, 1.0);
        std::normal_distribution<double> spread(0.0, trial % 2 ? 0.02 : 0.2);
        std::vector<double> centres = {centre(rng), centre(rng), centre(rng)};
        for (double& v : values)
            v = centres[rng() % 3] + spread(rng);
        const Clustering1d fast = clusterHierarchically1d(values, k, linkage);
        const std::vector<int> reference = bruteForceLabels(values, k, linkage);
        ASSERT_EQ(fast.labels, reference) << "trial " << trial << " n " << n << " k " << k;
        ASSERT_EQ(static_cast<int>(fast.sizes.size()), k);
        ASSERT_EQ(static_cast<int>(fast.mergeCosts.size()), n - k);
    }
}

INSTANTIATE_TEST_SUITE_P(Linkages, AhcVersusBruteForce,
                         ::testing::Values(AhcLinkage::Single, AhcLinkage::Average,
                                           AhcLinkage::Ward));

TEST(Ahc, HandExample) {
    // Gaps 1, 9, 1, 19: the two cheap merges join {0,1} and {10,11}.
    const std::vector<double> values = {30, 0, 11, 1, 10};
    for (AhcLinkage linkage : {AhcLinkage::Single, AhcLinkage::Average, AhcLinkage::Ward}) {
        const Clustering1d c = clusterHierarchically1d(values, 3, linkage);
        EXPECT_EQ(c.labels, (std::vector<int>{2, 0, 1, 0, 1}));
        EXPECT_EQ(c.sizes, (std::vector<int>{2, 2, 1}));
    }
}

TEST(Ahc, LinkagesDiffer) {
    // Hand-computed merges of {0, 1, 2, 3, 6.6}. Ward: 0+1 (cost 1*1/2*1^2 = 0.5,
    // leftmost of three ties), then 2+3 (0.5, cheaper than {0,1}+2 = 2/3*1.5^2 =
    // 1.5), then {0,1}+{2,3} would cost 2*2/4*2^2 = 4 < {2,3}+6.6 = 2/3*4.1^2:
    // stopped at k = 3. Single: the three gaps of 1 merge first, 6.6 stays alone.
    const std::vector<double> values = {0, 1, 2, 3, 6.6};
    const Clustering1d ward = clusterHierarchically1d(values, 3, AhcLinkage::Ward);
    EXPECT_EQ(ward.labels, (std::vector<int>{0, 0, 1, 1, 2}));
    EXPECT_DOUBLE_EQ(ward.mergeCosts[0], 0.5);  // two singletons 1 apart: 1*1/2*1
    const Clustering1d single = clusterHierarchically1d(values, 2, AhcLinkage::Single);
    EXPECT_EQ(single.labels, (std::vector<int>{0, 0, 0, 0, 1}));
    EXPECT_EQ(single.mergeCosts, (std::vector<double>{1, 1, 1}));
}

TEST(Ahc, TiesMergeLeftmostFirstAndKeepInputOrder) {
    const std::vector<double> values = {5, 5, 5, 5};
    const Clustering1d c = clusterHierarchically1d(values, 2, AhcLinkage::Average);
    EXPECT_EQ(c.labels, (std::vector<int>{0, 0, 0, 1}));
    EXPECT_EQ(c.sizes, (std::vector<int>{3, 1}));
}

TEST(Ahc, EdgeCases) {
    EXPECT_TRUE(clusterHierarchically1d({}, 3, AhcLinkage::Average).labels.empty());
    const std::vector<double> values = {3, 1, 2};
    EXPECT_EQ(clusterHierarchically1d(values, 10, AhcLinkage::Ward).labels,
              (std::vector<int>{2, 0, 1}));
    EXPECT_EQ(clusterHierarchically1d(values, 1, AhcLinkage::Single).labels,
              (std::vector<int>{0, 0, 0}));
    EXPECT_THROW((void)clusterHierarchically1d(values, 0, AhcLinkage::Single), Error);
    const std::vector<double> bad = {1, std::nan(""), 2};
    EXPECT_THROW((void)clusterHierarchically1d(bad, 1, AhcLinkage::Single), Error);
}

TEST(Ahc, LargeInputIsFast) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0, 1);
    std::vector<double> values(200000);
    for (double& v : values)
        v = uniform(rng);
    const auto start = std::chrono::steady_clock::now();
    const Clustering1d c = clusterHierarchically1d(values, 40000, AhcLinkage::Average);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(c.sizes.size(), 40000u);
    EXPECT_LT(seconds, 2.0);  // an O(n^2) algorithm would need minutes
}

}  // namespace
}  // namespace srs
