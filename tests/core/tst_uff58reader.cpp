// The UFF dataset 58 / 58b reader behind the registry ("uff58"): files built by the independent
// writer of tests/common/Uff58TestWriter.h (from the published record layout) are read back
// value by value in every encoding (ASCII single / double, 58b 4- and 8-byte, both byte
// orders, even and uneven abscissa); several datasets give several channels with their names,
// units and ids; foreign datasets are skipped with a warning, dataset 151 becomes metadata;
// malformed files give InputError naming the file, the dataset / record and the line.

#include <TestCompare.h>
#include <Uff58TestWriter.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace torsion::core;
namespace uff = torsion::test::uff;

namespace {

const RunReader &reader()
{
    const RunReader *r = ReaderRegistry::instance().find("uff58");
    if (!r)
        qFatal("uff58 reader not registered");
    return *r;
}

/// Values exactly representable in E13.5 and in a float: k / 32 for |k| <= 20.
std::vector<double> exactValues(std::size_t n)
{
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
        v.push_back((static_cast<double>(i % 41) - 20.0) * 0.03125);
    return v;
}

/// Values that use every digit of E20.12 and of a double.
std::vector<double> denseValues(std::size_t n)
{
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
        v.push_back(1.7 * std::sin(0.1 * static_cast<double>(i) + 0.3) / 3.0);
    return v;
}

/// Uneven abscissa exactly representable in E13.5 and a float: steps of 1/8 s, growing.
std::vector<double> unevenAbscissa(std::size_t n)
{
    std::vector<double> x;
    double t = 0.5;
    for (std::size_t i = 0; i < n; ++i) {
        x.push_back(t);
        t += 0.125 * static_cast<double>(1 + i % 3);
    }
    return x;
}

class FileMaker
{
public:
    FileMaker() { QVERIFY(m_dir.isValid()); }
    QString write(const QString &name, const std::string &bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(path));
        f.write(bytes.data(), static_cast<qint64>(bytes.size()));
        return path;
    }

private:
    QTemporaryDir m_dir;
};

void compareAll(const std::vector<double> &actual, const std::vector<double> &expected, double rtol)
{
    QCOMPARE(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        TORSION_COMPARE_NEAR(actual[i], expected[i], 0.0, rtol);
}

/// InputError text of reading `path` whole (list, then read all); empty when accepted.
InputError readError(const QString &path)
{
    try {
        (void)reader().listChannels(path, {});
        (void)reader().read(path, {}, {});
    } catch (const InputError &e) {
        return e;
    }
    return InputError({}, "");
}

void requireError(const InputError &e, const QString &path, const QStringList &fragments,
                  std::int64_t line = -1)
{
    const QString text = QString::fromStdString(e.what());
    QVERIFY2(!e.message().empty(), "the file was accepted");
    QCOMPARE(QString::fromStdString(e.location().file), path);
    QVERIFY2(text.contains(path), qPrintable(text));
    for (const QString &f : fragments)
        QVERIFY2(text.contains(f), qPrintable("lacks '" + f + "': " + text));
    if (line >= 0)
        QCOMPARE(e.location().line, line);
}

uff::Function58 timeFunction(const std::string &name, std::vector<double> values)
{
    uff::Function58 f;
    f.idLines[0] = name;
    f.values = std::move(values);
    return f;
}

} // namespace

class TestUff58Reader : public QObject
{
    Q_OBJECT

private slots:
    void registered();
    void encodings_data();
    void encodings();
    void severalRecordsAreSeveralChannels();
    void duplicateNamesGetRecordIds();
    void nameFromResponseWhenIdLineEmpty();
    void foreignDatasetsSkippedHeaderIsMetadata();
    void millisecondAbscissaConvertedToSeconds();
    void frequencyAbscissaIsOwnAbscissa();
    void complexListedButRefused();
    void fortranNumberForms();
    void listingDoesNotParseData();
    void readsRequestedIdsInOrder();
    void previewFirstLastMean();
    void fixedColumnsAndLatin1Labels();
    void mutatedFilesAreReadOrRefused();
    void sniff_data();
    void sniff();
    void malformed_data();
    void malformed();
};

void TestUff58Reader::registered()
{
    const RunReader &r = reader();
    QCOMPARE(QString::fromStdString(r.displayName()),
             QStringLiteral("UFF 58 / 58b (universal file)"));
    const std::vector<std::string> ext = r.extensions();
    for (const char *e : {"uff", "unv", "uf", "58"})
        QVERIFY(std::find(ext.begin(), ext.end(), e) != ext.end());
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("run.unv"));
}

void TestUff58Reader::encodings_data()
{
    QTest::addColumn<int>("encoding");
    QTest::addColumn<int>("precision");
    QTest::addColumn<int>("byteOrder");
    QTest::addColumn<bool>("even");
    QTest::addColumn<bool>("narrowAbscissa");
    QTest::addColumn<bool>("newlineAfterBinary");
    using E = uff::Encoding;
    using P = uff::Precision;
    using B = uff::ByteOrder;
    const auto row = [](const char *name, E e, P p, B b, bool even, bool narrow = false,
                        bool nl = false) {
        QTest::newRow(name) << int(e) << int(p) << int(b) << even << narrow << nl;
    };
    row("ascii single even", E::Ascii, P::Single, B::Little, true);
    row("ascii double even", E::Ascii, P::Double, B::Little, true);
    row("ascii single uneven", E::Ascii, P::Single, B::Little, false);
    row("ascii double uneven", E::Ascii, P::Double, B::Little, false);
    row("58b 4-byte little even", E::Binary, P::Single, B::Little, true);
    row("58b 4-byte big even", E::Binary, P::Single, B::Big, true);
    row("58b 8-byte little even", E::Binary, P::Double, B::Little, true);
    row("58b 8-byte big even", E::Binary, P::Double, B::Big, true);
    row("58b 4-byte little uneven", E::Binary, P::Single, B::Little, false);
    row("58b 4-byte big uneven", E::Binary, P::Single, B::Big, false);
    row("58b 8-byte little uneven", E::Binary, P::Double, B::Little, false);
    row("58b 8-byte big uneven, 4-byte abscissa", E::Binary, P::Double, B::Big, false, true);
    row("58b 8-byte little even, LF after data", E::Binary, P::Double, B::Little, true, false,
        true);
}

void TestUff58Reader::encodings()
{
    QFETCH(int, encoding);
    QFETCH(int, precision);
    QFETCH(int, byteOrder);
    QFETCH(bool, even);
    QFETCH(bool, narrowAbscissa);
    QFETCH(bool, newlineAfterBinary);
    const bool binary = encoding == int(uff::Encoding::Binary);
    const bool dbl = precision == int(uff::Precision::Double);
    const std::size_t n = 37; // not a multiple of any line width
    uff::Function58 f = timeFunction("casing angle", dbl ? denseValues(n) : exactValues(n));
    f.encoding = static_cast<uff::Encoding>(encoding);
    f.precision = static_cast<uff::Precision>(precision);
    f.byteOrder = static_cast<uff::ByteOrder>(byteOrder);
    f.even = even;
    f.abscissaMin = 0.25;
    f.abscissaIncrement = 0.0078125;
    f.narrowBinaryAbscissa = narrowAbscissa;
    f.newlineAfterBinary = newlineAfterBinary;
    if (!even)
        f.abscissa = unevenAbscissa(n);
    f.idLines[1] = "TV damper test bench";
    f.idLines[2] = "17-DEC-26 02:30:00";
    FileMaker files;
    const QString path = files.write("f.uff", uff::dataset58(f));

    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(QString::fromStdString(cat.reader), QStringLiteral("uff58"));
    QCOMPARE(cat.channels.size(), std::size_t(1));
    const SourceChannel &c = cat.channels[0];
    QCOMPARE(QString::fromStdString(c.id), QStringLiteral("casing angle"));
    QCOMPARE(QString::fromStdString(c.name), QStringLiteral("casing angle"));
    QCOMPARE(QString::fromStdString(c.unit), QStringLiteral("deg"));
    QCOMPARE(QString::fromStdString(c.group), QStringLiteral("record 1"));
    QCOMPARE(c.samples, std::int64_t(n));
    QVERIFY(c.guess == QuantityGuess::AngularDisplacement);
    QCOMPARE(c.hasOwnAbscissa, !even);
    QCOMPARE(c.dt_s.has_value(), even);
    if (even) {
        TORSION_COMPARE_NEAR(*c.dt_s, 0.0078125, 0.0, 0.0);
        TORSION_COMPARE_NEAR(c.start_s, 0.25, 0.0, 0.0);
    }
    const auto prop = [&](const char *key) {
        for (const SourceProperty &p : c.properties)
            if (p.key == key)
                return QString::fromStdString(p.value);
        return QStringLiteral("<missing>");
    };
    QCOMPARE(prop("id_line_2"), QStringLiteral("TV damper test bench"));
    QCOMPARE(prop("id_line_3"), QStringLiteral("17-DEC-26 02:30:00"));
    QCOMPARE(prop("format"), binary ? QStringLiteral("58b") : QStringLiteral("58"));
    QVERIFY(prop("function_type").startsWith("1 "));
    QCOMPARE(prop("abscissa_unit"), QStringLiteral("s"));
    QCOMPARE(prop("ordinate_label"), QStringLiteral("Angle"));

    const std::vector<ChannelData> data = reader().read(path, {}, {});
    QCOMPARE(data.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(data[0].id), QStringLiteral("casing angle"));
    // Truth: the writer's values; ASCII double keeps 13 significant digits, float the exact
    // single-precision values chosen, 58b double every bit.
    const double rtol = dbl && !binary ? 1e-12 : 0.0;
    compareAll(data[0].values, f.values, rtol);
    if (even) {
        QVERIFY(data[0].abscissa_s.empty());
        QVERIFY(data[0].dt_s.has_value());
        TORSION_COMPARE_NEAR(*data[0].dt_s, 0.0078125, 0.0, 0.0);
        TORSION_COMPARE_NEAR(data[0].start_s, 0.25, 0.0, 0.0);
    } else {
        QVERIFY(!data[0].dt_s.has_value());
        compareAll(data[0].abscissa_s, f.abscissa, 0.0);
    }
}

void TestUff58Reader::severalRecordsAreSeveralChannels()
{
    uff::Function58 a = timeFunction("casing", exactValues(10));
    uff::Function58 b = timeFunction("ring speed", denseValues(12));
    b.encoding = uff::Encoding::Binary;
    b.ordinateAxis = {11, 0, 0, 0, "Speed", "rpm"};
    b.abscissaIncrement = 0.5e-3;
    uff::Function58 c = timeFunction("tacho", exactValues(7));
    c.precision = uff::Precision::Single;
    c.ordinateAxis = {1, 0, 0, 0, "Voltage", "V"};
    FileMaker files;
    const QString path =
        files.write("three.unv", uff::dataset58(a) + uff::dataset58(b) + uff::dataset58(c));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(3));
    const char *ids[] = {"casing", "ring speed", "tacho"};
    const char *units[] = {"deg", "rpm", "V"};
    for (std::size_t i = 0; i < 3; ++i) {
        QCOMPARE(QString::fromStdString(cat.channels[i].id), QString(ids[i]));
        QCOMPARE(QString::fromStdString(cat.channels[i].unit), QString(units[i]));
        QCOMPARE(QString::fromStdString(cat.channels[i].group),
                 QStringLiteral("record %1").arg(i + 1));
    }
    QVERIFY(cat.channels[1].guess == QuantityGuess::AngularSpeed);
    TORSION_COMPARE_NEAR(*cat.channels[1].dt_s, 0.5e-3, 0.0, 0.0);
    QVERIFY(cat.warnings.empty());
    const std::vector<ChannelData> data = reader().read(path, {}, {});
    QCOMPARE(data.size(), std::size_t(3));
    compareAll(data[0].values, a.values, 1e-12);
    compareAll(data[1].values, b.values, 0.0);
    compareAll(data[2].values, c.values, 0.0);
}

void TestUff58Reader::duplicateNamesGetRecordIds()
{
    uff::Function58 a = timeFunction("angle", exactValues(4));
    uff::Function58 b = timeFunction("angle", denseValues(5));
    uff::Function58 c = timeFunction("speed", exactValues(6));
    FileMaker files;
    const QString path =
        files.write("dup.uff", uff::dataset58(a) + uff::foreignDataset(164, {"units line"}) +
                                   uff::dataset58(b) + uff::dataset58(c));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(3));
    // N counts every dataset of the file, the skipped 164 too.
    QCOMPARE(QString::fromStdString(cat.channels[0].id), QStringLiteral("record 1/angle"));
    QCOMPARE(QString::fromStdString(cat.channels[1].id), QStringLiteral("record 3/angle"));
    QCOMPARE(QString::fromStdString(cat.channels[2].id), QStringLiteral("speed"));
    const std::vector<std::string> ids{"record 3/angle"};
    const std::vector<ChannelData> d = reader().read(path, ids, {});
    QCOMPARE(d.size(), std::size_t(1));
    compareAll(d[0].values, b.values, 1e-12);
    // The ambiguous name is refused, naming the ids.
    try {
        (void)reader().read(path, std::vector<std::string>{"angle"}, {});
        QFAIL("ambiguous name accepted");
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains("record 1/angle"), e.what());
    }
}

void TestUff58Reader::nameFromResponseWhenIdLineEmpty()
{
    uff::Function58 f = timeFunction("NONE", exactValues(3));
    f.responseEntity = "DAMPER";
    f.responseNode = 12;
    f.responseDirection = -4;
    uff::Function58 g = timeFunction("", exactValues(3));
    g.responseNode = 3;
    g.responseDirection = 6;
    FileMaker files;
    const QString path = files.write("n.uff", uff::dataset58(f) + uff::dataset58(g));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(QString::fromStdString(cat.channels[0].name), QStringLiteral("DAMPER 12 -RX"));
    QCOMPARE(QString::fromStdString(cat.channels[1].name), QStringLiteral("node 3 +RZ"));
}

void TestUff58Reader::foreignDatasetsSkippedHeaderIsMetadata()
{
    uff::Function58 f = timeFunction("casing", exactValues(8));
    FileMaker files;
    const std::string text =
        uff::dataset151("crank_v3.mf1", "Damper rig, run 7", "I-DEAS Test") +
        uff::foreignDataset(164, {"         1  SI - mks (Newton)  2",
                                  "  1.00000000000000000D+00  1.00000000000000000D+00"}) +
        uff::dataset58(f) +
        uff::foreignDataset(2411, {"         1         0         0        11",
                                   "   0.0000000000000000E+00   0.0000000000000000E+00"}) +
        "\n" + // a blank line between datasets is tolerated
        uff::foreignDataset(164, {"         1  SI"});
    const QString path = files.write("mixed.uff", text);
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(cat.channels[0].group), QStringLiteral("record 3"));
    QCOMPARE(QString::fromStdString(cat.property("model_file_name").value_or("?")),
             QStringLiteral("crank_v3.mf1"));
    QCOMPARE(QString::fromStdString(cat.property("model_file_description").value_or("?")),
             QStringLiteral("Damper rig, run 7"));
    QCOMPARE(QString::fromStdString(cat.property("database_program").value_or("?")),
             QStringLiteral("I-DEAS Test"));
    QCOMPARE(QString::fromStdString(cat.property("universal_file_written").value_or("?")),
             QStringLiteral("17-DEC-26 02:32:00"));
    QCOMPARE(QString::fromStdString(cat.property("datasets").value_or("?")), QStringLiteral("5"));
    QCOMPARE(cat.warnings.size(), std::size_t(2));
    QVERIFY2(
        QString::fromStdString(cat.warnings[0]).contains("skipped 2 datasets 164 (dataset 2, 5)"),
        cat.warnings[0].c_str());
    QVERIFY2(QString::fromStdString(cat.warnings[1]).contains("skipped 1 dataset 2411 (dataset 4)"),
             cat.warnings[1].c_str());
    compareAll(reader().read(path, {}, {})[0].values, f.values, 0.0);
}

void TestUff58Reader::millisecondAbscissaConvertedToSeconds()
{
    uff::Function58 f = timeFunction("ring", exactValues(5));
    f.abscissaAxis = {17, 0, 0, 0, "Time", "ms"};
    f.abscissaMin = 2.0;
    f.abscissaIncrement = 0.5;
    uff::Function58 g = timeFunction("casing", exactValues(4));
    g.even = false;
    g.abscissa = {1.0, 2.0, 4.0, 8.0};
    g.abscissaAxis = {17, 0, 0, 0, "Time", "ms"};
    uff::Function58 h = timeFunction("no unit", exactValues(4));
    h.abscissaAxis = {17, 0, 0, 0, "NONE", "NONE"};
    h.abscissaIncrement = 0.25;
    FileMaker files;
    const QString path =
        files.write("ms.uff", uff::dataset58(f) + uff::dataset58(g) + uff::dataset58(h));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    TORSION_COMPARE_NEAR(*cat.channels[0].dt_s, 0.5e-3, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(cat.channels[0].start_s, 2.0e-3, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(*cat.channels[2].dt_s, 0.25, 0.0, 0.0); // time response: s assumed
    const std::vector<ChannelData> d = reader().read(path, {}, {});
    TORSION_COMPARE_NEAR(*d[0].dt_s, 0.5e-3, 0.0, 1e-15);
    compareAll(d[1].abscissa_s, {1e-3, 2e-3, 4e-3, 8e-3}, 1e-15);
    QVERIFY(cat.warnings.empty());
}

void TestUff58Reader::frequencyAbscissaIsOwnAbscissa()
{
    uff::Function58 f = timeFunction("ring spectrum", exactValues(6));
    f.functionType = 12; // spectrum, real
    f.abscissaAxis = {18, 0, 0, 0, "Frequency", "Hz"};
    f.abscissaMin = 10.0;
    f.abscissaIncrement = 2.5;
    FileMaker files;
    const QString path = files.write("spec.uff", uff::dataset58(f));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    const SourceChannel &c = cat.channels[0];
    QVERIFY(c.hasOwnAbscissa);
    QVERIFY(!c.dt_s.has_value());
    QCOMPARE(cat.warnings.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(cat.warnings[0]).contains("not a time"),
             cat.warnings[0].c_str());
    const std::vector<ChannelData> d = reader().read(path, {}, {});
    compareAll(d[0].values, f.values, 0.0);
    compareAll(d[0].abscissa_s, {10.0, 12.5, 15.0, 17.5, 20.0, 22.5}, 0.0);
}

void TestUff58Reader::complexListedButRefused()
{
    uff::Function58 frf = timeFunction("FRF ring/casing", exactValues(8)); // 4 complex values
    frf.complex = true;
    frf.precision = uff::Precision::Single;
    frf.functionType = 4;
    frf.abscissaAxis = {18, 0, 0, 0, "Frequency", "Hz"};
    uff::Function58 t = timeFunction("casing", exactValues(3));
    FileMaker files;
    const QString path = files.write("frf.uff", uff::dataset58(frf) + uff::dataset58(t));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(2));
    QCOMPARE(cat.channels[0].samples, std::int64_t(4));
    QVERIFY(std::any_of(cat.warnings.begin(), cat.warnings.end(), [](const std::string &w) {
        return w.find("complex single precision") != std::string::npos;
    }));
    compareAll(reader().read(path, std::vector<std::string>{"casing"}, {})[0].values, t.values,
               0.0);
    try {
        (void)reader().read(path, std::vector<std::string>{"FRF ring/casing"}, {});
        QFAIL("complex data accepted");
    } catch (const InputError &e) {
        requireError(e, path, {"dataset 1 (58)", "complex", "real functions"});
    }
}

void TestUff58Reader::fortranNumberForms()
{
    // Record 12 written by hand: Fortran's 3-digit exponent without the letter, D exponents,
    // touching fields, a leading '+', CRLF line ends.
    uff::Function58 f = timeFunction("forms", {});
    f.precision = uff::Precision::Single;
    f.declaredCount = 7;
    std::string text = uff::dataset58(f);
    const std::string end = "    -1\n";
    text.resize(text.size() - end.size()); // reopen record 12
    text += "  1.00000-100  2.50000D+01 -3.00000d-01\r\n"
            "  1.00000E+00-2.00000E+00+4.00000E+02\r\n"
            "  +7.5\r\n" +
            end;
    FileMaker files;
    const QString path = files.write("forms.uff", text);
    compareAll(reader().read(path, {}, {})[0].values, {1e-100, 25.0, -0.3, 1.0, -2.0, 400.0, 7.5},
               1e-15);
}

void TestUff58Reader::listingDoesNotParseData()
{
    uff::Function58 f = timeFunction("lazy", exactValues(4));
    std::string text = uff::dataset58(f);
    const std::size_t at = text.rfind("    -1");
    text.insert(at, "  garbage!\n");
    FileMaker files;
    const QString path = files.write("lazy.uff", text);
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(1));
    try {
        (void)reader().read(path, {}, {});
        QFAIL("garbage accepted");
    } catch (const InputError &e) {
        // Line 19: "-1", "58", 11 header lines, 1 data line (4 values) -> garbage on line 15.
        requireError(e, path, {"record 12", "expected a number", "'garbage!'"}, 15);
        QCOMPARE(e.location().column, std::int64_t(3));
    }
}

void TestUff58Reader::readsRequestedIdsInOrder()
{
    uff::Function58 a = timeFunction("a", exactValues(3));
    uff::Function58 b = timeFunction("b", denseValues(4));
    b.encoding = uff::Encoding::Binary;
    FileMaker files;
    const QString path = files.write("ab.uff", uff::dataset58(a) + uff::dataset58(b));
    const std::vector<std::string> ids{"b", "a"};
    const std::vector<ChannelData> d = reader().read(path, ids, {});
    QCOMPARE(QString::fromStdString(d[0].id), QStringLiteral("b"));
    compareAll(d[0].values, b.values, 0.0);
    compareAll(d[1].values, a.values, 0.0);
    try {
        (void)reader().read(path, std::vector<std::string>{"c"}, {});
        QFAIL("unknown id accepted");
    } catch (const InputError &e) {
        requireError(e, path, {"no channel 'c'", "'a', 'b'"});
    }
}

void TestUff58Reader::previewFirstLastMean()
{
    uff::Function58 a = timeFunction("ascii", exactValues(30));
    uff::Function58 b = timeFunction("bin", exactValues(30));
    b.encoding = uff::Encoding::Binary;
    b.byteOrder = uff::ByteOrder::Big;
    FileMaker files;
    const QString path = files.write("p.uff", uff::dataset58(a) + uff::dataset58(b));
    const ChannelCatalogue cat = reader().listChannels(path, {});
    double mean = 0.0;
    for (double v : a.values)
        mean += v / 30.0;
    const std::vector<ChannelPreview> whole = reader().preview(path, cat, {}, 3, 1 << 20);
    QCOMPARE(whole.size(), std::size_t(2));
    for (const ChannelPreview &p : whole) {
        compareAll(p.first, {a.values[0], a.values[1], a.values[2]}, 0.0);
        TORSION_COMPARE_NEAR(*p.last, a.values.back(), 0.0, 0.0);
        TORSION_COMPARE_NEAR(*p.mean, mean, 1e-15, 1e-12);
    }
    // Too large to read whole: first values; the binary channel still gives its last value.
    const std::vector<ChannelPreview> part = reader().preview(path, cat, {}, 3, 16);
    compareAll(part[0].first, {a.values[0], a.values[1], a.values[2]}, 0.0);
    QVERIFY(!part[0].mean && !part[0].last);
    compareAll(part[1].first, {a.values[0], a.values[1], a.values[2]}, 0.0);
    QVERIFY(!part[1].mean);
    TORSION_COMPARE_NEAR(*part[1].last, a.values.back(), 0.0, 0.0);
}

void TestUff58Reader::fixedColumnsAndLatin1Labels()
{
    // Record 6 with an entity name holding a blank (read by its columns), records 8-11 written
    // without column alignment (read by blanks), a Latin-1 degree sign in the units label.
    uff::Function58 f = timeFunction("NONE", exactValues(3));
    f.responseEntity = "RING 2";
    f.responseNode = 7;
    f.responseDirection = 4;
    f.ordinateAxis = {8, 0, 0, 0, "Angle", "\xB0"};
    std::string text = uff::dataset58(f);
    const std::string r9 = uff::axisRecord(f.ordinateAxis);
    text.replace(text.find(r9), r9.size(), "8 0 0 0 Angle \xB0");
    const std::string r8 = uff::axisRecord(f.abscissaAxis);
    text.replace(text.find(r8), r8.size(), "17 0 0 0 Time ms");
    FileMaker files;
    const QString path = files.write("cols.uff", text);
    const ChannelCatalogue cat = reader().listChannels(path, {});
    QCOMPARE(QString::fromStdString(cat.channels[0].name), QStringLiteral("RING 2 7 +RX"));
    QCOMPARE(QString::fromStdString(cat.channels[0].unit), QString::fromUtf8("\u00B0"));
    QVERIFY(cat.channels[0].guess == QuantityGuess::AngularDisplacement);
    TORSION_COMPARE_NEAR(*cat.channels[0].dt_s, 1e-6, 0.0, 1e-12); // 1e-3 ms
}

void TestUff58Reader::mutatedFilesAreReadOrRefused()
{
    // Random byte flips, insertions, deletions and truncations of valid files of every kind:
    // each is read (sizes as listed, finite values) or refused with InputError, nothing else.
    std::vector<std::string> seeds;
    for (int k = 0; k < 6; ++k) {
        uff::Function58 f = timeFunction("casing", denseValues(9));
        f.encoding = k % 2 ? uff::Encoding::Binary : uff::Encoding::Ascii;
        f.precision = k % 3 ? uff::Precision::Double : uff::Precision::Single;
        f.byteOrder = k >= 3 ? uff::ByteOrder::Big : uff::ByteOrder::Little;
        f.even = k != 2 && k != 5;
        if (!f.even)
            f.abscissa = unevenAbscissa(9);
        seeds.push_back(uff::dataset151("m", "d", "p") + uff::dataset58(f) +
                        uff::dataset58(timeFunction("ring", exactValues(4))));
    }
    static const std::string_view tokens[] = {"    -1\n", "\n",  "\r\n", " ",    "-",    "E",
                                              "D",        "58b", "9",    "NONE", "\xb0", "1e400"};
    std::mt19937_64 rng(58);
    FileMaker files;
    int accepted = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string text = seeds[static_cast<std::size_t>(i) % seeds.size()];
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t at = rng() % text.size();
            switch (rng() % 4) {
            case 0:
                text[at] = static_cast<char>(rng() & 0xFF);
                break;
            case 1:
                text.insert(at, tokens[rng() % std::size(tokens)]);
                break;
            case 2:
                text.erase(at, 1 + rng() % 8);
                break;
            default:
                text.resize(at);
                break;
            }
        }
        const QString path = files.write(QStringLiteral("m%1.uff").arg(i % 8), text);
        try {
            const ChannelCatalogue cat = reader().listChannels(path, {});
            for (const SourceChannel &c : cat.channels) {
                std::vector<ChannelData> d;
                try {
                    d = reader().read(path, std::vector<std::string>{c.id}, {});
                } catch (const InputError &) {
                    continue;
                }
                QCOMPARE(d.size(), std::size_t(1));
                QCOMPARE(std::int64_t(d[0].values.size()), c.samples);
                for (double v : d[0].values)
                    QVERIFY(std::isfinite(v));
                for (double x : d[0].abscissa_s)
                    QVERIFY(std::isfinite(x));
                ++accepted;
            }
        } catch (const InputError &e) {
            QVERIFY2(QString(e.what()).contains(path), e.what());
        }
    }
    QVERIFY(accepted > 100); // the mutations leave many files readable: the test has teeth
}

void TestUff58Reader::sniff_data()
{
    QTest::addColumn<QByteArray>("head");
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<int>("minimum");
    QTest::addColumn<int>("maximum");
    const std::string ascii = uff::dataset58(timeFunction("x", exactValues(3)));
    uff::Function58 b = timeFunction("x", exactValues(3));
    b.encoding = uff::Encoding::Binary;
    QTest::newRow("ascii 58") << QByteArray::fromStdString(ascii) << "a.dat" << 90 << 95;
    QTest::newRow("58b") << QByteArray::fromStdString(uff::dataset58(b)) << "a" << 90 << 95;
    QTest::newRow("151 first") << QByteArray::fromStdString(uff::dataset151("m", "d", "p") + ascii)
                               << "x.bin" << 90 << 95;
    QTest::newRow("other dataset") << QByteArray("    -1\n  2411\n") << "x" << 50 << 89;
    QTest::newRow("extension only") << QByteArray("time,angle\n0,1\n") << "run.UNV" << 10 << 40;
    QTest::newRow("csv") << QByteArray("time,angle\n0,1\n") << "run.csv" << 0 << 0;
    QTest::newRow("empty") << QByteArray() << "x" << 0 << 0;
}

void TestUff58Reader::sniff()
{
    QFETCH(QByteArray, head);
    QFETCH(QString, fileName);
    QFETCH(int, minimum);
    QFETCH(int, maximum);
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte *>(head.constData()),
                                           static_cast<std::size_t>(head.size()));
    const int score = reader().sniff(bytes, fileName.toStdString());
    QVERIFY2(score >= minimum && score <= maximum, qPrintable(QString::number(score)));
}

void TestUff58Reader::malformed_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QStringList>("fragments");
    QTest::addColumn<int>("line");
    const auto row = [](const char *name, const std::string &text, QStringList fragments,
                        int line) {
        QTest::newRow(name) << QByteArray::fromStdString(text) << fragments << line;
    };
    uff::Function58 f = timeFunction("x", exactValues(10)); // 10 values: 2 lines of data
    f.precision = uff::Precision::Single;

    uff::Function58 m = f;
    m.declaredCount = 11;
    row("ascii count too high", uff::dataset58(m),
        {"dataset 1 (58) record 12", "declares 11 values", "found 10 numbers"}, 16);
    m.declaredCount = 9;
    row("ascii count too low", uff::dataset58(m),
        {"dataset 1 (58) record 12", "declares 9 values", "found 10 numbers"}, 15);
    uff::Function58 u = f;
    u.even = false;
    u.abscissa = unevenAbscissa(10);
    u.declaredCount = 11;
    row("uneven pairs short", uff::dataset58(u),
        {"declares 11 values", "pairs: 22 numbers", "found 20"}, 18);
    uff::Function58 b = f;
    b.encoding = uff::Encoding::Binary;
    b.truncateDataTo = 17;
    b.terminator = false;
    row("truncated binary", uff::dataset58(b),
        {"dataset 1 (58b) record 12", "truncated binary data", "declares 40 bytes", "holds 17"},
        14);
    b = f;
    b.encoding = uff::Encoding::Binary;
    b.declaredBytes = 44;
    row("byte count against record 7", uff::dataset58(b),
        {"record 7 declares 10 real single precision values", "4 bytes each", "declares 44 bytes"},
        14);
    b.declaredBytes = std::nullopt;
    b.declaredCount = 999999999; // the widest I10 field
    row("huge declared count", uff::dataset58(b), {"declares 999999999", "declares 40 bytes"}, 14);
    b = f;
    b.encoding = uff::Encoding::Binary;
    b.byteOrderCode = 3;
    row("bad byte order", uff::dataset58(b), {"bad byte-order code 3", "1 = little endian"}, 2);
    b.byteOrderCode = std::nullopt;
    b.floatFormatCode = 1;
    row("VAX floats", uff::dataset58(b), {"floating-point format 1", "IEEE 754"}, 2);
    b = f;
    b.encoding = uff::Encoding::Binary;
    b.terminator = false;
    row("binary without terminator", uff::dataset58(b) + "garbage\n",
        {"expected the end-of-dataset line", "40 bytes", "'garbage'"}, 14);
    uff::Function58 t = f;
    t.terminator = false;
    row("missing terminator at end", uff::dataset58(t),
        {"dataset 1 (58)", "missing end-of-dataset line"}, 15);
    row("missing terminator before next dataset", uff::dataset58(t) + uff::dataset58(f),
        {"expected '    -1' starting dataset 2", "end-of-dataset line of dataset 1 missing"}, 17);
    std::string r7 = uff::dataset58(f);
    r7.replace(r7.find("         2        10         1"), 30, "         2       ten         1");
    row("non-numeric record 7", r7, {"dataset 1 (58) record 7", "expected", "found 'ten'"}, 9);
    std::string r7type = uff::dataset58(f);
    r7type.replace(r7type.find("         2        10"), 20, "         3        10");
    row("unknown ordinate type", r7type, {"ordinate data type 3"}, 9);
    std::string r8 = uff::dataset58(f);
    r8.replace(r8.find("        17    0"), 15, "        1x    0");
    row("non-numeric record 8", r8, {"dataset 1 (58) record 8", "specific data type"}, 10);
    std::string shortHeader = "    -1\n    58\nid1\nid2\n    -1\n";
    row("dataset ends in the header", shortHeader,
        {"dataset 1 (58) record 3", "where record 3 (ID line 3) was expected"}, 5);
    row("no delimiter", "hello\n", {"expected '    -1' starting dataset 1"}, 1);
    row("empty", "", {"empty file"}, 0);
    std::string nan = uff::dataset58(f);
    nan.replace(nan.find("-6.25000E-01"), 12, "         NaN");
    row("NaN value", nan, {"expected a number", "found 'NaN'"}, 14);
    std::string big = uff::dataset58(f);
    big.replace(big.find("-6.25000E-01"), 12, "   1.0E+400 ");
    row("out of range", big, {"out of the double range"}, 14);
    uff::Function58 inf = f;
    inf.encoding = uff::Encoding::Binary;
    inf.values[3] = HUGE_VAL;
    row("binary infinity", uff::dataset58(inf), {"value 4 of 10 is not a finite number"}, 14);
}

void TestUff58Reader::malformed()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QStringList, fragments);
    QFETCH(int, line);
    FileMaker files;
    const QString path = files.write("bad.uff", bytes.toStdString());
    requireError(readError(path), path, fragments, line);
}

QTEST_GUILESS_MAIN(TestUff58Reader)
#include "tst_uff58reader.moc"
