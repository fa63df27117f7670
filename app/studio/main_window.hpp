#pragma once
// The srs-studio main window: menus, the project's frame, and (for now) the
// decision view over a Π_s table or the built-in Appendix C demo decisions.
#include <QMainWindow>
#include <QString>

#include "srs/parameters.hpp"

class QComboBox;
class QLabel;
class QTabWidget;

namespace srs::widgets {
class DecisionPanel;
}

namespace srs::studio {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    /// Built-in demo decisions: "c1", "c2", "c31", "c32" (thesis Appendix C).
    [[nodiscard]] bool showDemo(const QString& name);
    /// Opens a Π_s CSV; on bad input shows a message naming the file and the problem.
    bool openTable(const QString& path, bool interactive = true);
    [[nodiscard]] srs::widgets::DecisionPanel* decisionPanel() const { return panel_; }
    [[nodiscard]] QString lastError() const { return lastError_; }
    void showAbout();

private:
    void buildMenus();
    bool decideRows(const QString& source, const QByteArray& csv, const Parameters& parameters);
    void reportError(const QString& message, bool interactive);

    QTabWidget* tabs_;
    QComboBox* demoChooser_;
    srs::widgets::DecisionPanel* panel_;
    QLabel* status_;
    QString lastError_;
};

}  // namespace srs::studio
