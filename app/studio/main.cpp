// srs-studio: the desktop workbench of the Scene Recognition Strategy.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "main_window.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("srs-studio"));
    QApplication::setOrganizationName(QStringLiteral("srs"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("The Scene Recognition Strategy workbench"));
    parser.addHelpOption();
    const QCommandLineOption demo(QStringLiteral("demo"),
                                  QStringLiteral("Show a built-in decision: c1, c2, c31, c32."),
                                  QStringLiteral("case"), QStringLiteral("c1"));
    const QCommandLineOption table(QStringLiteral("table"),
                                   QStringLiteral("Decide a Π_s table (CSV)."),
                                   QStringLiteral("file"));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral("Render the window to a PNG and exit (works headless)."),
        QStringLiteral("file"));
    parser.addOption(demo);
    parser.addOption(table);
    parser.addOption(screenshot);
    parser.process(app);

    srs::studio::MainWindow window;
    if (parser.isSet(demo) && !window.showDemo(parser.value(demo))) {
        std::fprintf(stderr, "srs-studio: unknown demo \"%s\" (c1, c2, c31, c32)\n",
                     qPrintable(parser.value(demo)));
        return 2;
    }
    const bool headless = parser.isSet(screenshot);
    if (parser.isSet(table) && !window.openTable(parser.value(table), !headless)) {
        std::fprintf(stderr, "srs-studio: %s\n", qPrintable(window.lastError()));
        if (headless) return 2;
    }
    if (headless) {
        window.show();
        QApplication::processEvents();
        const QString path = parser.value(screenshot);
        if (!window.grab().save(path)) {
            std::fprintf(stderr, "srs-studio: cannot write %s\n", qPrintable(path));
            return 2;
        }
        return 0;
    }
    window.show();
    return app.exec();
}
