#pragma once
// The decision stepper over a test manifest. Three caches, three costs:
//  - the Scene cells of the tests (and, for the no_roi / no_depth_weight
//    ablations, of the references re-encoded from their frames), per encoding
//    key: built in the background only when the variant needs an encoding not
//    yet made;
//  - Π_s of every test for each of the N_iter runs (run k seeds RANSAC with
//    k, sec 7.2), for every channel mask from one matching of all channels:
//    re-matched in the background when d_ratio or N_iter change;
//  - the decisions: taken again at once from the cached Π_s when t_%, N_top,
//    D_min, D*_min, a decision-only or a channel variant change
//    (srs::decideScene).
// Next/previous, right or wrong against `expect`, the running P_acc / P_rej /
// P_overall over all runs (eq 7.1, 7.2), a filter to the wrong decisions.
#include <QWidget>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "srs/decision/decision_trace.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/session/stepper_session.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"
#include "studio_view.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace srs::widgets {
class DecisionPanel;
class WhyPanel;
}  // namespace srs::widgets

namespace srs::studio {

class StepperView : public StudioView {
    Q_OBJECT
  public:
    explicit StepperView(QWidget* parent = nullptr);

    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    /// Reads the manifest (a bad one: false, lastError names the file) and
    /// starts encoding and querying its tests in the background.
    bool openManifest(const QString& path);
    void cancel();
    /// Decides every cached test again under the parameters of the controls;
    /// re-matches (and re-encodes) in the background first when d_ratio,
    /// N_iter or the variant ask for Π_s not in the cache.
    void redecide();
    void setDecisionParameters(const DecisionParameters& p);
    [[nodiscard]] DecisionParameters decisionParameters() const;
    /// Any variant but bow: decision-only ones and the channel variants decide
    /// again at once (the channels from the cached matching of all channels),
    /// no_roi / no_depth_weight re-encode.
    bool setVariant(const QString& name);
    [[nodiscard]] Variant variant() const;
    /// d_ratio of the test-reference matching (features.d_ratio; the
    /// encodings keep the d_ratio they were made with).
    void setDRatio(double dRatio);
    [[nodiscard]] double dRatio() const;
    /// N_iter: runs of every test, run k seeded with k.
    void setIterations(int iterations);
    [[nodiscard]] int iterations() const;
    /// The run whose Π_s and decision are shown (0-based).
    void setShownRun(int run);
    [[nodiscard]] int shownRun() const;
    /// Encodings made so far (keys), and how many background jobs encoded or matched.
    [[nodiscard]] std::vector<std::string> cachedEncodings() const;
    [[nodiscard]] int encodingJobs() const { return encodingJobs_; }
    [[nodiscard]] int matchingJobs() const { return matchingJobs_; }
    void setCurrent(int test);
    bool setCurrent(const QString& testId);
    void next();
    void previous();
    void setOnlyWrong(bool on);

    [[nodiscard]] int current() const { return current_; }
    [[nodiscard]] const std::vector<SteppedTest>& tests() const { return tests_; }
    [[nodiscard]] const StepperSummary& summary() const { return summary_; }
    [[nodiscard]] QTableWidget* table() const { return table_; }
    [[nodiscard]] QLabel* summaryLabel() const { return summaryLabel_; }
    [[nodiscard]] srs::widgets::DecisionPanel* decisionPanel() const { return panel_; }
    /// Why the shown test's run was decided so (findings, counterfactuals).
    [[nodiscard]] srs::widgets::WhyPanel* whyPanel() const { return why_; }
    /// Opens the shown test scene in the Inspector (inspectRequested).
    [[nodiscard]] QPushButton* inspectTestButton() const { return inspectTest_; }
    [[nodiscard]] QString manifestPath() const { return manifestPath_; }
    /// Visible (not filtered out) table rows.
    [[nodiscard]] int visibleRows() const;

  private:
    /// The decision controls, the navigation and the table, set up (ranges, defaults,
    /// names); and the row of controls above the table.
    void prepareControls();
    QHBoxLayout* buildControlsRow();
    /// The table's columns.
    enum Column { TestId, Expect, Decision, Matched, GCand, DT, Verdict, ColumnCount };
    struct JobResult;
    void done(std::shared_ptr<JobResult> result);
    /// What Π_s depends on beyond the encodings: d_ratio, N_iter, channels.
    [[nodiscard]] std::string matchingKey() const;
    void startJob();
    /// What the job does, in words: encoding (with this variant's key) and matching, or matching.
    [[nodiscard]] QString jobDescription(bool encoded, const Variant& v) const;
    /// Greys out the table and the decision panel: what they show is not the current
    /// parameters' and references' (a job is running, or the database changed).
    void setStale(bool stale);
    void decideAll();
    void refreshTable();
    void showCurrent();
    /// The explanation of test `test`'s shown run (its findings without the per-channel
    /// matching, which the stepper does not keep; empty when the test has no encoding).
    [[nodiscard]] Explanation explanationOf(int test) const;
    void updateSummary();
    /// Re-sets the static texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;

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
    QDoubleSpinBox* dRatio_;
    QSpinBox* iterations_;
    QSpinBox* shownRun_;
    QCheckBox* onlyWrong_;
    QPushButton* previous_;
    QPushButton* next_;
    QPushButton* inspectTest_;
    QLabel* summaryLabel_;
    std::vector<std::pair<QLabel*, const char*>> labels_;  ///< control labels, source texts
    QTableWidget* table_;
    srs::widgets::DecisionPanel* panel_;
    srs::widgets::WhyPanel* why_;
    StudioJob job_;  ///< encoding and matching
    RecognitionManifest manifest_;
    std::map<std::string, std::shared_ptr<const StepperEncodings>> encodings_;
    std::string computedMatchingKey_;  ///< of the Π_s in tests_
    std::vector<SteppedTest> tests_;
    int encodingJobs_ = 0;
    int matchingJobs_ = 0;
    StepperSummary summary_;
    int current_ = -1;
};

}  // namespace srs::studio
