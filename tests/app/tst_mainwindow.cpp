// Smoke test: the main window constructs, shows, has its plot area, and closes.
#include "MainWindow.h"

#include <QApplication>
#include <QTabWidget>
#include <QTest>

class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void constructsShowsAndCloses()
    {
        torsion::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto *tabs = window.findChild<QTabWidget *>(QStringLiteral("plotTabs"));
        QVERIFY(tabs);
        QVERIFY(tabs->count() >= 1);
        QVERIFY(window.close());
        QVERIFY(!window.isVisible());
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
