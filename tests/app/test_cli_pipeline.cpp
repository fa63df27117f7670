// The encoding/database/query/evaluation commands of `srs`, run as a user
// runs them, on Debian's opencv-doc photos (skipped when absent) and on bad input.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "cli_runner.hpp"

namespace {

using Run = CliRun;
Run srs(const QStringList& args) {
    return runSrs(args);
}

QString sample(const char* name) {
    return QStringLiteral(SRS_OPENCV_SAMPLES "/") + QLatin1String(name);
}

bool haveSamples() {
    return QFile::exists(sample("aloeL.jpg")) && QFile::exists(sample("left.jpg"));
}

}  // namespace

class CliPipelineTest : public QObject {
    Q_OBJECT
  private slots:
    void encodeWritesSceneCellAndDump() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString cell = dir.filePath(QStringLiteral("aloe.srsc"));
        const QString dump = dir.filePath(QStringLiteral("dump"));
        const auto r = srs({QStringLiteral("encode"), sample("aloeL.jpg"), sample("aloeR.jpg"),
                            QStringLiteral("-o"), cell, QStringLiteral("--dump"), dump,
                            QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFile::exists(cell));
        const auto j = QJsonDocument::fromJson(r.out).object();
        QVERIFY(j.value(QStringLiteral("has_depth")).toBool());
        QVERIFY(j.value(QStringLiteral("keypoints")).toInt() > 20);
        QVERIFY(j.value(QStringLiteral("parameters")).toObject().contains(QStringLiteral("depth")));
        QFile indexFile(dump + QStringLiteral("/index.json"));
        QVERIFY(indexFile.open(QIODevice::ReadOnly));
        const auto index = QJsonDocument::fromJson(indexFile.readAll()).object();
        const auto maps = index.value(QStringLiteral("maps")).toObject();
        for (const char* key : {"S_m", "S_dm", "L_m", "D_prox", "D_hat_prox", "flow",
                                "depth_layers", "keypoints_V"}) {
            QVERIFY2(maps.contains(QLatin1String(key)), key);
            QVERIFY(
                QFile::exists(dump + QLatin1Char('/') + maps.value(QLatin1String(key)).toString()));
        }
        // a single frame: no depth, said so
        const auto single =
            srs({QStringLiteral("encode"), sample("left.jpg"), QStringLiteral("--json")});
        QCOMPARE(single.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(single.out)
                     .object()
                     .value(QStringLiteral("has_depth"))
                     .toBool(),
                 false);
    }

    // `srs depth` on Debian's aloe with its true disparity (aloeGT.png, × 1, 0 unknown): the
    // issue's ρ ≥ 0.85, and the per-keypoint rows of the JSON are what that ρ is made of --
    // the test recomputes ρ and the outlier fraction from them.
    void depthReportsTheKeypointsBehindItsRho() {
        if (!haveSamples() || !QFile::exists(sample("aloeGT.png")))
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString manifest = dir.filePath(QStringLiteral("manifest.json"));
        {
            QFile f(manifest);
            QVERIFY(f.open(QIODevice::WriteOnly));
            const QJsonObject pair{
                {QStringLiteral("id"), QStringLiteral("aloe")},
                {QStringLiteral("frames"), QJsonArray{sample("aloeL.jpg"), sample("aloeR.jpg")}},
                {QStringLiteral("disparity"), sample("aloeGT.png")},
                {QStringLiteral("disparity_scale"), 1},
                {QStringLiteral("invalid_value"), 0}};
            f.write(QJsonDocument(QJsonObject{{QStringLiteral("name"), QStringLiteral("aloe")},
                                              {QStringLiteral("kind"), QStringLiteral("depth")},
                                              {QStringLiteral("pairs"), QJsonArray{pair}}})
                        .toJson());
        }
        const QString out = dir.filePath(QStringLiteral("depth.json"));
        const auto r = srs({QStringLiteral("depth"), manifest, QStringLiteral("--json"), out});
        QCOMPARE(r.exitCode, 0);
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto pairs =
            QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("pairs")).toArray();
        QCOMPARE(pairs.size(), 1);
        const auto p = pairs[0].toObject();
        const int n = p.value(QStringLiteral("keypoints")).toInt();
        QVERIFY2(n >= 100, qPrintable(QString::number(n)));
        const double rho = p.value(QStringLiteral("spearman")).toDouble();
        QVERIFY2(rho >= 0.85, qPrintable(QString::number(rho)));
        const auto rows = p.value(QStringLiteral("salient_keypoints")).toArray();
        QCOMPARE(rows.size(), n);
        std::vector<double> prox, truth;
        int wrong = 0;
        for (const auto& v : rows) {
            const auto k = v.toObject();
            prox.push_back(k.value(QStringLiteral("d_prox")).toDouble());
            truth.push_back(k.value(QStringLiteral("true_disparity")).toDouble());
            wrong += std::abs(k.value(QStringLiteral("u")).toDouble() - truth.back()) > 1.0 ? 1 : 0;
        }
        // Spearman ρ by hand: Pearson correlation of average ranks.
        const auto ranks = [](const std::vector<double>& x) {
            std::vector<std::size_t> order(x.size());
            for (std::size_t i = 0; i < order.size(); ++i)
                order[i] = i;
            std::sort(order.begin(), order.end(),
                      [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
            std::vector<double> rank(x.size());
            for (std::size_t i = 0; i < order.size();) {
                std::size_t j = i;
                while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]])
                    ++j;
                for (std::size_t k = i; k <= j; ++k)
                    rank[order[k]] = 0.5 * static_cast<double>(i + j);
                i = j + 1;
            }
            return rank;
        };
        const auto a = ranks(prox), b = ranks(truth);
        const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
        const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
        double sab = 0, saa = 0, sbb = 0;
        for (int i = 0; i < n; ++i) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        QVERIFY(std::abs(sab / std::sqrt(saa * sbb) - rho) < 1e-9);
        QVERIFY(std::abs(p.value(QStringLiteral("outliers")).toDouble() - double(wrong) / n) <
                1e-12);
    }

    void databaseCurationAndQuery() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("refs.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode,
                 2);  // never overwrites
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("aloeL.jpg"),
                      sample("aloeR.jpg"), QStringLiteral("--name"), QStringLiteral("aloe"),
                      QStringLiteral("--tag"), QStringLiteral("plant")})
                     .exitCode,
                 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("left.jpg"),
                      sample("right.jpg"), QStringLiteral("--name"), QStringLiteral("chessboard")})
                     .exitCode,
                 0);
        auto list =
            srs({QStringLiteral("db"), QStringLiteral("list"), db, QStringLiteral("--json")});
        QCOMPARE(list.exitCode, 0);
        QJsonArray scenes = QJsonDocument::fromJson(list.out).array();
        QCOMPARE(scenes.size(), 2);
        QCOMPARE(scenes[0].toObject().value(QStringLiteral("tags")).toArray().first().toString(),
                 QStringLiteral("plant"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("rename"), db,
                      QStringLiteral("chessboard"), QStringLiteral("board")})
                     .exitCode,
                 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("tag"), db, QStringLiteral("board"),
                      QStringLiteral("indoor")})
                     .exitCode,
                 0);
        const auto show =
            srs({QStringLiteral("db"), QStringLiteral("show"), db, QStringLiteral("board")});
        QCOMPARE(show.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(show.out)
                     .object()
                     .value(QStringLiteral("tags"))
                     .toArray()
                     .first()
                     .toString(),
                 QStringLiteral("indoor"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("show"), db, QStringLiteral("nothing")})
                     .exitCode,
                 2);

        // the reference itself as a test is accepted and matched to it
        const QString draw = dir.filePath(QStringLiteral("match.png"));
        const auto q = srs({QStringLiteral("query"), db, sample("aloeL.jpg"), sample("aloeR.jpg"),
                            QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--json"),
                            QStringLiteral("--draw"), draw});
        QCOMPARE(q.exitCode, 0);
        const auto j = QJsonDocument::fromJson(q.out).object();
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("ACCEPT"));
        QCOMPARE(j.value(QStringLiteral("match")).toString(), QStringLiteral("aloe"));
        QCOMPARE(j.value(QStringLiteral("pi")).toArray().size(), 2);
        QCOMPARE(j.value(QStringLiteral("seed")).toInt(), 3);
        QVERIFY(QFile::exists(draw));
        // the same seed gives the same decision, bit for bit
        const auto again =
            srs({QStringLiteral("query"), db, sample("aloeL.jpg"), sample("aloeR.jpg"),
                 QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--json")});
        auto a = QJsonDocument::fromJson(again.out).object();
        auto b = j;
        a.remove(QStringLiteral("query_ms"));
        b.remove(QStringLiteral("query_ms"));
        QCOMPARE(a.value(QStringLiteral("pi")), b.value(QStringLiteral("pi")));
        QCOMPARE(a.value(QStringLiteral("D_t")), b.value(QStringLiteral("D_t")));
        // the human report follows Appendix D
        const auto report =
            srs({QStringLiteral("query"), db, sample("aloeL.jpg"), sample("aloeR.jpg")});
        QVERIFY(report.out.contains("Percentage of matches found"));
        QVERIFY(report.out.contains("Match is found with: aloe"));

        const QString out = dir.filePath(QStringLiteral("export"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("export"), db, out}).exitCode, 0);
        QVERIFY(QFile::exists(out + QStringLiteral("/scenes.json")));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("remove"), db, QStringLiteral("board")})
                     .exitCode,
                 0);
        list = srs({QStringLiteral("db"), QStringLiteral("list"), db, QStringLiteral("--json")});
        QCOMPARE(QJsonDocument::fromJson(list.out).array().size(), 1);
    }

    // Issue 16: the swapped aloe pair. With the thesis's fixed direction the root cause
    // is the test's 11 keypoints; the counterfactual re-run with --params reproduces its
    // decision; with auto (the default) the pair is accepted as aloe. Issue 15: the
    // calibration is stored, reused and named in the explanation.
    // Issue 18: srs db index, srs query --shortlist / --exhaustive and the JSON's timing
    // and shortlist, on a database of 5 scenes searched with k = 2.
    void shortlistQueryThroughTheCli() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("refs.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        for (const char* f : {"aloeL.jpg", "graf1.png", "box.png", "building.jpg", "fruits.jpg"})
            QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample(f)}).exitCode, 0);
        const QString params = dir.filePath(QStringLiteral("k2.json"));
        {
            QFile f(params);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"shortlist": {"k": 2, "vocabulary_size": 8}})");
        }
        const auto index = srs({QStringLiteral("db"), QStringLiteral("index"), db,
                                QStringLiteral("--params"), params});
        QCOMPARE(index.exitCode, 0);
        QVERIFY2(index.out.contains("5 scenes"), qPrintable(index.out));
        const auto run = [&](const QString& mode) {
            const auto r = srs({QStringLiteral("query"), db, sample("aloeL.jpg"), mode,
                                QStringLiteral("--json"), QStringLiteral("--params"), params});
            return std::make_pair(r.exitCode, QJsonDocument::fromJson(r.out).object());
        };
        const auto [code, shortlisted] = run(QStringLiteral("--shortlist"));
        QCOMPARE(code, 0);
        QVERIFY(shortlisted.value("search").toString().startsWith("shortlist"));
        const auto hits = shortlisted.value("shortlist").toArray();
        QCOMPARE(hits.size(), 2);
        // the test is aloeL itself: its own scene has the identical VLAD vector, first
        QCOMPARE(hits[0].toObject().value("name").toString(), QStringLiteral("aloeL"));
        QVERIFY(hits[0].toObject().value("score").toDouble() > 0.99);
        QCOMPARE(shortlisted.value("pi").toArray().size(), 2);  // Π_s holds the shortlist only
        QCOMPARE(shortlisted.value("match").toString(), QStringLiteral("aloeL"));
        for (const char* key :
             {"index_ms", "shortlist_ms", "load_ms", "compare_ms", "decide_ms", "total_ms"})
            QVERIFY2(shortlisted.value("timing").toObject().contains(QLatin1String(key)), key);
        const auto [code2, exhaustive] = run(QStringLiteral("--exhaustive"));
        QCOMPARE(code2, 0);
        QVERIFY(exhaustive.value("search").toString().startsWith("exhaustive"));
        QCOMPARE(exhaustive.value("pi").toArray().size(), 5);
        QCOMPARE(exhaustive.value("match").toString(), QStringLiteral("aloeL"));
        // both flags at once are refused
        QVERIFY(srs({QStringLiteral("query"), db, sample("aloeL.jpg"),
                     QStringLiteral("--shortlist"), QStringLiteral("--exhaustive")})
                    .exitCode != 0);
    }

    void evaluateMakesDistractorsAsAddDistractorsDoes() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString manifest = dir.filePath(QStringLiteral("m.json"));
        {
            QFile m(manifest);
            QVERIFY(m.open(QIODevice::WriteOnly));
            m.write(QStringLiteral(R"({"kind": "recognition",
                "references": [{"id": "box", "frames": ["%1"]}, {"id": "graf", "frames": ["%2"]}],
                "tests": [{"id": "t1", "frames": ["%3"], "expect": "box"},
                          {"id": "t2", "frames": ["%4"], "expect": null}]})")
                        .arg(sample("box.png"), sample("graf1.png"), sample("box_in_scene.png"),
                             sample("fruits.jpg"))
                        .toUtf8());
        }
        // views of the tests' own images: a distractor can win, so its name must agree too
        const QStringList from = {QStringLiteral("--distractors-from"), sample("box_in_scene.png"),
                                  sample("fruits.jpg")};
        const QString db = dir.filePath(QStringLiteral("d.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add-distractors"), db,
                      QStringLiteral("--count"), QStringLiteral("4"), QStringLiteral("--seed"),
                      QStringLiteral("7"), QStringLiteral("--from"), sample("box_in_scene.png"),
                      sample("fruits.jpg")})
                     .exitCode,
                 0);
        const auto evaluate = [&](QStringList extra) {
            const auto r = srs(QStringList{QStringLiteral("evaluate"), manifest,
                                           QStringLiteral("--iterations"), QStringLiteral("2"),
                                           QStringLiteral("--json")} +
                               extra);
            return std::make_pair(r, QJsonDocument::fromJson(r.out).object());
        };
        const auto [made, madeJson] =
            evaluate(QStringList{QStringLiteral("--distractors"), QStringLiteral("4")} + from);
        QVERIFY2(made.exitCode == 0, made.err.constData());
        QVERIFY(made.err.contains("encoding distractors"));
        QCOMPARE(madeJson.value("distractors").toInt(), 4);
        const auto [stored, storedJson] = evaluate({QStringLiteral("--distractors"), db});
        QCOMPARE(stored.exitCode, 0);
        QCOMPARE(storedJson.value("distractors").toInt(), 4);
        // the same four scenes: every test decided and matched alike, with the same scores
        const auto scenes = madeJson.value("scenes").toArray();
        QCOMPARE(scenes.size(), 2);
        QCOMPARE(scenes, storedJson.value("scenes").toArray());
        const auto variant = [](const QJsonObject& j) {
            return j.value("variants").toObject().value("srs").toObject();
        };
        QVERIFY(!variant(madeJson).isEmpty());
        for (const char* key : {"P_acc", "P_rej", "P_overall", "auc"})
            QCOMPARE(variant(madeJson).value(QLatin1String(key)),
                     variant(storedJson).value(QLatin1String(key)));
        // a count needs images to make the distractors from
        const auto [none, noneJson] =
            evaluate({QStringLiteral("--distractors"), QStringLiteral("4")});
        QCOMPARE(none.exitCode, 2);
        QVERIFY2(none.err.contains("--distractors-from"), none.err.constData());
    }

    void queryExplainsItsCauseAndCounterfactuals() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        auto writeParams = [&](const QString& name, const QByteArray& json) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(json);
        };
        writeParams(QStringLiteral("thesis.json"),
                    R"({"depth": {"camera_moves_right": true, "flow_source": "surf",
                                  "keep_unreliable_without_depth": false}})");
        // the same three references in a database of the defaults and in one made with
        // the thesis's depth settings (a database keeps one encoding: its own parameters)
        auto build = [&](const QString& db, const QStringList& createArgs) {
            QCOMPARE(
                srs(QStringList{QStringLiteral("db"), QStringLiteral("create"), db} + createArgs)
                    .exitCode,
                0);
            QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("aloeL.jpg"),
                          sample("aloeR.jpg"), QStringLiteral("--name"), QStringLiteral("aloe")})
                         .exitCode,
                     0);
            for (const char* f : {"graf1.png", "box.png"})
                QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample(f),
                              QStringLiteral("--name"), QLatin1String(f)})
                             .exitCode,
                         0);
        };
        const QString db = dir.filePath(QStringLiteral("refs.srsdb"));
        const QString thesisDb = dir.filePath(QStringLiteral("thesis.srsdb"));
        build(db, {});
        build(thesisDb, {QStringLiteral("--params"), dir.filePath(QStringLiteral("thesis.json"))});
        const auto q = srs({QStringLiteral("query"), thesisDb, sample("aloeR.jpg"),
                            sample("aloeL.jpg"), QStringLiteral("--json")});
        QCOMPARE(q.exitCode, 0);
        const auto j = QJsonDocument::fromJson(q.out).object();
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("REJECT"));
        QCOMPARE(j.value(QStringLiteral("cause")).toString(),
                 QStringLiteral("encoding.too_few_keypoints"));
        bool otherWay = false;
        for (const auto& f : j.value(QStringLiteral("findings")).toArray()) {
            const auto o = f.toObject();
            for (const char* key : {"stage", "code", "severity", "message", "data"})
                QVERIFY2(o.contains(QLatin1String(key)), key);
            otherWay =
                otherWay ||
                o.value(QStringLiteral("message")).toString().contains(QStringLiteral("other way"));
        }
        QVERIFY(otherWay);
        double flip = -1;
        for (const auto& c : j.value(QStringLiteral("counterfactuals")).toArray()) {
            const auto o = c.toObject();
            if (o.value(QStringLiteral("parameter")).toString() ==
                QStringLiteral("decision.d_min_ambiguous")) {
                QCOMPARE(o.value(QStringLiteral("decision_after")).toString(),
                         QStringLiteral("ACCEPT"));
                flip = o.value(QStringLiteral("flip_at")).toDouble();
            }
        }
        QVERIFY(flip >= 0);
        writeParams(QStringLiteral("flip.json"),
                    QByteArray(R"({"decision": {"d_min_ambiguous": )") +
                        QByteArray::number(flip, 'g', 17) + "}}");
        const auto flipped =
            srs({QStringLiteral("query"), thesisDb, sample("aloeR.jpg"), sample("aloeL.jpg"),
                 QStringLiteral("--params"), dir.filePath(QStringLiteral("flip.json")),
                 QStringLiteral("--json")});
        QCOMPARE(QJsonDocument::fromJson(flipped.out)
                     .object()
                     .value(QStringLiteral("decision"))
                     .toString(),
                 QStringLiteral("ACCEPT"));
        // the default (camera_moves_right auto) takes the frames in the other order
        const auto automatic = srs({QStringLiteral("query"), db, sample("aloeR.jpg"),
                                    sample("aloeL.jpg"), QStringLiteral("--json")});
        const auto a = QJsonDocument::fromJson(automatic.out).object();
        QCOMPARE(a.value(QStringLiteral("decision")).toString(), QStringLiteral("ACCEPT"));
        QCOMPARE(a.value(QStringLiteral("match")).toString(), QStringLiteral("aloe"));
        QVERIFY(
            QString::fromUtf8(automatic.out).contains(QStringLiteral("encoding.frames_reversed")));
        // the text report lists the findings and the cause
        const auto text =
            srs({QStringLiteral("query"), thesisDb, sample("aloeR.jpg"), sample("aloeL.jpg")});
        QVERIFY(text.out.contains("Cause: encoding.too_few_keypoints."));
        QVERIFY(text.out.contains("Counterfactuals"));
        QVERIFY(!srs({QStringLiteral("query"), db, sample("aloeL.jpg"), sample("aloeR.jpg"),
                      QStringLiteral("--quiet")})
                     .out.contains("Findings:"));
        // the calibration: stored by db calibrate, reused by the query, named in its notes;
        // the database was built with the real-photo profile, and calibrate and query take
        // it from the database without --params (issue 33: they made 0 synthetic views)
        const QString profile = QStringLiteral(SRS_SOURCE_DIR "/resources/params/real_photos.json");
        const QString calDb = dir.filePath(QStringLiteral("profile.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), calDb}).exitCode, 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), calDb, sample("aloeL.jpg"),
                      sample("aloeR.jpg"), QStringLiteral("--name"), QStringLiteral("aloe"),
                      QStringLiteral("--params"), profile})
                     .exitCode,
                 0);
        for (const char* f : {"graf1.png", "box.png"})
            QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), calDb, sample(f),
                          QStringLiteral("--name"), QLatin1String(f), QStringLiteral("--params"),
                          profile})
                         .exitCode,
                     0);
        const auto cal = srs({QStringLiteral("db"), QStringLiteral("calibrate"), calDb});
        QCOMPARE(cal.exitCode, 0);
        // 3 references of 3 places: 6 cross-place comparisons; real_photos.json asks for 2
        // synthetic views of each, made from the frames the database names
        QVERIFY2(cal.out.contains("12 comparisons (6 cross-place, 0 same-place, 6 with synthetic "
                                  "views; 0 reused)"),
                 cal.out.constData());
        QVERIFY(cal.out.contains("synthetic same-place views of its references"));
        const auto calq =
            srs({QStringLiteral("query"), calDb, sample("graf3.png"), QStringLiteral("--json")});
        QCOMPARE(calq.exitCode, 0);
        const auto c = QJsonDocument::fromJson(calq.out).object();
        QVERIFY(c.value(QStringLiteral("notes"))
                    .toArray()
                    .first()
                    .toString()
                    .contains(QStringLiteral("cross-place comparisons")));
        QCOMPARE(c.value(QStringLiteral("calibration"))
                     .toObject()
                     .value(QStringLiteral("reused"))
                     .toInt(),
                 12);  // the query makes no views: it keeps the stored ones
        QCOMPARE(c.value(QStringLiteral("match")).toString(), QStringLiteral("graf1.png"));
    }

    // Issue 17's rough edges: db add names a scene after f1, one --tag takes one tag
    // (never the image), an empty database is refused by name, usage says "srs".
    void dbAddDefaultsAndEmptyDatabase() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("e.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        const auto empty = srs({QStringLiteral("query"), db, sample("box.png")});
        QCOMPARE(empty.exitCode, 2);
        QVERIFY2(empty.err.contains("holds no scene to compare with"), empty.err.constData());
        const auto add =
            srs({QStringLiteral("db"), QStringLiteral("add"), db, QStringLiteral("--tag"),
                 QStringLiteral("plant"), sample("aloeL.jpg"), sample("aloeR.jpg")});
        QCOMPARE(add.exitCode, 0);
        QVERIFY2(add.out.contains("\"aloeL\""), add.out.constData());
        const auto show = QJsonDocument::fromJson(srs({QStringLiteral("db"), QStringLiteral("show"),
                                                       db, QStringLiteral("aloeL")})
                                                      .out)
                              .object();
        QCOMPARE(show.value(QStringLiteral("frames")).toArray().size(),
                 2);  // the image was not a tag
        QCOMPARE(show.value(QStringLiteral("tags")).toArray().size(), 1);
        QVERIFY(show.value(QStringLiteral("has_depth")).toBool());
        const auto usage = srs({QStringLiteral("query")});
        QCOMPARE(usage.exitCode, 2);
        QVERIFY2(!usage.err.contains("/app/cli/srs") && !usage.out.contains("/app/cli/srs"),
                 usage.err.constData());
    }

    // db add --manifest encodes with the manifest's own "parameters" over --params, as
    // srs evaluate does: its scene carries the hash of a plain add with those parameters
    // given as --params, and not the defaults' hash.
    void dbAddManifestAppliesTheManifestsParameters() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QByteArray own = R"({"features": {"surf_hessian_threshold": 900}})";
        QFile p(dir.filePath(QStringLiteral("p.json")));
        QVERIFY(p.open(QIODevice::WriteOnly));
        p.write(own);
        p.close();
        QFile m(dir.filePath(QStringLiteral("m.json")));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write(R"({"name": "one", "kind": "recognition", "parameters": )" + own +
                R"(, "references": [{"id": "box", "frames": [")" + sample("box.png").toUtf8() +
                R"("]}], "tests": []})");
        m.close();
        auto hashOf = [&](const QString& db, const QStringList& addArgs) {
            if (srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode != 0)
                return QString();
            const auto add =
                srs(QStringList{QStringLiteral("db"), QStringLiteral("add"), db} + addArgs);
            if (add.exitCode != 0)
                return QString::fromUtf8(add.err);
            const auto list = QJsonDocument::fromJson(
                srs({QStringLiteral("db"), QStringLiteral("list"), db, QStringLiteral("--json")})
                    .out);
            return list.array()
                .at(0)
                .toObject()
                .value(QStringLiteral("parameters_hash"))
                .toString();
        };
        const QString viaManifest = hashOf(dir.filePath(QStringLiteral("a.srsdb")),
                                           {QStringLiteral("--manifest"), m.fileName()});
        const QString viaParams =
            hashOf(dir.filePath(QStringLiteral("b.srsdb")),
                   {QStringLiteral("--params"), p.fileName(), sample("box.png")});
        const QString defaults =
            hashOf(dir.filePath(QStringLiteral("c.srsdb")), {sample("box.png")});
        QVERIFY2(viaManifest.size() == 16, qPrintable(viaManifest));
        QCOMPARE(viaManifest, viaParams);
        QVERIFY(viaManifest != defaults);
    }

    // Issue 33 part 5: a database remembers its parameters. db create --params stores
    // them; db add, query and calibrate start from them; --params applies over them; a
    // --params that changes the encoding of a database with scenes is refused naming the
    // key; the report and the JSON name the profile.
    void databaseRemembersItsParameters() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        auto write = [&](const char* name, const QByteArray& text) {
            QFile f(dir.filePath(QLatin1String(name)));
            if (f.open(QIODevice::WriteOnly))
                f.write(text);
            return f.fileName();
        };
        const QString own = write("own.json", R"({"features": {"surf_hessian_threshold": 900}})");
        const QString tweak = write("tweak.json", R"({"decision": {"d_min": 0.2}})");
        const QString other = write("other.json", R"({"features": {"working_long_side": 512}})");
        const QString db = dir.filePath(QStringLiteral("d.srsdb"));
        const auto create = srs(
            {QStringLiteral("db"), QStringLiteral("create"), db, QStringLiteral("--params"), own});
        QCOMPARE(create.exitCode, 0);
        QVERIFY2(create.out.contains("own.json"), create.out.constData());
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("box.png")}).exitCode,
                 0);
        // the scene is encoded as a plain add with --params own.json into a new database
        const QString fresh = dir.filePath(QStringLiteral("f.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), fresh}).exitCode, 0);
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), fresh,
                      QStringLiteral("--params"), own, sample("box.png")})
                     .exitCode,
                 0);
        auto hashOf = [&](const QString& d) {
            return QJsonDocument::fromJson(srs({QStringLiteral("db"), QStringLiteral("list"), d,
                                                QStringLiteral("--json")})
                                               .out)
                .array()
                .at(0)
                .toObject()
                .value(QStringLiteral("parameters_hash"))
                .toString();
        };
        QCOMPARE(hashOf(db), hashOf(fresh));
        // srs query without --params: the database's own, named
        const auto q =
            srs({QStringLiteral("query"), db, sample("box.png"), QStringLiteral("--json")});
        QVERIFY2(q.exitCode == 0, q.err.constData());
        const auto j = QJsonDocument::fromJson(q.out).object();
        QCOMPARE(j.value(QStringLiteral("parameters_profile")).toString(),
                 QStringLiteral("the database's own (own.json)"));
        const auto features = j.value(QStringLiteral("parameters"))
                                  .toObject()
                                  .value(QStringLiteral("features"))
                                  .toObject();
        QCOMPARE(features.value(QStringLiteral("surf_hessian_threshold")).toDouble(), 900.0);
        const auto text = srs({QStringLiteral("query"), db, sample("box.png")});
        QVERIFY2(text.out.contains("Parameters: the database's own (own.json)."),
                 text.out.constData());
        // --params over the database's own: a decision key is taken, the encoding kept
        const auto t = srs({QStringLiteral("query"), db, sample("box.png"),
                            QStringLiteral("--params"), tweak, QStringLiteral("--json")});
        QVERIFY2(t.exitCode == 0, t.err.constData());
        const auto tj = QJsonDocument::fromJson(t.out).object();
        QCOMPARE(tj.value(QStringLiteral("parameters_profile")).toString(),
                 QStringLiteral("the database's own (own.json), with tweak.json over them"));
        const auto tp = tj.value(QStringLiteral("parameters")).toObject();
        QCOMPARE(tp.value(QStringLiteral("decision"))
                     .toObject()
                     .value(QStringLiteral("d_min"))
                     .toDouble(),
                 0.2);
        QCOMPARE(tp.value(QStringLiteral("features"))
                     .toObject()
                     .value(QStringLiteral("surf_hessian_threshold"))
                     .toDouble(),
                 900.0);
        // another encoding: refused by query, add and calibrate, naming the key
        for (const QStringList& args :
             {QStringList{QStringLiteral("query"), db, sample("box.png")},
              QStringList{QStringLiteral("db"), QStringLiteral("add"), db, sample("left.jpg")},
              QStringList{QStringLiteral("db"), QStringLiteral("calibrate"), db}}) {
            const auto r = srs(args + QStringList{QStringLiteral("--params"), other});
            QVERIFY2(r.exitCode == 2, qPrintable(args.join(QLatin1Char(' '))));
            QVERIFY2(r.err.contains("features.working_long_side 0 -> 512"), r.err.constData());
            QVERIFY2(r.err.contains("other.json"), r.err.constData());
        }
        QCOMPARE(QJsonDocument::fromJson(srs({QStringLiteral("db"), QStringLiteral("list"), db,
                                              QStringLiteral("--json")})
                                             .out)
                     .array()
                     .size(),
                 1);
        // srs db params shows them, and --set of a decision key is kept
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("params"), db, QStringLiteral("--set"),
                      tweak})
                     .exitCode,
                 0);
        const auto shown = srs({QStringLiteral("db"), QStringLiteral("params"), db});
        QVERIFY2(shown.out.contains("own.json, with tweak.json over them"), shown.out.constData());
        QVERIFY(shown.out.contains("\"d_min\": 0.2"));
    }

    // srs db add --review (issue 17): graf3 is graf1's wall seen 30 degrees further round,
    // so the review must say it matches graf1, in the database or earlier in the same
    // import; --skip-matching leaves it out, and a scene that cannot be encoded adds nothing.
    void dbAddReviewCatchesASecondViewOfAPlace() {
        if (!haveSamples())
            QSKIP("opencv-doc samples are not installed");
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("r.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        const auto first = srs({QStringLiteral("db"), QStringLiteral("add"), db,
                                sample("graf1.png"), QStringLiteral("--review")});
        QCOMPARE(first.exitCode, 0);
        QVERIFY2(first.out.contains("review: graf1: new place (nothing to compare with) -> added"),
                 first.out.constData());
        const auto second =
            srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("graf3.png"),
                 QStringLiteral("--review"), QStringLiteral("--skip-matching")});
        QCOMPARE(second.exitCode, 0);
        QVERIFY2(second.out.contains("review: graf3: matches graf1 (in the database): ACCEPT"),
                 second.out.constData());
        QVERIFY2(second.out.contains("-> left out (--skip-matching)"), second.out.constData());
        QVERIFY2(second.out.contains("added 0, left out 1"), second.out.constData());
        // one import of both: graf3 matches the import's own graf1
        QFile m(dir.filePath(QStringLiteral("m.json")));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write(R"({"name": "g", "kind": "recognition", "references": [{"id": "g1", "frames": [")" +
                sample("graf1.png").toUtf8() + R"("]}, {"id": "g3", "frames": [")" +
                sample("graf3.png").toUtf8() + R"("]}, {"id": "box", "frames": [")" +
                sample("box.png").toUtf8() + R"("]}], "tests": []})");
        m.close();
        const QString db2 = dir.filePath(QStringLiteral("r2.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db2}).exitCode, 0);
        const auto both =
            srs({QStringLiteral("db"), QStringLiteral("add"), db2, QStringLiteral("--manifest"),
                 m.fileName(), QStringLiteral("--review")});
        QCOMPARE(both.exitCode, 0);
        QVERIFY2(both.out.contains("review: g3: matches g1 (earlier in this import): ACCEPT"),
                 both.out.constData());
        QVERIFY2(both.out.contains("review: box: new place: REJECT"), both.out.constData());
        QVERIFY2(both.out.contains("added 3, left out 0"), both.out.constData());
        // nothing added when a scene cannot be encoded
        const auto bad = srs({QStringLiteral("db"), QStringLiteral("add"), db,
                              QStringLiteral("/nonexistent/x.png"), QStringLiteral("--review")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("nothing added") && bad.err.contains("/nonexistent/x.png"),
                 bad.err.constData());
        const auto list = QJsonDocument::fromJson(
            srs({QStringLiteral("db"), QStringLiteral("list"), db, QStringLiteral("--json")}).out);
        QCOMPARE(list.array().size(), 1);
        // --skip-matching alone is refused
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("add"), db, sample("box.png"),
                      QStringLiteral("--skip-matching")})
                     .exitCode,
                 2);
    }

    void badInputExitsTwoAndWritesNothing() {
        QTemporaryDir dir;
        // a damaged database is refused and left as it was
        const QString damaged = dir.filePath(QStringLiteral("damaged.srsdb"));
        {
            QFile f(damaged);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("SQLite format 3\0garbage garbage garbage", 40);
        }
        const auto r = srs({QStringLiteral("db"), QStringLiteral("list"), damaged});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("damaged.srsdb"));
        QFile f(damaged);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().size(), 40);
        // a missing or corrupt image
        const auto missing =
            srs({QStringLiteral("encode"), dir.filePath(QStringLiteral("nope.png"))});
        QCOMPARE(missing.exitCode, 2);
        QVERIFY(missing.err.contains("nope.png"));
        const QString corrupt = dir.filePath(QStringLiteral("corrupt.png"));
        {
            QFile c(corrupt);
            QVERIFY(c.open(QIODevice::WriteOnly));
            c.write("\x89PNG\r\n\x1a\nthis is not really a png");
        }
        const auto bad = srs({QStringLiteral("encode"), corrupt});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains("corrupt.png"));
        // a manifest naming an absent reference: exit 2, no output files
        const QString img = dir.filePath(QStringLiteral("x.png"));
        {
            QFile pgm(img);  // the manifest is checked before any image is read
            QVERIFY(pgm.open(QIODevice::WriteOnly));
            pgm.write("P5 4 4 255\n0123456789abcdef");
        }
        const QString manifest = dir.filePath(QStringLiteral("m.json"));
        {
            QFile m(manifest);
            QVERIFY(m.open(QIODevice::WriteOnly));
            m.write(R"({"kind": "recognition", "references": [{"id": "A", "frames": ["x.png"]}],
                        "tests": [{"id": "t", "frames": ["x.png"], "expect": "B"}]})");
        }
        const QString json = dir.filePath(QStringLiteral("out.json"));
        const auto e = srs({QStringLiteral("evaluate"), manifest, QStringLiteral("--json"), json});
        QCOMPARE(e.exitCode, 2);
        QVERIFY(e.err.contains("tests[0] (t)"));
        QVERIFY(e.err.contains("\"B\""));
        QVERIFY(!QFile::exists(json));
        // frames of different sizes
        if (haveSamples()) {
            const auto sizes =
                srs({QStringLiteral("encode"), sample("aloeL.jpg"), sample("left.jpg")});
            QCOMPARE(sizes.exitCode, 2);
            QVERIFY(sizes.err.contains("different sizes"));
        }
    }
};

QTEST_GUILESS_MAIN(CliPipelineTest)
#include "test_cli_pipeline.moc"
