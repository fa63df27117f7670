#pragma once
// The decision stepper over a test manifest: every test is encoded and
// queried once in the background (progress, cancel) and its Π_s cached; the
// decision parameters (t_%, N_top, D_min, D*_min) can then change and every
// decision is taken again at once from the cached Π_s (srs::decideScene,
// no re-matching). Next/previous, right or wrong against `expect`, the running
// P_acc / P_rej / P_overall (eq 7.1, 7.2), a filter to the wrong decisions.
#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <vector>

#include "srs/decision/decision_trace.hpp"
#include "srs/evaluation/manifest.hpp"
#include "studio_database.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace srs::widgets {
class DecisionPanel;
}

namespace srs::studio {

struct SteppedTest {
    std::string id;
    std::vector<std::string> expect;  ///< acceptable references; empty: a negative
    std::vector<std::string> expectedPlaces;
    std::vector<MatchStatisticRow> pi;  ///< cached Π_s
    QString error;                      ///< the test could not be encoded
    DecisionTrace trace;                ///< the decision under the current parameters
    bool correct = false;
};

struct StepperSummary {
    int positives = 0, negatives = 0, correctPositives = 0, correctNegatives = 0, decided = 0;
    double pAcc = 0, pRej = 0, pOverall = 0;  ///< percent; NaN without positives / negatives
};

class StepperView : public QWidget {
    Q_OBJECT
  public:
    explicit StepperView(QWidget* parent = nullptr);

    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    /// Reads the manifest (a bad one: false, lastError names the file) and
    /// starts encoding and querying its tests in the background.
    bool openManifest(const QString& path);
    void cancel();
    /// Decides every cached test again under the parameters of the controls.
    void redecide();
    void setDecisionParameters(const DecisionParameters& p);
    [[nodiscard]] DecisionParameters decisionParameters() const;
    /// Decision-only variants (srs, simp10, simp5, dis_*, en_*): no re-encoding needed.
    bool setVariant(const QString& name);
    [[nodiscard]] Variant variant() const;
    void setCurrent(int test);
    bool setCurrent(const QString& testId);
    void next();
    void previous();
    void setOnlyWrong(bool on);

    [[nodiscard]] bool busy() const { return busy_; }
    [[nodiscard]] int current() const { return current_; }
    [[nodiscard]] const std::vector<SteppedTest>& tests() const { return tests_; }
    [[nodiscard]] const StepperSummary& summary() const { return summary_; }
    [[nodiscard]] QTableWidget* table() const { return table_; }
    [[nodiscard]] QLabel* summaryLabel() const { return summaryLabel_; }
    [[nodiscard]] srs::widgets::DecisionPanel* decisionPanel() const { return panel_; }
    [[nodiscard]] QString lastError() const { return lastError_; }
    [[nodiscard]] QString manifestPath() const { return manifestPath_; }
    /// Visible (not filtered out) table rows.
    [[nodiscard]] int visibleRows() const;

  signals:
    void started(const QString& what);
    void finished(const QString& message);
    void failed(const QString& message);

  private:
    void done();
    void refreshTable();
    void showCurrent();

    std::shared_ptr<const StudioDatabase> database_;
    QString manifestPath_;
    QLabel* title_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QDoubleSpinBox* tPercent_;
    QSpinBox* nTop_;
    QDoubleSpinBox* dMin_;
    QDoubleSpinBox* dMinAmbiguous_;
    QComboBox* variant_;
    QCheckBox* onlyWrong_;
    QPushButton* previous_;
    QPushButton* next_;
    QLabel* summaryLabel_;
    QTableWidget* table_;
    srs::widgets::DecisionPanel* panel_;
    QFutureWatcher<std::shared_ptr<std::vector<SteppedTest>>> watcher_;
    std::vector<SteppedTest> tests_;
    StepperSummary summary_;
    int current_ = -1;
    bool busy_ = false;
    QString lastError_;
};

/// Right or wrong (sec 7.1): a positive is right when accepted with a
/// reference of an expected place, a negative when rejected.
[[nodiscard]] bool decisionIsCorrect(const SteppedTest& test);
[[nodiscard]] StepperSummary summarise(const std::vector<SteppedTest>& tests);

}  // namespace srs::studio
