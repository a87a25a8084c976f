// ImportDialog: construction, layout of the pages, and the import (OK).

#include "ImportDialog.h"
#include "ImportDialogSupport.h"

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

using namespace importdialog;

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

    QWidget *left = buildChannelsPanel();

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

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_fileInfo);
    layout->addWidget(split, 1);
    layout->addLayout(buildButtonRow());
    resize(1400, 820);
    split->setSizes({560, 840}); // the four role columns need the room
}

/// The channel table and, below it, the preview plot of the selected channels.
QWidget *ImportDialog::buildChannelsPanel()
{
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
    return left;
}

/// Load / save profile, "add to campaign", the status line and OK / Cancel.
QLayout *ImportDialog::buildButtonRow()
{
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
    return bottom;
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
