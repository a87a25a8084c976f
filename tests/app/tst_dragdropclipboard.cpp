// MainWindow: a campaign file dropped on the window opens (other drops are refused), and
// "Copy figure" puts the current figure on the clipboard as an image of the export size and as
// the CSV of the data behind it.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "Settings.h"

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/FigureExporter.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUrl>

#include <cmath>

using namespace torsion;

namespace {

/// Sends a drag-enter and, when accepted, a drop of `mime` at the window's centre. Returns
/// whether the drag was accepted.
bool dropOn(QWidget &window, QMimeData &mime)
{
    const QPoint centre = window.rect().center();
    QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    if (!enter.isAccepted())
        return false;
    QDropEvent drop(QPointF(centre), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    return true;
}

QAction *actionWithShortcut(QWidget &window, const QKeySequence &keys)
{
    for (QAction *a : window.findChildren<QAction *>())
        if (a->shortcut() == keys)
            return a;
    return nullptr;
}

} // namespace

class TestDragDropClipboard : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setStyle(QStringLiteral("Fusion"));
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("small")));
        QVERIFY(!m_campaign.isEmpty());
    }

    void droppedCampaignOpens()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("drop.ini")));
        app::MainWindow window(settings);
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy shown(&window, &app::MainWindow::campaignShown);

        // Plain text is not a file: refused, nothing opens.
        QMimeData text;
        text.setText(m_campaign);
        QVERIFY(!dropOn(window, text));
        QCOMPARE(shown.count(), 0);

        // A remote URL first, then the local campaign: the first local file opens.
        QMimeData files;
        files.setUrls(
            {QUrl(QStringLiteral("https://example.org/run.csv")), QUrl::fromLocalFile(m_campaign)});
        QVERIFY(dropOn(window, files));
        QCOMPARE(shown.count(), 1);
        QCOMPARE(QFileInfo(window.document()->path()).canonicalFilePath(),
                 QFileInfo(m_campaign).canonicalFilePath());
        QCOMPARE(window.document()->runCount(), 2);
        QCOMPARE(settings.recentFiles().value(0), QFileInfo(m_campaign).absoluteFilePath());
        window.cancelAnalysis();
    }

    void droppedMissingFileIsReportedNotOpened()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("missing.ini")));
        app::MainWindow window(settings);
        window.show();
        QVERIFY(window.openFile(m_campaign));
        window.cancelAnalysis();
        QSignalSpy shown(&window, &app::MainWindow::campaignShown);
        // The error is shown in a message box that names the file; the test answers it.
        QString shownError;
        QTimer closer;
        connect(&closer, &QTimer::timeout, &window, [&] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                shownError = box->text();
                box->accept();
            }
        });
        closer.start(20);
        QMimeData files;
        files.setUrls({QUrl::fromLocalFile(m_dir.filePath(QStringLiteral("gone.json")))});
        QVERIFY(dropOn(window, files));
        closer.stop();
        QVERIFY2(shownError.contains(QStringLiteral("gone.json")), qPrintable(shownError));
        QCOMPARE(shown.count(), 0); // the open campaign stays
        QCOMPARE(QFileInfo(window.document()->path()).canonicalFilePath(),
                 QFileInfo(m_campaign).canonicalFilePath());
    }

    void copyFigurePutsImageAndDataOnTheClipboard()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("copy.ini")));
        widgets::ExportOptions options = widgets::ExportOptions::preset(
            widgets::ExportOptions::SizePreset::SingleColumn, QStringLiteral("png"), 150);
        settings.setLastExportOptions(options);
        app::MainWindow window(settings);
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy runShown(&window, &app::MainWindow::runShown);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(runShown.count() > 0 || runShown.wait(30000));
        window.cancelAnalysis();
        window.plotArea()->setCurrentIndex(1); // the order spectrum of the selected run
        widgets::Figure *figure = window.plotArea()->currentFigure();
        QVERIFY(figure);

        QApplication::clipboard()->clear();
        QAction *copy = actionWithShortcut(window, QKeySequence(QKeySequence::Copy));
        QVERIFY(copy);
        copy->trigger();
        const QMimeData *mime = QApplication::clipboard()->mimeData();
        QVERIFY(mime);
        // The text is the data behind the figure, row for row.
        QCOMPARE(mime->text(), figure->dataCsv());
        QVERIFY(mime->text().count(QLatin1Char('\n')) > 5);
        // The image is the figure at the last export size: 90 mm wide at 150 dpi, not blank.
        QVERIFY(mime->hasImage());
        const QImage image = qvariant_cast<QImage>(mime->imageData());
        QCOMPARE(image.width(), int(std::lround(options.size_mm.width() / 25.4 * 150)));
        QCOMPARE(image.height(), int(std::lround(options.size_mm.height() / 25.4 * 150)));
        int dark = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2)
                dark += qGray(image.pixel(x, y)) < 128;
        QVERIFY2(dark > 100, qPrintable(QStringLiteral("%1 dark pixels").arg(dark)));
    }
};

QTEST_MAIN(TestDragDropClipboard)
#include "tst_dragdropclipboard.moc"
