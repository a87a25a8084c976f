#include "Settings.h"

#include <algorithm>

namespace torsion::app {

namespace {

// Every key of the application, in one place.
const QString keyGeometry = QStringLiteral("window/geometry");
const QString keyState = QStringLiteral("window/state");
const QString keyRecent = QStringLiteral("files/recent");
const QString keyLastCampaign = QStringLiteral("files/lastCampaign");
const QString keyExportFormat = QStringLiteral("export/format");
const QString keyExportWidth = QStringLiteral("export/width_mm");
const QString keyExportHeight = QStringLiteral("export/height_mm");
const QString keyExportDpi = QStringLiteral("export/dpi");
const QString keyExportFont = QStringLiteral("export/font_pt");
const QString keyExportDir = QStringLiteral("export/directory");
const QString keyLanguage = QStringLiteral("ui/language");
const QString keyPlotTab = QStringLiteral("ui/plotTab");
const QString keyLogColour = QStringLiteral("plots/logColourScale");
const QString keyAngleUnit = QStringLiteral("plots/angleUnit");
const QString keySpeedUnit = QStringLiteral("plots/speedUnit");
const QString keyFrequencyUnit = QStringLiteral("plots/frequencyUnit");
const QString keyAutosaveInterval = QStringLiteral("files/autosaveInterval_s");
const QString keyLargeFile = QStringLiteral("files/largeFileThreshold_MiB");
const QString keyImportDir = QStringLiteral("import/directory");
/// One key per reader below this group: "import/profile/<reader name>".
const QString keyImportProfileGroup = QStringLiteral("import/profile/");
constexpr int defaultAutosaveInterval_s = 60;
constexpr qint64 defaultLargeFileThreshold_MiB = 512;

} // namespace

Settings::Settings() = default;

Settings::Settings(const QString &fileName) : m_settings(fileName, QSettings::IniFormat) {}

QByteArray Settings::windowGeometry() const
{
    return m_settings.value(keyGeometry).toByteArray();
}

void Settings::setWindowGeometry(const QByteArray &geometry)
{
    m_settings.setValue(keyGeometry, geometry);
}

QByteArray Settings::windowState() const
{
    return m_settings.value(keyState).toByteArray();
}

void Settings::setWindowState(const QByteArray &state)
{
    m_settings.setValue(keyState, state);
}

QStringList Settings::recentFiles() const
{
    return m_settings.value(keyRecent).toStringList();
}

void Settings::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    setRecentFiles(files);
}

void Settings::setRecentFiles(const QStringList &files)
{
    m_settings.setValue(keyRecent, files.mid(0, maxRecentFiles));
}

widgets::ExportOptions Settings::lastExportOptions() const
{
    const widgets::ExportOptions defaults = widgets::ExportOptions::preset(
        widgets::ExportOptions::SizePreset::SingleColumn, QStringLiteral("png"), 300);
    widgets::ExportOptions o = defaults;
    o.format = m_settings.value(keyExportFormat, defaults.format).toString();
    o.size_mm = {m_settings.value(keyExportWidth, defaults.size_mm.width()).toDouble(),
                 m_settings.value(keyExportHeight, defaults.size_mm.height()).toDouble()};
    o.dpi = m_settings.value(keyExportDpi, defaults.dpi).toInt();
    o.fontSize_pt = m_settings.value(keyExportFont, defaults.fontSize_pt).toDouble();
    if (!widgets::ExportOptions::supportedFormats().contains(o.format) || o.dpi < 30 ||
        o.dpi > 2400 || !(o.size_mm.width() > 10.0) || !(o.size_mm.height() > 10.0))
        return defaults; // a hand-edited or corrupt file must not break exporting
    return o;
}

void Settings::setLastExportOptions(const widgets::ExportOptions &options)
{
    m_settings.setValue(keyExportFormat, options.format);
    m_settings.setValue(keyExportWidth, options.size_mm.width());
    m_settings.setValue(keyExportHeight, options.size_mm.height());
    m_settings.setValue(keyExportDpi, options.dpi);
    m_settings.setValue(keyExportFont, options.fontSize_pt);
}

QString Settings::lastExportDirectory() const
{
    return m_settings.value(keyExportDir).toString();
}

void Settings::setLastExportDirectory(const QString &dir)
{
    m_settings.setValue(keyExportDir, dir);
}

QString Settings::language() const
{
    return m_settings.value(keyLanguage).toString();
}

void Settings::setLanguage(const QString &language)
{
    m_settings.setValue(keyLanguage, language);
}

QString Settings::lastCampaign() const
{
    return m_settings.value(keyLastCampaign).toString();
}

void Settings::setLastCampaign(const QString &path)
{
    m_settings.setValue(keyLastCampaign, path);
}

int Settings::plotTab() const
{
    return m_settings.value(keyPlotTab, 0).toInt();
}

void Settings::setPlotTab(int index)
{
    m_settings.setValue(keyPlotTab, index);
}

bool Settings::logColourScale() const
{
    return m_settings.value(keyLogColour, true).toBool();
}

void Settings::setLogColourScale(bool log)
{
    m_settings.setValue(keyLogColour, log);
}

widgets::DisplayUnits Settings::displayUnits() const
{
    const auto text = [this](const QString &key) { return m_settings.value(key).toString(); };
    return widgets::DisplayUnits::fromUnits(text(keyAngleUnit), text(keySpeedUnit),
                                            text(keyFrequencyUnit));
}

void Settings::setDisplayUnits(const widgets::DisplayUnits &units)
{
    m_settings.setValue(keyAngleUnit, units.angleUnit());
    m_settings.setValue(keySpeedUnit, units.speedUnit());
    m_settings.setValue(keyFrequencyUnit, units.frequencyUnit());
}

int Settings::autosaveInterval_s() const
{
    bool ok = false;
    const int s = m_settings.value(keyAutosaveInterval, defaultAutosaveInterval_s).toInt(&ok);
    return ok && s >= 0 ? s : defaultAutosaveInterval_s;
}

void Settings::setAutosaveInterval_s(int seconds)
{
    m_settings.setValue(keyAutosaveInterval, std::max(0, seconds));
}

qint64 Settings::largeFileThreshold_MiB() const
{
    bool ok = false;
    const qint64 m = m_settings.value(keyLargeFile, defaultLargeFileThreshold_MiB).toLongLong(&ok);
    return ok && m >= 0 ? m : defaultLargeFileThreshold_MiB;
}

void Settings::setLargeFileThreshold_MiB(qint64 mebibytes)
{
    m_settings.setValue(keyLargeFile, std::max<qint64>(0, mebibytes));
}

QByteArray Settings::lastImportProfile(const QString &reader) const
{
    if (reader.isEmpty())
        return {};
    return m_settings.value(keyImportProfileGroup + reader).toString().toUtf8();
}

void Settings::setLastImportProfile(const QString &reader, const QByteArray &json)
{
    if (reader.isEmpty())
        return;
    // Stored as text so that the INI file stays readable and editable.
    m_settings.setValue(keyImportProfileGroup + reader, QString::fromUtf8(json));
}

QString Settings::lastImportDirectory() const
{
    return m_settings.value(keyImportDir).toString();
}

void Settings::setLastImportDirectory(const QString &dir)
{
    m_settings.setValue(keyImportDir, dir);
}

} // namespace torsion::app
