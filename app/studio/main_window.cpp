#include "main_window.hpp"

#include <QTextBrowser>

#include <QDialog>
#include <QDockWidget>

#include <algorithm>
#include <array>
#include <utility>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <iterator>

#include "curation_session.hpp"
#include "curation_view.hpp"
#include "demo_database.hpp"
#include "inspector_view.hpp"
#include "language.hpp"
#include "query_view.hpp"
#include "scene3d_view.hpp"
#include "session_log.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/version.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "stepper_view.hpp"
#include "studio_view.hpp"

// Resources compiled into a static library must be registered explicitly.
static void initialiseStudioResources() {
    Q_INIT_RESOURCE(srs);
}

namespace srs::studio {

namespace {
struct DemoCase {
    const char* key;
    const char* title;
    const char* csv;
    const char* params;
};
const DemoCase kDemos[] = {
    {"c1", QT_TRANSLATE_NOOP("srs::studio::MainWindow", "Appendix C.1 — positive (Nat2_14)"),
     ":/srs/demo/appendix_c1.csv", nullptr},
    {"c2", QT_TRANSLATE_NOOP("srs::studio::MainWindow", "Appendix C.2 — negative (Nat2_66a)"),
     ":/srs/demo/appendix_c2.csv", nullptr},
    {"c31",
     QT_TRANSLATE_NOOP("srs::studio::MainWindow",
                       "Appendix C.3.1 — ambiguous, rejected (Nat2_38a)"),
     ":/srs/demo/appendix_c31.csv", nullptr},
    {"c32",
     QT_TRANSLATE_NOOP("srs::studio::MainWindow",
                       "Appendix C.3.2 — ambiguous, accepted (Nat27a, D*_min = 0.03)"),
     ":/srs/demo/appendix_c32.csv", ":/srs/demo/appendix_c32.params.json"},
};

QByteArray readResource(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

/// The error of reading the database at `path`, naming it.
QString databaseError(const QString& path, const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    return message.contains(path) ? message : path + QStringLiteral(": ") + message;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      tabs_(new QTabWidget(this)),
      demoChooser_(new QComboBox(this)),
      panel_(new srs::widgets::DecisionPanel(this)),
      inspector_(new InspectorView(this)),
      query_(new QueryView(this)),
      stepper_(new StepperView(this)),
      curation_(new CurationView(this)),
      scene3d_(new Scene3dView(this)),
      status_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(this)),
      log_(new SessionLog(this)),
      logDock_(new QDockWidget(this)),
      logButton_(new QPushButton(this)) {
    initialiseStudioResources();
    setWindowIcon(QIcon(QStringLiteral(":/srs/icons/srs.svg")));
    resize(1100, 760);
    auto* decisionPage = new QWidget(this);
    auto* layout = new QVBoxLayout(decisionPage);
    auto* chooserRow = new QHBoxLayout;
    demoLabel_ = new QLabel(decisionPage);
    chooserRow->addWidget(demoLabel_);
    for (const auto& d : kDemos)
        demoChooser_->addItem(QString(), QString::fromLatin1(d.key));
    demoChooser_->setObjectName(QStringLiteral("demoChooser"));
    chooserRow->addWidget(demoChooser_, 1);
    layout->addLayout(chooserRow);
    layout->addWidget(panel_, 1);
    tabs_->addTab(decisionPage, QString());
    tabs_->addTab(inspector_, QString());
    tabs_->addTab(query_, QString());
    tabs_->addTab(stepper_, QString());
    tabs_->addTab(curation_, QString());
    tabs_->addTab(scene3d_, QString());
    tabs_->setObjectName(QStringLiteral("mainTabs"));
    setCentralWidget(tabs_);
    status_->setObjectName(QStringLiteral("statusLabel"));
    prepareProgress(progress_, cancel_, QStringLiteral("main"));
    demoJob_.attach(progress_, cancel_);  // Cancel stops the demo build at its next scene
    connect(&demoJob_, &StudioJob::progress, this,
            [this](int done, int total, const QString& name) {
                if (done < total)
                    setStatus(tr("Building the demo database: encoding %1…").arg(name));
            });
    connect(&demoJob_, &StudioJob::failed, this,
            [this](const QString& message) { reportError(message, isVisible() && !headless_); });
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    buildLog();
    for (StudioView* view : views())
        connectView(view);
    connect(curation_, &CurationView::databaseChanged, this, [this] { (void)reloadDatabase(); });
    buildMenus();
    retranslate();
    {
        const QSettings settings;
        restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    }
    connect(demoChooser_, &QComboBox::currentIndexChanged, this,
            [this](int i) { (void)showDemo(demoChooser_->itemData(i).toString()); });
    (void)showDemo(QStringLiteral("c1"));
}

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
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Π_s table"), {},
                                                          tr("CSV tables (*.csv);;All files (*)"));
        if (!path.isEmpty())
            openTable(path);
    });
    auto* newDb = textAction(file, QT_TR_NOOP("&New database…"));
    newDb->setShortcut(QKeySequence::New);
    connect(newDb, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("New reference database"), {},
                                                          tr("Reference databases (*.srsdb)"));
        if (!path.isEmpty())
            createDatabase(
                path.endsWith(QLatin1String(".srsdb")) ? path : path + QStringLiteral(".srsdb"));
    });
    auto* openDb = textAction(file, QT_TR_NOOP("Open &database…"));
    openDb->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    connect(openDb, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open reference database"),
            QSettings().value(QStringLiteral("recent/database")).toString(),
            tr("Reference databases (*.srsdb);;All files (*)"));
        if (!path.isEmpty())
            openDatabase(path);
    });
    auto* inspectFiles = textAction(file, QT_TR_NOOP("&Inspect image(s)…"));
    inspectFiles->setObjectName(QStringLiteral("inspectImagesAction"));
    inspectFiles->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    connect(inspectFiles, &QAction::triggered, this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(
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
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open test set (recognition manifest)"),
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

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslate() {
    setWindowTitle(titleFile_.isEmpty() ? tr("srs-studio — Scene Recognition Strategy workbench")
                                        : tr("srs-studio — %1").arg(titleFile_));
    demoLabel_->setText(tr("Demo decision:"));
    for (int i = 0; i < int(std::size(kDemos)) && i < demoChooser_->count(); ++i)
        demoChooser_->setItemText(i, tr(kDemos[i].title));
    const char* const tabTitles[] = {QT_TR_NOOP("Decision"), QT_TR_NOOP("Inspector"),
                                     QT_TR_NOOP("Query"),    QT_TR_NOOP("Stepper"),
                                     QT_TR_NOOP("Database"), QT_TR_NOOP("3-D")};
    for (int i = 0; i < int(std::size(tabTitles)) && i < tabs_->count(); ++i)
        tabs_->setTabText(i, tr(tabTitles[i]));
    cancel_->setText(tr("Cancel"));
    updateLogButton();
    for (const auto& [action, text] : texts_)
        action->setText(tr(text));
    if (languageGroup_)
        for (QAction* action : languageGroup_->actions())
            action->setText(languageName(action->data().toString()));
    rebuildRecentMenu();
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About srs-studio"),
        tr("<h3>srs-studio %1</h3><p>A workbench for the Scene Recognition Strategy of Teo Ching "
           "Lik's thesis (NUS): saliency with long edges and skyline, salient SURF keypoints in "
           "H, S and V, ordinal depth from a sideways pair, the Global Configuration "
           "Coefficient and the adaptive decision threshold.</p><p>See why a scene is accepted "
           "or rejected.</p>")
            .arg(QString::fromLatin1(srs::kVersion)));
}

void MainWindow::showGuide() {
    if (!guide_) {  // docs/studio.md, embedded (resources/srs.qrc)
        guide_ = new QDialog(this);
        guide_->setObjectName(QStringLiteral("guide"));
        guide_->setWindowTitle(tr("srs-studio guide"));
        auto* layout = new QVBoxLayout(guide_);
        auto* text = new QTextBrowser(guide_);
        text->setObjectName(QStringLiteral("guideText"));
        QFile file(QStringLiteral(":/srs/guide/studio.md"));
        if (file.open(QIODevice::ReadOnly))
            text->setMarkdown(QString::fromUtf8(file.readAll()));
        text->setOpenExternalLinks(true);
        layout->addWidget(text);
        guide_->resize(900, 700);
    }
    guide_->show();
    guide_->raise();
}

bool MainWindow::showDemo(const QString& name) {
    for (const auto& d : kDemos) {
        if (name != QLatin1String(d.key))
            continue;
        Parameters parameters;
        if (d.params != nullptr) {
            const QByteArray json = readResource(QString::fromLatin1(d.params));
            parameters = parametersFromJson(json.toStdString(), d.params);
        }
        const int index = demoChooser_->findData(name);
        if (index >= 0 && demoChooser_->currentIndex() != index) {
            const QSignalBlocker block(demoChooser_);
            demoChooser_->setCurrentIndex(index);
        }
        return decideRows(QString::fromLatin1(d.csv), readResource(QString::fromLatin1(d.csv)),
                          parameters);
    }
    return false;
}

bool MainWindow::openTable(const QString& path, bool interactive) {
    try {
        auto table = readMatchStatisticsCsv(path.toStdString());
        const Parameters parameters;
        panel_->setTrace(decideScene(std::move(table.rows), parameters.decision));
        status_->setText(tr("Decided %1").arg(path));
        lastError_.clear();
        return true;
    } catch (const srs::Error& e) {
        reportError(QString::fromStdString(e.what()), interactive);
        return false;
    }
}

bool MainWindow::decideRows(const QString& source, const QByteArray& csv,
                            const Parameters& parameters) {
    try {
        auto table = parseMatchStatisticsCsv(csv.toStdString(), source.toStdString());
        panel_->setTrace(decideScene(std::move(table.rows), parameters.decision));
        status_->setText(tr("Decided %1").arg(source));
        return true;
    } catch (const srs::Error& e) {
        reportError(QString::fromStdString(e.what()), isVisible());
        return false;
    }
}

void MainWindow::reportError(const QString& message, bool interactive) {
    lastError_ = message;
    if (!log_->entries().empty() && log_->entries().back().kind == SessionLog::Kind::Error &&
        log_->entries().back().message == message) {
        // a view's failure, logged under its name already
    } else {
        log_->add(SessionLog::Kind::Error, tr("studio"), message);
    }
    setStatus(message);
    if (!headless_)
        qWarning("srs-studio: %s", qPrintable(message));
    if (interactive)
        QMessageBox::warning(this, tr("srs-studio"), message);
}

MainWindow::~MainWindow() = default;  // the jobs cancel and wait for their workers

void MainWindow::setStatus(const QString& message) {
    status_->setText(message);
}

std::array<StudioView*, 5> MainWindow::views() const {
    return {inspector_, query_, stepper_, curation_, scene3d_};
}

void MainWindow::buildLog() {
    logDock_->setObjectName(QStringLiteral("logDock"));  // saveState keeps it by this name
    logDock_->setWidget(log_);
    logDock_->setAllowedAreas(Qt::BottomDockWidgetArea | Qt::RightDockWidgetArea);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);
    logDock_->hide();
    logButton_->setObjectName(QStringLiteral("logButton"));
    logButton_->setFlat(true);
    statusBar()->addPermanentWidget(logButton_);
    connect(logButton_, &QPushButton::clicked, this,
            [this] { logDock_->setVisible(!logDock_->isVisible()); });
    connect(log_, &SessionLog::changed, this, &MainWindow::updateLogButton);
}

void MainWindow::updateLogButton() {
    const int warnings = log_->count(SessionLog::Kind::Warning);
    const int errors = log_->count(SessionLog::Kind::Error);
    logButton_->setText(warnings + errors == 0 ? tr("Log")
                                               : tr("Log: %1 ⚠, %2 ✖").arg(warnings).arg(errors));
    logButton_->setToolTip(tr("The session's log: every warning and error of the views"));
    logDock_->setWindowTitle(tr("Log"));
}

void MainWindow::connectView(StudioView* view) {
    const auto source = [this, view] {
        const int tab = tabs_->indexOf(view);
        return tab >= 0 ? tabs_->tabText(tab).remove(QLatin1Char('&')) : tr("studio");
    };
    // the log first: a failure is logged under the view's name before viewFailed reports it
    connect(view, &StudioView::started, this,
            [this, source](const QString& m) { log_->add(SessionLog::Kind::Info, source(), m); });
    connect(view, &StudioView::finished, this,
            [this, source](const QString& m) { log_->add(SessionLog::Kind::Info, source(), m); });
    connect(view, &StudioView::warned, this, [this, source](const QString& m) {
        log_->add(SessionLog::Kind::Warning, source(), m);
    });
    connect(view, &StudioView::failed, this,
            [this, source](const QString& m) { log_->add(SessionLog::Kind::Error, source(), m); });
    connect(view, &StudioView::started, status_, &QLabel::setText);
    connect(view, &StudioView::finished, status_, &QLabel::setText);
    connect(view, &StudioView::failed, this, &MainWindow::viewFailed);
    connect(view, &StudioView::inspectRequested, this,
            [this](const QStringList& frames, const QString& label, const QString& stage) {
                (void)inspectImages(frames, label, stage);
            });
}

void MainWindow::viewFailed(const QString& message) {
    reportError(message, isVisible() && !headless_);
}

void MainWindow::rememberRecent(const QString& key, const QString& path) {
    QSettings settings;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    settings.setValue(QStringLiteral("recent/") + key, absolute);
    QStringList entries = settings.value(QStringLiteral("recent/files")).toStringList();
    const QString entry = key + QLatin1Char(':') + absolute;
    entries.removeAll(entry);
    entries.prepend(entry);
    while (entries.size() > kMaxRecent)
        entries.removeLast();
    settings.setValue(QStringLiteral("recent/files"), entries);
    rebuildRecentMenu();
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

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/tab"), tabs_->currentIndex());
    QMainWindow::closeEvent(event);
}

bool MainWindow::openDatabase(const QString& path, bool interactive) {
    try {
        database_ = loadStudioDatabase(path);
    } catch (const std::exception& e) {
        reportError(databaseError(path, e), interactive);
        return false;
    }
    lastError_.clear();
    setViewsDatabase();
    rememberRecent(QStringLiteral("database"), path);
    if (!viewChosen_)
        tabs_->setCurrentIndex(InspectorTab);
    titleFile_ = QFileInfo(path).fileName();
    setWindowTitle(tr("srs-studio — %1").arg(titleFile_));
    setStatus(tr("Opened %1: %2 reference scenes").arg(path).arg(database_->scenes.size()));
    return true;
}

void MainWindow::setViewsDatabase() {
    inspector_->setDatabase(database_);
    query_->setDatabase(database_);
    stepper_->setDatabase(database_);
    curation_->setDatabase(database_);
    scene3d_->setDatabase(database_);
}

bool MainWindow::createDatabase(const QString& path, bool interactive) {
    try {
        if (QFileInfo::exists(path))
            throw Error(ErrorKind::Io, path.toStdString() +
                                           ": the file exists; a new database never overwrites it");
        (void)CurationSession::create(path);
    } catch (const std::exception& e) {
        reportError(QString::fromStdString(e.what()), interactive);
        return false;
    }
    if (!openDatabase(path, interactive))
        return false;
    tabs_->setCurrentIndex(CurationTab);
    setStatus(tr("Created %1: import scenes with the Database tab").arg(path));
    return true;
}

bool MainWindow::reloadDatabase() {
    if (!database_)
        return false;
    if (reloadJob_.busy()) {
        reloadAgain_ = true;  // read it once more when this read ends
        return true;
    }
    const QString path = database_->path;
    setStatus(tr("Reading %1 again…").arg(path));
    reloadJob_.start<Reloaded>(
        path,
        [path](const JobStep&) {
            Reloaded r;
            try {
                r.database = loadStudioDatabase(path);
            } catch (const std::exception& e) {
                r.error = databaseError(path, e);
            }
            return r;
        },
        [this, path](Reloaded r) {
            if (database_ && database_->path == path) {  // not replaced by another meanwhile
                if (r.database) {
                    database_ = r.database;
                    setViewsDatabase();
                    setStatus(tr("%1: %2 reference scenes")
                                  .arg(database_->path)
                                  .arg(database_->scenes.size()));
                } else {
                    reportError(r.error, isVisible() && !headless_);
                }
            }
            if (std::exchange(reloadAgain_, false))
                (void)reloadDatabase();
        });
    return true;
}

bool MainWindow::openDemoDatabase(const QString& path) {
    const QString target = path.isEmpty() ? defaultDemoDatabasePath() : path;
    if (QFileInfo::exists(target)) {
        const bool ok = openDatabase(target, isVisible() && !headless_);
        if (ok && !viewChosen_)
            tabs_->setCurrentIndex(InspectorTab);
        return ok;
    }
    if (demoJob_.busy())
        return true;  // already building
    demoPath_ = target;
    setStatus(tr("Building the demo database %1 from the opencv-doc photos…").arg(target));
    demoJob_.start<bool>(
        target, [target](const JobStep& step) { return buildDemoDatabase(target, step); },
        [this](bool built) {
            if (!built) {
                setStatus(tr("Demo database cancelled; nothing was written to %1").arg(demoPath_));
                return;
            }
            if (openDatabase(demoPath_, isVisible() && !headless_) && !viewChosen_)
                tabs_->setCurrentIndex(InspectorTab);
        });
    return true;
}

void MainWindow::cancelDemoBuild() {
    demoJob_.cancel();
}

bool MainWindow::openTestSet(const QString& path, bool interactive) {
    const bool wasHeadless = headless_;
    headless_ = headless_ || !interactive;
    const bool ok = stepper_->openManifest(path);
    headless_ = wasHeadless;
    if (!ok)
        return false;
    rememberRecent(QStringLiteral("tests"), path);
    tabs_->setCurrentIndex(StepperTab);
    return true;
}

bool MainWindow::showView(const QString& name) {
    static const QStringList names{QStringLiteral("decision"), QStringLiteral("inspector"),
                                   QStringLiteral("query"),    QStringLiteral("stepper"),
                                   QStringLiteral("curation"), QStringLiteral("scene3d")};
    const int index = int(names.indexOf(name.toLower()));
    if (index < 0) {
        lastError_ =
            tr("unknown view \"%1\" (decision, inspector, query, stepper, curation, scene3d)")
                .arg(name);
        return false;
    }
    tabs_->setCurrentIndex(index);
    viewChosen_ = true;
    return true;
}

bool MainWindow::busy() const {
    const auto all = views();
    return demoJob_.busy() || reloadJob_.busy() || reloadAgain_ ||
           std::any_of(all.begin(), all.end(), [](const StudioView* v) { return v->busy(); });
}

bool MainWindow::waitUntilIdle(int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (busy()) {
        if (clock.elapsed() > timeoutMs)
            return false;
        QEventLoop loop;
        QTimer::singleShot(20, &loop, &QEventLoop::quit);
        loop.exec();
    }
    QCoreApplication::processEvents();
    return true;
}

bool MainWindow::failPreparing(const QString& message) {
    lastError_ = message;
    setStatus(message);
    return false;
}

bool MainWindow::prepareView(const QString& view, const QString& scene, const QString& testsPath,
                             const QString& candidate, int timeoutMs) {
    headless_ = true;
    lastError_.clear();
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out building the database"));
    if (!lastError_.isEmpty() && !database_)
        return false;  // the demo build failed
    if (!showView(view))
        return false;
    const QString v = view.toLower();
    if (v == QLatin1String("decision"))
        return true;
    if (!database_)
        return failPreparing(tr("no reference database is open (--db FILE)"));
    lastError_.clear();
    if (v == QLatin1String("scene3d"))
        return prepareScene3d(scene, candidate, timeoutMs);
    if (v == QLatin1String("curation"))
        return prepareCuration(scene);
    if (v == QLatin1String("inspector"))
        return prepareInspector(scene, testsPath, timeoutMs);
    if (v == QLatin1String("query"))
        return prepareQuery(scene, testsPath, timeoutMs);
    return prepareStepper(scene, testsPath, timeoutMs);
}

bool MainWindow::prepareScene3d(const QString& scene, const QString& candidate, int timeoutMs) {
    const QString name = scene.isEmpty() && !database_->scenes.empty()
                             ? QString::fromStdString(database_->scenes.front().name)
                             : scene;
    if (!scene3d_->showScene(name, candidate))
        return failPreparing(scene3d_->lastError());
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out comparing %1 with %2").arg(name, candidate));
    return scene3d_->lastError().isEmpty() || failPreparing(scene3d_->lastError());
}

bool MainWindow::prepareCuration(const QString& scene) {
    if (!scene.isEmpty()) {
        const int index = database_->indexOf(scene);
        if (index < 0)
            return failPreparing(
                tr("%1: no scene \"%2\" in the database").arg(database_->path, scene));
        curation_->select({database_->scenes[std::size_t(index)].id});
    }
    return true;
}

bool MainWindow::prepareInspector(const QString& scene, const QString& testsPath, int timeoutMs) {
    const QString name =
        scene.isEmpty()
            ? QString::fromStdString(database_->scenes.empty() ? std::string()
                                                               : database_->scenes.front().name)
            : scene;
    if (database_->indexOf(name) < 0 && !testsPath.isEmpty()) {  // a test scene by its id
        QStringList frames;
        try {
            for (const auto& t : readRecognitionManifest(testsPath.toStdString()).tests)
                if (QString::fromStdString(t.id) == name)
                    for (const auto& f : t.frames)
                        frames << QString::fromStdString(f.string());
        } catch (const std::exception& e) {
            return failPreparing(QString::fromStdString(e.what()));
        }
        if (frames.isEmpty())
            return failPreparing(
                tr("no scene \"%1\" in the database or in %2").arg(name, testsPath));
        if (!inspectImages(frames, tr("test %1").arg(name)))
            return failPreparing(lastError_);
    } else if (!inspector_->inspect(name)) {
        return failPreparing(tr("%1: no scene \"%2\" in the database").arg(database_->path, name));
    }
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out encoding %1").arg(name));
    return inspector_->lastError().isEmpty() || failPreparing(inspector_->lastError());
}

bool MainWindow::inspectImages(const QStringList& frames, const QString& label,
                               const QString& stage) {
    if (frames.isEmpty() || frames.size() > 2) {
        lastError_ = tr("Inspect image(s): choose one frame, or f1 and f2 of a sideways pair "
                        "(%1 chosen)")
                         .arg(frames.size());
        reportError(lastError_, isVisible() && !headless_);
        return false;
    }
    QStringList names;
    for (const auto& f : frames)
        names << QFileInfo(f).fileName();
    tabs_->setCurrentIndex(InspectorTab);
    inspector_->inspectFrames(
        frames, label.isEmpty() ? tr("test %1").arg(names.join(QStringLiteral(" + "))) : label,
        stage);
    return true;
}

bool MainWindow::prepareQuery(const QString& scene, const QString& testsPath, int timeoutMs) {
    QStringList frames;  // a test of --tests by name, else a reference's own frames
    if (!testsPath.isEmpty()) {
        try {
            const auto manifest = readRecognitionManifest(testsPath.toStdString());
            for (const auto& t : manifest.tests)
                if (scene.isEmpty() || QString::fromStdString(t.id) == scene) {
                    for (const auto& f : t.frames)
                        frames << QString::fromStdString(f.string());
                    break;
                }
        } catch (const std::exception& e) {
            return failPreparing(QString::fromStdString(e.what()));
        }
    }
    if (frames.isEmpty() && !scene.isEmpty()) {
        const int index = database_->indexOf(scene);
        if (index >= 0)
            for (const auto& f : database_->scenes[index].framePaths)
                frames << QString::fromStdString(f);
    }
    if (frames.isEmpty())
        return failPreparing(
            tr("no test scene \"%1\" (--scene names a test of --tests, or a reference)")
                .arg(scene));
    query_->query(frames[0], frames.size() > 1 ? frames[1] : QString());
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out querying %1").arg(frames[0]));
    return query_->lastError().isEmpty() || failPreparing(query_->lastError());
}

bool MainWindow::prepareStepper(const QString& scene, const QString& testsPath, int timeoutMs) {
    const QString manifest = testsPath.isEmpty() ? demoManifestPath(database_->path) : testsPath;
    if (!stepper_->openManifest(manifest))
        return failPreparing(stepper_->lastError());
    tabs_->setCurrentIndex(StepperTab);
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out deciding %1").arg(manifest));
    if (!scene.isEmpty() && !stepper_->setCurrent(scene))
        return failPreparing(tr("%1: no test \"%2\"").arg(manifest, scene));
    return true;
}

}  // namespace srs::studio
