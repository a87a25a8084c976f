// ImportDialog: the import-profile form (filled from a suggestion or a profile, read back
// into core::ImportProfile), and profile files.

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
        fillUnits(w.unit, core::sourceQuantityDimension(m->quantity), m->unit);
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
    const core::Dimension d =
        core::sourceQuantityDimension(q.value_or(core::SourceQuantity::AngularDisplacement));
    fillUnits(w.unit, d, core::findUnit(c->unit, d) ? c->unit : std::string());
    updateEnabled();
}

void ImportDialog::onQuantityChanged(core::ChannelRole role)
{
    RoleWidgets &w = m_roles[roleIndex(role)];
    const auto q = core::sourceQuantityFromName(w.quantity->currentData().toString().toStdString());
    const core::Dimension d =
        core::sourceQuantityDimension(q.value_or(core::SourceQuantity::AngularDisplacement));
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

} // namespace torsion::app
