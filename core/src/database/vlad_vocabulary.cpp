#include "srs/database/vlad_vocabulary.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "../scene/fnv1a.hpp"
#include "srs/error.hpp"
#include "srs/features/kmeans.hpp"

namespace srs {

namespace {

constexpr char kMagic[4] = {'S', 'R', 'S', 'V'};
constexpr int kDescriptorLength = 64;

template <class T>
void put(std::string& out, T v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

VladVocabulary::VladVocabulary(cv::Mat centres) : centres_(std::move(centres)) {
    if (centres_.empty())
        return;
    if (centres_.type() != CV_32F || centres_.cols != kDescriptorLength)
        throwBadInput("VLAD vocabulary: words must be K x 64 floats");
    centres_ = centres_.clone();  // continuous, owned
    detail::Fnv1a h;
    h.value(kVladFormatVersion);
    h.value(centres_.rows);
    h.bytes(centres_.ptr<float>(), centres_.total() * sizeof(float));
    hash_ = h.get();
    norms2_.resize(static_cast<std::size_t>(centres_.rows));
    for (int c = 0; c < centres_.rows; ++c)
        norms2_[static_cast<std::size_t>(c)] =
            static_cast<float>(centres_.row(c).dot(centres_.row(c)));
}

VladVocabulary VladVocabulary::train(const std::vector<const SceneCell*>& cells,
                                     const ShortlistParameters& parameters) {
    std::size_t total = 0;
    for (const auto* cell : cells)
        for (const auto& m : cell->channels)
            total += static_cast<std::size_t>(m.descriptors.rows);
    const std::size_t words = static_cast<std::size_t>(parameters.vocabularySize);
    if (total < words)
        throwBadInput("shortlist vocabulary: the references hold " + std::to_string(total) +
                      " descriptors, fewer than its " + std::to_string(words) + " words");
    const std::size_t cap = static_cast<std::size_t>(parameters.trainingDescriptors);
    const std::size_t step = total <= cap ? 1 : (total + cap - 1) / cap;
    cv::Mat sample(static_cast<int>((total + step - 1) / step), kDescriptorLength, CV_32F);
    std::size_t index = 0;
    int row = 0;
    for (const auto* cell : cells)
        for (const auto& m : cell->channels)
            for (int r = 0; r < m.descriptors.rows; ++r, ++index)
                if (index % step == 0 && row < sample.rows)
                    m.descriptors.row(r).copyTo(sample.row(row++));
    return VladVocabulary(kmeansPlusPlus(sample.rowRange(0, row), static_cast<int>(words),
                                         parameters.kmeansIterations, 0));
}

std::vector<float> VladVocabulary::describe(const SceneCell& cell) const {
    std::vector<double> sum(dimension(), 0.0);
    for (const auto& m : cell.channels)
        for (int r = 0; r < m.descriptors.rows; ++r) {
            const float* x = m.descriptors.ptr<float>(r);
            const int c = nearestCentre(x, centres_, norms2_);
            const float* mu = centres_.ptr<float>(c);
            double* v = sum.data() + static_cast<std::size_t>(c) * kDescriptorLength;
            for (int d = 0; d < kDescriptorLength; ++d)
                v[d] += static_cast<double>(x[d]) - mu[d];
        }
    std::vector<float> out(dimension(), 0.0f);
    double total = 0;
    for (int c = 0; c < words(); ++c) {  // intra-normalisation
        const double* v = sum.data() + static_cast<std::size_t>(c) * kDescriptorLength;
        double n2 = 0;
        for (int d = 0; d < kDescriptorLength; ++d)
            n2 += v[d] * v[d];
        if (n2 <= 0)
            continue;
        const double inv = 1.0 / std::sqrt(n2);
        for (int d = 0; d < kDescriptorLength; ++d)
            out[static_cast<std::size_t>(c) * kDescriptorLength + static_cast<std::size_t>(d)] =
                static_cast<float>(v[d] * inv);
        total += 1.0;  // each non-empty word now has unit length
    }
    if (total > 0) {
        const auto inv = static_cast<float>(1.0 / std::sqrt(total));
        for (auto& v : out)
            v *= inv;
    }
    return out;
}

std::string VladVocabulary::serialise() const {
    std::string out(kMagic, sizeof kMagic);
    put(out, kVladFormatVersion);
    put(out, static_cast<std::uint32_t>(centres_.rows));
    put(out, static_cast<std::uint32_t>(centres_.cols));
    if (!centres_.empty())
        out.append(reinterpret_cast<const char*>(centres_.ptr<float>()),
                   centres_.total() * sizeof(float));
    return out;
}

VladVocabulary VladVocabulary::deserialise(std::string_view bytes, std::string_view source) {
    const auto corrupt = [&](const std::string& what) {
        throw Error(ErrorKind::Corrupt,
                    std::string(source) + ": the shortlist vocabulary is " + what);
    };
    constexpr std::size_t header = sizeof kMagic + 3 * sizeof(std::uint32_t);
    if (bytes.size() < header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        corrupt("not a VLAD vocabulary");
    std::uint32_t version = 0, k = 0, d = 0;
    std::memcpy(&version, bytes.data() + 4, 4);
    std::memcpy(&k, bytes.data() + 8, 4);
    std::memcpy(&d, bytes.data() + 12, 4);
    if (version != kVladFormatVersion)
        corrupt("of format " + std::to_string(version) + ", this srs reads " +
                std::to_string(kVladFormatVersion));
    if (d != kDescriptorLength || k == 0 || k > 1000000 ||
        bytes.size() != header + static_cast<std::size_t>(k) * d * sizeof(float))
        corrupt("damaged (" + std::to_string(bytes.size()) + " bytes for " + std::to_string(k) +
                " x " + std::to_string(d) + " words)");
    cv::Mat centres(static_cast<int>(k), static_cast<int>(d), CV_32F);
    std::memcpy(centres.ptr<float>(), bytes.data() + header,
                static_cast<std::size_t>(k) * d * sizeof(float));
    if (!cv::checkRange(centres))
        corrupt("damaged (a word is not finite)");
    return VladVocabulary(centres);
}

}  // namespace srs
