#include "srs/database/shortlist_index.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <string>

#include "srs/error.hpp"

namespace srs {

ExactInnerProductIndex::ExactInnerProductIndex(std::size_t dimension, std::vector<std::int64_t> ids,
                                               std::vector<float> vectors)
    : dimension_(dimension), vectors_(std::move(vectors)), ids_(std::move(ids)) {
    if (vectors_.size() != ids_.size() * dimension_)
        throwBadInput("shortlist index: " + std::to_string(vectors_.size()) + " floats for " +
                      std::to_string(ids_.size()) + " vectors of dimension " +
                      std::to_string(dimension_));
    rowOf_.reserve(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i)
        if (!rowOf_.emplace(ids_[i], i).second)
            throwBadInput("shortlist index: scene " + std::to_string(ids_[i]) + " twice");
}

void ExactInnerProductIndex::add(std::int64_t sceneId, std::span<const float> vector) {
    if (vector.size() != dimension_)
        throwBadInput("shortlist index: a vector of " + std::to_string(vector.size()) +
                      " floats for an index of dimension " + std::to_string(dimension_));
    if (const auto it = rowOf_.find(sceneId); it != rowOf_.end()) {
        std::copy(vector.begin(), vector.end(),
                  vectors_.begin() + static_cast<std::ptrdiff_t>(it->second * dimension_));
        return;
    }
    rowOf_.emplace(sceneId, ids_.size());
    ids_.push_back(sceneId);
    vectors_.insert(vectors_.end(), vector.begin(), vector.end());
}

void ExactInnerProductIndex::remove(std::int64_t sceneId) {
    const auto it = rowOf_.find(sceneId);
    if (it == rowOf_.end())
        return;
    const std::size_t row = it->second, last = ids_.size() - 1;
    if (row != last) {  // the last row moves into the hole
        std::copy_n(vectors_.begin() + static_cast<std::ptrdiff_t>(last * dimension_), dimension_,
                    vectors_.begin() + static_cast<std::ptrdiff_t>(row * dimension_));
        ids_[row] = ids_[last];
        rowOf_[ids_[row]] = row;
    }
    ids_.pop_back();
    vectors_.resize(ids_.size() * dimension_);
    rowOf_.erase(sceneId);
}

std::vector<ShortlistHit> ExactInnerProductIndex::search(std::span<const float> query,
                                                         std::size_t k) const {
    if (query.size() != dimension_)
        throwBadInput("shortlist index: a query of " + std::to_string(query.size()) +
                      " floats for an index of dimension " + std::to_string(dimension_));
    const auto n = static_cast<Eigen::Index>(ids_.size());
    if (n == 0 || k == 0)
        return {};
    using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMajor> m(vectors_.data(), n, static_cast<Eigen::Index>(dimension_));
    const Eigen::Map<const Eigen::VectorXf> q(query.data(), static_cast<Eigen::Index>(dimension_));
    const Eigen::VectorXf scores = m * q;
    std::vector<ShortlistHit> hits(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i)
        hits[i] = {ids_[i], scores[static_cast<Eigen::Index>(i)]};
    const auto better = [](const ShortlistHit& a, const ShortlistHit& b) {
        return a.score != b.score ? a.score > b.score : a.sceneId < b.sceneId;
    };
    k = std::min(k, hits.size());
    std::partial_sort(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(k), hits.end(),
                      better);
    hits.resize(k);
    return hits;
}

std::size_t ExactInnerProductIndex::memoryBytes() const {
    return vectors_.capacity() * sizeof(float) + ids_.capacity() * sizeof(std::int64_t) +
           rowOf_.size() * (sizeof(std::int64_t) + sizeof(std::size_t) + 2 * sizeof(void*));
}

}  // namespace srs
