#pragma once
// The srs-studio main window: menus, the status bar with what runs, and the
// views as tabs — the decision on a Π_s table or the Appendix C demo
// decisions, the scene inspector, the query view and the decision stepper
// over the open reference database.
#include <QMainWindow>
#include <QString>
#include <array>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "srs/parameters.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"

class QAction;
class QActionGroup;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTabWidget;

namespace srs::widgets {
class DecisionPanel;
}

class QDialog;

namespace srs::studio {

class CurationView;
class Scene3dView;
class StudioView;
class InspectorView;
class QueryView;
class SessionLog;
class StepperView;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    enum Tab {
        DecisionTab = 0,
        InspectorTab = 1,
        QueryTab = 2,
        StepperTab = 3,
        CurationTab = 4,
        Scene3dTab = 5
    };

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Built-in demo decisions: "c1", "c2", "c31", "c32" (thesis Appendix C).
    [[nodiscard]] bool showDemo(const QString& name);
    /// Opens a Π_s CSV; on bad input shows a message naming the file and the problem.
    bool openTable(const QString& path, bool interactive = true);
    [[nodiscard]] srs::widgets::DecisionPanel* decisionPanel() const { return panel_; }
    [[nodiscard]] QString lastError() const { return lastError_; }
    void showAbout();
    /// Help ▸ Guide (F1): docs/studio.md in a window of its own.
    void showGuide();

    /// Opens a reference database (.srsdb); a missing, damaged or foreign file
    /// gives a message naming it and leaves the previous database open.
    bool openDatabase(const QString& path, bool interactive = true);
    /// Creates a new, empty database at `path` (a file there is never
    /// overwritten) and opens it in the curation view.
    bool createDatabase(const QString& path, bool interactive = true);
    /// Reads the open database again after an edit, in the background (the
    /// views keep the previous one meanwhile; busy() until it is read), and
    /// hands it to every view. With `changedIds`, only those scenes' rows are read
    /// again and the rest is kept (StudioDatabase's incremental update); empty: all.
    /// A reload asked for while one runs follows it, with every id asked for meanwhile.
    bool reloadDatabase(const std::vector<std::int64_t>& changedIds = {});
    /// Whether the studio still holds the open database's files as SQLite needs them
    /// (database_hold.hpp). Run when the window regains focus; when the hold is broken it
    /// says so plainly (a message box when `interactive`, with Reopen) and the studio
    /// writes nothing more to that database: every write checks the hold and is refused.
    bool checkDatabaseHold(bool interactive = true);
    /// Closes every connection to the open database, then opens it again: what a broken
    /// hold needs (SQLite takes its locks anew only once all of the process's are closed).
    bool reopenDatabase(bool interactive = true);
    /// Writes a new database `to` with every scene of the damaged `from` that can still be
    /// read (srs db recover, on a worker with progress and Cancel), says which could not be
    /// read, and opens it. What opening a damaged file offers.
    bool recoverDatabase(const QString& from, const QString& to, bool interactive = true);
    [[nodiscard]] bool recovering() const { return recoveryJob_.busy(); }
    /// When the open database's scenes were encoded with decision.calibrated (the
    /// real-photo profile), brings its stored decision calibration up to date on a worker,
    /// with the status bar's progress and Cancel (recalibrateDatabase, core/session).
    /// Runs after every reload that follows an edit; false: nothing to do.
    bool recalibrateDatabase();
    /// Opens the demo database at `path` (default: AppDataLocation/demo.srsdb),
    /// building it first in the background when it does not exist.
    bool openDemoDatabase(const QString& path = {});
    void cancelDemoBuild();
    /// Opens a test manifest in the stepper (encoded in the background).
    bool openTestSet(const QString& path, bool interactive = true);
    /// File ▸ Inspect image(s)…: a test scene (one frame, or f1 and f2 of a sideways pair)
    /// encoded in the Inspector with the open database's parameters; also what the Query
    /// tab's and the stepper's "Inspect test" ask for. False (lastError) for no or more
    /// than two frames.
    bool inspectImages(const QStringList& frames, const QString& label = {},
                       const QString& stage = {});
    /// "decision", "inspector", "query", "stepper", "curation" or "scene3d".
    bool showView(const QString& name);
    /// For headless use: shows `view` with `scene` (a database reference, or a test of
    /// `testsPath`, for the inspector; a test of `testsPath`, or a reference, for the
    /// query and the stepper) and waits until it is computed. False: lastError says why.
    /// scene3d: `scene` shown with `candidate` (a database scene, optional) beside it.
    bool prepareView(const QString& view, const QString& scene, const QString& testsPath,
                     const QString& candidate = {}, int timeoutMs = 300000);
    /// Runs the event loop until no background work is left (or the timeout).
    bool waitUntilIdle(int timeoutMs = 300000);
    [[nodiscard]] bool busy() const;
    /// Headless: errors go to lastError() and the status bar, never to a message box.
    void setHeadless(bool on) { headless_ = on; }

    [[nodiscard]] std::shared_ptr<const StudioDatabase> database() const { return database_; }
    [[nodiscard]] InspectorView* inspector() const { return inspector_; }
    [[nodiscard]] QueryView* queryView() const { return query_; }
    [[nodiscard]] StepperView* stepper() const { return stepper_; }
    [[nodiscard]] CurationView* curation() const { return curation_; }
    [[nodiscard]] Scene3dView* scene3d() const { return scene3d_; }
    [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    [[nodiscard]] QLabel* statusLabel() const { return status_; }
    /// The session's log (View ▸ Log): every view's warnings, errors and steps.
    [[nodiscard]] SessionLog* sessionLog() const { return log_; }
    [[nodiscard]] QDockWidget* logDock() const { return logDock_; }
    /// The status bar's button that counts the log's warnings and errors and shows it.
    [[nodiscard]] QPushButton* logButton() const { return logButton_; }
    [[nodiscard]] bool buildingDemo() const { return demoJob_.busy(); }
    /// File ▸ Recent: databases and test sets, newest first (QSettings "recent/files").
    [[nodiscard]] QMenu* recentMenu() const { return recentMenu_; }
    /// Opens a recent entry: "database:PATH" or "tests:PATH".
    bool openRecent(const QString& entry);
    static constexpr int kMaxRecent = 8;

    /// View ▸ Language: installs `code` ("system", "en", "de", ...) at once
    /// and keeps it in QSettings ("language"); false for an unknown code.
    bool setLanguage(const QString& code);
    /// The checkable action of View ▸ Language for `code` (objectName "language_<code>").
    [[nodiscard]] QAction* languageAction(const QString& code) const;
    [[nodiscard]] QMenu* languageMenu() const { return languageMenu_; }

  private:
    // buildMenus' parts, one per menu
    void buildFileMenu();
    void buildEditMenu();
    void buildViewMenu();
    void buildHelpMenu();
    /// Says that the hold on the open database is broken: `detail` is what broke it.
    void reportHoldLost(const QString& detail, bool interactive);
    /// Opening `path` met a damaged file (`problem`): offers to recover its scenes.
    void offerRecovery(const QString& path, const QString& problem);
    // prepareView's parts, one per view (the database is open)
    bool failPreparing(const QString& message);
    bool prepareScene3d(const QString& scene, const QString& candidate, int timeoutMs);
    bool prepareCuration(const QString& scene);
    bool prepareInspector(const QString& scene, const QString& testsPath, int timeoutMs);
    bool prepareQuery(const QString& scene, const QString& testsPath, int timeoutMs);
    bool prepareStepper(const QString& scene, const QString& testsPath, int timeoutMs);
    void buildMenus();
    void buildLanguageMenu(QMenu* menu);
    void checkLanguageAction(const QString& code);
    /// A menu action / menu whose (untranslated) text retranslate() re-sets.
    QAction* textAction(QMenu* menu, const char* text);
    QMenu* textMenu(QWidget* parent, const char* title);
    /// Re-sets every static text in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    bool decideRows(const QString& source, const QByteArray& csv, const Parameters& parameters);
    /// An error: logged (under `source`; empty: "studio"), in the status bar and, when
    /// interactive, in a message box.
    void reportError(const QString& message, bool interactive, const QString& source = {});
    void setStatus(const QString& message);
    [[nodiscard]] std::array<StudioView*, 5> views() const;
    void connectView(StudioView* view);
    /// The log's dock and the status bar's button that counts it.
    void buildLog();
    void updateLogButton();
    void setViewsDatabase();
    void rememberRecent(const QString& key, const QString& path);
    void rebuildRecentMenu();
    void closeEvent(QCloseEvent* event) override;

    QTabWidget* tabs_;
    QComboBox* demoChooser_;
    srs::widgets::DecisionPanel* panel_;
    InspectorView* inspector_;
    QueryView* query_;
    StepperView* stepper_;
    CurationView* curation_;
    Scene3dView* scene3d_;
    QLabel* status_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    SessionLog* log_;
    QDockWidget* logDock_;
    QPushButton* logButton_;
    QMenu* recentMenu_ = nullptr;
    QMenu* languageMenu_ = nullptr;
    QActionGroup* languageGroup_ = nullptr;
    QLabel* demoLabel_ = nullptr;
    QDialog* guide_ = nullptr;  ///< Help ▸ Guide, made on first use (a child of the window)
    std::vector<std::pair<QAction*, const char*>> texts_;  ///< action, its source text
    QString titleFile_;  ///< the open database's file name in the window title
    std::shared_ptr<const StudioDatabase> database_;
    struct Reloaded {
        std::shared_ptr<const StudioDatabase> database;
        QString error;
    };
    StudioJob demoJob_;      ///< building the demo database (progress and Cancel in the status bar)
    StudioJob reloadJob_;    ///< reading the database again after an edit
    StudioJob recoveryJob_;  ///< srs db recover of a damaged database
    StudioJob calibrationJob_;       ///< the decision calibration brought up to date after an edit
    bool recalibrateAgain_ = false;  ///< an edit came while the calibration ran
    // Edits that came while a reload was running: read again when it ends
    bool reloadAll_ = false;            ///< the whole database
    std::set<std::int64_t> reloadIds_;  ///< or these scenes
    [[nodiscard]] bool reloadPending() const { return reloadAll_ || !reloadIds_.empty(); }
    QString demoPath_;
    bool headless_ = false;
    /// The path whose broken hold was reported (once per opening).
    QString holdLostReported_;
    bool viewChosen_ = false;  ///< a view was asked for: opening the demo does not switch tabs
    QString lastError_;
};

}  // namespace srs::studio
