#pragma once
// What every background-working view of the studio shares (inspector, query,
// stepper, curation, 3-D): it says when its work starts, ends or fails (the
// main window shows these in the status bar and reports failures), whether
// work is running, and the last error.
#include <QProgressBar>
#include <QPushButton>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace srs::studio {

class StudioView : public QWidget {
    Q_OBJECT
  public:
    using QWidget::QWidget;

    [[nodiscard]] bool busy() const { return busy_; }
    [[nodiscard]] QString lastError() const { return lastError_; }

  signals:
    void started(const QString& what);
    void finished(const QString& message);
    void failed(const QString& message);
    /// Something worth a look that did not stop the work (an encoder's warning, a test
    /// that could not be encoded): the session's log collects these.
    void warned(const QString& message);
    /// The view asks for a test scene (its frames f1[, f2]) to be shown in the Inspector,
    /// at stage picture `stage` (its title; empty: S_dm).
    void inspectRequested(const QStringList& frames, const QString& label, const QString& stage);

  protected:
    bool busy_ = false;
    QString lastError_;
};

/// A progress bar and its Cancel button as every view shows them: hidden until
/// work runs, named `<prefix>Progress` / `<prefix>Cancel` (tests find them).
inline void prepareProgress(QProgressBar* bar, QPushButton* cancel, const QString& prefix) {
    bar->setObjectName(prefix + QStringLiteral("Progress"));
    bar->setMaximumWidth(220);
    bar->hide();
    cancel->setObjectName(prefix + QStringLiteral("Cancel"));
    cancel->hide();
}

}  // namespace srs::studio
