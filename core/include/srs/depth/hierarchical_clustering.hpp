#pragma once
// Agglomerative hierarchical clustering of 1-D values (thesis sec 5.2.3).
//
// For single, average and Ward linkage every cluster of 1-D values stays an
// interval of the sorted values, and the closest pair of clusters is always a
// pair of neighbours (docs/depth.md gives the argument); so the greedy merge
// sequence needs only the n-1 neighbour pairs in a heap: O(n log n).
#include <span>
#include <vector>

#include "srs/parameters/depth_parameters.hpp"

namespace srs {

struct Clustering1d {
    /// Cluster of each input value, 0 .. clusterCount-1, numbered by increasing value.
    std::vector<int> labels;
    /// Number of values in each cluster.
    std::vector<int> sizes;
    /// Linkage cost of each merge, in merge order (n - clusterCount entries).
    std::vector<double> mergeCosts;
};

/// Greedy AHC of `values` down to min(clusterCount, values.size()) clusters.
/// Merge costs between interval clusters A < B:
///   single: min(B) - max(A); average: mean(B) - mean(A) (= the mean pairwise
///   distance for intervals); Ward: |A||B| / (|A|+|B|) (mean(B) - mean(A))^2.
/// Ties: the leftmost pair (smallest values) merges first; equal values keep
/// their input order. Throws Error(BadInput) for clusterCount < 1 or a value
/// that is not finite.
[[nodiscard]] Clustering1d clusterHierarchically1d(std::span<const double> values, int clusterCount,
                                                   AhcLinkage linkage);

}  // namespace srs
