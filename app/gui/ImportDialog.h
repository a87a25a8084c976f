#pragma once

#include "UserPrompt.h"

#include <torsion/core/io/ImportProfile.h>

#include <QDialog>
#include <QString>
#include <QStringList>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLayout;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;
class QTableView;
class QTableWidget;
class QwtPlot;
class QwtPlotCurve;

namespace torsion::app {

class BackgroundTask;
class Settings;
class SourceChannelModel;

/// Imports a foreign measurement file (any registered reader) as a run: shows the detected
/// reader, the file's metadata and channel list, a decimated preview of the selected channels
/// (read off the GUI thread), and a form for the import profile (core::ImportProfile): per role
/// (casing, ring, speed, tacho) the source channel, quantity, unit, scale, offset, pulses per
/// revolution, counter clock and threshold; the time base; the run metadata as literals or file
/// fields. The form starts from core::suggestProfile() (its notes are shown), or from the
/// profile last used with the same reader (Settings::lastImportProfile) when all its channels
/// exist in the file. Profiles can be saved and loaded as JSON. OK imports in the background
/// with core::importRun(), shows the warnings and closes; an error keeps the dialog open.
/// GUI thread only.
class ImportDialog final : public QDialog
{
    Q_OBJECT

public:
    /// The widgets of one role's column of the mapping form.
    struct RoleWidgets
    {
        QComboBox *source = nullptr;   ///< "(not mapped)" first; item data = channel id
        QComboBox *quantity = nullptr; ///< item data = core::sourceQuantityName
        QComboBox *unit = nullptr;     ///< core::knownUnits of the quantity's dimension
        QLineEdit *scale = nullptr;
        QLineEdit *offset = nullptr;
        QSpinBox *pulsesPerRev = nullptr;
        QLineEdit *counterClock_Hz = nullptr;
        QComboBox *counterMode = nullptr; ///< item data 0 = time stamps, 1 = periods
        QLineEdit *threshold = nullptr;   ///< empty = automatic (5th/95th percentile midpoint)
    };
    /// The widgets of the time base.
    struct TimeBaseWidgets
    {
        QComboBox *kind = nullptr; ///< item data = int(core::TimeBase::Kind)
        QComboBox *channel = nullptr;
        QComboBox *unit = nullptr;
        QLineEdit *start_s = nullptr;
        QLineEdit *dt_s = nullptr;
    };
    /// The widgets of one run-metadata key.
    struct MetadataWidgets
    {
        QComboBox *mode = nullptr;  ///< item data: 0 not set, 1 value, 2 file field
        QLineEdit *value = nullptr; ///< the literal
        QComboBox *field = nullptr; ///< item data = QStringList{channel id or "", key}
        QComboBox *unit = nullptr;  ///< null for text keys and speed_rpm
    };

    /// Lists the channels of `path` with `reader` (null = the one ReaderRegistry detects) and
    /// pre-fills the form. Throws core::InputError when the file cannot be detected or listed
    /// (nothing is shown then).
    ImportDialog(const QString &path, Settings &settings, QWidget *parent = nullptr,
                 const core::RunReader *reader = nullptr);
    ~ImportDialog() override;

    /// Replaces the function that shows errors and the import warnings (default: message
    /// boxes); tests answer headless.
    void setAskUser(AskUser ask) { m_ask = std::move(ask); }
    /// Offers "Add to campaign <name>" (checked) instead of opening the run alone.
    void offerAddToCampaign(const QString &campaignName);
    [[nodiscard]] bool addToCampaign() const;

    [[nodiscard]] const QString &path() const { return m_path; }
    [[nodiscard]] const core::RunReader &reader() const { return *m_reader; }
    [[nodiscard]] const core::ChannelCatalogue &catalogue() const;
    /// The suggestion's notes, the catalogue's warnings and where the form's values came from.
    [[nodiscard]] QStringList notes() const { return m_notes; }
    /// True when the form was pre-filled from Settings::lastImportProfile.
    [[nodiscard]] bool usesRememberedProfile() const { return m_usesRemembered; }

    /// The profile the form describes. Throws std::invalid_argument (translated text naming
    /// the field) when a number field holds no number.
    [[nodiscard]] core::ImportProfile profile() const;
    /// Fills the form from `profile`; a source channel missing from the file stays selected,
    /// marked as missing. Re-lists the file when the profile's reader options differ.
    void setProfile(const core::ImportProfile &profile);
    /// Writes profile() to `path` (core::saveImportProfile); false after showing the error.
    bool saveProfile(const QString &path);
    /// Reads a profile file into the form (core::loadImportProfile); false after showing the
    /// error.
    bool loadProfile(const QString &path);

    /// Shows these channels in the preview (reading those not read yet in the background;
    /// previewReady() follows). Selecting rows in the channel table does the same.
    void setPreviewChannels(const std::vector<std::string> &ids);
    [[nodiscard]] std::vector<std::string> previewChannels() const { return m_previewIds; }
    /// The preview curve of channel `id` (a widgets::LevelOfDetailCurve over a
    /// widgets::LevelOfDetailSeries of the channel's samples in file units against time [s]),
    /// null when it is not shown.
    [[nodiscard]] const QwtPlotCurve *previewCurve(const std::string &id) const;
    [[nodiscard]] QwtPlot *previewPlot() const { return m_plot; }
    [[nodiscard]] BackgroundTask *previewTask() const { return m_previewTask; }
    [[nodiscard]] BackgroundTask *importTask() const { return m_importTask; }

    [[nodiscard]] QTableView *channelView() const { return m_channelView; }
    [[nodiscard]] const RoleWidgets &roleWidgets(core::ChannelRole role) const;
    [[nodiscard]] const TimeBaseWidgets &timeBaseWidgets() const { return m_timeBase; }
    /// Widgets of a key of metadataKeys(); throws std::out_of_range for other keys.
    [[nodiscard]] const MetadataWidgets &metadataWidgets(const std::string &key) const;
    /// The run metadata keys the form offers, in form order.
    [[nodiscard]] static const std::vector<std::string> &metadataKeys();

    /// After the dialog was accepted: the imported run, and the profile it was imported with.
    [[nodiscard]] const std::optional<core::ImportedRun> &imported() const { return m_imported; }
    [[nodiscard]] const core::ImportProfile &importedProfile() const { return m_importedProfile; }

public slots:
    /// Starts the import in the background (OK button); the dialog closes as accepted once the
    /// run is imported and its warnings were shown. An error is shown and the dialog stays.
    void accept() override;

signals:
    /// The preview shows previewChannels() (after a read, or at once when all were read).
    void previewReady();
    /// The import failed with `message` (shown); the dialog stays open.
    void importFailed(const QString &message);

private:
    struct PreviewSeries
    {
        std::shared_ptr<const std::vector<double>> x; ///< time [s], or the sample index
        std::shared_ptr<const std::vector<double>> y; ///< file units
        bool timeAxis = true;
    };

    void buildUi();
    QWidget *buildChannelsPanel();
    QLayout *buildButtonRow();
    QWidget *buildMappingPage();
    QWidget *buildMetadataPage();
    void relist(const core::ReaderOptions &options);
    void fillChannelLists();
    void fillFieldLists();
    void fillFromSuggestion();
    [[nodiscard]] bool fits(const core::ImportProfile &profile) const;
    void onQuantityChanged(core::ChannelRole role);
    void onSourceChanged(core::ChannelRole role);
    void updateEnabled();
    void showNotes();
    void rebuildCurves();
    void selectPreviewRows();
    void setImporting(bool importing);
    void showError(const QString &title, const QString &text);

    QString m_path;
    Settings &m_settings;
    const core::RunReader *m_reader = nullptr;
    core::ReaderOptions m_options; ///< the options the catalogue was listed with
    SourceChannelModel *m_channels = nullptr;
    QStringList m_notes;
    bool m_usesRemembered = false;
    bool m_filling = false; ///< the form is being filled: no automatic adjustments
    AskUser m_ask;

    QLabel *m_fileInfo = nullptr;
    QTableView *m_channelView = nullptr;
    QTableWidget *m_fileMetadata = nullptr;
    QwtPlot *m_plot = nullptr;
    QLabel *m_previewStatus = nullptr;
    QPlainTextEdit *m_notesView = nullptr;
    QLineEdit *m_profileName = nullptr;
    std::array<RoleWidgets, 4> m_roles;
    TimeBaseWidgets m_timeBase;
    std::map<std::string, MetadataWidgets> m_metadata;
    std::vector<core::MetadataSource> m_extraMetadata; ///< profile keys the form does not offer
    QCheckBox *m_addToCampaign = nullptr;
    QLabel *m_status = nullptr;
    QWidget *m_buttons = nullptr;

    BackgroundTask *m_previewTask = nullptr;
    BackgroundTask *m_importTask = nullptr;
    std::vector<std::string> m_previewIds;
    std::map<std::string, PreviewSeries> m_previewCache;
    std::vector<QwtPlotCurve *> m_curves; ///< owned by m_plot
    std::vector<std::string> m_curveIds;

    core::ImportProfile m_pendingProfile;
    std::optional<core::ImportedRun> m_imported;
    core::ImportProfile m_importedProfile;
};

/// Shows `dialog` and returns QDialog::Accepted or Rejected. The default runs exec(); tests
/// install one that fills the form and presses OK headless (DocumentSession::setImportPrompt).
using ImportPrompt = std::function<int(ImportDialog &dialog)>;

} // namespace torsion::app
