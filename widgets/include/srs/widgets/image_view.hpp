#pragma once
// A zoom-and-pan image view: the wheel zooms about the cursor, a drag pans,
// double-click fits; the value under the cursor is shown in a label (the
// map's own value when one is given, else the pixel's RGB); an optional
// colour-map legend. Views can be synchronised through viewChanged/setView.
// The context menu saves the image (full resolution) as PNG.
#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <opencv2/core.hpp>

class QAction;
class QLabel;

namespace srs::widgets {

class ImageCanvas;
class ColourLegend;

class ImageView : public QWidget {
    Q_OBJECT
  public:
    explicit ImageView(QWidget* parent = nullptr);
    ~ImageView() override;

    /// Shows `image`; `values` (one channel, any size: mapped onto the image)
    /// is what the cursor reads; `valueName` names it ("S_m", "D̂_prox", ...).
    void setImage(const QImage& image, const cv::Mat& values = {}, const QString& valueName = {});
    /// A legend bar for a cv::COLORMAP_* (-1: grey) spanning minimum..maximum.
    void setLegend(int colourMap, double minimum, double maximum, const QString& title = {});
    void clearLegend();

    [[nodiscard]] const QImage& image() const { return image_; }
    [[nodiscard]] double zoom() const { return zoom_; }
    [[nodiscard]] QPointF offset() const { return offset_; }
    [[nodiscard]] QLabel* valueLabel() const { return valueLabel_; }
    [[nodiscard]] ColourLegend* legend() const { return legend_; }
    [[nodiscard]] bool legendVisible() const;
    /// The label text for a point in image pixels (what hovering there shows).
    [[nodiscard]] QString describePoint(QPointF imagePoint) const;
    /// Widget (canvas) position -> image pixel position.
    [[nodiscard]] QPointF toImage(QPointF canvasPoint) const;
    /// Writes the shown image at its own resolution (not the zoomed viewport)
    /// as PNG. False for no image or an unwritable path.
    bool saveImage(const QString& path) const;
    /// The action of the context menu ("Save image as PNG…").
    [[nodiscard]] QAction* saveAction() const { return saveAction_; }

  public slots:
    void setView(double zoom, QPointF offset);
    void fitToWindow();
    void zoomBy(double factor, QPointF canvasAnchor);
    /// Asks for a file name and saves the image there (a message names a failure).
    void saveImageAs();

  signals:
    void viewChanged(double zoom, QPointF offset);

  private:
    friend class ImageCanvas;
    /// Re-sets the texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    [[nodiscard]] QString sizeText() const;
    void hover(QPointF canvasPoint);

    QImage image_;
    cv::Mat values_;
    QString valueName_;
    double zoom_ = 1.0;
    QPointF offset_;  ///< canvas position of image pixel (0, 0)
    bool fitted_ = false;
    ImageCanvas* canvas_;
    QLabel* valueLabel_;
    ColourLegend* legend_;
    QAction* saveAction_;
};

/// A horizontal colour bar with its range.
class ColourLegend : public QWidget {
    Q_OBJECT
  public:
    explicit ColourLegend(QWidget* parent = nullptr);
    void setRange(int colourMap, double minimum, double maximum, const QString& title);
    [[nodiscard]] QSize sizeHint() const override { return {260, 34}; }
    [[nodiscard]] double minimum() const { return minimum_; }
    [[nodiscard]] double maximum() const { return maximum_; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QImage bar_;
    double minimum_ = 0, maximum_ = 1;
    QString title_;
};

}  // namespace srs::widgets
