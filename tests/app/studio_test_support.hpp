#pragma once
// Shared by the studio's Qt Tests: where pictures go, grabbing a widget to a
// non-blank PNG, counting the cyan correspondence-line pixels of a picture, reading the
// colour a widget paints at a point.
#include <QColor>
#include <QDir>
#include <QImage>
#include <QWidget>
#include <QtTest>
#include <cstdlib>

#include "srs/widgets/mat_image.hpp"

namespace srs::test {

/// $SRS_TEST_OUTPUT/name (the build's test folder under ctest), else the temp folder.
inline QString output(const QString& name) {
    return qEnvironmentVariable("SRS_TEST_OUTPUT", QDir::tempPath()) + QLatin1Char('/') + name;
}

/// Grabs `w` to output(name); fails the test when it cannot be written or is blank.
inline void saveShot(QWidget& w, const QString& name) {
    const QImage shot = w.grab().toImage();
    QVERIFY(shot.save(output(name)));
    QVERIFY(srs::widgets::hasContent(shot));
}

/// Pixels of exactly (0, 255, 255): the correspondence lines of drawCorrespondences.
inline int cyanPixels(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += image.pixelColor(x, y) == QColor(0, 255, 255) ? 1 : 0;
    return n;
}

/// The colour `w` paints at `p` (its own coordinates), as a grab of it shows.
inline QColor paintedAt(QWidget* w, QPoint p) {
    return w->grab().toImage().pixelColor(p);
}

/// Every channel of `a` within `tolerance` of `b`'s (a style's shading of a background).
inline bool closeTo(const QColor& a, const QColor& b, int tolerance) {
    return std::abs(a.red() - b.red()) < tolerance && std::abs(a.green() - b.green()) < tolerance &&
           std::abs(a.blue() - b.blue()) < tolerance;
}

}  // namespace srs::test
