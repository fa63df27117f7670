#include "srs/widgets/image_view.hpp"

#include <QAction>
#include <QContextMenuEvent>
#include <QEvent>
#include <QHBoxLayout>
#include <QImageWriter>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "srs/widgets/file_dialogs.hpp"
#include "srs/widgets/mat_image.hpp"

namespace srs::widgets {

/// The drawing surface of ImageView.
class ImageCanvas : public QWidget {
  public:
    explicit ImageCanvas(ImageView* view) : QWidget(view), view_(view) {
        setMouseTracking(true);
        setMinimumSize(160, 120);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
        setObjectName(QStringLiteral("imageCanvas"));
    }

  protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), QColor(40, 40, 40));
        if (view_->image_.isNull()) {
            p.setPen(Qt::lightGray);
            p.drawText(rect(), Qt::AlignCenter, ImageView::tr("no image"));
            return;
        }
        p.setRenderHint(QPainter::SmoothPixmapTransform, view_->zoom_ < 1.0);
        p.translate(view_->offset_);
        p.scale(view_->zoom_, view_->zoom_);
        p.drawImage(QPointF(0, 0), view_->image_);
    }
    void resizeEvent(QResizeEvent*) override {
        if (view_->fitted_)
            view_->fitToWindow();
    }
    void wheelEvent(QWheelEvent* e) override {
        const double steps = e->angleDelta().y() / 120.0;
        view_->zoomBy(std::pow(1.25, steps), e->position());
        e->accept();
    }
    void mousePressEvent(QMouseEvent* e) override {
        if (e->button() == Qt::LeftButton) {
            dragging_ = true;
            last_ = e->position();
            setCursor(Qt::ClosedHandCursor);
        }
    }
    void mouseMoveEvent(QMouseEvent* e) override {
        if (dragging_) {
            view_->fitted_ = false;
            view_->setView(view_->zoom_, view_->offset_ + (e->position() - last_));
            last_ = e->position();
        }
        view_->hover(e->position());
    }
    void mouseReleaseEvent(QMouseEvent*) override {
        dragging_ = false;
        unsetCursor();
    }
    void mouseDoubleClickEvent(QMouseEvent*) override { view_->fitToWindow(); }
    void contextMenuEvent(QContextMenuEvent* e) override {
        QMenu menu(this);
        menu.addAction(view_->saveAction_);
        menu.exec(e->globalPos());
    }

  private:
    ImageView* view_;
    bool dragging_ = false;
    QPointF last_;
};

ImageView::ImageView(QWidget* parent)
    : QWidget(parent),
      canvas_(new ImageCanvas(this)),
      valueLabel_(new QLabel(this)),
      legend_(new ColourLegend(this)),
      saveAction_(new QAction(this)) {
    saveAction_->setObjectName(QStringLiteral("saveImageAction"));
    saveAction_->setEnabled(false);
    connect(saveAction_, &QAction::triggered, this, &ImageView::saveImageAs);
    valueLabel_->setObjectName(QStringLiteral("valueLabel"));
    valueLabel_->setMinimumWidth(220);
    valueLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    legend_->setObjectName(QStringLiteral("colourLegend"));
    legend_->hide();
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(valueLabel_, 1);
    bottom->addWidget(legend_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(canvas_, 1);
    layout->addLayout(bottom);
    retranslate();
}

void ImageView::retranslate() {
    saveAction_->setText(tr("Save image as PNG…"));
    valueLabel_->setText(sizeText());
    canvas_->update();  // "no image"
}

void ImageView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

QString ImageView::sizeText() const {
    return image_.isNull() ? QString()
                           : tr("%1 × %2 px — wheel: zoom, drag: pan, double-click: fit")
                                 .arg(image_.width())
                                 .arg(image_.height());
}

ImageView::~ImageView() = default;

void ImageView::setImage(const QImage& image, const cv::Mat& values, const QString& valueName) {
    image_ = image;
    values_ = values;
    valueName_ = valueName;
    saveAction_->setEnabled(!image.isNull());
    valueLabel_->setText(sizeText());
    fitToWindow();
}

void ImageView::setLegend(int colourMap, double minimum, double maximum, const QString& title) {
    legend_->setRange(colourMap, minimum, maximum, title);
    legend_->show();
}

void ImageView::clearLegend() {
    legend_->hide();
}

bool ImageView::legendVisible() const {
    return !legend_->isHidden();
}

void ImageView::setView(double zoom, QPointF offset) {
    zoom = std::clamp(zoom, 0.02, 64.0);
    if (zoom == zoom_ && offset == offset_)
        return;
    zoom_ = zoom;
    offset_ = offset;
    canvas_->update();
    emit viewChanged(zoom_, offset_);
}

void ImageView::fitToWindow() {
    fitted_ = true;
    if (image_.isNull()) {
        canvas_->update();
        return;
    }
    const QSizeF area = canvas_->size();
    const double z = std::min(area.width() / image_.width(), area.height() / image_.height());
    const double zoom = z > 0 ? z : 1.0;
    const QPointF offset((area.width() - image_.width() * zoom) / 2,
                         (area.height() - image_.height() * zoom) / 2);
    zoom_ = -1;  // force the update and the signal
    setView(zoom, offset);
}

void ImageView::zoomBy(double factor, QPointF canvasAnchor) {
    fitted_ = false;
    const QPointF anchorImage = toImage(canvasAnchor);
    const double zoom = std::clamp(zoom_ * factor, 0.02, 64.0);
    setView(zoom, canvasAnchor - anchorImage * zoom);
}

QPointF ImageView::toImage(QPointF canvasPoint) const {
    return (canvasPoint - offset_) / (zoom_ > 0 ? zoom_ : 1.0);
}

bool ImageView::saveImage(const QString& path) const {
    if (image_.isNull() || path.isEmpty())
        return false;
    QImageWriter writer(path, "png");
    return writer.write(image_);
}

void ImageView::saveImageAs() {
    if (image_.isNull())
        return;
    QString path = saveFileName(this, tr("Save image as PNG"), QString(), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        path += QLatin1String(".png");
    if (!saveImage(path))
        QMessageBox::warning(this, tr("Save image"), tr("%1: cannot write the image").arg(path));
}

QString ImageView::describePoint(QPointF p) const {
    const int x = int(std::floor(p.x())), y = int(std::floor(p.y()));
    if (image_.isNull() || x < 0 || y < 0 || x >= image_.width() || y >= image_.height())
        return {};
    QString text = QStringLiteral("x %1, y %2").arg(x).arg(y);
    if (!values_.empty() && values_.channels() == 1) {
        const int vx = std::min(values_.cols - 1, int(x * double(values_.cols) / image_.width()));
        const int vy = std::min(values_.rows - 1, int(y * double(values_.rows) / image_.height()));
        cv::Mat one;
        values_(cv::Rect(vx, vy, 1, 1)).convertTo(one, CV_64F);
        const QString name = valueName_.isEmpty() ? tr("value") : valueName_;
        return text + QStringLiteral(": %1 = %2").arg(name).arg(one.at<double>(0, 0), 0, 'g', 4);
    }
    const QColor c = image_.pixelColor(x, y);
    return text + QStringLiteral(": RGB %1 %2 %3").arg(c.red()).arg(c.green()).arg(c.blue());
}

void ImageView::hover(QPointF canvasPoint) {
    const QString text = describePoint(toImage(canvasPoint));
    if (!text.isEmpty())
        valueLabel_->setText(text);
}

ColourLegend::ColourLegend(QWidget* parent) : QWidget(parent) {
    setMinimumSize(200, 34);
}

void ColourLegend::setRange(int colourMap, double minimum, double maximum, const QString& title) {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i)
        ramp.at<unsigned char>(0, i) = static_cast<unsigned char>(i);
    cv::Mat coloured;
    if (colourMap >= 0)
        cv::applyColorMap(ramp, coloured, colourMap);
    else
        coloured = ramp;
    bar_ = matToImage(coloured);
    minimum_ = minimum;
    maximum_ = maximum;
    title_ = title;
    update();
}

void ColourLegend::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QRect barRect(4, 2, width() - 8, 14);
    if (!bar_.isNull())
        p.drawImage(barRect, bar_);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawRect(barRect.adjusted(0, 0, -1, -1));
    const QRect textRect(4, 18, width() - 8, height() - 18);
    p.drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter, QString::number(minimum_, 'g', 3));
    p.drawText(textRect, Qt::AlignHCenter | Qt::AlignVCenter, title_);
    p.drawText(textRect, Qt::AlignRight | Qt::AlignVCenter, QString::number(maximum_, 'g', 3));
}

}  // namespace srs::widgets
