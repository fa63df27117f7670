#include "srs/parameters.hpp"
#include <algorithm>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "srs/error.hpp"
#include "srs/file_system.hpp"

namespace srs {

namespace {

using nlohmann::ordered_json;

template <class Group>
void describeErased(void* object, FieldVisitor& v) {
    describe(*static_cast<Group*>(object), v);
}

std::string formatNumber(double x) {
    std::ostringstream s;
    s.precision(12);
    s << x;
    return s.str();
}

class JsonWriter final : public FieldVisitor {
  public:
    explicit JsonWriter(ordered_json& out) : out_(out) {}
    void field(std::string_view key, double& value, double, double, std::string_view) override {
        out_[std::string(key)] = value;
    }
    void field(std::string_view key, int& value, int, int, std::string_view) override {
        out_[std::string(key)] = value;
    }
    void field(std::string_view key, bool& value, std::string_view) override {
        out_[std::string(key)] = value;
    }
    void choice(std::string_view key, int& index, std::initializer_list<std::string_view> names,
                std::string_view) override {
        const std::string name(*(names.begin() + index));
        if (name == "true" || name == "false")  // a choice that extends a former flag
            out_[std::string(key)] = name == "true";
        else
            out_[std::string(key)] = name;
    }

  private:
    ordered_json& out_;
};

class JsonReader final : public FieldVisitor {
  public:
    JsonReader(const ordered_json& in, std::string group, std::string_view source)
        : in_(in), group_(std::move(group)), source_(source) {}

    void field(std::string_view key, double& value, double min, double max,
               std::string_view) override {
        const ordered_json* j = find(key);
        if (j == nullptr)
            return;
        if (!j->is_number())
            fail(key, "must be a number");
        const double x = j->get<double>();
        if (!std::isfinite(x) || x < min || x > max)
            fail(key, "= " + formatNumber(x) + " is out of range [" + formatNumber(min) + ", " +
                          formatNumber(max) + "]");
        value = x;
    }
    void field(std::string_view key, int& value, int min, int max, std::string_view) override {
        const ordered_json* j = find(key);
        if (j == nullptr)
            return;
        if (!j->is_number_integer())
            fail(key, "must be an integer");
        const auto x = j->get<long long>();
        if (x < min || x > max)
            fail(key, "= " + std::to_string(x) + " is out of range [" + std::to_string(min) + ", " +
                          std::to_string(max) + "]");
        value = static_cast<int>(x);
    }
    void field(std::string_view key, bool& value, std::string_view) override {
        const ordered_json* j = find(key);
        if (j == nullptr)
            return;
        if (!j->is_boolean())
            fail(key, "must be true or false");
        value = j->get<bool>();
    }
    void choice(std::string_view key, int& index, std::initializer_list<std::string_view> names,
                std::string_view) override {
        const ordered_json* j = find(key);
        if (j == nullptr)
            return;
        std::string allowed;
        for (auto n : names)
            allowed += (allowed.empty() ? "" : ", ") + std::string(n);
        // a choice that extends a former flag takes true and false as JSON booleans too
        const bool flagLike = std::find(names.begin(), names.end(), "true") != names.end();
        if (!j->is_string() && !(flagLike && j->is_boolean()))
            fail(key, "must be one of: " + allowed);
        const auto s = j->is_boolean() ? std::string(j->get<bool>() ? "true" : "false")
                                       : j->get<std::string>();
        int i = 0;
        for (auto n : names) {
            if (n == s) {
                index = i;
                return;
            }
            ++i;
        }
        fail(key, "= \"" + s + "\" is not one of: " + allowed);
    }
    const std::set<std::string>& seen() const { return seen_; }

  private:
    const ordered_json* find(std::string_view key) {
        seen_.insert(std::string(key));
        auto it = in_.find(std::string(key));
        return it == in_.end() ? nullptr : &*it;
    }
    [[noreturn]] void fail(std::string_view key, const std::string& what) const {
        throwBadInput("parameters (" + std::string(source_) + "): \"" + group_ + "." +
                      std::string(key) + "\" " + what);
    }
    const ordered_json& in_;
    std::string group_;
    std::string_view source_;
    std::set<std::string> seen_;
};

template <class F>
class LambdaGroupVisitor final : public GroupVisitor {
  public:
    explicit LambdaGroupVisitor(F f) : f_(std::move(f)) {}
    void group(std::string_view name, void (*d)(void*, FieldVisitor&), void* object) override {
        f_(name, d, object);
    }

  private:
    F f_;
};

template <class F>
void forEachGroup(Parameters& p, F f) {
    LambdaGroupVisitor<F> v(std::move(f));
    describe(p, v);
}

class Hasher final : public FieldVisitor {
  public:
    void mix(std::string_view bytes) {
        for (unsigned char c : bytes) {
            h_ ^= c;
            h_ *= 1099511628211ULL;
        }
    }
    void field(std::string_view key, double& value, double, double, std::string_view) override {
        // fields added after databases were made, at their off value, leave the hash (and
        // so every stored encoding and calibration) as it was
        if (value == 0 && (key == "consistency_angle_bin" || key == "consistency_scale_bin"))
            return;
        mix(key);
        mix(formatNumber(value));
    }
    void field(std::string_view key, int& value, int, int, std::string_view) override {
        if (key == "threads")
            return;  // the thread count never changes a result
        mix(key);
        mix(std::to_string(value));
    }
    void field(std::string_view key, bool& value, std::string_view) override {
        mix(key);
        mix(value ? "1" : "0");
    }
    void choice(std::string_view key, int& index, std::initializer_list<std::string_view>,
                std::string_view) override {
        if (index == 0 && key == "surf_cap_selection")
            return;  // added after databases were made: its default leaves the hash as it was
        mix(key);
        mix(std::to_string(index));
    }
    std::uint64_t value() const { return h_; }

  private:
    std::uint64_t h_ = 14695981039346656037ULL;
};

/// Every encoding key's value as text, in the listing's order (encodingDifferences).
class EncodingRecorder final : public FieldVisitor {
  public:
    explicit EncodingRecorder(std::vector<std::pair<std::string, std::string>>& out) : out_(out) {}
    std::string group;
    void field(std::string_view key, double& value, double, double, std::string_view) override {
        add(key, formatNumber(value));
    }
    void field(std::string_view key, int& value, int, int, std::string_view) override {
        if (key != "threads")  // as encodingHash: the thread count never changes a result
            add(key, std::to_string(value));
    }
    void field(std::string_view key, bool& value, std::string_view) override {
        add(key, value ? "true" : "false");
    }
    void choice(std::string_view key, int& index, std::initializer_list<std::string_view> names,
                std::string_view) override {
        add(key, std::string(*(names.begin() + index)));
    }

  private:
    void add(std::string_view key, std::string value) {
        out_.emplace_back(group + "." + std::string(key), std::move(value));
    }
    std::vector<std::pair<std::string, std::string>>& out_;
};

std::vector<std::pair<std::string, std::string>> encodingValues(const Parameters& parameters) {
    Parameters p = parameters;
    std::vector<std::pair<std::string, std::string>> out;
    EncodingRecorder r(out);
    forEachGroup(p, [&](std::string_view name, auto d, void* object) {
        if (name != "saliency" && name != "features" && name != "depth")
            return;  // the groups encodingHash reads
        r.group = std::string(name);
        d(object, r);
    });
    return out;
}

class Lister final : public FieldVisitor {
  public:
    Lister(std::string group, std::ostringstream& out) : group_(std::move(group)), out_(out) {}
    void field(std::string_view key, double& value, double min, double max,
               std::string_view doc) override {
        line(key, formatNumber(value), "[" + formatNumber(min) + ", " + formatNumber(max) + "]",
             doc);
    }
    void field(std::string_view key, int& value, int min, int max, std::string_view doc) override {
        line(key, std::to_string(value),
             "[" + std::to_string(min) + ", " + std::to_string(max) + "]", doc);
    }
    void field(std::string_view key, bool& value, std::string_view doc) override {
        line(key, value ? "true" : "false", "true|false", doc);
    }
    void choice(std::string_view key, int& index, std::initializer_list<std::string_view> names,
                std::string_view doc) override {
        std::string allowed;
        for (auto n : names)
            allowed += (allowed.empty() ? "" : "|") + std::string(n);
        line(key, std::string(*(names.begin() + index)), allowed, doc);
    }

  private:
    void line(std::string_view key, const std::string& def, const std::string& range,
              std::string_view doc) {
        out_ << "  " << group_ << '.' << key << " = " << def << "  " << range << "  " << doc
             << '\n';
    }
    std::string group_;
    std::ostringstream& out_;
};

}  // namespace

void describe(Parameters& p, GroupVisitor& v) {
    v.group("saliency", &describeErased<SaliencyParameters>, &p.saliency);
    v.group("features", &describeErased<FeatureParameters>, &p.features);
    v.group("depth", &describeErased<DepthParameters>, &p.depth);
    v.group("decision", &describeErased<DecisionParameters>, &p.decision);
    v.group("evaluation", &describeErased<EvaluationParameters>, &p.evaluation);
    v.group("shortlist", &describeErased<ShortlistParameters>, &p.shortlist);
    v.group("image", &describeErased<ImageParameters>, &p.image);
}

std::string toJson(const Parameters& parameters, int indent) {
    Parameters p = parameters;
    ordered_json out = ordered_json::object();
    forEachGroup(p, [&](std::string_view name, auto d, void* object) {
        ordered_json g = ordered_json::object();
        JsonWriter w(g);
        d(object, w);
        out[std::string(name)] = std::move(g);
    });
    return out.dump(indent);
}

Parameters parametersFromJson(std::string_view json, std::string_view source,
                              const Parameters& base) {
    requireNoNulBytes(json, "parameters (" + std::string(source) + ")");
    ordered_json in;
    try {
        in = ordered_json::parse(json.begin(), json.end());
    } catch (const nlohmann::json::exception& e) {  // syntax, or a number out of range (1e99999)
        throwBadInput("parameters (" + std::string(source) + "): not valid JSON: " + e.what());
    }
    if (!in.is_object())
        throwBadInput("parameters (" + std::string(source) + "): expected a JSON object");
    Parameters p = base;
    std::set<std::string> groups;
    forEachGroup(p, [&](std::string_view name, auto d, void* object) {
        groups.insert(std::string(name));
        auto it = in.find(std::string(name));
        if (it == in.end())
            return;
        if (!it->is_object())
            throwBadInput("parameters (" + std::string(source) + "): \"" + std::string(name) +
                          "\" must be an object");
        JsonReader r(*it, std::string(name), source);
        d(object, r);
        for (const auto& [key, value] : it->items()) {
            if (r.seen().count(key) == 0) {
                std::string known;
                for (const auto& k : r.seen())
                    known += (known.empty() ? "" : ", ") + k;
                throwBadInput("parameters (" + std::string(source) + "): unknown key \"" +
                              std::string(name) + "." + key + "\"; known keys of \"" +
                              std::string(name) + "\": " + known);
            }
        }
    });
    for (const auto& [key, value] : in.items()) {
        if (groups.count(key) == 0)
            throwBadInput("parameters (" + std::string(source) + "): unknown group \"" + key +
                          "\"; groups are saliency, features, depth, decision, evaluation, "
                          "shortlist, image");
    }
    try {
        validate(p);
    } catch (const Error& e) {  // cross-field constraints: name the file they came from
        std::string message = e.what();
        const std::string plain = "parameters: ";
        if (message.rfind(plain, 0) == 0)
            message = "parameters (" + std::string(source) + "): " + message.substr(plain.size());
        throw Error(e.kind(), message);
    }
    return p;
}

Parameters loadParameters(const std::filesystem::path& file, const Parameters& base) {
    requireRegularFile(file, "a parameters file");  // a FIFO would block the read forever
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::Io, "cannot read parameters file " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return parametersFromJson(s.str(), file.string(), base);
}

void saveParameters(const Parameters& p, const std::filesystem::path& file) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
        throw Error(ErrorKind::Io, "cannot write parameters file " + file.string());
    out << toJson(p) << '\n';
    if (!out)
        throw Error(ErrorKind::Io, "failed writing parameters file " + file.string());
}

void validate(const Parameters& p) {
    const auto& s = p.saliency;
    if (s.roiMin > s.roiMax)
        throwBadInput("parameters: saliency.roi_min (" + std::to_string(s.roiMin) +
                      ") must not exceed saliency.roi_max (" + std::to_string(s.roiMax) + ")");
    if (s.centreMin > s.centreMax)
        throwBadInput("parameters: saliency.centre_min must not exceed saliency.centre_max");
    if (s.deltaMin > s.deltaMax)
        throwBadInput("parameters: saliency.delta_min must not exceed saliency.delta_max");
    if (s.centreMax + s.deltaMax > s.pyramidScales)
        throwBadInput("parameters: saliency.centre_max + saliency.delta_max (" +
                      std::to_string(s.centreMax + s.deltaMax) +
                      ") must not exceed saliency.pyramid_scales (" +
                      std::to_string(s.pyramidScales) + ")");
    if (s.edgeCannyLow > s.edgeCannyHigh)
        throwBadInput("parameters: saliency.edge_canny_low must not exceed edge_canny_high");
    if (p.features.ransacPointsPerTrial > p.features.ransacMinPoints)
        throwBadInput(
            "parameters: features.ransac_points_per_trial must not exceed "
            "features.ransac_min_points");
    // RANSAC's work, capped at what finishes in seconds (docs/reliability.md): at most
    // runs x trials fundamental-matrix fits per verification
    if (static_cast<long long>(p.features.ransacRuns) * p.features.ransacMaxTrials >
        kMaxRansacTrials)
        throwBadInput("parameters: features.ransac_runs × features.ransac_max_trials (" +
                      std::to_string(static_cast<long long>(p.features.ransacRuns) *
                                     p.features.ransacMaxTrials) +
                      ") must not exceed " + std::to_string(kMaxRansacTrials) +
                      ": more does not finish in seconds");
    // saliency's work, capped likewise: working pixels x the passes of N2 and the ROI search
    const long long saliencyWork = static_cast<long long>(s.workingWidth) * s.workingHeight *
                                   (s.n2Iterations + s.roiMaxIterations);
    if (saliencyWork > kMaxSaliencyPassPixels)
        throwBadInput(
            "parameters: saliency.working_width × working_height × (n2_iterations + "
            "roi_max_iterations) (" +
            std::to_string(s.workingWidth) + " × " + std::to_string(s.workingHeight) + " × " +
            std::to_string(s.n2Iterations + s.roiMaxIterations) + " = " +
            std::to_string(saliencyWork) + ") must not exceed " +
            std::to_string(kMaxSaliencyPassPixels) +
            " (24 passes at 4096 × 4096): more does not finish in seconds");
    if (p.features.keypointBudgetMin > 0 && p.features.keypointBudgetMax > 0 &&
        p.features.keypointBudgetMin > p.features.keypointBudgetMax)
        throwBadInput("parameters: features.keypoint_budget_min (" +
                      std::to_string(p.features.keypointBudgetMin) +
                      ") must not exceed features.keypoint_budget_max (" +
                      std::to_string(p.features.keypointBudgetMax) + ")");
    if (p.features.consistencyAngleBin > 0 && p.features.consistencyAngleBin < 1)
        throwBadInput(
            "parameters: features.consistency_angle_bin must be 0 (off) or at least 1 "
            "degree");
    if (p.features.consistencyScaleBin > 0 && p.features.consistencyScaleBin < 0.05)
        throwBadInput(
            "parameters: features.consistency_scale_bin must be 0 (off) or at least "
            "0.05 octave");
    if (p.depth.consistencyNeighbours > 0 &&
        p.depth.consistencySupport > p.depth.consistencyNeighbours)
        throwBadInput("parameters: depth.consistency_support (" +
                      std::to_string(p.depth.consistencySupport) +
                      ") must not exceed depth.consistency_neighbours (" +
                      std::to_string(p.depth.consistencyNeighbours) + ")");
}

std::uint64_t encodingHash(const Parameters& parameters) {
    Parameters p = parameters;
    Hasher h;
    forEachGroup(p, [&](std::string_view name, auto d, void* object) {
        if (name != "saliency" && name != "features" && name != "depth")
            return;
        h.mix(name);
        d(object, h);
    });
    return h.value();
}

std::string encodingHashHex(const Parameters& p) {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx",
                  static_cast<unsigned long long>(encodingHash(p)));
    return buffer;
}

std::vector<std::string> encodingDifferences(const Parameters& from, const Parameters& to) {
    const auto a = encodingValues(from);
    const auto b = encodingValues(to);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (a[i].second != b[i].second)
            out.push_back(a[i].first + " " + a[i].second + " -> " + b[i].second);
    return out;
}

std::string describeParameters() {
    Parameters p;
    std::ostringstream out;
    forEachGroup(p, [&](std::string_view name, auto d, void* object) {
        Lister l{std::string(name), out};
        d(object, l);
    });
    return out.str();
}

}  // namespace srs
