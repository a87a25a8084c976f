#pragma once

#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/FigureExporter.h>

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

namespace torsion::app {

/// The one owner of every persistent setting: each key and its default is here, nowhere else.
/// Backed by QSettings (organisation/application name set in main); tests point it at a
/// temporary INI file through the `fileName` constructor. GUI thread only.
class Settings
{
public:
    /// Native settings of the application.
    Settings();
    /// Settings in an INI file (tests, portable installs).
    explicit Settings(const QString &fileName);

    static constexpr int maxRecentFiles = 8;

    [[nodiscard]] QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray &geometry);
    [[nodiscard]] QByteArray windowState() const;
    void setWindowState(const QByteArray &state);

    /// Most recent first, without duplicates, at most maxRecentFiles.
    [[nodiscard]] QStringList recentFiles() const;
    void addRecentFile(const QString &path);
    void setRecentFiles(const QStringList &files);

    /// The options the last export used (format, size preset, DPI); default single column PNG
    /// at 300 dpi.
    [[nodiscard]] widgets::ExportOptions lastExportOptions() const;
    void setLastExportOptions(const widgets::ExportOptions &options);
    [[nodiscard]] QString lastExportDirectory() const;
    void setLastExportDirectory(const QString &dir);

    /// UI language override: "" follows the system locale, else "en" or "ja".
    [[nodiscard]] QString language() const;
    void setLanguage(const QString &language);

    /// Campaign opened last (reopened on start); empty = open the demo.
    [[nodiscard]] QString lastCampaign() const;
    void setLastCampaign(const QString &path);

    /// Index of the plot tab shown last.
    [[nodiscard]] int plotTab() const;
    void setPlotTab(int index);

    /// Log colour scale of order maps and Campbell diagrams.
    [[nodiscard]] bool logColourScale() const;
    void setLogColourScale(bool log);

    /// The units the views show angles, speeds and frequencies in (default SI: rad, r/min,
    /// Hz); stored as the unit labels, an unknown stored label reads as the default.
    [[nodiscard]] widgets::DisplayUnits displayUnits() const;
    void setDisplayUnits(const widgets::DisplayUnits &units);

    /// Seconds between autosaves of an edited campaign (default 60; 0 = no periodic autosave).
    /// Negative stored values read as the default.
    [[nodiscard]] int autosaveInterval_s() const;
    void setAutosaveInterval_s(int seconds);

    /// The window asks before loading a run, campaign or model file larger than this (default
    /// 512 MiB; 0 = never ask). Negative stored values read as the default.
    [[nodiscard]] qint64 largeFileThreshold_MiB() const;
    void setLargeFileThreshold_MiB(qint64 mebibytes);

    /// The import profile last used with reader `reader` (registry name, e.g. "delimited"), as
    /// the JSON text of core::formatImportProfile; empty when none. The import dialog pre-fills
    /// it when its channels exist in the new file.
    [[nodiscard]] QByteArray lastImportProfile(const QString &reader) const;
    void setLastImportProfile(const QString &reader, const QByteArray &json);
    /// Folder of the last import (file and profile dialogs start there); empty = none yet.
    [[nodiscard]] QString lastImportDirectory() const;
    void setLastImportDirectory(const QString &dir);

private:
    mutable QSettings m_settings;
};

} // namespace torsion::app
