// Issue 19: the bad-input corpus. initTestCase generates every input (images,
// manifests, parameter files, Π_s tables, databases) into a temporary folder;
// each row runs one `srs` command over one input as a user would, and asserts
// what docs/reliability.md promises: exit code 2 (0 where the input is
// legitimately accepted), a message on stderr naming the input, never the word
// "internal", never a signal and never a hang (60 s each).
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

constexpr int kTimeoutMs = 60000;

struct Run {
    bool finished = false;
    bool crashed = false;
    int exitCode = -1;
    QString err;
    QString out;
};

Run runSrs(const QStringList& args, const QString& workDir) {
    QProcess p;
    p.setWorkingDirectory(workDir);
    p.start(QStringLiteral(SRS_CLI_PATH), args);
    Run r;
    r.finished = p.waitForFinished(kTimeoutMs);
    if (!r.finished) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.crashed = p.exitStatus() != QProcess::NormalExit;
    r.exitCode = p.exitCode();
    r.err = QString::fromUtf8(p.readAllStandardError());
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    return r;
}

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    f.write(bytes);
}

QByteArray readBytes(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

QByteArray be32(quint32 v) {
    QByteArray b(4, 0);
    for (int i = 0; i < 4; ++i)
        b[i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
    return b;
}

}  // namespace

class BadInputCorpus : public QObject {
    Q_OBJECT

  private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

    /// A textured frame with enough salient structure for every stage.
    void writeScene(const QString& name, int width, int height, int shift) {
        cv::Mat img(height, width, CV_8UC3, cv::Scalar(40, 60, 80));
        cv::RNG rng(7);
        for (int i = 0; i < 60; ++i) {
            // one draw per statement: a call's argument order is the compiler's choice
            const int cx = rng.uniform(0, width), cy = rng.uniform(0, height);
            const int radius = rng.uniform(4, 30);
            const int b = rng.uniform(0, 256), g = rng.uniform(0, 256), r = rng.uniform(0, 256);
            cv::circle(img, cv::Point(cx + shift, cy), radius, cv::Scalar(b, g, r), cv::FILLED);
        }
        QVERIFY(cv::imwrite(path(name).toStdString(), img));
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        // ---- legitimate inputs, the base of the damaged ones ----
        writeScene(QStringLiteral("good.png"), 320, 240, 0);
        writeScene(QStringLiteral("good2.png"), 320, 240, 6);
        writeScene(QStringLiteral("good.jpg"), 320, 240, 0);
        {
            cv::Mat grey =
                cv::imread(path(QStringLiteral("good.png")).toStdString(), cv::IMREAD_GRAYSCALE);
            QVERIFY(cv::imwrite(path(QStringLiteral("grey.png")).toStdString(), grey));
            cv::Mat wide;
            grey.convertTo(wide, CV_16U, 257.0);
            QVERIFY(cv::imwrite(path(QStringLiteral("sixteen_bit.png")).toStdString(), wide));
        }
        writeScene(QStringLiteral("other_size.png"), 300, 200, 0);
        // ---- broken images ----
        writeBytes(path(QStringLiteral("empty.png")), {});
        writeBytes(path(QStringLiteral("text.jpg")), "this is not a JPEG\n");
        const QByteArray jpeg = readBytes(path(QStringLiteral("good.jpg")));
        QVERIFY(jpeg.size() > 4000);
        writeBytes(path(QStringLiteral("truncated.jpg")), jpeg.left(jpeg.size() / 2));
        QByteArray flipped = jpeg;
        flipped[flipped.size() / 2] = static_cast<char>(0xFF);
        flipped[flipped.size() / 2 + 1] = static_cast<char>(0xD3);  // a marker inside the scan
        writeBytes(path(QStringLiteral("flipped.jpg")), flipped);
        QVERIFY(cv::imwrite(path(QStringLiteral("strip_1x5000.png")).toStdString(),
                            cv::Mat(5000, 1, CV_8UC3, cv::Scalar::all(128))));
        QVERIFY(cv::imwrite(path(QStringLiteral("pixel_1x1.png")).toStdString(),
                            cv::Mat(1, 1, CV_8UC3, cv::Scalar::all(128))));
        // a PNG whose header claims 32768 x 32768 (a "bomb": tiny file, 3 GB decoded)
        QByteArray bomb("\x89PNG\r\n\x1a\n", 8);
        bomb += be32(13) + QByteArray("IHDR") + be32(32768) + be32(32768) +
                QByteArray("\x08\x02\x00\x00\x00", 5) + be32(0) + QByteArray(1024, '\0');
        writeBytes(path(QStringLiteral("bomb.png")), bomb);
        QVERIFY(::mkfifo(path(QStringLiteral("fifo.png")).toLocal8Bit().constData(), 0600) == 0);
        QVERIFY(QDir(dir_.path()).mkdir(QStringLiteral("folder.png")));
        // ---- manifests ----
        writeBytes(
            path(QStringLiteral("overflow.json")),
            R"({"name": "x", "kind": "recognition", "references": [], "tests": [], "n": 1e99999})");
        writeBytes(
            path(QStringLiteral("nul.json")),
            QByteArray(R"({"name": "x", "kind": "recognition", "references": [], "tests": []})") +
                QByteArray("\0garbage", 8));
        // valid JSON padded with NUL bytes: the JSON reader took the first NUL for the end
        writeBytes(path(QStringLiteral("trailing_nul.json")),
                   QByteArray(R"({"name": "x", "kind": "recognition",
                       "references": [{"id": "a", "frames": ["good.png"]}],
                       "tests": [{"id": "t", "frames": ["good2.png"], "expect": ["a"]}]})") +
                       QByteArray(16, '\0'));
        writeBytes(path(QStringLiteral("trailing_nul.params.json")),
                   QByteArray(R"({"features": {"ransac_runs": 5}})") + QByteArray(16, '\0'));
        writeBytes(path(QStringLiteral("wrong_kind.json")),
                   R"({"name": "x", "kind": "depth", "pairs": []})");
        writeBytes(path(QStringLiteral("missing_frame.json")),
                   R"({"name": "x", "kind": "recognition",
                       "references": [{"id": "a", "frames": ["nowhere.png"]}],
                       "tests": [{"id": "t", "frames": ["good.png"], "expect": ["a"]}]})");
        writeBytes(path(QStringLiteral("bad_expect.json")),
                   R"({"name": "x", "kind": "recognition",
                       "references": [{"id": "a", "frames": ["good.png"]}],
                       "tests": [{"id": "t", "frames": ["good2.png"], "expect": ["b"]}]})");
        writeBytes(path(QStringLiteral("bad_image.json")),
                   R"({"name": "x", "kind": "recognition",
                       "references": [{"id": "a", "frames": ["truncated.jpg"]}],
                       "tests": [{"id": "t", "frames": ["good2.png"], "expect": ["a"]}]})");
        writeBytes(path(QStringLiteral("depth_string.json")),
                   R"({"name": "x", "kind": "depth", "pairs": [{"id": "p",
                       "frames": ["good.png", "good2.png"], "disparity": "good.png",
                       "disparity_scale": "four"}]})");
        writeBytes(path(QStringLiteral("deep.json")),
                   QByteArray(100000, '[') + QByteArray(100000, ']'));
        // ---- parameters ----
        writeBytes(path(QStringLiteral("unknown_key.params.json")),
                   R"({"features": {"frobs": 1}})");
        writeBytes(path(QStringLiteral("out_of_range.params.json")),
                   R"({"features": {"ransac_runs": 1000, "ransac_max_trials": 1000000}})");
        writeBytes(path(QStringLiteral("string.params.json")),
                   R"({"saliency": {"roi_max": "many"}})");
        writeBytes(path(QStringLiteral("nan.params.json")),
                   R"({"image": {"max_megapixels": NaN}})");
        // ---- Π_s tables ----
        writeBytes(path(QStringLiteral("empty.csv")), {});
        writeBytes(path(QStringLiteral("binary.csv")), QByteArray("\x01\x02\xff\xfe\x00\x10", 6));
        writeBytes(path(QStringLiteral("not_utf8.csv")),
                   "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\n\xff\xfe,50,1,1,1,1,1,1\n");
        writeBytes(path(QStringLiteral("short_row.csv")),
                   "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\na,50,1\n");
        writeBytes(path(QStringLiteral("nan.csv")),
                   "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\na,nan,1,1,1,1,1,1\n");
        // ---- databases ----
        writeBytes(path(QStringLiteral("random.srsdb")), QByteArray(8192, '\x5a'));
        writeBytes(path(QStringLiteral("text.srsdb")), "scenes: none\n");
        const Run created = runSrs(
            {QStringLiteral("db"), QStringLiteral("create"), path(QStringLiteral("good.srsdb"))},
            dir_.path());
        QCOMPARE(created.exitCode, 0);
        const Run added =
            runSrs({QStringLiteral("db"), QStringLiteral("add"), path(QStringLiteral("good.srsdb")),
                    path(QStringLiteral("good.png")), path(QStringLiteral("good2.png")),
                    QStringLiteral("--name"), QStringLiteral("scene")},
                   dir_.path());
        QVERIFY2(added.exitCode == 0, qPrintable(added.err));
        const QByteArray db = readBytes(path(QStringLiteral("good.srsdb")));
        QVERIFY(db.size() > 8192);
        writeBytes(path(QStringLiteral("truncated.srsdb")), db.left(db.size() / 3));
    }

    void corpus_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("expectedExit");
        QTest::addColumn<QString>("named");  // what the message must name ("" for exit 0)

        const QStringList badImages = {
            QStringLiteral("empty.png"),        QStringLiteral("text.jpg"),
            QStringLiteral("truncated.jpg"),    QStringLiteral("flipped.jpg"),
            QStringLiteral("strip_1x5000.png"), QStringLiteral("pixel_1x1.png"),
            QStringLiteral("bomb.png"),         QStringLiteral("fifo.png"),
            QStringLiteral("folder.png"),       QStringLiteral("absent.png")};
        const QString out = path(QStringLiteral("out"));
        for (const QString& image : badImages) {
            const QString f = path(image);
            const QByteArray tag = image.toUtf8();
            QTest::newRow(("features " + tag).constData())
                << QStringList{QStringLiteral("features"), f} << 2 << image;
            QTest::newRow(("saliency " + tag).constData())
                << QStringList{QStringLiteral("saliency"), f, QStringLiteral("--out"), out} << 2
                << image;
            QTest::newRow(("encode " + tag).constData())
                << QStringList{QStringLiteral("encode"), f, QStringLiteral("-o"),
                               path(QStringLiteral("x.srsc"))}
                << 2 << image;
            QTest::newRow(("encode pair f2 " + tag).constData())
                << QStringList{QStringLiteral("encode"), path(QStringLiteral("good.png")), f,
                               QStringLiteral("-o"), path(QStringLiteral("x.srsc"))}
                << 2 << image;
            QTest::newRow(("match " + tag).constData())
                << QStringList{QStringLiteral("match"), path(QStringLiteral("good.png")), f} << 2
                << image;
            QTest::newRow(("db add " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("add"),
                               path(QStringLiteral("good.srsdb")), f}
                << 2 << image;
            QTest::newRow(("query " + tag).constData())
                << QStringList{QStringLiteral("query"), path(QStringLiteral("good.srsdb")), f} << 2
                << image;
        }
        // frames of different sizes
        QTest::newRow("encode frames of different sizes")
            << QStringList{QStringLiteral("encode"), path(QStringLiteral("good.png")),
                           path(QStringLiteral("other_size.png")), QStringLiteral("-o"),
                           path(QStringLiteral("x.srsc"))}
            << 2 << QStringLiteral("other_size.png");
        // legitimate images: accepted
        for (const QString& image : {QStringLiteral("grey.png"), QStringLiteral("sixteen_bit.png"),
                                     QStringLiteral("good.jpg")}) {
            QTest::newRow(("features " + image.toUtf8()).constData())
                << QStringList{QStringLiteral("features"), path(image)} << 0 << QString();
        }
        QTest::newRow("query a good frame")
            << QStringList{QStringLiteral("query"), path(QStringLiteral("good.srsdb")),
                           path(QStringLiteral("good.png")), path(QStringLiteral("good2.png"))}
            << 0 << QString();
        // a damaged JPEG accepted on request, with a warning naming it
        writeBytes(path(QStringLiteral("warn.params.json")),
                   R"({"image": {"damaged_jpeg": "warn"}})");
        QTest::newRow("features flipped.jpg with damaged_jpeg warn")
            << QStringList{QStringLiteral("encode"),   path(QStringLiteral("flipped.jpg")),
                           QStringLiteral("-o"),       path(QStringLiteral("w.srsc")),
                           QStringLiteral("--params"), path(QStringLiteral("warn.params.json"))}
            << 0 << QStringLiteral("flipped.jpg");

        // manifests, through every command that reads one
        for (const QString& m :
             {QStringLiteral("overflow.json"), QStringLiteral("nul.json"),
              QStringLiteral("trailing_nul.json"), QStringLiteral("wrong_kind.json"),
              QStringLiteral("missing_frame.json"), QStringLiteral("bad_expect.json"),
              QStringLiteral("bad_image.json"), QStringLiteral("deep.json"),
              QStringLiteral("absent.json"), QStringLiteral("fifo.png")}) {
            const QByteArray tag = m.toUtf8();
            const QString named =
                m == QStringLiteral("bad_image.json")       ? QStringLiteral("truncated.jpg")
                : m == QStringLiteral("missing_frame.json") ? QStringLiteral("nowhere.png")
                                                            : m;
            QTest::newRow(("evaluate " + tag).constData())
                << QStringList{QStringLiteral("evaluate"), path(m), QStringLiteral("--iterations"),
                               QStringLiteral("1")}
                << 2 << named;
            QTest::newRow(("db add --manifest " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("add"),
                               path(QStringLiteral("good.srsdb")), QStringLiteral("--manifest"),
                               path(m)}
                << 2 << named;
            if (m != QStringLiteral("bad_image.json") &&
                m != QStringLiteral("missing_frame.json")) {
                QTest::newRow(("depth " + tag).constData())
                    << QStringList{QStringLiteral("depth"), path(m)} << 2 << m;
                QTest::newRow(("repeatability " + tag).constData())
                    << QStringList{QStringLiteral("repeatability"), path(m)} << 2 << m;
            }
        }
        QTest::newRow("depth disparity_scale a string")
            << QStringList{QStringLiteral("depth"), path(QStringLiteral("depth_string.json"))} << 2
            << QStringLiteral("depth_string.json");

        // parameter files, through `srs params` and a command that uses them
        for (const QString& p :
             {QStringLiteral("unknown_key.params.json"), QStringLiteral("out_of_range.params.json"),
              QStringLiteral("string.params.json"), QStringLiteral("nan.params.json"),
              QStringLiteral("overflow.json"), QStringLiteral("nul.json"),
              QStringLiteral("trailing_nul.params.json"), QStringLiteral("empty.csv"),
              QStringLiteral("fifo.png")}) {
            const QByteArray tag = p.toUtf8();
            QTest::newRow(("params --params " + tag).constData())
                << QStringList{QStringLiteral("params"), QStringLiteral("--params"), path(p)} << 2
                << p;
            QTest::newRow(("encode --params " + tag).constData())
                << QStringList{QStringLiteral("encode"),   path(QStringLiteral("good.png")),
                               QStringLiteral("-o"),       path(QStringLiteral("x.srsc")),
                               QStringLiteral("--params"), path(p)}
                << 2 << p;
        }

        // Π_s tables
        // an id that is not UTF-8 is a legitimate id; JSON gets U+FFFD for its bytes
        QTest::newRow("decide not_utf8.csv")
            << QStringList{QStringLiteral("decide"), path(QStringLiteral("not_utf8.csv"))} << 0
            << QString();
        QTest::newRow("decide not_utf8.csv --json")
            << QStringList{QStringLiteral("decide"), path(QStringLiteral("not_utf8.csv")),
                           QStringLiteral("--json")}
            << 0 << QString();
        for (const QString& c : {QStringLiteral("empty.csv"), QStringLiteral("binary.csv"),
                                 QStringLiteral("short_row.csv"), QStringLiteral("nan.csv"),
                                 QStringLiteral("fifo.png"), QStringLiteral("folder.png"),
                                 QStringLiteral("absent.csv")}) {
            QTest::newRow(("decide " + c.toUtf8()).constData())
                << QStringList{QStringLiteral("decide"), path(c)} << 2 << c;
        }

        // databases, through every command that reads one
        for (const QString& d : {QStringLiteral("random.srsdb"), QStringLiteral("text.srsdb"),
                                 QStringLiteral("truncated.srsdb"), QStringLiteral("absent.srsdb"),
                                 QStringLiteral("fifo.png"), QStringLiteral("folder.png")}) {
            const QByteArray tag = d.toUtf8();
            const QString f = path(d);
            QTest::newRow(("db list " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("list"), f} << 2 << d;
            QTest::newRow(("db show " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("show"), f,
                               QStringLiteral("scene")}
                << 2 << d;
            QTest::newRow(("db export " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("export"), f,
                               path(QStringLiteral("export-") + d)}
                << 2 << d;
            QTest::newRow(("db index " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("index"), f} << 2 << d;
            QTest::newRow(("query " + tag).constData())
                << QStringList{QStringLiteral("query"), f, path(QStringLiteral("good.png"))} << 2
                << d;
            QTest::newRow(("db check " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("check"), f} << 2 << d;
            QTest::newRow(("db recover " + tag).constData())
                << QStringList{QStringLiteral("db"), QStringLiteral("recover"), f,
                               path(QStringLiteral("recovered-") + d)}
                << 2 << d;
        }
        QTest::newRow("db check good.srsdb")
            << QStringList{QStringLiteral("db"), QStringLiteral("check"),
                           path(QStringLiteral("good.srsdb"))}
            << 0 << QString();
        // the database given as its own frame: refused by name, never read outside SQLite
        QTest::newRow("db add the database as its own frame")
            << QStringList{QStringLiteral("db"), QStringLiteral("add"),
                           path(QStringLiteral("good.srsdb")), path(QStringLiteral("good.srsdb"))}
            << 2 << QStringLiteral("good.srsdb");
        // a --params that changes the encoding of a database's scenes: refused naming the key
        writeBytes(path(QStringLiteral("other_encoding.params.json")),
                   R"({"features": {"working_long_side": 512}})");
        for (const QString& command : {QStringLiteral("query"), QStringLiteral("add")}) {
            QStringList args = command == QStringLiteral("query")
                                   ? QStringList{QStringLiteral("query")}
                                   : QStringList{QStringLiteral("db"), QStringLiteral("add")};
            args << path(QStringLiteral("good.srsdb")) << path(QStringLiteral("good.png"))
                 << QStringLiteral("--params")
                 << path(QStringLiteral("other_encoding.params.json"));
            QTest::newRow(("another encoding's --params, " + command.toUtf8()).constData())
                << args << 2 << QStringLiteral("features.working_long_side");
        }
        // a seed past 2^64 - 1 is refused, not wrapped
        QTest::newRow("query --seed 2^64")
            << QStringList{QStringLiteral("query"), path(QStringLiteral("good.srsdb")),
                           path(QStringLiteral("good.png")), QStringLiteral("--seed"),
                           QStringLiteral("18446744073709551616")}
            << 2 << QStringLiteral("18446744073709551616");
        // an output file named like a database's is refused before anything is written
        QTest::newRow("match --json into a .srsdb")
            << QStringList{QStringLiteral("match"), path(QStringLiteral("good.png")),
                           path(QStringLiteral("good2.png")), QStringLiteral("--json"),
                           path(QStringLiteral("out.srsdb"))}
            << 2 << QStringLiteral("out.srsdb");
    }

    void corpus() {
        QFETCH(QStringList, args);
        QFETCH(int, expectedExit);
        QFETCH(QString, named);
        const QByteArray before = readBytes(path(QStringLiteral("good.srsdb")));
        const Run r = runSrs(args, dir_.path());
        QVERIFY2(r.finished, "no answer within 60 s (a hang)");
        QVERIFY2(!r.crashed, "killed by a signal");
        QVERIFY2(r.exitCode == expectedExit,
                 qPrintable(QStringLiteral("exit %1, expected %2; stderr: %3")
                                .arg(r.exitCode)
                                .arg(expectedExit)
                                .arg(r.err)));
        QVERIFY2(!r.err.contains(QStringLiteral("internal"), Qt::CaseInsensitive),
                 qPrintable(r.err));
        // a refusal names the input on stderr; an acceptance with a warning, in its report
        const QString said = expectedExit == 0 ? r.out + r.err : r.err;
        if (!named.isEmpty())
            QVERIFY2(said.contains(named), qPrintable(QStringLiteral("the message does not name "
                                                                     "%1: %2")
                                                          .arg(named, said)));
        if (expectedExit != 0) {
            // a refused input never changes the good database
            QVERIFY(readBytes(path(QStringLiteral("good.srsdb"))) == before);
        }
    }
};

QTEST_GUILESS_MAIN(BadInputCorpus)
#include "test_bad_input_corpus.moc"
