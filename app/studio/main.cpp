// srs-studio: the desktop workbench of the Scene Recognition Strategy.
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QImage>
#include <QTimer>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string_view>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "curation_view.hpp"
#include "language.hpp"
#include "main_window.hpp"
#include "srs/widgets/scene_cloud_view.hpp"

namespace {

/// Without a display Qt's default platform aborts ("could not connect to display")
/// before the command line is read. What needs no window (--help, --version) or
/// renders off screen (--screenshot) gets the offscreen platform; anything else is
/// refused with a message and exit code 2 instead of an abort.
/// A variable set to nothing (DISPLAY= QT_QPA_PLATFORM=) counts as unset: Qt would try
/// a platform named "" or a display named "" and abort.
bool chooseOffscreenWithoutDisplay(int argc, char** argv) {
    for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
        if (qEnvironmentVariableIsSet(name) && qEnvironmentVariableIsEmpty(name))
            qunsetenv(name);
    if (qEnvironmentVariableIsSet("QT_QPA_PLATFORM") || qEnvironmentVariableIsSet("DISPLAY") ||
        qEnvironmentVariableIsSet("WAYLAND_DISPLAY"))
        return true;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--help" || a == "-h" || a == "-?" || a == "--help-all" || a == "--version" ||
            a == "-v" || a == "--screenshot" || a.rfind("--screenshot=", 0) == 0) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
            return true;
        }
    }
    std::fprintf(stderr,
                 "srs-studio: no display (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are "
                 "unset): run it on a desktop, under xvfb-run, or with --screenshot FILE\n");
    return false;
}

/// The command line: what each option means, in the order --help lists them.
struct StudioOptions {
    const QCommandLineOption demo{QStringLiteral("demo"),
                                  QStringLiteral("Show a built-in decision: c1, c2, c31, c32."),
                                  QStringLiteral("case"), QStringLiteral("c1")};
    const QCommandLineOption table{QStringLiteral("table"),
                                   QStringLiteral("Decide a Π_s table (CSV)."),
                                   QStringLiteral("file")};
    const QCommandLineOption db{QStringLiteral("db"),
                                QStringLiteral("Open a reference database (.srsdb)."),
                                QStringLiteral("file")};
    const QCommandLineOption demoDb{
        QStringLiteral("demo-db"),
        QStringLiteral("Open (building it first if absent) the demo database at PATH."),
        QStringLiteral("path")};
    const QCommandLineOption tests{
        QStringLiteral("tests"),
        QStringLiteral("A test manifest for the stepper (and the query's --scene)."),
        QStringLiteral("manifest.json")};
    const QCommandLineOption scene{
        QStringLiteral("scene"),
        QStringLiteral("A reference of the database (inspector) or a test of the "
                       "manifest (query, stepper)."),
        QStringLiteral("id")};
    const QCommandLineOption view{
        QStringLiteral("view"),
        QStringLiteral("decision, inspector, query, stepper, curation or scene3d."),
        QStringLiteral("name")};
    const QCommandLineOption newDb{
        QStringLiteral("new-db"),
        QStringLiteral(
            "Create a new, empty reference database at FILE (never overwrites) and open it."),
        QStringLiteral("file")};
    const QCommandLineOption import{
        QStringLiteral("import"),
        QStringLiteral("Import into the open database, through the curation view: a folder "
                       "(with --pattern), a manifest's references (.json), or one or two images "
                       "(repeat the option). Every scene is added, one transaction each; a line "
                       "on stderr says each commit."),
        QStringLiteral("source")};
    const QCommandLineOption pattern{
        QStringLiteral("pattern"),
        QStringLiteral(
            "The folder import's naming pattern, \"f1;f2\" (default \"*_left.*;*_right.*\"; "
            "\"*.png\" alone: single frames)."),
        QStringLiteral("globs"), QStringLiteral("*_left.*;*_right.*")};
    const QCommandLineOption candidate{
        QStringLiteral("candidate"),
        QStringLiteral("With --view scene3d: a second database scene beside --scene, with the "
                       "correspondences as 3-D lines."),
        QStringLiteral("name")};
    const QCommandLineOption screenshot{
        QStringLiteral("screenshot"),
        QStringLiteral("Render the window to a PNG and exit (works headless)."),
        QStringLiteral("file")};
    const QCommandLineOption screenshotWidth{
        QStringLiteral("screenshot-width"),
        QStringLiteral("Scale the screenshot to this width in pixels (default: the window's)."),
        QStringLiteral("px")};
    const QCommandLineOption language{
        QStringLiteral("language"),
        QStringLiteral("The interface language for this run: system, %1 (default: the one chosen "
                       "in View > Language).")
            .arg(srs::studio::availableLanguages().join(QStringLiteral(", "))),
        QStringLiteral("code")};

    explicit StudioOptions(QCommandLineParser& parser) {
        for (const auto* o : {&demo, &table, &db, &demoDb, &newDb, &import, &pattern, &tests,
                              &scene, &candidate, &view, &screenshot, &screenshotWidth, &language})
            parser.addOption(*o);
    }
};

int fail(const QString& message) {
    std::fprintf(stderr, "srs-studio: %s\n", qPrintable(message));
    return 2;
}

/// --language, or the one saved in the settings; false for an unknown one (named).
bool installChosenLanguage(const QCommandLineParser& parser, const StudioOptions& o) {
    // The command line stays English (docs/translations.md); the windows speak
    // the chosen language from their first paint.
    if (parser.isSet(o.language)) {
        if (!srs::studio::installLanguage(parser.value(o.language))) {
            std::fprintf(stderr, "srs-studio: unknown language \"%s\" (system, %s)\n",
                         qPrintable(parser.value(o.language)),
                         qPrintable(srs::studio::availableLanguages().join(QStringLiteral(", "))));
            return false;
        }
    } else if (!srs::studio::installLanguage(srs::studio::savedLanguage())) {
        (void)srs::studio::installLanguage(QStringLiteral("system"));
    }
    return true;
}

/// --import through the curation view, a line on stderr per commit. Returns the exit code
/// when the process ends here (an error, or a batch import without a view), else nullopt.
std::optional<int> importFromCommandLine(srs::studio::MainWindow& window,
                                         const QCommandLineParser& parser, const StudioOptions& o,
                                         bool headless) {
    auto* curation = window.curation();
    curation->setImportPolicy(srs::studio::CurationView::ImportPolicy::AddAll);
    QObject::connect(curation, &srs::studio::CurationView::sceneCommitted,
                     [](int done, int total, const QString& name) {
                         std::fprintf(stderr, "srs-studio: import %d/%d committed %s\n", done,
                                      total, qPrintable(name));
                         std::fflush(stderr);
                     });
    const QStringList sources = parser.values(o.import);
    const QString first = sources.front();
    bool ok = false;
    if (QFileInfo(first).isDir()) {
        const QStringList globs = parser.value(o.pattern).split(QLatin1Char(';'));
        ok = curation->importFolder(first,
                                    {globs.value(0).toStdString(), globs.value(1).toStdString()});
    } else if (first.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) {
        ok = curation->importManifest(first);
    } else {
        ok = curation->importFiles(sources);
    }
    if (!ok)
        return fail(curation->lastError());
    window.showView(QStringLiteral("curation"));
    if (!window.waitUntilIdle())
        return fail(QStringLiteral("timed out importing"));
    if (!curation->lastError().isEmpty() && curation->lastCommitted().isEmpty())
        return fail(curation->lastError());
    std::fprintf(stderr, "srs-studio: imported %lld scene(s) into %s\n",
                 static_cast<long long>(curation->lastCommitted().size()),
                 qPrintable(window.database() ? window.database()->path : QString()));
    if (!headless && !parser.isSet(o.view))
        return 0;  // a batch import: done
    return std::nullopt;
}

/// --screenshot: the asked view, once its work is done, as a PNG; the exit code.
int takeScreenshot(srs::studio::MainWindow& window, const QCommandLineParser& parser,
                   const StudioOptions& o) {
    if (parser.isSet(o.view) &&
        !window.prepareView(parser.value(o.view), parser.value(o.scene), parser.value(o.tests),
                            parser.value(o.candidate)))
        return fail(window.lastError());
    if (!parser.isSet(o.view) && !window.waitUntilIdle())
        return fail(QStringLiteral("timed out"));
    QApplication::processEvents();
    const QString path = parser.value(o.screenshot);
    QImage shot = window.grab().toImage();
    const int width = parser.value(o.screenshotWidth).toInt();
    if (width > 0 && width < shot.width())
        shot = shot.scaledToWidth(width, Qt::SmoothTransformation);
    if (!shot.save(path))
        return fail(QStringLiteral("cannot write %1").arg(path));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (!chooseOffscreenWithoutDisplay(argc, argv))
        return 2;
    std::signal(SIGXFSZ, SIG_IGN);  // past ulimit -f a write fails by name, as in the CLI
#if defined(__GLIBC__)
    // Keep freed maps in the process (see app/cli/main.cpp and docs/saliency.md).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
    srs::widgets::setDefaultVtkSurfaceFormat();  // before the QApplication (docs/scene3d.md)
    // The platform's file dialogs run in this process and read files to guess their type,
    // which would drop SQLite's locks on an open database (srs/widgets/file_dialogs.hpp).
    QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("srs-studio"));
    QApplication::setOrganizationName(QStringLiteral("srs"));
    QApplication::setApplicationVersion(QStringLiteral(SRS_VERSION));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The Scene Recognition Strategy workbench. Without arguments it opens the demo "
        "database (built at first start from the opencv-doc photos)."));
    parser.addHelpOption();
    parser.addVersionOption();
    const StudioOptions o(parser);
    parser.process(app);
    if (!installChosenLanguage(parser, o))
        return 2;

    srs::studio::MainWindow window;
    if (parser.isSet(o.demo) && !window.showDemo(parser.value(o.demo)))
        return fail(
            QStringLiteral("unknown demo \"%1\" (c1, c2, c31, c32)").arg(parser.value(o.demo)));
    const bool headless = parser.isSet(o.screenshot);
    if (parser.isSet(o.table) && !window.openTable(parser.value(o.table), !headless)) {
        std::fprintf(stderr, "srs-studio: %s\n", qPrintable(window.lastError()));
        if (headless)
            return 2;
    }
    window.setHeadless(headless);
    if (headless)
        window.resize(1280, 820);
    window.show();
    if (parser.isSet(o.newDb)) {
        if (!window.createDatabase(parser.value(o.newDb), !headless) && headless)
            return fail(window.lastError());
    } else if (parser.isSet(o.db)) {
        if (!window.openDatabase(parser.value(o.db), !headless) && headless)
            return fail(window.lastError());
    } else if (parser.isSet(o.demoDb)) {
        window.openDemoDatabase(parser.value(o.demoDb));
    } else if (!headless) {
        window.openDemoDatabase();
    }
    if (parser.isSet(o.demo) || parser.isSet(o.table))
        window.showView(QStringLiteral("decision"));
    if (parser.isSet(o.import))
        if (const auto code = importFromCommandLine(window, parser, o, headless))
            return *code;
    if (headless)
        return takeScreenshot(window, parser, o);
    if (parser.isSet(o.view) && !window.showView(parser.value(o.view)))
        return fail(window.lastError());
    if (parser.isSet(o.tests))
        window.openTestSet(parser.value(o.tests));
    return app.exec();
}
