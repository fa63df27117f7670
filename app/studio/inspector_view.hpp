#pragma once
// The scene inspector: a database scene re-encoded from its stored frames, or a test
// scene from its image files (File ▸ Inspect image(s)…, the Query tab, a stepper row),
// in a background thread, every stage as a picture in a gallery, the selected one in
// the zoom-and-pan image view with its caption.
#include <QWidget>
#include <memory>
#include <vector>

#include "scene_stages.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"
#include "studio_view.hpp"

class QCheckBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;

namespace srs::widgets {
class ImageView;
}

namespace srs::studio {

class InspectorView : public StudioView {
    Q_OBJECT
  public:
    /// Databases up to this many scenes list their thumbnails.
    static constexpr std::size_t kInspectorThumbnails = 500;
    explicit InspectorView(QWidget* parent = nullptr);

    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    /// Re-encodes scene `index` of the database in the background.
    void inspect(int index);
    bool inspect(const QString& name);
    /// Encodes a test scene from its frames (f1[, f2]) with the database's parameters
    /// (the thesis defaults without a database), shown as `label`, at stage picture `stage`
    /// when it has one (else S_dm).
    void inspectFrames(const QStringList& frames, const QString& label, const QString& stage = {});
    void cancel();

    [[nodiscard]] QListWidget* sceneList() const { return scenes_; }
    [[nodiscard]] QListWidget* stageList() const { return stages_; }
    [[nodiscard]] srs::widgets::ImageView* imageView() const { return view_; }
    [[nodiscard]] QLabel* captionLabel() const { return caption_; }
    /// The second view, beside the first: f1, zoom and pan synchronised.
    [[nodiscard]] srs::widgets::ImageView* compareView() const { return compare_; }
    void setCompareVisible(bool on);
    [[nodiscard]] const std::vector<StagePicture>& pictures() const { return pictures_; }
    /// Shows stage `title` (first match), returns false when absent.
    bool showStage(const QString& title);

  private:
    /// The constructor's parts: object names and first states, the layout, the signals.
    void nameWidgets();
    void layOut();
    void connectSignals();
    /// Re-sets the static texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    [[nodiscard]] QString sceneText(int index) const;
    void showPicture(int row);
    void done(SceneInspection result);
    /// Encodes `frames` in the background; `stage` (a picture's title) is shown when done.
    void startInspection(std::vector<std::string> frames, const QString& name,
                         const Parameters& parameters, const QString& stage = {});
    void synchronise(srs::widgets::ImageView* from, srs::widgets::ImageView* to);

    std::shared_ptr<const StudioDatabase> database_;
    QListWidget* scenes_;
    QListWidget* stages_;
    srs::widgets::ImageView* view_;
    srs::widgets::ImageView* compare_;
    QCheckBox* compareToggle_;
    bool syncing_ = false;
    QLabel* caption_;
    QLabel* title_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* scenesLabel_;
    StudioJob job_;
    std::vector<StagePicture> pictures_;
    QString pendingStage_;  ///< the stage to show when the running inspection ends
};

}  // namespace srs::studio
