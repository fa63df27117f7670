#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/version.hpp"
#include "srs/widgets/decision_panel.hpp"

// Resources compiled into a static library must be registered explicitly.
static void initialiseStudioResources() { Q_INIT_RESOURCE(srs); }

namespace srs::studio {

namespace {
struct DemoCase {
    const char* key;
    const char* title;
    const char* csv;
    const char* params;
};
const DemoCase kDemos[] = {
    {"c1", "Appendix C.1 — positive (Nat2_14)", ":/srs/demo/appendix_c1.csv", nullptr},
    {"c2", "Appendix C.2 — negative (Nat2_66a)", ":/srs/demo/appendix_c2.csv", nullptr},
    {"c31", "Appendix C.3.1 — ambiguous, rejected (Nat2_38a)", ":/srs/demo/appendix_c31.csv",
     nullptr},
    {"c32", "Appendix C.3.2 — ambiguous, accepted (Nat27a, D*_min = 0.03)",
     ":/srs/demo/appendix_c32.csv", ":/srs/demo/appendix_c32.params.json"},
};

QByteArray readResource(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll();
}
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      tabs_(new QTabWidget(this)),
      demoChooser_(new QComboBox(this)),
      panel_(new srs::widgets::DecisionPanel(this)),
      status_(new QLabel(this)) {
    initialiseStudioResources();
    setWindowTitle(tr("srs-studio — Scene Recognition Strategy workbench"));
    setWindowIcon(QIcon(QStringLiteral(":/srs/icons/srs.svg")));
    resize(1100, 760);
    auto* decisionPage = new QWidget(this);
    auto* layout = new QVBoxLayout(decisionPage);
    auto* chooserRow = new QHBoxLayout;
    chooserRow->addWidget(new QLabel(tr("Demo decision:"), decisionPage));
    for (const auto& d : kDemos) demoChooser_->addItem(tr(d.title), QString::fromLatin1(d.key));
    demoChooser_->setObjectName(QStringLiteral("demoChooser"));
    chooserRow->addWidget(demoChooser_, 1);
    layout->addLayout(chooserRow);
    layout->addWidget(panel_, 1);
    tabs_->addTab(decisionPage, tr("Decision"));
    tabs_->setObjectName(QStringLiteral("mainTabs"));
    setCentralWidget(tabs_);
    statusBar()->addPermanentWidget(status_);
    buildMenus();
    connect(demoChooser_, &QComboBox::currentIndexChanged, this, [this](int i) {
        (void)showDemo(demoChooser_->itemData(i).toString());
    });
    (void)showDemo(QStringLiteral("c1"));
}

void MainWindow::buildMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto* open = file->addAction(tr("&Open Π_s table…"));
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Π_s table"), {},
                                                          tr("CSV tables (*.csv);;All files (*)"));
        if (!path.isEmpty()) openTable(path);
    });
    file->addSeparator();
    auto* quit = file->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, qApp, &QApplication::quit);

    auto* view = menuBar()->addMenu(tr("&View"));
    auto* decision = view->addAction(tr("&Decision"));
    connect(decision, &QAction::triggered, this, [this] { tabs_->setCurrentIndex(0); });

    auto* help = menuBar()->addMenu(tr("&Help"));
    auto* about = help->addAction(tr("&About srs-studio"));
    connect(about, &QAction::triggered, this, &MainWindow::showAbout);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About srs-studio"),
        tr("<h3>srs-studio %1</h3><p>A workbench for the Scene Recognition Strategy of Teo Ching "
           "Lik's thesis (NUS): saliency with long edges and skyline, salient SURF keypoints in "
           "H, S and V, ordinal depth from a sideways pair, the Global Configuration "
           "Coefficient and the adaptive decision threshold.</p><p>See why a scene is accepted "
           "or rejected.</p>")
            .arg(QString::fromLatin1(srs::kVersion)));
}

bool MainWindow::showDemo(const QString& name) {
    for (const auto& d : kDemos) {
        if (name != QLatin1String(d.key)) continue;
        Parameters parameters;
        if (d.params != nullptr) {
            const QByteArray json = readResource(QString::fromLatin1(d.params));
            parameters = parametersFromJson(json.toStdString(), d.params);
        }
        const int index = demoChooser_->findData(name);
        if (index >= 0 && demoChooser_->currentIndex() != index) {
            const QSignalBlocker block(demoChooser_);
            demoChooser_->setCurrentIndex(index);
        }
        return decideRows(QString::fromLatin1(d.csv), readResource(QString::fromLatin1(d.csv)),
                          parameters);
    }
    return false;
}

bool MainWindow::openTable(const QString& path, bool interactive) {
    try {
        auto table = readMatchStatisticsCsv(path.toStdString());
        const Parameters parameters;
        panel_->setTrace(decideScene(std::move(table.rows), parameters.decision));
        status_->setText(tr("Decided %1").arg(path));
        lastError_.clear();
        return true;
    } catch (const srs::Error& e) {
        reportError(QString::fromStdString(e.what()), interactive);
        return false;
    }
}

bool MainWindow::decideRows(const QString& source, const QByteArray& csv,
                            const Parameters& parameters) {
    try {
        auto table = parseMatchStatisticsCsv(csv.toStdString(), source.toStdString());
        panel_->setTrace(decideScene(std::move(table.rows), parameters.decision));
        status_->setText(tr("Decided %1").arg(source));
        return true;
    } catch (const srs::Error& e) {
        reportError(QString::fromStdString(e.what()), isVisible());
        return false;
    }
}

void MainWindow::reportError(const QString& message, bool interactive) {
    lastError_ = message;
    status_->setText(message);
    qWarning("srs-studio: %s", qPrintable(message));
    if (interactive) QMessageBox::warning(this, tr("srs-studio"), message);
}

}  // namespace srs::studio
