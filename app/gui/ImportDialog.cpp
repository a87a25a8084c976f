#include "ImportDialog.h"

#include "BackgroundTask.h"
#include "Settings.h"
#include "SourceChannelModel.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/ViewStyle.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QwtLegend>
#include <QwtPlot>
#include <QwtPlotCanvas>
#include <QwtPlotGrid>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace torsion::app {

namespace {

constexpr std::array<core::ChannelRole, 4> kRoles{core::ChannelRole::Casing,
                                                  core::ChannelRole::Ring, core::ChannelRole::Speed,
                                                  core::ChannelRole::Tacho};
constexpr std::array<core::SourceQuantity, 5> kQuantities{
    core::SourceQuantity::AngularDisplacement, core::SourceQuantity::AngularSpeed,
    core::SourceQuantity::PulseEdgeTimes, core::SourceQuantity::PulseCounterTicks,
    core::SourceQuantity::TachoSquareWave};
/// Channels the preview shows at most (the plot stays readable).
constexpr size_t kMaxPreviewChannels = 6;

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

size_t roleIndex(core::ChannelRole role)
{
    return static_cast<size_t>(role);
}

QString roleTitle(core::ChannelRole role)
{
    switch (role) {
    case core::ChannelRole::Casing:
        return ImportDialog::tr("Casing");
    case core::ChannelRole::Ring:
        return ImportDialog::tr("Ring");
    case core::ChannelRole::Speed:
        return ImportDialog::tr("Speed reference");
    case core::ChannelRole::Tacho:
        return ImportDialog::tr("Tacho");
    }
    return {};
}

QString quantityTitle(core::SourceQuantity q)
{
    switch (q) {
    case core::SourceQuantity::AngularDisplacement:
        return ImportDialog::tr("Angular displacement");
    case core::SourceQuantity::AngularSpeed:
        return ImportDialog::tr("Angular speed");
    case core::SourceQuantity::PulseEdgeTimes:
        return ImportDialog::tr("Pulse edge times");
    case core::SourceQuantity::PulseCounterTicks:
        return ImportDialog::tr("Pulse counter ticks");
    case core::SourceQuantity::TachoSquareWave:
        return ImportDialog::tr("Tacho square wave");
    }
    return {};
}

core::Dimension dimensionOf(core::SourceQuantity q)
{
    switch (q) {
    case core::SourceQuantity::AngularDisplacement:
        return core::Dimension::Angle;
    case core::SourceQuantity::AngularSpeed:
        return core::Dimension::AngularSpeed;
    case core::SourceQuantity::PulseEdgeTimes:
        return core::Dimension::Time;
    case core::SourceQuantity::PulseCounterTicks:
        return core::Dimension::Ticks;
    case core::SourceQuantity::TachoSquareWave:
        return core::Dimension::Voltage;
    }
    return core::Dimension::Dimensionless;
}

std::optional<core::SourceQuantity> quantityOfGuess(core::QuantityGuess g)
{
    switch (g) {
    case core::QuantityGuess::AngularDisplacement:
        return core::SourceQuantity::AngularDisplacement;
    case core::QuantityGuess::AngularSpeed:
        return core::SourceQuantity::AngularSpeed;
    case core::QuantityGuess::PulseEdgeTimes:
        return core::SourceQuantity::PulseEdgeTimes;
    case core::QuantityGuess::PulseCounterTicks:
        return core::SourceQuantity::PulseCounterTicks;
    case core::QuantityGuess::TachoSquareWave:
        return core::SourceQuantity::TachoSquareWave;
    case core::QuantityGuess::Unknown:
    case core::QuantityGuess::Time:
        break;
    }
    return std::nullopt;
}

/// A run metadata key the form offers: its label and the dimension of its value (nullopt =
/// text, or a number in the key's own unit).
struct MetadataKey
{
    std::string key;
    const char *label;
    std::optional<core::Dimension> dimension;
};

const std::vector<MetadataKey> &metadataTable()
{
    static const std::vector<MetadataKey> table{
        {"ring", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Ring"), std::nullopt},
        {"fluid", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Fluid"), std::nullopt},
        {"kinematic_viscosity_m2_s",
         QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Kinematic viscosity"),
         core::Dimension::KinematicViscosity},
        {"density_kg_m3", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Fluid density"),
         core::Dimension::Density},
        {"ring_inertia_kg_m2", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Ring inertia"),
         core::Dimension::Inertia},
        {"temperature_K", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Temperature"),
         core::Dimension::Temperature},
        {"speed_rpm", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Steady speed [rpm]"),
         std::nullopt},
        {"load", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Load"), std::nullopt},
        {"notes", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Notes"), std::nullopt},
    };
    return table;
}

/// Selects the item whose data is `value`; when there is none, adds one showing `text`.
void selectData(QComboBox *box, const QVariant &value, const QString &text)
{
    int i = box->findData(value);
    if (i < 0) {
        box->addItem(text, value);
        i = box->count() - 1;
    }
    box->setCurrentIndex(i);
}

/// Fills a unit picker with the known units of `d` and selects `unit` (looked up through the
/// unit table, so "[deg]" selects "deg"); an unknown text is kept as an extra item.
void fillUnits(QComboBox *box, core::Dimension d, const std::string &unit)
{
    const QSignalBlocker block(box);
    box->clear();
    for (const std::string &u : core::knownUnits(d))
        box->addItem(qs(u), qs(u));
    if (unit.empty()) {
        const int si = box->findData(QString::fromLatin1(core::siUnitText(d)));
        box->setCurrentIndex(std::max(si, 0));
        return;
    }
    const std::optional<core::UnitInfo> info = core::findUnit(unit, d);
    const QString canonical = info ? qs(info->canonical) : qs(unit);
    selectData(box, canonical, canonical);
}

QString numberText(double v)
{
    return QString::number(v, 'g', 15);
}

/// A number from a line edit ('.' or the locale's decimal separator); nullopt when empty.
/// Throws std::invalid_argument naming `what` when the text is not a finite number.
std::optional<double> numberOf(const QLineEdit *edit, const QString &what)
{
    const QString text = edit->text().trimmed();
    if (text.isEmpty())
        return std::nullopt;
    bool ok = false;
    double v = QLocale::c().toDouble(text, &ok);
    if (!ok)
        v = QLocale().toDouble(text, &ok);
    if (!ok || !std::isfinite(v))
        throw std::invalid_argument(
            ImportDialog::tr("%1: \"%2\" is not a number").arg(what, text).toStdString());
    return v;
}

QLineEdit *numberEdit(const QString &objectName, const QString &placeholder = {})
{
    auto *e = new QLineEdit;
    e->setObjectName(objectName);
    e->setPlaceholderText(placeholder);
    return e;
}

QString channelLabel(const core::SourceChannel &c)
{
    QString label = c.group.empty() ? qs(c.name) : qs(c.group) + QStringLiteral(" / ") + qs(c.name);
    if (!c.unit.empty() && !label.contains(QLatin1Char('[')))
        label += QStringLiteral(" [%1]").arg(qs(c.unit));
    return label;
}

} // namespace

ImportDialog::ImportDialog(const QString &path, Settings &settings, QWidget *parent,
                           const core::RunReader *reader)
    : QDialog(parent), m_path(path), m_settings(settings), m_reader(reader),
      m_ask(messageBoxAskUser(this))
{
    setObjectName(QStringLiteral("importDialog"));
    if (!m_reader)
        m_reader = &core::ReaderRegistry::instance().detect(path); // InputError when unknown
    m_channels = new SourceChannelModel(this);
    m_previewTask = new BackgroundTask(this);
    m_importTask = new BackgroundTask(this);

    // The profile last used with this reader, when its channels exist in this file; listed
    // with its reader options (a delimiter, a header line), else with the reader's defaults.
    std::optional<core::ImportProfile> remembered;
    const QByteArray last = m_settings.lastImportProfile(qs(m_reader->name()));
    if (!last.isEmpty()) {
        try {
            remembered = core::parseImportProfile(last, "settings");
        } catch (const std::exception &e) {
            m_notes.push_back(tr("The remembered profile could not be read (%1); using the "
                                 "suggestion.")
                                  .arg(QString::fromUtf8(e.what())));
        }
    }
    bool listed = false;
    if (remembered && !remembered->readerOptions.empty()) {
        try {
            m_channels->setCatalogue(
                m_reader->listChannels(path, remembered->readerOptions)); // may throw
            m_options = remembered->readerOptions;
            listed = true;
        } catch (const std::exception &) {
            remembered.reset(); // the remembered options do not fit this file
        }
    }
    if (!listed)
        m_channels->setCatalogue(m_reader->listChannels(path, {})); // InputError: not shown

    buildUi();
    fillChannelLists();
    fillFieldLists();
    fillFromSuggestion();
    if (remembered) {
        if (fits(*remembered)) {
            setProfile(*remembered);
            m_usesRemembered = true;
            m_notes.push_front(tr("Pre-filled with the profile last used for %1 files (\"%2\"); "
                                  "the suggestion's notes follow.")
                                   .arg(qs(m_reader->displayName()), qs(remembered->name)));
        } else {
            m_notes.push_front(tr("The profile last used for %1 files does not fit this file "
                                  "(a channel it maps is missing); the suggestion is shown.")
                                   .arg(qs(m_reader->displayName())));
        }
    }
    showNotes();
    updateEnabled();

    connect(m_previewTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        const auto read =
            std::any_cast<std::shared_ptr<const std::map<std::string, PreviewSeries>>>(result);
        for (const auto &[id, series] : *read)
            m_previewCache[id] = series;
        rebuildCurves();
    });
    connect(m_previewTask, &BackgroundTask::failed, this, [this](const QString &message) {
        m_previewStatus->setText(tr("Preview failed: %1").arg(message));
        m_previewStatus->setVisible(true);
        emit previewReady();
    });
    connect(m_importTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        const auto run = std::any_cast<std::shared_ptr<const core::ImportedRun>>(result);
        m_imported = *run;
        m_importedProfile = m_pendingProfile;
        m_settings.setLastImportProfile(qs(m_reader->name()),
                                        core::formatImportProfile(m_pendingProfile));
        m_settings.setLastImportDirectory(QFileInfo(m_path).absolutePath());
        setImporting(false);
        if (!run->warnings.empty()) {
            QStringList lines;
            for (const std::string &w : run->warnings)
                lines.push_back(QStringLiteral("- ") + qs(w));
            UserQuestion q;
            q.topic = UserQuestion::Topic::Information;
            q.title = tr("Imported with warnings");
            q.text = tr("%1 was imported with these warnings:\n%2")
                         .arg(QDir::toNativeSeparators(m_path), lines.join(QLatin1Char('\n')));
            if (m_ask)
                (void)m_ask(q);
        }
        QDialog::accept();
    });
    connect(m_importTask, &BackgroundTask::failed, this, [this](const QString &message) {
        setImporting(false);
        showError(tr("Cannot import"), message);
        emit importFailed(message);
    });

    // The mapped channels are previewed first.
    std::vector<std::string> mapped;
    for (core::ChannelRole role : kRoles) {
        const QString id = m_roles[roleIndex(role)].source->currentData().toString();
        if (!id.isEmpty() && catalogue().find(id.toStdString()))
            mapped.push_back(catalogue().find(id.toStdString())->id);
    }
    if (mapped.empty() && !catalogue().channels.empty())
        mapped.push_back(catalogue().channels.front().id);
    setPreviewChannels(mapped);
    selectPreviewRows();
}

ImportDialog::~ImportDialog() = default;

const core::ChannelCatalogue &ImportDialog::catalogue() const
{
    return m_channels->catalogue();
}

const std::vector<std::string> &ImportDialog::metadataKeys()
{
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const MetadataKey &m : metadataTable())
            k.push_back(m.key);
        return k;
    }();
    return keys;
}

const ImportDialog::RoleWidgets &ImportDialog::roleWidgets(core::ChannelRole role) const
{
    return m_roles[roleIndex(role)];
}

const ImportDialog::MetadataWidgets &ImportDialog::metadataWidgets(const std::string &key) const
{
    return m_metadata.at(key);
}

// --- layout ---------------------------------------------------------------------------------

void ImportDialog::buildUi()
{
    setWindowTitle(tr("Import %1").arg(QFileInfo(m_path).fileName()));

    m_fileInfo = new QLabel;
    m_fileInfo->setObjectName(QStringLiteral("fileInfo"));
    m_fileInfo->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_fileInfo->setWordWrap(true);

    m_channelView = new QTableView;
    m_channelView->setObjectName(QStringLiteral("channelView"));
    m_channelView->setModel(m_channels);
    m_channelView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_channelView->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_channelView->verticalHeader()->hide();
    m_channelView->horizontalHeader()->setStretchLastSection(true);
    m_channelView->setAlternatingRowColors(true);
    m_channelView->setWordWrap(false);
    m_channelView->verticalHeader()->setDefaultSectionSize(m_channelView->fontMetrics().height() +
                                                           8);
    m_channelView->setMinimumHeight(6 * (m_channelView->fontMetrics().height() + 8));
    connect(m_channelView->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (m_filling)
            return;
        std::vector<std::string> ids;
        for (const QModelIndex &row : m_channelView->selectionModel()->selectedRows())
            ids.push_back(row.data(SourceChannelModel::IdRole).toString().toStdString());
        std::sort(ids.begin(), ids.end(), [this](const std::string &a, const std::string &b) {
            return m_channels->rowOf(a) < m_channels->rowOf(b);
        });
        setPreviewChannels(ids);
    });

    m_plot = new QwtPlot;
    m_plot->setObjectName(QStringLiteral("previewPlot"));
    m_plot->setCanvasBackground(Qt::white);
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("Time [s]"));
    m_plot->setAxisTitle(QwtAxis::YLeft, tr("Value [file units]"));
    auto *grid = new QwtPlotGrid;
    grid->setPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
    grid->attach(m_plot);
    m_plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    m_plot->setMinimumHeight(220);
    m_previewStatus = new QLabel;
    m_previewStatus->setObjectName(QStringLiteral("previewStatus"));
    m_previewStatus->setWordWrap(true);
    m_previewStatus->setVisible(false);

    auto *left = new QSplitter(Qt::Vertical);
    auto *channelsBox = new QGroupBox(tr("Channels in the file"));
    auto *channelsLayout = new QVBoxLayout(channelsBox);
    channelsLayout->addWidget(m_channelView);
    auto *previewBox = new QGroupBox(tr("Preview of the selected channels (file units)"));
    auto *previewLayout = new QVBoxLayout(previewBox);
    previewLayout->addWidget(m_plot, 1);
    previewLayout->addWidget(m_previewStatus);
    left->addWidget(channelsBox);
    left->addWidget(previewBox);
    left->setStretchFactor(0, 1);
    left->setStretchFactor(1, 1);

    m_fileMetadata = new QTableWidget(0, 2);
    m_fileMetadata->setObjectName(QStringLiteral("fileMetadata"));
    m_fileMetadata->setHorizontalHeaderLabels({tr("Key"), tr("Value")});
    m_fileMetadata->verticalHeader()->hide();
    m_fileMetadata->horizontalHeader()->setStretchLastSection(true);
    m_fileMetadata->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto *tabs = new QTabWidget;
    tabs->setObjectName(QStringLiteral("importTabs"));
    tabs->addTab(buildMappingPage(), tr("Channel mapping"));
    tabs->addTab(buildMetadataPage(), tr("Run metadata"));
    tabs->addTab(m_fileMetadata, tr("File metadata"));

    m_notesView = new QPlainTextEdit;
    m_notesView->setObjectName(QStringLiteral("notes"));
    m_notesView->setReadOnly(true);
    m_notesView->setMaximumHeight(130);
    auto *notesBox = new QGroupBox(tr("Notes"));
    auto *notesLayout = new QVBoxLayout(notesBox);
    notesLayout->addWidget(m_notesView);

    auto *right = new QWidget;
    auto *rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(tabs, 1);
    rightLayout->addWidget(notesBox);

    auto *split = new QSplitter(Qt::Horizontal);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);

    auto *load = new QPushButton(tr("&Load profile..."));
    load->setObjectName(QStringLiteral("loadProfileButton"));
    auto *save = new QPushButton(tr("&Save profile..."));
    save->setObjectName(QStringLiteral("saveProfileButton"));
    connect(load, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(
            this, tr("Load import profile"), m_settings.lastImportDirectory(),
            tr("Import profiles (*.json);;All files (*)"));
        if (!file.isEmpty())
            loadProfile(file);
    });
    connect(save, &QPushButton::clicked, this, [this] {
        const QString suggested =
            QDir(m_settings.lastImportDirectory().isEmpty() ? QFileInfo(m_path).absolutePath()
                                                            : m_settings.lastImportDirectory())
                .filePath(QFileInfo(m_path).completeBaseName() + QStringLiteral(".profile.json"));
        const QString file = QFileDialog::getSaveFileName(
            this, tr("Save import profile"), suggested, tr("Import profiles (*.json)"));
        if (!file.isEmpty())
            saveProfile(file);
    });
    m_addToCampaign = new QCheckBox;
    m_addToCampaign->setObjectName(QStringLiteral("addToCampaign"));
    m_addToCampaign->setVisible(false);
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("importStatus"));
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    box->button(QDialogButtonBox::Ok)->setText(tr("&Import"));
    connect(box, &QDialogButtonBox::accepted, this, &ImportDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &ImportDialog::reject);
    m_buttons = box;

    auto *bottom = new QHBoxLayout;
    bottom->addWidget(load);
    bottom->addWidget(save);
    bottom->addSpacing(16);
    bottom->addWidget(m_addToCampaign);
    bottom->addStretch(1);
    bottom->addWidget(m_status);
    bottom->addWidget(box);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_fileInfo);
    layout->addWidget(split, 1);
    layout->addLayout(bottom);
    resize(1400, 820);
    split->setSizes({560, 840}); // the four role columns need the room
}

QWidget *ImportDialog::buildMappingPage()
{
    auto *page = new QWidget;
    auto *layout = new QVBoxLayout(page);

    auto *nameRow = new QFormLayout;
    m_profileName = new QLineEdit;
    m_profileName->setObjectName(QStringLiteral("profileName"));
    nameRow->addRow(tr("Profile name:"), m_profileName);
    layout->addLayout(nameRow);

    // One column per role, one row per property: four narrow columns fit beside the preview.
    auto *roles = new QGroupBox(tr("Roles"));
    auto *grid = new QGridLayout(roles);
    const QStringList rowLabels{tr("Source channel"),
                                tr("Quantity"),
                                tr("Unit"),
                                tr("Scale"),
                                tr("Offset"),
                                tr("Pulses per rev"),
                                tr("Counter clock [Hz]"),
                                tr("Counter values"),
                                tr("Threshold")};
    for (int r = 0; r < rowLabels.size(); ++r)
        grid->addWidget(new QLabel(rowLabels[r]), r + 1, 0);
    for (core::ChannelRole role : kRoles) {
        const int col = static_cast<int>(roleIndex(role)) + 1;
        const QString name = QString::fromLatin1(core::channelRoleName(role));
        auto *title = new QLabel(QStringLiteral("<b>%1</b>").arg(roleTitle(role)));
        grid->addWidget(title, 0, col);
        RoleWidgets &w = m_roles[roleIndex(role)];
        w.source = new QComboBox;
        w.source->setObjectName(name + QStringLiteral("Source"));
        w.source->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        w.source->setMinimumContentsLength(10);
        w.quantity = new QComboBox;
        w.quantity->setObjectName(name + QStringLiteral("Quantity"));
        w.quantity->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        w.quantity->setMinimumContentsLength(10);
        for (core::SourceQuantity q : kQuantities)
            w.quantity->addItem(quantityTitle(q), QString::fromLatin1(core::sourceQuantityName(q)));
        w.unit = new QComboBox;
        w.unit->setObjectName(name + QStringLiteral("Unit"));
        w.scale = numberEdit(name + QStringLiteral("Scale"));
        w.offset = numberEdit(name + QStringLiteral("Offset"));
        w.pulsesPerRev = new QSpinBox;
        w.pulsesPerRev->setObjectName(name + QStringLiteral("PulsesPerRev"));
        w.pulsesPerRev->setRange(1, 100000);
        w.counterClock_Hz = numberEdit(name + QStringLiteral("CounterClock"));
        w.counterMode = new QComboBox;
        w.counterMode->setObjectName(name + QStringLiteral("CounterMode"));
        w.counterMode->addItem(tr("Time stamps"), 0);
        w.counterMode->addItem(tr("Periods"), 1);
        w.threshold = numberEdit(name + QStringLiteral("Threshold"), tr("automatic"));
        const std::array<QWidget *, 9> cells{w.source,          w.quantity,    w.unit,
                                             w.scale,           w.offset,      w.pulsesPerRev,
                                             w.counterClock_Hz, w.counterMode, w.threshold};
        for (size_t r = 0; r < cells.size(); ++r)
            grid->addWidget(cells[r], static_cast<int>(r) + 1, col);
        connect(w.source, &QComboBox::currentIndexChanged, this,
                [this, role] { onSourceChanged(role); });
        connect(w.quantity, &QComboBox::currentIndexChanged, this,
                [this, role] { onQuantityChanged(role); });
    }
    for (int c = 1; c <= 4; ++c)
        grid->setColumnStretch(c, 1);
    layout->addWidget(roles);

    auto *time = new QGroupBox(tr("Time base"));
    auto *form = new QFormLayout(time);
    m_timeBase.kind = new QComboBox;
    m_timeBase.kind->setObjectName(QStringLiteral("timeBaseKind"));
    m_timeBase.kind->addItem(tr("The file's own (per channel)"),
                             static_cast<int>(core::TimeBase::Kind::File));
    m_timeBase.kind->addItem(tr("A time channel"), static_cast<int>(core::TimeBase::Kind::Channel));
    m_timeBase.kind->addItem(tr("Start and interval given here"),
                             static_cast<int>(core::TimeBase::Kind::Explicit));
    m_timeBase.channel = new QComboBox;
    m_timeBase.channel->setObjectName(QStringLiteral("timeBaseChannel"));
    m_timeBase.unit = new QComboBox;
    m_timeBase.unit->setObjectName(QStringLiteral("timeBaseUnit"));
    fillUnits(m_timeBase.unit, core::Dimension::Time, "s");
    m_timeBase.start_s = numberEdit(QStringLiteral("timeBaseStart"));
    m_timeBase.dt_s = numberEdit(QStringLiteral("timeBaseInterval"));
    form->addRow(tr("Time from:"), m_timeBase.kind);
    form->addRow(tr("Time channel:"), m_timeBase.channel);
    form->addRow(tr("Its unit:"), m_timeBase.unit);
    form->addRow(tr("Start [s]:"), m_timeBase.start_s);
    form->addRow(tr("Interval [s]:"), m_timeBase.dt_s);
    connect(m_timeBase.kind, &QComboBox::currentIndexChanged, this, &ImportDialog::updateEnabled);
    layout->addWidget(time);
    layout->addStretch(1);
    return page;
}

QWidget *ImportDialog::buildMetadataPage()
{
    auto *page = new QWidget;
    auto *grid = new QGridLayout(page);
    grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("Key"))), 0, 0);
    grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("From"))), 0, 1);
    grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("Value"))), 0, 2);
    grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("File field"))), 0, 3);
    grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("Unit"))), 0, 4);
    int row = 1;
    for (const MetadataKey &k : metadataTable()) {
        MetadataWidgets w;
        const QString name = qs(k.key);
        w.mode = new QComboBox;
        w.mode->setObjectName(name + QStringLiteral("Mode"));
        w.mode->addItem(tr("not set"), 0);
        w.mode->addItem(tr("value"), 1);
        w.mode->addItem(tr("file field"), 2);
        w.value = new QLineEdit;
        w.value->setObjectName(name + QStringLiteral("Value"));
        w.field = new QComboBox;
        w.field->setObjectName(name + QStringLiteral("Field"));
        w.field->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        w.field->setMinimumContentsLength(12);
        auto *label = new QLabel(tr(k.label));
        label->setToolTip(name);
        grid->addWidget(label, row, 0);
        grid->addWidget(w.mode, row, 1);
        grid->addWidget(w.value, row, 2);
        grid->addWidget(w.field, row, 3);
        if (k.dimension) {
            w.unit = new QComboBox;
            w.unit->setObjectName(name + QStringLiteral("Unit"));
            fillUnits(w.unit, *k.dimension, "");
            grid->addWidget(w.unit, row, 4);
        }
        connect(w.mode, &QComboBox::currentIndexChanged, this, &ImportDialog::updateEnabled);
        // Typing a value means "use this value".
        connect(w.value, &QLineEdit::textEdited, this, [this, key = k.key] {
            MetadataWidgets &m = m_metadata.at(key);
            if (m.mode->currentData().toInt() == 0)
                m.mode->setCurrentIndex(m.mode->findData(1));
        });
        m_metadata.emplace(k.key, w);
        ++row;
    }
    grid->setColumnStretch(2, 1);
    grid->setColumnStretch(3, 1);
    grid->setRowStretch(row, 1);
    return page;
}

// --- filling ----------------------------------------------------------------------------------

void ImportDialog::fillChannelLists()
{
    const core::ChannelCatalogue &cat = catalogue();
    m_fileInfo->setText(tr("<b>%1</b><br>Format: %2 (reader \"%3\"), channels: %4")
                            .arg(QDir::toNativeSeparators(m_path).toHtmlEscaped(),
                                 qs(m_reader->displayName()).toHtmlEscaped(), qs(m_reader->name()))
                            .arg(cat.channels.size()));
    m_channelView->resizeColumnsToContents();
    const QSignalBlocker blockTime(m_timeBase.channel);
    const QString timeChannel = m_timeBase.channel->currentData().toString();
    m_timeBase.channel->clear();
    for (RoleWidgets &w : m_roles) {
        const QSignalBlocker block(w.source);
        const QString current = w.source->currentData().toString();
        w.source->clear();
        w.source->addItem(tr("(not mapped)"), QString());
        for (const core::SourceChannel &c : cat.channels)
            w.source->addItem(channelLabel(c), qs(c.id));
        w.source->setCurrentIndex(std::max(0, w.source->findData(current)));
    }
    for (const core::SourceChannel &c : cat.channels)
        m_timeBase.channel->addItem(channelLabel(c), qs(c.id));
    m_timeBase.channel->setCurrentIndex(std::max(0, m_timeBase.channel->findData(timeChannel)));

    m_fileMetadata->setRowCount(static_cast<int>(cat.metadata.size()));
    for (size_t i = 0; i < cat.metadata.size(); ++i) {
        m_fileMetadata->setItem(static_cast<int>(i), 0,
                                new QTableWidgetItem(qs(cat.metadata[i].key)));
        m_fileMetadata->setItem(static_cast<int>(i), 1,
                                new QTableWidgetItem(qs(cat.metadata[i].value)));
    }
    m_fileMetadata->resizeColumnToContents(0);
}

void ImportDialog::fillFieldLists()
{
    const core::ChannelCatalogue &cat = catalogue();
    for (auto &[key, w] : m_metadata) {
        const QSignalBlocker block(w.field);
        const QVariant current = w.field->currentData();
        w.field->clear();
        for (const core::SourceProperty &p : cat.metadata)
            w.field->addItem(QStringLiteral("%1 = %2").arg(qs(p.key), qs(p.value)),
                             QStringList{QString(), qs(p.key)});
        for (const core::SourceChannel &c : cat.channels)
            for (const core::SourceProperty &p : c.properties)
                w.field->addItem(
                    QStringLiteral("%1: %2 = %3").arg(qs(c.id), qs(p.key), qs(p.value)),
                    QStringList{qs(c.id), qs(p.key)});
        const int i = w.field->findData(current);
        if (i >= 0)
            w.field->setCurrentIndex(i);
    }
}

void ImportDialog::fillFromSuggestion()
{
    const core::SuggestedProfile suggestion = core::suggestProfile(catalogue());
    core::ImportProfile p = suggestion.profile;
    p.reader = m_reader->name();
    if (p.readerOptions.empty())
        p.readerOptions = m_options;
    if (p.name.empty())
        p.name = QFileInfo(m_path).completeBaseName().toStdString();
    setProfile(p);
    for (const std::string &n : suggestion.notes)
        m_notes.push_back(qs(n));
    if (!suggestion.complete)
        m_notes.push_back(tr("The suggestion is incomplete: map at least the casing and the ring "
                             "with their units."));
    for (const std::string &w : catalogue().warnings)
        m_notes.push_back(tr("Reader: %1").arg(qs(w)));
}

bool ImportDialog::fits(const core::ImportProfile &profile) const
{
    if (!profile.reader.empty() && profile.reader != m_reader->name())
        return false;
    for (const core::ChannelMapping &m : profile.channels)
        if (!catalogue().find(m.source))
            return false;
    if (profile.timeBase.kind == core::TimeBase::Kind::Channel &&
        !catalogue().find(profile.timeBase.channel))
        return false;
    return !profile.channels.empty();
}

void ImportDialog::relist(const core::ReaderOptions &options)
{
    m_channels->setCatalogue(m_reader->listChannels(m_path, options)); // throws: nothing changed
    m_options = options;
    m_previewCache.clear();
    fillChannelLists();
    fillFieldLists();
}

void ImportDialog::setProfile(const core::ImportProfile &profile)
{
    auto sameOptions = [](const core::ReaderOptions &a, const core::ReaderOptions &b) {
        if (a.size() != b.size())
            return false;
        for (size_t i = 0; i < a.size(); ++i)
            if (a[i].key != b[i].key || a[i].value != b[i].value)
                return false;
        return true;
    };
    if (!sameOptions(profile.readerOptions, m_options))
        relist(profile.readerOptions); // InputError: the form keeps its state

    m_filling = true;
    m_profileName->setText(qs(profile.name));
    for (core::ChannelRole role : kRoles) {
        RoleWidgets &w = m_roles[roleIndex(role)];
        const core::ChannelMapping *m = profile.mapping(role);
        const QSignalBlocker b1(w.source);
        const QSignalBlocker b2(w.quantity);
        if (!m) {
            w.source->setCurrentIndex(0);
            w.quantity->setCurrentIndex(0);
            fillUnits(w.unit, core::Dimension::Angle, "");
            w.scale->setText(numberText(1.0));
            w.offset->setText(numberText(0.0));
            w.pulsesPerRev->setValue(1);
            w.counterClock_Hz->clear();
            w.counterMode->setCurrentIndex(0);
            w.threshold->clear();
            continue;
        }
        const core::SourceChannel *c = catalogue().find(m->source);
        const QString id = c ? qs(c->id) : qs(m->source);
        selectData(w.source, id, tr("%1 (not in this file)").arg(id));
        w.quantity->setCurrentIndex(std::max(
            0, w.quantity->findData(QString::fromLatin1(core::sourceQuantityName(m->quantity)))));
        fillUnits(w.unit, dimensionOf(m->quantity), m->unit);
        w.scale->setText(numberText(m->scale));
        w.offset->setText(numberText(m->offset));
        w.pulsesPerRev->setValue(m->pulsesPerRev.value_or(1));
        w.counterClock_Hz->setText(m->counterClock_Hz ? numberText(*m->counterClock_Hz)
                                                      : QString());
        w.counterMode->setCurrentIndex(m->counterMode == core::CounterMode::Periods ? 1 : 0);
        w.threshold->setText(m->threshold ? numberText(*m->threshold) : QString());
    }

    const core::TimeBase &t = profile.timeBase;
    m_timeBase.kind->setCurrentIndex(
        std::max(0, m_timeBase.kind->findData(static_cast<int>(t.kind))));
    if (t.kind == core::TimeBase::Kind::Channel) {
        const core::SourceChannel *c = catalogue().find(t.channel);
        const QString id = c ? qs(c->id) : qs(t.channel);
        selectData(m_timeBase.channel, id, tr("%1 (not in this file)").arg(id));
    } else if (const auto it =
                   std::find_if(catalogue().channels.begin(), catalogue().channels.end(),
                                [](const core::SourceChannel &c) {
                                    return c.guess == core::QuantityGuess::Time;
                                });
               it != catalogue().channels.end()) {
        m_timeBase.channel->setCurrentIndex(std::max(0, m_timeBase.channel->findData(qs(it->id))));
    }
    fillUnits(m_timeBase.unit, core::Dimension::Time, t.unit);
    m_timeBase.start_s->setText(numberText(t.start_s));
    m_timeBase.dt_s->setText(t.dt_s > 0.0 ? numberText(t.dt_s) : QString());

    m_extraMetadata.clear();
    for (auto &[key, w] : m_metadata) {
        w.mode->setCurrentIndex(0);
        w.value->clear();
        if (w.unit) {
            const MetadataKey &k =
                *std::find_if(metadataTable().begin(), metadataTable().end(),
                              [&key = key](const MetadataKey &m) { return m.key == key; });
            fillUnits(w.unit, *k.dimension, "");
        }
    }
    for (const core::MetadataSource &m : profile.metadata) {
        const auto it = m_metadata.find(m.key);
        if (it == m_metadata.end()) {
            m_extraMetadata.push_back(m);
            continue;
        }
        MetadataWidgets &w = it->second;
        if (m.literal) {
            w.mode->setCurrentIndex(w.mode->findData(1));
            w.value->setText(qs(*m.literal));
        } else {
            w.mode->setCurrentIndex(w.mode->findData(2));
            const QStringList fieldKey{qs(m.channel), qs(m.field)};
            selectData(w.field, fieldKey,
                       tr("%1 (not in this file)")
                           .arg(m.channel.empty()
                                    ? qs(m.field)
                                    : qs(m.channel) + QStringLiteral(": ") + qs(m.field)));
        }
        if (w.unit) {
            const MetadataKey &k =
                *std::find_if(metadataTable().begin(), metadataTable().end(),
                              [&m](const MetadataKey &e) { return e.key == m.key; });
            fillUnits(w.unit, *k.dimension, m.unit);
        }
    }
    m_filling = false;
    updateEnabled();
}

void ImportDialog::onSourceChanged(core::ChannelRole role)
{
    updateEnabled();
    if (m_filling)
        return;
    // A newly chosen channel brings its guessed quantity and its unit as written.
    RoleWidgets &w = m_roles[roleIndex(role)];
    const core::SourceChannel *c =
        catalogue().find(w.source->currentData().toString().toStdString());
    if (!c)
        return;
    if (const std::optional<core::SourceQuantity> q = quantityOfGuess(c->guess)) {
        const QSignalBlocker block(w.quantity);
        w.quantity->setCurrentIndex(
            std::max(0, w.quantity->findData(QString::fromLatin1(core::sourceQuantityName(*q)))));
    }
    const auto q = core::sourceQuantityFromName(w.quantity->currentData().toString().toStdString());
    const core::Dimension d = dimensionOf(q.value_or(core::SourceQuantity::AngularDisplacement));
    fillUnits(w.unit, d, core::findUnit(c->unit, d) ? c->unit : std::string());
    updateEnabled();
}

void ImportDialog::onQuantityChanged(core::ChannelRole role)
{
    RoleWidgets &w = m_roles[roleIndex(role)];
    const auto q = core::sourceQuantityFromName(w.quantity->currentData().toString().toStdString());
    const core::Dimension d = dimensionOf(q.value_or(core::SourceQuantity::AngularDisplacement));
    // Keep the unit when it fits the new quantity; else the channel's unit when that fits.
    std::string unit = w.unit->currentData().toString().toStdString();
    if (!core::findUnit(unit, d)) {
        unit.clear();
        if (const core::SourceChannel *c =
                catalogue().find(w.source->currentData().toString().toStdString());
            c && core::findUnit(c->unit, d))
            unit = c->unit;
    }
    fillUnits(w.unit, d, unit);
    updateEnabled();
}

void ImportDialog::updateEnabled()
{
    for (RoleWidgets &w : m_roles) {
        const bool mapped = !w.source->currentData().toString().isEmpty();
        const auto q =
            core::sourceQuantityFromName(w.quantity->currentData().toString().toStdString());
        const bool pulses = q == core::SourceQuantity::PulseEdgeTimes ||
                            q == core::SourceQuantity::PulseCounterTicks ||
                            q == core::SourceQuantity::TachoSquareWave;
        const bool counter = q == core::SourceQuantity::PulseCounterTicks;
        for (QWidget *x : {static_cast<QWidget *>(w.quantity), static_cast<QWidget *>(w.unit),
                           static_cast<QWidget *>(w.scale), static_cast<QWidget *>(w.offset)})
            x->setEnabled(mapped);
        w.pulsesPerRev->setEnabled(mapped && pulses);
        w.counterClock_Hz->setEnabled(mapped && counter);
        w.counterMode->setEnabled(mapped && counter);
        w.threshold->setEnabled(mapped && q == core::SourceQuantity::TachoSquareWave);
    }
    const auto kind = static_cast<core::TimeBase::Kind>(m_timeBase.kind->currentData().toInt());
    m_timeBase.channel->setEnabled(kind == core::TimeBase::Kind::Channel);
    m_timeBase.unit->setEnabled(kind == core::TimeBase::Kind::Channel);
    m_timeBase.start_s->setEnabled(kind == core::TimeBase::Kind::Explicit);
    m_timeBase.dt_s->setEnabled(kind == core::TimeBase::Kind::Explicit);
    for (auto &[key, w] : m_metadata) {
        const int mode = w.mode->currentData().toInt();
        w.value->setEnabled(mode != 2);
        w.field->setEnabled(mode == 2 && w.field->count() > 0);
        if (w.unit)
            w.unit->setEnabled(mode != 0);
    }
}

void ImportDialog::showNotes()
{
    QStringList lines;
    for (const QString &n : m_notes)
        lines.push_back(QStringLiteral("\u2022 ") + n);
    m_notesView->setPlainText(lines.join(QLatin1Char('\n')));
}

// --- the profile ------------------------------------------------------------------------------

core::ImportProfile ImportDialog::profile() const
{
    core::ImportProfile p;
    p.name = m_profileName->text().trimmed().toStdString();
    p.reader = m_reader->name();
    p.readerOptions = m_options;
    for (core::ChannelRole role : kRoles) {
        const RoleWidgets &w = m_roles[roleIndex(role)];
        const QString source = w.source->currentData().toString();
        if (source.isEmpty())
            continue;
        const QString what = roleTitle(role);
        core::ChannelMapping m;
        m.role = role;
        m.source = source.toStdString();
        m.quantity =
            core::sourceQuantityFromName(w.quantity->currentData().toString().toStdString())
                .value_or(core::SourceQuantity::AngularDisplacement);
        m.unit = w.unit->currentData().toString().toStdString();
        m.scale = numberOf(w.scale, tr("%1 scale").arg(what)).value_or(1.0);
        m.offset = numberOf(w.offset, tr("%1 offset").arg(what)).value_or(0.0);
        const bool pulses = m.quantity == core::SourceQuantity::PulseEdgeTimes ||
                            m.quantity == core::SourceQuantity::PulseCounterTicks ||
                            m.quantity == core::SourceQuantity::TachoSquareWave;
        if (pulses)
            m.pulsesPerRev = w.pulsesPerRev->value();
        if (m.quantity == core::SourceQuantity::PulseCounterTicks) {
            m.counterClock_Hz = numberOf(w.counterClock_Hz, tr("%1 counter clock").arg(what));
            m.counterMode = w.counterMode->currentData().toInt() == 1
                                ? core::CounterMode::Periods
                                : core::CounterMode::Timestamps;
        }
        if (m.quantity == core::SourceQuantity::TachoSquareWave)
            m.threshold = numberOf(w.threshold, tr("%1 threshold").arg(what));
        p.channels.push_back(std::move(m));
    }

    p.timeBase.kind = static_cast<core::TimeBase::Kind>(m_timeBase.kind->currentData().toInt());
    if (p.timeBase.kind == core::TimeBase::Kind::Channel) {
        p.timeBase.channel = m_timeBase.channel->currentData().toString().toStdString();
        p.timeBase.unit = m_timeBase.unit->currentData().toString().toStdString();
    } else if (p.timeBase.kind == core::TimeBase::Kind::Explicit) {
        p.timeBase.start_s = numberOf(m_timeBase.start_s, tr("Time base start")).value_or(0.0);
        p.timeBase.dt_s = numberOf(m_timeBase.dt_s, tr("Time base interval")).value_or(0.0);
    }

    for (const MetadataKey &k : metadataTable()) {
        const MetadataWidgets &w = m_metadata.at(k.key);
        const int mode = w.mode->currentData().toInt();
        if (mode == 0)
            continue;
        core::MetadataSource m;
        m.key = k.key;
        if (mode == 1) {
            m.literal = w.value->text().trimmed().toStdString();
        } else {
            const QStringList fieldKey = w.field->currentData().toStringList();
            if (fieldKey.size() != 2)
                continue;
            m.channel = fieldKey[0].toStdString();
            m.field = fieldKey[1].toStdString();
        }
        if (w.unit && k.dimension) {
            const std::string unit = w.unit->currentData().toString().toStdString();
            if (unit != core::siUnitText(*k.dimension))
                m.unit = unit;
        }
        p.metadata.push_back(std::move(m));
    }
    for (const core::MetadataSource &m : m_extraMetadata)
        p.metadata.push_back(m);
    return p;
}

bool ImportDialog::saveProfile(const QString &path)
{
    try {
        core::saveImportProfile(profile(), path);
    } catch (const std::exception &e) {
        showError(tr("Cannot save the profile"), QString::fromUtf8(e.what()));
        return false;
    }
    m_settings.setLastImportDirectory(QFileInfo(path).absolutePath());
    m_notes.push_back(tr("Profile saved to %1").arg(QDir::toNativeSeparators(path)));
    showNotes();
    return true;
}

bool ImportDialog::loadProfile(const QString &path)
{
    try {
        const core::ImportProfile p = core::loadImportProfile(path);
        if (!p.reader.empty() && p.reader != m_reader->name())
            m_notes.push_back(
                tr("The profile %1 was written for the reader \"%2\"; this file is "
                   "read by \"%3\".")
                    .arg(QDir::toNativeSeparators(path), qs(p.reader), qs(m_reader->name())));
        setProfile(p);
    } catch (const std::exception &e) {
        showError(tr("Cannot load the profile"), QString::fromUtf8(e.what()));
        return false;
    }
    m_settings.setLastImportDirectory(QFileInfo(path).absolutePath());
    m_usesRemembered = false;
    m_notes.push_back(tr("Profile loaded from %1").arg(QDir::toNativeSeparators(path)));
    showNotes();
    return true;
}

// --- preview ----------------------------------------------------------------------------------

void ImportDialog::selectPreviewRows()
{
    m_filling = true;
    QItemSelection selection;
    for (const std::string &id : m_previewIds) {
        const int row = m_channels->rowOf(id);
        if (row >= 0)
            selection.select(m_channels->index(row, 0),
                             m_channels->index(row, SourceChannelModel::ColumnCount - 1));
    }
    m_channelView->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    m_filling = false;
}

void ImportDialog::setPreviewChannels(const std::vector<std::string> &ids)
{
    m_previewIds.clear();
    for (const std::string &id : ids)
        if (catalogue().find(id) && m_previewIds.size() < kMaxPreviewChannels &&
            std::find(m_previewIds.begin(), m_previewIds.end(), id) == m_previewIds.end())
            m_previewIds.push_back(catalogue().find(id)->id);

    // Read what is not cached yet, with the time channels they are sampled against.
    std::vector<std::string> missing;
    std::set<std::string> times;
    for (const std::string &id : m_previewIds) {
        if (m_previewCache.count(id))
            continue;
        missing.push_back(id);
        const core::SourceChannel *c = catalogue().find(id);
        if (!c->dt_s && !c->hasOwnAbscissa && !c->timeChannel.empty() &&
            catalogue().find(c->timeChannel))
            times.insert(catalogue().find(c->timeChannel)->id);
    }
    if (missing.empty()) {
        rebuildCurves();
        return;
    }
    m_previewStatus->setText(tr("Reading the channels for the preview..."));
    m_previewStatus->setVisible(true);
    std::vector<std::string> toRead = missing;
    for (const std::string &t : times)
        if (std::find(toRead.begin(), toRead.end(), t) == toRead.end())
            toRead.push_back(t);
    const QString path = m_path;
    const core::RunReader *reader = m_reader;
    const core::ReaderOptions options = m_options;
    const core::ChannelCatalogue cat = catalogue();
    m_previewTask->start([path, reader, options, cat, toRead,
                          missing](std::stop_token stop, const BackgroundTask::Progress &) {
        const std::vector<core::ChannelData> channels = reader->read(path, toRead, options);
        if (stop.stop_requested())
            return std::any();
        std::map<std::string, const core::ChannelData *> byId;
        for (const core::ChannelData &d : channels)
            byId[d.id] = &d;
        auto out = std::make_shared<std::map<std::string, PreviewSeries>>();
        for (const std::string &id : missing) {
            const auto it = byId.find(id);
            if (it == byId.end())
                continue;
            const core::ChannelData &d = *it->second;
            const core::SourceChannel *c = cat.find(id);
            auto x = std::make_shared<std::vector<double>>();
            PreviewSeries s;
            if (!d.abscissa_s.empty() && d.abscissa_s.size() == d.values.size()) {
                *x = d.abscissa_s;
            } else if (d.dt_s || (c && c->dt_s)) {
                const double dt = d.dt_s ? *d.dt_s : *c->dt_s;
                const double t0 = d.dt_s ? d.start_s : c->start_s;
                x->resize(d.values.size());
                for (size_t i = 0; i < x->size(); ++i)
                    (*x)[i] = t0 + dt * double(i);
            } else if (const core::SourceChannel *tc =
                           c && !c->timeChannel.empty() ? cat.find(c->timeChannel) : nullptr;
                       tc && byId.count(tc->id) &&
                       byId.at(tc->id)->values.size() == d.values.size()) {
                // Time channels in ms or us are drawn in seconds; an unknown unit as written.
                const std::optional<core::UnitInfo> unit = core::findUnit(
                    tc->unit.empty() ? std::string("s") : tc->unit, core::Dimension::Time);
                const double factor = unit ? unit->factor : 1.0;
                const std::vector<double> &t = byId.at(tc->id)->values;
                x->resize(t.size());
                for (size_t i = 0; i < t.size(); ++i)
                    (*x)[i] = t[i] * factor;
            } else {
                x->resize(d.values.size());
                for (size_t i = 0; i < x->size(); ++i)
                    (*x)[i] = double(i);
                s.timeAxis = false;
            }
            s.x = std::move(x);
            s.y = std::make_shared<const std::vector<double>>(d.values);
            (*out)[id] = std::move(s);
        }
        return std::any(
            std::shared_ptr<const std::map<std::string, PreviewSeries>>(std::move(out)));
    });
}

void ImportDialog::rebuildCurves()
{
    for (QwtPlotCurve *c : m_curves) {
        c->detach();
        delete c;
    }
    m_curves.clear();
    m_curveIds.clear();
    bool allTime = true;
    bool anyTime = false;
    int colour = 0;
    // The first channel's unit owns the left axis; channels in other units (a speed in rpm
    // beside angles in deg) go to the right one, so that neither is flattened by the other.
    std::optional<QString> leftUnit;
    QStringList rightUnits;
    for (const std::string &id : m_previewIds) {
        const auto it = m_previewCache.find(id);
        if (it == m_previewCache.end())
            continue;
        const core::SourceChannel *c = catalogue().find(id);
        const QString unit = c ? qs(c->unit) : QString();
        if (!leftUnit)
            leftUnit = unit;
        const bool right = unit != *leftUnit;
        if (right && !rightUnits.contains(unit))
            rightUnits.push_back(unit);
        auto *curve = new widgets::LevelOfDetailCurve(c ? channelLabel(*c) : qs(id));
        curve->setPen(widgets::style::seriesColour(colour++), 1.0);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
        curve->setData(new widgets::LevelOfDetailSeries(it->second.x, it->second.y));
        curve->setYAxis(right ? QwtAxis::YRight : QwtAxis::YLeft);
        // Channels without a time (edge lists, counter values) are drawn against their sample
        // index on the top axis, so that they do not squeeze the sampled ones into a corner.
        curve->setXAxis(it->second.timeAxis ? QwtAxis::XBottom : QwtAxis::XTop);
        curve->attach(m_plot);
        m_curves.push_back(curve);
        m_curveIds.push_back(id);
        allTime = allTime && it->second.timeAxis;
        anyTime = anyTime || it->second.timeAxis;
    }
    const auto axisTitle = [](const QStringList &units) {
        QStringList shown;
        for (const QString &u : units)
            shown.push_back(u.isEmpty() ? tr("no unit") : u);
        return shown.isEmpty() ? tr("Value [file units]")
                               : tr("Value [%1]").arg(shown.join(QStringLiteral(", ")));
    };
    m_plot->setAxisTitle(QwtAxis::YLeft,
                         axisTitle(leftUnit ? QStringList{*leftUnit} : QStringList{}));
    m_plot->setAxisVisible(QwtAxis::YRight, !rightUnits.isEmpty());
    m_plot->setAxisTitle(QwtAxis::YRight, axisTitle(rightUnits));
    m_plot->setAxisVisible(QwtAxis::XBottom, anyTime || m_curves.empty());
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("Time [s]"));
    m_plot->setAxisVisible(QwtAxis::XTop, !allTime);
    m_plot->setAxisTitle(QwtAxis::XTop, tr("Sample"));
    m_plot->replot();
    m_previewStatus->setVisible(m_previewIds.empty());
    if (m_previewIds.empty())
        m_previewStatus->setText(tr("Select channels in the table to preview them."));
    emit previewReady();
}

const QwtPlotCurve *ImportDialog::previewCurve(const std::string &id) const
{
    for (size_t i = 0; i < m_curveIds.size(); ++i)
        if (m_curveIds[i] == id)
            return m_curves[i];
    return nullptr;
}

// --- import -----------------------------------------------------------------------------------

void ImportDialog::offerAddToCampaign(const QString &campaignName)
{
    m_addToCampaign->setText(tr("Add to campaign \"%1\"").arg(campaignName));
    m_addToCampaign->setChecked(true);
    m_addToCampaign->setVisible(true);
}

bool ImportDialog::addToCampaign() const
{
    return !m_addToCampaign->isHidden() && m_addToCampaign->isChecked();
}

void ImportDialog::setImporting(bool importing)
{
    m_buttons->setEnabled(!importing);
    m_status->setText(importing ? tr("Importing...") : QString());
}

void ImportDialog::showError(const QString &title, const QString &text)
{
    UserQuestion q;
    q.topic = UserQuestion::Topic::Error;
    q.title = title;
    q.text = text;
    if (m_ask)
        (void)m_ask(q);
}

void ImportDialog::accept()
{
    if (m_importTask->isRunning())
        return;
    try {
        m_pendingProfile = profile();
    } catch (const std::exception &e) {
        const QString message = QString::fromUtf8(e.what());
        showError(tr("Cannot import"), message);
        emit importFailed(message);
        return;
    }
    setImporting(true);
    const QString path = m_path;
    const core::ImportProfile p = m_pendingProfile;
    m_importTask->start([path, p](std::stop_token, const BackgroundTask::Progress &) {
        return std::any(std::make_shared<const core::ImportedRun>(core::importRun(path, p)));
    });
}

} // namespace torsion::app
