// The `srs` command line, run as a user runs it (QProcess): the Appendix C
// decisions as JSON, the report, and bad input with exit code 2.
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.hpp"

namespace {

using Run = CliRun;
Run srs(const QStringList& args) {
    return runSrs(args);
}

QString demo(const char* name) {
    return QStringLiteral(SRS_SOURCE_DIR "/resources/demo/") + QLatin1String(name);
}

QString writeFile(QTemporaryDir& dir, const QString& name, const QByteArray& content) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(content);
    return path;
}

}  // namespace

class CliTest : public QObject {
    Q_OBJECT
  private slots:
    void helpDescribesEverything() {
        const auto top = srs(QStringList{QStringLiteral("--help")});
        QCOMPARE(top.exitCode, 0);
        QVERIFY(top.out.contains("decide"));
        QVERIFY(top.out.contains("params"));
        const auto decide = srs({QStringLiteral("decide"), QStringLiteral("--help")});
        QCOMPARE(decide.exitCode, 0);
        for (const char* word : {"--params", "--variant", "--json", "Srho_x", "Gc"})
            QVERIFY2(decide.out.contains(word), word);
    }

    void appendixC2AsJson() {
        const auto r =
            srs({QStringLiteral("decide"), demo("appendix_c2.csv"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const auto j = QJsonDocument::fromJson(r.out).object();
        const QJsonArray xi = j.value(QStringLiteral("xi")).toArray();
        const double expected[7] = {12.0, 0.57, 0.31, 0.60, 0.39, 0.25, 0.58};  // thesis App. C.2
        QCOMPARE(xi.size(), 7);
        for (int i = 0; i < 7; ++i)
            QVERIFY(std::abs(xi[i].toDouble() - expected[i]) < 1e-9);
        QVERIFY(std::abs(j.value(QStringLiteral("D_t")).toDouble() - 0.054) < 0.0005);
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("REJECT"));
        QVERIFY(j.value(QStringLiteral("match")).isNull());
        QCOMPARE(j.value(QStringLiteral("delta")).toArray().size(), 2);
        QCOMPARE(j.value(QStringLiteral("ambiguous")).toBool(), false);
        QVERIFY(j.value(QStringLiteral("explanation")).toString().contains(QStringLiteral("D_t")));
        QVERIFY(
            j.value(QStringLiteral("parameters")).toObject().contains(QStringLiteral("decision")));
        QCOMPARE(j.value(QStringLiteral("pi")).toArray().size(), 2);
    }

    // One --json convention (issue 17): no value or "-" puts only the JSON on stdout; a
    // file gets the JSON and stdout keeps the report. Appendix C.2's D_t is 0.054 (thesis).
    void jsonGoesToStdoutOrAFile() {
        const auto dash = srs({QStringLiteral("decide"), demo("appendix_c2.csv"),
                               QStringLiteral("--json"), QStringLiteral("-")});
        QCOMPARE(dash.exitCode, 0);
        QJsonParseError error{};
        const auto j = QJsonDocument::fromJson(dash.out, &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, dash.out.constData());
        QVERIFY(std::abs(j.value(QStringLiteral("D_t")).toDouble() - 0.054) < 0.0005);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("c2.json"));
        const auto toFile = srs(
            {QStringLiteral("decide"), demo("appendix_c2.csv"), QStringLiteral("--json"), file});
        QCOMPARE(toFile.exitCode, 0);
        QVERIFY2(toFile.out.contains("REJECT") && toFile.out.contains("json: " + file.toUtf8()),
                 toFile.out.constData());
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto fromFile = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(fromFile.value(QStringLiteral("D_t")).toDouble(),
                 j.value(QStringLiteral("D_t")).toDouble());
        // every command that writes JSON takes the same option
        for (const QStringList& command :
             {QStringList{QStringLiteral("query")}, QStringList{QStringLiteral("encode")},
              QStringList{QStringLiteral("evaluate")}, QStringList{QStringLiteral("features")},
              QStringList{QStringLiteral("db"), QStringLiteral("list")},
              QStringList{QStringLiteral("db"), QStringLiteral("calibrate")}}) {
            const auto help = srs(command + QStringList{QStringLiteral("--help")});
            QVERIFY2(help.out.contains("--json [TEXT]") || help.out.contains("--json TEXT"),
                     qPrintable(command.join(' ') + ": " + QString::fromUtf8(help.out)));
            QVERIFY2(help.out.contains("on stdout") || help.out.contains("to stdout"),
                     qPrintable(command.join(' ')));
        }
    }

    void appendixC1AcceptsAtDtOfPoint40() {
        const auto r =
            srs({QStringLiteral("decide"), demo("appendix_c1.csv"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const auto j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("ACCEPT"));
        QVERIFY(std::abs(j.value(QStringLiteral("D_t")).toDouble() - 0.40) < 0.005);
        QCOMPARE(j.value(QStringLiteral("match")).toString(), QStringLiteral("Nat2_14-ref19"));
    }

    void appendixC3Ambiguous() {
        auto r =
            srs({QStringLiteral("decide"), demo("appendix_c31.csv"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        auto j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j.value(QStringLiteral("ambiguous")).toBool(), true);
        QCOMPARE(j.value(QStringLiteral("D_min")).toDouble(), 0.05);
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("REJECT"));
        r = srs({QStringLiteral("decide"), demo("appendix_c32.csv"), QStringLiteral("--params"),
                 demo("appendix_c32.params.json"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j.value(QStringLiteral("D_min")).toDouble(), 0.03);
        QCOMPARE(j.value(QStringLiteral("decision")).toString(), QStringLiteral("ACCEPT"));
    }

    void humanReport() {
        const auto r = srs({QStringLiteral("decide"), demo("appendix_c2.csv")});
        QCOMPARE(r.exitCode, 0);
        const QString text = QString::fromUtf8(r.out);
        QVERIFY(text.contains(QStringLiteral("Ξ_s: [12.0 0.57 0.31 0.60 0.39 0.25 0.58]")));
        QVERIFY(text.contains(QStringLiteral("D_t: 0.054")));
        QVERIFY(text.contains(QStringLiteral("decision: REJECT")));
        QVERIFY(text.contains(QStringLiteral("Why:")));
        QVERIFY(text.contains(QStringLiteral("\"decision\"")));  // the parameters are recorded
    }

    void variants() {
        const auto r =
            srs({QStringLiteral("decide"), demo("appendix_c2.csv"), QStringLiteral("--variant"),
                 QStringLiteral("simp10"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        // SimpSRS@10%: N%cand = 12 > 10 -> ACCEPT (the rank correlations are ignored)
        QCOMPARE(
            QJsonDocument::fromJson(r.out).object().value(QStringLiteral("decision")).toString(),
            QStringLiteral("ACCEPT"));
        const auto bad = srs({QStringLiteral("decide"), demo("appendix_c2.csv"),
                              QStringLiteral("--variant"), QStringLiteral("dis_hue")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains("srs evaluate"));
    }

    void badInputExitsTwoNamingTheProblem() {
        QTemporaryDir dir;
        const QByteArray header = "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\n";
        struct Case {
            QString file;
            QByteArray expected;
        };
        const QList<Case> cases = {
            {dir.filePath(QStringLiteral("missing.csv")), "missing.csv"},
            {writeFile(dir, QStringLiteral("header.csv"), "id,N,x\n1,2,3\n"), "header.csv:1"},
            {writeFile(dir, QStringLiteral("word.csv"), header + "r,40,1,one,1,1,1,1\n"),
             "word.csv:2:4"},
            {writeFile(dir, QStringLiteral("nan.csv"), header + "r,40,1,1,1,nan,1,1\n"),
             "nan.csv:2:6"},
            {writeFile(dir, QStringLiteral("empty.csv"), header), "no rows"},
            {writeFile(dir, QStringLiteral("zero.csv"), ""), "zero.csv:1"},
            {writeFile(dir, QStringLiteral("short.csv"), header + "r,40,1\n"), "short.csv:2"},
        };
        for (const auto& c : cases) {
            const auto r = srs({QStringLiteral("decide"), c.file});
            QVERIFY2(r.exitCode == 2, qPrintable(c.file));
            QVERIFY2(r.err.contains(c.expected), r.err.constData());
            QVERIFY(r.out.isEmpty());
        }
        const QString params =
            writeFile(dir, QStringLiteral("p.json"), R"({"decision": {"d_min": 7}})");
        const auto r = srs({QStringLiteral("decide"), demo("appendix_c2.csv"),
                            QStringLiteral("--params"), params});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("decision.d_min"));
        QVERIFY(r.err.contains("[0, 1]"));
    }

    // Issue 19: options out of range and unknown commands are refused, named.
    void badOptionsAndCommandsAreNamed() {
        struct Case {
            QStringList args;
            QByteArray expected;
        };
        const QList<Case> cases = {
            {{QStringLiteral("frobnicate")},
             "unknown command \"frobnicate\"; the commands are db, decide"},
            {{}, "no command given"},
            {{QStringLiteral("evaluate"), QStringLiteral("m.json"), QStringLiteral("--iterations"),
              QStringLiteral("0")},
             "--iterations: Value 0 not in range 1 to 100000"},
            {{QStringLiteral("evaluate"), QStringLiteral("m.json"), QStringLiteral("--iterations"),
              QStringLiteral("-5")},
             "--iterations"},
            {{QStringLiteral("evaluate"), QStringLiteral("m.json"), QStringLiteral("--threads"),
              QStringLiteral("-3")},
             "--threads"},
            {{QStringLiteral("query"), QStringLiteral("d"), QStringLiteral("f"),
              QStringLiteral("--seed"), QStringLiteral("-1")},
             "a seed is a non-negative integer, not \"-1\""},
            {{QStringLiteral("repeatability"), QStringLiteral("m.json"),
              QStringLiteral("--surf-threshold"), QStringLiteral("nan")},
             "--surf-threshold must be a number in [0, 1e12], not \"nan\""},
            {{QStringLiteral("features"), QString()}, "an empty path is not an image"},
            {{QStringLiteral("query"), QStringLiteral("refs.srsdb"), QStringLiteral("graf3.png"),
              QStringLiteral("--variant"), QStringLiteral("no_roi")},
             "variant no_roi encodes the test without ROIs, but the references of refs.srsdb are "
             "encoded with them"},
        };
        for (const auto& c : cases) {
            const auto r = srs(c.args);
            QVERIFY2(r.exitCode == 2, qPrintable(c.args.join(QLatin1Char(' '))));
            QVERIFY2(r.err.contains(c.expected), r.err.constData());
            QVERIFY2(!r.err.contains("internal"), r.err.constData());
        }
    }

    // Issue 19: a device as input and a file where an output folder goes are named, never
    // an endless read or "internal error: filesystem error".
    void specialInputsAndOutputFoldersAreNamed() {
        QTemporaryDir dir;
        const QString plain = writeFile(dir, QStringLiteral("plain.txt"), "not a folder");
        const QString db = dir.filePath(QStringLiteral("e.srsdb"));
        QCOMPARE(srs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        const QString image = QStringLiteral(SRS_OPENCV_SAMPLES) + QStringLiteral("/graf1.png");
        struct Case {
            QStringList args;
            QByteArray expected;
        };
        const QList<Case> cases = {
            {{QStringLiteral("decide"), QStringLiteral("/dev/zero")},
             "/dev/zero: not a regular file"},
            {{QStringLiteral("db"), QStringLiteral("export"), db, plain},
             "plain.txt: exists and is not a folder"},
            {{QStringLiteral("encode"), image, QStringLiteral("-o"),
              dir.filePath(QStringLiteral("g.srsc")), QStringLiteral("--dump"), plain},
             "plain.txt: exists and is not a folder"},
        };
        for (const auto& c : cases) {
            if (c.args.contains(image) && !QFileInfo::exists(image))
                continue;  // opencv-doc not installed
            const auto r = srs(c.args);
            QVERIFY2(r.exitCode == 2, qPrintable(c.args.join(QLatin1Char(' '))));
            QVERIFY2(r.err.contains(c.expected), r.err.constData());
            QVERIFY2(!r.err.contains("internal"), r.err.constData());
        }
    }

    void paramsCommand() {
        const auto r = srs({QStringLiteral("params")});
        QCOMPARE(r.exitCode, 0);
        const auto j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j.value(QStringLiteral("decision"))
                     .toObject()
                     .value(QStringLiteral("t_percent"))
                     .toDouble(),
                 10.0);
        const auto list = srs({QStringLiteral("params"), QStringLiteral("--list")});
        QVERIFY(list.out.contains("decision.d_min_ambiguous"));
    }
};

QTEST_GUILESS_MAIN(CliTest)
#include "test_cli.moc"
