#include <torsion/core/Error.h>

#include <QTest>

using torsion::core::InputError;
using torsion::core::InputLocation;

class TestError : public QObject
{
    Q_OBJECT

private slots:
    void messageNamesWhatIsKnown_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<qint64>("line");
        QTest::addColumn<qint64>("column");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("expected");
        QTest::newRow("all") << "run.csv" << qint64(12) << qint64(3) << "ring_rad"
                             << "run.csv:12:3 (ring_rad): bad";
        QTest::newRow("no column") << "run.csv" << qint64(4) << qint64(0) << ""
                                   << "run.csv:4: bad";
        QTest::newRow("json pointer") << "m.json" << qint64(0) << qint64(0) << "/stations/2/name"
                                      << "m.json (/stations/2/name): bad";
        QTest::newRow("nothing") << "" << qint64(0) << qint64(0) << ""
                                 << "bad";
    }

    void messageNamesWhatIsKnown()
    {
        QFETCH(QString, file);
        QFETCH(qint64, line);
        QFETCH(qint64, column);
        QFETCH(QString, field);
        QFETCH(QString, expected);
        const InputError e(InputLocation{file.toStdString(), line, column, field.toStdString()},
                           "bad");
        QCOMPARE(QString::fromStdString(e.what()), expected);
        QCOMPARE(QString::fromStdString(e.message()), QStringLiteral("bad"));
        QCOMPARE(e.location().line, line);
    }
};

QTEST_GUILESS_MAIN(TestError)
#include "tst_error.moc"
