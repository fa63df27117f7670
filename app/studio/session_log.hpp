#pragma once
// The session's log (issue 16): every warning of the session in one place, with what
// started, finished and failed, time-stamped and named by the view it came from. Shown
// in a dock at the bottom of the main window (View ▸ Log, Ctrl+L); the status bar's log
// button counts the warnings and errors.
#include <QDateTime>
#include <QString>
#include <QWidget>
#include <vector>

class QListWidget;
class QPushButton;

namespace srs::studio {

class SessionLog : public QWidget {
    Q_OBJECT
  public:
    enum class Kind { Info, Warning, Error };
    struct Entry {
        QDateTime time;
        Kind kind = Kind::Info;
        QString source;  ///< the view ("Query", "Inspector", ...) or "studio"
        QString message;
    };

    explicit SessionLog(QWidget* parent = nullptr);

    void add(Kind kind, const QString& source, const QString& message);
    void clear();
    [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
    [[nodiscard]] int count(Kind kind) const;
    [[nodiscard]] QListWidget* list() const { return list_; }

    /// The colours of a warning's and an error's row.
    static QColor warningColour() { return {252, 240, 200}; }
    static QColor errorColour() { return {250, 215, 210}; }

  signals:
    void changed();

  private:
    void retranslate();
    void changeEvent(QEvent* event) override;

    QListWidget* list_;
    QPushButton* clear_;
    std::vector<Entry> entries_;
};

}  // namespace srs::studio
