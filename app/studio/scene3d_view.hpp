#pragma once
// The 3-D view of the open database's Scene matrices (docs/scene3d.md): a
// scene's keypoints as points (x, y, d_prox) in a SceneCloudView, optionally a
// candidate beside it with their epipolar-verified correspondences as lines
// (compareScenes in a background thread), H/S/V toggles, colouring by channel
// or depth layer, and the scene's frame with the picked keypoint marked.
#include <QString>
#include <QWidget>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "scene3d_match.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/widgets/scene_cloud_view.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"
#include "studio_view.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace srs::widgets {
class ImageView;
}  // namespace srs::widgets

namespace srs::studio {

class Scene3dView : public StudioView {
    Q_OBJECT
  public:
    /// A picked keypoint: scene 0 = the scene, 1 = the candidate; channel 0..2 = H, S, V.
    struct Pick {
        int scene = 0;
        int channel = 0;
        int row = 0;
    };

    explicit Scene3dView(QWidget* parent = nullptr);
    ~Scene3dView() override;

    /// Fills the scene and candidate choices and shows the first scene
    /// (without candidate); nullptr clears the view.
    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    /// Shows scene `name`; with a `candidate` (a scene name; empty or "none":
    /// no candidate) the two are compared in the background and the
    /// correspondences drawn when done. Emits started/finished (failed on an
    /// unknown name or a comparison error); returns false when a name is
    /// unknown or no database is open (lastError says why).
    bool showScene(const QString& name, const QString& candidate = {});
    /// Marks a keypoint in the image view (what picking a point does).
    void showKeypoint(int scene, int channel, int row);

    [[nodiscard]] QString shownScene() const;      ///< empty when none
    [[nodiscard]] QString shownCandidate() const;  ///< empty when none
    [[nodiscard]] std::optional<Pick> picked() const { return picked_; }
    [[nodiscard]] const Scene3dMatch* match() const { return match_.get(); }

    [[nodiscard]] srs::widgets::SceneCloudView* cloudView() const { return cloud_; }
    [[nodiscard]] srs::widgets::ImageView* imageView() const { return image_; }
    [[nodiscard]] QComboBox* sceneChoice() const { return sceneCombo_; }
    [[nodiscard]] QComboBox* candidateChoice() const { return candidateCombo_; }
    [[nodiscard]] QComboBox* colourChoice() const { return colourCombo_; }
    [[nodiscard]] QCheckBox* channelToggle(int channel) const { return channels_[channel]; }
    [[nodiscard]] QLabel* caption() const { return caption_; }
    [[nodiscard]] QLabel* keypointCaption() const { return keypointCaption_; }

  private:
    /// The constructor's parts: object names and first states, the layout, the signals.
    void nameWidgets();
    void layOut();
    void connectSignals();
    /// Re-sets the static texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    void done(std::shared_ptr<Scene3dMatch> out);
    void fail(const QString& message);
    void showFrame(int sceneIndex, const SceneKeypoint* marked, int channel);
    const cv::Mat& frame(int sceneIndex);
    /// Scene `index` of the database, read once (the studio database reads cells lazily);
    /// throws srs::Error for a damaged cell.
    const ReferenceScene& referenceOf(int index);
    [[nodiscard]] QString sceneName(int index) const;

    std::shared_ptr<const StudioDatabase> database_;
    QComboBox* sceneCombo_;
    QComboBox* candidateCombo_;
    QComboBox* colourCombo_;
    std::array<QCheckBox*, 3> channels_{};
    QLabel* caption_;
    QLabel* keypointCaption_;
    QLabel* sceneLabel_ = nullptr;
    QLabel* candidateLabel_ = nullptr;
    QLabel* colourLabel_ = nullptr;
    QPushButton* reset_ = nullptr;
    srs::widgets::SceneCloudView* cloud_;
    srs::widgets::ImageView* image_;
    StudioJob job_;  ///< the comparison with the candidate
    std::shared_ptr<Scene3dMatch> match_;
    std::map<int, cv::Mat> frames_;
    std::map<int, ReferenceScene> references_;
    std::map<int, QString> frameErrors_;
    int sceneIndex_ = -1;
    int candidateIndex_ = -1;
    std::optional<Pick> picked_;
};

}  // namespace srs::studio
