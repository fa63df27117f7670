#include "srs/session/scene_reencoding.hpp"

#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {

SceneReencoder::SceneReencoder(std::string database, const Parameters& parameters)
    : database_(std::move(database)), parameters_(parameters) {}

ReencodeResult SceneReencoder::run(const std::vector<ReencodeSource>& sources,
                                   const JobStep& step) const {
    ReencodeResult out;
    out.parametersJson = toJson(parameters_, -1);
    const int total = int(sources.size());
    const ImageLimits limits = ImageLimits::from(parameters_.image);
    for (int i = 0; i < total; ++i) {
        const auto& s = sources[std::size_t(i)];
        if (step && !step(i, total, s.name)) {
            out.stopped = true;
            return out;
        }
        const SceneCapture capture =
            loadSceneCapture(s.frames, database_ + ": scene \"" + s.name + "\"", limits);
        out.cells.push_back(encodeSceneCell(capture, parameters_));
        out.ids.push_back(s.id);
    }
    if (step)
        (void)step(total, total, {});
    return out;
}

}  // namespace srs
