#include <torsion/core/BuildInfo.h>

#include <QRegularExpression>
#include <QTest>

#include <fftw3.h>

class TestBuildInfo : public QObject
{
    Q_OBJECT

private slots:
    void versionsAreRuntimeValues()
    {
        const auto info = torsion::core::buildInfo();
        QCOMPARE(QString::fromStdString(info.qt), QString::fromLatin1(qVersion()));
        QVERIFY(QString::fromStdString(info.qt).startsWith(QLatin1String("6.")));
        QVERIFY(QString::fromLatin1(fftw_version).contains(QString::fromStdString(info.fftw)));
        const QRegularExpression semver(QStringLiteral("^\\d+\\.\\d+\\.\\d+$"));
        QVERIFY(semver.match(QString::fromStdString(info.eigen)).hasMatch());
        QVERIFY(semver.match(QString::fromStdString(info.matio)).hasMatch());
        QVERIFY2(QString::fromStdString(info.qwtBuild).startsWith(QLatin1String("6.")),
                 info.qwtBuild.c_str());
    }

    void reportNamesEveryLibrary()
    {
        const QString report =
            QString::fromStdString(torsion::core::versionReport("prog", "6.3.0"));
        for (const char *name : {"prog", "Qt", "Qwt    6.3.0", "Eigen", "FFTW", "matio"})
            QVERIFY2(report.contains(QLatin1String(name)), name);
        QVERIFY(!report.contains(QLatin1String("(build)")));
    }
};

QTEST_GUILESS_MAIN(TestBuildInfo)
#include "tst_buildinfo.moc"
