// MainWindow's menus (File, Edit, View, Help, Language) and File ▸ Recent; the rest of the
// window is in main_window.cpp, the headless preparation of a view in main_window_prepare.cpp.
#include "main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTabWidget>
#include <QUndoStack>

#include "curation_view.hpp"
#include "demo_database.hpp"
#include "language.hpp"
#include "srs/widgets/file_dialogs.hpp"

namespace srs::studio {

void MainWindow::buildMenus() {
    buildFileMenu();
    buildEditMenu();
    buildViewMenu();
    buildHelpMenu();
}

void MainWindow::buildFileMenu() {
    auto* file = textMenu(menuBar(), QT_TR_NOOP("&File"));
    auto* open = textAction(file, QT_TR_NOOP("&Open Π_s table…"));
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = srs::widgets::openFileName(this, tr("Open Π_s table"), {},
                                                        tr("CSV tables (*.csv);;All files (*)"));
        if (!path.isEmpty())
            openTable(path);
    });
    auto* newDb = textAction(file, QT_TR_NOOP("&New database…"));
    newDb->setShortcut(QKeySequence::New);
    connect(newDb, &QAction::triggered, this, [this] {
        const QString path = srs::widgets::newDatabaseFileName(
            this, tr("New reference database"), {}, tr("Reference databases (*.srsdb)"));
        if (!path.isEmpty())
            createDatabase(path);
    });
    auto* openDb = textAction(file, QT_TR_NOOP("Open &database…"));
    openDb->setObjectName(QStringLiteral("openDatabaseAction"));
    openDb->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    connect(openDb, &QAction::triggered, this, [this] {
        const QString path = srs::widgets::openFileName(
            this, tr("Open reference database"),
            QSettings().value(QStringLiteral("recent/database")).toString(),
            tr("Reference databases (*.srsdb);;All files (*)"));
        if (!path.isEmpty())
            openDatabase(path);
    });
    auto* reopenDb = textAction(file, QT_TR_NOOP("Reopen data&base"));
    reopenDb->setObjectName(QStringLiteral("reopenDatabaseAction"));
    connect(reopenDb, &QAction::triggered, this, [this] { (void)reopenDatabase(); });
    auto* inspectFiles = textAction(file, QT_TR_NOOP("&Inspect image(s)…"));
    inspectFiles->setObjectName(QStringLiteral("inspectImagesAction"));
    inspectFiles->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    connect(inspectFiles, &QAction::triggered, this, [this] {
        const QStringList files = srs::widgets::openFileNames(
            this, tr("Inspect a test scene: one frame, or f1 and f2 of a sideways pair"), {},
            tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.ppm);;All files (*)"));
        if (!files.isEmpty())
            (void)inspectImages(files);
    });
    auto* demoDb = textAction(file, QT_TR_NOOP("Open d&emo database"));
    connect(demoDb, &QAction::triggered, this, [this] { openDemoDatabase(); });
    auto* tests = textAction(file, QT_TR_NOOP("Open &test set…"));
    tests->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    connect(tests, &QAction::triggered, this, [this] {
        const QString path =
            srs::widgets::openFileName(this, tr("Open test set (recognition manifest)"),
                                       QSettings().value(QStringLiteral("recent/tests")).toString(),
                                       tr("Manifests (*.json);;All files (*)"));
        if (!path.isEmpty())
            openTestSet(path);
    });
    auto* demoTests = textAction(file, QT_TR_NOOP("Open demo test &set"));
    connect(demoTests, &QAction::triggered, this, [this] {
        if (database_)
            openTestSet(demoManifestPath(database_->path));
    });
    recentMenu_ = textMenu(file, QT_TR_NOOP("&Recent"));
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));
    rebuildRecentMenu();
    file->addSeparator();
    auto* quit = textAction(file, QT_TR_NOOP("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, qApp, &QApplication::quit);
}

void MainWindow::buildEditMenu() {
    auto* edit = textMenu(menuBar(), QT_TR_NOOP("&Edit"));
    auto* undo = textAction(edit, QT_TR_NOOP("&Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence::Undo);
    connect(undo, &QAction::triggered, this, [this] {
        if (auto* stack = curation_->undoStack())
            stack->undo();
    });
    auto* redo = textAction(edit, QT_TR_NOOP("&Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcut(QKeySequence::Redo);
    connect(redo, &QAction::triggered, this, [this] {
        if (auto* stack = curation_->undoStack())
            stack->redo();
    });
    connect(edit, &QMenu::aboutToShow, this, [this, undo, redo] {
        auto* stack = curation_->undoStack();
        undo->setEnabled(stack && stack->canUndo());
        redo->setEnabled(stack && stack->canRedo());
        undo->setText(stack && stack->canUndo() ? tr("&Undo %1").arg(stack->undoText())
                                                : tr("&Undo"));
        redo->setText(stack && stack->canRedo() ? tr("&Redo %1").arg(stack->redoText())
                                                : tr("&Redo"));
    });
}

void MainWindow::buildViewMenu() {
    auto* view = textMenu(menuBar(), QT_TR_NOOP("&View"));
    auto* decision = textAction(view, QT_TR_NOOP("&Decision"));
    connect(decision, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(DecisionTab); });
    auto* log = textAction(view, QT_TR_NOOP("&Log"));
    log->setObjectName(QStringLiteral("logAction"));
    log->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    connect(log, &QAction::triggered, this,
            [this] { logDock_->setVisible(!logDock_->isVisible()); });
    auto* inspector = textAction(view, QT_TR_NOOP("&Inspector"));
    inspector->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
    connect(inspector, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(InspectorTab); });
    auto* query = textAction(view, QT_TR_NOOP("&Query"));
    query->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
    connect(query, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(QueryTab); });
    auto* stepper = textAction(view, QT_TR_NOOP("&Stepper"));
    stepper->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_3));
    connect(stepper, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(StepperTab); });
    auto* curation = textAction(view, QT_TR_NOOP("Data&base"));
    curation->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_4));
    connect(curation, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(CurationTab); });
    auto* cloud = textAction(view, QT_TR_NOOP("&3-D Scene matrices"));
    cloud->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_5));
    connect(cloud, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(Scene3dTab); });
    view->addSeparator();
    buildLanguageMenu(textMenu(view, QT_TR_NOOP("&Language")));
}

void MainWindow::buildHelpMenu() {
    auto* help = textMenu(menuBar(), QT_TR_NOOP("&Help"));
    auto* guide = textAction(help, QT_TR_NOOP("&Guide"));
    guide->setObjectName(QStringLiteral("guideAction"));
    guide->setShortcut(QKeySequence::HelpContents);
    connect(guide, &QAction::triggered, this, &MainWindow::showGuide);
    auto* about = textAction(help, QT_TR_NOOP("&About srs-studio"));
    connect(about, &QAction::triggered, this, &MainWindow::showAbout);
    connect(textAction(help, QT_TR_NOOP("About &Qt")), &QAction::triggered, qApp,
            &QApplication::aboutQt);
}

QAction* MainWindow::textAction(QMenu* menu, const char* text) {
    auto* action = menu->addAction(tr(text));
    texts_.push_back({action, text});
    return action;
}

QMenu* MainWindow::textMenu(QWidget* parent, const char* title) {
    QMenu* menu = nullptr;
    if (auto* bar = qobject_cast<QMenuBar*>(parent))
        menu = bar->addMenu(tr(title));
    else
        menu = qobject_cast<QMenu*>(parent)->addMenu(tr(title));
    texts_.push_back({menu->menuAction(), title});
    return menu;
}

void MainWindow::buildLanguageMenu(QMenu* menu) {
    languageMenu_ = menu;
    languageMenu_->setObjectName(QStringLiteral("languageMenu"));
    languageGroup_ = new QActionGroup(this);
    languageGroup_->setExclusive(true);
    QStringList codes{QStringLiteral("system")};
    codes << availableLanguages();
    for (const QString& code : codes) {
        auto* action = menu->addAction(languageName(code));
        action->setObjectName(QStringLiteral("language_") + code);
        action->setData(code);
        action->setCheckable(true);
        languageGroup_->addAction(action);
        connect(action, &QAction::triggered, this, [this, code] { (void)setLanguage(code); });
        if (code == QLatin1String("system"))
            menu->addSeparator();
    }
    checkLanguageAction(savedLanguage());
}

void MainWindow::checkLanguageAction(const QString& code) {
    for (QAction* action : languageGroup_->actions())
        action->setChecked(action->data().toString() == code);
}

bool MainWindow::setLanguage(const QString& code) {
    if (!installLanguage(code)) {
        checkLanguageAction(savedLanguage());
        reportError(tr("The language \"%1\" is not available (%2)")
                        .arg(code, availableLanguages().join(QStringLiteral(", "))),
                    isVisible() && !headless_);
        return false;
    }
    saveLanguage(code);
    checkLanguageAction(code);
    return true;
}

QAction* MainWindow::languageAction(const QString& code) const {
    for (QAction* action : languageGroup_->actions())
        if (action->data().toString() == code)
            return action;
    return nullptr;
}

void MainWindow::rebuildRecentMenu() {
    if (!recentMenu_)
        return;
    recentMenu_->clear();
    const QStringList entries = QSettings().value(QStringLiteral("recent/files")).toStringList();
    int n = 0;
    for (const QString& entry : entries) {
        const int colon = int(entry.indexOf(QLatin1Char(':')));
        if (colon < 0)
            continue;
        const QString kind = entry.left(colon);
        const QString path = entry.mid(colon + 1);
        const QString label =
            kind == QLatin1String("tests") ? tr("&%1 %2 (test set)") : tr("&%1 %2 (database)");
        auto* action = recentMenu_->addAction(label.arg(++n).arg(QFileInfo(path).fileName()));
        action->setToolTip(path);
        action->setData(entry);
        connect(action, &QAction::triggered, this, [this, entry] { openRecent(entry); });
    }
    if (n == 0)
        recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    else {
        recentMenu_->addSeparator();
        connect(recentMenu_->addAction(tr("&Clear the list")), &QAction::triggered, this, [this] {
            QSettings().remove(QStringLiteral("recent/files"));
            rebuildRecentMenu();
        });
    }
}

bool MainWindow::openRecent(const QString& entry) {
    const int colon = int(entry.indexOf(QLatin1Char(':')));
    const QString kind = entry.left(colon);
    const QString path = entry.mid(colon + 1);
    const bool interactive = isVisible() && !headless_;
    if (kind == QLatin1String("database"))
        return openDatabase(path, interactive);
    if (kind == QLatin1String("tests"))
        return openTestSet(path, interactive);
    return false;
}

}  // namespace srs::studio
