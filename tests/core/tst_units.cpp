// The unit table: spellings exports write, conversions against the definitions of the units,
// refusal of unknown units and of units of the wrong dimension.

#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <QTest>

#include <numbers>

using namespace torsion::core;

class TestUnits : public QObject
{
    Q_OBJECT

private slots:
    void spellings_data();
    void spellings();
    void expectedDimension();
    void unknownAndWrongDimension();
    void labels_data();
    void labels();
};

void TestUnits::spellings_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("dimension");
    QTest::addColumn<double>("valueOfOne"); // SI value of 1 <unit>
    QTest::addColumn<double>("valueOfZero");
    constexpr double pi = std::numbers::pi;
    const auto angle = int(Dimension::Angle), speed = int(Dimension::AngularSpeed),
               time = int(Dimension::Time), temp = int(Dimension::Temperature),
               visc = int(Dimension::KinematicViscosity);
    QTest::newRow("deg") << "deg" << angle << pi / 180 << 0.0;
    QTest::newRow("[deg]") << "[deg]" << angle << pi / 180 << 0.0;
    QTest::newRow("degree sign") << QString::fromUtf8("\xC2\xB0") << angle << pi / 180 << 0.0;
    QTest::newRow("Deg") << "Deg" << angle << pi / 180 << 0.0;
    QTest::newRow("mrad") << "mrad" << angle << 1e-3 << 0.0;
    QTest::newRow("rev") << "(rev)" << angle << 2 * pi << 0.0;
    QTest::newRow("rpm") << "rpm" << speed << 2 * pi / 60 << 0.0;
    QTest::newRow("RPM") << "RPM" << speed << 2 * pi / 60 << 0.0;
    QTest::newRow("U/min") << "U/min" << speed << 2 * pi / 60 << 0.0;
    QTest::newRow("1/min") << "1/min" << speed << 2 * pi / 60 << 0.0;
    QTest::newRow("r/min") << "r/min" << speed << 2 * pi / 60 << 0.0;
    QTest::newRow("rad/s") << "rad/s" << speed << 1.0 << 0.0;
    QTest::newRow("s") << "s" << time << 1.0 << 0.0;
    QTest::newRow("ms") << "ms" << time << 1e-3 << 0.0;
    QTest::newRow("us") << "us" << time << 1e-6 << 0.0;
    QTest::newRow("micro sign") << QString::fromUtf8("\xC2\xB5s") << time << 1e-6 << 0.0;
    QTest::newRow("greek mu") << QString::fromUtf8("\xCE\xBCs") << time << 1e-6 << 0.0;
    QTest::newRow("degC") << "degC" << temp << 274.15 << 273.15;
    QTest::newRow("°C") << QString::fromUtf8("\xC2\xB0"
                                             "C")
                        << temp << 274.15 << 273.15;
    QTest::newRow("cSt") << "cSt" << visc << 1e-6 << 0.0;
    QTest::newRow("mm2/s") << "mm2/s" << visc << 1e-6 << 0.0;
}

void TestUnits::spellings()
{
    QFETCH(QString, text);
    QFETCH(int, dimension);
    QFETCH(double, valueOfOne);
    QFETCH(double, valueOfZero);
    const auto u = findUnit(text.toStdString());
    QVERIFY2(u, qPrintable("not found: " + text));
    QCOMPARE(int(u->dimension), dimension);
    TORSION_COMPARE_NEAR(1.0 * u->factor + u->offset, valueOfOne, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(0.0 * u->factor + u->offset, valueOfZero, 1e-300, 1e-15);
}

void TestUnits::expectedDimension()
{
    // "Hz" is a frequency, but where a speed is expected it is revolutions per second.
    QCOMPARE(int(findUnit("Hz")->dimension), int(Dimension::Frequency));
    const auto hz = findUnit("Hz", Dimension::AngularSpeed);
    QVERIFY(hz);
    TORSION_COMPARE_NEAR(hz->factor, 2.0 * std::numbers::pi, 0.0, 1e-15);
    // "ms" (milliseconds) is not "Ms"; case is kept where it decides.
    QVERIFY(!findUnit("Ms", Dimension::Time));
    QVERIFY(!findUnit("deg", Dimension::Time));
}

void TestUnits::unknownAndWrongDimension()
{
    try {
        (void)requireUnit("fathoms", Dimension::Angle, "p.json", "/channels/ring/unit");
        QFAIL("accepted an unknown unit");
    } catch (const InputError &e) {
        const QString m = QString::fromStdString(e.what());
        QVERIFY2(m.contains("unknown unit 'fathoms'") && m.contains("deg"), qPrintable(m));
        QCOMPARE(QString::fromStdString(e.location().field), QString("/channels/ring/unit"));
    }
    try {
        (void)requireUnit("rpm", Dimension::Angle, "p.json", "/channels/ring/unit");
        QFAIL("accepted a speed unit for an angle");
    } catch (const InputError &e) {
        QVERIFY(QString::fromStdString(e.what()).contains("unit of angular_speed"));
    }
    try {
        (void)requireUnit("", Dimension::Time, "p.json", "/time_base/unit");
        QFAIL("accepted an empty unit");
    } catch (const InputError &e) {
        QVERIFY(QString::fromStdString(e.what()).contains("no unit given"));
    }
}

void TestUnits::labels_data()
{
    QTest::addColumn<QString>("label");
    QTest::addColumn<QString>("unit");
    QTest::addColumn<QString>("name");
    QTest::newRow("brackets") << "TV casing [deg]"
                              << "deg"
                              << "TV casing";
    QTest::newRow("parentheses") << "Engine speed (rpm)"
                                 << "rpm"
                                 << "Engine speed";
    QTest::newRow("none") << "casing_rad"
                          << ""
                          << "casing_rad";
    QTest::newRow("blanks") << "  Time  [ s ] "
                            << "s"
                            << "Time";
}

void TestUnits::labels()
{
    QFETCH(QString, label);
    QFETCH(QString, unit);
    QFETCH(QString, name);
    QCOMPARE(QString::fromStdString(unitFromLabel(label.toStdString())), unit);
    QCOMPARE(QString::fromStdString(labelWithoutUnit(label.toStdString())), name);
}

QTEST_GUILESS_MAIN(TestUnits)
#include "tst_units.moc"
