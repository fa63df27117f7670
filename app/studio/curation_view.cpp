#include "curation_view.hpp"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTableView>
#include <QTableWidget>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <iterator>
#include <optional>

#include "curation_commands.hpp"
#include "srs/error.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/session/scene_reencoding.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/scene_library_model.hpp"

namespace srs::studio {

CurationView::CurationView(QWidget* parent)
    : StudioView(parent),
      model_(new srs::widgets::SceneLibraryModel(this)),
      proxy_(new srs::widgets::SceneFilterProxy(this)),
      pages_(new QStackedWidget(this)),
      layouts_(new QStackedWidget(this)),
      grid_(new QListView(this)),
      list_(new QTableView(this)),
      search_(new QLineEdit(this)),
      tagFilter_(new QComboBox(this)),
      layoutToggle_(new QToolButton(this)),
      title_(new QLabel(this)),
      detailsTitle_(new QLabel(this)),
      placeEdit_(new QLineEdit(this)),
      tagsEdit_(new QLineEdit(this)),
      notesEdit_(new QPlainTextEdit(this)),
      applyDetails_(new QPushButton(this)),
      reviewTitle_(new QLabel(this)),
      reviewTable_(new QTableWidget(this)),
      reviewMatch_(new srs::widgets::ImageView(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(this)) {
    setAcceptDrops(true);  // images, a folder or a manifest dropped: an import
    setObjectName(QStringLiteral("curationView"));
    proxy_->setSourceModel(model_);
    proxy_->setDynamicSortFilter(true);

    search_->setObjectName(QStringLiteral("curationSearch"));
    search_->setClearButtonEnabled(true);
    tagFilter_->setObjectName(QStringLiteral("curationTagFilter"));
    layoutToggle_->setObjectName(QStringLiteral("curationLayout"));
    title_->setObjectName(QStringLiteral("curationTitle"));
    prepareProgress(progress_, cancel_, QStringLiteral("curation"));

    pages_->addWidget(buildLibraryPage());
    pages_->addWidget(buildReviewPage());

    auto* layout = new QVBoxLayout(this);
    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(progress_);
    head->addWidget(cancel_);
    layout->addLayout(head);
    buildToolbar();
    auto* filters = new QHBoxLayout;
    filters->addWidget(search_, 2);
    tagLabel_ = new QLabel(this);
    tagLabel_->setBuddy(tagFilter_);
    filters->addWidget(tagLabel_);
    filters->addWidget(tagFilter_, 1);
    filters->addWidget(layoutToggle_);
    layout->addLayout(filters);
    layout->addWidget(pages_, 1);

    connect(search_, &QLineEdit::textChanged, this, &CurationView::setSearchText);
    connect(tagFilter_, &QComboBox::currentIndexChanged, this,
            [this](int i) { proxy_->setRequiredTag(tagFilter_->itemData(i).toString()); });
    connect(layoutToggle_, &QToolButton::clicked, this,
            [this] { setLibraryLayout(layout_ == Layout::Grid ? Layout::List : Layout::Grid); });
    connect(grid_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &CurationView::showDetails);
    connect(applyDetails_, &QPushButton::clicked, this, &CurationView::applyDetails);
    connect(cancel_, &QPushButton::clicked, this, &CurationView::cancel);
    connect(reviewTable_, &QTableWidget::currentCellChanged, this,
            [this](int row, int, int, int) { showReviewMatch(row); });
    connect(reviewTable_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == Add && item->row() < int(candidates_.size()))
            candidates_[std::size_t(item->row())].add = item->checkState() == Qt::Checked;
    });
    job_.attach(progress_, cancel_, title_);
    connect(&job_, &StudioJob::failed, this, [this](const QString& message) {
        stopBusy();
        fail(message);
    });
    retranslate();
}

QWidget* CurationView::buildLibraryPage() {
    grid_->setObjectName(QStringLiteral("curationGrid"));
    grid_->setModel(proxy_);
    grid_->setViewMode(QListView::IconMode);
    grid_->setIconSize(QSize(160, 120));
    grid_->setGridSize(QSize(184, 160));
    grid_->setResizeMode(QListView::Adjust);
    grid_->setMovement(QListView::Static);
    // every cell has the grid size: the view asks only the rows it shows for their
    // thumbnails (read lazily from the database), not all 10,000
    grid_->setUniformItemSizes(true);
    grid_->setWordWrap(true);
    grid_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    grid_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    list_->setObjectName(QStringLiteral("curationList"));
    list_->setModel(proxy_);
    list_->setSelectionModel(grid_->selectionModel());  // one selection, two layouts
    list_->setSelectionBehavior(QAbstractItemView::SelectRows);
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    list_->setSortingEnabled(true);
    list_->sortByColumn(srs::widgets::SceneLibraryModel::Name, Qt::AscendingOrder);
    list_->setIconSize(QSize(48, 36));
    list_->verticalHeader()->setDefaultSectionSize(40);
    list_->verticalHeader()->hide();
    list_->horizontalHeader()->setStretchLastSection(true);
    layouts_->addWidget(grid_);
    layouts_->addWidget(list_);

    // the details of the current scene
    auto* details = new QWidget(this);
    auto* form = new QFormLayout(details);
    detailsTitle_->setObjectName(QStringLiteral("curationDetailsTitle"));
    detailsTitle_->setWordWrap(true);
    placeEdit_->setObjectName(QStringLiteral("curationPlace"));
    tagsEdit_->setObjectName(QStringLiteral("curationTags"));
    notesEdit_->setObjectName(QStringLiteral("curationNotes"));
    applyDetails_->setObjectName(QStringLiteral("curationApply"));
    form->addRow(detailsTitle_);
    for (QWidget* field : {static_cast<QWidget*>(placeEdit_), static_cast<QWidget*>(tagsEdit_),
                           static_cast<QWidget*>(notesEdit_)}) {
        auto* label = new QLabel(details);
        label->setBuddy(field);
        form->addRow(label, field);
        formLabels_.push_back(label);
    }
    form->addRow(applyDetails_);
    details->setMinimumWidth(260);

    auto* libraryPage = new QSplitter(Qt::Horizontal, this);
    libraryPage->addWidget(layouts_);
    libraryPage->addWidget(details);
    libraryPage->setStretchFactor(0, 3);
    libraryPage->setStretchFactor(1, 1);

    return libraryPage;
}

QWidget* CurationView::buildReviewPage() {
    // the import review
    auto* reviewPage = new QWidget(this);
    auto* reviewLayout = new QVBoxLayout(reviewPage);
    reviewTitle_->setObjectName(QStringLiteral("curationReviewTitle"));
    reviewTitle_->setWordWrap(true);
    reviewTable_->setObjectName(QStringLiteral("curationReviewTable"));
    reviewTable_->setColumnCount(ReviewColumnCount);
    reviewTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    reviewTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    reviewTable_->horizontalHeader()->setStretchLastSection(true);
    reviewTable_->verticalHeader()->hide();
    reviewMatch_->setObjectName(QStringLiteral("curationReviewMatch"));
    auto* reviewSplit = new QSplitter(Qt::Vertical, reviewPage);
    reviewSplit->addWidget(reviewTable_);
    reviewSplit->addWidget(reviewMatch_);
    auto* reviewButtons = new QHBoxLayout;
    auto* addChecked = new QPushButton(reviewPage);
    addChecked->setObjectName(QStringLiteral("curationCommit"));
    texts_.push_back({addChecked, QT_TR_NOOP("Add the checked scenes"), nullptr});
    auto* discard = new QPushButton(reviewPage);
    texts_.push_back({discard, QT_TR_NOOP("Discard"), nullptr});
    discard->setObjectName(QStringLiteral("curationDiscard"));
    reviewButtons->addStretch(1);
    reviewButtons->addWidget(discard);
    reviewButtons->addWidget(addChecked);
    reviewLayout->addWidget(reviewTitle_);
    reviewLayout->addWidget(reviewSplit, 1);
    reviewLayout->addLayout(reviewButtons);

    connect(addChecked, &QPushButton::clicked, this, &CurationView::commitReview);
    connect(discard, &QPushButton::clicked, this, &CurationView::discardReview);
    return reviewPage;
}

void CurationView::retranslate() {
    applyDetails_->setText(tr("Apply"));
    cancel_->setText(tr("Cancel"));
    search_->setPlaceholderText(tr("Search name, place, tag, notes"));
    layoutToggle_->setText(layout_ == Layout::Grid ? tr("List") : tr("Grid"));
    layoutToggle_->setToolTip(tr("Thumbnails in a grid, or a list with every column"));
    tagsEdit_->setPlaceholderText(tr("comma-separated"));
    tagLabel_->setText(tr("tag"));
    const char* const formTexts[] = {QT_TR_NOOP("Place"), QT_TR_NOOP("Tags"), QT_TR_NOOP("Notes")};
    for (std::size_t i = 0; i < formLabels_.size() && i < std::size(formTexts); ++i)
        formLabels_[i]->setText(tr(formTexts[i]));
    reviewTable_->setHorizontalHeaderLabels(
        {tr("add"), tr("name"), tr("frames"), tr("N_d"), tr("is this a new place?")});
    for (const auto& t : texts_) {
        t.button->setText(tr(t.text));
        if (t.tip)
            t.button->setToolTip(tr(t.tip));
    }
    if (tagFilter_->count() > 0)
        tagFilter_->setItemText(0, tr("(any)"));
    if (!database_)
        title_->setText(tr("File ▸ New database… or Open database… to curate one"));
    else if (!busy_ && pages_->currentIndex() == 0)
        title_->setText(libraryTitle());
    updateDetailsTitle();
}

void CurationView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

QString CurationView::libraryTitle() const {
    return tr("%1 — %n scene(s)", nullptr, int(database_->scenes.size())).arg(database_->path);
}

CurationView::~CurationView() = default;  // job_ waits for its worker

void CurationView::buildToolbar() {
    auto* bar = new QHBoxLayout;
    auto button = [&](const char* text, const QString& name, const char* tip,
                      void (CurationView::*slot)()) {
        auto* b = new QPushButton(this);
        b->setObjectName(name);
        texts_.push_back({b, text, tip});
        connect(b, &QPushButton::clicked, this, slot);
        bar->addWidget(b);
        return b;
    };
    button(QT_TR_NOOP("Import images…"), QStringLiteral("importImages"),
           QT_TR_NOOP("One image (a single frame) or two (a sideways pair: f1 then f2)"),
           &CurationView::chooseAndImportFiles);
    button(QT_TR_NOOP("Import folder…"), QStringLiteral("importFolder"),
           QT_TR_NOOP("A folder of scenes named by a pattern, e.g. *_left.* / *_right.* or "
                      "*/view1.* / */view5.*"),
           &CurationView::chooseAndImportFolder);
    button(QT_TR_NOOP("Import manifest…"), QStringLiteral("importManifest"),
           QT_TR_NOOP("The references of a recognition manifest"),
           &CurationView::chooseAndImportManifest);
    auto* review = new QCheckBox(this);
    review->setObjectName(QStringLiteral("curationReviewImports"));
    review->setChecked(true);
    texts_.push_back(
        {review, QT_TR_NOOP("review"),
         QT_TR_NOOP("Checked: examine the imports first and choose what to add (scenes matching "
                    "an existing reference are unchecked). Unchecked: add each new place as soon "
                    "as it is encoded, skip those matching a reference.")});
    connect(review, &QCheckBox::toggled, this,
            [this](bool on) { policy_ = on ? ImportPolicy::Review : ImportPolicy::AddNewPlaces; });
    bar->addWidget(review);
    bar->addSpacing(12);
    button(QT_TR_NOOP("Rename…"), QStringLiteral("renameScene"),
           QT_TR_NOOP("Rename the current scene (F2)"), &CurationView::renameSelected)
        ->setShortcut(QKeySequence(Qt::Key_F2));
    button(QT_TR_NOOP("Tag…"), QStringLiteral("tagScenes"),
           QT_TR_NOOP("Add tags to the selected scenes"), &CurationView::tagSelected);
    button(QT_TR_NOOP("Delete"), QStringLiteral("deleteScenes"),
           QT_TR_NOOP("Delete the selected scenes (Del)"), &CurationView::removeSelected)
        ->setShortcut(QKeySequence::Delete);
    button(QT_TR_NOOP("Re-encode…"), QStringLiteral("reencodeScenes"),
           QT_TR_NOOP("Re-encode the selected scenes from their frames with other parameters"),
           &CurationView::chooseAndReencode);
    bar->addSpacing(12);
    auto* undo = new QPushButton(this);
    undo->setObjectName(QStringLiteral("curationUndo"));
    texts_.push_back({undo, QT_TR_NOOP("Undo"), nullptr});
    auto* redo = new QPushButton(this);
    redo->setObjectName(QStringLiteral("curationRedo"));
    texts_.push_back({redo, QT_TR_NOOP("Redo"), nullptr});
    connect(undo, &QPushButton::clicked, this, [this] {
        if (session_)
            session_->undoStack()->undo();
    });
    connect(redo, &QPushButton::clicked, this, [this] {
        if (session_)
            session_->undoStack()->redo();
    });
    bar->addWidget(undo);
    bar->addWidget(redo);
    bar->addStretch(1);
    qobject_cast<QVBoxLayout*>(layout())->addLayout(bar);
}

QUndoStack* CurationView::undoStack() const {
    return session_ ? session_->undoStack() : nullptr;
}

void CurationView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    database_ = std::move(database);
    if (database_ && (!session_ || session_->path() != database_->path)) {
        if (busy_)
            cancel();
        try {
            session_ = std::make_unique<CurationSession>(database_->path);
            connect(session_.get(), &CurationSession::changed, this,
                    [this] { emit databaseChanged(session_->path(), session_->takeTouched()); });
            connect(session_.get(), &CurationSession::failed, this, &CurationView::fail);
        } catch (const std::exception& e) {
            session_.reset();
            fail(QString::fromStdString(e.what()));
        }
        candidates_.clear();
        pages_->setCurrentIndex(0);
    }
    if (!database_)
        session_.reset();
    refreshModel();
}

void CurationView::refreshModel() {
    const auto selected = selectedIds();
    std::vector<srs::widgets::SceneLibraryEntry> entries;
    if (database_) {
        for (std::size_t i = 0; i < database_->scenes.size(); ++i) {
            const auto& s = database_->scenes[i];
            srs::widgets::SceneLibraryEntry e;
            e.id = s.id;
            e.name = QString::fromStdString(s.name);
            e.place = QString::fromStdString(s.place);
            for (const auto& t : s.tags)
                e.tags << QString::fromStdString(t);
            e.notes = QString::fromStdString(s.notes);
            for (const auto& f : s.framePaths)
                e.frames << QString::fromStdString(f);
            e.created = QString::fromStdString(s.created);
            e.keypoints = int(s.keypoints);
            e.hasDepth = s.hasDepth;
            entries.push_back(std::move(e));
        }
    }
    if (database_) {
        const std::weak_ptr<const StudioDatabase> database = database_;
        model_->setThumbnailSource([database](std::int64_t id) {
            const auto db = database.lock();
            const int index = db ? db->indexOfId(id) : -1;
            return index < 0 ? QImage() : db->thumbnail(index);
        });
    }
    model_->setEntries(std::move(entries));
    {
        const QSignalBlocker block(tagFilter_);
        const QString current = tagFilter_->currentData().toString();
        tagFilter_->clear();
        tagFilter_->addItem(tr("(any)"), QString());
        for (const QString& t : model_->allTags())
            tagFilter_->addItem(t, t);
        const int index = tagFilter_->findData(current);
        tagFilter_->setCurrentIndex(index < 0 ? 0 : index);
        proxy_->setRequiredTag(tagFilter_->currentData().toString());
    }
    if (!busy_ && database_)
        title_->setText(libraryTitle());
    select(selected);
    showDetails();
}

std::vector<std::int64_t> CurationView::selectedIds() const {
    std::vector<std::int64_t> ids;
    for (const QModelIndex& index : grid_->selectionModel()->selectedIndexes())
        if (index.column() == srs::widgets::SceneLibraryModel::Name)
            ids.push_back(index.data(srs::widgets::SceneLibraryModel::IdRole).toLongLong());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

void CurationView::select(const std::vector<std::int64_t>& ids) {
    QItemSelection selection;
    for (const auto id : ids) {
        const int row = model_->rowOf(id);
        if (row < 0)
            continue;
        const QModelIndex index = proxy_->mapFromSource(model_->index(row, 0));
        if (index.isValid())
            selection.select(
                index, index.siblingAtColumn(srs::widgets::SceneLibraryModel::ColumnCount - 1));
    }
    grid_->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
}

void CurationView::setLibraryLayout(Layout layout) {
    layout_ = layout;
    layouts_->setCurrentIndex(layout == Layout::Grid ? 0 : 1);
    layoutToggle_->setText(layout == Layout::Grid ? tr("List") : tr("Grid"));
    if (layout == Layout::List)
        list_->resizeColumnsToContents();
}

void CurationView::setSearchText(const QString& text) {
    if (search_->text() != text) {
        const QSignalBlocker block(search_);
        search_->setText(text);
    }
    proxy_->setSearchText(text);
}

void CurationView::setTagFilter(const QString& tag) {
    const int index = tagFilter_->findData(tag);
    tagFilter_->setCurrentIndex(index < 0 ? 0 : index);
    proxy_->setRequiredTag(index < 0 ? QString() : tag);
}

int CurationView::visibleCount() const {
    return proxy_->rowCount();
}

void CurationView::updateDetailsTitle() {
    const auto ids = selectedIds();
    const int row = ids.empty() ? -1 : model_->rowOf(ids.front());
    if (row < 0) {
        detailsTitle_->setText(ids.empty() ? tr("No scene selected") : QString());
        return;
    }
    const auto& e = model_->entries()[std::size_t(row)];
    detailsTitle_->setText(
        tr("<b>%1</b> — %2, N_d = %3%4")
            .arg(e.name.toHtmlEscaped(), e.hasDepth ? tr("pair") : tr("single frame"))
            .arg(e.keypoints)
            .arg(ids.size() > 1 ? tr(" (%n selected)", nullptr, int(ids.size())) : QString()));
}

void CurationView::showDetails() {
    const auto ids = selectedIds();
    const int row = ids.empty() ? -1 : model_->rowOf(ids.front());
    const bool one = row >= 0;
    for (QWidget* w : {static_cast<QWidget*>(placeEdit_), static_cast<QWidget*>(tagsEdit_),
                       static_cast<QWidget*>(notesEdit_), static_cast<QWidget*>(applyDetails_)})
        w->setEnabled(one && session_ != nullptr);
    updateDetailsTitle();
    if (!one) {
        placeEdit_->clear();
        tagsEdit_->clear();
        notesEdit_->clear();
        return;
    }
    const auto& e = model_->entries()[std::size_t(row)];
    placeEdit_->setText(e.place);
    tagsEdit_->setText(e.tags.join(QStringLiteral(", ")));
    notesEdit_->setPlainText(e.notes);
}

void CurationView::applyDetails() {
    const auto ids = selectedIds();
    if (ids.empty() || !session_)
        return;
    const int row = model_->rowOf(ids.front());
    if (row < 0)
        return;
    const auto e = model_->entries()[std::size_t(row)];
    session_->undoStack()->beginMacro(tr("Edit “%1”").arg(e.name));
    if (placeEdit_->text() != e.place)
        setScenePlace(e.id, placeEdit_->text());
    if (joinTags(splitTags(tagsEdit_->text())) != e.tags.join(QStringLiteral(", ")))
        setSceneTags(e.id, tagsEdit_->text());
    if (notesEdit_->toPlainText() != e.notes)
        setSceneNotes(e.id, notesEdit_->toPlainText());
    session_->undoStack()->endMacro();
}

}  // namespace srs::studio
