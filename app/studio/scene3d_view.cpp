#include "scene3d_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "srs/image/image_io.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"

namespace srs::studio {

namespace {

using srs::widgets::SceneCloudView;

const char* const kChannelNames[3] = {"H", "S", "V"};

QString noneText() {
    return Scene3dView::tr("none");
}

}  // namespace

Scene3dView::Scene3dView(QWidget* parent)
    : StudioView(parent),
      sceneCombo_(new QComboBox(this)),
      candidateCombo_(new QComboBox(this)),
      colourCombo_(new QComboBox(this)),
      caption_(new QLabel(this)),
      keypointCaption_(new QLabel(this)),
      cloud_(new srs::widgets::SceneCloudView(this)),
      image_(new srs::widgets::ImageView(this)) {
    nameWidgets();
    layOut();
    connectSignals();
    retranslate();
}

void Scene3dView::nameWidgets() {
    setObjectName(QStringLiteral("scene3dView"));
    sceneCombo_->setObjectName(QStringLiteral("scene3dScene"));
    sceneCombo_->setMinimumContentsLength(14);
    candidateCombo_->setObjectName(QStringLiteral("scene3dCandidate"));
    candidateCombo_->setMinimumContentsLength(14);
    colourCombo_->setObjectName(QStringLiteral("scene3dColouring"));
    colourCombo_->addItem(QString());
    colourCombo_->addItem(QString());
    caption_->setObjectName(QStringLiteral("scene3dCaption"));
    caption_->setWordWrap(true);
    keypointCaption_->setObjectName(QStringLiteral("scene3dKeypoint"));
    keypointCaption_->setWordWrap(true);
    cloud_->setObjectName(QStringLiteral("scene3dCloud"));
    image_->setObjectName(QStringLiteral("scene3dFrame"));
    reset_ = new QPushButton(this);
    reset_->setObjectName(QStringLiteral("scene3dResetCamera"));
    sceneLabel_ = new QLabel(this);
    sceneLabel_->setBuddy(sceneCombo_);
    candidateLabel_ = new QLabel(this);
    candidateLabel_->setBuddy(candidateCombo_);
    colourLabel_ = new QLabel(this);
    colourLabel_->setBuddy(colourCombo_);
}

void Scene3dView::layOut() {
    auto* controls = new QHBoxLayout;
    controls->addWidget(sceneLabel_);
    controls->addWidget(sceneCombo_);
    controls->addWidget(candidateLabel_);
    controls->addWidget(candidateCombo_);
    for (int c = 0; c < 3; ++c) {
        channels_[c] = new QCheckBox(QLatin1String(kChannelNames[c]), this);
        channels_[c]->setObjectName(
            QStringLiteral("scene3dChannel%1").arg(QLatin1String(kChannelNames[c])));
        channels_[c]->setChecked(true);
        controls->addWidget(channels_[c]);
    }
    controls->addWidget(colourLabel_);
    controls->addWidget(colourCombo_);
    controls->addWidget(reset_);
    controls->addStretch(1);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(keypointCaption_);
    rightLayout->addWidget(image_, 1);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(cloud_);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    splitter->setSizes({600, 400});  // scaled to the splitter's width: the 3-D view gets 60%

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addWidget(caption_);
    layout->addWidget(splitter, 1);
}

void Scene3dView::connectSignals() {
    for (int c = 0; c < 3; ++c)
        connect(channels_[c], &QCheckBox::toggled, this,
                [this, c](bool on) { cloud_->setChannelVisible(static_cast<Channel>(c), on); });
    auto choose = [this] {
        if (!database_ || sceneCombo_->currentIndex() < 0)
            return;
        const QString candidate =
            candidateCombo_->currentIndex() <= 0 ? QString() : candidateCombo_->currentText();
        showScene(sceneCombo_->currentText(), candidate);
    };
    connect(sceneCombo_, &QComboBox::currentIndexChanged, this, choose);
    connect(candidateCombo_, &QComboBox::currentIndexChanged, this, choose);
    connect(colourCombo_, &QComboBox::currentIndexChanged, this, [this](int index) {
        cloud_->setColouring(index == 1 ? SceneCloudView::Colouring::ByDepthLayer
                                        : SceneCloudView::Colouring::ByChannel);
        if (picked_)
            showKeypoint(picked_->scene, picked_->channel, picked_->row);
    });
    connect(reset_, &QPushButton::clicked, cloud_, &SceneCloudView::resetCamera);
    connect(cloud_, &SceneCloudView::keypointPicked, this, &Scene3dView::showKeypoint);
}

void Scene3dView::retranslate() {
    colourCombo_->setItemText(0, tr("channel"));
    colourCombo_->setItemText(1, tr("depth layer"));
    reset_->setText(tr("Reset camera"));
    sceneLabel_->setText(tr("Scene:"));
    candidateLabel_->setText(tr("Candidate:"));
    colourLabel_->setText(tr("Colour by:"));
    if (candidateCombo_->count() > 0)
        candidateCombo_->setItemText(0, noneText());
    if (picked_)
        showKeypoint(picked_->scene, picked_->channel, picked_->row);
    else
        keypointCaption_->setText(tr("Click a point to see its keypoint in the frame."));
}

void Scene3dView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

Scene3dView::~Scene3dView() = default;  // job_ waits for its worker

void Scene3dView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    job_.drop();  // drops a comparison still running
    busy_ = false;
    database_ = std::move(database);
    frames_.clear();
    references_.clear();
    frameErrors_.clear();
    match_.reset();
    picked_.reset();
    sceneIndex_ = candidateIndex_ = -1;
    cloud_->clear();
    image_->setImage({});
    {
        const QSignalBlocker a(sceneCombo_), b(candidateCombo_);
        sceneCombo_->clear();
        candidateCombo_->clear();
        candidateCombo_->addItem(noneText());
        if (database_)
            for (const auto& s : database_->scenes) {
                sceneCombo_->addItem(QString::fromStdString(s.name));
                candidateCombo_->addItem(QString::fromStdString(s.name));
            }
    }
    if (!database_ || database_->scenes.empty()) {
        caption_->setText(database_ ? tr("%1 has no scenes").arg(database_->path) : QString());
        return;
    }
    showScene(sceneName(0));
}

QString Scene3dView::sceneName(int index) const {
    if (!database_ || index < 0 || index >= int(database_->scenes.size()))
        return {};
    return QString::fromStdString(database_->scenes[std::size_t(index)].name);
}

QString Scene3dView::shownScene() const {
    return sceneName(sceneIndex_);
}

QString Scene3dView::shownCandidate() const {
    return sceneName(candidateIndex_);
}

void Scene3dView::fail(const QString& message) {
    lastError_ = message;
    caption_->setText(message);
    emit failed(message);
}

bool Scene3dView::showScene(const QString& name, const QString& candidate) {
    if (!database_) {
        fail(tr("No database is open"));
        return false;
    }
    const int index = database_->indexOf(name);
    if (index < 0 || index >= int(database_->scenes.size())) {
        fail(tr("No scene \"%1\" in %2").arg(name, database_->path));
        return false;
    }
    int other = -1;
    if (!candidate.isEmpty() && candidate != noneText() && candidate != QLatin1String("none")) {
        other = database_->indexOf(candidate);
        if (other < 0 || other >= int(database_->scenes.size())) {
            fail(tr("No candidate scene \"%1\" in %2").arg(candidate, database_->path));
            return false;
        }
    }
    lastError_.clear();
    {
        const QSignalBlocker a(sceneCombo_), b(candidateCombo_);
        sceneCombo_->setCurrentIndex(index);
        candidateCombo_->setCurrentIndex(other + 1);
    }
    job_.drop();  // a comparison of the previous pair is not shown
    const bool sameScene = index == sceneIndex_;
    sceneIndex_ = index;
    candidateIndex_ = other;
    match_.reset();
    picked_.reset();
    const SceneCell* loaded = nullptr;
    try {
        loaded = &referenceOf(index).cell;
        if (other >= 0)
            (void)referenceOf(other);  // read in this thread, before the worker compares
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
        return false;
    }
    const SceneCell& cell = *loaded;
    if (!sameScene || cloud_->hasCandidate() || !cloud_->hasScene())
        cloud_->setScene(cell);
    showFrame(index, nullptr, 0);
    keypointCaption_->setText(tr("Click a point to see its keypoint in the frame."));
    const QString counts =
        tr("%1: %2 H, %3 S, %4 V keypoints%5")
            .arg(name)
            .arg(cell.channel(Channel::H).size())
            .arg(cell.channel(Channel::S).size())
            .arg(cell.channel(Channel::V).size())
            .arg(cell.hasDepth ? tr(", %1 depth layers").arg(cloud_->depthLayerCount(0))
                               : tr(", no depth (z = 0)"));
    if (other < 0) {
        busy_ = false;
        caption_->setText(counts);
        emit finished(counts);
        return true;
    }
    busy_ = true;
    const QString otherName = sceneName(other);
    caption_->setText(tr("%1 — matching with %2 …").arg(counts, otherName));
    emit started(tr("Matching %1 with %2").arg(name, otherName));
    const Parameters parameters = database_->parameters(index);
    const ReferenceScene sceneReference = referenceOf(index), otherReference = referenceOf(other);
    job_.start<Scene3dMatch>(
        otherName,
        [sceneReference, otherReference, parameters](const JobStep&) {
            return matchForCloud(sceneReference.cell, otherReference, parameters);
        },
        [this](Scene3dMatch out) { done(std::make_shared<Scene3dMatch>(std::move(out))); });
    return true;
}

void Scene3dView::done(std::shared_ptr<Scene3dMatch> out) {
    if (!database_)
        return;
    busy_ = false;
    if (!out->error.isEmpty()) {
        fail(out->error);
        return;
    }
    match_ = out;
    cloud_->setCandidate(referenceOf(candidateIndex_).cell, out->correspondences);
    std::array<int, 3> verified{};
    for (const auto& m : out->correspondences)
        ++verified[std::size_t(m.channel)];
    const QString message =
        tr("%1 (left) | %2 (right): %3 verified correspondences (H %4/%5, S %6/%7, V %8/%9 "
           "verified/matched), compared in %10 ms")
            .arg(shownScene(), shownCandidate())
            .arg(out->correspondences.size())
            .arg(verified[0])
            .arg(out->matchesPerChannel[0])
            .arg(verified[1])
            .arg(out->matchesPerChannel[1])
            .arg(verified[2])
            .arg(out->matchesPerChannel[2])
            .arg(out->milliseconds, 0, 'f', 1);
    caption_->setText(message);
    emit finished(message);
}

const cv::Mat& Scene3dView::frame(int sceneIndex) {
    auto it = frames_.find(sceneIndex);
    if (it != frames_.end())
        return it->second;
    cv::Mat image;
    const auto& paths = database_->scenes[std::size_t(sceneIndex)].framePaths;
    try {
        if (paths.empty())
            frameErrors_[sceneIndex] = tr("the scene records no frame");
        else
            image = readImage(paths[0]).bgr;
    } catch (const std::exception& e) {
        frameErrors_[sceneIndex] = QString::fromStdString(e.what());
    }
    return frames_[sceneIndex] = image;
}

const ReferenceScene& Scene3dView::referenceOf(int index) {
    auto it = references_.find(index);
    if (it == references_.end())
        it = references_.emplace(index, database_->reference(index)).first;
    return it->second;
}

void Scene3dView::showFrame(int sceneIndex, const SceneKeypoint* marked, int channel) {
    const cv::Mat& source = frame(sceneIndex);
    cv::Mat canvas;
    if (!source.empty()) {
        canvas = source.clone();
    } else {
        // no readable frame: a dark canvas of the frame's size still locates the keypoint
        const cv::Size size = referenceOf(sceneIndex).cell.frameSize;
        canvas = cv::Mat(std::max(size.height, 1), std::max(size.width, 1), CV_8UC3,
                         cv::Scalar(40, 36, 32));
    }
    if (marked) {
        const QColor c = SceneCloudView::channelColour(static_cast<Channel>(channel));
        const cv::Scalar bgr(c.blue(), c.green(), c.red());
        const cv::Point centre(int(std::lround(marked->x)), int(std::lround(marked->y)));
        const int radius = std::max(6, int(std::lround(2.5 * marked->scale)));
        const int thickness = std::max(2, canvas.cols / 400);
        cv::circle(canvas, centre, radius + thickness, cv::Scalar(0, 0, 0), thickness + 2,
                   cv::LINE_AA);
        cv::circle(canvas, centre, radius, bgr, thickness, cv::LINE_AA);
        cv::drawMarker(canvas, centre, bgr, cv::MARKER_CROSS, radius, std::max(1, thickness / 2),
                       cv::LINE_AA);
    }
    image_->setImage(srs::widgets::matToImage(canvas));
}

void Scene3dView::showKeypoint(int scene, int channel, int row) {
    if (!database_ || channel < 0 || channel > 2)
        return;
    const int index = scene == 0 ? sceneIndex_ : candidateIndex_;
    if (index < 0)
        return;
    const SceneCell& cell = referenceOf(index).cell;
    const auto& rows = cell.channel(static_cast<Channel>(channel)).keypoints;
    if (row < 0 || row >= int(rows.size()))
        return;
    picked_ = Pick{scene, channel, row};
    const SceneKeypoint& k = rows[std::size_t(row)];
    showFrame(index, &k, channel);
    const auto layers = srs::widgets::depthLayersOf(cell);
    QString text =
        tr("<b>%1</b> %2 row %3: x %4, y %5, d_prox %6 (layer %7 of %8), scale %9, "
           "strength %10")
            .arg(sceneName(index).toHtmlEscaped())
            .arg(QLatin1String(kChannelNames[channel]))
            .arg(row)
            .arg(double(k.x), 0, 'f', 1)
            .arg(double(k.y), 0, 'f', 1)
            .arg(double(k.dProx), 0, 'f', 3)
            .arg(layers.layer[std::size_t(channel)][std::size_t(row)] < 0
                     ? QStringLiteral("—")  // z unknown: in no layer
                     : QString::number(layers.layer[std::size_t(channel)][std::size_t(row)] + 1))
            .arg(layers.count)
            .arg(double(k.scale), 0, 'f', 2)
            .arg(double(k.strength), 0, 'g', 4);
    if (!cell.hasDepth)
        text += tr(" — no depth in this scene");
    if (const auto e = frameErrors_.find(index); e != frameErrors_.end())
        text += tr(" — frame unreadable (%1)").arg(e->second.toHtmlEscaped());
    keypointCaption_->setText(text);
}

}  // namespace srs::studio
