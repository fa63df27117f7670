#pragma once
// Hand curation of the open reference database: the scenes as thumbnails in
// a grid or as a list with their columns, search and tag filter; import (one
// or two images, a folder of pairs by a naming pattern, the references of a
// manifest) with the "is this a new place?" review; rename, tags, notes,
// place, delete, re-encode the selection with other parameters — every edit
// undoable (QUndoStack) and one database transaction.
#include <QWidget>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "curation_session.hpp"
#include "scene_import_job.hpp"
#include "srs/session/scene_reencoding.hpp"
#include "studio_database.hpp"
#include "studio_job.hpp"
#include "studio_view.hpp"

class QAbstractButton;
class QComboBox;
class QLabel;
class QLineEdit;
class QListView;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableView;
class QTableWidget;
class QToolButton;

namespace srs::widgets {
class ImageView;
class SceneFilterProxy;
class SceneLibraryModel;
}  // namespace srs::widgets

namespace srs::studio {

class CurationView : public StudioView {
    Q_OBJECT
  public:
    /// What happens after an import was examined.
    enum class ImportPolicy {
        Review,        ///< show the review; the user adds (the GUI default)
        AddNewPlaces,  ///< add what matches no reference, skip the rest
        AddAll,        ///< add everything that could be encoded (warn on matches)
    };
    enum class Layout { Grid, List };

    explicit CurationView(QWidget* parent = nullptr);
    ~CurationView() override;

    /// The database the views share; opens the writable session for its file.
    void setDatabase(std::shared_ptr<const StudioDatabase> database);
    [[nodiscard]] CurationSession* session() const { return session_.get(); }
    [[nodiscard]] QUndoStack* undoStack() const;

    // Import: false when the source is unusable (lastError names it).
    bool importFiles(const QStringList& files);
    bool importFolder(const QString& folder, const FramePattern& pattern);
    bool importManifest(const QString& manifest);
    /// Local paths dropped onto the view: a folder, a manifest or images
    /// (importItemsFromDrop says which import each makes).
    bool importDropped(const QStringList& paths);
    void setImportPolicy(ImportPolicy policy) { policy_ = policy; }
    /// The review: the examined candidates and the user's choices.
    [[nodiscard]] const std::vector<ImportCandidate>& reviewCandidates() const {
        return candidates_;
    }
    [[nodiscard]] bool reviewing() const;
    void setCandidateAdded(int index, bool add);
    /// Adds the candidates marked to be added (in the background).
    void commitReview();
    void discardReview();
    [[nodiscard]] QTableWidget* reviewTable() const { return reviewTable_; }
    [[nodiscard]] srs::widgets::ImageView* reviewMatchView() const { return reviewMatch_; }

    // Edits of the scenes by id (undoable). False: lastError says why.
    bool renameScene(std::int64_t id, const QString& name);
    bool setSceneTags(std::int64_t id, const QString& tags);
    bool setSceneNotes(std::int64_t id, const QString& notes);
    bool setScenePlace(std::int64_t id, const QString& place);
    bool removeScenes(const std::vector<std::int64_t>& ids);
    /// Re-encodes the scenes from their frames with `parameters` (background).
    bool reencodeScenes(const std::vector<std::int64_t>& ids, const Parameters& parameters);

    [[nodiscard]] std::vector<std::int64_t> selectedIds() const;
    void select(const std::vector<std::int64_t>& ids);
    void setLibraryLayout(Layout layout);
    [[nodiscard]] Layout libraryLayout() const { return layout_; }
    void setSearchText(const QString& text);
    void setTagFilter(const QString& tag);
    /// Rows left by the search and the tag filter.
    [[nodiscard]] int visibleCount() const;
    [[nodiscard]] srs::widgets::SceneLibraryModel* model() const { return model_; }
    [[nodiscard]] QListView* gridView() const { return grid_; }
    [[nodiscard]] QTableView* listView() const { return list_; }

    void cancel();
    /// Scenes the last import committed (their names).
    [[nodiscard]] QStringList lastCommitted() const { return committed_; }

  signals:
    /// The database at `path` changed: the scenes `ids` were edited, removed or added
    /// (their rows are all the studio reads again).
    void databaseChanged(const QString& path, const std::vector<std::int64_t>& ids);
    /// An imported scene was committed (one transaction), `done` of `total`.
    void sceneCommitted(int done, int total, const QString& name);

  private:
    /// The library (grid or list, and the current scene's details) and the import review.
    QWidget* buildLibraryPage();
    QWidget* buildReviewPage();
    /// Re-sets the static texts in the current language (QEvent::LanguageChange).
    void retranslate();
    void changeEvent(QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    [[nodiscard]] QString libraryTitle() const;
    void updateDetailsTitle();
    struct ImportOutcome;
    enum ReviewColumn { Add, Name, Frames, Keypoints, Verdict, ReviewColumnCount };
    void buildToolbar();
    void refreshModel();
    void showDetails();
    void applyDetails();
    void startExamine(ImportItems items);
    /// startExamine(items()); an error from items() or from starting: false, reported.
    bool examine(const std::function<ImportItems()>& items);
    void examined();
    void importDone(ImportOutcome out);
    void reportStreamedImport();
    void committedAll();
    void reencoded(ReencodeResult result);
    void showReview();
    void showReviewMatch(int row);
    void fail(const QString& message);
    /// Thread-safe: queues sceneCommitted for the GUI thread.
    void announceCommit(int done, int total, const QString& name);
    void startBusy(const QString& what);
    void stopBusy();
    bool editField(std::int64_t id, SceneField field, const std::string& value);
    void chooseAndImportFiles();
    void chooseAndImportFolder();
    void chooseAndImportManifest();
    void chooseAndReencode();
    void renameSelected();
    void tagSelected();
    void removeSelected();

    std::shared_ptr<const StudioDatabase> database_;
    std::unique_ptr<CurationSession> session_;
    srs::widgets::SceneLibraryModel* model_;
    srs::widgets::SceneFilterProxy* proxy_;
    QStackedWidget* pages_;
    QStackedWidget* layouts_;
    QListView* grid_;
    QTableView* list_;
    QLineEdit* search_;
    QComboBox* tagFilter_;
    QToolButton* layoutToggle_;
    QLabel* title_;
    QLabel* detailsTitle_;
    QLineEdit* placeEdit_;
    QLineEdit* tagsEdit_;
    QPlainTextEdit* notesEdit_;
    QPushButton* applyDetails_;
    QLabel* reviewTitle_;
    QTableWidget* reviewTable_;
    srs::widgets::ImageView* reviewMatch_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* tagLabel_ = nullptr;
    std::vector<QLabel*> formLabels_;  ///< Place, Tags, Notes
    struct ButtonText {
        QAbstractButton* button;
        const char* text;
        const char* tip;  ///< nullptr: none
    };
    std::vector<ButtonText> texts_;  ///< toolbar and review buttons, their source texts
    StudioJob job_;  ///< every background task of the tab: examine, commit, re-encode
    std::vector<ImportCandidate> candidates_;
    ImportPolicy policy_ = ImportPolicy::Review;
    Layout layout_ = Layout::Grid;
    QStringList committed_;
    QStringList skipped_;
};

}  // namespace srs::studio
