#pragma once
// The shortlist index (beyond the thesis; docs/scale.md): global descriptors of
// the references, searched for the K most similar to a test. An interface, so
// that a vector database can stand in for the resident implementation when one
// machine's memory is not enough.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace srs {

struct ShortlistHit {
    std::int64_t sceneId = 0;
    float score = 0;  ///< inner product of the unit global descriptors (cosine)

    friend bool operator==(const ShortlistHit&, const ShortlistHit&) = default;
};

class ShortlistIndex {
  public:
    virtual ~ShortlistIndex() = default;
    [[nodiscard]] virtual std::size_t dimension() const = 0;
    [[nodiscard]] virtual std::size_t size() const = 0;
    /// Adds or replaces the scene's vector (dimension() floats).
    virtual void add(std::int64_t sceneId, std::span<const float> vector) = 0;
    /// Removes the scene (no-op when absent).
    virtual void remove(std::int64_t sceneId) = 0;
    /// The k scenes with the highest score, best first; ties by the lower scene id.
    [[nodiscard]] virtual std::vector<ShortlistHit> search(std::span<const float> query,
                                                           std::size_t k) const = 0;
    /// Resident bytes (vectors and ids).
    [[nodiscard]] virtual std::size_t memoryBytes() const = 0;
};

/// Exact maximum-inner-product search: every vector scored by one Eigen
/// matrix-vector product (docs/scale.md says why not an approximate index).
class ExactInnerProductIndex final : public ShortlistIndex {
  public:
    explicit ExactInnerProductIndex(std::size_t dimension) : dimension_(dimension) {}
    /// Takes `vectors` (ids.size() x dimension, row-major) without copying them;
    /// Error(BadInput) for a size mismatch or a repeated id.
    ExactInnerProductIndex(std::size_t dimension, std::vector<std::int64_t> ids,
                           std::vector<float> vectors);
    [[nodiscard]] std::size_t dimension() const override { return dimension_; }
    [[nodiscard]] std::size_t size() const override { return ids_.size(); }
    void add(std::int64_t sceneId, std::span<const float> vector) override;
    void remove(std::int64_t sceneId) override;
    [[nodiscard]] std::vector<ShortlistHit> search(std::span<const float> query,
                                                   std::size_t k) const override;
    [[nodiscard]] std::size_t memoryBytes() const override;

  private:
    std::size_t dimension_;
    std::vector<float> vectors_;  ///< size() x dimension_, row-major
    std::vector<std::int64_t> ids_;
    std::unordered_map<std::int64_t, std::size_t> rowOf_;
};

}  // namespace srs
