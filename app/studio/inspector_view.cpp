#include "inspector_view.hpp"

#include <QCheckBox>
#include <QCoreApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include "srs/widgets/image_view.hpp"

namespace srs::studio {

InspectorView::InspectorView(QWidget* parent)
    : StudioView(parent),
      scenes_(new QListWidget(this)),
      stages_(new QListWidget(this)),
      view_(new srs::widgets::ImageView(this)),
      compare_(new srs::widgets::ImageView(this)),
      compareToggle_(new QCheckBox(this)),
      caption_(new QLabel(this)),
      title_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(this)),
      scenesLabel_(new QLabel(this)) {
    nameWidgets();
    layOut();
    connectSignals();
    retranslate();
}

void InspectorView::nameWidgets() {
    setObjectName(QStringLiteral("inspectorView"));
    scenes_->setObjectName(QStringLiteral("sceneList"));
    scenes_->setIconSize({96, 72});
    scenes_->setMaximumWidth(240);
    stages_->setObjectName(QStringLiteral("stageList"));
    stages_->setViewMode(QListView::IconMode);
    stages_->setIconSize({112, 84});
    stages_->setGridSize({150, 118});
    stages_->setResizeMode(QListView::Adjust);
    stages_->setMovement(QListView::Static);
    stages_->setWordWrap(true);
    stages_->setMinimumWidth(320);
    view_->setObjectName(QStringLiteral("inspectorImage"));
    caption_->setObjectName(QStringLiteral("stageCaption"));
    caption_->setWordWrap(true);
    title_->setObjectName(QStringLiteral("inspectorTitle"));
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    progress_->setObjectName(QStringLiteral("inspectorProgress"));
    progress_->setRange(0, 0);
    progress_->setMaximumWidth(200);
    progress_->hide();
    cancel_->setObjectName(QStringLiteral("inspectorCancel"));
    cancel_->hide();
    compare_->setObjectName(QStringLiteral("compareImage"));
    compare_->hide();
    compareToggle_->setObjectName(QStringLiteral("compareToggle"));
}

void InspectorView::layOut() {
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(scenesLabel_);
    leftLayout->addWidget(scenes_, 1);
    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(compareToggle_);
    head->addWidget(progress_);
    head->addWidget(cancel_);
    rightLayout->addLayout(head);
    auto* views = new QSplitter(Qt::Horizontal, right);
    views->addWidget(view_);
    views->addWidget(compare_);
    rightLayout->addWidget(views, 1);
    rightLayout->addWidget(caption_);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(left);
    splitter->addWidget(stages_);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setStretchFactor(2, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);
}

void InspectorView::connectSignals() {
    connect(scenes_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0)
            inspect(row);
    });
    connect(stages_, &QListWidget::currentRowChanged, this, &InspectorView::showPicture);
    connect(cancel_, &QPushButton::clicked, this, &InspectorView::cancel);
    connect(compareToggle_, &QCheckBox::toggled, this, &InspectorView::setCompareVisible);
    connect(view_, &srs::widgets::ImageView::viewChanged, this,
            [this] { synchronise(view_, compare_); });
    connect(compare_, &srs::widgets::ImageView::viewChanged, this,
            [this] { synchronise(compare_, view_); });
    job_.attach(progress_, nullptr);  // Cancel drops the encoding's result (cancel())
}

void InspectorView::retranslate() {
    compareToggle_->setText(tr("beside f1"));
    compareToggle_->setToolTip(tr("Show f1 beside the stage, zoom and pan synchronised"));
    cancel_->setText(tr("Cancel"));
    scenesLabel_->setText(tr("Reference scenes"));
    if (database_) {
        for (int i = 0; i < scenes_->count() && i < int(database_->scenes.size()); ++i)
            scenes_->item(i)->setText(sceneText(i));
        if (!busy_ && pictures_.empty() && lastError_.isEmpty())
            title_->setText(tr("%1 — pick a scene").arg(database_->path));
    }
}

void InspectorView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

QString InspectorView::sceneText(int index) const {
    const auto& s = database_->scenes[std::size_t(index)];
    return tr("%1\n%2 keypoints%3")
        .arg(QString::fromStdString(s.name))
        .arg(s.keypoints)
        .arg(s.hasDepth ? tr(", depth") : QString());
}

void InspectorView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    database_ = std::move(database);
    const QSignalBlocker block(scenes_);
    scenes_->clear();
    stages_->clear();
    pictures_.clear();
    view_->setImage({});
    caption_->clear();
    title_->setText(database_ ? tr("%1 — pick a scene").arg(database_->path) : QString());
    if (!database_)
        return;
    // thumbnails are read one by one: up to kInspectorThumbnails scenes (a large
    // database's list is names only, and opens at once)
    const bool icons = database_->scenes.size() <= kInspectorThumbnails;
    for (std::size_t i = 0; i < database_->scenes.size(); ++i) {
        auto* item = new QListWidgetItem(sceneText(int(i)));
        if (icons)
            item->setIcon(QIcon(QPixmap::fromImage(database_->thumbnail(int(i)))));
        scenes_->addItem(item);
    }
}

bool InspectorView::inspect(const QString& name) {
    if (!database_)
        return false;
    const int index = database_->indexOf(name);
    if (index < 0)
        return false;
    const QSignalBlocker block(scenes_);
    scenes_->setCurrentRow(index);
    inspect(index);
    return true;
}

void InspectorView::inspect(int index) {
    if (!database_ || index < 0 || index >= int(database_->scenes.size()))
        return;
    const auto& summary = database_->scenes[index];
    startInspection(summary.framePaths, QString::fromStdString(summary.name),
                    database_->parameters(index));
}

void InspectorView::inspectFrames(const QStringList& frames, const QString& label,
                                  const QString& stage) {
    std::vector<std::string> paths;
    for (const auto& f : frames)
        if (!f.isEmpty())
            paths.push_back(f.toStdString());
    {
        const QSignalBlocker block(scenes_);
        scenes_->clearSelection();  // not a reference of the list
        scenes_->setCurrentRow(-1);
    }
    startInspection(std::move(paths), label,
                    database_ ? database_->databaseParameters().parameters : Parameters{}, stage);
}

void InspectorView::startInspection(std::vector<std::string> frames, const QString& name,
                                    const Parameters& parameters, const QString& stage) {
    pendingStage_ = stage;
    busy_ = true;
    lastError_.clear();
    title_->setText(tr("%1 — encoding…").arg(name));
    cancel_->show();
    emit started(tr("Encoding %1 from its frames").arg(name));
    job_.start<SceneInspection>(
        name,
        [frames, parameters, name](const JobStep&) {
            return inspectScene(frames, name, parameters);
        },
        [this](SceneInspection result) { done(std::move(result)); });
}

void InspectorView::cancel() {
    if (!busy_)
        return;
    job_.drop();  // the running encoding's result will be dropped
    busy_ = false;
    cancel_->hide();
    title_->setText(tr("cancelled"));
    emit finished(tr("Encoding cancelled"));
}

void InspectorView::done(SceneInspection inspection) {
    const SceneInspection* result = &inspection;
    busy_ = false;
    cancel_->hide();
    if (!result->error.isEmpty()) {
        lastError_ = result->error;
        title_->setText(tr("%1 — cannot encode").arg(result->scene));
        caption_->setText(result->error);
        emit failed(result->error);
        return;
    }
    pictures_ = result->pictures;
    stages_->clear();
    for (const auto& p : pictures_) {
        auto* item =
            new QListWidgetItem(QIcon(QPixmap::fromImage(p.image.scaled(
                                    112, 84, Qt::KeepAspectRatio, Qt::SmoothTransformation))),
                                p.title);
        item->setToolTip(p.group + QStringLiteral(": ") + p.caption);
        stages_->addItem(item);
    }
    QString warnings;
    for (const auto& w : result->warnings) {
        warnings += QStringLiteral("<br>⚠ ") + QString::fromStdString(w).toHtmlEscaped();
        emit warned(tr("%1: %2").arg(result->scene, QString::fromStdString(w)));
    }
    title_->setText(tr("%1 — %2 stages, encoded in %3 ms")
                        .arg(result->scene)
                        .arg(pictures_.size())
                        .arg(result->milliseconds, 0, 'f', 0));
    if (!(!pendingStage_.isEmpty() && showStage(pendingStage_)) &&
        !showStage(QStringLiteral("S_dm")))
        stages_->setCurrentRow(0);
    pendingStage_.clear();
    if (!warnings.isEmpty())
        caption_->setText(caption_->text() + warnings);
    emit finished(tr("Encoded %1 (%2 ms)").arg(result->scene).arg(result->milliseconds, 0, 'f', 0));
}

void InspectorView::setCompareVisible(bool on) {
    if (compareToggle_->isChecked() != on) {
        const QSignalBlocker block(compareToggle_);
        compareToggle_->setChecked(on);
    }
    compare_->setVisible(on);
    if (!on)
        return;
    compare_->setImage(pictures_.empty() ? QImage() : pictures_.front().image);
    QCoreApplication::processEvents();  // lay the two views out before matching them
    view_->fitToWindow();
    synchronise(view_, compare_);
}

void InspectorView::synchronise(srs::widgets::ImageView* from, srs::widgets::ImageView* to) {
    // Same canvas position <-> same place of the scene: image sizes may differ
    // (maps at the working size), so the zoom is scaled by the width ratio.
    if (syncing_ || compare_->isHidden() || from->image().isNull() || to->image().isNull())
        return;
    syncing_ = true;
    const double ratio = double(from->image().width()) / to->image().width();
    to->setView(from->zoom() * ratio, from->offset());
    syncing_ = false;
}

bool InspectorView::showStage(const QString& title) {
    for (std::size_t i = 0; i < pictures_.size(); ++i) {
        if (pictures_[i].title == title) {
            stages_->setCurrentRow(int(i));
            showPicture(int(i));
            return true;
        }
    }
    return false;
}

void InspectorView::showPicture(int row) {
    if (row < 0 || row >= int(pictures_.size()))
        return;
    const auto& p = pictures_[row];
    view_->setImage(p.image, p.values, p.valueName);
    synchronise(view_, compare_);
    if (p.colourMap >= 0)
        view_->setLegend(p.colourMap, p.minimum, p.maximum,
                         p.valueName.isEmpty() ? p.title : p.valueName);
    else
        view_->clearLegend();
    caption_->setText(QStringLiteral("<b>%1</b> — %2: %3")
                          .arg(p.title.toHtmlEscaped(), p.group, p.caption.toHtmlEscaped()));
}

}  // namespace srs::studio
