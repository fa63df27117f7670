// The zoom-and-pan image view: the wheel zooms about the cursor (the image
// point under it stays put), a drag pans, the label reads the map's value
// under the cursor, the legend spans the given range, two views synchronise.
#include <QLabel>
#include <QtTest>
#include <opencv2/core.hpp>

#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"

using srs::widgets::ImageView;

class ImageViewTest : public QObject {
    Q_OBJECT
  private slots:
    void matConversionKeepsPixels() {
        cv::Mat bgr(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));  // B G R
        bgr.at<cv::Vec3b>(1, 2) = {200, 100, 50};
        const QImage image = srs::widgets::matToImage(bgr);
        QCOMPARE(image.size(), QSize(6, 4));
        QCOMPARE(image.pixelColor(0, 0), QColor(30, 20, 10));
        QCOMPARE(image.pixelColor(2, 1), QColor(50, 100, 200));
        QVERIFY(srs::widgets::hasContent(image));
        QVERIFY(!srs::widgets::hasContent(
            srs::widgets::matToImage(cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)))));
        QVERIFY(srs::widgets::matToImage(cv::Mat()).isNull());
        cv::Mat f(2, 2, CV_32F, cv::Scalar(0.f));
        f.at<float>(1, 1) = 3.f;  // min..max scaled: 0 -> black, 3 -> white
        const QImage grey = srs::widgets::matToImage(f);
        QCOMPARE(qGray(grey.pixel(0, 0)), 0);
        QCOMPARE(qGray(grey.pixel(1, 1)), 255);
    }

    void wheelZoomKeepsTheAnchorAndDragPans() {
        ImageView view;
        view.resize(400, 330);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QImage image(200, 100, QImage::Format_RGB32);
        image.fill(Qt::darkGreen);
        view.setImage(image);
        auto* canvas = view.findChild<QWidget*>(QStringLiteral("imageCanvas"));
        QVERIFY(canvas);
        // fitted: the whole 200 px width fills the canvas width
        QVERIFY(qAbs(view.zoom() - canvas->width() / 200.0) < 1e-9 ||
                qAbs(view.zoom() - canvas->height() / 100.0) < 1e-9);
        const QPointF anchor(150, 120);
        const QPointF before = view.toImage(anchor);
        const double z0 = view.zoom();
        QWheelEvent wheel(anchor, canvas->mapToGlobal(anchor), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(canvas, &wheel);
        QVERIFY(qAbs(view.zoom() - z0 * 1.25) < 1e-9);
        const QPointF after = view.toImage(anchor);
        QVERIFY(qAbs(after.x() - before.x()) < 1e-6 && qAbs(after.y() - before.y()) < 1e-6);
        const QPointF offset = view.offset();
        QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(100, 100));
        QMouseEvent move(QEvent::MouseMove, QPointF(130, 90), canvas->mapToGlobal(QPointF(130, 90)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas, &move);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(130, 90));
        QVERIFY(qAbs(view.offset().x() - (offset.x() + 30)) < 1e-6);
        QVERIFY(qAbs(view.offset().y() - (offset.y() - 10)) < 1e-6);
    }

    void valueUnderTheCursorAndLegend() {
        ImageView view;
        view.resize(300, 260);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        // a 100x50 picture of a 10x5 map: map cell (3, 2) holds 0.75
        cv::Mat values(5, 10, CV_32F, cv::Scalar(0.25f));
        values.at<float>(2, 3) = 0.75f;
        QImage image(100, 50, QImage::Format_RGB32);
        image.fill(QColor(1, 2, 3));
        view.setImage(image, values, QStringLiteral("S_m"));
        QCOMPARE(view.describePoint(QPointF(35, 25)), QStringLiteral("x 35, y 25: S_m = 0.75"));
        QCOMPARE(view.describePoint(QPointF(5, 5)), QStringLiteral("x 5, y 5: S_m = 0.25"));
        QVERIFY(view.describePoint(QPointF(-1, 5)).isEmpty());
        view.setImage(image);
        QCOMPARE(view.describePoint(QPointF(1, 1)), QStringLiteral("x 1, y 1: RGB 1 2 3"));
        // hovering writes the label
        auto* canvas = view.findChild<QWidget*>(QStringLiteral("imageCanvas"));
        const QPointF inside = view.offset() + QPointF(10, 10) * view.zoom();
        QMouseEvent move(QEvent::MouseMove, inside, canvas->mapToGlobal(inside), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas, &move);
        QVERIFY(view.valueLabel()->text().startsWith(QStringLiteral("x 10, y 10")));
        QVERIFY(!view.legendVisible());
        view.setLegend(2 /* COLORMAP_JET */, 0.0, 0.8, QStringLiteral("S_m"));
        QVERIFY(view.legendVisible());
        const QImage legend = view.legend()->grab().toImage();
        QVERIFY(srs::widgets::hasContent(legend));
    }

    void viewsSynchronise() {
        ImageView a, b;
        QImage image(50, 50, QImage::Format_RGB32);
        image.fill(Qt::red);
        a.setImage(image);
        b.setImage(image);
        connect(&a, &ImageView::viewChanged, &b, &ImageView::setView);
        a.setView(3.0, QPointF(-20, 7));
        QCOMPARE(b.zoom(), 3.0);
        QCOMPARE(b.offset(), QPointF(-20, 7));
    }
};

QTEST_MAIN(ImageViewTest)
#include "test_image_view.moc"
