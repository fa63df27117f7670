// The studio's translations (docs/translations.md): the German .qm embedded
// in the library, View ▸ Language switching the main window's visible texts
// at once and back, the choice kept in QSettings and used by a new window, and
// the executable's headless screenshot in the saved language.
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include "language.hpp"
#include "main_window.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/mat_image.hpp"
#include "stepper_view.hpp"
#include "studio_test_support.hpp"

using srs::studio::MainWindow;
using srs::test::output;

namespace {
const char* const kMainWindow = "srs::studio::MainWindow";

/// The texts a user sees first: menu titles, tab titles, a curation button,
/// a stepper label, the query button, the decision banner.
struct VisibleTexts {
    QStringList menus;
    QStringList tabs;
    QString importButton;
    QString variantLabel;
    QString queryButton;
    QString banner;
};

QLabel* labelFor(QWidget* root, const QString& buddyName) {
    for (QLabel* label : root->findChildren<QLabel*>())
        if (label->buddy() && label->buddy()->objectName() == buddyName)
            return label;
    return nullptr;
}

VisibleTexts visibleTexts(MainWindow& window) {
    VisibleTexts t;
    for (QAction* a : window.menuBar()->actions())
        t.menus << a->text();
    for (int i = 0; i < window.tabs()->count(); ++i)
        t.tabs << window.tabs()->tabText(i);
    if (auto* b = window.findChild<QPushButton*>(QStringLiteral("importImages")))
        t.importButton = b->text();
    if (auto* l = labelFor(window.stepper(), QStringLiteral("variant")))
        t.variantLabel = l->text();
    if (auto* b = window.findChild<QPushButton*>(QStringLiteral("queryButton")))
        t.queryButton = b->text();
    t.banner = window.decisionPanel()->decisionLabel()->text();
    return t;
}

/// The same texts as the installed translator gives them (the sources in English).
VisibleTexts expectedTexts() {
    VisibleTexts t;
    for (const char* menu : {"&File", "&Edit", "&View", "&Help"})
        t.menus << QCoreApplication::translate(kMainWindow, menu);
    for (const char* tab : {"Decision", "Inspector", "Query", "Stepper", "Database", "3-D"})
        t.tabs << QCoreApplication::translate(kMainWindow, tab);
    t.importButton = QCoreApplication::translate("srs::studio::CurationView", "Import images…");
    t.variantLabel = QCoreApplication::translate("srs::studio::StepperView", "variant");
    t.queryButton = QCoreApplication::translate("srs::studio::QueryView", "&Query");
    // Appendix C.1 (the window's first decision) is accepted.
    t.banner = QCoreApplication::translate("srs::widgets::DecisionPanel", "ACCEPT");
    return t;
}

void compareTexts(const VisibleTexts& seen, const VisibleTexts& expected) {
    QCOMPARE(seen.menus, expected.menus);
    QCOMPARE(seen.tabs, expected.tabs);
    QCOMPARE(seen.importButton, expected.importButton);
    QCOMPARE(seen.variantLabel, expected.variantLabel);
    QCOMPARE(seen.queryButton, expected.queryButton);
    QVERIFY2(seen.banner.startsWith(expected.banner), qPrintable(seen.banner));
}

}  // namespace

class StudioTranslationTest : public QObject {
    Q_OBJECT
    QTemporaryDir settingsDir_;

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(settingsDir_.isValid());  // QSettings of this test only
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
        QSettings().clear();
        QVERIFY(srs::studio::installLanguage(QStringLiteral("en")));
    }

    void cleanup() { (void)srs::studio::installLanguage(QStringLiteral("en")); }

    void germanIsEmbedded() {
        QVERIFY(QFile::exists(QStringLiteral(":/srs/i18n/srs_de.qm")));
        QTranslator translator;
        QVERIFY(translator.load(QStringLiteral(":/srs/i18n/srs_de.qm")));
        QVERIFY(!translator.isEmpty());
        QCOMPARE(translator.language(), QStringLiteral("de"));
        QVERIFY(!translator.translate(kMainWindow, "&File").isEmpty());
        const QStringList languages = srs::studio::availableLanguages();
        QVERIFY(languages.contains(QStringLiteral("en")));
        QVERIFY(languages.contains(QStringLiteral("de")));
        QCOMPARE(srs::studio::languageName(QStringLiteral("de")), QStringLiteral("Deutsch"));
        QVERIFY(!srs::studio::installLanguage(QStringLiteral("xx")));
        QCOMPARE(srs::studio::currentLanguage(), QStringLiteral("en"));
    }

    void switchingTheLanguageAppliesAtOnce() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        // English: the source texts.
        const VisibleTexts english = visibleTexts(window);
        compareTexts(english, expectedTexts());
        QCOMPARE(english.menus, (QStringList{QStringLiteral("&File"), QStringLiteral("&Edit"),
                                             QStringLiteral("&View"), QStringLiteral("&Help")}));
        QCOMPARE(english.tabs.front(), QStringLiteral("Decision"));
        QCOMPARE(english.importButton, QStringLiteral("Import images…"));
        QCOMPARE(english.variantLabel, QStringLiteral("variant"));

        // View ▸ Language ▸ Deutsch, triggered as a user would.
        QVERIFY(window.languageMenu() != nullptr);
        QAction* german = window.languageAction(QStringLiteral("de"));
        QVERIFY(german != nullptr);
        QVERIFY(window.languageMenu()->actions().contains(german));
        QCOMPARE(german->text(), QStringLiteral("Deutsch"));
        german->trigger();
        QCOMPARE(srs::studio::currentLanguage(), QStringLiteral("de"));
        QVERIFY(german->isChecked());
        QCOMPARE(QSettings().value(QStringLiteral("language")).toString(), QStringLiteral("de"));

        // At once (no event loop turn needed): every text is the translator's German.
        const VisibleTexts deutsch = visibleTexts(window);
        compareTexts(deutsch, expectedTexts());
        QCOMPARE(deutsch.menus.size(), english.menus.size());
        for (int i = 0; i < english.menus.size(); ++i)
            QVERIFY2(deutsch.menus[i] != english.menus[i], qPrintable(deutsch.menus[i]));
        for (int i = 0; i < english.tabs.size(); ++i)
            if (english.tabs[i] != QLatin1String("3-D"))  // the same in German
                QVERIFY2(deutsch.tabs[i] != english.tabs[i], qPrintable(deutsch.tabs[i]));
        QVERIFY(deutsch.importButton != english.importButton);
        QVERIFY(deutsch.variantLabel != english.variantLabel);
        QVERIFY(deutsch.queryButton != english.queryButton);
        QVERIFY(!deutsch.banner.startsWith(QLatin1String("ACCEPT")));
        QVERIFY(window.windowTitle().contains(QStringLiteral("srs-studio")));
        QVERIFY(window.windowTitle() !=
                QStringLiteral("srs-studio — Scene Recognition Strategy workbench"));
        // the demo chooser and a menu entry
        auto* chooser = window.findChild<QComboBox*>(QStringLiteral("demoChooser"));
        QVERIFY(chooser != nullptr);
        QCOMPARE(chooser->itemText(0),
                 QCoreApplication::translate(kMainWindow, "Appendix C.1 — positive (Nat2_14)"));
        QVERIFY(!chooser->itemText(0).startsWith(QLatin1String("Appendix")));
        auto* undo = window.findChild<QAction*>(QStringLiteral("undoAction"));
        QVERIFY(undo != nullptr);
        QCOMPARE(undo->text(), QCoreApplication::translate(kMainWindow, "&Undo"));

        // The translated main window, headless.
        QCoreApplication::processEvents();
        const QImage shot = window.grab().toImage();
        QVERIFY(shot.save(output(QStringLiteral("studio_main_de.png"))));
        QVERIFY(srs::widgets::hasContent(shot));

        // And back to English.
        QAction* englishAction = window.languageAction(QStringLiteral("en"));
        QVERIFY(englishAction != nullptr);
        englishAction->trigger();
        QCOMPARE(srs::studio::currentLanguage(), QStringLiteral("en"));
        QVERIFY(englishAction->isChecked());
        QVERIFY(!german->isChecked());
        const VisibleTexts again = visibleTexts(window);
        compareTexts(again, expectedTexts());
        QCOMPARE(again.menus, english.menus);
        QCOMPARE(again.tabs, english.tabs);
        QCOMPARE(again.importButton, english.importButton);
        QCOMPARE(again.variantLabel, english.variantLabel);
        QCOMPARE(again.queryButton, english.queryButton);
        QCOMPARE(again.banner, english.banner);
        QCOMPARE(window.windowTitle(),
                 QStringLiteral("srs-studio — Scene Recognition Strategy workbench"));
        QCOMPARE(QSettings().value(QStringLiteral("language")).toString(), QStringLiteral("en"));
    }

    void aNewWindowUsesTheSavedLanguage() {
        {
            MainWindow window;
            QVERIFY(window.setLanguage(QStringLiteral("de")));
        }
        // what main() does before it creates the window
        QVERIFY(srs::studio::installLanguage(QStringLiteral("en")));
        QCOMPARE(srs::studio::savedLanguage(), QStringLiteral("de"));
        QVERIFY(srs::studio::installLanguage(srs::studio::savedLanguage()));
        MainWindow restarted;
        restarted.show();
        QVERIFY(QTest::qWaitForWindowExposed(&restarted));
        QVERIFY(restarted.languageAction(QStringLiteral("de"))->isChecked());
        const VisibleTexts texts = visibleTexts(restarted);
        compareTexts(texts, expectedTexts());
        QCOMPARE(texts.menus.front(), QCoreApplication::translate(kMainWindow, "&File"));
        QVERIFY(texts.menus.front() != QLatin1String("&File"));

        // "system" is a choice of its own and resolves to a language the studio has
        QVERIFY(restarted.setLanguage(QStringLiteral("system")));
        QCOMPARE(srs::studio::savedLanguage(), QStringLiteral("system"));
        QVERIFY(srs::studio::availableLanguages().contains(srs::studio::currentLanguage()));
        QVERIFY(restarted.languageAction(QStringLiteral("system"))->isChecked());
        // an unknown code changes nothing
        const QString before = srs::studio::currentLanguage();
        restarted.setHeadless(true);
        QVERIFY(!restarted.setLanguage(QStringLiteral("xx")));
        QCOMPARE(srs::studio::currentLanguage(), before);
        QCOMPARE(srs::studio::savedLanguage(), QStringLiteral("system"));
    }

    void headlessScreenshotInTheSavedLanguage() {
        // The executable reads the same QSettings file: give it its own config home.
        QTemporaryDir config;
        QVERIFY(config.isValid());
        {
            QSettings child(config.filePath(QStringLiteral("srs/srs-studio.conf")),
                            QSettings::IniFormat);
            child.setValue(QStringLiteral("language"), QStringLiteral("de"));
        }
        auto run = [&](const QStringList& extra, const QString& out) {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("XDG_CONFIG_HOME"), config.path());
            p.setProcessEnvironment(env);
            QFile::remove(out);
            p.start(QStringLiteral(SRS_STUDIO_PATH),
                    QStringList{QStringLiteral("--demo"), QStringLiteral("c2"),
                                QStringLiteral("--screenshot"), out} +
                        extra);
            if (!p.waitForFinished(60000))
                return QImage();
            if (p.exitCode() != 0)
                qWarning("%s", p.readAllStandardError().constData());
            return p.exitCode() == 0 ? QImage(out) : QImage();
        };
        const QImage german = run({}, output(QStringLiteral("studio_c2_de.png")));
        QVERIFY(!german.isNull());
        QVERIFY(srs::widgets::hasContent(german));
        const QImage english = run({QStringLiteral("--language"), QStringLiteral("en")},
                                   output(QStringLiteral("studio_c2_en.png")));
        QVERIFY(!english.isNull());
        QVERIFY(german != english);  // same decision, other words
        // the saved choice is untouched by --language
        QCOMPARE(
            QSettings(config.filePath(QStringLiteral("srs/srs-studio.conf")), QSettings::IniFormat)
                .value(QStringLiteral("language"))
                .toString(),
            QStringLiteral("de"));
        // an unknown language is named, exit 2
        QProcess bad;
        bad.start(QStringLiteral(SRS_STUDIO_PATH),
                  {QStringLiteral("--language"), QStringLiteral("xx"),
                   QStringLiteral("--screenshot"), output(QStringLiteral("studio_xx.png"))});
        QVERIFY(bad.waitForFinished(60000));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(bad.readAllStandardError().contains("\"xx\""));
    }
};

QTEST_MAIN(StudioTranslationTest)
#include "test_studio_translation.moc"
