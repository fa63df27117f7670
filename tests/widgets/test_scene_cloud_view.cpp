// The 3-D Scene matrix view. Run twice by ctest: offscreen (no GL: the
// placeholder says so, the VTK data is still right, nothing crashes) and under
// xvfb-run with QT_QPA_PLATFORM=xcb and SRS_REQUIRE_GL=1 (renders, grabs,
// picks). The GL cases skip without GL unless SRS_REQUIRE_GL is set.
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>
#include <set>

#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/scene_cloud_view.hpp"

using srs::Channel;
using srs::SceneCell;
using srs::widgets::SceneCloudView;
using srs::widgets::SceneCorrespondence;

namespace {

srs::SceneKeypoint keypoint(float x, float y, float dProx) {
    srs::SceneKeypoint k;
    k.x = x;
    k.y = y;
    k.dProx = dProx;
    k.scale = 3.f;
    k.strength = 100.f;
    k.laplacian = 1;
    return k;
}

// 7 H, 5 S and 3 V rows, well apart on a 640 x 480 frame; d_prox as the
// encoder writes it (each row holds its layer's mode): three layers.
SceneCell testCell() {
    SceneCell cell;
    cell.frameSize = {640, 480};
    cell.hasDepth = true;
    const float layers[3] = {0.2f, 0.5f, 0.9f};
    for (int i = 0; i < 7; ++i)
        cell.channel(Channel::H)
            .keypoints.push_back(keypoint(40.f + 90.f * float(i), 80.f, layers[i % 3]));
    for (int i = 0; i < 5; ++i)
        cell.channel(Channel::S)
            .keypoints.push_back(keypoint(60.f + 120.f * float(i), 240.f, layers[(i + 1) % 3]));
    for (int i = 0; i < 3; ++i)
        cell.channel(Channel::V)
            .keypoints.push_back(keypoint(100.f + 200.f * float(i), 400.f, layers[(i + 2) % 3]));
    return cell;
}

// 3 H, 2 S, 1 V rows.
SceneCell candidateCell() {
    SceneCell cell;
    cell.frameSize = {640, 480};
    cell.hasDepth = true;
    for (int i = 0; i < 3; ++i)
        cell.channel(Channel::H)
            .keypoints.push_back(keypoint(100.f + 200.f * float(i), 100.f, 0.3f));
    for (int i = 0; i < 2; ++i)
        cell.channel(Channel::S)
            .keypoints.push_back(keypoint(150.f + 300.f * float(i), 260.f, 0.6f));
    cell.channel(Channel::V).keypoints.push_back(keypoint(320.f, 420.f, 0.8f));
    return cell;
}

// 2 H, 1 S, 1 V correspondences, plus one whose candidate row does not exist.
std::vector<SceneCorrespondence> correspondences() {
    return {{Channel::H, 0, 0},
            {Channel::H, 5, 2},
            {Channel::S, 3, 1},
            {Channel::V, 2, 0},
            {Channel::V, 1, 9}};
}

bool glRequired() {
    return qEnvironmentVariableIntValue("SRS_REQUIRE_GL") != 0;
}

bool near(const QColor& a, const QColor& b, int tolerance) {
    return std::abs(a.red() - b.red()) <= tolerance &&
           std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

// True when a pixel within `radius` of `centre` has `colour` (within 40 per channel).
bool colourNear(const QImage& image, QPointF centre, const QColor& colour, int radius = 3) {
    const int cx = int(std::lround(centre.x())), cy = int(std::lround(centre.y()));
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x)
            if (image.rect().contains(x, y) && near(image.pixelColor(x, y), colour, 40))
                return true;
    return false;
}

}  // namespace

#define REQUIRE_GL(view)                                                               \
    do {                                                                               \
        if (!(view).glAvailable()) {                                                   \
            if (glRequired())                                                          \
                QFAIL(qPrintable(QStringLiteral("GL required but unavailable: ") +     \
                                 srs::widgets::vtkOpenGlUnavailableReason()));         \
            QSKIP("no OpenGL on this platform (the xvfb-run entry covers this case)"); \
        }                                                                              \
    } while (false)

class SceneCloudViewTest : public QObject {
    Q_OBJECT
  private slots:
    void placeholderWithoutGl() {
        SceneCloudView view;
        view.resize(500, 360);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        if (view.glAvailable()) {
            QVERIFY(view.placeholderText().isEmpty());
            QVERIFY(!view.findChild<QLabel*>(QStringLiteral("sceneCloudPlaceholder")));
            QSKIP("GL is available here: the offscreen entry covers the placeholder");
        }
        QVERIFY(!glRequired());
        const auto* label = view.findChild<QLabel*>(QStringLiteral("sceneCloudPlaceholder"));
        QVERIFY(label);
        QVERIFY(label->isVisible());
        QVERIFY2(label->text().contains(QStringLiteral("OpenGL is unavailable")),
                 qPrintable(label->text()));
        if (QGuiApplication::platformName() == QLatin1String("offscreen"))
            QVERIFY(label->text().contains(QStringLiteral("offscreen")));
        QCOMPARE(view.renderWidget(), static_cast<const QWidget*>(label));
        // everything works on the data, nothing renders, nothing crashes
        view.setScene(testCell());
        view.setCandidate(candidateCell(), correspondences());
        view.setChannelVisible(Channel::S, false);
        view.setColouring(SceneCloudView::Colouring::ByDepthLayer);
        view.resetCamera();
        QVERIFY(!view.widgetPosition(0, Channel::H, 0).has_value());
        QVERIFY(!view.pickAt(QPointF(100, 100)));
        const QImage image = view.renderedImage();
        QVERIFY(!image.isNull());
        QVERIFY(srs::widgets::hasContent(image));  // the text is drawn
    }

    void countsFollowRowsToggleAndCandidate() {
        SceneCloudView view;
        QCOMPARE(view.pointsDrawn(), 0);
        view.setScene(testCell());
        QCOMPARE(view.pointsDrawn(), 15);
        QCOMPARE(view.pointsDrawn(SceneCloudView::kTestScene), 15);
        QCOMPARE(view.linesDrawn(), 0);
        view.setChannelVisible(Channel::S, false);
        QCOMPARE(view.pointsDrawn(), 10);
        QVERIFY(!view.channelVisible(Channel::S));
        view.setChannelVisible(Channel::S, true);
        QCOMPARE(view.pointsDrawn(), 15);

        view.setCandidate(candidateCell(), correspondences());
        QVERIFY(view.hasCandidate());
        QCOMPARE(view.pointsDrawn(SceneCloudView::kCandidateScene), 6);
        QCOMPARE(view.pointsDrawn(), 21);
        QCOMPARE(view.linesDrawn(), 4);  // the fifth names a missing candidate row
        view.setChannelVisible(Channel::H, false);
        QCOMPARE(view.pointsDrawn(), 21 - 7 - 3);
        QCOMPARE(view.linesDrawn(), 2);
        view.setChannelVisible(Channel::H, true);
        view.setChannelVisible(Channel::V, false);
        QCOMPARE(view.linesDrawn(), 3);
        view.setChannelVisible(Channel::V, true);

        // the candidate sits beside the scene, to the right of its frame
        const auto a = view.worldPosition(0, Channel::V, 0);
        const auto b = view.worldPosition(1, Channel::V, 0);
        QVERIFY(a && b);
        QVERIFY((*b)[0] > 640.0);
        QCOMPARE((*a)[1], -400.0);  // image y runs down, world y up
        // z grows with d_prox; the common range spans 40% of the frame width
        const auto lo = view.worldPosition(0, Channel::H, 0);  // 0.2
        const auto hi = view.worldPosition(0, Channel::H, 2);  // 0.9
        QVERIFY(lo && hi);
        QVERIFY(qAbs((*lo)[2]) < 1e-9);
        QVERIFY(qAbs((*hi)[2] - 0.4 * 640.0) < 1e-6);

        view.clearCandidate();
        QCOMPARE(view.pointsDrawn(), 15);
        QCOMPARE(view.linesDrawn(), 0);
        view.clear();
        QCOMPARE(view.pointsDrawn(), 0);
        QVERIFY(!view.hasScene());
    }

    void depthLayersReproduceTheEncoder() {
        const SceneCell cell = testCell();
        const auto layers = srs::widgets::depthLayersOf(cell);
        // 15 rows, cluster_fraction 0.2 -> N_clust 3; the rows hold 3 modes
        QCOMPARE(layers.count, 3);
        for (const Channel c : {Channel::H, Channel::S, Channel::V}) {
            const auto& rows = cell.channel(c).keypoints;
            QCOMPARE(layers.layer[std::size_t(c)].size(), rows.size());
            for (std::size_t r = 0; r < rows.size(); ++r) {
                const int expected = rows[r].dProx < 0.3f ? 0 : rows[r].dProx < 0.7f ? 1 : 2;
                QCOMPARE(layers.layer[std::size_t(c)][r], expected);  // 0 = farthest
            }
        }
        // raw (not yet clustered) d_prox: N_clust = round(0.2 * 10) = 2 layers by value
        SceneCell raw;
        raw.frameSize = {100, 100};
        for (int i = 0; i < 10; ++i)
            raw.channel(Channel::V)
                .keypoints.push_back(keypoint(
                    float(i), 0.f, i < 5 ? 0.1f + 0.01f * float(i) : 0.8f + 0.01f * float(i)));
        const auto two = srs::widgets::depthLayersOf(raw);
        QCOMPARE(two.count, 2);
        for (int i = 0; i < 10; ++i)
            QCOMPARE(two.layer[2][std::size_t(i)], i < 5 ? 0 : 1);
        // the cell's own parameters decide N_clust
        raw.parametersJson = R"({"depth": {"cluster_fraction": 0.5}})";
        QCOMPARE(srs::widgets::depthLayersOf(raw).count, 5);
        raw.hasDepth = false;
        QCOMPARE(srs::widgets::depthLayersOf(raw).count, 1);
        QCOMPARE(srs::widgets::depthLayersOf(SceneCell{}).count, 0);

        SceneCloudView view;
        view.setScene(cell);
        QCOMPARE(view.depthLayerCount(0), 3);
        QCOMPARE(view.pointColour(0, Channel::S, 0), SceneCloudView::channelColour(Channel::S));
        view.setColouring(SceneCloudView::Colouring::ByDepthLayer);
        QCOMPARE(view.pointColour(0, Channel::H, 0), SceneCloudView::layerColour(0, 3));
        QCOMPARE(view.pointColour(0, Channel::H, 2), SceneCloudView::layerColour(2, 3));
        QVERIFY(SceneCloudView::layerColour(0, 3) != SceneCloudView::layerColour(2, 3));
        QVERIFY(!view.pointColour(0, Channel::H, 7).isValid());
    }

    void verifiedCorrespondencesAreTheInliers() {
        srs::SceneComparison comparison;
        comparison.matches[0].matches = {{0, 4, 0.1, 0.5}, {1, 2, 0.1, 0.5}, {3, 3, 0.1, 0.5}};
        comparison.epipolar[0].inliers = {1, 0, 1};
        comparison.matches[2].matches = {{6, 1, 0.1, 0.5}};
        comparison.epipolar[2].inliers = {1};
        const auto out = srs::widgets::verifiedCorrespondences(comparison);
        QCOMPARE(out.size(), std::size_t(3));
        QCOMPARE(out[1].testRow, 3);
        QCOMPARE(out[1].referenceRow, 3);
        QVERIFY(out[2].channel == Channel::V);
        QCOMPARE(out[2].testRow, 6);
        QCOMPARE(out[2].referenceRow, 1);
    }

    void rendersThePointsInTheirColours() {
        SceneCloudView view;
        view.resize(720, 540);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        REQUIRE_GL(view);
        view.setScene(testCell());
        QCOMPARE(view.pointsDrawn(), 15);
        QImage image = view.renderedImage();
        QVERIFY(!image.isNull());
        QVERIFY(srs::widgets::hasContent(image));
        QCOMPARE(image.size(), view.renderWidget()->size() * view.devicePixelRatioF());
        std::set<QRgb> colours;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2)
                colours.insert(image.pixel(x, y) | 0xff000000u);
        QVERIFY2(colours.size() >= 4, qPrintable(QString::number(colours.size())));
        QCOMPARE(qAlpha(image.pixel(0, 0)), 255);  // alpha forced to 1 after the blit
        for (const Channel c : {Channel::H, Channel::S, Channel::V}) {
            const auto p = view.widgetPosition(0, c, 1);
            QVERIFY(p);
            QVERIFY2(colourNear(image, *p, SceneCloudView::channelColour(c)),
                     qPrintable(QStringLiteral("channel %1 at %2,%3 is %4")
                                    .arg(int(c))
                                    .arg(p->x())
                                    .arg(p->y())
                                    .arg(image.pixelColor(p->toPoint()).name())));
        }
        if (const QString out = qEnvironmentVariable("SRS_TEST_OUTPUT"); !out.isEmpty())
            image.save(out + QStringLiteral("/scene_cloud_view.png"));

        // S off: its points vanish from the picture
        const auto s = *view.widgetPosition(0, Channel::S, 1);
        view.setChannelVisible(Channel::S, false);
        image = view.renderedImage();
        QVERIFY(!colourNear(image, s, SceneCloudView::channelColour(Channel::S)));
        QVERIFY(colourNear(image, *view.widgetPosition(0, Channel::H, 1),
                           SceneCloudView::channelColour(Channel::H)));

        // colour by depth layer: the far and near H points take the ramp's ends
        view.setColouring(SceneCloudView::Colouring::ByDepthLayer);
        image = view.renderedImage();
        QVERIFY(colourNear(image, *view.widgetPosition(0, Channel::H, 0),
                           SceneCloudView::layerColour(0, 3)));
        QVERIFY(colourNear(image, *view.widgetPosition(0, Channel::H, 2),
                           SceneCloudView::layerColour(2, 3)));

        // the candidate and its lines are drawn too
        view.setColouring(SceneCloudView::Colouring::ByChannel);
        view.setChannelVisible(Channel::S, true);
        view.setCandidate(candidateCell(), correspondences());
        QCOMPARE(view.linesDrawn(), 4);
        image = view.renderedImage();
        QVERIFY(colourNear(image, *view.widgetPosition(1, Channel::V, 0),
                           SceneCloudView::channelColour(Channel::V)));
        if (const QString out = qEnvironmentVariable("SRS_TEST_OUTPUT"); !out.isEmpty())
            image.save(out + QStringLiteral("/scene_cloud_view_candidate.png"));
        // QWidget::grab composes the GL widget as well
        QVERIFY(srs::widgets::hasContent(view.grab().toImage()));
    }

    void clickPicksTheKeypoint() {
        SceneCloudView view;
        view.resize(720, 540);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        REQUIRE_GL(view);
        view.setScene(testCell());
        view.setCandidate(candidateCell(), correspondences());
        (void)view.renderedImage();
        QSignalSpy picked(&view, &SceneCloudView::keypointPicked);
        QWidget* target = view.renderWidget();

        const auto p = view.widgetPosition(0, Channel::S, 2);
        QVERIFY(p);
        QTest::mouseClick(target, Qt::LeftButton, {}, p->toPoint());
        QCOMPARE(picked.count(), 1);
        QCOMPARE(picked.at(0).at(0).toInt(), SceneCloudView::kTestScene);
        QCOMPARE(picked.at(0).at(1).toInt(), int(Channel::S));
        QCOMPARE(picked.at(0).at(2).toInt(), 2);

        const auto q = view.widgetPosition(1, Channel::H, 1);
        QVERIFY(q);
        QTest::mouseClick(target, Qt::LeftButton, {}, q->toPoint());
        QCOMPARE(picked.count(), 2);
        QCOMPARE(picked.at(1).at(0).toInt(), SceneCloudView::kCandidateScene);
        QCOMPARE(picked.at(1).at(1).toInt(), int(Channel::H));
        QCOMPARE(picked.at(1).at(2).toInt(), 1);

        // empty space picks nothing
        QTest::mouseClick(target, Qt::LeftButton, {}, QPoint(3, 3));
        QCOMPARE(picked.count(), 2);

        // a drag rotates the camera and does not pick
        const auto before = *view.widgetPosition(0, Channel::V, 0);
        QTest::mousePress(target, Qt::LeftButton, {}, p->toPoint());
        for (int i = 1; i <= 10; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(*p + QPointF(8.0 * i, 3.0 * i)),
                             target->mapToGlobal(QPointF(*p + QPointF(8.0 * i, 3.0 * i))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QCoreApplication::sendEvent(target, &move);
        }
        QTest::mouseRelease(target, Qt::LeftButton, {}, (*p + QPointF(80, 30)).toPoint());
        QCOMPARE(picked.count(), 2);
        const auto after = *view.widgetPosition(0, Channel::V, 0);
        QVERIFY2((after - before).manhattanLength() > 5.0, "the drag did not rotate the camera");

        // hidden points cannot be picked
        const auto h = view.widgetPosition(0, Channel::H, 4);
        view.setChannelVisible(Channel::H, false);
        (void)view.renderedImage();
        QVERIFY(!view.pickAt(*h) || picked.last().at(1).toInt() != int(Channel::H));
    }
};

int main(int argc, char** argv) {
    srs::widgets::setDefaultVtkSurfaceFormat();  // before QApplication (PLATFORM.md)
    QApplication app(argc, argv);
    SceneCloudViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_scene_cloud_view.moc"
