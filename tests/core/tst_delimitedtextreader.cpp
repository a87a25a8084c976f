// The delimited-text reader ("delimited"): committed sample exports (tests/data/import/, written by
// tests/data/tools/make_delimited_samples.py from closed formulas evaluated again here), layout
// detection and its overrides, date-time cells, sample counts, preview, sniffing, and the
// location of every refusal.

#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <charconv>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace torsion::core;

namespace {

// The formulas of make_delimited_samples.py (values printed with 6 decimals).
double casingDeg(int i)
{
    return 0.5 * std::sin(2.0 * std::numbers::pi * 0.05 * i);
}
double ringDeg(int i)
{
    return 0.3 * std::sin(2.0 * std::numbers::pi * 0.05 * i - 0.4);
}
double speedRpm(int i)
{
    return 1500.0 + 2.5 * i;
}

constexpr double kPrinted = 5.1e-7; // half a unit of the 6th decimal, plus rounding

using Formula = std::function<double(int)>;
struct ColumnTruth
{
    std::string id;
    std::string name;
    std::string unit;
    QuantityGuess guess;
    Formula value;
};

QString importPath(const char *name)
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/import/") + QString::fromLatin1(name);
}

const RunReader &reader()
{
    const RunReader *r = ReaderRegistry::instance().find("delimited");
    if (!r)
        qFatal("no delimited reader registered");
    return *r;
}

std::string metadata(const ChannelCatalogue &cat, const std::string &key)
{
    return cat.property(key).value_or("<missing>");
}

std::string channelProperty(const SourceChannel &c, const std::string &key)
{
    for (const SourceProperty &p : c.properties)
        if (p.key == key)
            return p.value;
    return "<missing>";
}

/// Writes `bytes` to a file in `dir` and returns its path.
QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write test file");
    return path;
}

} // namespace

Q_DECLARE_METATYPE(std::vector<ColumnTruth>)

class TestDelimitedTextReader : public QObject
{
    Q_OBJECT

private slots:
    void sampleFiles_data();
    void sampleFiles();
    void preambleMetadata();
    void intervalFromPreambleWithoutTimeColumn();
    void absoluteTimeColumns_data();
    void absoluteTimeColumns();
    void slashDateOrder_data();
    void slashDateOrder();
    void optionsOverrideDetection();
    void badOptions_data();
    void badOptions();
    void refusals_data();
    void refusals();
    void sampleCountSkipsEmptyLines();
    void sampleCountOfLargeFile();
    void readsRequestedColumnsInOrder();
    void previewReadsFirstAndLastRows();
    void sniffAndRegistry();
    void mutatedFilesAreReadOrRefused();
    void decimalCommaNumbersAreExact();
};

void TestDelimitedTextReader::sampleFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("delimiter");
    QTest::addColumn<QString>("decimal");
    QTest::addColumn<int>("rows");
    QTest::addColumn<QString>("timeId");
    QTest::addColumn<std::vector<ColumnTruth>>("columns");

    const auto t = [](double dt) { return Formula([dt](int i) { return i * dt; }); };
    const Formula casing = casingDeg, ring = ringDeg, speed = speedRpm;
    using G = QuantityGuess;

    QTest::newRow("dewesoft ; decimal comma")
        << importPath("dewesoft_semicolon.csv") << ";"
        << "," << 40 << "Time [s]"
        << std::vector<ColumnTruth>{
               {"Time [s]", "Time", "s", G::Time, t(0.001)},
               {"TV casing [deg]", "TV casing", "deg", G::AngularDisplacement, casing},
               {"TV ring [deg]", "TV ring", "deg", G::AngularDisplacement, ring},
               {"Engine speed [rpm]", "Engine speed", "rpm", G::AngularSpeed, speed}};
    QTest::newRow("catman tab, units row, no time")
        << importPath("catman_units.txt") << "tab"
        << "." << 30 << ""
        << std::vector<ColumnTruth>{{"Casing", "Casing", "deg", G::AngularDisplacement, casing},
                                    {"Ring", "Ring", "deg", G::AngularDisplacement, ring},
                                    {"Speed", "Speed", "rpm", G::AngularSpeed, speed}};
    QTest::newRow("labview header blocks, comment column")
        << importPath("labview_header.txt") << "tab"
        << "." << 25 << "X_Value"
        << std::vector<ColumnTruth>{{"X_Value", "X_Value", "", G::Time, t(0.0005)},
                                    {"casing", "casing", "", G::Unknown, casing},
                                    {"ring", "ring", "", G::Unknown, ring}};
    QTest::newRow("whitespace columns")
        << importPath("whitespace_columns.dat") << "whitespace"
        << "." << 20 << "time[s]"
        << std::vector<ColumnTruth>{
               {"time[s]", "time", "s", G::Time, t(0.002)},
               {"casing[deg]", "casing", "deg", G::AngularDisplacement, casing},
               {"ring[deg]", "ring", "deg", G::AngularDisplacement, ring}};
    QTest::newRow("quoted, date-time, repeated header")
        << importPath("quoted_datetime.csv") << ","
        << "." << 12 << "Timestamp"
        << std::vector<ColumnTruth>{
               {"Timestamp", "Timestamp", "s", G::Time, t(0.005)},
               {"Casing angle [deg]", "Casing angle", "deg", G::AngularDisplacement, casing},
               {"Ring, inertia side [deg]", "Ring, inertia side", "deg", G::AngularDisplacement,
                ring},
               {"Speed [rpm]", "Speed", "rpm", G::AngularSpeed, speed},
               {"Speed [rpm] #2", "Speed", "rpm", G::AngularSpeed,
                [](int i) { return speedRpm(i) + 1.0; }}};
    QTest::newRow("german date-time, units row")
        << importPath("german_datetime.csv") << ";"
        << "," << 10 << "Datum/Zeit"
        << std::vector<ColumnTruth>{
               {"Datum/Zeit", "Datum/Zeit", "s", G::Time, t(0.25)},
               {"Drehzahl", "Drehzahl", "U/min", G::AngularSpeed, speed},
               {"Winkel Gehaeuse", "Winkel Gehaeuse", "deg", G::AngularDisplacement, casing}};
    QTest::newRow("BOM + CRLF") << importPath("crlf_bom.csv") << ","
                                << "." << 15 << "Time (s)"
                                << std::vector<ColumnTruth>{
                                       {"Time (s)", "Time", "s", G::Time, t(0.01)},
                                       {"Casing (deg)", "Casing", "deg", G::AngularDisplacement,
                                        casing},
                                       {"Ring (deg)", "Ring", "deg", G::AngularDisplacement, ring}};
}

void TestDelimitedTextReader::sampleFiles()
{
    QFETCH(QString, file);
    QFETCH(QString, delimiter);
    QFETCH(QString, decimal);
    QFETCH(int, rows);
    QFETCH(QString, timeId);
    QFETCH(std::vector<ColumnTruth>, columns);

    const ChannelCatalogue cat = reader().listChannels(file, {});
    QCOMPARE(QString::fromStdString(cat.reader), QStringLiteral("delimited"));
    QCOMPARE(QString::fromStdString(metadata(cat, "reader.delimiter")), delimiter);
    QCOMPARE(QString::fromStdString(metadata(cat, "reader.decimal")), decimal);
    QCOMPARE(cat.channels.size(), columns.size());
    for (std::size_t k = 0; k < columns.size(); ++k) {
        const SourceChannel &c = cat.channels[k];
        QCOMPARE(QString::fromStdString(c.id), QString::fromStdString(columns[k].id));
        QCOMPARE(QString::fromStdString(c.name), QString::fromStdString(columns[k].name));
        QCOMPARE(QString::fromStdString(c.unit), QString::fromStdString(columns[k].unit));
        QCOMPARE(c.samples, static_cast<std::int64_t>(rows));
        QCOMPARE(static_cast<int>(c.guess), static_cast<int>(columns[k].guess));
        const bool isTime = c.id == timeId.toStdString();
        QCOMPARE(QString::fromStdString(c.timeChannel), isTime ? QString() : timeId);
    }

    const std::vector<ChannelData> data = reader().read(file, {}, {});
    QCOMPARE(data.size(), columns.size());
    for (std::size_t k = 0; k < columns.size(); ++k) {
        QCOMPARE(QString::fromStdString(data[k].id), QString::fromStdString(columns[k].id));
        QCOMPARE(data[k].values.size(), static_cast<std::size_t>(rows));
        for (int i = 0; i < rows; ++i)
            TORSION_COMPARE_NEAR(data[k].values[static_cast<std::size_t>(i)], columns[k].value(i),
                                 kPrinted, 1e-12);
    }
}

void TestDelimitedTextReader::preambleMetadata()
{
    const ChannelCatalogue dewe = reader().listChannels(importPath("dewesoft_semicolon.csv"), {});
    QCOMPARE(metadata(dewe, "Start time"), std::string("01.03.2024 12:00:00"));
    QCOMPARE(metadata(dewe, "Sample rate"), std::string("1000; Hz"));
    QCOMPARE(metadata(dewe, "Test"), std::string("TV damper run-up 3"));
    QCOMPARE(metadata(dewe, "reader.header_line"), std::string("6"));
    QCOMPARE(metadata(dewe, "reader.units_line"), std::string("none"));
    QCOMPARE(metadata(dewe, "reader.first_data_line"), std::string("7"));
    // The time column rules: no dt from the sample rate line.
    QVERIFY(!dewe.channels[1].dt_s.has_value());

    const ChannelCatalogue catman = reader().listChannels(importPath("catman_units.txt"), {});
    QCOMPARE(metadata(catman, "File"), std::string("C:\\Data\\run_0815.bin"));
    QCOMPARE(metadata(catman, "Date"), std::string("2024-03-01"));
    QCOMPARE(metadata(catman, "Operator"), std::string("Mueller"));
    QCOMPARE(metadata(catman, "reader.header_line"), std::string("7"));
    QCOMPARE(metadata(catman, "reader.units_line"), std::string("8"));

    const ChannelCatalogue lv = reader().listChannels(importPath("labview_header.txt"), {});
    QCOMPARE(metadata(lv, "Writer_Version"), std::string("2"));
    QCOMPARE(metadata(lv, "Decimal_Separator"), std::string("."));
    QCOMPARE(metadata(lv, "Delta_X"), std::string("0.000500; 0.000500"));
    QCOMPARE(metadata(lv, "Samples"), std::string("25; 25"));
    QCOMPARE(metadata(lv, "reader.header_line"), std::string("22"));

    const ChannelCatalogue ws = reader().listChannels(importPath("whitespace_columns.dat"), {});
    QCOMPARE(metadata(ws, "dt"), std::string("0.002 s"));
}

void TestDelimitedTextReader::intervalFromPreambleWithoutTimeColumn()
{
    const ChannelCatalogue cat = reader().listChannels(importPath("catman_units.txt"), {});
    for (const SourceChannel &c : cat.channels) {
        QVERIFY(c.dt_s.has_value());
        TORSION_COMPARE_NEAR(*c.dt_s, 1.0 / 2400.0, 0.0, 1e-15);
        QVERIFY(c.timeChannel.empty());
    }
    const std::vector<ChannelData> data =
        reader().read(importPath("catman_units.txt"), std::vector<std::string>{"Ring"}, {});
    QVERIFY(data.front().dt_s.has_value());
    TORSION_COMPARE_NEAR(*data.front().dt_s, 1.0 / 2400.0, 0.0, 1e-15);

    // Other spellings: interval with a unit, a rate in kHz, a LabVIEW Delta_X.
    QTemporaryDir dir;
    const struct
    {
        const char *line;
        double dt_s;
    } cases[] = {{"# Sample interval: 0.5 ms", 5e-4},
                 {"Abtastrate;10;kHz", 1e-4},
                 {"dt=1e-4", 1e-4},
                 {"Delta_X\t2.000000E-6\t2.000000E-6", 2e-6}};
    for (const auto &c : cases) {
        const bool tab = std::string(c.line).find('\t') != std::string::npos;
        const bool semi = std::string(c.line).find(';') != std::string::npos;
        const char d = tab ? '\t' : semi ? ';' : ',';
        QByteArray text = QByteArray(c.line) + "\ncasing [deg]" + d + "ring [deg]\n";
        for (int i = 0; i < 4; ++i)
            text += QByteArray::number(i) + d + QByteArray::number(2 * i) + "\n";
        const QString path = writeFile(dir, QStringLiteral("dt.csv"), text);
        const ChannelCatalogue cat2 = reader().listChannels(path, {});
        QVERIFY2(cat2.channels.front().dt_s.has_value(), c.line);
        TORSION_COMPARE_NEAR(*cat2.channels.front().dt_s, c.dt_s, 0.0, 1e-12);
    }
}

void TestDelimitedTextReader::absoluteTimeColumns_data()
{
    QTest::addColumn<QByteArray>("cells"); // time stamps, one per line
    QTest::addColumn<QString>("start");
    QTest::addColumn<std::vector<double>>("seconds");
    QTest::newRow("ISO T") << QByteArray("2024-03-01T12:00:00.125\n2024-03-01T12:00:01.5\n")
                           << "2024-03-01T12:00:00.125" << std::vector<double>{0.0, 1.375};
    QTest::newRow("ISO blank, zone")
        << QByteArray("2024-03-01 12:00:00Z\n2024-03-01 13:00:00.5+01:00\n")
        << "2024-03-01T12:00:00Z" << std::vector<double>{0.0, 0.5};
    QTest::newRow("German day first")
        << QByteArray("31.12.2023 23:59:59.75\n01.01.2024 00:00:00.25\n")
        << "2023-12-31T23:59:59.75" << std::vector<double>{0.0, 0.5};
    QTest::newRow("year first slash (LabVIEW)")
        << QByteArray("2012/11/09 15:49:25.171\n2012/11/09 15:49:26.171\n")
        << "2012-11-09T15:49:25.171" << std::vector<double>{0.0, 1.0};
    QTest::newRow("time of day") << QByteArray("08:00:00.000001\n08:00:00.000003\n")
                                 << "08:00:00.000001" << std::vector<double>{0.0, 2e-6};
    QTest::newRow("leap year 2000, 1900 not")
        << QByteArray("2000-02-28 00:00:00\n2000-03-01 00:00:00\n") << "2000-02-28T00:00:00"
        << std::vector<double>{0.0, 2 * 86400.0};
}

void TestDelimitedTextReader::absoluteTimeColumns()
{
    QFETCH(QByteArray, cells);
    QFETCH(QString, start);
    QFETCH(std::vector<double>, seconds);
    QByteArray text = "Time,casing [deg]\n";
    int i = 0;
    for (const QByteArray &cell : cells.split('\n'))
        if (!cell.isEmpty())
            text += cell + "," + QByteArray::number(i++) + "\n";
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("abs.csv"), text);
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(QString::fromStdString(metadata(cat, "start_datetime")), start);
    QCOMPARE(QString::fromStdString(channelProperty(cat.channels[0], "start_datetime")), start);
    QCOMPARE(QString::fromStdString(cat.channels[1].timeChannel), QStringLiteral("Time"));
    const std::vector<ChannelData> data = reader().read(path, {}, {});
    QCOMPARE(data[0].values.size(), seconds.size());
    for (std::size_t k = 0; k < seconds.size(); ++k)
        TORSION_COMPARE_NEAR(data[0].values[k], seconds[k], 1e-9, 0.0);
}

void TestDelimitedTextReader::slashDateOrder_data()
{
    QTest::addColumn<QByteArray>("first");
    QTest::addColumn<QByteArray>("second");
    QTest::addColumn<QString>("option");
    QTest::addColumn<double>("difference_s");
    QTest::addColumn<QString>("warning");
    // 01/03 -> 02/03: one day (day first) or one month (February 2024: 29 days, month first).
    QTest::newRow("ambiguous: day first")
        << QByteArray("01/03/2024 00:00") << QByteArray("02/03/2024 00:00") << "" << 86400.0
        << "ambiguous";
    QTest::newRow("ambiguous, month_first option")
        << QByteArray("01/03/2024 00:00") << QByteArray("01/04/2024 00:00") << "month_first"
        << 86400.0 << "";
    QTest::newRow("day above 12 second: month first")
        << QByteArray("03/12/2024 00:00") << QByteArray("03/13/2024 00:00") << "" << 86400.0
        << "month first";
    QTest::newRow("day above 12 first: day first")
        << QByteArray("13/03/2024 00:00") << QByteArray("14/03/2024 00:00") << "" << 86400.0 << "";
}

void TestDelimitedTextReader::slashDateOrder()
{
    QFETCH(QByteArray, first);
    QFETCH(QByteArray, second);
    QFETCH(QString, option);
    QFETCH(double, difference_s);
    QFETCH(QString, warning);
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("slash.csv"),
                                   "Date;casing [deg]\n" + first + ";1\n" + second + ";2\n");
    ReaderOptions options;
    if (!option.isEmpty())
        options.push_back({"date_order", option.toStdString()});
    const ChannelCatalogue cat = reader().listChannels(path, options);
    bool found = warning.isEmpty();
    for (const std::string &w : cat.warnings)
        found = found || QString::fromStdString(w).contains(warning);
    QVERIFY2(found, qPrintable("no warning containing " + warning));
    if (warning.isEmpty())
        QVERIFY(cat.warnings.empty());
    const std::vector<ChannelData> data = reader().read(path, {}, options);
    TORSION_COMPARE_NEAR(data[0].values[1], difference_s, 0.0, 1e-15);
}

void TestDelimitedTextReader::optionsOverrideDetection()
{
    QTemporaryDir dir;
    // Integers only in the inspected lines: '.' or ',' cannot be told apart. With ';' the
    // decimal comma is taken (the European export it usually is); a '.' decimal further down is
    // refused with its line, and the option pins '.'.
    QByteArray ints = "t;a\n";
    for (int i = 0; i < 450; ++i)
        ints += QByteArray::number(i) + ";" + QByteArray::number(2 * i) + "\n";
    ints += "450;3.5\n";
    const QString intsPath = writeFile(dir, QStringLiteral("ints.csv"), ints);
    const ChannelCatalogue intsCat = reader().listChannels(intsPath, {});
    QCOMPARE(metadata(intsCat, "reader.decimal"), std::string(","));
    bool refused = false;
    try {
        (void)reader().read(intsPath, {}, {});
    } catch (const InputError &e) {
        refused = true;
        QCOMPARE(e.location().line, 452);
        QCOMPARE(e.location().column, 2);
        QVERIFY2(QString(e.what()).contains("decimal separator ','"), e.what());
    }
    QVERIFY(refused);
    const std::vector<ChannelData> point =
        reader().read(intsPath, {}, ReaderOptions{{"decimal", "."}});
    TORSION_COMPARE_NEAR(point[1].values[450], 3.5, 0.0, 0.0);
    TORSION_COMPARE_NEAR(point[1].values[449], 898.0, 0.0, 0.0);
    // ... and a decimal comma in the first lines decides it without options.
    const QString early = writeFile(dir, QStringLiteral("early.csv"), "t;a\n0;1\n1;2\n2;3,5\n");
    TORSION_COMPARE_NEAR(reader().read(early, {}, {})[1].values[2], 3.5, 0.0, 0.0);

    // header_line / units_line / first_data_line / time_column given explicitly.
    const QString odd = writeFile(dir, QStringLiteral("odd.txt"),
                                  "names\tangle\tspeed\n"
                                  "units\tdeg\trpm\n"
                                  "note\tsecond run\t\n"
                                  "0.5\t1.5\t100\n"
                                  "0.25\t2.5\t200\n");
    const ReaderOptions opts{{"header_line", "1"},
                             {"units_line", "2"},
                             {"first_data_line", "4"},
                             {"time_column", "none"}};
    const ChannelCatalogue cat = reader().listChannels(odd, opts);
    QCOMPARE(cat.channels.size(), std::size_t(3));
    QCOMPARE(cat.channels[1].unit, std::string("deg"));
    QCOMPARE(cat.channels[2].unit, std::string("rpm"));
    QVERIFY(cat.channels[0].timeChannel.empty());
    QCOMPARE(cat.channels[0].samples, 2);
    const std::vector<ChannelData> data =
        reader().read(odd, std::vector<std::string>{"speed"}, opts);
    TORSION_COMPARE_NEAR(data[0].values[1], 200.0, 0.0, 0.0);

    // time_column by index; a headerless file gets "Column n" ids.
    const QString bare = writeFile(dir, QStringLiteral("bare.txt"), "5 0.0\n6 0.1\n7 0.2\n");
    const ChannelCatalogue b = reader().listChannels(bare, ReaderOptions{{"time_column", "2"}});
    QCOMPARE(b.channels[0].id, std::string("Column 1"));
    QCOMPARE(b.channels[0].timeChannel, std::string("Column 2"));
    QCOMPARE(b.channels[1].guess, QuantityGuess::Time);

    // The delimiter option: "0,1" under ';' is one column with a decimal comma (that is what
    // the option asks for); with a '.' decimal too, nothing is a number.
    const QString c = writeFile(dir, QStringLiteral("c.csv"), "t,a\n0,1\n1,2\n");
    QCOMPARE(reader().listChannels(c, {}).channels.size(), std::size_t(2));
    const std::vector<ChannelData> semi = reader().read(c, {}, ReaderOptions{{"delimiter", ";"}});
    QCOMPARE(semi.size(), std::size_t(1));
    QCOMPARE(semi[0].id, std::string("t,a"));
    TORSION_COMPARE_NEAR(semi[0].values[1], 1.2, 0.0, 0.0);
    QVERIFY_THROWS_EXCEPTION(
        InputError,
        (void)reader().listChannels(c, ReaderOptions{{"delimiter", ";"}, {"decimal", "."}}));
}

void TestDelimitedTextReader::badOptions_data()
{
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("fragment");
    QTest::newRow("delimiter") << "delimiter"
                               << "|"
                               << "expected \",\"";
    QTest::newRow("decimal") << "decimal"
                             << ";"
                             << "expected \".\" or \",\"";
    QTest::newRow("header_line") << "header_line"
                                 << "0"
                                 << "line number >= 1";
    QTest::newRow("header_line text") << "header_line"
                                      << "two"
                                      << "line number >= 1";
    QTest::newRow("units_line far") << "units_line"
                                    << "900"
                                    << "beyond the first";
    QTest::newRow("time_column") << "time_column"
                                 << "Zeit"
                                 << "no column 'Zeit'";
    QTest::newRow("date_order") << "date_order"
                                << "ymd"
                                << "day_first";
}

void TestDelimitedTextReader::badOptions()
{
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(QString, fragment);
    try {
        (void)reader().listChannels(importPath("crlf_bom.csv"),
                                    ReaderOptions{{key.toStdString(), value.toStdString()}});
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains(fragment), e.what());
        QCOMPARE(QString::fromStdString(e.location().field), "reader_options/" + key);
        return;
    }
    QFAIL("accepted a bad option");
}

void TestDelimitedTextReader::refusals_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("fragment");
    const QByteArray head = "Time [s];casing [deg];ring [deg]\n0,0;1,0;2,0\n";
    QTest::newRow("text cell") << head + "0,1;x1;2,0\n"
                               << 3 << 2 << "casing [deg]"
                               << "expected a number (decimal separator ',', fields separated "
                                  "by ';'), found 'x1'";
    QTest::newRow("short row") << head + "0,1;1,0\n"
                               << 3 << 3 << "ring [deg]"
                               << "expected 3 fields as in the header (line 1), found 2";
    QTest::newRow("long row") << head + "0,1;1,0;2,0;3,0\n"
                              << 3 << 4 << ""
                              << "expected 3 fields as in the header (line 1), found more";
    QTest::newRow("empty cell") << head + "0,1;;2,0\n"
                                << 3 << 2 << "casing [deg]"
                                << "empty cell";
    QTest::newRow("blank-only cell") << head + "0,1;  ;2,0\n"
                                     << 3 << 2 << "casing [deg]"
                                     << "empty cell";
    QTest::newRow("nan") << head + "0,1;nan;2,0\n"
                         << 3 << 2 << "casing [deg]"
                         << "finite number";
    QTest::newRow("-inf") << head + "0,1;1,0;-inf\n"
                          << 3 << 3 << "ring [deg]"
                          << "finite number";
    QTest::newRow("1e400") << head + "0,1;1e400;2,0\n"
                           << 3 << 2 << "casing [deg]"
                           << "out of range";
    QTest::newRow("point in a comma file") << head + "0,1;1.5;2,0\n"
                                           << 3 << 2 << "casing [deg]"
                                           << "found '1.5'";
    QTest::newRow("time back") << head + "0,2;1,0;2,0\n0,1;1,0;2,0\n"
                               << 4 << 1 << "Time [s]"
                               << "is before the time on line 3";
    QTest::newRow("time repeated") << head + "0,0;1,0;2,0\n"
                                   << 3 << 1 << "Time [s]"
                                   << "repeated time 0 (as on line 2)";
    QTest::newRow("lone CR in data") << head + "0,1;1,0;2,0\r0,2;1,0;2,0\n"
                                     << 3 << 12 << ""
                                     << "carriage return";
    QTest::newRow("unterminated quote") << head + "0,1;\"1,0;2,0\n"
                                        << 3 << 2 << "casing [deg]"
                                        << "unterminated quoted field";
    QTest::newRow("line break in quotes") << head + "0,1;\"1\n,0\";2,0\n"
                                          << 3 << 2 << "casing [deg]"
                                          << "line breaks inside quotes are not supported";
    QTest::newRow("bad date later")
        << QByteArray(
               "Time,a\n2024-03-01T00:00:00,1\n2024-03-01T00:00:01,2\n2024-02-30T00:00:00,3\n")
        << 4 << 1 << "Time"
        << "expected a date / time";
    QTest::newRow("empty file") << QByteArray() << 0 << 0 << ""
                                << "empty file";
    QTest::newRow("blank lines only") << QByteArray("\n \r\n\n") << 0 << 0 << ""
                                      << "empty file";
    QTest::newRow("header only") << QByteArray("a;b;c\n") << 1 << 0 << ""
                                 << "header only";
    QTest::newRow("no numbers") << QByteArray("a;b\nc;d\ne;f\n") << 0 << 0 << ""
                                << "no data found";
    QTest::newRow("UTF-16 BE") << QByteArray("\xFE\xFF\x00t\x00\n", 6) << 1 << 0 << ""
                               << "UTF-16";
    QTest::newRow("UTF-16 no BOM") << QByteArray("t\0,\0a\0\n\0", 8) << 1 << 0 << ""
                                   << "NUL bytes";
    QTest::newRow("CR line ends") << QByteArray("t,a\r0,1\r1,2\r") << 1 << 4 << ""
                                  << "carriage return";
}

void TestDelimitedTextReader::refusals()
{
    QFETCH(QByteArray, text);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, field);
    QFETCH(QString, fragment);
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("bad.csv"), text);
    try {
        (void)reader().listChannels(path, {});
        (void)reader().read(path, {}, {});
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains(fragment), e.what());
        QCOMPARE(QString::fromStdString(e.location().file), path);
        QCOMPARE(e.location().line, line);
        QCOMPARE(e.location().column, column);
        QCOMPARE(QString::fromStdString(e.location().field), field);
        return;
    }
    QFAIL("accepted a file that must be refused");
}

void TestDelimitedTextReader::sampleCountSkipsEmptyLines()
{
    // Empty lines (LF and CRLF) inside and after the data are not rows; counted on either side
    // of the 64-byte blocks of the fast count.
    QTemporaryDir dir;
    for (int pad = 0; pad < 70; pad += 7) {
        QByteArray text = "Time [s],casing [deg]\r\n";
        int rows = 0;
        for (int i = 0; i < 50; ++i) {
            text += QByteArray::number(i) + "," + QByteArray(static_cast<qsizetype>(pad % 5), '0') +
                    QByteArray::number(i * 3) + (i % 2 ? "\r\n" : "\n");
            ++rows;
            if (i % 9 == pad % 9)
                text += i % 2 ? "\n" : "\r\n";
        }
        text += "\n\r\n";
        if (pad % 2)
            text += QByteArray::number(1000) + ",1"; // unterminated last row
        rows += pad % 2;
        const QString path = writeFile(dir, QStringLiteral("blank.csv"), text);
        const ChannelCatalogue cat = reader().listChannels(path, {});
        QCOMPARE(cat.channels[1].samples, static_cast<std::int64_t>(rows));
        const std::vector<ChannelData> data = reader().read(path, {}, {});
        QCOMPARE(data[1].values.size(), static_cast<std::size_t>(rows));
        TORSION_COMPARE_NEAR(data[1].values[49], 147.0, 0.0, 0.0);
    }
}

void TestDelimitedTextReader::sampleCountOfLargeFile()
{
    // Past the 4 MiB head the count streams through 1 MiB reads: empty lines (LF, CRLF) land
    // on every offset modulo 64 and across the piece boundaries.
    QByteArray text = "Time [s];casing [deg]\n";
    std::int64_t rows = 0;
    std::mt19937_64 rng(7);
    while (text.size() < 6'500'000) {
        text += QByteArray::number(rows) + ";" + QByteArray::number(rows % 97) +
                (rng() % 2 ? "\r\n" : "\n");
        ++rows;
        if (rng() % 13 == 0)
            text += rng() % 2 ? "\r\n" : "\n";
    }
    text += QByteArray::number(rows) + ";1\r"; // unterminated, CR only
    ++rows;
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("large.csv"), text);
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels[0].samples, rows);
    const std::vector<ChannelData> data = reader().read(path, {}, {});
    QCOMPARE(static_cast<std::int64_t>(data[0].values.size()), rows);
    TORSION_COMPARE_NEAR(data[0].values.back(), static_cast<double>(rows - 1), 0.0, 0.0);
}

void TestDelimitedTextReader::readsRequestedColumnsInOrder()
{
    const QString path = importPath("dewesoft_semicolon.csv");
    const std::vector<std::string> ids{"Engine speed [rpm]", "TV casing", "Engine speed [rpm]"};
    const std::vector<ChannelData> data = reader().read(path, ids, {});
    QCOMPARE(data.size(), std::size_t(3));
    QCOMPARE(data[1].id, std::string("TV casing [deg]")); // found by its name
    for (int i = 0; i < 40; ++i) {
        TORSION_COMPARE_NEAR(data[0].values[static_cast<std::size_t>(i)], speedRpm(i), kPrinted, 0);
        TORSION_COMPARE_NEAR(data[1].values[static_cast<std::size_t>(i)], casingDeg(i), kPrinted,
                             0);
        TORSION_COMPARE_NEAR(data[2].values[static_cast<std::size_t>(i)], speedRpm(i), kPrinted, 0);
    }
    try {
        (void)reader().read(path, std::vector<std::string>{"TV hub"}, {});
        QFAIL("unknown id accepted");
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains("no channel 'TV hub'"), e.what());
        QVERIFY2(QString(e.what()).contains("'TV ring [deg]'"), e.what());
    }
    // Both columns named "Speed": the name is ambiguous, the ids are not.
    try {
        (void)reader().read(importPath("quoted_datetime.csv"), std::vector<std::string>{"Speed"},
                            {});
        QFAIL("ambiguous name accepted");
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains("not unique"), e.what());
    }
}

void TestDelimitedTextReader::previewReadsFirstAndLastRows()
{
    for (const char *name :
         {"dewesoft_semicolon.csv", "quoted_datetime.csv", "labview_header.txt"}) {
        const QString path = importPath(name);
        const ChannelCatalogue cat = reader().listChannels(path, {});
        const std::vector<ChannelData> all = reader().read(path, {}, {});
        // Limit 0: the seeking path (first rows + the last row from the end, no mean).
        const std::vector<ChannelPreview> quick = reader().preview(path, cat, {}, 3, 0);
        // Limit large: the whole-read path with the mean.
        const std::vector<ChannelPreview> full = reader().preview(path, cat, {}, 3, 1 << 30);
        QCOMPARE(quick.size(), cat.channels.size());
        for (std::size_t k = 0; k < quick.size(); ++k) {
            QCOMPARE(quick[k].id, cat.channels[k].id);
            QCOMPARE(quick[k].first.size(), std::size_t(3));
            for (std::size_t i = 0; i < 3; ++i)
                TORSION_COMPARE_NEAR(quick[k].first[i], all[k].values[i], 0.0, 0.0);
            QVERIFY(quick[k].last.has_value());
            TORSION_COMPARE_NEAR(*quick[k].last, all[k].values.back(), 1e-12, 0.0);
            QVERIFY(!quick[k].mean.has_value());
            QVERIFY(full[k].mean.has_value());
            TORSION_COMPARE_NEAR(*full[k].last, all[k].values.back(), 0.0, 0.0);
        }
    }
}

void TestDelimitedTextReader::sniffAndRegistry()
{
    const auto sniffFile = [](const QString &path) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return -1;
        const QByteArray head = f.read(static_cast<qint64>(kSniffBytes));
        return reader().sniff(std::span(reinterpret_cast<const std::byte *>(head.constData()),
                                        static_cast<std::size_t>(head.size())),
                              QFileInfo(path).fileName().toStdString());
    };
    for (const char *name :
         {"dewesoft_semicolon.csv", "catman_units.txt", "labview_header.txt",
          "whitespace_columns.dat", "quoted_datetime.csv", "german_datetime.csv", "crlf_bom.csv"}) {
        const int score = sniffFile(importPath(name));
        QVERIFY2(score >= 50 && score <= 80, qPrintable(QString("%1: %2").arg(name).arg(score)));
        QCOMPARE(QString::fromStdString(ReaderRegistry::instance().detect(importPath(name)).name()),
                 QStringLiteral("delimited"));
    }
    QTemporaryDir dir;
    // A run CSV v1 file still goes to run-csv.
    Run run;
    run.time_s = {0.0, 0.001, 0.002};
    run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, {0.1, 0.2, 0.3}});
    const QString runPath = dir.filePath(QStringLiteral("run.csv"));
    writeRunCsv(run, runPath);
    QCOMPARE(QString::fromStdString(ReaderRegistry::instance().detect(runPath).name()),
             QStringLiteral("run-csv"));
    QVERIFY(sniffFile(runPath) < 90);
    // Binary bytes are not text; a foreign extension lowers the score.
    const QString bin = writeFile(dir, QStringLiteral("x.csv"), QByteArray("\x01\x02\x03t,a\n", 7));
    QCOMPARE(sniffFile(bin), 0);
    const QString log = writeFile(dir, QStringLiteral("x.log"), "t,a\n0,1\n1,2\n");
    QVERIFY(sniffFile(log) < 50);
    QCOMPARE(reader().displayName(), std::string("Delimited text (CSV, TSV, TXT)"));
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("export.asc"));
}

void TestDelimitedTextReader::mutatedFilesAreReadOrRefused()
{
    // The fuzz target's oracle on seeded mutations of the sample files: only InputError, and an
    // accepted file gives every channel with the catalogue's sample count, finite values, and a
    // seeking preview equal to read() on the first values and the last one.
    static const char *const samples[] = {"dewesoft_semicolon.csv",
                                          "catman_units.txt",
                                          "labview_header.txt",
                                          "whitespace_columns.dat",
                                          "quoted_datetime.csv",
                                          "german_datetime.csv",
                                          "crlf_bom.csv"};
    static const QByteArray tokens[] = {";",
                                        ",",
                                        "\t",
                                        "\n",
                                        "\r\n",
                                        "\"",
                                        " ",
                                        "nan",
                                        "1e400",
                                        "-",
                                        ".",
                                        "#",
                                        "[s]",
                                        "Time",
                                        "01.03.2024 12:00:00,5",
                                        "2024-03-01T00:00:00Z",
                                        ":"};
    std::mt19937_64 rng(20260317);
    QTemporaryDir dir;
    int accepted = 0;
    for (int iteration = 0; iteration < 400; ++iteration) {
        QFile f(importPath(samples[iteration % std::size(samples)]));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < edits && !text.isEmpty(); ++k) {
            const auto at = static_cast<qsizetype>(rng() % static_cast<std::uint64_t>(text.size()));
            switch (rng() % 3) {
            case 0:
                text.insert(at, tokens[rng() % std::size(tokens)]);
                break;
            case 1:
                text.remove(at, 1 + static_cast<qsizetype>(rng() % 4));
                break;
            default:
                text.truncate(at);
                break;
            }
        }
        const QString path = writeFile(dir, QStringLiteral("m.csv"), text);
        ChannelCatalogue cat;
        std::vector<ChannelData> data;
        try {
            cat = reader().listChannels(path, {});
            data = reader().read(path, {}, {});
        } catch (const InputError &) {
            continue;
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QString("untyped exception: ") + e.what()));
        }
        ++accepted;
        QCOMPARE(data.size(), cat.channels.size());
        for (std::size_t k = 0; k < data.size(); ++k) {
            QCOMPARE(static_cast<std::int64_t>(data[k].values.size()), cat.channels[k].samples);
            for (const double v : data[k].values)
                QVERIFY(std::isfinite(v));
        }
        const std::vector<ChannelPreview> p = reader().preview(path, cat, {}, 3, 0);
        for (std::size_t k = 0; k < p.size(); ++k) {
            for (std::size_t i = 0; i < p[k].first.size(); ++i)
                QCOMPARE(p[k].first[i], data[k].values[i]);
            if (!data[k].values.empty())
                QCOMPARE(p[k].last.value_or(-1e300), data[k].values.back());
        }
    }
    QVERIFY2(accepted > 40, "the mutations refuse nearly everything: the test checks little");
}

void TestDelimitedTextReader::decimalCommaNumbersAreExact()
{
    // Shortest round-trip texts (up to 17 digits, all exponents) and fixed-decimal texts, written
    // with a decimal comma, must read back bit for bit as std::from_chars reads the '.' text.
    std::mt19937_64 rng(42);
    QByteArray text = "a;b\n";
    std::vector<double> expected;
    for (int i = 0; i < 20000; ++i) {
        double x = 0.0;
        switch (i % 4) {
        case 0:
            do
                x = std::bit_cast<double>(rng());
            while (!std::isfinite(x));
            break;
        case 1:
            x = std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
            break;
        case 2:
            x = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng),
                           static_cast<int>(rng() % 120) - 60);
            break;
        default:
            x = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 1000.0;
            break;
        }
        char buffer[400];
        const auto [end, ec] = i % 3 == 0 ? std::to_chars(buffer, buffer + sizeof buffer, x,
                                                          std::chars_format::fixed, 6)
                                          : std::to_chars(buffer, buffer + sizeof buffer, x);
        QVERIFY(ec == std::errc());
        std::string dotted(buffer, end);
        if (dotted.size() > 60)
            continue; // a fixed text of a huge number: longer than a cell may be
        double truth = 0.0;
        std::from_chars(dotted.data(), dotted.data() + dotted.size(), truth);
        std::string comma = dotted;
        std::replace(comma.begin(), comma.end(), '.', ',');
        text += QByteArray::number(i) + ";" + QByteArray::fromStdString(comma) + "\n";
        expected.push_back(truth);
    }
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("exact.csv"), text);
    const std::vector<ChannelData> data =
        reader().read(path, std::vector<std::string>{"b"}, ReaderOptions{{"decimal", ","}});
    QCOMPARE(data[0].values.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        if (std::bit_cast<std::uint64_t>(data[0].values[i]) !=
            std::bit_cast<std::uint64_t>(expected[i]))
            QFAIL(qPrintable(QString("row %1: %2 read as %3")
                                 .arg(i)
                                 .arg(expected[i], 0, 'g', 17)
                                 .arg(data[0].values[i], 0, 'g', 17)));
}

QTEST_GUILESS_MAIN(TestDelimitedTextReader)
#include "tst_delimitedtextreader.moc"
