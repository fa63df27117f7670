#pragma once
// The query view: a test scene (one frame or a sideways pair) against the
// open database in a background thread; Π_s and the decision in the
// DecisionPanel; the test and a reference side by side with cyan lines for
// their verified correspondences, per-channel toggles; clicking a Π_s row
// shows that reference's correspondences. "Export report…" writes the
// one-page decision report (HTML or PDF), "Export tables…" (in the
// DecisionPanel) Π_s, Δ_s, Ξ_s as CSV and decision.json.
#include <QWidget>
#include <array>
#include <map>
#include <memory>

#include <opencv2/core.hpp>

#include "srs/scene/scene_query.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"
#include "studio_view.hpp"
#include "test_query.hpp"

class QCheckBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace srs::widgets {
class DecisionPanel;
class ImageView;
class WhyPanel;
}  // namespace srs::widgets

namespace srs::studio {

class QueryView : public StudioView {
    Q_OBJECT
  public:
    explicit QueryView(QWidget* parent = nullptr);

    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    /// Encodes the test scene and queries the database in the background.
    void query(const QString& f1, const QString& f2 = {});
    void cancel();
    /// Shows the correspondences with reference `referenceIndex` (database order).
    void showReference(int referenceIndex);
    /// The one-page report of the shown decision: PDF when `path` ends in
    /// ".pdf", else self-contained HTML. The correspondences are those shown
    /// (reference and channel toggles). False with lastError() naming the file.
    bool exportReport(const QString& path);
    /// pi.csv, delta.csv, xi.csv, decision.json of the shown decision into
    /// `directory` (DecisionPanel::exportTables). False with lastError().
    bool exportTables(const QString& directory);

    [[nodiscard]] srs::widgets::DecisionPanel* decisionPanel() const { return panel_; }
    /// The Why panel: the decision's findings and counterfactuals.
    [[nodiscard]] srs::widgets::WhyPanel* whyPanel() const { return why_; }
    /// Shows the evidence of finding `index` of the explanation: its reference's
    /// correspondences and Π_s row (the candidate's for a decision finding), in its
    /// channel alone when it names one.
    void showFinding(int index);
    [[nodiscard]] srs::widgets::ImageView* correspondenceView() const { return pairView_; }
    [[nodiscard]] QCheckBox* channelToggle(int channel) const { return channels_[channel]; }
    [[nodiscard]] const QueryOutcome* outcome() const { return outcome_.get(); }
    /// The caption under the correspondences (the shown pair's figures, the test's warnings).
    [[nodiscard]] QLabel* pairCaption() const { return pairCaption_; }
    [[nodiscard]] int shownReference() const { return shownReference_; }
    [[nodiscard]] int shownLines() const { return shownLines_; }
    [[nodiscard]] QPushButton* exportReportButton() const { return exportReport_; }
    /// Opens the shown test scene in the Inspector (inspectRequested).
    [[nodiscard]] QPushButton* inspectTestButton() const { return inspectTest_; }

  private:
    /// The constructor's parts: object names and first states, the layout, the signals.
    void nameWidgets();
    void layOut();
    void connectSignals();
    /// Re-sets the static texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    [[nodiscard]] QString introText() const;
    void done(std::shared_ptr<QueryOutcome> out);
    void redraw();
    void exportReportInteractively();
    const cv::Mat& referenceFrame(int index);

    std::shared_ptr<const StudioDatabase> database_;
    QLineEdit* f1_;
    QLineEdit* f2_;
    QPushButton* run_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    std::array<QCheckBox*, 3> channels_{};
    QLabel* pairCaption_;
    QPushButton* exportReport_;
    QPushButton* inspectTest_;
    srs::widgets::DecisionPanel* panel_;
    srs::widgets::WhyPanel* why_;
    srs::widgets::ImageView* pairView_;
    QLabel* testLabel_;
    QPushButton* browse1_ = nullptr;
    QPushButton* browse2_ = nullptr;
    StudioJob job_;
    std::shared_ptr<QueryOutcome> outcome_;
    std::map<int, cv::Mat> referenceFrames_;
    int shownReference_ = -1;
    int shownLines_ = 0;
};

}  // namespace srs::studio
