// The scene library model at scale (issue 18): a grid of 10,000 scenes asks the
// thumbnail source only for the rows it shows, caches what it got, and draws it.
#include <QApplication>
#include <QListView>
#include <QPainter>
#include <QtTest>

#include "srs/widgets/scene_library_model.hpp"

using srs::widgets::SceneLibraryEntry;
using srs::widgets::SceneLibraryModel;

class SceneLibraryModelTest : public QObject {
    Q_OBJECT
  private slots:
    void thumbnailsAreReadOnlyForTheRowsShown() {
        SceneLibraryModel model;
        int asked = 0;
        model.setThumbnailSource([&asked](std::int64_t id) {
            ++asked;
            QImage image(160, 120, QImage::Format_RGB32);
            image.fill(id % 2 ? Qt::red : Qt::blue);  // odd ids red, even ids blue
            return image;
        });
        std::vector<SceneLibraryEntry> entries(10000);
        for (std::size_t i = 0; i < entries.size(); ++i) {
            entries[i].id = std::int64_t(i + 1);
            entries[i].name = QStringLiteral("scene %1").arg(i + 1);
        }
        model.setEntries(std::move(entries));
        QListView grid;  // as the curation view sets it up
        grid.setViewMode(QListView::IconMode);
        grid.setIconSize(QSize(160, 120));
        grid.setGridSize(QSize(184, 160));
        grid.setMovement(QListView::Static);
        grid.setResizeMode(QListView::Adjust);
        grid.setUniformItemSizes(true);
        grid.setModel(&model);
        grid.resize(800, 600);
        grid.show();
        QVERIFY(QTest::qWaitForWindowExposed(&grid));
        const QImage shot = grid.grab().toImage();
        // 4 columns x 4 rows are visible: a few dozen thumbnails read, not 10,000
        QVERIFY2(asked > 0 && asked < 100, qPrintable(QString::number(asked)));
        // the first cell shows scene 1's red thumbnail, the second scene 2's blue one
        const QRect first = grid.visualRect(model.index(0, 0));
        const QRect second = grid.visualRect(model.index(1, 0));
        const QColor a = shot.pixelColor(first.center().x(), first.top() + 40);
        const QColor b = shot.pixelColor(second.center().x(), second.top() + 40);
        QVERIFY2(a.red() > 200 && a.blue() < 60, qPrintable(a.name()));
        QVERIFY2(b.blue() > 200 && b.red() < 60, qPrintable(b.name()));
        // cached: drawing again asks for nothing new
        const int before = asked;
        (void)grid.grab();
        QCOMPARE(asked, before);
        // scrolling to the end reads the last rows' thumbnails only
        grid.scrollToBottom();
        (void)grid.grab();
        QVERIFY2(asked - before < 100, qPrintable(QString::number(asked - before)));
    }
};

QTEST_MAIN(SceneLibraryModelTest)
#include "test_scene_library_model.moc"
