#include "srs/widgets/mat_image.hpp"

#include "srs/image/pictures.hpp"

namespace srs::widgets {

QImage matToImage(const cv::Mat& mat) {
    if (mat.empty())
        return {};
    cv::Mat m = mat;
    if (m.channels() == 1 && m.depth() != CV_8U)
        m = mapToPicture(m);
    if (!m.isContinuous())
        m = m.clone();
    switch (m.type()) {
        case CV_8UC1:
            return QImage(m.data, m.cols, m.rows, int(m.step), QImage::Format_Grayscale8).copy();
        case CV_8UC3:
            return QImage(m.data, m.cols, m.rows, int(m.step), QImage::Format_BGR888).copy();
        case CV_8UC4:
            return QImage(m.data, m.cols, m.rows, int(m.step), QImage::Format_ARGB32).copy();
        default:
            return {};
    }
}

bool hasContent(const QImage& image) {
    if (image.isNull())
        return false;
    const QRgb first = image.pixel(0, 0);
    const int stepX = std::max(1, image.width() / 64);
    const int stepY = std::max(1, image.height() / 64);
    for (int y = 0; y < image.height(); y += stepY)
        for (int x = 0; x < image.width(); x += stepX)
            if (image.pixel(x, y) != first)
                return true;
    return false;
}

}  // namespace srs::widgets
