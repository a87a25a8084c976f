// The import dialog on a committed foreign file (a Dewesoft-style semicolon CSV with decimal
// commas, tests/data/import/gui_dewesoft_semicolon.csv, written by tests/data/tools/
// make_import_samples.py from the closed forms repeated below): the pickers are pre-filled from
// the suggestion, a changed unit reaches the imported run, the preview shows the channel's own
// samples, profiles save and load, the last profile per reader is remembered, the file filters
// come from the reader registry, and a dropped foreign file opens the dialog and its run (alone
// or added to the open campaign, which stores the path and the profile, not the data).
#include "AppTestSupport.h"
#include "TestCompare.h"

#include "BackgroundTask.h"
#include "CampaignDocument.h"
#include "CoreAdapters.h"
#include "ImportDialog.h"
#include "MainWindow.h"
#include "RunFileTypes.h"
#include "Settings.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>
#include <torsion/widgets/LevelOfDetailSeries.h>

#include <QApplication>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QUrl>
#include <QwtPlot>
#include <QwtPlotCurve>

#include <cmath>
#include <numbers>

using namespace torsion;

namespace {

// --- the closed forms of make_import_samples.py ---------------------------------------------
constexpr int kSamples = 400;
constexpr double kDt_s = 0.0005;
double casingDeg(double t)
{
    return 0.8 * std::sin(2 * std::numbers::pi * 30 * t) +
           0.1 * std::sin(2 * std::numbers::pi * 90 * t);
}
double ringDeg(double t)
{
    return 1.5 * std::sin(2 * std::numbers::pi * 30 * t - 0.4);
}
double speedRpm(double t)
{
    return 1800 + 120 * t;
}
constexpr double kDeg = std::numbers::pi / 180.0;
// The file holds 6 decimals of the angles and 3 of the speed: half a unit of the last one.
constexpr double kAngleTol_deg = 0.5e-6 + 1e-12;
constexpr double kSpeedTol_rpm = 0.5e-3 + 1e-9;

QString samplePath()
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/import/gui_dewesoft_semicolon.csv");
}

/// Id of the channel whose name starts with `prefix` ("TV casing"), empty when none.
std::string idOf(const core::ChannelCatalogue &catalogue, const std::string &prefix)
{
    for (const core::SourceChannel &c : catalogue.channels)
        if (c.name.rfind(prefix, 0) == 0)
            return c.id;
    return {};
}

QString unitOf(const app::ImportDialog &d, core::ChannelRole role)
{
    return d.roleWidgets(role).unit->currentData().toString();
}

bool selectUnit(const app::ImportDialog &d, core::ChannelRole role, const QString &unit)
{
    QComboBox *box = d.roleWidgets(role).unit;
    const int i = box->findData(unit);
    if (i < 0)
        return false;
    box->setCurrentIndex(i);
    return true;
}

const core::SampledChannel *sampled(const core::Run &run, const std::string &name)
{
    for (const core::SampledChannel &c : run.sampled)
        if (c.name == name)
            return &c;
    return nullptr;
}

/// Sends a drag-enter and, when accepted, a drop of `mime` at the window's centre.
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

/// Presses Import and waits for the background import; the dialog's result.
int importNow(app::ImportDialog &d)
{
    d.accept();
    d.importTask()->waitForFinished();
    return d.result();
}

/// Answers every question with its default and records it.
app::AskUser recordingAsk(QList<app::UserQuestion> *asked)
{
    return [asked](const app::UserQuestion &q) {
        asked->push_back(q);
        return q.defaultButton;
    };
}

} // namespace

/// The sample needs the delimited-text reader (core/src/io/readers); skipped without it.
#define REQUIRE_DELIMITED_READER()                                                                 \
    do {                                                                                           \
        if (!core::ReaderRegistry::instance().find("delimited"))                                   \
            QSKIP("the delimited-text reader is not registered");                                  \
        QVERIFY(QFileInfo::exists(samplePath()));                                                  \
    } while (false)

class TestImportDialog : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    int m_ini = 0;

    QString iniFile() { return m_dir.filePath(QStringLiteral("s%1.ini").arg(++m_ini)); }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setStyle(QStringLiteral("Fusion"));
        QLocale::setDefault(QLocale::c());
        QVERIFY(m_dir.isValid());
    }

    void pickersArePrefilledFromTheSuggestion()
    {
        REQUIRE_DELIMITED_READER();
        app::Settings settings(iniFile());
        app::ImportDialog d(samplePath(), settings);
        QCOMPARE(QString::fromStdString(d.reader().name()), QStringLiteral("delimited"));
        QCOMPARE(d.catalogue().channels.size(), size_t(4));
        QVERIFY(!d.usesRememberedProfile());
        QVERIFY(!d.notes().isEmpty());

        const std::string casing = idOf(d.catalogue(), "TV casing");
        const std::string ring = idOf(d.catalogue(), "TV ring");
        const std::string speed = idOf(d.catalogue(), "Engine speed");
        QVERIFY(!casing.empty() && !ring.empty() && !speed.empty());
        const core::SuggestedProfile suggestion = core::suggestProfile(d.catalogue());
        QVERIFY(suggestion.complete);

        using R = core::ChannelRole;
        QCOMPARE(d.roleWidgets(R::Casing).source->currentData().toString().toStdString(), casing);
        QCOMPARE(d.roleWidgets(R::Ring).source->currentData().toString().toStdString(), ring);
        QCOMPARE(d.roleWidgets(R::Speed).source->currentData().toString().toStdString(), speed);
        QCOMPARE(d.roleWidgets(R::Tacho).source->currentData().toString(), QString());
        QCOMPARE(d.roleWidgets(R::Casing).quantity->currentData().toString(),
                 QStringLiteral("angular_displacement"));
        QCOMPARE(d.roleWidgets(R::Speed).quantity->currentData().toString(),
                 QStringLiteral("angular_speed"));
        QCOMPARE(unitOf(d, R::Casing), QStringLiteral("deg"));
        QCOMPARE(unitOf(d, R::Ring), QStringLiteral("deg"));
        QCOMPARE(unitOf(d, R::Speed), QStringLiteral("rpm"));
        // The unit picker offers exactly the known units of the quantity's dimension.
        QComboBox *units = d.roleWidgets(R::Ring).unit;
        const std::vector<std::string> known = core::knownUnits(core::Dimension::Angle);
        QCOMPARE(units->count(), int(known.size()));
        for (size_t i = 0; i < known.size(); ++i)
            QCOMPARE(units->itemData(int(i)).toString().toStdString(), known[i]);
        // The form describes the suggestion (reader and name aside).
        core::ImportProfile expected = suggestion.profile;
        const core::ImportProfile shown = d.profile();
        expected.reader = shown.reader;
        expected.name = shown.name;
        QCOMPARE(core::formatImportProfile(shown), core::formatImportProfile(expected));
    }

    void importedValuesFollowTheUnits_data()
    {
        QTest::addColumn<QString>("ringUnit");
        QTest::addColumn<double>("ringFactor"); // rad per file unit
        QTest::newRow("deg (as suggested)") << QStringLiteral("deg") << kDeg;
        QTest::newRow("changed to mrad") << QStringLiteral("mrad") << 1e-3;
        QTest::newRow("changed to rev") << QStringLiteral("rev") << 2 * std::numbers::pi;
    }

    void importedValuesFollowTheUnits()
    {
        REQUIRE_DELIMITED_READER();
        QFETCH(QString, ringUnit);
        QFETCH(double, ringFactor);
        app::Settings settings(iniFile());
        app::ImportDialog d(samplePath(), settings);
        QList<app::UserQuestion> asked;
        d.setAskUser(recordingAsk(&asked));
        QVERIFY(selectUnit(d, core::ChannelRole::Ring, ringUnit));
        QCOMPARE(importNow(d), int(QDialog::Accepted));
        for (const app::UserQuestion &q : asked)
            QVERIFY2(q.topic != app::UserQuestion::Topic::Error, qPrintable(q.text));
        QVERIFY(d.imported().has_value());
        QCOMPARE(QString::fromStdString(d.importedProfile().mapping(core::ChannelRole::Ring)->unit),
                 ringUnit);

        const core::Run &run = d.imported()->run;
        QCOMPARE(run.time_s.size(), size_t(kSamples));
        const core::SampledChannel *casing = sampled(run, "casing");
        const core::SampledChannel *ring = sampled(run, "ring");
        QVERIFY(casing && ring);
        QCOMPARE(casing->quantity, core::SampledQuantity::Displacement_rad);
        for (int i = 0; i < kSamples; ++i) {
            const double t = i * kDt_s;
            TORSION_COMPARE_NEAR(run.time_s[size_t(i)], t, 1e-12, 0.0);
            TORSION_COMPARE_NEAR(casing->values[size_t(i)], casingDeg(t) * kDeg,
                                 kAngleTol_deg * kDeg, 0.0);
            TORSION_COMPARE_NEAR(ring->values[size_t(i)], ringDeg(t) * ringFactor,
                                 kAngleTol_deg * ringFactor, 0.0);
        }
        if (const core::SampledChannel *speed = sampled(run, "speed")) {
            for (int i = 0; i < kSamples; ++i) {
                const double t = i * kDt_s;
                const double v = speed->quantity == core::SampledQuantity::Speed_rpm
                                     ? speed->values[size_t(i)]
                                     : speed->values[size_t(i)] * 60.0 / (2 * std::numbers::pi);
                TORSION_COMPARE_NEAR(v, speedRpm(t), kSpeedTol_rpm, 0.0);
            }
        } else {
            // Without a speed channel in the run the profile must have given speed_rpm.
            QVERIFY(run.metadata.number("speed_rpm").has_value());
        }
        // The profile used is remembered for the reader.
        const core::ImportProfile remembered = core::parseImportProfile(
            settings.lastImportProfile(QStringLiteral("delimited")), "settings");
        QCOMPARE(core::formatImportProfile(remembered),
                 core::formatImportProfile(d.importedProfile()));
    }

    void previewCurveShowsTheChannelSamples()
    {
        REQUIRE_DELIMITED_READER();
        app::Settings settings(iniFile());
        app::ImportDialog d(samplePath(), settings);
        d.previewTask()->waitForFinished(); // the mapped channels are read at construction
        const std::string casing = idOf(d.catalogue(), "TV casing");
        const std::string speed = idOf(d.catalogue(), "Engine speed");
        QSignalSpy ready(&d, &app::ImportDialog::previewReady);
        d.setPreviewChannels({casing, speed});
        d.previewTask()->waitForFinished();
        QTRY_VERIFY(ready.count() >= 1);
        QCOMPARE(d.previewChannels(), (std::vector<std::string>{casing, speed}));

        struct Case
        {
            std::string id;
            double (*formula)(double);
            double tol;
        };
        for (const Case &c :
             {Case{casing, casingDeg, kAngleTol_deg}, Case{speed, speedRpm, kSpeedTol_rpm}}) {
            const QwtPlotCurve *curve = d.previewCurve(c.id);
            QVERIFY(curve);
            const auto *series = dynamic_cast<const widgets::LevelOfDetailSeries *>(curve->data());
            QVERIFY(series);
            QCOMPARE(series->sourceSize(), size_t(kSamples));
            // Whatever the decimation of a paint exposes, every point is a sample of the
            // channel at its time: x = k dt, y = formula(k dt) in the file's unit.
            d.previewPlot()->resize(300, 200); // fewer pixel columns than samples
            d.previewPlot()->replot();
            (void)d.previewPlot()->grab();
            QVERIFY(series->size() > 0);
            for (size_t i = 0; i < series->size(); ++i) {
                const QPointF p = series->sample(i);
                const double k = std::round(p.x() / kDt_s);
                QVERIFY(k >= 0 && k < kSamples);
                TORSION_COMPARE_NEAR(p.x(), k * kDt_s, 1e-12, 0.0);
                TORSION_COMPARE_NEAR(p.y(), c.formula(k * kDt_s), c.tol, 0.0);
            }
            const QRectF bounds = series->boundingRect();
            TORSION_COMPARE_NEAR(bounds.left(), 0.0, 1e-12, 0.0);
            TORSION_COMPARE_NEAR(bounds.right(), (kSamples - 1) * kDt_s, 1e-12, 0.0);
        }
        // A channel not selected is not drawn.
        QVERIFY(!d.previewCurve(idOf(d.catalogue(), "TV ring")));
    }

    void savedProfileReadsBackEqual()
    {
        REQUIRE_DELIMITED_READER();
        app::Settings settings(iniFile());
        app::ImportDialog d(samplePath(), settings);
        QList<app::UserQuestion> asked;
        d.setAskUser(recordingAsk(&asked));
        QVERIFY(selectUnit(d, core::ChannelRole::Casing, QStringLiteral("mrad")));
        d.roleWidgets(core::ChannelRole::Casing).scale->setText(QStringLiteral("2.5"));
        d.roleWidgets(core::ChannelRole::Casing).offset->setText(QStringLiteral("-0.125"));
        const app::ImportDialog::MetadataWidgets &ringId = d.metadataWidgets("ring");
        ringId.mode->setCurrentIndex(ringId.mode->findData(1));
        ringId.value->setText(QStringLiteral("No.03-L"));
        const app::ImportDialog::MetadataWidgets &temp = d.metadataWidgets("temperature_K");
        temp.mode->setCurrentIndex(temp.mode->findData(1));
        temp.value->setText(QStringLiteral("80"));
        temp.unit->setCurrentIndex(temp.unit->findData(QStringLiteral("degC")));

        const QString file = m_dir.filePath(QStringLiteral("saved.profile.json"));
        QVERIFY(d.saveProfile(file));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const core::ImportProfile read = core::parseImportProfile(f.readAll(), file.toStdString());
        const core::ImportProfile shown = d.profile();
        QCOMPARE(core::formatImportProfile(read), core::formatImportProfile(shown));
        const core::ChannelMapping *c = read.mapping(core::ChannelRole::Casing);
        QVERIFY(c);
        QCOMPARE(c->unit, std::string("mrad"));
        TORSION_COMPARE_NEAR(c->scale, 2.5, 0.0, 0.0);
        TORSION_COMPARE_NEAR(c->offset, -0.125, 0.0, 0.0);
        QCOMPARE(read.reader, std::string("delimited"));
        bool sawRing = false, sawTemperature = false;
        for (const core::MetadataSource &m : read.metadata) {
            if (m.key == "ring") {
                sawRing = m.literal == std::optional<std::string>("No.03-L");
            } else if (m.key == "temperature_K") {
                sawTemperature = m.literal == std::optional<std::string>("80") && m.unit == "degC";
            }
        }
        QVERIFY(sawRing && sawTemperature);

        // Loading it into a fresh dialog shows the same profile.
        app::Settings other(iniFile());
        app::ImportDialog e(samplePath(), other);
        QVERIFY(e.loadProfile(file));
        QCOMPARE(core::formatImportProfile(e.profile()), core::formatImportProfile(shown));
        QCOMPARE(unitOf(e, core::ChannelRole::Casing), QStringLiteral("mrad"));
    }

    void settingsKeepTheLastProfilePerReader()
    {
        const QString ini = iniFile();
        const QByteArray a = "{\"format\": \"torsionbench-import\", \"a\": 1}";
        const QByteArray b = "{\"format\": \"torsionbench-import\", \"b\": 2}";
        {
            app::Settings s(ini);
            QVERIFY(s.lastImportProfile(QStringLiteral("tdms")).isEmpty());
            s.setLastImportProfile(QStringLiteral("tdms"), a);
            s.setLastImportProfile(QStringLiteral("delimited"), b);
            s.setLastImportDirectory(QStringLiteral("/data/runs"));
        }
        app::Settings s(ini); // a new object reads the file
        QCOMPARE(s.lastImportProfile(QStringLiteral("tdms")), a);
        QCOMPARE(s.lastImportProfile(QStringLiteral("delimited")), b);
        QVERIFY(s.lastImportProfile(QStringLiteral("uff58")).isEmpty());
        QCOMPARE(s.lastImportDirectory(), QStringLiteral("/data/runs"));
    }

    void rememberedProfilePrefillsWhenItsChannelsExist()
    {
        REQUIRE_DELIMITED_READER();
        app::Settings settings(iniFile());
        {
            app::ImportDialog d(samplePath(), settings);
            QList<app::UserQuestion> asked;
            d.setAskUser(recordingAsk(&asked));
            QVERIFY(selectUnit(d, core::ChannelRole::Ring, QStringLiteral("mrad")));
            QCOMPARE(importNow(d), int(QDialog::Accepted));
        }
        {
            app::ImportDialog d(samplePath(), settings);
            QVERIFY(d.usesRememberedProfile());
            QCOMPARE(unitOf(d, core::ChannelRole::Ring), QStringLiteral("mrad"));
        }
        // A remembered profile that maps a channel this file does not have is not used.
        core::ImportProfile p =
            core::parseImportProfile(settings.lastImportProfile(QStringLiteral("delimited")), "s");
        for (core::ChannelMapping &m : p.channels)
            if (m.role == core::ChannelRole::Ring)
                m.source = "no such channel";
        settings.setLastImportProfile(QStringLiteral("delimited"), core::formatImportProfile(p));
        app::ImportDialog d(samplePath(), settings);
        QVERIFY(!d.usesRememberedProfile());
        QCOMPARE(unitOf(d, core::ChannelRole::Ring), QStringLiteral("deg"));
    }

    void fileFiltersComeFromTheRegistry()
    {
        const QString open = app::runFileDialogFilter(true);
        const QString import = app::runFileDialogFilter(false);
        QVERIFY(open.contains(QStringLiteral("*.json")));
        QVERIFY(!core::ReaderRegistry::instance().readers().empty());
        for (const auto &reader : core::ReaderRegistry::instance().readers()) {
            QVERIFY(open.contains(QString::fromStdString(reader->displayName())));
            for (const std::string &ext : reader->extensions()) {
                const QString pattern = QStringLiteral("*.") + QString::fromStdString(ext);
                QVERIFY2(open.contains(pattern), qPrintable(pattern));
                QVERIFY2(import.contains(pattern), qPrintable(pattern));
                QVERIFY(app::isOpenableFileName(QStringLiteral("/x/run.") +
                                                QString::fromStdString(ext).toUpper()));
            }
        }
        QVERIFY(app::isOpenableFileName(QStringLiteral("/x/campaign.json")));
        QVERIFY(!app::isOpenableFileName(QStringLiteral("/x/picture.xyz")));
        QVERIFY(import.endsWith(QStringLiteral("(*)")));
    }

    void droppedForeignFileOpensTheImportDialog()
    {
        REQUIRE_DELIMITED_READER();
        app::Settings settings(iniFile());
        app::MainWindow window(settings);
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QList<app::UserQuestion> asked;
        window.setAskUser(recordingAsk(&asked));
        int prompted = 0;
        bool answer = true;
        QString promptedPath;
        window.setImportPrompt([&](app::ImportDialog &d) {
            ++prompted;
            promptedPath = d.path();
            if (!answer)
                return int(QDialog::Rejected);
            return importNow(d);
        });

        // An extension no reader claims is refused; nothing is asked.
        QMimeData unknown;
        unknown.setUrls({QUrl::fromLocalFile(m_dir.filePath(QStringLiteral("notes.xyz")))});
        QVERIFY(!dropOn(window, unknown));
        QCOMPARE(prompted, 0);

        // Cancelling the dialog opens nothing.
        answer = false;
        QMimeData file;
        file.setUrls({QUrl::fromLocalFile(samplePath())});
        QVERIFY(dropOn(window, file));
        QCOMPARE(prompted, 1);
        QVERIFY(!window.document()->isOpen());

        answer = true;
        QSignalSpy shown(&window, &app::MainWindow::campaignShown);
        QVERIFY(dropOn(window, file));
        QCOMPARE(prompted, 2);
        QCOMPARE(QFileInfo(promptedPath).canonicalFilePath(),
                 QFileInfo(samplePath()).canonicalFilePath());
        QCOMPARE(shown.count(), 1);
        QCOMPARE(window.document()->runCount(), 1);
        QCOMPARE(QFileInfo(window.document()->runPath(0)).canonicalFilePath(),
                 QFileInfo(samplePath()).canonicalFilePath());
        QVERIFY(window.document()->run(0).profile.has_value()); // the entry carries the profile
        QVERIFY(window.document()->loadedRun(0));               // and the data are not read again
        QCOMPARE(settings.recentFiles().value(0), QFileInfo(samplePath()).absoluteFilePath());
        for (const app::UserQuestion &q : asked)
            QVERIFY2(q.topic != app::UserQuestion::Topic::Error, qPrintable(q.text));
    }

    void importedRunJoinsTheCampaignAsPathAndProfile()
    {
        REQUIRE_DELIMITED_READER();
        // A measured campaign: the small demo's runs without the generator's truth (measured
        // data never join the synthetic demo itself, see below).
        const QString demo = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")));
        QVERIFY(!demo.isEmpty());
        core::Campaign measured = core::loadCampaign(demo);
        measured.synthetic = false;
        measured.syntheticLabel.clear();
        measured.truth.reset();
        measured.name = "measured";
        const QString campaign = m_dir.filePath(QStringLiteral("c/measured.json"));
        core::saveCampaign(measured, campaign);
        app::Settings settings(iniFile());
        app::MainWindow window(settings);
        QList<app::UserQuestion> asked;
        window.setAskUser(recordingAsk(&asked));
        bool offered = false;
        window.setImportPrompt([&](app::ImportDialog &d) {
            offered = d.addToCampaign(); // offered and checked: a campaign is open
            if (!selectUnit(d, core::ChannelRole::Ring, QStringLiteral("mrad")))
                return int(QDialog::Rejected);
            return importNow(d);
        });
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QCOMPARE(window.document()->runCount(), 2);

        // File > Import on the open campaign adds the run (undoable), keeps the campaign.
        QVERIFY(window.importFile(samplePath()));
        QVERIFY(offered);
        QCOMPARE(QFileInfo(window.document()->path()).canonicalFilePath(),
                 QFileInfo(campaign).canonicalFilePath());
        QCOMPARE(window.document()->runCount(), 3);
        const core::CampaignRun added = window.document()->run(2); // a copy: undo edits the list
        QVERIFY(added.profile.has_value());
        QCOMPARE(added.profile->mapping(core::ChannelRole::Ring)->unit, std::string("mrad"));
        QCOMPARE(QFileInfo(window.document()->runPath(2)).canonicalFilePath(),
                 QFileInfo(samplePath()).canonicalFilePath());
        QVERIFY(!window.document()->undoStack()->isClean());
        window.document()->undoStack()->undo();
        QCOMPARE(window.document()->runCount(), 2);
        window.document()->undoStack()->redo();
        QCOMPARE(window.document()->runCount(), 3);

        // Saved and reopened, the entry holds the source path and the profile, and the run is
        // imported again from the file with it.
        QVERIFY(window.saveCampaign());
        const core::Campaign reread = core::loadCampaign(campaign);
        QCOMPARE(reread.runs.size(), size_t(3));
        QVERIFY(reread.runs[2].profile.has_value());
        QCOMPARE(core::formatImportProfile(*reread.runs[2].profile),
                 core::formatImportProfile(*added.profile));
        app::CampaignDocument doc;
        doc.openCampaign(campaign);
        QVERIFY(!doc.loadedRun(2));
        const std::optional<core::ImportProfile> profile = doc.runProfile(2);
        QVERIFY(profile.has_value());
        const core::Run run = core::loadRunFile(doc.runPath(2), &*profile).run;
        const core::SampledChannel *ring = sampled(run, "ring");
        QVERIFY(ring);
        QCOMPARE(ring->values.size(), size_t(kSamples));
        for (int i = 0; i < kSamples; i += 37)
            TORSION_COMPARE_NEAR(ring->values[size_t(i)], ringDeg(i * kDt_s) * 1e-3,
                                 kAngleTol_deg * 1e-3, 0.0);
        for (const app::UserQuestion &q : asked)
            QVERIFY2(q.topic != app::UserQuestion::Topic::Error, qPrintable(q.text));

        // The synthetic demo campaign is not offered the run: it opens alone.
        QVERIFY(window.openFile(demo));
        window.cancelAnalysis();
        QVERIFY(window.importFile(samplePath()));
        QVERIFY(!offered);
        QCOMPARE(window.document()->runCount(), 1);
        QVERIFY(window.document()->run(0).profile.has_value());
    }
};

QTEST_MAIN(TestImportDialog)
#include "tst_importdialog.moc"
