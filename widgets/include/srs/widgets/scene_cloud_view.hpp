#pragma once
// The 3-D view of Scene matrices (docs/scene3d.md): the keypoints of a Scene
// cell as points (x, y, d_prox), coloured by channel or by depth layer; an
// optional second scene (the candidate) beside it with the correspondences as
// 3-D lines. Left drag rotates, right drag or the wheel zooms, middle drag
// pans; a left click without drag picks a point (keypointPicked).
//
// Rendering: VTK (vtkGenericOpenGLRenderWindow) hosted in a Qt 6
// QOpenGLWidget with our own mouse forwarding. Where OpenGL is unavailable
// (the offscreen or minimal platform, no 3.2 core context, or a build with
// SRS_WITH_VTK=OFF) a placeholder label says so and the view never creates a
// GL context; the point and line data are still built (pointsDrawn and
// linesDrawn keep working when VTK is compiled in).
#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "srs/scene/scene_cell.hpp"
#include "srs/scene/scene_depth_layers.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/variant.hpp"

namespace srs::widgets {

/// Sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core profile, depth
/// 24, stencil 8, alpha 8, double buffered, no multisampling). Call it before
/// constructing the QApplication (Qt shares contexts created after it).
void setDefaultVtkSurfaceFormat();

/// True when this process can host VTK: built with VTK, a GL-capable Qt
/// platform (not offscreen/minimal) and a 3.2+ context could be made current.
/// Needs a QGuiApplication; the answer is computed once and cached.
[[nodiscard]] bool vtkOpenGlAvailable();

/// Why vtkOpenGlAvailable() is false (empty when it is true).
[[nodiscard]] QString vtkOpenGlUnavailableReason();

/// One correspondence between a row of the test scene's Scene matrix and a
/// row of the candidate's, in the same channel.
struct SceneCorrespondence {
    Channel channel = Channel::V;
    int testRow = 0;
    int referenceRow = 0;
};

/// The epipolar-verified matches of a comparison (RANSAC inliers of each
/// channel's mutual-ratio matches) as correspondences, in channel order.
[[nodiscard]] std::vector<SceneCorrespondence> verifiedCorrespondences(
    const SceneComparison& comparison);

/// The encoder's AHC depth layers of a cell's rows (srs/scene/scene_depth_layers.hpp).
using srs::depthLayersOf;
using srs::SceneDepthLayers;

class SceneCloudView : public QWidget {
    Q_OBJECT
  public:
    enum class Colouring { ByChannel, ByDepthLayer };
    static constexpr int kTestScene = 0;       ///< `scene` argument: the scene itself
    static constexpr int kCandidateScene = 1;  ///< `scene` argument: the candidate

    explicit SceneCloudView(QWidget* parent = nullptr);
    ~SceneCloudView() override;

    /// Shows `cell` (and drops the candidate); the camera is reset.
    void setScene(const SceneCell& cell);
    /// Shows `candidate` beside the scene (offset in x by the scene's frame
    /// width plus a gap) and one line per correspondence whose rows exist.
    void setCandidate(const SceneCell& candidate,
                      const std::vector<SceneCorrespondence>& correspondences);
    void clearCandidate();
    /// Removes everything.
    void clear();

    void setChannelVisible(Channel channel, bool visible);
    [[nodiscard]] bool channelVisible(Channel channel) const;
    void setColouring(Colouring colouring);
    [[nodiscard]] Colouring colouring() const;

    /// Points in the VTK data being rendered: all scenes (scene = -1), or
    /// kTestScene / kCandidateScene only. Hidden channels are not counted.
    [[nodiscard]] int pointsDrawn(int scene = -1) const;
    /// Correspondence lines in the VTK data being rendered.
    [[nodiscard]] int linesDrawn() const;
    /// Depth layers of a shown scene (0 when none is shown).
    [[nodiscard]] int depthLayerCount(int scene) const;
    [[nodiscard]] bool hasScene() const;
    [[nodiscard]] bool hasCandidate() const;

    /// True when the view renders with OpenGL (false: the placeholder is shown).
    [[nodiscard]] bool glAvailable() const;
    /// The placeholder's text (empty when GL is available).
    [[nodiscard]] QString placeholderText() const;
    /// The widget that receives the mouse (the GL widget, or the placeholder).
    [[nodiscard]] QWidget* renderWidget() const;
    /// A fresh rendering (GL), or a grab of the placeholder.
    [[nodiscard]] QImage renderedImage();

    /// Colour a point is drawn with (invalid when the row or scene does not exist).
    [[nodiscard]] QColor pointColour(int scene, Channel channel, int row) const;
    /// World coordinates of a point (x, -y + frame offset, scaled d_prox).
    [[nodiscard]] std::optional<std::array<double, 3>> worldPosition(int scene, Channel channel,
                                                                     int row) const;
    /// Where a point appears in renderWidget() coordinates (the renderer's
    /// world-to-display transform); empty without GL or when it does not exist.
    [[nodiscard]] std::optional<QPointF> widgetPosition(int scene, Channel channel, int row) const;
    /// Picks the point under a renderWidget() position, as a left click does;
    /// emits keypointPicked and returns true when a point is there.
    bool pickAt(QPointF widgetPoint);

    /// Channel colours (the 2-D views' palette, srs::channelColour: H magenta, S yellow,
    /// V green) and the depth-layer ramp
    /// (far blue .. near red).
    [[nodiscard]] static QColor channelColour(Channel channel);
    [[nodiscard]] static QColor layerColour(int layer, int layerCount);

  public slots:
    void resetCamera();

  signals:
    /// A point was picked: scene is kTestScene or kCandidateScene, channel
    /// 0 = H, 1 = S, 2 = V (srs::Channel), row its Scene matrix row.
    void keypointPicked(int scene, int channel, int row);

  private:
    /// Re-sets the placeholder's text in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace srs::widgets
