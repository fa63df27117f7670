#include "test_query.hpp"

#include <QElapsedTimer>

#include "srs/error.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::studio {

QueryOutcome queryTestScene(const StudioDatabase& database, const Parameters& parameters,
                            const QString& f1, const QString& f2) {
    const std::string p1 = f1.toStdString(), p2 = f2.toStdString();
    QueryOutcome out;
    out.f1 = f1;
    out.f2 = f2;
    try {
        if (p1.empty())
            throwBadInput("no test frame given");
        const SceneCapture capture = loadSceneCapture(p1, p2, ImageLimits::from(parameters.image));
        QElapsedTimer clock;
        clock.start();
        const SceneEncoding encoding = encodeScene(capture, parameters);
        out.encodeMs = double(clock.elapsed());
        out.warnings = encoding.warnings;
        out.testFrame = capture.f1;
        out.testFrame2 = capture.f2;
        out.parametersJson = toJson(parameters);
        DatabaseQuery q = database.query(encoding.cell, parameters);
        out.comparisonOf.assign(database.scenes.size(), -1);
        for (std::size_t i = 0; i < q.sceneIds.size(); ++i)
            if (const int index = database.indexOfId(q.sceneIds[i]); index >= 0)
                out.comparisonOf[std::size_t(index)] = int(i);
        out.search = q.search;
        out.explanation = explainQuery(encoding.cell, &encoding, q.references,
                                       &q.result.comparisons, q.result.trace, parameters);
        out.explanation.parametersProfile = database.databaseParameters().profile;
        out.result = std::move(q.result);
    } catch (const std::exception& e) {
        out.error = QString::fromStdString(e.what());
    }
    return out;
}

}  // namespace srs::studio
