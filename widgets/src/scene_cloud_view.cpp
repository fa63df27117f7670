#include "srs/widgets/scene_cloud_view.hpp"

#include <QEvent>
#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <set>

#include "srs/features/feature_drawing.hpp"
#include "srs/parameters.hpp"
#include "vtk_gl_widget.hpp"

#ifdef SRS_WITH_VTK
#include <QMouseEvent>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#endif

namespace srs::widgets {

namespace {

/// Why there is no OpenGL: a source text (translated when shown) and its arguments.
struct GlProbe {
    bool available = false;
    const char* reason = nullptr;
    QStringList arguments;
};

GlProbe probeGl() {
#ifndef SRS_WITH_VTK
    return {false,
            QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView",
                              "this build has no VTK (SRS_WITH_VTK=OFF)"),
            {}};
#else
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
        return {false, QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView", "no QGuiApplication"), {}};
    const QString platform = QGuiApplication::platformName();
    // QOpenGLWidget under these platforms aborts or segfaults (PLATFORM.md).
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
        return {false,
                QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView",
                                  "the Qt platform \"%1\" has no OpenGL"),
                {platform}};
    if (qEnvironmentVariableIntValue("SRS_DISABLE_GL") != 0)
        return {
            false,
            QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView", "OpenGL disabled by SRS_DISABLE_GL"),
            {}};
    QOpenGLContext context;
    context.setFormat(vtkSurfaceFormat());
    if (!context.create())
        return {
            false,
            QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView", "no OpenGL context could be created"),
            {}};
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
        return {false,
                QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView",
                                  "the OpenGL context could not be made current"),
                {}};
    const auto version = context.format().version();
    context.doneCurrent();
    if (version < qMakePair(3, 2))
        return {false,
                QT_TRANSLATE_NOOP("srs::widgets::SceneCloudView",
                                  "OpenGL %1.%2 is below the 3.2 VTK needs"),
                {QString::number(version.first), QString::number(version.second)}};
    return {true, nullptr, {}};
#endif
}

GlProbe glProbe() {
    // Before a QGuiApplication exists the answer is not final: do not cache it.
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
        return probeGl();
    static const GlProbe probe = probeGl();
    return probe;
}

struct PointRef {
    Channel channel;
    int row;
};

constexpr std::array<Channel, 3> kChannels{Channel::H, Channel::S, Channel::V};

}  // namespace

void setDefaultVtkSurfaceFormat() {
    QSurfaceFormat::setDefaultFormat(vtkSurfaceFormat());
}

bool vtkOpenGlAvailable() {
    return glProbe().available;
}

QString vtkOpenGlUnavailableReason() {
    const GlProbe probe = glProbe();
    if (probe.reason == nullptr)
        return {};
    QString text = SceneCloudView::tr(probe.reason);
    for (const QString& argument : probe.arguments)
        text = text.arg(argument);
    return text;
}

std::vector<SceneCorrespondence> verifiedCorrespondences(const SceneComparison& comparison) {
    std::vector<SceneCorrespondence> out;
    for (const Channel c : kChannels) {
        const auto cu = static_cast<std::size_t>(c);
        const auto& matches = comparison.matches[cu].matches;
        const auto& inliers = comparison.epipolar[cu].inliers;
        for (std::size_t i = 0; i < matches.size() && i < inliers.size(); ++i)
            if (inliers[i] != 0)
                out.push_back({c, matches[i].index1, matches[i].index2});
    }
    return out;
}

QColor SceneCloudView::channelColour(Channel channel) {
    const cv::Scalar bgr = srs::channelColour(channel);  // the 2-D views' palette
    return {int(bgr[2]), int(bgr[1]), int(bgr[0])};
}

QColor SceneCloudView::layerColour(int layer, int layerCount) {
    if (layer == kUnknownDepthLayer)
        return {150, 150, 150};  // z unknown: grey, in no layer
    const double t = layerCount > 1 ? std::clamp(double(layer) / (layerCount - 1), 0.0, 1.0) : 0.5;
    return QColor::fromHsvF(float((1.0 - t) * 240.0 / 360.0), 0.85f, 0.95f);  // blue .. red
}

#ifdef SRS_WITH_VTK
namespace {

void setColour(vtkUnsignedCharArray* colours, const QColor& colour) {
    const unsigned char rgb[3] = {static_cast<unsigned char>(colour.red()),
                                  static_cast<unsigned char>(colour.green()),
                                  static_cast<unsigned char>(colour.blue())};
    colours->InsertNextTypedTuple(rgb);
}

}  // namespace
#endif

struct SceneCloudView::Impl {
    struct Shown {
        SceneCell cell;
        SceneDepthLayers layers;
        double xOffset = 0;
    };
    std::array<std::optional<Shown>, 2> scenes;
    std::vector<SceneCorrespondence> correspondences;
    std::array<bool, 3> visible{true, true, true};
    Colouring colouring = Colouring::ByChannel;
    double zMinimum = 0, zScale = 0;
    QLabel* placeholder = nullptr;

    [[nodiscard]] const SceneKeypoint* keypoint(int scene, Channel c, int row) const {
        if (scene < 0 || scene > 1 || !scenes[std::size_t(scene)] || row < 0)
            return nullptr;
        const auto& rows = scenes[std::size_t(scene)]->cell.channel(c).keypoints;
        return std::size_t(row) < rows.size() ? &rows[std::size_t(row)] : nullptr;
    }

    [[nodiscard]] std::array<double, 3> world(int scene, const SceneKeypoint& k) const {
        const auto& shown = *scenes[std::size_t(scene)];
        // a keypoint of unknown depth (d_prox NaN) sits on the far plane
        const double z = shown.cell.hasDepth && std::isfinite(k.dProx)
                             ? (double(k.dProx) - zMinimum) * zScale
                             : 0.0;
        return {double(k.x) + shown.xOffset, -double(k.y), z};
    }

    [[nodiscard]] QColor colour(int scene, Channel c, int row) const {
        if (colouring == Colouring::ByChannel)
            return channelColour(c);
        const auto& layers = scenes[std::size_t(scene)]->layers;
        return layerColour(layers.layer[std::size_t(c)][std::size_t(row)], layers.count);
    }

    static cv::Size extent(const SceneCell& cell) {
        if (cell.frameSize.width > 0 && cell.frameSize.height > 0)
            return cell.frameSize;
        float w = 1, h = 1;
        for (const auto& m : cell.channels)
            for (const auto& k : m.keypoints) {
                w = std::max(w, k.x + 1);
                h = std::max(h, k.y + 1);
            }
        return {int(std::ceil(w)), int(std::ceil(h))};
    }

    /// Candidate offset and the common z scale: the d_prox range of both
    /// scenes (every channel, so toggles do not move points) spans 40% of the
    /// larger frame side.
    void layout() {
        if (!scenes[0])
            return;
        const cv::Size test = extent(scenes[0]->cell);
        scenes[0]->xOffset = 0;
        if (scenes[1])
            scenes[1]->xOffset = test.width * 1.12;
        double lo = 0, hi = 0;
        bool any = false;
        int side = std::max(test.width, test.height);
        for (const auto& s : scenes) {
            if (!s)
                continue;
            const cv::Size e = extent(s->cell);
            side = std::max({side, e.width, e.height});
            if (!s->cell.hasDepth)
                continue;
            for (const auto& m : s->cell.channels)
                for (const auto& k : m.keypoints) {
                    if (!std::isfinite(k.dProx))
                        continue;
                    lo = any ? std::min(lo, double(k.dProx)) : double(k.dProx);
                    hi = any ? std::max(hi, double(k.dProx)) : double(k.dProx);
                    any = true;
                }
        }
        zMinimum = lo;
        zScale = any && hi > lo ? 0.4 * side / (hi - lo) : 0.0;
    }

#ifdef SRS_WITH_VTK
    struct SceneActors {
        vtkNew<vtkPolyData> points;
        vtkNew<vtkPolyDataMapper> mapper;
        vtkNew<vtkActor> actor;
        vtkNew<vtkPolyData> frame;
        vtkNew<vtkPolyDataMapper> frameMapper;
        vtkNew<vtkActor> frameActor;
        std::vector<PointRef> refs;  ///< per VTK point id
    };
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    std::array<SceneActors, 2> actors;
    vtkNew<vtkPolyData> lines;
    vtkNew<vtkPolyDataMapper> linesMapper;
    vtkNew<vtkActor> linesActor;
    vtkNew<vtkPointPicker> picker;
    VtkGlWidget* gl = nullptr;

    Impl() {
        renderer->SetBackground(0.08, 0.09, 0.11);
        window->AddRenderer(renderer);
        for (auto& a : actors) {
            a.mapper->SetInputData(a.points);
            a.mapper->SetScalarModeToUsePointData();
            a.mapper->SetColorModeToDirectScalars();
            a.actor->SetMapper(a.mapper);
            a.actor->GetProperty()->SetPointSize(7.0f);
            a.actor->GetProperty()->LightingOff();
            a.actor->VisibilityOff();
            a.frameMapper->SetInputData(a.frame);
            a.frameMapper->ScalarVisibilityOff();
            a.frameActor->SetMapper(a.frameMapper);
            a.frameActor->GetProperty()->SetColor(0.45, 0.47, 0.52);
            a.frameActor->GetProperty()->LightingOff();
            a.frameActor->PickableOff();
            a.frameActor->VisibilityOff();
            renderer->AddActor(a.frameActor);
            renderer->AddActor(a.actor);
            picker->AddPickList(a.actor);
        }
        linesMapper->SetInputData(lines);
        linesMapper->SetScalarModeToUseCellData();
        linesMapper->SetColorModeToDirectScalars();
        linesActor->SetMapper(linesMapper);
        linesActor->GetProperty()->SetLineWidth(1.5f);
        linesActor->GetProperty()->LightingOff();
        linesActor->PickableOff();
        renderer->AddActor(linesActor);
        picker->PickFromListOn();
        picker->SetTolerance(0.012);
    }

    void rebuild() {
        layout();
        for (int s = 0; s < 2; ++s) {
            auto& a = actors[std::size_t(s)];
            vtkNew<vtkPoints> points;
            vtkNew<vtkCellArray> vertices;
            vtkNew<vtkUnsignedCharArray> colours;
            colours->SetNumberOfComponents(3);
            colours->SetName("colour");
            a.refs.clear();
            const auto& shown = scenes[std::size_t(s)];
            if (shown) {
                for (const Channel c : kChannels) {
                    if (!visible[std::size_t(c)])
                        continue;
                    const auto& rows = shown->cell.channel(c).keypoints;
                    for (std::size_t r = 0; r < rows.size(); ++r) {
                        const auto p = world(s, rows[r]);
                        const vtkIdType id = points->InsertNextPoint(p.data());
                        vertices->InsertNextCell(1, &id);
                        setColour(colours, colour(s, c, int(r)));
                        a.refs.push_back({c, int(r)});
                    }
                }
            }
            a.points->Initialize();
            a.points->SetPoints(points);
            a.points->SetVerts(vertices);
            a.points->GetPointData()->SetScalars(colours);
            a.actor->SetVisibility(shown.has_value());

            vtkNew<vtkPoints> corners;
            vtkNew<vtkCellArray> outline;
            if (shown) {
                const cv::Size e = extent(shown->cell);
                const double x0 = shown->xOffset, x1 = x0 + e.width, y1 = -double(e.height);
                corners->InsertNextPoint(x0, 0, 0);
                corners->InsertNextPoint(x1, 0, 0);
                corners->InsertNextPoint(x1, y1, 0);
                corners->InsertNextPoint(x0, y1, 0);
                const vtkIdType loop[5] = {0, 1, 2, 3, 0};
                outline->InsertNextCell(5, loop);
            }
            a.frame->Initialize();
            a.frame->SetPoints(corners);
            a.frame->SetLines(outline);
            a.frameActor->SetVisibility(shown.has_value());
        }

        vtkNew<vtkPoints> ends;
        vtkNew<vtkCellArray> segments;
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetNumberOfComponents(3);
        colours->SetName("colour");
        if (scenes[0] && scenes[1]) {
            for (const auto& m : correspondences) {
                if (!visible[std::size_t(m.channel)])
                    continue;
                const SceneKeypoint* a = keypoint(0, m.channel, m.testRow);
                const SceneKeypoint* b = keypoint(1, m.channel, m.referenceRow);
                if (!a || !b)
                    continue;
                const auto pa = world(0, *a), pb = world(1, *b);
                const vtkIdType ids[2] = {ends->InsertNextPoint(pa.data()),
                                          ends->InsertNextPoint(pb.data())};
                segments->InsertNextCell(2, ids);
                const QColor c = channelColour(m.channel);
                setColour(colours,
                          QColor((c.red() + 255) / 2, (c.green() + 255) / 2, (c.blue() + 255) / 2));
            }
        }
        lines->Initialize();
        lines->SetPoints(ends);
        lines->SetLines(segments);
        lines->GetCellData()->SetScalars(colours);
        linesActor->SetVisibility(lines->GetNumberOfLines() > 0);
        render();
    }

    void render() {
        if (gl)
            gl->update();
    }

    bool cameraPending = false;

    /// With GL the reset waits for the next frame (or position query), when
    /// the window has its final size: the fit depends on the aspect ratio.
    void resetCamera() {
        cameraPending = true;
        if (gl)
            render();
        else
            applyCamera();
    }

    void applyCamera() {
        if (!cameraPending)
            return;
        cameraPending = false;
        vtkCamera* camera = renderer->GetActiveCamera();
        camera->SetFocalPoint(0, 0, 0);
        camera->SetPosition(0, 0, 1);
        camera->SetViewUp(0, 1, 0);
        renderer->ResetCamera();
        camera->Azimuth(-18);
        camera->Elevation(16);
        camera->OrthogonalizeViewUp();
        renderer->ResetCamera();
        // ResetCamera fits the bounding sphere into the narrower side; zoom in
        // as far as the visible bounds still fit both sides (at most 1.25).
        double b[6];
        renderer->ComputeVisiblePropBounds(b);
        const int* size = window->GetSize();
        if (b[0] <= b[1] && size[0] > 0 && size[1] > 0) {
            const double w = b[1] - b[0], h = b[3] - b[2], d = b[5] - b[4];
            const double r = 0.5 * std::sqrt(w * w + h * h + d * d);
            const double a = double(size[0]) / size[1];
            double zoom = 1.25;
            if (w > 0)
                zoom = std::min(zoom, r * std::max(a, 1.0) / (0.5 * w * 1.08));
            if (h > 0)
                zoom = std::min(zoom, r * std::max(1.0 / a, 1.0) / (0.5 * h * 1.08));
            if (zoom > 1.0)
                camera->Zoom(zoom);
        }
        renderer->ResetCameraClippingRange();
    }

    [[nodiscard]] int count(int scene) const {
        return static_cast<int>(actors[std::size_t(scene)].points->GetNumberOfVerts());
    }
#else
    void rebuild() {
        layout();
    }
    void resetCamera() {}
    [[nodiscard]] int count(int) const {
        return 0;
    }
#endif
};

SceneCloudView::SceneCloudView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
    setObjectName(QStringLiteral("sceneCloudView"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
#ifdef SRS_WITH_VTK
    if (vtkOpenGlAvailable()) {
        impl_->gl = new VtkGlWidget(impl_->window, this);
        impl_->gl->onClick = [this](QPointF p) { pickAt(p); };
        impl_->gl->beforeRender = [this] { impl_->applyCamera(); };
        layout->addWidget(impl_->gl);
    }
#endif
    if (!glAvailable()) {
        impl_->placeholder = new QLabel(this);
        impl_->placeholder->setObjectName(QStringLiteral("sceneCloudPlaceholder"));
        impl_->placeholder->setAlignment(Qt::AlignCenter);
        impl_->placeholder->setWordWrap(true);
        impl_->placeholder->setMinimumSize(240, 160);
        layout->addWidget(impl_->placeholder);
    }
    setMinimumSize(240, 180);
    retranslate();
    impl_->rebuild();
    impl_->resetCamera();
}

void SceneCloudView::retranslate() {
    if (impl_->placeholder)
        impl_->placeholder->setText(
            tr("3-D view unavailable: OpenGL is unavailable (%1). Run the studio on an X11 "
               "display (or under xvfb-run with QT_QPA_PLATFORM=xcb) to see the Scene matrices "
               "in 3-D.")
                .arg(vtkOpenGlUnavailableReason()));
}

void SceneCloudView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

SceneCloudView::~SceneCloudView() {
#ifdef SRS_WITH_VTK
    // The GL widget (a Qt child) must release VTK's GL resources while the
    // render window exists, i.e. before impl_ goes.
    delete impl_->gl;
    impl_->gl = nullptr;
#endif
}

void SceneCloudView::setScene(const SceneCell& cell) {
    impl_->scenes[0] = Impl::Shown{cell, depthLayersOf(cell), 0};
    impl_->scenes[1].reset();
    impl_->correspondences.clear();
    impl_->rebuild();
    impl_->resetCamera();
}

void SceneCloudView::setCandidate(const SceneCell& candidate,
                                  const std::vector<SceneCorrespondence>& correspondences) {
    const bool had = impl_->scenes[1].has_value();
    impl_->scenes[1] = Impl::Shown{candidate, depthLayersOf(candidate), 0};
    impl_->correspondences = correspondences;
    impl_->rebuild();
    if (!had)
        impl_->resetCamera();
}

void SceneCloudView::clearCandidate() {
    impl_->scenes[1].reset();
    impl_->correspondences.clear();
    impl_->rebuild();
    impl_->resetCamera();
}

void SceneCloudView::clear() {
    impl_->scenes = {};
    impl_->correspondences.clear();
    impl_->rebuild();
}

void SceneCloudView::setChannelVisible(Channel channel, bool visible) {
    auto& v = impl_->visible[static_cast<std::size_t>(channel)];
    if (v == visible)
        return;
    v = visible;
    impl_->rebuild();
}

bool SceneCloudView::channelVisible(Channel channel) const {
    return impl_->visible[static_cast<std::size_t>(channel)];
}

void SceneCloudView::setColouring(Colouring colouring) {
    if (impl_->colouring == colouring)
        return;
    impl_->colouring = colouring;
    impl_->rebuild();
}

SceneCloudView::Colouring SceneCloudView::colouring() const {
    return impl_->colouring;
}

int SceneCloudView::pointsDrawn(int scene) const {
    if (scene == kTestScene || scene == kCandidateScene)
        return impl_->count(scene);
    return impl_->count(kTestScene) + impl_->count(kCandidateScene);
}

int SceneCloudView::linesDrawn() const {
#ifdef SRS_WITH_VTK
    return static_cast<int>(impl_->lines->GetNumberOfLines());
#else
    return 0;
#endif
}

int SceneCloudView::depthLayerCount(int scene) const {
    if (scene < 0 || scene > 1 || !impl_->scenes[std::size_t(scene)])
        return 0;
    return impl_->scenes[std::size_t(scene)]->layers.count;
}

bool SceneCloudView::hasScene() const {
    return impl_->scenes[0].has_value();
}

bool SceneCloudView::hasCandidate() const {
    return impl_->scenes[1].has_value();
}

bool SceneCloudView::glAvailable() const {
#ifdef SRS_WITH_VTK
    return impl_->gl != nullptr;
#else
    return false;
#endif
}

QString SceneCloudView::placeholderText() const {
    return impl_->placeholder ? impl_->placeholder->text() : QString();
}

QWidget* SceneCloudView::renderWidget() const {
#ifdef SRS_WITH_VTK
    if (impl_->gl)
        return impl_->gl;
#endif
    return impl_->placeholder;
}

QImage SceneCloudView::renderedImage() {
#ifdef SRS_WITH_VTK
    if (impl_->gl)
        return impl_->gl->grabFramebuffer();
#endif
    return impl_->placeholder->grab().toImage();
}

QColor SceneCloudView::pointColour(int scene, Channel channel, int row) const {
    if (!impl_->keypoint(scene, channel, row))
        return {};
    return impl_->colour(scene, channel, row);
}

std::optional<std::array<double, 3>> SceneCloudView::worldPosition(int scene, Channel channel,
                                                                   int row) const {
    const SceneKeypoint* k = impl_->keypoint(scene, channel, row);
    if (!k)
        return std::nullopt;
    return impl_->world(scene, *k);
}

std::optional<QPointF> SceneCloudView::widgetPosition(int scene, Channel channel, int row) const {
#ifdef SRS_WITH_VTK
    const auto p = worldPosition(scene, channel, row);
    if (!p || !impl_->gl)
        return std::nullopt;
    impl_->applyCamera();
    vtkRenderer* renderer = impl_->renderer;
    renderer->SetWorldPoint((*p)[0], (*p)[1], (*p)[2], 1.0);
    renderer->WorldToDisplay();
    double display[3];
    renderer->GetDisplayPoint(display);
    const double ratio = impl_->gl->devicePixelRatioF();
    const int height = impl_->window->GetSize()[1];
    // display y runs up from the bottom row; the widget's y runs down (FlipY)
    return QPointF(display[0] / ratio, (height - 1 - display[1]) / ratio);
#else
    Q_UNUSED(scene);
    Q_UNUSED(channel);
    Q_UNUSED(row);
    return std::nullopt;
#endif
}

bool SceneCloudView::pickAt(QPointF widgetPoint) {
#ifdef SRS_WITH_VTK
    if (!impl_->gl)
        return false;
    impl_->applyCamera();
    const double ratio = impl_->gl->devicePixelRatioF();
    const int height = impl_->window->GetSize()[1];
    const double x = widgetPoint.x() * ratio;
    const double y = height - 1 - widgetPoint.y() * ratio;
    if (impl_->picker->Pick(x, y, 0.0, impl_->renderer) == 0)
        return false;
    const vtkIdType id = impl_->picker->GetPointId();
    vtkActor* actor = impl_->picker->GetActor();
    for (int s = 0; s < 2; ++s) {
        const auto& a = impl_->actors[std::size_t(s)];
        if (actor != a.actor.Get() || id < 0 || std::size_t(id) >= a.refs.size())
            continue;
        const PointRef ref = a.refs[std::size_t(id)];
        emit keypointPicked(s, static_cast<int>(ref.channel), ref.row);
        return true;
    }
    return false;
#else
    Q_UNUSED(widgetPoint);
    return false;
#endif
}

void SceneCloudView::resetCamera() {
    impl_->resetCamera();
}

}  // namespace srs::widgets
