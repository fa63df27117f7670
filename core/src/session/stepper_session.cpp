#include "srs/session/stepper_session.hpp"

#include <algorithm>

#include "srs/evaluation/recognition_rates.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {

StepperEncoder::StepperEncoder(std::string database, const Parameters& parameters, Variant variant)
    : database_(std::move(database)), parameters_(parameters), variant_(std::move(variant)) {}

int StepperEncoder::steps(std::size_t references, const RecognitionManifest& manifest) const {
    return int(manifest.tests.size()) + (variant_.encodingKey() == "srs" ? 0 : int(references));
}

std::shared_ptr<StepperEncodings> StepperEncoder::run(
    const std::vector<StepperReference>& references, const RecognitionManifest& manifest,
    const JobStep& step, int firstStep, int totalSteps) const {
    auto out = std::make_shared<StepperEncodings>();
    out->key = variant_.encodingKey();
    const EncodingOptions options = EncodingOptions::fromVariant(variant_);
    const ImageLimits limits = ImageLimits::from(parameters_.image);
    const int total = totalSteps > 0 ? totalSteps : steps(references.size(), manifest);
    int n = firstStep;
    if (out->key != "srs") {
        for (const auto& r : references) {
            if (step && !step(n++, total, r.scene.id))
                return nullptr;
            const SceneCapture capture =
                loadSceneCapture(r.frames, database_ + ": scene \"" + r.scene.id + "\"", limits);
            out->references.push_back(
                {r.scene.id, r.scene.place, encodeSceneCell(capture, parameters_, options)});
        }
    }
    for (const auto& t : manifest.tests) {
        if (step && !step(n++, total, t.id))
            return nullptr;
        try {
            const SceneCapture capture = loadSceneCapture(t.frames, t.id, limits);
            out->tests.emplace_back(encodeSceneCell(capture, parameters_, options));
            out->errors.emplace_back();
        } catch (const std::exception& e) {
            out->tests.emplace_back(std::nullopt);
            out->errors.emplace_back(e.what());
        }
    }
    return out;
}

StepperMatcher::StepperMatcher(const Parameters& parameters, int runs)
    : parameters_(parameters), runs_(std::max(runs, 1)) {}

std::optional<std::vector<SteppedTest>> StepperMatcher::run(
    const StepperEncodings& encodings, const std::vector<ReferenceScene>& databaseReferences,
    const RecognitionManifest& manifest, const JobStep& step, int firstStep, int totalSteps) const {
    const auto& references =
        encodings.references.empty() ? databaseReferences : encodings.references;
    const int total = totalSteps > 0 ? totalSteps : firstStep + int(manifest.tests.size()) * runs_;
    std::vector<SteppedTest> out;
    for (std::size_t i = 0; i < manifest.tests.size(); ++i) {
        const auto& t = manifest.tests[i];
        SteppedTest s;
        s.id = t.id;
        s.expect = t.expect;
        s.expectedPlaces = manifest.expectedPlaces(t);
        s.error = encodings.errors[i];
        if (const auto& cell = encodings.tests[i]) {
            for (int k = 0; k < runs_; ++k) {
                if (step && !step(firstStep + int(i) * runs_ + k, total, t.id))
                    return std::nullopt;
                // All channels matched once; every channel mask's Π_s from it, as the
                // evaluator does.
                const auto comparisons = compareWithReferences(*cell, references, parameters_,
                                                               Variant{}, std::uint64_t(k));
                for (std::size_t mask = 1; mask < s.runsByChannels.size(); ++mask) {
                    const ChannelMask channels{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
                    std::vector<MatchStatisticRow> pi;
                    pi.reserve(references.size());
                    for (std::size_t r = 0; r < references.size(); ++r)
                        pi.push_back(statisticRow(comparisons[r].matching, *cell, references[r],
                                                  parameters_, channels));
                    s.runsByChannels[mask].push_back(std::move(pi));
                }
            }
        }
        out.push_back(std::move(s));
    }
    if (step)
        (void)step(total, total, {});
    return out;
}

bool decisionIsCorrect(const SteppedTest& test) {
    if (!test.error.empty())
        return false;
    const auto* match = test.trace.match();
    return runIsCorrect(!test.expect.empty(), test.trace.accepted(),
                        match ? match->referenceId : std::string(),
                        match ? match->place : std::string(), test.expect, test.expectedPlaces);
}

StepperSummary summarise(const std::vector<SteppedTest>& tests) {
    StepperSummary s;
    s.runs = 0;
    for (const auto& t : tests) {
        const bool positive = !t.expect.empty();
        (positive ? s.positives : s.negatives) += 1;
        (positive ? s.correctPositives : s.correctNegatives) += t.correctRuns;
        if (t.error.empty()) {
            ++s.decided;
            s.runs = std::max(s.runs, int(t.runs.size()));
        }
    }
    s.runs = std::max(s.runs, 1);
    const RecognitionRates rates =
        recognitionRates(s.correctPositives, s.positives, s.correctNegatives, s.negatives, s.runs);
    s.pAcc = rates.pAcc;
    s.pRej = rates.pRej;
    s.pOverall = rates.pOverall;
    return s;
}

}  // namespace srs
