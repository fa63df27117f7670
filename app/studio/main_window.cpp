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
#include "srs/database/database_hold.hpp"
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
    recoveryJob_.attach(progress_, cancel_);
    connect(&recoveryJob_, &StudioJob::failed, this,
            [this](const QString& message) { reportError(message, isVisible() && !headless_); });
    calibrationJob_.attach(progress_, cancel_);  // Cancel leaves the stored calibration as it was
    connect(&calibrationJob_, &StudioJob::failed, this,
            [this](const QString& message) { reportError(message, isVisible() && !headless_); });
    // back from another program (a terminal's srs, a file manager): is the hold still whole?
    connect(qApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState s) {
        if (s == Qt::ApplicationActive)
            (void)checkDatabaseHold(isVisible() && !headless_);
    });
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    buildLog();
    for (StudioView* view : views())
        connectView(view);
    connect(curation_, &CurationView::databaseChanged, this,
            [this](const QString&, const std::vector<std::int64_t>& ids) {
                // an edit that names no scene (none known) reads the whole database
                (void)reloadDatabase(ids);
            });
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

void MainWindow::reportError(const QString& message, bool interactive, const QString& source) {
    // a write refused because the hold is broken (Error(HoldLost)'s words)
    if (message.contains(QLatin1String(kHoldLostWords.data(), qsizetype(kHoldLostWords.size())))) {
        reportHoldLost(message, interactive);
        return;
    }
    lastError_ = message;
    log_->add(SessionLog::Kind::Error, source.isEmpty() ? tr("studio") : source, message);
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
    connect(view, &StudioView::started, this,
            [this, source](const QString& m) { log_->add(SessionLog::Kind::Info, source(), m); });
    connect(view, &StudioView::finished, this,
            [this, source](const QString& m) { log_->add(SessionLog::Kind::Info, source(), m); });
    connect(view, &StudioView::warned, this, [this, source](const QString& m) {
        log_->add(SessionLog::Kind::Warning, source(), m);
    });
    connect(view, &StudioView::failed, this, [this, source](const QString& m) {
        reportError(m, isVisible() && !headless_, source());
    });
    connect(view, &StudioView::started, status_, &QLabel::setText);
    connect(view, &StudioView::finished, status_, &QLabel::setText);
    connect(view, &StudioView::inspectRequested, this,
            [this](const QStringList& frames, const QString& label, const QString& stage) {
                (void)inspectImages(frames, label, stage);
            });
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

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/tab"), tabs_->currentIndex());
    QMainWindow::closeEvent(event);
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
    return demoJob_.busy() || reloadJob_.busy() || reloadPending() || calibrationJob_.busy() ||
           recoveryJob_.busy() ||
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

}  // namespace srs::studio
