// The studio's 3-D view over a hand-made database: choosing a scene shows its
// rows, a candidate is compared in the background and exactly the verified
// correspondences become lines, picking marks the keypoint in the frame,
// unknown names fail cleanly. Offscreen: the cloud is the placeholder, but the
// view's data and signals are the same.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <opencv2/core.hpp>
#include <random>

#include "scene3d_view.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/image/image_io.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/scene_cloud_view.hpp"
#include "studio_database.hpp"

using srs::Channel;
using srs::SceneCell;
using srs::studio::Scene3dView;
using srs::studio::StudioDatabase;

namespace {

// Rows at random positions with random unit descriptors; `shift` moves every
// keypoint right (a pure sideways translation: epipolar-consistent).
SceneCell makeCell(std::uint32_t seed, float shift, std::array<int, 3> rows) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> x(20.f, 560.f), y(20.f, 460.f), d(0.1f, 0.9f);
    std::normal_distribution<float> n(0.f, 1.f);
    SceneCell cell;
    cell.frameSize = {640, 480};
    for (int c = 0; c < 3; ++c) {
        auto& m = cell.channels[std::size_t(c)];
        m.descriptors = cv::Mat(rows[std::size_t(c)], 64, CV_32F);
        for (int r = 0; r < rows[std::size_t(c)]; ++r) {
            srs::SceneKeypoint k;
            k.x = x(random) + shift;
            k.y = y(random);
            k.dProx = d(random);
            k.scale = 2.f;
            k.laplacian = 1;
            m.keypoints.push_back(k);
            for (int j = 0; j < 64; ++j)
                m.descriptors.at<float>(r, j) = n(random);
            cv::normalize(m.descriptors.row(r), m.descriptors.row(r));
        }
    }
    return cell;
}

std::shared_ptr<const StudioDatabase> makeDatabase(const QString& folder) {
    const QString file = folder + QStringLiteral("/hand-made.srsdb");
    auto db = srs::ReferenceDatabase::create(file.toStdString());
    const SceneCell a = makeCell(1, 0.f, {20, 12, 10});
    SceneCell b = a;  // the same rows, shifted: every match is verifiable
    for (auto& m : b.channels)
        for (auto& k : m.keypoints)
            k.x += 30.f;
    const SceneCell c = makeCell(7, 0.f, {5, 4, 3});
    const SceneCell cells[3] = {a, b, c};
    const char* names[3] = {"alpha", "beta", "gamma"};
    for (int i = 0; i < 3; ++i) {
        srs::NewScene s;
        s.name = names[i];
        s.parametersJson = "{}";
        s.cell = cells[i];
        if (i < 2) {  // gamma's frame is missing
            const std::string path = (folder + QStringLiteral("/%1.png").arg(i)).toStdString();
            srs::writeImage(path, cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)));
            s.framePaths = {path};
        }
        db.addScene(s);
    }
    return srs::studio::loadStudioDatabase(file);
}

}  // namespace

class Scene3dViewTest : public QObject {
    Q_OBJECT
  private slots:
    void showsScenesCandidatesAndPicks() {
        QTemporaryDir folder;
        QVERIFY(folder.isValid());
        const auto db = makeDatabase(folder.path());
        Scene3dView view;
        view.resize(1000, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QSignalSpy started(&view, &Scene3dView::started);
        QSignalSpy finished(&view, &Scene3dView::finished);
        QSignalSpy failed(&view, &Scene3dView::failed);

        view.setDatabase(db);
        QCOMPARE(view.sceneChoice()->count(), 3);
        QCOMPARE(view.candidateChoice()->count(), 4);  // "none" + 3
        QCOMPARE(view.shownScene(), QStringLiteral("alpha"));
        QCOMPARE(view.cloudView()->pointsDrawn(), 42);
        QVERIFY(!view.imageView()->image().isNull());

        // a candidate: compared in the background; lines = verified correspondences
        QVERIFY(view.showScene(QStringLiteral("alpha"), QStringLiteral("beta")));
        QVERIFY(view.busy());
        QCOMPARE(started.count(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(!view.busy(), 30000);
        QVERIFY2(failed.isEmpty(),
                 failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
        QCOMPARE(view.shownCandidate(), QStringLiteral("beta"));
        QCOMPARE(view.candidateChoice()->currentText(), QStringLiteral("beta"));
        const auto expected = srs::widgets::verifiedCorrespondences(srs::compareScenes(
            db->references()[0].cell, db->references()[1], db->parameters(0), srs::Variant{}, 0));
        QVERIFY(expected.size() > 10);
        QVERIFY(view.match());
        QCOMPARE(view.match()->correspondences.size(), expected.size());
        QCOMPARE(view.cloudView()->linesDrawn(), int(expected.size()));
        QCOMPARE(view.cloudView()->pointsDrawn(), 84);
        QVERIFY(view.caption()->text().contains(QString::number(expected.size())));
        if (const QString out = qEnvironmentVariable("SRS_TEST_OUTPUT"); !out.isEmpty())
            view.grab().save(
                out + QStringLiteral("/scene3d_view_%1.png").arg(QGuiApplication::platformName()));

        // the toggles reach the cloud
        view.channelToggle(1)->setChecked(false);
        QCOMPARE(view.cloudView()->pointsDrawn(), 84 - 24);
        view.channelToggle(1)->setChecked(true);
        view.colourChoice()->setCurrentIndex(1);
        QVERIFY(view.cloudView()->colouring() ==
                srs::widgets::SceneCloudView::Colouring::ByDepthLayer);

        // a pick marks the keypoint in its scene's frame
        const QImage plain = view.imageView()->image();
        emit view.cloudView()->keypointPicked(0, 1, 3);
        QVERIFY(view.picked());
        QCOMPARE(view.picked()->row, 3);
        QCOMPARE(view.picked()->channel, 1);
        QVERIFY(view.keypointCaption()->text().contains(QStringLiteral("S row 3")));
        const QImage marked = view.imageView()->image();
        QCOMPARE(marked.size(), plain.size());
        QVERIFY(marked != plain);
        const auto& k = db->references()[0].cell.channel(Channel::S).keypoints[3];
        const QColor s = srs::widgets::SceneCloudView::channelColour(Channel::S);
        bool found = false;  // the ring around the keypoint has the S colour
        for (int dx = -12; dx <= 12 && !found; ++dx)
            for (int dy = -12; dy <= 12 && !found; ++dy) {
                const QPoint p(int(k.x) + dx, int(k.y) + dy);
                if (marked.rect().contains(p) && marked.pixelColor(p) == s)
                    found = true;
            }
        QVERIFY(found);
        emit view.cloudView()->keypointPicked(1, 2, 0);  // a candidate's point
        QVERIFY(view.keypointCaption()->text().contains(QStringLiteral("beta")));

        // back to no candidate; a scene without frame still shows a canvas
        QVERIFY(view.showScene(QStringLiteral("gamma")));
        QVERIFY(!view.busy());
        QCOMPARE(view.cloudView()->pointsDrawn(), 12);
        QCOMPARE(view.cloudView()->linesDrawn(), 0);
        QVERIFY(!view.imageView()->image().isNull());
        emit view.cloudView()->keypointPicked(0, 0, 4);
        QVERIFY(view.keypointCaption()->text().contains(QStringLiteral("unreadable")) ||
                view.keypointCaption()->text().contains(QStringLiteral("no frame")));

        // unknown names fail cleanly and keep what is shown
        const int failures = failed.count();
        QVERIFY(!view.showScene(QStringLiteral("delta")));
        QCOMPARE(failed.count(), failures + 1);
        QVERIFY(view.lastError().contains(QStringLiteral("delta")));
        QVERIFY(!view.showScene(QStringLiteral("alpha"), QStringLiteral("omega")));
        QCOMPARE(view.shownScene(), QStringLiteral("gamma"));

        // choosing in the combos does the same as showScene
        view.sceneChoice()->setCurrentIndex(0);
        QCOMPARE(view.shownScene(), QStringLiteral("alpha"));
        view.candidateChoice()->setCurrentIndex(2);  // beta
        QTRY_VERIFY_WITH_TIMEOUT(!view.busy(), 30000);
        QCOMPARE(view.cloudView()->linesDrawn(), int(expected.size()));

        // a comparison overtaken by another choice is dropped
        QVERIFY(view.showScene(QStringLiteral("alpha"), QStringLiteral("beta")));
        QVERIFY(view.showScene(QStringLiteral("beta")));
        QTest::qWait(200);
        QVERIFY(!view.cloudView()->hasCandidate());
        QCOMPARE(view.shownScene(), QStringLiteral("beta"));

        view.setDatabase(nullptr);
        QCOMPARE(view.cloudView()->pointsDrawn(), 0);
        QVERIFY(!view.showScene(QStringLiteral("alpha")));
    }
};

int main(int argc, char** argv) {
    srs::widgets::setDefaultVtkSurfaceFormat();
    QApplication app(argc, argv);
    Scene3dViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_scene_cloud_view_studio.moc"
