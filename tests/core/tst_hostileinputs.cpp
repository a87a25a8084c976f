// The hostile-input corpus (tests/data/bad/, manifest expected.json): every file goes through
// the reader a user's file would meet and must give its documented error (message fragments,
// file, line/column/field) or its documented repair with exactly the expected numbers. Nothing
// may crash, hang, throw an untyped exception or return a non-finite number.

#include <TestCompare.h>

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace torsion::core;

namespace {

QString badDir()
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/bad");
}

/// expected.json plus one expected-<format>.json per foreign-format reader, merged.
QJsonObject manifest()
{
    QJsonObject all;
    const QStringList manifests =
        QDir(badDir()).entryList({QStringLiteral("expected*.json")}, QDir::Files, QDir::Name);
    for (const QString &name : manifests) {
        QFile f(badDir() + "/" + name);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const QJsonObject files =
            QJsonDocument::fromJson(f.readAll()).object().value("files").toObject();
        for (auto it = files.begin(); it != files.end(); ++it)
            all.insert(it.key(), it.value());
    }
    return all;
}

bool isManifest(const QString &name)
{
    return name.startsWith(QLatin1String("expected")) && name.endsWith(QLatin1String(".json"));
}

bool allFinite(const std::vector<double> &v)
{
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

void compareValues(const std::vector<double> &actual, const QJsonArray &expected,
                   const QString &what)
{
    QVERIFY2(actual.size() == static_cast<std::size_t>(expected.size()),
             qPrintable(what + ": wrong number of values"));
    for (qsizetype i = 0; i < expected.size(); ++i)
        TORSION_COMPARE_NEAR(actual[static_cast<std::size_t>(i)], expected.at(i).toDouble(), 0.0,
                             1e-15);
}

void checkRun(const Run &run, const QJsonObject &spec)
{
    QVERIFY(allFinite(run.time_s));
    const QJsonObject values = spec.value("values").toObject();
    for (auto it = values.begin(); it != values.end(); ++it) {
        const SampledChannel *c = run.sampledChannel(it.key().toStdString());
        QVERIFY2(c, qPrintable("missing channel " + it.key()));
        QVERIFY(allFinite(c->values));
        compareValues(c->values, it.value().toArray(), it.key());
    }
    const QJsonObject pulses = spec.value("pulses").toObject();
    for (auto it = pulses.begin(); it != pulses.end(); ++it) {
        const PulseChannel *c = run.pulseChannel(it.key().toStdString());
        QVERIFY2(c, qPrintable("missing pulse channel " + it.key()));
        compareValues(c->edges_s, it.value().toArray(), it.key());
    }
    const QJsonObject meta = spec.value("metadata").toObject();
    for (auto it = meta.begin(); it != meta.end(); ++it)
        QCOMPARE(QString::fromStdString(run.metadata.text(it.key().toStdString()).value_or("?")),
                 it.value().toString());
}

/// The pulse channels of `path` read block by block by PulseCsvReader, as a streamed analysis
/// reads them: blocks of 64 bytes, so that every line of the corpus' small files meets a seam,
/// parsed on `threads` workers.
Run streamedPulses(const QString &path, int threads)
{
    PulseCsvReader reader(path, 64, threads);
    Run run;
    run.metadata = reader.metadata();
    std::vector<std::vector<double>> edges;
    while (reader.next(edges)) {
        const std::vector<std::string> names = reader.channels();
        run.pulses.resize(names.size());
        for (std::size_t k = 0; k < names.size(); ++k) {
            run.pulses[k].name = names[k];
            run.pulses[k].edges_s.insert(run.pulses[k].edges_s.end(), edges[k].begin(),
                                         edges[k].end());
        }
    }
    return run;
}

/// Reads `path` with the reader the manifest names and checks what an accepted file must hold.
void readAndCheck(const QString &reader, const QString &path, const QJsonObject &spec)
{
    if (reader == "run_csv") {
        checkRun(readRunCsv(path), spec);
    } else if (reader == "pulse_stream") {
        checkRun(streamedPulses(path, 1), spec);
    } else if (reader == "pulse_stream_threads") {
        checkRun(streamedPulses(path, 2), spec);
    } else if (reader == "run_mat") {
        checkRun(readRunMat(path), spec);
    } else if (reader == "campaign") {
        const Campaign c = loadCampaign(path);
        QCOMPARE(static_cast<int>(c.runs.size()), spec.value("runs").toInt());
    } else if (reader == "model") {
        const CrankshaftModel m = loadModelFile(path);
        QCOMPARE(static_cast<int>(m.stations.size()), spec.value("stations").toInt());
        for (const Station &s : m.stations)
            QVERIFY(std::isfinite(s.inertia_kg_m2) && s.inertia_kg_m2 > 0.0);
    } else if (reader == "pressure_trace") {
        const PressureTrace t = loadPressureTrace(path, 4);
        QCOMPARE(static_cast<int>(t.crankAngle_deg.size()), spec.value("points").toInt());
        QVERIFY(allFinite(t.crankAngle_deg) && allFinite(t.pressure_Pa));
    } else if (reader.startsWith(QLatin1String("source:"))) {
        // A foreign-format reader through the registry: list the channels, read them all.
        const RunReader *r = ReaderRegistry::instance().find(reader.mid(7).toStdString());
        QVERIFY2(r, qPrintable("no registered reader " + reader.mid(7)));
        const ChannelCatalogue cat = r->listChannels(path, {});
        if (spec.contains("channels"))
            QCOMPARE(static_cast<int>(cat.channels.size()), spec.value("channels").toInt());
        const std::vector<ChannelData> data = r->read(path, {}, {});
        QCOMPARE(data.size(), cat.channels.size());
        for (const ChannelData &d : data)
            QVERIFY2(allFinite(d.values), qPrintable(QString::fromStdString(d.id) + " not finite"));
        const QJsonObject values = spec.value("values").toObject();
        for (auto it = values.begin(); it != values.end(); ++it) {
            const auto d = std::find_if(data.begin(), data.end(), [&](const ChannelData &x) {
                return x.id == it.key().toStdString();
            });
            QVERIFY2(d != data.end(), qPrintable("missing channel " + it.key()));
            compareValues(d->values, it.value().toArray(), it.key());
        }
        for (const QJsonValue &w : spec.value("warnings").toArray()) {
            const bool found =
                std::any_of(cat.warnings.begin(), cat.warnings.end(), [&](const std::string &x) {
                    return QString::fromStdString(x).contains(w.toString());
                });
            QVERIFY2(found, qPrintable("no warning containing '" + w.toString() + "'"));
        }
        const QJsonObject meta = spec.value("metadata").toObject();
        for (auto it = meta.begin(); it != meta.end(); ++it)
            QCOMPARE(QString::fromStdString(cat.property(it.key().toStdString()).value_or("?")),
                     it.value().toString());
    } else if (reader == "profile") {
        (void)loadImportProfile(path);
    } else if (reader == "import") {
        const ImportProfile profile = loadImportProfile(path);
        const ImportedRun run = importRun(badDir() + "/" + spec.value("data").toString(), profile);
        checkRun(run.run, spec);
    } else {
        QFAIL(qPrintable("unknown reader " + reader));
    }
}

} // namespace

class TestHostileInputs : public QObject
{
    Q_OBJECT

private slots:
    void everyFileIsInTheManifest();
    void readsAsDocumented_data();
    void readsAsDocumented();
};

void TestHostileInputs::everyFileIsInTheManifest()
{
    const QJsonObject files = manifest();
    QVERIFY2(files.size() > 40, "tests/data/bad/expected.json missing or nearly empty");
    const QStringList onDisk = QDir(badDir()).entryList(QDir::Files);
    for (const QString &name : onDisk)
        if (!isManifest(name))
            QVERIFY2(files.contains(name), qPrintable(name + " has no entry in expected.json"));
    for (auto it = files.begin(); it != files.end(); ++it)
        QVERIFY2(onDisk.contains(it.key()), qPrintable(it.key() + " is listed but missing"));
}

void TestHostileInputs::readsAsDocumented_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QJsonObject>("spec");
    const QJsonObject files = manifest();
    for (auto it = files.begin(); it != files.end(); ++it) {
        QTest::newRow(qPrintable(it.key())) << it.key() << it.value().toObject();
        // A run CSV file in the pulse layout also goes through the streaming reader, which must
        // give the same repair or the same documented error.
        QJsonObject spec = it.value().toObject();
        if (spec.value("reader").toString() == QLatin1String("run_csv") &&
            PulseCsvReader::isPulseCsv(badDir() + "/" + it.key())) {
            spec.insert("reader", QStringLiteral("pulse_stream"));
            QTest::newRow(qPrintable(it.key() + QStringLiteral(" (stream)"))) << it.key() << spec;
            spec.insert("reader", QStringLiteral("pulse_stream_threads"));
            QTest::newRow(qPrintable(it.key() + QStringLiteral(" (stream, 2 threads)")))
                << it.key() << spec;
        }
    }
}

void TestHostileInputs::readsAsDocumented()
{
    QFETCH(QString, file);
    QFETCH(QJsonObject, spec);
    const QString path = badDir() + "/" + file;
    const QString reader = spec.value("reader").toString();
    if (spec.value("ok").toBool()) {
        try {
            readAndCheck(reader, path, spec);
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QString("expected to be read, got: ") + e.what()));
        }
        return;
    }
    try {
        readAndCheck(reader, path, spec);
    } catch (const InputError &e) {
        const QString message = QString::fromStdString(e.what());
        for (const QJsonValue &fragment : spec.value("error").toArray())
            QVERIFY2(message.contains(fragment.toString()),
                     qPrintable("message lacks '" + fragment.toString() + "': " + message));
        QVERIFY2(message.contains(file), qPrintable("message does not name the file: " + message));
        if (spec.contains("line"))
            QCOMPARE(e.location().line, spec.value("line").toInteger());
        if (spec.contains("column"))
            QCOMPARE(e.location().column, spec.value("column").toInteger());
        if (spec.contains("field"))
            QCOMPARE(QString::fromStdString(e.location().field), spec.value("field").toString());
        return;
    } catch (const std::exception &e) {
        QFAIL(qPrintable(QString("untyped exception (expected InputError): ") + e.what()));
    }
    QFAIL("accepted a file that must be refused");
}

QTEST_GUILESS_MAIN(TestHostileInputs)
#include "tst_hostileinputs.moc"
