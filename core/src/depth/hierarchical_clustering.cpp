#include "srs/depth/hierarchical_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <string>

#include "srs/error.hpp"

namespace srs {
namespace {

// A cluster is the interval [begin, end) of the sorted values.
struct Interval {
    int begin = 0, end = 0;
    double sum = 0;                // of the values, for the mean
    int version = 0;               // bumped on every merge: stale heap entries are skipped
    int previous = -1, next = -1;  // neighbouring live intervals
    bool alive = true;
};

struct Candidate {
    double cost;
    int left;  // interval ids; the left one starts at sorted position `leftBegin`
    int right;
    int leftBegin;
    int leftVersion, rightVersion;
};

// The heap's top is the cheapest pair, then the leftmost one.
struct CostlierOrFurtherRight {
    bool operator()(const Candidate& a, const Candidate& b) const {
        if (a.cost != b.cost)
            return a.cost > b.cost;
        return a.leftBegin > b.leftBegin;
    }
};

}  // namespace

Clustering1d clusterHierarchically1d(std::span<const double> values, int clusterCount,
                                     AhcLinkage linkage) {
    if (clusterCount < 1)
        throwBadInput("hierarchical clustering: cluster count " + std::to_string(clusterCount) +
                      " must be at least 1");
    const int n = static_cast<int>(values.size());
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(values[i]))
            throwBadInput("hierarchical clustering: value " + std::to_string(i) + " is not finite");

    Clustering1d result;
    result.labels.assign(values.size(), 0);
    if (n == 0)
        return result;

    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return values[a] < values[b]; });
    std::vector<double> sorted(n);
    for (int i = 0; i < n; ++i)
        sorted[i] = values[order[i]];

    std::vector<Interval> intervals(n);
    for (int i = 0; i < n; ++i) {
        intervals[i].begin = i;
        intervals[i].end = i + 1;
        intervals[i].sum = sorted[i];
        intervals[i].previous = i - 1;
        intervals[i].next = i + 1 < n ? i + 1 : -1;
    }

    auto cost = [&](const Interval& a, const Interval& b) {
        const double countA = a.end - a.begin, countB = b.end - b.begin;
        switch (linkage) {
            case AhcLinkage::Single:
                return sorted[b.begin] - sorted[a.end - 1];
            case AhcLinkage::Average:
                return b.sum / countB - a.sum / countA;
            case AhcLinkage::Ward: {
                const double gap = b.sum / countB - a.sum / countA;
                return countA * countB / (countA + countB) * gap * gap;
            }
        }
        return 0.0;
    };
    std::priority_queue<Candidate, std::vector<Candidate>, CostlierOrFurtherRight> heap;
    auto push = [&](int left, int right) {
        const Interval& a = intervals[left];
        const Interval& b = intervals[right];
        heap.push({cost(a, b), left, right, a.begin, a.version, b.version});
    };
    for (int i = 0; i + 1 < n; ++i)
        push(i, i + 1);

    const int target = std::min(clusterCount, n);
    int live = n;
    result.mergeCosts.reserve(n - target);
    while (live > target) {
        const Candidate top = heap.top();
        heap.pop();
        Interval& a = intervals[top.left];
        Interval& b = intervals[top.right];
        if (!a.alive || !b.alive || a.version != top.leftVersion || b.version != top.rightVersion)
            continue;
        result.mergeCosts.push_back(top.cost);
        a.end = b.end;
        a.sum += b.sum;
        ++a.version;
        b.alive = false;
        a.next = b.next;
        if (b.next >= 0)
            intervals[b.next].previous = top.left;
        --live;
        if (a.previous >= 0)
            push(a.previous, top.left);
        if (a.next >= 0)
            push(top.left, a.next);
    }

    int label = 0;
    for (int id = 0; id >= 0; id = intervals[id].next) {
        const Interval& interval = intervals[id];
        for (int i = interval.begin; i < interval.end; ++i)
            result.labels[order[i]] = label;
        result.sizes.push_back(interval.end - interval.begin);
        ++label;
    }
    return result;
}

}  // namespace srs
