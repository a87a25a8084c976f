#include "MainWindow.h"

#include <torsion/widgets/PlotView.h>

#include <QMenuBar>
#include <QStatusBar>
#include <QTabWidget>

namespace torsion::app {

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("TorsionBench"));
    auto *tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("plotTabs"));
    auto *plot = new widgets::PlotView(tabs);
    plot->setAxisTitles(tr("Engine speed [r/min]"), tr("Casing amplitude [rad]"));
    connect(plot, &widgets::PlotView::pointerTextChanged, statusBar(),
            [this](const QString &t) { statusBar()->showMessage(t); });
    tabs->addTab(plot, tr("Amplitude curves"));
    setCentralWidget(tabs);

    auto *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    resize(1200, 800);
}

MainWindow::~MainWindow() = default;

} // namespace torsion::app
