#include "scene_stages.hpp"

#include <QElapsedTimer>
#include "srs/image/image_io.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "srs/depth/dense_flow.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/image/pictures.hpp"
#include "srs/widgets/mat_image.hpp"

namespace srs::studio {

namespace {
using widgets::matToImage;

/// The translation context of the stage titles and captions (built in the
/// worker thread; QCoreApplication::translate is thread-safe).
struct Stages {
    Q_DECLARE_TR_FUNCTIONS(srs::studio::Stages)
};

const char* const kChannelNames[3] = {"H", "S", "V"};
constexpr float kShownErrorPx = 5.0f;  ///< the forward-backward error map's colour scale ends here

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

/// A map shown in a colour map, the cursor reading its values.
StagePicture mapPicture(const QString& group, const QString& title, const QString& caption,
                        const cv::Mat& map, const QString& valueName,
                        int colourMap = cv::COLORMAP_JET) {
    StagePicture p{group, title, caption, {}, {}, valueName, colourMap, 0, 1};
    if (map.empty())
        return p;
    cv::Mat values;
    map.convertTo(values, CV_32F);
    double lo = 0, hi = 0;
    cv::minMaxLoc(values, &lo, &hi);
    p.minimum = lo;
    p.maximum = hi;
    p.values = values;
    p.image = matToImage(mapToPicture(values, colourMap));
    return p;
}

StagePicture maskPicture(const QString& group, const QString& title, const QString& caption,
                         const cv::Mat& mask) {
    StagePicture p{group, title, caption, matToImage(mask), {}, {}, -1, 0, 0};
    if (!mask.empty())
        mask.convertTo(p.values, CV_32F);
    p.valueName = QStringLiteral("mask");
    return p;
}

cv::Mat greyBackground(const cv::Mat& bgr) {
    cv::Mat grey, out;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
    return out;
}

ChannelKeypoints oneChannel(const ChannelKeypoints& all, int c) {
    ChannelKeypoints one;
    one.greyscale = all.greyscale;
    one.channels[c].keypoints = all.channels[c].keypoints;
    one.computed[c] = all.computed[c];
    return one;
}

ChannelKeypoints salientKeypoints(const SceneCell& cell, int c) {
    return channelKeypointsOf(cell, static_cast<Channel>(c));
}

cv::Mat flowArrows(const cv::Mat& f1, const std::vector<FlowCorrespondence>& flows,
                   const std::vector<Channel>& channels) {
    cv::Mat out = greyBackground(f1);
    const int thickness = std::max(1, f1.cols / 500);
    for (std::size_t i = 0; i < flows.size(); ++i) {
        const auto& f = flows[i];
        const cv::Scalar colour =
            i < channels.size() ? channelColour(channels[i]) : cv::Scalar(255, 255, 0);
        cv::arrowedLine(out, {int(f.x1), int(f.y1)}, {int(f.x2), int(f.y2)}, colour, thickness,
                        cv::LINE_AA, 0, 0.25);
    }
    return out;
}

cv::Mat depthLayers(const cv::Mat& f1, const std::vector<FlowCorrespondence>& flows,
                    const OrdinalDepthResult& depth) {
    cv::Mat out = greyBackground(f1);
    const int radius = std::max(4, f1.cols / 120);
    const int n = std::max(1, depth.clusterCount - 1);
    for (std::size_t i = 0; i < flows.size() && i < depth.clusterLabels.size(); ++i) {
        const int label = depth.clusterLabels[i];
        if (label < 0)
            continue;
        const cv::Scalar colour = rampColour(depth.clusterCount > 1 ? double(label) / n : 1.0);
        cv::circle(out, {int(flows[i].x1), int(flows[i].y1)}, radius, colour, cv::FILLED,
                   cv::LINE_AA);
        cv::circle(out, {int(flows[i].x1), int(flows[i].y1)}, radius, {0, 0, 0}, 1, cv::LINE_AA);
    }
    return out;
}
/// f1 and f2 as read.
void appendFramePictures(std::vector<StagePicture>& out, const SceneCapture& capture) {
    const QString frames = Stages::tr("Frames");
    out.push_back({frames,
                   QStringLiteral("f1"),
                   qs(capture.f1Path.filename().string()),
                   matToImage(capture.f1),
                   {},
                   {},
                   -1,
                   0,
                   0});
    if (capture.isPair())
        out.push_back({frames,
                       QStringLiteral("f2"),
                       qs(capture.f2Path.filename().string()),
                       matToImage(capture.f2),
                       {},
                       {},
                       -1,
                       0,
                       0});
}

/// The saliency stages (chapter 4): C_f^j, the pyramid levels, P_diff^j(c, s), C^j with
/// their entropy, S_m, D_prox and D̂_prox, S_dm.
void appendSaliencyPictures(std::vector<StagePicture>& out, const SceneCapture& capture,
                            const SceneEncoding& e) {
    const auto& s = e.saliency;
    const QString features = Stages::tr("Composite features");
    for (const auto& f : s.features) {
        const QString key = qs(f.key);
        out.push_back(mapPicture(features, QStringLiteral("C_f^%1").arg(key),
                                 Stages::tr("composite feature %1").arg(key), f.composite,
                                 QStringLiteral("C_f^%1").arg(key)));
    }
    const QString pyramids = Stages::tr("Pyramid levels");
    for (const auto& f : s.features) {
        if (f.channels.empty())
            continue;
        const auto& ch = f.channels.front();
        for (std::size_t k = 0; k < ch.pyramid.size(); ++k)
            out.push_back(mapPicture(
                pyramids, QStringLiteral("P_%1(%2)").arg(qs(ch.name)).arg(k + 1),
                Stages::tr("%1, level %2 of %3").arg(qs(f.key)).arg(k + 1).arg(ch.pyramid.size()),
                ch.pyramid[k], QStringLiteral("P")));
    }
    const QString differences = Stages::tr("Difference maps");
    for (const auto& f : s.features)
        for (const auto& d : f.differences)
            out.push_back(mapPicture(
                differences,
                QStringLiteral("P_diff^%1 (%2,%3)").arg(qs(f.key)).arg(d.centre).arg(d.surround),
                Stages::tr("c = %1, s = %2 (eq 4.2)").arg(d.centre).arg(d.surround), d.map,
                QStringLiteral("P_diff")));
    const QString conspicuity = Stages::tr("Conspicuity maps");
    for (const auto& f : s.features) {
        const QString key = qs(f.key);
        out.push_back(mapPicture(conspicuity,
                                 QStringLiteral("C^%1 · H %2").arg(key).arg(f.entropy, 0, 'f', 2),
                                 Stages::tr("H(C^%1) = %2 bits: its weight in eq 4.4")
                                     .arg(key)
                                     .arg(f.entropy, 0, 'f', 3),
                                 f.conspicuity, QStringLiteral("C^%1").arg(key)));
    }
    const QString saliency = Stages::tr("Saliency");
    out.push_back(mapPicture(saliency, QStringLiteral("S_m"), Stages::tr("saliency map (eq 4.4)"),
                             s.saliencyFrame, QStringLiteral("S_m")));
    if (e.proximityDepth) {
        out.push_back(
            mapPicture(saliency, QStringLiteral("D_prox"),
                       Stages::tr("sparse ordinal proximity at the flows of pass (a) (eq 5.7)"),
                       e.proximityDepth->sparseProximity, QStringLiteral("D_prox")));
        out.push_back(mapPicture(saliency, QStringLiteral("D̂_prox"),
                                 Stages::tr("dense ordinal proximity, nearer = larger (eq 5.7)"),
                                 e.proximityDepth->denseProximity, QStringLiteral("D̂_prox")));
    } else if (!s.proximity.empty()) {
        out.push_back(mapPicture(saliency, QStringLiteral("D̂_prox"),
                                 Stages::tr("dense ordinal proximity"), s.proximity,
                                 QStringLiteral("D̂_prox")));
    }
    out.push_back(mapPicture(saliency, QStringLiteral("S_dm"),
                             capture.isPair()
                                 ? Stages::tr("depth-weighted saliency D̂_prox × S_m (eq 4.5)")
                                 : Stages::tr("single frame: S_dm = S_m"),
                             s.depthWeightedFrame, QStringLiteral("S_dm")));
}

/// The ROI steps: S_dm as 8 bits, each pass's edges, dilation and fill, the kept mask, L_m.
void appendRoiPictures(std::vector<StagePicture>& out, const SceneCapture& capture,
                       const SceneEncoding& e) {
    (void)capture;
    const QString rois = Stages::tr("ROI extraction");
    const auto& r = e.rois;
    out.push_back(mapPicture(rois, Stages::tr("S_dm (8 bit)"), Stages::tr("input of the ROI steps"),
                             r.input, QStringLiteral("S_dm"), -1));
    for (std::size_t i = 0; i < r.iterations.size(); ++i) {
        const auto& it = r.iterations[i];
        const QString pass = Stages::tr("pass %1, t_edge = %2, %3 ROIs%4")
                                 .arg(i + 1)
                                 .arg(it.tEdge, 0, 'f', 3)
                                 .arg(it.count)
                                 .arg(int(i) == r.chosen ? Stages::tr(" (kept)") : QString());
        out.push_back(maskPicture(rois, Stages::tr("1 edges #%1").arg(i + 1), pass, it.edges));
        out.push_back(maskPicture(rois, Stages::tr("2 dilated #%1").arg(i + 1), pass, it.dilated));
        out.push_back(maskPicture(rois, Stages::tr("3 filled #%1").arg(i + 1), pass, it.filled));
    }
    out.push_back(maskPicture(rois, Stages::tr("4 selected"),
                              Stages::tr("the kept mask after dropping small ROIs"),
                              r.filledFrame));
    {
        StagePicture lm{
            rois,
            QStringLiteral("L_m"),
            Stages::tr("%1 ROIs in false colour%2")
                .arg(r.rois.size())
                .arg(r.converged ? QString() : Stages::tr(" (t_edge did not converge)")),
            matToImage(labelsToFalseColour(r.labels)),
            {},
            QStringLiteral("label"),
            -1,
            0,
            0};
        if (!r.labels.empty())
            r.labels.convertTo(lm.values, CV_32F);
        out.push_back(lm);
    }
}

/// The whole-frame and the salient SURF keypoints of each channel.
void appendKeypointPictures(std::vector<StagePicture>& out, const SceneCapture& capture,
                            const SceneEncoding& e) {
    const QString keypoints = Stages::tr("Keypoints");
    for (int c = 0; c < 3; ++c) {
        if (!e.keypoints1.computed[c])
            continue;
        const auto one = oneChannel(e.keypoints1, c);
        out.push_back({keypoints,
                       Stages::tr("SURF %1 (all)").arg(QLatin1String(kChannelNames[c])),
                       Stages::tr("%1 keypoints over f1").arg(one.channels[c].keypoints.size()),
                       matToImage(drawChannelKeypoints(capture.f1, one)),
                       {},
                       {},
                       -1,
                       0,
                       0});
    }
    for (int c = 0; c < 3; ++c) {
        if (!e.keypoints1.computed[c])
            continue;
        const auto salient = salientKeypoints(e.cell, c);
        out.push_back({keypoints,
                       Stages::tr("salient SURF %1").arg(QLatin1String(kChannelNames[c])),
                       Stages::tr("%1 rows of m_s^%2 (in L_m%3)")
                           .arg(salient.channels[c].keypoints.size())
                           .arg(QLatin1String(kChannelNames[c]))
                           .arg(e.cell.hasDepth ? Stages::tr(", with depth") : QString()),
                       matToImage(drawChannelKeypoints(capture.f1, salient)),
                       {},
                       {},
                       -1,
                       0,
                       0});
    }
}

/// The pair's flows (pass (a), the salient keypoints'), the dense flow and its check, and
/// the AHC depth layers.
void appendDepthPictures(std::vector<StagePicture>& out, const SceneCapture& capture,
                         const SceneEncoding& e) {
    if (capture.isPair()) {
        const QString depth = Stages::tr("Depth");
        out.push_back({depth,
                       Stages::tr("flow f1→f2 (pass a)"),
                       Stages::tr("%1 verified flows of the strongest keypoints")
                           .arg(e.proximityCorrespondences.size()),
                       matToImage(flowArrows(capture.f1, e.proximityCorrespondences, {})),
                       {},
                       {},
                       -1,
                       0,
                       0});
        out.push_back(
            {depth,
             Stages::tr("flow f1→f2 (salient)"),
             Stages::tr("%1 verified flows of the salient keypoints (H magenta, S yellow, V green)")
                 .arg(e.correspondences.size()),
             matToImage(flowArrows(capture.f1, e.correspondences, e.correspondenceChannel)),
             {},
             {},
             -1,
             0,
             0});
        if (e.denseFlow && !e.denseFlow->forward.empty() && !e.denseFlow->backward.empty()) {
            // the dense flow the salient keypoints read, and its forward-backward check
            std::vector<cv::Mat> uv;
            cv::split(e.denseFlow->forward, uv);
            const cv::Mat u = -uv[0];  // x1 - x2: larger = nearer for a camera moving right
            out.push_back(mapPicture(depth, Stages::tr("dense flow u (DIS)"),
                                     Stages::tr("u = x1 − x2 of DIS f1→f2 at every pixel, px"), u,
                                     QStringLiteral("u")));
            cv::Mat error = forwardBackwardErrorMap(*e.denseFlow);
            const double tolerance = e.denseFlow->parameters.forwardBackwardTolerancePx;
            const double trusted =
                double(cv::countNonZero(error <= tolerance)) / double(error.total());
            cv::min(error, kShownErrorPx, error);  // +inf (leaves the frame) and large: the cap
            out.push_back(mapPicture(
                depth, Stages::tr("forward-backward error"),
                Stages::tr("|forward + backward| at every pixel, px (shown up to %1); %2 % within "
                           "%3 px (depth.dense_forward_backward_px), where a keypoint's depth is "
                           "trusted")
                    .arg(kShownErrorPx)
                    .arg(100.0 * trusted, 0, 'f', 1)
                    .arg(tolerance),
                error, QStringLiteral("error")));
        }
        if (e.depth && e.depth->hasDepth()) {
            StagePicture layers{
                depth,
                Stages::tr("depth layers (AHC)"),
                Stages::tr("%1 layers, blue far … red near").arg(e.depth->clusterCount),
                matToImage(depthLayers(capture.f1, e.correspondences, *e.depth)),
                {},
                {},
                cv::COLORMAP_JET,
                0,
                double(std::max(0, e.depth->clusterCount - 1))};
            out.push_back(layers);
        }
    }
}

}  // namespace

std::vector<StagePicture> stagePictures(const SceneCapture& capture, const SceneEncoding& e) {
    std::vector<StagePicture> out;
    appendFramePictures(out, capture);
    appendSaliencyPictures(out, capture, e);
    appendRoiPictures(out, capture, e);
    appendKeypointPictures(out, capture, e);
    appendDepthPictures(out, capture, e);
    return out;
}

QString stageTitleFor(const Finding& finding) {
    if (finding.stage != FindingStage::TestEncoding)
        return {};
    const bool oneChannel = finding.channel >= 0 && finding.channel < 3;
    const QLatin1String channel(oneChannel ? kChannelNames[finding.channel] : "V");
    if (finding.code == "encoding.channel_empty")
        return Stages::tr("SURF %1 (all)").arg(channel);
    if (finding.code == "encoding.keypoints" || finding.code == "encoding.too_few_keypoints")
        return Stages::tr("salient SURF %1").arg(channel);
    if (finding.code == "encoding.frames_reversed")
        return Stages::tr("flow f1→f2 (pass a)");
    if (finding.code == "encoding.no_depth")
        return QStringLiteral("D̂_prox");
    return QStringLiteral("S_dm");
}

SceneInspection inspectScene(const std::vector<std::string>& frames, const QString& scene,
                             const Parameters& parameters) {
    SceneInspection out;
    out.scene = scene;
    QElapsedTimer clock;
    clock.start();
    try {
        const SceneCapture capture =
            loadSceneCapture(std::vector<std::filesystem::path>(frames.begin(), frames.end()),
                             scene.toStdString(), ImageLimits::from(parameters.image));
        const SceneEncoding encoding = encodeScene(capture, parameters);
        out.pictures = stagePictures(capture, encoding);
        out.warnings = encoding.warnings;
    } catch (const std::exception& e) {
        out.error = QString::fromStdString(e.what());
    }
    out.milliseconds = double(clock.elapsed());
    return out;
}

}  // namespace srs::studio
