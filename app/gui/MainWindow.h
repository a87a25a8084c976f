#pragma once

#include <QMainWindow>

namespace torsion::app {

/// The workbench window: campaign browser, plot area and docks (later issues fill them in).
class MainWindow final : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;
};

} // namespace torsion::app
